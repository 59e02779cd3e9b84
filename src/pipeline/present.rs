//! Presenting the colour buffer into memory the application owns (OSMesa's model: the
//! caller hands `OSMesaMakeCurrent` a buffer and reads the image from it).
//!
//! The caller's buffer holds `height` rows of `row_length` pixels in one of OSMesa's
//! formats. With `y_up` the first row in memory is the bottom row (GL order, OSMesa's
//! default); without it the first row is the top row. Pixels are converted from the
//! RGBA8 colour buffer when the context flushes (`glFlush`, `glFinish`, release) —
//! unless the pipeline renders into the buffer itself ([`ExternalBuffer::direct_layout`]).

use super::framebuffer::{ColorLayout, Rgba8};

/// OSMesa's pixel formats with `GL_UNSIGNED_BYTE` (GL_UNSIGNED_SHORT_5_6_5 for 565).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExternalFormat {
    /// Bytes R, G, B, A.
    Rgba,
    /// Bytes B, G, R, A.
    Bgra,
    /// Bytes A, R, G, B.
    Argb,
    /// Bytes R, G, B.
    Rgb,
    /// Bytes B, G, R.
    Bgr,
    /// One native-endian `u16` per pixel, red in the top 5 bits.
    Rgb565,
}

impl ExternalFormat {
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            ExternalFormat::Rgba | ExternalFormat::Bgra | ExternalFormat::Argb => 4,
            ExternalFormat::Rgb | ExternalFormat::Bgr => 3,
            ExternalFormat::Rgb565 => 2,
        }
    }

    fn write(self, p: Rgba8, out: &mut [u8]) {
        let [r, g, b, a] = p;
        match self {
            ExternalFormat::Rgba => out.copy_from_slice(&[r, g, b, a]),
            ExternalFormat::Bgra => out.copy_from_slice(&[b, g, r, a]),
            ExternalFormat::Argb => out.copy_from_slice(&[a, r, g, b]),
            ExternalFormat::Rgb => out.copy_from_slice(&[r, g, b]),
            ExternalFormat::Bgr => out.copy_from_slice(&[b, g, r]),
            ExternalFormat::Rgb565 => {
                // Round to nearest when narrowing 8 bits to 5 or 6.
                let narrow = |c: u8, bits: u32| ((c as u32 * ((1 << bits) - 1) + 127) / 255) as u16;
                let v = (narrow(r, 5) << 11) | (narrow(g, 6) << 5) | narrow(b, 5);
                out.copy_from_slice(&v.to_ne_bytes());
            }
        }
    }
}

/// A caller-owned colour buffer.
#[derive(Debug, Clone, Copy)]
pub struct ExternalBuffer {
    ptr: *mut u8,
    pub format: ExternalFormat,
    pub width: usize,
    pub height: usize,
    /// Pixels from one row to the next (≥ width).
    pub row_length: usize,
    pub y_up: bool,
}

// SAFETY: the buffer is only written by the context that owns it, under its lock; the
// creator of an `ExternalBuffer` promised the memory stays valid while it is attached.
unsafe impl Send for ExternalBuffer {}

impl ExternalBuffer {
    /// # Safety
    /// `ptr` must be valid for writes of `row_length * height * format.bytes_per_pixel()`
    /// bytes for as long as the buffer stays attached to a context, and `row_length`
    /// must be at least `width`.
    pub unsafe fn new(
        ptr: *mut u8,
        format: ExternalFormat,
        width: usize,
        height: usize,
        row_length: usize,
        y_up: bool,
    ) -> Self {
        debug_assert!(!ptr.is_null() && row_length >= width);
        ExternalBuffer { ptr, format, width, height, row_length, y_up }
    }

    pub fn ptr(&self) -> *mut u8 {
        self.ptr
    }

    /// The layout in which the pipeline renders straight into this buffer as the front
    /// colour buffer of a `width` × `height` framebuffer, if it can: bytes R, G, B, A or
    /// B, G, R, A, either row order, any row length, the framebuffer's size. Other
    /// formats are converted at flush points ([`ExternalBuffer::present`]).
    pub fn direct_layout(&self, width: usize, height: usize) -> Option<ColorLayout> {
        let bgra = match self.format {
            ExternalFormat::Rgba => false,
            ExternalFormat::Bgra => true,
            _ => return None,
        };
        ((self.width, self.height) == (width, height)).then_some(ColorLayout {
            stride: self.row_length,
            top_down: !self.y_up,
            bgra,
        })
    }

    /// Copies `color` (bottom row first, `width` × `height`) into the caller's buffer.
    pub fn present(&self, color: &[Rgba8], width: usize, height: usize) {
        let bpp = self.format.bytes_per_pixel();
        let (w, h) = (width.min(self.width), height.min(self.height));
        // SAFETY: `new`'s contract: the memory is valid for this many bytes.
        let out = unsafe { std::slice::from_raw_parts_mut(self.ptr, self.row_length * self.height * bpp) };
        for y in 0..h {
            let out_row = if self.y_up { y } else { self.height - 1 - y };
            let dst = &mut out[out_row * self.row_length * bpp..][..w * bpp];
            let src = &color[y * width..][..w];
            for (p, d) in src.iter().zip(dst.chunks_exact_mut(bpp)) {
                self.format.write(*p, d);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_and_row_order() {
        let color = [[1, 2, 3, 4], [5, 6, 7, 8]]; // 1×2: bottom row then top row
        let mut mem = [0u8; 2 * 2 * 4]; // row_length 2
        let buf = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), ExternalFormat::Argb, 1, 2, 2, false) };
        buf.present(&color, 1, 2);
        assert_eq!(&mem[0..4], &[8, 5, 6, 7]); // top row first
        assert_eq!(&mem[8..12], &[4, 1, 2, 3]);
        assert_eq!(&mem[4..8], &[0; 4]); // padding untouched
        let mut m565 = [0u8; 2];
        let b = unsafe { ExternalBuffer::new(m565.as_mut_ptr(), ExternalFormat::Rgb565, 1, 1, 1, true) };
        b.present(&[[255, 0, 255, 255]], 1, 1);
        assert_eq!(u16::from_ne_bytes(m565), 0xF81F);
    }
}
