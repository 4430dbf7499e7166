//! Command-line handling shared by the examples: `-h`/`--help` prints the
//! usage and exits 0, a bad argument prints one line on stderr and exits 2,
//! an error of the run prints one line and exits 1.
#![allow(dead_code)] // not every example reads the flags

use std::process::ExitCode;

/// An example's arguments: one optional positive number and named flags.
pub(crate) struct Args {
    /// The number, or the default.
    pub(crate) value: f64,
    /// The flags given, in order.
    pub(crate) flags: Vec<String>,
}

/// Parses `args` as at most one positive number `name` (default `default`)
/// and any of `flags`; `Ok(None)` asks for the help text.
pub(crate) fn parse(
    args: &[String],
    name: &str,
    default: f64,
    flags: &[&str],
) -> Result<Option<Args>, String> {
    let mut value = None;
    let mut given = Vec::new();
    for a in args {
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            f if flags.contains(&f) && !given.iter().any(|g| g == f) => given.push(f.to_string()),
            s if value.is_none() => {
                let v: f64 = s
                    .parse()
                    .map_err(|_| format!("{name} must be a number, got '{s}'"))?;
                if !(v.is_finite() && v > 0.0) {
                    return Err(format!("{name} must be positive, got '{s}'"));
                }
                value = Some(v);
            }
            s => return Err(format!("unexpected argument '{s}'")),
        }
    }
    Ok(Some(Args {
        value: value.unwrap_or(default),
        flags: given,
    }))
}

/// Parses the process's arguments with [`parse`] and runs `run` on them.
pub(crate) fn main<E: std::fmt::Display>(
    example: &str,
    usage: &str,
    (name, default, flags): (&str, f64, &[&str]),
    run: impl FnOnce(Args) -> Result<(), E>,
) -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match parse(&args, name, default, flags) {
        Ok(Some(a)) => match run(a) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("{example}: {e}");
                ExitCode::FAILURE
            }
        },
        Ok(None) => {
            println!("{usage}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{example}: {e} (try --help)");
            ExitCode::from(2)
        }
    }
}
