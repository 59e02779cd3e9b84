//! Perspective division and the viewport transformation (GL 2.1 §2.11.1): clip
//! coordinates → normalized device coordinates (divide by w) → window coordinates
//! (x, y in pixels with y up from the window's bottom edge, z in the depth range).
//!
//! A window vertex keeps 1/w_clip: the rasterizer needs it to interpolate varyings
//! perspective-correctly (§3.5.1, equation 3.9).

use super::framebuffer::MAX_DIMENSION;
use super::vertex::{ClipVertex, MAX_VARYINGS, Varyings};
use glam::Vec4;

/// The range the transformation clamps a viewport's origin to (GL 4.1's
/// `GL_VIEWPORT_BOUNDS_RANGE`; GL 2.1 sets no bound and `glGetIntegerv(GL_VIEWPORT)`
/// keeps the value set). A viewport of width ≤ `MAX_DIMENSION` whose origin lies beyond
/// it misses every framebuffer either way, so no pixel changes, while window
/// coordinates stay small enough for the rasterizer's fixed-point edge functions (an
/// origin near `i32::MAX` overflowed their i64 products).
pub const VIEWPORT_BOUNDS: [i32; 2] = [-2 * MAX_DIMENSION as i32, MAX_DIMENSION as i32];

/// A viewport origin coordinate as the transformation uses it.
pub fn bounded_origin(c: i32) -> f32 {
    c.clamp(VIEWPORT_BOUNDS[0], VIEWPORT_BOUNDS[1]) as f32
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    pub x: f32,
    pub y: f32,
    pub width: f32,
    pub height: f32,
    pub near: f32,
    pub far: f32,
}

/// A vertex in window coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowVertex {
    pub x: f32,
    pub y: f32,
    /// Window depth, in the depth range.
    pub z: f32,
    pub inv_w: f32,
    pub varyings: Varyings,
    pub edge_flag: bool,
}

impl WindowVertex {
    /// The vertex of window x, y, z and 1/w `header` whose leading varyings are
    /// `varyings` (the rest 0): a packed vertex widened.
    #[inline]
    pub fn from_parts(header: [f32; 4], varyings: &[f32], edge_flag: bool) -> Self {
        let [x, y, z, inv_w] = header;
        let mut window = WindowVertex { x, y, z, inv_w, varyings: [0.0; MAX_VARYINGS], edge_flag };
        let n = varyings.len().min(MAX_VARYINGS);
        window.varyings[..n].copy_from_slice(&varyings[..n]);
        window
    }
}

impl Viewport {
    /// x_w = (p_x + 1) w/2 + x, y_w = (p_y + 1) h/2 + y, z_w = p_z (f − n)/2 + (n + f)/2.
    /// The clipper guarantees w > 0 for every vertex it passes on.
    pub fn to_window(&self, v: &ClipVertex) -> WindowVertex {
        WindowVertex::from_parts(self.window_header(v.position), &v.varyings, v.edge_flag)
    }

    /// Window x, y, z and 1/w of clip-space `position`, exactly as
    /// [`to_window`](Self::to_window) computes them: the header of a packed vertex.
    #[inline]
    pub fn window_header(&self, position: Vec4) -> [f32; 4] {
        let inv_w = 1.0 / position.w;
        let ndc = position.truncate() * inv_w;
        let [x, y] = self.ndc_to_window_xy(ndc.x, ndc.y);
        [x, y, ndc.z * 0.5 * (self.far - self.near) + 0.5 * (self.near + self.far), inv_w]
    }

    /// The window x and y of a clip-space position (w ≠ 0), exactly as
    /// [`to_window`](Self::to_window) computes them.
    pub fn window_xy(&self, position: Vec4) -> [f32; 2] {
        let inv_w = 1.0 / position.w;
        self.ndc_to_window_xy(position.x * inv_w, position.y * inv_w)
    }

    fn ndc_to_window_xy(&self, x: f32, y: f32) -> [f32; 2] {
        [(x + 1.0) * 0.5 * self.width + self.x, (y + 1.0) * 0.5 * self.height + self.y]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_ndc_corners_to_the_viewport_and_depth_range() {
        let vp = Viewport { x: 10.0, y: 20.0, width: 100.0, height: 50.0, near: 0.25, far: 0.75 };
        let v = |p: Vec4| {
            vp.to_window(&ClipVertex { position: p, varyings: [0.0; MAX_VARYINGS], edge_flag: true })
        };
        let a = v(Vec4::new(-2.0, -2.0, -2.0, 2.0));
        assert_eq!((a.x, a.y, a.z, a.inv_w), (10.0, 20.0, 0.25, 0.5));
        let b = v(Vec4::new(1.0, 1.0, 1.0, 1.0));
        assert_eq!((b.x, b.y, b.z), (110.0, 70.0, 0.75));
    }
}
