/* Texture targets and special sampling paths (GL 2.1 §3.8): 1D, 3D and cube map
 * textures, the target priority of a unit (cube map > 3D > 2D > 1D, §3.8.15), depth
 * textures with comparison (§3.8.14) including a small shadow map, copies from the
 * framebuffer then sampled, point sprites (§3.3.1), and texturing in the fragment
 * order: lines with a 1D texture, then colour sum and fog after texturing (§3.9, §3.10).
 *
 * Rules as in texture_sampling.c: 1 step for NEAREST on screen-aligned quads, 3 for
 * LINEAR; loose mode and 1% where coverage of lines and points, or a cube map face
 * boundary running through the picture, is left to the implementation.
 *
 * Left out:
 * - cube maps through texture coordinate generation (GL_NORMAL_MAP,
 *   GL_REFLECTION_MAP): minigl's header has no glTexGen yet.
 * - an incomplete texture on the highest-priority enabled target: §3.8.15 disables the
 *   unit, but Mesa falls back to the next enabled target whose texture is complete
 *   (an incomplete cube map over a complete 2D texture samples the 2D one). */
#include "texture_util.h"

static void begin_scene(void) {
    paint_rgba(0, 0, SCENE_SIZE, SCENE_SIZE, 24, 24, 28, 255);
    glDisable(GL_SCISSOR_TEST);
    pixel_ortho();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor3f(1, 1, 1);
}

/* An 8-texel 1D texture of distinct colours. */
static void texture_1d(GLuint name) {
    GLubyte texels[8 * 4];
    for (int i = 0; i < 8; i++)
        distinct_texel(i, i % 3, 8, 3, texels + i * 4);
    glBindTexture(GL_TEXTURE_1D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

/* 1D textures: s across [0, 1] at 8 pixels per texel (t varies and is ignored), then
 * s across [-1.5, 2.5] at 2 pixels per texel with REPEAT, MIRRORED_REPEAT,
 * CLAMP_TO_EDGE and CLAMP_TO_BORDER (border magenta). */
static void scene_1d(GLenum filter) {
    static const GLenum modes[4] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
    static const GLfloat border[4] = {200 / 255.0f, 20 / 255.0f, 180 / 255.0f, 1.0f};
    begin_scene();
    glEnable(GL_TEXTURE_1D);
    texture_1d(1);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border);
    tex_quad(32, 88, 96, 124, 0, -3, 1, 5);
    for (int k = 0; k < 4; k++) {
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, (GLint)modes[k]);
        tex_quad(32, (float)(64 - k * 20), 96, (float)(80 - k * 20), -1.5f, 0, 2.5f, 1);
    }
}

SCENE(textarget_1d_nearest, "texture targets", 1, 0.0, 0) {
    scene_1d(GL_NEAREST);
}

SCENE(textarget_1d_linear, "texture targets", 3, 0.0, 0) {
    scene_1d(GL_LINEAR);
}

/* A 2 x 2 x 4 3D texture, each slice one colour (red, green, blue, yellow). */
static void texture_3d(GLuint name) {
    static const GLubyte slice_colours[4][4] = {{230, 40, 40, 255}, {40, 200, 60, 255}, {50, 80, 230, 255}, {240, 220, 40, 255}};
    GLubyte texels[2 * 2 * 4 * 4];
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 4; k++)
            for (int c = 0; c < 4; c++)
                texels[(r * 4 + k) * 4 + c] = slice_colours[r][c];
    glBindTexture(GL_TEXTURE_3D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

/* A quad [x0, x1) x [y0, y1) with r running from r0 (left) to r1 (right), s and t
 * constant inside the texture. */
static void r_quad(float x0, float y0, float x1, float y1, float r0, float r1) {
    glBegin(GL_QUADS);
    glTexCoord3f(0.5f, 0.5f, r0);
    glVertex2f(x0, y0);
    glTexCoord3f(0.5f, 0.5f, r1);
    glVertex2f(x1, y0);
    glTexCoord3f(0.5f, 0.5f, r1);
    glVertex2f(x1, y1);
    glTexCoord3f(0.5f, 0.5f, r0);
    glVertex2f(x0, y1);
    glEnd();
}

/* 3D textures: the r coordinate picks slices. Top row: r at each slice centre, then
 * r = 0.3 and 0.6 (between slices); then r across [0, 1] at 16 pixels per slice with
 * CLAMP_TO_EDGE on R, and across [-1, 2] with REPEAT and MIRRORED_REPEAT. */
static void scene_3d(GLenum filter) {
    begin_scene();
    glEnable(GL_TEXTURE_3D);
    texture_3d(1);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    static const float rs[6] = {0.125f, 0.375f, 0.625f, 0.875f, 0.3f, 0.6f};
    for (int k = 0; k < 6; k++)
        r_quad((float)(4 + k * 20), 104, (float)(20 + k * 20), 120, rs[k], rs[k]);
    r_quad(32, 76, 96, 96, 0, 1);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    r_quad(16, 44, 112, 64, -1, 2);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
    r_quad(16, 12, 112, 32, -1, 2);
}

SCENE(textarget_3d_nearest, "texture targets", 1, 0.0, 0) {
    scene_3d(GL_NEAREST);
}

SCENE(textarget_3d_linear, "texture targets", 3, 0.0, 0) {
    scene_3d(GL_LINEAR);
}

/* A cube map with a 2 x 2 image per face: the face's hue at four brightnesses
 * (texel (0, 0) darkest, then (1, 0), (0, 1), (1, 1) full), so each face shows its
 * orientation too. Faces in the order +X, -X, +Y, -Y, +Z, -Z: red, cyan, green,
 * magenta, blue, yellow. */
static void cube_texture(GLuint name) {
    static const GLubyte hues[6][3] = {{250, 50, 40}, {40, 230, 230}, {60, 240, 60}, {230, 50, 230}, {60, 90, 250}, {250, 230, 40}};
    static const int brightness[4] = {90, 150, 200, 255};
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; f++) {
        GLubyte texels[16];
        for (int k = 0; k < 4; k++) {
            for (int c = 0; c < 3; c++)
                texels[k * 4 + c] = (GLubyte)(hues[f][c] * brightness[k] / 255);
            texels[k * 4 + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

/* A quad whose corner directions are given (lower left, lower right, upper right,
 * upper left). */
static void direction_quad(float x0, float y0, float x1, float y1, const float d[4][3]) {
    glBegin(GL_QUADS);
    glTexCoord3fv(d[0]);
    glVertex2f(x0, y0);
    glTexCoord3fv(d[1]);
    glVertex2f(x1, y0);
    glTexCoord3fv(d[2]);
    glVertex2f(x1, y1);
    glTexCoord3fv(d[3]);
    glVertex2f(x0, y1);
    glEnd();
}

/* Each face on its own 32 x 32 quad (top row +X, -X, +Y; bottom row -Y, +Z, -Z): the
 * major axis fixed, the other two components running over [-0.8, 0.8] across and up
 * the quad, so the face's four texels show in the orientation of GL 2.1 table 3.19.
 * Below, a constant direction per small quad, and the same faces with unnormalised,
 * longer direction vectors. */
SCENE(textarget_cube_faces, "texture targets", 1, 0.0, 0) {
    begin_scene();
    glEnable(GL_TEXTURE_CUBE_MAP);
    cube_texture(1);
    const float a = 0.8f;
    for (int f = 0; f < 6; f++) {
        float m = f % 2 ? -1.0f : 1.0f;
        int axis = f / 2;
        float d[4][3];
        const float across[4] = {-a, a, a, -a}, up[4] = {-a, -a, a, a};
        for (int k = 0; k < 4; k++) {
            d[k][axis] = m;
            d[k][(axis + 1) % 3] = across[k];
            d[k][(axis + 2) % 3] = up[k];
        }
        float x = (float)(4 + (f % 3) * 42), y = (float)(88 - (f / 3) * 40);
        direction_quad(x, y, x + 32, y + 32, d);
    }
    static const float constants[6][3] = {{3, 0.5f, -0.4f}, {-2, -0.3f, 0.7f}, {0.2f, 5, 0.1f}, {-0.6f, -1, 0.3f}, {0.1f, -0.2f, 0.5f}, {0.4f, 0.3f, -7}};
    for (int k = 0; k < 6; k++) {
        glBegin(GL_QUADS);
        glTexCoord3fv(constants[k]);
        glVertex2i(4 + k * 20, 8);
        glVertex2i(20 + k * 20, 8);
        glVertex2i(20 + k * 20, 40);
        glVertex2i(4 + k * 20, 40);
        glEnd();
    }
}

/* Quads whose corner directions point at different faces: the centre of the left one
 * at +Z, of the right one at -Z, the sides at ±X and ±Y, with face boundaries running
 * diagonally across (off pixel centres). */
SCENE(textarget_cube_edges, "texture targets", 1, 1.0, 1) {
    begin_scene();
    glEnable(GL_TEXTURE_CUBE_MAP);
    cube_texture(1);
    const float d_front[4][3] = {{-1, -0.93f, 0.6f}, {1, -0.93f, 0.6f}, {1, 1.07f, 0.6f}, {-1, 1.07f, 0.6f}};
    const float d_back[4][3] = {{-1, -0.93f, -0.6f}, {1, -0.93f, -0.6f}, {1, 1.07f, -0.6f}, {-1, 1.07f, -0.6f}};
    direction_quad(2, 34, 62, 94, d_front);
    direction_quad(66, 34, 126, 94, d_back);
}

/* Target priority on one unit (§3.8.15): a flat 1D (red), 2D (green), 3D (blue) and
 * cube map (yellow) texture, all bound; left to right, top row: 1D alone, 1D + 2D,
 * 2D + 3D, 3D + cube, all four; bottom row: 1D + 3D, 2D + cube, 1D + cube, none
 * (the primary colour, grey), then 2D alone after disabling the others. */
SCENE(textarget_priority, "texture targets", 1, 0.0, 0) {
    static const GLubyte red[4] = {230, 40, 40, 255}, green[4] = {40, 200, 60, 255}, blue[16] = {50, 80, 230, 255, 50, 80, 230, 255},
                         yellow[4] = {240, 220, 40, 255};
    begin_scene();
    glColor3ub(128, 128, 128);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_1D, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 2);
    flat_level(GL_TEXTURE_2D, 0, 1, 1, green);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_3D, 3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 4);
    for (int f = 0; f < 6; f++)
        flat_level(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, 1, 1, yellow);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    static const GLenum targets[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
    /* Bit k of each case enables targets[k]. */
    static const int cases[10] = {1, 3, 6, 12, 15, 5, 10, 9, 0, 2};
    for (int c = 0; c < 10; c++) {
        for (int k = 0; k < 4; k++) {
            if (cases[c] >> k & 1)
                glEnable(targets[k]);
            else
                glDisable(targets[k]);
        }
        int x = 4 + (c % 5) * 25, y = 72 - (c / 5) * 40;
        glBegin(GL_QUADS);
        glTexCoord3f(0.2f, 0.3f, 0.9f);
        glVertex2i(x, y);
        glVertex2i(x + 20, y);
        glVertex2i(x + 20, y + 32);
        glVertex2i(x, y + 32);
        glEnd();
    }
    log_error("end");
}

/* An 8 x 1 depth texture, depths 1/16, 3/16, ... 15/16. */
static void depth_texture(GLuint name) {
    GLfloat depths[8];
    for (int i = 0; i < 8; i++)
        depths[i] = (2 * i + 1) / 16.0f;
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 8, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}

/* A quad across the depth texture (7 pixels per texel) at a constant r. */
static void depth_quad(int x, int y, int h, float r) {
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r);
    glVertex2i(x, y);
    glTexCoord3f(1, 0, r);
    glVertex2i(x + 56, y);
    glTexCoord3f(1, 1, r);
    glVertex2i(x + 56, y + h);
    glTexCoord3f(0, 1, r);
    glVertex2i(x, y + h);
    glEnd();
}

/* GL_COMPARE_R_TO_TEXTURE with each GL_TEXTURE_COMPARE_FUNC (rows, top down: LEQUAL,
 * GEQUAL, LESS, GREATER, EQUAL, NOTEQUAL, ALWAYS, NEVER) at r = 0.45 (left) and
 * r = 0.8 (right), no r equal to a stored depth; GL_DEPTH_TEXTURE_MODE LUMINANCE,
 * REPLACE: white where the comparison passes. */
SCENE(textarget_depth_compare, "texture targets", 1, 0.0, 0) {
    static const GLenum funcs[8] = {GL_LEQUAL, GL_GEQUAL, GL_LESS, GL_GREATER, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER};
    begin_scene();
    glEnable(GL_TEXTURE_2D);
    depth_texture(1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    for (int f = 0; f < 8; f++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLint)funcs[f]);
        depth_quad(4, 114 - f * 15, 12, 0.45f);
        depth_quad(68, 114 - f * 15, 12, 0.8f);
    }
    log_error("end");
}

/* GL_DEPTH_TEXTURE_MODE LUMINANCE, INTENSITY, ALPHA (column pairs) under REPLACE and
 * MODULATE (rows) over an orange primary colour with alpha 200: top block without
 * comparison (the depths themselves), bottom block with LEQUAL at r = 0.45. Alpha
 * results are in the image. */
SCENE(textarget_depth_texture_modes, "texture targets", 1, 0.0, 0) {
    static const GLenum modes[3] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA};
    begin_scene();
    glEnable(GL_TEXTURE_2D);
    depth_texture(1);
    glColor4ub(240, 160, 60, 200);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    for (int block = 0; block < 2; block++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, block ? GL_COMPARE_R_TO_TEXTURE : GL_NONE);
        for (int m = 0; m < 3; m++) {
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)modes[m]);
            for (int env = 0; env < 2; env++) {
                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env ? GL_MODULATE : GL_REPLACE);
                int x = m % 2 ? 68 : 4, y = 110 - block * 64 - (m / 2) * 30 - env * 13;
                depth_quad(x, y, 11, 0.45f);
            }
        }
    }
    log_error("end");
}

/* Percentage-closer filtering: a 4 x 4 depth texture magnified LINEAR at 16 pixels per
 * texel, compared (LEQUAL) against r = 0.5: each texel passes or fails, and the four
 * results are filtered (llvmpipe compares first, then interpolates; GL 2.1 leaves
 * LINEAR comparison to the implementation within [0, 1], and Mesa's softpipe filters
 * the depths first and compares once, giving 0 or 1: this scene pins llvmpipe's
 * percentage-closer filtering). Left: LEQUAL, right: GREATER, as LUMINANCE. */
SCENE(textarget_depth_linear, "texture targets", 3, 0.0, 0) {
    static const GLfloat depths[16] = {0.2f, 0.7f, 0.3f, 0.8f, 0.9f, 0.1f, 0.6f, 0.4f,
                                       0.35f, 0.65f, 0.75f, 0.25f, 0.55f, 0.15f, 0.45f, 0.95f};
    begin_scene();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    for (int half = 0; half < 2; half++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, half ? GL_GREATER : GL_LEQUAL);
        int x = half ? 64 : 0;
        glBegin(GL_QUADS);
        glTexCoord3f(0, 0, 0.5f);
        glVertex2i(x, 32);
        glTexCoord3f(1, 0, 0.5f);
        glVertex2i(x + 64, 32);
        glTexCoord3f(1, 1, 0.5f);
        glVertex2i(x + 64, 96);
        glTexCoord3f(0, 1, 0.5f);
        glVertex2i(x, 96);
        glEnd();
    }
    log_error("end");
}

/* The receiver (a wide quad at z = -0.5) and two occluders (z = 0.5 and z = 0) with
 * texture coordinates (x, y, z): the texture matrix takes them to the light's view. */
static void shadow_geometry(int colours) {
    static const float quads[3][5] = {{20, 8, 128, 120, -0.5f}, {30, 40, 60, 90, 0.5f}, {80, 20, 100, 50, 0}};
    static const GLubyte rgb[3][3] = {{170, 190, 220}, {240, 150, 50}, {90, 200, 110}};
    for (int q = 0; q < 3; q++) {
        const float *v = quads[q];
        if (colours)
            glColor3ubv(rgb[q]);
        glBegin(GL_QUADS);
        glTexCoord3f(v[0], v[1], v[4]);
        glVertex3f(v[0], v[1], v[4]);
        glTexCoord3f(v[2], v[1], v[4]);
        glVertex3f(v[2], v[1], v[4]);
        glTexCoord3f(v[2], v[3], v[4]);
        glVertex3f(v[2], v[3], v[4]);
        glTexCoord3f(v[0], v[3], v[4]);
        glVertex3f(v[0], v[3], v[4]);
        glEnd();
    }
}

/* A shadow map: the scene drawn from an oblique light (an orthographic shear,
 * x_light = x + 40 z), its depth buffer copied with glCopyTexImage2D into a
 * GL_DEPTH_COMPONENT texture, then the scene drawn from the front with the texture
 * matrix mapping (x, y, z) to the light's window coordinates and depth (less 0.01
 * against acne), compared LEQUAL and modulating the colours: each occluder casts a
 * black shadow on the receiver, shifted by 40 (z_occluder - z_receiver) pixels. Every
 * lookup lands on a texel centre of the map, so NEAREST is exact. */
SCENE(textarget_shadow_map, "texture targets", 1, 0.5, 1) {
    static const GLfloat shear[16] = {1, 0, 0, 0, 0, 1, 0, 0, 40, 0, 1, 0, 0, 0, 0, 1};
    static const GLfloat to_light[16] = {1 / 128.0f, 0, 0, 0, 0, 1 / 128.0f, 0, 0,
                                         40 / 128.0f, 0, -0.5f, 0, 0, 0, 0.49f, 1};
    begin_scene();
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMultMatrixf(shear);
    shadow_geometry(0);
    glLoadIdentity();
    glBindTexture(GL_TEXTURE_2D, 1);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 128, 128, 0);
    log_error("copy depth");
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glClearColor(24 / 255.0f, 24 / 255.0f, 28 / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(to_light);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    shadow_geometry(1);
    log_error("end");
}

/* glCopyTexImage2D and glCopyTexSubImage2D from the colour buffer, then sampled: a
 * painted pattern copied into an 8 x 8 RGBA texture, a 4 x 4 patch of it replaced from
 * elsewhere, and a LUMINANCE copy (L from red); the window is cleared and the
 * textures drawn magnified, NEAREST, 8 pixels per texel. */
SCENE(textarget_copy_then_sample, "texture targets", 1, 0.0, 0) {
    paint_all(30, 60, 90);
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++)
            paint(16 + i, 16 + j, 1, 1, 30 + i * 30, 40 + j * 28, (i + j) % 2 ? 220 : 50);
    paint(40, 40, 2, 2, 250, 250, 250);
    paint(42, 40, 2, 2, 200, 20, 20);
    paint(40, 42, 2, 2, 20, 200, 20);
    paint(42, 42, 2, 2, 20, 20, 200);
    glDisable(GL_SCISSOR_TEST);
    glBindTexture(GL_TEXTURE_2D, 1);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 8, 8, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 3, 40, 40, 4, 4);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 2);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 8, 8, 0);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    log_error("copies");
    glClearColor(24 / 255.0f, 24 / 255.0f, 28 / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_ortho();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, 1);
    tex_rect(0, 64, 64, 64);
    glBindTexture(GL_TEXTURE_2D, 2);
    tex_rect(64, 0, 64, 64);
}

/* Point sprites (GL_POINT_SPRITE, GL_COORD_REPLACE on unit 0) of sizes 16, 20 and 32
 * with a 4 x 4 texture of distinct texels, NEAREST: the top row with the default
 * GL_POINT_SPRITE_COORD_ORIGIN UPPER_LEFT (t = 0 at the top), the middle row with
 * LOWER_LEFT; the bottom row: sprites enabled but COORD_REPLACE off (the vertex's
 * coordinate, one texel) and a large point without sprites. */
SCENE(textarget_point_sprites, "texture targets", 1, 1.0, 1) {
    begin_scene();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(4, 4);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glEnable(GL_POINT_SPRITE);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    static const float sizes[3] = {16, 20, 32};
    static const int xs[3] = {16, 48, 96};
    for (int row = 0; row < 2; row++) {
        glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, row ? GL_LOWER_LEFT : GL_UPPER_LEFT);
        for (int k = 0; k < 3; k++) {
            glPointSize(sizes[k]);
            glBegin(GL_POINTS);
            glTexCoord2f(0.1f, 0.1f);
            glVertex2i(xs[k], 104 - row * 40);
            glEnd();
        }
    }
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_UPPER_LEFT);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
    glPointSize(16);
    glBegin(GL_POINTS);
    glTexCoord2f(0.6f, 0.9f);
    glVertex2i(16, 20);
    glEnd();
    glDisable(GL_POINT_SPRITE);
    glBegin(GL_POINTS);
    glTexCoord2f(0.9f, 0.4f);
    glVertex2i(48, 20);
    glEnd();
    log_error("end");
}

/* Lines with the 8-texel 1D texture, NEAREST: horizontal and vertical lines with s over
 * [0, 1] (14 and 7 pixels per texel), two diagonals, a 3-pixel wide line, and a block of
 * horizontal lines fogged (GL_FOG_COORD, LINEAR from 0 to 10, towards a dark blue) from
 * none at the left to 0.9 at the right (10 pixels per texel): the texture is applied before fog. */
SCENE(textarget_lines_1d, "texture targets", 1, 1.0, 1) {
    begin_scene();
    glEnable(GL_TEXTURE_1D);
    texture_1d(1);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glBegin(GL_LINES);
    for (int k = 0; k < 4; k++) {
        glTexCoord1f(0);
        glVertex2f(8, 120.5f - k * 4);
        glTexCoord1f(1);
        glVertex2f(120, 120.5f - k * 4);
    }
    for (int k = 0; k < 3; k++) {
        glTexCoord1f(0);
        glVertex2f(8.5f + k * 4, 8);
        glTexCoord1f(1);
        glVertex2f(8.5f + k * 4, 64);
    }
    glTexCoord1f(0);
    glVertex2f(30.3f, 20.2f);
    glTexCoord1f(1);
    glVertex2f(90.7f, 80.6f);
    glTexCoord1f(1);
    glVertex2f(40.2f, 90.4f);
    glTexCoord1f(0);
    glVertex2f(118.6f, 30.1f);
    glEnd();
    glLineWidth(3);
    glBegin(GL_LINES);
    glTexCoord1f(0);
    glVertex2f(8, 100);
    glTexCoord1f(1);
    glVertex2f(120, 100);
    glEnd();
    glLineWidth(1);
    static const GLfloat fog_colour[4] = {20 / 255.0f, 30 / 255.0f, 120 / 255.0f, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glBegin(GL_LINES);
    for (int k = 0; k < 4; k++) {
        glFogCoordf(0);
        glTexCoord1f(0);
        glVertex2f(40, 10.5f + k * 2);
        glFogCoordf(9);
        glTexCoord1f(1);
        glVertex2f(120, 10.5f + k * 2);
    }
    glEnd();
    log_error("end");
}

/* Texturing comes before the colour sum and fog (§3.9, §3.10). Top left: a lit quad
 * (one directional light, infinite viewer, constant diffuse and specular across the
 * quad) with GL_SEPARATE_SPECULAR_COLOR: the checkerboard (white / dark) modulates the
 * diffuse part only, so the dark squares keep the specular grey. Top right: the same
 * with GL_SINGLE_COLOR: the specular is modulated too. Bottom left: unlit,
 * glSecondaryColor with GL_COLOR_SUM, added after the texture. Bottom right: a
 * textured quad fogged by GL_FOG_COORD from 0 (left) to 0.8 (right). Sums stay below
 * 1 (Mesa fogs an unclamped sum). */
SCENE(textarget_texture_before_sum_and_fog, "texture targets", 2, 0.0, 0) {
    static const GLubyte white[4] = {255, 255, 255, 255}, dark[4] = {40, 40, 40, 255};
    begin_scene();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 1);
    checker_texture(4, 4, 1, white, dark);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    static const GLfloat light_position[4] = {0, 0, 1, 0}, light_white[4] = {1, 1, 1, 1}, no_ambient[4] = {0, 0, 0, 1};
    static const GLfloat diffuse[4] = {0.5f, 0.35f, 0.2f, 1}, specular[4] = {0.3f, 0.4f, 0.5f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, no_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    tex_rect(4, 68, 56, 56);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    tex_rect(68, 68, 56, 56);
    glDisable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    glColor3ub(150, 120, 200);
    glSecondaryColor3ub(60, 90, 30);
    tex_rect(4, 4, 56, 56);
    glDisable(GL_COLOR_SUM);
    static const GLfloat fog_colour[4] = {230 / 255.0f, 60 / 255.0f, 40 / 255.0f, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glColor3ub(255, 255, 255);
    glBegin(GL_QUADS);
    glFogCoordf(0);
    glTexCoord2f(0, 0);
    glVertex2i(68, 4);
    glFogCoordf(8);
    glTexCoord2f(1, 0);
    glVertex2i(124, 4);
    glFogCoordf(8);
    glTexCoord2f(1, 1);
    glVertex2i(124, 60);
    glFogCoordf(0);
    glTexCoord2f(0, 1);
    glVertex2i(68, 60);
    glEnd();
    log_error("end");
}
