//! Texture sampling (GL 2.1 §3.8.7–§3.8.10, §3.8.14): what a texture unit's texture
//! returns for a fragment's texture coordinates.
//!
//! **What it holds.** A [`Sampler`] is one texture object as a draw samples it,
//! decided once per draw: the images of the levels it can read (level_base to q, per
//! face), shared with the object (`Arc`: a later `glTexSubImage` copies an image a queued
//! draw still holds, so the draw sees the texture as it was when issued), each level's
//! size as integers, the filters, wrap modes, border colour and level-of-detail limits
//! as plain values, and for a depth texture the comparison and what it returns. A
//! texture that is not complete (§3.8.10) has no sampler: its unit is then disabled.
//!
//! **How a lookup goes.** [`Sampler::lod`] turns the derivatives of the coordinates
//! (from a 2×2 quad's differences, or a line's slope) into λ: the scale factor ρ
//! of §3.8.8 is max(√(∂u/∂x² + ∂v/∂x² + ∂w/∂x²), √(∂u/∂y² + …)), the exact form of
//! equation 3.19 that Mesa's llvmpipe uses; log2 is the piecewise-linear approximation
//! llvmpipe takes (exponent plus mantissa − 1 of ρ², halved), then the biases of the
//! unit and the object are added (clamped to ±`MAX_TEXTURE_LOD_BIAS`) and λ is clamped
//! to [MIN_LOD, MAX_LOD]. [`Sampler::sample`] then magnifies (λ ≤ c, §3.8.9, with
//! c = 0.5 for a LINEAR magnification and NEAREST_MIPMAP_* minification, as GL 2.1
//! requires) or minifies with the chosen level or pair of levels (§3.8.8). Wrapping
//! (§3.8.7) works on texel indices. LINEAR weights are 8-bit fixed point, as in
//! llvmpipe's filtering of 8-bit formats (and in hardware), and the filtered colour
//! stays 8-bit; depth comparisons (§3.8.14) are filtered in float.

use crate::objects::texture::{
    BaseFormat, CompareFunc, DepthMode, Filter, Level, Texels, TextureData, TextureTarget, Wrap,
};
use std::sync::Arc;

/// `GL_MAX_TEXTURE_LOD_BIAS`: the unit's and the object's biases together are clamped
/// to ± this (§3.8.8).
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

/// A texel index meaning "the border colour".
const BORDER: i32 = i32::MIN;

/// One level of one face, as the sampler reads it.
#[derive(Debug, Clone)]
struct MipImage {
    level: Arc<Level>,
    /// Width, height and depth without the border.
    size: [i32; 3],
    /// The border in each dimension the target has.
    border: [i32; 3],
    /// Texel strides of the stored image (x, y, z), border included.
    stride: [usize; 3],
}

impl MipImage {
    fn new(level: &Arc<Level>) -> Self {
        let inner = level.inner_size();
        let border = level.borders();
        MipImage {
            level: level.clone(),
            size: inner.map(|s| s as i32),
            border: border.map(|b| b as i32),
            stride: [1, level.width, level.width * level.height],
        }
    }

    /// The stored index of texel (i, j, k) (inner coordinates, border texels at −1 and
    /// size), or `None` for the border colour.
    #[inline]
    fn index(&self, i: i32, j: i32, k: i32) -> Option<usize> {
        if i == BORDER || j == BORDER || k == BORDER {
            return None;
        }
        let [bx, by, bz] = self.border;
        Some(
            (i + bx) as usize * self.stride[0]
                + (j + by) as usize * self.stride[1]
                + (k + bz) as usize * self.stride[2],
        )
    }
}

/// What a depth texture returns (§3.8.14, `GL_DEPTH_TEXTURE_MODE`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthSampling {
    /// `GL_COMPARE_R_TO_TEXTURE`'s function, or `None` for the depth itself.
    pub compare: Option<CompareFunc>,
    pub mode: DepthMode,
}

/// A texture as a draw samples it (see the module docs).
#[derive(Debug, Clone)]
pub struct Sampler {
    pub target: TextureTarget,
    /// Per face, levels level_base ..= q.
    images: Vec<MipImage>,
    levels: usize,
    /// The base level's size without border, as floats (w_t, h_t, d_t of §3.8.8).
    base_size: [f32; 3],
    min_filter: Filter,
    mag_filter: Filter,
    wrap: [Wrap; 3],
    /// The border colour as the format stores colours (table 3.20's expansion).
    border_color: [u8; 4],
    /// The border colour's first component, a depth texture's border depth.
    border_depth: f32,
    /// The object's and the unit's bias, clamped.
    lod_bias: f32,
    min_lod: f32,
    max_lod: f32,
    /// The magnification/minification switch point c (§3.8.9).
    switch_point: f32,
    /// Whether λ matters at all (the filters differ, or minification reads mipmaps).
    needs_lod: bool,
    pub depth: Option<DepthSampling>,
    /// The base internal format the texture environment sees (a depth texture's is its
    /// `GL_DEPTH_TEXTURE_MODE`).
    pub base_format: BaseFormat,
}

impl PartialEq for Sampler {
    /// Samplers are equal when they read the same images the same way.
    fn eq(&self, other: &Self) -> bool {
        self.target == other.target
            && self.images.len() == other.images.len()
            && self.images.iter().zip(&other.images).all(|(a, b)| Arc::ptr_eq(&a.level, &b.level))
            && (self.min_filter, self.mag_filter, self.wrap)
                == (other.min_filter, other.mag_filter, other.wrap)
            && (self.border_color, self.border_depth) == (other.border_color, other.border_depth)
            && (self.lod_bias, self.min_lod, self.max_lod) == (other.lod_bias, other.min_lod, other.max_lod)
            && (self.depth, self.base_format) == (other.depth, other.base_format)
    }
}

/// Whether the levels from `base` on of one face form a complete mipmap chain up to q
/// (§3.8.10), returning q.
fn mipmap_chain(levels: &[Option<Arc<Level>>], base: usize, max_level: usize, dims: usize) -> Option<usize> {
    let top = levels.get(base)?.as_ref()?;
    let size = top.inner_size();
    let largest = size[..dims].iter().copied().max()?;
    // p = ⌊log2(max size)⌋ + level_base; q = min(p, level_max).
    let p = base + largest.ilog2() as usize;
    let q = p.min(max_level);
    let mut expect = size;
    for level in base + 1..=q {
        expect = expect.map(|s| (s / 2).max(1));
        let image = levels.get(level)?.as_ref()?;
        if image.inner_size() != expect
            || image.internal_format != top.internal_format
            || image.border != top.border
        {
            return None;
        }
    }
    Some(q)
}

impl Sampler {
    /// The sampler of a texture object of `target` with `data`, for a unit whose
    /// `GL_TEXTURE_LOD_BIAS` is `unit_bias`; `None` when the texture is not complete
    /// (§3.8.10), which disables the unit.
    pub fn new(target: TextureTarget, data: &TextureData, unit_bias: f32) -> Option<Sampler> {
        let p = &data.params;
        let base = p.base_level as usize;
        let dims = target.dimensions();
        let top = data.level(0, base)?;
        let size = top.inner_size();
        if size.contains(&0) {
            return None;
        }
        let mipmapped = p.min_filter.uses_mipmaps();
        if mipmapped && p.base_level > p.max_level {
            return None;
        }
        // The last level read: q for mipmapping, else the base level.
        let mut last = base;
        for face in 0..target.faces() {
            let levels = data.faces.get(face)?;
            let face_top = levels.get(base)?.as_ref()?;
            // A cube map's faces share one square size and format (cube completeness).
            if face_top.inner_size() != size
                || face_top.internal_format != top.internal_format
                || face_top.border != top.border
                || (target == TextureTarget::CubeMap && size[0] != size[1])
            {
                return None;
            }
            if mipmapped {
                last = mipmap_chain(levels, base, p.max_level as usize, dims)?;
            }
        }
        let images = (0..target.faces())
            .flat_map(|face| (base..=last).map(move |level| (face, level)))
            .map(|(face, level)| data.shared_level(face, level).map(MipImage::new))
            .collect::<Option<Vec<_>>>()?;
        let depth = (top.base == BaseFormat::DepthComponent)
            .then_some(DepthSampling { compare: p.compare.then_some(p.compare_func), mode: p.depth_mode });
        let base_format = match depth.map(|d| d.mode) {
            None => top.base,
            Some(DepthMode::Luminance) => BaseFormat::Luminance,
            Some(DepthMode::Intensity) => BaseFormat::Intensity,
            Some(DepthMode::Alpha) => BaseFormat::Alpha,
        };
        let border_color = if depth.is_some() {
            [0; 4]
        } else {
            top.base.expand(p.border_color.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8))
        };
        let switch_point = if p.mag_filter == Filter::Linear
            && matches!(p.min_filter, Filter::NearestMipmapNearest | Filter::NearestMipmapLinear)
        {
            0.5
        } else {
            0.0
        };
        Some(Sampler {
            target,
            levels: last - base + 1,
            images,
            base_size: size.map(|s| s as f32),
            min_filter: p.min_filter,
            mag_filter: p.mag_filter,
            wrap: p.wrap,
            border_color,
            border_depth: p.border_color[0].clamp(0.0, 1.0),
            lod_bias: (p.lod_bias + unit_bias).clamp(-MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS),
            min_lod: p.min_lod,
            max_lod: p.max_lod,
            switch_point,
            needs_lod: p.min_filter != p.mag_filter || mipmapped,
            depth,
            base_format,
        })
    }

    /// Whether [`lod`](Self::lod) matters for this texture (else any λ will do).
    pub fn needs_lod(&self) -> bool {
        self.needs_lod
    }

    /// The texture coordinates a lookup works on: (s, t, r) divided by q (§3.8.7's
    /// u = s/q · w_t …); a cube map's are the direction (s, t, r), which q does not change.
    #[inline]
    pub fn project(&self, [s, t, r, q]: [f32; 4]) -> [f32; 3] {
        if self.target == TextureTarget::CubeMap {
            [s, t, r]
        } else {
            let inv = 1.0 / q;
            [s * inv, t * inv, r * inv]
        }
    }

    /// λ (§3.8.8) from the derivatives of the projected coordinates along x and y;
    /// `at` is the coordinates themselves (a cube map's major axis scales its face
    /// coordinates).
    pub fn lod(&self, ddx: [f32; 3], ddy: [f32; 3], at: [f32; 3]) -> f32 {
        let (dims, sizes) = if self.target == TextureTarget::CubeMap {
            // Face coordinates are sc/|ma| ∈ [−1, 1] mapped to [0, 1]: the direction's
            // differences over twice the major axis.
            let major = at.iter().fold(0.0f32, |m, c| m.max(c.abs()));
            (3, [self.base_size[0] * 0.5 / major; 3])
        } else {
            (self.target.dimensions(), self.base_size)
        };
        let mut rho_x = 0.0;
        let mut rho_y = 0.0;
        for d in 0..dims {
            let (x, y) = (ddx[d] * sizes[d], ddy[d] * sizes[d]);
            rho_x += x * x;
            rho_y += y * y;
        }
        let rho2 = rho_x.max(rho_y);
        let lambda = if rho2.is_finite() && rho2 > 0.0 { 0.5 * fast_log2(rho2) } else { f32::NEG_INFINITY };
        (lambda + self.lod_bias).clamp(self.min_lod, self.max_lod)
    }

    /// The levels and filter λ selects (§3.8.8–§3.8.9): the first level (an index from
    /// level_base), the second with its 8-bit weight for the mipmap LINEAR filters, and
    /// the filter within a level.
    #[inline]
    fn select(&self, lod: f32) -> (usize, Option<(usize, i32)>, Filter) {
        if lod <= self.switch_point || !self.needs_lod {
            let filter = if lod <= self.switch_point { self.mag_filter } else { self.min_filter };
            return (0, None, filter);
        }
        let q = self.levels - 1;
        match self.min_filter {
            Filter::Nearest | Filter::Linear => (0, None, self.min_filter),
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                // d = level_base for λ ≤ ½, else ⌈λ + ½⌉ − 1, at most q.
                let d = if lod <= 0.5 { 0 } else { ((lod + 0.5).ceil() - 1.0).min(q as f32) as usize };
                let filter = if self.min_filter == Filter::NearestMipmapNearest {
                    Filter::Nearest
                } else {
                    Filter::Linear
                };
                (d, None, filter)
            }
            Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
                let filter = if self.min_filter == Filter::NearestMipmapLinear {
                    Filter::Nearest
                } else {
                    Filter::Linear
                };
                if lod >= q as f32 {
                    return (q, None, filter);
                }
                let d = lod.floor();
                let weight = ((lod - d) * 256.0) as i32;
                let d = d as usize;
                (d, (weight > 0).then_some((d + 1, weight)), filter)
            }
        }
    }

    /// The filtered texture value at projected coordinates `c` for λ = `lod`: R, G, B, A
    /// in [0, 1] as the base format gives them (table 3.20).
    pub fn sample(&self, c: [f32; 3], lod: f32) -> [f32; 4] {
        if self.depth.is_none() {
            return self.sample_color8(c, lod).map(unorm8_to_float);
        }
        let (face, c) = self.face_coords(c);
        let images = &self.images[face * self.levels..][..self.levels];
        let (first, second, filter) = self.select(lod);
        let mut v = self.depth_sample(&images[first], filter, c);
        if let Some((level, weight)) = second {
            v += (self.depth_sample(&images[level], filter, c) - v) * (weight as f32 / 256.0);
        }
        self.depth_value(v)
    }

    /// A colour texture's filtered value at `c` for λ = `lod`, 8-bit components (what
    /// [`sample`](Self::sample) returns scaled to [0, 1]; the fast loops call this).
    #[inline]
    pub fn sample_color8(&self, c: [f32; 3], lod: f32) -> [i32; 4] {
        let (face, c) = self.face_coords(c);
        let images = &self.images[face * self.levels..][..self.levels];
        let (first, second, filter) = self.select(lod);
        let mut color = self.color(&images[first], filter, c);
        if let Some((level, weight)) = second {
            let other = self.color(&images[level], filter, c);
            for (a, b) in color.iter_mut().zip(other) {
                *a = lerp8(*a, b, weight);
            }
        }
        color
    }

    /// Whether the fast loops can sample this texture: a 2D colour texture whose wrap
    /// modes never read the border colour.
    pub fn is_fast(&self) -> bool {
        self.target == TextureTarget::D2
            && self.depth.is_none()
            && self.wrap[..2]
                .iter()
                .all(|w| matches!(w, Wrap::Repeat | Wrap::ClampToEdge | Wrap::MirroredRepeat))
    }

    /// The face a cube-map direction selects and its (s, t) in the face (table 3.19);
    /// other targets' coordinates as they are, on face 0.
    #[inline]
    fn face_coords(&self, c: [f32; 3]) -> (usize, [f32; 3]) {
        if self.target != TextureTarget::CubeMap {
            return (0, c);
        }
        let [rx, ry, rz] = c;
        let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
        // (face, sc, tc, |ma|); ties go to x, then y.
        let (face, sc, tc, ma) = if ax >= ay && ax >= az {
            if rx >= 0.0 { (0, -rz, -ry, ax) } else { (1, rz, -ry, ax) }
        } else if ay >= az {
            if ry >= 0.0 { (2, rx, rz, ay) } else { (3, rx, -rz, ay) }
        } else if rz >= 0.0 {
            (4, rx, -ry, az)
        } else {
            (5, -rx, -ry, az)
        };
        let inv = 0.5 / ma;
        (face, [sc * inv + 0.5, tc * inv + 0.5, 0.0])
    }

    /// The texel indices a filter reads around `c` in each dimension: (lo, hi, weight
    /// of hi) for LINEAR, the one index (as lo) for NEAREST.
    #[inline]
    fn footprint(&self, image: &MipImage, filter: Filter, c: [f32; 3]) -> [(i32, i32, i32); 3] {
        let mut out = [(0, 0, 0); 3];
        for d in 0..self.target.dimensions() {
            out[d] = if filter == Filter::Nearest {
                let i = wrap_nearest(self.wrap[d], c[d], image.size[d], image.border[d]);
                (i, i, 0)
            } else {
                wrap_linear(self.wrap[d], c[d], image.size[d], image.border[d])
            };
        }
        out
    }

    /// One colour level filtered NEAREST or LINEAR (§3.8.8) at `c`, 8-bit components.
    fn color(&self, image: &MipImage, filter: Filter, c: [f32; 3]) -> [i32; 4] {
        let Texels::Color(texels) = &image.level.texels else { return [0; 4] };
        let [x, y, z] = self.footprint(image, filter, c);
        let fetch = |i: i32, j: i32, k: i32| {
            image.index(i, j, k).map_or(self.border_color, |at| texels[at]).map(i32::from)
        };
        if filter == Filter::Nearest {
            return fetch(x.0, y.0, z.0);
        }
        // The 2 (1D), 4 (2D) or 8 (3D) texels around the sample point, lerped in x, then
        // y, then z.
        let row = |j: i32, k: i32| {
            let (a, b) = (fetch(x.0, j, k), fetch(x.1, j, k));
            std::array::from_fn::<i32, 4, _>(|ch| lerp8(a[ch], b[ch], x.2))
        };
        let dims = self.target.dimensions();
        let plane = |k: i32| {
            let lower = row(y.0, k);
            if dims == 1 {
                return lower;
            }
            let upper = row(y.1, k);
            std::array::from_fn(|ch| lerp8(lower[ch], upper[ch], y.2))
        };
        let near = plane(z.0);
        if dims < 3 {
            return near;
        }
        let far = plane(z.1);
        std::array::from_fn(|ch| lerp8(near[ch], far[ch], z.2))
    }

    /// One depth level filtered at `c`: each texel compared on its own (§3.8.14), then
    /// filtered (percentage-closer filtering for LINEAR).
    fn depth_sample(&self, image: &MipImage, filter: Filter, c: [f32; 3]) -> f32 {
        let Texels::Depth(texels) = &image.level.texels else { return 0.0 };
        let [x, y, z] = self.footprint(image, filter, c);
        // r is the reference a comparison uses (r/q for 1D and 2D textures).
        let r = c[2];
        let value = |i: i32, j: i32| {
            let depth = image.index(i, j, z.0).map_or(self.border_depth, |at| texels[at]);
            self.compared(depth, r)
        };
        if filter == Filter::Nearest {
            return value(x.0, y.0);
        }
        let lerp = |a: f32, b: f32, w: i32| a + (b - a) * (w as f32 / 256.0);
        let lower = lerp(value(x.0, y.0), value(x.1, y.0), x.2);
        if self.target.dimensions() == 1 {
            return lower;
        }
        lerp(lower, lerp(value(x.0, y.1), value(x.1, y.1), x.2), y.2)
    }

    /// A depth texel as sampled: compared with r (clamped to [0, 1]) under
    /// `GL_COMPARE_R_TO_TEXTURE` (1 or 0, §3.8.14), else the depth itself.
    #[inline]
    fn compared(&self, depth: f32, r: f32) -> f32 {
        match self.depth.and_then(|d| d.compare) {
            None => depth,
            Some(func) => {
                let r = r.clamp(0.0, 1.0);
                // §3.8.14: r is the incoming value, the texel's depth the stored one.
                let pass = func.passes(r, depth);
                if pass { 1.0 } else { 0.0 }
            }
        }
    }

    /// A depth result as the colour `GL_DEPTH_TEXTURE_MODE` makes of it.
    #[inline]
    fn depth_value(&self, v: f32) -> [f32; 4] {
        match self.depth.map_or(DepthMode::Luminance, |d| d.mode) {
            DepthMode::Luminance => [v, v, v, 1.0],
            DepthMode::Intensity => [v; 4],
            DepthMode::Alpha => [0.0, 0.0, 0.0, v],
        }
    }
}

/// log2 as llvmpipe approximates it: the exponent, plus the mantissa in [1, 2) less one
/// (exact at powers of two, within 0.09 between them).
#[inline]
pub fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xFF) as i32 - 127;
    let mantissa = f32::from_bits((bits & 0x007F_FFFF) | 0x3F80_0000);
    exponent as f32 + (mantissa - 1.0)
}

/// An 8-bit texture component as a colour component in [0, 1].
#[inline(always)]
pub fn unorm8_to_float(v: i32) -> f32 {
    v as f32 * (1.0 / 255.0)
}

/// a + (b − a)·w/256 for 8-bit values and an 8-bit weight.
#[inline]
fn lerp8(a: i32, b: i32, weight: i32) -> i32 {
    a + (((b - a) * weight) >> 8)
}

/// The fractional part of `s` (REPEAT's wrap of the coordinate), in [0, 1).
#[inline]
fn fract(s: f32) -> f32 {
    let f = s - s.floor();
    // s − ⌊s⌋ rounds to 1 for a tiny negative s.
    if f < 1.0 { f } else { 0.0 }
}

/// MIRRORED_REPEAT's coordinate (§3.8.7): fract(s) where ⌊s⌋ is even, 1 − fract(s)
/// where it is odd.
#[inline]
fn mirror(s: f32) -> f32 {
    let floor = s.floor();
    let f = s - floor;
    if (floor * 0.5).floor() * 2.0 != floor { 1.0 - f } else { f }
}

/// A finite u, far enough out to keep the index arithmetic in range.
#[inline]
fn bounded(u: f32, size: i32) -> f32 {
    let limit = size as f32 + 2.0;
    if u > -2.0 {
        if u < limit { u } else { limit }
    } else {
        -2.0 // also NaN
    }
}

/// The texel index NEAREST reads in one dimension of `size` texels: in [0, size), a
/// border texel (−1 or size) when the level has one, or [`BORDER`].
#[inline]
fn wrap_nearest(wrap: Wrap, s: f32, size: i32, border: i32) -> i32 {
    let n = size as f32;
    match wrap {
        Wrap::Repeat => ((fract(s) * n) as i32).min(size - 1),
        Wrap::MirroredRepeat => ((mirror(s) * n) as i32).min(size - 1),
        // CLAMP and CLAMP_TO_EDGE read the same texel for NEAREST: s ∈ [0, 1] gives
        // ⌊u⌋ ∈ [0, size], size taken as size − 1.
        Wrap::Clamp | Wrap::ClampToEdge => (bounded(s * n, size).floor() as i32).clamp(0, size - 1),
        Wrap::ClampToBorder => {
            let i = (bounded(s * n, size).floor() as i32).clamp(-1, size);
            if (0..size).contains(&i) || border > 0 { i } else { BORDER }
        }
    }
}

/// The two texel indices LINEAR reads in one dimension and the weight of the second
/// (8-bit fixed point): i0 = ⌊u − ½⌋, i1 = i0 + 1, wrapped; [`BORDER`] for the border
/// colour.
#[inline]
fn wrap_linear(wrap: Wrap, s: f32, size: i32, border: i32) -> (i32, i32, i32) {
    let n = size as f32;
    let split = |u: f32| {
        let fixed = ((bounded(u, size) - 0.5) * 256.0).floor() as i32;
        (fixed >> 8, fixed & 0xFF)
    };
    match wrap {
        Wrap::Repeat => {
            let (i, w) = split(fract(s) * n);
            (i.rem_euclid(size), (i + 1).rem_euclid(size), w)
        }
        Wrap::MirroredRepeat | Wrap::ClampToEdge => {
            let u = if wrap == Wrap::MirroredRepeat { mirror(s) * n } else { s * n };
            let (i, w) = split(u);
            (i.clamp(0, size - 1), (i + 1).clamp(0, size - 1), w)
        }
        Wrap::Clamp | Wrap::ClampToBorder => {
            let u = if wrap == Wrap::Clamp {
                bounded(s, 1).clamp(0.0, 1.0) * n
            } else {
                bounded(s * n, size).clamp(-0.5, n + 0.5)
            };
            let (i, w) = split(u);
            // Outside the image: the border texels if the level has them, else the
            // border colour.
            let outside = |i: i32| {
                if (0..size).contains(&i) {
                    i
                } else if border > 0 {
                    i.clamp(-1, size)
                } else {
                    BORDER
                }
            };
            (outside(i), outside(i + 1), w)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::texture::TextureParams;

    fn level(w: usize, h: usize, texels: Vec<[u8; 4]>) -> Level {
        Level {
            width: w,
            height: h,
            depth: 1,
            border: 0,
            internal_format: 0x1908,
            base: BaseFormat::Rgba,
            texels: Texels::Color(texels),
        }
    }

    fn texture(levels: Vec<Level>, params: TextureParams) -> TextureData {
        let mut data = TextureData::new(TextureTarget::D2);
        data.params = params;
        for (i, l) in levels.into_iter().enumerate() {
            data.set_level(0, i, Some(l));
        }
        data
    }

    fn nearest() -> TextureParams {
        TextureParams { min_filter: Filter::Nearest, mag_filter: Filter::Nearest, ..TextureParams::default() }
    }

    #[test]
    fn fast_log2_is_exact_at_powers_of_two_and_close_between() {
        for e in -20..20 {
            assert_eq!(fast_log2(2f32.powi(e)), e as f32);
        }
        for i in 1..1000 {
            let x = i as f32 * 0.37;
            assert!((fast_log2(x) - x.log2()).abs() < 0.09, "{x}");
        }
    }

    #[test]
    fn wrap_modes_pick_the_spec_texels() {
        // REPEAT: s = 1.1 over 4 texels is texel 0; −0.1 is texel 3.
        assert_eq!(wrap_nearest(Wrap::Repeat, 1.1, 4, 0), 0);
        assert_eq!(wrap_nearest(Wrap::Repeat, -0.1, 4, 0), 3);
        // MIRRORED_REPEAT: s = 1.1 mirrors to 0.9 (texel 3); 2.1 is 0.1 (texel 0).
        assert_eq!(wrap_nearest(Wrap::MirroredRepeat, 1.1, 4, 0), 3);
        assert_eq!(wrap_nearest(Wrap::MirroredRepeat, 2.1, 4, 0), 0);
        assert_eq!(wrap_nearest(Wrap::MirroredRepeat, -0.1, 4, 0), 0);
        // The clamps: s = 1 is the last texel, beyond it for CLAMP_TO_BORDER the border.
        assert_eq!(wrap_nearest(Wrap::ClampToEdge, 1.0, 4, 0), 3);
        assert_eq!(wrap_nearest(Wrap::Clamp, -3.0, 4, 0), 0);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, 1.2, 4, 0), BORDER);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, 0.99, 4, 0), 3);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, f32::NAN, 4, 0), BORDER);
        // LINEAR at the centre of texel 1: texels 1 and 2, weight 0.
        assert_eq!(wrap_linear(Wrap::Repeat, 0.375, 4, 0), (1, 2, 0));
        // Half-way between texels 3 and 0 under REPEAT.
        assert_eq!(wrap_linear(Wrap::Repeat, 1.0, 4, 0), (3, 0, 128));
        assert_eq!(wrap_linear(Wrap::ClampToEdge, 1.0, 4, 0), (3, 3, 128));
        // CLAMP at s = 0 mixes the border colour in half and half.
        assert_eq!(wrap_linear(Wrap::Clamp, -5.0, 4, 0), (BORDER, 0, 128));
        assert_eq!(wrap_linear(Wrap::ClampToBorder, -5.0, 4, 0), (BORDER, 0, 0));
        assert_eq!(wrap_linear(Wrap::ClampToBorder, 0.0, 4, 1), (-1, 0, 128));
        // Huge and non-finite coordinates stay in range.
        for s in [1e30, -1e30, f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            for wrap in [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge] {
                let (a, b, w) = wrap_linear(wrap, s, 5, 0);
                assert!((0..5).contains(&a) && (0..5).contains(&b) && (0..256).contains(&w), "{wrap:?} {s}");
                assert!((0..5).contains(&wrap_nearest(wrap, s, 5, 0)));
            }
        }
    }

    #[test]
    fn incomplete_textures_have_no_sampler() {
        let texel = |v: u8| vec![[v; 4]; 16];
        // The initial min filter is mipmapped: one level is not enough.
        let one = texture(vec![level(4, 4, texel(1))], TextureParams::default());
        assert!(Sampler::new(TextureTarget::D2, &one, 0.0).is_none());
        let one = texture(vec![level(4, 4, texel(1))], nearest());
        assert!(Sampler::new(TextureTarget::D2, &one, 0.0).is_some());
        // A full chain 4×4, 2×2, 1×1 is complete; a wrong size is not.
        let chain =
            vec![level(4, 4, texel(1)), level(2, 2, texel(2)[..4].to_vec()), level(1, 1, vec![[3; 4]])];
        assert!(
            Sampler::new(TextureTarget::D2, &texture(chain.clone(), TextureParams::default()), 0.0).is_some()
        );
        let mut wrong = chain.clone();
        wrong[1] = level(2, 1, vec![[2; 4]; 2]);
        assert!(Sampler::new(TextureTarget::D2, &texture(wrong, TextureParams::default()), 0.0).is_none());
        // MAX_LEVEL 1 needs only two levels; base > max is incomplete.
        let two = texture(chain[..2].to_vec(), TextureParams { max_level: 1, ..TextureParams::default() });
        assert!(Sampler::new(TextureTarget::D2, &two, 0.0).is_some());
        let crossed = TextureParams { base_level: 2, max_level: 1, ..TextureParams::default() };
        assert!(Sampler::new(TextureTarget::D2, &texture(chain, crossed), 0.0).is_none());
    }

    #[test]
    fn levels_follow_lambda() {
        let chain =
            vec![level(4, 4, vec![[10; 4]; 16]), level(2, 2, vec![[20; 4]; 4]), level(1, 1, vec![[30; 4]])];
        let at = |filter: Filter, lod: f32| {
            let params =
                TextureParams { min_filter: filter, mag_filter: Filter::Nearest, ..TextureParams::default() };
            let s = Sampler::new(TextureTarget::D2, &texture(chain.clone(), params), 0.0).unwrap();
            (s.sample([0.3, 0.3, 0.0], lod)[0] * 255.0).round() as u8
        };
        assert_eq!(at(Filter::NearestMipmapNearest, -1.0), 10);
        assert_eq!(at(Filter::NearestMipmapNearest, 0.4), 10);
        assert_eq!(at(Filter::NearestMipmapNearest, 0.6), 20);
        assert_eq!(at(Filter::NearestMipmapNearest, 1.6), 30);
        assert_eq!(at(Filter::NearestMipmapNearest, 9.0), 30);
        assert_eq!(at(Filter::NearestMipmapLinear, 0.5), 15);
        assert_eq!(at(Filter::NearestMipmapLinear, 1.25), 22);
        assert_eq!(at(Filter::NearestMipmapLinear, 2.0), 30);
        // The scale factor: a quad stepping 1/4 texel per pixel on a 4×4 texture is
        // λ = log2(4 · ½) = 1.
        let s =
            Sampler::new(TextureTarget::D2, &texture(chain.clone(), TextureParams::default()), 0.0).unwrap();
        assert_eq!(s.lod([0.5, 0.0, 0.0], [0.0, 0.25, 0.0], [0.0; 3]), 1.0);
        assert_eq!(s.lod([0.0; 3], [0.0; 3], [0.0; 3]), -1000.0);
        let biased =
            Sampler::new(TextureTarget::D2, &texture(chain, TextureParams::default()), 100.0).unwrap();
        assert_eq!(biased.lod([0.5, 0.0, 0.0], [0.0; 3], [0.0; 3]), 1.0 + MAX_TEXTURE_LOD_BIAS);
    }

    #[test]
    fn linear_filtering_weighs_the_four_neighbours() {
        let texels = vec![[0, 0, 0, 255], [200, 0, 0, 255], [0, 100, 0, 255], [200, 100, 0, 255]];
        let params = TextureParams {
            min_filter: Filter::Linear,
            mag_filter: Filter::Linear,
            ..TextureParams::default()
        };
        let s = Sampler::new(TextureTarget::D2, &texture(vec![level(2, 2, texels)], params), 0.0).unwrap();
        // The middle of the texture: half of each.
        let c = s.sample([0.5, 0.5, 0.0], -1.0).map(|v| (v * 255.0).round() as u8);
        assert_eq!(c, [100, 50, 0, 255]);
        // A texel centre: that texel alone.
        let c = s.sample([0.75, 0.25, 0.0], -1.0).map(|v| (v * 255.0).round() as u8);
        assert_eq!(c, [200, 0, 0, 255]);
    }
}
