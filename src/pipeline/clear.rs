//! `glClear` below the seam: fills a window rectangle of the chosen buffers, honouring
//! the colour, depth and stencil write masks (GL 2.1 §4.2.3).
//!
//! Everything arrives resolved: the rectangle is the scissor box already clipped to the
//! framebuffer (or the whole framebuffer), values are already converted to the buffers'
//! fixed-point formats, and the colour targets are concrete buffers.

use super::framebuffer::{ColorBufferId, Framebuffer, Rgba8, STENCIL_SHIFT};

/// A half-open window rectangle `[x0, x1) × [y0, y1)`, inside the framebuffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRect {
    pub x0: usize,
    pub y0: usize,
    pub x1: usize,
    pub y1: usize,
}

impl PixelRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }
}

#[derive(Debug, Clone, Copy)]
pub struct ColorClear {
    pub value: Rgba8,
    /// `glColorMask`, per channel.
    pub mask: [bool; 4],
    pub front: bool,
    pub back: bool,
}

#[derive(Debug, Clone, Copy)]
pub struct StencilClear {
    pub value: u8,
    pub writemask: u8,
}

/// One resolved clear.
#[derive(Debug, Clone, Copy)]
pub struct ClearOp {
    pub rect: PixelRect,
    pub color: Option<ColorClear>,
    pub depth: Option<u32>,
    pub stencil: Option<StencilClear>,
    /// The accumulation clear value, already in the buffer's 16-bit format.
    pub accum: Option<[i16; 4]>,
}

fn fill_rows<T>(buf: &mut [T], width: usize, rect: PixelRect, mut write: impl FnMut(&mut T)) {
    for row in buf.chunks_exact_mut(width).take(rect.y1).skip(rect.y0) {
        row[rect.x0..rect.x1].iter_mut().for_each(&mut write);
    }
}

pub fn clear(fb: &mut Framebuffer, op: &ClearOp) {
    let rect = op.rect;
    debug_assert!(rect.x1 <= fb.width() && rect.y1 <= fb.height());
    if rect.is_empty() {
        return;
    }
    let width = fb.width();
    if let Some(color) = op.color {
        // Masked channels keep their bits: one AND/OR on the pixel seen as a u32.
        let keep = u32::from_ne_bytes(color.mask.map(|write| if write { 0 } else { 0xFF }));
        let value = color.value;
        let fill = u32::from_ne_bytes(value) & !keep;
        let targets = [(color.front, ColorBufferId::Front), (color.back, ColorBufferId::Back)];
        for (wanted, id) in targets {
            let (true, Some(mut buf)) = (wanted, fb.color_mut(id)) else { continue };
            // The value and the mask in the buffer's byte order, each row where its
            // layout puts it.
            let layout = buf.layout;
            let (value, keep, fill) =
                (layout.swizzle(value), layout.swizzle_word(keep), layout.swizzle_word(fill));
            for y in rect.y0..rect.y1 {
                let row = &mut buf.row_mut(y)[rect.x0..rect.x1];
                if keep == 0 {
                    row.fill(value);
                } else {
                    row.iter_mut().for_each(|p| *p = ((u32::from_ne_bytes(*p) & keep) | fill).to_ne_bytes());
                }
            }
        }
    }
    if let (Some(value), Some(accum)) = (op.accum, fb.accum.as_mut()) {
        fill_rows(accum, width, rect, |a| *a = value);
    }
    // Depth and stencil share a word: one pass for both, the bits of neither asked
    // kept (a fill at memset speed when all of the word is cleared).
    if let Some(buffer) = fb.depth_stencil.as_mut() {
        let depth_mask = buffer.max_value();
        let (mut value, mut mask) = (0u32, 0u32);
        if let (Some(depth), true) = (op.depth, buffer.has_depth()) {
            (value, mask) = (depth & depth_mask, depth_mask);
        }
        if let (Some(s), true) = (op.stencil, buffer.has_stencil) {
            value |= (s.value as u32) << STENCIL_SHIFT;
            mask |= (s.writemask as u32) << STENCIL_SHIFT;
        }
        let value = value & mask;
        // Bits that are neither depth nor stencil are always 0: clearing them is free.
        let used = depth_mask | if buffer.has_stencil { 0xFF << STENCIL_SHIFT } else { 0 };
        if mask == used {
            fill_rows(&mut buffer.words, width, rect, |w| *w = value);
        } else if mask != 0 {
            fill_rows(&mut buffer.words, width, rect, |w| *w = (*w & !mask) | value);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::framebuffer::FramebufferConfig;

    #[test]
    fn clears_only_the_rectangle_and_the_unmasked_bits() {
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: 4,
            height: 3,
            depth_bits: 16,
            stencil_bits: 8,
            double_buffered: false,
            accum_bits: 16,
        })
        .unwrap();
        fb.front.fill([9, 9, 9, 9]);
        fb.depth_stencil.as_mut().unwrap().words.fill(0b1010_1010 << STENCIL_SHIFT | 0x1234);
        clear(
            &mut fb,
            &ClearOp {
                rect: PixelRect { x0: 1, y0: 1, x1: 3, y1: 2 },
                color: Some(ColorClear {
                    value: [255, 128, 0, 255],
                    mask: [true, false, true, true],
                    front: true,
                    back: true,
                }),
                depth: Some(7),
                stencil: Some(StencilClear { value: 0xFF, writemask: 0x0F }),
                accum: Some([1, -2, 3, -4]),
            },
        );
        assert_eq!(fb.front[4 + 1], [255, 9, 0, 255]);
        assert_eq!(fb.front[4 + 2], [255, 9, 0, 255]);
        assert_eq!(fb.front[4 + 3], [9, 9, 9, 9]);
        assert_eq!(fb.front[1], [9, 9, 9, 9]);
        let ds = fb.depth_stencil.as_ref().unwrap();
        assert_eq!((ds.depth(5), ds.stencil(5)), (7, 0b1010_1111));
        assert_eq!((ds.depth(0), ds.stencil(0)), (0x1234, 0b1010_1010));
        assert_eq!(fb.accum.as_ref().unwrap()[5], [1, -2, 3, -4]);
        assert_eq!(fb.accum.as_ref().unwrap()[0], [0; 4]);

        // Depth alone keeps the stencil byte, stencil alone keeps the depth; both at
        // once with every stencil bit writable fill whole words.
        let clear_ds = |fb: &mut Framebuffer, depth: Option<u32>, stencil: Option<StencilClear>| {
            let rect = PixelRect { x0: 0, y0: 0, x1: 4, y1: 3 };
            clear(fb, &ClearOp { rect, color: None, depth, stencil, accum: None });
        };
        clear_ds(&mut fb, Some(0xFFFF), None);
        let ds = fb.depth_stencil.as_ref().unwrap();
        assert_eq!((ds.depth(0), ds.stencil(0), ds.stencil(5)), (0xFFFF, 0b1010_1010, 0b1010_1111));
        clear_ds(&mut fb, None, Some(StencilClear { value: 3, writemask: 0xFF }));
        let ds = fb.depth_stencil.as_ref().unwrap();
        assert_eq!((ds.depth(0), ds.stencil(0)), (0xFFFF, 3));
        clear_ds(&mut fb, Some(5), Some(StencilClear { value: 9, writemask: 0xFF }));
        assert!(fb.depth_stencil.as_ref().unwrap().words.iter().all(|&w| w == 9 << STENCIL_SHIFT | 5));
    }
}
