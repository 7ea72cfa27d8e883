//! `shiproute evaluate SCENARIO --case NAME --schedule ...`: the cost and lane figures of one
//! given rudder schedule on one case (e.g. a `rudder_schedule_deg` from results.json).

use std::path::PathBuf;

use clap::Args;

use crate::output::{print_grid, print_json};
use crate::Failure;

/// `shiproute evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateArgs {
    /// Scenario TOML file.
    pub scenario: PathBuf,
    /// Case name (as in results.json, e.g. N-ideal-35).
    #[arg(long)]
    pub case: String,
    /// Rudder orders in degrees, one per hold, separated by commas (or spaces).
    #[arg(long, allow_hyphen_values = true)]
    pub schedule: String,
    /// Print the result row as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Parses `"5, -10 0,35"` into numbers; the error names the entry. Items are separated by
/// commas, spaces or both, and an empty item between two commas (`0,,0`, or a comma at either
/// end) is an error naming its position, rather than being skipped: a dropped order would
/// shift every later order by one hold.
fn parse_schedule(text: &str) -> Result<Vec<f64>, Failure> {
    if text.trim().is_empty() {
        return Err(Failure::Input(anyhow::anyhow!(
            "invalid --schedule = {text:?}: expected rudder orders in degrees, e.g. 0,5,-10"
        )));
    }
    let mut out = Vec::new();
    for item in text.split(',') {
        let i = out.len();
        if item.trim().is_empty() {
            return Err(Failure::Input(anyhow::anyhow!(
                "invalid --schedule[{i}] = \"\": an empty item (two commas with nothing between, \
                 or a comma at an end); expected a number of degrees"
            )));
        }
        for tok in item.split_whitespace() {
            let i = out.len();
            let v: f64 = tok.parse().map_err(|_| {
                Failure::Input(anyhow::anyhow!(
                    "invalid --schedule[{i}] = {tok:?}: expected a number of degrees"
                ))
            })?;
            out.push(v);
        }
    }
    Ok(out)
}

/// Runs the command.
pub fn run(a: EvaluateArgs) -> Result<(), Failure> {
    let schedule = parse_schedule(&a.schedule)?;
    let loaded = passage::load::load(&a.scenario)?;
    let sc = &loaded.scenario;
    let case = &sc.cases[sc
        .case_index(&a.case, "--case")
        .map_err(|e| Failure::Input(anyhow::anyhow!("{e}")))?];
    // The schedule is an argument, not part of the file: its problems name `--schedule`, in
    // the words Python's `Passage.cost` and `simulate` use (`front::scenario::rudder_orders`).
    sc.check_schedule(case, &schedule, "--schedule")
        .map_err(|e| Failure::Input(anyhow::anyhow!("{e}")))?;
    let run = sc.evaluate(case, &schedule)?;
    let r = &run.result;
    if a.json {
        print_json(r).map_err(Failure::Run)?;
    } else {
        print_grid(
            &[
                "case",
                "cost_m_s",
                "mean_xte_m",
                "max_xte_m",
                "outside_s",
                "hull_out_m",
                "in_lane",
                "reversals",
                "order_change_deg",
            ],
            &[vec![
                r.name.clone(),
                format!("{:.1}", r.cost),
                format!("{:.1}", r.mean_abs_xte_m),
                format!("{:.1}", r.max_abs_xte_m),
                format!("{:.0}", r.time_outside_lane_s),
                format!("{:.1}", r.max_hull_outside_lane_m),
                if r.within_lane { "yes" } else { "no" }.into(),
                r.rudder_reversals.to_string(),
                format!("{:.0}", r.total_order_change_deg),
            ]],
            &[1, 2, 3, 4, 5, 7, 8],
        );
    }
    Ok(())
}
