//! Convergence of the fruit-fly hover means in the lattice size and the
//! time step (the paper's supplement S2 study on a reduced grid).
//!
//! `cargo run --release -p uvlm3d --example convergence -- [cycles] [wake]`
//! (`wake`: the wake-limit table instead, at the paper's mesh)

mod common;

use std::process::ExitCode;

use uvlm3d::{Flapping, Rotation, SolverConfig, WakeLimit, Wing, solve};

const USAGE: &str = "\
Usage: convergence [CYCLES] [wake]

Convergence of the robofly hover means (symmetric rotation, Re 136) in the
lattice size and the time step; with `wake`, the wake-limit table at the
paper's mesh instead. Means are over the last period.

Arguments:
  CYCLES      number of periods to run, a positive number (default 2)
  wake        print the wake-limit table instead of the lattice table

Options:
  -h, --help  print this help and exit";

fn main() -> ExitCode {
    common::main("convergence", USAGE, ("CYCLES", 2.0, &["wake"]), |a| {
        run(a.value, a.flags.iter().any(|f| f == "wake"))
    })
}

fn run(cycles: f64, wake: bool) -> Result<(), Box<dyn std::error::Error>> {
    let wing = Wing::robofly();
    let r2 = wing.resolve()?.r2();
    let amp = Flapping::fruit_fly(1.0, Rotation::Symmetric).stroke_amplitude();
    let kin = Flapping::fruit_fly(2.0 * amp * r2, Rotation::Symmetric);
    if wake {
        println!("wake kept (periods)  coarsened after   C_L(last)  C_D(last)  s/period");
        for (keep, coarse) in [
            (0.5, None),
            (1.0, None),
            (1.5, None),
            (3.0, None),
            (1.5, Some(0.5)),
            (3.0, Some(0.5)),
        ] {
            let mut cfg = SolverConfig::default()
                .with_cycles(cycles)
                .with_reynolds(136.0)
                .with_wake_limit(WakeLimit::Cycles(keep));
            if let Some(age) = coarse {
                cfg = cfg.with_wake_coarsening(age);
            }
            let start = std::time::Instant::now();
            let sol = solve(&wing, &kin, &cfg)?;
            let s = start.elapsed().as_secs_f64() / cycles;
            let mm = sol.means().ok_or("no whole period")?;
            println!(
                "{keep:8.1}              {:9.4}  {:9.4}  {s:8.2}",
                mm.c_l, mm.c_d
            );
        }
        return Ok(());
    }
    println!("M   N  steps/T   C_L(last)  C_D(last)  s/period");
    for (m, n) in [(6, 10), (9, 15), (12, 20), (15, 25)] {
        for steps in [50, 100, 200] {
            let cfg = SolverConfig::default()
                .with_lattice(m, n)
                .with_steps_per_cycle(steps)
                .with_cycles(cycles)
                .with_reynolds(136.0);
            let start = std::time::Instant::now();
            let sol = solve(&wing, &kin, &cfg)?;
            let s = start.elapsed().as_secs_f64() / cycles;
            let mm = sol.means().ok_or("no whole period")?;
            println!(
                "{m:2} {n:3} {steps:6}   {:9.4}  {:9.4}  {s:8.2}",
                mm.c_l, mm.c_d
            );
        }
    }
    Ok(())
}
