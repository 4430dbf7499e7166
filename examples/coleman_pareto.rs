//! The paper's whole workflow for topology C (Coleman et al. 2017 (slotted six-bar)).
//!
//! `cargo run --release --example coleman_pareto [-- --quick] [--out DIR] [--fresh]` writes JSON,
//! CSV, SVG figures and `report.md` under `results/coleman_pareto/`; a killed run
//! resumes from its checkpoints.

fn main() -> std::process::ExitCode {
    flapmech_app::cli::run_topology_example(
        "coleman_pareto",
        "The paper's whole workflow for the Coleman et al. slotted six-bar (topology C).",
        flapmech::topology::Topology::C,
    )
}
