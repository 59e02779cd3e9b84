/* Texture sampling on 2D textures (GL 2.1 §3.8.7–§3.8.10): magnification and
 * minification filters, the wrap modes, mipmap level selection (λ, the LOD bias of the
 * texture and of the unit, the LOD clamps and the base and maximum levels), mipmap
 * generation, perspective-correct texture coordinates, texture completeness and the
 * source types of the image. Every scene draws with GL_REPLACE (or GL_MODULATE by
 * white) so that only the sampled texel shows; texture_env.c covers the environments.
 *
 * Rules. Screen-aligned quads sit on pixel boundaries and every pixel centre falls well
 * inside a texel (see texture_util.h), so NEAREST scenes are judged within 1 step, no
 * mismatch allowed. LINEAR scenes allow 3 steps: llvmpipe filters RGBA8 with 8-bit
 * fixed-point weights (a float filter differs by a step or two), and that is still far
 * from what a NEAREST/LINEAR mix-up gives. Mipmap scenes on screen-aligned quads are
 * built at λ values llvmpipe computes exactly (ρ a power of two, fractions from the LOD
 * bias or clamps), judged within 4 steps. Perspective scenes add loose mode and a few
 * percent of pixels: llvmpipe selects the LOD once per 2x2 quad from the quad's
 * differences, so level boundaries move by a pixel.
 *
 * What llvmpipe does that an implementation must match to pass:
 * - λ = 0.5 * log2(ρ²) with ρ² = max(|du/dx|² + |dv/dx|², |du/dy|² + |dv/dy|²), where
 *   log2 for the LINEAR_MIPMAP filters (and whenever a bias or LOD clamp is in play) is
 *   the piecewise-linear approximation exponent + mantissa - 1, exact only at powers of
 *   two: a fractional λ from a ρ that is not a power of two is off by up to 0.043. The
 *   scenes blending two levels therefore use powers of two (and the bias); nearest
 *   level selection rounds exactly (level boundaries at ρ = 2^(k + 1/2)).
 * - the magnification/minification switch is at λ = 0 (c = 0) for every filter pair;
 *   GL 2.1 asks for c = 0.5 with mag LINEAR and min NEAREST_MIPMAP_*: avoided here
 *   (mag NEAREST with the mipmap filters, or λ outside (0, 0.5]).
 * - MIN_LOD == MAX_LOD forces λ to that value for every fragment, as the clamp does.
 *
 * Left out: texture borders (gallium drops them), exact LOD ties, anisotropic
 * filtering. */
#include "texture_util.h"

/* GL_REPLACE on unit 0, the quads white, the scissor off, a dark grey background. */
static void begin_scene(void) {
    paint_all(24, 24, 28);
    glDisable(GL_SCISSOR_TEST);
    pixel_ortho();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor3f(1, 1, 1);
    glEnable(GL_TEXTURE_2D);
}

/* Magnification, NEAREST: 16, 5, 3 pixels per texel, flipped coordinates, a stretched
 * quad, a sub-range and repeats. The minification filter is LINEAR, so using the wrong
 * one shows. */
SCENE(texsample_mag_nearest, "texture sampling", 1, 0.0, 0) {
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(4, 4);
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_NEAREST);
    tex_rect(4, 60, 64, 64);
    tex_quad(76, 60, 88, 72, 1, 1, 0, 0);
    tex_rect(4, 4, 48, 16);
    tex_quad(76, 40, 124, 52, 0, 0, 3, 1);
    glBindTexture(GL_TEXTURE_2D, 2);
    distinct_texture(8, 8);
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_NEAREST);
    tex_rect(80, 80, 40, 40);
    tex_quad(4, 24, 68, 56, 0.25f, 0.5f, 0.75f, 1.0f);
}

/* Magnification, LINEAR, with CLAMP_TO_EDGE and with REPEAT (the edges blend with the
 * opposite side), 16 and 8 pixels per texel. The minification filter is NEAREST. */
SCENE(texsample_mag_linear, "texture sampling", 3, 0.0, 0) {
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(4, 4);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_LINEAR);
    wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    tex_rect(0, 64, 64, 64);
    glBindTexture(GL_TEXTURE_2D, 2);
    distinct_texture(4, 4);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_LINEAR);
    tex_rect(64, 64, 64, 64);
    tex_quad(64, 0, 128, 64, 0, 0, 2, 1);
    glBindTexture(GL_TEXTURE_2D, 3);
    distinct_texture(8, 8);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_LINEAR);
    wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    tex_rect(0, 0, 64, 64);
}

/* Minification without mipmaps of a 32 x 32 texture of distinct texels: 2, 4 and 2.5
 * texels per pixel, and 2 across by 0.5 up (still minified: λ = 1). The texel
 * coordinates of the pixel centres are offset by a quarter texel, so no sample falls on
 * a texel boundary (NEAREST) or centre (LINEAR). */
static void minification_quads(void) {
    const float q = 0.25f / 32.0f;
    tex_quad(8, 100, 24, 116, q, q, 1 + q, 1 + q);
    tex_quad(32, 100, 40, 108, q, q, 1 + q, 1 + q);
    tex_quad(48, 96, 68, 116, 0, 0, 50.0f / 32.0f, 50.0f / 32.0f);
    tex_quad(8, 56, 40, 88, q, q, 2 + q, 2 + q);
    tex_quad(80, 24, 96, 88, q, 0, 1 + q, 1);
    tex_quad(8, 8, 72, 40, q, q, 4 + q, 2 + q);
}

SCENE(texsample_min_nearest, "texture sampling", 1, 0.0, 0) {
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(32, 32);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_LINEAR);
    minification_quads();
}

SCENE(texsample_min_linear, "texture sampling", 3, 0.0, 0) {
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(32, 32);
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_NEAREST);
    minification_quads();
}

/* The wrap modes on S (left column, top to bottom: REPEAT, CLAMP, CLAMP_TO_EDGE,
 * CLAMP_TO_BORDER, MIRRORED_REPEAT; T clamped to the edge) and on T (the row of tall
 * quads, same order left to right; S clamped to the edge), the wrapped coordinate
 * spanning [-1.5, 2.5] at 2 pixels per texel of a 4 x 4 texture; then four pairs on
 * both axes at once. The border colour is a magenta. */
static void wrap_scene(GLenum filter) {
    static const GLenum modes[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    static const GLfloat border[4] = {200 / 255.0f, 20 / 255.0f, 180 / 255.0f, 1.0f};
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(4, 4);
    filters(GL_TEXTURE_2D, filter, filter);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    for (int k = 0; k < 5; k++) {
        wraps(GL_TEXTURE_2D, modes[k], GL_CLAMP_TO_EDGE);
        float y = (float)(100 - k * 24);
        tex_quad(4, y, 36, y + 16, -1.5f, 0, 2.5f, 1);
        wraps(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, modes[k]);
        float x = (float)(40 + k * 18);
        tex_quad(x, 4, x + 16, 36, 0, -1.5f, 1, 2.5f);
    }
    static const GLenum pairs[4][2] = {
        {GL_MIRRORED_REPEAT, GL_REPEAT},
        {GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT},
        {GL_CLAMP, GL_CLAMP_TO_BORDER},
        {GL_REPEAT, GL_CLAMP},
    };
    for (int k = 0; k < 4; k++) {
        wraps(GL_TEXTURE_2D, pairs[k][0], pairs[k][1]);
        float x = (float)(44 + (k % 2) * 40), y = (float)(44 + (k / 2) * 42);
        tex_quad(x, y, x + 32, y + 32, -1.5f, -1.5f, 2.5f, 2.5f);
    }
}

SCENE(texsample_wrap_nearest, "texture sampling", 1, 0.0, 0) {
    wrap_scene(GL_NEAREST);
}

/* With LINEAR, CLAMP blends the edge texels half-way with the border colour beyond the
 * edge, CLAMP_TO_EDGE never reaches the border, CLAMP_TO_BORDER fades into it. */
SCENE(texsample_wrap_linear, "texture sampling", 3, 0.0, 0) {
    wrap_scene(GL_LINEAR);
}

/* The mipmapped texture: 64 x 64 with all seven levels, each one flat colour, so the
 * colour names the level (0 red, 1 green, 2 blue, 3 yellow, 4 magenta, 5 cyan,
 * 6 white). */
static const GLubyte level_colours[7][4] = {
    {230, 40, 40, 255}, {40, 200, 60, 255}, {50, 80, 230, 255}, {240, 220, 40, 255},
    {200, 60, 220, 255}, {40, 210, 210, 255}, {250, 250, 250, 255},
};

static void mip_texture(GLuint name) {
    glBindTexture(GL_TEXTURE_2D, name);
    for (int level = 0; level < 7; level++)
        flat_level(GL_TEXTURE_2D, level, 64 >> level, 64 >> level, level_colours[level]);
}

/* A quad w pixels wide at (x, y), at most 12 high, showing the texture with the same
 * scale on both axes: ρ = 64 / w texels of level 0 per pixel. */
static void isotropic_quad(int x, int y, int w) {
    int h = w < 12 ? w : 12;
    tex_quad((float)x, (float)y, (float)(x + w), (float)(y + h), 0, 0, 1, (float)h / (float)w);
}

/* A row of isotropic quads of the given widths, 3 pixels apart. */
static void quad_row(int y, const int *widths, int count) {
    int x = 3;
    for (int i = 0; i < count; i++) {
        isotropic_quad(x, y, widths[i]);
        x += widths[i] + 3;
    }
}

/* Which level each mipmap filter picks at λ = 1 ... 6 (ρ a power of two), and the two
 * NEAREST_MIPMAP filters at λ = 0.68, 1.42, 1.68, 2.42, 2.68, 3.42 (nearest level 1, 1,
 * 2, 2, 3, 3). Rows, top down: NEAREST_MIPMAP_NEAREST twice, LINEAR_MIPMAP_NEAREST,
 * NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR. */
SCENE(texsample_mip_levels, "texture sampling", 4, 0.0, 0) {
    static const int powers[6] = {32, 16, 8, 4, 2, 1};
    static const int others[6] = {40, 24, 20, 12, 10, 6};
    begin_scene();
    mip_texture(1);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    quad_row(112, powers, 6);
    quad_row(92, others, 6);
    filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST);
    quad_row(72, others, 6);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
    quad_row(52, powers, 6);
    filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
    quad_row(32, powers, 6);
    /* λ = 0 exactly is magnification: the magnification filter on level 0. */
    isotropic_quad(3, 4, 64);
}

/* The LOD bias at λ = 2 (16 x 16 quads): biases -2.75, -1.25, -0.75, 0.25, 0.75, 1.75,
 * 3.25 (λ = -0.75 magnifies). Rows, top down: LINEAR_MIPMAP_LINEAR with the texture's
 * GL_TEXTURE_LOD_BIAS, the same with the unit's (glTexEnv GL_TEXTURE_FILTER_CONTROL),
 * NEAREST_MIPMAP_NEAREST with each, and LINEAR_MIPMAP_LINEAR with half the bias in each
 * (they add). */
SCENE(texsample_mip_lod_bias, "texture sampling", 4, 0.0, 0) {
    static const float biases[7] = {-2.75f, -1.25f, -0.75f, 0.25f, 0.75f, 1.75f, 3.25f};
    begin_scene();
    mip_texture(1);
    for (int row = 0; row < 5; row++) {
        GLenum min = row == 2 || row == 3 ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR;
        filters(GL_TEXTURE_2D, min, GL_NEAREST);
        for (int i = 0; i < 7; i++) {
            float texture_bias = 0, unit_bias = 0;
            if (row == 0 || row == 2)
                texture_bias = biases[i];
            else if (row == 1 || row == 3)
                unit_bias = biases[i];
            else
                texture_bias = unit_bias = biases[i] / 2;
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, texture_bias);
            glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, unit_bias);
            int x = 3 + i * 18, y = 106 - row * 22;
            tex_rect(x, y, 16, 16);
        }
    }
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);
    log_error("end");
}

/* The LOD clamps and the level range, at λ = 1 ... 6. Rows, top down:
 * MIN_LOD 1.25 / MAX_LOD 3.75 with LINEAR_MIPMAP_LINEAR and NEAREST_MIPMAP_NEAREST;
 * BASE_LEVEL 2 / MAX_LEVEL 4 with both (λ counts from the base level, so the two
 * widest quads magnify it, and levels past 4 are never used); MIN_LOD = MAX_LOD = 2.25
 * (every fragment at λ 2.25); MAX_LOD -0.5 (every fragment magnified: level 0 through
 * the magnification filter). */
SCENE(texsample_mip_lod_clamp, "texture sampling", 4, 0.0, 0) {
    static const int powers[6] = {32, 16, 8, 4, 2, 1};
    begin_scene();
    for (int row = 0; row < 6; row++) {
        mip_texture((GLuint)(1 + row));
        filters(GL_TEXTURE_2D, row % 2 ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
        if (row < 2) {
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.25f);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.75f);
        } else if (row < 4) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 4);
        } else if (row == 4) {
            filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 2.25f);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.25f);
        } else {
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, -0.5f);
        }
        quad_row(112 - row * 20, powers, 6);
        if (row == 4 || row == 5)
            isotropic_quad(86, 112 - row * 20, 40);
    }
    log_error("end");
}

/* The filter within a level: a 64 x 64 texture whose level 0 is flat grey and whose
 * levels 1 to 5 hold distinct texels (blue alternating like a checkerboard), on
 * 32 x 32 quads (λ = 1: level 1 at one texel per pixel), the texel coordinates offset
 * by a quarter texel so that NEAREST and LINEAR differ (LINEAR mixes 3:1). Columns:
 * NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
 * LINEAR_MIPMAP_LINEAR. Top row at λ = 1, bottom row with a bias of 0.25 (λ = 1.25:
 * the *_MIPMAP_LINEAR filters take a quarter of level 2). */
SCENE(texsample_mip_texel_filter, "texture sampling", 4, 0.0, 0) {
    static const GLenum mins[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                   GL_LINEAR_MIPMAP_LINEAR};
    static const GLubyte grey[4] = {128, 128, 128, 255};
    static GLubyte pixels[32 * 32 * 4];
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    flat_level(GL_TEXTURE_2D, 0, 64, 64, grey);
    for (int level = 1; level <= 6; level++) {
        int size = 64 >> level;
        for (int j = 0; j < size; j++)
            for (int i = 0; i < size; i++)
                distinct_texel(i, j, size, size, pixels + (j * size + i) * 4);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    }
    const float q = 0.25f / 32.0f;
    for (int row = 0; row < 2; row++) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, row ? 0.25f : 0.0f);
        for (int f = 0; f < 4; f++) {
            filters(GL_TEXTURE_2D, mins[f], GL_NEAREST);
            float x = (float)(f * 32), y = (float)(76 - row * 56);
            tex_quad(x, y, x + 32, y + 32, q, q, 1 + q, 1 + q);
        }
    }
    log_error("end");
}

/* A camera at the origin looking down -z, tilted 20 degrees down, at a floor y = -1
 * from z = -0.9 to z = -40, its texture repeated 6 times across and 20 times along. */
static void receding_floor(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20, 1, 0, 0);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(-6, -1, -0.9f);
    glTexCoord2f(6, 0);
    glVertex3f(6, -1, -0.9f);
    glTexCoord2f(6, 20);
    glVertex3f(6, -1, -40);
    glTexCoord2f(0, 20);
    glVertex3f(-6, -1, -40);
    glEnd();
}

/* The mipmapped texture on the receding floor: bands of levels 0 (magnified, near) to 5
 * towards the horizon, with NEAREST_MIPMAP_NEAREST. */
SCENE(texsample_mip_perspective_nearest, "texture sampling", 4, 2.0, 1) {
    begin_scene();
    mip_texture(1);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    receding_floor();
}

/* The same with LINEAR_MIPMAP_LINEAR: the bands blend into each other. The levels are
 * a ramp of close colours (adjacent levels 30 steps apart at most) rather than the
 * distinct ones: llvmpipe's approximate log2 moves the blend fraction by up to 0.043,
 * which on the distinct colours (up to 190 steps apart) would be 8 steps; here it is
 * at most 2, and LINEAR_MIPMAP_NEAREST instead still differs by up to 15. */
SCENE(texsample_mip_perspective_linear, "texture sampling", 4, 2.0, 1) {
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    for (int level = 0; level < 7; level++) {
        const GLubyte ramp[4] = {(GLubyte)(40 + 30 * level), (GLubyte)(210 - 25 * level), (GLubyte)(60 + 28 * level), 255};
        flat_level(GL_TEXTURE_2D, level, 64 >> level, 64 >> level, ramp);
    }
    filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
    receding_floor();
}

/* glGenerateMipmap on a 64 x 64 checkerboard of 8-texel squares: levels 1 to 3 stay
 * checkerboards (4-, 2-, 1-texel squares), level 4 on are the average colour; shown at
 * λ = 1 ... 5 (top row), and level 3 magnified (BASE_LEVEL 3). GL_GENERATE_MIPMAP on a
 * 16 x 16 image of distinct texels: levels 1 and 2 magnified (BASE_LEVEL 1 and 2), and
 * the chain at λ = 1 ... 4 (bottom row). */
SCENE(texsample_mip_generate, "texture sampling", 4, 0.0, 0) {
    static const GLubyte yellow[4] = {240, 200, 40, 255}, blue[4] = {30, 60, 160, 255};
    static const int widths[5] = {32, 16, 8, 4, 2};
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    checker_texture(64, 64, 8, yellow, blue);
    glGenerateMipmap(GL_TEXTURE_2D);
    log_error("generate");
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    quad_row(112, widths, 5);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 3);
    tex_rect(80, 76, 32, 32);
    glBindTexture(GL_TEXTURE_2D, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    distinct_texture(16, 16);
    log_error("generate mipmap on upload");
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    tex_rect(4, 28, 48, 48);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    tex_rect(60, 28, 32, 32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    static const int small[4] = {8, 4, 2, 1};
    quad_row(8, small, 4);
}

/* Perspective-correct texture coordinates (§3.5, §3.8.8): an 8 x 8 checkerboard of
 * 1-texel squares on a floor receding from z = -1.2 to z = -8 and on a wall at an
 * angle, magnified or mildly minified everywhere (no mipmaps). Affine interpolation
 * bends the squares visibly. */
static void checker_room(GLenum filter) {
    static const GLubyte light[4] = {230, 230, 210, 255}, dark[4] = {40, 70, 120, 255};
    begin_scene();
    glBindTexture(GL_TEXTURE_2D, 1);
    checker_texture(8, 8, 1, light, dark);
    filters(GL_TEXTURE_2D, filter, filter);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(15, 1, 0, 0);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(-2, -1, -1.2f);
    glTexCoord2f(1, 0);
    glVertex3f(2, -1, -1.2f);
    glTexCoord2f(1, 1);
    glVertex3f(2, -1, -8);
    glTexCoord2f(0, 1);
    glVertex3f(-2, -1, -8);
    glTexCoord2f(0, 0);
    glVertex3f(0.4f, -0.9f, -2.2f);
    glTexCoord2f(1, 0);
    glVertex3f(2.5f, -0.9f, -7.5f);
    glTexCoord2f(1, 1);
    glVertex3f(2.5f, 2.0f, -7.5f);
    glTexCoord2f(0, 1);
    glVertex3f(0.4f, 2.0f, -2.2f);
    glEnd();
}

SCENE(texsample_perspective_nearest, "texture sampling", 1, 1.0, 1) {
    checker_room(GL_NEAREST);
}

SCENE(texsample_perspective_linear, "texture sampling", 3, 1.0, 1) {
    checker_room(GL_LINEAR);
}

/* Texture completeness (§3.8.10): an incomplete texture disables its unit, so the
 * fragment keeps the primary colour (green). Left to right, top row: a complete
 * texture (control); the same with a mipmap filter and only level 0; levels of the
 * wrong sizes with a mipmap filter; the same with LINEAR (only level 0 counts:
 * complete); a level of another internal format with a mipmap filter. Bottom row:
 * BASE_LEVEL 1 / MAX_LEVEL 3 with only levels 1 to 3 (complete); MAX_LEVEL 1 with levels
 * 0 and 1 (complete); MAX_LEVEL 0 (complete); a name never given an image; an
 * incomplete unit 0 under a complete unit 1 (unit 1 modulates the primary colour). */
SCENE(texsample_incomplete, "texture sampling", 1, 0.0, 0) {
    static const GLubyte colours[4][4] = {
        {230, 40, 40, 255}, {240, 220, 40, 255}, {50, 80, 230, 255}, {200, 60, 220, 255}};
    begin_scene();
    glColor3ub(40, 180, 90);
    /* 1: complete, LINEAR (magnified 3x: the NEAREST magnification filter). */
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(8, 8);
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_NEAREST);
    tex_rect(4, 100, 24, 24);
    /* 2: only level 0 under the default NEAREST_MIPMAP_LINEAR. */
    glBindTexture(GL_TEXTURE_2D, 2);
    distinct_texture(8, 8);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    tex_rect(28, 100, 24, 24);
    /* 3: levels 8x8, 4x4, 1x1, 1x1. */
    glBindTexture(GL_TEXTURE_2D, 3);
    distinct_texture(8, 8);
    flat_level(GL_TEXTURE_2D, 1, 4, 4, colours[0]);
    flat_level(GL_TEXTURE_2D, 2, 1, 1, colours[1]);
    flat_level(GL_TEXTURE_2D, 3, 1, 1, colours[2]);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    tex_rect(52, 100, 24, 24);
    /* 4: the same, LINEAR. */
    filters(GL_TEXTURE_2D, GL_LINEAR, GL_NEAREST);
    tex_rect(76, 100, 24, 24);
    /* 5: level 1 RGB under an RGBA level 0. */
    glBindTexture(GL_TEXTURE_2D, 4);
    distinct_texture(2, 2);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, colours[3]);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    tex_rect(100, 100, 24, 24);
    /* 6: levels 1 to 3 only, BASE_LEVEL 1, MAX_LEVEL 3: level 1 magnified. */
    glBindTexture(GL_TEXTURE_2D, 5);
    flat_level(GL_TEXTURE_2D, 1, 4, 4, colours[0]);
    flat_level(GL_TEXTURE_2D, 2, 2, 2, colours[1]);
    flat_level(GL_TEXTURE_2D, 3, 1, 1, colours[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    tex_rect(4, 70, 24, 24);
    /* ... and minified to λ = 1 from level 1: level 2. */
    tex_rect(4, 60, 2, 2);
    /* 7: MAX_LEVEL 1, levels 0 and 1; minified to λ = 1: level 1. */
    glBindTexture(GL_TEXTURE_2D, 6);
    flat_level(GL_TEXTURE_2D, 0, 8, 8, colours[2]);
    flat_level(GL_TEXTURE_2D, 1, 4, 4, colours[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    tex_rect(28, 70, 4, 4);
    tex_rect(36, 70, 16, 24);
    /* 8: MAX_LEVEL 0 with a mipmap filter. */
    glBindTexture(GL_TEXTURE_2D, 7);
    distinct_texture(8, 8);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
    tex_rect(52, 70, 24, 24);
    /* 9: no image at all. */
    glBindTexture(GL_TEXTURE_2D, 8);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    tex_rect(76, 70, 24, 24);
    /* 10: unit 0 incomplete (texture 2), unit 1 modulating texture 1. */
    glBindTexture(GL_TEXTURE_2D, 2);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_QUADS);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glVertex2f(100, 70);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glVertex2f(124, 70);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glVertex2f(124, 94);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glVertex2f(100, 94);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    log_error("end");
}

/* Source formats and types of the image, stored as RGBA8 and sampled NEAREST at 10
 * pixels per texel: 4 x 4 images in GL_UNSIGNED_SHORT_5_6_5 (RGB),
 * GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_BGRA / GL_UNSIGNED_BYTE, GL_FLOAT (values outside
 * [0, 1] clamp), and GL_LUMINANCE_ALPHA / GL_FLOAT into GL_LUMINANCE_ALPHA8. */
SCENE(texsample_source_types, "texture sampling", 1, 0.0, 0) {
    GLushort s565[16], s4444[16];
    GLubyte bgra[64];
    GLfloat rgba_float[64], la_float[32];
    for (int k = 0; k < 16; k++) {
        s565[k] = (GLushort)(((k * 2) << 11) | ((63 - k * 4) << 5) | (k % 4) * 9);
        s4444[k] = (GLushort)((k) | ((15 - k) << 4) | ((k * 5 % 16) << 8) | ((8 + k / 2) << 12));
        bgra[k * 4 + 0] = (GLubyte)(k * 16);
        bgra[k * 4 + 1] = (GLubyte)(200 - k * 8);
        bgra[k * 4 + 2] = (GLubyte)(40 + (k % 4) * 60);
        bgra[k * 4 + 3] = 255;
        rgba_float[k * 4 + 0] = -0.25f + k * 0.09f;
        rgba_float[k * 4 + 1] = 1.25f - k * 0.07f;
        rgba_float[k * 4 + 2] = (k % 3) * 0.4f;
        rgba_float[k * 4 + 3] = 1.0f;
        la_float[k * 2 + 0] = k / 15.0f;
        la_float[k * 2 + 1] = 1.0f;
    }
    begin_scene();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    struct { GLint internal; GLenum format, type; const void *data; int x, y; } cases[] = {
        {GL_RGB8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s565, 2, 84},
        {GL_RGBA8, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, s4444, 44, 84},
        {GL_RGBA8, GL_BGRA, GL_UNSIGNED_BYTE, bgra, 86, 84},
        {GL_RGBA8, GL_RGBA, GL_FLOAT, rgba_float, 2, 40},
        {GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, GL_FLOAT, la_float, 44, 40},
    };
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glBindTexture(GL_TEXTURE_2D, i + 1);
        glTexImage2D(GL_TEXTURE_2D, 0, cases[i].internal, 4, 4, 0, cases[i].format, cases[i].type, cases[i].data);
        filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
        tex_rect(cases[i].x, cases[i].y, 40, 40);
    }
    log_error("end");
}
