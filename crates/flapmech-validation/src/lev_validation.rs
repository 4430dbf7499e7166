//! Validation of uvlm2d's leading-edge vortex shedding (LESP criterion)
//! against published Navier–Stokes results and measurements, beside the
//! attached (Polhamus-suction) model, and its behaviour in hover.
//!
//! `cargo run --release -p flapmech-validation -- lev [--quick] [--out DIR]`
//! prints the tables of docs/validation.md ("Leading-edge vortex shedding")
//! and writes CSV histories and SVG figures to DIR (default
//! `results/lev_validation`). `--quick` uses coarser chords and skips the hover
//! convergence grid.
//!
//! Cases (reference data and their sources: crates/uvlm2d/data/lev/README.md):
//! 1. Kinsey & Dumas' large-amplitude pitch–plunge of a NACA 0015 at Re = 1100
//!    (2-D Navier–Stokes), as used by Ramesh et al. 2014 with LESP_crit = 0.19;
//! 2. Eldredge's ramp–hold–return to 25° of an SD7003 at Re = 3·10⁴
//!    (Navier–Stokes and water-tunnel measurement), LESP_crit = 0.18;
//! 3. hover: the standard case with advanced, symmetric and delayed rotation,
//!    attached and shedding at the facade's thin-plate value (with and
//!    without wake thinning), as means over many cycles with their standard
//!    errors, and (full run) their dependence on N, N_t and the core model;
//! 4. hover at the robofly's Reynolds number, against the quasi-steady
//!    estimate from the robofly's fits.
//!
//! The aerodynamic settings are the facade's (η = 0.2, α_c = 12°, the
//! quarter-panel TE vortex): what a user of `--aero shedding` gets.

use std::f64::consts::PI;
use std::path::PathBuf;

use flapmech::FlapError;
use flapmech::output::{RunDir, Table, csv_float};
use flapmech_app::cli::{Command, RunArgs};
use flapmech_app::plot::{Mark, Series, xy_plot};
use uvlm2d::{
    CycleMeans, FruitFlyPitch, HarmonicPlungePitch, Hover, Kinematics, LeadingEdge, PitchRamp,
    PitchRotation, SinusoidalSweep, SolverConfig, WakeLimit, solve,
};

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "lev_validation",
        "Validates uvlm2d's leading-edge vortex shedding against published Navier-Stokes results and measurements.",
    )
    .without_aero()
    .invoked_as("cargo run --release -p flapmech-validation -- lev")
    .main_from(args, run)
}

/// A reference curve: abscissa and ordinate.
struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
}

fn data_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../uvlm2d/data/lev")
        .join(name)
}

/// Reads column `col` against column 0 of a CSV file with a header line.
fn curve(name: &str, col: usize) -> Result<Curve, FlapError> {
    let path = data_file(name);
    let text = std::fs::read_to_string(&path).map_err(|source| FlapError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let mut c = Curve {
        x: Vec::new(),
        y: Vec::new(),
    };
    for (i, line) in text.lines().enumerate().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .map(str::parse)
            .collect::<Result<_, _>>()
            .map_err(|_| {
                FlapError::Config(format!("{}: line {} is not numeric", path.display(), i + 1))
            })?;
        c.x.push(v[0]);
        c.y.push(v[col]);
    }
    Ok(c)
}

fn interp(x: &[f64], y: &[f64], at: f64) -> f64 {
    let i = x.partition_point(|&v| v < at).clamp(1, x.len() - 1);
    let w = (at - x[i - 1]) / (x[i] - x[i - 1]);
    y[i - 1] * (1.0 - w) + y[i] * w
}

/// RMS difference of a computed history against a reference, at the
/// reference's abscissae inside the computed range.
fn rms(t: &[f64], y: &[f64], r: &Curve) -> f64 {
    let (mut s, mut n) = (0.0, 0.0);
    for (&x, &v) in r.x.iter().zip(&r.y) {
        if x >= t[0] && x <= t[t.len() - 1] {
            s += (interp(t, y, x) - v).powi(2);
            n += 1.0;
        }
    }
    (s / n).sqrt()
}

fn peak(y: &[f64]) -> f64 {
    y.iter()
        .fold(0.0f64, |m, v| if v.abs() > m.abs() { *v } else { m })
}

fn points(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    t.iter().copied().zip(y.iter().copied()).collect()
}

/// One computed history, ready for tables and plots.
struct Run {
    label: String,
    t: Vec<f64>,
    cl: Vec<f64>,
    cd: Vec<f64>,
    cm: Vec<f64>,
    shed_share: f64,
    first_shed: Option<f64>,
}

fn model(le: LeadingEdge) -> &'static str {
    match le {
        LeadingEdge::Attached => "suction",
        _ => "shedding",
    }
}

fn run(args: RunArgs) -> Result<(), FlapError> {
    let dir = RunDir::create(&args.out)?;
    let n = if args.quick { 20 } else { 40 };

    // 1. Kinsey & Dumas pitch–plunge.
    let kd = HarmonicPlungePitch::with_reduced_frequency(0.377)
        .plunge(1.0)
        .pitch(76.33f64.to_radians(), PI / 2.0);
    let period = kd.period().expect("harmonic motion is periodic");
    let ns_cl = curve("kinsey_dumas_cl.csv", 1)?;
    let ns_cd = curve("kinsey_dumas_cd.csv", 1)?;
    let ldvm_cl = curve("ramesh_kd_ldvm.csv", 3)?;
    let ldvm_cd = curve("ramesh_kd_ldvm.csv", 4)?;
    let mut kd_runs = Vec::new();
    for le in [
        LeadingEdge::Attached,
        LeadingEdge::Shedding { lesp_crit: 0.19 },
    ] {
        let cfg = SolverConfig::default()
            .with_panels(n)
            .with_time_divisor(2)
            .with_pivot(1.0 / 3.0)
            .with_reynolds(1100.0)
            .with_cycles(3.0)
            .with_leading_edge(le);
        let sol = solve(&kd, &cfg)?;
        let h = &sol.history;
        let i0 = h.t.partition_point(|&t| t < 2.0 * period);
        let shed = &h.gamma_lev[i0..];
        kd_runs.push(Run {
            label: format!("uvlm2d {}", model(le)),
            t: h.t[i0..]
                .iter()
                .map(|t| (t - 2.0 * period) / period)
                .collect(),
            cl: h.c_l[i0..].to_vec(),
            // The plate translates in +X: drag is −C_X.
            cd: h.c_h[i0..].iter().map(|c| -c).collect(),
            cm: h.c_m[i0..].to_vec(),
            shed_share: shed.iter().filter(|g| **g != 0.0).count() as f64 / shed.len() as f64,
            first_shed: None,
        });
    }
    let mut table = format!(
        "| model (N = {n}, N_t = 2) | C_l rms vs NS | C_d rms vs NS | C_l rms vs LDVM | peak C_l | peak C_d | steps shedding |\n|---|---|---|---|---|---|---|\n"
    );
    for r in &kd_runs {
        table += &format!(
            "| {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.0} % |\n",
            r.label,
            rms(&r.t, &r.cl, &ns_cl),
            rms(&r.t, &r.cd, &ns_cd),
            rms(&r.t, &r.cl, &ldvm_cl),
            peak(&r.cl),
            peak(&r.cd),
            100.0 * r.shed_share
        );
    }
    table += &format!(
        "| LDVM (Ramesh et al.) | {:.2} | {:.2} | — | {:.2} | {:.2} | |\n| Navier–Stokes (Kinsey & Dumas) | — | — | — | {:.2} | {:.2} | |\n",
        rms(&ldvm_cl.x, &ldvm_cl.y, &ns_cl),
        rms(&ldvm_cd.x, &ldvm_cd.y, &ns_cd),
        peak(&ldvm_cl.y),
        peak(&ldvm_cd.y),
        peak(&ns_cl.y),
        peak(&ns_cd.y)
    );
    println!("## Kinsey & Dumas pitch–plunge, third cycle\n\n{table}");
    for (what, refs, pick) in [
        ("c_l", [&ns_cl, &ldvm_cl], 0usize),
        ("c_d", [&ns_cd, &ldvm_cd], 1),
    ] {
        let mut series = vec![
            reference(
                "Navier–Stokes (Kinsey & Dumas 2008)",
                refs[0],
                Mark::Dots,
                4,
            ),
            reference("LDVM (Ramesh et al. 2014)", refs[1], Mark::Line, 3),
        ];
        add_runs(&mut series, &kd_runs, pick);
        xy_plot(
            &dir.file(&format!("lev-kinsey-dumas-{what}.svg")),
            &format!(
                "pitch–plunge h0 = c, θ0 = 76.3°, f c/U = 0.12: {}",
                what.replace('_', " ").to_uppercase()
            ),
            "t/T (third cycle)",
            &what.replace('_', " ").to_uppercase(),
            &series,
        )?;
    }
    write_history(&dir, "lev-kinsey-dumas.csv", &kd_runs)?;

    // 2. Ramp–hold–return to 25°.
    let ramp = PitchRamp::new(25f64.to_radians(), 0.11, 11.0)?;
    let cfd = [1usize, 2, 3, 4].map(|c| curve("ramesh_pr25_cfd.csv", c));
    let exp = [1usize, 2, 3, 4].map(|c| curve("ramesh_pr25_exp.csv", c));
    let [_, cfd_cl, cfd_cd, cfd_cm] = cfd;
    let [_, exp_cl, exp_cd, exp_cm] = exp;
    let (cfd_cl, cfd_cd, cfd_cm) = (cfd_cl?, cfd_cd?, cfd_cm?);
    let (exp_cl, exp_cd, exp_cm) = (exp_cl?, exp_cd?, exp_cm?);
    let mut ramp_runs = Vec::new();
    for le in [
        LeadingEdge::Attached,
        LeadingEdge::Shedding { lesp_crit: 0.18 },
    ] {
        let cfg = SolverConfig::default()
            .with_panels(n)
            .with_time_divisor(2)
            .with_pivot(0.0)
            .with_reynolds(3.0e4)
            .with_duration(ramp.natural_duration())
            .with_wake_limit(WakeLimit::Unlimited)
            .with_leading_edge(le);
        let sol = solve(&ramp, &cfg)?;
        let h = &sol.history;
        let first = h.gamma_lev.iter().position(|g| *g != 0.0).map(|i| h.t[i]);
        ramp_runs.push(Run {
            label: format!("uvlm2d {}", model(le)),
            t: h.t.clone(),
            cl: h.c_l.clone(),
            cd: h.c_h.iter().map(|c| -c).collect(),
            // About c/4 (the pivot is the LE): M_c/4 = M_LE + ¼ C_N.
            cm: h
                .c_m
                .iter()
                .zip(&h.c_f)
                .map(|(m, f)| m + 0.25 * f)
                .collect(),
            shed_share: h.gamma_lev.iter().filter(|g| **g != 0.0).count() as f64 / h.t.len() as f64,
            first_shed: first,
        });
    }
    let mut table = format!(
        "| model (N = {n}, N_t = 2) | C_l rms vs NS | vs exp. | C_d rms vs NS | vs exp. | C_m rms vs NS | vs exp. | peak C_l | first LEV at t |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    for r in &ramp_runs {
        table += &format!(
            "| {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} |\n",
            r.label,
            rms(&r.t, &r.cl, &cfd_cl),
            rms(&r.t, &r.cl, &exp_cl),
            rms(&r.t, &r.cd, &cfd_cd),
            rms(&r.t, &r.cd, &exp_cd),
            rms(&r.t, &r.cm, &cfd_cm),
            rms(&r.t, &r.cm, &exp_cm),
            peak(&r.cl),
            r.first_shed.map_or("—".into(), |t| format!("{t:.2}"))
        );
    }
    table += &format!(
        "| Navier–Stokes | — | {:.2} | — | {:.2} | — | {:.2} | {:.2} | |\n| experiment | | | | | | | {:.2} | |\n",
        rms(&cfd_cl.x, &cfd_cl.y, &exp_cl),
        rms(&cfd_cd.x, &cfd_cd.y, &exp_cd),
        rms(&cfd_cm.x, &cfd_cm.y, &exp_cm),
        peak(&cfd_cl.y),
        peak(&exp_cl.y)
    );
    println!("## Ramp–hold–return to 25° (SD7003, Re = 3·10⁴), pivot at the LE\n\n{table}");
    for (what, refs, pick) in [
        ("c_l", [&cfd_cl, &exp_cl], 0usize),
        ("c_d", [&cfd_cd, &exp_cd], 1),
        ("c_m", [&cfd_cm, &exp_cm], 2),
    ] {
        let mut series = vec![
            reference("Navier–Stokes (Ramesh et al. 2014)", refs[0], Mark::Line, 4),
            reference("water tunnel (Ramesh et al. 2014)", refs[1], Mark::Dots, 3),
        ];
        add_runs(&mut series, &ramp_runs, pick);
        let name = if pick == 2 {
            "C_m about c/4".to_string()
        } else {
            what.replace('_', " ").to_uppercase()
        };
        xy_plot(
            &dir.file(&format!("lev-ramp25-{what}.svg")),
            &format!("pitch ramp–hold–return to 25°, K = 0.11: {name}"),
            "t U/c",
            &name,
            &series,
        )?;
    }
    write_history(&dir, "lev-ramp25.csv", &ramp_runs)?;

    // 3. Hover. With shedding the cycle means do not settle (the flow is
    // irregular), so the statistic is the mean over cycles 3 to the last with
    // its standard error; the attached model is periodic from cycle 3.
    let crit = uvlm2d::lesp::THIN_PLATE_LESP_CRIT;
    let cycles = if args.quick { 4 } else { 12 };
    let models = [
        ("suction", LeadingEdge::Attached, None),
        ("shedding", LeadingEdge::Shedding { lesp_crit: crit }, None),
        (
            "shedding, thinned after T/2",
            LeadingEdge::Shedding { lesp_crit: crit },
            Some(0.5),
        ),
    ];
    let mut table = String::from(
        "| rotation | model | C̄_L cycles 1–3 | C̄_L cycles 3+ (± s.e.) | cycle-to-cycle s.d. | C̄_D cycles 3+ | steps shedding |\n|---|---|---|---|---|---|---|\n",
    );
    let mut hover_series = Vec::new();
    for rot in [
        PitchRotation::Advanced,
        PitchRotation::Symmetric,
        PitchRotation::Delayed,
    ] {
        let kin = Hover::new(SinusoidalSweep::standard(), FruitFlyPitch::new(rot));
        table += &format!(
            "| {rot:?} | quasi-steady (robofly fits) | — | {:.2} | — | — | — |\n",
            flapmech::evaluate::quasi_steady_mean_lift(&kin, 4000)?
        );
        for (name, le, thin) in models {
            let mut cfg = SolverConfig::default()
                .with_cycles(cycles as f64)
                .with_leading_edge(le);
            cfg.wake_thinning = thin;
            let sol = solve(&kin, &cfg)?;
            let means = sol.cycle_means();
            let h = &sol.history;
            let shed = h.gamma_lev.iter().filter(|g| **g != 0.0).count() as f64 / h.t.len() as f64;
            let first = first_cycles(&means, 2);
            let lift = Stats::lift(&means);
            let drag = Stats::drag(&means);
            table += &format!(
                "| {rot:?} | {name} | {} | {} | {:.2} | {:.2} | {:.0} % |\n",
                first,
                lift.with_error(2),
                lift.sd,
                drag.mean,
                100.0 * shed
            );
            if rot == PitchRotation::Symmetric && thin.is_none() {
                let p = sol.period.unwrap_or(1.0);
                let i0 = h.t.partition_point(|&t| t < 2.0 * p);
                let i1 = h.t.partition_point(|&t| t < 4.0 * p);
                let pts = h.t[i0..i1]
                    .iter()
                    .map(|t| t / p)
                    .zip(h.c_l[i0..i1].iter().copied())
                    .collect();
                hover_series.push(Series::new(
                    format!("C_L, {name}"),
                    pts,
                    if hover_series.is_empty() {
                        Mark::Line
                    } else {
                        Mark::ThickLine
                    },
                    hover_series.len(),
                ));
            }
        }
    }
    println!(
        "## Hover (standard case, N = 20, N_t = 2, {cycles} cycles), LESP_crit = {crit}\n\n{table}"
    );
    xy_plot(
        &dir.file("lev-hover-cl.svg"),
        "hover, symmetric rotation, cycles 3–4: C_L per U_ref²",
        "t/T",
        "C_L",
        &hover_series,
    )?;

    if !args.quick {
        // Resolution dependence of the hover statistics (part of the paper's
        // S1 grid); shedding thinned after T/2, which the table above shows
        // to stay within the standard error of the unthinned wake.
        let kin = Hover::new(
            SinusoidalSweep::standard(),
            FruitFlyPitch::new(PitchRotation::Symmetric),
        );
        let mut table = String::from(
            "| N | N_t | model | C̄_L cycles 1–3 | C̄_L cycles 3–12 (± s.e.) | C̄_D cycles 3–12 (± s.e.) |\n|---|---|---|---|---|---|\n",
        );
        for (np, nt) in [
            (10usize, 1usize),
            (10, 2),
            (20, 1),
            (20, 2),
            (20, 4),
            (40, 2),
        ] {
            for (name, le, thin) in [models[0], models[2]] {
                let mut cfg = SolverConfig::default()
                    .with_panels(np)
                    .with_time_divisor(nt)
                    .with_cycles(12.0)
                    .with_leading_edge(le);
                cfg.wake_thinning = thin;
                let means = solve(&kin, &cfg)?.cycle_means();
                let first = first_cycles(&means, 3);
                let lift = Stats::lift(&means);
                let drag = Stats::drag(&means);
                table += &format!(
                    "| {np} | {nt} | {name} | {} | {} | {} |\n",
                    first,
                    lift.with_error(3),
                    drag.with_error(3)
                );
            }
        }
        println!("## Hover resolution (symmetric rotation), LESP_crit = {crit}\n\n{table}");
    }

    // 4. Why the shedding statistics do not converge at the paper's Re: the
    // per-element core. Squire's eddy-viscosity growth scales with each shed
    // element's circulation, which scales with δt; a laminar core of a lower
    // Reynolds number does not.
    if !args.quick {
        let kin = Hover::new(
            SinusoidalSweep::standard(),
            FruitFlyPitch::new(PitchRotation::Symmetric),
        );
        let mut table =
            String::from("| core model | C̄_L cycles 3–12, N_t = 2 | N_t = 4 |\n|---|---|---|\n");
        for (name, squire, re, delta) in [
            ("paper: a1 = 0.1, Re = 3.7e4", 0.1, 3.7e4, 0.0),
            ("a1 = 0, Re = 3.7e4", 0.0, 3.7e4, 0.0),
            ("a1 = 0, Re = 500", 0.0, 500.0, 0.0),
            ("paper, initial core δ = 0.05", 0.1, 3.7e4, 0.05),
            ("paper, initial core δ = 0.1", 0.1, 3.7e4, 0.1),
        ] {
            let mut row = format!("| {name} |");
            for nt in [2usize, 4] {
                let cfg = SolverConfig::default()
                    .with_time_divisor(nt)
                    .with_cycles(12.0)
                    .with_squire(squire)
                    .with_reynolds(re)
                    .with_initial_core(delta)
                    .with_wake_thinning(0.5)
                    .with_leading_edge(LeadingEdge::Shedding { lesp_crit: crit });
                let means = solve(&kin, &cfg)?.cycle_means();
                row += &format!(" {} |", Stats::lift(&means).with_error(2));
            }
            table += &row;
            table += "\n";
        }
        println!(
            "## Shedding hover and the core model (symmetric rotation, N = 20, thinned after T/2)\n\n{table}"
        );
    }

    // 4b. With a fixed initial core δ = 0.1 c: panels and rotation timing.
    if !args.quick {
        let mut table =
            String::from("| rotation | N | N_t | C̄_L cycles 3–12 (± s.e.) |\n|---|---|---|---|\n");
        for (rot, np, nt) in [
            (PitchRotation::Symmetric, 10usize, 2usize),
            (PitchRotation::Symmetric, 40, 2),
            (PitchRotation::Advanced, 20, 2),
            (PitchRotation::Delayed, 20, 2),
        ] {
            let kin = Hover::new(SinusoidalSweep::standard(), FruitFlyPitch::new(rot));
            let cfg = SolverConfig::default()
                .with_panels(np)
                .with_time_divisor(nt)
                .with_cycles(12.0)
                .with_initial_core(0.1)
                .with_wake_thinning(0.5)
                .with_leading_edge(LeadingEdge::Shedding { lesp_crit: crit });
            let means = solve(&kin, &cfg)?.cycle_means();
            table += &format!(
                "| {rot:?} | {np} | {nt} | {} |\n",
                Stats::lift(&means).with_error(2)
            );
        }
        println!("## Shedding hover with initial core δ = 0.1 (thinned after T/2)\n\n{table}");
    }

    // 5. Hover at the robofly's Reynolds number (of order 10²): the laminar
    // core gives shed vortices their viscous size, and the statistics
    // converge in the time step. The quasi-steady estimate uses the robofly's
    // own fits, measured at that Reynolds number.
    let robofly_re = 136.0;
    let grid: &[(usize, usize)] = if args.quick {
        &[(10, 2)]
    } else {
        &[(10, 2), (20, 2), (20, 4)]
    };
    let mut table = String::from(
        "| rotation | quasi-steady | N | N_t | suction | shedding (± s.e.) |\n|---|---|---|---|---|---|\n",
    );
    for rot in [
        PitchRotation::Advanced,
        PitchRotation::Symmetric,
        PitchRotation::Delayed,
    ] {
        let kin = Hover::new(SinusoidalSweep::standard(), FruitFlyPitch::new(rot));
        let qs = flapmech::evaluate::quasi_steady_mean_lift(&kin, 4000)?;
        for &(np, nt) in grid {
            let mut cells = Vec::new();
            for le in [models[0].1, models[2].1] {
                let cfg = SolverConfig::default()
                    .with_panels(np)
                    .with_time_divisor(nt)
                    .with_cycles(12.0)
                    .with_reynolds(robofly_re)
                    .with_wake_thinning(0.5)
                    .with_leading_edge(le);
                let means = solve(&kin, &cfg)?.cycle_means();
                cells.push(Stats::lift(&means).with_error(2));
            }
            table += &format!(
                "| {rot:?} | {qs:.2} | {np} | {nt} | {} | {} |\n",
                cells[0], cells[1]
            );
        }
    }
    println!(
        "## Hover at Re = {robofly_re} (C̄_L cycles 3–12, both models thinned after T/2), LESP_crit = {crit}\n\n{table}"
    );
    println!("figures and histories in {}", dir.path().display());
    Ok(())
}

/// C̄_L of the first three cycles, the start-up the statistics leave out.
fn first_cycles(means: &[CycleMeans], digits: usize) -> String {
    let v: Vec<String> = means
        .iter()
        .take(3)
        .map(|m| format!("{:.*}", digits, m.c_l))
        .collect();
    v.join(", ")
}

/// Mean, standard deviation and standard error of the mean of a sample
/// (cycle means treated as independent draws: their sequence shows no
/// trend after cycle 3).
struct Stats {
    mean: f64,
    sd: f64,
    se: f64,
}

impl Stats {
    /// C̄_L over cycles 3 to the last (the first two are the start-up).
    fn lift(means: &[CycleMeans]) -> Self {
        Self::of(means.iter().skip(2).map(|m| m.c_l))
    }
    /// C̄_D over cycles 3 to the last.
    fn drag(means: &[CycleMeans]) -> Self {
        Self::of(means.iter().skip(2).map(|m| m.c_d))
    }
    fn of(values: impl Iterator<Item = f64>) -> Self {
        let v: Vec<f64> = values.collect();
        let k = v.len() as f64;
        let mean = v.iter().sum::<f64>() / k;
        let sd = if v.len() > 1 {
            (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0)).sqrt()
        } else {
            f64::NAN
        };
        Self {
            mean,
            sd,
            se: sd / k.sqrt(),
        }
    }
    fn with_error(&self, digits: usize) -> String {
        if self.se.is_finite() {
            format!("{:.*} ± {:.*}", digits, self.mean, digits, self.se)
        } else {
            format!("{:.*}", digits, self.mean)
        }
    }
}

/// A reference curve as a figure series.
fn reference(label: &str, c: &Curve, mark: Mark, color: usize) -> Series {
    Series::new(label, points(&c.x, &c.y), mark, color)
}

/// Adds the computed histories to a figure: C_l, C_d or C_m by `pick`
/// (0, 1, 2), the shedding model (the second run) drawn thick.
fn add_runs(series: &mut Vec<Series>, runs: &[Run], pick: usize) {
    for (i, r) in runs.iter().enumerate() {
        let y = match pick {
            0 => &r.cl,
            1 => &r.cd,
            _ => &r.cm,
        };
        let mark = if i == 1 { Mark::ThickLine } else { Mark::Line };
        series.push(Series::new(r.label.clone(), points(&r.t, y), mark, i));
    }
}

fn write_history(dir: &RunDir, name: &str, runs: &[Run]) -> Result<(), FlapError> {
    let mut table = Table {
        header: vec![
            "model".into(),
            "t".into(),
            "c_l".into(),
            "c_d".into(),
            "c_m".into(),
        ],
        rows: Vec::new(),
    };
    for r in runs {
        for i in 0..r.t.len() {
            table.rows.push(vec![
                r.label.clone(),
                csv_float(r.t[i]),
                csv_float(r.cl[i]),
                csv_float(r.cd[i]),
                csv_float(r.cm[i]),
            ]);
        }
    }
    dir.write_table(name, &table)
}
