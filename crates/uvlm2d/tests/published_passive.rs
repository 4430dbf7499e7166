//! Passive pitch against published studies (issue #15): sign and trend
//! checks only, because the papers' numbers are in figures and body text
//! that are not available here (only their abstracts are); see
//! docs/validation.md, "Passive pitch against published studies (trends)",
//! for the tables and docs/conventions.md (passive pitch) for the
//! definitions.
//!
//! * Bergou, Xu & Wang (2007), "Passive wing pitch reversal in insect
//!   flight", J. Fluid Mech. 591, 321–337, abstract: "in all the cases
//!   studied here, the net rotational power is negative, signifying that
//!   the fluid force assists rather than resists the wing pitching".
//!   Checked on the PRESCRIBED fruit-fly hover kinematics (three rotation
//!   timings, pivots 0, 0.1 and 0.25 c, a massless wing and the project's
//!   membrane wing): the cycle mean of the power the hinge would have to
//!   supply, P_rot = −(C_M,aero + C_M,inertial) α̇.
//! * Ishihara, Horie & Denda (2009), "A two-dimensional computational study
//!   on the fluid–structure interaction cause of wing pitch changes in
//!   dipteran flapping flight", J. Exp. Biol. 212, 1–10, abstract: "Given
//!   sinusoidal flapping with a frequency below the natural frequency of
//!   the wing torsion, the resulting passive pitching in the steady state,
//!   under fluid damping, is approximately sinusoidal with the advanced
//!   phase shift." Checked with `solve_passive` on a sinusoidal sweep about
//!   a leading-edge pivot, sweeping the hinge stiffness through the
//!   natural frequency.
//!
//! Neither claim is a number, so each test counts the cases that agree
//! with it (stated thresholds), prints "agree N of M", and asserts N at or
//! above a floor: what the model achieves now, so an improvement passes
//! and a regression fails. No test lists which cases deviate.
//!
//! Run with `--nocapture` for the tables.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use uvlm2d::passive::{Hinge, PassiveConfig, solve_passive};
use uvlm2d::pitch_analysis::{
    CycleResponse, RotationalPower, aerodynamic_moment, cycle_response, first_harmonic,
    plate_added_inertia, plate_aero_stiffness, rotational_power_by_cycle, tune_hinge,
    uniform_chord,
};
use uvlm2d::{
    FruitFlyPitch, Hover, PitchProfile, PitchRotation, SinusoidalSweep, SolverConfig, solve,
};

/// Mass (kg) and non-dimensional mass m̃ = m/(½ρc̄²R) of the project's paper
/// wing, the one `PassiveHinge::membrane_wing` spreads over the chord
/// (REFERENCE §2–3: R = 0.22 m, r_a = 3.7425, c̄ = R/r_a; six carbon rods
/// of length R and two of c̄/5, 0.8 mm in diameter, 1600 kg/m³; 10 µm mylar,
/// 1390 kg/m³; air 1.225 kg/m³). The 2-D strip stands for the whole wing
/// with span R, as in the facade (docs/conventions.md).
fn membrane_wing() -> (f64, f64) {
    let (r, ra, rho) = (0.22_f64, 3.7425_f64, 1.225_f64);
    let c = r / ra;
    let rods = (6.0 * r + 0.4 * c) * PI * 0.4e-3_f64.powi(2) * 1600.0;
    let membrane = 1390.0 * (r * c) * 10e-6;
    let m = rods + membrane;
    (m, m / (0.5 * rho * c * c * r))
}

/// Runs the prescribed hover (the paper's standard sweep, fruit-fly pitch)
/// about `pivot` and returns the rotational power of the last cycle.
fn rotational_power(rotation: PitchRotation, pivot: f64, n: usize, nt: usize) -> RotationalPower {
    let kin = Hover::new(SinusoidalSweep::standard(), FruitFlyPitch::new(rotation));
    let cfg = SolverConfig::default()
        .with_panels(n)
        .with_time_divisor(nt)
        .with_pivot(pivot);
    let sol = solve(&kin, &cfg).unwrap();
    *rotational_power_by_cycle(&kin, &sol, &cfg).last().unwrap()
}

#[test]
fn the_rebuilt_aerodynamic_moment_is_the_passive_solvers() {
    // The Bergou check rebuilds C_M,aero from a prescribed solve; the
    // passive solver reports its own. Rebuilt from a passive run's history
    // it must equal that run's `c_m_aero` (the same arithmetic, so to
    // round-off, 1e-12) on every step where the suction regime decided from
    // α agrees with the one the passive solver held from the step's
    // predictor; they can differ only on steps where the effective angle
    // crosses α_c or α crosses 90° (the side of the rotated suction), a few
    // a cycle, so at most 1 % of the steps may differ.
    // The inertial moment of the same check must be the solver's exactly.
    let kin = Hover::new(
        SinusoidalSweep::new(6.0),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    );
    let cfg = SolverConfig::default()
        .with_panels(8)
        .with_cycles(1.0)
        .with_pivot(0.1);
    let (i, s) = uniform_chord(1.0, 0.1);
    let hinge = Hinge::new(i, 2.0)
        .with_rest_angle(FRAC_PI_2)
        .with_static_moment(s);
    let sol = solve_passive(&kin, &cfg, &PassiveConfig::new(hinge)).unwrap();
    let h = &sol.solution.history;
    let rebuilt = aerodynamic_moment(h, &cfg);
    let mut off = 0;
    for (k, m_rebuilt) in rebuilt.iter().enumerate() {
        if (m_rebuilt - sol.pitch.c_m_aero[k]).abs() > 1e-12 * (1.0 + m_rebuilt.abs()) {
            off += 1;
        }
        let m_in = s * (-h.sweep_accel[k] * h.alpha[k].sin());
        assert!((m_in - sol.pitch.c_m_inertial[k]).abs() < 1e-12);
    }
    let range = |v: &[f64]| v.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    eprintln!(
        "rebuilt C_M,aero differs on {off} of {} steps (max |C_M,aero| {:.3})",
        h.len(),
        range(&sol.pitch.c_m_aero)
    );
    assert!(off * 100 <= h.len(), "{off} of {} steps differ", h.len());
    // The moment really has a Polhamus part here (the effective angle is
    // above α_c): it differs from the pressure moment by more than 1e-3
    // (nine orders above round-off) somewhere, so the comparison is not of
    // the pressure moment alone.
    assert!(
        h.c_m
            .iter()
            .zip(&sol.pitch.c_m_aero)
            .any(|(a, b)| (a - b).abs() > 1e-3)
    );
}

/// Tolerance of the agreement with Bergou et al.'s sign, as a fraction of
/// the case's gross rotational power |P_aero| + |P_in| (the two terms whose
/// sum is P_rot; |P_in| = 0 for the massless wing): a case agrees when
/// P_rot < BERGOU_TOLERANCE·(|P_aero| + |P_in|). A positive P_rot below that
/// is not a resolved deviation: one-off runs at (N, N_t) = (20, 1) and
/// (40, 2) moved P_rot by up to 13 % of the gross power from its value at
/// (20, 2) (docs/validation.md, section 1; the most in the massless cases,
/// whose gross power is smallest), so the sign of anything below 15 % is
/// within the discretisation change. The count does not depend on the
/// choice: any tolerance above −0.116 and up to +0.228 gives the same
/// cases (the nearest ratios P_rot/gross on either side).
const BERGOU_TOLERANCE: f64 = 0.15;

/// Number of the 18 cases that must agree with the published sign: what
/// the model achieves now (docs/validation.md), so it is a FLOOR, not a
/// snapshot. A model that agrees in more cases passes (raise the floor and
/// re-report); one that agrees in fewer fails.
const BERGOU_AGREEMENT_FLOOR: usize = 11;

#[test]
fn bergou_rotational_power_of_prescribed_hover() {
    let (m_kg, mass) = membrane_wing();
    // The wing-power crate's hand computation of the same wing gives
    // 1.260 g to 1e-5 kg (crates/wing-power/tests/closed_forms.rs); this
    // copy must agree to the same tolerance.
    assert!((m_kg - 1.260e-3).abs() < 1e-5, "wing mass {m_kg}");
    eprintln!(
        "membrane wing: m = {:.4} g, m̃ = m/(½ρc̄²R) = {mass:.4}",
        1e3 * m_kg
    );
    eprintln!(
        "| rotation | x_p | N, N_t | P_aero | P_inertial | P_rot massless | P_rot membrane | ⟨Ĩα̈α̇⟩/⟨|Ĩα̈α̇|⟩ | m̃ for P_rot = 0 | P_sweep |"
    );
    eprintln!("|---|---|---|---|---|---|---|---|---|---|");
    let rotations = [
        ("advanced", PitchRotation::Advanced),
        ("symmetric", PitchRotation::Symmetric),
        ("delayed", PitchRotation::Delayed),
    ];
    // (rotation, pivot, wing, P_rot, |P_aero| + |P_in|) at the paper's
    // resolution, for the agreement table.
    let mut cases = Vec::new();
    for pivot in [0.0, 0.1, 0.25] {
        for (name, rot) in rotations {
            // The paper's resolution (N = 20, N_t = 2) and a coarse one: the
            // sign must not depend on it (N = 40 and N = 20, N_t = 1 gave
            // the same signs, docs/validation.md).
            let runs =
                [(20, 2), (10, 1)].map(|(n, nt)| (n, nt, rotational_power(rot, pivot, n, nt)));
            for (n, nt, p) in &runs {
                let zero = p.rotary_ratio;
                eprintln!(
                    "| {name} | {pivot} | {n}, {nt} | {:+.4} | {:+.4} | {:+.4} | {:+.4} | {zero:+.1e} | {:.2} | {:.3} |",
                    p.aero,
                    mass * p.inertial_per_mass,
                    p.net(0.0),
                    p.net(mass),
                    -p.aero / p.inertial_per_mass,
                    p.sweep
                );
                // The wing's own rotary inertia does no net work over a
                // period (Ĩα̈α̇ = d(½Ĩα̇²)/dt̃ of a periodic α̇, sampled at
                // far more points per period than the product's highest
                // harmonic): zero to the finite-difference and round-off
                // level of α̈ (a central difference over 1e-3 δt̃: round-off
                // ~1e-11 of α̈); 1e-8 of its size leaves two orders of margin
                // over the measured ≤ 6e-11 and still catches a cycle range
                // that is not one whole period (then ΔKE/T̃, ~1e-2 of it).
                assert!(zero.abs() < 1e-8, "⟨Ĩα̈α̇⟩ not zero: {zero:e}");
                // Wing inertia assists the flip: the centre of mass behind
                // the pivot lags the decelerating stroke and pitches the
                // chord over. A strict sign: this term has no modelling
                // freedom (hinge equation of docs/conventions.md).
                assert!(p.inertial_per_mass < 0.0);
            }
            for (wing, m) in [("massless", 0.0), ("membrane", mass)] {
                let signs = runs.map(|(_, _, p)| p.net(m) > 0.0);
                // Resolution-independent sign, else the check says nothing.
                assert_eq!(
                    signs[0], signs[1],
                    "{name}, x_p {pivot}, {wing}: sign depends on N"
                );
                let p = &runs[0].2;
                let gross = p.aero.abs() + (m * p.inertial_per_mass).abs();
                cases.push((name, pivot, wing, p.net(m), gross));
            }
        }
    }
    // The agreement with the published sign (negative net rotational power
    // in every case), at the paper's resolution.
    eprintln!("\nagreement with Bergou et al. 2007 (P_rot < 0 in all cases), N = 20, N_t = 2:");
    eprintln!("| rotation | x_p | wing | P_rot | |P_aero| + |P_in| | P_rot / gross | agrees |");
    eprintln!("|---|---|---|---|---|---|---|");
    let mut agree = 0;
    for (name, pivot, wing, p_rot, gross) in &cases {
        let agrees = *p_rot < BERGOU_TOLERANCE * gross;
        agree += usize::from(agrees);
        eprintln!(
            "| {name} | {pivot} | {wing} | {p_rot:+.4} | {gross:.4} | {:+.3} | {} |",
            p_rot / gross,
            if agrees { "yes" } else { "**no**" }
        );
    }
    eprintln!(
        "agree {agree} of {} (tolerance P_rot < {BERGOU_TOLERANCE}·(|P_aero| + |P_in|)); floor {BERGOU_AGREEMENT_FLOOR}",
        cases.len()
    );
    assert_eq!(cases.len(), 18);
    assert!(
        agree >= BERGOU_AGREEMENT_FLOOR,
        "agreement with Bergou et al.'s sign fell to {agree} of 18, below the floor {BERGOU_AGREEMENT_FLOOR}"
    );
}

/// Number of the checked cases of the Ishihara test (f ≤ 0.75 f_n,flow;
/// eight on its grid) that must agree with the published claim in both
/// parts, phase lead and sinusoidal shape: what the model achieves now
/// (docs/validation.md), so a FLOOR, not a snapshot. A model that agrees in
/// more cases passes (raise the floor and re-report); one that agrees in
/// fewer fails.
const ISHIHARA_AGREEMENT_FLOOR: usize = 7;

/// Number of those cases whose pitch must lead in every analysed cycle, the
/// claim's sign part: a floor as well, here at every checked case (the
/// model achieves all eight), so any lost lead fails on its own even if a
/// gain in shape elsewhere kept the total.
const ISHIHARA_LEAD_FLOOR: usize = 8;

/// Mean of `f` over `cycles`.
fn mean_of(cycles: &[CycleResponse], f: impl Fn(&CycleResponse) -> f64) -> f64 {
    cycles.iter().map(f).sum::<f64>() / cycles.len() as f64
}

#[test]
fn ishihara_pitch_leads_and_is_sinusoidal_below_the_torsional_frequency() {
    let (_, membrane) = membrane_wing();
    let ia = plate_added_inertia(0.0);
    // The lumped-vortex plate's quasi-steady moment about the LE,
    // 2π(x_p − ¼) sin α cos α · Ω̃², has the slope +2π(¼ − x_p)Ω̃² at α = 90°
    // (a negative, destabilising aerodynamic stiffness for x_p < ¼); its
    // cycle mean with ⟨Ω̃²⟩ = π²/8 (the Polhamus part acts 1/(4N) behind the
    // LE and is left out). It lowers the hinge's natural frequency in the
    // flow to f_n,flow = √((k̃ − k̃_a)/(Ĩ + Ĩ_a))/2π, the one the "well below"
    // criterion uses (f_n,vac = √(k̃/Ĩ)/2π and f_n,a = √(k̃/(Ĩ + Ĩ_a))/2π are
    // tabulated too).
    let k_aero = plate_aero_stiffness(0.0, PI * PI / 8.0);
    // Yardsticks of the sinusoid share: a square wave (flip and hold, the
    // limit a wing on stiff stops approaches) has 8/π² = 0.81, the
    // fruit-fly's prescribed profile (a flip of 0.2 T) 0.955.
    let ts: Vec<f64> = (0..720).map(|i| i as f64 / 720.0).collect();
    let ff = FruitFlyPitch::new(PitchRotation::Symmetric);
    let ys: Vec<f64> = ts.iter().map(|p| ff.pitch(*p).0).collect();
    let sq: Vec<f64> = ts
        .iter()
        .map(|p| (TAU * (p + 1e-9)).sin().signum())
        .collect();
    let (ff_share, sq_share) = (
        first_harmonic(&ts, &ys, TAU).2,
        first_harmonic(&ts, &sq, TAU).2,
    );
    eprintln!(
        "Ĩ_a = {ia:.4}, k̃_a = {k_aero:.4}; sinusoid share of the fruit-fly profile {ff_share:.4}, of a square wave {sq_share:.4}"
    );
    // "Approximately sinusoidal": at least 90 % of the pitch variance in
    // the first harmonic (the rest's rms below a third of the first
    // harmonic's). Set between the two yardsticks: a square wave fails it,
    // the fruit-fly profile passes.
    const SINUSOIDAL: f64 = 0.9;
    assert!(sq_share < SINUSOIDAL && ff_share > SINUSOIDAL);
    // "Well below" the natural frequency: f ≤ 0.75 f_n,flow (any bound
    // between 0.6 and 0.95 selects the same cases of this grid).
    const WELL_BELOW: f64 = 0.75;
    // A checked case agrees with the published claim when its pitch
    // (a) leads: both pitch reversals ahead of the stroke reversals and the
    // first harmonic ahead of the in-phase response, in every analysed
    // cycle (strict signs, no tolerance: the claim is a sign), and
    // (b) is approximately sinusoidal: mean share above SINUSOIDAL.
    // The floors are ISHIHARA_AGREEMENT_FLOOR and ISHIHARA_LEAD_FLOOR.
    // (wing, period, f/f_n,a, f/f_n,flow, leads, share) of each checked case.
    let mut cases = Vec::new();

    // The response is statistically steady after a few cycles but not
    // exactly periodic (the chord meets its own wake; the lightly damped
    // hinge rings under it), so every measure is taken on each of the last
    // `STATS` of `CYCLES` cycles: their mean goes in the table, and the
    // signs are required of every one of them.
    const CYCLES: usize = 12;
    const STATS: usize = 4;
    let ratios = [0.2, 0.35, 0.5, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0];
    // Periods: T̃ = 5.6, a 2.8-chord peak-to-peak stroke (Wang, Birch &
    // Dickinson 2004's 2-D hover, A₀/c = 2.8), and T̃ = 11.2, the project's
    // standard stroke (5.6 chords). Wings: the membrane wing and one ten
    // times lighter (fluid inertia dominant).
    for (wing, mass) in [("membrane", membrane), ("light", 0.1 * membrane)] {
        let (inertia, static_moment) = uniform_chord(mass, 0.0);
        for period in [5.6, 11.2] {
            let w = TAU / period;
            // The kinematics' pitch is ignored by the passive solver.
            let kin = Hover::new(
                SinusoidalSweep::new(period),
                FruitFlyPitch::new(PitchRotation::Symmetric),
            );
            let cfg = SolverConfig::default()
                .with_panels(10)
                .with_time_divisor(1)
                .with_cycles(CYCLES as f64)
                .with_pivot(0.0);
            eprintln!(
                "\n{wing} wing (m̃ = {mass:.3}, Ĩ = {inertia:.4}, S̃ = {static_moment:.4}), T̃ = {period}, LE pivot, c̃ = 0, no stop; means over cycles {}–{CYCLES}",
                CYCLES - STATS + 1
            );
            eprintln!(
                "| f/f_n,a | f/f_n,vac | f/f_n,flow | k̃ | amplitude (°) | lead (T) | lead range (T) | harmonic lead (T) | share | C̄_L | rms Δα per cycle (°) |"
            );
            eprintln!("|---|---|---|---|---|---|---|---|---|---|---|");
            let mut leads = Vec::new();
            for r in ratios {
                // f/f_n,a = r with f_n,a = √(k̃/(Ĩ + Ĩ_a))/2π.
                // f/f_n,a = r; f_n,flow is NaN where the hinge is softer than
                // the aerodynamic stiffness.
                let tune = tune_hinge(inertia, ia, k_aero, w, r);
                let (k, r_vac, r_flow) = (tune.stiffness, tune.ratio_vacuum, tune.ratio_flow);
                let hinge = Hinge::new(inertia, k)
                    .with_rest_angle(FRAC_PI_2)
                    .with_static_moment(static_moment);
                let sol = solve_passive(&kin, &cfg, &PassiveConfig::new(hinge)).unwrap();
                let cycles: Vec<CycleResponse> = (CYCLES - STATS..CYCLES)
                    .map(|j| cycle_response(&sol, period, j).unwrap())
                    .collect();
                let all = cycles.iter().flat_map(|c| c.leads);
                let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), l| {
                    (a.min(l), b.max(l))
                });
                // NaN (shown n/a) when some cycle does not cross 90° both
                // ways; the range is over the crossings that exist.
                let lead = mean_of(&cycles, |c| 0.5 * (c.leads[0] + c.leads[1]));
                let na = |v: f64, d: usize| {
                    if v.is_nan() {
                        "n/a".to_string()
                    } else {
                        format!("{v:+.d$}")
                    }
                };
                let share = mean_of(&cycles, |c| c.share);
                let c_l = sol.solution.cycle_means()[CYCLES - STATS..]
                    .iter()
                    .map(|c| c.c_l)
                    .sum::<f64>()
                    / STATS as f64;
                eprintln!(
                    "| {r} | {r_vac:.3} | {} | {k:.3} | {:.1} | {} | {lo:+.3} … {hi:+.3} | {:+.3} | {share:.3} | {c_l:.2} | {:.2} |",
                    if r_flow.is_nan() {
                        "none".to_string()
                    } else {
                        format!("{r_flow:.3}")
                    },
                    mean_of(&cycles, |c| c.amplitude_deg),
                    na(lead, 3),
                    mean_of(&cycles, |c| c.harmonic_lead),
                    mean_of(&cycles, |c| c.change_deg),
                );
                // Well below the torsional natural frequency in the flow the
                // published trend is expected: record the case for the
                // agreement count.
                if r_flow <= WELL_BELOW {
                    let leads_always = cycles
                        .iter()
                        .all(|c| c.leads[0] > 0.0 && c.leads[1] > 0.0 && c.harmonic_lead > 0.0);
                    cases.push((wing, period, r, r_flow, leads_always, share));
                }
                leads.push(lead);
            }
            // The measure can come out negative: at f = f_n,a the pitch lags
            // in every set (the phase falls through the natural frequency),
            // so the lead below it is a property of the regime, not of the
            // definition.
            assert!(
                leads[5] < 0.0 && leads[0] > 0.0,
                "{wing}, T̃ {period}: {leads:?}"
            );
        }
    }
    // Every set has at least its stiffest hinge in the checked range.
    let checked = cases.len();
    assert!(checked >= 4, "{checked} cases checked");
    eprintln!(
        "\nagreement with Ishihara et al. 2009 (below the torsional frequency: advanced phase, approximately sinusoidal), f ≤ {WELL_BELOW} f_n,flow:"
    );
    eprintln!("| wing | T̃ | f/f_n,a | f/f_n,flow | leads in every cycle | share | agrees |");
    eprintln!("|---|---|---|---|---|---|---|");
    let (mut lead, mut sinusoidal, mut agree) = (0, 0, 0);
    for (wing, period, r, r_flow, leads_always, share) in &cases {
        let shaped = *share > SINUSOIDAL;
        lead += usize::from(*leads_always);
        sinusoidal += usize::from(shaped);
        agree += usize::from(*leads_always && shaped);
        eprintln!(
            "| {wing} | {period} | {r} | {r_flow:.3} | {} | {share:.3} | {} |",
            if *leads_always { "yes" } else { "**no**" },
            if *leads_always && shaped {
                "yes"
            } else {
                "**no**"
            }
        );
    }
    eprintln!(
        "agree {agree} of {checked} (lead > 0 in every cycle: {lead}; share > {SINUSOIDAL}: {sinusoidal}); floors {ISHIHARA_AGREEMENT_FLOOR} and lead {ISHIHARA_LEAD_FLOOR}"
    );
    assert!(
        agree >= ISHIHARA_AGREEMENT_FLOOR,
        "agreement with Ishihara et al. fell to {agree} of {checked}, below the floor {ISHIHARA_AGREEMENT_FLOOR}"
    );
    assert!(
        lead >= ISHIHARA_LEAD_FLOOR,
        "the pitch leads in {lead} of {checked} cases, below the floor {ISHIHARA_LEAD_FLOOR}"
    );
}
