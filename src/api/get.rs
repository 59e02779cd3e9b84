//! State queries: `glGetError` (GL 2.1 §2.5), `glGetBooleanv` / `Integerv` / `Floatv` /
//! `Doublev` (§6.1.1–6.1.2), `glGetString` (§6.1.11) and `glHint` (§5.6).
//!
//! A query yields a [`StateValue`]: up to 16 numbers with the kind the state is stored
//! as. The four getters convert from that kind as §6.1.2 says: booleans become 0/1;
//! integers and enums convert exactly; floats round to the nearest integer, except the
//! normalized ones (colours, depth values, depth range), which map [-1, 1] linearly onto
//! the whole integer range (as Mesa does, `i = trunc(c · (2³¹ − 1))`); anything non-zero
//! is `GL_TRUE`.

use super::Gl;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::pipeline::framebuffer::MAX_DIMENSION;
use crate::state::attrib::{MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH};
use crate::state::enable::{MAX_CLIP_PLANES, MAX_LIGHTS};
use crate::state::{BufferBinding, ColorTarget, HintMode, PixelDirection, PixelStoreModes, PixelStoreParam};
use crate::state::{MatrixMode, ReflectionModel, ShadeModel};
use crate::types::*;

/// A 4×4 matrix as 16 floats in column-major order (or row-major for the transposes).
fn matrix_value(m: &glam::Mat4, transpose: bool) -> StateValue {
    let m = if transpose { m.transpose() } else { *m };
    StateValue::floats(&m.to_cols_array().map(f64::from))
}

/// How a piece of state is stored, which decides how each getter converts it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueKind {
    Boolean,
    /// Integers and enums.
    Integer,
    Float,
    /// Floats in [-1, 1] that integer queries scale to the full integer range.
    NormalizedFloat,
}

/// The value of one `pname`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateValue {
    pub kind: ValueKind,
    len: usize,
    values: [f64; 16],
}

impl StateValue {
    fn from_iter(kind: ValueKind, values: impl ExactSizeIterator<Item = f64>) -> Self {
        debug_assert!(values.len() <= 16);
        let mut v = [0.0; 16];
        let len = values.len().min(16);
        for (slot, value) in v.iter_mut().zip(values) {
            *slot = value;
        }
        StateValue { kind, len, values: v }
    }
    fn new(kind: ValueKind, values: &[f64]) -> Self {
        Self::from_iter(kind, values.iter().copied())
    }
    pub fn booleans(values: &[bool]) -> Self {
        Self::from_iter(ValueKind::Boolean, values.iter().map(|&b| b as u8 as f64))
    }
    pub fn boolean(value: bool) -> Self {
        Self::booleans(&[value])
    }
    pub fn integers(values: &[i64]) -> Self {
        Self::from_iter(ValueKind::Integer, values.iter().map(|&i| i as f64))
    }
    pub fn integer(value: i64) -> Self {
        Self::integers(&[value])
    }
    pub fn enumerant(value: GLenum) -> Self {
        Self::integer(value as i64)
    }
    pub fn floats(values: &[f64]) -> Self {
        Self::new(ValueKind::Float, values)
    }
    pub fn normalized(values: &[f64]) -> Self {
        Self::new(ValueKind::NormalizedFloat, values)
    }

    /// How many values the query writes.
    pub fn len(&self) -> usize {
        self.len
    }
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    fn raw(&self) -> &[f64] {
        &self.values[..self.len]
    }

    pub fn write_booleans(&self, out: &mut [GLboolean]) {
        for (o, v) in out.iter_mut().zip(self.raw()) {
            *o = (*v != 0.0) as GLboolean;
        }
    }
    pub fn write_integers(&self, out: &mut [GLint]) {
        for (o, v) in out.iter_mut().zip(self.raw()) {
            *o = match self.kind {
                ValueKind::NormalizedFloat => (v.clamp(-1.0, 1.0) * i32::MAX as f64) as i32,
                // Enums and masks above i32::MAX keep their bits (e.g. 0xFFFFFFFF → −1).
                ValueKind::Integer if *v > i32::MAX as f64 => *v as u32 as i32,
                _ => v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32,
            };
        }
    }
    pub fn write_floats(&self, out: &mut [GLfloat]) {
        for (o, v) in out.iter_mut().zip(self.raw()) {
            *o = *v as f32;
        }
    }
    pub fn write_doubles(&self, out: &mut [GLdouble]) {
        for (o, v) in out.iter_mut().zip(self.raw()) {
            *o = *v;
        }
    }
}

fn hint_enum(mode: HintMode) -> GLenum {
    match mode {
        HintMode::DontCare => gl::DONT_CARE,
        HintMode::Fastest => gl::FASTEST,
        HintMode::Nicest => gl::NICEST,
    }
}

fn color_target_enum(t: ColorTarget) -> GLenum {
    match t {
        ColorTarget::None => gl::NONE,
        ColorTarget::Front => gl::FRONT,
        ColorTarget::FrontLeft => gl::FRONT_LEFT,
        ColorTarget::Back => gl::BACK,
        ColorTarget::BackLeft => gl::BACK_LEFT,
        ColorTarget::Left => gl::LEFT,
        ColorTarget::FrontAndBack => gl::FRONT_AND_BACK,
    }
}

fn binding_name(b: &BufferBinding) -> StateValue {
    StateValue::integer(b.as_ref().map_or(0, |buf| buf.name as i64))
}

fn pixel_store_value(m: &PixelStoreModes, param: PixelStoreParam) -> StateValue {
    match param {
        PixelStoreParam::SwapBytes => StateValue::boolean(m.swap_bytes),
        PixelStoreParam::LsbFirst => StateValue::boolean(m.lsb_first),
        p => StateValue::integer(m.integer(p) as i64),
    }
}

/// The value `glGetString(GL_VERSION)` returns: the GL version whose commands minigl
/// implements, then the crate's own version.
pub const VERSION_STRING: &str = concat!("1.5 minigl ", env!("CARGO_PKG_VERSION"), "\0");
const VENDOR_STRING: &str = "minigl\0";
const RENDERER_STRING: &str = "minigl software rasterizer\0";
/// Extensions beyond (or folded into) the core version, space separated: only those
/// whose commands and state are all in and work, as Mesa lists them. The texture
/// extensions (`GL_ARB_multitexture`, `GL_EXT_texture_object`, …) wait for texture
/// sampling, though their entry points exist.
const EXTENSIONS_STRING: &str = concat!(
    "GL_ARB_depth_texture GL_ARB_multitexture GL_ARB_pixel_buffer_object GL_ARB_point_parameters ",
    "GL_ARB_point_sprite GL_ARB_shadow GL_ARB_texture_border_clamp GL_ARB_texture_cube_map ",
    "GL_ARB_texture_env_add GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar ",
    "GL_ARB_texture_env_dot3 GL_ARB_texture_mirrored_repeat GL_ARB_texture_non_power_of_two ",
    "GL_ARB_transpose_matrix GL_ARB_vertex_array_object GL_ARB_vertex_buffer_object GL_ARB_window_pos ",
    "GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate ",
    "GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_draw_range_elements GL_EXT_fog_coord ",
    "GL_EXT_multi_draw_arrays GL_EXT_packed_pixels GL_EXT_point_parameters GL_EXT_secondary_color ",
    "GL_EXT_stencil_wrap GL_EXT_texture_edge_clamp GL_EXT_texture_env_add GL_EXT_texture_env_combine ",
    "GL_EXT_texture_lod_bias GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod\0"
);

impl Gl {
    pub fn get_error(&mut self) -> GLenum {
        if self.reject_in_begin_end("glGetError") {
            return Default::default();
        }
        self.errors.take_code()
    }

    /// The value of `pname`, or `GL_INVALID_ENUM` for a name minigl does not know.
    fn state_value(&self, call: &'static str, pname: GLenum) -> GlResult<StateValue> {
        let s = &self.state;
        let cfg = self.fb.config();
        let v = match pname {
            gl::COLOR_CLEAR_VALUE => StateValue::normalized(&s.color.clear_color.map(f64::from)),
            gl::COLOR_WRITEMASK => StateValue::booleans(&s.color.color_mask),
            gl::DRAW_BUFFER => StateValue::enumerant(color_target_enum(s.color.draw_buffer)),
            gl::READ_BUFFER => StateValue::enumerant(color_target_enum(s.pixel_mode.read_buffer)),
            gl::DEPTH_CLEAR_VALUE => StateValue::normalized(&[s.depth.clear_depth]),
            gl::DEPTH_WRITEMASK => StateValue::boolean(s.depth.depth_mask),
            gl::STENCIL_CLEAR_VALUE => StateValue::integer(s.stencil.clear_stencil as i64),
            gl::STENCIL_WRITEMASK => StateValue::integer(s.stencil.writemask[0] as i64),
            gl::STENCIL_BACK_WRITEMASK => StateValue::integer(s.stencil.writemask[1] as i64),
            gl::VIEWPORT => {
                let v = &s.viewport;
                StateValue::integers(&[v.x as i64, v.y as i64, v.width as i64, v.height as i64])
            }
            gl::DEPTH_RANGE => StateValue::normalized(&[s.viewport.near, s.viewport.far]),
            gl::MAX_VIEWPORT_DIMS => StateValue::integers(&[MAX_DIMENSION as i64; 2]),
            gl::SCISSOR_BOX => {
                let b = &s.scissor;
                StateValue::integers(&[b.x as i64, b.y as i64, b.width as i64, b.height as i64])
            }
            gl::PERSPECTIVE_CORRECTION_HINT => {
                StateValue::enumerant(hint_enum(s.hints.perspective_correction))
            }
            gl::POINT_SMOOTH_HINT => StateValue::enumerant(hint_enum(s.hints.point_smooth)),
            gl::LINE_SMOOTH_HINT => StateValue::enumerant(hint_enum(s.hints.line_smooth)),
            gl::POLYGON_SMOOTH_HINT => StateValue::enumerant(hint_enum(s.hints.polygon_smooth)),
            gl::FOG_HINT => StateValue::enumerant(hint_enum(s.hints.fog)),
            gl::GENERATE_MIPMAP_HINT => StateValue::enumerant(hint_enum(s.hints.generate_mipmap)),
            gl::TEXTURE_COMPRESSION_HINT => StateValue::enumerant(hint_enum(s.hints.texture_compression)),
            gl::FRAGMENT_SHADER_DERIVATIVE_HINT => {
                StateValue::enumerant(hint_enum(s.hints.fragment_shader_derivative))
            }
            gl::ARRAY_BUFFER_BINDING => binding_name(&s.buffers.array),
            gl::ELEMENT_ARRAY_BUFFER_BINDING => binding_name(&s.arrays.element_array),
            gl::PIXEL_PACK_BUFFER_BINDING => binding_name(&s.buffers.pixel_pack),
            gl::PIXEL_UNPACK_BUFFER_BINDING => binding_name(&s.buffers.pixel_unpack),
            gl::RED_BITS | gl::GREEN_BITS | gl::BLUE_BITS | gl::ALPHA_BITS => StateValue::integer(8),
            gl::DEPTH_BITS => StateValue::integer(cfg.depth_bits as i64),
            gl::STENCIL_BITS => StateValue::integer(cfg.stencil_bits as i64),
            gl::ACCUM_RED_BITS | gl::ACCUM_GREEN_BITS | gl::ACCUM_BLUE_BITS | gl::ACCUM_ALPHA_BITS => {
                StateValue::integer(cfg.accum_bits as i64)
            }
            gl::ACCUM_CLEAR_VALUE => StateValue::normalized(&s.accum.clear_value.map(f64::from)),
            gl::INDEX_BITS | gl::AUX_BUFFERS | gl::SAMPLE_BUFFERS | gl::SAMPLES => StateValue::integer(0),
            gl::DOUBLEBUFFER => StateValue::boolean(cfg.double_buffered),
            gl::STEREO | gl::INDEX_MODE => StateValue::boolean(false),
            gl::RGBA_MODE => StateValue::boolean(true),
            gl::ATTRIB_STACK_DEPTH => StateValue::integer(s.attrib_stack.len() as i64),
            gl::CLIENT_ATTRIB_STACK_DEPTH => StateValue::integer(s.client_attrib_stack.len() as i64),
            gl::MAX_ATTRIB_STACK_DEPTH => StateValue::integer(MAX_ATTRIB_STACK_DEPTH as i64),
            gl::MAX_CLIENT_ATTRIB_STACK_DEPTH => StateValue::integer(MAX_CLIENT_ATTRIB_STACK_DEPTH as i64),
            gl::MAX_CLIP_PLANES => StateValue::integer(MAX_CLIP_PLANES as i64),
            gl::MAX_LIGHTS => StateValue::integer(MAX_LIGHTS as i64),
            gl::CURRENT_COLOR => StateValue::normalized(&s.current.color.map(f64::from)),
            gl::CURRENT_SECONDARY_COLOR => StateValue::normalized(&s.current.secondary_color.map(f64::from)),
            gl::CURRENT_NORMAL => StateValue::normalized(&s.current.normal.map(f64::from)),
            gl::CURRENT_TEXTURE_COORDS => {
                StateValue::floats(&s.current.texcoords[s.active_texture].map(f64::from))
            }
            gl::CURRENT_FOG_COORD => StateValue::floats(&[s.current.fog_coord as f64]),
            gl::CURRENT_INDEX => StateValue::floats(&[s.current.index as f64]),
            gl::EDGE_FLAG => StateValue::boolean(s.current.edge_flag),
            gl::SHADE_MODEL => StateValue::enumerant(match s.lighting.shade_model {
                ShadeModel::Flat => gl::FLAT,
                ShadeModel::Smooth => gl::SMOOTH,
                ShadeModel::Phong => gl::MGL_PHONG,
            }),
            gl::MGL_REFLECTION_MODEL_HINT => StateValue::enumerant(match s.hints.reflection_model {
                ReflectionModel::BlinnPhong => gl::MGL_BLINN_PHONG,
                ReflectionModel::Phong => gl::MGL_PHONG,
            }),
            gl::MATRIX_MODE => StateValue::enumerant(match s.transform.matrix_mode {
                MatrixMode::Modelview => gl::MODELVIEW,
                MatrixMode::Projection => gl::PROJECTION,
                MatrixMode::Texture => gl::TEXTURE,
                MatrixMode::Color => gl::COLOR,
            }),
            gl::MODELVIEW_MATRIX => matrix_value(s.matrices.modelview.top(), false),
            gl::PROJECTION_MATRIX => matrix_value(s.matrices.projection.top(), false),
            gl::TEXTURE_MATRIX => matrix_value(s.matrices.texture[s.active_texture].top(), false),
            gl::TRANSPOSE_MODELVIEW_MATRIX => matrix_value(s.matrices.modelview.top(), true),
            gl::TRANSPOSE_PROJECTION_MATRIX => matrix_value(s.matrices.projection.top(), true),
            gl::TRANSPOSE_TEXTURE_MATRIX => matrix_value(s.matrices.texture[s.active_texture].top(), true),
            gl::MODELVIEW_STACK_DEPTH => StateValue::integer(s.matrices.modelview.depth() as i64),
            gl::PROJECTION_STACK_DEPTH => StateValue::integer(s.matrices.projection.depth() as i64),
            gl::TEXTURE_STACK_DEPTH => {
                StateValue::integer(s.matrices.texture[s.active_texture].depth() as i64)
            }
            gl::MAX_MODELVIEW_STACK_DEPTH => StateValue::integer(s.matrices.modelview.max_depth() as i64),
            gl::MAX_PROJECTION_STACK_DEPTH => StateValue::integer(s.matrices.projection.max_depth() as i64),
            gl::MAX_TEXTURE_STACK_DEPTH => StateValue::integer(s.matrices.texture[0].max_depth() as i64),
            gl::SUBPIXEL_BITS => StateValue::integer(crate::pipeline::raster::triangle::SUBPIXEL_BITS as i64),
            gl::ACTIVE_TEXTURE => StateValue::enumerant(gl::TEXTURE0 + s.active_texture as GLenum),
            // State areas that answer their own queries (one hook per area).
            p if let Some(v) = self.query_fragment_ops(p) => v,
            p if let Some(v) = self.query_arrays(p) => v,
            p if let Some(v) = self.query_fog(p) => v,
            p if let Some(v) = self.query_polygon_raster(p) => v,
            p if let Some(v) = self.query_line_point(p) => v,
            p if let Some(v) = self.query_lighting(p) => v,
            p if let Some(v) = self.query_raster_pos(p) => v,
            p if let Some(v) = self.query_pixel_rect(p) => v,
            p if let Some(v) = self.query_pixel_map(p) => v,
            p if let Some(v) = self.query_textures(p) => v,
            p if let Some(v) = self.query_evaluators(p) => v,
            p if let Some(v) = self.query_feedback(p) => v,
            p if let Some(v) = self.query_lists(p) => v,
            p => match (PixelStoreParam::decode(p), self.capability(p)) {
                (Some((PixelDirection::Pack, param)), _) => pixel_store_value(&s.pixel_store.pack, param),
                (Some((PixelDirection::Unpack, param)), _) => pixel_store_value(&s.pixel_store.unpack, param),
                (None, Some(on)) => StateValue::boolean(on),
                (None, None) => return Err(GlError::invalid_enum(call, "pname", p)),
            },
        };
        Ok(v)
    }

    /// The value of `pname` as `glGet*` sees it, recording `GL_INVALID_ENUM` for an unknown
    /// name. The C-facing getters use its length to know how much to write.
    pub fn query(&mut self, call: &'static str, pname: GLenum) -> Option<StateValue> {
        if self.reject_in_begin_end(call) {
            return Default::default();
        }
        let r = self.state_value(call, pname).map(Some);
        self.record(r)
    }

    pub fn get_booleanv(&mut self, pname: GLenum, out: &mut [GLboolean]) {
        if self.reject_in_begin_end("glGetBooleanv") {
            return Default::default();
        }
        if let Some(v) = self.query("glGetBooleanv", pname) {
            v.write_booleans(out)
        }
    }
    pub fn get_integerv(&mut self, pname: GLenum, out: &mut [GLint]) {
        if self.reject_in_begin_end("glGetIntegerv") {
            return Default::default();
        }
        if let Some(v) = self.query("glGetIntegerv", pname) {
            v.write_integers(out)
        }
    }
    pub fn get_floatv(&mut self, pname: GLenum, out: &mut [GLfloat]) {
        if self.reject_in_begin_end("glGetFloatv") {
            return Default::default();
        }
        if let Some(v) = self.query("glGetFloatv", pname) {
            v.write_floats(out)
        }
    }
    pub fn get_doublev(&mut self, pname: GLenum, out: &mut [GLdouble]) {
        if self.reject_in_begin_end("glGetDoublev") {
            return Default::default();
        }
        if let Some(v) = self.query("glGetDoublev", pname) {
            v.write_doubles(out)
        }
    }

    /// One integer state value (the first, for multi-valued names).
    pub fn get_integer(&mut self, pname: GLenum) -> GLint {
        let mut v = [0; 16];
        self.get_integerv(pname, &mut v);
        v[0]
    }

    /// `glGetString`: a NUL-terminated static string, or `None` (and `GL_INVALID_ENUM`).
    pub fn get_string(&mut self, name: GLenum) -> Option<&'static str> {
        if self.reject_in_begin_end("glGetString") {
            return Default::default();
        }
        let r = match name {
            gl::VENDOR => Ok(VENDOR_STRING),
            gl::RENDERER => Ok(RENDERER_STRING),
            gl::VERSION => Ok(VERSION_STRING),
            gl::EXTENSIONS => Ok(EXTENSIONS_STRING),
            other => Err(GlError::invalid_enum("glGetString", "name", other)),
        };
        self.record(r.map(Some))
    }

    pub fn hint(&mut self, target: GLenum, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::Hint(target, mode));
        }
        if self.reject_in_begin_end("glHint") {
            return Default::default();
        }
        let r = (|| {
            if target == gl::MGL_REFLECTION_MODEL_HINT {
                // minigl's hint takes its own modes, not FASTEST / NICEST / DONT_CARE.
                self.state.hints.reflection_model = match mode {
                    gl::MGL_BLINN_PHONG => ReflectionModel::BlinnPhong,
                    gl::MGL_PHONG => ReflectionModel::Phong,
                    other => return Err(GlError::invalid_enum("glHint", "mode", other)),
                };
                return Ok(());
            }
            let mode = match mode {
                gl::DONT_CARE => HintMode::DontCare,
                gl::FASTEST => HintMode::Fastest,
                gl::NICEST => HintMode::Nicest,
                other => return Err(GlError::invalid_enum("glHint", "mode", other)),
            };
            let h = &mut self.state.hints;
            let slot = match target {
                gl::PERSPECTIVE_CORRECTION_HINT => &mut h.perspective_correction,
                gl::POINT_SMOOTH_HINT => &mut h.point_smooth,
                gl::LINE_SMOOTH_HINT => &mut h.line_smooth,
                gl::POLYGON_SMOOTH_HINT => &mut h.polygon_smooth,
                gl::FOG_HINT => &mut h.fog,
                gl::GENERATE_MIPMAP_HINT => &mut h.generate_mipmap,
                gl::TEXTURE_COMPRESSION_HINT => &mut h.texture_compression,
                gl::FRAGMENT_SHADER_DERIVATIVE_HINT => &mut h.fragment_shader_derivative,
                other => return Err(GlError::invalid_enum("glHint", "target", other)),
            };
            *slot = mode;
            Ok(())
        })();
        self.record(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_section_6_1_2() {
        let c = StateValue::normalized(&[1.0, 0.0, 0.5, -1.0]);
        let mut i = [0; 4];
        c.write_integers(&mut i);
        assert_eq!(i, [i32::MAX, 0, 1073741823, -i32::MAX]);
        let f = StateValue::floats(&[2.5, -0.4]);
        let mut b = [9; 2];
        f.write_booleans(&mut b);
        assert_eq!(b, [1, 1]);
        f.write_integers(&mut i[..2]);
        assert_eq!(&i[..2], &[3, 0]);
        let mask = StateValue::integer(0xFFFF_FFFF);
        mask.write_integers(&mut i[..1]);
        assert_eq!(i[0], -1);
    }
}
