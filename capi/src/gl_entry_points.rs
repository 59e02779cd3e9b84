//! The `gl*` entry points: one row per C function, forwarding to the `minigl::gl` function
//! of the same name (without the `gl` prefix), which acts on the calling thread's
//! current context.
//!
//! Each row is the C prototype in Rust types (`minigl::gl::types`, the aliases
//! `include/minigl.h` typedefs), so adding an entry point is one line here and one
//! declaration in the header (a test checks the two agree). The table `GL_PROCS` that
//! the macro builds is what `OSMesaGetProcAddress` searches for `gl*` names.

use crate::exports;
use minigl::gl;
use minigl::gl::types::*;
use std::ffi::c_void;

exports! {
    table GL_PROCS;

    // Errors and capabilities (GL 2.1 §2.5, §2.6).
    fn glGetError() -> GLenum => gl::GetError;
    fn glEnable(cap: GLenum) => gl::Enable;
    fn glDisable(cap: GLenum) => gl::Disable;
    fn glIsEnabled(cap: GLenum) -> GLboolean => gl::IsEnabled;
    fn glHint(target: GLenum, mode: GLenum) => gl::Hint;

    // Flush points (§5.5).
    fn glFlush() => gl::Flush;
    fn glFinish() => gl::Finish;

    // Whole-framebuffer operations (§4.2).
    fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) => gl::ClearColor;
    fn glClearDepth(depth: GLclampd) => gl::ClearDepth;
    fn glClearStencil(s: GLint) => gl::ClearStencil;
    fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) => gl::ClearAccum;
    fn glAccum(op: GLenum, value: GLfloat) => gl::Accum;
    fn glClear(mask: GLbitfield) => gl::Clear;
    fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) => gl::ColorMask;
    fn glDepthMask(flag: GLboolean) => gl::DepthMask;
    fn glStencilMask(mask: GLuint) => gl::StencilMask;
    fn glStencilMaskSeparate(face: GLenum, mask: GLuint) => gl::StencilMaskSeparate;
    fn glDrawBuffer(mode: GLenum) => gl::DrawBuffer;
    fn glReadBuffer(mode: GLenum) => gl::ReadBuffer;

    // Viewport, depth range, scissor (§2.11.1, §4.1.2).
    fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) => gl::Viewport;
    fn glDepthRange(near_val: GLclampd, far_val: GLclampd) => gl::DepthRange;
    fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) => gl::Scissor;

    // Per-fragment operations (§4.1.4–§4.1.10).
    fn glAlphaFunc(func: GLenum, ref_: GLclampf) => gl::AlphaFunc;
    fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) => gl::StencilFunc;
    fn glStencilFuncSeparate(face: GLenum, func: GLenum, ref_: GLint, mask: GLuint) => gl::StencilFuncSeparate;
    fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) => gl::StencilOp;
    fn glStencilOpSeparate(face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) => gl::StencilOpSeparate;
    fn glDepthFunc(func: GLenum) => gl::DepthFunc;
    fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) => gl::BlendFunc;
    fn glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) => gl::BlendFuncSeparate;
    fn glBlendEquation(mode: GLenum) => gl::BlendEquation;
    fn glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) => gl::BlendEquationSeparate;
    fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) => gl::BlendColor;
    fn glLogicOp(opcode: GLenum) => gl::LogicOp;

    // Attribute stacks (§6.1.14).
    fn glPushAttrib(mask: GLbitfield) => gl::PushAttrib;
    fn glPopAttrib() => gl::PopAttrib;
    fn glPushClientAttrib(mask: GLbitfield) => gl::PushClientAttrib;
    fn glPopClientAttrib() => gl::PopClientAttrib;

    // Pixel storage and readback (§3.6.1, §4.3.2).
    fn glPixelStorei(pname: GLenum, param: GLint) => gl::PixelStorei;
    fn glPixelStoref(pname: GLenum, param: GLfloat) => gl::PixelStoref;
    fn glReadPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum, pixels: *mut c_void) => gl::ReadPixels;

    // Raster position and pixel rectangles (§2.13, §3.6–3.7, §4.3.3).
    fn glRasterPos2s(x: GLshort, y: GLshort) => gl::RasterPos2s;
    fn glRasterPos2sv(v: *const GLshort) => gl::RasterPos2sv;
    fn glRasterPos2i(x: GLint, y: GLint) => gl::RasterPos2i;
    fn glRasterPos2iv(v: *const GLint) => gl::RasterPos2iv;
    fn glRasterPos2f(x: GLfloat, y: GLfloat) => gl::RasterPos2f;
    fn glRasterPos2fv(v: *const GLfloat) => gl::RasterPos2fv;
    fn glRasterPos2d(x: GLdouble, y: GLdouble) => gl::RasterPos2d;
    fn glRasterPos2dv(v: *const GLdouble) => gl::RasterPos2dv;
    fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) => gl::RasterPos3s;
    fn glRasterPos3sv(v: *const GLshort) => gl::RasterPos3sv;
    fn glRasterPos3i(x: GLint, y: GLint, z: GLint) => gl::RasterPos3i;
    fn glRasterPos3iv(v: *const GLint) => gl::RasterPos3iv;
    fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) => gl::RasterPos3f;
    fn glRasterPos3fv(v: *const GLfloat) => gl::RasterPos3fv;
    fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) => gl::RasterPos3d;
    fn glRasterPos3dv(v: *const GLdouble) => gl::RasterPos3dv;
    fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) => gl::RasterPos4s;
    fn glRasterPos4sv(v: *const GLshort) => gl::RasterPos4sv;
    fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) => gl::RasterPos4i;
    fn glRasterPos4iv(v: *const GLint) => gl::RasterPos4iv;
    fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) => gl::RasterPos4f;
    fn glRasterPos4fv(v: *const GLfloat) => gl::RasterPos4fv;
    fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) => gl::RasterPos4d;
    fn glRasterPos4dv(v: *const GLdouble) => gl::RasterPos4dv;
    fn glWindowPos2s(x: GLshort, y: GLshort) => gl::WindowPos2s;
    fn glWindowPos2sv(v: *const GLshort) => gl::WindowPos2sv;
    fn glWindowPos2i(x: GLint, y: GLint) => gl::WindowPos2i;
    fn glWindowPos2iv(v: *const GLint) => gl::WindowPos2iv;
    fn glWindowPos2f(x: GLfloat, y: GLfloat) => gl::WindowPos2f;
    fn glWindowPos2fv(v: *const GLfloat) => gl::WindowPos2fv;
    fn glWindowPos2d(x: GLdouble, y: GLdouble) => gl::WindowPos2d;
    fn glWindowPos2dv(v: *const GLdouble) => gl::WindowPos2dv;
    fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) => gl::WindowPos3s;
    fn glWindowPos3sv(v: *const GLshort) => gl::WindowPos3sv;
    fn glWindowPos3i(x: GLint, y: GLint, z: GLint) => gl::WindowPos3i;
    fn glWindowPos3iv(v: *const GLint) => gl::WindowPos3iv;
    fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) => gl::WindowPos3f;
    fn glWindowPos3fv(v: *const GLfloat) => gl::WindowPos3fv;
    fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) => gl::WindowPos3d;
    fn glWindowPos3dv(v: *const GLdouble) => gl::WindowPos3dv;
    fn glBitmap(width: GLsizei, height: GLsizei, xorig: GLfloat, yorig: GLfloat, xmove: GLfloat, ymove: GLfloat, bitmap: *const GLubyte) => gl::Bitmap;
    fn glDrawPixels(width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::DrawPixels;
    fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) => gl::CopyPixels;
    fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) => gl::PixelZoom;
    fn glPixelTransferf(pname: GLenum, param: GLfloat) => gl::PixelTransferf;
    fn glPixelTransferi(pname: GLenum, param: GLint) => gl::PixelTransferi;
    fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) => gl::PixelMapfv;
    fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) => gl::PixelMapuiv;
    fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) => gl::PixelMapusv;
    fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) => gl::GetPixelMapfv;
    fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) => gl::GetPixelMapuiv;
    fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) => gl::GetPixelMapusv;

    // State queries (§6.1).
    fn glGetBooleanv(pname: GLenum, data: *mut GLboolean) => gl::GetBooleanv;
    fn glGetIntegerv(pname: GLenum, data: *mut GLint) => gl::GetIntegerv;
    fn glGetFloatv(pname: GLenum, data: *mut GLfloat) => gl::GetFloatv;
    fn glGetDoublev(pname: GLenum, data: *mut GLdouble) => gl::GetDoublev;
    fn glGetString(name: GLenum) -> *const GLubyte => gl::GetString;

    // Buffer objects (§2.9).
    fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) => gl::GenBuffers;
    fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) => gl::DeleteBuffers;
    fn glBindBuffer(target: GLenum, buffer: GLuint) => gl::BindBuffer;
    fn glIsBuffer(buffer: GLuint) -> GLboolean => gl::IsBuffer;
    fn glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) => gl::BufferData;
    fn glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) => gl::BufferSubData;
    fn glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) => gl::GetBufferSubData;
    fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void => gl::MapBuffer;
    fn glUnmapBuffer(target: GLenum) -> GLboolean => gl::UnmapBuffer;
    fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) => gl::GetBufferParameteriv;
    fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) => gl::GetBufferPointerv;

    // Immediate mode (GL 2.1 §2.6), shading (§2.14.7).
    fn glBegin(mode: GLenum) => gl::Begin;
    fn glEnd() => gl::End;
    fn glShadeModel(mode: GLenum) => gl::ShadeModel;

    // Vertices (§2.7): missing z is 0, missing w is 1.
    fn glVertex2s(x: GLshort, y: GLshort) => gl::Vertex2s;
    fn glVertex2i(x: GLint, y: GLint) => gl::Vertex2i;
    fn glVertex2f(x: GLfloat, y: GLfloat) => gl::Vertex2f;
    fn glVertex2d(x: GLdouble, y: GLdouble) => gl::Vertex2d;
    fn glVertex2sv(v: *const GLshort) => gl::Vertex2sv;
    fn glVertex2iv(v: *const GLint) => gl::Vertex2iv;
    fn glVertex2fv(v: *const GLfloat) => gl::Vertex2fv;
    fn glVertex2dv(v: *const GLdouble) => gl::Vertex2dv;
    fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) => gl::Vertex3s;
    fn glVertex3i(x: GLint, y: GLint, z: GLint) => gl::Vertex3i;
    fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) => gl::Vertex3f;
    fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) => gl::Vertex3d;
    fn glVertex3sv(v: *const GLshort) => gl::Vertex3sv;
    fn glVertex3iv(v: *const GLint) => gl::Vertex3iv;
    fn glVertex3fv(v: *const GLfloat) => gl::Vertex3fv;
    fn glVertex3dv(v: *const GLdouble) => gl::Vertex3dv;
    fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) => gl::Vertex4s;
    fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) => gl::Vertex4i;
    fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) => gl::Vertex4f;
    fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) => gl::Vertex4d;
    fn glVertex4sv(v: *const GLshort) => gl::Vertex4sv;
    fn glVertex4iv(v: *const GLint) => gl::Vertex4iv;
    fn glVertex4fv(v: *const GLfloat) => gl::Vertex4fv;
    fn glVertex4dv(v: *const GLdouble) => gl::Vertex4dv;

    // Current colour (§2.7): integers normalised as table 2.9, missing alpha is 1.
    fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) => gl::Color3b;
    fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) => gl::Color3s;
    fn glColor3i(red: GLint, green: GLint, blue: GLint) => gl::Color3i;
    fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) => gl::Color3f;
    fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) => gl::Color3d;
    fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) => gl::Color3ub;
    fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) => gl::Color3us;
    fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) => gl::Color3ui;
    fn glColor3bv(v: *const GLbyte) => gl::Color3bv;
    fn glColor3sv(v: *const GLshort) => gl::Color3sv;
    fn glColor3iv(v: *const GLint) => gl::Color3iv;
    fn glColor3fv(v: *const GLfloat) => gl::Color3fv;
    fn glColor3dv(v: *const GLdouble) => gl::Color3dv;
    fn glColor3ubv(v: *const GLubyte) => gl::Color3ubv;
    fn glColor3usv(v: *const GLushort) => gl::Color3usv;
    fn glColor3uiv(v: *const GLuint) => gl::Color3uiv;
    fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) => gl::Color4b;
    fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) => gl::Color4s;
    fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) => gl::Color4i;
    fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) => gl::Color4f;
    fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) => gl::Color4d;
    fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) => gl::Color4ub;
    fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) => gl::Color4us;
    fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) => gl::Color4ui;
    fn glColor4bv(v: *const GLbyte) => gl::Color4bv;
    fn glColor4sv(v: *const GLshort) => gl::Color4sv;
    fn glColor4iv(v: *const GLint) => gl::Color4iv;
    fn glColor4fv(v: *const GLfloat) => gl::Color4fv;
    fn glColor4dv(v: *const GLdouble) => gl::Color4dv;
    fn glColor4ubv(v: *const GLubyte) => gl::Color4ubv;
    fn glColor4usv(v: *const GLushort) => gl::Color4usv;
    fn glColor4uiv(v: *const GLuint) => gl::Color4uiv;

    // Current secondary colour (GL 1.4).
    fn glSecondaryColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) => gl::SecondaryColor3b;
    fn glSecondaryColor3s(red: GLshort, green: GLshort, blue: GLshort) => gl::SecondaryColor3s;
    fn glSecondaryColor3i(red: GLint, green: GLint, blue: GLint) => gl::SecondaryColor3i;
    fn glSecondaryColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) => gl::SecondaryColor3f;
    fn glSecondaryColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) => gl::SecondaryColor3d;
    fn glSecondaryColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) => gl::SecondaryColor3ub;
    fn glSecondaryColor3us(red: GLushort, green: GLushort, blue: GLushort) => gl::SecondaryColor3us;
    fn glSecondaryColor3ui(red: GLuint, green: GLuint, blue: GLuint) => gl::SecondaryColor3ui;
    fn glSecondaryColor3bv(v: *const GLbyte) => gl::SecondaryColor3bv;
    fn glSecondaryColor3sv(v: *const GLshort) => gl::SecondaryColor3sv;
    fn glSecondaryColor3iv(v: *const GLint) => gl::SecondaryColor3iv;
    fn glSecondaryColor3fv(v: *const GLfloat) => gl::SecondaryColor3fv;
    fn glSecondaryColor3dv(v: *const GLdouble) => gl::SecondaryColor3dv;
    fn glSecondaryColor3ubv(v: *const GLubyte) => gl::SecondaryColor3ubv;
    fn glSecondaryColor3usv(v: *const GLushort) => gl::SecondaryColor3usv;
    fn glSecondaryColor3uiv(v: *const GLuint) => gl::SecondaryColor3uiv;

    // Current normal (§2.7): integers normalised as table 2.9.
    fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) => gl::Normal3b;
    fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) => gl::Normal3s;
    fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) => gl::Normal3i;
    fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) => gl::Normal3f;
    fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) => gl::Normal3d;
    fn glNormal3bv(v: *const GLbyte) => gl::Normal3bv;
    fn glNormal3sv(v: *const GLshort) => gl::Normal3sv;
    fn glNormal3iv(v: *const GLint) => gl::Normal3iv;
    fn glNormal3fv(v: *const GLfloat) => gl::Normal3fv;
    fn glNormal3dv(v: *const GLdouble) => gl::Normal3dv;

    // Current texture coordinates (§2.7): missing t and r are 0, missing q is 1.
    fn glTexCoord1s(s: GLshort) => gl::TexCoord1s;
    fn glTexCoord1i(s: GLint) => gl::TexCoord1i;
    fn glTexCoord1f(s: GLfloat) => gl::TexCoord1f;
    fn glTexCoord1d(s: GLdouble) => gl::TexCoord1d;
    fn glTexCoord1sv(v: *const GLshort) => gl::TexCoord1sv;
    fn glTexCoord1iv(v: *const GLint) => gl::TexCoord1iv;
    fn glTexCoord1fv(v: *const GLfloat) => gl::TexCoord1fv;
    fn glTexCoord1dv(v: *const GLdouble) => gl::TexCoord1dv;
    fn glTexCoord2s(s: GLshort, t: GLshort) => gl::TexCoord2s;
    fn glTexCoord2i(s: GLint, t: GLint) => gl::TexCoord2i;
    fn glTexCoord2f(s: GLfloat, t: GLfloat) => gl::TexCoord2f;
    fn glTexCoord2d(s: GLdouble, t: GLdouble) => gl::TexCoord2d;
    fn glTexCoord2sv(v: *const GLshort) => gl::TexCoord2sv;
    fn glTexCoord2iv(v: *const GLint) => gl::TexCoord2iv;
    fn glTexCoord2fv(v: *const GLfloat) => gl::TexCoord2fv;
    fn glTexCoord2dv(v: *const GLdouble) => gl::TexCoord2dv;
    fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) => gl::TexCoord3s;
    fn glTexCoord3i(s: GLint, t: GLint, r: GLint) => gl::TexCoord3i;
    fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) => gl::TexCoord3f;
    fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) => gl::TexCoord3d;
    fn glTexCoord3sv(v: *const GLshort) => gl::TexCoord3sv;
    fn glTexCoord3iv(v: *const GLint) => gl::TexCoord3iv;
    fn glTexCoord3fv(v: *const GLfloat) => gl::TexCoord3fv;
    fn glTexCoord3dv(v: *const GLdouble) => gl::TexCoord3dv;
    fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) => gl::TexCoord4s;
    fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) => gl::TexCoord4i;
    fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) => gl::TexCoord4f;
    fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) => gl::TexCoord4d;
    fn glTexCoord4sv(v: *const GLshort) => gl::TexCoord4sv;
    fn glTexCoord4iv(v: *const GLint) => gl::TexCoord4iv;
    fn glTexCoord4fv(v: *const GLfloat) => gl::TexCoord4fv;
    fn glTexCoord4dv(v: *const GLdouble) => gl::TexCoord4dv;

    // Texture coordinates of a given unit (GL 1.3).
    fn glMultiTexCoord1s(target: GLenum, s: GLshort) => gl::MultiTexCoord1s;
    fn glMultiTexCoord1i(target: GLenum, s: GLint) => gl::MultiTexCoord1i;
    fn glMultiTexCoord1f(target: GLenum, s: GLfloat) => gl::MultiTexCoord1f;
    fn glMultiTexCoord1d(target: GLenum, s: GLdouble) => gl::MultiTexCoord1d;
    fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) => gl::MultiTexCoord1sv;
    fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) => gl::MultiTexCoord1iv;
    fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord1fv;
    fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord1dv;
    fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) => gl::MultiTexCoord2s;
    fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) => gl::MultiTexCoord2i;
    fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) => gl::MultiTexCoord2f;
    fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) => gl::MultiTexCoord2d;
    fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) => gl::MultiTexCoord2sv;
    fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) => gl::MultiTexCoord2iv;
    fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord2fv;
    fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord2dv;
    fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) => gl::MultiTexCoord3s;
    fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) => gl::MultiTexCoord3i;
    fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) => gl::MultiTexCoord3f;
    fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) => gl::MultiTexCoord3d;
    fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) => gl::MultiTexCoord3sv;
    fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) => gl::MultiTexCoord3iv;
    fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord3fv;
    fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord3dv;
    fn glMultiTexCoord4s(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) => gl::MultiTexCoord4s;
    fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) => gl::MultiTexCoord4i;
    fn glMultiTexCoord4f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) => gl::MultiTexCoord4f;
    fn glMultiTexCoord4d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) => gl::MultiTexCoord4d;
    fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) => gl::MultiTexCoord4sv;
    fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) => gl::MultiTexCoord4iv;
    fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord4fv;
    fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord4dv;

    // Fog coordinate (GL 1.4), edge flag, colour index (§2.7).
    fn glFogCoordf(coord: GLfloat) => gl::FogCoordf;
    fn glFogCoordd(coord: GLdouble) => gl::FogCoordd;
    fn glFogCoordfv(coord: *const GLfloat) => gl::FogCoordfv;
    fn glFogCoorddv(coord: *const GLdouble) => gl::FogCoorddv;
    fn glEdgeFlag(flag: GLboolean) => gl::EdgeFlag;
    fn glEdgeFlagv(flag: *const GLboolean) => gl::EdgeFlagv;
    fn glIndexs(c: GLshort) => gl::Indexs;
    fn glIndexi(c: GLint) => gl::Indexi;
    fn glIndexf(c: GLfloat) => gl::Indexf;
    fn glIndexd(c: GLdouble) => gl::Indexd;
    fn glIndexub(c: GLubyte) => gl::Indexub;
    fn glIndexsv(c: *const GLshort) => gl::Indexsv;
    fn glIndexiv(c: *const GLint) => gl::Indexiv;
    fn glIndexfv(c: *const GLfloat) => gl::Indexfv;
    fn glIndexdv(c: *const GLdouble) => gl::Indexdv;
    fn glIndexubv(c: *const GLubyte) => gl::Indexubv;

    // Rectangles (§2.10).
    fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) => gl::Rects;
    fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) => gl::Recti;
    fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) => gl::Rectf;
    fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) => gl::Rectd;
    fn glRectsv(v1: *const GLshort, v2: *const GLshort) => gl::Rectsv;
    fn glRectiv(v1: *const GLint, v2: *const GLint) => gl::Rectiv;
    fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) => gl::Rectfv;
    fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) => gl::Rectdv;

    // Matrices (§2.11.2): pointers to 16 values, column-major (row-major for Transpose, GL 1.3).
    fn glMatrixMode(mode: GLenum) => gl::MatrixMode;
    fn glLoadIdentity() => gl::LoadIdentity;
    fn glLoadMatrixf(m: *const GLfloat) => gl::LoadMatrixf;
    fn glLoadMatrixd(m: *const GLdouble) => gl::LoadMatrixd;
    fn glMultMatrixf(m: *const GLfloat) => gl::MultMatrixf;
    fn glMultMatrixd(m: *const GLdouble) => gl::MultMatrixd;
    fn glLoadTransposeMatrixf(m: *const GLfloat) => gl::LoadTransposeMatrixf;
    fn glLoadTransposeMatrixd(m: *const GLdouble) => gl::LoadTransposeMatrixd;
    fn glMultTransposeMatrixf(m: *const GLfloat) => gl::MultTransposeMatrixf;
    fn glMultTransposeMatrixd(m: *const GLdouble) => gl::MultTransposeMatrixd;
    fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) => gl::Translatef;
    fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) => gl::Translated;
    fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) => gl::Rotatef;
    fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) => gl::Rotated;
    fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) => gl::Scalef;
    fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) => gl::Scaled;
    fn glFrustum(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, near_val: GLdouble, far_val: GLdouble) => gl::Frustum;
    fn glOrtho(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, near_val: GLdouble, far_val: GLdouble) => gl::Ortho;
    fn glPushMatrix() => gl::PushMatrix;
    fn glPopMatrix() => gl::PopMatrix;

    // User clip planes (§2.12).
    fn glClipPlane(plane: GLenum, equation: *const GLdouble) => gl::ClipPlane;
    fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) => gl::GetClipPlane;

    // Lighting (§2.14.1-2.14.3).
    fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) => gl::Lightf;
    fn glLighti(light: GLenum, pname: GLenum, param: GLint) => gl::Lighti;
    fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) => gl::Lightfv;
    fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) => gl::Lightiv;
    fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) => gl::GetLightfv;
    fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) => gl::GetLightiv;
    fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) => gl::Materialf;
    fn glMateriali(face: GLenum, pname: GLenum, param: GLint) => gl::Materiali;
    fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) => gl::Materialfv;
    fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) => gl::Materialiv;
    fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) => gl::GetMaterialfv;
    fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) => gl::GetMaterialiv;
    fn glLightModelf(pname: GLenum, param: GLfloat) => gl::LightModelf;
    fn glLightModeli(pname: GLenum, param: GLint) => gl::LightModeli;
    fn glLightModelfv(pname: GLenum, params: *const GLfloat) => gl::LightModelfv;
    fn glLightModeliv(pname: GLenum, params: *const GLint) => gl::LightModeliv;
    fn glColorMaterial(face: GLenum, mode: GLenum) => gl::ColorMaterial;

    // Polygon rasterization (§3.5): facing and culling, stipple, mode, offset.
    fn glFrontFace(mode: GLenum) => gl::FrontFace;
    fn glCullFace(mode: GLenum) => gl::CullFace;
    fn glPolygonStipple(mask: *const GLubyte) => gl::PolygonStipple;
    fn glGetPolygonStipple(mask: *mut GLubyte) => gl::GetPolygonStipple;
    fn glPolygonMode(face: GLenum, mode: GLenum) => gl::PolygonMode;
    fn glPolygonOffset(factor: GLfloat, units: GLfloat) => gl::PolygonOffset;

    // Lines and points (§3.3–3.4): width, stipple, size, point parameters (GL 1.4).
    fn glLineWidth(width: GLfloat) => gl::LineWidth;
    fn glLineStipple(factor: GLint, pattern: GLushort) => gl::LineStipple;
    fn glPointSize(size: GLfloat) => gl::PointSize;
    fn glPointParameterf(pname: GLenum, param: GLfloat) => gl::PointParameterf;
    fn glPointParameterfv(pname: GLenum, params: *const GLfloat) => gl::PointParameterfv;
    fn glPointParameteri(pname: GLenum, param: GLint) => gl::PointParameteri;
    fn glPointParameteriv(pname: GLenum, params: *const GLint) => gl::PointParameteriv;

    // Fog (§3.10).
    fn glFogf(pname: GLenum, param: GLfloat) => gl::Fogf;
    fn glFogi(pname: GLenum, param: GLint) => gl::Fogi;
    fn glFogfv(pname: GLenum, params: *const GLfloat) => gl::Fogfv;
    fn glFogiv(pname: GLenum, params: *const GLint) => gl::Fogiv;

    // Vertex arrays (GL 2.1 §2.8) and drawing from them.
    fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::VertexPointer;
    fn glNormalPointer(type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::NormalPointer;
    fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::ColorPointer;
    fn glSecondaryColorPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::SecondaryColorPointer;
    fn glIndexPointer(type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::IndexPointer;
    fn glFogCoordPointer(type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::FogCoordPointer;
    fn glTexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::TexCoordPointer;
    fn glEdgeFlagPointer(stride: GLsizei, pointer: *const c_void) => gl::EdgeFlagPointer;
    fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) => gl::InterleavedArrays;
    fn glEnableClientState(array: GLenum) => gl::EnableClientState;
    fn glDisableClientState(array: GLenum) => gl::DisableClientState;
    fn glClientActiveTexture(texture: GLenum) => gl::ClientActiveTexture;
    fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) => gl::GetPointerv;
    fn glArrayElement(i: GLint) => gl::ArrayElement;
    fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) => gl::DrawArrays;
    fn glDrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const c_void) => gl::DrawElements;
    fn glDrawRangeElements(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, type_: GLenum, indices: *const c_void) => gl::DrawRangeElements;
    fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) => gl::MultiDrawArrays;
    fn glMultiDrawElements(mode: GLenum, count: *const GLsizei, type_: GLenum, indices: *const *const c_void, primcount: GLsizei) => gl::MultiDrawElements;

    // Generic vertex attributes (§2.7, §2.8, §6.1.15).
    fn glVertexAttribPointer(index: GLuint, size: GLint, type_: GLenum, normalized: GLboolean, stride: GLsizei, pointer: *const c_void) => gl::VertexAttribPointer;
    fn glEnableVertexAttribArray(index: GLuint) => gl::EnableVertexAttribArray;
    fn glDisableVertexAttribArray(index: GLuint) => gl::DisableVertexAttribArray;
    fn glGetVertexAttribfv(index: GLuint, pname: GLenum, params: *mut GLfloat) => gl::GetVertexAttribfv;
    fn glGetVertexAttribiv(index: GLuint, pname: GLenum, params: *mut GLint) => gl::GetVertexAttribiv;
    fn glGetVertexAttribdv(index: GLuint, pname: GLenum, params: *mut GLdouble) => gl::GetVertexAttribdv;
    fn glGetVertexAttribPointerv(index: GLuint, pname: GLenum, pointer: *mut *mut c_void) => gl::GetVertexAttribPointerv;
    fn glVertexAttrib1s(index: GLuint, x: GLshort) => gl::VertexAttrib1s;
    fn glVertexAttrib1sv(index: GLuint, v: *const GLshort) => gl::VertexAttrib1sv;
    fn glVertexAttrib1f(index: GLuint, x: GLfloat) => gl::VertexAttrib1f;
    fn glVertexAttrib1fv(index: GLuint, v: *const GLfloat) => gl::VertexAttrib1fv;
    fn glVertexAttrib1d(index: GLuint, x: GLdouble) => gl::VertexAttrib1d;
    fn glVertexAttrib1dv(index: GLuint, v: *const GLdouble) => gl::VertexAttrib1dv;
    fn glVertexAttrib2s(index: GLuint, x: GLshort, y: GLshort) => gl::VertexAttrib2s;
    fn glVertexAttrib2sv(index: GLuint, v: *const GLshort) => gl::VertexAttrib2sv;
    fn glVertexAttrib2f(index: GLuint, x: GLfloat, y: GLfloat) => gl::VertexAttrib2f;
    fn glVertexAttrib2fv(index: GLuint, v: *const GLfloat) => gl::VertexAttrib2fv;
    fn glVertexAttrib2d(index: GLuint, x: GLdouble, y: GLdouble) => gl::VertexAttrib2d;
    fn glVertexAttrib2dv(index: GLuint, v: *const GLdouble) => gl::VertexAttrib2dv;
    fn glVertexAttrib3s(index: GLuint, x: GLshort, y: GLshort, z: GLshort) => gl::VertexAttrib3s;
    fn glVertexAttrib3sv(index: GLuint, v: *const GLshort) => gl::VertexAttrib3sv;
    fn glVertexAttrib3f(index: GLuint, x: GLfloat, y: GLfloat, z: GLfloat) => gl::VertexAttrib3f;
    fn glVertexAttrib3fv(index: GLuint, v: *const GLfloat) => gl::VertexAttrib3fv;
    fn glVertexAttrib3d(index: GLuint, x: GLdouble, y: GLdouble, z: GLdouble) => gl::VertexAttrib3d;
    fn glVertexAttrib3dv(index: GLuint, v: *const GLdouble) => gl::VertexAttrib3dv;
    fn glVertexAttrib4s(index: GLuint, x: GLshort, y: GLshort, z: GLshort, w: GLshort) => gl::VertexAttrib4s;
    fn glVertexAttrib4sv(index: GLuint, v: *const GLshort) => gl::VertexAttrib4sv;
    fn glVertexAttrib4f(index: GLuint, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) => gl::VertexAttrib4f;
    fn glVertexAttrib4fv(index: GLuint, v: *const GLfloat) => gl::VertexAttrib4fv;
    fn glVertexAttrib4d(index: GLuint, x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) => gl::VertexAttrib4d;
    fn glVertexAttrib4dv(index: GLuint, v: *const GLdouble) => gl::VertexAttrib4dv;
    fn glVertexAttrib4bv(index: GLuint, v: *const GLbyte) => gl::VertexAttrib4bv;
    fn glVertexAttrib4iv(index: GLuint, v: *const GLint) => gl::VertexAttrib4iv;
    fn glVertexAttrib4ubv(index: GLuint, v: *const GLubyte) => gl::VertexAttrib4ubv;
    fn glVertexAttrib4usv(index: GLuint, v: *const GLushort) => gl::VertexAttrib4usv;
    fn glVertexAttrib4uiv(index: GLuint, v: *const GLuint) => gl::VertexAttrib4uiv;
    fn glVertexAttrib4Nbv(index: GLuint, v: *const GLbyte) => gl::VertexAttrib4Nbv;
    fn glVertexAttrib4Nsv(index: GLuint, v: *const GLshort) => gl::VertexAttrib4Nsv;
    fn glVertexAttrib4Niv(index: GLuint, v: *const GLint) => gl::VertexAttrib4Niv;
    fn glVertexAttrib4Nubv(index: GLuint, v: *const GLubyte) => gl::VertexAttrib4Nubv;
    fn glVertexAttrib4Nusv(index: GLuint, v: *const GLushort) => gl::VertexAttrib4Nusv;
    fn glVertexAttrib4Nuiv(index: GLuint, v: *const GLuint) => gl::VertexAttrib4Nuiv;
    fn glVertexAttrib4Nub(index: GLuint, x: GLubyte, y: GLubyte, z: GLubyte, w: GLubyte) => gl::VertexAttrib4Nub;

    // Textures (GL 2.1 §3.8, §6.1.3–§6.1.4).
    fn glGenTextures(n: GLsizei, textures: *mut GLuint) => gl::GenTextures;
    fn glDeleteTextures(n: GLsizei, textures: *const GLuint) => gl::DeleteTextures;
    fn glBindTexture(target: GLenum, texture: GLuint) => gl::BindTexture;
    fn glIsTexture(texture: GLuint) -> GLboolean => gl::IsTexture;
    fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) => gl::PrioritizeTextures;
    fn glAreTexturesResident(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean => gl::AreTexturesResident;
    fn glActiveTexture(texture: GLenum) => gl::ActiveTexture;
    fn glTexImage1D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, border: GLint, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexImage1D;
    fn glTexImage2D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, border: GLint, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexImage2D;
    fn glTexImage3D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexImage3D;
    fn glTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexSubImage1D;
    fn glTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexSubImage2D;
    fn glTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexSubImage3D;
    fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, type_: GLenum, pixels: *mut c_void) => gl::GetTexImage;
    fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) => gl::TexParameteri;
    fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) => gl::TexParameterf;
    fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) => gl::TexParameteriv;
    fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) => gl::TexParameterfv;
    fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) => gl::GetTexParameteriv;
    fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) => gl::GetTexParameterfv;
    fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) => gl::GetTexLevelParameteriv;
    fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) => gl::GetTexLevelParameterfv;
    fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) => gl::TexEnvi;
    fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) => gl::TexEnvf;
    fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) => gl::TexEnviv;
    fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) => gl::TexEnvfv;
    fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) => gl::GetTexEnviv;
    fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) => gl::GetTexEnvfv;
    fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) => gl::TexGeni;
    fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) => gl::TexGenf;
    fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) => gl::TexGend;
    fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) => gl::TexGeniv;
    fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) => gl::TexGenfv;
    fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) => gl::TexGendv;
    fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) => gl::GetTexGeniv;
    fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) => gl::GetTexGenfv;
    fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) => gl::GetTexGendv;
    fn glCopyTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) => gl::CopyTexImage1D;
    fn glCopyTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) => gl::CopyTexImage2D;
    fn glCopyTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) => gl::CopyTexSubImage1D;
    fn glCopyTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) => gl::CopyTexSubImage2D;
    fn glCopyTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) => gl::CopyTexSubImage3D;
    fn glGenerateMipmap(target: GLenum) => gl::GenerateMipmap;
    fn glGenerateMipmapEXT(target: GLenum) => gl::GenerateMipmap;
    // Evaluators (§5.1).
    fn glMap1f(target: GLenum, u1: GLfloat, u2: GLfloat, stride: GLint, order: GLint, points: *const GLfloat) => gl::Map1f;
    fn glMap1d(target: GLenum, u1: GLdouble, u2: GLdouble, stride: GLint, order: GLint, points: *const GLdouble) => gl::Map1d;
    fn glMap2f(target: GLenum, u1: GLfloat, u2: GLfloat, ustride: GLint, uorder: GLint, v1: GLfloat, v2: GLfloat, vstride: GLint, vorder: GLint, points: *const GLfloat) => gl::Map2f;
    fn glMap2d(target: GLenum, u1: GLdouble, u2: GLdouble, ustride: GLint, uorder: GLint, v1: GLdouble, v2: GLdouble, vstride: GLint, vorder: GLint, points: *const GLdouble) => gl::Map2d;
    fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) => gl::GetMapfv;
    fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) => gl::GetMapdv;
    fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) => gl::GetMapiv;
    fn glEvalCoord1f(u: GLfloat) => gl::EvalCoord1f;
    fn glEvalCoord1d(u: GLdouble) => gl::EvalCoord1d;
    fn glEvalCoord1fv(u: *const GLfloat) => gl::EvalCoord1fv;
    fn glEvalCoord1dv(u: *const GLdouble) => gl::EvalCoord1dv;
    fn glEvalCoord2f(u: GLfloat, v: GLfloat) => gl::EvalCoord2f;
    fn glEvalCoord2d(u: GLdouble, v: GLdouble) => gl::EvalCoord2d;
    fn glEvalCoord2fv(u: *const GLfloat) => gl::EvalCoord2fv;
    fn glEvalCoord2dv(u: *const GLdouble) => gl::EvalCoord2dv;
    fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) => gl::MapGrid1f;
    fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) => gl::MapGrid1d;
    fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) => gl::MapGrid2f;
    fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) => gl::MapGrid2d;
    fn glEvalPoint1(i: GLint) => gl::EvalPoint1;
    fn glEvalPoint2(i: GLint, j: GLint) => gl::EvalPoint2;
    fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) => gl::EvalMesh1;
    fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) => gl::EvalMesh2;

    // Selection and feedback (§5.2–§5.3).
    fn glRenderMode(mode: GLenum) -> GLint => gl::RenderMode;
    fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) => gl::SelectBuffer;
    fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) => gl::FeedbackBuffer;
    fn glPassThrough(token: GLfloat) => gl::PassThrough;
    fn glInitNames() => gl::InitNames;
    fn glPushName(name: GLuint) => gl::PushName;
    fn glPopName() => gl::PopName;
    fn glLoadName(name: GLuint) => gl::LoadName;

    // Vertex array objects (GL 3.0 §2.10, ARB_vertex_array_object).
    fn glGenVertexArrays(n: GLsizei, arrays: *mut GLuint) => gl::GenVertexArrays;
    fn glDeleteVertexArrays(n: GLsizei, arrays: *const GLuint) => gl::DeleteVertexArrays;
    fn glBindVertexArray(array: GLuint) => gl::BindVertexArray;
    fn glIsVertexArray(array: GLuint) -> GLboolean => gl::IsVertexArray;

    // Display lists (§5.4).
    fn glGenLists(range: GLsizei) -> GLuint => gl::GenLists;
    fn glNewList(list: GLuint, mode: GLenum) => gl::NewList;
    fn glEndList() => gl::EndList;
    fn glCallList(list: GLuint) => gl::CallList;
    fn glCallLists(n: GLsizei, type_: GLenum, lists: *const c_void) => gl::CallLists;
    fn glListBase(base: GLuint) => gl::ListBase;
    fn glDeleteLists(list: GLuint, range: GLsizei) => gl::DeleteLists;
    fn glIsList(list: GLuint) -> GLboolean => gl::IsList;

    // Extension aliases (the ARB and EXT names that GL 1.x programs link against or
    // look up; each forwards to its core function, GL 2.1 appendices C–J).
    fn glBlendFuncSeparateEXT(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) => gl::BlendFuncSeparate;
    fn glBlendEquationEXT(mode: GLenum) => gl::BlendEquation;
    fn glBlendColorEXT(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) => gl::BlendColor;
    fn glWindowPos2sARB(x: GLshort, y: GLshort) => gl::WindowPos2s;
    fn glWindowPos2svARB(v: *const GLshort) => gl::WindowPos2sv;
    fn glWindowPos2iARB(x: GLint, y: GLint) => gl::WindowPos2i;
    fn glWindowPos2ivARB(v: *const GLint) => gl::WindowPos2iv;
    fn glWindowPos2fARB(x: GLfloat, y: GLfloat) => gl::WindowPos2f;
    fn glWindowPos2fvARB(v: *const GLfloat) => gl::WindowPos2fv;
    fn glWindowPos2dARB(x: GLdouble, y: GLdouble) => gl::WindowPos2d;
    fn glWindowPos2dvARB(v: *const GLdouble) => gl::WindowPos2dv;
    fn glWindowPos3sARB(x: GLshort, y: GLshort, z: GLshort) => gl::WindowPos3s;
    fn glWindowPos3svARB(v: *const GLshort) => gl::WindowPos3sv;
    fn glWindowPos3iARB(x: GLint, y: GLint, z: GLint) => gl::WindowPos3i;
    fn glWindowPos3ivARB(v: *const GLint) => gl::WindowPos3iv;
    fn glWindowPos3fARB(x: GLfloat, y: GLfloat, z: GLfloat) => gl::WindowPos3f;
    fn glWindowPos3fvARB(v: *const GLfloat) => gl::WindowPos3fv;
    fn glWindowPos3dARB(x: GLdouble, y: GLdouble, z: GLdouble) => gl::WindowPos3d;
    fn glWindowPos3dvARB(v: *const GLdouble) => gl::WindowPos3dv;
    fn glGenBuffersARB(n: GLsizei, buffers: *mut GLuint) => gl::GenBuffers;
    fn glDeleteBuffersARB(n: GLsizei, buffers: *const GLuint) => gl::DeleteBuffers;
    fn glBindBufferARB(target: GLenum, buffer: GLuint) => gl::BindBuffer;
    fn glIsBufferARB(buffer: GLuint) -> GLboolean => gl::IsBuffer;
    fn glBufferDataARB(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) => gl::BufferData;
    fn glBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) => gl::BufferSubData;
    fn glGetBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) => gl::GetBufferSubData;
    fn glMapBufferARB(target: GLenum, access: GLenum) -> *mut c_void => gl::MapBuffer;
    fn glUnmapBufferARB(target: GLenum) -> GLboolean => gl::UnmapBuffer;
    fn glGetBufferParameterivARB(target: GLenum, pname: GLenum, params: *mut GLint) => gl::GetBufferParameteriv;
    fn glGetBufferPointervARB(target: GLenum, pname: GLenum, params: *mut *mut c_void) => gl::GetBufferPointerv;
    fn glSecondaryColor3bEXT(red: GLbyte, green: GLbyte, blue: GLbyte) => gl::SecondaryColor3b;
    fn glSecondaryColor3sEXT(red: GLshort, green: GLshort, blue: GLshort) => gl::SecondaryColor3s;
    fn glSecondaryColor3iEXT(red: GLint, green: GLint, blue: GLint) => gl::SecondaryColor3i;
    fn glSecondaryColor3fEXT(red: GLfloat, green: GLfloat, blue: GLfloat) => gl::SecondaryColor3f;
    fn glSecondaryColor3dEXT(red: GLdouble, green: GLdouble, blue: GLdouble) => gl::SecondaryColor3d;
    fn glSecondaryColor3ubEXT(red: GLubyte, green: GLubyte, blue: GLubyte) => gl::SecondaryColor3ub;
    fn glSecondaryColor3usEXT(red: GLushort, green: GLushort, blue: GLushort) => gl::SecondaryColor3us;
    fn glSecondaryColor3uiEXT(red: GLuint, green: GLuint, blue: GLuint) => gl::SecondaryColor3ui;
    fn glSecondaryColor3bvEXT(v: *const GLbyte) => gl::SecondaryColor3bv;
    fn glSecondaryColor3svEXT(v: *const GLshort) => gl::SecondaryColor3sv;
    fn glSecondaryColor3ivEXT(v: *const GLint) => gl::SecondaryColor3iv;
    fn glSecondaryColor3fvEXT(v: *const GLfloat) => gl::SecondaryColor3fv;
    fn glSecondaryColor3dvEXT(v: *const GLdouble) => gl::SecondaryColor3dv;
    fn glSecondaryColor3ubvEXT(v: *const GLubyte) => gl::SecondaryColor3ubv;
    fn glSecondaryColor3usvEXT(v: *const GLushort) => gl::SecondaryColor3usv;
    fn glSecondaryColor3uivEXT(v: *const GLuint) => gl::SecondaryColor3uiv;
    fn glMultiTexCoord1sARB(target: GLenum, s: GLshort) => gl::MultiTexCoord1s;
    fn glMultiTexCoord1iARB(target: GLenum, s: GLint) => gl::MultiTexCoord1i;
    fn glMultiTexCoord1fARB(target: GLenum, s: GLfloat) => gl::MultiTexCoord1f;
    fn glMultiTexCoord1dARB(target: GLenum, s: GLdouble) => gl::MultiTexCoord1d;
    fn glMultiTexCoord1svARB(target: GLenum, v: *const GLshort) => gl::MultiTexCoord1sv;
    fn glMultiTexCoord1ivARB(target: GLenum, v: *const GLint) => gl::MultiTexCoord1iv;
    fn glMultiTexCoord1fvARB(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord1fv;
    fn glMultiTexCoord1dvARB(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord1dv;
    fn glMultiTexCoord2sARB(target: GLenum, s: GLshort, t: GLshort) => gl::MultiTexCoord2s;
    fn glMultiTexCoord2iARB(target: GLenum, s: GLint, t: GLint) => gl::MultiTexCoord2i;
    fn glMultiTexCoord2fARB(target: GLenum, s: GLfloat, t: GLfloat) => gl::MultiTexCoord2f;
    fn glMultiTexCoord2dARB(target: GLenum, s: GLdouble, t: GLdouble) => gl::MultiTexCoord2d;
    fn glMultiTexCoord2svARB(target: GLenum, v: *const GLshort) => gl::MultiTexCoord2sv;
    fn glMultiTexCoord2ivARB(target: GLenum, v: *const GLint) => gl::MultiTexCoord2iv;
    fn glMultiTexCoord2fvARB(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord2fv;
    fn glMultiTexCoord2dvARB(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord2dv;
    fn glMultiTexCoord3sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort) => gl::MultiTexCoord3s;
    fn glMultiTexCoord3iARB(target: GLenum, s: GLint, t: GLint, r: GLint) => gl::MultiTexCoord3i;
    fn glMultiTexCoord3fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) => gl::MultiTexCoord3f;
    fn glMultiTexCoord3dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) => gl::MultiTexCoord3d;
    fn glMultiTexCoord3svARB(target: GLenum, v: *const GLshort) => gl::MultiTexCoord3sv;
    fn glMultiTexCoord3ivARB(target: GLenum, v: *const GLint) => gl::MultiTexCoord3iv;
    fn glMultiTexCoord3fvARB(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord3fv;
    fn glMultiTexCoord3dvARB(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord3dv;
    fn glMultiTexCoord4sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) => gl::MultiTexCoord4s;
    fn glMultiTexCoord4iARB(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) => gl::MultiTexCoord4i;
    fn glMultiTexCoord4fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) => gl::MultiTexCoord4f;
    fn glMultiTexCoord4dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) => gl::MultiTexCoord4d;
    fn glMultiTexCoord4svARB(target: GLenum, v: *const GLshort) => gl::MultiTexCoord4sv;
    fn glMultiTexCoord4ivARB(target: GLenum, v: *const GLint) => gl::MultiTexCoord4iv;
    fn glMultiTexCoord4fvARB(target: GLenum, v: *const GLfloat) => gl::MultiTexCoord4fv;
    fn glMultiTexCoord4dvARB(target: GLenum, v: *const GLdouble) => gl::MultiTexCoord4dv;
    fn glFogCoordfEXT(coord: GLfloat) => gl::FogCoordf;
    fn glFogCoorddEXT(coord: GLdouble) => gl::FogCoordd;
    fn glFogCoordfvEXT(coord: *const GLfloat) => gl::FogCoordfv;
    fn glFogCoorddvEXT(coord: *const GLdouble) => gl::FogCoorddv;
    fn glLoadTransposeMatrixfARB(m: *const GLfloat) => gl::LoadTransposeMatrixf;
    fn glLoadTransposeMatrixdARB(m: *const GLdouble) => gl::LoadTransposeMatrixd;
    fn glMultTransposeMatrixfARB(m: *const GLfloat) => gl::MultTransposeMatrixf;
    fn glMultTransposeMatrixdARB(m: *const GLdouble) => gl::MultTransposeMatrixd;
    fn glPointParameterfARB(pname: GLenum, param: GLfloat) => gl::PointParameterf;
    fn glPointParameterfEXT(pname: GLenum, param: GLfloat) => gl::PointParameterf;
    fn glPointParameterfvARB(pname: GLenum, params: *const GLfloat) => gl::PointParameterfv;
    fn glPointParameterfvEXT(pname: GLenum, params: *const GLfloat) => gl::PointParameterfv;
    fn glSecondaryColorPointerEXT(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::SecondaryColorPointer;
    fn glFogCoordPointerEXT(type_: GLenum, stride: GLsizei, pointer: *const c_void) => gl::FogCoordPointer;
    fn glClientActiveTextureARB(texture: GLenum) => gl::ClientActiveTexture;
    fn glDrawRangeElementsEXT(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, type_: GLenum, indices: *const c_void) => gl::DrawRangeElements;
    fn glMultiDrawArraysEXT(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) => gl::MultiDrawArrays;
    fn glMultiDrawElementsEXT(mode: GLenum, count: *const GLsizei, type_: GLenum, indices: *const *const c_void, primcount: GLsizei) => gl::MultiDrawElements;
    fn glVertexAttribPointerARB(index: GLuint, size: GLint, type_: GLenum, normalized: GLboolean, stride: GLsizei, pointer: *const c_void) => gl::VertexAttribPointer;
    fn glEnableVertexAttribArrayARB(index: GLuint) => gl::EnableVertexAttribArray;
    fn glDisableVertexAttribArrayARB(index: GLuint) => gl::DisableVertexAttribArray;
    fn glGetVertexAttribfvARB(index: GLuint, pname: GLenum, params: *mut GLfloat) => gl::GetVertexAttribfv;
    fn glGetVertexAttribivARB(index: GLuint, pname: GLenum, params: *mut GLint) => gl::GetVertexAttribiv;
    fn glGetVertexAttribdvARB(index: GLuint, pname: GLenum, params: *mut GLdouble) => gl::GetVertexAttribdv;
    fn glGetVertexAttribPointervARB(index: GLuint, pname: GLenum, pointer: *mut *mut c_void) => gl::GetVertexAttribPointerv;
    fn glVertexAttrib1sARB(index: GLuint, x: GLshort) => gl::VertexAttrib1s;
    fn glVertexAttrib1svARB(index: GLuint, v: *const GLshort) => gl::VertexAttrib1sv;
    fn glVertexAttrib1fARB(index: GLuint, x: GLfloat) => gl::VertexAttrib1f;
    fn glVertexAttrib1fvARB(index: GLuint, v: *const GLfloat) => gl::VertexAttrib1fv;
    fn glVertexAttrib1dARB(index: GLuint, x: GLdouble) => gl::VertexAttrib1d;
    fn glVertexAttrib1dvARB(index: GLuint, v: *const GLdouble) => gl::VertexAttrib1dv;
    fn glVertexAttrib2sARB(index: GLuint, x: GLshort, y: GLshort) => gl::VertexAttrib2s;
    fn glVertexAttrib2svARB(index: GLuint, v: *const GLshort) => gl::VertexAttrib2sv;
    fn glVertexAttrib2fARB(index: GLuint, x: GLfloat, y: GLfloat) => gl::VertexAttrib2f;
    fn glVertexAttrib2fvARB(index: GLuint, v: *const GLfloat) => gl::VertexAttrib2fv;
    fn glVertexAttrib2dARB(index: GLuint, x: GLdouble, y: GLdouble) => gl::VertexAttrib2d;
    fn glVertexAttrib2dvARB(index: GLuint, v: *const GLdouble) => gl::VertexAttrib2dv;
    fn glVertexAttrib3sARB(index: GLuint, x: GLshort, y: GLshort, z: GLshort) => gl::VertexAttrib3s;
    fn glVertexAttrib3svARB(index: GLuint, v: *const GLshort) => gl::VertexAttrib3sv;
    fn glVertexAttrib3fARB(index: GLuint, x: GLfloat, y: GLfloat, z: GLfloat) => gl::VertexAttrib3f;
    fn glVertexAttrib3fvARB(index: GLuint, v: *const GLfloat) => gl::VertexAttrib3fv;
    fn glVertexAttrib3dARB(index: GLuint, x: GLdouble, y: GLdouble, z: GLdouble) => gl::VertexAttrib3d;
    fn glVertexAttrib3dvARB(index: GLuint, v: *const GLdouble) => gl::VertexAttrib3dv;
    fn glVertexAttrib4sARB(index: GLuint, x: GLshort, y: GLshort, z: GLshort, w: GLshort) => gl::VertexAttrib4s;
    fn glVertexAttrib4svARB(index: GLuint, v: *const GLshort) => gl::VertexAttrib4sv;
    fn glVertexAttrib4fARB(index: GLuint, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) => gl::VertexAttrib4f;
    fn glVertexAttrib4fvARB(index: GLuint, v: *const GLfloat) => gl::VertexAttrib4fv;
    fn glVertexAttrib4dARB(index: GLuint, x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) => gl::VertexAttrib4d;
    fn glVertexAttrib4dvARB(index: GLuint, v: *const GLdouble) => gl::VertexAttrib4dv;
    fn glVertexAttrib4bvARB(index: GLuint, v: *const GLbyte) => gl::VertexAttrib4bv;
    fn glVertexAttrib4ivARB(index: GLuint, v: *const GLint) => gl::VertexAttrib4iv;
    fn glVertexAttrib4ubvARB(index: GLuint, v: *const GLubyte) => gl::VertexAttrib4ubv;
    fn glVertexAttrib4usvARB(index: GLuint, v: *const GLushort) => gl::VertexAttrib4usv;
    fn glVertexAttrib4uivARB(index: GLuint, v: *const GLuint) => gl::VertexAttrib4uiv;
    fn glVertexAttrib4NbvARB(index: GLuint, v: *const GLbyte) => gl::VertexAttrib4Nbv;
    fn glVertexAttrib4NsvARB(index: GLuint, v: *const GLshort) => gl::VertexAttrib4Nsv;
    fn glVertexAttrib4NivARB(index: GLuint, v: *const GLint) => gl::VertexAttrib4Niv;
    fn glVertexAttrib4NubvARB(index: GLuint, v: *const GLubyte) => gl::VertexAttrib4Nubv;
    fn glVertexAttrib4NusvARB(index: GLuint, v: *const GLushort) => gl::VertexAttrib4Nusv;
    fn glVertexAttrib4NuivARB(index: GLuint, v: *const GLuint) => gl::VertexAttrib4Nuiv;
    fn glVertexAttrib4NubARB(index: GLuint, x: GLubyte, y: GLubyte, z: GLubyte, w: GLubyte) => gl::VertexAttrib4Nub;
    fn glGenTexturesEXT(n: GLsizei, textures: *mut GLuint) => gl::GenTextures;
    fn glDeleteTexturesEXT(n: GLsizei, textures: *const GLuint) => gl::DeleteTextures;
    fn glBindTextureEXT(target: GLenum, texture: GLuint) => gl::BindTexture;
    fn glIsTextureEXT(texture: GLuint) -> GLboolean => gl::IsTexture;
    fn glPrioritizeTexturesEXT(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) => gl::PrioritizeTextures;
    fn glAreTexturesResidentEXT(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean => gl::AreTexturesResident;
    fn glActiveTextureARB(texture: GLenum) => gl::ActiveTexture;
    fn glTexSubImage1DEXT(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexSubImage1D;
    fn glTexSubImage2DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexSubImage2D;
    fn glTexSubImage3DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, type_: GLenum, pixels: *const c_void) => gl::TexSubImage3D;
    fn glCopyTexImage1DEXT(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) => gl::CopyTexImage1D;
    fn glCopyTexImage2DEXT(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) => gl::CopyTexImage2D;
    fn glCopyTexSubImage1DEXT(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) => gl::CopyTexSubImage1D;
    fn glCopyTexSubImage2DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) => gl::CopyTexSubImage2D;
    fn glCopyTexSubImage3DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) => gl::CopyTexSubImage3D;
}
