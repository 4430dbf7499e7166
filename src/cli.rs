//! Command-line options shared by the examples.

use std::path::PathBuf;

use crate::error::FlapError;

/// Options every example understands: `--out DIR` and `--quick`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunArgs {
    /// Directory that receives every output file of the run.
    pub out: PathBuf,
    /// Small budgets: the same code path as the full run, finished in well under a minute.
    pub quick: bool,
}

impl RunArgs {
    /// Parses the process arguments; `name` sets the default `results/<name>/`.
    pub fn from_env(name: &str) -> Result<Self, FlapError> {
        Self::parse(name, std::env::args().skip(1))
    }

    /// Parses an explicit argument list (without the program name).
    pub fn parse<I, S>(name: &str, args: I) -> Result<Self, FlapError>
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        let mut out = PathBuf::from("results").join(name);
        let mut quick = false;
        let mut it = args.into_iter().map(Into::into);
        while let Some(arg) = it.next() {
            match arg.as_str() {
                "--quick" => quick = true,
                "--out" => {
                    let dir = it.next().ok_or_else(|| {
                        FlapError::Usage("--out needs a directory argument".into())
                    })?;
                    out = PathBuf::from(dir);
                }
                other => {
                    if let Some(dir) = other.strip_prefix("--out=") {
                        out = PathBuf::from(dir);
                    } else {
                        return Err(FlapError::Usage(format!(
                            "unknown argument `{other}` (expected --out DIR and/or --quick)"
                        )));
                    }
                }
            }
        }
        Ok(Self { out, quick })
    }
}

/// Runs the whole workflow for one topology as an example program does:
/// parses `--out`/`--quick`, runs (or resumes), writes the report and prints
/// a summary.
pub fn run_topology_example(
    name: &str,
    topology: crate::topology::Topology,
) -> Result<crate::workflow::WorkflowResult, FlapError> {
    let args = RunArgs::from_env(name)?;
    let config = if args.quick {
        crate::workflow::WorkflowConfig::quick()
    } else {
        crate::workflow::WorkflowConfig::paper()
    };
    let dir = crate::output::RunDir::create(&args.out)?;
    let start = std::time::Instant::now();
    let result = crate::workflow::run(topology, &config, &dir)?;
    crate::report::write_report(&dir, &result)?;
    println!("{}", crate::report::markdown(&result));
    println!(
        "finished in {:.1} s; results in {}",
        start.elapsed().as_secs_f64(),
        dir.path().display()
    );
    Ok(result)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_flags() {
        let a = RunArgs::parse("deng", Vec::<String>::new()).unwrap();
        assert_eq!(a.out, PathBuf::from("results/deng"));
        assert!(!a.quick);
        let b = RunArgs::parse("deng", ["--quick", "--out", "/tmp/x"]).unwrap();
        assert_eq!(b.out, PathBuf::from("/tmp/x"));
        assert!(b.quick);
        let c = RunArgs::parse("deng", ["--out=/tmp/y"]).unwrap();
        assert_eq!(c.out, PathBuf::from("/tmp/y"));
    }

    #[test]
    fn bad_arguments_are_usage_errors() {
        assert!(matches!(
            RunArgs::parse("d", ["--out"]),
            Err(FlapError::Usage(_))
        ));
        assert!(matches!(
            RunArgs::parse("d", ["--fast"]),
            Err(FlapError::Usage(_))
        ));
    }
}
