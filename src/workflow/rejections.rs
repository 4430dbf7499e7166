//! What the constraints rejected during the Pareto search.

use std::sync::atomic::{AtomicU64, Ordering};

use serde::{Deserialize, Serialize};

use crate::evaluate::CONSTRAINT_NAMES;

/// Why the Pareto search found what it found: how many evaluations each
/// constraint rejected (an evaluation can violate several).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Rejections {
    /// Evaluations made.
    pub evaluations: u64,
    /// Evaluations whose simulation or aerodynamics failed outright, or
    /// whose aerodynamics [`super::check_usable`] refused.
    pub failed: u64,
    /// Evaluations that met every constraint.
    pub feasible: u64,
    /// Per constraint (in [`CONSTRAINT_NAMES`] order), evaluations violating it.
    pub violated: [u64; 6],
}

impl Rejections {
    /// One sentence: what rejected how many candidates.
    pub fn summary(&self) -> String {
        let mut parts: Vec<String> = CONSTRAINT_NAMES
            .iter()
            .zip(self.violated)
            .filter(|(_, n)| *n > 0)
            .map(|(name, n)| format!("{name} {n}"))
            .collect();
        if self.failed > 0 {
            parts.push(format!(
                "failed to simulate or evaluate, or gave unusable aerodynamics {}",
                self.failed
            ));
        }
        format!(
            "{} of {} evaluations were feasible; rejected by: {}",
            self.feasible,
            self.evaluations,
            if parts.is_empty() {
                "nothing".to_string()
            } else {
                parts.join(", ")
            }
        )
    }
}

/// Thread-safe counters behind [`Rejections`], shared by the clones of a
/// [`super::ParetoProblem`].
#[derive(Debug, Default)]
pub struct RejectionTally {
    evaluations: AtomicU64,
    failed: AtomicU64,
    feasible: AtomicU64,
    violated: [AtomicU64; 6],
}

impl RejectionTally {
    /// Counters starting from `r` (a resumed run).
    pub fn from_rejections(r: &Rejections) -> Self {
        let t = Self::default();
        t.evaluations.store(r.evaluations, Ordering::Relaxed);
        t.failed.store(r.failed, Ordering::Relaxed);
        t.feasible.store(r.feasible, Ordering::Relaxed);
        for (c, v) in t.violated.iter().zip(r.violated) {
            c.store(v, Ordering::Relaxed);
        }
        t
    }

    /// Counts one evaluation: `None` when it failed, else its constraints.
    pub fn count(&self, constraints: Option<&[f64]>) {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        match constraints {
            None => {
                self.failed.fetch_add(1, Ordering::Relaxed);
            }
            Some(g) => {
                let mut ok = true;
                for (c, v) in self.violated.iter().zip(g) {
                    if *v > 0.0 {
                        c.fetch_add(1, Ordering::Relaxed);
                        ok = false;
                    }
                }
                if ok {
                    self.feasible.fetch_add(1, Ordering::Relaxed);
                }
            }
        }
    }

    /// The counts so far.
    pub fn snapshot(&self) -> Rejections {
        let mut violated = [0; 6];
        for (v, c) in violated.iter_mut().zip(&self.violated) {
            *v = c.load(Ordering::Relaxed);
        }
        Rejections {
            evaluations: self.evaluations.load(Ordering::Relaxed),
            failed: self.failed.load(Ordering::Relaxed),
            feasible: self.feasible.load(Ordering::Relaxed),
            violated,
        }
    }
}
