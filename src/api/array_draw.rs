//! Drawing from vertex arrays (GL 2.1 §2.8): `glArrayElement`, `glDrawArrays`,
//! `glMultiDrawArrays`, `glDrawElements`, `glDrawRangeElements`, `glMultiDrawElements`,
//! with arrays and indices in client memory or in buffer objects (§2.9.1–2.9.2).
//!
//! A draw decodes its vertex indices first, into [`Scratch::indices`] (`first ..
//! first + count` for `glDrawArrays`, the element values for `glDrawElements`), each
//! sub-draw of a multi-draw being a run of that list; then it checks every array it
//! will read against the largest index (below), and only then fetches and draws. Each
//! enabled array is resolved once per draw into a [`Fetch`], a function monomorphised
//! for its (component type, size, normalisation), and read in bulk into the context's
//! reused `VertexBatch`, one attribute at a time (one buffer lock at a time); arrays not
//! enabled keep the current value as one uniform value. The batch then takes the path
//! of immediate mode's `glEnd`. An indexed run whose indices repeat goes through a
//! post-transform cache ([`Scratch::cache`]): the batch holds each distinct vertex once,
//! and primitives are assembled through the run's element list. Current values are left as they were after a draw (GL
//! 2.1 §2.8 makes them indeterminate; Mesa leaves them); `glArrayElement` sets them as
//! the equivalent `glColor`, `glNormal`, … commands would.
//!
//! Errors, checked before anything is drawn (a draw that errors draws nothing):
//! - an array or the index list in a **mapped** buffer is `GL_INVALID_OPERATION`
//!   (§2.9.1);
//! - an index whose element would lie **past the end of its array's buffer**, or an
//!   index list past the end of the element buffer, is `GL_INVALID_OPERATION`: minigl
//!   chooses to reject such a draw whole rather than skip vertices (GL leaves the result
//!   undefined; it never reads out of bounds);
//! - an enabled array in client memory with a **null pointer**, or one whose buffer was
//!   deleted under it, is `GL_INVALID_OPERATION` (DESIGN.md, principle 8): the
//!   fault is state set earlier. Null client *indices* (an argument of this call, with
//!   no element buffer bound) are `GL_INVALID_VALUE`, as every null pointer argument
//!   where GL needs memory is (`gl.rs`).
//!
//! Client memory is read in exactly one place, [`client_bytes`]: GL's contract is that
//! an enabled client array's pointer is valid for every element a draw reads, and the
//! `unsafe` draw commands pass that contract on to their callers.

use super::Gl;
use super::draw::Batch;
use super::immediate::{signed_to_float, unsigned_to_float};
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::lock;
use crate::pipeline::assembly::PrimitiveMode;
use crate::pipeline::vertex::Attribute;
use crate::state::arrays::{ArrayPointer, ArraySource, ComponentType, MAX_VERTEX_ATTRIBS};
use crate::state::enable::MAX_TEXTURE_UNITS;
use crate::types::*;
use glam::Vec4;

/// Index lists reused from draw to draw.
#[derive(Debug, Default)]
pub struct Scratch {
    /// The vertex indices of the draw, all sub-draws one after the other.
    indices: Vec<u32>,
    /// Each sub-draw's range in `indices`.
    runs: Vec<std::ops::Range<usize>>,
    /// The indices came from an index list (`glDrawElements` and kin), so they may
    /// repeat: worth the post-transform cache.
    indexed: bool,
    /// The post-transform cache of one run ([`Scratch::cache`]): per index value in the
    /// run's range, its vertex in the batch (`u32::MAX`: none yet); the distinct
    /// indices in first-use order, which the batch is fetched from; and the run as
    /// positions in that batch.
    slots: Vec<u32>,
    unique: Vec<u32>,
    elements: Vec<u32>,
    /// `glMultiDrawElements` from C: its index-list pointers as offsets (reused).
    pub(crate) offsets: Vec<usize>,
}

impl Scratch {
    /// The element list of the last cached run, indices into the array batch.
    pub(crate) fn elements(&self) -> &[u32] {
        &self.elements
    }

    /// Builds the post-transform cache of `indices[run]`: each distinct index is
    /// fetched and shaded once. False, building nothing, when no index repeats or the
    /// indices spread over a range too wide for the table (then the run is fetched
    /// index by index).
    fn cache(&mut self, run: std::ops::Range<usize>) -> bool {
        let list = &self.indices[run];
        let (Some(&min), Some(&max)) = (list.iter().min(), list.iter().max()) else { return false };
        let range = (max - min) as usize + 1;
        if range > 4 * list.len() + 256 {
            return false;
        }
        self.slots.clear();
        self.slots.resize(range, u32::MAX);
        self.unique.clear();
        self.elements.clear();
        for &i in list {
            let slot = &mut self.slots[(i - min) as usize];
            if *slot == u32::MAX {
                *slot = self.unique.len() as u32;
                self.unique.push(i);
            }
            self.elements.push(*slot);
        }
        self.unique.len() < list.len()
    }
}

/// One element of every array (`None`: the array is disabled), as `glArrayElement`
/// fetches it.
struct Element {
    edge: Option<[f32; 4]>,
    texcoords: [Option<[f32; 4]>; MAX_TEXTURE_UNITS],
    color: Option<[f32; 4]>,
    secondary: Option<[f32; 4]>,
    fog: Option<[f32; 4]>,
    index: Option<[f32; 4]>,
    normal: Option<[f32; 4]>,
    generic: [Option<[f32; 4]>; MAX_VERTEX_ATTRIBS],
    vertex: Option<[f32; 4]>,
}

/// Reads one element from the start of a byte slice as four floats, the missing
/// components (0, 0, 0, 1).
type Fetch = fn(&[u8]) -> [f32; 4];

/// A component type as stored in memory (native byte order, any alignment).
trait Scalar: Copy {
    const BYTES: usize;
    fn read(bytes: &[u8]) -> Self;
    fn plain(self) -> f32;
    /// GL 2.1 table 2.9.
    fn normalized(self) -> f32;
}

macro_rules! scalars {
    ($($ty:ty: |$c:ident| $normalized:expr;)*) => {$(
        impl Scalar for $ty {
            const BYTES: usize = std::mem::size_of::<$ty>();
            #[inline]
            fn read(bytes: &[u8]) -> Self {
                let mut raw = [0u8; std::mem::size_of::<$ty>()];
                raw.copy_from_slice(&bytes[..Self::BYTES]);
                <$ty>::from_ne_bytes(raw)
            }
            #[inline]
            fn plain(self) -> f32 {
                self as f32
            }
            #[inline]
            fn normalized(self) -> f32 {
                let $c = self;
                $normalized
            }
        }
    )*};
}

scalars! {
    i8: |c| signed_to_float(c.into(), 8);
    u8: |c| unsigned_to_float(c.into(), u8::MAX.into());
    i16: |c| signed_to_float(c.into(), 16);
    u16: |c| unsigned_to_float(c.into(), u16::MAX.into());
    i32: |c| signed_to_float(c, 32);
    u32: |c| unsigned_to_float(c, u32::MAX);
    f32: |c| c;
    f64: |c| c as f32;
}

fn read<T: Scalar, const N: usize, const NORMALIZED: bool>(bytes: &[u8]) -> [f32; 4] {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    for (k, o) in out.iter_mut().enumerate().take(N) {
        let c = T::read(&bytes[k * T::BYTES..]);
        *o = if NORMALIZED { c.normalized() } else { c.plain() };
    }
    out
}

fn fetch_of<T: Scalar>(size: u8, normalized: bool) -> Fetch {
    match (size, normalized) {
        (1, false) => read::<T, 1, false>,
        (2, false) => read::<T, 2, false>,
        (3, false) => read::<T, 3, false>,
        (4, false) => read::<T, 4, false>,
        (1, true) => read::<T, 1, true>,
        (2, true) => read::<T, 2, true>,
        (3, true) => read::<T, 3, true>,
        _ => read::<T, 4, true>,
    }
}

/// The fetcher of an array's format, chosen once per draw.
fn fetcher(array: &ArrayPointer) -> Fetch {
    let (size, n) = (array.size, array.normalized);
    match array.ty {
        ComponentType::Byte => fetch_of::<i8>(size, n),
        ComponentType::UnsignedByte => fetch_of::<u8>(size, n),
        ComponentType::Short => fetch_of::<i16>(size, n),
        ComponentType::UnsignedShort => fetch_of::<u16>(size, n),
        ComponentType::Int => fetch_of::<i32>(size, n),
        ComponentType::UnsignedInt => fetch_of::<u32>(size, n),
        ComponentType::Float => fetch_of::<f32>(size, n),
        ComponentType::Double => fetch_of::<f64>(size, n),
    }
}

/// Client array pointers below this are null (see [`with_array_bytes`]).
const NULL_PAGE: usize = 4096;

/// Client memory as bytes: the one place minigl reads through a pointer an
/// application gave for later use.
///
/// # Safety
/// `address` must be valid for `len` bytes of reads (GL's contract for the pointer of
/// an enabled client array or of client indices, for the elements a draw reads).
unsafe fn client_bytes<'a>(address: usize, len: usize) -> &'a [u8] {
    // SAFETY: the caller's contract; `u8` has no alignment.
    unsafe { std::slice::from_raw_parts(address as *const u8, len) }
}

/// Runs `f` on the bytes of `array` from its first element through element `max`
/// (checked as the top of this file says). With a buffer, its lock is held meanwhile.
///
/// # Safety
/// A client array's pointer must be valid for elements `0..=max`.
unsafe fn with_array_bytes<R>(
    call: &'static str,
    array: &ArrayPointer,
    max: u32,
    f: impl FnOnce(&[u8]) -> R,
) -> GlResult<R> {
    let len = max as usize * array.step() + array.element_bytes();
    match &array.source {
        ArraySource::Client => {
            // An address in the first page is null plus an offset (what
            // glInterleavedArrays(format, stride, NULL) sets, as the spec's equivalent
            // commands do): no system maps page zero, so it is null, never read.
            if array.pointer < NULL_PAGE {
                return Err(GlError::invalid_operation(call, "an enabled array has a null pointer"));
            }
            // SAFETY: the caller's contract.
            Ok(f(unsafe { client_bytes(array.pointer, len) }))
        }
        ArraySource::Buffer(buffer) => {
            let store = lock(&buffer.store);
            if store.mapped {
                return Err(GlError::invalid_operation(
                    call,
                    format!("array buffer {} is mapped", buffer.name),
                ));
            }
            match array.pointer.checked_add(len) {
                Some(end) if end <= store.data.len() => Ok(f(&store.data[array.pointer..end])),
                _ => Err(GlError::invalid_operation(
                    call,
                    format!(
                        "vertex {max} lies past the end of array buffer {} ({} bytes)",
                        buffer.name,
                        store.data.len()
                    ),
                )),
            }
        }
        ArraySource::Deleted => {
            Err(GlError::invalid_operation(call, "an enabled array's buffer was deleted"))
        }
    }
}

/// Fills `attribute` with one value per index from `array`.
///
/// # Safety
/// As [`with_array_bytes`], for the largest of `indices`.
unsafe fn fill<T: crate::pipeline::vertex::SameBits>(
    call: &'static str,
    attribute: &mut Attribute<T>,
    array: &ArrayPointer,
    indices: &[u32],
    max: u32,
    convert: impl Fn([f32; 4]) -> T,
) -> GlResult {
    let (fetch, step) = (fetcher(array), array.step());
    // SAFETY: the caller's contract.
    unsafe {
        with_array_bytes(call, array, max, |bytes| {
            attribute.set_per_vertex(indices.iter().map(|&i| convert(fetch(&bytes[i as usize * step..]))))
        })
    }?
    .map_err(|_| GlError::out_of_memory(call, "the vertex batch cannot grow"))
}

/// Decodes `count` indices of `ty` from `bytes` onto `out`.
fn decode_indices(ty: GLenum, bytes: &[u8], out: &mut Vec<u32>) {
    match ty {
        gl::UNSIGNED_BYTE => out.extend(bytes.iter().map(|&b| b as u32)),
        gl::UNSIGNED_SHORT => out.extend(bytes.chunks_exact(2).map(|c| u16::read(c) as u32)),
        _ => out.extend(bytes.chunks_exact(4).map(u32::read)),
    }
}

fn index_bytes(call: &'static str, ty: GLenum) -> GlResult<usize> {
    match ty {
        gl::UNSIGNED_BYTE => Ok(1),
        gl::UNSIGNED_SHORT => Ok(2),
        gl::UNSIGNED_INT => Ok(4),
        other => Err(GlError::invalid_enum(call, "type", other)),
    }
}

fn decode_mode(call: &'static str, mode: GLenum) -> GlResult<PrimitiveMode> {
    PrimitiveMode::try_from(mode).map_err(|m| GlError::invalid_enum(call, "mode", m))
}

fn checked_count(call: &'static str, count: GLsizei) -> GlResult<usize> {
    if count < 0 {
        return Err(GlError::invalid_value(call, format!("count {count} is negative")));
    }
    Ok(count as usize)
}

impl Gl {
    /// The array fixed function takes positions from: generic attribute 0 when its array
    /// is enabled, else the vertex array (GL 2.1 §2.8), else none (nothing is drawn).
    fn position_array(&self) -> Option<&ArrayPointer> {
        let a = &self.state.arrays;
        [&a.generic[0], &a.vertex].into_iter().find(|p| p.enabled)
    }

    /// Appends `count` indices of `ty` at `indices` (an offset into the element array
    /// buffer, or client memory) to the scratch list as one run.
    ///
    /// # Safety
    /// Without an element buffer, `indices` must be valid for `count` indices.
    unsafe fn push_elements(
        &mut self,
        call: &'static str,
        count: usize,
        ty: GLenum,
        indices: usize,
    ) -> GlResult {
        let size = index_bytes(call, ty)?;
        let len = count
            .checked_mul(size)
            .ok_or_else(|| GlError::invalid_value(call, format!("count {count} is too large")))?;
        let out = &mut self.array_scratch.indices;
        let start = out.len();
        out.try_reserve(count).map_err(|_| GlError::out_of_memory(call, "no room for the indices"))?;
        match &self.state.arrays.element_array {
            Some(buffer) => {
                let store = lock(&buffer.store);
                if store.mapped {
                    return Err(GlError::invalid_operation(
                        call,
                        format!("element buffer {} is mapped", buffer.name),
                    ));
                }
                match indices.checked_add(len) {
                    Some(end) if end <= store.data.len() => {
                        decode_indices(ty, &store.data[indices..end], out)
                    }
                    _ => {
                        return Err(GlError::invalid_operation(
                            call,
                            format!("the indices lie past the end of element buffer {}", buffer.name),
                        ));
                    }
                }
            }
            None if count == 0 => {}
            None if indices == 0 => return Err(GlError::invalid_value(call, "indices is a null pointer")),
            // SAFETY: the caller's contract.
            None => decode_indices(ty, unsafe { client_bytes(indices, len) }, out),
        }
        self.array_scratch.runs.push(start..start + count);
        Ok(())
    }

    fn clear_runs(&mut self) {
        self.array_scratch.indices.clear();
        self.array_scratch.runs.clear();
    }

    /// Draws the runs of the scratch index list in `mode`: checks every array the draw
    /// reads against the largest index, then fetches and draws run by run.
    ///
    /// # Safety
    /// Every enabled client array read must be valid for the largest index.
    /// Checks every array a draw reads up to vertex `max`: the position, and the enabled
    /// attributes (buffer bounds, mapped buffers, null pointers).
    ///
    /// # Safety
    /// As [`draw_runs`](Self::draw_runs).
    unsafe fn check_arrays(&self, call: &'static str, max: u32) -> GlResult {
        let Some(position) = self.position_array() else { return Ok(()) };
        let a = &self.state.arrays;
        // The arrays fixed function reads: the position, and the enabled attributes.
        let attributes = [&a.color, &a.secondary_color, &a.normal, &a.fog_coord, &a.edge_flag];
        let enabled = attributes.into_iter().chain(&a.texcoords).filter(|p| p.enabled);
        for array in std::iter::once(position).chain(enabled) {
            // SAFETY: the caller's contract.
            unsafe { with_array_bytes(call, array, max, |_| ()) }?;
        }
        Ok(())
    }

    unsafe fn draw_runs(&mut self, call: &'static str, mode: PrimitiveMode) -> GlResult {
        let Some(max) = self.array_scratch.indices.iter().copied().max() else { return Ok(()) };
        if self.position_array().is_none() {
            return Ok(());
        }
        // SAFETY: the caller's contract.
        unsafe { self.check_arrays(call, max) }?;
        // The batch's uniform values are the current ones; its material is the current
        // one, not the last glBegin's (draw_state reads `immediate_materials`).
        self.immediate_materials.clear();
        for r in 0..self.array_scratch.runs.len() {
            let run = self.array_scratch.runs[r].clone();
            let cached = self.array_scratch.indexed && self.array_scratch.cache(run.clone());
            // SAFETY: the caller's contract.
            unsafe { self.fetch_run(call, run, cached, max) }?;
            self.draw_batch(mode, if cached { Batch::ArrayElements } else { Batch::Arrays });
        }
        Ok(())
    }

    /// While a list is compiled: the runs of the scratch index list as the commands
    /// they are equivalent to (GL 2.1 §2.8), `glBegin(mode)`, a `glArrayElement` per
    /// index, `glEnd`, recorded with the arrays' values (§5.4: arrays are dereferenced
    /// at compile time).
    ///
    /// # Safety
    /// As [`draw_runs`](Self::draw_runs).
    unsafe fn compile_runs(&mut self, call: &'static str, mode: GLenum) -> GlResult {
        let Some(max) = self.array_scratch.indices.iter().copied().max() else { return Ok(()) };
        if self.position_array().is_none() {
            return Ok(());
        }
        // SAFETY: the caller's contract.
        unsafe { self.check_arrays(call, max) }?;
        let indices = std::mem::take(&mut self.array_scratch.indices);
        let runs = std::mem::take(&mut self.array_scratch.runs);
        let mut r = Ok(());
        for run in &runs {
            self.begin(mode);
            for &i in &indices[run.clone()] {
                // SAFETY: the caller's contract.
                match unsafe { self.fetch_element(call, i) } {
                    Ok(element) => self.apply_element(element),
                    Err(e) => {
                        r = Err(e);
                        break;
                    }
                }
            }
            self.end();
            if r.is_err() {
                break;
            }
        }
        self.array_scratch.indices = indices;
        self.array_scratch.runs = runs;
        r
    }

    /// Fills the array batch with the vertices of `indices[run]`, or with the cached
    /// run's distinct vertices.
    ///
    /// # Safety
    /// As [`draw_runs`](Self::draw_runs).
    unsafe fn fetch_run(
        &mut self,
        call: &'static str,
        run: std::ops::Range<usize>,
        cached: bool,
        max: u32,
    ) -> GlResult {
        let a = &self.state.arrays;
        let b = &mut self.array_vertices;
        let scratch = &self.array_scratch;
        let indices = if cached { &scratch.unique[..] } else { &scratch.indices[run] };
        b.start(&self.state.current);
        let position =
            [&a.generic[0], &a.vertex].into_iter().find(|p| p.enabled).expect("checked by draw_runs");
        let oom = |_| GlError::out_of_memory(call, "the vertex batch cannot grow");
        b.positions.try_reserve(indices.len()).map_err(oom)?;
        let (fetch, step) = (fetcher(position), position.step());
        // SAFETY (this block): the caller's contract.
        unsafe {
            with_array_bytes(call, position, max, |bytes| {
                let positions = indices.iter().map(|&i| Vec4::from_array(fetch(&bytes[i as usize * step..])));
                b.positions.extend(positions)
            })?;
            if a.color.enabled {
                fill(call, &mut b.color, &a.color, indices, max, |c| c)?;
            }
            if a.secondary_color.enabled {
                fill(call, &mut b.secondary_color, &a.secondary_color, indices, max, |c| c)?;
            }
            if a.normal.enabled {
                fill(call, &mut b.normal, &a.normal, indices, max, |[x, y, z, _]| [x, y, z])?;
            }
            if a.fog_coord.enabled {
                fill(call, &mut b.fog_coord, &a.fog_coord, indices, max, |[f, ..]| f)?;
            }
            if a.edge_flag.enabled {
                fill(call, &mut b.edge_flag, &a.edge_flag, indices, max, |[e, ..]| e != 0.0)?;
            }
            for (unit, array) in a.texcoords.iter().enumerate().filter(|(_, p)| p.enabled) {
                fill(call, &mut b.texcoords[unit], array, indices, max, |t| t)?;
            }
        }
        Ok(())
    }

    /// `glDrawArrays` (GL 2.1 §2.8): vertices `first .. first + count` in `mode`.
    ///
    /// # Safety
    /// Every enabled array in client memory must be valid for those elements.
    pub unsafe fn draw_arrays(&mut self, mode: GLenum, first: GLint, count: GLsizei) {
        const CALL: &str = "glDrawArrays";
        // SAFETY: the caller's contract.
        unsafe { self.multi_draw_arrays_named(CALL, mode, &[first], &[count]) }
    }

    /// `glMultiDrawArrays` (GL 1.4): `glDrawArrays` for each (first, count) pair.
    ///
    /// # Safety
    /// As [`draw_arrays`](Self::draw_arrays), for every pair.
    pub unsafe fn multi_draw_arrays(&mut self, mode: GLenum, first: &[GLint], count: &[GLsizei]) {
        // SAFETY: the caller's contract.
        unsafe { self.multi_draw_arrays_named("glMultiDrawArrays", mode, first, count) }
    }

    unsafe fn multi_draw_arrays_named(
        &mut self,
        call: &'static str,
        mode: GLenum,
        first: &[GLint],
        count: &[GLsizei],
    ) {
        if !self.lists.recording && self.reject_in_begin_end(call) {
            return;
        }
        let mode_enum = mode;
        self.clear_runs();
        self.array_scratch.indexed = false;
        let r = (|| {
            let mode = decode_mode(call, mode)?;
            // Every range is checked, and the arrays against the largest vertex, before
            // an index list is built: a huge count past a buffer's end is an error at
            // once, not gigabytes of indices first.
            let mut largest = None;
            for (&first, &count) in first.iter().zip(count) {
                let count = checked_count(call, count)?;
                if first < 0 {
                    return Err(GlError::invalid_value(call, format!("first {first} is negative")));
                }
                let end = (first as u32)
                    .checked_add(count as u32)
                    .ok_or_else(|| GlError::invalid_value(call, "first + count overflows"))?;
                if count > 0 {
                    largest = largest.max(Some(end - 1));
                }
            }
            let (Some(max), Some(_)) = (largest, self.position_array()) else { return Ok(()) };
            // SAFETY: the caller's contract.
            unsafe { self.check_arrays(call, max) }?;
            for (&first, &count) in first.iter().zip(count) {
                let count = count as usize;
                let start = self.array_scratch.indices.len();
                let (first, end) = (first as u32, first as u32 + count as u32);
                let out = &mut self.array_scratch.indices;
                out.try_reserve(count)
                    .map_err(|_| GlError::out_of_memory(call, "no room for the indices"))?;
                out.extend(first..end);
                self.array_scratch.runs.push(start..start + count);
            }
            // SAFETY: the caller's contract.
            if self.lists.recording {
                unsafe { self.compile_runs(call, mode_enum) }
            } else {
                unsafe { self.draw_runs(call, mode) }
            }
        })();
        if let Err(e) = r {
            self.fail(e)
        }
    }

    /// `glDrawElements` (GL 2.1 §2.8): `count` indices of `ty` (`GL_UNSIGNED_BYTE`,
    /// `_SHORT`, `_INT`) at `indices`, an offset into the bound element array buffer or
    /// a client address.
    ///
    /// # Safety
    /// Client indices must be valid for `count` indices, and every enabled client array
    /// for the elements they name.
    pub unsafe fn draw_elements(&mut self, mode: GLenum, count: GLsizei, ty: GLenum, indices: usize) {
        // SAFETY: the caller's contract.
        unsafe { self.multi_draw_elements_named("glDrawElements", mode, &[count], ty, &[indices]) }
    }

    /// `glDrawRangeElements` (GL 2.1 §2.8): `glDrawElements` whose indices the caller
    /// promises lie in `[start, end]` (`end < start` is `GL_INVALID_VALUE`). Indices
    /// outside are drawn all the same, under the same bounds checks.
    ///
    /// # Safety
    /// As [`draw_elements`](Self::draw_elements).
    pub unsafe fn draw_range_elements(
        &mut self,
        mode: GLenum,
        start: GLuint,
        end: GLuint,
        count: GLsizei,
        ty: GLenum,
        indices: usize,
    ) {
        const CALL: &str = "glDrawRangeElements";
        if (self.lists.recording || !self.in_begin_end()) && end < start {
            let e = GlError::invalid_value(CALL, format!("end {end} is below start {start}"));
            return self.fail(e);
        }
        // SAFETY: the caller's contract.
        unsafe { self.multi_draw_elements_named(CALL, mode, &[count], ty, &[indices]) }
    }

    /// `glMultiDrawElements` (GL 1.4): `glDrawElements` for each (count, indices) pair.
    ///
    /// # Safety
    /// As [`draw_elements`](Self::draw_elements), for every pair.
    pub unsafe fn multi_draw_elements(
        &mut self,
        mode: GLenum,
        count: &[GLsizei],
        ty: GLenum,
        indices: &[usize],
    ) {
        // SAFETY: the caller's contract.
        unsafe { self.multi_draw_elements_named("glMultiDrawElements", mode, count, ty, indices) }
    }

    unsafe fn multi_draw_elements_named(
        &mut self,
        call: &'static str,
        mode: GLenum,
        count: &[GLsizei],
        ty: GLenum,
        indices: &[usize],
    ) {
        if !self.lists.recording && self.reject_in_begin_end(call) {
            return;
        }
        let mode_enum = mode;
        self.clear_runs();
        self.array_scratch.indexed = true;
        let r = (|| {
            let mode = decode_mode(call, mode)?;
            for &c in count {
                checked_count(call, c)?;
            }
            index_bytes(call, ty)?;
            for (&c, &at) in count.iter().zip(indices) {
                // SAFETY: the caller's contract.
                unsafe { self.push_elements(call, c as usize, ty, at) }?;
            }
            // SAFETY: the caller's contract.
            if self.lists.recording {
                unsafe { self.compile_runs(call, mode_enum) }
            } else {
                unsafe { self.draw_runs(call, mode) }
            }
        })();
        if let Err(e) = r {
            self.fail(e)
        }
    }

    /// `glArrayElement` (GL 2.1 §2.8): element `i` of every enabled array, as the
    /// equivalent `glEdgeFlag`, `glTexCoord`, `glColor`, …, `glVertexAttrib` commands,
    /// the vertex (generic attribute 0, else the vertex array) last. Outside
    /// `glBegin`/`glEnd` the attributes become current and the vertex has no effect,
    /// as in Mesa. A bad array (see the top of this file) changes nothing.
    ///
    /// # Safety
    /// Every enabled array in client memory must be valid for element `i`.
    pub unsafe fn array_element(&mut self, i: GLint) {
        const CALL: &str = "glArrayElement";
        if i < 0 {
            return self.fail(GlError::invalid_value(CALL, format!("i = {i} is negative")));
        }
        // SAFETY: the caller's contract.
        match unsafe { self.fetch_element(CALL, i as u32) } {
            Ok(element) => self.apply_element(element),
            Err(e) => self.fail(e),
        }
    }

    /// Element `i` of every enabled array (see [`array_element`](Self::array_element)).
    ///
    /// # Safety
    /// Every enabled array in client memory must be valid for element `i`.
    unsafe fn fetch_element(&self, call: &'static str, i: u32) -> GlResult<Element> {
        let a = &self.state.arrays;
        // SAFETY: the caller's contract.
        let get = |p: &ArrayPointer| -> GlResult<Option<[f32; 4]>> {
            if !p.enabled {
                return Ok(None);
            }
            let fetch = fetcher(p);
            unsafe { with_array_bytes(call, p, i, |bytes| Some(fetch(&bytes[i as usize * p.step()..]))) }
        };
        let edge = get(&a.edge_flag)?;
        let mut texcoords = [None; MAX_TEXTURE_UNITS];
        for (t, p) in texcoords.iter_mut().zip(&a.texcoords) {
            *t = get(p)?;
        }
        let (color, secondary) = (get(&a.color)?, get(&a.secondary_color)?);
        let (fog, index, normal) = (get(&a.fog_coord)?, get(&a.index)?, get(&a.normal)?);
        let mut generic = [None; MAX_VERTEX_ATTRIBS];
        for (g, p) in generic.iter_mut().zip(&a.generic).skip(1) {
            *g = get(p)?;
        }
        let vertex = match get(&a.generic[0])? {
            Some(v) => Some(v),
            None => get(&a.vertex)?,
        };
        Ok(Element { edge, texcoords, color, secondary, fog, index, normal, generic, vertex })
    }

    /// Issues the commands `glArrayElement` is equivalent to, for one fetched element
    /// (while a list is compiled, they are what the list records: GL 2.1 §5.4).
    fn apply_element(&mut self, element: Element) {
        let Element { edge, texcoords, color, secondary, fog, index, normal, generic, vertex } = element;
        if let Some([e, ..]) = edge {
            self.edge_flag((e != 0.0) as GLboolean);
        }
        for (unit, t) in texcoords.iter().enumerate() {
            if let Some([s, t, r, q]) = *t {
                self.multi_tex_coord4f(gl::TEXTURE0 + unit as GLenum, s, t, r, q);
            }
        }
        if let Some([r, g, b, alpha]) = color {
            self.color4f(r, g, b, alpha);
        }
        if let Some([r, g, b, _]) = secondary {
            self.secondary_color3f(r, g, b);
        }
        if let Some([f, ..]) = fog {
            self.fog_coordf(f);
        }
        if let Some([c, ..]) = index {
            self.indexf(c);
        }
        if let Some([x, y, z, _]) = normal {
            self.normal3f(x, y, z);
        }
        for (attrib, v) in generic.iter().enumerate().skip(1) {
            if let Some([x, y, z, w]) = *v {
                self.vertex_attrib4f(attrib as GLuint, x, y, z, w);
            }
        }
        if let Some([x, y, z, w]) = vertex {
            self.vertex4f(x, y, z, w);
        }
    }
}
