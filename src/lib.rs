//! flapmech: design of flapping-wing mechanisms for micro air vehicles.
//!
//! The facade re-exports the five solver crates and composes them into the
//! paper's workflow.

pub use linkage_fem;
pub use moo_search;
pub use tolerance;
pub use uvlm2d;
pub use wing_power;

pub mod baseline;
pub mod cli;
pub mod custom;
pub mod error;
pub mod evaluate;
pub mod kinematics;
pub mod output;
pub mod plot;
pub mod report;
pub mod space;
pub mod topology;
pub mod workflow;

pub use error::FlapError;
