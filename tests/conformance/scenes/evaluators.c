/* Evaluators (GL 2.1 §5.1): Bezier curves (glMap1 + glEvalMesh1 / glEvalCoord1) and
 * patches (glMap2 + glEvalMesh2 in each mode, GL_AUTO_NORMAL under lighting), colour
 * and texture coordinate maps, rational (VERTEX_4) maps; glGetMap, the grid state, the
 * errors, and that evaluation leaves the current values alone.
 *
 * Evaluated positions differ between the implementations in the last bits (Mesa
 * evaluates by Horner's rule in single precision, minigl by de Casteljau in double), so
 * the images allow a pixel's neighbour (loose) and one 8-bit step; evaluated values are
 * logged through feedback to three decimals. */
#include "util.h"

#include <stdio.h>

static void window_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SCENE_SIZE, 0, SCENE_SIZE, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static const GLfloat curve[4][3] = {{8, 8, 0}, {30, 120, 0}, {90, -40, 0}, {120, 100, 0}};
static const GLfloat curve_colors[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};

SCENE(eval_curve_mesh_line, "evaluators", 1, 2.0, 1) {
    window_ortho();
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 4, &curve_colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(40, 0, 1);
    glEvalMesh1(GL_LINE, 0, 40);
    /* Part of the grid, as points, moved up. */
    glTranslatef(0, 10, 0);
    glPointSize(3);
    glEvalMesh1(GL_POINT, 10, 30);
    log_error("after");
}

SCENE(eval_curve_coords_strip, "evaluators", 1, 2.0, 1) {
    window_ortho();
    /* A reversed domain, a stride of 5, EvalCoord1 and EvalPoint1 in one strip. */
    GLfloat points[4 * 5];
    for (int i = 0; i < 4; i++) {
        for (int k = 0; k < 3; k++) points[i * 5 + k] = curve[i][k];
        points[i * 5 + 3] = points[i * 5 + 4] = 99;
    }
    glMap1f(GL_MAP1_VERTEX_3, 2, -2, 5, 4, points);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1, 1, 0);
    glMapGrid1f(10, -2, 0);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 20; i++) glEvalCoord1f(2 - i * 0.1f);
    for (int i = 0; i <= 10; i++) glEvalPoint1(i);
    glEnd();
    /* A rational curve: a quarter circle of radius 100 from a quadratic with w. */
    static const GLfloat arc[3][4] = {{100, 0, 0, 1}, {70.710678f, 70.710678f, 0, 0.70710678f}, {0, 100, 0, 1}};
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &arc[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glColor3f(0, 1, 1);
    glMapGrid1f(16, 0, 1);
    glEvalMesh1(GL_LINE, 0, 16);
    log_error("after");
}

/* A bicubic patch: a bump over [16, 112]^2 in window coordinates, u along x and v
 * along y, so that du x dv points to the viewer. */
static void patch(GLfloat p[4][4][3]) {
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            p[i][j][0] = 16 + 32 * i + (j == 1 ? 14 : 0) - (j == 2 ? 14 : 0);
            p[i][j][1] = 16 + 32 * j + (i == 2 ? 14 : 0);
            p[i][j][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? 40 : (i + j == 3 ? -10 : 0);
        }
}

SCENE(eval_mesh_fill_auto_normal_lit, "evaluators", 2, 2.0, 1) {
    window_ortho();
    GLfloat p[4][4][3];
    patch(p);
    /* Points stored u-major: ustride 12, vstride 3. */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &p[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat light[4] = {0.3f, 0.5f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    GLfloat diffuse[4] = {0.9f, 0.7f, 0.3f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glEnable(GL_DEPTH_TEST);
    /* A fine grid: Mesa splits each grid cell along the other diagonal (it draws
     * triangle strips), which moves the Gouraud colours of a coarse mesh by a few steps. */
    glMapGrid2f(32, 0, 1, 32, 0, 1);
    glEvalMesh2(GL_FILL, 0, 32, 0, 32);
    log_error("after");
}

SCENE(eval_mesh_line_point_colors, "evaluators", 1, 2.0, 1) {
    window_ortho();
    GLfloat p[4][4][3];
    patch(p);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &p[0][0][0]);
    static const GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    glTranslatef(4, 4, 0);
    glPointSize(2);
    glMapGrid2f(5, 0.2f, 0.8f, 5, 0.2f, 0.8f);
    glEvalMesh2(GL_POINT, 0, 5, 0, 5);
    /* (No GL_FILL mesh in polygon mode GL_LINE here: Mesa 22 draws a filled mesh as
     * triangle strips, diagonals included, where §5.1 says quad strips, which minigl
     * draws and its Rust tests check.) */
    log_error("after");
}

/* Evaluated values, through feedback. */
SCENE(eval_values_through_feedback, "evaluators", EXACT) {
    static GLfloat buffer[2048];
    window_ortho();
    glFeedbackBuffer(2048, GL_3D_COLOR_TEXTURE, buffer);
    glRenderMode(GL_FEEDBACK);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 4, &curve_colors[0][0]);
    static const GLfloat tex1[2] = {0, 1};
    static const GLfloat tex3[3][3] = {{0, 0, 0}, {1, 0.5f, 0}, {0.5f, 1, 1}};
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, tex1);
    glMap1f(GL_MAP1_TEXTURE_COORD_3, 0, 1, 3, 3, &tex3[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.25f);
    glEvalCoord1f(0.5f);
    /* The higher-dimensional texture map wins. */
    glEnable(GL_MAP1_TEXTURE_COORD_3);
    glEvalCoord1f(0.75f);
    /* Not evaluated without a vertex map. */
    glDisable(GL_MAP1_VERTEX_3);
    glEvalCoord1f(0.1f);
    glEnd();
    /* A patch with a rational vertex map and auto normals, under lighting. */
    GLfloat p[4][4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            GLfloat w = (i == 1 && j == 2) ? 2.0f : 1.0f;
            p[i][j][0] = (16 + 32 * j) * w;
            p[i][j][1] = (16 + 32 * i) * w;
            p[i][j][2] = ((i + j) % 3 - 1) * 0.3f * w;
            p[i][j][3] = w;
        }
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 16, 4, 0, 1, 4, 4, &p[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMapGrid2f(2, 0, 1, 2, 0, 1);
    glEvalMesh2(GL_POINT, 0, 2, 0, 2);
    glDisable(GL_LIGHTING);
    glDisable(GL_AUTO_NORMAL);
    /* A grid over part of the domain, EvalPoint2. (The colour is set again: Mesa 22
     * leaves the current values zeroed after an evaluation, where §5.1 leaves them
     * untouched, which minigl's Rust tests check.) */
    glColor4f(1, 1, 1, 1);
    glMapGrid2f(4, 0.5f, 1, 2, 0, 0.5f);
    glBegin(GL_POINTS);
    glEvalPoint2(1, 1);
    glEvalPoint2(4, 2);
    glEnd();
    int n = glRenderMode(GL_RENDER);
    log_text("%d values", n);
    for (int i = 0; i < n;) {
        char line[512];
        int len = snprintf(line, sizeof line, " ");
        i++; /* POINT_TOKEN */
        for (int k = 0; k < 11 && i < n; k++) len += snprintf(line + len, sizeof line - len, " %.3f", buffer[i++] + 0.0f);
        log_text("%s", line);
    }
}

static void log_map(const char *label, GLenum target, GLenum query, int n) {
    GLfloat f[64] = {0};
    GLint iv[64] = {0};
    GLdouble d[64] = {0};
    glGetMapfv(target, query, f);
    glGetMapiv(target, query, iv);
    glGetMapdv(target, query, d);
    char line[2048];
    int len = snprintf(line, sizeof line, "%s:", label);
    for (int i = 0; i < n; i++) len += snprintf(line + len, sizeof line - len, " %.4g/%d/%.4g", f[i], iv[i], d[i]);
    log_text("%s", line);
}

SCENE(eval_state_and_errors, "evaluators", EXACT) {
    log_integers("max eval order", GL_MAX_EVAL_ORDER, 1);
    log_map("initial vertex4 coeff", GL_MAP1_VERTEX_4, GL_COEFF, 4);
    log_map("initial color coeff", GL_MAP2_COLOR_4, GL_COEFF, 4);
    log_map("initial normal coeff", GL_MAP1_NORMAL, GL_COEFF, 3);
    log_map("initial index coeff", GL_MAP2_INDEX, GL_COEFF, 1);
    log_map("initial order 1", GL_MAP1_TEXTURE_COORD_2, GL_ORDER, 1);
    log_map("initial order 2", GL_MAP2_TEXTURE_COORD_2, GL_ORDER, 2);
    log_map("initial domain 2", GL_MAP2_VERTEX_3, GL_DOMAIN, 4);
    log_floats("grid1 domain", GL_MAP1_GRID_DOMAIN, 2);
    log_integers("grid1 segments", GL_MAP1_GRID_SEGMENTS, 1);
    log_floats("grid2 domain", GL_MAP2_GRID_DOMAIN, 4);
    log_integers("grid2 segments", GL_MAP2_GRID_SEGMENTS, 2);
    log_enabled("auto normal", GL_AUTO_NORMAL);
    log_enabled("map1 vertex3", GL_MAP1_VERTEX_3);

    static const GLdouble pts[] = {1.5, -2.5, 3.25, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    glMap1d(GL_MAP1_TEXTURE_COORD_2, -1, 3, 4, 3, pts);
    log_error("glMap1d");
    log_map("tex2 coeff", GL_MAP1_TEXTURE_COORD_2, GL_COEFF, 6);
    log_map("tex2 order", GL_MAP1_TEXTURE_COORD_2, GL_ORDER, 1);
    log_map("tex2 domain", GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN, 2);
    glMap2d(GL_MAP2_NORMAL, 0, 2, 3, 2, 1, -1, 6, 2, pts);
    log_error("glMap2d");
    log_map("normal2 coeff", GL_MAP2_NORMAL, GL_COEFF, 12);
    log_map("normal2 order", GL_MAP2_NORMAL, GL_ORDER, 2);
    log_map("normal2 domain", GL_MAP2_NORMAL, GL_DOMAIN, 4);

    /* Errors leave the map as it was. */
    static const GLfloat fp[64] = {0};
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 1, 1, 2, 2, fp);
    log_error("u1 == u2");
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 0, fp);
    log_error("order 0");
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 31, fp);
    log_error("order 31");
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 1, 2, fp);
    log_error("stride < k");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, fp);
    log_error("map1 with a map2 target");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 0, 6, 2, fp);
    log_error("v1 == v2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, fp);
    log_error("vstride < k");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 40, fp);
    log_error("vorder 40");
    glMap2f(GL_TEXTURE_2D, 0, 1, 3, 2, 0, 1, 6, 2, fp);
    log_error("bad target");
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, fp);
    glEnd();
    log_error("glMap1f in glBegin");
    log_map("tex2 coeff still", GL_MAP1_TEXTURE_COORD_2, GL_COEFF, 6);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, (GLfloat[4]){0});
    log_error("glGetMap bad query");
    glGetMapfv(GL_TEXTURE_2D, GL_COEFF, (GLfloat[4]){0});
    log_error("glGetMap bad target");

    glMapGrid1f(0, 0, 1);
    log_error("grid1 0 segments");
    glMapGrid2f(3, 0, 1, -1, 0, 1);
    log_error("grid2 negative segments");
    glMapGrid1d(7, 0.5, -0.5);
    glMapGrid2d(3, 0.25, 0.75, 5, 1, 2);
    log_floats("grid1 domain", GL_MAP1_GRID_DOMAIN, 2);
    log_integers("grid1 segments", GL_MAP1_GRID_SEGMENTS, 1);
    log_floats("grid2 domain", GL_MAP2_GRID_DOMAIN, 4);
    log_integers("grid2 segments", GL_MAP2_GRID_SEGMENTS, 2);
    glEvalMesh1(GL_FILL, 0, 1);
    log_error("EvalMesh1 FILL");
    glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1);
    log_error("EvalMesh2 bad mode");
    glBegin(GL_POINTS);
    glEvalMesh1(GL_POINT, 0, 1);
    glEnd();
    log_error("EvalMesh1 in glBegin");

    /* GL_EVAL_BIT: the enables and the grids. */
    glPushAttrib(GL_EVAL_BIT);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid1f(2, 0, 1);
    glPopAttrib();
    log_enabled("auto normal after pop", GL_AUTO_NORMAL);
    log_enabled("map2 vertex4 after pop", GL_MAP2_VERTEX_4);
    log_integers("grid1 segments after pop", GL_MAP1_GRID_SEGMENTS, 1);
    /* The maps themselves are in no group. */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glMap1d(GL_MAP1_TEXTURE_COORD_2, 5, 6, 2, 1, pts);
    glPopAttrib();
    log_map("tex2 domain after pop", GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN, 2);
    log_error("end");
}
