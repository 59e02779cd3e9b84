//! The GL state machine's commands, one file per spec area. `Gl` is a context's whole
//! server and client state plus its framebuffer; its methods are the GL commands in
//! snake case, taking GL's argument types (`GLenum`, `GLint`, …).
//!
//! Every command follows one shape (DESIGN.md, principles 2 and 3): decode and validate
//! every argument first, returning a `GlError` on the first problem; only then mutate.
//! `Gl::record` turns the error into the sticky error flag, so a command that errors
//! changes nothing else.

mod accum;
mod array_draw;
mod arrays;
mod attrib;
mod buffer;
mod draw;
mod enable;
pub(crate) mod evaluators;
mod feedback;
mod fog;
mod fragment_ops;
mod framebuffer;
mod get;
pub mod immediate;
mod lighting;
mod line_point;
mod lists;
mod matrix;
mod params;
mod pixel_map;
mod pixel_rect;
mod pixels;
mod polygon_raster;
mod raster_pos;
mod readpixels;
mod texgen;
pub mod texture;

pub use get::{StateValue, ValueKind};

use crate::error::{ErrorFlag, GlError, GlResult};
use crate::objects::ShareGroup;
use crate::pipeline::backend::RasterBackend;
use crate::pipeline::bins::Bins;
use crate::pipeline::framebuffer::{Framebuffer, FramebufferConfig, Rgba8};
use crate::pipeline::present::ExternalBuffer;
use crate::state::GlState;
use std::sync::Arc;

/// A context's GL state machine. Reach it through `Context::with` or the `gl` module.
#[derive(Debug)]
pub struct Gl {
    pub(crate) state: GlState,
    pub(crate) errors: ErrorFlag,
    pub(crate) fb: Framebuffer,
    pub(crate) share: Arc<ShareGroup>,
    /// Caller-owned memory the colour buffer is presented into at flush points.
    pub(crate) external: Option<ExternalBuffer>,
    /// Whether the context has had a nonzero window size (which set the viewport).
    window_bound: bool,
    /// The mode of the open `glBegin`, if any.
    pub(crate) begin_mode: Option<crate::pipeline::assembly::PrimitiveMode>,
    /// The vertices of the open (or last) `glBegin` batch; kept for its capacity.
    pub(crate) immediate_vertices: crate::pipeline::vertex::VertexBatch,
    /// The front and back materials the open batch's vertices refer to by index
    /// (`glMaterial` between `glBegin` and `glEnd`, see `lighting.rs`).
    pub(crate) immediate_materials: Vec<[crate::state::lighting::Material; 2]>,
    /// `glMaterial` changed the material since the batch's last vertex.
    pub(crate) material_changed: bool,
    pub(crate) draw_scratch: crate::pipeline::draw::Scratch,
    /// The vertices an array draw fetched, and the indices it decoded; kept for their
    /// capacity (`array_draw.rs`).
    pub(crate) array_vertices: crate::pipeline::vertex::VertexBatch,
    pub(crate) array_scratch: array_draw::Scratch,
    pub(crate) raster_backend: RasterBackend,
    /// Work the binned back end has queued until the next flush point.
    pub(crate) bins: Bins,
    /// Rows unpacked or copied by `glDrawPixels` / `glCopyPixels`; kept for its capacity.
    pub(crate) pixel_scratch: crate::pipeline::pixel_rect::Scratch,
    /// `glRenderMode` and the selection and feedback buffers (`feedback.rs`).
    pub(crate) render: feedback::RenderModeState,
    pub(crate) feedback_scratch: crate::pipeline::feedback::Scratch,
    /// The display list being defined and the lists executing (`lists.rs`).
    pub(crate) lists: lists::ListState,
}

impl Gl {
    pub(crate) fn new(
        fb: Framebuffer,
        share: Arc<ShareGroup>,
        raster_backend: RasterBackend,
        render_threads: usize,
    ) -> Self {
        let config = fb.config();
        Gl {
            state: GlState::new(config.width as i32, config.height as i32, config.double_buffered),
            errors: ErrorFlag::default(),
            fb,
            share,
            external: None,
            window_bound: config.width > 0 && config.height > 0,
            begin_mode: None,
            immediate_vertices: Default::default(),
            immediate_materials: Vec::new(),
            material_changed: false,
            draw_scratch: Default::default(),
            array_vertices: Default::default(),
            array_scratch: Default::default(),
            raster_backend,
            bins: Bins::with_threads(render_threads),
            pixel_scratch: Default::default(),
            render: Default::default(),
            feedback_scratch: Default::default(),
            lists: Default::default(),
        }
    }

    /// Records the error of a failed command (the first error wins) and yields the
    /// command's return value, or the zero value GL returns after an error.
    pub(crate) fn record<T: Default>(&mut self, result: GlResult<T>) -> T {
        result.unwrap_or_else(|error| {
            self.errors.record(error);
            T::default()
        })
    }

    /// The pending error with its message (for a debug log), without clearing it.
    pub fn pending_error(&self) -> Option<&GlError> {
        self.errors.pending()
    }

    /// The framebuffer, read-only (for readback from Rust and presentation), with all
    /// queued rendering done: a flush point.
    pub fn framebuffer(&mut self) -> &Framebuffer {
        self.finish_rendering();
        &self.fb
    }

    /// Rasterizes the work the binned back end has queued. Everything that reads or
    /// writes the framebuffer other than a draw calls this first (DESIGN.md,
    /// principle 7).
    pub(crate) fn finish_rendering(&mut self) {
        if !self.bins.is_empty() {
            self.bins.flush(&mut self.fb);
        }
    }

    pub fn framebuffer_config(&self) -> FramebufferConfig {
        self.fb.config()
    }

    /// Gives the context a window of `width`×`height`: the framebuffer is reallocated if
    /// the size changed (contents start at zero). The first nonzero size a context gets
    /// sets the viewport and scissor box to the whole window (GL 2.1 §2.11.1, §4.1.2);
    /// later sizes leave them alone, as in Mesa.
    pub(crate) fn bind_window(
        &mut self,
        width: usize,
        height: usize,
    ) -> Result<(), std::collections::TryReserveError> {
        let config = FramebufferConfig { width, height, ..self.fb.config() };
        if config != self.fb.config() {
            self.finish_rendering();
            self.fb = Framebuffer::new(config)?;
        }
        if !self.window_bound && width > 0 && height > 0 {
            self.window_bound = true;
            let (w, h) = (width as i32, height as i32);
            self.state.viewport = crate::state::ViewportState::for_window(w, h);
            self.state.scissor = crate::state::ScissorState { x: 0, y: 0, width: w, height: h };
        }
        Ok(())
    }

    /// Attaches (or detaches, with `None`) the caller-owned buffer the colour buffer is
    /// rendered or presented into. The buffer must have the framebuffer's size.
    ///
    /// A buffer the pipeline can render into ([`ExternalBuffer::direct_layout`]) becomes
    /// the front colour buffer itself; any other is converted into at flush points.
    /// Binding the same memory again in another layout (`OSMesaPixelStore`) keeps the
    /// framebuffer's image; new memory is the colour buffer as it stands (direct) or is
    /// overwritten at the next flush point (converted). Detached memory is never read or
    /// written again.
    pub(crate) fn set_external_buffer(&mut self, buffer: Option<ExternalBuffer>) {
        // Queued drawing is rasterized (it was drawn before the change), not presented.
        self.finish_rendering();
        let (w, h) = (self.fb.width(), self.fb.height());
        let same_memory = matches!((self.external, buffer), (Some(a), Some(b)) if a.ptr() == b.ptr());
        let direct =
            buffer.filter(|_| self.fb.back.is_none()).and_then(|b| Some((b, b.direct_layout(w, h)?)));
        let unchanged = self.fb.front_is_attached()
            && same_memory
            && direct.is_some_and(|(_, layout)| layout == self.fb.front_layout());
        if !unchanged {
            self.fb.detach_front(same_memory);
            if let Some((external, layout)) = direct {
                // SAFETY: `ExternalBuffer::new`'s contract: valid for `row_length ×
                // height` pixels while attached, `row_length ≥ width`; `direct_layout`
                // checked it has this framebuffer's size and a format the pipeline
                // writes. It is detached before any other buffer is attached.
                unsafe { self.fb.attach_front(external.ptr() as *mut Rgba8, layout, same_memory) };
            }
        }
        self.external = buffer;
    }

    /// The context loses its caller memory without a flush point: its thread exits with
    /// it current, or it is destroyed. The memory may be gone already (a program may free
    /// its buffer and then exit or destroy), so it is neither read nor written again:
    /// drawing still queued for it is dropped, and the buffer detached. A context
    /// without caller memory completes its queued drawing as at any flush point.
    pub(crate) fn abandon_caller_memory(&mut self) {
        if self.external.take().is_some() {
            self.bins.discard();
            self.fb.detach_front(false);
        } else {
            self.finish_rendering();
        }
    }

    /// A flush point: work queued for the renderer completes and, when the context
    /// renders into caller memory, the colour buffer is presented there.
    pub(crate) fn flush_rendering(&mut self) {
        self.finish_rendering();
        if let (Some(external), false) = (self.external, self.fb.front_is_attached()) {
            let (w, h) = (self.fb.width(), self.fb.height());
            external.present(&self.fb.front, w, h);
        }
    }
}
