//! Pixel rectangles below the seam (GL 2.1 §3.6.4 "Final Conversion" and
//! "Conversion to Fragments", §3.7 bitmaps, §4.3.3 `glCopyPixels`): resolved rows of
//! colours, depths or stencil values become fragments at the raster position, through
//! the per-fragment operations of `fragment` (stencil rows are written directly).
//!
//! Zoom (§3.6.4): source group i of row j covers the window rectangle with corners
//! (x_r + z_x·i, y_r + z_y·j) and (x_r + z_x·(i + 1), y_r + z_y·(j + 1)); a fragment is
//! produced for each pixel whose centre lies inside it (left and bottom edges included,
//! right and top excluded, whatever the zoom's sign), so a negative zoom mirrors the
//! image about the raster position. Column spans are computed once per rectangle.
//! Everything arrives clipped to `bounds` (scissor box ∩ window: ownership and
//! scissor), with colours in 8-bit fixed point: nothing here decodes an enum.

use super::clear::PixelRect;
use super::fragment::{self, FragmentState};
use super::framebuffer::{Framebuffer, Rgba8};
use super::texenv::Texturing;
use crate::pipeline::framebuffer::STENCIL_SHIFT;
use crate::state::enable::MAX_TEXTURE_UNITS;
use std::sync::Arc;

/// The resolved state of one pixel-rectangle command.
#[derive(Debug, Clone)]
pub struct RectState {
    pub bounds: PixelRect,
    pub fragment: FragmentState,
    /// The raster colour in 8-bit fixed point, after colour sum and fog (GL 2.1
    /// §3.9–§3.10): the colour of bitmap and depth fragments.
    pub color: Rgba8,
    /// Fog for colour fragments (GL 2.1 §3.10), with its factor f: every fragment of a
    /// rectangle has the raster position's fog distance.
    pub fog: Option<(fragment::Fog, f32)>,
    /// The raster position's window z: the depth of bitmap and colour fragments.
    pub z: f32,
    /// Texturing (§3.8.15, which applies to every fragment), with each unit's texture
    /// value at the raster position's coordinates: colour fragments go through the
    /// environments (bitmap and depth fragments' colour has been through them).
    pub texture: Option<(Arc<Texturing>, [[f32; 4]; MAX_TEXTURE_UNITS])>,
}

impl RectState {
    /// A colour fragment of `glDrawPixels` or `glCopyPixels`: textured, then fogged.
    #[inline]
    fn color_fragment(&self, c: Rgba8) -> Rgba8 {
        match (&self.texture, &self.fog) {
            (None, None) => c,
            (None, Some((fog, f))) => fog.blend_rgba8(c, *f),
            (Some((texturing, texels)), fog) => {
                let mut color = fragment::textured(texturing, texels, c.map(|v| v as f32 / 255.0));
                if let Some((fog, f)) = fog {
                    fog.blend(&mut color, *f);
                }
                color.map(fragment::to_unorm8)
            }
        }
    }
}

/// The raster position and `glPixelZoom` factors a rectangle is drawn with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zoom {
    pub x: f64,
    pub y: f64,
    pub zoom_x: f64,
    pub zoom_y: f64,
}

/// The pixels whose centres c + ½ lie in `[min(a, b), max(a, b))`, clipped to `[lo, hi)`.
fn span(origin: f64, zoom: f64, i: usize, lo: usize, hi: usize) -> (usize, usize) {
    let (a, b) = (origin + zoom * i as f64, origin + zoom * (i + 1) as f64);
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    let clip = |v: f64| (v - 0.5).ceil().clamp(lo as f64, hi as f64) as usize;
    (clip(a), clip(b))
}

impl Zoom {
    /// The window columns each of `width` source groups covers, inside `bounds`.
    pub fn columns(&self, width: usize, bounds: &PixelRect, out: &mut Vec<(usize, usize)>) {
        out.clear();
        out.extend((0..width).map(|i| span(self.x, self.zoom_x, i, bounds.x0, bounds.x1)));
    }

    /// The window rows source row j covers, inside `bounds`.
    pub fn rows(&self, j: usize, bounds: &PixelRect) -> (usize, usize) {
        span(self.y, self.zoom_y, j, bounds.y0, bounds.y1)
    }
}

/// One source row, resolved.
#[derive(Debug, Clone, Copy)]
pub enum Row<'a> {
    /// Colour fragments at the raster depth.
    Colors(&'a [Rgba8]),
    /// Depth fragments (window z in [0, 1]) with the raster colour.
    Depths(&'a [f32]),
    /// Stencil values written through `writemask`, no per-fragment operation.
    Stencil { values: &'a [u8], writemask: u8 },
}

/// Buffers reused from command to command.
#[derive(Debug, Default)]
pub struct Scratch {
    pub columns: Vec<(usize, usize)>,
    pub floats: Vec<[f32; 4]>,
    pub colors: Vec<Rgba8>,
    pub depths: Vec<f32>,
    pub indices: Vec<i64>,
    pub stencil: Vec<u8>,
    /// `glCopyPixels`: the source rectangle, read whole before anything is drawn.
    pub copy_colors: Vec<Rgba8>,
    pub copy_depths: Vec<u32>,
    pub copy_stencil: Vec<u8>,
}

/// Draws source row `j` (covering the window rows `rows`) into the window columns of
/// `columns` (one span per source group).
pub fn draw_row(
    fb: &mut Framebuffer,
    state: &RectState,
    columns: &[(usize, usize)],
    (y0, y1): (usize, usize),
    row: Row<'_>,
) {
    let width = fb.width();
    let mut target = fb.target();
    for y in y0..y1 {
        for (i, &(x0, x1)) in columns.iter().enumerate() {
            for x in x0..x1 {
                match row {
                    Row::Colors(c) => {
                        let color = state.color_fragment(c[i]);
                        fragment::process_rgba8(&mut target, &state.fragment, x, y, state.z, true, color);
                    }
                    Row::Depths(d) => {
                        fragment::process_rgba8(&mut target, &state.fragment, x, y, d[i], true, state.color);
                    }
                    Row::Stencil { values, writemask } => {
                        if let Some(ds) = target.depth_stencil.as_mut().filter(|ds| ds.has_stencil) {
                            let w = &mut ds.words[y * width + x];
                            let mask = (writemask as u32) << STENCIL_SHIFT;
                            *w = (*w & !mask) | ((values[i] as u32) << STENCIL_SHIFT & mask);
                        }
                    }
                }
            }
        }
    }
}

/// `glBitmap` (§3.7): a fragment of the raster colour and depth at `(x0 + i, y0 + j)` for
/// each set bit `(i, j)` of the `width × height` bitmap, inside `bounds`.
pub fn bitmap(
    fb: &mut Framebuffer,
    state: &RectState,
    (x0, y0): (i64, i64),
    (width, height): (usize, usize),
    bit: impl Fn(usize, usize) -> bool,
) {
    let b = &state.bounds;
    let mut target = fb.target();
    // The raster position may be huge (moved by glBitmap or set by glWindowPos): its
    // floor saturates to ±i64::MAX, so the offsets saturate too.
    for j in 0..height {
        let y = y0.saturating_add(j as i64);
        if y < b.y0 as i64 || y >= b.y1 as i64 {
            continue;
        }
        for i in 0..width {
            let x = x0.saturating_add(i as i64);
            if x >= b.x0 as i64 && x < b.x1 as i64 && bit(i, j) {
                fragment::process_rgba8(
                    &mut target,
                    &state.fragment,
                    x as usize,
                    y as usize,
                    state.z,
                    true,
                    state.color,
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoom_covers_pixel_centres_and_mirrors_when_negative() {
        let b = PixelRect { x0: 0, y0: 0, x1: 100, y1: 100 };
        let z = Zoom { x: 10.0, y: 20.0, zoom_x: 2.0, zoom_y: -3.0 };
        let mut cols = Vec::new();
        z.columns(3, &b, &mut cols);
        assert_eq!(cols, [(10, 12), (12, 14), (14, 16)]);
        assert_eq!(z.rows(0, &b), (17, 20));
        assert_eq!(z.rows(1, &b), (14, 17));
        // Half a pixel of zoom: every other group covers no centre.
        let z = Zoom { x: 0.0, y: 0.0, zoom_x: 0.5, zoom_y: 1.0 };
        z.columns(4, &b, &mut cols);
        assert_eq!(cols, [(0, 0), (0, 1), (1, 1), (1, 2)]);
        // Clipped to the bounds.
        let z = Zoom { x: -1.0, y: 99.0, zoom_x: 1.0, zoom_y: 1.0 };
        z.columns(2, &b, &mut cols);
        assert_eq!(cols, [(0, 0), (0, 1)]);
        assert_eq!(z.rows(1, &b), (100, 100));
    }
}
