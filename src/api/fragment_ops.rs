//! Commands and queries of the per-fragment operations (GL 2.1 §4.1): `glAlphaFunc`
//! (§4.1.4), `glStencilFunc[Separate]` / `glStencilOp[Separate]` (§4.1.5, the separate
//! forms GL 2.0), `glDepthFunc` (§4.1.6), `glBlendFunc[Separate]`,
//! `glBlendEquation[Separate]`, `glBlendColor` (§4.1.8) and `glLogicOp` (§4.1.10); and
//! the draw-time resolution of that state into the pipeline's [`FragmentOps`].
//!
//! Each command decodes its enums into the typed enums of `state::fragment` first (a
//! name outside the command's table is `GL_INVALID_ENUM` and changes nothing), then
//! writes. The state lives in the attribute groups the spec gives it (table 6.21), so
//! `glPushAttrib` needs nothing from this file.

use super::Gl;
use super::StateValue;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::pipeline::fragment::to_unorm8;
use crate::pipeline::fragment_ops::{AlphaTest, Blend, ColorOp, DepthTest, FragmentOps, StencilFaceOps};
use crate::state::Cap;
use crate::state::fragment::{BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilOp, decode_face};
use crate::types::*;

/// Decodes one enum argument of `call`, or `GL_INVALID_ENUM` naming it.
fn decode<T: TryFrom<GLenum>>(call: &'static str, arg: &'static str, value: GLenum) -> GlResult<T> {
    T::try_from(value).map_err(|_| GlError::invalid_enum(call, arg, value))
}

fn decode_faces(call: &'static str, face: GLenum) -> GlResult<std::ops::Range<usize>> {
    decode_face(face).ok_or_else(|| GlError::invalid_enum(call, "face", face))
}

/// A blend factor; `SRC_ALPHA_SATURATE` is a source factor only (GL 2.1 table 4.2).
fn decode_factor(call: &'static str, arg: &'static str, value: GLenum, dst: bool) -> GlResult<BlendFactor> {
    match decode::<BlendFactor>(call, arg, value)? {
        f if dst && !f.valid_as_destination() => Err(GlError::invalid_enum(call, arg, value)),
        f => Ok(f),
    }
}

impl Gl {
    /// GL 2.1 §4.1.4: the alpha test function and reference (clamped to [0, 1]).
    pub fn alpha_func(&mut self, func: GLenum, reference: GLclampf) {
        if self.lists.recording {
            return self.compile(Command::AlphaFunc(func, reference));
        }
        if self.reject_in_begin_end("glAlphaFunc") {
            return Default::default();
        }
        let r = decode::<CompareFunc>("glAlphaFunc", "func", func).map(|func| {
            self.state.color.ops.alpha.func = func;
            self.state.color.ops.alpha.reference = reference.clamp(0.0, 1.0);
        });
        self.record(r)
    }

    /// GL 2.1 §4.1.5: the stencil function of both faces.
    pub fn stencil_func(&mut self, func: GLenum, reference: GLint, mask: GLuint) {
        if self.lists.recording {
            return self.compile(Command::StencilFunc(func, reference, mask));
        }
        if self.reject_in_begin_end("glStencilFunc") {
            return Default::default();
        }
        let r = self.set_stencil_func("glStencilFunc", 0..2, func, reference, mask);
        self.record(r)
    }

    /// GL 2.0 §4.1.5: the stencil function of the front, back or both faces.
    pub fn stencil_func_separate(&mut self, face: GLenum, func: GLenum, reference: GLint, mask: GLuint) {
        if self.lists.recording {
            return self.compile(Command::StencilFuncSeparate(face, func, reference, mask));
        }
        if self.reject_in_begin_end("glStencilFuncSeparate") {
            return Default::default();
        }
        let r = decode_faces("glStencilFuncSeparate", face)
            .and_then(|faces| self.set_stencil_func("glStencilFuncSeparate", faces, func, reference, mask));
        self.record(r)
    }

    fn set_stencil_func(
        &mut self,
        call: &'static str,
        faces: std::ops::Range<usize>,
        func: GLenum,
        reference: GLint,
        mask: GLuint,
    ) -> GlResult {
        let func = decode::<CompareFunc>(call, "func", func)?;
        for f in &mut self.state.stencil.faces[faces] {
            f.func = func;
            f.reference = reference;
            f.value_mask = mask;
        }
        Ok(())
    }

    /// GL 2.1 §4.1.5: the stencil operations of both faces.
    pub fn stencil_op(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) {
        if self.lists.recording {
            return self.compile(Command::StencilOp([fail, zfail, zpass]));
        }
        if self.reject_in_begin_end("glStencilOp") {
            return Default::default();
        }
        let r = self.set_stencil_op("glStencilOp", 0..2, fail, zfail, zpass);
        self.record(r)
    }

    /// GL 2.0 §4.1.5: the stencil operations of the front, back or both faces.
    pub fn stencil_op_separate(&mut self, face: GLenum, fail: GLenum, zfail: GLenum, zpass: GLenum) {
        if self.lists.recording {
            return self.compile(Command::StencilOpSeparate([face, fail, zfail, zpass]));
        }
        if self.reject_in_begin_end("glStencilOpSeparate") {
            return Default::default();
        }
        let r = decode_faces("glStencilOpSeparate", face)
            .and_then(|faces| self.set_stencil_op("glStencilOpSeparate", faces, fail, zfail, zpass));
        self.record(r)
    }

    fn set_stencil_op(
        &mut self,
        call: &'static str,
        faces: std::ops::Range<usize>,
        fail: GLenum,
        zfail: GLenum,
        zpass: GLenum,
    ) -> GlResult {
        let fail = decode::<StencilOp>(call, "sfail", fail)?;
        let zfail = decode::<StencilOp>(call, "dpfail", zfail)?;
        let zpass = decode::<StencilOp>(call, "dppass", zpass)?;
        for f in &mut self.state.stencil.faces[faces] {
            f.fail = fail;
            f.depth_fail = zfail;
            f.depth_pass = zpass;
        }
        Ok(())
    }

    /// GL 2.1 §4.1.6.
    pub fn depth_func(&mut self, func: GLenum) {
        if self.lists.recording {
            return self.compile(Command::DepthFunc(func));
        }
        if self.reject_in_begin_end("glDepthFunc") {
            return Default::default();
        }
        let r = decode::<CompareFunc>("glDepthFunc", "func", func).map(|f| self.state.depth.func = f);
        self.record(r)
    }

    /// GL 2.1 §4.1.8: one pair of factors for colour and alpha.
    pub fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum) {
        if self.lists.recording {
            return self.compile(Command::BlendFunc(sfactor, dfactor));
        }
        if self.reject_in_begin_end("glBlendFunc") {
            return Default::default();
        }
        let r = self.set_blend_func("glBlendFunc", [sfactor, dfactor, sfactor, dfactor]);
        self.record(r)
    }

    /// GL 2.1 §4.1.8 (GL 1.4): separate colour and alpha factors.
    pub fn blend_func_separate(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_alpha: GLenum,
        dst_alpha: GLenum,
    ) {
        if self.lists.recording {
            return self.compile(Command::BlendFuncSeparate([src_rgb, dst_rgb, src_alpha, dst_alpha]));
        }
        if self.reject_in_begin_end("glBlendFuncSeparate") {
            return Default::default();
        }
        let r = self.set_blend_func("glBlendFuncSeparate", [src_rgb, dst_rgb, src_alpha, dst_alpha]);
        self.record(r)
    }

    fn set_blend_func(&mut self, call: &'static str, f: [GLenum; 4]) -> GlResult {
        let src_rgb = decode_factor(call, "srcRGB", f[0], false)?;
        let dst_rgb = decode_factor(call, "dstRGB", f[1], true)?;
        let src_alpha = decode_factor(call, "srcAlpha", f[2], false)?;
        let dst_alpha = decode_factor(call, "dstAlpha", f[3], true)?;
        let b = &mut self.state.color.ops.blend;
        (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha) = (src_rgb, dst_rgb, src_alpha, dst_alpha);
        Ok(())
    }

    /// GL 2.1 §4.1.8: one equation for colour and alpha.
    pub fn blend_equation(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::BlendEquation(mode));
        }
        if self.reject_in_begin_end("glBlendEquation") {
            return Default::default();
        }
        let r = decode::<BlendEquation>("glBlendEquation", "mode", mode).map(|e| {
            let b = &mut self.state.color.ops.blend;
            (b.equation_rgb, b.equation_alpha) = (e, e);
        });
        self.record(r)
    }

    /// GL 2.0 §4.1.8: separate colour and alpha equations.
    pub fn blend_equation_separate(&mut self, mode_rgb: GLenum, mode_alpha: GLenum) {
        if self.lists.recording {
            return self.compile(Command::BlendEquationSeparate(mode_rgb, mode_alpha));
        }
        if self.reject_in_begin_end("glBlendEquationSeparate") {
            return Default::default();
        }
        let r = (|| {
            let rgb = decode::<BlendEquation>("glBlendEquationSeparate", "modeRGB", mode_rgb)?;
            let alpha = decode::<BlendEquation>("glBlendEquationSeparate", "modeAlpha", mode_alpha)?;
            let b = &mut self.state.color.ops.blend;
            (b.equation_rgb, b.equation_alpha) = (rgb, alpha);
            Ok(())
        })();
        self.record(r)
    }

    /// GL 2.1 §4.1.8: the constant colour, each component clamped to [0, 1].
    pub fn blend_color(&mut self, red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
        if self.lists.recording {
            return self.compile(Command::BlendColor([red, green, blue, alpha]));
        }
        if self.reject_in_begin_end("glBlendColor") {
            return Default::default();
        }
        self.state.color.ops.blend.color = [red, green, blue, alpha].map(|c| c.clamp(0.0, 1.0));
    }

    /// GL 2.1 §4.1.10.
    pub fn logic_op(&mut self, opcode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::LogicOp(opcode));
        }
        if self.reject_in_begin_end("glLogicOp") {
            return Default::default();
        }
        let r = decode::<LogicOp>("glLogicOp", "opcode", opcode).map(|op| self.state.color.ops.logic_op = op);
        self.record(r)
    }

    /// The largest stencil value, 2^s − 1 (0 without a stencil buffer).
    fn stencil_max(&self) -> i32 {
        (1i32 << self.fb.config().stencil_bits) - 1
    }

    /// The per-fragment operations of a draw, resolved from the state: a test that is
    /// off or has no buffer is `None`; the references and masks are cut to the 8-bit
    /// buffers; blending that is the identity, and logic op `COPY`, are `Replace`.
    pub(crate) fn fragment_ops(&self) -> FragmentOps {
        let s = &self.state;
        let on = |cap| s.enables.get(cap);
        let color_ops = &s.color.ops;
        let alpha = on(Cap::AlphaTest).then(|| AlphaTest {
            func: color_ops.alpha.func,
            reference: to_unorm8(color_ops.alpha.reference),
        });
        let stencil = (on(Cap::StencilTest) && self.fb.has_stencil()).then(|| {
            [0, 1].map(|i| {
                let f = &s.stencil.faces[i];
                StencilFaceOps {
                    func: f.func,
                    reference: f.reference.clamp(0, u8::MAX as i32) as u8,
                    value_mask: f.value_mask as u8,
                    write_mask: s.stencil.writemask[i] as u8,
                    fail: f.fail,
                    depth_fail: f.depth_fail,
                    depth_pass: f.depth_pass,
                }
            })
        });
        let depth = (on(Cap::DepthTest) && self.fb.has_depth())
            .then_some(DepthTest { func: s.depth.func, write: s.depth.depth_mask });
        // §4.1.10: the logic op, when enabled, replaces blending.
        let b = &color_ops.blend;
        let color = if on(Cap::ColorLogicOp) {
            match color_ops.logic_op {
                LogicOp::Copy => ColorOp::Replace,
                op => ColorOp::Logic(op),
            }
        } else if on(Cap::Blend) {
            let blend = Blend {
                src_rgb: b.src_rgb,
                dst_rgb: b.dst_rgb,
                src_alpha: b.src_alpha,
                dst_alpha: b.dst_alpha,
                equation_rgb: b.equation_rgb,
                equation_alpha: b.equation_alpha,
                constant: b.color.map(|c| to_unorm8(c) as f32 / 255.0),
            };
            if blend.is_identity() { ColorOp::Replace } else { ColorOp::Blend(blend) }
        } else {
            ColorOp::Replace
        };
        FragmentOps { alpha, stencil, depth, color }
    }

    /// The value of `pname` if it names state of this area.
    pub(crate) fn query_fragment_ops(&self, pname: GLenum) -> Option<StateValue> {
        let s = &self.state;
        let ops = &s.color.ops;
        let blend = &ops.blend;
        let [front, back] = &s.stencil.faces;
        let e = |v: GLenum| StateValue::enumerant(v);
        // GL 2.1 table 6.21; the stencil references read clamped to [0, 2^s − 1], as Mesa.
        let stencil_ref = |r: i32| StateValue::integer(r.clamp(0, self.stencil_max()) as i64);
        Some(match pname {
            gl::ALPHA_TEST_FUNC => e(ops.alpha.func.gl_enum()),
            gl::ALPHA_TEST_REF => StateValue::normalized(&[ops.alpha.reference as f64]),
            gl::STENCIL_FUNC => e(front.func.gl_enum()),
            gl::STENCIL_VALUE_MASK => StateValue::integer(front.value_mask as i64),
            gl::STENCIL_REF => stencil_ref(front.reference),
            gl::STENCIL_FAIL => e(front.fail.gl_enum()),
            gl::STENCIL_PASS_DEPTH_FAIL => e(front.depth_fail.gl_enum()),
            gl::STENCIL_PASS_DEPTH_PASS => e(front.depth_pass.gl_enum()),
            gl::STENCIL_BACK_FUNC => e(back.func.gl_enum()),
            gl::STENCIL_BACK_VALUE_MASK => StateValue::integer(back.value_mask as i64),
            gl::STENCIL_BACK_REF => stencil_ref(back.reference),
            gl::STENCIL_BACK_FAIL => e(back.fail.gl_enum()),
            gl::STENCIL_BACK_PASS_DEPTH_FAIL => e(back.depth_fail.gl_enum()),
            gl::STENCIL_BACK_PASS_DEPTH_PASS => e(back.depth_pass.gl_enum()),
            gl::DEPTH_FUNC => e(s.depth.func.gl_enum()),
            // GL_BLEND_SRC / GL_BLEND_DST are the colour factors (GL 2.1 table 6.21).
            gl::BLEND_SRC | gl::BLEND_SRC_RGB => e(blend.src_rgb.gl_enum()),
            gl::BLEND_DST | gl::BLEND_DST_RGB => e(blend.dst_rgb.gl_enum()),
            gl::BLEND_SRC_ALPHA => e(blend.src_alpha.gl_enum()),
            gl::BLEND_DST_ALPHA => e(blend.dst_alpha.gl_enum()),
            // GL_BLEND_EQUATION is GL_BLEND_EQUATION_RGB's value.
            gl::BLEND_EQUATION_RGB => e(blend.equation_rgb.gl_enum()),
            gl::BLEND_EQUATION_ALPHA => e(blend.equation_alpha.gl_enum()),
            gl::BLEND_COLOR => StateValue::normalized(&blend.color.map(f64::from)),
            gl::LOGIC_OP_MODE => e(ops.logic_op.gl_enum()),
            _ => return None,
        })
    }
}
