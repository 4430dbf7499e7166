//! The D study with a passive wing hinge against the paper's prescribed
//! pitch. Runs (or resumes) five workflows: prescribed pitch and passive
//! pitch at a fixed hinge stiffness in the directories `deng_pareto` uses
//! (`results/deng_pareto/`, `results/deng_pareto-passive/`), passive pitch
//! with the hinge stiffness as an extra design variable of the Pareto
//! search (`results/deng_pareto-passive-stiffness/`, log10 k between
//! [`STIFFNESS`]'s bounds, starting from the fixed stiffness), and with the
//! stop angle as a further one (`results/deng_pareto-passive-stiffness-stop/`,
//! between [`STOP`]'s bounds, starting from 40°), and the last again with the
//! wider [`STOP_WIDE`] range and designs judged by the positive part of the
//! power (`...-stiffness-stop-positive/`); then compares baselines, fronts
//! and selected designs and plots the pitch histories.
//!
//! `cargo run --release -p flapmech-validation -- passive_pareto [--quick] [--pitch passive=<N·m/rad>] [--out DIR]`
//!
//! Writes `passive_vs_prescribed.md` and `pitch_histories.svg` (default
//! `results/passive_pitch_pareto/`). The hinge stiffness is fixed for the
//! whole study (`--pitch passive=<stiffness>`, default
//! [`flapmech_app::cli::DEFAULT_HINGE_STIFFNESS`]); the wing hinges at its
//! leading edge with the paper wing's inertia, between stops at 40°.

use std::fmt::Write as _;

use flapmech::FlapError;
use flapmech::evaluate::{HINGE_STIFFNESS_NAME, HINGE_STOP_NAME};
use flapmech::output::RunDir;
use flapmech::pitch::{StiffnessVariable, StopVariable};
use flapmech::topology::Topology;
use flapmech::wing_power::{PowerAccounting, PowerMean};
use flapmech::workflow::{DesignRecord, Fidelity, WorkflowResult, front_hypervolume};
use flapmech_app::cli::{Command, DEFAULT_HINGE_STIFFNESS, PASSIVE_STOP_DEG, RunArgs, pitch_model};
use flapmech_app::plot::{Mark, Series, xy_plot};
use flapmech_app::report::write_report;
use flapmech_app::run;

/// Bounds of the hinge stiffness as a design variable, N·m/rad: a decade
/// either side of the default 0.05 (the command line's `--design-pitch`).
const STIFFNESS: StiffnessVariable = flapmech_app::cli::DESIGN_STIFFNESS;

/// Bounds of the stop angle as a design variable, degrees from the stroke
/// plane: the translational angles of attack of hovering insects and the
/// robofly's high-lift range, about the default 40°.
const STOP: StopVariable = StopVariable {
    min_deg: 25.0,
    max_deg: 60.0,
};

/// The wider stop range of the last study, which judges designs by the
/// positive part of the power (a drive that cannot take energy back): the
/// study with [`STOP`] and the plain mean went to its 25° bound.
const STOP_WIDE: StopVariable = flapmech_app::cli::DESIGN_STOP;

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "passive_pitch_pareto",
        "The D study with the wing pitching passively on a root hinge against the paper's prescribed pitch: fronts, selected designs, pitch histories.",
    )
    .without_fidelity()
    .invoked_as("cargo run --release -p flapmech-validation -- passive_pareto")
    .main_from(args, compare)
}

fn compare(args: RunArgs) -> Result<(), FlapError> {
    let root = RunDir::create(&args.out)?;
    let runs_in = args.runs_root();
    let stiffness = args.passive_stiffness.unwrap_or(DEFAULT_HINGE_STIFFNESS);
    let mut results = Vec::new();
    // Prescribed; passive with the fixed hinge; the stiffness designed; the
    // stiffness and the stop angle designed; the same with the wider stop
    // range and the positive-part power.
    for (passive, design, stop, positive) in [
        (false, false, false, false),
        (true, false, false, false),
        (true, true, false, false),
        (true, true, true, false),
        (true, true, true, true),
    ] {
        let mut config = args.workflow_config();
        config.fidelity = Fidelity::Full;
        config.pitch_model = pitch_model(passive.then_some(stiffness));
        // Every study by what the drive delivers, the prescribed pitch's
        // actuation included, so that the two pitch models compare.
        config.power_accounting = PowerAccounting::Total;
        config.pitch_design = design.then_some(STIFFNESS);
        config.stop_design = stop.then_some(if positive { STOP_WIDE } else { STOP });
        if positive {
            config.power_mean = PowerMean::PositivePart;
        }
        let tag = match (design, stop, positive) {
            (true, true, true) => Some("stiffness-stop-positive"),
            (true, true, false) => Some("stiffness-stop"),
            (true, false, _) => Some("stiffness"),
            _ => None,
        };
        let dir = RunDir::create(args.workflow_dir(
            &runs_in,
            "deng_pareto",
            &config.fidelity,
            passive.then_some(stiffness),
            tag,
        ))?
        .fresh(args.fresh);
        eprintln!("{}", dir.path().display());
        let r = run(Topology::D, &config, &dir)?;
        write_report(&dir, &r)?;
        results.push(r);
    }
    let text = table(&results, stiffness)?;
    root.write_text("passive_vs_prescribed.md", &text)?;
    figure(&root, &results)?;
    println!("{text}");
    println!(
        "written to {} (and pitch_histories.svg)",
        root.file("passive_vs_prescribed.md").display()
    );
    Ok(())
}

fn alpha_range(d: &DesignRecord) -> String {
    match &d.history {
        Some(h) if !h.alpha.is_empty() => {
            let lo = h.alpha.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = h.alpha.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            format!("{:.0}°–{:.0}°", lo.to_degrees(), hi.to_degrees())
        }
        _ => "—".into(),
    }
}

fn table(runs: &[WorkflowResult], stiffness: f64) -> Result<String, FlapError> {
    // One reference point for every front: the prescribed baseline's.
    let reference = [0.0, 3.0 * runs[0].baseline.power_w];
    let hvs = runs
        .iter()
        .map(|r| front_hypervolume(&r.pareto, reference))
        .collect::<Result<Vec<_>, _>>()?;
    let mut s = format!(
        "# D: passive against prescribed pitch\n\nPassive hinge at the leading edge with the paper wing's membrane inertia, stops at 40°; fixed stiffness {stiffness} N·m/rad, or the stiffness as a design variable between {} and {} N·m/rad (log10), and also the stop angle between {}° and {}° (last column: between {}° and {}°, designs judged by the positive part of the power, a drive that cannot take energy back; every other column by the plain cycle mean). Every value is the 2-D UVLM's; savings and torque changes are against each study's own baseline (the same mechanism with the same pitch model and, for the design-variable studies, the fixed stiffness and stops), at 120 gf per wing.\n\n| | prescribed | passive, fixed stiffness | passive, stiffness designed | passive, stiffness and stop designed | the same, positive-part power |\n|---|---|---|---|---|---|\n",
        STIFFNESS.min,
        STIFFNESS.max,
        STOP.min_deg,
        STOP.max_deg,
        STOP_WIDE.min_deg,
        STOP_WIDE.max_deg
    );
    let row = |s: &mut String, name: &str, f: &dyn Fn(usize, &WorkflowResult) -> String| {
        let cells: Vec<String> = runs.iter().enumerate().map(|(i, r)| f(i, r)).collect();
        let _ = writeln!(s, "| {name} | {} |", cells.join(" | "));
    };
    fn sel(r: &WorkflowResult) -> Option<&DesignRecord> {
        r.selected.map(|i| &r.pareto[i])
    }
    let stiff = |r: &WorkflowResult, d: &DesignRecord| -> String {
        if let Some(v) = entry(r, d, HINGE_STIFFNESS_NAME) {
            format!("{:.4}", 10f64.powf(v))
        } else if r.config.pitch_model.is_prescribed() {
            "—".into()
        } else {
            format!("{stiffness}")
        }
    };
    let stop = |r: &WorkflowResult, d: &DesignRecord| -> String {
        if let Some(v) = entry(r, d, HINGE_STOP_NAME) {
            format!("{v:.1}")
        } else if r.config.pitch_model.is_prescribed() {
            "—".into()
        } else {
            format!("{PASSIVE_STOP_DEG}")
        }
    };
    row(&mut s, "baseline C̄_L", &|_, r| {
        format!("{:.3}", r.baseline.c_l)
    });
    row(&mut s, "baseline L̄ at 15 Hz, N", &|_, r| {
        format!("{:.3}", r.baseline.lift_n)
    });
    row(&mut s, "baseline P̄ at 15 Hz, W", &|_, r| {
        format!("{:.2}", r.baseline.power_w)
    });
    row(&mut s, "baseline P̄ at 120 gf, W", &|_, r| {
        format!("{:.2}", r.baseline.target_power_w)
    });
    row(&mut s, "baseline τ0 at 120 gf, kg·cm", &|_, r| {
        format!("{:.3}", r.baseline.target_torque_kg_cm)
    });
    row(&mut s, "baseline α range", &|_, r| {
        alpha_range(&r.baseline)
    });
    row(
        &mut s,
        "front: designs, hypervolume / prescribed",
        &|i, r| format!("{}, {:.3}", r.pareto.len(), hvs[i] / hvs[0]),
    );
    row(&mut s, "selected design", &|_, r| {
        r.selected.map_or("none".into(), |i| format!("#{i}"))
    });
    row(&mut s, "selected: saving %, τ0 change %", &|_, r| {
        sel(r).map_or("—".into(), |d| {
            format!("{:.2}, {:.2}", d.power_saving_pct, d.torque_change_pct)
        })
    });
    row(&mut s, "selected: P̄ at 120 gf, W", &|_, r| {
        sel(r).map_or("—".into(), |d| format!("{:.2}", d.target_power_w))
    });
    row(&mut s, "selected: hinge stiffness, N·m/rad", &|_, r| {
        sel(r).map_or("—".into(), |d| stiff(r, d))
    });
    row(&mut s, "selected: stop angle, deg", &|_, r| {
        sel(r).map_or("—".into(), |d| stop(r, d))
    });
    row(&mut s, "selected: α range", &|_, r| {
        sel(r).map_or("—".into(), alpha_range)
    });
    row(&mut s, "best saving on the front, %", &|_, r| {
        let b = r
            .pareto
            .iter()
            .map(|d| d.power_saving_pct)
            .fold(f64::NEG_INFINITY, f64::max);
        format!("{b:.2}")
    });
    row(
        &mut s,
        "front's hinge stiffness range, N·m/rad",
        &|_, r| {
            range(r, HINGE_STIFFNESS_NAME, |v| 10f64.powf(v))
                .map_or("—".into(), |(lo, hi)| format!("{lo:.4}–{hi:.4}"))
        },
    );
    row(&mut s, "front's stop angle range, deg", &|_, r| {
        range(r, HINGE_STOP_NAME, |v| v).map_or("—".into(), |(lo, hi)| format!("{lo:.1}–{hi:.1}"))
    });
    Ok(s)
}

/// The design entry called `name` of `d`, if the study has it.
fn entry(r: &WorkflowResult, d: &DesignRecord, name: &str) -> Option<f64> {
    let i = r.design_names.iter().position(|n| n == name)?;
    d.x.get(i).copied()
}

/// The range over the front of the entry called `name`, mapped by `f`.
fn range(r: &WorkflowResult, name: &str, f: impl Fn(f64) -> f64) -> Option<(f64, f64)> {
    let v: Vec<f64> = r
        .pareto
        .iter()
        .filter_map(|d| entry(r, d, name))
        .map(f)
        .collect();
    if v.is_empty() {
        return None;
    }
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some((lo, hi))
}

fn figure(root: &RunDir, runs: &[WorkflowResult]) -> Result<(), FlapError> {
    let phase = |d: &DesignRecord| -> Vec<(f64, f64)> {
        let Some(h) = &d.history else {
            return Vec::new();
        };
        let (t0, n) = (h.t.first().copied().unwrap_or(0.0), h.t.len());
        let span = if n > 1 { h.t[n - 1] - t0 } else { 1.0 };
        h.t.iter()
            .zip(&h.alpha)
            .map(|(t, a)| ((t - t0) / span, a.to_degrees()))
            .collect()
    };
    let names = [
        "prescribed",
        "passive",
        "passive, stiffness designed",
        "passive, stiffness and stop designed",
        "the same, positive-part power",
    ];
    let mut series = vec![
        Series::new(
            "prescribed, baseline",
            phase(&runs[0].baseline),
            Mark::Line,
            4,
        ),
        Series::new("passive, baseline", phase(&runs[1].baseline), Mark::Line, 5),
    ];
    for (c, (r, name)) in runs.iter().zip(names).enumerate() {
        if let Some(i) = r.selected {
            series.push(Series::new(
                format!("{name}, selected #{i}"),
                phase(&r.pareto[i]),
                Mark::ThickLine,
                c,
            ));
        }
    }
    xy_plot(
        &root.file("pitch_histories.svg"),
        "D: pitch angle over the last cycle",
        "t / T",
        "α (deg)",
        &series,
    )
}
