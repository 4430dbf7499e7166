//! A user mechanism file through the whole workflow.
//!
//! `cargo run --release --example custom_mechanism [-- --quick] [--out DIR] [--fresh] [--file PATH]`
//!
//! The file (TOML or JSON) holds a linkage-fem mechanism plus the list of
//! nodes whose coordinates are design variables; see `flapmech::custom`.
//! The default file is `examples/data/six_bar.toml`.

use std::sync::Arc;

use flapmech::FlapError;
use flapmech::cli::{Command, RunArgs};
use flapmech::custom::CustomTopology;
use flapmech::output::RunDir;
use flapmech::report::write_report;
use flapmech::workflow::run_space;

fn main() -> std::process::ExitCode {
    Command::new(
        "custom_mechanism",
        "Runs the whole workflow on a user mechanism file (a linkage-fem mechanism plus its design nodes).",
    )
    .with_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/data/six_bar.toml"
    ))
    .main(run)
}

fn run(args: RunArgs) -> Result<(), FlapError> {
    let file = args
        .file
        .clone()
        .ok_or_else(|| FlapError::Usage("--file needs a path".into()))?;
    let topo = CustomTopology::load(&file)?;
    let config = args.workflow_config();
    let dir = RunDir::create(&args.out)?.fresh(args.fresh);
    let nominal = topo.nominal_layout();
    let region = topo.region();
    let r = run_space(
        Arc::new(topo),
        "reference design",
        &nominal,
        region,
        &config,
        &dir,
    )?;
    // The report as written, with the figures it drew.
    println!("{}", write_report(&dir, &r)?);
    println!("results in {}", dir.path().display());
    Ok(())
}
