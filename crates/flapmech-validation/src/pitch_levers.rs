//! Which lever saves power on D: the linkage, the wing's kinematics, or a
//! passive hinge? Three Pareto studies judged by the total power the drive
//! delivers (sweep and pitch), and a decomposition of their selected
//! designs' savings against one reference (docs/results.md, "Levers").
//!
//! 1. `fixed`: the paper's study, the fruit fly's pitch at 40° (linkage only);
//! 2. `kinematics`: a prescribed pitch whose translational angle, rotation
//!    duration and advance are searched with the linkage;
//! 3. `passive`: a passive hinge whose stiffness and stop angle are searched
//!    with the linkage.
//!
//! Every design is then flown at 120 gf (a passive wing at its own
//! frequency) and compared with the baseline linkage with the paper's pitch,
//! by the plain and the positive-part mean power; the baseline linkage with
//! each study's selected pitch separates the pitch's share from the
//! linkage's.
//!
//! `cargo run --release -p flapmech-validation -- pitch_levers [--quick] [--aero shedding]`
//! (the studies resume from `results/`; `--fresh` redoes them).

use flapmech::FlapError;
use flapmech::baseline::Baseline;
use flapmech::evaluate::{Evaluator, EvaluatorConfig, HINGE_STIFFNESS_NAME, HINGE_STOP_NAME};
use flapmech::output::RunDir;
use flapmech::pitch::PitchModel;
use flapmech::prescribed::{
    PITCH_ADVANCE_NAME, PITCH_DURATION_NAME, PITCH_MIDSTROKE_NAME, PitchShape, ShapeVariables,
};
use flapmech::topology::Topology;
use flapmech::wing_power::{PowerAccounting, WingModel, units};
use flapmech::workflow::{Fidelity, WorkflowConfig, WorkflowResult};
use flapmech_app::cli::{Command, DESIGN_STIFFNESS, DESIGN_STOP, RunArgs, pitch_model};
use flapmech_app::report::write_report;
use flapmech_app::run;
use std::fmt::Write as _;

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "pitch_levers",
        "D's savings split into the linkage's, the wing kinematics' and a passive hinge's, by total power (sweep and pitch) at 120 gf.",
    )
    .without_fidelity()
    .invoked_as("cargo run --release -p flapmech-validation -- pitch_levers")
    .main_from(args, levers)
}

/// The rotation shape the kinematics study starts from: the fruit fly's
/// 40° and about its flip's width, centred on the reversal.
const START: PitchShape = PitchShape::Rotation {
    midstroke_deg: 40.0,
    duration: 0.2,
    advance: 0.0,
};

fn study(args: &RunArgs, name: &str) -> WorkflowConfig {
    let mut c = args.workflow_config();
    c.fidelity = Fidelity::Full;
    c.power_accounting = PowerAccounting::Total;
    match name {
        "kinematics" => {
            c.pitch_shape = START;
            c.shape_design = Some(ShapeVariables::all());
        }
        "passive" => {
            c.pitch_model = pitch_model(Some(flapmech_app::cli::DEFAULT_HINGE_STIFFNESS));
            c.pitch_design = Some(DESIGN_STIFFNESS);
            c.stop_design = Some(DESIGN_STOP);
        }
        _ => {}
    }
    c
}

/// One design flown at the target lift.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub(crate) struct Flown {
    pub(crate) frequency: f64,
    pub(crate) c_l: f64,
    pub(crate) plain: f64,
    pub(crate) positive: f64,
    pub(crate) pitch_share: f64,
    pub(crate) torque: f64,
}

/// The pitch of an entry vector `x` (beyond the geometry) of study `name`,
/// as an evaluator configuration.
fn pitch_of(base: &EvaluatorConfig, r: &WorkflowResult, x: &[f64]) -> EvaluatorConfig {
    let mut c = base.clone();
    let at = |n: &str| r.design_names.iter().position(|d| d == n).map(|i| x[i]);
    if let (Some(m), Some(d), Some(a)) = (
        at(PITCH_MIDSTROKE_NAME),
        at(PITCH_DURATION_NAME),
        at(PITCH_ADVANCE_NAME),
    ) {
        c.pitch_shape = PitchShape::Rotation {
            midstroke_deg: m,
            duration: d,
            advance: a,
        };
    }
    if let (Some(k), Some(s), PitchModel::Passive(h)) = (
        at(HINGE_STIFFNESS_NAME),
        at(HINGE_STOP_NAME),
        pitch_model(Some(flapmech_app::cli::DEFAULT_HINGE_STIFFNESS)),
    ) {
        c.pitch_model = PitchModel::Passive(
            flapmech::pitch::PassiveHinge {
                stiffness: 10f64.powf(k),
                ..h
            }
            .with_stops(s),
        );
    }
    c
}

pub(crate) fn fly(
    t: Topology,
    c: EvaluatorConfig,
    layout: &[flapmech::topology::P2],
) -> Result<Flown, FlapError> {
    let target = units::gram_force_to_newtons(120.0);
    let ev = Evaluator::new(t, c)?;
    let (cycle, k) = ev.kinematics(layout)?;
    let first = ev.aero(&cycle, k.phi0)?;
    let a = ev.aero_for_lift(&cycle, k.phi0, target, first)?;
    let s = a.summary;
    let op = s.at_lift(target)?;
    // P ∝ f³, τ0 ∝ f² from the solved frequency (a passive wing's is
    // already within 0.1 % of the target's).
    let r = op.frequency / s.flapping.frequency;
    Ok(Flown {
        frequency: op.frequency,
        c_l: s.mean_lift_coefficient,
        plain: s.mean_power * r.powi(3),
        positive: s.mean_positive_power * r.powi(3),
        pitch_share: s.mean_pitch_power / s.mean_power,
        torque: s.peak_input_torque * r * r,
    })
}

fn levers(args: RunArgs) -> Result<(), FlapError> {
    let root = RunDir::create(&args.out)?;
    let runs_in = args.runs_root();
    let mut text = String::new();
    for t in Topology::ALL {
        text.push_str(&topology_levers(t, &args, &runs_in, &root)?);
        // Written as each topology finishes: a long run loses nothing.
        root.write_text("levers.md", &text)?;
    }
    println!("{text}");
    println!("written to {}", root.file("levers.md").display());
    Ok(())
}

fn topology_levers(
    t: Topology,
    args: &RunArgs,
    runs_in: &std::path::Path,
    root: &RunDir,
) -> Result<String, FlapError> {
    let mut results = Vec::new();
    for name in ["fixed", "kinematics", "passive"] {
        let config = study(args, name);
        let tag = format!("{}-{name}", t.label());
        let dir = RunDir::create(args.workflow_dir(
            runs_in,
            "pitch_levers",
            &config.fidelity,
            None,
            Some(&tag),
        ))?
        .fresh(args.fresh);
        eprintln!("{tag}: {}", dir.path().display());
        let r = run(t, &config, &dir)?;
        write_report(&dir, &r)?;
        results.push(r);
    }
    let b = Baseline::shipped(t);
    let mut base = EvaluatorConfig::paper(t, b.region());
    base.aero = study(args, "fixed").aero;
    base.wing = WingModel::builder()
        .power_accounting(PowerAccounting::Total)
        .build()?;
    let selected = |r: &WorkflowResult| r.selected.map(|i| r.pareto[i].clone());
    // (name, the design's evaluator settings, its layout).
    let mut designs: Vec<(String, EvaluatorConfig, Vec<flapmech::topology::P2>)> = vec![(
        "baseline linkage, fruit fly 40° (reference)".into(),
        base.clone(),
        b.layout.clone(),
    )];
    if let Some(d) = selected(&results[0]) {
        designs.push((
            "fixed: selected linkage, fruit fly 40°".into(),
            base.clone(),
            d.layout,
        ));
    }
    // The kinematics study's own start on the baseline linkage: the shape's
    // change alone (held angle and quintic flips against the fruit fly's
    // profile), before its levers move.
    let mut start = base.clone();
    start.pitch_shape = START;
    designs.push((
        "baseline linkage, rotation shape at the fruit fly's 40°, 0.2 T flips".into(),
        start,
        b.layout.clone(),
    ));
    for (i, name) in [(1, "kinematics"), (2, "passive")] {
        if let Some(d) = selected(&results[i]) {
            let c = pitch_of(&base, &results[i], &d.x);
            if let PitchShape::Rotation { midstroke_deg, .. } = c.pitch_shape {
                // The angle alone, on the fruit fly's own profile.
                let mut ff = base.clone();
                ff.pitch_shape = PitchShape::ScaledFruitFly { midstroke_deg };
                designs.push((
                    format!("{name}: baseline linkage, fruit fly scaled to {midstroke_deg:.1}°"),
                    ff,
                    b.layout.clone(),
                ));
            }
            designs.push((
                format!("{name}: baseline linkage, selected pitch"),
                c.clone(),
                b.layout.clone(),
            ));
            designs.push((format!("{name}: selected linkage and pitch"), c, d.layout));
        }
    }
    let mut rows = Vec::new();
    for (name, c, layout) in &designs {
        rows.push((name.clone(), fly(t, c.clone(), layout)?));
    }
    // The table's designs as docs/data/ holds them (`results` flies them
    // again from there).
    let others = other_models(t, &designs, args.quick)?;
    let data = LeversData {
        what: format!(
            "The designs of docs/results.md's {} levers table (\"The pitch's levers\"): each one's evaluator settings and layout, and what this harness recorded for it at 120 gf",
            t.label()
        ),
        produced_by: "cargo run --release -p flapmech-validation -- pitch_levers".into(),
        topology: t,
        aero: format!("{:?}", args.aero),
        designs: designs
            .iter()
            .zip(&rows)
            .map(|((name, c, layout), (_, f))| LeverDesign {
                name: name.clone(),
                config: c.clone(),
                layout: layout.clone(),
                recorded: *f,
            })
            .collect(),
        other_models: others.clone(),
    };
    root.write_json(&format!("levers-{}.json", t.label()), &data)?;
    let mut text = table(t, &rows, &args_label(args), args.quick);
    text.push_str(&entries(t, &results));
    text.push_str(&others);
    Ok(text)
}

/// How the table's header names the model and the budgets.
fn args_label(args: &RunArgs) -> String {
    format!("{:?}", args.aero)
}

fn table(topology: Topology, rows: &[(String, Flown)], aero: &str, quick: bool) -> String {
    let r0 = &rows[0].1;
    let mut t = format!(
        "## {topology}\n\n{} at 120 gf per wing, total power (sweep and pitch), model `{aero}`{}.\n\n",
        topology.label(),
        if quick { ", quick budgets" } else { "" }
    );
    t.push_str("| design | f* (Hz) | C̄_L (15 Hz) | P̄ plain (W) | saving | P̄⁺ (W) | saving | pitch share | τ0 (N·m) | change |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (name, f) in rows {
        let _ = writeln!(
            t,
            "| {name} | {:.2} | {:.3} | {:.3} | {:+.1} % | {:.3} | {:+.1} % | {:.1} % | {:.4} | {:+.1} % |",
            f.frequency,
            f.c_l,
            f.plain,
            100.0 * (1.0 - f.plain / r0.plain),
            f.positive,
            100.0 * (1.0 - f.positive / r0.positive),
            100.0 * f.pitch_share,
            f.torque,
            100.0 * (f.torque / r0.torque - 1.0)
        );
    }
    t
}

/// The selected designs' pitch entries of the three studies.
fn entries(topology: Topology, results: &[WorkflowResult]) -> String {
    let mut t = String::new();
    t.push_str("\nSelected designs' pitch entries:\n\n");
    for (r, name) in results.iter().zip(["fixed", "kinematics", "passive"]) {
        let n = topology.design_len();
        if let Some(i) = r.selected {
            let d = &r.pareto[i];
            let entries: Vec<String> = r.design_names[n..]
                .iter()
                .zip(&d.x[n..])
                .map(|(k, v)| format!("{k} = {v:.4}"))
                .collect();
            let _ = writeln!(
                t,
                "- {name}: design #{i} of {}, {}",
                r.pareto.len(),
                if entries.is_empty() {
                    "the paper's pitch".into()
                } else {
                    entries.join(", ")
                }
            );
        } else {
            let _ = writeln!(t, "- {name}: no design selected");
        }
    }
    t
}

/// The translational chord angle a design's pitch holds (the stop angle of
/// a passive wing), degrees.
fn translational_angle(c: &EvaluatorConfig) -> f64 {
    match (&c.pitch_model, c.pitch_shape) {
        (PitchModel::Passive(h), _) => h.stop_deg.unwrap_or(f64::NAN),
        (_, PitchShape::Rotation { midstroke_deg, .. })
        | (_, PitchShape::ScaledFruitFly { midstroke_deg }) => midstroke_deg,
        _ => 40.0,
    }
}

/// The robofly's steady fits' power at equal lift, C_D/C_L^{3/2}, at a
/// translational angle (degrees).
fn robofly_power(deg: f64) -> f64 {
    use flapmech::wing_power::quasi_steady::{
        translational_drag_coefficient, translational_lift_coefficient,
    };
    let a = deg.to_radians();
    translational_drag_coefficient(a) / translational_lift_coefficient(a).powf(1.5)
}

/// The same designs' plain-mean savings under the LEV-shedding UVLM
/// (total power), the quasi-steady model (the sweep's power: it gives no
/// pitch moment; prescribed pitch only) and the robofly's steady fits at
/// their translational angle.
fn other_models(
    t: Topology,
    designs: &[(String, EvaluatorConfig, Vec<flapmech::topology::P2>)],
    quick: bool,
) -> Result<String, FlapError> {
    use flapmech::evaluate::AeroModel;
    use flapmech::uvlm2d::{LeadingEdge, SolverConfig};
    let shedding = |c: &EvaluatorConfig| {
        let mut c = c.clone();
        let cfg = match &c.aero {
            AeroModel::Uvlm(u) => u.clone(),
            _ => SolverConfig::default(),
        };
        c.aero = AeroModel::Uvlm(
            cfg.with_leading_edge(LeadingEdge::Shedding {
                lesp_crit: flapmech::uvlm2d::lesp::THIN_PLATE_LESP_CRIT,
            })
            .with_cycles(if quick { 2.0 } else { 6.0 }),
        );
        c
    };
    let quasi = |c: &EvaluatorConfig| -> Result<EvaluatorConfig, FlapError> {
        let mut c = c.clone();
        c.aero = AeroModel::QuasiSteady;
        c.wing = WingModel::paper();
        Ok(c)
    };
    let mut rows = Vec::new();
    for (name, c, layout) in designs {
        let shed = fly(t, shedding(c), layout)?.plain;
        let qs = if c.pitch_model.is_prescribed() {
            Some(fly(t, quasi(c)?, layout)?.plain)
        } else {
            None
        };
        rows.push((name, shed, qs, robofly_power(translational_angle(c))));
    }
    let (shed0, qs0, fit0) = (rows[0].1, rows[0].2.unwrap_or(f64::NAN), rows[0].3);
    let mut t = String::from(
        "\nThe same designs under the other models (plain-mean saving against the same reference; the LEV-shedding UVLM by total power, last of 6 cycles, its hover means scatter by a few per cent; the quasi-steady model by the sweep's power; the robofly fits: C_D/C_L^{3/2} at the translational angle, the stop's for a passive wing):\n\n| design | shedding | quasi-steady | robofly fits |\n|---|---|---|---|\n",
    );
    for (name, shed, qs, fit) in rows {
        let qs = qs.map_or("—".into(), |q| {
            format!("{:+.1} %", 100.0 * (1.0 - q / qs0))
        });
        let _ = writeln!(
            t,
            "| {name} | {:+.1} % | {qs} | {:+.1} % |",
            100.0 * (1.0 - shed / shed0),
            100.0 * (1.0 - fit / fit0)
        );
    }
    Ok(t)
}

/// A documented levers table: the designs it flies and what was recorded.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub(crate) struct LeversData {
    what: String,
    produced_by: String,
    topology: Topology,
    /// The model the harness ran (`--aero`).
    aero: String,
    designs: Vec<LeverDesign>,
    /// The table of the same designs under the other models, as the
    /// harness printed it (compared as text: its own rounding).
    #[serde(default)]
    other_models: String,
}

impl LeversData {
    /// The topology flown.
    pub(crate) fn topology(&self) -> Topology {
        self.topology
    }

    /// Each design's name, evaluator settings, layout and recorded values.
    pub(crate) fn designs(
        &self,
    ) -> impl Iterator<Item = (&str, &EvaluatorConfig, &[flapmech::topology::P2], &Flown)> {
        self.designs
            .iter()
            .map(|d| (d.name.as_str(), &d.config, d.layout.as_slice(), &d.recorded))
    }
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct LeverDesign {
    name: String,
    config: EvaluatorConfig,
    layout: Vec<flapmech::topology::P2>,
    recorded: Flown,
}

impl Flown {
    fn all(&self) -> [f64; 6] {
        [
            self.frequency,
            self.c_l,
            self.plain,
            self.positive,
            self.pitch_share,
            self.torque,
        ]
    }
}

/// The levers table flown again from its committed designs, and the
/// largest relative difference from the recorded values. `quick` flies
/// them with the quick run's coarse 2-D UVLM.
pub(crate) fn regenerate(l: &LeversData, quick: bool) -> Result<(String, f64), FlapError> {
    let mut rows = Vec::new();
    let mut diff = 0.0_f64;
    for d in &l.designs {
        let mut c = d.config.clone();
        if quick {
            c.aero = WorkflowConfig::quick().aero;
        }
        let f = fly(l.topology, c, &d.layout)?;
        diff = diff.max(crate::results::difference(&f.all(), &d.recorded.all()));
        rows.push((d.name.clone(), f));
    }
    let mut t = format!("# The pitch's levers ({})\n\n", l.topology.label());
    t.push_str(&table(l.topology, &rows, &l.aero, quick));
    let designs: Vec<_> = l
        .designs
        .iter()
        .map(|d| (d.name.clone(), d.config.clone(), d.layout.clone()))
        .collect();
    let others = other_models(l.topology, &designs, quick)?;
    if !quick && others != l.other_models {
        // Printed to two or three digits: any change is a change.
        diff = f64::INFINITY;
        t.push_str("\n(The other models' table below differs from the recorded one.)\n");
    }
    t.push_str(&others);
    t.push('\n');
    Ok((t, diff))
}
