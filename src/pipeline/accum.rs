//! The accumulation buffer operations of `glAccum` (GL 2.1 §4.2.4), below the seam.
//!
//! The buffer holds signed normalized 16-bit components (v / 32767, as Mesa's
//! `R16G16B16A16_SNORM` accumulation buffer), so every operation's result is quantized
//! back to 16 bits, clamped to [−1, 1]. Colours come from and go to RGBA8 buffers
//! (c / 255 in; round(clamp(c) · 255) out). The rectangle is the scissor box clipped to
//! the framebuffer, already resolved.

use super::clear::PixelRect;
use super::fragment::to_unorm8;
use super::framebuffer::{ColorBufferId, Framebuffer};

/// A `glAccum` operation with its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AccumOp {
    /// acc += value · colour
    Accum(f32),
    /// acc = value · colour
    Load(f32),
    /// colour = value · acc, through the colour mask
    Return(f32),
    /// acc *= value
    Mult(f32),
    /// acc += value
    Add(f32),
}

/// [−1, 1] → signed normalized 16 bits, truncating towards zero: GL leaves the
/// accumulation precision to the implementation, and this is how Mesa stores it (0.5
/// becomes 16383, which returns as 127, not 128).
pub fn to_snorm16(v: f32) -> i16 {
    (v.clamp(-1.0, 1.0) * 32767.0) as i16
}

pub fn from_snorm16(v: i16) -> f32 {
    (v as f32 / 32767.0).max(-1.0)
}

/// Where colours are read from and written to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AccumTargets {
    /// The read buffer, for `Accum` and `Load`.
    pub read: Option<ColorBufferId>,
    /// The draw buffers, for `Return`.
    pub front: bool,
    pub back: bool,
    pub color_mask: [bool; 4],
}

pub fn apply(fb: &mut Framebuffer, op: AccumOp, rect: PixelRect, targets: AccumTargets) {
    if rect.is_empty() {
        return;
    }
    let width = fb.width();
    // The accumulation buffer is taken out while the colour buffers are read or written
    // (through their layouts), and put back.
    let Some(mut accum) = fb.accum.take() else { return };
    let rows = rect.y0..rect.y1;
    let row_span = |y: usize| y * width + rect.x0..y * width + rect.x1;
    match op {
        AccumOp::Accum(value) | AccumOp::Load(value) => {
            if let Some(source) = targets.read.and_then(|id| fb.color(id)) {
                let load = matches!(op, AccumOp::Load(_));
                for y in rows {
                    let colors = &source.row(y)[rect.x0..rect.x1];
                    for (a, &c) in accum[row_span(y)].iter_mut().zip(colors) {
                        let c = source.layout.swizzle(c);
                        for k in 0..4 {
                            let colour = value * c[k] as f32 / 255.0;
                            let base = if load { 0.0 } else { from_snorm16(a[k]) };
                            a[k] = to_snorm16(base + colour);
                        }
                    }
                }
            }
        }
        AccumOp::Mult(value) | AccumOp::Add(value) => {
            let mult = matches!(op, AccumOp::Mult(_));
            for y in rows {
                for a in &mut accum[row_span(y)] {
                    for c in a.iter_mut() {
                        let v = from_snorm16(*c);
                        *c = to_snorm16(if mult { v * value } else { v + value });
                    }
                }
            }
        }
        AccumOp::Return(value) => {
            let mask = targets.color_mask;
            for (wanted, id) in [(targets.front, ColorBufferId::Front), (targets.back, ColorBufferId::Back)] {
                let (true, Some(mut buffer)) = (wanted, fb.color_mut(id)) else { continue };
                for y in rows.clone() {
                    for (x, a) in (rect.x0..rect.x1).zip(&accum[row_span(y)]) {
                        let mut p = buffer.get(x, y);
                        for k in 0..4 {
                            if mask[k] {
                                p[k] = to_unorm8(value * from_snorm16(a[k]));
                            }
                        }
                        buffer.set(x, y, p);
                    }
                }
            }
        }
    }
    fb.accum = Some(accum);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::framebuffer::FramebufferConfig;

    #[test]
    fn accumulate_average_and_return() {
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: 2,
            height: 1,
            depth_bits: 0,
            stencil_bits: 0,
            double_buffered: false,
            accum_bits: 16,
        })
        .unwrap();
        let all = PixelRect { x0: 0, y0: 0, x1: 2, y1: 1 };
        let t = AccumTargets {
            read: Some(ColorBufferId::Front),
            front: true,
            back: false,
            color_mask: [true; 4],
        };
        fb.front = vec![[255, 0, 0, 255], [0, 255, 0, 255]].into();
        apply(&mut fb, AccumOp::Load(0.5), all, t);
        fb.front = vec![[0, 0, 255, 255], [0, 255, 0, 255]].into();
        apply(&mut fb, AccumOp::Accum(0.5), all, t);
        apply(&mut fb, AccumOp::Return(1.0), all, t);
        assert_eq!(fb.front[0], [127, 0, 127, 255]);
        assert_eq!(fb.front[1], [0, 255, 0, 255]);
        apply(&mut fb, AccumOp::Mult(-1.0), all, t);
        apply(&mut fb, AccumOp::Add(1.5), all, t);
        assert_eq!(fb.accum.as_ref().unwrap()[1], [32767, 16384, 32767, 16384]);
        // RETURN honours the colour mask.
        let masked = AccumTargets { color_mask: [false, true, false, false], ..t };
        apply(&mut fb, AccumOp::Return(1.0), all, masked);
        assert_eq!(fb.front[1], [0, 128, 0, 255]);
        assert_eq!(to_snorm16(2.0), 32767);
        assert_eq!(to_snorm16(-2.0), -32767);
    }
}
