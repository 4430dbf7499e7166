//! flapmech: design of flapping-wing mechanisms for micro air vehicles.
//!
//! The facade re-exports the five solver crates; the composed workflow lives
//! here once they are in place.

pub use linkage_fem;
pub use moo_search;
pub use tolerance;
pub use uvlm2d;
pub use wing_power;
