//! `glReadPixels` (GL 2.1 §4.3.2): a rectangle of the framebuffer — colour from the read
//! buffer, depth, or stencil — converted and packed into client memory or into the
//! buffer bound to `GL_PIXEL_PACK_BUFFER` (§4.3.5).
//!
//! The command validates everything into a `ReadPlan` (decoded format and type, the
//! source buffer, the destination layout with its byte extent) before it writes a byte;
//! then, at a flush point, [`Packer::pack_rect`] writes the part of the rectangle that
//! lies inside the window, row by row from the bottom row up (the framebuffer's own row
//! order, and GL's: the first row in memory is the lowest). Destination bytes of pixels
//! outside the window are left as they were (GL 2.1 leaves their values undefined).
//!
//! The pixel transfer operations (§4.3.2 "Pixel Transfer Operations", i.e. §3.6.5) are
//! resolved into the plan's [`PackTransfer`] once per command: colour scale, bias and
//! `MAP_COLOR` lookup for the RGBA formats, depth scale and bias for DEPTH_COMPONENT,
//! index shift, offset and `MAP_STENCIL` lookup for STENCIL_INDEX. With the initial state
//! the transfer is `None` and the packer takes its exact, table-driven path.

use super::Gl;
use crate::error::{GlError, GlResult, non_negative_size};
use crate::objects::lock;
use crate::pipeline::framebuffer::ColorBufferId;
use crate::pixel::pack::{Image, PackSource, PackTransfer, Packer};
use crate::pixel::transfer::{ColorTransfer, StencilTransfer};
use crate::pixel::{FormatTypeMismatch, PixelFormat, PixelFormatType, PixelLayout, PixelType};
use crate::types::*;
use std::ffi::c_void;

const CALL: &str = "glReadPixels";

/// The framebuffer buffer a read takes its values from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ReadSource {
    Color(ColorBufferId),
    Depth,
    Stencil,
}

/// A validated `glReadPixels`: everything needed to write, nothing written yet.
#[derive(Debug)]
struct ReadPlan {
    x: i64,
    y: i64,
    format_type: PixelFormatType,
    source: ReadSource,
    layout: PixelLayout,
    packer: Packer,
    transfer: PackTransfer,
}

impl Gl {
    /// Decodes and checks the arguments and the framebuffer (GL 2.1 §4.3.2); the pack
    /// modes give the destination layout.
    fn plan_read_pixels(
        &self,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
    ) -> GlResult<ReadPlan> {
        if self.in_begin_end() {
            return Err(GlError::invalid_operation(CALL, "not allowed between glBegin and glEnd"));
        }
        // Mesa's order: sizes first, then the enums, then what the state allows.
        non_negative_size(CALL, width, height)?;
        let format = PixelFormat::try_from(format).map_err(|e| GlError::invalid_enum(CALL, "format", e))?;
        let ty = PixelType::try_from(type_).map_err(|e| GlError::invalid_enum(CALL, "type", e))?;
        let format_type = PixelFormatType::new(format, ty).map_err(|m| match m {
            // GL 2.1 §4.3.2 / §3.6.4: BITMAP needs an index format.
            FormatTypeMismatch::BitmapNeedsIndex => GlError::invalid_enum(CALL, "type", type_),
            // GL 2.1 §3.6.4 "Packed Pixel Formats", table 3.8.
            FormatTypeMismatch::PackedFormat => GlError::invalid_operation(
                CALL,
                format!("packed type 0x{type_:04X} does not match format {format:?}"),
            ),
        })?;
        // GL 2.1 §4.3.2 "Obtaining Pixels from the Framebuffer".
        let source = match format {
            // minigl's colour buffers are RGBA: colour indices cannot be read.
            PixelFormat::ColorIndex => {
                return Err(GlError::invalid_operation(CALL, "COLOR_INDEX with RGBA colour buffers"));
            }
            PixelFormat::DepthComponent if !self.fb.has_depth() => {
                return Err(GlError::invalid_operation(CALL, "DEPTH_COMPONENT without a depth buffer"));
            }
            PixelFormat::StencilIndex if !self.fb.has_stencil() => {
                return Err(GlError::invalid_operation(CALL, "STENCIL_INDEX without a stencil buffer"));
            }
            PixelFormat::DepthComponent => ReadSource::Depth,
            PixelFormat::StencilIndex => ReadSource::Stencil,
            _ => match self.read_target() {
                Some(id) if self.fb.color(id).is_some() => ReadSource::Color(id),
                Some(_) => {
                    return Err(GlError::invalid_operation(CALL, "the read buffer does not exist"));
                }
                None => return Err(GlError::invalid_operation(CALL, "the read buffer is NONE")),
            },
        };
        // GL 2.1 §4.3.2 "Placement in Client Memory": the §3.6.4 layout, PACK_ modes.
        let layout =
            PixelLayout::new(format_type, width as usize, height as usize, &self.state.pixel_store.pack)
                .map_err(|_| {
                    GlError::invalid_value(CALL, "the pack modes address more memory than exists")
                })?;
        let packer = Packer::new(format_type).ok_or_else(|| {
            GlError::invalid_operation(CALL, format!("{format:?} cannot be packed as {ty:?}"))
        })?;
        Ok(ReadPlan {
            x: x as i64,
            y: y as i64,
            format_type,
            source,
            layout,
            packer,
            transfer: self.read_transfer(source),
        })
    }

    /// The pixel transfer a read from `source` goes through (GL 2.1 §4.3.2, §3.6.5).
    fn read_transfer(&self, source: ReadSource) -> PackTransfer {
        let t = &self.state.pixel_mode.transfer;
        let maps = &self.state.pixel_maps;
        match source {
            ReadSource::Color(_) => {
                ColorTransfer::new(t, maps).map_or(PackTransfer::None, |c| PackTransfer::Color(c.table8()))
            }
            ReadSource::Depth if t.depth_scale != 1.0 || t.depth_bias != 0.0 => {
                PackTransfer::Depth { scale: t.depth_scale, bias: t.depth_bias }
            }
            ReadSource::Depth => PackTransfer::None,
            ReadSource::Stencil => {
                StencilTransfer::new(t, maps).map_or(PackTransfer::None, PackTransfer::Stencil)
            }
        }
    }

    /// Writes a validated read into `out` (at least `plan.layout.extent()` bytes).
    fn execute_read(&self, plan: &ReadPlan, out: &mut [u8]) {
        let (width, height) = (self.fb.width(), self.fb.height());
        let source = match plan.source {
            ReadSource::Color(id) => match self.fb.color(id) {
                Some(c) => PackSource::Color(Image {
                    pixels: c.pixels,
                    width,
                    height,
                    stride: c.layout.stride,
                    top_down: c.layout.top_down,
                    bgra: c.layout.bgra,
                }),
                None => return,
            },
            ReadSource::Depth => match &self.fb.depth_stencil {
                Some(d) if d.has_depth() => {
                    PackSource::Depth { image: Image::packed(&d.words, width, height), max: d.max_value() }
                }
                _ => return,
            },
            ReadSource::Stencil => match &self.fb.depth_stencil {
                Some(d) if d.has_stencil => PackSource::Stencil(Image::packed(&d.words, width, height)),
                _ => return,
            },
        };
        plan.packer.pack_rect(source, &plan.transfer, &plan.layout, plan.x, plan.y, out);
    }

    /// `glReadPixels` into client memory, for Rust callers: `out` is the client memory
    /// (the `GL_PIXEL_PACK_BUFFER` binding is not consulted; see
    /// [`read_pixels_to_pack_buffer`](Self::read_pixels_to_pack_buffer)). An `out`
    /// shorter than the extent the pack modes imply is `GL_INVALID_OPERATION` with
    /// nothing written (as `glReadnPixels` of ARB_robustness).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        out: &mut [u8],
    ) {
        let r = self.plan_read_pixels(x, y, width, height, format, type_).and_then(|plan| {
            let extent = plan.layout.extent();
            if out.len() < extent {
                return Err(GlError::invalid_operation(
                    CALL,
                    format!("the destination holds {} bytes; the read needs {extent}", out.len()),
                ));
            }
            self.flush_rendering();
            self.execute_read(&plan, out);
            Ok(())
        });
        self.record(r)
    }

    /// `glReadPixels` into the buffer object bound to `GL_PIXEL_PACK_BUFFER`, at byte
    /// `offset` (GL 2.1 §4.3.5). `GL_INVALID_OPERATION` if no buffer is bound, if it is
    /// mapped, if `offset` is not a multiple of the type's size, or if the writes would
    /// pass the end of its data store.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels_to_pack_buffer(
        &mut self,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        offset: usize,
    ) {
        let r = self.read_into_pack_buffer(x, y, width, height, format, type_, offset);
        self.record(r)
    }

    #[allow(clippy::too_many_arguments)]
    fn read_into_pack_buffer(
        &mut self,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        offset: usize,
    ) -> GlResult {
        let plan = self.plan_read_pixels(x, y, width, height, format, type_)?;
        let Some(buffer) = self.state.buffers.pixel_pack.clone() else {
            return Err(GlError::invalid_operation(CALL, "no buffer is bound to GL_PIXEL_PACK_BUFFER"));
        };
        // Lock order: the context's state (held by the caller), then the object.
        let mut store = lock(&buffer.store);
        if store.mapped {
            return Err(GlError::invalid_operation(CALL, "the pixel pack buffer is mapped"));
        }
        let datum = plan.format_type.ty.element_bytes();
        if offset % datum != 0 {
            return Err(GlError::invalid_operation(
                CALL,
                format!("pack buffer offset {offset} is not a multiple of the type's {datum} bytes"),
            ));
        }
        let extent = plan.layout.extent();
        if extent > 0 {
            let size = store.data.len();
            if offset.checked_add(extent).is_none_or(|end| end > size) {
                return Err(GlError::invalid_operation(
                    CALL,
                    format!("the read needs bytes {offset}..{offset}+{extent} of a {size}-byte pack buffer"),
                ));
            }
        }
        self.flush_rendering();
        if let Some(out) = store.data.get_mut(offset..) {
            self.execute_read(&plan, out);
        }
        Ok(())
    }

    /// `glReadPixels` as the C API has it: with a buffer bound to `GL_PIXEL_PACK_BUFFER`
    /// `pixels` is a byte offset into it (GL 2.1 §4.3.5); otherwise client memory, of
    /// which exactly the extent the pack modes imply is written to. A null pointer where
    /// bytes must be written is `GL_INVALID_VALUE`, never a dereference.
    ///
    /// # Safety
    /// Without a pack buffer, a non-null `pixels` must be valid for writes of the extent
    /// the pack modes imply for this rectangle (the same contract as in C).
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn read_pixels_raw(
        &mut self,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        type_: GLenum,
        pixels: *mut c_void,
    ) {
        if self.state.buffers.pixel_pack.is_some() {
            return self.read_pixels_to_pack_buffer(x, y, width, height, format, type_, pixels as usize);
        }
        let r = self.plan_read_pixels(x, y, width, height, format, type_).and_then(|plan| {
            let extent = plan.layout.extent();
            let out: &mut [u8] = if extent == 0 {
                &mut []
            } else if pixels.is_null() {
                return Err(GlError::invalid_value(CALL, "pixels is a null pointer"));
            } else {
                // SAFETY: the caller's contract; `extent ≤ isize::MAX` (PixelLayout).
                unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), extent) }
            };
            self.flush_rendering();
            self.execute_read(&plan, out);
            Ok(())
        });
        self.record(r)
    }
}
