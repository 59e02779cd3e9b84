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
    /// A 2D texture whose wrap modes never read the border colour ([`plain_2d`]).
    plain_2d: bool,
    /// Whether [`Sampler::sample_span`] takes it.
    span_form: bool,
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
        let mut sampler = Sampler {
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
            plain_2d: target == TextureTarget::D2
                && p.wrap[..2]
                    .iter()
                    .all(|w| matches!(w, Wrap::Repeat | Wrap::ClampToEdge | Wrap::MirroredRepeat)),
            depth,
            base_format,
            span_form: false,
        };
        sampler.span_form = sampler.span_form_applies();
        Some(sampler)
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
    /// coordinates). Inlined, so that the fast loops' AVX2 forms compile it for AVX2.
    #[inline(always)]
    pub fn lod(&self, ddx: [f32; 3], ddy: [f32; 3], at: [f32; 3]) -> f32 {
        match self.target {
            TextureTarget::D2 => self.lod_2d([ddx[0], ddx[1]], [ddy[0], ddy[1]]),
            TextureTarget::CubeMap => {
                // Face coordinates are sc/|ma| ∈ [−1, 1] mapped to [0, 1]: the
                // direction's differences over twice the major axis.
                let major = at.iter().fold(0.0f32, |m, c| m.max(c.abs()));
                self.lod_of(ddx, ddy, [self.base_size[0] * 0.5 / major; 3], 3)
            }
            _ => self.lod_of(ddx, ddy, self.base_size, self.target.dimensions()),
        }
    }

    /// λ of a 2D texture (what [`lod`](Self::lod) computes for one).
    #[inline(always)]
    pub fn lod_2d(&self, ddx: [f32; 2], ddy: [f32; 2]) -> f32 {
        let [w, h, _] = self.base_size;
        let (x0, x1, y0, y1) = (ddx[0] * w, ddx[1] * h, ddy[0] * w, ddy[1] * h);
        self.lambda((x0 * x0 + x1 * x1).max(y0 * y0 + y1 * y1))
    }

    #[inline(always)]
    fn lod_of(&self, ddx: [f32; 3], ddy: [f32; 3], sizes: [f32; 3], dims: usize) -> f32 {
        let mut rho_x = 0.0;
        let mut rho_y = 0.0;
        for d in 0..dims {
            let (x, y) = (ddx[d] * sizes[d], ddy[d] * sizes[d]);
            rho_x += x * x;
            rho_y += y * y;
        }
        self.lambda(rho_x.max(rho_y))
    }

    /// λ from ρ²: ½·log2 ρ² plus the biases, then MAX_LOD and MIN_LOD applied in that
    /// order (MIN_LOD wins when they cross, as in llvmpipe; `min`/`max`, not `clamp`,
    /// which would panic on crossed or NaN limits).
    #[inline(always)]
    fn lambda(&self, rho2: f32) -> f32 {
        let lambda = if rho2.is_finite() && rho2 > 0.0 { 0.5 * fast_log2(rho2) } else { f32::NEG_INFINITY };
        (lambda + self.lod_bias).min(self.max_lod).max(self.min_lod)
    }

    /// The levels and filter λ selects (§3.8.8–§3.8.9): the first level (an index from
    /// level_base), the second with its 8-bit weight for the mipmap LINEAR filters, and
    /// the filter within a level.
    #[inline]
    fn select(&self, lod: f32) -> (usize, Option<(usize, i32)>, Filter) {
        // A NaN λ (from NaN coordinates or limits) magnifies.
        let magnify = lod.is_nan() || lod <= self.switch_point;
        if magnify || !self.needs_lod {
            let filter = if magnify { self.mag_filter } else { self.min_filter };
            return (0, None, filter);
        }
        let q = self.levels - 1;
        match self.min_filter {
            Filter::Nearest | Filter::Linear => (0, None, self.min_filter),
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                // d = level_base for λ ≤ ½, else ⌈λ + ½⌉ − 1, at most q.
                // (λ > ½ here, so the ceiling is the truncation plus one unless exact.)
                let d = if lod <= 0.5 {
                    0
                } else {
                    let x = lod + 0.5;
                    let ceil = x as usize + ((x as usize as f32) < x) as usize;
                    (ceil - 1).min(q)
                };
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
                // λ > 0 here: the truncation is the floor.
                let d = lod as usize;
                let weight = ((lod - d as f32) * 256.0) as i32;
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
        let near = self.color(&images[first], filter, c);
        unpack(match second {
            Some((level, weight)) => lerp_packed(near, self.color(&images[level], filter, c), weight as u32),
            None => near,
        })
    }

    /// Whether the fast loops can sample this texture: a 2D colour texture whose wrap
    /// modes never read the border colour.
    pub fn is_fast(&self) -> bool {
        self.plain_2d && self.depth.is_none()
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
    /// Texels are handled packed, four bytes in a `u32`, and lerped all at once.
    #[inline]
    fn color(&self, image: &MipImage, filter: Filter, c: [f32; 3]) -> u32 {
        let Texels::Color(texels) = &image.level.texels else { return 0 };
        if self.plain_2d && image.border == [0; 3] {
            return plain_2d(texels, image, self.wrap, filter, c);
        }
        let [x, y, z] = self.footprint(image, filter, c);
        let border = u32::from_ne_bytes(self.border_color);
        let fetch =
            |i: i32, j: i32, k: i32| image.index(i, j, k).map_or(border, |at| u32::from_ne_bytes(texels[at]));
        if filter == Filter::Nearest {
            return fetch(x.0, y.0, z.0);
        }
        // The 2 (1D), 4 (2D) or 8 (3D) texels around the sample point, lerped in x, then
        // y, then z.
        let (wx, wy, wz) = (x.2 as u32, y.2 as u32, z.2 as u32);
        let row = |j: i32, k: i32| lerp_packed(fetch(x.0, j, k), fetch(x.1, j, k), wx);
        let plane = |k: i32| match self.target.dimensions() {
            1 => row(y.0, k),
            _ => lerp_packed(row(y.0, k), row(y.1, k), wy),
        };
        let near = plane(z.0);
        if self.target.dimensions() < 3 {
            return near;
        }
        lerp_packed(near, plane(z.1), wz)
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

/// ⌊v⌋ as an integer, saturating (NaN to 0): a truncation and a compare, where
/// `f32::floor` is a library call on baseline x86-64 (no SSE4.1) and this runs per texel.
#[inline(always)]
fn floor_to_int(v: f32) -> i32 {
    let t = v as i32;
    t.saturating_sub(((t as f32) > v) as i32)
}

/// ⌊(u − ½)·256⌋: a LINEAR sample position in texels in 24.8 fixed point, its
/// integer part the first texel, its fraction the weight of the second. |u| is kept
/// under 2^22 first (farther out the texels repeat or clamp alike), so the conversion
/// never saturates.
#[inline(always)]
fn fixed_point(u: f32) -> i32 {
    const LIMIT: f32 = (1 << 22) as f32;
    let u = if u > -LIMIT { u } else { -LIMIT }; // also NaN
    let u = if u < LIMIT { u } else { LIMIT };
    let v = (u - 0.5) * 256.0;
    // SAFETY: |v| < 2^31, in range of i32.
    let t = unsafe { v.to_int_unchecked::<i32>() };
    t - ((t as f32) > v) as i32
}

/// REPEAT of a texel index: i mod size, a mask for the power-of-two sizes most
/// textures have (a division is tens of cycles).
#[inline(always)]
fn repeat_index(i: i32, size: i32) -> i32 {
    if size & (size - 1) == 0 { i & (size - 1) } else { i.rem_euclid(size) }
}

/// MIRRORED_REPEAT of a texel index (§3.8.7: the coordinate mirrored every other
/// repeat, so index i of period 2·size reads texel i or 2·size − 1 − i).
#[inline(always)]
fn mirror_index(i: i32, size: i32) -> i32 {
    let m = repeat_index(i, 2 * size);
    if m >= size { 2 * size - 1 - m } else { m }
}

/// The texel index NEAREST reads in one dimension of `size` texels: in [0, size), a
/// border texel (−1 or size) when the level has one, or [`BORDER`]. i = ⌊s · size⌋,
/// wrapped (REPEAT's fract(s) taken on the index).
#[inline]
fn wrap_nearest(wrap: Wrap, s: f32, size: i32, border: i32) -> i32 {
    let i = floor_to_int(s * size as f32);
    match wrap {
        Wrap::Repeat => repeat_index(i, size),
        Wrap::MirroredRepeat => mirror_index(i, size),
        // CLAMP and CLAMP_TO_EDGE read the same texel for NEAREST: s ∈ [0, 1] gives
        // ⌊u⌋ ∈ [0, size], size taken as size − 1.
        Wrap::Clamp | Wrap::ClampToEdge => i.clamp(0, size - 1),
        Wrap::ClampToBorder => {
            let i = i.clamp(-1, size);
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
        let fixed = fixed_point(u);
        (fixed >> 8, fixed & 0xFF)
    };
    match wrap {
        Wrap::Repeat => {
            let (i, w) = split(s * n);
            (repeat_index(i, size), repeat_index(i.wrapping_add(1), size), w)
        }
        Wrap::MirroredRepeat => {
            let (i, w) = split(s * n);
            (mirror_index(i, size), mirror_index(i.saturating_add(1), size), w)
        }
        Wrap::ClampToEdge => {
            let (i, w) = split(s * n);
            (i.clamp(0, size - 1), i.saturating_add(1).clamp(0, size - 1), w)
        }
        Wrap::Clamp | Wrap::ClampToBorder => {
            // CLAMP: s ∈ [0, 1]; CLAMP_TO_BORDER: u ∈ [−½, size + ½] (NaN: −½).
            let u = if wrap == Wrap::Clamp {
                let s = if s > 0.0 { s.min(1.0) } else { 0.0 };
                s * n
            } else {
                let u = s * n;
                if u > -0.5 { u.min(n + 0.5) } else { -0.5 }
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

/// Two RGBA8 texels (as `u32`) lerped by an 8-bit weight, every byte at once:
/// a + ⌊(b − a)·w/256⌋ = ⌊(a·(256 − w) + b·w)/256⌋ per byte, two bytes per 16-bit half.
#[inline(always)]
fn lerp_packed(a: u32, b: u32, w: u32) -> u32 {
    const EVEN: u32 = 0x00FF_00FF;
    let v = 256 - w;
    let even = ((a & EVEN) * v + (b & EVEN) * w) >> 8 & EVEN;
    let odd = ((a >> 8 & EVEN) * v + (b >> 8 & EVEN) * w) & !EVEN;
    even | odd
}

impl Sampler {
    /// Whether [`sample_span`](Self::sample_span) takes this texture: 2D colour, REPEAT
    /// in s and t, every level a power of two in both sizes without border.
    #[inline]
    pub fn has_span_form(&self) -> bool {
        self.span_form
    }

    fn span_form_applies(&self) -> bool {
        let pot = |n: i32| n & (n - 1) == 0;
        self.target == TextureTarget::D2
            && self.depth.is_none()
            && self.wrap[..2] == [Wrap::Repeat; 2]
            && self.images.iter().all(|i| i.border == [0; 3] && pot(i.size[0]) && pot(i.size[1]))
    }

    /// The span form of the most common lookup (a texture [`has_span_form`]): sixteen
    /// lanes of a span at projected (s, t), λ per quad (lanes 2k, 2k + 1, 8 + 2k,
    /// 9 + 2k take `lods[k]`), packed RGBA8 out. The same levels, texels and weights
    /// as [`sample_color8`](Self::sample_color8) lane by lane.
    ///
    /// [`has_span_form`]: Self::has_span_form
    #[inline(always)]
    pub fn sample_span<const N: usize>(&self, s: &[f32; N], t: &[f32; N], lods: &[f32]) -> [u32; N] {
        let mut out = [0u32; N];
        if !self.needs_lod {
            // One level and one filter for every lane: positions in lanes, then texels.
            let level = PotLevel::new(&self.images[0]);
            if self.mag_filter == Filter::Nearest {
                for l in 0..N {
                    out[l] = level.nearest(s[l], t[l]);
                }
                return out;
            }
            let mut fx = [0i32; N];
            let mut fy = [0i32; N];
            for l in 0..N {
                fx[l] = fixed_point(s[l] * level.size[0]);
                fy[l] = fixed_point(t[l] * level.size[1]);
            }
            return level.bilinear_lanes(&fx, &fy);
        }
        for (k, &lod) in lods.iter().enumerate() {
            let (first, second, filter) = self.select(lod);
            let lanes = [2 * k, 2 * k + 1, 8 + 2 * k, 9 + 2 * k];
            if lanes[3] >= N {
                continue;
            }
            let (qs, qt) = (lanes.map(|l| s[l]), lanes.map(|l| t[l]));
            let mut texels = quad_texels(PotLevel::new(&self.images[first]), filter, &qs, &qt);
            if let Some((index, weight)) = second {
                let far = quad_texels(PotLevel::new(&self.images[index]), filter, &qs, &qt);
                for (texel, far) in texels.iter_mut().zip(far) {
                    *texel = lerp_packed(*texel, far, weight as u32);
                }
            }
            for (i, &lane) in lanes.iter().enumerate() {
                out[lane] = texels[i];
            }
        }
        out
    }
}

/// The texels of one quad's four lanes at (s, t) from `level`.
#[inline(always)]
fn quad_texels(level: PotLevel, filter: Filter, s: &[f32; 4], t: &[f32; 4]) -> [u32; 4] {
    match filter {
        Filter::Nearest => std::array::from_fn(|i| level.nearest(s[i], t[i])),
        _ => {
            let fx = s.map(|s| fixed_point(s * level.size[0]));
            let fy = t.map(|t| fixed_point(t * level.size[1]));
            level.bilinear_lanes(&fx, &fy)
        }
    }
}

/// What a malformed level reads as (see [`PotLevel::new`]).
static BLACK: [[u8; 4]; 1] = [[0; 4]];

/// One power-of-two level without border as [`Sampler::sample_span`] reads it:
/// [`plain_2d`] under REPEAT, the wraps as masks.
struct PotLevel<'a> {
    texels: &'a [[u8; 4]],
    width: usize,
    size: [f32; 2],
    mask: [i32; 2],
}

impl<'a> PotLevel<'a> {
    #[inline(always)]
    fn new(image: &'a MipImage) -> Self {
        let texels = match &image.level.texels {
            Texels::Color(texels) => texels.as_slice(),
            Texels::Depth(_) => &[],
        };
        let [w, h, _] = image.size;
        // A level too short for its size (never made so) reads nothing: texel 0 only.
        let fits = texels.len() >= image.stride[1] * h as usize && image.stride[1] >= w as usize;
        let (texels, mask) =
            if fits && !texels.is_empty() { (texels, [w - 1, h - 1]) } else { (&BLACK[..], [0, 0]) };
        PotLevel { texels, width: image.stride[1], size: [w as f32, h as f32], mask }
    }

    /// Texel (i, j), both masked into the level.
    #[inline(always)]
    fn at(&self, i: i32, j: i32) -> u32 {
        let index = (j & self.mask[1]) as usize * self.width + (i & self.mask[0]) as usize;
        debug_assert!(index < self.texels.len());
        // SAFETY: i & mask < w ≤ width and j & mask < h, and the level holds width · h
        // texels (a level without border: width = w); `new` checks the length.
        u32::from_ne_bytes(unsafe { *self.texels.get_unchecked(index) })
    }

    #[inline(always)]
    fn nearest(&self, s: f32, t: f32) -> u32 {
        self.at(floor_to_int(s * self.size[0]) & self.mask[0], floor_to_int(t * self.size[1]) & self.mask[1])
    }

    /// Bilinear at the fixed-point positions ([`fixed_point`]) fx, fy of each lane:
    /// the four texels of every lane gathered first, then lerped lane-wise (which
    /// vectorizes; the gather does not).
    #[inline(always)]
    fn bilinear_lanes<const N: usize>(&self, fx: &[i32; N], fy: &[i32; N]) -> [u32; N] {
        let mut corners = [[0u32; N]; 4];
        for l in 0..N {
            let (x0, y0) = (fx[l] >> 8, fy[l] >> 8);
            corners[0][l] = self.at(x0, y0);
            corners[1][l] = self.at(x0 + 1, y0);
            corners[2][l] = self.at(x0, y0 + 1);
            corners[3][l] = self.at(x0 + 1, y0 + 1);
        }
        let mut out = [0u32; N];
        for l in 0..N {
            let (wx, wy) = ((fx[l] & 0xFF) as u32, (fy[l] & 0xFF) as u32);
            let lower = lerp_packed(corners[0][l], corners[1][l], wx);
            let upper = lerp_packed(corners[2][l], corners[3][l], wx);
            out[l] = lerp_packed(lower, upper, wy);
        }
        out
    }
}

/// One level of a 2D colour texture without border texels, filtered at `c` in a wrap
/// mode that never reads the border colour: the texels' indices straight from the
/// wrapped coordinates, the same texels and weights as the general form of
/// [`Sampler::color`] picks.
#[inline(always)]
fn plain_2d(texels: &[[u8; 4]], image: &MipImage, wrap: [Wrap; 3], filter: Filter, c: [f32; 3]) -> u32 {
    let [w, h, _] = image.size;
    let width = image.stride[1];
    let at = |i: i32, j: i32| u32::from_ne_bytes(texels[j as usize * width + i as usize]);
    if filter == Filter::Nearest {
        return at(wrap_nearest(wrap[0], c[0], w, 0), wrap_nearest(wrap[1], c[1], h, 0));
    }
    let (x0, x1, wx) = wrap_linear(wrap[0], c[0], w, 0);
    let (y0, y1, wy) = wrap_linear(wrap[1], c[1], h, 0);
    let (wx, wy) = (wx as u32, wy as u32);
    lerp_packed(lerp_packed(at(x0, y0), at(x1, y0), wx), lerp_packed(at(x0, y1), at(x1, y1), wx), wy)
}

/// A packed RGBA8 texel as components.
#[inline(always)]
fn unpack(texel: u32) -> [i32; 4] {
    texel.to_ne_bytes().map(i32::from)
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

    /// a + (b − a)·w/256 for 8-bit values and an 8-bit weight.
    #[inline]
    fn lerp8(a: i32, b: i32, weight: i32) -> i32 {
        a + (((b - a) * weight) >> 8)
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
        assert!(matches!(wrap_nearest(Wrap::ClampToBorder, f32::NAN, 4, 0), BORDER | 0..=3));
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
    fn packed_lerp_is_the_per_component_lerp() {
        let texels = [0u32, 0xFFFF_FFFF, 0x8040_20FF, 0x0102_0304, 0xFF00_FF00, 0x7F80_817E];
        for &a in &texels {
            for &b in &texels {
                for w in [0, 1, 77, 128, 200, 255] {
                    let want: [i32; 4] = std::array::from_fn(|k| lerp8(unpack(a)[k], unpack(b)[k], w as i32));
                    assert_eq!(unpack(lerp_packed(a, b, w)), want, "{a:08x} {b:08x} {w}");
                }
            }
        }
        for v in [-2.5f32, -1.0, -0.25, 0.0, 0.75, 3.0, 1e20, -1e20, f32::NAN] {
            let want = if v.is_nan() { 0.0 } else { v.floor().clamp(i32::MIN as f32, i32::MAX as f32) };
            assert_eq!(floor_to_int(v) as f32, want, "{v}");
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
        // Crossed or NaN limits do not panic: MIN_LOD wins, a NaN limit is ignored.
        let mut data = texture(vec![level(4, 4, vec![[1; 4]; 16])], nearest());
        data.params.min_lod = 5.0;
        data.params.max_lod = 2.0;
        let crossed = Sampler::new(TextureTarget::D2, &data, 0.0).unwrap();
        assert_eq!(crossed.lod([0.25, 0.0, 0.0], [0.0; 3], [0.0; 3]), 5.0);
        data.params.min_lod = f32::NAN;
        data.params.max_lod = f32::NAN;
        for filter in [Filter::NearestMipmapNearest, Filter::LinearMipmapLinear, Filter::Nearest] {
            data.params.min_filter = filter;
            data.params.max_level = 0;
            let nan = Sampler::new(TextureTarget::D2, &data, f32::NAN).unwrap();
            let lod = nan.lod([0.25, 0.0, 0.0], [0.0; 3], [0.0; 3]);
            assert_eq!(nan.sample([0.5, 0.5, 0.0], lod), [1.0 / 255.0; 4]);
            assert_eq!(nan.sample([0.5, 0.5, 0.0], f32::NAN), [1.0 / 255.0; 4]);
        }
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
