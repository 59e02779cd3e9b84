//! The fragment core: shades the 8×8 blocks the triangle rasterizer produces as spans
//! of two 2×2 quads (`lanes`), with a loop chosen once per draw.
//!
//! **What it holds.** [`Kernel`] is the per-draw decision, plain data kept in the
//! draw's `RasterState`: either one of the *fast* loops, specialised (monomorphised) over
//! the colour source, the depth test and writes, and blending, or the *general* loop.
//! A [`BlockShader`] is the function a triangle's blocks go to, picked per triangle from
//! the kernel and the triangle's colour source (flat, affine or perspective-correct).
//!
//! **Fast loops** cover the common state with no per-fragment branch on state: primary
//! colour only (no colour sum, fog, Phong shading, alpha or stencil test), depth test
//! off or `GL_LESS`/`GL_LEQUAL` on a 16- or 24-bit buffer with or without writes,
//! blending off or `GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA` with `GL_FUNC_ADD`, any
//! colour mask, one colour buffer. Per span they evaluate depth from its plane, test
//! it (early: nothing else can discard a fragment in these states, so the colour of a
//! span that fails is never computed), write it, evaluate the colour planes with one
//! reciprocal per lane, convert, blend and store through the colour mask. All in lanes.
//!
//! **The general loop** runs every other state through the per-fragment operations of
//! `fragment` (GL 2.1 §3.9–§4.1), one covered lane at a time, with the same varyings
//! (`Triangle::varyings_at`), depth and order. The fast loops compute exactly what the
//! general one would for the states they take — the same plane expressions, the same
//! conversions (`lanes` tests them value for value) — so which loop shades a triangle
//! never shows in its pixels; `tests/raster_backends.rs` and the unit tests below check
//! that.

use super::fragment::{self, FragmentState, to_unorm8};
use super::fragment_ops::{Blend, ColorOp};
use super::framebuffer::{RenderTarget, Rgba8};
use super::lanes::{self, F32s, LANE_DX, LANE_DY, LANES, SpanAt, U32s};
use super::raster::Fragment;
use super::raster::triangle::{BLOCK, BitIter, Triangle};
use super::vertex::{MAX_VARYINGS, slot};
use crate::state::fragment::{BlendEquation, BlendFactor, CompareFunc};

/// Shades the covered pixels (mask bit `8·ly + lx`) of the block at (bx, by).
pub type BlockShader = fn(&mut RenderTarget, &FragmentState, &Triangle, usize, usize, u64);

/// The depth test a fast loop is specialised for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FastDepth {
    Off,
    Less { write: bool },
    Lequal { write: bool },
}

/// The loop a draw's triangles are shaded with, decided once per draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kernel {
    General,
    Fast { depth: FastDepth, blend: bool },
}

impl Kernel {
    /// The fastest loop that is exact for `state`.
    pub fn select(state: &FragmentState) -> Kernel {
        let ops = &state.ops;
        let plain_color = state.phong.is_none() && state.fog.is_none() && !state.color_sum;
        let one_buffer = state.front != state.back;
        let depth = match ops.depth {
            None => Some(FastDepth::Off),
            Some(d) if d.func == CompareFunc::Less => Some(FastDepth::Less { write: d.write }),
            Some(d) if d.func == CompareFunc::Lequal => Some(FastDepth::Lequal { write: d.write }),
            Some(_) => None,
        };
        let blend = match ops.color {
            ColorOp::Replace => Some(false),
            ColorOp::Blend(b) if is_source_alpha_blend(&b) => Some(true),
            _ => None,
        };
        match (plain_color && one_buffer && ops.alpha.is_none() && ops.stencil.is_none(), depth, blend) {
            (true, Some(depth), Some(blend)) => Kernel::Fast { depth, blend },
            _ => Kernel::General,
        }
    }

    /// How many varyings a triangle's set-up must give planes for: the fast loops read
    /// the primary colour only.
    pub fn varyings_needed(&self, varying_count: usize) -> usize {
        match self {
            Kernel::General => varying_count,
            Kernel::Fast { .. } => varying_count.min(slot::COLOR + 4),
        }
    }

    /// The block shader for a triangle of this draw.
    pub fn shader(&self, triangle: &Triangle) -> BlockShader {
        let (Kernel::Fast { depth, blend }, Some(source)) = (*self, fast_source(triangle)) else {
            return general_block;
        };
        macro_rules! pick {
            ($($source:ident),*) => {
                match (source, depth, blend) {
                    $(
                        ($source, FastDepth::Off, false) => fast_block::<$source, DEPTH_OFF, false, false>,
                        ($source, FastDepth::Off, true) => fast_block::<$source, DEPTH_OFF, false, true>,
                        ($source, FastDepth::Less { write: false }, false) => fast_block::<$source, DEPTH_LESS, false, false>,
                        ($source, FastDepth::Less { write: false }, true) => fast_block::<$source, DEPTH_LESS, false, true>,
                        ($source, FastDepth::Less { write: true }, false) => fast_block::<$source, DEPTH_LESS, true, false>,
                        ($source, FastDepth::Less { write: true }, true) => fast_block::<$source, DEPTH_LESS, true, true>,
                        ($source, FastDepth::Lequal { write: false }, false) => fast_block::<$source, DEPTH_LEQUAL, false, false>,
                        ($source, FastDepth::Lequal { write: false }, true) => fast_block::<$source, DEPTH_LEQUAL, false, true>,
                        ($source, FastDepth::Lequal { write: true }, false) => fast_block::<$source, DEPTH_LEQUAL, true, false>,
                        ($source, FastDepth::Lequal { write: true }, true) => fast_block::<$source, DEPTH_LEQUAL, true, true>,
                    )*
                    _ => general_block,
                }
            };
        }
        pick!(FLAT, AFFINE, PERSPECTIVE)
    }
}

/// The colour source a fast loop takes a triangle's colour from, if it can.
fn fast_source(triangle: &Triangle) -> Option<u8> {
    let whole_color = slot::COLOR + 4;
    match (&triangle.flat, triangle.inv_w) {
        (Some((_, n)), _) => (*n >= whole_color).then_some(FLAT),
        _ if triangle.varying_count < whole_color => None,
        (None, None) => Some(AFFINE),
        (None, Some(_)) => Some(PERSPECTIVE),
    }
}

/// Whether `b` is `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)` with `GL_FUNC_ADD`
/// on colour and alpha.
fn is_source_alpha_blend(b: &Blend) -> bool {
    b.src_rgb == BlendFactor::SrcAlpha
        && b.src_alpha == BlendFactor::SrcAlpha
        && b.dst_rgb == BlendFactor::OneMinusSrcAlpha
        && b.dst_alpha == BlendFactor::OneMinusSrcAlpha
        && b.equation_rgb == BlendEquation::Add
        && b.equation_alpha == BlendEquation::Add
}

// Colour sources and depth tests as const parameters of the fast loop.
const FLAT: u8 = 0;
const AFFINE: u8 = 1;
const PERSPECTIVE: u8 = 2;
const DEPTH_OFF: u8 = 0;
const DEPTH_LESS: u8 = 1;
const DEPTH_LEQUAL: u8 = 2;

/// Every state: each covered pixel through the per-fragment path of `fragment`.
fn general_block(t: &mut RenderTarget, s: &FragmentState, tri: &Triangle, bx: usize, by: usize, mask: u64) {
    let mut f =
        Fragment { x: 0, y: 0, z: 0.0, varyings: [0.0; MAX_VARYINGS], front_facing: tri.front_facing };
    for bit in BitIter(mask) {
        let (x, y) = (bx + bit % BLOCK, by + bit / BLOCK);
        let (fx, fy) = tri.offsets(x, y);
        f.x = x;
        f.y = y;
        f.z = tri.z.at(fx, fy);
        tri.varyings_at(x, y, &mut f.varyings);
        fragment::process(t, s, &f);
    }
}

/// A plane over a span's lanes, whose first lane is at offset (fx, fy).
#[inline(always)]
fn plane_lanes(p: &super::raster::triangle::Plane, fx: f32, fy: f32) -> F32s {
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        out[l] = p.at(fx + LANE_DX[l], fy + LANE_DY[l]);
    }
    out
}

/// The 8-bit lane mask of the span at (sx, sy) in a block mask.
#[inline(always)]
fn span_mask(mask: u64, sx: usize, sy: usize) -> u8 {
    let lower = (mask >> (sy * BLOCK + sx)) & 0xF;
    let upper = (mask >> ((sy + 1) * BLOCK + sx)) & 0xF;
    (lower | upper << 4) as u8
}

#[inline(always)]
fn word(p: Rgba8) -> u32 {
    u32::from_le_bytes(p)
}

#[inline(always)]
fn pixel(w: u32) -> Rgba8 {
    w.to_le_bytes()
}

/// The fast loop (module docs), specialised over the colour source, the depth test,
/// depth writes and source-alpha blending.
fn fast_block<const SOURCE: u8, const DEPTH: u8, const WRITE: bool, const BLEND: bool>(
    t: &mut RenderTarget,
    s: &FragmentState,
    tri: &Triangle,
    bx: usize,
    by: usize,
    mask: u64,
) {
    // A 32-bit depth buffer quantizes beyond what the lanes' conversion holds.
    if DEPTH != DEPTH_OFF && t.depth.as_ref().is_some_and(|d| d.max > 0xFF_FFFF) {
        return general_block(t, s, tri, bx, by, mask);
    }
    let (width, y0) = (t.width, t.y0);
    let keep = s.keep_mask;
    let RenderTarget { front, back, depth, .. } = t;
    let Some(color) = (if s.front { Some(&mut **front) } else { back.as_deref_mut() }) else { return };
    let mut depth = if DEPTH != DEPTH_OFF { depth.as_mut() } else { None };
    // A flat colour is converted once per block.
    let flat = match &tri.flat {
        Some((v, _)) if SOURCE == FLAT => word([v[0], v[1], v[2], v[3]].map(to_unorm8)),
        _ => 0,
    };
    let planes = &tri.varyings;
    for sy in (0..BLOCK).step_by(2) {
        for sx in (0..BLOCK).step_by(4) {
            let covered = span_mask(mask, sx, sy);
            if covered == 0 {
                continue;
            }
            let (x, y) = (bx + sx, by + sy);
            let at = SpanAt::new((y - y0) * width + x, x, width, color.len());
            let (fx, fy) = tri.offsets(x, y);
            let mut pass = lanes::mask_words(covered);
            if let Some(d) = depth.as_mut() {
                let z = lanes::quantize_depth(&plane_lanes(&tri.z, fx, fy), d.max);
                let stored = at.load(d.values, covered, 0, |v| v);
                for l in 0..LANES {
                    let passes = if DEPTH == DEPTH_LESS { z[l] < stored[l] } else { z[l] <= stored[l] };
                    pass[l] &= 0u32.wrapping_sub(passes as u32);
                }
                if pass == [0; LANES] {
                    continue;
                }
                if WRITE {
                    at.store(d.values, covered, &lanes::select(&pass, &z, &stored), |v| v);
                }
            }
            let src: U32s = if SOURCE == FLAT {
                [flat; LANES]
            } else {
                let mut rgba = [
                    plane_lanes(&planes[slot::COLOR], fx, fy),
                    plane_lanes(&planes[slot::COLOR + 1], fx, fy),
                    plane_lanes(&planes[slot::COLOR + 2], fx, fy),
                    plane_lanes(&planes[slot::COLOR + 3], fx, fy),
                ];
                if SOURCE == PERSPECTIVE {
                    let inv_w = plane_lanes(&tri.inv_w.unwrap_or_default(), fx, fy);
                    let mut w = [0.0; LANES];
                    for l in 0..LANES {
                        w[l] = 1.0 / inv_w[l];
                    }
                    for channel in &mut rgba {
                        for l in 0..LANES {
                            channel[l] *= w[l];
                        }
                    }
                }
                let [r, g, b, a] = rgba.each_ref().map(lanes::unorm8);
                lanes::pack(&r, &g, &b, &a)
            };
            let dst = at.load(color, covered, 0, word);
            let src = if BLEND { lanes::blend_src_alpha(&src, &dst) } else { src };
            let mut out = [0u32; LANES];
            for l in 0..LANES {
                out[l] = (dst[l] & keep) | (src[l] & !keep);
            }
            at.store(color, covered, &lanes::select(&pass, &out, &dst), pixel);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::clear::PixelRect;
    use crate::pipeline::fragment_ops::{DepthTest, FragmentOps};
    use crate::pipeline::framebuffer::{Framebuffer, FramebufferConfig};
    use crate::pipeline::viewport::WindowVertex;

    fn vertex(x: f32, y: f32, z: f32, inv_w: f32, rgba: [f32; 4]) -> WindowVertex {
        let mut varyings = [0.0; MAX_VARYINGS];
        varyings[..4].copy_from_slice(&rgba);
        varyings[slot::SECONDARY_COLOR] = 0.3;
        WindowVertex { x, y, z, inv_w, varyings, edge_flag: true }
    }

    /// Draws a fan of triangles twice, through the loop `Kernel::select` picks and
    /// through the general loop, into a framebuffer with a patterned start, and
    /// compares colour and depth.
    fn same_pixels(state: &FragmentState, flat: bool) {
        let kernel = Kernel::select(state);
        assert_ne!(kernel, Kernel::General, "{state:?}");
        let config = FramebufferConfig {
            width: 37,
            height: 29,
            depth_bits: 24,
            stencil_bits: 0,
            double_buffered: false,
            accum_bits: 0,
        };
        let mut start = Framebuffer::new(config).unwrap();
        for (i, p) in start.front.iter_mut().enumerate() {
            *p = [(i * 7) as u8, (i * 13) as u8, (i * 3) as u8, (i * 11) as u8];
        }
        for (i, d) in start.depth.as_mut().unwrap().values.iter_mut().enumerate() {
            *d = (i as u32 * 40_503) & 0xFF_FFFF;
        }
        let tris = [
            [
                vertex(0.3, 0.2, 0.1, 1.0, [1.0, 0.0, 0.2, 0.4]),
                vertex(36.9, 3.0, 0.9, 0.5, [0.0, 1.0, 0.5, 0.9]),
                vertex(20.0, 28.7, 0.5, 0.25, [0.2, 0.3, 1.0, 0.1]),
            ],
            [
                vertex(2.0, 27.0, 0.7, 1.0, [0.5; 4]),
                vertex(30.0, 25.0, 0.2, 1.0, [0.9, 0.1, 0.1, 0.6]),
                vertex(5.0, 3.0, 0.4, 1.0, [0.1, 0.8, 0.3, 0.3]),
            ],
        ];
        let bounds = PixelRect { x0: 1, y0: 0, x1: 36, y1: 29 };
        let mut results = Vec::new();
        for fast in [true, false] {
            let mut fb = start.clone();
            for t in &tris {
                let provoking = t[2].varyings;
                let flat = flat.then_some((&provoking, slot::FOG));
                let count = if fast { kernel.varyings_needed(slot::FOG + 1) } else { slot::FOG + 1 };
                let tri = Triangle::new([&t[0], &t[1], &t[2]], count, flat, true, bounds).unwrap();
                assert_eq!(
                    fast_source(&tri),
                    Some(if flat.is_some() {
                        FLAT
                    } else if tri.inv_w.is_some() {
                        PERSPECTIVE
                    } else {
                        AFFINE
                    })
                );
                let shader = if fast { kernel.shader(&tri) } else { general_block as BlockShader };
                let mut target = fb.target();
                tri.walk(None, |bx, by, mask| shader(&mut target, state, &tri, bx, by, mask));
            }
            results.push((fb.front.clone(), fb.depth.as_ref().unwrap().values.clone()));
        }
        assert!(results[0].0 == results[1].0, "colour differs");
        assert!(results[0].1 == results[1].1, "depth differs");
        assert_ne!(results[0].0, start.front, "nothing drawn");
    }

    fn state(depth: Option<DepthTest>, blend: bool, mask: [bool; 4]) -> FragmentState {
        let color = if blend {
            ColorOp::Blend(Blend {
                src_rgb: BlendFactor::SrcAlpha,
                dst_rgb: BlendFactor::OneMinusSrcAlpha,
                src_alpha: BlendFactor::SrcAlpha,
                dst_alpha: BlendFactor::OneMinusSrcAlpha,
                equation_rgb: BlendEquation::Add,
                equation_alpha: BlendEquation::Add,
                constant: [0.0; 4],
            })
        } else {
            ColorOp::Replace
        };
        FragmentState::new(mask, true, false).with_ops(FragmentOps { depth, color, ..FragmentOps::default() })
    }

    #[test]
    fn fast_loops_draw_what_the_general_loop_draws() {
        let depths = [
            None,
            Some(DepthTest { func: CompareFunc::Less, write: true }),
            Some(DepthTest { func: CompareFunc::Less, write: false }),
            Some(DepthTest { func: CompareFunc::Lequal, write: true }),
            Some(DepthTest { func: CompareFunc::Lequal, write: false }),
        ];
        for depth in depths {
            for blend in [false, true] {
                for flat in [false, true] {
                    same_pixels(&state(depth, blend, [true; 4]), flat);
                }
            }
        }
        same_pixels(&state(depths[1], true, [true, false, true, false]), false);
    }

    #[test]
    fn states_beyond_the_fast_loops_take_the_general_one() {
        let fast = state(None, false, [true; 4]);
        assert_eq!(Kernel::select(&fast), Kernel::Fast { depth: FastDepth::Off, blend: false });
        let greater = state(Some(DepthTest { func: CompareFunc::Greater, write: true }), false, [true; 4]);
        assert_eq!(Kernel::select(&greater), Kernel::General);
        assert_eq!(Kernel::select(&fast.clone().with_coloring(true, None)), Kernel::General);
        let both = FragmentState { back: true, ..fast.clone() };
        assert_eq!(Kernel::select(&both), Kernel::General);
        let mut additive = state(None, true, [true; 4]);
        if let ColorOp::Blend(b) = &mut additive.ops.color {
            b.dst_rgb = BlendFactor::One;
        }
        assert_eq!(Kernel::select(&additive), Kernel::General);
    }
}
