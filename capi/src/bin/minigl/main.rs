//! `minigl`, the command-line tool shipped with libminigl: `minigl info` prints what the
//! library answers (strings and limits, as glxinfo would), `minigl install PREFIX` puts the
//! library, headers, pkg-config file and the tool under a prefix, and `minigl dropin DIR`
//! makes a directory of Mesa's library names (libOSMesa.so.8, libGL.so.1, …) resolving to
//! libminigl, for unchanged programs run with `LD_LIBRARY_PATH=DIR`.
//!
//! Arguments are parsed by hand (std only). Exit codes: 0 success, 1 the command failed
//! (a message on stderr, never a panic), 2 a usage error.

mod dropin;
mod files;
mod info;
mod install;

use std::ffi::OsString;
use std::process::ExitCode;

const USAGE: &str = "\
usage: minigl <command> [options] [arguments]

commands:
  info            print vendor, renderer, version, extensions and limits of minigl
  install PREFIX  install libminigl, its headers, minigl.pc and this tool under PREFIX
  dropin DIR      fill DIR with libOSMesa.so(.8) and libGL.so(.1) names for libminigl,
                  for unchanged programs run with LD_LIBRARY_PATH=DIR
  help [COMMAND]  this text, or a command's

`minigl COMMAND --help` describes each command. Exit status: 0 success, 1 failure,
2 usage error.
";

/// A failed command: what to print, and the exit code.
#[derive(Debug)]
pub enum Failure {
    /// Wrong arguments: the message, then a hint to `--help`; exit code 2.
    Usage { command: &'static str, message: String },
    /// The command could not do its work; exit code 1.
    Error(String),
}

impl Failure {
    pub fn usage(command: &'static str, message: impl Into<String>) -> Self {
        Failure::Usage { command, message: message.into() }
    }
}

/// The arguments of one command, split into flags and positional arguments as they come:
/// each command takes what it knows and rejects the rest.
pub struct Args {
    command: &'static str,
    rest: std::vec::IntoIter<OsString>,
}

/// One parsed argument.
pub enum Arg {
    Help,
    /// `--name` or `--name=value` (the value kept for options that take one).
    Flag(String, Option<OsString>),
    Positional(OsString),
}

impl Args {
    pub fn next_arg(&mut self) -> Option<Arg> {
        let arg = self.rest.next()?;
        let Some(text) = arg.to_str() else { return Some(Arg::Positional(arg)) };
        if text == "-h" || text == "--help" {
            return Some(Arg::Help);
        }
        if text == "--" {
            // Everything after `--` is positional (a prefix named `--copy`, say).
            return self.rest.next().map(Arg::Positional);
        }
        if let Some(flag) = text.strip_prefix("--") {
            return Some(match flag.split_once('=') {
                Some((name, value)) => Arg::Flag(name.to_string(), Some(value.into())),
                None => Arg::Flag(flag.to_string(), None),
            });
        }
        if text.starts_with('-') && text.len() > 1 {
            return Some(Arg::Flag(text.to_string(), None));
        }
        Some(Arg::Positional(arg))
    }

    /// The value of an option given as `--name VALUE` or `--name=VALUE`.
    pub fn value(&mut self, name: &str, inline: Option<OsString>) -> Result<OsString, Failure> {
        inline
            .or_else(|| self.rest.next())
            .ok_or_else(|| Failure::usage(self.command, format!("--{name} needs a value")))
    }

    pub fn unknown(&self, flag: &str) -> Failure {
        let dashes = if flag.starts_with('-') { "" } else { "--" };
        Failure::usage(self.command, format!("unknown option {dashes}{flag}"))
    }
}

fn main() -> ExitCode {
    let mut argv = std::env::args_os().skip(1);
    let Some(command) = argv.next() else {
        eprint!("{USAGE}");
        return ExitCode::from(2);
    };
    let rest: Vec<OsString> = argv.collect();
    let result = match command.to_str().unwrap_or("") {
        "info" => info::run(Args { command: "info", rest: rest.into_iter() }),
        "install" => install::run(Args { command: "install", rest: rest.into_iter() }),
        "dropin" => dropin::run(Args { command: "dropin", rest: rest.into_iter() }),
        "help" | "-h" | "--help" => help(rest),
        "-V" | "--version" => {
            println!("minigl {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        other => {
            eprint!("minigl: unknown command {other:?}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage { command, message }) => {
            eprintln!("minigl {command}: {message}\nTry 'minigl {command} --help'.");
            ExitCode::from(2)
        }
        Err(Failure::Error(message)) => {
            eprintln!("minigl: {message}");
            ExitCode::from(1)
        }
    }
}

fn help(rest: Vec<OsString>) -> Result<(), Failure> {
    match rest.first().and_then(|c| c.to_str()) {
        None => print!("{USAGE}"),
        Some("info") => print!("{}", info::HELP),
        Some("install") => print!("{}", install::HELP),
        Some("dropin") => print!("{}", dropin::HELP),
        Some(other) => return Err(Failure::usage("help", format!("unknown command {other:?}"))),
    }
    Ok(())
}
