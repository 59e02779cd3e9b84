//! Shared by the C-facing tests: where libminigl is, and building C programs against it.
//!
//! `cargo test` compiles this crate's test harnesses but not its `cdylib`/`staticlib`
//! (integration tests cannot link those, so cargo does not build them for tests). So
//! [`library`] runs `cargo build --lib` for `minigl-capi` once per test process, with the
//! target directory and profile of the running test executable (found from
//! `current_exe()`: `<target>/<profile>/deps/<test>`), which honours `CARGO_TARGET_DIR`,
//! `--target-dir` and `--release`. When cargo is already up to date this is a no-op.
//!
//! C programs are built under `CARGO_TARGET_TMPDIR` (inside the target directory), never
//! in the source tree, once against `libminigl.so` (through its soname `libminigl.so.0`,
//! with an rpath) and once against `libminigl.a`.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The repository root (the workspace, one level above `capi/`).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("capi/ has a parent").to_path_buf()
}

/// The built C library.
#[derive(Debug)]
pub struct Library {
    /// The directory holding `libminigl.so`, `libminigl.so.0` and `libminigl.a`.
    pub dir: PathBuf,
    pub shared: PathBuf,
    pub static_lib: PathBuf,
}

/// Builds (if needed) and finds the C library, once per test process.
pub fn library() -> &'static Library {
    static LIBRARY: OnceLock<Library> = OnceLock::new();
    LIBRARY.get_or_init(build_library)
}

fn build_library() -> Library {
    let exe = std::env::current_exe().expect("current_exe");
    let profile_dir =
        exe.parent().and_then(Path::parent).expect("<target>/<profile>/deps/<test>").to_path_buf();
    let profile_name = profile_dir.file_name().and_then(|n| n.to_str()).expect("profile directory name");
    // `target/debug` is the `dev` profile; other profiles are named after their directory.
    let profile = if profile_name == "debug" { "dev" } else { profile_name };
    let mut cargo = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| env!("CARGO").into()));
    cargo
        .arg("build")
        .arg("--manifest-path")
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
        .args(["--lib", "--profile", profile]);
    // `<target>/<profile>`, or `<target>/<triple>/<profile>` when building for `--target`:
    // the target directory is the one cargo marks with CACHEDIR.TAG.
    let parent = profile_dir.parent().expect("target directory");
    if parent.join("CACHEDIR.TAG").exists()
        || !parent.parent().is_some_and(|p| p.join("CACHEDIR.TAG").exists())
    {
        cargo.arg("--target-dir").arg(parent);
    } else {
        let triple = parent.file_name().expect("target triple");
        cargo.arg("--target").arg(triple).arg("--target-dir").arg(parent.parent().unwrap());
    }
    let output = cargo.output().expect("run cargo build for minigl-capi");
    assert!(
        output.status.success(),
        "cargo build -p minigl-capi failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let shared = profile_dir.join("libminigl.so");
    let static_lib = profile_dir.join("libminigl.a");
    assert!(shared.exists(), "{} missing after cargo build", shared.display());
    assert!(static_lib.exists(), "{} missing after cargo build", static_lib.display());
    // Programs linked with -lminigl record the soname, libminigl.so.0; capi/build.rs
    // leaves that link in the profile directory (checked here, not made, so that the
    // README's link line is tested as a user runs it).
    let soname = profile_dir.join("libminigl.so.0");
    assert!(
        soname.exists(),
        "{} missing or dangling after cargo build (capi/build.rs makes it)",
        soname.display()
    );
    Library { dir: profile_dir, shared, static_lib }
}

/// How a C program is linked to libminigl.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linkage {
    Shared,
    Static,
}

impl Linkage {
    pub fn name(self) -> &'static str {
        match self {
            Linkage::Shared => "shared",
            Linkage::Static => "static",
        }
    }
}

/// Where built C programs go: under the target directory.
pub fn build_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c-programs");
    std::fs::create_dir_all(&dir).expect("create the C build directory");
    dir
}

/// The C compiler: `$CC`, else `cc`.
pub fn c_compiler() -> String {
    std::env::var("CC").ok().filter(|s| !s.is_empty()).unwrap_or_else(|| "cc".to_string())
}

fn run_checked(command: &mut Command, what: &str) -> Output {
    let output = command.output().unwrap_or_else(|e| panic!("{what}: cannot run {command:?}: {e}"));
    assert!(
        output.status.success(),
        "{what} failed ({}):\n{command:?}\n--- stdout\n{}\n--- stderr\n{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// Compiles and links `tests/c/<name>.c` (warnings are errors), returning the executable.
pub fn build_c_program(name: &str, linkage: Linkage) -> PathBuf {
    let lib = library();
    let source = repo_root().join("tests/c").join(format!("{name}.c"));
    let exe = build_dir().join(format!("{name}-{}", linkage.name()));
    let mut cc = Command::new(c_compiler());
    cc.args(["-std=c11", "-D_POSIX_C_SOURCE=200809L", "-Wall", "-Wextra", "-Werror", "-g", "-pthread"])
        .arg("-I")
        .arg(repo_root().join("include"))
        .arg(&source)
        .arg("-o")
        .arg(&exe);
    match linkage {
        Linkage::Shared => {
            cc.arg("-L").arg(&lib.dir).arg("-lminigl").arg(format!("-Wl,-rpath,{}", lib.dir.display()));
        }
        Linkage::Static => {
            // Rust's standard library needs these system libraries in a static link.
            cc.arg(&lib.static_lib).args(["-lpthread", "-ldl", "-lm"]);
        }
    }
    run_checked(&mut cc, &format!("compiling {name}.c ({})", linkage.name()));
    exe
}

/// Runs a built program; it must exit 0 and print `<name>: ok` as its last line.
pub fn run_c_program(name: &str, exe: &Path) -> Output {
    let output = run_checked(Command::new(exe).env_remove("LD_LIBRARY_PATH"), &format!("running {name}"));
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(
        stdout.lines().last(),
        Some(format!("{name}: ok").as_str()),
        "{name} did not report success:\n{stdout}"
    );
    output
}

/// The dynamic section entries `NEEDED` of an ELF file, via `readelf` (None if readelf
/// is unavailable).
pub fn needed_libraries(path: &Path) -> Option<Vec<String>> {
    let output = Command::new("readelf").arg("-d").arg(path).output().ok()?;
    if !output.status.success() {
        return None;
    }
    let text = String::from_utf8_lossy(&output.stdout);
    Some(
        text.lines()
            .filter(|l| l.contains("(NEEDED)"))
            .filter_map(|l| Some(l.split('[').nth(1)?.trim_end_matches(']').to_string()))
            .collect(),
    )
}
