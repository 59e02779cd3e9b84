//! Line and point state (GL 2.1 §3.3–3.4): `glLineWidth`, `glLineStipple` (§3.4.2),
//! `glPointSize` and `glPointParameter{f,i}[v]` (§3.3, GL 1.4 / 2.0); their queries; and
//! the per-draw resolution of that state into the rasterizers' [`LineStyle`] and
//! [`PointStyle`] and the vertex stage's [`PointAttenuation`].
//!
//! Errors: a width or size ≤ 0 (or NaN) is `GL_INVALID_VALUE`, as are a negative
//! `GL_POINT_SIZE_MIN`, `GL_POINT_SIZE_MAX` or `GL_POINT_FADE_THRESHOLD_SIZE`; an
//! unknown parameter name, `GL_POINT_DISTANCE_ATTENUATION` through the scalar forms
//! (it has three values), and a `GL_POINT_SPRITE_COORD_ORIGIN` other than
//! `GL_LOWER_LEFT` / `GL_UPPER_LEFT` are `GL_INVALID_ENUM` (the GL 2.1 reference
//! pages; Mesa reports the last as `GL_INVALID_VALUE`). `glLineStipple` clamps its
//! factor to [1, 256] and has no errors of its own. Everything is
//! `GL_INVALID_OPERATION` between `glBegin` and `glEnd`.
//!
//! Smooth points and lines (`GL_POINT_SMOOTH`, `GL_LINE_SMOOTH`) and `GL_POLYGON_SMOOTH`
//! are enables like any other; minigl draws those primitives aliased (the documented
//! fallback), so the smooth width and size ranges equal the aliased ones.

use super::Gl;
use super::StateValue;
use super::params::Values;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::list::Command;
use crate::pipeline::raster::line::{LineStyle, Stipple};
use crate::pipeline::raster::point::{self, PointSprite, PointStyle};
use crate::pipeline::vertex::PointAttenuation;
use crate::state::Cap;
use crate::state::line_point::{
    LINE_WIDTH_GRANULARITY, LINE_WIDTH_RANGE, MAX_STIPPLE_REPEAT, POINT_SIZE_GRANULARITY, POINT_SIZE_RANGE,
    SpriteCoordOrigin,
};
use crate::types::*;
use glam::Mat4;

/// A `glPointParameter` name, decoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PointParameter {
    SizeMin,
    SizeMax,
    FadeThresholdSize,
    DistanceAttenuation,
    SpriteCoordOrigin,
}

impl TryFrom<GLenum> for PointParameter {
    type Error = GLenum;
    fn try_from(pname: GLenum) -> Result<Self, GLenum> {
        Ok(match pname {
            gl::POINT_SIZE_MIN => PointParameter::SizeMin,
            gl::POINT_SIZE_MAX => PointParameter::SizeMax,
            gl::POINT_FADE_THRESHOLD_SIZE => PointParameter::FadeThresholdSize,
            gl::POINT_DISTANCE_ATTENUATION => PointParameter::DistanceAttenuation,
            gl::POINT_SPRITE_COORD_ORIGIN => PointParameter::SpriteCoordOrigin,
            other => return Err(other),
        })
    }
}

impl PointParameter {
    fn len(self) -> usize {
        if self == PointParameter::DistanceAttenuation { 3 } else { 1 }
    }
}

impl TryFrom<GLenum> for SpriteCoordOrigin {
    type Error = GLenum;
    fn try_from(origin: GLenum) -> Result<Self, GLenum> {
        match origin {
            gl::LOWER_LEFT => Ok(SpriteCoordOrigin::LowerLeft),
            gl::UPPER_LEFT => Ok(SpriteCoordOrigin::UpperLeft),
            other => Err(other),
        }
    }
}

fn origin_enum(origin: SpriteCoordOrigin) -> GLenum {
    match origin {
        SpriteCoordOrigin::LowerLeft => gl::LOWER_LEFT,
        SpriteCoordOrigin::UpperLeft => gl::UPPER_LEFT,
    }
}

impl Gl {
    /// GL 2.1 §3.4.2: the width of lines.
    pub fn line_width(&mut self, width: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::LineWidth(width));
        }
        if self.reject_in_begin_end("glLineWidth") {
            return Default::default();
        }
        if width.is_nan() || width <= 0.0 {
            return self
                .errors
                .record(GlError::invalid_value("glLineWidth", format!("width {width} is not positive")));
        }
        self.state.line.width = width;
    }

    /// GL 2.1 §3.4.2: the stipple pattern (bit 0 first) and its repeat factor.
    pub fn line_stipple(&mut self, factor: GLint, pattern: GLushort) {
        if self.lists.recording {
            return self.compile(Command::LineStipple(factor, pattern));
        }
        if self.reject_in_begin_end("glLineStipple") {
            return Default::default();
        }
        self.state.line.stipple_repeat = factor.clamp(1, MAX_STIPPLE_REPEAT);
        self.state.line.stipple_pattern = pattern;
    }

    /// GL 2.1 §3.3: the size of points.
    pub fn point_size(&mut self, size: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::PointSize(size));
        }
        if self.reject_in_begin_end("glPointSize") {
            return Default::default();
        }
        if size.is_nan() || size <= 0.0 {
            return self
                .errors
                .record(GlError::invalid_value("glPointSize", format!("size {size} is not positive")));
        }
        self.state.point.size = size;
    }

    pub fn point_parameterf(&mut self, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::PointParameterf(pname, param));
        }
        self.point_parameter_scalar("glPointParameterf", pname, Values::Floats(&[param]))
    }

    pub fn point_parameteri(&mut self, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::PointParameteri(pname, param));
        }
        self.point_parameter_scalar("glPointParameteri", pname, Values::Ints(&[param]))
    }

    /// `params` holds [`Gl::point_parameter_len`]`(pname)` values (3 for
    /// `GL_POINT_DISTANCE_ATTENUATION`, else 1).
    pub fn point_parameterfv(&mut self, pname: GLenum, params: &[GLfloat]) {
        if self.lists.recording {
            return self.compile(Command::PointParameterfv(pname, params.into()));
        }
        self.point_parameter("glPointParameterfv", pname, Values::Floats(params))
    }

    /// As [`Gl::point_parameterfv`], integers converted to float (the origin read as an
    /// enum).
    pub fn point_parameteriv(&mut self, pname: GLenum, params: &[GLint]) {
        if self.lists.recording {
            return self.compile(Command::PointParameteriv(pname, params.into()));
        }
        self.point_parameter("glPointParameteriv", pname, Values::Ints(params))
    }

    /// How many values `glPointParameter*v` reads for `pname` (0 for an unknown name,
    /// which the command rejects before reading).
    pub fn point_parameter_len(pname: GLenum) -> usize {
        PointParameter::try_from(pname).map_or(0, PointParameter::len)
    }

    fn point_parameter_scalar(&mut self, call: &'static str, pname: GLenum, value: Values<'_>) {
        if !self.reject_scalar_form(call, pname, pname == gl::POINT_DISTANCE_ATTENUATION) {
            self.point_parameter(call, pname, value)
        }
    }

    fn point_parameter(&mut self, call: &'static str, pname: GLenum, values: Values<'_>) {
        if self.reject_in_begin_end(call) {
            return Default::default();
        }
        let r = self.try_point_parameter(call, pname, values);
        self.record(r)
    }

    fn try_point_parameter(&mut self, call: &'static str, pname: GLenum, values: Values<'_>) -> GlResult<()> {
        let param = PointParameter::try_from(pname).map_err(|p| GlError::invalid_enum(call, "pname", p))?;
        if values.len() < param.len() {
            return Err(GlError::invalid_value(
                call,
                format!("{} values for a parameter of {}", values.len(), param.len()),
            ));
        }
        let non_negative = |what: &str| {
            let v = values.float(0);
            if v >= 0.0 {
                Ok(v)
            } else {
                Err(GlError::invalid_value(call, format!("{what} {v} is negative")))
            }
        };
        let p = &mut self.state.point;
        match param {
            PointParameter::SizeMin => p.size_min = non_negative("GL_POINT_SIZE_MIN")?,
            PointParameter::SizeMax => p.size_max = non_negative("GL_POINT_SIZE_MAX")?,
            PointParameter::FadeThresholdSize => {
                p.fade_threshold = non_negative("GL_POINT_FADE_THRESHOLD_SIZE")?
            }
            PointParameter::DistanceAttenuation => {
                p.distance_attenuation = [values.float(0), values.float(1), values.float(2)];
            }
            PointParameter::SpriteCoordOrigin => {
                p.sprite_coord_origin = SpriteCoordOrigin::try_from(values.enumerant())
                    .map_err(|v| GlError::invalid_enum(call, "param", v))?;
            }
        }
        Ok(())
    }

    /// The value of `pname` if it names state of this area.
    pub(crate) fn query_line_point(&self, pname: GLenum) -> Option<StateValue> {
        let (line, point) = (&self.state.line, &self.state.point);
        let range = |r: [f32; 2]| StateValue::floats(&r.map(f64::from));
        Some(match pname {
            gl::LINE_WIDTH => StateValue::floats(&[line.width as f64]),
            // GL_LINE_WIDTH_RANGE is GL_SMOOTH_LINE_WIDTH_RANGE.
            gl::SMOOTH_LINE_WIDTH_RANGE | gl::ALIASED_LINE_WIDTH_RANGE => range(LINE_WIDTH_RANGE),
            gl::SMOOTH_LINE_WIDTH_GRANULARITY => StateValue::floats(&[LINE_WIDTH_GRANULARITY as f64]),
            gl::LINE_STIPPLE_PATTERN => StateValue::integer(line.stipple_pattern as i64),
            gl::LINE_STIPPLE_REPEAT => StateValue::integer(line.stipple_repeat as i64),
            gl::POINT_SIZE => StateValue::floats(&[point.size as f64]),
            // GL_POINT_SIZE_RANGE is GL_SMOOTH_POINT_SIZE_RANGE.
            gl::SMOOTH_POINT_SIZE_RANGE | gl::ALIASED_POINT_SIZE_RANGE => range(POINT_SIZE_RANGE),
            gl::SMOOTH_POINT_SIZE_GRANULARITY => StateValue::floats(&[POINT_SIZE_GRANULARITY as f64]),
            gl::POINT_SIZE_MIN => StateValue::floats(&[point.size_min as f64]),
            gl::POINT_SIZE_MAX => StateValue::floats(&[point.size_max as f64]),
            gl::POINT_FADE_THRESHOLD_SIZE => StateValue::floats(&[point.fade_threshold as f64]),
            gl::POINT_DISTANCE_ATTENUATION => StateValue::floats(&point.distance_attenuation.map(f64::from)),
            gl::POINT_SPRITE_COORD_ORIGIN => StateValue::enumerant(origin_enum(point.sprite_coord_origin)),
            _ => return None,
        })
    }

    /// How this draw rasterizes lines: the width rounded to the nearest integer (a half
    /// to even, as llvmpipe rounds it) within `GL_ALIASED_LINE_WIDTH_RANGE`, and the
    /// stipple when `GL_LINE_STIPPLE` is enabled.
    pub(crate) fn line_style(&self) -> LineStyle {
        let line = &self.state.line;
        let [lo, hi] = LINE_WIDTH_RANGE;
        let width = line.width.round_ties_even().clamp(lo, hi) as u32;
        let stipple = self
            .state
            .enables
            .get(Cap::LineStipple)
            .then_some(Stipple { pattern: line.stipple_pattern, factor: line.stipple_repeat as u32 });
        LineStyle { width, stipple }
    }

    /// How this draw sizes points: one width from `glPointSize` clamped to
    /// [`GL_POINT_SIZE_MIN`, `GL_POINT_SIZE_MAX`], or per vertex when the sizes are
    /// attenuated by distance. (With the minimum above the maximum, which GL leaves
    /// open, a size below the minimum becomes the minimum, as in Mesa.)
    pub(crate) fn point_style(&self) -> PointStyle {
        let p = &self.state.point;
        if p.attenuated() {
            PointStyle::PerVertex
        } else {
            let size = if p.size < p.size_min { p.size_min } else { p.size.min(p.size_max) };
            PointStyle::Width(point::width_of(size))
        }
    }

    /// Point sprite coordinate replacement (GL 2.1 §3.3.1): with `GL_POINT_SPRITE`
    /// enabled, the units whose `GL_COORD_REPLACE` is set.
    pub(crate) fn point_sprite(&self) -> Option<PointSprite> {
        if !self.state.enables.get(Cap::PointSprite) {
            return None;
        }
        let units = self.state.textures.units.iter().enumerate();
        let units = units.filter(|(_, u)| u.env.coord_replace).fold(0u8, |bits, (i, _)| bits | 1 << i);
        let upper_left = self.state.point.sprite_coord_origin == SpriteCoordOrigin::UpperLeft;
        (units != 0).then_some(PointSprite { units, upper_left })
    }

    /// The vertex stage's point size derivation, when sizes are attenuated.
    pub(crate) fn point_attenuation(&self, modelview: Mat4) -> Option<PointAttenuation> {
        let p = &self.state.point;
        p.attenuated().then_some(PointAttenuation {
            modelview,
            size: p.size,
            coefficients: p.distance_attenuation,
            min: p.size_min,
            max: p.size_max,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Context;

    #[test]
    fn styles_resolve_widths_stipple_and_sizes() {
        let ctx = Context::builder(8, 8).build().unwrap();
        ctx.with(|gl| {
            assert_eq!(gl.line_style(), LineStyle { width: 1, stipple: None });
            gl.line_width(2.5);
            assert_eq!(gl.line_style().width, 2);
            gl.line_width(3.5);
            assert_eq!(gl.line_style().width, 4);
            gl.line_width(0.2);
            assert_eq!(gl.line_style().width, 1);
            gl.line_width(1000.0);
            assert_eq!(gl.line_style().width, 255);
            gl.line_stipple(0, 0xF0F0);
            assert_eq!(gl.line_style().stipple, None);
            gl.enable(gl::LINE_STIPPLE);
            assert_eq!(gl.line_style().stipple, Some(Stipple { pattern: 0xF0F0, factor: 1 }));
            gl.point_size(5.4);
            assert_eq!(gl.point_style(), PointStyle::Width(5));
            gl.point_parameterf(gl::POINT_SIZE_MAX, 3.0);
            assert_eq!(gl.point_style(), PointStyle::Width(3));
            assert!(gl.point_attenuation(Mat4::IDENTITY).is_none());
            gl.point_parameterfv(gl::POINT_DISTANCE_ATTENUATION, &[0.0, 1.0, 0.0]);
            assert_eq!(gl.point_style(), PointStyle::PerVertex);
            let att = gl.point_attenuation(Mat4::IDENTITY).unwrap();
            assert_eq!((att.size, att.coefficients, att.max), (5.4, [0.0, 1.0, 0.0], 3.0));
        })
        .unwrap();
    }
}
