/*
 * vertex_arrays.c: vertex arrays through the C ABI (GL 2.1 §2.8–2.9).
 *
 * A quad drawn from client arrays with glDrawArrays, from buffer objects with
 * glDrawElements (indices at an offset), through a vertex array object, and with
 * glMultiDrawElements and glArrayElement; each read back. Then the draws the C API
 * must survive: null client pointers for an enabled array or for indices, a mapped
 * buffer, indices past the end of the buffers, NULL arrays of counts and pointers.
 * Each is a GL error, never a dereference: the program passing is the check.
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
    static const GLfloat quad[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
    static const GLubyte red[16] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};

    /* Client arrays. */
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, red);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    clear();
    glDrawArrays(GL_QUADS, 0, 4);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(3, 3), 255, 0, 0), "glDrawArrays from client memory");
    GLvoid *p = NULL;
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    CHECK(p == red, "glGetPointerv");

    /* Buffer objects: positions and indices. */
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    static const GLushort indices[8] = {7, 0, 1, 2, 9, 9, 9, 9};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0, 1, 0);
    clear();
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, (const GLvoid *)2);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(6, 1), 0, 255, 0) && is(pixel(1, 6), 0, 0, 0), "glDrawElements from buffers");

    /* glMultiDrawElements from the element buffer: both halves. */
    GLsizei counts[2] = {3, 3};
    const GLvoid *offsets[2] = {(const GLvoid *)2, (const GLvoid *)8};
    static const GLushort second[3] = {0, 2, 3};
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 8, sizeof second, second);
    clear();
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, offsets, 2);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(6, 1), 0, 255, 0) && is(pixel(1, 6), 0, 255, 0), "glMultiDrawElements");

    /* Errors, never dereferences. */
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    glDrawArrays(GL_QUADS, 0, 4);
    CHECK_GL_ERROR(GL_INVALID_OPERATION);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glDrawArrays(GL_QUADS, 0, 5);
    CHECK_GL_ERROR(GL_INVALID_OPERATION);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, (const GLvoid *)10);
    CHECK_GL_ERROR(GL_INVALID_OPERATION); /* index 9: past the vertex buffer */
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, (const GLvoid *)2);
    CHECK_GL_ERROR(GL_INVALID_OPERATION); /* past the element buffer */
    glMultiDrawArrays(GL_TRIANGLES, NULL, NULL, 2);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glMultiDrawElements(GL_TRIANGLES, NULL, GL_UNSIGNED_BYTE, NULL, 1);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glNormalPointer(GL_FLOAT, 0, NULL);
    glEnableClientState(GL_NORMAL_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    CHECK_GL_ERROR(GL_INVALID_OPERATION);
    glDisableClientState(GL_NORMAL_ARRAY);

    /* A vertex array object with its own buffers. */
    GLuint vao;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    CHECK_GL_ERROR(GL_INVALID_OPERATION);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBindVertexArray(0);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindVertexArray(vao);
    glColor3f(0, 0, 1);
    clear();
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(4, 4), 0, 0, 255), "glDrawArrays through a vertex array object");
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);

    /* glArrayElement between glBegin and glEnd, from client memory. */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, red);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    clear();
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) glArrayElement(i);
    glEnd();
    CHECK_GL_ERROR(GL_NO_ERROR);
    CHECK(is(pixel(2, 5), 255, 0, 0), "glArrayElement");

    glDeleteBuffers(2, buffers);
    OSMesaDestroyContext(ctx);
    printf("vertex_arrays: ok\n");
    return 0;
}
