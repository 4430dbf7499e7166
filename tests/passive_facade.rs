//! The facade's passive pitch: a mechanism's sweep drives a wing that
//! pitches on a torsional hinge (uvlm2d's passive solver), with typed
//! errors for models and hinges that cannot do it.

use flapmech::baseline::Baseline;
use flapmech::evaluate::{AeroModel, Evaluator, EvaluatorConfig};
use flapmech::pitch::{PassiveHinge, PitchModel};
use flapmech::topology::Topology;
use flapmech::uvlm2d::SolverConfig;
use std::f64::consts::FRAC_PI_2;

fn config(pitch: PitchModel) -> EvaluatorConfig {
    let b = Baseline::shipped(Topology::D);
    let mut c = EvaluatorConfig::paper(Topology::D, b.region());
    c.aero = AeroModel::Uvlm(
        SolverConfig::default()
            .with_panels(10)
            .with_time_divisor(1)
            .with_cycles(2.0),
    );
    c.pitch_model = pitch;
    c
}

/// The smallest and largest pitch angle of a history, degrees.
fn alpha_range_deg(alpha: &[f64]) -> (f64, f64) {
    let lo = alpha.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = alpha.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo.to_degrees(), hi.to_degrees())
}

fn evaluate(c: EvaluatorConfig) -> Result<flapmech::evaluate::Aero, flapmech::FlapError> {
    let b = Baseline::shipped(Topology::D);
    let ev = Evaluator::new(Topology::D, c)?;
    let d = ev.evaluate_layout(&b.layout, true)?;
    d.aero
        .ok_or_else(|| flapmech::FlapError::Evaluation("no aerodynamics".into()))
}

#[test]
fn the_sweep_flips_a_passive_wing_between_its_stops() {
    let wing = flapmech::wing_power::WingModel::paper();
    let stop = 35.0;
    let hinge = PassiveHinge::membrane_wing(&wing, 0.05)
        .with_damping(1e-4)
        .with_stops(stop);
    let a = evaluate(config(PitchModel::Passive(hinge))).unwrap();
    let h = &a.history;
    let s = &a.summary;
    let (lo, hi) = alpha_range_deg(&h.alpha);
    println!(
        "passive: C̄_L {:.3}, L̄ {:.4} N, P̄ {:.3} W, τ0 {:.4} N·m; α {lo:.1}°…{hi:.1}°",
        s.mean_lift_coefficient, s.mean_lift, s.mean_power, s.peak_input_torque,
    );
    assert!(s.mean_lift.is_finite() && s.mean_power.is_finite());
    // The wing leans into each half-stroke: its leading edge ahead, so α
    // sits below 90° while Ω̃ > 0 and above it while Ω̃ < 0 (mid-stroke
    // samples, away from the flips).
    let vmax = h.sweep.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut seen = [false, false];
    for (v, a) in h.sweep.iter().zip(&h.alpha) {
        if v.abs() > 0.8 * vmax {
            let leaning = if *v > 0.0 {
                *a < FRAC_PI_2
            } else {
                *a > FRAC_PI_2
            };
            assert!(leaning, "Ω̃ = {v:.2}, α = {:.1}°", a.to_degrees());
            seen[usize::from(*v > 0.0)] = true;
        }
    }
    assert!(seen[0] && seen[1]);
    // The stops hold it: a stiff penalty lets it in by a few degrees only.
    assert!(lo > stop - 8.0 && hi < 180.0 - stop + 8.0, "{lo}..{hi}");
    // It is a passive history, not the prescribed one.
    let p = evaluate(config(PitchModel::Prescribed)).unwrap();
    let diff = h
        .alpha
        .iter()
        .zip(&p.history.alpha)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(diff > 0.05, "{diff}");
}

#[test]
fn models_and_hinges_that_cannot_pitch_passively_are_typed_errors() {
    let wing = flapmech::wing_power::WingModel::paper();
    let ok = PassiveHinge::membrane_wing(&wing, 0.05);
    let mut qs = config(PitchModel::Passive(ok));
    qs.aero = AeroModel::QuasiSteady;
    assert!(matches!(evaluate(qs), Err(flapmech::FlapError::Config(_))));
    for bad in [
        PassiveHinge {
            stiffness: 0.0,
            ..ok
        },
        PassiveHinge {
            inertia: -1.0,
            ..ok
        },
        PassiveHinge { pivot: 1.5, ..ok },
        ok.with_stops(95.0),
        ok.with_damping(f64::NAN),
    ] {
        assert!(bad.validate().is_err(), "{bad:?}");
        let r = evaluate(config(PitchModel::Passive(bad)));
        assert!(matches!(r, Err(flapmech::FlapError::Config(_))), "{r:?}");
    }
}

#[test]
fn the_prescribed_model_stays_out_of_saved_settings() {
    let json = serde_json::to_value(config(PitchModel::Prescribed)).unwrap();
    assert!(json.get("pitch_model").is_none());
    let wing = flapmech::wing_power::WingModel::paper();
    let c = config(PitchModel::Passive(PassiveHinge::membrane_wing(
        &wing, 0.05,
    )));
    let back: EvaluatorConfig = serde_json::from_value(serde_json::to_value(&c).unwrap()).unwrap();
    assert_eq!(back.pitch_model, c.pitch_model);
}

#[test]
fn a_quick_passive_workflow_runs_and_refuses_a_quasi_steady_screen() {
    use flapmech::output::RunDir;
    use flapmech::workflow::{Fidelity, WorkflowConfig, run};
    let tmp = |tag: &str| {
        let d = std::env::temp_dir().join(format!("flapmech-passive-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    };
    let mut c = WorkflowConfig::quick();
    c.progress = false;
    c.pitch_model = flapmech_app::cli::pitch_model(Some(0.05));
    c.power_accounting = flapmech::wing_power::PowerAccounting::Total;
    let d = tmp("full");
    let dir = RunDir::create(&d).unwrap();
    let r = run(Topology::D, &c, &dir).unwrap();
    assert!(!r.pareto.is_empty());
    // The report and the printed summary (the same text) say the pitch is
    // passive, with the hinge's values.
    let text = flapmech_app::report::write_report(&dir, &r).unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.file("report.md")).unwrap(),
        text
    );
    let PitchModel::Passive(h) = &c.pitch_model else {
        unreachable!()
    };
    for part in [
        "Pitch: **passive**".to_string(),
        "Power: **total**, sweep and pitch".into(),
        "the plain cycle mean".into(),
        "stiffness 0.05 N·m/rad".into(),
        "at its leading edge".into(),
        format!("stops at {}°", flapmech_app::cli::PASSIVE_STOP_DEG),
        format!(
            "contact stiffness {} N·m/rad and restitution {}",
            h.stop_stiffness, h.stop_restitution
        ),
        format!(
            "{:.2} × the 15 Hz design frequency",
            h.natural_frequency_hz() / 15.0
        ),
    ] {
        assert!(text.contains(&part), "report lacks `{part}`:\n{text}");
    }
    assert!(!text.contains("prescribed fruit-fly"), "{text}");
    assert_lists_the_figures_it_wrote(&dir, &text);
    // The front's pitch is the hinge's: it rotates through 90° and is held
    // near the 40° stops, not the fruit fly's history.
    for p in &r.pareto {
        let h = p.history.as_ref().unwrap();
        let (lo, hi) = alpha_range_deg(&h.alpha);
        assert!(
            lo > 30.0 && lo < 45.0 && hi > 135.0 && hi < 150.0,
            "{lo}..{hi}"
        );
    }
    c.fidelity = Fidelity::multi();
    let m = tmp("multi");
    let e = run(Topology::D, &c, &RunDir::create(&m).unwrap());
    assert!(matches!(e, Err(flapmech::FlapError::Config(_))), "{e:?}");
    // Refused before the directory was claimed.
    assert_no_run_files(&m);
    for x in [d, m] {
        let _ = std::fs::remove_dir_all(x);
    }
}

/// The figures a report lists are exactly the SVG files in its directory.
fn assert_lists_the_figures_it_wrote(dir: &flapmech::output::RunDir, text: &str) {
    let line = text
        .lines()
        .find_map(|l| l.strip_prefix("Figures: "))
        .expect("a Figures line");
    let mut listed: Vec<String> = line
        .trim_end_matches('.')
        .split(", ")
        .map(String::from)
        .collect();
    let mut on_disk: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".svg"))
        .collect();
    listed.sort();
    on_disk.sort();
    assert_eq!(listed, on_disk, "{text}");
}

/// Neither a fingerprint nor the settings: no run claimed `dir`.
fn assert_no_run_files(dir: &std::path::Path) {
    for f in ["fingerprint.json", "config.json", "baseline.json"] {
        assert!(
            !dir.join(f).exists(),
            "{} was written",
            dir.join(f).display()
        );
    }
}

fn temp(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("flapmech-pitfall-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn parse(args: &[&str]) -> Result<flapmech_app::cli::RunArgs, flapmech::FlapError> {
    match flapmech_app::cli::Command::new("deng_pareto", "x").parse(args.iter().copied())? {
        flapmech_app::cli::Parsed::Run(a) => Ok(a),
        flapmech_app::cli::Parsed::Help => panic!("help"),
    }
}

/// The first pitfall: `--aero quasi-steady --pitch passive` (and
/// uvlm3d) ran the whole workflow, exited 0 with "No feasible design…
/// Widen the box". It is refused at the start, by the command line before
/// it makes the output directory, by the settings' validation and by the
/// workflow before it claims a directory it is given.
#[test]
fn a_passive_pitch_with_a_model_that_cannot_integrate_it_is_refused_at_the_start() {
    use flapmech::FlapError;
    use flapmech::output::RunDir;
    use flapmech::workflow::run;
    let out = temp("model");
    let out_s = out.to_str().unwrap();
    for aero in ["quasi-steady", "uvlm3d"] {
        for args in [
            ["--aero", aero, "--pitch", "passive", "--out", out_s],
            ["--pitch", "passive", "--out", out_s, "--aero", aero],
        ] {
            match parse(&args) {
                Err(FlapError::Config(m)) => assert!(m.contains("2-D UVLM"), "{m}"),
                other => panic!("{args:?}: {other:?}"),
            }
            assert!(!out.exists(), "{args:?} made {}", out.display());
        }
        // Each alone is fine.
        assert!(parse(&["--aero", aero]).is_ok());
        let mut c = parse(&["--aero", aero, "--quick"])
            .unwrap()
            .workflow_config();
        c.progress = false;
        c.pitch_model = flapmech_app::cli::pitch_model(Some(0.05));
        assert!(matches!(c.validate(), Err(FlapError::Config(_))), "{aero}");
        let e = run(Topology::D, &c, &RunDir::create(&out).unwrap());
        assert!(matches!(e, Err(FlapError::Config(_))), "{aero}: {e:?}");
        assert_no_run_files(&out);
        // The evaluator refuses it when made, not design by design.
        let mut ec = config(c.pitch_model.clone());
        ec.aero = c.aero.clone();
        let e = Evaluator::new(Topology::D, ec);
        assert!(matches!(e, Err(FlapError::Config(_))), "{aero}: {e:?}");
        let _ = std::fs::remove_dir_all(&out);
    }
    assert!(parse(&["--pitch", "passive"]).is_ok());
}

/// The second pitfall: `--pitch passive=1e30` ran to a front of C̄_L 0.00,
/// 1.8e9 Hz and 6e25 W. The stiffness must give the hinge a natural
/// frequency in vacuo between 0.01 and 100 times the flapping frequency,
/// on the command line, in the settings, in the evaluator and for the
/// stiffness variable's bounds.
#[test]
fn hinge_stiffnesses_outside_the_physical_range_are_refused() {
    use flapmech::FlapError;
    use flapmech::pitch::{HINGE_FREQUENCY_RATIO, StiffnessVariable};
    use flapmech::workflow::WorkflowConfig;
    let f = flapmech::evaluate::DESIGN_FREQUENCY_HZ;
    let PitchModel::Passive(h) = flapmech_app::cli::pitch_model(Some(0.05)) else {
        unreachable!()
    };
    let (lo, hi) = h.stiffness_range(f);
    assert_eq!(flapmech_app::cli::hinge_stiffness_range(), (lo, hi));
    // The ends are the natural-frequency ratios, √(k/I)/2π over f.
    for (k, ratio) in [(lo, HINGE_FREQUENCY_RATIO.0), (hi, HINGE_FREQUENCY_RATIO.1)] {
        let r = PassiveHinge { stiffness: k, ..h }.natural_frequency_hz() / f;
        assert!((r / ratio - 1.0).abs() < 1e-12, "{k}: {r}");
    }
    // The paper wing's: I = m c̄²/3 = 1.45e-6 kg·m², so 1.3e-6 to 1.3e2.
    assert!((lo / 1.289e-6 - 1.0).abs() < 1e-3 && (hi / 128.9 - 1.0).abs() < 1e-3);
    // The default and the study's bounds are well inside.
    let study = StiffnessVariable {
        min: 0.005,
        max: 0.5,
    };
    for k in [
        flapmech_app::cli::DEFAULT_HINGE_STIFFNESS,
        study.min,
        study.max,
        lo,
        hi,
    ] {
        assert!(
            PassiveHinge { stiffness: k, ..h }
                .check_stiffness_range(f)
                .is_ok()
        );
        assert!(parse(&["--pitch", &format!("passive={k}")]).is_ok(), "{k}");
    }
    let mut ec = config(PitchModel::Passive(h));
    ec.pitch_design = Some(study);
    assert!(Evaluator::new(Topology::D, ec).is_ok());
    for k in [1e30, 1.01 * hi, 0.99 * lo, 1e-9] {
        let bad = PassiveHinge { stiffness: k, ..h };
        match parse(&["--pitch", &format!("passive={k}")]) {
            Err(FlapError::Usage(m)) => {
                assert!(
                    m.contains("physical range") && m.contains("natural frequency"),
                    "{m}"
                )
            }
            other => panic!("{k}: {other:?}"),
        }
        let e = Evaluator::new(Topology::D, config(PitchModel::Passive(bad)));
        assert!(matches!(e, Err(FlapError::Config(_))), "{k}: {e:?}");
        let mut c = WorkflowConfig::quick();
        c.pitch_model = PitchModel::Passive(bad);
        assert!(matches!(c.validate(), Err(FlapError::Config(_))), "{k}");
    }
    // Bounds of the stiffness variable: both inside, on the hinge's inertia.
    for (min, max) in [(0.005, 1e3), (1e-7, 0.5)] {
        let v = StiffnessVariable { min, max };
        assert!(v.validate().is_ok());
        let mut ec = config(PitchModel::Passive(h));
        ec.pitch_design = Some(v);
        match Evaluator::new(Topology::D, ec) {
            Err(FlapError::Config(m)) => assert!(m.contains("bounds"), "{m}"),
            other => panic!("{v:?}: {other:?}"),
        }
        let mut c = WorkflowConfig::quick();
        c.pitch_model = PitchModel::Passive(h);
        c.pitch_design = Some(v);
        assert!(matches!(c.validate(), Err(FlapError::Config(_))), "{v:?}");
    }
}

/// A hinge inside the range whose wing tumbles — 1e-5 N·m/rad (f_n =
/// 0.03 f) on soft elastic stops of 2e-3 N·m/rad — showed a negative mean
/// power when only the sweep was counted (the review's "wing giving energy
/// to the drive"): the drive pays the tumble through the pivot, and the
/// total is positive, the sweep's share alone is not.
#[test]
fn a_tumbling_wing_costs_the_drive_power() {
    let wing = flapmech::wing_power::WingModel::paper();
    let hinge = PassiveHinge::membrane_wing(&wing, 1e-5)
        .with_stops(40.0)
        .with_stop_contact(2e-3, 1.0);
    let s = evaluate(config(PitchModel::Passive(hinge)))
        .unwrap()
        .summary;
    let sweep = s.mean_power - s.mean_pitch_power;
    println!(
        "tumbling wing: total {:.3} W = sweep {sweep:.3} W + pitch {:.3} W",
        s.mean_power, s.mean_pitch_power
    );
    assert!(s.mean_power > 0.0 && s.mean_pitch_power > 0.0, "{s:?}");
    assert!(sweep < 0.0, "the sweep alone returns power here: {sweep}");
    assert!(flapmech::workflow::check_usable(&s).is_ok());
}

/// With the stiffness as a design variable, each front design's values are
/// those of a fixed hinge of its own stiffness.
/// A front design of a study with pitch design variables, evaluated again
/// with a fixed hinge (`hinge` of the default passive one, D's geometry
/// entries only), gives the study's lift and peak torque bit for bit.
fn assert_fixed_hinge_agrees(
    aero: &AeroModel,
    d: &flapmech::workflow::DesignRecord,
    hinge: impl Fn(PassiveHinge) -> PassiveHinge,
) {
    let n = Topology::D.design_len();
    let mut ec = EvaluatorConfig::paper(Topology::D, Baseline::shipped(Topology::D).region());
    ec.aero = aero.clone();
    let PitchModel::Passive(h) = flapmech_app::cli::pitch_model(Some(0.05)) else {
        unreachable!()
    };
    ec.pitch_model = PitchModel::Passive(hinge(h));
    let fixed = Evaluator::new(Topology::D, ec).unwrap();
    let a = fixed.evaluate(&d.x[..n], false).unwrap().aero.unwrap();
    assert_eq!(a.summary.mean_lift, d.lift_n);
    assert_eq!(a.summary.peak_input_torque, d.peak_torque_nm);
}

#[test]
fn the_hinge_stiffness_can_be_a_design_variable() {
    use flapmech::output::RunDir;
    use flapmech::pitch::StiffnessVariable;
    use flapmech::workflow::{WorkflowConfig, run};
    let dir = std::env::temp_dir().join(format!("flapmech-passive-k-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let var = StiffnessVariable {
        min: 0.005,
        max: 0.5,
    };
    let mut c = WorkflowConfig::quick();
    c.progress = false;
    c.pitch_model = flapmech_app::cli::pitch_model(Some(0.05));
    c.power_accounting = flapmech::wing_power::PowerAccounting::Total;
    c.pitch_design = Some(var);
    let r = run(Topology::D, &c, &RunDir::create(&dir).unwrap()).unwrap();
    let n = Topology::D.design_len();
    assert_eq!(r.baseline.x.len(), n + 1);
    assert!((r.baseline.x[n] - 0.05f64.log10()).abs() < 1e-12);
    assert_eq!(r.design_names.last().unwrap(), "log10_hinge_stiffness");
    let mut ks = Vec::new();
    for d in [&r.pareto[0], r.pareto.last().unwrap()] {
        let k = 10f64.powf(d.x[n]);
        assert!((0.005..=0.5).contains(&k), "{k}");
        ks.push(k);
        // The design's hinge: its own stiffness, the same stops.
        assert_fixed_hinge_agrees(&c.aero, d, |h| PassiveHinge { stiffness: k, ..h });
    }
    println!("front stiffnesses (first, last): {ks:?}");
    // A stiffness variable needs a passive pitch.
    let mut bad = c.clone();
    bad.pitch_model = PitchModel::Prescribed;
    let d2 = dir.with_extension("bad");
    let e = run(Topology::D, &bad, &RunDir::create(&d2).unwrap());
    assert!(matches!(e, Err(flapmech::FlapError::Config(_))), "{e:?}");
    let bad_bounds = StiffnessVariable { min: 0.5, max: 0.1 };
    assert!(bad_bounds.validate().is_err());
    for x in [dir, d2] {
        let _ = std::fs::remove_dir_all(x);
    }
}

#[test]
fn the_stop_angle_can_be_a_design_variable_with_the_stiffness() {
    use flapmech::evaluate::{HINGE_STIFFNESS_NAME, HINGE_STOP_NAME};
    use flapmech::output::RunDir;
    use flapmech::pitch::{StiffnessVariable, StopVariable};
    use flapmech::workflow::{WorkflowConfig, run};
    let dir = std::env::temp_dir().join(format!("flapmech-passive-stop-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (kv, sv) = (
        StiffnessVariable {
            min: 0.005,
            max: 0.5,
        },
        StopVariable {
            min_deg: 25.0,
            max_deg: 60.0,
        },
    );
    let mut c = WorkflowConfig::quick();
    c.progress = false;
    c.pitch_model = flapmech_app::cli::pitch_model(Some(0.05));
    c.power_accounting = flapmech::wing_power::PowerAccounting::Total;
    c.pitch_design = Some(kv);
    c.stop_design = Some(sv);
    let r = run(Topology::D, &c, &RunDir::create(&dir).unwrap()).unwrap();
    let n = Topology::D.design_len();
    // Geometry, then log10 k, then the stop angle, the baseline's own.
    assert_eq!(r.baseline.x.len(), n + 2);
    assert_eq!(r.design_names[n], HINGE_STIFFNESS_NAME);
    assert_eq!(r.design_names[n + 1], HINGE_STOP_NAME);
    assert!((r.baseline.x[n] - 0.05f64.log10()).abs() < 1e-12);
    assert_eq!(r.baseline.x[n + 1], flapmech_app::cli::PASSIVE_STOP_DEG);
    let b = Baseline::shipped(Topology::D);
    for d in [&r.pareto[0], r.pareto.last().unwrap()] {
        let (k, stop) = (10f64.powf(d.x[n]), d.x[n + 1]);
        assert!((25.0..=60.0).contains(&stop), "{stop}");
        // The same design with a fixed hinge of its stiffness and stops
        // gives the same numbers.
        assert_fixed_hinge_agrees(&c.aero, d, |h| PassiveHinge {
            stiffness: k,
            stop_deg: Some(stop),
            ..h
        });
    }
    let stops: Vec<f64> = r.pareto.iter().map(|d| d.x[n + 1]).collect();
    println!("front stop angles: {stops:?}");
    // The entries land in the hinge, clamped into their bounds.
    let mut ec = config(flapmech_app::cli::pitch_model(Some(0.05)));
    ec.pitch_design = Some(kv);
    ec.stop_design = Some(sv);
    let ev = Evaluator::new(Topology::D, ec).unwrap();
    assert_eq!(ev.design_len(), n + 2);
    let mut x = ev.space().design_from_layout(&b.layout);
    for (entries, k, stop) in [([-1.0, 30.0], 0.1, 30.0), ([3.0, 80.0], 0.5, 60.0)] {
        let mut xd = x.clone();
        xd.extend_from_slice(&entries);
        let e = ev.for_design(&xd).unwrap();
        let PitchModel::Passive(h) = &e.config().pitch_model else {
            unreachable!()
        };
        assert!((h.stiffness - k).abs() < 1e-12 * k, "{}", h.stiffness);
        assert_eq!(h.stop_deg, Some(stop));
    }
    x.push(0.0);
    assert!(ev.for_design(&x).is_err(), "one pitch entry short");
    // A stop-angle variable needs a hinge with stops, and valid bounds.
    let mut ec = config(PitchModel::Passive(PassiveHinge::membrane_wing(
        &flapmech::wing_power::WingModel::paper(),
        0.05,
    )));
    ec.stop_design = Some(sv);
    let e = Evaluator::new(Topology::D, ec);
    assert!(matches!(e, Err(flapmech::FlapError::Config(_))), "{e:?}");
    for bad in [(60.0, 25.0), (0.0, 40.0), (30.0, 90.0), (f64::NAN, 40.0)] {
        let v = StopVariable {
            min_deg: bad.0,
            max_deg: bad.1,
        };
        assert!(v.validate().is_err(), "{bad:?}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_passive_design_flies_its_own_hinge_at_the_target_lift() {
    // The physical hinge flies: flown for 120 gf, the passive wing is
    // solved at the frequency that gives that lift with its stiffness in
    // N·m/rad, not rescaled from 15 Hz by f² (which would stiffen the hinge
    // as f²).
    use flapmech::wing_power::units;
    let wing = flapmech::wing_power::WingModel::paper();
    let hinge = PassiveHinge::membrane_wing(&wing, 0.05).with_stops(40.0);
    let c = config(PitchModel::Passive(hinge));
    let b = Baseline::shipped(Topology::D);
    let ev = Evaluator::new(Topology::D, c.clone()).unwrap();
    let (cycle, k) = ev.kinematics(&b.layout).unwrap();
    let at15 = ev.aero(&cycle, k.phi0).unwrap();
    let target = units::gram_force_to_newtons(120.0);
    let flown = ev
        .aero_for_lift(&cycle, k.phi0, target, at15.clone())
        .unwrap();
    let f_star = flown.summary.flapping.frequency;
    let scaled = at15.summary.at_lift(target).unwrap();
    println!(
        "15 Hz: L̄ {:.4} N; flown: {f_star:.3} Hz, L̄ {:.4} N, P̄ {:.3} W; f²-rescaled: {:.3} Hz, P̄ {:.3} W",
        at15.summary.mean_lift,
        flown.summary.mean_lift,
        flown.summary.mean_power,
        scaled.frequency,
        scaled.mean_power
    );
    assert!((flown.summary.mean_lift / target - 1.0).abs() <= flapmech::evaluate::LIFT_TOLERANCE);
    // A fresh evaluator designed for f* with the same hinge in N·m/rad
    // gives the same wing: the flown result is that hinge's.
    let mut at = c;
    at.frequency = f_star;
    let again = Evaluator::new(Topology::D, at)
        .unwrap()
        .aero(&cycle, k.phi0)
        .unwrap();
    assert_eq!(again.summary.mean_lift, flown.summary.mean_lift);
    assert_eq!(again.summary.mean_power, flown.summary.mean_power);
    // And it is not the f²-rescaled wing (whose hinge would be 15²/f*²
    // times as stiff relative to the flow): the frequencies differ.
    assert!(
        (scaled.frequency / f_star - 1.0).abs() > 5e-3,
        "{} vs {f_star}",
        scaled.frequency
    );
    // A prescribed pitch keeps the design-frequency result.
    let pe = Evaluator::new(Topology::D, config(PitchModel::Prescribed)).unwrap();
    let p15 = pe.aero(&cycle, k.phi0).unwrap();
    assert_eq!(
        pe.aero_for_lift(&cycle, k.phi0, target, p15.clone())
            .unwrap(),
        p15
    );
}
