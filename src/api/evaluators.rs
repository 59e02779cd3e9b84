//! Evaluators (GL 2.1 §5.1): `glMap1` / `glMap2`, `glGetMap`, `glEvalCoord`,
//! `glMapGrid`, `glEvalPoint`, `glEvalMesh`.
//!
//! A map is a Bézier curve or patch (`state::evaluators`). `glEvalCoord` evaluates each
//! enabled map of its dimension at the parameter mapped into [0, 1],
//! u′ = (u − u1)/(u2 − u1), through the Bernstein basis by de Casteljau's construction
//! (repeated linear interpolation of the control points, in f64; it also yields the
//! partial derivatives `GL_AUTO_NORMAL` needs). The results go through the ordinary
//! immediate-mode commands — colour, index, normal, texture coordinate, then the vertex,
//! last — so an evaluated vertex is drawn exactly as a `glVertex` would be. As §5.1
//! says, evaluation "has no effect on the current color, normal, or texture
//! coordinates": the current values an evaluated attribute replaced for its vertex are
//! restored after it. `glEvalMesh` is `glBegin`, `glEvalCoord` over the grid, `glEnd`:
//! points, a line strip per row (and per column for a patch), or for a filled patch a
//! `GL_QUAD_STRIP` per row of the grid.

use super::{Gl, StateValue};
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::{Command, Map1Command, Map2Command};
use crate::state::Cap;
use crate::state::evaluators::{MAX_EVAL_ORDER, Map1, Map2, MapTarget};
use crate::types::*;

/// Decodes a `GL_MAP1_*` target.
fn map1_target(target: GLenum) -> Option<MapTarget> {
    let i = target.checked_sub(gl::MAP1_COLOR_4)? as usize;
    MapTarget::ALL.get(i).copied()
}

/// Decodes a `GL_MAP2_*` target.
fn map2_target(target: GLenum) -> Option<MapTarget> {
    let i = target.checked_sub(gl::MAP2_COLOR_4)? as usize;
    MapTarget::ALL.get(i).copied()
}

/// The enable of a map target in one dimension.
fn map_cap(target: MapTarget, two_d: bool) -> Cap {
    let first = if two_d { Cap::Map2Color4 } else { Cap::Map1Color4 };
    Cap::ALL[first as usize + target.index()]
}

/// The number of values `glMap1` reads for a valid call (`(order − 1) · stride + k`),
/// `None` when the arguments are invalid (the command then reads nothing).
pub fn map1_extent(target: GLenum, stride: GLint, order: GLint) -> Option<usize> {
    let k = map1_target(target)?.components();
    if !(1..=MAX_EVAL_ORDER as GLint).contains(&order) || stride < k as GLint {
        return None;
    }
    Some((order as usize - 1) * stride as usize + k)
}

/// The number of values `glMap2` reads for a valid call, `None` when the arguments are
/// invalid.
pub fn map2_extent(
    target: GLenum,
    ustride: GLint,
    uorder: GLint,
    vstride: GLint,
    vorder: GLint,
) -> Option<usize> {
    let k = map2_target(target)?.components();
    let orders = 1..=MAX_EVAL_ORDER as GLint;
    if !orders.contains(&uorder) || !orders.contains(&vorder) || ustride < k as GLint || vstride < k as GLint
    {
        return None;
    }
    Some((uorder as usize - 1) * ustride as usize + (vorder as usize - 1) * vstride as usize + k)
}

/// De Casteljau's construction on `order` points of `k` components: the curve's value
/// at t, and its derivative with respect to t when asked. Points are read at
/// `points[i * stride ..][..k]`.
fn de_casteljau<P: Copy + Into<f64>>(
    points: &[P],
    stride: usize,
    k: usize,
    order: usize,
    t: f64,
) -> ([f64; 4], [f64; 4]) {
    let mut work = [[0.0f64; 4]; MAX_EVAL_ORDER];
    for (i, w) in work.iter_mut().enumerate().take(order) {
        for (w, &p) in w.iter_mut().zip(&points[i * stride..][..k]) {
            *w = p.into();
        }
    }
    // Reduce to two points; the value lies between them, the derivative is
    // (order − 1) times their difference.
    let mut n = order;
    while n > 2 {
        for i in 0..n - 1 {
            let next = work[i + 1];
            for (c, next) in work[i].iter_mut().zip(next).take(k) {
                *c = (1.0 - t) * *c + t * next;
            }
        }
        n -= 1;
    }
    let mut value = [0.0; 4];
    let mut derivative = [0.0; 4];
    if order == 1 {
        value = work[0];
    } else {
        for c in 0..k {
            value[c] = (1.0 - t) * work[0][c] + t * work[1][c];
            derivative[c] = (order - 1) as f64 * (work[1][c] - work[0][c]);
        }
    }
    (value, derivative)
}

/// A curve's value at u (unnormalized).
pub fn eval_map1(map: &Map1, k: usize, u: f64) -> [f64; 4] {
    let t = (u - map.u1 as f64) / (map.u2 as f64 - map.u1 as f64);
    de_casteljau(&map.points, k, k, map.order, t).0
}

/// A patch's value at (u, v) and its partial derivatives ∂p/∂u and ∂p/∂v (with respect
/// to the unnormalized parameters, so a reversed domain reverses them).
pub fn eval_map2(map: &Map2, k: usize, u: f64, v: f64) -> [[f64; 4]; 3] {
    let du = map.u2 as f64 - map.u1 as f64;
    let dv = map.v2 as f64 - map.v1 as f64;
    let (s, t) = ((u - map.u1 as f64) / du, (v - map.v1 as f64) / dv);
    let points = &map.points;
    // Each row i (fixed u index) evaluated in v, with its v derivative.
    let mut rows = [0.0f64; 4 * MAX_EVAL_ORDER];
    let mut row_derivatives = [0.0f64; 4 * MAX_EVAL_ORDER];
    for i in 0..map.uorder {
        let (value, derivative) = de_casteljau(&points[i * map.vorder * k..], k, k, map.vorder, t);
        rows[i * 4..][..4].copy_from_slice(&value);
        row_derivatives[i * 4..][..4].copy_from_slice(&derivative);
    }
    let (value, d_u) = de_casteljau(&rows, 4, k, map.uorder, s);
    let (d_v, _) = de_casteljau(&row_derivatives, 4, k, map.uorder, s);
    [value, d_u.map(|d| d / du), d_v.map(|d| d / dv)]
}

/// What one `glEvalCoord` issues.
#[derive(Debug, Clone, Copy, Default)]
struct Evaluated {
    color: Option<[f32; 4]>,
    index: Option<f32>,
    normal: Option<[f32; 3]>,
    texcoord: Option<[f32; 4]>,
    vertex: [f32; 4],
}

fn f32s<const N: usize>(v: [f64; 4]) -> [f32; N] {
    std::array::from_fn(|i| v[i] as f32)
}

/// A texture coordinate of `k` components, completed as `glTexCoord` completes it.
fn texcoord(v: [f64; 4], k: usize) -> [f32; 4] {
    let mut t = [0.0, 0.0, 0.0, 1.0];
    for (c, value) in t.iter_mut().zip(v).take(k) {
        *c = value as f32;
    }
    t
}

/// The highest-dimensional enabled texture coordinate map (§5.1: only it is evaluated).
const TEXTURE_TARGETS: [MapTarget; 4] =
    [MapTarget::TextureCoord4, MapTarget::TextureCoord3, MapTarget::TextureCoord2, MapTarget::TextureCoord1];

impl Gl {
    /// `glMap1f`: `points` holds at least `(order − 1) · stride + k` values.
    pub fn map1f(
        &mut self,
        target: GLenum,
        u1: GLfloat,
        u2: GLfloat,
        stride: GLint,
        order: GLint,
        points: &[f32],
    ) {
        self.map1(target, u1, u2, stride, order, points.len(), |i| points[i])
    }

    /// `glMap1d`: the values are stored as floats.
    pub fn map1d(
        &mut self,
        target: GLenum,
        u1: GLdouble,
        u2: GLdouble,
        stride: GLint,
        order: GLint,
        points: &[f64],
    ) {
        self.map1(target, u1 as f32, u2 as f32, stride, order, points.len(), |i| points[i] as f32)
    }

    #[allow(clippy::too_many_arguments)]
    fn map1(
        &mut self,
        target: GLenum,
        u1: f32,
        u2: f32,
        stride: GLint,
        order: GLint,
        len: usize,
        point: impl Fn(usize) -> f32,
    ) {
        const CALL: &str = "glMap1";
        if self.lists.recording {
            // The values the command reads, copied now (§5.4); the rest is not kept.
            let needed = map1_target(target).and_then(|t| {
                let (order, stride) = (usize::try_from(order).ok()?, usize::try_from(stride).ok()?);
                order.checked_sub(1)?.checked_mul(stride)?.checked_add(t.components())
            });
            let points = (0..needed.unwrap_or(0).min(len)).map(point).collect();
            let m = Map1Command { target, domain: [u1, u2], stride, order, points };
            return self.compile(Command::Map1(Box::new(m)));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            // Mesa's order of checks.
            if u1 == u2 {
                return Err(GlError::invalid_value(CALL, "u1 == u2"));
            }
            if !(1..=MAX_EVAL_ORDER as GLint).contains(&order) {
                return Err(GlError::invalid_value(
                    CALL,
                    format!("order {order} outside [1, {MAX_EVAL_ORDER}]"),
                ));
            }
            let t = map1_target(target).ok_or(GlError::invalid_enum(CALL, "target", target))?;
            let k = t.components();
            if stride < k as GLint {
                return Err(GlError::invalid_value(CALL, format!("stride {stride} below {k}")));
            }
            if self.state.active_texture != 0 {
                return Err(GlError::invalid_operation(CALL, "the active texture unit is not GL_TEXTURE0"));
            }
            let needed = (order as usize - 1) * stride as usize + k;
            if len < needed {
                return Err(GlError::invalid_value(CALL, format!("{len} values given, {needed} needed")));
            }
            let order = order as usize;
            let points = (0..order).flat_map(|i| (0..k).map(move |c| (i, c)));
            let points = points.map(|(i, c)| point(i * stride as usize + c)).collect();
            self.state.eval.map1[t.index()] = Map1 { u1, u2, order, points };
            Ok(())
        })();
        self.record(r)
    }

    /// `glMap2f`: `points` holds at least
    /// `(uorder − 1) · ustride + (vorder − 1) · vstride + k` values.
    #[allow(clippy::too_many_arguments)]
    pub fn map2f(
        &mut self,
        target: GLenum,
        u1: GLfloat,
        u2: GLfloat,
        ustride: GLint,
        uorder: GLint,
        v1: GLfloat,
        v2: GLfloat,
        vstride: GLint,
        vorder: GLint,
        points: &[f32],
    ) {
        let domain = [u1, u2, v1, v2];
        self.map2(target, domain, [ustride, uorder, vstride, vorder], points.len(), |i| points[i])
    }

    /// `glMap2d`: the values are stored as floats.
    #[allow(clippy::too_many_arguments)]
    pub fn map2d(
        &mut self,
        target: GLenum,
        u1: GLdouble,
        u2: GLdouble,
        ustride: GLint,
        uorder: GLint,
        v1: GLdouble,
        v2: GLdouble,
        vstride: GLint,
        vorder: GLint,
        points: &[f64],
    ) {
        let domain = [u1, u2, v1, v2].map(|d| d as f32);
        self.map2(target, domain, [ustride, uorder, vstride, vorder], points.len(), |i| points[i] as f32)
    }

    fn map2(
        &mut self,
        target: GLenum,
        domain: [f32; 4],
        layout: [GLint; 4],
        len: usize,
        point: impl Fn(usize) -> f32,
    ) {
        const CALL: &str = "glMap2";
        if self.lists.recording {
            let [ustride, uorder, vstride, vorder] = layout;
            let needed = map2_target(target).and_then(|t| {
                let [us, uo, vs, vo] = [ustride, uorder, vstride, vorder].map(|v| usize::try_from(v).ok());
                let u = uo?.checked_sub(1)?.checked_mul(us?)?;
                let v = vo?.checked_sub(1)?.checked_mul(vs?)?;
                u.checked_add(v)?.checked_add(t.components())
            });
            let points = (0..needed.unwrap_or(0).min(len)).map(point).collect();
            let m = Map2Command { target, domain, layout, points };
            return self.compile(Command::Map2(Box::new(m)));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let [u1, u2, v1, v2] = domain;
        let [ustride, uorder, vstride, vorder] = layout;
        let r = (|| {
            if u1 == u2 {
                return Err(GlError::invalid_value(CALL, "u1 == u2"));
            }
            if v1 == v2 {
                return Err(GlError::invalid_value(CALL, "v1 == v2"));
            }
            for (name, order) in [("uorder", uorder), ("vorder", vorder)] {
                if !(1..=MAX_EVAL_ORDER as GLint).contains(&order) {
                    let e = format!("{name} {order} outside [1, {MAX_EVAL_ORDER}]");
                    return Err(GlError::invalid_value(CALL, e));
                }
            }
            let t = map2_target(target).ok_or(GlError::invalid_enum(CALL, "target", target))?;
            let k = t.components();
            for (name, stride) in [("ustride", ustride), ("vstride", vstride)] {
                if stride < k as GLint {
                    return Err(GlError::invalid_value(CALL, format!("{name} {stride} below {k}")));
                }
            }
            if self.state.active_texture != 0 {
                return Err(GlError::invalid_operation(CALL, "the active texture unit is not GL_TEXTURE0"));
            }
            let (uo, vo, us, vs) = (uorder as usize, vorder as usize, ustride as usize, vstride as usize);
            let needed = (uo - 1) * us + (vo - 1) * vs + k;
            if len < needed {
                return Err(GlError::invalid_value(CALL, format!("{len} values given, {needed} needed")));
            }
            let mut points = Vec::with_capacity(uo * vo * k);
            for i in 0..uo {
                for j in 0..vo {
                    points.extend((0..k).map(|c| point(i * us + j * vs + c)));
                }
            }
            self.state.eval.map2[t.index()] = Map2 { u1, u2, v1, v2, uorder: uo, vorder: vo, points };
            Ok(())
        })();
        self.record(r)
    }

    /// `glGetMap{f,d,i}v` (§6.1.8): the values of `query` (`GL_COEFF`, `GL_ORDER`,
    /// `GL_DOMAIN`) of a map, as f64; `None` after an error. The caller converts (the
    /// integer form rounds).
    pub fn get_map(&mut self, target: GLenum, query: GLenum) -> Option<Vec<f64>> {
        const CALL: &str = "glGetMap";
        if self.reject_in_begin_end(CALL) {
            return None;
        }
        let r = (|| {
            let e = &self.state.eval;
            let values: Vec<f64> = if let Some(t) = map1_target(target) {
                let m = e.map1(t);
                match query {
                    gl::COEFF => m.points.iter().map(|&p| p as f64).collect(),
                    gl::ORDER => vec![m.order as f64],
                    gl::DOMAIN => vec![m.u1 as f64, m.u2 as f64],
                    other => return Err(GlError::invalid_enum(CALL, "query", other)),
                }
            } else if let Some(t) = map2_target(target) {
                let m = e.map2(t);
                match query {
                    gl::COEFF => m.points.iter().map(|&p| p as f64).collect(),
                    gl::ORDER => vec![m.uorder as f64, m.vorder as f64],
                    gl::DOMAIN => [m.u1, m.u2, m.v1, m.v2].iter().map(|&d| d as f64).collect(),
                    other => return Err(GlError::invalid_enum(CALL, "query", other)),
                }
            } else {
                return Err(GlError::invalid_enum(CALL, "target", target));
            };
            Ok(Some(values))
        })();
        self.record(r)
    }

    /// How many values `glGetMap` writes for `target` and `query` (0 for invalid
    /// arguments): what the C entry points may write.
    pub fn get_map_len(&self, target: GLenum, query: GLenum) -> usize {
        let e = &self.state.eval;
        match (map1_target(target), map2_target(target), query) {
            (Some(t), _, gl::COEFF) => e.map1(t).points.len(),
            (Some(_), _, gl::ORDER) => 1,
            (Some(_), _, gl::DOMAIN) => 2,
            (_, Some(t), gl::COEFF) => e.map2(t).points.len(),
            (_, Some(_), gl::ORDER) => 2,
            (_, Some(_), gl::DOMAIN) => 4,
            _ => 0,
        }
    }

    /// Issues what an evaluation produced, leaving the current values as they were.
    fn issue_evaluated(&mut self, e: &Evaluated) {
        let c = &self.state.current;
        let saved = (c.color, c.index, c.normal, c.texcoords[0]);
        if let Some([r, g, b, a]) = e.color {
            self.color4f(r, g, b, a);
        }
        if let Some(i) = e.index {
            self.indexf(i);
        }
        if let Some([x, y, z]) = e.normal {
            self.normal3f(x, y, z);
        }
        if let Some([s, t, r, q]) = e.texcoord {
            self.tex_coord4f(s, t, r, q);
        }
        let [x, y, z, w] = e.vertex;
        self.vertex4f(x, y, z, w);
        // §5.1: evaluation leaves the current colour, normal and texture coordinates.
        let (color, index, normal, tex) = saved;
        if e.color.is_some() {
            self.color4f(color[0], color[1], color[2], color[3]);
        }
        if e.index.is_some() {
            self.indexf(index);
        }
        if e.normal.is_some() {
            self.normal3f(normal[0], normal[1], normal[2]);
        }
        if e.texcoord.is_some() {
            self.tex_coord4f(tex[0], tex[1], tex[2], tex[3]);
        }
    }

    fn enabled(&self, cap: Cap) -> bool {
        self.state.enables.get(cap)
    }

    /// The vertex map of a dimension that `glEvalCoord` uses: `VERTEX_4` before
    /// `VERTEX_3` (§5.1), `None` when neither is enabled.
    fn vertex_map(&self, two_d: bool) -> Option<MapTarget> {
        [MapTarget::Vertex4, MapTarget::Vertex3].into_iter().find(|&t| self.enabled(map_cap(t, two_d)))
    }

    /// `glEvalCoord1f` (§5.1).
    pub fn eval_coord1f(&mut self, u: GLfloat) {
        self.eval_coord1(u as f64)
    }

    pub(crate) fn eval_coord1(&mut self, u: f64) {
        if self.lists.recording {
            return self.compile(Command::EvalCoord1(u));
        }
        let Some(vertex_target) = self.vertex_map(false) else { return };
        let e = &self.state.eval;
        let eval = |t: MapTarget| eval_map1(e.map1(t), t.components(), u);
        let on = |t: MapTarget| self.enabled(map_cap(t, false));
        let v = eval(vertex_target);
        let out = Evaluated {
            color: on(MapTarget::Color4).then(|| f32s(eval(MapTarget::Color4))),
            index: on(MapTarget::Index).then(|| eval(MapTarget::Index)[0] as f32),
            normal: on(MapTarget::Normal).then(|| f32s(eval(MapTarget::Normal))),
            texcoord: TEXTURE_TARGETS.into_iter().find(|&t| on(t)).map(|t| texcoord(eval(t), t.components())),
            vertex: if vertex_target == MapTarget::Vertex4 {
                f32s(v)
            } else {
                [v[0], v[1], v[2], 1.0].map(|c| c as f32)
            },
        };
        self.issue_evaluated(&out);
    }

    /// `glEvalCoord2f` (§5.1), with `GL_AUTO_NORMAL`'s analytic normal.
    pub fn eval_coord2f(&mut self, u: GLfloat, v: GLfloat) {
        self.eval_coord2(u as f64, v as f64)
    }

    pub(crate) fn eval_coord2(&mut self, u: f64, v: f64) {
        if self.lists.recording {
            return self.compile(Command::EvalCoord2(u, v));
        }
        let Some(vertex_target) = self.vertex_map(true) else { return };
        let e = &self.state.eval;
        let eval = |t: MapTarget| eval_map2(e.map2(t), t.components(), u, v);
        let on = |t: MapTarget| self.enabled(map_cap(t, true));
        let [p, pu, pv] = eval(vertex_target);
        // §5.1: n = ∂p/∂u × ∂p/∂v, normalized. For a rational patch the derivatives of
        // the projected point (x, y, z)/w, each scaled by w² (which the normalization
        // removes): ∂(x/w) w² = x′w − xw′.
        let normal = if self.enabled(Cap::AutoNormal) {
            let (a, b) = if vertex_target == MapTarget::Vertex4 {
                let a: [f64; 3] = std::array::from_fn(|c| pu[c] * p[3] - pu[3] * p[c]);
                let b: [f64; 3] = std::array::from_fn(|c| pv[c] * p[3] - pv[3] * p[c]);
                (a, b)
            } else {
                ([pu[0], pu[1], pu[2]], [pv[0], pv[1], pv[2]])
            };
            let n = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            let n = if len > 0.0 { n.map(|c| c / len) } else { n };
            Some(n.map(|c| c as f32))
        } else {
            on(MapTarget::Normal).then(|| f32s(eval(MapTarget::Normal)[0]))
        };
        let out = Evaluated {
            color: on(MapTarget::Color4).then(|| f32s(eval(MapTarget::Color4)[0])),
            index: on(MapTarget::Index).then(|| eval(MapTarget::Index)[0][0] as f32),
            normal,
            texcoord: TEXTURE_TARGETS
                .into_iter()
                .find(|&t| on(t))
                .map(|t| texcoord(eval(t)[0], t.components())),
            vertex: if vertex_target == MapTarget::Vertex4 {
                f32s(p)
            } else {
                [p[0], p[1], p[2], 1.0].map(|c| c as f32)
            },
        };
        self.issue_evaluated(&out);
    }

    /// `glMapGrid1f` (§5.1).
    pub fn map_grid1f(&mut self, un: GLint, u1: GLfloat, u2: GLfloat) {
        const CALL: &str = "glMapGrid1";
        if self.lists.recording {
            return self.compile(Command::MapGrid1(un, u1, u2));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if un < 1 {
            return self.errors.record(GlError::invalid_value(CALL, format!("un {un} below 1")));
        }
        let g = &mut self.state.eval.grids;
        g.grid1_segments = un;
        g.grid1_domain = [u1, u2];
    }

    /// `glMapGrid2f` (§5.1).
    pub fn map_grid2f(&mut self, un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
        const CALL: &str = "glMapGrid2";
        if self.lists.recording {
            return self.compile(Command::MapGrid2(Box::new((un, u1, u2, vn, v1, v2))));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if un < 1 || vn < 1 {
            return self.errors.record(GlError::invalid_value(CALL, format!("un {un} or vn {vn} below 1")));
        }
        let g = &mut self.state.eval.grids;
        g.grid2_segments = [un, vn];
        g.grid2_domain = [u1, u2, v1, v2];
    }

    /// The grid's parameter at step i of n from a to b: i·Δ + a, exactly b at i = n.
    fn grid_value(i: GLint, n: GLint, a: f32, b: f32) -> f64 {
        if i == n {
            return b as f64;
        }
        let step = (b as f64 - a as f64) / n as f64;
        i as f64 * step + a as f64
    }

    fn grid1(&self, i: GLint) -> f64 {
        let g = &self.state.eval.grids;
        Self::grid_value(i, g.grid1_segments, g.grid1_domain[0], g.grid1_domain[1])
    }

    fn grid2(&self, i: GLint, j: GLint) -> (f64, f64) {
        let g = &self.state.eval.grids;
        let [u1, u2, v1, v2] = g.grid2_domain;
        let [un, vn] = g.grid2_segments;
        (Self::grid_value(i, un, u1, u2), Self::grid_value(j, vn, v1, v2))
    }

    /// `glEvalPoint1` (§5.1): `glEvalCoord1` at grid point i.
    pub fn eval_point1(&mut self, i: GLint) {
        if self.lists.recording {
            return self.compile(Command::EvalPoint1(i));
        }
        let u = self.grid1(i);
        self.eval_coord1(u)
    }

    /// `glEvalPoint2` (§5.1): `glEvalCoord2` at grid point (i, j).
    pub fn eval_point2(&mut self, i: GLint, j: GLint) {
        if self.lists.recording {
            return self.compile(Command::EvalPoint2(i, j));
        }
        let (u, v) = self.grid2(i, j);
        self.eval_coord2(u, v)
    }

    /// `glEvalMesh1` (§5.1): `GL_POINT` or `GL_LINE` (a line strip) over grid points
    /// i1 … i2.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: GLint, i2: GLint) {
        const CALL: &str = "glEvalMesh1";
        if self.lists.recording {
            return self.compile(Command::EvalMesh1(mode, i1, i2));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let primitive = match mode {
            gl::POINT => gl::POINTS,
            gl::LINE => gl::LINE_STRIP,
            other => return self.errors.record(GlError::invalid_enum(CALL, "mode", other)),
        };
        if self.vertex_map(false).is_none() {
            return;
        }
        self.begin(primitive);
        for i in i1..=i2 {
            self.eval_point1(i);
        }
        self.end();
    }

    /// `glEvalMesh2` (§5.1) over grid points [i1, i2] × [j1, j2]: `GL_FILL` is a quad
    /// strip per row j … j + 1, `GL_LINE` a line strip along each row then each column,
    /// `GL_POINT` the grid's points.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
        const CALL: &str = "glEvalMesh2";
        if self.lists.recording {
            return self.compile(Command::EvalMesh2(mode, Box::new([i1, i2, j1, j2])));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if !matches!(mode, gl::POINT | gl::LINE | gl::FILL) {
            return self.errors.record(GlError::invalid_enum(CALL, "mode", mode));
        }
        if self.vertex_map(true).is_none() {
            return;
        }
        match mode {
            gl::POINT => {
                self.begin(gl::POINTS);
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                }
                self.end();
            }
            gl::LINE => {
                for j in j1..=j2 {
                    self.begin(gl::LINE_STRIP);
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                    }
                    self.end();
                }
                for i in i1..=i2 {
                    self.begin(gl::LINE_STRIP);
                    for j in j1..=j2 {
                        self.eval_point2(i, j);
                    }
                    self.end();
                }
            }
            _ => {
                for j in j1..j2 {
                    self.begin(gl::QUAD_STRIP);
                    for i in i1..=i2 {
                        self.eval_point2(i, j);
                        self.eval_point2(i, j + 1);
                    }
                    self.end();
                }
            }
        }
    }

    /// The value of `pname` if it names evaluator state (table 6.30, 6.41).
    pub(crate) fn query_evaluators(&self, pname: GLenum) -> Option<StateValue> {
        let g = &self.state.eval.grids;
        let f = |v: &[f32]| StateValue::floats(&v.iter().map(|&x| x as f64).collect::<Vec<_>>());
        Some(match pname {
            gl::MAX_EVAL_ORDER => StateValue::integer(MAX_EVAL_ORDER as i64),
            gl::MAP1_GRID_DOMAIN => f(&g.grid1_domain),
            gl::MAP1_GRID_SEGMENTS => StateValue::integer(g.grid1_segments as i64),
            gl::MAP2_GRID_DOMAIN => f(&g.grid2_domain),
            gl::MAP2_GRID_SEGMENTS => StateValue::integers(&g.grid2_segments.map(|n| n as i64)),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn de_casteljau_matches_the_bernstein_sum() {
        // A cubic in one component: B(t) = Σ C(3,i) t^i (1−t)^(3−i) P_i.
        let p = [1.0, -2.0, 5.0, 0.5];
        let t: f64 = 0.3;
        let bern = [(1.0 - t).powi(3), 3.0 * t * (1.0 - t).powi(2), 3.0 * t * t * (1.0 - t), t.powi(3)];
        let expected: f64 = bern.iter().zip(p).map(|(b, p)| b * p).sum();
        let (v, d) = de_casteljau(&p, 1, 1, 4, t);
        assert!((v[0] - expected).abs() < 1e-12);
        // B′(t) = 3 Σ C(2,i) t^i (1−t)^(2−i) (P_{i+1} − P_i).
        let b2 = [(1.0 - t).powi(2), 2.0 * t * (1.0 - t), t * t];
        let dexp: f64 = (0..3).map(|i| 3.0 * b2[i] * (p[i + 1] - p[i])).sum();
        assert!((d[0] - dexp).abs() < 1e-12);
    }
}
