//! Display lists (GL 2.1 §5.4): `glNewList` / `glEndList`, `glCallList`, `glCallLists`
//! with `glListBase`, `glGenLists`, `glDeleteLists`, `glIsList`, and the replay of a
//! list's commands.
//!
//! **Recording.** While a list is being defined, every command that §5.4 compiles
//! starts with `if self.lists.recording { return self.compile(Command::…) }`: before
//! any validation, since a compiled command raises its errors when it executes. The
//! commands §5.4 executes immediately (client state, `glGen*`/`glDelete*`/`glIs*`,
//! `glGet*`, `glFlush`, `glFinish`, `glReadPixels`, `glPixelStore`, buffer objects,
//! `glGenLists`, `glDeleteLists`, …) have no such line and simply run. Vertex-array
//! draws are dereferenced as they are compiled: they record the `glBegin`, per-vertex
//! attribute and vertex commands `glArrayElement` would issue (`array_draw.rs`).
//! `recording` is true only while a list is open and no command is being executed:
//! `GL_COMPILE_AND_EXECUTE` records a command and then executes it with recording
//! off, so a command that calls other commands internally (`glRect`, a `glCallList`)
//! records once.
//!
//! **Compiling.** [`Compiling`] appends commands to the new list, and builds each
//! `glBegin` … `glEnd` run of vertex and attribute commands into a [`StoredBatch`]
//! (`objects/list.rs` explains what it stores). A run holding anything else (a
//! `glMaterial`, a `glCallList`, a `glVertexAttrib` other than 0, …) or left open at
//! `glEndList` stays the plain commands it was.
//!
//! **Executing.** `glCallList` looks the name up in the share group at execution (a
//! deleted list is skipped), holds its `Arc`, and replays its commands through the same
//! `Gl` methods a program calls (one `match` per command, no thread-local lookup, no C
//! boundary), a stored batch straight into the draw. Nesting deeper than
//! `GL_MAX_LIST_NESTING` is ignored, as Mesa ignores it: a list calling itself runs 64
//! times.

use super::Gl;
use super::pixel_rect::UnpackSource;
use crate::enums as gl;
use crate::error::GlError;
use crate::objects::list::{
    AttributeKind, Command, DisplayList, MAX_LIST_NESTING, PixelMapType, StoredBatch,
};
use crate::objects::lock;
use crate::pipeline::assembly::PrimitiveMode;
use crate::pipeline::vertex::{AttributeValue, SameBits, VertexBatch};
use crate::state::CurrentState;
use crate::state::PixelStoreModes;
use crate::state::enable::MAX_TEXTURE_UNITS;
use crate::types::*;
use glam::Vec4;
use std::sync::Arc;

/// `glNewList`'s mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ListMode {
    Compile,
    CompileAndExecute,
}

/// A context's display-list state: the list being defined, and the depth of the lists
/// executing. (The list base is server state, `GlState::list_base`.)
#[derive(Debug, Default)]
pub(crate) struct ListState {
    /// A list is being defined and no command is executing: commands record.
    pub(crate) recording: bool,
    compiling: Option<Box<Compiling>>,
    /// How many lists are executing, one inside the other.
    depth: u32,
}

/// The number of attributes a stored batch tracks: colour, secondary colour, normal,
/// fog coordinate, edge flag, then the texture units.
const KINDS: usize = 5 + MAX_TEXTURE_UNITS;

fn kind_index(kind: AttributeKind) -> usize {
    match kind {
        AttributeKind::Color => 0,
        AttributeKind::SecondaryColor => 1,
        AttributeKind::Normal => 2,
        AttributeKind::FogCoord => 3,
        AttributeKind::EdgeFlag => 4,
        AttributeKind::TexCoord(u) => 5 + u,
    }
}

fn kind_of_index(i: usize) -> AttributeKind {
    match i {
        0 => AttributeKind::Color,
        1 => AttributeKind::SecondaryColor,
        2 => AttributeKind::Normal,
        3 => AttributeKind::FogCoord,
        4 => AttributeKind::EdgeFlag,
        u => AttributeKind::TexCoord(u - 5),
    }
}

/// The current value of attribute `kind`.
fn current_value(c: &CurrentState, kind: AttributeKind) -> AttributeValue {
    match kind {
        AttributeKind::Color => AttributeValue::Color(c.color),
        AttributeKind::SecondaryColor => AttributeValue::SecondaryColor(c.secondary_color),
        AttributeKind::Normal => AttributeValue::Normal(c.normal),
        AttributeKind::TexCoord(u) => AttributeValue::TexCoord(u, c.texcoords[u]),
        AttributeKind::FogCoord => AttributeValue::FogCoord(c.fog_coord),
        AttributeKind::EdgeFlag => AttributeValue::EdgeFlag(c.edge_flag),
    }
}

/// Makes `value` current.
fn set_current(c: &mut CurrentState, value: AttributeValue) {
    match value {
        AttributeValue::Color(v) => c.color = v,
        AttributeValue::SecondaryColor(v) => c.secondary_color = v,
        AttributeValue::Normal(v) => c.normal = v,
        AttributeValue::TexCoord(u, v) => c.texcoords[u] = v,
        AttributeValue::FogCoord(v) => c.fog_coord = v,
        AttributeValue::EdgeFlag(v) => c.edge_flag = v,
        AttributeValue::Material(_) => {}
    }
}

/// Bit-exact equality of two values of one attribute.
fn same_value(a: &AttributeValue, b: &AttributeValue) -> bool {
    use AttributeValue::*;
    match (a, b) {
        (Color(x), Color(y)) | (SecondaryColor(x), SecondaryColor(y)) => x.same_bits(y),
        (Normal(x), Normal(y)) => x.same_bits(y),
        (TexCoord(u, x), TexCoord(v, y)) => u == v && x.same_bits(y),
        (FogCoord(x), FogCoord(y)) => x.same_bits(y),
        (EdgeFlag(x), EdgeFlag(y)) => x == y,
        (Material(x), Material(y)) => x == y,
        _ => false,
    }
}

/// The attribute value an immediate-mode command sets, if it is one a stored batch
/// holds.
fn attribute_of(cmd: &Command) -> Option<AttributeValue> {
    Some(match *cmd {
        Command::Color(c) => AttributeValue::Color(c),
        Command::SecondaryColor([r, g, b]) => AttributeValue::SecondaryColor([r, g, b, 1.0]),
        Command::Normal(n) => AttributeValue::Normal(n),
        Command::TexCoord(t) => AttributeValue::TexCoord(0, t),
        Command::MultiTexCoord(target, t) => {
            let unit = target.wrapping_sub(gl::TEXTURE0) as usize;
            if unit >= MAX_TEXTURE_UNITS {
                return None;
            }
            AttributeValue::TexCoord(unit, t)
        }
        Command::FogCoord(f) => AttributeValue::FogCoord(f),
        Command::EdgeFlag(e) => AttributeValue::EdgeFlag(e != 0),
        _ => return None,
    })
}

/// A `glBegin` … `glEnd` run being built into a batch.
#[derive(Debug)]
struct OpenBatch {
    mode: GLenum,
    primitive: PrimitiveMode,
    vertices: VertexBatch,
    /// The attributes at `glBegin` as the compile assumes them, and as the run has
    /// changed them since.
    start: CurrentState,
    current: CurrentState,
    /// Per attribute kind: the vertex count when the run first set it.
    first_set: [Option<usize>; KINDS],
    /// Per attribute kind, in the order first set: the last value the run gave it.
    finals: Vec<AttributeValue>,
    index: Option<GLfloat>,
    /// The run's commands, kept in case it has to stay commands.
    raw: Vec<Command>,
}

/// The list being defined.
#[derive(Debug)]
struct Compiling {
    name: GLuint,
    mode: ListMode,
    commands: Vec<Command>,
    open: Option<OpenBatch>,
    /// The current attributes as the list's own commands have left them so far (a
    /// guess: the state the list is called in may differ), the value a batch assumes
    /// for the attributes it inherits.
    known: CurrentState,
}

impl Compiling {
    fn push(&mut self, cmd: Command) {
        if let Some(open) = &mut self.open {
            if open.take(&cmd) {
                open.raw.push(cmd);
                return;
            }
            if matches!(cmd, Command::End) {
                let open = self.open.take().expect("open batch");
                self.known = open.current.clone();
                self.commands.push(Command::Batch(Box::new(open.finish())));
                return;
            }
            // Anything else inside the run: it stays commands.
            self.spill();
        }
        if let Command::Begin(mode) = cmd {
            if let Ok(primitive) = PrimitiveMode::try_from(mode) {
                let mut vertices = VertexBatch::default();
                vertices.start(&self.known);
                self.open = Some(OpenBatch {
                    mode,
                    primitive,
                    vertices,
                    start: self.known.clone(),
                    current: self.known.clone(),
                    first_set: [None; KINDS],
                    finals: Vec::new(),
                    index: None,
                    raw: vec![cmd],
                });
                return;
            }
        }
        if let Some(value) = attribute_of(&cmd) {
            set_current(&mut self.known, value);
        }
        self.commands.push(cmd);
    }

    /// The open run stays the commands it was.
    fn spill(&mut self) {
        if let Some(open) = self.open.take() {
            self.known = open.current;
            self.commands.extend(open.raw);
        }
    }
}

impl OpenBatch {
    /// Adds a vertex or attribute command to the batch; false for any other command
    /// (or when memory runs out: the run then stays commands).
    fn take(&mut self, cmd: &Command) -> bool {
        match *cmd {
            Command::Vertex(v) | Command::VertexAttrib(0, v) => {
                self.vertices.push(Vec4::from_array(v), &self.current).is_ok()
            }
            Command::Index(c) => {
                self.index = Some(c);
                true
            }
            _ => {
                let Some(value) = attribute_of(cmd) else { return false };
                if self.vertices.may_change(value).is_err() {
                    return false;
                }
                let kind = AttributeKind::of(&value).expect("not a material");
                let k = kind_index(kind);
                if self.first_set[k].is_none() {
                    self.first_set[k] = Some(self.vertices.len());
                }
                match self.finals.iter_mut().find(|v| AttributeKind::of(v) == Some(kind)) {
                    Some(last) => *last = value,
                    None => self.finals.push(value),
                }
                set_current(&mut self.current, value);
                true
            }
        }
    }

    fn finish(self) -> StoredBatch {
        let n = self.vertices.len();
        let mut inherited = Vec::new();
        let mut set_from = Vec::new();
        for (k, first) in self.first_set.iter().enumerate() {
            let kind = kind_of_index(k);
            let count = first.unwrap_or(n);
            if count > 0 {
                inherited.push((current_value(&self.start, kind), count));
            }
            if let Some(first) = *first {
                set_from.push((kind, first));
            }
        }
        StoredBatch {
            mode: self.mode,
            primitive: self.primitive,
            vertices: self.vertices,
            inherited,
            set_from,
            finals: self.finals,
            index: self.index,
        }
    }
}

/// The bytes one name of a `glCallLists` type takes.
fn list_name_size(ty: GLenum) -> Option<usize> {
    match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => Some(1),
        gl::SHORT | gl::UNSIGNED_SHORT | gl::_2_BYTES => Some(2),
        gl::_3_BYTES => Some(3),
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT | gl::_4_BYTES => Some(4),
        _ => None,
    }
}

/// One `glCallLists` name from its bytes (GL 2.1 table 5.2): signed types sign-extend,
/// floats convert to integers, the n_BYTES types are big-endian byte sequences. The
/// list base is added (wrapping) at execution.
fn list_name(ty: GLenum, b: &[u8]) -> GLuint {
    match ty {
        gl::BYTE => b[0] as i8 as i32 as u32,
        gl::UNSIGNED_BYTE => b[0] as u32,
        gl::SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
        gl::UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
        gl::INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
        gl::UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
        gl::FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i32 as u32,
        gl::_2_BYTES => (b[0] as u32) << 8 | b[1] as u32,
        gl::_3_BYTES => (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32,
        _ => u32::from_be_bytes([b[0], b[1], b[2], b[3]]),
    }
}

impl Gl {
    /// Appends `cmd` to the list being defined; in `GL_COMPILE_AND_EXECUTE` mode it also
    /// executes (with recording off). Call only while `self.lists.recording`.
    #[cold]
    pub(crate) fn compile(&mut self, cmd: Command) {
        let mode = self.lists.compiling.as_ref().map(|c| c.mode);
        if mode == Some(ListMode::CompileAndExecute) {
            self.lists.recording = false;
            self.execute(&cmd);
            self.lists.recording = true;
        }
        if let Some(c) = &mut self.lists.compiling {
            c.push(cmd);
        }
    }

    /// An error in a command being captured into a list is raised when the list
    /// executes; otherwise now.
    pub(crate) fn fail(&mut self, error: GlError) {
        if self.lists.recording {
            self.compile(Command::Error(Box::new(error)))
        } else {
            self.errors.record(error)
        }
    }

    /// `glGenLists` (executed immediately): `range` consecutive unused names, each now
    /// an empty list; returns the first, or 0 for `range` 0 or when no such run exists.
    pub fn gen_lists(&mut self, range: GLsizei) -> GLuint {
        const CALL: &str = "glGenLists";
        if self.reject_in_begin_end(CALL) {
            return 0;
        }
        if range < 0 {
            self.errors.record(GlError::invalid_value(CALL, format!("range {range} is negative")));
            return 0;
        }
        if range == 0 {
            return 0;
        }
        let mut table = lock(&self.share.lists);
        let Some(first) = table.reserve_run(range as u32) else {
            drop(table);
            self.errors.record(GlError::out_of_memory(CALL, format!("no run of {range} unused names")));
            return 0;
        };
        let empty = Arc::new(DisplayList::default());
        for name in first..=first + (range as u32 - 1) {
            table.insert(name, empty.clone());
        }
        first
    }

    /// `glNewList`: starts defining list `list` (the old list of that name, if any,
    /// stays until `glEndList`).
    pub fn new_list(&mut self, list: GLuint, mode: GLenum) {
        const CALL: &str = "glNewList";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if list == 0 {
            return self.errors.record(GlError::invalid_value(CALL, "list 0 is not a list name"));
        }
        let mode = match mode {
            gl::COMPILE => ListMode::Compile,
            gl::COMPILE_AND_EXECUTE => ListMode::CompileAndExecute,
            other => return self.errors.record(GlError::invalid_enum(CALL, "mode", other)),
        };
        if let Some(c) = &self.lists.compiling {
            let e = GlError::invalid_operation(CALL, format!("list {} is being defined", c.name));
            return self.errors.record(e);
        }
        self.lists.compiling = Some(Box::new(Compiling {
            name: list,
            mode,
            commands: Vec::new(),
            open: None,
            known: self.state.current.clone(),
        }));
        self.lists.recording = self.lists.depth == 0;
    }

    /// `glEndList`: the list defined since `glNewList` replaces any list of its name.
    pub fn end_list(&mut self) {
        const CALL: &str = "glEndList";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        let Some(mut c) = self.lists.compiling.take() else {
            return self.errors.record(GlError::invalid_operation(CALL, "no list is being defined"));
        };
        self.lists.recording = false;
        c.spill();
        let mut commands = c.commands;
        commands.shrink_to_fit();
        lock(&self.share.lists).insert(c.name, Arc::new(DisplayList { commands }));
    }

    /// `glCallList`: executes list `list` (nothing if there is none).
    pub fn call_list(&mut self, list: GLuint) {
        if self.lists.recording {
            return self.compile(Command::CallList(list));
        }
        self.execute_list(list);
    }

    /// `glCallLists` for Rust callers: `lists` holds `n` names of type `ty` (table 5.2)
    /// as bytes in native order; each, plus the list base, is executed in turn.
    pub fn call_lists(&mut self, n: GLsizei, ty: GLenum, lists: &[u8]) {
        const CALL: &str = "glCallLists";
        let r = (|| {
            let size = list_name_size(ty).ok_or_else(|| GlError::invalid_enum(CALL, "type", ty))?;
            if n < 0 {
                return Err(GlError::invalid_value(CALL, format!("n {n} is negative")));
            }
            let len = n as usize * size;
            if lists.len() < len {
                return Err(GlError::invalid_operation(
                    CALL,
                    format!("lists holds {} bytes; {n} names need {len}", lists.len()),
                ));
            }
            Ok((size, len))
        })();
        let (size, len) = match r {
            Ok(v) => v,
            Err(e) => return self.fail(e),
        };
        let names = lists[..len].chunks_exact(size).map(|b| list_name(ty, b));
        if self.lists.recording {
            return self.compile(Command::CallLists(names.collect()));
        }
        let base = self.state.list_base;
        for name in names {
            self.execute_list(base.wrapping_add(name));
        }
    }

    /// The bytes `glCallLists(n, ty, …)` reads (0 for an invalid `n` or `ty`).
    pub fn call_lists_len(n: GLsizei, ty: GLenum) -> usize {
        list_name_size(ty).map_or(0, |size| n.max(0) as usize * size)
    }

    /// `glListBase`: the offset `glCallLists` adds to its names.
    pub fn list_base(&mut self, base: GLuint) {
        if self.lists.recording {
            return self.compile(Command::ListBase(base));
        }
        if self.reject_in_begin_end("glListBase") {
            return;
        }
        self.state.list_base = base;
    }

    /// `glDeleteLists` (executed immediately): frees lists `list .. list + range`;
    /// unused names are ignored.
    pub fn delete_lists(&mut self, list: GLuint, range: GLsizei) {
        const CALL: &str = "glDeleteLists";
        if self.reject_in_begin_end(CALL) {
            return;
        }
        if range < 0 {
            return self.errors.record(GlError::invalid_value(CALL, format!("range {range} is negative")));
        }
        let mut table = lock(&self.share.lists);
        let end = (list as u64 + range as u64).min(u32::MAX as u64 + 1);
        for name in list as u64..end {
            if name != 0 {
                table.remove(name as u32);
            }
        }
    }

    /// `glIsList` (executed immediately).
    pub fn is_list(&mut self, list: GLuint) -> GLboolean {
        if self.reject_in_begin_end("glIsList") {
            return 0;
        }
        lock(&self.share.lists).get(list).is_some() as GLboolean
    }

    /// The `glGet` names of display lists (GL 2.1 table 6.51).
    pub(crate) fn query_lists(&self, pname: GLenum) -> Option<super::StateValue> {
        use super::StateValue;
        let c = self.lists.compiling.as_ref();
        Some(match pname {
            gl::LIST_BASE => StateValue::integer(self.state.list_base as i64),
            gl::LIST_INDEX => StateValue::integer(c.map_or(0, |c| c.name) as i64),
            gl::LIST_MODE => StateValue::enumerant(c.map_or(0, |c| match c.mode {
                ListMode::Compile => gl::COMPILE,
                ListMode::CompileAndExecute => gl::COMPILE_AND_EXECUTE,
            })),
            gl::MAX_LIST_NESTING => StateValue::integer(MAX_LIST_NESTING as i64),
            _ => return None,
        })
    }

    /// Executes list `name` if it exists and the nesting limit allows.
    fn execute_list(&mut self, name: GLuint) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = lock(&self.share.lists).get(name).cloned() else { return };
        self.lists.depth += 1;
        let recording = std::mem::replace(&mut self.lists.recording, false);
        for cmd in &list.commands {
            self.execute(cmd);
        }
        self.lists.recording = recording;
        self.lists.depth -= 1;
    }

    /// Runs `f` with the unpack modes `modes` and no unpack buffer (a list's captured
    /// pixels are client memory laid out by the modes of their compile).
    fn with_unpack_modes(&mut self, modes: &PixelStoreModes, f: impl FnOnce(&mut Self)) {
        let saved = std::mem::replace(&mut self.state.pixel_store.unpack, *modes);
        let buffer = self.state.buffers.pixel_unpack.take();
        f(self);
        self.state.pixel_store.unpack = saved;
        self.state.buffers.pixel_unpack = buffer;
    }

    /// Draws a stored batch as the run it was compiled from would draw.
    fn execute_batch(&mut self, b: &StoredBatch) {
        if self.begin_mode.is_some() {
            return self.execute_batch_slowly(b);
        }
        let current = &self.state.current;
        let stale = b.inherited.iter().any(|(assumed, _)| {
            let kind = AttributeKind::of(assumed).expect("not a material");
            !same_value(assumed, &current_value(current, kind))
        });
        // The batch's material is the current one (a run with glMaterial stays commands).
        self.immediate_materials.clear();
        self.material_changed = false;
        if stale {
            let mut vertices = std::mem::take(&mut self.immediate_vertices);
            vertices.clone_from(&b.vertices);
            for (assumed, count) in &b.inherited {
                let kind = AttributeKind::of(assumed).expect("not a material");
                vertices.inherit(current_value(&self.state.current, kind), *count);
            }
            self.immediate_vertices = vertices;
            self.draw_immediate(b.primitive);
        } else {
            self.draw_batch(b.primitive, super::draw::Batch::Stored(&b.vertices));
        }
        self.apply_batch_finals(b);
    }

    fn apply_batch_finals(&mut self, b: &StoredBatch) {
        for &value in &b.finals {
            set_current(&mut self.state.current, value);
            if matches!(value, AttributeValue::Color(_)) {
                self.track_current_color();
            }
        }
        if let Some(index) = b.index {
            self.state.current.index = index;
        }
    }

    /// A stored batch as its commands, vertex by vertex: for a batch called while a
    /// `glBegin` is open (its `glBegin` then fails and its vertices join the open run).
    fn execute_batch_slowly(&mut self, b: &StoredBatch) {
        self.begin(b.mode);
        for i in 0..b.vertices.len() {
            let v = b.vertices.vertex(i);
            for &(kind, from) in &b.set_from {
                if i < from {
                    continue;
                }
                match kind {
                    AttributeKind::Color => self.color4f(v.color[0], v.color[1], v.color[2], v.color[3]),
                    AttributeKind::SecondaryColor => {
                        let [r, g, bl, _] = v.secondary_color;
                        self.secondary_color3f(r, g, bl)
                    }
                    AttributeKind::Normal => self.normal3f(v.normal[0], v.normal[1], v.normal[2]),
                    AttributeKind::TexCoord(u) => {
                        let [s, t, r, q] = v.texcoords[u];
                        self.multi_tex_coord4f(gl::TEXTURE0 + u as GLenum, s, t, r, q)
                    }
                    AttributeKind::FogCoord => self.fog_coordf(v.fog_coord),
                    AttributeKind::EdgeFlag => self.edge_flag(v.edge_flag as GLboolean),
                }
            }
            let [x, y, z, w] = v.position.to_array();
            self.vertex4f(x, y, z, w);
        }
        for &value in &b.finals {
            match value {
                AttributeValue::Color([r, g, bl, a]) => self.color4f(r, g, bl, a),
                AttributeValue::SecondaryColor([r, g, bl, _]) => self.secondary_color3f(r, g, bl),
                AttributeValue::Normal([x, y, z]) => self.normal3f(x, y, z),
                AttributeValue::TexCoord(u, [s, t, r, q]) => {
                    self.multi_tex_coord4f(gl::TEXTURE0 + u as GLenum, s, t, r, q)
                }
                AttributeValue::FogCoord(f) => self.fog_coordf(f),
                AttributeValue::EdgeFlag(e) => self.edge_flag(e as GLboolean),
                AttributeValue::Material(_) => {}
            }
        }
        if let Some(index) = b.index {
            self.indexf(index);
        }
        self.end();
    }

    /// Executes one command of a list.
    pub(crate) fn execute(&mut self, cmd: &Command) {
        use Command as C;
        match cmd {
            C::Error(e) => self.errors.record((**e).clone()),
            &C::Enable(cap) => self.enable(cap),
            &C::Disable(cap) => self.disable(cap),
            &C::Hint(t, m) => self.hint(t, m),
            &C::ClearColor([r, g, b, a]) => self.clear_color(r, g, b, a),
            &C::ClearDepth(d) => self.clear_depth(d),
            &C::ClearStencil(s) => self.clear_stencil(s),
            &C::ClearAccum([r, g, b, a]) => self.clear_accum(r, g, b, a),
            &C::Accum(op, v) => self.accum(op, v),
            &C::Clear(mask) => self.clear(mask),
            &C::ColorMask([r, g, b, a]) => self.color_mask(r, g, b, a),
            &C::DepthMask(f) => self.depth_mask(f),
            &C::StencilMask(m) => self.stencil_mask(m),
            &C::StencilMaskSeparate(face, m) => self.stencil_mask_separate(face, m),
            &C::Viewport([x, y, w, h]) => self.viewport(x, y, w, h),
            &C::DepthRange(n, f) => self.depth_range(n, f),
            &C::Scissor([x, y, w, h]) => self.scissor(x, y, w, h),
            &C::AlphaFunc(f, r) => self.alpha_func(f, r),
            &C::StencilFunc(f, r, m) => self.stencil_func(f, r, m),
            &C::StencilFuncSeparate(face, f, r, m) => self.stencil_func_separate(face, f, r, m),
            &C::StencilOp([a, b, c]) => self.stencil_op(a, b, c),
            &C::StencilOpSeparate([face, a, b, c]) => self.stencil_op_separate(face, a, b, c),
            &C::DepthFunc(f) => self.depth_func(f),
            &C::BlendFunc(s, d) => self.blend_func(s, d),
            &C::BlendFuncSeparate([a, b, c, d]) => self.blend_func_separate(a, b, c, d),
            &C::BlendEquation(m) => self.blend_equation(m),
            &C::BlendEquationSeparate(a, b) => self.blend_equation_separate(a, b),
            &C::BlendColor([r, g, b, a]) => self.blend_color(r, g, b, a),
            &C::LogicOp(op) => self.logic_op(op),
            &C::DrawBuffer(m) => self.draw_buffer(m),
            &C::ReadBuffer(m) => self.read_buffer(m),
            &C::PushAttrib(mask) => self.push_attrib(mask),
            C::PopAttrib => self.pop_attrib(),
            &C::Begin(mode) => self.begin(mode),
            C::End => self.end(),
            &C::Vertex([x, y, z, w]) => self.vertex4f(x, y, z, w),
            &C::Color([r, g, b, a]) => self.color4f(r, g, b, a),
            &C::SecondaryColor([r, g, b]) => self.secondary_color3f(r, g, b),
            &C::Normal([x, y, z]) => self.normal3f(x, y, z),
            &C::TexCoord([s, t, r, q]) => self.tex_coord4f(s, t, r, q),
            &C::MultiTexCoord(target, [s, t, r, q]) => self.multi_tex_coord4f(target, s, t, r, q),
            &C::FogCoord(f) => self.fog_coordf(f),
            &C::EdgeFlag(f) => self.edge_flag(f),
            &C::Index(c) => self.indexf(c),
            &C::VertexAttrib(i, [x, y, z, w]) => self.vertex_attrib4f(i, x, y, z, w),
            &C::Rect([x1, y1, x2, y2]) => self.rectf(x1, y1, x2, y2),
            &C::ShadeModel(m) => self.shade_model(m),
            C::Batch(b) => self.execute_batch(b),
            &C::PixelZoom(x, y) => self.pixel_zoom(x, y),
            &C::PixelTransferf(p, v) => self.pixel_transferf(p, v),
            &C::PixelTransferi(p, v) => self.pixel_transferi(p, v),
            &C::CopyPixels([x, y, w, h], ty) => self.copy_pixels(x, y, w, h, ty),
            C::Bitmap(b) => self.with_unpack_modes(&b.pixels.unpack, |gl| {
                let ([xo, yo], [xm, ym]) = (b.orig, b.moves);
                gl.bitmap(b.width, b.height, xo, yo, xm, ym, &b.pixels.bytes)
            }),
            C::DrawPixels(d) => self.with_unpack_modes(&d.pixels.unpack, |gl| {
                gl.draw_pixels(d.width, d.height, d.format, d.type_, &d.pixels.bytes)
            }),
            C::PixelMap(m) => match m.ty {
                PixelMapType::Float => {
                    let values: Vec<GLfloat> = bytemuck::pod_collect_to_vec(&m.bytes);
                    self.pixel_mapfv(m.map, m.mapsize, &values)
                }
                PixelMapType::UnsignedInt => {
                    let values: Vec<GLuint> = bytemuck::pod_collect_to_vec(&m.bytes);
                    self.pixel_mapuiv(m.map, m.mapsize, &values)
                }
                PixelMapType::UnsignedShort => {
                    let values: Vec<GLushort> = bytemuck::pod_collect_to_vec(&m.bytes);
                    self.pixel_mapusv(m.map, m.mapsize, &values)
                }
            },
            &C::FrontFace(m) => self.front_face(m),
            &C::CullFace(m) => self.cull_face(m),
            &C::PolygonMode(f, m) => self.polygon_mode(f, m),
            &C::PolygonOffset(f, u) => self.polygon_offset(f, u),
            C::PolygonStipple(p) => self.with_unpack_modes(&p.unpack, |gl| gl.polygon_stipple(&p.bytes)),
            &C::LineWidth(w) => self.line_width(w),
            &C::LineStipple(f, p) => self.line_stipple(f, p),
            &C::PointSize(s) => self.point_size(s),
            &C::PointParameterf(p, v) => self.point_parameterf(p, v),
            &C::PointParameteri(p, v) => self.point_parameteri(p, v),
            C::PointParameterfv(p, v) => self.point_parameterfv(*p, v),
            C::PointParameteriv(p, v) => self.point_parameteriv(*p, v),
            &C::Fogf(p, v) => self.fogf(p, v),
            &C::Fogi(p, v) => self.fogi(p, v),
            C::Fogfv(p, v) => self.fogfv(*p, v),
            C::Fogiv(p, v) => self.fogiv(*p, v),
            &C::MatrixMode(m) => self.matrix_mode(m),
            C::LoadIdentity => self.load_identity(),
            C::LoadMatrixf(m) => self.load_matrixf(m),
            C::LoadMatrixd(m) => self.load_matrixd(m),
            C::MultMatrixf(m) => self.mult_matrixf(m),
            C::MultMatrixd(m) => self.mult_matrixd(m),
            C::LoadTransposeMatrixf(m) => self.load_transpose_matrixf(m),
            C::LoadTransposeMatrixd(m) => self.load_transpose_matrixd(m),
            C::MultTransposeMatrixf(m) => self.mult_transpose_matrixf(m),
            C::MultTransposeMatrixd(m) => self.mult_transpose_matrixd(m),
            &C::Translatef([x, y, z]) => self.translatef(x, y, z),
            &C::Translated([x, y, z]) => self.translated(x, y, z),
            &C::Rotatef([a, x, y, z]) => self.rotatef(a, x, y, z),
            C::Rotated(v) => self.rotated(v[0], v[1], v[2], v[3]),
            &C::Scalef([x, y, z]) => self.scalef(x, y, z),
            &C::Scaled([x, y, z]) => self.scaled(x, y, z),
            C::Frustum(v) => self.frustum(v[0], v[1], v[2], v[3], v[4], v[5]),
            C::Ortho(v) => self.ortho(v[0], v[1], v[2], v[3], v[4], v[5]),
            C::PushMatrix => self.push_matrix(),
            C::PopMatrix => self.pop_matrix(),
            C::ClipPlane(p, e) => self.clip_plane(*p, e),
            &C::Lightf(l, p, v) => self.lightf(l, p, v),
            &C::Lighti(l, p, v) => self.lighti(l, p, v),
            C::Lightfv(l, p, v) => self.lightfv(*l, *p, v),
            C::Lightiv(l, p, v) => self.lightiv(*l, *p, v),
            &C::Materialf(f, p, v) => self.materialf(f, p, v),
            &C::Materiali(f, p, v) => self.materiali(f, p, v),
            C::Materialfv(f, p, v) => self.materialfv(*f, *p, v),
            C::Materialiv(f, p, v) => self.materialiv(*f, *p, v),
            &C::LightModelf(p, v) => self.light_modelf(p, v),
            &C::LightModeli(p, v) => self.light_modeli(p, v),
            C::LightModelfv(p, v) => self.light_modelfv(*p, v),
            C::LightModeliv(p, v) => self.light_modeliv(*p, v),
            &C::ColorMaterial(f, m) => self.color_material(f, m),
            &C::RasterPos([x, y, z, w]) => self.raster_pos4f(x, y, z, w),
            &C::WindowPos([x, y, z]) => self.window_pos3f(x, y, z),
            &C::CallList(list) => self.execute_list(list),
            C::CallLists(names) => {
                let base = self.state.list_base;
                for &name in names.iter() {
                    self.execute_list(base.wrapping_add(name));
                }
            }
            &C::ListBase(base) => self.list_base(base),
            &C::BindTexture(target, texture) => self.bind_texture(target, texture),
            &C::ActiveTexture(unit) => self.active_texture(unit),
            C::PrioritizeTextures(p) => {
                let (names, priorities): (Vec<GLuint>, Vec<GLclampf>) = p.iter().copied().unzip();
                self.prioritize_textures(names.len() as GLsizei, &names, &priorities)
            }
            &C::TexParameterf(t, p, v) => self.tex_parameterf(t, p, v),
            &C::TexParameteri(t, p, v) => self.tex_parameteri(t, p, v),
            C::TexParameterfv(t, p, v) => self.tex_parameterfv(*t, *p, v),
            C::TexParameteriv(t, p, v) => self.tex_parameteriv(*t, *p, v),
            &C::TexEnvf(t, p, v) => self.tex_envf(t, p, v),
            &C::TexEnvi(t, p, v) => self.tex_envi(t, p, v),
            C::TexEnvfv(t, p, v) => self.tex_envfv(*t, *p, v),
            C::TexEnviv(t, p, v) => self.tex_enviv(*t, *p, v),
            &C::TexGenf(c, p, v) => self.tex_genf(c, p, v),
            &C::TexGeni(c, p, v) => self.tex_geni(c, p, v),
            C::TexGenfv(c, p, v) => self.tex_genfv(*c, *p, v),
            C::TexGeniv(c, p, v) => self.tex_geniv(*c, *p, v),
            C::TexImage(t) => {
                let image = |gl: &mut Self, source| {
                    gl.tex_image_from(
                        t.dims,
                        t.target,
                        t.level,
                        t.internal_format,
                        t.size,
                        t.border,
                        t.format,
                        t.type_,
                        source,
                    )
                };
                match &t.pixels {
                    Some(p) => self
                        .with_unpack_modes(&p.unpack, |gl| image(gl, Some(UnpackSource::Client(&p.bytes)))),
                    None => {
                        self.with_unpack_modes(&self.state.pixel_store.unpack.clone(), |gl| image(gl, None))
                    }
                }
            }
            C::TexSubImage(t) => self.with_unpack_modes(&t.pixels.unpack, |gl| {
                let source = UnpackSource::Client(&t.pixels.bytes);
                gl.tex_sub_image_from(t.dims, t.target, t.level, t.offset, t.size, t.format, t.type_, source)
            }),
            C::CopyTexImage(a) => {
                let [dims, target, level, internal, x, y, w, h, border] = **a;
                let (dims, target, internal) = (dims as usize, target as GLenum, internal as GLenum);
                self.copy_tex_image(dims, target, level, internal, x, y, w, h, border)
            }
            C::CopyTexSubImage(a) => {
                let [dims, target, level, xo, yo, zo, x, y, w, h] = **a;
                self.copy_tex_sub_image(dims as usize, target as GLenum, level, [xo, yo, zo], x, y, w, h)
            }
            &C::GenerateMipmap(target) => self.generate_mipmap(target),
            C::Map1(m) => self.map1f(m.target, m.domain[0], m.domain[1], m.stride, m.order, &m.points),
            C::Map2(m) => {
                let ([u1, u2, v1, v2], [us, uo, vs, vo]) = (m.domain, m.layout);
                self.map2f(m.target, u1, u2, us, uo, v1, v2, vs, vo, &m.points)
            }
            &C::MapGrid1(n, u1, u2) => self.map_grid1f(n, u1, u2),
            C::MapGrid2(g) => {
                let (un, u1, u2, vn, v1, v2) = **g;
                self.map_grid2f(un, u1, u2, vn, v1, v2)
            }
            &C::EvalCoord1(u) => self.eval_coord1(u),
            &C::EvalCoord2(u, v) => self.eval_coord2(u, v),
            &C::EvalPoint1(i) => self.eval_point1(i),
            &C::EvalPoint2(i, j) => self.eval_point2(i, j),
            &C::EvalMesh1(mode, i1, i2) => self.eval_mesh1(mode, i1, i2),
            C::EvalMesh2(mode, r) => {
                let [i1, i2, j1, j2] = **r;
                self.eval_mesh2(*mode, i1, i2, j1, j2)
            }
            &C::PassThrough(token) => self.pass_through(token),
            C::InitNames => self.init_names(),
            &C::PushName(name) => self.push_name(name),
            C::PopName => self.pop_name(),
            &C::LoadName(name) => self.load_name(name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Context;

    /// The kinds of a list's commands, by their debug names.
    fn kinds(gl: &Gl, name: GLuint) -> Vec<String> {
        let list = lock(&gl.share.lists).get(name).cloned().expect("a list");
        list.commands.iter().map(|c| format!("{c:?}").split(['(', ' ']).next().unwrap().to_string()).collect()
    }

    #[test]
    fn begin_end_runs_of_vertices_and_attributes_become_batches() {
        Context::builder(4, 4)
            .build()
            .unwrap()
            .with(|gl| {
                gl.new_list(1, gl::COMPILE);
                gl.normal3f(0.0, 0.0, 1.0);
                gl.begin(gl::TRIANGLES);
                gl.color4f(1.0, 0.0, 0.0, 1.0);
                for i in 0..3 {
                    gl.vertex4f(i as f32, 0.0, 0.0, 1.0);
                }
                gl.end();
                // A material inside the run: it stays commands.
                gl.begin(gl::POINTS);
                gl.materialf(gl::FRONT, gl::SHININESS, 3.0);
                gl.vertex4f(0.0, 0.0, 0.0, 1.0);
                gl.end();
                // A bad mode, and a run left open at EndList: commands too.
                gl.begin(0x1234);
                gl.end();
                gl.begin(gl::LINES);
                gl.vertex4f(0.0, 0.0, 0.0, 1.0);
                gl.end_list();
                let expected = [
                    "Normal",
                    "Batch",
                    "Begin",
                    "Materialf",
                    "Vertex",
                    "End",
                    "Begin",
                    "End",
                    "Begin",
                    "Vertex",
                ];
                assert_eq!(kinds(gl, 1), expected);
                let list = lock(&gl.share.lists).get(1).cloned().unwrap();
                let Command::Batch(b) = &list.commands[1] else { unreachable!() };
                assert_eq!(b.vertices.len(), 3);
                assert_eq!(b.vertices.color.uniform(), Some([1.0, 0.0, 0.0, 1.0]));
                // The normal is inherited by all three vertices, and the compile assumed
                // the one the list set before the run.
                assert!(
                    b.inherited
                        .iter()
                        .any(|(v, n)| matches!(v, AttributeValue::Normal([0.0, 0.0, 1.0])) && *n == 3)
                );
                assert!(!b.inherited.iter().any(|(v, _)| matches!(v, AttributeValue::Color(_))));
            })
            .unwrap();
    }

    #[test]
    fn array_draws_compile_to_batches_of_their_values() {
        Context::builder(4, 4)
            .build()
            .unwrap()
            .with(|gl| {
                let positions = [0f32, 0.0, 1.0, 0.0, 0.0, 1.0];
                gl.vertex_pointer(2, gl::FLOAT, 0, positions.as_ptr() as usize);
                gl.enable_client_state(gl::VERTEX_ARRAY);
                gl.new_list(1, gl::COMPILE);
                // SAFETY: three vertices.
                unsafe { gl.draw_arrays(gl::TRIANGLES, 0, 3) };
                gl.end_list();
                assert_eq!(kinds(gl, 1), ["Batch"]);
                let list = lock(&gl.share.lists).get(1).cloned().unwrap();
                let Command::Batch(b) = &list.commands[0] else { unreachable!() };
                assert_eq!(b.vertices.positions[2], Vec4::new(0.0, 1.0, 0.0, 1.0));
            })
            .unwrap();
    }

    #[test]
    fn call_lists_names_decode_as_table_5_2() {
        assert_eq!(list_name(gl::BYTE, &[0xFF]), u32::MAX);
        assert_eq!(list_name(gl::UNSIGNED_BYTE, &[0xFF]), 255);
        assert_eq!(list_name(gl::_2_BYTES, &[1, 2]), 0x102);
        assert_eq!(list_name(gl::_3_BYTES, &[1, 2, 3]), 0x10203);
        assert_eq!(list_name(gl::_4_BYTES, &[1, 2, 3, 4]), 0x1020304);
        assert_eq!(list_name(gl::FLOAT, &2.75f32.to_ne_bytes()), 2);
        assert_eq!(list_name(gl::SHORT, &(-2i16).to_ne_bytes()), (-2i32) as u32);
    }
}
