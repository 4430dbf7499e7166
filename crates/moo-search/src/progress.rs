//! Progress reports handed to the per-iteration callback.

use serde::{Deserialize, Serialize};

/// What a solver reports after each generation (NSGA-II) or poll (pattern search).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    /// Completed iterations (generations or polls).
    pub iteration: u64,
    /// Evaluations spent, failed ones included.
    pub evaluations: u64,
    /// Failed evaluations so far.
    pub failures: u64,
    /// Size of the current non-dominated set (for NSGA-II its internal
    /// archive, up to four times the target size; the outcome is thinned).
    pub front_size: usize,
    /// `true` once a feasible point is known.
    pub feasible: bool,
    /// Hypervolume of the feasible front w.r.t. the configured reference point
    /// (`None` when no reference point was configured or nothing is feasible).
    pub hypervolume: Option<f64>,
}

/// Returned by the callback: go on, or stop after this iteration (the state
/// stays resumable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Control {
    /// Keep iterating.
    Continue,
    /// Stop now; `run` returns the current front.
    Stop,
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum StopReason {
    /// The evaluation budget is spent.
    Budget,
    /// Every mesh fell below the minimum mesh size.
    MeshConverged,
    /// Hypervolume and spread stopped changing (pattern-search Pareto method).
    Stalled,
    /// The callback asked to stop.
    Callback,
}
