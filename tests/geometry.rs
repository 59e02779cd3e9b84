//! Geometry end to end: immediate mode through transforms, clipping, viewport and
//! rasterization into pixels, checked exactly where the spec is exact.

use minigl::gl;
use minigl::{Context, Gl};

fn render(size: usize, f: impl FnOnce(&mut Gl)) -> Vec<[u8; 4]> {
    let ctx = Context::builder(size, size).build().unwrap();
    ctx.with(|gl| {
        f(gl);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        gl.framebuffer().front.to_vec()
    })
    .unwrap()
}

fn lit(pixels: &[[u8; 4]]) -> usize {
    pixels.iter().filter(|p| **p != [0; 4]).count()
}

#[test]
fn a_full_screen_quad_covers_every_pixel_once() {
    let px = render(16, |gl| {
        gl.begin(gl::QUADS);
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.vertex4f(x, y, 0.0, 1.0);
        }
        gl.end();
    });
    assert!(px.iter().all(|p| *p == [255, 0, 0, 255]));
}

#[test]
fn smooth_colour_interpolates_and_flat_takes_the_provoking_vertex() {
    let draw = |gl: &mut Gl| {
        gl.begin(gl::TRIANGLES);
        gl.color4f(1.0, 0.0, 0.0, 1.0);
        gl.vertex4f(-1.0, -1.0, 0.0, 1.0);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.vertex4f(3.0, -1.0, 0.0, 1.0);
        gl.color4f(0.0, 0.0, 1.0, 1.0);
        gl.vertex4f(-1.0, 3.0, 0.0, 1.0);
        gl.end();
    };
    let smooth = render(8, draw);
    assert!(smooth[0][0] > 200 && smooth[7][1] > 100 && smooth[7 * 8][2] > 100);
    let flat = render(8, |gl| {
        gl.shade_model(gl::FLAT);
        draw(gl)
    });
    assert!(flat.iter().all(|p| *p == [0, 0, 255, 255]));
}

#[test]
fn perspective_correct_interpolation() {
    // A quad receding in depth: colour at the screen midpoint is not the average.
    let px = render(64, |gl| {
        gl.matrix_mode(gl::PROJECTION);
        gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.begin(gl::QUADS);
        gl.color4f(0.0, 0.0, 0.0, 1.0);
        gl.vertex4f(-1.0, -1.0, -1.0, 1.0);
        gl.vertex4f(1.0, -1.0, -1.0, 1.0);
        gl.color4f(1.0, 1.0, 1.0, 1.0);
        gl.vertex4f(5.0, 1.0, -5.0, 1.0);
        gl.vertex4f(-5.0, 1.0, -5.0, 1.0);
        gl.end();
    });
    // The top edge is at y = 1/5·… of the screen: the far edge projects to y_ndc = 0.2.
    let middle_row = (0..64).find(|&y| px[y * 64 + 32][0] > 127).unwrap();
    // Linear-in-screen interpolation would cross ½ halfway between rows 0 and ~38;
    // perspective-correct crosses much later (closer to the far edge).
    assert!(middle_row > 25, "row {middle_row}");
}

#[test]
fn geometry_behind_the_eye_is_clipped_not_inverted() {
    let px = render(32, |gl| {
        gl.matrix_mode(gl::PROJECTION);
        gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
        gl.matrix_mode(gl::MODELVIEW);
        gl.begin(gl::TRIANGLES);
        // Two vertices behind the eye (z > 0), one in front.
        gl.vertex4f(-1.0, -1.0, 5.0, 1.0);
        gl.vertex4f(1.0, -1.0, 5.0, 1.0);
        gl.vertex4f(0.0, 0.5, -2.0, 1.0);
        gl.end();
    });
    let n = lit(&px);
    assert!(n > 0 && n < 32 * 32 / 2, "{n} pixels lit");
}

#[test]
fn user_clip_planes_cut_in_eye_space() {
    let px = render(16, |gl| {
        gl.clip_plane(gl::CLIP_PLANE0, &[-1.0, 0.0, 0.0, 0.0]); // keep x ≤ 0
        gl.enable(gl::CLIP_PLANE0);
        gl.rectf(-1.0, -1.0, 1.0, 1.0);
    });
    assert!((0..16).all(|y| px[y * 16 + 7] != [0; 4] && px[y * 16 + 8] == [0; 4]));
}

#[test]
fn lines_and_points_reach_their_pixels() {
    let px = render(8, |gl| {
        gl.ortho(0.0, 8.0, 0.0, 8.0, -1.0, 1.0);
        gl.begin(gl::POINTS);
        gl.vertex4f(2.5, 5.5, 0.0, 1.0);
        gl.end();
        gl.begin(gl::LINES);
        gl.vertex4f(0.5, 1.5, 0.0, 1.0);
        gl.vertex4f(6.5, 1.5, 0.0, 1.0);
        gl.end();
    });
    assert_eq!(px[5 * 8 + 2], [255; 4]);
    assert_eq!((0..8).filter(|&x| px[8 + x] == [255; 4]).count(), 6);
    assert_eq!(lit(&px), 7);
}

#[test]
fn begin_end_rules() {
    let ctx = Context::builder(4, 4).build().unwrap();
    ctx.with(|gl| {
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        gl.begin(0x1234);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
        gl.begin(gl::TRIANGLES);
        gl.viewport(0, 0, 1, 1);
        gl.begin(gl::POINTS);
        gl.color4f(0.5, 0.5, 0.5, 1.0); // legal inside
        gl.end();
        assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
        let mut v = [0; 4];
        gl.get_integerv(gl::VIEWPORT, &mut v);
        assert_eq!(v, [0, 0, 4, 4]);
        gl.push_matrix();
        gl.pop_matrix();
        gl.pop_matrix();
        assert_eq!(gl.get_error(), gl::STACK_UNDERFLOW);
        gl.frustum(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        gl.ortho(0.0, 0.0, 0.0, 1.0, -1.0, 1.0);
        assert_eq!(gl.get_error(), gl::INVALID_VALUE);
        gl.matrix_mode(gl::COLOR);
        assert_eq!(gl.get_error(), gl::INVALID_ENUM);
    })
    .unwrap();
}
