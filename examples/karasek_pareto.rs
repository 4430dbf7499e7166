//! The paper's whole workflow for topology K (Karásek et al. 2014 (Colibri crank-slider)).
//!
//! `cargo run --release --example karasek_pareto [-- --quick] [--out DIR] [--fresh]` writes JSON,
//! CSV, SVG figures and `report.md` under `results/karasek_pareto/`; a killed run
//! resumes from its checkpoints.

fn main() -> std::process::ExitCode {
    flapmech_app::cli::run_topology_example(
        "karasek_pareto",
        "The paper's whole workflow for the Karásek et al. crank-slider (topology K).",
        flapmech::topology::Topology::K,
    )
}
