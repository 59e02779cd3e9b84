//! Contexts and the threads they are current on (lecture notes §4: a context is an
//! instance of OpenGL, contexts map one-to-one to threads, and several contexts of a
//! process may share resources).
//!
//! A [`Context`] is a cheap, cloneable, `Send + Sync` handle to a `ContextInner`: the GL
//! state machine ([`Gl`]), the share group, and an *owner* word holding the token of the
//! thread the context is current on, or that `Context::with` claimed it for (0: none).
//! The owner word is claimed with a compare-and-swap, so a context is owned by at most
//! one thread; each thread's current context sits in a `thread_local!` slot (the
//! crate's only `RefCell`), so a thread has at most one.
//!
//! **The state needs no lock.** Only the owning thread ever reaches the state machine:
//! a GL call through the thread's current context, `Context::with` after its claim,
//! the flush when the thread gives the context up. So the state sits in an
//! `UnsafeCell` (`StateCell`), and a GL call pays no atomic read-modify-write: only a
//! *busy* flag, read and written by the owning thread alone, which refuses a nested
//! entry (a `with` inside a `with` of the same context). Ownership moves between
//! threads only through the owner word — released with a `Release` store after the
//! last access, claimed with an `Acquire` compare-and-swap before the first — which
//! orders one thread's accesses before the next's. A thread that gives its current
//! context up while inside it (`Context::release_current` in a `with` closure) cannot
//! release it then: the entry releases it when it ends.
//!
//! Lock order (never reversed): a context's state (entered), then a share-group table,
//! then an object's own mutex. No code is inside two contexts' states at once.

use crate::api::Gl;
use crate::objects::ShareGroup;
use crate::pipeline::backend::RasterBackend;
use crate::pipeline::framebuffer::{ColorBufferId, Framebuffer, FramebufferConfig, MAX_DIMENSION};
use crate::pipeline::present::ExternalBuffer;
use std::cell::{RefCell, UnsafeCell};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use thiserror::Error;

/// Why a context could not be built or used.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ContextError {
    #[error("the context is current on another thread")]
    CurrentElsewhere,
    #[error("the context is already in use on this thread (nested `with`)")]
    Busy,
    #[error("framebuffer size {width}x{height} exceeds the maximum {max}x{max}", max = MAX_DIMENSION)]
    InvalidSize { width: usize, height: usize },
    #[error("depth bits {0} are not one of 0, 16, 24, 32")]
    InvalidDepthBits(u8),
    #[error("stencil bits {0} are not 0 or 8")]
    InvalidStencilBits(u8),
    #[error("accumulation bits {0} are not 0 or 16")]
    InvalidAccumBits(u8),
    #[error("out of memory allocating a {width}x{height} framebuffer")]
    OutOfMemory { width: usize, height: usize },
}

pub(crate) struct ContextInner {
    /// Token of the thread that owns this context (current there, or claimed by
    /// `with`), 0 if none.
    owner: AtomicU64,
    state: StateCell,
    share: Arc<ShareGroup>,
}

/// The state machine of a context, reached by the owning thread only (see the top of
/// this file).
struct StateCell {
    gl: UnsafeCell<Gl>,
    /// The owning thread is inside the state. Atomic only so that the cell is `Sync`:
    /// one thread reads and writes it, with `Relaxed` loads and stores (plain moves).
    busy: AtomicBool,
    /// The owning thread gave the context up while inside it: the entry releases the
    /// owner word when it ends.
    release_on_exit: AtomicBool,
}

// SAFETY: the `Gl` in the cell is reached only through `ContextInner::enter`, whose
// callers are on the thread that owns the context; ownership passes from thread to
// thread through the owner word (Release store, Acquire compare-and-swap), which orders
// the accesses. `Gl` is `Send`, so using it from the next owning thread is sound.
unsafe impl Sync for StateCell {}

const _: () = {
    const fn is_send<T: Send>() {}
    is_send::<Gl>();
};

impl ContextInner {
    /// Enters the state machine, or `None` if this thread is inside it already.
    ///
    /// # Safety
    /// The calling thread must own the context (its token is in the owner word) for as
    /// long as the entry lives.
    #[inline]
    unsafe fn enter(&self) -> Option<Entered<'_>> {
        if self.state.busy.load(Ordering::Relaxed) {
            return None;
        }
        self.state.busy.store(true, Ordering::Relaxed);
        Some(Entered { inner: self })
    }
}

/// Being inside a context's state machine (on its owning thread); leaving it, panics
/// included, lets the next entry in.
struct Entered<'a> {
    inner: &'a ContextInner,
}

impl std::ops::Deref for Entered<'_> {
    type Target = Gl;
    #[inline]
    fn deref(&self) -> &Gl {
        // SAFETY: one entry at a time (`busy`), on the owning thread.
        unsafe { &*self.inner.state.gl.get() }
    }
}

impl std::ops::DerefMut for Entered<'_> {
    #[inline]
    fn deref_mut(&mut self) -> &mut Gl {
        // SAFETY: as in `deref`.
        unsafe { &mut *self.inner.state.gl.get() }
    }
}

impl Drop for Entered<'_> {
    #[inline]
    fn drop(&mut self) {
        let state = &self.inner.state;
        if state.release_on_exit.load(Ordering::Relaxed) {
            // The current binding was dropped inside this entry: its flush point and
            // the release of the owner word happen now.
            state.release_on_exit.store(false, Ordering::Relaxed);
            self.flush_rendering();
            state.busy.store(false, Ordering::Relaxed);
            self.inner.owner.store(0, Ordering::Release);
        } else {
            state.busy.store(false, Ordering::Relaxed);
        }
    }
}

/// A GL context: its state, its framebuffer, and its place in a share group.
#[derive(Clone)]
pub struct Context {
    inner: Arc<ContextInner>,
}

impl std::fmt::Debug for Context {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Context")
            .field("id", &Arc::as_ptr(&self.inner))
            .field("owner", &self.inner.owner.load(Ordering::Relaxed))
            .finish()
    }
}

/// Builds a [`Context`]: framebuffer size and buffers, and an optional share context.
#[derive(Debug, Clone)]
pub struct ContextBuilder {
    config: FramebufferConfig,
    share: Option<Context>,
    raster_backend: RasterBackend,
    render_threads: usize,
}

impl ContextBuilder {
    /// Depth and stencil bits (0, 16, 24, 32 and 0, 8).
    pub fn depth_stencil(mut self, depth_bits: u8, stencil_bits: u8) -> Self {
        self.config.depth_bits = depth_bits;
        self.config.stencil_bits = stencil_bits;
        self
    }

    pub fn depth_bits(mut self, bits: u8) -> Self {
        self.config.depth_bits = bits;
        self
    }

    /// Accumulation buffer bits per component: 0 or 16.
    pub fn accum_bits(mut self, bits: u8) -> Self {
        self.config.accum_bits = bits;
        self
    }

    pub fn stencil_bits(mut self, bits: u8) -> Self {
        self.config.stencil_bits = bits;
        self
    }

    /// Double buffered (drawing goes to the back buffer, `swap_buffers` presents it).
    pub fn double_buffered(mut self, yes: bool) -> Self {
        self.config.double_buffered = yes;
        self
    }

    /// Share the object namespace (buffers, textures, lists, programs) of `other`.
    pub fn share_with(mut self, other: &Context) -> Self {
        self.share = Some(other.clone());
        self
    }

    /// The rasterizer back end (default: [`RasterBackend::from_environment`]).
    pub fn raster_backend(mut self, backend: RasterBackend) -> Self {
        self.raster_backend = backend;
        self
    }

    /// How many threads the binned back end shades tiles with at a flush (at least 1;
    /// default: [`default_render_threads`](crate::pipeline::backend::default_render_threads),
    /// `MINIGL_THREADS` or the machine's parallelism). The pixels are the same at any
    /// count.
    pub fn render_threads(mut self, threads: usize) -> Self {
        self.render_threads = threads.max(1);
        self
    }

    pub fn build(self) -> Result<Context, ContextError> {
        let c = self.config;
        if c.width > MAX_DIMENSION || c.height > MAX_DIMENSION {
            return Err(ContextError::InvalidSize { width: c.width, height: c.height });
        }
        if !matches!(c.depth_bits, 0 | 16 | 24 | 32) {
            return Err(ContextError::InvalidDepthBits(c.depth_bits));
        }
        if !matches!(c.stencil_bits, 0 | 8) {
            return Err(ContextError::InvalidStencilBits(c.stencil_bits));
        }
        if !matches!(c.accum_bits, 0 | 16) {
            return Err(ContextError::InvalidAccumBits(c.accum_bits));
        }
        let fb = Framebuffer::new(c)
            .map_err(|_| ContextError::OutOfMemory { width: c.width, height: c.height })?;
        let share = self.share.map_or_else(|| Arc::new(ShareGroup::default()), |s| s.inner.share.clone());
        Ok(Context {
            inner: Arc::new(ContextInner {
                owner: AtomicU64::new(0),
                state: StateCell {
                    gl: UnsafeCell::new(Gl::new(fb, share.clone(), self.raster_backend, self.render_threads)),
                    busy: AtomicBool::new(false),
                    release_on_exit: AtomicBool::new(false),
                },
                share,
            }),
        })
    }
}

thread_local! {
    /// A nonzero token naming this thread in owner words.
    static THREAD_TOKEN: u64 = {
        static NEXT: AtomicU64 = AtomicU64::new(1);
        NEXT.fetch_add(1, Ordering::Relaxed)
    };
    /// The context current on this thread.
    static CURRENT: RefCell<Option<CurrentBinding>> = const { RefCell::new(None) };
}

fn thread_token() -> u64 {
    THREAD_TOKEN.with(|t| *t)
}

/// This thread's hold on its current context. Giving it up ([`CurrentBinding::release`]:
/// release, or another context made current) is a flush point; dropping it otherwise
/// happens at thread exit, when the caller's memory is abandoned unread and unwritten
/// (`Gl::abandon_caller_memory`: the program may have freed it already). Either way the
/// context is given back.
struct CurrentBinding {
    inner: Arc<ContextInner>,
    /// Set by [`CurrentBinding::release`]: the drop is a flush point.
    flush: bool,
}

impl CurrentBinding {
    fn new(inner: Arc<ContextInner>) -> Self {
        CurrentBinding { inner, flush: false }
    }

    /// Gives the context up at a flush point.
    fn release(mut self) {
        self.flush = true;
    }
}

impl Drop for CurrentBinding {
    fn drop(&mut self) {
        // SAFETY: a binding exists only on the thread that owns its context.
        match unsafe { self.inner.enter() } {
            Some(mut gl) if self.flush => gl.flush_rendering(),
            Some(mut gl) => gl.abandon_caller_memory(),
            None => {
                // Inside the state on this thread (a `with` closure gave the context
                // up): the entry flushes and releases it when it ends.
                self.inner.state.release_on_exit.store(true, Ordering::Relaxed);
                return;
            }
        }
        // The token is read before the thread-locals go away, at thread exit too.
        let token = THREAD_TOKEN.try_with(|t| *t).unwrap_or(0);
        if token != 0 {
            let _ = self.inner.owner.compare_exchange(token, 0, Ordering::AcqRel, Ordering::Relaxed);
        } else {
            self.inner.owner.store(0, Ordering::Release);
        }
    }
}

/// Resets a temporary claim of `Context::with` on the way out, panics included.
struct ClaimGuard<'a>(&'a AtomicU64);

impl Drop for ClaimGuard<'_> {
    fn drop(&mut self) {
        self.0.store(0, Ordering::Release);
    }
}

impl Context {
    /// A builder for a `width`×`height` context: RGBA8, no depth or stencil, single
    /// buffered, its own share group.
    pub fn builder(width: usize, height: usize) -> ContextBuilder {
        ContextBuilder {
            config: FramebufferConfig {
                width,
                height,
                depth_bits: 0,
                stencil_bits: 0,
                double_buffered: false,
                accum_bits: 0,
            },
            share: None,
            raster_backend: RasterBackend::from_environment(),
            render_threads: crate::pipeline::backend::default_render_threads(),
        }
    }

    /// Makes this context current on the calling thread, releasing the thread's previous
    /// one. Fails, changing nothing, if it is current on another thread.
    pub fn make_current(&self) -> Result<(), ContextError> {
        let token = thread_token();
        let already =
            CURRENT.with(|c| c.borrow().as_ref().is_some_and(|b| Arc::ptr_eq(&b.inner, &self.inner)));
        if already {
            return Ok(());
        }
        match self.inner.owner.compare_exchange(0, token, Ordering::AcqRel, Ordering::Acquire) {
            Ok(_) => {}
            // Given up inside a `with` on this thread and not yet released: kept.
            Err(owner)
                if owner == token && self.inner.state.release_on_exit.swap(false, Ordering::Relaxed) => {}
            Err(_) => return Err(ContextError::CurrentElsewhere),
        }
        let previous = CURRENT.with(|c| c.borrow_mut().replace(CurrentBinding::new(self.inner.clone())));
        if let Some(previous) = previous {
            previous.release();
        }
        Ok(())
    }

    /// Releases the calling thread's current context, if any (a flush point).
    pub fn release_current() {
        let previous = CURRENT.with(|c| c.borrow_mut().take());
        if let Some(previous) = previous {
            previous.release();
        }
    }

    /// The context current on the calling thread.
    pub fn current() -> Option<Context> {
        CURRENT.with(|c| c.borrow().as_ref().map(|b| Context { inner: b.inner.clone() }))
    }

    /// Whether this context is current on the calling thread.
    pub fn is_current(&self) -> bool {
        self.inner.owner.load(Ordering::Acquire) == thread_token()
    }

    /// Whether two handles name the same context.
    pub fn same_as(&self, other: &Context) -> bool {
        Arc::ptr_eq(&self.inner, &other.inner)
    }

    /// Whether two contexts share one object namespace.
    pub fn shares_objects_with(&self, other: &Context) -> bool {
        Arc::ptr_eq(&self.inner.share, &other.inner.share)
    }

    /// Runs `f` on this context's state machine without making it current: for callers
    /// that avoid thread-locals. Works if the context is current on this thread or on
    /// none (it is claimed for the duration); fails if it is current elsewhere, or when
    /// nested inside another `with` of the same context.
    pub fn with<R>(&self, f: impl FnOnce(&mut Gl) -> R) -> Result<R, ContextError> {
        let token = thread_token();
        let _claim = match self.inner.owner.compare_exchange(0, token, Ordering::AcqRel, Ordering::Acquire) {
            Ok(_) => Some(ClaimGuard(&self.inner.owner)),
            Err(owner) if owner == token => None,
            Err(_) => return Err(ContextError::CurrentElsewhere),
        };
        // SAFETY: this thread owns the context: it claimed it above or it is current
        // here, and the claim outlives the entry (declared before it).
        let mut gl = unsafe { self.inner.enter() }.ok_or(ContextError::Busy)?;
        Ok(f(&mut gl))
    }

    /// Records `error` in the context's error flag as a failed command would (the first
    /// error wins): for layers above the state machine, such as the C library's panic
    /// boundary and OSMesa's `OSMesaPixelStore`.
    pub fn record_error(&self, error: crate::error::GlError) -> Result<(), ContextError> {
        self.with(|gl| gl.errors.record(error))
    }

    /// Presents the back buffer of a double-buffered context.
    pub fn swap_buffers(&self) -> Result<(), ContextError> {
        self.with(|gl| gl.swap_buffers())
    }

    /// The framebuffer's size.
    pub fn size(&self) -> Result<(usize, usize), ContextError> {
        self.with(|gl| (gl.fb.width(), gl.fb.height()))
    }

    /// Gives the context a window of a new size (contents are lost). The first time a
    /// context gets a nonzero size, the viewport and scissor box are set to it
    /// (GL 2.1 §2.11.1); later resizes leave them alone.
    pub fn resize(&self, width: usize, height: usize) -> Result<(), ContextError> {
        if width > MAX_DIMENSION || height > MAX_DIMENSION {
            return Err(ContextError::InvalidSize { width, height });
        }
        self.with(|gl| gl.bind_window(width, height))?
            .map_err(|_| ContextError::OutOfMemory { width, height })
    }

    /// Presents the colour buffer into caller-owned memory at every flush point (OSMesa's
    /// rendering model), or stops doing so with `None`.
    pub fn set_external_buffer(&self, buffer: Option<ExternalBuffer>) -> Result<(), ContextError> {
        self.with(|gl| gl.set_external_buffer(buffer))
    }

    /// Lets go of the caller memory set with [`Context::set_external_buffer`] without
    /// touching it again, dropping any drawing still queued for it (for a context being
    /// destroyed, whose buffer the program may already have freed).
    pub fn abandon_external_buffer(&self) -> Result<(), ContextError> {
        self.with(|gl| gl.abandon_caller_memory())
    }

    /// A colour buffer as an image, top row first; `None` if the framebuffer lacks it.
    pub fn color_image(&self, buffer: ColorBufferId) -> Result<Option<image::RgbaImage>, ContextError> {
        self.with(|gl| {
            gl.flush_rendering();
            let (w, h) = (gl.fb.width(), gl.fb.height());
            let image = gl.fb.color(buffer)?;
            let mut pixels = Vec::with_capacity(w * h);
            for y in (0..h).rev() {
                image.extend_row(y, 0..w, &mut pixels);
            }
            let bytes = pixels.into_flattened();
            image::RgbaImage::from_raw(w as u32, h as u32, bytes)
        })
    }

    /// The colour buffer `glReadBuffer` selects (front for single-buffered contexts),
    /// as an image, top row first.
    pub fn read_image(&self) -> Result<image::RgbaImage, ContextError> {
        let id = self.with(|gl| gl.read_target().unwrap_or(ColorBufferId::Front))?;
        Ok(self.color_image(id)?.unwrap_or_default())
    }

    /// Saves `read_image` as a PNG file.
    pub fn save_png(&self, path: impl AsRef<std::path::Path>) -> Result<(), SavePngError> {
        self.read_image()?.save_with_format(path, image::ImageFormat::Png)?;
        Ok(())
    }
}

/// Why `save_png` failed.
#[derive(Debug, Error)]
pub enum SavePngError {
    #[error(transparent)]
    Context(#[from] ContextError),
    #[error(transparent)]
    Image(#[from] image::ImageError),
}

/// Runs `f` on the calling thread's current context; `None` if there is none (or it is
/// busy in an enclosing `with`). This is what every `gl::*` function does: a
/// thread-local lookup and the busy flag, no lock.
#[inline]
pub(crate) fn with_current<R>(f: impl FnOnce(&mut Gl) -> R) -> Option<R> {
    CURRENT.with(|c| {
        let binding = c.borrow();
        let inner = &binding.as_ref()?.inner;
        // SAFETY: the thread's current binding means the thread owns the context, and
        // the binding (borrowed) outlives the entry.
        let mut gl = unsafe { inner.enter() }?;
        Some(f(&mut gl))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_context_given_up_inside_with_is_released_when_with_ends() {
        let ctx = Context::builder(2, 2).build().unwrap();
        ctx.make_current().unwrap();
        // Inside the state the thread cannot release it: the entry does at its end.
        ctx.with(|_| Context::release_current()).unwrap();
        assert!(!ctx.is_current() && Context::current().is_none());
        let other = ctx.clone();
        std::thread::spawn(move || {
            other.make_current().unwrap();
            Context::release_current();
        })
        .join()
        .unwrap();
        // Given up and taken back inside one `with`: still current, nothing released.
        ctx.make_current().unwrap();
        ctx.with(|_| {
            Context::release_current();
            ctx.make_current().unwrap();
        })
        .unwrap();
        assert!(ctx.is_current() && Context::current().is_some_and(|c| c.same_as(&ctx)));
        let other = ctx.clone();
        let elsewhere = std::thread::spawn(move || other.make_current()).join().unwrap();
        assert_eq!(elsewhere, Err(ContextError::CurrentElsewhere));
        Context::release_current();
    }

    #[test]
    fn a_gl_call_inside_with_of_the_current_context_is_refused() {
        let ctx = Context::builder(2, 2).build().unwrap();
        ctx.make_current().unwrap();
        assert_eq!(ctx.with(|_| with_current(|_| 1)).unwrap(), None);
        assert_eq!(with_current(|_| 1), Some(1));
        Context::release_current();
    }
}
