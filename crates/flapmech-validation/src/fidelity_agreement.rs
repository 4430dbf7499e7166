//! Does the multi-fidelity workflow give the full workflow's answer? For D,
//! K and C it runs (or resumes) both, in the directories the topology
//! examples use (`results/deng_pareto/` and `results/deng_pareto-multi/`,
//! …), and checks the criteria of docs/results.md:
//!
//! 1. the multi-fidelity front, whose every value is the full model's, has
//!    ≥ 99 % of the full front's hypervolume (same reference point: L̄ = 0,
//!    three times the baseline's P̄);
//! 2. the selected design's power saving and torque change are within one
//!    percentage point of the full run's selection;
//! 3. the singular shares agree within their 95 % Wilson intervals (over the
//!    whole front's kinematic tolerance study, and of the selected design);
//!
//! and, separately, whether the cheap model's *differences* between a
//! design and its tolerance samples agree with the full model's: on the
//! full run's own shortlist, the corrected cheap study against the full
//! one (mean saving and torque change within 0.5 pp, same selection).
//!
//! `cargo run --release -p flapmech-validation -- fidelity [--quick] [--out DIR]`

use std::fmt::Write as _;
use std::time::Instant;

use flapmech::FlapError;
use flapmech::baseline::Baseline;
use flapmech::evaluate::{AeroModel, Evaluator, EvaluatorConfig};
use flapmech::output::RunDir;
use flapmech::topology::Topology;
use flapmech::wing_power::units;
use flapmech::workflow::{
    Correction, Fidelity, MultiFidelity, Reference, ToleranceRecord, ToleranceSettings,
    WorkflowConfig, WorkflowResult, front_hypervolume, tolerance_study_corrected,
};
use flapmech_app::cli::{Command, RunArgs};
use flapmech_app::report::write_report;
use tolerance::Share;

/// 95 % normal quantile of the Wilson intervals.
const Z95: f64 = 1.959_964;

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "fidelity_agreement",
        "Runs the full and the multi-fidelity workflow for D, K and C and checks that they agree (front hypervolume, selected design, singular shares, tolerance differences).",
    )
    .without_fidelity()
    .invoked_as("cargo run --release -p flapmech-validation -- fidelity")
    .main_from(args, check)
}

fn example_name(t: Topology) -> &'static str {
    match t {
        Topology::D => "deng_pareto",
        Topology::K => "karasek_pareto",
        Topology::C => "coleman_pareto",
    }
}

fn check(args: RunArgs) -> Result<(), FlapError> {
    let root = RunDir::create(&args.out)?;
    // Without --out, the runs are the topology examples' own.
    let runs_in = args.runs_root();
    let mut table = String::from(
        "| topology | HV multi / full | saving % full → multi (Δ pp) | τ0 change % full → multi (Δ pp) | singular % front, full / multi (95 % Wilson) | singular % selected, full / multi | time s full / multi | agrees |\n|---|---|---|---|---|---|---|---|\n",
    );
    let mut samples_table = String::from(
        "| topology | design | model | saving % full / cheap (Δ pp) | τ0 change % full / cheap (Δ pp) | score full / cheap |\n|---|---|---|---|---|---|\n",
    );
    let mut all_agree = true;
    for t in Topology::ALL {
        let mut result = Vec::new();
        for multi in [false, true] {
            let mut config = args.workflow_config();
            config.fidelity = if multi {
                Fidelity::multi()
            } else {
                Fidelity::Full
            };
            let dir = RunDir::create(args.workflow_dir(
                &runs_in,
                example_name(t),
                &config.fidelity,
                None,
                None,
            ))?
            .fresh(args.fresh);
            eprintln!(
                "{} {}: {}",
                t.label(),
                config.fidelity.name(),
                dir.path().display()
            );
            let r = flapmech_app::run(t, &config, &dir)?;
            write_report(&dir, &r)?;
            result.push(r);
        }
        let (full, multi) = (&result[0], &result[1]);
        let row = compare(full, multi)?;
        all_agree &= row.agrees;
        table.push_str(&row.line(t));
        samples_table.push_str(&samples_check(t, full, &args.workflow_config())?);
    }
    let text = format!(
        "# Multi-fidelity agreement\n\n{table}\nAll criteria met on every topology: {}\n\n## Tolerance differences of the cheap models (the full run's shortlist)\n\n{samples_table}",
        if all_agree { "yes" } else { "no" }
    );
    root.write_text("agreement.md", &text)?;
    println!("{text}");
    println!("written to {}", root.file("agreement.md").display());
    Ok(())
}

/// A share with its 95 % Wilson interval.
type Interval = (Share, (f64, f64));

struct Row {
    hv_ratio: f64,
    saving: (f64, f64),
    torque: (f64, f64),
    front_singular: [Interval; 2],
    selected_singular: [Option<Interval>; 2],
    times: (f64, f64),
    agrees: bool,
}

fn overlap(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 <= b.1 && b.0 <= a.1
}

/// Pooled singular share of a run's kinematic tolerance records.
fn pooled(records: &[&ToleranceRecord]) -> Result<Interval, FlapError> {
    let (mut count, mut total) = (0usize, 0usize);
    for r in records {
        count += (r.stats.singular_pct / 100.0 * r.stats.samples as f64).round() as usize;
        total += r.stats.samples;
    }
    let share = Share {
        name: "singular".into(),
        count,
        total,
        share: if total > 0 {
            count as f64 / total as f64
        } else {
            0.0
        },
    };
    let ci = share
        .wilson_interval(Z95)
        .map_err(|e| FlapError::Evaluation(e.to_string()))?;
    Ok((share, ci))
}

fn compare(full: &WorkflowResult, multi: &WorkflowResult) -> Result<Row, FlapError> {
    let reference = [0.0, 3.0 * full.baseline.power_w];
    let hv_ratio =
        front_hypervolume(&multi.pareto, reference)? / front_hypervolume(&full.pareto, reference)?;
    let sel = |r: &WorkflowResult| {
        r.selected.map_or((f64::NAN, f64::NAN), |i| {
            (r.pareto[i].power_saving_pct, r.pareto[i].torque_change_pct)
        })
    };
    let (sf, sm) = (sel(full), sel(multi));
    let front_singular = [
        pooled(&full.tolerance.iter().collect::<Vec<_>>())?,
        pooled(&multi.tolerance.iter().collect::<Vec<_>>())?,
    ];
    let selected = |r: &WorkflowResult| -> Result<Option<Interval>, FlapError> {
        match r.selected {
            None => Ok(None),
            Some(i) => {
                let recs: Vec<&ToleranceRecord> =
                    r.tolerance.iter().filter(|x| x.stats.design == i).collect();
                pooled(&recs).map(Some)
            }
        }
    };
    let selected_singular = [selected(full)?, selected(multi)?];
    let time = |r: &WorkflowResult| r.timings.iter().map(|(_, s)| s).sum::<f64>();
    let within = |a: f64, b: f64| (a - b).abs() <= 1.0;
    let singular_ok = overlap(front_singular[0].1, front_singular[1].1)
        && match &selected_singular {
            [Some(a), Some(b)] => overlap(a.1, b.1),
            _ => false,
        };
    let agrees = hv_ratio >= 0.99 && within(sf.0, sm.0) && within(sf.1, sm.1) && singular_ok;
    Ok(Row {
        hv_ratio,
        saving: (sf.0, sm.0),
        torque: (sf.1, sm.1),
        front_singular,
        selected_singular,
        times: (time(full), time(multi)),
        agrees,
    })
}

impl Row {
    fn line(&self, t: Topology) -> String {
        let share = |s: &Interval| {
            format!(
                "{:.1} [{:.1}, {:.1}]",
                100.0 * s.0.share,
                100.0 * s.1.0,
                100.0 * s.1.1
            )
        };
        let opt = |s: &Option<Interval>| s.as_ref().map_or("—".into(), share);
        format!(
            "| {} | {:.4} | {:.2} → {:.2} ({:+.2}) | {:.2} → {:.2} ({:+.2}) | {} / {} | {} / {} | {:.0} / {:.0} | {} |\n",
            t.label(),
            self.hv_ratio,
            self.saving.0,
            self.saving.1,
            self.saving.1 - self.saving.0,
            self.torque.0,
            self.torque.1,
            self.torque.1 - self.torque.0,
            share(&self.front_singular[0]),
            share(&self.front_singular[1]),
            opt(&self.selected_singular[0]),
            opt(&self.selected_singular[1]),
            self.times.0,
            self.times.1,
            if self.agrees { "yes" } else { "no" }
        )
    }
}

/// The full run's shortlist studied again with each cheap model carried to
/// the full level by the nominal design's correction, against the full
/// studies.
fn samples_check(
    t: Topology,
    full: &WorkflowResult,
    config: &WorkflowConfig,
) -> Result<String, FlapError> {
    let b = Baseline::shipped(t);
    let reference = Reference {
        power: full.baseline.target_power_w,
        peak_torque: units::kg_cm_to_newton_metres(full.baseline.target_torque_kg_cm),
        target_lift: units::gram_force_to_newtons(full.config.target_lift_gf),
    };
    let settings = ToleranceSettings {
        crank_mm: full.crank_mm,
        ..full.config.tolerance
    };
    let coarse = match &config.aero {
        AeroModel::Uvlm(c) => Some(AeroModel::Uvlm(c.clone().with_panels(10))),
        _ => None,
    };
    let mut models = vec![("quasi-steady", MultiFidelity::default().samples)];
    if let Some(c) = coarse {
        models.push(("UVLM N = 10", c));
    }
    let score = |r: &ToleranceRecord| full.config.selection.score(r);
    let mut out = String::new();
    for (name, model) in models {
        let mut ec = EvaluatorConfig::paper(t, b.region());
        ec.aero = model;
        ec.fti_min = full.config.fti_min;
        let cheap = Evaluator::new(t, ec)?;
        let start = Instant::now();
        let mut best = (f64::NEG_INFINITY, None, f64::NEG_INFINITY, None);
        for f in &full.shortlist {
            let i = f.stats.design;
            let d = &full.pareto[i];
            let nominal = cheap.evaluate_layout(&d.layout, true)?;
            let Some(a) = nominal.aero else {
                let _ = writeln!(
                    out,
                    "| {} | {i} | {name} | no cheap nominal | | |",
                    t.label()
                );
                continue;
            };
            let c = Correction::between([d.lift_n, d.power_w, d.peak_torque_nm], &a.summary)?;
            let r =
                tolerance_study_corrected(&cheap, i, &d.layout, settings, reference, c, &|| {})?;
            let g = |x: Option<f64>| x.unwrap_or(f64::NAN);
            let (fs, cs) = (g(f.stats.saving_mean_pct), g(r.stats.saving_mean_pct));
            let (ft, ct) = (
                g(f.stats.torque_change_mean_pct),
                g(r.stats.torque_change_mean_pct),
            );
            let _ = writeln!(
                out,
                "| {} | {i} | {name} | {fs:.2} / {cs:.2} ({:+.2}) | {ft:.2} / {ct:.2} ({:+.2}) | {:.2} / {:.2} |",
                t.label(),
                cs - fs,
                ct - ft,
                score(f),
                score(&r)
            );
            if score(f) > best.0 {
                best.0 = score(f);
                best.1 = Some(i);
            }
            if score(&r) > best.2 {
                best.2 = score(&r);
                best.3 = Some(i);
            }
        }
        let _ = writeln!(
            out,
            "| {} | selected | {name} | full #{} / cheap #{} | {:.1} s | |",
            t.label(),
            best.1.map_or("—".into(), |i| i.to_string()),
            best.3.map_or("—".into(), |i| i.to_string()),
            start.elapsed().as_secs_f64()
        );
    }
    Ok(out)
}
