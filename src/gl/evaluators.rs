//! The GL-named evaluator commands (GL 2.1 §5.1): `gl::Map1f`, `gl::EvalCoord2f`,
//! `gl::EvalMesh2`, … forwarding to the `Gl` methods of `api/evaluators.rs`. The map
//! commands read as many values as their order and strides say (`map1_extent`,
//! `map2_extent`); nothing when the arguments are invalid, which the command reports.

use super::{current, null_pointer, slice, slice_mut};
use crate::api::evaluators::{map1_extent, map2_extent};
use crate::types::*;

/// `glMap1f` on the current context.
///
/// # Safety
/// `points` must be valid for `(order − 1) · stride + k` reads (k the target's
/// components) when the other arguments are valid.
pub unsafe fn Map1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    let len = map1_extent(target, stride, order).unwrap_or(0);
    current(|gl| match unsafe { slice(points, len) } {
        Some(p) => gl.map1f(target, u1, u2, stride, order, p),
        None => null_pointer(gl, "glMap1f", "points"),
    })
}

/// `glMap1d` on the current context.
///
/// # Safety
/// As [`Map1f`].
pub unsafe fn Map1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    let len = map1_extent(target, stride, order).unwrap_or(0);
    current(|gl| match unsafe { slice(points, len) } {
        Some(p) => gl.map1d(target, u1, u2, stride, order, p),
        None => null_pointer(gl, "glMap1d", "points"),
    })
}

/// `glMap2f` on the current context.
///
/// # Safety
/// `points` must be valid for `(uorder − 1) · ustride + (vorder − 1) · vstride + k`
/// reads when the other arguments are valid.
#[allow(clippy::too_many_arguments)]
pub unsafe fn Map2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    let len = map2_extent(target, ustride, uorder, vstride, vorder).unwrap_or(0);
    current(|gl| match unsafe { slice(points, len) } {
        Some(p) => gl.map2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, p),
        None => null_pointer(gl, "glMap2f", "points"),
    })
}

/// `glMap2d` on the current context.
///
/// # Safety
/// As [`Map2f`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn Map2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    let len = map2_extent(target, ustride, uorder, vstride, vorder).unwrap_or(0);
    current(|gl| match unsafe { slice(points, len) } {
        Some(p) => gl.map2d(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, p),
        None => null_pointer(gl, "glMap2d", "points"),
    })
}

macro_rules! get_map {
    ($($name:ident($ty:ty) = $call:literal, $convert:expr;)*) => {$(
        #[doc = concat!("`", $call, "` on the current context.")]
        ///
        /// # Safety
        /// `v` must be valid for as many writes as the query has values (the map's
        /// control point values for `GL_COEFF`).
        pub unsafe fn $name(target: GLenum, query: GLenum, v: *mut $ty) {
            current(|gl| {
                let len = gl.get_map_len(target, query);
                match unsafe { slice_mut(v, len) } {
                    Some(out) => {
                        if let Some(values) = gl.get_map(target, query) {
                            for (o, &x) in out.iter_mut().zip(&values) {
                                *o = $convert(x);
                            }
                        }
                    }
                    None => null_pointer(gl, $call, "v"),
                }
            })
        }
    )*};
}

get_map! {
    GetMapfv(GLfloat) = "glGetMapfv", |x: f64| x as f32;
    GetMapdv(GLdouble) = "glGetMapdv", |x: f64| x;
    // §6.1.2: floats to integers round to the nearest.
    GetMapiv(GLint) = "glGetMapiv", |x: f64| x.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32;
}

/// `glEvalCoord1f` on the current context.
pub fn EvalCoord1f(u: GLfloat) {
    current(|gl| gl.eval_coord1f(u))
}

/// `glEvalCoord1d` on the current context.
pub fn EvalCoord1d(u: GLdouble) {
    current(|gl| gl.eval_coord1f(u as f32))
}

/// `glEvalCoord2f` on the current context.
pub fn EvalCoord2f(u: GLfloat, v: GLfloat) {
    current(|gl| gl.eval_coord2f(u, v))
}

/// `glEvalCoord2d` on the current context.
pub fn EvalCoord2d(u: GLdouble, v: GLdouble) {
    current(|gl| gl.eval_coord2f(u as f32, v as f32))
}

macro_rules! eval_coord_vectors {
    ($($name:ident($ty:ty, $n:literal) = $call:literal;)*) => {$(
        #[doc = concat!("`", $call, "` on the current context.")]
        ///
        /// # Safety
        #[doc = concat!("`u` must be valid for ", $n, " reads.")]
        pub unsafe fn $name(u: *const $ty) {
            current(|gl| match unsafe { slice(u, $n) } {
                Some(c) if $n == 1 => gl.eval_coord1f(c[0] as f32),
                Some(c) => gl.eval_coord2f(c[0] as f32, c[$n - 1] as f32),
                None => null_pointer(gl, $call, "u"),
            })
        }
    )*};
}

eval_coord_vectors! {
    EvalCoord1fv(GLfloat, 1) = "glEvalCoord1fv";
    EvalCoord1dv(GLdouble, 1) = "glEvalCoord1dv";
    EvalCoord2fv(GLfloat, 2) = "glEvalCoord2fv";
    EvalCoord2dv(GLdouble, 2) = "glEvalCoord2dv";
}

/// `glMapGrid1f` on the current context.
pub fn MapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    current(|gl| gl.map_grid1f(un, u1, u2))
}

/// `glMapGrid1d` on the current context.
pub fn MapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    current(|gl| gl.map_grid1f(un, u1 as f32, u2 as f32))
}

/// `glMapGrid2f` on the current context.
pub fn MapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
    current(|gl| gl.map_grid2f(un, u1, u2, vn, v1, v2))
}

/// `glMapGrid2d` on the current context.
pub fn MapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
    current(|gl| gl.map_grid2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32))
}

/// `glEvalPoint1` on the current context.
pub fn EvalPoint1(i: GLint) {
    current(|gl| gl.eval_point1(i))
}

/// `glEvalPoint2` on the current context.
pub fn EvalPoint2(i: GLint, j: GLint) {
    current(|gl| gl.eval_point2(i, j))
}

/// `glEvalMesh1` on the current context.
pub fn EvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    current(|gl| gl.eval_mesh1(mode, i1, i2))
}

/// `glEvalMesh2` on the current context.
pub fn EvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    current(|gl| gl.eval_mesh2(mode, i1, i2, j1, j2))
}
