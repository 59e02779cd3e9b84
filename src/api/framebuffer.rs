//! Whole-framebuffer commands: the clear values and `glClear` (GL 2.1 §4.2.3), the write
//! masks (§4.2.2), `glDrawBuffer` / `glReadBuffer` (§4.2.1, §4.3.2), the viewport and
//! depth range (§2.11.1), the scissor box (§4.1.2), and the flush points `glFlush` /
//! `glFinish` (§5.5) and buffer swap.

use super::Gl;
use crate::enums as gl;
use crate::error::{GlError, GlResult, non_negative_size};
use crate::objects::list::Command;
use crate::pipeline::accum::to_snorm16;
use crate::pipeline::clear::{self, ClearOp, ColorClear, PixelRect, StencilClear};
use crate::pipeline::fragment::to_unorm8;
use crate::pipeline::framebuffer::{ColorBufferId, MAX_DIMENSION};
use crate::state::{Cap, ColorTarget};
use crate::types::*;

impl Gl {
    pub fn clear_color(&mut self, red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
        if self.lists.recording {
            return self.compile(Command::ClearColor([red, green, blue, alpha]));
        }
        if self.reject_in_begin_end("glClearColor") {
            return Default::default();
        }
        // GL 2.1 §4.2.3: clamped to [0, 1] when specified.
        self.state.color.clear_color = [red, green, blue, alpha].map(|c| c.clamp(0.0, 1.0));
    }

    pub fn clear_depth(&mut self, depth: GLclampd) {
        if self.lists.recording {
            return self.compile(Command::ClearDepth(depth));
        }
        if self.reject_in_begin_end("glClearDepth") {
            return Default::default();
        }
        self.state.depth.clear_depth = depth.clamp(0.0, 1.0);
    }

    pub fn clear_stencil(&mut self, s: GLint) {
        if self.lists.recording {
            return self.compile(Command::ClearStencil(s));
        }
        if self.reject_in_begin_end("glClearStencil") {
            return Default::default();
        }
        self.state.stencil.clear_stencil = s;
    }

    pub fn color_mask(&mut self, red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
        if self.lists.recording {
            return self.compile(Command::ColorMask([red, green, blue, alpha]));
        }
        if self.reject_in_begin_end("glColorMask") {
            return Default::default();
        }
        self.state.color.color_mask = [red, green, blue, alpha].map(|b| b != 0);
    }

    pub fn depth_mask(&mut self, flag: GLboolean) {
        if self.lists.recording {
            return self.compile(Command::DepthMask(flag));
        }
        if self.reject_in_begin_end("glDepthMask") {
            return Default::default();
        }
        self.state.depth.depth_mask = flag != 0;
    }

    pub fn stencil_mask(&mut self, mask: GLuint) {
        if self.lists.recording {
            return self.compile(Command::StencilMask(mask));
        }
        if self.reject_in_begin_end("glStencilMask") {
            return Default::default();
        }
        self.state.stencil.writemask = [mask; 2];
    }

    /// GL 2.0 §4.2.2: the stencil write mask of front faces, back faces, or both.
    pub fn stencil_mask_separate(&mut self, face: GLenum, mask: GLuint) {
        if self.lists.recording {
            return self.compile(Command::StencilMaskSeparate(face, mask));
        }
        if self.reject_in_begin_end("glStencilMaskSeparate") {
            return Default::default();
        }
        let faces = match face {
            gl::FRONT => 0..1,
            gl::BACK => 1..2,
            gl::FRONT_AND_BACK => 0..2,
            other => {
                return self.errors.record(GlError::invalid_enum("glStencilMaskSeparate", "face", other));
            }
        };
        self.state.stencil.writemask[faces].fill(mask);
    }

    pub fn viewport(&mut self, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
        if self.lists.recording {
            return self.compile(Command::Viewport([x, y, width, height]));
        }
        if self.reject_in_begin_end("glViewport") {
            return Default::default();
        }
        if let Err(e) = non_negative_size("glViewport", width, height) {
            return self.errors.record(e);
        }
        // GL 2.1 §2.11.1: the size is silently clamped to GL_MAX_VIEWPORT_DIMS.
        let v = &mut self.state.viewport;
        v.x = x;
        v.y = y;
        v.width = width.min(MAX_DIMENSION as i32);
        v.height = height.min(MAX_DIMENSION as i32);
    }

    pub fn depth_range(&mut self, near: GLclampd, far: GLclampd) {
        if self.lists.recording {
            return self.compile(Command::DepthRange(near, far));
        }
        if self.reject_in_begin_end("glDepthRange") {
            return Default::default();
        }
        // Clamped to [0, 1] (§2.11.1); a NaN, which `clamp` passes through, becomes 0.
        let clamp = |d: f64| if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
        self.state.viewport.near = clamp(near);
        self.state.viewport.far = clamp(far);
    }

    pub fn scissor(&mut self, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
        if self.lists.recording {
            return self.compile(Command::Scissor([x, y, width, height]));
        }
        if self.reject_in_begin_end("glScissor") {
            return Default::default();
        }
        if let Err(e) = non_negative_size("glScissor", width, height) {
            return self.errors.record(e);
        }
        self.state.scissor = crate::state::ScissorState { x, y, width, height };
    }

    /// Decodes a colour buffer enum and checks the framebuffer has it (GL 2.1 §4.2.1:
    /// a buffer that does not exist is `GL_INVALID_OPERATION`). The target keeps the name
    /// given, which the queries return.
    fn decode_color_target(&self, call: &'static str, mode: GLenum, for_read: bool) -> GlResult<ColorTarget> {
        let double = self.fb.config().double_buffered;
        let target = match mode {
            gl::NONE => ColorTarget::None,
            gl::FRONT => ColorTarget::Front,
            gl::FRONT_LEFT => ColorTarget::FrontLeft,
            gl::BACK => ColorTarget::Back,
            gl::BACK_LEFT => ColorTarget::BackLeft,
            // Mono framebuffers: LEFT names the front left (and back left) buffer.
            gl::LEFT => ColorTarget::Left,
            // GL 2.1 §4.3.2: ReadBuffer does not take FRONT_AND_BACK.
            gl::FRONT_AND_BACK if !for_read => ColorTarget::FrontAndBack,
            gl::RIGHT | gl::FRONT_RIGHT | gl::BACK_RIGHT => {
                return Err(GlError::invalid_operation(
                    call,
                    "minigl framebuffers have no right (stereo) buffers",
                ));
            }
            m if (gl::AUX0..gl::AUX0 + 4).contains(&m) => {
                return Err(GlError::invalid_operation(
                    call,
                    "minigl framebuffers have no auxiliary buffers",
                ));
            }
            other => return Err(GlError::invalid_enum(call, "mode", other)),
        };
        if matches!(target, ColorTarget::Back | ColorTarget::BackLeft) && !double {
            return Err(GlError::invalid_operation(
                call,
                "the framebuffer is single buffered: no back buffer",
            ));
        }
        Ok(target)
    }

    pub fn draw_buffer(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::DrawBuffer(mode));
        }
        if self.reject_in_begin_end("glDrawBuffer") {
            return Default::default();
        }
        let r =
            self.decode_color_target("glDrawBuffer", mode, false).map(|t| self.state.color.draw_buffer = t);
        self.record(r)
    }

    pub fn read_buffer(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::ReadBuffer(mode));
        }
        if self.reject_in_begin_end("glReadBuffer") {
            return Default::default();
        }
        let r = self
            .decode_color_target("glReadBuffer", mode, true)
            .map(|t| self.state.pixel_mode.read_buffer = t);
        self.record(r)
    }

    /// The colour buffers drawing writes, `(front, back)`: LEFT and FRONT_AND_BACK name
    /// the back buffer too when there is one.
    pub(crate) fn draw_targets(&self) -> (bool, bool) {
        let double = self.fb.config().double_buffered;
        match self.state.color.draw_buffer {
            ColorTarget::None => (false, false),
            ColorTarget::Front | ColorTarget::FrontLeft => (true, false),
            ColorTarget::Back | ColorTarget::BackLeft => (false, true),
            ColorTarget::Left | ColorTarget::FrontAndBack => (true, double),
        }
    }

    /// The colour buffer reads come from, if any (GL 2.1 §4.3.2: FRONT and LEFT name the
    /// front left buffer).
    pub(crate) fn read_target(&self) -> Option<ColorBufferId> {
        match self.state.pixel_mode.read_buffer {
            ColorTarget::None => None,
            ColorTarget::Front | ColorTarget::FrontLeft | ColorTarget::Left | ColorTarget::FrontAndBack => {
                Some(ColorBufferId::Front)
            }
            ColorTarget::Back | ColorTarget::BackLeft => Some(ColorBufferId::Back),
        }
    }

    /// The window rectangle that per-fragment work may touch: the scissor box clipped to
    /// the framebuffer when `GL_SCISSOR_TEST` is on, else the whole framebuffer.
    pub(crate) fn scissored_rect(&self) -> PixelRect {
        let (w, h) = (self.fb.width() as i64, self.fb.height() as i64);
        if !self.state.enables.get(Cap::ScissorTest) {
            return PixelRect { x0: 0, y0: 0, x1: w as usize, y1: h as usize };
        }
        let s = &self.state.scissor;
        let clamp = |v: i64, max: i64| v.clamp(0, max) as usize;
        let (x0, y0) = (s.x as i64, s.y as i64);
        PixelRect {
            x0: clamp(x0, w),
            y0: clamp(y0, h),
            x1: clamp(x0 + s.width as i64, w),
            y1: clamp(y0 + s.height as i64, h),
        }
    }

    pub fn clear(&mut self, mask: GLbitfield) {
        if self.lists.recording {
            return self.compile(Command::Clear(mask));
        }
        if self.reject_in_begin_end("glClear") {
            return Default::default();
        }
        let known =
            gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            let e = GlError::invalid_value(
                "glClear",
                format!("mask 0x{mask:X} has bits other than the buffer bits"),
            );
            return self.errors.record(e);
        }
        // §5.2–§5.3: nothing is drawn in selection and feedback modes.
        if !self.renders() {
            return;
        }
        let (front, back) = self.draw_targets();
        let color = (mask & gl::COLOR_BUFFER_BIT != 0 && (front || back)).then(|| ColorClear {
            value: self.state.color.clear_color.map(to_unorm8),
            mask: self.state.color.color_mask,
            front,
            back,
        });
        let depth =
            match (&self.fb.depth_stencil, mask & gl::DEPTH_BUFFER_BIT != 0 && self.state.depth.depth_mask) {
                (Some(d), true) if d.has_depth() => Some(d.quantize(self.state.depth.clear_depth)),
                _ => None,
            };
        // GL 2.1 §4.2.3: the clear value is masked to the buffer's bits; the front write
        // mask applies (§4.2.2: clears use the front-face mask).
        let stencil = (mask & gl::STENCIL_BUFFER_BIT != 0).then(|| StencilClear {
            value: self.state.stencil.clear_stencil as u8,
            writemask: self.state.stencil.writemask[0] as u8,
        });
        let accum = (mask & gl::ACCUM_BUFFER_BIT != 0).then(|| self.state.accum.clear_value.map(to_snorm16));
        let op = ClearOp { rect: self.scissored_rect(), color, depth, stencil, accum };
        self.finish_rendering();
        clear::clear(&mut self.fb, &op);
    }

    pub fn flush(&mut self) {
        if self.reject_in_begin_end("glFlush") {
            return Default::default();
        }
        self.flush_rendering();
    }

    pub fn finish(&mut self) {
        if self.reject_in_begin_end("glFinish") {
            return Default::default();
        }
        self.flush_rendering();
    }

    /// Presents the back buffer (a flush point first). No effect when single buffered.
    pub fn swap_buffers(&mut self) {
        self.flush_rendering();
        self.fb.swap();
    }
}
