/*
 * textures.c: texture objects, images and parameters through the C ABI (GL 2.1 §3.8).
 *
 * Names and bindings; glTexImage2D from client memory, from a NULL pointer (texels
 * undefined, no dereference) and from a pixel unpack buffer offset; glTexSubImage2D;
 * glGetTexImage into client memory and into a pixel pack buffer; the vector forms of
 * glTexParameter and glTexEnv and their getters; glCopyTexImage2D from the caller's
 * buffer; glGenerateMipmap; the EXT and ARB aliases; and what the C API must
 * survive: NULL output pointers (GL_INVALID_VALUE, never a dereference), a NULL
 * sub-image (GL_INVALID_VALUE).
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <string.h>

#include "check.h"

#define SIZE 8

static GLubyte pixels[SIZE * SIZE * 4];

int main(void) {
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, SIZE, SIZE), "context");
    GLuint names[2];
    glGenTextures(2, names);
    CHECK(names[0] && names[1] && names[0] != names[1], "glGenTextures");
    glBindTexture(GL_TEXTURE_2D, names[0]);
    CHECK(glIsTexture(names[0]) && !glIsTexture(names[1]), "glIsTexture");

    static const GLubyte image[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 8, 7, 6};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    CHECK_GL_ERROR(GL_NO_ERROR);
    GLubyte out[16];
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(memcmp(out, image, sizeof image) == 0, "glGetTexImage");
    GLint width = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    CHECK(width == 2, "width %d", width);

    /* A sub-image, then a NULL sub-image (an error) and NULL output pointers. */
    static const GLubyte green[4] = {0, 200, 0, 100};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, green);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(memcmp(out + 12, green, 4) == 0, "glTexSubImage2D");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);

    /* A NULL image: texels undefined, sizes set. */
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    CHECK_GL_ERROR(GL_NO_ERROR);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &width);
    CHECK(width == 4, "height %d", width);

    /* From and into buffer objects: the pointers are offsets. */
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[0]);
    GLubyte staged[4 + sizeof image];
    memset(staged, 0xEE, 4);
    memcpy(staged + 4, image, sizeof image);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof staged, staged, GL_STATIC_DRAW);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, (const GLvoid *)4);
    CHECK_GL_ERROR(GL_NO_ERROR);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[1]);
    glBufferData(GL_PIXEL_PACK_BUFFER, 32, NULL, GL_STREAM_READ);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, (GLvoid *)8);
    CHECK_GL_ERROR(GL_NO_ERROR);
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 8, 16, out);
    CHECK(memcmp(out, image, sizeof image) == 0, "glGetTexImage into a pack buffer");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, (GLvoid *)24);
    CHECK_GL_ERROR(GL_INVALID_OPERATION);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);

    /* Vector parameters and environments. */
    static const GLint border[4] = {0x7FFFFFFF, 0, 0, 0x7FFFFFFF};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    GLfloat color[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, color);
    CHECK(color[0] == 1.0f && color[3] == 1.0f && color[1] < 1e-6f, "border colour");
    static const GLfloat env[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    GLint mode = 0;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    CHECK(mode == GL_BLEND, "env mode 0x%X", mode);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, NULL);
    CHECK_GL_ERROR(GL_INVALID_VALUE);

    /* A copy from the caller's buffer, and its mipmaps. */
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 0);
    glGenerateMipmap(GL_TEXTURE_2D);
    CHECK_GL_ERROR(GL_NO_ERROR);
    GLubyte tiny[4] = {0, 0, 0, 0};
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, tiny);
    CHECK(tiny[0] == 0 && tiny[2] == 255 && tiny[3] == 255, "1x1 level %d %d %d %d", tiny[0], tiny[1], tiny[2], tiny[3]);

    /* The EXT_texture_object and ARB_multitexture names are the same commands. */
    glActiveTextureARB(GL_TEXTURE2);
    glBindTextureEXT(GL_TEXTURE_2D, names[0]);
    GLint active = 0, bound = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    CHECK(active == GL_TEXTURE2 && bound == (GLint)names[0] && glIsTextureEXT(names[0]), "aliases");
    glActiveTexture(GL_TEXTURE0);

    glDeleteTextures(2, names);
    CHECK(!glIsTexture(names[0]), "deleted");
    OSMesaDestroyContext(ctx);
    printf("textures: ok\n");
    return 0;
}
