//! Line rasterization (GL 2.1 §3.4; lecture notes §3.3, rasterization): non-antialiased
//! lines of any integer width, with line stipple.
//!
//! **Which pixels (§3.4.1, §3.4.2).** A segment is *x-major* when |Δx| ≥ |Δy|, else
//! *y-major*. Its fragments are the pixel centres inside a parallelogram: for an x-major
//! segment, two vertical ends and two edges parallel to the segment, `w/2` above and
//! below it (w = the width in whole pixels); y-major segments the same with x and y
//! exchanged. So each column an x-major segment touches holds a run of exactly w
//! fragments centred on the segment, which is §3.4.2's "column of w fragments" of the
//! segment offset by (w − 1)/2 (the two agree but for centres exactly on the
//! parallelogram's edges). The ends follow the diamond-exit rule of §3.4.1: the pixel
//! holding the start point is drawn when the segment leaves that pixel's diamond
//! |x − x_c| + |y − y_c| < ½, the pixel holding the end point is not drawn when the
//! segment ends inside its diamond; each end of the parallelogram is moved by up to half
//! a pixel along the segment to get that, so a strip of connected segments draws each
//! shared vertex's pixel once. This is Mesa's llvmpipe's construction (its
//! `try_setup_line`), reproduced here step for step, including its tie rules:
//! corners snap to the 1/256-pixel grid of the triangle rasterizer, and a centre exactly
//! on an edge belongs to the parallelogram when the edge is a left edge or the bottom
//! one in GL window coordinates (the triangle rule). llvmpipe works in y-down
//! coordinates, so the set-up runs on (x, −y) and mirrors the result back.
//!
//! **Varyings.** Every fragment of a column (row, for y-major) gets the values at the
//! segment's point of that column's centre: t = (x_c − x_a)/(x_b − x_a), varyings
//! interpolated perspective-correctly in t (§3.4.1 eq. 3.7), depth linearly.
//!
//! **Stipple (§3.4.2).** With `GL_LINE_STIPPLE` a segment is cut into pieces of whole
//! pixel steps along its major axis: step i (from the start point) carries counter
//! value s + i, and a run of steps whose stipple bit ((s + i)/factor mod 16) is set is
//! rasterized as a sub-segment by the rules above (one column of w fragments per step,
//! so a wide line is stippled column by column, as the spec says). After a segment the
//! counter has advanced by ⌈major length⌉ steps. [`StippleCounter`] carries s from
//! segment to segment; the draw resets it at `glBegin` and before each independent
//! segment of `GL_LINES`, and lets it run on through strips and loops. The segment
//! rasterized is the one the clipper left: a segment clipped at its start begins its
//! pattern afresh at the clip point (s continues from the previous segment, the
//! invisible part counts nothing), and a segment clipped away entirely does not advance
//! the counter. The spec leaves s at the start of a clipped segment indeterminate; this
//! is what Mesa (its draw module's stipple stage, after clipping) does.
//!
//! **Smooth lines.** `GL_LINE_SMOOTH` is accepted and stored, and lines are drawn
//! aliased (a documented fallback: no coverage → alpha).

use super::{FLAT_VARYINGS, FlatColors, Fragment};
use crate::pipeline::clear::PixelRect;
use crate::pipeline::viewport::WindowVertex;

/// Fractional bits of the grid parallelogram corners snap to (the triangle grid).
const ORDER: u32 = super::triangle::SUBPIXEL_BITS;
const ONE: i64 = 1 << ORDER;
const ONE_F: f32 = ONE as f32;
/// llvmpipe's fill convention for the buffers OSMesa renders to: in its y-down frame,
/// the bottom edge of a horizontal edge pair is inclusive (GL's bottom edge).
const BOTTOM_EDGE_RULE: bool = true;

/// The line stipple of one draw (§3.4.2): `pattern` bit b is used for counter values s
/// with ⌊s / factor⌋ mod 16 = b.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stipple {
    pub pattern: u16,
    /// In [1, 256].
    pub factor: u32,
}

impl Stipple {
    fn bit(&self, s: u32) -> bool {
        (self.pattern >> ((s / self.factor) % 16)) & 1 != 0
    }
}

/// How one draw rasterizes lines, resolved by the API layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LineStyle {
    /// The width in whole pixels, at least 1 (the width given, rounded to nearest).
    pub width: u32,
    /// `None` when `GL_LINE_STIPPLE` is disabled.
    pub stipple: Option<Stipple>,
}

impl Default for LineStyle {
    fn default() -> Self {
        LineStyle { width: 1, stipple: None }
    }
}

/// The stipple counter s (§3.4.2) as it runs from segment to segment.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StippleCounter(pub u32);

impl StippleCounter {
    /// `glBegin`, and each segment of `GL_LINES`.
    pub fn reset(&mut self) {
        self.0 = 0;
    }
}

/// Rasterizes segment a → b with width 1 and no stipple. `flat` replaces the
/// interpolated colours (flat shading).
pub fn rasterize(
    a: &WindowVertex,
    b: &WindowVertex,
    count: usize,
    flat: Option<&FlatColors>,
    bounds: PixelRect,
    emit: impl FnMut(&Fragment),
) {
    let mut counter = StippleCounter::default();
    rasterize_styled(a, b, count, flat, &LineStyle::default(), &mut counter, bounds, emit);
}

/// Rasterizes segment a → b in `style`, stippling from `counter` and advancing it.
#[allow(clippy::too_many_arguments)]
pub fn rasterize_styled(
    a: &WindowVertex,
    b: &WindowVertex,
    count: usize,
    flat: Option<&FlatColors>,
    style: &LineStyle,
    counter: &mut StippleCounter,
    bounds: PixelRect,
    mut emit: impl FnMut(&Fragment),
) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if is_degenerate(dx, dy) {
        return;
    }
    let segment = Segment::new(a, b, count, flat);
    let mut frag = Fragment { x: 0, y: 0, z: a.z, varyings: a.varyings, front_facing: true };
    let mut shade = |x: i64, y: i64| {
        segment.shade(&mut frag, x, y);
        emit(&frag);
    };
    let Some(stipple) = style.stipple else {
        cover((a.x, a.y), (b.x, b.y), style.width, bounds, &mut shade);
        return;
    };
    // Whole pixel steps along the major axis; runs of set bits become sub-segments.
    let length = dx.abs().max(dy.abs());
    let steps = stipple_steps(dx, dy);
    let at = |t: f32| (a.x + dx * t, a.y + dy * t);
    let mut piece = |first: u32, end: Option<u32>| {
        let p = if first == 0 { (a.x, a.y) } else { at(first as f32 / length) };
        let q = end.map_or((b.x, b.y), |e| at(e as f32 / length));
        cover(p, q, style.width, bounds, &mut shade);
    };
    let mut run_start = None;
    for i in 0..steps {
        let on = stipple.bit(counter.0.wrapping_add(i));
        match (on, run_start) {
            (true, None) => run_start = Some(i),
            (false, Some(first)) => {
                piece(first, Some(i));
                run_start = None;
            }
            _ => {}
        }
    }
    if let Some(first) = run_start {
        piece(first, None);
    }
    counter.0 = counter.0.wrapping_add(steps);
}

/// A segment that draws nothing: zero or non-finite length.
fn is_degenerate(dx: f32, dy: f32) -> bool {
    dx == 0.0 && dy == 0.0 || !(dx.is_finite() && dy.is_finite())
}

/// The stipple counter steps a segment of extent (dx, dy) takes: ⌈major length⌉.
fn stipple_steps(dx: f32, dy: f32) -> u32 {
    dx.abs().max(dy.abs()).ceil() as u32
}

/// Advances `counter` as rasterizing segment a → b in `style` does, without
/// rasterizing it (the binned back end records a segment's start value and moves on).
pub fn advance_stipple(a: &WindowVertex, b: &WindowVertex, style: &LineStyle, counter: &mut StippleCounter) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if style.stipple.is_some() && !is_degenerate(dx, dy) {
        counter.0 = counter.0.wrapping_add(stipple_steps(dx, dy));
    }
}

/// Interpolation along one segment: the parameter of a pixel is that of its centre's
/// major coordinate.
struct Segment<'a> {
    a: &'a WindowVertex,
    b: &'a WindowVertex,
    x_major: bool,
    count: usize,
    flat: Option<&'a FlatColors>,
}

impl<'a> Segment<'a> {
    fn new(a: &'a WindowVertex, b: &'a WindowVertex, count: usize, flat: Option<&'a FlatColors>) -> Self {
        Segment { a, b, x_major: (b.x - a.x).abs() >= (b.y - a.y).abs(), count, flat }
    }

    fn shade(&self, frag: &mut Fragment, x: i64, y: i64) {
        let (a, b) = (self.a, self.b);
        let t = if self.x_major {
            (x as f32 + 0.5 - a.x) / (b.x - a.x)
        } else {
            (y as f32 + 0.5 - a.y) / (b.y - a.y)
        };
        let (wa, wb) = ((1.0 - t) * a.inv_w, t * b.inv_w);
        let inv_sum = 1.0 / (wa + wb);
        for k in 0..self.count {
            frag.varyings[k] = (wa * a.varyings[k] + wb * b.varyings[k]) * inv_sum;
        }
        if let Some(provoking) = self.flat {
            frag.varyings[..FLAT_VARYINGS].copy_from_slice(provoking);
        }
        frag.x = x as usize;
        frag.y = y as usize;
        frag.z = a.z + (b.z - a.z) * t;
    }
}

/// Clamped to ±2^29 (2^21 pixels, far beyond any viewport) so that the non-finite or
/// huge window coordinates NaN and ∞ inputs leave after clipping cannot overflow the
/// i64 box and edge arithmetic below (as `triangle::snap`).
fn snap(v: f32) -> i64 {
    const LIMIT: f32 = (1u64 << 29) as f32;
    (v * ONE_F).round_ties_even().clamp(-LIMIT, LIMIT) as i64
}

/// llvmpipe's `sign`: true for x ≥ 0 (so −0 counts as non-negative).
fn sign(x: f32) -> bool {
    x >= 0.0
}

fn fract(f: f32) -> f32 {
    f - f.floor()
}

/// The parallelogram of segment v1 → v2 (positions in llvmpipe's y-down frame, i.e.
/// (x, −y)), corners on the 1/256 grid relative to pixel centres, in the clockwise
/// order llvmpipe's edge functions expect. `None` for a zero-length segment.
fn parallelogram(mut v1: (f32, f32), mut v2: (f32, f32), width: u32) -> Option<([i64; 4], [i64; 4])> {
    let (dx, dy) = (v1.0 - v2.0, v1.1 - v2.1);
    if dx * dx + dy * dy == 0.0 {
        return None;
    }
    // Each end's offset from its pixel's centre.
    let x1diff = v1.0 - v1.0.floor() - 0.5;
    let y1diff = v1.1 - v1.1.floor() - 0.5;
    let mut x2diff = v2.0 - v2.0.floor() - 0.5;
    let mut y2diff = v2.1 - v2.1.floor() - 0.5;
    let half = width as i64 * ONE / 2;
    let (mut x_offset, mut y_offset, mut x_offset_end, mut y_offset_end) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        // Diamond exit: is the start point's pixel drawn, is the end point's?
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(x1diff) == sign(-dx) {
            false
        } else if sign(-y1diff) != sign(dy) {
            true
        } else {
            let y_intersect = fract(v1.1) + x1diff * dydx;
            y_intersect < 1.0 && y_intersect > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(x2diff) != sign(-dx) {
            false
        } else if sign(-y2diff) == sign(dy) {
            true
        } else {
            let y_intersect = fract(v2.1) + x2diff * dydx;
            y_intersect < 1.0 && y_intersect > 0.0
        };
        // Move the ends whose pixel the plain parallelogram would get wrong.
        if dx < 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            if (x1diff <= 0.0) != draw_start {
                x_offset_end = -x1diff - 0.5;
                y_offset_end = x_offset_end * dydx;
            }
            if (x2diff > 0.0) != draw_end {
                x_offset = -x2diff - 0.5;
                y_offset = x_offset * dydx;
            }
        } else {
            if (x1diff > 0.0) != draw_start {
                x_offset = -x1diff + 0.5;
                y_offset = x_offset * dydx;
            }
            if (x2diff <= 0.0) != draw_end {
                x_offset_end = -x2diff + 0.5;
                y_offset_end = x_offset_end * dydx;
            }
        }
        let (xa, xb) = (snap(v1.0 + x_offset - 0.5), snap(v2.0 + x_offset_end - 0.5));
        let (ya, yb) = (snap(v1.1 + y_offset - 0.5), snap(v2.1 + y_offset_end - 0.5));
        Some(([xa, xb, xb, xa], [ya - half, yb - half, yb + half, ya + half]))
    } else {
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(-y1diff) == sign(dy) {
            false
        } else if sign(x1diff) != sign(-dx) {
            true
        } else {
            let x_intersect = fract(v1.0) + y1diff * dxdy;
            x_intersect < 1.0 && x_intersect > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(-y2diff) != sign(dy) {
            false
        } else if sign(x2diff) == sign(-dx) {
            true
        } else {
            let x_intersect = fract(v2.0) + y2diff * dxdy;
            (0.0..1.0).contains(&x_intersect)
        };
        if dy > 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            let (will_draw_start, will_draw_end) =
                if BOTTOM_EDGE_RULE { (y1diff >= 0.0, y2diff < 0.0) } else { (y1diff > 0.0, y2diff <= 0.0) };
            if will_draw_start != draw_start {
                y_offset_end = -y1diff + 0.5;
                x_offset_end = y_offset_end * dxdy;
            }
            if will_draw_end != draw_end {
                y_offset = -y2diff + 0.5;
                x_offset = y_offset * dxdy;
            }
        } else {
            let (will_draw_start, will_draw_end) =
                if BOTTOM_EDGE_RULE { (y1diff < 0.0, y2diff >= 0.0) } else { (y1diff <= 0.0, y2diff > 0.0) };
            if will_draw_start != draw_start {
                y_offset = -y1diff - 0.5;
                x_offset = y_offset * dxdy;
            }
            if will_draw_end != draw_end {
                y_offset_end = -y2diff - 0.5;
                x_offset_end = y_offset_end * dxdy;
            }
        }
        let (xa, xb) = (snap(v1.0 + x_offset - 0.5), snap(v2.0 + x_offset_end - 0.5));
        let (ya, yb) = (snap(v1.1 + y_offset - 0.5), snap(v2.1 + y_offset_end - 0.5));
        Some(([xa - half, xb - half, xb + half, xa + half], [ya, yb, yb, ya]))
    }
}

/// One edge function of the parallelogram: pixel (px, py) of the y-down frame (centre
/// at (px, py) on the shifted grid) is inside when `c + dcdy·py − dcdx·px > 0`.
#[derive(Debug, Clone, Copy)]
struct Plane {
    c: i64,
    dcdx: i64,
    dcdy: i64,
}

/// Visits the pixels (GL window coordinates) of segment p → q at `width`, inside
/// `bounds`.
fn cover(p: (f32, f32), q: (f32, f32), width: u32, bounds: PixelRect, visit: &mut impl FnMut(i64, i64)) {
    if bounds.is_empty() {
        return;
    }
    let Some((mut x, mut y)) = parallelogram((p.0, -p.1), (q.0, -q.1), width.max(1)) else {
        return;
    };
    // llvmpipe's bounding box, then the window: y-down rows −y1 ..= −y0 − 1.
    let adj = BOTTOM_EDGE_RULE as i64;
    let ceil_px = |v: i64, extra: i64| (v + (ONE - 1) + extra) >> ORDER;
    let (min_x, max_x) = (*x.iter().min().unwrap(), *x.iter().max().unwrap());
    let (min_y, max_y) = (*y.iter().min().unwrap(), *y.iter().max().unwrap());
    let col0 = ceil_px(min_x, 0).max(bounds.x0 as i64);
    let col1 = (ceil_px(max_x, 0) - 1).min(bounds.x1 as i64 - 1);
    let row0 = ceil_px(min_y, adj).max(-(bounds.y1 as i64));
    let row1 = (ceil_px(max_y, adj) - 1).min(-(bounds.y0 as i64) - 1);
    if col0 > col1 || row0 > row1 {
        return;
    }
    // Edge functions relative to the box's first pixel keep every product small (the
    // segment was clipped to the viewport: its corners are within 2^15 pixels of it).
    for v in &mut x {
        *v -= col0 * ONE;
    }
    for v in &mut y {
        *v -= row0 * ONE;
    }
    let planes: [Plane; 4] = std::array::from_fn(|i| {
        let j = (i + 1) % 4;
        let (dcdy, dcdx) = (x[i] - x[j], y[i] - y[j]);
        let mut c = dcdx * x[i] - dcdy * y[i];
        // Fill convention: left edges, and the bottom edge in GL's y-up view, include
        // the centres on them.
        let inclusive = dcdx < 0 || (dcdx == 0 && if BOTTOM_EDGE_RULE { dcdy < 0 } else { dcdy > 0 });
        if inclusive {
            c += 1;
        }
        Plane { c, dcdx: dcdx * ONE, dcdy: dcdy * ONE }
    });
    for px in 0..=col1 - col0 {
        // Each plane bounds the rows of this column: dcdy·py > dcdx·px − c.
        let (mut lo, mut hi) = (0, row1 - row0);
        for plane in &planes {
            let k = plane.dcdx * px - plane.c;
            if plane.dcdy > 0 {
                lo = lo.max(k.div_euclid(plane.dcdy) + 1);
            } else if plane.dcdy < 0 {
                // py < k / dcdy with dcdy < 0, i.e. py < (−k) / (−dcdy).
                let d = -plane.dcdy;
                hi = hi.min((-k + d - 1).div_euclid(d) - 1);
            } else if k >= 0 {
                lo = hi + 1;
            }
        }
        for py in lo..=hi {
            visit(col0 + px, -(row0 + py) - 1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::vertex::MAX_VARYINGS;

    fn wv(x: f32, y: f32) -> WindowVertex {
        WindowVertex { x, y, z: 0.0, inv_w: 1.0, varyings: [0.0; MAX_VARYINGS], edge_flag: true }
    }

    const BOUNDS: PixelRect = PixelRect { x0: 0, y0: 0, x1: 32, y1: 32 };

    fn styled(a: WindowVertex, b: WindowVertex, style: LineStyle) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        rasterize_styled(&a, &b, 0, None, &style, &mut StippleCounter::default(), BOUNDS, |f| {
            out.push((f.x, f.y))
        });
        out.sort();
        out
    }

    fn pixels(a: WindowVertex, b: WindowVertex) -> Vec<(usize, usize)> {
        styled(a, b, LineStyle::default())
    }

    #[test]
    fn one_fragment_per_major_column_by_the_diamond_exit_rule() {
        // Start (0.6, 2.3) lies in pixel 0's diamond and leaves it: drawn. End (4.6, 2.3)
        // lies in pixel 4's diamond: not drawn.
        assert_eq!(pixels(wv(0.6, 2.3), wv(4.6, 2.3)), vec![(0, 2), (1, 2), (2, 2), (3, 2)]);
        // Backwards the roles swap: pixel 4 drawn, pixel 0 not.
        assert_eq!(pixels(wv(4.6, 2.3), wv(0.6, 2.3)), vec![(1, 2), (2, 2), (3, 2), (4, 2)]);
        // Start (0.1, 2.9) is outside pixel 0's diamond, but the segment crosses the
        // diamond and leaves it: drawn. End (3.1, 2.9) likewise: pixel 3 is not.
        assert_eq!(pixels(wv(0.1, 2.9), wv(3.1, 2.9)), vec![(0, 2), (1, 2), (2, 2)]);
        // y-major (this and the cases above agree with llvmpipe's output).
        assert_eq!(pixels(wv(1.3, 0.6), wv(2.15, 4.75)), vec![(1, 0), (1, 1), (1, 2), (1, 3), (2, 4)]);
        // Every octant produces max(|dx|, |dy|) fragments from a point inside a diamond.
        for (dx, dy) in [
            (7.0, 3.0),
            (3.0, 7.0),
            (-3.0, 7.0),
            (-7.0, 3.0),
            (-7.0, -3.0),
            (-3.0, -7.0),
            (3.0, -7.0),
            (7.0, -3.0),
        ] {
            let (x, y) = (12.45, 12.6);
            assert_eq!(pixels(wv(x, y), wv(x + dx, y + dy)).len(), 7, "({dx}, {dy})");
        }
    }

    #[test]
    fn a_strip_draws_each_shared_vertex_once() {
        let pts = [wv(1.31, 1.23), wv(9.77, 4.41), wv(18.29, 9.93), wv(25.63, 12.17), wv(27.39, 19.61)];
        let mut hits = std::collections::HashMap::new();
        for w in pts.windows(2) {
            for p in pixels(w[0], w[1]) {
                *hits.entry(p).or_insert(0) += 1;
            }
        }
        assert!(hits.values().all(|&n| n == 1), "{hits:?}");
    }

    #[test]
    fn wide_lines_are_columns_of_w_fragments_centred_on_the_segment() {
        for w in 1..=6u32 {
            let px = styled(wv(2.3, 10.4), wv(20.3, 14.6), LineStyle { width: w, stipple: None });
            let mut columns = std::collections::BTreeMap::<usize, Vec<usize>>::new();
            for (x, y) in px {
                columns.entry(x).or_default().push(y);
            }
            assert_eq!(columns.len(), 18, "width {w}");
            for (x, rows) in columns {
                assert_eq!(rows.len(), w as usize, "width {w} column {x}");
                assert!(rows.windows(2).all(|r| r[1] == r[0] + 1));
                // Centred: the segment's y at the column centre is inside the run,
                // at most half a pixel off its middle.
                let yc = 10.4 + (x as f32 + 0.5 - 2.3) * (4.2 / 18.0);
                let mid = (rows[0] + rows[rows.len() - 1]) as f32 / 2.0 + 0.5;
                assert!((yc - mid).abs() <= 0.5 + 1e-4, "width {w} column {x}: {yc} vs {mid}");
            }
        }
        // y-major: rows of w fragments.
        let px = styled(wv(10.4, 2.3), wv(14.6, 20.3), LineStyle { width: 3, stipple: None });
        assert_eq!(px.len(), 18 * 3);
    }

    #[test]
    fn stipple_runs_along_the_major_axis_and_carries_over() {
        let stipple = Some(Stipple { pattern: 0x00FF, factor: 1 });
        let style = LineStyle { width: 1, stipple };
        let xs: Vec<usize> = styled(wv(0.45, 5.1), wv(30.45, 5.1), style).iter().map(|p| p.0).collect();
        assert_eq!(xs, (0..8).chain(16..24).collect::<Vec<_>>());
        // Factor 2 doubles every bit.
        let style = LineStyle { width: 1, stipple: Some(Stipple { pattern: 0b10, factor: 2 }) };
        let xs: Vec<usize> = styled(wv(0.45, 5.1), wv(30.45, 5.1), style).iter().map(|p| p.0).collect();
        assert_eq!(xs, vec![2, 3]);
        // The counter advances by ⌈length⌉ steps and a strip continues it.
        let style = LineStyle { width: 1, stipple: Some(Stipple { pattern: 0x0101, factor: 1 }) };
        let mut counter = StippleCounter::default();
        let mut xs = Vec::new();
        for (a, b) in [(wv(10.2, 20.1), wv(13.0, 20.1)), (wv(13.0, 20.1), wv(30.0, 20.1))] {
            rasterize_styled(&a, &b, 0, None, &style, &mut counter, BOUNDS, |f| xs.push(f.x));
        }
        assert_eq!(counter.0, 3 + 17);
        assert_eq!(xs, vec![10, 18, 26]);
        // Wide stippled lines drop whole columns.
        let style = LineStyle { width: 3, stipple: Some(Stipple { pattern: 0x5555, factor: 1 }) };
        let px = styled(wv(0.45, 5.1), wv(8.45, 5.1), style);
        assert_eq!(px.len(), 4 * 3);
        assert!(px.iter().all(|p| p.0 % 2 == 0));
    }

    #[test]
    fn nothing_outside_the_bounds() {
        let bounds = PixelRect { x0: 4, y0: 4, x1: 8, y1: 8 };
        let style = LineStyle { width: 5, stipple: None };
        let mut n = 0;
        let (a, b) = (wv(-10.0, 6.3), wv(40.0, 6.7));
        rasterize_styled(&a, &b, 0, None, &style, &mut StippleCounter::default(), bounds, |f| {
            assert!((4..8).contains(&f.x) && (4..8).contains(&f.y));
            n += 1;
        });
        assert_eq!(n, 16);
        // Far-away ends (beyond what clipping leaves) neither overflow nor miss.
        let (a, b) = (wv(-1.0e6, 6.3), wv(1.0e6, 6.7));
        let mut m = 0;
        rasterize_styled(&a, &b, 0, None, &style, &mut StippleCounter::default(), bounds, |_| m += 1);
        assert_eq!(m, 16);
    }
}
