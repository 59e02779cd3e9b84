//! The GL-named render mode commands (GL 2.1 §5.2–§5.3): `gl::RenderMode`,
//! `gl::SelectBuffer`, `gl::FeedbackBuffer`, the name stack and `gl::PassThrough`,
//! forwarding to the `Gl` methods of `api/feedback.rs`.

use super::current;
use crate::types::*;

/// `glRenderMode` on the current context.
pub fn RenderMode(mode: GLenum) -> GLint {
    current(|gl| gl.render_mode(mode))
}

/// `glSelectBuffer` on the current context.
///
/// # Safety
/// `buffer` must stay valid for `size` writes until the context leaves selection mode
/// (`glRenderMode`) after this call, is given another buffer, or is destroyed.
pub unsafe fn SelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.select_buffer(size, buffer) })
}

/// `glFeedbackBuffer` on the current context.
///
/// # Safety
/// `buffer` must stay valid for `size` writes until the context leaves feedback mode
/// (`glRenderMode`) after this call, is given another buffer, or is destroyed.
pub unsafe fn FeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.feedback_buffer(size, type_, buffer) })
}

/// `glPassThrough` on the current context.
pub fn PassThrough(token: GLfloat) {
    current(|gl| gl.pass_through(token))
}

/// `glInitNames` on the current context.
pub fn InitNames() {
    current(|gl| gl.init_names())
}

/// `glPushName` on the current context.
pub fn PushName(name: GLuint) {
    current(|gl| gl.push_name(name))
}

/// `glPopName` on the current context.
pub fn PopName() {
    current(|gl| gl.pop_name())
}

/// `glLoadName` on the current context.
pub fn LoadName(name: GLuint) {
    current(|gl| gl.load_name(name))
}
