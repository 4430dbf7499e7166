//! The main job: the paper's whole workflow for topology D (Deng et al. 2021).
//!
//! `cargo run --release --example deng_pareto [-- --quick] [--out DIR] [--fresh]`
//! writes JSON, CSV, SVG figures and `report.md` under `results/deng_pareto/`.
//! A killed run resumes from its checkpoints when started again.

fn main() -> std::process::ExitCode {
    flapmech_app::cli::run_topology_example(
        "deng_pareto",
        "The paper's whole workflow for the Deng et al. six-bar (topology D): baseline, FTI seeding, lift/power Pareto search, 120 gf rescaling, Sobol tolerance study, robust selection, ±0.15 mm re-check.",
        flapmech::topology::Topology::D,
    )
}
