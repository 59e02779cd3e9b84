//! The fragment stage and the framebuffer write (GL 2.1 §3.9–§4.1): a fragment's
//! interpolated primary colour goes through the colour sum (§3.9) and fog (§3.10),
//! becomes 8-bit fixed point (clamp, then round to nearest, §2.14.9), goes through the
//! per-fragment operations of `fragment_ops` (alpha, stencil and depth tests, blending
//! or logic op) and is written to each draw buffer through the colour write mask
//! (§4.2.2).
//!
//! The fixed-function fragment colour works on the varyings of `vertex::slot`: primary
//! colour, secondary colour and the fog distance c. Colour sum adds the secondary RGB to
//! the primary and clamps to [0, 1], alpha from the primary. Fog blends the result with
//! the fog colour by `f`, a function of c fixed per draw ([`FogEquation`]), clamped to
//! [0, 1]; alpha is left alone. `f` is evaluated **per fragment** from the interpolated
//! (perspective-correct) c, whatever `GL_FOG_HINT` says: that is what Mesa's llvmpipe
//! does (its fixed-function fragment program computes the factor from the interpolated
//! fog coordinate; gallium ignores the hint), and per-vertex evaluation is only an
//! allowance of the spec, not a requirement. With `GL_FRAGMENT_DEPTH`, c is |z_eye| of
//! each vertex, interpolated (the approximation §3.10 permits, Mesa's too).
//!
//! Both stages are decided once per draw into [`FragmentState`]: `color_sum` a bool,
//! `fog` an `Option` whose `None` costs one branch per fragment and no libm call.
//!
//! Before both, texturing (§3.8.13–§3.8.15): each enabled unit with a complete texture
//! samples its texture (`sampler`) at the fragment's coordinates and combines the
//! value with the colour so far through its environment (`texenv`). A quad's lanes
//! sample with one λ, from the differences of its coordinates across the quad (as
//! llvmpipe does); fragments shaded one at a time (lines, points) take the derivatives
//! their primitive gives them ([`TexDerivatives`]).
//!
//! Scissor and pixel ownership are already honoured by the rasterizers' bounds.

use super::fragment_ops::FragmentOps;
use super::framebuffer::{ColorRows, RenderTarget, Rgba8};
use super::phong::PhongShading;
use super::raster::{Fragment, Quad};
use super::texenv::Texturing;
use super::vertex::{Varyings, slot};
use super::viewport::WindowVertex;
use crate::state::enable::MAX_TEXTURE_UNITS;
use std::sync::Arc;

/// Per-draw fragment state, resolved once.
#[derive(Debug, Clone, PartialEq)]
pub struct FragmentState {
    /// Bits of each pixel (seen as a u32) that the colour mask protects.
    pub keep_mask: u32,
    pub front: bool,
    pub back: bool,
    /// The per-fragment operations (GL 2.1 §4.1).
    pub ops: FragmentOps,
    /// Whether the secondary colour is added to the primary (GL 2.1 §3.9).
    pub color_sum: bool,
    /// Fog (GL 2.1 §3.10), `None` when disabled.
    pub fog: Option<Fog>,
    /// Phong shading (`MGL_PHONG` with lighting on): the colours are lit here, per
    /// fragment, before the colour sum (`phong.rs`).
    pub phong: Option<Arc<PhongShading>>,
    /// The enabled texture units (GL 2.1 §3.8.15), `None` when none is.
    pub texturing: Option<Arc<Texturing>>,
}

/// The fog factor f as a function of the fog distance c, decided per draw (GL 2.1
/// §3.10, equations 3.24–3.26); f is clamped to [0, 1] after it is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FogEquation {
    /// f = (e − c)·scale with scale = 1 / (e − s). The spec leaves e = s undefined;
    /// the API then passes scale = −1 (Mesa's constant, f = c − e).
    Linear { scale: f32, end: f32 },
    /// f = exp(−d·c).
    Exp { density: f32 },
    /// f = exp(−(d·c)²).
    Exp2 { density: f32 },
}

impl FogEquation {
    /// The equation of `GL_LINEAR` fog from s and e.
    pub fn linear(start: f32, end: f32) -> Self {
        let scale = if end != start { 1.0 / (end - start) } else { -1.0 };
        FogEquation::Linear { scale, end }
    }

    /// f(c), clamped to [0, 1].
    #[inline]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match *self {
            FogEquation::Linear { scale, end } => (end - c) * scale,
            FogEquation::Exp { density } => (-density * c).exp(),
            FogEquation::Exp2 { density } => {
                let dc = density * c;
                (-dc * dc).exp()
            }
        };
        // A NaN (d = 0 at c = ∞) becomes 0, not a NaN colour.
        if f > 0.0 { f.min(1.0) } else { 0.0 }
    }
}

/// Fog of one draw: the equation and the fog colour's RGB (its alpha is never used in
/// RGBA mode, §3.10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fog {
    pub equation: FogEquation,
    pub color: [f32; 3],
}

impl Fog {
    /// C′ = f·C + (1 − f)·C_f on R, G, B (GL 2.1 §3.10 equation 3.27); alpha unchanged.
    #[inline]
    pub fn blend(&self, color: &mut [f32; 4], f: f32) {
        for (c, fog) in color.iter_mut().zip(self.color) {
            *c = f * *c + (1.0 - f) * fog;
        }
    }

    /// A fragment whose colour is already 8-bit fixed point (pixel rectangles: their
    /// fog factor is the raster position's, worked out once per command).
    pub fn blend_rgba8(&self, color: Rgba8, f: f32) -> Rgba8 {
        let mut c = color.map(|v| v as f32 / 255.0);
        self.blend(&mut c, f);
        c.map(to_unorm8)
    }
}

impl FragmentState {
    /// The state of a draw with every per-fragment operation off.
    pub fn new(color_mask: [bool; 4], front: bool, back: bool) -> Self {
        FragmentState {
            keep_mask: u32::from_ne_bytes(color_mask.map(|w| if w { 0 } else { 0xFF })),
            front,
            back,
            ops: FragmentOps::default(),
            color_sum: false,
            fog: None,
            phong: None,
            texturing: None,
        }
    }

    /// The same state with these per-fragment operations.
    pub fn with_ops(self, ops: FragmentOps) -> Self {
        FragmentState { ops, ..self }
    }

    /// The same state with this colour sum and fog (GL 2.1 §3.9–§3.10).
    pub fn with_coloring(self, color_sum: bool, fog: Option<Fog>) -> Self {
        FragmentState { color_sum, fog, ..self }
    }

    /// The same state texturing its fragments with `texturing`.
    pub fn with_texturing(self, texturing: Option<Arc<Texturing>>) -> Self {
        FragmentState { texturing, ..self }
    }

    /// The texture-coordinate derivatives of a segment from `a` to `b`: each unit's
    /// change of projected coordinates per pixel along the major axis (the other
    /// axis's are 0, as in llvmpipe's line set-up).
    pub fn line_derivatives(&self, a: &WindowVertex, b: &WindowVertex) -> TexDerivatives {
        let mut d = TexDerivatives::default();
        let Some(tex) = &self.texturing else { return d };
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let length = dx.abs().max(dy.abs());
        if length.is_nan() || length <= 0.0 {
            return d;
        }
        for stage in &tex.units {
            let at = slot::TEXCOORD0 + 4 * stage.unit;
            let coords = |v: &WindowVertex| stage.sampler.project(lane_coords(&v.varyings, at));
            let (ca, cb) = (coords(a), coords(b));
            let step: [f32; 3] = std::array::from_fn(|k| (cb[k] - ca[k]) / length);
            if dx.abs() >= dy.abs() {
                d.ddx[stage.unit] = step;
            } else {
                d.ddy[stage.unit] = step;
            }
        }
        d
    }

    /// The same state lighting its fragments with `phong`.
    pub fn with_phong(self, phong: Option<Arc<PhongShading>>) -> Self {
        FragmentState { phong, ..self }
    }

    /// Whether any colour can be written at all.
    pub fn writes_color(&self) -> bool {
        (self.front || self.back) && self.keep_mask != u32::MAX
    }

    /// Whether a draw can change the framebuffer: colour, depth or stencil.
    pub fn has_effect(&self) -> bool {
        self.writes_color() || self.ops.writes_depth_or_stencil()
    }
}

/// GL 2.1 §2.14.9: a colour component to 8-bit fixed point — clamp to [0, 1], scale,
/// round to nearest. The rounding is `+ 0.5` then truncation, which equals `round` for
/// these non-negative values and, unlike `f32::round` on baseline x86-64 (no SSE4.1),
/// needs no library call: this runs for every channel of every fragment.
#[inline]
pub fn to_unorm8(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// Each unit's projected texture coordinates' derivatives along x and y, for fragments
/// shaded one at a time (a quad takes its own from its lanes).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TexDerivatives {
    pub ddx: [[f32; 3]; MAX_TEXTURE_UNITS],
    pub ddy: [[f32; 3]; MAX_TEXTURE_UNITS],
}

/// Texture coordinates (s, t, r, q) at `at` of `v`.
#[inline]
fn lane_coords(v: &Varyings, at: usize) -> [f32; 4] {
    [v[at], v[at + 1], v[at + 2], v[at + 3]]
}

/// The fragment's colours before texturing: the interpolated primary and secondary
/// colours, or under Phong shading the colours lit here.
#[inline]
fn base_colors(state: &FragmentState, v: &Varyings, front_facing: bool) -> ([f32; 4], [f32; 4]) {
    match &state.phong {
        None => {
            let at = |k: usize| [v[k], v[k + 1], v[k + 2], v[k + 3]];
            (at(slot::COLOR), at(slot::SECONDARY_COLOR))
        }
        Some(phong) => {
            let lit = phong.lit(v, front_facing);
            (lit.primary, lit.secondary)
        }
    }
}

/// Colour sum (GL 2.1 §3.9) and fog (§3.10) as the draw enabled them, then 8-bit
/// fixed point.
#[inline]
fn finish(state: &FragmentState, mut c: [f32; 4], secondary: [f32; 4], v: &Varyings) -> Rgba8 {
    if state.color_sum {
        for k in 0..3 {
            c[k] = (c[k] + secondary[k]).clamp(0.0, 1.0);
        }
    }
    if let Some(fog) = &state.fog {
        fog.blend(&mut c, fog.equation.factor(v[slot::FOG]));
    }
    c.map(to_unorm8)
}

/// The fixed-function fragment colour without texturing.
#[inline]
fn shade(state: &FragmentState, v: &Varyings, front_facing: bool) -> Rgba8 {
    let (c, secondary) = base_colors(state, v, front_facing);
    finish(state, c, secondary, v)
}

/// The fixed-function fragment colour with texturing: the units' environments in
/// order over the primary colour (§3.8.15), `texels` their texture values by unit.
#[inline]
fn shade_textured(
    state: &FragmentState,
    texturing: &Texturing,
    texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
    v: &Varyings,
    front_facing: bool,
) -> Rgba8 {
    let (primary, secondary) = base_colors(state, v, front_facing);
    finish(state, textured(texturing, texels, primary), secondary, v)
}

/// The units' environments in order over `primary` (§3.8.15), `texels` their texture
/// values by unit.
#[inline]
pub fn textured(
    texturing: &Texturing,
    texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
    primary: [f32; 4],
) -> [f32; 4] {
    let mut c = primary;
    for stage in &texturing.units {
        c = stage.env.apply(stage.unit, texels, primary, c);
    }
    c
}

/// Every unit's texture value at coordinates the same over a whole primitive (a pixel
/// rectangle's, from the raster position): derivatives 0, so magnified.
pub fn constant_texels(
    texturing: &Texturing,
    coords: &[[f32; 4]; MAX_TEXTURE_UNITS],
) -> [[f32; 4]; MAX_TEXTURE_UNITS] {
    let mut texels = [[0.0; 4]; MAX_TEXTURE_UNITS];
    for stage in &texturing.units {
        let c = stage.sampler.project(coords[stage.unit]);
        texels[stage.unit] = stage.sampler.sample(c, stage.sampler.lod([0.0; 3], [0.0; 3], c));
    }
    texels
}

/// Shades one fragment, runs the per-fragment operations and writes it; `derivatives`
/// are its primitive's texture-coordinate derivatives.
#[inline]
pub fn process(
    fb: &mut RenderTarget,
    state: &FragmentState,
    fragment: &Fragment,
    derivatives: &TexDerivatives,
) {
    let v = &fragment.varyings;
    let color = match &state.texturing {
        None => shade(state, v, fragment.front_facing),
        Some(tex) => {
            let mut texels = [[0.0; 4]; MAX_TEXTURE_UNITS];
            for stage in &tex.units {
                let (u, sampler) = (stage.unit, &stage.sampler);
                let c = sampler.project(lane_coords(v, slot::TEXCOORD0 + 4 * u));
                let lod = sampler.lod(derivatives.ddx[u], derivatives.ddy[u], c);
                texels[u] = sampler.sample(c, lod);
            }
            shade_textured(state, tex, &texels, v, fragment.front_facing)
        }
    };
    process_rgba8(fb, state, fragment.x, fragment.y, fragment.z, fragment.front_facing, color);
}

/// Shades the covered lanes of a quad, runs the per-fragment operations on each and
/// writes them: the general loop's unit. Under texturing the quad's helper lanes are
/// there too: their coordinates give the differences λ is worked out from.
#[inline]
pub fn process_quad(fb: &mut RenderTarget, state: &FragmentState, quad: &Quad) {
    let Some(tex) = &state.texturing else {
        for lane in 0..4 {
            if quad.mask & (1 << lane) != 0 {
                let color = shade(state, &quad.varyings[lane], quad.front_facing);
                let (x, y) = (quad.x + lane % 2, quad.y + lane / 2);
                process_rgba8(fb, state, x, y, quad.z[lane], quad.front_facing, color);
            }
        }
        return;
    };
    let mut texels = [[[0.0; 4]; MAX_TEXTURE_UNITS]; 4];
    for stage in &tex.units {
        let (u, sampler) = (stage.unit, &stage.sampler);
        let at = slot::TEXCOORD0 + 4 * u;
        let c: [[f32; 3]; 4] = std::array::from_fn(|l| sampler.project(lane_coords(&quad.varyings[l], at)));
        // Lanes 0 and 1 are a row, lanes 0 and 2 a column.
        let lod = if sampler.needs_lod() {
            let ddx = std::array::from_fn(|k| c[1][k] - c[0][k]);
            let ddy = std::array::from_fn(|k| c[2][k] - c[0][k]);
            sampler.lod(ddx, ddy, c[0])
        } else {
            0.0
        };
        for (lane, texel) in texels.iter_mut().enumerate() {
            if quad.mask & (1 << lane) != 0 {
                texel[u] = sampler.sample(c[lane], lod);
            }
        }
    }
    for (lane, texels) in texels.iter().enumerate() {
        if quad.mask & (1 << lane) != 0 {
            let color = shade_textured(state, tex, texels, &quad.varyings[lane], quad.front_facing);
            let (x, y) = (quad.x + lane % 2, quad.y + lane / 2);
            process_rgba8(fb, state, x, y, quad.z[lane], quad.front_facing, color);
        }
    }
}

/// Runs the per-fragment operations on a fragment whose colour is already 8-bit fixed
/// point (the pixel rectangles of `pixel_rect` make such fragments) and writes it.
#[inline]
pub fn process_rgba8(
    fb: &mut RenderTarget,
    state: &FragmentState,
    x: usize,
    y: usize,
    z: f32,
    front_facing: bool,
    color: Rgba8,
) {
    let ops = &state.ops;
    // GL 2.1 §4.1.4–§4.1.6: alpha test, then stencil and depth.
    if !ops.alpha_passes(color[3]) {
        return;
    }
    let index = fb.index(x, y);
    if !ops.stencil_depth_pass(fb.depth_stencil.as_mut(), index, z, front_facing) {
        return;
    }
    // §4.1.8–§4.1.10 per colour buffer (each has its own destination), then §4.2.2, in
    // GL's R, G, B, A order whatever the buffer's.
    let keep = state.keep_mask;
    let row = y - fb.y0;
    let write = |buffer: &mut ColorRows| {
        let dst = buffer.get(x, row);
        let color = u32::from_ne_bytes(ops.color.apply(color, dst));
        buffer.set(x, row, ((u32::from_ne_bytes(dst) & keep) | (color & !keep)).to_ne_bytes());
    };
    if state.front {
        write(&mut fb.front);
    }
    if let (true, Some(back)) = (state.back, fb.back.as_mut()) {
        write(back);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::vertex::MAX_VARYINGS;

    fn fragment_with(primary: [f32; 4], secondary: [f32; 4], fog: f32) -> Fragment {
        let mut varyings = [0.0; MAX_VARYINGS];
        varyings[slot::COLOR..slot::COLOR + 4].copy_from_slice(&primary);
        varyings[slot::SECONDARY_COLOR..slot::SECONDARY_COLOR + 4].copy_from_slice(&secondary);
        varyings[slot::FOG] = fog;
        Fragment { x: 0, y: 0, z: 0.5, varyings, front_facing: true }
    }

    #[test]
    fn fog_factors_follow_the_three_equations() {
        let close = |a: f32, b: f32| (a - b).abs() < 1e-6;
        // LINEAR, s = 2, e = 10: 1 at s, 0 at e, linear between, clamped outside.
        let linear = FogEquation::linear(2.0, 10.0);
        assert!(close(linear.factor(2.0), 1.0) && close(linear.factor(10.0), 0.0));
        assert!(close(linear.factor(4.0), 0.75));
        assert_eq!((linear.factor(-5.0), linear.factor(50.0)), (1.0, 0.0));
        // EXP and EXP2 with d = 0.5 at c = 2: e^−1 and e^−1; at c = 4: e^−2 and e^−4.
        let exp = FogEquation::Exp { density: 0.5 };
        let exp2 = FogEquation::Exp2 { density: 0.5 };
        assert!(close(exp.factor(2.0), (-1.0f32).exp()) && close(exp2.factor(2.0), (-1.0f32).exp()));
        assert!(close(exp.factor(4.0), (-2.0f32).exp()) && close(exp2.factor(4.0), (-4.0f32).exp()));
        // A negative c (a fog coordinate) gives f > 1 before the clamp.
        assert_eq!(exp.factor(-3.0), 1.0);
        // d = 0: no fog at all; e = s: Mesa's f = c − e, clamped.
        assert_eq!(FogEquation::Exp { density: 0.0 }.factor(1e30), 1.0);
        assert_eq!(FogEquation::linear(3.0, 3.0).factor(3.25), 0.25);
        assert_eq!(FogEquation::Exp { density: 0.0 }.factor(f32::INFINITY), 0.0);
    }

    #[test]
    fn fog_blends_rgb_towards_the_fog_colour_and_keeps_alpha() {
        let fog = Fog { equation: FogEquation::linear(0.0, 4.0), color: [1.0, 0.5, 0.0] };
        let state = FragmentState::new([true; 4], true, false).with_coloring(false, Some(fog));
        // c = 1: f = 0.75 → 0.75·(0.2, 0.2, 0.2) + 0.25·(1, 0.5, 0) = (0.4, 0.275, 0.15).
        let color = shade(&state, &fragment_with([0.2, 0.2, 0.2, 0.6], [0.0; 4], 1.0).varyings, true);
        assert_eq!(color, [to_unorm8(0.4), to_unorm8(0.275), to_unorm8(0.15), to_unorm8(0.6)]);
        // Beyond the end: the fog colour, alpha still the fragment's.
        let color = shade(&state, &fragment_with([0.2, 0.2, 0.2, 0.6], [0.0; 4], 9.0).varyings, true);
        assert_eq!(color, [255, 128, 0, 153]);
        assert_eq!(fog.blend_rgba8([0, 0, 0, 77], 0.5), [128, 64, 0, 77]);
    }

    #[test]
    fn colour_sum_adds_the_secondary_rgb_clamped_alpha_from_primary() {
        let on = FragmentState::new([true; 4], true, false).with_coloring(true, None);
        let off = FragmentState::new([true; 4], true, false);
        let f = fragment_with([0.5, 0.25, 0.0, 0.4], [0.75, 0.25, 0.5, 1.0], 0.0);
        assert_eq!(shade(&on, &f.varyings, true), [255, 128, 128, 102]);
        assert_eq!(shade(&off, &f.varyings, true), [128, 64, 0, 102]);
        // The sum comes before fog: a full-strength fog of colour 0 scales the sum.
        let fog = Fog { equation: FogEquation::Exp { density: 0.0 }, color: [0.0; 3] };
        let f = fragment_with([0.25, 0.0, 0.0, 1.0], [0.25, 0.5, 0.0, 0.0], 5.0);
        assert_eq!(shade(&on.with_coloring(true, Some(fog)), &f.varyings, true), [128, 128, 0, 255]);
    }

    #[test]
    fn fast_unorm8_rounding_equals_round_to_nearest() {
        for i in -1000..=300_000 {
            let c = i as f32 / 255_000.0;
            assert_eq!(to_unorm8(c), (c.clamp(0.0, 1.0) * 255.0).round() as u8, "c = {c}");
        }
        assert_eq!((to_unorm8(0.5), to_unorm8(2.0), to_unorm8(-1.0)), (128, 255, 0));
    }
}
