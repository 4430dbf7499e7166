//! A user mechanism file through the whole workflow.
//!
//! `cargo run --release --example custom_mechanism [-- --quick] [--out DIR] [--fresh] [--file PATH]`
//!
//! The file (TOML or JSON) holds a linkage-fem mechanism plus the list of
//! nodes whose coordinates are design variables; see `flapmech::custom`.
//! The default file is `examples/data/six_bar.toml`.

use std::sync::Arc;

use flapmech::FlapError;
use flapmech::custom::CustomTopology;
use flapmech::output::RunDir;
use flapmech::workflow::Workflow;
use flapmech_app::cli::{Command, RunArgs};
use flapmech_app::report::write_report;
use flapmech_app::run_workflow;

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
    let workflow = Workflow::new(
        Arc::new(topo),
        "reference design",
        &nominal,
        region,
        &config,
    );
    let r = run_workflow(workflow, &dir)?;
    // The report as written, with the figures it drew.
    println!("{}", write_report(&dir, &r)?);
    println!("results in {}", dir.path().display());
    Ok(())
}
