//! Beam-search check: every case of a scenario with several beam widths and tails, each
//! followed by the lattice polish; prints cost, evaluation equivalents and wall time.
use std::path::Path;
use std::time::Instant;

use optim::{BeamSearch, Bounds, Grid, LatticePolish, StagedCache, Tail};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "scenarios/bosporus.toml".into());
    let widths: Vec<usize> = args
        .next()
        .unwrap_or_else(|| "1,4,16".into())
        .split(',')
        .filter_map(|s| s.parse().ok())
        .collect();
    let tails: Vec<Tail> = match args.next().as_deref() {
        Some("both") => vec![Tail::Both],
        Some("all") => vec![Tail::Policy, Tail::Both],
        _ => vec![Tail::Policy],
    };
    let polish: usize = args.next().map_or(10_000, |s| s.parse().unwrap_or(10_000));
    let sc = passage::Scenario::load(Path::new(&path))?;
    let lattice = sc.raw.control.lattice_deg;
    for case in &sc.cases {
        let p = sc.passage(case);
        let n = p.orders();
        let max = case.rudder_max_deg;
        let g = Grid::new(&Bounds::uniform(n, -max, max)?, lattice)?;
        let pilot = p.pilot_start(lattice, max);
        let pol = BeamSearch {
            width: 1,
            tail: Tail::Policy,
            max_evals: 1,
            ..BeamSearch::default()
        }
        .minimize(&p, &g, &[])?;
        println!(
            "{:<14} pilot {:>9.1} policy {:>9.1}",
            case.name,
            p.cost(&pilot),
            pol.f
        );
        for &w in &widths {
            for tail in tails.iter().copied() {
                let t0 = Instant::now();
                let b = BeamSearch {
                    width: w,
                    tail,
                    max_evals: 1_000_000,
                    ..BeamSearch::default()
                }
                .minimize(&p, &g, std::slice::from_ref(&pilot))?;
                let cache = StagedCache::new(&p, 64);
                let pol = LatticePolish {
                    max_evals: polish,
                    parallel: true,
                }
                .minimize(|x: &[f64]| cache.cost(x), &b.x, &g)?;
                println!(
                    "   w {:>3} {:<9} beam {:>9.1} ({:>6} ev)  polish {:>9.1} ({:>6} ev, cert {})  {:>6.2}s",
                    w,
                    format!("{tail:?}"),
                    b.f,
                    b.evaluations,
                    pol.f,
                    pol.evaluations,
                    pol.certified,
                    t0.elapsed().as_secs_f64()
                );
            }
        }
    }
    Ok(())
}
