//! Gives the shared library its soname, `libminigl.so.0` (ABI version 0), so programs
//! linked against it record that name and a later incompatible ABI can be `.so.1`; and
//! leaves the soname link `libminigl.so.0 -> libminigl.so` in the profile directory
//! (`target/<profile>/`), so a program linked with `-Ltarget/release -lminigl` finds its
//! library at run time without a manual step.
//!
//! The link is relative and made before the library is linked: a build script runs before
//! its crate is compiled, so it cannot copy or touch the finished library, but a symlink
//! need not point at anything yet. Cargo replaces `libminigl.so` on each build and never
//! removes other files of the profile directory, so the link keeps resolving to the
//! current library. `cargo clean` removes it with the directory, and the next build's
//! build script (which runs again in a fresh directory) makes it again.

use std::path::Path;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if target_os == "linux" || target_os.ends_with("bsd") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libminigl.so.0");
        soname_link();
    }
}

/// `OUT_DIR` is `<target>[/<triple>]/<profile>/build/minigl-capi-<hash>/out`, and the
/// library lands in `<profile>/`. Any other shape (a future cargo layout) is left alone
/// with a warning rather than guessed at.
#[cfg(unix)]
fn soname_link() {
    let Some(out_dir) = std::env::var_os("OUT_DIR") else { return };
    let out_dir = Path::new(&out_dir);
    let build = out_dir.parent().and_then(Path::parent);
    let Some(profile_dir) = build.filter(|b| b.file_name() == Some("build".as_ref())).and_then(Path::parent)
    else {
        println!("cargo:warning=unexpected OUT_DIR layout; no libminigl.so.0 link made");
        return;
    };
    let link = profile_dir.join("libminigl.so.0");
    if std::fs::symlink_metadata(&link).is_ok() {
        return; // a link (or an installed file) is already there: keep it
    }
    match std::os::unix::fs::symlink("libminigl.so", &link) {
        Ok(()) => {}
        // Two builds of the same profile at once: the other one made it.
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
        Err(e) => println!("cargo:warning=cannot create {}: {e}", link.display()),
    }
}

/// Symlinks need a Unix host; elsewhere the link is `minigl install`'s job.
#[cfg(not(unix))]
fn soname_link() {}
