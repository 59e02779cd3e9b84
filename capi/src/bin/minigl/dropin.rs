//! `minigl dropin DIR`: a directory of Mesa's library names resolving to libminigl, so an
//! unchanged program built against Mesa runs on minigl with `LD_LIBRARY_PATH=DIR`.
//!
//! The names are `libOSMesa.so.8` and `libGL.so.1` (the sonames a Mesa-linked program
//! records as NEEDED), and `libOSMesa.so` and `libGL.so` (what dlopen-based loaders such
//! as PyOpenGL's `PYOPENGL_PLATFORM=osmesa` open). The dynamic loader matches NEEDED
//! entries and dlopen names by file name in the search path, not by the soname inside,
//! so libminigl's own soname (`libminigl.so.0`) does not get in the way.
//!
//! libGL.so.1 is there from the start: a program linked with `-lGL -lOSMesa` binds its
//! `gl*` calls to libGL.so.1, so with only libOSMesa redirected its calls would reach the
//! system's libGL, which has no current context. The names are best one loaded object:
//! a linked program binds each symbol to the first library defining it, so two copies
//! would still meet in one, but a program that looks symbols up in each library
//! (`dlopen` + `dlsym`) would make a context current in one copy and draw through the
//! other. The loader loads a file once under all its names (it compares device and
//! inode), which symlinks are and, with `--copy`, hard links to one copy
//! (`DIR/libminigl.so.0`) are.

use crate::files::{self, SONAME};
use crate::{Arg, Args, Failure};
use std::path::{Path, PathBuf};

/// The names made in DIR.
pub const NAMES: &[&str] = &["libOSMesa.so.8", "libOSMesa.so", "libGL.so.1", "libGL.so"];

pub const HELP: &str = "\
usage: minigl dropin [--copy] [--lib-dir DIR] DIR

Fills DIR (created if missing; existing names are replaced) with libOSMesa.so.8,
libOSMesa.so, libGL.so.1 and libGL.so, each resolving to libminigl's shared library,
so an unchanged program built against Mesa's OSMesa (or loading it by name, as
PyOpenGL with PYOPENGL_PLATFORM=osmesa does) runs on minigl:
  LD_LIBRARY_PATH=DIR ./program

options:
  --copy         copy the library into DIR as libminigl.so.0 and make the names hard
                 links to it, instead of symlinks to the built library (for a DIR that
                 must not depend on where minigl was built)
  --lib-dir DIR  take libminigl.so from DIR (default: next to this program, or ../lib)
";

pub fn run(mut args: Args) -> Result<(), Failure> {
    let mut lib_dir: Option<PathBuf> = None;
    let mut dir: Option<PathBuf> = None;
    let mut copy = false;
    while let Some(arg) = args.next_arg() {
        match arg {
            Arg::Help => {
                print!("{HELP}");
                return Ok(());
            }
            Arg::Flag(flag, None) if flag == "copy" => copy = true,
            Arg::Flag(flag, inline) if flag == "lib-dir" => {
                lib_dir = Some(args.value("lib-dir", inline)?.into())
            }
            Arg::Flag(flag, _) => return Err(args.unknown(&flag)),
            Arg::Positional(p) if dir.is_none() => dir = Some(p.into()),
            Arg::Positional(p) => return Err(Failure::usage("dropin", format!("unexpected argument {p:?}"))),
        }
    }
    let Some(dir) = dir else { return Err(Failure::usage("dropin", "DIR is missing")) };
    let library = files::find_library(lib_dir.as_deref())?;
    files::create_dir(&dir)?;

    if copy {
        let own = dir.join(SONAME);
        // Copying the library onto itself (DIR is where it already is) would be a no-op.
        if own.canonicalize().ok().as_deref() != Some(library.shared.as_path()) {
            files::copy_file(&library.shared, &own, 0o755)?;
        }
        for name in NAMES {
            files::hard_link(&own, &dir.join(name)).map_err(|e| {
                files::io_error(&format!("cannot hard-link {} as", own.display()), &dir.join(name), e)
            })?;
        }
        println!(
            "{}: {} (hard links to a copy of {})",
            dir.display(),
            NAMES.join(", "),
            library.shared.display()
        );
    } else {
        // Absolute targets, so DIR may be anywhere.
        for name in NAMES {
            files::symlink(&library.shared, &dir.join(name))?;
        }
        println!("{}: {} -> {}", dir.display(), NAMES.join(", "), library.shared.display());
    }
    println!("run unchanged OSMesa programs on minigl with LD_LIBRARY_PATH={}", display_abs(&dir));
    Ok(())
}

fn display_abs(dir: &Path) -> String {
    dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf()).display().to_string()
}
