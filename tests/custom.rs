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

/// `text` with every node coordinate (`x = …`, `y = …`) and every `box`
/// vertex multiplied by `k`: the same shape in another unit.
fn scaled(text: &str, k: f64) -> String {
    text.lines()
        .map(|l| {
            for key in ["x = ", "y = "] {
                if let Some(v) = l.strip_prefix(key) {
                    let v: f64 = v.trim().parse().unwrap();
                    return format!("{key}{:?}", v * k);
                }
            }
            l.to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn with_units(text: &str, units: &str) -> String {
    text.replace("units = \"mm\"", units)
}

fn load(text: &str) -> CustomTopology {
    CustomTopology::from_toml(text).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_crank_length_in_mm_comes_from_the_files_units() {
    let ten = load(SIX_BAR);
    let twenty = load(&scaled(SIX_BAR, 2.0));
    assert_eq!(ten.crank_mm(), 10.0);
    assert!(
        (twenty.crank_mm() - 20.0).abs() < 1e-9,
        "{}",
        twenty.crank_mm()
    );
    assert!(ten.crank_length_note().is_none());
    assert!(twenty.crank_length_note().is_none());
    // Same shape: the normalized layouts agree, only the real size differs.
    for (a, b) in ten.nominal_layout().iter().zip(twenty.nominal_layout()) {
        assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
    }
    // The same 10 mm crank written in metres, micrometres and inches.
    for (unit, k) in [
        ("m", 1e-3),
        ("um", 1e3),
        ("µm", 1e3),
        ("cm", 0.1),
        ("in", 1.0 / 25.4),
    ] {
        let t = load(&with_units(
            &scaled(SIX_BAR, k),
            &format!("units = \"{unit}\""),
        ));
        assert!(
            (t.crank_mm() - 10.0).abs() < 1e-9,
            "{unit}: {}",
            t.crank_mm()
        );
    }
    // No units: a stated crank length is used as it is.
    let stated = load(&with_units(&scaled(SIX_BAR, 3.0), "crank_mm = 12.5"));
    assert_eq!(stated.crank_mm(), 12.5);
    assert!(stated.crank_length_note().is_none());
    // Both, agreeing: accepted; disagreeing: refused with both numbers.
    let both = load(&with_units(SIX_BAR, "units = \"mm\"\ncrank_mm = 10.0"));
    assert_eq!(both.crank_mm(), 10.0);
    let e = err(&with_units(SIX_BAR, "units = \"mm\"\ncrank_mm = 20.0"));
    assert!(
        e.contains("crank_mm = 20") && e.contains("disagrees"),
        "{e}"
    );
    let e = err(&with_units(SIX_BAR, "crank_mm = -1.0"));
    assert!(e.contains("crank_mm must be positive"), "{e}");
    let e = err(&with_units(SIX_BAR, "units = \"ft\""));
    assert!(e.contains("ft") && e.contains("mm"), "{e}");
}

#[test]
fn a_file_without_units_gets_the_papers_crank_and_says_so() {
    let t = load(&with_units(&scaled(SIX_BAR, 2.0), ""));
    assert_eq!(t.crank_mm(), 10.0);
    let note = t
        .crank_length_note()
        .expect("a note for the assumed crank length");
    assert!(
        note.contains("crank length not stated") && note.contains("10 mm assumed"),
        "{note}"
    );
    // The paper's topologies keep their 10 mm crank and need no note.
    let d = flapmech::topology::Topology::D;
    assert_eq!(DesignSpace::crank_mm(&d), 10.0);
    assert!(DesignSpace::crank_length_note(&d).is_none());
}

#[test]
fn coordinates_are_range_checked_in_crank_lengths_not_file_units() {
    // In nanometres (no units, crank_mm stated): coordinates up to 5e7 file
    // units, 5 crank lengths. Accepted.
    let nm = load(&with_units(&scaled(SIX_BAR, 1e6), "crank_mm = 10.0"));
    assert_eq!(nm.design_len(), 10);
    // A crank written 1e-8 long beside nodes tens of units away: ~5e9 crank
    // lengths, a unit mix-up the message must point at.
    let e = err(&SIX_BAR.replacen("x = 10.000000", "x = 0.00000001", 1));
    assert!(
        e.contains("crank lengths from the crank pivot") && e.contains("same unit"),
        "{e}"
    );
    // A zero-length crank cannot be normalized at all.
    let e = err(&SIX_BAR.replacen("x = 10.000000", "x = 0.0", 1));
    assert!(e.contains("the crank 1-2 has length 0"), "{e}");
}

const BOX_OK: &str = "box = [[-30.0, -30.0], [80.0, -30.0], [80.0, 70.0], [-30.0, 70.0]]";

fn with_box(b: &str) -> String {
    SIX_BAR.replace("units = \"mm\"", &format!("units = \"mm\"\n{b}"))
}

#[test]
fn bad_design_boxes_are_rejected_at_load_time() {
    // A box in file units (mm) around the whole mechanism is accepted and
    // normalized like the coordinates.
    let t = load(&with_box(BOX_OK));
    assert_eq!(t.region()[1], [8.0, -3.0]);
    let e = err(&with_box(&BOX_OK.replace("[80.0, -30.0]", "[nan, -30.0]")));
    assert!(
        e.contains("box vertex 2") && e.contains("not finite"),
        "{e}"
    );
    let e = err(&with_box(&BOX_OK.replace("[-30.0, 70.0]", "[-30.0, inf]")));
    assert!(
        e.contains("box vertex 4") && e.contains("not finite"),
        "{e}"
    );
    // A bow tie: vertices 2 and 3 swapped.
    let e = err(&with_box(
        "box = [[-30.0, -30.0], [80.0, 70.0], [80.0, -30.0], [-30.0, 70.0]]",
    ));
    assert!(e.contains("self-intersecting"), "{e}");
    // An outline that runs back along itself.
    let e = err(&with_box(
        "box = [[-30.0, -30.0], [80.0, -30.0], [20.0, -30.0], [-30.0, 70.0]]",
    ));
    assert!(e.contains("self-intersecting"), "{e}");
    let e = err(&with_box("box = [[-30.0, -30.0], [80.0, -30.0]]"));
    assert!(e.contains("at least 3"), "{e}");
    // Node 5 sits at y = 41 mm, above this box.
    let e = err(&with_box(&BOX_OK.replace("70.0", "35.0")));
    assert!(e.contains("excludes design node 5"), "{e}");
}

#[test]
fn control_characters_in_the_name_are_rejected() {
    for (esc, code) in [
        ("\\u0000", "U+0000"),
        ("\\u0007", "U+0007"),
        ("\\t", "U+0009"),
        ("\\u001F", "U+001F"),
        ("\\u007F", "U+007F"),
    ] {
        let e = err(&SIX_BAR.replace(
            "name = \"hand six-bar\"",
            &format!("name = \"hand{esc}six-bar\""),
        ));
        assert!(
            e.contains("control character") && e.contains(code),
            "{esc}: {e}"
        );
    }
    let e = err(&SIX_BAR.replace("name = \"hand six-bar\"", "name = \" \""));
    assert!(e.contains("name is empty"), "{e}");
    // Non-ASCII text is fine.
    load(&SIX_BAR.replace("name = \"hand six-bar\"", "name = \"Sechsgelenk µ ø\""));
}

#[test]
fn the_crank_rocker_example_loads() {
    let t = load(include_str!("../examples/data/four_bar_infeasible.toml"));
    assert_eq!(t.crank_mm(), 10.0);
    assert_eq!(t.design_len(), 4);
    let p = t.nominal_layout();
    assert_eq!(p, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 3.0], [3.0, 0.0]]);
    assert!(t.grashof(&p) <= 0.0, "{}", t.grashof(&p));
}
