//! Polygon rasterization state (GL 2.1 §3.5): `glFrontFace` and `glCullFace` (§3.5.1),
//! `glPolygonStipple` (§3.5.2) and `glGetPolygonStipple` (§6.1.5), `glPolygonMode`
//! (§3.5.4), `glPolygonOffset` (§3.5.5); their queries; and the per-draw resolution of
//! that state into the pipeline's [`PolygonSetup`].
//!
//! The stipple pattern travels as a 32 × 32 `GL_COLOR_INDEX` / `GL_BITMAP` image would
//! (§3.5.2: "as if by DrawPixels"; §6.1.5: "as if by ReadPixels"): the pixel layout of
//! `crate::pixel` under the `GL_UNPACK_*` modes (alignment, row length, skips,
//! `LSB_FIRST`) going in, the `GL_PACK_*` modes coming out, from or into the buffer
//! bound to `GL_PIXEL_UNPACK_BUFFER` / `GL_PIXEL_PACK_BUFFER` when one is (§4.3.5).
//! Bit i of row j of that image is the pattern's bit at (i, j), row 0 the bottom row.

use super::Gl;
use super::StateValue;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::buffer::Buffer;
use crate::objects::list::Command;
use crate::objects::lock;
use crate::pipeline::setup::{PolygonOffset, PolygonSetup, min_resolvable_difference};
use crate::pixel::{PixelFormat, PixelFormatType, PixelLayout, PixelType};
use crate::state::Cap;
use crate::state::PixelStoreModes;
use crate::state::polygon::{CullFaceMode, FrontFace, PolygonMode, STIPPLE_SIZE};
use crate::types::*;
use std::sync::Arc;

impl TryFrom<GLenum> for FrontFace {
    type Error = GLenum;
    fn try_from(mode: GLenum) -> Result<Self, GLenum> {
        match mode {
            gl::CW => Ok(FrontFace::Cw),
            gl::CCW => Ok(FrontFace::Ccw),
            other => Err(other),
        }
    }
}

impl TryFrom<GLenum> for CullFaceMode {
    type Error = GLenum;
    fn try_from(mode: GLenum) -> Result<Self, GLenum> {
        match mode {
            gl::FRONT => Ok(CullFaceMode::Front),
            gl::BACK => Ok(CullFaceMode::Back),
            gl::FRONT_AND_BACK => Ok(CullFaceMode::FrontAndBack),
            other => Err(other),
        }
    }
}

impl TryFrom<GLenum> for PolygonMode {
    type Error = GLenum;
    fn try_from(mode: GLenum) -> Result<Self, GLenum> {
        match mode {
            gl::POINT => Ok(PolygonMode::Point),
            gl::LINE => Ok(PolygonMode::Line),
            gl::FILL => Ok(PolygonMode::Fill),
            other => Err(other),
        }
    }
}

fn polygon_mode_enum(mode: PolygonMode) -> GLenum {
    match mode {
        PolygonMode::Point => gl::POINT,
        PolygonMode::Line => gl::LINE,
        PolygonMode::Fill => gl::FILL,
    }
}

/// The layout of the 32 × 32 stipple bitmap in client memory under `modes`.
fn stipple_layout(call: &'static str, modes: &PixelStoreModes) -> GlResult<PixelLayout> {
    let bitmap = PixelFormatType::new(PixelFormat::ColorIndex, PixelType::Bitmap).expect("an index bitmap");
    PixelLayout::new(bitmap, STIPPLE_SIZE, STIPPLE_SIZE, modes)
        .map_err(|_| GlError::invalid_value(call, "the pixel store modes address more memory than exists"))
}

/// Reads the pattern from `bytes` (at least `layout.extent()` of them).
fn unpack_stipple(layout: &PixelLayout, bytes: &[u8]) -> [u32; STIPPLE_SIZE] {
    std::array::from_fn(|y| {
        (0..STIPPLE_SIZE).fold(0u32, |row, x| {
            let (offset, mask) = layout.bit(x, y);
            row | (((bytes[offset] & mask != 0) as u32) << x)
        })
    })
}

/// Writes the pattern into `out` (at least `layout.extent()` bytes) in whole bytes: the
/// bits of a touched byte that lie outside the pattern become 0 (as Mesa's bitmap
/// packing leaves them).
fn pack_stipple(layout: &PixelLayout, rows: &[u32; STIPPLE_SIZE], out: &mut [u8]) {
    for (y, row) in rows.iter().enumerate() {
        for x in 0..STIPPLE_SIZE {
            out[layout.bit(x, y).0] = 0;
        }
        for x in (0..STIPPLE_SIZE).filter(|x| row >> x & 1 != 0) {
            let (offset, mask) = layout.bit(x, y);
            out[offset] |= mask;
        }
    }
}

/// Runs `f` on bytes `offset..offset + extent` of a pixel buffer object's store, or
/// fails as GL 2.1 §4.3.5 says: the buffer is mapped, or the range passes its end.
fn with_buffer_range<R>(
    call: &'static str,
    buffer: &Arc<Buffer>,
    offset: usize,
    extent: usize,
    f: impl FnOnce(&mut [u8]) -> R,
) -> GlResult<R> {
    // Lock order: the context's state (held by the caller), then the object.
    let mut store = lock(&buffer.store);
    if store.mapped {
        return Err(GlError::invalid_operation(call, "the pixel buffer object is mapped"));
    }
    let size = store.data.len();
    match offset.checked_add(extent).filter(|&end| end <= size) {
        Some(end) => Ok(f(&mut store.data[offset..end])),
        None => Err(GlError::invalid_operation(
            call,
            format!("the transfer needs bytes {offset}..{offset}+{extent} of a {size}-byte buffer"),
        )),
    }
}

impl Gl {
    /// The value of `pname` if it names state of this area.
    pub(crate) fn query_polygon_raster(&self, pname: GLenum) -> Option<StateValue> {
        let p = &self.state.polygon;
        Some(match pname {
            gl::FRONT_FACE => StateValue::enumerant(match p.front_face {
                FrontFace::Cw => gl::CW,
                FrontFace::Ccw => gl::CCW,
            }),
            gl::CULL_FACE_MODE => StateValue::enumerant(match p.cull_face_mode {
                CullFaceMode::Front => gl::FRONT,
                CullFaceMode::Back => gl::BACK,
                CullFaceMode::FrontAndBack => gl::FRONT_AND_BACK,
            }),
            // Two values: the front face's mode, then the back face's (table 6.14).
            gl::POLYGON_MODE => StateValue::integers(&p.mode.map(|m| polygon_mode_enum(m) as i64)),
            gl::POLYGON_OFFSET_FACTOR => StateValue::floats(&[p.offset_factor as f64]),
            gl::POLYGON_OFFSET_UNITS => StateValue::floats(&[p.offset_units as f64]),
            _ => return None,
        })
    }

    /// The polygon state of the next draw, as set-up uses it (no enums, no locks).
    pub(crate) fn polygon_setup(&self) -> PolygonSetup {
        let s = &self.state;
        let (p, e) = (&s.polygon, &s.enables);
        let r = min_resolvable_difference(self.fb.config().depth_bits);
        PolygonSetup {
            front_ccw: p.front_face == FrontFace::Ccw,
            cull: if e.get(Cap::CullFace) { p.cull_face_mode.faces() } else { [false; 2] },
            mode: p.mode,
            offset: PolygonOffset {
                factor: p.offset_factor,
                units: (p.offset_units as f64 * r) as f32,
                enabled: [
                    e.get(Cap::PolygonOffsetPoint),
                    e.get(Cap::PolygonOffsetLine),
                    e.get(Cap::PolygonOffsetFill),
                ],
            },
            stipple: e.get(Cap::PolygonStipple).then_some(s.polygon_stipple.rows),
        }
    }

    pub fn front_face(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::FrontFace(mode));
        }
        if self.reject_in_begin_end("glFrontFace") {
            return;
        }
        match FrontFace::try_from(mode) {
            Ok(f) => self.state.polygon.front_face = f,
            Err(m) => self.errors.record(GlError::invalid_enum("glFrontFace", "mode", m)),
        }
    }

    pub fn cull_face(&mut self, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::CullFace(mode));
        }
        if self.reject_in_begin_end("glCullFace") {
            return;
        }
        match CullFaceMode::try_from(mode) {
            Ok(m) => self.state.polygon.cull_face_mode = m,
            Err(m) => self.errors.record(GlError::invalid_enum("glCullFace", "mode", m)),
        }
    }

    /// `glPolygonMode`: `face` is `GL_FRONT`, `GL_BACK` or `GL_FRONT_AND_BACK`.
    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        if self.lists.recording {
            return self.compile(Command::PolygonMode(face, mode));
        }
        if self.reject_in_begin_end("glPolygonMode") {
            return;
        }
        let r = (|| {
            // Mesa checks the mode first; both are GL_INVALID_ENUM.
            let mode =
                PolygonMode::try_from(mode).map_err(|m| GlError::invalid_enum("glPolygonMode", "mode", m))?;
            let faces = match face {
                gl::FRONT => 0..1,
                gl::BACK => 1..2,
                gl::FRONT_AND_BACK => 0..2,
                other => return Err(GlError::invalid_enum("glPolygonMode", "face", other)),
            };
            self.state.polygon.mode[faces].fill(mode);
            Ok(())
        })();
        self.record(r)
    }

    pub fn polygon_offset(&mut self, factor: GLfloat, units: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::PolygonOffset(factor, units));
        }
        if self.reject_in_begin_end("glPolygonOffset") {
            return;
        }
        self.state.polygon.offset_factor = factor;
        self.state.polygon.offset_units = units;
    }

    /// `glPolygonStipple` from client memory, for Rust callers: `mask` holds the 32 × 32
    /// bitmap as the unpack modes lay it out (the `GL_PIXEL_UNPACK_BUFFER` binding is not
    /// consulted; see [`polygon_stipple_from_unpack_buffer`](Self::polygon_stipple_from_unpack_buffer)).
    /// A `mask` shorter than the layout's extent is `GL_INVALID_OPERATION`, nothing read.
    pub fn polygon_stipple(&mut self, mask: &[u8]) {
        const CALL: &str = "glPolygonStipple";
        if self.lists.recording {
            let extent = stipple_layout(CALL, &self.state.pixel_store.unpack).map_or(0, |l| l.extent());
            let pixels =
                self.capture_pixels(CALL, crate::api::pixel_rect::UnpackSource::Client(mask), extent);
            return self.compile(Command::PolygonStipple(Box::new(pixels)));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = stipple_layout(CALL, &self.state.pixel_store.unpack).and_then(|layout| {
            if mask.len() < layout.extent() {
                return Err(GlError::invalid_operation(
                    CALL,
                    format!(
                        "the pattern holds {} bytes; the unpack modes need {}",
                        mask.len(),
                        layout.extent()
                    ),
                ));
            }
            self.state.polygon_stipple.rows = unpack_stipple(&layout, mask);
            Ok(())
        });
        self.record(r)
    }

    /// `glPolygonStipple` from the buffer bound to `GL_PIXEL_UNPACK_BUFFER`, at byte
    /// `offset` (GL 2.1 §4.3.5): `GL_INVALID_OPERATION` without a bound buffer, with a
    /// mapped one, or if the reads pass the end of its store.
    pub fn polygon_stipple_from_unpack_buffer(&mut self, offset: usize) {
        const CALL: &str = "glPolygonStipple";
        if self.lists.recording {
            let extent = stipple_layout(CALL, &self.state.pixel_store.unpack).map_or(0, |l| l.extent());
            let pixels =
                self.capture_pixels(CALL, crate::api::pixel_rect::UnpackSource::Buffer(offset), extent);
            return self.compile(Command::PolygonStipple(Box::new(pixels)));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let layout = stipple_layout(CALL, &self.state.pixel_store.unpack)?;
            let Some(buffer) = self.state.buffers.pixel_unpack.clone() else {
                return Err(GlError::invalid_operation(CALL, "no buffer is bound to GL_PIXEL_UNPACK_BUFFER"));
            };
            let rows = with_buffer_range(CALL, &buffer, offset, layout.extent(), |bytes| {
                unpack_stipple(&layout, bytes)
            })?;
            self.state.polygon_stipple.rows = rows;
            Ok(())
        })();
        self.record(r)
    }

    /// `glPolygonStipple` as the C API has it: with a buffer bound to
    /// `GL_PIXEL_UNPACK_BUFFER`, `mask` is a byte offset into it; otherwise client memory,
    /// of which exactly the extent the unpack modes imply is read. A null `mask` there is
    /// `GL_INVALID_VALUE` (Mesa ignores the call), never a dereference.
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `mask` must be valid for reads of the extent
    /// the unpack modes imply for a 32 × 32 bitmap.
    pub unsafe fn polygon_stipple_raw(&mut self, mask: *const GLubyte) {
        if !self.lists.recording && self.reject_in_begin_end("glPolygonStipple") {
            return;
        }
        if self.state.buffers.pixel_unpack.is_some() {
            return self.polygon_stipple_from_unpack_buffer(mask as usize);
        }
        // A layout error leaves extent 0: `polygon_stipple` records it.
        let extent =
            stipple_layout("glPolygonStipple", &self.state.pixel_store.unpack).map_or(0, |l| l.extent());
        if mask.is_null() && extent > 0 {
            let e = GlError::invalid_value("glPolygonStipple", "mask is a null pointer");
            return self.fail(e);
        }
        // SAFETY: the caller's contract; `extent ≤ isize::MAX` (PixelLayout).
        let bytes =
            if mask.is_null() { &[][..] } else { unsafe { std::slice::from_raw_parts(mask, extent) } };
        self.polygon_stipple(bytes)
    }

    /// `glGetPolygonStipple` into client memory, for Rust callers (the
    /// `GL_PIXEL_PACK_BUFFER` binding is not consulted; see
    /// [`get_polygon_stipple_to_pack_buffer`](Self::get_polygon_stipple_to_pack_buffer)).
    /// An `out` shorter than the extent the pack modes imply is `GL_INVALID_OPERATION`
    /// with nothing written.
    pub fn get_polygon_stipple(&mut self, out: &mut [u8]) {
        const CALL: &str = "glGetPolygonStipple";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = stipple_layout(CALL, &self.state.pixel_store.pack).and_then(|layout| {
            if out.len() < layout.extent() {
                return Err(GlError::invalid_operation(
                    CALL,
                    format!(
                        "the destination holds {} bytes; the pack modes need {}",
                        out.len(),
                        layout.extent()
                    ),
                ));
            }
            pack_stipple(&layout, &self.state.polygon_stipple.rows, out);
            Ok(())
        });
        self.record(r)
    }

    /// `glGetPolygonStipple` into the buffer bound to `GL_PIXEL_PACK_BUFFER`, at byte
    /// `offset` (GL 2.1 §4.3.5), with the errors of
    /// [`polygon_stipple_from_unpack_buffer`](Self::polygon_stipple_from_unpack_buffer).
    pub fn get_polygon_stipple_to_pack_buffer(&mut self, offset: usize) {
        const CALL: &str = "glGetPolygonStipple";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            let layout = stipple_layout(CALL, &self.state.pixel_store.pack)?;
            let Some(buffer) = self.state.buffers.pixel_pack.clone() else {
                return Err(GlError::invalid_operation(CALL, "no buffer is bound to GL_PIXEL_PACK_BUFFER"));
            };
            let rows = self.state.polygon_stipple.rows;
            with_buffer_range(CALL, &buffer, offset, layout.extent(), |bytes| {
                pack_stipple(&layout, &rows, bytes)
            })
        })();
        self.record(r)
    }

    /// `glGetPolygonStipple` as the C API has it (see
    /// [`polygon_stipple_raw`](Self::polygon_stipple_raw), with the pack modes and
    /// `GL_PIXEL_PACK_BUFFER`).
    ///
    /// # Safety
    /// Without a pack buffer, a non-null `mask` must be valid for writes of the extent
    /// the pack modes imply for a 32 × 32 bitmap.
    pub unsafe fn get_polygon_stipple_raw(&mut self, mask: *mut GLubyte) {
        if self.reject_in_begin_end("glGetPolygonStipple") {
            return;
        }
        if self.state.buffers.pixel_pack.is_some() {
            return self.get_polygon_stipple_to_pack_buffer(mask as usize);
        }
        let extent =
            stipple_layout("glGetPolygonStipple", &self.state.pixel_store.pack).map_or(0, |l| l.extent());
        if mask.is_null() && extent > 0 {
            let e = GlError::invalid_value("glGetPolygonStipple", "mask is a null pointer");
            return self.errors.record(e);
        }
        // SAFETY: the caller's contract; `extent ≤ isize::MAX` (PixelLayout).
        let out = if mask.is_null() {
            &mut [][..]
        } else {
            unsafe { std::slice::from_raw_parts_mut(mask, extent) }
        };
        self.get_polygon_stipple(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn modes(
        alignment: i32,
        row_length: i32,
        skip_pixels: i32,
        skip_rows: i32,
        lsb_first: bool,
    ) -> PixelStoreModes {
        PixelStoreModes {
            alignment,
            row_length,
            skip_pixels,
            skip_rows,
            lsb_first,
            ..PixelStoreModes::default()
        }
    }

    #[test]
    fn the_default_layout_is_four_bytes_a_row_msb_first() {
        let layout = stipple_layout("t", &PixelStoreModes::default()).unwrap();
        assert_eq!(layout.extent(), 128);
        let mut bytes = [0u8; 128];
        bytes[0] = 0x80; // (0, 0)
        bytes[4 + 3] = 0x01; // (31, 1)
        bytes[124] = 0x40; // (1, 31)
        let rows = unpack_stipple(&layout, &bytes);
        assert_eq!((rows[0], rows[1], rows[31]), (1, 1 << 31, 2));
        assert!(rows[2..31].iter().all(|&r| r == 0));
        let mut back = [0xAAu8; 128];
        pack_stipple(&layout, &rows, &mut back);
        assert_eq!(back, bytes);
    }

    #[test]
    fn unpack_modes_move_and_reorder_the_bits() {
        // LSB first: bit 0 of the first byte is (0, 0).
        let layout = stipple_layout("t", &modes(4, 0, 0, 0, true)).unwrap();
        let mut bytes = [0u8; 128];
        bytes[0] = 0x01;
        assert_eq!(unpack_stipple(&layout, &bytes)[0], 1);
        // Rows of 64 pixels (8 bytes), skipping 2 rows and 8 pixels (one byte).
        let layout = stipple_layout("t", &modes(1, 64, 8, 2, false)).unwrap();
        assert_eq!(layout.extent(), (2 + 31) * 8 + 1 + 4);
        let mut bytes = vec![0u8; layout.extent()];
        bytes[2 * 8 + 1] = 0x80;
        let rows = unpack_stipple(&layout, &bytes);
        assert_eq!(rows[0], 1);
        // A skip inside a byte, alignment 8: rows 8 bytes apart.
        let layout = stipple_layout("t", &modes(8, 0, 3, 0, false)).unwrap();
        assert_eq!(layout.extent(), 31 * 8 + 5);
        let mut bytes = vec![0u8; layout.extent()];
        bytes[8] = 0x10; // bit 3 of row 1
        let rows = unpack_stipple(&layout, &bytes);
        assert_eq!(rows[1], 1);
        let mut out = vec![0xFFu8; layout.extent()];
        pack_stipple(&layout, &rows, &mut out);
        assert_eq!(out[8], 0x10);
        assert_eq!(out[7], 0xFF, "the padding between rows is untouched");
    }
}
