//! Pixel rectangles drawn at the raster position: `glBitmap` (GL 2.1 §3.7),
//! `glDrawPixels` (§3.6.4–3.6.5), `glCopyPixels` (§4.3.3), with `glPixelZoom` and
//! `glPixelTransfer` (§3.6.3).
//!
//! Each command validates everything (sizes, enums, format/type combination, buffers,
//! the unpack source's extent) before it draws; with an invalid raster position it then
//! does nothing (§2.13). Per call it resolves the fragment state ([`RectState`]) and
//! the zoomed column spans and the pixel transfer (`pixel::transfer`, §3.6.5: colour
//! scale, bias and `MAP_COLOR` lookup; index shift and offset, then I_TO_R … I_TO_A for
//! COLOR_INDEX and `MAP_STENCIL`'s S_TO_S for stencil; depth scale and bias), each
//! `None` when it is the identity; rows are unpacked into reusable scratch buffers,
//! transferred and handed to `pipeline::pixel_rect`. Colours from colour indices take no
//! scale, bias or `MAP_COLOR` (those steps precede the index lookup). The pixel maps
//! are set in `pixel_map`.

use super::feedback::PixelToken;
use super::{Gl, StateValue};
use crate::enums as gl;
use crate::error::{GlError, GlResult, non_negative_size};
use crate::objects::list::Command;
use crate::objects::list::{BitmapCommand, CapturedPixels, DrawPixelsCommand};
use crate::objects::lock;
use crate::pipeline::fragment::{FragmentState, to_unorm8};
use crate::pipeline::framebuffer::STENCIL_SHIFT;
use crate::pipeline::pixel_rect::{self, RectState, Row, Zoom};
use crate::pixel::transfer::{ColorTransfer, IndexToRgba, StencilTransfer};
use crate::pixel::unpack::Unpacker;
use crate::pixel::{FormatTypeMismatch, PixelFormat, PixelFormatType, PixelLayout, PixelType};
use crate::types::*;
use std::ffi::c_void;

/// Where a command's pixels come from.
#[derive(Debug, Clone, Copy)]
pub enum UnpackSource<'a> {
    Client(&'a [u8]),
    /// A byte offset into the buffer bound to `GL_PIXEL_UNPACK_BUFFER` (§4.3.5).
    Buffer(usize),
}

pub(super) fn format_type(call: &'static str, format: GLenum, type_: GLenum) -> GlResult<PixelFormatType> {
    let f = PixelFormat::try_from(format).map_err(|e| GlError::invalid_enum(call, "format", e))?;
    let ty = PixelType::try_from(type_).map_err(|e| GlError::invalid_enum(call, "type", e))?;
    PixelFormatType::new(f, ty).map_err(|m| match m {
        FormatTypeMismatch::BitmapNeedsIndex => GlError::invalid_enum(call, "type", type_),
        FormatTypeMismatch::PackedFormat => {
            GlError::invalid_operation(call, format!("packed type 0x{type_:04X} does not match format {f:?}"))
        }
    })
}

fn layout(call: &'static str, ft: PixelFormatType, w: GLsizei, h: GLsizei, gl: &Gl) -> GlResult<PixelLayout> {
    PixelLayout::new(ft, w as usize, h as usize, &gl.state.pixel_store.unpack)
        .map_err(|_| GlError::invalid_value(call, "the unpack modes address more memory than exists"))
}

impl Gl {
    /// Runs `f` on the `extent` bytes of `source` (§4.3.5 for buffers: not mapped, inside
    /// the store; client memory must hold the extent).
    pub(super) fn with_unpacked<R>(
        &mut self,
        call: &'static str,
        source: UnpackSource<'_>,
        extent: usize,
        f: impl FnOnce(&mut Self, &[u8]) -> R,
    ) -> GlResult<R> {
        match source {
            UnpackSource::Client(bytes) => {
                if bytes.len() < extent {
                    return Err(GlError::invalid_operation(
                        call,
                        format!("the data holds {} bytes; the unpack modes need {extent}", bytes.len()),
                    ));
                }
                Ok(f(self, bytes))
            }
            UnpackSource::Buffer(offset) => {
                let Some(buffer) = self.state.buffers.pixel_unpack.clone() else {
                    return Err(GlError::invalid_operation(
                        call,
                        "no buffer is bound to GL_PIXEL_UNPACK_BUFFER",
                    ));
                };
                // Lock order: the context's state (held by the caller), then the object.
                let store = lock(&buffer.store);
                if store.mapped {
                    return Err(GlError::invalid_operation(call, "the pixel unpack buffer is mapped"));
                }
                let size = store.data.len();
                match offset.checked_add(extent).filter(|&end| end <= size) {
                    Some(end) => Ok(f(self, &store.data[offset..end])),
                    None => Err(GlError::invalid_operation(
                        call,
                        format!(
                            "the transfer needs bytes {offset}..{offset}+{extent} of a {size}-byte buffer"
                        ),
                    )),
                }
            }
        }
    }

    /// A list's copy of the `extent` bytes of `source`, with the unpack modes that lay
    /// them out (GL 2.1 §5.4: pixels are unpacked when the command is compiled). Bytes
    /// that cannot be read are left out: the command then errors when it executes.
    pub(crate) fn capture_pixels(
        &mut self,
        call: &'static str,
        source: UnpackSource<'_>,
        extent: usize,
    ) -> CapturedPixels {
        let unpack = self.state.pixel_store.unpack;
        let bytes = self.with_unpacked(call, source, extent, |_, bytes| bytes[..extent].into());
        CapturedPixels { unpack, bytes: bytes.unwrap_or_default() }
    }

    /// The unpack extent of a `glDrawPixels` (0 when its arguments are invalid).
    fn draw_pixels_extent(&self, width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum) -> usize {
        const CALL: &str = "glDrawPixels";
        if width < 0 || height < 0 {
            return 0;
        }
        format_type(CALL, format, type_)
            .and_then(|ft| layout(CALL, ft, width, height, self))
            .map_or(0, |l| l.extent())
    }

    /// The source a C pointer names: an offset with an unpack buffer bound, else client
    /// memory of `extent` bytes (null: `GL_INVALID_VALUE` when bytes are needed).
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `ptr` must be valid for `extent` reads.
    unsafe fn unpack_source<'a>(
        &self,
        call: &'static str,
        ptr: *const c_void,
        extent: usize,
    ) -> GlResult<UnpackSource<'a>> {
        if self.state.buffers.pixel_unpack.is_some() {
            return Ok(UnpackSource::Buffer(ptr as usize));
        }
        if extent == 0 {
            return Ok(UnpackSource::Client(&[]));
        }
        if ptr.is_null() {
            return Err(GlError::invalid_value(call, "the pixel pointer is null"));
        }
        // SAFETY: the caller's contract; `extent ≤ isize::MAX` (PixelLayout).
        Ok(UnpackSource::Client(unsafe { std::slice::from_raw_parts(ptr.cast::<u8>(), extent) }))
    }

    /// The per-call fragment state of a pixel rectangle at the raster position. Fog
    /// (GL 2.1 §3.10, which applies to every fragment) uses the raster distance as c for
    /// all of the rectangle's fragments. The colour sum (§3.9) adds the raster secondary
    /// colour to the raster colour (bitmap and depth fragments, which carry the raster
    /// position's colours, §3.6.4, §3.7); colour fragments of `glDrawPixels` and
    /// `glCopyPixels` have no secondary colour and are fogged only.
    fn rect_state(&self) -> RectState {
        let (front, back) = self.draw_targets();
        let raster = &self.state.current.raster;
        let fog = self.fog_stage().map(|fog| (fog, fog.equation.factor(raster.distance)));
        // Texturing comes first (§3.8.15), at the raster position's coordinates.
        let texture = self.texturing().map(|t| {
            let texels = crate::pipeline::fragment::constant_texels(&t, &raster.texcoords);
            (t, texels)
        });
        let mut color = match &texture {
            Some((t, texels)) => crate::pipeline::fragment::textured(t, texels, raster.color),
            None => raster.color,
        };
        if self.color_sum_applies() {
            for (c, s) in color.iter_mut().zip(&raster.secondary_color[..3]) {
                *c = (*c + s).clamp(0.0, 1.0);
            }
        }
        if let Some((fog, f)) = &fog {
            fog.blend(&mut color, *f);
        }
        RectState {
            bounds: self.scissored_rect(),
            fragment: FragmentState::new(self.state.color.color_mask, front, back)
                .with_ops(self.fragment_ops()),
            color: color.map(to_unorm8),
            fog,
            z: raster.position[2],
            texture,
        }
    }

    fn zoom_at(&self, dx: usize, dy: usize) -> Zoom {
        let r = &self.state.current.raster.position;
        let z = &self.state.pixel_mode.zoom;
        let (zx, zy) = (z.x as f64, z.y as f64);
        Zoom { x: r[0] as f64 + zx * dx as f64, y: r[1] as f64 + zy * dy as f64, zoom_x: zx, zoom_y: zy }
    }

    pub fn pixel_zoom(&mut self, xfactor: GLfloat, yfactor: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::PixelZoom(xfactor, yfactor));
        }
        if self.reject_in_begin_end("glPixelZoom") {
            return;
        }
        self.state.pixel_mode.zoom = crate::state::pixel_transfer::PixelZoom { x: xfactor, y: yfactor };
    }

    pub fn pixel_transferf(&mut self, pname: GLenum, param: GLfloat) {
        if self.lists.recording {
            return self.compile(Command::PixelTransferf(pname, param));
        }
        const CALL: &str = "glPixelTransfer";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let t = &mut self.state.pixel_mode.transfer;
        let round = || param.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32;
        match pname {
            gl::MAP_COLOR => t.map_color = param != 0.0,
            gl::MAP_STENCIL => t.map_stencil = param != 0.0,
            gl::INDEX_SHIFT => t.index_shift = round(),
            gl::INDEX_OFFSET => t.index_offset = round(),
            gl::RED_SCALE => t.scale[0] = param,
            gl::GREEN_SCALE => t.scale[1] = param,
            gl::BLUE_SCALE => t.scale[2] = param,
            gl::ALPHA_SCALE => t.scale[3] = param,
            gl::RED_BIAS => t.bias[0] = param,
            gl::GREEN_BIAS => t.bias[1] = param,
            gl::BLUE_BIAS => t.bias[2] = param,
            gl::ALPHA_BIAS => t.bias[3] = param,
            gl::DEPTH_SCALE => t.depth_scale = param,
            gl::DEPTH_BIAS => t.depth_bias = param,
            other => self.errors.record(GlError::invalid_enum(CALL, "pname", other)),
        }
    }

    pub fn pixel_transferi(&mut self, pname: GLenum, param: GLint) {
        if self.lists.recording {
            return self.compile(Command::PixelTransferi(pname, param));
        }
        if matches!(pname, gl::INDEX_SHIFT | gl::INDEX_OFFSET) {
            if self.reject_in_begin_end("glPixelTransfer") {
                return;
            }
            let t = &mut self.state.pixel_mode.transfer;
            if pname == gl::INDEX_SHIFT {
                t.index_shift = param
            } else {
                t.index_offset = param
            }
            return;
        }
        self.pixel_transferf(pname, param as GLfloat)
    }

    /// The value of `pname` if it names pixel transfer or zoom state.
    pub(crate) fn query_pixel_rect(&self, pname: GLenum) -> Option<StateValue> {
        let m = &self.state.pixel_mode;
        let t = &m.transfer;
        let f = |v: f32| StateValue::floats(&[v as f64]);
        Some(match pname {
            gl::ZOOM_X => f(m.zoom.x),
            gl::ZOOM_Y => f(m.zoom.y),
            gl::MAP_COLOR => StateValue::boolean(t.map_color),
            gl::MAP_STENCIL => StateValue::boolean(t.map_stencil),
            gl::INDEX_SHIFT => StateValue::integer(t.index_shift as i64),
            gl::INDEX_OFFSET => StateValue::integer(t.index_offset as i64),
            gl::RED_SCALE => f(t.scale[0]),
            gl::GREEN_SCALE => f(t.scale[1]),
            gl::BLUE_SCALE => f(t.scale[2]),
            gl::ALPHA_SCALE => f(t.scale[3]),
            gl::RED_BIAS => f(t.bias[0]),
            gl::GREEN_BIAS => f(t.bias[1]),
            gl::BLUE_BIAS => f(t.bias[2]),
            gl::ALPHA_BIAS => f(t.bias[3]),
            gl::DEPTH_SCALE => f(t.depth_scale),
            gl::DEPTH_BIAS => f(t.depth_bias),
            _ => return None,
        })
    }

    // ---- glBitmap ----------------------------------------------------------------------

    /// `glBitmap` (§3.7) from `source`.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap_from(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        xorig: GLfloat,
        yorig: GLfloat,
        xmove: GLfloat,
        ymove: GLfloat,
        source: UnpackSource<'_>,
    ) {
        const CALL: &str = "glBitmap";
        if self.lists.recording {
            let ft =
                PixelFormatType::new(PixelFormat::ColorIndex, PixelType::Bitmap).expect("an index bitmap");
            let extent = if width < 0 || height < 0 {
                0
            } else {
                layout(CALL, ft, width, height, self).map_or(0, |l| l.extent())
            };
            let pixels = self.capture_pixels(CALL, source, extent);
            let bitmap = BitmapCommand { width, height, orig: [xorig, yorig], moves: [xmove, ymove], pixels };
            return self.compile(Command::Bitmap(Box::new(bitmap)));
        }
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            non_negative_size(CALL, width, height)?;
            let ft =
                PixelFormatType::new(PixelFormat::ColorIndex, PixelType::Bitmap).expect("an index bitmap");
            let layout = layout(CALL, ft, width, height, self)?;
            if !self.state.current.raster.valid {
                return Ok(());
            }
            self.with_unpacked(CALL, source, layout.extent(), |gl, bytes| {
                let state = gl.rect_state();
                let r = gl.state.current.raster.position;
                // ⌊x_r − x_o⌋ (§3.7), with Mesa's 10⁻⁴ nudge so a raster position a rounding
                // error below an integer lands on it.
                let x0 = (r[0] as f64 - xorig as f64 + 1e-4).floor() as i64;
                let y0 = (r[1] as f64 - yorig as f64 + 1e-4).floor() as i64;
                let renders = gl.pixel_rect_renders(PixelToken::Bitmap);
                if renders && !state.bounds.is_empty() && layout.extent() > 0 {
                    gl.finish_rendering();
                    pixel_rect::bitmap(
                        &mut gl.fb,
                        &state,
                        (x0, y0),
                        (layout.width, layout.height),
                        |i, j| {
                            let (byte, mask) = layout.bit(i, j);
                            bytes[byte] & mask != 0
                        },
                    );
                }
                let raster = &mut gl.state.current.raster;
                raster.position[0] += xmove;
                raster.position[1] += ymove;
            })
        })();
        self.record(r)
    }

    /// `glBitmap` from client memory, for Rust callers (the unpack buffer is not consulted).
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        xorig: GLfloat,
        yorig: GLfloat,
        xmove: GLfloat,
        ymove: GLfloat,
        bitmap: &[u8],
    ) {
        self.bitmap_from(width, height, xorig, yorig, xmove, ymove, UnpackSource::Client(bitmap))
    }

    /// `glBitmap` as the C API has it (`bitmap` an offset with an unpack buffer bound).
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `bitmap` must be valid for the reads the
    /// unpack modes imply.
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn bitmap_raw(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        xorig: GLfloat,
        yorig: GLfloat,
        xmove: GLfloat,
        ymove: GLfloat,
        bitmap: *const GLubyte,
    ) {
        let ft = PixelFormatType::new(PixelFormat::ColorIndex, PixelType::Bitmap).expect("an index bitmap");
        let extent = if width < 0 || height < 0 {
            0
        } else {
            layout("glBitmap", ft, width, height, self).map_or(0, |l| l.extent())
        };
        // SAFETY: the caller's contract.
        match unsafe { self.unpack_source("glBitmap", bitmap.cast(), extent) } {
            Ok(source) => self.bitmap_from(width, height, xorig, yorig, xmove, ymove, source),
            // In a list the null pointer's error waits for the execution.
            Err(e) if self.lists.recording => self.fail(e),
            Err(e) if !self.in_begin_end() => self.errors.record(e),
            Err(_) => self
                .errors
                .record(GlError::invalid_operation("glBitmap", "not allowed between glBegin and glEnd")),
        }
    }

    // ---- glDrawPixels ------------------------------------------------------------------

    fn plan_draw_pixels(
        &self,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
    ) -> GlResult<(PixelFormatType, PixelLayout)> {
        const CALL: &str = "glDrawPixels";
        if self.in_begin_end() {
            return Err(GlError::invalid_operation(CALL, "not allowed between glBegin and glEnd"));
        }
        non_negative_size(CALL, width, height)?;
        let ft = format_type(CALL, format, type_)?;
        match ft.format {
            PixelFormat::DepthComponent if !self.fb.has_depth() => {
                return Err(GlError::invalid_operation(CALL, "DEPTH_COMPONENT without a depth buffer"));
            }
            PixelFormat::StencilIndex if !self.fb.has_stencil() => {
                return Err(GlError::invalid_operation(CALL, "STENCIL_INDEX without a stencil buffer"));
            }
            _ => {}
        }
        Ok((ft, layout(CALL, ft, width, height, self)?))
    }

    /// `glDrawPixels` (§3.6.4) from `source`.
    pub fn draw_pixels_from(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        source: UnpackSource<'_>,
    ) {
        const CALL: &str = "glDrawPixels";
        if self.lists.recording {
            let extent = self.draw_pixels_extent(width, height, format, type_);
            let pixels = self.capture_pixels(CALL, source, extent);
            let draw = DrawPixelsCommand { width, height, format, type_, pixels };
            return self.compile(Command::DrawPixels(Box::new(draw)));
        }
        let r = self.plan_draw_pixels(width, height, format, type_).and_then(|(ft, layout)| {
            if !self.state.current.raster.valid {
                return Ok(());
            }
            self.with_unpacked(CALL, source, layout.extent(), |gl, bytes| {
                if gl.pixel_rect_renders(PixelToken::DrawPixels) && layout.extent() > 0 {
                    gl.execute_draw_pixels(ft, &layout, bytes)
                }
            })
        });
        self.record(r)
    }

    fn execute_draw_pixels(&mut self, ft: PixelFormatType, layout: &PixelLayout, bytes: &[u8]) {
        let state = self.rect_state();
        let zoom = self.zoom_at(0, 0);
        let t = self.state.pixel_mode.transfer;
        let maps = &self.state.pixel_maps;
        let color_transfer = ColorTransfer::new(&t, maps);
        let stencil_transfer = StencilTransfer::new(&t, maps);
        let index_to_rgba = (ft.format == PixelFormat::ColorIndex).then(|| IndexToRgba::new(maps));
        let writemask = self.state.stencil.writemask[0] as u8;
        let unpacker = Unpacker::new(ft);
        let mut scratch = std::mem::take(&mut self.pixel_scratch);
        zoom.columns(layout.width, &state.bounds, &mut scratch.columns);
        // Queued drawing lands first: the rectangle's fragments come after it.
        self.finish_rendering();
        for j in 0..layout.height {
            let rows = zoom.rows(j, &state.bounds);
            if rows.0 >= rows.1 {
                continue;
            }
            let row = match ft.format {
                PixelFormat::DepthComponent => {
                    unpacker.depth_row(layout, bytes, j, &mut scratch.depths);
                    for d in &mut scratch.depths {
                        *d = (*d * t.depth_scale + t.depth_bias).clamp(0.0, 1.0);
                    }
                    Row::Depths(&scratch.depths)
                }
                PixelFormat::StencilIndex => {
                    unpacker.index_row(layout, bytes, j, &mut scratch.indices);
                    scratch.stencil.clear();
                    match &stencil_transfer {
                        Some(st) => {
                            scratch.stencil.extend(scratch.indices.iter().map(|&i| st.apply(i) as u8))
                        }
                        None => scratch.stencil.extend(scratch.indices.iter().map(|&i| i as u8)),
                    }
                    Row::Stencil { values: &scratch.stencil, writemask }
                }
                PixelFormat::ColorIndex => {
                    // §3.6.5 "Arithmetic on Indices", then "Color Index Lookup" (RGBA mode).
                    unpacker.index_row(layout, bytes, j, &mut scratch.indices);
                    scratch.colors.clear();
                    if let Some(lookup) = &index_to_rgba {
                        scratch
                            .colors
                            .extend(scratch.indices.iter().map(|&i| lookup.apply(t.index(i)).map(to_unorm8)));
                    }
                    Row::Colors(&scratch.colors)
                }
                _ => {
                    unpacker.color_row(layout, bytes, j, &mut scratch.floats);
                    scratch.colors.clear();
                    match &color_transfer {
                        Some(ct) => {
                            scratch.colors.extend(scratch.floats.iter().map(|&c| ct.apply(c).map(to_unorm8)))
                        }
                        None => scratch.colors.extend(scratch.floats.iter().map(|c| c.map(to_unorm8))),
                    }
                    Row::Colors(&scratch.colors)
                }
            };
            pixel_rect::draw_row(&mut self.fb, &state, &scratch.columns, rows, row);
        }
        self.pixel_scratch = scratch;
    }

    /// `glDrawPixels` from client memory, for Rust callers (the unpack buffer is not
    /// consulted). Data shorter than the unpack extent is `GL_INVALID_OPERATION`.
    pub fn draw_pixels(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        pixels: &[u8],
    ) {
        self.draw_pixels_from(width, height, format, type_, UnpackSource::Client(pixels))
    }

    /// `glDrawPixels` as the C API has it (`pixels` an offset with an unpack buffer bound).
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `pixels` must be valid for the reads the
    /// unpack modes imply.
    pub unsafe fn draw_pixels_raw(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    ) {
        if self.lists.recording {
            // Validation waits for the list's execution; the pixels are read now.
            let extent = self.draw_pixels_extent(width, height, format, type_);
            // SAFETY: the caller's contract.
            return match unsafe { self.unpack_source("glDrawPixels", pixels, extent) } {
                Ok(source) => self.draw_pixels_from(width, height, format, type_, source),
                // A null pointer with valid arguments: its error, at execution.
                Err(e) if extent > 0 => self.fail(e),
                // Invalid arguments: the execution finds them.
                Err(_) => self.draw_pixels_from(width, height, format, type_, UnpackSource::Client(&[])),
            };
        }
        match self.plan_draw_pixels(width, height, format, type_) {
            Err(e) => self.errors.record(e),
            // SAFETY: the caller's contract.
            Ok((_, layout)) => match unsafe { self.unpack_source("glDrawPixels", pixels, layout.extent()) } {
                Ok(source) => self.draw_pixels_from(width, height, format, type_, source),
                Err(e) => self.errors.record(e),
            },
        }
    }

    // ---- glCopyPixels ------------------------------------------------------------------

    /// `glCopyPixels` (§4.3.3): the rectangle is read whole (so overlapping copies read
    /// the old contents), then drawn at the raster position as `glDrawPixels` draws.
    /// Source pixels outside the window are not drawn (GL leaves them undefined).
    pub fn copy_pixels(&mut self, x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) {
        if self.lists.recording {
            return self.compile(Command::CopyPixels([x, y, width, height], type_));
        }
        const CALL: &str = "glCopyPixels";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let r = (|| {
            non_negative_size(CALL, width, height)?;
            let color = match type_ {
                gl::COLOR => match self.read_target() {
                    Some(id) if self.fb.color(id).is_some() => Some(id),
                    _ => return Err(GlError::invalid_operation(CALL, "the read buffer does not exist")),
                },
                gl::DEPTH if !self.fb.has_depth() => {
                    return Err(GlError::invalid_operation(CALL, "DEPTH without a depth buffer"));
                }
                gl::STENCIL if !self.fb.has_stencil() => {
                    return Err(GlError::invalid_operation(CALL, "STENCIL without a stencil buffer"));
                }
                gl::DEPTH | gl::STENCIL => None,
                other => return Err(GlError::invalid_enum(CALL, "type", other)),
            };
            if !self.state.current.raster.valid {
                return Ok(());
            }
            // §5.3: feedback reports a copy of any nonempty size, even from outside.
            if width == 0 || height == 0 || !self.pixel_rect_renders(PixelToken::CopyPixels) {
                return Ok(());
            }
            // The source rectangle inside the window, and the destination moved with it.
            let (fw, fh) = (self.fb.width() as i64, self.fb.height() as i64);
            let (x0, y0) = ((x as i64).clamp(0, fw), (y as i64).clamp(0, fh));
            let x1 = (x as i64 + width as i64).clamp(0, fw);
            let y1 = (y as i64 + height as i64).clamp(0, fh);
            if x0 >= x1 || y0 >= y1 {
                return Ok(());
            }
            let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
            let state = self.rect_state();
            let zoom = self.zoom_at((x0 - x as i64) as usize, (y0 - y as i64) as usize);
            let t = self.state.pixel_mode.transfer;
            // §4.3.3: the transfer of glDrawPixels, on 8-bit colour components tabulated.
            let color_table = ColorTransfer::new(&t, &self.state.pixel_maps)
                .map(|ct| Box::new(ct.table8().map(|row| row.map(to_unorm8))));
            let stencil_transfer = StencilTransfer::new(&t, &self.state.pixel_maps);
            let writemask = self.state.stencil.writemask[0] as u8;
            let mut s = std::mem::take(&mut self.pixel_scratch);
            zoom.columns(w, &state.bounds, &mut s.columns);
            // The source is read from the framebuffer: queued drawing lands first.
            self.finish_rendering();
            let fbw = self.fb.width();
            let rows =
                (y0 as usize..y1 as usize).map(|sy| sy * fbw + x0 as usize..sy * fbw + x0 as usize + w);
            s.copy_colors.clear();
            s.copy_depths.clear();
            s.copy_stencil.clear();
            let mut max = 1;
            match (color, &self.fb.depth_stencil) {
                (Some(id), _) => {
                    if let Some(src) = self.fb.color(id) {
                        for sy in y0 as usize..y1 as usize {
                            src.extend_row(sy, x0 as usize..x0 as usize + w, &mut s.copy_colors);
                        }
                    }
                }
                (None, Some(d)) if type_ == gl::DEPTH && d.has_depth() => {
                    max = d.max_value();
                    rows.for_each(|r| s.copy_depths.extend(d.words[r].iter().map(|&w| w & max)));
                }
                (None, Some(d)) if type_ != gl::DEPTH && d.has_stencil => rows.for_each(|r| {
                    s.copy_stencil.extend(d.words[r].iter().map(|&w| (w >> STENCIL_SHIFT) as u8))
                }),
                _ => {}
            }
            for j in 0..h {
                let span = zoom.rows(j, &state.bounds);
                if span.0 >= span.1 {
                    continue;
                }
                let row = if color.is_some() {
                    let src = &s.copy_colors[j * w..(j + 1) * w];
                    match &color_table {
                        None => Row::Colors(src),
                        Some(table) => {
                            s.colors.clear();
                            s.colors
                                .extend(src.iter().map(|p| std::array::from_fn(|k| table[k][p[k] as usize])));
                            Row::Colors(&s.colors)
                        }
                    }
                } else if type_ == gl::DEPTH {
                    s.depths.clear();
                    s.depths.extend(s.copy_depths[j * w..(j + 1) * w].iter().map(|&q| {
                        ((q as f64 / max as f64) as f32 * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
                    }));
                    Row::Depths(&s.depths)
                } else {
                    s.stencil.clear();
                    let src = &s.copy_stencil[j * w..(j + 1) * w];
                    match &stencil_transfer {
                        Some(st) => s.stencil.extend(src.iter().map(|&v| st.apply(v as i64) as u8)),
                        None => s.stencil.extend_from_slice(src),
                    }
                    Row::Stencil { values: &s.stencil, writemask }
                };
                pixel_rect::draw_row(&mut self.fb, &state, &s.columns, span, row);
            }
            self.pixel_scratch = s;
            Ok(())
        })();
        self.record(r)
    }
}
