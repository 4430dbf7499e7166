//! The robofly wing revolving at a constant angle of attack against the
//! robofly's measured steady force coefficients (Dickinson et al. 1999 fits,
//! REFERENCE §6), 170° into the revolution (Re 136, both per U at r2 and the
//! wing area), and the same wing's steady lattice against Helmbold's
//! low-aspect-ratio lifting-surface formula.
//!
//! The revolving case is a model-against-experiment check, not an identity:
//! the attached lattice with Polhamus suction (η = 0.2) misses part of the
//! leading-edge vortex's lift (−10 % at 20°–40°, −24 % at 60°,
//! docs/validation.md) and all of the viscous drag at small angles.

use uvlm3d::{Revolving, SolverConfig, SpanSpacing, WakeLimit, Wing, solve, steady_wing};

fn revolve(deg: f64) -> (f64, f64) {
    let wing = Wing::robofly();
    let r2 = wing.resolve().unwrap().r2();
    let motion = Revolving::unit_speed_at(r2, deg.to_radians(), 1.0);
    let t = 0.5 + 170f64.to_radians() * r2;
    let cfg = SolverConfig::default()
        .with_time(0.1, t + 0.2)
        .with_reynolds(136.0)
        .with_wake_limit(WakeLimit::Unlimited);
    let sol = solve(&wing, &motion, &cfg).unwrap();
    let k = (t / sol.dt).round() as usize;
    (sol.history.c_l[k], sol.history.c_d[k])
}

#[test]
fn revolving_wing_against_the_robofly_fits() {
    for deg in [20.0f64, 30.0, 40.0] {
        let (cl, cd) = revolve(deg);
        let fl = 0.225 + 1.58 * (2.13 * deg - 7.20).to_radians().sin();
        let fd = 1.92 - 1.55 * (2.04 * deg - 9.82).to_radians().cos();
        println!("{deg}°: C_L {cl:.3} (fit {fl:.3}), C_D {cd:.3} (fit {fd:.3})");
        // Oracle: the measurement, in a two-sided band of ±15 % about the
        // fit. Below, the band holds the model's known shortfall (the part
        // of the leading-edge vortex's lift the attached lattice with
        // η = 0.2 does not carry: 10–13 % at 20°–40°) with a few per cent
        // to spare; above, the same width, so a model that recovers the
        // missing lift passes, while one that overshoots the experiment by
        // more than the model's own known error fails. (At 0.1 step this
        // run gives 0.87–0.90 of the fit.)
        assert!(
            (cl / fl - 1.0).abs() < 0.15,
            "{deg}°: C_L {cl} vs the fit's {fl}"
        );
        // Plumbing, not physics: above the critical angle every force is
        // normal to the plate, so C_D/C_L = tan α holds by construction for
        // any circulation. It checks that the force is turned normal and
        // resolved into lift and drag with the right angle — what
        // revolving-wing experiments show too (Usherwood & Ellington 2002:
        // C_H/C_V ≈ tan α). The magnitude is checked by the band above and
        // the lattice by `the_robofly_lattice_has_helmbolds_lift_slope`.
        let ratio = cd / cl;
        let tan = deg.to_radians().tan();
        assert!(
            (ratio - tan).abs() < 1e-9 * tan,
            "{deg}°: {ratio} vs tan α {tan}"
        );
    }
}

#[test]
fn the_robofly_lattice_has_helmbolds_lift_slope() {
    // Oracle: Helmbold's closed form 2πA/(2 + √(A² + 4)) for the lift slope
    // of a straight wing of low aspect ratio A, here the robofly wing's own
    // geometric aspect ratio (its span is R − r_root: the root is cut off at
    // 0.25 R), translating as a lone wing. Helmbold assumes elliptic
    // loading, which gives the largest slope at a given A (lifting-line
    // theory's factor 1 + τ, τ ≥ 0, on the induced part), and is good to
    // about 2 % near A = 1 (tests/steady.rs); hence +2 % above. The
    // robofly's loading is not elliptic (a loaded straight root edge): τ of
    // up to 0.14 takes 6 % off the lifting-line slope at this A, hence −6 %
    // below. The 12 × 80 lattice is converged to well under 1 % (the
    // docs/validation.md steady table). Measured: 2.727 against 2.817.
    let g = Wing::robofly().resolve().unwrap();
    let span = g.r_tip() - g.r_root();
    let a = span * span / g.area();
    let helmbold = 2.0 * std::f64::consts::PI * a / (2.0 + (a * a + 4.0).sqrt());
    let slope = steady_wing(&Wing::robofly(), 12, 80, SpanSpacing::Cosine)
        .unwrap()
        .lift_slope;
    println!("robofly, A = {a:.3}: lattice {slope:.4}, Helmbold {helmbold:.4}");
    let ratio = slope / helmbold;
    assert!(
        (0.94..1.02).contains(&ratio),
        "{slope} vs Helmbold {helmbold} (A = {a})"
    );
}
