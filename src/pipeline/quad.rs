//! The fragment core: shades the 8×8 blocks the triangle rasterizer produces as spans
//! of four 2×2 quads (`lanes`), with a loop chosen once per draw.
//!
//! **What it holds.** [`Kernel`] is the per-draw decision, plain data kept in the
//! draw's `RasterState`: either one of the *fast* loops, specialised (monomorphised) over
//! the colour source, the depth test and writes, blending and fog, or the *general*
//! loop. A [`BlockShader`] is the function a triangle's blocks go to, picked per
//! triangle from the kernel and the triangle's colour source (flat, affine or
//! perspective-correct).
//!
//! **Fast loops** (one 8×2 span at a time, `lanes`) cover the common state with no
//! per-fragment branch on state: the primary colour (no colour sum, Phong shading,
//! alpha or stencil test), fog of any equation (§3.10), the depth test off or on with
//! any function (read once per block as the outcomes it accepts) on a 16- or 24-bit
//! buffer, with or without writes, blending off, `GL_SRC_ALPHA,
//! GL_ONE_MINUS_SRC_ALPHA` or `GL_ONE, GL_ONE` with `GL_FUNC_ADD`, any colour mask, one
//! colour buffer. Per
//! span they evaluate depth from its plane, test it (early: nothing else can discard a
//! fragment in these states, so the colour of a span that fails is never computed),
//! write it, evaluate the colour planes with one reciprocal per lane, fog, convert,
//! blend and store through the colour mask. All in lanes.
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
use super::lanes::{self, F32s, LANES, SPAN_WIDTH, U32s};
use super::raster::triangle::{BLOCK, Plane, Triangle};
use super::sampler::{Sampler, unorm8_to_float};
use super::texenv::UnitStage;
use super::vertex::slot;
use crate::state::fragment::CompareFunc;

/// Shades the covered pixels (mask bit `8·ly + lx`) of the block at (bx, by).
pub type BlockShader = fn(&mut RenderTarget, &FragmentState, &Triangle, usize, usize, u64);

/// The depth test a fast loop is specialised for: off, or on (any of the eight
/// functions, read per block as three lane masks) with or without writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FastDepth {
    Off,
    Test { write: bool },
}

/// The blending a fast loop is specialised for (GL 2.1 §4.1.8, `GL_FUNC_ADD` on
/// colour and alpha).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FastBlend {
    Off,
    /// `GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA`: the source over the destination.
    SourceAlpha,
    /// `GL_ONE, GL_ONE`: additive.
    Additive,
}

/// The loop a draw's triangles are shaded with, decided once per draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kernel {
    General,
    /// `texture`: texture unit 0 alone samples a 2D colour texture under MODULATE
    /// ([`fast_texture`]).
    Fast {
        depth: FastDepth,
        blend: FastBlend,
        fog: bool,
        texture: bool,
    },
}

/// The one unit a fast loop can texture with: unit 0, a texture the sampler's fast
/// form takes ([`Sampler::is_fast`]), MODULATE of colour and alpha.
pub fn fast_texture(state: &FragmentState) -> Option<&UnitStage> {
    let units = &state.texturing.as_deref()?.units;
    match units.as_slice() {
        [stage] if stage.unit == 0 && stage.sampler.is_fast() && stage.env.is_plain_modulate() => Some(stage),
        _ => None,
    }
}

impl Kernel {
    /// The fastest loop that is exact for `state`.
    pub fn select(state: &FragmentState) -> Kernel {
        let ops = &state.ops;
        let texture = state.texturing.is_some();
        let plain_texture = !texture || fast_texture(state).is_some();
        let plain_color = state.phong.is_none() && !state.color_sum && plain_texture;
        let one_buffer = state.front != state.back;
        let depth = Some(match ops.depth {
            None => FastDepth::Off,
            Some(d) => FastDepth::Test { write: d.write },
        });
        let blend = match ops.color {
            ColorOp::Replace => Some(FastBlend::Off),
            ColorOp::Blend(b) if b == Blend { constant: b.constant, ..Blend::source_alpha_over() } => {
                Some(FastBlend::SourceAlpha)
            }
            ColorOp::Blend(b) if b == Blend { constant: b.constant, ..Blend::additive() } => {
                Some(FastBlend::Additive)
            }
            _ => None,
        };
        match (plain_color && one_buffer && ops.alpha.is_none() && ops.stencil.is_none(), depth, blend) {
            (true, Some(depth), Some(blend)) => {
                Kernel::Fast { depth, blend, fog: state.fog.is_some(), texture }
            }
            _ => Kernel::General,
        }
    }

    /// How many varyings a triangle's set-up must give planes for: the fast loops read
    /// the primary colour, the fog coordinate under fog, unit 0's coordinates when
    /// texturing.
    pub fn varyings_needed(&self, varying_count: usize) -> usize {
        match self {
            Kernel::General => varying_count,
            Kernel::Fast { texture: true, .. } => varying_count.min(slot::TEXCOORD0 + 4),
            Kernel::Fast { fog: false, .. } => varying_count.min(slot::COLOR + 4),
            Kernel::Fast { fog: true, .. } => varying_count.min(slot::FOG + 1),
        }
    }

    /// The block shader for a triangle of this draw.
    pub fn shader(&self, triangle: &Triangle) -> BlockShader {
        let Kernel::Fast { depth, blend, fog, texture } = *self else { return general_block };
        if texture && triangle.varying_count < slot::TEXCOORD0 + 4 {
            return general_block;
        }
        let Some(source) = fast_source(triangle, fog) else { return general_block };
        let (test, write) = match depth {
            FastDepth::Off => (false, false),
            FastDepth::Test { write } => (true, write),
        };
        match source {
            FLAT => pick_depth::<FLAT>(test, write, blend, fog),
            AFFINE => pick_depth::<AFFINE>(test, write, blend, fog),
            _ => pick_depth::<PERSPECTIVE>(test, write, blend, fog),
        }
    }
}

// The specialisations, picked one parameter at a time.
fn pick_depth<const SOURCE: u8>(test: bool, write: bool, blend: FastBlend, fog: bool) -> BlockShader {
    match (test, write) {
        (false, _) => pick_blend::<SOURCE, false, false>(blend, fog),
        (true, false) => pick_blend::<SOURCE, true, false>(blend, fog),
        (true, true) => pick_blend::<SOURCE, true, true>(blend, fog),
    }
}

fn pick_blend<const SOURCE: u8, const DEPTH: bool, const WRITE: bool>(
    blend: FastBlend,
    fog: bool,
) -> BlockShader {
    match (blend, fog) {
        (FastBlend::Off, false) => fast_block::<SOURCE, DEPTH, WRITE, NO_BLEND, false>,
        (FastBlend::Off, true) => fast_block::<SOURCE, DEPTH, WRITE, NO_BLEND, true>,
        (FastBlend::SourceAlpha, false) => fast_block::<SOURCE, DEPTH, WRITE, SOURCE_ALPHA, false>,
        (FastBlend::SourceAlpha, true) => fast_block::<SOURCE, DEPTH, WRITE, SOURCE_ALPHA, true>,
        (FastBlend::Additive, false) => fast_block::<SOURCE, DEPTH, WRITE, ADDITIVE, false>,
        (FastBlend::Additive, true) => fast_block::<SOURCE, DEPTH, WRITE, ADDITIVE, true>,
    }
}

/// The colour source a fast loop takes a triangle's colour from, if it can (under fog
/// it also needs the fog coordinate's plane, which flat shading never replaces).
fn fast_source(triangle: &Triangle, fog: bool) -> Option<u8> {
    let whole_color = slot::COLOR + 4;
    if fog && triangle.varying_count <= slot::FOG {
        return None;
    }
    match (&triangle.flat, triangle.inv_w) {
        // Flat shading replaces the colours only (FLAT_VARYINGS), never the fog coordinate.
        (Some(_), _) => Some(FLAT),
        _ if triangle.varying_count < whole_color => None,
        (None, None) => Some(AFFINE),
        (None, Some(_)) => Some(PERSPECTIVE),
    }
}

// Blending as a const parameter of the fast loop.
const NO_BLEND: u8 = 0;
const SOURCE_ALPHA: u8 = 1;
const ADDITIVE: u8 = 2;

// Colour sources as const parameters of the fast loop.
const FLAT: u8 = 0;
const AFFINE: u8 = 1;
const PERSPECTIVE: u8 = 2;

/// Every state: the block's 2×2 quads, each covered lane through the per-fragment
/// operations of `fragment`.
fn general_block(t: &mut RenderTarget, s: &FragmentState, tri: &Triangle, bx: usize, by: usize, mask: u64) {
    // The fixed-function colour takes no differences across a quad: helper lanes only
    // for texturing's λ.
    tri.block_quads(bx, by, mask, s.texturing.is_some(), |q| fragment::process_quad(t, s, q));
}

/// A plane over a block, in parts: [`Plane::row`] for each of the block's eight rows
/// and [`Plane::column`] for each of its eight columns, so that a span's value is one
/// addition per lane ([`BlockPlane::at`]), equal to [`Plane::at`].
struct BlockPlane {
    rows: [f32; BLOCK],
    columns: [f32; BLOCK],
}

impl BlockPlane {
    /// The plane over the block whose corner pixel is at offset (fx0, fy0).
    #[inline(always)]
    fn new(p: &Plane, fx0: f32, fy0: f32) -> Self {
        const STEPS: [f32; BLOCK] = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        let mut rows = [0.0; BLOCK];
        let mut columns = [0.0; BLOCK];
        for i in 0..BLOCK {
            rows[i] = p.row(fy0 + STEPS[i]);
            columns[i] = p.column(fx0 + STEPS[i]);
        }
        BlockPlane { rows, columns }
    }

    /// The values over span r (the block's pixel rows 2r and 2r + 1).
    #[inline(always)]
    fn at(&self, r: usize) -> F32s {
        let (lower, upper) = (self.rows[2 * r], self.rows[2 * r + 1]);
        let mut out = [0.0; LANES];
        for i in 0..SPAN_WIDTH {
            out[i] = lower + self.columns[i];
            out[SPAN_WIDTH + i] = upper + self.columns[i];
        }
        out
    }
}

/// The fast loops, one function per specialisation. On x86-64 each also has an AVX2
/// form (the same code compiled for 256-bit lanes, picked at run time; no FMA, so the
/// arithmetic is the same), see [`Kernel::shader`].
fn fast_block<const SOURCE: u8, const DEPTH: bool, const WRITE: bool, const BLEND: u8, const FOG: bool>(
    t: &mut RenderTarget,
    s: &FragmentState,
    tri: &Triangle,
    bx: usize,
    by: usize,
    mask: u64,
) {
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        // SAFETY: the CPU has AVX2 (checked at run time).
        return unsafe { fast_block_avx2::<SOURCE, DEPTH, WRITE, BLEND, FOG>(t, s, tri, bx, by, mask) };
    }
    fast_block_body::<SOURCE, DEPTH, WRITE, BLEND, FOG>(t, s, tri, bx, by, mask)
}

/// Whether the CPU has AVX2 (detected once; `MINIGL_NO_AVX2` in the environment
/// declines it, to measure the baseline).
#[cfg(target_arch = "x86_64")]
#[inline]
fn avx2() -> bool {
    use std::sync::OnceLock;
    static AVX2: OnceLock<bool> = OnceLock::new();
    *AVX2
        .get_or_init(|| std::is_x86_feature_detected!("avx2") && std::env::var_os("MINIGL_NO_AVX2").is_none())
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn fast_block_avx2<
    const SOURCE: u8,
    const DEPTH: bool,
    const WRITE: bool,
    const BLEND: u8,
    const FOG: bool,
>(
    t: &mut RenderTarget,
    s: &FragmentState,
    tri: &Triangle,
    bx: usize,
    by: usize,
    mask: u64,
) {
    fast_block_body::<SOURCE, DEPTH, WRITE, BLEND, FOG>(t, s, tri, bx, by, mask)
}

/// A block's eight rows of eight elements each (no bounds checks in the loops): row
/// `i` at element `start + i · step` of `buf` (a negative step: rows running down in
/// memory), or `None` unless all of them lie in `buf`.
#[inline(always)]
fn block_rows<T>(buf: &mut [T], start: usize, step: isize) -> Option<[&mut [T; BLOCK]; BLOCK]> {
    let last = (start as isize).checked_add(step.checked_mul(BLOCK as isize - 1)?)?;
    let (lowest, highest) = (last.min(start as isize), last.max(start as isize));
    // Rows at least a block apart never overlap.
    if lowest < 0 || highest as usize + BLOCK > buf.len() || step.unsigned_abs() < BLOCK {
        return None;
    }
    let base = buf.as_mut_ptr();
    Some(std::array::from_fn(|i| {
        // SAFETY: rows `start + i·step .. + BLOCK` lie in `buf` (checked above) and are
        // disjoint (|step| ≥ BLOCK), so these are non-overlapping borrows of `buf`.
        unsafe { &mut *base.offset(start as isize + i as isize * step).cast::<[T; BLOCK]>() }
    }))
}

/// A span's lanes from its lower and upper row.
#[inline(always)]
fn join(lower: &[u32; SPAN_WIDTH], upper: &[u32; SPAN_WIDTH]) -> U32s {
    let mut out = [0; LANES];
    out[..SPAN_WIDTH].copy_from_slice(lower);
    out[SPAN_WIDTH..].copy_from_slice(upper);
    out
}

/// Splits a span's lanes into its lower and upper row.
#[inline(always)]
fn halves(lanes: &U32s) -> ([u32; SPAN_WIDTH], [u32; SPAN_WIDTH]) {
    let mut lower = [0; SPAN_WIDTH];
    let mut upper = [0; SPAN_WIDTH];
    lower.copy_from_slice(&lanes[..SPAN_WIDTH]);
    upper.copy_from_slice(&lanes[SPAN_WIDTH..]);
    (lower, upper)
}

/// The fast loop (module docs), specialised over the colour source, the depth test,
/// depth writes, blending and fog. A block that reaches past the target's edge
/// (the last columns or rows of a window whose size is not a multiple of 8) goes to the
/// general loop, which draws the same pixels.
#[inline(always)]
fn fast_block_body<
    const SOURCE: u8,
    const DEPTH: bool,
    const WRITE: bool,
    const BLEND: u8,
    const FOG: bool,
>(
    t: &mut RenderTarget,
    s: &FragmentState,
    tri: &Triangle,
    bx: usize,
    by: usize,
    mask: u64,
) {
    let (width, y0) = (t.width, t.y0);
    let (row, block_start) = (by - y0, (by - y0) * width + bx);
    // A 32-bit depth buffer quantizes beyond what the lanes' conversion holds.
    let depth_in_lanes = !DEPTH || t.depth_stencil.as_ref().is_none_or(|d| d.max <= 0xFF_FFFF);
    if bx + BLOCK > width || row + BLOCK > t.front.rows || !depth_in_lanes {
        return general_block(t, s, tri, bx, by, mask);
    }
    let RenderTarget { front, back, depth_stencil, .. } = t;
    let Some(color) = (if s.front { Some(front) } else { back.as_mut() }) else { return };
    // The colour buffer's layout: its rows' stride and order, and its byte order, which
    // the colour mask, the flat colour and the packing follow (blending treats red,
    // green and blue alike and alpha stays in the last byte).
    let layout = color.layout;
    let keep = layout.swizzle_word(s.keep_mask);
    let [r_shift, g_shift, b_shift, a_shift] = lanes::CHANNEL_SHIFT;
    let shifts = if layout.bgra { [b_shift, g_shift, r_shift, a_shift] } else { lanes::CHANNEL_SHIFT };
    // Window row r + 1 is a stride above row r in memory, or below when rows run
    // top-down.
    let color_step = if layout.top_down { -(layout.stride as isize) } else { layout.stride as isize };
    // Depth in the low bits of depth-stencil words (`max` masks them); a write keeps
    // the stencil byte above.
    let depth = depth_stencil.as_mut().filter(|d| DEPTH && d.has_depth());
    // The depth function as the outcomes it accepts: less, equal, greater.
    let accepts = |outcome: bool| 0u32.wrapping_sub(outcome as u32);
    let [less, equal, greater] = match s.ops.depth.map(|d| d.func).unwrap_or(CompareFunc::Always) {
        CompareFunc::Never => [false, false, false],
        CompareFunc::Less => [true, false, false],
        CompareFunc::Equal => [false, true, false],
        CompareFunc::Lequal => [true, true, false],
        CompareFunc::Greater => [false, false, true],
        CompareFunc::NotEqual => [true, false, true],
        CompareFunc::Gequal => [false, true, true],
        CompareFunc::Always => [true, true, true],
    }
    .map(accepts);
    // The block above is shaded next in this column of the tile, when the triangle
    // reaches it: start loading its rows. A block's rows are far apart in memory, too
    // short for the hardware to see a stream. (A small triangle seldom reaches it.)
    if tri.rect.y1 > by + BLOCK && row + 2 * BLOCK <= color.rows {
        prefetch_rows(color.pixels, color.row_start(row + BLOCK) + bx, color_step);
        if let Some(d) = &depth {
            prefetch_rows(d.words, block_start + BLOCK * width, width as isize);
        }
    }
    let Some(mut color_rows) = block_rows(color.pixels, color.row_start(row) + bx, color_step) else {
        return general_block(t, s, tri, bx, by, mask);
    };
    let mut depth_rows = match depth {
        Some(d) => match block_rows(d.words, block_start, width as isize) {
            Some(rows) => Some((d.max, rows)),
            None => return general_block(t, s, tri, bx, by, mask),
        },
        None => None,
    };
    // A flat colour is converted once per block (unless fog changes it per fragment).
    let flat_rgba = match &tri.flat {
        Some(v) if SOURCE == FLAT => [v[0], v[1], v[2], v[3]],
        _ => [0.0; 4],
    };
    let flat: u32 = bytemuck::cast(layout.swizzle(flat_rgba.map(to_unorm8)));
    let fog = if FOG { s.fog } else { None };
    let (fx0, fy0) = tri.offsets(bx, by);
    let z = BlockPlane::new(&tri.z, fx0, fy0);
    let fog_plane = fog.map(|_| BlockPlane::new(&tri.varyings[slot::FOG], fx0, fy0));
    let smooth = |k: usize| BlockPlane::new(&tri.varyings[slot::COLOR + k], fx0, fy0);
    let rgba = (SOURCE != FLAT).then(|| [smooth(0), smooth(1), smooth(2), smooth(3)]);
    // Unit 0's s, t and q: `Kernel::select` took a fast loop for texturing only when
    // `fast_texture` holds (decided per draw, so not asked again here).
    let texture = s.texturing.as_deref().map(|t| {
        debug_assert!(fast_texture(s).is_some());
        let plane = |k: usize| BlockPlane::new(&tri.varyings[slot::TEXCOORD0 + k], fx0, fy0);
        (&t.units[0].sampler, [plane(0), plane(1), plane(3)])
    });
    // 1/w divides the colours of a perspective triangle, under fog the fog coordinate of
    // any triangle with unequal w (a flat one's too), and the texture coordinates.
    let inv_w = match tri.inv_w {
        Some(p) if SOURCE == PERSPECTIVE || (FOG && SOURCE == FLAT) || texture.is_some() => {
            Some(BlockPlane::new(&p, fx0, fy0))
        }
        _ => None,
    };
    for r in 0..BLOCK / 2 {
        let covered = (mask >> (2 * r * BLOCK)) as u16;
        if covered == 0 {
            continue;
        }
        // Most spans of a large triangle are wholly covered and wholly pass: those
        // write without selecting (and without reading the colour they replace).
        let mut pass = if covered == u16::MAX { [u32::MAX; LANES] } else { lanes::mask_words(covered) };
        if let Some((max, rows)) = depth_rows.as_mut() {
            let quantized = lanes::quantize_depth(&z.at(r), *max);
            let stored = join(rows[2 * r], rows[2 * r + 1]);
            for l in 0..LANES {
                let (z, d) = (quantized[l], stored[l] & *max);
                let passes = (less & accepts(z < d)) | (equal & accepts(z == d)) | (greater & accepts(z > d));
                pass[l] &= passes;
            }
            if pass == [0; LANES] {
                continue;
            }
            if WRITE {
                let mut written = quantized;
                for l in 0..LANES {
                    written[l] |= stored[l] & !*max;
                }
                let new =
                    if pass == [u32::MAX; LANES] { written } else { lanes::select(&pass, &written, &stored) };
                (*rows[2 * r], *rows[2 * r + 1]) = halves(&new);
            }
        }
        let src: U32s = match (&rgba, fog) {
            (None, None) if texture.is_none() => [flat; LANES],
            _ => {
                let (mut red, mut green, mut blue, mut alpha) = match &rgba {
                    Some([pr, pg, pb, pa]) => (pr.at(r), pg.at(r), pb.at(r), pa.at(r)),
                    None => (
                        [flat_rgba[0]; LANES],
                        [flat_rgba[1]; LANES],
                        [flat_rgba[2]; LANES],
                        [flat_rgba[3]; LANES],
                    ),
                };
                let mut fog_coordinate = fog_plane.as_ref().map(|p| p.at(r));
                let mut coords = texture.as_ref().map(|(_, [s, t, q])| [s.at(r), t.at(r), q.at(r)]);
                if let Some(inv_w) = &inv_w {
                    let inv_w = inv_w.at(r);
                    let mut w = [0.0; LANES];
                    for l in 0..LANES {
                        w[l] = 1.0 / inv_w[l];
                    }
                    // One loop per quantity: a branch inside a lane loop turns its
                    // stores into masked ones, many times slower.
                    let scale = |v: &mut F32s| {
                        for l in 0..LANES {
                            v[l] *= w[l];
                        }
                    };
                    if SOURCE == PERSPECTIVE {
                        for v in [&mut red, &mut green, &mut blue, &mut alpha] {
                            scale(v);
                        }
                    }
                    if let Some(c) = &mut fog_coordinate {
                        scale(c);
                    }
                    if let Some(coords) = &mut coords {
                        for v in coords {
                            scale(v);
                        }
                    }
                }
                // §3.8.13: MODULATE by unit 0's texture, as the general loop's
                // environment computes it.
                if let (Some((sampler, _)), Some(coords)) = (&texture, &coords) {
                    modulate_by_texture(sampler, coords, [&mut red, &mut green, &mut blue, &mut alpha]);
                }
                // GL 2.1 §3.10, as `fragment::shade`: the factor of the coordinate, then
                // C′ = f·C + (1 − f)·C_f on red, green and blue.
                if let (Some(fog), Some(c)) = (&fog, &fog_coordinate) {
                    for l in 0..LANES {
                        let f = fog.equation.factor(c[l]);
                        red[l] = f * red[l] + (1.0 - f) * fog.color[0];
                        green[l] = f * green[l] + (1.0 - f) * fog.color[1];
                        blue[l] = f * blue[l] + (1.0 - f) * fog.color[2];
                    }
                }
                lanes::pack_at(
                    shifts,
                    &lanes::unorm8(&red),
                    &lanes::unorm8(&green),
                    &lanes::unorm8(&blue),
                    &lanes::unorm8(&alpha),
                )
            }
        };
        let (lower, upper) = color_rows.split_at_mut(2 * r + 1);
        let (lower, upper): (&mut [Rgba8; BLOCK], &mut [Rgba8; BLOCK]) = (lower[2 * r], upper[0]);
        if BLEND == NO_BLEND && keep == 0 && pass == [u32::MAX; LANES] {
            let (lo, hi) = halves(&src);
            (*lower, *upper) = (bytemuck::cast(lo), bytemuck::cast(hi));
            continue;
        }
        let dst = join(&bytemuck::cast(*lower), &bytemuck::cast(*upper));
        let src = match BLEND {
            SOURCE_ALPHA => lanes::blend_src_alpha(&src, &dst),
            ADDITIVE => lanes::blend_additive(&src, &dst),
            _ => src,
        };
        let mut out = [0u32; LANES];
        for l in 0..LANES {
            let new = (dst[l] & keep) | (src[l] & !keep);
            out[l] = (new & pass[l]) | (dst[l] & !pass[l]);
        }
        let (lo, hi) = halves(&out);
        (*lower, *upper) = (bytemuck::cast(lo), bytemuck::cast(hi));
    }
}

/// Multiplies a span's colours by the texture at its coordinates (s, t, q per lane):
/// λ per quad from its lanes' differences (lanes 2k and 2k + 1 are a row, 2k and 8 + 2k
/// a column), texels and arithmetic as `fragment::process_quad` and `texenv` give them
/// (texture × previous, clamped to [0, 1]).
#[inline(always)]
fn modulate_by_texture(sampler: &Sampler, [s, t, q]: &[F32s; 3], colors: [&mut F32s; 4]) {
    // Projected coordinates, s/q and t/q as `Sampler::project` makes them.
    let mut ps = [0.0f32; LANES];
    let mut pt = [0.0f32; LANES];
    for l in 0..LANES {
        let inv = 1.0 / q[l];
        ps[l] = s[l] * inv;
        pt[l] = t[l] * inv;
    }
    let mut lods = [0.0f32; SPAN_WIDTH / 2];
    if sampler.needs_lod() {
        for (k, lod) in lods.iter_mut().enumerate() {
            let (c, right, up) = (2 * k, 2 * k + 1, SPAN_WIDTH + 2 * k);
            // (Only 2D textures come here: `Sampler::is_fast`.)
            *lod = sampler.lod_2d([ps[right] - ps[c], pt[right] - pt[c]], [ps[up] - ps[c], pt[up] - pt[c]]);
        }
    }
    let packed: U32s = if sampler.has_span_form() {
        sampler.sample_span(&ps, &pt, &lods)
    } else {
        std::array::from_fn(|l| {
            let texel = sampler.sample_color8([ps[l], pt[l], 0.0], lods[(l % SPAN_WIDTH) / 2]);
            u32::from_ne_bytes(texel.map(|v| v as u8))
        })
    };
    let [red, green, blue, alpha] = colors;
    for l in 0..LANES {
        let [r, g, b, a] = packed[l].to_ne_bytes().map(|v| unorm8_to_float(v as i32));
        red[l] = lanes::clamp01(r * red[l]);
        green[l] = lanes::clamp01(g * green[l]);
        blue[l] = lanes::clamp01(b * blue[l]);
        alpha[l] = lanes::clamp01(a * alpha[l]);
    }
}

/// Asks the cache for the rows of the block whose first row starts at element `start`
/// of `buf`, row i at `start + i · step` (a hint: nothing is read, and addresses past
/// the buffer are never dereferenced).
#[inline(always)]
fn prefetch_rows<T>(buf: &[T], start: usize, step: isize) {
    #[cfg(target_arch = "x86_64")]
    for row in 0..BLOCK {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        let at = buf.as_ptr().wrapping_add(start).wrapping_offset(row as isize * step);
        // SAFETY: a prefetch is a hint that never faults, whatever the address.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(at as *const i8) };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (buf, start, step);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::texture::{BaseFormat, Filter, Level, Texels, TextureData, TextureTarget, Wrap};
    use crate::pipeline::clear::PixelRect;
    use crate::pipeline::fragment::{Fog, FogEquation};
    use crate::pipeline::fragment_ops::{DepthTest, FragmentOps};
    use crate::pipeline::framebuffer::{Framebuffer, FramebufferConfig};
    use crate::pipeline::raster::FlatColors;
    use crate::pipeline::texenv::{Env, Texturing};
    use crate::pipeline::vertex::MAX_VARYINGS;
    use crate::pipeline::viewport::WindowVertex;
    use crate::state::fragment::BlendFactor;
    use crate::state::texture::TextureEnv;
    use std::sync::Arc;

    fn vertex(x: f32, y: f32, z: f32, inv_w: f32, rgba: [f32; 4]) -> WindowVertex {
        let mut varyings = [0.0; MAX_VARYINGS];
        varyings[..4].copy_from_slice(&rgba);
        varyings[slot::SECONDARY_COLOR] = 0.3;
        varyings[slot::FOG] = x * 0.25 - 1.0;
        // Texture coordinates reaching past [0, 1], q not 1 everywhere.
        varyings[slot::TEXCOORD0..slot::TEXCOORD0 + 4].copy_from_slice(&[
            x / 3.0 - 0.5,
            y / 5.0,
            0.0,
            1.0 + x / 40.0,
        ]);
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
            // Stencil bytes beside the depths, which depth writes must keep.
            stencil_bits: 8,
            double_buffered: false,
            accum_bits: 0,
        };
        let mut start = Framebuffer::new(config).unwrap();
        for (i, p) in start.front.iter_mut().enumerate() {
            *p = [(i * 7) as u8, (i * 13) as u8, (i * 3) as u8, (i * 11) as u8];
        }
        for (i, d) in start.depth_stencil.as_mut().unwrap().words.iter_mut().enumerate() {
            *d = ((i as u32 * 40_503) & 0xFF_FFFF) | ((i as u32 * 29) & 0xFF) << 24;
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
        // The first triangle's own depths are in the buffer already, so that EQUAL,
        // LEQUAL and GEQUAL meet equal depths.
        {
            let t = &tris[0];
            let tri = Triangle::new([&t[0], &t[1], &t[2]], 0, None, true, bounds).unwrap();
            let depth_only = FragmentState::new([false; 4], true, false).with_ops(FragmentOps {
                depth: Some(DepthTest { func: CompareFunc::Always, write: true }),
                ..FragmentOps::default()
            });
            let mut target = start.target();
            tri.walk(None, |bx, by, mask| general_block(&mut target, &depth_only, &tri, bx, by, mask));
        }
        let mut results = Vec::new();
        for fast in [true, false] {
            let mut fb = start.clone();
            // Twice over: the second pass meets the depths the first wrote.
            for t in tris.iter().chain(&tris) {
                let provoking: FlatColors = std::array::from_fn(|k| t[2].varyings[k]);
                let flat = flat.then_some(&provoking);
                let all = if state.texturing.is_some() { slot::TEXCOORD0 + 4 } else { slot::FOG + 1 };
                let count = if fast { kernel.varyings_needed(all) } else { all };
                let tri = Triangle::new([&t[0], &t[1], &t[2]], count, flat, true, bounds).unwrap();
                assert_eq!(
                    fast_source(&tri, state.fog.is_some()),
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
            results.push((fb.front.clone(), fb.depth_stencil.as_ref().unwrap().words.clone()));
        }
        assert!(results[0].0 == results[1].0, "colour differs: {state:?}");
        assert!(results[0].1 == results[1].1, "depth differs: {state:?}");
        let start_words = &start.depth_stencil.as_ref().unwrap().words;
        assert!(results[0].1.iter().zip(start_words).all(|(a, b)| a >> 24 == b >> 24), "stencil changed");
        if state.ops.depth.is_none_or(|d| d.func == CompareFunc::Always) {
            assert_ne!(results[0].0, start.front, "nothing drawn");
        }
    }

    /// Texture unit 0 with an 8×4 RGBA texture and its mipmaps, under MODULATE.
    fn textured(state: FragmentState, min: Filter, mag: Filter, wrap: [Wrap; 2]) -> FragmentState {
        let mut data = TextureData::new(TextureTarget::D2);
        let texels =
            (0..32u32).map(|i| [(i * 37) as u8, (i * 91) as u8, (255 - i * 5) as u8, (i * 8 + 3) as u8]);
        data.set_level(
            0,
            0,
            Some(Level {
                width: 8,
                height: 4,
                depth: 1,
                border: 0,
                internal_format: 0x1908,
                base: BaseFormat::Rgba,
                texels: Texels::Color(texels.collect()),
            }),
        );
        data.params.generate_mipmap = true;
        data.generate_mipmaps_if_asked(0, 0);
        data.params.min_filter = min;
        data.params.mag_filter = mag;
        data.params.wrap = [wrap[0], wrap[1], Wrap::Repeat];
        let sampler = Sampler::new(TextureTarget::D2, &data, 0.0).unwrap();
        let env = Env::new(&TextureEnv::default(), sampler.base_format);
        state.with_texturing(Some(Arc::new(Texturing { units: vec![UnitStage { unit: 0, sampler, env }] })))
    }

    #[test]
    fn fast_textured_loops_draw_what_the_general_loop_draws() {
        let depth = Some(DepthTest { func: CompareFunc::Lequal, write: true });
        for (min, mag) in [
            (Filter::Linear, Filter::Linear),
            (Filter::Nearest, Filter::Nearest),
            (Filter::LinearMipmapLinear, Filter::Linear),
            (Filter::NearestMipmapNearest, Filter::Linear),
            (Filter::LinearMipmapNearest, Filter::Nearest),
        ] {
            for wrap in [[Wrap::Repeat; 2], [Wrap::ClampToEdge, Wrap::MirroredRepeat]] {
                for flat in [false, true] {
                    let plain = textured(state(depth, FastBlend::Off, [true; 4]), min, mag, wrap);
                    assert!(matches!(Kernel::select(&plain), Kernel::Fast { texture: true, .. }));
                    same_pixels(&plain, flat);
                }
            }
        }
        let fog = Fog { equation: FogEquation::linear(-1.0, 8.0), color: [0.2, 0.9, 0.4] };
        let blended = textured(
            state(None, FastBlend::SourceAlpha, [true; 4]),
            Filter::Linear,
            Filter::Linear,
            [Wrap::Repeat; 2],
        );
        same_pixels(&blended.with_coloring(false, Some(fog)), false);
        // Not fast: a border-reading wrap, another environment.
        let border = textured(
            state(depth, FastBlend::Off, [true; 4]),
            Filter::Linear,
            Filter::Linear,
            [Wrap::ClampToBorder; 2],
        );
        assert_eq!(Kernel::select(&border), Kernel::General);
    }

    fn state(depth: Option<DepthTest>, blend: FastBlend, mask: [bool; 4]) -> FragmentState {
        let color = match blend {
            FastBlend::Off => ColorOp::Replace,
            FastBlend::SourceAlpha => ColorOp::Blend(Blend::source_alpha_over()),
            FastBlend::Additive => ColorOp::Blend(Blend::additive()),
        };
        FragmentState::new(mask, true, false).with_ops(FragmentOps { depth, color, ..FragmentOps::default() })
    }

    #[test]
    fn fast_loops_draw_what_the_general_loop_draws() {
        use CompareFunc::*;
        let funcs = [Never, Less, Equal, Lequal, Greater, NotEqual, Gequal, Always];
        let depths: Vec<_> = std::iter::once(None)
            .chain(funcs.iter().flat_map(|&func| [true, false].map(|write| Some(DepthTest { func, write }))))
            .collect();
        for &depth in &depths {
            for blend in [FastBlend::Off, FastBlend::SourceAlpha, FastBlend::Additive] {
                for flat in [false, true] {
                    same_pixels(&state(depth, blend, [true; 4]), flat);
                }
            }
        }
        same_pixels(&state(depths[1], FastBlend::SourceAlpha, [true, false, true, false]), false);
        same_pixels(&state(depths[1], FastBlend::Additive, [false, true, true, true]), true);
        // Fog, each equation, flat and smooth, blended or not.
        let equations = [
            FogEquation::linear(-0.5, 6.0),
            FogEquation::linear(3.0, 3.0),
            FogEquation::Exp { density: 0.3 },
            FogEquation::Exp2 { density: 0.25 },
        ];
        for equation in equations {
            for (depth, blend) in [
                (None, FastBlend::Off),
                (depths[3], FastBlend::SourceAlpha),
                (depths[5], FastBlend::Additive),
            ] {
                for flat in [false, true] {
                    let fog = Some(Fog { equation, color: [0.9, 0.4, 0.1] });
                    let fogged = state(depth, blend, [true; 4]).with_coloring(false, fog);
                    assert!(matches!(Kernel::select(&fogged), Kernel::Fast { fog: true, .. }));
                    same_pixels(&fogged, flat);
                }
            }
        }
    }

    #[test]
    fn states_beyond_the_fast_loops_take_the_general_one() {
        let fast = state(None, FastBlend::Off, [true; 4]);
        assert_eq!(
            Kernel::select(&fast),
            Kernel::Fast { depth: FastDepth::Off, blend: FastBlend::Off, fog: false, texture: false }
        );
        let greater =
            state(Some(DepthTest { func: CompareFunc::Greater, write: true }), FastBlend::Off, [true; 4]);
        assert_eq!(
            Kernel::select(&greater),
            Kernel::Fast {
                depth: FastDepth::Test { write: true },
                blend: FastBlend::Off,
                fog: false,
                texture: false
            }
        );
        let alpha_tested = FragmentState {
            ops: FragmentOps {
                alpha: Some(crate::pipeline::fragment_ops::AlphaTest {
                    func: CompareFunc::Greater,
                    reference: 9,
                }),
                ..fast.ops
            },
            ..fast.clone()
        };
        assert_eq!(Kernel::select(&alpha_tested), Kernel::General);
        assert_eq!(Kernel::select(&fast.clone().with_coloring(true, None)), Kernel::General);
        let both = FragmentState { back: true, ..fast.clone() };
        assert_eq!(Kernel::select(&both), Kernel::General);
        let mut additive = state(None, FastBlend::SourceAlpha, [true; 4]);
        if let ColorOp::Blend(b) = &mut additive.ops.color {
            b.dst_rgb = BlendFactor::One;
        }
        assert_eq!(Kernel::select(&additive), Kernel::General);
    }
}
