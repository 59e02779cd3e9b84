//! Polygon set-up (GL 2.1 §3.5.1–§3.5.5): the stage after clipping, division and the
//! viewport that decides what a polygon becomes — its facing, whether it is culled, how
//! its face is rasterized (filled, as lines along its boundary edges, or as points at
//! its vertices) and its depth offset — and hands the result to the rasterizer back end
//! (`backend.rs`) as triangles, segments and points, which applies the polygon stipple.
//!
//! **Input.** One polygon at a time, as [`Pieces`]: the convex window-space polygons
//! clipping left of it. The draw splits a polygon into triangles before clipping (as
//! Mesa does, so colours interpolate alike) and clips each on its own, so a quad is two
//! pieces, a clipped triangle one piece of up to 3 + planes vertices. Each vertex keeps
//! its edge flag: whether the edge from it to the next vertex of its piece is a
//! *boundary edge* (§2.6.2). The draw clears it on the diagonals the split introduces;
//! the clipper clears it on edges along a clip plane (`clip.rs`). So the flagged edges
//! of all pieces are exactly the parts of the application's boundary edges that are
//! visible.
//!
//! **Facing** (§3.5.1, eq. 3.6) is decided once for the whole polygon, never per piece:
//! a quad or polygon has one face. It is the sign of the polygon's area in window
//! coordinates, `a = ½ Σ (x_i y_{i⊕1} − x_{i⊕1} y_i)`; positive is counter-clockwise,
//! front-facing under `glFrontFace(GL_CCW)`. When every vertex has w > 0 the area of the
//! projected vertices is that area, and [`projected_facing`] decides before anything is
//! clipped (a culled polygon is never clipped). A vertex with w ≤ 0 lies on or behind
//! the eye's plane: its projection is mirrored through the centre of the view (or at
//! infinity), and the area of the projected vertices can have either sign whatever the
//! polygon's real orientation. But the polygon the spec rasterizes is the clipped one
//! (clipping, §2.12, comes before rasterization), and every clipped vertex has w > 0;
//! so then the facing is the sign of the summed areas of the clipped pieces
//! ([`Pieces::area`]). That is what Mesa's draw module does too, whose cull stage runs
//! after its clip stage and takes the determinant of each clipped triangle. (The two
//! rules agree wherever both apply: for a planar polygon whose vertices all have w > 0,
//! the window area's sign is the sign of det[x y w] of its clip-space vertices, which
//! clipping, by positive combinations of vertices in the same plane, keeps.) A polygon
//! of zero area counts as clockwise (Mesa's tie under `GL_CCW`).
//!
//! **Polygon mode** (§3.5.4) of the face: FILL rasterizes each piece as a triangle fan;
//! LINE rasterizes each flagged edge of each piece as a segment from its vertex to the
//! next; POINT rasterizes each vertex whose edge is flagged (a vertex that starts a
//! boundary edge), so every visible vertex that starts a boundary edge is drawn once.
//! Lines and points take the polygon's facing, colours (flat shading: the polygon's
//! provoking vertex) and depth offset; polygon stipple applies to FILL only (as in
//! Mesa: points and lines are not stippled as polygons).
//!
//! **Depth offset** (§3.5.5, eq. 3.11): `o = m · factor + r · units`, added to each
//! vertex's window z of a piece and clamped to [0, 1] there (Mesa clamps per vertex;
//! the spec clamps each fragment, the same wherever the offset z stays in range), when
//! the offset of the face's mode is enabled. `m` is the piece's maximum depth slope,
//! `max(|∂z/∂x|, |∂z/∂y|)` over the plane of a triangle (the spec allows this for its
//! √(∂z/∂x² + ∂z/∂y²)), computed as Mesa computes it: per filled triangle, and for the
//! lines and points of a piece from its first triangle. `r` is resolved by the API from
//! the depth buffer's bits ([`min_resolvable_difference`]).
//!
//! **Stipple** (§3.5.2, applied by the back end to filled triangles): the pattern is a
//! 32 × 32 bit mask anchored at the window origin;
//! a fragment at (x, y) survives when bit `x mod 32` of row `y mod 32` is set.

use super::backend::{FLAT_VARYINGS, FlatColors, PrimitiveSink};
use super::raster;
use super::raster::triangle::{OffsetVertex, PACKED_HEADER, PackedVertex, TriangleVertex};
use super::vertex::{MAX_VARYINGS, slot};
use super::viewport::{Viewport, WindowVertex};
use crate::state::polygon::{PolygonMode, STIPPLE_SIZE};
use glam::Vec4;

/// A polygon's face.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    Front,
    Back,
}

impl Face {
    fn index(self) -> usize {
        self as usize
    }
}

/// Polygon offset, resolved per draw (§3.5.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolygonOffset {
    /// `glPolygonOffset`'s factor: multiplies the maximum depth slope.
    pub factor: f32,
    /// `glPolygonOffset`'s units already multiplied by r, in window depth.
    pub units: f32,
    /// `GL_POLYGON_OFFSET_POINT`, `_LINE`, `_FILL`, indexed by [`PolygonMode`].
    pub enabled: [bool; 3],
}

impl PolygonOffset {
    /// Whether polygons rasterized in `mode` are offset at all.
    fn applies(&self, mode: PolygonMode) -> bool {
        self.enabled[mode as usize] && (self.factor != 0.0 || self.units != 0.0)
    }

    /// The offset of the triangle (a, b, c): `m · factor + units`, with m the larger of
    /// |∂z/∂x| and |∂z/∂y| over the triangle's plane (0 for a degenerate triangle). The
    /// arithmetic is Mesa's (draw module and llvmpipe set-up alike), in f32.
    pub fn of_triangle(
        &self,
        a: &impl TriangleVertex,
        b: &impl TriangleVertex,
        c: &impl TriangleVertex,
    ) -> f32 {
        // Edge vectors e = a − c, f = b − c; (∂z/∂x, ∂z/∂y) = −(n_x, n_y) / n_z for the
        // plane normal n = e × f, n_z = det.
        let (ex, ey, ez) = (a.x() - c.x(), a.y() - c.y(), a.z() - c.z());
        let (fx, fy, fz) = (b.x() - c.x(), b.y() - c.y(), b.z() - c.z());
        let det = ex * fy - ey * fx;
        let slope = if det == 0.0 {
            0.0
        } else {
            let inv_det = 1.0 / det;
            let dzdx = ((ey * fz - ez * fy) * inv_det).abs();
            let dzdy = ((ez * fx - ex * fz) * inv_det).abs();
            dzdx.max(dzdy)
        };
        self.units + slope * self.factor
    }
}

/// GL 2.1 §3.5.5's r for a fixed-point depth buffer of `bits` bits: the smallest window
/// depth difference guaranteed to stay resolved after quantization. GL leaves the value
/// to the implementation; this is the one Mesa's gallium drivers use (and so the one
/// the OSMesa references show): twice one step of the buffer, 2 / (2^bits − 1). Without
/// a depth buffer, a 24-bit one is assumed (as Mesa does).
pub fn min_resolvable_difference(bits: u8) -> f64 {
    let bits = if bits == 0 { 24 } else { bits };
    2.0 / ((1u64 << bits) - 1) as f64
}

/// Everything set-up needs, resolved per draw by the API layer.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonSetup {
    /// Counter-clockwise (positive area) polygons are front-facing (`glFrontFace`).
    pub front_ccw: bool,
    /// Whether `GL_CULL_FACE` discards front and back faces, `[front, back]`.
    pub cull: [bool; 2],
    /// `glPolygonMode`, `[front, back]`.
    pub mode: [PolygonMode; 2],
    pub offset: PolygonOffset,
    /// The stipple pattern (rows bottom-up, bit x = column x) when `GL_POLYGON_STIPPLE`
    /// is enabled.
    pub stipple: Option<[u32; STIPPLE_SIZE]>,
}

impl Default for PolygonSetup {
    /// The initial state: CCW front faces, no culling, both faces filled, no offset.
    fn default() -> Self {
        PolygonSetup {
            front_ccw: true,
            cull: [false; 2],
            mode: [PolygonMode::Fill; 2],
            offset: PolygonOffset { factor: 0.0, units: 0.0, enabled: [false; 3] },
            stipple: None,
        }
    }
}

impl PolygonSetup {
    /// The face of a polygon whose window area has the sign of `area`.
    pub fn face(&self, area: f64) -> Face {
        if (area > 0.0) == self.front_ccw { Face::Front } else { Face::Back }
    }

    pub fn culls(&self, face: Face) -> bool {
        self.cull[face.index()]
    }

    /// Whether a polygon of face `face` is drawn filled with no depth offset: then its
    /// triangles go to the back end as they are.
    pub fn fills_plainly(&self, face: Face) -> bool {
        let mode = self.mode[face.index()];
        mode == PolygonMode::Fill && !self.offset.applies(mode)
    }

    /// Whether Mesa (llvmpipe, the reference) draws this draw's quads through its draw
    /// pipeline, which splits a quad along its other diagonal (see the draw's
    /// `triangles_of`): it does for unfilled polygons and for polygon stipple, besides
    /// batches that need clipping; not for culling or polygon offset, which its
    /// rasterizer set-up does itself.
    pub fn splits_quads_like_mesa_pipeline(&self) -> bool {
        self.mode != [PolygonMode::Fill; 2] || self.stipple.is_some()
    }
}

/// Twice the signed area of the polygon through `points`, in f64 (a fan around the
/// first point, so large coordinates keep their precision).
pub fn twice_area(mut points: impl Iterator<Item = [f32; 2]>) -> f64 {
    let Some([x0, y0]) = points.next() else { return 0.0 };
    let (x0, y0) = (x0 as f64, y0 as f64);
    let mut sum = 0.0;
    let mut prev: Option<(f64, f64)> = None;
    for [x, y] in points {
        let (x, y) = (x as f64 - x0, y as f64 - y0);
        if let Some((px, py)) = prev {
            sum += px * y - x * py;
        }
        prev = Some((x, y));
    }
    sum
}

/// The face of a polygon from its clip-space vertex positions projected to the window,
/// or `None` when a vertex has w ≤ 0, or so small a w that the projection overflows
/// (then the clipped pieces decide: [`Pieces::area`]).
pub fn projected_facing(
    setup: &PolygonSetup,
    viewport: &Viewport,
    positions: impl Iterator<Item = Vec4> + Clone,
) -> Option<Face> {
    if positions.clone().any(|p| p.w <= 0.0) {
        return None;
    }
    let area = twice_area(positions.map(|p| viewport.window_xy(p)));
    area.is_finite().then(|| setup.face(area))
}

/// The clipped pieces of one polygon in window coordinates (reused from polygon to
/// polygon): each a convex polygon of at least three vertices. A vertex is packed as
/// x, y, z, 1/w and the draw's leading varyings ([`PackedVertex`]), only as many as the
/// vertex stage wrote, plus its edge flag; so an unclipped triangle of a Gouraud-shaded
/// draw is 3 × 13 floats, not three 50-varying window vertices.
#[derive(Debug, Default)]
pub struct Pieces {
    /// Varyings per vertex.
    varyings: usize,
    /// The vertices, `PACKED_HEADER + varyings` floats each.
    data: Vec<f32>,
    edge_flags: Vec<bool>,
    /// One past the last vertex of each piece.
    ends: Vec<usize>,
}

/// One piece of a [`Pieces`].
#[derive(Debug, Clone, Copy)]
pub struct Piece<'a> {
    data: &'a [f32],
    edge_flags: &'a [bool],
    stride: usize,
}

impl<'a> Piece<'a> {
    pub fn len(&self) -> usize {
        self.edge_flags.len()
    }

    pub fn is_empty(&self) -> bool {
        self.edge_flags.is_empty()
    }

    /// Vertex `i`, packed.
    #[inline]
    pub fn vertex(&self, i: usize) -> PackedVertex<'a> {
        PackedVertex(&self.data[i * self.stride..][..self.stride])
    }

    /// Whether the edge from vertex `i` to the next is a boundary edge (§2.6.2).
    pub fn edge_flag(&self, i: usize) -> bool {
        self.edge_flags[i]
    }
}

impl Pieces {
    /// Empties the pieces for vertices of `varyings` leading varyings.
    pub fn clear(&mut self, varyings: usize) {
        self.varyings = varyings.min(MAX_VARYINGS);
        self.data.clear();
        self.edge_flags.clear();
        self.ends.clear();
    }

    /// Appends a vertex to the piece being built: window x, y, z and 1/w, and the
    /// leading varyings of `varyings` (zeros for any it lacks).
    #[inline]
    pub fn push_vertex(&mut self, header: [f32; PACKED_HEADER], varyings: &[f32], edge_flag: bool) {
        self.data.extend_from_slice(&header);
        let kept = &varyings[..varyings.len().min(self.varyings)];
        self.data.extend_from_slice(kept);
        self.data.resize(self.data.len() + self.varyings - kept.len(), 0.0);
        self.edge_flags.push(edge_flag);
    }

    /// Ends the piece being built (at least three vertices).
    pub fn end_piece(&mut self) {
        debug_assert!(self.edge_flags.len() >= self.ends.last().copied().unwrap_or(0) + 3);
        self.ends.push(self.edge_flags.len());
    }

    /// Adds a piece of window vertices (at least three, in order).
    pub fn push(&mut self, piece: impl IntoIterator<Item = WindowVertex>) {
        for v in piece {
            self.push_vertex([v.x, v.y, v.z, v.inv_w], &v.varyings, v.edge_flag);
        }
        self.end_piece();
    }

    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }

    pub fn iter(&self) -> impl Iterator<Item = Piece<'_>> {
        let stride = PACKED_HEADER + self.varyings;
        let starts = std::iter::once(0).chain(self.ends.iter().copied());
        starts.zip(&self.ends).map(move |(start, &end)| Piece {
            data: &self.data[start * stride..end * stride],
            edge_flags: &self.edge_flags[start..end],
            stride,
        })
    }

    /// Twice the summed signed area of the pieces in window coordinates.
    pub fn area(&self) -> f64 {
        self.iter()
            .map(|piece| twice_area((0..piece.len()).map(|i| [piece.vertex(i).x(), piece.vertex(i).y()])))
            .sum()
    }

    /// Two-sided lighting's colour selection for a back-facing polygon (GL 2.1
    /// §2.14.7): these pieces again in `back`, each vertex's back colours over its front
    /// ones (a draw without back colours keeps its colours).
    pub fn with_back_colors(&self, back: &mut Pieces) {
        back.varyings = self.varyings;
        back.data.clone_from(&self.data);
        back.edge_flags.clone_from(&self.edge_flags);
        back.ends.clone_from(&self.ends);
        let stride = PACKED_HEADER + self.varyings;
        if self.varyings >= slot::BACK_COLOR + 8 {
            for vertex in back.data.chunks_exact_mut(stride) {
                vertex[PACKED_HEADER..].copy_within(slot::BACK_COLOR..slot::BACK_COLOR + 8, slot::COLOR);
            }
        }
    }
}

/// Sets up one polygon of face `face` (already decided, see [`projected_facing`] and
/// [`Pieces::area`]) and hands it to the rasterizer back end: nothing if the face is
/// culled, else its pieces in the face's polygon mode, as triangles, segments or points.
/// `flat` is the provoking vertex's colours under flat shading. The back end's draw
/// state holds the line and point styles, which polygon modes LINE and POINT use
/// (§3.5.4: width, stipple and size apply to the outlines and vertices), and the
/// polygon stipple, which it applies to the filled triangles.
pub fn polygon(
    setup: &PolygonSetup,
    pieces: &Pieces,
    face: Face,
    flat: Option<&FlatColors>,
    sink: &mut impl PrimitiveSink,
) {
    if setup.culls(face) || pieces.is_empty() {
        return;
    }
    let mode = setup.mode[face.index()];
    let offset = setup.offset.applies(mode).then_some(&setup.offset);
    let front = face == Face::Front;
    match mode {
        PolygonMode::Fill => {
            // Each piece as a triangle fan around its first vertex.
            for piece in pieces.iter() {
                for j in 1..piece.len() - 1 {
                    let (a, b, c) = (piece.vertex(0), piece.vertex(j), piece.vertex(j + 1));
                    match offset {
                        None => sink.triangle([&a, &b, &c], flat, front),
                        Some(o) => {
                            let dz = o.of_triangle(&a, &b, &c);
                            let [a, b, c] = [&a, &b, &c].map(|vertex| OffsetVertex { vertex, dz });
                            sink.triangle([&a, &b, &c], flat, front)
                        }
                    }
                }
            }
        }
        PolygonMode::Line | PolygonMode::Point => {
            for piece in pieces.iter() {
                // The stipple pattern restarts with each triangle, as in Mesa, whose
                // unfilled stage outlines triangles after splitting polygons.
                let mut stipple = raster::line::StippleCounter::default();
                let dz = offset.map(|o| o.of_triangle(&piece.vertex(0), &piece.vertex(1), &piece.vertex(2)));
                let at = |i: usize| {
                    let vertex = piece.vertex(i);
                    let z = dz.map_or(vertex.z(), |dz| OffsetVertex { vertex: &vertex, dz }.z());
                    let header = [vertex.x(), vertex.y(), z, vertex.inv_w()];
                    WindowVertex::from_parts(header, vertex.varyings(), piece.edge_flag(i))
                };
                let n = piece.len();
                for k in (0..n).filter(|&k| piece.edge_flag(k)) {
                    if mode == PolygonMode::Line {
                        let (a, b) = (at(k), at((k + 1) % n));
                        sink.line(&a, &b, flat, &mut stipple, front);
                    } else {
                        let mut p = at(k);
                        if let Some(provoking) = flat {
                            p.varyings[..FLAT_VARYINGS].copy_from_slice(provoking);
                        }
                        sink.point(&p, front);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::backend::{self, RasterState};
    use crate::pipeline::clear::PixelRect;
    use crate::pipeline::fragment::FragmentState;

    fn wv(x: f32, y: f32, z: f32) -> WindowVertex {
        WindowVertex { x, y, z, inv_w: 1.0, varyings: [0.0; MAX_VARYINGS], edge_flag: true }
    }

    fn pieces(polys: &[&[WindowVertex]]) -> Pieces {
        let mut p = Pieces::default();
        p.clear(1);
        for poly in polys {
            p.push(poly.iter().copied());
        }
        p
    }

    /// A back end that collects the fragments of what set-up sends it.
    struct Collect {
        state: RasterState,
        out: Vec<(usize, usize, f32, bool)>,
    }

    impl PrimitiveSink for Collect {
        fn triangle<V: TriangleVertex>(&mut self, v: [&V; 3], flat: Option<&FlatColors>, front: bool) {
            let out = &mut self.out;
            backend::triangle_fragments(&self.state, v, flat, front, self.state.bounds, |f| {
                out.push((f.x, f.y, f.z, f.front_facing))
            });
        }
        fn line(
            &mut self,
            a: &WindowVertex,
            b: &WindowVertex,
            flat: Option<&FlatColors>,
            counter: &mut raster::line::StippleCounter,
            front: bool,
        ) {
            let out = &mut self.out;
            backend::line_fragments(&self.state, a, b, flat, counter, front, self.state.bounds, |f| {
                out.push((f.x, f.y, f.z, f.front_facing))
            });
        }
        fn point(&mut self, v: &WindowVertex, front: bool) {
            let out = &mut self.out;
            backend::point_fragments(&self.state, v, front, self.state.bounds, |f| {
                out.push((f.x, f.y, f.z, f.front_facing))
            });
        }
    }

    /// The fragments of one polygon: (x, y, z, front_facing).
    fn run(setup: &PolygonSetup, p: &Pieces, face: Face) -> Vec<(usize, usize, f32, bool)> {
        let state = RasterState {
            fragment: FragmentState::new([true; 4], true, false),
            kernel: crate::pipeline::quad::Kernel::General,
            varying_count: 0,
            line: raster::line::LineStyle::default(),
            point: raster::point::PointStyle::default(),
            point_sprite: None,
            polygon_stipple: setup.stipple,
            bounds: PixelRect { x0: 0, y0: 0, x1: 64, y1: 64 },
        };
        let mut sink = Collect { state, out: Vec::new() };
        polygon(setup, p, face, None, &mut sink);
        sink.out
    }

    #[test]
    fn facing_follows_the_sign_of_the_window_area_and_the_front_face() {
        let ccw = PolygonSetup::default();
        let cw = PolygonSetup { front_ccw: false, ..ccw.clone() };
        let square = [wv(1.0, 1.0, 0.0), wv(9.0, 1.0, 0.0), wv(9.0, 9.0, 0.0), wv(1.0, 9.0, 0.0)];
        let area = pieces(&[&square]).area();
        assert_eq!(area, 128.0);
        assert_eq!((ccw.face(area), cw.face(area)), (Face::Front, Face::Back));
        assert_eq!((ccw.face(-area), cw.face(-area)), (Face::Back, Face::Front));
        // Zero area counts as clockwise.
        assert_eq!((ccw.face(0.0), cw.face(0.0)), (Face::Back, Face::Front));
        // Pieces sum: the two halves of the square.
        let halves = pieces(&[&[square[0], square[1], square[2]], &[square[0], square[2], square[3]]]);
        assert_eq!(halves.area(), 128.0);
    }

    #[test]
    fn projected_facing_declines_vertices_behind_the_eye() {
        let vp = Viewport { x: 0.0, y: 0.0, width: 10.0, height: 10.0, near: 0.0, far: 1.0 };
        let setup = PolygonSetup::default();
        let tri =
            [Vec4::new(-0.5, -0.5, 0.0, 1.0), Vec4::new(0.5, -0.5, 0.0, 1.0), Vec4::new(0.0, 0.5, 0.0, 1.0)];
        assert_eq!(projected_facing(&setup, &vp, tri.iter().copied()), Some(Face::Front));
        assert_eq!(projected_facing(&setup, &vp, tri.iter().rev().copied()), Some(Face::Back));
        // A vertex behind the eye projects mirrored: the projection is not consulted.
        let behind = [tri[0], tri[1], Vec4::new(0.0, 0.5, 0.0, -1.0)];
        assert_eq!(projected_facing(&setup, &vp, behind.iter().copied()), None);
        let at_infinity = [tri[0], tri[1], Vec4::new(0.0, 0.5, 0.0, 1e-45)];
        assert_eq!(projected_facing(&setup, &vp, at_infinity.iter().copied()), None);
    }

    #[test]
    fn culling_discards_the_named_faces() {
        let tri = pieces(&[&[wv(1.0, 1.0, 0.5), wv(9.0, 1.0, 0.5), wv(1.0, 9.0, 0.5)]]);
        for (cull, front_drawn, back_drawn) in [
            ([false, false], true, true),
            ([true, false], false, true),
            ([false, true], true, false),
            ([true, true], false, false),
        ] {
            let setup = PolygonSetup { cull, ..PolygonSetup::default() };
            assert_eq!(!run(&setup, &tri, Face::Front).is_empty(), front_drawn, "{cull:?}");
            assert_eq!(!run(&setup, &tri, Face::Back).is_empty(), back_drawn, "{cull:?}");
        }
        // Back faces are stamped as such.
        assert!(run(&PolygonSetup::default(), &tri, Face::Back).iter().all(|f| !f.3));
    }

    #[test]
    fn line_and_point_modes_draw_flagged_edges_and_vertices_only() {
        // A square as two pieces, the diagonal 0–2 unflagged in both.
        let (a, b, c, d) = (wv(2.5, 2.5, 0.5), wv(12.5, 2.5, 0.5), wv(12.5, 12.5, 0.5), wv(2.5, 12.5, 0.5));
        let c_diag = WindowVertex { edge_flag: false, ..c };
        let a_diag = WindowVertex { edge_flag: false, ..a };
        let square = pieces(&[&[a, b, c_diag], &[a_diag, c, d]]);
        let lines = PolygonSetup { mode: [PolygonMode::Line; 2], ..PolygonSetup::default() };
        let frags = run(&lines, &square, Face::Front);
        // Four edges of 10 pixels each, nothing inside (the diagonal is not drawn).
        assert_eq!(frags.len(), 40);
        assert!(frags.iter().all(|&(x, y, _, _)| x == 2 || x == 12 || y == 2 || y == 12), "{frags:?}");
        let points = PolygonSetup { mode: [PolygonMode::Point; 2], ..PolygonSetup::default() };
        let mut frags: Vec<_> = run(&points, &square, Face::Front).iter().map(|f| (f.0, f.1)).collect();
        frags.sort();
        assert_eq!(frags, vec![(2, 2), (2, 12), (12, 2), (12, 12)]);
        // An edge flag off (vertex b) hides edge b → c and point b.
        let b_off = WindowVertex { edge_flag: false, ..b };
        let square = pieces(&[&[a, b_off, c_diag], &[a_diag, c, d]]);
        let frags = run(&lines, &square, Face::Front);
        assert_eq!(frags.len(), 30);
        assert!(!frags.iter().any(|&(x, y, _, _)| x == 12 && (3..12).contains(&y)));
        assert_eq!(run(&points, &square, Face::Front).len(), 3);
        // Each face takes its own mode.
        let mixed = PolygonSetup { mode: [PolygonMode::Fill, PolygonMode::Point], ..PolygonSetup::default() };
        assert_eq!(run(&mixed, &square, Face::Front).len(), 100);
        assert_eq!(run(&mixed, &square, Face::Back).len(), 3);
    }

    #[test]
    fn offset_adds_the_scaled_depth_slope_and_units() {
        // z rises by 1/64 per pixel in x: m = 1/64.
        let (a, b, c) = (wv(0.0, 0.0, 0.25), wv(16.0, 0.0, 0.5), wv(0.0, 16.0, 0.25));
        let r = min_resolvable_difference(24);
        assert_eq!(r, 2.0 / 16777215.0);
        let o =
            |factor: f32, units: f64| PolygonOffset { factor, units: (units * r) as f32, enabled: [true; 3] };
        assert_eq!(o(1.0, 0.0).of_triangle(&a, &b, &c), 1.0 / 64.0);
        assert_eq!(o(-2.0, 0.0).of_triangle(&a, &b, &c), -2.0 / 64.0);
        assert_eq!(o(0.0, 3.0).of_triangle(&a, &b, &c), (3.0 * r) as f32);
        // Either axis: the larger slope wins; a degenerate triangle has none.
        let (a2, b2, c2) = (wv(0.0, 0.0, 0.0), wv(16.0, 0.0, 0.125), wv(0.0, 4.0, 0.5));
        assert_eq!(o(1.0, 0.0).of_triangle(&a2, &b2, &c2), 0.125);
        assert_eq!(o(1.0, 0.0).of_triangle(&a, &b, &wv(32.0, 0.0, 0.75)), 0.0);
        // Mesa's numbers: units 1000 at depth 0.5 of a 24-bit buffer is 2000 steps up.
        assert_eq!(((0.5 + (1000.0 * r) as f32) * 16777215.0).round(), 8388608.0 + 1999.0);

        // Applied per mode, clamped to [0, 1].
        let tri = pieces(&[&[a, b, c]]);
        let setup = |enabled: [bool; 3]| PolygonSetup {
            offset: PolygonOffset { enabled, ..o(0.0, 0.0) },
            ..PolygonSetup::default()
        };
        let depth_at_origin = |setup: &PolygonSetup| {
            run(setup, &tri, Face::Front).iter().find(|f| (f.0, f.1) == (0, 0)).map(|f| f.2).unwrap()
        };
        let base = depth_at_origin(&setup([false; 3]));
        let mut on = setup([false, false, true]);
        on.offset.units = 0.125;
        assert!((depth_at_origin(&on) - base - 0.125).abs() < 1e-6);
        on.offset.enabled = [true, true, false]; // fill not enabled
        assert_eq!(depth_at_origin(&on), base);
        on.offset.enabled = [false, false, true];
        on.offset.units = 4.0;
        assert_eq!(depth_at_origin(&on), 1.0);
        // Lines take the offset too when theirs is enabled.
        let lines = PolygonSetup {
            mode: [PolygonMode::Line; 2],
            offset: PolygonOffset { factor: 0.0, units: 0.125, enabled: [false, true, false] },
            ..PolygonSetup::default()
        };
        let f = run(&lines, &tri, Face::Front);
        assert!(f.iter().all(|f| f.2 >= 0.25 + 0.125 - 1e-6), "{f:?}");
    }

    #[test]
    fn stipple_keeps_fragments_whose_pattern_bit_is_set() {
        // Columns alternate (bit x set for even x), rows 1 mod 32 are empty.
        let mut pattern = [0x5555_5555u32; 32];
        pattern[1] = 0;
        let setup = PolygonSetup { stipple: Some(pattern), ..PolygonSetup::default() };
        let square = [wv(0.0, 0.0, 0.5), wv(64.0, 0.0, 0.5), wv(64.0, 64.0, 0.5), wv(0.0, 64.0, 0.5)];
        let f = run(
            &setup,
            &pieces(&[&[square[0], square[1], square[2]], &[square[0], square[2], square[3]]]),
            Face::Front,
        );
        assert!(f.iter().all(|&(x, y, _, _)| x % 2 == 0 && y % 32 != 1));
        assert_eq!(f.len(), 32 * 62);
        // Not in line mode.
        let lines = PolygonSetup { mode: [PolygonMode::Line; 2], ..setup };
        let tri = pieces(&[&[wv(0.5, 0.5, 0.5), wv(20.5, 0.5, 0.5), wv(0.5, 20.5, 0.5)]]);
        assert!(run(&lines, &tri, Face::Front).iter().any(|&(x, _, _, _)| x % 2 == 1));
    }
}
