//! The instruction-set knob (`kernel::set_simd`, `UVLM2D_SIMD`): every
//! level the CPU has must give the default's answer to round-off, both for
//! the pair kernel (oracle: the direct O(n²) double sum written from the
//! formula) and for the paper's standard hover solve. The knob is
//! process-wide, so everything that sets it is in this file's one test; the
//! environment variable is checked in a child process.

use uvlm2d::kernel::{SimdLevel, set_simd, simd_level, wake_self_induction};
use uvlm2d::{FruitFlyPitch, Hover, PitchRotation, SinusoidalSweep, SolverConfig, solve};

/// The direct double sum of the Vatistas n = 2 velocities (pair core: the
/// mean of the two r_c²).
fn direct(x: &[f64], z: &[f64], g: &[f64], c2: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let (mut ux, mut uz) = (vec![0.0; n], vec![0.0; n]);
    for k in 0..n {
        for i in (0..n).filter(|&i| i != k) {
            let (dx, dz) = (x[k] - x[i], z[k] - z[i]);
            let r2 = dx * dx + dz * dz;
            let s = 0.5 * (c2[i] + c2[k]);
            let f = g[i] / (std::f64::consts::TAU * (r2 * r2 + s * s).sqrt());
            ux[k] -= dz * f;
            uz[k] += dx * f;
        }
    }
    (ux, uz)
}

/// The levels this CPU can run, best first.
fn available() -> Vec<SimdLevel> {
    set_simd(None);
    match simd_level() {
        SimdLevel::V4 => vec![SimdLevel::V4, SimdLevel::V3, SimdLevel::Scalar],
        SimdLevel::V3 => vec![SimdLevel::V3, SimdLevel::Scalar],
        SimdLevel::Scalar => vec![SimdLevel::Scalar],
    }
}

#[test]
fn every_level_gives_the_default_answer_to_round_off() {
    let levels = available();
    let best = levels[0];
    // A request above what the CPU has falls back to the best it has.
    set_simd(Some(SimdLevel::V4));
    assert_eq!(simd_level(), best);

    let n = 517;
    let x: Vec<f64> = (0..n)
        .map(|i| 0.01 * i as f64 + (i as f64 * 0.37).sin())
        .collect();
    let z: Vec<f64> = (0..n).map(|i| 0.5 * (i as f64 * 0.013).cos()).collect();
    let g: Vec<f64> = (0..n).map(|i| 0.01 * (i as f64 * 0.1).sin()).collect();
    let c2: Vec<f64> = (0..n).map(|i| 1e-4 * i as f64).collect();
    let (ex, ez) = direct(&x, &z, &g, &c2);
    let scale = ex.iter().chain(&ez).fold(0.0f64, |m, v| m.max(v.abs()));

    let kin = Hover::new(
        SinusoidalSweep::standard(),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    );
    let cfg = SolverConfig::default().with_cycles(1.0);
    set_simd(None);
    let reference = solve(&kin, &cfg).unwrap();
    let ref_cl = &reference.history.c_l;
    let cl_scale = ref_cl.iter().fold(0.0f64, |m, v| m.max(v.abs()));

    for level in levels {
        set_simd(Some(level));
        assert_eq!(simd_level(), level);
        let (mut ux, mut uz) = (vec![0.0; n], vec![0.0; n]);
        wake_self_induction(&x, &z, &g, &c2, &mut ux, &mut uz);
        let worst = ux
            .iter()
            .zip(&ex)
            .chain(uz.iter().zip(&ez))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!(
            "{level:?}: kernel vs direct sum {:.2e} of {scale:.2e}",
            worst
        );
        assert!(worst < 1e-12 * scale, "{level:?}: {worst:e}");

        let sol = solve(&kin, &cfg).unwrap();
        let dev = sol
            .history
            .c_l
            .iter()
            .zip(ref_cl)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!(
            "{level:?}: standard case, 1 cycle: max |ΔC_L| {dev:.2e} of {cl_scale:.3}, C̄_L {:.6}",
            sol.means().c_l
        );
        assert_eq!(sol.history.c_l.len(), ref_cl.len());
        // Measured: 4.5e-13 of 5.4 (V3 and scalar against V4).
        assert!(dev < 1e-10 * cl_scale, "{level:?}: {dev:e}");
        if best == SimdLevel::V4 && level != best {
            // The forced level really ran: only V4 refines vrsqrt14pd.
            assert!(dev > 0.0, "{level:?} gave V4's bits");
        }
    }
    set_simd(None);
    assert_eq!(simd_level(), best);
}

#[test]
fn the_environment_variable_selects_the_level() {
    // In the child: report the level the environment gave.
    if std::env::var_os("UVLM2D_SIMD_CHILD").is_some() {
        println!("level={:?}", simd_level());
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let child = |value: &str| {
        let out = std::process::Command::new(&exe)
            .args([
                "the_environment_variable_selects_the_level",
                "--exact",
                "--nocapture",
                "--test-threads=1",
            ])
            .env("UVLM2D_SIMD", value)
            .env("UVLM2D_SIMD_CHILD", "1")
            .output()
            .unwrap();
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        (text, err)
    };
    assert!(child("scalar").0.contains("level=Scalar"));
    assert!(child("SCALAR").0.contains("level=Scalar"));
    let (auto, _) = child("auto");
    let (bad, warning) = child("avx9000");
    // An unknown value is reported and ignored.
    assert!(warning.contains("ignoring UVLM2D_SIMD"), "{warning}");
    let best = auto
        .split("level=")
        .nth(1)
        .unwrap()
        .split_whitespace()
        .next();
    assert_eq!(
        bad.split("level=")
            .nth(1)
            .unwrap()
            .split_whitespace()
            .next(),
        best
    );
    if best != Some("Scalar") {
        assert!(child("v3").0.contains("level=V3"));
    }
}

#[test]
fn level_names_parse() {
    assert_eq!(SimdLevel::parse("v4"), Ok(Some(SimdLevel::V4)));
    assert_eq!(SimdLevel::parse(" V3 "), Ok(Some(SimdLevel::V3)));
    assert_eq!(SimdLevel::parse("scalar"), Ok(Some(SimdLevel::Scalar)));
    assert_eq!(SimdLevel::parse("auto"), Ok(None));
    assert_eq!(SimdLevel::parse(""), Ok(None));
    assert_eq!(SimdLevel::parse("avx2"), Err("avx2".to_string()));
}
