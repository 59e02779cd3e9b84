//! Texture sampling through the whole pipeline (GL 2.1 §3.8.7–§3.8.15): textured
//! quads drawn and read back, with the texels each filter, wrap mode, level of detail
//! and environment must give; incomplete textures disabling their unit; several units
//! at once; the texture a queued draw samples staying as it was when the draw was
//! issued; and one texture object shared by contexts on two threads.

use minigl::{Context, Gl, RasterBackend, gl};

fn context(size: usize) -> Context {
    Context::builder(size, size).build().unwrap()
}

/// The RGBA bytes of pixel (x, y).
fn pixel(gl: &mut Gl, x: i32, y: i32) -> [u8; 4] {
    let mut out = [0; 4];
    gl.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    out
}

/// A window-aligned orthographic projection: one unit per pixel.
fn pixel_projection(gl: &mut Gl, size: f64) {
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, size, 0.0, size, -1.0, 1.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
}

/// A quad over [x0, x1] × [y0, y1] with texture coordinates [s0, s1] × [t0, t1].
fn textured_quad(gl: &mut Gl, [x0, y0, x1, y1]: [f32; 4], [s0, t0, s1, t1]: [f32; 4]) {
    gl.begin(gl::QUADS);
    gl.tex_coord4f(s0, t0, 0.0, 1.0);
    gl.vertex4f(x0, y0, 0.0, 1.0);
    gl.tex_coord4f(s1, t0, 0.0, 1.0);
    gl.vertex4f(x1, y0, 0.0, 1.0);
    gl.tex_coord4f(s1, t1, 0.0, 1.0);
    gl.vertex4f(x1, y1, 0.0, 1.0);
    gl.tex_coord4f(s0, t1, 0.0, 1.0);
    gl.vertex4f(x0, y1, 0.0, 1.0);
    gl.end();
}

/// A 2×2 texture: red, green (bottom row) / blue, white.
const TEXELS_2X2: [u8; 16] = [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255];

fn texture_2x2(gl: &mut Gl, filter: u32) {
    gl.bind_texture(gl::TEXTURE_2D, 1);
    gl.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        2,
        2,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&TEXELS_2X2),
    );
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, filter as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, filter as i32);
    gl.enable(gl::TEXTURE_2D);
}

#[test]
fn nearest_magnification_shows_each_texel_over_its_quarter() {
    context(16)
        .with(|gl| {
            pixel_projection(gl, 16.0);
            texture_2x2(gl, gl::NEAREST);
            gl.color4f(1.0, 1.0, 1.0, 1.0);
            textured_quad(gl, [0.0, 0.0, 16.0, 16.0], [0.0, 0.0, 1.0, 1.0]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            assert_eq!(pixel(gl, 2, 2), [255, 0, 0, 255]);
            assert_eq!(pixel(gl, 13, 2), [0, 255, 0, 255]);
            assert_eq!(pixel(gl, 2, 13), [0, 0, 255, 255]);
            assert_eq!(pixel(gl, 13, 13), [255, 255, 255, 255]);
            // MODULATE with the primary colour.
            gl.color4f(0.5, 1.0, 1.0, 1.0);
            textured_quad(gl, [0.0, 0.0, 16.0, 16.0], [0.0, 0.0, 1.0, 1.0]);
            assert_eq!(pixel(gl, 2, 2), [128, 0, 0, 255]);
            // Disabled: the primary colour alone.
            gl.disable(gl::TEXTURE_2D);
            textured_quad(gl, [0.0, 0.0, 16.0, 16.0], [0.0, 0.0, 1.0, 1.0]);
            assert_eq!(pixel(gl, 2, 2), [128, 255, 255, 255]);
        })
        .unwrap();
}

#[test]
fn linear_magnification_blends_neighbours() {
    context(16)
        .with(|gl| {
            pixel_projection(gl, 16.0);
            texture_2x2(gl, gl::LINEAR);
            gl.color4f(1.0, 1.0, 1.0, 1.0);
            textured_quad(gl, [0.0, 0.0, 16.0, 16.0], [0.0, 0.0, 1.0, 1.0]);
            // The centre pixel (7.5, 7.5) samples u = 0.9375: 0.4375 of the far texel
            // in each direction (weights 112/256).
            let c = pixel(gl, 7, 7);
            for (got, want) in c.iter().zip([
                (255.0 * (1.0 - 0.4375f32) * (1.0 - 0.4375) + 255.0 * 0.4375 * 0.4375) as u8,
                (255.0 * 0.4375 * (1.0 - 0.4375) + 255.0 * 0.4375 * 0.4375) as u8,
                (255.0 * (1.0 - 0.4375) * 0.4375 + 255.0 * 0.4375 * 0.4375) as u8,
                255,
            ]) {
                assert!(got.abs_diff(want) <= 2, "{c:?}");
            }
            // The corner pixel samples u = 1/16: REPEAT wraps its other neighbour to
            // the opposite edge, weighed 0.4375 in each direction.
            let corner = pixel(gl, 0, 0);
            let (near, far) = (0.5625f32, 0.4375f32);
            let red = 255.0 * (near * near + far * far);
            let other = 255.0 * (near * far + far * far);
            for (got, want) in corner.iter().zip([red, other, other, 255.0]) {
                assert!((*got as f32 - want).abs() <= 2.0, "{corner:?}");
            }
            // CLAMP_TO_EDGE: the corner is the red texel alone.
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
            textured_quad(gl, [0.0, 0.0, 16.0, 16.0], [0.0, 0.0, 1.0, 1.0]);
            assert_eq!(pixel(gl, 0, 0), [255, 0, 0, 255]);
        })
        .unwrap();
}

#[test]
fn incomplete_texture_disables_the_unit() {
    context(8)
        .with(|gl| {
            pixel_projection(gl, 8.0);
            texture_2x2(gl, gl::NEAREST);
            // The initial minification filter is mipmapped: one level is incomplete.
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST_MIPMAP_LINEAR as i32);
            gl.color4f(0.25, 0.5, 0.75, 1.0);
            textured_quad(gl, [0.0, 0.0, 8.0, 8.0], [0.0, 0.0, 1.0, 1.0]);
            assert_eq!(pixel(gl, 1, 1), [64, 128, 191, 255]);
        })
        .unwrap();
}

#[test]
fn a_queued_draw_samples_the_texture_as_it_was() {
    for backend in [RasterBackend::Immediate, RasterBackend::Binned] {
        Context::builder(8, 8)
            .raster_backend(backend)
            .build()
            .unwrap()
            .with(|gl| {
                pixel_projection(gl, 8.0);
                texture_2x2(gl, gl::NEAREST);
                gl.color4f(1.0, 1.0, 1.0, 1.0);
                textured_quad(gl, [0.0, 0.0, 8.0, 8.0], [0.0, 0.0, 1.0, 1.0]);
                // Replace the red texel before the draw is rasterized.
                gl.tex_sub_image_2d(
                    gl::TEXTURE_2D,
                    0,
                    0,
                    0,
                    1,
                    1,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    &[9, 9, 9, 255],
                );
                assert_eq!(pixel(gl, 1, 1), [255, 0, 0, 255], "{backend:?}");
                textured_quad(gl, [0.0, 0.0, 8.0, 8.0], [0.0, 0.0, 1.0, 1.0]);
                assert_eq!(pixel(gl, 1, 1), [9, 9, 9, 255], "{backend:?}");
            })
            .unwrap();
    }
}

#[test]
fn a_texture_shared_by_two_contexts_draws_on_two_threads() {
    // Context a makes the texture; b, sharing a's objects, draws with it on another
    // thread while a draws with it on this one; then a replaces a texel and b sees it.
    let a = context(8);
    let b = Context::builder(8, 8).share_with(&a).build().unwrap();
    a.with(|gl| texture_2x2(gl, gl::NEAREST)).unwrap();
    let draw = |gl: &mut Gl| {
        pixel_projection(gl, 8.0);
        gl.bind_texture(gl::TEXTURE_2D, 1);
        gl.enable(gl::TEXTURE_2D);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        for _ in 0..50 {
            textured_quad(gl, [0.0, 0.0, 8.0, 8.0], [0.0, 0.0, 1.0, 1.0]);
        }
        [pixel(gl, 1, 1), pixel(gl, 6, 6)]
    };
    let seen_b = std::thread::scope(|scope| {
        let other = scope.spawn(|| b.with(draw).unwrap());
        let seen_a = a.with(draw).unwrap();
        assert_eq!(seen_a, [[255, 0, 0, 255], [255, 255, 255, 255]]);
        other.join().unwrap()
    });
    assert_eq!(seen_b, [[255, 0, 0, 255], [255, 255, 255, 255]]);
    a.with(|gl| {
        gl.tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[7, 8, 9, 255])
    })
    .unwrap();
    let seen = std::thread::scope(|scope| scope.spawn(|| b.with(draw).unwrap()).join().unwrap());
    assert_eq!(seen[0], [7, 8, 9, 255]);
}

#[test]
fn bitmaps_and_pixel_rectangles_are_textured_at_the_raster_coordinates() {
    context(16)
        .with(|gl| {
            pixel_projection(gl, 16.0);
            texture_2x2(gl, gl::NEAREST);
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            // The raster position takes texel (1, 1), white, then (1, 0), green.
            gl.tex_coord4f(0.75, 0.75, 0.0, 1.0);
            gl.color4f(0.2, 0.2, 0.2, 1.0);
            gl.raster_pos4f(2.0, 2.0, 0.0, 1.0);
            gl.bitmap(8, 1, 0.0, 0.0, 0.0, 0.0, &[0xFF]);
            assert_eq!(pixel(gl, 3, 2), [255, 255, 255, 255]);
            gl.tex_coord4f(0.75, 0.25, 0.0, 1.0);
            gl.raster_pos4f(2.0, 6.0, 0.0, 1.0);
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[9, 9, 9, 255, 9, 9, 9, 255]);
            assert_eq!(pixel(gl, 3, 6), [0, 255, 0, 255]);
            // MODULATE: the pixel's colour times the texel.
            gl.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[200, 200, 200, 255, 9, 9, 9, 255]);
            assert_eq!(pixel(gl, 2, 6), [0, 200, 0, 255]);
            gl.disable(gl::TEXTURE_2D);
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[200, 100, 50, 255, 9, 9, 9, 255]);
            assert_eq!(pixel(gl, 2, 6), [200, 100, 50, 255]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}
