//! The fixed-function lighting equation (GL 2.1 §2.14.1), per vertex, as plain Rust.
//!
//! [`Lighting`] is the lighting state of one draw, resolved once by the API layer: the
//! enabled lights only, each reduced to what the equation reads per vertex (its
//! position or unit direction, whether it is attenuated, its spot cone as a cosine, the
//! constant half vector of a directional light under an infinite viewer), and one
//! [`Surface`] per material the batch uses (`glMaterial` may change the material between
//! vertices; each vertex carries the index of its surface). A surface holds, per face,
//! the products the equation would otherwise multiply at every vertex: e_cm + a_cm·a_cs
//! and, per light, a_cm·a_cli, d_cm·d_cli, s_cm·s_cli. Parameters that track the vertex
//! colour (`GL_COLOR_MATERIAL`, §2.14.3) are the exception: their products are formed
//! at the vertex from the colour. Nothing here allocates per vertex or decodes an enum.
//!
//! [`Lighting::shade`] is the pure equation (eye position, eye normal, face, vertex
//! colour → primary and secondary colour), for the vertex stage and for the per-fragment
//! caller of Phong shading (`phong.rs`) alike. Its specular term is GL's Blinn-Phong
//! (n · ĥ)^s, or — minigl's `MGL_REFLECTION_MODEL_HINT`, lecture notes §5.2 — Phong's
//! (r · v)^s with r the light direction mirrored about the normal.

use crate::state::ReflectionModel;
use crate::state::lighting::{ColorControl, Light, LightModel, MAX_LIGHTS, Material, Tracked};
use glam::{Vec3, Vec4};

/// A spotlight's cone (GL 2.1 §2.14.1): `spot = (−VP · ŝ)^exponent` inside, 0 outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot {
    /// ŝ_dli, the unit spot direction in eye coordinates.
    pub direction: Vec3,
    pub exponent: f32,
    /// cos(c_rli): a vertex is inside when −VP · ŝ ≥ this.
    pub cos_cutoff: f32,
}

/// Where a light is, as the equation uses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightSource {
    /// w = 0: VP_pli is the unit vector `direction` at every vertex and there is no
    /// attenuation. `half` is ĥ = (VP + (0, 0, 1)) normalized, the half vector under an
    /// infinite viewer.
    Directional { direction: Vec3, half: Vec3 },
    /// w ≠ 0: the light at `position` (x/w, y/w, z/w); `attenuation` = (k0, k1, k2)
    /// when not (1, 0, 0).
    Positional { position: Vec3, attenuation: Option<[f32; 3]> },
}

/// One enabled light, resolved for a draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightTerms {
    pub source: LightSource,
    /// `None` when the cutoff is 180°.
    pub spot: Option<Spot>,
    /// a_cli, d_cli, s_cli (RGB; lighting alpha comes from the material alone).
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl LightTerms {
    pub fn new(light: &Light) -> Self {
        use LightSource::*;
        let p = light.position;
        let source = if p.w == 0.0 {
            let direction = p.truncate().normalize_or_zero();
            Directional { direction, half: (direction + Vec3::Z).normalize_or_zero() }
        } else {
            let attenuation = (light.attenuation != [1.0, 0.0, 0.0]).then_some(light.attenuation);
            Positional { position: p.truncate() / p.w, attenuation }
        };
        let spot = (light.spot_cutoff != 180.0).then(|| Spot {
            direction: light.spot_direction.normalize_or_zero(),
            exponent: light.spot_exponent,
            cos_cutoff: light.spot_cutoff.to_radians().cos(),
        });
        LightTerms {
            source,
            spot,
            ambient: rgb(light.ambient),
            diffuse: rgb(light.diffuse),
            specular: rgb(light.specular),
        }
    }
}

/// The products of one material with one light.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Products {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

/// One face of a material, resolved against the draw's lights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceTerms {
    /// The material as specified (the tracked parameters are replaced at the vertex).
    pub material: Material,
    /// Which parameters come from the vertex colour (all false when this face does not
    /// track it).
    pub tracked: Tracked,
    /// e_cm + a_cm · a_cs.
    pub scene: Vec3,
    /// Per enabled light, in the order of [`Lighting::lights`].
    pub products: [Products; MAX_LIGHTS],
}

/// A front and a back face.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surface {
    pub front: FaceTerms,
    pub back: FaceTerms,
}

/// The lit colours of one face at one vertex, clamped to [0, 1] (§2.14.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LitColor {
    pub primary: [f32; 4],
    pub secondary: [f32; 4],
}

/// The lighting of one draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting {
    lights: [LightTerms; MAX_LIGHTS],
    light_count: usize,
    /// a_cs.
    scene_ambient: Vec3,
    /// v_bs.
    pub local_viewer: bool,
    /// t_bs: back colours are computed too.
    pub two_sided: bool,
    /// The specular term goes to the secondary colour.
    pub separate_specular: bool,
    /// The specular term's model: GL's Blinn-Phong, or Phong's (minigl's
    /// `MGL_REFLECTION_MODEL_HINT`).
    pub reflection: ReflectionModel,
    /// `[front, back]`: the parameters that track the vertex colour.
    tracking: [Tracked; 2],
    surfaces: Vec<Surface>,
}

fn rgb(c: [f32; 4]) -> Vec3 {
    Vec3::new(c[0], c[1], c[2])
}

fn clamp_rgba(c: Vec3, alpha: f32) -> [f32; 4] {
    let c = c.clamp(Vec3::ZERO, Vec3::ONE);
    [c.x, c.y, c.z, alpha.clamp(0.0, 1.0)]
}

impl Lighting {
    /// The lighting of a draw with the enabled `lights` (in order), the light model, the
    /// colour tracking of each face (`[front, back]`, default = none) and the batch's
    /// materials (`[front, back]` each, at least one: vertex material index 0 is the
    /// first).
    pub fn new(
        lights: impl IntoIterator<Item = Light>,
        model: &LightModel,
        tracking: [Tracked; 2],
        materials: &[[Material; 2]],
    ) -> Self {
        let mut terms = [LightTerms::new(&Light::initial(1)); MAX_LIGHTS];
        let mut light_count = 0;
        for (slot, light) in terms.iter_mut().zip(lights) {
            *slot = LightTerms::new(&light);
            light_count += 1;
        }
        let mut lighting = Lighting {
            lights: terms,
            light_count,
            scene_ambient: rgb(model.ambient),
            local_viewer: model.local_viewer,
            two_sided: model.two_side,
            separate_specular: model.color_control == ColorControl::SeparateSpecularColor,
            reflection: ReflectionModel::BlinnPhong,
            tracking,
            surfaces: Vec::with_capacity(materials.len().max(1)),
        };
        for m in materials {
            let surface = Surface {
                front: lighting.face_terms(&m[0], tracking[0]),
                back: lighting.face_terms(&m[1], tracking[1]),
            };
            lighting.surfaces.push(surface);
        }
        if lighting.surfaces.is_empty() {
            let m = Material::default();
            let surface = Surface {
                front: lighting.face_terms(&m, tracking[0]),
                back: lighting.face_terms(&m, tracking[1]),
            };
            lighting.surfaces.push(surface);
        }
        lighting
    }

    /// The enabled lights, in order.
    pub fn lights(&self) -> &[LightTerms] {
        &self.lights[..self.light_count]
    }

    /// The face terms of `material` (products precomputed for the untracked parameters).
    pub fn face_terms(&self, material: &Material, tracked: Tracked) -> FaceTerms {
        let mut products = [Products::default(); MAX_LIGHTS];
        for (p, l) in products.iter_mut().zip(self.lights()) {
            *p = Products {
                ambient: rgb(material.ambient) * l.ambient,
                diffuse: rgb(material.diffuse) * l.diffuse,
                specular: rgb(material.specular) * l.specular,
            };
        }
        let scene = rgb(material.emission) + rgb(material.ambient) * self.scene_ambient;
        FaceTerms { material: *material, tracked, scene, products }
    }

    /// The surface of material index `index` (the first for an index past the table).
    pub fn surface(&self, index: u32) -> &Surface {
        self.surfaces.get(index as usize).unwrap_or(&self.surfaces[0])
    }

    /// Whether [`shade`](Self::shade) reads the eye position: for a local viewer or a
    /// positional light. Otherwise any position gives the same colours.
    pub fn reads_eye_position(&self) -> bool {
        self.local_viewer || self.lights().iter().any(|l| matches!(l.source, LightSource::Positional { .. }))
    }

    /// The tracking of `[front, back]`.
    pub fn tracking(&self) -> [Tracked; 2] {
        self.tracking
    }

    /// GL 2.1 §2.14.1: the colour of `face` at the vertex at `eye_position` with normal
    /// `eye_normal` (both eye coordinates; the normal as the normal transform left it,
    /// reversed by the caller for a back face), `color` the vertex colour the tracked
    /// parameters take.
    ///
    /// c = e_cm + a_cm·a_cs + Σ att_i · spot_i · (a_cm·a_cli + (n ⊙ VP_pli) d_cm·d_cli
    ///     + f_i (n ⊙ ĥ_i)^s_rm s_cm·s_cli), with x ⊙ y = max(x · y, 0) and f_i = 1 when
    /// n ⊙ VP_pli ≠ 0; with [`ReflectionModel::Phong`], (r_i ⊙ VP_e)^s_rm replaces
    /// (n ⊙ ĥ_i)^s_rm, r_i = 2 (n · VP_pli) n − VP_pli. With separate specular colour
    /// the specular sum is the secondary colour, otherwise it is added into the primary
    /// and the secondary is 0. The alpha is d_cm's; everything is clamped to [0, 1].
    ///
    /// Inline, so that a caller's loop over vertices (the vertex stage's batch) hoists
    /// what does not change from vertex to vertex: the tracking, the viewer, the lights.
    #[inline]
    pub fn shade(&self, eye_position: Vec4, eye_normal: Vec3, face: &FaceTerms, color: [f32; 4]) -> LitColor {
        let t = face.tracked;
        let m = &face.material;
        let c = rgb(color);
        let pick = |tracked: bool, value: [f32; 4]| if tracked { c } else { rgb(value) };
        let any_tracked = t.emission || t.ambient || t.diffuse || t.specular;
        let scene = if t.emission || t.ambient {
            pick(t.emission, m.emission) + pick(t.ambient, m.ambient) * self.scene_ambient
        } else {
            face.scene
        };
        let alpha = if t.diffuse { color[3] } else { m.diffuse[3] };
        let v = if eye_position.w != 0.0 {
            eye_position.truncate() / eye_position.w
        } else {
            eye_position.truncate()
        };
        // VP_e, the unit vector from the vertex to the eye at (0, 0, 0), for a local viewer.
        let to_eye = if self.local_viewer { (-v).normalize_or_zero() } else { Vec3::Z };
        let n = eye_normal;
        let mut lit = Vec3::ZERO;
        let mut specular = Vec3::ZERO;
        for (light, products) in self.lights().iter().zip(&face.products) {
            let (vp, attenuation, infinite_half) = match light.source {
                LightSource::Directional { direction, half } => (direction, 1.0, Some(half)),
                LightSource::Positional { position, attenuation } => {
                    let d = position - v;
                    let distance = d.length();
                    let vp = if distance > 0.0 { d / distance } else { Vec3::ZERO };
                    let att = attenuation
                        .map_or(1.0, |[k0, k1, k2]| 1.0 / (k0 + k1 * distance + k2 * distance * distance));
                    (vp, att, None)
                }
            };
            let spot = match &light.spot {
                None => 1.0,
                Some(s) => {
                    let cos = (-vp).dot(s.direction);
                    if cos < s.cos_cutoff { 0.0 } else { cos.max(0.0).powf(s.exponent) }
                }
            };
            let factor = attenuation * spot;
            if factor == 0.0 {
                continue;
            }
            let p = if any_tracked {
                Products {
                    ambient: pick(t.ambient, m.ambient) * light.ambient,
                    diffuse: pick(t.diffuse, m.diffuse) * light.diffuse,
                    specular: pick(t.specular, m.specular) * light.specular,
                }
            } else {
                *products
            };
            let n_dot_vp = n.dot(vp).max(0.0);
            let mut term = p.ambient + n_dot_vp * p.diffuse;
            if n_dot_vp > 0.0 {
                let cos = match self.reflection {
                    // ĥ = VP_pli + (0, 0, 1), or + VP_e for a local viewer, normalized.
                    ReflectionModel::BlinnPhong => n.dot(match infinite_half {
                        Some(h) if !self.local_viewer => h,
                        _ => (vp + to_eye).normalize_or_zero(),
                    }),
                    // Phong's model (lecture notes §5.2): r = 2 (n · VP) n − VP, the
                    // light direction mirrored about the normal, against the eye vector.
                    ReflectionModel::Phong => (2.0 * n.dot(vp) * n - vp).dot(to_eye),
                };
                let s = cos.max(0.0).powf(m.shininess) * p.specular;
                if self.separate_specular {
                    specular += factor * s;
                } else {
                    term += s;
                }
            }
            lit += factor * term;
        }
        LitColor { primary: clamp_rgba(scene + lit, alpha), secondary: clamp_rgba(specular, 0.0) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NONE: [Tracked; 2] =
        [Tracked { emission: false, ambient: false, diffuse: false, specular: false }; 2];

    fn material() -> Material {
        Material {
            ambient: [0.1, 0.2, 0.3, 1.0],
            diffuse: [0.5, 0.6, 0.7, 0.25],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }

    fn light() -> Light {
        Light { ambient: [0.2, 0.2, 0.2, 1.0], ..Light::initial(0) }
    }

    fn lighting(lights: &[Light], model: LightModel, m: Material) -> Lighting {
        Lighting::new(lights.iter().copied(), &model, NONE, &[[m, m]])
    }

    fn shade(l: &Lighting, position: Vec3, normal: Vec3) -> LitColor {
        l.shade(position.extend(1.0), normal, &l.surface(0).front, [1.0; 4])
    }

    fn assert_close(actual: [f32; 4], expected: [f32; 4]) {
        for (a, e) in actual.iter().zip(expected) {
            assert!((a - e).abs() < 1e-5, "{actual:?} vs {expected:?}");
        }
    }

    #[test]
    fn directional_light_on_a_plane_is_ambient_plus_diffuse_times_cosine() {
        // Light along (0, 0.6, 0.8); the normal +z: n · l = 0.8.
        let sun = Light { position: Vec4::new(0.0, 3.0, 4.0, 0.0), ..light() };
        let l = lighting(&[sun], LightModel::default(), material());
        let c = shade(&l, Vec3::new(5.0, -2.0, -7.0), Vec3::Z);
        // a_cm·a_cs + a_cm·a_cl + 0.8 · d_cm·d_cl; alpha from the diffuse material.
        let expected =
            [0.1 * 0.2 + 0.1 * 0.2 + 0.8 * 0.5, 0.2 * 0.4 + 0.8 * 0.6, 0.3 * 0.4 + 0.8 * 0.7, 0.25];
        assert_close(c.primary, expected);
        assert_close(c.secondary, [0.0; 4]);
        // Facing away: ambient terms only, no specular (f_i = 0).
        let away = shade(&l, Vec3::ZERO, -Vec3::Z);
        assert_close(away.primary, [0.04, 0.08, 0.12, 0.25]);
    }

    #[test]
    fn positional_light_attenuates_with_distance() {
        let bulb = Light {
            position: Vec4::new(0.0, 0.0, 4.0, 2.0), // (0, 0, 2)
            attenuation: [1.0, 0.5, 0.25],
            ambient: [0.0, 0.0, 0.0, 1.0],
            ..light()
        };
        let m = Material { ambient: [0.0, 0.0, 0.0, 1.0], diffuse: [1.0; 4], ..material() };
        let model = LightModel { ambient: [0.0, 0.0, 0.0, 1.0], ..LightModel::default() };
        let l = lighting(&[bulb], model, m);
        // d = 2 straight above: 1 / (1 + 1 + 1) · (n · VP = 1).
        let c = shade(&l, Vec3::ZERO, Vec3::Z);
        assert_close(c.primary, [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 1.0]);
        // Directional lights are never attenuated.
        let sun = Light { position: Vec4::new(0.0, 0.0, 1.0, 0.0), ..bulb };
        let c = shade(&lighting(&[sun], model, m), Vec3::ZERO, Vec3::Z);
        assert_close(c.primary, [1.0; 4]);
    }

    #[test]
    fn spotlight_cuts_off_outside_its_cone() {
        let spot = Light {
            position: Vec4::new(0.0, 0.0, 1.0, 1.0),
            spot_direction: Vec3::new(0.0, 0.0, -2.0),
            spot_cutoff: 30.0,
            spot_exponent: 2.0,
            ambient: [0.0, 0.0, 0.0, 1.0],
            ..light()
        };
        let m = Material { ambient: [0.0, 0.0, 0.0, 1.0], diffuse: [1.0; 4], ..material() };
        let model = LightModel { ambient: [0.0; 4], ..LightModel::default() };
        let l = lighting(&[spot], model, m);
        // Straight below: spot = 1, n · VP = 1.
        assert_close(shade(&l, Vec3::ZERO, Vec3::Z).primary, [1.0, 1.0, 1.0, 1.0]);
        // 20° off the axis: spot = cos²20°, n · VP = cos 20°.
        let x = 20f32.to_radians().tan();
        let cos = 20f32.to_radians().cos();
        let k = cos * cos * cos;
        assert_close(shade(&l, Vec3::new(x, 0.0, 0.0), Vec3::Z).primary, [k, k, k, 1.0]);
        // 40° off: outside the 30° cone.
        let x = 40f32.to_radians().tan();
        assert_close(shade(&l, Vec3::new(x, 0.0, 0.0), Vec3::Z).primary, [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn specular_uses_the_half_vector() {
        let m = Material {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [0.0, 0.0, 0.0, 1.0],
            specular: [1.0; 4],
            shininess: 10.0,
            ..material()
        };
        let model = LightModel { ambient: [0.0; 4], ..LightModel::default() };
        // Light at 60° from the normal in the xz plane; infinite viewer: ĥ halfway to +z.
        let dir = Vec3::new(60f32.to_radians().sin(), 0.0, 60f32.to_radians().cos());
        let sun = Light { position: dir.extend(0.0), ..light() };
        let l = lighting(&[sun], model, m);
        let c = shade(&l, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
        let k = 30f32.to_radians().cos().powf(10.0);
        assert_close(c.primary, [k, k, k, 1.0]);
        // A local viewer straight above the vertex sees the same half vector (VP_e = z);
        // one off to the side does not.
        let local = lighting(&[sun], LightModel { local_viewer: true, ..model }, m);
        assert_close(shade(&local, Vec3::new(0.0, 0.0, -5.0), Vec3::Z).primary, [k, k, k, 1.0]);
        let side = shade(&local, Vec3::new(-5.0, 0.0, -5.0), Vec3::Z).primary;
        // VP_e = (1, 0, 1)/√2 at 45°, VP at 60°: ĥ at 52.5° from n.
        let k2 = 52.5f32.to_radians().cos().powf(10.0);
        assert_close(side, [k2, k2, k2, 1.0]);
        // Separate specular: the term moves to the secondary colour.
        let separate = LightModel { color_control: ColorControl::SeparateSpecularColor, ..model };
        let c = shade(&lighting(&[sun], separate, m), Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
        assert_close(c.primary, [0.0, 0.0, 0.0, 1.0]);
        assert_close(c.secondary, [k, k, k, 0.0]);
        // The Phong reflection model: r = VP mirrored about n lies at 60° on the other
        // side, so (r · z)^s = cos 60°^s for the infinite viewer — twice the angle of
        // the half vector's 30°.
        let mut phong = lighting(&[sun], model, m);
        phong.reflection = ReflectionModel::Phong;
        let k3 = 60f32.to_radians().cos().powf(10.0);
        assert_close(shade(&phong, Vec3::new(0.0, 0.0, -5.0), Vec3::Z).primary, [k3, k3, k3, 1.0]);
        // A local viewer where r points, at 60° the other way, sees the full highlight.
        phong.local_viewer = true;
        let along_r = Vec3::new(5.0 * 60f32.to_radians().tan(), 0.0, -5.0);
        assert_close(shade(&phong, along_r, Vec3::Z).primary, [1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn colours_clamp_to_unit_range_and_lights_add() {
        let bright = Light { diffuse: [3.0, 0.5, -2.0, 1.0], ambient: [0.0, 0.0, 0.0, 1.0], ..light() };
        let m = Material { ambient: [0.0, 0.0, 0.0, 1.0], diffuse: [1.0; 4], ..material() };
        let l = lighting(&[bright, bright], LightModel::default(), m);
        assert_close(shade(&l, Vec3::ZERO, Vec3::Z).primary, [1.0, 1.0, 0.0, 1.0]);
    }

    #[test]
    fn tracked_parameters_come_from_the_vertex_colour() {
        let model = LightModel { ambient: [0.0; 4], ..LightModel::default() };
        let tracking = [Tracked { diffuse: true, ..Tracked::default() }, Tracked::default()];
        let l = Lighting::new([light()], &model, tracking, &[[material(); 2]]);
        let s = l.surface(0);
        let color = [0.5, 0.25, 1.0, 0.5];
        let front = l.shade(Vec4::W, Vec3::Z, &s.front, color).primary;
        assert_close(front, [0.02 + 0.5, 0.04 + 0.25, 1.0, 0.5]);
        // The back face does not track: its own diffuse material, reversed normal.
        let back = l.shade(Vec4::W, Vec3::Z, &s.back, color).primary;
        assert_close(back, [0.02 + 0.5, 0.04 + 0.6, 0.06 + 0.7, 0.25]);
    }
}
