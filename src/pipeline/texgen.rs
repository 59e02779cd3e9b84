//! Texture coordinate generation (GL 2.1 §2.12.4), part of the vertex stage: a unit's
//! [`TexGen`] says, for each of s, t, r, q, whether the coordinate comes from the
//! vertex's attribute (`None`) or from a [`GenFunc`] with its plane, decoded at the draw
//! from the `GL_TEXTURE_GEN_*` enables and the unit's `glTexGen` state. The generated
//! coordinates replace the attribute's before the texture matrix (§2.11.2).
//!
//! Where the spec leaves room, minigl does what Mesa's fixed-function vertex program
//! does, so that the two agree: u, the direction to the vertex, is the eye position's
//! (x, y, z) scaled by 1/√(x² + y² + z²), not divided by w first (a w < 0 turns it
//! around); unit vectors and 1/m are reciprocal square roots, so a zero-length eye
//! position, a zero normal under `GL_NORMALIZE` or m = 0 give NaN, not some value.

use glam::{Vec3, Vec4};

/// How one coordinate is generated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GenFunc {
    /// The plane dotted with the object position.
    ObjectLinear(Vec4),
    /// The (transformed) plane dotted with the eye position.
    EyeLinear(Vec4),
    /// s and t from the reflection vector, for a sphere map.
    SphereMap,
    /// The reflection vector's component.
    ReflectionMap,
    /// The eye normal's component.
    NormalMap,
}

/// One unit's generation, with what it reads worked out once per draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TexGen {
    coords: [Option<GenFunc>; 4],
    reads_eye: bool,
    reads_normal: bool,
    reads_reflection: bool,
}

impl TexGen {
    /// The generation of `coords` (s, t, r, q); `None` when no coordinate is generated.
    pub fn new(coords: [Option<GenFunc>; 4]) -> Option<TexGen> {
        let any = |f: fn(&GenFunc) -> bool| coords.iter().flatten().any(f);
        coords.iter().any(Option::is_some).then(|| TexGen {
            coords,
            reads_eye: any(|f| !matches!(f, GenFunc::ObjectLinear(_) | GenFunc::NormalMap)),
            reads_normal: any(|f| !matches!(f, GenFunc::ObjectLinear(_) | GenFunc::EyeLinear(_))),
            reads_reflection: any(|f| matches!(f, GenFunc::SphereMap | GenFunc::ReflectionMap)),
        })
    }

    pub fn coords(&self) -> &[Option<GenFunc>; 4] {
        &self.coords
    }

    /// Whether a coordinate reads the eye position (the caller may pass anything else).
    pub fn reads_eye(&self) -> bool {
        self.reads_eye
    }

    /// Whether a coordinate reads the eye normal (the caller may pass anything else).
    pub fn reads_normal(&self) -> bool {
        self.reads_normal
    }

    /// The texture coordinates of a vertex whose attribute is `texcoord`, at `object`
    /// (object coordinates) and `eye` (eye coordinates) with eye normal `normal`.
    #[inline]
    pub fn apply(&self, texcoord: [f32; 4], object: Vec4, eye: Vec4, normal: Vec3) -> Vec4 {
        let r = if self.reads_reflection { reflection(eye, normal) } else { Vec3::ZERO };
        let mut out = Vec4::from_array(texcoord);
        for (i, f) in self.coords.iter().enumerate() {
            let Some(f) = f else { continue };
            out[i] = match f {
                GenFunc::ObjectLinear(p) => p.dot(object),
                GenFunc::EyeLinear(p) => p.dot(eye),
                // s = r_x/m + 1/2, t = r_y/m + 1/2, m = 2√(r_x² + r_y² + (r_z + 1)²).
                GenFunc::SphereMap => {
                    let inv_m = 0.5 * inverse_sqrt(Vec3::new(r.x, r.y, r.z + 1.0).length_squared());
                    r[i] * inv_m + 0.5
                }
                GenFunc::ReflectionMap => r[i],
                GenFunc::NormalMap => normal[i],
            };
        }
        out
    }
}

/// 1/√x, infinite at 0 (Mesa's RSQ).
#[inline]
fn inverse_sqrt(x: f32) -> f32 {
    1.0 / x.sqrt()
}

/// r = u − 2 n_f (n_f · u), u the unit vector from the eye to the vertex (§2.12.4).
#[inline]
fn reflection(eye: Vec4, normal: Vec3) -> Vec3 {
    let e = eye.truncate();
    let u = e * inverse_sqrt(e.length_squared());
    let twice = 2.0 * normal.dot(u);
    u - twice * normal
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_generated_coordinates_change() {
        let generation =
            TexGen::new([None, Some(GenFunc::ObjectLinear(Vec4::new(1.0, 2.0, 0.0, 0.5))), None, None])
                .unwrap();
        let out =
            generation.apply([0.25, 9.0, 0.5, 1.0], Vec4::new(1.0, 1.0, 7.0, 2.0), Vec4::ZERO, Vec3::ZERO);
        assert_eq!(out, Vec4::new(0.25, 4.0, 0.5, 1.0));
        assert!(TexGen::new([None; 4]).is_none());
    }

    #[test]
    fn a_sphere_map_faces_the_viewer_at_its_centre() {
        // Looking down −z at a surface facing the eye: r = (0, 0, 1), m = 4, s = t = 1/2.
        let generation =
            TexGen::new([Some(GenFunc::SphereMap), Some(GenFunc::SphereMap), None, None]).unwrap();
        let out = generation.apply([0.0; 4], Vec4::W, Vec4::new(0.0, 0.0, -3.0, 1.0), Vec3::Z);
        assert_eq!(out, Vec4::new(0.5, 0.5, 0.0, 0.0));
        // A zero-length eye vector has no direction: NaN, as in Mesa.
        assert!(generation.apply([0.0; 4], Vec4::W, Vec4::W, Vec3::Z).x.is_nan());
    }
}
