//! The binned (tiled) rasterizer back end (DESIGN.md, principle 7).
//!
//! **What it holds.** The work of every draw since the last flush point, as plain data:
//! - `states`: one [`RasterState`] per draw (fragment operations, styles, bounds), so
//!   later GL state changes cannot reach work already queued;
//! - `primitives`: the set-up primitives in submission order, each naming its draw
//!   state, its first vertex in `vertex_data` (3 for a triangle, 2 for a segment, 1 for
//!   a point) and how many varyings its vertices keep, its flat-shaded colours in
//!   `flats` if any, its facing, and for a segment the stipple counter value it starts
//!   at (§3.4.2; the counter is advanced at recording exactly as rasterizing the whole
//!   segment advances it);
//! - `vertex_data`: the vertices packed as x, y, z, 1/w and only the varyings the
//!   primitive's rasterization reads (the draw's fragment core loop decides: 4 for a
//!   smooth-shaded triangle in a fast loop), so recording copies little and a flush
//!   walks little memory;
//! - `tiles`: for each [`TILE`] × [`TILE`] pixel tile of the framebuffer, row-major
//!   from the bottom-left, the indices of the primitives whose conservative bounding
//!   box (clipped to the draw's bounds) touches it, in submission order.
//!
//! **Flush.** At a flush point ([`Bins::flush`]) each tile is rasterized in turn: its
//! primitives in submission order, each with the fragment rectangle narrowed to the
//! tile. A pixel belongs to one tile, so it sees exactly the fragments the immediate
//! back end would give it, in the same order, computed by the same rasterizer code from
//! the same primitive (the rectangle filters fragments and never changes one, see
//! `backend.rs`): the framebuffer ends **bit-identical** to the immediate back end's.
//! Tiles share nothing, so a row of tiles — a band of framebuffer rows, one contiguous
//! piece of each buffer — is shaded by one thread while other threads shade other rows
//! (`ContextBuilder::render_threads`, `MINIGL_THREADS`), without changing a pixel.
//!
//! Memory is bounded: when the queued vertices or tile entries pass a limit, the
//! recorder flushes on the spot (the framebuffer is at hand), so a huge draw costs
//! time, not unbounded memory. Everything is reused from flush to flush.

use super::backend::{self, FLAT_VARYINGS, FlatColors, PrimitiveSink, RasterState, intersect};
use super::clear::PixelRect;
use super::framebuffer::{Framebuffer, RenderTarget};
use super::raster::line::StippleCounter;
use super::raster::point::{PointStyle, width_of};
use super::raster::triangle::{PACKED_HEADER, PackedVertex, Triangle, TriangleVertex};
use super::vertex::{MAX_VARYINGS, slot};
use super::viewport::WindowVertex;

/// Tile edge in pixels: 64 × 64 RGBA8 colour plus 32-bit depth is 32 KiB, the size of
/// a level-1 data cache.
pub const TILE: usize = 64;

/// Queued vertex floats that trigger a flush (8 MiB).
const MAX_VERTEX_FLOATS: usize = 1 << 21;
/// Queued tile entries that trigger a flush (16 MiB of indices).
const MAX_ENTRIES: usize = 1 << 22;

const NO_FLAT: u32 = u32::MAX;

#[derive(Debug, Clone, Copy)]
enum Shape {
    Triangle,
    Line { counter: StippleCounter },
    Point,
}

#[derive(Debug, Clone, Copy)]
struct Recorded {
    shape: Shape,
    /// Where its vertices start in `vertex_data`.
    first_vertex: u32,
    /// How many varyings each of its vertices keeps.
    varyings: u8,
    flat: u32,
    state: u32,
    front: bool,
}

/// The queued work of a context (see the module docs).
#[derive(Debug)]
pub struct Bins {
    states: Vec<RasterState>,
    /// The queued vertices, packed: x, y, z, 1/w and the varyings their primitive's
    /// rasterization reads, no more (a window vertex holds 50 floats of varyings, a
    /// smooth-shaded triangle's fast loop reads 4).
    vertex_data: Vec<f32>,
    /// Flat shading's provoking colours, `FLAT_VARYINGS` floats each.
    flats: Vec<[f32; FLAT_VARYINGS]>,
    primitives: Vec<Recorded>,
    tiles: Vec<Vec<u32>>,
    entries: usize,
    /// The pixels of the queued primitives' bounding boxes: the work estimate that
    /// decides whether a flush is worth more threads.
    queued_pixels: usize,
    /// The framebuffer size the tile grid was laid out for.
    width: usize,
    height: usize,
    columns: usize,
    /// How many threads a flush may shade tile rows on (1: the calling thread only).
    threads: usize,
    /// The least queued work ([`Bins::queued_pixels`]) a flush shades in parallel.
    parallel_min_pixels: usize,
}

/// Below this much work a flush stays on the calling thread: starting threads costs
/// some tens of microseconds, about what shading 16 K pixels takes.
const PARALLEL_MIN_PIXELS: usize = 16 * 1024;

impl Default for Bins {
    fn default() -> Self {
        Bins::with_threads(1)
    }
}

impl Bins {
    /// A queue whose flushes shade on up to `threads` threads (at least 1).
    pub fn with_threads(threads: usize) -> Self {
        Bins {
            states: Vec::new(),
            vertex_data: Vec::new(),
            flats: Vec::new(),
            primitives: Vec::new(),
            tiles: Vec::new(),
            entries: 0,
            queued_pixels: 0,
            width: 0,
            height: 0,
            columns: 0,
            threads: threads.max(1),
            parallel_min_pixels: PARALLEL_MIN_PIXELS,
        }
    }

    /// Shade in parallel whatever the amount of work (for tests of the parallel path).
    pub fn always_parallel(mut self) -> Self {
        self.parallel_min_pixels = 0;
        self
    }

    pub fn is_empty(&self) -> bool {
        self.primitives.is_empty()
    }

    /// Starts recording one draw into a framebuffer of `fb`'s size.
    pub fn record<'a>(&'a mut self, fb: &'a mut Framebuffer, state: &RasterState) -> Recorder<'a> {
        let (width, height) = (fb.width(), fb.height());
        if (width, height) != (self.width, self.height) {
            // A new size: queued work (there is none after a resize's flush point)
            // goes first, then the grid is laid out again.
            self.flush(fb);
            self.width = width;
            self.height = height;
            self.columns = width.div_ceil(TILE);
            self.tiles.resize_with(self.columns * height.div_ceil(TILE), Vec::new);
            self.tiles.truncate(self.columns * height.div_ceil(TILE));
        }
        self.states.push(state.clone());
        Recorder { bins: self, fb }
    }

    /// Rasterizes all queued work into `fb`, tile by tile, and empties the queue.
    ///
    /// Each row of tiles is a band of framebuffer rows of its own ([`Framebuffer::bands`]),
    /// so with enough work the rows are shaded on several threads at once, each taking
    /// the next unshaded row: a pixel still sees its primitives in submission order, and
    /// the result is the same at any thread count.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        if !self.primitives.is_empty() {
            debug_assert_eq!((fb.width(), fb.height()), (self.width, self.height));
            let rows: Vec<_> = fb
                .bands(TILE)
                .into_iter()
                .enumerate()
                .filter(|(row, _)| self.tile_row(*row).iter().any(|bin| !bin.is_empty()))
                .collect();
            let threads = if self.queued_pixels >= self.parallel_min_pixels { self.threads } else { 1 };
            let threads = threads.min(rows.len());
            if threads <= 1 {
                for (row, mut band) in rows {
                    self.shade_tile_row(&mut band, row);
                }
            } else {
                let next = std::sync::Mutex::new(rows.into_iter());
                let work = || {
                    loop {
                        let Some((row, mut band)) = crate::objects::lock(&next).next() else { break };
                        self.shade_tile_row(&mut band, row);
                    }
                };
                std::thread::scope(|s| {
                    for _ in 1..threads {
                        // A thread the system refuses is no error: the others, and this
                        // one, take its rows.
                        let _ = std::thread::Builder::new().spawn_scoped(s, work);
                    }
                    work();
                });
            }
        }
        self.discard();
    }

    /// Empties the queue without rasterizing anything.
    pub fn discard(&mut self) {
        self.states.clear();
        self.vertex_data.clear();
        self.flats.clear();
        self.primitives.clear();
        self.tiles.iter_mut().for_each(Vec::clear);
        self.entries = 0;
        self.queued_pixels = 0;
    }

    /// The bins of tile row `row`.
    fn tile_row(&self, row: usize) -> &[Vec<u32>] {
        &self.tiles[row * self.columns..(row + 1) * self.columns]
    }

    /// Shades the tiles of row `row` into `band`, its framebuffer rows.
    fn shade_tile_row(&self, band: &mut RenderTarget, row: usize) {
        let y0 = row * TILE;
        let mut triangle = Triangle::default();
        for (column, bin) in self.tile_row(row).iter().enumerate() {
            let x0 = column * TILE;
            let tile =
                PixelRect { x0, y0, x1: (x0 + TILE).min(self.width), y1: (y0 + TILE).min(self.height) };
            for &p in bin {
                self.rasterize(band, &self.primitives[p as usize], tile, &mut triangle);
            }
        }
    }

    fn rasterize(&self, fb: &mut RenderTarget, p: &Recorded, tile: PixelRect, triangle: &mut Triangle) {
        let state = &self.states[p.state as usize];
        let bounds = intersect(state.bounds, tile);
        let stride = PACKED_HEADER + p.varyings as usize;
        let data = &self.vertex_data[p.first_vertex as usize..];
        let vertex = |i: usize| unpack_vertex(&data[i * stride..(i + 1) * stride]);
        let flat = (p.flat != NO_FLAT).then(|| &self.flats[p.flat as usize]);
        match p.shape {
            Shape::Triangle => {
                let packed = |i: usize| PackedVertex(&data[i * stride..(i + 1) * stride]);
                backend::triangle(
                    state,
                    [&packed(0), &packed(1), &packed(2)],
                    flat,
                    p.front,
                    bounds,
                    fb,
                    triangle,
                )
            }
            Shape::Line { mut counter } => {
                let (a, b) = (vertex(0), vertex(1));
                backend::line(state, &a, &b, flat, &mut counter, p.front, bounds, fb)
            }
            Shape::Point => backend::point(state, &vertex(0), p.front, bounds, fb),
        }
    }
}

/// A window vertex from its packed form (`Bins::vertex_data`); the varyings it did not
/// keep are zero (its primitive's rasterization never reads them).
#[inline]
fn unpack_vertex(packed: &[f32]) -> WindowVertex {
    let header = [packed[0], packed[1], packed[2], packed[3]];
    WindowVertex::from_parts(header, &packed[PACKED_HEADER..], true)
}

/// Records one draw's primitives (a [`PrimitiveSink`]).
pub struct Recorder<'a> {
    bins: &'a mut Bins,
    fb: &'a mut Framebuffer,
}

/// The pixel rectangle `[x0, x1) × [y0, y1)` around window points, `margin` pixels
/// wider on each side, clipped to `bounds`; all of `bounds` if a coordinate is not
/// finite (the rasterizers decide what such a primitive covers).
fn pixel_box<V: TriangleVertex>(vertices: &[&V], margin: f32, bounds: PixelRect) -> PixelRect {
    let (mut x0, mut y0, mut x1, mut y1) =
        (f32::INFINITY, f32::INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY);
    for v in vertices {
        let (x, y) = (v.x(), v.y());
        if !(x.is_finite() && y.is_finite()) {
            return bounds;
        }
        (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
    }
    // Saturating casts; clamping to the bounds keeps the result inside the window. For
    // values ≥ 0 the cast is the floor, and the ceiling one more unless exact (without
    // `floor`/`ceil`, library calls on baseline x86-64).
    let lo = |c: f32, b0: usize, b1: usize| ((c - margin).max(0.0) as usize).clamp(b0, b1);
    let hi = |c: f32, b0: usize, b1: usize| {
        let c = (c + margin).max(0.0);
        let floor = c as usize;
        floor.saturating_add(((floor as f32) < c) as usize).clamp(b0, b1)
    };
    PixelRect {
        x0: lo(x0, bounds.x0, bounds.x1),
        y0: lo(y0, bounds.y0, bounds.y1),
        x1: hi(x1, bounds.x0, bounds.x1),
        y1: hi(y1, bounds.y0, bounds.y1),
    }
}

impl Recorder<'_> {
    fn state(&self) -> &RasterState {
        self.bins.states.last().expect("a draw is being recorded")
    }

    /// Queues a primitive over `vertices`, binned by the box around them.
    fn push<V: TriangleVertex>(
        &mut self,
        shape: Shape,
        vertices: &[&V],
        varyings: usize,
        flat: Option<&FlatColors>,
        front: bool,
        margin: f32,
    ) {
        let area = pixel_box(vertices, margin, self.state().bounds);
        if area.is_empty() {
            return;
        }
        let bins = &mut *self.bins;
        let varyings = varyings.min(MAX_VARYINGS);
        let floats = vertices.len() * (PACKED_HEADER + varyings);
        if bins.vertex_data.len() + floats > MAX_VERTEX_FLOATS || bins.entries >= MAX_ENTRIES {
            // Flush now; this draw's state stays for what it records next.
            let state = bins.states.last().expect("a draw is being recorded").clone();
            bins.flush(self.fb);
            bins.states.push(state);
        }
        let flat = match flat {
            Some(colours) => {
                bins.flats.push(*colours);
                bins.flats.len() as u32 - 1
            }
            None => NO_FLAT,
        };
        let index = bins.primitives.len() as u32;
        bins.primitives.push(Recorded {
            shape,
            first_vertex: bins.vertex_data.len() as u32,
            varyings: varyings as u8,
            flat,
            state: bins.states.len() as u32 - 1,
            front,
        });
        for v in vertices {
            bins.vertex_data.extend_from_slice(&[v.x(), v.y(), v.z(), v.inv_w()]);
            // A vertex holds at least the varyings its rasterization reads (zeros if not).
            let kept = &v.varyings()[..v.varyings().len().min(varyings)];
            bins.vertex_data.extend_from_slice(kept);
            bins.vertex_data.resize(bins.vertex_data.len() + varyings - kept.len(), 0.0);
        }
        let (tx0, tx1) = (area.x0 / TILE, (area.x1 - 1) / TILE);
        let (ty0, ty1) = (area.y0 / TILE, (area.y1 - 1) / TILE);
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                bins.tiles[ty * bins.columns + tx].push(index);
            }
        }
        bins.entries += (tx1 - tx0 + 1) * (ty1 - ty0 + 1);
        bins.queued_pixels += (area.x1 - area.x0) * (area.y1 - area.y0);
    }
}

impl PrimitiveSink for Recorder<'_> {
    fn triangle<V: TriangleVertex>(&mut self, v: [&V; 3], flat: Option<&FlatColors>, front: bool) {
        let state = self.state();
        let varyings = state.kernel.varyings_needed(state.varying_count);
        self.push(Shape::Triangle, &v, varyings, flat, front, 1.0);
    }

    fn line(
        &mut self,
        a: &WindowVertex,
        b: &WindowVertex,
        flat: Option<&FlatColors>,
        counter: &mut StippleCounter,
        front: bool,
    ) {
        let start = *counter;
        let style = self.state().line;
        super::raster::line::advance_stipple(a, b, &style, counter);
        // The parallelogram reaches w/2 across the segment and half a pixel past an end.
        let varyings = self.state().varying_count;
        self.push(
            Shape::Line { counter: start },
            &[a, b],
            varyings,
            flat,
            front,
            style.width as f32 / 2.0 + 2.0,
        );
    }

    fn point(&mut self, v: &WindowVertex, front: bool) {
        let (width, varyings) = match self.state().point {
            PointStyle::Width(w) => (w, self.state().varying_count),
            // The point rasterizer reads the size after the interpolated varyings.
            PointStyle::PerVertex => (width_of(v.varyings[slot::POINT_SIZE]), MAX_VARYINGS),
        };
        self.push(Shape::Point, &[v], varyings, None, front, width as f32 / 2.0 + 2.0);
    }
}
