//! A user mechanism file through the whole workflow.
//!
//! `cargo run --release --example custom_mechanism [-- --quick] [--out DIR] [--file PATH]`
//!
//! The file (TOML or JSON) holds a linkage-fem mechanism plus the list of
//! nodes whose coordinates are design variables; see `flapmech::custom`.
//! The default file is `examples/data/six_bar.toml`.

use std::path::PathBuf;
use std::sync::Arc;

use flapmech::cli::RunArgs;
use flapmech::custom::CustomTopology;
use flapmech::output::RunDir;
use flapmech::report::{markdown, write_report};
use flapmech::workflow::{WorkflowConfig, run_space};

fn main() {
    if let Err(e) = real_main() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn real_main() -> Result<(), flapmech::FlapError> {
    // `--file PATH` is this example's own option; the rest are the common ones.
    let mut file = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/data/six_bar.toml"
    ));
    let mut rest = Vec::new();
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        if a == "--file" {
            file = it
                .next()
                .map(PathBuf::from)
                .ok_or_else(|| flapmech::FlapError::Usage("--file needs a path".into()))?;
        } else {
            rest.push(a);
        }
    }
    let args = RunArgs::parse("custom_mechanism", rest)?;
    let topo = CustomTopology::load(&file)?;
    let config = if args.quick {
        WorkflowConfig::quick()
    } else {
        WorkflowConfig::paper()
    };
    let dir = RunDir::create(&args.out)?;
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
    write_report(&dir, &r)?;
    println!("{}", markdown(&r));
    println!("results in {}", dir.path().display());
    Ok(())
}
