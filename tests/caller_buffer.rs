//! Rendering into caller memory (OSMesa's model, DESIGN.md principle 9): an RGBA,
//! bottom-up, unpadded buffer of the framebuffer's size *is* the front colour buffer
//! while it is attached — its own contents are the framebuffer's, drawing reaches it
//! with no copy — and once detached it is never touched again. Other layouts are
//! converted into the buffer at flush points.

use minigl::{Context, ExternalBuffer, ExternalFormat, gl};

const W: usize = 16;
const H: usize = 8;

fn attach(ctx: &Context, memory: &mut [u8], format: ExternalFormat, row_length: usize, y_up: bool) {
    assert!(memory.len() >= row_length * H * format.bytes_per_pixel());
    // SAFETY: `memory` outlives the attachment: every test detaches before it drops.
    let buffer = unsafe { ExternalBuffer::new(memory.as_mut_ptr(), format, W, H, row_length, y_up) };
    ctx.set_external_buffer(Some(buffer)).unwrap();
}

fn pixel(memory: &[u8], x: usize, y: usize) -> [u8; 4] {
    memory[(y * W + x) * 4..][..4].try_into().unwrap()
}

#[test]
fn an_rgba_buffer_is_the_colour_buffer_itself() {
    let ctx = Context::builder(W, H).depth_stencil(24, 8).build().unwrap();
    let mut memory = vec![0xAB; W * H * 4];
    attach(&ctx, &mut memory, ExternalFormat::Rgba, W, true);
    ctx.with(|gl| {
        assert!(gl.framebuffer().front_is_attached());
        // The caller's contents are the framebuffer's: a read sees them.
        let mut read = [0u8; 4];
        gl.read_pixels(3, 2, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut read);
        assert_eq!(read, [0xAB; 4]);
        // A scissored clear and a triangle reach the buffer; the rest keeps its bytes
        // (a private framebuffer copied out at flush would have zeroed them).
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(0, 0, 4, 4);
        gl.clear_color(1.0, 0.0, 0.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.disable(gl::SCISSOR_TEST);
        gl.color4f(0.0, 1.0, 0.0, 1.0);
        gl.begin(gl::TRIANGLES);
        gl.vertex4f(0.0, -1.0, 0.0, 1.0);
        gl.vertex4f(1.0, -1.0, 0.0, 1.0);
        gl.vertex4f(1.0, 1.0, 0.0, 1.0);
        gl.end();
        gl.finish();
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
    .unwrap();
    assert_eq!(pixel(&memory, 1, 1), [255, 0, 0, 255]);
    assert_eq!(pixel(&memory, 15, 0), [0, 255, 0, 255]);
    assert_eq!(pixel(&memory, 2, 7), [0xAB; 4]);
    assert_eq!(pixel(&memory, 6, 6), [0xAB; 4]);

    // Detached: whatever is drawn next stays in the context's own memory.
    ctx.set_external_buffer(None).unwrap();
    let before = memory.clone();
    ctx.with(|gl| {
        assert!(!gl.framebuffer().front_is_attached());
        gl.clear_color(0.0, 0.0, 1.0, 1.0);
        gl.clear(gl::COLOR_BUFFER_BIT);
        gl.finish();
        assert_eq!(gl.framebuffer().front[0], [0, 0, 255, 255]);
    })
    .unwrap();
    assert_eq!(memory, before, "a detached buffer was written");
}

#[test]
fn other_layouts_are_converted_at_flush_points() {
    let ctx = Context::builder(W, H).build().unwrap();
    // BGRA bytes; and RGBA with the top row first; and RGBA with padded rows.
    let layouts = [
        (ExternalFormat::Bgra, W, true),
        (ExternalFormat::Rgba, W, false),
        (ExternalFormat::Rgba, W + 3, true),
    ];
    for (format, row_length, y_up) in layouts {
        let mut memory = vec![0u8; row_length * H * 4];
        attach(&ctx, &mut memory, format, row_length, y_up);
        ctx.with(|gl| {
            assert!(!gl.framebuffer().front_is_attached(), "{format:?} {row_length} {y_up}");
            gl.enable(gl::SCISSOR_TEST);
            gl.scissor(0, 0, W as i32, 1);
            gl.clear_color(1.0, 0.5, 0.0, 1.0);
            gl.clear(gl::COLOR_BUFFER_BIT);
            gl.disable(gl::SCISSOR_TEST);
            gl.flush();
        })
        .unwrap();
        ctx.set_external_buffer(None).unwrap();
        let bottom_row = if y_up { 0 } else { H - 1 };
        let at = bottom_row * row_length * 4;
        let expected = if format == ExternalFormat::Bgra { [0, 128, 255, 255] } else { [255, 128, 0, 255] };
        assert_eq!(&memory[at..at + 4], &expected, "{format:?} {row_length} {y_up}");
    }
}
