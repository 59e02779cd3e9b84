//! The feedback and selection stage (GL 2.1 §5.2–§5.3): in `GL_FEEDBACK` and
//! `GL_SELECT` render modes a draw runs the geometry stages — vertex stage, primitive
//! assembly, clipping, division and viewport, facing and culling, polygon mode — and
//! hands each surviving primitive in window coordinates to a [`FeedbackSink`] instead
//! of the rasterizer. Nothing is rasterized.
//!
//! **What the sink gets.** A [`FeedbackVertex`] is a vertex in window coordinates
//! (x, y, z in the depth range, and the clip-space w), its primary colour clamped to
//! [0, 1] (after lighting; with flat shading, the provoking vertex's; with two-sided
//! lighting, the face's) and its texture coordinate of unit 0 after the texture matrix.
//! Primitives come as the spec describes them for feedback (§5.3): a point; a line with
//! whether the line stipple counter was reset before it (`glBegin`, each independent
//! segment of `GL_LINES`, each polygon drawn as lines — the sink writes
//! `GL_LINE_RESET_TOKEN` then, as §5.3 says, where Mesa 22's draw module reports it for
//! polygon edges only); a polygon, whole, as clipping left it (a polygon is
//! clipped as one, not split into triangles as the rasterizing draw splits it). A
//! polygon in `GL_LINE` mode becomes its boundary edges (edge flags, §2.6.2), in
//! `GL_POINT` mode the vertices that start a boundary edge, as set-up draws them.
//! Culled polygons produce nothing.
//!
//! The sink decides what to do with them: the API's feedback writer formats them as
//! tokens and values, the selection writer only takes their window z for the hit
//! record (§5.2), so the stage knows neither `GLenum`s nor buffers.

use super::assembly::{self, Primitive, PrimitiveMode};
use super::clip;
use super::draw::DrawState;
use super::setup::{self, Face};
use super::vertex::{self, ClipVertex, ShadedBatch, VertexBatch, slot};
use crate::state::polygon::PolygonMode;

/// A vertex as feedback reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeedbackVertex {
    /// Window x, y, z and the clip w.
    pub position: [f32; 4],
    pub color: [f32; 4],
    pub texcoord: [f32; 4],
}

/// Where the stage's primitives go.
pub trait FeedbackSink {
    fn point(&mut self, v: &FeedbackVertex);
    /// A segment; `reset` when the line stipple counter was reset before it.
    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, reset: bool);
    fn polygon(&mut self, vertices: &[FeedbackVertex]);
}

/// Buffers reused from draw to draw.
#[derive(Debug, Default)]
pub struct Scratch {
    shaded: ShadedBatch,
    indices: Vec<u32>,
    polygon: Vec<ClipVertex>,
    spare: Vec<ClipVertex>,
    window: Vec<FeedbackVertex>,
    edge_flags: Vec<bool>,
    remapped: Vec<u32>,
}

/// Runs the geometry stages of one draw (with `elements` indexing `vertices` when
/// given), handing each primitive that survives clipping and culling to `sink`.
pub fn run(
    draw: &DrawState,
    vertices: &VertexBatch,
    elements: Option<&[u32]>,
    scratch: &mut Scratch,
    sink: &mut impl FeedbackSink,
) {
    let Scratch { shaded, indices, polygon, spare, window, edge_flags, remapped } = scratch;
    vertex::run(&draw.vertex, vertices, shaded);
    let shaded = &*shaded;
    let planes = &draw.clip_planes;
    let count = draw.varying_count.max(shaded.stride);
    let two_sided = draw.vertex.lighting.as_ref().is_some_and(|l| l.two_sided);
    let edge = |i: u32| vertices.edge_flag.get(i as usize);
    // A clipped vertex to window coordinates, colour from `color_at` (the provoking
    // vertex's with flat shading; `color_slot` picks front or back colours).
    let to_feedback = |v: &ClipVertex, color_slot: usize, flat: Option<u32>| {
        let w = draw.viewport.to_window(v);
        let color = match flat {
            Some(p) => {
                let c = shaded.varyings(p as usize);
                std::array::from_fn(|k| c.get(color_slot + k).copied().unwrap_or(0.0))
            }
            None => std::array::from_fn(|k| v.varyings[color_slot + k]),
        };
        FeedbackVertex {
            position: [w.x, w.y, w.z, v.position.w],
            color: clamp01(color),
            texcoord: std::array::from_fn(|k| v.varyings[slot::TEXCOORD0 + k]),
        }
    };
    let flat = |provoking: u32| draw.flat_shading.then_some(provoking);
    // The stipple counter is reset at glBegin (and for each GL_LINES segment); the
    // first segment drawn after a reset reports it.
    let mut reset_pending = true;
    let mut emit = |primitive: Primitive<'_>| match primitive {
        Primitive::Point(i) => {
            let v = shaded.clip_vertex(i as usize, edge(i));
            if planes.outcode(v.position) == 0 {
                sink.point(&to_feedback(&v, slot::COLOR, None));
            }
        }
        Primitive::Line([a, b]) => {
            if draw.mode == PrimitiveMode::Lines {
                reset_pending = true;
            }
            let (ca, cb) = (shaded.clip_vertex(a as usize, edge(a)), shaded.clip_vertex(b as usize, edge(b)));
            if let Some([ca, cb]) = clip::clip_line(planes, &ca, &cb, count) {
                let f = flat(b);
                let (wa, wb) = (to_feedback(&ca, slot::COLOR, f), to_feedback(&cb, slot::COLOR, f));
                sink.line(&wa, &wb, std::mem::take(&mut reset_pending));
            }
        }
        Primitive::Polygon { vertices: ids, provoking, edge_flags: use_flags } => {
            polygon.clear();
            polygon.extend(ids.iter().map(|&i| shaded.clip_vertex(i as usize, !use_flags || edge(i))));
            clip::clip_polygon(planes, polygon, spare, count);
            if polygon.len() < 3 {
                return;
            }
            let setup = &draw.polygon;
            let area = setup::twice_area(polygon.iter().map(|v| draw.viewport.window_xy(v.position)));
            let face = setup.face(area);
            if setup.culls(face) {
                return;
            }
            // Two-sided lighting's colour selection (§2.14.7).
            let color_slot = if two_sided && face == Face::Back { slot::BACK_COLOR } else { slot::COLOR };
            let f = flat(provoking);
            window.clear();
            window.extend(polygon.iter().map(|v| to_feedback(v, color_slot, f)));
            edge_flags.clear();
            edge_flags.extend(polygon.iter().map(|v| v.edge_flag));
            let mode = setup.mode[(face == Face::Back) as usize];
            let n = window.len();
            match mode {
                PolygonMode::Fill => sink.polygon(window),
                PolygonMode::Line => {
                    // The edges from the last vertex's on, around: Mesa's order (its
                    // unfilled stage's), where the spec leaves it open.
                    let mut reset = true;
                    for k in (0..n).map(|k| (k + n - 1) % n).filter(|&k| edge_flags[k]) {
                        sink.line(&window[k], &window[(k + 1) % n], std::mem::take(&mut reset));
                    }
                }
                PolygonMode::Point => {
                    for k in (0..n).filter(|&k| edge_flags[k]) {
                        sink.point(&window[k]);
                    }
                }
            }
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

fn clamp01(c: [f32; 4]) -> [f32; 4] {
    c.map(|v| v.clamp(0.0, 1.0))
}
