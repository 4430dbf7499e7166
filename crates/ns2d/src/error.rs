//! The solver's typed errors.

use thiserror::Error;

/// Everything that can go wrong when setting up or advancing a simulation.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Ns2dError {
    /// A body dimension is not a positive finite number, or the ellipse is
    /// not thinner than it is long.
    #[error("invalid body: {0}")]
    InvalidBody(String),
    /// A solver setting is out of its range (the message names it and why).
    #[error("invalid setting `{name}` = {value}: {reason}")]
    InvalidConfig {
        /// The setting's name, as its builder method spells it.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What the value must satisfy.
        reason: &'static str,
    },
    /// The motion returned a non-finite position, angle or rate.
    #[error("the motion is not finite at t = {t}")]
    NonFiniteMotion {
        /// The time at which the motion was asked for its state.
        t: f64,
    },
    /// The advective Courant number passed the stability limit: the time
    /// step is too large for the flow that developed.
    #[error(
        "Courant number {courant:.3} exceeds {limit} at t = {t:.6}: reduce the time step \
         (SolverConfig::with_time_step) or coarsen the grid"
    )]
    CourantExceeded {
        /// The largest cell Courant number of the step.
        courant: f64,
        /// The limit it passed.
        limit: f64,
        /// The time reached.
        t: f64,
    },
    /// The vorticity became non-finite (a diverged run).
    #[error("the solution diverged (non-finite vorticity) at t = {t:.6}")]
    Diverged {
        /// The time reached.
        t: f64,
    },
    /// An initial field was given after the simulation had started.
    #[error("the initial vorticity can only be set before the first step (t = {t})")]
    AlreadyStarted {
        /// The time reached.
        t: f64,
    },
    /// The no-slip influence matrix could not be factorized.
    #[error("the no-slip influence matrix is singular for this grid and time step")]
    SingularInfluence,
}
