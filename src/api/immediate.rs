//! Immediate mode (GL 2.1 §2.6–2.7): `glBegin` / `glEnd` and the current vertex
//! attributes, `glRect` (§2.10), `glShadeModel` (§2.14.7).
//!
//! Between `glBegin` and `glEnd` each `glVertex` appends to the context's vertex batch
//! (`VertexBatch`, one array per attribute, kept across batches so steady-state drawing
//! does not allocate): its position, and the current value of each attribute that
//! changed since `glBegin`. An attribute command inside tells the batch first, so an
//! attribute nothing changes stays one value for the whole batch; `glEnd` hands the
//! batch to the draw.
//! Only the commands §2.6.3 lists are legal inside; every other command checks
//! `Gl::reject_in_begin_end` first and is `GL_INVALID_OPERATION` there.

use super::Gl;
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::Command;
use crate::pipeline::assembly::PrimitiveMode;
use crate::pipeline::vertex::AttributeValue;
use crate::state::ShadeModel;
use crate::state::enable::MAX_TEXTURE_UNITS;
use crate::types::*;
use glam::Vec4;
use std::collections::TryReserveError;

impl TryFrom<GLenum> for PrimitiveMode {
    type Error = GLenum;
    fn try_from(mode: GLenum) -> Result<Self, GLenum> {
        use PrimitiveMode::*;
        Ok(match mode {
            gl::POINTS => Points,
            gl::LINES => Lines,
            gl::LINE_STRIP => LineStrip,
            gl::LINE_LOOP => LineLoop,
            gl::TRIANGLES => Triangles,
            gl::TRIANGLE_STRIP => TriangleStrip,
            gl::TRIANGLE_FAN => TriangleFan,
            gl::QUADS => Quads,
            gl::QUAD_STRIP => QuadStrip,
            gl::POLYGON => Polygon,
            other => return Err(other),
        })
    }
}

/// GL 2.1 table 2.9: an unsigned integer component c of b bits → c / (2^b − 1).
pub fn unsigned_to_float(c: u32, max: u32) -> f32 {
    (c as f64 / max as f64) as f32
}

/// GL 2.1 table 2.9: a signed integer component c of b bits → (2c + 1) / (2^b − 1).
pub fn signed_to_float(c: i32, bits: u32) -> f32 {
    ((2.0 * c as f64 + 1.0) / ((1u64 << bits) - 1) as f64) as f32
}

impl Gl {
    /// Whether the context is between `glBegin` and `glEnd`.
    pub fn in_begin_end(&self) -> bool {
        self.begin_mode.is_some()
    }

    /// Records `GL_INVALID_OPERATION` for `call` and returns true when inside
    /// `glBegin`/`glEnd` (§2.6.3): the guard of every command not legal there.
    pub(crate) fn reject_in_begin_end(&mut self, call: &'static str) -> bool {
        if self.begin_mode.is_some() {
            self.errors.record(GlError::invalid_operation(call, "not allowed between glBegin and glEnd"));
            return true;
        }
        false
    }

    pub fn begin(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::Begin(mode));
        }
        if self.reject_in_begin_end("glBegin") {
            return;
        }
        match PrimitiveMode::try_from(mode) {
            Ok(mode) => {
                self.immediate_vertices.start(&self.state.current);
                self.immediate_materials.clear();
                self.material_changed = false;
                self.begin_mode = Some(mode);
            }
            Err(m) => self.errors.record(GlError::invalid_enum("glBegin", "mode", m)),
        }
    }

    pub fn end(&mut self) {
        if self.lists.recording {
            return self.compile(Command::End);
        }
        let Some(mode) = self.begin_mode.take() else {
            return self.errors.record(GlError::invalid_operation("glEnd", "no glBegin before it"));
        };
        self.draw_immediate(mode);
    }

    /// `glVertex4f`; the other `glVertex` forms convert to it. Outside Begin/End a
    /// vertex has no effect (§2.6.3 leaves it undefined; Mesa ignores it too).
    #[inline]
    pub fn vertex4f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Vertex([x, y, z, w]));
        }
        if self.begin_mode.is_none() {
            return;
        }
        // A new material table entry only for the first vertex or after a glMaterial
        // (what batch_material appends on); otherwise the last vertex's index holds.
        if self.material_changed || self.immediate_materials.is_empty() {
            let material = self.batch_material();
            if self.immediate_vertices.may_change(AttributeValue::Material(material)).is_err() {
                return self
                    .errors
                    .record(GlError::out_of_memory("glVertex", "the vertex batch cannot grow"));
            }
        }
        if self.immediate_vertices.push(Vec4::new(x, y, z, w), &self.state.current).is_err() {
            self.errors.record(GlError::out_of_memory("glVertex", "the vertex batch cannot grow"));
        }
    }

    /// Inside `glBegin`/`glEnd`, tells the batch that the current attribute becomes
    /// `value` (false, with `GL_OUT_OF_MEMORY` recorded, when the batch cannot hold a
    /// value per vertex: the command then changes nothing).
    #[inline]
    fn batch_may_change(&mut self, call: &'static str, value: AttributeValue) -> bool {
        if self.begin_mode.is_none() {
            return true;
        }
        let r: Result<(), TryReserveError> = self.immediate_vertices.may_change(value);
        if r.is_err() {
            self.errors.record(GlError::out_of_memory(call, "the vertex batch cannot grow"));
        }
        r.is_ok()
    }

    pub fn color4f(&mut self, r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Color([r, g, b, a]));
        }
        if !self.batch_may_change("glColor", AttributeValue::Color([r, g, b, a])) {
            return;
        }
        self.state.current.color = [r, g, b, a];
        // GL 2.1 §2.14.3: tracked material parameters follow the current colour.
        self.track_current_color();
    }

    /// `glSecondaryColor3f` (GL 1.4): alpha stays 1... as the spec's current secondary
    /// colour has no settable alpha.
    pub fn secondary_color3f(&mut self, r: GLfloat, g: GLfloat, b: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::SecondaryColor([r, g, b]));
        }
        let color = [r, g, b, 1.0];
        if self.batch_may_change("glSecondaryColor", AttributeValue::SecondaryColor(color)) {
            self.state.current.secondary_color = color;
        }
    }

    #[inline]
    pub fn normal3f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Normal([x, y, z]));
        }
        if self.batch_may_change("glNormal", AttributeValue::Normal([x, y, z])) {
            self.state.current.normal = [x, y, z];
        }
    }

    pub fn tex_coord4f(&mut self, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::TexCoord([s, t, r, q]));
        }
        if self.batch_may_change("glTexCoord", AttributeValue::TexCoord(0, [s, t, r, q])) {
            self.state.current.texcoords[0] = [s, t, r, q];
        }
    }

    /// `glMultiTexCoord4f` (GL 1.3): `target` is `GL_TEXTUREi`, i < the coordinate sets.
    pub fn multi_tex_coord4f(&mut self, target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::MultiTexCoord(target, [s, t, r, q]));
        }
        let unit = target.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return self.errors.record(GlError::invalid_enum("glMultiTexCoord", "target", target));
        }
        if self.batch_may_change("glMultiTexCoord", AttributeValue::TexCoord(unit, [s, t, r, q])) {
            self.state.current.texcoords[unit] = [s, t, r, q];
        }
    }

    pub fn fog_coordf(&mut self, coord: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::FogCoord(coord));
        }
        if self.batch_may_change("glFogCoord", AttributeValue::FogCoord(coord)) {
            self.state.current.fog_coord = coord;
        }
    }

    pub fn edge_flag(&mut self, flag: GLboolean) {
        if self.lists.recording {
            return self.compile(Command::EdgeFlag(flag));
        }
        if self.batch_may_change("glEdgeFlag", AttributeValue::EdgeFlag(flag != 0)) {
            self.state.current.edge_flag = flag != 0;
        }
    }

    /// `glIndexf`: stored (colour index mode is not offered, so it never draws).
    pub fn indexf(&mut self, c: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Index(c));
        }
        self.state.current.index = c;
    }

    /// `glRectf` (§2.10): a `GL_POLYGON` of (x1,y1), (x2,y1), (x2,y2), (x1,y2) at z = 0.
    pub fn rectf(&mut self, x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Rect([x1, y1, x2, y2]));
        }
        if self.reject_in_begin_end("glRect") {
            return;
        }
        self.begin(gl::POLYGON);
        self.vertex4f(x1, y1, 0.0, 1.0);
        self.vertex4f(x2, y1, 0.0, 1.0);
        self.vertex4f(x2, y2, 0.0, 1.0);
        self.vertex4f(x1, y2, 0.0, 1.0);
        self.end();
    }

    pub fn shade_model(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::ShadeModel(mode));
        }
        if self.reject_in_begin_end("glShadeModel") {
            return;
        }
        self.state.lighting.shade_model = match mode {
            gl::FLAT => ShadeModel::Flat,
            gl::SMOOTH => ShadeModel::Smooth,
            gl::MGL_PHONG => ShadeModel::Phong,
            other => return self.errors.record(GlError::invalid_enum("glShadeModel", "mode", other)),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_colours_convert_as_table_2_9() {
        assert_eq!(unsigned_to_float(255, 255), 1.0);
        assert_eq!(unsigned_to_float(0, 65535), 0.0);
        assert_eq!(signed_to_float(127, 8), 1.0);
        assert_eq!(signed_to_float(-128, 8), -1.0);
        assert!((signed_to_float(0, 8) - 1.0 / 255.0).abs() < 1e-7);
    }
}
