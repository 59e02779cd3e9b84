//! Contexts on threads: creation, make-current rules, `with`, share groups, and the
//! foundation's acceptance test — two contexts rendering concurrently on two threads.

use minigl::gl;
use minigl::{ColorBufferId, Context, ContextError};
use std::sync::{Arc, Barrier};

fn pixel(img: &image::RgbaImage, x: u32, y_from_bottom: u32) -> [u8; 4] {
    img.get_pixel(x, img.height() - 1 - y_from_bottom).0
}

#[test]
fn builder_rejects_bad_configurations() {
    assert_eq!(
        Context::builder(8, 8).depth_bits(12).build().unwrap_err(),
        ContextError::InvalidDepthBits(12)
    );
    assert_eq!(
        Context::builder(8, 8).stencil_bits(4).build().unwrap_err(),
        ContextError::InvalidStencilBits(4)
    );
    assert!(matches!(Context::builder(1 << 20, 8).build(), Err(ContextError::InvalidSize { .. })));
    // Depth and stencil share a 32-bit word per pixel: with stencil, depth has at most
    // 24 bits (as Mesa chooses); without, 32 stay 32.
    for (bits, stencil, expected) in [(0, 8, 0), (16, 8, 16), (24, 8, 24), (32, 8, 24), (32, 0, 32)] {
        let ctx = Context::builder(4, 4).depth_stencil(bits, stencil).build().unwrap();
        let got = ctx.with(|gl| (gl.get_integer(gl::DEPTH_BITS), gl.get_integer(gl::STENCIL_BITS))).unwrap();
        assert_eq!(got, (expected, stencil as i32), "asked {bits}/{stencil}");
    }
}

#[test]
fn a_context_is_current_on_at_most_one_thread() {
    let ctx = Context::builder(4, 4).build().unwrap();
    ctx.make_current().unwrap();
    assert!(ctx.is_current());
    let other = ctx.clone();
    let result = std::thread::spawn(move || {
        let stolen = other.make_current();
        let with = other.with(|_| ());
        (stolen, with)
    })
    .join()
    .unwrap();
    assert_eq!(result, (Err(ContextError::CurrentElsewhere), Err(ContextError::CurrentElsewhere)));
    // Still ours: a GL call works here.
    gl::ClearColor(1.0, 0.0, 0.0, 1.0);
    let mut c = [0.0f32; 4];
    unsafe { gl::GetFloatv(gl::COLOR_CLEAR_VALUE, c.as_mut_ptr()) };
    assert_eq!(c, [1.0, 0.0, 0.0, 1.0]);
    Context::release_current();
    assert!(!ctx.is_current());
    // Released: now another thread may take it.
    let other = ctx.clone();
    std::thread::spawn(move || {
        other.make_current().unwrap();
        Context::release_current();
    })
    .join()
    .unwrap();
}

#[test]
fn a_thread_has_at_most_one_current_context() {
    let a = Context::builder(2, 2).build().unwrap();
    let b = Context::builder(2, 2).build().unwrap();
    a.make_current().unwrap();
    b.make_current().unwrap();
    assert!(!a.is_current() && b.is_current());
    assert!(Context::current().unwrap().same_as(&b));
    Context::release_current();
    assert!(Context::current().is_none());
}

#[test]
fn without_a_current_context_calls_do_nothing_and_return_zero() {
    Context::release_current();
    gl::ClearColor(1.0, 1.0, 1.0, 1.0);
    gl::Enable(0xFFFF);
    assert_eq!(gl::GetError(), 0);
    assert_eq!(gl::IsEnabled(gl::DITHER), 0);
    assert!(gl::GetString(gl::VERSION).is_null());
}

#[test]
fn thread_exit_releases_its_context() {
    let ctx = Context::builder(2, 2).build().unwrap();
    let moved = ctx.clone();
    std::thread::spawn(move || moved.make_current().unwrap()).join().unwrap();
    ctx.make_current().unwrap();
    Context::release_current();
}

#[test]
fn dropping_a_context_current_elsewhere_is_safe() {
    let ctx = Context::builder(2, 2).build().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    let (done_tx, done_rx) = std::sync::mpsc::channel::<()>();
    let moved = ctx.clone();
    let t = std::thread::spawn(move || {
        moved.make_current().unwrap();
        drop(moved);
        tx.send(()).unwrap();
        done_rx.recv().unwrap();
        // The thread's binding keeps the context alive: GL still works here.
        gl::ClearColor(0.5, 0.5, 0.5, 0.5);
        assert_eq!(gl::GetError(), gl::NO_ERROR);
        Context::release_current();
    });
    rx.recv().unwrap();
    drop(ctx);
    done_tx.send(()).unwrap();
    t.join().unwrap();
}

#[test]
fn nested_with_is_refused_not_deadlocked() {
    let ctx = Context::builder(2, 2).build().unwrap();
    let inner = ctx.with(|_| ctx.with(|_| ())).unwrap();
    assert_eq!(inner, Err(ContextError::Busy));
}

#[test]
fn shared_contexts_share_names_and_storage_but_not_state() {
    let a = Context::builder(2, 2).build().unwrap();
    let b = Context::builder(2, 2).share_with(&a).build().unwrap();
    let c = Context::builder(2, 2).build().unwrap();
    assert!(a.shares_objects_with(&b) && !a.shares_objects_with(&c));
    let name = a
        .with(|gl| {
            let mut n = [0];
            gl.gen_buffers(1, &mut n);
            gl.bind_buffer(gl::ARRAY_BUFFER, n[0]);
            gl.buffer_data(gl::ARRAY_BUFFER, 4, Some(&[1, 2, 3, 4]), gl::STATIC_DRAW);
            gl.clear_color(1.0, 0.0, 0.0, 1.0);
            n[0]
        })
        .unwrap();
    b.with(|gl| {
        assert_eq!(gl.is_buffer(name), gl::TRUE);
        // Binding state is per context; the object and its storage are shared.
        assert_eq!(gl.get_integer(gl::ARRAY_BUFFER_BINDING), 0);
        gl.bind_buffer(gl::ARRAY_BUFFER, name);
        let mut bytes = [0u8; 4];
        gl.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 4, &mut bytes);
        assert_eq!(bytes, [1, 2, 3, 4]);
        let mut clear = [0.0; 4];
        gl.get_floatv(gl::COLOR_CLEAR_VALUE, &mut clear);
        assert_eq!(clear, [0.0; 4]);
    })
    .unwrap();
    c.with(|gl| assert_eq!(gl.is_buffer(name), gl::FALSE)).unwrap();
}

/// One thread's share of the acceptance test: clears and scissored clears, frame after
/// frame, each frame checked, then the error rules.
fn render_on_thread(ctx: Context, colour: [f32; 3], split: i32, barrier: Arc<Barrier>) -> image::RgbaImage {
    ctx.make_current().unwrap();
    barrier.wait();
    let expect = |v: f32| (v * 255.0).round() as u8;
    for frame in 0..200 {
        let shade = (frame % 5) as f32 / 4.0;
        gl::Disable(gl::SCISSOR_TEST);
        gl::ClearColor(colour[0], colour[1], colour[2], 1.0);
        gl::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        gl::Enable(gl::SCISSOR_TEST);
        gl::Scissor(0, 0, split, 64);
        gl::ClearColor(shade, shade, shade, shade);
        gl::Clear(gl::COLOR_BUFFER_BIT);
        let mut px = [0u8; 8];
        // One pixel on either side of the scissor edge, in this thread's own buffer.
        unsafe { gl::ReadPixels(split - 1, 10, 2, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
        let s = expect(shade);
        assert_eq!(&px[..4], &[s, s, s, s], "frame {frame}");
        assert_eq!(
            &px[4..],
            &[expect(colour[0]), expect(colour[1]), expect(colour[2]), 255],
            "frame {frame}"
        );
    }
    assert_eq!(gl::GetError(), gl::NO_ERROR);
    // Errors: the first one sticks, and a command that errors changes nothing.
    gl::Enable(0xFFFF);
    gl::Scissor(1, 2, -3, 4);
    let mut boxed = [0; 4];
    unsafe { gl::GetIntegerv(gl::SCISSOR_BOX, boxed.as_mut_ptr()) };
    assert_eq!(boxed, [0, 0, split, 64]);
    assert_eq!(gl::GetError(), gl::INVALID_ENUM);
    assert_eq!(gl::GetError(), gl::NO_ERROR);
    barrier.wait();
    let image = ctx.read_image().unwrap();
    Context::release_current();
    image
}

#[test]
fn two_contexts_render_concurrently_on_two_threads() {
    let barrier = Arc::new(Barrier::new(2));
    let a = Context::builder(64, 64).depth_stencil(24, 8).build().unwrap();
    let b = Context::builder(64, 64).depth_stencil(16, 8).double_buffered(true).build().unwrap();
    let (ba, bb) = (barrier.clone(), barrier);
    let ta = std::thread::spawn(move || render_on_thread(a, [1.0, 0.0, 0.0], 20, ba));
    let tb = std::thread::spawn(move || render_on_thread(b, [0.0, 0.0, 1.0], 40, bb));
    let (ia, ib) = (ta.join().unwrap(), tb.join().unwrap());
    // Last frame: shade of frame 199 = 4/4 → white left of the split.
    assert_eq!(pixel(&ia, 19, 63), [255; 4]);
    assert_eq!(pixel(&ia, 20, 0), [255, 0, 0, 255]);
    assert_eq!(pixel(&ib, 39, 0), [255; 4]);
    assert_eq!(pixel(&ib, 40, 63), [0, 0, 255, 255]);
}

#[test]
fn double_buffering_draws_to_back_until_swap() {
    let ctx = Context::builder(8, 8).double_buffered(true).build().unwrap();
    ctx.with(|gl| {
        assert_eq!(gl.get_integer(gl::DRAW_BUFFER), gl::BACK as i32);
        gl.clear_color(0.0, 1.0, 0.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
    })
    .unwrap();
    let front = ctx.color_image(ColorBufferId::Front).unwrap().unwrap();
    assert_eq!(front.get_pixel(0, 0).0, [0, 0, 0, 0]);
    ctx.swap_buffers().unwrap();
    let front = ctx.color_image(ColorBufferId::Front).unwrap().unwrap();
    assert_eq!(front.get_pixel(3, 3).0, [0, 255, 0, 255]);
    ctx.with(|gl| {
        gl.draw_buffer(gl::FRONT_AND_BACK);
        gl.clear_color(1.0, 0.0, 0.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
    })
    .unwrap();
    for id in [ColorBufferId::Front, ColorBufferId::Back] {
        assert_eq!(ctx.color_image(id).unwrap().unwrap().get_pixel(1, 1).0, [255, 0, 0, 255]);
    }
    let single = Context::builder(2, 2).build().unwrap();
    single
        .with(|gl| {
            gl.draw_buffer(gl::BACK);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            assert_eq!(gl.get_integer(gl::DRAW_BUFFER), gl::FRONT as i32);
            assert!(single_has_no_back(gl));
        })
        .unwrap();
}

fn single_has_no_back(gl: &mut minigl::Gl) -> bool {
    gl.framebuffer().back.is_none()
}

#[test]
fn png_export_puts_the_top_row_first() {
    let ctx = Context::builder(4, 4).build().unwrap();
    ctx.with(|gl| {
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(0, 0, 4, 1); // the bottom row
        gl.clear_color(1.0, 1.0, 1.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
    })
    .unwrap();
    let dir = std::env::temp_dir().join(format!("minigl-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bottom.png");
    ctx.save_png(&path).unwrap();
    let img = image::open(&path).unwrap().to_rgba8();
    assert_eq!(img.get_pixel(0, 3).0, [255; 4]);
    assert_eq!(img.get_pixel(0, 0).0, [0; 4]);
    std::fs::remove_dir_all(dir).unwrap();
}
