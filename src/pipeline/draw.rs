//! One draw call below the seam, in the stage order of DESIGN.md, top to bottom:
//! vertex stage → primitive assembly → clipping → division + viewport → polygon set-up
//! (facing, culling, polygon mode, offset: `setup.rs`) → the rasterizer back end
//! (`backend.rs`: rasterization → fragment stage → per-fragment operations → framebuffer,
//! at once or binned into tiles until a flush point).
//!
//! [`DrawState`] is everything the stages need, resolved by the API layer per draw (no
//! enums to decode, no locks). [`Scratch`] keeps the buffers the stages reuse, so a draw
//! allocates nothing once they have grown to size.

use super::assembly::{self, Primitive, PrimitiveMode};
use super::backend::{PrimitiveSink, RasterState};
use super::clear::PixelRect;
use super::clip::{self, ClipPlanes};
use super::fragment::FragmentState;
use super::raster;
use super::setup::{self, PolygonSetup};
use super::vertex::{self, ClipVertex, FixedFunctionVertex, ShadedBatch, Varyings, VertexBatch};
use super::viewport::Viewport;

/// The resolved state of one draw.
#[derive(Debug, Clone)]
pub struct DrawState {
    pub mode: PrimitiveMode,
    pub vertex: FixedFunctionVertex,
    pub clip_planes: ClipPlanes,
    pub viewport: Viewport,
    /// How many varyings the later stages interpolate.
    pub varying_count: usize,
    /// Flat shading: colours come from each primitive's provoking vertex.
    pub flat_shading: bool,
    /// Scissor box ∩ framebuffer.
    pub bounds: PixelRect,
    pub fragment: FragmentState,
    /// Facing, culling, polygon mode, offset, stipple.
    pub polygon: PolygonSetup,
    /// Line width and stipple; point size (GL 2.1 §3.3–3.4).
    pub line: raster::line::LineStyle,
    pub point: raster::point::PointStyle,
}

impl DrawState {
    /// What the rasterizer back end keeps of this draw.
    pub fn raster_state(&self) -> RasterState {
        RasterState {
            fragment: self.fragment.clone(),
            kernel: super::quad::Kernel::select(&self.fragment),
            varying_count: self.varying_count,
            line: self.line,
            point: self.point,
            polygon_stipple: self.polygon.stipple,
            bounds: self.bounds,
        }
    }

    /// Whether the draw can change any pixel (else it is skipped whole).
    pub fn has_effect(&self) -> bool {
        self.fragment.has_effect() && !self.bounds.is_empty()
    }
}

/// Buffers reused from draw to draw.
#[derive(Debug, Default)]
pub struct Scratch {
    shaded: ShadedBatch,
    /// Each shaded vertex's clip outcode ([`ClipPlanes::outcode`]).
    outcodes: Vec<u32>,
    polygon: Vec<ClipVertex>,
    spare: Vec<ClipVertex>,
    pieces: setup::Pieces,
    /// A back-facing polygon's pieces with their back colours (two-sided lighting).
    back_pieces: setup::Pieces,
    indices: Vec<u32>,
    /// A polygon's vertices through the element list of [`run_elements`].
    remapped: Vec<u32>,
}

/// The triangles a polygon is drawn as: a fan around its first vertex, except that a
/// quad is split along its other diagonal, (3, 0, 1) and (1, 2, 3), where Mesa draws it
/// through its draw pipeline: in a batch that needs clipping, and when set-up asks
/// ([`PolygonSetup::splits_quads_like_mesa_pipeline`]). GL leaves the split to the
/// implementation (§3.5.1), but it decides how a quad's colours interpolate; this is
/// Mesa's choice, whose pipeline splits quads that way and whose direct path does not.
/// Each corner comes with whether the triangle's edge from it to the next corner is an
/// edge of the polygon (true) or a diagonal of the split (false).
fn triangles_of(ids: &[u32], quad_other_diagonal: bool) -> impl Iterator<Item = [(u32, bool); 3]> + '_ {
    let other = quad_other_diagonal.then(|| {
        [[(ids[3], true), (ids[0], true), (ids[1], false)], [(ids[1], true), (ids[2], true), (ids[3], false)]]
    });
    let last = ids.len() - 2;
    let fan = (!quad_other_diagonal)
        .then(|| (1..=last).map(move |k| [(ids[0], k == 1), (ids[k], true), (ids[k + 1], k == last)]));
    other.into_iter().flatten().chain(fan.into_iter().flatten())
}

/// Two-sided lighting's colour selection for a back-facing polygon (GL 2.1 §2.14.7):
/// `pieces` again in `back`, every vertex with its back colours, and the flat-shading
/// colour too. Points and lines keep the front colours.
fn use_back_colors(pieces: &setup::Pieces, back: &mut setup::Pieces, flat: Option<&mut Varyings>) {
    back.clear();
    for piece in pieces.iter() {
        back.push(piece.iter().map(|v| {
            let mut v = *v;
            vertex::use_back_colors(&mut v.varyings);
            v
        }));
    }
    if let Some(flat) = flat {
        vertex::use_back_colors(flat);
    }
}

/// Runs the stages of one draw up to set-up, handing the set-up primitives to `sink`,
/// the rasterizer back end (made with [`DrawState::raster_state`]).
///
/// The vertex stage runs over the whole batch first; each vertex's outcode is then
/// worked out once. A primitive whose vertices are all inside every plane goes to the
/// viewport straight from the packed shaded vertices (clipping would hand it back
/// unchanged); only one that crosses a plane is widened to [`ClipVertex`]es and clipped.
pub fn run(draw: &DrawState, vertices: &VertexBatch, scratch: &mut Scratch, sink: &mut impl PrimitiveSink) {
    run_elements(draw, vertices, None, scratch, sink)
}

/// [`run`], with primitives assembled from `elements` (indices into `vertices`) when
/// given: a post-transform vertex cache for indexed draws (GL 2.1 §2.8
/// `glDrawElements`), each vertex of the batch shaded once however often the list names
/// it.
pub fn run_elements(
    draw: &DrawState,
    vertices: &VertexBatch,
    elements: Option<&[u32]>,
    scratch: &mut Scratch,
    sink: &mut impl PrimitiveSink,
) {
    if !draw.has_effect() {
        return;
    }
    let Scratch { shaded, outcodes, polygon, spare, pieces, back_pieces, indices, remapped } = scratch;
    vertex::run(&draw.vertex, vertices, shaded);
    let shaded = &*shaded;
    let count = draw.varying_count;
    let two_sided = draw.vertex.lighting.as_ref().is_some_and(|l| l.two_sided);
    let planes = &draw.clip_planes;
    outcodes.clear();
    outcodes.extend(shaded.positions.iter().map(|&p| planes.outcode(p)));
    let batch_needs_clipping = outcodes.iter().any(|&code| code != 0);
    let edge = |i: u32| vertices.edge_flag.get(i as usize);
    let window = |i: u32, edge_flag: bool| {
        let i = i as usize;
        draw.viewport.to_window_parts(shaded.positions[i], shaded.varyings(i), edge_flag)
    };
    // The line stipple counter: reset here (glBegin) and before each independent line,
    // running on through strips and loops (GL 2.1 §3.4.2).
    let mut stipple = raster::line::StippleCounter::default();
    let mut emit = |primitive: Primitive<'_>| match primitive {
        Primitive::Point(i) => {
            if outcodes[i as usize] == 0 {
                sink.point(&window(i, edge(i)), true);
            }
        }
        Primitive::Line([a, b]) => {
            let ends = if outcodes[a as usize] | outcodes[b as usize] == 0 {
                Some([window(a, edge(a)), window(b, edge(b))])
            } else {
                let (ca, cb) =
                    (shaded.clip_vertex(a as usize, edge(a)), shaded.clip_vertex(b as usize, edge(b)));
                clip::clip_line(planes, &ca, &cb, count)
                    .map(|[a2, b2]| [a2, b2].map(|v| draw.viewport.to_window(&v)))
            };
            if let Some([wa, wb]) = ends {
                let flat = draw.flat_shading.then(|| shaded.full_varyings(b as usize));
                if draw.mode == PrimitiveMode::Lines {
                    stipple.reset();
                }
                sink.line(&wa, &wb, flat.as_ref(), &mut stipple, true);
            }
        }
        Primitive::Polygon { vertices: ids, provoking, edge_flags } => {
            let setup = &draw.polygon;
            // Facing from the projected polygon when no vertex is behind the eye: a
            // polygon culled then is never clipped (the rule is set-up's, setup.rs).
            let positions = ids.iter().map(|&i| shaded.positions[i as usize]);
            let projected = setup::projected_facing(setup, &draw.viewport, positions);
            if projected.is_some_and(|face| setup.culls(face)) {
                return;
            }
            let flat: Option<Varyings> = draw.flat_shading.then(|| shaded.full_varyings(provoking as usize));
            let quad = ids.len() == 4 && matches!(draw.mode, PrimitiveMode::Quads | PrimitiveMode::QuadStrip);
            let other_diagonal = quad && (batch_needs_clipping || setup.splits_quads_like_mesa_pipeline());
            // Each triangle is clipped on its own: colours stay planar over it, so the
            // clipped piece interpolates exactly as the whole triangle would. Its edge
            // flags mark the polygon's boundary edges (§2.6.2): the vertices' flags
            // where they apply (independent triangles, quads, polygons), every edge of
            // strips and fans, never a diagonal of the split.
            pieces.clear();
            for corners in triangles_of(ids, other_diagonal) {
                let flag = |(i, polygon_edge): (u32, bool)| polygon_edge && (edge(i) || !edge_flags);
                if corners.iter().all(|&(i, _)| outcodes[i as usize] == 0) {
                    pieces.push(corners.map(|c| window(c.0, flag(c))));
                    continue;
                }
                polygon.clear();
                polygon.extend(corners.map(|c| shaded.clip_vertex(c.0 as usize, flag(c))));
                clip::clip_polygon(planes, polygon, spare, count);
                if polygon.len() >= 3 {
                    pieces.push(polygon.iter().map(|v| draw.viewport.to_window(v)));
                }
            }
            // With a vertex behind the eye, the clipped pieces' area decides.
            let face = projected.unwrap_or_else(|| setup.face(pieces.area()));
            let mut flat = flat;
            let pieces: &setup::Pieces = if two_sided && face == setup::Face::Back && !setup.culls(face) {
                use_back_colors(pieces, back_pieces, flat.as_mut());
                back_pieces
            } else {
                pieces
            };
            setup::polygon(setup, pieces, face, flat.as_ref(), sink);
        }
    };
    match elements {
        None => assembly::assemble(draw.mode, shaded.len(), indices, &mut emit),
        Some(e) => assembly::assemble(draw.mode, e.len(), indices, |primitive| match primitive {
            Primitive::Point(i) => emit(Primitive::Point(e[i as usize])),
            Primitive::Line([a, b]) => emit(Primitive::Line([e[a as usize], e[b as usize]])),
            Primitive::Polygon { vertices, provoking, edge_flags } => {
                remapped.clear();
                remapped.extend(vertices.iter().map(|&i| e[i as usize]));
                emit(Primitive::Polygon { vertices: remapped, provoking: e[provoking as usize], edge_flags })
            }
        }),
    }
}
