//! Vertex array state commands (GL 2.1 §2.8): the pointer commands of table 2.4 and
//! `glVertexAttribPointer` (§2.7), the client-state enables, `glClientActiveTexture`,
//! `glInterleavedArrays` (table 2.5), `glGetPointerv` and the array queries (tables
//! 6.6–6.8), the generic attribute commands `glVertexAttrib*` / `glGetVertexAttrib*`
//! (§2.7, §6.1.15), and vertex array objects (GL 3.0 §2.10 / ARB_vertex_array_object).
//!
//! The state is `state::arrays` (see the top of that file); drawing from it is
//! `array_draw.rs`. A pointer is an address or a buffer offset kept as `usize`: nothing
//! here reads through it.
//!
//! Vertex array objects are per context (GL 3.0 appendix D: they are not shared). The
//! bound object's arrays are `GlState::arrays`; the others wait in
//! `GlState::vertex_array_objects`, and binding swaps the two.

use super::Gl;
use super::get::StateValue;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::state::arrays::{ArrayKind, ArrayPointer, ArraySource, ComponentType, MAX_VERTEX_ATTRIBS};
use crate::state::arrays::{SavedArrays, VaoSlot};
use crate::state::enable::MAX_TEXTURE_UNITS;
use crate::types::*;

impl TryFrom<GLenum> for ComponentType {
    type Error = GLenum;
    fn try_from(value: GLenum) -> Result<Self, GLenum> {
        use ComponentType::*;
        Ok(match value {
            gl::BYTE => Byte,
            gl::UNSIGNED_BYTE => UnsignedByte,
            gl::SHORT => Short,
            gl::UNSIGNED_SHORT => UnsignedShort,
            gl::INT => Int,
            gl::UNSIGNED_INT => UnsignedInt,
            gl::FLOAT => Float,
            gl::DOUBLE => Double,
            other => return Err(other),
        })
    }
}

pub(crate) fn type_enum(ty: ComponentType) -> GLenum {
    use ComponentType::*;
    match ty {
        Byte => gl::BYTE,
        UnsignedByte => gl::UNSIGNED_BYTE,
        Short => gl::SHORT,
        UnsignedShort => gl::UNSIGNED_SHORT,
        Int => gl::INT,
        UnsignedInt => gl::UNSIGNED_INT,
        Float => gl::FLOAT,
        Double => gl::DOUBLE,
    }
}

use ComponentType::{Byte, Double, Float, Int, Short, UnsignedByte, UnsignedInt, UnsignedShort};

/// The sizes and types table 2.4 allows each pointer command.
struct Format {
    call: &'static str,
    sizes: &'static [i32],
    types: &'static [ComponentType],
    normalized: bool,
}

const ALL_TYPES: &[ComponentType] =
    &[Byte, UnsignedByte, Short, UnsignedShort, Int, UnsignedInt, Float, Double];
const VERTEX: Format = Format {
    call: "glVertexPointer",
    sizes: &[2, 3, 4],
    types: &[Short, Int, Float, Double],
    normalized: false,
};
const NORMAL: Format = Format {
    call: "glNormalPointer",
    sizes: &[3],
    types: &[Byte, Short, Int, Float, Double],
    normalized: true,
};
const COLOR: Format = Format { call: "glColorPointer", sizes: &[3, 4], types: ALL_TYPES, normalized: true };
const SECONDARY_COLOR: Format =
    Format { call: "glSecondaryColorPointer", sizes: &[3], types: ALL_TYPES, normalized: true };
const INDEX: Format = Format {
    call: "glIndexPointer",
    sizes: &[1],
    types: &[UnsignedByte, Short, Int, Float, Double],
    normalized: false,
};
const FOG_COORD: Format =
    Format { call: "glFogCoordPointer", sizes: &[1], types: &[Float, Double], normalized: false };
const TEX_COORD: Format = Format {
    call: "glTexCoordPointer",
    sizes: &[1, 2, 3, 4],
    types: &[Short, Int, Float, Double],
    normalized: false,
};

/// The client-state capabilities of `glEnableClientState` (§2.8).
fn client_array(cap: GLenum, client_unit: usize) -> Option<ArrayKind> {
    Some(match cap {
        gl::VERTEX_ARRAY => ArrayKind::Vertex,
        gl::NORMAL_ARRAY => ArrayKind::Normal,
        gl::COLOR_ARRAY => ArrayKind::Color,
        gl::SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
        gl::INDEX_ARRAY => ArrayKind::Index,
        gl::FOG_COORD_ARRAY => ArrayKind::FogCoord,
        gl::EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
        gl::TEXTURE_COORD_ARRAY => ArrayKind::TexCoord(client_unit),
        _ => return None,
    })
}

fn checked_stride(call: &'static str, stride: GLsizei) -> GlResult<i32> {
    if stride < 0 {
        return Err(GlError::invalid_value(call, format!("stride {stride} is negative")));
    }
    Ok(stride)
}

fn checked_attrib_index(call: &'static str, index: GLuint) -> GlResult<usize> {
    if index as usize >= MAX_VERTEX_ATTRIBS {
        return Err(GlError::invalid_value(
            call,
            format!("index {index} is not below GL_MAX_VERTEX_ATTRIBS = {MAX_VERTEX_ATTRIBS}"),
        ));
    }
    Ok(index as usize)
}

/// Table 2.5: the arrays one `glInterleavedArrays` format sets, as (components, offset
/// in floats) with the colour's type, and the stride in bytes of a tightly packed
/// element. `c` (4 unsigned bytes) takes the room of one float.
struct Interleaved {
    texcoord: Option<(u8, usize)>,
    color: Option<(u8, ComponentType, usize)>,
    normal: Option<usize>,
    vertex: (u8, usize),
    floats: usize,
}

fn interleaved(format: GLenum) -> Option<Interleaved> {
    let f = |texcoord, color, normal, vertex, floats| Interleaved { texcoord, color, normal, vertex, floats };
    const UB: ComponentType = UnsignedByte;
    Some(match format {
        gl::V2F => f(None, None, None, (2, 0), 2),
        gl::V3F => f(None, None, None, (3, 0), 3),
        gl::C4UB_V2F => f(None, Some((4, UB, 0)), None, (2, 1), 3),
        gl::C4UB_V3F => f(None, Some((4, UB, 0)), None, (3, 1), 4),
        gl::C3F_V3F => f(None, Some((3, Float, 0)), None, (3, 3), 6),
        gl::N3F_V3F => f(None, None, Some(0), (3, 3), 6),
        gl::C4F_N3F_V3F => f(None, Some((4, Float, 0)), Some(4), (3, 7), 10),
        gl::T2F_V3F => f(Some((2, 0)), None, None, (3, 2), 5),
        gl::T4F_V4F => f(Some((4, 0)), None, None, (4, 4), 8),
        gl::T2F_C4UB_V3F => f(Some((2, 0)), Some((4, UB, 2)), None, (3, 3), 6),
        gl::T2F_C3F_V3F => f(Some((2, 0)), Some((3, Float, 2)), None, (3, 5), 8),
        gl::T2F_N3F_V3F => f(Some((2, 0)), None, Some(2), (3, 5), 8),
        gl::T2F_C4F_N3F_V3F => f(Some((2, 0)), Some((4, Float, 2)), Some(6), (3, 9), 12),
        gl::T4F_C4F_N3F_V4F => f(Some((4, 0)), Some((4, Float, 4)), Some(8), (4, 11), 15),
        _ => return None,
    })
}

impl Gl {
    /// ARB_vertex_array_object (and Mesa, in compatibility contexts too): with an
    /// object other than 0 bound, arrays live in buffers; a non-null client pointer with
    /// no `GL_ARRAY_BUFFER` bound is `GL_INVALID_OPERATION`.
    fn check_vao_pointer(&self, call: &'static str, pointer: usize) -> GlResult {
        if self.state.vertex_array_objects.bound != 0 && self.state.buffers.array.is_none() && pointer != 0 {
            return Err(GlError::invalid_operation(
                call,
                "a vertex array object is bound: arrays must come from a buffer object",
            ));
        }
        Ok(())
    }

    /// The array a pointer command sets, pointing at `pointer` with the buffer now bound
    /// to `GL_ARRAY_BUFFER` (§2.9.1), or client memory with 0 bound.
    fn point_array(
        &mut self,
        kind: ArrayKind,
        size: u8,
        ty: ComponentType,
        normalized: bool,
        stride: i32,
        pointer: usize,
    ) {
        let source = match &self.state.buffers.array {
            Some(buffer) => ArraySource::Buffer(buffer.clone()),
            None => ArraySource::Client,
        };
        let array = self.state.arrays.get_mut(kind);
        *array = ArrayPointer { enabled: array.enabled, size, ty, normalized, stride, pointer, source };
    }

    /// A pointer command of table 2.4, validated against `format` (a bad size is
    /// `GL_INVALID_VALUE`, a bad type `GL_INVALID_ENUM`, a negative stride
    /// `GL_INVALID_VALUE`; then nothing changes).
    fn pointer_command(
        &mut self,
        format: &Format,
        kind: ArrayKind,
        size: GLint,
        ty: GLenum,
        stride: GLsizei,
        pointer: usize,
    ) {
        if self.reject_in_begin_end(format.call) {
            return;
        }
        let r = (|| {
            if !format.sizes.contains(&size) {
                return Err(GlError::invalid_value(format.call, format!("size {size} is not accepted")));
            }
            let ty = ComponentType::try_from(ty)
                .ok()
                .filter(|t| format.types.contains(t))
                .ok_or_else(|| GlError::invalid_enum(format.call, "type", ty))?;
            let stride = checked_stride(format.call, stride)?;
            self.check_vao_pointer(format.call, pointer)?;
            self.point_array(kind, size as u8, ty, format.normalized, stride, pointer);
            Ok(())
        })();
        self.record(r)
    }

    /// `glVertexPointer`: `pointer` is a client address, or an offset into the bound
    /// `GL_ARRAY_BUFFER`. Nothing reads it until a draw.
    pub fn vertex_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: usize) {
        self.pointer_command(&VERTEX, ArrayKind::Vertex, size, ty, stride, pointer)
    }

    pub fn normal_pointer(&mut self, ty: GLenum, stride: GLsizei, pointer: usize) {
        self.pointer_command(&NORMAL, ArrayKind::Normal, 3, ty, stride, pointer)
    }

    pub fn color_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: usize) {
        self.pointer_command(&COLOR, ArrayKind::Color, size, ty, stride, pointer)
    }

    pub fn secondary_color_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: usize) {
        self.pointer_command(&SECONDARY_COLOR, ArrayKind::SecondaryColor, size, ty, stride, pointer)
    }

    pub fn index_pointer(&mut self, ty: GLenum, stride: GLsizei, pointer: usize) {
        self.pointer_command(&INDEX, ArrayKind::Index, 1, ty, stride, pointer)
    }

    pub fn fog_coord_pointer(&mut self, ty: GLenum, stride: GLsizei, pointer: usize) {
        self.pointer_command(&FOG_COORD, ArrayKind::FogCoord, 1, ty, stride, pointer)
    }

    /// `glTexCoordPointer`: the client active texture unit's array.
    pub fn tex_coord_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: usize) {
        let unit = self.state.client_active_texture;
        self.pointer_command(&TEX_COORD, ArrayKind::TexCoord(unit), size, ty, stride, pointer)
    }

    /// `glEdgeFlagPointer`: `GLboolean` elements.
    pub fn edge_flag_pointer(&mut self, stride: GLsizei, pointer: usize) {
        const CALL: &str = "glEdgeFlagPointer";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = checked_stride(CALL, stride)
            .and_then(|stride| self.check_vao_pointer(CALL, pointer).map(|_| stride))
            .map(|stride| self.point_array(ArrayKind::EdgeFlag, 1, UnsignedByte, false, stride, pointer));
        self.record(r)
    }

    /// `glVertexAttribPointer` (GL 2.1 §2.8): `index` below `GL_MAX_VERTEX_ATTRIBS`,
    /// sizes 1–4, every type of table 2.4, normalised when `normalized` is true.
    pub fn vertex_attrib_pointer(
        &mut self,
        index: GLuint,
        size: GLint,
        ty: GLenum,
        normalized: GLboolean,
        stride: GLsizei,
        pointer: usize,
    ) {
        const CALL: &str = "glVertexAttribPointer";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let index = checked_attrib_index(CALL, index)?;
            if !(1..=4).contains(&size) {
                return Err(GlError::invalid_value(CALL, format!("size {size} is not accepted")));
            }
            let ty = ComponentType::try_from(ty).map_err(|t| GlError::invalid_enum(CALL, "type", t))?;
            let stride = checked_stride(CALL, stride)?;
            self.check_vao_pointer(CALL, pointer)?;
            self.point_array(ArrayKind::Generic(index), size as u8, ty, normalized != 0, stride, pointer);
            Ok(())
        })();
        self.record(r)
    }

    fn client_state(&mut self, call: &'static str, cap: GLenum, on: bool) {
        if self.reject_in_begin_end(call) {
            return;
        }
        match client_array(cap, self.state.client_active_texture) {
            Some(kind) => self.state.arrays.get_mut(kind).enabled = on,
            None => self.errors.record(GlError::invalid_enum(call, "array", cap)),
        }
    }

    pub fn enable_client_state(&mut self, cap: GLenum) {
        self.client_state("glEnableClientState", cap, true)
    }

    pub fn disable_client_state(&mut self, cap: GLenum) {
        self.client_state("glDisableClientState", cap, false)
    }

    fn vertex_attrib_array(&mut self, call: &'static str, index: GLuint, on: bool) {
        if self.reject_in_begin_end(call) {
            return;
        }
        let r = checked_attrib_index(call, index).map(|i| self.state.arrays.generic[i].enabled = on);
        self.record(r)
    }

    pub fn enable_vertex_attrib_array(&mut self, index: GLuint) {
        self.vertex_attrib_array("glEnableVertexAttribArray", index, true)
    }

    pub fn disable_vertex_attrib_array(&mut self, index: GLuint) {
        self.vertex_attrib_array("glDisableVertexAttribArray", index, false)
    }

    /// `glClientActiveTexture` (GL 2.1 §2.7): `GL_TEXTUREi`, i below the texture
    /// coordinate sets.
    pub fn client_active_texture(&mut self, texture: GLenum) {
        const CALL: &str = "glClientActiveTexture";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let unit = texture.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return self.errors.record(GlError::invalid_enum(CALL, "texture", texture));
        }
        self.state.client_active_texture = unit;
    }

    /// `glInterleavedArrays` (GL 2.1 §2.8, table 2.5): sets and enables the arrays of
    /// `format` at `pointer` (an offset with a buffer bound) and disables the others of
    /// the conventional set, as the spec's equivalent command sequence does; the
    /// texture coordinate array is the client active unit's.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: GLsizei, pointer: usize) {
        const CALL: &str = "glInterleavedArrays";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let stride = checked_stride(CALL, stride)?;
            let layout = interleaved(format).ok_or_else(|| GlError::invalid_enum(CALL, "format", format))?;
            self.check_vao_pointer(CALL, pointer)?;
            const F: usize = std::mem::size_of::<f32>();
            let stride = if stride == 0 { (layout.floats * F) as i32 } else { stride };
            let at = |floats: usize| pointer.wrapping_add(floats * F);
            let unit = self.state.client_active_texture;
            for kind in
                [ArrayKind::EdgeFlag, ArrayKind::Index, ArrayKind::SecondaryColor, ArrayKind::FogCoord]
            {
                self.state.arrays.get_mut(kind).enabled = false;
            }
            let texcoord = ArrayKind::TexCoord(unit);
            self.state.arrays.get_mut(texcoord).enabled = layout.texcoord.is_some();
            if let Some((size, offset)) = layout.texcoord {
                self.point_array(texcoord, size, Float, false, stride, at(offset));
            }
            self.state.arrays.color.enabled = layout.color.is_some();
            if let Some((size, ty, offset)) = layout.color {
                self.point_array(ArrayKind::Color, size, ty, true, stride, at(offset));
            }
            self.state.arrays.normal.enabled = layout.normal.is_some();
            if let Some(offset) = layout.normal {
                self.point_array(ArrayKind::Normal, 3, Float, true, stride, at(offset));
            }
            let (size, offset) = layout.vertex;
            self.state.arrays.vertex.enabled = true;
            self.point_array(ArrayKind::Vertex, size, Float, false, stride, at(offset));
            Ok(())
        })();
        self.record(r)
    }

    /// `glGetPointerv` (§6.1.11): an array's pointer as given (an offset for arrays in
    /// buffers), or the feedback or selection buffer (`feedback.rs`).
    /// `None` after an error.
    pub fn get_pointerv(&mut self, pname: GLenum) -> Option<usize> {
        const CALL: &str = "glGetPointerv";
        if self.reject_in_begin_end(CALL) {
            return None;
        }
        let a = &self.state.arrays;
        let r = match pname {
            gl::VERTEX_ARRAY_POINTER => Ok(a.vertex.pointer),
            gl::NORMAL_ARRAY_POINTER => Ok(a.normal.pointer),
            gl::COLOR_ARRAY_POINTER => Ok(a.color.pointer),
            gl::SECONDARY_COLOR_ARRAY_POINTER => Ok(a.secondary_color.pointer),
            gl::INDEX_ARRAY_POINTER => Ok(a.index.pointer),
            gl::FOG_COORD_ARRAY_POINTER => Ok(a.fog_coord.pointer),
            gl::EDGE_FLAG_ARRAY_POINTER => Ok(a.edge_flag.pointer),
            gl::TEXTURE_COORD_ARRAY_POINTER => Ok(a.texcoords[self.state.client_active_texture].pointer),
            p if let Some(ptr) = self.feedback_pointer(p) => Ok(ptr),
            other => Err(GlError::invalid_enum(CALL, "pname", other)),
        };
        self.record(r.map(Some))
    }

    /// Whether a client-state array capability is enabled (`glIsEnabled`), `None` for
    /// other names.
    pub(crate) fn client_capability(&self, cap: GLenum) -> Option<bool> {
        client_array(cap, self.state.client_active_texture).map(|k| self.state.arrays.get(k).enabled)
    }

    /// The array queries of tables 6.6–6.8 (`glGet*`), `None` for other names.
    pub(crate) fn query_arrays(&self, pname: GLenum) -> Option<StateValue> {
        let s = &self.state;
        let a = &s.arrays;
        let t = &a.texcoords[s.client_active_texture];
        let int = |v: i32| StateValue::integer(v as i64);
        let ty = |p: &ArrayPointer| StateValue::enumerant(type_enum(p.ty));
        let name = |p: &ArrayPointer| StateValue::integer(p.buffer_name() as i64);
        Some(match pname {
            p if let Some(on) = self.client_capability(p) => StateValue::boolean(on),
            gl::VERTEX_ARRAY_SIZE => int(a.vertex.size as i32),
            gl::VERTEX_ARRAY_TYPE => ty(&a.vertex),
            gl::VERTEX_ARRAY_STRIDE => int(a.vertex.stride),
            gl::VERTEX_ARRAY_BUFFER_BINDING => name(&a.vertex),
            gl::NORMAL_ARRAY_TYPE => ty(&a.normal),
            gl::NORMAL_ARRAY_STRIDE => int(a.normal.stride),
            gl::NORMAL_ARRAY_BUFFER_BINDING => name(&a.normal),
            gl::COLOR_ARRAY_SIZE => int(a.color.size as i32),
            gl::COLOR_ARRAY_TYPE => ty(&a.color),
            gl::COLOR_ARRAY_STRIDE => int(a.color.stride),
            gl::COLOR_ARRAY_BUFFER_BINDING => name(&a.color),
            gl::SECONDARY_COLOR_ARRAY_SIZE => int(a.secondary_color.size as i32),
            gl::SECONDARY_COLOR_ARRAY_TYPE => ty(&a.secondary_color),
            gl::SECONDARY_COLOR_ARRAY_STRIDE => int(a.secondary_color.stride),
            gl::SECONDARY_COLOR_ARRAY_BUFFER_BINDING => name(&a.secondary_color),
            gl::INDEX_ARRAY_TYPE => ty(&a.index),
            gl::INDEX_ARRAY_STRIDE => int(a.index.stride),
            gl::INDEX_ARRAY_BUFFER_BINDING => name(&a.index),
            gl::FOG_COORD_ARRAY_TYPE => ty(&a.fog_coord),
            gl::FOG_COORD_ARRAY_STRIDE => int(a.fog_coord.stride),
            gl::FOG_COORD_ARRAY_BUFFER_BINDING => name(&a.fog_coord),
            gl::EDGE_FLAG_ARRAY_STRIDE => int(a.edge_flag.stride),
            gl::EDGE_FLAG_ARRAY_BUFFER_BINDING => name(&a.edge_flag),
            gl::TEXTURE_COORD_ARRAY_SIZE => int(t.size as i32),
            gl::TEXTURE_COORD_ARRAY_TYPE => ty(t),
            gl::TEXTURE_COORD_ARRAY_STRIDE => int(t.stride),
            gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING => name(t),
            gl::CLIENT_ACTIVE_TEXTURE => {
                StateValue::enumerant(gl::TEXTURE0 + s.client_active_texture as GLenum)
            }
            gl::MAX_VERTEX_ATTRIBS => int(MAX_VERTEX_ATTRIBS as i32),
            gl::MAX_TEXTURE_COORDS => int(MAX_TEXTURE_UNITS as i32),
            // Recommendations, not limits: minigl draws any count (§2.8).
            gl::MAX_ELEMENTS_VERTICES | gl::MAX_ELEMENTS_INDICES => int(i32::MAX),
            gl::VERTEX_ARRAY_BINDING => int(s.vertex_array_objects.bound as i32),
            _ => return None,
        })
    }

    /// `glGetVertexAttrib{f,i,d}v` (GL 2.1 §6.1.15) as a [`StateValue`]: the array
    /// state of table 6.8 and `GL_CURRENT_VERTEX_ATTRIB`, which attribute 0 does not
    /// have (`GL_INVALID_OPERATION`: it is the vertex position).
    pub fn get_vertex_attrib(
        &mut self,
        call: &'static str,
        index: GLuint,
        pname: GLenum,
    ) -> Option<StateValue> {
        if self.reject_in_begin_end(call) {
            return None;
        }
        let r = (|| {
            let i = checked_attrib_index(call, index)?;
            let p = &self.state.arrays.generic[i];
            Ok(Some(match pname {
                gl::VERTEX_ATTRIB_ARRAY_ENABLED => StateValue::boolean(p.enabled),
                gl::VERTEX_ATTRIB_ARRAY_SIZE => StateValue::integer(p.size as i64),
                gl::VERTEX_ATTRIB_ARRAY_STRIDE => StateValue::integer(p.stride as i64),
                gl::VERTEX_ATTRIB_ARRAY_TYPE => StateValue::enumerant(type_enum(p.ty)),
                gl::VERTEX_ATTRIB_ARRAY_NORMALIZED => StateValue::boolean(p.normalized),
                gl::VERTEX_ATTRIB_ARRAY_BUFFER_BINDING => StateValue::integer(p.buffer_name() as i64),
                gl::CURRENT_VERTEX_ATTRIB if i == 0 => {
                    return Err(GlError::invalid_operation(call, "attribute 0 has no current value"));
                }
                gl::CURRENT_VERTEX_ATTRIB => {
                    StateValue::floats(&self.state.current.generic[i].map(f64::from))
                }
                other => return Err(GlError::invalid_enum(call, "pname", other)),
            }))
        })();
        self.record(r)
    }

    pub fn get_vertex_attribfv(&mut self, index: GLuint, pname: GLenum, params: &mut [GLfloat]) {
        if let Some(v) = self.get_vertex_attrib("glGetVertexAttribfv", index, pname) {
            v.write_floats(params)
        }
    }

    pub fn get_vertex_attribiv(&mut self, index: GLuint, pname: GLenum, params: &mut [GLint]) {
        if let Some(v) = self.get_vertex_attrib("glGetVertexAttribiv", index, pname) {
            v.write_integers(params)
        }
    }

    pub fn get_vertex_attribdv(&mut self, index: GLuint, pname: GLenum, params: &mut [GLdouble]) {
        if let Some(v) = self.get_vertex_attrib("glGetVertexAttribdv", index, pname) {
            v.write_doubles(params)
        }
    }

    /// `glGetVertexAttribPointerv`: `GL_VERTEX_ATTRIB_ARRAY_POINTER`.
    pub fn get_vertex_attrib_pointerv(&mut self, index: GLuint, pname: GLenum) -> Option<usize> {
        const CALL: &str = "glGetVertexAttribPointerv";
        if self.reject_in_begin_end(CALL) {
            return None;
        }
        let r = (|| {
            let i = checked_attrib_index(CALL, index)?;
            if pname != gl::VERTEX_ATTRIB_ARRAY_POINTER {
                return Err(GlError::invalid_enum(CALL, "pname", pname));
            }
            Ok(Some(self.state.arrays.generic[i].pointer))
        })();
        self.record(r)
    }

    /// `glVertexAttrib4f` (GL 2.1 §2.7); the other forms convert to it. Attribute 0 is
    /// the vertex: `glVertex4f`. The others set the current generic attribute (read by
    /// vertex programs, which arrive later).
    pub fn vertex_attrib4f(&mut self, index: GLuint, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::VertexAttrib(index, [x, y, z, w]));
        }
        const CALL: &str = "glVertexAttrib";
        match checked_attrib_index(CALL, index) {
            Ok(0) => self.vertex4f(x, y, z, w),
            Ok(i) => self.state.current.generic[i] = [x, y, z, w],
            Err(e) => self.errors.record(e),
        }
    }

    /// `glGenVertexArrays`: names reserved, objects made by the first bind.
    pub fn gen_vertex_arrays(&mut self, n: GLsizei, arrays: &mut [GLuint]) {
        const CALL: &str = "glGenVertexArrays";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            if n < 0 {
                return Err(GlError::invalid_value(CALL, format!("n = {n} is negative")));
            }
            let n = n as usize;
            if arrays.len() < n {
                return Err(GlError::invalid_value(CALL, format!("the array holds {} names", arrays.len())));
            }
            let objects = &mut self.state.vertex_array_objects.objects;
            let mut next = 1u32;
            for out in &mut arrays[..n] {
                while objects.contains_key(&next) {
                    next = next
                        .checked_add(1)
                        .ok_or_else(|| GlError::out_of_memory(CALL, "no vertex array names left"))?;
                }
                objects.insert(next, VaoSlot::Reserved);
                *out = next;
            }
            Ok(())
        })();
        self.record(r)
    }

    /// `glBindVertexArray`: 0 is the default object; a name `glGenVertexArrays` did
    /// not return (or deleted) is `GL_INVALID_OPERATION`.
    pub fn bind_vertex_array(&mut self, array: GLuint) {
        const CALL: &str = "glBindVertexArray";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if array != 0 && !self.state.vertex_array_objects.objects.contains_key(&array) {
            return self
                .errors
                .record(GlError::invalid_operation(CALL, format!("{array} is not a vertex array name")));
        }
        self.switch_vertex_array(array);
    }

    /// Makes `array` (0, or a name in the table) the bound object: the bound arrays go
    /// back to their object and the new object's come out.
    pub(crate) fn switch_vertex_array(&mut self, array: GLuint) {
        let vaos = &mut self.state.vertex_array_objects;
        if vaos.bound == array {
            return;
        }
        let incoming = if array == 0 {
            vaos.default.take().unwrap_or_default()
        } else {
            match vaos.objects.insert(array, VaoSlot::Bound) {
                Some(VaoSlot::Unbound(arrays)) => arrays,
                _ => Box::default(),
            }
        };
        let outgoing = Box::new(std::mem::replace(&mut self.state.arrays, *incoming));
        let old = std::mem::replace(&mut vaos.bound, array);
        if old == 0 {
            vaos.default = Some(outgoing);
        } else if let Some(slot) = vaos.objects.get_mut(&old) {
            *slot = VaoSlot::Unbound(outgoing);
        }
    }

    /// `glDeleteVertexArrays`: 0 and unused names are ignored; deleting the bound
    /// object binds 0 (GL 3.0 §2.10).
    pub fn delete_vertex_arrays(&mut self, n: GLsizei, arrays: &[GLuint]) {
        const CALL: &str = "glDeleteVertexArrays";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if n < 0 {
            return self.errors.record(GlError::invalid_value(CALL, format!("n = {n} is negative")));
        }
        if arrays.len() < n as usize {
            return self.errors.record(GlError::invalid_value(CALL, "the array holds fewer than n names"));
        }
        for &name in &arrays[..n as usize] {
            if name == 0 {
                continue;
            }
            if name == self.state.vertex_array_objects.bound {
                self.switch_vertex_array(0);
            }
            self.state.vertex_array_objects.objects.remove(&name);
        }
    }

    /// `glIsVertexArray`: true for a name bound at least once and not deleted.
    pub fn is_vertex_array(&mut self, array: GLuint) -> GLboolean {
        if self.reject_in_begin_end("glIsVertexArray") {
            return gl::FALSE;
        }
        let slot = self.state.vertex_array_objects.objects.get(&array);
        matches!(slot, Some(VaoSlot::Bound | VaoSlot::Unbound(_))) as GLboolean
    }

    /// The state `glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)` saves besides the
    /// array buffer binding: the bound object's name and arrays, the client active unit.
    pub(crate) fn saved_vertex_arrays(&self) -> SavedArrays {
        let s = &self.state;
        (s.vertex_array_objects.bound, Box::new(s.arrays.clone()), s.client_active_texture)
    }

    /// Restores what [`saved_vertex_arrays`](Self::saved_vertex_arrays) saved: the
    /// object binding if that object still exists (else the arrays go to the bound one).
    pub(crate) fn restore_vertex_arrays(&mut self, (vao, arrays, unit): SavedArrays) {
        if vao == 0 || self.state.vertex_array_objects.objects.contains_key(&vao) {
            self.switch_vertex_array(vao);
        }
        self.state.arrays = *arrays;
        self.state.client_active_texture = unit;
    }
}
