/* Texture environments (GL 2.1 §3.8.13, tables 3.22–3.24) and multitexture (§2.7,
 * §3.8.16): the five classic modes on every base internal format, GL_COMBINE's
 * functions, sources (with the crossbar), operands and scales, two and four units at
 * once (immediate mode and vertex arrays), and the texture matrix of unit 1.
 *
 * Textures are sampled NEAREST at whole texels per pixel (texture_util.h), so each
 * scene checks environment arithmetic only. Rule: 2 steps per channel, no mismatch:
 * Mesa evaluates the environment in float and rounds once at the end, colour
 * interpolation across smooth-shaded quads may differ by a step, and every wrong
 * operand, source or function is far more than that. The alpha channel is in the
 * image (no blending), so alpha results are compared as well. */
#include "texture_util.h"

static void begin_scene(void) {
    paint_rgba(0, 0, SCENE_SIZE, SCENE_SIZE, 24, 24, 28, 255);
    glDisable(GL_SCISSOR_TEST);
    pixel_ortho();
    glEnable(GL_TEXTURE_2D);
}

/* A 4 x 4 RGBA image of distinct colours and alphas (alpha 60 ... 255). */
static void rgba_image(GLubyte out[4 * 4 * 4]) {
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            GLubyte *p = out + (j * 4 + i) * 4;
            distinct_texel(i, j, 4, 4, p);
            p[3] = (GLubyte)(60 + 13 * (i + 4 * j));
        }
}

/* A quad with four vertex colours of different alphas (smooth shading), an affine
 * colour field (upper right = lower right + upper left - lower left), so the diagonal
 * a quad is split along does not matter. */
static void smooth_quad(int x, int y, int w, int h) {
    glBegin(GL_QUADS);
    glColor4ub(230, 80, 50, 230);
    glTexCoord2f(0, 0);
    glVertex2i(x, y);
    glColor4ub(60, 210, 80, 130);
    glTexCoord2f(1, 0);
    glVertex2i(x + w, y);
    glColor4ub(30, 190, 230, 100);
    glTexCoord2f(1, 1);
    glVertex2i(x + w, y + h);
    glColor4ub(200, 60, 200, 200);
    glTexCoord2f(0, 1);
    glVertex2i(x, y + h);
    glEnd();
}

static const GLfloat env_colour[4] = {50 / 255.0f, 130 / 255.0f, 230 / 255.0f, 150 / 255.0f};

/* Columns MODULATE, REPLACE, DECAL, BLEND (environment colour a light blue, alpha 150),
 * ADD; top row an RGB texture, bottom row RGBA (both 4 x 4, 6 x 14 pixels per texel),
 * over smooth-shaded quads with alpha. */
SCENE(texenv_modes_rgb_rgba, "texture env", 2, 0.0, 0) {
    static const GLenum modes[5] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
    GLubyte image[64];
    rgba_image(image);
    begin_scene();
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
    for (int row = 0; row < 2; row++) {
        glBindTexture(GL_TEXTURE_2D, (GLuint)(row + 1));
        glTexImage2D(GL_TEXTURE_2D, 0, row ? GL_RGBA : GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        for (int m = 0; m < 5; m++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            smooth_quad(2 + m * 25, 68 - row * 64, 24, 56);
        }
    }
}

/* Columns MODULATE, REPLACE, BLEND, ADD (DECAL is undefined for these formats); rows,
 * top down, ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, each made from the same RGBA
 * image (L = R, I = R). */
SCENE(texenv_modes_luminance_alpha, "texture env", 2, 0.0, 0) {
    static const GLenum modes[4] = {GL_MODULATE, GL_REPLACE, GL_BLEND, GL_ADD};
    static const GLint formats[4] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY};
    GLubyte image[64];
    rgba_image(image);
    begin_scene();
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
    for (int row = 0; row < 4; row++) {
        glBindTexture(GL_TEXTURE_2D, (GLuint)(row + 1));
        glTexImage2D(GL_TEXTURE_2D, 0, formats[row], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        for (int m = 0; m < 4; m++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            smooth_quad(4 + m * 31, 97 - row * 31, 28, 28);
        }
    }
}

/* A 4 x 1 RGBA texture of distinct colours and alphas for the GL_COMBINE scenes,
 * drawn 28 pixels per texel. */
static const GLubyte strip_texels[16] = {
    240, 60, 30, 255, 40, 200, 90, 170, 90, 110, 250, 90, 200, 190, 180, 20,
};

static void strip_texture(GLuint name, const GLubyte *texels) {
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
}

static const GLfloat constant_colour[4] = {80 / 255.0f, 160 / 255.0f, 220 / 255.0f, 120 / 255.0f};

/* GL_COMBINE on the bound unit with the given RGB and alpha functions. */
static void combine(GLenum rgb, GLenum alpha) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)alpha);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant_colour);
}

static void rgb_arg(int n, GLenum source, GLenum operand) {
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + n, (GLint)source);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + n, (GLint)operand);
}

static void alpha_arg(int n, GLenum source, GLenum operand) {
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + n, (GLint)source);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + n, (GLint)operand);
}

/* A strip quad: the 4 x 1 texture across [x, x + 112) x [y, y + h). */
static void strip_quad(int x, int y, int h) {
    tex_quad((float)x, (float)y, (float)(x + 112), (float)(y + h), 0, 0, 1, 1);
}

/* Each GL_COMBINE_RGB function, top down: REPLACE, MODULATE, ADD, ADD_SIGNED,
 * INTERPOLATE, SUBTRACT, DOT3_RGB, DOT3_RGBA, with Arg0 = TEXTURE, Arg1 =
 * PRIMARY_COLOR (a flat orange, alpha 180), Arg2 = CONSTANT's alpha (the
 * interpolation weight, 120/255); alpha REPLACE of the texture's alpha (DOT3_RGBA
 * writes its dot product to alpha as well). */
SCENE(texenv_combine_rgb_functions, "texture env", 2, 0.0, 0) {
    static const GLenum functions[8] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED,
                                        GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    begin_scene();
    strip_texture(1, strip_texels);
    glColor4ub(200, 120, 60, 180);
    for (int f = 0; f < 8; f++) {
        combine(functions[f], GL_REPLACE);
        rgb_arg(0, GL_TEXTURE, GL_SRC_COLOR);
        rgb_arg(1, GL_PRIMARY_COLOR, GL_SRC_COLOR);
        rgb_arg(2, GL_CONSTANT, GL_SRC_ALPHA);
        alpha_arg(0, GL_TEXTURE, GL_SRC_ALPHA);
        strip_quad(8, 113 - f * 15, 12);
    }
    log_error("end");
}

/* Each GL_COMBINE_ALPHA function, top down: REPLACE, MODULATE, ADD, ADD_SIGNED,
 * INTERPOLATE, SUBTRACT, with Arg0 = the texture's alpha, Arg1 = the primary alpha
 * (180), Arg2 = the constant alpha (120); RGB REPLACE of the texture. The results are in
 * the image's alpha channel. */
SCENE(texenv_combine_alpha_functions, "texture env", 2, 0.0, 0) {
    static const GLenum functions[6] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT};
    begin_scene();
    strip_texture(1, strip_texels);
    glColor4ub(200, 120, 60, 180);
    for (int f = 0; f < 6; f++) {
        combine(GL_REPLACE, functions[f]);
        rgb_arg(0, GL_TEXTURE, GL_SRC_COLOR);
        alpha_arg(0, GL_TEXTURE, GL_SRC_ALPHA);
        alpha_arg(1, GL_PRIMARY_COLOR, GL_SRC_ALPHA);
        alpha_arg(2, GL_CONSTANT, GL_SRC_ALPHA);
        strip_quad(8, 108 - f * 20, 16);
    }
    log_error("end");
}

/* Operands: REPLACE of Arg0 with SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA,
 * ONE_MINUS_SRC_ALPHA (rows in that order) for the sources TEXTURE, PRIMARY_COLOR and
 * CONSTANT (three column groups: the texture's strip at 14 pixels per texel, then
 * two quads at 7); the alpha operand SRC_ALPHA on odd rows, ONE_MINUS_SRC_ALPHA on
 * even ones. Then MODULATE(TEXTURE, ONE_MINUS PRIMARY_COLOR) and MODULATE(TEXTURE
 * alpha as colour, CONSTANT). */
SCENE(texenv_combine_operands, "texture env", 2, 0.0, 0) {
    static const GLenum operands[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
    begin_scene();
    strip_texture(1, strip_texels);
    glColor4ub(200, 120, 60, 180);
    for (int o = 0; o < 4; o++) {
        int y = 108 - o * 18;
        combine(GL_REPLACE, GL_REPLACE);
        rgb_arg(0, GL_TEXTURE, operands[o]);
        alpha_arg(0, GL_TEXTURE, o % 2 ? GL_SRC_ALPHA : GL_ONE_MINUS_SRC_ALPHA);
        tex_quad(2, (float)y, 58, (float)(y + 14), 0, 0, 1, 1);
        rgb_arg(0, GL_PRIMARY_COLOR, operands[o]);
        alpha_arg(0, GL_PRIMARY_COLOR, o % 2 ? GL_SRC_ALPHA : GL_ONE_MINUS_SRC_ALPHA);
        tex_quad(62, (float)y, 90, (float)(y + 14), 0, 0, 1, 1);
        rgb_arg(0, GL_CONSTANT, operands[o]);
        alpha_arg(0, GL_CONSTANT, o % 2 ? GL_SRC_ALPHA : GL_ONE_MINUS_SRC_ALPHA);
        tex_quad(96, (float)y, 124, (float)(y + 14), 0, 0, 1, 1);
    }
    combine(GL_MODULATE, GL_MODULATE);
    rgb_arg(0, GL_TEXTURE, GL_SRC_COLOR);
    rgb_arg(1, GL_PRIMARY_COLOR, GL_ONE_MINUS_SRC_COLOR);
    alpha_arg(0, GL_TEXTURE, GL_SRC_ALPHA);
    alpha_arg(1, GL_PRIMARY_COLOR, GL_ONE_MINUS_SRC_ALPHA);
    strip_quad(8, 24, 14);
    rgb_arg(0, GL_TEXTURE, GL_SRC_ALPHA);
    rgb_arg(1, GL_CONSTANT, GL_SRC_COLOR);
    alpha_arg(1, GL_CONSTANT, GL_SRC_ALPHA);
    strip_quad(8, 6, 14);
    log_error("end");
}

/* A second 4 x 1 texture for unit 1. */
static const GLubyte strip_texels_2[16] = {
    30, 30, 200, 200, 250, 250, 250, 60, 120, 240, 40, 255, 250, 130, 20, 140,
};

/* Both units drawn over one quad, coordinates (0..1, 0..1) on each. */
static void two_unit_quad(int x, int y, int w, int h) {
    glBegin(GL_QUADS);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glVertex2i(x, y);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glVertex2i(x + w, y);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glVertex2i(x + w, y + h);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glVertex2i(x, y + h);
    glEnd();
}

/* Sources on unit 1, unit 0 MODULATE of its strip by the primary colour. Rows, top
 * down, unit 1 REPLACE of: PREVIOUS, TEXTURE (unit 1's), TEXTURE0 (crossbar),
 * TEXTURE1, CONSTANT, PRIMARY_COLOR; then unit 1 INTERPOLATE(PREVIOUS, TEXTURE, by
 * TEXTURE0's alpha); then unit 0 COMBINE MODULATE(TEXTURE1, TEXTURE0) (crossbar from
 * unit 0) under unit 1 REPLACE of PREVIOUS. */
SCENE(texenv_combine_sources, "texture env", 2, 0.0, 0) {
    static const GLenum sources[6] = {GL_PREVIOUS, GL_TEXTURE, GL_TEXTURE0, GL_TEXTURE1, GL_CONSTANT, GL_PRIMARY_COLOR};
    begin_scene();
    strip_texture(1, strip_texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    strip_texture(2, strip_texels_2);
    glColor4ub(200, 220, 160, 200);
    for (int s = 0; s < 6; s++) {
        combine(GL_REPLACE, GL_REPLACE);
        rgb_arg(0, sources[s], GL_SRC_COLOR);
        alpha_arg(0, sources[s], GL_SRC_ALPHA);
        two_unit_quad(8, 113 - s * 15, 112, 12);
    }
    combine(GL_INTERPOLATE, GL_INTERPOLATE);
    rgb_arg(0, GL_PREVIOUS, GL_SRC_COLOR);
    rgb_arg(1, GL_TEXTURE, GL_SRC_COLOR);
    rgb_arg(2, GL_TEXTURE0, GL_SRC_ALPHA);
    alpha_arg(0, GL_PREVIOUS, GL_SRC_ALPHA);
    alpha_arg(1, GL_TEXTURE, GL_SRC_ALPHA);
    alpha_arg(2, GL_TEXTURE0, GL_SRC_ALPHA);
    two_unit_quad(8, 23, 112, 12);
    combine(GL_REPLACE, GL_REPLACE);
    rgb_arg(0, GL_PREVIOUS, GL_SRC_COLOR);
    alpha_arg(0, GL_PREVIOUS, GL_SRC_ALPHA);
    glActiveTexture(GL_TEXTURE0);
    combine(GL_MODULATE, GL_MODULATE);
    rgb_arg(0, GL_TEXTURE1, GL_SRC_COLOR);
    rgb_arg(1, GL_TEXTURE0, GL_SRC_COLOR);
    alpha_arg(0, GL_TEXTURE1, GL_SRC_ALPHA);
    alpha_arg(1, GL_TEXTURE0, GL_SRC_ALPHA);
    two_unit_quad(8, 8, 112, 12);
    log_error("end");
}

/* RGB_SCALE (columns 1, 2, 4) and ALPHA_SCALE (rows 1, 2, 4, top down) on
 * MODULATE(TEXTURE, PRIMARY_COLOR) in the top block and ADD(TEXTURE, PRIMARY_COLOR) in
 * the bottom one: results clamp to 1 after scaling. */
SCENE(texenv_combine_scale, "texture env", 2, 0.0, 0) {
    static const float scales[3] = {1, 2, 4};
    static const GLubyte darker[16] = {120, 30, 15, 128, 20, 100, 45, 85, 45, 55, 125, 45, 100, 95, 90, 10};
    begin_scene();
    strip_texture(1, darker);
    glColor4ub(150, 110, 60, 100);
    for (int block = 0; block < 2; block++) {
        for (int a = 0; a < 3; a++) {
            for (int c = 0; c < 3; c++) {
                GLenum f = block ? GL_ADD : GL_MODULATE;
                combine(f, f);
                rgb_arg(0, GL_TEXTURE, GL_SRC_COLOR);
                rgb_arg(1, GL_PRIMARY_COLOR, GL_SRC_COLOR);
                alpha_arg(0, GL_TEXTURE, GL_SRC_ALPHA);
                alpha_arg(1, GL_PRIMARY_COLOR, GL_SRC_ALPHA);
                glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scales[c]);
                glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scales[a]);
                int x = 4 + c * 42, y = 110 - block * 64 - a * 20;
                tex_quad((float)x, (float)y, (float)(x + 40), (float)(y + 16), 0, 0, 1, 1);
            }
        }
    }
    log_error("end");
}

/* A base texture (8 x 8 distinct texels, repeated twice, 6 pixels per texel) on unit 0,
 * GL_MODULATE by the primary colour, times a 4 x 4 luminance light map bright in the
 * middle on unit 1 (LINEAR, 24 pixels per texel), GL_MODULATE; coordinates from
 * glMultiTexCoord2f. Rule 3 for the light map's LINEAR filter. */
SCENE(texenv_multitexture_two_units, "texture env", 3, 0.0, 0) {
    static const GLubyte light[16] = {40, 90, 90, 40, 90, 255, 230, 90, 90, 230, 200, 90, 40, 90, 90, 40};
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(8, 8);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light);
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4ub(250, 240, 220, 255);
    glBegin(GL_QUADS);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glVertex2i(16, 16);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glVertex2i(112, 16);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 2);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glVertex2i(112, 112);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 2);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glVertex2i(16, 112);
    glEnd();
    log_error("end");
}

/* Four units at once from vertex arrays (glClientActiveTexture + glTexCoordPointer per
 * unit, each with its own coordinates): unit 0 REPLACE of a 4 x 4 distinct texture,
 * unit 1 MODULATE by a 2 x 2 grey pattern, unit 2 ADD of a 1 x 4 dark stripe texture,
 * unit 3 BLEND of a 2 x 1 luminance texture towards the environment colour. Two quads;
 * the second draws with unit 2's array disabled (its current coordinate, (0.1, 0.6),
 * stands). */
SCENE(texenv_multitexture_four_units, "texture env", 2, 0.0, 0) {
    static const GLubyte greys[4 * 3] = {255, 255, 255, 200, 200, 200, 150, 150, 150, 100, 100, 100};
    static const GLubyte stripes[4 * 4] = {0, 0, 0, 0, 60, 0, 0, 0, 0, 60, 0, 0, 0, 0, 90, 0};
    static const GLubyte lum[2] = {0, 170};
    static const GLfloat blend_colour[4] = {1, 1, 1, 1};
    static const GLfloat positions[16] = {8, 8, 120, 8, 120, 56, 8, 56, 8, 68, 120, 68, 120, 120, 8, 120};
    static const GLfloat coords[4][16] = {
        {0, 0, 1, 0, 1, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1},
        {0, 0, 2, 0, 2, 2, 0, 2, 0.25f, 0.25f, 0.75f, 0.25f, 0.75f, 0.75f, 0.25f, 0.75f},
        {0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 1, 0, 1},
        {0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0},
    };
    GLubyte image[64];
    rgba_image(image);
    begin_scene();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int unit = 0; unit < 4; unit++) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, (GLuint)(unit + 1));
        if (unit == 0) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        } else if (unit == 1) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, greys);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        } else if (unit == 2) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
        } else {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, blend_colour);
        }
        filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        glClientActiveTexture(GL_TEXTURE0 + unit);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, coords[unit]);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColor4ub(255, 255, 255, 255);
    glDrawArrays(GL_QUADS, 0, 4);
    glClientActiveTexture(GL_TEXTURE2);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glMultiTexCoord2f(GL_TEXTURE2, 0.1f, 0.6f);
    glDrawArrays(GL_QUADS, 4, 4);
    log_error("end");
}

/* The texture matrix of unit 1 (glMatrixMode(GL_TEXTURE) with unit 1 active) applied to
 * unit 1's coordinates only: unit 0 REPLACE of a 2 x 2 grey pattern, unit 1 MODULATE of
 * a 4 x 4 distinct texture. Left: unit 1 identity. Middle: scale 2, rotate 90 degrees,
 * translate (0.25, 0.5). Right: a projective matrix (q = 2: coordinates halved). The
 * bottom quad: unit 1 identity again after glLoadIdentity, with unit 0's matrix (set
 * after glActiveTexture(GL_TEXTURE0)) a translation. */
SCENE(texenv_texture_matrix, "texture env", 2, 0.0, 0) {
    static const GLubyte greys[4 * 3] = {255, 255, 255, 210, 210, 210, 170, 170, 170, 130, 130, 130};
    GLubyte image[64];
    rgba_image(image);
    begin_scene();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, greys);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    two_unit_quad(4, 72, 32, 32);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.25f, 0.5f, 0);
    glRotatef(90, 0, 0, 1);
    glScalef(2, 2, 1);
    glMatrixMode(GL_MODELVIEW);
    two_unit_quad(44, 72, 32, 32);
    static const GLfloat projective[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2};
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(projective);
    glMatrixMode(GL_MODELVIEW);
    two_unit_quad(84, 72, 32, 32);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE0);
    glTranslatef(0.5f, 0, 0);
    glMatrixMode(GL_MODELVIEW);
    two_unit_quad(4, 8, 64, 48);
    log_error("end");
}
