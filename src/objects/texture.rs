//! Texture objects (GL 2.1 §3.8.12): a target, the sampling parameters of §3.8.4, and
//! per face (six for a cube map, one otherwise) the array of mipmap levels, each an
//! image or nothing.
//!
//! **Texel storage.** A level keeps the internal format the program asked for (what
//! `GL_TEXTURE_INTERNAL_FORMAT` reports) and its *base* format (table 3.15), and stores
//! its texels as the base format's components expanded to R, G, B, A by table 3.20 of
//! §3.8.13 — ALPHA as (0, 0, 0, A), LUMINANCE as (L, L, L, 1), LUMINANCE_ALPHA as (L, L,
//! L, A), INTENSITY as (I, I, I, I), RGB as (R, G, B, 1) — 8 bits per component, row-major,
//! bottom row (t = 0) first, image by image (r = 0 first), border texels included. 8 bits
//! is what Mesa's software drivers store for every unsized and 8-bit sized format (and
//! for the smaller sized ones, which have at most 8 bits per component); the sizes it
//! reports (`GL_TEXTURE_RED_SIZE`, …) are 8 for the components the base format has.
//! Depth textures keep each texel's depth as an `f32` in [0, 1] (24 bits or more of
//! precision, as Mesa's `Z24`/`Z32F` choices). A sampler reads a level as it stands,
//! picked once per draw, so the storage is plain arrays with no per-texel format switch.

use std::sync::{Arc, Mutex};

/// What a texture object is bound to (fixed at its first bind, §3.8.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextureTarget {
    D1,
    D2,
    D3,
    CubeMap,
}

impl TextureTarget {
    /// Images per level: 6 for a cube map (§3.8.6), else 1.
    pub fn faces(self) -> usize {
        if self == TextureTarget::CubeMap { 6 } else { 1 }
    }

    /// How many dimensions its images have.
    pub fn dimensions(self) -> usize {
        match self {
            TextureTarget::D1 => 1,
            TextureTarget::D2 | TextureTarget::CubeMap => 2,
            TextureTarget::D3 => 3,
        }
    }

    pub const ALL: [TextureTarget; 4] =
        [TextureTarget::D1, TextureTarget::D2, TextureTarget::D3, TextureTarget::CubeMap];
}

/// A base internal format (GL 2.1 table 3.15).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    DepthComponent,
}

impl BaseFormat {
    /// Which of R, G, B, A, luminance, intensity, depth the format has, for the size
    /// queries (§6.1.3): `[red, green, blue, alpha, luminance, intensity, depth]`.
    pub fn has(self) -> [bool; 7] {
        use BaseFormat::*;
        match self {
            Alpha => [false, false, false, true, false, false, false],
            Luminance => [false, false, false, false, true, false, false],
            LuminanceAlpha => [false, false, false, true, true, false, false],
            Intensity => [false, false, false, false, false, true, false],
            Rgb => [true, true, true, false, false, false, false],
            Rgba => [true, true, true, true, false, false, false],
            DepthComponent => [false, false, false, false, false, false, true],
        }
    }

    /// An R, G, B, A colour (components in [0, 1]) as stored for this base format: the
    /// components it keeps, expanded by table 3.20 (see the module docs).
    #[inline]
    pub fn expand(self, [r, g, b, a]: [u8; 4]) -> [u8; 4] {
        use BaseFormat::*;
        match self {
            Alpha => [0, 0, 0, a],
            // Luminance comes from red (§3.6.5 "Conversion to L" does not apply to
            // textures: table 3.15 takes R as L and as I).
            Luminance => [r, r, r, 255],
            LuminanceAlpha => [r, r, r, a],
            Intensity => [r, r, r, r],
            Rgb => [r, g, b, 255],
            Rgba | DepthComponent => [r, g, b, a],
        }
    }
}

/// A level's texels (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub enum Texels {
    Color(Vec<[u8; 4]>),
    Depth(Vec<f32>),
}

/// One mipmap level of one face: an image with its border.
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    /// Sizes including the border (2·border added), as `glTexImage` was given them.
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    pub border: usize,
    /// The `internalformat` argument, as `GL_TEXTURE_INTERNAL_FORMAT` reports it.
    pub internal_format: u32,
    pub base: BaseFormat,
    pub texels: Texels,
}

impl Level {
    /// The border in each dimension: the level's border in the dimensions its target
    /// has, none in the others. (A dimension the target lacks has size 1, which no
    /// bordered size is: with a border, sizes are at least 2.)
    pub fn borders(&self) -> [usize; 3] {
        let b = self.border;
        [self.width, self.height, self.depth].map(|s| if s >= 2 * b && s > 1 { b } else { 0 })
    }

    /// The sizes without the border.
    pub fn inner_size(&self) -> [usize; 3] {
        let b = self.borders();
        [self.width - 2 * b[0], self.height - 2 * b[1], self.depth - 2 * b[2]]
    }

    /// The index of texel (i, j, k), counted from the corner of the border.
    #[inline]
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        (k * self.height + j) * self.width + i
    }
}

/// A minification or magnification filter (§3.8.8, §3.8.9).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Filter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
}

impl Filter {
    /// Whether the filter reads more than the base level (then mipmap completeness
    /// applies, §3.8.10).
    pub fn uses_mipmaps(self) -> bool {
        !matches!(self, Filter::Nearest | Filter::Linear)
    }
}

/// A wrap mode (§3.8.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

/// `GL_TEXTURE_COMPARE_FUNC` and friends share `CompareFunc` with the depth test.
pub use crate::state::fragment::CompareFunc;

/// What a depth texture returns when sampled (`GL_DEPTH_TEXTURE_MODE`, §3.8.13).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DepthMode {
    Luminance,
    Intensity,
    Alpha,
}

/// A texture object's parameters (GL 2.1 table 6.18; initial values from §3.8.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextureParams {
    pub min_filter: Filter,
    pub mag_filter: Filter,
    pub wrap: [Wrap; 3],
    pub border_color: [f32; 4],
    pub priority: f32,
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: u32,
    pub max_level: u32,
    pub lod_bias: f32,
    pub max_anisotropy: f32,
    pub generate_mipmap: bool,
    pub depth_mode: DepthMode,
    /// `GL_TEXTURE_COMPARE_MODE` is `GL_COMPARE_R_TO_TEXTURE`.
    pub compare: bool,
    pub compare_func: CompareFunc,
}

impl Default for TextureParams {
    fn default() -> Self {
        TextureParams {
            min_filter: Filter::NearestMipmapLinear,
            mag_filter: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border_color: [0.0; 4],
            priority: 1.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            max_anisotropy: 1.0,
            generate_mipmap: false,
            depth_mode: DepthMode::Luminance,
            compare: false,
            compare_func: CompareFunc::Lequal,
        }
    }
}

/// The mutable part of a texture object.
#[derive(Debug, Clone)]
pub struct TextureData {
    pub params: TextureParams,
    /// Per face, per level (index = level number), the image if one was specified.
    /// Shared: a draw samples the images it was issued with (`pipeline::sampler` holds
    /// them), and a change to an image a queued draw still holds copies it first.
    pub faces: Vec<Vec<Option<Arc<Level>>>>,
}

impl TextureData {
    /// No images, the initial parameters, the faces of `target`.
    pub fn new(target: TextureTarget) -> Self {
        TextureData { params: TextureParams::default(), faces: vec![Vec::new(); target.faces()] }
    }

    /// The image of `face` at `level`, if specified.
    pub fn level(&self, face: usize, level: usize) -> Option<&Level> {
        self.faces.get(face)?.get(level)?.as_deref()
    }

    /// The shared image of `face` at `level`, if specified (what a draw keeps).
    pub fn shared_level(&self, face: usize, level: usize) -> Option<&Arc<Level>> {
        self.faces.get(face)?.get(level)?.as_ref()
    }

    /// The image of `face` at `level` for changing, copied first if a draw still
    /// samples it.
    pub fn level_mut(&mut self, face: usize, level: usize) -> Option<&mut Level> {
        self.faces.get_mut(face)?.get_mut(level)?.as_mut().map(Arc::make_mut)
    }

    /// Sets (or, with `None`, clears) the image of `face` at `level`.
    pub fn set_level(&mut self, face: usize, level: usize, image: Option<Level>) {
        let levels = &mut self.faces[face];
        if levels.len() <= level {
            if image.is_none() {
                return;
            }
            levels.resize(level + 1, None);
        }
        levels[level] = image.map(Arc::new);
        while levels.last().is_some_and(Option::is_none) {
            levels.pop();
        }
    }
}

impl TextureData {
    /// `GL_GENERATE_MIPMAP` (GL 2.1 §3.8.8): after level `level` of `face` changed,
    /// when it is the base level and the parameter is set, the levels below follow.
    pub fn generate_mipmaps_if_asked(&mut self, face: usize, level: usize) {
        if self.params.generate_mipmap && level == self.params.base_level as usize {
            self.generate_mipmaps(face, level);
        }
    }

    /// Replaces the levels below `base` of `face` by the chain of 2×2 (2×2×2 for 3D)
    /// box-filtered images down to 1×1 (each size halved and floored, at least 1; a
    /// texel of an odd size's last row or column is dropped, as Mesa's box filter
    /// does). Borders are not kept (the new levels have none). Nothing happens without
    /// a base image, or when memory runs out (the levels stay as they were).
    pub fn generate_mipmaps(&mut self, face: usize, base: usize) {
        let Some(top) = self.level(face, base).cloned() else { return };
        let mut size = top.inner_size();
        // An empty image has no smaller levels.
        if size.contains(&0) {
            return;
        }
        // The inner image of the base level, without its border.
        let mut current = inner_texels(&top);
        let mut level = base;
        while size.iter().any(|&s| s > 1) {
            let next = size.map(|s| (s / 2).max(1));
            let Some(texels) = box_filter(&current, size, next) else { return };
            level += 1;
            self.set_level(
                face,
                level,
                Some(Level {
                    width: next[0],
                    height: next[1],
                    depth: next[2],
                    border: 0,
                    internal_format: top.internal_format,
                    base: top.base,
                    texels: texels.clone(),
                }),
            );
            current = texels;
            size = next;
        }
    }
}

/// A level's texels without the border.
fn inner_texels(level: &Level) -> Texels {
    let [w, h, d] = level.inner_size();
    let [bx, by, bz] = level.borders();
    let indices =
        (0..d).flat_map(|k| (0..h).flat_map(move |j| (0..w).map(move |i| (i + bx, j + by, k + bz))));
    match &level.texels {
        Texels::Color(t) => Texels::Color(indices.map(|(i, j, k)| t[level.index(i, j, k)]).collect()),
        Texels::Depth(t) => Texels::Depth(indices.map(|(i, j, k)| t[level.index(i, j, k)]).collect()),
    }
}

/// One level down: each texel the average of the 2 (per dimension that shrinks) source
/// texels it covers, rounded to nearest.
fn box_filter(src: &Texels, [sw, sh, sd]: [usize; 3], [w, h, d]: [usize; 3]) -> Option<Texels> {
    // Per dimension, the source coordinates a texel averages: 2i and 2i + 1, or i twice
    // when that dimension does not shrink (size 1).
    let pick = |i: usize, s: usize, n: usize| if s == n { [i, i] } else { [2 * i, 2 * i + 1] };
    let count = w.checked_mul(h)?.checked_mul(d)?;
    let at = |i: usize, j: usize, k: usize| (k * sh + j) * sw + i;
    match src {
        Texels::Color(t) => {
            let mut out = Vec::new();
            out.try_reserve_exact(count).ok()?;
            for k in 0..d {
                for j in 0..h {
                    for i in 0..w {
                        let mut sum = [0u32; 4];
                        for kk in pick(k, sd, d) {
                            for jj in pick(j, sh, h) {
                                for ii in pick(i, sw, w) {
                                    let p = t[at(ii, jj, kk)];
                                    for c in 0..4 {
                                        sum[c] += p[c] as u32;
                                    }
                                }
                            }
                        }
                        out.push(sum.map(|v| ((v + 4) / 8) as u8));
                    }
                }
            }
            Some(Texels::Color(out))
        }
        Texels::Depth(t) => {
            let mut out = Vec::new();
            out.try_reserve_exact(count).ok()?;
            for k in 0..d {
                for j in 0..h {
                    for i in 0..w {
                        let mut sum = 0.0f32;
                        for kk in pick(k, sd, d) {
                            for jj in pick(j, sh, h) {
                                for ii in pick(i, sw, w) {
                                    sum += t[at(ii, jj, kk)];
                                }
                            }
                        }
                        out.push(sum / 8.0);
                    }
                }
            }
            Some(Texels::Depth(out))
        }
    }
}

/// A texture object, shared through `Arc` by its name table entry and its bind points
/// (name 0: a context's default texture of a target, §3.8.12).
#[derive(Debug)]
pub struct Texture {
    pub name: u32,
    pub target: TextureTarget,
    pub data: Mutex<TextureData>,
}

impl Texture {
    /// A new texture object with no images and the initial parameters.
    pub fn new(name: u32, target: TextureTarget) -> Self {
        Texture { name, target, data: Mutex::new(TextureData::new(target)) }
    }
}
