//! Matrix commands (GL 2.1 §2.11.2): the matrix mode, loading and multiplying matrices,
//! translate / rotate / scale, `glFrustum` and `glOrtho`, the matrix stacks; and user
//! clip planes (§2.12), which are stored in eye coordinates.

use super::Gl;
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::Command;
use crate::state::enable::MAX_CLIP_PLANES;
use crate::state::transform::{MatrixMode, MatrixStack};
use crate::transform;
use crate::types::*;
use glam::{DMat4, Mat4, Vec3, Vec4};

impl Gl {
    pub(crate) fn current_stack(&mut self) -> &mut MatrixStack {
        let m = &mut self.state.matrices;
        match self.state.transform.matrix_mode {
            MatrixMode::Modelview => &mut m.modelview,
            MatrixMode::Projection => &mut m.projection,
            MatrixMode::Texture => &mut m.texture[self.state.active_texture],
            MatrixMode::Color => &mut m.color,
        }
    }

    /// Replaces the current matrix with `f(current)` (after the Begin/End check).
    fn update_matrix(&mut self, call: &'static str, f: impl FnOnce(&Mat4) -> Mat4) {
        if self.reject_in_begin_end(call) {
            return;
        }
        let top = self.current_stack().top_mut();
        *top = f(top);
    }

    pub fn matrix_mode(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::MatrixMode(mode));
        }
        if self.reject_in_begin_end("glMatrixMode") {
            return;
        }
        // GL_COLOR needs the imaging subset, which minigl (like Mesa) does not offer.
        let mode = match mode {
            gl::MODELVIEW => MatrixMode::Modelview,
            gl::PROJECTION => MatrixMode::Projection,
            gl::TEXTURE => MatrixMode::Texture,
            other => return self.errors.record(GlError::invalid_enum("glMatrixMode", "mode", other)),
        };
        self.state.transform.matrix_mode = mode;
    }

    pub fn load_identity(&mut self) {
        if self.lists.recording {
            return self.compile(Command::LoadIdentity);
        }
        self.update_matrix("glLoadIdentity", |_| Mat4::IDENTITY);
    }

    /// `glLoadMatrixf`: `m` in column-major order.
    pub fn load_matrixf(&mut self, m: &[GLfloat; 16]) {
        if self.lists.recording {
            return self.compile(Command::LoadMatrixf(Box::new(*m)));
        }
        self.update_matrix("glLoadMatrixf", |_| Mat4::from_cols_array(m));
    }

    pub fn load_matrixd(&mut self, m: &[GLdouble; 16]) {
        if self.lists.recording {
            return self.compile(Command::LoadMatrixd(Box::new(*m)));
        }
        self.update_matrix("glLoadMatrixd", |_| DMat4::from_cols_array(m).as_mat4());
    }

    pub fn mult_matrixf(&mut self, m: &[GLfloat; 16]) {
        if self.lists.recording {
            return self.compile(Command::MultMatrixf(Box::new(*m)));
        }
        self.update_matrix("glMultMatrixf", |c| *c * Mat4::from_cols_array(m));
    }

    pub fn mult_matrixd(&mut self, m: &[GLdouble; 16]) {
        if self.lists.recording {
            return self.compile(Command::MultMatrixd(Box::new(*m)));
        }
        self.update_matrix("glMultMatrixd", |c| *c * DMat4::from_cols_array(m).as_mat4());
    }

    /// `glLoadTransposeMatrixf` (GL 1.3): `m` in row-major order.
    pub fn load_transpose_matrixf(&mut self, m: &[GLfloat; 16]) {
        if self.lists.recording {
            return self.compile(Command::LoadTransposeMatrixf(Box::new(*m)));
        }
        self.update_matrix("glLoadTransposeMatrixf", |_| Mat4::from_cols_array(m).transpose());
    }

    pub fn load_transpose_matrixd(&mut self, m: &[GLdouble; 16]) {
        if self.lists.recording {
            return self.compile(Command::LoadTransposeMatrixd(Box::new(*m)));
        }
        self.update_matrix("glLoadTransposeMatrixd", |_| DMat4::from_cols_array(m).transpose().as_mat4());
    }

    pub fn mult_transpose_matrixf(&mut self, m: &[GLfloat; 16]) {
        if self.lists.recording {
            return self.compile(Command::MultTransposeMatrixf(Box::new(*m)));
        }
        self.update_matrix("glMultTransposeMatrixf", |c| *c * Mat4::from_cols_array(m).transpose());
    }

    pub fn mult_transpose_matrixd(&mut self, m: &[GLdouble; 16]) {
        if self.lists.recording {
            return self.compile(Command::MultTransposeMatrixd(Box::new(*m)));
        }
        self.update_matrix("glMultTransposeMatrixd", |c| {
            *c * DMat4::from_cols_array(m).transpose().as_mat4()
        });
    }

    pub fn translatef(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Translatef([x, y, z]));
        }
        self.update_matrix("glTranslatef", |c| *c * transform::translation(Vec3::new(x, y, z)));
    }

    pub fn translated(&mut self, x: GLdouble, y: GLdouble, z: GLdouble) {
        if self.lists.recording {
            return self.compile(Command::Translated([x, y, z]));
        }
        self.translatef(x as f32, y as f32, z as f32)
    }

    pub fn scalef(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Scalef([x, y, z]));
        }
        self.update_matrix("glScalef", |c| *c * transform::scaling(Vec3::new(x, y, z)));
    }

    pub fn scaled(&mut self, x: GLdouble, y: GLdouble, z: GLdouble) {
        if self.lists.recording {
            return self.compile(Command::Scaled([x, y, z]));
        }
        self.scalef(x as f32, y as f32, z as f32)
    }

    /// `glRotatef`: `angle` degrees counter-clockwise about (x, y, z), normalised.
    pub fn rotatef(&mut self, angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::Rotatef([angle, x, y, z]));
        }
        self.update_matrix("glRotatef", |c| {
            *c * transform::rotation_about_axis_f32(angle, Vec3::new(x, y, z))
        });
    }

    pub fn rotated(&mut self, angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
        if self.lists.recording {
            return self.compile(Command::Rotated(Box::new([angle, x, y, z])));
        }
        self.rotatef(angle as f32, x as f32, y as f32, z as f32)
    }

    /// `glFrustum`. Mesa converts the planes to float before building the matrix; so do
    /// we (and planes that collapse in float are as invalid as equal ones).
    pub fn frustum(&mut self, l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
        if self.lists.recording {
            return self.compile(Command::Frustum(Box::new([l, r, b, t, n, f])));
        }
        let p = [l, r, b, t, n, f].map(|v| v as f32);
        let as_f64 = p.map(f64::from);
        // GL 2.1 §2.11.2: n ≤ 0, f ≤ 0, l = r, b = t or n = f is INVALID_VALUE.
        let valid = transform::frustum_args_valid(l, r, b, t, n, f)
            && transform::frustum_args_valid(
                as_f64[0], as_f64[1], as_f64[2], as_f64[3], as_f64[4], as_f64[5],
            );
        self.multiply_projection("glFrustum", valid, || {
            transform::frustum_f32(p[0], p[1], p[2], p[3], p[4], p[5])
        });
    }

    /// `glOrtho`, in float like `glFrustum`.
    pub fn ortho(&mut self, l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
        if self.lists.recording {
            return self.compile(Command::Ortho(Box::new([l, r, b, t, n, f])));
        }
        let p = [l, r, b, t, n, f].map(|v| v as f32);
        let as_f64 = p.map(f64::from);
        let valid = transform::ortho_args_valid(l, r, b, t, n, f)
            && transform::ortho_args_valid(as_f64[0], as_f64[1], as_f64[2], as_f64[3], as_f64[4], as_f64[5]);
        self.multiply_projection("glOrtho", valid, || {
            transform::ortho_f32(p[0], p[1], p[2], p[3], p[4], p[5])
        });
    }

    fn multiply_projection(&mut self, call: &'static str, valid: bool, matrix: impl FnOnce() -> Mat4) {
        if self.reject_in_begin_end(call) {
            return;
        }
        if !valid {
            return self
                .errors
                .record(GlError::invalid_value(call, "degenerate or non-positive clipping planes"));
        }
        let m = matrix();
        let top = self.current_stack().top_mut();
        *top *= m;
    }

    pub fn push_matrix(&mut self) {
        if self.lists.recording {
            return self.compile(Command::PushMatrix);
        }
        if self.reject_in_begin_end("glPushMatrix") {
            return;
        }
        if !self.current_stack().push() {
            self.errors.record(GlError::stack_overflow("glPushMatrix", "the current matrix stack is full"));
        }
    }

    pub fn pop_matrix(&mut self) {
        if self.lists.recording {
            return self.compile(Command::PopMatrix);
        }
        if self.reject_in_begin_end("glPopMatrix") {
            return;
        }
        if !self.current_stack().pop() {
            self.errors
                .record(GlError::stack_underflow("glPopMatrix", "the current matrix stack has one entry"));
        }
    }

    fn clip_plane_index(call: &'static str, plane: GLenum) -> Result<usize, GlError> {
        let index = plane.wrapping_sub(gl::CLIP_PLANE0) as usize;
        if index < MAX_CLIP_PLANES { Ok(index) } else { Err(GlError::invalid_enum(call, "plane", plane)) }
    }

    /// `glClipPlane`: the plane is carried into eye space by the inverse of the current
    /// modelview matrix, `p_eye = p_obj · M⁻¹` (GL 2.1 §2.12).
    pub fn clip_plane(&mut self, plane: GLenum, equation: &[GLdouble; 4]) {
        if self.lists.recording {
            return self.compile(Command::ClipPlane(plane, Box::new(*equation)));
        }
        if self.reject_in_begin_end("glClipPlane") {
            return;
        }
        let r = Self::clip_plane_index("glClipPlane", plane).map(|i| {
            let p = Vec4::new(equation[0] as f32, equation[1] as f32, equation[2] as f32, equation[3] as f32);
            let inverse = self.state.matrices.modelview.top().inverse();
            self.state.transform.clip_planes[i] = inverse.transpose() * p;
        });
        self.record(r)
    }

    pub fn get_clip_plane(&mut self, plane: GLenum, equation: &mut [GLdouble; 4]) {
        if self.reject_in_begin_end("glGetClipPlane") {
            return;
        }
        let r = Self::clip_plane_index("glGetClipPlane", plane).map(|i| {
            let p = self.state.transform.clip_planes[i];
            *equation = p.to_array().map(f64::from);
        });
        self.record(r)
    }
}
