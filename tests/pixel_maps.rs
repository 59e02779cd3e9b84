//! Pixel maps (GL 2.1 §3.6.3, §6.1.3) and the pixel transfer operations they take part
//! in (§3.6.5): on `glDrawPixels`, `glCopyPixels` (§4.3.3) and `glReadPixels` (§4.3.2).

use minigl::gl;
use minigl::gl::types::*;
use minigl::{Context, Gl};

const W: usize = 8;
const H: usize = 4;

fn context() -> Context {
    Context::builder(W, H).depth_stencil(24, 8).build().unwrap()
}

fn pixel(gl: &mut Gl, x: usize, y: usize) -> [u8; 4] {
    gl.framebuffer().front[y * W + x]
}

fn size(gl: &mut Gl, pname: GLenum) -> GLint {
    gl.get_integer(pname)
}

fn mapfv(gl: &mut Gl, map: GLenum) -> Vec<f32> {
    let n = size_of_map(gl, map);
    let mut v = vec![0.0; n];
    gl.get_pixel_mapfv(map, &mut v);
    v
}

fn size_of_map(gl: &mut Gl, map: GLenum) -> usize {
    // The size enums are the map enums + 0x40.
    size(gl, map + 0x40) as usize
}

#[test]
fn initial_maps_have_one_zero_entry_and_the_maximum_is_256() {
    context()
        .with(|gl| {
            assert_eq!(size(gl, gl::MAX_PIXEL_MAP_TABLE), 256);
            for map in gl::PIXEL_MAP_I_TO_I..=gl::PIXEL_MAP_A_TO_A {
                assert_eq!(size_of_map(gl, map), 1, "{map:#x}");
                assert_eq!(mapfv(gl, map), [0.0]);
            }
            assert_eq!(size(gl, gl::PIXEL_MAP_S_TO_S_SIZE), 1);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn errors_leave_the_maps_unchanged() {
    context()
        .with(|gl| {
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 2, &[0.25, 0.75]);
            gl.pixel_mapfv(gl::PIXEL_MAP_S_TO_S, 2, &[1.0, 2.0]);
            let cases: [(GLenum, GLsizei, GLenum); 7] = [
                (gl::PIXEL_MAP_R_TO_R, 0, gl::INVALID_VALUE),
                (gl::PIXEL_MAP_R_TO_R, 257, gl::INVALID_VALUE),
                (gl::PIXEL_MAP_R_TO_R, -1, gl::INVALID_VALUE),
                (gl::PIXEL_MAP_S_TO_S, 3, gl::INVALID_VALUE),
                (gl::PIXEL_MAP_I_TO_I, 3, gl::INVALID_VALUE),
                (gl::PIXEL_MAP_I_TO_A, 6, gl::INVALID_VALUE),
                (gl::RED, 2, gl::INVALID_ENUM),
            ];
            let values = [0.5f32; 300];
            for (map, n, error) in cases {
                gl.pixel_mapfv(map, n, &values);
                assert_eq!(gl.get_error(), error, "{map:#x} {n}");
                gl.pixel_mapuiv(map, n, &[7; 300]);
                assert_eq!(gl.get_error(), error, "{map:#x} {n}");
                gl.pixel_mapusv(map, n, &[7; 300]);
                assert_eq!(gl.get_error(), error, "{map:#x} {n}");
            }
            // Colour maps take any size.
            gl.pixel_mapfv(gl::PIXEL_MAP_G_TO_G, 3, &[0.0, 0.5, 1.0]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            // Too few values from Rust.
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 4, &[1.0; 3]);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            // Inside glBegin/glEnd.
            gl.begin(gl::POINTS);
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 1, &[1.0]);
            gl.end();
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_R_TO_R), [0.25, 0.75]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_S_TO_S), [1.0, 2.0]);
            // Queries: bad map, short destination.
            let mut out = [9.0f32; 1];
            gl.get_pixel_mapfv(gl::RED, &mut out);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            gl.get_pixel_mapfv(gl::PIXEL_MAP_R_TO_R, &mut out);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            assert_eq!(out, [9.0]);
            // First error wins.
            gl.pixel_mapfv(gl::RED, 1, &[0.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 0, &[0.0]);
            assert_eq!(gl.get_error(), gl::INVALID_ENUM);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn set_and_get_round_trip_in_all_three_types() {
    context()
        .with(|gl| {
            // Colour maps: floats clamped; integers map linearly, max → 1.0.
            gl.pixel_mapfv(gl::PIXEL_MAP_A_TO_A, 4, &[-1.0, 0.25, 0.5, 2.0]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_A_TO_A), [0.0, 0.25, 0.5, 1.0]);
            let mut us = [0u16; 4];
            gl.get_pixel_mapusv(gl::PIXEL_MAP_A_TO_A, &mut us);
            assert_eq!(us, [0, 16384, 32768, 65535]);
            let mut ui = [0u32; 4];
            gl.get_pixel_mapuiv(gl::PIXEL_MAP_A_TO_A, &mut ui);
            assert_eq!(ui, [0, 1073741824, 2147483648, u32::MAX]);
            gl.pixel_mapusv(gl::PIXEL_MAP_I_TO_B, 2, &[0, 65535]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_I_TO_B), [0.0, 1.0]);
            gl.pixel_mapuiv(gl::PIXEL_MAP_B_TO_B, 2, &[u32::MAX, 0]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_B_TO_B), [1.0, 0.0]);
            let mut us2 = [0u16; 2];
            gl.get_pixel_mapusv(gl::PIXEL_MAP_B_TO_B, &mut us2);
            assert_eq!(us2, [65535, 0]);
            // Index maps keep their values: I_TO_I floats as given, S_TO_S rounded.
            gl.pixel_mapfv(gl::PIXEL_MAP_I_TO_I, 2, &[2.75, 300.0]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_I_TO_I), [2.75, 300.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_S_TO_S, 4, &[2.5, 3.4, -1.5, 7.0]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_S_TO_S), [3.0, 3.0, -2.0, 7.0]);
            gl.pixel_mapuiv(gl::PIXEL_MAP_S_TO_S, 2, &[70000, 4_000_000_000]);
            let mut ui2 = [0u32; 2];
            gl.get_pixel_mapuiv(gl::PIXEL_MAP_S_TO_S, &mut ui2);
            assert_eq!(ui2, [70000, 4_000_000_000]);
            gl.get_pixel_mapusv(gl::PIXEL_MAP_S_TO_S, &mut us2);
            assert_eq!(us2, [65535, 65535]); // clamped to the type
            gl.pixel_mapusv(gl::PIXEL_MAP_I_TO_I, 2, &[5, 65535]);
            gl.get_pixel_mapuiv(gl::PIXEL_MAP_I_TO_I, &mut ui2);
            assert_eq!(ui2, [5, 65535]);
            assert_eq!(size(gl, gl::PIXEL_MAP_S_TO_S_SIZE), 2);
            // A full-size map.
            let ramp: Vec<f32> = (0..256).map(|i| i as f32 / 255.0).collect();
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 256, &ramp);
            assert_eq!(size(gl, gl::PIXEL_MAP_R_TO_R_SIZE), 256);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_R_TO_R), ramp);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn maps_are_in_no_attribute_group() {
    context()
        .with(|gl| {
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 2, &[0.5, 1.0]);
            gl.push_attrib(gl::ALL_ATTRIB_BITS);
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 1, &[0.25]);
            gl.pixel_transferi(gl::MAP_COLOR, 1);
            gl.pop_attrib();
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_R_TO_R), [0.25]);
            let mut b = [1u8];
            gl.get_booleanv(gl::MAP_COLOR, &mut b);
            assert_eq!(b, [0]); // MAP_COLOR itself is GL_PIXEL_MODE_BIT state
        })
        .unwrap();
}

#[test]
fn maps_come_from_the_unpack_buffer_and_go_to_the_pack_buffer() {
    context()
        .with(|gl| {
            let mut names = [0; 2];
            gl.gen_buffers(2, &mut names);
            gl.bind_buffer(gl::PIXEL_UNPACK_BUFFER, names[0]);
            let mut bytes = vec![0u8; 4];
            for v in [0.25f32, 0.5, 0.75, 1.0] {
                bytes.extend_from_slice(&v.to_ne_bytes());
            }
            gl.buffer_data(gl::PIXEL_UNPACK_BUFFER, bytes.len() as GLsizeiptr, Some(&bytes), gl::STATIC_DRAW);
            gl.pixel_mapfv_from_unpack_buffer(gl::PIXEL_MAP_G_TO_G, 4, 4);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            // Past the end: GL_INVALID_OPERATION, nothing stored.
            gl.pixel_mapfv_from_unpack_buffer(gl::PIXEL_MAP_G_TO_G, 4, 8);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION);
            // The C entry point takes the pointer as the offset.
            unsafe { gl.pixel_mapfv_raw(gl::PIXEL_MAP_A_TO_A, 2, 12 as *const GLfloat) };
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            gl.bind_buffer(gl::PIXEL_UNPACK_BUFFER, 0);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_G_TO_G), [0.25, 0.5, 0.75, 1.0]);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_A_TO_A), [0.75, 1.0]);

            gl.bind_buffer(gl::PIXEL_PACK_BUFFER, names[1]);
            gl.buffer_data(gl::PIXEL_PACK_BUFFER, 10, None, gl::STATIC_READ);
            gl.get_pixel_mapusv_to_pack_buffer(gl::PIXEL_MAP_G_TO_G, 2);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            gl.get_pixel_mapfv_to_pack_buffer(gl::PIXEL_MAP_G_TO_G, 0);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION); // 16 bytes do not fit
            let mut out = [0u8; 8];
            gl.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 2, 8, &mut out);
            let us: Vec<u16> = out.chunks(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect();
            assert_eq!(us, [16384, 32768, 49151, 65535]);
            // Null client pointers: GL_INVALID_VALUE.
            gl.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
            unsafe { gl.get_pixel_mapfv_raw(gl::PIXEL_MAP_G_TO_G, std::ptr::null_mut()) };
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
            unsafe { gl.pixel_mapfv_raw(gl::PIXEL_MAP_G_TO_G, 1, std::ptr::null()) };
            assert_eq!(gl.get_error(), gl::INVALID_VALUE);
            assert_eq!(mapfv(gl, gl::PIXEL_MAP_G_TO_G), [0.25, 0.5, 0.75, 1.0]);
        })
        .unwrap();
}

#[test]
fn draw_pixels_applies_map_color_after_scale_and_bias() {
    context()
        .with(|gl| {
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.window_pos3f(0.0, 0.0, 0.0);
            // R inverted through a 256-entry map, G through a two-entry step, A by size 4.
            let invert: Vec<f32> = (0..256).map(|i| (255 - i) as f32 / 255.0).collect();
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 256, &invert);
            gl.pixel_mapfv(gl::PIXEL_MAP_G_TO_G, 2, &[0.2, 0.8]);
            gl.pixel_mapfv(gl::PIXEL_MAP_B_TO_B, 1, &[1.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_A_TO_A, 4, &[0.0, 0.4, 0.6, 1.0]);
            let px = [10u8, 127, 0, 60, 200, 128, 0, 200];
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &px);
            assert_eq!(pixel(gl, 0, 0), [10, 127, 0, 60]); // MAP_COLOR off: untouched
            gl.pixel_transferi(gl::MAP_COLOR, gl::TRUE as GLint);
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &px);
            // A: round(60/255 · 3) = 1 → 0.4; round(200/255 · 3) = 2 → 0.6.
            assert_eq!(pixel(gl, 0, 0), [245, 51, 255, 102]);
            assert_eq!(pixel(gl, 1, 0), [55, 204, 255, 153]);
            // Scale and bias come first: G 127 · 2 → 1.0 → entry 1.
            gl.pixel_transferf(gl::GREEN_SCALE, 2.0);
            gl.pixel_transferf(gl::RED_BIAS, -1.0);
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &px);
            assert_eq!(pixel(gl, 0, 0), [255, 204, 255, 102]);
            // Float data are clamped before the lookup.
            gl.pixel_transferf(gl::GREEN_SCALE, 1.0);
            gl.pixel_transferf(gl::RED_BIAS, 0.0);
            let f: Vec<u8> = [-3.0f32, 7.0, 0.5, 0.5].iter().flat_map(|v| v.to_ne_bytes()).collect();
            gl.draw_pixels(1, 1, gl::RGBA, gl::FLOAT, &f);
            assert_eq!(pixel(gl, 0, 0), [255, 204, 255, 153]); // A: 1.5 → 2 (ties to even)
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn color_index_rectangles_convert_through_i_to_rgba() {
    context()
        .with(|gl| {
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.window_pos3f(0.0, 0.0, 0.0);
            // The default maps: everything (0, 0, 0, 0).
            gl.draw_pixels(1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &[3]);
            assert_eq!(pixel(gl, 0, 0), [0, 0, 0, 0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_I_TO_R, 4, &[0.0, 1.0, 0.0, 0.2]);
            gl.pixel_mapfv(gl::PIXEL_MAP_I_TO_G, 2, &[0.4, 0.6]);
            gl.pixel_mapfv(gl::PIXEL_MAP_I_TO_B, 1, &[1.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_I_TO_A, 4, &[1.0, 1.0, 1.0, 0.5]);
            // Index & (size − 1): 5 → R entry 1, G entry 1; 6 → R entry 2, G entry 0.
            gl.draw_pixels(4, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &[0, 5, 6, 3]);
            assert_eq!(pixel(gl, 0, 0), [0, 102, 255, 255]);
            assert_eq!(pixel(gl, 1, 0), [255, 153, 255, 255]);
            assert_eq!(pixel(gl, 2, 0), [0, 102, 255, 255]);
            assert_eq!(pixel(gl, 3, 0), [51, 153, 255, 128]);
            // Shift and offset first; scale, bias and MAP_COLOR do not apply after.
            gl.pixel_transferi(gl::INDEX_SHIFT, 1);
            gl.pixel_transferi(gl::INDEX_OFFSET, 1);
            gl.pixel_transferf(gl::RED_SCALE, 0.0);
            gl.pixel_transferi(gl::MAP_COLOR, 1);
            gl.draw_pixels(1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &[1]); // 1 · 2 + 1 = 3
            assert_eq!(pixel(gl, 0, 0), [51, 153, 255, 128]);
            // Bitmap type: bits are indices 0 and 1.
            gl.pixel_transferi(gl::INDEX_SHIFT, 0);
            gl.pixel_transferi(gl::INDEX_OFFSET, 0);
            gl.draw_pixels(2, 1, gl::COLOR_INDEX, gl::BITMAP, &[0b0100_0000]);
            assert_eq!(pixel(gl, 0, 0), [0, 102, 255, 255]);
            assert_eq!(pixel(gl, 1, 0), [255, 153, 255, 255]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn stencil_indices_go_through_s_to_s_with_map_stencil() {
    context()
        .with(|gl| {
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.pixel_mapusv(gl::PIXEL_MAP_S_TO_S, 4, &[10, 20, 30, 300]);
            gl.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1, 7]);
            let s = gl.framebuffer().depth_stencil.as_ref().unwrap().stencils();
            assert_eq!([s[0], s[1]], [1, 7]); // MAP_STENCIL off
            gl.pixel_transferi(gl::MAP_STENCIL, 1);
            gl.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1, 7]);
            let s = gl.framebuffer().depth_stencil.as_ref().unwrap().stencils();
            assert_eq!([s[0], s[1]], [20, (300 & 0xFF) as u8]);
            // Offset before the lookup; glCopyPixels maps too.
            gl.pixel_transferi(gl::INDEX_OFFSET, 1);
            gl.window_pos3f(4.0, 0.0, 0.0);
            gl.copy_pixels(0, 0, 1, 1, gl::STENCIL); // 20 + 1 = 21 → entry 1 → 20
            let s = gl.framebuffer().depth_stencil.as_ref().unwrap().stencils();
            assert_eq!(s[4], 20);
            // glReadPixels: offset then map, then the type's mask.
            let mut out = [0u8; 8];
            gl.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_INT, &mut out);
            let v: Vec<u32> = out.chunks(4).map(|c| u32::from_ne_bytes(c.try_into().unwrap())).collect();
            assert_eq!(v, [20, 20]); // (20 + 1) & 3 = 1 and (44 + 1) & 3 = 1: entry 1
            // Without the map the index is masked by the type only (table 4.8).
            gl.pixel_transferi(gl::MAP_STENCIL, 0);
            gl.pixel_transferi(gl::INDEX_OFFSET, 300);
            gl.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_INT, &mut out);
            let v: Vec<u32> = out.chunks(4).map(|c| u32::from_ne_bytes(c.try_into().unwrap())).collect();
            assert_eq!(v, [320, 344]);
            let mut b = [0u8; 2];
            gl.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut b);
            assert_eq!(b, [320u32 as u8, 344u32 as u8]);
            gl.pixel_transferi(gl::INDEX_SHIFT, -2);
            gl.pixel_transferi(gl::INDEX_OFFSET, 0);
            gl.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut b);
            assert_eq!(b, [5, 11]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

fn read_u8(gl: &mut Gl, x: i32, y: i32, w: i32, format: GLenum) -> Vec<u8> {
    let n = match format {
        gl::RGBA => 4,
        gl::RGB => 3,
        _ => 1,
    };
    let mut out = vec![0u8; (w as usize * n).next_multiple_of(4)];
    gl.read_pixels(x, y, w, 1, format, gl::UNSIGNED_BYTE, &mut out);
    out.truncate(w as usize * n);
    out
}

#[test]
fn read_pixels_applies_scale_bias_and_map_color() {
    context()
        .with(|gl| {
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.draw_pixels(2, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[100, 50, 200, 255, 0, 255, 128, 64]);
            assert_eq!(read_u8(gl, 0, 0, 2, gl::RGBA), [100, 50, 200, 255, 0, 255, 128, 64]);
            // Scale and bias, clamped.
            gl.pixel_transferf(gl::RED_SCALE, 2.0);
            gl.pixel_transferf(gl::GREEN_BIAS, 0.25);
            gl.pixel_transferf(gl::ALPHA_SCALE, 0.25);
            assert_eq!(read_u8(gl, 0, 0, 2, gl::RGBA), [200, 114, 200, 64, 0, 255, 128, 16]);
            // Luminance is the sum of the transferred components.
            assert_eq!(read_u8(gl, 0, 0, 2, gl::LUMINANCE), [255, 255]);
            // FLOAT readback keeps the transferred floats exactly.
            let mut out = [0u8; 32];
            gl.read_pixels(0, 0, 2, 1, gl::RGBA, gl::FLOAT, &mut out);
            let f: Vec<f32> = out.chunks(4).map(|c| f32::from_ne_bytes(c.try_into().unwrap())).collect();
            let c = |v: u8, s: f32, b: f32| (v as f32 / 255.0 * s + b).clamp(0.0, 1.0);
            assert_eq!(
                f,
                [
                    c(100, 2.0, 0.0),
                    c(50, 1.0, 0.25),
                    c(200, 1.0, 0.0),
                    c(255, 0.25, 0.0),
                    0.0,
                    1.0,
                    c(128, 1.0, 0.0),
                    c(64, 0.25, 0.0)
                ]
            );
            // MAP_COLOR after scale and bias.
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 2, &[0.0, 0.5]);
            gl.pixel_mapfv(gl::PIXEL_MAP_G_TO_G, 4, &[1.0, 0.75, 0.5, 0.25]);
            gl.pixel_mapfv(gl::PIXEL_MAP_B_TO_B, 1, &[0.1]);
            gl.pixel_mapfv(gl::PIXEL_MAP_A_TO_A, 2, &[0.0, 1.0]);
            gl.pixel_transferi(gl::MAP_COLOR, 1);
            // R 1.57 → 1 → 0.5; G 0.446 → round(1.34) = 1 → 0.75; B → 0.1; A 0.25 → 0.
            assert_eq!(read_u8(gl, 0, 0, 1, gl::RGBA), [128, 191, 26, 0]);
            gl.read_pixels(0, 0, 1, 1, gl::RGBA, gl::FLOAT, &mut out);
            let f: Vec<f32> =
                out[..16].chunks(4).map(|c| f32::from_ne_bytes(c.try_into().unwrap())).collect();
            assert_eq!(f, [0.5, 0.75, 0.1, 0.0]);
            // Packed types take the transferred floats too.
            let mut p = [0u8; 2];
            gl.read_pixels(1, 0, 1, 1, gl::RGB, gl::UNSIGNED_SHORT_5_6_5, &mut p);
            // R 0 → 0.0; G 1.0 → entry 3 → 0.25 → 16 of 63; B 0.1 → 3 of 31.
            assert_eq!(u16::from_ne_bytes(p), (16 << 5) | 3);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}

#[test]
fn read_pixels_scales_and_biases_depth() {
    context()
        .with(|gl| {
            gl.clear_depth(0.5);
            gl.clear(gl::DEPTH_BUFFER_BIT);
            let mut out = [0u8; 4];
            gl.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut out);
            let d0 = f32::from_ne_bytes(out);
            gl.pixel_transferf(gl::DEPTH_SCALE, 0.5);
            gl.pixel_transferf(gl::DEPTH_BIAS, 0.125);
            gl.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut out);
            assert_eq!(f32::from_ne_bytes(out), d0 * 0.5 + 0.125);
            gl.pixel_transferf(gl::DEPTH_BIAS, 1.0);
            let mut us = [0u8; 2];
            gl.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT, &mut us);
            assert_eq!(u16::from_ne_bytes(us), 65535); // clamped
        })
        .unwrap();
}

#[test]
fn copy_pixels_applies_map_color() {
    context()
        .with(|gl| {
            gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
            gl.window_pos3f(0.0, 0.0, 0.0);
            gl.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[100, 200, 30, 255]);
            gl.pixel_mapfv(gl::PIXEL_MAP_R_TO_R, 2, &[1.0, 0.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_G_TO_G, 2, &[1.0, 0.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_B_TO_B, 2, &[1.0, 0.0]);
            gl.pixel_mapfv(gl::PIXEL_MAP_A_TO_A, 2, &[0.0, 1.0]);
            gl.pixel_transferi(gl::MAP_COLOR, 1);
            gl.window_pos3f(2.0, 0.0, 0.0);
            gl.copy_pixels(0, 0, 1, 1, gl::COLOR);
            assert_eq!(pixel(gl, 2, 0), [255, 0, 255, 255]);
            gl.pixel_transferi(gl::MAP_COLOR, 0);
            gl.pixel_transferf(gl::BLUE_SCALE, 4.0);
            gl.window_pos3f(3.0, 0.0, 0.0);
            gl.copy_pixels(0, 0, 1, 1, gl::COLOR);
            assert_eq!(pixel(gl, 3, 0), [100, 200, 120, 255]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
}
