//! `glReadPixels` (GL 2.1 §4.3.2): every format × type on a known two-colour image, the
//! pack modes (alignment, row length, skips, swap bytes), clipping at the window edge,
//! depth and stencil readback, pixel pack buffers, and every error with "nothing
//! written".
//!
//! The known image is made by clears: the whole 4×3 window in colour A, then a scissored
//! clear of x ∈ [2, 4), y ∈ [1, 3) in colour B. Expected values are computed here from
//! the spec's formulas in integer arithmetic, independently of the implementation.

use minigl::gl;
use minigl::types::*;
use minigl::{Context, Gl};

const W: i32 = 4;
const H: i32 = 3;
/// Colour A: its luminance sum (0x180) clamps to 0xFF.
const A: [u8; 4] = [0x10, 0x80, 0xF0, 0xFF];
/// Colour B: luminance 0x63, unclamped.
const B: [u8; 4] = [0x40, 0x01, 0x22, 0x7F];
const SENTINEL: u8 = 0xEE;

fn context() -> Context {
    Context::builder(W as usize, H as usize).depth_stencil(24, 8).build().unwrap()
}

fn clear_color(gl: &mut Gl, c: [u8; 4]) {
    let f = c.map(|v| v as f32 / 255.0);
    gl.clear_color(f[0], f[1], f[2], f[3]);
    gl.clear(gl::COLOR_BUFFER_BIT);
}

/// Draws the two-colour image.
fn two_colours(gl: &mut Gl) {
    clear_color(gl, A);
    gl.enable(gl::SCISSOR_TEST);
    gl.scissor(2, 1, 2, 2);
    clear_color(gl, B);
    gl.disable(gl::SCISSOR_TEST);
    assert_eq!(gl.get_error(), gl::NO_ERROR);
}

/// The colour of window pixel (x, y) of the two-colour image.
fn colour_at(x: i32, y: i32) -> [u8; 4] {
    if x >= 2 && y >= 1 { B } else { A }
}

#[allow(clippy::too_many_arguments)]
fn read(gl: &mut Gl, x: i32, y: i32, w: i32, h: i32, format: GLenum, type_: GLenum, len: usize) -> Vec<u8> {
    let mut out = vec![SENTINEL; len];
    gl.read_pixels(x, y, w, h, format, type_, &mut out);
    out
}

/// The components a colour format writes, in memory order (GL 2.1 §4.3.2).
fn components(format: GLenum, [r, g, b, a]: [u8; 4]) -> Vec<u8> {
    let l = (r as u32 + g as u32 + b as u32).min(255) as u8;
    match format {
        gl::RED => vec![r],
        gl::GREEN => vec![g],
        gl::BLUE => vec![b],
        gl::ALPHA => vec![a],
        gl::RGB => vec![r, g, b],
        gl::RGBA => vec![r, g, b, a],
        gl::BGR => vec![b, g, r],
        gl::BGRA => vec![b, g, r, a],
        gl::LUMINANCE => vec![l],
        gl::LUMINANCE_ALPHA => vec![l, a],
        _ => unreachable!(),
    }
}

/// GL 2.1 "Reversed component conversions" of an 8-bit value v (c = v/255), in native
/// byte order. Unsigned: (2^N − 1)v/255 is exactly v times 1, 0x101, 0x1010101. Signed:
/// ((2^N − 1)c − 1)/2 = (m·v − 1)/2 with m odd, which rounds (halves away from zero) to
/// ⌊m·v/2⌋ for v ≥ 1 and to −1 for v = 0.
fn convert(type_: GLenum, v: u8) -> Vec<u8> {
    let v32 = v as u32;
    let signed = |m: i64| if v == 0 { -1 } else { m * v as i64 / 2 };
    match type_ {
        gl::UNSIGNED_BYTE => vec![v],
        gl::BYTE => (signed(1) as i8).to_ne_bytes().to_vec(),
        gl::UNSIGNED_SHORT => ((v32 * 0x101) as u16).to_ne_bytes().to_vec(),
        gl::SHORT => (signed(257) as i16).to_ne_bytes().to_vec(),
        gl::UNSIGNED_INT => (v32 * 0x0101_0101).to_ne_bytes().to_vec(),
        gl::INT => (signed(0x0101_0101) as i32).to_ne_bytes().to_vec(),
        gl::FLOAT => (v as f32 / 255.0).to_ne_bytes().to_vec(),
        _ => unreachable!(),
    }
}

const COLOR_FORMATS: [GLenum; 10] = [
    gl::RED,
    gl::GREEN,
    gl::BLUE,
    gl::ALPHA,
    gl::RGB,
    gl::RGBA,
    gl::BGR,
    gl::BGRA,
    gl::LUMINANCE,
    gl::LUMINANCE_ALPHA,
];
const TYPES: [GLenum; 7] =
    [gl::UNSIGNED_BYTE, gl::BYTE, gl::UNSIGNED_SHORT, gl::SHORT, gl::UNSIGNED_INT, gl::INT, gl::FLOAT];

fn type_size(type_: GLenum) -> usize {
    match type_ {
        gl::UNSIGNED_BYTE | gl::BYTE => 1,
        gl::UNSIGNED_SHORT | gl::SHORT => 2,
        _ => 4,
    }
}

#[test]
fn every_colour_format_and_type_reads_the_known_image() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
        for format in COLOR_FORMATS {
            for type_ in TYPES {
                let mut expected = Vec::new();
                // Bottom row first, left to right (GL 2.1 §4.3.2).
                for y in 0..H {
                    for x in 0..W {
                        for v in components(format, colour_at(x, y)) {
                            expected.extend(convert(type_, v));
                        }
                    }
                }
                let mut got = read(gl, 0, 0, W, H, format, type_, expected.len() + 3);
                assert_eq!(gl.get_error(), gl::NO_ERROR, "format 0x{format:04X} type 0x{type_:04X}");
                assert_eq!(got.split_off(expected.len()), [SENTINEL; 3], "wrote past the extent");
                assert_eq!(got, expected, "format 0x{format:04X} type 0x{type_:04X}");
            }
        }
    })
    .unwrap();
}

#[test]
fn known_conversions_of_single_values() {
    // Spot checks of the table against hand-computed numbers.
    let ctx = context();
    ctx.with(|gl| {
        clear_color(gl, [0xAB, 0x00, 0x80, 0xFF]);
        let rgba = |gl: &mut Gl, t| read(gl, 0, 0, 1, 1, gl::RGBA, t, 16);
        let us: Vec<u16> =
            rgba(gl, gl::UNSIGNED_SHORT)[..8].chunks(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect();
        assert_eq!(us, [0xABAB, 0x0000, 0x8080, 0xFFFF]);
        let b: Vec<i8> = rgba(gl, gl::BYTE)[..4].iter().map(|&v| v as i8).collect();
        assert_eq!(b, [85, -1, 64, 127]); // (171−1)/2, −0.5→−1, 63.5→64, 127
        let i: Vec<i32> =
            rgba(gl, gl::INT).chunks(4).map(|c| i32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect();
        assert_eq!(i, [1440077269, -1, 1077952576, i32::MAX]);
        let f: Vec<f32> =
            rgba(gl, gl::FLOAT).chunks(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect();
        assert_eq!(f, [171.0 / 255.0, 0.0, 128.0 / 255.0, 1.0]);
    })
    .unwrap();
}

#[test]
fn default_alignment_pads_rgb_rows() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        // Width 3 RGB bytes: 9 bytes a row, stride 12 with the initial alignment 4.
        let got = read(gl, 1, 0, 3, 3, gl::RGB, gl::UNSIGNED_BYTE, 40);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        for j in 0..3 {
            let row = &got[j * 12..j * 12 + 9];
            let expected: Vec<u8> =
                (1..4).flat_map(|x| components(gl::RGB, colour_at(x, j as i32))).collect();
            assert_eq!(row, expected, "row {j}");
            if j < 2 {
                assert_eq!(&got[j * 12 + 9..j * 12 + 12], [SENTINEL; 3], "padding of row {j}");
            }
        }
        // The last row needs only 9 bytes: the extent is 2·12 + 9 = 33.
        assert_eq!(&got[33..], [SENTINEL; 7]);
    })
    .unwrap();
}

#[test]
fn pack_alignment_with_odd_widths() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        // (format, type, width, alignment, stride): stride = a·⌈s·n·l / a⌉ bytes when s < a,
        // else s·n·l (GL 2.1 §3.6.1).
        let cases = [
            (gl::RGB, gl::UNSIGNED_BYTE, 3, 1, 9),
            (gl::RGB, gl::UNSIGNED_BYTE, 3, 2, 10),
            (gl::RGB, gl::UNSIGNED_BYTE, 3, 4, 12),
            (gl::RGB, gl::UNSIGNED_BYTE, 3, 8, 16),
            (gl::RED, gl::UNSIGNED_BYTE, 1, 8, 8),
            (gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, 3, 4, 8),
            (gl::RED, gl::SHORT, 3, 4, 8),
            (gl::RED, gl::SHORT, 3, 8, 8),
            (gl::RED, gl::SHORT, 3, 2, 6),
            (gl::RGB, gl::UNSIGNED_SHORT, 1, 8, 8),
            (gl::RED, gl::FLOAT, 3, 2, 12),
            (gl::RED, gl::FLOAT, 3, 8, 16),
            (gl::RGB, gl::FLOAT, 1, 8, 16),
        ];
        for (format, type_, width, alignment, stride) in cases {
            gl.pixel_storei(gl::PACK_ALIGNMENT, alignment);
            let group = components(format, A).len() * type_size(type_);
            let height = 3usize;
            let extent = (height - 1) * stride + width * group;
            // Exactly the extent suffices; one byte less is an error that writes nothing.
            let mut short = vec![SENTINEL; extent - 1];
            gl.read_pixels(0, 0, width as i32, height as i32, format, type_, &mut short);
            assert_eq!(gl.get_error(), gl::INVALID_OPERATION, "{format:#x} {type_:#x} a={alignment}");
            assert!(short.iter().all(|&b| b == SENTINEL));
            let got = read(gl, 0, 0, width as i32, height as i32, format, type_, extent + 1);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
            for j in 0..height {
                let expected: Vec<u8> = (0..width as i32)
                    .flat_map(|x| components(format, colour_at(x, j as i32)))
                    .flat_map(|v| convert(type_, v))
                    .collect();
                assert_eq!(
                    &got[j * stride..j * stride + width * group],
                    expected,
                    "{format:#x} {type_:#x} a={alignment} row {j}"
                );
                if j + 1 < height {
                    assert!(got[j * stride + width * group..(j + 1) * stride].iter().all(|&b| b == SENTINEL));
                }
            }
            assert_eq!(got[extent], SENTINEL);
        }
    })
    .unwrap();
}

#[test]
fn row_length_and_skips_place_the_rectangle() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        gl.pixel_storei(gl::PACK_ROW_LENGTH, 6);
        gl.pixel_storei(gl::PACK_SKIP_PIXELS, 2);
        gl.pixel_storei(gl::PACK_SKIP_ROWS, 1);
        // 2×2 RGBA bytes from (1, 1): rows 24 bytes apart, first group at 1·24 + 2·4.
        let extent = 2 * 24 + 2 * 4 + 2 * 4;
        let got = read(gl, 1, 1, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, extent + 4);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        let mut expected = vec![SENTINEL; extent + 4];
        for j in 0..2 {
            for i in 0..2 {
                let at = (1 + j) * 24 + (2 + i) * 4;
                expected[at..at + 4].copy_from_slice(&colour_at(1 + i as i32, 1 + j as i32));
            }
        }
        assert_eq!(got, expected);
        // Skips and row length apply in units of groups of the type: LUMINANCE floats.
        gl.pixel_storei(gl::PACK_ROW_LENGTH, 3);
        gl.pixel_storei(gl::PACK_SKIP_PIXELS, 1);
        gl.pixel_storei(gl::PACK_SKIP_ROWS, 0);
        let got = read(gl, 2, 0, 2, 2, gl::LUMINANCE, gl::FLOAT, 24);
        let f = |k: usize| f32::from_ne_bytes([got[4 * k], got[4 * k + 1], got[4 * k + 2], got[4 * k + 3]]);
        assert_eq!(&got[..4], [SENTINEL; 4]);
        let lb = 0x63 as f32 / 255.0;
        assert_eq!([f(1), f(2), f(4), f(5)], [1.0, 1.0, lb, lb]);
        assert_eq!(&got[12..16], [SENTINEL; 4]);
    })
    .unwrap();
}

#[test]
fn swap_bytes_reverses_each_element() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        gl.clear_stencil(5);
        gl.clear(gl::STENCIL_BUFFER_BIT);
        gl.pixel_storei(gl::PACK_SWAP_BYTES, 1);
        let got = read(gl, 0, 0, 1, 1, gl::RGBA, gl::FLOAT, 16);
        for (k, &v) in A.iter().enumerate() {
            let mut bytes = (v as f32 / 255.0).to_ne_bytes();
            bytes.reverse();
            assert_eq!(got[4 * k..4 * k + 4], bytes);
        }
        let got = read(gl, 0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_SHORT, 4);
        assert_eq!(got, [0x0500u16.to_ne_bytes(), 0x0500u16.to_ne_bytes()].concat());
        // Bytes have nothing to swap.
        assert_eq!(read(gl, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 4), A);
        // Packed types swap the whole packed integer.
        let got = read(gl, 3, 2, 1, 1, gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, 4);
        let value = u32::from_le_bytes([B[2], B[1], B[0], B[3]]);
        assert_eq!(got, value.swap_bytes().to_ne_bytes());
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
    .unwrap();
}

#[test]
fn packed_types_pack_the_fields() {
    let ctx = context();
    ctx.with(|gl| {
        // (R, G, B, A) = (0xFF, 0x00, 0x80, 0x40): fields (2^b − 1)v/255 rounded, e.g.
        // 0x80 → 4 (3 bits), 2 (2 bits), 8 (4 bits), 16 (5 bits), 514 (10 bits);
        // 0x40 → 4 (4 bits), 0 (1 bit), 1 (2 bits).
        clear_color(gl, [0xFF, 0x00, 0x80, 0x40]);
        let cases: [(GLenum, GLenum, u32); 16] = [
            (gl::RGB, gl::UNSIGNED_BYTE_3_3_2, 0xE2),
            (gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV, 0x87),
            (gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 0xF810),
            (gl::RGB, gl::UNSIGNED_SHORT_5_6_5_REV, 0x801F),
            (gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4, 0xF084),
            (gl::BGRA, gl::UNSIGNED_SHORT_4_4_4_4, 0x80F4),
            (gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV, 0x480F),
            (gl::RGBA, gl::UNSIGNED_SHORT_5_5_5_1, 0xF820),
            (gl::RGBA, gl::UNSIGNED_SHORT_1_5_5_5_REV, 0x401F),
            (gl::RGBA, gl::UNSIGNED_INT_8_8_8_8, 0xFF00_8040),
            (gl::BGRA, gl::UNSIGNED_INT_8_8_8_8, 0x8000_FF40),
            (gl::RGBA, gl::UNSIGNED_INT_8_8_8_8_REV, 0x4080_00FF),
            (gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, 0x40FF_0080),
            (gl::RGBA, gl::UNSIGNED_INT_10_10_10_2, 0xFFC0_0809),
            (gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV, 0x6020_03FF),
            (gl::BGRA, gl::UNSIGNED_INT_2_10_10_10_REV, 0x7FF0_0202),
        ];
        gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
        for (format, type_, expected) in cases {
            let got = read(gl, 0, 0, 2, 1, format, type_, 9);
            assert_eq!(gl.get_error(), gl::NO_ERROR, "{type_:#x}");
            let size = match type_ {
                gl::UNSIGNED_BYTE_3_3_2 | gl::UNSIGNED_BYTE_2_3_3_REV => 1,
                gl::UNSIGNED_INT_8_8_8_8
                | gl::UNSIGNED_INT_8_8_8_8_REV
                | gl::UNSIGNED_INT_10_10_10_2
                | gl::UNSIGNED_INT_2_10_10_10_REV => 4,
                _ => 2,
            };
            let one = &expected.to_ne_bytes()[..];
            let one = if cfg!(target_endian = "little") { &one[..size] } else { &one[4 - size..] };
            assert_eq!(&got[..2 * size], [one, one].concat(), "{format:#x} {type_:#x}");
            assert!(got[2 * size..].iter().all(|&b| b == SENTINEL), "{type_:#x} wrote past its extent");
        }
    })
    .unwrap();
}

#[test]
fn reading_partly_outside_the_window_writes_only_the_inside() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
        // A 4×4 RGBA rectangle from (−1, 1): window columns −1..3, rows 1..5; only
        // columns 0..3 of rows 1 and 2 exist.
        let got = read(gl, -1, 1, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE, 64);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        for j in 0..4 {
            for i in 0..4 {
                let (x, y) = (i - 1, j + 1);
                let at = (j as usize * 4 + i as usize) * 4;
                let expected =
                    if (0..W).contains(&x) && (0..H).contains(&y) { colour_at(x, y) } else { [SENTINEL; 4] };
                assert_eq!(got[at..at + 4], expected, "pixel ({x}, {y})");
            }
        }
        // Entirely outside: nothing written, no error.
        let got = read(gl, 100, -50, 2, 2, gl::RGBA, gl::FLOAT, 64);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert!(got.iter().all(|&b| b == SENTINEL));
        // Corners far out of range do not overflow.
        let got = read(gl, i32::MAX, i32::MIN, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 4);
        assert_eq!((gl.get_error(), got), (gl::NO_ERROR, vec![SENTINEL; 4]));
        let got = read(gl, i32::MIN, 0, 8, 1, gl::RED, gl::UNSIGNED_BYTE, 8);
        assert_eq!((gl.get_error(), got), (gl::NO_ERROR, vec![SENTINEL; 8]));
    })
    .unwrap();
}

fn u32s(bytes: &[u8]) -> Vec<u32> {
    bytes.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
}
fn f32s(bytes: &[u8]) -> Vec<f32> {
    bytes.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
}
fn u16s(bytes: &[u8]) -> Vec<u16> {
    bytes.chunks_exact(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect()
}

#[test]
fn depth_reads_back_cleared_values_exactly() {
    // Clear depth 0.5 stores round(0.5 · (2^bits − 1)); readback is that over 2^bits − 1,
    // converted by the reversed component conversions.
    // (bits, UNSIGNED_INT, FLOAT bits, UNSIGNED_SHORT, UNSIGNED_BYTE, BYTE, INT)
    let cases: [(u8, u32, u32, u16, u8, i8, i32); 3] = [
        // 32768/65535: UINT = 32768 · 65537; FLOAT = 0.5 + 2^−17 (nearest float).
        (16, 0x8000_8000, 0x3F00_0080, 0x8000, 128, 63, 0x4000_4000),
        // 0x800000/(2^24 − 1): UINT = 2147483775.500003… → 0x80000080; FLOAT 0.5 + 2^−24.
        (24, 0x8000_0080, 0x3F00_0001, 0x8000, 128, 63, 0x4000_003F),
        // 2^31/(2^32 − 1): UINT is the stored value; FLOAT rounds to 0.5.
        (32, 0x8000_0000, 0x3F00_0000, 0x8000, 128, 63, 0x4000_0000),
    ];
    for (bits, uint, float_bits, ushort, ubyte, byte, int) in cases {
        // 32 depth bits only without stencil (they share a word).
        let stencil = if bits == 32 { 0 } else { 8 };
        let ctx = Context::builder(3, 2).depth_stencil(bits, stencil).build().unwrap();
        ctx.with(|gl| {
            gl.clear_depth(0.5);
            gl.clear(gl::DEPTH_BUFFER_BIT);
            let ui = u32s(&read(gl, 0, 0, 3, 2, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, 24));
            assert_eq!(ui, [uint; 6], "{bits}-bit UNSIGNED_INT");
            let f = read(gl, 0, 0, 3, 2, gl::DEPTH_COMPONENT, gl::FLOAT, 24);
            assert_eq!(f32s(&f), [f32::from_bits(float_bits); 6], "{bits}-bit FLOAT");
            let us = u16s(&read(gl, 1, 1, 2, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT, 4));
            assert_eq!(us, [ushort; 2], "{bits}-bit UNSIGNED_SHORT");
            assert_eq!(read(gl, 0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE, 1), [ubyte]);
            assert_eq!(read(gl, 0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::BYTE, 1), [byte as u8]);
            let i = read(gl, 0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::INT, 4);
            assert_eq!(i32::from_ne_bytes([i[0], i[1], i[2], i[3]]), int, "{bits}-bit INT");
            // 1.0 and 0.0 are exact at every depth.
            gl.clear_depth(1.0);
            gl.clear(gl::DEPTH_BUFFER_BIT);
            gl.enable(gl::SCISSOR_TEST);
            gl.scissor(0, 0, 1, 1);
            gl.clear_depth(0.0);
            gl.clear(gl::DEPTH_BUFFER_BIT);
            gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
            let ui = u32s(&read(gl, 0, 0, 2, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, 8));
            assert_eq!(ui, [0, u32::MAX]);
            assert_eq!(f32s(&read(gl, 0, 0, 2, 1, gl::DEPTH_COMPONENT, gl::FLOAT, 8)), [0.0, 1.0]);
            assert_eq!(u16s(&read(gl, 0, 0, 2, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT, 4)), [0, 0xFFFF]);
            assert_eq!(gl.get_error(), gl::NO_ERROR);
        })
        .unwrap();
    }
}

#[test]
fn depth_ignores_the_read_buffer() {
    let ctx = context();
    ctx.with(|gl| {
        gl.clear_depth(0.25);
        gl.clear(gl::DEPTH_BUFFER_BIT);
        gl.read_buffer(gl::NONE);
        // 24-bit 0x400000 → (2^32 − 1)·0x400000/(2^24 − 1) = 1073741887.75 → 0x40000040.
        let ui = u32s(&read(gl, 0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, 4));
        assert_eq!((gl.get_error(), ui), (gl::NO_ERROR, vec![0x4000_0040]));
    })
    .unwrap();
}

#[test]
fn stencil_reads_back_masked_indices() {
    let ctx = context();
    ctx.with(|gl| {
        gl.clear_stencil(0xA5);
        gl.clear(gl::STENCIL_BUFFER_BIT);
        gl.enable(gl::SCISSOR_TEST);
        gl.scissor(1, 0, 1, 1);
        gl.clear_stencil(0x02);
        gl.clear(gl::STENCIL_BUFFER_BIT);
        gl.disable(gl::SCISSOR_TEST);
        gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
        let st = |gl: &mut Gl, t, len| read(gl, 0, 0, 2, 1, gl::STENCIL_INDEX, t, len);
        assert_eq!(st(gl, gl::UNSIGNED_BYTE, 2), [0xA5, 0x02]);
        // GL 2.1 §4.3.2, index masks: BYTE keeps 7 bits.
        assert_eq!(st(gl, gl::BYTE, 2), [0x25, 0x02]);
        assert_eq!(u16s(&st(gl, gl::UNSIGNED_SHORT, 4)), [0xA5, 0x02]);
        assert_eq!(u16s(&st(gl, gl::SHORT, 4)), [0xA5, 0x02]);
        assert_eq!(u32s(&st(gl, gl::UNSIGNED_INT, 8)), [0xA5, 0x02]);
        assert_eq!(u32s(&st(gl, gl::INT, 8)), [0xA5, 0x02]);
        assert_eq!(f32s(&st(gl, gl::FLOAT, 8)), [165.0, 2.0]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        // GL_BITMAP: one bit per index (masked to 1), most significant bit first; the
        // byte's other bits are left alone.
        let mut bits = [0x00u8, SENTINEL];
        gl.read_pixels(0, 0, 4, 1, gl::STENCIL_INDEX, gl::BITMAP, &mut bits[..1]);
        assert_eq!((gl.get_error(), bits), (gl::NO_ERROR, [0b1011_0000, SENTINEL]));
        gl.pixel_storei(gl::PACK_LSB_FIRST, 1);
        gl.pixel_storei(gl::PACK_SKIP_PIXELS, 3);
        let mut bits = [0xFFu8; 2];
        gl.read_pixels(0, 0, 4, 1, gl::STENCIL_INDEX, gl::BITMAP, &mut bits);
        // Bits 3..7 (least significant first) become 1, 0, 1, 1.
        assert_eq!((gl.get_error(), bits), (gl::NO_ERROR, [0b1110_1111, 0xFF]));
    })
    .unwrap();
}

#[test]
fn the_read_buffer_selects_front_or_back() {
    let ctx = Context::builder(2, 2).double_buffered(true).build().unwrap();
    ctx.with(|gl| {
        // Drawing goes to the back buffer; the front stays black.
        clear_color(gl, B);
        assert_eq!(read(gl, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 4), B);
        gl.read_buffer(gl::FRONT);
        assert_eq!(read(gl, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 4), [0, 0, 0, 0]);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
    .unwrap();
}

/// Runs `f`, which must fail with `code`, on a sentinel-filled buffer of `len` bytes and
/// checks that nothing was written.
fn expect_error(gl: &mut Gl, code: GLenum, what: &str, f: impl FnOnce(&mut Gl, &mut [u8])) {
    let mut out = vec![SENTINEL; 256];
    f(gl, &mut out);
    assert_eq!(gl.get_error(), code, "{what}");
    assert!(out.iter().all(|&b| b == SENTINEL), "{what}: wrote despite the error");
}

#[test]
fn errors_write_nothing() {
    const HALF_FLOAT: GLenum = 0x140B;
    const DEPTH_STENCIL: GLenum = 0x84F9;
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        let e = gl::INVALID_ENUM;
        expect_error(gl, e, "format RGBA8", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, gl::RGBA8, gl::UNSIGNED_BYTE, o)
        });
        expect_error(gl, e, "format DEPTH_STENCIL", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, DEPTH_STENCIL, gl::FLOAT, o)
        });
        expect_error(gl, e, "type DOUBLE", |gl, o| gl.read_pixels(0, 0, 1, 1, gl::RGBA, gl::DOUBLE, o));
        expect_error(gl, e, "type HALF_FLOAT", |gl, o| gl.read_pixels(0, 0, 1, 1, gl::RGBA, HALF_FLOAT, o));
        expect_error(gl, e, "BITMAP with RGBA", |gl, o| gl.read_pixels(0, 0, 1, 1, gl::RGBA, gl::BITMAP, o));
        expect_error(gl, e, "BITMAP with depth", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::BITMAP, o)
        });
        let v = gl::INVALID_VALUE;
        expect_error(gl, v, "width −1", |gl, o| {
            gl.read_pixels(0, 0, -1, 1, gl::RGBA, gl::UNSIGNED_BYTE, o)
        });
        expect_error(gl, v, "height −1", |gl, o| {
            gl.read_pixels(0, 0, 1, -1, gl::RGBA, gl::UNSIGNED_BYTE, o)
        });
        let op = gl::INVALID_OPERATION;
        expect_error(gl, op, "COLOR_INDEX in RGBA mode", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, o)
        });
        for (format, type_) in [
            (gl::RGBA, gl::UNSIGNED_SHORT_5_6_5),
            (gl::BGR, gl::UNSIGNED_BYTE_3_3_2),
            (gl::RGB, gl::UNSIGNED_INT_8_8_8_8),
            (gl::LUMINANCE, gl::UNSIGNED_SHORT_4_4_4_4),
            (gl::DEPTH_COMPONENT, gl::UNSIGNED_INT_8_8_8_8),
            (gl::STENCIL_INDEX, gl::UNSIGNED_SHORT_5_6_5),
        ] {
            expect_error(gl, op, "packed type with the wrong format", |gl, o| {
                gl.read_pixels(0, 0, 1, 1, format, type_, o)
            });
        }
        expect_error(gl, op, "destination too small", |gl, o| {
            gl.read_pixels(0, 0, W, H, gl::RGBA, gl::FLOAT, &mut o[..W as usize * H as usize * 16 - 1])
        });
        gl.read_buffer(gl::NONE);
        expect_error(gl, op, "read buffer NONE", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, gl::RED, gl::UNSIGNED_BYTE, o)
        });
        gl.read_buffer(gl::FRONT);
        // Pack modes addressing more than an address space.
        gl.pixel_storei(gl::PACK_ROW_LENGTH, i32::MAX);
        gl.pixel_storei(gl::PACK_SKIP_ROWS, i32::MAX);
        expect_error(gl, v, "pack modes overflow", |gl, o| {
            gl.read_pixels(0, 0, 1, 2, gl::RGBA, gl::FLOAT, o)
        });
        // The first error wins.
        let mut out = [SENTINEL; 4];
        gl.read_pixels(0, 0, -1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        gl.read_pixels(0, 0, 1, 1, gl::RGBA8, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!((gl.get_error(), gl.get_error()), (gl::INVALID_VALUE, gl::NO_ERROR));
    })
    .unwrap();

    // No depth or stencil buffer.
    let bare = Context::builder(2, 2).build().unwrap();
    bare.with(|gl| {
        let op = gl::INVALID_OPERATION;
        expect_error(gl, op, "no depth buffer", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, o)
        });
        expect_error(gl, op, "no stencil buffer", |gl, o| {
            gl.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, o)
        });
        // Even for an empty rectangle.
        expect_error(gl, op, "no depth buffer, 0×0", |gl, o| {
            gl.read_pixels(0, 0, 0, 0, gl::DEPTH_COMPONENT, gl::FLOAT, o)
        });
    })
    .unwrap();
}

#[test]
fn empty_rectangles_are_not_errors() {
    let ctx = context();
    ctx.with(|gl| {
        let mut none: [u8; 0] = [];
        gl.pixel_storei(gl::PACK_SKIP_ROWS, 100);
        gl.read_pixels(0, 0, 0, 5, gl::RGBA, gl::UNSIGNED_BYTE, &mut none);
        gl.read_pixels(0, 0, 5, 0, gl::DEPTH_COMPONENT, gl::FLOAT, &mut none);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
    })
    .unwrap();
}

fn pack_buffer(gl: &mut Gl, size: usize) -> GLuint {
    let mut name = [0];
    gl.gen_buffers(1, &mut name);
    gl.bind_buffer(gl::PIXEL_PACK_BUFFER, name[0]);
    gl.buffer_data(gl::PIXEL_PACK_BUFFER, size as GLsizeiptr, Some(&vec![SENTINEL; size]), gl::STREAM_READ);
    assert_eq!(gl.get_error(), gl::NO_ERROR);
    name[0]
}

fn buffer_bytes(gl: &mut Gl, size: usize) -> Vec<u8> {
    let mut out = vec![0; size];
    gl.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, size as GLsizeiptr, &mut out);
    assert_eq!(gl.get_error(), gl::NO_ERROR);
    out
}

#[test]
fn pixel_pack_buffers_take_offsets() {
    let ctx = context();
    ctx.with(|gl| {
        two_colours(gl);
        pack_buffer(gl, 32);
        // Through the safe method, and through the raw one with the pointer as offset.
        gl.read_pixels_to_pack_buffer(2, 2, 2, 1, gl::RGBA, gl::UNSIGNED_BYTE, 4);
        unsafe { gl.read_pixels_raw(0, 0, 1, 1, gl::BGRA, gl::UNSIGNED_BYTE, 20 as *mut std::ffi::c_void) };
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        let mut expected = vec![SENTINEL; 32];
        expected[4..8].copy_from_slice(&B);
        expected[8..12].copy_from_slice(&B);
        expected[20..24].copy_from_slice(&[A[2], A[1], A[0], A[3]]);
        assert_eq!(buffer_bytes(gl, 32), expected);

        // Errors leave the store unchanged.
        let op = gl::INVALID_OPERATION;
        let before = buffer_bytes(gl, 32);
        gl.read_pixels_to_pack_buffer(0, 0, 3, 1, gl::RGBA, gl::UNSIGNED_BYTE, 21);
        assert_eq!(gl.get_error(), op, "past the end");
        gl.read_pixels_to_pack_buffer(0, 0, 1, 1, gl::RGBA, gl::FLOAT, 2);
        assert_eq!(gl.get_error(), op, "offset not a multiple of the type size");
        gl.read_pixels_to_pack_buffer(0, 0, 1, 1, gl::RGBA, gl::FLOAT, usize::MAX - 3);
        assert_eq!(gl.get_error(), op, "offset overflows");
        assert_eq!(buffer_bytes(gl, 32), before);
        let mapped = gl.map_buffer(gl::PIXEL_PACK_BUFFER, gl::READ_WRITE);
        assert!(!mapped.is_null());
        gl.read_pixels_to_pack_buffer(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 0);
        assert_eq!(gl.get_error(), op, "mapped");
        assert_eq!(gl.unmap_buffer(gl::PIXEL_PACK_BUFFER), gl::TRUE);
        assert_eq!(buffer_bytes(gl, 32), before);

        // The exact end is fine: 32 − 8 = 24.
        gl.read_pixels_to_pack_buffer(0, 0, 2, 1, gl::RED, gl::FLOAT, 24);
        assert_eq!(gl.get_error(), gl::NO_ERROR);
        assert_eq!(f32s(&buffer_bytes(gl, 32)[24..]), [A[0] as f32 / 255.0; 2]);

        // The safe client-memory method ignores the binding.
        assert_eq!(read(gl, 3, 2, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 4), B);
        // With no pack buffer bound, the pack-buffer method is an error.
        gl.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
        gl.read_pixels_to_pack_buffer(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 0);
        assert_eq!(gl.get_error(), op);
    })
    .unwrap();
}

#[test]
fn the_gl_layer_reads_and_rejects_null() {
    let ctx = context();
    ctx.make_current().unwrap();
    gl::ClearColor(B[0] as f32 / 255.0, B[1] as f32 / 255.0, B[2] as f32 / 255.0, B[3] as f32 / 255.0);
    gl::Clear(gl::COLOR_BUFFER_BIT);
    let mut out = [SENTINEL; 8];
    unsafe { gl::ReadPixels(1, 1, 2, 1, gl::RGBA, gl::UNSIGNED_BYTE, out.as_mut_ptr().cast()) };
    assert_eq!(gl::GetError(), gl::NO_ERROR);
    assert_eq!(out, [B, B].concat()[..]);
    unsafe { gl::ReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, std::ptr::null_mut()) };
    assert_eq!(gl::GetError(), gl::INVALID_VALUE);
    // Nothing to write: a null pointer is fine.
    unsafe { gl::ReadPixels(0, 0, 0, 1, gl::RGBA, gl::UNSIGNED_BYTE, std::ptr::null_mut()) };
    assert_eq!(gl::GetError(), gl::NO_ERROR);
    // Enum errors come before the pointer is looked at.
    unsafe { gl::ReadPixels(0, 0, 1, 1, gl::RGBA, gl::DOUBLE, std::ptr::null_mut()) };
    assert_eq!(gl::GetError(), gl::INVALID_ENUM);
    Context::release_current();
}
