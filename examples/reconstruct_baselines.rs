//! Synthesizes the reconstructed baselines of D, K and C (REFERENCE §5).
//!
//! `cargo run --release --example reconstruct_baselines [-- --quick] [--out DIR]`
//! writes one JSON file per topology under the output directory; copy them to
//! `data/baselines/` to replace the shipped ones.

use flapmech::FlapError;
use flapmech::baseline::{SynthesisBudget, synthesize};
use flapmech::output::RunDir;
use flapmech::topology::Topology;
use flapmech_app::cli::{Command, RunArgs};

fn main() -> std::process::ExitCode {
    Command::new(
        "reconstruct_baselines",
        "Synthesizes the reconstructed baselines of D, K and C shipped in data/baselines/.",
    )
    .without_aero()
    .main(reconstruct)
}

fn reconstruct(args: RunArgs) -> Result<(), FlapError> {
    let dir = RunDir::create(&args.out)?;
    let budget = if args.quick {
        SynthesisBudget {
            samples: 2000,
            polish: 2,
            iters: 800,
        }
    } else {
        SynthesisBudget::default()
    };
    for t in Topology::ALL {
        let start = std::time::Instant::now();
        match synthesize(t, 2026, budget) {
            Some(b) => {
                println!(
                    "{t}: φ0 = {:.2}° (target {}°), QRR = {:.4}, sinusoid rms = {:.2}°, min transmission = {:.3}, reversals = {}  [{:.1} s]",
                    b.summary.phi0_deg,
                    t.phi0_target_deg(),
                    b.summary.qrr,
                    b.summary.sinusoid_rms_deg,
                    b.summary.min_transmission,
                    b.summary.reversals,
                    start.elapsed().as_secs_f64()
                );
                dir.write_json(&format!("{}.json", t.label()), &b)?;
            }
            None => println!("{t}: synthesis found no assemblable layout"),
        }
    }
    println!("wrote {}", dir.path().display());
    Ok(())
}
