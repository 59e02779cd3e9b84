/*
 * osmesa_legacy.c: a classic OSMesa program, written against Mesa's headers and API
 * only (GL/osmesa.h, GL/gl.h), checking what minigl does with it.
 *
 * Sections: the RGBA context of Mesa's demos (OSMesaCreateContextExt(OSMESA_RGBA, 16, 0,
 * 0, NULL), a malloc'd buffer), cleared and scissor-cleared, with the pixels checked in
 * the buffer (bottom row first); the OSMesa queries; the depth buffer; OSMESA_Y_UP = 0
 * and OSMESA_ROW_LENGTH; each other format (BGRA, ARGB, RGB, BGR, RGB_565) with its
 * bytes; argument errors of the create and bind calls; OSMesaGetProcAddress; and the
 * demo's teardown order (the buffer freed before the context is destroyed).
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

#define W 20
#define H 12

static const GLubyte A[4] = {255, 0, 51, 255};
static const GLubyte B[4] = {16, 32, 224, 96};

static void clear_to(const GLubyte c[4]) {
    glClearColor(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* The test image: A everywhere, B in the lower-left quadrant plus one pixel at the top
 * right, so that a flipped image differs. */
static void draw_test_image(void) {
    glDisable(GL_SCISSOR_TEST);
    clear_to(A);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, W / 2, H / 2);
    clear_to(B);
    glScissor(W - 1, H - 1, 1, 1);
    clear_to(B);
    glDisable(GL_SCISSOR_TEST);
}

static const GLubyte *expected(int x, int y) {
    int in_quadrant = x < W / 2 && y < H / 2;
    int corner = x == W - 1 && y == H - 1;
    return in_quadrant || corner ? B : A;
}

/* Checks an RGBA buffer whose row `row` in memory holds image row y = map(row). */
static void check_rgba(const GLubyte *buf, int row_length, int y_up, const char *what) {
    for (int y = 0; y < H; y++) {
        int row = y_up ? y : H - 1 - y;
        for (int x = 0; x < W; x++) {
            const GLubyte *got = buf + 4 * (row * row_length + x);
            const GLubyte *want = expected(x, y);
            CHECK(memcmp(got, want, 4) == 0, "%s: pixel (%d, %d) = %d %d %d %d, expected %d %d %d %d", what, x, y,
                  got[0], got[1], got[2], got[3], want[0], want[1], want[2], want[3]);
        }
    }
}

static void check_integer(GLint pname, GLint want, const char *name) {
    GLint v = -12345;
    OSMesaGetIntegerv(pname, &v);
    CHECK(v == want, "OSMesaGetIntegerv(%s) = %d, expected %d", name, v, want);
}

static void rgba_context(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(ctx != NULL, "OSMesaCreateContextExt");
    GLubyte *buffer = malloc(W * H * 4 * sizeof(GLubyte));
    CHECK(buffer != NULL, "malloc");
    CHECK(OSMesaGetCurrentContext() == NULL, "current before OSMesaMakeCurrent");
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    CHECK(OSMesaGetCurrentContext() == ctx, "OSMesaGetCurrentContext");

    GLint bits = -1;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    CHECK(bits == 16, "GL_DEPTH_BITS = %d", bits);
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    CHECK(bits == 0, "GL_STENCIL_BITS = %d", bits);
    GLboolean doublebuffer = 7;
    glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
    CHECK(doublebuffer == GL_FALSE, "OSMesa contexts are single buffered");
    const GLubyte *version = glGetString(GL_VERSION);
    CHECK(version != NULL && version[0] >= '1' && version[0] <= '9', "GL_VERSION");

    draw_test_image();
    glFinish();
    check_rgba(buffer, W, 1, "RGBA, Y_UP");

    /* OSMesa's own state. */
    check_integer(OSMESA_WIDTH, W, "OSMESA_WIDTH");
    check_integer(OSMESA_HEIGHT, H, "OSMESA_HEIGHT");
    check_integer(OSMESA_FORMAT, OSMESA_RGBA, "OSMESA_FORMAT");
    check_integer(OSMESA_TYPE, GL_UNSIGNED_BYTE, "OSMESA_TYPE");
    check_integer(OSMESA_ROW_LENGTH, 0, "OSMESA_ROW_LENGTH");
    check_integer(OSMESA_Y_UP, 1, "OSMESA_Y_UP");
    GLint max_width = 0, max_height = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
    CHECK(max_width >= 4096 && max_height >= 4096, "OSMESA_MAX_WIDTH/HEIGHT = %d/%d", max_width, max_height);

    GLint w = 0, h = 0, format = 0;
    void *color = NULL;
    CHECK(OSMesaGetColorBuffer(ctx, &w, &h, &format, &color), "OSMesaGetColorBuffer");
    CHECK(w == W && h == H && format == OSMESA_RGBA && color == buffer, "OSMesaGetColorBuffer = %d x %d, 0x%X, %p",
          w, h, format, color);

    /* The depth buffer: one 32-bit value per pixel, 16 significant bits here. */
    GLint bytes = 0;
    void *depth = NULL;
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    CHECK(OSMesaGetDepthBuffer(ctx, &w, &h, &bytes, &depth), "OSMesaGetDepthBuffer");
    CHECK(w == W && h == H && bytes == 4 && depth != NULL, "OSMesaGetDepthBuffer = %d x %d, %d bytes", w, h, bytes);
    const uint32_t *z = depth;
    for (int i = 0; i < W * H; i++)
        CHECK(z[i] == 32768, "depth[%d] = %u, expected round(0.5 * 65535)", i, z[i]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 0, 1, 1);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    CHECK(z[0] == 32768 && z[1] == 65535 && z[2] == 32768, "depth after a scissored clear: %u %u %u", z[0], z[1],
          z[2]);

    /* OSMESA_Y_UP = 0: the first row in memory is the top row. */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    check_integer(OSMESA_Y_UP, 0, "OSMESA_Y_UP");
    glFinish();
    check_rgba(buffer, W, 0, "RGBA, Y down");
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    glFinish();
    check_rgba(buffer, W, 1, "RGBA, Y_UP again");
    CHECK_GL_ERROR(GL_NO_ERROR);

    /* OSMesaPixelStore errors, as classic Mesa's. */
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    OSMesaPixelStore(0x7777, 1);
    CHECK_GL_ERROR(GL_INVALID_ENUM);
    check_integer(OSMESA_ROW_LENGTH, 0, "OSMESA_ROW_LENGTH after errors");

    /* OSMESA_ROW_LENGTH: rows of W + 3 pixels; the padding is never written. A newly
       bound buffer is the colour buffer as it stands (minigl renders into RGBA buffers
       directly, as classic Mesa did), so the image is drawn again. */
    const int row_length = W + 3;
    GLubyte *padded = malloc((size_t)row_length * H * 4);
    CHECK(padded != NULL, "malloc");
    memset(padded, 0xAB, (size_t)row_length * H * 4);
    CHECK(OSMesaMakeCurrent(ctx, padded, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent (padded)");
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
    check_integer(OSMESA_ROW_LENGTH, row_length, "OSMESA_ROW_LENGTH");
    draw_test_image();
    glFinish();
    check_rgba(padded, row_length, 1, "RGBA, row length W + 3");
    for (int y = 0; y < H; y++)
        for (int x = W; x < row_length; x++)
            for (int c = 0; c < 4; c++)
                CHECK(padded[4 * (y * row_length + x) + c] == 0xAB, "padding written at (%d, %d)", x, y);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    CHECK(OSMesaGetColorBuffer(ctx, &w, &h, &format, &color) && color == padded, "color buffer after rebind");

    /* Bad arguments: GL_FALSE and nothing changes. */
    CHECK(!OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H), "null buffer accepted");
    CHECK(!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 0, H), "width 0 accepted");
    CHECK(!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, -1), "height -1 accepted");
    CHECK(!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, max_width + 1, H), "width above the maximum accepted");
    CHECK(!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_SHORT_5_6_5, W, H), "RGBA with 5_6_5 accepted");
    CHECK(!OSMesaMakeCurrent(ctx, buffer, GL_FLOAT + 0x100, W, H), "bad type accepted");
    CHECK(!OSMesaMakeCurrent(NULL, buffer, GL_UNSIGNED_BYTE, W, H), "null context accepted");
    CHECK(OSMesaGetCurrentContext() == ctx, "current context changed by failed binds");
    CHECK(OSMesaGetColorBuffer(ctx, &w, &h, &format, &color) && color == padded && w == W,
          "color buffer changed by failed binds");

    /* OSMesaGetProcAddress finds gl*, OSMesa* and mgl* functions. */
    typedef void (*ClearColorFn)(GLclampf, GLclampf, GLclampf, GLclampf);
    typedef void (*ClearFn)(GLbitfield);
    ClearColorFn clear_color = (ClearColorFn)OSMesaGetProcAddress("glClearColor");
    ClearFn clear = (ClearFn)OSMesaGetProcAddress("glClear");
    CHECK(clear_color != NULL && clear != NULL, "OSMesaGetProcAddress(glClearColor / glClear)");
    CHECK(OSMesaGetProcAddress("OSMesaGetCurrentContext") != NULL, "OSMesaGetProcAddress(OSMesa*)");
    CHECK(OSMesaGetProcAddress("OSMesaGetProcAddress") != NULL, "OSMesaGetProcAddress(itself)");
    CHECK(OSMesaGetProcAddress("mglSwapBuffers") != NULL, "OSMesaGetProcAddress(mgl*)");
    CHECK(OSMesaGetProcAddress("glNoSuchFunction") == NULL, "OSMesaGetProcAddress(unknown)");
    CHECK(OSMesaGetProcAddress("") == NULL, "OSMesaGetProcAddress(\"\")");
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H), "rebind");
    clear_color(0.0f, 1.0f, 0.0f, 1.0f);
    clear(GL_COLOR_BUFFER_BIT);
    glFinish();
    for (int i = 0; i < W * H; i++)
        CHECK(buffer[4 * i] == 0 && buffer[4 * i + 1] == 255 && buffer[4 * i + 2] == 0 && buffer[4 * i + 3] == 255,
              "pixel %d after clears through OSMesaGetProcAddress", i);

    OSMesaColorClamp(GL_TRUE);
    OSMesaPostprocess(ctx, "pp_jimenezmlaa", 0);
    CHECK_GL_ERROR(GL_NO_ERROR);

    /* Release: no current context, GL calls do nothing. */
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0), "release");
    CHECK(OSMesaGetCurrentContext() == NULL, "current after release");
    CHECK(glGetError() == GL_NO_ERROR, "glGetError without a context");
    check_integer(OSMESA_WIDTH, 0, "OSMESA_WIDTH without a context");

    /* Teardown in the order of Mesa's osdemo.c: free the buffer, then destroy. */
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H), "rebind");
    free(padded);
    free(buffer);
    OSMesaDestroyContext(ctx);
    CHECK(OSMesaGetCurrentContext() == NULL, "destroyed context still current");
}

/* One pixel of each format after a clear to (10, 200, 30, 250). */
typedef struct {
    GLenum format;
    const char *name;
    GLenum type;
    int bytes;
    GLubyte pixel[4];
} FormatCase;

static void other_formats(void) {
    const FormatCase cases[] = {
        {OSMESA_BGRA, "BGRA", GL_UNSIGNED_BYTE, 4, {30, 200, 10, 250}},
        {OSMESA_ARGB, "ARGB", GL_UNSIGNED_BYTE, 4, {250, 10, 200, 30}},
        {OSMESA_RGB, "RGB", GL_UNSIGNED_BYTE, 3, {10, 200, 30, 0}},
        {OSMESA_BGR, "BGR", GL_UNSIGNED_BYTE, 3, {30, 200, 10, 0}},
        /* 5-6-5 in a native 16-bit word: round(10/255*31) = 1, round(200/255*63) = 49,
         * round(30/255*31) = 4 -> 0x0E24. Checked as a uint16_t below. */
        {OSMESA_RGB_565, "RGB_565", GL_UNSIGNED_SHORT_5_6_5, 2, {0, 0, 0, 0}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const FormatCase *fc = &cases[i];
        OSMesaContext ctx = OSMesaCreateContext(fc->format, NULL);
        CHECK(ctx != NULL, "OSMesaCreateContext(%s)", fc->name);
        size_t size = (size_t)W * H * fc->bytes;
        GLubyte *buffer = malloc(size + 8);
        CHECK(buffer != NULL, "malloc");
        memset(buffer, 0x5A, size + 8);
        GLenum wrong = fc->type == GL_UNSIGNED_BYTE ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
        CHECK(!OSMesaMakeCurrent(ctx, buffer, wrong, W, H), "%s accepted type 0x%X", fc->name, wrong);
        CHECK(OSMesaMakeCurrent(ctx, buffer, fc->type, W, H), "OSMesaMakeCurrent(%s)", fc->name);

        /* OSMesaCreateContext's buffers are Mesa's defaults: 24 depth, 8 stencil bits. */
        GLint bits = -1;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        CHECK(bits == 24, "%s: GL_DEPTH_BITS = %d", fc->name, bits);
        glGetIntegerv(GL_STENCIL_BITS, &bits);
        CHECK(bits == 8, "%s: GL_STENCIL_BITS = %d", fc->name, bits);
        check_integer(OSMESA_FORMAT, (GLint)fc->format, "OSMESA_FORMAT");
        check_integer(OSMESA_TYPE, (GLint)fc->type, "OSMESA_TYPE");

        glClearColor(10 / 255.0f, 200 / 255.0f, 30 / 255.0f, 250 / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        for (int p = 0; p < W * H; p++) {
            const GLubyte *got = buffer + (size_t)p * fc->bytes;
            if (fc->format == OSMESA_RGB_565) {
                uint16_t v;
                memcpy(&v, got, 2);
                CHECK(v == 0x0E24, "RGB_565 pixel %d = 0x%04X, expected 0x0E24", p, v);
            } else {
                CHECK(memcmp(got, fc->pixel, fc->bytes) == 0, "%s pixel %d = %d %d %d", fc->name, p, got[0], got[1],
                      got[2]);
            }
        }
        for (int k = 0; k < 8; k++)
            CHECK(buffer[size + k] == 0x5A, "%s: wrote past the buffer", fc->name);

        /* A different size reallocates the framebuffer; the image starts cleared. */
        CHECK(OSMesaMakeCurrent(ctx, buffer, fc->type, W / 2, H / 2), "smaller rebind");
        check_integer(OSMESA_WIDTH, W / 2, "OSMESA_WIDTH after rebind");
        GLint v[4];
        glGetIntegerv(GL_VIEWPORT, v);
        CHECK(v[2] == W && v[3] == H, "viewport is set by the first bind only: %d x %d", v[2], v[3]);

        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        free(buffer);
    }
}

static void create_errors(void) {
    /* The attribute list: defaults, and what Mesa rejects. */
    const int defaults[] = {0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(defaults, NULL);
    CHECK(ctx != NULL, "OSMesaCreateContextAttribs(defaults)");
    GLubyte pixel[4];
    CHECK(OSMesaMakeCurrent(ctx, pixel, GL_UNSIGNED_BYTE, 1, 1), "bind 1x1");
    GLint bits = -1;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    CHECK(bits == 0, "default attribute list: GL_DEPTH_BITS = %d", bits);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);

    const int full[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 32, OSMESA_STENCIL_BITS, 8,
                        OSMESA_ACCUM_BITS, 16, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext shared = OSMesaCreateContextAttribs(full, ctx);
    CHECK(shared != NULL, "OSMesaCreateContextAttribs(full list, shared)");
    CHECK(OSMesaMakeCurrent(shared, pixel, GL_UNSIGNED_BYTE, 1, 1), "bind BGRA 1x1");
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    CHECK(bits == 24, "depth 32 with stencil is Mesa's Z24S8: GL_DEPTH_BITS = %d", bits);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);

    const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                        OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
    CHECK(OSMesaCreateContextAttribs(core, NULL) == NULL, "core profile accepted");
    const int too_new[] = {OSMESA_CONTEXT_MAJOR_VERSION, 9, 0};
    CHECK(OSMesaCreateContextAttribs(too_new, NULL) == NULL, "GL 9.0 accepted");
    const int unknown[] = {0x7F7F, 1, 0};
    CHECK(OSMesaCreateContextAttribs(unknown, NULL) == NULL, "unknown attribute accepted");
    const int negative[] = {OSMESA_DEPTH_BITS, -1, 0};
    CHECK(OSMesaCreateContextAttribs(negative, NULL) == NULL, "negative depth bits accepted");
    const int bad_format[] = {OSMESA_FORMAT, GL_LUMINANCE, 0};
    CHECK(OSMesaCreateContextAttribs(bad_format, NULL) == NULL, "GL_LUMINANCE format accepted");
    CHECK(OSMesaCreateContextExt(0x1234, 16, 0, 0, NULL) == NULL, "bad format accepted");

    /* Color index: accepted at creation, but cannot be bound (as in gallium Mesa). */
    OSMesaContext ci = OSMesaCreateContext(OSMESA_COLOR_INDEX, NULL);
    CHECK(ci != NULL, "OSMESA_COLOR_INDEX rejected at creation");
    CHECK(!OSMesaMakeCurrent(ci, pixel, GL_UNSIGNED_BYTE, 1, 1), "color-index context bound");
    OSMesaDestroyContext(ci);

    /* Mesa's depth choices: fewer than 16 bits without stencil is no depth buffer. */
    OSMesaContext shallow = OSMesaCreateContextExt(OSMESA_RGBA, 8, 0, 0, NULL);
    CHECK(shallow != NULL, "OSMesaCreateContextExt(8 depth bits)");
    CHECK(OSMesaMakeCurrent(shallow, pixel, GL_UNSIGNED_BYTE, 1, 1), "bind");
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    CHECK(bits == 0, "8 depth bits: GL_DEPTH_BITS = %d", bits);
    GLint w = 9, h = 9, bytes = 9;
    void *depth = &w;
    CHECK(!OSMesaGetDepthBuffer(shallow, &w, &h, &bytes, &depth), "depth buffer without depth bits");
    CHECK(w == 0 && h == 0 && bytes == 0 && depth == NULL, "OSMesaGetDepthBuffer failure outputs");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(shallow);

    OSMesaDestroyContext(shared);
    OSMesaDestroyContext(ctx);
}

int main(void) {
    rgba_context();
    other_formats();
    create_errors();
    printf("osmesa_legacy: ok\n");
    return 0;
}
