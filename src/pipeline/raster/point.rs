//! Point rasterization (GL 2.1 §3.3; lecture notes §3.3, rasterization): non-antialiased
//! points are squares of w × w fragments, w the point width in whole pixels.
//!
//! The width is the point size rounded to the nearest integer, a half rounding down (on
//! the 1/256 grid, as Mesa's llvmpipe rounds), and clamped to [1, 255]. The size is the
//! per-draw `glPointSize` clamped to [`GL_POINT_SIZE_MIN`, `GL_POINT_SIZE_MAX`], or with
//! distance attenuation the size the vertex stage derived for the vertex
//! ([`slot::POINT_SIZE`]).
//!
//! §3.3.1 centres the square for odd w on the centre of the pixel holding the point,
//! for even w on the pixel corner nearest to it: its lower-left fragment is
//! (⌊x⌋ − (w − 1)/2, ⌊y⌋ − (w − 1)/2) for odd w and (⌊x + ½⌋ − w/2, ⌊y + ½⌋ − w/2)
//! for even w, with x and y first snapped to the 1/256-pixel grid of the other
//! rasterizers (llvmpipe does the same; it decides positions within 1/512 of a pixel
//! edge, or of a pixel centre for even w). Every fragment carries the vertex's depth
//! and varyings. A point whose
//! centre the clipper removed is not drawn at all, however wide (§2.12); fragments
//! outside `bounds` are dropped.
//!
//! `GL_POINT_SMOOTH` is accepted and stored, and points are drawn aliased (a documented
//! fallback: no coverage → alpha).
//!
//! **Point sprites** (§3.3.1, `GL_POINT_SPRITE`): the same squares, and each texture
//! unit with `GL_COORD_REPLACE` has its coordinates replaced per fragment by
//! s = ½ + (x_f + ½ − x_w)/size and t = ½ ± (y_f + ½ − y_w)/size, r = 0, q = 1
//! ([`PointSprite`]; + with `GL_POINT_SPRITE_COORD_ORIGIN` LOWER_LEFT, − with
//! UPPER_LEFT), size the point's width.
//!
//! [`GL_POINT_SIZE_MIN`]: crate::enums::POINT_SIZE_MIN
//! [`GL_POINT_SIZE_MAX`]: crate::enums::POINT_SIZE_MAX
//! [`slot::POINT_SIZE`]: crate::pipeline::vertex::slot::POINT_SIZE

use super::Fragment;
use crate::pipeline::clear::PixelRect;
use crate::pipeline::vertex::slot;
use crate::pipeline::viewport::WindowVertex;
use crate::state::enable::MAX_TEXTURE_UNITS;

/// The largest point width drawn (`GL_ALIASED_POINT_SIZE_RANGE`'s maximum).
pub const MAX_WIDTH: u32 = 255;

/// How one draw sizes its points, resolved by the API layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointStyle {
    /// Every point has this width (≥ 1).
    Width(u32),
    /// Each vertex carries its derived size in `slot::POINT_SIZE` (distance attenuation).
    PerVertex,
}

impl Default for PointStyle {
    fn default() -> Self {
        PointStyle::Width(1)
    }
}

/// Point sprite coordinate replacement of a draw (§3.3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PointSprite {
    /// Bit u set: unit u's coordinates are replaced (`GL_COORD_REPLACE`).
    pub units: u8,
    /// `GL_POINT_SPRITE_COORD_ORIGIN` is UPPER_LEFT (t = 0 at the top).
    pub upper_left: bool,
}

impl PointSprite {
    /// The direction t runs in y.
    fn t_sign(&self) -> f32 {
        if self.upper_left { -1.0 } else { 1.0 }
    }

    /// Replaces the replaced units' coordinates of fragment `f` of a point at window
    /// (x, y) of width `size`.
    #[inline]
    pub fn apply(&self, f: &mut Fragment, x: f32, y: f32, size: f32) {
        let s = 0.5 + (f.x as f32 + 0.5 - x) / size;
        let t = 0.5 + self.t_sign() * (f.y as f32 + 0.5 - y) / size;
        for unit in (0..MAX_TEXTURE_UNITS).filter(|u| self.units & (1 << u) != 0) {
            let at = slot::TEXCOORD0 + 4 * unit;
            f.varyings[at..at + 4].copy_from_slice(&[s, t, 0.0, 1.0]);
        }
    }

    /// The replaced coordinates' derivatives along x and y (s and t step 1/size per
    /// pixel), per unit, for λ.
    pub fn derivatives(&self, size: f32) -> ([[f32; 3]; MAX_TEXTURE_UNITS], [[f32; 3]; MAX_TEXTURE_UNITS]) {
        let (mut ddx, mut ddy) = ([[0.0; 3]; MAX_TEXTURE_UNITS], [[0.0; 3]; MAX_TEXTURE_UNITS]);
        for unit in (0..MAX_TEXTURE_UNITS).filter(|u| self.units & (1 << u) != 0) {
            ddx[unit] = [1.0 / size, 0.0, 0.0];
            ddy[unit] = [0.0, self.t_sign() / size, 0.0];
        }
        (ddx, ddy)
    }
}

/// The width a point of `v` is drawn with in `style`.
pub fn width_in(v: &WindowVertex, style: &PointStyle) -> u32 {
    match *style {
        PointStyle::Width(w) => w.max(1),
        PointStyle::PerVertex => width_of(v.varyings[slot::POINT_SIZE]),
    }
}

/// The width a point of `size` is drawn with.
pub fn width_of(size: f32) -> u32 {
    if size.is_nan() {
        return 1;
    }
    let fixed = (size.min(MAX_WIDTH as f32) * 256.0).round_ties_even() as i64;
    (((fixed + 127) >> 8).max(1) as u32).min(MAX_WIDTH)
}

/// Rasterizes a point of width 1: the fragment of the pixel holding it.
pub fn rasterize(v: &WindowVertex, bounds: PixelRect, emit: impl FnMut(&Fragment)) {
    rasterize_styled(v, &PointStyle::Width(1), bounds, emit);
}

/// Rasterizes a point in `style`.
pub fn rasterize_styled(
    v: &WindowVertex,
    style: &PointStyle,
    bounds: PixelRect,
    mut emit: impl FnMut(&Fragment),
) {
    let w = width_in(v, style) as i64;
    if !(v.x.is_finite() && v.y.is_finite()) {
        return;
    }
    // On the 1/256 grid, as llvmpipe positions points.
    let snap = |c: f32| (c * 256.0).round_ties_even() as i64;
    let corner =
        |c: f32| if w % 2 == 1 { (snap(c) >> 8) - (w - 1) / 2 } else { ((snap(c) + 128) >> 8) - w / 2 };
    let (x0, y0) = (corner(v.x), corner(v.y));
    let xs = x0.max(bounds.x0 as i64)..(x0 + w).min(bounds.x1 as i64);
    let ys = y0.max(bounds.y0 as i64)..(y0 + w).min(bounds.y1 as i64);
    let mut frag = Fragment { x: 0, y: 0, z: v.z, varyings: v.varyings, front_facing: true };
    for y in ys {
        for x in xs.clone() {
            frag.x = x as usize;
            frag.y = y as usize;
            emit(&frag);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::vertex::MAX_VARYINGS;

    fn square(x: f32, y: f32, w: u32) -> Vec<(usize, usize)> {
        let v = WindowVertex { x, y, z: 0.0, inv_w: 1.0, varyings: [0.0; MAX_VARYINGS], edge_flag: true };
        let mut out = Vec::new();
        rasterize_styled(&v, &PointStyle::Width(w), PixelRect { x0: 0, y0: 0, x1: 16, y1: 16 }, |f| {
            out.push((f.x, f.y))
        });
        out
    }

    #[test]
    fn odd_sizes_centre_on_the_pixel_even_sizes_on_the_nearest_corner() {
        assert_eq!(square(5.3, 7.8, 1), vec![(5, 7)]);
        assert_eq!(square(5.3, 7.8, 3), (6..9).flat_map(|y| (4..7).map(move |x| (x, y))).collect::<Vec<_>>());
        // Nearest corner of (5.3, 7.8) is (5, 8): rows 7..9, columns 4..6.
        assert_eq!(square(5.3, 7.8, 2), vec![(4, 7), (5, 7), (4, 8), (5, 8)]);
        assert_eq!(square(5.7, 7.2, 4).len(), 16);
        assert_eq!(square(5.7, 7.2, 4)[0], (4, 5));
        // Snapped first: 5.4999 is 5.5 on the grid, so its nearest corner is 6.
        assert_eq!(square(5.4999, 7.2, 2)[0], (5, 6));
        // Clipped by the bounds.
        assert_eq!(square(0.5, 0.5, 5).len(), 9);
    }

    #[test]
    fn widths_round_to_nearest_half_down_and_clamp() {
        assert_eq!(width_of(0.1), 1);
        assert_eq!(width_of(2.5), 2);
        assert_eq!(width_of(2.51), 3);
        assert_eq!(width_of(3.4), 3);
        assert_eq!(width_of(3.6), 4);
        assert_eq!(width_of(1e9), MAX_WIDTH);
        assert_eq!(width_of(f32::INFINITY), MAX_WIDTH);
        assert_eq!(width_of(f32::NAN), 1);
    }
}
