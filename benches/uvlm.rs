//! Criterion benches of the uvlm2d crate: the wake self-induction kernel and
//! full hover solves (paper standard case and a finer one).
//!
//! The kernels (and `uvlm_fma_peak`) run on the best instruction set of the
//! CPU; `UVLM2D_SIMD=v3` (AVX2 + FMA) or `UVLM2D_SIMD=scalar` forces a lower
//! one, e.g. `UVLM2D_SIMD=v3 cargo bench -p flapmech-benches --bench uvlm`.
//! Without criterion, `cargo run --release -p uvlm2d --example simd_timing`
//! times the kernel and the standard solve on every level (docs/performance.md).
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use uvlm2d::kernel::wake_self_induction;
use uvlm2d::{
    FruitFlyPitch, Hover, LeadingEdge, PitchRotation, SinusoidalSweep, SolverConfig, solve,
};

/// A buffer whose slice `[off..off + n]` starts on a 64-byte boundary, like
/// the solver's wake storage (so the kernel takes its aligned path).
struct Aligned {
    data: Vec<f64>,
    off: usize,
    n: usize,
}

impl Aligned {
    fn new(n: usize, f: impl Fn(usize) -> f64) -> Self {
        let mut data = vec![0.0; n + 8];
        let off = data.as_ptr().align_offset(64).min(8);
        for i in 0..n {
            data[off + i] = f(i);
        }
        Self { data, off, n }
    }
    fn get(&self) -> &[f64] {
        &self.data[self.off..self.off + self.n]
    }
    fn get_mut(&mut self) -> &mut [f64] {
        &mut self.data[self.off..self.off + self.n]
    }
}

fn kernel(c: &mut Criterion) {
    let mut g = c.benchmark_group("uvlm_wake_self_induction");
    for n in [250usize, 500, 1000, 2000, 4000] {
        // A wake-like band of vortices over a few chords with small cores.
        let x = Aligned::new(n, |i| 0.01 * i as f64 + (i as f64 * 0.37).sin());
        let z = Aligned::new(n, |i| 0.5 * (i as f64 * 0.013).cos());
        let gam = Aligned::new(n, |i| 0.01 * (i as f64 * 0.1).sin());
        let core2 = Aligned::new(n, |i| 1e-4 * i as f64);
        let mut ux = Aligned::new(n, |_| 0.0);
        let mut uz = Aligned::new(n, |_| 0.0);
        g.throughput(Throughput::Elements((n * (n - 1) / 2) as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                wake_self_induction(
                    x.get(),
                    z.get(),
                    gam.get(),
                    core2.get(),
                    ux.get_mut(),
                    uz.get_mut(),
                );
                black_box(ux.get()[0] + uz.get()[n - 1])
            })
        });
    }
    g.finish();
}

/// The machine's FMA-bound rate, measured the same way as the kernel (same
/// dispatch, same load on the machine): Elements are floating-point ops.
fn fma_peak(c: &mut Criterion) {
    let mut g = c.benchmark_group("uvlm_fma_peak");
    let iters = 100_000;
    let flops = uvlm2d::kernel::fma_probe(1, 0.5).1 * iters as u64;
    g.throughput(Throughput::Elements(flops));
    g.bench_function("flops", |b| {
        b.iter(|| black_box(uvlm2d::kernel::fma_probe(black_box(iters), black_box(0.5)).0))
    });
    g.finish();
}

fn hover(c: &mut Criterion) {
    let mut g = c.benchmark_group("uvlm_hover");
    g.sample_size(10);
    let kin = Hover::new(
        SinusoidalSweep::standard(),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    );
    for (n, nt) in [(20usize, 2usize), (40, 4)] {
        let cfg = SolverConfig::default().with_panels(n).with_time_divisor(nt);
        g.bench_function(format!("N{n}_Nt{nt}_3cycles"), |b| {
            b.iter(|| black_box(solve(&kin, &cfg).unwrap().means().c_l))
        });
    }
    // Leading-edge vortex shedding on the standard case (the issue's "within
    // 2× of suction-only" target): a step that sheds adds a second vortex.
    // 0.11 is the facade's thin-plate value; merging the feeding sheet
    // (lev_merge) and thinning the old wake (wake_thinning) are the speed
    // levers measured against it. Thinning is measured on the attached model
    // too, so that each lever's ratio can be read against both baselines.
    let cases: [(Option<f64>, usize, Option<f64>); 6] = [
        (None, 1, Some(0.5)),
        (Some(0.4), 1, None),
        (Some(0.2), 1, None),
        (Some(0.11), 1, None),
        (Some(0.11), 4, None),
        (Some(0.11), 1, Some(0.5)),
    ];
    for (crit, merge, thin) in cases {
        let mut cfg = SolverConfig::default().with_lev_merge(merge);
        let mut name = String::from("N20_Nt2_3cycles");
        if let Some(c) = crit {
            cfg = cfg.with_leading_edge(LeadingEdge::Shedding { lesp_crit: c });
            name += &format!("_shedding_{c}");
        }
        if merge > 1 {
            name += &format!("_merge{merge}");
        }
        if let Some(a) = thin {
            cfg = cfg.with_wake_thinning(a);
            name += &format!("_thin{a}");
        }
        g.bench_function(name, |b| {
            b.iter(|| black_box(solve(&kin, &cfg).unwrap().means().c_l))
        });
    }
    g.finish();
}

criterion_group!(benches, fma_peak, kernel, hover);
criterion_main!(benches);
