//! The default method: the portfolio on the small scenario with a small budget: nested rudder
//! bounds, starts as data, the quality report, `Scenario::evaluate` reproducing the reported
//! cost, and 1 vs 2 threads.

use std::path::Path;

use passage::{MethodKind, Scenario};

const BASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

/// The small scenario with the portfolio, a 20° twin of N-ideal-35 and the given starts.
fn scenario(starts: &str, budget: usize) -> Result<Scenario, passage::ScenarioError> {
    scenario_with(starts, budget, "")
}

/// [`scenario`] with `extra` lines in `[optimizer]`.
fn scenario_with(
    starts: &str,
    budget: usize,
    extra: &str,
) -> Result<Scenario, passage::ScenarioError> {
    let text = std::fs::read_to_string(Path::new(BASE).join("bosporus_small.toml")).unwrap();
    let (head, tail) = text.split_once("[optimizer]").unwrap();
    let rest = &tail[tail.find("\n[").unwrap()..];
    let text = format!(
        "{head}[optimizer]\nmethods = [\"portfolio\"]\nmax_evals = {budget}\nhj_initial_step_deg = 10.0\nstarts = {starts}\nseed = 3\ncma_runs = 1\nils_chains = 2\n{extra}{rest}\n[[case]]\npassage = \"N\"\ncondition = \"ideal\"\nrudder_max_deg = 20.0\n"
    );
    Scenario::from_toml_str(&text, "portfolio.toml", Path::new(BASE))
}

fn in_pool<T: Send>(k: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(k)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn portfolio_rows_nested_bounds_evaluate_and_threads() {
    let sc = scenario(r#"["zero", "pilot", "random:2"]"#, 700).unwrap();
    assert_eq!(sc.methods, vec![MethodKind::Portfolio]);
    let a = in_pool(1, || sc.run().unwrap());
    let b = in_pool(2, || sc.run().unwrap());
    assert_eq!(a.len(), 4);
    for (x, y) in a.iter().zip(&b) {
        let (mut rx, mut ry) = (x.result.clone(), y.result.clone());
        rx.wall_s = 0.0;
        ry.wall_s = 0.0;
        assert_eq!(rx, ry);
        assert_eq!(x.convergence, y.convergence);
    }
    let by = |n: &str| a.iter().find(|r| r.result.name == n).unwrap();
    let (r35, r20) = (by("N-ideal-35"), by("N-ideal-20"));
    // Nested bounds: the ±20° best is a start of the ±35° case, which is never worse.
    assert!(r35.result.cost <= r20.result.cost);
    assert!(r20
        .result
        .rudder_schedule_deg
        .iter()
        .all(|d| d.abs() <= 20.0));
    for r in &a {
        let q = &r.result.quality;
        // zero, pilot, 2 random starts, 1 CMA-ES run, up to 2 ILS chains (+ nested start).
        assert!(q.runs >= 5, "{q:?}");
        assert!(q.runs_within_1pct <= q.runs);
        assert!(q.certified.is_some());
        assert!(r.result.evaluations <= 700);
        assert!(!r.convergence.is_empty());
        // Lattice schedules inside the bound; activity figures are consistent.
        let x = &r.result.rudder_schedule_deg;
        assert!(x
            .iter()
            .all(|d| (d / 5.0).fract() == 0.0 && d.abs() <= r.result.rudder_max_deg));
        let change: f64 = std::iter::once(0.0)
            .chain(x.iter().copied())
            .collect::<Vec<_>>()
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .sum();
        assert_eq!(r.result.total_order_change_deg, change);
        // The reported schedule re-evaluates to the reported cost.
        let case = sc.case(&r.result.name).unwrap();
        let e = sc.evaluate(case, x).unwrap();
        assert_eq!(e.result.cost.to_bits(), r.result.cost.to_bits());
        assert_eq!(e.result.mean_abs_xte_m, r.result.mean_abs_xte_m);
        // Never worse than the zero and pilot starts.
        let (starts, random) = sc.starts(case);
        assert_eq!(random, 2);
        let p = sc.passage(case);
        for (_, s) in &starts {
            assert!(r.result.cost <= p.cost(s));
        }
    }
    let svg = passage::plot::convergence_svg("t", &r35.convergence);
    assert!(svg.contains("polish"));
}

#[test]
fn schedule_starts_and_bad_starts() {
    let sched = "[0, 5, 10, 10, 5, 0, -5, -10, -10, -5, 0, 0, 0, 0, 5, 5, 0, 0]";
    let sc = scenario(&format!("[{{ schedule = {sched} }}]"), 60).unwrap();
    let case = sc.case("N-ideal-20").unwrap();
    let (starts, random) = sc.starts(case);
    assert_eq!((starts.len(), random), (1, 0));
    assert_eq!(starts[0].0, "schedule");
    let r = sc.run_case(case, MethodKind::Portfolio).unwrap();
    assert!(r.result.cost <= sc.passage(case).cost(&starts[0].1));
    let msg = |s: &str| scenario(s, 60).unwrap_err().to_string();
    let m = msg(r#"["random:x"]"#);
    assert!(
        m.contains("optimizer.starts[0]") && m.contains("random:N"),
        "{m}"
    );
    let m = msg(r#"["zero", "best"]"#);
    assert!(
        m.contains("optimizer.starts[1] = \"best\": unknown variant `best`"),
        "{m}"
    );
    let m = msg("[{ schedule = [0, 5] }]");
    assert!(
        m.contains("optimizer.starts[0].schedule") && m.contains("needs 18 orders"),
        "{m}"
    );
    let m = msg(&format!(
        "[{{ schedule = {} }}]",
        sched.replace("10,", "25,")
    ));
    assert!(m.contains("schedule[2]") && m.contains("±20"), "{m}");
    // evaluate: wrong length and out-of-bound orders are input errors naming the entry.
    let e = sc.evaluate(case, &[0.0; 3]).unwrap_err().to_string();
    assert!(
        e.contains("portfolio.toml") && e.contains("needs 18 orders"),
        "{e}"
    );
    let mut x = vec![0.0; 18];
    x[4] = 30.0;
    let e = sc.evaluate(case, &x).unwrap_err().to_string();
    assert!(e.contains("schedule[4]") && e.contains("±20"), "{e}");
    // The quick budget replaces max_evals.
    assert_eq!(sc.clone().quick().raw.optimizer.max_evals, 1500);
}

/// The bundled scenario's search (beams on 10 %, the state beam on 15 %, cells 5×) through
/// the scenario keys: bit-identical for 1 and 2 threads, within budget, a `state-beam` run
/// among the runs, never worse than the zero start.
#[test]
fn portfolio_with_the_state_beam_from_the_scenario_keys() {
    let sc = state_beam_scenario("state_beam_cell_scale = 5.0\n");
    let a = runs_with_a_state_beam(&sc);
    let plain = scenario(r#"["zero", "pilot"]"#, 1_500).unwrap();
    let p = in_pool(2, || plain.run().unwrap());
    for q in &p {
        assert!(!q.convergence.iter().any(|t| t.method == "state-beam"));
    }
    assert_eq!(a.len(), p.len());
}

/// The state beam's lane-aware ranking through the scenario key: the same guarantees as
/// any search with a state beam, and a different search from the partial-cost ranking.
#[test]
fn portfolio_with_the_lane_aware_state_beam_from_the_scenario_keys() {
    let partial = state_beam_scenario("state_beam_cell_scale = 5.0\n");
    let turn = state_beam_scenario("state_beam_cell_scale = 5.0\nstate_beam_turn_s = 60.0\n");
    let a = runs_with_a_state_beam(&turn);
    let p = in_pool(1, || partial.run().unwrap());
    let dp = |runs: &[passage::CaseRun]| -> Vec<Vec<(usize, f64)>> {
        runs.iter()
            .map(|r| {
                r.convergence
                    .iter()
                    .find(|t| t.method == "state-beam")
                    .unwrap()
                    .points
                    .clone()
            })
            .collect()
    };
    assert_ne!(dp(&a), dp(&p), "the ranking changed no state beam");
}

/// The zero and pilot starts, 1 500 evaluations, beams on 10 % and the state beam on 15 %,
/// and the `[optimizer]` lines `extra`.
fn state_beam_scenario(extra: &str) -> Scenario {
    scenario_with(
        r#"["zero", "pilot"]"#,
        1_500,
        &format!("beam_fraction = 0.1\nstate_beam_fraction = 0.15\n{extra}"),
    )
    .unwrap()
}

/// Runs `sc` (a 1 500-evaluation budget) at 1 and 2 threads and checks what every search
/// with a state beam must give: bit-identical results and traces, within budget, a
/// state-beam trace, never worse than the zero start. Returns the 1-thread runs.
fn runs_with_a_state_beam(sc: &Scenario) -> Vec<passage::CaseRun> {
    let a = in_pool(1, || sc.run().unwrap());
    let b = in_pool(2, || sc.run().unwrap());
    for (x, y) in a.iter().zip(&b) {
        let (mut rx, mut ry) = (x.result.clone(), y.result.clone());
        rx.wall_s = 0.0;
        ry.wall_s = 0.0;
        assert_eq!(rx, ry);
        assert_eq!(x.convergence, y.convergence);
    }
    for r in &a {
        assert!(r.result.evaluations <= 1_500, "{}", r.result.evaluations);
        assert!(
            r.convergence.iter().any(|t| t.method == "state-beam"),
            "{}: no state-beam trace",
            r.result.name
        );
        let case = sc.case(&r.result.name).unwrap();
        let zero = vec![0.0; sc.passage(case).orders()];
        assert!(r.result.cost <= sc.passage(case).cost(&zero));
    }
    a
}

/// A DP ensemble (two cell scales) and basin switching through the scenario keys:
/// bit-identical for 1 and 2 threads, within budget, a state-beam trace, never worse than the
/// zero start.
#[test]
fn portfolio_with_a_dp_ensemble_and_basin_switching_from_the_scenario_keys() {
    let sc =
        state_beam_scenario("state_beam_cell_scales = [4.0, 6.0]\nbasin_stall_fraction = 0.1\n");
    runs_with_a_state_beam(&sc);
}
