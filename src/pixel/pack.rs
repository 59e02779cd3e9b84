//! Packing: framebuffer (or any bottom-up image) rows into client memory, as
//! `glReadPixels` does (GL 2.1 §4.3.2).
//!
//! Sources are [`Image`]s: `width × height` values, row-major, rows `stride` values
//! apart, bottom row first unless `top_down` — RGBA8 colour (`[r, g, b, a]`, or
//! `[b, g, r, a]` for a `bgra` image: a colour buffer in caller memory), fixed-point
//! depth (`u32` in `0 ..= max`) or 8-bit stencil.
//! A [`Packer`] is built once per command from the decoded format and type; it holds the
//! per-command tables (an 8-bit colour component's conversion to the type, pre-shifted
//! bit fields for packed types), so the per-pixel work is table look-ups and stores. The
//! destination is addressed through a [`PixelLayout`]; one call packs the part of the
//! requested rectangle that lies inside the image, row by row, and leaves every other
//! byte (and, for bitmaps, every other bit) of the destination as it was.
//!
//! RGBA-path groups are assembled from the pixel's `[R, G, B, A, L]`, where the luminance
//! is `L = min(R + G + B, 1)` (GL 2.1 §4.3.2 "Conversion of RGBA values" and "Conversion
//! to L": the sum, clamped to [0, 1]; exact on 8-bit values).
//!
//! The pixel transfer operations (§3.6.5, through §4.3.2 "Pixel Transfer Operations")
//! come resolved as a [`PackTransfer`], chosen once per command: with none, colours take
//! the tables above (RGBA / UNSIGNED_BYTE stays a straight copy), depths and indices
//! their exact conversions. With a colour transfer, each 8-bit component becomes the
//! float its per-command table gives (scale, bias, `MAP_COLOR` lookup, clamp), `L` is the
//! clamped sum of those, and each float is converted by [`Component::from_float`]; a
//! depth transfer scales, biases and clamps `q / max` in single precision; a stencil
//! transfer shifts, offsets and maps each index before the index mask.

use super::convert::{self, Component};
use super::transfer::StencilTransfer;
use super::{BitField, PixelFormat, PixelFormatType, PixelLayout, PixelType};
use crate::pipeline::framebuffer::STENCIL_SHIFT;

/// An image in memory: `width × height` values, row-major, rows `stride` apart, bottom
/// row first unless `top_down`; colours in B, G, R, A order if `bgra`.
#[derive(Debug, Clone, Copy)]
pub struct Image<'a, T> {
    pub pixels: &'a [T],
    pub width: usize,
    pub height: usize,
    pub stride: usize,
    pub top_down: bool,
    pub bgra: bool,
}

impl<'a, T> Image<'a, T> {
    /// `width × height` values, bottom row first, rows `width` apart.
    pub fn packed(pixels: &'a [T], width: usize, height: usize) -> Self {
        Image { pixels, width, height, stride: width, top_down: false, bgra: false }
    }

    /// Where row `y` (from the bottom) starts.
    fn row_start(&self, y: usize) -> usize {
        (if self.top_down { self.height - 1 - y } else { y }) * self.stride
    }
}

/// What a pack reads from.
#[derive(Debug, Clone, Copy)]
pub enum PackSource<'a> {
    /// RGBA8 colour.
    Color(Image<'a, [u8; 4]>),
    /// Fixed-point depth, `0 ..= max` standing for [0, 1], in the low bits of
    /// depth-stencil words (`max` masks them).
    Depth { image: Image<'a, u32>, max: u32 },
    /// Stencil indices, in the top byte of depth-stencil words ([`STENCIL_SHIFT`]).
    Stencil(Image<'a, u32>),
}

/// The pixel transfer of one read, resolved (see the module documentation).
#[derive(Debug, Clone, Default)]
pub enum PackTransfer {
    /// No transfer operation changes anything.
    #[default]
    None,
    /// Per component, the transferred value of each 8-bit framebuffer value.
    Color(Box<[[f32; 256]; 4]>),
    /// `DEPTH_SCALE` and `DEPTH_BIAS`.
    Depth {
        scale: f32,
        bias: f32,
    },
    Stencil(StencilTransfer),
}

/// The non-packed element types, as Rust types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Scalar {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
}

impl Scalar {
    fn of(ty: PixelType) -> Option<Scalar> {
        Some(match ty {
            PixelType::UnsignedByte => Scalar::U8,
            PixelType::Byte => Scalar::I8,
            PixelType::UnsignedShort => Scalar::U16,
            PixelType::Short => Scalar::I16,
            PixelType::UnsignedInt => Scalar::U32,
            PixelType::Int => Scalar::I32,
            PixelType::Float => Scalar::F32,
            PixelType::Bitmap | PixelType::Packed(_) => return None,
        })
    }
}

/// Indices into a pixel's `[R, G, B, A, L]`.
const R: usize = 0;
const G: usize = 1;
const B: usize = 2;
const A: usize = 3;
const L: usize = 4;

/// The components an RGBA-path format writes, in memory order (GL 2.1 §4.3.2 "Placement
/// in Client Memory": only the format's components are written).
fn picks(format: PixelFormat) -> Option<&'static [usize]> {
    Some(match format {
        PixelFormat::Red => &[R],
        PixelFormat::Green => &[G],
        PixelFormat::Blue => &[B],
        PixelFormat::Alpha => &[A],
        PixelFormat::Rgb => &[R, G, B],
        PixelFormat::Rgba => &[R, G, B, A],
        PixelFormat::Bgr => &[B, G, R],
        PixelFormat::Bgra => &[B, G, R, A],
        PixelFormat::Luminance => &[L],
        PixelFormat::LuminanceAlpha => &[L, A],
        PixelFormat::ColorIndex | PixelFormat::StencilIndex | PixelFormat::DepthComponent => {
            return None;
        }
    })
}

/// Per-command conversion tables of the RGBA path (built once per command and boxed, so
/// the variants' different sizes cost nothing).
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
enum ColorTables {
    /// RGBA / UNSIGNED_BYTE: the framebuffer's own bytes.
    Copy,
    U8([u8; 256]),
    I8([i8; 256]),
    U16([u16; 256]),
    I16([i16; 256]),
    U32([u32; 256]),
    I32([i32; 256]),
    F32([f32; 256]),
    /// A packed type of `bytes` bytes: for each component (memory order), its 8-bit
    /// value converted to the field and shifted into place (unused fields are zero).
    Packed {
        bytes: usize,
        fields: [[u32; 256]; 4],
    },
}

/// How transferred (float) colour components are written.
#[derive(Debug, Clone, Copy)]
enum FloatConv {
    Scalar(Scalar),
    Packed { bytes: usize, fields: [BitField; 4] },
}

#[derive(Debug, Clone)]
enum Kind {
    Color { picks: &'static [usize], tables: Box<ColorTables>, floats: FloatConv },
    Depth(Scalar),
    Index(Scalar),
    IndexBits,
}

/// Packs one command's rows: decoded once, used for every row.
#[derive(Debug, Clone)]
pub struct Packer {
    kind: Kind,
}

fn luminance(p: [u8; 4]) -> u8 {
    (p[0] as u16 + p[1] as u16 + p[2] as u16).min(255) as u8
}

impl Packer {
    /// The packer of a (checked) format and type; `None` for combinations nothing packs.
    pub fn new(ft: PixelFormatType) -> Option<Packer> {
        let kind = match ft.format {
            PixelFormat::DepthComponent => Kind::Depth(Scalar::of(ft.ty)?),
            PixelFormat::StencilIndex | PixelFormat::ColorIndex => match ft.ty {
                PixelType::Bitmap => Kind::IndexBits,
                ty => Kind::Index(Scalar::of(ty)?),
            },
            format => {
                let picks = picks(format)?;
                let tables = match ft.ty {
                    PixelType::UnsignedByte if format == PixelFormat::Rgba => ColorTables::Copy,
                    PixelType::UnsignedByte => ColorTables::U8(convert::unorm8_table()),
                    PixelType::Byte => ColorTables::I8(convert::unorm8_table()),
                    PixelType::UnsignedShort => ColorTables::U16(convert::unorm8_table()),
                    PixelType::Short => ColorTables::I16(convert::unorm8_table()),
                    PixelType::UnsignedInt => ColorTables::U32(convert::unorm8_table()),
                    PixelType::Int => ColorTables::I32(convert::unorm8_table()),
                    PixelType::Float => ColorTables::F32(convert::unorm8_table()),
                    PixelType::Bitmap => return None,
                    PixelType::Packed(p) => {
                        if !p.matches(format) {
                            return None;
                        }
                        let mut fields = [[0u32; 256]; 4];
                        for (table, field) in fields.iter_mut().zip(p.fields()) {
                            if field.width == 0 {
                                continue;
                            }
                            for (v, slot) in table.iter_mut().enumerate() {
                                let value = convert::unorm_to_unsigned(v as u32, 255, field.width) as u32;
                                *slot = value << field.shift;
                            }
                        }
                        ColorTables::Packed { bytes: p.bytes(), fields }
                    }
                };
                let floats = match ft.ty {
                    PixelType::Packed(p) => FloatConv::Packed { bytes: p.bytes(), fields: p.fields() },
                    ty => FloatConv::Scalar(Scalar::of(ty)?),
                };
                Kind::Color { picks, tables: Box::new(tables), floats }
            }
        };
        Some(Packer { kind })
    }

    /// Packs the part of the `layout.width × layout.height` rectangle with lower left
    /// corner `(x, y)` that lies inside `source` into `dst`, which is at least
    /// `layout.extent()` bytes. Bytes of `dst` the intersection does not cover are left
    /// untouched. A source that does not suit the packer writes nothing. `transfer`
    /// applies when it suits the source (a colour transfer to colours, …).
    pub fn pack_rect(
        &self,
        source: PackSource<'_>,
        transfer: &PackTransfer,
        layout: &PixelLayout,
        x: i64,
        y: i64,
        dst: &mut [u8],
    ) {
        let (width, height) = match source {
            PackSource::Color(im) => (im.width, im.height),
            PackSource::Depth { image, .. } => (image.width, image.height),
            PackSource::Stencil(im) => (im.width, im.height),
        };
        // The intersection of [x, x + w) × [y, y + h) with the image (i64: no overflow
        // for GLint corners and GLsizei sizes).
        let x0 = x.max(0);
        let x1 = (x + layout.width as i64).min(width as i64);
        let y0 = y.max(0);
        let y1 = (y + layout.height as i64).min(height as i64);
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let i0 = (x0 - x) as usize;
        let count = (x1 - x0) as usize;
        for sy in y0..y1 {
            let j = (sy - y) as usize;
            let start = match source {
                PackSource::Color(im) => im.row_start(sy as usize),
                PackSource::Depth { image, .. } => image.row_start(sy as usize),
                PackSource::Stencil(im) => im.row_start(sy as usize),
            } + x0 as usize;
            let range = start..start + count;
            match (&self.kind, source) {
                (Kind::IndexBits, PackSource::Stencil(im)) => {
                    let Some(src) = im.pixels.get(range) else {
                        continue;
                    };
                    pack_bits(src, transfer, layout, i0, j, dst);
                }
                (kind, source) => {
                    let off = layout.offset(i0, j);
                    let Some(out) = dst.get_mut(off..off + count * layout.group_bytes) else {
                        continue;
                    };
                    if !pack_row(kind, source, transfer, range, out) {
                        return;
                    }
                    if layout.swap_bytes {
                        swap_elements(out, layout.element_bytes);
                    }
                }
            }
        }
    }
}

/// Packs one row segment; `false` if the source does not suit the packer.
fn pack_row(
    kind: &Kind,
    source: PackSource<'_>,
    transfer: &PackTransfer,
    range: std::ops::Range<usize>,
    out: &mut [u8],
) -> bool {
    match (kind, source) {
        (Kind::Color { picks, tables, floats }, PackSource::Color(im)) => {
            let pack = |src: &[[u8; 4]], out: &mut [u8]| match transfer {
                PackTransfer::Color(table) => pack_transferred_color(picks, *floats, table, src, out),
                _ => pack_color(picks, tables, src, out),
            };
            if let Some(src) = im.pixels.get(range) {
                if im.bgra {
                    // Into R, G, B, A order a piece at a time, on the stack.
                    const PIECE: usize = 64;
                    let group = out.len() / src.len().max(1);
                    for (src, out) in src.chunks(PIECE).zip(out.chunks_mut(PIECE * group)) {
                        let mut rgba = [[0u8; 4]; PIECE];
                        for (d, s) in rgba.iter_mut().zip(src) {
                            *d = [s[2], s[1], s[0], s[3]];
                        }
                        pack(&rgba[..src.len()], out);
                    }
                } else {
                    pack(src, out);
                }
            }
        }
        (Kind::Depth(scalar), PackSource::Depth { image, max }) => {
            if let Some(src) = image.pixels.get(range) {
                let row = match *transfer {
                    PackTransfer::Depth { scale, bias } => ScalarRow::ScaledDepth(src, max, scale, bias),
                    _ => ScalarRow::Depth(src, max),
                };
                dispatch(*scalar, row, out);
            }
        }
        (Kind::Index(scalar), PackSource::Stencil(im)) => {
            if let Some(src) = im.pixels.get(range) {
                let row = match transfer {
                    PackTransfer::Stencil(t) => ScalarRow::MappedIndex(src, t),
                    _ => ScalarRow::Index(src),
                };
                dispatch(*scalar, row, out);
            }
        }
        _ => {
            debug_assert!(false, "packer and source disagree");
            return false;
        }
    }
    true
}

/// `GL_BITMAP`: each index masked to 1 bit (GL 2.1 §4.3.2, "Index masks": 1) and set
/// into its bit, the byte's other bits kept.
fn pack_bits(
    src: &[u32],
    transfer: &PackTransfer,
    layout: &PixelLayout,
    i0: usize,
    j: usize,
    dst: &mut [u8],
) {
    for (k, &word) in src.iter().enumerate() {
        let (byte, mask) = layout.bit(i0 + k, j);
        let index = stencil_of(word) as i64;
        let index = match transfer {
            PackTransfer::Stencil(t) => t.apply(index),
            _ => index,
        };
        if let Some(b) = dst.get_mut(byte) {
            if index & 1 != 0 {
                *b |= mask;
            } else {
                *b &= !mask;
            }
        }
    }
}

/// `SWAP_BYTES` (GL 2.1 §3.6.4, table 3.7): each element's bytes reversed.
pub fn swap_elements(bytes: &mut [u8], element_bytes: usize) {
    if element_bytes > 1 {
        for element in bytes.chunks_exact_mut(element_bytes) {
            element.reverse();
        }
    }
}

fn pack_color(picks: &[usize], tables: &ColorTables, src: &[[u8; 4]], out: &mut [u8]) {
    fn typed<T: Component>(picks: &[usize], table: &[T; 256], src: &[[u8; 4]], out: &mut [u8]) {
        let group = picks.len() * T::BYTES;
        for (&p, dst) in src.iter().zip(out.chunks_exact_mut(group)) {
            let values = [p[0], p[1], p[2], p[3], luminance(p)];
            for (&pick, element) in picks.iter().zip(dst.chunks_exact_mut(T::BYTES)) {
                table[values[pick] as usize].put(element);
            }
        }
    }
    match tables {
        ColorTables::Copy => {
            let bytes: &[u8] = bytemuck::cast_slice(src);
            if let Some(out) = out.get_mut(..bytes.len()) {
                out.copy_from_slice(bytes);
            }
        }
        ColorTables::U8(t) => typed(picks, t, src, out),
        ColorTables::I8(t) => typed(picks, t, src, out),
        ColorTables::U16(t) => typed(picks, t, src, out),
        ColorTables::I16(t) => typed(picks, t, src, out),
        ColorTables::U32(t) => typed(picks, t, src, out),
        ColorTables::I32(t) => typed(picks, t, src, out),
        ColorTables::F32(t) => typed(picks, t, src, out),
        ColorTables::Packed { bytes, fields } => {
            for (&p, dst) in src.iter().zip(out.chunks_exact_mut(*bytes)) {
                let values = [p[0], p[1], p[2], p[3], luminance(p)];
                let mut packed = 0u32;
                for (&pick, table) in picks.iter().zip(fields) {
                    packed |= table[values[pick] as usize];
                }
                match *bytes {
                    1 => (packed as u8).put(dst),
                    2 => (packed as u16).put(dst),
                    _ => packed.put(dst),
                }
            }
        }
    }
}

/// Colours through a transfer: each component from its table, then converted as a float.
fn pack_transferred_color(
    picks: &[usize],
    floats: FloatConv,
    table: &[[f32; 256]; 4],
    src: &[[u8; 4]],
    out: &mut [u8],
) {
    #[inline]
    fn values(table: &[[f32; 256]; 4], p: [u8; 4]) -> [f32; 5] {
        let [r, g, b, a] = std::array::from_fn(|k| table[k][p[k] as usize]);
        [r, g, b, a, (r + g + b).min(1.0)]
    }
    fn typed<T: Component>(picks: &[usize], table: &[[f32; 256]; 4], src: &[[u8; 4]], out: &mut [u8]) {
        let group = picks.len() * T::BYTES;
        for (&p, dst) in src.iter().zip(out.chunks_exact_mut(group)) {
            let v = values(table, p);
            for (&pick, element) in picks.iter().zip(dst.chunks_exact_mut(T::BYTES)) {
                T::from_float(v[pick]).put(element);
            }
        }
    }
    match floats {
        FloatConv::Scalar(Scalar::U8) => typed::<u8>(picks, table, src, out),
        FloatConv::Scalar(Scalar::I8) => typed::<i8>(picks, table, src, out),
        FloatConv::Scalar(Scalar::U16) => typed::<u16>(picks, table, src, out),
        FloatConv::Scalar(Scalar::I16) => typed::<i16>(picks, table, src, out),
        FloatConv::Scalar(Scalar::U32) => typed::<u32>(picks, table, src, out),
        FloatConv::Scalar(Scalar::I32) => typed::<i32>(picks, table, src, out),
        FloatConv::Scalar(Scalar::F32) => typed::<f32>(picks, table, src, out),
        FloatConv::Packed { bytes, fields } => {
            for (&p, dst) in src.iter().zip(out.chunks_exact_mut(bytes)) {
                let v = values(table, p);
                let mut packed = 0u32;
                for (&pick, field) in picks.iter().zip(&fields) {
                    if field.width > 0 {
                        packed |= (convert::float_to_unsigned(v[pick], field.width) as u32) << field.shift;
                    }
                }
                match bytes {
                    1 => (packed as u8).put(dst),
                    2 => (packed as u16).put(dst),
                    _ => packed.put(dst),
                }
            }
        }
    }
}

/// A row of single-component source values.
#[derive(Clone, Copy)]
enum ScalarRow<'a> {
    Depth(&'a [u32], u32),
    /// Depths scaled and biased (then clamped) in single precision.
    ScaledDepth(&'a [u32], u32, f32, f32),
    /// Depth-stencil words, their stencil index.
    Index(&'a [u32]),
    MappedIndex(&'a [u32], &'a StencilTransfer),
}

/// The stencil index of a depth-stencil word.
#[inline]
fn stencil_of(word: u32) -> u8 {
    (word >> STENCIL_SHIFT) as u8
}

fn dispatch(scalar: Scalar, row: ScalarRow<'_>, out: &mut [u8]) {
    fn typed<T: Component>(row: ScalarRow<'_>, out: &mut [u8]) {
        match row {
            ScalarRow::Depth(src, max) => {
                for (&q, dst) in src.iter().zip(out.chunks_exact_mut(T::BYTES)) {
                    T::from_unorm(q & max, max).put(dst);
                }
            }
            ScalarRow::ScaledDepth(src, max, scale, bias) => {
                for (&q, dst) in src.iter().zip(out.chunks_exact_mut(T::BYTES)) {
                    let d = convert::unorm_to_float(q & max, max) * scale + bias;
                    T::from_float(d.clamp(0.0, 1.0)).put(dst);
                }
            }
            ScalarRow::Index(src) => {
                for (&w, dst) in src.iter().zip(out.chunks_exact_mut(T::BYTES)) {
                    T::from_index(stencil_of(w) as i64).put(dst);
                }
            }
            ScalarRow::MappedIndex(src, t) => {
                for (&w, dst) in src.iter().zip(out.chunks_exact_mut(T::BYTES)) {
                    T::from_index(t.apply(stencil_of(w) as i64)).put(dst);
                }
            }
        }
    }
    match scalar {
        Scalar::U8 => typed::<u8>(row, out),
        Scalar::I8 => typed::<i8>(row, out),
        Scalar::U16 => typed::<u16>(row, out),
        Scalar::I16 => typed::<i16>(row, out),
        Scalar::U32 => typed::<u32>(row, out),
        Scalar::I32 => typed::<i32>(row, out),
        Scalar::F32 => typed::<f32>(row, out),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pixel::PackedType;
    use crate::state::PixelStoreModes;

    fn packer(format: PixelFormat, ty: PixelType) -> (Packer, PixelFormatType) {
        let ft = PixelFormatType::new(format, ty).unwrap();
        (Packer::new(ft).unwrap(), ft)
    }

    #[test]
    fn packs_a_clipped_rectangle_and_leaves_the_rest() {
        // A 2×2 image; read a 3×3 rectangle from (-1, 0): column 0 and row 2 are outside.
        let pixels = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]];
        let image = Image::packed(&pixels, 2, 2);
        let (p, ft) = packer(PixelFormat::Red, PixelType::UnsignedByte);
        let modes = PixelStoreModes { alignment: 1, ..Default::default() };
        let layout = PixelLayout::new(ft, 3, 3, &modes).unwrap();
        let mut dst = [0xEE; 9];
        p.pack_rect(PackSource::Color(image), &PackTransfer::None, &layout, -1, 0, &mut dst);
        assert_eq!(dst, [0xEE, 1, 5, 0xEE, 9, 13, 0xEE, 0xEE, 0xEE]);
    }

    #[test]
    fn packed_types_place_fields() {
        let pixels = [[0xFF, 0x80, 0x00, 0x40]];
        let image = Image::packed(&pixels, 1, 1);
        let modes = PixelStoreModes::default();
        let cases: [(PixelFormat, PackedType, u32); 4] = [
            (PixelFormat::Bgra, PackedType::UnsignedInt8888Rev, 0x40FF_8000),
            (PixelFormat::Rgba, PackedType::UnsignedInt8888, 0xFF80_0040),
            (PixelFormat::Rgb, PackedType::UnsignedShort565, 0xF800 | (32 << 5)),
            (PixelFormat::Rgba, PackedType::UnsignedShort1555Rev, 31 | (16 << 5)),
        ];
        for (format, packed, expected) in cases {
            let (p, ft) = packer(format, PixelType::Packed(packed));
            let layout = PixelLayout::new(ft, 1, 1, &modes).unwrap();
            let mut dst = [0u8; 4];
            p.pack_rect(PackSource::Color(image), &PackTransfer::None, &layout, 0, 0, &mut dst);
            let got = match packed.bytes() {
                2 => u16::from_ne_bytes([dst[0], dst[1]]) as u32,
                _ => u32::from_ne_bytes(dst),
            };
            assert_eq!(got, expected, "{packed:?}");
        }
    }

    #[test]
    fn bitmaps_set_only_their_bits() {
        // Depth-stencil words: the depth bits are no part of the index.
        let stencil = [1u32, 0, 3, 2].map(|s| s << STENCIL_SHIFT | 0xFF_FFFF);
        let image = Image::packed(&stencil, 4, 1);
        let (p, ft) = packer(PixelFormat::StencilIndex, PixelType::Bitmap);
        let modes = PixelStoreModes { skip_pixels: 2, ..Default::default() };
        let layout = PixelLayout::new(ft, 4, 1, &modes).unwrap();
        let mut dst = [0b0101_0101u8];
        p.pack_rect(PackSource::Stencil(image), &PackTransfer::None, &layout, 0, 0, &mut dst);
        // Bits 2..6 (MSB first) become 1, 0, 1, 0; bits 0, 1, 6, 7 keep 0, 1, 0, 1.
        assert_eq!(dst, [0b0110_1001]);
    }
}
