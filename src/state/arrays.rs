//! Vertex array state (GL 2.1 §2.8, tables 6.6–6.8; GL 3.0 / ARB_vertex_array_object):
//! what `glVertexPointer`, `glColorPointer`, …, `glVertexAttribPointer` and
//! `glEnableClientState` set, as plain data.
//!
//! Each array is an [`ArrayPointer`]: its enable, its format (component count, component
//! type, whether integers are normalised, the stride as given) and where its data is. The
//! data is either client memory — the pointer, kept as an address and read only at draw
//! time (`api/array_draw.rs` is the one place that dereferences it) — or a buffer object
//! captured at pointer time with the pointer as a byte offset into it (§2.9.1: "the
//! buffer object binding is recorded per array when the pointer is specified"), held by
//! `Arc` so that deleting the name elsewhere cannot free it under the array.
//!
//! [`VertexArrays`] is all the state a vertex array object captures: the conventional
//! arrays (one texture coordinate array per texture unit), the sixteen generic attribute
//! arrays and the element array buffer binding. The bound object's `VertexArrays` lives
//! in `GlState::arrays`; `glBindVertexArray` swaps it with the object's copy kept in the
//! context (`Gl::vertex_array_objects`), so every command and the draw read one place.

use super::BufferBinding;
use super::enable::MAX_TEXTURE_UNITS;
use crate::objects::buffer::Buffer;
use std::sync::Arc;

/// `GL_MAX_VERTEX_ATTRIBS` (GL 2.1 table 6.36 asks for at least 16).
pub const MAX_VERTEX_ATTRIBS: usize = 16;

/// The component types of table 2.4 (`GL_BYTE` … `GL_DOUBLE`); edge flags are
/// `GLboolean`, read as unsigned bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComponentType {
    Byte,
    UnsignedByte,
    Short,
    UnsignedShort,
    Int,
    UnsignedInt,
    Float,
    Double,
}

impl ComponentType {
    /// The size of one component in bytes.
    pub fn bytes(self) -> usize {
        match self {
            ComponentType::Byte | ComponentType::UnsignedByte => 1,
            ComponentType::Short | ComponentType::UnsignedShort => 2,
            ComponentType::Int | ComponentType::UnsignedInt | ComponentType::Float => 4,
            ComponentType::Double => 8,
        }
    }
}

/// Where an array's elements are (see the top of this file).
#[derive(Debug, Clone, Default)]
pub enum ArraySource {
    /// Client memory; the address is the array's pointer.
    #[default]
    Client,
    /// The buffer object bound to `GL_ARRAY_BUFFER` when the pointer was given; the
    /// pointer is a byte offset into its data store.
    Buffer(Arc<Buffer>),
    /// The buffer was deleted while this array used it: the binding reads 0 (GL 2.1
    /// §2.9), and the offset is not a client address minigl will read. A draw that
    /// reads the array is `GL_INVALID_OPERATION`.
    Deleted,
}

/// One vertex array (table 6.6–6.8).
#[derive(Debug, Clone)]
pub struct ArrayPointer {
    pub enabled: bool,
    /// Components per element (1–4).
    pub size: u8,
    pub ty: ComponentType,
    /// Integer components map to [0, 1] / [−1, 1] (table 2.9) rather than convert as
    /// they are: colours and normals always, generic attributes when asked.
    pub normalized: bool,
    /// The stride as given: 0 means tightly packed (see [`ArrayPointer::step`]).
    pub stride: i32,
    /// The pointer as given: a client address, or an offset into `source`'s buffer.
    pub pointer: usize,
    pub source: ArraySource,
}

impl ArrayPointer {
    /// The initial state of an array (table 6.6): disabled, `size` components of `ty`,
    /// stride 0, pointer null, client memory.
    pub const fn initial(size: u8, ty: ComponentType, normalized: bool) -> Self {
        ArrayPointer {
            enabled: false,
            size,
            ty,
            normalized,
            stride: 0,
            pointer: 0,
            source: ArraySource::Client,
        }
    }

    /// The bytes of one element.
    pub fn element_bytes(&self) -> usize {
        self.size as usize * self.ty.bytes()
    }

    /// The distance between consecutive elements in bytes: the stride, or the element
    /// size when the stride is 0 (§2.8).
    pub fn step(&self) -> usize {
        if self.stride == 0 { self.element_bytes() } else { self.stride as usize }
    }

    /// The buffer name the array's `*_BUFFER_BINDING` query reports.
    pub fn buffer_name(&self) -> u32 {
        match &self.source {
            ArraySource::Buffer(b) => b.name,
            _ => 0,
        }
    }

    /// The buffer the array reads, if any.
    pub fn buffer(&self) -> Option<&Arc<Buffer>> {
        match &self.source {
            ArraySource::Buffer(b) => Some(b),
            _ => None,
        }
    }
}

/// The state a vertex array object holds (GL 3.0 §2.10; table 6.6–6.8 in GL 2.1 terms).
#[derive(Debug, Clone)]
pub struct VertexArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub secondary_color: ArrayPointer,
    pub index: ArrayPointer,
    pub fog_coord: ArrayPointer,
    pub edge_flag: ArrayPointer,
    pub texcoords: [ArrayPointer; MAX_TEXTURE_UNITS],
    /// The generic attribute arrays of `glVertexAttribPointer` (GL 2.1 §2.7–2.8); array
    /// 0, when enabled, is the vertex position in fixed function.
    pub generic: [ArrayPointer; MAX_VERTEX_ATTRIBS],
    /// `GL_ELEMENT_ARRAY_BUFFER` (vertex array object state since GL 3.0).
    pub element_array: BufferBinding,
}

impl Default for VertexArrays {
    fn default() -> Self {
        use ComponentType::Float;
        VertexArrays {
            vertex: ArrayPointer::initial(4, Float, false),
            normal: ArrayPointer::initial(3, Float, true),
            color: ArrayPointer::initial(4, Float, true),
            secondary_color: ArrayPointer::initial(3, Float, true),
            index: ArrayPointer::initial(1, Float, false),
            fog_coord: ArrayPointer::initial(1, Float, false),
            edge_flag: ArrayPointer::initial(1, ComponentType::UnsignedByte, false),
            texcoords: std::array::from_fn(|_| ArrayPointer::initial(4, Float, false)),
            generic: std::array::from_fn(|_| ArrayPointer::initial(4, Float, false)),
            element_array: None,
        }
    }
}

/// A conventional or generic array, named as the commands name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArrayKind {
    Vertex,
    Normal,
    Color,
    SecondaryColor,
    Index,
    FogCoord,
    EdgeFlag,
    TexCoord(usize),
    Generic(usize),
}

impl VertexArrays {
    pub fn get(&self, kind: ArrayKind) -> &ArrayPointer {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::SecondaryColor => &self.secondary_color,
            ArrayKind::Index => &self.index,
            ArrayKind::FogCoord => &self.fog_coord,
            ArrayKind::EdgeFlag => &self.edge_flag,
            ArrayKind::TexCoord(u) => &self.texcoords[u],
            ArrayKind::Generic(i) => &self.generic[i],
        }
    }

    pub fn get_mut(&mut self, kind: ArrayKind) -> &mut ArrayPointer {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::SecondaryColor => &mut self.secondary_color,
            ArrayKind::Index => &mut self.index,
            ArrayKind::FogCoord => &mut self.fog_coord,
            ArrayKind::EdgeFlag => &mut self.edge_flag,
            ArrayKind::TexCoord(u) => &mut self.texcoords[u],
            ArrayKind::Generic(i) => &mut self.generic[i],
        }
    }

    /// Every array, conventional then generic.
    pub fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.secondary_color,
            &mut self.index,
            &mut self.fog_coord,
            &mut self.edge_flag,
        ]
        .into_iter()
        .chain(self.texcoords.iter_mut())
        .chain(self.generic.iter_mut())
    }
}

/// A vertex array object name of the context's table.
#[derive(Debug, Clone)]
pub enum VaoSlot {
    /// Returned by `glGenVertexArrays`, never bound: not yet an object.
    Reserved,
    /// The bound object: its arrays are `GlState::arrays`.
    Bound,
    /// An object not bound, with its arrays.
    Unbound(Box<VertexArrays>),
}

/// The context's vertex array objects (GL 3.0 §2.10): per context, never shared.
#[derive(Debug, Clone, Default)]
pub struct VertexArrayObjects {
    /// The bound name; 0 is the default object.
    pub bound: u32,
    /// The default object's arrays while another object is bound.
    pub default: Option<Box<VertexArrays>>,
    pub objects: std::collections::BTreeMap<u32, VaoSlot>,
}

/// What `glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)` saves besides the array buffer
/// binding: the bound vertex array object's name, its arrays, the client active unit.
pub type SavedArrays = (u32, Box<VertexArrays>, usize);
