//! Texture state of a context (GL 2.1 §3.8.12–§3.8.13, table 6.19–6.20): per texture
//! unit, the object bound to each target and the texture environment; and the
//! context's default texture objects, one per target (name 0), which a unit's binding
//! holds while 0 is bound.
//!
//! Bindings hold the object (`Arc`), so a texture deleted while bound in another
//! context stays alive there (DESIGN.md principle 4). The environment is plain data,
//! decoded at the door: [`EnvMode`] for `GL_TEXTURE_ENV_MODE`, the constant colour, and
//! the `GL_COMBINE` set-up of §3.8.13.

use super::enable::MAX_TEXTURE_UNITS;
use crate::objects::texture::{Texture, TextureData, TextureTarget};
use std::sync::Arc;

/// `GL_TEXTURE_ENV_MODE` (GL 2.1 §3.8.13, table 3.21–3.22).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnvMode {
    Modulate,
    Replace,
    Decal,
    Blend,
    Add,
    Combine,
}

/// A `GL_COMBINE_RGB` or `GL_COMBINE_ALPHA` function (table 3.23).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CombineFunc {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba,
}

/// A combiner argument's source (`GL_SOURCEn_RGB/ALPHA`, table 3.24).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CombineSource {
    Texture,
    /// `GL_TEXTUREn`: another unit's texture (ARB_texture_env_crossbar, GL 1.4).
    TextureUnit(u8),
    Constant,
    PrimaryColor,
    Previous,
}

/// A combiner argument's operand (`GL_OPERANDn_RGB/ALPHA`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CombineOperand {
    SrcColor,
    OneMinusSrcColor,
    SrcAlpha,
    OneMinusSrcAlpha,
}

/// The `GL_COMBINE` set-up of one unit, for colour or for alpha.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combiner {
    pub func: CombineFunc,
    pub sources: [CombineSource; 3],
    pub operands: [CombineOperand; 3],
    /// `GL_RGB_SCALE` or `GL_ALPHA_SCALE`: 1, 2 or 4.
    pub scale: f32,
}

/// One texture unit's environment (`glTexEnv` with `GL_TEXTURE_ENV`; and
/// `GL_TEXTURE_LOD_BIAS` with `GL_TEXTURE_FILTER_CONTROL`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextureEnv {
    pub mode: EnvMode,
    pub color: [f32; 4],
    pub rgb: Combiner,
    pub alpha: Combiner,
    pub lod_bias: f32,
    /// `GL_COORD_REPLACE` (with `GL_POINT_SPRITE`).
    pub coord_replace: bool,
}

impl Default for TextureEnv {
    /// Table 6.20's initial values.
    fn default() -> Self {
        use CombineOperand::*;
        use CombineSource::*;
        TextureEnv {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            rgb: Combiner {
                func: CombineFunc::Modulate,
                sources: [Texture, Previous, Constant],
                operands: [SrcColor, SrcColor, SrcAlpha],
                scale: 1.0,
            },
            alpha: Combiner {
                func: CombineFunc::Modulate,
                sources: [Texture, Previous, Constant],
                operands: [SrcAlpha, SrcAlpha, SrcAlpha],
                scale: 1.0,
            },
            lod_bias: 0.0,
            coord_replace: false,
        }
    }
}

/// One texture unit: the object bound to each target (`TextureTarget as usize`) and
/// the environment.
#[derive(Debug, Clone)]
pub struct TextureUnit {
    pub bound: [Arc<Texture>; 4],
    pub env: TextureEnv,
    /// Texture coordinate generation (§2.12.4).
    pub texgen: super::texgen::TexGenUnit,
}

/// The texture state of a context.
#[derive(Debug, Clone)]
pub struct TextureState {
    pub units: [TextureUnit; MAX_TEXTURE_UNITS],
    /// The default texture of each target (`TextureTarget as usize`), name 0.
    pub defaults: [Arc<Texture>; 4],
    /// The proxy texture of each target (§3.8.11): level sizes and formats, no texels.
    pub proxies: [TextureData; 4],
}

impl Default for TextureState {
    fn default() -> Self {
        let defaults = TextureTarget::ALL.map(|t| Arc::new(Texture::new(0, t)));
        let unit =
            TextureUnit { bound: defaults.clone(), env: TextureEnv::default(), texgen: Default::default() };
        TextureState {
            units: std::array::from_fn(|_| unit.clone()),
            defaults,
            proxies: TextureTarget::ALL.map(TextureData::new),
        }
    }
}
