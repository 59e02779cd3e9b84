//! Selection and feedback through the Gl methods (GL 2.1 §5.2–§5.3): `glRenderMode`'s
//! return values, each feedback type's exact values for a known scene, the tokens of
//! points, lines (`GL_LINE_RESET_TOKEN` where the stipple counter resets), polygons
//! after clipping (whole), polygon mode and culling, flat shading, two-sided colours and
//! the texture matrix, pixel rectangles and `glPassThrough`; hit records with their
//! names and scaled depths; overflow; the errors, with the state unchanged after them;
//! and that the application's buffer is written only by `glRenderMode`.

use minigl::gl;
use minigl::{Context, Gl};

const SIZE: usize = 64;

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    let ctx = Context::builder(SIZE, SIZE).depth_stencil(24, 8).build().unwrap();
    ctx.with(|gl| {
        // Window coordinates = object x and y; window z = (1 − z) / 2.
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        gl.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.load_identity();
        f(gl)
    })
    .unwrap()
}

/// Runs `draw` in feedback mode of `kind`, returning glRenderMode's result and the
/// values written.
fn feedback(gl: &mut Gl, kind: u32, draw: impl FnOnce(&mut Gl)) -> (i32, Vec<f32>) {
    let mut buffer = vec![-1.0f32; 4096];
    // SAFETY: the buffer outlives the feedback mode, which ends below.
    unsafe { gl.feedback_buffer(buffer.len() as i32, kind, buffer.as_mut_ptr()) };
    assert_eq!(gl.render_mode(gl::FEEDBACK), 0);
    draw(gl);
    let n = gl.render_mode(gl::RENDER);
    buffer.truncate(n.max(0) as usize);
    assert_eq!(gl.get_error(), gl::NO_ERROR);
    (n, buffer)
}

/// Runs `draw` in selection mode, returning the hit count and the buffer's values.
fn select(gl: &mut Gl, draw: impl FnOnce(&mut Gl)) -> (i32, Vec<u32>) {
    let mut buffer = vec![0xDEAD_BEEFu32; 256];
    // SAFETY: the buffer outlives the selection mode, which ends below.
    unsafe { gl.select_buffer(buffer.len() as i32, buffer.as_mut_ptr()) };
    assert_eq!(gl.render_mode(gl::SELECT), 0);
    draw(gl);
    let n = gl.render_mode(gl::RENDER);
    (n, buffer)
}

fn token(t: u32) -> f32 {
    t as f32
}

fn point(gl: &mut Gl, x: f32, y: f32, z: f32) {
    gl.begin(gl::POINTS);
    gl.vertex4f(x, y, z, 1.0);
    gl.end();
}

fn draw(gl: &mut Gl, mode: u32, vertices: &[(f32, f32)]) {
    gl.begin(mode);
    for &(x, y) in vertices {
        gl.vertex4f(x, y, 0.0, 1.0);
    }
    gl.end();
}

fn coloured_point(gl: &mut Gl) {
    gl.color4f(1.0, 0.5, 0.25, 0.75);
    gl.tex_coord4f(0.25, 0.5, 0.75, 2.0);
    point(gl, 10.5, 20.25, 0.5);
}

#[test]
fn each_feedback_type_reports_its_values() {
    with_gl(|gl| {
        let p = token(gl::POINT_TOKEN);
        let cases: [(u32, Vec<f32>); 5] = [
            (gl::_2D, vec![p, 10.5, 20.25]),
            (gl::_3D, vec![p, 10.5, 20.25, 0.25]),
            (gl::_3D_COLOR, vec![p, 10.5, 20.25, 0.25, 1.0, 0.5, 0.25, 0.75]),
            (gl::_3D_COLOR_TEXTURE, vec![p, 10.5, 20.25, 0.25, 1.0, 0.5, 0.25, 0.75, 0.25, 0.5, 0.75, 2.0]),
            (
                gl::_4D_COLOR_TEXTURE,
                vec![p, 10.5, 20.25, 0.25, 1.0, 1.0, 0.5, 0.25, 0.75, 0.25, 0.5, 0.75, 2.0],
            ),
        ];
        for (kind, expected) in cases {
            let (n, values) = feedback(gl, kind, coloured_point);
            assert_eq!(n as usize, expected.len(), "type 0x{kind:X}");
            assert_eq!(values, expected, "type 0x{kind:X}");
        }
    })
}

#[test]
fn four_d_reports_the_clip_w() {
    with_gl(|gl| {
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        gl.matrix_mode(gl::MODELVIEW);
        let (_, v) = feedback(gl, gl::_4D_COLOR_TEXTURE, |gl| point(gl, 0.0, 0.0, -2.0));
        // Clip w is the eye distance 2; the point is at the centre of the window.
        assert_eq!(&v[..3], &[token(gl::POINT_TOKEN), 32.0, 32.0]);
        assert_eq!(v[4], 2.0);
        // z_ndc = (f + n)/(f − n) − 2fn/((f − n)·2) = 11/9 − 10/9.
        assert!((v[3] - (0.5 + 0.5 * (1.0 / 9.0))).abs() < 1e-6, "{}", v[3]);
    })
}

#[test]
fn lines_report_the_stipple_resets() {
    with_gl(|gl| {
        let (reset, line) = (token(gl::LINE_RESET_TOKEN), token(gl::LINE_TOKEN));
        let tokens = |v: &[f32]| v.chunks(5).map(|c| c[0]).collect::<Vec<_>>();
        // Independent segments: each resets the counter (§3.4.2).
        let (_, v) = feedback(gl, gl::_2D, |gl| {
            draw(gl, gl::LINES, &[(1.0, 1.0), (5.0, 1.0), (1.0, 3.0), (5.0, 3.0)])
        });
        assert_eq!(tokens(&v), [reset, reset]);
        // A strip and a loop: only their first segment.
        let (_, v) =
            feedback(gl, gl::_2D, |gl| draw(gl, gl::LINE_STRIP, &[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0)]));
        assert_eq!(v, [reset, 1.0, 1.0, 5.0, 1.0, line, 5.0, 1.0, 5.0, 5.0]);
        let (_, v) =
            feedback(gl, gl::_2D, |gl| draw(gl, gl::LINE_LOOP, &[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0)]));
        assert_eq!(tokens(&v), [reset, line, line]);
        assert_eq!(&v[10..], &[line, 5.0, 5.0, 1.0, 1.0]);
        // A strip whose first segment is clipped away: the first one drawn reports it.
        let (_, v) = feedback(gl, gl::_2D, |gl| {
            draw(gl, gl::LINE_STRIP, &[(-9.0, 1.0), (-5.0, 1.0), (4.0, 1.0), (4.0, 9.0)])
        });
        assert_eq!(v, [reset, 0.0, 1.0, 4.0, 1.0, line, 4.0, 1.0, 4.0, 9.0]);
    })
}

#[test]
fn polygons_are_reported_whole_after_clipping() {
    with_gl(|gl| {
        let poly = token(gl::POLYGON_TOKEN);
        // A quad stays one polygon of four vertices.
        let (_, v) = feedback(gl, gl::_2D, |gl| {
            draw(gl, gl::QUADS, &[(1.0, 1.0), (9.0, 1.0), (9.0, 9.0), (1.0, 9.0)])
        });
        assert_eq!(v, [poly, 4.0, 1.0, 1.0, 9.0, 1.0, 9.0, 9.0, 1.0, 9.0]);
        // A triangle across the left edge: one clipped polygon of four vertices, in
        // the triangle's order (Mesa would feed back the two triangles it draws).
        let (_, v) =
            feedback(gl, gl::_2D, |gl| draw(gl, gl::TRIANGLES, &[(-10.0, 0.0), (10.0, 0.0), (10.0, 20.0)]));
        assert_eq!(v[..2], [poly, 4.0]);
        let corners: Vec<(f32, f32)> = v[2..].chunks(2).map(|c| (c[0], c[1])).collect();
        assert_eq!(corners.len(), 4);
        let mut found: Vec<(f32, f32)> = corners.iter().map(|&(x, y)| (x.round(), y.round())).collect();
        for (&(x, y), &(rx, ry)) in corners.iter().zip(&found) {
            assert!((x - rx).abs() < 1e-4 && (y - ry).abs() < 1e-4, "{corners:?}");
        }
        // The same polygon, whichever vertex the clipper starts from.
        let start = found.iter().position(|&c| c == (0.0, 0.0)).unwrap();
        found.rotate_left(start);
        assert_eq!(found, [(0.0, 0.0), (10.0, 0.0), (10.0, 20.0), (0.0, 10.0)]);
        // Wholly outside: nothing.
        let (n, _) =
            feedback(gl, gl::_2D, |gl| draw(gl, gl::TRIANGLES, &[(-10.0, 0.0), (-5.0, 0.0), (-10.0, 5.0)]));
        assert_eq!(n, 0);
    })
}

#[test]
fn culling_and_polygon_modes_apply() {
    with_gl(|gl| {
        let ccw = [(1.0, 1.0), (9.0, 1.0), (1.0, 9.0)];
        let cw = [(1.0, 1.0), (1.0, 9.0), (9.0, 1.0)];
        gl.enable(gl::CULL_FACE);
        let (n, _) = feedback(gl, gl::_2D, |gl| draw(gl, gl::TRIANGLES, &cw));
        assert_eq!(n, 0, "a culled back face reports nothing");
        let (n, _) = feedback(gl, gl::_2D, |gl| draw(gl, gl::TRIANGLES, &ccw));
        assert_eq!(n, 8);
        gl.disable(gl::CULL_FACE);
        // GL_LINE: the boundary edges only (the edge from the second vertex is off),
        // starting from the last vertex's (Mesa's order), the first a reset.
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        let (_, v) = feedback(gl, gl::_2D, |gl| {
            gl.begin(gl::TRIANGLES);
            gl.vertex4f(1.0, 1.0, 0.0, 1.0);
            gl.edge_flag(0);
            gl.vertex4f(9.0, 1.0, 0.0, 1.0);
            gl.edge_flag(1);
            gl.vertex4f(1.0, 9.0, 0.0, 1.0);
            gl.end();
        });
        let (reset, line) = (token(gl::LINE_RESET_TOKEN), token(gl::LINE_TOKEN));
        assert_eq!(v, [reset, 1.0, 9.0, 1.0, 1.0, line, 1.0, 1.0, 9.0, 1.0]);
        // GL_POINT: each vertex starting a boundary edge.
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
        let (_, v) = feedback(gl, gl::_2D, |gl| draw(gl, gl::TRIANGLES, &ccw));
        let p = token(gl::POINT_TOKEN);
        assert_eq!(v, [p, 1.0, 1.0, p, 9.0, 1.0, p, 1.0, 9.0]);
        // Per face: back faces as lines, front faces filled.
        gl.polygon_mode(gl::FRONT, gl::FILL);
        gl.polygon_mode(gl::BACK, gl::LINE);
        let (_, v) = feedback(gl, gl::_2D, |gl| draw(gl, gl::TRIANGLES, &cw));
        assert_eq!(v.len(), 15);
        assert_eq!(v[0], reset);
    })
}

#[test]
fn colours_are_flat_shaded_two_sided_and_clamped_and_texcoords_transformed() {
    with_gl(|gl| {
        gl.shade_model(gl::FLAT);
        let (_, v) = feedback(gl, gl::_3D_COLOR, |gl| {
            gl.begin(gl::TRIANGLES);
            gl.color4f(1.0, 0.0, 0.0, 1.0);
            gl.vertex4f(1.0, 1.0, 0.0, 1.0);
            gl.color4f(0.0, 1.0, 0.0, 1.0);
            gl.vertex4f(9.0, 1.0, 0.0, 1.0);
            gl.color4f(0.0, 0.0, 1.0, 1.0);
            gl.vertex4f(1.0, 9.0, 0.0, 1.0);
            gl.end();
        });
        // §2.14.7: the provoking vertex of a triangle is its last.
        for vertex in v[2..].chunks(7) {
            assert_eq!(&vertex[3..], &[0.0, 0.0, 1.0, 1.0]);
        }
        gl.shade_model(gl::SMOOTH);
        let (_, v) = feedback(gl, gl::_3D_COLOR, |gl| {
            gl.color4f(2.0, -1.0, 0.5, 3.0);
            point(gl, 1.0, 1.0, 0.0);
        });
        assert_eq!(&v[4..], &[1.0, 0.0, 0.5, 1.0]);
        // Two-sided lighting: a back face reports the back material's colour.
        gl.enable(gl::LIGHTING);
        gl.light_modeli(gl::LIGHT_MODEL_TWO_SIDE, 1);
        gl.materialfv(gl::BACK, gl::AMBIENT, &[1.0, 1.0, 1.0, 1.0]);
        gl.light_modelfv(gl::LIGHT_MODEL_AMBIENT, &[0.5, 0.25, 1.0, 1.0]);
        let (_, v) = feedback(gl, gl::_3D_COLOR, |gl| {
            gl.normal3f(0.0, 0.0, -1.0);
            draw(gl, gl::TRIANGLES, &[(1.0, 1.0), (1.0, 9.0), (9.0, 1.0)]);
        });
        assert_eq!(&v[5..9], &[0.5, 0.25, 1.0, 1.0]);
        // Under minigl's per-fragment shading the reported colours are lit per vertex
        // all the same.
        let lit_point = |gl: &mut Gl| {
            gl.normal3f(0.0, 0.0, 1.0);
            point(gl, 1.0, 1.0, 0.0);
        };
        let (_, smooth) = feedback(gl, gl::_3D_COLOR, lit_point);
        gl.shade_model(gl::MGL_PHONG);
        let (_, phong) = feedback(gl, gl::_3D_COLOR, lit_point);
        gl.shade_model(gl::SMOOTH);
        assert_eq!(phong, smooth);
        assert_eq!(&smooth[4..], &[0.1, 0.05, 0.2, 1.0]);
        gl.disable(gl::LIGHTING);
        // The texture matrix applies (§2.11.4).
        gl.matrix_mode(gl::TEXTURE);
        gl.scalef(2.0, 3.0, 1.0);
        gl.matrix_mode(gl::MODELVIEW);
        let (_, v) = feedback(gl, gl::_3D_COLOR_TEXTURE, |gl| {
            gl.tex_coord4f(0.25, 0.5, 0.75, 1.0);
            point(gl, 1.0, 1.0, 0.0);
        });
        assert_eq!(&v[8..], &[0.5, 1.5, 0.75, 1.0]);
    })
}

#[test]
fn pixel_rectangles_and_pass_through_report_tokens() {
    with_gl(|gl| {
        let bits = [0xFFu8; 32];
        let pixels = [0u8; 4 * 4 * 4];
        let (_, v) = feedback(gl, gl::_3D_COLOR, |gl| {
            gl.color4f(0.5, 0.25, 1.0, 1.0);
            gl.raster_pos4f(20.0, 30.0, 0.5, 1.0);
            gl.bitmap(8, 8, 0.0, 0.0, 10.0, 5.0, &bits);
            gl.pass_through(42.0);
            gl.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &pixels);
            gl.copy_pixels(0, 0, 8, 8, gl::COLOR);
            // Invalid raster position: nothing.
            gl.raster_pos4f(-10.0, 0.0, 0.0, 1.0);
            gl.bitmap(8, 8, 0.0, 0.0, 1.0, 1.0, &bits);
            gl.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &pixels);
            gl.copy_pixels(0, 0, 8, 8, gl::COLOR);
        });
        let c = [0.5, 0.25, 1.0, 1.0];
        let mut expected = vec![token(gl::BITMAP_TOKEN), 20.0, 30.0, 0.25];
        expected.extend(c);
        expected.extend([token(gl::PASS_THROUGH_TOKEN), 42.0]);
        // The bitmap moved the raster position.
        expected.extend([token(gl::DRAW_PIXEL_TOKEN), 30.0, 35.0, 0.25]);
        expected.extend(c);
        expected.extend([token(gl::COPY_PIXEL_TOKEN), 30.0, 35.0, 0.25]);
        expected.extend(c);
        assert_eq!(v, expected);
        // Nothing was drawn.
        assert!(gl.framebuffer().front.iter().all(|p| *p == [0, 0, 0, 0]));
        // glPassThrough outside feedback mode is ignored.
        gl.pass_through(1.0);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn nothing_is_rasterized_or_cleared_in_the_other_modes() {
    with_gl(|gl| {
        for mode in [gl::FEEDBACK, gl::SELECT] {
            let (_, _) = if mode == gl::FEEDBACK {
                let r = feedback(gl, gl::_2D, |gl| {
                    gl.clear_color(1.0, 0.0, 0.0, 1.0);
                    gl.clear(gl::COLOR_BUFFER_BIT);
                    gl.rectf(0.0, 0.0, 64.0, 64.0);
                });
                (r.0, Vec::new())
            } else {
                select(gl, |gl| {
                    gl.clear(gl::COLOR_BUFFER_BIT);
                    gl.rectf(0.0, 0.0, 64.0, 64.0);
                })
            };
            assert!(gl.framebuffer().front.iter().all(|p| *p == [0, 0, 0, 0]));
        }
        // Back in GL_RENDER mode, drawing draws.
        gl.rectf(0.0, 0.0, 64.0, 64.0);
        assert!(gl.framebuffer().front.iter().all(|p| *p == [255, 255, 255, 255]));
    })
}

#[test]
fn overflow_returns_minus_one_and_keeps_what_fits() {
    with_gl(|gl| {
        let mut buffer = [-7.0f32; 8];
        unsafe { gl.feedback_buffer(5, gl::_2D, buffer.as_mut_ptr()) };
        gl.render_mode(gl::FEEDBACK);
        point(gl, 1.0, 2.0, 0.0);
        point(gl, 3.0, 4.0, 0.0);
        // The buffer is the application's: written when the mode ends, not before.
        assert_eq!(buffer, [-7.0; 8]);
        assert_eq!(gl.render_mode(gl::RENDER), -1);
        let p = token(gl::POINT_TOKEN);
        assert_eq!(buffer, [p, 1.0, 2.0, p, 3.0, -7.0, -7.0, -7.0]);
        // Exactly full is no overflow.
        unsafe { gl.feedback_buffer(3, gl::_2D, buffer.as_mut_ptr()) };
        gl.render_mode(gl::FEEDBACK);
        point(gl, 5.0, 6.0, 0.0);
        assert_eq!(gl.render_mode(gl::RENDER), 3);
        // GL_RENDER to GL_RENDER returns 0.
        assert_eq!(gl.render_mode(gl::RENDER), 0);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn a_context_destroyed_in_feedback_mode_never_writes_the_buffer() {
    let mut buffer = [-7.0f32; 16];
    {
        let ctx = Context::builder(8, 8).build().unwrap();
        ctx.with(|gl| {
            unsafe { gl.feedback_buffer(16, gl::_2D, buffer.as_mut_ptr()) };
            gl.render_mode(gl::FEEDBACK);
            point(gl, 0.0, 0.0, 0.0);
        })
        .unwrap();
    }
    assert_eq!(buffer, [-7.0; 16]);
}

#[test]
fn render_mode_errors_change_nothing() {
    with_gl(|gl| {
        let mut fb = [0.0f32; 8];
        let mut sb = [0u32; 8];
        // Entering a mode without its buffer.
        assert_eq!(gl.render_mode(gl::FEEDBACK), 0);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(gl.render_mode(gl::SELECT), 0);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(gl.get_integer(gl::RENDER_MODE), gl::RENDER as i32);
        // Bad arguments to glFeedbackBuffer / glSelectBuffer.
        unsafe { gl.feedback_buffer(-1, gl::_2D, fb.as_mut_ptr()) };
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        unsafe { gl.feedback_buffer(8, gl::RGB, fb.as_mut_ptr()) };
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        unsafe { gl.select_buffer(-1, sb.as_mut_ptr()) };
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(gl.get_integer(gl::FEEDBACK_BUFFER_SIZE), 0);
        assert_eq!(gl.get_integer(gl::SELECTION_BUFFER_SIZE), 0);
        assert_eq!(gl.get_integer(gl::FEEDBACK_BUFFER_TYPE), gl::_2D as i32);
        // Set, then try to change while in the mode.
        unsafe { gl.feedback_buffer(8, gl::_3D, fb.as_mut_ptr()) };
        unsafe { gl.select_buffer(8, sb.as_mut_ptr()) };
        assert_eq!(gl.get_pointerv(gl::FEEDBACK_BUFFER_POINTER), Some(fb.as_ptr() as usize));
        assert_eq!(gl.get_pointerv(gl::SELECTION_BUFFER_POINTER), Some(sb.as_ptr() as usize));
        gl.render_mode(gl::FEEDBACK);
        unsafe { gl.feedback_buffer(4, gl::_2D, fb.as_mut_ptr()) };
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(gl.get_integer(gl::FEEDBACK_BUFFER_SIZE), 8);
        assert_eq!(gl.get_integer(gl::FEEDBACK_BUFFER_TYPE), gl::_3D as i32);
        // A bad mode leaves the mode (and what it gathered) alone.
        gl.pass_through(3.0);
        assert_eq!(gl.render_mode(gl::POINT), 0);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(gl.get_integer(gl::RENDER_MODE), gl::FEEDBACK as i32);
        // Not between glBegin and glEnd.
        gl.begin(gl::POINTS);
        gl.pass_through(4.0);
        assert_eq!(gl.render_mode(gl::RENDER), 0);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(gl.render_mode(gl::SELECT), 2);
        assert_eq!(&fb[..2], &[token(gl::PASS_THROUGH_TOKEN), 3.0]);
        unsafe { gl.select_buffer(4, sb.as_mut_ptr()) };
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(gl.get_integer(gl::SELECTION_BUFFER_SIZE), 8);
        assert_eq!(gl.render_mode(gl::RENDER), 0);
    })
}

/// z ∈ [0, 1] as a hit record has it.
fn depth(z: f64) -> u32 {
    (z * u32::MAX as f64).round() as u32
}

#[test]
fn hit_records_hold_names_and_depths() {
    with_gl(|gl| {
        let (hits, b) = select(gl, |gl| {
            gl.init_names();
            gl.push_name(1);
            // Window z 0.25, 0.5, 0.75.
            gl.begin(gl::TRIANGLES);
            gl.vertex4f(10.0, 10.0, 0.5, 1.0);
            gl.vertex4f(50.0, 10.0, 0.0, 1.0);
            gl.vertex4f(10.0, 50.0, -0.5, 1.0);
            gl.end();
            gl.push_name(2);
            point(gl, 32.0, 32.0, 0.8);
            // Outside: no hit.
            gl.load_name(3);
            draw(gl, gl::LINES, &[(-10.0, -10.0), (-20.0, 30.0)]);
            // Across the near plane: the hit's depth is the clipped end's, 0.
            gl.load_name(4);
            gl.begin(gl::LINES);
            gl.vertex4f(20.0, 40.0, 0.6, 1.0);
            gl.vertex4f(40.0, 40.0, 3.0, 1.0);
            gl.end();
            assert_eq!(gl.get_integer(gl::NAME_STACK_DEPTH), 2);
            gl.pop_name();
            gl.pop_name();
            // A valid raster position is a hit; an invalid one is not.
            gl.push_name(5);
            gl.raster_pos4f(30.0, 30.0, -0.2, 1.0);
            gl.load_name(6);
            gl.raster_pos4f(-30.0, 30.0, -0.2, 1.0);
            // A culled polygon is not.
            gl.load_name(7);
            gl.enable(gl::CULL_FACE);
            draw(gl, gl::TRIANGLES, &[(1.0, 1.0), (1.0, 9.0), (9.0, 1.0)]);
            gl.disable(gl::CULL_FACE);
            // A hit with an empty stack, recorded when the mode ends.
            gl.init_names();
            gl.rectf(1.0, 1.0, 2.0, 2.0);
        });
        assert_eq!(hits, 5);
        let expected = [
            vec![1, depth(0.25), depth(0.75), 1],
            vec![2, depth(0.1), depth(0.1), 1, 2],
            vec![2, 0, depth(0.2), 1, 4],
            vec![1, depth(0.6), depth(0.6), 5],
            vec![0, depth(0.5), depth(0.5)],
        ]
        .concat();
        // Depths computed in single precision: within a few units of 2^32 · 2^−24.
        assert_eq!(b[..expected.len()].len(), expected.len());
        for (i, (&got, &want)) in b.iter().zip(&expected).enumerate() {
            let close = (got as i64 - want as i64).abs() <= 1024;
            assert!(close, "value {i}: {got} vs {want}\n{:?}", &b[..expected.len()]);
        }
        assert_eq!(b[expected.len()], 0xDEAD_BEEF);
        assert_eq!(gl.get_integer(gl::NAME_STACK_DEPTH), 0);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // Exact depths at the ends of the range.
        let (_, b) = select(gl, |gl| point(gl, 1.0, 1.0, 1.0));
        assert_eq!(&b[..3], &[0, 0, 0]);
        let (_, b) = select(gl, |gl| point(gl, 1.0, 1.0, -1.0));
        assert_eq!(&b[..3], &[0, u32::MAX, u32::MAX]);
    })
}

#[test]
fn name_stack_errors_and_overflow() {
    with_gl(|gl| {
        assert_eq!(gl.get_integer(gl::MAX_NAME_STACK_DEPTH), 64);
        // Ignored outside selection mode, without errors.
        gl.push_name(1);
        gl.load_name(2);
        gl.pop_name();
        gl.pop_name();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(gl.get_integer(gl::NAME_STACK_DEPTH), 0);
        let mut sb = [0u32; 16];
        unsafe { gl.select_buffer(16, sb.as_mut_ptr()) };
        gl.render_mode(gl::SELECT);
        gl.load_name(1);
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.pop_name();
        assert_eq!(gl.get_error(), gl::STACK_UNDERFLOW);
        for i in 0..64 {
            gl.push_name(i);
        }
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.push_name(64);
        assert_eq!(gl.get_error(), gl::STACK_OVERFLOW);
        assert_eq!(gl.get_integer(gl::NAME_STACK_DEPTH), 64);
        gl.begin(gl::POINTS);
        gl.push_name(1);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(gl.get_integer(gl::NAME_STACK_DEPTH), 64);
        gl.init_names();
        // Four records of 5 values into 16: overflow, the first three whole, one value
        // of the fourth.
        for i in 0..4 {
            gl.push_name(10 + i);
            gl.push_name(20 + i);
            point(gl, 10.0 + i as f32, 10.0, 0.0);
            gl.pop_name();
            gl.pop_name();
        }
        assert_eq!(gl.render_mode(gl::RENDER), -1);
        let names: Vec<u32> = sb.chunks(5).filter(|c| c.len() == 5).map(|c| c[3] * 100 + c[4]).collect();
        assert_eq!(names, [1020, 1121, 1222]);
        assert_eq!(sb[15], 2);
        // No hit: nothing written, 0 returned.
        let (hits, b) = select(gl, |gl| gl.push_name(1));
        assert_eq!(hits, 0);
        assert_eq!(b[0], 0xDEAD_BEEF);
    })
}

/// The GL-named layer (what the C entry points forward to).
#[test]
fn the_gl_layer_takes_buffers_and_null_pointers() {
    let ctx = Context::builder(8, 8).build().unwrap();
    ctx.make_current().unwrap();
    let mut fb = [0.0f32; 16];
    let mut sb = [0u32; 16];
    unsafe {
        gl::FeedbackBuffer(16, gl::_2D, std::ptr::null_mut());
        assert_eq!(gl::GetError(), gl::INVALID_VALUE);
        gl::SelectBuffer(16, std::ptr::null_mut());
        assert_eq!(gl::GetError(), gl::INVALID_VALUE);
        gl::FeedbackBuffer(16, gl::_2D, fb.as_mut_ptr());
        gl::SelectBuffer(16, sb.as_mut_ptr());
        let mut p: *mut std::ffi::c_void = std::ptr::null_mut();
        gl::GetPointerv(gl::SELECTION_BUFFER_POINTER, &mut p);
        assert_eq!(p as usize, sb.as_ptr() as usize);
    }
    assert_eq!(gl::RenderMode(gl::FEEDBACK), 0);
    gl::PassThrough(5.0);
    assert_eq!(gl::RenderMode(gl::SELECT), 2);
    gl::PushName(3);
    gl::RasterPos2f(0.0, 0.0);
    gl::PopName();
    assert_eq!(gl::RenderMode(gl::RENDER), 1);
    assert_eq!(gl::GetError(), gl::NO_ERROR);
    assert_eq!(&fb[..2], &[gl::PASS_THROUGH_TOKEN as f32, 5.0]);
    // Window z 0.5 of the default depth range.
    assert_eq!(sb[0], 1);
    assert_eq!(sb[3], 3);
    Context::release_current();
}
