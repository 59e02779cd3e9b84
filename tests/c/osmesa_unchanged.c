/*
 * osmesa_unchanged.c: a program written for Mesa's OSMesa and built against Mesa (its
 * headers, -lOSMesa, or -lGL -lOSMesa) or against an installed minigl (pkg-config),
 * never changed for minigl. The harness (capi/tests/cli.rs) runs it on Mesa, on minigl
 * installed under a prefix, and on Mesa's binaries redirected to minigl through a
 * `minigl dropin` directory.
 *
 * It prints the renderer and version strings (the harness checks whose library answered),
 * draws a blue clear, a red glRecti and a green triangle in a 32x24 RGBA buffer with an
 * orthographic projection on the pixel grid, and checks pixels that every conforming GL
 * produces exactly: the rectangle's 8x6 pixels (integer edges, pixel centres inside), the
 * triangle's interior, the background.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define W 32
#define H 24

static const GLubyte BLUE[4] = {0, 0, 255, 255};
static const GLubyte RED[4] = {255, 0, 0, 255};
static const GLubyte GREEN[4] = {0, 255, 0, 255};

static int is(const GLubyte *buffer, int x, int y, const GLubyte want[4]) {
    return memcmp(buffer + 4 * (y * W + x), want, 4) == 0;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(ctx != NULL, "OSMesaCreateContextExt");
    GLubyte *buffer = calloc(W * H, 4);
    CHECK(buffer != NULL, "calloc");
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    const GLubyte *renderer = glGetString(GL_RENDERER);
    const GLubyte *version = glGetString(GL_VERSION);
    CHECK(renderer != NULL && version != NULL, "glGetString: no current context behind the gl* calls?");
    printf("renderer: %s\n", (const char *)renderer);
    printf("version: %s\n", (const char *)version);

    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.0f, 0.0f);
    glRecti(4, 4, 12, 10);
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2i(16, 2);
    glVertex2i(30, 2);
    glVertex2i(16, 20);
    glEnd();
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR, "GL error");

    int red = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int inside = x >= 4 && x < 12 && y >= 4 && y < 10;
            red += is(buffer, x, y, RED);
            CHECK(!inside || is(buffer, x, y, RED), "pixel (%d, %d) of the rectangle is not red", x, y);
        }
    CHECK(red == 8 * 6, "%d red pixels, expected 48", red);
    CHECK(is(buffer, 0, 0, BLUE) && is(buffer, W - 1, H - 1, BLUE) && is(buffer, 14, 12, BLUE), "background");
    CHECK(is(buffer, 18, 4, GREEN) && is(buffer, 20, 8, GREEN) && is(buffer, 24, 3, GREEN), "triangle");
    CHECK(is(buffer, 29, 18, BLUE), "outside the triangle");

    OSMesaDestroyContext(ctx);
    free(buffer);
    printf("osmesa_unchanged: ok\n");
    return 0;
}
