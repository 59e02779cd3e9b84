//! C programs from `tests/c/`, built with the system C compiler against the repository's
//! `include/` and linked to libminigl twice — shared (`-lminigl`, found through its soname
//! `libminigl.so.0` and an rpath) and static (`libminigl.a`) — then run: each must exit 0
//! with `<name>: ok` as its last line. What each program checks is described at its top.

mod common;

use common::{Linkage, build_c_program, library, needed_libraries, repo_root, run_c_program};
use std::process::Command;

fn build_and_run(name: &str) {
    for linkage in [Linkage::Shared, Linkage::Static] {
        let exe = build_c_program(name, linkage);
        if let Some(needed) = needed_libraries(&exe) {
            let links_minigl = needed.iter().any(|n| n.starts_with("libminigl"));
            match linkage {
                Linkage::Shared => assert!(
                    needed.iter().any(|n| n == "libminigl.so.0"),
                    "{name} (shared) should need libminigl.so.0 (the soname), needs {needed:?}"
                ),
                Linkage::Static => assert!(!links_minigl, "{name} (static) needs {needed:?}"),
            }
        }
        run_c_program(name, &exe);
    }
}

/// Runs the shared-linked `name` under valgrind's memcheck, which must report no
/// invalid read or write; without valgrind installed, says so and returns.
fn run_under_valgrind(name: &str) {
    let exe = build_c_program(name, Linkage::Shared);
    let Ok(output) = Command::new("valgrind")
        .args(["--error-exitcode=99", "--quiet"])
        .arg(&exe)
        .env_remove("LD_LIBRARY_PATH")
        .output()
    else {
        eprintln!("valgrind is not available; {name} ran without it only");
        return;
    };
    assert!(
        output.status.success(),
        "{name} under valgrind ({}):\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn two_threads() {
    build_and_run("two_threads");
}

#[test]
fn osmesa_legacy() {
    build_and_run("osmesa_legacy");
}

#[test]
fn mgl_double_buffer() {
    build_and_run("mgl_double_buffer");
}

#[test]
fn null_pointers() {
    build_and_run("null_pointers");
}

/// Thread exit, process exit and destroy after the program freed its buffer (see the
/// program): run plainly, then under valgrind's memcheck when it is installed, which
/// must find no invalid read or write.
#[test]
fn exit_with_buffer_freed() {
    build_and_run("exit_with_buffer_freed");
    run_under_valgrind("exit_with_buffer_freed");
}

#[test]
fn vertex_arrays() {
    build_and_run("vertex_arrays");
}

#[test]
fn display_lists() {
    build_and_run("display_lists");
}

#[test]
fn textures() {
    build_and_run("textures");
}

#[test]
fn texgen() {
    build_and_run("texgen");
}

/// A seeded random sequence of calls through the C ABI (see the program), run plainly
/// and under valgrind's memcheck when it is installed.
#[test]
fn random_calls() {
    build_and_run("random_calls");
    run_under_valgrind("random_calls");
}

#[test]
fn shared_library_has_the_soname() {
    let lib = library();
    let Ok(output) = Command::new("readelf").arg("-d").arg(&lib.shared).output() else {
        eprintln!("readelf is not available; soname not checked");
        return;
    };
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("Library soname: [libminigl.so.0]"), "no soname libminigl.so.0:\n{text}");
}

/// `-I include` is enough: the legacy program's `<GL/gl.h>` and `<GL/osmesa.h>` come from
/// the repository, not from Mesa headers that may (or may not) be installed.
#[test]
fn legacy_program_uses_only_the_repository_headers() {
    let include = repo_root().join("include");
    let output = Command::new(common::c_compiler())
        .args(["-E", "-std=c11", "-I"])
        .arg(&include)
        .arg(repo_root().join("tests/c/osmesa_legacy.c"))
        .output()
        .expect("run the C preprocessor");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8_lossy(&output.stdout);
    let headers: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("# "))
        .filter_map(|l| l.split('"').nth(1))
        .filter(|path| path.contains("GL/"))
        .collect();
    assert!(!headers.is_empty(), "no GL/ headers seen in the preprocessor output");
    for path in headers {
        let canonical = std::fs::canonicalize(path).unwrap_or_else(|_| path.into());
        assert!(
            canonical.starts_with(std::fs::canonicalize(&include).unwrap()),
            "{path} is not from the repository's include/"
        );
    }
}

/// The headers compile as C++ too (`extern "C"`, no C-only constructs), when a C++
/// compiler is available.
#[test]
fn headers_compile_as_cplusplus() {
    let dir = common::build_dir();
    let source = dir.join("headers.cpp");
    std::fs::write(
        &source,
        "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/osmesa.h>\n#include <minigl.h>\n\
         int main() { OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, 0); OSMesaDestroyContext(c);\n\
         MGLcontext m = mglCreateContext(1, 1, 0, 0, GL_FALSE, 0); mglDestroyContext(m);\n\
         return glGetError() == GL_NO_ERROR ? 0 : 1; }\n",
    )
    .unwrap();
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".to_string());
    let output = match Command::new(&cxx)
        .args(["-fsyntax-only", "-Wall", "-Wextra", "-Werror", "-I"])
        .arg(repo_root().join("include"))
        .arg(&source)
        .output()
    {
        Ok(output) => output,
        Err(e) => {
            eprintln!("no C++ compiler ({cxx}: {e}); C++ header check skipped");
            return;
        }
    };
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
}
