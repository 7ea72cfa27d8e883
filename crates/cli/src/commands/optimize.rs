//! `shiproute optimize SCENARIO`: the scenario matrix in parallel, a results table, and per
//! row a trajectory CSV and an MCAP recording plus one results.json in the output folder.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Context;
use passage::{CaseRun, Scenario};
use serde::Serialize;

use crate::args::OptimizeArgs;
use crate::output::{print_grid_80, print_json, time, write_atomic};
use crate::progress::Progress;
use crate::Failure;
use recording::case::{self, file_stem};

/// One row's output files (relative to the output folder).
#[derive(Serialize)]
struct Files {
    case: String,
    optimizer: String,
    csv: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    mcap: Option<String>,
}

#[derive(Serialize)]
struct Results<'a> {
    scenario: &'a str,
    file: &'a str,
    cases: Vec<&'a passage::CaseResult>,
    files: Vec<Files>,
}

fn trajectory_csv(sc: &Scenario, run: &CaseRun) -> String {
    let r = &run.record;
    let t = &r.trajectory;
    let mut s = String::with_capacity(t.len() * 200 + 200);
    s.push_str("t_s,x_m,y_m,lat_deg,lon_deg,psi_deg,u_mps,v_mps,r_deg_s,rudder_deg,rudder_order_deg,n_rpm,xte_m,cg_outside_lane_m,hull_outside_lane_m,hull_inside_lane,land_clearance_m\n");
    for i in 0..t.len() {
        let g = sc.waterway.to_geo(waterway::Vec2::new(t.x[i], t.y[i]));
        let _ = writeln!(
            s,
            "{},{:.3},{:.3},{:.7},{:.7},{:.4},{:.4},{:.4},{:.5},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{},{:.1}",
            t.t[i],
            t.x[i],
            t.y[i],
            g.lat,
            g.lon,
            shipdyn::units::wrap_pi(t.psi[i]).to_degrees().rem_euclid(360.0),
            t.u[i],
            t.v[i],
            t.r[i].to_degrees(),
            t.rudder[i].to_degrees(),
            t.rudder_order[i].to_degrees(),
            t.n[i] * 60.0,
            r.xte[i],
            r.cg_outside[i],
            r.hull_outside[i],
            r.hull_inside[i],
            r.land_clearance[i],
        );
    }
    s
}

/// Runs the command.
pub fn run(a: OptimizeArgs) -> Result<(), Failure> {
    let loaded = passage::load::load(&a.scenario)?;
    let quick;
    let sc = if a.quick {
        quick = loaded.scenario.clone().quick();
        &quick
    } else {
        &loaded.scenario
    };
    let start_ns = match &a.start_time {
        Some(s) => time::parse_rfc3339(s).map_err(|reason| {
            Failure::Input(anyhow::anyhow!("invalid --start-time = {s:?}: {reason}"))
        })?,
        None => match loaded.start_ns {
            Some(t) => t,
            None => time::parse_rfc3339(time::DEFAULT_START)
                .map_err(|e| Failure::Run(anyhow::anyhow!(e)))?,
        },
    };
    let out_dir = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(file_stem(&sc.raw.name)));
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let threads = match a.threads {
        Some(n) if n == 0 || n > front::MAX_THREADS_PER_CORE * cores => {
            return Err(Failure::Input(anyhow::anyhow!(
                "invalid --threads = {n}: expected 1 <= threads <= {} ({} x the {cores} cores)",
                front::MAX_THREADS_PER_CORE * cores,
                front::MAX_THREADS_PER_CORE
            )))
        }
        Some(n) => n,
        None => cores,
    };
    front::output::prepare_dir("--output", &out_dir)?;
    recording::atomic::remove_stale(&out_dir);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the worker threads")
        .map_err(Failure::Run)?;
    let labels: Vec<String> = sc
        .cases
        .iter()
        .flat_map(|c| {
            sc.methods
                .iter()
                .map(move |m| format!("{} {}", c.name, m.name()))
        })
        .collect();
    let budget = sc
        .methods
        .iter()
        .map(|m| sc.row_budget(*m))
        .max()
        .unwrap_or(1);
    let progress = Progress::new(labels, budget, a.quiet);
    if !a.quiet {
        eprintln!(
            "optimising {} cases x {} methods on {} threads",
            sc.cases.len(),
            sc.methods.len(),
            threads
        );
    }
    let runs = progress.run(|| {
        pool.install(|| {
            sc.run_observed(&|i| progress.row_done(i), &|i, c| progress.evaluated(i, c))
        })
    })?;
    passage::load::check_costs(&runs)?;

    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create output folder {}", out_dir.display()))
        .map_err(Failure::Run)?;
    let mut files = Vec::new();
    for (row, run) in runs.iter().enumerate() {
        let stem = case::row_stem(run);
        let csv = format!("{stem}.csv");
        write_atomic(&out_dir.join(&csv), trajectory_csv(sc, run).as_bytes())
            .map_err(Failure::Run)?;
        let mcap = if a.no_mcap {
            None
        } else {
            let name = format!("{stem}.mcap");
            case::write(sc, row, run, start_ns, &out_dir.join(&name)).map_err(Failure::Run)?;
            Some(name)
        };
        if !run.convergence.is_empty() {
            let title = format!("{} — {}", run.result.name, run.result.optimizer);
            let svg = passage::plot::convergence_svg(&title, &run.convergence);
            write_atomic(
                &out_dir.join(format!("{stem}-convergence.svg")),
                svg.as_bytes(),
            )
            .map_err(Failure::Run)?;
        }
        files.push(Files {
            case: run.result.name.clone(),
            optimizer: run.result.optimizer.clone(),
            csv,
            mcap,
        });
    }
    let results = Results {
        scenario: &sc.raw.name,
        file: &sc.file,
        cases: runs.iter().map(|r| &r.result).collect(),
        files,
    };
    let json = serde_json::to_string_pretty(&results)
        .context("serialising results")
        .map_err(Failure::Run)?;
    write_atomic(&out_dir.join("results.json"), json.as_bytes()).map_err(Failure::Run)?;

    if a.json {
        print_json(&results).map_err(Failure::Run)?;
    } else {
        crate::outln!("{} — {}", sc.raw.name, sc.raw.description);
        // Two tables of at most 80 columns: the track, then the search quality.
        let several = sc.methods.len() > 1;
        let label = |r: &passage::CaseResult| {
            if several {
                format!("{} {}", r.name, r.optimizer)
            } else {
                r.name.clone()
            }
        };
        let track: Vec<Vec<String>> = results
            .cases
            .iter()
            .map(|r| {
                vec![
                    label(r),
                    format!("{:.0}", r.cost),
                    format!("{:.1}", r.mean_abs_xte_m),
                    format!("{:.1}", r.max_abs_xte_m),
                    format!("{:.0}", r.time_outside_lane_s),
                    format!("{:.1}", r.max_hull_outside_lane_m),
                    if r.within_lane { "yes" } else { "no" }.into(),
                ]
            })
            .collect();
        print_grid_80(
            &[
                "case",
                "cost\nm s",
                "mean\n|XTE| m",
                "max\n|XTE| m",
                "out\ns",
                "hull\nout m",
                "in\nlane",
            ],
            &track,
            &[1, 2, 3, 4, 5],
        );
        let search: Vec<Vec<String>> = results
            .cases
            .iter()
            .map(|r| {
                let q = &r.quality;
                vec![
                    label(r),
                    q.best_method.clone(),
                    format!("{}/{}", q.runs_within_1pct, q.runs),
                    match q.certified {
                        Some(true) => "yes",
                        Some(false) => "no",
                        None => "-",
                    }
                    .into(),
                    r.evaluations.to_string(),
                    format!("{:.1}", r.wall_s),
                ]
            })
            .collect();
        print_grid_80(
            &[
                "case",
                "winner",
                "runs\n<= 1 %",
                "certi-\nfied",
                "evals",
                "wall\ns",
            ],
            &search,
            &[2, 4, 5],
        );
        crate::outln!("winner: the method whose run the answer came from (then polished);");
        crate::outln!("runs <= 1 %: independent runs within 1 % of the best cost; certified: no");
        crate::outln!("single or pair move of 1 or 2 grid steps improves the schedule");
        crate::outln!("results and trajectories in {}", out_dir.display());
    }
    Ok(())
}
