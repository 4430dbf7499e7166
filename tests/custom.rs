//! User mechanism files: clear errors for malformed or non-assemblable
//! files, and the shipped example file through the quick workflow.

use std::sync::Arc;

use flapmech::custom::CustomTopology;
use flapmech::output::RunDir;
use flapmech::space::DesignSpace;
use flapmech::workflow::{WorkflowConfig, run_space};

const SIX_BAR: &str = include_str!("../examples/data/six_bar.toml");

fn err(text: &str) -> String {
    CustomTopology::from_toml(text).unwrap_err().to_string()
}

#[test]
fn the_example_file_loads_normalized() {
    let t = CustomTopology::from_toml(SIX_BAR).unwrap();
    let p = t.nominal_layout();
    // Written in mm with a 10 mm crank: normalized to a unit crank at the origin.
    assert!(p[0][0].abs() < 1e-12 && p[0][1].abs() < 1e-12);
    assert!(((p[1][0]).hypot(p[1][1]) - 1.0).abs() < 1e-12);
    assert_eq!(t.design_len(), 10);
    let x = t.design_from_layout(&p);
    assert_eq!(t.layout_from_design(&x), p);
}

#[test]
fn malformed_files_name_the_problem() {
    let e = err("name = \"x\"\nr_max = ");
    assert!(e.contains("mechanism file"), "{e}");
    let e = err(&SIX_BAR.replace("design_nodes = [3, 4, 5, 6, 7]", "design_nodes = [3, 9]"));
    assert!(e.contains("design node 9 is not a node"), "{e}");
    let e = err(&SIX_BAR.replace("design_nodes = [3, 4, 5, 6, 7]", "design_nodes = [2, 3]"));
    assert!(e.contains("design node 2 belongs to the crank"), "{e}");
    let e = err(&SIX_BAR.replace("r_max = 5.0", "r_max = 0.5"));
    assert!(e.contains("r_max"), "{e}");
    let e = err(&SIX_BAR.replacen("type = \"binary\"", "type = \"hinge\"", 1));
    assert!(e.contains("hinge"), "{e}");
    // Removing the output rocker leaves node 6 dangling: the model says so.
    let e = err(&SIX_BAR.replace(
        "[[mechanism.elements]]\ntype = \"binary\"\na = 6\nb = 7\n",
        "",
    ));
    assert!(e.contains("invalid mechanism"), "{e}");
}

#[test]
fn a_mechanism_that_cannot_turn_is_rejected_with_its_outcome() {
    // Put node 3 right next to the rocker pivot 4: the rocker 3-4 becomes far
    // shorter than the crank and the input loop cannot follow a full turn.
    let t = CustomTopology::from_toml(SIX_BAR).unwrap();
    let p = t.nominal_layout();
    let far = format!(
        "x = {:.6}\ny = {:.6}",
        10.0 * (p[3][0] + 0.02),
        10.0 * (p[3][1] + 0.05)
    );
    let lines: Vec<&str> = SIX_BAR.lines().collect();
    let k = lines.iter().position(|l| *l == "id = 3").unwrap();
    let mut text = lines[..k + 1].join("\n");
    text.push('\n');
    text.push_str(&far);
    text.push('\n');
    text.push_str(&lines[k + 3..].join("\n"));
    let e = err(&text);
    assert!(e.contains("does not complete a regular revolution"), "{e}");
}

#[test]
fn the_example_file_runs_the_quick_workflow() {
    let t = CustomTopology::from_toml(SIX_BAR).unwrap();
    let dir = std::env::temp_dir().join(format!("flapmech-custom-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let dir = RunDir::create(dir).unwrap();
    let mut cfg = WorkflowConfig::quick();
    cfg.progress = false;
    let nominal = t.nominal_layout();
    let region = t.region();
    let r = run_space(
        Arc::new(t),
        "reference design",
        &nominal,
        region,
        &cfg,
        &dir,
    )
    .unwrap();
    assert!(r.baseline.lift_n > 0.0);
    assert!(!r.pareto.is_empty());
    let _ = std::fs::remove_dir_all(dir.path());
}

#[test]
fn ternary_included_angles_are_toleranced_and_applied() {
    use linkage_fem::{SimOptions, simulate};
    let t = CustomTopology::from_toml(SIX_BAR).unwrap();
    let p = t.nominal_layout();
    let names = t.tolerance_names(&p);
    let v = t.tolerance_vector(&p);
    let k = names
        .iter()
        .position(|n| n == "ang3-4-5")
        .expect("ternary angle entry");
    assert_eq!(k, names.len() - 1);
    // Independent geometry: nodes are stored in file order 1..7.
    let d = |i: usize, j: usize| (p[i - 1][0] - p[j - 1][0]).hypot(p[i - 1][1] - p[j - 1][1]);
    let (l34, l45, l35) = (d(3, 4), d(4, 5), d(3, 5));
    let beta = ((l34 * l34 + l45 * l45 - l35 * l35) / (2.0 * l34 * l45)).acos();
    assert!((v[k] - beta).abs() < 1e-12, "{} vs {beta}", v[k]);
    // REFERENCE §4: the angle band moves the third side 3–5 by t.
    let tol = 0.05;
    let w = t.tolerance_half_widths(&p, tol);
    assert!((w[k] - tol * l35 / (l34 * l45 * beta.sin())).abs() < 1e-12);
    assert!(w[..k].iter().all(|&x| x == tol));

    let opts = SimOptions::default();
    let nominal = simulate(&t.perturbed(&v, &p).unwrap().mechanism, &opts).unwrap();
    let plain = simulate(&t.mechanism(&p).unwrap(), &opts).unwrap();
    assert!(
        nominal
            .output_angle
            .iter()
            .zip(&plain.output_angle)
            .all(|(a, b)| (a - b).abs() < 1e-9),
        "the nominal tolerance vector must reproduce the design"
    );
    let mut v2 = v.clone();
    v2[k] += 0.02;
    let c = simulate(&t.perturbed(&v2, &p).unwrap().mechanism, &opts).unwrap();
    assert!(c.outcome.is_ok(), "{:?}", c.outcome);
    let q = |id: u32| c.node_position(id, 0).unwrap();
    let (a, o, b) = (q(3), q(4), q(5));
    let (u, z) = ([a[0] - o[0], a[1] - o[1]], [b[0] - o[0], b[1] - o[1]]);
    let got = (u[0] * z[1] - u[1] * z[0])
        .abs()
        .atan2(u[0] * z[0] + u[1] * z[1]);
    assert!(
        (got - (beta + 0.02)).abs() < 1e-9,
        "{got} vs {}",
        beta + 0.02
    );
    let shift = c
        .output_angle
        .iter()
        .zip(&plain.output_angle)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(shift > 1e-4, "{shift}");
}
