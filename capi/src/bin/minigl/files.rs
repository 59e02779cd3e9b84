//! Where the built library is, and writing files that replace what is there.
//!
//! The tool cannot link the cdylib it ships with, so it finds the library files on disk:
//! `--lib-dir DIR` if given, else next to its own executable (`target/<profile>/minigl`
//! beside `target/<profile>/libminigl.so`), else `../lib` of it (an installed
//! `PREFIX/bin/minigl` beside `PREFIX/lib/libminigl.so.0`).
//!
//! Every file is written to a temporary name in its directory and renamed over the
//! target, so re-running a command replaces files (and symlinks) whole, a library a
//! running program has mapped is never truncated under it, and an interrupted run
//! leaves the old file, not half a new one.

use crate::Failure;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// The shared library's real name and soname (set in capi/build.rs).
pub const SONAME: &str = "libminigl.so.0";

/// The library files found.
pub struct Library {
    /// The shared library (symlinks resolved).
    pub shared: PathBuf,
    /// `libminigl.a`, when it is there.
    pub static_lib: Option<PathBuf>,
}

/// Finds the built library: in `lib_dir` only if given, else in the places above.
pub fn find_library(lib_dir: Option<&Path>) -> Result<Library, Failure> {
    let candidates: Vec<PathBuf> = match lib_dir {
        Some(dir) => vec![dir.to_path_buf()],
        None => {
            let exe = std::env::current_exe()
                .and_then(fs::canonicalize)
                .map_err(|e| Failure::Error(format!("cannot find this program's own path: {e}")))?;
            let bin = exe.parent().unwrap_or(Path::new("/")).to_path_buf();
            vec![bin.clone(), bin.join("../lib")]
        }
    };
    for dir in &candidates {
        for name in ["libminigl.so", SONAME] {
            let path = dir.join(name);
            if let Ok(shared) = fs::canonicalize(&path)
                && shared.is_file()
            {
                let static_lib = Some(dir.join("libminigl.a")).filter(|p| p.is_file());
                return Ok(Library { shared, static_lib });
            }
        }
    }
    let looked: Vec<String> = candidates.iter().map(|d| d.display().to_string()).collect();
    Err(Failure::Error(format!(
        "libminigl.so not found (looked in {}); build it with `cargo build --release -p minigl-capi` \
         or name its directory with --lib-dir",
        looked.join(", ")
    )))
}

/// Creates `dir` and its parents, with an error naming it.
pub fn create_dir(dir: &Path) -> Result<(), Failure> {
    fs::create_dir_all(dir).map_err(|e| io_error("cannot create directory", dir, e))
}

pub fn io_error(what: &str, path: &Path, e: io::Error) -> Failure {
    Failure::Error(format!("{what} {}: {e}", path.display()))
}

/// A temporary name next to `target`, unique to this process.
fn temporary(target: &Path) -> PathBuf {
    let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    target.with_file_name(format!(".{name}.minigl-tmp-{}", std::process::id()))
}

/// Moves `tmp` over `target`, removing `tmp` if that fails.
fn replace(tmp: &Path, target: &Path) -> Result<(), Failure> {
    fs::rename(tmp, target).map_err(|e| {
        let _ = fs::remove_file(tmp);
        io_error("cannot replace", target, e)
    })
}

/// Writes `bytes` as `target` with the given mode.
pub fn write_file(target: &Path, bytes: &[u8], mode: u32) -> Result<(), Failure> {
    use std::os::unix::fs::PermissionsExt;
    let tmp = temporary(target);
    let _ = fs::remove_file(&tmp);
    fs::write(&tmp, bytes)
        .and_then(|()| fs::set_permissions(&tmp, fs::Permissions::from_mode(mode)))
        .map_err(|e| {
            let _ = fs::remove_file(&tmp);
            io_error("cannot write", target, e)
        })?;
    replace(&tmp, target)
}

/// Copies the file `source` (symlinks followed) to `target` with the given mode.
pub fn copy_file(source: &Path, target: &Path, mode: u32) -> Result<(), Failure> {
    let bytes = fs::read(source).map_err(|e| io_error("cannot read", source, e))?;
    write_file(target, &bytes, mode)
}

/// Makes `target` a symlink to `points_to`, replacing whatever `target` was.
pub fn symlink(points_to: &Path, target: &Path) -> Result<(), Failure> {
    let tmp = temporary(target);
    let _ = fs::remove_file(&tmp);
    std::os::unix::fs::symlink(points_to, &tmp).map_err(|e| io_error("cannot create symlink", target, e))?;
    replace(&tmp, target)
}

/// Makes `target` a hard link to `existing`, replacing whatever `target` was.
pub fn hard_link(existing: &Path, target: &Path) -> io::Result<()> {
    let tmp = temporary(target);
    let _ = fs::remove_file(&tmp);
    fs::hard_link(existing, &tmp)?;
    fs::rename(&tmp, target).inspect_err(|_| {
        let _ = fs::remove_file(&tmp);
    })
}
