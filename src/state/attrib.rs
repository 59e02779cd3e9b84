//! The attribute stacks of `glPushAttrib` / `glPushClientAttrib` (GL 2.1 §6.1.14).
//!
//! An entry holds the mask it was pushed with and a copy of each group the mask named
//! (`None` for the others). The enables are copied whole; on pop only the capabilities
//! that belong to the popped groups are written back (table 6.3 lists, per group, which
//! enables it carries, e.g. `GL_BLEND` belongs to both `GL_COLOR_BUFFER_BIT` and
//! `GL_ENABLE_BIT`).

use super::enable::Cap;
use super::{
    AccumBufferState, BufferBinding, ColorBufferState, CurrentState, DepthBufferState, Enables, HintState,
    LightingState, PixelModeState, PixelStoreState, ScissorState, StencilBufferState, TransformState,
    ViewportState,
};
use crate::enums as gl;
use crate::types::GLbitfield;

/// `GL_MAX_ATTRIB_STACK_DEPTH` and `GL_MAX_CLIENT_ATTRIB_STACK_DEPTH` (spec minimum 16).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// One `glPushAttrib` entry.
#[derive(Debug, Clone)]
pub struct SavedAttrib {
    pub mask: GLbitfield,
    pub accum: Option<AccumBufferState>,
    pub enables: Enables,
    pub color: Option<ColorBufferState>,
    pub depth: Option<DepthBufferState>,
    pub stencil: Option<StencilBufferState>,
    pub viewport: Option<ViewportState>,
    pub scissor: Option<ScissorState>,
    pub hints: Option<HintState>,
    pub pixel_mode: Option<PixelModeState>,
    pub current: Option<CurrentState>,
    pub transform: Option<TransformState>,
    pub lighting: Option<LightingState>,
    pub fog: Option<super::fog::FogState>,
    pub line: Option<super::line_point::LineState>,
    pub point: Option<super::line_point::PointState>,
    pub polygon: Option<super::polygon::PolygonState>,
    pub polygon_stipple: Option<super::polygon::PolygonStipple>,
    /// `GL_EVAL_BIT`: the map grids (the enables travel with `enables`).
    pub eval_grids: Option<super::evaluators::MapGrids>,
    /// `GL_TEXTURE_BIT` (tables 6.19–6.21): the active unit, each unit's bindings and
    /// environment, and the parameters of each bound object.
    pub textures: Option<SavedTextures>,
    /// `GL_LIST_BIT`: the list base.
    pub list_base: Option<u32>,
}

/// The `GL_TEXTURE_BIT` group.
#[derive(Debug, Clone)]
pub struct SavedTextures {
    pub active: usize,
    pub units: [super::texture::TextureUnit; super::enable::MAX_TEXTURE_UNITS],
    /// Per unit, per target, the bound object's parameters when pushed.
    pub params: Vec<[crate::objects::texture::TextureParams; 4]>,
}

/// One `glPushClientAttrib` entry.
#[derive(Debug, Clone)]
pub struct SavedClientAttrib {
    pub mask: GLbitfield,
    /// Pixel store modes with the pixel pack/unpack buffer bindings (table 6.16).
    pub pixel_store: Option<(PixelStoreState, BufferBinding, BufferBinding)>,
    /// The vertex array group (tables 6.6–6.9): the array buffer binding; the bound
    /// vertex array object's name and arrays (element array binding included) and the
    /// client active texture unit.
    pub vertex_array: Option<(BufferBinding, super::arrays::SavedArrays)>,
}

/// The enables each server attribute group carries besides `GL_ENABLE_BIT`, which
/// carries them all (GL 2.1 table 6.3 and the "attribute" column of tables 6.5–6.40).
pub fn enables_of_group(mask: GLbitfield) -> u128 {
    if mask & gl::ENABLE_BIT != 0 {
        return u128::MAX;
    }
    use Cap::*;
    let groups: [(GLbitfield, &[Cap]); 12] = [
        (gl::COLOR_BUFFER_BIT, &[AlphaTest, Blend, Dither, ColorLogicOp, IndexLogicOp]),
        (gl::DEPTH_BUFFER_BIT, &[DepthTest]),
        (gl::STENCIL_BUFFER_BIT, &[StencilTest]),
        (gl::SCISSOR_BIT, &[ScissorTest]),
        // GL 2.1 §6.2, the "Coloring" state table: COLOR_SUM is fog/enable state.
        (gl::FOG_BIT, &[Fog, ColorSum]),
        (
            gl::LIGHTING_BIT,
            &[Lighting, ColorMaterial, Light0, Light1, Light2, Light3, Light4, Light5, Light6, Light7],
        ),
        (gl::LINE_BIT, &[LineSmooth, LineStipple]),
        (gl::POINT_BIT, &[PointSmooth, PointSprite]),
        (
            gl::POLYGON_BIT,
            &[
                CullFace,
                PolygonSmooth,
                PolygonStipple,
                PolygonOffsetFill,
                PolygonOffsetLine,
                PolygonOffsetPoint,
            ],
        ),
        (
            gl::TRANSFORM_BIT,
            &[
                Normalize,
                RescaleNormal,
                ClipPlane0,
                ClipPlane1,
                ClipPlane2,
                ClipPlane3,
                ClipPlane4,
                ClipPlane5,
                ClipPlane6,
                ClipPlane7,
            ],
        ),
        (
            gl::EVAL_BIT,
            &[
                AutoNormal,
                Map1Color4,
                Map1Index,
                Map1Normal,
                Map1TextureCoord1,
                Map1TextureCoord2,
                Map1TextureCoord3,
                Map1TextureCoord4,
                Map1Vertex3,
                Map1Vertex4,
                Map2Color4,
                Map2Index,
                Map2Normal,
                Map2TextureCoord1,
                Map2TextureCoord2,
                Map2TextureCoord3,
                Map2TextureCoord4,
                Map2Vertex3,
                Map2Vertex4,
            ],
        ),
        (gl::MULTISAMPLE_BIT, &[Multisample, SampleAlphaToCoverage, SampleAlphaToOne, SampleCoverage]),
    ];
    groups.iter().filter(|(bit, _)| mask & bit != 0).fold(0, |m, (_, caps)| m | Cap::mask(caps))
}

/// Whether popping `mask` restores the per-texture-unit enables (`GL_TEXTURE_BIT` and
/// `GL_ENABLE_BIT` carry them).
pub fn group_restores_unit_enables(mask: GLbitfield) -> bool {
    mask & (gl::ENABLE_BIT | gl::TEXTURE_BIT) != 0
}
