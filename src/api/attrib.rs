//! `glPushAttrib` / `glPopAttrib` and `glPushClientAttrib` / `glPopClientAttrib`
//! (GL 2.1 §6.1.14): save the attribute groups a mask names, restore them on pop.
//! Groups whose state has not arrived yet save and restore their enables only.

use super::Gl;
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::Command;
use crate::state::attrib::{
    self, MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH, SavedAttrib, SavedClientAttrib,
};
use crate::types::GLbitfield;

impl Gl {
    pub fn push_attrib(&mut self, mask: GLbitfield) {
        if self.lists.recording {
            return self.compile(Command::PushAttrib(mask));
        }
        if self.reject_in_begin_end("glPushAttrib") {
            return Default::default();
        }
        if self.state.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            let e = GlError::stack_overflow(
                "glPushAttrib",
                format!("the stack holds {MAX_ATTRIB_STACK_DEPTH} entries"),
            );
            return self.errors.record(e);
        }
        let s = &self.state;
        let has = |bit: GLbitfield| mask & bit != 0;
        let saved = SavedAttrib {
            mask,
            accum: has(gl::ACCUM_BUFFER_BIT).then(|| s.accum.clone()),
            enables: s.enables,
            color: has(gl::COLOR_BUFFER_BIT).then(|| s.color.clone()),
            depth: has(gl::DEPTH_BUFFER_BIT).then(|| s.depth.clone()),
            stencil: has(gl::STENCIL_BUFFER_BIT).then(|| s.stencil.clone()),
            viewport: has(gl::VIEWPORT_BIT).then(|| s.viewport.clone()),
            scissor: has(gl::SCISSOR_BIT).then(|| s.scissor.clone()),
            hints: has(gl::HINT_BIT).then(|| s.hints.clone()),
            pixel_mode: has(gl::PIXEL_MODE_BIT).then(|| s.pixel_mode.clone()),
            current: has(gl::CURRENT_BIT).then(|| s.current.clone()),
            transform: has(gl::TRANSFORM_BIT).then(|| s.transform.clone()),
            lighting: has(gl::LIGHTING_BIT).then(|| s.lighting.clone()),
            fog: has(gl::FOG_BIT).then_some(s.fog),
            line: has(gl::LINE_BIT).then_some(s.line),
            point: has(gl::POINT_BIT).then_some(s.point),
            polygon: has(gl::POLYGON_BIT).then_some(s.polygon),
            polygon_stipple: has(gl::POLYGON_STIPPLE_BIT).then_some(s.polygon_stipple),
            eval_grids: has(gl::EVAL_BIT).then_some(s.eval.grids),
            textures: has(gl::TEXTURE_BIT).then(|| self.saved_textures()),
            list_base: has(gl::LIST_BIT).then_some(s.list_base),
        };
        self.state.attrib_stack.push(saved);
    }

    pub fn pop_attrib(&mut self) {
        if self.lists.recording {
            return self.compile(Command::PopAttrib);
        }
        if self.reject_in_begin_end("glPopAttrib") {
            return Default::default();
        }
        let Some(saved) = self.state.attrib_stack.pop() else {
            return self
                .errors
                .record(GlError::stack_underflow("glPopAttrib", "the attribute stack is empty"));
        };
        let s = &mut self.state;
        s.enables.restore_masked(&saved.enables, attrib::enables_of_group(saved.mask));
        if attrib::group_restores_unit_enables(saved.mask) {
            s.enables.units = saved.enables.units;
        }
        if let Some(v) = saved.accum {
            s.accum = v;
        }
        if let Some(v) = saved.color {
            s.color = v;
        }
        if let Some(v) = saved.depth {
            s.depth = v;
        }
        if let Some(v) = saved.stencil {
            s.stencil = v;
        }
        if let Some(v) = saved.viewport {
            s.viewport = v;
        }
        if let Some(v) = saved.scissor {
            s.scissor = v;
        }
        if let Some(v) = saved.hints {
            s.hints = v;
        }
        if let Some(v) = saved.pixel_mode {
            s.pixel_mode = v;
        }
        if let Some(v) = saved.current {
            s.current = v;
        }
        if let Some(v) = saved.transform {
            s.transform = v;
        }
        if let Some(v) = saved.lighting {
            s.lighting = v;
        }
        if let Some(v) = saved.fog {
            s.fog = v;
        }
        if let Some(v) = saved.line {
            s.line = v;
        }
        if let Some(v) = saved.point {
            s.point = v;
        }
        if let Some(v) = saved.polygon {
            s.polygon = v;
        }
        if let Some(v) = saved.polygon_stipple {
            s.polygon_stipple = v;
        }
        if let Some(v) = saved.list_base {
            s.list_base = v;
        }
        if let Some(v) = saved.textures {
            self.restore_textures(v);
        }
        let s = &mut self.state;
        if let Some(v) = saved.eval_grids {
            s.eval.grids = v;
        }
    }

    pub fn push_client_attrib(&mut self, mask: GLbitfield) {
        if self.reject_in_begin_end("glPushClientAttrib") {
            return Default::default();
        }
        if self.state.client_attrib_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            let e = GlError::stack_overflow(
                "glPushClientAttrib",
                format!("the client stack holds {MAX_CLIENT_ATTRIB_STACK_DEPTH} entries"),
            );
            return self.errors.record(e);
        }
        let s = &self.state;
        let b = &s.buffers;
        let saved = SavedClientAttrib {
            mask,
            pixel_store: (mask & gl::CLIENT_PIXEL_STORE_BIT != 0)
                .then(|| (s.pixel_store, b.pixel_pack.clone(), b.pixel_unpack.clone())),
            vertex_array: (mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0)
                .then(|| (b.array.clone(), self.saved_vertex_arrays())),
        };
        self.state.client_attrib_stack.push(saved);
    }

    pub fn pop_client_attrib(&mut self) {
        if self.reject_in_begin_end("glPopClientAttrib") {
            return Default::default();
        }
        let Some(saved) = self.state.client_attrib_stack.pop() else {
            let e = GlError::stack_underflow("glPopClientAttrib", "the client attribute stack is empty");
            return self.errors.record(e);
        };
        let s = &mut self.state;
        if let Some((modes, pack, unpack)) = saved.pixel_store {
            s.pixel_store = modes;
            s.buffers.pixel_pack = pack;
            s.buffers.pixel_unpack = unpack;
        }
        if let Some((array, arrays)) = saved.vertex_array {
            s.buffers.array = array;
            self.restore_vertex_arrays(arrays);
        }
    }
}
