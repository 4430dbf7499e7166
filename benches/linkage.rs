//! One crank revolution (M = 360) of a four-bar and of the 7-node six-bar D.
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use linkage_fem::{Mechanism, SimOptions, Simulator, simulate};

fn four_bar() -> Mechanism {
    Mechanism::builder()
        .node(1, 0.0, 0.0)
        .node(2, 1.0, 0.0)
        .node(3, 1.0, 3.0)
        .node(4, 3.0, 0.0)
        .ground(1)
        .ground(4)
        .crank(1, 2)
        .binary(2, 3)
        .binary(4, 3)
        .output(4, 3)
        .build()
        .expect("valid four-bar")
}

/// Topology D (Watt six-bar): crank 1-2, coupler 2-3, ternary rocker 3-4-5
/// about ground 4, coupler 5-6, output 6-7 about ground 7.
fn six_bar_d() -> Mechanism {
    let c = |x: f64, y: f64, r: f64, x2: f64, y2: f64, r2: f64, s: f64| {
        let d = (x2 - x).hypot(y2 - y);
        let a = (r * r - r2 * r2 + d * d) / (2.0 * d);
        let h = (r * r - a * a).sqrt();
        let (ex, ey) = ((x2 - x) / d, (y2 - y) / d);
        (x + a * ex - s * h * ey, y + a * ey + s * h * ex)
    };
    let t0: f64 = 0.35;
    let (x2, y2) = (t0.cos(), t0.sin());
    let (x3, y3) = c(x2, y2, 3.2, 3.0, 0.5, 2.4, 1.0);
    let a = (y3 - 0.5).atan2(x3 - 3.0) + 1.9;
    let (x5, y5) = (3.0 + 2.0 * a.cos(), 0.5 + 2.0 * a.sin());
    let (x6, y6) = c(x5, y5, 3.5, 1.5, 3.8, 1.8, 1.0);
    Mechanism::builder()
        .node(1, 0.0, 0.0)
        .node(2, x2, y2)
        .node(3, x3, y3)
        .node(4, 3.0, 0.5)
        .node(5, x5, y5)
        .node(6, x6, y6)
        .node(7, 1.5, 3.8)
        .ground(1)
        .ground(4)
        .ground(7)
        .crank(1, 2)
        .binary(2, 3)
        .ternary(4, 3, 5)
        .binary(5, 6)
        .binary(7, 6)
        .output(7, 6)
        .build()
        .expect("valid six-bar")
}

fn bench(c: &mut Criterion) {
    let opts = SimOptions::default();
    for (name, m) in [("four_bar", four_bar()), ("six_bar_d_7node", six_bar_d())] {
        assert!(simulate(&m, &opts).expect("valid").outcome.is_ok());
        c.bench_function(&format!("linkage/{name}/simulate_m360"), |b| {
            b.iter(|| simulate(black_box(&m), &opts).expect("valid"))
        });
        let mut sim = Simulator::new(&m, &opts).expect("valid");
        c.bench_function(&format!("linkage/{name}/reused_simulator_m360"), |b| {
            b.iter(|| sim.run())
        });
        let cycle = simulate(&m, &opts).expect("valid");
        c.bench_function(&format!("linkage/{name}/amplitude_qrr_derivatives"), |b| {
            b.iter(|| {
                let cy = black_box(&cycle);
                (cy.amplitude(), cy.qrr(), cy.derivatives())
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
