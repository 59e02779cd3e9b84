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
use super::backend::{FLAT_VARYINGS, FlatColors, PrimitiveSink, RasterState};
use super::clear::PixelRect;
use super::clip::{self, ClipPlanes};
use super::fragment::FragmentState;
use super::raster;
use super::raster::triangle::WindowParts;
use super::setup::{self, PolygonSetup};
use super::vertex::{self, ClipVertex, FixedFunctionVertex, ShadedBatch, VertexBatch, slot};
use super::viewport::{Viewport, WindowVertex};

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
    pub point_sprite: Option<raster::point::PointSprite>,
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
            point_sprite: self.point_sprite,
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
    /// Each shaded vertex's window x, y, z and 1/w.
    windows: Vec<[f32; 4]>,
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

/// The colours flat shading takes from a provoking vertex with these leading varyings.
fn flat_colors(varyings: &[f32]) -> FlatColors {
    let mut colors = [0.0; FLAT_VARYINGS];
    let n = varyings.len().min(FLAT_VARYINGS);
    colors[..n].copy_from_slice(&varyings[..n]);
    colors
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
    let Scratch { shaded, outcodes, windows, polygon, spare, pieces, back_pieces, indices, remapped } =
        scratch;
    vertex::run(&draw.vertex, vertices, shaded);
    let shaded = &*shaded;
    // Each vertex's window x, y, z and 1/w, worked out once (meaningful for the
    // vertices inside every clip plane with w > 0, the only ones read).
    windows.clear();
    windows.extend(shaded.positions.iter().map(|&p| draw.viewport.window_header(p)));
    let windows = &*windows;
    let count = draw.varying_count;
    let two_sided = draw.vertex.lighting.as_ref().is_some_and(|l| l.two_sided);
    let planes = &draw.clip_planes;
    outcodes.clear();
    outcodes.extend(shaded.positions.iter().map(|&p| planes.outcode(p)));
    let batch_needs_clipping = outcodes.iter().any(|&code| code != 0);
    let edge = |i: u32| vertices.edge_flag.get(i as usize);
    let window = |i: u32, edge_flag: bool| {
        let i = i as usize;
        WindowVertex::from_parts(windows[i], shaded.varyings(i), edge_flag)
    };
    // Vertex i straight from the vertex stage's output, when it needs no clipping.
    let unclipped = |i: u32| {
        let i = i as usize;
        (outcodes[i] == 0 && shaded.positions[i].w > 0.0)
            .then(|| WindowParts { header: windows[i], varyings: shaded.varyings(i) })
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
                let flat = draw.flat_shading.then(|| flat_colors(shaded.varyings(b as usize)));
                if draw.mode == PrimitiveMode::Lines {
                    stipple.reset();
                }
                sink.line(&wa, &wb, flat.as_ref(), &mut stipple, true);
            }
        }
        Primitive::Polygon { vertices: ids, provoking, edge_flags } => {
            let setup = &draw.polygon;
            let quad = ids.len() == 4 && matches!(draw.mode, PrimitiveMode::Quads | PrimitiveMode::QuadStrip);
            let other_diagonal = quad && (batch_needs_clipping || setup.splits_quads_like_mesa_pipeline());
            // The common case first: a triangle or quad wholly inside the clip volume,
            // filled with no offset and its own colours, goes to the back end as the
            // vertex stage left it, with what the general path below would give it.
            if ids.len() <= 4 && !other_diagonal {
                let mut corners = [WindowParts { header: [0.0; 4], varyings: &[] }; 4];
                let mut inside = true;
                for (corner, &i) in corners.iter_mut().zip(ids) {
                    match unclipped(i) {
                        Some(v) => *corner = v,
                        None => inside = false,
                    }
                }
                let c = &corners[..ids.len()];
                // Facing as `projected_facing` decides it; a non-finite area goes the
                // general way.
                let area = if inside {
                    setup::twice_area(c.iter().map(|v| [v.header[0], v.header[1]]))
                } else {
                    f64::NAN
                };
                if area.is_finite() {
                    let face = setup.face(area);
                    if setup.culls(face) {
                        return;
                    }
                    if setup.fills_plainly(face) && !(two_sided && face == setup::Face::Back) {
                        let flat =
                            draw.flat_shading.then(|| flat_colors(shaded.varyings(provoking as usize)));
                        let front = face == setup::Face::Front;
                        for k in 1..c.len() - 1 {
                            sink.triangle([&c[0], &c[k], &c[k + 1]], flat.as_ref(), front);
                        }
                        return;
                    }
                }
            }
            // Facing from the projected polygon when no vertex is behind the eye: a
            // polygon culled then is never clipped (the rule is set-up's, setup.rs).
            let positions = ids.iter().map(|&i| shaded.positions[i as usize]);
            let projected = setup::projected_facing(setup, &draw.viewport, positions);
            if projected.is_some_and(|face| setup.culls(face)) {
                return;
            }
            let flat = draw.flat_shading.then(|| flat_colors(shaded.varyings(provoking as usize)));
            // Each triangle is clipped on its own: colours stay planar over it, so the
            // clipped piece interpolates exactly as the whole triangle would. Its edge
            // flags mark the polygon's boundary edges (§2.6.2): the vertices' flags
            // where they apply (independent triangles, quads, polygons), every edge of
            // strips and fans, never a diagonal of the split.
            pieces.clear(shaded.stride);
            for corners in triangles_of(ids, other_diagonal) {
                let flag = |(i, polygon_edge): (u32, bool)| polygon_edge && (edge(i) || !edge_flags);
                if corners.iter().all(|&(i, _)| outcodes[i as usize] == 0) {
                    for c in corners {
                        let i = c.0 as usize;
                        pieces.push_vertex(
                            draw.viewport.window_header(shaded.positions[i]),
                            shaded.varyings(i),
                            flag(c),
                        );
                    }
                    pieces.end_piece();
                    continue;
                }
                polygon.clear();
                polygon.extend(corners.map(|c| shaded.clip_vertex(c.0 as usize, flag(c))));
                clip::clip_polygon(planes, polygon, spare, count);
                if polygon.len() >= 3 {
                    for v in polygon.iter() {
                        pieces.push_vertex(draw.viewport.window_header(v.position), &v.varyings, v.edge_flag);
                    }
                    pieces.end_piece();
                }
            }
            // With a vertex behind the eye, the clipped pieces' area decides.
            let face = projected.unwrap_or_else(|| setup.face(pieces.area()));
            let mut flat = flat;
            let pieces: &setup::Pieces = if two_sided && face == setup::Face::Back && !setup.culls(face) {
                // Two-sided lighting's colour selection (GL 2.1 §2.14.7); points and
                // lines keep the front colours.
                pieces.with_back_colors(back_pieces);
                if draw.flat_shading {
                    flat = Some(flat_colors(&shaded.varyings(provoking as usize)[slot::BACK_COLOR..]));
                }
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
