/* Vertex arrays (GL 2.1 §2.8): every component type each array takes (table 2.4),
 * every glInterleavedArrays format (table 2.5), glDrawElements / glDrawRangeElements /
 * glMultiDraw* with each index type, arrays and indices from buffer objects with
 * glBufferSubData and glMapBuffer between draws (§2.9.1–2.9.2), vertex array objects
 * (GL 3.0 §2.10) switched between two set-ups, glArrayElement inside glBegin/glEnd, and
 * the array state queries and errors (tables 6.6–6.8).
 *
 * Pointers are never logged, only whether they equal what was given. The scenes read
 * nothing out of range: what that does is the implementation's choice (minigl's is an
 * error, tested in tests/vertex_arrays.rs). */
#include "util.h"

#include <stddef.h>
#include <string.h>

static void pixel_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SCENE_SIZE, 0, SCENE_SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static size_t type_size(GLenum type) {
    switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
    }
}

/* The largest value of an integer type (1 for floats): normalised c maps to 1. */
static double type_max(GLenum type) {
    switch (type) {
    case GL_BYTE: return 127.0;
    case GL_UNSIGNED_BYTE: return 255.0;
    case GL_SHORT: return 32767.0;
    case GL_UNSIGNED_SHORT: return 65535.0;
    case GL_INT: return 2147483647.0;
    case GL_UNSIGNED_INT: return 4294967295.0;
    default: return 1.0;
    }
}

static void put(unsigned char *p, GLenum type, double v) {
    switch (type) {
    case GL_BYTE: { GLbyte x = (GLbyte)v; memcpy(p, &x, 1); break; }
    case GL_UNSIGNED_BYTE: { GLubyte x = (GLubyte)v; memcpy(p, &x, 1); break; }
    case GL_SHORT: { GLshort x = (GLshort)v; memcpy(p, &x, 2); break; }
    case GL_UNSIGNED_SHORT: { GLushort x = (GLushort)v; memcpy(p, &x, 2); break; }
    case GL_INT: { GLint x = (GLint)v; memcpy(p, &x, 4); break; }
    case GL_UNSIGNED_INT: { GLuint x = (GLuint)v; memcpy(p, &x, 4); break; }
    case GL_FLOAT: { GLfloat x = (GLfloat)v; memcpy(p, &x, 4); break; }
    default: { GLdouble x = v; memcpy(p, &x, 8); break; }
    }
}

/* Writes `count` elements of `size` components of `type` into `out` at `stride` bytes
 * (0: packed), from `values` (count * size doubles, scaled by `scale`). */
static void fill(unsigned char *out, int count, int size, GLenum type, int stride, const double *values,
                 double scale) {
    size_t step = stride ? (size_t)stride : size * type_size(type);
    for (int i = 0; i < count; i++)
        for (int k = 0; k < size; k++) put(out + i * step + k * type_size(type), type, values[i * size + k] * scale);
}

/* The corners of an axis-aligned quad, counter-clockwise, as x y pairs. */
static void quad_corners(double *xy, double x, double y, double w, double h) {
    double c[8] = {x, y, x + w, y, x + w, y + h, x, y + h};
    memcpy(xy, c, sizeof c);
}

static const double corner_colors[16] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};

/* glVertexPointer with every type (SHORT, INT, FLOAT, DOUBLE) and size (2, 3, 4; w = 2
 * with doubled coordinates), packed and strided, coloured from a float colour array. */
SCENE(arrays_vertex_types, "vertex arrays", 2, 1.0, 0) {
    static const GLenum types[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    pixel_ortho();
    unsigned char vertices[4 * 64], colors[4 * 4 * 4];
    fill(colors, 4, 4, GL_FLOAT, 0, corner_colors, 1.0);
    glColorPointer(4, GL_FLOAT, 0, colors);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (int t = 0; t < 4; t++) {
        for (int size = 2; size <= 4; size++) {
            double xy[8], v[16];
            quad_corners(xy, 4 + (size - 2) * 42, 4 + t * 31, 36, 26);
            for (int i = 0; i < 4; i++) {
                double w = size == 4 ? 2.0 : 1.0;
                v[i * size] = xy[2 * i] * w;
                v[i * size + 1] = xy[2 * i + 1] * w;
                if (size >= 3) v[i * size + 2] = 0;
                if (size == 4) v[i * size + 3] = w;
            }
            int stride = (t + size) % 2 ? (int)(size * type_size(types[t]) + 6) : 0;
            fill(vertices, 4, size, types[t], stride, v, 1.0);
            glVertexPointer(size, types[t], stride, vertices);
            glDrawArrays(GL_QUADS, 0, 4);
        }
    }
    log_error("after the draws");
}

/* glColorPointer with all eight types and both sizes, normalised as table 2.9; alpha
 * blended over grey so the four-component arrays show it. */
SCENE(arrays_color_types, "vertex arrays", 2, 1.0, 0) {
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                   GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    paint_all(100, 100, 100);
    glDisable(GL_SCISSOR_TEST);
    pixel_ortho();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    static const double colors[16] = {1, 0.25, 0, 0.5, 0, 1, 0.5, 0.75, 0.5, 0, 1, 1, 1, 1, 0.25, 0.25};
    for (int t = 0; t < 8; t++) {
        for (int size = 3; size <= 4; size++) {
            int index = t * 2 + size - 3;
            double xy[8], c[16];
            quad_corners(xy, 4 + (index % 4) * 31, 4 + (index / 4) * 31, 28, 28);
            float v[8];
            for (int i = 0; i < 8; i++) v[i] = (float)xy[i];
            for (int i = 0; i < 4; i++)
                for (int k = 0; k < size; k++) c[i * size + k] = colors[i * 4 + k];
            unsigned char data[4 * 4 * 8 + 64];
            fill(data, 4, size, types[t], 0, c, type_max(types[t]));
            glVertexPointer(2, GL_FLOAT, 0, v);
            glColorPointer(size, types[t], 0, data);
            glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        }
    }
    log_error("after the draws");
}

/* glSecondaryColorPointer (eight types, GL_COLOR_SUM), glFogCoordPointer (FLOAT,
 * DOUBLE, linear fog from the fog coordinate) and glNormalPointer (BYTE … DOUBLE,
 * lit, normalised). */
SCENE(arrays_secondary_fog_normal_types, "vertex arrays", 3, 1.0, 0) {
    static const GLenum all[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                 GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    pixel_ortho();
    glEnableClientState(GL_VERTEX_ARRAY);
    float v[8];
    unsigned char data[4 * 3 * 8];
    /* Secondary colours over a dark primary colour. */
    glEnable(GL_COLOR_SUM);
    glColor3f(0.2f, 0.1f, 0.1f);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    static const double sec[12] = {0.8, 0, 0, 0, 0.8, 0, 0, 0, 0.8, 0.6, 0.6, 0.6};
    for (int t = 0; t < 8; t++) {
        double xy[8];
        quad_corners(xy, 2 + t * 15.5, 96, 14, 28);
        for (int i = 0; i < 8; i++) v[i] = (float)xy[i];
        fill(data, 4, 3, all[t], 0, sec, type_max(all[t]));
        glVertexPointer(2, GL_FLOAT, 0, v);
        glSecondaryColorPointer(3, all[t], 0, data);
        glDrawArrays(GL_QUADS, 0, 4);
    }
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisable(GL_COLOR_SUM);
    /* Fog coordinates. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    GLfloat fog_color[4] = {0, 0, 1, 1};
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glColor3f(1, 1, 0);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    static const double fog[4] = {0, 3, 10, 6};
    static const GLenum fog_types[] = {GL_FLOAT, GL_DOUBLE};
    for (int t = 0; t < 2; t++) {
        double xy[8];
        quad_corners(xy, 4 + t * 62, 64, 58, 28);
        for (int i = 0; i < 8; i++) v[i] = (float)xy[i];
        fill(data, 4, 1, fog_types[t], 8 + 8 * t, fog, 1.0);
        glVertexPointer(2, GL_FLOAT, 0, v);
        glFogCoordPointer(fog_types[t], 8 + 8 * t, data);
        glDrawArrays(GL_QUADS, 0, 4);
    }
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glDisable(GL_FOG);
    /* Normals, lit by a directional light, normalised after the transform. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    GLfloat dir[4] = {0.3f, 0.5f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnableClientState(GL_NORMAL_ARRAY);
    static const GLenum normal_types[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    static const double normals[12] = {0, 0, 1, 0.6, 0, 0.8, 0, 0.6, 0.8, -0.6, -0.6, 0.5};
    for (int t = 0; t < 5; t++) {
        double xy[8];
        quad_corners(xy, 4 + t * 24, 4, 22, 54);
        for (int i = 0; i < 8; i++) v[i] = (float)xy[i];
        fill(data, 4, 3, normal_types[t], 0, normals, type_max(normal_types[t]));
        glVertexPointer(2, GL_FLOAT, 0, v);
        glNormalPointer(normal_types[t], 0, data);
        glDrawArrays(GL_QUADS, 0, 4);
    }
    log_error("after the draws");
}

/* glEdgeFlagPointer: polygons outlined with GL_LINE draw only the edges whose starting
 * vertex has its flag set (§2.6.2). */
SCENE(arrays_edge_flags, "vertex arrays", 2, 1.0, 1) {
    pixel_ortho();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    static const GLfloat v[] = {10.5f, 10.5f, 60.5f, 12.5f, 55.5f, 60.5f, 12.5f, 50.5f,
                                70.5f, 70.5f, 120.5f, 72.5f, 115.5f, 120.5f, 72.5f, 110.5f};
    static const GLboolean flags[] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glEdgeFlagPointer(0, flags);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glColor3f(1, 1, 1);
    glDrawArrays(GL_QUADS, 0, 8);
    /* A stride of two bytes: every other flag. */
    static const GLboolean strided[] = {GL_TRUE, 9, GL_FALSE, 9, GL_TRUE, 9, GL_FALSE, 9};
    glEdgeFlagPointer(2, strided);
    glTranslatef(60, -60, 0);
    glColor3f(1, 0.5f, 0);
    glDrawArrays(GL_POLYGON, 0, 4);
    log_error("after the draws");
}

/* Writes vertex `i` of `format` (table 2.5) into `out`: texture coordinates, colour,
 * normal, position from the quad corner `xy` and the vertex colour. Returns the bytes
 * written. */
static size_t interleaved_vertex(unsigned char *out, GLenum format, int i, const double *xy) {
    int t = 0, c = 0, n = 0, v = 3;
    GLenum ct = GL_FLOAT;
    switch (format) {
    case GL_V2F: v = 2; break;
    case GL_V3F: break;
    case GL_C4UB_V2F: c = 4; ct = GL_UNSIGNED_BYTE; v = 2; break;
    case GL_C4UB_V3F: c = 4; ct = GL_UNSIGNED_BYTE; break;
    case GL_C3F_V3F: c = 3; break;
    case GL_N3F_V3F: n = 3; break;
    case GL_C4F_N3F_V3F: c = 4; n = 3; break;
    case GL_T2F_V3F: t = 2; break;
    case GL_T4F_V4F: t = 4; v = 4; break;
    case GL_T2F_C4UB_V3F: t = 2; c = 4; ct = GL_UNSIGNED_BYTE; break;
    case GL_T2F_C3F_V3F: t = 2; c = 3; break;
    case GL_T2F_N3F_V3F: t = 2; n = 3; break;
    case GL_T2F_C4F_N3F_V3F: t = 2; c = 4; n = 3; break;
    case GL_T4F_C4F_N3F_V4F: t = 4; c = 4; n = 3; v = 4; break;
    }
    unsigned char *p = out;
    for (int k = 0; k < t; k++, p += 4) put(p, GL_FLOAT, k == 3 ? 1.0 : 0.25 * k);
    if (ct == GL_UNSIGNED_BYTE) {
        for (int k = 0; k < 4; k++) put(p + k, ct, corner_colors[i * 4 + k] * (k == 3 ? 255 : 200));
        p += 4;
    } else {
        for (int k = 0; k < c; k++, p += 4) put(p, GL_FLOAT, corner_colors[i * 4 + k] * (k == 3 ? 1 : 0.8));
    }
    static const double normals[12] = {0, 0, 1, 0.6, 0, 0.8, 0, 0.6, 0.8, -0.6, 0, 0.8};
    for (int k = 0; k < n; k++, p += 4) put(p, GL_FLOAT, normals[i * 3 + k]);
    double w = v == 4 ? 2.0 : 1.0;
    double pos[4] = {xy[2 * i] * w, xy[2 * i + 1] * w, 0, w};
    for (int k = 0; k < v; k++, p += 4) put(p, GL_FLOAT, pos[k]);
    return (size_t)(p - out);
}

/* glInterleavedArrays, all fourteen formats, packed (stride 0) and with a stride of
 * eight more bytes; formats with normals are lit (colour material follows the colour). */
SCENE(arrays_interleaved_formats, "vertex arrays", 3, 1.0, 0) {
    static const GLenum formats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F,
                                     GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F,
                                     GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                                     GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
    pixel_ortho();
    GLfloat dir[4] = {0.3f, 0.5f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    for (int f = 0; f < 14; f++) {
        unsigned char data[4 * 128];
        double xy[8];
        quad_corners(xy, 4 + (f % 4) * 31, 97 - (f / 4) * 31, 28, 28);
        size_t element = interleaved_vertex(data, formats[f], 0, xy);
        int stride = f % 2 ? (int)element + 8 : 0;
        for (int i = 0; i < 4; i++) interleaved_vertex(data + i * (stride ? (size_t)stride : element), formats[f], i, xy);
        int lit = formats[f] == GL_N3F_V3F || formats[f] == GL_C4F_N3F_V3F || formats[f] == GL_T2F_N3F_V3F ||
                  formats[f] == GL_T2F_C4F_N3F_V3F || formats[f] == GL_T4F_C4F_N3F_V4F;
        if (lit)
            glEnable(GL_LIGHTING);
        else
            glDisable(GL_LIGHTING);
        glColor3f(0.9f, 0.6f, 0.2f);
        glInterleavedArrays(formats[f], stride, data);
        glDrawArrays(GL_QUADS, 0, 4);
    }
    log_enabled("GL_VERTEX_ARRAY", GL_VERTEX_ARRAY);
    log_enabled("GL_COLOR_ARRAY", GL_COLOR_ARRAY);
    log_enabled("GL_NORMAL_ARRAY", GL_NORMAL_ARRAY);
    log_enabled("GL_TEXTURE_COORD_ARRAY", GL_TEXTURE_COORD_ARRAY);
    log_integers("GL_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, 1);
    log_integers("GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1);
    log_integers("GL_COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE, 1);
    log_integers("GL_TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    log_error("after the draws");
}

/* A 9 x 9 grid of vertices 16 pixels apart, coloured per vertex. */
static GLfloat grid[81 * 2];
static GLubyte grid_colors[81 * 4];

static void grid_arrays(void) {
    for (int i = 0; i < 81; i++) {
        grid[2 * i] = (GLfloat)(i % 9 * 16);
        grid[2 * i + 1] = (GLfloat)(i / 9 * 16);
        grid_colors[4 * i] = (GLubyte)(i * 37 % 256);
        grid_colors[4 * i + 1] = (GLubyte)(i * 91 % 256);
        grid_colors[4 * i + 2] = (GLubyte)(i * 53 % 256);
        grid_colors[4 * i + 3] = 255;
    }
    glVertexPointer(2, GL_FLOAT, 0, grid);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, grid_colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

/* The corner of grid cell (x, y): 0 lower left, 1 lower right, 2 upper right, 3 upper
 * left. */
static unsigned corner(int x, int y, int k) {
    static const int dx[4] = {0, 1, 1, 0}, dy[4] = {0, 0, 1, 1};
    return (unsigned)((y + dy[k]) * 9 + x + dx[k]);
}

/* glDrawElements, glDrawRangeElements, glMultiDrawElements with UNSIGNED_BYTE, _SHORT
 * and _INT indices, and glMultiDrawArrays, in several modes. */
SCENE(arrays_draw_elements, "vertex arrays", 2, 1.0, 0) {
    pixel_ortho();
    grid_arrays();
    /* Row 0: triangles (bytes), quads (shorts), a fan (ints). */
    GLubyte tri[6] = {(GLubyte)corner(0, 0, 0), (GLubyte)corner(0, 0, 1), (GLubyte)corner(0, 0, 2),
                      (GLubyte)corner(1, 0, 0), (GLubyte)corner(1, 0, 2), (GLubyte)corner(1, 0, 3)};
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, tri);
    GLushort quads[8];
    for (int k = 0; k < 4; k++) quads[k] = (GLushort)corner(2, 0, k), quads[4 + k] = (GLushort)corner(3, 0, k);
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, quads);
    GLuint fan[5] = {corner(5, 0, 0), corner(5, 0, 1), corner(6, 0, 2), corner(5, 0, 3), corner(4, 0, 2)};
    glDrawElements(GL_TRIANGLE_FAN, 5, GL_UNSIGNED_INT, fan);
    /* Row 1-2: a strip (shorts) and a quad strip (bytes) through glDrawRangeElements. */
    GLushort strip[10];
    for (int x = 0; x < 5; x++) strip[2 * x] = (GLushort)(1 * 9 + x), strip[2 * x + 1] = (GLushort)(2 * 9 + x);
    glDrawRangeElements(GL_TRIANGLE_STRIP, 9, 22, 10, GL_UNSIGNED_SHORT, strip);
    GLubyte qstrip[8];
    for (int x = 0; x < 4; x++) qstrip[2 * x] = (GLubyte)(2 * 9 + 5 + x % 4), qstrip[2 * x + 1] = (GLubyte)(3 * 9 + 5 + x % 4);
    glDrawRangeElements(GL_QUAD_STRIP, 23, 35, 8, GL_UNSIGNED_BYTE, qstrip);
    GLuint poly[5] = {corner(1, 3, 0), corner(2, 3, 1), corner(2, 3, 2), corner(1, 4, 2), corner(1, 3, 3)};
    glDrawRangeElements(GL_POLYGON, 0, 80, 5, GL_UNSIGNED_INT, poly);
    /* Rows 5-6: glMultiDrawElements, two cells of two triangles per index type (not
     * quads: how a quad splits is the implementation's choice, §3.5.1, and Mesa's
     * differs between its draw paths). */
    static const GLenum types[3] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
    static const int tri_corners[6] = {0, 1, 2, 0, 2, 3};
    for (int t = 0; t < 3; t++) {
        GLubyte b[12];
        GLushort s[12];
        GLuint w[12];
        for (int k = 0; k < 6; k++) {
            unsigned lo = corner(t * 3, 5, tri_corners[k]), hi = corner(t * 3 + 1, 6, tri_corners[k]);
            b[k] = (GLubyte)lo, s[k] = (GLushort)lo, w[k] = lo;
            b[6 + k] = (GLubyte)hi, s[6 + k] = (GLushort)hi, w[6 + k] = hi;
        }
        const GLvoid *lists[2];
        const void *base = t == 0 ? (const void *)b : t == 1 ? (const void *)s : (const void *)w;
        lists[0] = base;
        lists[1] = (const unsigned char *)base + 6 * (t == 0 ? 1 : t == 1 ? 2 : 4);
        GLsizei counts[2] = {6, 6};
        glMultiDrawElements(GL_TRIANGLES, counts, types[t], lists, 2);
    }
    /* Row 7: glMultiDrawArrays, three strips of the grid's top row pairs. */
    GLint first[3] = {0, 0, 0};
    GLsizei count[3] = {4, 3, 0};
    glPushMatrix();
    glTranslatef(0, 112, 0);
    static GLfloat strips[8 * 2];
    for (int i = 0; i < 8; i++) strips[2 * i] = (GLfloat)(i / 2 * 16 + (i % 2) * 3), strips[2 * i + 1] = (GLfloat)(i % 2 * 14);
    glVertexPointer(2, GL_FLOAT, 0, strips);
    first[1] = 4;
    glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 3);
    glPopMatrix();
    log_error("after the draws");
}

/* Arrays and indices from buffer objects: interleaved positions and colours in one
 * buffer (the pointers are offsets), indices at an offset in an element buffer; the
 * data changed with glBufferSubData and through glMapBuffer between draws; a draw
 * while a buffer is mapped is GL_INVALID_OPERATION and draws nothing. */
SCENE(arrays_buffer_objects, "vertex arrays", 2, 1.0, 0) {
    pixel_ortho();
    struct vertex {
        GLfloat x, y;
        GLubyte rgba[4];
    } vertices[4] = {
        {4, 4, {255, 0, 0, 255}}, {60, 4, {0, 255, 0, 255}}, {60, 60, {0, 0, 255, 255}}, {4, 60, {255, 255, 0, 255}}};
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_DYNAMIC_DRAW);
    glVertexPointer(2, GL_FLOAT, sizeof(struct vertex), (const GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vertex), (const GLvoid *)offsetof(struct vertex, rgba));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    GLint binding = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
    log_text("vertex array buffer is the one bound at pointer time: %d", binding == (GLint)buffers[0]);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &binding);
    log_text("colour array buffer is the one bound at pointer time: %d", binding == (GLint)buffers[0]);
    GLvoid *pointer = (GLvoid *)1;
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &pointer);
    log_text("colour pointer is the offset: %d", pointer == (GLvoid *)offsetof(struct vertex, rgba));
    /* Triangles, not a quad: Mesa splits quads from element buffers along the other
     * diagonal (the split is the implementation's, §3.5.1). */
    GLushort indices[8] = {99, 99, 0, 1, 2, 0, 2, 3};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const GLvoid *)4);
    log_error("glDrawElements from buffers");
    /* New colours for two vertices with glBufferSubData. */
    GLubyte grey[4] = {128, 128, 128, 255};
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof(struct vertex) + offsetof(struct vertex, rgba), 4, grey);
    glBufferSubData(GL_ARRAY_BUFFER, 3 * sizeof(struct vertex) + offsetof(struct vertex, rgba), 4, grey);
    glTranslatef(64, 0, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    log_error("glDrawArrays after glBufferSubData");
    /* New data through the mapping. (Draws while a buffer is mapped are not compared:
     * minigl makes them GL_INVALID_OPERATION, tests/vertex_arrays.rs; Mesa draws.) */
    struct vertex *mapped = (struct vertex *)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    log_text("mapped: %d", mapped != NULL);
    glTranslatef(-64, 64, 0);
    if (mapped) {
        mapped[2].x = 40;
        mapped[2].rgba[0] = 255, mapped[2].rgba[1] = 255, mapped[2].rgba[2] = 255;
    }
    log_text("unmapped: %d", glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE);
    glDrawArrays(GL_QUADS, 0, 4);
    log_error("glDrawArrays after unmapping");
    /* The element buffer mapped, rewritten, unmapped. */
    GLushort *mapped_indices = (GLushort *)glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (mapped_indices) mapped_indices[3] = 3, mapped_indices[4] = 0, mapped_indices[5] = 1;
    glTranslatef(64, 0, 0);
    glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, (const GLvoid *)6);
    log_error("glDrawElements after unmapping");
    glDeleteBuffers(2, buffers);
}

/* Two vertex array objects with different set-ups (client arrays and a colour array;
 * buffer arrays with their own element buffer), drawn alternately. */
SCENE(arrays_vertex_array_objects, "vertex arrays", 2, 1.0, 0) {
    pixel_ortho();
    GLuint vaos[2], buffers[2];
    glGenVertexArrays(2, vaos);
    log_text("a generated name is not yet an object: %d", glIsVertexArray(vaos[0]) == GL_FALSE);
    glGenBuffers(2, buffers);
    static const GLfloat left[8] = {4, 4, 56, 4, 56, 56, 4, 56};
    static const GLubyte left_colors[16] = {255, 0, 0, 255, 255, 255, 0, 255, 0, 255, 0, 255, 0, 0, 0, 255};
    glBindVertexArray(vaos[0]);
    log_text("bound: %d", glIsVertexArray(vaos[0]) == GL_TRUE);
    /* ARB_vertex_array_object: an object other than 0 takes arrays from buffers only. */
    glVertexPointer(2, GL_FLOAT, 0, left);
    log_error("glVertexPointer(client memory) in an object");
    GLuint left_buffer;
    glGenBuffers(1, &left_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, left_buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof left + sizeof left_colors, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof left, left);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof left, sizeof left_colors, left_colors);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const GLvoid *)sizeof left);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glBindVertexArray(vaos[1]);
    log_enabled("GL_COLOR_ARRAY in the second object", GL_COLOR_ARRAY);
    static const GLshort right[8] = {68, 8, 124, 8, 124, 60, 68, 60};
    static const GLubyte order[6] = {0, 1, 2, 0, 2, 3};
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof right, right, GL_STATIC_DRAW);
    glVertexPointer(2, GL_SHORT, 0, (const GLvoid *)0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof order, order, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glColor3f(0.2f, 0.4f, 1.0f);
    GLint v = -1;
    for (int pass = 0; pass < 2; pass++) {
        glBindVertexArray(vaos[0]);
        glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
        log_text("pass %d: first object's element buffer is 0: %d", pass, v == 0);
        glDrawArrays(GL_QUADS, 0, 4);
        glBindVertexArray(vaos[1]);
        glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
        log_text("pass %d: second object's element buffer: %d", pass, v == (GLint)buffers[1]);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &v);
        log_text("pass %d: GL_VERTEX_ARRAY_BINDING: %d", pass, v == (GLint)vaos[1]);
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, (const GLvoid *)0);
        glTranslatef(0, 64, 0);
        glColor3f(1.0f, 0.5f, 0.2f);
    }
    log_error("after the draws");
    glBindVertexArray(12345);
    log_error("glBindVertexArray(a name never generated)");
    glDeleteVertexArrays(1, &vaos[1]);
    log_integers("GL_VERTEX_ARRAY_BINDING after deleting the bound object", GL_VERTEX_ARRAY_BINDING, 1);
    log_text("deleted: %d", glIsVertexArray(vaos[1]) == GL_FALSE);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vaos[0]);
    glDeleteBuffers(2, buffers);
    glDeleteBuffers(1, &left_buffer);
}

/* glArrayElement between glBegin and glEnd: each element's attributes then its vertex;
 * afterwards the current colour is the last element's (§2.8). */
SCENE(arrays_array_element, "vertex arrays", 2, 1.0, 0) {
    pixel_ortho();
    grid_arrays();
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) glArrayElement((GLint)corner(1, 1, k));
    for (int k = 0; k < 3; k++) glArrayElement((GLint)corner(3, 2, (k + 2) % 4));
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int x = 0; x < 6; x++) {
        glArrayElement(5 * 9 + 1 + x);
        glArrayElement(6 * 9 + 1 + x);
    }
    glEnd();
    log_floats("GL_CURRENT_COLOR after the strip", GL_CURRENT_COLOR, 4);
    /* Outside glBegin/glEnd the attributes become current; the vertex does nothing. */
    glArrayElement(40);
    log_floats("GL_CURRENT_COLOR after glArrayElement(40)", GL_CURRENT_COLOR, 4);
    /* glDrawArrays leaves the current colour alone. */
    glDrawArrays(GL_TRIANGLES, 0, 3);
    log_floats("GL_CURRENT_COLOR after glDrawArrays", GL_CURRENT_COLOR, 4);
    log_error("after the draws");
}

/* The state queries of tables 6.6–6.8, glGetPointerv, the generic attributes, and the
 * errors of the pointer and draw commands. */
SCENE(arrays_state_and_errors, "vertex arrays", EXACT) {
    log_integers("GL_VERTEX_ARRAY_SIZE initially", GL_VERTEX_ARRAY_SIZE, 1);
    log_integers("GL_VERTEX_ARRAY_TYPE initially", GL_VERTEX_ARRAY_TYPE, 1);
    log_integers("GL_COLOR_ARRAY_SIZE initially", GL_COLOR_ARRAY_SIZE, 1);
    log_integers("GL_SECONDARY_COLOR_ARRAY_SIZE initially", GL_SECONDARY_COLOR_ARRAY_SIZE, 1);
    log_integers("GL_TEXTURE_COORD_ARRAY_SIZE initially", GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    log_integers("GL_NORMAL_ARRAY_TYPE initially", GL_NORMAL_ARRAY_TYPE, 1);
    log_integers("GL_FOG_COORD_ARRAY_TYPE initially", GL_FOG_COORD_ARRAY_TYPE, 1);
    log_integers("GL_INDEX_ARRAY_TYPE initially", GL_INDEX_ARRAY_TYPE, 1);
    log_integers("GL_EDGE_FLAG_ARRAY_STRIDE initially", GL_EDGE_FLAG_ARRAY_STRIDE, 1);
    log_integers("GL_CLIENT_ACTIVE_TEXTURE initially", GL_CLIENT_ACTIVE_TEXTURE, 1);
    log_integers("GL_MAX_VERTEX_ATTRIBS", GL_MAX_VERTEX_ATTRIBS, 1);
    log_integers("GL_VERTEX_ARRAY_BINDING initially", GL_VERTEX_ARRAY_BINDING, 1);
    static const GLenum caps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                  GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY};
    for (int i = 0; i < 8; i++) {
        glEnableClientState(caps[i]);
        log_enabled("enabled", caps[i]);
        log_booleans("glGetBooleanv", caps[i], 1);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    log_enabled("GL_NORMAL_ARRAY disabled", GL_NORMAL_ARRAY);
    glEnableClientState(GL_LIGHTING);
    log_error("glEnableClientState(GL_LIGHTING)");
    static GLshort data[64];
    glVertexPointer(3, GL_SHORT, 10, data);
    log_error("glVertexPointer(3, GL_SHORT, 10)");
    glVertexPointer(1, GL_FLOAT, 0, data + 4);
    log_error("glVertexPointer(size 1)");
    glVertexPointer(2, GL_UNSIGNED_BYTE, 0, data + 4);
    log_error("glVertexPointer(GL_UNSIGNED_BYTE)");
    log_integers("GL_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, 1);
    log_integers("GL_VERTEX_ARRAY_TYPE", GL_VERTEX_ARRAY_TYPE, 1);
    log_integers("GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1);
    GLvoid *p = NULL;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    log_text("vertex pointer unchanged by the errors: %d", p == (GLvoid *)data);
    /* (Mesa sets the array's state even so: the state after it is not compared.) */
    glVertexPointer(2, GL_FLOAT, -4, data + 4);
    log_error("glVertexPointer(stride -4)");
    glVertexPointer(3, GL_SHORT, 10, data);
    glNormalPointer(GL_UNSIGNED_BYTE, 0, data);
    log_error("glNormalPointer(GL_UNSIGNED_BYTE)");
    glNormalPointer(GL_BYTE, 3, data);
    log_integers("GL_NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE, 1);
    log_integers("GL_NORMAL_ARRAY_STRIDE", GL_NORMAL_ARRAY_STRIDE, 1);
    glColorPointer(2, GL_FLOAT, 0, data);
    log_error("glColorPointer(size 2)");
    glColorPointer(3, GL_UNSIGNED_SHORT, 6, data);
    log_integers("GL_COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE, 1);
    log_integers("GL_COLOR_ARRAY_TYPE", GL_COLOR_ARRAY_TYPE, 1);
    /* (Size 4, which GL 2.1 table 2.4 does not allow, Mesa takes: not compared.) */
    glSecondaryColorPointer(2, GL_FLOAT, 0, data);
    log_error("glSecondaryColorPointer(size 2)");
    glSecondaryColorPointer(3, GL_INT, 0, data);
    log_integers("GL_SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE, 1);
    glIndexPointer(GL_BYTE, 0, data);
    log_error("glIndexPointer(GL_BYTE)");
    glIndexPointer(GL_SHORT, 2, data);
    log_integers("GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE, 1);
    glFogCoordPointer(GL_SHORT, 0, data);
    log_error("glFogCoordPointer(GL_SHORT)");
    glFogCoordPointer(GL_DOUBLE, 16, data);
    log_integers("GL_FOG_COORD_ARRAY_TYPE", GL_FOG_COORD_ARRAY_TYPE, 1);
    log_integers("GL_FOG_COORD_ARRAY_STRIDE", GL_FOG_COORD_ARRAY_STRIDE, 1);
    glEdgeFlagPointer(-1, data);
    log_error("glEdgeFlagPointer(stride -1)");
    glEdgeFlagPointer(5, data);
    log_integers("GL_EDGE_FLAG_ARRAY_STRIDE", GL_EDGE_FLAG_ARRAY_STRIDE, 1);
    /* Texture coordinate arrays per client unit. */
    glClientActiveTexture(GL_TEXTURE2);
    log_integers("GL_CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE, 1);
    log_enabled("GL_TEXTURE_COORD_ARRAY of unit 2", GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(1, GL_UNSIGNED_BYTE, 0, data);
    log_error("glTexCoordPointer(GL_UNSIGNED_BYTE)");
    glTexCoordPointer(2, GL_INT, 12, data + 8);
    log_integers("GL_TEXTURE_COORD_ARRAY_SIZE of unit 2", GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    glClientActiveTexture(GL_TEXTURE0);
    log_integers("GL_TEXTURE_COORD_ARRAY_SIZE of unit 0", GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    log_text("unit 0's pointer is still null: %d", p == NULL);
    glClientActiveTexture(GL_TEXTURE0 + 8);
    log_error("glClientActiveTexture(GL_TEXTURE8)");
    glGetPointerv(GL_LIGHTING, &p);
    log_error("glGetPointerv(GL_LIGHTING)");
    /* glInterleavedArrays. */
    glInterleavedArrays(GL_RGBA, 0, data);
    log_error("glInterleavedArrays(GL_RGBA)");
    glInterleavedArrays(GL_V2F, -8, data);
    log_error("glInterleavedArrays(stride -8)");
    /* GL 2.1 §2.8's equivalent sequence disables the secondary colour and fog
     * coordinate arrays too; Mesa leaves them: not compared. */
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, data);
    for (int i = 0; i < 8; i++) log_enabled("after glInterleavedArrays(GL_C4F_N3F_V3F)", caps[i]);
    log_integers("GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1);
    log_integers("GL_NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE, 1);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    log_text("normal pointer = data + 16 bytes: %d", p == (GLvoid *)((char *)data + 16));
    /* Client attribute stack. */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(4, GL_DOUBLE, 64, data);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    log_integers("GL_VERTEX_ARRAY_SIZE after the pop", GL_VERTEX_ARRAY_SIZE, 1);
    log_integers("GL_VERTEX_ARRAY_STRIDE after the pop", GL_VERTEX_ARRAY_STRIDE, 1);
    log_enabled("GL_VERTEX_ARRAY after the pop", GL_VERTEX_ARRAY);
    /* Generic attributes. */
    GLint iv[4] = {-1, -1, -1, -1};
    GLfloat fv[4] = {-1, -1, -1, -1};
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_SIZE, iv);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_TYPE, iv + 1);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_ENABLED, iv + 2);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, iv + 3);
    log_text("attribute 3 initially: size %d type 0x%x enabled %d normalized %d", iv[0], iv[1], iv[2], iv[3]);
    glGetVertexAttribfv(3, GL_CURRENT_VERTEX_ATTRIB, fv);
    log_text("attribute 3 current: %g %g %g %g", fv[0], fv[1], fv[2], fv[3]);
    glVertexAttribPointer(3, 3, GL_UNSIGNED_BYTE, GL_TRUE, 7, data);
    glEnableVertexAttribArray(3);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_SIZE, iv);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_TYPE, iv + 1);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_ENABLED, iv + 2);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, iv + 3);
    log_text("attribute 3: size %d type 0x%x enabled %d normalized %d", iv[0], iv[1], iv[2], iv[3]);
    glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_STRIDE, iv);
    log_text("attribute 3 stride: %d", iv[0]);
    glGetVertexAttribPointerv(3, GL_VERTEX_ATTRIB_ARRAY_POINTER, &p);
    log_text("attribute 3 pointer: %d", p == (GLvoid *)data);
    glVertexAttribPointer(16, 3, GL_FLOAT, GL_FALSE, 0, data);
    log_error("glVertexAttribPointer(index 16)");
    glVertexAttribPointer(2, 5, GL_FLOAT, GL_FALSE, 0, data);
    log_error("glVertexAttribPointer(size 5)");
    glVertexAttribPointer(2, 3, 0x1234, GL_FALSE, 0, data);
    log_error("glVertexAttribPointer(type 0x1234)");
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, -1, data);
    log_error("glVertexAttribPointer(stride -1)");
    glEnableVertexAttribArray(16);
    log_error("glEnableVertexAttribArray(16)");
    glVertexAttrib4Nub(5, 255, 0, 51, 102);
    glGetVertexAttribfv(5, GL_CURRENT_VERTEX_ATTRIB, fv);
    log_text("glVertexAttrib4Nub: %.4f %.4f %.4f %.4f", fv[0], fv[1], fv[2], fv[3]);
    glVertexAttrib2f(6, 3, -2);
    glGetVertexAttribfv(6, GL_CURRENT_VERTEX_ATTRIB, fv);
    log_text("glVertexAttrib2f: %g %g %g %g", fv[0], fv[1], fv[2], fv[3]);
    static const GLshort s4[4] = {-32767, 0, 32767, 16384};
    glVertexAttrib4Nsv(7, s4);
    GLdouble dv[4];
    glGetVertexAttribdv(7, GL_CURRENT_VERTEX_ATTRIB, dv);
    log_text("glVertexAttrib4Nsv: %.3f %.3f %.3f %.3f", dv[0], dv[1], dv[2], dv[3]);
    glGetVertexAttribfv(0, GL_CURRENT_VERTEX_ATTRIB, fv);
    log_error("glGetVertexAttribfv(0, GL_CURRENT_VERTEX_ATTRIB)");
    glGetVertexAttribfv(16, GL_VERTEX_ATTRIB_ARRAY_SIZE, fv);
    log_error("glGetVertexAttribfv(16)");
    /* Draw errors. */
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableVertexAttribArray(3);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    log_error("glDrawArrays(count -1)");
    glDrawArrays(0x77, 0, 3);
    log_error("glDrawArrays(mode 0x77)");
    GLubyte idx[3] = {0, 1, 2};
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
    log_error("glDrawElements(GL_FLOAT)");
    glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, idx);
    log_error("glDrawElements(count -3)");
    glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_BYTE, idx);
    log_error("glDrawRangeElements(end < start)");
    GLint first[2] = {0, 0};
    GLsizei counts[2] = {3, -1};
    glMultiDrawArrays(GL_TRIANGLES, first, counts, 2);
    log_error("glMultiDrawArrays(a count -1)");
    glMultiDrawArrays(GL_TRIANGLES, first, counts, -1);
    log_error("glMultiDrawArrays(primcount -1)");
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    log_error("glDrawArrays between glBegin and glEnd");
    glBegin(GL_TRIANGLES);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
    glEnd();
    log_error("glDrawElements between glBegin and glEnd");
    glBegin(GL_POINTS);
    glEnd();
    log_error("after glEnd");
    cell_bool(0, 1);
}
