//! The GL-named layer: `gl::ClearColor(…)`, `gl::TRIANGLES`, with the names and argument
//! types of the `gl` crate, acting on the calling thread's current context.
//!
//! With no current context a command does nothing and returns its zero value. Commands
//! that take raw pointers are `unsafe fn` (the pointer must be valid for what GL will
//! read or write); the others are safe. A null pointer where GL needs memory is
//! `GL_INVALID_VALUE`, never a dereference. Callers who avoid thread-locals use
//! `Context::with` and the snake-case methods of [`Gl`](crate::Gl) instead.

#![allow(non_snake_case)]

use crate::api::immediate::{signed_to_float, unsigned_to_float};
use crate::context::with_current;
pub use crate::enums::*;
use crate::error::GlError;
use crate::types::*;
use std::ffi::c_void;

mod evaluators;
mod feedback;
pub use evaluators::*;
pub use feedback::*;

/// The GL scalar types, as `gl::types::GLenum` etc.
pub mod types {
    pub use crate::types::*;
}

#[inline]
fn current<R: Default>(f: impl FnOnce(&mut crate::Gl) -> R) -> R {
    with_current(f).unwrap_or_default()
}

/// Builds a slice over C memory of `len` elements, or `None` for a null pointer when
/// memory is needed (the caller records `GL_INVALID_VALUE`).
///
/// # Safety
/// A non-null `ptr` must be valid for `len` elements.
unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize) -> Option<&'a mut [T]> {
    if len == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
    }
}

/// # Safety
/// A non-null `ptr` must be valid for `len` elements.
unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Option<&'a [T]> {
    if len == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(ptr, len) })
    }
}

fn null_pointer(gl: &mut crate::Gl, call: &'static str, arg: &'static str) {
    gl.errors.record(GlError::invalid_value(call, format!("{arg} is a null pointer")));
}

/// Safe commands: one line each, forwarding to the `Gl` method of the same name.
macro_rules! commands {
    ($( fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)? = $method:ident; )*) => {
        $(
            #[doc = concat!("`gl", stringify!($name), "` on the current context.")]
            #[inline]
            #[allow(clippy::too_many_arguments)]
            pub fn $name($($arg: $ty),*) $(-> $ret)? {
                current(|gl| gl.$method($($arg),*))
            }
        )*
    };
}

commands! {
    fn GetError() -> GLenum = get_error;
    fn Enable(cap: GLenum) = enable;
    fn Disable(cap: GLenum) = disable;
    fn IsEnabled(cap: GLenum) -> GLboolean = is_enabled;
    fn Hint(target: GLenum, mode: GLenum) = hint;
    fn Flush() = flush;
    fn Finish() = finish;
    fn ClearColor(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) = clear_color;
    fn ClearDepth(depth: GLdouble) = clear_depth;
    fn ClearStencil(s: GLint) = clear_stencil;
    fn ClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) = clear_accum;
    fn Accum(op: GLenum, value: GLfloat) = accum;
    fn Clear(mask: GLbitfield) = clear;
    fn ColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) = color_mask;
    fn DepthMask(flag: GLboolean) = depth_mask;
    fn StencilMask(mask: GLuint) = stencil_mask;
    fn StencilMaskSeparate(face: GLenum, mask: GLuint) = stencil_mask_separate;
    fn Viewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) = viewport;
    fn DepthRange(near: GLdouble, far: GLdouble) = depth_range;
    fn Scissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) = scissor;
    // Per-fragment operations (GL 2.1 §4.1).
    fn AlphaFunc(func: GLenum, reference: GLfloat) = alpha_func;
    fn StencilFunc(func: GLenum, reference: GLint, mask: GLuint) = stencil_func;
    fn StencilFuncSeparate(face: GLenum, func: GLenum, reference: GLint, mask: GLuint) = stencil_func_separate;
    fn StencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) = stencil_op;
    fn StencilOpSeparate(face: GLenum, fail: GLenum, zfail: GLenum, zpass: GLenum) = stencil_op_separate;
    fn DepthFunc(func: GLenum) = depth_func;
    fn BlendFunc(sfactor: GLenum, dfactor: GLenum) = blend_func;
    fn BlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) = blend_func_separate;
    fn BlendEquation(mode: GLenum) = blend_equation;
    fn BlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) = blend_equation_separate;
    fn BlendColor(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) = blend_color;
    fn LogicOp(opcode: GLenum) = logic_op;
    fn DrawBuffer(mode: GLenum) = draw_buffer;
    fn ReadBuffer(mode: GLenum) = read_buffer;
    fn PushAttrib(mask: GLbitfield) = push_attrib;
    fn PopAttrib() = pop_attrib;
    fn PushClientAttrib(mask: GLbitfield) = push_client_attrib;
    fn PopClientAttrib() = pop_client_attrib;
    fn PixelStorei(pname: GLenum, param: GLint) = pixel_storei;
    fn PixelStoref(pname: GLenum, param: GLfloat) = pixel_storef;
    fn BindBuffer(target: GLenum, buffer: GLuint) = bind_buffer;
    fn IsBuffer(buffer: GLuint) -> GLboolean = is_buffer;
    fn MapBuffer(target: GLenum, access: GLenum) -> *mut c_void = map_buffer;
    fn UnmapBuffer(target: GLenum) -> GLboolean = unmap_buffer;
}

/// `glGetString`: a static NUL-terminated string, or null (and `GL_INVALID_ENUM`).
pub fn GetString(name: GLenum) -> *const GLubyte {
    current(|gl| gl.get_string(name).map(|s| s.as_ptr())).unwrap_or(std::ptr::null())
}

macro_rules! getters {
    ($($name:ident($ty:ty) = $write:ident, $call:literal;)*) => {
        $(
            #[doc = concat!("`", $call, "` on the current context.")]
            ///
            /// # Safety
            /// `data` must be valid for as many values as `pname` has.
            pub unsafe fn $name(pname: GLenum, data: *mut $ty) {
                current(|gl| {
                    let Some(value) = gl.query($call, pname) else { return };
                    // SAFETY: the caller's contract.
                    match unsafe { slice_mut(data, value.len()) } {
                        Some(out) => value.$write(out),
                        None => null_pointer(gl, $call, "data"),
                    }
                })
            }
        )*
    };
}

getters! {
    GetBooleanv(GLboolean) = write_booleans, "glGetBooleanv";
    GetIntegerv(GLint) = write_integers, "glGetIntegerv";
    GetFloatv(GLfloat) = write_floats, "glGetFloatv";
    GetDoublev(GLdouble) = write_doubles, "glGetDoublev";
}

fn count(n: GLsizei) -> usize {
    n.max(0) as usize
}

/// # Safety
/// `buffers` must be valid for `n` writes.
pub unsafe fn GenBuffers(n: GLsizei, buffers: *mut GLuint) {
    current(|gl| match unsafe { slice_mut(buffers, count(n)) } {
        Some(out) => gl.gen_buffers(n, out),
        None => null_pointer(gl, "glGenBuffers", "buffers"),
    })
}

/// # Safety
/// `buffers` must be valid for `n` reads.
pub unsafe fn DeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    current(|gl| match unsafe { slice(buffers, count(n)) } {
        Some(names) => gl.delete_buffers(n, names),
        None => null_pointer(gl, "glDeleteBuffers", "buffers"),
    })
}

/// # Safety
/// `data` must be null or valid for `size` reads.
pub unsafe fn BufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    current(|gl| {
        // A null pointer is legal: the store is allocated, its contents undefined.
        let bytes =
            if data.is_null() { None } else { unsafe { slice(data as *const u8, size.max(0) as usize) } };
        gl.buffer_data(target, size, bytes, usage)
    })
}

/// # Safety
/// `data` must be valid for `size` reads.
pub unsafe fn BufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    current(|gl| match unsafe { slice(data as *const u8, size.max(0) as usize) } {
        Some(bytes) => gl.buffer_sub_data(target, offset, size, bytes),
        None => null_pointer(gl, "glBufferSubData", "data"),
    })
}

/// # Safety
/// `data` must be valid for `size` writes.
pub unsafe fn GetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    current(|gl| match unsafe { slice_mut(data as *mut u8, size.max(0) as usize) } {
        Some(bytes) => gl.get_buffer_sub_data(target, offset, size, bytes),
        None => null_pointer(gl, "glGetBufferSubData", "data"),
    })
}

/// # Safety
/// `params` must be valid for one write.
pub unsafe fn GetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    current(|gl| match unsafe { slice_mut(params, 1) } {
        Some(out) => gl.get_buffer_parameteriv(target, pname, out),
        None => null_pointer(gl, "glGetBufferParameteriv", "params"),
    })
}

/// # Safety
/// `params` must be valid for one write.
pub unsafe fn GetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    current(|gl| match unsafe { slice_mut(params, 1) } {
        Some(out) => gl.get_buffer_pointerv(target, pname, out),
        None => null_pointer(gl, "glGetBufferPointerv", "params"),
    })
}

/// `glReadPixels`. With a buffer bound to `GL_PIXEL_PACK_BUFFER`, `pixels` is a byte
/// offset into it (GL 2.1 §4.3.5); otherwise client memory.
///
/// # Safety
/// Without a pack buffer, `pixels` must be valid for the writes the pack state implies.
pub unsafe fn ReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut c_void,
) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.read_pixels_raw(x, y, width, height, format, type_, pixels) })
}

// ---- Immediate mode and the current vertex attributes (GL 2.1 §2.6–2.7, §2.10) ----------
//
// Each family (`glColor3ub`, `glColor4sv`, …) is one row of `attributes!` below; the
// conversion to the `Gl` method's floats is written once per component type, in
// `Component` (GL 2.1 table 2.9).

/// A GL component type of the vertex attribute commands, with its two conversions to
/// float.
trait Component: Copy {
    /// The value as a float (positions, texture coordinates, fog coordinates, indices).
    fn plain(self) -> GLfloat;
    /// GL 2.1 table 2.9 (colours, normals): unsigned c of b bits → c / (2^b − 1),
    /// signed → (2c + 1) / (2^b − 1); floats unchanged.
    fn normalized(self) -> GLfloat;
}

macro_rules! components {
    ($($ty:ty: |$c:ident| $normalized:expr;)*) => {
        $(
            impl Component for $ty {
                #[inline]
                fn plain(self) -> GLfloat {
                    self as GLfloat
                }
                #[inline]
                fn normalized(self) -> GLfloat {
                    let $c = self;
                    $normalized
                }
            }
        )*
    };
}

components! {
    GLbyte: |c| signed_to_float(c.into(), 8);
    GLshort: |c| signed_to_float(c.into(), 16);
    GLint: |c| signed_to_float(c, 32);
    GLubyte: |c| unsigned_to_float(c.into(), u8::MAX.into());
    GLushort: |c| unsigned_to_float(c.into(), u16::MAX.into());
    GLuint: |c| unsigned_to_float(c, u32::MAX);
    GLfloat: |c| c;
    GLdouble: |c| c as GLfloat;
}

/// Reads `N` values from C memory, or `None` for a null pointer (the caller records
/// `GL_INVALID_VALUE`).
///
/// # Safety
/// A non-null `ptr` must be valid for `N` reads (it need not be aligned).
unsafe fn array<T: Copy, const N: usize>(ptr: *const T) -> Option<[T; N]> {
    // SAFETY: the caller's contract.
    (!ptr.is_null()).then(|| unsafe { ptr.cast::<[T; N]>().read_unaligned() })
}

/// Pads `v` into four components, taking the missing ones from `defaults`.
#[inline]
fn pad<const N: usize>(v: [GLfloat; N], defaults: [GLfloat; 4]) -> [GLfloat; 4] {
    let mut out = defaults;
    out[..N].copy_from_slice(&v);
    out
}

#[inline]
fn vertex<T: Component, const N: usize>(gl: &mut crate::Gl, v: [T; N]) {
    let [x, y, z, w] = pad(v.map(T::plain), [0.0, 0.0, 0.0, 1.0]);
    gl.vertex4f(x, y, z, w)
}

#[inline]
fn color<T: Component, const N: usize>(gl: &mut crate::Gl, v: [T; N]) {
    let [r, g, b, a] = pad(v.map(T::normalized), [0.0, 0.0, 0.0, 1.0]);
    gl.color4f(r, g, b, a)
}

#[inline]
fn secondary_color<T: Component>(gl: &mut crate::Gl, v: [T; 3]) {
    let [r, g, b] = v.map(T::normalized);
    gl.secondary_color3f(r, g, b)
}

#[inline]
fn normal<T: Component>(gl: &mut crate::Gl, v: [T; 3]) {
    let [x, y, z] = v.map(T::normalized);
    gl.normal3f(x, y, z)
}

#[inline]
fn tex_coord<T: Component, const N: usize>(gl: &mut crate::Gl, v: [T; N]) {
    let [s, t, r, q] = pad(v.map(T::plain), [0.0, 0.0, 0.0, 1.0]);
    gl.tex_coord4f(s, t, r, q)
}

#[inline]
fn multi_tex_coord<T: Component, const N: usize>(gl: &mut crate::Gl, target: GLenum, v: [T; N]) {
    let [s, t, r, q] = pad(v.map(T::plain), [0.0, 0.0, 0.0, 1.0]);
    gl.multi_tex_coord4f(target, s, t, r, q)
}

#[inline]
fn fog_coord<T: Component>(gl: &mut crate::Gl, [coord]: [T; 1]) {
    gl.fog_coordf(coord.plain())
}

#[inline]
fn index<T: Component>(gl: &mut crate::Gl, [c]: [T; 1]) {
    gl.indexf(c.plain())
}

/// Generates a scalar command and its `v` form from one row:
///
/// ```text
/// helper("what it sets") {
///     fn Color3ub([red, green, blue]: GLubyte), Color3ubv(v);
///     fn MultiTexCoord2s(target: GLenum, [s, t]: GLshort), MultiTexCoord2sv(v);
/// }
/// ```
///
/// Both call `helper(gl, leading args…, [components])`; the `v` form reads as many
/// components from its pointer as the scalar form takes, and a null pointer is
/// `GL_INVALID_VALUE`.
macro_rules! attributes {
    ($(
        $helper:ident($what:literal) {
            $(
                fn $name:ident($($lead:ident: $lty:ty,)* [$($arg:ident),+]: $ty:ty), $vname:ident($ptr:ident);
            )*
        }
    )*) => {
        $($(
            #[doc = concat!("`gl", stringify!($name), "` on the current context: ", $what, ".")]
            #[inline]
            pub fn $name($($lead: $lty,)* $($arg: $ty),+) {
                current(|gl| $helper(gl, $($lead,)* [$($arg),+]))
            }

            #[doc = concat!("`gl", stringify!($vname), "` on the current context: ", $what, ".")]
            ///
            /// # Safety
            #[doc = concat!("`", stringify!($ptr), "` must be null or valid for as many reads as `gl", stringify!($name), "` has components.")]
            pub unsafe fn $vname($($lead: $lty,)* $ptr: *const $ty) {
                const N: usize = [$(stringify!($arg)),+].len();
                current(|gl| match unsafe { array::<$ty, N>($ptr) } {
                    Some(v) => $helper(gl, $($lead,)* v),
                    None => null_pointer(gl, concat!("gl", stringify!($vname)), stringify!($ptr)),
                })
            }
        )*)*
    };
}

commands! {
    fn Begin(mode: GLenum) = begin;
    fn End() = end;
    fn ShadeModel(mode: GLenum) = shade_model;
    fn EdgeFlag(flag: GLboolean) = edge_flag;
}

attributes! {
    vertex("a vertex (z = 0 and w = 1 where not given)") {
        fn Vertex2s([x, y]: GLshort), Vertex2sv(v);
        fn Vertex2i([x, y]: GLint), Vertex2iv(v);
        fn Vertex2f([x, y]: GLfloat), Vertex2fv(v);
        fn Vertex2d([x, y]: GLdouble), Vertex2dv(v);
        fn Vertex3s([x, y, z]: GLshort), Vertex3sv(v);
        fn Vertex3i([x, y, z]: GLint), Vertex3iv(v);
        fn Vertex3f([x, y, z]: GLfloat), Vertex3fv(v);
        fn Vertex3d([x, y, z]: GLdouble), Vertex3dv(v);
        fn Vertex4s([x, y, z, w]: GLshort), Vertex4sv(v);
        fn Vertex4i([x, y, z, w]: GLint), Vertex4iv(v);
        fn Vertex4f([x, y, z, w]: GLfloat), Vertex4fv(v);
        fn Vertex4d([x, y, z, w]: GLdouble), Vertex4dv(v);
    }
    color("the current colour (integers normalised as table 2.9; alpha 1 where not given)") {
        fn Color3b([red, green, blue]: GLbyte), Color3bv(v);
        fn Color3s([red, green, blue]: GLshort), Color3sv(v);
        fn Color3i([red, green, blue]: GLint), Color3iv(v);
        fn Color3f([red, green, blue]: GLfloat), Color3fv(v);
        fn Color3d([red, green, blue]: GLdouble), Color3dv(v);
        fn Color3ub([red, green, blue]: GLubyte), Color3ubv(v);
        fn Color3us([red, green, blue]: GLushort), Color3usv(v);
        fn Color3ui([red, green, blue]: GLuint), Color3uiv(v);
        fn Color4b([red, green, blue, alpha]: GLbyte), Color4bv(v);
        fn Color4s([red, green, blue, alpha]: GLshort), Color4sv(v);
        fn Color4i([red, green, blue, alpha]: GLint), Color4iv(v);
        fn Color4f([red, green, blue, alpha]: GLfloat), Color4fv(v);
        fn Color4d([red, green, blue, alpha]: GLdouble), Color4dv(v);
        fn Color4ub([red, green, blue, alpha]: GLubyte), Color4ubv(v);
        fn Color4us([red, green, blue, alpha]: GLushort), Color4usv(v);
        fn Color4ui([red, green, blue, alpha]: GLuint), Color4uiv(v);
    }
    secondary_color("the current secondary colour, GL 1.4 (integers normalised as table 2.9)") {
        fn SecondaryColor3b([red, green, blue]: GLbyte), SecondaryColor3bv(v);
        fn SecondaryColor3s([red, green, blue]: GLshort), SecondaryColor3sv(v);
        fn SecondaryColor3i([red, green, blue]: GLint), SecondaryColor3iv(v);
        fn SecondaryColor3f([red, green, blue]: GLfloat), SecondaryColor3fv(v);
        fn SecondaryColor3d([red, green, blue]: GLdouble), SecondaryColor3dv(v);
        fn SecondaryColor3ub([red, green, blue]: GLubyte), SecondaryColor3ubv(v);
        fn SecondaryColor3us([red, green, blue]: GLushort), SecondaryColor3usv(v);
        fn SecondaryColor3ui([red, green, blue]: GLuint), SecondaryColor3uiv(v);
    }
    normal("the current normal (integers normalised as table 2.9)") {
        fn Normal3b([nx, ny, nz]: GLbyte), Normal3bv(v);
        fn Normal3s([nx, ny, nz]: GLshort), Normal3sv(v);
        fn Normal3i([nx, ny, nz]: GLint), Normal3iv(v);
        fn Normal3f([nx, ny, nz]: GLfloat), Normal3fv(v);
        fn Normal3d([nx, ny, nz]: GLdouble), Normal3dv(v);
    }
    tex_coord("texture unit 0's current coordinates (t, r = 0 and q = 1 where not given)") {
        fn TexCoord1s([s]: GLshort), TexCoord1sv(v);
        fn TexCoord1i([s]: GLint), TexCoord1iv(v);
        fn TexCoord1f([s]: GLfloat), TexCoord1fv(v);
        fn TexCoord1d([s]: GLdouble), TexCoord1dv(v);
        fn TexCoord2s([s, t]: GLshort), TexCoord2sv(v);
        fn TexCoord2i([s, t]: GLint), TexCoord2iv(v);
        fn TexCoord2f([s, t]: GLfloat), TexCoord2fv(v);
        fn TexCoord2d([s, t]: GLdouble), TexCoord2dv(v);
        fn TexCoord3s([s, t, r]: GLshort), TexCoord3sv(v);
        fn TexCoord3i([s, t, r]: GLint), TexCoord3iv(v);
        fn TexCoord3f([s, t, r]: GLfloat), TexCoord3fv(v);
        fn TexCoord3d([s, t, r]: GLdouble), TexCoord3dv(v);
        fn TexCoord4s([s, t, r, q]: GLshort), TexCoord4sv(v);
        fn TexCoord4i([s, t, r, q]: GLint), TexCoord4iv(v);
        fn TexCoord4f([s, t, r, q]: GLfloat), TexCoord4fv(v);
        fn TexCoord4d([s, t, r, q]: GLdouble), TexCoord4dv(v);
    }
    multi_tex_coord("unit `target`'s current texture coordinates, GL 1.3 (t, r = 0 and q = 1 where not given)") {
        fn MultiTexCoord1s(target: GLenum, [s]: GLshort), MultiTexCoord1sv(v);
        fn MultiTexCoord1i(target: GLenum, [s]: GLint), MultiTexCoord1iv(v);
        fn MultiTexCoord1f(target: GLenum, [s]: GLfloat), MultiTexCoord1fv(v);
        fn MultiTexCoord1d(target: GLenum, [s]: GLdouble), MultiTexCoord1dv(v);
        fn MultiTexCoord2s(target: GLenum, [s, t]: GLshort), MultiTexCoord2sv(v);
        fn MultiTexCoord2i(target: GLenum, [s, t]: GLint), MultiTexCoord2iv(v);
        fn MultiTexCoord2f(target: GLenum, [s, t]: GLfloat), MultiTexCoord2fv(v);
        fn MultiTexCoord2d(target: GLenum, [s, t]: GLdouble), MultiTexCoord2dv(v);
        fn MultiTexCoord3s(target: GLenum, [s, t, r]: GLshort), MultiTexCoord3sv(v);
        fn MultiTexCoord3i(target: GLenum, [s, t, r]: GLint), MultiTexCoord3iv(v);
        fn MultiTexCoord3f(target: GLenum, [s, t, r]: GLfloat), MultiTexCoord3fv(v);
        fn MultiTexCoord3d(target: GLenum, [s, t, r]: GLdouble), MultiTexCoord3dv(v);
        fn MultiTexCoord4s(target: GLenum, [s, t, r, q]: GLshort), MultiTexCoord4sv(v);
        fn MultiTexCoord4i(target: GLenum, [s, t, r, q]: GLint), MultiTexCoord4iv(v);
        fn MultiTexCoord4f(target: GLenum, [s, t, r, q]: GLfloat), MultiTexCoord4fv(v);
        fn MultiTexCoord4d(target: GLenum, [s, t, r, q]: GLdouble), MultiTexCoord4dv(v);
    }
    fog_coord("the current fog coordinate, GL 1.4") {
        fn FogCoordf([coord]: GLfloat), FogCoordfv(coord);
        fn FogCoordd([coord]: GLdouble), FogCoorddv(coord);
    }
    index("the current colour index (stored; minigl has no colour index mode)") {
        fn Indexs([c]: GLshort), Indexsv(c);
        fn Indexi([c]: GLint), Indexiv(c);
        fn Indexf([c]: GLfloat), Indexfv(c);
        fn Indexd([c]: GLdouble), Indexdv(c);
        fn Indexub([c]: GLubyte), Indexubv(c);
    }
}

/// `glEdgeFlagv` on the current context.
///
/// # Safety
/// `flag` must be null or valid for one read.
pub unsafe fn EdgeFlagv(flag: *const GLboolean) {
    current(|gl| match unsafe { array::<GLboolean, 1>(flag) } {
        Some([flag]) => gl.edge_flag(flag),
        None => null_pointer(gl, "glEdgeFlagv", "flag"),
    })
}

/// Generates `glRect{s,i,f,d}` and `glRect{s,i,f,d}v` (GL 2.1 §2.10), converting the
/// corners to float.
macro_rules! rects {
    ($($name:ident, $vname:ident: $ty:ty;)*) => {
        $(
            #[doc = concat!("`gl", stringify!($name), "` on the current context: the rectangle with corners (x1, y1) and (x2, y2).")]
            #[inline]
            pub fn $name(x1: $ty, y1: $ty, x2: $ty, y2: $ty) {
                current(|gl| gl.rectf(x1.plain(), y1.plain(), x2.plain(), y2.plain()))
            }

            #[doc = concat!("`gl", stringify!($vname), "` on the current context: the rectangle with corners `v1` and `v2`.")]
            ///
            /// # Safety
            /// `v1` and `v2` must each be null or valid for two reads.
            pub unsafe fn $vname(v1: *const $ty, v2: *const $ty) {
                current(|gl| match unsafe { (array::<$ty, 2>(v1), array::<$ty, 2>(v2)) } {
                    (Some([x1, y1]), Some([x2, y2])) => gl.rectf(x1.plain(), y1.plain(), x2.plain(), y2.plain()),
                    (None, _) => null_pointer(gl, concat!("gl", stringify!($vname)), "v1"),
                    (_, None) => null_pointer(gl, concat!("gl", stringify!($vname)), "v2"),
                })
            }
        )*
    };
}

rects! {
    Rects, Rectsv: GLshort;
    Recti, Rectiv: GLint;
    Rectf, Rectfv: GLfloat;
    Rectd, Rectdv: GLdouble;
}

// ---- Polygon rasterization (GL 2.1 §3.5) --------------------------------------------------

commands! {
    fn FrontFace(mode: GLenum) = front_face;
    fn CullFace(mode: GLenum) = cull_face;
    fn PolygonMode(face: GLenum, mode: GLenum) = polygon_mode;
    fn PolygonOffset(factor: GLfloat, units: GLfloat) = polygon_offset;
}

/// `glPolygonStipple` on the current context: the 32 × 32 bitmap `mask`, laid out by the
/// unpack modes; with a buffer bound to `GL_PIXEL_UNPACK_BUFFER`, `mask` is a byte offset
/// into it (GL 2.1 §4.3.5).
///
/// # Safety
/// Without an unpack buffer, `mask` must be null or valid for the reads the unpack modes
/// imply.
pub unsafe fn PolygonStipple(mask: *const GLubyte) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.polygon_stipple_raw(mask) })
}

/// `glGetPolygonStipple` on the current context: the pattern as a 32 × 32 bitmap laid out
/// by the pack modes; with a buffer bound to `GL_PIXEL_PACK_BUFFER`, `mask` is a byte
/// offset into it.
///
/// # Safety
/// Without a pack buffer, `mask` must be null or valid for the writes the pack modes
/// imply.
pub unsafe fn GetPolygonStipple(mask: *mut GLubyte) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.get_polygon_stipple_raw(mask) })
}

// ---- Lines and points (GL 2.1 §3.3–3.4) ----------------------------------------------------

commands! {
    fn LineWidth(width: GLfloat) = line_width;
    fn LineStipple(factor: GLint, pattern: GLushort) = line_stipple;
    fn PointSize(size: GLfloat) = point_size;
    fn PointParameterf(pname: GLenum, param: GLfloat) = point_parameterf;
    fn PointParameteri(pname: GLenum, param: GLint) = point_parameteri;
}

/// `glPointParameterfv` on the current context (GL 1.4): three values for
/// `GL_POINT_DISTANCE_ATTENUATION`, one for the other names.
///
/// # Safety
/// `params` must be null or valid for as many reads as `pname` has values.
pub unsafe fn PointParameterfv(pname: GLenum, params: *const GLfloat) {
    current(|gl| match unsafe { slice(params, crate::Gl::point_parameter_len(pname)) } {
        Some(values) => gl.point_parameterfv(pname, values),
        None => null_pointer(gl, "glPointParameterfv", "params"),
    })
}

/// `glPointParameteriv` on the current context (GL 1.4), as `glPointParameterfv`.
///
/// # Safety
/// `params` must be null or valid for as many reads as `pname` has values.
pub unsafe fn PointParameteriv(pname: GLenum, params: *const GLint) {
    current(|gl| match unsafe { slice(params, crate::Gl::point_parameter_len(pname)) } {
        Some(values) => gl.point_parameteriv(pname, values),
        None => null_pointer(gl, "glPointParameteriv", "params"),
    })
}

// ---- Fog (GL 2.1 §3.10) --------------------------------------------------------------------

commands! {
    fn Fogf(pname: GLenum, param: GLfloat) = fogf;
    fn Fogi(pname: GLenum, param: GLint) = fogi;
}

/// `glFogfv` on the current context: four values for `GL_FOG_COLOR`, one for the other
/// names.
///
/// # Safety
/// `params` must be null or valid for as many reads as `pname` has values.
pub unsafe fn Fogfv(pname: GLenum, params: *const GLfloat) {
    current(|gl| match unsafe { slice(params, crate::Gl::fog_parameter_len(pname)) } {
        Some(values) => gl.fogfv(pname, values),
        None => null_pointer(gl, "glFogfv", "params"),
    })
}

/// `glFogiv` on the current context, as `glFogfv` (a colour's integers signed
/// normalized).
///
/// # Safety
/// `params` must be null or valid for as many reads as `pname` has values.
pub unsafe fn Fogiv(pname: GLenum, params: *const GLint) {
    current(|gl| match unsafe { slice(params, crate::Gl::fog_parameter_len(pname)) } {
        Some(values) => gl.fogiv(pname, values),
        None => null_pointer(gl, "glFogiv", "params"),
    })
}

// ---- Matrices and clip planes (GL 2.1 §2.11.2, §2.12) -------------------------------------

commands! {
    fn MatrixMode(mode: GLenum) = matrix_mode;
    fn LoadIdentity() = load_identity;
    fn Translatef(x: GLfloat, y: GLfloat, z: GLfloat) = translatef;
    fn Translated(x: GLdouble, y: GLdouble, z: GLdouble) = translated;
    fn Rotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) = rotatef;
    fn Rotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) = rotated;
    fn Scalef(x: GLfloat, y: GLfloat, z: GLfloat) = scalef;
    fn Scaled(x: GLdouble, y: GLdouble, z: GLdouble) = scaled;
    fn Frustum(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, zNear: GLdouble, zFar: GLdouble) = frustum;
    fn Ortho(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, zNear: GLdouble, zFar: GLdouble) = ortho;
    fn PushMatrix() = push_matrix;
    fn PopMatrix() = pop_matrix;
}

/// Commands whose one argument points to a fixed number of values: the values are read
/// into an array for the `Gl` method (taking `&[T; N]`); a null pointer is
/// `GL_INVALID_VALUE`.
macro_rules! array_commands {
    ($($(#[$meta:meta])* fn $name:ident($ptr:ident: *const [$ty:ty; $n:literal]) = $method:ident;)*) => {
        $(
            #[doc = concat!("`gl", stringify!($name), "` on the current context.")]
            $(#[$meta])*
            ///
            /// # Safety
            #[doc = concat!("`", stringify!($ptr), "` must be null or valid for ", stringify!($n), " reads.")]
            pub unsafe fn $name($ptr: *const $ty) {
                current(|gl| match unsafe { array::<$ty, $n>($ptr) } {
                    Some(values) => gl.$method(&values),
                    None => null_pointer(gl, concat!("gl", stringify!($name)), stringify!($ptr)),
                })
            }
        )*
    };
}

array_commands! {
    /// `m` is column-major.
    fn LoadMatrixf(m: *const [GLfloat; 16]) = load_matrixf;
    /// `m` is column-major.
    fn LoadMatrixd(m: *const [GLdouble; 16]) = load_matrixd;
    /// `m` is column-major.
    fn MultMatrixf(m: *const [GLfloat; 16]) = mult_matrixf;
    /// `m` is column-major.
    fn MultMatrixd(m: *const [GLdouble; 16]) = mult_matrixd;
    /// GL 1.3; `m` is row-major.
    fn LoadTransposeMatrixf(m: *const [GLfloat; 16]) = load_transpose_matrixf;
    /// GL 1.3; `m` is row-major.
    fn LoadTransposeMatrixd(m: *const [GLdouble; 16]) = load_transpose_matrixd;
    /// GL 1.3; `m` is row-major.
    fn MultTransposeMatrixf(m: *const [GLfloat; 16]) = mult_transpose_matrixf;
    /// GL 1.3; `m` is row-major.
    fn MultTransposeMatrixd(m: *const [GLdouble; 16]) = mult_transpose_matrixd;
}

/// `glClipPlane` on the current context: `equation` is the plane's (a, b, c, d) in
/// object coordinates.
///
/// # Safety
/// `equation` must be null or valid for four reads.
pub unsafe fn ClipPlane(plane: GLenum, equation: *const GLdouble) {
    current(|gl| match unsafe { array::<GLdouble, 4>(equation) } {
        Some(values) => gl.clip_plane(plane, &values),
        None => null_pointer(gl, "glClipPlane", "equation"),
    })
}

/// `glGetClipPlane` on the current context: the plane's (a, b, c, d) in eye coordinates.
///
/// # Safety
/// `equation` must be null or valid for four writes.
pub unsafe fn GetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    current(|gl| match unsafe { slice_mut(equation, 4) } {
        Some(out) => gl.get_clip_plane(plane, out.try_into().expect("four values")),
        None => null_pointer(gl, "glGetClipPlane", "equation"),
    })
}

// ---- Lighting (GL 2.1 §2.14.1–2.14.3) ------------------------------------------------------

commands! {
    fn Lightf(light: GLenum, pname: GLenum, param: GLfloat) = lightf;
    fn Lighti(light: GLenum, pname: GLenum, param: GLint) = lighti;
    fn Materialf(face: GLenum, pname: GLenum, param: GLfloat) = materialf;
    fn Materiali(face: GLenum, pname: GLenum, param: GLint) = materiali;
    fn LightModelf(pname: GLenum, param: GLfloat) = light_modelf;
    fn LightModeli(pname: GLenum, param: GLint) = light_modeli;
    fn ColorMaterial(face: GLenum, mode: GLenum) = color_material;
}

/// Lighting commands reading `params` from C memory, as many values as `pname` has
/// (`$len`: 4 for colours and positions, 3 for a spot direction or colour indexes, else
/// 1); a null pointer is `GL_INVALID_VALUE`.
macro_rules! lighting_vectors {
    ($($name:ident($target:ident, $ty:ty) = $method:ident, $len:ident, $call:literal;)*) => {
        $(
            #[doc = concat!("`", $call, "` on the current context.")]
            ///
            /// # Safety
            /// `params` must be null or valid for as many reads as `pname` has values.
            pub unsafe fn $name($target: GLenum, pname: GLenum, params: *const $ty) {
                current(|gl| match unsafe { slice(params, crate::Gl::$len(pname)) } {
                    Some(values) => gl.$method($target, pname, values),
                    None => null_pointer(gl, $call, "params"),
                })
            }
        )*
    };
}

lighting_vectors! {
    Lightfv(light, GLfloat) = lightfv, light_len, "glLightfv";
    Lightiv(light, GLint) = lightiv, light_len, "glLightiv";
    Materialfv(face, GLfloat) = materialfv, material_len, "glMaterialfv";
    Materialiv(face, GLint) = materialiv, material_len, "glMaterialiv";
}

/// As `lighting_vectors!`, writing: the getters.
macro_rules! lighting_getters {
    ($($name:ident($target:ident, $ty:ty) = $method:ident, $len:ident, $call:literal;)*) => {
        $(
            #[doc = concat!("`", $call, "` on the current context.")]
            ///
            /// # Safety
            /// `params` must be null or valid for as many writes as `pname` has values.
            pub unsafe fn $name($target: GLenum, pname: GLenum, params: *mut $ty) {
                current(|gl| match unsafe { slice_mut(params, crate::Gl::$len(pname)) } {
                    Some(out) => gl.$method($target, pname, out),
                    None => null_pointer(gl, $call, "params"),
                })
            }
        )*
    };
}

lighting_getters! {
    GetLightfv(light, GLfloat) = get_lightfv, light_len, "glGetLightfv";
    GetLightiv(light, GLint) = get_lightiv, light_len, "glGetLightiv";
    GetMaterialfv(face, GLfloat) = get_materialfv, material_len, "glGetMaterialfv";
    GetMaterialiv(face, GLint) = get_materialiv, material_len, "glGetMaterialiv";
}

/// `glLightModelfv` on the current context: four values for `GL_LIGHT_MODEL_AMBIENT`,
/// one for the other names.
///
/// # Safety
/// `params` must be null or valid for as many reads as `pname` has values.
pub unsafe fn LightModelfv(pname: GLenum, params: *const GLfloat) {
    current(|gl| match unsafe { slice(params, crate::Gl::light_model_len(pname)) } {
        Some(values) => gl.light_modelfv(pname, values),
        None => null_pointer(gl, "glLightModelfv", "params"),
    })
}

/// `glLightModeliv` on the current context, as `glLightModelfv` (the ambient colour's
/// integers signed normalized).
///
/// # Safety
/// `params` must be null or valid for as many reads as `pname` has values.
pub unsafe fn LightModeliv(pname: GLenum, params: *const GLint) {
    current(|gl| match unsafe { slice(params, crate::Gl::light_model_len(pname)) } {
        Some(values) => gl.light_modeliv(pname, values),
        None => null_pointer(gl, "glLightModeliv", "params"),
    })
}

// ---- Raster position and pixel rectangles (GL 2.1 §2.13, §3.6–3.7, §4.3.3) ---------------

fn raster_pos<T: Component, const N: usize>(gl: &mut crate::Gl, v: [T; N]) {
    let [x, y, z, w] = pad(v.map(T::plain), [0.0, 0.0, 0.0, 1.0]);
    gl.raster_pos4f(x, y, z, w)
}

fn window_pos<T: Component, const N: usize>(gl: &mut crate::Gl, v: [T; N]) {
    let [x, y, z, _] = pad(v.map(T::plain), [0.0, 0.0, 0.0, 1.0]);
    gl.window_pos3f(x, y, z)
}

attributes! {
    raster_pos("the raster position, transformed as a vertex (z = 0 and w = 1 where not given)") {
        fn RasterPos2s([x, y]: GLshort), RasterPos2sv(v);
        fn RasterPos2i([x, y]: GLint), RasterPos2iv(v);
        fn RasterPos2f([x, y]: GLfloat), RasterPos2fv(v);
        fn RasterPos2d([x, y]: GLdouble), RasterPos2dv(v);
        fn RasterPos3s([x, y, z]: GLshort), RasterPos3sv(v);
        fn RasterPos3i([x, y, z]: GLint), RasterPos3iv(v);
        fn RasterPos3f([x, y, z]: GLfloat), RasterPos3fv(v);
        fn RasterPos3d([x, y, z]: GLdouble), RasterPos3dv(v);
        fn RasterPos4s([x, y, z, w]: GLshort), RasterPos4sv(v);
        fn RasterPos4i([x, y, z, w]: GLint), RasterPos4iv(v);
        fn RasterPos4f([x, y, z, w]: GLfloat), RasterPos4fv(v);
        fn RasterPos4d([x, y, z, w]: GLdouble), RasterPos4dv(v);
    }
    window_pos("the raster position in window coordinates, GL 1.4 (z = 0 where not given)") {
        fn WindowPos2s([x, y]: GLshort), WindowPos2sv(v);
        fn WindowPos2i([x, y]: GLint), WindowPos2iv(v);
        fn WindowPos2f([x, y]: GLfloat), WindowPos2fv(v);
        fn WindowPos2d([x, y]: GLdouble), WindowPos2dv(v);
        fn WindowPos3s([x, y, z]: GLshort), WindowPos3sv(v);
        fn WindowPos3i([x, y, z]: GLint), WindowPos3iv(v);
        fn WindowPos3f([x, y, z]: GLfloat), WindowPos3fv(v);
        fn WindowPos3d([x, y, z]: GLdouble), WindowPos3dv(v);
    }
}

commands! {
    fn PixelZoom(xfactor: GLfloat, yfactor: GLfloat) = pixel_zoom;
    fn PixelTransferf(pname: GLenum, param: GLfloat) = pixel_transferf;
    fn PixelTransferi(pname: GLenum, param: GLint) = pixel_transferi;
    fn CopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) = copy_pixels;
}

/// `glBitmap` on the current context; with a buffer bound to `GL_PIXEL_UNPACK_BUFFER`,
/// `bitmap` is a byte offset into it (GL 2.1 §4.3.5).
///
/// # Safety
/// Without an unpack buffer, `bitmap` must be null or valid for the reads the unpack
/// modes imply.
pub unsafe fn Bitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.bitmap_raw(width, height, xorig, yorig, xmove, ymove, bitmap) })
}

/// `glDrawPixels` on the current context; with a buffer bound to
/// `GL_PIXEL_UNPACK_BUFFER`, `pixels` is a byte offset into it (GL 2.1 §4.3.5).
///
/// # Safety
/// Without an unpack buffer, `pixels` must be null or valid for the reads the unpack
/// modes imply.
pub unsafe fn DrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.draw_pixels_raw(width, height, format, type_, pixels) })
}

// ---- Pixel maps (GL 2.1 §3.6.3, §6.1.3) --------------------------------------------------

macro_rules! pixel_maps {
    ($($set:ident, $get:ident, $ty:ty, $set_raw:ident, $get_raw:ident;)*) => {
        $(
            #[doc = concat!("`gl", stringify!($set), "` on the current context; with a buffer bound to")]
            /// `GL_PIXEL_UNPACK_BUFFER`, `values` is a byte offset into it (GL 2.1 §4.3.5).
            ///
            /// # Safety
            /// Without an unpack buffer, `values` must be null or valid for `mapsize` reads.
            pub unsafe fn $set(map: GLenum, mapsize: GLsizei, values: *const $ty) {
                // SAFETY: the caller's contract.
                current(|gl| unsafe { gl.$set_raw(map, mapsize, values) })
            }

            #[doc = concat!("`gl", stringify!($get), "` on the current context; with a buffer bound to")]
            /// `GL_PIXEL_PACK_BUFFER`, `values` is a byte offset into it (GL 2.1 §4.3.5).
            ///
            /// # Safety
            /// Without a pack buffer, `values` must be null or valid for as many writes as
            /// the map has entries.
            pub unsafe fn $get(map: GLenum, values: *mut $ty) {
                // SAFETY: the caller's contract.
                current(|gl| unsafe { gl.$get_raw(map, values) })
            }
        )*
    };
}

pixel_maps! {
    PixelMapfv, GetPixelMapfv, GLfloat, pixel_mapfv_raw, get_pixel_mapfv_raw;
    PixelMapuiv, GetPixelMapuiv, GLuint, pixel_mapuiv_raw, get_pixel_mapuiv_raw;
    PixelMapusv, GetPixelMapusv, GLushort, pixel_mapusv_raw, get_pixel_mapusv_raw;
}

// ---- Vertex arrays (GL 2.1 §2.8), generic attributes (§2.7), vertex array objects ----

/// Generates the pointer commands: the pointer is stored, not read.
macro_rules! pointer_commands {
    ($($name:ident($($arg:ident: $ty:ty),*) = $method:ident;)*) => {$(
        #[doc = concat!("`gl", stringify!($name), "` on the current context: the pointer is a client address, or a byte offset into the bound `GL_ARRAY_BUFFER`.")]
        ///
        /// # Safety
        /// A client pointer must stay valid for every element a later draw reads from
        /// the array while it is enabled (GL's contract); nothing reads it here.
        pub unsafe fn $name($($arg: $ty,)* pointer: *const c_void) {
            current(|gl| gl.$method($($arg,)* pointer as usize))
        }
    )*};
}

pointer_commands! {
    VertexPointer(size: GLint, type_: GLenum, stride: GLsizei) = vertex_pointer;
    NormalPointer(type_: GLenum, stride: GLsizei) = normal_pointer;
    ColorPointer(size: GLint, type_: GLenum, stride: GLsizei) = color_pointer;
    SecondaryColorPointer(size: GLint, type_: GLenum, stride: GLsizei) = secondary_color_pointer;
    IndexPointer(type_: GLenum, stride: GLsizei) = index_pointer;
    FogCoordPointer(type_: GLenum, stride: GLsizei) = fog_coord_pointer;
    TexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei) = tex_coord_pointer;
    EdgeFlagPointer(stride: GLsizei) = edge_flag_pointer;
    VertexAttribPointer(index: GLuint, size: GLint, type_: GLenum, normalized: GLboolean, stride: GLsizei) = vertex_attrib_pointer;
    InterleavedArrays(format: GLenum, stride: GLsizei) = interleaved_arrays;
}

commands! {
    fn EnableClientState(array: GLenum) = enable_client_state;
    fn DisableClientState(array: GLenum) = disable_client_state;
    fn ClientActiveTexture(texture: GLenum) = client_active_texture;
    fn EnableVertexAttribArray(index: GLuint) = enable_vertex_attrib_array;
    fn DisableVertexAttribArray(index: GLuint) = disable_vertex_attrib_array;
    fn BindVertexArray(array: GLuint) = bind_vertex_array;
    fn IsVertexArray(array: GLuint) -> GLboolean = is_vertex_array;
}

/// `glArrayElement` on the current context.
///
/// # Safety
/// Every enabled client array must be valid for element `i`.
pub unsafe fn ArrayElement(i: GLint) {
    current(|gl| unsafe { gl.array_element(i) })
}

/// `glDrawArrays` on the current context.
///
/// # Safety
/// Every enabled client array must be valid for elements `first .. first + count`.
pub unsafe fn DrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    current(|gl| unsafe { gl.draw_arrays(mode, first, count) })
}

/// `glDrawElements` on the current context: `indices` is a client address, or a byte
/// offset into the bound `GL_ELEMENT_ARRAY_BUFFER`.
///
/// # Safety
/// Client indices must be valid for `count` indices of `type_`, and every enabled client
/// array for the elements they name.
pub unsafe fn DrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const c_void) {
    current(|gl| unsafe { gl.draw_elements(mode, count, type_, indices as usize) })
}

/// `glDrawRangeElements` on the current context.
///
/// # Safety
/// As [`DrawElements`].
pub unsafe fn DrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const c_void,
) {
    current(|gl| unsafe { gl.draw_range_elements(mode, start, end, count, type_, indices as usize) })
}

/// `glMultiDrawArrays` on the current context.
///
/// # Safety
/// `first` and `count` must be valid for `primcount` reads; the arrays as for
/// [`DrawArrays`], for every pair.
pub unsafe fn MultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) {
    current(|gl| {
        if primcount < 0 {
            let e = GlError::invalid_value("glMultiDrawArrays", format!("primcount {primcount} is negative"));
            return gl.errors.record(e);
        }
        match unsafe { (slice(first, count_of(primcount)), slice(count, count_of(primcount))) } {
            (Some(first), Some(count)) => unsafe { gl.multi_draw_arrays(mode, first, count) },
            _ => null_pointer(gl, "glMultiDrawArrays", "first or count"),
        }
    })
}

/// `glMultiDrawElements` on the current context.
///
/// # Safety
/// `count` and `indices` must be valid for `primcount` reads; each index list as for
/// [`DrawElements`].
pub unsafe fn MultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    current(|gl| {
        if primcount < 0 {
            let e =
                GlError::invalid_value("glMultiDrawElements", format!("primcount {primcount} is negative"));
            return gl.errors.record(e);
        }
        match unsafe { (slice(count, count_of(primcount)), slice(indices, count_of(primcount))) } {
            (Some(count), Some(indices)) => {
                // The pointers as offsets, in a buffer the context keeps: no allocation
                // per call once it has grown.
                let mut offsets = std::mem::take(&mut gl.array_scratch.offsets);
                offsets.clear();
                offsets.extend(indices.iter().map(|&p| p as usize));
                unsafe { gl.multi_draw_elements(mode, count, type_, &offsets) };
                gl.array_scratch.offsets = offsets;
            }
            _ => null_pointer(gl, "glMultiDrawElements", "count or indices"),
        }
    })
}

fn count_of(n: GLsizei) -> usize {
    n.max(0) as usize
}

/// `glGetPointerv` on the current context.
///
/// # Safety
/// `params` must be valid for one write.
pub unsafe fn GetPointerv(pname: GLenum, params: *mut *mut c_void) {
    current(|gl| match unsafe { slice_mut(params, 1) } {
        Some(out) => {
            if let Some(p) = gl.get_pointerv(pname) {
                out[0] = p as *mut c_void;
            }
        }
        None => null_pointer(gl, "glGetPointerv", "params"),
    })
}

/// `glGetVertexAttribPointerv` on the current context.
///
/// # Safety
/// `pointer` must be valid for one write.
pub unsafe fn GetVertexAttribPointerv(index: GLuint, pname: GLenum, pointer: *mut *mut c_void) {
    current(|gl| match unsafe { slice_mut(pointer, 1) } {
        Some(out) => {
            if let Some(p) = gl.get_vertex_attrib_pointerv(index, pname) {
                out[0] = p as *mut c_void;
            }
        }
        None => null_pointer(gl, "glGetVertexAttribPointerv", "pointer"),
    })
}

macro_rules! vertex_attrib_getters {
    ($($name:ident($ty:ty) = $write:ident, $call:literal;)*) => {$(
        #[doc = concat!("`", $call, "` on the current context.")]
        ///
        /// # Safety
        /// `params` must be valid for as many values as `pname` has (4 for
        /// `GL_CURRENT_VERTEX_ATTRIB`, else 1).
        pub unsafe fn $name(index: GLuint, pname: GLenum, params: *mut $ty) {
            current(|gl| {
                let Some(value) = gl.get_vertex_attrib($call, index, pname) else { return };
                match unsafe { slice_mut(params, value.len()) } {
                    Some(out) => value.$write(out),
                    None => null_pointer(gl, $call, "params"),
                }
            })
        }
    )*};
}

vertex_attrib_getters! {
    GetVertexAttribfv(GLfloat) = write_floats, "glGetVertexAttribfv";
    GetVertexAttribiv(GLint) = write_integers, "glGetVertexAttribiv";
    GetVertexAttribdv(GLdouble) = write_doubles, "glGetVertexAttribdv";
}

/// # Safety
/// `arrays` must be valid for `n` writes.
pub unsafe fn GenVertexArrays(n: GLsizei, arrays: *mut GLuint) {
    current(|gl| match unsafe { slice_mut(arrays, count_of(n)) } {
        Some(out) => gl.gen_vertex_arrays(n, out),
        None => null_pointer(gl, "glGenVertexArrays", "arrays"),
    })
}

/// # Safety
/// `arrays` must be valid for `n` reads.
pub unsafe fn DeleteVertexArrays(n: GLsizei, arrays: *const GLuint) {
    current(|gl| match unsafe { slice(arrays, count_of(n)) } {
        Some(names) => gl.delete_vertex_arrays(n, names),
        None => null_pointer(gl, "glDeleteVertexArrays", "arrays"),
    })
}

#[inline]
fn vertex_attrib<T: Component, const N: usize>(gl: &mut crate::Gl, index: GLuint, v: [T; N]) {
    let [x, y, z, w] = pad(v.map(T::plain), [0.0, 0.0, 0.0, 1.0]);
    gl.vertex_attrib4f(index, x, y, z, w)
}

#[inline]
fn vertex_attrib_normalized<T: Component, const N: usize>(gl: &mut crate::Gl, index: GLuint, v: [T; N]) {
    let [x, y, z, w] = pad(v.map(T::normalized), [0.0, 0.0, 0.0, 1.0]);
    gl.vertex_attrib4f(index, x, y, z, w)
}

attributes! {
    vertex_attrib("generic attribute `index` (attribute 0 is the vertex; y, z = 0 and w = 1 where not given)") {
        fn VertexAttrib1s(index: GLuint, [x]: GLshort), VertexAttrib1sv(v);
        fn VertexAttrib1f(index: GLuint, [x]: GLfloat), VertexAttrib1fv(v);
        fn VertexAttrib1d(index: GLuint, [x]: GLdouble), VertexAttrib1dv(v);
        fn VertexAttrib2s(index: GLuint, [x, y]: GLshort), VertexAttrib2sv(v);
        fn VertexAttrib2f(index: GLuint, [x, y]: GLfloat), VertexAttrib2fv(v);
        fn VertexAttrib2d(index: GLuint, [x, y]: GLdouble), VertexAttrib2dv(v);
        fn VertexAttrib3s(index: GLuint, [x, y, z]: GLshort), VertexAttrib3sv(v);
        fn VertexAttrib3f(index: GLuint, [x, y, z]: GLfloat), VertexAttrib3fv(v);
        fn VertexAttrib3d(index: GLuint, [x, y, z]: GLdouble), VertexAttrib3dv(v);
        fn VertexAttrib4s(index: GLuint, [x, y, z, w]: GLshort), VertexAttrib4sv(v);
        fn VertexAttrib4f(index: GLuint, [x, y, z, w]: GLfloat), VertexAttrib4fv(v);
        fn VertexAttrib4d(index: GLuint, [x, y, z, w]: GLdouble), VertexAttrib4dv(v);
    }
    vertex_attrib_normalized("generic attribute `index`, normalised as table 2.9") {
        fn VertexAttrib4Nub(index: GLuint, [x, y, z, w]: GLubyte), VertexAttrib4Nubv(v);
    }
}

/// The `glVertexAttrib4*v` forms without a scalar form.
macro_rules! vertex_attrib_vectors {
    ($($helper:ident: $($name:ident($ty:ty)),*;)*) => {$($(
        #[doc = concat!("`gl", stringify!($name), "` on the current context.")]
        ///
        /// # Safety
        /// `v` must be null or valid for four reads.
        pub unsafe fn $name(index: GLuint, v: *const $ty) {
            current(|gl| match unsafe { array::<$ty, 4>(v) } {
                Some(v) => $helper(gl, index, v),
                None => null_pointer(gl, concat!("gl", stringify!($name)), "v"),
            })
        }
    )*)*};
}

vertex_attrib_vectors! {
    vertex_attrib: VertexAttrib4bv(GLbyte), VertexAttrib4iv(GLint), VertexAttrib4ubv(GLubyte),
        VertexAttrib4usv(GLushort), VertexAttrib4uiv(GLuint);
    vertex_attrib_normalized: VertexAttrib4Nbv(GLbyte), VertexAttrib4Nsv(GLshort), VertexAttrib4Niv(GLint),
        VertexAttrib4Nusv(GLushort), VertexAttrib4Nuiv(GLuint);
}

// ---- Textures (GL 2.1 §3.8, §6.1.3–§6.1.4) -------------------------------------------------

commands! {
    fn BindTexture(target: GLenum, texture: GLuint) = bind_texture;
    fn IsTexture(texture: GLuint) -> GLboolean = is_texture;
    fn ActiveTexture(texture: GLenum) = active_texture;
    fn TexParameteri(target: GLenum, pname: GLenum, param: GLint) = tex_parameteri;
    fn TexParameterf(target: GLenum, pname: GLenum, param: GLfloat) = tex_parameterf;
    fn TexEnvi(target: GLenum, pname: GLenum, param: GLint) = tex_envi;
    fn TexEnvf(target: GLenum, pname: GLenum, param: GLfloat) = tex_envf;
}

/// # Safety
/// `textures` must be valid for `n` writes.
pub unsafe fn GenTextures(n: GLsizei, textures: *mut GLuint) {
    current(|gl| match unsafe { slice_mut(textures, count(n)) } {
        Some(out) => gl.gen_textures(n, out),
        None => null_pointer(gl, "glGenTextures", "textures"),
    })
}

/// # Safety
/// `textures` must be valid for `n` reads.
pub unsafe fn DeleteTextures(n: GLsizei, textures: *const GLuint) {
    current(|gl| match unsafe { slice(textures, count(n)) } {
        Some(names) => gl.delete_textures(n, names),
        None => null_pointer(gl, "glDeleteTextures", "textures"),
    })
}

/// # Safety
/// `textures` and `priorities` must be valid for `n` reads.
pub unsafe fn PrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    current(|gl| match unsafe { (slice(textures, count(n)), slice(priorities, count(n))) } {
        (Some(names), Some(values)) => gl.prioritize_textures(n, names, values),
        _ => null_pointer(gl, "glPrioritizeTextures", "textures or priorities"),
    })
}

/// # Safety
/// `textures` must be valid for `n` reads and `residences` for `n` writes.
pub unsafe fn AreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    current(|gl| match unsafe { (slice(textures, count(n)), slice_mut(residences, count(n))) } {
        (Some(names), Some(out)) => gl.are_textures_resident(n, names, out),
        _ => {
            null_pointer(gl, "glAreTexturesResident", "textures or residences");
            0
        }
    })
}

/// `glTexImage1D`; with a pixel unpack buffer bound, `pixels` is an offset into it.
///
/// # Safety
/// Without an unpack buffer, `pixels` must be null or valid for the reads the unpack
/// modes imply.
#[allow(clippy::too_many_arguments)]
pub unsafe fn TexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    let size = [width, 1, 1];
    // SAFETY: the caller's contract.
    current(|gl| unsafe {
        gl.tex_image_raw(1, target, level, internalformat, size, border, format, type_, pixels)
    })
}

/// `glTexImage2D`; with a pixel unpack buffer bound, `pixels` is an offset into it.
///
/// # Safety
/// As [`TexImage1D`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn TexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    let size = [width, height, 1];
    // SAFETY: the caller's contract.
    current(|gl| unsafe {
        gl.tex_image_raw(2, target, level, internalformat, size, border, format, type_, pixels)
    })
}

/// `glTexImage3D`; with a pixel unpack buffer bound, `pixels` is an offset into it.
///
/// # Safety
/// As [`TexImage1D`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn TexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    let size = [width, height, depth];
    // SAFETY: the caller's contract.
    current(|gl| unsafe {
        gl.tex_image_raw(3, target, level, internalformat, size, border, format, type_, pixels)
    })
}

/// `glTexSubImage1D`.
///
/// # Safety
/// As [`TexImage1D`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn TexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    let (offset, size) = ([xoffset, 0, 0], [width, 1, 1]);
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.tex_sub_image_raw(1, target, level, offset, size, format, type_, pixels) })
}

/// `glTexSubImage2D`.
///
/// # Safety
/// As [`TexImage1D`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn TexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    let (offset, size) = ([xoffset, yoffset, 0], [width, height, 1]);
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.tex_sub_image_raw(2, target, level, offset, size, format, type_, pixels) })
}

/// `glTexSubImage3D`.
///
/// # Safety
/// As [`TexImage1D`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn TexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    let (offset, size) = ([xoffset, yoffset, zoffset], [width, height, depth]);
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.tex_sub_image_raw(3, target, level, offset, size, format, type_, pixels) })
}

/// `glGetTexImage`; with a pixel pack buffer bound, `pixels` is an offset into it.
///
/// # Safety
/// Without a pack buffer, `pixels` must be null or valid for the writes the pack modes
/// imply for the level's image.
pub unsafe fn GetTexImage(target: GLenum, level: GLint, format: GLenum, type_: GLenum, pixels: *mut c_void) {
    // SAFETY: the caller's contract.
    current(|gl| unsafe { gl.get_tex_image_raw(target, level, format, type_, pixels) })
}

/// The `glTexParameter*v`, `glTexEnv*v` setters and their getters: `params` holds as
/// many values as `pname` has (four for the colours, else one).
macro_rules! texture_vectors {
    ($($name:ident($ty:ty) = $method:ident, $len:ident, $call:literal, $($mutability:ident)?;)*) => {$(
        #[doc = concat!("`", $call, "` on the current context.")]
        ///
        /// # Safety
        /// `params` must be null or valid for as many reads (writes, for a getter) as
        /// `pname` has values.
        pub unsafe fn $name(target: GLenum, pname: GLenum, params: texture_vectors!(@ptr $ty $(, $mutability)?)) {
            current(|gl| match unsafe { texture_vectors!(@slice params, crate::Gl::$len(pname) $(, $mutability)?) } {
                Some(values) => gl.$method(target, pname, values),
                None => null_pointer(gl, $call, "params"),
            })
        }
    )*};
    (@ptr $ty:ty) => { *const $ty };
    (@ptr $ty:ty, mut) => { *mut $ty };
    (@slice $p:ident, $n:expr) => { slice($p, $n) };
    (@slice $p:ident, $n:expr, mut) => { slice_mut($p, $n) };
}

texture_vectors! {
    TexParameteriv(GLint) = tex_parameteriv, tex_parameter_len, "glTexParameteriv", ;
    TexParameterfv(GLfloat) = tex_parameterfv, tex_parameter_len, "glTexParameterfv", ;
    GetTexParameteriv(GLint) = get_tex_parameteriv, tex_parameter_len, "glGetTexParameteriv", mut;
    GetTexParameterfv(GLfloat) = get_tex_parameterfv, tex_parameter_len, "glGetTexParameterfv", mut;
    TexEnviv(GLint) = tex_enviv, tex_env_len, "glTexEnviv", ;
    TexEnvfv(GLfloat) = tex_envfv, tex_env_len, "glTexEnvfv", ;
    GetTexEnviv(GLint) = get_tex_enviv, tex_env_len, "glGetTexEnviv", mut;
    GetTexEnvfv(GLfloat) = get_tex_envfv, tex_env_len, "glGetTexEnvfv", mut;
}

// ---- Texture coordinate generation (GL 2.1 §2.12.4, §6.1.3) -------------------------------

commands! {
    fn TexGeni(coord: GLenum, pname: GLenum, param: GLint) = tex_geni;
    fn TexGenf(coord: GLenum, pname: GLenum, param: GLfloat) = tex_genf;
    fn TexGend(coord: GLenum, pname: GLenum, param: GLdouble) = tex_gend;
}

/// The `glTexGen*v` setters and getters: `params` holds as many values as `pname` has
/// (four for the planes, one for the mode).
macro_rules! texgen_vectors {
    ($($name:ident($ty:ty) = $method:ident, $call:literal, $($mutability:ident)?;)*) => {$(
        #[doc = concat!("`", $call, "` on the current context.")]
        ///
        /// # Safety
        /// `params` must be null or valid for as many reads (writes, for a getter) as
        /// `pname` has values.
        pub unsafe fn $name(coord: GLenum, pname: GLenum, params: texture_vectors!(@ptr $ty $(, $mutability)?)) {
            current(|gl| match unsafe { texture_vectors!(@slice params, crate::Gl::tex_gen_len(pname) $(, $mutability)?) } {
                Some(values) => gl.$method(coord, pname, values),
                None => null_pointer(gl, $call, "params"),
            })
        }
    )*};
}

texgen_vectors! {
    TexGeniv(GLint) = tex_geniv, "glTexGeniv", ;
    TexGenfv(GLfloat) = tex_genfv, "glTexGenfv", ;
    TexGendv(GLdouble) = tex_gendv, "glTexGendv", ;
    GetTexGeniv(GLint) = get_tex_geniv, "glGetTexGeniv", mut;
    GetTexGenfv(GLfloat) = get_tex_genfv, "glGetTexGenfv", mut;
    GetTexGendv(GLdouble) = get_tex_gendv, "glGetTexGendv", mut;
}

/// `glGetTexLevelParameteriv` on the current context.
///
/// # Safety
/// `params` must be null or valid for one write.
pub unsafe fn GetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    current(|gl| match unsafe { slice_mut(params, 1) } {
        Some(out) => gl.get_tex_level_parameteriv(target, level, pname, out),
        None => null_pointer(gl, "glGetTexLevelParameteriv", "params"),
    })
}

/// `glGetTexLevelParameterfv` on the current context.
///
/// # Safety
/// `params` must be null or valid for one write.
pub unsafe fn GetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    current(|gl| match unsafe { slice_mut(params, 1) } {
        Some(out) => gl.get_tex_level_parameterfv(target, level, pname, out),
        None => null_pointer(gl, "glGetTexLevelParameterfv", "params"),
    })
}

commands! {
    fn CopyTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) = copy_tex_image_1d;
    fn CopyTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) = copy_tex_image_2d;
    fn CopyTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) = copy_tex_sub_image_1d;
    fn CopyTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) = copy_tex_sub_image_2d;
    fn CopyTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) = copy_tex_sub_image_3d;
    fn GenerateMipmap(target: GLenum) = generate_mipmap;
}
// ---- Display lists (GL 2.1 §5.4) -----------------------------------------------------------

commands! {
    fn GenLists(range: GLsizei) -> GLuint = gen_lists;
    fn NewList(list: GLuint, mode: GLenum) = new_list;
    fn EndList() = end_list;
    fn CallList(list: GLuint) = call_list;
    fn ListBase(base: GLuint) = list_base;
    fn DeleteLists(list: GLuint, range: GLsizei) = delete_lists;
    fn IsList(list: GLuint) -> GLboolean = is_list;
}

/// `glCallLists` on the current context: `n` list names of `type_` (GL 2.1 table 5.2) at
/// `lists`, each offset by the list base. While a list is compiled the names are read
/// now and called when it executes.
///
/// # Safety
/// `lists` must be null or valid for `n` names of `type_`.
pub unsafe fn CallLists(n: GLsizei, type_: GLenum, lists: *const c_void) {
    current(|gl| {
        let len = crate::Gl::call_lists_len(n, type_);
        // SAFETY: the caller's contract.
        match unsafe { slice(lists as *const u8, len) } {
            Some(bytes) => gl.call_lists(n, type_, bytes),
            None => null_pointer(gl, "glCallLists", "lists"),
        }
    })
}
