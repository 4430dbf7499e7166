//! The robofly wing on Dickinson et al.'s (1999) hover kinematics with the
//! three rotation timings: cycle means and time per cycle.
//!
//! `cargo run --release -p uvlm3d --example fruit_fly_hover -- [cycles]`

mod common;

use std::process::ExitCode;

use uvlm3d::{Flapping, Rotation, SolverConfig, Wing, solve};

const USAGE: &str = "\
Usage: fruit_fly_hover [CYCLES]

The robofly wing on Dickinson et al.'s (1999) hover kinematics with advanced,
symmetric and delayed rotation (paper mesh 9 x 15, Re 136): the (C_L, C_D)
means of every whole period and the time per period.

Arguments:
  CYCLES      number of periods to run, a positive number (default 3)

Options:
  -h, --help  print this help and exit";

fn main() -> ExitCode {
    common::main("fruit_fly_hover", USAGE, ("CYCLES", 3.0, &[]), |a| {
        run(a.value)
    })
}

fn run(cycles: f64) -> Result<(), uvlm3d::Uvlm3dError> {
    let wing = Wing::robofly();
    let geometry = wing.resolve()?;
    for rotation in [Rotation::Advanced, Rotation::Symmetric, Rotation::Delayed] {
        // U_ref = mean stroke speed at r2 = 1: T = 2 Φ r2.
        let amplitude = Flapping::fruit_fly(1.0, rotation).stroke_amplitude();
        let period = 2.0 * amplitude * geometry.r2();
        let kin = Flapping::fruit_fly(period, rotation);
        let cfg = SolverConfig::default()
            .with_cycles(cycles)
            .with_reynolds(136.0);
        let start = std::time::Instant::now();
        let sol = solve(&wing, &kin, &cfg)?;
        let elapsed = start.elapsed().as_secs_f64();
        let means: Vec<String> = (0..cycles as usize)
            .filter_map(|k| sol.cycle_means(k))
            .map(|m| format!("({:.3}, {:.3})", m.c_l, m.c_d))
            .collect();
        println!(
            "{rotation:?}: T = {period:.3}, (C_L, C_D) per cycle {}; {:.2} s per cycle",
            means.join(" "),
            elapsed / cycles
        );
    }
    Ok(())
}
