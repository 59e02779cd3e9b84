//! A seeded random API-sequence test (issue 16): thousands of GL commands per seed, with
//! valid and invalid arguments, drawn from a table of generators and sent through the
//! Rust layer (`Context::with` and the methods of `Gl`).
//!
//! After every command the test checks that nothing panicked (the seed, the call's
//! index and its description are reported), that the error it left is one the spec
//! allows for that command (each generator declares its set; a command that is not
//! legal between `glBegin` and `glEnd` may also give `GL_INVALID_OPERATION` there,
//! GL 2.1 §2.6.3), and that basic state stays consistent: the framebuffer keeps its
//! size, `GL_MATRIX_MODE` is a valid mode, the stack depths are within their limits.
//! Display lists are among the commands: while one is being defined the commands
//! record (their errors wait for `glCallList`, which may therefore give any error);
//! a list never calls another (see `gen_lists`).
//!
//! Client memory: every client array pointer the generators set points into one arena
//! that lives as long as the context, and a draw that may read a client array uses
//! indices below [`CLIENT_SAFE`], for which every pointer/stride the generators choose
//! stays inside the arena. Draws with out-of-range indices are only made when every
//! enabled array is in a buffer object, where minigl must check the bounds itself.
//!
//! The normal run is 8 seeds × 3000 calls. On demand:
//! `MINIGL_RANDOM_CALLS=100000 MINIGL_RANDOM_SEED=12345 cargo test -p minigl --test
//! random_calls -- --nocapture` runs one seed (or, without `MINIGL_RANDOM_SEED`, the
//! 8 default seeds) for that many calls. `--nocapture` prints the counts: calls tried
//! and errors seen by kind.

use minigl::gl;
use minigl::gl::types::*;
use minigl::{Context, Gl};
use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};

const WIDTH: usize = 32;
const HEIGHT: usize = 24;

/// The largest vertex index a draw reading client arrays may use: offsets ≤ 256,
/// strides ≤ 64 and elements ≤ 64 bytes keep `256 + CLIENT_SAFE * 64 + 64` inside the
/// 64 KiB arena.
const CLIENT_SAFE: u32 = 200;
const ARENA_WORDS: usize = 8192;

// The errors a generator allows, as bits.
const E: u8 = 1; // GL_INVALID_ENUM
const V: u8 = 2; // GL_INVALID_VALUE
const O: u8 = 4; // GL_INVALID_OPERATION
const SO: u8 = 8; // GL_STACK_OVERFLOW
const SU: u8 = 16; // GL_STACK_UNDERFLOW
const M: u8 = 32; // GL_OUT_OF_MEMORY

fn error_bit(code: GLenum) -> u8 {
    match code {
        gl::INVALID_ENUM => E,
        gl::INVALID_VALUE => V,
        gl::INVALID_OPERATION => O,
        gl::STACK_OVERFLOW => SO,
        gl::STACK_UNDERFLOW => SU,
        gl::OUT_OF_MEMORY => M,
        _ => 0,
    }
}

fn error_name(code: GLenum) -> &'static str {
    match code {
        gl::INVALID_ENUM => "GL_INVALID_ENUM",
        gl::INVALID_VALUE => "GL_INVALID_VALUE",
        gl::INVALID_OPERATION => "GL_INVALID_OPERATION",
        gl::STACK_OVERFLOW => "GL_STACK_OVERFLOW",
        gl::STACK_UNDERFLOW => "GL_STACK_UNDERFLOW",
        gl::OUT_OF_MEMORY => "GL_OUT_OF_MEMORY",
        _ => "unknown error code",
    }
}

/// xorshift64*: small, deterministic, good enough to pick commands.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as u64) as i64
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }
    /// One of `valid`, or (one time in ten) a value GL does not accept here.
    fn enumerant(&mut self, valid: &[GLenum]) -> GLenum {
        if self.chance(10) {
            match self.below(4) {
                0 => 0,
                1 => u32::MAX,
                2 => self.pick(valid).wrapping_add(1 + self.below(3) as u32),
                _ => self.next() as u32,
            }
        } else {
            self.pick(valid)
        }
    }
    /// A float, usually modest, sometimes extreme.
    fn float(&mut self) -> f32 {
        if self.chance(6) {
            self.pick(&[
                f32::NAN,
                f32::INFINITY,
                f32::NEG_INFINITY,
                1e30,
                -1e30,
                1e38,
                -1e38,
                f32::MAX,
                f32::MIN_POSITIVE,
                0.0,
                -0.0,
            ])
        } else {
            (self.below(1 << 20) as f32 / (1 << 19) as f32 - 1.0) * 2.0
        }
    }
    /// A size or count: small, zero, negative or huge.
    fn size(&mut self, typical: i64) -> i32 {
        match self.below(20) {
            0 => -1,
            1 => i32::MIN,
            2 => i32::MAX,
            3 => 0,
            4 => self.range(typical, typical * 100) as i32,
            _ => self.range(1, typical) as i32,
        }
    }
    /// A window coordinate: inside, near or far outside the 32×24 window.
    fn coord(&mut self) -> i32 {
        match self.below(12) {
            0 => i32::MIN,
            1 => i32::MAX,
            2 => -self.range(1, 100) as i32,
            3 => i32::MAX - self.range(0, 100) as i32,
            _ => self.range(0, 40) as i32,
        }
    }
}

/// What the run keeps across calls: the client arena and the object names in use.
struct Env {
    arena: Vec<u64>,
    buffers: Vec<GLuint>,
    vaos: Vec<GLuint>,
}

impl Env {
    fn arena_ptr(&self, offset: usize) -> usize {
        self.arena.as_ptr() as usize + offset
    }
}

/// A command to run, with the run's environment at hand.
type Command = dyn FnOnce(&mut Gl, &mut Env);

/// One planned command: what it is, the errors it may leave, whether it is legal
/// between Begin and End, and the command itself.
struct Planned {
    desc: String,
    allowed: u8,
    in_begin_ok: bool,
    run: Box<Command>,
}

fn plan(desc: String, allowed: u8, run: impl FnOnce(&mut Gl, &mut Env) + 'static) -> Planned {
    Planned { desc, allowed, in_begin_ok: false, run: Box::new(run) }
}

fn plan_in_begin(desc: String, allowed: u8, run: impl FnOnce(&mut Gl, &mut Env) + 'static) -> Planned {
    Planned { desc, allowed, in_begin_ok: true, run: Box::new(run) }
}

type Generator = fn(&mut Rng, &mut Env, &mut Gl) -> Planned;

const CAPS: &[GLenum] = &[
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::CULL_FACE,
    gl::LIGHTING,
    gl::LIGHT0,
    gl::LIGHT0 + 7,
    gl::LIGHT0 + 8,
    gl::CLIP_PLANE0,
    gl::CLIP_PLANE0 + 5,
    gl::CLIP_PLANE0 + 6,
    gl::FOG,
    gl::SCISSOR_TEST,
    gl::STENCIL_TEST,
    gl::ALPHA_TEST,
    gl::LINE_STIPPLE,
    gl::POLYGON_STIPPLE,
    gl::POINT_SMOOTH,
    gl::LINE_SMOOTH,
    gl::POLYGON_SMOOTH,
    gl::NORMALIZE,
    gl::RESCALE_NORMAL,
    gl::COLOR_MATERIAL,
    gl::POLYGON_OFFSET_FILL,
    gl::POLYGON_OFFSET_LINE,
    gl::POLYGON_OFFSET_POINT,
    gl::COLOR_LOGIC_OP,
    gl::DITHER,
    gl::TEXTURE_2D,
    gl::TEXTURE_1D,
    gl::TEXTURE_3D,
    gl::TEXTURE_CUBE_MAP,
    gl::POINT_SPRITE,
    gl::TEXTURE_GEN_S,
];

const CLIENT_CAPS: &[GLenum] = &[
    gl::VERTEX_ARRAY,
    gl::NORMAL_ARRAY,
    gl::COLOR_ARRAY,
    gl::SECONDARY_COLOR_ARRAY,
    gl::INDEX_ARRAY,
    gl::FOG_COORD_ARRAY,
    gl::TEXTURE_COORD_ARRAY,
    gl::EDGE_FLAG_ARRAY,
];

const MODES: &[GLenum] = &[
    gl::POINTS,
    gl::LINES,
    gl::LINE_LOOP,
    gl::LINE_STRIP,
    gl::TRIANGLES,
    gl::TRIANGLE_STRIP,
    gl::TRIANGLE_FAN,
    gl::QUADS,
    gl::QUAD_STRIP,
    gl::POLYGON,
];

const FUNCS: &[GLenum] =
    &[gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS];

const FACTORS: &[GLenum] = &[
    gl::ZERO,
    gl::ONE,
    gl::SRC_COLOR,
    gl::ONE_MINUS_SRC_COLOR,
    gl::DST_COLOR,
    gl::SRC_ALPHA,
    gl::ONE_MINUS_DST_ALPHA,
    gl::SRC_ALPHA_SATURATE,
    gl::CONSTANT_COLOR,
    gl::ONE_MINUS_CONSTANT_ALPHA,
];

const STENCIL_OPS: &[GLenum] =
    &[gl::KEEP, gl::ZERO, gl::REPLACE, gl::INCR, gl::DECR, gl::INVERT, gl::INCR_WRAP, gl::DECR_WRAP];

const FORMATS: &[GLenum] = &[
    gl::RGBA,
    gl::RGB,
    gl::BGRA,
    gl::BGR,
    gl::RED,
    gl::GREEN,
    gl::BLUE,
    gl::ALPHA,
    gl::LUMINANCE,
    gl::LUMINANCE_ALPHA,
    gl::DEPTH_COMPONENT,
    gl::STENCIL_INDEX,
    gl::COLOR_INDEX,
];

const TYPES: &[GLenum] = &[
    gl::UNSIGNED_BYTE,
    gl::BYTE,
    gl::UNSIGNED_SHORT,
    gl::SHORT,
    gl::UNSIGNED_INT,
    gl::INT,
    gl::FLOAT,
    gl::BITMAP,
    gl::UNSIGNED_BYTE_3_3_2,
    gl::UNSIGNED_BYTE_2_3_3_REV,
    gl::UNSIGNED_SHORT_5_6_5,
    gl::UNSIGNED_SHORT_4_4_4_4,
    gl::UNSIGNED_SHORT_1_5_5_5_REV,
    gl::UNSIGNED_INT_8_8_8_8,
    gl::UNSIGNED_INT_8_8_8_8_REV,
    gl::UNSIGNED_INT_2_10_10_10_REV,
];

const ARRAY_TYPES: &[GLenum] = &[
    gl::BYTE,
    gl::UNSIGNED_BYTE,
    gl::SHORT,
    gl::UNSIGNED_SHORT,
    gl::INT,
    gl::UNSIGNED_INT,
    gl::FLOAT,
    gl::DOUBLE,
];

const BUFFER_TARGETS: &[GLenum] =
    &[gl::ARRAY_BUFFER, gl::ELEMENT_ARRAY_BUFFER, gl::PIXEL_PACK_BUFFER, gl::PIXEL_UNPACK_BUFFER];

const QUERIES: &[GLenum] = &[
    gl::VIEWPORT,
    gl::SCISSOR_BOX,
    gl::DEPTH_RANGE,
    gl::MODELVIEW_MATRIX,
    gl::PROJECTION_MATRIX,
    gl::CURRENT_COLOR,
    gl::CURRENT_RASTER_POSITION,
    gl::POINT_SIZE,
    gl::LINE_WIDTH,
    gl::FOG_COLOR,
    gl::BLEND_SRC,
    gl::STENCIL_FUNC,
    gl::ARRAY_BUFFER_BINDING,
    gl::ELEMENT_ARRAY_BUFFER_BINDING,
    gl::MAX_VIEWPORT_DIMS,
    gl::ALIASED_POINT_SIZE_RANGE,
    gl::COLOR_WRITEMASK,
];

/// Whether a draw may read a client array: some enabled array has no buffer (the
/// conservative answer, all units and generic attributes looked at).
fn client_arrays_in_use(gl: &mut Gl) -> bool {
    let fixed = [
        (gl::VERTEX_ARRAY, gl::VERTEX_ARRAY_BUFFER_BINDING),
        (gl::NORMAL_ARRAY, gl::NORMAL_ARRAY_BUFFER_BINDING),
        (gl::COLOR_ARRAY, gl::COLOR_ARRAY_BUFFER_BINDING),
        (gl::SECONDARY_COLOR_ARRAY, gl::SECONDARY_COLOR_ARRAY_BUFFER_BINDING),
        (gl::INDEX_ARRAY, gl::INDEX_ARRAY_BUFFER_BINDING),
        (gl::FOG_COORD_ARRAY, gl::FOG_COORD_ARRAY_BUFFER_BINDING),
        (gl::EDGE_FLAG_ARRAY, gl::EDGE_FLAG_ARRAY_BUFFER_BINDING),
    ];
    for (cap, binding) in fixed {
        if gl.is_enabled(cap) != 0 && gl.get_integer(binding) == 0 {
            return true;
        }
    }
    let active = gl.get_integer(gl::CLIENT_ACTIVE_TEXTURE) as GLenum;
    let units = gl.get_integer(gl::MAX_TEXTURE_COORDS).max(1) as GLenum;
    let mut client = false;
    for unit in 0..units {
        gl.client_active_texture(gl::TEXTURE0 + unit);
        if gl.is_enabled(gl::TEXTURE_COORD_ARRAY) != 0
            && gl.get_integer(gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING) == 0
        {
            client = true;
        }
    }
    gl.client_active_texture(active);
    let attribs = gl.get_integer(gl::MAX_VERTEX_ATTRIBS).max(0) as GLuint;
    for i in 0..attribs {
        let mut v = [0];
        gl.get_vertex_attribiv(i, gl::VERTEX_ATTRIB_ARRAY_ENABLED, &mut v);
        let enabled = v[0] != 0;
        gl.get_vertex_attribiv(i, gl::VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &mut v);
        if enabled && v[0] == 0 {
            client = true;
        }
    }
    // The queries above must not have erred (they would hide the draw's own error).
    assert_eq!(gl.get_error(), gl::NO_ERROR, "client-array queries");
    client
}

/// A pointer argument for an array command: an offset into the bound array buffer,
/// or an address in the arena (0 sometimes: a null client pointer).
fn array_pointer(rng: &mut Rng, env: &Env, gl: &mut Gl) -> usize {
    if gl.in_begin_end() {
        return env.arena_ptr(0);
    }
    if gl.get_integer(gl::ARRAY_BUFFER_BINDING) != 0 {
        match rng.below(6) {
            0 => usize::MAX - rng.below(64) as usize,
            1 => rng.below(1 << 20) as usize,
            _ => rng.below(64) as usize * 4,
        }
    } else if rng.chance(3) {
        0
    } else {
        env.arena_ptr(rng.below(65) as usize * 4)
    }
}

fn stride(rng: &mut Rng) -> i32 {
    match rng.below(10) {
        0 => -rng.range(1, 8) as i32,
        1..=4 => 0,
        _ => rng.range(1, 16) as i32 * 4,
    }
}

/// A size from the pixel-store state for a client rectangle `w`×`h`: generous, capped.
fn rect_bytes(gl: &mut Gl, pack: bool, w: i32, h: i32) -> usize {
    let q = |gl: &mut Gl, p: GLenum, u: GLenum| gl.get_integer(if pack { p } else { u }).max(0) as u64;
    let row_len = q(gl, gl::PACK_ROW_LENGTH, gl::UNPACK_ROW_LENGTH);
    let skip_p = q(gl, gl::PACK_SKIP_PIXELS, gl::UNPACK_SKIP_PIXELS);
    let skip_r = q(gl, gl::PACK_SKIP_ROWS, gl::UNPACK_SKIP_ROWS);
    let (w, h) = (w.max(0) as u64, h.max(0) as u64);
    let row = (row_len.max(w) + skip_p).saturating_mul(16).saturating_add(8);
    let bytes = row.saturating_mul(h + skip_r + 1);
    if bytes > 1 << 22 { 64 } else { bytes as usize }
}

fn gen_enable(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let cap = rng.enumerant(CAPS);
    let on = rng.chance(60);
    plan(format!("{}({cap:#x})", if on { "glEnable" } else { "glDisable" }), E, move |gl, _| {
        if on { gl.enable(cap) } else { gl.disable(cap) }
    })
}

fn gen_is_enabled(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let cap = rng.enumerant(CAPS);
    plan(format!("glIsEnabled({cap:#x})"), E, move |gl, _| {
        gl.is_enabled(cap);
    })
}

fn gen_client_state(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let cap = rng.enumerant(CLIENT_CAPS);
    let on = rng.chance(60);
    plan(format!("gl{}ClientState({cap:#x})", if on { "Enable" } else { "Disable" }), E, move |gl, _| {
        if on { gl.enable_client_state(cap) } else { gl.disable_client_state(cap) }
    })
}

fn gen_attrib_array(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let index = rng.range(0, 18) as GLuint;
    let on = rng.chance(50);
    plan(format!("gl{}VertexAttribArray({index})", if on { "Enable" } else { "Disable" }), V, move |gl, _| {
        if on { gl.enable_vertex_attrib_array(index) } else { gl.disable_vertex_attrib_array(index) }
    })
}

fn gen_client_active_texture(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let unit = gl::TEXTURE0 + rng.range(0, 10) as GLenum;
    plan(format!("glClientActiveTexture({unit:#x})"), E, move |gl, _| gl.client_active_texture(unit))
}

fn gen_matrix_mode(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let mode = rng.enumerant(&[gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE, gl::COLOR]);
    plan(format!("glMatrixMode({mode:#x})"), E, move |gl, _| gl.matrix_mode(mode))
}

fn gen_matrix_op(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let f: [f32; 4] = [rng.float(), rng.float(), rng.float(), rng.float()];
    let m: [f32; 16] = std::array::from_fn(|_| rng.float());
    let d: [f64; 6] = std::array::from_fn(|_| rng.float() as f64 * 10.0);
    match rng.below(10) {
        0 => plan("glLoadIdentity".into(), 0, |gl, _| gl.load_identity()),
        1 => plan("glPushMatrix".into(), SO, |gl, _| gl.push_matrix()),
        2 => plan("glPopMatrix".into(), SU, |gl, _| gl.pop_matrix()),
        3 => plan(format!("glTranslatef{:?}", &f[..3]), 0, move |gl, _| gl.translatef(f[0], f[1], f[2])),
        4 => plan(format!("glScalef{:?}", &f[..3]), 0, move |gl, _| gl.scalef(f[0], f[1], f[2])),
        5 => plan(format!("glRotatef{f:?}"), 0, move |gl, _| gl.rotatef(f[0] * 90.0, f[1], f[2], f[3])),
        6 => plan(format!("glLoadMatrixf{m:?}"), 0, move |gl, _| gl.load_matrixf(&m)),
        7 => plan(format!("glMultMatrixf{m:?}"), 0, move |gl, _| gl.mult_matrixf(&m)),
        8 => plan(format!("glFrustum{d:?}"), V, move |gl, _| gl.frustum(d[0], d[1], d[2], d[3], d[4], d[5])),
        _ => plan(format!("glOrtho{d:?}"), V, move |gl, _| gl.ortho(d[0], d[1], d[2], d[3], d[4], d[5])),
    }
}

fn gen_viewport_scissor(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let (x, y) = (rng.coord(), rng.coord());
    let (w, h) = (rng.size(40), rng.size(40));
    if rng.chance(50) {
        plan(format!("glViewport({x}, {y}, {w}, {h})"), V, move |gl, _| gl.viewport(x, y, w, h))
    } else {
        plan(format!("glScissor({x}, {y}, {w}, {h})"), V, move |gl, _| gl.scissor(x, y, w, h))
    }
}

fn gen_depth_range(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let (n, f) = (rng.float() as f64, rng.float() as f64);
    plan(format!("glDepthRange({n}, {f})"), 0, move |gl, _| gl.depth_range(n, f))
}

fn gen_clear(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let c = [rng.float(), rng.float(), rng.float(), rng.float()];
    match rng.below(5) {
        0 => plan(format!("glClearColor{c:?}"), 0, move |gl, _| gl.clear_color(c[0], c[1], c[2], c[3])),
        1 => plan(format!("glClearDepth({})", c[0]), 0, move |gl, _| gl.clear_depth(c[0] as f64)),
        2 => {
            let s = rng.next() as i32;
            plan(format!("glClearStencil({s})"), 0, move |gl, _| gl.clear_stencil(s))
        }
        _ => {
            let mask = if rng.chance(85) {
                let bits = [
                    gl::COLOR_BUFFER_BIT,
                    gl::DEPTH_BUFFER_BIT,
                    gl::STENCIL_BUFFER_BIT,
                    gl::ACCUM_BUFFER_BIT,
                ];
                bits.iter().filter(|_| rng.chance(50)).fold(0, |a, b| a | b)
            } else {
                rng.next() as u32
            };
            plan(format!("glClear({mask:#x})"), V, move |gl, _| gl.clear(mask))
        }
    }
}

fn gen_masks(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let b: [u8; 4] = std::array::from_fn(|_| rng.below(2) as u8);
    match rng.below(3) {
        0 => plan(format!("glColorMask{b:?}"), 0, move |gl, _| gl.color_mask(b[0], b[1], b[2], b[3])),
        1 => plan(format!("glDepthMask({})", b[0]), 0, move |gl, _| gl.depth_mask(b[0])),
        _ => {
            let m = rng.next() as u32;
            plan(format!("glStencilMask({m:#x})"), 0, move |gl, _| gl.stencil_mask(m))
        }
    }
}

fn gen_fragment_ops(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let f = rng.float();
    match rng.below(8) {
        0 => {
            let func = rng.enumerant(FUNCS);
            plan(format!("glDepthFunc({func:#x})"), E, move |gl, _| gl.depth_func(func))
        }
        1 => {
            let func = rng.enumerant(FUNCS);
            plan(format!("glAlphaFunc({func:#x}, {f})"), E, move |gl, _| gl.alpha_func(func, f))
        }
        2 => {
            let (s, d) = (rng.enumerant(FACTORS), rng.enumerant(FACTORS));
            plan(format!("glBlendFunc({s:#x}, {d:#x})"), E, move |gl, _| gl.blend_func(s, d))
        }
        3 => {
            let m = rng.enumerant(&[
                gl::FUNC_ADD,
                gl::FUNC_SUBTRACT,
                gl::FUNC_REVERSE_SUBTRACT,
                gl::MIN,
                gl::MAX,
            ]);
            plan(format!("glBlendEquation({m:#x})"), E, move |gl, _| gl.blend_equation(m))
        }
        4 => {
            let func = rng.enumerant(FUNCS);
            let (r, m) = (rng.next() as i32, rng.next() as u32);
            plan(format!("glStencilFunc({func:#x}, {r}, {m:#x})"), E, move |gl, _| {
                gl.stencil_func(func, r, m)
            })
        }
        5 => {
            let ops = [rng.enumerant(STENCIL_OPS), rng.enumerant(STENCIL_OPS), rng.enumerant(STENCIL_OPS)];
            plan(format!("glStencilOp{ops:?}"), E, move |gl, _| gl.stencil_op(ops[0], ops[1], ops[2]))
        }
        6 => {
            let op = rng.enumerant(&[gl::CLEAR, gl::AND, gl::COPY, gl::XOR, gl::INVERT, gl::SET, gl::NAND]);
            plan(format!("glLogicOp({op:#x})"), E, move |gl, _| gl.logic_op(op))
        }
        _ => {
            let c = [rng.float(), rng.float(), rng.float(), rng.float()];
            plan(format!("glBlendColor{c:?}"), 0, move |gl, _| gl.blend_color(c[0], c[1], c[2], c[3]))
        }
    }
}

fn gen_raster_state(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let f = rng.float() * if rng.chance(20) { 1e4 } else { 8.0 };
    match rng.below(9) {
        0 => {
            let m = rng.enumerant(&[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK]);
            plan(format!("glCullFace({m:#x})"), E, move |gl, _| gl.cull_face(m))
        }
        1 => {
            let m = rng.enumerant(&[gl::CW, gl::CCW]);
            plan(format!("glFrontFace({m:#x})"), E, move |gl, _| gl.front_face(m))
        }
        2 => {
            let face = rng.enumerant(&[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK]);
            let m = rng.enumerant(&[gl::POINT, gl::LINE, gl::FILL]);
            plan(format!("glPolygonMode({face:#x}, {m:#x})"), E, move |gl, _| gl.polygon_mode(face, m))
        }
        3 => {
            let m = rng.enumerant(&[gl::FLAT, gl::SMOOTH]);
            plan(format!("glShadeModel({m:#x})"), E, move |gl, _| gl.shade_model(m))
        }
        4 => plan(format!("glLineWidth({f})"), V, move |gl, _| gl.line_width(f)),
        5 => plan(format!("glPointSize({f})"), V, move |gl, _| gl.point_size(f)),
        6 => {
            let (factor, pattern) = (rng.range(-2, 300) as i32, rng.next() as u16);
            plan(format!("glLineStipple({factor}, {pattern:#x})"), 0, move |gl, _| {
                gl.line_stipple(factor, pattern)
            })
        }
        7 => {
            let u = rng.float();
            plan(format!("glPolygonOffset({f}, {u})"), 0, move |gl, _| gl.polygon_offset(f, u))
        }
        _ => {
            let pname = rng.enumerant(&[
                gl::POINT_SIZE_MIN,
                gl::POINT_SIZE_MAX,
                gl::POINT_FADE_THRESHOLD_SIZE,
                gl::POINT_DISTANCE_ATTENUATION,
                gl::POINT_SPRITE_COORD_ORIGIN,
            ]);
            let v = [f, rng.float(), rng.float()];
            plan(format!("glPointParameterfv({pname:#x}, {v:?})"), E | V, move |gl, _| {
                gl.point_parameterfv(pname, &v)
            })
        }
    }
}

fn gen_light(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let light = gl::LIGHT0 + rng.range(0, 9) as GLenum;
    let pname = rng.enumerant(&[
        gl::AMBIENT,
        gl::DIFFUSE,
        gl::SPECULAR,
        gl::POSITION,
        gl::SPOT_DIRECTION,
        gl::SPOT_EXPONENT,
        gl::SPOT_CUTOFF,
        gl::CONSTANT_ATTENUATION,
        gl::LINEAR_ATTENUATION,
        gl::QUADRATIC_ATTENUATION,
    ]);
    let v = [rng.float() * 100.0, rng.float(), rng.float(), rng.float()];
    if rng.chance(30) {
        plan(format!("glLightf({light:#x}, {pname:#x}, {})", v[0]), E | V, move |gl, _| {
            gl.lightf(light, pname, v[0])
        })
    } else {
        plan(format!("glLightfv({light:#x}, {pname:#x}, {v:?})"), E | V, move |gl, _| {
            gl.lightfv(light, pname, &v)
        })
    }
}

fn gen_material(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let face = rng.enumerant(&[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK]);
    let pname = rng.enumerant(&[
        gl::AMBIENT,
        gl::DIFFUSE,
        gl::SPECULAR,
        gl::EMISSION,
        gl::SHININESS,
        gl::AMBIENT_AND_DIFFUSE,
        gl::COLOR_INDEXES,
    ]);
    let v = [rng.float() * 200.0, rng.float(), rng.float(), rng.float()];
    plan_in_begin(format!("glMaterialfv({face:#x}, {pname:#x}, {v:?})"), E | V, move |gl, _| {
        gl.materialfv(face, pname, &v)
    })
}

fn gen_light_model(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let pname = rng.enumerant(&[
        gl::LIGHT_MODEL_AMBIENT,
        gl::LIGHT_MODEL_LOCAL_VIEWER,
        gl::LIGHT_MODEL_TWO_SIDE,
        gl::LIGHT_MODEL_COLOR_CONTROL,
    ]);
    let v = [rng.float(), rng.float(), rng.float(), rng.float()];
    if rng.chance(50) {
        let face = rng.enumerant(&[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK]);
        let mode =
            rng.enumerant(&[gl::EMISSION, gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::AMBIENT_AND_DIFFUSE]);
        return plan(format!("glColorMaterial({face:#x}, {mode:#x})"), E, move |gl, _| {
            gl.color_material(face, mode)
        });
    }
    plan(format!("glLightModelfv({pname:#x}, {v:?})"), E | V, move |gl, _| gl.light_modelfv(pname, &v))
}

fn gen_fog(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let pname = rng.enumerant(&[
        gl::FOG_MODE,
        gl::FOG_DENSITY,
        gl::FOG_START,
        gl::FOG_END,
        gl::FOG_COLOR,
        gl::FOG_INDEX,
        gl::FOG_COORD_SRC,
    ]);
    if matches!(pname, gl::FOG_MODE | gl::FOG_COORD_SRC) && rng.chance(80) {
        let p = rng.enumerant(&[gl::LINEAR, gl::EXP, gl::EXP2, gl::FOG_COORD, gl::FRAGMENT_DEPTH]);
        return plan(format!("glFogi({pname:#x}, {p:#x})"), E, move |gl, _| gl.fogi(pname, p as i32));
    }
    let v = [rng.float() * 10.0, rng.float(), rng.float(), rng.float()];
    plan(format!("glFogfv({pname:#x}, {v:?})"), E | V, move |gl, _| gl.fogfv(pname, &v))
}

fn gen_clip_plane(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let plane = gl::CLIP_PLANE0 + rng.range(0, 7) as GLenum;
    let eq: [f64; 4] = std::array::from_fn(|_| rng.float() as f64);
    if rng.chance(70) {
        plan(format!("glClipPlane({plane:#x}, {eq:?})"), E, move |gl, _| gl.clip_plane(plane, &eq))
    } else {
        plan(format!("glGetClipPlane({plane:#x})"), E, move |gl, _| {
            let mut out = [0.0; 4];
            gl.get_clip_plane(plane, &mut out)
        })
    }
}

fn gen_attrib_stack(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let mask = if rng.chance(50) { gl::ALL_ATTRIB_BITS } else { rng.next() as u32 };
    match rng.below(4) {
        0 => plan(format!("glPushAttrib({mask:#x})"), SO, move |gl, _| gl.push_attrib(mask)),
        1 => plan("glPopAttrib".into(), SU, |gl, _| gl.pop_attrib()),
        2 => plan(format!("glPushClientAttrib({mask:#x})"), SO, move |gl, _| gl.push_client_attrib(mask)),
        _ => plan("glPopClientAttrib".into(), SU, |gl, _| gl.pop_client_attrib()),
    }
}

fn gen_pixel_store(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let pname = rng.enumerant(&[
        gl::PACK_ALIGNMENT,
        gl::UNPACK_ALIGNMENT,
        gl::PACK_ROW_LENGTH,
        gl::UNPACK_ROW_LENGTH,
        gl::PACK_SKIP_ROWS,
        gl::UNPACK_SKIP_ROWS,
        gl::PACK_SKIP_PIXELS,
        gl::UNPACK_SKIP_PIXELS,
        gl::PACK_SWAP_BYTES,
        gl::UNPACK_LSB_FIRST,
    ]);
    let v = match rng.below(10) {
        0 => -rng.range(1, 3) as i32,
        1 => i32::MAX - rng.below(3) as i32,
        2 => rng.range(1 << 16, 1 << 24) as i32,
        3..=5 => rng.pick(&[1, 2, 4, 8]),
        6..=7 => 0,
        _ => rng.range(0, 40) as i32,
    };
    plan(format!("glPixelStorei({pname:#x}, {v})"), E | V, move |gl, _| gl.pixel_storei(pname, v))
}

fn gen_pixel_transfer(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let f = rng.float() * 4.0;
    match rng.below(3) {
        0 => {
            let g = rng.float() * 4.0;
            plan(format!("glPixelZoom({f}, {g})"), 0, move |gl, _| gl.pixel_zoom(f, g))
        }
        1 => {
            let pname = rng.enumerant(&[
                gl::RED_SCALE,
                gl::GREEN_BIAS,
                gl::ALPHA_SCALE,
                gl::DEPTH_SCALE,
                gl::DEPTH_BIAS,
                gl::INDEX_SHIFT,
                gl::INDEX_OFFSET,
                gl::MAP_COLOR,
                gl::MAP_STENCIL,
            ]);
            plan(format!("glPixelTransferf({pname:#x}, {f})"), E, move |gl, _| gl.pixel_transferf(pname, f))
        }
        _ => {
            let map = rng.enumerant(&[
                gl::PIXEL_MAP_I_TO_I,
                gl::PIXEL_MAP_S_TO_S,
                gl::PIXEL_MAP_I_TO_R,
                gl::PIXEL_MAP_R_TO_R,
                gl::PIXEL_MAP_A_TO_A,
            ]);
            let n = rng.pick(&[-1, 0, 1, 2, 3, 8, 256, 1 << 20]);
            let values: Vec<f32> = (0..n.clamp(0, 256)).map(|_| rng.float() * 8.0).collect();
            plan(format!("glPixelMapfv({map:#x}, {n})"), E | V | O, move |gl, _| {
                gl.pixel_mapfv(map, n, &values)
            })
        }
    }
}

fn gen_raster_pos(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let v = [rng.float(), rng.float(), rng.float(), rng.float()];
    if rng.chance(70) {
        plan(format!("glRasterPos4f{v:?}"), 0, move |gl, _| gl.raster_pos4f(v[0], v[1], v[2], v[3]))
    } else {
        let v = v.map(|c| c * 40.0);
        plan(format!("glWindowPos3f{:?}", &v[..3]), 0, move |gl, _| gl.window_pos3f(v[0], v[1], v[2]))
    }
}

fn gen_read_pixels(rng: &mut Rng, env: &mut Env, gl: &mut Gl) -> Planned {
    let (x, y) = (rng.coord(), rng.coord());
    let (w, h) = if rng.chance(90) {
        (rng.range(0, 40) as i32, rng.range(0, 30) as i32)
    } else {
        (rng.size(40), rng.size(30))
    };
    let (format, ty) = (rng.enumerant(FORMATS), rng.enumerant(TYPES));
    if !gl.in_begin_end() && gl.get_integer(gl::PIXEL_PACK_BUFFER_BINDING) != 0 && rng.chance(50) {
        let offset = rng.pick(&[0, 4, 7, 1 << 12, usize::MAX - 3]);
        return plan(
            format!("glReadPixels({x}, {y}, {w}, {h}, {format:#x}, {ty:#x}) to the pack buffer at {offset}"),
            E | V | O,
            move |gl, _| gl.read_pixels_to_pack_buffer(x, y, w, h, format, ty, offset),
        );
    }
    let len = if gl.in_begin_end() { 64 } else { rect_bytes(gl, true, w, h) };
    let _ = env;
    plan(
        format!("glReadPixels({x}, {y}, {w}, {h}, {format:#x}, {ty:#x}) into {len} bytes"),
        E | V | O,
        move |gl, _| {
            let mut out = vec![0u8; len];
            gl.read_pixels(x, y, w, h, format, ty, &mut out)
        },
    )
}

fn gen_draw_pixels(rng: &mut Rng, _: &mut Env, gl: &mut Gl) -> Planned {
    let (w, h) = if rng.chance(90) {
        (rng.range(0, 40) as i32, rng.range(0, 30) as i32)
    } else {
        (rng.size(40), rng.size(30))
    };
    match rng.below(3) {
        0 => {
            let (x, y) = (rng.coord(), rng.coord());
            let ty = rng.enumerant(&[gl::COLOR, gl::DEPTH, gl::STENCIL]);
            plan(format!("glCopyPixels({x}, {y}, {w}, {h}, {ty:#x})"), E | V | O, move |gl, _| {
                gl.copy_pixels(x, y, w, h, ty)
            })
        }
        1 => {
            let len = if gl.in_begin_end() { 64 } else { rect_bytes(gl, false, w, h) };
            let m = [rng.float() * 40.0, rng.float() * 40.0];
            plan(format!("glBitmap({w}, {h}, .., {m:?}) from {len} bytes"), V | O, move |gl, _| {
                let bits: Vec<u8> = (0..len).map(|i| (i * 37) as u8).collect();
                gl.bitmap(w, h, 0.5, 0.5, m[0], m[1], &bits)
            })
        }
        _ => {
            let (format, ty) = (rng.enumerant(FORMATS), rng.enumerant(TYPES));
            let len = if gl.in_begin_end() { 64 } else { rect_bytes(gl, false, w, h) };
            let fill = rng.next() as u8;
            plan(
                format!("glDrawPixels({w}, {h}, {format:#x}, {ty:#x}) from {len} bytes"),
                E | V | O,
                move |gl, _| {
                    let pixels: Vec<u8> = (0..len).map(|i| fill.wrapping_add(i as u8)).collect();
                    gl.draw_pixels(w, h, format, ty, &pixels)
                },
            )
        }
    }
}

fn buffer_name(rng: &mut Rng, env: &Env) -> GLuint {
    match rng.below(8) {
        0 => 0,
        1 => rng.range(1, 1000) as GLuint,
        _ if !env.buffers.is_empty() => env.buffers[rng.below(env.buffers.len() as u64) as usize],
        _ => 0,
    }
}

fn gen_buffer(rng: &mut Rng, env: &mut Env, _: &mut Gl) -> Planned {
    let target = rng.enumerant(BUFFER_TARGETS);
    match rng.below(10) {
        0 => {
            let n = rng.pick(&[-1, 0, 1, 2, 3]);
            plan(format!("glGenBuffers({n})"), V, move |gl, env| {
                let mut names = vec![0; n.max(0) as usize];
                gl.gen_buffers(n, &mut names);
                env.buffers.extend(names.iter().filter(|&&b| b != 0));
            })
        }
        1 => {
            let name = buffer_name(rng, env);
            plan(format!("glDeleteBuffers([{name}])"), V, move |gl, env| {
                gl.delete_buffers(1, &[name]);
                env.buffers.retain(|&b| b != name);
            })
        }
        2..=3 => {
            let name = buffer_name(rng, env);
            plan(format!("glBindBuffer({target:#x}, {name})"), E, move |gl, _| gl.bind_buffer(target, name))
        }
        4..=5 => {
            let size: isize = match rng.below(12) {
                0 => -1,
                1 => isize::MAX,
                2 => isize::MAX / 2,
                3 => 0,
                _ => rng.range(1, 4096) as isize,
            };
            let usage = rng.enumerant(&[gl::STATIC_DRAW, gl::DYNAMIC_DRAW, gl::STREAM_READ, gl::STATIC_COPY]);
            let with_data = rng.chance(60) && (0..=4096).contains(&size);
            let seed = rng.next();
            plan(
                format!("glBufferData({target:#x}, {size}, data: {with_data}, {usage:#x})"),
                E | V | O | M,
                move |gl, _| {
                    if with_data {
                        let mut r = Rng::new(seed);
                        let bytes: Vec<u8> = (0..size).map(|_| r.next() as u8).collect();
                        gl.buffer_data(target, size, Some(&bytes), usage)
                    } else {
                        gl.buffer_data(target, size, None, usage)
                    }
                },
            )
        }
        6 => {
            let offset = rng.pick(&[-1, 0, 4, 100, 4000, isize::MAX]);
            let size = rng.pick(&[-1, 0, 4, 16, 200]);
            plan(format!("glBufferSubData({target:#x}, {offset}, {size})"), E | V | O, move |gl, _| {
                let data = vec![0x5a; size.max(0) as usize];
                gl.buffer_sub_data(target, offset, size, &data)
            })
        }
        7 => {
            let offset = rng.pick(&[-1, 0, 4, 100, 4000, isize::MAX]);
            let size = rng.pick(&[-1, 0, 4, 16, 200]);
            plan(format!("glGetBufferSubData({target:#x}, {offset}, {size})"), E | V | O, move |gl, _| {
                let mut data = vec![0; size.max(0) as usize];
                gl.get_buffer_sub_data(target, offset, size, &mut data)
            })
        }
        8 => {
            let access = rng.enumerant(&[gl::READ_ONLY, gl::WRITE_ONLY, gl::READ_WRITE]);
            plan(format!("glMapBuffer({target:#x}, {access:#x}) and a write"), E | O | M, move |gl, _| {
                let p = gl.map_buffer(target, access);
                if p.is_null() || access == gl::READ_ONLY {
                    return;
                }
                let mut size = [0];
                gl.get_buffer_parameteriv(target, gl::BUFFER_SIZE, &mut size);
                let n = (size[0].max(0) as usize).min(64);
                // SAFETY: a mapping of a store of `size` bytes, written at once.
                unsafe { std::ptr::write_bytes(p.cast::<u8>(), 0x3c, n) };
            })
        }
        _ => plan(format!("glUnmapBuffer({target:#x})"), E | O, move |gl, _| {
            gl.unmap_buffer(target);
        }),
    }
}

fn gen_vao(rng: &mut Rng, env: &mut Env, _: &mut Gl) -> Planned {
    let name = match rng.below(4) {
        0 => 0,
        1 => rng.range(1, 500) as GLuint,
        _ => env.vaos.last().copied().unwrap_or(0),
    };
    match rng.below(4) {
        0 => plan("glGenVertexArrays(1)".into(), V, |gl, env| {
            let mut n = [0];
            gl.gen_vertex_arrays(1, &mut n);
            env.vaos.extend(n.iter().filter(|&&v| v != 0));
        }),
        1 => plan(format!("glDeleteVertexArrays([{name}])"), V, move |gl, env| {
            gl.delete_vertex_arrays(1, &[name]);
            env.vaos.retain(|&v| v != name);
        }),
        _ => plan(format!("glBindVertexArray({name})"), O, move |gl, _| gl.bind_vertex_array(name)),
    }
}

fn gen_pointer(rng: &mut Rng, env: &mut Env, gl: &mut Gl) -> Planned {
    let pointer = array_pointer(rng, env, gl);
    let stride = stride(rng);
    let ty = rng.enumerant(ARRAY_TYPES);
    let size = rng.range(0, 5) as i32;
    let (e, what) = (E | V | O, format!("{size}, {ty:#x}, {stride}, {pointer:#x}"));
    match rng.below(10) {
        0 => plan(format!("glVertexPointer({what})"), e, move |gl, _| {
            gl.vertex_pointer(size, ty, stride, pointer)
        }),
        1 => plan(format!("glNormalPointer({what})"), e, move |gl, _| gl.normal_pointer(ty, stride, pointer)),
        2 => plan(format!("glColorPointer({what})"), e, move |gl, _| {
            gl.color_pointer(size, ty, stride, pointer)
        }),
        3 => plan(format!("glSecondaryColorPointer({what})"), e, move |gl, _| {
            gl.secondary_color_pointer(size, ty, stride, pointer)
        }),
        4 => plan(format!("glIndexPointer({what})"), e, move |gl, _| gl.index_pointer(ty, stride, pointer)),
        5 => plan(format!("glFogCoordPointer({what})"), e, move |gl, _| {
            gl.fog_coord_pointer(ty, stride, pointer)
        }),
        6 => plan(format!("glTexCoordPointer({what})"), e, move |gl, _| {
            gl.tex_coord_pointer(size, ty, stride, pointer)
        }),
        7 => {
            plan(format!("glEdgeFlagPointer({what})"), e, move |gl, _| gl.edge_flag_pointer(stride, pointer))
        }
        8 => {
            let index = rng.range(0, 18) as GLuint;
            let norm = rng.below(2) as u8;
            plan(format!("glVertexAttribPointer({index}, {what}, norm {norm})"), e, move |gl, _| {
                gl.vertex_attrib_pointer(index, size, ty, norm, stride, pointer)
            })
        }
        _ => {
            let format = rng.enumerant(&[
                gl::V2F,
                gl::V3F,
                gl::C4UB_V2F,
                gl::C3F_V3F,
                gl::N3F_V3F,
                gl::T2F_V3F,
                gl::T4F_C4F_N3F_V4F,
            ]);
            plan(format!("glInterleavedArrays({format:#x}, {stride}, {pointer:#x})"), e, move |gl, _| {
                gl.interleaved_arrays(format, stride, pointer)
            })
        }
    }
}

/// The vertex-index range a draw may use now: small if client arrays may be read.
fn index_limit(gl: &mut Gl) -> Option<u32> {
    if gl.in_begin_end() || client_arrays_in_use(gl) { Some(CLIENT_SAFE) } else { None }
}

fn gen_draw_arrays(rng: &mut Rng, _: &mut Env, gl: &mut Gl) -> Planned {
    let mode = rng.enumerant(MODES);
    let limit = index_limit(gl);
    let (first, count) = match limit {
        Some(l) => {
            let first = rng.range(-1, l as i64 / 2) as i32;
            (first, rng.range(-1, l as i64 / 2) as i32)
        }
        None => (rng.pick(&[-1, 0, 3, 1000, i32::MAX]), rng.pick(&[-1, 0, 1, 3, 4, 17, 100, 5000])),
    };
    if rng.chance(20) {
        let (f2, c2) = (first / 2, count / 2);
        return plan(
            format!("glMultiDrawArrays({mode:#x}, [{first}, {f2}], [{count}, {c2}])"),
            E | V | O,
            move |gl, _| {
                // SAFETY: client arrays point into the arena, indices below CLIENT_SAFE.
                unsafe { gl.multi_draw_arrays(mode, &[first, f2], &[count, c2]) }
            },
        );
    }
    plan(format!("glDrawArrays({mode:#x}, {first}, {count})"), E | V | O, move |gl, _| {
        // SAFETY: as above.
        unsafe { gl.draw_arrays(mode, first, count) }
    })
}

fn gen_draw_elements(rng: &mut Rng, _: &mut Env, gl: &mut Gl) -> Planned {
    let mode = rng.enumerant(MODES);
    let ty = rng.enumerant(&[gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::UNSIGNED_INT]);
    let limit = index_limit(gl);
    let element_buffer = !gl.in_begin_end() && gl.get_integer(gl::ELEMENT_ARRAY_BUFFER_BINDING) != 0;
    let count = if rng.chance(5) { rng.pick(&[-1, i32::MIN]) } else { rng.range(0, 60) as i32 };
    let ranged = rng.chance(25);
    let (start, end) = (rng.range(0, 50) as u32, rng.range(0, 50) as u32);
    if element_buffer {
        // The indices are bytes of the buffer: what they name is checked by minigl,
        // so this is only safe when no client array can be read.
        let offset = rng.pick(&[0, 1, 2, 4, 64, 4096, usize::MAX - 1]);
        let desc =
            format!("glDrawElements({mode:#x}, {count}, {ty:#x}, buffer offset {offset}), ranged {ranged}");
        if limit.is_some() {
            // Client arrays in use: the buffer's bytes could name any vertex. Draw
            // nothing instead (count 0 still validates mode and type).
            return plan(desc + " with count 0", E | V | O, move |gl, _| unsafe {
                gl.draw_elements(mode, 0, ty, offset)
            });
        }
        return plan(desc, E | V | O, move |gl, _| unsafe {
            if ranged {
                gl.draw_range_elements(mode, start, end, count, ty, offset)
            } else {
                gl.draw_elements(mode, count, ty, offset)
            }
        });
    }
    let max = limit.map_or(u32::MAX as u64, |l| l as u64 - 1);
    let values: Vec<u32> = (0..count.max(0))
        .map(|_| if rng.chance(90) { rng.below(40.min(max + 1)) as u32 } else { rng.below(max + 1) as u32 })
        .collect();
    let desc = format!("glDrawElements({mode:#x}, {count}, {ty:#x}, client {values:?}), ranged {ranged}");
    plan(desc, E | V | O, move |gl, _| {
        let bytes: Vec<u8> = match ty {
            gl::UNSIGNED_BYTE => values.iter().map(|&v| v as u8).collect(),
            gl::UNSIGNED_SHORT => values.iter().flat_map(|&v| (v as u16).to_ne_bytes()).collect(),
            _ => values.iter().flat_map(|&v| v.to_ne_bytes()).collect(),
        };
        // A junk type reads nothing; keep a valid address all the same.
        let mut storage = bytes;
        storage.resize(storage.len().max(4 * values.len()).max(4), 0);
        let at = storage.as_ptr() as usize;
        // SAFETY: `storage` holds `count` indices of `ty`; client arrays as above.
        unsafe {
            if ranged {
                gl.draw_range_elements(mode, start, end, count, ty, at)
            } else {
                gl.draw_elements(mode, count, ty, at)
            }
        }
    })
}

fn gen_array_element(rng: &mut Rng, _: &mut Env, gl: &mut Gl) -> Planned {
    let i = match index_limit(gl) {
        Some(l) => rng.range(-1, l as i64 - 1) as i32,
        None => rng.pick(&[-1, 0, 5, 100_000, i32::MAX]),
    };
    // SAFETY: as for draws.
    plan_in_begin(format!("glArrayElement({i})"), V | O, move |gl, _| unsafe { gl.array_element(i) })
}

fn gen_begin(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let mode = rng.enumerant(MODES);
    plan(format!("glBegin({mode:#x})"), E | O, move |gl, _| gl.begin(mode))
}

fn gen_end(_: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    plan_in_begin("glEnd".into(), O, |gl, _| gl.end())
}

fn gen_attribute(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let v = [rng.float(), rng.float(), rng.float(), if rng.chance(80) { 1.0 } else { rng.float() }];
    match rng.below(10) {
        0..=3 => {
            plan_in_begin(format!("glVertex4f{v:?}"), 0, move |gl, _| gl.vertex4f(v[0], v[1], v[2], v[3]))
        }
        4 => plan_in_begin(format!("glColor4f{v:?}"), 0, move |gl, _| gl.color4f(v[0], v[1], v[2], v[3])),
        5 => plan_in_begin(format!("glNormal3f{v:?}"), 0, move |gl, _| gl.normal3f(v[0], v[1], v[2])),
        6 => {
            let target = gl::TEXTURE0 + rng.range(0, 9) as GLenum;
            plan_in_begin(format!("glMultiTexCoord4f({target:#x}, {v:?})"), E, move |gl, _| {
                gl.multi_tex_coord4f(target, v[0], v[1], v[2], v[3])
            })
        }
        7 => {
            let index = rng.range(0, 18) as GLuint;
            plan_in_begin(format!("glVertexAttrib4f({index}, {v:?})"), V, move |gl, _| {
                gl.vertex_attrib4f(index, v[0], v[1], v[2], v[3])
            })
        }
        8 => {
            let flag = rng.below(2) as u8;
            plan_in_begin(format!("glEdgeFlag({flag}), glFogCoordf({})", v[0]), 0, move |gl, _| {
                gl.edge_flag(flag);
                gl.fog_coordf(v[0]);
            })
        }
        _ => plan_in_begin(format!("glSecondaryColor3f{v:?}"), 0, move |gl, _| {
            gl.secondary_color3f(v[0], v[1], v[2])
        }),
    }
}

/// A whole immediate-mode primitive in one step.
fn gen_immediate_draw(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let mode = rng.enumerant(MODES);
    let n = rng.range(0, 12) as usize;
    let verts: Vec<[f32; 4]> = (0..n)
        .map(|_| [rng.float(), rng.float(), rng.float(), if rng.chance(90) { 1.0 } else { rng.float() }])
        .collect();
    let colors: Vec<[f32; 4]> =
        (0..n).map(|_| [rng.float(), rng.float(), rng.float(), rng.float()]).collect();
    let rect = rng.chance(15);
    if rect {
        let r = [rng.float(), rng.float(), rng.float(), rng.float()];
        return plan(format!("glRectf{r:?}"), 0, move |gl, _| gl.rectf(r[0], r[1], r[2], r[3]));
    }
    plan(format!("glBegin({mode:#x}) {verts:?} glEnd"), E, move |gl, _| {
        gl.begin(mode);
        for (v, c) in verts.iter().zip(&colors) {
            gl.color4f(c[0], c[1], c[2], c[3]);
            gl.normal3f(c[2], c[1], c[0]);
            gl.vertex4f(v[0], v[1], v[2], v[3]);
        }
        gl.end();
    })
}

fn gen_query(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let pname = rng.enumerant(QUERIES);
    plan(format!("glGetFloatv({pname:#x})"), E, move |gl, _| {
        let mut out = [0.0f32; 16];
        if gl.query("glGetFloatv", pname).is_some_and(|v| v.len() <= 16) {
            gl.get_floatv(pname, &mut out)
        }
    })
}

fn gen_misc(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    match rng.below(9) {
        0 => plan("glFlush".into(), 0, |gl, _| gl.flush()),
        1 => plan("glFinish".into(), 0, |gl, _| gl.finish()),
        2 => plan("swap buffers".into(), 0, |gl, _| gl.swap_buffers()),
        3 => {
            let (t, m) = (
                rng.enumerant(&[gl::PERSPECTIVE_CORRECTION_HINT, gl::FOG_HINT, gl::LINE_SMOOTH_HINT]),
                rng.enumerant(&[gl::FASTEST, gl::NICEST, gl::DONT_CARE]),
            );
            plan(format!("glHint({t:#x}, {m:#x})"), E, move |gl, _| gl.hint(t, m))
        }
        4 => {
            let op = rng.enumerant(&[gl::ACCUM, gl::LOAD, gl::RETURN, gl::MULT, gl::ADD]);
            let v = rng.float();
            plan(format!("glAccum({op:#x}, {v})"), E | O, move |gl, _| gl.accum(op, v))
        }
        5 => {
            let b = rng.enumerant(&[
                gl::FRONT,
                gl::BACK,
                gl::FRONT_LEFT,
                gl::BACK_LEFT,
                gl::NONE,
                gl::AUX0,
                gl::FRONT_AND_BACK,
                gl::LEFT,
                gl::RIGHT,
            ]);
            if rng.chance(50) {
                plan(format!("glDrawBuffer({b:#x})"), E | O, move |gl, _| gl.draw_buffer(b))
            } else {
                plan(format!("glReadBuffer({b:#x})"), E | O, move |gl, _| gl.read_buffer(b))
            }
        }
        6 => {
            let len = rng.pick(&[0, 64, 128, 200]);
            let fill = rng.next() as u8;
            plan(format!("glPolygonStipple({len} bytes)"), V | O, move |gl, _| {
                gl.polygon_stipple(&vec![fill; len])
            })
        }
        7 => plan("glGetError inside (or outside) Begin/End".into(), 0, |gl, _| {
            gl.get_error();
        }),
        _ => {
            let (face, func) =
                (rng.enumerant(&[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK]), rng.enumerant(FUNCS));
            plan(format!("glStencilFuncSeparate({face:#x}, {func:#x})"), E, move |gl, _| {
                gl.stencil_func_separate(face, func, 1, 0xff)
            })
        }
    }
}

const MAP_TARGETS: &[GLenum] = &[
    gl::MAP1_VERTEX_3,
    gl::MAP1_VERTEX_4,
    gl::MAP1_COLOR_4,
    gl::MAP1_NORMAL,
    gl::MAP1_TEXTURE_COORD_2,
    gl::MAP2_VERTEX_3,
    gl::MAP2_VERTEX_4,
    gl::MAP2_COLOR_4,
    gl::MAP2_NORMAL,
    gl::MAP2_TEXTURE_COORD_4,
];

/// Evaluators (GL 2.1 §5.1): maps of random orders and strides, their enables, grids of
/// a few segments, meshes over small ranges, and evaluations inside Begin/End.
fn gen_evaluator(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let target = rng.enumerant(MAP_TARGETS);
    match rng.below(7) {
        0 => {
            let (order, stride) = (rng.range(-1, 6) as i32, rng.range(-1, 6) as i32);
            let (u1, u2) = (rng.float(), rng.float());
            let points: Vec<f32> = (0..64).map(|_| rng.float()).collect();
            // GL_INVALID_OPERATION while the active texture unit is not 0 (§5.1).
            plan(format!("glMap1f({target:#x}, {u1}, {u2}, {stride}, {order})"), E | V | O, move |gl, _| {
                gl.map1f(target, u1, u2, stride, order, &points)
            })
        }
        1 => {
            let o: [i32; 4] = std::array::from_fn(|_| rng.range(-1, 5) as i32);
            let (u1, u2, v1, v2) = (rng.float(), rng.float(), rng.float(), rng.float());
            let points: Vec<f64> = (0..256).map(|_| rng.float() as f64).collect();
            plan(format!("glMap2d({target:#x}, strides/orders {o:?})"), E | V | O, move |gl, _| {
                gl.map2d(target, u1 as f64, u2 as f64, o[0], o[1], v1 as f64, v2 as f64, o[2], o[3], &points)
            })
        }
        2 => {
            let cap = rng.pick(&[target, gl::AUTO_NORMAL]);
            let on = rng.chance(70);
            plan(format!("glEnable/Disable({cap:#x}, {on})"), E, move |gl, _| {
                if on { gl.enable(cap) } else { gl.disable(cap) }
            })
        }
        3 => {
            let (un, vn) = (rng.range(-1, 6) as i32, rng.range(-1, 6) as i32);
            let (a, b) = (rng.float(), rng.float());
            plan(format!("glMapGrid1/2({un}, {vn})"), V, move |gl, _| {
                gl.map_grid1f(un, a, b);
                gl.map_grid2f(un, a, b, vn, b, a);
            })
        }
        4 => {
            let mode = rng.enumerant(&[gl::POINT, gl::LINE, gl::FILL]);
            let r: [i32; 4] = std::array::from_fn(|_| rng.range(-3, 8) as i32);
            plan(format!("glEvalMesh1/2({mode:#x}, {r:?})"), E, move |gl, _| {
                gl.eval_mesh1(mode, r[0], r[1]);
                gl.eval_mesh2(mode, r[0], r[1], r[2], r[3]);
            })
        }
        5 => {
            let query = rng.enumerant(&[gl::COEFF, gl::ORDER, gl::DOMAIN]);
            plan(format!("glGetMap({target:#x}, {query:#x})"), E, move |gl, _| {
                gl.get_map(target, query);
            })
        }
        _ => {
            let (u, v, i) = (rng.float(), rng.float(), rng.range(-2, 8) as i32);
            plan_in_begin(format!("glEvalCoord/Point({u}, {v}, {i})"), 0, move |gl, _| {
                gl.eval_coord1f(u);
                gl.eval_coord2f(u, v);
                gl.eval_point1(i);
                gl.eval_point2(i, i);
            })
        }
    }
}

/// Render modes (GL 2.1 §5.2–§5.3): selection and feedback buffers in the arena (the
/// last 16 KiB, which no client array reaches at the offsets `pointer` chooses), the
/// mode changes, the name stack, pass-through markers.
const TEXTURE_TARGETS: &[GLenum] =
    &[gl::TEXTURE_1D, gl::TEXTURE_2D, gl::TEXTURE_3D, gl::TEXTURE_CUBE_MAP, gl::PROXY_TEXTURE_2D, gl::FOG];
const IMAGE_TARGETS: &[GLenum] = &[
    gl::TEXTURE_2D,
    gl::PROXY_TEXTURE_2D,
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
    gl::TEXTURE_3D,
    gl::TEXTURE_1D,
];
const INTERNAL_FORMATS: &[GLint] = &[
    1,
    4,
    5,
    gl::RGBA as GLint,
    gl::RGB8 as GLint,
    gl::LUMINANCE_ALPHA as GLint,
    gl::ALPHA4 as GLint,
    gl::INTENSITY as GLint,
    gl::DEPTH_COMPONENT24 as GLint,
];
const TEXEL_FORMATS: &[(GLenum, GLenum)] = &[
    (gl::RGBA, gl::UNSIGNED_BYTE),
    (gl::RGB, gl::UNSIGNED_SHORT_5_6_5),
    (gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV),
    (gl::LUMINANCE, gl::FLOAT),
    (gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT),
    (gl::STENCIL_INDEX, gl::UNSIGNED_BYTE),
    (gl::RGBA, gl::BITMAP),
    (gl::RGBA, gl::UNSIGNED_SHORT_5_6_5),
    (gl::COLOR_INDEX, gl::UNSIGNED_BYTE),
];

/// Texture objects, images and parameters (GL 2.1 §3.8): images of random sizes (some
/// negative or beyond the limits) from client memory the arena holds, or none.
fn gen_texture(rng: &mut Rng, _: &mut Env, _: &mut Gl) -> Planned {
    let size = |rng: &mut Rng| rng.pick(&[-1, 0, 1, 2, 3, 5, 8, 20000]);
    match rng.below(9) {
        0 => {
            let (target, name) = (rng.pick(TEXTURE_TARGETS), rng.below(6) as GLuint);
            plan(format!("glBindTexture({target:#x}, {name})"), E | O, move |gl, _| {
                gl.bind_texture(target, name)
            })
        }
        1 => {
            let name = rng.below(6) as GLuint;
            plan(format!("glDeleteTextures({name})"), 0, move |gl, _| gl.delete_textures(1, &[name]))
        }
        2 | 3 => {
            let (target, level) = (rng.pick(IMAGE_TARGETS), rng.pick(&[-1, 0, 0, 1, 3, 20]));
            let internal = rng.pick(INTERNAL_FORMATS);
            let (w, h, d) = (size(rng), size(rng), size(rng));
            let border = rng.pick(&[0, 0, 1, 2]);
            let (format, type_) = rng.pick(TEXEL_FORMATS);
            let with_data = rng.chance(70);
            let desc = format!(
                "glTexImage({target:#x}, {level}, {internal:#x}, {w}x{h}x{d}, {border}, {format:#x}, {type_:#x}, data {with_data})"
            );
            plan(desc, E | V | O | M, move |gl, _| {
                // Enough bytes for any image the limits allow with these sizes (20000 wide
                // ones are rejected before reading).
                let data = vec![0x5Au8; 12 * 12 * 12 * 16];
                let data = with_data.then_some(&data[..]);
                if target == gl::TEXTURE_3D {
                    gl.tex_image_3d(target, level, internal, [w, h, d], border, format, type_, data)
                } else if target == gl::TEXTURE_1D {
                    gl.tex_image_1d(target, level, internal, w, border, format, type_, data)
                } else {
                    gl.tex_image_2d(target, level, internal, w, h, border, format, type_, data)
                }
            })
        }
        4 => {
            let (target, level) = (rng.pick(IMAGE_TARGETS), rng.pick(&[-1, 0, 1]));
            let (x, y, w, h) = (rng.range(-2, 4) as GLint, rng.range(-2, 4) as GLint, size(rng), size(rng));
            let (format, type_) = rng.pick(TEXEL_FORMATS);
            let desc =
                format!("glTexSubImage2D({target:#x}, {level}, {x}, {y}, {w}x{h}, {format:#x}, {type_:#x})");
            plan(desc, E | V | O, move |gl, _| {
                let data = vec![0xA5u8; 20 * 20 * 16];
                gl.tex_sub_image_2d(target, level, x, y, w, h, format, type_, &data)
            })
        }
        5 => {
            let (target, level) = (rng.pick(IMAGE_TARGETS), rng.pick(&[-1, 0, 1]));
            let internal = rng.pick(INTERNAL_FORMATS) as GLenum;
            let (x, y, w, h) =
                (rng.range(-40, 40) as GLint, rng.range(-40, 40) as GLint, size(rng), size(rng));
            let desc = format!("glCopyTexImage2D({target:#x}, {level}, {internal:#x}, {x}, {y}, {w}x{h})");
            plan(desc, E | V | O | M, move |gl, _| {
                gl.copy_tex_image_2d(target, level, internal, x, y, w, h, 0)
            })
        }
        6 => {
            let target = rng.pick(TEXTURE_TARGETS);
            let pname = rng.pick(&[
                gl::TEXTURE_MIN_FILTER,
                gl::TEXTURE_WRAP_R,
                gl::TEXTURE_BORDER_COLOR,
                gl::TEXTURE_BASE_LEVEL,
                gl::GENERATE_MIPMAP,
                gl::TEXTURE_COMPARE_FUNC,
                gl::FOG_MODE,
                gl::TEXTURE_MAG_FILTER,
                gl::TEXTURE_WRAP_S,
                gl::TEXTURE_MIN_LOD,
                gl::TEXTURE_MAX_LOD,
                gl::TEXTURE_MAX_LEVEL,
                gl::TEXTURE_LOD_BIAS,
                gl::TEXTURE_COMPARE_MODE,
                gl::DEPTH_TEXTURE_MODE,
            ]);
            let value = rng.pick(&[
                -1,
                0,
                1,
                1000,
                -1000,
                i32::MAX,
                gl::LINEAR as GLint,
                gl::NEAREST_MIPMAP_NEAREST as GLint,
                gl::LINEAR_MIPMAP_LINEAR as GLint,
                gl::CLAMP_TO_BORDER as GLint,
                gl::MIRRORED_REPEAT as GLint,
                gl::LEQUAL as GLint,
                gl::COMPARE_R_TO_TEXTURE as GLint,
                gl::INTENSITY as GLint,
            ]);
            let desc = format!("glTexParameteriv({target:#x}, {pname:#x}, {value})");
            plan(desc, E | V | O, move |gl, _| gl.tex_parameteriv(target, pname, &[value; 4]))
        }
        7 => {
            let (target, pname) = rng.pick(&[
                (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE),
                (gl::TEXTURE_ENV, gl::COMBINE_RGB),
                (gl::TEXTURE_ENV, gl::SOURCE2_ALPHA),
                (gl::TEXTURE_ENV, gl::RGB_SCALE),
                (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS),
                (gl::TEXTURE_2D, gl::TEXTURE_ENV_MODE),
            ]);
            let value = rng.pick(&[
                0.0,
                2.0,
                3.0,
                gl::MODULATE as f32,
                gl::DOT3_RGBA as f32,
                gl::CONSTANT as f32,
                f32::NAN,
                f32::INFINITY,
                -1e30,
            ]);
            let desc = format!("glTexEnvf({target:#x}, {pname:#x}, {value})");
            plan(desc, E | V, move |gl, _| gl.tex_envf(target, pname, value))
        }
        _ => {
            let target = rng.pick(TEXTURE_TARGETS);
            let level = rng.pick(&[-1, 0, 1, 2]);
            match rng.below(3) {
                0 => plan(format!("glGenerateMipmap({target:#x})"), E | O, move |gl, _| {
                    gl.generate_mipmap(target)
                }),
                1 => {
                    let unit = gl::TEXTURE0 + rng.below(10) as GLenum;
                    plan(format!("glActiveTexture({unit:#x})"), E, move |gl, _| gl.active_texture(unit))
                }
                _ => plan(format!("glGetTexImage({target:#x}, {level})"), E | V | O, move |gl, _| {
                    let mut out = vec![0u8; 1 << 16];
                    gl.get_tex_image(target, level, gl::RGBA, gl::UNSIGNED_BYTE, &mut out)
                }),
            }
        }
    }
}

fn gen_render_mode(rng: &mut Rng, env: &mut Env, _: &mut Gl) -> Planned {
    let at = env.arena_ptr(ARENA_WORDS * 8 - 16384);
    match rng.below(6) {
        0 => {
            let size = rng.pick(&[-1, 0, 3, 64, 4096]);
            plan(format!("glSelectBuffer({size})"), V | O, move |gl, _| unsafe {
                gl.select_buffer(size, at as *mut GLuint)
            })
        }
        1 => {
            let size = rng.pick(&[-1, 0, 5, 64, 4096]);
            let kind = rng.enumerant(&[
                gl::_2D,
                gl::_3D,
                gl::_3D_COLOR,
                gl::_3D_COLOR_TEXTURE,
                gl::_4D_COLOR_TEXTURE,
            ]);
            plan(format!("glFeedbackBuffer({size}, {kind:#x})"), E | V | O, move |gl, _| unsafe {
                gl.feedback_buffer(size, kind, at as *mut GLfloat)
            })
        }
        2 => {
            let mode = rng.enumerant(&[gl::RENDER, gl::RENDER, gl::SELECT, gl::FEEDBACK]);
            plan(format!("glRenderMode({mode:#x})"), E | O, move |gl, _| {
                gl.render_mode(mode);
            })
        }
        3 => {
            let name = rng.next() as u32;
            match rng.below(4) {
                0 => plan("glInitNames".into(), 0, |gl, _| gl.init_names()),
                1 => plan(format!("glPushName({name})"), SO, move |gl, _| gl.push_name(name)),
                2 => plan("glPopName".into(), SU, |gl, _| gl.pop_name()),
                _ => plan(format!("glLoadName({name})"), O, move |gl, _| gl.load_name(name)),
            }
        }
        _ => {
            let token = rng.float();
            plan(format!("glPassThrough({token})"), 0, move |gl, _| gl.pass_through(token))
        }
    }
}

/// The generators with their weights.
/// Display lists (GL 2.1 §5.4): defining (commands in between are recorded, their
/// errors deferred), calling (which replays whatever a list recorded, so any error),
/// naming, deleting and the list base.
fn gen_lists(rng: &mut Rng, _: &mut Env, gl: &mut Gl) -> Planned {
    const ANY: u8 = E | V | O | SO | SU | M;
    let name = rng.range(0, 6) as GLuint;
    // Lists here never call lists: a list calling itself (or another that calls it
    // back) twice runs 2^64 times, as GL has it. Nesting is tested in display_lists.rs.
    let compiling = gl.get_integer(gl::LIST_INDEX) != 0;
    match rng.below(9) {
        3..=5 if compiling => plan("glListBase(0)".into(), O, |gl, _| gl.list_base(0)),
        0 => {
            let mode = rng.enumerant(&[gl::COMPILE, gl::COMPILE_AND_EXECUTE]);
            plan(format!("glNewList({name}, {mode:#x})"), E | V | O, move |gl, _| gl.new_list(name, mode))
        }
        1 | 2 => plan("glEndList()".into(), O, |gl, _| gl.end_list()),
        3 | 4 => plan_in_begin(format!("glCallList({name})"), ANY, move |gl, _| gl.call_list(name)),
        5 => {
            let ty = rng.enumerant(&[gl::BYTE, gl::UNSIGNED_BYTE, gl::_2_BYTES, gl::_4_BYTES, gl::FLOAT]);
            let n = rng.range(-1, 3) as GLsizei;
            let names: Vec<u8> = (0..12).map(|_| rng.below(4) as u8).collect();
            plan_in_begin(format!("glCallLists({n}, {ty:#x}, …)"), ANY, move |gl, _| {
                gl.call_lists(n, ty, &names)
            })
        }
        6 => {
            let range = rng.range(-1, 4) as GLsizei;
            plan(format!("glGenLists({range})"), V | O | M, move |gl, _| {
                gl.gen_lists(range);
            })
        }
        7 => {
            let range = rng.range(-1, 4) as GLsizei;
            plan(format!("glDeleteLists({name}, {range})"), V | O, move |gl, _| gl.delete_lists(name, range))
        }
        _ => {
            let base = rng.range(0, 3) as GLuint;
            plan(format!("glListBase({base}), glIsList({name})"), O, move |gl, _| {
                gl.list_base(base);
                gl.is_list(name);
            })
        }
    }
}

const GENERATORS: &[(u32, Generator)] = &[
    (3, gen_enable),
    (1, gen_is_enabled),
    (3, gen_client_state),
    (2, gen_attrib_array),
    (1, gen_client_active_texture),
    (2, gen_matrix_mode),
    (6, gen_matrix_op),
    (2, gen_viewport_scissor),
    (1, gen_depth_range),
    (3, gen_clear),
    (1, gen_masks),
    (3, gen_fragment_ops),
    (3, gen_raster_state),
    (2, gen_light),
    (1, gen_material),
    (1, gen_light_model),
    (2, gen_fog),
    (1, gen_clip_plane),
    (2, gen_attrib_stack),
    (2, gen_pixel_store),
    (1, gen_pixel_transfer),
    (2, gen_raster_pos),
    (3, gen_read_pixels),
    (3, gen_draw_pixels),
    (6, gen_buffer),
    (1, gen_vao),
    (5, gen_pointer),
    (5, gen_draw_arrays),
    (5, gen_draw_elements),
    (1, gen_array_element),
    (2, gen_begin),
    (3, gen_end),
    (4, gen_attribute),
    (5, gen_immediate_draw),
    (2, gen_query),
    (3, gen_misc),
    (3, gen_evaluator),
    (2, gen_render_mode),
    (3, gen_texture),
    (4, gen_lists),
];

/// The generators legal between Begin and End, favoured while inside.
const IN_BEGIN: &[Generator] =
    &[gen_attribute, gen_attribute, gen_attribute, gen_material, gen_array_element, gen_evaluator, gen_end];

fn choose(rng: &mut Rng, in_begin: bool) -> Generator {
    if in_begin && rng.chance(70) {
        return rng.pick(IN_BEGIN);
    }
    let total: u32 = GENERATORS.iter().map(|g| g.0).sum();
    let mut at = rng.below(total as u64) as u32;
    for &(weight, g) in GENERATORS {
        if at < weight {
            return g;
        }
        at -= weight;
    }
    unreachable!()
}

/// Tallies of one run.
#[derive(Default)]
struct Counts {
    calls: u64,
    errors: BTreeMap<&'static str, u64>,
    failures: Vec<String>,
}

/// State that must hold after every command (outside Begin/End).
fn check_invariants(gl: &mut Gl) -> Result<(), String> {
    let cfg = gl.framebuffer_config();
    if (cfg.width, cfg.height) != (WIDTH, HEIGHT) {
        return Err(format!("framebuffer became {}×{}", cfg.width, cfg.height));
    }
    let mode = gl.get_integer(gl::MATRIX_MODE) as GLenum;
    if ![gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE, gl::COLOR].contains(&mode) {
        return Err(format!("GL_MATRIX_MODE is {mode:#x}"));
    }
    for (depth, max) in [
        (gl::MODELVIEW_STACK_DEPTH, gl::MAX_MODELVIEW_STACK_DEPTH),
        (gl::PROJECTION_STACK_DEPTH, gl::MAX_PROJECTION_STACK_DEPTH),
        (gl::TEXTURE_STACK_DEPTH, gl::MAX_TEXTURE_STACK_DEPTH),
    ] {
        let (d, m) = (gl.get_integer(depth), gl.get_integer(max));
        if !(1..=m).contains(&d) {
            return Err(format!("stack depth {depth:#x} is {d} (max {m})"));
        }
    }
    for (depth, max) in [
        (gl::ATTRIB_STACK_DEPTH, gl::MAX_ATTRIB_STACK_DEPTH),
        (gl::CLIENT_ATTRIB_STACK_DEPTH, gl::MAX_CLIENT_ATTRIB_STACK_DEPTH),
    ] {
        let (d, m) = (gl.get_integer(depth), gl.get_integer(max));
        if !(0..=m).contains(&d) {
            return Err(format!("attribute stack depth {depth:#x} is {d} (max {m})"));
        }
    }
    let mut vp = [0; 4];
    gl.get_integerv(gl::VIEWPORT, &mut vp);
    let mut max = [0; 2];
    gl.get_integerv(gl::MAX_VIEWPORT_DIMS, &mut max);
    if !(0..=max[0]).contains(&vp[2]) || !(0..=max[1]).contains(&vp[3]) {
        return Err(format!("viewport {vp:?} beyond {max:?}"));
    }
    let mut range = [0.0f32; 2];
    gl.get_floatv(gl::DEPTH_RANGE, &mut range);
    if range.iter().any(|r| !(0.0..=1.0).contains(r)) {
        return Err(format!("depth range {range:?} outside [0, 1]"));
    }
    match gl.get_error() {
        gl::NO_ERROR => Ok(()),
        e => Err(format!("the invariant queries left {}", error_name(e))),
    }
}

fn run_seed(seed: u64, calls: u64, counts: &mut Counts) {
    let ctx = Context::builder(WIDTH, HEIGHT).depth_stencil(24, 8).double_buffered(true).build().unwrap();
    let mut env = Env { arena: Vec::new(), buffers: Vec::new(), vaos: Vec::new() };
    let mut fill = Rng::new(seed ^ 0xA5A5);
    // Words of floats, modest and extreme, and integers: what client arrays read.
    env.arena = (0..ARENA_WORDS)
        .map(|i| match i % 3 {
            0 => (fill.float().to_bits() as u64) | ((fill.float().to_bits() as u64) << 32),
            1 => (fill.float() as f64).to_bits(),
            _ => fill.next(),
        })
        .collect();
    let mut rng = Rng::new(seed);
    // MINIGL_RANDOM_TRACE=1 prints each call before it runs (to find a crash).
    let trace = std::env::var_os("MINIGL_RANDOM_TRACE").is_some();
    ctx.with(|gl| {
        for index in 0..calls {
            counts.calls += 1;
            let in_begin = gl.in_begin_end();
            let g = choose(&mut rng, in_begin);
            let planned = match catch_unwind(AssertUnwindSafe(|| g(&mut rng, &mut env, gl))) {
                Ok(p) => p,
                Err(_) => {
                    counts.failures.push(format!("seed {seed}, call {index}: panic while planning"));
                    return;
                }
            };
            let pending_before = gl.pending_error().map(|e| e.code());
            let Planned { desc, allowed, in_begin_ok, run } = planned;
            if trace {
                eprintln!("seed {seed} call {index}: {desc}");
            }
            if catch_unwind(AssertUnwindSafe(|| run(gl, &mut env))).is_err() {
                counts.failures.push(format!("seed {seed}, call {index}: panic in {desc}"));
                return;
            }
            // GL 2.1 §2.6.3: commands other than the vertex-specification ones are
            // GL_INVALID_OPERATION between Begin and End.
            let allowed = if in_begin && !in_begin_ok { allowed | O } else { allowed };
            let code = if gl.in_begin_end() {
                // glGetError is illegal here; look at the flag without taking it.
                if pending_before.is_some() {
                    continue;
                }
                match gl.pending_error() {
                    Some(e) => e.code(),
                    None => continue,
                }
            } else {
                gl.get_error()
            };
            if code != gl::NO_ERROR {
                *counts.errors.entry(error_name(code)).or_default() += 1;
                if pending_before.is_none() && error_bit(code) & allowed == 0 {
                    let detail = gl.pending_error().map(|e| e.to_string()).unwrap_or_default();
                    counts.failures.push(format!(
                        "seed {seed}, call {index}: {desc} gave {} {detail}",
                        error_name(code)
                    ));
                }
            }
            if !gl.in_begin_end() {
                if let Err(e) = check_invariants(gl) {
                    counts.failures.push(format!("seed {seed}, call {index}: after {desc}: {e}"));
                    return;
                }
            }
            if counts.failures.len() > 20 {
                return;
            }
        }
    })
    .unwrap();
}

#[test]
fn random_call_sequences_keep_the_context_sound() {
    let calls = std::env::var("MINIGL_RANDOM_CALLS").ok().and_then(|v| v.parse().ok()).unwrap_or(3000);
    let seeds: Vec<u64> = match std::env::var("MINIGL_RANDOM_SEED").ok().and_then(|v| v.parse().ok()) {
        Some(seed) => vec![seed],
        None => (1..=8).collect(),
    };
    let mut counts = Counts::default();
    let start = std::time::Instant::now();
    for &seed in &seeds {
        run_seed(seed, calls, &mut counts);
    }
    println!(
        "random calls: {} seeds, {} calls in {:.2?}; errors by kind: {:?}",
        seeds.len(),
        counts.calls,
        start.elapsed(),
        counts.errors
    );
    assert!(
        counts.failures.is_empty(),
        "{} failures:\n{}",
        counts.failures.len(),
        counts.failures.join("\n")
    );
}
