/* Display lists (GL 2.1 §5.4): nested lists and the nesting limit, glCallLists with a
 * base and every name type (table 5.2), GL_COMPILE_AND_EXECUTE, lists holding state
 * changes, matrices, lighting and geometry (the classic gears), vertex arrays and
 * pixels captured at compile time, and the list state, queries and errors.
 *
 * List names are logged relative to what glGenLists returned: which names an
 * implementation hands out is its own choice. */
#include "util.h"

#include <math.h>

#define GEAR_PI 3.14159265358979f

static void pixel_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SCENE_SIZE, 0, SCENE_SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Three levels of lists, each drawing and calling the next under its own matrix and
 * colour; then a list that calls itself, drawing one small square per level, so the
 * nesting limit shows as a row of GL_MAX_LIST_NESTING squares. */
SCENE(lists_nested, "display lists", 2, 0.5, 0) {
    GLuint base = glGenLists(4);
    pixel_ortho();
    glNewList(base + 2, GL_COMPILE);
    glColor3f(0.2f, 0.4f, 1.0f);
    glRectf(0, 0, 10, 10);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glPushMatrix();
    glTranslatef(12, 0, 0);
    glColor3f(0.1f, 0.9f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(10, 0);
    glVertex2f(5, 10);
    glEnd();
    glTranslatef(12, 0, 0);
    glCallList(base + 2);
    glPopMatrix();
    glEndList();
    glNewList(base, GL_COMPILE);
    glColor3f(1.0f, 0.2f, 0.1f);
    glRectf(0, 0, 10, 10);
    glCallList(base + 1);
    glEndList();
    glTranslatef(4, 100, 0);
    glCallList(base);
    glTranslatef(0, -16, 0);
    glScalef(1.5f, 1.5f, 1);
    glCallList(base);

    /* The self-calling list: a 1 x 4 bar per level, two pixels apart, wrapping rows. */
    glLoadIdentity();
    glNewList(base + 3, GL_COMPILE);
    glColor3ub(250, 250, 0);
    glRecti(0, 0, 1, 4);
    glTranslatef(2, 0, 0);
    glCallList(base + 3);
    glEndList();
    glTranslatef(0, 10, 0);
    glCallList(base + 3);
    log_error("after the nested calls");
    log_integers("max nesting", GL_MAX_LIST_NESTING, 1);
    log_floats("modelview after the self-calling list", GL_MODELVIEW_MATRIX, 16);
}

/* 256 lists, list base + k paints cell k of a 16 x 16 grid in a colour from k; then
 * glCallLists picks cells with each name type and several list bases. */
SCENE(lists_call_lists_types_and_base, "display lists", EXACT) {
    GLuint first = glGenLists(300);
    int k;
    pixel_ortho();
    for (k = 0; k < 300; k++) {
        glNewList(first + (GLuint)k, GL_COMPILE);
        glColor3ub((GLubyte)(40 + 13 * k), (GLubyte)(255 - 7 * k), (GLubyte)(90 + 31 * k));
        glRecti(8 * (k % 16), 8 * ((k / 16) % 16), 8 * (k % 16) + 7, 8 * ((k / 16) % 16) + 7);
        glEndList();
    }
    {
        const GLbyte bytes[] = {1, 2, -1, 5};
        const GLubyte ubytes[] = {17, 18, 200};
        const GLshort shorts[] = {-2, 40};
        const GLushort ushorts[] = {33, 260};
        const GLint ints[] = {-5, 70};
        const GLuint uints[] = {80, 299};
        const GLfloat floats[] = {90.75f, 100.0f};
        const GLubyte two[] = {0, 110, 0, 120};
        const GLubyte three[] = {0, 0, 130, 0, 0, 140};
        const GLubyte four[] = {0, 0, 0, 150, 0, 0, 0, 160};
        glListBase(first + 10);
        glCallLists(4, GL_BYTE, bytes);
        glListBase(first);
        glCallLists(3, GL_UNSIGNED_BYTE, ubytes);
        glListBase(first + 20);
        glCallLists(2, GL_SHORT, shorts);
        glListBase(first);
        glCallLists(2, GL_UNSIGNED_SHORT, ushorts);
        glListBase(first + 10);
        glCallLists(2, GL_INT, ints);
        glListBase(first);
        glCallLists(2, GL_UNSIGNED_INT, uints);
        glCallLists(2, GL_FLOAT, floats);
        glCallLists(2, GL_2_BYTES, two);
        glCallLists(2, GL_3_BYTES, three);
        glCallLists(2, GL_4_BYTES, four);
        log_error("after every type");
        /* A list that calls glCallLists: the names are read when it is compiled, the
         * base when it executes. */
        {
            GLuint caller = glGenLists(1);
            GLubyte names[] = {170, 171};
            glNewList(caller, GL_COMPILE);
            glCallLists(2, GL_UNSIGNED_BYTE, names);
            glListBase(first + 10);
            glCallLists(1, GL_UNSIGNED_BYTE, names);
            glEndList();
            names[0] = 0;
            glListBase(first + 5);
            glCallList(caller);
            log_integers("base after the caller", GL_LIST_BASE, 1);
            glListBase(0);
            glCallLists(1, GL_DOUBLE, names);
            log_error("GL_DOUBLE names");
            glCallLists(-1, GL_UNSIGNED_BYTE, names);
            log_error("negative n");
        }
    }
    log_read_pixels("cell 11", 8 * 11, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, 4);
}

/* GL_COMPILE draws nothing until called; GL_COMPILE_AND_EXECUTE draws as it compiles
 * and again when called; state changes in either follow the same rule. */
SCENE(lists_compile_and_execute, "display lists", 2, 0.5, 0) {
    GLuint list = glGenLists(2);
    pixel_ortho();
    glNewList(list, GL_COMPILE);
    glColor3f(1.0f, 0.5f, 0.0f);
    glRectf(10, 10, 50, 50);
    glEndList();
    log_floats("colour after COMPILE", GL_CURRENT_COLOR, 4);
    glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
    log_integers("list mode while compiling", GL_LIST_MODE, 1);
    glColor3f(0.0f, 0.6f, 1.0f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(70, 10);
    glVertex2f(120, 10);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(120, 60);
    glVertex2f(70, 60);
    glEnd();
    /* The current colour is not logged here: Mesa leaves it at the last colour set
     * outside glBegin/glEnd until the list ends, where the spec has the batch's last
     * (white; tests/display_lists.rs checks minigl's). */
    glEndList();
    log_integers("list mode after", GL_LIST_MODE, 1);
    glTranslatef(0, 64, 0);
    glCallList(list);
    glCallList(list + 1);
    log_floats("colour after the calls", GL_CURRENT_COLOR, 4);
    log_error("end");
}

/* Brian Paul's gear from glxgears: flat-shaded teeth, a smooth inner cylinder. */
static void gear(GLfloat inner_radius, GLfloat outer_radius, GLfloat width, GLint teeth, GLfloat tooth_depth) {
    GLint i;
    GLfloat r0 = inner_radius, r1 = outer_radius - tooth_depth / 2.0f, r2 = outer_radius + tooth_depth / 2.0f;
    GLfloat angle, da = 2.0f * GEAR_PI / teeth / 4.0f, u, v, len;
    glShadeModel(GL_FLAT);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        angle = i * 2.0f * GEAR_PI / teeth;
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), width * 0.5f);
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), width * 0.5f);
        if (i < teeth) {
            glVertex3f(r0 * cosf(angle), r0 * sinf(angle), width * 0.5f);
            glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), width * 0.5f);
        }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        angle = i * 2.0f * GEAR_PI / teeth;
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), width * 0.5f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), width * 0.5f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), width * 0.5f);
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), width * 0.5f);
    }
    glEnd();
    glNormal3f(0.0f, 0.0f, -1.0f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        angle = i * 2.0f * GEAR_PI / teeth;
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), -width * 0.5f);
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), -width * 0.5f);
        if (i < teeth) {
            glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), -width * 0.5f);
            glVertex3f(r0 * cosf(angle), r0 * sinf(angle), -width * 0.5f);
        }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        angle = i * 2.0f * GEAR_PI / teeth;
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), -width * 0.5f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), -width * 0.5f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), -width * 0.5f);
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), -width * 0.5f);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < teeth; i++) {
        angle = i * 2.0f * GEAR_PI / teeth;
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), width * 0.5f);
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), -width * 0.5f);
        u = r2 * cosf(angle + da) - r1 * cosf(angle);
        v = r2 * sinf(angle + da) - r1 * sinf(angle);
        len = sqrtf(u * u + v * v);
        u /= len;
        v /= len;
        glNormal3f(v, -u, 0.0f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), width * 0.5f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), -width * 0.5f);
        glNormal3f(cosf(angle), sinf(angle), 0.0f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), width * 0.5f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), -width * 0.5f);
        u = r1 * cosf(angle + 3 * da) - r2 * cosf(angle + 2 * da);
        v = r1 * sinf(angle + 3 * da) - r2 * sinf(angle + 2 * da);
        glNormal3f(v, -u, 0.0f);
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), width * 0.5f);
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), -width * 0.5f);
        glNormal3f(cosf(angle), sinf(angle), 0.0f);
    }
    glVertex3f(r1 * cosf(0), r1 * sinf(0), width * 0.5f);
    glVertex3f(r1 * cosf(0), r1 * sinf(0), -width * 0.5f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        angle = i * 2.0f * GEAR_PI / teeth;
        glNormal3f(-cosf(angle), -sinf(angle), 0.0f);
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), -width * 0.5f);
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), width * 0.5f);
    }
    glEnd();
}

/* The gears of glxgears: three lists of materials and geometry, called under the
 * view's matrices, with culling, lighting, depth test and GL_NORMALIZE. */
SCENE(lists_gears, "display lists", 2, 1.0, 1) {
    static const GLfloat pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
    static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
    static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
    const GLfloat angle = 20.0f;
    GLuint gears = glGenLists(3);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glNewList(gears, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gear(1.0f, 4.0f, 1.0f, 20, 0.7f);
    glEndList();
    glNewList(gears + 1, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    gear(0.5f, 2.0f, 2.0f, 10, 0.7f);
    glEndList();
    glNewList(gears + 2, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    gear(1.3f, 2.0f, 0.5f, 10, 0.7f);
    glEndList();
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glCallList(gears);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gears + 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gears + 2);
    glPopMatrix();
    glPopMatrix();
    log_error("gears");
    log_floats("normal after the gears", GL_CURRENT_NORMAL, 3);
    log_integers("shade model after the gears", GL_SHADE_MODEL, 1);
}

/* A list of state changes, matrices and geometry: fog, blending, a clip plane, matrix
 * stacks, an indexed vertex-array draw (the arrays change after the compile), glDrawPixels and
 * glBitmap (the pixels and the unpack modes change after the compile), and
 * glPushAttrib / glPopAttrib around it all. */
SCENE(lists_state_matrices_arrays_pixels, "display lists", 2, 1.0, 0) {
    static GLfloat positions[8] = {0, 0, 30, 0, 30, 30, 0, 30};
    static GLubyte colors[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    static GLubyte image[4 * 4 * 3];
    static GLubyte bitmap[4] = {0xA5, 0x5A, 0xF0, 0x0F};
    static const GLdouble plane[4] = {-1.0, 0.0, 0.0, 100.0};
    static const GLubyte quad_indices[6] = {0, 1, 2, 0, 2, 3};
    GLuint list = glGenLists(1);
    int i;
    for (i = 0; i < (int)sizeof image; i++)
        image[i] = (GLubyte)(i * 20);
    pixel_ortho();
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glPushMatrix();
    glTranslatef(8, 8, 0);
    /* Triangles, not a quad: Mesa splits a compiled quad along the other diagonal
     * than an immediate one, a choice GL leaves to the implementation. */
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, quad_indices);
    glTranslatef(40, 0, 0);
    glRotatef(30, 0, 0, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.2f, 0.9f, 0.9f, 0.5f);
    glRectf(0, 0, 40, 20);
    glPopMatrix();
    glDisable(GL_BLEND);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogfv(GL_FOG_COLOR, (const GLfloat[]){0.0f, 0.0f, 1.0f, 1.0f});
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex3f(80, 80, 0.5f);
    glVertex3f(125, 80, 0.0f);
    glVertex3f(110, 125, -0.8f);
    glEnd();
    glDisable(GL_FOG);
    glRasterPos2i(10, 100);
    glPixelZoom(2.0f, 2.0f);
    glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_BYTE, image);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(30, 100);
    glBitmap(8, 4, 0, 0, 10, 0, bitmap);
    glBitmap(8, 4, 0, 0, 10, 0, bitmap);
    glPopAttrib();
    glEndList();
    /* Everything the list read changes before it is called. */
    for (i = 0; i < 8; i++)
        positions[i] = 0;
    for (i = 0; i < (int)sizeof image; i++)
        image[i] = 0;
    bitmap[0] = bitmap[1] = bitmap[2] = bitmap[3] = 0;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glDisableClientState(GL_COLOR_ARRAY);
    log_enabled("blend before", GL_BLEND);
    glCallList(list);
    glTranslatef(0, 50, 0);
    glCallList(list);
    log_error("after the calls");
    log_enabled("blend after", GL_BLEND);
    log_enabled("clip plane after", GL_CLIP_PLANE0);
    log_floats("raster position after", GL_CURRENT_RASTER_POSITION, 4);
}

/* The list state and errors of §5.4 (table 6.51). */
SCENE(lists_state_and_errors, "display lists", EXACT) {
    GLuint first;
    log_integers("initial base", GL_LIST_BASE, 1);
    log_integers("initial index", GL_LIST_INDEX, 1);
    log_integers("initial mode", GL_LIST_MODE, 1);
    first = glGenLists(3);
    log_text("GenLists(3) nonzero: %d", first != 0);
    log_text("IsList first, +2, +3: %d %d %d", glIsList(first), glIsList(first + 2), glIsList(first + 3));
    log_text("GenLists(0): %u", glGenLists(0));
    log_error("GenLists(0)");
    glGenLists(-1);
    log_error("GenLists(-1)");
    glNewList(0, GL_COMPILE);
    log_error("NewList(0)");
    glNewList(first, GL_RENDER);
    log_error("NewList(bad mode)");
    glEndList();
    log_error("EndList without NewList");
    glNewList(first, GL_COMPILE);
    log_text("index while compiling is first: %d", glIsList(first));
    {
        GLint index = 0;
        glGetIntegerv(GL_LIST_INDEX, &index);
        log_text("LIST_INDEX - first: %d", index - (GLint)first);
    }
    log_integers("mode while compiling", GL_LIST_MODE, 1);
    glNewList(first + 1, GL_COMPILE);
    log_error("NewList inside NewList");
    glEnable(0x1234); /* compiled: the error waits for execution */
    glPopMatrix();
    log_error("compiled errors");
    glEndList();
    glCallList(first);
    log_error("the list's first error");
    log_error("then");
    glDeleteLists(first, -1);
    log_error("DeleteLists(-1)");
    glDeleteLists(first + 1, 1);
    log_text("IsList after deleting +1: %d %d", glIsList(first), glIsList(first + 1));
    glListBase(7);
    glPushAttrib(GL_LIST_BIT);
    glListBase(9);
    log_integers("base inside", GL_LIST_BASE, 1);
    glPopAttrib();
    log_integers("base popped", GL_LIST_BASE, 1);
    glBegin(GL_POINTS);
    glNewList(first + 2, GL_COMPILE);
    glEnd();
    log_error("NewList inside Begin");
    glBegin(GL_POINTS);
    glCallList(first + 2);
    glEnd();
    log_error("CallList inside Begin");
    log_error("end");
}
