//! The robofly wing revolving at constant angle of attack against the
//! robofly's steady force fits (Dickinson et al. 1999).
//!
//! `cargo run --release -p uvlm3d --example revolving -- [dt]`

mod common;

use std::process::ExitCode;

use uvlm3d::{Revolving, SolverConfig, WakeLimit, Wing, solve};

const USAGE: &str = "\
Usage: revolving [DT]

The robofly wing revolving at constant angle of attack (5-60 deg, Re 136)
against Dickinson et al.'s (1999) steady force fits, sampled 90 and 170 deg
into the revolution.

Arguments:
  DT          non-dimensional time step, a positive number (default 0.1)

Options:
  -h, --help  print this help and exit";

fn main() -> ExitCode {
    common::main("revolving", USAGE, ("DT", 0.1, &[]), |a| run(a.value))
}

fn run(dt: f64) -> Result<(), uvlm3d::Uvlm3dError> {
    let wing = Wing::robofly();
    let g = wing.resolve()?;
    let r2 = g.r2();
    println!(
        "robofly: R²/S = {:.3}, r2 = {:.3} c, one revolution = {:.1} c of travel at r2",
        g.aspect_ratio(),
        r2,
        std::f64::consts::TAU * r2
    );
    // Sampled 170° in (the test and docs/validation.md use the same point).
    println!("alpha  C_L(90°) C_D(90°) C_L(170°) C_D(170°)  fit C_L  fit C_D");
    for deg in [5.0f64, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0] {
        let motion = Revolving::unit_speed_at(r2, deg.to_radians(), 1.0);
        let t_end = 1.0 + std::f64::consts::PI * r2; // half a revolution
        let cfg = SolverConfig::default()
            .with_time(dt, t_end)
            .with_reynolds(136.0)
            .with_wake_limit(WakeLimit::Unlimited);
        let sol = solve(&wing, &motion, &cfg)?;
        let h = &sol.history;
        let at = |phi_deg: f64| {
            let t = 0.5 + phi_deg.to_radians() * r2;
            let k = ((t / sol.dt).round() as usize).min(h.t.len() - 1);
            (h.c_l[k], h.c_d[k])
        };
        let (l90, d90) = at(90.0);
        let (l170, d170) = at(170.0);
        let fl = 0.225 + 1.58 * (2.13 * deg - 7.20).to_radians().sin();
        let fd = 1.92 - 1.55 * (2.04 * deg - 9.82).to_radians().cos();
        println!("{deg:4.0}   {l90:7.3}  {d90:7.3}  {l170:7.3}  {d170:7.3}   {fl:6.3}  {fd:6.3}");
    }
    Ok(())
}
