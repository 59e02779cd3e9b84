//! Render modes (GL 2.1 §5.2–§5.3): `glRenderMode`, selection (`glSelectBuffer`, the
//! name stack, hit records) and feedback (`glFeedbackBuffer`, `glPassThrough`).
//!
//! [`RenderModeState`] holds the mode and both buffers. A buffer is the application's
//! memory (`glSelectBuffer` / `glFeedbackBuffer` give a pointer and a size), and
//! DESIGN.md principle 9 applies: minigl writes it only inside a GL call of the
//! owning context. The values a mode produces are gathered here, in `values` (at most
//! `size` of them, with `count` how many the mode produced, so more than `size` is the
//! overflow the spec reports as −1), and copied into the application's buffer when
//! `glRenderMode` leaves the mode — the moment the spec makes them defined. A context
//! destroyed in a mode never touches the buffer. Draws in these modes run the pipeline's
//! feedback stage (`pipeline::feedback`) with a [`FeedbackWriter`] or a
//! [`SelectWriter`] as its sink, which turn primitives into tokens and values (table
//! 5.2), or into the hit flag and the depth range of the hit.
//!
//! Hit records (§5.2): the number of names on the stack, the minimum and the maximum
//! window z of the primitives hit since the last record, each z ∈ [0, 1] scaled to
//! 2³² − 1 and rounded, then the names, bottom of the stack first. A record is written
//! when the name stack changes (`glInitNames`, `glPushName`, `glPopName`,
//! `glLoadName`) or the mode is left with the hit flag set.

use super::{Gl, StateValue};
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::Command;
use crate::pipeline::feedback::{FeedbackSink, FeedbackVertex};
use crate::types::*;

/// `GL_MAX_NAME_STACK_DEPTH` (the spec asks for at least 64).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// `glRenderMode`'s modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RenderMode {
    #[default]
    Render,
    Select,
    Feedback,
}

/// `glFeedbackBuffer`'s types (table 5.2): what a vertex reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FeedbackType {
    #[default]
    TwoD,
    ThreeD,
    ThreeDColor,
    ThreeDColorTexture,
    FourDColorTexture,
}

impl FeedbackType {
    fn decode(t: GLenum) -> Option<Self> {
        Some(match t {
            gl::_2D => FeedbackType::TwoD,
            gl::_3D => FeedbackType::ThreeD,
            gl::_3D_COLOR => FeedbackType::ThreeDColor,
            gl::_3D_COLOR_TEXTURE => FeedbackType::ThreeDColorTexture,
            gl::_4D_COLOR_TEXTURE => FeedbackType::FourDColorTexture,
            _ => return None,
        })
    }

    fn gl_enum(self) -> GLenum {
        match self {
            FeedbackType::TwoD => gl::_2D,
            FeedbackType::ThreeD => gl::_3D,
            FeedbackType::ThreeDColor => gl::_3D_COLOR,
            FeedbackType::ThreeDColorTexture => gl::_3D_COLOR_TEXTURE,
            FeedbackType::FourDColorTexture => gl::_4D_COLOR_TEXTURE,
        }
    }
}

/// An application buffer: where `glRenderMode` copies the gathered values.
#[derive(Debug, Clone, Copy)]
struct ClientBuffer<T> {
    ptr: *mut T,
    size: usize,
    /// Whether the application has given a buffer (`glRenderMode` needs one).
    given: bool,
}

// SAFETY: the pointer is only written through inside GL calls of the owning context,
// on the thread the context is current on (principle 9); it is never read.
unsafe impl<T> Send for ClientBuffer<T> {}

impl<T> Default for ClientBuffer<T> {
    fn default() -> Self {
        ClientBuffer { ptr: std::ptr::null_mut(), size: 0, given: false }
    }
}

/// Values gathered for one buffer: at most `size` kept, `count` produced.
#[derive(Debug, Default)]
struct Gathered<T> {
    values: Vec<T>,
    count: usize,
}

impl<T> Gathered<T> {
    fn push(&mut self, limit: usize, value: T) {
        if self.count < limit && self.values.try_reserve(1).is_ok() {
            self.values.push(value);
        }
        self.count += 1;
    }

    fn clear(&mut self) {
        self.values.clear();
        self.count = 0;
    }
}

/// Selection state: the buffer, the name stack and the open hit.
#[derive(Debug, Default)]
struct Selection {
    buffer: ClientBuffer<GLuint>,
    gathered: Gathered<GLuint>,
    names: Vec<GLuint>,
    /// The minimum and maximum window z hit since the last record (the hit flag).
    hit: Option<(f32, f32)>,
    hits: usize,
}

/// Feedback state: the buffer and its type.
#[derive(Debug, Default)]
struct Feedback {
    buffer: ClientBuffer<GLfloat>,
    kind: FeedbackType,
    gathered: Gathered<GLfloat>,
}

/// A context's render mode and its buffers.
#[derive(Debug, Default)]
pub struct RenderModeState {
    pub mode: RenderMode,
    selection: Selection,
    feedback: Feedback,
}

impl RenderModeState {
    /// The sink of a draw in `GL_SELECT` or `GL_FEEDBACK` mode; `None` when rendering.
    pub(crate) fn sink(&mut self) -> Option<ModeSink<'_>> {
        match self.mode {
            RenderMode::Render => None,
            RenderMode::Select => Some(ModeSink::Select(SelectWriter { selection: &mut self.selection })),
            RenderMode::Feedback => Some(ModeSink::Feedback(FeedbackWriter { feedback: &mut self.feedback })),
        }
    }
}

/// z ∈ [0, 1] as a hit record holds it: scaled to 2³² − 1 and rounded.
fn scaled_depth(z: f32) -> GLuint {
    (z.clamp(0.0, 1.0) as f64 * u32::MAX as f64).round() as GLuint
}

impl Selection {
    fn record_hit(&mut self, z: f32) {
        self.hit = Some(match self.hit {
            None => (z, z),
            Some((lo, hi)) => (lo.min(z), hi.max(z)),
        });
    }

    /// Writes the hit record if the hit flag is set, and clears it.
    fn write_hit_record(&mut self) {
        let Some((lo, hi)) = self.hit.take() else { return };
        let size = self.buffer.size;
        let g = &mut self.gathered;
        g.push(size, self.names.len() as GLuint);
        g.push(size, scaled_depth(lo));
        g.push(size, scaled_depth(hi));
        for &name in &self.names {
            g.push(size, name);
        }
        self.hits += 1;
    }
}

/// The feedback stage's sink in `GL_FEEDBACK` mode: tokens and vertices (table 5.2).
pub struct FeedbackWriter<'a> {
    feedback: &'a mut Feedback,
}

impl FeedbackWriter<'_> {
    fn token(&mut self, token: GLenum) {
        self.value(token as f32);
    }

    fn value(&mut self, v: f32) {
        let size = self.feedback.buffer.size;
        self.feedback.gathered.push(size, v);
    }

    fn vertex(&mut self, v: &FeedbackVertex) {
        let kind = self.feedback.kind;
        let [x, y, z, w] = v.position;
        self.value(x);
        self.value(y);
        if kind != FeedbackType::TwoD {
            self.value(z);
        }
        if kind == FeedbackType::FourDColorTexture {
            self.value(w);
        }
        if matches!(
            kind,
            FeedbackType::ThreeDColor | FeedbackType::ThreeDColorTexture | FeedbackType::FourDColorTexture
        ) {
            v.color.iter().for_each(|&c| self.value(c));
        }
        if matches!(kind, FeedbackType::ThreeDColorTexture | FeedbackType::FourDColorTexture) {
            v.texcoord.iter().for_each(|&c| self.value(c));
        }
    }
}

impl FeedbackSink for FeedbackWriter<'_> {
    fn point(&mut self, v: &FeedbackVertex) {
        self.token(gl::POINT_TOKEN);
        self.vertex(v);
    }

    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, reset: bool) {
        self.token(if reset { gl::LINE_RESET_TOKEN } else { gl::LINE_TOKEN });
        self.vertex(a);
        self.vertex(b);
    }

    fn polygon(&mut self, vertices: &[FeedbackVertex]) {
        self.token(gl::POLYGON_TOKEN);
        self.value(vertices.len() as f32);
        vertices.iter().for_each(|v| self.vertex(v));
    }
}

/// The feedback stage's sink in `GL_SELECT` mode: every vertex of a primitive that
/// reaches it is a hit at its window z.
pub struct SelectWriter<'a> {
    selection: &'a mut Selection,
}

impl FeedbackSink for SelectWriter<'_> {
    fn point(&mut self, v: &FeedbackVertex) {
        self.selection.record_hit(v.position[2]);
    }

    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, _reset: bool) {
        self.selection.record_hit(a.position[2]);
        self.selection.record_hit(b.position[2]);
    }

    fn polygon(&mut self, vertices: &[FeedbackVertex]) {
        vertices.iter().for_each(|v| self.selection.record_hit(v.position[2]));
    }
}

/// Which sink a draw in a non-render mode feeds.
pub(crate) enum ModeSink<'a> {
    Feedback(FeedbackWriter<'a>),
    Select(SelectWriter<'a>),
}

/// The tokens of the pixel rectangle commands (table 5.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PixelToken {
    Bitmap,
    DrawPixels,
    CopyPixels,
}

impl Gl {
    /// Whether the context renders (`GL_RENDER` mode): in the other modes nothing is
    /// drawn into the framebuffer (§5.2, §5.3), clears and accumulation included.
    pub(crate) fn renders(&self) -> bool {
        self.render.mode == RenderMode::Render
    }

    /// A pixel rectangle command at a valid raster position: true in `GL_RENDER` mode
    /// (the caller draws); in `GL_FEEDBACK` mode its token and the raster position's
    /// vertex are written (table 5.3); in `GL_SELECT` mode nothing happens.
    pub(crate) fn pixel_rect_renders(&mut self, token: PixelToken) -> bool {
        if self.render.mode != RenderMode::Feedback {
            return self.renders();
        }
        let raster = &self.state.current.raster;
        let v =
            FeedbackVertex { position: raster.position, color: raster.color, texcoord: raster.texcoords[0] };
        let mut w = FeedbackWriter { feedback: &mut self.render.feedback };
        w.token(match token {
            PixelToken::Bitmap => gl::BITMAP_TOKEN,
            PixelToken::DrawPixels => gl::DRAW_PIXEL_TOKEN,
            PixelToken::CopyPixels => gl::COPY_PIXEL_TOKEN,
        });
        w.vertex(&v);
        false
    }

    /// A valid raster position set in `GL_SELECT` mode is a hit at its window z (§5.2).
    pub(crate) fn raster_pos_hit(&mut self) {
        let raster = &self.state.current.raster;
        if self.render.mode == RenderMode::Select && raster.valid {
            let z = raster.position[2];
            self.render.selection.record_hit(z);
        }
    }

    /// `glRenderMode` (§5.2): leaves the current mode, returning what it produced — the
    /// hit records (`GL_SELECT`) or values (`GL_FEEDBACK`) written, −1 when they did not
    /// fit the buffer, 0 from `GL_RENDER` — and enters `mode`.
    pub fn render_mode(&mut self, mode: GLenum) -> GLint {
        const CALL: &str = "glRenderMode";
        if self.reject_in_begin_end(CALL) {
            return 0;
        }
        let new = match mode {
            gl::RENDER => RenderMode::Render,
            gl::SELECT => RenderMode::Select,
            gl::FEEDBACK => RenderMode::Feedback,
            other => {
                self.errors.record(GlError::invalid_enum(CALL, "mode", other));
                return 0;
            }
        };
        let r = &mut self.render;
        // §5.2, §5.3: entering a mode needs its buffer.
        if new == RenderMode::Select && !r.selection.buffer.given {
            self.errors.record(GlError::invalid_operation(CALL, "glSelectBuffer has not been called"));
            return 0;
        }
        if new == RenderMode::Feedback && !r.feedback.buffer.given {
            self.errors.record(GlError::invalid_operation(CALL, "glFeedbackBuffer has not been called"));
            return 0;
        }
        let result = match r.mode {
            RenderMode::Render => 0,
            RenderMode::Select => {
                let s = &mut r.selection;
                s.write_hit_record();
                let result = if s.gathered.count > s.buffer.size { -1 } else { s.hits as GLint };
                // SAFETY: glSelectBuffer's contract: the buffer holds `size` values, and
                // at most that many were kept; this is a GL call of the owning context.
                unsafe { copy_out(&s.gathered.values, s.buffer) };
                s.gathered.clear();
                s.hits = 0;
                s.names.clear();
                result
            }
            RenderMode::Feedback => {
                let f = &mut r.feedback;
                let result = if f.gathered.count > f.buffer.size { -1 } else { f.gathered.count as GLint };
                // SAFETY: as above, for glFeedbackBuffer.
                unsafe { copy_out(&f.gathered.values, f.buffer) };
                f.gathered.clear();
                result
            }
        };
        r.mode = new;
        if new == RenderMode::Select {
            r.selection.hit = None;
            r.selection.names.clear();
        }
        result
    }

    /// `glSelectBuffer` (§5.2).
    ///
    /// # Safety
    /// `buffer` must stay valid for `size` writes until the context leaves selection
    /// mode after this call, or is given another buffer (or destroyed).
    pub unsafe fn select_buffer(&mut self, size: GLsizei, buffer: *mut GLuint) {
        const CALL: &str = "glSelectBuffer";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if self.render.mode == RenderMode::Select {
            return self.errors.record(GlError::invalid_operation(CALL, "in selection mode"));
        }
        if size < 0 {
            return self.errors.record(GlError::invalid_value(CALL, format!("size {size} is negative")));
        }
        if buffer.is_null() && size > 0 {
            return self.errors.record(GlError::invalid_value(CALL, "buffer is a null pointer"));
        }
        // A zero-sized buffer still counts as given (every record then overflows).
        self.render.selection.buffer = ClientBuffer { ptr: buffer, size: size as usize, given: true };
    }

    /// `glFeedbackBuffer` (§5.3).
    ///
    /// # Safety
    /// `buffer` must stay valid for `size` writes until the context leaves feedback
    /// mode after this call, or is given another buffer (or destroyed).
    pub unsafe fn feedback_buffer(&mut self, size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
        const CALL: &str = "glFeedbackBuffer";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if self.render.mode == RenderMode::Feedback {
            return self.errors.record(GlError::invalid_operation(CALL, "in feedback mode"));
        }
        if size < 0 {
            return self.errors.record(GlError::invalid_value(CALL, format!("size {size} is negative")));
        }
        let Some(kind) = FeedbackType::decode(type_) else {
            return self.errors.record(GlError::invalid_enum(CALL, "type", type_));
        };
        if buffer.is_null() && size > 0 {
            return self.errors.record(GlError::invalid_value(CALL, "buffer is a null pointer"));
        }
        let f = &mut self.render.feedback;
        f.buffer = ClientBuffer { ptr: buffer, size: size as usize, given: true };
        f.kind = kind;
    }

    /// `glPassThrough` (§5.3): a marker in the feedback buffer; ignored in other modes.
    pub fn pass_through(&mut self, token: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::PassThrough(token));
        }
        if self.reject_in_begin_end("glPassThrough") {
            return;
        }
        if self.render.mode == RenderMode::Feedback {
            let mut w = FeedbackWriter { feedback: &mut self.render.feedback };
            w.token(gl::PASS_THROUGH_TOKEN);
            w.value(token);
        }
    }

    /// The checks every name stack command shares: outside `glBegin`/`glEnd`, and
    /// ignored unless in selection mode (§5.2). True when the command goes ahead.
    fn name_command(&mut self, call: &'static str) -> bool {
        !self.reject_in_begin_end(call) && self.render.mode == RenderMode::Select
    }

    /// `glInitNames` (§5.2): empties the name stack.
    pub fn init_names(&mut self) {
        if self.lists.recording {
            return self.compile(Command::InitNames);
        }
        if self.name_command("glInitNames") {
            let s = &mut self.render.selection;
            s.write_hit_record();
            s.names.clear();
        }
    }

    /// `glPushName` (§5.2): `GL_STACK_OVERFLOW` on a full stack.
    pub fn push_name(&mut self, name: GLuint) {
        if self.lists.recording {
            return self.compile(Command::PushName(name));
        }
        const CALL: &str = "glPushName";
        if !self.name_command(CALL) {
            return;
        }
        let s = &mut self.render.selection;
        if s.names.len() >= MAX_NAME_STACK_DEPTH {
            let e =
                GlError::stack_overflow(CALL, format!("the name stack holds {MAX_NAME_STACK_DEPTH} names"));
            return self.errors.record(e);
        }
        s.write_hit_record();
        s.names.push(name);
    }

    /// `glPopName` (§5.2): `GL_STACK_UNDERFLOW` on an empty stack.
    pub fn pop_name(&mut self) {
        if self.lists.recording {
            return self.compile(Command::PopName);
        }
        const CALL: &str = "glPopName";
        if !self.name_command(CALL) {
            return;
        }
        let s = &mut self.render.selection;
        if s.names.is_empty() {
            return self.errors.record(GlError::stack_underflow(CALL, "the name stack is empty"));
        }
        s.write_hit_record();
        s.names.pop();
    }

    /// `glLoadName` (§5.2): replaces the top of the stack; `GL_INVALID_OPERATION` on an
    /// empty stack.
    pub fn load_name(&mut self, name: GLuint) {
        if self.lists.recording {
            return self.compile(Command::LoadName(name));
        }
        const CALL: &str = "glLoadName";
        if !self.name_command(CALL) {
            return;
        }
        let s = &mut self.render.selection;
        if s.names.is_empty() {
            return self.errors.record(GlError::invalid_operation(CALL, "the name stack is empty"));
        }
        s.write_hit_record();
        if let Some(top) = s.names.last_mut() {
            *top = name;
        }
    }

    /// The buffer pointers `glGetPointerv` returns (§6.1.11), `None` for other names.
    pub(crate) fn feedback_pointer(&self, pname: GLenum) -> Option<usize> {
        let r = &self.render;
        match pname {
            gl::FEEDBACK_BUFFER_POINTER => Some(r.feedback.buffer.ptr as usize),
            gl::SELECTION_BUFFER_POINTER => Some(r.selection.buffer.ptr as usize),
            _ => None,
        }
    }

    /// The value of `pname` if it names render mode state (tables 6.31, 6.41).
    pub(crate) fn query_feedback(&self, pname: GLenum) -> Option<StateValue> {
        let r = &self.render;
        Some(match pname {
            gl::RENDER_MODE => StateValue::enumerant(match r.mode {
                RenderMode::Render => gl::RENDER,
                RenderMode::Select => gl::SELECT,
                RenderMode::Feedback => gl::FEEDBACK,
            }),
            gl::FEEDBACK_BUFFER_SIZE => StateValue::integer(r.feedback.buffer.size as i64),
            gl::FEEDBACK_BUFFER_TYPE => StateValue::enumerant(r.feedback.kind.gl_enum()),
            gl::SELECTION_BUFFER_SIZE => StateValue::integer(r.selection.buffer.size as i64),
            gl::NAME_STACK_DEPTH => StateValue::integer(r.selection.names.len() as i64),
            gl::MAX_NAME_STACK_DEPTH => StateValue::integer(MAX_NAME_STACK_DEPTH as i64),
            _ => return None,
        })
    }
}

/// Copies the kept values into the application's buffer.
///
/// # Safety
/// `buffer.ptr` must be valid for `buffer.size` writes; `values.len() <= buffer.size`.
unsafe fn copy_out<T: Copy>(values: &[T], buffer: ClientBuffer<T>) {
    let n = values.len().min(buffer.size);
    if n > 0 && !buffer.ptr.is_null() {
        // SAFETY: the caller's contract.
        unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), buffer.ptr, n) };
    }
}
