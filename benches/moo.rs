//! Algorithm overhead of moo-search on ZDT1 (30 variables): the objective
//! costs ~40 ns, so these times are the solvers' own cost per evaluation.
use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use moo_search::dominance::non_dominated_sort;
use moo_search::indicators::hypervolume;
use moo_search::problems::{Dtlz2, Zdt1};
use moo_search::{Control, Nsga2, Nsga2Config, ParetoSearch, ParetoSearchConfig, Problem};

fn bench(c: &mut Criterion) {
    let p = Zdt1::new(30);

    // One NSGA-II generation at population 100 (100 evaluations), taken from
    // a run that is 50 generations in.
    let mut warm = Nsga2::new(&p, Nsga2Config::default().population(100).seed(1)).unwrap();
    for _ in 0..50 {
        warm.step(&p).unwrap();
    }
    c.bench_function("nsga2_zdt1_generation_pop100", |b| {
        b.iter_batched(
            || warm.clone(),
            |mut s| {
                s.step(&p).unwrap();
                s
            },
            BatchSize::SmallInput,
        )
    });

    // One poll of the pattern-search Pareto method (about 2n + 6 = 66
    // evaluations) with a full list of 60 iterates.
    let mut dms = ParetoSearch::new(&p, ParetoSearchConfig::default().seed(1)).unwrap();
    while dms.evaluations() < 5_000 {
        dms.step(&p).unwrap();
    }
    c.bench_function("pareto_search_zdt1_poll_list60", |b| {
        b.iter_batched(
            || dms.clone(),
            |mut s| {
                s.step(&p).unwrap();
                s
            },
            BatchSize::SmallInput,
        )
    });

    let mut g = c.benchmark_group("full_run_zdt1_20k_evals");
    g.sample_size(10);
    g.bench_function("nsga2_pop100", |b| {
        b.iter(|| {
            let mut s = Nsga2::new(&p, Nsga2Config::default()).unwrap();
            black_box(s.run(&p, |_, _| Control::Continue).unwrap())
        })
    });
    g.bench_function("pareto_search", |b| {
        b.iter(|| {
            let mut s = ParetoSearch::new(&p, ParetoSearchConfig::default()).unwrap();
            black_box(s.run(&p, |_, _| Control::Continue).unwrap())
        })
    });
    g.bench_function("objective_only_20k", |b| {
        let x = vec![0.3; 30];
        b.iter(|| {
            for _ in 0..20_000 {
                black_box(p.evaluate(black_box(&x)).unwrap());
            }
        })
    });
    g.finish();

    let front2: Vec<Vec<f64>> = Zdt1::true_front(100);
    c.bench_function("hypervolume_2d_100", |b| {
        b.iter(|| hypervolume(black_box(&front2), &[1.1, 1.1]).unwrap())
    });
    let front3 = Dtlz2::true_front_3d(10);
    c.bench_function("hypervolume_3d_100", |b| {
        b.iter(|| hypervolume(black_box(&front3), &[1.1, 1.1, 1.1]).unwrap())
    });
    let mixed: Vec<Vec<f64>> = (0..200)
        .map(|i| {
            let t = f64::from(i) / 200.0;
            vec![t, 1.0 - t.sqrt() + 0.1 * f64::from(i % 7)]
        })
        .collect();
    c.bench_function("non_dominated_sort_200", |b| {
        b.iter(|| non_dominated_sort(black_box(&mixed)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
