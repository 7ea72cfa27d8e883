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
    for (case, turn) in sc.cases.iter().flat_map(|c| [(c, false), (c, true)]) {
        let mut p = sc.passage(case);
        if turn {
            p.turn_model = Some(p.turn_model(case.rudder_max_deg, 120.0));
        }
        let n = p.orders();
        let max = case.rudder_max_deg;
        let grid = Grid::new(&Bounds::uniform(n, -max, max).unwrap(), 5.0).unwrap();
        let pilot = p.pilot_start(5.0, max);
        let fp = p.cost(&pilot);
        let rankings = if turn {
            vec![(Ranking::Estimate, 0.0), (Ranking::Partial, 0.5)]
        } else {
            vec![(Ranking::Partial, 0.0), (Ranking::Incumbent, 0.0)]
        };
        for (ranking, estimate_share) in rankings {
            let sb = StateBeam {
                max_evals: 400,
                cell_scale: 5.0,
                ranking,
                estimate_share,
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
    // Bounded evaluations (a rejected trial stops at the cost it has to beat) change the work,
    // not the result: the same runs, traces and point, for 1 and 2 threads.
    for k in [1, 2] {
        let cache = StagedCache::new(&p, 64);
        let rb = in_pool(k, || {
            pf.minimize_sequential_bounded(
                |x: &[f64]| cache.cost(x),
                |x: &[f64], bound: f64| cache.cost_below(x, bound),
                &p,
                &starts,
                &b,
            )
            .unwrap()
        });
        assert_eq!(rb, r1, "{k} threads");
        let st = cache.stats();
        assert!(st.stopped_at_bound > 0, "{st:?}");
    }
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

/// The lane-aware cost-to-go (`TurnModel`): the ship's own hard-over yaw rate, nothing on the
/// centre line of the straight lead-in, a parallel offset steered back (less than the
/// straight-course estimate, which keeps the offset, and no faster than the yaw lag allows),
/// and a ship heading off the lane charged more than one heading along it.
#[test]
fn turning_cost_to_go_follows_the_lane_at_the_ships_turn_rate() {
    let sc = small();
    let case = &sc.cases[0];
    let mut p = sc.passage(case);
    let m = p.turn_model(case.rudder_max_deg, 30.0);
    // The largest yaw rate of a 600 s hard-over turn, recomputed from the integrator.
    let mut s = p.init;
    let mut peak = 0.0f64;
    let orders = shipdyn::Orders {
        rudder: case.rudder_max_deg.to_radians(),
        n: p.n,
    };
    for _ in 0..300 {
        s = shipdyn::integrate::step(p.ship, &p.env, &s, &orders, p.dt);
        peak = peak.max(s.r.abs());
    }
    assert_eq!(m.max_rate, peak);
    // A VLCC at 10 kn: a steady turn of a few ship lengths' radius, built up over about a
    // minute (the rudder alone needs 15 s to go hard over).
    let radius = p.init.u / m.max_rate;
    assert!(radius > 320.0 && radius < 2000.0, "radius {radius} m");
    assert!(m.lag_s > 15.0 && m.lag_s < 200.0, "{m:?}");
    p.turn_model = Some(m);
    // On the centre line, on course, in the 840 m straight lead-in (the aim point 640 m ahead
    // stays on the first segment for 30 s): nothing to come.
    let on = p.cost_to_go(&p.initial());
    assert!(on.abs() < 1.0, "{on}");
    // 20 m to starboard, parallel: the straight-course estimate keeps the offset (20 m × 30 s);
    // the model turns back, but the yaw lag lets it close only a little of it in 30 s.
    let d = 20.0;
    let psi = p.init.psi;
    let mut off = p.clone();
    off.init.x -= d * psi.sin();
    off.init.y += d * psi.cos();
    off.cost_to_go_s = 30.0;
    let straight = {
        let mut q = off.clone();
        q.turn_model = None;
        q.cost_to_go(&q.initial())
    };
    assert!((straight - d * 30.0).abs() < 1e-6, "{straight}");
    let turning = off.cost_to_go(&off.initial());
    assert!(
        turning < straight && turning > 0.9 * straight,
        "{turning} vs {straight}"
    );
    // Over 150 s (still in the lead-in) it keeps closing the offset, slowly (the pursuit
    // aims 640 m ahead and turns with a one-minute lag).
    off.turn_model = Some(p.turn_model(case.rudder_max_deg, 150.0));
    let long = off.cost_to_go(&off.initial());
    assert!(long < 0.99 * d * 150.0 && long > 0.8 * d * 150.0, "{long}");
    // Heading 10° off the lane (away from it) costs more than heading along it from the same
    // offset.
    let mut away = off.clone();
    away.init.psi = psi + 10f64.to_radians();
    let a = away.cost_to_go(&away.initial());
    assert!(a > 1.2 * long, "{a} vs {long}");
    // The state beam's `horizon` (in holds of 30 s) replaces either model's own.
    let cp = away.initial();
    assert_eq!(away.cost_to_go_over(&cp, 5.0).to_bits(), a.to_bits());
    assert!(away.cost_to_go_over(&cp, 1.0) < a);
    away.turn_model = None;
    away.cost_to_go_s = 60.0;
    assert_eq!(
        away.cost_to_go_over(&cp, 2.0).to_bits(),
        away.cost_to_go(&cp).to_bits()
    );
}
