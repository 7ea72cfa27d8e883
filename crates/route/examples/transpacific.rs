//! The transpacific scenario (`scenarios/transpacific.toml`: Yokohama ⇄ San Francisco, the
//! fixed Uraga Suido leg to and from Nojima-zaki included) through the same library call as
//! `shiproute route`, [`route::scenario::run_scenario_observed`], printed as a table: great
//! circle vs the optimised route per case, whole voyage (leg + ocean), the leg's own share,
//! the quasi-steady DP fuel and the seed's Powell from the great circle.
//!
//! `cargo run --release -p route --example transpacific -- [--quick] [BUDGET] [DEPARTURE...]`
//!
//! `--quick` is the CLI's `--quick` (the scenario's quick budget, a lattice twice as coarse,
//! twice the time step: about 13 s on 2 busy cores); BUDGET replaces the voyage simulations per
//! Powell run (`search.max_evals`, or `search.quick_max_evals` with `--quick`); departures are
//! ISO dates or times (default the scenario's 6, 9, 22, 25 December 2008, both directions).

use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

use route::scenario::{load, run_scenario_observed, scenario_weather, CaseReport};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut quick = false;
    let mut budget = None;
    let mut departures = Vec::new();
    for a in std::env::args().skip(1) {
        if a == "--quick" {
            quick = true;
        } else if budget.is_none() && departures.is_empty() && a.parse::<usize>().is_ok() {
            budget = Some(a.parse::<usize>()?);
        } else {
            departures.push(a);
        }
    }
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/transpacific.toml");
    let mut s = load(&file)?;
    if let Some(b) = budget {
        if b == 0 {
            return Err("BUDGET must be at least 1".into());
        }
        s.search.max_evals = b;
        s.search.quick_max_evals = b;
    }
    if !departures.is_empty() {
        s.voyage.departures_utc = departures;
    }
    let t = Instant::now();
    let field = scenario_weather(&s)?;
    println!(
        "{} built in {:.2} s",
        route::scenario::weather_origin(&s),
        t.elapsed().as_secs_f64()
    );
    let walls = Mutex::new(Vec::new());
    let done = |i: usize, _: &CaseReport, wall: f64| {
        if let Ok(mut w) = walls.lock() {
            w.push((i, wall));
        }
    };
    let report = run_scenario_observed(&s, &field, None, quick, &done)?;
    let walls = walls.into_inner().unwrap_or_default();
    let wall_of = |i: usize| walls.iter().find(|w| w.0 == i).map_or(f64::NAN, |w| w.1);
    println!(
        "{:<22} {:<8} {:>7} {:>7} {:>6} {:>7} {:>7} {:>6} {:>6} {:>6} {:>6} {:>5} {:>6} {:>6}",
        "case",
        "dir",
        "GC t",
        "GC nm",
        "GC h",
        "opt t",
        "opt nm",
        "opt h",
        "save t",
        "save%",
        "leg t",
        "leg h",
        "evals",
        "wall s"
    );
    for (i, c) in report.cases.iter().enumerate() {
        let (gc, o) = (&c.great_circle, &c.optimized);
        let leg = o.fixed_leg.as_ref();
        println!(
            "{:<22} {:<8} {:>7.1} {:>7.1} {:>6.2} {:>7.1} {:>7.1} {:>6.2} {:>6.1} {:>6.2} {:>6.1} {:>5.2} {:>6} {:>6.1}",
            c.departure_utc,
            c.direction,
            gc.fuel_t,
            gc.distance_nm,
            gc.time_h,
            o.fuel_t,
            o.distance_nm,
            o.time_h,
            c.saving_t,
            c.saving_pct,
            leg.map_or(0.0, |l| l.fuel_t),
            leg.map_or(0.0, |l| l.time_h),
            c.evaluations,
            wall_of(i),
        );
        println!(
            "  DP {:.1} t quasi-steady (ocean leg); seed Powell {:.1} t; offsets {:?} nm{}",
            c.dp_fuel_t,
            c.seed_powell.fuel_t,
            o.offsets_nm.iter().map(|x| x.round()).collect::<Vec<_>>(),
            if o.feasible { "" } else { "; INFEASIBLE" },
        );
    }
    Ok(())
}
