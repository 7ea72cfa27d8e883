//! The passage's state features (the cells of `optim::StateBeam`) and a state beam over the
//! small scenario's cases: the features are the ship's own numbers in cell units, the beam's
//! cost is the plain cost of its schedule, never worse than the pilot start, and the same on 1
//! and 2 threads; the portfolio with a state-beam share stays within its budget.

use std::path::Path;

use optim::{Bounds, Grid, Portfolio, Ranking, Sequential, Staged, StagedCache, Start, StateBeam};
use passage::objective::STATE_CELLS;
use passage::Scenario;

fn small() -> Scenario {
    Scenario::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/bosporus_small.toml"
    )))
    .unwrap()
}

fn in_pool<T: Send>(k: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(k)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn state_features_are_the_ship_state_in_cell_units() {
    let sc = small();
    let p = sc.passage(&sc.cases[0]);
    assert_eq!(p.features(), STATE_CELLS.len());
    let mut f = [f64::NAN; 7];
    let cp = p.initial();
    p.state_features(&cp, &mut f);
    let s = *cp.state();
    let pos = p.lane.locate(waterway::Vec2::new(
        s.x + p.ship.particulars.xg * s.psi.cos(),
        s.y + p.ship.particulars.xg * s.psi.sin(),
    ));
    // The centre of gravity starts on the centre line, on its course, at speed, rudder 0.
    assert!((f[0] - pos.chainage / 20.0).abs() < 1e-12, "{f:?}");
    assert!(f[1].abs() < 1e-6, "{f:?}");
    assert!((f[2] - s.psi.to_degrees()).abs() < 1e-12);
    assert_eq!((f[3], f[4], f[6]), (0.0, 0.0, 0.0));
    assert!((f[5] * 0.1 - s.u).abs() < 1e-12 && s.u > 5.0, "{f:?}");
    // After two holds hard to starboard the ship is to starboard, turning and swaying.
    let x = vec![35.0; p.orders()];
    let mut cp = p.initial();
    assert!(p.advance(&mut cp, 0, &x) && p.advance(&mut cp, 1, &x));
    p.state_features(&cp, &mut f);
    assert!(f[3] > 1.0, "yaw rate {} cells", f[3]);
    assert!(
        (f[6] - 7.0).abs() < 1e-9,
        "rudder at 35 deg = 7 cells: {f:?}"
    );
    assert!(f[1] > 0.0 && f[2] > s.psi.to_degrees(), "{f:?}");
    assert_eq!(p.partial_cost(&cp), p.finish(&cp));
    assert!(p.cost_to_go(&cp) > 0.0);
}

#[test]
fn state_beam_is_exact_on_its_schedule_and_thread_independent() {
    let sc = small();
    for case in &sc.cases {
        let p = sc.passage(case);
        let n = p.orders();
        let max = case.rudder_max_deg;
        let grid = Grid::new(&Bounds::uniform(n, -max, max).unwrap(), 5.0).unwrap();
        let pilot = p.pilot_start(5.0, max);
        let fp = p.cost(&pilot);
        for ranking in [Ranking::Partial, Ranking::Incumbent] {
            let sb = StateBeam {
                max_evals: 400,
                cell_scale: 5.0,
                ranking,
                ..StateBeam::default()
            };
            let r1 = in_pool(1, || {
                sb.minimize(&p, &grid, std::slice::from_ref(&pilot))
                    .unwrap()
            });
            let r2 = in_pool(2, || {
                sb.minimize(&p, &grid, std::slice::from_ref(&pilot))
                    .unwrap()
            });
            assert_eq!(r1, r2);
            assert!(r1.cells > 0 && r1.evaluations <= 400, "{r1:?}");
            assert_eq!(r1.f.to_bits(), p.cost(&r1.x).to_bits());
            assert!(r1.f <= fp, "{} > pilot {fp}", r1.f);
            assert!(r1.x.iter().all(|v| v.abs() <= max && v % 5.0 == 0.0));
        }
    }
}

#[test]
fn portfolio_with_a_state_beam_share_keeps_its_budget() {
    let sc = small();
    let case = &sc.cases[0];
    let p = sc.passage(case);
    let n = p.orders();
    let b = Bounds::uniform(n, -35.0, 35.0).unwrap();
    let starts = [Start {
        label: "pilot".into(),
        x: p.pilot_start(5.0, 35.0),
    }];
    let pf = Portfolio {
        max_evals: 2_000,
        seed: 3,
        lattice: 5.0,
        hj_initial_step: 10.0,
        state_beam_fraction: 0.2,
        state_beam: StateBeam {
            cell_scale: 5.0,
            ..StateBeam::default()
        },
        ..Portfolio::default()
    };
    let run = |k| {
        in_pool(k, || {
            let cache = StagedCache::new(&p, 64);
            pf.minimize_sequential(|x: &[f64]| cache.cost(x), &p, &starts, &b)
                .unwrap()
        })
    };
    let (r1, r2) = (run(1), run(2));
    assert_eq!((r1.f.to_bits(), &r1.x), (r2.f.to_bits(), &r2.x));
    assert!(r1.evaluations <= 2_000, "{}", r1.evaluations);
    let sb = r1
        .runs
        .iter()
        .find(|r| r.method == "state-beam")
        .expect("a state-beam run");
    assert!(sb.evaluations > 0 && sb.evaluations <= 400, "{sb:?}");
    assert!(r1.f <= sb.f);
    assert_eq!(sb.f.to_bits(), p.cost(&sb.x).to_bits());
    // beam_fraction + state_beam_fraction above 1 is refused.
    let bad = Portfolio {
        state_beam_fraction: 0.9,
        ..pf.clone()
    };
    assert!(bad
        .minimize_sequential(|x: &[f64]| p.cost(x), &p, &starts, &b)
        .is_err());
}
