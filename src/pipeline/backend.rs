//! The rasterizer back end: the seam of DESIGN.md principle 7, between polygon set-up
//! and rasterization.
//!
//! Set-up hands over *set-up primitives* — triangles in window coordinates with their
//! depth offset applied, line segments with the stipple counter value they start at,
//! points with their flat-shaded colours in place — through the [`PrimitiveSink`] trait.
//! What happens to them is the back end's business:
//!
//! - [`Immediate`] rasterizes each at once into the framebuffer. It is the reference.
//! - [`Bins`](super::bins::Bins) records them with their draw's [`RasterState`], sorts
//!   them into screen tiles, and rasterizes tile by tile at the next flush point. Its
//!   output is bit-identical to the immediate back end's: see `bins.rs`.
//!
//! Both rasterize through the same three functions here ([`triangle`],
//! [`line_fragments`], [`point_fragments`]), which take the rectangle to produce fragments in as an
//! argument: the draw's bounds (scissor ∩ window) for the immediate back end, those
//! bounds ∩ one tile for the binned one. The rasterizers compute every fragment from
//! the primitive alone (integer edge functions, per-pixel interpolation weights, the
//! stipple phase from the segment's start), so the rectangle only filters fragments and
//! never changes one.
//!
//! [`RasterState`] is the part of a draw's resolved state that rasterization and the
//! fragment stage read: it is plain data, copied once per draw, so a tile can be shaded
//! long after the GL state that made it has changed.

use super::clear::PixelRect;
use super::fragment::{self, FragmentState, TexDerivatives};
use super::framebuffer::RenderTarget;
use super::quad::Kernel;
use super::raster::triangle::{Triangle, TriangleVertex};
use super::raster::{self, Fragment, line::StippleCounter};
use super::viewport::WindowVertex;
use crate::state::polygon::STIPPLE_SIZE;

/// Which back end a context rasterizes with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RasterBackend {
    /// Each primitive at once: the reference.
    Immediate,
    /// Binned into tiles, rasterized tile by tile at flush points (bit-identical).
    #[default]
    Binned,
}

impl RasterBackend {
    /// The back end new contexts get: `MINIGL_RASTERIZER=immediate` or `binned` in the
    /// environment, else binned.
    pub fn from_environment() -> Self {
        match std::env::var("MINIGL_RASTERIZER").as_deref() {
            Ok("immediate") => RasterBackend::Immediate,
            _ => RasterBackend::Binned,
        }
    }
}

/// How many threads a binned context shades with unless told: `MINIGL_THREADS` when it
/// is a number of at least 1, else the machine's available parallelism (at most 16).
pub fn default_render_threads() -> usize {
    std::env::var("MINIGL_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n >= 1)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()).min(16))
}

pub use super::raster::{FLAT_VARYINGS, FlatColors};

/// What rasterizing a draw's primitives needs, resolved per draw.
#[derive(Debug, Clone, PartialEq)]
pub struct RasterState {
    pub fragment: FragmentState,
    /// The fragment core loop the draw's triangles are shaded with
    /// ([`Kernel::select`] of `fragment`).
    pub kernel: Kernel,
    /// How many varyings the rasterizers interpolate.
    pub varying_count: usize,
    pub line: raster::line::LineStyle,
    pub point: raster::point::PointStyle,
    /// Point sprite coordinates (§3.3.1), when `GL_POINT_SPRITE` replaces any.
    pub point_sprite: Option<raster::point::PointSprite>,
    /// The polygon stipple (rows bottom-up, bit x = column x), applied to filled
    /// triangles only (§3.5.2; set-up's LINE and POINT modes are not stippled, as Mesa).
    pub polygon_stipple: Option<[u32; STIPPLE_SIZE]>,
    /// Scissor box ∩ framebuffer: no fragment outside it.
    pub bounds: PixelRect,
}

/// Where set-up sends its primitives.
pub trait PrimitiveSink {
    /// A filled triangle; `flat` is the provoking vertex's colours under flat shading.
    fn triangle<V: TriangleVertex>(&mut self, v: [&V; 3], flat: Option<&FlatColors>, front: bool);
    /// A segment, stippled from `counter`, which it advances (§3.4.2).
    fn line(
        &mut self,
        a: &WindowVertex,
        b: &WindowVertex,
        flat: Option<&FlatColors>,
        counter: &mut StippleCounter,
        front: bool,
    );
    /// A point; flat-shaded colours are already in its varyings.
    fn point(&mut self, v: &WindowVertex, front: bool);
}

/// `a` ∩ `b`, empty when they do not meet.
pub fn intersect(a: PixelRect, b: PixelRect) -> PixelRect {
    PixelRect { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) }
}

/// Lines and points make front-facing fragments; those of a back-facing polygon drawn
/// in LINE or POINT mode are back-facing (the two-sided stencil test reads it).
#[inline]
fn faced(front: bool, f: &Fragment, emit: &mut impl FnMut(&Fragment)) {
    if front { emit(f) } else { emit(&Fragment { front_facing: false, ..*f }) }
}

/// Rasterizes a filled triangle into `target`, fragments inside `bounds` only, polygon
/// stipple applied: set-up once (into `scratch`, storage reused from triangle to
/// triangle), then its 8×8 blocks through the draw's fragment core loop (`quad.rs`).
#[allow(clippy::too_many_arguments)]
pub fn triangle<V: TriangleVertex>(
    state: &RasterState,
    v: [&V; 3],
    flat: Option<&FlatColors>,
    front: bool,
    bounds: PixelRect,
    target: &mut RenderTarget,
    scratch: &mut Triangle,
) {
    let count = state.kernel.varyings_needed(state.varying_count);
    if !scratch.set_up(v, count, flat, front, bounds) {
        return;
    }
    let tri = &*scratch;
    let shader = state.kernel.shader(tri);
    tri.walk(state.polygon_stipple.as_ref(), |bx, by, mask| {
        shader(target, &state.fragment, tri, bx, by, mask)
    });
}

/// The fragments of a filled triangle inside `bounds`, polygon stipple applied, one by
/// one (for tests and tools: drawing goes through [`triangle`]).
pub fn triangle_fragments<V: TriangleVertex>(
    state: &RasterState,
    v: [&V; 3],
    flat: Option<&FlatColors>,
    front: bool,
    bounds: PixelRect,
    mut emit: impl FnMut(&Fragment),
) {
    let Some(tri) = raster::triangle::Triangle::new(v, state.varying_count, flat, front, bounds) else {
        return;
    };
    tri.walk(state.polygon_stipple.as_ref(), |bx, by, mask| tri.block_fragments(bx, by, mask, &mut emit));
}

/// The fragments of a segment inside `bounds`, stippled from `counter`, which advances
/// as the whole segment advances it, whatever `bounds` is.
#[allow(clippy::too_many_arguments)]
pub fn line_fragments(
    state: &RasterState,
    a: &WindowVertex,
    b: &WindowVertex,
    flat: Option<&FlatColors>,
    counter: &mut StippleCounter,
    front: bool,
    bounds: PixelRect,
    mut emit: impl FnMut(&Fragment),
) {
    raster::line::rasterize_styled(a, b, state.varying_count, flat, &state.line, counter, bounds, |f| {
        faced(front, f, &mut emit)
    });
}

/// The fragments of a point inside `bounds`.
pub fn point_fragments(
    state: &RasterState,
    v: &WindowVertex,
    front: bool,
    bounds: PixelRect,
    mut emit: impl FnMut(&Fragment),
) {
    raster::point::rasterize_styled(v, &state.point, bounds, |f| faced(front, f, &mut emit));
}

/// Rasterizes a segment into `target` (see [`line_fragments`]), each fragment through
/// the fragment stage with the segment's texture-coordinate derivatives.
#[allow(clippy::too_many_arguments)]
pub fn line(
    state: &RasterState,
    a: &WindowVertex,
    b: &WindowVertex,
    flat: Option<&FlatColors>,
    counter: &mut StippleCounter,
    front: bool,
    bounds: PixelRect,
    target: &mut RenderTarget,
) {
    let derivatives = state.fragment.line_derivatives(a, b);
    line_fragments(state, a, b, flat, counter, front, bounds, |f| {
        fragment::process(target, &state.fragment, f, &derivatives)
    });
}

/// Rasterizes a point into `target`: its texture coordinates are the same over it, so
/// their derivatives are 0, unless point sprites replace them (§3.3.1).
pub fn point(
    state: &RasterState,
    v: &WindowVertex,
    front: bool,
    bounds: PixelRect,
    target: &mut RenderTarget,
) {
    let fs = &state.fragment;
    match state.point_sprite.filter(|_| fs.texturing.is_some()) {
        None => {
            let derivatives = TexDerivatives::default();
            point_fragments(state, v, front, bounds, |f| fragment::process(target, fs, f, &derivatives));
        }
        Some(sprite) => {
            let size = raster::point::width_in(v, &state.point) as f32;
            let (ddx, ddy) = sprite.derivatives(size);
            let derivatives = TexDerivatives { ddx, ddy };
            point_fragments(state, v, front, bounds, |f| {
                let mut f = *f;
                sprite.apply(&mut f, v.x, v.y, size);
                fragment::process(target, fs, &f, &derivatives)
            });
        }
    }
}

/// The reference back end: every primitive is rasterized as it arrives.
pub struct Immediate<'a> {
    target: RenderTarget<'a>,
    state: &'a RasterState,
    /// Set-up storage, reused from triangle to triangle.
    triangle: Triangle,
}

impl<'a> Immediate<'a> {
    pub fn new(target: RenderTarget<'a>, state: &'a RasterState) -> Self {
        Immediate { target, state, triangle: Triangle::default() }
    }
}

impl PrimitiveSink for Immediate<'_> {
    fn triangle<V: TriangleVertex>(&mut self, v: [&V; 3], flat: Option<&FlatColors>, front: bool) {
        triangle(self.state, v, flat, front, self.state.bounds, &mut self.target, &mut self.triangle);
    }

    fn line(
        &mut self,
        a: &WindowVertex,
        b: &WindowVertex,
        flat: Option<&FlatColors>,
        counter: &mut StippleCounter,
        front: bool,
    ) {
        line(self.state, a, b, flat, counter, front, self.state.bounds, &mut self.target);
    }

    fn point(&mut self, v: &WindowVertex, front: bool) {
        point(self.state, v, front, self.state.bounds, &mut self.target);
    }
}
