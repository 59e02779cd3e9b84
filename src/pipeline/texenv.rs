//! The texture environment (GL 2.1 §3.8.13): how each enabled texture unit combines its
//! texture value with the colour coming from the unit before it.
//!
//! **What it holds.** Every environment mode is decided once per draw into one form,
//! an [`Env`]: a combiner for R, G, B and one for A (`GL_COMBINE`'s functions, sources and
//! operands of tables 3.23–3.24) plus the constant colour. The five classic modes are
//! the combiner set-ups that table 3.22 describes for the texture's base format — e.g.
//! MODULATE of an ALPHA texture keeps the colour and multiplies the alphas, DECAL is
//! INTERPOLATE(texture, previous, texture alpha) — which is also how Mesa builds them,
//! so every mode runs through one evaluator ([`Env::apply`]) with no per-fragment
//! decoding beyond matches on these small values.
//!
//! Colours are R, G, B, A in [0, 1]; each combiner's result is scaled (`GL_RGB_SCALE`,
//! `GL_ALPHA_SCALE`) and clamped to [0, 1].

use super::sampler::Sampler;
use crate::objects::texture::BaseFormat;
use crate::state::enable::MAX_TEXTURE_UNITS;
use crate::state::texture::{CombineFunc, CombineOperand, CombineSource, Combiner, EnvMode, TextureEnv};

/// A combiner argument: where it comes from and which part of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arg {
    pub source: CombineSource,
    pub operand: CombineOperand,
}

/// One combiner (colour or alpha), resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stage {
    pub func: CombineFunc,
    pub args: [Arg; 3],
    pub scale: f32,
}

/// One unit's environment, resolved (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Env {
    pub rgb: Stage,
    pub alpha: Stage,
    pub constant: [f32; 4],
}

impl Stage {
    fn of(c: &Combiner) -> Stage {
        Stage {
            func: c.func,
            args: std::array::from_fn(|i| Arg { source: c.sources[i], operand: c.operands[i] }),
            scale: c.scale,
        }
    }

    /// A combiner of `func` over (source, operand) pairs, scale 1.
    fn new(func: CombineFunc, args: &[(CombineSource, CombineOperand)]) -> Stage {
        let pad = (CombineSource::Previous, CombineOperand::SrcAlpha);
        let at = |i: usize| args.get(i).copied().unwrap_or(pad);
        Stage { func, args: std::array::from_fn(|i| Arg { source: at(i).0, operand: at(i).1 }), scale: 1.0 }
    }
}

impl Env {
    /// The environment `env` of a unit whose texture has base format `base` (what
    /// table 3.22 makes of each classic mode; `GL_COMBINE` as set).
    pub fn new(env: &TextureEnv, base: BaseFormat) -> Env {
        use BaseFormat::*;
        use CombineFunc as F;
        use CombineOperand::*;
        use CombineSource::*;
        let prev_rgb = Stage::new(F::Replace, &[(Previous, SrcColor)]);
        let prev_a = Stage::new(F::Replace, &[(Previous, SrcAlpha)]);
        let tex_rgb = Stage::new(F::Replace, &[(Texture, SrcColor)]);
        let tex_a = Stage::new(F::Replace, &[(Texture, SrcAlpha)]);
        let mod_rgb = Stage::new(F::Modulate, &[(Texture, SrcColor), (Previous, SrcColor)]);
        let mod_a = Stage::new(F::Modulate, &[(Texture, SrcAlpha), (Previous, SrcAlpha)]);
        let add_rgb = Stage::new(F::Add, &[(Texture, SrcColor), (Previous, SrcColor)]);
        let add_a = Stage::new(F::Add, &[(Texture, SrcAlpha), (Previous, SrcAlpha)]);
        // C_p (1 − C_s) + C_c C_s.
        let blend_rgb =
            Stage::new(F::Interpolate, &[(Constant, SrcColor), (Previous, SrcColor), (Texture, SrcColor)]);
        let blend_a =
            Stage::new(F::Interpolate, &[(Constant, SrcAlpha), (Previous, SrcAlpha), (Texture, SrcAlpha)]);
        // C_p (1 − A_s) + C_s A_s.
        let decal_rgb =
            Stage::new(F::Interpolate, &[(Texture, SrcColor), (Previous, SrcColor), (Texture, SrcAlpha)]);
        let (rgb, alpha) = match (env.mode, base) {
            (EnvMode::Combine, _) => (Stage::of(&env.rgb), Stage::of(&env.alpha)),
            // DECAL is defined for RGB and RGBA; Mesa applies the RGBA rule to every
            // format (an RGB texture's alpha is 1, which makes it the RGB rule).
            (EnvMode::Decal, _) => (decal_rgb, prev_a),
            (EnvMode::Replace, Alpha) => (prev_rgb, tex_a),
            (EnvMode::Replace, Luminance | Rgb) => (tex_rgb, prev_a),
            (EnvMode::Replace, _) => (tex_rgb, tex_a),
            (EnvMode::Modulate, Alpha) => (prev_rgb, mod_a),
            // Table 3.22 keeps A_p for LUMINANCE and RGB; their stored alpha is 1, so
            // A_p · 1 is that exactly, and every non-ALPHA format is one MODULATE.
            (EnvMode::Modulate, _) => (mod_rgb, mod_a),
            (EnvMode::Blend, Alpha) => (prev_rgb, mod_a),
            (EnvMode::Blend, Luminance | Rgb) => (blend_rgb, prev_a),
            (EnvMode::Blend, Intensity) => (blend_rgb, blend_a),
            (EnvMode::Blend, _) => (blend_rgb, mod_a),
            (EnvMode::Add, Alpha) => (prev_rgb, mod_a),
            (EnvMode::Add, Luminance | Rgb) => (add_rgb, prev_a),
            (EnvMode::Add, Intensity) => (add_rgb, add_a),
            (EnvMode::Add, _) => (add_rgb, mod_a),
        };
        Env { rgb, alpha, constant: env.color }
    }

    /// Whether this is MODULATE of colour and alpha with scale 1 (the fast loops' case).
    pub fn is_plain_modulate(&self) -> bool {
        let base = Env::new(&TextureEnv::default(), BaseFormat::Rgba);
        *self == Env { constant: self.constant, ..base }
    }

    /// The unit's output for the fragment: `texels` are every unit's texture values
    /// (by unit number, for `GL_TEXTUREn` sources), `unit` this unit's number,
    /// `primary` the fragment's primary colour and `previous` the previous unit's
    /// output (the primary colour for the first).
    #[inline]
    pub fn apply(
        &self,
        unit: usize,
        texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
        primary: [f32; 4],
        previous: [f32; 4],
    ) -> [f32; 4] {
        let source = |s: CombineSource| match s {
            CombineSource::Texture => texels[unit],
            CombineSource::TextureUnit(n) => texels[(n as usize).min(MAX_TEXTURE_UNITS - 1)],
            CombineSource::Constant => self.constant,
            CombineSource::PrimaryColor => primary,
            CombineSource::Previous => previous,
        };
        let rgb_arg = |a: &Arg| {
            let c = source(a.source);
            match a.operand {
                CombineOperand::SrcColor => [c[0], c[1], c[2]],
                CombineOperand::OneMinusSrcColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
                CombineOperand::SrcAlpha => [c[3]; 3],
                CombineOperand::OneMinusSrcAlpha => [1.0 - c[3]; 3],
            }
        };
        let alpha_arg = |a: &Arg| {
            let c = source(a.source);
            match a.operand {
                // The API takes only the alpha operands for alpha; colour operands
                // read alpha too, should one get here.
                CombineOperand::SrcAlpha | CombineOperand::SrcColor => c[3],
                CombineOperand::OneMinusSrcAlpha | CombineOperand::OneMinusSrcColor => 1.0 - c[3],
            }
        };
        let mut out = [0.0; 4];
        let used = self.rgb.func.arguments();
        let mut a = [[0.0; 3]; 3];
        for (i, arg) in a.iter_mut().enumerate().take(used) {
            *arg = rgb_arg(&self.rgb.args[i]);
        }
        let dot3 = matches!(self.rgb.func, CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba);
        if dot3 {
            // 4 · ((r0 − ½)(r1 − ½) + (g0 − ½)(g1 − ½) + (b0 − ½)(b1 − ½)) in each
            // of R, G and B (and A for DOT3_RGBA).
            let d = 4.0 * (0..3).map(|k| (a[0][k] - 0.5) * (a[1][k] - 0.5)).sum::<f32>();
            let v = clamp01(d * self.rgb.scale);
            out = [v; 4];
        } else {
            for (k, o) in out.iter_mut().take(3).enumerate() {
                *o = clamp01(combine(self.rgb.func, a[0][k], a[1][k], a[2][k]) * self.rgb.scale);
            }
        }
        if self.rgb.func != CombineFunc::Dot3Rgba {
            let used = self.alpha.func.arguments();
            let mut a = [0.0; 3];
            for (i, arg) in a.iter_mut().enumerate().take(used) {
                *arg = alpha_arg(&self.alpha.args[i]);
            }
            out[3] = clamp01(combine(self.alpha.func, a[0], a[1], a[2]) * self.alpha.scale);
        }
        out
    }
}

impl CombineFunc {
    /// How many arguments the function reads.
    fn arguments(self) -> usize {
        match self {
            CombineFunc::Replace => 1,
            CombineFunc::Interpolate => 3,
            _ => 2,
        }
    }
}

/// Table 3.23's functions of one component (the DOT3 ones are worked out by the caller).
#[inline]
fn combine(func: CombineFunc, a0: f32, a1: f32, a2: f32) -> f32 {
    match func {
        CombineFunc::Replace => a0,
        CombineFunc::Modulate => a0 * a1,
        CombineFunc::Add => a0 + a1,
        CombineFunc::AddSigned => a0 + a1 - 0.5,
        CombineFunc::Interpolate => a0 * a2 + a1 * (1.0 - a2),
        CombineFunc::Subtract => a0 - a1,
        // DOT3 in the alpha combiner is an API error; treat it as its first argument.
        CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => a0,
    }
}

/// Clamp to [0, 1] (NaN to 0).
#[inline]
fn clamp01(v: f32) -> f32 {
    if v > 0.0 { v.min(1.0) } else { 0.0 }
}

/// One enabled texture unit of a draw: its number (which coordinate set it reads), its
/// texture and its environment.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitStage {
    pub unit: usize,
    pub sampler: Sampler,
    pub env: Env,
}

/// The texturing of a draw (GL 2.1 §3.8.15): the enabled units with complete textures,
/// in unit order.
#[derive(Debug, Clone, PartialEq)]
pub struct Texturing {
    pub units: Vec<UnitStage>,
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEX: [f32; 4] = [0.5, 0.25, 1.0, 0.5];
    const PRIMARY: [f32; 4] = [0.5, 1.0, 0.0, 0.8];

    fn run(env: &TextureEnv, base: BaseFormat, texel: [f32; 4], previous: [f32; 4]) -> [f32; 4] {
        let mut texels = [[0.0; 4]; MAX_TEXTURE_UNITS];
        texels[0] = texel;
        Env::new(env, base).apply(0, &texels, previous, previous)
    }

    fn mode(mode: EnvMode) -> TextureEnv {
        TextureEnv { mode, color: [0.25, 0.5, 0.75, 1.0], ..TextureEnv::default() }
    }

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn classic_modes_follow_table_3_22() {
        use BaseFormat::*;
        let cases: &[(EnvMode, BaseFormat, [f32; 4])] = &[
            (EnvMode::Replace, Rgba, TEX),
            (EnvMode::Replace, Rgb, [0.5, 0.25, 1.0, 0.8]),
            (EnvMode::Replace, Alpha, [0.5, 1.0, 0.0, 0.5]),
            (EnvMode::Modulate, Rgba, [0.25, 0.25, 0.0, 0.4]),
            // (A LUMINANCE texel's alpha is 1; this one's 0.5 shows it is multiplied.)
            (EnvMode::Modulate, Luminance, [0.25, 0.25, 0.0, 0.4]),
            (EnvMode::Modulate, Alpha, [0.5, 1.0, 0.0, 0.4]),
            // DECAL: C_p (1 − A_s) + C_s A_s, alpha kept.
            (EnvMode::Decal, Rgba, [0.5, 0.625, 0.5, 0.8]),
            // BLEND: C_p (1 − C_s) + C_c C_s; alpha A_p A_s (RGBA) or interpolated (I).
            (EnvMode::Blend, Rgba, [0.375, 0.875, 0.75, 0.4]),
            (EnvMode::Blend, Intensity, [0.375, 0.875, 0.75, 0.9]),
            // ADD: sums clamped; alpha multiplied (RGBA) or summed (I).
            (EnvMode::Add, Rgba, [1.0, 1.0, 1.0, 0.4]),
            (EnvMode::Add, Intensity, [1.0, 1.0, 1.0, 1.0]),
            (EnvMode::Add, Rgb, [1.0, 1.0, 1.0, 0.8]),
        ];
        for &(m, base, want) in cases {
            let got = run(&mode(m), base, TEX, PRIMARY);
            assert!(close(got, want), "{m:?} {base:?}: {got:?} != {want:?}");
        }
        assert!(Env::new(&TextureEnv::default(), Rgba).is_plain_modulate());
        assert!(!Env::new(&TextureEnv::default(), Alpha).is_plain_modulate());
    }

    #[test]
    fn combine_functions_operands_and_scales() {
        use CombineOperand::*;
        use CombineSource::*;
        let combine =
            |func: CombineFunc, sources: [CombineSource; 3], operands: [CombineOperand; 3], scale: f32| {
                let mut env = mode(EnvMode::Combine);
                env.rgb = Combiner { func, sources, operands, scale };
                env.alpha =
                    Combiner { func: CombineFunc::Replace, sources, operands: [SrcAlpha; 3], scale: 1.0 };
                run(&env, BaseFormat::Rgba, TEX, PRIMARY)
            };
        let ops = [SrcColor, SrcColor, SrcColor];
        assert!(close(
            combine(CombineFunc::Subtract, [Texture, Previous, Constant], ops, 1.0),
            [0.0, 0.0, 1.0, 0.5]
        ));
        assert!(close(
            combine(CombineFunc::AddSigned, [Texture, Previous, Constant], ops, 2.0),
            [1.0, 1.0, 1.0, 0.5]
        ));
        assert!(close(
            combine(
                CombineFunc::Modulate,
                [Constant, Texture, Previous],
                [OneMinusSrcColor, SrcAlpha, SrcColor],
                4.0
            ),
            [1.0, 1.0, 0.5, 1.0]
        ));
        // DOT3_RGBA: 4·((0 · 0) + (−0.25 · 0.5) + (0.5 · −0.5)) < 0, clamped, in alpha too.
        assert!(close(combine(CombineFunc::Dot3Rgba, [Texture, Previous, Constant], ops, 1.0), [0.0; 4]));
        let dot = combine(CombineFunc::Dot3Rgb, [Texture, Texture, Constant], ops, 1.0);
        // 4·(0 + 0.0625 + 0.25) = 1.25 → 1; alpha from the alpha combiner.
        assert!(close(dot, [1.0, 1.0, 1.0, 0.5]));
        // A crossbar source reads another unit's texture.
        let mut env = mode(EnvMode::Combine);
        env.rgb.func = CombineFunc::Replace;
        env.rgb.sources[0] = TextureUnit(2);
        let mut texels = [[0.0; 4]; MAX_TEXTURE_UNITS];
        texels[2] = [0.1, 0.2, 0.3, 0.4];
        let out = Env::new(&env, BaseFormat::Rgba).apply(0, &texels, PRIMARY, PRIMARY);
        assert!(close(out, [0.1, 0.2, 0.3, 0.0]));
    }
}
