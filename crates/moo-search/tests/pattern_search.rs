//! Single-objective pattern search through argmin's executor.

mod common;

use argmin::core::{Executor, State, TerminationReason};
use argmin::solver::neldermead::NelderMead;
use common::Flaky;
use moo_search::problems::{ConstrainedQuadratic, Rosenbrock, Zdt1};
use moo_search::{
    ConstraintHandling, EvalFailure, Evaluation, PatternSearch, PenalizedCost, PollBasis,
    PollOrder, Problem,
};

fn run<P: Problem + 'static>(p: P, solver: PatternSearch, x0: Vec<f64>) -> PatternSearch {
    let res = Executor::new(p, solver)
        .configure(|s| s.param(x0).max_iters(100_000))
        .run()
        .unwrap();
    assert_eq!(
        res.state().get_termination_reason(),
        Some(&TerminationReason::SolverConverged)
    );
    res.solver().clone()
}

#[test]
fn rosenbrock_from_the_classic_start() {
    // Minimum 0 at (1, 1). Coordinate GPS stops where the curved valley is
    // narrower than the mesh, so the tolerance is on f and on |x - 1|.
    for order in [PollOrder::Complete, PollOrder::Opportunistic] {
        let s = run(
            Rosenbrock::new(2),
            PatternSearch::new().with_order(order),
            vec![-1.2, 1.0],
        );
        let best = s.incumbent().unwrap();
        let f = best.objectives.as_ref().unwrap()[0];
        let err = best.x.iter().map(|v| (v - 1.0).abs()).fold(0.0, f64::max);
        eprintln!(
            "{order:?}: f {f:.2e}, |x-1| {err:.2e}, {} evaluations",
            s.evaluations()
        );
        assert!(f < 1e-6 && err < 2e-3, "{order:?}: {best:?}");
    }
    // The minimal n+1 basis also converges (more slowly).
    let s = run(
        Rosenbrock::new(2),
        PatternSearch::new().with_basis(PollBasis::Minimal),
        vec![-1.2, 1.0],
    );
    let f = s.incumbent().unwrap().objectives.as_ref().unwrap()[0];
    eprintln!("minimal basis: f {f:.2e}, {} evaluations", s.evaluations());
    assert!(f < 1e-4);
}

#[test]
fn constrained_quadratic_from_an_infeasible_start() {
    // KKT point (1, 1), f = 1, both constraints active. The start violates the
    // first constraint and the objective is not even computed there.
    let p = ConstrainedQuadratic::default();
    assert!(p.evaluate(&[3.0, -1.0]).unwrap().objectives.is_none());
    for c in [
        ConstraintHandling::FeasibilityFirst,
        ConstraintHandling::Penalty { weight: 10.0 },
    ] {
        for start in [vec![3.0, -1.0], vec![-3.5, -3.5]] {
            let s = run(
                ConstrainedQuadratic::default(),
                PatternSearch::new().with_constraints(c).unwrap(),
                start.clone(),
            );
            let best = s.incumbent().unwrap();
            assert!(best.is_feasible(), "{c:?} {start:?}");
            let f = best.objectives.as_ref().unwrap()[0];
            let err = ((best.x[0] - 1.0).powi(2) + (best.x[1] - 1.0).powi(2)).sqrt();
            eprintln!("{c:?} from {start:?}: f {f:.6}, |x - (1,1)| {err:.1e}");
            assert!(
                (f - 1.0).abs() < 1e-4 && err < 1e-4,
                "{c:?} {start:?}: {best:?}"
            );
        }
    }
}

/// A problem whose evaluations fail on half the plane; GPS must route around.
struct HoleyQuadratic;
impl Problem for HoleyQuadratic {
    fn bounds(&self) -> &[(f64, f64)] {
        &[(-5.0, 5.0), (-5.0, 5.0)]
    }
    fn n_objectives(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        if x[0] + x[1] < -1.0 {
            return Err(EvalFailure::new("singular"));
        }
        Ok(Evaluation::objectives(vec![
            (x[0] - 0.5).powi(2) + (x[1] - 0.25).powi(2),
        ]))
    }
}

#[test]
fn failed_evaluations_are_avoided_not_fatal() {
    let s = run(HoleyQuadratic, PatternSearch::new(), vec![4.0, 4.0]);
    let best = s.incumbent().unwrap();
    assert!((best.x[0] - 0.5).abs() < 1e-5 && (best.x[1] - 0.25).abs() < 1e-5);
    // 20 % random failures around Rosenbrock: still converges to the valley floor.
    let s = run(
        Flaky {
            inner: Rosenbrock::new(2),
            percent: 20,
        },
        PatternSearch::new(),
        vec![-1.2, 1.0],
    );
    let f = s.incumbent().unwrap().objectives.as_ref().unwrap()[0];
    eprintln!(
        "flaky Rosenbrock: f {f:.2e}, {} failures of {}",
        s.failures(),
        s.evaluations()
    );
    assert!(s.failures() > 0 && f < 1e-4);
}

#[test]
fn evaluation_budget_and_serde_state() {
    let res = Executor::new(
        Rosenbrock::new(2),
        PatternSearch::new().with_max_evaluations(100),
    )
    .configure(|s| s.param(vec![-1.2, 1.0]).max_iters(10_000))
    .run()
    .unwrap();
    let s = res.solver();
    assert!(s.evaluations() >= 100 && s.evaluations() <= 104);
    // The solver state (argmin checkpoints it) round-trips through JSON.
    let json = serde_json::to_string(s).unwrap();
    let back: PatternSearch = serde_json::from_str(&json).unwrap();
    assert_eq!(&back, s);
}

#[test]
fn minimize_convenience_and_borrowed_problem() {
    let p = ConstrainedQuadratic::default();
    let (best, solver) = PatternSearch::new()
        .minimize(&p, vec![3.0, -1.0], 10_000)
        .unwrap();
    assert!(best.is_feasible() && (best.objectives.unwrap()[0] - 1.0).abs() < 1e-4);
    assert!(solver.evaluations() > 0);
    // `p` is still usable: it was lent, not moved.
    assert_eq!(p.n_constraints(), 2);
    let err = PatternSearch::new()
        .minimize(&p, vec![1.0], 10)
        .unwrap_err();
    assert!(matches!(err, moo_search::MooError::Solver(_)), "{err}");
}

#[test]
fn wrong_problems_are_errors_not_panics() {
    let multi = Executor::new(Zdt1::new(3), PatternSearch::new())
        .configure(|s| s.param(vec![0.5; 3]))
        .run();
    assert!(multi.is_err());
    let short = Executor::new(Rosenbrock::new(2), PatternSearch::new())
        .configure(|s| s.param(vec![0.5]))
        .run();
    assert!(short.is_err());
    assert!(PatternSearch::new().with_mesh(0.1, 0.2).is_err());
    assert!(
        PatternSearch::new()
            .with_constraints(ConstraintHandling::Penalty { weight: -1.0 })
            .is_err()
    );
}

#[test]
fn argmin_nelder_mead_through_the_penalty_adapter() {
    let cost = PenalizedCost {
        problem: Rosenbrock::new(2),
        weight: 0.0,
    };
    let nm = NelderMead::new(vec![vec![-1.2, 1.0], vec![-1.0, 1.0], vec![-1.2, 1.2]])
        .with_sd_tolerance(1e-12)
        .unwrap();
    let res = Executor::new(cost, nm)
        .configure(|s| s.max_iters(2_000))
        .run()
        .unwrap();
    let x = res.state().get_best_param().unwrap();
    assert!(
        (x[0] - 1.0).abs() < 1e-4 && (x[1] - 1.0).abs() < 1e-4,
        "{x:?}"
    );
}

mod argmin_checkpoint {
    use super::*;
    use argmin::core::checkpointing::{Checkpoint, CheckpointingFrequency};
    use argmin::core::observers::{Observe, ObserverMode};
    use argmin::core::{Error, KV};
    use moo_search::PatternState;
    use std::cell::RefCell;
    use std::rc::Rc;

    /// Keeps the latest checkpoint in memory. (argmin's `IterState` holds
    /// infinite costs, e.g. the default target cost, so it does not
    /// round-trip through JSON; a real checkpoint would use a binary format.)
    #[derive(Clone, Default)]
    struct MemoryCheckpoint(Rc<RefCell<Option<(PatternSearch, PatternState)>>>);

    impl Checkpoint<PatternSearch, PatternState> for MemoryCheckpoint {
        fn save(&self, solver: &PatternSearch, state: &PatternState) -> Result<(), Error> {
            *self.0.borrow_mut() = Some((solver.clone(), state.clone()));
            Ok(())
        }
        fn load(&self) -> Result<Option<(PatternSearch, PatternState)>, Error> {
            Ok(self.0.borrow().clone())
        }
        fn frequency(&self) -> CheckpointingFrequency {
            CheckpointingFrequency::Always
        }
    }

    /// Simulates a kill: fails the run at a given iteration.
    struct KillAt(u64);
    impl Observe<PatternState> for KillAt {
        fn observe_iter(&mut self, state: &PatternState, _kv: &KV) -> Result<(), Error> {
            if state.get_iter() == self.0 {
                return Err(argmin::core::ArgminError::InvalidParameter {
                    text: "killed".to_owned(),
                }
                .into());
            }
            Ok(())
        }
    }

    #[test]
    fn argmin_checkpoint_resume_equals_uninterrupted() {
        let start = vec![3.0, -1.0];
        let full = Executor::new(ConstrainedQuadratic::default(), PatternSearch::new())
            .configure(|s| s.param(start.clone()).max_iters(200))
            .run()
            .unwrap();

        let cp = MemoryCheckpoint::default();
        let killed = Executor::new(ConstrainedQuadratic::default(), PatternSearch::new())
            .configure(|s| s.param(start.clone()).max_iters(200))
            .checkpointing(cp.clone())
            .add_observer(KillAt(10), ObserverMode::Always)
            .run();
        assert!(killed.is_err());
        assert!(cp.0.borrow().is_some());

        let resumed = Executor::new(ConstrainedQuadratic::default(), PatternSearch::new())
            .configure(|s| s.param(vec![0.0, 0.0]).max_iters(200))
            .checkpointing(cp)
            .run()
            .unwrap();
        assert!(full.state().get_iter() > 20);
        assert_eq!(resumed.solver(), full.solver());
        assert_eq!(resumed.state().get_iter(), full.state().get_iter());
        assert_eq!(
            resumed.state().get_best_param(),
            full.state().get_best_param()
        );
    }
}
