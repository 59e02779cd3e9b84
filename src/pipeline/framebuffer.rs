//! The framebuffer: colour buffers (front, and back when double buffered), depth and
//! stencil, stored as arrays of pixels.
//!
//! Layout: row-major, **bottom row first** (GL window coordinates: pixel (x, y) is at
//! index `y * width + x`, y = 0 at the bottom). Colour is RGBA8, one `[r, g, b, a]` per
//! pixel. Depth is an unsigned fixed-point value in `0 ..= 2^bits − 1` (GL 2.1 §2.11.1)
//! kept in a `u32` whatever the bit count (16, 24 or 32). Stencil is 8 bits. PNG export
//! and OSMesa's `Y_UP = 0` flip rows at the edge, never here. The optional accumulation
//! buffer holds four signed 16-bit normalized components per pixel.
//!
//! The front colour buffer is a [`ColorStorage`]: the framebuffer's own memory, or —
//! while an OSMesa-style caller buffer of exactly this layout is attached
//! ([`Framebuffer::attach_front`]) — the caller's memory itself, so rendering needs no
//! copy at flush points (DESIGN.md principle 9: once detached, never touched again).

use std::collections::TryReserveError;

/// The largest width or height a framebuffer may have (`GL_MAX_VIEWPORT_DIMS`).
pub const MAX_DIMENSION: usize = 16384;

pub type Rgba8 = [u8; 4];

/// Where a colour buffer's pixels live.
pub enum ColorStorage {
    /// The framebuffer's own memory.
    Owned(Vec<Rgba8>),
    /// Caller memory of `len` pixels, attached by [`Framebuffer::attach_front`] under
    /// its contract; the owned buffer waits in `spare` for the detach.
    Borrowed { ptr: *mut Rgba8, len: usize, spare: Vec<Rgba8> },
}

// SAFETY: borrowed memory is only touched by the context that owns the framebuffer,
// under its lock, and `attach_front`'s caller promised it stays valid while attached.
unsafe impl Send for ColorStorage {}
unsafe impl Sync for ColorStorage {}

impl std::ops::Deref for ColorStorage {
    type Target = [Rgba8];
    fn deref(&self) -> &[Rgba8] {
        match self {
            ColorStorage::Owned(v) => v,
            // SAFETY: `attach_front`'s contract: valid for `len` pixels while attached.
            ColorStorage::Borrowed { ptr, len, .. } => unsafe { std::slice::from_raw_parts(*ptr, *len) },
        }
    }
}

impl std::ops::DerefMut for ColorStorage {
    fn deref_mut(&mut self) -> &mut [Rgba8] {
        match self {
            ColorStorage::Owned(v) => v,
            // SAFETY: as for `deref`; `&mut self` makes this the only access.
            ColorStorage::Borrowed { ptr, len, .. } => unsafe { std::slice::from_raw_parts_mut(*ptr, *len) },
        }
    }
}

impl Clone for ColorStorage {
    /// A copy in owned memory.
    fn clone(&self) -> Self {
        ColorStorage::Owned(self.to_vec())
    }
}

impl std::fmt::Debug for ColorStorage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let kind = if matches!(self, ColorStorage::Owned(_)) { "owned" } else { "borrowed" };
        write!(f, "ColorStorage({kind}, {} pixels)", self.len())
    }
}

impl PartialEq for ColorStorage {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl PartialEq<Vec<Rgba8>> for ColorStorage {
    fn eq(&self, other: &Vec<Rgba8>) -> bool {
        **self == **other
    }
}

impl From<Vec<Rgba8>> for ColorStorage {
    fn from(v: Vec<Rgba8>) -> Self {
        ColorStorage::Owned(v)
    }
}

/// What a context asks of its framebuffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FramebufferConfig {
    pub width: usize,
    pub height: usize,
    /// 0, 16, 24 or 32.
    pub depth_bits: u8,
    /// 0 or 8.
    pub stencil_bits: u8,
    pub double_buffered: bool,
    /// 0, or 16: an accumulation buffer of four signed 16-bit components per pixel.
    pub accum_bits: u8,
}

/// Which colour buffer of a framebuffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorBufferId {
    Front,
    Back,
}

/// A depth buffer: `bits` of fixed-point depth per pixel.
#[derive(Debug, Clone)]
pub struct DepthBuffer {
    pub bits: u8,
    pub values: Vec<u32>,
}

impl DepthBuffer {
    /// The largest stored value, the image of window depth 1.0.
    pub fn max_value(&self) -> u32 {
        if self.bits >= 32 { u32::MAX } else { (1u32 << self.bits) - 1 }
    }

    /// Window depth in [0, 1] → fixed point, round to nearest (GL 2.1 §2.11.1).
    pub fn quantize(&self, depth: f64) -> u32 {
        quantize_depth(self.max_value(), depth)
    }

    /// All rows, for writing.
    pub fn rows(&mut self) -> DepthRows<'_> {
        DepthRows { max: self.max_value(), values: &mut self.values }
    }
}

/// `depth` in [0, 1] → fixed point of largest value `max`, round to nearest: + 0.5 and
/// truncation, no library call (this runs per fragment).
#[inline]
fn quantize_depth(max: u32, depth: f64) -> u32 {
    (depth.clamp(0.0, 1.0) * max as f64 + 0.5) as u32
}

/// Some rows of a depth buffer, for writing.
#[derive(Debug)]
pub struct DepthRows<'a> {
    /// The largest stored value (window depth 1.0).
    pub max: u32,
    pub values: &'a mut [u32],
}

impl DepthRows<'_> {
    #[inline]
    pub fn quantize(&self, depth: f64) -> u32 {
        quantize_depth(self.max, depth)
    }
}

/// What the fragment stage writes: rows `[y0, y0 + rows)` of a framebuffer's colour,
/// depth and stencil buffers, pixel (x, y) at index `(y − y0) · width + x` of each
/// slice. [`Framebuffer::target`] is the whole framebuffer; [`Framebuffer::bands`]
/// splits it into disjoint bands of rows, which different threads may write at once.
#[derive(Debug)]
pub struct RenderTarget<'a> {
    pub width: usize,
    pub y0: usize,
    pub front: &'a mut [Rgba8],
    pub back: Option<&'a mut [Rgba8]>,
    pub depth: Option<DepthRows<'a>>,
    pub stencil: Option<&'a mut [u8]>,
}

impl RenderTarget<'_> {
    /// The index of window pixel (x, y), which must lie in the target's rows.
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        debug_assert!(y >= self.y0 && x < self.width);
        (y - self.y0) * self.width + x
    }
}

#[derive(Debug, Clone)]
pub struct Framebuffer {
    config: FramebufferConfig,
    pub front: ColorStorage,
    pub back: Option<Vec<Rgba8>>,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<Vec<u8>>,
    /// The accumulation buffer (GL 2.1 §4.2.4): per pixel r, g, b, a as signed
    /// normalized 16-bit values (v / 32767 in [−1, 1]), as Mesa stores it.
    pub accum: Option<Vec<[i16; 4]>>,
}

fn zeroed<T: Copy>(len: usize, value: T) -> Result<Vec<T>, TryReserveError> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)?;
    v.resize(len, value);
    Ok(v)
}

impl Framebuffer {
    /// Allocates a framebuffer; fails (instead of aborting) if memory runs out. The
    /// caller has checked the dimensions against `MAX_DIMENSION` and the bit counts.
    pub fn new(config: FramebufferConfig) -> Result<Self, TryReserveError> {
        debug_assert!(config.width <= MAX_DIMENSION && config.height <= MAX_DIMENSION);
        debug_assert!(matches!(config.depth_bits, 0 | 16 | 24 | 32));
        debug_assert!(matches!(config.stencil_bits, 0 | 8));
        debug_assert!(matches!(config.accum_bits, 0 | 16));
        let len = config.width * config.height;
        Ok(Framebuffer {
            config,
            front: ColorStorage::Owned(zeroed(len, [0; 4])?),
            back: if config.double_buffered { Some(zeroed(len, [0; 4])?) } else { None },
            depth: if config.depth_bits > 0 {
                Some(DepthBuffer { bits: config.depth_bits, values: zeroed(len, 0)? })
            } else {
                None
            },
            stencil: if config.stencil_bits > 0 { Some(zeroed(len, 0)?) } else { None },
            accum: if config.accum_bits > 0 { Some(zeroed(len, [0; 4])?) } else { None },
        })
    }

    pub fn config(&self) -> FramebufferConfig {
        self.config
    }
    pub fn width(&self) -> usize {
        self.config.width
    }
    pub fn height(&self) -> usize {
        self.config.height
    }

    /// A colour buffer, if the framebuffer has it.
    pub fn color(&self, id: ColorBufferId) -> Option<&[Rgba8]> {
        match id {
            ColorBufferId::Front => Some(&*self.front),
            ColorBufferId::Back => self.back.as_deref(),
        }
    }

    pub fn color_mut(&mut self, id: ColorBufferId) -> Option<&mut [Rgba8]> {
        match id {
            ColorBufferId::Front => Some(&mut *self.front),
            ColorBufferId::Back => self.back.as_deref_mut(),
        }
    }

    /// The whole framebuffer as the fragment stage's target.
    pub fn target(&mut self) -> RenderTarget<'_> {
        let width = self.width();
        RenderTarget {
            width,
            y0: 0,
            front: &mut self.front,
            back: self.back.as_deref_mut(),
            depth: self.depth.as_mut().map(DepthBuffer::rows),
            stencil: self.stencil.as_deref_mut(),
        }
    }

    /// The framebuffer as bands of `rows` rows each (the last may be shorter), bottom
    /// band first: disjoint targets.
    pub fn bands(&mut self, rows: usize) -> Vec<RenderTarget<'_>> {
        let width = self.width();
        let chunk = rows.max(1) * width;
        if chunk == 0 {
            return Vec::new();
        }
        let mut back = self.back.as_deref_mut().map(|b| b.chunks_mut(chunk));
        let mut depth = self.depth.as_mut().map(|d| (d.max_value(), d.values.chunks_mut(chunk)));
        let mut stencil = self.stencil.as_deref_mut().map(|s| s.chunks_mut(chunk));
        let mut bands = Vec::with_capacity(self.front.len().div_ceil(chunk));
        for (i, front) in self.front.chunks_mut(chunk).enumerate() {
            bands.push(RenderTarget {
                width,
                y0: i * rows.max(1),
                front,
                back: back.as_mut().and_then(Iterator::next),
                depth: depth
                    .as_mut()
                    .and_then(|(max, d)| d.next().map(|values| DepthRows { max: *max, values })),
                stencil: stencil.as_mut().and_then(Iterator::next),
            });
        }
        bands
    }

    /// Makes the caller's memory at `ptr` the front colour buffer until
    /// [`Framebuffer::detach_front`] or the framebuffer is dropped. With `carry`, the
    /// framebuffer's image is first copied into it (the same buffer, bound again in
    /// this layout); without, the memory's own contents are the framebuffer's from now
    /// on (as Mesa's OSMesa binds a buffer). Only for a single-buffered framebuffer
    /// (front and back never exchange caller memory).
    ///
    /// # Safety
    /// `ptr` must be valid for reads and writes of `width × height` RGBA8 pixels, rows
    /// bottom-up with no padding, and not be accessed by anyone else during minigl
    /// calls, until it is detached.
    pub unsafe fn attach_front(&mut self, ptr: *mut Rgba8, carry: bool) {
        debug_assert!(self.back.is_none() && !ptr.is_null());
        self.detach_front(false);
        let len = self.width() * self.height();
        let ColorStorage::Owned(spare) = std::mem::replace(&mut self.front, ColorStorage::Owned(Vec::new()))
        else {
            unreachable!("detached above")
        };
        if carry {
            // SAFETY: the caller's contract: valid for `len` pixels.
            unsafe { std::slice::from_raw_parts_mut(ptr, len) }.copy_from_slice(&spare[..len]);
        }
        self.front = ColorStorage::Borrowed { ptr, len, spare };
    }

    /// Goes back to the framebuffer's own front buffer. With `keep`, the image in the
    /// caller's memory (still bound, in another layout) is copied into it first;
    /// without, the caller's memory is not read again (it may already be freed) and the
    /// own buffer holds what it held before the attach.
    pub fn detach_front(&mut self, keep: bool) {
        if let ColorStorage::Borrowed { ptr, len, spare } = &mut self.front {
            if keep {
                // SAFETY: still attached: `attach_front`'s contract holds.
                spare.copy_from_slice(unsafe { std::slice::from_raw_parts(*ptr, *len) });
            }
            self.front = ColorStorage::Owned(std::mem::take(spare));
        }
    }

    /// Whether the front buffer is caller memory.
    pub fn front_is_attached(&self) -> bool {
        matches!(self.front, ColorStorage::Borrowed { .. })
    }

    /// Presents the back buffer: front and back exchange (the new back buffer's contents
    /// are undefined by GL; here they are the old front's). No-op when single buffered.
    pub fn swap(&mut self) {
        if let (Some(back), ColorStorage::Owned(front)) = (self.back.as_mut(), &mut self.front) {
            std::mem::swap(front, back);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(depth_bits: u8) -> FramebufferConfig {
        FramebufferConfig {
            width: 4,
            height: 2,
            depth_bits,
            stencil_bits: 8,
            double_buffered: true,
            accum_bits: 0,
        }
    }

    #[test]
    fn allocates_the_buffers_asked_for() {
        let fb = Framebuffer::new(config(24)).unwrap();
        assert_eq!(fb.front.len(), 8);
        assert!(fb.back.is_some() && fb.stencil.is_some());
        assert_eq!(fb.depth.as_ref().unwrap().max_value(), 0xFF_FFFF);
    }

    #[test]
    fn depth_quantizes_to_nearest() {
        let fb = Framebuffer::new(config(16)).unwrap();
        let d = fb.depth.as_ref().unwrap();
        assert_eq!(d.quantize(1.0), 0xFFFF);
        assert_eq!(d.quantize(0.5), 32768); // 32767.5 rounds up
        assert_eq!(d.quantize(-3.0), 0);
        let fb32 = Framebuffer::new(config(32)).unwrap();
        assert_eq!(fb32.depth.as_ref().unwrap().quantize(1.0), u32::MAX);
    }

    #[test]
    fn swap_exchanges_front_and_back() {
        let mut fb = Framebuffer::new(config(0)).unwrap();
        fb.back.as_mut().unwrap()[0] = [1, 2, 3, 4];
        fb.swap();
        assert_eq!(fb.front[0], [1, 2, 3, 4]);
    }
}
