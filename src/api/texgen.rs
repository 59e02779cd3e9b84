//! Texture coordinate generation at the API (GL 2.1 §2.12.4): `glTexGen{ifd}` and
//! `glTexGen{ifd}v` set a coordinate's mode and planes on the active texture unit,
//! `glGetTexGen{ifd}v` (§6.1.3) reads them back; and, at a draw, [`Gl::texgen`] resolves
//! the enables and the state into the vertex stage's [`TexGen`] per unit (which
//! `glRasterPos` applies too, §2.13).
//!
//! The state is the unit's `texgen` (`state::texgen`); the double forms convert to
//! single precision at the door, as Mesa does (the state is single precision), and are
//! compiled into display lists as the float forms.

use super::params::Values;
use super::{Gl, StateValue};
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::Command;
use crate::pipeline::texgen::{GenFunc, TexGen};
use crate::state::enable::MAX_TEXTURE_UNITS;
use crate::state::texgen::TexGenMode;
use crate::state::{Cap, UnitCap};
use crate::transform;
use crate::types::*;
use glam::{Mat4, Vec3, Vec4};

/// The enable of each coordinate, s, t, r, q.
const GEN_CAPS: [UnitCap; 4] =
    [UnitCap::TextureGenS, UnitCap::TextureGenT, UnitCap::TextureGenR, UnitCap::TextureGenQ];

/// `GL_S` … `GL_Q` as an index, s = 0.
fn coord_index(call: &'static str, coord: GLenum) -> Result<usize, GlError> {
    match coord {
        gl::S => Ok(0),
        gl::T => Ok(1),
        gl::R => Ok(2),
        gl::Q => Ok(3),
        _ => Err(GlError::invalid_enum(call, "coord", coord)),
    }
}

/// A `GL_TEXTURE_GEN_MODE` value allowed for coordinate `index` (§2.12.4: the sphere
/// map for s and t only, the normal and reflection maps not for q).
fn mode_for(index: usize, mode: GLenum) -> Option<TexGenMode> {
    Some(match mode {
        gl::OBJECT_LINEAR => TexGenMode::ObjectLinear,
        gl::EYE_LINEAR => TexGenMode::EyeLinear,
        gl::SPHERE_MAP if index < 2 => TexGenMode::SphereMap,
        gl::NORMAL_MAP if index < 3 => TexGenMode::NormalMap,
        gl::REFLECTION_MAP if index < 3 => TexGenMode::ReflectionMap,
        _ => return None,
    })
}

fn mode_enum(mode: TexGenMode) -> GLenum {
    match mode {
        TexGenMode::ObjectLinear => gl::OBJECT_LINEAR,
        TexGenMode::EyeLinear => gl::EYE_LINEAR,
        TexGenMode::SphereMap => gl::SPHERE_MAP,
        TexGenMode::NormalMap => gl::NORMAL_MAP,
        TexGenMode::ReflectionMap => gl::REFLECTION_MAP,
    }
}

fn is_plane(pname: GLenum) -> bool {
    matches!(pname, gl::OBJECT_PLANE | gl::EYE_PLANE)
}

impl Gl {
    /// How many values `glTexGen*v` and `glGetTexGen*v` read or write for `pname`.
    pub fn tex_gen_len(pname: GLenum) -> usize {
        if is_plane(pname) { 4 } else { 1 }
    }

    pub fn tex_geni(&mut self, coord: GLenum, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::TexGeni(coord, pname, param));
        }
        self.tex_gen_scalar("glTexGeni", coord, pname, Values::Ints(&[param]))
    }

    pub fn tex_genf(&mut self, coord: GLenum, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::TexGenf(coord, pname, param));
        }
        self.tex_gen_scalar("glTexGenf", coord, pname, Values::Floats(&[param]))
    }

    pub fn tex_gend(&mut self, coord: GLenum, pname: GLenum, param: GLdouble) {
        if self.lists.recording {
            return self.compile(Command::TexGenf(coord, pname, param as GLfloat));
        }
        self.tex_gen_scalar("glTexGend", coord, pname, Values::Floats(&[param as GLfloat]))
    }

    /// `params` holds [`Gl::tex_gen_len`]`(pname)` values.
    pub fn tex_geniv(&mut self, coord: GLenum, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::TexGeniv(coord, pname, params.into()));
        }
        self.tex_gen("glTexGeniv", coord, pname, Values::Ints(params))
    }

    pub fn tex_genfv(&mut self, coord: GLenum, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::TexGenfv(coord, pname, params.into()));
        }
        self.tex_gen("glTexGenfv", coord, pname, Values::Floats(params))
    }

    pub fn tex_gendv(&mut self, coord: GLenum, pname: GLenum, params: &[GLdouble]) {
        let mut floats = [0.0; 4];
        let n = params.len().min(4);
        for (f, &d) in floats.iter_mut().zip(&params[..n]) {
            *f = d as GLfloat;
        }
        if self.lists.recording {
            return self.compile(Command::TexGenfv(coord, pname, floats[..n].into()));
        }
        self.tex_gen("glTexGendv", coord, pname, Values::Floats(&floats[..n]))
    }

    fn tex_gen_scalar(&mut self, call: &'static str, coord: GLenum, pname: GLenum, value: Values<'_>) {
        // The planes take four values: the vector forms only.
        if self.reject_scalar_form(call, pname, is_plane(pname)) {
            return;
        }
        self.tex_gen(call, coord, pname, value)
    }

    /// `glTexGen*` (§2.12.4) on the active unit: everything is checked before the state
    /// changes.
    fn tex_gen(&mut self, call: &'static str, coord: GLenum, pname: GLenum, values: Values<'_>) {
        if self.reject_in_begin_end(call) {
            return;
        }
        let r = (|| {
            let index = coord_index(call, coord)?;
            if !matches!(pname, gl::TEXTURE_GEN_MODE | gl::OBJECT_PLANE | gl::EYE_PLANE) {
                return Err(GlError::invalid_enum(call, "pname", pname));
            }
            if values.len() < Self::tex_gen_len(pname) {
                return Err(GlError::invalid_value(call, "too few values"));
            }
            let unit = self.state.active_texture;
            let plane = || Vec4::from_array(std::array::from_fn(|i| values.float(i)));
            match pname {
                gl::TEXTURE_GEN_MODE => {
                    let mode = mode_for(index, values.enumerant())
                        .ok_or_else(|| GlError::invalid_enum(call, "param", values.enumerant()))?;
                    self.state.textures.units[unit].texgen.coords[index].mode = mode;
                }
                gl::OBJECT_PLANE => {
                    self.state.textures.units[unit].texgen.coords[index].object_plane = plane()
                }
                _ => {
                    // Into eye space by the current modelview's inverse, p' = p · M⁻¹, as
                    // glClipPlane does (§2.12).
                    let inverse = self.state.matrices.modelview.top().inverse();
                    self.state.textures.units[unit].texgen.coords[index].eye_plane =
                        inverse.transpose() * plane();
                }
            }
            Ok(())
        })();
        self.record(r)
    }

    pub fn get_tex_geniv(&mut self, coord: GLenum, pname: GLenum, out: &mut [GLint]) {
        if let Some(v) = self.get_tex_gen("glGetTexGeniv", coord, pname) {
            v.write_integers(out)
        }
    }

    pub fn get_tex_genfv(&mut self, coord: GLenum, pname: GLenum, out: &mut [GLfloat]) {
        if let Some(v) = self.get_tex_gen("glGetTexGenfv", coord, pname) {
            v.write_floats(out)
        }
    }

    pub fn get_tex_gendv(&mut self, coord: GLenum, pname: GLenum, out: &mut [GLdouble]) {
        if let Some(v) = self.get_tex_gen("glGetTexGendv", coord, pname) {
            v.write_doubles(out)
        }
    }

    /// `glGetTexGen*` (§6.1.3) on the active unit: the mode, or a plane (the eye plane
    /// as transformed when it was specified); `None` after an error. Integer queries
    /// round the planes (§6.1.2).
    fn get_tex_gen(&mut self, call: &'static str, coord: GLenum, pname: GLenum) -> Option<StateValue> {
        if self.reject_in_begin_end(call) {
            return None;
        }
        let r = coord_index(call, coord).and_then(|index| {
            let c = &self.state.textures.units[self.state.active_texture].texgen.coords[index];
            let plane = |p: Vec4| StateValue::floats(&p.to_array().map(f64::from));
            match pname {
                gl::TEXTURE_GEN_MODE => Ok(StateValue::enumerant(mode_enum(c.mode))),
                gl::OBJECT_PLANE => Ok(plane(c.object_plane)),
                gl::EYE_PLANE => Ok(plane(c.eye_plane)),
                _ => Err(GlError::invalid_enum(call, "pname", pname)),
            }
        });
        self.record(r.map(Some))
    }

    /// The raster position's texture coordinates (§2.13): the current ones, generated
    /// and transformed as a vertex's at `object` (eye coordinates `eye`) would be, with
    /// the vertex stage's rules (`FixedFunctionVertex::generated_texcoord`).
    pub(super) fn raster_texcoords(&self, object: Vec4, eye: Vec4) -> [[f32; 4]; MAX_TEXTURE_UNITS] {
        let s = &self.state;
        let texgen = self.texgen();
        let normal = || {
            let modelview = *s.matrices.modelview.top();
            let n = transform::normal_matrix(modelview) * Vec3::from(s.current.normal);
            if s.enables.get(Cap::Normalize) {
                n * n.length_recip()
            } else if s.enables.get(Cap::RescaleNormal) {
                n * transform::rescale_normal_factor(modelview)
            } else {
                n
            }
        };
        std::array::from_fn(|u| {
            let matrix = *s.matrices.texture[u].top();
            let current = s.current.texcoords[u];
            match &texgen[u] {
                None => (matrix * Vec4::from(current)).into(),
                Some(generation) => {
                    let n = if generation.reads_normal() { normal() } else { Vec3::ZERO };
                    let coords = generation.apply(current, object, eye, n);
                    // An identity matrix is skipped, as for a vertex.
                    if matrix == Mat4::IDENTITY { coords.into() } else { (matrix * coords).into() }
                }
            }
        })
    }

    /// Each unit's generation for a draw: the enabled coordinates with their function
    /// and plane, decoded here so that the vertex stage only matches on it.
    pub(super) fn texgen(&self) -> [Option<TexGen>; MAX_TEXTURE_UNITS] {
        let s = &self.state;
        std::array::from_fn(|unit| {
            let texgen = &s.textures.units[unit].texgen;
            TexGen::new(std::array::from_fn(|i| {
                let c = &texgen.coords[i];
                s.enables.get_unit(unit, GEN_CAPS[i]).then_some(match c.mode {
                    TexGenMode::ObjectLinear => GenFunc::ObjectLinear(c.object_plane),
                    TexGenMode::EyeLinear => GenFunc::EyeLinear(c.eye_plane),
                    TexGenMode::SphereMap => GenFunc::SphereMap,
                    TexGenMode::NormalMap => GenFunc::NormalMap,
                    TexGenMode::ReflectionMap => GenFunc::ReflectionMap,
                })
            }))
        })
    }
}
