//! The binned rasterizer back end against the immediate reference (DESIGN.md,
//! principle 7): the same calls give bit-identical colour, depth and stencil buffers at
//! any number of shading threads, whatever crosses tile edges, in a framebuffer whose
//! size is not a multiple of the tile size; and every flush point shows the queued
//! drawing.

use minigl::gl;
use minigl::{Context, Gl, RasterBackend};

const W: usize = 203;
const H: usize = 141;

fn context(backend: RasterBackend, threads: usize) -> Context {
    Context::builder(W, H)
        .depth_stencil(24, 8)
        .double_buffered(true)
        .raster_backend(backend)
        .render_threads(threads)
        .build()
        .unwrap()
}

fn pixel_ortho(gl: &mut Gl) {
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
}

/// A deterministic pseudo-random sequence in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

/// Everything the back ends must agree on: large and small triangles with blending and
/// depth (order matters), a mesh in one huge batch (more vertices than the binned back
/// end queues, so it flushes mid-draw), stippled and wide lines, line loops, points of
/// every size, polygon modes and offset, polygon stipple, two-sided stencil, scissor,
/// clears and a bitmap between draws, both colour buffers.
fn scene(gl: &mut Gl) {
    let mut r = Lcg(7);
    pixel_ortho(gl);
    gl.clear_color(0.1, 0.2, 0.3, 1.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    gl.enable(gl::DEPTH_TEST);
    gl.enable(gl::BLEND);
    gl.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    gl.enable(gl::STENCIL_TEST);
    gl.stencil_func(gl::ALWAYS, 0, 0xFF);
    gl.stencil_op_separate(gl::FRONT, gl::KEEP, gl::KEEP, gl::INCR_WRAP);
    gl.stencil_op_separate(gl::BACK, gl::KEEP, gl::KEEP, gl::DECR_WRAP);
    gl.depth_func(gl::LEQUAL);

    // Large overlapping triangles, both windings, across many tiles.
    gl.begin(gl::TRIANGLES);
    for _ in 0..40 {
        for _ in 0..3 {
            gl.color4f(r.next(), r.next(), r.next(), 0.3 + 0.7 * r.next());
            gl.vertex4f(r.next() * 260.0 - 30.0, r.next() * 200.0 - 30.0, r.next() * 2.0 - 1.0, 1.0);
        }
    }
    gl.end();

    // A fine mesh in one batch: 120 × 100 quads as triangle strips of a single
    // GL_TRIANGLES batch, 72 000 vertices.
    gl.begin(gl::TRIANGLES);
    let (nx, ny) = (120, 100);
    for j in 0..ny {
        for i in 0..nx {
            let (x0, y0) = (10.0 + i as f32 * 1.5, 5.0 + j as f32 * 1.3);
            let (x1, y1) = (x0 + 1.5, y0 + 1.3);
            gl.color4f(i as f32 / nx as f32, j as f32 / ny as f32, 0.5, 0.25);
            for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)] {
                gl.vertex4f(x, y, 0.2, 1.0);
            }
        }
    }
    gl.end();

    // Lines: stippled, wide, loops and strips across tile edges, flat shaded.
    gl.shade_model(gl::FLAT);
    gl.enable(gl::LINE_STIPPLE);
    gl.line_stipple(3, 0xA5F1);
    for width in [1.0, 3.0, 6.0] {
        gl.line_width(width);
        gl.begin(gl::LINE_STRIP);
        for _ in 0..12 {
            gl.color4f(r.next(), r.next(), r.next(), 1.0);
            gl.vertex4f(r.next() * W as f32, r.next() * H as f32, 0.0, 1.0);
        }
        gl.end();
    }
    gl.disable(gl::LINE_STIPPLE);
    gl.begin(gl::LINE_LOOP);
    for k in 0..9 {
        let a = k as f32 * 0.7;
        gl.color4f(1.0, 0.5, 0.0, 0.8);
        gl.vertex4f(100.0 + 90.0 * a.cos(), 70.0 + 60.0 * a.sin(), 0.0, 1.0);
    }
    gl.end();
    gl.shade_model(gl::SMOOTH);

    // Points of every size, some on tile edges (x, y = 64, 128).
    for size in [1.0, 2.0, 5.0, 10.0, 17.0] {
        gl.point_size(size);
        gl.begin(gl::POINTS);
        for p in [(64.0, 64.0), (128.3, 63.7), (200.5, 139.5), (r.next() * 200.0, r.next() * 140.0)] {
            gl.color4f(r.next(), 1.0, r.next(), 0.7);
            gl.vertex4f(p.0, p.1, 0.0, 1.0);
        }
        gl.end();
    }

    // A clear in between: the queued drawing lands first.
    gl.enable(gl::SCISSOR_TEST);
    gl.scissor(50, 30, 70, 50);
    gl.clear(gl::COLOR_BUFFER_BIT);

    // Polygon modes, offset and stipple, under the scissor box.
    gl.scissor(20, 10, 170, 120);
    gl.polygon_mode(gl::FRONT, gl::LINE);
    gl.polygon_mode(gl::BACK, gl::POINT);
    gl.enable(gl::POLYGON_OFFSET_LINE);
    gl.polygon_offset(1.0, 2.0);
    gl.begin(gl::QUADS);
    for _ in 0..10 {
        let (x, y) = (r.next() * 180.0, r.next() * 120.0);
        gl.color4f(r.next(), r.next(), r.next(), 1.0);
        let s = if r.next() < 0.5 { 30.0 } else { -30.0 };
        for (dx, dy) in [(0.0, 0.0), (s, 0.0), (s, 30.0), (0.0, 30.0)] {
            gl.vertex4f(x + dx, y + dy, 0.0, 1.0);
        }
    }
    gl.end();
    gl.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
    gl.enable(gl::POLYGON_STIPPLE);
    let pattern: Vec<u8> = (0..128).map(|i| (i * 37 % 251) as u8).collect();
    unsafe { gl.polygon_stipple_raw(pattern.as_ptr()) };
    gl.begin(gl::POLYGON);
    for k in 0..7 {
        let a = k as f32 * std::f32::consts::TAU / 7.0;
        gl.color4f(0.9, 0.9, 0.2, 0.6);
        gl.vertex4f(100.0 + 80.0 * a.cos(), 70.0 + 65.0 * a.sin(), 0.0, 1.0);
    }
    gl.end();
    gl.disable(gl::POLYGON_STIPPLE);
    gl.disable(gl::SCISSOR_TEST);

    // A bitmap between draws, then drawing into the front buffer too.
    gl.raster_pos4f(30.5, 40.5, 0.0, 1.0);
    let glyph = [0xFFu8, 0x81, 0xBD, 0xA5, 0xA5, 0xBD, 0x81, 0xFF];
    unsafe { gl.bitmap_raw(8, 8, 0.0, 0.0, 9.0, 0.0, glyph.as_ptr()) };
    gl.draw_buffer(gl::FRONT_AND_BACK);
    gl.begin(gl::TRIANGLE_FAN);
    gl.color4f(1.0, 0.0, 1.0, 0.5);
    gl.vertex4f(150.0, 20.0, -0.5, 1.0);
    gl.vertex4f(202.0, 20.0, -0.5, 1.0);
    gl.vertex4f(202.0, 140.0, -0.5, 1.0);
    gl.vertex4f(120.0, 140.0, -0.5, 1.0);
    gl.end();
    assert_eq!(gl.get_error(), gl::NO_ERROR);
}

type Buffers = (Vec<[u8; 4]>, Vec<[u8; 4]>, Vec<u32>, Vec<u8>);

fn render(backend: RasterBackend, threads: usize) -> Buffers {
    context(backend, threads)
        .with(|gl| {
            scene(gl);
            let fb = gl.framebuffer();
            (
                fb.front.to_vec(),
                fb.back.clone().unwrap(),
                fb.depth_stencil.as_ref().unwrap().depths().clone(),
                fb.depth_stencil.as_ref().unwrap().stencils(),
            )
        })
        .unwrap()
}

#[test]
fn binned_output_is_bit_identical_to_immediate_at_any_thread_count() {
    let immediate = render(RasterBackend::Immediate, 1);
    // The scene drew something everywhere it should: not a trivially equal pair.
    let background = [26, 51, 77, 255];
    assert!(immediate.1.iter().filter(|&&p| p != background).count() > W * H / 2);
    let differing = |a: &[[u8; 4]], b: &[[u8; 4]]| a.iter().zip(b).filter(|(p, q)| p != q).count();
    for threads in [1, 2, 3, 5] {
        let binned = render(RasterBackend::Binned, threads);
        assert_eq!(differing(&binned.0, &immediate.0), 0, "front buffers differ, {threads} threads");
        assert_eq!(differing(&binned.1, &immediate.1), 0, "back buffers differ, {threads} threads");
        assert!(binned.2 == immediate.2, "depth buffers differ, {threads} threads");
        assert!(binned.3 == immediate.3, "stencil buffers differ, {threads} threads");
    }
}

#[test]
fn every_flush_point_shows_queued_drawing() {
    let ctx = context(RasterBackend::Binned, 2);
    let read = |gl: &mut Gl| {
        let mut px = [0u8; 4];
        unsafe { gl.read_pixels_raw(100, 70, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
        px
    };
    let quad = |gl: &mut Gl, c: [f32; 3]| {
        gl.color4f(c[0], c[1], c[2], 1.0);
        gl.rectf(0.0, 0.0, W as f32, H as f32);
    };
    ctx.with(|gl| {
        pixel_ortho(gl);
        gl.read_buffer(gl::BACK);
        quad(gl, [1.0, 0.0, 0.0]);
        assert_eq!(read(gl), [255, 0, 0, 255], "glReadPixels");
        quad(gl, [0.0, 1.0, 0.0]);
        // glCopyPixels reads the queued drawing.
        gl.raster_pos4f(0.0, 0.0, 0.0, 1.0);
        gl.color4f(0.0, 0.0, 0.0, 1.0);
        gl.copy_pixels(100, 70, 1, 1, gl::COLOR);
        assert_eq!(read(gl), [0, 255, 0, 255], "glCopyPixels");
        quad(gl, [0.0, 0.0, 1.0]);
        gl.swap_buffers();
        gl.read_buffer(gl::FRONT);
        assert_eq!(read(gl), [0, 0, 255, 255], "swap");
        gl.draw_buffer(gl::FRONT);
        quad(gl, [1.0, 1.0, 0.0]);
        gl.flush();
        assert_eq!(gl.framebuffer().front[70 * W + 100], [255, 255, 0, 255], "glFlush");
        quad(gl, [0.0, 1.0, 1.0]);
        assert_eq!(gl.framebuffer().front[70 * W + 100], [0, 255, 255, 255], "framebuffer()");
    })
    .unwrap();
    // Releasing the context and the Rust image readers are flush points too.
    ctx.with(|gl| {
        gl.draw_buffer(gl::FRONT);
        quad(gl, [1.0, 0.0, 1.0]);
    })
    .unwrap();
    let image = ctx.color_image(minigl::ColorBufferId::Front).unwrap().unwrap();
    assert_eq!(image.get_pixel(100, (H - 1 - 70) as u32).0, [255, 0, 255, 255]);
}
