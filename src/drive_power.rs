//! The power the drive delivers to pitch the wing, from the 2-D UVLM's
//! representative chord (docs/conventions.md, "Power is what the drive
//! delivers").
//!
//! The mechanism moves the pitch axis along the stroke; the chord pitches
//! about it. Its centre of mass sits `x_cg` behind the axis, at
//! `−x_cg (cos α, sin α)` from it in the solver's frame (the sign that
//! gives the solver's inertial moment S̃(a_z cos α − a_x sin α)), so
//! besides the sweep's own inertia (wing-power's I Ω̇) the pivot must push
//! the chord with the horizontal force of its centre of mass moving about
//! the axis,
//!
//!   F̃_c = S̃ d²(−cos α)/dt̃² = S̃ (sin α α̈ + cos α α̇²),
//!
//! and the drive delivers F̃_c Ω̃ through the pivot. Over a periodic cycle
//! that work equals the work of the inertial moment on the pitch,
//! ∫ C_M,inertial α̇ dt̃ (integration by parts), which the pitch's energy
//! books balance against the pitch's aerodynamic work, the stop's and the
//! damper's: so with a passive hinge the drive pays the pitch's work on the
//! fluid (and what the stop and damper dissipate) through the pivot, even
//! though no actuator pitches the wing. The hinge's own moment does no work
//! on the stroke: it acts about the span, and the arm turns about the
//! stroke axis.
//!
//! With a prescribed pitch the drive (through the pitch linkage) also
//! applies the moment that imposes α(t), M = Ĩ α̈ − C_M,aero − C_M,inertial,
//! and delivers M α̇ more; over a cycle the inertial parts cancel and the
//! pitch costs the drive its aerodynamic work, ⟨−C_M,aero α̇⟩.
//!
//! Everything is in the solver's units: forces in ½ρU_ref²c̄ R, powers in
//! ½ρU_ref³ S (S = c̄ R), the unit of
//! [`wing_power::CycleSamples::with_pitch_power`].

use uvlm2d::passive::PitchHistory;
use uvlm2d::{History, Kinematics, SolverConfig};

/// Inertia of the representative chord about its pitch axis, in the
/// solver's units: Ĩ = I/(½ρc̄⁴R), S̃ = m x_cg/(½ρc̄³R).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChordInertia {
    /// Moment of inertia about the pitch axis Ĩ.
    pub inertia: f64,
    /// Static moment S̃, centre of mass behind the axis positive.
    pub static_moment: f64,
}

/// The horizontal force F̃_c = S̃ (sin α α̈ + cos α α̇²) the pivot applies to
/// move the chord's centre of mass about the axis.
#[must_use]
pub fn coupling_force(static_moment: f64, alpha: f64, rate: f64, accel: f64) -> f64 {
    let (s, c) = alpha.sin_cos();
    static_moment * (s * accel + c * rate * rate)
}

/// The pitch's power at each sample of the range `steps` of a passive
/// solve: F̃_c Ω̃ (the pivot's coupling; the hinge has no actuator).
///
/// α̈ at an instant is the mean of the two steps' mean accelerations
/// around it (the solver records each step's (α̇_k − α̇_{k−1})/δt̃), a
/// centred difference; the range's last sample takes the step after it
/// from the range's first, as the cycle repeats.
#[must_use]
pub fn passive_pitch_power(
    history: &History,
    pitch: &PitchHistory,
    static_moment: f64,
    steps: std::ops::Range<usize>,
) -> Vec<f64> {
    let (first, n) = (steps.start, steps.len());
    steps
        .map(|k| {
            let next = if k + 1 < first + n { k + 1 } else { first };
            let accel = 0.5 * (pitch.alpha_ddot[k] + pitch.alpha_ddot[next]);
            let f = coupling_force(static_moment, history.alpha[k], pitch.alpha_dot[k], accel);
            f * history.sweep[k]
        })
        .collect()
}

/// The pitch's power at each sample of the range `steps` of a prescribed
/// solve of `kin` with `cfg`: the pivot's coupling F̃_c Ω̃ plus the
/// actuation M α̇, M = Ĩ α̈ − C_M,aero − C_M,inertial, for a chord of
/// inertia `chord` about `cfg.pivot`.
///
/// C_M,aero is the solver's whole moment about the pivot
/// ([`uvlm2d::pitch_analysis::aerodynamic_moment`]); α̇ comes from the
/// kinematics and α̈ from a central difference of it over 10⁻³ δt̃.
#[must_use]
pub fn prescribed_pitch_power<K: Kinematics + ?Sized>(
    kin: &K,
    cfg: &SolverConfig,
    history: &History,
    chord: ChordInertia,
    steps: std::ops::Range<usize>,
) -> Vec<f64> {
    let moment = uvlm2d::pitch_analysis::aerodynamic_moment(history, cfg);
    let dt = if history.t.len() > 1 {
        history.t[1] - history.t[0]
    } else {
        1.0
    };
    pitch_power_with_moment(kin, &history.t[steps.clone()], &moment[steps], chord, dt)
}

/// The pitch's power at instants `t` of a prescribed pitch whose whole
/// aerodynamic moment about the pitch axis is `moment` (C_M, same
/// convention as [`uvlm2d::pitch_analysis::aerodynamic_moment`]), for any
/// aerodynamic model: the pivot's coupling F̃_c Ω̃ plus the actuation M α̇
/// (see [`prescribed_pitch_power`]). α̈ is a central difference over
/// 10⁻³ `dt`.
#[must_use]
pub fn pitch_power_with_moment<K: Kinematics + ?Sized>(
    kin: &K,
    t: &[f64],
    moment: &[f64],
    chord: ChordInertia,
    dt: f64,
) -> Vec<f64> {
    let h = 1e-3 * dt;
    t.iter()
        .zip(moment)
        .map(|(&t, &moment)| {
            let s = kin.state(t);
            let accel = (kin.state(t + h).alpha_dot - kin.state(t - h).alpha_dot) / (2.0 * h);
            let az = kin.vertical_acceleration(t);
            let (sa, ca) = s.alpha.sin_cos();
            let inertial = chord.static_moment * (az * ca - s.du * sa);
            let actuation = chord.inertia * accel - moment - inertial;
            let f = coupling_force(chord.static_moment, s.alpha, s.alpha_dot, accel);
            f * s.u + actuation * s.alpha_dot
        })
        .collect()
}
