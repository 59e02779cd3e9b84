//! Rendering into caller memory (OSMesa's model, DESIGN.md principle 9): an RGBA or
//! BGRA buffer of the framebuffer's size, in either row order and with any row length,
//! *is* the front colour buffer while it is attached — its own contents are the
//! framebuffer's, drawing reaches it with no copy — and once detached it is never
//! touched again. Other formats are converted into the buffer at flush points.

use minigl::{Context, ExternalBuffer, ExternalFormat, RasterBackend, gl};

const W: usize = 16;
const H: usize = 8;

fn attach(ctx: &Context, memory: &mut [u8], format: ExternalFormat, row_length: usize, y_up: bool) {
    assert!(memory.len() >= row_length * H * format.bytes_per_pixel());
    // SAFETY: `memory` outlives the attachment: every test detaches before it drops.
    let buffer = unsafe { ExternalBuffer::new(memory.as_mut_ptr(), format, W, H, row_length, y_up) };
    ctx.set_external_buffer(Some(buffer)).unwrap();
}

fn pixel(memory: &[u8], x: usize, y: usize) -> [u8; 4] {
    memory[(y * W + x) * 4..][..4].try_into().unwrap()
}

#[test]
fn an_rgba_buffer_is_the_colour_buffer_itself() {
    let ctx = Context::builder(W, H).depth_stencil(24, 8).build().unwrap();
    let mut memory = vec![0xAB; W * H * 4];
    attach(&ctx, &mut memory, ExternalFormat::Rgba, W, true);
    ctx.with(|gl| {
        assert!(gl.framebuffer().front_is_attached());
        // The caller's contents are the framebuffer's: a read sees them.
        let mut read = [0u8; 4];
        gl.read_pixels(3, 2, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut read);
        assert_eq!(read, [0xAB; 4]);
        // A scissored clear and a triangle reach the buffer; the rest keeps its bytes
        // (a private framebuffer copied out at flush would have zeroed them).
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(0, 0, 4, 4);
        gl.clear_color(1.0, 0.0, 0.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.disable(gl::SCISSOR_TEST);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.begin(gl::TRIANGLES);
        gl.vertex4f(0.0, -1.0, 0.0, 1.0);
        gl.vertex4f(1.0, -1.0, 0.0, 1.0);
        gl.vertex4f(1.0, 1.0, 0.0, 1.0);
        gl.end();
        gl.finish();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
    .unwrap();
    assert_eq!(pixel(&memory, 1, 1), [255, 0, 0, 255]);
    assert_eq!(pixel(&memory, 15, 0), [0, 255, 0, 255]);
    assert_eq!(pixel(&memory, 2, 7), [0xAB; 4]);
    assert_eq!(pixel(&memory, 6, 6), [0xAB; 4]);

    // Detached: whatever is drawn next stays in the context's own memory.
    ctx.set_external_buffer(None).unwrap();
    let before = memory.clone();
    ctx.with(|gl| {
        assert!(!gl.framebuffer().front_is_attached());
        gl.clear_color(0.0, 0.0, 1.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.finish();
        assert_eq!(gl.framebuffer().front[0], [0, 0, 255, 255]);
    })
    .unwrap();
    assert_eq!(memory, before, "a detached buffer was written");
}

#[test]
fn formats_the_pipeline_cannot_write_are_converted_at_flush_points() {
    let ctx = Context::builder(W, H).build().unwrap();
    // ARGB and RGB bytes, and 5-6-5 words, each with a padded row and either row order.
    let layouts = [
        (ExternalFormat::Argb, W, true),
        (ExternalFormat::Rgb, W + 3, false),
        (ExternalFormat::Rgb565, W, true),
    ];
    for (format, row_length, y_up) in layouts {
        let bpp = format.bytes_per_pixel();
        let mut memory = vec![0u8; row_length * H * 4];
        attach(&ctx, &mut memory, format, row_length, y_up);
        ctx.with(|gl| {
            assert!(!gl.framebuffer().front_is_attached(), "{format:?} {row_length} {y_up}");
            gl.enable(gl::SCISSOR_TEST);
            gl.scissor(0, 0, W as i32, 1);
            gl.clear_color(1.0, 0.5, 0.0, 1.0);
            gl.clear(gl::COLOR_BUFFER_BIT);
            gl.disable(gl::SCISSOR_TEST);
            gl.flush();
        })
        .unwrap();
        ctx.set_external_buffer(None).unwrap();
        let bottom_row = if y_up { 0 } else { H - 1 };
        let at = bottom_row * row_length * bpp;
        let expected: &[u8] = match format {
            ExternalFormat::Argb => &[255, 255, 128, 0],
            ExternalFormat::Rgb => &[255, 128, 0],
            _ => &((31u16 << 11) | (32 << 5)).to_ne_bytes(),
        };
        assert_eq!(&memory[at..at + bpp], expected, "{format:?} {row_length} {y_up}");
    }
}

// ---- Direct rendering in every layout the pipeline writes --------------------------

/// A window whose size is no multiple of the 8×8 blocks or the tiles, so edge blocks,
/// partial bands and full blocks all occur.
const SW: usize = 150;
const SH: usize = 101;

/// Draws with a bit of everything that writes or reads colour — scissored and masked
/// clears, the fast loops (smooth, flat, blended, additive, fogged), the general loop
/// (alpha test, stencil), lines and points, glDrawPixels, glBitmap, glCopyPixels,
/// glAccum — and returns what glReadPixels saw along the way (RGBA and BGRA).
fn busy_scene(gl: &mut minigl::Gl) -> Vec<u8> {
    let mut reads = Vec::new();
    let mut read = |gl: &mut minigl::Gl, format| {
        let mut out = vec![0u8; 40 * 30 * 4];
        gl.read_pixels(17, 13, 40, 30, format, gl::UNSIGNED_BYTE, &mut out);
        reads.extend_from_slice(&out);
    };
    gl.clear_color(0.1, 0.2, 0.3, 0.4);
    gl.clear_accum(0.0, 0.0, 0.0, 0.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT);
    gl.enable(gl::SCISSOR_TEST);
    gl.scissor(5, 7, 61, 43);
    gl.color_mask(0, 1, 1, 1);
    gl.clear_color(0.9, 0.8, 0.7, 1.0);
    gl.clear(gl::COLOR_BUFFER_BIT);
    gl.color_mask(1, 1, 1, 1);
    gl.disable(gl::SCISSOR_TEST);
    gl.enable(gl::DEPTH_TEST);
    let triangle = |gl: &mut minigl::Gl, c: [[f32; 4]; 3], v: [[f32; 4]; 3]| {
        gl.begin(gl::TRIANGLES);
        for k in 0..3 {
            gl.color4f(c[k][0], c[k][1], c[k][2], c[k][3]);
            gl.vertex4f(v[k][0], v[k][1], v[k][2], v[k][3]);
        }
        gl.end();
    };
    let (red, green, blue) = ([1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.6], [0.0, 0.2, 1.0, 0.3]);
    // Smooth, perspective (unequal w), depth-tested: the fast loop.
    triangle(gl, [red, green, blue], [[-0.9, -0.9, 0.2, 1.0], [1.8, -0.7, 0.0, 2.0], [0.1, 0.95, -0.3, 1.0]]);
    gl.shade_model(gl::FLAT);
    gl.color_mask(0, 1, 1, 1);
    triangle(gl, [blue, red, green], [[-1.0, 0.9, 0.5, 1.0], [0.7, 0.2, -0.5, 1.0], [-0.2, -0.4, 0.9, 1.0]]);
    gl.shade_model(gl::SMOOTH);
    gl.color_mask(1, 1, 1, 1);
    gl.enable(gl::BLEND);
    gl.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    triangle(
        gl,
        [green, blue, red],
        [[-0.3, -1.0, -0.9, 1.0], [1.0, -0.2, -0.9, 1.0], [0.4, 1.0, -0.9, 1.0]],
    );
    read(gl, gl::RGBA);
    gl.blend_func(gl::ONE, gl::ONE);
    triangle(
        gl,
        [blue, blue, green],
        [[-1.0, -1.0, -1.0, 1.0], [0.0, -1.0, -1.0, 1.0], [-1.0, 0.0, -1.0, 1.0]],
    );
    // Constant-colour blending, alpha test and stencil: the general loop.
    gl.blend_func(gl::CONSTANT_COLOR, gl::ONE_MINUS_SRC_COLOR);
    gl.blend_color(0.2, 0.9, 0.4, 1.0);
    gl.enable(gl::ALPHA_TEST);
    gl.alpha_func(gl::GREATER, 0.35);
    gl.enable(gl::STENCIL_TEST);
    gl.stencil_func(gl::ALWAYS, 1, 0xFF);
    gl.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
    triangle(
        gl,
        [red, green, blue],
        [[-0.6, -0.8, -1.0, 1.0], [0.9, 0.9, -1.0, 1.0], [-0.9, 0.5, -1.0, 1.0]],
    );
    gl.disable(gl::ALPHA_TEST);
    gl.disable(gl::BLEND);
    gl.stencil_func(gl::EQUAL, 1, 0xFF);
    gl.disable(gl::DEPTH_TEST);
    gl.enable(gl::FOG);
    gl.fogi(gl::FOG_MODE, gl::LINEAR as i32);
    triangle(gl, [green, green, red], [[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.5, 1.0], [1.0, 1.0, 1.0, 1.0]]);
    gl.disable(gl::FOG);
    gl.disable(gl::STENCIL_TEST);
    // Lines and points, one fragment at a time.
    gl.line_width(3.0);
    gl.begin(gl::LINE_STRIP);
    for (i, c) in [red, green, blue, red].iter().enumerate() {
        gl.color4f(c[0], c[1], c[2], c[3]);
        gl.vertex4f(-0.95 + 0.6 * i as f32, 0.8 - 0.5 * (i % 2) as f32, 0.0, 1.0);
    }
    gl.end();
    gl.point_size(5.0);
    gl.begin(gl::POINTS);
    gl.color4f(1.0, 1.0, 0.0, 1.0);
    gl.vertex4f(0.5, -0.5, 0.0, 1.0);
    gl.vertex4f(-0.98, -0.98, 0.0, 1.0);
    gl.end();
    read(gl, gl::BGRA);
    // Pixel rectangles: drawn, bitmapped, copied.
    gl.window_pos3f(120.0, 80.0, 0.0);
    let pixels: Vec<u8> = (0..20 * 15 * 4).map(|i| (i * 7 % 251) as u8).collect();
    gl.draw_pixels(20, 15, gl::RGBA, gl::UNSIGNED_BYTE, &pixels);
    gl.color4f(0.0, 1.0, 1.0, 1.0);
    gl.window_pos3f(3.0, 90.0, 0.0);
    gl.bitmap(
        16,
        4,
        0.0,
        0.0,
        0.0,
        0.0,
        &[0xF0, 0x0F, 0, 0, 0xAA, 0x55, 0, 0, 0xFF, 0x00, 0, 0, 0x3C, 0xC3, 0, 0],
    );
    gl.window_pos3f(90.0, 3.0, 0.0);
    gl.copy_pixels(10, 60, 45, 33, gl::COLOR);
    // Accumulation: load, scaled add of the colour, back through a colour mask.
    gl.accum(gl::LOAD, 0.5);
    gl.color_mask(1, 1, 0, 1);
    gl.accum(gl::RETURN, 1.5);
    gl.color_mask(1, 1, 1, 1);
    gl.finish();
    read(gl, gl::RGBA);
    assert_eq!(gl.get_error(), gl::NO_ERROR);
    reads
}

/// `busy_scene` on a context with its own colour buffer: its image (top row first,
/// R, G, B, A) and its reads.
fn reference(backend: RasterBackend, threads: usize) -> (Vec<u8>, Vec<u8>) {
    let ctx = Context::builder(SW, SH)
        .depth_stencil(24, 8)
        .accum_bits(16)
        .raster_backend(backend)
        .render_threads(threads)
        .build()
        .unwrap();
    let reads = ctx.with(busy_scene).unwrap();
    (ctx.read_image().unwrap().into_raw(), reads)
}

#[test]
fn every_direct_layout_renders_what_the_own_buffer_would() {
    const SENTINEL: u8 = 0x5A;
    for (backend, threads) in
        [(RasterBackend::Immediate, 1), (RasterBackend::Binned, 1), (RasterBackend::Binned, 3)]
    {
        let (expected_image, expected_reads) = reference(backend, threads);
        for format in [ExternalFormat::Rgba, ExternalFormat::Bgra] {
            for y_up in [true, false] {
                for row_length in [SW, SW + 5] {
                    let what = format!("{backend:?} ×{threads} {format:?} y_up {y_up} row {row_length}");
                    let ctx = Context::builder(SW, SH)
                        .depth_stencil(24, 8)
                        .accum_bits(16)
                        .raster_backend(backend)
                        .render_threads(threads)
                        .build()
                        .unwrap();
                    let mut memory = vec![SENTINEL; row_length * SH * 4];
                    // SAFETY: `memory` outlives the attachment: detached below.
                    let buffer =
                        unsafe { ExternalBuffer::new(memory.as_mut_ptr(), format, SW, SH, row_length, y_up) };
                    ctx.set_external_buffer(Some(buffer)).unwrap();
                    let reads = ctx
                        .with(|gl| {
                            assert!(gl.framebuffer().front_is_attached(), "{what}");
                            busy_scene(gl)
                        })
                        .unwrap();
                    assert!(reads == expected_reads, "{what}: glReadPixels differs");
                    assert!(ctx.read_image().unwrap().into_raw() == expected_image, "{what}: image differs");
                    ctx.set_external_buffer(None).unwrap();
                    // The caller's memory, in its layout, holds the same image, and the
                    // padding past each row's end was never touched.
                    let mut image = Vec::with_capacity(SW * SH * 4);
                    for top_row in 0..SH {
                        let row = if y_up { SH - 1 - top_row } else { top_row };
                        let bytes = &memory[row * row_length * 4..][..row_length * 4];
                        for p in bytes[..SW * 4].chunks_exact(4) {
                            let rgba = if format == ExternalFormat::Bgra {
                                [p[2], p[1], p[0], p[3]]
                            } else {
                                [p[0], p[1], p[2], p[3]]
                            };
                            image.extend_from_slice(&rgba);
                        }
                        assert!(bytes[SW * 4..].iter().all(|&b| b == SENTINEL), "{what}: padding written");
                    }
                    assert!(image == expected_image, "{what}: caller memory differs");
                }
            }
        }
    }
}

#[test]
fn rebinding_in_another_layout_keeps_the_image() {
    // OSMesaPixelStore on a bound buffer: the same memory, now top-down with padding.
    let mut memory = vec![0u8; (W + 2) * H * 4];
    let ctx = Context::builder(W, H).build().unwrap();
    attach(&ctx, &mut memory, ExternalFormat::Bgra, W, true);
    ctx.with(|gl| {
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(0, 0, W as i32, 1);
        gl.clear_color(1.0, 0.5, 0.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.finish();
    })
    .unwrap();
    assert_eq!(pixel(&memory, 0, 0), [0, 128, 255, 255]);
    attach(&ctx, &mut memory, ExternalFormat::Bgra, W + 2, false);
    ctx.with(|gl| assert!(gl.framebuffer().front_is_attached())).unwrap();
    // The bottom row is now the last row in memory.
    let at = (H - 1) * (W + 2) * 4;
    assert_eq!(&memory[at..at + 4], &[0, 128, 255, 255]);
    ctx.set_external_buffer(None).unwrap();
}
