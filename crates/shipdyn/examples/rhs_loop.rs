//! Evaluates the right-hand side (or one RK4 step) N times, for `valgrind --tool=callgrind`
//! instruction counts and a rough time:
//! `cargo run --release -p shipdyn --example rhs_loop -- 1000000
//! [rhs|step|stepwx|lanesK|steplanesK] [ship] [scale]`, K = 1, 2, 4, 8 or 16: `stepwx` is
//! `step` in wind, waves and a current (the Bosporus "moderate" condition); `lanesK`
//! evaluates the same right-hand sides K at a time through `shipdyn::lanes::derivatives_lanes`
//! (N counts lane evaluations), `steplanesK` K RK4 steps at a time through `step_lanes`;
//! `turns` N turning circles one by one (rudder ±10…35°, 0.6…1.2 × the approach speed,
//! dt = L/V/40, a fixed pseudo-random sample), `turnsK` the same K in lockstep through
//! `manoeuvre::turning_circles_lanes`. Instructions per evaluation: run under callgrind at two
//! N and divide the difference.
use std::hint::black_box;

use shipdyn::dynamics::derivatives;
use shipdyn::environment::{Calm, Conditions, Uniform};
use shipdyn::integrate::{step, step_memo, StepMemo};
use shipdyn::lanes::{derivatives_lanes, step_lanes};
use shipdyn::{Actuators, BodyVelocity, Orders, Ship, ShipState};

fn main() -> Result<(), shipdyn::Error> {
    let args: Vec<String> = std::env::args().collect();
    let n_evals: usize = args
        .get(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let what = args.get(2).map(String::as_str).unwrap_or("rhs");
    let ship = Ship::load(
        args.get(3).map(String::as_str).unwrap_or("kvlcc2"),
        args.get(4).map(String::as_str).unwrap_or("full"),
    )?;
    let u0 = ship.particulars.approach_speed;
    let n = ship.self_propulsion_rps(u0)?;
    let cond = Conditions::default();
    let l = ship.particulars.lpp;
    let mut acc = 0.0;
    let t0 = std::time::Instant::now();
    match what {
        "step" => {
            let (mut s, orders, dt) = steady_turn(&ship, n);
            for _ in 0..n_evals {
                let next = step(black_box(&ship), &Calm, black_box(&s), &orders, dt);
                acc += next.r;
                s = ShipState { t: 0.0, ..next };
            }
        }
        "stepwx" => {
            // The same steady turn in the Bosporus "moderate" condition (wind 20 kn and waves
            // 1 m from 225°, current 3 kn toward 180°), one memo carried along the trajectory
            // as the passage objective does.
            let wx = Uniform(Conditions::from_user_units(
                3.0, 180.0, 20.0, 225.0, 1.0, 225.0,
            )?);
            let (mut s, orders, dt) = steady_turn(&ship, n);
            let mut memo = StepMemo::default();
            for _ in 0..n_evals {
                let next = step_memo(black_box(&ship), &wx, black_box(&s), &orders, dt, &mut memo);
                acc += next.r;
                s = ShipState { t: 0.0, ..next };
            }
        }
        "lanes1" => acc = lanes::<1>(&ship, &cond, n, n_evals),
        "lanes2" => acc = lanes::<2>(&ship, &cond, n, n_evals),
        "lanes4" => acc = lanes::<4>(&ship, &cond, n, n_evals),
        "lanes8" => acc = lanes::<8>(&ship, &cond, n, n_evals),
        "lanes16" => acc = lanes::<16>(&ship, &cond, n, n_evals),
        "steplanes1" => acc = step_lanes_loop::<1>(&ship, n, n_evals),
        "steplanes2" => acc = step_lanes_loop::<2>(&ship, n, n_evals),
        "steplanes4" => acc = step_lanes_loop::<4>(&ship, n, n_evals),
        "steplanes8" => acc = step_lanes_loop::<8>(&ship, n, n_evals),
        "steplanes16" => acc = step_lanes_loop::<16>(&ship, n, n_evals),
        "turns" => acc = turns::<0>(&ship, n_evals),
        "turns1" => acc = turns::<1>(&ship, n_evals),
        "turns2" => acc = turns::<2>(&ship, n_evals),
        "turns4" => acc = turns::<4>(&ship, n_evals),
        "turns8" => acc = turns::<8>(&ship, n_evals),
        "turns16" => acc = turns::<16>(&ship, n_evals),
        _ => {
            for k in 0..n_evals {
                let v = -0.1 * u0 + 1e-9 * k as f64;
                // Every input through black_box: nothing (sin/cos of ψ and δ included) may be
                // hoisted; a new rudder angle every call (sin δ, cos δ computed each time, the
                // worst case of an RK4 stage).
                let d = derivatives(
                    black_box(&ship),
                    black_box(&cond),
                    black_box(0.3),
                    BodyVelocity::new(black_box(0.8 * u0), v, black_box(0.3 * u0 / l)),
                    &Actuators::new(black_box(0.4), black_box(n)),
                );
                acc += d.r;
            }
        }
    }
    let el = t0.elapsed().as_secs_f64();
    println!(
        "{n_evals} x {what}, {:.1} ns each (checksum {acc:e})",
        el / n_evals as f64 * 1e9
    );
    Ok(())
}

/// A steady turn (the rudder resting at its 35° order, as in most steps of a manoeuvre): the
/// state, the orders and the step L/V/40 of the `step` and `stepwx` loops.
fn steady_turn(ship: &Ship, n: f64) -> (ShipState, Orders, f64) {
    let u0 = ship.particulars.approach_speed;
    let s = ShipState {
        u: 0.8 * u0,
        v: -0.1 * u0,
        r: 0.3 * u0 / ship.particulars.lpp,
        delta: 0.61,
        n,
        ..Default::default()
    };
    (s, Orders { rudder: 0.61, n }, ship.l_over_v() / 40.0)
}

/// The `rhs` loop's evaluations, `K` lanes per call (lane i of call k is evaluation k K + i).
fn lanes<const K: usize>(ship: &Ship, cond: &Conditions, n: f64, n_evals: usize) -> f64 {
    let u0 = ship.particulars.approach_speed;
    let l = ship.particulars.lpp;
    let conds = [*cond; K];
    let mut acc = 0.0;
    for k in 0..n_evals / K {
        let vel: [BodyVelocity; K] = std::array::from_fn(|i| {
            let v = -0.1 * u0 + 1e-9 * (k * K + i) as f64;
            BodyVelocity::new(black_box(0.8 * u0), v, black_box(0.3 * u0 / l))
        });
        let act: [Actuators; K] =
            std::array::from_fn(|_| Actuators::new(black_box(0.4), black_box(n)));
        let d = derivatives_lanes(
            black_box(ship),
            black_box(&conds),
            &[black_box(0.3); K],
            &vel,
            &act,
        );
        acc += d.iter().map(|d| d.r).sum::<f64>();
    }
    acc
}

/// The `step` loop, `K` steady-turn trajectories in lockstep (N counts lane steps).
fn step_lanes_loop<const K: usize>(ship: &Ship, n: f64, n_evals: usize) -> f64 {
    let u0 = ship.particulars.approach_speed;
    let l = ship.particulars.lpp;
    let mut s: [ShipState; K] = std::array::from_fn(|i| ShipState {
        u: 0.8 * u0,
        v: -0.1 * u0 * (1.0 + 1e-3 * i as f64),
        r: 0.3 * u0 / l,
        delta: 0.61,
        n,
        ..Default::default()
    });
    let orders = [Orders { rudder: 0.61, n }; K];
    let dt = ship.l_over_v() / 40.0;
    let mut acc = 0.0;
    for _ in 0..n_evals / K {
        let next = step_lanes(black_box(ship), &Calm, black_box(&s), &orders, dt);
        acc += next.iter().map(|s| s.r).sum::<f64>();
        s = next.map(|x| ShipState { t: 0.0, ..x });
    }
    acc
}

/// `n_turns` turning circles, one at a time (`K` = 0) or `K` in lockstep; returns a checksum.
fn turns<const K: usize>(ship: &Ship, n_turns: usize) -> f64 {
    use shipdyn::manoeuvre::{turning_circle, turning_circles_lanes, TurningSettings};
    let mut x = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let dt = ship.l_over_v() / 40.0;
    let settings: Vec<TurningSettings> = (0..n_turns)
        .map(|_| {
            let side = if next() < 0.5 { -1.0 } else { 1.0 };
            let mut s = TurningSettings::new((side * (10.0 + 25.0 * next())).to_radians(), dt);
            s.speed = Some((0.6 + 0.6 * next()) * ship.particulars.approach_speed);
            s
        })
        .collect();
    let results = if K == 0 {
        settings
            .iter()
            .map(|s| turning_circle(ship, &Calm, s))
            .collect()
    } else {
        turning_circles_lanes::<Calm, K>(ship, &Calm, &settings)
    };
    results
        .iter()
        .map(|r| r.as_ref().expect("turn").steady_diameter)
        .sum()
}
