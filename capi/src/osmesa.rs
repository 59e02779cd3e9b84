//! The OSMesa-compatible context API: rendering into memory the application owns.
//!
//! An `OSMesaContext` handle is the address of an [`OsMesaRecord`] registered in a table
//! of live handles (`handles`), looked up on every call and never dereferenced. The
//! record keeps, next to the `minigl::Context`, what OSMesa adds on top of a context: the
//! colour format chosen at creation and the *surface* — the caller's buffer, its pixel
//! type, size, row length and row order, as the last `OSMesaMakeCurrent` and
//! `OSMesaPixelStore` set them. The surface sits behind a mutex; the lock order is the
//! surface, then the context's state (never the reverse).
//!
//! Rendering model. An `OSMESA_RGBA` or `OSMESA_BGRA` / `GL_UNSIGNED_BYTE` buffer, in
//! either row order (`OSMESA_Y_UP`) and with any `OSMESA_ROW_LENGTH`, is the context's
//! colour buffer itself: the pipeline renders straight into the caller's memory (never
//! touching the padding past each row's end), nothing is copied at flush points, and a
//! newly bound buffer's contents are the colour buffer's (as classic Mesa's OSMesa
//! rendered). The other formats (`OSMESA_ARGB`, `OSMESA_RGB`, `OSMESA_BGR`,
//! `OSMESA_RGB_565`) are rendered into the context's own single-buffered RGBA8
//! framebuffer and converted into the caller's buffer at every flush point (`glFlush`,
//! `glFinish`, release, switching contexts), as Mesa's gallium OSMesa
//! (`src/gallium/frontends/osmesa/osmesa.c`) does for every format; re-binding the same
//! buffer in another layout (`OSMesaPixelStore`) keeps the image. With `OSMESA_Y_UP`
//! (the default) the first row in memory is the bottom row.
//!
//! Behaviour follows Mesa's where it is defined; where Mesa would crash (a null handle,
//! no current context, a null output pointer) minigl does nothing, writes zeros or
//! returns `GL_FALSE` instead. Differences are noted at each function.

use crate::exports;
use crate::handles::HandleTable;
use minigl::gl::types::*;
use minigl::pipeline::framebuffer::MAX_DIMENSION;
use minigl::{Context, ExternalBuffer, ExternalFormat, GlError};
use std::ffi::{CStr, c_char, c_int, c_uint, c_void};
use std::sync::{Arc, Mutex, MutexGuard};

// The constants of Mesa's GL/osmesa.h (API version 11.2).
pub const OSMESA_MAJOR_VERSION: c_int = 11;
pub const OSMESA_MINOR_VERSION: c_int = 2;
pub const OSMESA_PATCH_VERSION: c_int = 0;

pub const OSMESA_COLOR_INDEX: GLenum = minigl::gl::COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = minigl::gl::RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = minigl::gl::RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;

pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;

pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
/// Also the attribute-list key for the colour format.
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;

pub const OSMESA_DEPTH_BITS: c_int = 0x30;
pub const OSMESA_STENCIL_BITS: c_int = 0x31;
pub const OSMESA_ACCUM_BITS: c_int = 0x32;
pub const OSMESA_PROFILE: c_int = 0x33;
pub const OSMESA_CORE_PROFILE: c_int = 0x34;
pub const OSMESA_COMPAT_PROFILE: c_int = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;

/// The C handle type.
pub type OSMesaContext = *mut OsMesaRecord;
/// `OSMesaGetProcAddress`'s result: a function pointer to cast to the real type, or null.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// The caller's buffer: an address minigl never dereferences itself (it hands it to
/// `ExternalBuffer`, whose contract the caller's `OSMesaMakeCurrent` promise meets).
#[derive(Debug, Clone, Copy)]
struct CallerMemory(*mut c_void);

// SAFETY: the address is only handed back to C or to `ExternalBuffer::new`; moving it
// between threads moves no data.
unsafe impl Send for CallerMemory {}

/// What `OSMesaMakeCurrent` and `OSMesaPixelStore` set.
#[derive(Debug)]
struct Surface {
    /// Null until the first successful `OSMesaMakeCurrent`.
    buffer: CallerMemory,
    /// `GL_UNSIGNED_BYTE` or `GL_UNSIGNED_SHORT_5_6_5`; 0 before the first bind.
    pixel_type: GLenum,
    width: usize,
    height: usize,
    /// `OSMESA_ROW_LENGTH`: pixels per row in the caller's buffer, 0 for "the width".
    row_length: usize,
    /// `OSMESA_Y_UP`: the first row in memory is the bottom row.
    y_up: bool,
}

impl Surface {
    fn is_bound(&self) -> bool {
        !self.buffer.0.is_null()
    }
}

/// One OSMesa context: the minigl context and its OSMesa surface.
pub struct OsMesaRecord {
    context: Context,
    /// The `OSMESA_*` colour format asked for at creation.
    format: GLenum,
    surface: Mutex<Surface>,
}

impl OsMesaRecord {
    fn surface(&self) -> MutexGuard<'_, Surface> {
        self.surface.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Attaches the surface's buffer to the context with the surface's layout.
    fn attach(&self, surface: &Surface, format: ExternalFormat) -> bool {
        // A row length below the width cannot describe a buffer of non-overlapping rows;
        // the width is used then (the caller's buffer holds at least width × height
        // pixels, the documented minimum).
        let row_length = surface.row_length.max(surface.width);
        // SAFETY: `OSMesaMakeCurrent`'s contract: the caller's buffer holds `height` rows
        // of `row_length` pixels of the format, and stays valid while it is bound (it is
        // detached before the record goes away, see `OSMesaDestroyContext`).
        let buffer = unsafe {
            ExternalBuffer::new(
                surface.buffer.0 as *mut u8,
                format,
                surface.width,
                surface.height,
                row_length,
                surface.y_up,
            )
        };
        self.context.set_external_buffer(Some(buffer)).is_ok()
    }
}

static CONTEXTS: HandleTable<OsMesaRecord> = HandleTable::new();

/// The OSMesa context current on the calling thread (none if the thread's current
/// context is an `mgl` context or none at all).
fn current_record() -> Option<Arc<OsMesaRecord>> {
    let current = Context::current()?;
    let handle = CONTEXTS.find(|r| r.context.same_as(&current))?;
    CONTEXTS.get(handle)
}

/// The caller-memory format of an OSMesa format with a pixel type (Mesa's
/// `osmesa_choose_format`; minigl's colour buffers are 8 bits per channel, so of Mesa's
/// types only `GL_UNSIGNED_BYTE`, and `GL_UNSIGNED_SHORT_5_6_5` for 565, are supported).
/// `OSMESA_BGR`, which gallium Mesa lacks, is supported as classic Mesa did.
fn external_format(format: GLenum, pixel_type: GLenum) -> Option<ExternalFormat> {
    use minigl::gl::{UNSIGNED_BYTE, UNSIGNED_SHORT_5_6_5};
    match (format, pixel_type) {
        (OSMESA_RGBA, UNSIGNED_BYTE) => Some(ExternalFormat::Rgba),
        (OSMESA_BGRA, UNSIGNED_BYTE) => Some(ExternalFormat::Bgra),
        (OSMESA_ARGB, UNSIGNED_BYTE) => Some(ExternalFormat::Argb),
        (OSMESA_RGB, UNSIGNED_BYTE) => Some(ExternalFormat::Rgb),
        (OSMESA_BGR, UNSIGNED_BYTE) => Some(ExternalFormat::Bgr),
        (OSMESA_RGB_565, UNSIGNED_SHORT_5_6_5) => Some(ExternalFormat::Rgb565),
        _ => None,
    }
}

/// The attributes of `OSMesaCreateContextAttribs`, with Mesa's defaults.
#[derive(Debug, Clone, Copy)]
struct Attributes {
    format: GLenum,
    depth_bits: c_int,
    stencil_bits: c_int,
    /// Any positive count asks for a 16-bit accumulation buffer.
    accum_bits: c_int,
    core_profile: bool,
    version: (c_int, c_int),
}

impl Default for Attributes {
    fn default() -> Self {
        Attributes {
            format: OSMESA_RGBA,
            depth_bits: 0,
            stencil_bits: 0,
            accum_bits: 0,
            core_profile: false,
            version: (1, 0),
        }
    }
}

/// Parses a 0-terminated (key, value) list as Mesa does: an unknown key, an unknown
/// format or profile, negative bit counts or a version below 1.0 fail (`None`).
///
/// # Safety
/// `list` must be null (the empty list, as EGL and GLX treat it) or point to pairs up to
/// and including a 0 key.
unsafe fn parse_attributes(list: *const c_int) -> Option<Attributes> {
    let mut a = Attributes::default();
    if list.is_null() {
        return Some(a);
    }
    let mut i = 0;
    loop {
        // SAFETY: the caller's contract: every key up to the terminating 0 is followed by
        // its value.
        let key = unsafe { *list.add(i) };
        if key == 0 {
            return Some(a);
        }
        let value = unsafe { *list.add(i + 1) };
        match key {
            OSMESA_FORMAT => {
                let format = value as GLenum;
                match format {
                    OSMESA_COLOR_INDEX | OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB
                    | OSMESA_BGR | OSMESA_RGB_565 => a.format = format,
                    _ => return None,
                }
            }
            OSMESA_DEPTH_BITS if value >= 0 => a.depth_bits = value,
            OSMESA_STENCIL_BITS if value >= 0 => a.stencil_bits = value,
            OSMESA_ACCUM_BITS if value >= 0 => a.accum_bits = value,
            OSMESA_PROFILE if value == OSMESA_CORE_PROFILE || value == OSMESA_COMPAT_PROFILE => {
                a.core_profile = value == OSMESA_CORE_PROFILE
            }
            OSMESA_CONTEXT_MAJOR_VERSION if value >= 1 => a.version.0 = value,
            OSMESA_CONTEXT_MINOR_VERSION if value >= 0 => a.version.1 = value,
            _ => return None,
        }
        i += 2;
    }
}

/// Mesa's choice of depth/stencil buffer from the bits asked for (gallium
/// `OSMesaCreateContextAttribs`): depth and stencil → Z24S8; stencil alone → S8; depth
/// ≥ 24 → Z24; depth ≥ 16 → Z16; fewer depth bits → none. Returns minigl's
/// `(depth_bits, stencil_bits)`.
fn depth_stencil_bits(depth: c_int, stencil: c_int) -> (u8, u8) {
    if depth > 0 && stencil > 0 {
        (24, 8)
    } else if stencil > 0 {
        (0, 8)
    } else if depth >= 24 {
        (24, 0)
    } else if depth >= 16 {
        (16, 0)
    } else {
        (0, 0)
    }
}

/// The `major.minor` a context's `GL_VERSION` string starts with.
fn context_version(context: &Context) -> Option<(c_int, c_int)> {
    let version = context.with(|gl| gl.get_string(minigl::gl::VERSION)).ok()??;
    let number = version.split([' ', '\0']).next()?;
    let mut parts = number.split('.');
    Some((parts.next()?.parse().ok()?, parts.next()?.parse().ok()?))
}

fn create_context(a: Attributes, share: OSMesaContext) -> OSMesaContext {
    // minigl is a compatibility-profile implementation only.
    if a.core_profile {
        return std::ptr::null_mut();
    }
    let (depth_bits, stencil_bits) = depth_stencil_bits(a.depth_bits, a.stencil_bits);
    // Any accumulation bits ask for minigl's one accumulation format, 16 bits per
    // component (Mesa's gallium OSMesa uses 16-bit signed normalized components too).
    let accum_bits = if a.accum_bits > 0 { 16 } else { 0 };
    let mut builder = Context::builder(0, 0).depth_stencil(depth_bits, stencil_bits).accum_bits(accum_bits);
    if !share.is_null() {
        let Some(other) = CONTEXTS.get(share) else { return std::ptr::null_mut() };
        builder = builder.share_with(&other.context);
    }
    let Ok(context) = builder.build() else { return std::ptr::null_mut() };
    // Mesa returns a context of at least the version asked for, or fails.
    match context_version(&context) {
        Some(version) if a.version <= version => {}
        _ => return std::ptr::null_mut(),
    }
    CONTEXTS.insert(OsMesaRecord {
        context,
        format: a.format,
        surface: Mutex::new(Surface {
            buffer: CallerMemory(std::ptr::null_mut()),
            pixel_type: 0,
            width: 0,
            height: 0,
            row_length: 0,
            y_up: true,
        }),
    })
}

/// Writes `value` through `out` unless it is null.
///
/// # Safety
/// A non-null `out` must be valid for one write.
unsafe fn put<T>(out: *mut T, value: T) {
    if !out.is_null() {
        // SAFETY: the caller's contract.
        unsafe { out.write(value) }
    }
}

exports! {
    table OSMESA_PROCS;

    /// A context in `format` with Mesa's default buffers: 24 depth bits, 8 stencil bits,
    /// no accumulation buffer (gallium Mesa calls `OSMesaCreateContextExt(format, 24, 8,
    /// 0, sharelist)`).
    fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
        unsafe { OSMesaCreateContextExt(format, 24, 8, 0, sharelist) }
    }

    /// A context with the depth, stencil and accumulation bits asked for, chosen as Mesa
    /// chooses buffer formats (see `depth_stencil_bits`); any accumulation bits give a
    /// 16-bit accumulation buffer.
    fn OSMesaCreateContextExt(format: GLenum, depthBits: GLint, stencilBits: GLint, accumBits: GLint, sharelist: OSMesaContext) -> OSMesaContext {
        let list = [
            OSMESA_FORMAT, format as c_int,
            OSMESA_DEPTH_BITS, depthBits,
            OSMESA_STENCIL_BITS, stencilBits,
            OSMESA_ACCUM_BITS, accumBits,
            0,
        ];
        unsafe { OSMesaCreateContextAttribs(list.as_ptr(), sharelist) }
    }

    /// A context from a 0-terminated attribute list (null: all defaults). Fails (null)
    /// for an unknown attribute or value, the core profile (minigl is compatibility
    /// only), or a version above minigl's `GL_VERSION`.
    fn OSMesaCreateContextAttribs(attribList: *const c_int, sharelist: OSMesaContext) -> OSMesaContext {
        match unsafe { parse_attributes(attribList) } {
            Some(a) => create_context(a, sharelist),
            None => std::ptr::null_mut(),
        }
    }

    /// Destroys a context. Its buffer is detached first, without a last copy into it:
    /// programs commonly free the buffer before destroying the context (Mesa's
    /// `osdemo.c` does). If it is current on this thread it is released; if it is
    /// current on another thread, that thread keeps a working context until it releases
    /// it, but its `OSMesaGetCurrentContext` no longer names it.
    fn OSMesaDestroyContext(ctx: OSMesaContext) {
        let Some(record) = CONTEXTS.remove(ctx) else { return };
        let _surface = record.surface();
        if record.context.abandon_external_buffer().is_ok() && record.context.is_current() {
            Context::release_current();
        }
    }

    /// Binds `buffer` (width × height pixels of `type`) to `ctx` and makes it current on
    /// the calling thread; `OSMesaMakeCurrent(NULL, NULL, ...)` releases the thread's
    /// context. `GL_FALSE`, changing nothing, for: an invalid context, a null buffer,
    /// width or height below 1 or above `OSMESA_MAX_WIDTH`/`HEIGHT`, a type the format
    /// does not take (`GL_UNSIGNED_BYTE`; `GL_UNSIGNED_SHORT_5_6_5` for
    /// `OSMESA_RGB_565`), or a context current on another thread. A new size reallocates
    /// the framebuffer (its contents start cleared to zero); the first size sets the
    /// viewport and scissor box.
    fn OSMesaMakeCurrent(ctx: OSMesaContext, buffer: *mut c_void, type_: GLenum, width: GLsizei, height: GLsizei) -> GLboolean {
        if ctx.is_null() && buffer.is_null() {
            Context::release_current();
            return minigl::gl::TRUE;
        }
        let Some(record) = CONTEXTS.get(ctx) else { return minigl::gl::FALSE };
        let Some(format) = external_format(record.format, type_) else { return minigl::gl::FALSE };
        let max = MAX_DIMENSION as GLsizei;
        if buffer.is_null() || !(1..=max).contains(&width) || !(1..=max).contains(&height) {
            return minigl::gl::FALSE;
        }
        let mut surface = record.surface();
        if record.context.make_current().is_err() {
            return minigl::gl::FALSE;
        }
        let (width, height) = (width as usize, height as usize);
        if record.context.resize(width, height).is_err() {
            // Out of memory: leave the thread without a half-bound context.
            let _ = record.context.set_external_buffer(None);
            Context::release_current();
            surface.buffer = CallerMemory(std::ptr::null_mut());
            return minigl::gl::FALSE;
        }
        surface.buffer = CallerMemory(buffer);
        surface.pixel_type = type_;
        surface.width = width;
        surface.height = height;
        record.attach(&surface, format) as GLboolean
    }

    /// The calling thread's current OSMesa context, or null.
    fn OSMesaGetCurrentContext() -> OSMesaContext {
        let Some(current) = Context::current() else { return std::ptr::null_mut() };
        CONTEXTS.find(|r| r.context.same_as(&current)).unwrap_or(std::ptr::null_mut())
    }

    /// Sets `OSMESA_ROW_LENGTH` (pixels per row of the caller's buffer, 0 = the width) or
    /// `OSMESA_Y_UP` (non-zero: bottom row first) of the current context and re-attaches
    /// its buffer with the new layout. As classic Mesa: a negative row length is
    /// `GL_INVALID_VALUE`, another `pname` is `GL_INVALID_ENUM`. No current context: no
    /// effect.
    fn OSMesaPixelStore(pname: GLint, value: GLint) {
        let Some(record) = current_record() else { return };
        let mut surface = record.surface();
        match pname {
            OSMESA_ROW_LENGTH if value < 0 => {
                let error = GlError::invalid_value("OSMesaPixelStore", format!("row length {value} is negative"));
                let _ = record.context.record_error(error);
                return;
            }
            OSMESA_ROW_LENGTH => surface.row_length = value as usize,
            OSMESA_Y_UP => surface.y_up = value != 0,
            _ => {
                let error = GlError::invalid_enum("OSMesaPixelStore", "pname", pname as GLenum);
                let _ = record.context.record_error(error);
                return;
            }
        }
        let format = external_format(record.format, surface.pixel_type).filter(|_| surface.is_bound());
        if let Some(format) = format {
            record.attach(&surface, format);
        }
    }

    /// OSMesa state of the current context: `OSMESA_WIDTH`, `HEIGHT` (0 before the first
    /// bind), `FORMAT`, `TYPE`, `ROW_LENGTH` (as set: 0 by default), `Y_UP`, and
    /// `OSMESA_MAX_WIDTH`/`MAX_HEIGHT` (with or without a context). Without a current
    /// context the context-dependent values are 0; an unknown `pname` or a null `value`
    /// writes nothing.
    fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
        if matches!(pname, OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT) {
            return unsafe { put(value, MAX_DIMENSION as GLint) };
        }
        let record = current_record();
        let surface = record.as_ref().map(|r| r.surface());
        let field = |f: fn(&OsMesaRecord, &Surface) -> GLint| match (&record, &surface) {
            (Some(r), Some(s)) => f(r, s),
            _ => 0,
        };
        let v = match pname {
            OSMESA_WIDTH => field(|_, s| s.width as GLint),
            OSMESA_HEIGHT => field(|_, s| s.height as GLint),
            OSMESA_FORMAT => field(|r, _| r.format as GLint),
            OSMESA_TYPE => field(|_, s| s.pixel_type as GLint),
            OSMESA_ROW_LENGTH => field(|_, s| s.row_length as GLint),
            OSMESA_Y_UP => field(|_, s| s.y_up as GLint),
            _ => return,
        };
        unsafe { put(value, v) }
    }

    /// The depth buffer of `c`: minigl keeps one `u32` per pixel, the depth value in its
    /// low `GL_DEPTH_BITS` bits and the stencil value (if any) in its top byte, bottom
    /// row first — Mesa's `Z24_UNORM_S8_UINT` layout — so `bytesPerValue` is 4. `GL_FALSE` and zeros if the context has no depth buffer, was
    /// never bound to a buffer, or is current on another thread.
    ///
    /// The pointer is into the framebuffer's own depth storage (Mesa hands out a copy it
    /// refreshes at flush points; this call is a flush point, so the values are complete
    /// now and stay current at every later flush). It stays valid until the framebuffer
    /// is reallocated — an `OSMesaMakeCurrent` with a different size — or the context is
    /// destroyed. Reading it while another thread renders with the context is a race.
    fn OSMesaGetDepthBuffer(c: OSMesaContext, width: *mut GLint, height: *mut GLint, bytesPerValue: *mut GLint, buffer: *mut *mut c_void) -> GLboolean {
        let depth = CONTEXTS.get(c).filter(|r| r.surface().is_bound()).and_then(|r| {
            r.context
                .with(|gl| {
                    gl.finish();
                    let fb = gl.framebuffer();
                    let depth = fb.depth_stencil.as_ref().filter(|d| d.has_depth())?;
                    Some((depth.words.as_ptr() as *mut c_void, fb.width(), fb.height()))
                })
                .ok()
                .flatten()
        });
        let (pointer, w, h, bytes, ok) = match depth {
            Some((p, w, h)) => (p, w as GLint, h as GLint, 4, minigl::gl::TRUE),
            None => (std::ptr::null_mut(), 0, 0, 0, minigl::gl::FALSE),
        };
        unsafe {
            put(width, w);
            put(height, h);
            put(bytesPerValue, bytes);
            put(buffer, pointer);
        }
        ok
    }

    /// The caller's buffer bound to `c`, its size and the context's format. `GL_FALSE`
    /// and zeros before the first `OSMesaMakeCurrent` (as Mesa) or for an invalid
    /// context. Null output pointers are skipped.
    fn OSMesaGetColorBuffer(c: OSMesaContext, width: *mut GLint, height: *mut GLint, format: *mut GLint, buffer: *mut *mut c_void) -> GLboolean {
        let bound = CONTEXTS.get(c).and_then(|r| {
            let s = r.surface();
            s.is_bound().then(|| (s.width as GLint, s.height as GLint, r.format as GLint, s.buffer.0))
        });
        let (w, h, f, p, ok) = match bound {
            Some((w, h, f, p)) => (w, h, f, p, minigl::gl::TRUE),
            None => (0, 0, 0, std::ptr::null_mut(), minigl::gl::FALSE),
        };
        unsafe {
            put(width, w);
            put(height, h);
            put(format, f);
            put(buffer, p);
        }
        ok
    }

    /// Any function the library exports — `gl*`, `OSMesa*` (as Mesa's lookup includes
    /// its own functions) and `mgl*` — by name, or null.
    fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
        if funcName.is_null() {
            return None;
        }
        // SAFETY: a non-null name is a NUL-terminated string (the C contract).
        let name = unsafe { CStr::from_ptr(funcName) };
        crate::find_proc(name.to_bytes())
    }

    /// Accepted. Mesa toggles `GL_CLAMP_FRAGMENT_COLOR`; minigl's colour buffers are 8-bit
    /// normalized, where fragment colours are always clamped.
    fn OSMesaColorClamp(enable: GLboolean) {
        let _ = enable;
    }

    /// Accepted and ignored: minigl has no post-processing filters.
    fn OSMesaPostprocess(osmesa: OSMesaContext, filter: *const c_char, enable_value: c_uint) {
        let _ = (osmesa, filter, enable_value);
    }
}
