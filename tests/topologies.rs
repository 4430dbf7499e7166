//! The FEM (linkage-fem) against the independent dyad solution on the three
//! topologies, and the shipped reconstructed baselines against their targets.

use flapmech::baseline::Baseline;
use flapmech::kinematics;
use flapmech::topology::Topology;
use linkage_fem::{SimOptions, simulate};

fn baseline(t: Topology) -> Baseline {
    let path = format!(
        "{}/data/baselines/{}.json",
        env!("CARGO_MANIFEST_DIR"),
        t.label()
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn fem_matches_dyads_on_every_topology() {
    for t in Topology::ALL {
        let b = baseline(t);
        let m = t.mechanism(&b.layout).unwrap();
        let steps = 360;
        let cyc = simulate(&m, &SimOptions::default().with_steps(steps)).unwrap();
        assert!(cyc.outcome.is_ok(), "{t}: {:?}", cyc.outcome);
        let dy = kinematics::solve(t, &b.layout, steps).unwrap();
        let off = cyc.output_angle[0] - dy.phi[0];
        let mut worst: f64 = 0.0;
        for k in 0..steps {
            worst = worst.max((cyc.output_angle[k] - off - dy.phi[k]).abs());
        }
        println!("{t}: max |φ_fem − φ_dyad| = {worst:.2e} rad");
        assert!(worst < 1e-5, "{t}: {worst}");
    }
}

#[test]
fn baselines_meet_their_targets_in_the_fem() {
    for t in Topology::ALL {
        let b = baseline(t);
        assert_eq!(b.label, "reconstructed baseline");
        let m = t.mechanism(&b.layout).unwrap();
        let cyc = simulate(&m, &SimOptions::default()).unwrap();
        assert!(cyc.outcome.is_ok(), "{t}: {:?}", cyc.outcome);
        let phi0 = cyc.amplitude().unwrap().to_degrees();
        let qrr = cyc.qrr().unwrap();
        println!(
            "{t}: φ0 = {phi0:.3}°, QRR = {qrr:.4}, FTI_cr = {:?}",
            cyc.fti_cr()
        );
        assert!((phi0 - t.phi0_target_deg()).abs() < 1.0, "{t}: φ0 {phi0}");
        assert!((qrr - 1.0).abs() < 0.01, "{t}: QRR {qrr}");
    }
}

/// Design vector → layout → mechanism → JSON → mechanism keeps every node
/// where the design vector put it, and the cycle is unchanged.
#[test]
fn design_vector_mechanism_round_trip() {
    for t in Topology::ALL {
        let b = baseline(t);
        let x = t.design_from_layout(&b.layout);
        assert_eq!(x.len(), t.design_len());
        let layout = t.layout_from_design(&x, b.crank_angle);
        let m = t.mechanism(&layout).unwrap();
        for (i, p) in layout.iter().enumerate() {
            let q = m.node_position(i as u32 + 1).unwrap();
            assert_eq!(*p, q, "{t}: node {}", i + 1);
        }
        let back = linkage_fem::Mechanism::from_json(&m.to_json().unwrap()).unwrap();
        assert_eq!(back, m);
        let x2 = t.design_from_layout(
            &(1..=t.node_count() as u32)
                .map(|id| back.node_position(id).unwrap())
                .collect::<Vec<_>>(),
        );
        assert_eq!(x2, x);
        let opts = SimOptions::default();
        assert_eq!(
            simulate(&back, &opts).unwrap().output_angle,
            simulate(&m, &opts).unwrap().output_angle
        );
    }
}
