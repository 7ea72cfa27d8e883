//! Search experiments on single cases: runs the portfolio with settings from `KEY=VALUE`
//! arguments on the named cases for several seeds and prints one line per (case, seed).
//!
//! `cargo run --release -p passage --example search_lab -- scenarios/bosporus.toml \
//!  cases=N-ideal-35,N-moderate-35 seeds=1,2,3 budget=40000 ils_chains=4 ...`
use std::path::Path;
use std::time::Instant;

use optim::{Bounds, Portfolio, StagedCache, Start};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "scenarios/bosporus.toml".into());
    let sc = passage::Scenario::load(Path::new(&path))?;
    let mut pf = Portfolio {
        lattice: sc.raw.control.lattice_deg,
        hj_initial_step: sc.raw.optimizer.hj_initial_step_deg,
        random_starts: usize::MAX,
        cma_runs: sc.raw.optimizer.cma_runs,
        ils_chains: sc.raw.optimizer.ils_chains,
        max_evals: sc.raw.optimizer.max_evals,
        beam_fraction: sc.raw.optimizer.beam_fraction,
        state_beam_fraction: sc.raw.optimizer.state_beam_fraction,
        state_beam: sc.state_beam(),
        state_beam_scales: sc.raw.optimizer.state_beam_cell_scales.clone(),
        state_beam_horizons: sc.state_beam_horizons(),
        state_beam_jitters: sc.raw.optimizer.state_beam_cell_jitters.clone(),
        basin_stall: sc.raw.optimizer.basin_stall_fraction,
        race_fraction: sc.raw.optimizer.race_fraction,
        ..Portfolio::default()
    };
    let mut cases: Vec<String> = sc.cases.iter().map(|c| c.name.clone()).collect();
    let mut seeds: Vec<u64> = vec![1];
    let mut verbose = false;
    let mut nested = false;
    // Without `budget=`, each case runs with its own budget (`Scenario::max_evals`).
    let mut budget_given = false;
    let mut record: Option<String> = None;
    let mut dp: Option<usize> = None;
    let mut dp_ils: Option<usize> = None;
    let mut dp_start: Vec<f64> = Vec::new();
    let mut cells: Option<[f64; 7]> = None;
    let mut ctg: Option<f64> = None;
    // `turn=` replaces the scenario's lane-aware cost-to-go (`optimizer.state_beam_turn_s`).
    let mut turn: Option<f64> = None;
    let mut turn_aim: Option<f64> = None;
    let mut turn_look: Option<f64> = None;
    let args: Vec<String> = args.collect();
    let how = args
        .iter()
        .filter(|a| {
            !a.starts_with("cases=") && !a.starts_with("seeds=") && !a.starts_with("record=")
        })
        .cloned()
        .collect::<Vec<_>>()
        .join(" ");
    for a in &args {
        let (k, v) = a.split_once('=').ok_or("KEY=VALUE")?;
        match k {
            "import" | "show" => {}
            "cases" => cases = v.split(',').map(String::from).collect(),
            "seeds" => seeds = v.split(',').map(|s| s.parse()).collect::<Result<_, _>>()?,
            "budget" => {
                pf.max_evals = v.parse()?;
                budget_given = true;
            }
            "random" => pf.random_starts = v.parse()?,
            "cma" => pf.cma_runs = v.parse()?,
            "ils_chains" => pf.ils_chains = v.parse()?,
            "race" => pf.race_fraction = v.parse()?,
            "basin_stall" => pf.basin_stall = v.parse()?,
            "phase1" => pf.phase1_fraction = v.parse()?,
            "beam" => pf.beam_fraction = v.parse()?,
            "beam_width" => pf.beam_max_width = v.parse()?,
            "accept" => pf.ils.accept = v.parse()?,
            "restart" => pf.ils.restart_after = v.parse()?,
            "shift" => pf.ils.shift_kicks = v == "1",
            "first" => pf.ils.first_improvement = v == "1",
            "stall" => pf.ils.stall_evals = v.parse()?,
            "crossover" => pf.ils.crossover = v == "1",
            "wide" => pf.ils.wide_moves = v == "1",
            "reserve" => pf.polish_reserve = v.parse()?,
            "elite" => pf.elite_size = v.parse()?,
            "relink_rounds" => pf.relink_rounds = v.parse()?,
            "relink_frac" => pf.relink_fraction = v.parse()?,
            "sb" => pf.state_beam_fraction = v.parse()?,
            "sb_scale" => pf.state_beam.cell_scale = v.parse()?,
            "sb_cells" => pf.state_beam.cells = v.parse()?,
            "sb_mix" => pf.state_beam.estimate_share = v.parse()?,
            "sb_horizon" => pf.state_beam.horizon = Some(v.parse()?),
            "sb_offset" => pf.state_beam.cell_offset = v.parse()?,
            "sb_jitter" => pf.state_beam.cell_jitter = v.parse()?,
            "sb_max_cells" => pf.state_beam.max_cells = v.parse()?,
            "sb_screen" => pf.state_beam.screen = v.parse()?,
            "sb_per_cell" => pf.state_beam.per_cell = v.parse()?,
            "sb_radius" => pf.state_beam.radius = Some(v.parse()?),
            // A DP ensemble: the cell scales of state beams sharing the state-beam share.
            // Without `sb_turns=` (`sb_jitters=`), every member ranks (is shifted) as the single
            // state beam (`sb_rank=`, `turn=`, `sb_jitter=`), not by the scenario's per-member
            // horizons (jitters).
            "sb_scales" => {
                pf.state_beam_scales = v.split(',').map(|x| x.parse()).collect::<Result<_, _>>()?;
                if !args.iter().any(|a| a.starts_with("sb_turns=")) {
                    pf.state_beam_horizons.clear();
                }
                if !args.iter().any(|a| a.starts_with("sb_jitters=")) {
                    pf.state_beam_jitters.clear();
                }
            }
            // The horizons [s] of the ensemble's members (one per `sb_scales=` entry; 0: the
            // partial cost), as `optimizer.state_beam_turns_s`.
            "sb_turns" => {
                let hold = sc.raw.control.hold_s;
                pf.state_beam_horizons = v
                    .split(',')
                    .map(|x| x.parse::<f64>().map(|t| t / hold))
                    .collect::<Result<_, _>>()?
            }
            // The cell-grid jitter seeds of the ensemble's members (one per `sb_scales=`
            // entry; 0: none), as `optimizer.state_beam_cell_jitters`.
            "sb_jitters" => {
                pf.state_beam_jitters = v.split(',').map(|x| x.parse()).collect::<Result<_, _>>()?
            }
            // Nested bounds as in the matrix: a case starts from the best schedule (same
            // seed) of the cases nested below it, which run first when named in `cases=`.
            "nested" => nested = v == "1",
            "sb_rank" => {
                pf.state_beam.ranking = match v {
                    "partial" => optim::Ranking::Partial,
                    "incumbent" => optim::Ranking::Incumbent,
                    "estimate" => optim::Ranking::Estimate,
                    p => optim::Ranking::Policy(
                        p.strip_prefix("policy")
                            .ok_or("sb_rank: partial, incumbent or policyN")?
                            .parse()?,
                    ),
                }
            }
            // The state beam alone with this budget (no starts): cost, equivalents, cells.
            "dp" => dp = Some(v.parse()?),
            "dp_ils" => dp_ils = Some(v.parse()?),
            // A start of the DP-alone run (degrees per hold, comma-separated): with
            // `sb_radius=` the DP searches that schedule's neighbourhood.
            "dp_start" => dp_start = v.split(',').map(|x| x.parse()).collect::<Result<_, _>>()?,
            "ctg" => ctg = Some(v.parse()?),
            // The lane-aware cost-to-go (passage::objective::TurnModel) over this horizon [s].
            "turn" => turn = Some(v.parse()?),
            // Its pursuit: course error over this many yaw lags; look-ahead in ship lengths.
            "turn_aim" => turn_aim = Some(v.parse()?),
            "turn_look" => turn_look = Some(v.parse()?),
            // The passage's state cells (7 sizes, see passage::objective::STATE_CELLS).
            "state_cells" => {
                let c: Vec<f64> = v.split(',').map(|x| x.parse()).collect::<Result<_, _>>()?;
                cells = Some(c.try_into().map_err(|_| "state_cells: 7 sizes")?);
            }
            "verbose" => verbose = v == "1",
            "record" => record = Some(v.to_string()),
            _ => return Err(format!("unknown key {k}").into()),
        }
    }
    if args.iter().any(|a| a == "show=1") {
        // Summarise every schedule of the record.
        let path = record.as_deref().ok_or("show needs record=PATH")?;
        let bk = passage::best_known::BestKnown::load(Path::new(path))?;
        for e in &bk.cases {
            let case = sc.case(&e.name).ok_or("no such case")?;
            let r = sc.evaluate(case, &e.schedule_deg)?.result;
            println!(
                "{:<28} cost {:.3} mean|xte| {:.2} max {:.2} out {:.0}s hull_out {:.2} in_lane {} rev {} change {:.0}",
                e.name, r.cost, r.mean_abs_xte_m, r.max_abs_xte_m, r.time_outside_lane_s,
                r.max_hull_outside_lane_m, r.within_lane, r.rudder_reversals, r.total_order_change_deg
            );
        }
        return Ok(());
    }
    if let Some(file) = args.iter().find_map(|a| a.strip_prefix("import=")) {
        // Offer every schedule of an earlier lab output (re-evaluated) to the record.
        let path = record.as_deref().ok_or("import needs record=PATH")?;
        let path = Path::new(path);
        let mut bk = passage::best_known::BestKnown::load(path)?;
        let text = std::fs::read_to_string(file)?;
        let mut name = String::new();
        let mut label = String::new();
        for line in text.lines() {
            let t = line.trim();
            if let Some(list) = t.strip_prefix('[').and_then(|t| t.strip_suffix(']')) {
                let Some(case) = sc.case(&name) else { continue };
                let x: Vec<f64> = list
                    .split(',')
                    .map(|v| v.trim().parse())
                    .collect::<Result<_, _>>()?;
                let cost = sc.passage(case).cost(&x);
                if bk.offer(passage::best_known::Entry {
                    name: name.clone(),
                    cost_m_s: cost,
                    found_by: label.clone(),
                    schedule_deg: x,
                }) {
                    println!("new best known for {name}: {cost:.3}");
                }
            } else if t.contains(" seed ") {
                let mut w = t.split_whitespace();
                name = w.next().unwrap_or_default().to_string();
                label = format!(
                    "search_lab ({file}) {}",
                    w.take(2).collect::<Vec<_>>().join(" ")
                );
            }
        }
        bk.save(path)?;
        return Ok(());
    }
    let lattice = sc.raw.control.lattice_deg;
    // A case's objective with the lab's state-cell and cost-to-go overrides.
    let lab_passage = |case: &passage::CaseDef| {
        let mut p = sc.search_passage(case);
        if let Some(h) = turn {
            let mut m = p.turn_model(case.rudder_max_deg, h);
            if let Some(a) = turn_aim {
                m.aim_s = a * m.lag_s;
            }
            if let Some(l) = turn_look {
                m.look_m = l * p.ship.particulars.lpp;
            }
            p.turn_model = Some(m);
        }
        if let Some(c) = cells {
            p.state_cells = c;
        }
        if let Some(c) = ctg {
            p.cost_to_go_s = c;
        }
        p
    };
    if let Some(budget) = dp {
        for name in &cases {
            let case = sc.case(name).ok_or("no such case")?;
            let p = lab_passage(case);
            let max = case.rudder_max_deg;
            let grid = optim::Grid::new(&Bounds::uniform(p.orders(), -max, max)?, lattice)?;
            // With `sb_scales=`, one run per scale, each on the whole budget.
            let scales = if pf.state_beam_scales.is_empty() {
                vec![pf.state_beam.cell_scale]
            } else {
                pf.state_beam_scales.clone()
            };
            for (k, scale) in scales.into_iter().enumerate() {
                let mut sb = optim::StateBeam {
                    max_evals: budget,
                    cell_scale: scale,
                    ..pf.state_beam.clone()
                };
                // Each member's look-ahead (`sb_turns=`, the scenario's state_beam_turns_s).
                if let Some(&h) = pf.state_beam_horizons.get(k) {
                    sb = sb.with_look_ahead(h);
                }
                if let Some(&j) = pf.state_beam_jitters.get(k) {
                    sb.cell_jitter = j;
                }
                let t0 = Instant::now();
                let from: Vec<Vec<f64>> = if dp_start.is_empty() {
                    Vec::new()
                } else {
                    vec![dp_start.clone()]
                };
                let r = sb.minimize(&p, &grid, &from)?;
                if let Some(m) = &p.turn_model {
                    println!("    {m:?}");
                }
                let deg: Vec<i64> = r.x.iter().map(|v| v.round() as i64).collect();
                println!(
                    "{name:<28} dp scale {scale} cost {:>9.1} evals {:>6} cells {:>5} merged {} capped {} wall {:.2}s\n    {deg:?}",
                    r.f,
                    r.evaluations,
                    r.cells,
                    r.merged,
                    r.capped,
                    t0.elapsed().as_secs_f64()
                );
                // With `dp_ils=EVALS`: one iterated-local-search chain of that many
                // evaluations from the DP's answer per seed (where each basin leads).
                if let Some(evals) = dp_ils {
                    let cache = StagedCache::new(&p, 512);
                    for &seed in &seeds {
                        let ils = optim::IteratedLocalSearch {
                            max_evals: evals,
                            seed,
                            settings: pf.ils,
                            parallel: true,
                        };
                        let (x, f, e) = ils.minimize(|x: &[f64]| cache.cost(x), &r.x, &grid)?;
                        let deg: Vec<i64> = x.iter().map(|v| v.round() as i64).collect();
                        println!("    ils seed {seed} cost {f:>9.1} evals {e} {deg:?}");
                    }
                }
            }
        }
        return Ok(());
    }
    let mut sum = std::collections::HashMap::<String, Vec<f64>>::new();
    // Best (cost, schedule) per (case index, seed), for the nested starts.
    let mut done = std::collections::HashMap::<(usize, u64), (f64, Vec<f64>)>::new();
    let mut run_order: Vec<String> = cases.clone();
    if nested {
        // Smaller rudder limits first (stable: otherwise as named).
        let limit = |n: &String| sc.case(n).map_or(0.0, |c| c.rudder_max_deg);
        run_order.sort_by(|a, b| limit(a).total_cmp(&limit(b)));
    }
    let cpu0 = cpu_s();
    for name in &run_order {
        let case = sc.case(name).ok_or("no such case")?;
        let ci = sc.cases.iter().position(|c| c.name == *name).unwrap_or(0);
        let p = lab_passage(case);
        let n = p.orders();
        let max = case.rudder_max_deg;
        let b = Bounds::uniform(n, -max, max)?;
        let (st, random) = sc.starts(case);
        let base: Vec<Start> = st
            .into_iter()
            .map(|(label, x)| Start { label, x })
            .collect();
        for &seed in &seeds {
            let mut starts = base.clone();
            if nested {
                let best = sc
                    .nested_below(ci)
                    .into_iter()
                    .filter_map(|o| done.get(&(o, seed)).map(|r| (o, r)))
                    .min_by(|a, b| a.1 .0.total_cmp(&b.1 .0));
                if let Some((o, (_, x))) = best {
                    starts.push(Start {
                        label: format!("nested:{}", sc.cases[o].name),
                        x: x.clone(),
                    });
                }
            }
            let cache = StagedCache::new(&p, 512);
            let pfs = Portfolio {
                seed,
                max_evals: if budget_given {
                    pf.max_evals
                } else {
                    sc.max_evals(case)
                },
                random_starts: if pf.random_starts == usize::MAX {
                    random
                } else {
                    pf.random_starts
                },
                ..pf.clone()
            };
            let t0 = Instant::now();
            let r = pfs.minimize_sequential_bounded(
                |x: &[f64]| cache.cost(x),
                |x: &[f64], bound: f64| cache.cost_below(x, bound),
                &p,
                &starts,
                &b,
            )?;
            let best = &r.runs[r.best_run];
            println!(
                "{:<28} seed {} cost {:>9.1} cert {} within1% {:>2}/{} evals {:>6} wall {:>6.2}s sim {:>4.1}% best {} {}",
                name,
                seed,
                r.f,
                r.certified,
                r.runs_within_1pct,
                r.runs.len(),
                r.evaluations,
                t0.elapsed().as_secs_f64(),
                100.0 * cache.stats().simulated_fraction(),
                best.method,
                best.start
            );
            {
                let mut line = String::new();
                for run in &r.runs {
                    line.push_str(&format!(
                        "{}:{}={:.0}/{} ",
                        run.method, run.start, run.f, run.evaluations
                    ));
                }
                if verbose {
                    println!("    {line}");
                    for t in &r.traces {
                        let pts: Vec<String> = t
                            .points
                            .iter()
                            .map(|(e, v)| format!("{e}:{v:.0}"))
                            .collect();
                        println!("    trace {} {}", t.method, pts.join(" "));
                    }
                }
                let deg: Vec<i64> =
                    r.x.iter()
                        .map(|v| (v / lattice).round() as i64 * 5)
                        .collect();
                println!("    {deg:?}");
            }
            sum.entry(name.clone()).or_default().push(r.f);
            done.insert((ci, seed), (r.f, r.x.clone()));
            if let Some(path) = &record {
                let path = Path::new(path);
                let mut bk = passage::best_known::BestKnown::load(path)?;
                let kept = bk.offer(passage::best_known::Entry {
                    name: name.clone(),
                    cost_m_s: r.f,
                    found_by: format!(
                        "search_lab portfolio budget {} seed {seed} {how}",
                        pfs.max_evals
                    ),
                    schedule_deg: r.x.clone(),
                });
                if kept {
                    bk.save(path)?;
                    println!("    new best known for {name}");
                }
            }
        }
    }
    println!("CPU {:.1} s", cpu_s() - cpu0);
    for name in &cases {
        let v = &sum[name];
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let min = v.iter().cloned().fold(f64::INFINITY, f64::min);
        println!("SUMMARY {name:<28} mean {mean:>9.1} min {min:>9.1}");
    }
    Ok(())
}

/// User + system CPU seconds of this process so far (Linux `/proc/self/stat`; 0 elsewhere).
fn cpu_s() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    // Fields after the command name (which is in parentheses): utime and stime are the
    // 12th and 13th of them, in clock ticks (100 per second on Linux).
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    (tick(11) + tick(12)) / 100.0
}
