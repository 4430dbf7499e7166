//! Runs the workflow for D, K and C and ranks the topologies the way the
//! paper does: power saving at equal lift, peak-torque change, and the
//! share of singular linkages in the ±0.5 mm tolerance band.
//!
//! `cargo run --release --example compare_topologies [-- --quick] [--out DIR] [--fresh]`

use flapmech::FlapError;
use flapmech::output::RunDir;
use flapmech::topology::Topology;
use flapmech_app::cli::{Command, RunArgs};
use flapmech_app::report::write_report;
use flapmech_app::run;

fn main() -> std::process::ExitCode {
    Command::new(
        "compare_topologies",
        "Runs the workflow for D, K and C and ranks the topologies by the paper's criteria.",
    )
    .main(compare)
}

fn compare(args: RunArgs) -> Result<(), FlapError> {
    let root = RunDir::create(&args.out)?;
    let mut table = String::from(
        "| topology | saving % (mean ± sd, ±0.5 mm) | τ0 change % | singular % | amplitude violation % |\n|---|---|---|---|---|\n",
    );
    let mut ranking = Vec::new();
    for t in Topology::ALL {
        let config = args.workflow_config();
        let dir = RunDir::create(root.file(t.label()))?.fresh(args.fresh);
        let r = run(t, &config, &dir)?;
        write_report(&dir, &r)?;
        let sel = r
            .selected
            .and_then(|i| r.shortlist.iter().find(|x| x.stats.design == i));
        match sel {
            Some(x) => {
                let f = |m: Option<f64>, s: Option<f64>| match (m, s) {
                    (Some(m), Some(s)) => format!("{m:.1} ± {s:.1}"),
                    _ => "—".into(),
                };
                table.push_str(&format!(
                    "| {} | {} | {} | {:.0} | {:.0} |\n",
                    t.title(),
                    f(x.stats.saving_mean_pct, x.stats.saving_sd_pct),
                    f(x.stats.torque_change_mean_pct, x.stats.torque_change_sd_pct),
                    x.stats.singular_pct,
                    x.stats.amplitude_violation_pct
                ));
                ranking.push((
                    t,
                    x.stats.singular_pct,
                    x.stats.torque_change_mean_pct.unwrap_or(f64::NAN),
                ));
            }
            None => table.push_str(&format!(
                "| {} | no feasible selection | | | |\n",
                t.title()
            )),
        }
    }
    // The paper's ranking criterion: fewest singular linkages, then lowest torque.
    ranking.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.2.total_cmp(&b.2)));
    let order: Vec<&str> = ranking.iter().map(|r| r.0.label()).collect();
    table.push_str(&format!(
        "\nRanking (fewest singular linkages, then lowest peak-torque change): {}\n",
        order.join(" > ")
    ));
    root.write_text("comparison.md", &table)?;
    println!("{table}");
    Ok(())
}
