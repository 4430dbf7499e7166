//! Times the wake self-induction kernel (ns per pair) and the paper's
//! standard hover solve (N = 20, N_t = 2, three cycles of the standard
//! sweep, symmetric fruit-fly pitch: `uvlm_hover/N20_Nt2_3cycles` of the
//! criterion benches) on every instruction set this CPU has, forced with
//! `uvlm2d::kernel::set_simd` (the same knob as `UVLM2D_SIMD`).
//!
//! `cargo run --release -p uvlm2d --example simd_timing -- [RUNS]`
//!
//! Prints a markdown table; the figures are medians over RUNS repetitions
//! (default 5), one thread.

use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

use uvlm2d::kernel::{SimdLevel, set_simd, simd_level, wake_self_induction};
use uvlm2d::{FruitFlyPitch, Hover, PitchRotation, SinusoidalSweep, SolverConfig, solve};

const USAGE: &str = "\
Usage: simd_timing [RUNS]

Times the 2-D UVLM pair kernel (ns per pair at Nw = 1000 and 2000) and the
standard hover solve (N = 20, N_t = 2, 3 cycles) on each instruction set this
CPU has (AVX-512, AVX2 + FMA, scalar). Medians over RUNS repetitions.

Arguments:
  RUNS        repetitions per figure, a whole number >= 1 (default 5)

Options:
  -h, --help  print this help and exit";

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Median ns per pair of `wake_self_induction` on a wake-like band of `n`
/// vortices (the `uvlm_wake_self_induction` bench's data), each run about
/// 0.2 s of calls. The six arrays share one buffer, each starting on a
/// 64-byte boundary like the solver's wake storage (the kernel's aligned
/// path).
fn ns_per_pair(n: usize, runs: usize) -> f64 {
    let stride = n.div_ceil(8) * 8;
    let mut buf = vec![0.0; 6 * stride + 8];
    let off = buf.as_ptr().align_offset(64).min(8);
    let (inputs, outputs) = buf[off..off + 6 * stride].split_at_mut(4 * stride);
    let fills: [fn(f64) -> f64; 4] = [
        |i| 0.01 * i + (i * 0.37).sin(),
        |i| 0.5 * (i * 0.013).cos(),
        |i| 0.01 * (i * 0.1).sin(),
        |i| 1e-4 * i,
    ];
    for (column, fill) in inputs.chunks_mut(stride).zip(fills) {
        for (i, v) in column.iter_mut().enumerate() {
            *v = fill(i as f64);
        }
    }
    let col = |k: usize| &inputs[k * stride..k * stride + n];
    let (x, z, gam, core2) = (col(0), col(1), col(2), col(3));
    let (ux, uz) = outputs.split_at_mut(stride);
    let (ux, uz) = (&mut ux[..n], &mut uz[..n]);
    let pairs = (n * (n - 1) / 2) as f64;
    let mut call = || {
        wake_self_induction(x, z, gam, core2, ux, uz);
        black_box(ux[0] + uz[n - 1]);
    };
    // Calibrate the number of calls to about 0.2 s.
    let start = Instant::now();
    call();
    let one = start.elapsed().as_secs_f64().max(1e-7);
    let calls = ((0.2 / one) as usize).max(3);
    let times = (0..runs)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..calls {
                call();
            }
            start.elapsed().as_secs_f64() / calls as f64
        })
        .collect();
    median(times) / pairs * 1e9
}

/// Median wall time of the standard solve, and its C̄_L.
fn standard_solve(runs: usize) -> (f64, f64) {
    let kin = Hover::new(
        SinusoidalSweep::standard(),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    );
    let cfg = SolverConfig::default();
    let mut c_l = 0.0;
    let times = (0..runs)
        .map(|_| {
            let start = Instant::now();
            let sol = solve(&kin, &cfg).expect("the standard case solves");
            let t = start.elapsed().as_secs_f64();
            c_l = sol.means().c_l;
            t
        })
        .collect();
    (median(times), c_l)
}

fn main() -> ExitCode {
    let mut runs = None;
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            s if runs.is_none() => match s.parse::<usize>() {
                Ok(v) if v >= 1 => runs = Some(v),
                _ => {
                    eprintln!(
                        "simd_timing: RUNS must be a whole number >= 1, got '{s}' (try --help)"
                    );
                    return ExitCode::from(2);
                }
            },
            s => {
                eprintln!("simd_timing: unexpected argument '{s}' (try --help)");
                return ExitCode::from(2);
            }
        }
    }
    let runs = runs.unwrap_or(5);
    set_simd(None);
    let levels = match simd_level() {
        SimdLevel::V4 => vec![SimdLevel::V4, SimdLevel::V3, SimdLevel::Scalar],
        SimdLevel::V3 => vec![SimdLevel::V3, SimdLevel::Scalar],
        SimdLevel::Scalar => vec![SimdLevel::Scalar],
    };
    println!(
        "| instruction set | ns/pair, Nw = 1000 | ns/pair, Nw = 2000 | standard solve | C̄_L | ≤ 0.5 s |"
    );
    println!("|---|---|---|---|---|---|");
    for level in levels {
        set_simd(Some(level));
        let (k1, k2) = (ns_per_pair(1000, runs), ns_per_pair(2000, runs));
        let (t, c_l) = standard_solve(runs);
        let name = match level {
            SimdLevel::V4 => "AVX-512 (v4)",
            SimdLevel::V3 => "AVX2 + FMA (v3)",
            SimdLevel::Scalar => "scalar",
        };
        let met = if t <= 0.5 { "met" } else { "not met" };
        println!("| {name} | {k1:.3} | {k2:.3} | {t:.3} s | {c_l:.4} | {met} |");
    }
    ExitCode::SUCCESS
}
