//! `minigl info`: what glxinfo would say about minigl — the strings `glGetString` returns
//! and every implementation limit the library answers — asked of a 1×1 context through
//! the public Rust API, the same code libminigl is built from.
//!
//! The limits are a list of candidate `GL_MAX_*`, range and granularity queries; each is
//! asked and printed only if minigl answers it without an error, so the list grows by
//! itself as features land (texture sizes, once textures exist).

use crate::{Arg, Args, Failure};
use minigl::types::{GLenum, GLfloat, GLint};
use minigl::{Context, gl};

pub const HELP: &str = "\
usage: minigl info

Prints what minigl's GL answers, as glxinfo would: the vendor, renderer, version
(and shading language version) strings, the extensions, and each implementation limit
(GL_MAX_*, size ranges, granularities) that minigl reports, read through a context.
";

/// How a limit is read and printed.
#[derive(Clone, Copy)]
enum Kind {
    /// `glGetIntegerv` with this many values.
    Int(usize),
    /// `glGetFloatv` with this many values.
    Float(usize),
}

/// Candidate limits, in glxinfo's order where it has one.
const LIMITS: &[(&str, GLenum, Kind)] = &[
    ("GL_MAX_ATTRIB_STACK_DEPTH", gl::MAX_ATTRIB_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", gl::MAX_CLIENT_ATTRIB_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_CLIP_PLANES", gl::MAX_CLIP_PLANES, Kind::Int(1)),
    ("GL_MAX_COLOR_MATRIX_STACK_DEPTH", gl::MAX_COLOR_MATRIX_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_ELEMENTS_VERTICES", gl::MAX_ELEMENTS_VERTICES, Kind::Int(1)),
    ("GL_MAX_ELEMENTS_INDICES", gl::MAX_ELEMENTS_INDICES, Kind::Int(1)),
    ("GL_MAX_EVAL_ORDER", gl::MAX_EVAL_ORDER, Kind::Int(1)),
    ("GL_MAX_LIGHTS", gl::MAX_LIGHTS, Kind::Int(1)),
    ("GL_MAX_LIST_NESTING", gl::MAX_LIST_NESTING, Kind::Int(1)),
    ("GL_MAX_MODELVIEW_STACK_DEPTH", gl::MAX_MODELVIEW_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_NAME_STACK_DEPTH", gl::MAX_NAME_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_PIXEL_MAP_TABLE", gl::MAX_PIXEL_MAP_TABLE, Kind::Int(1)),
    ("GL_MAX_PROJECTION_STACK_DEPTH", gl::MAX_PROJECTION_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_TEXTURE_STACK_DEPTH", gl::MAX_TEXTURE_STACK_DEPTH, Kind::Int(1)),
    ("GL_MAX_TEXTURE_SIZE", gl::MAX_TEXTURE_SIZE, Kind::Int(1)),
    ("GL_MAX_3D_TEXTURE_SIZE", gl::MAX_3D_TEXTURE_SIZE, Kind::Int(1)),
    ("GL_MAX_CUBE_MAP_TEXTURE_SIZE", gl::MAX_CUBE_MAP_TEXTURE_SIZE, Kind::Int(1)),
    ("GL_MAX_TEXTURE_LOD_BIAS", gl::MAX_TEXTURE_LOD_BIAS, Kind::Float(1)),
    ("GL_MAX_TEXTURE_UNITS", gl::MAX_TEXTURE_UNITS, Kind::Int(1)),
    ("GL_MAX_TEXTURE_COORDS", gl::MAX_TEXTURE_COORDS, Kind::Int(1)),
    ("GL_MAX_TEXTURE_IMAGE_UNITS", gl::MAX_TEXTURE_IMAGE_UNITS, Kind::Int(1)),
    ("GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", gl::MAX_VERTEX_TEXTURE_IMAGE_UNITS, Kind::Int(1)),
    ("GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", gl::MAX_COMBINED_TEXTURE_IMAGE_UNITS, Kind::Int(1)),
    ("GL_MAX_VERTEX_ATTRIBS", gl::MAX_VERTEX_ATTRIBS, Kind::Int(1)),
    ("GL_MAX_VERTEX_UNIFORM_COMPONENTS", gl::MAX_VERTEX_UNIFORM_COMPONENTS, Kind::Int(1)),
    ("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", gl::MAX_FRAGMENT_UNIFORM_COMPONENTS, Kind::Int(1)),
    ("GL_MAX_VARYING_FLOATS", gl::MAX_VARYING_FLOATS, Kind::Int(1)),
    ("GL_MAX_DRAW_BUFFERS", gl::MAX_DRAW_BUFFERS, Kind::Int(1)),
    ("GL_MAX_CONVOLUTION_WIDTH", gl::MAX_CONVOLUTION_WIDTH, Kind::Int(1)),
    ("GL_MAX_CONVOLUTION_HEIGHT", gl::MAX_CONVOLUTION_HEIGHT, Kind::Int(1)),
    ("GL_MAX_VIEWPORT_DIMS", gl::MAX_VIEWPORT_DIMS, Kind::Int(2)),
    ("GL_SUBPIXEL_BITS", gl::SUBPIXEL_BITS, Kind::Int(1)),
    ("GL_ALIASED_LINE_WIDTH_RANGE", gl::ALIASED_LINE_WIDTH_RANGE, Kind::Float(2)),
    ("GL_SMOOTH_LINE_WIDTH_RANGE", gl::SMOOTH_LINE_WIDTH_RANGE, Kind::Float(2)),
    ("GL_SMOOTH_LINE_WIDTH_GRANULARITY", gl::SMOOTH_LINE_WIDTH_GRANULARITY, Kind::Float(1)),
    ("GL_ALIASED_POINT_SIZE_RANGE", gl::ALIASED_POINT_SIZE_RANGE, Kind::Float(2)),
    ("GL_SMOOTH_POINT_SIZE_RANGE", gl::SMOOTH_POINT_SIZE_RANGE, Kind::Float(2)),
    ("GL_SMOOTH_POINT_SIZE_GRANULARITY", gl::SMOOTH_POINT_SIZE_GRANULARITY, Kind::Float(1)),
];

pub fn run(mut args: Args) -> Result<(), Failure> {
    // No options: only --help, or nothing.
    match args.next_arg() {
        None => {}
        Some(Arg::Help) => {
            print!("{HELP}");
            return Ok(());
        }
        Some(Arg::Flag(flag, _)) => return Err(args.unknown(&flag)),
        Some(Arg::Positional(p)) => return Err(Failure::usage("info", format!("unexpected argument {p:?}"))),
    }
    let ctx = Context::builder(1, 1)
        .build()
        .map_err(|e| Failure::Error(format!("cannot create a minigl context: {e}")))?;
    ctx.make_current().map_err(|e| Failure::Error(format!("cannot make the context current: {e}")))?;
    let report = report();
    Context::release_current();
    print!("{report}");
    Ok(())
}

/// `glGetString(name)`, or None when minigl does not answer it.
fn string(name: GLenum) -> Option<String> {
    let ptr = gl::GetString(name);
    if ptr.is_null() {
        gl::GetError();
        return None;
    }
    // SAFETY: glGetString returns a static NUL-terminated string.
    let text = unsafe { std::ffi::CStr::from_ptr(ptr.cast()) };
    Some(text.to_string_lossy().into_owned())
}

fn report() -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(out, "minigl {} (libminigl.so.0)", env!("CARGO_PKG_VERSION"));
    for (label, name) in [
        ("OpenGL vendor string", gl::VENDOR),
        ("OpenGL renderer string", gl::RENDERER),
        ("OpenGL version string", gl::VERSION),
        ("OpenGL shading language version string", gl::SHADING_LANGUAGE_VERSION),
    ] {
        if let Some(value) = string(name) {
            let _ = writeln!(out, "{label}: {value}");
        }
    }
    let extensions = string(gl::EXTENSIONS).unwrap_or_default();
    let mut names: Vec<&str> = extensions.split_whitespace().collect();
    names.sort_unstable();
    let _ = writeln!(out, "OpenGL extensions ({}):", names.len());
    if names.is_empty() {
        let _ = writeln!(out, "    (none beyond the core version)");
    }
    // glxinfo's layout: comma-separated names, wrapped below 80 columns.
    let mut line = String::new();
    for (i, name) in names.iter().enumerate() {
        let item = if i + 1 < names.len() { format!("{name}, ") } else { name.to_string() };
        if !line.is_empty() && 4 + line.len() + item.len() > 79 {
            let _ = writeln!(out, "    {}", line.trim_end());
            line.clear();
        }
        line.push_str(&item);
    }
    if !line.is_empty() {
        let _ = writeln!(out, "    {line}");
    }
    let _ = writeln!(out, "OpenGL limits:");
    for &(label, pname, kind) in LIMITS {
        if let Some(value) = limit(pname, kind) {
            let _ = writeln!(out, "    {label} = {value}");
        }
    }
    out
}

/// The value of one limit as text, or None when minigl raises an error for it.
fn limit(pname: GLenum, kind: Kind) -> Option<String> {
    gl::GetError(); // start from no error
    let text = match kind {
        Kind::Int(n) => {
            let mut values = [0 as GLint; 4];
            // SAFETY: `values` holds more than the query writes (at most 2 here).
            unsafe { gl::GetIntegerv(pname, values.as_mut_ptr()) };
            values[..n].iter().map(|v| v.to_string()).collect::<Vec<_>>().join(", ")
        }
        Kind::Float(n) => {
            let mut values = [0 as GLfloat; 4];
            // SAFETY: as above.
            unsafe { gl::GetFloatv(pname, values.as_mut_ptr()) };
            values[..n].iter().map(|v| v.to_string()).collect::<Vec<_>>().join(", ")
        }
    };
    (gl::GetError() == gl::NO_ERROR).then_some(text)
}
