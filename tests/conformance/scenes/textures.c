/* Texture objects, images and parameters (GL 2.1 §3.8.1–§3.8.4, §3.8.11–§3.8.13,
 * §6.1.3–§6.1.4), compared without sampling: each image goes in through glTexImage /
 * glTexSubImage, comes back through glGetTexImage and is drawn with glDrawPixels (so
 * the conversions show in the image, within one step of rounding), and the level
 * queries, parameters, environments and errors go to the log.
 *
 * Only formats Mesa stores with 8 bits per component (the unsized ones, the numbers
 * 1-4, the *8 sized ones) are read back: for the smaller sized formats Mesa keeps fewer
 * bits (RGBA4 as 4) and minigl, as the issue allows, keeps 8, so their texels differ. */
#include "util.h"

#include <stdio.h>
#include <string.h>

/* Logs the level parameters of `target` level `level`. (For a level without an image,
 * use log_empty_level: GL 2.1's table 6.17 makes its internal format 1, GL 3.0's RGBA,
 * which Mesa's compatibility contexts report.) */
static void log_level(const char *label, GLenum target, GLint level) {
    static const GLenum pnames[] = {
        GL_TEXTURE_WIDTH,          GL_TEXTURE_HEIGHT,        GL_TEXTURE_DEPTH,
        GL_TEXTURE_BORDER,         GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
        GL_TEXTURE_GREEN_SIZE,     GL_TEXTURE_BLUE_SIZE,     GL_TEXTURE_ALPHA_SIZE,
        GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE,
    };
    char line[512];
    int at = snprintf(line, sizeof line, "%s:", label);
    for (unsigned i = 0; i < sizeof pnames / sizeof pnames[0]; i++) {
        GLint v = -1;
        glGetTexLevelParameteriv(target, level, pnames[i], &v);
        at += snprintf(line + at, sizeof line - at, " %d", v);
    }
    log_text("%s", line);
    log_error(label);
}

/* The sizes of a level without an image: all zero. */
static void log_empty_level(const char *label, GLenum target, GLint level) {
    GLint w = -1, h = -1, red = -1;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_RED_SIZE, &red);
    log_text("%s: %d %d %d", label, w, h, red);
    log_error(label);
}

/* Draws `w` x `h` RGBA8 pixels at (x, y). */
static void draw_at(int x, int y, int w, int h, const GLubyte *pixels) {
    glWindowPos2i(x, y);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

/* A 4 x 2 image of distinct values in every component. */
static const GLubyte source_rgba[4 * 2 * 4] = {
    255, 0,   0,   255, 0,   255, 0,   200, 0,   0,   255, 150, 10,  20,  30,  40,
    128, 64,  32,  16,  250, 240, 230, 220, 1,   2,   3,   4,   99,  199, 149, 249,
};

SCENE(textures_internal_formats, "textures", 1, 0.0, 0) {
    static const GLint formats[] = {
        GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY,
        1,       2,      3,            4,                  GL_RGBA8, GL_RGB8,
        GL_LUMINANCE8, GL_ALPHA8, GL_INTENSITY8, GL_LUMINANCE8_ALPHA8,
    };
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, 1);
    for (unsigned i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        glTexImage2D(GL_TEXTURE_2D, 0, formats[i], 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, source_rgba);
        char label[64];
        snprintf(label, sizeof label, "internal 0x%X", (unsigned)formats[i]);
        log_level(label, GL_TEXTURE_2D, 0);
        GLubyte out[4 * 2 * 4];
        memset(out, 0xCD, sizeof out);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        /* Each texel 4 x 4 pixels on screen. */
        glPixelZoom(4.0f, 4.0f);
        draw_at(4 + (i % 4) * 24, 4 + (i / 4) * 12, 4, 2, out);
        glPixelZoom(1.0f, 1.0f);
        /* And as luminance and alpha bytes. */
        GLubyte la[4 * 2 * 2];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
        char line[128];
        int at = snprintf(line, sizeof line, "%s LA:", label);
        for (unsigned k = 0; k < sizeof la; k++)
            at += snprintf(line + at, sizeof line - at, " %d", la[k]);
        log_text("%s", line);
    }
    log_error("end");
}

SCENE(textures_source_types, "textures", 1, 0.0, 0) {
    /* One 2 x 1 RGBA8 texture per source format and type, read back as RGBA bytes. */
    static const GLushort s565[2] = {0xF81F, 0x07E0};
    static const GLushort s4444[2] = {0xF0A5, 0x5A0F};
    static const GLushort s5551[2] = {0xF801, 0x07FE};
    static const GLuint s8888[2] = {0xFF804020u, 0x10203040u};
    static const GLuint s1010102[2] = {0xC00FFC00u, 0x3FF003FFu};
    static const GLubyte s332[2] = {0xE3, 0x1C};
    static const GLfloat sfloat[8] = {0.0f, 0.25f, 0.5f, 1.0f, 1.5f, -0.5f, 0.75f, 0.125f};
    static const GLshort sshort[8] = {32767, 0, -32768, 16384, 100, -100, 8191, 32767};
    static const GLbyte sbyte[8] = {127, 0, -128, 64, 1, -1, 100, 127};
    static const GLubyte sbgr[6] = {10, 20, 30, 40, 50, 60};
    struct { GLenum format, type; const void *data; } cases[] = {
        {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s565},
        {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, s565},
        {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, s4444},
        {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, s4444},
        {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, s5551},
        {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, s5551},
        {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, s8888},
        {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, s8888},
        {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, s1010102},
        {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, s1010102},
        {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, s332},
        {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, s332},
        {GL_RGBA, GL_FLOAT, sfloat},
        {GL_RGBA, GL_SHORT, sshort},
        {GL_RGBA, GL_BYTE, sbyte},
        {GL_BGR, GL_UNSIGNED_BYTE, sbgr},
        {GL_LUMINANCE_ALPHA, GL_FLOAT, sfloat},
        {GL_RED, GL_FLOAT, sfloat},
        {GL_ALPHA, GL_SHORT, sshort},
    };
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, 2);
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 1, 0, cases[i].format, cases[i].type, cases[i].data);
        char label[64];
        snprintf(label, sizeof label, "0x%X 0x%X", cases[i].format, cases[i].type);
        log_error(label);
        GLubyte out[8];
        memset(out, 0xCD, sizeof out);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        glPixelZoom(6.0f, 6.0f);
        draw_at(4 + (i % 8) * 15, 4 + (i / 8) * 10, 2, 1, out);
        glPixelZoom(1.0f, 1.0f);
    }
    /* A packed type that does not fit the format. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, s565);
    log_error("packed mismatch");
}

SCENE(textures_sub_images_and_pack_modes, "textures", 1, 0.0, 0) {
    GLubyte zeros[8 * 8 * 4];
    memset(zeros, 60, sizeof zeros);
    glBindTexture(GL_TEXTURE_2D, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros);
    /* A 3 x 2 sub-image from a larger client image, with skips and a row length. */
    GLubyte big[6 * 5 * 4];
    for (unsigned k = 0; k < sizeof big; k++)
        big[k] = (GLubyte)(k * 13 + 7);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 6);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, big);
    log_error("sub image");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    /* Out of range, a level with no image, a bad format. */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 0, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, big);
    log_error("past the edge");
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, big);
    log_error("negative offset");
    glTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, big);
    log_error("no such level");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, big);
    log_error("depth into colour");
    /* Read back with pack modes: a row length and skips, into a sentinel-filled buffer. */
    GLubyte out[10 * 9 * 4];
    memset(out, 0xCD, sizeof out);
    glPixelStorei(GL_PACK_ROW_LENGTH, 10);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelZoom(8.0f, 8.0f);
    draw_at(4, 4, 10, 9, out);
    glPixelZoom(1.0f, 1.0f);
    /* A 1D texture and a 3D one. (Not a bordered one: Mesa's gallium drivers strip
     * texture borders, reporting the inner size and border 0; minigl keeps the border
     * as the spec says, tests/textures.rs checks it.) */
    glBindTexture(GL_TEXTURE_1D, 4);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, source_rgba);
    log_level("1D", GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_3D, 5);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, source_rgba);
    log_level("3D", GL_TEXTURE_3D, 0);
    GLubyte out3[2 * 2 * 2 * 4];
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out3);
    glPixelZoom(8.0f, 8.0f);
    draw_at(4, 84, 4, 2, out3);
    glPixelZoom(1.0f, 1.0f);
}

SCENE(textures_errors_and_proxies, "textures", 0, 0.0, 0) {
    GLubyte data[64 * 4];
    memset(data, 0, sizeof data);
    glBindTexture(GL_TEXTURE_2D, 6);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("bad target");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("negative level");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("internal format 5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("negative width");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, data);
    log_error("bitmap type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, data);
    log_error("stencil format");
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("cube face not square");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    log_error("depth internal, colour data");
    log_level("unchanged", GL_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    log_level("proxy 64x32", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 1 << 20, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    log_empty_level("proxy too wide", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    log_level("proxy cube", GL_PROXY_TEXTURE_CUBE_MAP, 0);
    log_empty_level("level without image", GL_TEXTURE_2D, 3);
    /* Object errors. */
    glBindTexture(GL_TEXTURE_1D, 6);
    log_error("rebind to another target");
    log_integers("binding 1D", GL_TEXTURE_BINDING_1D, 1);
    log_integers("binding 2D", GL_TEXTURE_BINDING_2D, 1);
    GLuint names[2];
    glGenTextures(-1, names);
    log_error("gen -1");
    glGenTextures(2, names);
    log_text("is texture before bind: %d", glIsTexture(names[0]));
    glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]);
    log_text("is texture after bind: %d", glIsTexture(names[0]));
    glDeleteTextures(1, &names[0]);
    log_integers("cube binding after delete", GL_TEXTURE_BINDING_CUBE_MAP, 1);
    glActiveTexture(GL_TEXTURE0 + 1000);
    log_error("active texture 1000");
    glActiveTexture(GL_TEXTURE3);
    log_integers("active texture", GL_ACTIVE_TEXTURE, 1);
    log_integers("binding 2D on unit 3", GL_TEXTURE_BINDING_2D, 1);
    log_integers("max 3D size", GL_MAX_3D_TEXTURE_SIZE, 1);
    paint_all(20, 40, 60);
}

SCENE(textures_parameters_and_environment, "textures", 0, 0.0, 0) {
    static const GLenum pnames[] = {
        GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
        GL_TEXTURE_WRAP_R,     GL_TEXTURE_MIN_LOD,    GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL,
        GL_TEXTURE_MAX_LEVEL,  GL_TEXTURE_PRIORITY,   GL_GENERATE_MIPMAP, GL_TEXTURE_COMPARE_MODE,
        GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_LOD_BIAS,
    };
    glBindTexture(GL_TEXTURE_2D, 9);
    for (int pass = 0; pass < 2; pass++) {
        char line[512];
        int at = snprintf(line, sizeof line, "params %d:", pass);
        for (unsigned i = 0; i < sizeof pnames / sizeof pnames[0]; i++) {
            GLfloat v = -7;
            glGetTexParameterfv(GL_TEXTURE_2D, pnames[i], &v);
            at += snprintf(line + at, sizeof line - at, " %g", v);
        }
        GLfloat border[4];
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        at += snprintf(line + at, sizeof line - at, " border %g %g %g %g", border[0], border[1], border[2], border[3]);
        log_text("%s", line);
        log_error("get");
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -3.5f);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 7.25f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 2.0f);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.5f);
        static const GLfloat border_color[4] = {0.25f, 1.5f, -1.0f, 0.5f};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border_color);
        log_error("set");
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    log_error("mipmap mag filter");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST);
    log_error("bad wrap");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    log_error("negative base level");
    glTexParameteri(GL_TEXTURE_2D, GL_FOG_MODE, GL_LINEAR);
    log_error("bad pname");
    /* The environment, per unit. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    static const GLfloat env_color[4] = {0.5f, 0.25f, 2.0f, -1.0f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 3.0f);
    log_error("alpha scale 3");
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
    log_error("dot3 for alpha");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ONE);
    log_error("bad mode");
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -2.0f);
    static const GLenum env_pnames[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB,
                                        GL_SOURCE2_RGB, GL_OPERAND1_RGB, GL_OPERAND0_ALPHA, GL_RGB_SCALE,
                                        GL_ALPHA_SCALE};
    for (int unit = 0; unit < 2; unit++) {
        glActiveTexture(GL_TEXTURE0 + unit);
        char line[512];
        int at = snprintf(line, sizeof line, "env %d:", unit);
        for (unsigned i = 0; i < sizeof env_pnames / sizeof env_pnames[0]; i++) {
            GLint v = -7;
            glGetTexEnviv(GL_TEXTURE_ENV, env_pnames[i], &v);
            at += snprintf(line + at, sizeof line - at, " 0x%X", (unsigned)v);
        }
        GLfloat c[4], bias = 0;
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
        at += snprintf(line + at, sizeof line - at, " color %g %g %g %g bias %g", c[0], c[1], c[2], c[3], bias);
        log_text("%s", line);
    }
    log_error("end");
    paint_all(60, 40, 20);
}

SCENE(textures_copies_and_mipmaps, "textures", 1, 0.0, 0) {
    /* A framebuffer pattern to copy from. */
    paint_all(30, 60, 90);
    paint(8, 8, 8, 8, 250, 10, 20);
    paint(16, 8, 8, 8, 10, 240, 30);
    paint(8, 16, 8, 8, 40, 50, 230);
    paint(16, 16, 8, 8, 200, 200, 20);
    glDisable(GL_SCISSOR_TEST);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, 1);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 16, 16, 0);
    log_level("copy", GL_TEXTURE_2D, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 14, 18, 8, 4);
    log_error("sub copy");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 12, 12, 0, 0, 8, 8);
    log_error("sub copy past the edge");
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    log_error("copy to a proxy");
    /* Mipmaps of the copy, each level read back and drawn. */
    glGenerateMipmap(GL_TEXTURE_2D);
    log_error("generate");
    static GLubyte out[16 * 16 * 4];
    int x = 40;
    for (int level = 0; level <= 4; level++) {
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
        log_text("level %d: %d x %d", level, w, h);
        glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, out);
        int zoom = 16 >> level;
        glPixelZoom(zoom > 1 ? (float)zoom / 2.0f : 1.0f, zoom > 1 ? (float)zoom / 2.0f : 1.0f);
        draw_at(x, 40, w, h, out);
        x += 18;
    }
    glPixelZoom(1.0f, 1.0f);
    /* GL_GENERATE_MIPMAP after a sub-image of the base level. */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    static const GLubyte white[4 * 4 * 4] = {
        255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255,
        255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255,
        255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255,
        255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255,
    };
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glPixelZoom(8.0f, 8.0f);
    draw_at(40, 80, 4, 4, out);
    glPixelZoom(1.0f, 1.0f);
    /* A luminance copy of the blue square. */
    glBindTexture(GL_TEXTURE_1D, 2);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE_ALPHA, 6, 18, 6, 0);
    log_level("1D copy", GL_TEXTURE_1D, 0);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glPixelZoom(4.0f, 4.0f);
    draw_at(4, 100, 6, 1, out);
    glPixelZoom(1.0f, 1.0f);
}
