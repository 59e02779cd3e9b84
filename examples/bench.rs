//! minigl's benchmark command: `cargo run --release --example bench`.
//!
//! Measures, each as the best of several timed rounds: the cost of one GL call through
//! the thread-local current context (the lock and the lookup every `gl::*` call pays),
//! full-window and scissored clears, glReadPixels in the fast (RGBA / UNSIGNED_BYTE) and
//! a converting (RGB / FLOAT) format, fill rates of large and small triangles, and the
//! cost of lighting per vertex and per fragment (Phong shading), a lit 20 000-triangle
//! torus in perspective (the geometry-bound scene), each round ending in `glFinish` so
//! queued work is counted, and what one immediate-mode call costs inside
//! `glBegin`/`glEnd`. `MINIGL_RASTERIZER=immediate`
//! measures the immediate back end instead of the binned one.

use minigl::Context;
use minigl::gl;
use std::time::{Duration, Instant};

/// Runs `f` (which does `work` units) in rounds of at least 50 ms, returns the best rate.
fn best_rate(mut f: impl FnMut() -> u64) -> f64 {
    let mut best = 0.0f64;
    for _ in 0..5 {
        let start = Instant::now();
        let mut work = 0;
        while start.elapsed() < Duration::from_millis(50) {
            work += f();
        }
        best = best.max(work as f64 / start.elapsed().as_secs_f64());
    }
    best
}

/// The (normal, position) of each vertex of a torus (major radius 1, minor 0.4) of
/// `rings` × `sides` quads, two triangles each.
fn torus_vertices(rings: usize, sides: usize) -> Vec<([f32; 3], [f32; 3])> {
    use std::f64::consts::TAU;
    let mut out = Vec::with_capacity(6 * rings * sides);
    for ring in 0..rings {
        for side in 0..sides {
            for (dr, ds) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                let u = TAU * (ring + dr) as f64 / rings as f64;
                let v = TAU * (side + ds) as f64 / sides as f64;
                let n = [u.cos() * v.cos(), u.sin() * v.cos(), v.sin()];
                let p = [u.cos() + 0.4 * n[0], u.sin() + 0.4 * n[1], 0.4 * n[2]];
                out.push((n.map(|c| c as f32), p.map(|c| c as f32)));
            }
        }
    }
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (w, h) = (1024usize, 1024usize);
    let ctx = Context::builder(w, h).depth_stencil(24, 8).build()?;
    ctx.make_current()?;
    println!("{:<44} {:>14}", "benchmark", "rate");

    let calls = best_rate(|| {
        for i in 0..1000 {
            gl::ClearColor(i as f32 * 1e-3, 0.0, 0.0, 1.0);
        }
        1000
    });
    println!("{:<44} {:>10.1} ns/call", "gl::ClearColor through the current context", 1e9 / calls);

    let mut viewport = [0; 4];
    let gets = best_rate(|| {
        for _ in 0..1000 {
            unsafe { gl::GetIntegerv(gl::VIEWPORT, viewport.as_mut_ptr()) };
        }
        1000
    });
    println!("{:<44} {:>10.1} ns/call", "gl::GetIntegerv(GL_VIEWPORT)", 1e9 / gets);

    // Immediate-mode calls between glBegin and glEnd, the draw at glEnd skipped (an
    // empty scissor box): what appending one vertex to the batch costs.
    gl::Enable(gl::SCISSOR_TEST);
    gl::Scissor(0, 0, 0, 0);
    let batch = |f: &dyn Fn(f32)| {
        gl::Begin(gl::TRIANGLES);
        for i in 0..30_000 {
            f(i as f32 * 1e-4);
        }
        gl::End();
        30_000
    };
    let vertices = best_rate(|| batch(&|f| gl::Vertex3f(f, 0.5, 0.25)));
    println!("{:<44} {:>10.1} ns/call", "gl::Vertex3f between glBegin and glEnd", 1e9 / vertices);
    let pairs = best_rate(|| {
        batch(&|f| {
            gl::Normal3f(f, 0.0, 1.0);
            gl::Vertex3f(f, 0.5, 0.25)
        })
    });
    println!("{:<44} {:>10.1} ns/pair", "gl::Normal3f + gl::Vertex3f, varying normals", 1e9 / pairs);
    gl::Disable(gl::SCISSOR_TEST);
    gl::Scissor(0, 0, w as i32, h as i32);

    let pixels = (w * h) as u64;
    let clear = best_rate(|| {
        gl::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        pixels
    });
    println!("{:<44} {:>10.1} Mpix/s", "clear colour+depth+stencil 1024x1024", clear / 1e6);

    gl::ColorMask(gl::TRUE, gl::FALSE, gl::TRUE, gl::FALSE);
    let masked = best_rate(|| {
        gl::Clear(gl::COLOR_BUFFER_BIT);
        pixels
    });
    gl::ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
    println!("{:<44} {:>10.1} Mpix/s", "clear colour, 2 of 4 channels masked", masked / 1e6);

    gl::Enable(gl::SCISSOR_TEST);
    gl::Scissor(100, 100, 512, 512);
    let scissored = best_rate(|| {
        gl::Clear(gl::COLOR_BUFFER_BIT);
        512 * 512
    });
    gl::Disable(gl::SCISSOR_TEST);
    println!("{:<44} {:>10.1} Mpix/s", "clear colour, scissor 512x512", scissored / 1e6);

    let mut out = vec![0u8; w * h * 4];
    let read_rgba = best_rate(|| {
        unsafe {
            gl::ReadPixels(0, 0, w as i32, h as i32, gl::RGBA, gl::UNSIGNED_BYTE, out.as_mut_ptr().cast())
        };
        pixels
    });
    println!("{:<44} {:>10.1} Mpix/s", "glReadPixels RGBA/UNSIGNED_BYTE 1024x1024", read_rgba / 1e6);

    let mut out_f = vec![0f32; w * h * 3];
    let read_float = best_rate(|| {
        unsafe { gl::ReadPixels(0, 0, w as i32, h as i32, gl::RGB, gl::FLOAT, out_f.as_mut_ptr().cast()) };
        pixels
    });
    println!("{:<44} {:>10.1} Mpix/s", "glReadPixels RGB/FLOAT 1024x1024", read_float / 1e6);

    // Filled triangles: two per 1024×1024 full-window quad, smooth colour, through the
    // whole pipeline (vertex stage, clipping, set-up, rasterization, fragment stage).
    let quad = |depth: f32| {
        gl::Begin(gl::QUADS);
        gl::Color3f(1.0, 0.0, 0.0);
        gl::Vertex3f(-1.0, -1.0, depth);
        gl::Color3f(0.0, 1.0, 0.0);
        gl::Vertex3f(1.0, -1.0, depth);
        gl::Color3f(0.0, 0.0, 1.0);
        gl::Vertex3f(1.0, 1.0, depth);
        gl::Color3f(1.0, 1.0, 0.0);
        gl::Vertex3f(-1.0, 1.0, depth);
        gl::End();
    };
    let fill = best_rate(|| {
        quad(0.0);
        gl::Finish();
        pixels
    });
    println!("{:<44} {:>10.1} Mpix/s", "smooth-shaded quad 1024x1024", fill / 1e6);
    gl::Enable(gl::DEPTH_TEST);
    gl::DepthFunc(gl::ALWAYS);
    let depth = best_rate(|| {
        quad(0.0);
        gl::Finish();
        pixels
    });
    println!("{:<44} {:>10.1} Mpix/s", "  with depth test (ALWAYS) and depth writes", depth / 1e6);
    gl::Disable(gl::DEPTH_TEST);
    gl::Enable(gl::BLEND);
    gl::BlendFunc(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    let blend = best_rate(|| {
        quad(0.0);
        gl::Finish();
        pixels
    });
    gl::Disable(gl::BLEND);
    println!("{:<44} {:>10.1} Mpix/s", "  with alpha blending", blend / 1e6);
    let small = best_rate(|| {
        gl::Begin(gl::TRIANGLES);
        for i in 0..1000 {
            let x = (i % 40) as f32 / 20.0 - 1.0;
            let y = (i / 40) as f32 / 12.5 - 1.0;
            gl::Vertex2f(x, y);
            gl::Vertex2f(x + 0.04, y);
            gl::Vertex2f(x, y + 0.06);
        }
        gl::End();
        gl::Finish();
        1000
    });
    println!("{:<44} {:>10.2} M/s", "small triangles (~600 px each), per triangle", small / 1e6);
    // 10 000 triangles of ~8 pixels over the window, finished.
    let tiny_triangles = || {
        gl::Begin(gl::TRIANGLES);
        for i in 0..10_000 {
            let x = (i % 100) as f32 / 50.0 - 1.0;
            let y = (i / 100) as f32 / 50.0 - 1.0;
            gl::Vertex2f(x, y);
            gl::Vertex2f(x + 0.008, y);
            gl::Vertex2f(x, y + 0.008);
        }
        gl::End();
        gl::Finish();
    };
    let tiny = best_rate(|| {
        tiny_triangles();
        10_000
    });
    println!("{:<44} {:>10.2} M/s", "tiny triangles (~8 px each), per triangle", tiny / 1e6);

    // Lighting: one positional light with specular, per vertex (Gouraud) and per
    // fragment (Phong shading).
    gl::Enable(gl::LIGHTING);
    gl::Enable(gl::LIGHT0);
    let position = [0.2f32, 0.3, 1.0, 1.0];
    let white = [1.0f32; 4];
    unsafe {
        gl::Lightfv(gl::LIGHT0, gl::POSITION, position.as_ptr());
        gl::Materialfv(gl::FRONT, gl::SPECULAR, white.as_ptr());
    }
    gl::Materialf(gl::FRONT, gl::SHININESS, 20.0);
    gl::Normal3f(0.0, 0.0, 1.0);
    let lit_vertices = best_rate(|| {
        tiny_triangles();
        30_000
    });
    println!("{:<44} {:>10.2} M/s", "lit vertices (Gouraud, 1 light), per vertex", lit_vertices / 1e6);
    // The geometry-bound scene: a torus of 20 000 lit triangles (one directional light,
    // specular) in perspective with the depth test, a normal and a vertex call each.
    let torus = torus_vertices(100, 100);
    gl::MatrixMode(gl::PROJECTION);
    gl::Frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    gl::MatrixMode(gl::MODELVIEW);
    let sun = [1.0f32, 1.0, 2.0, 0.0];
    unsafe { gl::Lightfv(gl::LIGHT0, gl::POSITION, sun.as_ptr()) };
    gl::Translatef(0.0, 0.0, -3.2);
    gl::Rotatef(-60.0, 1.0, 0.0, 0.0);
    gl::Enable(gl::DEPTH_TEST);
    gl::DepthFunc(gl::LESS);
    let lit_mesh = best_rate(|| {
        gl::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        gl::Begin(gl::TRIANGLES);
        for &(n, p) in &torus {
            gl::Normal3f(n[0], n[1], n[2]);
            gl::Vertex3f(p[0], p[1], p[2]);
        }
        gl::End();
        gl::Finish();
        torus.len() as u64 / 3
    });
    println!("{:<44} {:>10.3} M/s", "lit torus (20 000 triangles, depth), per triangle", lit_mesh / 1e6);
    gl::Disable(gl::DEPTH_TEST);
    gl::LoadIdentity();
    gl::MatrixMode(gl::PROJECTION);
    gl::LoadIdentity();
    gl::MatrixMode(gl::MODELVIEW);
    unsafe { gl::Lightfv(gl::LIGHT0, gl::POSITION, position.as_ptr()) };
    gl::ShadeModel(gl::MGL_PHONG);
    let phong = best_rate(|| {
        quad(0.0);
        gl::Finish();
        pixels
    });
    println!("{:<44} {:>10.1} Mpix/s", "Phong-shaded quad 1024x1024, 1 light", phong / 1e6);
    gl::ShadeModel(gl::SMOOTH);
    gl::Disable(gl::LIGHTING);

    let error = gl::GetError();
    Context::release_current();
    if error != gl::NO_ERROR {
        return Err(format!("GL error 0x{error:04X} during the benchmark").into());
    }
    Ok(())
}
