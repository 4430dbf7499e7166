//! The main job: the paper's whole workflow for topology D (Deng et al. 2021).
//!
//! `cargo run --release --example deng_pareto [-- --quick] [--out DIR]`
//! writes JSON, CSV, SVG figures and `report.md` under `results/deng_pareto/`.
//! A killed run resumes from its checkpoints when started again.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    flapmech::cli::run_topology_example("deng_pareto", flapmech::topology::Topology::D)?;
    Ok(())
}
