//! minigl against Mesa's llvmpipe: `cargo run --release --example osmesa_bench`.
//!
//! Builds libminigl (`cargo build --release -p minigl-capi`), compiles the C program
//! `bench.c` next to this file twice with the system `cc` into `target/osmesa_bench/`
//! (same source, same `include/` headers, linked once to libminigl and once to Mesa's
//! `libOSMesa` when the system has it), then runs every workload of `bench.c` for both
//! libraries, alternating minigl and llvmpipe run by run so that drift in the machine's
//! speed hits both alike, each run its own process, at one thread and at each library's
//! default thread count. It prints a Markdown table of median rates, their ratio,
//! whether the two last frames agree, and peak RSS, after a description of the machine
//! with its memset bandwidth (the bound for a clear). The table is also written to
//! `target/osmesa_bench/results.md`.
//!
//! Options: `--runs N` (default 5 per library), `--seconds S` (per run, default 1),
//! `--quick` (1 run of 0.2 s), `--only NAME` (the workloads whose name starts with NAME,
//! e.g. `--only gears`). Without Mesa's OSMesa, minigl runs alone.

use std::error::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

const WIDTH: usize = 1920;
const HEIGHT: usize = 1080;
/// The workloads of `bench.c` and their frame sizes: `WIDTH`×`HEIGHT` but for the gears,
/// measured at glxgears' 300×300 and at 1024×768, from display lists and in immediate
/// mode.
const WORKLOADS: [Workload; 13] = [
    Workload::full("fill"),
    Workload::full("blend"),
    Workload::full("textured"),
    Workload::full("floor"),
    Workload::full("clear"),
    Workload::full("lit"),
    Workload::full("small"),
    Workload::full("lit_elements"),
    Workload::full("small_arrays"),
    Workload::sized("gears", 300, 300),
    Workload::sized("gears_immediate", 300, 300),
    Workload::sized("gears", 1024, 768),
    Workload::sized("gears_immediate", 1024, 768),
];

#[derive(Clone, Copy, PartialEq)]
struct Workload {
    name: &'static str,
    width: usize,
    height: usize,
}

impl Workload {
    const fn full(name: &'static str) -> Self {
        Workload { name, width: WIDTH, height: HEIGHT }
    }

    const fn sized(name: &'static str, width: usize, height: usize) -> Self {
        Workload { name, width, height }
    }

    /// The name, with the size when it is not the default one.
    fn label(&self) -> String {
        if (self.width, self.height) == (WIDTH, HEIGHT) {
            self.name.to_string()
        } else {
            format!("{} {}x{}", self.name, self.width, self.height)
        }
    }
}
/// Bytes a clear writes per pixel: RGBA8 colour and packed 24-bit depth + 8-bit stencil.
const CLEAR_BYTES_PER_PIXEL: f64 = 8.0;
/// Images agree when at most this share of pixels has a channel off by more than 2.
const AGREEMENT_TOLERANCE: u8 = 2;
const MAX_MISMATCH_SHARE: f64 = 0.005;

type Result<T> = std::result::Result<T, Box<dyn Error>>;

#[derive(Clone, Copy, PartialEq)]
enum Library {
    Minigl,
    Llvmpipe,
}

impl Library {
    fn name(self) -> &'static str {
        match self {
            Library::Minigl => "minigl",
            Library::Llvmpipe => "llvmpipe",
        }
    }
}

#[derive(Clone, Copy)]
enum Threads {
    One,
    Default,
}

impl Threads {
    fn name(self) -> &'static str {
        match self {
            Threads::One => "1",
            Threads::Default => "default",
        }
    }

    /// Sets or clears each library's thread-count variable for a run.
    fn apply(self, library: Library, command: &mut Command) {
        command.env_remove("MINIGL_THREADS").env_remove("LP_NUM_THREADS");
        match (self, library) {
            (Threads::One, Library::Minigl) => command.env("MINIGL_THREADS", "1"),
            // 0 rasterizer threads: llvmpipe renders on the calling thread.
            (Threads::One, Library::Llvmpipe) => command.env("LP_NUM_THREADS", "0"),
            (Threads::Default, _) => command,
        };
        if library == Library::Llvmpipe {
            // OSMesa picks its gallium driver from this; softpipe would be another match.
            command.env("GALLIUM_DRIVER", "llvmpipe");
        }
    }
}

struct Options {
    runs: usize,
    seconds: f64,
    /// `--only NAME`: the workloads whose name starts with NAME (all without it).
    only: Option<String>,
}

fn parse_options() -> Result<Options> {
    let (mut runs, mut seconds, mut quick, mut only) = (None, None, false, None);
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--runs" => runs = Some(args.next().ok_or("--runs needs a number")?.parse::<usize>()?),
            "--seconds" => seconds = Some(args.next().ok_or("--seconds needs a number")?.parse::<f64>()?),
            "--quick" => quick = true,
            "--only" => only = Some(args.next().ok_or("--only needs a workload name")?),
            "--help" | "-h" => {
                println!(
                    "usage: cargo run --release --example osmesa_bench -- [--runs N] [--seconds S] [--quick] \
                     [--only NAME]"
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other:?} (try --help)").into()),
        }
    }
    let runs = runs.unwrap_or(if quick { 1 } else { 5 }).max(1);
    let seconds = seconds.unwrap_or(if quick { 0.2 } else { 1.0 });
    Ok(Options { runs, seconds, only })
}

/// One run's machine-readable lines from `bench.c`.
struct Sample {
    rate: f64,
    unit: String,
    rss_kb: f64,
    renderer: String,
}

fn parse_sample(stdout: &str) -> Option<Sample> {
    let rate_line = stdout.lines().find(|line| line.starts_with("rate "))?;
    let fields: Vec<&str> = rate_line.split_whitespace().collect();
    let value_after = |key: &str| fields.iter().position(|f| *f == key).and_then(|i| fields.get(i + 1));
    let renderer = stdout.lines().find_map(|line| line.strip_prefix("renderer ")).unwrap_or("unknown");
    Some(Sample {
        rate: value_after("rate")?.parse().ok()?,
        unit: fields.get(2)?.to_string(),
        rss_kb: value_after("rss_kb")?.parse().ok()?,
        renderer: renderer.to_string(),
    })
}

/// Runs one benchmark process; its parsed sample, or the reason it failed.
fn run_bench(mut command: Command) -> std::result::Result<Sample, String> {
    let output = command.output().map_err(|e| format!("cannot start: {e}"))?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    if !output.status.success() {
        return Err(format!("{}: {}", output.status, String::from_utf8_lossy(&output.stderr).trim()));
    }
    parse_sample(&stdout).ok_or_else(|| format!("no rate line in {stdout:?}"))
}

fn median(values: &mut [f64]) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    values.sort_by(f64::total_cmp);
    let mid = values.len() / 2;
    Some(if values.len() % 2 == 1 { values[mid] } else { (values[mid - 1] + values[mid]) / 2.0 })
}

/// The directory cargo builds into: this example runs as `<target>/<profile>/examples/…`.
fn target_dir() -> Result<PathBuf> {
    let exe = std::env::current_exe()?;
    let dir = exe.ancestors().nth(3).ok_or("unexpected example location")?;
    Ok(dir.to_path_buf())
}

fn build_libminigl(repo: &Path, target: &Path) -> Result<PathBuf> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    eprintln!("building libminigl: cargo build --release -p minigl-capi");
    let status = Command::new(cargo)
        .args(["build", "--release", "-p", "minigl-capi", "--manifest-path"])
        .arg(repo.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(target)
        .status()?;
    if !status.success() {
        return Err("cargo build --release -p minigl-capi failed".into());
    }
    let library = target.join("release").join("libminigl.so");
    if !library.exists() {
        return Err(format!("{} missing after the build", library.display()).into());
    }
    Ok(library)
}

/// A folder holding only `libminigl.so` and its soname link, for `-L`/rpath: linking
/// against `target/release` directly could also pick up its `libminigl.a`.
fn private_library_dir(library: &Path, work: &Path) -> Result<PathBuf> {
    let dir = work.join("lib");
    std::fs::create_dir_all(&dir)?;
    let library = library.canonicalize()?;
    for name in ["libminigl.so", "libminigl.so.0"] {
        let link = dir.join(name);
        if std::fs::symlink_metadata(&link).is_ok() {
            std::fs::remove_file(&link)?;
        }
        std::os::unix::fs::symlink(&library, &link)?;
    }
    Ok(dir)
}

/// Compiles `bench.c` with the system `cc`; `Err` carries the compiler's message.
fn compile(repo: &Path, output: &Path, link_args: &[String]) -> std::result::Result<(), String> {
    let source = repo.join("examples").join("osmesa_bench").join("bench.c");
    let result = Command::new("cc")
        .args(["-std=c99", "-O2", "-Wall", "-Wextra"])
        .arg("-I")
        .arg(repo.join("include"))
        .arg(&source)
        .arg("-o")
        .arg(output)
        .args(link_args)
        .arg("-lm")
        .output()
        .map_err(|e| format!("cannot run cc: {e}"))?;
    let stderr = String::from_utf8_lossy(&result.stderr);
    if !result.status.success() {
        return Err(stderr.trim().to_string());
    }
    if !stderr.trim().is_empty() {
        eprintln!("cc warnings for {}:\n{}", output.display(), stderr.trim());
    }
    Ok(())
}

/// Mesa's OSMesa link flags, from pkg-config when it knows the package.
fn osmesa_link_args() -> Vec<String> {
    let from_pkg_config = Command::new("pkg-config").args(["--libs", "osmesa"]).output().ok();
    match from_pkg_config {
        Some(output) if output.status.success() => {
            String::from_utf8_lossy(&output.stdout).split_whitespace().map(str::to_string).collect()
        }
        _ => vec!["-lOSMesa".to_string()],
    }
}

/// The share of pixels with a channel differing by more than the tolerance.
fn mismatch_share(a: &[u8], b: &[u8]) -> Option<f64> {
    if a.len() != b.len() || a.is_empty() {
        return None;
    }
    let mismatched = a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > AGREEMENT_TOLERANCE))
        .count();
    Some(mismatched as f64 / (a.len() / 4) as f64)
}

fn cpu_model() -> String {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    cpuinfo
        .lines()
        .find_map(|line| line.strip_prefix("model name").and_then(|rest| rest.split_once(':')))
        .map(|(_, model)| model.trim().to_string())
        .unwrap_or_else(|| "unknown".to_string())
}

/// The measured samples of one workload at one thread setting, per library.
struct Cell {
    workload: Workload,
    threads: Threads,
    samples: Vec<(Library, Vec<Sample>)>,
    failures: Vec<String>,
    mismatch: Option<f64>,
}

impl Cell {
    fn samples_of(&self, library: Library) -> &[Sample] {
        self.samples.iter().find(|(l, _)| *l == library).map(|(_, s)| s.as_slice()).unwrap_or(&[])
    }

    fn median_rate(&self, library: Library) -> Option<f64> {
        median(&mut self.samples_of(library).iter().map(|s| s.rate).collect::<Vec<_>>())
    }

    fn median_rss_mib(&self, library: Library) -> Option<f64> {
        median(&mut self.samples_of(library).iter().map(|s| s.rss_kb / 1024.0).collect::<Vec<_>>())
    }

    fn unit(&self) -> &str {
        self.samples.iter().flat_map(|(_, s)| s.first()).map(|s| s.unit.as_str()).next().unwrap_or("")
    }
}

fn image_path(images: &Path, workload: Workload, threads: Threads, library: Library) -> PathBuf {
    let name = workload.label().replace(' ', "-");
    images.join(format!("{name}-threads_{}-{}.rgba", threads.name(), library.name()))
}

fn main() -> Result<()> {
    let options = parse_options()?;
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = target_dir()?;
    let work = target.join("osmesa_bench");
    let images = work.join("images");
    std::fs::create_dir_all(&images)?;

    let library = build_libminigl(&repo, &target)?;
    let lib_dir = private_library_dir(&library, &work)?;
    let minigl_bench = work.join("bench-minigl");
    let minigl_link =
        [format!("-L{}", lib_dir.display()), "-lminigl".into(), format!("-Wl,-rpath,{}", lib_dir.display())];
    compile(&repo, &minigl_bench, &minigl_link)
        .map_err(|e| format!("compiling bench.c against libminigl:\n{e}"))?;
    let mut binaries = vec![(Library::Minigl, minigl_bench.clone())];
    let llvmpipe_bench = work.join("bench-llvmpipe");
    let mesa_note = match compile(&repo, &llvmpipe_bench, &osmesa_link_args()) {
        Ok(()) => {
            binaries.push((Library::Llvmpipe, llvmpipe_bench));
            None
        }
        Err(message) => {
            eprintln!("Mesa's OSMesa not found (cannot link -lOSMesa): running minigl alone.\n{message}");
            Some(
                "Mesa's OSMesa is not installed (`apt-get install libosmesa6-dev` on Debian): minigl ran alone.",
            )
        }
    };
    let libraries: Vec<Library> = binaries.iter().map(|(l, _)| *l).collect();

    // The machine's write bandwidth, measured by the same compiler and libc.
    eprintln!("measuring memset bandwidth");
    let mut memset_rates = Vec::new();
    for _ in 0..3 {
        let mut command = Command::new(&minigl_bench);
        command.arg("memset").arg(format!("{}", options.seconds.max(0.2)));
        memset_rates.push(run_bench(command).map_err(|e| format!("memset run failed: {e}"))?.rate);
    }
    let memset_gbps = median(&mut memset_rates).unwrap_or(0.0);

    let mut cells = Vec::new();
    for threads in [Threads::One, Threads::Default] {
        let selected =
            WORKLOADS.into_iter().filter(|w| options.only.as_ref().is_none_or(|o| w.name.starts_with(o)));
        for workload in selected {
            eprintln!(
                "{}, threads {}: {} runs each of {}",
                workload.label(),
                threads.name(),
                options.runs,
                libraries_list(&libraries)
            );
            let mut cell = Cell {
                workload,
                threads,
                samples: libraries.iter().map(|l| (*l, Vec::new())).collect(),
                failures: Vec::new(),
                mismatch: None,
            };
            // A failed run must not leave an earlier invocation's image to be compared.
            for library in &libraries {
                let _ = std::fs::remove_file(image_path(&images, workload, threads, *library));
            }
            for _ in 0..options.runs {
                for (index, (library, binary)) in binaries.iter().enumerate() {
                    let mut command = Command::new(binary);
                    command
                        .arg(workload.name)
                        .arg(workload.width.to_string())
                        .arg(workload.height.to_string())
                        .arg(options.seconds.to_string())
                        .arg(image_path(&images, workload, threads, *library));
                    threads.apply(*library, &mut command);
                    match run_bench(command) {
                        Ok(sample) => cell.samples[index].1.push(sample),
                        Err(e) => cell.failures.push(format!(
                            "{} {} threads {}: {e}",
                            library.name(),
                            workload.label(),
                            threads.name()
                        )),
                    }
                }
            }
            if libraries.len() == 2 {
                let read = |library| {
                    std::fs::read(image_path(&images, workload, threads, library)).unwrap_or_default()
                };
                cell.mismatch = mismatch_share(&read(Library::Minigl), &read(Library::Llvmpipe));
            }
            cells.push(cell);
        }
    }

    let report = render_report(&options, &cells, &libraries, memset_gbps, mesa_note, &images);
    print!("{report}");
    std::fs::write(work.join("results.md"), &report)?;
    eprintln!("written to {}", work.join("results.md").display());
    Ok(())
}

/// A rate with three significant digits (at least), so 0.123 and 1234 both read well.
fn three_digits(value: f64) -> String {
    let decimals = if value >= 100.0 {
        0
    } else if value >= 10.0 {
        1
    } else if value >= 1.0 {
        2
    } else {
        3
    };
    format!("{value:.decimals$}")
}

fn libraries_list(libraries: &[Library]) -> String {
    libraries.iter().map(|l| l.name()).collect::<Vec<_>>().join(" and ")
}

fn render_report(
    options: &Options,
    cells: &[Cell],
    libraries: &[Library],
    memset_gbps: f64,
    mesa_note: Option<&str>,
    images: &Path,
) -> String {
    let mut out = String::new();
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let renderer = |library: Library| {
        cells
            .iter()
            .flat_map(|c| c.samples_of(library).first())
            .map(|s| s.renderer.clone())
            .next()
            .unwrap_or_else(|| "not run".into())
    };
    let _ = writeln!(
        out,
        "Machine: {}, {cores} cores; memset bandwidth {memset_gbps:.2} GB/s (one thread, 64 MiB).",
        cpu_model()
    );
    for library in libraries {
        let _ = writeln!(out, "{}: GL_RENDERER \"{}\".", library.name(), renderer(*library));
    }
    let _ = writeln!(
        out,
        "{WIDTH}x{HEIGHT} (where the workload names no size) RGBA8, depth 24, stencil 8; median of {} runs of {} s per library, alternating; \
         threads \"1\" is MINIGL_THREADS=1 / LP_NUM_THREADS=0, \"default\" sets neither.",
        options.runs, options.seconds
    );
    if let Some(note) = mesa_note {
        let _ = writeln!(out, "{note}");
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "| workload | threads | minigl | llvmpipe | minigl/llvmpipe | images agree | minigl peak RSS | llvmpipe peak RSS |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for cell in cells {
        let rate = |library| match cell.median_rate(library) {
            Some(rate) => format!("{} {}", three_digits(rate), cell.unit()),
            None if libraries.contains(&library) => "failed".into(),
            None => "—".into(),
        };
        let rss = |library| cell.median_rss_mib(library).map_or("—".into(), |mib| format!("{mib:.0} MiB"));
        let ratio = match (cell.median_rate(Library::Minigl), cell.median_rate(Library::Llvmpipe)) {
            (Some(a), Some(b)) if b > 0.0 => format!("{:.2}", a / b),
            _ => "—".into(),
        };
        let agree = match cell.mismatch {
            Some(0.0) => "yes".to_string(),
            Some(share) if share <= MAX_MISMATCH_SHARE => format!("yes ({:.3} % differ)", share * 100.0),
            Some(share) => format!("no ({:.2} % differ)", share * 100.0),
            None => "—".into(),
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {ratio} | {agree} | {} | {} |",
            cell.workload.label(),
            cell.threads.name(),
            rate(Library::Minigl),
            rate(Library::Llvmpipe),
            rss(Library::Minigl),
            rss(Library::Llvmpipe)
        );
    }
    let _ = writeln!(out);
    for cell in cells.iter().filter(|c| c.workload.name == "clear") {
        let shares: Vec<String> = libraries
            .iter()
            .filter_map(|library| {
                let gbps = cell.median_rate(*library)? * 1e6 * CLEAR_BYTES_PER_PIXEL / 1e9;
                Some(format!(
                    "{} {gbps:.2} GB/s ({:.0} % of memset)",
                    library.name(),
                    100.0 * gbps / memset_gbps
                ))
            })
            .collect();
        let _ = writeln!(
            out,
            "Clear at threads {}: {} (8 bytes per pixel).",
            cell.threads.name(),
            shares.join(", ")
        );
    }
    // minigl promises the same pixels at any thread count; say so when that fails.
    for workload in WORKLOADS {
        let read = |threads| std::fs::read(image_path(images, workload, threads, Library::Minigl)).ok();
        let (one, default) = (read(Threads::One), read(Threads::Default));
        if one.is_some() && default.is_some() && one != default {
            let label = workload.label();
            let _ = writeln!(out, "Note: minigl's {label} image differs between 1 and default threads.");
        }
    }
    for failure in cells.iter().flat_map(|c| &c.failures) {
        let _ = writeln!(out, "Failed run: {failure}");
    }
    out
}
