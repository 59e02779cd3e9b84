//! The state of one context, as plain data: one struct per GL attribute group
//! (GL 2.1 §6.1.14, table 6.3), `Default` = the spec's initial values (GL 2.1 §6.2).
//!
//! Grouping by attribute group is what makes `glPushAttrib` a copy of the groups its mask
//! names and `glPopAttrib` a copy back. Object bindings (which hold `Arc`s into the share
//! group) live beside the groups, never inside a group that `glPushAttrib` copies unless
//! the spec puts them there. Nothing here validates: the `api` layer checks every argument
//! before it writes a field.

pub mod arrays;
pub mod attrib;
pub mod current;
pub mod enable;
pub mod evaluators;
pub mod fog;
pub mod fragment;
pub mod lighting;
pub mod line_point;
pub mod pixel_transfer;
pub mod polygon;
pub mod raster_pos;
pub mod texgen;
pub mod texture;
pub mod transform;

pub use current::CurrentState;
pub use enable::{Cap, Enables, UnitCap};
pub use lighting::LightingState;
pub use transform::{MatrixMode, MatrixStacks, TransformState};

use crate::objects::buffer::Buffer;
use std::sync::Arc;

/// Which colour buffers drawing writes (`glDrawBuffer`) or reading reads (`glReadBuffer`),
/// as the command named them: the `DRAW_BUFFER` and `READ_BUFFER` queries return the
/// name given (GL 2.1 §4.2.1, table 6.21), e.g. `GL_LEFT`, not the buffers it resolves
/// to. minigl's framebuffers are mono (no stereo), without auxiliary buffers, so the
/// names of right buffers never get here; `Gl::draw_targets` / `Gl::read_target`
/// resolve a name to the buffers that exist.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorTarget {
    None,
    Front,
    FrontLeft,
    Back,
    BackLeft,
    /// Front left and back left: both colour buffers when double buffered (drawing);
    /// the front left buffer when reading.
    Left,
    FrontAndBack,
}

/// `glShadeModel` (GL 2.1 §2.14.7), in the `GL_LIGHTING_BIT` group.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShadeModel {
    /// `GL_FLAT`: the provoking vertex's colours over the primitive.
    Flat,
    /// `GL_SMOOTH`: Gouraud shading, colours from the vertices interpolated.
    #[default]
    Smooth,
    /// `MGL_PHONG` (beyond GL): with lighting on, positions and normals interpolated
    /// and the lighting equation evaluated per fragment; without lighting, as `Smooth`.
    Phong,
}

/// `glHint(MGL_REFLECTION_MODEL_HINT, …)`, beyond GL: the specular term of the lighting
/// equation, in the `GL_HINT_BIT` group.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ReflectionModel {
    /// `MGL_BLINN_PHONG`: GL's (n · ĥ)^s with the half vector (GL 2.1 §2.14.1).
    #[default]
    BlinnPhong,
    /// `MGL_PHONG`: Phong's (r · v)^s, r the light direction reflected about n.
    Phong,
}

/// `GL_COLOR_BUFFER_BIT` state implemented so far (GL 2.1 table 6.21).
#[derive(Debug, Clone, PartialEq)]
pub struct ColorBufferState {
    pub clear_color: [f32; 4],
    pub color_mask: [bool; 4],
    pub draw_buffer: ColorTarget,
    /// Alpha test, blending, logic op (GL 2.1 §4.1.4, §4.1.8, §4.1.10).
    pub ops: fragment::ColorOpsState,
}

/// `GL_ACCUM_BUFFER_BIT` state (GL 2.1 §4.2.3): the accumulation clear value, each
/// component clamped to [−1, 1].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AccumBufferState {
    pub clear_value: [f32; 4],
}

/// `GL_DEPTH_BUFFER_BIT` state (GL 2.1 table 6.21).
#[derive(Debug, Clone, PartialEq)]
pub struct DepthBufferState {
    pub clear_depth: f64,
    pub depth_mask: bool,
    /// `glDepthFunc` (GL 2.1 §4.1.6).
    pub func: fragment::CompareFunc,
}

impl Default for DepthBufferState {
    fn default() -> Self {
        DepthBufferState { clear_depth: 1.0, depth_mask: true, func: fragment::CompareFunc::Less }
    }
}

/// `GL_STENCIL_BUFFER_BIT` state (GL 2.1 table 6.21); the write masks are per face since
/// GL 2.0 (`glStencilMaskSeparate`), `[front, back]`.
#[derive(Debug, Clone, PartialEq)]
pub struct StencilBufferState {
    pub clear_stencil: i32,
    pub writemask: [u32; 2],
    /// `glStencilFuncSeparate` / `glStencilOpSeparate` state, `[front, back]` (GL 2.0 §4.1.5).
    pub faces: [fragment::StencilFace; 2],
}

impl Default for StencilBufferState {
    fn default() -> Self {
        StencilBufferState {
            clear_stencil: 0,
            writemask: [u32::MAX; 2],
            faces: [fragment::StencilFace::default(); 2],
        }
    }
}

/// `GL_VIEWPORT_BIT` state (GL 2.1 §2.11.1, table 6.8).
#[derive(Debug, Clone, PartialEq)]
pub struct ViewportState {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    /// `glDepthRange`, each clamped to [0, 1].
    pub near: f64,
    pub far: f64,
}

impl ViewportState {
    /// The initial viewport covers the window the context is first made current with.
    pub fn for_window(width: i32, height: i32) -> Self {
        ViewportState { x: 0, y: 0, width, height, near: 0.0, far: 1.0 }
    }
}

/// `GL_SCISSOR_BIT` state, besides the enable (GL 2.1 §4.1.2, table 6.19).
#[derive(Debug, Clone, PartialEq)]
pub struct ScissorState {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

/// The value of one hint (GL 2.1 §5.6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HintMode {
    #[default]
    DontCare,
    Fastest,
    Nicest,
}

/// `GL_HINT_BIT` state (GL 2.1 table 6.45).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HintState {
    pub perspective_correction: HintMode,
    pub point_smooth: HintMode,
    pub line_smooth: HintMode,
    pub polygon_smooth: HintMode,
    pub fog: HintMode,
    pub generate_mipmap: HintMode,
    pub texture_compression: HintMode,
    pub fragment_shader_derivative: HintMode,
    /// `MGL_REFLECTION_MODEL_HINT`.
    pub reflection_model: ReflectionModel,
}

/// `GL_PIXEL_MODE_BIT` state implemented so far (GL 2.1 table 6.17).
#[derive(Debug, Clone, PartialEq)]
pub struct PixelModeState {
    pub read_buffer: ColorTarget,
    pub transfer: pixel_transfer::PixelTransfer,
    pub zoom: pixel_transfer::PixelZoom,
}

/// One direction of `glPixelStore` (GL 2.1 §3.6.1, §4.3.2, table 6.16).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelStoreModes {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub image_height: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub skip_images: i32,
    pub alignment: i32,
}

impl Default for PixelStoreModes {
    fn default() -> Self {
        PixelStoreModes {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            image_height: 0,
            skip_rows: 0,
            skip_pixels: 0,
            skip_images: 0,
            alignment: 4,
        }
    }
}

/// Which direction of pixel transfer a `glPixelStore` parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PixelDirection {
    /// Framebuffer → client memory (`GL_PACK_*`).
    Pack,
    /// Client memory → GL (`GL_UNPACK_*`).
    Unpack,
}

/// A `glPixelStore` parameter, decoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PixelStoreParam {
    SwapBytes,
    LsbFirst,
    RowLength,
    ImageHeight,
    SkipRows,
    SkipPixels,
    SkipImages,
    Alignment,
}

impl PixelStoreParam {
    /// Decodes a `GL_PACK_*` / `GL_UNPACK_*` name.
    pub fn decode(pname: crate::types::GLenum) -> Option<(PixelDirection, PixelStoreParam)> {
        use crate::enums as gl;
        use PixelDirection::*;
        use PixelStoreParam::*;
        Some(match pname {
            gl::PACK_SWAP_BYTES => (Pack, SwapBytes),
            gl::PACK_LSB_FIRST => (Pack, LsbFirst),
            gl::PACK_ROW_LENGTH => (Pack, RowLength),
            gl::PACK_IMAGE_HEIGHT => (Pack, ImageHeight),
            gl::PACK_SKIP_ROWS => (Pack, SkipRows),
            gl::PACK_SKIP_PIXELS => (Pack, SkipPixels),
            gl::PACK_SKIP_IMAGES => (Pack, SkipImages),
            gl::PACK_ALIGNMENT => (Pack, Alignment),
            gl::UNPACK_SWAP_BYTES => (Unpack, SwapBytes),
            gl::UNPACK_LSB_FIRST => (Unpack, LsbFirst),
            gl::UNPACK_ROW_LENGTH => (Unpack, RowLength),
            gl::UNPACK_IMAGE_HEIGHT => (Unpack, ImageHeight),
            gl::UNPACK_SKIP_ROWS => (Unpack, SkipRows),
            gl::UNPACK_SKIP_PIXELS => (Unpack, SkipPixels),
            gl::UNPACK_SKIP_IMAGES => (Unpack, SkipImages),
            gl::UNPACK_ALIGNMENT => (Unpack, Alignment),
            _ => return None,
        })
    }
}

impl PixelStoreModes {
    /// An integer-valued parameter (booleans read as 0/1).
    pub fn integer(&self, param: PixelStoreParam) -> i32 {
        match param {
            PixelStoreParam::SwapBytes => self.swap_bytes as i32,
            PixelStoreParam::LsbFirst => self.lsb_first as i32,
            PixelStoreParam::RowLength => self.row_length,
            PixelStoreParam::ImageHeight => self.image_height,
            PixelStoreParam::SkipRows => self.skip_rows,
            PixelStoreParam::SkipPixels => self.skip_pixels,
            PixelStoreParam::SkipImages => self.skip_images,
            PixelStoreParam::Alignment => self.alignment,
        }
    }

    /// Sets a parameter the caller has validated.
    pub fn set(&mut self, param: PixelStoreParam, value: i32) {
        match param {
            PixelStoreParam::SwapBytes => self.swap_bytes = value != 0,
            PixelStoreParam::LsbFirst => self.lsb_first = value != 0,
            PixelStoreParam::RowLength => self.row_length = value,
            PixelStoreParam::ImageHeight => self.image_height = value,
            PixelStoreParam::SkipRows => self.skip_rows = value,
            PixelStoreParam::SkipPixels => self.skip_pixels = value,
            PixelStoreParam::SkipImages => self.skip_images = value,
            PixelStoreParam::Alignment => self.alignment = value,
        }
    }
}

/// `GL_CLIENT_PIXEL_STORE_BIT` state: packing (reads into client memory) and unpacking.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PixelStoreState {
    pub pack: PixelStoreModes,
    pub unpack: PixelStoreModes,
}

/// A buffer object binding point (GL 2.1 §2.9): `None` is name 0.
pub type BufferBinding = Option<Arc<Buffer>>;

/// The buffer bindings of GL 2.1 (§2.9, §4.3.5): the array buffer is client state
/// (`GL_CLIENT_VERTEX_ARRAY_BIT`), pixel pack/unpack are client pixel store state. The
/// element array binding is vertex array object state (`VertexArrays::element_array`).
#[derive(Debug, Clone, Default)]
pub struct BufferBindings {
    pub array: BufferBinding,
    pub pixel_pack: BufferBinding,
    pub pixel_unpack: BufferBinding,
}

/// The whole state of a context.
#[derive(Debug, Clone)]
pub struct GlState {
    pub accum: AccumBufferState,
    pub enables: Enables,
    /// `GL_LINE_BIT` and `GL_POINT_BIT`, besides their enables.
    pub line: line_point::LineState,
    pub point: line_point::PointState,
    /// `GL_POLYGON_BIT` (besides its enables) and `GL_POLYGON_STIPPLE_BIT`.
    pub polygon: polygon::PolygonState,
    pub polygon_stipple: polygon::PolygonStipple,
    pub current: CurrentState,
    pub transform: TransformState,
    pub matrices: MatrixStacks,
    pub lighting: LightingState,
    /// `GL_FOG_BIT`, besides its enables (GL 2.1 §3.10).
    pub fog: fog::FogState,
    /// The evaluator maps and grids (GL 2.1 §5.1); the grids are `GL_EVAL_BIT` state.
    pub eval: evaluators::EvalState,
    pub color: ColorBufferState,
    pub depth: DepthBufferState,
    pub stencil: StencilBufferState,
    pub viewport: ViewportState,
    pub scissor: ScissorState,
    pub hints: HintState,
    pub pixel_mode: PixelModeState,
    /// The `glPixelMap` tables (GL 2.1 §3.6.3): in no attribute group.
    pub pixel_maps: pixel_transfer::PixelMaps,
    pub pixel_store: PixelStoreState,
    pub buffers: BufferBindings,
    /// The bound vertex array object's arrays (GL 2.1 §2.8, GL 3.0 §2.10).
    pub arrays: arrays::VertexArrays,
    /// The vertex array object names and the unbound objects' arrays.
    pub vertex_array_objects: arrays::VertexArrayObjects,
    /// `glClientActiveTexture`'s unit (GL 2.1 §2.7), client state: which texture
    /// coordinate array `glTexCoordPointer` and the client-state enables address.
    pub client_active_texture: usize,
    /// `glActiveTexture`'s unit, an index below `MAX_TEXTURE_UNITS`.
    pub active_texture: usize,
    /// Texture bindings and environments per unit, and the default textures.
    pub textures: texture::TextureState,
    pub attrib_stack: Vec<attrib::SavedAttrib>,
    pub client_attrib_stack: Vec<attrib::SavedClientAttrib>,
    /// `glListBase`'s offset (GL 2.1 §5.4; the `GL_LIST_BIT` group).
    pub list_base: u32,
}

impl GlState {
    /// The initial state of a context whose window is `width`×`height`, drawing to the
    /// back buffer if it has one (GL 2.1 §4.2.1).
    pub fn new(width: i32, height: i32, double_buffered: bool) -> Self {
        let default_target = if double_buffered { ColorTarget::Back } else { ColorTarget::Front };
        GlState {
            accum: AccumBufferState::default(),
            enables: Enables::default(),
            line: line_point::LineState::default(),
            point: line_point::PointState::default(),
            polygon: polygon::PolygonState::default(),
            polygon_stipple: polygon::PolygonStipple::default(),
            current: CurrentState::default(),
            transform: TransformState::default(),
            matrices: MatrixStacks::default(),
            lighting: LightingState::default(),
            fog: fog::FogState::default(),
            eval: evaluators::EvalState::default(),
            color: ColorBufferState {
                clear_color: [0.0; 4],
                color_mask: [true; 4],
                draw_buffer: default_target,
                ops: fragment::ColorOpsState::default(),
            },
            depth: DepthBufferState::default(),
            stencil: StencilBufferState::default(),
            viewport: ViewportState::for_window(width, height),
            scissor: ScissorState { x: 0, y: 0, width, height },
            hints: HintState::default(),
            pixel_mode: PixelModeState {
                read_buffer: default_target,
                transfer: Default::default(),
                zoom: Default::default(),
            },
            pixel_maps: Default::default(),
            pixel_store: PixelStoreState::default(),
            buffers: BufferBindings::default(),
            arrays: Default::default(),
            vertex_array_objects: Default::default(),
            client_active_texture: 0,
            active_texture: 0,
            textures: Default::default(),
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            list_base: 0,
        }
    }
}
