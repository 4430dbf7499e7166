//! Criterion benches of `wing-power`: one 700-sample cycle through the power
//! model, and the quasi-steady model over the same cycle.
use std::f64::consts::{FRAC_PI_2, TAU};
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use wing_power::quasi_steady::{PitchSweepSamples, QuasiSteadyModel};
use wing_power::{CycleHistory, CycleSamples, Flapping, WingModel, units};

const SAMPLES: usize = 700;

struct Cycle {
    t: Vec<f64>,
    sweep: Vec<f64>,
    accel: Vec<f64>,
    pitch: Vec<f64>,
    pitch_rate: Vec<f64>,
    cl: Vec<f64>,
    ch: Vec<f64>,
}

fn cycle(wing: &WingModel, flapping: Flapping) -> Cycle {
    let period = wing.geometry().nondimensional_period(flapping.amplitude);
    let w = TAU / period;
    let amp = 50f64.to_radians();
    let t: Vec<f64> = (0..SAMPLES)
        .map(|i| i as f64 * period / SAMPLES as f64)
        .collect();
    let sweep: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * (w * t).sin()).collect();
    let accel: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * w * (w * t).cos()).collect();
    let pitch: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 - amp * (w * t).sin()).collect();
    let pitch_rate: Vec<f64> = t.iter().map(|&t| -amp * w * (w * t).cos()).collect();
    let s =
        PitchSweepSamples::new(&t, &sweep, &accel, &pitch, &pitch_rate).expect("valid kinematics");
    let h = QuasiSteadyModel::default()
        .coefficients(&s)
        .expect("valid model");
    Cycle {
        t,
        sweep,
        accel,
        pitch,
        pitch_rate,
        cl: h.lift_coeff,
        ch: h.horizontal_coeff,
    }
}

fn bench(c: &mut Criterion) {
    let wing = WingModel::paper();
    let flapping = Flapping::from_degrees(125.0, 15.0).expect("valid stroke");
    let d = cycle(&wing, flapping);
    let target = units::gram_force_to_newtons(120.0);

    c.bench_function("wing_power/validate+evaluate 700 samples", |b| {
        b.iter(|| {
            let cycle = CycleSamples::new(&d.t, &d.sweep, &d.accel, &d.cl, &d.ch).expect("valid");
            black_box(wing.evaluate(&cycle, black_box(flapping)).expect("valid"))
        })
    });

    let samples = CycleSamples::new(&d.t, &d.sweep, &d.accel, &d.cl, &d.ch).expect("valid");
    c.bench_function("wing_power/evaluate 700 samples", |b| {
        b.iter(|| black_box(wing.evaluate(black_box(&samples), flapping).expect("valid")))
    });

    c.bench_function("wing_power/evaluate + rescale to 120 gf", |b| {
        b.iter(|| {
            let s = wing.evaluate(black_box(&samples), flapping).expect("valid");
            black_box(s.at_lift(target).expect("lift"))
        })
    });

    let mut history = CycleHistory::default();
    c.bench_function("wing_power/evaluate_history_into 700 samples", |b| {
        b.iter(|| {
            black_box(
                wing.evaluate_history_into(black_box(&samples), flapping, &mut history)
                    .expect("valid"),
            )
        })
    });

    let qs = QuasiSteadyModel::default();
    let kin =
        PitchSweepSamples::new(&d.t, &d.sweep, &d.accel, &d.pitch, &d.pitch_rate).expect("valid");
    let mut cl = vec![0.0; SAMPLES];
    let mut ch = vec![0.0; SAMPLES];
    c.bench_function("quasi_steady/coefficients_into 700 samples", |b| {
        b.iter(|| {
            qs.coefficients_into(black_box(&kin), &mut cl, &mut ch)
                .expect("valid");
            black_box(cl[SAMPLES / 2])
        })
    });

    c.bench_function("quasi_steady+wing_power/cycle to 120 gf", |b| {
        b.iter(|| {
            let kin = PitchSweepSamples::new(&d.t, &d.sweep, &d.accel, &d.pitch, &d.pitch_rate)
                .expect("valid");
            qs.coefficients_into(&kin, &mut cl, &mut ch).expect("valid");
            let cycle = CycleSamples::new(&d.t, &d.sweep, &d.accel, &cl, &ch).expect("valid");
            let s = wing.evaluate(&cycle, flapping).expect("valid");
            black_box(s.at_lift(target).expect("lift"))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
