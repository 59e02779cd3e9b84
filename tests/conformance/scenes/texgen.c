/* Texture coordinate generation (GL 2.1 §2.12.4, §6.1.3): glTexGen's modes on the
 * coordinates each allows, read back through feedback (GL_4D_COLOR_TEXTURE reports
 * unit 0's final coordinates), with a non-trivial modelview, normals of any length,
 * GL_NORMALIZE and GL_RESCALE_NORMAL, the texture matrix after generation, an eye
 * plane carried by the modelview current when it is given, glGetTexGen, the errors,
 * glPushAttrib, display lists and the raster position's coordinates (§2.13).
 *
 * Mesa's fixed-function vertex program generates (and applies the texture matrix to)
 * only the coordinates of units with an enabled, complete texture, so unit 0 has a
 * 1x1 texture enabled; nothing is rasterized in feedback mode, so the images stay
 * clear. Values are logged to four decimals (both implementations compute in single
 * precision, in their own order), NaN as "nan", values within 0.00005 of 0 as 0. Left out: the scalar forms given a
 * plane name (glTexGenf(GL_S, GL_OBJECT_PLANE, v)), which Mesa 22 takes as the plane
 * (v, 0, 0, 0) where GL 2.1 names only GL_TEXTURE_GEN_MODE for them and minigl reports
 * GL_INVALID_ENUM (its Rust tests check that). */
#include "util.h"

#include <math.h>
#include <stdio.h>

static GLfloat feedback[4096];

/* Unit 0 textured, so that Mesa generates its coordinates; an ortho view that holds
 * every point (eye coordinates within ±10). */
static void setup(void) {
    static const GLubyte texel[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10, 10, -10, 10, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void start(void) {
    glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, feedback);
    glRenderMode(GL_FEEDBACK);
}

static int format(char *out, size_t size, GLfloat v) {
    if (isnan(v)) return snprintf(out, size, " nan");
    /* Zero whatever its sign or last bits: the two round differently around it. */
    if (fabsf(v) < 0.00005f) v = 0;
    return snprintf(out, size, " %.4f", v);
}

/* Ends feedback mode and logs each point's s, t, r, q. */
static void finish(const char *label) {
    int n = glRenderMode(GL_RENDER);
    log_text("%s: %d values", label, n);
    for (int i = 0; i + 13 <= n; i += 13) {
        char line[256];
        int len = snprintf(line, sizeof line, "  %s", (int)feedback[i] == GL_POINT_TOKEN ? "POINT" : "?");
        for (int k = 9; k < 13; k++) len += format(line + len, sizeof line - len, feedback[i + k]);
        log_text("%s", line);
    }
    log_error(label);
}

static void point(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
    glBegin(GL_POINTS);
    glVertex4f(x, y, z, w);
    glEnd();
}

/* Points with several normals, some not of unit length. */
static void lit_points(void) {
    glNormal3f(0, 0, 1);
    point(3, 0, -4, 1);
    point(-1, 2, -3, 1);
    glNormal3f(0, 3, 4);
    point(1, 1, -5, 1);
    point(2, -2, 1, 2);
    glNormal3f(-0.5f, 0.25f, 2);
    point(0.5f, 4, -2, 1);
    glNormal3f(1, 1, 0);
    point(-3, -1, -6, 1);
}

static void log_planes(const char *label) {
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const char *names = "STRQ";
    for (int c = 0; c < 4; c++) {
        GLint mode = 0;
        GLfloat object[4] = {-9, -9, -9, -9}, eye[4] = {-9, -9, -9, -9};
        glGetTexGeniv(coords[c], GL_TEXTURE_GEN_MODE, &mode);
        glGetTexGenfv(coords[c], GL_OBJECT_PLANE, object);
        glGetTexGenfv(coords[c], GL_EYE_PLANE, eye);
        char line[256];
        int len = snprintf(line, sizeof line, "%s %c: mode 0x%04X object", label, names[c], mode);
        for (int k = 0; k < 4; k++) len += format(line + len, sizeof line - len, object[k]);
        len += snprintf(line + len, sizeof line - len, " eye");
        for (int k = 0; k < 4; k++) len += format(line + len, sizeof line - len, eye[k]);
        log_text("%s", line);
    }
    log_error(label);
}

static void modelview_a(void) {
    glLoadIdentity();
    glTranslatef(1, -0.5f, -2);
    glRotatef(30, 0.3f, 1, 0.2f);
}

static void modelview_b(void) {
    glLoadIdentity();
    glRotatef(-45, 0, 0, 1);
    glScalef(1.5f, 1.5f, 1.5f);
    glTranslatef(0.5f, 0, 1);
}

SCENE(texgen_object_and_eye_linear, "texgen", EXACT) {
    setup();
    static const GLfloat planes[4][4] = {
        {1, 0.5f, 0, 0.25f}, {0, 2, -1, 1}, {0.5f, 0.5f, 0.5f, 0}, {0, 0, 0.25f, 1}};
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    modelview_a();
    for (int c = 0; c < 4; c++) {
        glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(coords[c], GL_OBJECT_PLANE, planes[c]);
    }
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    log_planes("object linear");
    start();
    lit_points();
    finish("object linear");
    /* Eye planes given under modelview A, drawn under A and then under B. */
    for (int c = 0; c < 4; c++) {
        glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[c], GL_EYE_PLANE, planes[c]);
    }
    log_planes("eye linear under A");
    start();
    lit_points();
    finish("eye linear under A");
    modelview_b();
    log_planes("eye linear, then B");
    start();
    lit_points();
    finish("eye linear under B");
    /* Only S and Q generated: T and R come from the attribute. */
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glTexCoord4f(0.125f, 0.25f, 0.375f, 0.5f);
    start();
    lit_points();
    finish("S and Q only");
    /* The texture matrix applies after generation. */
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, -0.25f, 0);
    glRotatef(20, 0, 0, 1);
    glScalef(2, 0.5f, 1);
    glMatrixMode(GL_MODELVIEW);
    start();
    lit_points();
    finish("with a texture matrix");
    /* Double and integer forms. */
    static const GLdouble dplane[4] = {0.5, -1.5, 2, 0.75};
    static const GLint iplane[4] = {1, 2, -3, 4};
    glTexGendv(GL_S, GL_EYE_PLANE, dplane);
    glTexGeniv(GL_T, GL_OBJECT_PLANE, iplane);
    glTexGend(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenf(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    log_error("sphere map on R");
    log_planes("d and i forms");
    GLint ints[4] = {0};
    GLdouble doubles[4] = {0};
    glGetTexGeniv(GL_T, GL_OBJECT_PLANE, ints);
    glGetTexGendv(GL_S, GL_OBJECT_PLANE, doubles);
    log_text("glGetTexGeniv T object: %d %d %d %d", ints[0], ints[1], ints[2], ints[3]);
    log_text("glGetTexGendv S object: %.4f %.4f %.4f %.4f", doubles[0], doubles[1], doubles[2],
             doubles[3]);
}

/* Sphere map (S, T), reflection map and normal map (S, T, R) under `label`. */
static void map_modes(const char *label, GLenum s, GLenum t, GLenum r) {
    char what[128];
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, s);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, t);
    if (r) glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, r);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    if (r)
        glEnable(GL_TEXTURE_GEN_R);
    else
        glDisable(GL_TEXTURE_GEN_R);
    glTexCoord4f(0.125f, 0.25f, 0.375f, 0.5f);
    static const char *scalings[3] = {"plain", "normalize", "rescale"};
    for (int scaling = 0; scaling < 3; scaling++) {
        if (scaling == 1) glEnable(GL_NORMALIZE);
        if (scaling == 2) {
            glDisable(GL_NORMALIZE);
            glEnable(GL_RESCALE_NORMAL);
        }
        for (int m = 0; m < 2; m++) {
            if (m == 0)
                modelview_a();
            else
                modelview_b();
            start();
            lit_points();
            snprintf(what, sizeof what, "%s, %s, modelview %c", label, scalings[scaling], "AB"[m]);
            finish(what);
        }
    }
    glDisable(GL_RESCALE_NORMAL);
    /* Through a texture matrix. */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.25f, 0.5f, -0.5f);
    glRotatef(60, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    start();
    lit_points();
    snprintf(what, sizeof what, "%s, texture matrix", label);
    finish(what);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

SCENE(texgen_sphere_map, "texgen", EXACT) {
    setup();
    map_modes("sphere map", GL_SPHERE_MAP, GL_SPHERE_MAP, 0);
    /* w other than 1: u is the eye position's direction. A negative w under a
     * projection that turns it positive again. */
    glLoadIdentity();
    glNormal3f(0.2f, 0.1f, 1);
    start();
    point(2, 1, -4, 2);
    point(2, 1, -4, 0.5f);
    /* Projection diag(-0.1, -0.1, -0.1, -1): eye w = -1 becomes clip w = 1. */
    static const GLfloat minus_w[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glScalef(-0.1f, -0.1f, -0.1f);
    glMultMatrixf(minus_w);
    glMatrixMode(GL_MODELVIEW);
    point(2, 1, -4, -1);
    finish("w not 1");
}

SCENE(texgen_reflection_and_normal_map, "texgen", EXACT) {
    setup();
    map_modes("reflection map", GL_REFLECTION_MAP, GL_REFLECTION_MAP, GL_REFLECTION_MAP);
    map_modes("normal map", GL_NORMAL_MAP, GL_NORMAL_MAP, GL_NORMAL_MAP);
    /* Mixed: S sphere, T normal, R reflection, Q object linear. */
    static const GLfloat q_plane[4] = {0, 0, 1, 2};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, q_plane);
    glEnable(GL_TEXTURE_GEN_Q);
    glEnable(GL_NORMALIZE);
    modelview_b();
    start();
    lit_points();
    finish("mixed");
}

SCENE(texgen_degenerate_vectors, "texgen", EXACT) {
    setup();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glTexCoord4f(0.125f, 0.25f, 0.375f, 0.5f);
    start();
    /* A vertex at the eye: u has no direction. */
    glNormal3f(0, 0, 1);
    point(0, 0, 0, 1);
    /* r = (0, 0, -1): m = 0. */
    glNormal3f(1, 0, 0);
    point(0, 0, -3, 1);
    /* A zero normal, plain. */
    glNormal3f(0, 0, 0);
    point(1, 2, -3, 1);
    finish("degenerate, plain");
    glEnable(GL_NORMALIZE);
    start();
    point(1, 2, -3, 1);
    finish("zero normal, normalized");
}

SCENE(texgen_state_and_errors, "texgen", EXACT) {
    log_planes("initial");
    /* Errors leave the state as it was. */
    static const GLfloat p[4] = {1, 2, 3, 4};
    glTexGenfv(GL_S, GL_OBJECT_PLANE, p);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    log_error("set");
    glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    log_error("bad coord");
    glTexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_OBJECT_LINEAR);
    log_error("bad pname");
    glTexGenfv(GL_S, GL_TEXTURE_GEN_S, p);
    log_error("bad vector pname");
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
    log_error("bad mode");
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    log_error("sphere map on R");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    log_error("sphere map on Q");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    log_error("normal map on Q");
    glTexGenf(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    log_error("reflection map on Q");
    GLfloat out[4] = {-9, -9, -9, -9};
    glGetTexGenfv(GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_MODE, out);
    log_error("get, bad coord");
    glGetTexGenfv(GL_S, GL_TEXTURE_GEN_S, out);
    log_error("get, bad pname");
    log_text("untouched: %.1f", out[0]);
    glBegin(GL_POINTS);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, p);
    glEnd();
    log_error("in glBegin");
    log_planes("after the errors");
    /* The allowed modes per coordinate. */
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    log_error("allowed");
    /* Per unit, and in GL_TEXTURE_BIT. */
    glActiveTexture(GL_TEXTURE1);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glEnable(GL_TEXTURE_GEN_S);
    log_planes("unit 1");
    glActiveTexture(GL_TEXTURE0);
    log_planes("unit 0");
    glPushAttrib(GL_TEXTURE_BIT);
    glTranslatef(1, 2, 3);
    glTexGenfv(GL_S, GL_EYE_PLANE, p);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glEnable(GL_TEXTURE_GEN_T);
    log_planes("changed");
    glPopAttrib();
    log_planes("popped");
    log_enabled("TEXTURE_GEN_T", GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE1);
    log_enabled("unit 1 TEXTURE_GEN_S", GL_TEXTURE_GEN_S);
    glActiveTexture(GL_TEXTURE0);
    /* A display list: the eye plane is transformed when the list runs. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexGenfv(GL_R, GL_EYE_PLANE, p);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glEndList();
    log_planes("compiled");
    glLoadIdentity();
    glRotatef(90, 1, 0, 0);
    glCallList(list);
    log_planes("called");
}

/* glRasterPos generates its texture coordinates as a vertex does (§2.13). Without
 * GL_NORMALIZE and GL_RESCALE_NORMAL: Mesa 22's glRasterPos (main/rastpos.c) generates
 * from the eye normal before either, which it applies for lighting only, where minigl
 * uses the vertex stage's normal (its Rust tests check the normalized case). */
static void log_raster(const char *label) {
    GLfloat v[4] = {-9, -9, -9, -9};
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    char line[256];
    int len = snprintf(line, sizeof line, "%s:", label);
    for (int k = 0; k < 4; k++) len += format(line + len, sizeof line - len, v[k]);
    log_text("%s", line);
    log_error(label);
}

SCENE(texgen_raster_position, "texgen", EXACT) {
    setup();
    static const GLfloat plane[4] = {0.5f, 0, 2, 1};
    modelview_a();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGenfv(GL_Q, GL_EYE_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glTexCoord4f(0.125f, 0.25f, 0.375f, 0.5f);
    glNormal3f(0, 3, 4);
    glRasterPos3f(1, 2, -3);
    log_raster("all four");
    modelview_b();
    glRasterPos4f(-2, 1, 0.5f, 2);
    log_raster("modelview B");
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30, 0, 0, 1);
    glTranslatef(0.5f, 0, 0);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(0.5f, -1, 2);
    log_raster("S and R, texture matrix");
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_R);
    glRasterPos3f(0.5f, -1, 2);
    log_raster("none");
}
