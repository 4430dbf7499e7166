//! A bounded archive of mutually non-dominated points.

use serde::{Deserialize, Serialize};

use crate::dominance::{constrained_dominates, crowding_distance, same_outcome};
use crate::problem::Point;

/// Mutually non-dominated points under [`constrained_dominates`], at most
/// `capacity` of them.
///
/// While no feasible point is known the archive holds the least-violation points;
/// the first feasible point evicts them all. Failed evaluations are never stored.
/// When full, the most crowded member (smallest crowding distance, extremes kept)
/// is dropped, so the archive spreads along the front.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParetoArchive {
    capacity: usize,
    points: Vec<Point>,
}

impl ParetoArchive {
    /// An empty archive holding at most `capacity` points (at least 1).
    #[must_use]
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity: capacity.max(1),
            points: Vec::new(),
        }
    }

    /// Offers a point; returns `true` if it was stored (it may still be the one
    /// dropped by crowding when the archive overflows, in which case `false`).
    pub fn insert(&mut self, p: &Point) -> bool {
        if p.is_failed() {
            return false;
        }
        if self
            .points
            .iter()
            .any(|q| constrained_dominates(q, p) || same_outcome(q, p))
        {
            return false;
        }
        self.points.retain(|q| !constrained_dominates(p, q));
        self.points.push(p.clone());
        if self.points.len() > self.capacity {
            let dropped = self.drop_most_crowded();
            return dropped != self.points.len();
        }
        true
    }

    /// Removes the most crowded point and returns its former index.
    fn drop_most_crowded(&mut self) -> usize {
        let objs: Vec<&[f64]> = self
            .points
            .iter()
            .map(|q| q.objectives.as_deref().unwrap_or(&[]))
            .collect();
        let idx = if objs.iter().any(|o| o.is_empty()) {
            // Infeasible members all tie on violation: keep the oldest.
            self.points.len() - 1
        } else {
            let cd = crowding_distance(&objs);
            let mut best = 0;
            for (i, &d) in cd.iter().enumerate() {
                if d < cd[best] {
                    best = i;
                }
            }
            best
        };
        self.points.remove(idx);
        idx
    }

    /// The members thinned to at most `n` by repeatedly dropping the most
    /// crowded one (extremes are kept).
    #[must_use]
    pub fn reduced(&self, n: usize) -> Vec<Point> {
        let mut copy = self.clone();
        while copy.points.len() > n.max(1) {
            copy.drop_most_crowded();
        }
        copy.points
    }

    /// Current members.
    #[must_use]
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Number of members.
    #[must_use]
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// `true` when empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Maximum number of members.
    #[must_use]
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// `true` when the members are feasible (a non-empty archive is either all
    /// feasible or all infeasible).
    #[must_use]
    pub fn is_feasible(&self) -> bool {
        self.points.first().is_some_and(Point::is_feasible)
    }

    /// Objective vectors of the feasible members.
    #[must_use]
    pub fn objectives(&self) -> Vec<Vec<f64>> {
        self.points
            .iter()
            .filter_map(|p| p.is_feasible().then(|| p.objectives.clone()).flatten())
            .collect()
    }
}
