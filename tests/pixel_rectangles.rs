//! Raster position (GL 2.1 §2.13), `glBitmap` (§3.7), `glDrawPixels` with zoom and
//! transfer (§3.6), `glCopyPixels` (§4.3.3): exact pixel values on a small window.

use minigl::gl;
use minigl::{Context, Gl};

const W: usize = 8;
const H: usize = 6;

fn context() -> Context {
    Context::builder(W, H).depth_stencil(24, 8).build().unwrap()
}

fn pixel(gl: &mut Gl, x: usize, y: usize) -> [u8; 4] {
    gl.framebuffer().front[y * W + x]
}

fn floats(gl: &mut Gl, pname: u32) -> [f32; 4] {
    let mut v = [0.0; 4];
    gl.get_floatv(pname, &mut v);
    v
}

#[test]
fn raster_position_transforms_clips_and_window_pos_sets_directly() {
    context()
        .with(|gl| {
            // Identity matrices, viewport 8×6: (0, 0) is the window centre.
            gl.color4f(1.0, 0.5, 0.25, 2.0);
            gl.raster_pos4f(0.5, -0.5, 0.5, 1.0);
            assert_eq!(floats(gl, gl::CURRENT_RASTER_POSITION), [6.0, 1.5, 0.75, 1.0]);
            assert_eq!(floats(gl, gl::CURRENT_RASTER_COLOR), [1.0, 0.5, 0.25, 1.0]);
            let mut d = [0.0; 1];
            gl.get_floatv(gl::CURRENT_RASTER_DISTANCE, &mut d);
            assert!((d[0] - 0.75f32.sqrt()).abs() < 1e-6);
            // Outside the frustum: invalid, the position kept.
            gl.raster_pos4f(1.5, 0.0, 0.0, 1.0);
            let mut valid = [1u8];
            gl.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID, &mut valid);
            assert_eq!(valid, [0]);
            assert_eq!(floats(gl, gl::CURRENT_RASTER_POSITION)[0], 6.0);
            // glWindowPos: valid again; z clamped then mapped into the depth range.
            gl.depth_range(0.2, 0.6);
            gl.window_pos3f(3.0, 4.0, 2.0);
            gl.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID, &mut valid);
            assert_eq!(valid, [1]);
            let p = floats(gl, gl::CURRENT_RASTER_POSITION);
            assert_eq!([p[0], p[1], p[3]], [3.0, 4.0, 1.0]);
            assert!((p[2] - 0.6).abs() < 1e-6);
            // Part of GL_CURRENT_BIT.
            gl.push_attrib(gl::CURRENT_BIT);
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.pop_attrib();
            assert_eq!(floats(gl, gl::CURRENT_RASTER_POSITION)[0], 3.0);
            gl.begin(gl::POINTS);
            gl.raster_pos4f(0.0, 0.0, 0.0, 1.0);
            gl.end();
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        })
        .unwrap();
}

#[test]
fn bitmap_draws_set_bits_in_the_raster_colour_and_moves() {
    context()
        .with(|gl| {
            gl.color4f(1.0, 0.0, 0.0, 1.0);
            gl.window_pos3f(1.0, 1.0, 0.0);
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            // 3×2: bottom row 101, top row 010 (MSB first).
            gl.bitmap(3, 2, 0.0, 0.0, 4.0, 1.0, &[0b1010_0000, 0b0100_0000]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 1, 1), [255, 0, 0, 255]);
            assert_eq!(pixel(gl, 2, 1), [0; 4]);
            assert_eq!(pixel(gl, 3, 1), [255, 0, 0, 255]);
            assert_eq!(pixel(gl, 2, 2), [255, 0, 0, 255]);
            assert_eq!(floats(gl, gl::CURRENT_RASTER_POSITION)[..2], [5.0, 2.0]);
            // LSB first, with an origin.
            gl.pixel_storei(gl::UNPACK_LSB_FIRST, 1);
            // The raster colour was latched by glWindowPos: still red.
            gl.color4f(0.0, 1.0, 0.0, 1.0);
            gl.bitmap(2, 1, 1.0, 0.0, 0.0, 0.0, &[0b0000_0010]);
            assert_eq!(pixel(gl, 5, 2), [255, 0, 0, 255]);
            assert_eq!(pixel(gl, 4, 2), [0; 4]);
            // Invalid raster position: nothing drawn, no move.
            gl.raster_pos4f(5.0, 0.0, 0.0, 1.0);
            gl.bitmap(1, 1, 0.0, 0.0, 1.0, 1.0, &[0xFF]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            gl.bitmap(-1, 1, 0.0, 0.0, 1.0, 1.0, &[0xFF]);
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        })
        .unwrap();
}

#[test]
fn draw_pixels_formats_zoom_and_transfer() {
    context()
        .with(|gl| {
            gl.window_pos3f(1.0, 1.0, 0.0);
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.draw_pixels(2, 1, gl::BGR, gl::UNSIGNED_BYTE, &[1, 2, 3, 4, 5, 6]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 1, 1), [3, 2, 1, 255]);
            assert_eq!(pixel(gl, 2, 1), [6, 5, 4, 255]);
            gl.draw_pixels(1, 1, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, &[9, 8]);
            assert_eq!(pixel(gl, 1, 1), [9, 9, 9, 8]);
            // Zoom (2, −1): each pixel two wide, rows going down from the raster position.
            gl.window_pos3f(4.0, 5.0, 0.0);
            gl.pixel_zoom(2.0, -1.0);
            gl.draw_pixels(2, 2, gl::RED, gl::UNSIGNED_BYTE, &[10, 20, 30, 40]);
            assert_eq!(
                [pixel(gl, 4, 4), pixel(gl, 5, 4), pixel(gl, 6, 4)],
                [[10, 0, 0, 255], [10, 0, 0, 255], [20, 0, 0, 255]]
            );
            assert_eq!(pixel(gl, 4, 3), [30, 0, 0, 255]);
            gl.pixel_zoom(1.0, 1.0);
            // Scale and bias, clamped.
            gl.pixel_transferf(gl::RED_SCALE, 2.0);
            gl.pixel_transferf(gl::BLUE_BIAS, 0.5);
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[100, 50, 200, 255]);
            assert_eq!(pixel(gl, 0, 0), [200, 50, 255, 255]);
            let mut v = [0.0];
            gl.get_floatv(gl::RED_SCALE, &mut v);
            assert_eq!(v, [2.0]);
            gl.push_attrib(gl::PIXEL_MODE_BIT);
            gl.pixel_transferf(gl::RED_SCALE, 1.0);
            gl.pop_attrib();
            gl.get_floatv(gl::RED_SCALE, &mut v);
            assert_eq!(v, [2.0]);
            // Stencil: written through the write mask, index offset applied.
            gl.pixel_transferi(gl::INDEX_OFFSET, 1);
            gl.stencil_mask(0x0F);
            gl.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[0x20, 0x05]);
            let s = gl.framebuffer().depth_stencil.as_ref().unwrap().stencils();
            assert_eq!([s[0], s[1]], [0x01, 0x06]);
            // Errors.
            gl.draw_pixels(1, 1, gl::RGBA, gl::BITMAP, &[0; 4]);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            gl.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_SHORT_5_6_5, &[0; 4]);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            gl.draw_pixels(-1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[0; 4]);
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        })
        .unwrap();
    Context::builder(2, 2)
        .build()
        .unwrap()
        .with(|gl| {
            gl.draw_pixels(1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &[0; 4]);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            gl.copy_pixels(0, 0, 1, 1, gl::STENCIL);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        })
        .unwrap();
}

#[test]
fn copy_pixels_reads_before_writing() {
    context()
        .with(|gl| {
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.draw_pixels(3, 1, gl::RED, gl::UNSIGNED_BYTE, &[10, 20, 30]);
            // Overlapping copy one pixel right: the old contents move.
            gl.window_pos3f(1.0, 0.0, 0.0);
            gl.copy_pixels(0, 0, 3, 1, gl::COLOR);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            let reds: Vec<u8> = (0..4).map(|x| pixel(gl, x, 0)[0]).collect();
            assert_eq!(reds, [10, 10, 20, 30]);
            gl.copy_pixels(0, 0, 1, 1, 0x1234);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        })
        .unwrap();
}
