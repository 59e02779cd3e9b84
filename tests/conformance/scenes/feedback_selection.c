/* Selection and feedback (GL 2.1 §5.2-§5.3): glRenderMode's return values, hit records
 * (names and window depths) and the feedback buffer of each type, with the tokens of
 * points, lines (LINE_RESET_TOKEN), polygons, bitmaps, pixel rectangles and
 * glPassThrough; polygon mode and culling; overflow; the errors and state queries.
 *
 * The logs carry the numbers: values printed to three decimals (both implementations
 * compute window coordinates in single precision, in their own order), hit depths as
 * fractions of 2^32 - 1 to five. Scenes draw triangles, not quads or clipped polygons:
 * Mesa feeds back each triangle its draw module splits a polygon into, where the spec
 * (and minigl) report the polygon whole. Nothing is rasterized in these modes, so the
 * images show only what the scenes draw in GL_RENDER mode afterwards. */
#include "util.h"

#include <stdio.h>

static void window_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SCENE_SIZE, 0, SCENE_SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static const char *token_name(GLfloat t) {
    switch ((int)t) {
    case GL_POINT_TOKEN: return "POINT";
    /* Both as LINE: Mesa 22's draw module reports GL_LINE_RESET_TOKEN for the edges of
     * polygons in GL_LINE mode only, not for the stipple resets at glBegin and between
     * GL_LINES segments that §5.3 calls for (minigl follows the spec; its Rust tests
     * check the tokens exactly). */
    case GL_LINE_TOKEN: return "LINE";
    case GL_LINE_RESET_TOKEN: return "LINE";
    case GL_POLYGON_TOKEN: return "POLYGON";
    case GL_BITMAP_TOKEN: return "BITMAP";
    case GL_DRAW_PIXEL_TOKEN: return "DRAW_PIXEL";
    case GL_COPY_PIXEL_TOKEN: return "COPY_PIXEL";
    case GL_PASS_THROUGH_TOKEN: return "PASS_THROUGH";
    default: return "?";
    }
}

/* Values per vertex of each feedback type. */
static int vertex_values(GLenum type) {
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12;
    }
}

/* Logs a feedback buffer of `n` values token by token. */
static void log_feedback(const GLfloat *b, int n, GLenum type) {
    int per = vertex_values(type);
    int i = 0;
    while (i < n) {
        GLfloat t = b[i++];
        int vertices = 0;
        char line[2048];
        int len = snprintf(line, sizeof line, "  %s", token_name(t));
        switch ((int)t) {
        case GL_POINT_TOKEN: case GL_BITMAP_TOKEN: case GL_DRAW_PIXEL_TOKEN: case GL_COPY_PIXEL_TOKEN:
            vertices = 1;
            break;
        case GL_LINE_TOKEN: case GL_LINE_RESET_TOKEN:
            vertices = 2;
            break;
        case GL_POLYGON_TOKEN:
            vertices = (int)b[i++];
            len += snprintf(line + len, sizeof line - len, " %d", vertices);
            break;
        case GL_PASS_THROUGH_TOKEN:
            len += snprintf(line + len, sizeof line - len, " %.3f", b[i++]);
            break;
        default:
            log_text("%s (%.3f), stopping", line, t);
            return;
        }
        for (int v = 0; v < vertices && i + per <= n; v++) {
            len += snprintf(line + len, sizeof line - len, " |");
            for (int k = 0; k < per; k++)
                len += snprintf(line + len, sizeof line - len, " %.3f", b[i++] + 0.0f);
        }
        log_text("%s", line);
    }
}

/* A point, an independent line, a line strip and a loop, two triangles with colours
 * and texture coordinates, and a pass-through marker between them. */
static void basic_geometry(void) {
    glColor4f(1, 0.5f, 0.25f, 1);
    glTexCoord4f(0.25f, 0.5f, 0.75f, 1);
    glBegin(GL_POINTS);
    glVertex3f(10.5f, 20.25f, 0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(4, 4);
    glVertex2f(60, 8);
    glVertex2f(8, 60);
    glVertex2f(12, 100);
    glEnd();
    glPassThrough(42.0f);
    glBegin(GL_LINE_STRIP);
    glColor3f(0, 1, 0);
    glVertex2f(20, 20);
    glColor3f(0, 0, 1);
    glVertex2f(40, 30);
    glVertex3f(60, 20, -0.5f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(70, 70);
    glVertex2f(90, 70);
    glVertex2f(80, 90);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glTexCoord2f(0, 0);
    glVertex3f(10, 10, 0.25f);
    glColor3f(0, 1, 0);
    glTexCoord2f(1, 0);
    glVertex3f(100, 10, 0);
    glColor3f(0, 0, 1);
    glTexCoord2f(0, 1);
    glVertex3f(10, 100, -0.25f);
    glEnd();
}

static void feedback_of_type(GLenum type, const char *label) {
    static GLfloat buffer[4096];
    window_ortho();
    glFeedbackBuffer(4096, type, buffer);
    log_error("glFeedbackBuffer");
    log_text("%s: enter %d", label, glRenderMode(GL_FEEDBACK));
    log_integers("render mode", GL_RENDER_MODE, 1);
    basic_geometry();
    int n = glRenderMode(GL_RENDER);
    log_text("%s: %d values", label, n);
    log_feedback(buffer, n, type);
    log_error("after");
}

SCENE(feedback_2d, "feedback", EXACT) {
    feedback_of_type(GL_2D, "2D");
}

SCENE(feedback_3d, "feedback", EXACT) {
    feedback_of_type(GL_3D, "3D");
}

SCENE(feedback_3d_color, "feedback", EXACT) {
    feedback_of_type(GL_3D_COLOR, "3D_COLOR");
}

SCENE(feedback_3d_color_texture, "feedback", EXACT) {
    /* (Without a texture matrix: Mesa 22 feeds back the current texture coordinates
     * untransformed, where minigl applies the matrix as §2.11.4 says; its Rust tests
     * check that.) */
    feedback_of_type(GL_3D_COLOR_TEXTURE, "3D_COLOR_TEXTURE");
}

SCENE(feedback_4d_color_texture, "feedback", EXACT) {
    /* A perspective view, so that w is not 1. */
    static GLfloat buffer[1024];
    glFeedbackBuffer(1024, GL_4D_COLOR_TEXTURE, buffer);
    glRenderMode(GL_FEEDBACK);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glTexCoord2f(0.5f, 0.25f);
    glVertex3f(-1, -1, -2);
    glVertex3f(2, -1, -4);
    glVertex3f(0, 1.5f, -3);
    glEnd();
    glBegin(GL_POINTS);
    glVertex4f(0.5f, 0.5f, -1, 0.5f);
    glEnd();
    int n = glRenderMode(GL_RENDER);
    log_text("4D_COLOR_TEXTURE: %d values", n);
    log_feedback(buffer, n, GL_4D_COLOR_TEXTURE);
}

SCENE(feedback_lighting_and_flat_shading, "feedback", EXACT) {
    static GLfloat buffer[1024];
    window_ortho();
    glFeedbackBuffer(1024, GL_3D_COLOR, buffer);
    glRenderMode(GL_FEEDBACK);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(50, 10);
    glVertex2f(10, 50);
    glEnd();
    /* Two-sided lighting: a back face reports its back colour. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    GLfloat back[4] = {0.25f, 0.5f, 0.75f, 1};
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, -1);
    glVertex2f(60, 10);
    glVertex2f(60, 50);
    glVertex2f(100, 10);
    glEnd();
    glDisable(GL_LIGHTING);
    /* Colours are clamped. (Flat shading is left out: Mesa 22 feeds back each
     * vertex's own colour, where §2.14.7 comes before feedback; the Rust tests check
     * the provoking vertex's colour.) */
    glBegin(GL_POINTS);
    glColor4f(2, -1, 0.5f, 3);
    glVertex2f(5, 5);
    glEnd();
    int n = glRenderMode(GL_RENDER);
    log_text("%d values", n);
    log_feedback(buffer, n, GL_3D_COLOR);
}

SCENE(feedback_clipping_culling_polygon_mode, "feedback", EXACT) {
    static GLfloat buffer[2048];
    window_ortho();
    glFeedbackBuffer(2048, GL_2D, buffer);
    glRenderMode(GL_FEEDBACK);
    /* Points and lines outside or across the window. */
    glBegin(GL_POINTS);
    glVertex2f(-5, 10);
    glVertex2f(130, 10);
    glVertex2f(64, 64);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(-64, 64);
    glVertex2f(64, 64);
    glVertex2f(200, 10);
    glVertex2f(200, 100);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(-30, 20);
    glVertex2f(-10, 20);
    glVertex2f(20, 20);
    glVertex2f(30, 40);
    glEnd();
    glPassThrough(1);
    /* Culling: the clockwise triangle goes. */
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(10, 50);
    glVertex2f(50, 10);
    glVertex2f(60, 10);
    glVertex2f(100, 10);
    glVertex2f(60, 50);
    glEnd();
    glCullFace(GL_FRONT);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(10, 50);
    glVertex2f(50, 10);
    glVertex2f(60, 10);
    glVertex2f(100, 10);
    glVertex2f(60, 50);
    glEnd();
    glDisable(GL_CULL_FACE);
    glPassThrough(2);
    /* Polygon modes: lines along the edges, points. (Mesa 22 reports nothing for a
     * triangle with an edge flag off in feedback mode; the Rust tests check edge flags.) */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 70);
    glVertex2f(50, 70);
    glVertex2f(10, 110);
    glEnd();
    glPassThrough(3);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLES);
    glVertex2f(60, 70);
    glVertex2f(100, 70);
    glVertex2f(60, 110);
    glEnd();
    glPassThrough(4);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(70, 70);
    glVertex2f(70, 110);
    glVertex2f(110, 70);
    glEnd();
    int n = glRenderMode(GL_RENDER);
    log_text("%d values", n);
    log_feedback(buffer, n, GL_2D);
}

SCENE(feedback_pixel_rectangles, "feedback", EXACT) {
    static GLfloat buffer[1024];
    static const GLubyte bits[8] = {0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF};
    static const GLubyte pixels[4 * 4 * 4] = {0};
    window_ortho();
    glFeedbackBuffer(1024, GL_3D_COLOR_TEXTURE, buffer);
    glRenderMode(GL_FEEDBACK);
    glColor3f(0.5f, 0.25f, 1);
    glTexCoord2f(0.5f, 0.5f);
    glRasterPos3f(20, 30, 0.5f);
    glBitmap(8, 8, 0, 0, 10, 5, bits);
    glBitmap(8, 8, 0, 0, 10, 5, bits);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    glWindowPos2i(100, 110);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    /* An invalid raster position reports nothing. */
    glRasterPos2f(-10, -10);
    glBitmap(8, 8, 0, 0, 1, 1, bits);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    int n = glRenderMode(GL_RENDER);
    log_text("%d values", n);
    log_feedback(buffer, n, GL_3D_COLOR_TEXTURE);
    log_floats("raster position", GL_CURRENT_RASTER_POSITION, 4);
    /* Nothing was drawn: the window is still clear where the bitmaps would be. */
    log_read_pixels("window", 20, 30, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, 16);
}

SCENE(feedback_overflow_and_errors, "feedback", EXACT) {
    static GLfloat buffer[64];
    for (int i = 0; i < 64; i++) buffer[i] = -7;
    window_ortho();
    log_integers("render mode", GL_RENDER_MODE, 1);
    log_integers("initial size, type", GL_FEEDBACK_BUFFER_SIZE, 1);
    log_integers("initial type", GL_FEEDBACK_BUFFER_TYPE, 1);
    glFeedbackBuffer(-1, GL_2D, buffer);
    log_error("negative size");
    glFeedbackBuffer(10, GL_RGB, buffer);
    log_error("bad type");
    log_text("bad mode: %d", glRenderMode(GL_POINT));
    log_error("bad mode");
    glFeedbackBuffer(10, GL_3D, buffer);
    log_integers("size", GL_FEEDBACK_BUFFER_SIZE, 1);
    log_integers("type", GL_FEEDBACK_BUFFER_TYPE, 1);
    void *p = NULL;
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    log_text("pointer is the buffer: %d", p == (void *)buffer);
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(10, GL_3D, buffer);
    log_error("glFeedbackBuffer in feedback mode");
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(50, 10);
    glVertex2f(10, 50);
    glEnd();
    glPassThrough(5);
    glBegin(GL_POINTS);
    glPassThrough(6);
    glEnd();
    log_error("glPassThrough in glBegin");
    log_text("overflow: %d", glRenderMode(GL_RENDER));
    char line[1024];
    int len = 0;
    for (int i = 0; i < 12; i++) len += snprintf(line + len, sizeof line - len, " %.3f", buffer[i]);
    log_text("buffer:%s", line);
    /* Exactly full is no overflow. */
    glFeedbackBuffer(3, GL_2D, buffer);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(3, 4);
    glEnd();
    log_text("exactly full: %d", glRenderMode(GL_RENDER));
    /* Leaving render mode returns 0; GL_RENDER again too. */
    log_text("render to render: %d", glRenderMode(GL_RENDER));
    /* glPassThrough outside feedback mode is ignored. */
    glPassThrough(9);
    log_error("glPassThrough in render mode");
    /* Drawing in feedback mode draws nothing, clears included. */
    glFeedbackBuffer(64, GL_2D, buffer);
    glRenderMode(GL_FEEDBACK);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glRectf(0, 0, 64, 64);
    glRenderMode(GL_RENDER);
    glColor3f(0, 0, 1);
    glRectf(64, 64, 128, 128);
}

/* Selection: four objects at known depths under a name stack. */
static void log_hits(const GLuint *b, int hits) {
    int i = 0;
    for (int h = 0; h < hits; h++) {
        GLuint names = b[i++];
        double zmin = b[i++] / 4294967295.0, zmax = b[i++] / 4294967295.0;
        char line[1024];
        int len = snprintf(line, sizeof line, "  hit %d: %u names, z %.5f..%.5f:", h, names, zmin, zmax);
        for (GLuint k = 0; k < names; k++) len += snprintf(line + len, sizeof line - len, " %u", b[i++]);
        log_text("%s", line);
    }
}

SCENE(select_hit_records, "feedback", EXACT) {
    static GLuint buffer[256];
    window_ortho();
    glSelectBuffer(256, buffer);
    log_integers("selection size", GL_SELECTION_BUFFER_SIZE, 1);
    log_text("enter: %d", glRenderMode(GL_SELECT));
    log_integers("render mode", GL_RENDER_MODE, 1);
    glInitNames();
    glPushName(1);
    /* A triangle spanning z from 0.25 to 0.75 in window depth. */
    glBegin(GL_TRIANGLES);
    glVertex3f(10, 10, 0.5f);
    glVertex3f(50, 10, 0);
    glVertex3f(10, 50, -0.5f);
    glEnd();
    glPushName(2);
    glBegin(GL_POINTS);
    glVertex3f(64, 64, 0.8f);
    glEnd();
    /* Outside the window: no hit. */
    glLoadName(3);
    glBegin(GL_LINES);
    glVertex2f(-10, -10);
    glVertex2f(-20, 50);
    glEnd();
    glLoadName(4);
    /* A line clipped by the near plane: its depth at the clip point. */
    glBegin(GL_LINES);
    glVertex3f(20, 90, 0.6f);
    glVertex3f(40, 90, 3.0f);
    glEnd();
    log_integers("name stack depth", GL_NAME_STACK_DEPTH, 1);
    glPopName();
    glPopName();
    /* A valid raster position is a hit too. */
    glPushName(5);
    glRasterPos3f(30, 30, -0.2f);
    glPopName();
    /* Culled: no hit. */
    glPushName(6);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(10, 50);
    glVertex2f(50, 10);
    glEnd();
    glDisable(GL_CULL_FACE);
    /* A hit with the name stack empty. */
    glInitNames();
    glRectf(100, 100, 110, 110);
    int hits = glRenderMode(GL_RENDER);
    log_text("hits: %d", hits);
    log_hits(buffer, hits);
    log_integers("name stack depth after", GL_NAME_STACK_DEPTH, 1);
    glRectf(40, 40, 80, 80);
}

SCENE(select_name_stack_errors, "feedback", EXACT) {
    static GLuint buffer[16];
    window_ortho();
    log_integers("max name stack depth", GL_MAX_NAME_STACK_DEPTH, 1);
    /* Outside selection mode the name commands are ignored. */
    glPushName(1);
    glLoadName(2);
    glPopName();
    glPopName();
    log_error("outside select");
    log_integers("depth outside", GL_NAME_STACK_DEPTH, 1);
    glSelectBuffer(-1, buffer);
    log_error("negative size");
    glSelectBuffer(16, buffer);
    glRenderMode(GL_SELECT);
    glSelectBuffer(16, buffer);
    log_error("glSelectBuffer in select mode");
    glLoadName(1);
    log_error("glLoadName on an empty stack");
    glPopName();
    log_error("glPopName on an empty stack");
    for (int i = 0; i < 64; i++) glPushName(i);
    log_error("64 pushes");
    log_integers("depth", GL_NAME_STACK_DEPTH, 1);
    glPushName(64);
    log_error("65th push");
    log_integers("depth after overflow", GL_NAME_STACK_DEPTH, 1);
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    log_error("glPushName in glBegin");
    glInitNames();
    /* Hits that overflow the 16-value buffer: each record is 3 + names values. */
    for (int i = 0; i < 4; i++) {
        glPushName(10 + i);
        glPushName(20 + i);
        glBegin(GL_POINTS);
        glVertex2f(10 + i, 10);
        glEnd();
        glPopName();
        glPopName();
    }
    log_text("overflow: %d", glRenderMode(GL_RENDER));
    char line[512];
    int len = 0;
    for (int i = 0; i < 16; i++) len += snprintf(line + len, sizeof line - len, " %u", buffer[i] > 1000 ? 1000 : buffer[i]);
    log_text("buffer (depths as 1000):%s", line);
    /* Without a hit, nothing is written and the result is 0. */
    glRenderMode(GL_SELECT);
    glPushName(1);
    log_text("no hits: %d", glRenderMode(GL_RENDER));
}
