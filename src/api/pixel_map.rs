//! Pixel maps (GL 2.1 §3.6.3, table 3.3): `glPixelMap{fv,uiv,usv}`,
//! `glGetPixelMap{fv,uiv,usv}` (§6.1.3), the `GL_PIXEL_MAP_*_SIZE` and
//! `GL_MAX_PIXEL_MAP_TABLE` queries.
//!
//! The tables live in `state::pixel_transfer::PixelMaps` (in no attribute group) as
//! `f64`s; this file converts the three entry types in and out. In (§3.6.3): a colour
//! component given as `GLuint`/`GLushort` maps linearly (table 2.9, the maximum → 1.0)
//! and any colour value is clamped to [0, 1]; I_TO_I keeps colour indices as given
//! (floats, or the integers exactly); S_TO_S rounds floats to the nearest integer
//! (halves away from zero, as Mesa) and keeps integers. Out (§6.1.3): `fv` returns the
//! stored values; `uiv`/`usv` convert colour values by table 4.9 (`round(c · (2^b − 1))`,
//! 16 bits with ties to even as Mesa) and return indices as integers, clamped to the
//! type and truncated toward zero.
//!
//! Errors (checked in this order, nothing stored on any): inside `glBegin`/`glEnd`
//! `GL_INVALID_OPERATION`; a size outside 1 ..= `MAX_PIXEL_MAP_TABLE` `GL_INVALID_VALUE`;
//! an unknown map `GL_INVALID_ENUM`; a size that is not a power of two for a map indexed
//! by a colour or stencil index (I_TO_*, S_TO_S) `GL_INVALID_VALUE`. With a buffer bound
//! to `GL_PIXEL_UNPACK_BUFFER` (`GL_PIXEL_PACK_BUFFER` for the queries) the pointer is a
//! byte offset into it (§4.3.5): a mapped buffer or an access past its end is
//! `GL_INVALID_OPERATION`.

use super::{Gl, StateValue};
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::buffer::Buffer;
use crate::objects::list::{Command, PixelMapCommand, PixelMapType};
use crate::objects::lock;
use crate::state::pixel_transfer::{MAX_PIXEL_MAP_TABLE, PixelMapName};
use crate::types::*;
use std::sync::Arc;

/// An entry type of `glPixelMap` / `glGetPixelMap`.
pub trait MapValue: bytemuck::Pod + Default {
    const SET: &'static str;
    const GET: &'static str;
    /// The type as a display list stores it.
    const LIST_TYPE: PixelMapType;
    /// A colour component given as this type (table 2.9), before clamping.
    fn color(self) -> f32;
    /// A colour index (I_TO_I).
    fn color_index(self) -> f64;
    /// A stencil index (S_TO_S).
    fn stencil_index(self) -> f64;
    /// A stored colour component returned as this type.
    fn from_color(c: f32) -> Self;
    /// A stored index returned as this type.
    fn from_index(i: f64) -> Self;
}

impl MapValue for GLfloat {
    const SET: &'static str = "glPixelMapfv";
    const GET: &'static str = "glGetPixelMapfv";
    const LIST_TYPE: PixelMapType = PixelMapType::Float;
    fn color(self) -> f32 {
        self
    }
    fn color_index(self) -> f64 {
        self as f64
    }
    fn stencil_index(self) -> f64 {
        // `as` saturates (NaN → 0).
        (self as f64).round() as i32 as f64
    }
    fn from_color(c: f32) -> Self {
        c
    }
    fn from_index(i: f64) -> Self {
        i as f32
    }
}

impl MapValue for GLuint {
    const SET: &'static str = "glPixelMapuiv";
    const GET: &'static str = "glGetPixelMapuiv";
    const LIST_TYPE: PixelMapType = PixelMapType::UnsignedInt;
    fn color(self) -> f32 {
        (self as f64 / u32::MAX as f64) as f32
    }
    fn color_index(self) -> f64 {
        self as f64
    }
    fn stencil_index(self) -> f64 {
        self as f64
    }
    fn from_color(c: f32) -> Self {
        (c as f64 * u32::MAX as f64).round() as u32
    }
    fn from_index(i: f64) -> Self {
        i as u32
    }
}

impl MapValue for GLushort {
    const SET: &'static str = "glPixelMapusv";
    const GET: &'static str = "glGetPixelMapusv";
    const LIST_TYPE: PixelMapType = PixelMapType::UnsignedShort;
    fn color(self) -> f32 {
        self as f32 / u16::MAX as f32
    }
    fn color_index(self) -> f64 {
        self as f64
    }
    fn stencil_index(self) -> f64 {
        self as f64
    }
    fn from_color(c: f32) -> Self {
        (c * u16::MAX as f32).round_ties_even() as u16
    }
    fn from_index(i: f64) -> Self {
        i as u16
    }
}

/// An entry as `name` stores it (§3.6.3).
fn stored<T: MapValue>(name: PixelMapName, v: T) -> f64 {
    match name {
        PixelMapName::IToI => v.color_index(),
        PixelMapName::SToS => v.stencil_index(),
        // NaN becomes 0.
        _ => {
            let c = v.color();
            if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) as f64 }
        }
    }
}

/// A stored entry as `T` (§6.1.3).
fn returned<T: MapValue>(name: PixelMapName, v: f64) -> T {
    if name.holds_indices() { T::from_index(v) } else { T::from_color(v as f32) }
}

/// Where `glPixelMap` reads its entries from.
#[derive(Debug, Clone, Copy)]
enum MapSource<'a, T> {
    Client(&'a [T]),
    /// A byte offset into the buffer bound to `GL_PIXEL_UNPACK_BUFFER`.
    Buffer(usize),
}

/// Where `glGetPixelMap` writes its entries to.
#[derive(Debug)]
enum MapDest<'a, T> {
    Client(&'a mut [T]),
    /// A byte offset into the buffer bound to `GL_PIXEL_PACK_BUFFER`.
    Buffer(usize),
}

/// Runs `f` on bytes `offset .. offset + extent` of a pixel buffer's store (§4.3.5).
fn with_buffer_bytes<R>(
    call: &'static str,
    buffer: Option<Arc<Buffer>>,
    target: &str,
    offset: usize,
    extent: usize,
    f: impl FnOnce(&mut [u8]) -> R,
) -> GlResult<R> {
    let Some(buffer) = buffer else {
        return Err(GlError::invalid_operation(call, format!("no buffer is bound to {target}")));
    };
    // Lock order: the context's state (held by the caller), then the object.
    let mut store = lock(&buffer.store);
    if store.mapped {
        return Err(GlError::invalid_operation(call, format!("the buffer bound to {target} is mapped")));
    }
    let size = store.data.len();
    match offset.checked_add(extent).filter(|&end| end <= size) {
        Some(end) => Ok(f(&mut store.data[offset..end])),
        None => Err(GlError::invalid_operation(
            call,
            format!("the map needs bytes {offset}..{offset}+{extent} of a {size}-byte buffer"),
        )),
    }
}

impl Gl {
    /// Checks a `glPixelMap` call up to its values: the map it names.
    fn plan_pixel_map(&self, call: &'static str, map: GLenum, mapsize: GLsizei) -> GlResult<PixelMapName> {
        if self.in_begin_end() {
            return Err(GlError::invalid_operation(call, "not allowed between glBegin and glEnd"));
        }
        // GL 2.1 §3.6.3; the size first, as Mesa.
        if !(1..=MAX_PIXEL_MAP_TABLE as GLsizei).contains(&mapsize) {
            return Err(GlError::invalid_value(
                call,
                format!("mapsize {mapsize} is outside 1..={MAX_PIXEL_MAP_TABLE}"),
            ));
        }
        let name = PixelMapName::try_from(map).map_err(|e| GlError::invalid_enum(call, "map", e))?;
        if name.indexed_by_index() && !(mapsize as u32).is_power_of_two() {
            return Err(GlError::invalid_value(
                call,
                format!("mapsize {mapsize} of a map indexed by indices is not a power of two"),
            ));
        }
        Ok(name)
    }

    fn pixel_map_from<T: MapValue>(&mut self, map: GLenum, mapsize: GLsizei, source: MapSource<'_, T>) {
        if self.lists.recording {
            // GL 2.1 §5.4: the values are read when the command is compiled.
            let n = mapsize.clamp(0, 256) as usize;
            let bytes: Box<[u8]> = match source {
                MapSource::Client(values) => bytemuck::cast_slice(&values[..n.min(values.len())]).into(),
                MapSource::Buffer(offset) => {
                    let buffer = self.state.buffers.pixel_unpack.clone();
                    let extent = n * std::mem::size_of::<T>();
                    with_buffer_bytes(T::SET, buffer, "GL_PIXEL_UNPACK_BUFFER", offset, extent, |b| {
                        (*b).into()
                    })
                    .unwrap_or_default()
                }
            };
            let cmd = PixelMapCommand { map, mapsize, ty: T::LIST_TYPE, bytes };
            return self.compile(Command::PixelMap(Box::new(cmd)));
        }
        let r = self.plan_pixel_map(T::SET, map, mapsize).and_then(|name| {
            let n = mapsize as usize;
            let values: Vec<f64> = match source {
                MapSource::Client(values) => {
                    let Some(values) = values.get(..n) else {
                        return Err(GlError::invalid_operation(
                            T::SET,
                            format!("values holds {} entries; mapsize is {n}", values.len()),
                        ));
                    };
                    values.iter().map(|&v| stored(name, v)).collect()
                }
                MapSource::Buffer(offset) => {
                    let buffer = self.state.buffers.pixel_unpack.clone();
                    let size = std::mem::size_of::<T>();
                    with_buffer_bytes(T::SET, buffer, "GL_PIXEL_UNPACK_BUFFER", offset, n * size, |bytes| {
                        bytes
                            .chunks_exact(size)
                            .map(|e| stored(name, bytemuck::pod_read_unaligned::<T>(e)))
                            .collect()
                    })?
                }
            };
            self.state.pixel_maps.set(name, values);
            Ok(())
        });
        self.record(r)
    }

    /// # Safety
    /// Without an unpack buffer, a non-null `values` must be valid for `mapsize` reads.
    unsafe fn pixel_map_raw<T: MapValue>(&mut self, map: GLenum, mapsize: GLsizei, values: *const T) {
        if self.state.buffers.pixel_unpack.is_some() {
            return self.pixel_map_from::<T>(map, mapsize, MapSource::Buffer(values as usize));
        }
        if self.lists.recording {
            // Validation waits for the list's execution; the values are read now.
            if values.is_null() && (1..=256).contains(&mapsize) && PixelMapName::try_from(map).is_ok() {
                return self.fail(GlError::invalid_value(T::SET, "values is a null pointer"));
            }
            let values = if values.is_null() || !(1..=256).contains(&mapsize) {
                &[][..]
            } else {
                // SAFETY: the caller's contract; 1 ≤ mapsize ≤ 256.
                unsafe { std::slice::from_raw_parts(values, mapsize as usize) }
            };
            return self.pixel_map_from(map, mapsize, MapSource::Client(values));
        }
        if let Err(e) = self.plan_pixel_map(T::SET, map, mapsize) {
            return self.errors.record(e);
        }
        if values.is_null() {
            return self.errors.record(GlError::invalid_value(T::SET, "values is a null pointer"));
        }
        // SAFETY: the caller's contract; 1 ≤ mapsize ≤ 256 (checked above).
        let values = unsafe { std::slice::from_raw_parts(values, mapsize as usize) };
        self.pixel_map_from(map, mapsize, MapSource::Client(values))
    }

    /// `glPixelMapfv` from client memory, for Rust callers (the unpack buffer is not
    /// consulted): the first `mapsize` entries of `values`; fewer is
    /// `GL_INVALID_OPERATION`.
    pub fn pixel_mapfv(&mut self, map: GLenum, mapsize: GLsizei, values: &[GLfloat]) {
        self.pixel_map_from(map, mapsize, MapSource::Client(values))
    }

    /// `glPixelMapuiv` from client memory, for Rust callers.
    pub fn pixel_mapuiv(&mut self, map: GLenum, mapsize: GLsizei, values: &[GLuint]) {
        self.pixel_map_from(map, mapsize, MapSource::Client(values))
    }

    /// `glPixelMapusv` from client memory, for Rust callers.
    pub fn pixel_mapusv(&mut self, map: GLenum, mapsize: GLsizei, values: &[GLushort]) {
        self.pixel_map_from(map, mapsize, MapSource::Client(values))
    }

    /// `glPixelMapfv` from the buffer bound to `GL_PIXEL_UNPACK_BUFFER`, at byte `offset`.
    pub fn pixel_mapfv_from_unpack_buffer(&mut self, map: GLenum, mapsize: GLsizei, offset: usize) {
        self.pixel_map_from::<GLfloat>(map, mapsize, MapSource::Buffer(offset))
    }

    /// `glPixelMapuiv` from the buffer bound to `GL_PIXEL_UNPACK_BUFFER`, at byte `offset`.
    pub fn pixel_mapuiv_from_unpack_buffer(&mut self, map: GLenum, mapsize: GLsizei, offset: usize) {
        self.pixel_map_from::<GLuint>(map, mapsize, MapSource::Buffer(offset))
    }

    /// `glPixelMapusv` from the buffer bound to `GL_PIXEL_UNPACK_BUFFER`, at byte `offset`.
    pub fn pixel_mapusv_from_unpack_buffer(&mut self, map: GLenum, mapsize: GLsizei, offset: usize) {
        self.pixel_map_from::<GLushort>(map, mapsize, MapSource::Buffer(offset))
    }

    /// `glPixelMapfv` as the C API has it: with an unpack buffer bound `values` is a byte
    /// offset into it; otherwise `mapsize` entries of client memory (null:
    /// `GL_INVALID_VALUE`).
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `values` must be valid for `mapsize` reads.
    pub unsafe fn pixel_mapfv_raw(&mut self, map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
        // SAFETY: the caller's contract.
        unsafe { self.pixel_map_raw(map, mapsize, values) }
    }

    /// `glPixelMapuiv` as the C API has it (see [`pixel_mapfv_raw`](Self::pixel_mapfv_raw)).
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `values` must be valid for `mapsize` reads.
    pub unsafe fn pixel_mapuiv_raw(&mut self, map: GLenum, mapsize: GLsizei, values: *const GLuint) {
        // SAFETY: the caller's contract.
        unsafe { self.pixel_map_raw(map, mapsize, values) }
    }

    /// `glPixelMapusv` as the C API has it (see [`pixel_mapfv_raw`](Self::pixel_mapfv_raw)).
    ///
    /// # Safety
    /// Without an unpack buffer, a non-null `values` must be valid for `mapsize` reads.
    pub unsafe fn pixel_mapusv_raw(&mut self, map: GLenum, mapsize: GLsizei, values: *const GLushort) {
        // SAFETY: the caller's contract.
        unsafe { self.pixel_map_raw(map, mapsize, values) }
    }

    // ---- glGetPixelMap -----------------------------------------------------------------

    fn plan_get_pixel_map(&self, call: &'static str, map: GLenum) -> GlResult<PixelMapName> {
        if self.in_begin_end() {
            return Err(GlError::invalid_operation(call, "not allowed between glBegin and glEnd"));
        }
        PixelMapName::try_from(map).map_err(|e| GlError::invalid_enum(call, "map", e))
    }

    fn get_pixel_map_into<T: MapValue>(&mut self, map: GLenum, dest: MapDest<'_, T>) {
        let r = self.plan_get_pixel_map(T::GET, map).and_then(|name| {
            let values = self.state.pixel_maps.get(name);
            match dest {
                MapDest::Client(out) => {
                    let Some(out) = out.get_mut(..values.len()) else {
                        return Err(GlError::invalid_operation(
                            T::GET,
                            format!(
                                "the destination holds {} entries; the map has {}",
                                out.len(),
                                values.len()
                            ),
                        ));
                    };
                    for (slot, &v) in out.iter_mut().zip(values) {
                        *slot = returned(name, v);
                    }
                    Ok(())
                }
                MapDest::Buffer(offset) => {
                    let buffer = self.state.buffers.pixel_pack.clone();
                    let size = std::mem::size_of::<T>();
                    let extent = values.len() * size;
                    with_buffer_bytes(T::GET, buffer, "GL_PIXEL_PACK_BUFFER", offset, extent, |bytes| {
                        for (e, &v) in bytes.chunks_exact_mut(size).zip(values) {
                            e.copy_from_slice(bytemuck::bytes_of(&returned::<T>(name, v)));
                        }
                    })
                }
            }
        });
        self.record(r)
    }

    /// # Safety
    /// Without a pack buffer, a non-null `values` must be valid for as many writes as
    /// the map has entries.
    unsafe fn get_pixel_map_raw<T: MapValue>(&mut self, map: GLenum, values: *mut T) {
        if self.state.buffers.pixel_pack.is_some() {
            return self.get_pixel_map_into::<T>(map, MapDest::Buffer(values as usize));
        }
        let name = match self.plan_get_pixel_map(T::GET, map) {
            Ok(name) => name,
            Err(e) => return self.errors.record(e),
        };
        if values.is_null() {
            return self.errors.record(GlError::invalid_value(T::GET, "values is a null pointer"));
        }
        let n = self.state.pixel_maps.get(name).len();
        // SAFETY: the caller's contract (n ≥ 1, the map's size).
        let out = unsafe { std::slice::from_raw_parts_mut(values, n) };
        self.get_pixel_map_into(map, MapDest::Client(out))
    }

    /// `glGetPixelMapfv` into client memory, for Rust callers (the pack buffer is not
    /// consulted): `out` shorter than the map is `GL_INVALID_OPERATION`, nothing written.
    pub fn get_pixel_mapfv(&mut self, map: GLenum, out: &mut [GLfloat]) {
        self.get_pixel_map_into(map, MapDest::Client(out))
    }

    /// `glGetPixelMapuiv` into client memory, for Rust callers.
    pub fn get_pixel_mapuiv(&mut self, map: GLenum, out: &mut [GLuint]) {
        self.get_pixel_map_into(map, MapDest::Client(out))
    }

    /// `glGetPixelMapusv` into client memory, for Rust callers.
    pub fn get_pixel_mapusv(&mut self, map: GLenum, out: &mut [GLushort]) {
        self.get_pixel_map_into(map, MapDest::Client(out))
    }

    /// `glGetPixelMapfv` into the buffer bound to `GL_PIXEL_PACK_BUFFER`, at byte `offset`.
    pub fn get_pixel_mapfv_to_pack_buffer(&mut self, map: GLenum, offset: usize) {
        self.get_pixel_map_into::<GLfloat>(map, MapDest::Buffer(offset))
    }

    /// `glGetPixelMapuiv` into the buffer bound to `GL_PIXEL_PACK_BUFFER`, at byte `offset`.
    pub fn get_pixel_mapuiv_to_pack_buffer(&mut self, map: GLenum, offset: usize) {
        self.get_pixel_map_into::<GLuint>(map, MapDest::Buffer(offset))
    }

    /// `glGetPixelMapusv` into the buffer bound to `GL_PIXEL_PACK_BUFFER`, at byte `offset`.
    pub fn get_pixel_mapusv_to_pack_buffer(&mut self, map: GLenum, offset: usize) {
        self.get_pixel_map_into::<GLushort>(map, MapDest::Buffer(offset))
    }

    /// `glGetPixelMapfv` as the C API has it: with a pack buffer bound `values` is a byte
    /// offset into it; otherwise client memory for the map's entries (null:
    /// `GL_INVALID_VALUE`).
    ///
    /// # Safety
    /// Without a pack buffer, a non-null `values` must be valid for as many writes as
    /// the map has entries (`GL_PIXEL_MAP_*_SIZE`).
    pub unsafe fn get_pixel_mapfv_raw(&mut self, map: GLenum, values: *mut GLfloat) {
        // SAFETY: the caller's contract.
        unsafe { self.get_pixel_map_raw(map, values) }
    }

    /// `glGetPixelMapuiv` as the C API has it (see
    /// [`get_pixel_mapfv_raw`](Self::get_pixel_mapfv_raw)).
    ///
    /// # Safety
    /// As for `get_pixel_mapfv_raw`.
    pub unsafe fn get_pixel_mapuiv_raw(&mut self, map: GLenum, values: *mut GLuint) {
        // SAFETY: the caller's contract.
        unsafe { self.get_pixel_map_raw(map, values) }
    }

    /// `glGetPixelMapusv` as the C API has it (see
    /// [`get_pixel_mapfv_raw`](Self::get_pixel_mapfv_raw)).
    ///
    /// # Safety
    /// As for `get_pixel_mapfv_raw`.
    pub unsafe fn get_pixel_mapusv_raw(&mut self, map: GLenum, values: *mut GLushort) {
        // SAFETY: the caller's contract.
        unsafe { self.get_pixel_map_raw(map, values) }
    }

    /// The value of `pname` if it names a pixel map size or the maximum (table 6.18, 6.35).
    pub(crate) fn query_pixel_map(&self, pname: GLenum) -> Option<StateValue> {
        if pname == gl::MAX_PIXEL_MAP_TABLE {
            return Some(StateValue::integer(MAX_PIXEL_MAP_TABLE as i64));
        }
        let name = PixelMapName::from_size_enum(pname)?;
        Some(StateValue::integer(self.state.pixel_maps.get(name).len() as i64))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_convert_in_by_the_maps_kind() {
        use PixelMapName::*;
        assert_eq!(stored(RToR, 1.5f32), 1.0);
        assert_eq!(stored(RToR, f32::NAN), 0.0);
        assert_eq!(stored(IToG, u32::MAX), 1.0);
        assert_eq!(stored(IToG, 0x8000u16), (0x8000 as f32 / 65535.0) as f64);
        assert_eq!(stored(IToI, 2.75f32), 2.75);
        assert_eq!(stored(IToI, u32::MAX), u32::MAX as f64);
        assert_eq!(stored(SToS, 2.5f32), 3.0);
        assert_eq!(stored(SToS, -2.5f32), -3.0);
        assert_eq!(stored(SToS, 70000u32), 70000.0);
    }

    #[test]
    fn entries_convert_out_by_table_4_9_or_as_integers() {
        use PixelMapName::*;
        assert_eq!(returned::<GLuint>(AToA, 1.0), u32::MAX);
        assert_eq!(returned::<GLushort>(AToA, 0.5), 32768); // 32767.5, ties to even
        assert_eq!(returned::<GLushort>(IToI, 2.75), 2);
        assert_eq!(returned::<GLushort>(SToS, 70000.0), u16::MAX);
        assert_eq!(returned::<GLuint>(SToS, -3.0), 0);
        assert_eq!(returned::<GLfloat>(SToS, -3.0), -3.0);
    }
}
