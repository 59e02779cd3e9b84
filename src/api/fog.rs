//! Fog commands and queries (GL 2.1 §3.10): `glFog{f,i}[v]`, the `glGet` values of the
//! fog state, and the draw-time resolution of colour sum (§3.9) and fog into the
//! fragment stage's [`Fog`] (`Gl::coloring`).
//!
//! A parameter is decoded into [`FogParameter`] first; then its values are checked
//! (`GL_FOG_MODE` must be `LINEAR`, `EXP` or `EXP2`, `GL_FOG_COORD_SRC` `FOG_COORD` or
//! `FRAGMENT_DEPTH`: otherwise `GL_INVALID_ENUM`; a negative `GL_FOG_DENSITY` is
//! `GL_INVALID_VALUE`), and only then is the state written, so a failing call changes
//! nothing. `GL_FOG_COLOR` has four values and is accepted by the vector forms only (the
//! scalar forms answer `GL_INVALID_ENUM`, as the GL 2.1 reference page says; Mesa takes
//! it there as (v, 0, 0, 0)). Integer colours are signed normalized (table 2.9); the
//! other integer values convert to float as they are. The state is the `GL_FOG_BIT`
//! group of `state::fog`.

use super::Gl;
use super::StateValue;
use super::params::Values;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::pipeline::fragment::{Fog, FogEquation};
use crate::state::Cap;
use crate::state::fog::{FogCoordSource, FogMode};
use crate::state::lighting::ColorControl;
use crate::types::*;

/// A `glFog` parameter name, decoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum FogParameter {
    Mode,
    Density,
    Start,
    End,
    Index,
    Color,
    CoordSource,
}

impl TryFrom<GLenum> for FogParameter {
    type Error = GLenum;
    fn try_from(pname: GLenum) -> Result<Self, GLenum> {
        Ok(match pname {
            gl::FOG_MODE => FogParameter::Mode,
            gl::FOG_DENSITY => FogParameter::Density,
            gl::FOG_START => FogParameter::Start,
            gl::FOG_END => FogParameter::End,
            gl::FOG_INDEX => FogParameter::Index,
            gl::FOG_COLOR => FogParameter::Color,
            // GL_FOG_COORDINATE_SOURCE (GL 1.4) has the same value.
            gl::FOG_COORD_SRC => FogParameter::CoordSource,
            other => return Err(other),
        })
    }
}

impl FogParameter {
    fn len(self) -> usize {
        if self == FogParameter::Color { 4 } else { 1 }
    }
}

impl TryFrom<GLenum> for FogMode {
    type Error = GLenum;
    fn try_from(mode: GLenum) -> Result<Self, GLenum> {
        match mode {
            gl::LINEAR => Ok(FogMode::Linear),
            gl::EXP => Ok(FogMode::Exp),
            gl::EXP2 => Ok(FogMode::Exp2),
            other => Err(other),
        }
    }
}

impl FogMode {
    fn gl_enum(self) -> GLenum {
        match self {
            FogMode::Linear => gl::LINEAR,
            FogMode::Exp => gl::EXP,
            FogMode::Exp2 => gl::EXP2,
        }
    }
}

impl TryFrom<GLenum> for FogCoordSource {
    type Error = GLenum;
    fn try_from(source: GLenum) -> Result<Self, GLenum> {
        match source {
            gl::FOG_COORD => Ok(FogCoordSource::FogCoord),
            gl::FRAGMENT_DEPTH => Ok(FogCoordSource::FragmentDepth),
            other => Err(other),
        }
    }
}

impl FogCoordSource {
    fn gl_enum(self) -> GLenum {
        match self {
            FogCoordSource::FogCoord => gl::FOG_COORD,
            FogCoordSource::FragmentDepth => gl::FRAGMENT_DEPTH,
        }
    }
}

impl Gl {
    pub fn fogf(&mut self, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Fogf(pname, param));
        }
        self.fog_scalar("glFogf", pname, Values::Floats(&[param]))
    }

    pub fn fogi(&mut self, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::Fogi(pname, param));
        }
        self.fog_scalar("glFogi", pname, Values::Ints(&[param]))
    }

    /// `params` holds [`Gl::fog_parameter_len`]`(pname)` values (4 for `GL_FOG_COLOR`,
    /// else 1).
    pub fn fogfv(&mut self, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::Fogfv(pname, params.into()));
        }
        self.fog("glFogfv", pname, Values::Floats(params))
    }

    /// As [`Gl::fogfv`]; a colour's integers are signed normalized.
    pub fn fogiv(&mut self, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::Fogiv(pname, params.into()));
        }
        self.fog("glFogiv", pname, Values::Ints(params))
    }

    /// How many values `glFog*v` reads for `pname` (0 for an unknown name, which the
    /// command rejects before reading).
    pub fn fog_parameter_len(pname: GLenum) -> usize {
        FogParameter::try_from(pname).map_or(0, FogParameter::len)
    }

    fn fog_scalar(&mut self, call: &'static str, pname: GLenum, value: Values<'_>) {
        if !self.reject_scalar_form(call, pname, pname == gl::FOG_COLOR) {
            self.fog(call, pname, value)
        }
    }

    fn fog(&mut self, call: &'static str, pname: GLenum, values: Values<'_>) {
        if self.reject_in_begin_end(call) {
            return Default::default();
        }
        let r = self.try_fog(call, pname, values);
        self.record(r)
    }

    fn try_fog(&mut self, call: &'static str, pname: GLenum, values: Values<'_>) -> GlResult<()> {
        let param = FogParameter::try_from(pname).map_err(|p| GlError::invalid_enum(call, "pname", p))?;
        if values.len() < param.len() {
            return Err(GlError::invalid_value(
                call,
                format!("{} values for a parameter of {}", values.len(), param.len()),
            ));
        }
        let fog = &mut self.state.fog;
        match param {
            FogParameter::Mode => {
                fog.mode = FogMode::try_from(values.enumerant())
                    .map_err(|m| GlError::invalid_enum(call, "GL_FOG_MODE", m))?;
            }
            FogParameter::CoordSource => {
                fog.coord_source = FogCoordSource::try_from(values.enumerant())
                    .map_err(|m| GlError::invalid_enum(call, "GL_FOG_COORD_SRC", m))?;
            }
            FogParameter::Density => {
                let d = values.float(0);
                if d < 0.0 {
                    return Err(GlError::invalid_value(call, format!("GL_FOG_DENSITY {d} is negative")));
                }
                fog.density = d;
            }
            FogParameter::Start => fog.start = values.float(0),
            FogParameter::End => fog.end = values.float(0),
            FogParameter::Index => fog.index = values.float(0),
            // §3.10: each component clamped to [0, 1] when specified.
            FogParameter::Color => fog.color = std::array::from_fn(|i| values.color(i).clamp(0.0, 1.0)),
        }
        Ok(())
    }

    /// The value of `pname` if it names fog state (GL 2.1 table 6.12).
    pub(crate) fn query_fog(&self, pname: GLenum) -> Option<StateValue> {
        let fog = &self.state.fog;
        Some(match pname {
            gl::FOG_MODE => StateValue::enumerant(fog.mode.gl_enum()),
            gl::FOG_DENSITY => StateValue::floats(&[fog.density as f64]),
            gl::FOG_START => StateValue::floats(&[fog.start as f64]),
            gl::FOG_END => StateValue::floats(&[fog.end as f64]),
            gl::FOG_INDEX => StateValue::floats(&[fog.index as f64]),
            gl::FOG_COLOR => StateValue::normalized(&fog.color.map(f64::from)),
            gl::FOG_COORD_SRC => StateValue::enumerant(fog.coord_source.gl_enum()),
            _ => return None,
        })
    }

    /// Whether the colour sum applies (GL 2.1 §3.9): `GL_COLOR_SUM`, or always while
    /// lighting is enabled (there being no vertex shader yet). Lighting with
    /// `GL_SINGLE_COLOR` makes every secondary colour (0, 0, 0, 0) (§2.14.1), so there
    /// the sum adds nothing and is left out, which lets such draws take the fragment
    /// core's fast loops: primary + 0 clamps to what the primary converts to anyway.
    pub(crate) fn color_sum_applies(&self) -> bool {
        if self.state.enables.get(Cap::Lighting) {
            return self.state.lighting.model.color_control == ColorControl::SeparateSpecularColor;
        }
        self.state.enables.get(Cap::ColorSum)
    }

    /// Fog of a draw, `None` when `GL_FOG` is disabled (GL 2.1 §3.10).
    pub(crate) fn fog_stage(&self) -> Option<Fog> {
        let fog = &self.state.fog;
        self.state.enables.get(Cap::Fog).then(|| Fog {
            equation: match fog.mode {
                FogMode::Linear => FogEquation::linear(fog.start, fog.end),
                FogMode::Exp => FogEquation::Exp { density: fog.density },
                FogMode::Exp2 => FogEquation::Exp2 { density: fog.density },
            },
            color: [fog.color[0], fog.color[1], fog.color[2]],
        })
    }

    /// Whether the vertex stage writes |z_eye| as the fog distance (`GL_FRAGMENT_DEPTH`)
    /// rather than the fog coordinate.
    pub(crate) fn fog_from_depth(&self) -> bool {
        self.state.fog.coord_source == FogCoordSource::FragmentDepth
    }
}
