//! The workflow stage by stage, with your own observer: the reference
//! design, the FTI seeds and the Pareto search's front of topology D, then
//! a stop before the tolerance studies. Every stage resumes from its
//! checkpoint in the directory, as in the full run.
//!
//! `cargo run --release --example staged_workflow [-- --out DIR]`

use flapmech::observe::{Observer, StageObserver};
use flapmech::output::RunDir;
use flapmech::prelude::*;
use flapmech::workflow::stages::{BaselineStage, Context, FrontStage, SearchStage, SeedStage};

/// Prints one line when a stage starts and one when it ends.
struct Lines;
struct Line(String);
impl StageObserver for Line {
    fn finish(&self) {
        println!("  {} done", self.0);
    }
}
impl Observer for Lines {
    fn stage(&self, name: &str, len: u64) -> Box<dyn StageObserver> {
        println!("  {name}: {len} evaluations");
        Box::new(Line(name.to_string()))
    }
}

fn main() -> Result<(), FlapError> {
    let out = std::env::args().skip_while(|a| a != "--out").nth(1);
    let dir = RunDir::create(out.unwrap_or_else(|| "results/staged_workflow".into()))?;
    let mut config = WorkflowConfig::quick();
    config.progress = false;
    let workflow = Workflow::for_topology(Topology::D, &config).observer(&Lines);
    // Settings checked and evaluators made before anything is written.
    let plan = workflow.plan()?;
    dir.claim(&workflow.fingerprint())?;
    let mut ctx = Context::new(&dir, &Lines)?;
    let base = ctx.run(&plan, BaselineStage)?;
    println!(
        "baseline: C̄_L {:.3}, {:.2} W at 120 gf",
        base.c_l, base.target_power_w
    );
    let seeds = ctx.run(&plan, SeedStage { base: &base })?;
    println!("{} feasible seeds", seeds.len());
    let tally = Default::default();
    let search = SearchStage {
        base: &base,
        seeds: &seeds,
        tally,
    };
    let found = ctx.run(&plan, search)?;
    let reference = plan.reference(&base);
    let front = ctx.run(&plan, FrontStage { found, reference })?;
    for d in &front {
        println!(
            "  #{:<2} φ0 {:5.1}°  saving {:+5.2} %  torque {:+6.1} %",
            d.index.unwrap_or(0),
            d.phi0_deg,
            d.power_saving_pct,
            d.torque_change_pct
        );
    }
    Ok(())
}
