//! `minigl install PREFIX`: the library, its headers, a pkg-config file and this tool
//! under a prefix, laid out as a distribution package would:
//!
//! ```text
//! PREFIX/lib/libminigl.so.0          the shared library (its soname is its file name)
//! PREFIX/lib/libminigl.so            -> libminigl.so.0, for the link editor's -lminigl
//! PREFIX/lib/libminigl.a
//! PREFIX/lib/pkgconfig/minigl.pc
//! PREFIX/include/minigl.h, PREFIX/include/GL/{gl,glext,osmesa}.h
//! PREFIX/bin/minigl
//! ```
//!
//! The headers are compiled into the tool (`include_bytes!`), so an installed tool can
//! install again without the source tree; a test checks the list against `include/`.

use crate::files::{self, SONAME};
use crate::{Arg, Args, Failure};
use std::path::{Path, PathBuf};

pub const HELP: &str = "\
usage: minigl install [--lib-dir DIR] PREFIX

Installs minigl under PREFIX (created if missing; existing files are replaced):
  PREFIX/lib/libminigl.so.0, libminigl.so -> libminigl.so.0, libminigl.a
  PREFIX/lib/pkgconfig/minigl.pc
  PREFIX/include/minigl.h and PREFIX/include/GL/{gl.h,glext.h,osmesa.h}
  PREFIX/bin/minigl
Then: PKG_CONFIG_PATH=PREFIX/lib/pkgconfig cc prog.c $(pkg-config --cflags --libs minigl)

options:
  --lib-dir DIR  take libminigl.so and libminigl.a from DIR (default: next to this
                 program, or ../lib of it)
";

/// The headers, as `include/` holds them (paths relative to it).
pub const HEADERS: &[(&str, &[u8])] = &[
    ("minigl.h", include_bytes!("../../../../include/minigl.h")),
    ("GL/gl.h", include_bytes!("../../../../include/GL/gl.h")),
    ("GL/glext.h", include_bytes!("../../../../include/GL/glext.h")),
    ("GL/osmesa.h", include_bytes!("../../../../include/GL/osmesa.h")),
];

pub fn run(mut args: Args) -> Result<(), Failure> {
    let mut lib_dir: Option<PathBuf> = None;
    let mut prefix: Option<PathBuf> = None;
    while let Some(arg) = args.next_arg() {
        match arg {
            Arg::Help => {
                print!("{HELP}");
                return Ok(());
            }
            Arg::Flag(flag, inline) if flag == "lib-dir" => {
                lib_dir = Some(args.value("lib-dir", inline)?.into())
            }
            Arg::Flag(flag, _) => return Err(args.unknown(&flag)),
            Arg::Positional(p) if prefix.is_none() => prefix = Some(p.into()),
            Arg::Positional(p) => {
                return Err(Failure::usage("install", format!("unexpected argument {p:?}")));
            }
        }
    }
    let Some(prefix) = prefix else { return Err(Failure::usage("install", "PREFIX is missing")) };
    let library = files::find_library(lib_dir.as_deref())?;
    let Some(static_lib) = library.static_lib.as_deref() else {
        return Err(Failure::Error(format!(
            "libminigl.a not found next to {}; build it with `cargo build --release -p minigl-capi`",
            library.shared.display()
        )));
    };
    let tool =
        std::env::current_exe().map_err(|e| Failure::Error(format!("cannot find this program: {e}")))?;

    files::create_dir(&prefix)?;
    // An absolute prefix, so minigl.pc is right wherever pkg-config runs.
    let prefix = prefix.canonicalize().map_err(|e| files::io_error("cannot resolve", &prefix, e))?;
    let lib = prefix.join("lib");
    let include = prefix.join("include");
    let bin = prefix.join("bin");
    for dir in [&lib, &lib.join("pkgconfig"), &include, &include.join("GL"), &bin] {
        files::create_dir(dir)?;
    }

    files::copy_file(&library.shared, &lib.join(SONAME), 0o755)?;
    files::symlink(Path::new(SONAME), &lib.join("libminigl.so"))?;
    files::copy_file(static_lib, &lib.join("libminigl.a"), 0o644)?;
    for (name, bytes) in HEADERS {
        files::write_file(&include.join(name), bytes, 0o644)?;
    }
    files::write_file(&lib.join("pkgconfig/minigl.pc"), pkg_config(&prefix).as_bytes(), 0o644)?;
    // Installing from an installed tool onto itself reads the file before replacing it.
    files::copy_file(&tool, &bin.join("minigl"), 0o755)?;

    println!("installed minigl {} into {}", env!("CARGO_PKG_VERSION"), prefix.display());
    println!(
        "  build with: PKG_CONFIG_PATH={}/lib/pkgconfig pkg-config --cflags --libs minigl",
        prefix.display()
    );
    Ok(())
}

/// The pkg-config file: `-lminigl` for shared links, the system libraries Rust's
/// standard library needs for `--static` ones.
fn pkg_config(prefix: &Path) -> String {
    format!(
        "prefix={}\n\
         exec_prefix=${{prefix}}\n\
         libdir=${{exec_prefix}}/lib\n\
         includedir=${{prefix}}/include\n\
         \n\
         Name: minigl\n\
         Description: {}\n\
         Version: {}\n\
         Cflags: -I${{includedir}}\n\
         Libs: -L${{libdir}} -lminigl\n\
         Libs.private: -lpthread -ldl -lm\n",
        prefix.display(),
        env!("CARGO_PKG_DESCRIPTION"),
        env!("CARGO_PKG_VERSION"),
    )
}
