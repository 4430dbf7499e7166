//! What a simulation records at each step.

use serde::{Deserialize, Serialize};

/// The forces on the body at one instant (per unit span, inertial axes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ForceSample {
    /// Time.
    pub t: f64,
    /// Force by surface integration of pressure and wall shear.
    pub force: [f64; 2],
    /// Its pressure part.
    pub pressure_force: [f64; 2],
    /// Moment about the body's centre, counter-clockwise positive.
    pub moment: f64,
    /// Force from the rate of change of the vorticity's impulse, a second
    /// and independent estimate (central difference in time, so known one
    /// step later; `None` until then and for the last step). Valid only
    /// while the vorticity stays inside the grid: a wake that leaves it
    /// (a translating body's) takes its impulse along.
    pub impulse_force: Option<[f64; 2]>,
    /// Total circulation: the fluid's on the rows the Poisson solve sees,
    /// the body's 2ΩA and what has been carried out through the outer
    /// boundary. Zero in the exact solution; here it also carries the
    /// discretization of the wall layer (the no-slip slope is third order,
    /// the row sum first), O(Δμ S ω_body), which is large just after an
    /// impulsive start.
    pub circulation: f64,
    /// The largest cell Courant number of the step.
    pub courant: f64,
}

/// The recorded samples of a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ForceHistory {
    /// One sample per step, in time order.
    pub samples: Vec<ForceSample>,
}

impl ForceHistory {
    /// The samples with t in [t0, t1).
    pub fn window(&self, t0: f64, t1: f64) -> &[ForceSample] {
        let a = self.samples.partition_point(|s| s.t < t0);
        let b = self.samples.partition_point(|s| s.t < t1);
        &self.samples[a..b]
    }

    /// Time mean of the surface force over [t0, t1) (trapezoidal in the
    /// samples, which are equally spaced).
    pub fn mean_force(&self, t0: f64, t1: f64) -> [f64; 2] {
        let w = self.window(t0, t1);
        let n = w.len().max(1) as f64;
        let sum = w
            .iter()
            .fold([0.0, 0.0], |a, s| [a[0] + s.force[0], a[1] + s.force[1]]);
        [sum[0] / n, sum[1] / n]
    }
}
