//! The accumulation buffer commands (GL 2.1 §4.2.3–4.2.4): `glClearAccum` and `glAccum`.

use super::Gl;
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::Command;
use crate::pipeline::accum::{self, AccumOp, AccumTargets};
use crate::types::*;

impl Gl {
    pub fn clear_accum(&mut self, red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::ClearAccum([red, green, blue, alpha]));
        }
        if self.reject_in_begin_end("glClearAccum") {
            return;
        }
        self.state.accum.clear_value = [red, green, blue, alpha].map(|c| c.clamp(-1.0, 1.0));
    }

    /// `glAccum`: the operation applies to the pixels of the scissor box (or the whole
    /// window); `GL_INVALID_OPERATION` without an accumulation buffer.
    pub fn accum(&mut self, op: GLenum, value: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Accum(op, value));
        }
        if self.reject_in_begin_end("glAccum") {
            return;
        }
        let op = match op {
            gl::ACCUM => AccumOp::Accum(value),
            gl::LOAD => AccumOp::Load(value),
            gl::RETURN => AccumOp::Return(value),
            gl::MULT => AccumOp::Mult(value),
            gl::ADD => AccumOp::Add(value),
            other => return self.errors.record(GlError::invalid_enum("glAccum", "op", other)),
        };
        if self.fb.accum.is_none() {
            let e = GlError::invalid_operation("glAccum", "the framebuffer has no accumulation buffer");
            return self.errors.record(e);
        }
        if !self.renders() {
            return;
        }
        self.flush_rendering();
        let (front, back) = self.draw_targets();
        let targets =
            AccumTargets { read: self.read_target(), front, back, color_mask: self.state.color.color_mask };
        let rect = self.scissored_rect();
        accum::apply(&mut self.fb, op, rect, targets);
    }
}
