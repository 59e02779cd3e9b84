//! The framebuffer: colour buffers (front, and back when double buffered), depth and
//! stencil, stored as arrays of pixels.
//!
//! Layout: row-major, **bottom row first** (GL window coordinates: pixel (x, y) is at
//! index `y * width + x`, y = 0 at the bottom). Colour is RGBA8, one `[r, g, b, a]` per
//! pixel. Depth and stencil share one `u32` word per pixel ([`DepthStencil`]), as
//! llvmpipe stores them (`Z24_UNORM_S8_UINT`): depth, an unsigned fixed-point value in
//! `0 ..= 2^bits − 1` (GL 2.1 §2.11.1, 16, 24 or 32 bits), in the low bits, and the 8
//! stencil bits in the top byte; so a clear of both is one pass and a fragment loads one
//! word. (A 32-bit depth buffer leaves no room: with stencil, depth has 24 bits.) PNG
//! export and OSMesa's `Y_UP = 0` flip rows at the edge, never here. The optional
//! accumulation buffer holds four signed 16-bit normalized components per pixel.
//!
//! The front colour buffer is a [`ColorStorage`]: the framebuffer's own memory, or —
//! while an OSMesa-style caller buffer is attached ([`Framebuffer::attach_front`]) —
//! the caller's memory itself, so rendering needs no copy at flush points (DESIGN.md
//! principle 9: once detached, never touched again). Caller memory has its own
//! [`ColorLayout`]: rows `stride` pixels apart (`OSMESA_ROW_LENGTH`), the top row first
//! when `top_down` (`OSMESA_Y_UP` = 0), bytes B, G, R, A when `bgra`. Everything that
//! touches colour goes through the layout: [`ColorRows`] (writing, by the fragment
//! stage, clears and accumulation) and [`ColorImage`] (reading) address window row `y`
//! at [`ColorLayout::row_start`] and convert pixels between GL's R, G, B, A and memory
//! order with [`ColorLayout::swizzle`]. The framebuffer's own buffers are always
//! [`ColorLayout::packed`]: R, G, B, A, bottom row first, `width` pixels per row.

use std::collections::TryReserveError;

/// The largest width or height a framebuffer may have (`GL_MAX_VIEWPORT_DIMS`).
pub const MAX_DIMENSION: usize = 16384;

pub type Rgba8 = [u8; 4];

/// Where a colour buffer's pixels live.
pub enum ColorStorage {
    /// The framebuffer's own memory.
    Owned(Vec<Rgba8>),
    /// Caller memory of `len` pixels in the framebuffer's `front_layout`, attached by
    /// [`Framebuffer::attach_front`] under its contract; the owned buffer waits in
    /// `spare` for the detach.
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

/// How a colour buffer's pixels sit in memory (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ColorLayout {
    /// Pixels from the start of one row to the start of the next (≥ the width).
    pub stride: usize,
    /// The first row in memory is the top row.
    pub top_down: bool,
    /// Each pixel's bytes are B, G, R, A (else R, G, B, A).
    pub bgra: bool,
}

impl ColorLayout {
    /// R, G, B, A, bottom row first, rows `width` pixels apart: the framebuffer's own.
    pub fn packed(width: usize) -> Self {
        ColorLayout { stride: width, top_down: false, bgra: false }
    }

    /// Where window row `y` (counted from the bottom) of a buffer of `rows` rows starts.
    #[inline(always)]
    pub fn row_start(&self, y: usize, rows: usize) -> usize {
        debug_assert!(y < rows);
        (if self.top_down { rows - 1 - y } else { y }) * self.stride
    }

    /// A pixel from GL's R, G, B, A to memory order, or back (the same exchange).
    #[inline(always)]
    pub fn swizzle(&self, p: Rgba8) -> Rgba8 {
        if self.bgra { [p[2], p[1], p[0], p[3]] } else { p }
    }

    /// [`ColorLayout::swizzle`] on a pixel (or a mask of its bytes) seen as a `u32`.
    #[inline(always)]
    pub fn swizzle_word(&self, w: u32) -> u32 {
        u32::from_ne_bytes(self.swizzle(w.to_ne_bytes()))
    }
}

/// Some rows of a colour buffer, for writing: window rows `y0 .. y0 + rows` of the
/// buffer they belong to (the caller keeps `y0`), in `pixels` in the order and with the
/// stride of `layout`; row `r` (counted from the lowest) starts at [`ColorRows::row_start`].
#[derive(Debug)]
pub struct ColorRows<'a> {
    pub pixels: &'a mut [Rgba8],
    pub layout: ColorLayout,
    pub width: usize,
    pub rows: usize,
}

impl ColorRows<'_> {
    #[inline(always)]
    pub fn row_start(&self, r: usize) -> usize {
        self.layout.row_start(r, self.rows)
    }

    /// The index of pixel `x` of row `r`.
    #[inline(always)]
    pub fn index(&self, x: usize, r: usize) -> usize {
        debug_assert!(x < self.width);
        self.row_start(r) + x
    }

    /// Row `r`'s `width` pixels, in memory order.
    #[inline]
    pub fn row_mut(&mut self, r: usize) -> &mut [Rgba8] {
        let start = self.row_start(r);
        &mut self.pixels[start..start + self.width]
    }

    /// The pixel at `x` of row `r`, as R, G, B, A.
    #[inline]
    pub fn get(&self, x: usize, r: usize) -> Rgba8 {
        self.layout.swizzle(self.pixels[self.index(x, r)])
    }

    /// Sets the pixel at `x` of row `r` to the R, G, B, A value `p`.
    #[inline]
    pub fn set(&mut self, x: usize, r: usize, p: Rgba8) {
        let i = self.index(x, r);
        self.pixels[i] = self.layout.swizzle(p);
    }
}

/// A whole colour buffer, for reading (the module docs on its layout).
#[derive(Debug, Clone, Copy)]
pub struct ColorImage<'a> {
    pub pixels: &'a [Rgba8],
    pub layout: ColorLayout,
    pub width: usize,
    pub height: usize,
}

impl<'a> ColorImage<'a> {
    /// Window row `y`'s `width` pixels, in memory order.
    #[inline]
    pub fn row(&self, y: usize) -> &'a [Rgba8] {
        let start = self.layout.row_start(y, self.height);
        &self.pixels[start..start + self.width]
    }

    /// The pixel at (x, y), as R, G, B, A.
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> Rgba8 {
        self.layout.swizzle(self.row(y)[x])
    }

    /// Appends pixels `xs` of window row `y` to `out`, as R, G, B, A.
    pub fn extend_row(&self, y: usize, xs: std::ops::Range<usize>, out: &mut Vec<Rgba8>) {
        let row = &self.row(y)[xs];
        if self.layout.bgra {
            out.extend(row.iter().map(|&p| self.layout.swizzle(p)));
        } else {
            out.extend_from_slice(row);
        }
    }

    /// Whether the pixels are [`ColorLayout::packed`]: `pixels[y * width + x]` is (x, y).
    pub fn is_packed(&self) -> bool {
        self.layout == ColorLayout::packed(self.width)
    }
}

/// Copies every pixel of `from` to `to` (the same size), converting between layouts.
fn copy_color(from: ColorImage<'_>, to: &mut ColorRows<'_>) {
    debug_assert!((from.width, from.height) == (to.width, to.rows));
    for y in 0..from.height {
        let (src, swap) = (from.row(y), from.layout.bgra != to.layout.bgra);
        let dst = to.row_mut(y);
        if swap {
            for (d, s) in dst.iter_mut().zip(src) {
                *d = [s[2], s[1], s[0], s[3]];
            }
        } else {
            dst.copy_from_slice(src);
        }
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

/// Where the stencil value sits in a [`DepthStencil`] word.
pub const STENCIL_SHIFT: u32 = 24;

/// The depth and stencil buffers: one word per pixel, depth in its low `depth_bits`
/// bits, stencil (if any) in its top 8 bits (the module docs).
#[derive(Debug, Clone)]
pub struct DepthStencil {
    /// Bits of depth: 0 (stencil only), 16, 24, or 32 (then no stencil).
    pub depth_bits: u8,
    pub has_stencil: bool,
    pub words: Vec<u32>,
}

/// The largest depth value of `bits` bits, the image of window depth 1.0: also the mask
/// of the depth bits in a word.
fn depth_max(bits: u8) -> u32 {
    if bits >= 32 { u32::MAX } else { (1u32 << bits) - 1 }
}

impl DepthStencil {
    pub fn has_depth(&self) -> bool {
        self.depth_bits > 0
    }

    /// The largest stored depth, the image of window depth 1.0 (the depth bits' mask).
    pub fn max_value(&self) -> u32 {
        depth_max(self.depth_bits)
    }

    /// Window depth in [0, 1] → fixed point, round to nearest (GL 2.1 §2.11.1).
    pub fn quantize(&self, depth: f64) -> u32 {
        quantize_depth(self.max_value(), depth)
    }

    /// The depth of word `i`.
    pub fn depth(&self, i: usize) -> u32 {
        self.words[i] & self.max_value()
    }

    /// The stencil value of word `i`.
    pub fn stencil(&self, i: usize) -> u8 {
        (self.words[i] >> STENCIL_SHIFT) as u8
    }

    /// Every pixel's depth (for tests and tools).
    pub fn depths(&self) -> Vec<u32> {
        (0..self.words.len()).map(|i| self.depth(i)).collect()
    }

    /// Every pixel's stencil value (for tests and tools).
    pub fn stencils(&self) -> Vec<u8> {
        (0..self.words.len()).map(|i| self.stencil(i)).collect()
    }

    /// All rows, for writing.
    pub fn rows(&mut self) -> DepthStencilRows<'_> {
        DepthStencilRows { max: self.max_value(), has_stencil: self.has_stencil, words: &mut self.words }
    }
}

/// `depth` in [0, 1] → fixed point of largest value `max`, round to nearest: + 0.5 and
/// truncation, no library call (this runs per fragment).
#[inline]
fn quantize_depth(max: u32, depth: f64) -> u32 {
    (depth.clamp(0.0, 1.0) * max as f64 + 0.5) as u32
}

/// Some rows of a [`DepthStencil`] buffer, for writing.
#[derive(Debug)]
pub struct DepthStencilRows<'a> {
    /// The largest stored depth (window depth 1.0), the mask of the depth bits; 0
    /// without depth.
    pub max: u32,
    pub has_stencil: bool,
    pub words: &'a mut [u32],
}

impl DepthStencilRows<'_> {
    #[inline]
    pub fn quantize(&self, depth: f64) -> u32 {
        quantize_depth(self.max, depth)
    }

    pub fn has_depth(&self) -> bool {
        self.max != 0
    }
}

/// What the fragment stage writes: rows `[y0, y0 + rows)` of a framebuffer's colour
/// and depth-stencil buffers: pixel (x, y) of the depth-stencil slice at index
/// `(y − y0) · width + x` ([`RenderTarget::index`]), of a colour buffer at its
/// layout's place for row `y − y0` ([`ColorRows::index`]). [`Framebuffer::target`] is
/// the whole framebuffer; [`Framebuffer::bands`] splits it into disjoint bands of
/// rows, which different threads may write at once.
#[derive(Debug)]
pub struct RenderTarget<'a> {
    pub width: usize,
    pub y0: usize,
    pub front: ColorRows<'a>,
    pub back: Option<ColorRows<'a>>,
    pub depth_stencil: Option<DepthStencilRows<'a>>,
}

impl RenderTarget<'_> {
    /// The depth-stencil index of window pixel (x, y), which must lie in the target's
    /// rows.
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
    /// The front buffer's layout: packed, unless caller memory is attached.
    front_layout: ColorLayout,
    pub back: Option<Vec<Rgba8>>,
    /// Depth and stencil, when the framebuffer has either.
    pub depth_stencil: Option<DepthStencil>,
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
    /// Depth and stencil share a word per pixel: 32 bits of depth asked with stencil
    /// become 24 (Mesa's choice too), which [`Framebuffer::config`] then reports.
    pub fn new(mut config: FramebufferConfig) -> Result<Self, TryReserveError> {
        debug_assert!(config.width <= MAX_DIMENSION && config.height <= MAX_DIMENSION);
        debug_assert!(matches!(config.depth_bits, 0 | 16 | 24 | 32));
        debug_assert!(matches!(config.stencil_bits, 0 | 8));
        debug_assert!(matches!(config.accum_bits, 0 | 16));
        if config.stencil_bits > 0 {
            config.depth_bits = config.depth_bits.min(24);
        }
        let len = config.width * config.height;
        Ok(Framebuffer {
            config,
            front: ColorStorage::Owned(zeroed(len, [0; 4])?),
            front_layout: ColorLayout::packed(config.width),
            back: if config.double_buffered { Some(zeroed(len, [0; 4])?) } else { None },
            depth_stencil: if config.depth_bits > 0 || config.stencil_bits > 0 {
                Some(DepthStencil {
                    depth_bits: config.depth_bits,
                    has_stencil: config.stencil_bits > 0,
                    words: zeroed(len, 0)?,
                })
            } else {
                None
            },
            accum: if config.accum_bits > 0 { Some(zeroed(len, [0; 4])?) } else { None },
        })
    }

    pub fn config(&self) -> FramebufferConfig {
        self.config
    }

    /// Whether the framebuffer has a depth buffer.
    pub fn has_depth(&self) -> bool {
        self.depth_stencil.as_ref().is_some_and(DepthStencil::has_depth)
    }

    /// Whether the framebuffer has a stencil buffer.
    pub fn has_stencil(&self) -> bool {
        self.depth_stencil.as_ref().is_some_and(|d| d.has_stencil)
    }
    pub fn width(&self) -> usize {
        self.config.width
    }
    pub fn height(&self) -> usize {
        self.config.height
    }

    /// The front buffer's layout.
    pub fn front_layout(&self) -> ColorLayout {
        self.front_layout
    }

    /// A colour buffer, if the framebuffer has it.
    pub fn color(&self, id: ColorBufferId) -> Option<ColorImage<'_>> {
        let (width, height) = (self.width(), self.height());
        let (pixels, layout) = match id {
            ColorBufferId::Front => (&*self.front, self.front_layout),
            ColorBufferId::Back => (self.back.as_deref()?, ColorLayout::packed(width)),
        };
        Some(ColorImage { pixels, layout, width, height })
    }

    /// A colour buffer's rows, for writing, if the framebuffer has it.
    pub fn color_mut(&mut self, id: ColorBufferId) -> Option<ColorRows<'_>> {
        let (width, rows) = (self.width(), self.height());
        let (pixels, layout) = match id {
            ColorBufferId::Front => (&mut *self.front, self.front_layout),
            ColorBufferId::Back => (self.back.as_deref_mut()?, ColorLayout::packed(width)),
        };
        Some(ColorRows { pixels, layout, width, rows })
    }

    /// The whole framebuffer as the fragment stage's target.
    pub fn target(&mut self) -> RenderTarget<'_> {
        let (width, rows) = (self.width(), self.height());
        let packed = ColorLayout::packed(width);
        RenderTarget {
            width,
            y0: 0,
            front: ColorRows { pixels: &mut self.front, layout: self.front_layout, width, rows },
            back: self.back.as_deref_mut().map(|pixels| ColorRows { pixels, layout: packed, width, rows }),
            depth_stencil: self.depth_stencil.as_mut().map(DepthStencil::rows),
        }
    }

    /// The framebuffer as bands of `rows` rows each (the last may be shorter), bottom
    /// band first: disjoint targets.
    pub fn bands(&mut self, rows: usize) -> Vec<RenderTarget<'_>> {
        let (width, height, rows) = (self.width(), self.height(), rows.max(1));
        let chunk = rows * width;
        if chunk == 0 || height == 0 {
            return Vec::new();
        }
        let band_rows = |i: usize| rows.min(height - i * rows);
        let layout = self.front_layout;
        // The front buffer's bands in window order: from the end of memory when its
        // rows run top-down. Each band of `rows` rows holds `rows · stride` pixels.
        let front_chunk = rows * layout.stride;
        let mut front: Box<dyn Iterator<Item = &mut [Rgba8]>> = if layout.top_down {
            Box::new(self.front.rchunks_mut(front_chunk))
        } else {
            Box::new(self.front.chunks_mut(front_chunk))
        };
        let mut back = self.back.as_deref_mut().map(|b| b.chunks_mut(chunk));
        let mut depth_stencil =
            self.depth_stencil.as_mut().map(|d| (d.max_value(), d.has_stencil, d.words.chunks_mut(chunk)));
        let count = height.div_ceil(rows);
        let mut bands = Vec::with_capacity(count);
        for i in 0..count {
            let Some(pixels) = front.next() else { break };
            bands.push(RenderTarget {
                width,
                y0: i * rows,
                front: ColorRows { pixels, layout, width, rows: band_rows(i) },
                back: back.as_mut().and_then(Iterator::next).map(|pixels| ColorRows {
                    pixels,
                    layout: ColorLayout::packed(width),
                    width,
                    rows: band_rows(i),
                }),
                depth_stencil: depth_stencil.as_mut().and_then(|(max, has_stencil, d)| {
                    d.next().map(|words| DepthStencilRows { max: *max, has_stencil: *has_stencil, words })
                }),
            });
        }
        bands
    }

    /// Makes the caller's memory at `ptr`, laid out as `layout` says, the front colour
    /// buffer until [`Framebuffer::detach_front`] or the framebuffer is dropped. With
    /// `carry`, the framebuffer's image is first copied into it (the same buffer, bound
    /// again in this layout); without, the memory's own contents are the framebuffer's
    /// from now on (as Mesa's OSMesa binds a buffer). Only for a single-buffered
    /// framebuffer (front and back never exchange caller memory). Pixels between the end
    /// of a row and the start of the next (`stride` > width) are never touched.
    ///
    /// # Safety
    /// `ptr` must be valid for reads and writes of `layout.stride × height` RGBA8
    /// pixels (`layout.stride ≥ width`), and not be accessed by anyone else during
    /// minigl calls, until it is detached.
    pub unsafe fn attach_front(&mut self, ptr: *mut Rgba8, layout: ColorLayout, carry: bool) {
        debug_assert!(self.back.is_none() && !ptr.is_null() && layout.stride >= self.width());
        self.detach_front(false);
        let (width, height) = (self.width(), self.height());
        let len = layout.stride * height;
        let ColorStorage::Owned(spare) = std::mem::replace(&mut self.front, ColorStorage::Owned(Vec::new()))
        else {
            unreachable!("detached above")
        };
        if carry {
            // SAFETY: the caller's contract: valid for `len` pixels.
            let pixels = unsafe { std::slice::from_raw_parts_mut(ptr, len) };
            let from = ColorImage { pixels: &spare, layout: self.front_layout, width, height };
            copy_color(from, &mut ColorRows { pixels, layout, width, rows: height });
        }
        self.front = ColorStorage::Borrowed { ptr, len, spare };
        self.front_layout = layout;
    }

    /// Goes back to the framebuffer's own front buffer. With `keep`, the image in the
    /// caller's memory (still bound, in another layout) is copied into it first;
    /// without, the caller's memory is not read again (it may already be freed) and the
    /// own buffer holds what it held before the attach.
    pub fn detach_front(&mut self, keep: bool) {
        let (width, height) = (self.width(), self.height());
        let packed = ColorLayout::packed(width);
        if let ColorStorage::Borrowed { ptr, len, spare } = &mut self.front {
            if keep {
                // SAFETY: still attached: `attach_front`'s contract holds.
                let pixels = unsafe { std::slice::from_raw_parts(*ptr, *len) };
                let from = ColorImage { pixels, layout: self.front_layout, width, height };
                copy_color(from, &mut ColorRows { pixels: spare, layout: packed, width, rows: height });
            }
            self.front = ColorStorage::Owned(std::mem::take(spare));
            self.front_layout = packed;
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
        assert!(fb.back.is_some() && fb.has_stencil() && fb.has_depth());
        assert_eq!(fb.depth_stencil.as_ref().unwrap().max_value(), 0xFF_FFFF);
        // 32 depth bits leave no room for the stencil byte: 24 it is.
        let fb = Framebuffer::new(config(32)).unwrap();
        assert_eq!((fb.config().depth_bits, fb.depth_stencil.as_ref().unwrap().max_value()), (24, 0xFF_FFFF));
        let fb = Framebuffer::new(FramebufferConfig { stencil_bits: 0, ..config(32) }).unwrap();
        assert_eq!(fb.depth_stencil.as_ref().unwrap().max_value(), u32::MAX);
        let fb = Framebuffer::new(config(0)).unwrap();
        assert!(fb.has_stencil() && !fb.has_depth());
    }

    #[test]
    fn depth_quantizes_to_nearest() {
        let fb = Framebuffer::new(config(16)).unwrap();
        let d = fb.depth_stencil.as_ref().unwrap();
        assert_eq!(d.quantize(1.0), 0xFFFF);
        assert_eq!(d.quantize(0.5), 32768); // 32767.5 rounds up
        assert_eq!(d.quantize(-3.0), 0);
        let fb32 = Framebuffer::new(FramebufferConfig { stencil_bits: 0, ..config(32) }).unwrap();
        assert_eq!(fb32.depth_stencil.as_ref().unwrap().quantize(1.0), u32::MAX);
    }

    #[test]
    fn swap_exchanges_front_and_back() {
        let mut fb = Framebuffer::new(config(0)).unwrap();
        fb.back.as_mut().unwrap()[0] = [1, 2, 3, 4];
        fb.swap();
        assert_eq!(fb.front[0], [1, 2, 3, 4]);
    }
}
