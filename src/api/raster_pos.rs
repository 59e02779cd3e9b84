//! `glRasterPos` and `glWindowPos` (GL 2.1 §2.13): the current raster position, the
//! point `glBitmap`, `glDrawPixels` and `glCopyPixels` draw at.
//!
//! `glRasterPos` transforms its point as a vertex: modelview, projection, then the clip
//! test against the frustum and the enabled user clip planes (a point outside any of
//! them makes the raster position invalid and changes nothing else), division and the
//! viewport transformation. The point carries the current colours (clamped, §2.14.6),
//! or with `GL_LIGHTING` the front colours the lighting equation gives it, the texture
//! coordinates (generated, §2.12.4, then through each unit's texture matrix) and its eye
//! distance. `glWindowPos` (GL 1.4) takes window coordinates as they are: always valid,
//! z mapped into the depth range after clamping to [0, 1].

use super::Gl;
use crate::enums as gl;
use crate::objects::list::Command;
use crate::state::Cap;
use crate::state::enable::MAX_CLIP_PLANES;
use crate::transform;
use crate::types::*;
use glam::{Vec3, Vec4};

use super::StateValue;

fn clamp01(c: [f32; 4]) -> [f32; 4] {
    c.map(|v| v.clamp(0.0, 1.0))
}

impl Gl {
    /// `glRasterPos4f`; the other forms convert to it.
    pub fn raster_pos4f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::RasterPos([x, y, z, w]));
        }
        if self.reject_in_begin_end("glRasterPos") {
            return;
        }
        let s = &self.state;
        let object = Vec4::new(x, y, z, w);
        let eye = *s.matrices.modelview.top() * object;
        let clip = *s.matrices.projection.top() * eye;
        // §2.12: inside when −w ≤ x, y, z ≤ w and eye · plane ≥ 0 for each enabled plane.
        let inside_frustum = [clip.x, clip.y, clip.z].iter().all(|&c| c <= clip.w && c >= -clip.w);
        let inside_planes = (0..MAX_CLIP_PLANES).all(|i| {
            !s.enables.get(Cap::ALL[Cap::ClipPlane0 as usize + i])
                || eye.dot(s.transform.clip_planes[i]) >= 0.0
        });
        if !inside_frustum || !inside_planes {
            self.state.current.raster.valid = false;
            return;
        }
        let v = &s.viewport;
        let inv_w = if clip.w == 0.0 { 1.0 } else { 1.0 / clip.w };
        let ndc = clip.truncate() * inv_w;
        let (near, far) = (v.near as f32, v.far as f32);
        let position = [
            (ndc.x + 1.0) * 0.5 * v.width as f32 + v.x as f32,
            (ndc.y + 1.0) * 0.5 * v.height as f32 + v.y as f32,
            ndc.z * 0.5 * (far - near) + 0.5 * (near + far),
            clip.w,
        ];
        let c = &s.current;
        let texcoords = self.raster_texcoords(object, eye);
        // §2.13: the colours are the vertex's after lighting, the front face's, lit with
        // the current material and normal (§2.14.1); else the current colours, clamped.
        let (color, secondary_color) = match self.lighting_with(&[s.lighting.materials]) {
            None => (clamp01(c.color), clamp01(c.secondary_color)),
            Some(lighting) => {
                let modelview = *s.matrices.modelview.top();
                let normal = transform::normal_matrix(modelview) * Vec3::from(c.normal);
                let normal = if s.enables.get(Cap::Normalize) {
                    normal.normalize_or_zero()
                } else if s.enables.get(Cap::RescaleNormal) {
                    normal * transform::rescale_normal_factor(modelview)
                } else {
                    normal
                };
                let lit = lighting.shade(eye, normal, &lighting.surface(0).front, c.color);
                (lit.primary, lit.secondary)
            }
        };
        // §2.13: the eye distance, or the current fog coordinate with GL_FOG_COORD.
        let distance = if self.fog_from_depth() { eye.truncate().length() } else { c.fog_coord };
        self.state.current.raster = crate::state::raster_pos::RasterPos {
            position,
            valid: true,
            distance,
            color,
            secondary_color,
            index: c.index,
            texcoords,
        };
        self.raster_pos_hit();
    }

    /// `glWindowPos3f` (GL 1.4, §2.13): x and y as given, z_w = n + clamp(z, 0, 1)·(f − n).
    pub fn window_pos3f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::WindowPos([x, y, z]));
        }
        if self.reject_in_begin_end("glWindowPos") {
            return;
        }
        let s = &self.state;
        let (near, far) = (s.viewport.near, s.viewport.far);
        let depth = near + (z as f64).clamp(0.0, 1.0) * (far - near);
        let c = &s.current;
        self.state.current.raster = crate::state::raster_pos::RasterPos {
            position: [x, y, depth as f32, 1.0],
            valid: true,
            // GL 1.4 §2.13: 0, or the current fog coordinate with GL_FOG_COORD.
            distance: if self.fog_from_depth() { 0.0 } else { c.fog_coord },
            color: clamp01(c.color),
            secondary_color: clamp01(c.secondary_color),
            index: c.index,
            texcoords: c.texcoords,
        };
        self.raster_pos_hit();
    }

    /// The value of `pname` if it names raster position state.
    pub(crate) fn query_raster_pos(&self, pname: GLenum) -> Option<StateValue> {
        let r = &self.state.current.raster;
        let f = |v: [f32; 4]| v.map(f64::from);
        Some(match pname {
            gl::CURRENT_RASTER_POSITION => StateValue::floats(&f(r.position)),
            gl::CURRENT_RASTER_POSITION_VALID => StateValue::boolean(r.valid),
            gl::CURRENT_RASTER_DISTANCE => StateValue::floats(&[r.distance as f64]),
            gl::CURRENT_RASTER_COLOR => StateValue::normalized(&f(r.color)),
            gl::CURRENT_RASTER_SECONDARY_COLOR => StateValue::normalized(&f(r.secondary_color)),
            gl::CURRENT_RASTER_INDEX => StateValue::floats(&[r.index as f64]),
            gl::CURRENT_RASTER_TEXTURE_COORDS => {
                StateValue::floats(&f(r.texcoords[self.state.active_texture]))
            }
            _ => return None,
        })
    }
}
