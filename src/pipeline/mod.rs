//! The software renderer below the seam. Nothing here sees a `GLenum`, an object name,
//! a thread-local or an error flag: the `api` layer hands it resolved, typed work.
//!
//! Stage order (DESIGN.md): fetch → vertex → assembly → (tessellation) → (geometry) → clip →
//! divide + viewport + cull → setup → raster → fragment → per-fragment ops →
//! framebuffer. `draw::run` is that order up to set-up, one stage per file; set-up hands
//! its primitives to a rasterizer back end (`backend`: at once, the reference; or
//! `bins`: sorted into tiles and rasterized at the next flush point, bit-identical).
//! Triangles' blocks go to the fragment core (`quad`, in lanes of `lanes`), which runs
//! a fast loop specialised for the draw or the general one; the general loop, lines and
//! points go fragment by fragment through the fragment stage (`fragment`) and the
//! per-fragment operations (`fragment_ops`). In the feedback and selection render
//! modes a draw runs `feedback::run` instead of `draw::run`: the same geometry stages,
//! ending in a sink that records primitives rather than a rasterizer.

pub mod accum;
pub mod assembly;
pub mod backend;
pub mod bins;
pub mod clear;
pub mod clip;
pub mod draw;
pub mod feedback;
pub mod fragment;
pub mod fragment_ops;
pub mod framebuffer;
pub mod lanes;
pub mod lighting;
pub mod phong;
pub mod pixel_rect;
pub mod present;
pub mod quad;
pub mod raster;
pub mod sampler;
pub mod setup;
pub mod texenv;
pub mod texgen;
pub mod vertex;
pub mod viewport;
