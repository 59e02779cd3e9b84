//! The seam between the GL state machine and the renderer (DESIGN.md): at a draw, the
//! state the pipeline needs is resolved into a `DrawState` — matrices multiplied, user
//! clip planes carried to clip space, viewport, scissor, masks, shade model — and the
//! pipeline runs on it. Nothing below this file sees a `GLenum`.

use super::Gl;
use super::feedback::ModeSink;
use crate::pipeline::assembly::PrimitiveMode;
use crate::pipeline::backend::{Immediate, RasterBackend};
use crate::pipeline::clip::ClipPlanes;
use crate::pipeline::draw::{self, DrawState};
use crate::pipeline::feedback;
use crate::pipeline::fragment::FragmentState;
use crate::pipeline::phong::PhongShading;
use crate::pipeline::vertex::{FixedFunctionVertex, NormalScaling, slot};
use crate::pipeline::viewport::Viewport;
use crate::state::enable::MAX_CLIP_PLANES;
use crate::state::{Cap, ShadeModel};
use crate::transform;
use glam::Vec4;
use std::sync::Arc;

/// Which vertex batch a draw draws.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Batch<'a> {
    /// `glBegin` … `glEnd`'s.
    Immediate,
    /// An array draw's, vertex by vertex.
    Arrays,
    /// An indexed array draw's distinct vertices, assembled through its element list
    /// (`array_draw::Scratch::elements`).
    ArrayElements,
    /// A display list's stored batch, drawn as compiled (`lists.rs`).
    Stored(&'a crate::pipeline::vertex::VertexBatch),
}

impl Gl {
    fn draw_state(&self, mode: PrimitiveMode) -> DrawState {
        let s = &self.state;
        let projection = *s.matrices.projection.top();
        // User planes (eye space) to clip space: a clip-space point p is inside when
        // p · (P⁻¹)ᵀ h ≥ 0, since p_eye = P⁻¹ p (GL 2.1 §2.12).
        // The inverse is only worked out when a plane is enabled.
        let mut to_clip = None;
        let mut user = [Vec4::ZERO; MAX_CLIP_PLANES];
        let mut user_count = 0;
        for (i, plane) in s.transform.clip_planes.iter().enumerate() {
            let cap = Cap::ALL[Cap::ClipPlane0 as usize + i];
            if s.enables.get(cap) {
                let to_clip = *to_clip.get_or_insert_with(|| projection.inverse().transpose());
                user[user_count] = to_clip * *plane;
                user_count += 1;
            }
        }
        let modelview = *s.matrices.modelview.top();
        let normal_scaling = if s.enables.get(Cap::Normalize) {
            NormalScaling::Normalize
        } else if s.enables.get(Cap::RescaleNormal) {
            NormalScaling::Rescale(transform::rescale_normal_factor(modelview))
        } else {
            NormalScaling::None
        };
        let v = &s.viewport;
        let (front, back) = self.draw_targets();
        let mut lighting = self.lighting();
        // Phong shading takes the lighting to the fragment stage, lit with the material
        // of the batch's last vertex (phong.rs); without lighting it is smooth shading.
        let last_material = self.immediate_materials.len().saturating_sub(1) as u32;
        let phong = lighting
            .take_if(|_| s.lighting.shade_model == ShadeModel::Phong)
            .map(|l| Arc::new(PhongShading::new(l, last_material)));
        // Two-sided Gouraud lighting's back colours ride through clipping with the rest;
        // Phong shading interpolates the eye position and normal instead.
        let two_sided = lighting.as_ref().is_some_and(|l| l.two_sided);
        let varying_count = if phong.is_some() {
            slot::EYE_NORMAL + 3
        } else if two_sided {
            slot::BACK_SECONDARY_COLOR + 4
        } else {
            slot::FOG + 1
        };
        // The coordinates of units up to the last one that samples.
        let texturing = self.texturing();
        let texture_units_used = texturing.as_ref().and_then(|t| t.units.last()).map_or(0, |u| u.unit + 1);
        let varying_count = varying_count.max(slot::TEXCOORD0 + 4 * texture_units_used);
        DrawState {
            mode,
            vertex: FixedFunctionVertex {
                modelview_projection: projection * modelview,
                texture_matrices: std::array::from_fn(|u| *s.matrices.texture[u].top()),
                texgen: self.texgen(),
                texture_units_used,
                normal_matrix: transform::normal_matrix(modelview),
                normal_scaling,
                point_attenuation: self.point_attenuation(modelview),
                fog_depth_row: (s.enables.get(Cap::Fog) && self.fog_from_depth()).then(|| modelview.row(2)),
                modelview,
                lighting,
                eye_varyings: phong.is_some(),
            },
            clip_planes: ClipPlanes::new(&user[..user_count]),
            viewport: Viewport {
                x: crate::pipeline::viewport::bounded_origin(v.x),
                y: crate::pipeline::viewport::bounded_origin(v.y),
                width: v.width as f32,
                height: v.height as f32,
                near: v.near as f32,
                far: v.far as f32,
            },
            varying_count,
            flat_shading: s.lighting.shade_model == ShadeModel::Flat,
            bounds: self.scissored_rect(),
            fragment: FragmentState::new(s.color.color_mask, front, back)
                .with_ops(self.fragment_ops())
                .with_coloring(self.color_sum_applies(), self.fog_stage())
                .with_phong(phong)
                .with_texturing(texturing),
            polygon: self.polygon_setup(),
            line: self.line_style(),
            point: self.point_style(),
            point_sprite: self.point_sprite(),
        }
    }

    /// Draws the vertices of the batch `glBegin` … `glEnd` collected.
    pub(crate) fn draw_immediate(&mut self, mode: PrimitiveMode) {
        self.draw_batch(mode, Batch::Immediate)
    }

    /// Draws the immediate-mode batch, or the batch an array draw fetched
    /// (`array_draw.rs`).
    pub(crate) fn draw_batch(&mut self, mode: PrimitiveMode, batch: Batch<'_>) {
        if !self.renders() {
            return self.feedback_batch(mode, batch);
        }
        let state = self.draw_state(mode);
        if !state.has_effect() {
            return;
        }
        let raster = state.raster_state();
        let (vertices, elements) = match batch {
            Batch::Immediate => (&self.immediate_vertices, None),
            Batch::Arrays => (&self.array_vertices, None),
            Batch::ArrayElements => (&self.array_vertices, Some(self.array_scratch.elements())),
            Batch::Stored(vertices) => (vertices, None),
        };
        let scratch = &mut self.draw_scratch;
        match self.raster_backend {
            RasterBackend::Immediate => draw::run_elements(
                &state,
                vertices,
                elements,
                scratch,
                &mut Immediate::new(self.fb.target(), &raster),
            ),
            RasterBackend::Binned => draw::run_elements(
                &state,
                vertices,
                elements,
                scratch,
                &mut self.bins.record(&mut self.fb, &raster),
            ),
        }
    }

    /// A draw in `GL_SELECT` or `GL_FEEDBACK` mode (§5.2–§5.3): the geometry stages
    /// only, ending in the mode's sink (`pipeline::feedback`); nothing is rasterized.
    fn feedback_batch(&mut self, mode: PrimitiveMode, batch: Batch<'_>) {
        let mut state = self.draw_state(mode);
        // Feedback reports texture unit 0's coordinates, which the vertex stage then
        // writes.
        state.vertex.texture_units_used = state.vertex.texture_units_used.max(1);
        // Feedback reports colours lit per vertex, also under MGL_PHONG (which moves the
        // lighting to the fragment stage when rasterizing).
        if state.vertex.eye_varyings {
            state.vertex.eye_varyings = false;
            state.vertex.lighting = self.lighting();
        }
        state.varying_count = state.varying_count.max(slot::TEXCOORD0 + 4);
        let mut scratch = std::mem::take(&mut self.feedback_scratch);
        let (vertices, elements) = match batch {
            Batch::Immediate => (&self.immediate_vertices, None),
            Batch::Arrays => (&self.array_vertices, None),
            Batch::ArrayElements => (&self.array_vertices, Some(self.array_scratch.elements())),
            Batch::Stored(vertices) => (vertices, None),
        };
        let r = &mut self.render;
        match r.sink() {
            Some(ModeSink::Feedback(mut w)) => {
                feedback::run(&state, vertices, elements, &mut scratch, &mut w)
            }
            Some(ModeSink::Select(mut w)) => feedback::run(&state, vertices, elements, &mut scratch, &mut w),
            None => {}
        }
        self.feedback_scratch = scratch;
    }
}
