//! Power is what the drive delivers: the pitch's power the facade books at
//! the crank (through the pivot, and with a prescribed pitch through its
//! actuation) against the work the pitch does on the fluid and what the
//! stop and the damper dissipate, computed on the pitch's side of the
//! books (conservation of energy over a periodic cycle).

use flapmech::baseline::Baseline;
use flapmech::evaluate::{AeroModel, Evaluator, EvaluatorConfig};
use flapmech::pitch::{PassiveHinge, PitchModel};
use flapmech::topology::Topology;
use flapmech::uvlm2d::{self, SolverConfig, passive::PassiveConfig};
use flapmech::wing_power::{CycleSamples, Flapping, PowerAccounting, PowerMean, WingModel};

fn solver(panels: usize, divisor: usize) -> SolverConfig {
    SolverConfig::default()
        .with_panels(panels)
        .with_time_divisor(divisor)
        .with_cycles(3.0)
}

fn config(pitch: PitchModel, aero: SolverConfig) -> EvaluatorConfig {
    let b = Baseline::shipped(Topology::D);
    let mut c = EvaluatorConfig::paper(Topology::D, b.region());
    c.aero = AeroModel::Uvlm(aero);
    c.pitch_model = pitch;
    c
}

/// The pitch's side of the books over the last cycle of a passive solve,
/// each a work divided by the period, in ½ρU_ref³S.
struct PitchBooks {
    /// −(aerodynamic moment's work): the pitch's work on the fluid.
    fluid: f64,
    /// −(stop's work).
    stop: f64,
    /// Dissipated by the hinge's damper.
    damper: f64,
    /// Change of the pitch's kinetic and spring energy over the cycle
    /// (zero once the response is periodic).
    stored: f64,
    /// Work of the inertial moment of the pivot's acceleration.
    inertial: f64,
    /// The boundary term of ∫F̃_c Ω̃ = ∫C_M,in α̇ + [S̃ sin α α̇ Ω̃] (the
    /// integration by parts; zero once periodic).
    boundary: f64,
}

/// Solves the D baseline's sweep with `hinge` directly with uvlm2d (the
/// same inputs as the facade: its kinematics, its hinge conversion), and
/// returns the facade's mean pitch power (in ½ρU_ref³S) beside the books.
fn passive_books(hinge: PassiveHinge, aero: SolverConfig) -> (f64, PitchBooks) {
    let b = Baseline::shipped(Topology::D);
    let ev = Evaluator::new(
        Topology::D,
        config(PitchModel::Passive(hinge), aero.clone()),
    )
    .unwrap();
    let (cycle, kin) = ev.kinematics(&b.layout).unwrap();
    let facade = ev.aero(&cycle, kin.phi0).unwrap();
    let wing = WingModel::paper();
    let flapping = Flapping::new(kin.phi0, 15.0).unwrap();
    let unit = wing.section_power_unit(flapping).unwrap();
    let reported = facade.summary.mean_pitch_power / unit;

    let scales = wing.reference_scales(flapping).unwrap();
    let solver_hinge = hinge
        .to_solver(
            scales.length,
            wing.geometry().length,
            wing.fluid().density,
            scales.velocity,
        )
        .unwrap();
    let cfg = aero
        .with_reynolds(scales.reynolds_number)
        .with_pivot(hinge.pivot);
    let hover = ev.hover_kinematics(&cycle, kin.phi0).unwrap();
    let out = uvlm2d::solve_passive(&hover, &cfg, &PassiveConfig::new(solver_hinge)).unwrap();
    let r = out.solution.last_cycle_range();
    let (p, h) = (&out.pitch, &out.solution.history);
    let period = scales.nondimensional_period;
    // Works are accumulated from t̃ = 0: the cycle's share is the difference
    // across it (from the sample before the range to its last).
    let (a, z) = (r.start - 1, r.end - 1);
    let cycle_of = |w: &[f64]| (w[z] - w[a]) / period;
    let g = |k: usize| solver_hinge.static_moment * h.alpha[k].sin() * p.alpha_dot[k] * h.sweep[k];
    let books = PitchBooks {
        fluid: -cycle_of(&p.aero_work),
        stop: -cycle_of(&p.stop_work),
        damper: cycle_of(&p.dissipated),
        stored: cycle_of(&p.kinetic_energy) + cycle_of(&p.potential_energy),
        inertial: cycle_of(&p.inertial_work),
        boundary: (g(z) - g(a)) / period,
    };
    (reported, books)
}

#[test]
fn a_passive_wing_costs_the_drive_its_pitch_work_on_the_fluid() {
    let wing = WingModel::paper();
    let hinge = PassiveHinge::membrane_wing(&wing, 0.05)
        .with_damping(2e-5)
        .with_stops(40.0);
    let mut errors = Vec::new();
    for divisor in [1, 2, 4] {
        let (reported, b) = passive_books(hinge, solver(10, divisor));
        let spent = b.fluid + b.stop + b.damper;
        println!(
            "N_t {divisor}: drive's pitch power {reported:.5}; fluid {:.5} + stop {:.5} + damper {:.5} = {spent:.5}, stored {:+.5}, inertial work {:.5}, boundary {:+.5}",
            b.fluid, b.stop, b.damper, b.stored, b.inertial, b.boundary
        );
        // The pitch must cost something here, else the balance is empty.
        assert!(
            b.fluid > 0.05 && b.damper > 0.0,
            "fluid {} damper {}",
            b.fluid,
            b.damper
        );
        // The pitch's books: what the pivot's inertial moment puts in, the
        // fluid, stop and damper take or the pitch stores (the solver's
        // quadrature balances each step to its coupling tolerance).
        let closure = b.inertial - spent - b.stored;
        assert!(closure.abs() < 1e-6 * spent, "books off by {closure:e}");
        // The drive's side: the pivot's work (the coupling force along the
        // stroke, rectangle rule over the instants) equals that inertial
        // work plus the integration by parts' boundary term, up to the time
        // discretization, which must shrink with the step.
        errors.push((reported - b.inertial - b.boundary).abs() / spent);
    }
    println!("relative error of the drive's pitch work at N_t 1, 2, 4: {errors:?}");
    assert!(errors[2] < 5e-3, "{errors:?}");
    assert!(errors[2] < 0.5 * errors[0], "{errors:?}");
}

#[test]
fn a_prescribed_pitch_costs_the_drive_its_aerodynamic_work() {
    // Over a cycle the actuation's and the pivot's inertial parts cancel,
    // and the pitch costs ⟨−C_M,aero α̇⟩, computed here from the pressure
    // side with uvlm2d's own rotational-power analysis.
    let aero = solver(10, 1);
    let ev = Evaluator::new(Topology::D, config(PitchModel::Prescribed, aero.clone())).unwrap();
    let b = Baseline::shipped(Topology::D);
    let (cycle, kin) = ev.kinematics(&b.layout).unwrap();
    let a = ev.aero(&cycle, kin.phi0).unwrap();
    let wing = WingModel::paper();
    let flapping = Flapping::new(kin.phi0, 15.0).unwrap();
    let scales = wing.reference_scales(flapping).unwrap();
    let reported = a.summary.mean_pitch_power / wing.section_power_unit(flapping).unwrap();
    let hover = ev.hover_kinematics(&cycle, kin.phi0).unwrap();
    let cfg = aero.with_reynolds(scales.reynolds_number);
    let sol = uvlm2d::solve(&hover, &cfg).unwrap();
    let r = sol.last_cycle_range();
    let m = uvlm2d::pitch_analysis::aerodynamic_moment(&sol.history, &cfg);
    let fluid: f64 = r
        .clone()
        .map(|k| -m[k] * uvlm2d::Kinematics::state(&hover, sol.history.t[k]).alpha_dot)
        .sum::<f64>()
        / r.len() as f64;
    println!("prescribed: drive's pitch power {reported:.5}, ⟨−C_M,aero α̇⟩ {fluid:.5}");
    assert!(
        fluid.abs() > 1e-3,
        "the check needs a pitch that works: {fluid}"
    );
    assert!(
        (reported - fluid).abs() < 0.02 * fluid.abs(),
        "{reported} vs {fluid}"
    );
    // The sweep-only accounting reports the pitch beside the power, the
    // total one counts it in: the plain means differ by exactly it.
    let total = {
        let mut c = config(PitchModel::Prescribed, solver(10, 1));
        c.wing = flapmech::wing_power::WingModelBuilder::from(c.wing)
            .power_accounting(PowerAccounting::Total)
            .build()
            .unwrap();
        Evaluator::new(Topology::D, c)
            .unwrap()
            .aero(&cycle, kin.phi0)
            .unwrap()
            .summary
    };
    let s = &a.summary;
    let sum = s.mean_power + s.mean_pitch_power;
    assert!(
        (total.mean_power - sum).abs() < 1e-12 * sum.abs(),
        "{} vs {sum}",
        total.mean_power
    );
    assert_eq!(total.mean_pitch_power, s.mean_pitch_power);
}

#[test]
fn the_recovered_fraction_interpolates_the_means() {
    let mean = |m: PowerMean| {
        let mut c = config(PitchModel::Prescribed, solver(8, 1).with_cycles(2.0));
        c.wing = WingModel::builder().power_mean(m).build().unwrap();
        let ev = Evaluator::new(Topology::D, c).unwrap();
        let b = Baseline::shipped(Topology::D);
        let a = ev.evaluate_layout(&b.layout, true).unwrap().aero.unwrap();
        (a.summary, a.history)
    };
    let (half, history) = mean(PowerMean::Regenerative { recovery: 0.5 });
    // Recomputed here from the power history: ⟨P⁺⟩ + η⟨P⁻⟩ over one period.
    let wing = WingModel::paper();
    let samples = CycleSamples::new(
        &history.t,
        &history.sweep,
        &history.sweep_accel,
        &history.c_l,
        &history.c_h,
    )
    .unwrap();
    let (_, h) = wing.evaluate_history(&samples, half.flapping).unwrap();
    let p = &h.power[..half.samples_used];
    let n = p.len() as f64;
    let p_plus = p.iter().map(|v| v.max(0.0)).sum::<f64>() / n;
    let p_minus = p.iter().map(|v| v.min(0.0)).sum::<f64>() / n;
    assert!(p_minus < 0.0, "the check needs returned power: {p_minus}");
    let expected = p_plus + 0.5 * p_minus;
    assert!(
        (half.design_power() - expected).abs() < 1e-12 * expected,
        "{} vs {expected}",
        half.design_power()
    );
    let full = mean(PowerMean::Regenerative { recovery: 1.0 })
        .0
        .design_power();
    let plain = mean(PowerMean::Plain).0.design_power();
    assert!((full - plain).abs() < 1e-12 * plain, "{full} vs {plain}");
    for bad in [-0.1, 1.5, f64::NAN] {
        assert!(
            WingModel::builder()
                .power_mean(PowerMean::Regenerative { recovery: bad })
                .build()
                .is_err()
        );
    }
}
