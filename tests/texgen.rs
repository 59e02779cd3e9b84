//! Texture coordinate generation (GL 2.1 §2.12.4) through the Gl methods: each mode on
//! each coordinate it allows, read back through feedback (`GL_4D_COLOR_TEXTURE` reports
//! unit 0's final coordinates); the eye plane carried by the modelview current when it
//! is specified; the texture matrix after generation; the queries and their initial
//! values; the errors, with the state unchanged after them; `glPushAttrib` with
//! `GL_TEXTURE_BIT`; display lists; generation on a unit nothing else uses; and the
//! raster position's coordinates (§2.13).

use minigl::gl;
use minigl::{Context, Gl};

const SIZE: usize = 32;

fn with_gl<R>(f: impl FnOnce(&mut Gl) -> R) -> R {
    let ctx = Context::builder(SIZE, SIZE).depth_stencil(24, 8).build().unwrap();
    ctx.with(|gl| {
        // A clip volume that holds every test point.
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        gl.ortho(-10.0, 10.0, -10.0, 10.0, -10.0, 10.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.load_identity();
        f(gl)
    })
    .unwrap()
}

/// Unit 0's final texture coordinates of a point at `p` (object coordinates), through
/// feedback.
fn texcoords_at(gl: &mut Gl, p: [f32; 4]) -> [f32; 4] {
    let mut buffer = vec![-1.0f32; 64];
    // SAFETY: the buffer outlives the feedback mode, which ends below.
    unsafe { gl.feedback_buffer(buffer.len() as i32, gl::_4D_COLOR_TEXTURE, buffer.as_mut_ptr()) };
    gl.render_mode(gl::FEEDBACK);
    gl.begin(gl::POINTS);
    gl.vertex4f(p[0], p[1], p[2], p[3]);
    gl.end();
    let n = gl.render_mode(gl::RENDER);
    assert_eq!(gl.get_error(), gl::NO_ERROR);
    // POINT_TOKEN, then x y z w, r g b a, s t r q.
    assert_eq!(n, 13, "one point fed back");
    buffer[9..13].try_into().unwrap()
}

fn assert_close(actual: [f32; 4], expected: [f32; 4]) {
    for (a, e) in actual.iter().zip(expected) {
        assert!((a - e).abs() < 1e-5, "{actual:?} != {expected:?}");
    }
}

fn enable_all(gl: &mut Gl) {
    for cap in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R, gl::TEXTURE_GEN_Q] {
        gl.enable(cap);
    }
}

const COORDS: [u32; 4] = [gl::S, gl::T, gl::R, gl::Q];

fn mode(gl: &mut Gl, coord: u32) -> i32 {
    let mut v = [0];
    gl.get_tex_geniv(coord, gl::TEXTURE_GEN_MODE, &mut v);
    v[0]
}

fn plane(gl: &mut Gl, coord: u32, pname: u32) -> [f32; 4] {
    let mut v = [f32::NAN; 4];
    gl.get_tex_genfv(coord, pname, &mut v);
    v
}

#[test]
fn initial_state_is_eye_linear_with_the_unit_planes() {
    with_gl(|gl| {
        let expected = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        for unit in 0..2 {
            gl.active_texture(gl::TEXTURE0 + unit);
            for (coord, e) in COORDS.into_iter().zip(expected) {
                assert_eq!(mode(gl, coord), gl::EYE_LINEAR as i32);
                assert_eq!(plane(gl, coord, gl::OBJECT_PLANE), e);
                assert_eq!(plane(gl, coord, gl::EYE_PLANE), e);
                let mut d = [0.0f64; 4];
                gl.get_tex_gendv(coord, gl::OBJECT_PLANE, &mut d);
                assert_eq!(d, e.map(f64::from));
            }
            assert_eq!(gl.is_enabled(gl::TEXTURE_GEN_S), gl::FALSE);
        }
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // Disabled, the attribute passes through.
        gl.tex_coord4f(0.25, 0.5, 0.75, 2.0);
        assert_eq!(texcoords_at(gl, [1.0, 2.0, 3.0, 1.0]), [0.25, 0.5, 0.75, 2.0]);
    })
}

#[test]
fn object_linear_on_every_coordinate() {
    with_gl(|gl| {
        // The modelview plays no part in object-linear generation.
        gl.translatef(1.0, -2.0, 0.5);
        gl.rotatef(30.0, 0.0, 0.0, 1.0);
        let planes =
            [[1.0, 0.0, 0.0, 0.0], [0.0, 2.0, 0.0, 1.0], [0.5, 0.5, 0.5, 0.0], [0.0, 0.0, 1.0, -1.0]];
        for (coord, p) in COORDS.into_iter().zip(planes) {
            gl.tex_geni(coord, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
            gl.tex_genfv(coord, gl::OBJECT_PLANE, &p);
        }
        enable_all(gl);
        // (1, 2, 3, 2) · planes.
        assert_close(texcoords_at(gl, [1.0, 2.0, 3.0, 2.0]), [1.0, 6.0, 3.0, 1.0]);
        for (coord, p) in COORDS.into_iter().zip(planes) {
            assert_eq!(mode(gl, coord), gl::OBJECT_LINEAR as i32);
            assert_eq!(plane(gl, coord, gl::OBJECT_PLANE), p);
        }
    })
}

#[test]
fn only_the_enabled_coordinates_are_generated() {
    with_gl(|gl| {
        gl.tex_geni(gl::T, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        gl.tex_genfv(gl::T, gl::OBJECT_PLANE, &[0.0, 0.0, 1.0, 0.0]);
        gl.enable(gl::TEXTURE_GEN_T);
        gl.tex_coord4f(0.25, 0.5, 0.75, 1.0);
        assert_close(texcoords_at(gl, [1.0, 2.0, 3.0, 1.0]), [0.25, 3.0, 0.75, 1.0]);
    })
}

#[test]
fn the_eye_plane_is_carried_by_the_modelview_at_specification() {
    with_gl(|gl| {
        gl.translatef(1.0, 2.0, 3.0);
        for coord in COORDS {
            gl.tex_geni(coord, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
        }
        gl.tex_genfv(gl::S, gl::EYE_PLANE, &[1.0, 0.0, 0.0, 0.0]);
        gl.tex_genfv(gl::T, gl::EYE_PLANE, &[0.0, 1.0, 0.0, 0.0]);
        gl.tex_genfv(gl::R, gl::EYE_PLANE, &[0.0, 0.0, 1.0, 0.0]);
        gl.tex_genfv(gl::Q, gl::EYE_PLANE, &[0.0, 0.0, 0.0, 1.0]);
        // p' = p · M⁻¹, M⁻¹ = translate(−1, −2, −3).
        assert_eq!(plane(gl, gl::S, gl::EYE_PLANE), [1.0, 0.0, 0.0, -1.0]);
        assert_eq!(plane(gl, gl::T, gl::EYE_PLANE), [0.0, 1.0, 0.0, -2.0]);
        assert_eq!(plane(gl, gl::R, gl::EYE_PLANE), [0.0, 0.0, 1.0, -3.0]);
        assert_eq!(plane(gl, gl::Q, gl::EYE_PLANE), [0.0, 0.0, 0.0, 1.0]);
        // The object plane is stored as given.
        gl.tex_genfv(gl::S, gl::OBJECT_PLANE, &[1.0, 0.0, 0.0, 0.0]);
        assert_eq!(plane(gl, gl::S, gl::OBJECT_PLANE), [1.0, 0.0, 0.0, 0.0]);
        enable_all(gl);
        // Under the same modelview the planes act on object coordinates.
        assert_close(texcoords_at(gl, [0.5, -1.0, 2.0, 1.0]), [0.5, -1.0, 2.0, 1.0]);
        // A later modelview changes the eye coordinates, not the stored planes.
        gl.load_identity();
        gl.scalef(2.0, 2.0, 2.0);
        assert_eq!(plane(gl, gl::S, gl::EYE_PLANE), [1.0, 0.0, 0.0, -1.0]);
        // eye = (1, −2, 4, 1).
        assert_close(texcoords_at(gl, [0.5, -1.0, 2.0, 1.0]), [0.0, -4.0, 1.0, 1.0]);
    })
}

#[test]
fn sphere_map_on_s_and_t() {
    with_gl(|gl| {
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
        gl.tex_genf(gl::T, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as f32);
        gl.enable(gl::TEXTURE_GEN_S);
        gl.enable(gl::TEXTURE_GEN_T);
        gl.normal3f(0.0, 0.0, 1.0);
        gl.tex_coord4f(9.0, 9.0, 0.25, 0.75);
        // u = (0.6, 0, −0.8), r = u − 2n(n·u) = (0.6, 0, 0.8), m = 2√3.6.
        let m = 2.0 * 3.6f32.sqrt();
        assert_close(texcoords_at(gl, [3.0, 0.0, -4.0, 1.0]), [0.6 / m + 0.5, 0.5, 0.25, 0.75]);
        // u is the eye position's direction: scaling the position or its w keeps it.
        assert_close(texcoords_at(gl, [6.0, 0.0, -8.0, 2.0]), [0.6 / m + 0.5, 0.5, 0.25, 0.75]);
        // The normal in eye space: a rotation of the modelview turns both.
        gl.rotatef(90.0, 0.0, 0.0, 1.0);
        // eye = (0, 3, −4), n = (0, 0, 1): r = (0, 0.6, 0.8).
        assert_close(texcoords_at(gl, [3.0, 0.0, -4.0, 1.0]), [0.5, 0.6 / m + 0.5, 0.25, 0.75]);
        // At the eye u has no direction: s and t are NaN (as in Mesa), r and q stay.
        gl.load_identity();
        let at_eye = texcoords_at(gl, [0.0, 0.0, 0.0, 1.0]);
        assert!(at_eye[0].is_nan() && at_eye[1].is_nan(), "{at_eye:?}");
        assert_eq!(at_eye[2..], [0.25, 0.75]);
    })
}

#[test]
fn reflection_map_on_s_t_and_r() {
    with_gl(|gl| {
        for coord in [gl::S, gl::T, gl::R] {
            gl.tex_geni(coord, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
        }
        enable_all(gl);
        gl.disable(gl::TEXTURE_GEN_Q);
        gl.normal3f(0.0, 0.0, 1.0);
        gl.tex_coord4f(9.0, 9.0, 9.0, 0.5);
        assert_close(texcoords_at(gl, [3.0, 0.0, -4.0, 1.0]), [0.6, 0.0, 0.8, 0.5]);
        // A normal facing away reflects the same way: r depends on n's line only.
        gl.normal3f(0.0, 0.0, -1.0);
        assert_close(texcoords_at(gl, [3.0, 0.0, -4.0, 1.0]), [0.6, 0.0, 0.8, 0.5]);
        // Off-axis: u = (0, 0, −1), n = (0, √½, √½): r = (0, 1, 0).
        let h = 0.5f32.sqrt();
        gl.normal3f(0.0, h, h);
        assert_close(texcoords_at(gl, [0.0, 0.0, -4.0, 1.0]), [0.0, 1.0, 0.0, 0.5]);
    })
}

#[test]
fn normal_map_on_s_t_and_r_follows_normalize() {
    with_gl(|gl| {
        for coord in [gl::S, gl::T, gl::R] {
            gl.tex_geni(coord, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
        }
        for cap in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R] {
            gl.enable(cap);
        }
        gl.normal3f(0.0, 3.0, 4.0);
        gl.tex_coord4f(9.0, 9.0, 9.0, 0.5);
        assert_close(texcoords_at(gl, [1.0, 1.0, 1.0, 1.0]), [0.0, 3.0, 4.0, 0.5]);
        gl.enable(gl::NORMALIZE);
        assert_close(texcoords_at(gl, [1.0, 1.0, 1.0, 1.0]), [0.0, 0.6, 0.8, 0.5]);
        gl.disable(gl::NORMALIZE);
        // The normal matrix (inverse transpose): a scale by 2 halves the normal;
        // GL_RESCALE_NORMAL restores its length.
        gl.scalef(2.0, 2.0, 2.0);
        assert_close(texcoords_at(gl, [1.0, 1.0, 1.0, 1.0]), [0.0, 1.5, 2.0, 0.5]);
        gl.enable(gl::RESCALE_NORMAL);
        assert_close(texcoords_at(gl, [1.0, 1.0, 1.0, 1.0]), [0.0, 3.0, 4.0, 0.5]);
    })
}

#[test]
fn the_texture_matrix_applies_after_generation() {
    with_gl(|gl| {
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        gl.tex_genfv(gl::S, gl::OBJECT_PLANE, &[1.0, 0.0, 0.0, 0.0]);
        gl.enable(gl::TEXTURE_GEN_S);
        gl.matrix_mode(gl::TEXTURE);
        gl.translatef(0.5, 0.0, 0.0);
        gl.scalef(2.0, 1.0, 1.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.tex_coord4f(0.0, 0.25, 0.0, 1.0);
        // s = 3 generated, then 2s + 0.5.
        assert_close(texcoords_at(gl, [3.0, 1.0, 0.0, 1.0]), [6.5, 0.25, 0.0, 1.0]);
    })
}

#[test]
fn the_active_unit_is_the_one_set_and_queried() {
    with_gl(|gl| {
        gl.active_texture(gl::TEXTURE1);
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
        gl.tex_genfv(gl::S, gl::OBJECT_PLANE, &[0.0, 0.0, 7.0, 0.0]);
        gl.enable(gl::TEXTURE_GEN_S);
        assert_eq!(mode(gl, gl::S), gl::SPHERE_MAP as i32);
        gl.active_texture(gl::TEXTURE0);
        assert_eq!(mode(gl, gl::S), gl::EYE_LINEAR as i32);
        assert_eq!(plane(gl, gl::S, gl::OBJECT_PLANE), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(gl.is_enabled(gl::TEXTURE_GEN_S), gl::FALSE);
        // Feedback reports unit 0, which generates nothing.
        gl.tex_coord4f(0.25, 0.5, 0.0, 1.0);
        assert_eq!(texcoords_at(gl, [1.0, 1.0, 1.0, 1.0]), [0.25, 0.5, 0.0, 1.0]);
    })
}

#[test]
fn integer_and_double_forms() {
    with_gl(|gl| {
        gl.tex_geniv(gl::S, gl::TEXTURE_GEN_MODE, &[gl::OBJECT_LINEAR as i32]);
        gl.tex_geniv(gl::S, gl::OBJECT_PLANE, &[1, 2, 3, 4]);
        assert_eq!(plane(gl, gl::S, gl::OBJECT_PLANE), [1.0, 2.0, 3.0, 4.0]);
        gl.tex_gendv(gl::T, gl::OBJECT_PLANE, &[0.5, 1.5, -2.5, 0.25]);
        gl.tex_gend(gl::T, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as f64);
        gl.tex_gendv(gl::R, gl::TEXTURE_GEN_MODE, &[gl::NORMAL_MAP as f64]);
        assert_eq!(mode(gl, gl::T), gl::OBJECT_LINEAR as i32);
        assert_eq!(mode(gl, gl::R), gl::NORMAL_MAP as i32);
        let mut d = [0.0f64; 4];
        gl.get_tex_gendv(gl::T, gl::OBJECT_PLANE, &mut d);
        assert_eq!(d, [0.5, 1.5, -2.5, 0.25]);
        // Integer queries round (§6.1.2).
        let mut i = [0; 4];
        gl.get_tex_geniv(gl::T, gl::OBJECT_PLANE, &mut i);
        assert_eq!(i, [1, 2, -3, 0]);
        let mut f = [0.0];
        gl.get_tex_genfv(gl::R, gl::TEXTURE_GEN_MODE, &mut f);
        assert_eq!(f, [gl::NORMAL_MAP as f32]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

/// A command expected to fail: what it tests, the call, the error.
type BadCall = (&'static str, Box<dyn Fn(&mut Gl)>, u32);

/// Every coordinate's mode and planes on the active unit.
fn snapshot(gl: &mut Gl) -> Vec<[f32; 4]> {
    COORDS
        .into_iter()
        .flat_map(|c| {
            let m = [mode(gl, c) as f32; 4];
            [m, plane(gl, c, gl::OBJECT_PLANE), plane(gl, c, gl::EYE_PLANE)]
        })
        .collect()
}

#[test]
fn errors_change_nothing() {
    with_gl(|gl| {
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
        gl.tex_genfv(gl::R, gl::OBJECT_PLANE, &[1.0, 2.0, 3.0, 4.0]);
        let before = snapshot(gl);
        let bad: [BadCall; 13] = [
            (
                "coord",
                Box::new(|gl| gl.tex_geni(gl::TEXTURE_2D, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32)),
                gl::INVALID_ENUM,
            ),
            (
                "pname",
                Box::new(|gl| gl.tex_geni(gl::S, gl::TEXTURE_ENV_MODE, gl::OBJECT_LINEAR as i32)),
                gl::INVALID_ENUM,
            ),
            (
                "plane pname",
                Box::new(|gl| gl.tex_genfv(gl::S, gl::TEXTURE_GEN_S, &[0.0; 4])),
                gl::INVALID_ENUM,
            ),
            (
                "mode",
                Box::new(|gl| gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::LINEAR as i32)),
                gl::INVALID_ENUM,
            ),
            (
                "sphere r",
                Box::new(|gl| gl.tex_geni(gl::R, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32)),
                gl::INVALID_ENUM,
            ),
            (
                "sphere q",
                Box::new(|gl| gl.tex_geni(gl::Q, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32)),
                gl::INVALID_ENUM,
            ),
            (
                "normal q",
                Box::new(|gl| gl.tex_geni(gl::Q, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32)),
                gl::INVALID_ENUM,
            ),
            (
                "reflection q",
                Box::new(|gl| gl.tex_genf(gl::Q, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as f32)),
                gl::INVALID_ENUM,
            ),
            ("scalar plane", Box::new(|gl| gl.tex_genf(gl::S, gl::OBJECT_PLANE, 5.0)), gl::INVALID_ENUM),
            ("scalar eye plane", Box::new(|gl| gl.tex_gend(gl::T, gl::EYE_PLANE, 5.0)), gl::INVALID_ENUM),
            ("too few", Box::new(|gl| gl.tex_genfv(gl::S, gl::EYE_PLANE, &[1.0, 2.0])), gl::INVALID_VALUE),
            (
                "get coord",
                Box::new(|gl| gl.get_tex_genfv(gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_MODE, &mut [0.0])),
                gl::INVALID_ENUM,
            ),
            (
                "get pname",
                Box::new(|gl| gl.get_tex_geniv(gl::S, gl::TEXTURE_GEN_S, &mut [0])),
                gl::INVALID_ENUM,
            ),
        ];
        for (what, call, error) in &bad {
            call(gl);
            assert_eq!(gl.get_error(), *error, "{what}");
            assert_eq!(snapshot(gl), before, "{what}");
        }
        // Between glBegin and glEnd.
        gl.begin(gl::POINTS);
        gl.tex_genfv(gl::S, gl::OBJECT_PLANE, &[9.0; 4]);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.begin(gl::POINTS);
        gl.get_tex_geniv(gl::S, gl::TEXTURE_GEN_MODE, &mut [0]);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        assert_eq!(snapshot(gl), before);
        // The first error wins.
        gl.tex_geni(gl::Q, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
        gl.begin(gl::POINTS);
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}

#[test]
fn push_and_pop_attrib_restore_the_texture_bit() {
    with_gl(|gl| {
        gl.active_texture(gl::TEXTURE1);
        gl.tex_geni(gl::T, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
        gl.tex_genfv(gl::Q, gl::EYE_PLANE, &[1.0, 2.0, 3.0, 4.0]);
        gl.enable(gl::TEXTURE_GEN_T);
        let unit1 = snapshot(gl);
        gl.active_texture(gl::TEXTURE0);
        let unit0 = snapshot(gl);
        gl.push_attrib(gl::TEXTURE_BIT);
        for unit in [gl::TEXTURE0, gl::TEXTURE1] {
            gl.active_texture(unit);
            for coord in COORDS {
                gl.tex_geni(coord, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
                gl.tex_genfv(coord, gl::OBJECT_PLANE, &[5.0; 4]);
                gl.tex_genfv(coord, gl::EYE_PLANE, &[6.0; 4]);
            }
            gl.disable(gl::TEXTURE_GEN_T);
            gl.enable(gl::TEXTURE_GEN_S);
        }
        assert_ne!(snapshot(gl), unit1);
        gl.pop_attrib();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // The active unit is texture state too: back to unit 0.
        assert_eq!(snapshot(gl), unit0);
        assert_eq!(gl.is_enabled(gl::TEXTURE_GEN_S), gl::FALSE);
        gl.active_texture(gl::TEXTURE1);
        assert_eq!(snapshot(gl), unit1);
        assert_eq!(gl.is_enabled(gl::TEXTURE_GEN_T), gl::TRUE);
        assert_eq!(gl.is_enabled(gl::TEXTURE_GEN_S), gl::FALSE);
        // Another group leaves texgen alone.
        gl.push_attrib(gl::TRANSFORM_BIT);
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        gl.pop_attrib();
        assert_eq!(mode(gl, gl::S), gl::OBJECT_LINEAR as i32);
    })
}

#[test]
fn display_lists_record_and_transform_at_execution() {
    with_gl(|gl| {
        let list = gl.gen_lists(1);
        gl.new_list(list, gl::COMPILE);
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
        gl.tex_genfv(gl::S, gl::EYE_PLANE, &[1.0, 0.0, 0.0, 0.0]);
        gl.tex_gendv(gl::T, gl::OBJECT_PLANE, &[0.0, 2.0, 0.0, 0.0]);
        gl.tex_gend(gl::T, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as f64);
        gl.tex_geniv(gl::R, gl::TEXTURE_GEN_MODE, &[gl::NORMAL_MAP as i32]);
        // An error is raised when the list executes.
        gl.tex_geni(gl::Q, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
        gl.end_list();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // Compiling changed nothing.
        assert_eq!(mode(gl, gl::T), gl::EYE_LINEAR as i32);
        assert_eq!(plane(gl, gl::S, gl::EYE_PLANE), [1.0, 0.0, 0.0, 0.0]);
        // The eye plane takes the modelview current when the list runs.
        gl.translatef(3.0, 0.0, 0.0);
        gl.call_list(list);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        assert_eq!(plane(gl, gl::S, gl::EYE_PLANE), [1.0, 0.0, 0.0, -3.0]);
        assert_eq!(plane(gl, gl::T, gl::OBJECT_PLANE), [0.0, 2.0, 0.0, 0.0]);
        assert_eq!(mode(gl, gl::T), gl::OBJECT_LINEAR as i32);
        assert_eq!(mode(gl, gl::R), gl::NORMAL_MAP as i32);
        assert_eq!(mode(gl, gl::Q), gl::EYE_LINEAR as i32);
        // A stored batch drawn with generation on.
        gl.enable(gl::TEXTURE_GEN_S);
        gl.enable(gl::TEXTURE_GEN_T);
        let points = gl.gen_lists(1);
        gl.new_list(points, gl::COMPILE);
        gl.begin(gl::POINTS);
        gl.vertex4f(1.0, 1.5, 0.0, 1.0);
        gl.end();
        gl.end_list();
        let mut buffer = vec![-1.0f32; 64];
        // SAFETY: the buffer outlives the feedback mode, which ends below.
        unsafe { gl.feedback_buffer(64, gl::_4D_COLOR_TEXTURE, buffer.as_mut_ptr()) };
        gl.render_mode(gl::FEEDBACK);
        gl.call_list(points);
        assert_eq!(gl.render_mode(gl::RENDER), 13);
        // s = the original x (eye x − 3), t = 2y.
        assert_close(buffer[9..13].try_into().unwrap(), [1.0, 3.0, 0.0, 1.0]);
    })
}

#[test]
fn generation_on_an_unused_unit_draws_as_before() {
    with_gl(|gl| {
        gl.active_texture(gl::TEXTURE3);
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
        enable_all(gl);
        gl.active_texture(gl::TEXTURE0);
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
        gl.enable(gl::TEXTURE_GEN_S);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.begin(gl::TRIANGLES);
        gl.vertex4f(-10.0, -10.0, 0.0, 1.0);
        gl.vertex4f(10.0, -10.0, 0.0, 1.0);
        gl.vertex4f(0.0, 10.0, 0.0, 1.0);
        gl.end();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(gl.framebuffer().front[SIZE / 2 * SIZE + SIZE / 2], [0, 255, 0, 255]);
    })
}

#[test]
fn the_raster_position_generates_its_coordinates() {
    with_gl(|gl| {
        gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        gl.tex_genfv(gl::S, gl::OBJECT_PLANE, &[0.0, 0.0, 2.0, 1.0]);
        gl.tex_geni(gl::T, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
        gl.enable(gl::TEXTURE_GEN_S);
        gl.enable(gl::TEXTURE_GEN_T);
        gl.normal3f(0.0, 3.0, 4.0);
        gl.enable(gl::NORMALIZE);
        gl.tex_coord4f(0.25, 0.5, 0.75, 1.0);
        gl.matrix_mode(gl::TEXTURE);
        gl.scalef(1.0, 1.0, 2.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.raster_pos4f(1.0, 2.0, 3.0, 1.0);
        let mut v = [0.0f32; 4];
        gl.get_floatv(gl::CURRENT_RASTER_TEXTURE_COORDS, &mut v);
        // s = 2z + w, t = the normalized normal's y, r through the texture matrix.
        assert_close(v, [7.0, 0.6, 1.5, 1.0]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
}
