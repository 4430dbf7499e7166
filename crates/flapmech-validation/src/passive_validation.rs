//! Passive wing pitch against published studies (issue #15): the two
//! sign-and-trend studies of `crates/uvlm2d/tests/published_passive.rs`,
//! re-run with tables and figures, and the Bergou et al. rotational power
//! also with uvlm2d's leading-edge vortex shedding model.
//!
//! `cargo run --release -p flapmech-validation -- passive [--quick] [--out DIR]`
//!
//! Writes `summary.md` (the tables), `bergou.csv`, `bergou_cycles.csv`,
//! `ishihara.csv` and the figures `passive-validation-lead.svg` and
//! `passive-validation-rotational-power.svg` to DIR (default
//! `results/passive_validation/`). `--quick` (CI) runs a subset on coarse
//! chords: the Bergou cases about the leading edge only, at N = 10, N_t = 1,
//! with four shedding cycles, and one Ishihara set with four stiffnesses and
//! six cycles.
//!
//! 1. Bergou, Xu & Wang 2007 (J. Fluid Mech. 591, 321): "in all the cases
//!    studied here, the net rotational power is negative". The prescribed
//!    fruit-fly hover (three rotation timings) about pivots 0, 0.1 and
//!    0.25 c, a massless wing and the paper's membrane wing;
//!    P_rot = −(C_M,aero + C_M,inertial) α̇ in ½ρU_ref³c̄ per unit span
//!    (docs/conventions.md, "Definitions used by the published-trend
//!    checks"). With the attached model (Polhamus suction) over the third
//!    of three cycles, as in the test; with LEV shedding at the facade's
//!    thin-plate LESP_crit = 0.11 (`--aero shedding`: N = 20, N_t = 2, no
//!    wake thinning, point-vortex births), which does not become periodic,
//!    as the mean of the cycle means over cycles 3–12 with its standard
//!    error (the convention of docs/conventions.md, "Statistics of an
//!    irregular flow"); and (full run), because docs/validation.md finds
//!    the point-vortex shedding statistics in hover to depend on the time
//!    step, also with the variant it found converged in the time step
//!    (initial core δ = 0.1 c, wake thinned after T/2).
//! 2. Ishihara, Horie & Denda 2009 (J. Exp. Biol. 212, 1): below the
//!    torsional natural frequency the passive pitch is "approximately
//!    sinusoidal with the advanced phase shift". `solve_passive` on a
//!    sinusoidal sweep about the leading edge, the hinge stiffness swept
//!    through the natural frequency, for the membrane wing and one ten
//!    times lighter at T̃ = 5.6 and 11.2 (the attached model, as the test).

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt::Write as _;
use std::time::Instant;

use flapmech::FlapError;
use flapmech::output::{RunDir, Table, csv_float};
use flapmech_app::cli::{Command, RunArgs};
use flapmech_app::plot::{Legend, Mark, Range, Series, xy_plot_legend};
use uvlm2d::passive::{Hinge, PassiveConfig, solve_passive};
use uvlm2d::pitch_analysis::{
    CycleResponse, RotationalPower, cycle_response, plate_added_inertia, plate_aero_stiffness,
    rotational_power_by_cycle, tune_hinge, uniform_chord,
};
use uvlm2d::{
    FruitFlyPitch, Hover, LeadingEdge, PitchRotation, SinusoidalSweep, SolverConfig, solve,
};

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "passive_validation",
        "Passive wing pitch against Bergou et al. 2007 (rotational power, attached and LEV-shedding models) and Ishihara et al. 2009 (phase against hinge stiffness): tables and figures.",
    )
    .without_aero()
    .invoked_as("cargo run --release -p flapmech-validation -- passive")
    .main_from(args, run)
}

/// The paper wing's mass ratio m̃ = m/(½ρc̄²R) and mass (kg): the 2-D strip
/// stands for the whole wing of span R (docs/conventions.md).
fn membrane_wing() -> (f64, f64) {
    let w = wing_power::WingModel::paper();
    let (m, c, r, rho) = (
        w.wing_mass(),
        w.geometry().mean_chord(),
        w.geometry().length,
        w.fluid().density,
    );
    (m / (0.5 * rho * c * c * r), m)
}

/// One prescribed hover solve and its rotational power, cycle by cycle
/// (with shedding, `c_les` is 0 on shedding steps, so the rebuilt moment is
/// the solver's there too: the LEVs act through the pressure).
fn rotational_power(
    rotation: PitchRotation,
    pivot: f64,
    cfg: &SolverConfig,
) -> Result<Vec<RotationalPower>, FlapError> {
    let kin = Hover::new(SinusoidalSweep::standard(), FruitFlyPitch::new(rotation));
    let cfg = cfg.clone().with_pivot(pivot);
    let sol = solve(&kin, &cfg)?;
    Ok(rotational_power_by_cycle(&kin, &sol, &cfg))
}

/// Mean and standard error (s.d./√n; NaN for one value) of a sample.
fn mean_se(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    if v.len() < 2 {
        return (mean, f64::NAN);
    }
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

fn pm(v: (f64, f64)) -> String {
    if v.1.is_finite() {
        format!("{:+.3} ± {:.3}", v.0, v.1)
    } else {
        format!("{:+.3}", v.0)
    }
}

/// One model of the Bergou study.
struct BergouModel {
    name: &'static str,
    cfg: SolverConfig,
    /// First cycle (0-based) of the statistics.
    from: usize,
}

/// One case of the Bergou study, one model.
struct BergouCase {
    rotation: &'static str,
    pivot: f64,
    cycles: Vec<RotationalPower>,
}

impl BergouCase {
    fn stat(&self, f: impl Fn(&RotationalPower) -> f64) -> (f64, f64) {
        mean_se(&self.cycles.iter().map(f).collect::<Vec<_>>())
    }
}

// ---- Ishihara et al. 2009 --------------------------------------------------

fn mean_of(cycles: &[CycleResponse], f: impl Fn(&CycleResponse) -> f64) -> f64 {
    cycles.iter().map(f).sum::<f64>() / cycles.len() as f64
}

/// One point of the Ishihara sweep.
struct SweepPoint {
    ratio: f64,
    r_vac: f64,
    r_flow: f64,
    k: f64,
    amplitude: f64,
    lead: f64,
    lead_range: (f64, f64),
    harmonic_lead: f64,
    share: f64,
    c_l: f64,
    change: f64,
}

/// One set of the sweep: wing and period.
struct SweepSet {
    wing: &'static str,
    mass: f64,
    period: f64,
    points: Vec<SweepPoint>,
}

/// "Well below" the natural frequency in the flow, as in the test.
const WELL_BELOW: f64 = 0.75;

fn run(args: RunArgs) -> Result<(), FlapError> {
    let start = Instant::now();
    let dir = RunDir::create(&args.out)?;
    let quick = args.quick;
    let (mass, m_kg) = membrane_wing();
    let mut md = String::from("# Passive pitch against published studies\n\n");
    let _ = writeln!(
        md,
        "Written by `cargo run --release -p flapmech-validation -- passive{}`; definitions in docs/conventions.md (\"Definitions used by the published-trend checks\"), discussion in docs/validation.md. Membrane wing: m = {:.4} g, m̃ = m/(½ρc̄²R) = {mass:.3}.\n",
        if quick { " -- --quick" } else { "" },
        1e3 * m_kg
    );

    // 1. Bergou et al. 2007.
    let t0 = Instant::now();
    let (n, nt) = if quick { (10, 1) } else { (20, 2) };
    let shed_cycles = if quick { 4 } else { 12 };
    let crit = uvlm2d::lesp::THIN_PLATE_LESP_CRIT;
    let shedding = LeadingEdge::Shedding { lesp_crit: crit };
    let base = SolverConfig::default().with_panels(n).with_time_divisor(nt);
    let mut models = vec![
        BergouModel {
            name: "attached",
            cfg: base.clone().with_cycles(3.0),
            from: 2,
        },
        BergouModel {
            name: "shedding",
            cfg: base
                .clone()
                .with_cycles(shed_cycles as f64)
                .with_leading_edge(shedding),
            from: 2,
        },
    ];
    if !quick {
        models.push(BergouModel {
            name: "shedding, δ = 0.1 c, thinned after T/2",
            cfg: base
                .clone()
                .with_cycles(shed_cycles as f64)
                .with_initial_core(0.1)
                .with_wake_thinning(0.5)
                .with_leading_edge(shedding),
            from: 2,
        });
    }
    let pivots: &[f64] = if quick { &[0.0] } else { &[0.0, 0.1, 0.25] };
    let rotations = [
        ("advanced", PitchRotation::Advanced),
        ("symmetric", PitchRotation::Symmetric),
        ("delayed", PitchRotation::Delayed),
    ];
    // results[model][case]
    let mut results: Vec<Vec<BergouCase>> = Vec::new();
    let mut model_times = Vec::new();
    for model in &models {
        let tm = Instant::now();
        let mut cases = Vec::new();
        for &pivot in pivots {
            for (name, rot) in rotations {
                let all = rotational_power(rot, pivot, &model.cfg)?;
                let worst = all.iter().fold(0.0f64, |a, p| a.max(p.rotary_ratio.abs()));
                // The wing's own rotary inertia does no net work over a
                // period (the prescribed α̇ is periodic): a check that the
                // cycles are whole periods, as in the test.
                if worst > 1e-8 {
                    return Err(FlapError::Config(format!(
                        "⟨Ĩα̈α̇⟩ not zero over a cycle: {worst:e}"
                    )));
                }
                cases.push(BergouCase {
                    rotation: name,
                    pivot,
                    cycles: all[model.from..].to_vec(),
                });
            }
        }
        let secs = tm.elapsed().as_secs_f64();
        eprintln!("Bergou, {}: {secs:.1} s", model.name);
        model_times.push(secs);
        results.push(cases);
    }
    let bergou_secs = t0.elapsed().as_secs_f64();
    bergou_tables(&mut md, &models, &results, mass, n, nt, crit, &model_times);
    bergou_csv(&dir, &models, &results, mass)?;
    bergou_figure(&dir, &models, &results, mass, pivots)?;

    // 2. Ishihara et al. 2009.
    let t1 = Instant::now();
    let sets = ishihara(quick, mass)?;
    let ishihara_secs = t1.elapsed().as_secs_f64();
    ishihara_tables(&mut md, &sets, quick);
    ishihara_csv(&dir, &sets)?;
    lead_figure(&dir, &sets)?;

    let _ = writeln!(
        md,
        "\nRun times on this machine: Bergou {bergou_secs:.1} s, Ishihara {ishihara_secs:.1} s, total {:.1} s.",
        start.elapsed().as_secs_f64()
    );
    dir.write_text("summary.md", &md)?;
    println!("{md}");
    println!("written to {}", dir.path().display());
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn bergou_tables(
    md: &mut String,
    models: &[BergouModel],
    results: &[Vec<BergouCase>],
    mass: f64,
    n: usize,
    nt: usize,
    crit: f64,
    times: &[f64],
) {
    let _ = writeln!(
        md,
        "## Bergou et al. 2007: rotational power of prescribed hover\n\nThe standard hover (sinusoidal sweep, T̃ = 11.22, fruit-fly pitch), N = {n}, N_t = {nt} unless named, η = 0.2, α_c = 12°. P_rot = −(C_M,aero + C_M,inertial) α̇ in ½ρU_ref³c̄ per unit span: positive means the hinge must supply power (Bergou et al.: negative in all their cases). P_in is the wing inertia's part for the membrane wing (the same in every model: the pitch is prescribed).\n"
    );
    for ((model, cases), secs) in models.iter().zip(results).zip(times) {
        let c0 = &model.cfg;
        let k = cases.first().map_or(0, |c| c.cycles.len());
        let stats = if k == 1 {
            format!("cycle {} of {}", model.from + 1, c0.cycles)
        } else {
            format!(
                "mean of the cycle means over cycles {}–{} ± standard error (s.d./√{k})",
                model.from + 1,
                c0.cycles
            )
        };
        let le = match c0.leading_edge {
            LeadingEdge::Attached => "attached (Polhamus suction)".to_string(),
            _ => format!("LEV shedding at LESP_crit = {crit}"),
        };
        let _ = writeln!(
            md,
            "### {} — {le}, N = {}, N_t = {}, initial core δ = {}, wake thinning {}; {stats} ({secs:.1} s)\n",
            model.name,
            c0.panels,
            c0.time_divisor,
            c0.initial_core,
            c0.wake_thinning
                .map_or("off".to_string(), |a| format!("after {a} T")),
        );
        md.push_str("| rotation | x_p | P_aero | P_in (membrane) | **P_rot massless** | **P_rot membrane** | cycle-to-cycle s.d. of P_aero | P_sweep | C̄_L | steps shedding |\n|---|---|---|---|---|---|---|---|---|---|\n");
        let (mut positive, mut unresolved) = (Vec::new(), Vec::new());
        for c in cases {
            let aero = c.stat(|p| p.aero);
            let sd = aero.1 * (c.cycles.len() as f64).sqrt();
            let (p0, p1) = (c.stat(|p| p.net(0.0)), c.stat(|p| p.net(mass)));
            for (wing, v) in [("massless", p0), ("membrane", p1)] {
                let name = format!("{} x_p = {} {wing}", c.rotation, c.pivot);
                if v.1.is_finite() && v.0.abs() < 2.0 * v.1 {
                    unresolved.push(format!("{name} ({})", pm(v)));
                }
                if v.0 > 0.0 {
                    positive.push(name);
                }
            }
            let _ = writeln!(
                md,
                "| {} | {} | {} | {:+.3} | **{}** | **{}** | {} | {:.2} | {:.2} | {:.0} % |",
                c.rotation,
                c.pivot,
                pm(aero),
                c.stat(|p| mass * p.inertial_per_mass).0,
                pm(p0),
                pm(p1),
                if sd.is_finite() {
                    format!("{sd:.3}")
                } else {
                    "—".into()
                },
                c.stat(|p| p.sweep).0,
                c.stat(|p| p.c_l).0,
                100.0 * c.stat(|p| p.shedding).0,
            );
        }
        let list = |v: &[String]| {
            if v.is_empty() {
                String::new()
            } else {
                format!(": {}", v.join("; "))
            }
        };
        let _ = writeln!(
            md,
            "\nPositive (against the published sign): {} of {}{}",
            positive.len(),
            2 * cases.len(),
            list(&positive)
        );
        if c0.leading_edge != LeadingEdge::Attached {
            let _ = writeln!(
                md,
                "\nSign not resolved (|mean| < 2 s.e.): {}{}",
                unresolved.len(),
                list(&unresolved)
            );
        }
        md.push('\n');
    }
}

fn bergou_csv(
    dir: &RunDir,
    models: &[BergouModel],
    results: &[Vec<BergouCase>],
    mass: f64,
) -> Result<(), FlapError> {
    let header = |cols: &[&str]| cols.iter().map(|s| s.to_string()).collect();
    let mut table = Table {
        header: header(&[
            "model",
            "rotation",
            "pivot",
            "cycles",
            "p_aero",
            "p_aero_se",
            "p_inertial_membrane",
            "p_rot_massless",
            "p_rot_massless_se",
            "p_rot_membrane",
            "p_rot_membrane_se",
            "p_sweep",
            "c_l",
            "shedding_share",
        ]),
        rows: Vec::new(),
    };
    let mut cycles = Table {
        header: header(&[
            "model",
            "rotation",
            "pivot",
            "cycle",
            "p_aero",
            "p_rot_massless",
            "p_rot_membrane",
            "c_l",
            "shedding_share",
        ]),
        rows: Vec::new(),
    };
    for (model, cases) in models.iter().zip(results) {
        for c in cases {
            let (a, p0, p1) = (
                c.stat(|p| p.aero),
                c.stat(|p| p.net(0.0)),
                c.stat(|p| p.net(mass)),
            );
            table.rows.push(vec![
                model.name.into(),
                c.rotation.into(),
                csv_float(c.pivot),
                c.cycles.len().to_string(),
                csv_float(a.0),
                csv_float(a.1),
                csv_float(c.stat(|p| mass * p.inertial_per_mass).0),
                csv_float(p0.0),
                csv_float(p0.1),
                csv_float(p1.0),
                csv_float(p1.1),
                csv_float(c.stat(|p| p.sweep).0),
                csv_float(c.stat(|p| p.c_l).0),
                csv_float(c.stat(|p| p.shedding).0),
            ]);
            for (j, p) in c.cycles.iter().enumerate() {
                cycles.rows.push(vec![
                    model.name.into(),
                    c.rotation.into(),
                    csv_float(c.pivot),
                    (model.from + j + 1).to_string(),
                    csv_float(p.aero),
                    csv_float(p.net(0.0)),
                    csv_float(p.net(mass)),
                    csv_float(p.c_l),
                    csv_float(p.shedding),
                ]);
            }
        }
    }
    dir.write_table("bergou.csv", &table)?;
    dir.write_table("bergou_cycles.csv", &cycles)
}

/// P_rot per case: x = case number (rotation within pivot), one mark per
/// model and wing; shedding means with ± s.e. bars.
fn bergou_figure(
    dir: &RunDir,
    models: &[BergouModel],
    results: &[Vec<BergouCase>],
    mass: f64,
    pivots: &[f64],
) -> Result<(), FlapError> {
    let k = models.len() * 2;
    let width = 0.7;
    let mut series = Vec::new();
    let mut x_max = 0.0f64;
    for (i, (model, cases)) in models.iter().zip(results).enumerate() {
        for (w, (wing, m)) in [("massless", 0.0), ("membrane", mass)]
            .into_iter()
            .enumerate()
        {
            let slot = 2 * i + w;
            let dx = -0.5 * width + width * (slot as f64 + 0.5) / k as f64;
            let mut pts = Vec::new();
            for (c_idx, c) in cases.iter().enumerate() {
                // The cases run pivot-major; the figure groups by rotation
                // (advanced high, delayed low: the upper right stays free).
                let (g, r) = (c_idx / 3, c_idx % 3);
                let x = (r * pivots.len() + g + 1) as f64 + dx;
                x_max = x_max.max(x);
                let (v, se) = c.stat(|p| p.net(m));
                pts.push((x, v));
                if se.is_finite() {
                    series.push(Series::new(
                        "",
                        vec![(x, v - se), (x, v + se)],
                        Mark::Line,
                        i,
                    ));
                }
            }
            series.push(Series::new(
                format!("{}, {wing}", model.name),
                pts,
                if w == 0 { Mark::Dots } else { Mark::Squares },
                i,
            ));
        }
    }
    // Rotation groups: thin grey separators, and the zero line.
    for g in (1..3).filter(|_| pivots.len() > 1) {
        let x = (g * pivots.len()) as f64 + 0.5;
        let ys: Vec<f64> = series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .collect();
        let lo = ys.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        series.push(Series::new("", vec![(x, lo), (x, hi)], Mark::Line, 4));
    }
    series.push(Series::new(
        "zero (no net power)",
        vec![(0.5, 0.0), (x_max.max(3.4) + 0.1, 0.0)],
        Mark::Line,
        4,
    ));
    let np = pivots.len();
    let groups: Vec<String> = ["advanced", "symmetric", "delayed"]
        .iter()
        .enumerate()
        .map(|(g, r)| {
            if np == 1 {
                format!("{}: {r}", g + 1)
            } else {
                format!("{}–{}: {r}", np * g + 1, np * g + np)
            }
        })
        .collect();
    let pivot_list: Vec<String> = pivots.iter().map(f64::to_string).collect();
    xy_plot_legend(
        &dir.file("passive-validation-rotational-power.svg"),
        "Bergou et al. 2007 check: net rotational power of prescribed hover (bars ± s.e.)",
        &format!(
            "case ({} rotation; x_p = {} c in each group)",
            groups.join(", "),
            pivot_list.join(", ")
        ),
        "P_rot per ½ρU³c (> 0: hinge supplies power)",
        &series,
        Range::Full,
        Legend::UpperRight,
    )
}

/// Cycles run and cycles averaged (the last ones) of the Ishihara sweep.
fn ishihara_cycles(quick: bool) -> (usize, usize) {
    if quick { (6, 2) } else { (12, 4) }
}

fn ishihara(quick: bool, membrane: f64) -> Result<Vec<SweepSet>, FlapError> {
    let ia = plate_added_inertia(0.0);
    let k_aero = plate_aero_stiffness(0.0, PI * PI / 8.0);
    let (cycles, stats) = ishihara_cycles(quick);
    let ratios: &[f64] = if quick {
        &[0.2, 0.5, 1.0, 1.5]
    } else {
        &[0.2, 0.35, 0.5, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0]
    };
    let sets: &[(&str, f64, f64)] = if quick {
        &[("membrane", 1.0, 5.6)]
    } else {
        &[
            ("membrane", 1.0, 5.6),
            ("membrane", 1.0, 11.2),
            ("light", 0.1, 5.6),
            ("light", 0.1, 11.2),
        ]
    };
    let mut out = Vec::new();
    for &(wing, scale, period) in sets {
        let mass = scale * membrane;
        let (inertia, static_moment) = uniform_chord(mass, 0.0);
        let w = TAU / period;
        let kin = Hover::new(
            SinusoidalSweep::new(period),
            FruitFlyPitch::new(PitchRotation::Symmetric),
        );
        let cfg = SolverConfig::default()
            .with_panels(10)
            .with_time_divisor(1)
            .with_cycles(cycles as f64)
            .with_pivot(0.0);
        let mut points = Vec::new();
        for &r in ratios {
            // f/f_n,a = r; f_n,flow is NaN where the hinge is softer than
            // the aerodynamic stiffness.
            let tune = tune_hinge(inertia, ia, k_aero, w, r);
            let (k, r_vac, r_flow) = (tune.stiffness, tune.ratio_vacuum, tune.ratio_flow);
            let hinge = Hinge::new(inertia, k)
                .with_rest_angle(FRAC_PI_2)
                .with_static_moment(static_moment);
            let sol = solve_passive(&kin, &cfg, &PassiveConfig::new(hinge))?;
            let cyc = (cycles - stats..cycles)
                .map(|j| {
                    cycle_response(&sol, period, j).ok_or_else(|| {
                        FlapError::Evaluation(format!(
                            "the passive run at f/f_n,a = {r} holds no whole cycle {j}"
                        ))
                    })
                })
                .collect::<Result<Vec<CycleResponse>, _>>()?;
            let lead_range = cyc
                .iter()
                .flat_map(|c| c.leads)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), l| {
                    (a.min(l), b.max(l))
                });
            let c_l = sol.solution.cycle_means()[cycles - stats..]
                .iter()
                .map(|c| c.c_l)
                .sum::<f64>()
                / stats as f64;
            points.push(SweepPoint {
                ratio: r,
                r_vac,
                r_flow,
                k,
                amplitude: mean_of(&cyc, |c| c.amplitude_deg),
                lead: mean_of(&cyc, |c| 0.5 * (c.leads[0] + c.leads[1])),
                lead_range,
                harmonic_lead: mean_of(&cyc, |c| c.harmonic_lead),
                share: mean_of(&cyc, |c| c.share),
                c_l,
                change: mean_of(&cyc, |c| c.change_deg),
            });
        }
        eprintln!("Ishihara, {wing} wing, T̃ = {period}: done");
        out.push(SweepSet {
            wing,
            mass,
            period,
            points,
        });
    }
    Ok(out)
}

fn ishihara_tables(md: &mut String, sets: &[SweepSet], quick: bool) {
    let (cycles, stats) = ishihara_cycles(quick);
    let _ = writeln!(
        md,
        "## Ishihara et al. 2009: phase of passive pitch against hinge stiffness\n\nSinusoidal sweep, pitch passive about the LE (rest angle 90°, no damper, no stop, from rest), attached model, N = 10, N_t = 1, η = 0.2, {cycles} cycles; means over cycles {}–{cycles}. Leads in periods, positive = pitch reverses before the stroke (\"advanced\"); n/a = some cycle does not cross 90° one way. Bold f/f_n,flow: f ≤ {WELL_BELOW} f_n,flow, where the test asserts the lead.\n",
        cycles - stats + 1
    );
    for s in sets {
        let (i, st) = uniform_chord(s.mass, 0.0);
        let _ = writeln!(
            md,
            "### {} wing (m̃ = {:.3}, Ĩ = {i:.3}, S̃ = {st:.3}), T̃ = {}\n\n| f/f_n,a | f/f_n,vac | f/f_n,flow | k̃ | amplitude (°) | lead (T) | lead range (T) | harmonic lead (T) | share | C̄_L | rms Δα per cycle (°) |\n|---|---|---|---|---|---|---|---|---|---|---|",
            s.wing, s.mass, s.period
        );
        for p in &s.points {
            let flow = if p.r_flow.is_nan() {
                "none".to_string()
            } else if p.r_flow <= WELL_BELOW {
                format!("**{:.3}**", p.r_flow)
            } else {
                format!("{:.3}", p.r_flow)
            };
            let lead = if p.lead.is_nan() {
                "n/a".to_string()
            } else {
                format!("{:+.3}", p.lead)
            };
            let _ = writeln!(
                md,
                "| {} | {:.3} | {flow} | {:.3} | {:.1} | {lead} | {:+.3} … {:+.3} | {:+.3} | {:.3} | {:.2} | {:.2} |",
                p.ratio,
                p.r_vac,
                p.k,
                p.amplitude,
                p.lead_range.0,
                p.lead_range.1,
                p.harmonic_lead,
                p.share,
                p.c_l,
                p.change
            );
        }
        md.push('\n');
    }
}

fn ishihara_csv(dir: &RunDir, sets: &[SweepSet]) -> Result<(), FlapError> {
    let mut table = Table {
        header: [
            "wing",
            "mass",
            "period",
            "f_over_fn_a",
            "f_over_fn_vac",
            "f_over_fn_flow",
            "stiffness",
            "amplitude_deg",
            "lead",
            "lead_min",
            "lead_max",
            "harmonic_lead",
            "share",
            "c_l",
            "rms_change_deg",
        ]
        .map(String::from)
        .to_vec(),
        rows: Vec::new(),
    };
    // An undefined value (no flow frequency, no 90° crossing) is an empty cell.
    let blank_nan = |v: f64| {
        if v.is_nan() {
            String::new()
        } else {
            csv_float(v)
        }
    };
    for s in sets {
        for p in &s.points {
            table.rows.push(vec![
                s.wing.into(),
                csv_float(s.mass),
                csv_float(s.period),
                csv_float(p.ratio),
                csv_float(p.r_vac),
                blank_nan(p.r_flow),
                csv_float(p.k),
                csv_float(p.amplitude),
                blank_nan(p.lead),
                csv_float(p.lead_range.0),
                csv_float(p.lead_range.1),
                csv_float(p.harmonic_lead),
                csv_float(p.share),
                csv_float(p.c_l),
                csv_float(p.change),
            ]);
        }
    }
    dir.write_table("ishihara.csv", &table)
}

/// Pitch-reversal lead against f/f_n,a for every set; the "n/a" points
/// (a cycle without a 90° crossing) are left out and break the line.
fn lead_figure(dir: &RunDir, sets: &[SweepSet]) -> Result<(), FlapError> {
    let mut series = Vec::new();
    let mut checked = Vec::new();
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    for (i, s) in sets.iter().enumerate() {
        let mut segment: Vec<(f64, f64)> = Vec::new();
        let mut dots = Vec::new();
        for p in &s.points {
            x0 = x0.min(p.ratio);
            x1 = x1.max(p.ratio);
            if p.lead.is_nan() {
                if segment.len() > 1 {
                    series.push(Series::new("", segment.clone(), Mark::Line, i));
                }
                segment.clear();
                continue;
            }
            segment.push((p.ratio, p.lead));
            dots.push((p.ratio, p.lead));
            if p.r_flow <= WELL_BELOW {
                checked.push((p.ratio, p.lead));
            }
        }
        if segment.len() > 1 {
            series.push(Series::new("", segment, Mark::Line, i));
        }
        series.push(Series::new(
            format!("{} wing (m̃ = {:.2}), T̃ = {}", s.wing, s.mass, s.period),
            dots,
            Mark::Dots,
            i,
        ));
    }
    series.push(Series::new(
        format!("f ≤ {WELL_BELOW} f_n,flow (lead asserted by the test)"),
        checked,
        Mark::Squares,
        5,
    ));
    series.push(Series::new(
        "zero lead",
        vec![(x0, 0.0), (x1, 0.0)],
        Mark::Line,
        4,
    ));
    xy_plot_legend(
        &dir.file("passive-validation-lead.svg"),
        "Ishihara et al. 2009 check: pitch-reversal lead of a passive LE hinge",
        "f/f_n,a  (f_n,a = √(k̃/(Ĩ + Ĩ_a))/2π, with the plate's added inertia Ĩ_a)",
        "pitch-reversal lead (periods; > 0 = advanced)",
        &series,
        Range::Full,
        Legend::UpperRight,
    )
}
