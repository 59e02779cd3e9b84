/*
 * texgen.c: texture coordinate generation through the C ABI (GL 2.1 §2.12.4).
 *
 * Every glTexGen and glGetTexGen form from C: the planes go in as floats, integers and
 * doubles and come back; an eye plane is carried by the modelview at the call; object
 * linear and sphere map coordinates come back through feedback (unit 0's coordinates);
 * OSMesaGetProcAddress finds the entry points. Then NULL parameter pointers, which are
 * GL_INVALID_VALUE and change nothing, never a dereference.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>

#include "check.h"

#define SIZE 8

static GLubyte pixels[SIZE * SIZE * 4];

static int near(GLfloat a, GLfloat b) {
    GLfloat d = a - b;
    return d < 1e-5f && d > -1e-5f;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, SIZE, SIZE), "context");
    CHECK(OSMesaGetProcAddress("glTexGenfv") && OSMesaGetProcAddress("glGetTexGendv"),
          "OSMesaGetProcAddress");

    /* Initial state, and each form in and out. */
    GLint mode = 0;
    glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &mode);
    CHECK(mode == GL_EYE_LINEAR, "initial mode 0x%04X", mode);
    static const GLfloat fplane[4] = {0.5f, 0, 0, 0.25f};
    static const GLint iplane[4] = {0, 2, 0, 0};
    static const GLdouble dplane[4] = {0, 0, -1.5, 1};
    glTexGenfv(GL_S, GL_OBJECT_PLANE, fplane);
    glTexGeniv(GL_T, GL_OBJECT_PLANE, iplane);
    glTexGendv(GL_R, GL_OBJECT_PLANE, dplane);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGend(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    CHECK_GL_ERROR(GL_NO_ERROR);
    GLfloat f[4] = {0};
    GLint i[4] = {0};
    GLdouble d[4] = {0};
    glGetTexGenfv(GL_S, GL_OBJECT_PLANE, f);
    glGetTexGeniv(GL_T, GL_OBJECT_PLANE, i);
    glGetTexGendv(GL_R, GL_OBJECT_PLANE, d);
    CHECK(f[0] == 0.5f && f[3] == 0.25f && i[1] == 2 && d[2] == -1.5 && d[3] == 1, "planes");
    GLdouble dmode = 0;
    glGetTexGendv(GL_R, GL_TEXTURE_GEN_MODE, &dmode);
    CHECK(dmode == GL_OBJECT_LINEAR, "mode as a double: %g", dmode);

    /* The eye plane through the modelview's inverse. */
    glTranslatef(0, 0, 2);
    static const GLfloat eye[4] = {0, 0, 1, 0};
    glTexGenfv(GL_Q, GL_EYE_PLANE, eye);
    glLoadIdentity();
    glGetTexGenfv(GL_Q, GL_EYE_PLANE, f);
    CHECK(f[2] == 1 && f[3] == -2, "eye plane %g %g %g %g", f[0], f[1], f[2], f[3]);

    /* Feedback: s, t, r object linear, q eye linear; then s and t sphere mapped. */
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    static GLfloat buffer[64];
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, buffer);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex3f(0.5f, 0.25f, -0.5f);
    glEnd();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glNormal3f(0, 0, 1);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -0.5f);
    glEnd();
    CHECK(glRenderMode(GL_RENDER) == 26, "two points fed back");
    const GLfloat *tc = buffer + 9;
    CHECK(near(tc[0], 0.5f) && near(tc[1], 0.5f) && near(tc[2], 1.75f) && near(tc[3], -2.5f),
          "object and eye linear: %g %g %g %g", tc[0], tc[1], tc[2], tc[3]);
    tc = buffer + 13 + 9;
    CHECK(near(tc[0], 0.5f) && near(tc[1], 0.5f), "sphere map: %g %g", tc[0], tc[1]);
    CHECK_GL_ERROR(GL_NO_ERROR);

    /* Null pointers are GL_INVALID_VALUE and change nothing. */
    glTexGenfv(GL_S, GL_OBJECT_PLANE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glTexGendv(GL_S, GL_EYE_PLANE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexGenfv(GL_S, GL_OBJECT_PLANE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexGendv(GL_S, GL_EYE_PLANE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexGenfv(GL_S, GL_OBJECT_PLANE, f);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &mode);
    CHECK(f[0] == 0.5f && f[3] == 0.25f && mode == GL_SPHERE_MAP, "state after the null pointers");
    /* A bad mode from C. */
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    CHECK_GL_ERROR(GL_INVALID_ENUM);

    OSMesaDestroyContext(ctx);
    printf("texgen: ok\n");
    return 0;
}
