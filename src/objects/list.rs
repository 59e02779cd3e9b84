//! Display lists (GL 2.1 §5.4): a list is a sequence of pre-decoded [`Command`]s, shared
//! by `Arc` between the share group's name table and any execution in progress.
//!
//! A command keeps its GL arguments as they were given (enums undecoded), because a
//! command in a list is validated, and raises its errors, when the list executes, not
//! when it is compiled. What the spec says is *captured* at compile time is captured
//! here as data: the vertices a vertex-array draw reads (they become immediate-mode
//! vertices, §5.4 "vertex array … commands … are dereferenced"), the pixels of
//! `glBitmap`, `glDrawPixels`, `glPolygonStipple` and `glPixelMap` (unpacked with the
//! unpack modes current at compile time, kept as bytes together with those modes),
//! and the names a `glCallLists` reads. An error found while capturing (a bad array
//! pointer, a negative count) becomes a [`Command::Error`], raised at execution.
//!
//! A `glBegin` … `glEnd` run of vertex and attribute commands becomes one
//! [`StoredBatch`]: the `VertexBatch` the run builds, made once at compile time, so
//! replaying it draws that batch instead of dispatching every vertex again. The batch
//! cannot know the current attributes at execution time, so for each attribute it
//! records how many leading vertices *inherit* the current value (the attribute was
//! not yet set inside the run) and the value the compile assumed; a replay whose
//! current values match draws the stored batch as it is, one that differs patches a
//! copy. The attributes the run sets become current at its end, as after `glEnd`.

use crate::error::GlError;
use crate::pipeline::assembly::PrimitiveMode;
use crate::pipeline::vertex::{AttributeValue, VertexBatch};
use crate::state::PixelStoreModes;
use crate::types::*;

/// `GL_MAX_LIST_NESTING` (GL 2.1 table 6.51: at least 64).
pub const MAX_LIST_NESTING: u32 = 64;

/// A compiled display list.
#[derive(Debug, Default)]
pub struct DisplayList {
    pub commands: Vec<Command>,
}

/// The type of a `glPixelMap*v` command's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PixelMapType {
    Float,
    UnsignedInt,
    UnsignedShort,
}

/// A pixel-rectangle command's pixels, unpacked at compile time: the bytes the
/// `unpack` modes address, read from client memory or the unpack buffer.
#[derive(Debug, Clone)]
pub struct CapturedPixels {
    pub unpack: PixelStoreModes,
    /// Empty when they could not be read (the command then errors at execution).
    pub bytes: Box<[u8]>,
}

#[derive(Debug, Clone)]
pub struct BitmapCommand {
    pub width: GLsizei,
    pub height: GLsizei,
    pub orig: [GLfloat; 2],
    pub moves: [GLfloat; 2],
    pub pixels: CapturedPixels,
}

#[derive(Debug, Clone)]
pub struct DrawPixelsCommand {
    pub width: GLsizei,
    pub height: GLsizei,
    pub format: GLenum,
    pub type_: GLenum,
    pub pixels: CapturedPixels,
}

/// A `glTexImage1D/2D/3D` with its pixels as captured (`None`: a null pointer, texels
/// undefined).
#[derive(Debug, Clone)]
pub struct TexImageCommand {
    pub dims: usize,
    pub target: GLenum,
    pub level: GLint,
    pub internal_format: GLint,
    pub size: [GLsizei; 3],
    pub border: GLint,
    pub format: GLenum,
    pub type_: GLenum,
    pub pixels: Option<CapturedPixels>,
}

#[derive(Debug, Clone)]
pub struct TexSubImageCommand {
    pub dims: usize,
    pub target: GLenum,
    pub level: GLint,
    pub offset: [GLint; 3],
    pub size: [GLsizei; 3],
    pub format: GLenum,
    pub type_: GLenum,
    pub pixels: CapturedPixels,
}

/// A `glMap1` (the `d` form's values converted to float, as the map stores them).
#[derive(Debug, Clone)]
pub struct Map1Command {
    pub target: GLenum,
    pub domain: [GLfloat; 2],
    pub stride: GLint,
    pub order: GLint,
    pub points: Box<[GLfloat]>,
}

#[derive(Debug, Clone)]
pub struct Map2Command {
    pub target: GLenum,
    pub domain: [GLfloat; 4],
    /// ustride, uorder, vstride, vorder.
    pub layout: [GLint; 4],
    pub points: Box<[GLfloat]>,
}

#[derive(Debug, Clone)]
pub struct PixelMapCommand {
    pub map: GLenum,
    pub mapsize: GLsizei,
    pub ty: PixelMapType,
    /// The values as their type's native bytes.
    pub bytes: Box<[u8]>,
}

/// A `glBegin` … `glEnd` run compiled into a vertex batch (see the top of this file).
#[derive(Debug, Clone)]
pub struct StoredBatch {
    /// The `glBegin` mode (valid: runs with a bad mode stay commands).
    pub mode: GLenum,
    pub primitive: PrimitiveMode,
    pub vertices: VertexBatch,
    /// Per attribute the run reads from the current state: the value the batch holds
    /// for its leading vertices, and how many vertices those are.
    pub inherited: Vec<(AttributeValue, usize)>,
    /// Per attribute the run sets: the first vertex that has the run's own value.
    pub set_from: Vec<(AttributeKind, usize)>,
    /// The values the run leaves current (attributes it set), in the order set.
    pub finals: Vec<AttributeValue>,
    /// `glIndex` inside the run: the last index.
    pub index: Option<GLfloat>,
}

/// Which attribute of a [`VertexBatch`] a value is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttributeKind {
    Color,
    SecondaryColor,
    Normal,
    TexCoord(usize),
    FogCoord,
    EdgeFlag,
}

impl AttributeKind {
    pub fn of(value: &AttributeValue) -> Option<Self> {
        Some(match value {
            AttributeValue::Color(_) => AttributeKind::Color,
            AttributeValue::SecondaryColor(_) => AttributeKind::SecondaryColor,
            AttributeValue::Normal(_) => AttributeKind::Normal,
            AttributeValue::TexCoord(u, _) => AttributeKind::TexCoord(*u),
            AttributeValue::FogCoord(_) => AttributeKind::FogCoord,
            AttributeValue::EdgeFlag(_) => AttributeKind::EdgeFlag,
            AttributeValue::Material(_) => return None,
        })
    }
}

/// One command of a display list: the `Gl` method it replays and its arguments.
#[derive(Debug, Clone)]
pub enum Command {
    /// An error the compile found in a command it had to capture (raised on execution).
    Error(Box<GlError>),
    Enable(GLenum),
    Disable(GLenum),
    Hint(GLenum, GLenum),
    ClearColor([GLfloat; 4]),
    ClearDepth(GLdouble),
    ClearStencil(GLint),
    ClearAccum([GLfloat; 4]),
    Accum(GLenum, GLfloat),
    Clear(GLbitfield),
    ColorMask([GLboolean; 4]),
    DepthMask(GLboolean),
    StencilMask(GLuint),
    StencilMaskSeparate(GLenum, GLuint),
    Viewport([GLint; 4]),
    DepthRange(GLdouble, GLdouble),
    Scissor([GLint; 4]),
    AlphaFunc(GLenum, GLfloat),
    StencilFunc(GLenum, GLint, GLuint),
    StencilFuncSeparate(GLenum, GLenum, GLint, GLuint),
    StencilOp([GLenum; 3]),
    StencilOpSeparate([GLenum; 4]),
    DepthFunc(GLenum),
    BlendFunc(GLenum, GLenum),
    BlendFuncSeparate([GLenum; 4]),
    BlendEquation(GLenum),
    BlendEquationSeparate(GLenum, GLenum),
    BlendColor([GLfloat; 4]),
    LogicOp(GLenum),
    DrawBuffer(GLenum),
    ReadBuffer(GLenum),
    PushAttrib(GLbitfield),
    PopAttrib,
    // Immediate mode (§2.6–2.7).
    Begin(GLenum),
    End,
    Vertex([GLfloat; 4]),
    Color([GLfloat; 4]),
    SecondaryColor([GLfloat; 3]),
    Normal([GLfloat; 3]),
    TexCoord([GLfloat; 4]),
    MultiTexCoord(GLenum, [GLfloat; 4]),
    FogCoord(GLfloat),
    EdgeFlag(GLboolean),
    Index(GLfloat),
    VertexAttrib(GLuint, [GLfloat; 4]),
    Rect([GLfloat; 4]),
    ShadeModel(GLenum),
    Batch(Box<StoredBatch>),
    // Pixels (§3.6–3.7, §4.3.3).
    PixelZoom(GLfloat, GLfloat),
    PixelTransferf(GLenum, GLfloat),
    PixelTransferi(GLenum, GLint),
    CopyPixels([GLint; 4], GLenum),
    Bitmap(Box<BitmapCommand>),
    DrawPixels(Box<DrawPixelsCommand>),
    PixelMap(Box<PixelMapCommand>),
    // Rasterization (§3.3–3.5).
    FrontFace(GLenum),
    CullFace(GLenum),
    PolygonMode(GLenum, GLenum),
    PolygonOffset(GLfloat, GLfloat),
    PolygonStipple(Box<CapturedPixels>),
    LineWidth(GLfloat),
    LineStipple(GLint, GLushort),
    PointSize(GLfloat),
    PointParameterf(GLenum, GLfloat),
    PointParameteri(GLenum, GLint),
    PointParameterfv(GLenum, Box<[GLfloat]>),
    PointParameteriv(GLenum, Box<[GLint]>),
    // Fog (§3.10).
    Fogf(GLenum, GLfloat),
    Fogi(GLenum, GLint),
    Fogfv(GLenum, Box<[GLfloat]>),
    Fogiv(GLenum, Box<[GLint]>),
    // Matrices and clip planes (§2.11.2, §2.12).
    MatrixMode(GLenum),
    LoadIdentity,
    LoadMatrixf(Box<[GLfloat; 16]>),
    LoadMatrixd(Box<[GLdouble; 16]>),
    MultMatrixf(Box<[GLfloat; 16]>),
    MultMatrixd(Box<[GLdouble; 16]>),
    LoadTransposeMatrixf(Box<[GLfloat; 16]>),
    LoadTransposeMatrixd(Box<[GLdouble; 16]>),
    MultTransposeMatrixf(Box<[GLfloat; 16]>),
    MultTransposeMatrixd(Box<[GLdouble; 16]>),
    Translatef([GLfloat; 3]),
    Translated([GLdouble; 3]),
    Rotatef([GLfloat; 4]),
    Rotated(Box<[GLdouble; 4]>),
    Scalef([GLfloat; 3]),
    Scaled([GLdouble; 3]),
    Frustum(Box<[GLdouble; 6]>),
    Ortho(Box<[GLdouble; 6]>),
    PushMatrix,
    PopMatrix,
    ClipPlane(GLenum, Box<[GLdouble; 4]>),
    // Lighting (§2.14).
    Lightf(GLenum, GLenum, GLfloat),
    Lighti(GLenum, GLenum, GLint),
    Lightfv(GLenum, GLenum, Box<[GLfloat]>),
    Lightiv(GLenum, GLenum, Box<[GLint]>),
    Materialf(GLenum, GLenum, GLfloat),
    Materiali(GLenum, GLenum, GLint),
    Materialfv(GLenum, GLenum, Box<[GLfloat]>),
    Materialiv(GLenum, GLenum, Box<[GLint]>),
    LightModelf(GLenum, GLfloat),
    LightModeli(GLenum, GLint),
    LightModelfv(GLenum, Box<[GLfloat]>),
    LightModeliv(GLenum, Box<[GLint]>),
    ColorMaterial(GLenum, GLenum),
    // Raster position (§2.13).
    RasterPos([GLfloat; 4]),
    WindowPos([GLfloat; 3]),
    // Textures (§3.8); proxy images execute immediately (§5.4).
    BindTexture(GLenum, GLuint),
    ActiveTexture(GLenum),
    PrioritizeTextures(Box<[(GLuint, GLclampf)]>),
    TexParameterf(GLenum, GLenum, GLfloat),
    TexParameteri(GLenum, GLenum, GLint),
    TexParameterfv(GLenum, GLenum, Box<[GLfloat]>),
    TexParameteriv(GLenum, GLenum, Box<[GLint]>),
    TexEnvf(GLenum, GLenum, GLfloat),
    TexEnvi(GLenum, GLenum, GLint),
    TexEnvfv(GLenum, GLenum, Box<[GLfloat]>),
    TexEnviv(GLenum, GLenum, Box<[GLint]>),
    /// `glTexGen*` (§2.12.4); the double forms compile as the float forms.
    TexGenf(GLenum, GLenum, GLfloat),
    TexGeni(GLenum, GLenum, GLint),
    TexGenfv(GLenum, GLenum, Box<[GLfloat]>),
    TexGeniv(GLenum, GLenum, Box<[GLint]>),
    TexImage(Box<TexImageCommand>),
    TexSubImage(Box<TexSubImageCommand>),
    /// `glCopyTexImage1D/2D`: dims, target, level, internal format, x, y, width, height,
    /// border.
    CopyTexImage(Box<[GLint; 9]>),
    /// `glCopyTexSubImage1D/2D/3D`: dims, target, level, offsets, x, y, width, height.
    CopyTexSubImage(Box<[GLint; 10]>),
    GenerateMipmap(GLenum),
    // Evaluators (§5.1): the control points as given, read when the list executes.
    Map1(Box<Map1Command>),
    Map2(Box<Map2Command>),
    MapGrid1(GLint, GLfloat, GLfloat),
    MapGrid2(Box<(GLint, GLfloat, GLfloat, GLint, GLfloat, GLfloat)>),
    EvalCoord1(GLdouble),
    EvalCoord2(GLdouble, GLdouble),
    EvalPoint1(GLint),
    EvalPoint2(GLint, GLint),
    EvalMesh1(GLenum, GLint, GLint),
    EvalMesh2(GLenum, Box<[GLint; 4]>),
    // Selection and feedback (§5.2–§5.3); the render mode and buffers execute
    // immediately.
    PassThrough(GLfloat),
    InitNames,
    PushName(GLuint),
    PopName,
    LoadName(GLuint),
    // Display lists (§5.4).
    CallList(GLuint),
    /// The names `glCallLists` read, before the list base is added (at execution).
    CallLists(Box<[GLuint]>),
    ListBase(GLuint),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_command_stays_small() {
        // Large arguments are boxed so that a list of commands stays compact.
        assert!(std::mem::size_of::<Command>() <= 32, "{}", std::mem::size_of::<Command>());
    }
}
