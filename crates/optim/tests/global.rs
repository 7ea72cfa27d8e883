//! The global lattice searches on a multimodal test function with a known optimum: CMA-ES
//! (IPOP), the lattice polish certificate, iterated local search and the portfolio, and their
//! bit-identical results for 1 and 2 threads; the beam search and the portfolio's beam phase on
//! a staged tracking problem whose optimum dynamic programming gives exactly.

use optim::test_functions::rastrigin;
use optim::{
    polish_neighbourhood, polish_wide_singles, BeamSearch, Bounds, CmaEs, Grid, HookeJeeves,
    IlsSettings, IteratedLocalSearch, LatticePolish, Portfolio, PortfolioResult, Sequential,
    Staged, StagedCache, Start, Tail,
};

/// Rastrigin shifted so that the optimum is at `SHIFT` (inside the box [-5, 5]).
const SHIFT: [f64; 8] = [1.0, -2.0, 0.5, 3.0, -1.5, 0.0, 2.25, -0.75];

fn shifted(x: &[f64]) -> f64 {
    let y: Vec<f64> = x.iter().zip(&SHIFT).map(|(a, s)| a - s).collect();
    rastrigin(&y)
}

fn grid() -> (Bounds, Grid) {
    let b = Bounds::uniform(8, -5.0, 5.0).unwrap();
    let g = Grid::new(&b, 0.25).unwrap();
    (b, g)
}

fn pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// The start of the portfolio tests, far from the optimum in one corner.
fn far_start() -> Start {
    Start {
        label: "far".into(),
        x: vec![-4.0; 8],
    }
}

/// Runs `p` from `start` with 1 and with 2 threads and checks that both give the same result
/// and that every trace's evaluation counts grow while its costs never rise.
fn portfolio_on_1_and_2_threads(p: &Portfolio, start: &Start, b: &Bounds) -> PortfolioResult {
    let r1 = pool(1, || p.minimize(shifted, std::slice::from_ref(start), b)).unwrap();
    let r2 = pool(2, || p.minimize(shifted, std::slice::from_ref(start), b)).unwrap();
    assert_eq!(r1, r2);
    for t in &r1.traces {
        assert!(
            t.points
                .windows(2)
                .all(|w| w[1].0 >= w[0].0 && w[1].1 <= w[0].1),
            "{t:?}"
        );
    }
    r1
}

#[test]
fn local_search_stalls_where_the_polish_reaches_the_optimum_of_a_separable_function() {
    let (b, g) = grid();
    let far = [-4.0, 4.0, -4.0, 4.0, -4.0, 4.0, -4.0, 4.0];
    let hj = HookeJeeves {
        initial_step: 0.25,
        lattice: Some(0.25),
        ..HookeJeeves::default()
    };
    let r = hj.minimize(shifted, &far, Some(&b)).unwrap();
    assert!(r.f > 50.0, "HJ should stall in a local minimum: {}", r.f);
    let p = LatticePolish::default()
        .minimize(shifted, &r.x, &g)
        .unwrap();
    // The wide single moves minimise each variable over its whole range, and a point of a
    // separable function that no single move improves is its lattice optimum: the ±1, ±2
    // moves alone stop at an integer offset (cost > 50) from it.
    assert!(p.certified);
    assert!(p.f < 1e-9, "{}", p.f);
    // From the optimum, one neighbourhood certifies it: the ±1, ±2 moves and the wide
    // singles (41 values, 36 of them beyond ±2).
    assert_eq!(polish_wide_singles(&g), 8 * 36);
    let at = LatticePolish::default()
        .minimize(shifted, &SHIFT, &g)
        .unwrap();
    assert!(at.certified && at.moves == 0);
    assert!(at.evaluations <= polish_neighbourhood(8) + polish_wide_singles(&g) + 1);
    // The certificate is honest: no single move to any value improves...
    for i in 0..8 {
        for k in 0..=40 {
            let mut y = p.x.clone();
            y[i] = -5.0 + 0.25 * k as f64;
            assert!(shifted(&y) >= p.f, "{y:?}");
        }
    }
    // ... and no pair move of 1 or 2 spacings.
    for i in 0..8 {
        for j in i..8 {
            for di in [-0.5, -0.25, 0.25, 0.5] {
                for dj in [-0.5, -0.25, 0.0, 0.25, 0.5] {
                    let mut y = p.x.clone();
                    y[i] += di;
                    if j != i {
                        y[j] += dj;
                    }
                    if b.contains(&y) {
                        assert!(shifted(&y) >= p.f, "{y:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn the_polish_swings_one_variable_across_a_barrier() {
    // x0 has a local minimum at 0 (cost 0) and the global one at 3 (cost −1), with a barrier
    // between that no move of ±1, ±2 spacings crosses; the others are a bowl at 0.
    let f = |x: &[f64]| {
        let g = (x[0] * x[0]).min((x[0] - 3.0) * (x[0] - 3.0) - 1.0);
        g + x[1..].iter().map(|v| v * v).sum::<f64>()
    };
    let (_, g) = grid();
    let p = LatticePolish::default().minimize(f, &[0.0; 8], &g).unwrap();
    assert!(p.certified);
    assert_eq!(p.x, [3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(p.f, -1.0);
    assert_eq!(p.moves, 1);
}

#[test]
fn cma_es_with_ipop_restarts_finds_the_global_optimum() {
    let (_, g) = grid();
    let cma = CmaEs {
        max_evals: 40_000,
        seed: 3,
        ..CmaEs::default()
    };
    let r = cma.minimize_lattice(shifted, None, &g).unwrap();
    assert!(r.result.f < 1e-9, "{} at {:?}", r.result.f, r.result.x);
    assert_eq!(r.result.x, SHIFT.to_vec());
    assert!(
        r.run_best.len() >= 2,
        "expected IPOP restarts: {:?}",
        r.run_best
    );
    assert!(r.result.evaluations <= 40_000);
}

#[test]
fn iterated_local_search_escapes_from_a_far_start() {
    let (_, g) = grid();
    let ils = IteratedLocalSearch {
        max_evals: 4000,
        seed: 1,
        ..IteratedLocalSearch::default()
    };
    let far = [4.0; 8];
    let (x, f, evals) = ils.minimize(shifted, &far, &g).unwrap();
    assert!(evals <= 4000);
    let hj = HookeJeeves {
        initial_step: 0.5,
        lattice: Some(0.25),
        ..HookeJeeves::default()
    };
    let local = hj.minimize(shifted, &far, Some(&Bounds::uniform(8, -5.0, 5.0).unwrap()));
    assert!(f < local.unwrap().f, "{f} {x:?}");
    // Strict acceptance is a valid setting and stays within budget; a bad one is an error.
    let strict = IteratedLocalSearch {
        settings: IlsSettings {
            accept: 0.0,
            restart_after: usize::MAX,
            ..IlsSettings::default()
        },
        ..ils.clone()
    };
    let (_, fs, es) = strict.minimize(shifted, &far, &g).unwrap();
    assert!(es <= 4000 && fs <= shifted(&far));
    for bad in [f64::NAN, -0.1, f64::INFINITY] {
        let b = IteratedLocalSearch {
            settings: IlsSettings {
                accept: bad,
                ..IlsSettings::default()
            },
            ..ils.clone()
        };
        assert!(b.minimize(shifted, &far, &g).is_err(), "accept {bad}");
    }
}

#[test]
fn portfolio_finds_the_optimum_never_loses_a_start_and_is_thread_independent() {
    let (b, _) = grid();
    let start = far_start();
    let p = Portfolio {
        max_evals: 30_000,
        seed: 9,
        lattice: 0.25,
        hj_initial_step: 0.5,
        ..Portfolio::default()
    };
    let r1 = portfolio_on_1_and_2_threads(&p, &start, &b);
    assert!(r1.f < 1e-9, "{} {:?}", r1.f, r1.runs);
    assert!(r1.certified);
    assert!(r1.evaluations <= 30_000);
    assert!(r1.runs_within_1pct >= 1);
    assert_eq!(r1.runs.len(), 1 + 2 + 1 + 1);
    assert!(r1.f <= shifted(&start.x));
    // A start that is already optimal is kept with a tiny budget.
    let opt = Start {
        label: "opt".into(),
        x: SHIFT.to_vec(),
    };
    let tiny = Portfolio {
        max_evals: 40,
        ..p.clone()
    };
    let r = tiny.minimize(shifted, &[opt], &b).unwrap();
    assert_eq!(r.f, 0.0);
    assert!(r.evaluations <= 40);
    // Bad input is an error, not a panic.
    let bad = Start {
        label: "short".into(),
        x: vec![0.0; 3],
    };
    assert!(p.minimize(shifted, &[bad], &b).is_err());
    assert!(Portfolio {
        max_evals: 0,
        ..p.clone()
    }
    .minimize(shifted, &[], &b)
    .is_err());
}

/// Several chains by successive halving, the extra kicks and the first-improvement descent:
/// thread-independent, within the budget, never worse than the start, one run per chain;
/// and the budget left after a quick polish goes back to the chain (the run spends more
/// than the polish reserve would leave).
#[test]
fn portfolio_chains_by_successive_halving() {
    let (b, _) = grid();
    let start = far_start();
    let p = Portfolio {
        max_evals: 12_000,
        seed: 5,
        lattice: 0.25,
        hj_initial_step: 0.5,
        ils_chains: 3,
        polish_reserve: 1.1,
        ils: IlsSettings {
            shift_kicks: true,
            first_improvement: true,
            ..IlsSettings::default()
        },
        ..Portfolio::default()
    };
    let r1 = portfolio_on_1_and_2_threads(&p, &start, &b);
    assert!(r1.evaluations <= 12_000);
    let (_, g) = grid();
    let reserve = (1.1 * (polish_neighbourhood(8) + polish_wide_singles(&g)) as f64) as usize;
    assert!(
        r1.evaluations >= 12_000 - reserve - reserve / 4,
        "{}",
        r1.evaluations
    );
    assert_eq!(r1.runs.iter().filter(|r| r.method == "ils").count(), 3);
    assert!(r1.f <= shifted(&start.x));
    assert!(r1.f < 1.0, "{} {:?}", r1.f, r1.runs);
}

/// The elite pool with path relinking or stage-boundary crossover rounds, restarts on stall
/// and the wide neighbourhood: every combination is bit-identical for 1 and 2 threads, stays
/// within budget, is never worse than its start, changes the search (not a no-op) and still
/// reaches the optimum of the shifted Rastrigin function; a relink fraction outside [0, 1]
/// is refused.
#[test]
fn portfolio_relinking_crossover_stall_and_wide_moves() {
    let (b, _) = grid();
    let start = Start {
        label: "far".into(),
        x: vec![-4.0; 8],
    };
    let base = Portfolio {
        max_evals: 8_000,
        seed: 9,
        lattice: 0.25,
        hj_initial_step: 0.5,
        ..Portfolio::default()
    };
    let plain = Portfolio {
        max_evals: 2_500,
        ..base.clone()
    }
    .minimize(shifted, std::slice::from_ref(&start), &b)
    .unwrap();
    assert!(plain.f > 0.0, "{}", plain.f);
    let variants = [
        (6, false, 0, false),
        (6, true, 0, false),
        (4, true, 1_500, false),
        (0, false, 300, true),
        (8, false, 800, true),
    ];
    for (elite, crossover, stall, wide) in variants {
        let p = Portfolio {
            elite_size: elite,
            relink_rounds: 3,
            relink_fraction: 0.3,
            ils: IlsSettings {
                crossover,
                stall_evals: stall,
                wide_moves: wide,
                restart_after: 10,
                ..IlsSettings::default()
            },
            ..base.clone()
        };
        let what = format!("elite {elite} crossover {crossover} stall {stall} wide {wide}");
        let r1 = pool(1, || p.minimize(shifted, std::slice::from_ref(&start), &b)).unwrap();
        let r2 = pool(2, || p.minimize(shifted, std::slice::from_ref(&start), &b)).unwrap();
        assert_eq!(r1, r2, "{what}");
        assert!(r1.evaluations <= 8_000, "{what}: {}", r1.evaluations);
        assert!(r1.f <= shifted(&start.x), "{what}");
        assert_eq!(r1.f, shifted(&r1.x), "{what}");
        assert!(r1.f < 1.0, "{what}: {} {:?}", r1.f, r1.runs);
        // On a budget too short to reach the optimum the setting changes the search.
        let short = Portfolio {
            max_evals: 2_500,
            ..p.clone()
        };
        let rs = short
            .minimize(shifted, std::slice::from_ref(&start), &b)
            .unwrap();
        assert!(
            rs.evaluations <= 2_500 && rs.f <= shifted(&start.x),
            "{what}"
        );
        assert_ne!(rs.runs, plain.runs, "{what} is the plain portfolio");
    }
    assert!(Portfolio {
        elite_size: 4,
        relink_fraction: 1.5,
        ..base.clone()
    }
    .minimize(shifted, std::slice::from_ref(&start), &b)
    .is_err());
}

/// A double integrator tracking a target path, one acceleration per stage on the lattice
/// -3..=3: cost Σ_k (position_k − target_k)². Positions stay integral, so dynamic programming
/// over (position, velocity) gives the exact optimum over all 7^14 schedules.
struct Track;
const TARGET: [f64; 14] = [
    0.0, 2.0, 5.0, 7.0, 8.0, 8.0, 6.0, 3.0, 1.0, 0.0, 0.0, 2.0, 5.0, 6.0,
];
impl Staged for Track {
    type Checkpoint = (f64, f64, f64);
    fn stages(&self) -> usize {
        TARGET.len()
    }
    fn initial(&self) -> (f64, f64, f64) {
        (0.0, 0.0, 0.0)
    }
    fn advance(&self, cp: &mut (f64, f64, f64), k: usize, x: &[f64]) -> bool {
        cp.1 += x[k];
        cp.0 += cp.1;
        cp.2 += (cp.0 - TARGET[k]).powi(2);
        true
    }
    fn finish(&self, cp: &(f64, f64, f64)) -> f64 {
        cp.2
    }
    fn lower_bound(&self, cp: &(f64, f64, f64)) -> f64 {
        cp.2
    }
}
impl Sequential for Track {
    fn policies(&self) -> usize {
        2
    }
    /// Two PD laws toward the next target point (a stiff and a soft one).
    fn base_decision(&self, cp: &(f64, f64, f64), k: usize, policy: usize) -> f64 {
        let (kp, kd) = [(0.8, 1.0), (0.3, 0.5)][policy];
        kp * (TARGET[k] - cp.0) - kd * cp.1
    }
}

fn track_optimum() -> f64 {
    use std::collections::HashMap;
    let mut layer: HashMap<(i64, i64), f64> = HashMap::from([((0, 0), 0.0)]);
    for &t in &TARGET {
        let mut next: HashMap<(i64, i64), f64> = HashMap::new();
        for (&(p, v), &c) in &layer {
            for a in -3..=3 {
                let (np, nv) = (p + v + a, v + a);
                let e = next.entry((np, nv)).or_insert(f64::INFINITY);
                *e = e.min(c + (np as f64 - t).powi(2));
            }
        }
        layer = next;
    }
    layer.values().copied().fold(f64::INFINITY, f64::min)
}

#[test]
fn beam_search_and_the_portfolio_beam_phase_on_a_staged_problem() {
    let b = Bounds::uniform(TARGET.len(), -3.0, 3.0).unwrap();
    let g = Grid::new(&b, 1.0).unwrap();
    let opt = track_optimum();
    // The width that fits a budget does fit it, and is the widest that does.
    let w = BeamSearch::width_for(&g, 5_000, Tail::Both, 1_000);
    assert!(w > 1 && w < 1_000);
    assert!(BeamSearch::cost_estimate(&g, w, Tail::Both) <= 5_000);
    assert!(BeamSearch::cost_estimate(&g, w + 1, Tail::Both) > 5_000);
    assert_eq!(BeamSearch::width_for(&g, 5_000, Tail::Both, 3), 3);
    let beam = BeamSearch {
        width: w,
        max_evals: 5_000,
        ..BeamSearch::default()
    };
    let r = beam.minimize(&Track, &g, &[]).unwrap();
    assert!(
        r.evaluations <= 5_000 && r.stages_fixed == TARGET.len(),
        "{r:?}"
    );
    assert_eq!(r.f, Track.cost_plain(&r.x));
    assert!(r.f <= opt * 1.2 + 1e-9, "beam {} vs optimum {opt}", r.f);

    let zero = Start {
        label: "zero".into(),
        x: vec![0.0; TARGET.len()],
    };
    let p = Portfolio {
        max_evals: 20_000,
        seed: 4,
        hj_initial_step: 1.0,
        random_starts: 2,
        cma_runs: 1,
        ..Portfolio::default()
    };
    let run = |threads| {
        pool(threads, || {
            let cache = StagedCache::new(&Track, 32);
            p.minimize_sequential(
                |x: &[f64]| cache.cost(x),
                &Track,
                std::slice::from_ref(&zero),
                &b,
            )
        })
        .unwrap()
    };
    let (r1, r2) = (run(1), run(2));
    assert_eq!(r1, r2);
    // Bounded evaluations in the chains' descents and the polish: the same result, less work.
    for threads in [1, 2] {
        let cache = StagedCache::new(&Track, 32);
        let rb = pool(threads, || {
            p.minimize_sequential_bounded(
                |x: &[f64]| cache.cost(x),
                |x: &[f64], bound: f64| cache.cost_below(x, bound),
                &Track,
                std::slice::from_ref(&zero),
                &b,
            )
        })
        .unwrap();
        assert_eq!(rb, r1, "{threads} threads");
        assert!(cache.stats().stopped_at_bound > 0, "{:?}", cache.stats());
    }
    assert!(r1.evaluations <= 20_000);
    assert_eq!(r1.f, Track.cost_plain(&r1.x));
    assert!(
        (r1.f - opt).abs() < 1e-9,
        "portfolio {} vs optimum {opt}",
        r1.f
    );
    // One beam per policy, first among the runs, each charged its evaluation equivalents.
    let beams: Vec<_> = r1.runs.iter().filter(|r| r.method == "beam").collect();
    assert_eq!(beams.len(), 2);
    assert_eq!(
        (r1.runs[0].start.as_str(), r1.runs[1].start.as_str()),
        ("beam:0", "beam:1")
    );
    assert!(beams
        .iter()
        .all(|r| r.evaluations > 0 && r.f <= Track.cost_plain(&zero.x)));
    assert!(r1.traces.iter().any(|t| t.method == "beam"));
    // Without beams the same settings are the plain portfolio.
    let plain = Portfolio {
        beam_fraction: 0.0,
        ..p.clone()
    };
    let cache = StagedCache::new(&Track, 32);
    let rp = plain
        .minimize_sequential(
            |x: &[f64]| cache.cost(x),
            &Track,
            std::slice::from_ref(&zero),
            &b,
        )
        .unwrap();
    let rq = plain.minimize(
        |x: &[f64]| Track.cost_plain(x),
        std::slice::from_ref(&zero),
        &b,
    );
    assert_eq!(rp, rq.unwrap());
    assert!(Portfolio {
        beam_fraction: 1.5,
        ..p.clone()
    }
    .minimize_sequential(|x: &[f64]| cache.cost(x), &Track, &[], &b)
    .is_err());
}
