/*
 * display_lists.c: display lists through the C ABI (GL 2.1 §5.4).
 *
 * Lists compiled from C: immediate mode, vertex arrays (dereferenced when compiled: the
 * arrays change before the call), glDrawPixels (unpacked when compiled), nested calls and
 * glCallLists with a base, each read back. Then what the C API must survive: glCallLists
 * with a NULL pointer (GL_INVALID_VALUE, never a dereference) and with n = 0, null pixel
 * pointers compiled into a list (GL_INVALID_VALUE when it executes), and a list that
 * calls itself (the nesting limit ends it).
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <string.h>

#include "check.h"

#define SIZE 8

static GLubyte pixels[SIZE * SIZE * 4];

static const GLubyte *pixel(int x, int y) {
    glFinish();
    return pixels + (y * SIZE + x) * 4;
}

static void clear(void) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

static int is(const GLubyte *p, int r, int g, int b) {
    return p[0] == r && p[1] == g && p[2] == b;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, SIZE, SIZE), "context");
    GLuint base = glGenLists(4);
    CHECK(base != 0 && glIsList(base) && glIsList(base + 3) && !glIsList(base + 4), "glGenLists");

    /* Immediate mode, nested. */
    glNewList(base + 1, GL_COMPILE);
    glColor3ub(0, 255, 0);
    glRectf(-1, -1, 0, 1);
    glEndList();
    glNewList(base, GL_COMPILE);
    glColor3ub(255, 0, 0);
    glBegin(GL_QUADS);
    glVertex2f(0, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(0, 1);
    glEnd();
    glCallList(base + 1);
    glEndList();
    clear();
    CHECK(is(pixel(6, 4), 0, 0, 0), "GL_COMPILE draws nothing");
    glCallList(base);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(6, 4), 255, 0, 0) && is(pixel(1, 4), 0, 255, 0), "nested lists");

    /* Vertex arrays, dereferenced at compile time. */
    GLfloat quad[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
    GLubyte blue[16];
    for (int i = 0; i < 4; i++) memcpy(blue + 4 * i, (const GLubyte[]){0, 0, 255, 255}, 4);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, blue);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(base + 2, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glEndList();
    memset(quad, 0, sizeof quad);
    memset(blue, 0, sizeof blue);
    clear();
    glCallList(base + 2);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(4, 4), 0, 0, 255), "arrays read when compiled");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* glDrawPixels, unpacked at compile time with the unpack modes of then. */
    GLubyte image[2 * 3] = {255, 255, 0, 0, 255, 255};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(base + 3, GL_COMPILE);
    glRasterPos2f(-1, -1);
    glDrawPixels(2, 1, GL_RGB, GL_UNSIGNED_BYTE, image);
    glEndList();
    memset(image, 0, sizeof image);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    clear();
    glCallList(base + 3);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(0, 0), 255, 255, 0) && is(pixel(1, 0), 0, 255, 255), "pixels read when compiled");

    /* glCallLists with a base and two name types. */
    const GLubyte offsets[2] = {1, 0};
    const GLubyte big_endian[2] = {0, 2};
    glListBase(base);
    clear();
    glCallLists(2, GL_UNSIGNED_BYTE, offsets);
    CHECK(is(pixel(6, 4), 255, 0, 0), "glCallLists");
    clear();
    glCallLists(1, GL_2_BYTES, big_endian);
    CHECK(is(pixel(4, 4), 0, 0, 255), "glCallLists GL_2_BYTES");
    CHECK_GL_ERROR(GL_NO_ERROR);

    /* What the C API must survive. */
    glCallLists(3, GL_UNSIGNED_BYTE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glCallLists(0, GL_UNSIGNED_BYTE, NULL);
    CHECK_GL_ERROR(GL_NO_ERROR);
    glCallLists(1, 0x1234, offsets);
    CHECK_GL_ERROR(GL_INVALID_ENUM);
    /* Null pixel pointers in a list: the error waits for the execution. */
    GLuint nulls = glGenLists(1);
    glNewList(nulls, GL_COMPILE);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glBitmap(8, 8, 0, 0, 0, 0, NULL);
    glPolygonStipple(NULL);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, NULL);
    glEndList();
    CHECK_GL_ERROR(GL_NO_ERROR);
    glCallList(nulls);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glDeleteLists(nulls, 1);
    GLuint self = glGenLists(1);
    glNewList(self, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glCallList(self);
    glEndList();
    glLoadIdentity();
    glCallList(self);
    GLint nesting = 0;
    GLfloat m[16];
    glGetIntegerv(GL_MAX_LIST_NESTING, &nesting);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    CHECK(nesting >= 64 && m[12] == (GLfloat)nesting, "self-calling list ran %g times", m[12]);
    glDeleteLists(base, 4);
    glDeleteLists(self, 1);
    CHECK(!glIsList(base) && !glIsList(self), "glDeleteLists");
    CHECK_GL_ERROR(GL_NO_ERROR);

    OSMesaDestroyContext(ctx);
    printf("display_lists: ok\n");
    return 0;
}
