//! Leading-edge vortex shedding against published Navier–Stokes results and
//! measurements (data and sources: `data/lev/README.md`). The bands are the
//! measured agreement with a margin; what they pin is that shedding moves the
//! model towards the references where the attached model misses them.
//! Tables and figures: the `lev` harness of flapmech-validation and
//! docs/validation.md.

use std::f64::consts::PI;
use std::path::PathBuf;

use uvlm2d::{
    HarmonicPlungePitch, Kinematics, LeadingEdge, PitchRamp, SolverConfig, WakeLimit, solve,
};

struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
}

fn curve(name: &str, col: usize) -> Curve {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data/lev")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut c = Curve {
        x: Vec::new(),
        y: Vec::new(),
    };
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
        c.x.push(v[0]);
        c.y.push(v[col]);
    }
    c
}

fn rms(t: &[f64], y: &[f64], r: &Curve) -> f64 {
    let (mut s, mut n) = (0.0, 0.0);
    for (&x, &v) in r.x.iter().zip(&r.y) {
        if x >= t[0] && x <= t[t.len() - 1] {
            let i = t.partition_point(|&a| a < x).clamp(1, t.len() - 1);
            let w = (x - t[i - 1]) / (t[i] - t[i - 1]);
            s += (y[i - 1] * (1.0 - w) + y[i] * w - v).powi(2);
            n += 1.0;
        }
    }
    assert!(n > 10.0, "too few reference points in range");
    (s / n).sqrt()
}

/// Eldredge's ramp–hold–return to 25° (K = 0.11, a = 11, pivot at the LE),
/// SD7003 at Re = 3·10⁴ taken as a flat plate, LESP_crit = 0.18 as Ramesh et
/// al. use: the shed LEV moves the centre of pressure aft as in the
/// experiment and the Navier–Stokes run, which the attached model cannot do.
/// Measured at N = 20, N_t = 2: C_m rms 0.16 (NS) / 0.13 (exp.) with shedding
/// against 0.26 / 0.20 attached; C_l and C_d within 0.4 of both references
/// for either model.
#[test]
fn ramp_to_25_degrees_matches_the_measured_moment_with_shedding() {
    let ramp = PitchRamp::new(25f64.to_radians(), 0.11, 11.0).unwrap();
    let run = |le| {
        let cfg = SolverConfig::default()
            .with_pivot(0.0)
            .with_reynolds(3.0e4)
            .with_duration(ramp.natural_duration())
            .with_wake_limit(WakeLimit::Unlimited)
            .with_leading_edge(le);
        let h = solve(&ramp, &cfg).unwrap().history;
        let cd: Vec<f64> = h.c_h.iter().map(|c| -c).collect();
        let cm: Vec<f64> = h
            .c_m
            .iter()
            .zip(&h.c_f)
            .map(|(m, f)| m + 0.25 * f)
            .collect();
        (h, cd, cm)
    };
    let (att, att_cd, att_cm) = run(LeadingEdge::Attached);
    let (shed, shed_cd, shed_cm) = run(LeadingEdge::Shedding { lesp_crit: 0.18 });
    for (file, cm_band) in [("ramesh_pr25_cfd.csv", 0.20), ("ramesh_pr25_exp.csv", 0.16)] {
        let (cl, cd, cm) = (curve(file, 2), curve(file, 3), curve(file, 4));
        let (m_shed, m_att) = (rms(&shed.t, &shed_cm, &cm), rms(&att.t, &att_cm, &cm));
        assert!(m_shed < cm_band, "{file}: C_m rms {m_shed}");
        assert!(
            m_shed < 0.8 * m_att,
            "{file}: C_m rms {m_shed} vs attached {m_att}"
        );
        for (what, t, y, r) in [
            ("C_l shedding", &shed.t, &shed.c_l, &cl),
            ("C_l attached", &att.t, &att.c_l, &cl),
            ("C_d shedding", &shed.t, &shed_cd, &cd),
            ("C_d attached", &att.t, &att_cd, &cd),
        ] {
            let e = rms(t, y, r);
            assert!(e < 0.4, "{file}: {what} rms {e}");
        }
    }
    // The LEV starts during the ramp, once the pitch rate and angle have
    // built the LESP up to 0.18, and not before the motion starts (t = 1).
    let first = shed.gamma_lev.iter().position(|g| *g != 0.0).unwrap();
    let t_first = shed.t[first];
    assert!(
        t_first > 1.0 && t_first < 1.0 + 25f64.to_radians() / 0.22,
        "{t_first}"
    );
}

/// Kinsey & Dumas' pitch–plunge (h0 = c, θ0 = 76.33°, f c/U = 0.12, pivot c/3,
/// NACA 0015 at Re = 1100, LESP_crit = 0.19): both uvlm2d models lead the
/// Navier–Stokes history by about 0.07 T in the second half of each stroke
/// (docs/validation.md), but shedding is closer. Measured at N = 20, N_t = 2:
/// C_l rms 1.65 shedding, 1.93 attached (LDVM 0.78); C_d rms 1.06 / 1.06.
#[test]
fn pitch_plunge_lift_is_closer_to_navier_stokes_with_shedding() {
    let kd = HarmonicPlungePitch::with_reduced_frequency(0.377)
        .plunge(1.0)
        .pitch(76.33f64.to_radians(), PI / 2.0);
    let period = kd.period().unwrap();
    let (cl_ref, cd_ref) = (
        curve("kinsey_dumas_cl.csv", 1),
        curve("kinsey_dumas_cd.csv", 1),
    );
    let err = |le| {
        let cfg = SolverConfig::default()
            .with_pivot(1.0 / 3.0)
            .with_reynolds(1100.0)
            .with_cycles(3.0)
            .with_leading_edge(le);
        let h = solve(&kd, &cfg).unwrap().history;
        let i0 = h.t.partition_point(|&t| t < 2.0 * period);
        let t: Vec<f64> = h.t[i0..]
            .iter()
            .map(|t| (t - 2.0 * period) / period)
            .collect();
        let cd: Vec<f64> = h.c_h[i0..].iter().map(|c| -c).collect();
        (rms(&t, &h.c_l[i0..], &cl_ref), rms(&t, &cd, &cd_ref))
    };
    let (cl_att, cd_att) = err(LeadingEdge::Attached);
    let (cl_shed, cd_shed) = err(LeadingEdge::Shedding { lesp_crit: 0.19 });
    assert!(
        cl_shed < 0.95 * cl_att,
        "C_l rms {cl_shed} vs attached {cl_att}"
    );
    assert!(
        cl_shed < 2.0 && cd_shed < 1.3,
        "rms C_l {cl_shed}, C_d {cd_shed}"
    );
    assert!(cd_att < 1.3, "{cd_att}");
}
