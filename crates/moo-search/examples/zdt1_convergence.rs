//! Hypervolume reached versus evaluations on ZDT1 (30 variables) for both
//! multi-objective solvers, target set size 60 and 500.
//!
//! `cargo run -p moo-search --release --example zdt1_convergence`

use moo_search::problems::Zdt1;
use moo_search::{Control, Nsga2, Nsga2Config, ParetoSearch, ParetoSearchConfig};

fn main() -> Result<(), moo_search::MooError> {
    let p = Zdt1::new(30);
    let checkpoints = [1_000u64, 2_000, 5_000, 10_000, 20_000];
    let exact = 1.21 - 1.0 / 3.0;
    for target in [60usize, 500] {
        let mut rows = vec![(0.0, 0.0); checkpoints.len()];
        let mut nsga = Nsga2::new(
            &p,
            Nsga2Config::default()
                .target_size(target)
                .reference_point(vec![1.1, 1.1]),
        )?;
        nsga.run(&p, |pr, s| {
            for (k, &c) in checkpoints.iter().enumerate() {
                if pr.evaluations == c {
                    // The reported value is for the internal archive; thin it
                    // to the target size as the outcome would be.
                    let front: Vec<Vec<f64>> =
                        s.outcome(moo_search::StopReason::Budget).objectives();
                    rows[k].0 =
                        moo_search::indicators::hypervolume(&front, &[1.1, 1.1]).unwrap_or(0.0);
                }
            }
            Control::Continue
        })?;
        let mut dms = ParetoSearch::new(
            &p,
            ParetoSearchConfig::default()
                .target_size(target)
                .reference_point(vec![1.1, 1.1]),
        )?;
        let mut next = 0;
        dms.run(&p, |pr, _| {
            while next < checkpoints.len() && pr.evaluations >= checkpoints[next] {
                rows[next].1 = pr.hypervolume.unwrap_or(0.0);
                next += 1;
            }
            Control::Continue
        })?;
        println!("target size {target} (exact front HV {exact:.6})");
        println!("| evaluations | NSGA-II HV | pattern search HV |");
        println!("|---|---|---|");
        for (c, (a, b)) in checkpoints.iter().zip(rows) {
            println!(
                "| {c} | {a:.5} ({:.2} %) | {b:.5} ({:.2} %) |",
                100.0 * a / exact,
                100.0 * b / exact
            );
        }
    }
    Ok(())
}
