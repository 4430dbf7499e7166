//! The paper's whole workflow for topology C (Coleman et al. 2017 (slotted six-bar)).
//!
//! `cargo run --release --example coleman_pareto [-- --quick] [--out DIR]` writes JSON,
//! CSV, SVG figures and `report.md` under `results/coleman_pareto/`; a killed run
//! resumes from its checkpoints.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    flapmech::cli::run_topology_example("coleman_pareto", flapmech::topology::Topology::C)?;
    Ok(())
}
