//! Non-dimensional 2D extended unsteady vortex-lattice method (UVLM) for
//! hovering flapping wings, after App. A of the flapmech paper and Nguyen et
//! al. (2016).
//!
//! A thin, flat, rigid chord of unit length is split into `N` lumped-vortex
//! panels (bound vortex at d/4, collocation point at 3d/4 of each panel); a
//! trailing-edge vortex bound d/4 behind the TE is shed every step; Kelvin's
//! theorem closes the system. The wake is free (every vortex convects with
//! the velocity of all others) with a Vatistas n = 2 core that grows as
//! r̃_c² = 4α_L(1/Re + a1|Γ̃|)t̃; old vortices are merged into a far-field
//! circulation that still enters Kelvin's theorem. Forces come from the
//! unsteady Bernoulli pressure jump, plus Polhamus leading-edge suction
//! (factor η, rotated normal to the chord above α_c).
//!
//! The main call is [`solve`] with any [`Kinematics`] and a [`SolverConfig`]
//! (all defaults from the paper). A complete hover run, the paper's standard
//! case (fruit-fly pitch, sinusoidal sweep, φ0 = 125°, r_a = 3.7425, N = 20,
//! N_t = 2, three cycles, means over the last):
//!
//! ```
//! use uvlm2d::{solve, FruitFlyPitch, Hover, PitchRotation, SinusoidalSweep, SolverConfig};
//!
//! let kin = Hover::new(SinusoidalSweep::standard(), FruitFlyPitch::new(PitchRotation::Symmetric));
//! let sol = solve(&kin, &SolverConfig::default())?;
//! let means = sol.means();
//! assert!(means.c_l > 1.0 && means.c_l < 2.5);
//! // The last cycle at common instants, ready for the power model.
//! let cycle = sol.last_cycle();
//! assert_eq!(cycle.t.len(), cycle.c_h.len());
//! assert_eq!(cycle.sweep_accel.len(), cycle.c_l.len());
//! # Ok::<(), uvlm2d::UvlmError>(())
//! ```
//!
//! Mechanism-generated sweeps arrive as M uniform samples of Ω̃ over one
//! period; the stroke reversals are found from the samples and the fruit-fly
//! flips are tied to them:
//!
//! ```
//! use uvlm2d::{solve, Hover, PitchRotation, SolverConfig};
//!
//! let period = 11.22;
//! let samples: Vec<f64> = (0..360)
//!     .map(|i| std::f64::consts::FRAC_PI_2 * (std::f64::consts::TAU * i as f64 / 360.0).sin())
//!     .collect();
//! let kin = Hover::from_sweep_samples(period, &samples, PitchRotation::Symmetric)?;
//! let cfg = SolverConfig::default().with_panels(8).with_cycles(1.0).with_reynolds(3.7e4);
//! let sol = solve(&kin, &cfg)?;
//! let c = sol.last_cycle(); // t̃, Ω̃, Ω̃', C_L, C_H at the same instants
//! assert!(c.t.windows(2).all(|w| w[1] > w[0]));
//! # Ok::<(), uvlm2d::UvlmError>(())
//! ```
//!
//! Wakes that shed from both edges hold twice the vortices and cost up to
//! four times as much per step (the self-induction is O(N_w²)). Two opt-in
//! amalgamations keep them affordable, both exact in Kelvin's theorem and
//! the linear impulse: [`SolverConfig::lev_merge`] gathers a growing LEV's
//! feeding sheet (fast; its effect on the hover statistics is not
//! measured), and
//! [`SolverConfig::wake_thinning`] merges the wake older than a given age
//! pairwise (after half a period: attached means move < 1 %, shedding
//! statistics stay within their standard error; docs/validation.md):
//!
//! ```
//! use uvlm2d::{solve, FruitFlyPitch, Hover, LeadingEdge, PitchRotation, SinusoidalSweep, SolverConfig};
//! use uvlm2d::lesp::THIN_PLATE_LESP_CRIT;
//!
//! let kin = Hover::new(SinusoidalSweep::new(4.0), FruitFlyPitch::new(PitchRotation::Advanced));
//! let cfg = SolverConfig::default()
//!     .with_panels(8)
//!     .with_leading_edge(LeadingEdge::Shedding { lesp_crit: THIN_PLATE_LESP_CRIT })
//!     .with_wake_thinning(0.5);
//! let sol = solve(&kin, &cfg)?;
//! assert!(sol.history.gamma_lev.iter().any(|g| *g != 0.0));
//! # Ok::<(), uvlm2d::UvlmError>(())
//! ```
//!
//! A passive pitch degree of freedom (a torsional hinge at the pivot, with
//! inertia, damping, a static moment and optional stops, and an optional
//! plunge spring for the aeroelastic typical section) is integrated with
//! the UVLM, strongly coupled, by [`passive::solve_passive`]; the
//! kinematics then give the pivot motion only. [`pitch_analysis`] holds the
//! measures that compare a pitch history with published passive-pitch
//! studies (rotational power, phase of pitch reversal, sinusoid share).
//!
//! Optional crate feature `rayon`: split the wake self-induction of one solve
//! over threads for large wakes (`SolverConfig::parallel_min_wake`; off by
//! default).
//!
//! Instruction set (a benchmarking and reproducibility knob): the pair
//! kernels dispatch at run time to AVX-512, AVX2 + FMA or scalar code, the
//! best the CPU has. The environment variable `UVLM2D_SIMD=v4|v3|scalar|auto`
//! (read once, at the first kernel call) or [`kernel::set_simd`] forces a
//! lower one, e.g. to time the AVX2 path on an AVX-512 machine;
//! [`kernel::simd_level`] tells which one runs. The levels agree to
//! round-off, not bit for bit (`tests/simd_level.rs`).
//!
//! Limits: the chord is rigid and flat, the flow 2D and inviscid apart from
//! the core model; the LEV is modelled by suction analogy by default, or by
//! discrete leading-edge vortex shedding with the LESP criterion
//! ([`LeadingEdge::Shedding`], [`lesp`]; checked against the impulse theorem
//! and Kelvin's theorem and against published Navier–Stokes and water-tunnel
//! histories of pitch ramps and a large-amplitude pitch–plunge
//! (`tests/lev_validation.rs`), with no default critical LESP in the solver;
//! in hover its cycle means do not settle, docs/validation.md). The force is
//! evaluated at the step's instant with a backward
//! difference for dΓ/dt, so the first step of an impulsive start carries the
//! added-mass impulse. The lumped-vortex plate is matched to a wake step of
//! about one panel: at the paper's N_t = 2 high-frequency loads are
//! over-predicted (Theodorsen k = 1: +11 % at N = 20, against +5.5 % at
//! N_t = 1), and refining N_t alone does not cure it — refine N, or use
//! N_t = 1 or [`TeVortexPlacement::QuarterStep`]. See `docs/conventions.md`
//! for every sign convention.

pub mod config;
pub mod error;
pub mod kernel;
pub mod kinematics;
pub mod lesp;
pub mod output;
pub mod passive;
pub mod pitch_analysis;
pub mod solver;
pub mod steady;

pub use config::{LeadingEdge, SolverConfig, TeVortexPlacement, WakeLimit, WakeModel};
pub use error::UvlmError;
pub use kinematics::{
    ConstantPitch, FruitFlyPitch, HarmonicPlungePitch, Hover, ImpulsiveStart, KinematicState,
    Kinematics, PeriodicSpline, PitchProfile, PitchRamp, PitchRotation, RotationPitch,
    SampledSweep, Shifted, SinusoidalSweep, SweepProfile,
};
pub use output::{CycleMeans, CycleView, History, Solution, WakeSnapshot};
pub use passive::solve_passive;
pub use solver::solve;
pub use steady::{SteadyPlate, steady_flat_plate};
