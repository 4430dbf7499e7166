//! The facade's evaluation pipeline on the reconstructed D baseline: the
//! kinematic stage alone (what infeasible candidates cost), one full design
//! evaluation with the quasi-steady model, and one with the UVLM.

use criterion::{Criterion, criterion_group, criterion_main};
use flapmech::baseline::Baseline;
use flapmech::evaluate::{AeroModel, Evaluator, EvaluatorConfig};
use flapmech::topology::Topology;

fn bench(c: &mut Criterion) {
    let b = Baseline::shipped(Topology::D);
    let mk = |aero: AeroModel| {
        let mut cfg = EvaluatorConfig::paper(Topology::D, b.region());
        cfg.aero = aero;
        Evaluator::new(Topology::D, cfg).expect("valid configuration")
    };
    let qs = mk(AeroModel::QuasiSteady);
    let uvlm = mk(AeroModel::Uvlm(Default::default()));
    let mut g = c.benchmark_group("pipeline_d_baseline");
    g.sample_size(10);
    g.bench_function("kinematics_m360", |bch| {
        bch.iter(|| qs.kinematics(&b.layout).expect("simulates"))
    });
    g.bench_function("evaluate_quasi_steady", |bch| {
        bch.iter(|| qs.evaluate_layout(&b.layout, true).expect("evaluates"))
    });
    g.bench_function("evaluate_uvlm_standard", |bch| {
        bch.iter(|| uvlm.evaluate_layout(&b.layout, true).expect("evaluates"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
