//! The classic gears (Brian Paul's glxgears geometry) drawn from display lists to
//! `gears.png` (or the path given as the first argument): three gears, each compiled
//! once into a list with its material (GL 2.1 §5.4), called every frame under the view's
//! matrices; lit by one directional light, flat-shaded teeth and a smooth-shaded hub.
//!
//! `cargo run --release --example gears -- gears.png --frames 200` also times 200 frames
//! drawn from the lists against the same calls issued in immediate mode each frame, in
//! alternating blocks, whole frames and geometry only (every polygon culled, so that the
//! rasterizer's share does not hide the submission's); at 300×300, the size glxgears
//! opens, or `--size WIDTHxHEIGHT`.

use minigl::Context;
use minigl::gl;
use std::f32::consts::PI;

/// One gear: `teeth` teeth of depth `tooth_depth` around a ring from `inner_radius` to
/// `outer_radius`, `width` thick, centred on the origin in the z = 0 plane (glxgears'
/// `gear()`).
fn gear(inner_radius: f32, outer_radius: f32, width: f32, teeth: i32, tooth_depth: f32) {
    let r0 = inner_radius;
    let r1 = outer_radius - tooth_depth / 2.0;
    let r2 = outer_radius + tooth_depth / 2.0;
    let da = 2.0 * PI / teeth as f32 / 4.0;
    let angle_of = |i: i32| i as f32 * 2.0 * PI / teeth as f32;
    let v = |r: f32, a: f32, z: f32| gl::Vertex3f(r * a.cos(), r * a.sin(), z);
    let (front, back) = (width * 0.5, -width * 0.5);

    gl::ShadeModel(gl::FLAT);
    gl::Normal3f(0.0, 0.0, 1.0);
    // Front face.
    gl::Begin(gl::QUAD_STRIP);
    for i in 0..=teeth {
        let a = angle_of(i);
        v(r0, a, front);
        v(r1, a, front);
        if i < teeth {
            v(r0, a, front);
            v(r1, a + 3.0 * da, front);
        }
    }
    gl::End();
    // Front sides of the teeth.
    gl::Begin(gl::QUADS);
    for i in 0..teeth {
        let a = angle_of(i);
        v(r1, a, front);
        v(r2, a + da, front);
        v(r2, a + 2.0 * da, front);
        v(r1, a + 3.0 * da, front);
    }
    gl::End();
    gl::Normal3f(0.0, 0.0, -1.0);
    // Back face.
    gl::Begin(gl::QUAD_STRIP);
    for i in 0..=teeth {
        let a = angle_of(i);
        v(r1, a, back);
        v(r0, a, back);
        if i < teeth {
            v(r1, a + 3.0 * da, back);
            v(r0, a, back);
        }
    }
    gl::End();
    // Back sides of the teeth.
    gl::Begin(gl::QUADS);
    for i in 0..teeth {
        let a = angle_of(i);
        v(r1, a + 3.0 * da, back);
        v(r2, a + 2.0 * da, back);
        v(r2, a + da, back);
        v(r1, a, back);
    }
    gl::End();
    // Outward faces of the teeth.
    gl::Begin(gl::QUAD_STRIP);
    for i in 0..teeth {
        let a = angle_of(i);
        v(r1, a, front);
        v(r1, a, back);
        let (u, w) = (r2 * (a + da).cos() - r1 * a.cos(), r2 * (a + da).sin() - r1 * a.sin());
        let len = (u * u + w * w).sqrt();
        gl::Normal3f(w / len, -u / len, 0.0);
        v(r2, a + da, front);
        v(r2, a + da, back);
        gl::Normal3f(a.cos(), a.sin(), 0.0);
        v(r2, a + 2.0 * da, front);
        v(r2, a + 2.0 * da, back);
        let u = r1 * (a + 3.0 * da).cos() - r2 * (a + 2.0 * da).cos();
        let w = r1 * (a + 3.0 * da).sin() - r2 * (a + 2.0 * da).sin();
        gl::Normal3f(w, -u, 0.0);
        v(r1, a + 3.0 * da, front);
        v(r1, a + 3.0 * da, back);
        gl::Normal3f(a.cos(), a.sin(), 0.0);
    }
    v(r1, 0.0, front);
    v(r1, 0.0, back);
    gl::End();
    gl::ShadeModel(gl::SMOOTH);
    // Inside radius cylinder.
    gl::Begin(gl::QUAD_STRIP);
    for i in 0..=teeth {
        let a = angle_of(i);
        gl::Normal3f(-a.cos(), -a.sin(), 0.0);
        v(r0, a, back);
        v(r0, a, front);
    }
    gl::End();
}

/// The three gears: (material, inner radius, outer radius, width, teeth).
const GEARS: [([f32; 4], f32, f32, f32, i32); 3] = [
    ([0.8, 0.1, 0.0, 1.0], 1.0, 4.0, 1.0, 20),
    ([0.0, 0.8, 0.2, 1.0], 0.5, 2.0, 2.0, 10),
    ([0.2, 0.2, 1.0, 1.0], 1.3, 2.0, 0.5, 10),
];

/// A gear's material and geometry, as its list holds them.
fn gear_commands(index: usize) {
    let (color, inner, outer, width, teeth) = GEARS[index];
    // SAFETY: `color` holds four floats.
    unsafe { gl::Materialfv(gl::FRONT, gl::AMBIENT_AND_DIFFUSE, color.as_ptr()) };
    gear(inner, outer, width, teeth, 0.7);
}

/// glxgears' `init` and `reshape`: light, enables, the three lists, the projection.
fn init(width: usize, height: usize) -> u32 {
    let position = [5.0f32, 5.0, 10.0, 0.0];
    // SAFETY: four floats.
    unsafe { gl::Lightfv(gl::LIGHT0, gl::POSITION, position.as_ptr()) };
    gl::ClearColor(0.0, 0.0, 0.0, 1.0);
    gl::Enable(gl::CULL_FACE);
    gl::Enable(gl::LIGHTING);
    gl::Enable(gl::LIGHT0);
    gl::Enable(gl::DEPTH_TEST);
    let first = gl::GenLists(3);
    for i in 0..3 {
        gl::NewList(first + i as u32, gl::COMPILE);
        gear_commands(i);
        gl::EndList();
    }
    gl::Enable(gl::NORMALIZE);
    let h = height as f64 / width as f64;
    gl::Viewport(0, 0, width as i32, height as i32);
    gl::MatrixMode(gl::PROJECTION);
    gl::LoadIdentity();
    gl::Frustum(-1.0, 1.0, -h, h, 5.0, 60.0);
    gl::MatrixMode(gl::MODELVIEW);
    gl::LoadIdentity();
    gl::Translatef(0.0, 0.0, -40.0);
    first
}

/// One frame with the gears turned by `angle` degrees: from the lists starting at
/// `lists`, or with every command issued again when `lists` is `None`.
fn draw(angle: f32, lists: Option<u32>) {
    gl::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl::PushMatrix();
    gl::Rotatef(20.0, 1.0, 0.0, 0.0);
    gl::Rotatef(30.0, 0.0, 1.0, 0.0);
    let placements = [(-3.0, -2.0, angle), (3.1, -2.0, -2.0 * angle - 9.0), (-3.1, 4.2, -2.0 * angle - 25.0)];
    for (i, (x, y, rotation)) in placements.into_iter().enumerate() {
        gl::PushMatrix();
        gl::Translatef(x, y, 0.0);
        gl::Rotatef(rotation, 0.0, 0.0, 1.0);
        match lists {
            Some(first) => gl::CallList(first + i as u32),
            None => gear_commands(i),
        }
        gl::PopMatrix();
    }
    gl::PopMatrix();
}

/// Seconds for `frames` frames, each finished. With `geometry_only`, every polygon is
/// culled after the vertex stage: what remains is the cost of issuing the commands (or
/// replaying the lists) and transforming and lighting the vertices.
fn time(frames: u32, lists: Option<u32>, geometry_only: bool) -> f64 {
    gl::CullFace(if geometry_only { gl::FRONT_AND_BACK } else { gl::BACK });
    draw(0.0, lists);
    gl::Finish();
    let start = std::time::Instant::now();
    for frame in 0..frames {
        draw(frame as f32 * 2.0, lists);
        gl::Finish();
    }
    let seconds = start.elapsed().as_secs_f64();
    gl::CullFace(gl::BACK);
    seconds
}

/// Frames per second from the lists and in immediate mode, measured in alternating
/// blocks so that a machine whose speed drifts slows both alike.
fn compare(frames: u32, lists: u32, geometry_only: bool) -> (f64, f64) {
    const BLOCKS: u32 = 10;
    let per_block = frames.div_ceil(BLOCKS).max(1);
    let (mut from_lists, mut immediate) = (0.0, 0.0);
    for _ in 0..BLOCKS {
        immediate += time(per_block, None, geometry_only);
        from_lists += time(per_block, Some(lists), geometry_only);
    }
    let total = (per_block * BLOCKS) as f64;
    (total / from_lists, total / immediate)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mut path = "gears.png".to_string();
    let mut frames = None;
    let (mut w, mut h) = (300, 300);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--frames" => frames = Some(args.next().ok_or("--frames needs a count")?.parse::<u32>()?),
            "--size" => {
                let size = args.next().ok_or("--size needs WIDTHxHEIGHT")?;
                let (sw, sh) = size.split_once('x').ok_or("--size needs WIDTHxHEIGHT")?;
                (w, h) = (sw.parse()?, sh.parse()?);
            }
            _ => path = arg,
        }
    }
    let ctx = Context::builder(w, h).depth_bits(24).build()?;
    ctx.make_current()?;
    let lists = init(w, h);
    if let Some(frames) = frames {
        for (what, geometry_only) in [("frames", false), ("geometry only (all culled)", true)] {
            let (from_lists, immediate) = compare(frames, lists, geometry_only);
            println!(
                "{w}x{h} {what}: display lists {from_lists:.0} frames/s, immediate mode {immediate:.0} \
                 frames/s ({:.2}x)",
                from_lists / immediate
            );
        }
    }
    draw(20.0, Some(lists));
    let error = gl::GetError();
    if error != gl::NO_ERROR {
        return Err(format!("GL error 0x{error:04X}").into());
    }
    ctx.save_png(&path)?;
    println!("wrote {path}");
    Ok(())
}
