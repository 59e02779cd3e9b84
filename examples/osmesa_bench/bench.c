/*
 * bench.c: one benchmark program for any OSMesa implementation (minigl or Mesa's
 * llvmpipe), driven by `cargo run --release --example osmesa_bench`, which builds it
 * twice from this same source and the same headers, linked once to libminigl and once
 * to Mesa's libOSMesa.
 *
 *     bench WORKLOAD WIDTH HEIGHT SECONDS OUTFILE
 *         WORKLOAD is fill, blend, clear, lit, small, lit_elements, small_arrays, gears,
 *         gears_immediate, textured or floor.
 *         Renders one warm-up frame, then
 *         frames until SECONDS have passed, each ending in glFinish; prints
 *             rate 123.4 Mpix/s frames 57 seconds 1.003 rss_kb 34000
 *             renderer <GL_RENDERER>
 *         and writes the last frame's RGBA bytes (WIDTH*HEIGHT*4, bottom row first, as
 *         the OSMesa buffer holds them) to OUTFILE.
 *     bench memset SECONDS
 *         memsets a 64 MiB buffer repeatedly and prints `rate 12.3 GB/s ...`: the
 *         machine's single-thread write bandwidth, the bound for a clear.
 *
 * lit and small feed their triangles through glBegin/glEnd; lit_elements draws lit's
 * torus as an indexed mesh from buffer objects (glDrawElements), small_arrays draws
 * small's triangles from client vertex arrays (glDrawArrays); gears draws glxgears'
 * three gears from display lists, gears_immediate the same commands in immediate mode
 * (rates in frames per second). textured is fill's quads textured with a 256x256 RGBA
 * image, bilinear, MODULATE; floor is FLOOR_LAYERS receding planes seen in perspective,
 * each filling the window, textured with a mipmapped 256x256 checkerboard, trilinear.
 * Geometry is generated
 * before the clock starts, so the timed loop is GL calls only. The images do
 * not depend on the frame count, so both libraries' last frames can be compared.
 */

#define _POSIX_C_SOURCE 200809L

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846

/* The full-screen quads of fill and blend, each nearer than the last. */
#define FILL_QUADS 8
/* lit: a torus of TORUS_RINGS x TORUS_SIDES quads, two triangles each (20 000). */
#define TORUS_RINGS 100
#define TORUS_SIDES 100
#define LIT_TRIANGLES (2 * TORUS_RINGS * TORUS_SIDES)
/* small: right triangles with SMALL_CELL-pixel legs (12.5 pixels), two per cell. */
#define SMALL_TRIANGLES 100000
#define SMALL_CELL 5

#define MEMSET_BYTES (64u << 20)

/* textured and floor: the texture's size; floor's planes per frame. */
#define TEXTURE_SIZE 256
#define FLOOR_LAYERS 4

static double now_seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* Peak resident set size of this process, from the kernel's VmHWM; -1 if unknown. */
static long peak_rss_kb(void)
{
    FILE *status = fopen("/proc/self/status", "r");
    char line[256];
    long kb = -1;
    if (!status)
        return -1;
    while (fgets(line, sizeof line, status)) {
        if (strncmp(line, "VmHWM:", 6) == 0) {
            kb = strtol(line + 6, NULL, 10);
            break;
        }
    }
    fclose(status);
    return kb;
}

static void die(const char *message)
{
    fprintf(stderr, "bench: %s\n", message);
    exit(1);
}

/* ---- workloads ----------------------------------------------------------------------- */

/* Vertex data made before timing: positions (and normals or colours) per vertex. */
static GLfloat *lit_positions, *lit_normals;
static GLfloat *small_positions;
static GLubyte *small_colors;
/* lit_elements: the torus grid's vertices (normal, then position) and its triangles. */
static GLfloat *mesh_vertices;
static GLuint *mesh_indices;
static GLuint mesh_buffers[2];
/* small_arrays: small's triangles with their colour repeated per vertex. */
static GLubyte *small_vertex_colors;

/* fill and blend: identity matrices, so quad i lies at NDC depth 0.8 - 0.2 i. */
static void setup_fill(int blend)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    if (blend) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
}

static void draw_fill(void)
{
    /* Four corner colours, rotated per quad so every quad differs; alphas near 0.5. */
    static const GLfloat palette[4][4] = {
        {0.9f, 0.2f, 0.1f, 0.40f},
        {0.1f, 0.8f, 0.3f, 0.50f},
        {0.2f, 0.3f, 0.9f, 0.60f},
        {0.9f, 0.9f, 0.2f, 0.50f},
    };
    static const GLfloat corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int quad, corner;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (quad = 0; quad < FILL_QUADS; quad++) {
        GLfloat depth = 0.8f - 0.2f * (GLfloat)quad;
        for (corner = 0; corner < 4; corner++) {
            glColor4fv(palette[(quad + corner) % 4]);
            glVertex3f(corners[corner][0], corners[corner][1], depth);
        }
    }
    glEnd();
    glFinish();
}

static void draw_clear(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
}

/* A TEXTURE_SIZE^2 RGBA image: a smooth colour ramp under a fine checkerboard, so
 * that both filtering and the level of detail show in the pixels. */
static GLubyte *make_texture_image(void)
{
    GLubyte *image = malloc((size_t)TEXTURE_SIZE * TEXTURE_SIZE * 4);
    int x, y;
    if (!image)
        die("out of memory");
    for (y = 0; y < TEXTURE_SIZE; y++) {
        for (x = 0; x < TEXTURE_SIZE; x++) {
            GLubyte *p = image + ((size_t)y * TEXTURE_SIZE + x) * 4;
            int check = ((x >> 3) ^ (y >> 3)) & 1;
            p[0] = (GLubyte)(check ? 255 : x);
            p[1] = (GLubyte)(check ? y : 40);
            p[2] = (GLubyte)(check ? 90 : 255 - x);
            p[3] = 255;
        }
    }
    return image;
}

/* textured: fill's set-up plus a bilinear 256^2 texture, MODULATE. */
static void setup_textured(void)
{
    GLubyte *image = make_texture_image();
    setup_fill(0);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEXTURE_SIZE, TEXTURE_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    free(image);
}

static void draw_textured(void)
{
    static const GLfloat palette[4][3] = {
        {1.0f, 0.9f, 0.8f}, {0.8f, 1.0f, 0.9f}, {0.9f, 0.8f, 1.0f}, {1.0f, 1.0f, 0.7f},
    };
    static const GLfloat corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int quad, corner;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (quad = 0; quad < FILL_QUADS; quad++) {
        GLfloat depth = 0.8f - 0.2f * (GLfloat)quad;
        /* Each quad shows the texture 3 to 4 times across: minified a little. */
        GLfloat repeat = 3.0f + 0.125f * (GLfloat)quad;
        for (corner = 0; corner < 4; corner++) {
            glColor3fv(palette[(quad + corner) % 4]);
            glTexCoord2f((corners[corner][0] + 1.0f) * 0.5f * repeat, (corners[corner][1] + 1.0f) * 0.5f * repeat);
            glVertex3f(corners[corner][0], corners[corner][1], depth);
        }
    }
    glEnd();
    glFinish();
}

/* floor: a perspective camera looking 40 degrees down at planes y = -1 + 0.01 i (each
 * nearer than the last), which fill the window; a mipmapped checkerboard, trilinear. */
static void setup_floor(int width, int height)
{
    GLubyte *image = make_texture_image();
    GLfloat aspect = (GLfloat)height / (GLfloat)width;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -aspect, aspect, 1.0, 2000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEXTURE_SIZE, TEXTURE_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    free(image);
}

static void draw_floor(void)
{
    static const GLfloat corners[4][2] = {{-1000, 2}, {1000, 2}, {1000, -1000}, {-1000, -1000}};
    int layer, corner;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (layer = 0; layer < FLOOR_LAYERS; layer++) {
        GLfloat y = -1.0f + 0.01f * (GLfloat)layer;
        glColor3f(1.0f - 0.1f * (GLfloat)layer, 1.0f, 0.8f + 0.05f * (GLfloat)layer);
        for (corner = 0; corner < 4; corner++) {
            /* The texture repeats every 4 units of floor. */
            glTexCoord2f(corners[corner][0] * 0.25f, corners[corner][1] * 0.25f);
            glVertex3f(corners[corner][0], y, corners[corner][1]);
        }
    }
    glEnd();
    glFinish();
}

static void setup_clear(void)
{
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
}

/* lit: a tilted torus seen through glFrustum, lit by one directional light. */
static void setup_lit(int width, int height)
{
    static const GLfloat light_direction[4] = {1.0f, 1.0f, 2.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    const double aspect = (double)width / (double)height;
    const double major = 1.0, minor = 0.4;
    int ring, side, corner, v = 0;

    lit_positions = malloc(sizeof(GLfloat) * 9 * LIT_TRIANGLES);
    lit_normals = malloc(sizeof(GLfloat) * 9 * LIT_TRIANGLES);
    if (!lit_positions || !lit_normals)
        die("out of memory");
    for (ring = 0; ring < TORUS_RINGS; ring++) {
        for (side = 0; side < TORUS_SIDES; side++) {
            /* The quad's corners as (ring, side) offsets, split into two triangles. */
            static const int offsets[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
            for (corner = 0; corner < 6; corner++, v++) {
                double u = 2.0 * PI * (ring + offsets[corner][0]) / TORUS_RINGS;
                double w = 2.0 * PI * (side + offsets[corner][1]) / TORUS_SIDES;
                double nx = cos(u) * cos(w), ny = sin(u) * cos(w), nz = sin(w);
                lit_normals[3 * v + 0] = (GLfloat)nx;
                lit_normals[3 * v + 1] = (GLfloat)ny;
                lit_normals[3 * v + 2] = (GLfloat)nz;
                lit_positions[3 * v + 0] = (GLfloat)(major * cos(u) + minor * nx);
                lit_positions[3 * v + 1] = (GLfloat)(major * sin(u) + minor * ny);
                lit_positions[3 * v + 2] = (GLfloat)(minor * nz);
            }
        }
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* The light is given in eye space, before the model transform. */
    glLightfv(GL_LIGHT0, GL_POSITION, light_direction);
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
}

static void draw_lit(void)
{
    int v;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (v = 0; v < 3 * LIT_TRIANGLES; v++) {
        glNormal3f(lit_normals[3 * v], lit_normals[3 * v + 1], lit_normals[3 * v + 2]);
        glVertex3f(lit_positions[3 * v], lit_positions[3 * v + 1], lit_positions[3 * v + 2]);
    }
    glEnd();
    glFinish();
}

/* small: a grid of SMALL_CELL-pixel cells from the bottom left, two triangles per cell,
 * each in its own colour; rows wrap to the bottom (overdraw) on a short window. */
static void setup_small(int width, int height)
{
    const int columns = width / SMALL_CELL > 0 ? width / SMALL_CELL : 1;
    const int rows = height / SMALL_CELL > 0 ? height / SMALL_CELL : 1;
    int cell;

    small_positions = malloc(sizeof(GLfloat) * 6 * SMALL_TRIANGLES);
    small_colors = malloc(3 * SMALL_TRIANGLES);
    if (!small_positions || !small_colors)
        die("out of memory");
    for (cell = 0; cell < SMALL_TRIANGLES / 2; cell++) {
        GLfloat x = (GLfloat)(SMALL_CELL * (cell % columns));
        GLfloat y = (GLfloat)(SMALL_CELL * ((cell / columns) % rows));
        GLfloat s = (GLfloat)SMALL_CELL;
        /* Lower-right and upper-left halves of the cell, both counter-clockwise. */
        GLfloat triangles[12] = {x, y, x + s, y, x + s, y + s, x, y, x + s, y + s, x, y + s};
        int t;
        memcpy(small_positions + 12 * cell, triangles, sizeof triangles);
        for (t = 2 * cell; t < 2 * cell + 2; t++) {
            /* A multiplicative hash, so neighbours differ without a visible period. */
            unsigned long hash = ((unsigned long)t * 2654435761ul) & 0xfffffffful;
            small_colors[3 * t + 0] = (GLubyte)(hash >> 24);
            small_colors[3 * t + 1] = (GLubyte)(hash >> 16);
            small_colors[3 * t + 2] = (GLubyte)(hash >> 8);
        }
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void draw_small(void)
{
    int t;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (t = 0; t < SMALL_TRIANGLES; t++) {
        const GLfloat *p = small_positions + 6 * t;
        glColor3ubv(small_colors + 3 * t);
        glVertex2f(p[0], p[1]);
        glVertex2f(p[2], p[3]);
        glVertex2f(p[4], p[5]);
    }
    glEnd();
    glFinish();
}

/* lit_elements: lit's torus, its (ring, side) grid of vertices shared by the quads
 * around them, uploaded once to an array buffer (normal and position interleaved)
 * and an element buffer (three indices per triangle, in lit's order). */
static void setup_lit_elements(int width, int height)
{
    const double major = 1.0, minor = 0.4;
    int ring, side, corner, t = 0;
    setup_lit(width, height);
    mesh_vertices = malloc(sizeof(GLfloat) * 6 * TORUS_RINGS * TORUS_SIDES);
    mesh_indices = malloc(sizeof(GLuint) * 3 * LIT_TRIANGLES);
    if (!mesh_vertices || !mesh_indices)
        die("out of memory");
    for (ring = 0; ring < TORUS_RINGS; ring++) {
        for (side = 0; side < TORUS_SIDES; side++) {
            double u = 2.0 * PI * ring / TORUS_RINGS, w = 2.0 * PI * side / TORUS_SIDES;
            double nx = cos(u) * cos(w), ny = sin(u) * cos(w), nz = sin(w);
            GLfloat *v = mesh_vertices + 6 * (ring * TORUS_SIDES + side);
            v[0] = (GLfloat)nx;
            v[1] = (GLfloat)ny;
            v[2] = (GLfloat)nz;
            v[3] = (GLfloat)(major * cos(u) + minor * nx);
            v[4] = (GLfloat)(major * sin(u) + minor * ny);
            v[5] = (GLfloat)(minor * nz);
        }
    }
    for (ring = 0; ring < TORUS_RINGS; ring++) {
        for (side = 0; side < TORUS_SIDES; side++) {
            static const int offsets[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
            for (corner = 0; corner < 6; corner++, t++) {
                int r = (ring + offsets[corner][0]) % TORUS_RINGS;
                int s = (side + offsets[corner][1]) % TORUS_SIDES;
                mesh_indices[t] = (GLuint)(r * TORUS_SIDES + s);
            }
        }
    }
    glGenBuffers(2, mesh_buffers);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(GLfloat) * 6 * TORUS_RINGS * TORUS_SIDES),
                 mesh_vertices, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(GLuint) * 3 * LIT_TRIANGLES), mesh_indices,
                 GL_STATIC_DRAW);
    glNormalPointer(GL_FLOAT, 6 * sizeof(GLfloat), (const void *)0);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), (const void *)(3 * sizeof(GLfloat)));
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
}

static void draw_lit_elements(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, 3 * LIT_TRIANGLES, GL_UNSIGNED_INT, (const void *)0);
    glFinish();
}

/* small_arrays: small's positions and colours (per vertex) as client arrays. */
static void setup_small_arrays(int width, int height)
{
    int t, k;
    setup_small(width, height);
    small_vertex_colors = malloc(9 * SMALL_TRIANGLES);
    if (!small_vertex_colors)
        die("out of memory");
    for (t = 0; t < SMALL_TRIANGLES; t++)
        for (k = 0; k < 3; k++)
            memcpy(small_vertex_colors + 9 * t + 3 * k, small_colors + 3 * t, 3);
    glVertexPointer(2, GL_FLOAT, 0, small_positions);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, small_vertex_colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

static void draw_small_arrays(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, 3 * SMALL_TRIANGLES);
    glFinish();
}

/* gears and gears_immediate: the classic gears (Brian Paul's glxgears geometry), lit,
 * flat-shaded teeth and a smooth hub, at a fixed angle so that the image does not depend
 * on the frame count. gears compiles each gear once into a display list (GL_COMPILE)
 * and calls the lists every frame; gears_immediate issues the same commands every frame
 * (with their sines and cosines, as a program drawing without lists would). */
static GLuint gear_lists;

static void gear(GLfloat inner_radius, GLfloat outer_radius, GLfloat width, GLint teeth, GLfloat tooth_depth)
{
    GLint i;
    GLfloat r0 = inner_radius, r1 = outer_radius - tooth_depth / 2.0f, r2 = outer_radius + tooth_depth / 2.0f;
    GLfloat angle, da = 2.0f * (GLfloat)PI / teeth / 4.0f, u, v, len;
    glShadeModel(GL_FLAT);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        angle = i * 2.0f * (GLfloat)PI / teeth;
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), width * 0.5f);
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), width * 0.5f);
        if (i < teeth) {
            glVertex3f(r0 * cosf(angle), r0 * sinf(angle), width * 0.5f);
            glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), width * 0.5f);
        }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        angle = i * 2.0f * (GLfloat)PI / teeth;
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), width * 0.5f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), width * 0.5f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), width * 0.5f);
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), width * 0.5f);
    }
    glEnd();
    glNormal3f(0.0f, 0.0f, -1.0f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        angle = i * 2.0f * (GLfloat)PI / teeth;
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), -width * 0.5f);
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), -width * 0.5f);
        if (i < teeth) {
            glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), -width * 0.5f);
            glVertex3f(r0 * cosf(angle), r0 * sinf(angle), -width * 0.5f);
        }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        angle = i * 2.0f * (GLfloat)PI / teeth;
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), -width * 0.5f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), -width * 0.5f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), -width * 0.5f);
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), -width * 0.5f);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < teeth; i++) {
        angle = i * 2.0f * (GLfloat)PI / teeth;
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), width * 0.5f);
        glVertex3f(r1 * cosf(angle), r1 * sinf(angle), -width * 0.5f);
        u = r2 * cosf(angle + da) - r1 * cosf(angle);
        v = r2 * sinf(angle + da) - r1 * sinf(angle);
        len = sqrtf(u * u + v * v);
        u /= len;
        v /= len;
        glNormal3f(v, -u, 0.0f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), width * 0.5f);
        glVertex3f(r2 * cosf(angle + da), r2 * sinf(angle + da), -width * 0.5f);
        glNormal3f(cosf(angle), sinf(angle), 0.0f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), width * 0.5f);
        glVertex3f(r2 * cosf(angle + 2 * da), r2 * sinf(angle + 2 * da), -width * 0.5f);
        u = r1 * cosf(angle + 3 * da) - r2 * cosf(angle + 2 * da);
        v = r1 * sinf(angle + 3 * da) - r2 * sinf(angle + 2 * da);
        glNormal3f(v, -u, 0.0f);
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), width * 0.5f);
        glVertex3f(r1 * cosf(angle + 3 * da), r1 * sinf(angle + 3 * da), -width * 0.5f);
        glNormal3f(cosf(angle), sinf(angle), 0.0f);
    }
    glVertex3f(r1 * cosf(0), r1 * sinf(0), width * 0.5f);
    glVertex3f(r1 * cosf(0), r1 * sinf(0), -width * 0.5f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        angle = i * 2.0f * (GLfloat)PI / teeth;
        glNormal3f(-cosf(angle), -sinf(angle), 0.0f);
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), -width * 0.5f);
        glVertex3f(r0 * cosf(angle), r0 * sinf(angle), width * 0.5f);
    }
    glEnd();
}

/* One gear's material and geometry: what its list holds. */
static void gear_commands(int index)
{
    static const GLfloat colors[3][4] = {{0.8f, 0.1f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.2f, 1.0f}, {0.2f, 0.2f, 1.0f, 1.0f}};
    static const GLfloat shapes[3][4] = {{1.0f, 4.0f, 1.0f, 20}, {0.5f, 2.0f, 2.0f, 10}, {1.3f, 2.0f, 0.5f, 10}};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[index]);
    gear(shapes[index][0], shapes[index][1], shapes[index][2], (GLint)shapes[index][3], 0.7f);
}

static void setup_gears(int width, int height, int lists)
{
    static const GLfloat pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    const double h = (double)height / (double)width;
    int i;
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    if (lists) {
        gear_lists = glGenLists(3);
        for (i = 0; i < 3; i++) {
            glNewList(gear_lists + (GLuint)i, GL_COMPILE);
            gear_commands(i);
            glEndList();
        }
    }
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -h, h, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void draw_gears_with(int lists)
{
    static const GLfloat placements[3][3] = {{-3.0f, -2.0f, 1.0f}, {3.1f, -2.0f, -2.0f}, {-3.1f, 4.2f, -2.0f}};
    static const GLfloat offsets[3] = {0.0f, -9.0f, -25.0f};
    const GLfloat angle = 20.0f;
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    for (i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(placements[i][0], placements[i][1], 0.0f);
        glRotatef(placements[i][2] * angle + offsets[i], 0.0f, 0.0f, 1.0f);
        if (lists)
            glCallList(gear_lists + (GLuint)i);
        else
            gear_commands(i);
        glPopMatrix();
    }
    glPopMatrix();
    glFinish();
}

static void draw_gears(void)
{
    draw_gears_with(1);
}

static void draw_gears_immediate(void)
{
    draw_gears_with(0);
}

/* ---- modes --------------------------------------------------------------------------- */

static int run_memset(double seconds)
{
    unsigned char *buffer = malloc(MEMSET_BYTES);
    volatile unsigned char sink = 0;
    double start, elapsed;
    long passes = 0;
    if (!buffer)
        die("out of memory");
    memset(buffer, 1, MEMSET_BYTES); /* fault the pages in before timing */
    start = now_seconds();
    do {
        memset(buffer, (int)(passes & 0xff), MEMSET_BYTES);
        /* Read the buffer back so the stores cannot be optimised away. */
        sink = (unsigned char)(sink + buffer[(size_t)passes * 4099 % MEMSET_BYTES]);
        passes++;
        elapsed = now_seconds() - start;
    } while (elapsed < seconds);
    printf("rate %.3f GB/s frames %ld seconds %.3f rss_kb %ld\n",
           (double)passes * MEMSET_BYTES / elapsed * 1e-9, passes, elapsed, peak_rss_kb());
    free(buffer);
    return 0;
}

static void write_image(const char *path, const void *pixels, size_t bytes)
{
    FILE *file = fopen(path, "wb");
    if (!file || fwrite(pixels, 1, bytes, file) != bytes || fclose(file) != 0)
        die("cannot write the output image");
}

static int usage(void)
{
    fprintf(stderr, "usage: bench fill|blend|clear|lit|small|lit_elements|small_arrays|gears|gears_immediate|"
                    "textured|floor WIDTH "
                    "HEIGHT SECONDS "
                    "OUTFILE\n"
                    "       bench memset SECONDS\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *workload, *outfile;
    int width, height, frames = 0;
    double seconds, start, elapsed, work_per_frame;
    const char *unit;
    void (*draw)(void);
    OSMesaContext context;
    void *buffer;
    GLenum error;
    const GLubyte *renderer;

    if (argc == 3 && strcmp(argv[1], "memset") == 0)
        return run_memset(atof(argv[2]));
    if (argc != 6)
        return usage();
    workload = argv[1];
    width = atoi(argv[2]);
    height = atoi(argv[3]);
    seconds = atof(argv[4]);
    outfile = argv[5];
    if (width <= 0 || height <= 0 || seconds < 0)
        return usage();

    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!context)
        die("OSMesaCreateContextExt failed");
    buffer = malloc((size_t)width * (size_t)height * 4);
    if (!buffer)
        die("out of memory");
    if (!OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height))
        die("OSMesaMakeCurrent failed");
    glViewport(0, 0, width, height);

    if (strcmp(workload, "fill") == 0 || strcmp(workload, "blend") == 0) {
        setup_fill(strcmp(workload, "blend") == 0);
        draw = draw_fill;
        work_per_frame = (double)FILL_QUADS * width * height;
        unit = "Mpix/s";
    } else if (strcmp(workload, "textured") == 0) {
        setup_textured();
        draw = draw_textured;
        work_per_frame = (double)FILL_QUADS * width * height;
        unit = "Mpix/s";
    } else if (strcmp(workload, "floor") == 0) {
        setup_floor(width, height);
        draw = draw_floor;
        work_per_frame = (double)FLOOR_LAYERS * width * height;
        unit = "Mpix/s";
    } else if (strcmp(workload, "clear") == 0) {
        setup_clear();
        draw = draw_clear;
        work_per_frame = (double)width * height;
        unit = "Mpix/s";
    } else if (strcmp(workload, "lit") == 0) {
        setup_lit(width, height);
        draw = draw_lit;
        work_per_frame = LIT_TRIANGLES;
        unit = "Mtri/s";
    } else if (strcmp(workload, "small") == 0) {
        setup_small(width, height);
        draw = draw_small;
        work_per_frame = SMALL_TRIANGLES;
        unit = "Mtri/s";
    } else if (strcmp(workload, "lit_elements") == 0) {
        setup_lit_elements(width, height);
        draw = draw_lit_elements;
        work_per_frame = LIT_TRIANGLES;
        unit = "Mtri/s";
    } else if (strcmp(workload, "small_arrays") == 0) {
        setup_small_arrays(width, height);
        draw = draw_small_arrays;
        work_per_frame = SMALL_TRIANGLES;
        unit = "Mtri/s";
    } else if (strcmp(workload, "gears") == 0 || strcmp(workload, "gears_immediate") == 0) {
        int lists = strcmp(workload, "gears") == 0;
        setup_gears(width, height, lists);
        draw = lists ? draw_gears : draw_gears_immediate;
        work_per_frame = 1e6; /* the rate is frames per second */
        unit = "frames/s";
    } else {
        return usage();
    }

    draw(); /* warm-up: first-use allocations, shader compilation, thread start-up */
    start = now_seconds();
    do {
        draw();
        frames++;
        elapsed = now_seconds() - start;
    } while (elapsed < seconds);

    error = glGetError();
    if (error != GL_NO_ERROR) {
        fprintf(stderr, "bench: GL error 0x%04x\n", (unsigned)error);
        return 1;
    }
    renderer = glGetString(GL_RENDERER);
    write_image(outfile, buffer, (size_t)width * (size_t)height * 4);
    printf("rate %.3f %s frames %d seconds %.3f rss_kb %ld\n", work_per_frame * frames / elapsed * 1e-6,
           unit, frames, elapsed, peak_rss_kb());
    printf("renderer %s\n", renderer ? (const char *)renderer : "unknown");

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(context);
    free(buffer);
    free(lit_positions);
    free(lit_normals);
    free(small_positions);
    free(small_colors);
    free(mesh_vertices);
    free(mesh_indices);
    free(small_vertex_colors);
    return 0;
}
