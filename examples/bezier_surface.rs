//! Draws curved surfaces the way old programs do, with evaluators (GL 2.1 §5.1), and
//! picks them with selection (§5.2); writes `bezier_surface.png` (or the path given).
//!
//! A bicubic Bézier patch (`glMap2f`, 4 × 4 control points) is drawn as a lit mesh with
//! `GL_AUTO_NORMAL` (`glMapGrid2f` + `glEvalMesh2(GL_FILL)`), its control net as lines,
//! and a cubic curve above it from `glMap1f` with a colour map (`glEvalMesh1(GL_LINE)`).
//! (Lit one-sided: a grid cell's quad runs clockwise in (u, v), so with u and v along
//! x and y it faces away from a viewer its analytic normal faces, and two-sided
//! lighting would light its back.) Then the same scene is drawn again in selection mode with a pick matrix around the
//! centre of the window, and the names hit are printed with their depths.

use minigl::{ColorBufferId, Context, Gl, gl};

const SIZE: usize = 256;

/// The patch: a 4 × 4 grid over [−1.5, 1.5]² with a bump and a dip.
fn control_points() -> [[[f32; 3]; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let (x, y) = (-1.5 + i as f32, -1.5 + j as f32);
            let z = match (i, j) {
                (1, 1) | (1, 2) => 2.0,
                (2, 2) => -1.5,
                (3, 0) => 1.0,
                _ => 0.0,
            };
            [x, y, z]
        })
    })
}

fn view(gl: &mut Gl) {
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.translatef(0.0, -0.6, -9.0);
    gl.rotatef(-55.0, 1.0, 0.0, 0.0);
    gl.rotatef(30.0, 0.0, 0.0, 1.0);
}

fn scene(gl: &mut Gl) {
    let p = control_points();
    let flat: Vec<f32> = p.iter().flatten().flatten().copied().collect();
    // The lit surface, 24 × 24 quads.
    gl.push_name(1);
    gl.enable(gl::LIGHTING);
    gl.map2f(gl::MAP2_VERTEX_3, 0.0, 1.0, 12, 4, 0.0, 1.0, 3, 4, &flat);
    gl.enable(gl::MAP2_VERTEX_3);
    gl.map_grid2f(24, 0.0, 1.0, 24, 0.0, 1.0);
    gl.eval_mesh2(gl::FILL, 0, 24, 0, 24);
    gl.disable(gl::LIGHTING);
    // The control net, as lines through the control points.
    gl.load_name(2);
    gl.color4f(0.4, 0.8, 1.0, 1.0);
    let strip = |gl: &mut Gl, points: [[f32; 3]; 4]| {
        gl.begin(gl::LINE_STRIP);
        points.iter().for_each(|&[x, y, z]| gl.vertex4f(x, y, z, 1.0));
        gl.end();
    };
    for (i, row) in p.iter().enumerate() {
        strip(gl, *row);
        strip(gl, std::array::from_fn(|j| p[j][i]));
    }
    // A curve over the surface, coloured from red to yellow.
    gl.load_name(3);
    let curve = [-1.8, -1.8, 1.5, -0.5, 1.5, 2.5, 0.5, -1.5, 2.5, 1.8, 1.8, 1.5];
    let colors = [1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0];
    gl.map1f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &curve);
    gl.map1f(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 2, &colors);
    gl.enable(gl::MAP1_VERTEX_3);
    gl.enable(gl::MAP1_COLOR_4);
    gl.line_width(3.0);
    gl.map_grid1f(40, 0.0, 1.0);
    gl.eval_mesh1(gl::LINE, 0, 40);
    gl.line_width(1.0);
    gl.pop_name();
}

fn setup(gl: &mut Gl) {
    gl.clear_color(0.08, 0.08, 0.12, 1.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.enable(gl::DEPTH_TEST);
    gl.enable(gl::LIGHT0);
    gl.enable(gl::AUTO_NORMAL);
    gl.lightfv(gl::LIGHT0, gl::POSITION, &[1.0, 1.0, 2.0, 0.0]);
    gl.materialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.9, 0.6, 0.3, 1.0]);
    gl.materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
    gl.materialf(gl::FRONT_AND_BACK, gl::SHININESS, 40.0);
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| "bezier_surface.png".to_string());
    let ctx = Context::builder(SIZE, SIZE).depth_stencil(24, 0).build()?;
    let hits = ctx.with(|gl| {
        setup(gl);
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        gl.frustum(-0.7, 0.7, -0.7, 0.7, 2.0, 20.0);
        view(gl);
        gl.init_names();
        scene(gl);
        // Pick: the same scene through a 4 × 4 pixel window around the centre (what
        // gluPickMatrix builds: scale the projection so that the window is the volume).
        let mut buffer = vec![0u32; 64];
        // SAFETY: the buffer outlives selection mode, which glRenderMode ends below.
        unsafe { gl.select_buffer(buffer.len() as i32, buffer.as_mut_ptr()) };
        gl.render_mode(gl::SELECT);
        gl.init_names();
        gl.matrix_mode(gl::PROJECTION);
        gl.load_identity();
        let scale = SIZE as f32 / 4.0;
        gl.scalef(scale, scale, 1.0);
        gl.frustum(-0.7, 0.7, -0.7, 0.7, 2.0, 20.0);
        view(gl);
        scene(gl);
        let n = gl.render_mode(gl::RENDER);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        (n, buffer)
    })?;
    let (n, buffer) = hits;
    println!("{n} hits at the centre of the window:");
    let mut i = 0;
    for _ in 0..n.max(0) {
        let names = buffer[i] as usize;
        let (z0, z1) = (buffer[i + 1] as f64 / u32::MAX as f64, buffer[i + 2] as f64 / u32::MAX as f64);
        println!("  names {:?}, depth {z0:.4} … {z1:.4}", &buffer[i + 3..i + 3 + names]);
        i += 3 + names;
    }
    let image = ctx.color_image(ColorBufferId::Front)?.ok_or("no front buffer")?;
    image.save_with_format(&path, image::ImageFormat::Png)?;
    println!("wrote {path}");
    Ok(())
}
