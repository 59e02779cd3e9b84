/* Generated texture coordinates, sampled (GL 2.1 §2.12.4 with §3.8): each texgen mode
 * drives a texture over geometry, so the generated coordinates show in the pixels as
 * well as in the feedback logs of texgen.c. OBJECT_LINEAR and EYE_LINEAR stripes on a
 * tilted quad (a 1D texture, NEAREST), SPHERE_MAP on a sphere (a 2D texture of four
 * quadrants), REFLECTION_MAP and NORMAL_MAP on spheres with a cube map of six flat faces.
 *
 * The spheres' silhouettes and the cube faces' edges fall where rounding decides, so the
 * sphere scenes allow a few mismatching pixels, loosely. */
#include "util.h"
#include "texture_util.h"

#include <math.h>

/* A unit sphere of stacks x slices quads with normals (texgen makes the coordinates). */
static void sphere(int stacks, int slices) {
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < stacks; i++) {
        double t0 = pi * i / stacks, t1 = pi * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double phi = 2.0 * pi * j / slices;
            for (int k = 0; k < 2; k++) {
                double t = k ? t0 : t1;
                GLfloat n[3] = {(GLfloat)(sin(t) * cos(phi)), (GLfloat)cos(t), (GLfloat)(sin(t) * sin(phi))};
                glNormal3fv(n);
                glVertex3fv(n);
            }
        }
        glEnd();
    }
}

/* A perspective view of a unit sphere at the centre of the viewport (x, y, 64 x 64). */
static void sphere_view(int x, int y) {
    glViewport(x, y, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
}

/* A cube map whose six faces are 4 x 4 texels of one colour each. */
static void flat_cube_map(void) {
    static const GLubyte colors[6][4] = {
        {230, 40, 40, 255}, {40, 200, 60, 255}, {50, 60, 230, 255},
        {230, 220, 40, 255}, {200, 50, 210, 255}, {40, 210, 210, 255},
    };
    glBindTexture(GL_TEXTURE_CUBE_MAP, 3);
    for (int face = 0; face < 6; face++)
        flat_level(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, 4, 4, colors[face]);
    filters(GL_TEXTURE_CUBE_MAP, GL_NEAREST, GL_NEAREST);
    wraps(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

/* Stripes of a 1D texture of 8 distinct texels along generated s (and t for the
 * second quad, through a texture matrix that swaps them), on a quad tilted in depth. */
SCENE(texgen_sampled_linear_stripes, "texgen", 1, 0.5, 1) {
    static GLubyte stripes[8 * 4];
    for (int i = 0; i < 8; i++) {
        stripes[4 * i + 0] = (GLubyte)(30 * i + 20);
        stripes[4 * i + 1] = (GLubyte)(i % 2 ? 220 : 40);
        stripes[4 * i + 2] = (GLubyte)(240 - 30 * i);
        stripes[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_1D, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
    filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_GEN_S);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    /* Left half: OBJECT_LINEAR, s = (x + y) / 4 in object space, repeating. */
    static const GLfloat object_plane[4] = {0.25f, 0.25f, 0.0f, 0.5f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, object_plane);
    glViewport(0, 0, 64, 128);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(50.0f, 1.0f, 0.2f, 0.0f);
    glRectf(-2.0f, -3.0f, 2.0f, 3.0f);
    /* Right half: EYE_LINEAR, the plane given under a rotated modelview (so it is
     * carried to eye space by its inverse), then the same tilted quad. */
    static const GLfloat eye_plane[4] = {0.0f, 0.3f, 0.1f, 0.25f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glLoadIdentity();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glTexGenfv(GL_S, GL_EYE_PLANE, eye_plane);
    glViewport(64, 0, 64, 128);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(50.0f, 1.0f, 0.2f, 0.0f);
    glRectf(-2.0f, -3.0f, 2.0f, 3.0f);
}

/* SPHERE_MAP: a 2D texture of four quadrant colours with a lighter centre on a sphere,
 * with GL_NORMALIZE on (the normals are unit already) and off. */
SCENE(texgen_sampled_sphere_map, "texgen", 2, 2.0, 1) {
    glBindTexture(GL_TEXTURE_2D, 2);
    distinct_texture(8, 8);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    sphere_view(0, 32);
    sphere(12, 16);
    glEnable(GL_NORMALIZE);
    sphere_view(64, 32);
    glScalef(0.8f, 0.8f, 0.8f);
    sphere(12, 16);
}

/* REFLECTION_MAP and NORMAL_MAP with a cube map of six flat faces on S, T and R. */
SCENE(texgen_sampled_cube_maps, "texgen", 2, 2.5, 1) {
    flat_cube_map();
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    static const GLenum modes[2] = {GL_REFLECTION_MAP, GL_NORMAL_MAP};
    for (int m = 0; m < 2; m++) {
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, modes[m]);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, modes[m]);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, modes[m]);
        sphere_view(64 * m, 32);
        glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
        sphere(14, 18);
    }
    log_error("cube maps");
}
