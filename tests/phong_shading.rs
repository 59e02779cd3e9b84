//! Phong shading (`glShadeModel(MGL_PHONG)`) and the Phong reflection model
//! (`glHint(MGL_REFLECTION_MODEL_HINT, MGL_PHONG)`), minigl's extensions beyond GL, so
//! there is no OSMesa reference: golden images rendered by minigl and checked in
//! (`tests/golden/`, reviewed by eye when made), plus properties that hold whatever the
//! pixels — Phong shading equals Gouraud shading where the lighting is constant over a
//! plane, lights the inside of a large polygon that per-vertex lighting misses, and the
//! state its enums name behaves as GL state does.
//!
//! `MINIGL_BLESS=1 cargo test --test phong_shading` rewrites the golden images.

use minigl::gl;
use minigl::{Context, Gl};
use std::f32::consts::{PI, TAU};
use std::path::PathBuf;

const SIZE: usize = 96;

fn context() -> Context {
    Context::builder(SIZE, SIZE).depth_stencil(24, 8).build().unwrap()
}

/// Runs `f` on a fresh context with lighting set up, returns the colour buffer (bottom
/// row first) and asserts no GL error.
fn render(f: impl FnOnce(&mut Gl)) -> Vec<[u8; 4]> {
    context()
        .with(|gl| {
            gl.clear_color(0.05, 0.05, 0.1, 1.0);
            gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            gl.enable(gl::DEPTH_TEST);
            gl.enable(gl::LIGHTING);
            gl.enable(gl::LIGHT0);
            gl.matrix_mode(gl::PROJECTION);
            gl.load_identity();
            gl.frustum(-0.5, 0.5, -0.5, 0.5, 1.5, 10.0);
            gl.matrix_mode(gl::MODELVIEW);
            gl.load_identity();
            f(gl);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            gl.framebuffer().front.to_vec()
        })
        .unwrap()
}

fn material(gl: &mut Gl, diffuse: [f32; 4], shininess: f32) {
    gl.materialfv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &diffuse);
    gl.materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialf(gl::FRONT_AND_BACK, gl::SHININESS, shininess);
}

fn vertex(gl: &mut Gl, p: [f32; 3], n: [f32; 3]) {
    gl.normal3f(n[0], n[1], n[2]);
    gl.vertex4f(p[0], p[1], p[2], 1.0);
}

/// A unit sphere of 8 × 12 quads.
fn sphere(gl: &mut Gl) {
    let (stacks, slices) = (8, 12);
    for i in 0..stacks {
        let (t0, t1) = (PI * i as f32 / stacks as f32, PI * (i + 1) as f32 / stacks as f32);
        gl.begin(gl::QUAD_STRIP);
        for j in 0..=slices {
            let phi = TAU * j as f32 / slices as f32;
            for t in [t0, t1] {
                let n = [t.sin() * phi.cos(), t.cos(), t.sin() * phi.sin()];
                vertex(gl, n, n);
            }
        }
        gl.end();
    }
}

/// A quad of side 2 in the plane z = 0, facing +z, as one polygon.
fn plane(gl: &mut Gl) {
    gl.begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        vertex(gl, [x, y, 0.0], [0.0, 0.0, 1.0]);
    }
    gl.end();
}

fn lit_sphere(gl: &mut Gl, reflection: u32) {
    gl.lightfv(gl::LIGHT0, gl::POSITION, &[-2.0, 2.0, 1.0, 1.0]);
    gl.light_modeli(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
    gl.shade_model(gl::MGL_PHONG);
    gl.hint(gl::MGL_REFLECTION_MODEL_HINT, reflection);
    gl.translatef(0.0, 0.0, -4.0);
    material(gl, [0.8, 0.3, 0.2, 1.0], 30.0);
    sphere(gl);
}

/// A half cylinder seen from inside and outside: two-sided lighting with a spotlight,
/// attenuation, colour material on the front only, separate specular colour and fog.
fn two_sided_spot(gl: &mut Gl) {
    gl.shade_model(gl::MGL_PHONG);
    gl.light_modeli(gl::LIGHT_MODEL_TWO_SIDE, 1);
    gl.light_modeli(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
    gl.lightfv(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, -2.5, 1.0]);
    gl.lightfv(gl::LIGHT0, gl::SPOT_DIRECTION, &[0.0, -0.3, -1.0]);
    gl.lightf(gl::LIGHT0, gl::SPOT_CUTOFF, 40.0);
    gl.lightf(gl::LIGHT0, gl::SPOT_EXPONENT, 8.0);
    gl.lightf(gl::LIGHT0, gl::LINEAR_ATTENUATION, 0.4);
    material(gl, [0.2, 0.4, 0.9, 1.0], 12.0);
    gl.color_material(gl::FRONT, gl::DIFFUSE);
    gl.enable(gl::COLOR_MATERIAL);
    gl.enable(gl::FOG);
    gl.fogi(gl::FOG_MODE, gl::LINEAR as i32);
    gl.fogf(gl::FOG_START, 3.0);
    gl.fogf(gl::FOG_END, 7.0);
    gl.translatef(0.0, 0.0, -4.0);
    gl.rotatef(-60.0, 0.0, 1.0, 0.0);
    gl.begin(gl::QUAD_STRIP);
    for k in 0..=8 {
        let a = PI * k as f32 / 8.0;
        gl.color4f(0.9, 0.8 - 0.08 * k as f32, 0.1, 1.0);
        let n = [a.cos(), 0.0, a.sin()];
        vertex(gl, [a.cos(), -0.8, a.sin()], n);
        vertex(gl, [a.cos(), 0.8, a.sin()], n);
    }
    gl.end();
}

/// The half cylinder of [`two_sided_spot`], finely tessellated (`segments` around,
/// `rows` up), in shading model `model`.
fn fine_two_sided(model: u32, segments: u32, rows: u32) -> impl FnOnce(&mut Gl) {
    move |gl: &mut Gl| {
        gl.light_modeli(gl::LIGHT_MODEL_TWO_SIDE, 1);
        gl.lightfv(gl::LIGHT0, gl::POSITION, &[0.5, 0.6, -2.0, 1.0]);
        material(gl, [0.2, 0.4, 0.9, 1.0], 6.0);
        gl.materialfv(gl::BACK, gl::AMBIENT_AND_DIFFUSE, &[0.9, 0.5, 0.1, 1.0]);
        gl.shade_model(model);
        gl.translatef(0.0, 0.0, -4.0);
        // The open side half towards the viewer: the inside (back faces) and a strip
        // of the outside (front faces) are both in view.
        gl.rotatef(140.0, 0.0, 1.0, 0.0);
        gl.rotatef(-20.0, 1.0, 0.0, 0.0);
        for r in 0..rows {
            let (y0, y1) = (-0.8 + 1.6 * r as f32 / rows as f32, -0.8 + 1.6 * (r + 1) as f32 / rows as f32);
            gl.begin(gl::QUAD_STRIP);
            for k in 0..=segments {
                let a = PI * k as f32 / segments as f32;
                let n = [a.cos(), 0.0, a.sin()];
                vertex(gl, [a.cos(), y0, a.sin()], n);
                vertex(gl, [a.cos(), y1, a.sin()], n);
            }
            gl.end();
        }
    }
}

/// On a finely tessellated surface per-vertex lighting samples the lighting densely, so
/// Gouraud shading (whose two-sided lighting the conformance suite checks against
/// OSMesa) and Phong shading must nearly agree, front faces and back faces alike.
#[test]
fn phong_approaches_gouraud_on_a_fine_mesh_with_both_faces_lit() {
    let gouraud = render(fine_two_sided(gl::SMOOTH, 96, 24));
    let phong = render(fine_two_sided(gl::MGL_PHONG, 96, 24));
    let background = [13, 13, 26, 255];
    let (mut front_like, mut back_like, mut total, mut worst) = (0, 0, 0u64, 0u8);
    for (g, p) in gouraud.iter().zip(&phong) {
        if *g == background {
            continue;
        }
        // Orange is the back material, blue the front: both faces are in view.
        if g[0] > g[2] {
            back_like += 1
        } else {
            front_like += 1
        }
        for k in 0..3 {
            let d = g[k].abs_diff(p[k]);
            total += d as u64;
            worst = worst.max(d);
        }
    }
    let pixels = front_like + back_like;
    assert!(front_like > 200 && back_like > 200, "front {front_like}, back {back_like} pixels");
    let mean = total as f64 / (3 * pixels) as f64;
    assert!(mean < 1.0 && worst <= 12, "Phong vs Gouraud: mean {mean:.2} steps, worst {worst}");
}

fn golden_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"))
}

/// Compares `pixels` with the golden image `name`: at most one step per channel (the
/// float arithmetic of powf and normalization may round differently on another
/// processor), on every pixel.
fn check_golden(name: &str, pixels: &[[u8; 4]]) {
    let top_down: Vec<u8> = pixels.chunks_exact(SIZE).rev().flatten().flatten().copied().collect();
    let path = golden_path(name);
    if std::env::var_os("MINIGL_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        image::RgbaImage::from_raw(SIZE as u32, SIZE as u32, top_down).unwrap().save(&path).unwrap();
        return;
    }
    let golden = image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; MINIGL_BLESS=1 writes it", path.display()))
        .to_rgba8();
    assert_eq!(golden.dimensions(), (SIZE as u32, SIZE as u32));
    let worst = golden.as_raw().iter().zip(&top_down).map(|(a, b)| a.abs_diff(*b)).max().unwrap();
    assert!(worst <= 1, "{name}: differs from its golden image by up to {worst} steps");
}

#[test]
fn golden_blinn_phong_highlight() {
    check_golden("phong_sphere_blinn_phong", &render(|gl| lit_sphere(gl, gl::MGL_BLINN_PHONG)));
}

#[test]
fn golden_phong_reflection_highlight() {
    check_golden("phong_sphere_phong_reflection", &render(|gl| lit_sphere(gl, gl::MGL_PHONG)));
}

#[test]
fn golden_two_sided_spotlight() {
    check_golden("phong_two_sided_spotlight", &render(two_sided_spot));
}

/// A plane under a directional light with an infinite viewer is lit alike at every
/// point: per-fragment and per-vertex lighting agree, bit for bit.
#[test]
fn phong_equals_gouraud_on_a_plane_under_a_directional_light() {
    let scene = |model: u32| {
        move |gl: &mut Gl| {
            gl.lightfv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
            gl.shade_model(model);
            material(gl, [0.6, 0.4, 0.3, 1.0], 10.0);
            gl.translatef(0.0, 0.0, -3.0);
            gl.rotatef(30.0, 1.0, 0.0, 0.0);
            plane(gl);
        }
    };
    let (gouraud, phong) = (render(scene(gl::SMOOTH)), render(scene(gl::MGL_PHONG)));
    let lit = gouraud.iter().filter(|&&p| p != [13, 13, 26, 255]).count();
    assert!(lit > SIZE * SIZE / 3, "the plane covers the view: {lit} pixels");
    assert!(gouraud == phong, "Phong and Gouraud shading differ on the plane");
}

/// A positional light close to the middle of one large quad: the vertices are lit
/// dimly (far and at a grazing angle), the middle brightly. Gouraud shading only
/// interpolates the dim corners; Phong shading lights the middle.
#[test]
fn phong_lights_what_the_vertices_miss() {
    let scene = |model: u32| {
        move |gl: &mut Gl| {
            gl.translatef(0.0, 0.0, -3.0);
            gl.lightfv(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, 0.3, 1.0]);
            gl.shade_model(model);
            material(gl, [0.7, 0.7, 0.7, 1.0], 20.0);
            plane(gl);
        }
    };
    let (gouraud, phong) = (render(scene(gl::SMOOTH)), render(scene(gl::MGL_PHONG)));
    let centre = (SIZE / 2) * SIZE + SIZE / 2;
    assert!(phong[centre][0] >= 250, "Phong centre {:?}", phong[centre]);
    assert!(gouraud[centre][0] < 120, "Gouraud centre {:?}", gouraud[centre]);
    // Without lighting MGL_PHONG is smooth shading.
    let unlit = |model: u32| {
        render(move |gl| {
            gl.disable(gl::LIGHTING);
            gl.shade_model(model);
            gl.translatef(0.0, 0.0, -3.0);
            gl.begin(gl::TRIANGLES);
            for (c, p) in [
                ([1.0, 0.0, 0.0], [-1.0, -1.0]),
                ([0.0, 1.0, 0.0], [1.0, -1.0]),
                ([0.0, 0.0, 1.0], [0.0, 1.0]),
            ] {
                gl.color4f(c[0], c[1], c[2], 1.0);
                gl.vertex4f(p[0], p[1], 0.0, 1.0);
            }
            gl.end();
        })
    };
    assert!(unlit(gl::MGL_PHONG) == unlit(gl::SMOOTH));
}

/// The same exponent gives Phong's reflection model a tighter highlight than
/// Blinn-Phong's: fewer near-white pixels.
#[test]
fn phong_reflection_narrows_the_highlight() {
    let bright = |pixels: &[[u8; 4]]| pixels.iter().filter(|p| p[1] > 200).count();
    let blinn = bright(&render(|gl| lit_sphere(gl, gl::MGL_BLINN_PHONG)));
    let phong = bright(&render(|gl| lit_sphere(gl, gl::MGL_PHONG)));
    assert!(blinn > 0 && phong > 0 && phong < blinn, "bright pixels: Blinn-Phong {blinn}, Phong {phong}");
}

fn integer(gl: &mut Gl, pname: u32) -> i32 {
    let mut v = [0];
    gl.get_integerv(pname, &mut v);
    v[0]
}

#[test]
fn shade_model_and_reflection_hint_are_gl_state() {
    context()
        .with(|gl| {
            assert_eq!(integer(gl, gl::SHADE_MODEL), gl::SMOOTH as i32);
            assert_eq!(integer(gl, gl::MGL_REFLECTION_MODEL_HINT), gl::MGL_BLINN_PHONG as i32);
            gl.shade_model(gl::MGL_PHONG);
            assert_eq!(integer(gl, gl::SHADE_MODEL), gl::MGL_PHONG as i32);
            gl.hint(gl::MGL_REFLECTION_MODEL_HINT, gl::MGL_PHONG);
            assert_eq!(integer(gl, gl::MGL_REFLECTION_MODEL_HINT), gl::MGL_PHONG as i32);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            // The hint takes its own two modes, not GL's; errors change nothing.
            for mode in [gl::NICEST, gl::FASTEST, gl::DONT_CARE, gl::SMOOTH] {
                gl.hint(gl::MGL_REFLECTION_MODEL_HINT, mode);
                assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            }
            gl.hint(gl::FOG_HINT, gl::MGL_PHONG);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            assert_eq!(integer(gl, gl::MGL_REFLECTION_MODEL_HINT), gl::MGL_PHONG as i32);
            // GL_LIGHTING_BIT saves the shade model, GL_HINT_BIT the hint.
            gl.push_attrib(gl::LIGHTING_BIT | gl::HINT_BIT);
            gl.shade_model(gl::FLAT);
            gl.hint(gl::MGL_REFLECTION_MODEL_HINT, gl::MGL_BLINN_PHONG);
            gl.pop_attrib();
            assert_eq!(integer(gl, gl::SHADE_MODEL), gl::MGL_PHONG as i32);
            assert_eq!(integer(gl, gl::MGL_REFLECTION_MODEL_HINT), gl::MGL_PHONG as i32);
            gl.push_attrib(gl::LIGHTING_BIT);
            gl.hint(gl::MGL_REFLECTION_MODEL_HINT, gl::MGL_BLINN_PHONG);
            gl.pop_attrib();
            assert_eq!(integer(gl, gl::MGL_REFLECTION_MODEL_HINT), gl::MGL_BLINN_PHONG as i32);
            // Not between glBegin and glEnd.
            gl.begin(gl::POINTS);
            gl.hint(gl::MGL_REFLECTION_MODEL_HINT, gl::MGL_PHONG);
            gl.end();
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        })
        .unwrap();
}
