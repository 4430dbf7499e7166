//! A model that panics is recorded as a failed evaluation, not a crash.

use moo_search::{
    Control, EvalFailure, Evaluation, Nsga2, Nsga2Config, ParetoSearch, ParetoSearchConfig, Problem,
};

struct Panicky;
impl Problem for Panicky {
    fn bounds(&self) -> &[(f64, f64)] {
        &[(0.0, 1.0), (0.0, 1.0)]
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        assert!(x[0] < 0.8, "model blew up");
        if x[1] > 0.9 {
            // Malformed: wrong objective count.
            return Ok(Evaluation::objectives(vec![1.0]));
        }
        if x[1] > 0.8 {
            return Ok(Evaluation::objectives(vec![f64::NAN, 0.0]));
        }
        Ok(Evaluation::objectives(vec![x[0], 1.0 - x[0] + x[1]]))
    }
}

#[test]
fn panics_and_malformed_results_become_failures() {
    // Keep the test output clean: this binary only runs this test.
    std::panic::set_hook(Box::new(|_| {}));
    let out = Nsga2::new(&Panicky, Nsga2Config::default().max_evaluations(1_000))
        .unwrap()
        .run(&Panicky, |_, _| Control::Continue)
        .unwrap();
    assert_eq!(out.evaluations, 1_000);
    assert!(out.failures > 0);
    assert!(
        out.front
            .iter()
            .all(|p| p.is_feasible() && p.x[0] < 0.8 && p.x[1] <= 0.8)
    );
    let mut s =
        ParetoSearch::new(&Panicky, ParetoSearchConfig::default().max_evaluations(500)).unwrap();
    let out = s.run(&Panicky, |_, _| Control::Continue).unwrap();
    assert!(out.front.iter().all(|p| p.is_feasible() && p.x[0] < 0.8));
    let p = moo_search::evaluate_batch(
        &Panicky,
        vec![vec![0.9, 0.0], vec![0.1, 0.95], vec![0.1, 0.85]],
    );
    assert_eq!(p[0].failure.as_deref(), Some("the evaluation panicked"));
    assert!(p[1].failure.as_deref().unwrap().contains("objectives"));
    assert_eq!(p[2].failure.as_deref(), Some("non-finite objective value"));
    assert!(
        p.iter()
            .all(|q| q.violation.is_infinite() && !q.is_feasible())
    );
}
