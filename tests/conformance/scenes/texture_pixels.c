/* Texturing of pixel rectangles (GL 2.1 §3.6.4 with §3.8.15): the fragments of
 * glDrawPixels are textured like any other, with the current raster position's texture
 * coordinates (set by glTexCoord before glRasterPos) for every fragment, and the
 * texture environment applied to the pixel's colour. (glBitmap's fragments are
 * textured too, tests/texture_sampling.rs checks them: Mesa 22.3's OSMesa crashes
 * drawing a bitmap with texturing enabled, so no scene compares them.) */
#include "util.h"
#include "texture_util.h"

SCENE(texture_pixels_draw_pixels, "texture sampling", 1, 0.0, 0) {
    static GLubyte image[16 * 16 * 4];
    for (int j = 0; j < 16; j++) {
        for (int i = 0; i < 16; i++) {
            GLubyte *p = image + (j * 16 + i) * 4;
            p[0] = (GLubyte)(i * 16 + 8);
            p[1] = (GLubyte)(j * 16 + 8);
            p[2] = 200;
            p[3] = 255;
        }
    }
    pixel_ortho();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, 1);
    distinct_texture(2, 2);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    static const GLfloat coords[4][2] = {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}};
    static const GLenum modes[2] = {GL_MODULATE, GL_REPLACE};
    for (int m = 0; m < 2; m++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
        for (int k = 0; k < 4; k++) {
            /* The raster position takes the current texture coordinates. */
            glTexCoord2fv(coords[k]);
            glColor4f(0.9f, 0.6f, 0.3f, 1.0f);
            glRasterPos2i(4 + 20 * k, 8 + 40 * m);
            glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, image);
        }
    }
    /* Disabled again: the image's own colours. */
    glDisable(GL_TEXTURE_2D);
    glRasterPos2i(4, 100);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, image);
    log_error("pixels");
}
