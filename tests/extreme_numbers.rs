//! Extreme numbers (issue 16): NaN and ±∞ vertex coordinates, colours, normals,
//! matrices, depth ranges and fog parameters; degenerate and huge primitives (±1e30,
//! ±1e38, w tiny, zero or negative) through every primitive mode; huge point sizes and
//! line widths. GL leaves such pixels undefined (GL 2.1 §2.1.1: non-finite inputs give
//! unspecified results but must not interrupt the GL), so each case checks only that
//! it finishes quickly without a panic (the test profile has overflow checks on), that
//! nothing lands outside the framebuffer (minigl's buffers are exactly its size, so an
//! out-of-bounds write would panic), and that the context is still usable: a clear, a
//! plain quad and a readback give the expected pixels afterwards.
//!
//! The regression cases of the bugs these tests found sit at the end.

use minigl::gl;
use minigl::{Context, Gl};
use std::time::{Duration, Instant};

const W: usize = 32;
const H: usize = 24;

const MODES: [u32; 10] = [
    gl::POINTS,
    gl::LINES,
    gl::LINE_LOOP,
    gl::LINE_STRIP,
    gl::TRIANGLES,
    gl::TRIANGLE_STRIP,
    gl::TRIANGLE_FAN,
    gl::QUADS,
    gl::QUAD_STRIP,
    gl::POLYGON,
];

const NASTY: [f32; 12] = [
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    1e30,
    -1e30,
    1e38,
    -1e38,
    f32::MAX,
    f32::MIN,
    1e-38,
    -1e-38,
    0.0,
];

fn context() -> Context {
    Context::builder(W, H).depth_stencil(24, 8).double_buffered(true).build().unwrap()
}

fn pixel(gl: &mut Gl, x: i32, y: i32) -> [u8; 4] {
    let mut p = [0u8; 4];
    gl.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut p);
    p
}

/// Resets what the cases change, clears to black, draws a green quad over the middle
/// and checks the pixels: the context survived whatever came before.
fn assert_usable(gl: &mut Gl, case: &str) {
    assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}: an error was left");
    gl.push_attrib(gl::ALL_ATTRIB_BITS);
    for cap in [gl::DEPTH_TEST, gl::LIGHTING, gl::FOG, gl::CULL_FACE, gl::BLEND, gl::SCISSOR_TEST] {
        gl.disable(cap);
    }
    gl.viewport(0, 0, W as i32, H as i32);
    gl.matrix_mode(gl::PROJECTION);
    gl.push_matrix();
    gl.load_identity();
    gl.matrix_mode(gl::MODELVIEW);
    gl.push_matrix();
    gl.load_identity();
    gl.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.color4f(0.0, 1.0, 0.0, 1.0);
    gl.rectf(-0.5, -0.5, 0.5, 0.5);
    assert_eq!(pixel(gl, 16, 12), [0, 255, 0, 255], "{case}: the quad after it");
    assert_eq!(pixel(gl, 1, 1), [0, 0, 0, 255], "{case}: the clear after it");
    gl.pop_matrix();
    gl.matrix_mode(gl::PROJECTION);
    gl.pop_matrix();
    gl.matrix_mode(gl::MODELVIEW);
    gl.pop_attrib();
    assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}: the check itself");
}

/// Runs `draw` and checks it was quick (well under a second even on a slow machine:
/// an endless loop or a per-pixel walk of a 1e30-pixel line would not be).
fn timed(case: &str, draw: impl FnOnce()) {
    let start = Instant::now();
    draw();
    assert!(start.elapsed() < Duration::from_secs(5), "{case} took {:?}", start.elapsed());
}

fn draw_mode(gl: &mut Gl, mode: u32, verts: &[[f32; 4]]) {
    gl.begin(mode);
    for v in verts {
        gl.vertex4f(v[0], v[1], v[2], v[3]);
    }
    gl.end();
    gl.finish();
}

#[test]
fn non_finite_and_huge_vertices_in_every_mode() {
    context()
        .with(|gl| {
            for mode in MODES {
                for (i, &n) in NASTY.iter().enumerate() {
                    let sets: [Vec<[f32; 4]>; 4] = [
                        // One bad coordinate among ordinary ones.
                        vec![
                            [n, 0.0, 0.0, 1.0],
                            [0.5, -0.5, 0.0, 1.0],
                            [0.5, 0.5, 0.0, 1.0],
                            [-0.5, 0.5, 0.0, 1.0],
                        ],
                        // All coordinates bad.
                        vec![[n, n, n, 1.0], [-n, n, 0.0, 1.0], [n, -n, n, 1.0], [-n, -n, -n, 1.0]],
                        // Bad w: the value itself, tiny, zero, negative.
                        vec![
                            [0.0, 0.0, 0.0, n],
                            [0.5, 0.0, 0.0, 1e-30],
                            [0.5, 0.5, 0.0, 0.0],
                            [0.0, 0.5, 0.0, -1.0],
                        ],
                        // A huge triangle with one corner on screen.
                        vec![[0.0, 0.0, 0.0, 1.0], [n, 1.0, 0.0, 1.0], [1.0, n, 0.0, 1.0], [n, n, 0.0, 1.0]],
                    ];
                    for (s, verts) in sets.iter().enumerate() {
                        let case = format!("mode {mode:#x}, value {i} ({n}), set {s}");
                        timed(&case, || draw_mode(gl, mode, verts));
                        assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}");
                    }
                }
                assert_usable(gl, &format!("mode {mode:#x}"));
            }
        })
        .unwrap();
}

#[test]
fn non_finite_colours_normals_and_lighting() {
    context()
        .with(|gl| {
            gl.enable(gl::LIGHTING);
            gl.enable(gl::LIGHT0);
            gl.enable(gl::NORMALIZE);
            gl.enable(gl::COLOR_MATERIAL);
            for &n in &NASTY {
                let case = format!("value {n}");
                gl.lightfv(gl::LIGHT0, gl::POSITION, &[n, 1.0, n, 0.0]);
                gl.lightf(gl::LIGHT0, gl::SPOT_EXPONENT, 1.0);
                gl.light_modelfv(gl::LIGHT_MODEL_AMBIENT, &[n, n, 0.5, 1.0]);
                gl.get_error(); // values outside a parameter's range may be GL_INVALID_VALUE
                timed(&case, || {
                    gl.begin(gl::TRIANGLES);
                    gl.color4f(n, 0.5, -n, n);
                    gl.normal3f(n, -n, 0.0);
                    gl.vertex4f(-1.0, -1.0, 0.0, 1.0);
                    gl.secondary_color3f(n, n, n);
                    gl.normal3f(0.0, 0.0, n);
                    gl.vertex4f(1.0, -1.0, 0.0, 1.0);
                    gl.tex_coord4f(n, n, n, n);
                    gl.fog_coordf(n);
                    gl.vertex4f(0.0, 1.0, 0.0, 1.0);
                    gl.end();
                    gl.finish();
                });
                assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}");
            }
            gl.disable(gl::LIGHTING);
            gl.disable(gl::COLOR_MATERIAL);
            assert_usable(gl, "colours and normals");
        })
        .unwrap();
}

#[test]
fn non_finite_matrices_depth_ranges_and_fog() {
    context()
        .with(|gl| {
            gl.enable(gl::DEPTH_TEST);
            gl.enable(gl::FOG);
            for &n in &NASTY {
                let case = format!("value {n}");
                let mut m = [0.0f32; 16];
                m[0] = n;
                m[5] = 1.0;
                m[10] = n;
                m[15] = n;
                m[12] = n;
                gl.matrix_mode(gl::PROJECTION);
                gl.load_matrixf(&m);
                gl.matrix_mode(gl::MODELVIEW);
                gl.load_identity();
                gl.rotatef(n, n, 1.0, 0.0);
                gl.scalef(n, 1.0, n);
                gl.depth_range(n as f64, -(n as f64));
                let mut range = [0.0f32; 2];
                gl.get_floatv(gl::DEPTH_RANGE, &mut range);
                assert!(range.iter().all(|r| (0.0..=1.0).contains(r)), "{case}: depth range {range:?}");
                gl.fogi(gl::FOG_MODE, gl::LINEAR as i32);
                gl.fogf(gl::FOG_START, n);
                gl.fogf(gl::FOG_END, -n);
                gl.fogfv(gl::FOG_COLOR, &[n, n, n, n]);
                gl.fogf(gl::FOG_DENSITY, n);
                gl.clear_depth(n as f64);
                gl.clear_color(n, -n, n, n);
                gl.get_error(); // a negative density is GL_INVALID_VALUE
                timed(&case, || {
                    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                    for mode in [gl::TRIANGLES, gl::LINES, gl::POINTS] {
                        draw_mode(
                            gl,
                            mode,
                            &[[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.5, 1.0], [0.0, 1.0, -0.5, 1.0]],
                        );
                    }
                    gl.raster_pos4f(n, 0.0, 0.0, 1.0);
                    gl.window_pos3f(n, n, n);
                    gl.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[255; 16]);
                    gl.bitmap(8, 1, 0.0, 0.0, n, n, &[0xff]);
                    gl.bitmap(8, 1, 0.0, 0.0, 0.0, 0.0, &[0xff]);
                });
                assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}");
                gl.matrix_mode(gl::PROJECTION);
                gl.load_identity();
                gl.matrix_mode(gl::MODELVIEW);
                gl.load_identity();
                gl.depth_range(0.0, 1.0);
                gl.clear_depth(1.0);
                assert_usable(gl, &case);
            }
        })
        .unwrap();
}

#[test]
fn huge_point_sizes_and_line_widths_are_clamped_to_the_advertised_ranges() {
    context()
        .with(|gl| {
            let mut points = [0.0f32; 2];
            gl.get_floatv(gl::ALIASED_POINT_SIZE_RANGE, &mut points);
            let mut lines = [0.0f32; 2];
            gl.get_floatv(gl::ALIASED_LINE_WIDTH_RANGE, &mut lines);
            assert!(points[0] >= 1.0 && points[1] >= points[0], "{points:?}");
            assert!(lines[0] >= 1.0 && lines[1] >= lines[0], "{lines:?}");
            for size in [1e3, 1e9, 1e30, f32::MAX, f32::INFINITY, f32::NAN] {
                let case = format!("size {size}");
                gl.point_size(size);
                gl.line_width(size);
                gl.get_error(); // NaN is not > 0: GL_INVALID_VALUE, the size unchanged
                for smooth in [false, true] {
                    for cap in [gl::POINT_SMOOTH, gl::LINE_SMOOTH] {
                        if smooth { gl.enable(cap) } else { gl.disable(cap) }
                    }
                    gl.clear(gl::COLOR_BUFFER_BIT);
                    timed(&case, || {
                        draw_mode(gl, gl::POINTS, &[[0.0, 0.0, 0.0, 1.0], [1e30, 0.0, 0.0, 1.0]]);
                        draw_mode(gl, gl::LINES, &[[-1.0, 0.0, 0.0, 1.0], [1.0, 0.2, 0.0, 1.0]]);
                        draw_mode(
                            gl,
                            gl::LINE_LOOP,
                            &[[-1e30, -1e30, 0.0, 1.0], [1e30, 0.0, 0.0, 1.0], [0.0, 1e30, 0.0, 1.0]],
                        );
                    });
                    // A point as wide as the largest advertised size covers at most
                    // that many pixels across: the corner outside it stays clear.
                    if points[1] < 32.0 {
                        assert_eq!(pixel(gl, 0, 0)[0], 0, "{case}: the point is wider than advertised");
                    }
                }
                assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}");
            }
            gl.point_size(1.0);
            gl.line_width(1.0);
            gl.disable(gl::POINT_SMOOTH);
            gl.disable(gl::LINE_SMOOTH);
            assert_usable(gl, "point sizes and line widths");
        })
        .unwrap();
}

#[test]
fn polygon_modes_offsets_and_clip_planes_with_extreme_values() {
    context()
        .with(|gl| {
            gl.enable(gl::POLYGON_OFFSET_FILL);
            gl.enable(gl::POLYGON_OFFSET_LINE);
            gl.enable(gl::CLIP_PLANE0);
            for &n in &NASTY {
                let case = format!("value {n}");
                gl.polygon_offset(n, n);
                gl.clip_plane(gl::CLIP_PLANE0, &[n as f64, 1.0, 0.0, n as f64]);
                for pm in [gl::FILL, gl::LINE, gl::POINT] {
                    gl.polygon_mode(gl::FRONT_AND_BACK, pm);
                    timed(&case, || {
                        draw_mode(
                            gl,
                            gl::QUADS,
                            &[
                                [-1.0, -1.0, 0.0, 1.0],
                                [1.0, -1.0, 0.0, 1.0],
                                [n, n, 0.0, 1.0],
                                [-1.0, 1.0, n, 1.0],
                            ],
                        );
                        draw_mode(
                            gl,
                            gl::TRIANGLES,
                            &[[-1e30, -1e30, 0.0, 1.0], [1e30, -1e30, 0.0, 1.0], [0.0, 1e30, 0.0, 1e-30]],
                        );
                    });
                }
                assert_eq!(gl.get_error(), gl::NO_ERROR, "{case}");
            }
            gl.disable(gl::CLIP_PLANE0);
            gl.polygon_offset(0.0, 0.0);
            assert_usable(gl, "polygon modes");
        })
        .unwrap();
}

// ---- Regressions ---------------------------------------------------------------------

/// A viewport at the far end of the i32 range put window coordinates near 2^31, and
/// the triangle set-up's fixed-point area (an i64 product) overflowed.
#[test]
fn regression_viewport_origin_near_i32_max() {
    context()
        .with(|gl| {
            for (x, y) in [(i32::MAX, 0), (0, i32::MAX), (i32::MIN, i32::MIN), (i32::MAX, i32::MAX)] {
                gl.viewport(x, y, 16384, 16384);
                timed("viewport", || {
                    draw_mode(
                        gl,
                        gl::TRIANGLES,
                        &[[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]],
                    )
                });
                let mut v = [0; 4];
                gl.get_integerv(gl::VIEWPORT, &mut v);
                assert_eq!(&v[..2], &[x, y], "the viewport reads back as set");
            }
            assert_usable(gl, "viewport");
        })
        .unwrap();
}

/// Infinite window coordinates (a vertex at ±∞ clipped to NaN/∞) snapped to i64::MAX
/// and overflowed the same product.
#[test]
fn regression_infinite_window_coordinates() {
    context()
        .with(|gl| {
            draw_mode(
                gl,
                gl::TRIANGLES,
                &[[f32::INFINITY, 0.0, 0.0, 1.0], [0.0, f32::NAN, 0.0, 1.0], [0.5, 0.5, 0.0, 1.0]],
            );
            draw_mode(gl, gl::TRIANGLES, &[[f32::INFINITY, f32::NAN, 0.0, 1.0]; 3]);
            assert_usable(gl, "infinite window coordinates");
        })
        .unwrap();
}

/// glBitmap at a raster position moved to ±∞ floored to i64::MAX, and adding the
/// bitmap's column overflowed.
#[test]
fn regression_bitmap_at_an_infinite_raster_position() {
    context()
        .with(|gl| {
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.bitmap(0, 0, 0.0, 0.0, f32::INFINITY, f32::MAX, &[]);
            gl.bitmap(8, 2, 0.0, 0.0, 1.0, 1.0, &[0xff; 8]);
            gl.bitmap(8, 2, 0.0, 0.0, f32::NEG_INFINITY, f32::NEG_INFINITY, &[0xff; 8]);
            gl.bitmap(8, 2, 0.0, 0.0, 0.0, 0.0, &[0xff; 8]);
            assert_usable(gl, "bitmap");
        })
        .unwrap();
}

/// glDepthRange(NaN, …) stored NaN (f64::clamp passes NaN through), and the depth
/// range read back outside [0, 1].
#[test]
fn regression_depth_range_nan_reads_back_in_range() {
    context()
        .with(|gl| {
            gl.depth_range(f64::NAN, f64::NAN);
            let mut range = [1.0f64; 2];
            gl.get_doublev(gl::DEPTH_RANGE, &mut range);
            assert_eq!(range, [0.0, 0.0]);
            gl.depth_range(0.0, 1.0);
            assert_usable(gl, "depth range");
        })
        .unwrap();
}

/// glInterleavedArrays with a null client pointer set the derived arrays at addresses
/// 12, 24, … (null plus the format's offsets, as the spec's equivalent commands give,
/// and read back so), which a draw then read: a segfault. A client pointer in the first
/// page now counts as null, and the draw is GL_INVALID_OPERATION.
#[test]
fn regression_interleaved_arrays_with_a_null_pointer() {
    context()
        .with(|gl| {
            gl.interleaved_arrays(gl::C3F_V3F, 0, 0);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            // SAFETY: nothing is read: every enabled array is null.
            unsafe { gl.draw_arrays(gl::TRIANGLES, 0, 3) };
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            gl.disable_client_state(gl::VERTEX_ARRAY);
            gl.disable_client_state(gl::COLOR_ARRAY);
            assert_usable(gl, "interleaved arrays");
        })
        .unwrap();
}
