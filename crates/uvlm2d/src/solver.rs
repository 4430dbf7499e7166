//! The time-marching solver.

use std::f64::consts::TAU;

use faer::Mat;
use faer::linalg::solvers::DenseSolveCore;
use pulp::Arch;

use crate::config::{LeadingEdge, SolverConfig, TeVortexPlacement, WakeLimit, WakeModel};
use crate::error::UvlmError;
use crate::kernel::{at_point_with, on_wake_with, self_induction_with};
use crate::kinematics::{KinematicState, Kinematics};
use crate::output::{History, Solution, WakeSnapshot};

/// Inverse of the body-frame influence matrix of the flat plate, rows
/// 0..N the normal velocity at the collocation points from unit vortices at
/// the N bound vortices and the trailing-edge vortex, row N Kelvin's theorem.
/// It depends only on N (the chord is rigid and flat), so it is built once
/// per solve.
pub(crate) fn influence_inverse(n: usize, xi_te: f64) -> Vec<f64> {
    let d = 1.0 / n as f64;
    let xi_vortex = |i: usize| {
        if i < n { (i as f64 + 0.25) * d } else { xi_te }
    };
    let a = Mat::<f64>::from_fn(n + 1, n + 1, |j, i| {
        if j == n {
            1.0
        } else {
            let xc = (j as f64 + 0.75) * d;
            1.0 / (TAU * (xi_vortex(i) - xc))
        }
    });
    let inv = a.partial_piv_lu().inverse();
    let mut out = Vec::with_capacity((n + 1) * (n + 1));
    for j in 0..=n {
        for i in 0..=n {
            out.push(inv[(j, i)]);
        }
    }
    out
}

/// A fixed-capacity `f64` array whose first element sits on a 64-byte
/// boundary, so that every wake array has the same SIMD alignment phase and
/// the pair kernel never splits a cache line. Never reallocates.
struct AlignedVec {
    data: Vec<f64>,
    off: usize,
    len: usize,
}

impl AlignedVec {
    fn with_capacity(cap: usize) -> Self {
        let data = vec![0.0; cap + 8];
        let off = data.as_ptr().align_offset(64).min(8);
        Self { data, off, len: 0 }
    }
    fn as_slice(&self) -> &[f64] {
        &self.data[self.off..self.off + self.len]
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.data[self.off..self.off + self.len]
    }
    fn push(&mut self, v: f64) {
        self.data[self.off + self.len] = v;
        self.len += 1;
    }
    fn remove(&mut self, i: usize) {
        let (a, b) = (self.off + i, self.off + self.len);
        self.data.copy_within(a + 1..b, a);
        self.len -= 1;
    }
    fn drain_front(&mut self, k: usize) {
        let (a, b) = (self.off, self.off + self.len);
        self.data.copy_within(a + k..b, a);
        self.len -= k;
    }
}

/// Structure-of-arrays wake storage, preallocated to its final size so the
/// time loop never allocates.
struct Wake {
    x: AlignedVec,
    z: AlignedVec,
    gamma: AlignedVec,
    core2: AlignedVec,
    growth: AlignedVec,
    ux: AlignedVec,
    uz: AlignedVec,
    /// Step at which each vortex was shed (truncation counts steps, so a
    /// step that sheds a leading-edge vortex too keeps both).
    born: Vec<usize>,
    /// Whether each vortex left the leading edge (thinning pairs vortices of
    /// one edge only).
    from_le: Vec<bool>,
    /// r_c² every vortex is born with (`SolverConfig::initial_core`²).
    core0: f64,
    far: f64,
}

impl Wake {
    fn with_capacity(n: usize, core0: f64) -> Self {
        let v = || AlignedVec::with_capacity(n);
        Self {
            x: v(),
            z: v(),
            gamma: v(),
            core2: v(),
            growth: v(),
            ux: v(),
            uz: v(),
            born: Vec::with_capacity(n),
            from_le: Vec::with_capacity(n),
            core0,
            far: 0.0,
        }
    }
    fn push(&mut self, x: f64, z: f64, gamma: f64, growth: f64, step: usize, from_le: bool) {
        self.born.push(step);
        self.from_le.push(from_le);
        self.x.push(x);
        self.z.push(z);
        self.gamma.push(gamma);
        self.core2.push(self.core0);
        self.growth.push(growth);
        self.ux.push(0.0);
        self.uz.push(0.0);
    }
    /// Every per-vortex float array, for edits that must touch them all.
    fn columns(&mut self) -> [&mut AlignedVec; 7] {
        [
            &mut self.x,
            &mut self.z,
            &mut self.gamma,
            &mut self.core2,
            &mut self.growth,
            &mut self.ux,
            &mut self.uz,
        ]
    }
    /// Merges the `k` oldest vortices into the far-field circulation.
    fn merge_oldest(&mut self, k: usize) {
        self.far += self.gamma.as_slice()[..k].iter().sum::<f64>();
        for v in self.columns() {
            v.drain_front(k);
        }
        self.born.drain(..k);
        self.from_le.drain(..k);
    }
    /// Merges vortex `i` into vortex `j` (same sign): circulation-weighted
    /// centroid, so Kelvin and the linear impulse are unchanged, and a core
    /// that keeps the pair's second moment of vorticity. For the Vatistas
    /// n = 2 core that moment is Γ r_c², so r_c² of the pair is the weighted
    /// mean of r_c² plus Γ_iΓ_j/Γ² times their squared distance.
    fn merge_into(&mut self, i: usize, j: usize, growth: f64) {
        let (gi, gj) = (self.gamma.as_slice()[i], self.gamma.as_slice()[j]);
        let g = gi + gj;
        let (wi, wj) = (gi / g, gj / g);
        let xs = self.x.as_mut_slice();
        let dx = xs[i] - xs[j];
        xs[j] = wi * xs[i] + wj * xs[j];
        let zs = self.z.as_mut_slice();
        let dz = zs[i] - zs[j];
        zs[j] = wi * zs[i] + wj * zs[j];
        let c2 = self.core2.as_mut_slice();
        c2[j] = wi * c2[i] + wj * c2[j] + wi * wj * (dx * dx + dz * dz);
        self.gamma.as_mut_slice()[j] = g;
        self.growth.as_mut_slice()[j] = growth;
        for v in self.columns() {
            v.remove(i);
        }
        self.born.remove(i);
        self.from_le.remove(i);
    }
    /// Pairs the vortices shed on the odd step `b` with those their edge shed
    /// on step `b - 1` (see [`SolverConfig::wake_thinning`]), except the
    /// vortex a feeding sheet still gathers into. Returns the removed indices
    /// in decreasing order (at most one per edge).
    fn thin_step(
        &mut self,
        b: usize,
        feeding: Option<usize>,
        growth: impl Fn(f64) -> f64,
    ) -> [Option<usize>; 2] {
        let mut removed = [None, None];
        if b.is_multiple_of(2) {
            return removed;
        }
        let lo = self.born.partition_point(|&s| s < b);
        let hi = self.born.partition_point(|&s| s <= b);
        let lo_prev = self.born.partition_point(|&s| s < b - 1);
        let mut slot = 0;
        for i in (lo..hi).rev() {
            let Some(j) = (lo_prev..lo).find(|&j| self.from_le[j] == self.from_le[i]) else {
                continue;
            };
            let (gi, gj) = (self.gamma.as_slice()[i], self.gamma.as_slice()[j]);
            if gi * gj <= 0.0 || feeding == Some(i) || feeding == Some(j) {
                continue;
            }
            self.merge_into(i, j, growth(gi + gj));
            removed[slot] = Some(i);
            slot += 1;
        }
        removed
    }
    /// Number of leading vortices shed before `step`.
    fn shed_before(&self, step: usize) -> usize {
        self.born.partition_point(|&b| b < step)
    }
    fn snapshot(&self, step: usize, t: f64) -> WakeSnapshot {
        WakeSnapshot {
            step,
            t,
            x: self.x.as_slice().to_vec(),
            z: self.z.as_slice().to_vec(),
            gamma: self.gamma.as_slice().to_vec(),
            core2: self.core2.as_slice().to_vec(),
            far_gamma: self.far,
        }
    }
}

/// The leading-edge vortex that the current feeding sheet gathers into.
#[derive(Clone, Copy)]
struct Feeding {
    /// Its index in the wake arrays.
    index: usize,
    /// How many steps' shedding it holds.
    members: usize,
    /// The last step that added to it.
    last_step: usize,
}

/// Time-step plan derived from the kinematics and the configuration.
pub(crate) struct Plan {
    dt: f64,
    pub(crate) steps: usize,
    steps_per_cycle: Option<usize>,
    period: Option<f64>,
    wake_cap: usize,
}

fn plan<K: Kinematics + ?Sized>(kin: &K, cfg: &SolverConfig) -> Result<Plan, UvlmError> {
    let vref = kin.reference_speed();
    if !(vref.is_finite() && vref > 0.0) {
        return Err(UvlmError::BadReferenceSpeed(vref));
    }
    let d = 1.0 / cfg.panels as f64;
    let dt_nominal = d / vref / cfg.time_divisor as f64;
    let period = kin.period();
    let too_many = |needed: f64| UvlmError::TooManySteps {
        needed: if needed.is_finite() && needed < usize::MAX as f64 {
            needed as usize
        } else {
            usize::MAX
        },
        limit: cfg.max_steps,
    };
    let (dt, steps, spc) = match period {
        Some(p) => {
            if !(p.is_finite() && p > 0.0) {
                return Err(UvlmError::InvalidParameter {
                    name: "period",
                    value: p,
                    reason: "the kinematics' period must be finite and > 0",
                });
            }
            let spc_f = (p / dt_nominal).ceil();
            if spc_f > cfg.max_steps as f64 {
                return Err(too_many(spc_f));
            }
            let spc = (spc_f as usize).max(1);
            let dt = p / spc as f64;
            let steps_f = match cfg.duration {
                Some(dur) => (dur / dt).round(),
                None => (cfg.cycles * spc as f64).round(),
            };
            if steps_f > cfg.max_steps as f64 {
                return Err(too_many(steps_f));
            }
            (dt, (steps_f as usize).max(1), Some(spc))
        }
        None => {
            let dur = cfg.duration.ok_or(UvlmError::MissingDuration)?;
            let steps_f = (dur / dt_nominal).round();
            if steps_f > cfg.max_steps as f64 {
                return Err(too_many(steps_f));
            }
            (dt_nominal, (steps_f as usize).max(1), None)
        }
    };
    let wake_cap = match (cfg.wake_limit, spc) {
        (WakeLimit::Cycles(c), Some(m)) => ((c * m as f64).round() as usize).max(1),
        (WakeLimit::Vortices(v), _) => v,
        _ => steps,
    }
    .min(steps);
    Ok(Plan {
        dt,
        steps,
        steps_per_cycle: spc,
        period,
        wake_cap,
    })
}

/// Chord geometry at one instant.
#[derive(Clone, Copy)]
struct Geometry {
    sa: f64,
    ca: f64,
    nx: f64,
    nz: f64,
    lex: f64,
    lez: f64,
}

impl Geometry {
    fn new(s: &KinematicState, a: f64) -> Self {
        let (sa, ca) = s.alpha.sin_cos();
        Self {
            sa,
            ca,
            nx: -sa,
            nz: ca,
            lex: s.x + a * ca,
            lez: s.z + a * sa,
        }
    }
    /// The point at `xi` chords behind the leading edge.
    fn point(&self, xi: f64) -> (f64, f64) {
        (self.lex - xi * self.ca, self.lez - xi * self.sa)
    }
}

/// Loads and diagnostics of one step, evaluated for a given chord state
/// against the current wake (see [`Stepper::evaluate`]).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct StepLoads {
    /// Vertical force coefficient C_L.
    pub(crate) cz: f64,
    /// Horizontal force coefficient C_H.
    pub(crate) cx: f64,
    /// Drag coefficient.
    pub(crate) c_d: f64,
    /// Net normal force (pressure + LEV force when separated).
    pub(crate) cf_net: f64,
    /// dΓ/dt part of the pressure normal force.
    pub(crate) cf_unsteady: f64,
    /// Raw leading-edge suction coefficient.
    pub(crate) c_les: f64,
    /// Pressure moment about the pitch axis.
    pub(crate) cm: f64,
    /// The leading-edge-suction regime used (see [`Stepper::evaluate_with`]).
    pub(crate) les_regime: f64,
    /// The dΓ/dt part of the pressure moment about the pitch axis.
    pub(crate) cm_unsteady: f64,
    /// Moment about the pitch axis of the whole aerodynamic load: the
    /// pressure moment plus that of the Polhamus force rotated normal to the
    /// chord (acting at the leading-edge panel vortex); the attached
    /// (chordwise) suction passes through the axis.
    pub(crate) cm_aero: f64,
    lesp: f64,
    g_lev: f64,
    levx: f64,
    levz: f64,
    ix: f64,
    iz: f64,
    wake_sum: f64,
}

/// The time-marching state of one solve: the wake, the previous step's bound
/// circulation and every per-solve constant and scratch buffer. One step is
/// [`Stepper::evaluate`] (bound solution and loads for a chord state; it
/// reads the wake but changes nothing that the next evaluation depends on,
/// so it may be repeated, e.g. by a coupled structural iteration) followed
/// by [`Stepper::commit`] (record, shed, convect, truncate). The last
/// evaluation before a commit must be at the committed state.
pub(crate) struct Stepper<'c> {
    cfg: &'c SolverConfig,
    pub(crate) plan: Plan,
    arch: Arch,
    n: usize,
    d: f64,
    a: f64,
    xi_b: Vec<f64>,
    xi_c: Vec<f64>,
    xi_te: f64,
    ainv: Vec<f64>,
    vref: f64,
    les_coef: Vec<f64>,
    lesp_crit: Option<f64>,
    lev_b: Vec<f64>,
    lev_t: Vec<f64>,
    lev_h: Vec<f64>,
    lesp_scale: crate::lesp::LespScale,
    growth_base: f64,
    inv_re: f64,
    wake: Wake,
    #[cfg(feature = "rayon")]
    scratch: Option<crate::kernel::PairScratch>,
    rhs: Vec<f64>,
    gam: Vec<f64>,
    gam_prev: Vec<f64>,
    qx: Vec<f64>,
    feeding: Option<Feeding>,
    thin_age: Option<usize>,
    pub(crate) hist: History,
    snapshots: Vec<WakeSnapshot>,
}

impl<'c> Stepper<'c> {
    /// Validates the configuration, plans the steps and allocates all storage.
    pub(crate) fn new<K: Kinematics + ?Sized>(
        kin: &K,
        cfg: &'c SolverConfig,
    ) -> Result<Self, UvlmError> {
        cfg.validate()?;
        let plan = plan(kin, cfg)?;
        let arch = crate::kernel::arch();
        let n = cfg.panels;
        let d = 1.0 / n as f64;
        let a = cfg.pivot;
        let xi_b: Vec<f64> = (0..n).map(|i| (i as f64 + 0.25) * d).collect();
        let xi_c: Vec<f64> = (0..n).map(|j| (j as f64 + 0.75) * d).collect();
        let xi_te = 1.0
            + match cfg.te_vortex {
                TeVortexPlacement::QuarterPanel => 0.25 * d,
                TeVortexPlacement::QuarterStep => 0.25 * d / cfg.time_divisor as f64,
            };
        let ainv = influence_inverse(n, xi_te);
        let vref = kin.reference_speed();
        // Normal velocity at the LE panel vortex per unit circulation of the
        // other bound vortices (all on the chord line, so purely normal).
        let les_coef: Vec<f64> = (1..=n)
            .map(|i| {
                let xi = if i < n { xi_b[i] } else { xi_te };
                1.0 / (TAU * (xi - xi_b[0]))
            })
            .collect();
        let lesp_crit = match cfg.leading_edge {
            LeadingEdge::Shedding { lesp_crit } => Some(lesp_crit),
            _ => None,
        };
        let lesp_scale = crate::lesp::LespScale::new(n)?;
        // A shedding step adds two vortices.
        let per_step = if lesp_crit.is_some() { 2 } else { 1 };
        let wake = Wake::with_capacity(
            per_step * (plan.wake_cap + 1),
            cfg.initial_core * cfg.initial_core,
        );
        #[cfg(feature = "rayon")]
        let scratch = cfg
            .parallel_min_wake
            .map(|_| crate::kernel::PairScratch::new(plan.wake_cap + 1));
        // Age (steps) at which the wake is thinned; periodic kinematics only.
        let thin_age = match (cfg.wake_thinning, plan.steps_per_cycle) {
            (Some(age), Some(m)) => Some(((age * m as f64).round() as usize).max(1)),
            _ => None,
        };
        let hist = History::with_capacity(plan.steps);
        Ok(Self {
            cfg,
            arch,
            n,
            d,
            a,
            xi_b,
            xi_c,
            xi_te,
            ainv,
            vref,
            les_coef,
            lesp_crit,
            // Bound response to a unit leading-edge vortex (scratch).
            lev_b: vec![0.0; n + 1],
            lev_t: vec![0.0; n],
            lev_h: vec![0.0; n + 1],
            lesp_scale,
            growth_base: 4.0 * cfg.lamb,
            inv_re: 1.0 / cfg.reynolds,
            wake,
            #[cfg(feature = "rayon")]
            scratch,
            rhs: vec![0.0; n + 1],
            gam: vec![0.0; n + 1],
            gam_prev: vec![0.0; n],
            qx: vec![0.0; n],
            feeding: None,
            thin_age,
            hist,
            snapshots: Vec::new(),
            plan,
        })
    }

    /// Time step δt̃.
    pub(crate) fn dt(&self) -> f64 {
        self.plan.dt
    }

    /// Core-growth rate of a vortex of circulation g (Ramasamy–Leishman).
    fn growth(&self, g: f64) -> f64 {
        self.growth_base * (self.inv_re + self.cfg.squire * g.abs())
    }

    /// Bound circulation and loads of step `step` (time `t`) for the chord
    /// state `s`. Writes only scratch buffers: calling it again with another
    /// state gives that state's loads.
    pub(crate) fn evaluate(
        &mut self,
        step: usize,
        t: f64,
        s: &KinematicState,
    ) -> Result<StepLoads, UvlmError> {
        self.evaluate_with(step, t, s, None)
    }

    /// [`Stepper::evaluate`], optionally with the leading-edge-suction
    /// regime imposed instead of decided from the state (`Some(sign)`:
    /// separated, the suction rotated normal to the chord with the sign
    /// `sign` of cos α; `Some(0.0)`: attached). A coupled iteration holds it
    /// fixed within a step, so that the loads are continuous in the state.
    pub(crate) fn evaluate_with(
        &mut self,
        step: usize,
        t: f64,
        s: &KinematicState,
        les_regime: Option<f64>,
    ) -> Result<StepLoads, UvlmError> {
        let (arch, n, d, a, dt) = (self.arch, self.n, self.d, self.a, self.plan.dt);
        let g = Geometry::new(s, a);
        let (sa, ca, nx, nz, lex, lez) = (g.sa, g.ca, g.nx, g.nz, g.lex, g.lez);
        let vn0 = s.u * nx + s.w * nz;
        let vt0 = s.u * ca + s.w * sa;
        let wake = &self.wake;
        let wake_sum = wake.gamma.as_slice().iter().sum::<f64>() + wake.far;
        let wake_velocity = |px: f64, pz: f64| {
            at_point_with(
                arch,
                px,
                pz,
                wake.x.as_slice(),
                wake.z.as_slice(),
                wake.gamma.as_slice(),
                wake.core2.as_slice(),
            )
        };
        let (rhs, gam, qx) = (&mut self.rhs, &mut self.gam, &mut self.qx);
        let (xi_b, xi_c, ainv) = (&self.xi_b, &self.xi_c, &self.ainv);

        // Boundary condition at the collocation points.
        for j in 0..n {
            let (px, pz) = g.point(xi_c[j]);
            let (uw, ww) = wake_velocity(px, pz);
            rhs[j] = vn0 + s.alpha_dot * (a - xi_c[j]) - (uw * nx + ww * nz);
            qx[j] = uw * ca + ww * sa - vt0;
        }
        rhs[n] = -wake_sum;
        for (j, gj) in gam.iter_mut().enumerate() {
            let row = &ainv[j * (n + 1)..(j + 1) * (n + 1)];
            *gj = row.iter().zip(rhs.iter()).map(|(m, r)| m * r).sum();
        }
        // LESP criterion. A leading-edge vortex is shed a quarter panel off
        // the leading edge on the side the flow turns to (+n̂ for a positive
        // LESP: a counter-clockwise LE panel vortex induces +n̂ velocity at
        // the edge). Ahead of the edge on the chord line the advancing plate
        // would run into it within a step. Once its position is fixed the
        // problem is linear in its strength G, Γ = Γ⁰ − G·A⁻¹[b; 1] with b
        // its normal velocity per unit strength at the collocation points, so
        // the G that puts |LESP| at its critical value follows in closed form.
        let vref = self.vref;
        let lesp0 = self.lesp_scale.lesp(gam[0], vref);
        let mut g_lev = 0.0;
        let mut lesp_now = lesp0;
        let side = lesp0.signum() * 0.25 * d;
        let (levx, levz) = (lex + side * nx, lez + side * nz);
        if let Some(crit) = self.lesp_crit
            && lesp0.abs() > crit
        {
            let (lev_b, lev_t, lev_h) = (&mut self.lev_b, &mut self.lev_t, &mut self.lev_h);
            for j in 0..n {
                let (px, pz) = g.point(xi_c[j]);
                let (u1, w1) = at_point_with(arch, px, pz, &[levx], &[levz], &[1.0], &[0.0]);
                lev_b[j] = u1 * nx + w1 * nz;
                lev_t[j] = u1 * ca + w1 * sa;
            }
            lev_b[n] = 1.0;
            for (j, h) in lev_h.iter_mut().enumerate() {
                let row = &ainv[j * (n + 1)..(j + 1) * (n + 1)];
                *h = row.iter().zip(lev_b.iter()).map(|(m, r)| m * r).sum();
            }
            let target = self.lesp_scale.circulation(crit.copysign(lesp0), vref);
            g_lev = (gam[0] - target) / lev_h[0];
            for (gj, h) in gam.iter_mut().zip(lev_h.iter()) {
                *gj -= g_lev * h;
            }
            for (q, t) in qx.iter_mut().zip(lev_t.iter()) {
                *q += g_lev * t;
            }
            lesp_now = self.lesp_scale.lesp(gam[0], vref);
        }
        let shedding = g_lev != 0.0;

        // Unsteady Bernoulli: ΔC_p,j = 2[Q_x Γ_j/d − Σ_{i≤j} dΓ_i/dt], with
        // x̂ pointing to the LE, so the panel force along n̂ is −ΔC_p,j d.
        // The potential jump starts at the LE with the circulation of the
        // leading-edge vortices shed so far: their branch cut leaves the
        // plate there, as the TE wake's leaves at the TE. Its rate is the
        // strength shed this step (the LE's analogue of the TE vortex).
        let gam_prev = &self.gam_prev;
        let mut cum = g_lev / dt;
        let mut cf = 0.0;
        let mut cf_unsteady = 0.0;
        let mut cm = 0.0;
        let mut cm_unsteady = 0.0;
        for j in 0..n {
            cum += (gam[j] - gam_prev[j]) / dt;
            let f_unst = 2.0 * d * cum;
            let f = -2.0 * qx[j] * gam[j] + f_unst;
            cf += f;
            cf_unsteady += f_unst;
            cm += (a - xi_b[j]) * f;
            cm_unsteady += (a - xi_b[j]) * f_unst;
        }

        // Leading-edge suction from Kutta–Joukowski on the LE panel vortex.
        let c_les = {
            let (px, pz) = g.point(xi_b[0]);
            let (uw, ww) = wake_velocity(px, pz);
            let bound: f64 = self
                .les_coef
                .iter()
                .zip(&gam[1..])
                .map(|(c, g)| c * g)
                .sum();
            let q_y = bound + uw * nx + ww * nz - (vn0 + s.alpha_dot * (a - xi_b[0]));
            // Where a vortex is shed the flow separates: no suction.
            if shedding { 0.0 } else { 2.0 * q_y * gam[0] }
        };
        let cfg = self.cfg;
        let eta = cfg.les_factor;
        let regime = les_regime.unwrap_or_else(|| {
            let alpha_eff = ca.abs().min(1.0).acos();
            if alpha_eff > cfg.les_critical_angle {
                ca.signum()
            } else {
                0.0
            }
        });
        let (cf_net, c_chord) = if regime != 0.0 {
            (cf + eta * regime * c_les.abs(), 0.0)
        } else {
            (cf, eta * c_les)
        };
        let cx = -cf_net * sa + c_chord * ca;
        let cz = cf_net * ca + c_chord * sa;
        // sign(0) = 0: at a stroke reversal the drag direction is undefined,
        // and a sweep speed at round-off level must not flip it at random.
        let sgn = if s.u.abs() <= 1e-8 * vref {
            0.0
        } else {
            s.u.signum()
        };
        let c_d = -sgn * cx;

        // Linear impulse Σ Γ (Z, −X) of bound, TE and wake vortices.
        let (mut ix, mut iz) = (0.0, 0.0);
        for j in 0..n {
            let (px, pz) = g.point(xi_b[j]);
            ix += gam[j] * pz;
            iz -= gam[j] * px;
        }
        let (tex, tez) = g.point(self.xi_te);
        ix += gam[n] * tez;
        iz -= gam[n] * tex;
        ix += g_lev * levz;
        iz -= g_lev * levx;
        for ((g, x), z) in wake
            .gamma
            .as_slice()
            .iter()
            .zip(wake.x.as_slice())
            .zip(wake.z.as_slice())
        {
            ix += g * z;
            iz -= g * x;
        }

        if !(cf_net.is_finite() && c_les.is_finite() && cm.is_finite()) {
            return Err(UvlmError::Diverged { step, t });
        }
        let cm_aero = cm + (a - xi_b[0]) * (cf_net - cf);
        Ok(StepLoads {
            cz,
            cx,
            c_d,
            cf_net,
            cf_unsteady,
            c_les,
            cm,
            les_regime: regime,
            cm_unsteady,
            cm_aero,
            lesp: lesp_now,
            g_lev,
            levx,
            levz,
            ix,
            iz,
            wake_sum,
        })
    }

    /// Records step `step` with the loads of the last [`Stepper::evaluate`]
    /// (which must have been called with the same state `s`), sheds the
    /// trailing-edge (and any leading-edge) vortex and convects, ages and
    /// truncates the wake.
    pub(crate) fn commit(
        &mut self,
        step: usize,
        t: f64,
        s: &KinematicState,
        l: &StepLoads,
    ) -> Result<(), UvlmError> {
        let (arch, n, dt) = (self.arch, self.n, self.plan.dt);
        let cfg = self.cfg;
        let gam = &self.gam;
        let hist = &mut self.hist;
        hist.t.push(t);
        hist.sweep.push(s.u);
        hist.sweep_accel.push(s.du);
        hist.alpha.push(s.alpha);
        hist.c_l.push(l.cz);
        hist.c_d.push(l.c_d);
        hist.c_h.push(l.cx);
        hist.c_f.push(l.cf_net);
        hist.c_les.push(l.c_les);
        hist.c_m.push(l.cm);
        hist.c_f_unsteady.push(l.cf_unsteady);
        hist.gamma_bound.push(gam[..n].iter().sum());
        hist.gamma_te.push(gam[n]);
        hist.gamma_wake.push(l.wake_sum);
        hist.impulse_x.push(l.ix);
        hist.impulse_z.push(l.iz);
        hist.lesp.push(l.lesp);
        hist.gamma_lev.push(l.g_lev);
        self.gam_prev.copy_from_slice(&gam[..n]);

        // Shed the trailing-edge vortex and convect the wake. A leading-edge
        // vortex that continues the previous step's feeding sheet joins the
        // vortex that sheet is gathering into.
        let g_lev = l.g_lev;
        let (levx, levz) = (l.levx, l.levz);
        if g_lev != 0.0 {
            let growth_lev = self.growth(g_lev);
            let wake = &mut self.wake;
            match self.feeding {
                Some(ref mut f)
                    if f.last_step + 1 == step
                        && f.members < cfg.lev_merge
                        && wake.gamma.as_slice()[f.index] * g_lev > 0.0 =>
                {
                    let i = f.index;
                    let g_old = wake.gamma.as_slice()[i];
                    let g_sum = g_old + g_lev;
                    let (wa, wb) = (g_old / g_sum, g_lev / g_sum);
                    let xs = wake.x.as_mut_slice();
                    xs[i] = wa * xs[i] + wb * levx;
                    let zs = wake.z.as_mut_slice();
                    zs[i] = wa * zs[i] + wb * levz;
                    wake.gamma.as_mut_slice()[i] = g_sum;
                    wake.growth.as_mut_slice()[i] =
                        self.growth_base * (self.inv_re + cfg.squire * g_sum.abs());
                    f.members += 1;
                    f.last_step = step;
                }
                _ => {
                    self.feeding = Some(Feeding {
                        index: wake.gamma.as_slice().len(),
                        members: 1,
                        last_step: step,
                    });
                    wake.push(levx, levz, g_lev, growth_lev, step, true);
                }
            }
        }
        let geo = Geometry::new(s, self.a);
        let (tex, tez) = geo.point(self.xi_te);
        let g_te = self.gam[n];
        let growth_te = self.growth(g_te);
        self.wake.push(tex, tez, g_te, growth_te, step, false);
        if cfg.wake_model == WakeModel::Free {
            let wake = &mut self.wake;
            let x = wake.x.as_mut_slice();
            let z = wake.z.as_mut_slice();
            let ux = wake.ux.as_mut_slice();
            let uz = wake.uz.as_mut_slice();
            let gamma = wake.gamma.as_slice();
            let core2 = wake.core2.as_slice();
            #[cfg(feature = "rayon")]
            let serial = match (&mut self.scratch, cfg.parallel_min_wake) {
                (Some(buf), Some(min)) if x.len() >= min => {
                    crate::kernel::self_induction_parallel(arch, x, z, gamma, core2, ux, uz, buf);
                    false
                }
                _ => true,
            };
            #[cfg(not(feature = "rayon"))]
            let serial = true;
            if serial {
                self_induction_with(arch, x, z, gamma, core2, ux, uz);
            }
            for j in 0..n {
                let (px, pz) = geo.point(self.xi_b[j]);
                on_wake_with(arch, px, pz, self.gam[j], x, z, core2, ux, uz);
            }
            for k in 0..x.len() {
                x[k] += ux[k] * dt;
                z[k] += uz[k] * dt;
            }
            if !(x.iter().chain(z.iter()).all(|v| v.is_finite())) {
                return Err(UvlmError::Diverged { step, t });
            }
        }
        let wake = &mut self.wake;
        for (c2, g) in wake
            .core2
            .as_mut_slice()
            .iter_mut()
            .zip(wake.growth.as_slice())
        {
            *c2 += g * dt;
        }
        // Keep the vortices of the last `wake_cap` steps (without shedding:
        // the last `wake_cap` vortices, as before).
        let wake_cap = self.plan.wake_cap;
        if step + 1 > wake_cap {
            let excess = wake.shed_before(step + 1 - wake_cap);
            if excess > 0 {
                wake.merge_oldest(excess);
                self.feeding = self.feeding.and_then(|f| {
                    f.index
                        .checked_sub(excess)
                        .map(|index| Feeding { index, ..f })
                });
            }
        }
        if let Some(age) = self.thin_age
            && let Some(b) = step.checked_sub(age)
        {
            let (base, inv_re, squire) = (self.growth_base, self.inv_re, cfg.squire);
            let growth = |g: f64| base * (inv_re + squire * g.abs());
            for i in wake
                .thin_step(b, self.feeding.map(|f| f.index), growth)
                .into_iter()
                .flatten()
            {
                if let Some(f) = self.feeding.as_mut()
                    && f.index > i
                {
                    f.index -= 1;
                }
            }
        }
        if let Some(every) = cfg.snapshot_every
            && step.is_multiple_of(every)
        {
            self.snapshots.push(wake.snapshot(step, t));
        }
        Ok(())
    }

    /// The solution after the last committed step.
    pub(crate) fn finish(self) -> Solution {
        let plan = &self.plan;
        let steps = self.hist.len();
        let last_t = steps as f64 * plan.dt;
        Solution {
            config: self.cfg.clone(),
            dt: plan.dt,
            period: plan.period,
            steps_per_cycle: plan.steps_per_cycle,
            final_wake: self.wake.snapshot(steps.saturating_sub(1), last_t),
            history: self.hist,
            snapshots: self.snapshots,
        }
    }
}

/// Runs the extended 2D UVLM for the given kinematics and configuration.
///
/// The solve is self-contained (no global state), so it can be called from
/// many threads at once; its result depends only on its inputs and the
/// instruction set the CPU dispatches to. All storage is allocated before
/// the time loop (only opt-in wake snapshots allocate inside it).
///
/// # Errors
/// Invalid configuration or kinematics (see [`UvlmError`]), or a solution
/// that becomes non-finite.
pub fn solve<K: Kinematics + ?Sized>(kin: &K, cfg: &SolverConfig) -> Result<Solution, UvlmError> {
    let mut stepper = Stepper::new(kin, cfg)?;
    let dt = stepper.dt();
    for step in 0..stepper.plan.steps {
        let t = (step + 1) as f64 * dt;
        let s = kin.state(t);
        if !s.is_finite() {
            return Err(UvlmError::NonFiniteKinematics { t });
        }
        let loads = stepper.evaluate(step, t, &s)?;
        stepper.commit(step, t, &s, &loads)?;
    }
    Ok(stepper.finish())
}

#[cfg(test)]
mod tests {
    use super::Wake;

    /// Σ Γ, Σ Γ r and Σ Γ (|r|² + r_c²): circulation, linear impulse and the
    /// second moment of vorticity of Vatistas n = 2 cores.
    fn moments(w: &Wake) -> (f64, f64, f64, f64) {
        let (x, z, g, c2) = (
            w.x.as_slice(),
            w.z.as_slice(),
            w.gamma.as_slice(),
            w.core2.as_slice(),
        );
        let mut m = (0.0, 0.0, 0.0, 0.0);
        for k in 0..x.len() {
            m.0 += g[k];
            m.1 += g[k] * x[k];
            m.2 += g[k] * z[k];
            m.3 += g[k] * (x[k] * x[k] + z[k] * z[k] + c2[k]);
        }
        m
    }

    #[test]
    fn a_merge_keeps_circulation_impulse_and_second_moment() {
        let mut w = Wake::with_capacity(8, 0.0);
        w.push(0.3, -0.2, 0.7, 0.0, 4, false);
        w.push(1.1, 0.4, -0.2, 0.0, 5, true);
        w.push(1.4, 0.9, 0.25, 0.0, 5, false);
        w.push(2.0, 0.1, 0.05, 0.0, 6, false);
        for (k, c) in w.core2.as_mut_slice().iter_mut().enumerate() {
            *c = 0.01 * (k + 1) as f64;
        }
        let before = moments(&w);
        w.merge_into(2, 0, 0.0);
        let after = moments(&w);
        assert_eq!(w.x.as_slice().len(), 3);
        assert_eq!(w.born, [4, 5, 6]);
        assert_eq!(w.from_le, [false, true, false]);
        for (b, a) in [
            (before.0, after.0),
            (before.1, after.1),
            (before.2, after.2),
            (before.3, after.3),
        ] {
            assert!((a - b).abs() < 1e-14, "{b} vs {a}");
        }
        // The untouched vortices keep their order and values.
        assert_eq!(w.gamma.as_slice()[1..], [-0.2, 0.05]);
    }

    #[test]
    fn thinning_pairs_an_odd_step_with_its_own_edge_and_sign_only() {
        let mut w = Wake::with_capacity(8, 0.0);
        w.push(0.0, 0.0, 0.1, 0.0, 2, true); // LE, step 2
        w.push(0.1, 0.0, 0.3, 0.0, 2, false); // TE, step 2
        w.push(0.2, 0.0, -0.1, 0.0, 3, true); // LE, step 3: other sign
        w.push(0.3, 0.0, 0.2, 0.0, 3, false); // TE, step 3: merges
        assert_eq!(w.thin_step(2, None, |_| 0.0), [None, None]);
        assert_eq!(w.thin_step(3, None, |_| 0.0), [Some(3), None]);
        assert_eq!(w.gamma.as_slice(), [0.1, 0.5, -0.1]);
        assert_eq!(w.from_le, [true, false, true]);
        // A feeding sheet's vortex is left alone.
        let mut w = Wake::with_capacity(4, 0.0);
        w.push(0.0, 0.0, 0.1, 0.0, 2, true);
        w.push(0.2, 0.0, 0.1, 0.0, 3, true);
        assert_eq!(w.thin_step(3, Some(1), |_| 0.0), [None, None]);
        assert_eq!(w.thin_step(3, None, |_| 0.0), [Some(1), None]);
    }
}
