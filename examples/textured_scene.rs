//! A textured, mipmapped, lit scene written to `textured_scene.png` (or the path
//! given): a lit sphere wrapped in a brick texture, standing on a checkerboard floor
//! that recedes to the horizon.
//!
//! What it shows (GL 2.1 §3.8):
//! - the floor's checkerboard is mipmapped (`GL_GENERATE_MIPMAP`) and sampled
//!   trilinear (`GL_LINEAR_MIPMAP_LINEAR`): squares stay crisp near the eye and fade to
//!   their average grey far away instead of shimmering (λ from each 2×2 quad's
//!   differences of the texture coordinates);
//! - the texture is perspective-correct: the checkers shrink along the floor as the
//!   plane recedes;
//! - the sphere is lit per vertex and textured under `GL_MODULATE`, with
//!   `GL_SEPARATE_SPECULAR_COLOR`, so its highlight is added after texturing (§3.9) and
//!   stays white over the dark bricks;
//! - linear fog (§3.10) applies after texturing, blending the far floor into the sky.

use minigl::{Context, Gl, gl};
use std::f32::consts::{PI, TAU};

const WIDTH: usize = 640;
const HEIGHT: usize = 400;

/// A `size`² RGBA checkerboard of `cells` cells per side.
fn checkerboard(size: usize, cells: usize) -> Vec<u8> {
    let mut image = Vec::with_capacity(size * size * 4);
    for y in 0..size {
        for x in 0..size {
            let light = (x * cells / size + y * cells / size) % 2 == 0;
            image.extend_from_slice(if light { &[235, 230, 215, 255] } else { &[40, 60, 90, 255] });
        }
    }
    image
}

/// A `size`² RGBA brick wall: rows of bricks, every other row shifted by half a brick,
/// with light mortar between them.
fn bricks(size: usize) -> Vec<u8> {
    let (brick_w, brick_h) = (size / 4, size / 8);
    let mut image = Vec::with_capacity(size * size * 4);
    for y in 0..size {
        for x in 0..size {
            let row = y / brick_h;
            let shifted = (x + (row % 2) * brick_w / 2) % size;
            let mortar = y % brick_h < 2 || shifted % brick_w < 2;
            // A little variation per brick, so the mipmaps have something to average.
            let tint = ((shifted / brick_w * 7 + row * 3) % 5) as u8 * 8;
            let texel = if mortar { [200, 195, 185, 255] } else { [150 + tint, 60 + tint / 2, 40, 255] };
            image.extend_from_slice(&texel);
        }
    }
    image
}

/// Uploads `image` (`size`²) to texture `name` with mipmaps, trilinear, repeating.
fn mipmapped_texture(gl: &mut Gl, name: u32, size: usize, image: &[u8]) {
    gl.bind_texture(gl::TEXTURE_2D, name);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, gl::TRUE as i32);
    let n = size as i32;
    gl.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, n, n, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(image));
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
}

/// A unit sphere of `stacks` × `slices` quads with normals and texture coordinates
/// (s around, t from pole to pole, the texture repeated `repeat` times around).
fn sphere(gl: &mut Gl, stacks: u32, slices: u32, repeat: f32) {
    for i in 0..stacks {
        let (t0, t1) = (PI * i as f32 / stacks as f32, PI * (i + 1) as f32 / stacks as f32);
        gl.begin(gl::QUAD_STRIP);
        for j in 0..=slices {
            let u = j as f32 / slices as f32;
            let phi = TAU * u;
            for t in [t1, t0] {
                let n = [t.sin() * phi.cos(), t.cos(), -t.sin() * phi.sin()];
                gl.normal3f(n[0], n[1], n[2]);
                gl.tex_coord4f(u * repeat, 2.0 * (1.0 - t / PI), 0.0, 1.0);
                gl.vertex4f(n[0], n[1], n[2], 1.0);
            }
        }
        gl.end();
    }
}

fn draw(gl: &mut Gl) {
    gl.clear_color(0.55, 0.7, 0.85, 1.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.enable(gl::DEPTH_TEST);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    let aspect = HEIGHT as f64 / WIDTH as f64;
    gl.frustum(-0.6, 0.6, -0.6 * aspect, 0.6 * aspect, 1.0, 200.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.rotatef(12.0, 1.0, 0.0, 0.0);
    gl.translatef(0.0, -1.6, -5.0);

    // Fog towards the sky colour, from 8 to 60 units away.
    gl.enable(gl::FOG);
    gl.fogi(gl::FOG_MODE, gl::LINEAR as i32);
    gl.fogf(gl::FOG_START, 8.0);
    gl.fogf(gl::FOG_END, 60.0);
    gl.fogfv(gl::FOG_COLOR, &[0.55, 0.7, 0.85, 1.0]);

    // The floor: unlit, MODULATE by white, the checkerboard every 2 units.
    mipmapped_texture(gl, 1, 256, &checkerboard(256, 8));
    gl.enable(gl::TEXTURE_2D);
    gl.color4f(1.0, 1.0, 1.0, 1.0);
    let (near, far, half) = (4.0f32, -120.0f32, 120.0f32);
    gl.begin(gl::QUADS);
    for (x, z) in [(-half, near), (half, near), (half, far), (-half, far)] {
        gl.tex_coord4f(x / 2.0, z / 2.0, 0.0, 1.0);
        gl.vertex4f(x, 0.0, z, 1.0);
    }
    gl.end();

    // The sphere: lit, textured, its highlight added after the texture.
    mipmapped_texture(gl, 2, 128, &bricks(128));
    gl.enable(gl::LIGHTING);
    gl.enable(gl::LIGHT0);
    gl.enable(gl::NORMALIZE);
    gl.light_modeli(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
    gl.lightfv(gl::LIGHT0, gl::POSITION, &[-3.0, 6.0, 4.0, 0.0]);
    gl.lightfv(gl::LIGHT0, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialfv(gl::FRONT, gl::AMBIENT_AND_DIFFUSE, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialfv(gl::FRONT, gl::SPECULAR, &[0.9, 0.9, 0.9, 1.0]);
    gl.materialf(gl::FRONT, gl::SHININESS, 40.0);
    gl.push_matrix();
    gl.translatef(0.0, 1.0, 0.0);
    gl.rotatef(-30.0, 0.0, 1.0, 0.0);
    sphere(gl, 24, 32, 3.0);
    gl.pop_matrix();
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| "textured_scene.png".to_string());
    let ctx = Context::builder(WIDTH, HEIGHT).depth_bits(24).build()?;
    let error = ctx.with(|gl| {
        draw(gl);
        gl.get_error()
    })?;
    if error != gl::NO_ERROR {
        return Err(format!("GL error 0x{error:04X}").into());
    }
    ctx.save_png(&path)?;
    println!("wrote {path}");
    Ok(())
}
