//! Buffer objects (GL 2.1 §2.9): names (`glGenBuffers`, `glDeleteBuffers`,
//! `glIsBuffer`), binding (`glBindBuffer`, the four GL 2.1 targets), the data store
//! (`glBufferData`, `glBufferSubData`, `glGetBufferSubData`), mapping
//! (`glMapBuffer`, `glUnmapBuffer`, §2.9.1) and queries (§6.1.13).
//!
//! Slices stand for C pointers here: the `gl` layer turns a pointer into a slice of the
//! length GL will touch, and a slice shorter than a count is `GL_INVALID_VALUE`.

use super::Gl;
use crate::enums as gl;
use crate::error::{GlError, GlResult};
use crate::objects::buffer::{Buffer, BufferAccess, BufferStore, BufferUsage};
use crate::objects::lock;
use crate::state::BufferBinding;
use crate::state::arrays::ArraySource;
use crate::types::*;
use std::ffi::c_void;
use std::sync::Arc;

/// A buffer binding point of GL 2.1 (§2.9, §4.3.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BufferTarget {
    Array,
    ElementArray,
    PixelPack,
    PixelUnpack,
}

impl TryFrom<GLenum> for BufferTarget {
    type Error = GLenum;
    fn try_from(value: GLenum) -> Result<Self, GLenum> {
        Ok(match value {
            gl::ARRAY_BUFFER => BufferTarget::Array,
            gl::ELEMENT_ARRAY_BUFFER => BufferTarget::ElementArray,
            gl::PIXEL_PACK_BUFFER => BufferTarget::PixelPack,
            gl::PIXEL_UNPACK_BUFFER => BufferTarget::PixelUnpack,
            other => return Err(other),
        })
    }
}

impl TryFrom<GLenum> for BufferUsage {
    type Error = GLenum;
    fn try_from(value: GLenum) -> Result<Self, GLenum> {
        use BufferUsage::*;
        Ok(match value {
            gl::STREAM_DRAW => StreamDraw,
            gl::STREAM_READ => StreamRead,
            gl::STREAM_COPY => StreamCopy,
            gl::STATIC_DRAW => StaticDraw,
            gl::STATIC_READ => StaticRead,
            gl::STATIC_COPY => StaticCopy,
            gl::DYNAMIC_DRAW => DynamicDraw,
            gl::DYNAMIC_READ => DynamicRead,
            gl::DYNAMIC_COPY => DynamicCopy,
            other => return Err(other),
        })
    }
}

fn usage_enum(u: BufferUsage) -> GLenum {
    use BufferUsage::*;
    match u {
        StreamDraw => gl::STREAM_DRAW,
        StreamRead => gl::STREAM_READ,
        StreamCopy => gl::STREAM_COPY,
        StaticDraw => gl::STATIC_DRAW,
        StaticRead => gl::STATIC_READ,
        StaticCopy => gl::STATIC_COPY,
        DynamicDraw => gl::DYNAMIC_DRAW,
        DynamicRead => gl::DYNAMIC_READ,
        DynamicCopy => gl::DYNAMIC_COPY,
    }
}

impl TryFrom<GLenum> for BufferAccess {
    type Error = GLenum;
    fn try_from(value: GLenum) -> Result<Self, GLenum> {
        Ok(match value {
            gl::READ_ONLY => BufferAccess::ReadOnly,
            gl::WRITE_ONLY => BufferAccess::WriteOnly,
            gl::READ_WRITE => BufferAccess::ReadWrite,
            other => return Err(other),
        })
    }
}

fn access_enum(a: BufferAccess) -> GLenum {
    match a {
        BufferAccess::ReadOnly => gl::READ_ONLY,
        BufferAccess::WriteOnly => gl::WRITE_ONLY,
        BufferAccess::ReadWrite => gl::READ_WRITE,
    }
}

/// Checks `count ≥ 0` and that the slice standing for the C array holds `count`.
pub(super) fn checked_count(call: &'static str, n: GLsizei, available: usize) -> GlResult<usize> {
    if n < 0 {
        return Err(GlError::invalid_value(call, format!("n = {n} is negative")));
    }
    if available < n as usize {
        return Err(GlError::invalid_value(call, format!("the array holds {available} names, n = {n}")));
    }
    Ok(n as usize)
}

/// Checks a byte range `[offset, offset + size)` against a store of `len` bytes
/// (GL 2.1 §2.9: negative, or past the end, is `GL_INVALID_VALUE`).
fn checked_range(
    call: &'static str,
    offset: GLintptr,
    size: GLsizeiptr,
    len: usize,
) -> GlResult<std::ops::Range<usize>> {
    if offset < 0 || size < 0 {
        return Err(GlError::invalid_value(call, format!("offset {offset} or size {size} is negative")));
    }
    let (start, size) = (offset as usize, size as usize);
    match start.checked_add(size) {
        Some(end) if end <= len => Ok(start..end),
        _ => {
            Err(GlError::invalid_value(call, format!("range {offset}+{size} exceeds the buffer size {len}")))
        }
    }
}

impl Gl {
    fn binding_mut(&mut self, target: BufferTarget) -> &mut BufferBinding {
        let b = &mut self.state.buffers;
        match target {
            BufferTarget::Array => &mut b.array,
            // Vertex array object state (GL 3.0 §2.10): the bound object's.
            BufferTarget::ElementArray => &mut self.state.arrays.element_array,
            BufferTarget::PixelPack => &mut b.pixel_pack,
            BufferTarget::PixelUnpack => &mut b.pixel_unpack,
        }
    }

    /// The buffer bound to `target`: `GL_INVALID_ENUM` for a bad target,
    /// `GL_INVALID_OPERATION` when 0 is bound.
    fn bound_buffer(&mut self, call: &'static str, target: GLenum) -> GlResult<Arc<Buffer>> {
        let target = BufferTarget::try_from(target).map_err(|t| GlError::invalid_enum(call, "target", t))?;
        self.binding_mut(target)
            .clone()
            .ok_or_else(|| GlError::invalid_operation(call, "buffer object 0 is bound to the target"))
    }

    pub fn gen_buffers(&mut self, n: GLsizei, buffers: &mut [GLuint]) {
        if self.reject_in_begin_end("glGenBuffers") {
            return Default::default();
        }
        let r = (|| {
            let n = checked_count("glGenBuffers", n, buffers.len())?;
            let names = lock(&self.share.buffers).reserve(n).ok_or_else(|| {
                GlError::out_of_memory("glGenBuffers", format!("no room for {n} more names"))
            })?;
            buffers[..n].copy_from_slice(&names);
            Ok(())
        })();
        self.record(r)
    }

    /// Deletes buffer objects; 0 and unused names are ignored. A deleted buffer bound in
    /// this context is unbound here (bindings in other contexts keep it alive).
    pub fn delete_buffers(&mut self, n: GLsizei, buffers: &[GLuint]) {
        if self.reject_in_begin_end("glDeleteBuffers") {
            return Default::default();
        }
        let r = checked_count("glDeleteBuffers", n, buffers.len()).map(|n| {
            for &name in buffers[..n].iter().filter(|&&name| name != 0) {
                let Some(buffer) = lock(&self.share.buffers).remove(name) else { continue };
                // GL 2.1 §2.9: deleting a mapped buffer releases the mapping.
                lock(&buffer.store).mapped = false;
                for target in [
                    BufferTarget::Array,
                    BufferTarget::ElementArray,
                    BufferTarget::PixelPack,
                    BufferTarget::PixelUnpack,
                ] {
                    let binding = self.binding_mut(target);
                    if binding.as_ref().is_some_and(|b| Arc::ptr_eq(b, &buffer)) {
                        *binding = None;
                    }
                }
                // The bound vertex array object's arrays that read it lose it too
                // (GL 2.1 §2.9; GL 3.0 §2.10: only the bound object's attachments).
                for array in self.state.arrays.all_mut() {
                    if array.buffer().is_some_and(|b| Arc::ptr_eq(b, &buffer)) {
                        array.source = ArraySource::Deleted;
                    }
                }
            }
        });
        self.record(r)
    }

    pub fn is_buffer(&mut self, buffer: GLuint) -> GLboolean {
        if self.reject_in_begin_end("glIsBuffer") {
            return Default::default();
        }
        (buffer != 0 && lock(&self.share.buffers).get(buffer).is_some()) as GLboolean
    }

    pub fn bind_buffer(&mut self, target: GLenum, buffer: GLuint) {
        if self.reject_in_begin_end("glBindBuffer") {
            return Default::default();
        }
        let r = BufferTarget::try_from(target)
            .map_err(|t| GlError::invalid_enum("glBindBuffer", "target", t))
            .map(|target| {
                let object = (buffer != 0)
                    .then(|| lock(&self.share.buffers).get_or_create(buffer, || Buffer::new(buffer)));
                *self.binding_mut(target) = object;
            });
        self.record(r)
    }

    /// `glBufferData`; `data: None` allocates a store of `size` zero bytes.
    pub fn buffer_data(&mut self, target: GLenum, size: GLsizeiptr, data: Option<&[u8]>, usage: GLenum) {
        if self.reject_in_begin_end("glBufferData") {
            return Default::default();
        }
        const CALL: &str = "glBufferData";
        let r = (|| {
            let buffer = self.bound_buffer(CALL, target)?;
            let usage = BufferUsage::try_from(usage).map_err(|u| GlError::invalid_enum(CALL, "usage", u))?;
            if size < 0 {
                return Err(GlError::invalid_value(CALL, format!("size {size} is negative")));
            }
            let size = size as usize;
            if data.is_some_and(|d| d.len() < size) {
                return Err(GlError::invalid_value(CALL, format!("data holds fewer than {size} bytes")));
            }
            let mut bytes = Vec::new();
            bytes
                .try_reserve_exact(size)
                .map_err(|_| GlError::out_of_memory(CALL, format!("cannot allocate {size} bytes")))?;
            match data {
                Some(d) => bytes.extend_from_slice(&d[..size]),
                None => bytes.resize(size, 0),
            }
            // Replacing the store of a mapped buffer unmaps it first (as Mesa does).
            *lock(&buffer.store) =
                BufferStore { data: bytes, usage, access: BufferAccess::ReadWrite, mapped: false };
            Ok(())
        })();
        self.record(r)
    }

    pub fn buffer_sub_data(&mut self, target: GLenum, offset: GLintptr, size: GLsizeiptr, data: &[u8]) {
        if self.reject_in_begin_end("glBufferSubData") {
            return Default::default();
        }
        const CALL: &str = "glBufferSubData";
        let r = (|| {
            let buffer = self.bound_buffer(CALL, target)?;
            let mut store = lock(&buffer.store);
            let range = checked_range(CALL, offset, size, store.data.len())?;
            if data.len() < range.len() {
                return Err(GlError::invalid_value(CALL, format!("data holds fewer than {size} bytes")));
            }
            if store.mapped {
                return Err(GlError::invalid_operation(CALL, "the buffer is mapped"));
            }
            let n = range.len();
            store.data[range].copy_from_slice(&data[..n]);
            Ok(())
        })();
        self.record(r)
    }

    pub fn get_buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: GLintptr,
        size: GLsizeiptr,
        data: &mut [u8],
    ) {
        const CALL: &str = "glGetBufferSubData";
        let r = (|| {
            let buffer = self.bound_buffer(CALL, target)?;
            let store = lock(&buffer.store);
            let range = checked_range(CALL, offset, size, store.data.len())?;
            if data.len() < range.len() {
                return Err(GlError::invalid_value(CALL, format!("data holds fewer than {size} bytes")));
            }
            if store.mapped {
                return Err(GlError::invalid_operation(CALL, "the buffer is mapped"));
            }
            data[..range.len()].copy_from_slice(&store.data[range]);
            Ok(())
        })();
        self.record(r)
    }

    /// `glMapBuffer`: a pointer to the whole data store, valid until `glUnmapBuffer`
    /// (or until the store is replaced or the buffer deleted); null after an error.
    pub fn map_buffer(&mut self, target: GLenum, access: GLenum) -> *mut c_void {
        if self.reject_in_begin_end("glMapBuffer") {
            return std::ptr::null_mut();
        }
        const CALL: &str = "glMapBuffer";
        let r = (|| {
            let buffer = self.bound_buffer(CALL, target)?;
            let access =
                BufferAccess::try_from(access).map_err(|a| GlError::invalid_enum(CALL, "access", a))?;
            let mut store = lock(&buffer.store);
            if store.mapped {
                return Err(GlError::invalid_operation(CALL, "the buffer is already mapped"));
            }
            store.mapped = true;
            store.access = access;
            Ok(store.data.as_mut_ptr() as *mut c_void)
        })();
        r.unwrap_or_else(|e| {
            self.errors.record(e);
            std::ptr::null_mut()
        })
    }

    /// `glUnmapBuffer`: `GL_TRUE` (minigl's stores are never corrupted while mapped).
    pub fn unmap_buffer(&mut self, target: GLenum) -> GLboolean {
        if self.reject_in_begin_end("glUnmapBuffer") {
            return Default::default();
        }
        const CALL: &str = "glUnmapBuffer";
        let r = (|| {
            let buffer = self.bound_buffer(CALL, target)?;
            let mut store = lock(&buffer.store);
            if !store.mapped {
                return Err(GlError::invalid_operation(CALL, "the buffer is not mapped"));
            }
            store.mapped = false;
            store.access = BufferAccess::ReadWrite;
            Ok(gl::TRUE)
        })();
        self.record(r)
    }

    pub fn get_buffer_parameteriv(&mut self, target: GLenum, pname: GLenum, params: &mut [GLint]) {
        if self.reject_in_begin_end("glGetBufferParameteriv") {
            return Default::default();
        }
        const CALL: &str = "glGetBufferParameteriv";
        let r = (|| {
            let buffer = self.bound_buffer(CALL, target)?;
            let store = lock(&buffer.store);
            let value = match pname {
                // Sizes beyond GLint saturate rather than wrap.
                gl::BUFFER_SIZE => store.data.len().min(i32::MAX as usize) as GLint,
                gl::BUFFER_USAGE => usage_enum(store.usage) as GLint,
                gl::BUFFER_ACCESS => access_enum(store.access) as GLint,
                gl::BUFFER_MAPPED => store.mapped as GLint,
                other => return Err(GlError::invalid_enum(CALL, "pname", other)),
            };
            if let Some(out) = params.first_mut() {
                *out = value;
            }
            Ok(())
        })();
        self.record(r)
    }

    pub fn get_buffer_pointerv(&mut self, target: GLenum, pname: GLenum, params: &mut [*mut c_void]) {
        if self.reject_in_begin_end("glGetBufferPointerv") {
            return Default::default();
        }
        const CALL: &str = "glGetBufferPointerv";
        let r = (|| {
            if pname != gl::BUFFER_MAP_POINTER {
                return Err(GlError::invalid_enum(CALL, "pname", pname));
            }
            let buffer = self.bound_buffer(CALL, target)?;
            let mut store = lock(&buffer.store);
            let pointer =
                if store.mapped { store.data.as_mut_ptr() as *mut c_void } else { std::ptr::null_mut() };
            if let Some(out) = params.first_mut() {
                *out = pointer;
            }
            Ok(())
        })();
        self.record(r)
    }
}
