//! ns2d: one hover cycle of the Wang, Birch & Dickinson (2004) symmetric case at
//! Re 75, at the validation resolution (docs/performance.md), from rest.
//! A cycle from rest costs what a later cycle does: the step count and the
//! grid are fixed.

use criterion::{Criterion, criterion_group, criterion_main};
use ns2d::{Body, HarmonicStroke, Simulation, SolverConfig};

fn hover_cycle(c: &mut Criterion) {
    let stroke = HarmonicStroke::wang_birch_dickinson(1.0, 0.0);
    let nu = stroke.max_speed() / 75.0;
    let cfg = SolverConfig::new(nu, stroke.period() / 4000.0)
        .with_grid(128, 96)
        .with_far_radius(20.0);
    let body = Body::ellipse(1.0, 0.1).expect("valid ellipse");
    let mut group = c.benchmark_group("ns2d");
    group.sample_size(10);
    group.bench_function("wbd_hover_cycle_re75_128x96", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(body, stroke, cfg).expect("valid setup");
            sim.run_until(stroke.period()).expect("stable run");
            sim.history().samples.len()
        })
    });
    group.finish();
}

criterion_group!(benches, hover_cycle);
criterion_main!(benches);
