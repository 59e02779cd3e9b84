/*
 * random_calls.c: a seeded random sequence of GL calls through the C ABI (issue 16).
 *
 * Thousands of calls with valid and invalid arguments: enums from the real ones and
 * from nonsense, negative and huge sizes, NaN and infinite floats, calls inside and
 * outside glBegin/glEnd, draws from client arrays and buffer objects, pixel rectangles
 * with random pack and unpack modes, buffer objects created, filled, mapped and deleted.
 * Every pointer handed to GL is either NULL or client memory large enough for what
 * the arguments can make GL touch (the pixel-store modes are bounded so that holds):
 * a pointer GL may not read is the program's fault, not what this test is after.
 *
 * After every call glGetError must return GL_NO_ERROR or one of the GL error codes,
 * and every SEEDS_CHECK calls the framebuffer size and the matrix mode must read back
 * sane. The Rust harness runs it plainly and under valgrind's memcheck (when
 * installed), which must see no invalid read or write. `random_calls SEED CALLS`
 * runs one longer sequence.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define SIZE 32
#define SEEDS 4
#define CALLS 2500
#define CHECK_EVERY 64
/* Client memory for pixels, arrays and buffer data: larger than any bounded use. */
#define SCRATCH_BYTES (512 * 1024)
/* Vertices the client arrays and index lists stay within. */
#define VERTICES 64

static uint64_t state;

static uint32_t next(void) {
    /* xorshift64* */
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return (uint32_t)((state * 2685821657736338717ull) >> 32);
}

static int below(int n) { return (int)(next() % (uint32_t)n); }

static float any_float(void) {
    static const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1e30f, -1e30f, 1e-30f};
    switch (below(8)) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return specials[below(8)];
    default: return ((float)below(2001) - 1000.0f) / 250.0f;
    }
}

static int any_int(void) {
    static const int specials[] = {0, 1, -1, 2, 7, 64, 65536, -65536, 0x7fffffff, (int)0x80000000};
    return below(3) == 0 ? specials[below(10)] : below(129) - 64;
}

/* A real enum most of the time, else a nonsense one. */
static GLenum pick(const GLenum *list, int n) {
    return below(8) == 0 ? (GLenum)(next() & 0xffff) : list[below(n)];
}
#define PICK(list) pick(list, (int)(sizeof(list) / sizeof(list[0])))

static const GLenum caps[] = {GL_DEPTH_TEST, GL_BLEND, GL_STENCIL_TEST, GL_CULL_FACE, GL_LIGHTING,
                              GL_LIGHT0, GL_LIGHT7, GL_FOG, GL_SCISSOR_TEST, GL_ALPHA_TEST,
                              GL_COLOR_LOGIC_OP, GL_NORMALIZE, GL_POLYGON_OFFSET_FILL,
                              GL_LINE_STIPPLE, GL_POLYGON_STIPPLE, GL_COLOR_MATERIAL,
                              GL_CLIP_PLANE0, GL_TEXTURE_2D, GL_POINT_SMOOTH};
static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                               GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
static const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL,
                               GL_GEQUAL, GL_ALWAYS};
static const GLenum factors[] = {GL_ZERO, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_COLOR,
                                 GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR};
static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_RED, GL_ALPHA, GL_LUMINANCE,
                                 GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX,
                                 GL_COLOR_INDEX};
static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT,
                               GL_INT, GL_FLOAT, GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5,
                               GL_UNSIGNED_INT_8_8_8_8_REV};
static const GLenum store[] = {GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
                               GL_UNPACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                               GL_PACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST};
static const GLenum array_types[] = {GL_FLOAT, GL_DOUBLE, GL_SHORT, GL_INT, GL_UNSIGNED_BYTE, GL_BYTE};
static const GLenum index_types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
static const GLenum client_arrays[] = {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY,
                                       GL_TEXTURE_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                       GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};
static const GLenum gets[] = {GL_VIEWPORT, GL_MATRIX_MODE, GL_MODELVIEW_MATRIX, GL_DEPTH_RANGE,
                              GL_MAX_LIGHTS, GL_COLOR_CLEAR_VALUE, GL_CURRENT_COLOR,
                              GL_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_SIZE, GL_LIGHT_MODEL_AMBIENT};

static unsigned char *scratch;
static GLuint buffers[4];

/* Pack and unpack modes stay within what SCRATCH_BYTES holds for 64 × 64 pixels. */
static void pixel_store(void) {
    GLenum pname = PICK(store);
    GLint value;
    switch (below(4)) {
    case 0: value = 1 << below(4); break;
    case 1: value = below(9); break;
    case 2: value = any_int(); break; /* possibly out of range: an error, or clamped below */
    default: value = below(65); break;
    }
    glPixelStorei(pname, value);
    /* Keep whatever stuck bounded, so the pixel commands stay inside `scratch`. */
    GLint row_length, skip;
    glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
    if (row_length > 64) glPixelStorei(GL_PACK_ROW_LENGTH, 64);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
    if (row_length > 64) glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &skip);
    if (skip > 8) glPixelStorei(GL_PACK_SKIP_ROWS, 8);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip);
    if (skip > 8) glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
}

static void one_call(void) {
    switch (below(34)) {
    case 0: glEnable(PICK(caps)); break;
    case 1: glDisable(PICK(caps)); break;
    case 2: glBlendFunc(PICK(factors), PICK(factors)); break;
    case 3: glDepthFunc(PICK(funcs)); break;
    case 4: glStencilFunc(PICK(funcs), any_int(), (GLuint)next()); break;
    case 5: glClearColor(any_float(), any_float(), any_float(), any_float()); break;
    case 6: glClear((GLbitfield)(below(4) == 0 ? next() : (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) & next())); break;
    case 7: glViewport(any_int(), any_int(), any_int(), any_int()); break;
    case 8: glScissor(any_int(), any_int(), any_int(), any_int()); break;
    case 9: {
        static const GLenum matrix_modes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
        glMatrixMode(PICK(matrix_modes));
        break;
    }
    case 10:
        switch (below(6)) {
        case 0: glPushMatrix(); break;
        case 1: glPopMatrix(); break;
        case 2: glLoadIdentity(); break;
        case 3: glRotatef(any_float(), any_float(), any_float(), any_float()); break;
        case 4: glFrustum(any_float(), any_float(), any_float(), any_float(), any_float(), any_float()); break;
        default: glOrtho(any_float(), any_float(), any_float(), any_float(), any_float(), any_float()); break;
        }
        break;
    case 11: case 12: {
        /* A primitive in immediate mode, with attribute calls and an illegal one. */
        int n = below(12);
        glBegin(PICK(modes));
        for (int i = 0; i < n; i++) {
            if (below(2)) glColor4f(any_float(), any_float(), any_float(), any_float());
            if (below(3) == 0) glNormal3f(any_float(), any_float(), any_float());
            if (below(20) == 0) glEnable(GL_BLEND); /* INVALID_OPERATION inside */
            glVertex3f(any_float() * 0.3f, any_float() * 0.3f, any_float() * 0.3f);
        }
        glEnd();
        break;
    }
    case 13: {
        GLfloat v[4] = {any_float(), any_float(), any_float(), any_float()};
        static const GLenum light_params[] = {GL_POSITION, GL_DIFFUSE, GL_SPOT_CUTOFF, GL_SPOT_EXPONENT,
                                              GL_CONSTANT_ATTENUATION, GL_SPOT_DIRECTION};
        glLightfv(GL_LIGHT0 + (GLenum)below(10), PICK(light_params), below(10) ? v : NULL);
        break;
    }
    case 14: {
        GLfloat v[4] = {any_float(), any_float(), any_float(), any_float()};
        static const GLenum fog_params[] = {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_COLOR};
        glFogfv(PICK(fog_params), below(10) ? v : NULL);
        break;
    }
    case 15: {
        GLdouble d[16];
        GLfloat f[16];
        GLint n[16];
        GLboolean b[16];
        GLenum pname = PICK(gets);
        switch (below(4)) {
        case 0: glGetDoublev(pname, d); break;
        case 1: glGetFloatv(pname, f); break;
        case 2: glGetIntegerv(pname, below(10) ? n : NULL); break;
        default: glGetBooleanv(pname, b); break;
        }
        break;
    }
    case 16: pixel_store(); break;
    case 17: case 18: {
        int w = below(70) - 3, h = below(70) - 3;
        glReadPixels(any_int() % 40, any_int() % 40, w, h, PICK(formats), PICK(types),
                     below(12) ? (void *)scratch : NULL);
        break;
    }
    case 19: {
        int w = below(70) - 3, h = below(70) - 3;
        glRasterPos2f(any_float(), any_float());
        glDrawPixels(w, h, PICK(formats), PICK(types), below(12) ? (void *)scratch : NULL);
        break;
    }
    case 20:
        glBitmap(below(70) - 3, below(70) - 3, any_float(), any_float(), any_float(), any_float(),
                 below(8) ? scratch : NULL);
        break;
    case 21: {
        static const GLenum targets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_PACK_BUFFER};
        glBindBuffer(PICK(targets), below(6) ? buffers[below(4)] : (GLuint)below(100));
        break;
    }
    case 22: {
        static const GLenum targets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER};
        static const GLenum usages[] = {GL_STATIC_DRAW, GL_STREAM_DRAW, GL_DYNAMIC_READ};
        /* Up to 4 KiB read from `scratch`, or a negative size (an error); the Rust random
         * test covers sizes too large to allocate. */
        GLsizeiptr size = below(8) ? below(4096) : -(GLsizeiptr)below(100) - 1;
        glBufferData(PICK(targets), size, below(3) ? scratch : NULL, PICK(usages));
        break;
    }
    case 23: {
        glBufferSubData(GL_ARRAY_BUFFER, any_int() % 5000, below(5000) - 10, scratch);
        break;
    }
    case 24: {
        static const GLenum access[] = {GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE};
        unsigned char *p = glMapBuffer(GL_ARRAY_BUFFER, PICK(access));
        GLint size = 0;
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
        if (p && size > 0) p[size - 1] ^= 1;
        if (below(2)) glUnmapBuffer(GL_ARRAY_BUFFER);
        break;
    }
    case 25: {
        if (below(2)) glEnableClientState(PICK(client_arrays));
        else glDisableClientState(PICK(client_arrays));
        break;
    }
    case 26: {
        /* Client arrays inside `scratch` (bounded size and stride), or offsets into
         * whatever buffer is bound. */
        GLint size = below(5) + 1 - (below(10) == 0 ? 3 : 0);
        /* Negative (an error) or at most 32 bytes: the arrays stay inside `scratch`. */
        GLsizei stride = below(4) == 0 ? -(below(5) + 1) : below(9) * 4;
        const void *pointer = below(3) ? (const void *)scratch : (const void *)(uintptr_t)(below(64) * 4);
        GLuint bound;
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, (GLint *)&bound);
        if (!bound) pointer = scratch; /* client memory: only the scratch block */
        switch (below(3)) {
        case 0: glVertexPointer(size, PICK(array_types), stride, pointer); break;
        case 1: glColorPointer(size, PICK(array_types), stride, pointer); break;
        default: glNormalPointer(PICK(array_types), stride, pointer); break;
        }
        break;
    }
    case 30: {
        /* Textures: 2D images of up to 66 x 66 from `scratch` (the pixel commands' bound)
         * or NULL, sub-images, read-backs into `scratch`, copies, parameters. */
        static const GLenum targets[] = {GL_TEXTURE_2D, GL_PROXY_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_3D};
        static const GLenum internal[] = {GL_RGBA, GL_RGB8, GL_LUMINANCE, 4, 7, GL_DEPTH_COMPONENT};
        int w = below(70) - 3, h = below(70) - 3;
        glTexImage2D(PICK(targets), below(4) - 1, (GLint)PICK(internal), w, h, below(3), PICK(formats), PICK(types),
                     below(4) ? (void *)scratch : NULL);
        break;
    }
    case 31: {
        int w = below(70) - 3, h = below(70) - 3;
        glTexSubImage2D(GL_TEXTURE_2D, below(3) - 1, below(8) - 2, below(8) - 2, w, h, PICK(formats), PICK(types),
                        below(12) ? (void *)scratch : NULL);
        break;
    }
    case 32: {
        static const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_FOG};
        switch (below(4)) {
        case 0: glBindTexture(PICK(targets), below(5)); break;
        case 1: glGetTexImage(GL_TEXTURE_2D, below(3) - 1, PICK(formats), PICK(types), below(12) ? (void *)scratch : NULL); break;
        case 2: glCopyTexImage2D(GL_TEXTURE_2D, below(3) - 1, GL_RGBA, any_int() % 40, any_int() % 40, below(70) - 3, below(70) - 3, 0); break;
        default: {
            GLuint name = below(5);
            glDeleteTextures(below(8) ? 1 : -1, &name);
        }
        }
        break;
    }
    case 33: {
        static const GLenum pnames[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_BORDER_COLOR, GL_GENERATE_MIPMAP, GL_TEXTURE_MAX_LEVEL};
        GLint values[4] = {any_int(), GL_LINEAR, GL_CLAMP_TO_EDGE, 1};
        GLint level_width = 0;
        glTexParameteriv(GL_TEXTURE_2D, PICK(pnames), below(12) ? values : NULL);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, below(3) - 1, GL_TEXTURE_WIDTH, below(12) ? &level_width : NULL);
        if (below(4) == 0) glGenerateMipmap(GL_TEXTURE_2D);
        break;
    }
    case 27: glDrawArrays(PICK(modes), below(VERTICES / 2), below(VERTICES / 2) - 2); break;
    case 28: {
        /* Client indices into `scratch` + 256 KiB (values below VERTICES), or an
         * offset into the bound element buffer. */
        GLuint element_buffer;
        glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, (GLint *)&element_buffer);
        const void *indices = element_buffer ? (const void *)(uintptr_t)below(64) : (const void *)(scratch + SCRATCH_BYTES / 2);
        glDrawElements(PICK(modes), below(200) - 2, PICK(index_types), indices);
        break;
    }
    default:
        glLineWidth(any_float());
        glPointSize(any_float());
        glPolygonOffset(any_float(), any_float());
        glDepthRange(any_float(), any_float());
        break;
    }
}

static void run(uint64_t seed, int calls) {
    state = seed * 0x9E3779B97F4A7C15ull + 1;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL, "OSMesaCreateContextExt");
    GLubyte *buffer = calloc(SIZE * SIZE, 4);
    CHECK(buffer != NULL, "calloc");
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE), "OSMesaMakeCurrent");
    glGenBuffers(4, buffers);
    for (int i = 0; i < calls; i++) {
        one_call();
        GLenum e = glGetError();
        CHECK(e == GL_NO_ERROR || e == GL_INVALID_ENUM || e == GL_INVALID_VALUE ||
                  e == GL_INVALID_OPERATION || e == GL_STACK_OVERFLOW || e == GL_STACK_UNDERFLOW ||
                  e == GL_OUT_OF_MEMORY,
              "seed %llu call %d: glGetError() = 0x%04x", (unsigned long long)seed, i, e);
        if (i % CHECK_EVERY == 0) {
            GLint w = 0, h = 0, mode = 0;
            OSMesaGetIntegerv(OSMESA_WIDTH, &w);
            OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
            glGetIntegerv(GL_MATRIX_MODE, &mode);
            CHECK(w == SIZE && h == SIZE, "seed %llu call %d: size %dx%d", (unsigned long long)seed, i, w, h);
            CHECK(mode == GL_MODELVIEW || mode == GL_PROJECTION || mode == GL_TEXTURE,
                  "seed %llu call %d: matrix mode 0x%04x", (unsigned long long)seed, i, mode);
        }
    }
    /* Still usable: a plain clear lands in the buffer. */
    glEnd();
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(buffer[0] == 255 && buffer[1] == 0 && buffer[3] == 255, "seed %llu: clear after the sequence",
          (unsigned long long)seed);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buffer);
}

int main(int argc, char **argv) {
    scratch = malloc(SCRATCH_BYTES);
    CHECK(scratch != NULL, "malloc");
    /* Plain numbers, and index lists of values below VERTICES in the second half. */
    for (int i = 0; i < SCRATCH_BYTES / 2; i++) scratch[i] = (unsigned char)(i * 37);
    for (int i = SCRATCH_BYTES / 2; i < SCRATCH_BYTES; i++) scratch[i] = (unsigned char)(i % VERTICES);
    /* 16- and 32-bit index lists from those bytes stay below VERTICES too: zero the
     * high bytes (every other and three of four bytes). */
    for (int i = SCRATCH_BYTES / 2; i < SCRATCH_BYTES; i += 4) {
        scratch[i + 1] = 0;
        scratch[i + 2] = 0;
        scratch[i + 3] = 0;
    }
    if (argc == 3) {
        run(strtoull(argv[1], NULL, 10), atoi(argv[2]));
    } else {
        for (uint64_t seed = 1; seed <= SEEDS; seed++) run(seed, CALLS);
    }
    free(scratch);
    printf("random_calls: ok\n");
    return 0;
}
