//! The 2-D UVLM (uvlm2d) against the 3-D vortex-ring UVLM (uvlm3d).
//!
//! `cargo run --release -p flapmech-validation -- compare_2d_3d [--quick] [--out DIR] [--run DIR]`
//!
//! 1. The robofly in hover (Dickinson et al. 1999 kinematics, advanced,
//!    symmetric and delayed rotation): the 3-D model on the robofly wing
//!    against the 2-D model on its section at r2 with the same stroke and
//!    pitch, both per U_ref at that r2, and the quasi-steady estimate from the
//!    robofly's fits; cycle-by-cycle means and the last cycle's histories.
//! 2. Mechanism designs through the evaluator under AeroModel::Uvlm and
//!    AeroModel::Uvlm3d: the D baseline and, when a finished workflow run is
//!    found (`--run DIR`, default `results/deng_pareto`), its selected design.
//!
//! Writes `compare_2d_3d.md`, `compare_2d_3d.csv` (the designs),
//! `fruit_fly_cycles.csv`, `fruit_fly_last_cycle.csv` and SVG figures to DIR
//! (default `results/compare_2d_3d`, `-quick` with `--quick`). Default
//! resolution: the paper's 3-D mesh 9 × 15 with 100 steps per cycle and the
//! 2-D N = 20, N_t = 2; nine hover cycles (quick: two, coarse lattices).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use flapmech::FlapError;
use flapmech::baseline::Baseline;
use flapmech::evaluate::{AeroModel, Evaluator, EvaluatorConfig, quasi_steady_mean_lift};
use flapmech::output::{RunDir, Table, csv_float};
use flapmech::topology::{P2, Topology};
use flapmech::workflow::{WorkflowConfig, WorkflowResult};
use flapmech_app::cli::{Command, RunArgs};
use flapmech_app::plot::{Mark, Series, xy_plot};
use uvlm2d::{FruitFlyPitch, Hover, PitchRotation, SampledSweep};
use uvlm3d::{Flapping, Rotation, Wing};
use wing_power::units;

/// The robofly's Reynolds number (Dickinson et al. 1999; as in
/// tests/hover_rotation.rs), used by both models in the hover case.
const ROBOFLY_RE: f64 = 136.0;
/// Samples of the 2-D sweep spline per cycle.
const SWEEP_SAMPLES: usize = 720;
/// Target lift per wing of the design comparison (the paper's), gf.
const TARGET_LIFT_GF: f64 = 120.0;
const DEFAULT_RUN: &str = "results/deng_pareto";

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "compare_2d_3d",
        "Compares the 2-D UVLM with the 3-D vortex-ring UVLM: the robofly in hover, and the D baseline (and a finished run's selected design) through the design evaluator.",
    )
    .without_aero()
    .with_run(
        "a finished workflow run (its result.json) whose selected design is also compared (default results/deng_pareto/, skipped when it holds no result.json)",
    )
    .invoked_as("cargo run --release -p flapmech-validation -- compare_2d_3d")
    .main_from(args, run)
}

/// Resolutions of one invocation.
struct Settings {
    hover_cycles: usize,
    hover_2d: uvlm2d::SolverConfig,
    hover_3d: uvlm3d::SolverConfig,
    design_2d: uvlm2d::SolverConfig,
    design_3d: uvlm3d::SolverConfig,
}

impl Settings {
    fn new(quick: bool) -> Self {
        if quick {
            let coarse_2d = uvlm2d::SolverConfig::default()
                .with_panels(8)
                .with_time_divisor(1);
            Self {
                hover_cycles: 2,
                hover_2d: coarse_2d.clone(),
                hover_3d: WorkflowConfig::quick_uvlm3d(),
                design_2d: coarse_2d.with_cycles(2.0),
                design_3d: WorkflowConfig::quick_uvlm3d(),
            }
        } else {
            Self {
                hover_cycles: 9,
                hover_2d: uvlm2d::SolverConfig::default(),
                hover_3d: uvlm3d::SolverConfig::default(),
                design_2d: uvlm2d::SolverConfig::default(),
                design_3d: uvlm3d::SolverConfig::default(),
            }
        }
    }
}

fn run(args: RunArgs) -> Result<(), FlapError> {
    // A bad --run fails before anything is written or solved.
    let (list, note) = design_list(args.run.as_deref())?;
    let dir = RunDir::create(&args.out)?;
    let s = Settings::new(args.quick);
    let mut md = String::from("# 2-D against 3-D UVLM\n\n");
    hover(&dir, &s, &mut md)?;
    designs(&dir, &s, &list, &note, &mut md)?;
    dir.write_text("compare_2d_3d.md", &md)?;
    println!("{md}");
    println!("tables, histories and figures in {}", dir.path().display());
    Ok(())
}

/// One hover solve's results on the common axis.
struct HoverRun {
    cycles: Vec<(f64, f64)>,
    /// Last cycle: t/T, C_L, C_D.
    last: Vec<(f64, f64, f64)>,
    seconds_per_cycle: f64,
}

fn rotations() -> [(&'static str, PitchRotation, Rotation); 3] {
    [
        ("advanced", PitchRotation::Advanced, Rotation::Advanced),
        ("symmetric", PitchRotation::Symmetric, Rotation::Symmetric),
        ("delayed", PitchRotation::Delayed, Rotation::Delayed),
    ]
}

fn hover(dir: &RunDir, s: &Settings, md: &mut String) -> Result<(), FlapError> {
    let wing = Wing::robofly();
    let geo = wing.resolve()?;
    let r2 = geo.r2();
    let cycles = s.hover_cycles;
    let (h2, h3) = (&s.hover_2d, &s.hover_3d);
    let _ = writeln!(
        md,
        "## Robofly hover (Dickinson et al. 1999 kinematics)\n\n\
         Robofly outline (R²/S = {:.3}, root at {:.3} R, r̂2 = {:.4}), stroke Φ = {:.1}° peak to peak, \
         40° mid-stroke angle of attack, Re = {ROBOFLY_RE} for both models, {cycles} cycles. \
         3-D: uvlm3d on the whole wing, M × N = {} × {}, {} steps per cycle. \
         2-D: uvlm2d on the section at r2 with the same stroke (sampled) and pitch, N = {}, N_t = {}. \
         Both with Polhamus suction η = {} / {}.\n\n\
         **Normalization (both models, and the quasi-steady row):** C_L = L/(½ρU_ref²S), \
         C_D = D/(½ρU_ref²S), D the horizontal force opposing the stroke, \
         U_ref = 2Φf·r2 the mean stroke speed at the wing's own r2; \
         S the wing area (2-D: per unit span, chord c̄ = S/R); time in c̄/U_ref, \
         one cycle T = 2Φ r2/c̄ = {:.3}. Quasi-steady: wing-power's model (the robofly's measured \
         translational fits, Sane–Dickinson rotational circulation, added mass) on the same kinematics.\n",
        geo.aspect_ratio(),
        geo.r_root() / geo.r_tip(),
        geo.r2_hat(),
        Flapping::fruit_fly(1.0, Rotation::Symmetric)
            .stroke_amplitude()
            .to_degrees(),
        h3.chordwise,
        h3.spanwise,
        h3.steps_per_cycle,
        h2.panels,
        h2.time_divisor,
        h2.les_factor,
        h3.les_factor,
        2.0 * Flapping::fruit_fly(1.0, Rotation::Symmetric).stroke_amplitude() * r2,
    );
    let mut summary = String::from(
        "| rotation | model | C̄_L (last cycle) | C̄_D (last cycle) | C̄_L / C̄_L(2-D) | wall time per cycle (s) |\n|---|---|---|---|---|---|\n",
    );
    let mut cycle_table = format!(
        "| rotation | model | coefficient | {} |\n|---|---|---|{}\n",
        (1..=cycles)
            .map(|k| format!("cycle {k}"))
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(cycles)
    );
    let mut cycles_csv = Table {
        header: ["rotation", "model", "cycle", "c_l", "c_d"]
            .map(String::from)
            .to_vec(),
        rows: Vec::new(),
    };
    let mut last_csv = Table {
        header: ["rotation", "model", "t_over_T", "c_l", "c_d"]
            .map(String::from)
            .to_vec(),
        rows: Vec::new(),
    };
    for (name, rot2, rot3) in rotations() {
        let amplitude = Flapping::fruit_fly(1.0, rot3).stroke_amplitude();
        let period = 2.0 * amplitude * r2;
        let kin3 = Flapping::fruit_fly(period, rot3);
        // The section at r2 moves at φ̇ r2 (U_ref = 1 at r2): the 3-D stroke
        // sampled, so both models see one stroke history.
        let sweep: Vec<f64> = (0..SWEEP_SAMPLES)
            .map(|i| kin3.stroke.eval(period * i as f64 / SWEEP_SAMPLES as f64).1 * r2)
            .collect();
        let kin2 = Hover::new(SampledSweep::new(period, &sweep)?, FruitFlyPitch::new(rot2));
        let qs = quasi_steady_mean_lift(&kin2, 4000)?;

        let t = Instant::now();
        let sol2 = uvlm2d::solve(
            &kin2,
            &h2.clone()
                .with_cycles(cycles as f64)
                .with_reynolds(ROBOFLY_RE),
        )?;
        let secs2 = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let sol3 = uvlm3d::solve(
            &wing,
            &kin3,
            &h3.clone()
                .with_cycles(cycles as f64)
                .with_reynolds(ROBOFLY_RE),
        )?;
        let secs3 = t.elapsed().as_secs_f64();

        let two = {
            let v = sol2.last_cycle();
            let t0 = v.t[0];
            HoverRun {
                cycles: sol2.cycle_means().iter().map(|m| (m.c_l, m.c_d)).collect(),
                last: (0..v.t.len())
                    .map(|i| ((v.t[i] - t0) / period, v.c_l[i], v.c_d[i]))
                    .collect(),
                seconds_per_cycle: secs2 / cycles as f64,
            }
        };
        let three = {
            let h = &sol3.history;
            let last = sol3.last_cycle_steps().unwrap_or(0..0);
            let start = last.start;
            HoverRun {
                cycles: (0..)
                    .map_while(|k| sol3.cycle_means(k))
                    .map(|m| (m.c_l, m.c_d))
                    .collect(),
                last: last
                    .map(|i| ((h.t[i] - h.t[start]) / period, h.c_l[i], h.c_d[i]))
                    .collect(),
                seconds_per_cycle: secs3 / cycles as f64,
            }
        };
        let last = |r: &HoverRun| r.cycles.last().copied().unwrap_or((f64::NAN, f64::NAN));
        let (l2, l3) = (last(&two), last(&three));
        let _ = writeln!(
            summary,
            "| {name} | 2-D (uvlm2d) | {:.3} | {:.3} | 1 | {:.3} |\n\
             | {name} | 3-D (uvlm3d) | {:.3} | {:.3} | {:.3} | {:.3} |\n\
             | {name} | quasi-steady (robofly fits) | {qs:.3} | — | {:.3} | — |",
            l2.0,
            l2.1,
            two.seconds_per_cycle,
            l3.0,
            l3.1,
            l3.0 / l2.0,
            three.seconds_per_cycle,
            qs / l2.0,
        );
        for (model, r) in [("2-D", &two), ("3-D", &three)] {
            for (coef, pick) in [("C_L", 0), ("C_D", 1)] {
                let cells: Vec<String> = r
                    .cycles
                    .iter()
                    .map(|c| format!("{:.3}", if pick == 0 { c.0 } else { c.1 }))
                    .collect();
                let _ = writeln!(
                    cycle_table,
                    "| {name} | {model} | {coef} | {} |",
                    cells.join(" | ")
                );
            }
            for (k, c) in r.cycles.iter().enumerate() {
                cycles_csv.rows.push(vec![
                    name.into(),
                    model.into(),
                    (k + 1).to_string(),
                    csv_float(c.0),
                    csv_float(c.1),
                ]);
            }
            for p in &r.last {
                last_csv.rows.push(vec![
                    name.into(),
                    model.into(),
                    csv_float(p.0),
                    csv_float(p.1),
                    csv_float(p.2),
                ]);
            }
        }
        for (coef, pick) in [("c_l", 0usize), ("c_d", 1)] {
            let pts = |r: &HoverRun| -> Vec<(f64, f64)> {
                r.last
                    .iter()
                    .map(|p| (p.0, if pick == 0 { p.1 } else { p.2 }))
                    .collect()
            };
            let mut series = vec![
                Series::new("2-D (uvlm2d, section at r2)", pts(&two), Mark::Line, 0),
                Series::new(
                    "3-D (uvlm3d, robofly wing)",
                    pts(&three),
                    Mark::ThickLine,
                    1,
                ),
            ];
            if pick == 0 {
                series.push(Series::new(
                    format!("quasi-steady cycle mean {qs:.2}"),
                    vec![(0.0, qs), (1.0, qs)],
                    Mark::Line,
                    4,
                ));
            }
            let label = coef.replace('_', " ").to_uppercase();
            xy_plot(
                &dir.file(&format!("fruit_fly-{name}-{coef}.svg")),
                &format!("robofly hover, {name} rotation, last cycle: {label} per U_ref² at r2"),
                "t/T",
                &label,
                &series,
            )?;
        }
    }
    let _ = writeln!(md, "{summary}");
    let _ = writeln!(
        md,
        "Cycle-by-cycle means (periodicity; the first cycle carries the impulsive start):\n\n{cycle_table}"
    );
    dir.write_table("fruit_fly_cycles.csv", &cycles_csv)?;
    dir.write_table("fruit_fly_last_cycle.csv", &last_csv)?;
    Ok(())
}

/// A design to evaluate: its name, topology and layout.
struct Design {
    name: String,
    topology: Topology,
    layout: Vec<P2>,
}

/// The selected design of a finished workflow run, if `dir` holds one.
fn selected_design(dir: &Path) -> Result<Option<(Design, String)>, FlapError> {
    let path = dir.join("result.json");
    let text = std::fs::read_to_string(&path).map_err(|source| FlapError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let r: WorkflowResult = serde_json::from_str(&text)?;
    let topology = Topology::ALL
        .into_iter()
        .find(|t| t.label() == r.label)
        .ok_or_else(|| {
            FlapError::Config(format!(
                "{} is a run of {}; this comparison evaluates the paper's topologies D, K and C only",
                path.display(),
                r.title
            ))
        })?;
    let Some(i) = r.selected else {
        return Ok(None);
    };
    let rec = r.pareto.get(i).ok_or_else(|| {
        FlapError::Config(format!(
            "{}: the selected design {i} is not in its Pareto set of {}",
            path.display(),
            r.pareto.len()
        ))
    })?;
    let note = format!(
        "selected design #{i} of {} (selected under {})",
        dir.display(),
        model_name(&r.config.aero)
    );
    Ok(Some((
        Design {
            name: format!("{} selected #{i}", topology.label()),
            topology,
            layout: rec.layout.clone(),
        },
        note,
    )))
}

fn model_name(m: &AeroModel) -> String {
    match m {
        AeroModel::Uvlm(c) => format!(
            "the 2-D UVLM, N = {}, N_t = {}{}",
            c.panels,
            c.time_divisor,
            match c.leading_edge {
                uvlm2d::LeadingEdge::Shedding { lesp_crit } => {
                    format!(", LEV shedding at LESP_crit = {lesp_crit}")
                }
                _ => String::new(),
            }
        ),
        AeroModel::QuasiSteady => "the quasi-steady model".into(),
        AeroModel::Uvlm3d(c) => format!("the 3-D UVLM, {} × {}", c.chordwise, c.spanwise),
        AeroModel::Ns2d(m) => format!("the viscous 2-D model, {} × {}", m.n_theta, m.n_mu),
    }
}

/// What one model makes of one design.
struct DesignRow {
    phi0_deg: f64,
    c_l: f64,
    power_w: f64,
    torque_kg_cm: f64,
    target_hz: f64,
    target_power_w: f64,
    target_torque_kg_cm: f64,
    seconds: f64,
    error: Option<String>,
}

fn evaluate(design: &Design, aero: &AeroModel) -> Result<DesignRow, FlapError> {
    let b = Baseline::shipped(design.topology);
    let mut cfg = EvaluatorConfig::paper(design.topology, b.region());
    cfg.aero = aero.clone();
    let ev = Evaluator::new(design.topology, cfg)?;
    let t = Instant::now();
    let d = ev.evaluate_layout_lenient(&design.layout)?;
    let seconds = t.elapsed().as_secs_f64();
    let nan = f64::NAN;
    let mut row = DesignRow {
        phi0_deg: d.kinematics.phi0.to_degrees(),
        c_l: nan,
        power_w: nan,
        torque_kg_cm: nan,
        target_hz: nan,
        target_power_w: nan,
        target_torque_kg_cm: nan,
        seconds,
        error: d.aero_error.clone(),
    };
    if let Some(a) = &d.aero {
        let s = &a.summary;
        row.c_l = s.mean_lift_coefficient;
        row.power_w = s.design_power();
        row.torque_kg_cm = units::newton_metres_to_kg_cm(s.peak_input_torque);
        match s.at_lift(units::gram_force_to_newtons(TARGET_LIFT_GF)) {
            Ok(op) => {
                let u = op.in_builder_units();
                row.target_hz = u.frequency_hz;
                row.target_power_w = u.power_watts;
                row.target_torque_kg_cm = u.peak_torque_kg_cm;
            }
            Err(e) => row.error = Some(e.to_string()),
        }
    }
    Ok(row)
}

/// The D baseline, and a finished run's selected design with its own
/// topology's baseline, plus a sentence saying where they come from.
fn design_list(run: Option<&Path>) -> Result<(Vec<Design>, String), FlapError> {
    let base = Baseline::shipped(Topology::D);
    let mut list = vec![Design {
        name: "D baseline".into(),
        topology: Topology::D,
        layout: base.layout.clone(),
    }];
    let run_dir = run.map_or_else(|| PathBuf::from(DEFAULT_RUN), Path::to_path_buf);
    let note = if run.is_some() || run_dir.join("result.json").exists() {
        match selected_design(&run_dir)? {
            Some((d, note)) => {
                if d.topology != Topology::D {
                    let b = Baseline::shipped(d.topology);
                    list.push(Design {
                        name: format!("{} baseline", d.topology.label()),
                        topology: d.topology,
                        layout: b.layout.clone(),
                    });
                }
                list.push(d);
                note
            }
            None => format!("{} selected no design", run_dir.display()),
        }
    } else {
        format!(
            "no finished run in {} (pass --run DIR): the baseline only",
            run_dir.display()
        )
    };
    Ok((list, note))
}

fn designs(
    dir: &RunDir,
    s: &Settings,
    list: &[Design],
    note: &str,
    md: &mut String,
) -> Result<(), FlapError> {
    let models = [
        (
            format!(
                "2-D UVLM (N = {}, N_t = {}, {} cycles)",
                s.design_2d.panels, s.design_2d.time_divisor, s.design_2d.cycles
            ),
            AeroModel::Uvlm(s.design_2d.clone()),
        ),
        (
            format!(
                "3-D UVLM ({} × {}, {} steps/cycle, {} cycles)",
                s.design_3d.chordwise,
                s.design_3d.spanwise,
                s.design_3d.steps_per_cycle,
                s.design_3d.cycles
            ),
            AeroModel::Uvlm3d(s.design_3d.clone()),
        ),
    ];
    let _ = writeln!(
        md,
        "## Mechanism designs through the evaluator\n\n\
         {note}. 15 Hz, the paper's 22 cm fruit-fly wing (r_a = 3.7425); the 3-D model on the robofly \
         outline stretched to that R²/S, driven by the same sweep and pitch. \
         **Normalization:** C̄_L is the blade-element coefficient of wing-power for both models, \
         L = C_L ½ρ(Ω_ref r̂2 R)²S with r̂2² = 0.472 (the 3-D C_L and torque are converted, \
         see `AeroModel::Uvlm3d`); P̄ is the plain cycle mean of the mechanism power, τ0 the peak input \
         torque; the equal-lift columns rescale the frequency to {TARGET_LIFT_GF} gf per wing, and the \
         saving and the torque change are against the same topology's baseline under the same model.\n"
    );
    let mut table = String::from(
        "| design | model | φ0 (°) | C̄_L | P̄ at 15 Hz (W) | τ0 at 15 Hz (kg·cm) | f at 120 gf (Hz) | P̄ at 120 gf (W) | τ0 at 120 gf (kg·cm) | power saving at equal lift vs baseline (%) | τ0 change at equal lift vs baseline (%) | evaluation time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut csv = Table {
        header: [
            "design",
            "model",
            "phi0_deg",
            "c_l",
            "power_w",
            "peak_torque_kg_cm",
            "target_frequency_hz",
            "target_power_w",
            "target_torque_kg_cm",
            "power_saving_pct",
            "torque_change_pct",
            "seconds",
            "error",
        ]
        .map(String::from)
        .to_vec(),
        rows: Vec::new(),
    };
    for (mname, aero) in &models {
        let rows: Vec<DesignRow> = list
            .iter()
            .map(|d| evaluate(d, aero))
            .collect::<Result<_, _>>()?;
        for (d, r) in list.iter().zip(&rows) {
            // The reference is the same topology's baseline, first in the list.
            let reference = list
                .iter()
                .zip(&rows)
                .find(|(b, _)| b.topology == d.topology)
                .map(|(_, r)| r);
            let saving = reference.map_or(f64::NAN, |b| {
                100.0 * (1.0 - r.target_power_w / b.target_power_w)
            });
            let torque = reference.map_or(f64::NAN, |b| {
                100.0 * (r.target_torque_kg_cm / b.target_torque_kg_cm - 1.0)
            });
            let _ = writeln!(
                table,
                "| {} | {mname} | {:.1} | {:.3} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {:.1} |{}",
                d.name,
                r.phi0_deg,
                r.c_l,
                r.power_w,
                r.torque_kg_cm,
                r.target_hz,
                r.target_power_w,
                r.target_torque_kg_cm,
                saving,
                torque,
                r.seconds,
                r.error
                    .as_ref()
                    .map_or(String::new(), |e| format!(" ({e})"))
            );
            csv.rows.push(vec![
                d.name.clone(),
                mname.clone(),
                csv_float(r.phi0_deg),
                csv_float(r.c_l),
                csv_float(r.power_w),
                csv_float(r.torque_kg_cm),
                csv_float(r.target_hz),
                csv_float(r.target_power_w),
                csv_float(r.target_torque_kg_cm),
                csv_float(saving),
                csv_float(torque),
                csv_float(r.seconds),
                r.error.clone().unwrap_or_default(),
            ]);
        }
    }
    let _ = writeln!(md, "{table}");
    dir.write_table("compare_2d_3d.csv", &csv)?;
    Ok(())
}
