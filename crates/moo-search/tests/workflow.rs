//! The facade's workflow in miniature: a single-objective pattern search finds
//! a feasible seed from an infeasible start, then the Pareto search starts
//! from that seed alone. OSY has six variables and six constraints, like the
//! mechanism problem; 10 % of evaluations fail.

mod common;

use common::Flaky;
use moo_search::problems::Osy;
use moo_search::{
    Control, EvalFailure, Evaluation, ParetoSearch, ParetoSearchConfig, PatternSearch, Problem,
};

/// Seeding problem: minimize OSY's f2 under OSY's constraints, skipping the
/// objective at infeasible points (as the facade does with kinematic checks).
struct Seeding(Flaky<Osy>);
impl Problem for Seeding {
    fn bounds(&self) -> &[(f64, f64)] {
        self.0.bounds()
    }
    fn n_objectives(&self) -> usize {
        1
    }
    fn n_constraints(&self) -> usize {
        6
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let e = self.0.evaluate(x)?;
        if e.constraints.iter().any(|&g| g > 0.0) {
            return Ok(Evaluation::infeasible(e.constraints));
        }
        let f2 = e.objectives.map(|f| f[1]);
        Ok(Evaluation {
            objectives: f2.map(|v| vec![v]),
            constraints: e.constraints,
        })
    }
}

#[test]
fn seed_then_pareto_search() {
    let flaky = Flaky {
        inner: Osy::default(),
        percent: 10,
    };
    let start = vec![10.0, 10.0, 5.0, 6.0, 5.0, 10.0];
    let first = flaky.inner.evaluate(&start).unwrap();
    assert!(first.constraints.iter().filter(|&&g| g > 0.0).count() >= 2);

    let (seed, solver) = PatternSearch::new()
        .with_max_evaluations(3_000)
        .minimize(Seeding(flaky), start, 10_000)
        .unwrap();
    assert!(seed.is_feasible(), "{seed:?}");
    eprintln!(
        "seed after {} evaluations: f2 = {:?}",
        solver.evaluations(),
        seed.objectives
    );
    // The feasible minimum of f2 is 4, at (1, 1, 1, 0, 1, 0) on OSY's front
    // segment x2 = 2 - x1 (f2 = x1^2 + (2 - x1)^2 + 2, least at x1 = 1).
    let f2 = seed.objectives.as_ref().unwrap()[0];
    assert!((4.0..4.05).contains(&f2), "{f2}");

    let flaky = Flaky {
        inner: Osy::default(),
        percent: 10,
    };
    let mut search = ParetoSearch::new(
        &flaky,
        ParetoSearchConfig::default()
            .max_evaluations(3_000)
            .initial_samples(0),
    )
    .unwrap()
    .with_seeds(std::slice::from_ref(&seed.x))
    .unwrap();
    let mut checkpoints = 0;
    let out = search
        .run(&flaky, |pr, s| {
            if pr.iteration % 50 == 0 {
                checkpoints += serde_json::to_string(s).map(|_| 1).unwrap_or(0);
            }
            Control::Continue
        })
        .unwrap();
    eprintln!(
        "front {} points, {} evaluations, {} failures",
        out.front.len(),
        out.evaluations,
        out.failures
    );
    assert!(checkpoints > 0);
    // The last 20 % of the budget only refines, so the set need not be full.
    assert!(out.front.len() >= 40, "{}", out.front.len());
    assert!(out.front.iter().all(|p| p.is_feasible()));
    assert!(out.failures > 0);
}
