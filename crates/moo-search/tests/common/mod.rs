//! Shared helpers for the integration tests.
#![allow(dead_code, unreachable_pub)]

use moo_search::{EvalFailure, Evaluation, Problem};

/// Wraps a problem so that about `percent` % of evaluations fail, decided by a
/// hash of the point's bits (so the outcome is a pure function of `x`).
pub struct Flaky<P> {
    pub inner: P,
    pub percent: u64,
}

pub fn hash_bits(x: &[f64]) -> u64 {
    let mut h: u64 = 0x9e37_79b9_7f4a_7c15;
    for v in x {
        h ^= v.to_bits();
        h = h.wrapping_mul(0xbf58_476d_1ce4_e5b9);
        h ^= h >> 31;
    }
    h
}

impl<P: Problem> Problem for Flaky<P> {
    fn bounds(&self) -> &[(f64, f64)] {
        self.inner.bounds()
    }
    fn n_objectives(&self) -> usize {
        self.inner.n_objectives()
    }
    fn n_constraints(&self) -> usize {
        self.inner.n_constraints()
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        if hash_bits(x) % 100 < self.percent {
            return Err(EvalFailure::new("singular mechanism (simulated)"));
        }
        self.inner.evaluate(x)
    }
}

/// Exact hypervolume of the continuous ZDT1 front for reference (1.1, 1.1).
pub const ZDT1_HV: f64 = 1.21 - 1.0 / 3.0;
/// Exact hypervolume of the continuous ZDT2 front for reference (1.1, 1.1).
pub const ZDT2_HV: f64 = 1.21 - 2.0 / 3.0;
