//! The shipped test problems against their analytic definitions.

use approx::assert_relative_eq;
use moo_search::problems::{
    Bnh, ConstrainedQuadratic, Dtlz1, Dtlz2, Osy, Rosenbrock, Tnk, TwoParaboloids, Zdt1, Zdt2,
    Zdt3, Zdt4, Zdt6,
};
use moo_search::{Problem, evaluate_batch};

fn f(p: &impl Problem, x: &[f64]) -> Vec<f64> {
    p.evaluate(x).unwrap().objectives.unwrap()
}

#[test]
fn zdt_family_at_g_equal_one_lies_on_the_front() {
    for t in [0.0, 0.09, 0.25, 0.64, 1.0] {
        let mut x = vec![0.0; 30];
        x[0] = t;
        assert_relative_eq!(f(&Zdt1::new(30), &x)[1], 1.0 - t.sqrt());
        assert_relative_eq!(f(&Zdt2::new(30), &x)[1], 1.0 - t * t);
        let z3 = f(&Zdt3::new(30), &x)[1];
        assert_relative_eq!(
            z3,
            1.0 - t.sqrt() - t * (10.0 * std::f64::consts::PI * t).sin()
        );
        let mut x4 = vec![0.0; 10];
        x4[0] = t;
        assert_relative_eq!(f(&Zdt4::new(10), &x4)[1], 1.0 - t.sqrt(), epsilon = 1e-12);
        let z6 = f(&Zdt6::new(10), &x4);
        assert_relative_eq!(z6[1], 1.0 - z6[0] * z6[0], epsilon = 1e-12);
    }
    // Off the front g > 1 raises f2.
    assert!(f(&Zdt1::new(30), &[0.5; 30])[1] > 1.0 - 0.5f64.sqrt());
}

#[test]
fn dtlz_fronts() {
    // Distance variables at 0.5 put DTLZ1 on sum f = 0.5, DTLZ2 on |f| = 1.
    for (a, b) in [(0.1, 0.7), (0.5, 0.5), (0.9, 0.2)] {
        let mut x = vec![0.5; 7];
        x[0] = a;
        x[1] = b;
        let f1 = f(&Dtlz1::new(3, 5), &x);
        assert_relative_eq!(f1.iter().sum::<f64>(), 0.5, epsilon = 1e-12);
        let mut x = vec![0.5; 12];
        x[0] = a;
        x[1] = b;
        let f2 = f(&Dtlz2::new(3, 10), &x);
        assert_relative_eq!(f2.iter().map(|v| v * v).sum::<f64>(), 1.0, epsilon = 1e-12);
    }
    for p in Dtlz2::true_front_3d(7) {
        assert_relative_eq!(p.iter().map(|v| v * v).sum::<f64>(), 1.0, epsilon = 1e-12);
    }
}

#[test]
fn constrained_problem_fronts_are_feasible() {
    // Published Pareto-optimal decision vectors must satisfy every constraint.
    let bnh = Bnh::default();
    for x in [[0.0, 0.0], [1.5, 1.5], [3.0, 3.0], [4.0, 3.0], [5.0, 3.0]] {
        assert!(
            bnh.evaluate(&x)
                .unwrap()
                .constraints
                .iter()
                .all(|&g| g <= 1e-12)
        );
    }
    let osy = Osy::default();
    for x in [
        [5.0, 1.0, 5.0, 0.0, 5.0, 0.0],
        [5.0, 1.0, 1.0, 0.0, 1.0, 0.0],
        [0.0, 2.0, 1.0, 0.0, 1.0, 0.0],
        [1.0, 1.0, 1.0, 0.0, 1.0, 0.0],
    ] {
        assert!(
            osy.evaluate(&x)
                .unwrap()
                .constraints
                .iter()
                .all(|&g| g <= 1e-12)
        );
    }
    // OSY's extreme: f = (-274, 76) at (5, 1, 5, 0, 5, 0).
    assert_eq!(f(&osy, &[5.0, 1.0, 5.0, 0.0, 5.0, 0.0]), vec![-274.0, 76.0]);
    let tf = Tnk::true_front(2000);
    let pts = evaluate_batch(&Tnk::default(), tf.clone());
    for p in pts {
        // On the g1 = 0 boundary (to rounding) and inside g2.
        assert!(p.constraints[0].abs() < 1e-12 && p.constraints[1] <= 0.0);
    }
    assert!(Osy::true_front(50).len() > 100);
}

#[test]
fn two_paraboloid_and_single_objective_checks() {
    for p in TwoParaboloids::true_front(11) {
        assert_relative_eq!(p[0].sqrt() + p[1].sqrt(), 18f64.sqrt(), epsilon = 1e-12);
    }
    assert_eq!(f(&TwoParaboloids::default(), &[1.0, 2.0]), vec![0.0, 18.0]);
    assert_eq!(f(&Rosenbrock::new(4), &[1.0; 4]), vec![0.0]);
    assert_relative_eq!(
        f(&Rosenbrock::new(2), &[-1.2, 1.0])[0],
        24.2,
        epsilon = 1e-12
    );
    let cq = ConstrainedQuadratic::default();
    let e = cq.evaluate(&[1.0, 1.0]).unwrap();
    assert_eq!(e.objectives, Some(vec![1.0]));
    assert_eq!(e.constraints, vec![0.0, 0.0]);
}
