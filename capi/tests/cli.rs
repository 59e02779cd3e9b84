//! The `minigl` command-line tool: `info` prints minigl's strings; `install` into a
//! temporary prefix gives a working `pkg-config` build of an unchanged OSMesa program;
//! `dropin` makes the same program, built against Mesa's `-lOSMesa` or `-lGL -lOSMesa`,
//! run on minigl with `LD_LIBRARY_PATH`; usage errors exit 2, failures 1, never a panic.
//!
//! The Mesa parts run only where Mesa's libOSMesa (libosmesa6-dev) and libGL are
//! installed, the pkg-config build only where `pkg-config` is (both are in CI); each
//! skip is printed. Everything is written under `CARGO_TARGET_TMPDIR`.

mod common;

use common::{c_compiler, library, needed_libraries, repo_root};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const RENDERER: &str = "minigl software rasterizer";

fn tool() -> Command {
    library(); // the tool finds the library next to itself: build it first
    Command::new(env!("CARGO_BIN_EXE_minigl"))
}

fn run(command: &mut Command) -> Output {
    command.output().unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"))
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Runs the tool; it must exit with `code`.
fn tool_exits(args: &[&str], code: i32) -> Output {
    let output = run(tool().args(args));
    assert_eq!(
        output.status.code(),
        Some(code),
        "minigl {args:?}\n--- stdout\n{}\n--- stderr\n{}",
        text(&output.stdout),
        text(&output.stderr)
    );
    assert!(!text(&output.stderr).contains("panicked"), "minigl {args:?} panicked");
    output
}

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create a scratch directory");
    dir
}

fn have(program: &str, args: &[&str]) -> bool {
    Command::new(program).args(args).output().is_ok_and(|o| o.status.success())
}

/// Whether the C compiler finds `libNAME.so` (it prints a bare name when it does not).
fn system_library(name: &str) -> bool {
    Command::new(c_compiler())
        .arg(format!("-print-file-name=lib{name}.so"))
        .output()
        .is_ok_and(|o| Path::new(text(&o.stdout).trim()).is_absolute())
}

/// Compiles `tests/c/osmesa_unchanged.c` with `flags` after the source (libraries).
fn build_unchanged(exe: &Path, before: &[String], after: &[String]) {
    let mut cc = Command::new(c_compiler());
    cc.args(["-std=c11", "-D_POSIX_C_SOURCE=200809L", "-Wall", "-Wextra", "-Werror", "-g"])
        .args(before)
        .arg(repo_root().join("tests/c/osmesa_unchanged.c"))
        .arg("-o")
        .arg(exe)
        .args(after);
    let output = run(&mut cc);
    assert!(output.status.success(), "{cc:?}\n{}", text(&output.stderr));
}

/// Runs the program with `LD_LIBRARY_PATH` set to `dir` (or unset), expects success and
/// returns its renderer line.
fn run_unchanged(exe: &Path, library_path: Option<&Path>) -> String {
    let mut command = Command::new(exe);
    match library_path {
        Some(dir) => command.env("LD_LIBRARY_PATH", dir),
        None => command.env_remove("LD_LIBRARY_PATH"),
    };
    let output = run(&mut command);
    let stdout = text(&output.stdout);
    assert!(
        output.status.success() && stdout.lines().last() == Some("osmesa_unchanged: ok"),
        "{} (LD_LIBRARY_PATH={library_path:?}) failed ({}):\n{stdout}\n{}",
        exe.display(),
        output.status,
        text(&output.stderr)
    );
    stdout.lines().find_map(|l| l.strip_prefix("renderer: ")).expect("a renderer line").to_string()
}

#[test]
fn info_prints_the_renderer_and_version() {
    let output = tool_exits(&["info"], 0);
    let stdout = text(&output.stdout);
    assert!(stdout.contains(&format!("OpenGL renderer string: {RENDERER}\n")), "{stdout}");
    assert!(stdout.contains("OpenGL vendor string: minigl\n"), "{stdout}");
    let version = format!("OpenGL version string: 1.5 minigl {}\n", env!("CARGO_PKG_VERSION"));
    assert!(stdout.contains(&version), "{stdout}");
    assert!(stdout.contains("    GL_MAX_VIEWPORT_DIMS = 16384, 16384\n"), "{stdout}");
    assert!(stdout.contains("    GL_MAX_LIGHTS = 8\n"), "{stdout}");
}

#[test]
fn help_and_usage_errors() {
    for args in [&["--help"][..], &["help"], &["info", "--help"], &["install", "-h"], &["dropin", "--help"]] {
        let output = tool_exits(args, 0);
        assert!(text(&output.stdout).starts_with("usage: minigl"), "{args:?}: {}", text(&output.stdout));
    }
    for args in [
        &[][..],
        &["frobnicate"],
        &["info", "extra"],
        &["install"],
        &["install", "--bogus", "x"],
        &["install", "a", "b"],
        &["dropin"],
        &["dropin", "--lib-dir"],
        &["help", "frobnicate"],
    ] {
        let output = tool_exits(args, 2);
        assert!(!text(&output.stderr).is_empty(), "{args:?}: no message");
    }
}

/// `cargo build` leaves `libminigl.so.0 -> libminigl.so` beside the library
/// (capi/build.rs), so `-Ltarget/<profile> -lminigl` programs start without a manual step.
#[test]
fn the_build_leaves_the_soname_link() {
    let lib = library();
    let link = lib.dir.join("libminigl.so.0");
    assert!(std::fs::symlink_metadata(&link).is_ok_and(|m| m.file_type().is_symlink()), "{}", link.display());
    assert_eq!(std::fs::canonicalize(&link).unwrap(), std::fs::canonicalize(&lib.shared).unwrap());
}

fn files_under(root: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                found.push(path.strip_prefix(root).unwrap().to_path_buf());
            }
        }
    }
    found.sort();
    found
}

#[test]
fn install_gives_a_working_pkg_config_build() {
    let prefix = scratch("install").join("prefix");
    let prefix_arg = prefix.to_str().unwrap();
    // Twice: a second run replaces every file.
    tool_exits(&["install", prefix_arg], 0);
    tool_exits(&["install", prefix_arg], 0);

    let lib = prefix.join("lib");
    let real = std::fs::symlink_metadata(lib.join("libminigl.so.0")).unwrap();
    assert!(real.file_type().is_file(), "libminigl.so.0 is the real file");
    assert_eq!(std::fs::read_link(lib.join("libminigl.so")).unwrap(), Path::new("libminigl.so.0"));
    assert!(lib.join("libminigl.a").is_file());
    assert_eq!(std::fs::read(lib.join("libminigl.so.0")).unwrap(), std::fs::read(&library().shared).unwrap());
    // The headers: exactly include/, byte for byte.
    let include = repo_root().join("include");
    assert_eq!(files_under(&prefix.join("include")), files_under(&include));
    for header in files_under(&include) {
        assert_eq!(
            std::fs::read(prefix.join("include").join(&header)).unwrap(),
            std::fs::read(include.join(&header)).unwrap()
        );
    }
    let pc = std::fs::read_to_string(lib.join("pkgconfig/minigl.pc")).unwrap();
    let canonical = prefix.canonicalize().unwrap();
    assert!(pc.contains(&format!("prefix={}\n", canonical.display())), "{pc}");
    assert!(pc.contains("Libs: -L${libdir} -lminigl\n") && pc.contains("Cflags: -I${includedir}\n"), "{pc}");
    assert!(pc.contains("Libs.private: -lpthread -ldl -lm\n"), "{pc}");
    // The installed tool runs and finds the installed library (../lib).
    let output = run(Command::new(prefix.join("bin/minigl")).arg("dropin").arg(prefix.join("dropin")));
    assert!(output.status.success(), "installed minigl dropin: {}", text(&output.stderr));
    assert_eq!(
        std::fs::canonicalize(prefix.join("dropin/libOSMesa.so.8")).unwrap(),
        lib.join("libminigl.so.0").canonicalize().unwrap()
    );

    if !have("pkg-config", &["--version"]) {
        eprintln!("pkg-config is not installed: the pkg-config build is skipped (CI installs it)");
        return;
    }
    let pkg_config = |arg: &str| {
        let output = run(Command::new("pkg-config")
            .args([arg, "minigl"])
            .env("PKG_CONFIG_PATH", lib.join("pkgconfig")));
        assert!(output.status.success(), "pkg-config {arg} minigl: {}", text(&output.stderr));
        text(&output.stdout).split_whitespace().map(str::to_string).collect::<Vec<_>>()
    };
    let exe = prefix.parent().unwrap().join("osmesa_unchanged-pkg-config");
    build_unchanged(&exe, &pkg_config("--cflags"), &pkg_config("--libs"));
    if let Some(needed) = needed_libraries(&exe) {
        assert!(needed.iter().any(|n| n == "libminigl.so.0"), "needs {needed:?}");
    }
    assert_eq!(run_unchanged(&exe, Some(&lib)), RENDERER);
}

#[test]
fn install_errors_are_clear() {
    let dir = scratch("install-errors");
    // A prefix below a regular file cannot be created (permissions would not stop root).
    std::fs::write(dir.join("a-file"), b"").unwrap();
    let blocked = dir.join("a-file/prefix");
    let output = tool_exits(&["install", blocked.to_str().unwrap()], 1);
    assert!(text(&output.stderr).contains("cannot create directory"), "{}", text(&output.stderr));
    // No built library where it is looked for.
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let prefix = dir.join("prefix");
    let args = ["install", "--lib-dir", empty.to_str().unwrap(), prefix.to_str().unwrap()];
    let output = tool_exits(&args, 1);
    assert!(text(&output.stderr).contains("libminigl.so not found"), "{}", text(&output.stderr));
    let output =
        tool_exits(&["dropin", "--lib-dir", empty.to_str().unwrap(), dir.join("d").to_str().unwrap()], 1);
    assert!(text(&output.stderr).contains("libminigl.so not found"), "{}", text(&output.stderr));
}

#[test]
fn dropin_runs_unchanged_mesa_programs_on_minigl() {
    let dir = scratch("dropin");
    let links = dir.join("links");
    let copies = dir.join("copies");
    tool_exits(&["dropin", links.to_str().unwrap()], 0);
    tool_exits(&["dropin", links.to_str().unwrap()], 0); // replaces its links
    tool_exits(&["dropin", "--copy", copies.to_str().unwrap()], 0);
    let shared = std::fs::canonicalize(&library().shared).unwrap();
    for name in ["libOSMesa.so", "libOSMesa.so.8", "libGL.so.1", "libGL.so"] {
        assert_eq!(std::fs::canonicalize(links.join(name)).unwrap(), shared, "{name}");
        use std::os::unix::fs::MetadataExt;
        let copy = std::fs::metadata(copies.join(name)).unwrap();
        let own = std::fs::metadata(copies.join("libminigl.so.0")).unwrap();
        assert_eq!((copy.dev(), copy.ino()), (own.dev(), own.ino()), "{name} is a hard link to one copy");
    }

    let osmesa = if have("pkg-config", &["--version"]) {
        have("pkg-config", &["--exists", "osmesa"])
    } else {
        system_library("OSMesa")
    };
    if !osmesa {
        eprintln!("Mesa's libOSMesa (libosmesa6-dev) is not installed: the Mesa programs are skipped");
        return;
    }
    // Built against Mesa's headers and library: no minigl include path.
    let exe = dir.join("osmesa_unchanged-mesa");
    build_unchanged(&exe, &[], &["-lOSMesa".to_string()]);
    let mesa = run_unchanged(&exe, None);
    assert!(mesa.contains("llvmpipe"), "run on Mesa, the renderer is {mesa:?}");
    assert_eq!(run_unchanged(&exe, Some(&links)), RENDERER);
    assert_eq!(run_unchanged(&exe, Some(&copies)), RENDERER);

    if !system_library("GL") {
        eprintln!("Mesa's libGL is not installed: the -lGL -lOSMesa program is skipped");
        return;
    }
    // Its gl* calls bind to libGL.so.1: on Mesa they reach a libGL without a current
    // context, so it runs only through the drop-in directory.
    let exe = dir.join("osmesa_unchanged-mesa-gl");
    build_unchanged(&exe, &[], &["-lGL".to_string(), "-lOSMesa".to_string()]);
    if let Some(needed) = needed_libraries(&exe) {
        assert!(needed.iter().any(|n| n == "libGL.so.1"), "needs {needed:?}");
    }
    assert_eq!(run_unchanged(&exe, Some(&links)), RENDERER);
    assert_eq!(run_unchanged(&exe, Some(&copies)), RENDERER);
}
