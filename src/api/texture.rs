//! Texture objects, images, parameters and environments at the API (GL 2.1 §3.8):
//! `glGenTextures`, `glBindTexture`, `glDeleteTextures`, `glIsTexture`,
//! `glPrioritizeTextures`, `glAreTexturesResident` (§3.8.12); `glTexImage1D/2D/3D` and
//! `glTexSubImage1D/2D/3D` (§3.8.1–§3.8.2) with proxy targets (§3.8.11);
//! `glTexParameter*` (§3.8.4); `glTexEnv*` (§3.8.13); `glActiveTexture` (§2.7); and
//! the queries `glGetTexParameter*`, `glGetTexLevelParameter*`, `glGetTexEnv*`,
//! `glGetTexImage` (§6.1.3–§6.1.4).
//!
//! An image is specified in three steps, each of which can fail with the spec's error
//! before anything changes: [`ImageSpec`] decodes and checks the arguments against the
//! limits; the source bytes (client memory or the pixel unpack buffer) are unpacked row
//! by row as `glDrawPixels` reads them, through the pixel transfer (§3.8.1: "as if
//! they were drawn"), into the level's storage (`objects::texture`); and only then is
//! the level put into the texture object. Proxy targets run the same checks and record
//! the sizes without texels; an image too large for minigl leaves the proxy's level
//! state zero, as §3.8.11 says, where the real target reports `GL_INVALID_VALUE`.

use super::buffer::checked_count;
use super::params::Values;
use super::pixel_rect::{UnpackSource, format_type};
use super::{Gl, StateValue};
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::{Command, TexImageCommand, TexSubImageCommand};
use crate::objects::lock;
use crate::objects::texture::{
    BaseFormat, CompareFunc, DepthMode, Filter, Level, Texels, Texture, TextureData, TextureTarget, Wrap,
};
use crate::pipeline::fragment::to_unorm8;
use crate::pipeline::sampler::Sampler;
use crate::pipeline::texenv::{Env, Texturing, UnitStage};
use crate::pixel::pack::{Image, PackSource, PackTransfer, Packer};
use crate::pixel::transfer::{ColorTransfer, IndexToRgba};
use crate::pixel::unpack::Unpacker;
use crate::pixel::{PixelFormat, PixelFormatType, PixelLayout, PixelType};
use crate::state::PixelStoreModes;
use crate::state::attrib::SavedTextures;
use crate::state::enable::{MAX_TEXTURE_UNITS, UnitCap};
use crate::state::texture::{CombineFunc, CombineOperand, CombineSource, EnvMode, TextureUnit};
use crate::types::*;
use std::ffi::c_void;
use std::sync::Arc;

/// `GL_MAX_TEXTURE_SIZE` and `GL_MAX_CUBE_MAP_TEXTURE_SIZE` (llvmpipe's: 2^14).
pub const MAX_TEXTURE_SIZE: usize = 16384;
/// `GL_MAX_3D_TEXTURE_SIZE` (llvmpipe's: 2^11).
pub const MAX_3D_TEXTURE_SIZE: usize = 2048;
/// `GL_MAX_TEXTURE_LOD_BIAS` (Mesa's), which the sampler clamps the biases to.
pub use crate::pipeline::sampler::MAX_TEXTURE_LOD_BIAS;
/// `GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT` (llvmpipe's).
pub const MAX_ANISOTROPY: f32 = 16.0;
/// `GL_TEXTURE_MAX_ANISOTROPY_EXT` and its limit (EXT_texture_filter_anisotropic).
pub const TEXTURE_MAX_ANISOTROPY_EXT: GLenum = 0x84FE;
pub const MAX_TEXTURE_MAX_ANISOTROPY_EXT: GLenum = 0x84FF;

/// The unit enable bits of the four texture targets.
const TARGET_BITS: u8 = 1 << UnitCap::Texture1D as u8
    | 1 << UnitCap::Texture2D as u8
    | 1 << UnitCap::Texture3D as u8
    | 1 << UnitCap::TextureCubeMap as u8;

fn bind_target(target: GLenum) -> Option<TextureTarget> {
    Some(match target {
        gl::TEXTURE_1D => TextureTarget::D1,
        gl::TEXTURE_2D => TextureTarget::D2,
        gl::TEXTURE_3D => TextureTarget::D3,
        gl::TEXTURE_CUBE_MAP => TextureTarget::CubeMap,
        _ => return None,
    })
}

/// The target of an image command: which kind of texture, which cube face, and whether
/// it is the proxy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct ImageTarget {
    target: TextureTarget,
    face: usize,
    proxy: bool,
}

/// The image targets of a `dims`-dimensional image command (§3.8.1, §3.8.6).
fn image_target(target: GLenum, dims: usize) -> Option<ImageTarget> {
    let real = |target, face| Some(ImageTarget { target, face, proxy: false });
    let proxy = |target| Some(ImageTarget { target, face: 0, proxy: true });
    match (dims, target) {
        (1, gl::TEXTURE_1D) => real(TextureTarget::D1, 0),
        (1, gl::PROXY_TEXTURE_1D) => proxy(TextureTarget::D1),
        (2, gl::TEXTURE_2D) => real(TextureTarget::D2, 0),
        (2, gl::PROXY_TEXTURE_2D) => proxy(TextureTarget::D2),
        (2, gl::PROXY_TEXTURE_CUBE_MAP) => proxy(TextureTarget::CubeMap),
        (2, t) if (gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&t) => {
            real(TextureTarget::CubeMap, (t - gl::TEXTURE_CUBE_MAP_POSITIVE_X) as usize)
        }
        (3, gl::TEXTURE_3D) => real(TextureTarget::D3, 0),
        (3, gl::PROXY_TEXTURE_3D) => proxy(TextureTarget::D3),
        _ => None,
    }
}

/// The base format of an `internalformat` argument (GL 2.1 tables 3.15–3.16, and the
/// numbers 1–4 of GL 1.0).
fn base_format(internal: GLint) -> Option<BaseFormat> {
    use BaseFormat::*;
    Some(match internal as GLenum {
        1 | gl::LUMINANCE | gl::LUMINANCE4 | gl::LUMINANCE8 | gl::LUMINANCE12 | gl::LUMINANCE16 => Luminance,
        2
        | gl::LUMINANCE_ALPHA
        | gl::LUMINANCE4_ALPHA4
        | gl::LUMINANCE6_ALPHA2
        | gl::LUMINANCE8_ALPHA8
        | gl::LUMINANCE12_ALPHA4
        | gl::LUMINANCE12_ALPHA12
        | gl::LUMINANCE16_ALPHA16 => LuminanceAlpha,
        3 | gl::RGB | gl::R3_G3_B2 | gl::RGB4 | gl::RGB5 | gl::RGB8 | gl::RGB10 | gl::RGB12 | gl::RGB16 => {
            Rgb
        }
        4
        | gl::RGBA
        | gl::RGBA2
        | gl::RGBA4
        | gl::RGB5_A1
        | gl::RGBA8
        | gl::RGB10_A2
        | gl::RGBA12
        | gl::RGBA16 => Rgba,
        gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 | gl::ALPHA12 | gl::ALPHA16 => Alpha,
        gl::INTENSITY | gl::INTENSITY4 | gl::INTENSITY8 | gl::INTENSITY12 | gl::INTENSITY16 => Intensity,
        gl::DEPTH_COMPONENT | gl::DEPTH_COMPONENT16 | gl::DEPTH_COMPONENT24 | gl::DEPTH_COMPONENT32 => {
            DepthComponent
        }
        _ => return None,
    })
}

/// The largest size of a level-0 image of `target`, border excluded.
fn max_size(target: TextureTarget) -> usize {
    if target == TextureTarget::D3 { MAX_3D_TEXTURE_SIZE } else { MAX_TEXTURE_SIZE }
}

/// A validated `glTexImage` call.
#[derive(Debug, Clone, Copy)]
struct ImageSpec {
    at: ImageTarget,
    level: usize,
    internal_format: GLenum,
    base: BaseFormat,
    /// Sizes with the border: [width, height, depth].
    size: [usize; 3],
    border: usize,
    ft: PixelFormatType,
    /// The image is larger than minigl holds (a proxy then records zeros).
    too_large: bool,
}

impl Gl {
    /// The texturing of a draw (GL 2.1 §3.8.15): per unit, the target of highest
    /// priority that is enabled (cube map, 3D, 2D, 1D) and its texture as a sampler,
    /// with the unit's environment; a unit whose texture is not complete is left out
    /// (disabled, §3.8.10). `None` when no unit is left.
    pub(crate) fn texturing(&self) -> Option<Arc<Texturing>> {
        const PRIORITY: [(UnitCap, TextureTarget); 4] = [
            (UnitCap::TextureCubeMap, TextureTarget::CubeMap),
            (UnitCap::Texture3D, TextureTarget::D3),
            (UnitCap::Texture2D, TextureTarget::D2),
            (UnitCap::Texture1D, TextureTarget::D1),
        ];
        if self.state.enables.units.iter().all(|&bits| bits & TARGET_BITS == 0) {
            return None;
        }
        let mut units = Vec::new();
        for (unit, state) in self.state.textures.units.iter().enumerate() {
            let Some(&(_, target)) = PRIORITY.iter().find(|(cap, _)| self.state.enables.get_unit(unit, *cap))
            else {
                continue;
            };
            let texture = &state.bound[target as usize];
            let Some(sampler) = Sampler::new(target, &lock(&texture.data), state.env.lod_bias) else {
                continue;
            };
            units.push(UnitStage { unit, env: Env::new(&state.env, sampler.base_format), sampler });
        }
        (!units.is_empty()).then(|| Arc::new(Texturing { units }))
    }

    /// The object bound to `target` on the active unit.
    fn bound_texture(&self, target: TextureTarget) -> Arc<Texture> {
        self.state.textures.units[self.state.active_texture].bound[target as usize].clone()
    }

    // ---- Objects (§3.8.12) ----------------------------------------------------------

    pub fn gen_textures(&mut self, n: GLsizei, textures: &mut [GLuint]) {
        const CALL: &str = "glGenTextures";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let n = checked_count(CALL, n, textures.len())?;
            let names = lock(&self.share.textures)
                .reserve(n)
                .ok_or_else(|| GlError::out_of_memory(CALL, format!("no room for {n} more names")))?;
            textures[..n].copy_from_slice(&names);
            Ok(())
        })();
        self.record(r)
    }

    /// Deletes textures; 0 and unused names are ignored. A deleted texture bound to a
    /// unit of this context is replaced there by the default texture (§3.8.12).
    pub fn delete_textures(&mut self, n: GLsizei, textures: &[GLuint]) {
        const CALL: &str = "glDeleteTextures";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = checked_count(CALL, n, textures.len()).map(|n| {
            for &name in textures[..n].iter().filter(|&&name| name != 0) {
                let Some(texture) = lock(&self.share.textures).remove(name) else { continue };
                let defaults = self.state.textures.defaults.clone();
                for unit in &mut self.state.textures.units {
                    for (bound, default) in unit.bound.iter_mut().zip(&defaults) {
                        if Arc::ptr_eq(bound, &texture) {
                            *bound = default.clone();
                        }
                    }
                }
            }
        });
        self.record(r)
    }

    /// Whether `texture` names a texture object (a reserved name becomes one at its
    /// first bind).
    pub fn is_texture(&mut self, texture: GLuint) -> GLboolean {
        if self.reject_in_begin_end("glIsTexture") {
            return 0;
        }
        (texture != 0 && lock(&self.share.textures).get(texture).is_some()) as GLboolean
    }

    /// `glBindTexture`: a new name becomes a texture of `target`; a texture first bound
    /// to another target is `GL_INVALID_OPERATION`.
    pub fn bind_texture(&mut self, target: GLenum, texture: GLuint) {
        const CALL: &str = "glBindTexture";
        if self.lists.recording {
            return self.compile(Command::BindTexture(target, texture));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let t = bind_target(target).ok_or_else(|| GlError::invalid_enum(CALL, "target", target))?;
            let object = if texture == 0 {
                self.state.textures.defaults[t as usize].clone()
            } else {
                let object = lock(&self.share.textures).get_or_create(texture, || Texture::new(texture, t));
                if object.target != t {
                    return Err(GlError::invalid_operation(
                        CALL,
                        format!("texture {texture} is a {:?} texture, not {t:?}", object.target),
                    ));
                }
                object
            };
            self.state.textures.units[self.state.active_texture].bound[t as usize] = object;
            Ok(())
        })();
        self.record(r)
    }

    /// `glPrioritizeTextures`: sets each named texture's priority, clamped to [0, 1];
    /// names that are not textures are skipped.
    pub fn prioritize_textures(&mut self, n: GLsizei, textures: &[GLuint], priorities: &[GLclampf]) {
        const CALL: &str = "glPrioritizeTextures";
        if self.lists.recording {
            let n = n.max(0) as usize;
            let pairs = textures.iter().copied().zip(priorities.iter().copied()).take(n).collect();
            return self.compile(Command::PrioritizeTextures(pairs));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = checked_count(CALL, n, textures.len().min(priorities.len())).map(|n| {
            for (&name, &p) in textures[..n].iter().zip(priorities) {
                let object = (name != 0).then(|| lock(&self.share.textures).get(name).cloned()).flatten();
                if let Some(object) = object {
                    lock(&object.data).params.priority = p.clamp(0.0, 1.0);
                }
            }
        });
        self.record(r)
    }

    /// `glAreTexturesResident`: every texture is resident (all memory is texture
    /// memory), so `GL_TRUE` with `residences` untouched; a name that is not a texture
    /// (or 0) is `GL_INVALID_VALUE`.
    pub fn are_textures_resident(
        &mut self,
        n: GLsizei,
        textures: &[GLuint],
        residences: &mut [GLboolean],
    ) -> GLboolean {
        const CALL: &str = "glAreTexturesResident";
        if self.reject_in_begin_end(CALL) {
            return 0;
        }
        let r = (|| {
            let n = checked_count(CALL, n, textures.len())?;
            let table = lock(&self.share.textures);
            if let Some(&bad) = textures[..n].iter().find(|&&t| t == 0 || table.get(t).is_none()) {
                return Err(GlError::invalid_value(CALL, format!("{bad} is not a texture")));
            }
            let _ = residences;
            Ok(gl::TRUE)
        })();
        self.record(r)
    }

    /// `glActiveTexture` (§2.7): `GL_TEXTUREi`, i below `GL_MAX_TEXTURE_UNITS`.
    pub fn active_texture(&mut self, texture: GLenum) {
        const CALL: &str = "glActiveTexture";
        if self.lists.recording {
            return self.compile(Command::ActiveTexture(texture));
        }
        let unit = texture.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return self.errors.record(GlError::invalid_enum(CALL, "texture", texture));
        }
        self.state.active_texture = unit;
    }

    // ---- Images (§3.8.1) ------------------------------------------------------------

    #[allow(clippy::too_many_arguments)]
    fn plan_image(
        &self,
        call: &'static str,
        dims: usize,
        target: GLenum,
        level: GLint,
        internal_format: GLint,
        size: [GLsizei; 3],
        border: GLint,
        format: GLenum,
        type_: GLenum,
    ) -> GlResult<ImageSpec> {
        if self.in_begin_end() {
            return Err(GlError::invalid_operation(call, "not allowed between glBegin and glEnd"));
        }
        let at = image_target(target, dims).ok_or_else(|| GlError::invalid_enum(call, "target", target))?;
        // Format and type enums first (INVALID_ENUM), as Mesa checks them; stencil
        // indices fit no texture format (GL_INVALID_OPERATION, as Mesa reports a
        // format that does not match the internal format).
        let ft = format_type(call, format, type_)?;
        if ft.ty == PixelType::Bitmap {
            return Err(GlError::invalid_enum(call, "type", type_));
        }
        if ft.format == PixelFormat::StencilIndex {
            return Err(GlError::invalid_operation(call, "stencil indices are no texture data"));
        }
        let max = max_size(at.target);
        let max_level = max.trailing_zeros() as i64;
        if level < 0 || level as i64 > max_level {
            return Err(GlError::invalid_value(call, format!("level {level} is outside 0..={max_level}")));
        }
        let base = base_format(internal_format)
            .ok_or_else(|| GlError::invalid_value(call, format!("internalformat 0x{internal_format:X}")))?;
        if border != 0 && border != 1 {
            return Err(GlError::invalid_value(call, format!("border {border} is not 0 or 1")));
        }
        let border = border as usize;
        let mut sizes = [1usize; 3];
        for (d, (&s, out)) in size.iter().zip(&mut sizes).enumerate().take(dims) {
            // Each size holds the border on both sides (§3.8.1): at least 2·border.
            if s < 0 || (s as usize) < 2 * border {
                return Err(GlError::invalid_value(call, format!("size {s} of dimension {d} is too small")));
            }
            *out = s as usize;
        }
        if at.target == TextureTarget::CubeMap && sizes[0] != sizes[1] {
            return Err(GlError::invalid_value(call, "cube map faces must be square"));
        }
        let limit = (max >> level) + 2 * border;
        let too_large = sizes[..dims].iter().any(|&s| s > limit);
        if too_large && !at.proxy {
            return Err(GlError::invalid_value(
                call,
                format!("an image larger than {limit} at level {level}"),
            ));
        }
        // §3.8.1: DEPTH_COMPONENT data only for depth textures, and depth textures only
        // in 1D and 2D (GL 2.1; cube maps from GL 3.0).
        let depth_data = ft.format == PixelFormat::DepthComponent;
        if depth_data != (base == BaseFormat::DepthComponent) {
            return Err(GlError::invalid_operation(call, "format and internalformat disagree on depth"));
        }
        if base == BaseFormat::DepthComponent && !matches!(at.target, TextureTarget::D1 | TextureTarget::D2) {
            return Err(GlError::invalid_operation(call, "depth textures are 1D or 2D"));
        }
        Ok(ImageSpec {
            at,
            level: level as usize,
            internal_format: internal_format as GLenum,
            base,
            size: sizes,
            border,
            ft,
            too_large,
        })
    }

    /// The unpack layout of a `w × h × d` image (§3.8.1: images of `UNPACK_IMAGE_HEIGHT`
    /// rows, `UNPACK_SKIP_IMAGES` skipped): the layout of one image (its skips
    /// included), the bytes from one image to the next, and the extent of all.
    fn image_layout(
        call: &'static str,
        ft: PixelFormatType,
        [w, h, d]: [usize; 3],
        modes: &PixelStoreModes,
    ) -> GlResult<(PixelLayout, usize, usize)> {
        let overflow = || GlError::invalid_value(call, "the unpack modes address more memory than exists");
        let plane = PixelLayout::new(ft, w, h, modes).map_err(|_| overflow())?;
        if w == 0 || h == 0 || d == 0 {
            return Ok((plane, 0, 0));
        }
        let rows = if modes.image_height > 0 { modes.image_height as usize } else { h };
        let image_stride = plane.row_stride.checked_mul(rows).ok_or_else(overflow)?;
        let skip = modes.skip_images.max(0) as usize;
        let extent = (skip + d - 1)
            .checked_mul(image_stride)
            .and_then(|v| v.checked_add(plane.extent()))
            .filter(|&v| v <= isize::MAX as usize)
            .ok_or_else(overflow)?;
        Ok((plane, image_stride, extent))
    }

    /// Unpacks `size` texels of `ft` from `bytes` into texels of `base`, through the
    /// pixel transfer (§3.8.1).
    fn unpack_texels(
        &self,
        ft: PixelFormatType,
        base: BaseFormat,
        size: [usize; 3],
        (plane, image_stride): (PixelLayout, usize),
        bytes: &[u8],
        out: &mut Texels,
    ) {
        let t = &self.state.pixel_mode.transfer;
        let maps = &self.state.pixel_maps;
        let unpacker = Unpacker::new(ft);
        let skip = self.state.pixel_store.unpack.skip_images.max(0) as usize;
        let color_transfer = ColorTransfer::new(t, maps);
        let index_to_rgba = (ft.format == PixelFormat::ColorIndex).then(|| IndexToRgba::new(maps));
        let (mut floats, mut depths, mut indices) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..size[2] {
            let Some(image) = bytes.get((skip + k) * image_stride..) else { return };
            for j in 0..size[1] {
                let at = (k * size[1] + j) * size[0];
                match out {
                    Texels::Depth(texels) => {
                        unpacker.depth_row(&plane, image, j, &mut depths);
                        for (d, &v) in texels[at..at + size[0]].iter_mut().zip(&depths) {
                            *d = (v * t.depth_scale + t.depth_bias).clamp(0.0, 1.0);
                        }
                    }
                    Texels::Color(texels) => {
                        match &index_to_rgba {
                            Some(lookup) => {
                                unpacker.index_row(&plane, image, j, &mut indices);
                                floats.clear();
                                floats.extend(indices.iter().map(|&i| lookup.apply(t.index(i))));
                            }
                            None => unpacker.color_row(&plane, image, j, &mut floats),
                        }
                        for (texel, &c) in texels[at..at + size[0]].iter_mut().zip(&floats) {
                            let c = match (&color_transfer, &index_to_rgba) {
                                (Some(ct), None) => ct.apply(c),
                                _ => c,
                            };
                            *texel = base.expand(c.map(to_unorm8));
                        }
                    }
                }
            }
        }
    }

    /// `glTexImage1D/2D/3D` from `source` (`None`: no data, texels undefined — zero
    /// here), for Rust callers and the `gl` layer.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_from(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        internal_format: GLint,
        size: [GLsizei; 3],
        border: GLint,
        format: GLenum,
        type_: GLenum,
        source: Option<UnpackSource<'_>>,
    ) {
        let call = ["glTexImage1D", "glTexImage2D", "glTexImage3D"][dims.clamp(1, 3) - 1];
        // Proxy images execute immediately (§5.4); others record with their pixels.
        if self.lists.recording && image_target(target, dims).is_some_and(|at| !at.proxy) {
            let pixels = source.map(|source| {
                let extent = self.image_extent(call, dims, size, format, type_);
                self.capture_pixels(call, source, extent)
            });
            let t =
                TexImageCommand { dims, target, level, internal_format, size, border, format, type_, pixels };
            return self.compile(Command::TexImage(Box::new(t)));
        }
        let r = (|| {
            let spec =
                self.plan_image(call, dims, target, level, internal_format, size, border, format, type_)?;
            let texture = if spec.at.proxy { None } else { Some(self.bound_texture(spec.at.target)) };
            let Some(texture) = texture else {
                // A proxy: the sizes and format without texels, or all zero if too large.
                let proxy = &mut self.state.textures.proxies[spec.at.target as usize];
                let level = (!spec.too_large).then(|| Level {
                    width: spec.size[0],
                    height: spec.size[1],
                    depth: spec.size[2],
                    border: spec.border,
                    internal_format: spec.internal_format,
                    base: spec.base,
                    texels: Texels::Color(Vec::new()),
                });
                proxy.set_level(0, spec.level, level);
                return Ok(());
            };
            let count = spec.size.iter().try_fold(1usize, |n, &s| n.checked_mul(s));
            let texels = match count {
                Some(n) if spec.base == BaseFormat::DepthComponent => zeroed(n, 0.0f32).map(Texels::Depth),
                Some(n) => zeroed(n, [0u8; 4]).map(Texels::Color),
                None => None,
            };
            let mut texels = texels.ok_or_else(|| GlError::out_of_memory(call, "no memory for the image"))?;
            let modes = self.state.pixel_store.unpack;
            let (plane, image_stride, extent) = Self::image_layout(call, spec.ft, spec.size, &modes)?;
            if let Some(source) = source {
                self.with_unpacked(call, source, extent, |gl, bytes| {
                    if extent > 0 {
                        gl.unpack_texels(
                            spec.ft,
                            spec.base,
                            spec.size,
                            (plane, image_stride),
                            bytes,
                            &mut texels,
                        )
                    }
                })?;
            }
            let image = Level {
                width: spec.size[0],
                height: spec.size[1],
                depth: spec.size[2],
                border: spec.border,
                internal_format: spec.internal_format,
                base: spec.base,
                texels,
            };
            let mut data = lock(&texture.data);
            data.set_level(spec.at.face, spec.level, Some(image));
            data.generate_mipmaps_if_asked(spec.at.face, spec.level);
            Ok(())
        })();
        self.record(r)
    }

    /// `glTexImage1D` from client memory (`None`: texels undefined), for Rust callers.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal_format: GLint,
        width: GLsizei,
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let source = pixels.map(UnpackSource::Client);
        self.tex_image_from(1, target, level, internal_format, [width, 1, 1], border, format, type_, source)
    }

    /// `glTexImage2D` from client memory (`None`: texels undefined), for Rust callers.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal_format: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let source = pixels.map(UnpackSource::Client);
        self.tex_image_from(
            2,
            target,
            level,
            internal_format,
            [width, height, 1],
            border,
            format,
            type_,
            source,
        )
    }

    /// `glTexImage3D` from client memory (`None`: texels undefined), for Rust callers.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal_format: GLint,
        size: [GLsizei; 3],
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let source = pixels.map(UnpackSource::Client);
        self.tex_image_from(3, target, level, internal_format, size, border, format, type_, source)
    }

    /// `glTexSubImage2D` from client memory, for Rust callers.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        pixels: &[u8],
    ) {
        let (offset, size) = ([xoffset, yoffset, 0], [width, height, 1]);
        self.tex_sub_image_from(2, target, level, offset, size, format, type_, UnpackSource::Client(pixels))
    }

    /// `glTexSubImage1D` or `glTexSubImage3D` (by `dims`) from client memory.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        offset: [GLint; 3],
        size: [GLsizei; 3],
        format: GLenum,
        type_: GLenum,
        pixels: &[u8],
    ) {
        self.tex_sub_image_from(
            dims,
            target,
            level,
            offset,
            size,
            format,
            type_,
            UnpackSource::Client(pixels),
        )
    }

    /// The unpack extent of an image command's pixels (0 when its arguments are
    /// invalid: the command then fails before reading).
    fn image_extent(
        &self,
        call: &'static str,
        dims: usize,
        size: [GLsizei; 3],
        format: GLenum,
        type_: GLenum,
    ) -> usize {
        let Ok(ft) = format_type(call, format, type_) else { return 0 };
        let mut sizes = [1usize; 3];
        for (s, out) in size.iter().zip(&mut sizes).take(dims) {
            *out = (*s).max(0) as usize;
        }
        Self::image_layout(call, ft, sizes, &self.state.pixel_store.unpack).map_or(0, |(_, _, extent)| extent)
    }

    /// `glTexImage*` from a C pointer: client memory, or with a pixel unpack buffer
    /// bound, an offset into it; null client memory leaves the texels undefined.
    ///
    /// # Safety
    /// A non-null `pixels` without an unpack buffer must be valid for the reads the
    /// unpack modes imply for the image.
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn tex_image_raw(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        internal_format: GLint,
        size: [GLsizei; 3],
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    ) {
        let call = ["glTexImage1D", "glTexImage2D", "glTexImage3D"][dims.clamp(1, 3) - 1];
        let source = self.raw_source(call, dims, size, format, type_, pixels);
        self.tex_image_from(dims, target, level, internal_format, size, border, format, type_, source)
    }

    /// The source of an image command's C pointer: the unpack buffer's offset, client
    /// memory of the extent the unpack modes imply, or `None` for null client memory.
    fn raw_source<'a>(
        &self,
        call: &'static str,
        dims: usize,
        size: [GLsizei; 3],
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    ) -> Option<UnpackSource<'a>> {
        if self.state.buffers.pixel_unpack.is_some() {
            return Some(UnpackSource::Buffer(pixels as usize));
        }
        if pixels.is_null() {
            return None;
        }
        // An invalid format, size or layout reads nothing here; the command reports it.
        let extent = self.image_extent(call, dims, size, format, type_);
        // SAFETY: the caller's contract; `extent ≤ isize::MAX` (image_layout).
        Some(UnpackSource::Client(unsafe { std::slice::from_raw_parts(pixels.cast::<u8>(), extent) }))
    }

    /// `glTexSubImage1D/2D/3D` (§3.8.2) from `source`: replaces the texels of
    /// `[offset, offset + size)` (border coordinates: −border is the first texel) of
    /// an existing level.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_from(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        offset: [GLint; 3],
        size: [GLsizei; 3],
        format: GLenum,
        type_: GLenum,
        source: UnpackSource<'_>,
    ) {
        let call = ["glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D"][dims.clamp(1, 3) - 1];
        if self.lists.recording {
            let extent = self.image_extent(call, dims, size, format, type_);
            let pixels = self.capture_pixels(call, source, extent);
            let t = TexSubImageCommand { dims, target, level, offset, size, format, type_, pixels };
            return self.compile(Command::TexSubImage(Box::new(t)));
        }
        if self.reject_in_begin_end(call) {
            return;
        }
        let r = (|| {
            let at = image_target(target, dims)
                .filter(|at| !at.proxy)
                .ok_or_else(|| GlError::invalid_enum(call, "target", target))?;
            let ft = format_type(call, format, type_)?;
            if ft.ty == PixelType::Bitmap {
                return Err(GlError::invalid_enum(call, "type", type_));
            }
            if ft.format == PixelFormat::StencilIndex {
                return Err(GlError::invalid_operation(call, "stencil indices are no texture data"));
            }
            let max_level = max_size(at.target).trailing_zeros() as i64;
            if level < 0 || level as i64 > max_level {
                return Err(GlError::invalid_value(
                    call,
                    format!("level {level} is outside 0..={max_level}"),
                ));
            }
            let texture = self.bound_texture(at.target);
            let data = lock(&texture.data);
            let image = data
                .level(at.face, level as usize)
                .ok_or_else(|| GlError::invalid_operation(call, format!("level {level} has no image")))?;
            let full = [image.width, image.height, image.depth];
            let b = image.border as i64;
            let mut sizes = [1usize; 3];
            let mut starts = [0usize; 3];
            for d in 0..dims {
                let (o, s) = (offset[d] as i64, size[d] as i64);
                // §3.8.2: −b ≤ offset and offset + size ≤ size − b, in each dimension.
                if s < 0 || o < -b || o + s > full[d] as i64 - b {
                    return Err(GlError::invalid_value(
                        call,
                        format!("offset {o} size {s} outside the image"),
                    ));
                }
                sizes[d] = s as usize;
                starts[d] = (o + b) as usize;
            }
            if (ft.format == PixelFormat::DepthComponent) != (image.base == BaseFormat::DepthComponent) {
                return Err(GlError::invalid_operation(call, "format and the image disagree on depth"));
            }
            let modes = self.state.pixel_store.unpack;
            let (plane, image_stride, extent) = Self::image_layout(call, ft, sizes, &modes)?;
            let base = image.base;
            // Unpack into a scratch block first (the unpack needs `self`), then copy in.
            let count = sizes.iter().product::<usize>();
            let mut block = match image.texels {
                Texels::Depth(_) => Texels::Depth(vec![0.0; count]),
                Texels::Color(_) => Texels::Color(vec![[0; 4]; count]),
            };
            drop(data);
            self.with_unpacked(call, source, extent, |gl, bytes| {
                if extent > 0 {
                    gl.unpack_texels(ft, base, sizes, (plane, image_stride), bytes, &mut block)
                }
            })?;
            let mut data = lock(&texture.data);
            let Some(image) = data.level_mut(at.face, level as usize) else {
                return Ok(());
            };
            for k in 0..sizes[2] {
                for j in 0..sizes[1] {
                    let from = (k * sizes[1] + j) * sizes[0];
                    let to = image.index(starts[0], starts[1] + j, starts[2] + k);
                    match (&mut image.texels, &block) {
                        (Texels::Color(dst), Texels::Color(src)) => {
                            dst[to..to + sizes[0]].copy_from_slice(&src[from..from + sizes[0]])
                        }
                        (Texels::Depth(dst), Texels::Depth(src)) => {
                            dst[to..to + sizes[0]].copy_from_slice(&src[from..from + sizes[0]])
                        }
                        _ => {}
                    }
                }
            }
            data.generate_mipmaps_if_asked(at.face, level as usize);
            Ok(())
        })();
        self.record(r)
    }

    /// `glTexSubImage*` from a C pointer (client memory, or an unpack buffer offset).
    ///
    /// # Safety
    /// Without an unpack buffer, `pixels` must be null or valid for the reads the
    /// unpack modes imply.
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn tex_sub_image_raw(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        offset: [GLint; 3],
        size: [GLsizei; 3],
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    ) {
        let call = ["glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D"][dims.clamp(1, 3) - 1];
        match self.raw_source(call, dims, size, format, type_, pixels) {
            Some(source) => self.tex_sub_image_from(dims, target, level, offset, size, format, type_, source),
            // Null client memory: an error unless nothing is read (checked by the command).
            None => {
                let empty = size.iter().take(dims).any(|&s| s == 0);
                if empty {
                    self.tex_sub_image_from(
                        dims,
                        target,
                        level,
                        offset,
                        size,
                        format,
                        type_,
                        UnpackSource::Client(&[]),
                    )
                } else {
                    self.errors.record(GlError::invalid_value(call, "pixels is a null pointer"))
                }
            }
        }
    }

    // ---- Copies from the framebuffer (§3.8.1–§3.8.2) ---------------------------------

    /// The framebuffer rectangle `[x, x + w) × [y, y + h)` as texels of `base`: colour
    /// from the read buffer, or depth for a depth texture, through the pixel transfer
    /// as `glCopyPixels` takes it (§3.8.1). Pixels outside the window (undefined by
    /// GL) are zero. Queued drawing lands first.
    fn framebuffer_texels(
        &mut self,
        call: &'static str,
        base: BaseFormat,
        [x, y, w, h]: [i64; 4],
    ) -> GlResult<Texels> {
        let count =
            (w as usize).checked_mul(h as usize).ok_or_else(|| GlError::out_of_memory(call, "no memory"))?;
        let oom = || GlError::out_of_memory(call, "no memory for the image");
        self.finish_rendering();
        let (fw, fh) = (self.fb.width() as i64, self.fb.height() as i64);
        let inside = |i: i64, j: i64| (0..fw).contains(&(x + i)) && (0..fh).contains(&(y + j));
        let t = &self.state.pixel_mode.transfer;
        if base == BaseFormat::DepthComponent {
            let Some(d) = self.fb.depth_stencil.as_ref().filter(|d| d.has_depth()) else {
                return Err(GlError::invalid_operation(call, "a depth texture needs a depth buffer"));
            };
            let mut texels = zeroed(count, 0.0f32).ok_or_else(oom)?;
            let max = d.max_value() as f64;
            for j in 0..h {
                for i in 0..w {
                    if inside(i, j) {
                        let z = d.depth(((y + j) * fw + x + i) as usize) as f64 / max;
                        let z = (z as f32 * t.depth_scale + t.depth_bias).clamp(0.0, 1.0);
                        texels[(j * w + i) as usize] = z;
                    }
                }
            }
            return Ok(Texels::Depth(texels));
        }
        let Some(source) = self.read_target().and_then(|id| self.fb.color(id)) else {
            return Err(GlError::invalid_operation(call, "the read buffer does not exist"));
        };
        let transfer = ColorTransfer::new(t, &self.state.pixel_maps).map(|ct| ct.table8());
        let mut texels = zeroed(count, [0u8; 4]).ok_or_else(oom)?;
        for j in 0..h {
            for i in 0..w {
                if inside(i, j) {
                    let p = source.get((x + i) as usize, (y + j) as usize);
                    let p = match &transfer {
                        Some(table) => std::array::from_fn(|k| to_unorm8(table[k][p[k] as usize])),
                        None => p,
                    };
                    texels[(j * w + i) as usize] = base.expand(p);
                }
            }
        }
        Ok(Texels::Color(texels))
    }

    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal_format: GLenum,
        x: GLint,
        y: GLint,
        width: GLsizei,
        border: GLint,
    ) {
        self.copy_tex_image(1, target, level, internal_format, x, y, width, 1, border)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal_format: GLenum,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
    ) {
        self.copy_tex_image(2, target, level, internal_format, x, y, width, height, border)
    }

    pub fn copy_tex_sub_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        x: GLint,
        y: GLint,
        width: GLsizei,
    ) {
        self.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], x, y, width, 1)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
    ) {
        self.copy_tex_sub_image(2, target, level, [xoffset, yoffset, 0], x, y, width, height)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        zoffset: GLint,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
    ) {
        self.copy_tex_sub_image(3, target, level, [xoffset, yoffset, zoffset], x, y, width, height)
    }

    /// `glCopyTexImage1D` (`dims` 1, `height` 1) and `glCopyTexImage2D`.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        internal_format: GLenum,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
    ) {
        let call = if dims == 1 { "glCopyTexImage1D" } else { "glCopyTexImage2D" };
        if self.lists.recording {
            let args = [
                dims as GLint,
                target as GLint,
                level,
                internal_format as GLint,
                x,
                y,
                width,
                height,
                border,
            ];
            return self.compile(Command::CopyTexImage(Box::new(args)));
        }
        let r = (|| {
            // Validated as the matching glTexImage with data of the internal format's kind.
            let depth = base_format(internal_format as GLint) == Some(BaseFormat::DepthComponent);
            let (format, type_) =
                if depth { (gl::DEPTH_COMPONENT, gl::FLOAT) } else { (gl::RGBA, gl::UNSIGNED_BYTE) };
            let size = [width, if dims == 1 { 1 } else { height }, 1];
            let spec = self.plan_image(
                call,
                dims,
                target,
                level,
                internal_format as GLint,
                size,
                border,
                format,
                type_,
            )?;
            if spec.at.proxy {
                return Err(GlError::invalid_enum(call, "target", target));
            }
            let rect = [
                x as i64 - spec.border as i64,
                y as i64 - spec.border as i64,
                spec.size[0] as i64,
                spec.size[1] as i64,
            ];
            let texels = self.framebuffer_texels(call, spec.base, rect)?;
            let image = Level {
                width: spec.size[0],
                height: spec.size[1],
                depth: 1,
                border: spec.border,
                internal_format: spec.internal_format,
                base: spec.base,
                texels,
            };
            let texture = self.bound_texture(spec.at.target);
            let mut data = lock(&texture.data);
            data.set_level(spec.at.face, spec.level, Some(image));
            data.generate_mipmaps_if_asked(spec.at.face, spec.level);
            Ok(())
        })();
        self.record(r)
    }

    /// `glCopyTexSubImage1D/2D/3D` (§3.8.2): the framebuffer rectangle at (x, y) into
    /// `offset` of an existing level (for 3D, into image `offset[2]`).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(
        &mut self,
        dims: usize,
        target: GLenum,
        level: GLint,
        offset: [GLint; 3],
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
    ) {
        let call =
            ["glCopyTexSubImage1D", "glCopyTexSubImage2D", "glCopyTexSubImage3D"][dims.clamp(1, 3) - 1];
        if self.lists.recording {
            let [xo, yo, zo] = offset;
            let args = [dims as GLint, target as GLint, level, xo, yo, zo, x, y, width, height];
            return self.compile(Command::CopyTexSubImage(Box::new(args)));
        }
        if self.reject_in_begin_end(call) {
            return;
        }
        let r = (|| {
            let at = image_target(target, dims)
                .filter(|at| !at.proxy)
                .ok_or_else(|| GlError::invalid_enum(call, "target", target))?;
            let max_level = max_size(at.target).trailing_zeros() as i64;
            if level < 0 || level as i64 > max_level {
                return Err(GlError::invalid_value(
                    call,
                    format!("level {level} is outside 0..={max_level}"),
                ));
            }
            let texture = self.bound_texture(at.target);
            let (base, starts) = {
                let data = lock(&texture.data);
                let image = data
                    .level(at.face, level as usize)
                    .ok_or_else(|| GlError::invalid_operation(call, format!("level {level} has no image")))?;
                let full = [image.width, image.height, image.depth];
                let b = image.border as i64;
                let size = [width as i64, if dims == 1 { 1 } else { height as i64 }, 1];
                let mut starts = [0usize; 3];
                for d in 0..3 {
                    let (o, s) = (if d < dims { offset[d] as i64 } else { 0 }, size[d]);
                    let (lo, hi) = if d < dims { (-b, full[d] as i64 - b) } else { (0, full[d] as i64) };
                    if s < 0 || o < lo || o + s > hi {
                        return Err(GlError::invalid_value(
                            call,
                            format!("offset {o} size {s} outside the image"),
                        ));
                    }
                    starts[d] = (o + if d < dims { b } else { 0 }) as usize;
                }
                (image.base, starts)
            };
            let h = if dims == 1 { 1 } else { height as i64 };
            let block = self.framebuffer_texels(call, base, [x as i64, y as i64, width as i64, h])?;
            let mut data = lock(&texture.data);
            let Some(image) = data.level_mut(at.face, level as usize) else {
                return Ok(());
            };
            let w = width as usize;
            for j in 0..h as usize {
                let to = image.index(starts[0], starts[1] + j, starts[2]);
                match (&mut image.texels, &block) {
                    (Texels::Color(dst), Texels::Color(src)) => {
                        dst[to..to + w].copy_from_slice(&src[j * w..][..w])
                    }
                    (Texels::Depth(dst), Texels::Depth(src)) => {
                        dst[to..to + w].copy_from_slice(&src[j * w..][..w])
                    }
                    _ => {}
                }
            }
            data.generate_mipmaps_if_asked(at.face, level as usize);
            Ok(())
        })();
        self.record(r)
    }

    /// `glGenerateMipmap` (GL 3.0 §3.8.8, ARB_framebuffer_object): the levels below the
    /// base level of the texture bound to `target`, each the 2×2 box filter of the one
    /// above, down to 1×1.
    pub fn generate_mipmap(&mut self, target: GLenum) {
        const CALL: &str = "glGenerateMipmap";
        if self.lists.recording {
            return self.compile(Command::GenerateMipmap(target));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let t = bind_target(target).ok_or_else(|| GlError::invalid_enum(CALL, "target", target))?;
            let texture = self.bound_texture(t);
            let mut data = lock(&texture.data);
            let base = data.params.base_level as usize;
            if t == TextureTarget::CubeMap {
                // A cube map must be cube complete at the base level.
                let first = data.level(0, base).map(|l| (l.width, l.internal_format));
                if first.is_none()
                    || (1..6).any(|f| data.level(f, base).map(|l| (l.width, l.internal_format)) != first)
                {
                    return Err(GlError::invalid_operation(CALL, "the cube map is not cube complete"));
                }
            }
            for face in 0..t.faces() {
                data.generate_mipmaps(face, base);
            }
            Ok(())
        })();
        self.record(r)
    }

    // ---- Parameters (§3.8.4) --------------------------------------------------------

    pub fn tex_parameteri(&mut self, target: GLenum, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::TexParameteri(target, pname, param));
        }
        self.tex_parameter_scalar("glTexParameteri", target, pname, Values::Ints(&[param]))
    }

    pub fn tex_parameterf(&mut self, target: GLenum, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::TexParameterf(target, pname, param));
        }
        self.tex_parameter_scalar("glTexParameterf", target, pname, Values::Floats(&[param]))
    }

    pub fn tex_parameteriv(&mut self, target: GLenum, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::TexParameteriv(target, pname, params.into()));
        }
        self.tex_parameter("glTexParameteriv", target, pname, Values::Ints(params))
    }

    pub fn tex_parameterfv(&mut self, target: GLenum, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::TexParameterfv(target, pname, params.into()));
        }
        self.tex_parameter("glTexParameterfv", target, pname, Values::Floats(params))
    }

    /// How many values `glTexParameter*v` reads for `pname`.
    pub fn tex_parameter_len(pname: GLenum) -> usize {
        if pname == gl::TEXTURE_BORDER_COLOR { 4 } else { 1 }
    }

    /// How many values `glTexEnv*v` reads for `pname`.
    pub fn tex_env_len(pname: GLenum) -> usize {
        if pname == gl::TEXTURE_ENV_COLOR { 4 } else { 1 }
    }

    fn tex_parameter_scalar(&mut self, call: &'static str, target: GLenum, pname: GLenum, value: Values<'_>) {
        if pname == gl::TEXTURE_BORDER_COLOR {
            return self.errors.record(GlError::invalid_enum(call, "pname", pname));
        }
        self.tex_parameter(call, target, pname, value)
    }

    /// `glTexParameter*` on the texture bound to `target` of the active unit (§3.8.4).
    fn tex_parameter(&mut self, call: &'static str, target: GLenum, pname: GLenum, values: Values<'_>) {
        #[allow(non_snake_case)]
        let CALL = call;
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let t = bind_target(target).ok_or_else(|| GlError::invalid_enum(CALL, "target", target))?;
            let needed = Self::tex_parameter_len(pname);
            if values.len() < needed {
                return Err(GlError::invalid_value(CALL, "too few values"));
            }
            let v = values.float(0);
            let as_enum = || values.enumerant();
            let bad_value = || GlError::invalid_enum(CALL, "param", values.enumerant());
            let texture = self.bound_texture(t);
            let mut data = lock(&texture.data);
            let p = &mut data.params;
            match pname {
                gl::TEXTURE_MIN_FILTER => p.min_filter = filter(as_enum(), true).ok_or_else(bad_value)?,
                gl::TEXTURE_MAG_FILTER => p.mag_filter = filter(as_enum(), false).ok_or_else(bad_value)?,
                gl::TEXTURE_WRAP_S | gl::TEXTURE_WRAP_T | gl::TEXTURE_WRAP_R => {
                    let axis = match pname {
                        gl::TEXTURE_WRAP_S => 0,
                        gl::TEXTURE_WRAP_T => 1,
                        _ => 2,
                    };
                    p.wrap[axis] = wrap(as_enum()).ok_or_else(bad_value)?;
                }
                gl::TEXTURE_BORDER_COLOR => {
                    p.border_color = values.color4().map(|c| c.clamp(0.0, 1.0));
                }
                gl::TEXTURE_PRIORITY => p.priority = v.clamp(0.0, 1.0),
                gl::TEXTURE_MIN_LOD => p.min_lod = v,
                gl::TEXTURE_MAX_LOD => p.max_lod = v,
                gl::TEXTURE_BASE_LEVEL | gl::TEXTURE_MAX_LEVEL => {
                    if v < 0.0 {
                        return Err(GlError::invalid_value(CALL, format!("level {v} is negative")));
                    }
                    let level = v as u32;
                    if pname == gl::TEXTURE_BASE_LEVEL {
                        p.base_level = level;
                    } else {
                        p.max_level = level;
                    }
                }
                gl::TEXTURE_LOD_BIAS => p.lod_bias = v,
                TEXTURE_MAX_ANISOTROPY_EXT => {
                    if v < 1.0 {
                        return Err(GlError::invalid_value(CALL, format!("anisotropy {v} is below 1")));
                    }
                    p.max_anisotropy = v.min(MAX_ANISOTROPY);
                }
                gl::GENERATE_MIPMAP => p.generate_mipmap = v != 0.0,
                gl::DEPTH_TEXTURE_MODE => {
                    p.depth_mode = match as_enum() {
                        gl::LUMINANCE => DepthMode::Luminance,
                        gl::INTENSITY => DepthMode::Intensity,
                        gl::ALPHA => DepthMode::Alpha,
                        _ => return Err(bad_value()),
                    }
                }
                gl::TEXTURE_COMPARE_MODE => {
                    p.compare = match as_enum() {
                        gl::NONE => false,
                        gl::COMPARE_R_TO_TEXTURE => true,
                        _ => return Err(bad_value()),
                    }
                }
                gl::TEXTURE_COMPARE_FUNC => {
                    p.compare_func = CompareFunc::try_from(as_enum()).map_err(|_| bad_value())?;
                }
                other => return Err(GlError::invalid_enum(CALL, "pname", other)),
            }
            Ok(())
        })();
        self.record(r)
    }

    pub fn get_tex_parameteriv(&mut self, target: GLenum, pname: GLenum, out: &mut [GLint]) {
        if let Some(v) = self.get_tex_parameter(target, pname) {
            v.write_integers(out)
        }
    }

    pub fn get_tex_parameterfv(&mut self, target: GLenum, pname: GLenum, out: &mut [GLfloat]) {
        if let Some(v) = self.get_tex_parameter(target, pname) {
            v.write_floats(out)
        }
    }

    /// `glGetTexParameter*`: the parameter's value; `None` after an error.
    fn get_tex_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<StateValue> {
        const CALL: &str = "glGetTexParameter";
        if self.reject_in_begin_end(CALL) {
            return None;
        }
        let r = (|| {
            let t = bind_target(target).ok_or_else(|| GlError::invalid_enum(CALL, "target", target))?;
            let texture = self.bound_texture(t);
            let data = lock(&texture.data);
            let p = &data.params;
            let e = StateValue::enumerant;
            let f = |v: f32| StateValue::floats(&[v as f64]);
            Ok(match pname {
                gl::TEXTURE_MIN_FILTER => e(filter_enum(p.min_filter)),
                gl::TEXTURE_MAG_FILTER => e(filter_enum(p.mag_filter)),
                gl::TEXTURE_WRAP_S => e(wrap_enum(p.wrap[0])),
                gl::TEXTURE_WRAP_T => e(wrap_enum(p.wrap[1])),
                gl::TEXTURE_WRAP_R => e(wrap_enum(p.wrap[2])),
                gl::TEXTURE_BORDER_COLOR => StateValue::normalized(&p.border_color.map(f64::from)),
                gl::TEXTURE_PRIORITY => f(p.priority),
                gl::TEXTURE_RESIDENT => StateValue::boolean(true),
                gl::TEXTURE_MIN_LOD => f(p.min_lod),
                gl::TEXTURE_MAX_LOD => f(p.max_lod),
                gl::TEXTURE_BASE_LEVEL => StateValue::integer(p.base_level as i64),
                gl::TEXTURE_MAX_LEVEL => StateValue::integer(p.max_level as i64),
                gl::TEXTURE_LOD_BIAS => f(p.lod_bias),
                TEXTURE_MAX_ANISOTROPY_EXT => f(p.max_anisotropy),
                gl::GENERATE_MIPMAP => StateValue::boolean(p.generate_mipmap),
                gl::DEPTH_TEXTURE_MODE => e(match p.depth_mode {
                    DepthMode::Luminance => gl::LUMINANCE,
                    DepthMode::Intensity => gl::INTENSITY,
                    DepthMode::Alpha => gl::ALPHA,
                }),
                gl::TEXTURE_COMPARE_MODE => e(if p.compare { gl::COMPARE_R_TO_TEXTURE } else { gl::NONE }),
                gl::TEXTURE_COMPARE_FUNC => e(compare_enum(p.compare_func)),
                other => return Err(GlError::invalid_enum(CALL, "pname", other)),
            })
        })();
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.errors.record(e);
                None
            }
        }
    }

    pub fn get_tex_level_parameteriv(
        &mut self,
        target: GLenum,
        level: GLint,
        pname: GLenum,
        out: &mut [GLint],
    ) {
        if let (Some(v), Some(o)) = (self.get_tex_level_parameter(target, level, pname), out.first_mut()) {
            *o = v as GLint;
        }
    }

    pub fn get_tex_level_parameterfv(
        &mut self,
        target: GLenum,
        level: GLint,
        pname: GLenum,
        out: &mut [GLfloat],
    ) {
        if let (Some(v), Some(o)) = (self.get_tex_level_parameter(target, level, pname), out.first_mut()) {
            *o = v as GLfloat;
        }
    }

    /// `glGetTexLevelParameter*` (§6.1.3) of a real or proxy image target; a level with
    /// no image reports zeros (and internal format 1).
    fn get_tex_level_parameter(&mut self, target: GLenum, level: GLint, pname: GLenum) -> Option<f64> {
        const CALL: &str = "glGetTexLevelParameter";
        if self.reject_in_begin_end(CALL) {
            return None;
        }
        let r = (|| {
            let at = [1, 2, 3]
                .into_iter()
                .find_map(|dims| image_target(target, dims))
                .ok_or_else(|| GlError::invalid_enum(CALL, "target", target))?;
            let max_level = max_size(at.target).trailing_zeros() as i64;
            if level < 0 || level as i64 > max_level {
                return Err(GlError::invalid_value(
                    CALL,
                    format!("level {level} is outside 0..={max_level}"),
                ));
            }
            let query = |data: &TextureData| -> GlResult<f64> {
                let image = data.level(at.face, level as usize);
                let has = image.map_or([false; 7], |i| i.base.has());
                let size = |k: usize| if has[k] { 8.0 } else { 0.0 };
                Ok(match pname {
                    gl::TEXTURE_WIDTH => image.map_or(0, |i| i.width) as f64,
                    gl::TEXTURE_HEIGHT => image.map_or(0, |i| i.height) as f64,
                    gl::TEXTURE_DEPTH => image.map_or(0, |i| i.depth) as f64,
                    gl::TEXTURE_BORDER => image.map_or(0, |i| i.border) as f64,
                    gl::TEXTURE_INTERNAL_FORMAT => image.map_or(1, |i| i.internal_format) as f64,
                    gl::TEXTURE_RED_SIZE => size(0),
                    gl::TEXTURE_GREEN_SIZE => size(1),
                    gl::TEXTURE_BLUE_SIZE => size(2),
                    gl::TEXTURE_ALPHA_SIZE => size(3),
                    gl::TEXTURE_LUMINANCE_SIZE => size(4),
                    gl::TEXTURE_INTENSITY_SIZE => size(5),
                    gl::TEXTURE_DEPTH_SIZE => {
                        if has[6] {
                            24.0
                        } else {
                            0.0
                        }
                    }
                    gl::TEXTURE_COMPRESSED => 0.0,
                    other => return Err(GlError::invalid_enum(CALL, "pname", other)),
                })
            };
            if at.proxy {
                query(&self.state.textures.proxies[at.target as usize])
            } else {
                let texture = self.bound_texture(at.target);
                let data = lock(&texture.data);
                query(&data)
            }
        })();
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.errors.record(e);
                None
            }
        }
    }

    /// `glGetTexImage` (§6.1.4) into `out`: the level's texels as R, G, B, A by table
    /// 6.1 (a luminance texel's L as R, an intensity's I as R, the missing colour
    /// components 0 and alpha 1), packed as `glReadPixels` packs under the pack modes
    /// except that luminance is R (not the sum of R, G and B), with no pixel transfer; for 3D, images `PACK_IMAGE_HEIGHT` rows apart. `out`
    /// shorter than the pack extent is `GL_INVALID_OPERATION`, nothing written.
    pub fn get_tex_image(
        &mut self,
        target: GLenum,
        level: GLint,
        format: GLenum,
        type_: GLenum,
        out: &mut [u8],
    ) {
        const CALL: &str = "glGetTexImage";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let at = [1, 2, 3]
                .into_iter()
                .find_map(|dims| image_target(target, dims))
                .filter(|at| !at.proxy)
                .ok_or_else(|| GlError::invalid_enum(CALL, "target", target))?;
            let max_level = max_size(at.target).trailing_zeros() as i64;
            if level < 0 || level as i64 > max_level {
                return Err(GlError::invalid_value(
                    CALL,
                    format!("level {level} is outside 0..={max_level}"),
                ));
            }
            let ft = format_type(CALL, format, type_)?;
            if matches!(ft.format, PixelFormat::StencilIndex | PixelFormat::ColorIndex)
                || ft.ty == PixelType::Bitmap
            {
                return Err(GlError::invalid_enum(CALL, "format", format));
            }
            let texture = self.bound_texture(at.target);
            let data = lock(&texture.data);
            let Some(image) = data.level(at.face, level as usize) else { return Ok(()) };
            if (ft.format == PixelFormat::DepthComponent) != (image.base == BaseFormat::DepthComponent) {
                return Err(GlError::invalid_operation(CALL, "format and the image disagree on depth"));
            }
            let (w, h, d) = (image.width, image.height, image.depth);
            let modes = self.state.pixel_store.pack;
            let (plane, image_stride, extent) = Self::image_layout(CALL, ft, [w, h, d], &modes)?;
            if out.len() < extent {
                return Err(GlError::invalid_operation(
                    CALL,
                    format!("the buffer holds fewer than {extent} bytes"),
                ));
            }
            let packer = Packer::new(ft).ok_or_else(|| {
                GlError::invalid_operation(CALL, format!("{format:#X} cannot be packed as {type_:#X}"))
            })?;
            let skip = modes.skip_images.max(0) as usize;
            let plane_texels = w * h;
            let mut colors = Vec::new();
            let mut depths = Vec::new();
            for k in 0..d {
                let Some(dst) = out.get_mut((skip + k) * image_stride..) else { break };
                let texels = k * plane_texels..(k + 1) * plane_texels;
                let source = match &image.texels {
                    Texels::Color(t) => {
                        colors.clear();
                        // Luminance is returned as R alone (Mesa's reading of §6.1.4;
                        // glReadPixels would sum R, G and B).
                        let lum = matches!(ft.format, PixelFormat::Luminance | PixelFormat::LuminanceAlpha);
                        colors.extend(t[texels].iter().map(|&c| {
                            let [r, g, b, a] = table_6_1(image.base, c);
                            if lum { [r, 0, 0, a] } else { [r, g, b, a] }
                        }));
                        PackSource::Color(Image::packed(&colors, w, h))
                    }
                    Texels::Depth(t) => {
                        // As a 32-bit fixed-point depth buffer would hold it.
                        depths.clear();
                        depths.extend(t[texels].iter().map(|&z| (z as f64 * u32::MAX as f64 + 0.5) as u32));
                        PackSource::Depth { image: Image::packed(&depths, w, h), max: u32::MAX }
                    }
                };
                packer.pack_rect(source, &PackTransfer::None, &plane, 0, 0, dst);
            }
            Ok(())
        })();
        self.record(r)
    }

    /// `glGetTexImage` from C: into client memory of the pack extent of the level, or
    /// with a buffer bound to `GL_PIXEL_PACK_BUFFER`, at the offset `pixels` into its
    /// store (§4.3.5: a mapped buffer, or a store too small, is `GL_INVALID_OPERATION`).
    ///
    /// # Safety
    /// Without a pack buffer, `pixels` must be null or valid for the writes the pack
    /// modes imply for the level's image.
    pub unsafe fn get_tex_image_raw(
        &mut self,
        target: GLenum,
        level: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: *mut c_void,
    ) {
        const CALL: &str = "glGetTexImage";
        // The extent of the level's image under the pack modes (0 when the command
        // will fail or there is no image: then nothing is written).
        let extent = (|| {
            let at =
                [1, 2, 3].into_iter().find_map(|dims| image_target(target, dims)).filter(|at| !at.proxy)?;
            let ft = format_type(CALL, format, type_).ok()?;
            let texture = self.bound_texture(at.target);
            let data = lock(&texture.data);
            let image = data.level(at.face, usize::try_from(level).ok()?)?;
            let size = [image.width, image.height, image.depth];
            Self::image_layout(CALL, ft, size, &self.state.pixel_store.pack).ok().map(|(_, _, extent)| extent)
        })()
        .unwrap_or(0);
        if let Some(buffer) = self.state.buffers.pixel_pack.clone() {
            let mut store = lock(&buffer.store);
            let offset = pixels as usize;
            if store.mapped {
                return self
                    .errors
                    .record(GlError::invalid_operation(CALL, "the pixel pack buffer is mapped"));
            }
            let Some(out) = offset.checked_add(extent).and_then(|end| store.data.get_mut(offset..end)) else {
                return self.errors.record(GlError::invalid_operation(CALL, "the pack buffer is too small"));
            };
            let mut scratch = out.to_vec();
            drop(store);
            self.get_tex_image(target, level, format, type_, &mut scratch);
            let mut store = lock(&buffer.store);
            if let Some(out) = store.data.get_mut(offset..offset + extent) {
                out.copy_from_slice(&scratch);
            }
            return;
        }
        let out: &mut [u8] = if extent == 0 {
            &mut []
        } else if pixels.is_null() {
            return self.errors.record(GlError::invalid_value(CALL, "pixels is a null pointer"));
        } else {
            // SAFETY: the caller's contract; `extent ≤ isize::MAX` (image_layout).
            unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), extent) }
        };
        self.get_tex_image(target, level, format, type_, out)
    }

    // ---- Environment (§3.8.13) ------------------------------------------------------

    pub fn tex_envi(&mut self, target: GLenum, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::TexEnvi(target, pname, param));
        }
        self.tex_env_scalar("glTexEnvi", target, pname, Values::Ints(&[param]))
    }

    pub fn tex_envf(&mut self, target: GLenum, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::TexEnvf(target, pname, param));
        }
        self.tex_env_scalar("glTexEnvf", target, pname, Values::Floats(&[param]))
    }

    pub fn tex_enviv(&mut self, target: GLenum, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::TexEnviv(target, pname, params.into()));
        }
        self.tex_env("glTexEnviv", target, pname, Values::Ints(params))
    }

    pub fn tex_envfv(&mut self, target: GLenum, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::TexEnvfv(target, pname, params.into()));
        }
        self.tex_env("glTexEnvfv", target, pname, Values::Floats(params))
    }

    fn tex_env_scalar(&mut self, call: &'static str, target: GLenum, pname: GLenum, value: Values<'_>) {
        if pname == gl::TEXTURE_ENV_COLOR {
            return self.errors.record(GlError::invalid_enum(call, "pname", pname));
        }
        self.tex_env(call, target, pname, value)
    }

    /// `glTexEnv*` (§3.8.13) on the active unit.
    fn tex_env(&mut self, call: &'static str, target: GLenum, pname: GLenum, values: Values<'_>) {
        #[allow(non_snake_case)]
        let CALL = call;
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let needed = Self::tex_env_len(pname);
            if values.len() < needed {
                return Err(GlError::invalid_value(CALL, "too few values"));
            }
            let v = values.float(0);
            let bad_value = || GlError::invalid_enum(CALL, "param", values.enumerant());
            let env = &mut self.state.textures.units[self.state.active_texture].env;
            match (target, pname) {
                (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE) => {
                    env.mode = match values.enumerant() {
                        gl::MODULATE => EnvMode::Modulate,
                        gl::REPLACE => EnvMode::Replace,
                        gl::DECAL => EnvMode::Decal,
                        gl::BLEND => EnvMode::Blend,
                        gl::ADD => EnvMode::Add,
                        gl::COMBINE => EnvMode::Combine,
                        _ => return Err(bad_value()),
                    }
                }
                (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR) => {
                    env.color = values.color4().map(|c| c.clamp(0.0, 1.0));
                }
                (gl::TEXTURE_ENV, gl::COMBINE_RGB | gl::COMBINE_ALPHA) => {
                    let func = match values.enumerant() {
                        gl::REPLACE => CombineFunc::Replace,
                        gl::MODULATE => CombineFunc::Modulate,
                        gl::ADD => CombineFunc::Add,
                        gl::ADD_SIGNED => CombineFunc::AddSigned,
                        gl::INTERPOLATE => CombineFunc::Interpolate,
                        gl::SUBTRACT => CombineFunc::Subtract,
                        gl::DOT3_RGB if pname == gl::COMBINE_RGB => CombineFunc::Dot3Rgb,
                        gl::DOT3_RGBA if pname == gl::COMBINE_RGB => CombineFunc::Dot3Rgba,
                        _ => return Err(bad_value()),
                    };
                    if pname == gl::COMBINE_RGB {
                        env.rgb.func = func;
                    } else {
                        env.alpha.func = func;
                    }
                }
                (gl::TEXTURE_ENV, p) if (gl::SOURCE0_RGB..=gl::SOURCE2_ALPHA).contains(&p) && (p & 3) < 3 => {
                    let i = (p & 3) as usize;
                    let source = match values.enumerant() {
                        gl::TEXTURE => CombineSource::Texture,
                        gl::CONSTANT => CombineSource::Constant,
                        gl::PRIMARY_COLOR => CombineSource::PrimaryColor,
                        gl::PREVIOUS => CombineSource::Previous,
                        t if (gl::TEXTURE0..gl::TEXTURE0 + MAX_TEXTURE_UNITS as GLenum).contains(&t) => {
                            CombineSource::TextureUnit((t - gl::TEXTURE0) as u8)
                        }
                        _ => return Err(bad_value()),
                    };
                    if p < gl::SOURCE0_ALPHA {
                        env.rgb.sources[i] = source;
                    } else {
                        env.alpha.sources[i] = source;
                    }
                }
                (gl::TEXTURE_ENV, p)
                    if (gl::OPERAND0_RGB..=gl::OPERAND2_ALPHA).contains(&p) && (p & 3) < 3 =>
                {
                    let i = (p & 3) as usize;
                    let alpha = p >= gl::OPERAND0_ALPHA;
                    let operand = match values.enumerant() {
                        gl::SRC_COLOR if !alpha => CombineOperand::SrcColor,
                        gl::ONE_MINUS_SRC_COLOR if !alpha => CombineOperand::OneMinusSrcColor,
                        gl::SRC_ALPHA => CombineOperand::SrcAlpha,
                        gl::ONE_MINUS_SRC_ALPHA => CombineOperand::OneMinusSrcAlpha,
                        _ => return Err(bad_value()),
                    };
                    if alpha {
                        env.alpha.operands[i] = operand;
                    } else {
                        env.rgb.operands[i] = operand;
                    }
                }
                (gl::TEXTURE_ENV, gl::RGB_SCALE | gl::ALPHA_SCALE) => {
                    if ![1.0, 2.0, 4.0].contains(&v) {
                        return Err(GlError::invalid_value(CALL, format!("scale {v} is not 1, 2 or 4")));
                    }
                    if pname == gl::RGB_SCALE {
                        env.rgb.scale = v;
                    } else {
                        env.alpha.scale = v;
                    }
                }
                (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => {
                    env.lod_bias = v.clamp(-MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS);
                }
                (gl::POINT_SPRITE, gl::COORD_REPLACE) => env.coord_replace = v != 0.0,
                (gl::TEXTURE_ENV | gl::TEXTURE_FILTER_CONTROL | gl::POINT_SPRITE, other) => {
                    return Err(GlError::invalid_enum(CALL, "pname", other));
                }
                (other, _) => return Err(GlError::invalid_enum(CALL, "target", other)),
            }
            Ok(())
        })();
        self.record(r)
    }

    pub fn get_tex_enviv(&mut self, target: GLenum, pname: GLenum, out: &mut [GLint]) {
        if let Some(v) = self.get_tex_env(target, pname) {
            v.write_integers(out)
        }
    }

    pub fn get_tex_envfv(&mut self, target: GLenum, pname: GLenum, out: &mut [GLfloat]) {
        if let Some(v) = self.get_tex_env(target, pname) {
            v.write_floats(out)
        }
    }

    /// `glGetTexEnv*`: the value; `None` after an error.
    fn get_tex_env(&mut self, target: GLenum, pname: GLenum) -> Option<StateValue> {
        const CALL: &str = "glGetTexEnv";
        if self.reject_in_begin_end(CALL) {
            return None;
        }
        let env = &self.state.textures.units[self.state.active_texture].env;
        let e = |v: GLenum| Some(StateValue::enumerant(v));
        let f = |v: f32| Some(StateValue::floats(&[v as f64]));
        let source_enum = |s: CombineSource| match s {
            CombineSource::Texture => gl::TEXTURE,
            CombineSource::TextureUnit(u) => gl::TEXTURE0 + u as GLenum,
            CombineSource::Constant => gl::CONSTANT,
            CombineSource::PrimaryColor => gl::PRIMARY_COLOR,
            CombineSource::Previous => gl::PREVIOUS,
        };
        let operand_enum = |o: CombineOperand| match o {
            CombineOperand::SrcColor => gl::SRC_COLOR,
            CombineOperand::OneMinusSrcColor => gl::ONE_MINUS_SRC_COLOR,
            CombineOperand::SrcAlpha => gl::SRC_ALPHA,
            CombineOperand::OneMinusSrcAlpha => gl::ONE_MINUS_SRC_ALPHA,
        };
        let func_enum = |f: CombineFunc| match f {
            CombineFunc::Replace => gl::REPLACE,
            CombineFunc::Modulate => gl::MODULATE,
            CombineFunc::Add => gl::ADD,
            CombineFunc::AddSigned => gl::ADD_SIGNED,
            CombineFunc::Interpolate => gl::INTERPOLATE,
            CombineFunc::Subtract => gl::SUBTRACT,
            CombineFunc::Dot3Rgb => gl::DOT3_RGB,
            CombineFunc::Dot3Rgba => gl::DOT3_RGBA,
        };
        let value = match (target, pname) {
            (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE) => e(match env.mode {
                EnvMode::Modulate => gl::MODULATE,
                EnvMode::Replace => gl::REPLACE,
                EnvMode::Decal => gl::DECAL,
                EnvMode::Blend => gl::BLEND,
                EnvMode::Add => gl::ADD,
                EnvMode::Combine => gl::COMBINE,
            }),
            (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR) => {
                Some(StateValue::normalized(&env.color.map(f64::from)))
            }
            (gl::TEXTURE_ENV, gl::COMBINE_RGB) => e(func_enum(env.rgb.func)),
            (gl::TEXTURE_ENV, gl::COMBINE_ALPHA) => e(func_enum(env.alpha.func)),
            (gl::TEXTURE_ENV, p) if (gl::SOURCE0_RGB..=gl::SOURCE2_ALPHA).contains(&p) && (p & 3) < 3 => {
                let c = if p < gl::SOURCE0_ALPHA { &env.rgb } else { &env.alpha };
                e(source_enum(c.sources[(p & 3) as usize]))
            }
            (gl::TEXTURE_ENV, p) if (gl::OPERAND0_RGB..=gl::OPERAND2_ALPHA).contains(&p) && (p & 3) < 3 => {
                let c = if p < gl::OPERAND0_ALPHA { &env.rgb } else { &env.alpha };
                e(operand_enum(c.operands[(p & 3) as usize]))
            }
            (gl::TEXTURE_ENV, gl::RGB_SCALE) => f(env.rgb.scale),
            (gl::TEXTURE_ENV, gl::ALPHA_SCALE) => f(env.alpha.scale),
            (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => f(env.lod_bias),
            (gl::POINT_SPRITE, gl::COORD_REPLACE) => Some(StateValue::boolean(env.coord_replace)),
            _ => None,
        };
        if value.is_none() {
            let (what, v) =
                if matches!(target, gl::TEXTURE_ENV | gl::TEXTURE_FILTER_CONTROL | gl::POINT_SPRITE) {
                    ("pname", pname)
                } else {
                    ("target", target)
                };
            self.errors.record(GlError::invalid_enum(CALL, what, v));
        }
        value
    }

    /// The `GL_TEXTURE_BIT` group as `glPushAttrib` saves it.
    pub(super) fn saved_textures(&self) -> SavedTextures {
        let t = &self.state.textures;
        SavedTextures {
            active: self.state.active_texture,
            units: t.units.clone(),
            params: t.units.iter().map(|u| u.bound.each_ref().map(|o| lock(&o.data).params)).collect(),
        }
    }

    /// Restores a saved `GL_TEXTURE_BIT` group (§6.1.14). A binding whose texture was
    /// deleted since goes back to the default texture, as Mesa restores it.
    pub(super) fn restore_textures(&mut self, saved: SavedTextures) {
        self.state.active_texture = saved.active;
        let defaults = self.state.textures.defaults.clone();
        for (unit, (saved_unit, params)) in saved.units.into_iter().zip(saved.params).enumerate() {
            let mut bound = saved_unit.bound;
            for (target, object) in bound.iter_mut().enumerate() {
                let alive = object.name == 0
                    || lock(&self.share.textures).get(object.name).is_some_and(|o| Arc::ptr_eq(o, object));
                if !alive {
                    *object = defaults[target].clone();
                } else {
                    lock(&object.data).params = params[target];
                }
            }
            self.state.textures.units[unit] = TextureUnit { bound, ..saved_unit };
        }
    }

    /// The texture state `glGet` reports (GL 2.1 tables 6.19–6.20, 6.36): the active
    /// unit's bindings and the limits.
    pub(super) fn query_textures(&self, pname: GLenum) -> Option<StateValue> {
        let target = match pname {
            gl::TEXTURE_BINDING_1D => Some(TextureTarget::D1),
            gl::TEXTURE_BINDING_2D => Some(TextureTarget::D2),
            gl::TEXTURE_BINDING_3D => Some(TextureTarget::D3),
            gl::TEXTURE_BINDING_CUBE_MAP => Some(TextureTarget::CubeMap),
            _ => None,
        };
        if let Some(target) = target {
            return Some(StateValue::integer(self.bound_texture(target).name as i64));
        }
        Some(match pname {
            gl::MAX_TEXTURE_SIZE | gl::MAX_CUBE_MAP_TEXTURE_SIZE => {
                StateValue::integer(MAX_TEXTURE_SIZE as i64)
            }
            gl::MAX_3D_TEXTURE_SIZE => StateValue::integer(MAX_3D_TEXTURE_SIZE as i64),
            gl::MAX_TEXTURE_UNITS | gl::MAX_TEXTURE_COORDS | gl::MAX_TEXTURE_IMAGE_UNITS => {
                StateValue::integer(MAX_TEXTURE_UNITS as i64)
            }
            gl::MAX_TEXTURE_LOD_BIAS => StateValue::floats(&[MAX_TEXTURE_LOD_BIAS as f64]),
            MAX_TEXTURE_MAX_ANISOTROPY_EXT => StateValue::floats(&[MAX_ANISOTROPY as f64]),
            _ => return None,
        })
    }
}

/// GL 2.1 table 6.1: a stored texel as the R, G, B, A `glGetTexImage` returns.
fn table_6_1(base: BaseFormat, [r, g, b, a]: [u8; 4]) -> [u8; 4] {
    match base {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance | BaseFormat::Intensity => [r, 0, 0, 255],
        BaseFormat::LuminanceAlpha => [r, 0, 0, a],
        BaseFormat::Rgb => [r, g, b, 255],
        BaseFormat::Rgba | BaseFormat::DepthComponent => [r, g, b, a],
    }
}

fn filter(value: GLenum, min: bool) -> Option<Filter> {
    Some(match value {
        gl::NEAREST => Filter::Nearest,
        gl::LINEAR => Filter::Linear,
        gl::NEAREST_MIPMAP_NEAREST if min => Filter::NearestMipmapNearest,
        gl::LINEAR_MIPMAP_NEAREST if min => Filter::LinearMipmapNearest,
        gl::NEAREST_MIPMAP_LINEAR if min => Filter::NearestMipmapLinear,
        gl::LINEAR_MIPMAP_LINEAR if min => Filter::LinearMipmapLinear,
        _ => return None,
    })
}

fn filter_enum(f: Filter) -> GLenum {
    match f {
        Filter::Nearest => gl::NEAREST,
        Filter::Linear => gl::LINEAR,
        Filter::NearestMipmapNearest => gl::NEAREST_MIPMAP_NEAREST,
        Filter::LinearMipmapNearest => gl::LINEAR_MIPMAP_NEAREST,
        Filter::NearestMipmapLinear => gl::NEAREST_MIPMAP_LINEAR,
        Filter::LinearMipmapLinear => gl::LINEAR_MIPMAP_LINEAR,
    }
}

fn wrap(value: GLenum) -> Option<Wrap> {
    Some(match value {
        gl::REPEAT => Wrap::Repeat,
        gl::CLAMP => Wrap::Clamp,
        gl::CLAMP_TO_EDGE => Wrap::ClampToEdge,
        gl::CLAMP_TO_BORDER => Wrap::ClampToBorder,
        gl::MIRRORED_REPEAT => Wrap::MirroredRepeat,
        _ => return None,
    })
}

fn wrap_enum(w: Wrap) -> GLenum {
    match w {
        Wrap::Repeat => gl::REPEAT,
        Wrap::Clamp => gl::CLAMP,
        Wrap::ClampToEdge => gl::CLAMP_TO_EDGE,
        Wrap::ClampToBorder => gl::CLAMP_TO_BORDER,
        Wrap::MirroredRepeat => gl::MIRRORED_REPEAT,
    }
}

fn compare_enum(f: CompareFunc) -> GLenum {
    match f {
        CompareFunc::Never => gl::NEVER,
        CompareFunc::Less => gl::LESS,
        CompareFunc::Equal => gl::EQUAL,
        CompareFunc::Lequal => gl::LEQUAL,
        CompareFunc::Greater => gl::GREATER,
        CompareFunc::NotEqual => gl::NOTEQUAL,
        CompareFunc::Gequal => gl::GEQUAL,
        CompareFunc::Always => gl::ALWAYS,
    }
}

/// `len` copies of `value`, or `None` when memory runs out (no abort).
fn zeroed<T: Clone>(len: usize, value: T) -> Option<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).ok()?;
    v.resize(len, value);
    Some(v)
}
