//! Vortex-interaction kernels: SIMD with runtime CPU-feature dispatch (pulp).
//!
//! Every kernel evaluates the Vatistas n = 2 velocity
//! `u = Γ/(2π) k̂ × Δr / √(|Δr|⁴ + r_c⁴)`. The code is written once against
//! [`pulp::Simd`] and dispatched at run time to AVX-512, AVX2+FMA or scalar
//! code, so a default build is fast on any x86-64 and correct everywhere.
//! Results are identical for a given instruction set whatever the thread
//! count (there is no threading inside a kernel).
//!
//! The instruction set can be forced for benchmarking and reproducibility,
//! e.g. to time the AVX2 path on an AVX-512 machine or to compare results
//! across machines: set the environment variable `UVLM2D_SIMD` to `v4`
//! (AVX-512), `v3` (AVX2 + FMA), `scalar` or `auto` (the default) before the
//! first solve, or call [`set_simd`] in code. See [`SimdLevel`].

use std::f64::consts::TAU;
use std::sync::atomic::{AtomicU8, Ordering};

use pulp::{Arch, Simd, WithSimd};

/// An instruction set the kernels can run on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SimdLevel {
    /// AVX-512 (pulp's x86-64-v4), with the refined `vrsqrt14pd` 1/√q.
    V4,
    /// AVX2 + FMA (pulp's x86-64-v3), with a correctly rounded 1/√q.
    V3,
    /// Portable scalar code, with a correctly rounded 1/√q.
    Scalar,
}

impl SimdLevel {
    /// Parses a `UVLM2D_SIMD` value: `v4`, `v3` or `scalar` (any case);
    /// `auto` (or an empty string) gives `Ok(None)`, the best available.
    ///
    /// # Errors
    /// Any other value, returned as it was given.
    pub fn parse(value: &str) -> Result<Option<Self>, String> {
        match value.trim().to_ascii_lowercase().as_str() {
            "" | "auto" => Ok(None),
            "v4" => Ok(Some(Self::V4)),
            "v3" => Ok(Some(Self::V3)),
            "scalar" => Ok(Some(Self::Scalar)),
            _ => Err(value.to_string()),
        }
    }
}

/// The requested instruction set: not yet read from the environment, auto,
/// or a [`SimdLevel`].
static REQUEST: AtomicU8 = AtomicU8::new(UNREAD);
const UNREAD: u8 = 0;
const AUTO: u8 = 1;
const V4: u8 = 2;
const V3: u8 = 3;
const SCALAR: u8 = 4;

fn encode(level: Option<SimdLevel>) -> u8 {
    match level {
        None => AUTO,
        Some(SimdLevel::V4) => V4,
        Some(SimdLevel::V3) => V3,
        Some(SimdLevel::Scalar) => SCALAR,
    }
}

/// Forces the instruction set of every kernel call and every solve started
/// afterwards (a solve keeps the one it started with), process-wide;
/// `None` restores the automatic choice. Overrides `UVLM2D_SIMD`. A level
/// the CPU lacks gives the best one it has below it (V4 → V3 → scalar).
///
/// A benchmarking and reproducibility knob: the levels agree to round-off
/// (the AVX-512 1/√q is accurate to 6e-13 relative, the others are
/// correctly rounded), not bit for bit.
pub fn set_simd(level: Option<SimdLevel>) {
    REQUEST.store(encode(level), Ordering::Relaxed);
}

/// The request, read from `UVLM2D_SIMD` on first use. An unknown value is
/// reported once on stderr and treated as `auto`.
fn request() -> u8 {
    let r = REQUEST.load(Ordering::Relaxed);
    if r != UNREAD {
        return r;
    }
    let from_env = match std::env::var("UVLM2D_SIMD") {
        Ok(v) => SimdLevel::parse(&v).map_or_else(
            |bad| {
                eprintln!("uvlm2d: ignoring UVLM2D_SIMD={bad:?} (expected v4, v3, scalar or auto)");
                AUTO
            },
            encode,
        ),
        Err(_) => AUTO,
    };
    // A concurrent `set_simd` wins over the environment.
    match REQUEST.compare_exchange(UNREAD, from_env, Ordering::Relaxed, Ordering::Relaxed) {
        Ok(_) => from_env,
        Err(current) => current,
    }
}

/// The instruction set the kernels dispatch to now: the best this CPU has,
/// unless forced lower by [`set_simd`] or `UVLM2D_SIMD`.
pub(crate) fn arch() -> Arch {
    let best = Arch::new();
    match request() {
        SCALAR => Arch::Scalar,
        #[cfg(target_arch = "x86_64")]
        V3 => match best {
            Arch::V4(_) => pulp::x86::V3::try_new().map_or(best, Arch::V3),
            _ => best,
        },
        _ => best,
    }
}

/// The instruction set the kernels run on now (see [`set_simd`]).
#[must_use]
pub fn simd_level() -> SimdLevel {
    match arch() {
        #[cfg(target_arch = "x86_64")]
        Arch::V4(_) => SimdLevel::V4,
        #[cfg(target_arch = "x86_64")]
        Arch::V3(_) => SimdLevel::V3,
        _ => SimdLevel::Scalar,
    }
}

/// Adds to `(ux, uz)` the velocity every wake vortex induces on every other,
/// visiting each pair once and applying equal and opposite contributions.
///
/// `core2[i]` is the squared core radius r_c² of vortex i; a pair uses the
/// mean r_c² of its two vortices, which keeps the interaction antisymmetric
/// (so the wake's self-induction conserves linear impulse exactly).
/// Outputs are overwritten. All slices must have the same length.
///
/// Per 8 pairs (one AVX-512 vector) 19 vector instructions: 2 subtractions,
/// 5 multiplications, 11 FMAs and one reciprocal-square-root estimate; rows
/// are processed four at a time so each column vector is loaded and stored
/// once per four rows.
///
/// # Panics
/// If the slices do not all have the same length.
pub fn wake_self_induction(
    x: &[f64],
    z: &[f64],
    gamma: &[f64],
    core2: &[f64],
    ux: &mut [f64],
    uz: &mut [f64],
) {
    self_induction_with(arch(), x, z, gamma, core2, ux, uz);
}

pub(crate) fn self_induction_with(
    arch: Arch,
    x: &[f64],
    z: &[f64],
    gamma: &[f64],
    core2: &[f64],
    ux: &mut [f64],
    uz: &mut [f64],
) {
    let n = x.len();
    assert!(
        z.len() == n && gamma.len() == n && core2.len() == n && ux.len() == n && uz.len() == n,
        "wake arrays must have equal lengths"
    );
    ux.fill(0.0);
    uz.fill(0.0);
    dispatch(
        arch,
        SelfInduction {
            rows: 0..n,
            x,
            z,
            gamma,
            core2,
            ux,
            uz,
        },
    );
    let s = 1.0 / TAU;
    for v in ux.iter_mut().chain(uz.iter_mut()) {
        *v *= s;
    }
}

/// Number of row blocks of the parallel pair loop. Fixed, so the summation
/// order (and hence the result) does not depend on the number of threads.
#[cfg(feature = "rayon")]
const BLOCKS: usize = 8;

/// Per-block velocity buffers of the parallel pair loop, allocated once per
/// solve with the same 64-byte alignment phase as the wake arrays.
#[cfg(feature = "rayon")]
pub(crate) struct PairScratch {
    bufs: Vec<(Vec<f64>, usize)>,
}

#[cfg(feature = "rayon")]
impl PairScratch {
    pub(crate) fn new(cap: usize) -> Self {
        let bufs = (0..2 * BLOCKS)
            .map(|_| {
                let v = vec![0.0; cap + 8];
                let off = v.as_ptr().align_offset(64).min(8);
                (v, off)
            })
            .collect();
        Self { bufs }
    }
}

/// [`wake_self_induction`] split over rayon threads: the triangle of pairs is
/// cut into [`BLOCKS`] row blocks of equal pair count, each accumulating into
/// its own buffers, which are then summed in block order. Deterministic for
/// any thread count (but not bit-identical to the serial kernel, whose
/// summation order differs).
#[cfg(feature = "rayon")]
#[allow(clippy::too_many_arguments)]
pub(crate) fn self_induction_parallel(
    arch: Arch,
    x: &[f64],
    z: &[f64],
    gamma: &[f64],
    core2: &[f64],
    ux: &mut [f64],
    uz: &mut [f64],
    scratch: &mut PairScratch,
) {
    use rayon::prelude::*;
    let n = x.len();
    let total = n * n.saturating_sub(1) / 2;
    // Row boundaries with (about) equal numbers of pairs per block.
    let mut bounds = [0usize; BLOCKS + 1];
    let mut r = 0usize;
    let mut done = 0usize;
    for (b, bound) in bounds.iter_mut().enumerate().skip(1) {
        let target = total * b / BLOCKS;
        while r < n && done < target {
            done += n - 1 - r;
            r += 1;
        }
        *bound = if b == BLOCKS { n } else { r };
    }
    let (bx, bz) = scratch.bufs.split_at_mut(BLOCKS);
    bx.par_iter_mut()
        .zip(bz.par_iter_mut())
        .enumerate()
        .for_each(|(b, ((vx, ox), (vz, oz)))| {
            let ux_b = &mut vx[*ox..*ox + n];
            let uz_b = &mut vz[*oz..*oz + n];
            ux_b.fill(0.0);
            uz_b.fill(0.0);
            dispatch(
                arch,
                SelfInduction {
                    rows: bounds[b]..bounds[b + 1],
                    x,
                    z,
                    gamma,
                    core2,
                    ux: ux_b,
                    uz: uz_b,
                },
            );
        });
    let s = 1.0 / TAU;
    for k in 0..n {
        let (mut sx, mut sz) = (0.0, 0.0);
        for b in 0..BLOCKS {
            let (vx, ox) = &scratch.bufs[b];
            let (vz, oz) = &scratch.bufs[BLOCKS + b];
            sx += vx[ox + k];
            sz += vz[oz + k];
        }
        ux[k] = sx * s;
        uz[k] = sz * s;
    }
}

/// 1/√q on a SIMD vector. A trait with an always-inlined method rather than a
/// closure: the body must be inlined into the target-feature function that
/// runs the kernel, or its intrinsics become out-of-line calls (a closure is
/// inlined at the compiler's discretion, and was not in the solver).
trait InvSqrt<S: Simd>: Copy {
    fn inv_sqrt(self, q: S::f64s) -> S::f64s;
}

/// Correctly rounded `1/sqrt(q)`, for every instruction set.
#[derive(Clone, Copy)]
struct DivSqrt<S>(S);

impl<S: Simd> InvSqrt<S> for DivSqrt<S> {
    #[inline(always)]
    fn inv_sqrt(self, q: S::f64s) -> S::f64s {
        let simd = self.0;
        simd.div_f64s(simd.splat_f64s(1.0), simd.sqrt_f64s(q))
    }
}

/// AVX-512: the 14-bit hardware estimate refined to second order.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Rsqrt14(pulp::x86::V4);

#[cfg(target_arch = "x86_64")]
impl InvSqrt<pulp::x86::V4> for Rsqrt14 {
    #[inline(always)]
    fn inv_sqrt(self, q: pulp::f64x8) -> pulp::f64x8 {
        use pulp::bytemuck::cast;
        let v4 = self.0;
        // y = y0 (1 − e)^{-1/2} with e = 1 − q y0², expanded to second order
        // in e: |e| ≤ 2⁻¹³ for the 14-bit estimate, so the remainder
        // (5/16)e³ is below 6e-13 relative. This truncation uses every
        // intermediate once after its last copy, which saves a register move
        // and an FMA per vector against the fourth-order form (≈ 1 ulp).
        let y0: pulp::f64x8 = cast(v4.avx512f._mm512_rsqrt14_pd(cast(q)));
        let e = v4.mul_add_e_f64s(v4.neg_f64s(q), v4.mul_f64s(y0, y0), v4.splat_f64s(1.0));
        let y0e = v4.mul_f64s(y0, e);
        let p = v4.mul_add_e_f64s(e, v4.splat_f64s(0.375), v4.splat_f64s(0.5));
        v4.mul_add_e_f64s(y0e, p, y0)
    }
}

/// A kernel written once for every instruction set; `rsqrt` computes 1/√q.
trait Kernel {
    type Output;
    fn run<S: Simd>(self, simd: S, rsqrt: impl InvSqrt<S>) -> Self::Output;
}

/// Runs a kernel on the best instruction set of this CPU. On AVX-512 the
/// reciprocal square root is the hardware 14-bit estimate refined by a
/// second-order correction (relative error below 6e-13, far below the
/// model's discretization error), which avoids the slow divider; elsewhere
/// it is `1/sqrt(q)` (correctly rounded).
fn dispatch<K: Kernel>(arch: Arch, kernel: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if let Arch::V4(v4) = arch {
        return v4.vectorize(V4Call { v4, kernel });
    }
    arch.dispatch(Generic(kernel))
}

struct Generic<K>(K);

impl<K: Kernel> WithSimd for Generic<K> {
    type Output = K::Output;

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> K::Output {
        self.0.run(simd, DivSqrt(simd))
    }
}

#[cfg(target_arch = "x86_64")]
struct V4Call<K> {
    v4: pulp::x86::V4,
    kernel: K,
}

#[cfg(target_arch = "x86_64")]
impl<K: Kernel> pulp::NullaryFnOnce for V4Call<K> {
    type Output = K::Output;

    #[inline(always)]
    fn call(self) -> K::Output {
        self.kernel.run(self.v4, Rsqrt14(self.v4))
    }
}

struct SelfInduction<'a> {
    rows: std::ops::Range<usize>,
    x: &'a [f64],
    z: &'a [f64],
    gamma: &'a [f64],
    core2: &'a [f64],
    ux: &'a mut [f64],
    uz: &'a mut [f64],
}

impl Kernel for SelfInduction<'_> {
    type Output = ();

    #[inline(always)]
    fn run<S: Simd>(self, simd: S, rsqrt: impl InvSqrt<S>) {
        let Self {
            rows,
            x,
            z,
            gamma,
            core2,
            ux,
            uz,
        } = self;
        let lanes = core::mem::size_of::<S::f64s>() / core::mem::size_of::<f64>();
        // When every array has the same alignment phase, the shared column
        // loop of a row block starts on a vector boundary so that no load or
        // store splits a cache line (the solver's wake storage guarantees
        // this); the partial vectors at both ends are masked.
        let phase = |p: *const f64| (p as usize / core::mem::size_of::<f64>()) % lanes;
        let p0 = phase(x.as_ptr());
        let aligned = [
            z.as_ptr(),
            gamma.as_ptr(),
            core2.as_ptr(),
            ux.as_ptr(),
            uz.as_ptr(),
        ]
        .iter()
        .all(|&p| phase(p) == p0);
        let mut arrays = Arrays {
            x,
            z,
            gamma,
            core2,
            ux,
            uz,
        };
        let mut i = rows.start;
        while i + ROW_BLOCK <= rows.end {
            row_block::<S, ROW_BLOCK>(simd, rsqrt, &mut arrays, i, aligned, p0, lanes);
            i += ROW_BLOCK;
        }
        while i < rows.end {
            row_block::<S, 1>(simd, rsqrt, &mut arrays, i, aligned, p0, lanes);
            i += 1;
        }
    }
}

/// Rows of the pair triangle processed together: each column vector is
/// loaded and its velocities stored once per block instead of once per row,
/// which keeps the kernel compute-bound for wakes larger than the L1 cache.
const ROW_BLOCK: usize = 4;

struct Arrays<'a> {
    x: &'a [f64],
    z: &'a [f64],
    gamma: &'a [f64],
    core2: &'a [f64],
    ux: &'a mut [f64],
    uz: &'a mut [f64],
}

impl Arrays<'_> {
    /// One pair `i < k` in scalar arithmetic (the small triangle inside a
    /// row block).
    #[inline(always)]
    fn pair(&mut self, i: usize, k: usize) {
        let dx = self.x[k] - self.x[i];
        let dz = self.z[k] - self.z[i];
        let r2 = dx * dx + dz * dz;
        let s = 0.5 * (self.core2[i] + self.core2[k]);
        let inv = 1.0 / (r2 * r2 + s * s).sqrt();
        let tx = dz * inv;
        let tz = dx * inv;
        // Velocity at k from i: Γ_i (−dz, dx)/√q; at i from k: Γ_k (dz, −dx)/√q.
        self.ux[k] -= self.gamma[i] * tx;
        self.uz[k] += self.gamma[i] * tz;
        self.ux[i] += self.gamma[k] * tx;
        self.uz[i] -= self.gamma[k] * tz;
    }
}

/// Rows `i0..i0 + R` against every column `k ≥ i0 + R`, plus the pairs
/// inside the block.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn row_block<S: Simd, const R: usize>(
    simd: S,
    rsqrt: impl InvSqrt<S>,
    a: &mut Arrays<'_>,
    i0: usize,
    aligned: bool,
    p0: usize,
    lanes: usize,
) {
    let n = a.x.len();
    for r in 0..R {
        for q in r + 1..R {
            a.pair(i0 + r, i0 + q);
        }
    }
    let ks = i0 + R;
    if ks >= n {
        return;
    }
    let mut rows = BlockRows::<S, R>::new(simd, a, i0);
    let head = if aligned {
        ((lanes - (p0 + ks) % lanes) % lanes).min(n - ks)
    } else {
        0
    };
    if head > 0 {
        rows.partial(simd, rsqrt, ks, head, a);
    }
    let body = ks + head;
    let nv = {
        let (xh, _) = S::as_simd_f64s(&a.x[body..]);
        let (zh, _) = S::as_simd_f64s(&a.z[body..]);
        let (gh, _) = S::as_simd_f64s(&a.gamma[body..]);
        let (ch, _) = S::as_simd_f64s(&a.core2[body..]);
        let (uxh, _) = S::as_mut_simd_f64s(&mut a.ux[body..]);
        let (uzh, _) = S::as_mut_simd_f64s(&mut a.uz[body..]);
        for k in 0..xh.len() {
            let (mut u, mut w) = (uxh[k], uzh[k]);
            rows.column(
                simd,
                rsqrt,
                [xh[k], zh[k], gh[k], ch[k]],
                &mut u,
                &mut w,
                None,
            );
            uxh[k] = u;
            uzh[k] = w;
        }
        xh.len()
    };
    let tail = body + nv * lanes;
    if tail < n {
        rows.partial(simd, rsqrt, tail, n - tail, a);
    }
    for r in 0..R {
        a.ux[i0 + r] += simd.reduce_sum_f64s(rows.acc_x[r]);
        a.uz[i0 + r] -= simd.reduce_sum_f64s(rows.acc_z[r]);
    }
}

/// The R row vortices of a block, broadcast, and their velocity sums.
struct BlockRows<S: Simd, const R: usize> {
    xi: [S::f64s; R],
    zi: [S::f64s; R],
    gi: [S::f64s; R],
    hci: [S::f64s; R],
    acc_x: [S::f64s; R],
    acc_z: [S::f64s; R],
}

impl<S: Simd, const R: usize> BlockRows<S, R> {
    #[inline(always)]
    fn new(simd: S, a: &Arrays<'_>, i0: usize) -> Self {
        Self {
            xi: core::array::from_fn(|r| simd.splat_f64s(a.x[i0 + r])),
            zi: core::array::from_fn(|r| simd.splat_f64s(a.z[i0 + r])),
            gi: core::array::from_fn(|r| simd.splat_f64s(a.gamma[i0 + r])),
            hci: core::array::from_fn(|r| simd.splat_f64s(0.5 * a.core2[i0 + r])),
            acc_x: [simd.splat_f64s(0.0); R],
            acc_z: [simd.splat_f64s(0.0); R],
        }
    }

    /// One column vector `[x, z, Γ, r_c²]` against the R rows; `mask`
    /// zeroes lanes outside the column range (a partial vector is
    /// zero-filled, and a zero-filled lane may sit on top of a row vortex
    /// with no core, giving 1/√0).
    #[inline(always)]
    fn column(
        &mut self,
        simd: S,
        rsqrt: impl InvSqrt<S>,
        [xk, zk, gk, ck]: [S::f64s; 4],
        uxk: &mut S::f64s,
        uzk: &mut S::f64s,
        mask: Option<S::m64s>,
    ) {
        let hck = simd.mul_f64s(ck, simd.splat_f64s(0.5));
        for r in 0..R {
            let dx = simd.sub_f64s(xk, self.xi[r]);
            let dz = simd.sub_f64s(zk, self.zi[r]);
            let q = core_distance4(simd, dx, dz, simd.add_f64s(hck, self.hci[r]));
            let mut inv = rsqrt.inv_sqrt(q);
            if let Some(m) = mask {
                inv = simd.select_f64s(m, inv, simd.splat_f64s(0.0));
            }
            let tx = simd.mul_f64s(dz, inv);
            let tz = simd.mul_f64s(dx, inv);
            // Velocity at k from i: Γ_i (−dz, dx)/√q; at i from k: Γ_k (dz, −dx)/√q.
            *uxk = simd.negate_mul_add_e_f64s(self.gi[r], tx, *uxk);
            *uzk = simd.mul_add_e_f64s(self.gi[r], tz, *uzk);
            self.acc_x[r] = simd.mul_add_e_f64s(gk, tx, self.acc_x[r]);
            // Accumulates +Γ_k dx/√q; the block subtracts it.
            self.acc_z[r] = simd.mul_add_e_f64s(gk, tz, self.acc_z[r]);
        }
    }

    /// A partial column vector `lo..lo + len` (`len` < lanes), masked.
    #[inline(always)]
    fn partial(
        &mut self,
        simd: S,
        rsqrt: impl InvSqrt<S>,
        lo: usize,
        len: usize,
        a: &mut Arrays<'_>,
    ) {
        let hi = lo + len;
        let mut uxk = simd.partial_load_f64s(&a.ux[lo..hi]);
        let mut uzk = simd.partial_load_f64s(&a.uz[lo..hi]);
        self.column(
            simd,
            rsqrt,
            [
                simd.partial_load_f64s(&a.x[lo..hi]),
                simd.partial_load_f64s(&a.z[lo..hi]),
                simd.partial_load_f64s(&a.gamma[lo..hi]),
                simd.partial_load_f64s(&a.core2[lo..hi]),
            ],
            &mut uxk,
            &mut uzk,
            Some(simd.mask_between_m64s(0, len as u64).mask()),
        );
        simd.partial_store_f64s(&mut a.ux[lo..hi], uxk);
        simd.partial_store_f64s(&mut a.uz[lo..hi], uzk);
    }
}

/// q = |Δr|⁴ + (r_c²)², the square of the Vatistas n = 2 denominator, for
/// Δr = (dx, dz) and the squared core radius `core2`.
#[inline(always)]
fn core_distance4<S: Simd>(simd: S, dx: S::f64s, dz: S::f64s, core2: S::f64s) -> S::f64s {
    let r2 = simd.mul_add_e_f64s(dx, dx, simd.mul_f64s(dz, dz));
    simd.mul_add_e_f64s(r2, r2, simd.mul_f64s(core2, core2))
}

/// Velocity induced at the point `(px, pz)` (which has no core) by all wake
/// vortices, each with its own core `core2[k]` = r_c².
#[must_use]
pub fn wake_at_point(
    px: f64,
    pz: f64,
    x: &[f64],
    z: &[f64],
    gamma: &[f64],
    core2: &[f64],
) -> (f64, f64) {
    at_point_with(arch(), px, pz, x, z, gamma, core2)
}

pub(crate) fn at_point_with(
    arch: Arch,
    px: f64,
    pz: f64,
    x: &[f64],
    z: &[f64],
    gamma: &[f64],
    core2: &[f64],
) -> (f64, f64) {
    let (u, w) = dispatch(
        arch,
        AtPoint {
            px,
            pz,
            x,
            z,
            gamma,
            core2,
        },
    );
    (u / TAU, w / TAU)
}

struct AtPoint<'a> {
    px: f64,
    pz: f64,
    x: &'a [f64],
    z: &'a [f64],
    gamma: &'a [f64],
    core2: &'a [f64],
}

impl Kernel for AtPoint<'_> {
    type Output = (f64, f64);

    #[inline(always)]
    fn run<S: Simd>(self, simd: S, rsqrt: impl InvSqrt<S>) -> (f64, f64) {
        let Self {
            px,
            pz,
            x,
            z,
            gamma,
            core2,
        } = self;
        let (xh, xt) = S::as_simd_f64s(x);
        let (zh, zt) = S::as_simd_f64s(z);
        let (gh, gt) = S::as_simd_f64s(gamma);
        let (ch, ct) = S::as_simd_f64s(core2);
        let vpx = simd.splat_f64s(px);
        let vpz = simd.splat_f64s(pz);
        let mut ax = simd.splat_f64s(0.0);
        let mut az = simd.splat_f64s(0.0);
        for k in 0..xh.len() {
            // Δr = P − r_k; u = Γ (−Δz, Δx)/√(|Δr|⁴ + r_c⁴).
            let dx = simd.sub_f64s(vpx, xh[k]);
            let dz = simd.sub_f64s(vpz, zh[k]);
            let q = core_distance4(simd, dx, dz, ch[k]);
            let ginv = simd.mul_f64s(gh[k], rsqrt.inv_sqrt(q));
            ax = simd.mul_add_e_f64s(simd.neg_f64s(dz), ginv, ax);
            az = simd.mul_add_e_f64s(dx, ginv, az);
        }
        if !xt.is_empty() {
            // Zero-filled lanes have Γ = 0 but may sit on the point with no
            // core (1/√0), so they are masked out.
            let m = simd.mask_between_m64s(0, xt.len() as u64).mask();
            let dx = simd.sub_f64s(vpx, simd.partial_load_f64s(xt));
            let dz = simd.sub_f64s(vpz, simd.partial_load_f64s(zt));
            let c = simd.partial_load_f64s(ct);
            let q = core_distance4(simd, dx, dz, c);
            let inv = simd.select_f64s(m, rsqrt.inv_sqrt(q), simd.splat_f64s(0.0));
            let ginv = simd.mul_f64s(simd.partial_load_f64s(gt), inv);
            ax = simd.mul_add_e_f64s(simd.neg_f64s(dz), ginv, ax);
            az = simd.mul_add_e_f64s(dx, ginv, az);
        }
        let sx = simd.reduce_sum_f64s(ax);
        let sz = simd.reduce_sum_f64s(az);
        (sx, sz)
    }
}

/// Adds to `(ux, uz)` the velocity that a point vortex of circulation
/// `gamma` at `(px, pz)` induces on each wake vortex, smoothed by the
/// receiving vortex's own core `core2[k]` (so a bound–wake pair interacts
/// with one core in both directions).
#[allow(clippy::too_many_arguments)]
pub fn point_vortex_on_wake(
    px: f64,
    pz: f64,
    gamma: f64,
    x: &[f64],
    z: &[f64],
    core2: &[f64],
    ux: &mut [f64],
    uz: &mut [f64],
) {
    on_wake_with(arch(), px, pz, gamma, x, z, core2, ux, uz);
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn on_wake_with(
    arch: Arch,
    px: f64,
    pz: f64,
    gamma: f64,
    x: &[f64],
    z: &[f64],
    core2: &[f64],
    ux: &mut [f64],
    uz: &mut [f64],
) {
    dispatch(
        arch,
        OnWake {
            px,
            pz,
            gamma: gamma / TAU,
            x,
            z,
            core2,
            ux,
            uz,
        },
    );
}

struct OnWake<'a> {
    px: f64,
    pz: f64,
    gamma: f64,
    x: &'a [f64],
    z: &'a [f64],
    core2: &'a [f64],
    ux: &'a mut [f64],
    uz: &'a mut [f64],
}

impl Kernel for OnWake<'_> {
    type Output = ();

    #[inline(always)]
    fn run<S: Simd>(self, simd: S, rsqrt: impl InvSqrt<S>) {
        let Self {
            px,
            pz,
            gamma,
            x,
            z,
            core2,
            ux,
            uz,
        } = self;
        let (xh, xt) = S::as_simd_f64s(x);
        let (zh, zt) = S::as_simd_f64s(z);
        let (ch, ct) = S::as_simd_f64s(core2);
        let (uxh, uxt) = S::as_mut_simd_f64s(ux);
        let (uzh, uzt) = S::as_mut_simd_f64s(uz);
        let vpx = simd.splat_f64s(px);
        let vpz = simd.splat_f64s(pz);
        let vg = simd.splat_f64s(gamma);
        for k in 0..xh.len() {
            // Δr = r_k − P; u_k = Γ (−Δz, Δx)/√(|Δr|⁴ + r_c,k⁴).
            let dx = simd.sub_f64s(xh[k], vpx);
            let dz = simd.sub_f64s(zh[k], vpz);
            let q = core_distance4(simd, dx, dz, ch[k]);
            let ginv = simd.mul_f64s(vg, rsqrt.inv_sqrt(q));
            uxh[k] = simd.mul_add_e_f64s(simd.neg_f64s(dz), ginv, uxh[k]);
            uzh[k] = simd.mul_add_e_f64s(dx, ginv, uzh[k]);
        }
        if !xt.is_empty() {
            let m = simd.mask_between_m64s(0, xt.len() as u64).mask();
            let dx = simd.sub_f64s(simd.partial_load_f64s(xt), vpx);
            let dz = simd.sub_f64s(simd.partial_load_f64s(zt), vpz);
            let c = simd.partial_load_f64s(ct);
            let q = core_distance4(simd, dx, dz, c);
            let ginv = simd.mul_f64s(
                vg,
                simd.select_f64s(m, rsqrt.inv_sqrt(q), simd.splat_f64s(0.0)),
            );
            let ux = simd.mul_add_e_f64s(simd.neg_f64s(dz), ginv, simd.partial_load_f64s(uxt));
            let uz = simd.mul_add_e_f64s(dx, ginv, simd.partial_load_f64s(uzt));
            simd.partial_store_f64s(uxt, ux);
            simd.partial_store_f64s(uzt, uz);
        }
    }
}

/// Calibration kernel for benchmarks: `iterations` rounds of twelve
/// independent fused multiply-adds on full-width SIMD vectors of the
/// dispatched instruction set. Returns a checksum (to defeat dead-code
/// elimination) and the number of floating-point operations done (2 per
/// lane per FMA), so `flops / time` measures the machine's FMA-bound rate.
/// Pass an opaque `seed` (e.g. through `std::hint::black_box`) so the
/// compiler cannot evaluate the loop at compile time.
#[must_use]
pub fn fma_probe(iterations: usize, seed: f64) -> (f64, u64) {
    dispatch(arch(), FmaProbe(iterations, seed))
}

struct FmaProbe(usize, f64);

impl Kernel for FmaProbe {
    type Output = (f64, u64);

    #[inline(always)]
    fn run<S: Simd>(self, simd: S, _rsqrt: impl InvSqrt<S>) -> (f64, u64) {
        let lanes = core::mem::size_of::<S::f64s>() / core::mem::size_of::<f64>();
        let a = simd.splat_f64s(0.999_999_9);
        let b = simd.splat_f64s(1e-7);
        let mut acc = [simd.splat_f64s(0.0); 12];
        for (j, v) in acc.iter_mut().enumerate() {
            *v = simd.splat_f64s(self.1 + j as f64);
        }
        for _ in 0..self.0 {
            for v in acc.iter_mut() {
                *v = simd.mul_add_e_f64s(*v, a, b);
            }
        }
        let mut sum = simd.splat_f64s(0.0);
        for v in acc {
            sum = simd.add_f64s(sum, v);
        }
        (simd.reduce_sum_f64s(sum), (self.0 * 12 * lanes * 2) as u64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive(x: &[f64], z: &[f64], g: &[f64], c2: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = x.len();
        let mut ux = vec![0.0; n];
        let mut uz = vec![0.0; n];
        for k in 0..n {
            for i in 0..n {
                if i == k {
                    continue;
                }
                let dx = x[k] - x[i];
                let dz = z[k] - z[i];
                let r2 = dx * dx + dz * dz;
                let s = 0.5 * (c2[i] + c2[k]);
                let f = g[i] / (TAU * (r2 * r2 + s * s).sqrt());
                ux[k] -= dz * f;
                uz[k] += dx * f;
            }
        }
        (ux, uz)
    }

    #[test]
    fn pair_kernel_matches_the_direct_double_sum() {
        // Oracle: the O(n²) double loop written from the formula.
        for n in [1usize, 2, 7, 8, 9, 33, 100] {
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() * 3.0).collect();
            let z: Vec<f64> = (0..n).map(|i| (i as f64 * 0.91).cos()).collect();
            let g: Vec<f64> = (0..n).map(|i| 0.1 * (i as f64 * 1.3).sin()).collect();
            let c2: Vec<f64> = (0..n).map(|i| 1e-3 * i as f64).collect();
            let mut ux = vec![0.0; n];
            let mut uz = vec![0.0; n];
            wake_self_induction(&x, &z, &g, &c2, &mut ux, &mut uz);
            let (ex, ez) = naive(&x, &z, &g, &c2);
            for k in 0..n {
                assert!((ux[k] - ex[k]).abs() < 1e-12 * (1.0 + ex[k].abs()));
                assert!((uz[k] - ez[k]).abs() < 1e-12 * (1.0 + ez[k].abs()));
            }
            // Equal and opposite pair forces: Σ Γ_k u_k = 0 (impulse conserved).
            let px: f64 = (0..n).map(|k| g[k] * ux[k]).sum();
            let pz: f64 = (0..n).map(|k| g[k] * uz[k]).sum();
            assert!(px.abs() < 1e-13 && pz.abs() < 1e-13);
        }
    }

    #[test]
    fn aligned_rows_take_the_same_path_to_the_same_answer() {
        // All arrays on one 64-byte alignment phase exercises the scalar
        // row heads in front of the aligned vector body.
        fn aligned(n: usize, f: impl Fn(usize) -> f64) -> (Vec<f64>, usize) {
            let mut v = vec![0.0; n + 8];
            let off = v.as_ptr().align_offset(64).min(8);
            for i in 0..n {
                v[off + i] = f(i);
            }
            (v, off)
        }
        for n in [3usize, 8, 17, 64, 131] {
            let (x, ox) = aligned(n, |i| (i as f64 * 0.37).sin() * 3.0);
            let (z, oz) = aligned(n, |i| (i as f64 * 0.91).cos());
            let (g, og) = aligned(n, |i| 0.1 * (i as f64 * 1.3).sin());
            let (c, oc) = aligned(n, |i| 1e-3 * i as f64);
            let (mut ux, oux) = aligned(n, |_| 0.0);
            let (mut uz, ouz) = aligned(n, |_| 0.0);
            let (xs, zs, gs, cs) = (
                &x[ox..ox + n],
                &z[oz..oz + n],
                &g[og..og + n],
                &c[oc..oc + n],
            );
            wake_self_induction(xs, zs, gs, cs, &mut ux[oux..oux + n], &mut uz[ouz..ouz + n]);
            let (ex, ez) = naive(xs, zs, gs, cs);
            for k in 0..n {
                assert!((ux[oux + k] - ex[k]).abs() < 1e-12 * (1.0 + ex[k].abs()));
                assert!((uz[ouz + k] - ez[k]).abs() < 1e-12 * (1.0 + ez[k].abs()));
            }
        }
    }

    #[test]
    fn zero_filled_lanes_on_top_of_a_coreless_vortex_stay_finite() {
        // Partial vectors are zero-filled; a vortex (or point) at the origin
        // with no core would see 1/√0 in those lanes unless they are masked.
        for n in [2usize, 3, 5, 9, 12, 13] {
            let x: Vec<f64> = (0..n).map(|i| i as f64 * 0.3).collect();
            let z: Vec<f64> = (0..n).map(|i| 0.1 * i as f64).collect();
            let g: Vec<f64> = (0..n).map(|i| 0.05 + 0.01 * i as f64).collect();
            let c2 = vec![0.0; n];
            let mut ux = vec![0.0; n];
            let mut uz = vec![0.0; n];
            wake_self_induction(&x, &z, &g, &c2, &mut ux, &mut uz);
            let (ex, ez) = naive(&x, &z, &g, &c2);
            for k in 0..n {
                assert!(
                    (ux[k] - ex[k]).abs() < 1e-12 * (1.0 + ex[k].abs()),
                    "n = {n}"
                );
                assert!(
                    (uz[k] - ez[k]).abs() < 1e-12 * (1.0 + ez[k].abs()),
                    "n = {n}"
                );
            }
            let (u, w) = wake_at_point(0.0, 0.0, &x[1..], &z[1..], &g[1..], &c2[1..]);
            assert!(u.is_finite() && w.is_finite());
            let mut vx = vec![0.0; n - 1];
            let mut vz = vec![0.0; n - 1];
            point_vortex_on_wake(0.0, 0.0, 1.0, &x[1..], &z[1..], &c2[1..], &mut vx, &mut vz);
            assert!(vx.iter().chain(&vz).all(|v| v.is_finite()));
        }
    }

    #[test]
    fn point_kernels_match_the_formula() {
        let n = 21;
        let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 0.1).collect();
        let z: Vec<f64> = (0..n).map(|i| (i as f64).sin() * 0.2).collect();
        let g: Vec<f64> = (0..n).map(|i| 0.01 * i as f64 - 0.1).collect();
        let c2: Vec<f64> = (0..n).map(|i| 1e-2 * i as f64).collect();
        let (u, w) = wake_at_point(0.3, -0.2, &x, &z, &g, &c2);
        let mut eu = 0.0;
        let mut ew = 0.0;
        for k in 0..n {
            let dx = 0.3 - x[k];
            let dz = -0.2 - z[k];
            let r2 = dx * dx + dz * dz;
            let f = g[k] / (TAU * (r2 * r2 + c2[k] * c2[k]).sqrt());
            eu -= dz * f;
            ew += dx * f;
        }
        // The SIMD 1/√q is accurate to 6e-13 relative (see `dispatch`).
        assert!(
            (u - eu).abs() < 1e-12 * (1.0 + eu.abs()) && (w - ew).abs() < 1e-12 * (1.0 + ew.abs())
        );
        let mut ux = vec![0.0; n];
        let mut uz = vec![0.0; n];
        point_vortex_on_wake(0.3, -0.2, 0.7, &x, &z, &c2, &mut ux, &mut uz);
        for k in 0..n {
            let dx = x[k] - 0.3;
            let dz = z[k] + 0.2;
            let r2 = dx * dx + dz * dz;
            let f = 0.7 / (TAU * (r2 * r2 + c2[k] * c2[k]).sqrt());
            assert!((ux[k] + dz * f).abs() < 1e-12 * (dz * f).abs().max(1e-300));
            assert!((uz[k] - dx * f).abs() < 1e-12 * (dx * f).abs().max(1e-300));
        }
    }
}
