//! Vorticity that leaves the grid. A spinning cylinder in a stream
//! (Magnus lift) sheds a starting vortex of net circulation; once it has
//! left a small grid, the circulation it took must stay counted (Kelvin),
//! or the body would shed it again and lose its lift.

use ns2d::{Body, BodyState, Simulation, SolverConfig};

fn run(far: f64) -> [f64; 2] {
    let cfg = SolverConfig::new(1.0 / 40.0, 0.01)
        .with_grid(64, 64)
        .with_far_radius(far);
    let spin = |t: f64| BodyState {
        position: [-t, 0.0],
        velocity: [-1.0, 0.0],
        angle: 0.5 * t,
        angular_velocity: 0.5,
        ..BodyState::default()
    };
    let mut sim = Simulation::new(Body::circle(1.0).unwrap(), spin, cfg).unwrap();
    sim.run_until(16.0).unwrap();
    let f = sim.history().samples.last().unwrap().force;
    [2.0 * f[0], 2.0 * f[1]]
}

#[test]
fn departed_vorticity_keeps_its_circulation_and_the_body_its_lift() {
    // At 6 diameters the starting vortex has left by t ≈ 8. The small
    // grid also cuts the wake short, which moves both forces by about 5 %;
    // with the departed circulation forgotten the lift fell to a third
    // (C_L −0.18 against −0.55, measured when this test was written).
    let small = run(6.0);
    let large = run(40.0);
    println!("C_D, C_L: {small:?} at 6 D, {large:?} at 40 D");
    assert!(
        (small[1] - large[1]).abs() < 0.1 * large[1].abs(),
        "lift {small:?} against {large:?}"
    );
    assert!(
        (small[0] - large[0]).abs() < 0.1 * large[0].abs(),
        "drag {small:?} against {large:?}"
    );
}
