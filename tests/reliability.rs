//! What a new user hits in the first hour (issue "Reliability and the
//! newcomer's first hour"): results of another run are never reused, timings
//! survive resumes, a baseline outside the constraints is a result, an empty
//! Pareto set says why, and the CSV files carry every design variable.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use flapmech::FlapError;
use flapmech::custom::CustomTopology;
use flapmech::output::RunDir;
use flapmech::topology::Topology;
use flapmech::workflow::{WorkflowConfig, WorkflowResult, run, run_space};
use flapmech_app::report::{markdown, write_report};

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("flapmech-rel-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn quick() -> WorkflowConfig {
    let mut c = WorkflowConfig::quick();
    c.progress = false;
    c
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/data")
        .join(name)
}

fn run_file(file: &Path, dir: &RunDir) -> Result<WorkflowResult, FlapError> {
    let topo = CustomTopology::load(file)?;
    let nominal = topo.nominal_layout();
    let region = topo.region();
    run_space(
        Arc::new(topo),
        "reference design",
        &nominal,
        region,
        &quick(),
        dir,
    )
}

#[test]
fn a_directory_with_other_settings_is_refused_and_fresh_starts_over() {
    let path = tmp("settings");
    let dir = RunDir::create(&path).unwrap();
    let first = run(Topology::D, &quick(), &dir).unwrap();
    // Resuming with the same settings is silent and exact, and the stage
    // timings are the accumulated ones, not zeros.
    let again = run(Topology::D, &quick(), &dir).unwrap();
    assert_eq!(again.pareto, first.pareto);
    assert_eq!(again.timings.len(), first.timings.len());
    for ((n1, t1), (n2, t2)) in first.timings.iter().zip(&again.timings) {
        assert_eq!(n1, n2);
        assert!(
            t2 >= t1,
            "stage {n1}: {t2} s after the resume, {t1} s before"
        );
    }
    assert!(again.timings.iter().map(|t| t.1).sum::<f64>() > 0.0);

    let mut other = quick();
    other.pareto_evaluations += 40;
    other.tolerance.samples = 8;
    let err = run(Topology::D, &other, &dir).unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, FlapError::OtherRun { .. }), "{msg}");
    assert!(msg.contains("config.pareto_evaluations"), "{msg}");
    assert!(msg.contains("config.tolerance.samples"), "{msg}");
    assert!(msg.contains("--fresh"), "{msg}");
    // Nothing of the first run was touched.
    let back: WorkflowResult = dir.read_json("result.json").unwrap().unwrap();
    assert_eq!(
        back.config.tolerance.samples,
        first.config.tolerance.samples
    );
    drop(dir);

    // --fresh discards the old results and runs the new settings.
    let dir = RunDir::create(&path).unwrap().fresh(true);
    let fresh = run(Topology::D, &other, &dir).unwrap();
    assert!(fresh.tolerance.iter().all(|t| t.stats.samples == 8));
    assert!(
        fresh.shortlist.iter().all(|t| t.stats.samples == 8),
        "shortlist mixes sample counts"
    );
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

#[test]
fn two_mechanism_files_never_share_a_directory() {
    let path = tmp("files");
    let dir = RunDir::create(&path).unwrap();
    run_file(&data("six_bar.toml"), &dir).unwrap();
    let err = run_file(&data("four_bar_infeasible.toml"), &dir).unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, FlapError::OtherRun { .. }), "{msg}");
    assert!(msg.contains("design_space"), "{msg}");
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

/// The crank-rocker (crank 10, coupler 30, rocker √1300, ground 30
/// mm) swings 40.2° (closed form: the rocker angles where crank and coupler
/// are collinear), far below φ_min = 120°: a result with its violation, not
/// an abort.
#[test]
fn a_baseline_outside_the_constraints_is_a_result() {
    let path = tmp("fourbar");
    let dir = RunDir::create(&path).unwrap();
    let r = run_file(&data("four_bar_infeasible.toml"), &dir).unwrap();
    assert_eq!(r.design_names, ["x3", "y3", "x4", "y4"]);
    let (c, d) = (1300f64.sqrt(), 30.0);
    let rocker = |e: f64| ((d * d + c * c - e * e) / (2.0 * d * c)).acos();
    let swing = rocker(40.0) - rocker(20.0);
    let amp = r
        .baseline
        .violations()
        .into_iter()
        .find(|v| v.0 == "amplitude")
        .expect("amplitude is violated")
        .1;
    assert!(
        (amp - (120f64.to_radians() - swing)).abs() < 1e-6,
        "amplitude violation {amp} vs closed form {}",
        120f64.to_radians() - swing
    );
    assert!(r.baseline.aero_error.is_none() && r.baseline.c_l.is_finite());
    assert!(r.rejections.evaluations > 0);
    write_report(&dir, &r).unwrap();
    let md = markdown(&r);
    assert!(
        md.contains("violates") && md.contains("amplitude by"),
        "{md}"
    );
    assert!(dir.file("report.md").exists());
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

/// An impossible FTI_min rejects every candidate: the run still ends with a
/// report, and the report says which constraint rejected how many.
#[test]
fn an_empty_front_says_which_constraint_rejected_the_candidates() {
    let path = tmp("infeasible");
    let dir = RunDir::create(&path).unwrap();
    let mut cfg = quick();
    cfg.fti_min = 50.0;
    let r = run(Topology::D, &cfg, &dir).unwrap();
    assert!(r.pareto.is_empty() && r.selected.is_none());
    let j = &r.rejections;
    assert_eq!(j.feasible, 0);
    assert!(j.evaluations > 0);
    assert_eq!(
        j.violated[4],
        j.evaluations - j.failed,
        "every evaluated candidate fails FTI"
    );
    let text = write_report(&dir, &r).unwrap();
    let md = markdown(&r);
    assert!(md.contains("No feasible design"), "{md}");
    assert!(md.contains(&format!("fti {}", j.violated[4])), "{md}");
    // The report names the pitch model, and lists only the figures it drew:
    // without a front there is no tolerance cloud, no saving figure.
    assert!(
        md.contains("Pitch: prescribed fruit-fly profile") && md.contains("t_adv = 0"),
        "{md}"
    );
    let figures = text
        .lines()
        .find_map(|l| l.strip_prefix("Figures: "))
        .expect("a Figures line");
    for f in figures.trim_end_matches('.').split(", ") {
        assert!(dir.file(f).exists(), "{f} is listed but was not written");
    }
    for absent in [
        "tolerance_cloud.svg",
        "saving_vs_torque.svg",
        "tolerance_fti.svg",
    ] {
        assert!(!figures.contains(absent), "{figures}");
        assert!(!dir.file(absent).exists());
    }
    assert!(figures.contains("mechanisms.svg"), "{figures}");
    // Failed evaluations point at the model before the box.
    assert_eq!(j.failed, 0);
    assert!(!md.contains("--aero"), "{md}");
    let mut failing = r.clone();
    failing.rejections.failed = 7;
    let advice = flapmech_app::report::no_feasible_design(&failing);
    assert!(
        advice.contains("7 evaluations failed") && advice.contains("(--aero, --pitch) first"),
        "{advice}"
    );
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

/// A reference design that cannot turn (non-Grashof: crank 1, coupler 0.5,
/// rocker 2.06, ground 3 in crank lengths) has no aerodynamics: the reason is
/// recorded in plain words, every saving is NaN, and the workflow completes.
#[test]
fn a_reference_without_aerodynamics_is_recorded_not_fatal() {
    let topo = CustomTopology::load(&data("four_bar_infeasible.toml")).unwrap();
    let mut layout = topo.nominal_layout();
    layout[2] = [1.0, 0.5];
    let region = topo.region();
    let path = tmp("noaero");
    let dir = RunDir::create(&path).unwrap();
    let r = run_space(
        Arc::new(topo),
        "locking reference",
        &layout,
        region,
        &quick(),
        &dir,
    )
    .unwrap();
    let why = r.baseline.aero_error.clone().expect("no aerodynamics");
    assert!(why.contains("regular cycle") && !why.contains('{'), "{why}");
    assert!(r.baseline.power_w.is_nan());
    assert!(r.pareto.iter().all(|d| d.power_saving_pct.is_nan()));
    write_report(&dir, &r).unwrap();
    assert!(markdown(&r).contains("no power-saving reference"));
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

/// A model that fails on the baseline's regular cycle fails on every design
/// (here a UVLM without panels): the run stops at the baseline with the
/// reason instead of a search that collects only failures and ends with
/// "No feasible design… Widen the box".
#[test]
fn a_baseline_whose_solve_fails_stops_the_run() {
    use flapmech::evaluate::AeroModel;
    let path = tmp("nosolve");
    let dir = RunDir::create(&path).unwrap();
    let mut cfg = quick();
    cfg.aero = AeroModel::Uvlm(flapmech::uvlm2d::SolverConfig::default().with_panels(0));
    match run(Topology::D, &cfg, &dir) {
        Err(FlapError::Evaluation(m)) => {
            assert!(
                m.contains("reconstructed baseline's aerodynamics failed"),
                "{m}"
            );
            assert!(m.contains("--aero"), "{m}");
        }
        other => panic!("{other:?}"),
    }
    assert!(!dir.file("baseline.json").exists() && !dir.file("pareto.json").exists());
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

/// What the comparisons accept: a lift coefficient above round-off, a
/// positive finite power, a finite torque; the D baseline passes, and each
/// way a solve can come out unusable is refused.
#[test]
fn aerodynamics_without_lift_or_positive_power_are_unusable() {
    use flapmech::baseline::Baseline;
    use flapmech::evaluate::{Evaluator, EvaluatorConfig};
    use flapmech::workflow::{MIN_LIFT_COEFFICIENT, check_usable};
    let b = Baseline::shipped(Topology::D);
    let mut c = EvaluatorConfig::paper(Topology::D, b.region());
    c.aero = quick().aero;
    let ev = Evaluator::new(Topology::D, c).unwrap();
    let good = ev
        .evaluate_layout(&b.layout, true)
        .unwrap()
        .aero
        .unwrap()
        .summary;
    assert!(check_usable(&good).is_ok());
    assert!(good.mean_lift_coefficient > 1e5 * MIN_LIFT_COEFFICIENT);
    // The 1e30 N·m/rad hinge's front: a wing held across the stroke.
    let mut zero = good;
    zero.mean_lift_coefficient = 1.08e-16;
    zero.mean_lift = 7.9e-17;
    let mut negative = good;
    negative.mean_lift_coefficient = -0.45;
    negative.mean_lift = -0.3;
    let mut nan = good;
    nan.mean_lift = f64::NAN;
    let mut windmill = good;
    windmill.mean_power = -1.26;
    let mut torque = good;
    torque.peak_input_torque = f64::INFINITY;
    for (name, s, word) in [
        ("zero lift", zero, "lift"),
        ("negative lift", negative, "lift"),
        ("NaN lift", nan, "lift"),
        ("negative power", windmill, "power"),
        ("infinite torque", torque, "torque"),
    ] {
        match check_usable(&s) {
            Err(FlapError::Evaluation(m)) => assert!(m.contains(word), "{name}: {m}"),
            other => panic!("{name}: {other:?}"),
        }
    }
}

#[test]
fn csv_files_carry_design_variables_constraints_and_a_baseline_label() {
    let path = tmp("csv");
    let dir = RunDir::create(&path).unwrap();
    let r = run(Topology::D, &quick(), &dir).unwrap();
    let read = |n: &str| std::fs::read_to_string(dir.file(n)).unwrap();
    let pareto = read("pareto.csv");
    let header: Vec<&str> = pareto.lines().next().unwrap().split(',').collect();
    // The coordinates carry their unit, crank lengths.
    for col in [
        "x3_crank",
        "y3_crank",
        "x7_crank",
        "y7_crank",
        "g_link_ratio",
        "g_fti",
        "g_box",
    ] {
        assert!(header.contains(&col), "pareto.csv lacks {col}: {header:?}");
    }
    assert_eq!(pareto.lines().count(), r.pareto.len() + 1);
    let baseline = read("baseline.csv");
    let row = baseline.lines().nth(1).unwrap();
    assert!(row.starts_with("baseline,"), "{row}");
    let seeds = read("seeds.csv");
    let sh: Vec<&str> = seeds.lines().next().unwrap().split(',').collect();
    assert_eq!(sh.len(), 1 + Topology::D.design_len(), "{sh:?}");
    // Values carry at most 15 significant digits: no round-off tails.
    assert!(sh.contains(&"x3_crank"), "{sh:?}");
    let studies = ["tolerance.csv", "shortlist.csv", "recheck.csv"].map(read);
    assert!(
        studies[0]
            .lines()
            .next()
            .unwrap()
            .starts_with("design,tolerance_mm")
    );
    let mut fractional = 0;
    for text in [&pareto, &baseline, &seeds].into_iter().chain(&studies) {
        for field in text.lines().skip(1).flat_map(|l| l.split(',')) {
            if let Ok(v) = field.parse::<f64>() {
                let rounded: f64 = format!("{v:.14e}").parse().unwrap();
                assert_eq!(rounded, v, "{field} has more than 15 significant digits");
                fractional += usize::from(field.contains('.'));
            }
        }
    }
    // Not vacuous: the tables hold fractional values to check.
    assert!(fractional > 100, "{fractional}");
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}

#[test]
fn file_errors_name_the_file_and_a_remedy_without_debug_dumps() {
    let missing = Path::new("/nonexistent-flapmech/mech.toml");
    let err = CustomTopology::load(missing).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("mech.toml") && msg.contains("check the path"),
        "{msg}"
    );
    assert!(!msg.contains("Os {") && !msg.contains("code:"), "{msg}");
    // An --out that is an existing file.
    let f = tmp("a-file");
    std::fs::write(&f, "x").unwrap();
    let err = RunDir::create(&f).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("choose another --out"), "{msg}");
    let _ = std::fs::remove_file(&f);
}

/// A combination no run can use is refused before anything is written:
/// neither the command line (no directory made) nor the library (no
/// fingerprint or settings in the directory) leaves a trace, so the
/// corrected run is not refused as "other settings".
#[test]
fn a_refused_combination_writes_nothing() {
    let out = tmp("refused");
    let _ = std::fs::remove_dir_all(&out);
    let c = flapmech_app::cli::Command::new("deng_pareto", "x");
    let out_s = out.to_string_lossy().into_owned();
    for args in [
        vec!["--fidelity", "multi", "--pitch", "passive", "--out", &out_s],
        vec![
            "--aero",
            "quasi-steady",
            "--pitch",
            "passive",
            "--out",
            &out_s,
        ],
        vec!["--aero", "uvlm3d", "--power", "total", "--out", &out_s],
    ] {
        assert!(
            matches!(c.parse(args.clone()), Err(FlapError::Config(_))),
            "{args:?}"
        );
        assert!(!out.exists(), "{args:?} made {out_s}");
    }
    // The library refuses the same settings before claiming the directory.
    let mut bad = quick();
    bad.fidelity = flapmech::workflow::Fidelity::multi();
    bad.pitch_model =
        flapmech_app::cli::pitch_model(Some(flapmech_app::cli::DEFAULT_HINGE_STIFFNESS));
    bad.power_accounting = flapmech::wing_power::PowerAccounting::Total;
    let dir = RunDir::create(&out).unwrap();
    assert!(matches!(
        run(Topology::D, &bad, &dir),
        Err(FlapError::Config(_))
    ));
    let files: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n != flapmech::output::LOCK_FILE)
        .collect();
    assert!(files.is_empty(), "{files:?}");
    // The corrected run then starts in that directory.
    let r = run(Topology::D, &quick(), &dir).unwrap();
    assert!(!r.pareto.is_empty());
    drop(dir);
    let _ = std::fs::remove_dir_all(&out);
}

/// The README's crank-rocker (`examples/data/four_bar.toml`) is a working
/// example: its reference design meets every constraint and the quick
/// workflow finds feasible designs and selects one (the infeasible one is
/// `four_bar_infeasible.toml`, the rejection report's demonstration).
#[test]
fn the_shipped_four_bar_finds_feasible_designs() {
    let path = tmp("fourbar-ok");
    let dir = RunDir::create(&path).unwrap();
    let r = run_file(&data("four_bar.toml"), &dir).unwrap();
    assert!(
        r.baseline.violations().is_empty(),
        "{:?}",
        r.baseline.violations()
    );
    assert!(!r.pareto.is_empty(), "{}", r.rejections.summary());
    assert!(r.selected.is_some());
    drop(dir);
    let _ = std::fs::remove_dir_all(&path);
}
