//! Texture coordinate generation state of one texture unit (GL 2.1 §2.12.4; §6.2, the
//! "Texture Environment and Generation" table): for each of the coordinates s, t, r and q, the
//! `GL_TEXTURE_GEN_MODE`, the object plane and the eye plane. The enables
//! (`GL_TEXTURE_GEN_S` …) live with the other per-unit enables (`enable::UnitCap`).
//!
//! The eye plane is stored as `glTexGen` leaves it: the plane given, multiplied by the
//! inverse of the modelview matrix current at the call (p' = p · M⁻¹), so that a draw
//! dots it with eye coordinates directly; the query returns it so transformed. A
//! [`TexGenUnit`] is part of a unit's `GL_TEXTURE_BIT` state (`texture::TextureUnit`).

use glam::Vec4;

/// `GL_TEXTURE_GEN_MODE`, decoded (§2.12.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TexGenMode {
    ObjectLinear,
    EyeLinear,
    /// s and t only.
    SphereMap,
    /// s, t and r only.
    NormalMap,
    /// s, t and r only.
    ReflectionMap,
}

/// One coordinate's generation function and planes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoordGen {
    pub mode: TexGenMode,
    pub object_plane: Vec4,
    /// In eye coordinates (transformed when specified).
    pub eye_plane: Vec4,
}

/// The generation state of one unit, indexed s, t, r, q.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TexGenUnit {
    pub coords: [CoordGen; 4],
}

impl Default for TexGenUnit {
    /// The initial values (§6.2): `EYE_LINEAR`; both planes (1, 0, 0, 0) for s,
    /// (0, 1, 0, 0) for t, zero for r and q.
    fn default() -> Self {
        let planes = [Vec4::X, Vec4::Y, Vec4::ZERO, Vec4::ZERO];
        TexGenUnit {
            coords: planes.map(|p| CoordGen { mode: TexGenMode::EyeLinear, object_plane: p, eye_plane: p }),
        }
    }
}
