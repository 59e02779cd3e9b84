//! The per-fragment operations (GL 2.1 §4.1), in the spec's order, after the pixel
//! ownership and scissor tests (which the rasterizers' bounds already honour):
//!
//! 1. alpha test (§4.1.4) — the fragment's alpha and the reference, both in the colour
//!    buffer's 8-bit fixed point ("for purposes of the alpha test, the fragment's alpha
//!    value is also rounded to the nearest integer"), as llvmpipe compares them;
//! 2. stencil test (§4.1.5, two-sided as GL 2.0): `(ref & mask) func (stored & mask)`
//!    with the face the fragment's `front_facing` selects, the reference clamped to
//!    [0, 255]; the fail / depth-fail / depth-pass operation updates the stored value
//!    through the face's write mask;
//! 3. depth test (§4.1.6): the fragment's window z quantized to the depth buffer's fixed
//!    point ([`DepthStencilRows::quantize`]), compared with the stored value, written when
//!    the test passes and `glDepthMask` allows;
//! 4. blending (§4.1.8) or, when `GL_COLOR_LOGIC_OP` is on, the logic op (§4.1.10),
//!    which replaces it; dithering (§4.1.9) is the identity, as the spec permits (and as
//!    llvmpipe does);
//!
//! then the framebuffer write through the colour mask (in `fragment`).
//!
//! A missing buffer makes its test pass and its writes vanish (§4.1.5, §4.1.6: "as if
//! the test always passes"); a disabled test neither tests nor writes. [`FragmentOps`]
//! is resolved once per draw by the API layer (enables, buffer presence, masks, the
//! constant colour in 8-bit steps): nothing here decodes a `GLenum` or allocates.
//!
//! Blending arithmetic: source (the fragment colour after conversion to 8 bits),
//! destination and constant colour are the 8-bit values v as floats v / 255; the result
//! is clamped to [0, 1] and converted back by round-to-nearest. In exact arithmetic a
//! sum of two products of such values never lands on a rounding tie (2·Σ aᵢbᵢ = 255·odd
//! has no solution), so f32 rounding cannot flip a result. llvmpipe rounds each product
//! to 8 bits before adding, so it may differ by one step.

use super::fragment::to_unorm8;
use super::framebuffer::{DepthStencilRows, Rgba8, STENCIL_SHIFT};
use crate::state::fragment::{BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilOp};

/// The alpha test of one draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AlphaTest {
    pub func: CompareFunc,
    /// The reference in 8-bit fixed point.
    pub reference: u8,
}

/// The stencil function, operations and masks of one face, for an 8-bit buffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StencilFaceOps {
    pub func: CompareFunc,
    /// Clamped to [0, 255].
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub depth_pass: StencilOp,
}

impl StencilFaceOps {
    /// Whether `(ref & mask) func (stored & mask)`.
    #[inline]
    pub fn passes(&self, stored: u8) -> bool {
        self.func.passes(self.reference & self.value_mask, stored & self.value_mask)
    }

    /// The stored value after `op`, through the write mask.
    #[inline]
    pub fn update(&self, stored: u8, op: StencilOp) -> u8 {
        let new = match op {
            StencilOp::Keep => return stored,
            StencilOp::Zero => 0,
            StencilOp::Replace => self.reference,
            StencilOp::Incr => stored.saturating_add(1),
            StencilOp::Decr => stored.saturating_sub(1),
            StencilOp::Invert => !stored,
            StencilOp::IncrWrap => stored.wrapping_add(1),
            StencilOp::DecrWrap => stored.wrapping_sub(1),
        };
        (stored & !self.write_mask) | (new & self.write_mask)
    }
}

/// The depth test of one draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DepthTest {
    pub func: CompareFunc,
    /// `glDepthMask`.
    pub write: bool,
}

/// Blending of one draw (GL 2.1 §4.1.8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blend {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub equation_rgb: BlendEquation,
    pub equation_alpha: BlendEquation,
    /// The constant colour as 8-bit steps v / 255 (llvmpipe blends with it so).
    pub constant: [f32; 4],
}

/// What becomes of the fragment colour before the masked write.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ColorOp {
    /// Written as it is (no blending, or blending that is the identity; logic op COPY).
    Replace,
    Blend(Blend),
    Logic(LogicOp),
}

/// The per-fragment operations of one draw; `None` = the test is off (or its buffer is
/// missing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FragmentOps {
    pub alpha: Option<AlphaTest>,
    /// `[front, back]`.
    pub stencil: Option<[StencilFaceOps; 2]>,
    pub depth: Option<DepthTest>,
    pub color: ColorOp,
}

impl Default for FragmentOps {
    /// Every test off, colour replaced: the initial state's behaviour.
    fn default() -> Self {
        FragmentOps { alpha: None, stencil: None, depth: None, color: ColorOp::Replace }
    }
}

impl FragmentOps {
    /// Whether a draw can change the depth or stencil buffer.
    pub fn writes_depth_or_stencil(&self) -> bool {
        self.stencil.is_some() || self.depth.is_some_and(|d| d.write)
    }

    /// The alpha test on the fragment's 8-bit alpha.
    #[inline]
    pub fn alpha_passes(&self, alpha: u8) -> bool {
        self.alpha.is_none_or(|a| a.func.passes(alpha, a.reference))
    }

    /// The stencil and depth tests of the fragment at `index` with window depth `z`,
    /// updating the depth-stencil word as the spec says; whether the fragment survives.
    #[inline]
    pub fn stencil_depth_pass(
        &self,
        buffer: Option<&mut DepthStencilRows>,
        index: usize,
        z: f32,
        front_facing: bool,
    ) -> bool {
        let Some(buffer) = buffer else { return true };
        let max = buffer.max;
        let word = buffer.words[index];
        let stencil = match &self.stencil {
            Some(faces) if buffer.has_stencil => {
                let face = &faces[if front_facing { 0 } else { 1 }];
                let stored = (word >> STENCIL_SHIFT) as u8;
                if !face.passes(stored) {
                    let kept = word & !(0xFF << STENCIL_SHIFT);
                    buffer.words[index] = kept | (face.update(stored, face.fail) as u32) << STENCIL_SHIFT;
                    return false;
                }
                Some((face, stored))
            }
            _ => None,
        };
        let mut new = word;
        let depth_passes = match &self.depth {
            Some(test) if max != 0 => {
                let z = buffer.quantize(z as f64);
                let passes = test.func.passes(z, word & max);
                if passes && test.write {
                    new = (new & !max) | z;
                }
                passes
            }
            _ => true,
        };
        if let Some((face, stored)) = stencil {
            let op = if depth_passes { face.depth_pass } else { face.depth_fail };
            new = (new & !(0xFF << STENCIL_SHIFT)) | (face.update(stored, op) as u32) << STENCIL_SHIFT;
        }
        buffer.words[index] = new;
        depth_passes
    }
}

impl ColorOp {
    /// The colour to write over `dst`.
    #[inline]
    pub fn apply(&self, src: Rgba8, dst: Rgba8) -> Rgba8 {
        match self {
            ColorOp::Replace => src,
            ColorOp::Blend(b) => b.apply(src, dst),
            ColorOp::Logic(op) => op.apply(u32::from_ne_bytes(src), u32::from_ne_bytes(dst)).to_ne_bytes(),
        }
    }
}

/// Component `i` (0..3 colour, 3 alpha) of a blend factor (GL 2.1 table 4.2).
#[inline]
fn factor(f: BlendFactor, i: usize, s: &[f32; 4], d: &[f32; 4], c: &[f32; 4]) -> f32 {
    match f {
        BlendFactor::Zero => 0.0,
        BlendFactor::One => 1.0,
        BlendFactor::SrcColor => s[i],
        BlendFactor::OneMinusSrcColor => 1.0 - s[i],
        BlendFactor::DstColor => d[i],
        BlendFactor::OneMinusDstColor => 1.0 - d[i],
        BlendFactor::SrcAlpha => s[3],
        BlendFactor::OneMinusSrcAlpha => 1.0 - s[3],
        BlendFactor::DstAlpha => d[3],
        BlendFactor::OneMinusDstAlpha => 1.0 - d[3],
        BlendFactor::ConstantColor => c[i],
        BlendFactor::OneMinusConstantColor => 1.0 - c[i],
        BlendFactor::ConstantAlpha => c[3],
        BlendFactor::OneMinusConstantAlpha => 1.0 - c[3],
        BlendFactor::SrcAlphaSaturate if i == 3 => 1.0,
        BlendFactor::SrcAlphaSaturate => s[3].min(1.0 - d[3]),
    }
}

/// The blend equation on source s with factor fs and destination d with factor fd
/// (GL 2.1 §4.1.8, table 4.1; MIN and MAX ignore the factors).
#[inline]
fn equation(e: BlendEquation, s: f32, fs: f32, d: f32, fd: f32) -> f32 {
    match e {
        BlendEquation::Add => s * fs + d * fd,
        BlendEquation::Subtract => s * fs - d * fd,
        BlendEquation::ReverseSubtract => d * fd - s * fs,
        BlendEquation::Min => s.min(d),
        BlendEquation::Max => s.max(d),
    }
}

impl Blend {
    /// `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)` with `GL_FUNC_ADD`: the
    /// source over the destination by its alpha, the most common blend.
    pub fn source_alpha_over() -> Blend {
        Blend {
            src_rgb: BlendFactor::SrcAlpha,
            dst_rgb: BlendFactor::OneMinusSrcAlpha,
            src_alpha: BlendFactor::SrcAlpha,
            dst_alpha: BlendFactor::OneMinusSrcAlpha,
            equation_rgb: BlendEquation::Add,
            equation_alpha: BlendEquation::Add,
            constant: [0.0; 4],
        }
    }

    /// `glBlendFunc(GL_ONE, GL_ONE)` with `GL_FUNC_ADD`: additive blending.
    pub fn additive() -> Blend {
        Blend {
            src_rgb: BlendFactor::One,
            dst_rgb: BlendFactor::One,
            src_alpha: BlendFactor::One,
            dst_alpha: BlendFactor::One,
            ..Blend::source_alpha_over()
        }
    }

    /// Whether blending with these factors and equations leaves the source as it is.
    pub fn is_identity(&self) -> bool {
        let passes_source = |e: BlendEquation, s: BlendFactor, d: BlendFactor| {
            e == BlendEquation::Add && s == BlendFactor::One && d == BlendFactor::Zero
        };
        passes_source(self.equation_rgb, self.src_rgb, self.dst_rgb)
            && passes_source(self.equation_alpha, self.src_alpha, self.dst_alpha)
    }

    #[inline]
    pub fn apply(&self, src: Rgba8, dst: Rgba8) -> Rgba8 {
        let s = src.map(|v| v as f32 / 255.0);
        let d = dst.map(|v| v as f32 / 255.0);
        let c = &self.constant;
        let mut out = [0u8; 4];
        for i in 0..3 {
            let fs = factor(self.src_rgb, i, &s, &d, c);
            let fd = factor(self.dst_rgb, i, &s, &d, c);
            out[i] = to_unorm8(equation(self.equation_rgb, s[i], fs, d[i], fd));
        }
        let fs = factor(self.src_alpha, 3, &s, &d, c);
        let fd = factor(self.dst_alpha, 3, &s, &d, c);
        out[3] = to_unorm8(equation(self.equation_alpha, s[3], fs, d[3], fd));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use BlendFactor::*;

    fn face(func: CompareFunc, reference: u8, value_mask: u8) -> StencilFaceOps {
        StencilFaceOps {
            func,
            reference,
            value_mask,
            write_mask: 0xFF,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            depth_pass: StencilOp::Keep,
        }
    }

    #[test]
    fn alpha_test_compares_in_8_bits() {
        let mut ops = FragmentOps::default();
        assert!(ops.alpha_passes(0));
        ops.alpha = Some(AlphaTest { func: CompareFunc::Greater, reference: 128 });
        assert!(ops.alpha_passes(129) && !ops.alpha_passes(128));
        for (func, expected) in [
            (CompareFunc::Never, [false; 3]),
            (CompareFunc::Less, [true, false, false]),
            (CompareFunc::Equal, [false, true, false]),
            (CompareFunc::Lequal, [true, true, false]),
            (CompareFunc::Greater, [false, false, true]),
            (CompareFunc::NotEqual, [true, false, true]),
            (CompareFunc::Gequal, [false, true, true]),
            (CompareFunc::Always, [true; 3]),
        ] {
            ops.alpha = Some(AlphaTest { func, reference: 100 });
            assert_eq!([99, 100, 101].map(|a| ops.alpha_passes(a)), expected, "{func:?}");
        }
    }

    #[test]
    fn stencil_compares_masked_reference_with_masked_value() {
        // LESS: (ref & mask) < (stored & mask).
        let f = face(CompareFunc::Less, 0x12, 0x0F);
        assert!(f.passes(0x03)); // 2 < 3
        assert!(!f.passes(0xF2)); // 2 < 2 fails: the high bits are masked off
        let f = face(CompareFunc::Equal, 0xF5, 0xF0);
        assert!(f.passes(0xF0) && !f.passes(0xE5));
    }

    #[test]
    fn stencil_ops_follow_table_4_1_through_the_write_mask() {
        let mut f = face(CompareFunc::Always, 0x5A, 0xFF);
        let cases = [
            (StencilOp::Keep, 0x10, 0x10),
            (StencilOp::Zero, 0x10, 0x00),
            (StencilOp::Replace, 0x10, 0x5A),
            (StencilOp::Incr, 0x10, 0x11),
            (StencilOp::Incr, 0xFF, 0xFF),
            (StencilOp::Decr, 0x10, 0x0F),
            (StencilOp::Decr, 0x00, 0x00),
            (StencilOp::Invert, 0x0F, 0xF0),
            (StencilOp::IncrWrap, 0xFF, 0x00),
            (StencilOp::DecrWrap, 0x00, 0xFF),
        ];
        for (op, stored, expected) in cases {
            assert_eq!(f.update(stored, op), expected, "{op:?} on {stored:#x}");
        }
        f.write_mask = 0x0F;
        assert_eq!(f.update(0xAA, StencilOp::Invert), 0xA5);
        assert_eq!(f.update(0x33, StencilOp::Replace), 0x3A);
        assert_eq!(f.update(0xFF, StencilOp::IncrWrap), 0xF0);
    }

    use crate::pipeline::framebuffer::DepthStencil;

    /// Four words of a 16-bit depth buffer holding `value`, with stencil values
    /// `stencil` in their top bytes when given.
    fn depth_buffer(value: u32, stencil: Option<[u8; 4]>) -> DepthStencil {
        let words = (0..4).map(|i| value | stencil.map_or(0, |s| (s[i] as u32) << STENCIL_SHIFT)).collect();
        DepthStencil { depth_bits: 16, has_stencil: stencil.is_some(), words }
    }

    #[test]
    fn depth_test_writes_only_when_it_passes_and_the_mask_allows() {
        let mut ops = FragmentOps {
            depth: Some(DepthTest { func: CompareFunc::Less, write: true }),
            ..Default::default()
        };
        let mut d = depth_buffer(0x8000, None);
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 1, 0.25, true));
        assert_eq!(d.words[1], d.quantize(0.25));
        assert!(!ops.stencil_depth_pass(Some(&mut d.rows()), 1, 0.75, true));
        assert_eq!(d.words[1], d.quantize(0.25));
        ops.depth = Some(DepthTest { func: CompareFunc::Always, write: false });
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 1, 0.75, true));
        assert_eq!(d.words[1], d.quantize(0.25));
        // No depth buffer: the test passes.
        ops.depth = Some(DepthTest { func: CompareFunc::Never, write: true });
        assert!(ops.stencil_depth_pass(None, 1, 0.75, true));
        let mut stencil_only = DepthStencil { depth_bits: 0, has_stencil: true, words: vec![7 << 24; 4] };
        assert!(ops.stencil_depth_pass(Some(&mut stencil_only.rows()), 1, 0.75, true));
        assert_eq!(stencil_only.words[1], 7 << 24);
        // Equal compares in fixed point: two depths in one step are equal.
        ops.depth = Some(DepthTest { func: CompareFunc::Equal, write: true });
        let q = d.quantize(0.5);
        d.words[2] = q;
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 2, 0.5 + 1.0 / 200_000.0, true));
        // Depth writes keep the stencil byte; the stencil byte is no part of the depth.
        let mut d = depth_buffer(0x8000, Some([0xA5; 4]));
        ops.depth = Some(DepthTest { func: CompareFunc::Less, write: true });
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 0, 0.25, true));
        assert_eq!((d.depth(0), d.stencil(0)), (d.quantize(0.25), 0xA5));
        assert!(!ops.stencil_depth_pass(Some(&mut d.rows()), 0, 0.3, true));
    }

    #[test]
    fn stencil_ops_follow_the_tests_and_the_face() {
        let mut front = face(CompareFunc::Equal, 1, 0xFF);
        front.fail = StencilOp::Replace; // → 1
        front.depth_fail = StencilOp::Invert;
        front.depth_pass = StencilOp::IncrWrap;
        let mut back = front;
        back.func = CompareFunc::NotEqual;
        let ops = FragmentOps {
            stencil: Some([front, back]),
            depth: Some(DepthTest { func: CompareFunc::Less, write: true }),
            ..Default::default()
        };
        let mut d = depth_buffer(0x8000, Some([0, 1, 1, 5]));
        // Stencil fails: the fail op; depth untouched.
        assert!(!ops.stencil_depth_pass(Some(&mut d.rows()), 0, 0.1, true));
        assert_eq!((d.stencil(0), d.depth(0)), (1, 0x8000));
        // Stencil passes, depth fails.
        assert!(!ops.stencil_depth_pass(Some(&mut d.rows()), 1, 0.9, true));
        assert_eq!((d.stencil(1), d.depth(1)), (0xFE, 0x8000));
        // Both pass: depth written too.
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 2, 0.1, true));
        assert_eq!((d.stencil(2), d.depth(2)), (2, d.quantize(0.1)));
        // A back face uses the back function: 1 != 5 passes.
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 3, 0.1, false));
        assert_eq!(d.stencil(3), 6);
        // No depth test: the depth-pass op, whatever the depth.
        let ops = FragmentOps { depth: None, ..ops };
        d.words[1] = 0x8000 | 1 << STENCIL_SHIFT;
        assert!(ops.stencil_depth_pass(Some(&mut d.rows()), 1, 0.9, true));
        assert_eq!((d.stencil(1), d.depth(1)), (2, 0x8000));
    }

    fn blend(src: BlendFactor, dst: BlendFactor, equation: BlendEquation) -> Blend {
        Blend {
            src_rgb: src,
            dst_rgb: dst,
            src_alpha: src,
            dst_alpha: dst,
            equation_rgb: equation,
            equation_alpha: equation,
            constant: [0.2, 0.4, 0.6, 0.8],
        }
    }

    #[test]
    fn blend_factors_follow_table_4_2() {
        let (s, d) = ([255, 102, 51, 153], [51, 204, 255, 102]);
        let add = |src, dst| blend(src, dst, BlendEquation::Add).apply(s, d);
        assert_eq!(add(One, Zero), s);
        assert_eq!(add(Zero, One), d);
        assert_eq!(add(One, One), [255, 255, 255, 255]);
        // 0.6 · s + 0.4 · d per channel (source alpha 153 = 0.6).
        assert_eq!(add(SrcAlpha, OneMinusSrcAlpha), [173, 143, 133, 133]);
        assert_eq!(add(SrcColor, Zero), [255, 41, 10, 92]);
        assert_eq!(add(Zero, DstColor), [10, 163, 255, 41]);
        assert_eq!(add(OneMinusDstColor, Zero), [204, 20, 0, 92]);
        assert_eq!(add(DstAlpha, OneMinusDstAlpha), [133, 163, 173, 122]);
        assert_eq!(add(ConstantColor, Zero), [51, 41, 31, 122]);
        assert_eq!(add(OneMinusConstantColor, Zero), [204, 61, 20, 31]);
        assert_eq!(add(ConstantAlpha, OneMinusConstantAlpha), [214, 122, 92, 143]);
        // SRC_ALPHA_SATURATE: f = min(0.6, 1 − 0.4) = 0.6 for colour, 1 for alpha.
        assert_eq!(add(SrcAlphaSaturate, Zero), [153, 61, 31, 153]);
        assert_eq!(add(OneMinusSrcColor, Zero), [0, 61, 41, 61]);
    }

    #[test]
    fn blend_equations_follow_their_names() {
        let (s, d) = ([200, 50, 100, 255], [100, 150, 100, 51]);
        let eq = |e| blend(One, One, e).apply(s, d);
        assert_eq!(eq(BlendEquation::Add), [255, 200, 200, 255]);
        assert_eq!(eq(BlendEquation::Subtract), [100, 0, 0, 204]);
        assert_eq!(eq(BlendEquation::ReverseSubtract), [0, 100, 0, 0]);
        assert_eq!(eq(BlendEquation::Min), [100, 50, 100, 51]);
        assert_eq!(eq(BlendEquation::Max), [200, 150, 100, 255]);
        // Separate alpha: colour added, alpha kept from the destination.
        let b = Blend { src_alpha: Zero, dst_alpha: One, ..blend(One, One, BlendEquation::Add) };
        assert_eq!(b.apply(s, d), [255, 200, 200, 51]);
        assert!(blend(One, Zero, BlendEquation::Add).is_identity());
        assert!(!b.is_identity());
    }

    #[test]
    fn logic_op_replaces_the_colour_bitwise() {
        let (s, d) = ([0xF0, 0x0F, 0xFF, 0x00], [0xCC, 0xCC, 0x00, 0xFF]);
        assert_eq!(ColorOp::Logic(LogicOp::Xor).apply(s, d), [0x3C, 0xC3, 0xFF, 0xFF]);
        assert_eq!(ColorOp::Logic(LogicOp::And).apply(s, d), [0xC0, 0x0C, 0x00, 0x00]);
        assert_eq!(ColorOp::Logic(LogicOp::Invert).apply(s, d), [0x33, 0x33, 0xFF, 0x00]);
        assert_eq!(ColorOp::Logic(LogicOp::Copy).apply(s, d), s);
        assert_eq!(ColorOp::Replace.apply(s, d), s);
    }
}
