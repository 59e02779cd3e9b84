//! Lanes: the fragment core's unit of work, sixteen fragments side by side.
//!
//! A *span* is an 8×2 rectangle of pixels — a row of four 2×2 quads — held as
//! structure of arrays: one `[T; 16]` per quantity, lane `l` at pixel
//! (x + l % 8, y + l / 8). Each row of a span is eight contiguous pixels of the
//! framebuffer, so a span loads and stores as two runs of eight (one 256-bit access
//! each with AVX2). Quad q is lanes {2q, 2q + 1, 8 + 2q, 9 + 2q}: a quad's horizontal
//! neighbour is the next lane and its vertical neighbour eight lanes on, which is what
//! texture level-of-detail and derivatives read.
//!
//! The helpers here are plain loops over fixed-size arrays that LLVM turns into SIMD
//! on stable Rust with the baseline SSE2 (and wider where the target allows). They
//! avoid what blocks vectorisation: `f32::clamp` (its NaN rules) becomes two
//! compare-selects, and saturating `as` casts become unchecked conversions of values
//! already clamped into range. Each has the same result as the scalar form it replaces
//! (`fragment::to_unorm8`, `DepthStencilRows::quantize`), tested below value for value, so a
//! fragment shaded in lanes and one shaded alone are the same fragment.

/// Fragments per span.
pub const LANES: usize = 16;
/// Pixels per span row.
pub const SPAN_WIDTH: usize = 8;

pub type F32s = [f32; LANES];
pub type U32s = [u32; LANES];

/// `c` clamped to [0, 1], NaN to 0 — as `c.clamp(0.0, 1.0)` for every non-NaN value,
/// with two compare-selects that become `maxps`/`minps`.
#[inline(always)]
pub fn clamp01(c: f32) -> f32 {
    let c = if c > 0.0 { c } else { 0.0 };
    if c < 1.0 { c } else { 1.0 }
}

/// GL 2.1 §2.14.9 on each lane: clamp, scale to 255, round to nearest (`+ 0.5`,
/// truncate). Equal to `fragment::to_unorm8` lane by lane.
#[inline(always)]
pub fn unorm8(c: &F32s) -> U32s {
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        let v = clamp01(c[l]) * 255.0 + 0.5;
        // SAFETY: v is in [0.5, 255.5], so the truncation is in range of i32.
        out[l] = unsafe { v.to_int_unchecked::<i32>() } as u32;
    }
    out
}

/// Window depth → fixed point of largest value `max` ≤ 2^24 − 1 on each lane, round to
/// nearest in f64: equal to `DepthStencilRows::quantize` lane by lane.
#[inline(always)]
pub fn quantize_depth(z: &F32s, max: u32) -> U32s {
    debug_assert!(max <= 0xFF_FFFF);
    let scale = max as f64;
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        let v = clamp01(z[l]) as f64 * scale + 0.5;
        // SAFETY: v is in [0.5, 2^24 − 0.5], in range of i32.
        out[l] = unsafe { v.to_int_unchecked::<i32>() } as u32;
    }
    out
}

/// Where channel c (R, G, B, A) sits in a pixel word: the bytes R, G, B, A in memory
/// read as one native-endian u32.
pub const CHANNEL_SHIFT: [u32; 4] =
    if cfg!(target_endian = "little") { [0, 8, 16, 24] } else { [24, 16, 8, 0] };

/// Packs 8-bit channels into pixel words ([`CHANNEL_SHIFT`]).
#[inline(always)]
pub fn pack(r: &U32s, g: &U32s, b: &U32s, a: &U32s) -> U32s {
    let [sr, sg, sb, sa] = CHANNEL_SHIFT;
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        out[l] = r[l] << sr | g[l] << sg | b[l] << sb | a[l] << sa;
    }
    out
}

/// Packs 8-bit channels into pixel words with channel c at bit `shifts[c]`: a
/// buffer's own byte order ([`CHANNEL_SHIFT`] for R, G, B, A bytes; red and blue
/// exchanged for B, G, R, A). The shifts are the same in every lane, which SSE2 and
/// AVX2 shift by without a per-lane count.
#[inline(always)]
pub fn pack_at(shifts: [u32; 4], r: &U32s, g: &U32s, b: &U32s, a: &U32s) -> U32s {
    let [sr, sg, sb, sa] = shifts;
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        out[l] = r[l] << sr | g[l] << sg | b[l] << sb | a[l] << sa;
    }
    out
}

/// Blending with `GL_SRC_ALPHA`, `GL_ONE_MINUS_SRC_ALPHA` and `GL_FUNC_ADD` on every
/// channel (GL 2.1 §4.1.8) of packed pixels, in exact integer arithmetic:
/// round((s·a + d·(255 − a)) / 255). The general path's float blend rounds to the same
/// value — its exact result is never within 1/510 of a tie — as a test below checks.
///
/// Two channels ride in one word at a time (bytes 0 and 2, then 1 and 3), each in a
/// 16-bit half: s·a + d·(255 − a) ≤ 255² fits a half, and so does the rounding
/// division `(x + 128 + ((x + 128) >> 8)) >> 8`, exact for 0 ≤ x ≤ 255² (255 is odd,
/// so no x / 255 is a tie).
#[inline(always)]
pub fn blend_src_alpha(src: &U32s, dst: &U32s) -> U32s {
    const HALVES: u32 = 0x00FF_00FF;
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        let a = src[l] >> CHANNEL_SHIFT[3] & 0xFF;
        let blend = |s: u32, d: u32| {
            let x = s * a + d * (255 - a) + 0x0080_0080;
            ((x + ((x >> 8) & HALVES)) >> 8) & HALVES
        };
        let even = blend(src[l] & HALVES, dst[l] & HALVES);
        let odd = blend(src[l] >> 8 & HALVES, dst[l] >> 8 & HALVES);
        out[l] = even | odd << 8;
    }
    out
}

/// Additive blending, `GL_ONE, GL_ONE` with `GL_FUNC_ADD` (GL 2.1 §4.1.8), of packed
/// pixels: each channel min(s + d, 255), exactly what the general path's float blend
/// gives (its (s + d) / 255 is within 10⁻⁴ of the exact value, far from a rounding tie,
/// and clamps to 1 above 255), as a test below checks.
#[inline(always)]
pub fn blend_additive(src: &U32s, dst: &U32s) -> U32s {
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        let mut pixel = 0;
        for shift in CHANNEL_SHIFT {
            let sum = (src[l] >> shift & 0xFF) + (dst[l] >> shift & 0xFF);
            pixel |= sum.min(255) << shift;
        }
        out[l] = pixel;
    }
    out
}

/// Lane-wise select: `a` where `pass` is all ones, `b` where it is zero.
#[inline(always)]
pub fn select(pass: &U32s, a: &U32s, b: &U32s) -> U32s {
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        out[l] = (a[l] & pass[l]) | (b[l] & !pass[l]);
    }
    out
}

/// A span's lane mask (bit l for lane l) as all-ones / zero words.
#[inline(always)]
pub fn mask_words(mask: u16) -> U32s {
    const BITS: [u32; LANES] = {
        let mut bits = [0; LANES];
        let mut l = 0;
        while l < LANES {
            bits[l] = 1 << l;
            l += 1;
        }
        bits
    };
    let mut out = [0u32; LANES];
    for l in 0..LANES {
        out[l] = 0u32.wrapping_sub((mask as u32 & BITS[l] != 0) as u32);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::fragment::to_unorm8;
    use crate::pipeline::fragment_ops::Blend;

    #[test]
    fn unorm8_equals_the_scalar_conversion() {
        let specials = [f32::NAN, -0.0, f32::INFINITY, f32::NEG_INFINITY, 1.0, 0.0, 0.5, 1.0 / 510.0];
        let mut values: Vec<f32> = (-2000..=300_000).map(|i| i as f32 / 255_000.0).collect();
        values.extend(specials);
        for chunk in values.chunks(LANES) {
            let mut c = [0.0; LANES];
            c[..chunk.len()].copy_from_slice(chunk);
            let got = unorm8(&c);
            for l in 0..chunk.len() {
                assert_eq!(got[l], to_unorm8(c[l]) as u32, "c = {}", c[l]);
            }
        }
    }

    #[test]
    fn depth_quantization_equals_the_scalar_one() {
        for bits in [16u32, 24] {
            let max = (1u32 << bits) - 1;
            let rows =
                crate::pipeline::framebuffer::DepthStencilRows { max, has_stencil: false, words: &mut [] };
            let mut seed = 7u32;
            for i in 0..200_000 {
                seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                let z = match i % 4 {
                    0 => (seed >> 8) as f32 / (1 << 24) as f32,
                    1 => i as f32 / max as f32,
                    2 => (i as f32 + 0.5) / max as f32,
                    _ => (seed as f32 / u32::MAX as f32) * 1.2 - 0.1,
                };
                let got = quantize_depth(&[z; LANES], max);
                assert_eq!(got[0], rows.quantize(z as f64), "z = {z}, {bits} bits");
            }
            let nan = quantize_depth(&[f32::NAN; LANES], max);
            assert_eq!(nan[0], rows.quantize(f32::NAN as f64));
        }
    }

    #[test]
    fn integer_source_alpha_blending_equals_the_float_blend_everywhere() {
        let float = Blend::source_alpha_over();
        // Every source channel, destination channel and source alpha.
        for a in 0..=255u32 {
            for s in 0..=255u32 {
                let src: U32s = [s | (s ^ 0x55) << 8 | (255 - s) << 16 | a << 24; LANES];
                let dst: U32s = std::array::from_fn(|l| (l as u32 * 32 + s) & 0xFF)
                    .map(|d| d | (d ^ 0xA5) << 8 | (255 - d) << 16 | ((d * 7) & 0xFF) << 24);
                let got = blend_src_alpha(&src, &dst);
                for l in 0..LANES {
                    let want = float.apply(src[l].to_ne_bytes(), dst[l].to_ne_bytes());
                    assert_eq!(got[l].to_ne_bytes(), want, "src {:08x} dst {:08x}", src[l], dst[l]);
                }
            }
        }
        // And every destination value for a few sources.
        for d in 0..=255u32 {
            for a in [0u32, 1, 127, 128, 254, 255] {
                let src = [77 | 200 << 8 | 3 << 16 | a << 24; LANES];
                let dst = [d | d << 8 | d << 16 | d << 24; LANES];
                let got = blend_src_alpha(&src, &dst);
                assert_eq!(got[0].to_ne_bytes(), float.apply(src[0].to_ne_bytes(), dst[0].to_ne_bytes()));
            }
        }
    }

    #[test]
    fn integer_additive_blending_equals_the_float_blend_everywhere() {
        let float = Blend::additive();
        for s in 0..=255u32 {
            let src: U32s = [s | (255 - s) << 8 | (s / 2) << 16 | (s ^ 0x5A) << 24; LANES];
            for d0 in (0..=255u32).step_by(LANES) {
                let dst: U32s = std::array::from_fn(|l| {
                    let d = d0 + l as u32;
                    d | (d / 3) << 8 | (255 - d) << 16 | (d ^ 0xC3) << 24
                });
                let got = blend_additive(&src, &dst);
                for l in 0..LANES {
                    let want = float.apply(src[l].to_ne_bytes(), dst[l].to_ne_bytes());
                    assert_eq!(got[l].to_ne_bytes(), want, "src {:08x} dst {:08x}", src[l], dst[l]);
                }
            }
        }
    }

    #[test]
    fn mask_words_follow_the_lane_bits() {
        let words = mask_words(0b1000_0000_0000_0001);
        assert_eq!((words[0], words[1], words[14], words[15]), (u32::MAX, 0, 0, u32::MAX));
    }
}
