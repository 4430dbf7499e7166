//! Pareto dominance, constrained dominance, non-dominated sorting and crowding distance.

use crate::problem::Point;

/// `true` when `a` Pareto-dominates `b` (minimization): no worse in every
/// objective and strictly better in at least one.
#[must_use]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut strictly = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            strictly = true;
        }
    }
    strictly
}

/// Deb's constrained dominance: a feasible point beats an infeasible one; of two
/// infeasible points the one with the smaller total violation wins (a failed
/// evaluation has infinite violation and loses to everything else); two feasible
/// points compare by Pareto dominance.
#[must_use]
pub fn constrained_dominates(a: &Point, b: &Point) -> bool {
    match (a.is_feasible(), b.is_feasible()) {
        (true, false) => true,
        (false, true) => false,
        (false, false) => a.violation < b.violation,
        (true, true) => match (&a.objectives, &b.objectives) {
            (Some(fa), Some(fb)) => dominates(fa, fb),
            _ => false,
        },
    }
}

/// `true` when two points are indistinguishable to [`constrained_dominates`]:
/// both feasible with equal objectives, or both infeasible with equal total
/// violation. Archives keep only one of such points.
#[must_use]
pub fn same_outcome(a: &Point, b: &Point) -> bool {
    a.is_feasible() == b.is_feasible()
        && if a.is_feasible() {
            a.objectives == b.objectives
        } else {
            a.violation == b.violation
        }
}

/// Fast non-dominated sorting (Deb et al. 2002) for any dominance relation on
/// `n` items: returns the fronts as index lists, best first; every index
/// appears exactly once.
pub fn non_dominated_sort_by<F>(n: usize, mut dom: F) -> Vec<Vec<usize>>
where
    F: FnMut(usize, usize) -> bool,
{
    let mut dominated_by_count = vec![0usize; n];
    let mut dominates_list: Vec<Vec<usize>> = vec![Vec::new(); n];
    for i in 0..n {
        for j in (i + 1)..n {
            if dom(i, j) {
                dominates_list[i].push(j);
                dominated_by_count[j] += 1;
            } else if dom(j, i) {
                dominates_list[j].push(i);
                dominated_by_count[i] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| dominated_by_count[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &i in &current {
            for &j in &dominates_list[i] {
                dominated_by_count[j] -= 1;
                if dominated_by_count[j] == 0 {
                    next.push(j);
                }
            }
        }
        next.sort_unstable();
        fronts.push(current);
        current = next;
    }
    fronts
}

/// Non-dominated sorting of objective vectors by plain Pareto dominance.
#[must_use]
pub fn non_dominated_sort(objectives: &[Vec<f64>]) -> Vec<Vec<usize>> {
    non_dominated_sort_by(objectives.len(), |i, j| {
        dominates(&objectives[i], &objectives[j])
    })
}

/// Non-dominated sorting of evaluated points by [`constrained_dominates`].
#[must_use]
pub fn constrained_non_dominated_sort(points: &[Point]) -> Vec<Vec<usize>> {
    non_dominated_sort_by(points.len(), |i, j| {
        constrained_dominates(&points[i], &points[j])
    })
}

/// Crowding distance (Deb et al. 2002) of a set of objective vectors: for each
/// objective, boundary points get `+inf` and inner points the normalized gap
/// between their neighbours; the sum over objectives is returned. Sets of up to
/// two points are all boundary points.
#[must_use]
#[allow(clippy::needless_range_loop)] // `k` indexes the inner vectors inside the sort closure
pub fn crowding_distance(objectives: &[&[f64]]) -> Vec<f64> {
    let n = objectives.len();
    let mut dist = vec![0.0; n];
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = objectives[0].len();
    let mut order: Vec<usize> = (0..n).collect();
    for k in 0..m {
        // Sort by objective k; ties broken by index so the result is reproducible.
        order.sort_by(|&a, &b| {
            objectives[a][k]
                .total_cmp(&objectives[b][k])
                .then(a.cmp(&b))
        });
        let lo = objectives[order[0]][k];
        let hi = objectives[order[n - 1]][k];
        dist[order[0]] = f64::INFINITY;
        dist[order[n - 1]] = f64::INFINITY;
        let range = hi - lo;
        if range <= 0.0 {
            continue;
        }
        for w in 1..(n - 1) {
            let gap = objectives[order[w + 1]][k] - objectives[order[w - 1]][k];
            dist[order[w]] += gap / range;
        }
    }
    dist
}
