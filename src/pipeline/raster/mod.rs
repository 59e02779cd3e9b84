//! Rasterization (GL 2.1 §3): primitives in window coordinates become fragments.
//!
//! Every rasterizer here samples at pixel centres (x + ½, y + ½). Triangles are set up
//! once and hand 8×8 blocks of coverage to the fragment core (`pipeline::quad`), which
//! evaluates depth and varyings from the triangle's planes, in 2×2 [`Quad`]s; lines and
//! points hand each fragment to a sink with its window position, depth and
//! perspective-correct varyings.
//! The `bounds` rectangle (scissor box ∩ framebuffer, already resolved) limits where
//! fragments may appear, so nothing outside the window is ever produced.

pub mod line;
pub mod point;
pub mod triangle;

use super::vertex::{Varyings, slot};

/// The varyings flat shading takes from the provoking vertex: both colours (GL 2.1
/// §2.14.7; the fog coordinate and texture coordinates still interpolate).
pub const FLAT_VARYINGS: usize = slot::FOG;

/// A provoking vertex's colours, which replace the interpolated ones under flat shading.
pub type FlatColors = [f32; FLAT_VARYINGS];

/// One fragment.
#[derive(Debug, Clone, Copy)]
pub struct Fragment {
    pub x: usize,
    pub y: usize,
    /// Window depth.
    pub z: f32,
    pub varyings: Varyings,
    /// Whether the fragment comes from a front-facing primitive (GL 2.1 §3.5.1): the
    /// triangle rasterizer is told; points and lines are always front-facing. The
    /// two-sided stencil test (GL 2.0 §4.1.5) chooses its face by this.
    pub front_facing: bool,
}

/// A 2×2 quad of fragments, the fragment core's unit: lane l is window pixel
/// (x + l % 2, y + l / 2), (x, y) even. Covered lanes hold their pixel's depth and
/// varyings; the uncovered ("helper") lanes hold theirs when the draw asks for them
/// (`Triangle::block_quads`), for the differences across the quad that texture
/// level-of-detail and derivatives are computed from. Bit l of `mask` is set when lane
/// l is covered (and is to be shaded and written).
#[derive(Debug, Clone, Copy)]
pub struct Quad {
    pub x: usize,
    pub y: usize,
    pub mask: u8,
    /// Window depth per lane.
    pub z: [f32; 4],
    pub varyings: [Varyings; 4],
    /// As [`Fragment::front_facing`].
    pub front_facing: bool,
}
