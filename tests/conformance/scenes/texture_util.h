/* Helpers the texture sampling scenes share (texture_sampling.c, texture_env.c,
 * texture_targets.c): a pixel-exact orthographic projection, textured quads placed on
 * pixel boundaries, and small textures of distinct texels.
 *
 * Placement rule: quads have integer window corners, so coverage is unambiguous, and
 * their texture coordinates are chosen so that a pixel centre's texel coordinate
 * (u = s * width) never falls on a texel boundary (NEAREST) or a texel centre (LINEAR):
 * an integer number of pixels per texel does both when it is even. */
#ifndef MINIGL_CONFORMANCE_SCENES_TEXTURE_UTIL_H
#define MINIGL_CONFORMANCE_SCENES_TEXTURE_UTIL_H

#include "util.h"

/* Window coordinates = object coordinates, z in [-1, 1]. */
static inline void pixel_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SCENE_SIZE, 0, SCENE_SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The quad [x0, x1) x [y0, y1) with texture coordinates (s0, t0) at its lower left
 * corner and (s1, t1) at its upper right one, in the current colour. */
static inline void tex_quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, t0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(s0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

/* A quad showing the whole texture once. */
static inline void tex_rect(int x, int y, int w, int h) {
    tex_quad((float)x, (float)y, (float)(x + w), (float)(y + h), 0, 0, 1, 1);
}

static inline void filters(GLenum target, GLenum min, GLenum mag) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)mag);
}

static inline void wraps(GLenum target, GLenum s, GLenum t) {
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)t);
}

/* Texel (i, j) of a w x h image of distinct colours: red grows with i, green with j,
 * blue alternates like a checkerboard, alpha opaque. */
static inline void distinct_texel(int i, int j, int w, int h, GLubyte *p) {
    p[0] = (GLubyte)(30 + (i * 220) / (w > 1 ? w - 1 : 1));
    p[1] = (GLubyte)(30 + (j * 220) / (h > 1 ? h - 1 : 1));
    p[2] = (GLubyte)((i + j) % 2 ? 230 : 40);
    p[3] = 255;
}

/* Uploads a w x h (at most 64 x 64) RGBA8 image of distinct texels to level 0 of the
 * bound GL_TEXTURE_2D. */
static inline void distinct_texture(int w, int h) {
    static GLubyte pixels[64 * 64 * 4];
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            distinct_texel(i, j, w, h, pixels + (j * w + i) * 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

/* A w x h (at most 64 x 64) RGBA8 image of one colour at `level` of `target` (a 2D
 * target or a cube face). */
static inline void flat_level(GLenum target, int level, int w, int h, const GLubyte rgba[4]) {
    static GLubyte pixels[64 * 64 * 4];
    for (int k = 0; k < w * h; k++)
        for (int c = 0; c < 4; c++)
            pixels[k * 4 + c] = rgba[c];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(target, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

/* A w x h (at most 64 x 64) checkerboard of squares of `square` texels, colours a and b
 * (a at texel (0, 0)), to level 0 of the bound GL_TEXTURE_2D. */
static inline void checker_texture(int w, int h, int square, const GLubyte a[4], const GLubyte b[4]) {
    static GLubyte pixels[64 * 64 * 4];
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            for (int c = 0; c < 4; c++)
                pixels[(j * w + i) * 4 + c] = ((i / square + j / square) % 2 ? b : a)[c];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

#endif
