//! Evaluators through the Gl methods (GL 2.1 §5.1): the maps' state (`glGetMap`), the
//! errors with the state unchanged after them, evaluated values (read back through
//! feedback, §5.3) against the Bernstein sums, the current values left alone, the
//! grids, `glEvalMesh` in each mode, `GL_AUTO_NORMAL` and the `GL_EVAL_BIT` group.

use minigl::gl;
use minigl::{Context, Gl};

const SIZE: usize = 64;

/// One GL command applied to a state machine, for tables of error cases.
type GlCall = dyn Fn(&mut Gl);

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    let ctx = Context::builder(SIZE, SIZE).depth_stencil(24, 8).build().unwrap();
    ctx.with(|gl| {
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        gl.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.load_identity();
        f(gl)
    })
    .unwrap()
}

/// The feedback of `draw` with type `kind` (GL_3D_COLOR_TEXTURE by default below).
fn feedback(gl: &mut Gl, kind: u32, draw: impl FnOnce(&mut Gl)) -> Vec<f32> {
    let mut buffer = vec![0.0f32; 1 << 16];
    // SAFETY: the buffer outlives the feedback mode, which ends below.
    unsafe { gl.feedback_buffer(buffer.len() as i32, kind, buffer.as_mut_ptr()) };
    gl.render_mode(gl::FEEDBACK);
    draw(gl);
    let n = gl.render_mode(gl::RENDER);
    assert!(n >= 0, "overflow");
    buffer.truncate(n as usize);
    buffer
}

/// The vertices of a feedback buffer of points (POINT_TOKEN + 11 values each).
fn points(values: &[f32]) -> Vec<[f32; 11]> {
    values
        .chunks(12)
        .map(|c| {
            assert_eq!(c[0], gl::POINT_TOKEN as f32);
            std::array::from_fn(|k| c[k + 1])
        })
        .collect()
}

fn map(gl: &mut Gl, target: u32, query: u32) -> Vec<f64> {
    gl.get_map(target, query).unwrap_or_default()
}

fn bernstein3(t: f64) -> [f64; 4] {
    [(1.0 - t).powi(3), 3.0 * t * (1.0 - t).powi(2), 3.0 * t * t * (1.0 - t), t.powi(3)]
}

const CURVE: [[f32; 3]; 4] = [[8.0, 8.0, 0.0], [20.0, 60.0, 0.5], [44.0, -20.0, -0.5], [56.0, 50.0, 0.0]];

fn close(a: f32, b: f64, what: &str) {
    assert!((a as f64 - b).abs() < 1e-4, "{what}: {a} vs {b}");
}

#[test]
fn initial_maps_and_grids_follow_table_6_29() {
    with_gl(|gl| {
        assert_eq!(gl.get_integer(gl::MAX_EVAL_ORDER), 30);
        assert_eq!(map(gl, gl::MAP1_VERTEX_4, gl::COEFF), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(map(gl, gl::MAP1_VERTEX_3, gl::COEFF), [0.0, 0.0, 0.0]);
        assert_eq!(map(gl, gl::MAP2_COLOR_4, gl::COEFF), [1.0; 4]);
        assert_eq!(map(gl, gl::MAP1_NORMAL, gl::COEFF), [0.0, 0.0, 1.0]);
        assert_eq!(map(gl, gl::MAP2_INDEX, gl::COEFF), [1.0]);
        assert_eq!(map(gl, gl::MAP1_TEXTURE_COORD_4, gl::COEFF), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(map(gl, gl::MAP1_TEXTURE_COORD_2, gl::ORDER), [1.0]);
        assert_eq!(map(gl, gl::MAP2_TEXTURE_COORD_3, gl::ORDER), [1.0, 1.0]);
        assert_eq!(map(gl, gl::MAP2_VERTEX_3, gl::DOMAIN), [0.0, 1.0, 0.0, 1.0]);
        let mut f = [0.0f32; 4];
        gl.get_floatv(gl::MAP2_GRID_DOMAIN, &mut f);
        assert_eq!(f, [0.0, 1.0, 0.0, 1.0]);
        let mut i = [0; 2];
        gl.get_integerv(gl::MAP2_GRID_SEGMENTS, &mut i);
        assert_eq!(i, [1, 1]);
        assert_eq!(gl.get_integer(gl::MAP1_GRID_SEGMENTS), 1);
        assert_eq!(gl.is_enabled(gl::AUTO_NORMAL), 0);
        assert_eq!(gl.is_enabled(gl::MAP2_VERTEX_4), 0);
    })
}

#[test]
fn maps_store_their_points_whatever_the_strides() {
    with_gl(|gl| {
        // Stride 5 over points of 3.
        let mut p = [99.0f32; 20];
        for (i, point) in CURVE.iter().enumerate() {
            p[i * 5..i * 5 + 3].copy_from_slice(point);
        }
        gl.map1f(gl::MAP1_VERTEX_3, 2.0, -2.0, 5, 4, &p);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        let expected: Vec<f64> = CURVE.iter().flatten().map(|&v| v as f64).collect();
        assert_eq!(map(gl, gl::MAP1_VERTEX_3, gl::COEFF), expected);
        assert_eq!(map(gl, gl::MAP1_VERTEX_3, gl::ORDER), [4.0]);
        assert_eq!(map(gl, gl::MAP1_VERTEX_3, gl::DOMAIN), [2.0, -2.0]);
        // A patch given v-major (ustride 2, vstride 2·3): stored u-major, v fastest.
        let pts: Vec<f64> = (0..6).map(|i| i as f64).collect();
        gl.map2d(gl::MAP2_TEXTURE_COORD_1, 0.0, 1.0, 1, 2, 0.0, 2.0, 2, 3, &pts);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // Point (i, j) was at i·1 + j·2.
        assert_eq!(map(gl, gl::MAP2_TEXTURE_COORD_1, gl::COEFF), [0.0, 2.0, 4.0, 1.0, 3.0, 5.0]);
        assert_eq!(map(gl, gl::MAP2_TEXTURE_COORD_1, gl::ORDER), [2.0, 3.0]);
        assert_eq!(map(gl, gl::MAP2_TEXTURE_COORD_1, gl::DOMAIN), [0.0, 1.0, 0.0, 2.0]);
        assert_eq!(gl.get_map_len(gl::MAP2_TEXTURE_COORD_1, gl::COEFF), 6);
    })
}

#[test]
fn map_errors_change_nothing() {
    with_gl(|gl| {
        static P: [f32; 64] = [1.0; 64];
        let p = &P;
        gl.map1f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, &[1.0, 2.0, 3.0, 4.0]);
        let before = map(gl, gl::MAP1_TEXTURE_COORD_2, gl::COEFF);
        let cases: [(&str, Box<GlCall>, u32); 10] = [
            (
                "u1 == u2",
                Box::new(|gl| gl.map1f(gl::MAP1_TEXTURE_COORD_2, 1.0, 1.0, 2, 2, p)),
                gl::INVALID_VALUE,
            ),
            (
                "order 0",
                Box::new(|gl| gl.map1f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 0, p)),
                gl::INVALID_VALUE,
            ),
            (
                "order 31",
                Box::new(|gl| gl.map1f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 31, p)),
                gl::INVALID_VALUE,
            ),
            (
                "stride < k",
                Box::new(|gl| gl.map1f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 1, 2, p)),
                gl::INVALID_VALUE,
            ),
            (
                "too few points",
                Box::new(|gl| gl.map1f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, &p[..3])),
                gl::INVALID_VALUE,
            ),
            (
                "map2 target",
                Box::new(|gl| gl.map1f(gl::MAP2_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, p)),
                gl::INVALID_ENUM,
            ),
            (
                "v1 == v2",
                Box::new(|gl| gl.map2f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 1.0, 1.0, 6, 2, p)),
                gl::INVALID_VALUE,
            ),
            (
                "vstride < k",
                Box::new(|gl| gl.map2f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 2, 2, p)),
                gl::INVALID_VALUE,
            ),
            (
                "uorder 31",
                Box::new(|gl| gl.map2f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 31, 0.0, 1.0, 3, 1, p)),
                gl::INVALID_VALUE,
            ),
            (
                "bad target",
                Box::new(|gl| gl.map2f(gl::TEXTURE_2D, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p)),
                gl::INVALID_ENUM,
            ),
        ];
        for (what, call, error) in &cases {
            call(gl);
            assert_eq!(gl.get_error(), *error, "{what}");
            assert_eq!(map(gl, gl::MAP1_TEXTURE_COORD_2, gl::COEFF), before, "{what}");
            assert_eq!(map(gl, gl::MAP2_VERTEX_3, gl::ORDER), [1.0, 1.0], "{what}");
        }
        gl.begin(gl::POINTS);
        gl.map1f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, p);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(map(gl, gl::MAP1_TEXTURE_COORD_2, gl::COEFF), before);
        assert_eq!(gl.get_map(gl::MAP1_VERTEX_3, gl::TEXTURE_2D), None);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(gl.get_map(gl::TEXTURE_2D, gl::COEFF), None);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        // Grids.
        gl.map_grid1f(0, 0.0, 1.0);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        gl.map_grid2f(3, 0.0, 1.0, -1, 0.0, 1.0);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        assert_eq!(gl.get_integer(gl::MAP1_GRID_SEGMENTS), 1);
        let mut i = [0; 2];
        gl.get_integerv(gl::MAP2_GRID_SEGMENTS, &mut i);
        assert_eq!(i, [1, 1]);
        // Meshes.
        gl.eval_mesh1(gl::FILL, 0, 1);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        gl.eval_mesh2(gl::LINE_STRIP, 0, 1, 0, 1);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        gl.begin(gl::POINTS);
        gl.eval_mesh1(gl::POINT, 0, 1);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
    })
}

#[test]
fn eval_coord1_evaluates_the_bernstein_sum_and_leaves_the_current_values() {
    with_gl(|gl| {
        let p: Vec<f32> = CURVE.iter().flatten().copied().collect();
        gl.map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &p);
        let colors = [1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.5];
        gl.map1f(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 2, &colors);
        gl.map1f(gl::MAP1_TEXTURE_COORD_1, 0.0, 1.0, 1, 2, &[0.0, 1.0]);
        gl.map1f(gl::MAP1_TEXTURE_COORD_3, 0.0, 1.0, 3, 2, &[0.0, 0.0, 0.0, 1.0, 0.5, 0.25]);
        gl.enable(gl::MAP1_VERTEX_3);
        gl.enable(gl::MAP1_COLOR_4);
        gl.enable(gl::MAP1_TEXTURE_COORD_1);
        gl.color4f(0.1, 0.2, 0.3, 0.4);
        gl.tex_coord4f(0.7, 0.7, 0.7, 0.7);
        let values = feedback(gl, gl::_3D_COLOR_TEXTURE, |gl| {
            gl.begin(gl::POINTS);
            gl.eval_coord1f(0.25);
            // The current values in between are the application's.
            gl.vertex4f(1.0, 1.0, 0.0, 1.0);
            gl.end();
            gl.enable(gl::MAP1_TEXTURE_COORD_3);
            gl.begin(gl::POINTS);
            gl.eval_coord1f(0.75);
            gl.end();
            // Without a vertex map nothing is issued.
            gl.disable(gl::MAP1_VERTEX_3);
            gl.begin(gl::POINTS);
            gl.eval_coord1f(0.5);
            gl.end();
        });
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        let v = points(&values);
        assert_eq!(v.len(), 3);
        for (vertex, t) in [(&v[0], 0.25), (&v[2], 0.75)] {
            let b = bernstein3(t);
            let x: f64 = (0..4).map(|i| b[i] * CURVE[i][0] as f64).sum();
            let y: f64 = (0..4).map(|i| b[i] * CURVE[i][1] as f64).sum();
            let z: f64 = (0..4).map(|i| b[i] * CURVE[i][2] as f64).sum();
            close(vertex[0], x, "x");
            close(vertex[1], y, "y");
            close(vertex[2], 0.5 - 0.5 * z, "window z");
            // The colour map is linear: red to half-transparent green.
            close(vertex[3], 1.0 - t, "red");
            close(vertex[4], t, "green");
            close(vertex[6], 1.0 - 0.5 * t, "alpha");
        }
        // TEXTURE_COORD_1 completes as glTexCoord1: (s, 0, 0, 1).
        assert_eq!(&v[0][7..], &[0.25, 0.0, 0.0, 1.0]);
        // Between: the application's current values, untouched.
        assert_eq!(&v[1][3..], &[0.1, 0.2, 0.3, 0.4, 0.7, 0.7, 0.7, 0.7]);
        // TEXTURE_COORD_3 wins over TEXTURE_COORD_1.
        assert_eq!(&v[2][7..], &[0.75, 0.375, 0.1875, 1.0]);
        let mut c = [0.0f32; 4];
        gl.get_floatv(gl::CURRENT_COLOR, &mut c);
        assert_eq!(c, [0.1, 0.2, 0.3, 0.4]);
        gl.get_floatv(gl::CURRENT_TEXTURE_COORDS, &mut c);
        assert_eq!(c, [0.7; 4]);
    })
}

#[test]
fn rational_curves_divide_by_w() {
    with_gl(|gl| {
        // A quarter circle of radius 40 from a rational quadratic.
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let arc = [40.0, 0.0, 0.0, 1.0, 40.0 * h, 40.0 * h, 0.0, h, 0.0, 40.0, 0.0, 1.0];
        gl.map1f(gl::MAP1_VERTEX_4, 0.0, 1.0, 4, 3, &arc);
        gl.enable(gl::MAP1_VERTEX_4);
        // VERTEX_4 is used before VERTEX_3.
        gl.enable(gl::MAP1_VERTEX_3);
        gl.map_grid1f(8, 0.0, 1.0);
        let values = feedback(gl, gl::_3D_COLOR_TEXTURE, |gl| gl.eval_mesh1(gl::POINT, 0, 8));
        let v = points(&values);
        assert_eq!(v.len(), 9);
        for p in &v {
            let r = ((p[0] as f64).powi(2) + (p[1] as f64).powi(2)).sqrt();
            assert!((r - 40.0).abs() < 1e-3, "radius {r}");
        }
        assert_eq!((v[8][0], v[8][1]), (0.0, 40.0));
    })
}

#[test]
fn meshes_are_points_strips_and_quad_strips() {
    with_gl(|gl| {
        // A flat patch over [8, 56]², bilinear.
        let corners = [8.0, 8.0, 0.0, 8.0, 56.0, 0.0, 56.0, 8.0, 0.0, 56.0, 56.0, 0.0];
        gl.map2f(gl::MAP2_VERTEX_3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, &corners);
        gl.enable(gl::MAP2_VERTEX_3);
        gl.map_grid2f(4, 0.0, 1.0, 3, 0.0, 1.0);
        let count = |v: &[f32], t: u32| {
            let mut i = 0;
            let mut n = 0;
            while i < v.len() {
                let tok = v[i] as u32;
                n += (tok == t) as usize;
                i += match tok {
                    gl::POINT_TOKEN => 3,
                    gl::LINE_TOKEN | gl::LINE_RESET_TOKEN => 5,
                    _ => 2 + 2 * v[i + 1] as usize,
                };
            }
            n
        };
        let v = feedback(gl, gl::_2D, |gl| gl.eval_mesh2(gl::POINT, 0, 4, 0, 3));
        assert_eq!(count(&v, gl::POINT_TOKEN), 20);
        // Lines: 4 rows of 4 segments, 5 columns of 3; each strip starts with a reset.
        let v = feedback(gl, gl::_2D, |gl| gl.eval_mesh2(gl::LINE, 0, 4, 0, 3));
        assert_eq!(count(&v, gl::LINE_RESET_TOKEN), 9);
        assert_eq!(count(&v, gl::LINE_TOKEN), 4 * 4 + 5 * 3 - 9);
        // Fill: a quad strip per row, 4 × 3 quads, each a polygon of 4 (no diagonals).
        let v = feedback(gl, gl::_2D, |gl| gl.eval_mesh2(gl::FILL, 0, 4, 0, 3));
        assert_eq!(count(&v, gl::POLYGON_TOKEN), 12);
        assert!(v.chunks(10).all(|c| c[0] == gl::POLYGON_TOKEN as f32 && c[1] == 4.0));
        // The first quad: grid points (0,0), (0,1), (1,1), (1,0) (u along x, v along y).
        assert_eq!(&v[2..10], &[8.0, 8.0, 8.0, 24.0, 20.0, 24.0, 20.0, 8.0]);
        // Part of the grid, in polygon mode LINE: each quad's four edges.
        gl.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        let v = feedback(gl, gl::_2D, |gl| gl.eval_mesh2(gl::FILL, 1, 3, 1, 2));
        assert_eq!(count(&v, gl::LINE_RESET_TOKEN) + count(&v, gl::LINE_TOKEN), 2 * 4);
        // A 1-D mesh: a line strip over grid points 2 … 6 of 8.
        gl.map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &[0.0, 0.0, 0.0, 64.0, 32.0, 0.0]);
        gl.enable(gl::MAP1_VERTEX_3);
        gl.map_grid1f(8, 0.0, 1.0);
        let v = feedback(gl, gl::_2D, |gl| gl.eval_mesh1(gl::LINE, 2, 6));
        assert_eq!(count(&v, gl::LINE_RESET_TOKEN), 1);
        assert_eq!(count(&v, gl::LINE_TOKEN), 3);
        assert_eq!(&v[1..3], &[16.0, 8.0]);
        // EvalPoint1 at i = n is exactly u2.
        gl.map_grid1f(3, 0.0, 0.7);
        let v = feedback(gl, gl::_2D, |gl| {
            gl.begin(gl::POINTS);
            gl.eval_point1(3);
            gl.end();
        });
        close(v[1], 64.0 * 0.7f32 as f64, "x at u2");
        close(v[2], 32.0 * 0.7f32 as f64, "y at u2");
        // No vertex map: a mesh draws nothing.
        gl.disable(gl::MAP1_VERTEX_3);
        assert!(feedback(gl, gl::_2D, |gl| gl.eval_mesh1(gl::LINE, 0, 3)).is_empty());
    })
}

#[test]
fn auto_normal_follows_the_partial_derivatives() {
    with_gl(|gl| {
        // A flat patch in the window plane; one light from the viewer, white diffuse.
        gl.enable(gl::LIGHTING);
        gl.enable(gl::LIGHT0);
        gl.light_modelfv(gl::LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
        gl.materialfv(gl::FRONT_AND_BACK, gl::AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
        gl.materialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[1.0, 1.0, 1.0, 1.0]);
        gl.enable(gl::MAP2_VERTEX_3);
        gl.enable(gl::AUTO_NORMAL);
        let corners = [8.0, 8.0, 0.0, 8.0, 56.0, 0.0, 56.0, 8.0, 0.0, 56.0, 56.0, 0.0];
        let lit = |gl: &mut Gl, u1: f32, u2: f32| {
            // u along x, v along y: ∂p/∂u × ∂p/∂v = +z over the domain [0, 1].
            gl.map2f(gl::MAP2_VERTEX_3, u1, u2, 6, 2, 0.0, 1.0, 3, 2, &corners);
            let v = feedback(gl, gl::_3D_COLOR, |gl| {
                gl.begin(gl::POINTS);
                gl.eval_coord2f((u1 + u2) / 2.0, 0.5);
                gl.end();
            });
            v[4]
        };
        assert!((lit(gl, 0.0, 1.0) - 1.0).abs() < 1e-5, "normal +z lit by the light along +z");
        // A reversed u domain reverses ∂p/∂u, so the normal points away (§5.1).
        assert_eq!(lit(gl, 1.0, 0.0), 0.0);
        // Without AUTO_NORMAL, the current normal (+z) applies; with a normal map, its.
        gl.disable(gl::AUTO_NORMAL);
        assert!((lit(gl, 1.0, 0.0) - 1.0).abs() < 1e-5);
        gl.map2f(gl::MAP2_NORMAL, 0.0, 1.0, 3, 1, 0.0, 1.0, 3, 1, &[0.0, 0.0, -1.0]);
        gl.enable(gl::MAP2_NORMAL);
        assert_eq!(lit(gl, 0.0, 1.0), 0.0);
        let mut n = [0.0f32; 3];
        gl.get_floatv(gl::CURRENT_NORMAL, &mut n);
        assert_eq!(n, [0.0, 0.0, 1.0]);
    })
}

#[test]
fn eval_bit_saves_the_grids_and_enables_not_the_maps() {
    with_gl(|gl| {
        gl.map_grid1f(7, 0.5, -0.5);
        gl.push_attrib(gl::EVAL_BIT);
        gl.enable(gl::AUTO_NORMAL);
        gl.enable(gl::MAP2_VERTEX_4);
        gl.map_grid1f(2, 0.0, 1.0);
        gl.map_grid2f(3, 0.25, 0.75, 5, 1.0, 2.0);
        gl.map1f(gl::MAP1_INDEX, 5.0, 6.0, 1, 1, &[3.0]);
        gl.pop_attrib();
        assert_eq!(gl.is_enabled(gl::AUTO_NORMAL), 0);
        assert_eq!(gl.is_enabled(gl::MAP2_VERTEX_4), 0);
        assert_eq!(gl.get_integer(gl::MAP1_GRID_SEGMENTS), 7);
        let mut f = [0.0f32; 4];
        gl.get_floatv(gl::MAP1_GRID_DOMAIN, &mut f[..2]);
        assert_eq!(&f[..2], &[0.5, -0.5]);
        gl.get_floatv(gl::MAP2_GRID_DOMAIN, &mut f);
        assert_eq!(f, [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(map(gl, gl::MAP1_INDEX, gl::COEFF), [3.0]);
        assert_eq!(map(gl, gl::MAP1_INDEX, gl::DOMAIN), [5.0, 6.0]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn evaluated_meshes_draw_through_immediate_mode() {
    with_gl(|gl| {
        let corners = [8.0, 8.0, 0.0, 8.0, 56.0, 0.0, 56.0, 8.0, 0.0, 56.0, 56.0, 0.0];
        gl.map2f(gl::MAP2_VERTEX_3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, &corners);
        gl.enable(gl::MAP2_VERTEX_3);
        gl.map_grid2f(4, 0.0, 1.0, 4, 0.0, 1.0);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        gl.eval_mesh2(gl::FILL, 0, 4, 0, 4);
        let fb = &gl.framebuffer().front;
        let lit = fb.iter().filter(|p| p[0] == 255).count();
        assert_eq!(lit, 48 * 48);
    })
}

/// The GL-named layer (what the C entry points forward to): the pointer forms read as
/// many values as the order and strides say, and a null pointer is `GL_INVALID_VALUE`.
#[test]
fn the_gl_layer_reads_what_the_arguments_say() {
    let ctx = Context::builder(8, 8).build().unwrap();
    ctx.make_current().unwrap();
    unsafe {
        let p = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0];
        gl::Map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, p.as_ptr());
        assert_eq!(gl::GetError(), gl::NO_ERROR);
        gl::Map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, std::ptr::null());
        assert_eq!(gl::GetError(), gl::INVALID_VALUE);
        // Invalid arguments read nothing, whatever the pointer.
        gl::Map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 99, std::ptr::null());
        assert_eq!(gl::GetError(), gl::INVALID_VALUE);
        let d = [0.5f64; 12];
        gl::Map2d(gl::MAP2_TEXTURE_COORD_3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, d.as_ptr());
        assert_eq!(gl::GetError(), gl::NO_ERROR);
        let mut f = [0.0f32; 8];
        gl::GetMapfv(gl::MAP1_VERTEX_3, gl::COEFF, f.as_mut_ptr());
        assert_eq!(f, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.0, 0.0]);
        let mut i = [0i32; 4];
        gl::GetMapiv(gl::MAP2_TEXTURE_COORD_3, gl::ORDER, i.as_mut_ptr());
        assert_eq!(i, [2, 2, 0, 0]);
        let mut dv = [0.0f64; 2];
        gl::GetMapdv(gl::MAP1_VERTEX_3, gl::DOMAIN, dv.as_mut_ptr());
        assert_eq!(dv, [0.0, 1.0]);
        gl::GetMapfv(gl::MAP1_VERTEX_3, gl::COEFF, std::ptr::null_mut());
        assert_eq!(gl::GetError(), gl::INVALID_VALUE);
        gl::EvalCoord1fv(std::ptr::null());
        assert_eq!(gl::GetError(), gl::INVALID_VALUE);
        gl::MapGrid2d(2, 0.0, 1.0, 3, 0.0, 1.0);
        let mut segments = [0; 2];
        gl::GetIntegerv(gl::MAP2_GRID_SEGMENTS, segments.as_mut_ptr());
        assert_eq!(segments, [2, 3]);
    }
    Context::release_current();
}

/// §5.1: with `GL_COLOR_MATERIAL`, an evaluated colour lights its vertex as the current
/// colour would, but neither the current colour nor the tracked material changes.
#[test]
fn evaluated_colours_feed_color_material_without_changing_it() {
    with_gl(|gl| {
        gl.enable(gl::LIGHTING);
        gl.enable(gl::COLOR_MATERIAL);
        gl.color_material(gl::FRONT_AND_BACK, gl::AMBIENT);
        gl.light_modelfv(gl::LIGHT_MODEL_AMBIENT, &[1.0, 1.0, 1.0, 1.0]);
        gl.color4f(0.25, 0.25, 0.25, 1.0);
        gl.map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &[8.0, 8.0, 0.0, 40.0, 8.0, 0.0]);
        gl.map1f(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 1, &[0.5, 0.0, 0.75, 1.0]);
        gl.enable(gl::MAP1_VERTEX_3);
        gl.enable(gl::MAP1_COLOR_4);
        let v = feedback(gl, gl::_3D_COLOR_TEXTURE, |gl| {
            gl.begin(gl::POINTS);
            gl.eval_coord1f(0.5);
            gl.vertex4f(1.0, 1.0, 0.0, 1.0);
            gl.end();
        });
        let v = points(&v);
        // Ambient = global ambient × the tracked colour; default diffuse adds nothing
        // without lights.
        assert_eq!(&v[0][3..7], &[0.5, 0.0, 0.75, 1.0]);
        assert_eq!(&v[1][3..7], &[0.25, 0.25, 0.25, 1.0]);
        let mut c = [0.0f32; 4];
        gl.get_materialfv(gl::FRONT, gl::AMBIENT, &mut c);
        assert_eq!(c, [0.25, 0.25, 0.25, 1.0]);
        gl.get_floatv(gl::CURRENT_COLOR, &mut c);
        assert_eq!(c, [0.25, 0.25, 0.25, 1.0]);
    })
}
