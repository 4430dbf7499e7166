//! The prescribed pitch's shape and its levers (mid-stroke angle, rotation
//! duration and advance) as design variables beside the linkage's, from the
//! library and the command line.

use flapmech::FlapError;
use flapmech::baseline::Baseline;
use flapmech::evaluate::{Evaluator, EvaluatorConfig};
use flapmech::output::RunDir;
use flapmech::prescribed::{
    PITCH_ADVANCE_NAME, PITCH_DURATION_NAME, PITCH_MIDSTROKE_NAME, PitchShape, ShapeVariables,
};
use flapmech::topology::Topology;
use flapmech::workflow::{WorkflowConfig, run};
use flapmech_app::cli::Command;

fn rotation(midstroke_deg: f64, duration: f64, advance: f64) -> PitchShape {
    PitchShape::Rotation {
        midstroke_deg,
        duration,
        advance,
    }
}

#[test]
fn the_wing_flies_the_prescribed_shape() {
    // Mid-translation the UVLM's chord sits at the shape's angle, on the
    // D baseline's own (asymmetric) stroke.
    let b = Baseline::shipped(Topology::D);
    let mut c = EvaluatorConfig::paper(Topology::D, b.region());
    c.aero = WorkflowConfig::quick().aero;
    c.pitch_shape = rotation(25.0, 0.2, 0.0);
    let ev = Evaluator::new(Topology::D, c).unwrap();
    let a = ev.evaluate_layout(&b.layout, true).unwrap().aero.unwrap();
    let h = &a.history;
    let vmax = h.sweep.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut seen = 0;
    for (u, alpha) in h.sweep.iter().zip(&h.alpha) {
        // Fast translation is far from both flips (each 0.2 T wide).
        if u.abs() > 0.95 * vmax {
            let expected = if *u > 0.0 { 25.0 } else { 155.0 };
            assert!(
                (alpha.to_degrees() - expected).abs() < 1e-9,
                "{}",
                alpha.to_degrees()
            );
            seen += 1;
        }
    }
    assert!(seen > 4, "{seen}");
    // Scaled to 40°, the fruit fly's profile is the paper's (to round-off).
    let plain = EvaluatorConfig::paper(Topology::D, b.region());
    let mut scaled = plain.clone();
    scaled.pitch_shape = PitchShape::ScaledFruitFly {
        midstroke_deg: 40.0,
    };
    let (cycle, k) = ev.kinematics(&b.layout).unwrap();
    let p = Evaluator::new(Topology::D, plain).unwrap();
    let s = Evaluator::new(Topology::D, scaled).unwrap();
    let (kp, ks) = (
        p.hover_kinematics(&cycle, k.phi0).unwrap(),
        s.hover_kinematics(&cycle, k.phi0).unwrap(),
    );
    for i in 0..50 {
        let t = i as f64 * 0.23;
        let (a, b) = (
            flapmech::uvlm2d::Kinematics::state(&kp, t),
            flapmech::uvlm2d::Kinematics::state(&ks, t),
        );
        assert!((a.alpha - b.alpha).abs() < 1e-12);
    }
}

#[test]
fn the_prescribed_pitch_levers_are_design_variables() {
    let dir = std::env::temp_dir().join(format!("flapmech-shape-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut c = WorkflowConfig::quick();
    c.progress = false;
    c.pitch_shape = rotation(40.0, 0.2, 0.0);
    c.shape_design = Some(ShapeVariables::all());
    let r = run(Topology::D, &c, &RunDir::create(&dir).unwrap()).unwrap();
    let n = Topology::D.design_len();
    assert_eq!(
        &r.design_names[n..],
        [
            PITCH_MIDSTROKE_NAME,
            PITCH_DURATION_NAME,
            PITCH_ADVANCE_NAME
        ]
    );
    assert_eq!(&r.baseline.x[n..], [40.0, 0.2, 0.0]);
    // Each front design's values are those of a fixed shape of its own
    // entries, bit for bit.
    for d in [&r.pareto[0], r.pareto.last().unwrap()] {
        let b = Baseline::shipped(Topology::D);
        let mut ec = EvaluatorConfig::paper(Topology::D, b.region());
        ec.aero = c.aero.clone();
        ec.pitch_shape = rotation(d.x[n], d.x[n + 1], d.x[n + 2]);
        let fixed = Evaluator::new(Topology::D, ec).unwrap();
        let a = fixed.evaluate(&d.x[..n], false).unwrap().aero.unwrap();
        assert_eq!(a.summary.mean_lift, d.lift_n);
        assert_eq!(a.summary.peak_input_torque, d.peak_torque_nm);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn shape_variables_need_the_shape_and_pitch_they_act_on() {
    let b = Baseline::shipped(Topology::D);
    let base = EvaluatorConfig::paper(Topology::D, b.region());
    let try_with = |shape: PitchShape, vars: ShapeVariables, passive: bool| {
        let mut c = base.clone();
        c.pitch_shape = shape;
        c.shape_design = Some(vars);
        if passive {
            c.pitch_model = flapmech_app::cli::pitch_model(Some(0.05));
        }
        Evaluator::new(Topology::D, c).map(|_| ())
    };
    let all = ShapeVariables::all();
    let angle_only = ShapeVariables {
        midstroke_deg: all.midstroke_deg,
        ..ShapeVariables::default()
    };
    assert!(try_with(rotation(30.0, 0.2, 0.0), all, false).is_ok());
    assert!(
        try_with(
            PitchShape::ScaledFruitFly {
                midstroke_deg: 30.0
            },
            angle_only,
            false
        )
        .is_ok()
    );
    for (shape, vars, passive) in [
        (PitchShape::FruitFly, angle_only, false),
        (
            PitchShape::ScaledFruitFly {
                midstroke_deg: 30.0,
            },
            all,
            false,
        ),
        (rotation(30.0, 0.2, 0.0), all, true),
        (rotation(95.0, 0.2, 0.0), all, false),
        (rotation(30.0, 0.7, 0.0), all, false),
    ] {
        assert!(
            matches!(try_with(shape, vars, passive), Err(FlapError::Config(_))),
            "{shape:?} {vars:?} {passive}"
        );
    }
    let mut bad = all;
    bad.midstroke_deg = Some(flapmech::prescribed::Bounds {
        min: 50.0,
        max: 20.0,
    });
    assert!(try_with(rotation(30.0, 0.2, 0.0), bad, false).is_err());
}

#[test]
fn the_command_line_sets_power_and_pitch_options() {
    let c = Command::new("t", "test");
    let parse = |args: &[&str]| match c.parse(args.iter().copied()) {
        Ok(flapmech_app::cli::Parsed::Run(a)) => Ok(a),
        Ok(other) => panic!("{other:?}"),
        Err(e) => Err(e),
    };
    let a = parse(&[
        "--pitch-shape",
        "rotation=30,0.2,0.05",
        "--design-pitch",
        "--power",
        "total",
        "--recovery",
        "0.5",
        "--quick",
    ])
    .unwrap();
    let w = a.workflow_config();
    assert_eq!(w.pitch_shape, rotation(30.0, 0.2, 0.05));
    assert_eq!(w.shape_design, Some(ShapeVariables::all()));
    assert_eq!(
        w.power_accounting,
        flapmech::wing_power::PowerAccounting::Total
    );
    assert_eq!(
        w.power_mean,
        flapmech::wing_power::PowerMean::Regenerative { recovery: 0.5 }
    );
    // Named in the default directory, so another study never resumes it.
    let name = a.out.to_string_lossy().to_string();
    assert!(
        name.contains("rot30_0.2_0.05") && name.contains("designpitch"),
        "{name}"
    );
    // The plain fruit fly's angle becomes a variable through its scaled form.
    let w = parse(&["--design-pitch"]).unwrap().workflow_config();
    assert_eq!(
        w.pitch_shape,
        PitchShape::ScaledFruitFly {
            midstroke_deg: 40.0
        }
    );
    // A passive pitch: total power, hinge stiffness and stop searched.
    let w = parse(&["--pitch", "passive", "--design-pitch"])
        .unwrap()
        .workflow_config();
    assert_eq!(
        w.power_accounting,
        flapmech::wing_power::PowerAccounting::Total
    );
    assert!(w.pitch_design.is_some() && w.stop_design.is_some());
    for bad in [
        &["--power", "half"][..],
        &["--recovery", "1.5"],
        &["--recovery", "x"],
        &["--pitch-shape", "rotation=30,0.2"],
        &["--pitch-shape", "scaled=95"],
        &["--pitch-shape", "square"],
        &["--pitch", "passive", "--power", "sweep"],
        &["--aero", "quasi-steady", "--power", "total"],
    ] {
        assert!(parse(bad).is_err(), "{bad:?}");
    }
}
