//! Polygon rasterization (GL 2.1 §3.5.1) of triangles: set-up once per triangle, then a
//! walk over 8×8 pixel blocks that hands the fragment core each block's coverage mask.
//!
//! **Coverage.** Window coordinates snap to a fixed-point grid of [`SUBPIXEL_BITS`]
//! fractional bits (1/256 pixel, as llvmpipe). A pixel is covered when its centre lies
//! inside all three edges, evaluated exactly with integer edge functions
//! `E_ab(p) = (b − a) × (p − a)` (i64). A centre exactly on an edge belongs to the
//! triangle only if that edge is a *bottom* or *left* edge in GL's y-up window
//! coordinates — [`is_bottom_left`] — so two triangles sharing an edge cover each pixel
//! on it exactly once. (This is the usual "top-left" rule of a y-down framebuffer seen
//! from GL's y-up side; it is the rule Mesa's llvmpipe applies to OSMesa buffers.)
//!
//! **Blocks.** [`Triangle::walk`] visits the [`BLOCK`] × [`BLOCK`] blocks aligned to
//! multiples of 8 in window coordinates that the triangle's box (clipped to the
//! fragment rectangle) touches. Each edge function is evaluated once at the block's
//! corner: a block wholly outside an edge is skipped, an edge wholly inside needs no
//! test, and only the edges crossing the block are tested per pixel. The result is a
//! 64-bit mask, bit `8·ly + lx` for pixel (bx + lx, by + ly). The fragment core
//! (`pipeline::quad`) shades the block as 2×2 quads.
//!
//! **Interpolation.** Every attribute is a [`Plane`] `a(x, y) = (c + ∂a/∂y·Δy) + ∂a/∂x·Δx`
//! over the integer pixel offsets (Δx, Δy) from the pixel holding the first vertex,
//! set up once per triangle (in f64, stored in f32). Depth is linear in window space
//! (§3.5.1, `z = Σ λᵢ zᵢ`). Varyings interpolate perspective-correctly (eq. 3.9): the
//! planes hold vᵢ/wᵢ and 1/wᵢ, and each fragment takes one reciprocal,
//! `v = plane(v/w) · 1/plane(1/w)`; a triangle whose three w are equal (2D and
//! orthographic drawing) is affine and interpolates vᵢ directly. A fragment's values are
//! a function of the triangle and the pixel alone — never of the block, tile or rectangle
//! that produced it — which is what keeps the binned back end bit-identical to the
//! immediate one and a scalar evaluation equal to a lane-wise one.

use super::{FLAT_VARYINGS, FlatColors, Fragment, Quad};
use crate::pipeline::clear::PixelRect;
use crate::pipeline::vertex::{MAX_VARYINGS, Varyings};
use crate::pipeline::viewport::WindowVertex;

/// Fractional bits of the window-coordinate grid.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: f32 = (1 << SUBPIXEL_BITS) as f32;
const HALF: i64 = 1 << (SUBPIXEL_BITS - 1);

/// Edge of a rasterization block, in pixels. Tiles (`bins::TILE`) are multiples of it,
/// so a block never straddles two tiles.
pub const BLOCK: usize = 8;

/// `v` on the fixed-point grid, rounded to nearest (halves away from zero, as
/// `f32::round`, without its library call on baseline x86-64).
///
/// Clipped coordinates lie within the viewport, but NaN and infinite inputs survive
/// clipping as NaN or ±∞ window coordinates (GL leaves those pixels undefined): NaN snaps
/// to 0 (the cast) and anything beyond ±[`SNAP_LIMIT`] to the limit, so that the edge
/// functions' differences and products (below 2^30 and 2^61) never overflow an i64.
#[inline]
fn snap(v: f32) -> i64 {
    let t = v * ONE;
    // From 2^23 on every f32 is an integer already (and adding ½ would round).
    if t.abs() >= (1 << 23) as f32 {
        t.clamp(-SNAP_LIMIT, SNAP_LIMIT) as i64
    } else {
        (t + 0.5f32.copysign(t)) as i64
    }
}

/// The largest magnitude of a snapped coordinate: 2^21 pixels, far beyond any viewport
/// (whose origin the transformation bounds, `viewport::VIEWPORT_BOUNDS`).
const SNAP_LIMIT: f32 = (1u64 << 29) as f32;

/// The tie rule for an edge a → b of a counter-clockwise triangle (interior on the left)
/// in GL's y-up window coordinates: *bottom* edges are horizontal with the interior
/// above (they run towards +x); *left* edges have the interior on their right in x (they
/// run downwards, towards −y).
pub fn is_bottom_left(dx: i64, dy: i64) -> bool {
    dy < 0 || (dy == 0 && dx > 0)
}

/// What triangle set-up reads of a vertex: its window position, 1/w and leading
/// varyings. A [`WindowVertex`], a vertex packed by set-up or the binned back end
/// ([`PackedVertex`]), or one of those with its depth offset ([`OffsetVertex`]).
pub trait TriangleVertex {
    fn x(&self) -> f32;
    fn y(&self) -> f32;
    fn z(&self) -> f32;
    fn inv_w(&self) -> f32;
    /// The leading varyings it holds: at least as many as set-up is asked for.
    fn varyings(&self) -> &[f32];
}

impl TriangleVertex for WindowVertex {
    fn x(&self) -> f32 {
        self.x
    }
    fn y(&self) -> f32 {
        self.y
    }
    fn z(&self) -> f32 {
        self.z
    }
    fn inv_w(&self) -> f32 {
        self.inv_w
    }
    fn varyings(&self) -> &[f32] {
        &self.varyings
    }
}

/// A vertex as x, y, z, 1/w and then its varyings, in one slice.
#[derive(Debug, Clone, Copy)]
pub struct PackedVertex<'a>(pub &'a [f32]);

/// Floats a packed vertex keeps before its varyings: x, y, z, 1/w.
pub const PACKED_HEADER: usize = 4;

impl TriangleVertex for PackedVertex<'_> {
    fn x(&self) -> f32 {
        self.0[0]
    }
    fn y(&self) -> f32 {
        self.0[1]
    }
    fn z(&self) -> f32 {
        self.0[2]
    }
    fn inv_w(&self) -> f32 {
        self.0[3]
    }
    fn varyings(&self) -> &[f32] {
        &self.0[PACKED_HEADER..]
    }
}

/// A vertex as its window x, y, z and 1/w and a slice of its varyings (the vertex
/// stage's packed output), not copied together.
#[derive(Debug, Clone, Copy)]
pub struct WindowParts<'a> {
    pub header: [f32; PACKED_HEADER],
    pub varyings: &'a [f32],
}

impl TriangleVertex for WindowParts<'_> {
    fn x(&self) -> f32 {
        self.header[0]
    }
    fn y(&self) -> f32 {
        self.header[1]
    }
    fn z(&self) -> f32 {
        self.header[2]
    }
    fn inv_w(&self) -> f32 {
        self.header[3]
    }
    fn varyings(&self) -> &[f32] {
        self.varyings
    }
}

/// A vertex with polygon offset `dz` added to its depth, clamped to [0, 1] (GL 2.1
/// §3.5.5; Mesa clamps per vertex).
#[derive(Debug, Clone, Copy)]
pub struct OffsetVertex<'a, V> {
    pub vertex: &'a V,
    pub dz: f32,
}

impl<V: TriangleVertex> TriangleVertex for OffsetVertex<'_, V> {
    fn x(&self) -> f32 {
        self.vertex.x()
    }
    fn y(&self) -> f32 {
        self.vertex.y()
    }
    fn z(&self) -> f32 {
        (self.vertex.z() + self.dz).clamp(0.0, 1.0)
    }
    fn inv_w(&self) -> f32 {
        self.vertex.inv_w()
    }
    fn varyings(&self) -> &[f32] {
        self.vertex.varyings()
    }
}

/// An attribute linear in window space over integer pixel offsets from the triangle's
/// origin pixel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Plane {
    /// The value at the centre of the origin pixel.
    pub c: f32,
    pub dx: f32,
    pub dy: f32,
}

impl Plane {
    /// The value at offset (fx, fy) (integers held exactly in f32). Every evaluation,
    /// scalar or lane-wise, uses this expression in this order: the row part first, so
    /// the fragment core can hoist each part out of its loops ([`Plane::row`],
    /// [`Plane::column`]) and add them per span.
    #[inline(always)]
    pub fn at(&self, fx: f32, fy: f32) -> f32 {
        self.row(fy) + self.column(fx)
    }

    /// The part of [`Plane::at`] that depends on the row.
    #[inline(always)]
    pub fn row(&self, fy: f32) -> f32 {
        self.c + self.dy * fy
    }

    /// The part of [`Plane::at`] that depends on the column.
    #[inline(always)]
    pub fn column(&self, fx: f32) -> f32 {
        self.dx * fx
    }
}

/// One edge function: `E(x, y) = at_origin + x·step_x + y·step_y` at the centre of
/// window pixel (x, y); the pixel is inside when `E + bias > 0`.
#[derive(Debug, Clone, Copy, Default)]
struct Edge {
    at_origin: i64,
    step_x: i64,
    step_y: i64,
    bias: i64,
}

impl Edge {
    #[inline]
    fn at(&self, x: i64, y: i64) -> i64 {
        self.at_origin + x * self.step_x + y * self.step_y
    }

    /// The least and greatest `E + bias` over the pixel centres of the block at (x, y).
    #[inline(always)]
    fn range_over_block(&self, x: i64, y: i64) -> (i64, i64) {
        let e = self.at(x, y) + self.bias;
        let span = (BLOCK - 1) as i64;
        let (sx, sy) = (self.step_x * span, self.step_y * span);
        (e + sx.min(0) + sy.min(0), e + sx.max(0) + sy.max(0))
    }

    /// The coverage bits of this edge over rows `rows` of the block at (x, y), whose
    /// `E + bias` runs from `lo` to `hi` ([`Edge::range_over_block`]), for edges too
    /// long for [`EdgeRows`]' 32-bit lanes.
    #[inline(never)]
    fn wide_mask_over_block(&self, x: i64, y: i64, rows: std::ops::Range<usize>) -> u64 {
        let corner = self.at(x, y) + self.bias;
        let mut mask = 0u64;
        let mut row = corner + rows.start as i64 * self.step_y;
        for ly in rows {
            let mut e = row;
            for lx in 0..BLOCK {
                mask |= ((e > 0) as u64) << (ly * BLOCK + lx);
                e += self.step_x;
            }
            row += self.step_y;
        }
        mask
    }
}

/// Up to three edges crossing one block, tested together in 32-bit lanes: each edge's
/// `E + bias` at the block's corner and its steps. Valid when every value over the block
/// lies within ±2^30 (edges shorter than about 1000 pixels), so no lane overflows.
struct EdgeRows {
    corner: [i32; 3],
    step_x: [i32; 3],
    step_y: [i32; 3],
    count: usize,
}

/// Every `E + bias` over a block within ±LANE_LIMIT fits [`EdgeRows`]' lanes.
const LANE_LIMIT: i64 = 1 << 30;

impl EdgeRows {
    /// The pixels of rows `rows` inside every edge: bit `8·ly + lx`.
    #[inline(always)]
    fn mask(&self, rows: std::ops::Range<usize>) -> u64 {
        match self.count {
            1 => self.mask_of::<1>(rows),
            2 => self.mask_of::<2>(rows),
            _ => self.mask_of::<3>(rows),
        }
    }

    /// Each row of 8 pixels as two 4-lane halves: add the row step, compare with 0, AND
    /// over the edges, then one sign-bit gather per half (SSE2, baseline on x86-64).
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    #[inline(always)]
    fn mask_of<const N: usize>(&self, rows: std::ops::Range<usize>) -> u64 {
        // SAFETY: the intrinsics need SSE2 alone, which this build targets (cfg above).
        unsafe { self.mask_of_sse2::<N>(rows) }
    }

    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    #[target_feature(enable = "sse2")]
    #[inline]
    fn mask_of_sse2<const N: usize>(&self, rows: std::ops::Range<usize>) -> u64 {
        use std::arch::x86_64::*;
        let zero = _mm_setzero_si128();
        let mut lo = [zero; N];
        let mut hi = [zero; N];
        let mut step = [zero; N];
        for e in 0..N {
            let (c, sx, sy) = (self.corner[e], self.step_x[e], self.step_y[e]);
            let first = c.wrapping_add((rows.start as i32).wrapping_mul(sy));
            lo[e] = _mm_add_epi32(_mm_set1_epi32(first), _mm_set_epi32(3 * sx, 2 * sx, sx, 0));
            hi[e] = _mm_add_epi32(lo[e], _mm_set1_epi32(4 * sx));
            step[e] = _mm_set1_epi32(sy);
        }
        let mut mask = 0u64;
        for ly in rows {
            let (mut in_lo, mut in_hi) = (_mm_set1_epi32(-1), _mm_set1_epi32(-1));
            for e in 0..N {
                in_lo = _mm_and_si128(in_lo, _mm_cmpgt_epi32(lo[e], zero));
                in_hi = _mm_and_si128(in_hi, _mm_cmpgt_epi32(hi[e], zero));
                lo[e] = _mm_add_epi32(lo[e], step[e]);
                hi[e] = _mm_add_epi32(hi[e], step[e]);
            }
            let bits =
                _mm_movemask_ps(_mm_castsi128_ps(in_lo)) | (_mm_movemask_ps(_mm_castsi128_ps(in_hi)) << 4);
            mask |= (bits as u64) << (ly * BLOCK);
        }
        mask
    }

    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    #[inline(always)]
    fn mask_of<const N: usize>(&self, rows: std::ops::Range<usize>) -> u64 {
        self.mask_of_portable::<N>(rows)
    }

    /// [`EdgeRows::mask_of`] in plain Rust: the form for targets without SSE2, and the
    /// reference the SSE2 form is tested against.
    #[cfg_attr(all(target_arch = "x86_64", target_feature = "sse2"), allow(dead_code))]
    fn mask_of_portable<const N: usize>(&self, rows: std::ops::Range<usize>) -> u64 {
        let mut mask = 0u64;
        for ly in rows {
            let mut bits = 0xFFu64;
            for e in 0..N {
                let row = self.corner[e] + ly as i32 * self.step_y[e];
                let mut edge_bits = 0u64;
                for lx in 0..BLOCK {
                    edge_bits |= ((row + lx as i32 * self.step_x[e] > 0) as u64) << lx;
                }
                bits &= edge_bits;
            }
            mask |= bits << (ly * BLOCK);
        }
        mask
    }
}

/// A triangle after set-up: its edges, the rectangle it may produce fragments in, and
/// the planes of depth, 1/w and the varyings.
#[derive(Debug, Clone)]
pub struct Triangle {
    edges: [Edge; 3],
    /// The pixels of the triangle's box inside the caller's rectangle.
    pub rect: PixelRect,
    /// The origin pixel of the planes (the one holding the first vertex).
    pub origin: (i64, i64),
    pub z: Plane,
    /// `None`: affine (equal w at the three vertices), the varying planes hold the
    /// values themselves; else the plane of 1/w, and the varying planes hold v/w.
    pub inv_w: Option<Plane>,
    /// The first [`Triangle::varying_count`] varyings' planes.
    pub varyings: [Plane; MAX_VARYINGS],
    pub varying_count: usize,
    /// Flat shading: the provoking vertex's colours replace the interpolated ones.
    pub flat: Option<FlatColors>,
    pub front_facing: bool,
}

impl Default for Triangle {
    /// Storage for [`Triangle::set_up`]: nothing to draw.
    fn default() -> Self {
        Triangle {
            edges: [Edge::default(); 3],
            rect: PixelRect { x0: 0, y0: 0, x1: 0, y1: 0 },
            origin: (0, 0),
            z: Plane::default(),
            inv_w: None,
            varyings: [Plane::default(); MAX_VARYINGS],
            varying_count: 0,
            flat: None,
            front_facing: true,
        }
    }
}

impl Triangle {
    /// Sets up triangle (v0, v1, v2), either orientation, for fragments inside
    /// `bounds`, with planes for its first `count` varyings; `None` when it is
    /// degenerate or covers no pixel centre of `bounds`' box.
    pub fn new<V: TriangleVertex>(
        v: [&V; 3],
        count: usize,
        flat: Option<&FlatColors>,
        front_facing: bool,
        bounds: PixelRect,
    ) -> Option<Self> {
        let mut triangle = Triangle::default();
        triangle.set_up(v, count, flat, front_facing, bounds).then_some(triangle)
    }

    /// [`Triangle::new`] into this triangle's storage (the drawing path reuses one per
    /// back end or tile row, so a set-up writes only the planes it needs): false, and
    /// the triangle unusable, when there is nothing to draw.
    #[inline]
    pub fn set_up<V: TriangleVertex>(
        &mut self,
        v: [&V; 3],
        count: usize,
        flat: Option<&FlatColors>,
        front_facing: bool,
        bounds: PixelRect,
    ) -> bool {
        // Plain array expressions: `[T; 3]::map` is not always inlined, and this runs
        // once per triangle and tile.
        let snapped = |v: &V| (snap(v.x()), snap(v.y()));
        let p = [snapped(v[0]), snapped(v[1]), snapped(v[2])];
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0);
        if area == 0 {
            return false;
        }
        // Walk a counter-clockwise order so "inside" is E > 0 on every edge.
        let order = if area > 0 { [0, 1, 2] } else { [0, 2, 1] };
        let (p, v) = ([p[order[0]], p[order[1]], p[order[2]]], [v[order[0]], v[order[1]], v[order[2]]]);

        // Pixel box of the triangle, clipped to `bounds` (centres at x + ½).
        let min_x = p[0].0.min(p[1].0).min(p[2].0);
        let max_x = p[0].0.max(p[1].0).max(p[2].0);
        let min_y = p[0].1.min(p[1].1).min(p[2].1);
        let max_y = p[0].1.max(p[1].1).max(p[2].1);
        // ⌈(c − ½)/ONE⌉ and ⌊(c − ½)/ONE⌋ in integers (the shift floors).
        let to_pixel_lo = |c: i64| -((HALF - c) >> SUBPIXEL_BITS);
        let to_pixel_hi = |c: i64| (c - HALF) >> SUBPIXEL_BITS;
        let x0 = to_pixel_lo(min_x).max(bounds.x0 as i64);
        let x1 = to_pixel_hi(max_x).min(bounds.x1 as i64 - 1);
        let y0 = to_pixel_lo(min_y).max(bounds.y0 as i64);
        let y1 = to_pixel_hi(max_y).min(bounds.y1 as i64 - 1);
        if x0 > x1 || y0 > y1 {
            return false;
        }
        let rect = PixelRect { x0: x0 as usize, y0: y0 as usize, x1: x1 as usize + 1, y1: y1 as usize + 1 };

        // Edge i runs from p[i] to p[i+1]. The tie rule is a bias: E + bias > 0 with
        // bias 1 on bottom-left edges (E ≥ 0) and 0 otherwise.
        let edge = |i: usize| {
            let (a, b) = (p[i], p[(i + 1) % 3]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            Edge {
                at_origin: dx * (HALF - a.1) - dy * (HALF - a.0),
                step_x: -dy << SUBPIXEL_BITS,
                step_y: dx << SUBPIXEL_BITS,
                bias: is_bottom_left(dx, dy) as i64,
            }
        };
        self.edges = [edge(0), edge(1), edge(2)];
        self.rect = rect;

        // Planes over offsets from the origin pixel, in pixel units relative to p[0].
        let origin = (p[0].0 >> SUBPIXEL_BITS, p[0].1 >> SUBPIXEL_BITS);
        self.origin = origin;
        let rel = |q: (i64, i64)| ((q.0 - p[0].0) as f64 / ONE as f64, (q.1 - p[0].1) as f64 / ONE as f64);
        let ((x1r, y1r), (x2r, y2r)) = (rel(p[1]), rel(p[2]));
        let inv_area = 1.0 / (x1r * y2r - x2r * y1r);
        let centre = rel((origin.0 * ONE as i64 + HALF, origin.1 * ONE as i64 + HALF));
        let plane = |a: [f64; 3]| {
            let (d1, d2) = (a[1] - a[0], a[2] - a[0]);
            let dx = (d1 * y2r - d2 * y1r) * inv_area;
            let dy = (d2 * x1r - d1 * x2r) * inv_area;
            Plane { c: (a[0] + dx * centre.0 + dy * centre.1) as f32, dx: dx as f32, dy: dy as f32 }
        };
        let each = |f: &dyn Fn(&V) -> f64| [f(v[0]), f(v[1]), f(v[2])];
        self.z = plane(each(&|v| v.z() as f64));
        let affine = v[0].inv_w() == v[1].inv_w() && v[0].inv_w() == v[2].inv_w();
        self.inv_w = (!affine).then(|| plane(each(&|v| v.inv_w() as f64)));
        let varying_count = count.min(MAX_VARYINGS);
        let attributes = [v[0].varyings(), v[1].varyings(), v[2].varyings()];
        // A vertex holding fewer varyings than asked (never, by construction) reads 0.
        let varying = |i: usize, k: usize| attributes[i].get(k).copied().unwrap_or(0.0) as f64;
        for (k, out) in self.varyings.iter_mut().enumerate().take(varying_count) {
            *out = if affine {
                plane([varying(0, k), varying(1, k), varying(2, k)])
            } else {
                let w = |i: usize| varying(i, k) * v[i].inv_w() as f64;
                plane([w(0), w(1), w(2)])
            };
        }
        self.varying_count = varying_count;
        self.flat = flat.copied();
        self.front_facing = front_facing;
        true
    }

    /// Visits every block holding a covered pixel of `rect`, bottom row of blocks first,
    /// with its corner pixel and its coverage mask (bit `8·ly + lx`), the polygon stipple
    /// (rows bottom-up, bit x = column x, anchored at the window origin, §3.5.2) applied
    /// when given.
    pub fn walk(&self, stipple: Option<&[u32; 32]>, mut block: impl FnMut(usize, usize, u64)) {
        let r = self.rect;
        let mut by = r.y0 & !(BLOCK - 1);
        while by < r.y1 {
            let row_range = r.y0.saturating_sub(by)..(r.y1 - by).min(BLOCK);
            let rows = rows_mask(row_range.start, row_range.end);
            let mut bx = r.x0 & !(BLOCK - 1);
            while bx < r.x1 {
                let columns = columns_mask(r.x0.saturating_sub(bx), (r.x1 - bx).min(BLOCK));
                let mut mask = rows & columns;
                // Each edge's range over the block: wholly outside rejects the block,
                // wholly inside needs no test, crossing edges are tested per pixel.
                let mut crossing = EdgeRows { corner: [0; 3], step_x: [0; 3], step_y: [0; 3], count: 0 };
                for edge in &self.edges {
                    let (lo, hi) = edge.range_over_block(bx as i64, by as i64);
                    if hi <= 0 {
                        mask = 0;
                        break;
                    }
                    if lo <= 0 {
                        if lo >= -LANE_LIMIT && hi < LANE_LIMIT {
                            let n = crossing.count;
                            crossing.corner[n] = (edge.at(bx as i64, by as i64) + edge.bias) as i32;
                            crossing.step_x[n] = edge.step_x as i32;
                            crossing.step_y[n] = edge.step_y as i32;
                            crossing.count += 1;
                        } else {
                            mask &= edge.wide_mask_over_block(bx as i64, by as i64, row_range.clone());
                        }
                    }
                }
                if mask != 0 && crossing.count > 0 {
                    mask &= crossing.mask(row_range.clone());
                }
                if let (Some(pattern), true) = (stipple, mask != 0) {
                    mask &= stipple_mask(pattern, bx, by);
                }
                if mask != 0 {
                    block(bx, by, mask);
                }
                bx += BLOCK;
            }
            by += BLOCK;
        }
    }

    /// The offsets (fx, fy) of window pixel (x, y) from the origin pixel.
    #[inline(always)]
    pub fn offsets(&self, x: usize, y: usize) -> (f32, f32) {
        ((x as i64 - self.origin.0) as f32, (y as i64 - self.origin.1) as f32)
    }

    /// Calls `emit` with the fragment of each pixel of `mask` (bit `8·ly + lx`) in the
    /// block at (bx, by), lowest bit first: depth and varyings evaluated one pixel at a
    /// time, the scalar form of the fragment core's lane-wise evaluation.
    pub fn block_fragments(&self, bx: usize, by: usize, mask: u64, mut emit: impl FnMut(&Fragment)) {
        let mut f =
            Fragment { x: 0, y: 0, z: 0.0, varyings: [0.0; MAX_VARYINGS], front_facing: self.front_facing };
        for bit in BitIter(mask) {
            let (x, y) = (bx + bit % BLOCK, by + bit / BLOCK);
            let (fx, fy) = self.offsets(x, y);
            (f.x, f.y, f.z) = (x, y, self.z.at(fx, fy));
            self.varyings_at(x, y, &mut f.varyings);
            emit(&f);
        }
    }

    /// The covered pixels of the block at (bx, by) (mask bit `8·ly + lx`) as the 2×2
    /// quads that hold any of them (`raster::Quad`), the block's lower quad row first.
    /// Each pixel's depth and varyings are those [`Triangle::block_fragments`] gives
    /// it; the helper lanes get theirs only with `helpers` (a draw that takes
    /// differences across the quad), else they hold stale values.
    pub fn block_quads(&self, bx: usize, by: usize, mask: u64, helpers: bool, mut emit: impl FnMut(&Quad)) {
        let mut q = Quad {
            x: 0,
            y: 0,
            mask: 0,
            z: [0.0; 4],
            varyings: [[0.0; MAX_VARYINGS]; 4],
            front_facing: self.front_facing,
        };
        for qy in 0..BLOCK / 2 {
            let rows = mask >> (2 * qy * BLOCK);
            if rows & 0xFFFF == 0 {
                continue;
            }
            for qx in 0..BLOCK / 2 {
                let bits = rows >> (2 * qx);
                let lanes = (bits & 0b11) | (bits >> (BLOCK - 2) & 0b1100);
                if lanes == 0 {
                    continue;
                }
                (q.x, q.y, q.mask) = (bx + 2 * qx, by + 2 * qy, lanes as u8);
                for lane in (0..4).filter(|l| helpers || lanes & (1 << l) != 0) {
                    let (x, y) = (q.x + lane % 2, q.y + lane / 2);
                    let (fx, fy) = self.offsets(x, y);
                    q.z[lane] = self.z.at(fx, fy);
                    self.varyings_at(x, y, &mut q.varyings[lane]);
                }
                emit(&q);
            }
        }
    }

    /// The interpolated varyings of the fragment at window pixel (x, y): the scalar
    /// form of the fragment core's lane-wise evaluation, value for value.
    pub fn varyings_at(&self, x: usize, y: usize, out: &mut Varyings) {
        let (fx, fy) = self.offsets(x, y);
        let count = self.varying_count.min(MAX_VARYINGS);
        match self.inv_w {
            None => {
                for (o, plane) in out.iter_mut().zip(&self.varyings[..count]) {
                    *o = plane.at(fx, fy);
                }
            }
            Some(inv_w) => {
                let w = 1.0 / inv_w.at(fx, fy);
                for (o, plane) in out.iter_mut().zip(&self.varyings[..count]) {
                    *o = plane.at(fx, fy) * w;
                }
            }
        }
        if let Some(provoking) = &self.flat {
            out[..FLAT_VARYINGS].copy_from_slice(provoking);
        }
    }
}

/// Bits of the block rows [from, to).
#[inline]
fn rows_mask(from: usize, to: usize) -> u64 {
    if to <= from {
        return 0;
    }
    let ones = |n: usize| if n >= BLOCK { u64::MAX } else { (1u64 << (n * BLOCK)) - 1 };
    ones(to) & !ones(from)
}

/// Bits of the block columns [from, to), in every row.
#[inline]
fn columns_mask(from: usize, to: usize) -> u64 {
    if to <= from {
        return 0;
    }
    let row = ((1u64 << to) - 1) & !((1u64 << from) - 1);
    row * 0x0101_0101_0101_0101
}

/// The polygon stipple's bits over the block at (bx, by), bx a multiple of 8.
#[inline]
fn stipple_mask(pattern: &[u32; 32], bx: usize, by: usize) -> u64 {
    let mut mask = 0u64;
    for ly in 0..BLOCK {
        let bits = (pattern[(by + ly) % 32] >> (bx % 32)) & 0xFF;
        mask |= (bits as u64) << (ly * BLOCK);
    }
    mask
}

/// Rasterizes triangle (v0, v1, v2) fragment by fragment — the per-fragment form, for
/// tests and tools; drawing goes through the fragment core's blocks. Emits
/// (x, y, z, varyings) for each covered pixel centre inside `bounds`, block by block.
pub fn fragments(
    v: [&WindowVertex; 3],
    count: usize,
    flat: Option<&FlatColors>,
    bounds: PixelRect,
    mut emit: impl FnMut(usize, usize, f32, &Varyings),
) {
    let Some(tri) = Triangle::new(v, count, flat, true, bounds) else { return };
    tri.walk(None, |bx, by, mask| tri.block_fragments(bx, by, mask, |f| emit(f.x, f.y, f.z, &f.varyings)));
}

/// The set bits of a mask, lowest first.
struct BitIter(u64);

impl Iterator for BitIter {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        if self.0 == 0 {
            return None;
        }
        let bit = self.0.trailing_zeros() as usize;
        self.0 &= self.0 - 1;
        Some(bit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32, c: f32) -> WindowVertex {
        let mut varyings = [0.0; MAX_VARYINGS];
        varyings[0] = c;
        WindowVertex { x, y, z: 0.5, inv_w: 1.0, varyings, edge_flag: true }
    }

    fn coverage(tris: &[[WindowVertex; 3]], size: usize) -> Vec<u32> {
        let mut hits = vec![0u32; size * size];
        let bounds = PixelRect { x0: 0, y0: 0, x1: size, y1: size };
        for t in tris {
            fragments([&t[0], &t[1], &t[2]], 1, None, bounds, |x, y, _, _| hits[y * size + x] += 1);
        }
        hits
    }

    /// The reference coverage: every pixel centre of the box tested on its own.
    fn covers(t: &[WindowVertex; 3], x: usize, y: usize) -> bool {
        let p = t.each_ref().map(|v| (snap(v.x), snap(v.y)));
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0);
        let p = if area > 0 { p } else { [p[0], p[2], p[1]] };
        let c = (x as i64 * 256 + HALF, y as i64 * 256 + HALF);
        (0..3).all(|i| {
            let (a, b) = (p[i], p[(i + 1) % 3]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let e = dx * (c.1 - a.1) - dy * (c.0 - a.0);
            e + is_bottom_left(dx, dy) as i64 > 0
        }) && area != 0
    }

    #[test]
    fn shared_edges_are_covered_exactly_once() {
        // A square split along its diagonal, both windings, edges through pixel centres.
        let (a, b, c, d) = (wv(0.5, 0.5, 0.0), wv(6.5, 0.5, 0.0), wv(6.5, 6.5, 0.0), wv(0.5, 6.5, 0.0));
        let hits = coverage(&[[a, b, c], [a, d, c]], 8);
        assert!(hits.iter().all(|&h| h <= 1), "{hits:?}");
        // The square [0.5, 6.5)² holds 6×6 centres: each covered once, its bottom row
        // and left column included, its top row and right column not (as Mesa).
        assert_eq!(hits.iter().sum::<u32>(), 36);
        assert_eq!((hits[0], hits[6], hits[6 * 8]), (1, 0, 0));
        // A fan around a centre point through arbitrary sub-pixel positions.
        let centre = wv(3.3, 3.7, 0.0);
        let ring = [wv(0.1, 0.2, 0.0), wv(7.3, 0.9, 0.0), wv(7.8, 7.1, 0.0), wv(0.4, 7.9, 0.0)];
        let tris: Vec<_> = (0..4).map(|i| [centre, ring[i], ring[(i + 1) % 4]]).collect();
        assert!(coverage(&tris, 8).iter().all(|&h| h <= 1));
    }

    #[test]
    fn block_walk_covers_exactly_the_pixels_a_per_pixel_test_covers() {
        // Triangles of every size and slant, some crossing block and window edges,
        // against each pixel centre tested alone; in a rectangle that cuts blocks.
        let mut seed = 12345u32;
        let mut next = move |range: f32| {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1 << 24) as f32 * range - 4.0
        };
        let bounds = PixelRect { x0: 3, y0: 2, x1: 45, y1: 37 };
        for n in 0..300 {
            let range = if n % 3 == 0 { 8.0 } else { 56.0 };
            let t = [
                wv(next(range), next(range), 0.0),
                wv(next(range), next(range), 0.0),
                wv(next(range), next(range), 0.0),
            ];
            let mut got = vec![false; 64 * 64];
            fragments([&t[0], &t[1], &t[2]], 0, None, bounds, |x, y, _, _| {
                assert!(!got[y * 64 + x], "pixel ({x}, {y}) twice");
                got[y * 64 + x] = true;
            });
            for y in 0..64 {
                for x in 0..64 {
                    let inside = (bounds.x0..bounds.x1).contains(&x) && (bounds.y0..bounds.y1).contains(&y);
                    assert_eq!(got[y * 64 + x], inside && covers(&t, x, y), "triangle {n} pixel ({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn lane_edge_masks_match_the_plain_form() {
        let mut seed = 7u32;
        let mut next = move |range: i32| {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 4) as i32 % range
        };
        let mut seen = 0u64;
        for _ in 0..20_000 {
            // Steps up to 2^20 and corners near 0, as edges crossing a block have.
            let step = |next: &mut dyn FnMut(i32) -> i32| next(1 << 21) - (1 << 20);
            let edges = EdgeRows {
                corner: [0; 3].map(|_| next(1 << 23) - (1 << 22)),
                step_x: [0; 3].map(|_| step(&mut next)),
                step_y: [0; 3].map(|_| step(&mut next)),
                count: 1 + next(3) as usize,
            };
            let from = next(8) as usize;
            let rows = from..from + next(9 - from as i32) as usize;
            let expected = match edges.count {
                1 => edges.mask_of_portable::<1>(rows.clone()),
                2 => edges.mask_of_portable::<2>(rows.clone()),
                _ => edges.mask_of_portable::<3>(rows.clone()),
            };
            assert_eq!(edges.mask(rows), expected);
            seen |= expected;
        }
        assert_eq!(seen, u64::MAX, "every bit is exercised");
    }

    #[test]
    fn long_edges_take_the_64_bit_test_and_cover_the_same_pixels() {
        // Edges thousands of pixels long: their values over a block pass 2^30.
        let mut seed = 99u32;
        let mut next = move || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1 << 24) as f32 * 6000.0 - 1000.0
        };
        let bounds = PixelRect { x0: 2000, y0: 1500, x1: 2064, y1: 1564 };
        let mut covered = 0;
        for n in 0..200 {
            let mut t = [wv(next(), next(), 0.0), wv(next(), next(), 0.0), wv(next(), next(), 0.0)];
            // Every other triangle is pinned to pass through the window.
            if n % 2 == 0 {
                t[0] = wv(2031.3, 1529.7, 0.0);
            }
            let mut got = vec![false; 64 * 64];
            fragments([&t[0], &t[1], &t[2]], 0, None, bounds, |x, y, _, _| {
                got[(y - 1500) * 64 + (x - 2000)] = true;
            });
            for y in 1500..1564 {
                for x in 2000..2064 {
                    assert_eq!(
                        got[(y - 1500) * 64 + (x - 2000)],
                        covers(&t, x, y),
                        "triangle {n} ({x}, {y})"
                    );
                    covered += covers(&t, x, y) as usize;
                }
            }
        }
        assert!(covered > 64 * 64 * 20, "the test covers too little: {covered}");
    }

    #[test]
    fn varyings_interpolate_and_degenerates_vanish() {
        let bounds = PixelRect { x0: 0, y0: 0, x1: 4, y1: 4 };
        let (a, b, c) = (wv(0.0, 0.0, 0.0), wv(4.0, 0.0, 1.0), wv(0.0, 4.0, 0.0));
        let mut seen = Vec::new();
        fragments([&a, &b, &c], 1, None, bounds, |x, y, _, v| seen.push((x, y, v[0])));
        let (_, _, v) = seen.iter().find(|s| s.0 == 1 && s.1 == 0).unwrap();
        assert!((v - 1.5 / 4.0).abs() < 1e-6);
        let mut none = 0;
        fragments([&a, &b, &wv(2.0, 0.0, 0.0)], 1, None, bounds, |_, _, _, _| none += 1);
        assert_eq!(none, 0);
    }

    #[test]
    fn quads_hold_the_covered_pixels_with_their_helpers() {
        // A perspective triangle over several blocks: its quads cover exactly the
        // pixels the per-fragment walk covers, each with the same depth and varyings,
        // and every lane (covered or helper) holds its own pixel's values.
        let bounds = PixelRect { x0: 0, y0: 0, x1: 40, y1: 40 };
        let (a, mut b, c) = (wv(1.3, 0.7, 0.0), wv(37.2, 5.1, 1.0), wv(6.6, 38.9, 0.25));
        b.inv_w = 0.4;
        b.z = 0.9;
        let tri = Triangle::new([&a, &b, &c], 1, None, true, bounds).unwrap();
        let mut from_fragments = Vec::new();
        let mut from_quads = Vec::new();
        let mut helpers = 0;
        tri.walk(None, |bx, by, mask| {
            tri.block_fragments(bx, by, mask, |f| from_fragments.push((f.x, f.y, f.z, f.varyings[0])));
            tri.block_quads(bx, by, mask, true, |q| {
                assert!(q.x % 2 == 0 && q.y % 2 == 0 && q.mask != 0 && q.mask < 16);
                for lane in 0..4 {
                    let (x, y) = (q.x + lane % 2, q.y + lane / 2);
                    let mut v = [0.0; MAX_VARYINGS];
                    tri.varyings_at(x, y, &mut v);
                    assert_eq!(q.varyings[lane][0], v[0], "lane {lane} of the quad at {}, {}", q.x, q.y);
                    if q.mask & (1 << lane) != 0 {
                        from_quads.push((x, y, q.z[lane], q.varyings[lane][0]));
                    } else {
                        helpers += 1;
                    }
                }
            });
        });
        from_fragments.sort_by_key(|p| (p.1, p.0));
        from_quads.sort_by_key(|p| (p.1, p.0));
        assert!(from_fragments.len() > 300 && helpers > 0);
        assert_eq!(from_quads, from_fragments);
    }

    #[test]
    fn perspective_correct_varyings_follow_equation_3_9() {
        // w = 1 at a and c, w = 4 at b: halfway along a–b in the window the varying is
        // (0/1 · ½ + 1/4 · ½) / (1 · ½ + ¼ · ½) = 0.2, not 0.5.
        let bounds = PixelRect { x0: 0, y0: 0, x1: 64, y1: 64 };
        let (a, mut b, c) = (wv(0.0, 0.0, 0.0), wv(64.0, 0.0, 1.0), wv(0.0, 64.0, 0.0));
        b.inv_w = 0.25;
        let mut at = None;
        fragments([&a, &b, &c], 1, None, bounds, |x, y, _, v| {
            if (x, y) == (31, 0) {
                at = Some(v[0]);
            }
        });
        // Pixel 31's centre is at x = 31.5, y = 0.5: λ_b = 31.5/64, λ_c = 0.5/64.
        let (lb, lc) = (31.5f32 / 64.0, 0.5 / 64.0);
        let la = 1.0 - lb - lc;
        let expected = (lb * 0.25) / (la + lb * 0.25 + lc);
        assert!((at.unwrap() - expected).abs() < 1e-6, "{at:?} vs {expected}");
    }

    #[test]
    fn flat_varyings_come_from_the_provoking_vertex() {
        let bounds = PixelRect { x0: 0, y0: 0, x1: 8, y1: 8 };
        let (a, b, c) = (wv(0.0, 0.0, 0.0), wv(8.0, 0.0, 1.0), wv(0.0, 8.0, 0.5));
        let mut provoking = [0.0; FLAT_VARYINGS];
        provoking[0] = 0.75;
        let mut values = Vec::new();
        fragments([&a, &b, &c], 1, Some(&provoking), bounds, |_, _, _, v| values.push(v[0]));
        assert!(!values.is_empty() && values.iter().all(|&v| v == 0.75));
    }
}
