//! Lighting commands and queries (GL 2.1 §2.14.1–§2.14.3, §6.1.8): `glLight{f,i}[v]`,
//! `glGetLight{f,i}v`, `glMaterial{f,i}[v]`, `glGetMaterial{f,i}v`,
//! `glLightModel{f,i}[v]`, `glColorMaterial`; the `glGet` names of the light model and
//! colour material; and the draw-time resolution of that state into the pipeline's
//! [`Lighting`].
//!
//! Every parameter name is decoded first into a small enum that knows how many values it
//! takes and whether those are colours (integer colours map [−2³¹, 2³¹ − 1] linearly
//! onto [−1, 1], §2.1.2; other integers convert directly). Errors, each leaving the
//! state unchanged: a light other than `GL_LIGHT0 + i` (i < 8), an unknown name, a face
//! outside the command's set and a multi-valued name through a scalar form
//! (`glLightf(GL_POSITION)`: the scalar forms take the one-valued names only) are
//! `GL_INVALID_ENUM`; a spot exponent or shininess outside [0, 128], a spot cutoff
//! outside [0, 90] ∪ {180} and a negative attenuation are `GL_INVALID_VALUE`. Every
//! command but `glMaterial` is `GL_INVALID_OPERATION` between `glBegin` and `glEnd`.
//!
//! `glMaterial` may change the material from vertex to vertex (§2.6.3): inside
//! `glBegin`/`glEnd` it writes the current material and flags the batch, and the next
//! vertex appends a copy of the front and back materials to the batch's material table
//! and refers to it by index ([`Gl::batch_material`]). With `GL_COLOR_MATERIAL` enabled
//! the current colour is written into the tracked parameters whenever it changes, when
//! the capability is enabled and when `glColorMaterial` changes the tracking (§2.14.3);
//! at a vertex the tracked parameters come from the vertex colour.

use super::Gl;
use super::StateValue;
use super::params::Values;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::pipeline::lighting::Lighting;
use crate::state::Cap;
use crate::state::lighting::{
    BACK, ColorControl, ColorMaterialMode, FRONT, MAX_LIGHTS, Material, MaterialFace, Tracked,
};
use crate::types::*;
use glam::{Mat3, Vec3, Vec4};

/// A `glLight` parameter name (GL 2.1 table 2.10).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LightParam {
    Ambient,
    Diffuse,
    Specular,
    Position,
    SpotDirection,
    SpotExponent,
    SpotCutoff,
    ConstantAttenuation,
    LinearAttenuation,
    QuadraticAttenuation,
}

impl LightParam {
    fn decode(pname: GLenum) -> Option<Self> {
        use LightParam::*;
        Some(match pname {
            gl::AMBIENT => Ambient,
            gl::DIFFUSE => Diffuse,
            gl::SPECULAR => Specular,
            gl::POSITION => Position,
            gl::SPOT_DIRECTION => SpotDirection,
            gl::SPOT_EXPONENT => SpotExponent,
            gl::SPOT_CUTOFF => SpotCutoff,
            gl::CONSTANT_ATTENUATION => ConstantAttenuation,
            gl::LINEAR_ATTENUATION => LinearAttenuation,
            gl::QUADRATIC_ATTENUATION => QuadraticAttenuation,
            _ => return None,
        })
    }
    fn len(self) -> usize {
        use LightParam::*;
        match self {
            Ambient | Diffuse | Specular | Position => 4,
            SpotDirection => 3,
            _ => 1,
        }
    }
    fn is_color(self) -> bool {
        matches!(self, LightParam::Ambient | LightParam::Diffuse | LightParam::Specular)
    }
}

/// A `glMaterial` parameter name (GL 2.1 table 2.10).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum MaterialParam {
    Ambient,
    Diffuse,
    Specular,
    Emission,
    Shininess,
    AmbientAndDiffuse,
    ColorIndexes,
}

impl MaterialParam {
    fn decode(pname: GLenum) -> Option<Self> {
        use MaterialParam::*;
        Some(match pname {
            gl::AMBIENT => Ambient,
            gl::DIFFUSE => Diffuse,
            gl::SPECULAR => Specular,
            gl::EMISSION => Emission,
            gl::SHININESS => Shininess,
            gl::AMBIENT_AND_DIFFUSE => AmbientAndDiffuse,
            gl::COLOR_INDEXES => ColorIndexes,
            _ => return None,
        })
    }
    fn len(self) -> usize {
        match self {
            MaterialParam::Shininess => 1,
            MaterialParam::ColorIndexes => 3,
            _ => 4,
        }
    }
}

/// A `glLightModel` parameter name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ModelParam {
    Ambient,
    LocalViewer,
    TwoSide,
    ColorControl,
}

impl ModelParam {
    fn decode(pname: GLenum) -> Option<Self> {
        Some(match pname {
            gl::LIGHT_MODEL_AMBIENT => ModelParam::Ambient,
            gl::LIGHT_MODEL_LOCAL_VIEWER => ModelParam::LocalViewer,
            gl::LIGHT_MODEL_TWO_SIDE => ModelParam::TwoSide,
            gl::LIGHT_MODEL_COLOR_CONTROL => ModelParam::ColorControl,
            _ => return None,
        })
    }
    fn len(self) -> usize {
        if self == ModelParam::Ambient { 4 } else { 1 }
    }
}

fn decode_face(call: &'static str, face: GLenum, both: bool) -> GlResult<MaterialFace> {
    match face {
        gl::FRONT => Ok(MaterialFace::Front),
        gl::BACK => Ok(MaterialFace::Back),
        gl::FRONT_AND_BACK if both => Ok(MaterialFace::FrontAndBack),
        other => Err(GlError::invalid_enum(call, "face", other)),
    }
}

fn face_enum(face: MaterialFace) -> GLenum {
    match face {
        MaterialFace::Front => gl::FRONT,
        MaterialFace::Back => gl::BACK,
        MaterialFace::FrontAndBack => gl::FRONT_AND_BACK,
    }
}

fn mode_enum(mode: ColorMaterialMode) -> GLenum {
    match mode {
        ColorMaterialMode::Emission => gl::EMISSION,
        ColorMaterialMode::Ambient => gl::AMBIENT,
        ColorMaterialMode::Diffuse => gl::DIFFUSE,
        ColorMaterialMode::Specular => gl::SPECULAR,
        ColorMaterialMode::AmbientAndDiffuse => gl::AMBIENT_AND_DIFFUSE,
    }
}

fn light_index(call: &'static str, light: GLenum) -> GlResult<usize> {
    let index = light.wrapping_sub(gl::LIGHT0) as usize;
    if index < MAX_LIGHTS { Ok(index) } else { Err(GlError::invalid_enum(call, "light", light)) }
}

fn check_len(call: &'static str, values: &Values<'_>, len: usize) -> GlResult {
    if values.len() < len {
        return Err(GlError::invalid_value(call, format!("params holds {} values, not {len}", values.len())));
    }
    Ok(())
}

fn in_range(call: &'static str, what: &str, value: f32, max: f32) -> GlResult<f32> {
    if (0.0..=max).contains(&value) {
        Ok(value)
    } else {
        Err(GlError::invalid_value(call, format!("{what} {value} is outside [0, {max}]")))
    }
}

/// Up to four floats.
fn floats(values: &[f32]) -> StateValue {
    let mut v = [0.0; 4];
    for (o, &x) in v.iter_mut().zip(values) {
        *o = f64::from(x);
    }
    StateValue::floats(&v[..values.len()])
}

fn colors(values: &[f32; 4]) -> StateValue {
    StateValue::normalized(&values.map(f64::from))
}

impl Gl {
    // ---- glLight (GL 2.1 §2.14.2) -----------------------------------------------------

    pub fn lightf(&mut self, light: GLenum, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Lightf(light, pname, param));
        }
        self.light_scalar("glLightf", light, pname, Values::Floats(&[param]))
    }

    pub fn lighti(&mut self, light: GLenum, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::Lighti(light, pname, param));
        }
        self.light_scalar("glLighti", light, pname, Values::Ints(&[param]))
    }

    /// `params` holds [`Gl::light_len`]`(pname)` values.
    pub fn lightfv(&mut self, light: GLenum, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::Lightfv(light, pname, params.into()));
        }
        self.light("glLightfv", light, pname, Values::Floats(params))
    }

    /// As [`Gl::lightfv`]; colours convert from integers linearly (§2.1.2).
    pub fn lightiv(&mut self, light: GLenum, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::Lightiv(light, pname, params.into()));
        }
        self.light("glLightiv", light, pname, Values::Ints(params))
    }

    /// How many values `glLight*v` / `glGetLight*v` read or write for `pname` (0 for an
    /// unknown name, which the command rejects).
    pub fn light_len(pname: GLenum) -> usize {
        LightParam::decode(pname).map_or(0, LightParam::len)
    }

    fn light_scalar(&mut self, call: &'static str, light: GLenum, pname: GLenum, value: Values<'_>) {
        if !self.reject_scalar_form(call, pname, LightParam::decode(pname).is_some_and(|p| p.len() > 1)) {
            self.light(call, light, pname, value)
        }
    }

    fn light(&mut self, call: &'static str, light: GLenum, pname: GLenum, values: Values<'_>) {
        if self.reject_in_begin_end(call) {
            return;
        }
        let r = self.try_light(call, light, pname, values);
        self.record(r)
    }

    fn try_light(
        &mut self,
        call: &'static str,
        light: GLenum,
        pname: GLenum,
        values: Values<'_>,
    ) -> GlResult {
        use LightParam::*;
        let index = light_index(call, light)?;
        let param = LightParam::decode(pname).ok_or_else(|| GlError::invalid_enum(call, "pname", pname))?;
        check_len(call, &values, param.len())?;
        let v = |i| values.get(i, param.is_color());
        let modelview = *self.state.matrices.modelview.top();
        let l = &mut self.state.lighting.lights[index];
        match param {
            Ambient => l.ambient = values.color4(),
            Diffuse => l.diffuse = values.color4(),
            Specular => l.specular = values.color4(),
            // Eye coordinates: transformed by the modelview of the moment (§2.14.2).
            Position => l.position = modelview * Vec4::new(v(0), v(1), v(2), v(3)),
            // By the modelview's upper left 3×3.
            SpotDirection => l.spot_direction = Mat3::from_mat4(modelview) * Vec3::new(v(0), v(1), v(2)),
            SpotExponent => l.spot_exponent = in_range(call, "GL_SPOT_EXPONENT", v(0), 128.0)?,
            SpotCutoff => {
                let cutoff = v(0);
                if cutoff != 180.0 && !(0.0..=90.0).contains(&cutoff) {
                    return Err(GlError::invalid_value(
                        call,
                        format!("GL_SPOT_CUTOFF {cutoff} is not in [0, 90] or 180"),
                    ));
                }
                l.spot_cutoff = cutoff;
            }
            ConstantAttenuation | LinearAttenuation | QuadraticAttenuation => {
                let k = v(0);
                if k.is_nan() || k < 0.0 {
                    return Err(GlError::invalid_value(call, format!("attenuation {k} is negative")));
                }
                l.attenuation[param as usize - ConstantAttenuation as usize] = k;
            }
        }
        Ok(())
    }

    fn light_value(&self, call: &'static str, light: GLenum, pname: GLenum) -> GlResult<StateValue> {
        use LightParam::*;
        let index = light_index(call, light)?;
        let param = LightParam::decode(pname).ok_or_else(|| GlError::invalid_enum(call, "pname", pname))?;
        let l = &self.state.lighting.lights[index];
        Ok(match param {
            Ambient => colors(&l.ambient),
            Diffuse => colors(&l.diffuse),
            Specular => colors(&l.specular),
            Position => floats(&l.position.to_array()),
            SpotDirection => floats(&l.spot_direction.to_array()),
            SpotExponent => floats(&[l.spot_exponent]),
            SpotCutoff => floats(&[l.spot_cutoff]),
            ConstantAttenuation => floats(&l.attenuation[0..1]),
            LinearAttenuation => floats(&l.attenuation[1..2]),
            QuadraticAttenuation => floats(&l.attenuation[2..3]),
        })
    }

    fn get_light(&mut self, call: &'static str, light: GLenum, pname: GLenum) -> Option<StateValue> {
        if self.reject_in_begin_end(call) {
            return None;
        }
        let r = self.light_value(call, light, pname).map(Some);
        self.record(r)
    }

    /// `glGetLightfv` (§6.1.8): the position and spot direction in eye coordinates.
    pub fn get_lightfv(&mut self, light: GLenum, pname: GLenum, out: &mut [GLfloat]) {
        if let Some(v) = self.get_light("glGetLightfv", light, pname) {
            v.write_floats(out)
        }
    }

    /// `glGetLightiv`: colours scaled to the integer range, the rest rounded (§6.1.2).
    pub fn get_lightiv(&mut self, light: GLenum, pname: GLenum, out: &mut [GLint]) {
        if let Some(v) = self.get_light("glGetLightiv", light, pname) {
            v.write_integers(out)
        }
    }

    // ---- glMaterial (GL 2.1 §2.14.2) --------------------------------------------------

    pub fn materialf(&mut self, face: GLenum, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Materialf(face, pname, param));
        }
        self.material_scalar("glMaterialf", face, pname, Values::Floats(&[param]))
    }

    pub fn materiali(&mut self, face: GLenum, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::Materiali(face, pname, param));
        }
        self.material_scalar("glMateriali", face, pname, Values::Ints(&[param]))
    }

    /// `params` holds [`Gl::material_len`]`(pname)` values.
    pub fn materialfv(&mut self, face: GLenum, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::Materialfv(face, pname, params.into()));
        }
        self.material("glMaterialfv", face, pname, Values::Floats(params))
    }

    /// As [`Gl::materialfv`]; colours convert from integers linearly (§2.1.2).
    pub fn materialiv(&mut self, face: GLenum, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::Materialiv(face, pname, params.into()));
        }
        self.material("glMaterialiv", face, pname, Values::Ints(params))
    }

    /// How many values `glMaterial*v` / `glGetMaterial*v` read or write for `pname`.
    pub fn material_len(pname: GLenum) -> usize {
        MaterialParam::decode(pname).map_or(0, MaterialParam::len)
    }

    fn material_scalar(&mut self, call: &'static str, face: GLenum, pname: GLenum, value: Values<'_>) {
        if MaterialParam::decode(pname).is_some_and(|p| p.len() > 1) {
            return self.errors.record(GlError::invalid_enum(call, "pname", pname));
        }
        self.material(call, face, pname, value)
    }

    /// Legal between `glBegin` and `glEnd`: the vertices after it use the new material.
    fn material(&mut self, call: &'static str, face: GLenum, pname: GLenum, values: Values<'_>) {
        let r = self.try_material(call, face, pname, values);
        if r.is_ok() && self.in_begin_end() {
            self.material_changed = true;
        }
        self.record(r)
    }

    fn try_material(
        &mut self,
        call: &'static str,
        face: GLenum,
        pname: GLenum,
        values: Values<'_>,
    ) -> GlResult {
        use MaterialParam::*;
        let faces = decode_face(call, face, true)?;
        let param =
            MaterialParam::decode(pname).ok_or_else(|| GlError::invalid_enum(call, "pname", pname))?;
        check_len(call, &values, param.len())?;
        let shininess = match param {
            Shininess => in_range(call, "GL_SHININESS", values.get(0, false), 128.0)?,
            _ => 0.0,
        };
        let color = if param.len() == 4 { values.color4() } else { [0.0; 4] };
        for m in &mut self.state.lighting.materials[faces.indexes()] {
            match param {
                Ambient => m.ambient = color,
                Diffuse => m.diffuse = color,
                AmbientAndDiffuse => (m.ambient, m.diffuse) = (color, color),
                Specular => m.specular = color,
                Emission => m.emission = color,
                Shininess => m.shininess = shininess,
                ColorIndexes => m.color_indexes = std::array::from_fn(|i| values.get(i, false)),
            }
        }
        Ok(())
    }

    fn material_value(&self, call: &'static str, face: GLenum, pname: GLenum) -> GlResult<StateValue> {
        use MaterialParam::*;
        let face = decode_face(call, face, false)?;
        let m = &self.state.lighting.materials[if face == MaterialFace::Back { BACK } else { FRONT }];
        Ok(match MaterialParam::decode(pname) {
            Some(Ambient) => colors(&m.ambient),
            Some(Diffuse) => colors(&m.diffuse),
            Some(Specular) => colors(&m.specular),
            Some(Emission) => colors(&m.emission),
            Some(Shininess) => floats(&[m.shininess]),
            Some(ColorIndexes) => floats(&m.color_indexes),
            Some(AmbientAndDiffuse) | None => return Err(GlError::invalid_enum(call, "pname", pname)),
        })
    }

    fn get_material(&mut self, call: &'static str, face: GLenum, pname: GLenum) -> Option<StateValue> {
        if self.reject_in_begin_end(call) {
            return None;
        }
        let r = self.material_value(call, face, pname).map(Some);
        self.record(r)
    }

    /// `glGetMaterialfv` (§6.1.8): `face` is `GL_FRONT` or `GL_BACK`.
    pub fn get_materialfv(&mut self, face: GLenum, pname: GLenum, out: &mut [GLfloat]) {
        if let Some(v) = self.get_material("glGetMaterialfv", face, pname) {
            v.write_floats(out)
        }
    }

    pub fn get_materialiv(&mut self, face: GLenum, pname: GLenum, out: &mut [GLint]) {
        if let Some(v) = self.get_material("glGetMaterialiv", face, pname) {
            v.write_integers(out)
        }
    }

    // ---- glLightModel, glColorMaterial (GL 2.1 §2.14.2–§2.14.3) ----------------------

    pub fn light_modelf(&mut self, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::LightModelf(pname, param));
        }
        self.light_model_scalar("glLightModelf", pname, Values::Floats(&[param]))
    }

    pub fn light_modeli(&mut self, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::LightModeli(pname, param));
        }
        self.light_model_scalar("glLightModeli", pname, Values::Ints(&[param]))
    }

    /// `params` holds [`Gl::light_model_len`]`(pname)` values.
    pub fn light_modelfv(&mut self, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::LightModelfv(pname, params.into()));
        }
        self.light_model("glLightModelfv", pname, Values::Floats(params))
    }

    pub fn light_modeliv(&mut self, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::LightModeliv(pname, params.into()));
        }
        self.light_model("glLightModeliv", pname, Values::Ints(params))
    }

    /// How many values `glLightModel*v` reads for `pname`.
    pub fn light_model_len(pname: GLenum) -> usize {
        ModelParam::decode(pname).map_or(0, ModelParam::len)
    }

    fn light_model_scalar(&mut self, call: &'static str, pname: GLenum, value: Values<'_>) {
        if !self.reject_scalar_form(call, pname, pname == gl::LIGHT_MODEL_AMBIENT) {
            self.light_model(call, pname, value)
        }
    }

    fn light_model(&mut self, call: &'static str, pname: GLenum, values: Values<'_>) {
        if self.reject_in_begin_end(call) {
            return;
        }
        let r = (|| {
            let param =
                ModelParam::decode(pname).ok_or_else(|| GlError::invalid_enum(call, "pname", pname))?;
            check_len(call, &values, param.len())?;
            let model = &mut self.state.lighting.model;
            match param {
                ModelParam::Ambient => model.ambient = values.color4(),
                ModelParam::LocalViewer => model.local_viewer = values.get(0, false) != 0.0,
                ModelParam::TwoSide => model.two_side = values.get(0, false) != 0.0,
                ModelParam::ColorControl => {
                    model.color_control = match values.enumerant() {
                        gl::SINGLE_COLOR => ColorControl::SingleColor,
                        gl::SEPARATE_SPECULAR_COLOR => ColorControl::SeparateSpecularColor,
                        other => return Err(GlError::invalid_enum(call, "param", other)),
                    }
                }
            }
            Ok(())
        })();
        self.record(r)
    }

    /// GL 2.1 §2.14.3: which face's which parameters track the current colour. With
    /// `GL_COLOR_MATERIAL` enabled they take it at once.
    pub fn color_material(&mut self, face: GLenum, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::ColorMaterial(face, mode));
        }
        if self.reject_in_begin_end("glColorMaterial") {
            return;
        }
        let r = (|| {
            let face = decode_face("glColorMaterial", face, true)?;
            let mode = match mode {
                gl::EMISSION => ColorMaterialMode::Emission,
                gl::AMBIENT => ColorMaterialMode::Ambient,
                gl::DIFFUSE => ColorMaterialMode::Diffuse,
                gl::SPECULAR => ColorMaterialMode::Specular,
                gl::AMBIENT_AND_DIFFUSE => ColorMaterialMode::AmbientAndDiffuse,
                other => return Err(GlError::invalid_enum("glColorMaterial", "mode", other)),
            };
            let l = &mut self.state.lighting;
            (l.color_material_face, l.color_material_mode) = (face, mode);
            self.track_current_color();
            Ok(())
        })();
        self.record(r)
    }

    /// Writes the current colour into the tracked material parameters when
    /// `GL_COLOR_MATERIAL` is enabled (§2.14.3): after `glColor`, `glColorMaterial` and
    /// enabling the capability.
    pub(crate) fn track_current_color(&mut self) {
        if self.state.enables.get(Cap::ColorMaterial) {
            let color = self.state.current.color;
            self.state.lighting.track_color(color);
        }
    }

    /// The material index of the next vertex of the open batch: the last entry of the
    /// batch's material table, appended first when `glMaterial` changed the material
    /// (or for the batch's first vertex).
    pub(crate) fn batch_material(&mut self) -> u32 {
        if self.material_changed || self.immediate_materials.is_empty() {
            self.immediate_materials.push(self.state.lighting.materials);
            self.material_changed = false;
        }
        (self.immediate_materials.len() - 1) as u32
    }

    /// The `glGet` names of the light model and colour material (GL 2.1 table 6.11).
    pub(crate) fn query_lighting(&self, pname: GLenum) -> Option<StateValue> {
        let l = &self.state.lighting;
        Some(match pname {
            gl::LIGHT_MODEL_AMBIENT => colors(&l.model.ambient),
            gl::LIGHT_MODEL_LOCAL_VIEWER => StateValue::boolean(l.model.local_viewer),
            gl::LIGHT_MODEL_TWO_SIDE => StateValue::boolean(l.model.two_side),
            gl::LIGHT_MODEL_COLOR_CONTROL => StateValue::enumerant(match l.model.color_control {
                ColorControl::SingleColor => gl::SINGLE_COLOR,
                ColorControl::SeparateSpecularColor => gl::SEPARATE_SPECULAR_COLOR,
            }),
            gl::COLOR_MATERIAL_FACE => StateValue::enumerant(face_enum(l.color_material_face)),
            gl::COLOR_MATERIAL_PARAMETER => StateValue::enumerant(mode_enum(l.color_material_mode)),
            _ => return None,
        })
    }

    /// The lighting of this draw, or `None` with `GL_LIGHTING` disabled: the enabled
    /// lights, the light model, the colour tracking and the batch's materials (the
    /// current ones when the batch recorded none).
    pub(crate) fn lighting(&self) -> Option<Lighting> {
        let current: [[Material; 2]; 1] = [self.state.lighting.materials];
        let materials =
            if self.immediate_materials.is_empty() { &current[..] } else { &self.immediate_materials[..] };
        self.lighting_with(materials)
    }

    /// The lighting of the current state with these materials (`[front, back]` each),
    /// or `None` with `GL_LIGHTING` disabled; the reflection model is the hint's.
    pub(crate) fn lighting_with(&self, materials: &[[Material; 2]]) -> Option<Lighting> {
        let s = &self.state;
        if !s.enables.get(Cap::Lighting) {
            return None;
        }
        let enabled = |i: usize| s.enables.get(Cap::ALL[Cap::Light0 as usize + i]);
        let lights = (0..MAX_LIGHTS).filter(|&i| enabled(i)).map(|i| s.lighting.lights[i]);
        let mut tracking = [Tracked::default(); 2];
        if s.enables.get(Cap::ColorMaterial) {
            for t in &mut tracking[s.lighting.color_material_face.indexes()] {
                *t = s.lighting.color_material_mode.tracked();
            }
        }
        let mut lighting = Lighting::new(lights, &s.lighting.model, tracking, materials);
        lighting.reflection = s.hints.reflection_model;
        Some(lighting)
    }
}
