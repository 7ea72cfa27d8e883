//! Physics-core benchmarks: one right-hand-side evaluation, one RK4 step, and one full-scale
//! KVLCC2 35° turning circle to 360° of heading change.
//!
//! The turning circle runs at dt = 16 s, the largest step at which the advance is within
//! 0.001 Lpp of its dt → 0 limit (3.080308 L; 16 s gives 3.080447 L, 32 s gives 3.083845 L:
//! see `cargo run --release -p shipdyn --example dt_study`), and at the CLI default of 1 s.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use shipdyn::dynamics::derivatives;
use shipdyn::environment::{Calm, Conditions};
use shipdyn::integrate::step;
use shipdyn::manoeuvre::{turning_circle, TurningSettings};
use shipdyn::{Orders, Ship, ShipState};

fn bench(c: &mut Criterion) {
    let ship = Ship::load("kvlcc2", "full").expect("built-in ship");
    let u0 = ship.particulars.approach_speed;
    let n = ship.self_propulsion_rps(u0).expect("self-propulsion");
    let cond = Conditions::default();
    let s = ShipState {
        u: 6.0,
        v: -0.8,
        r: 0.004,
        psi: 0.3,
        delta: 0.4,
        n,
        ..Default::default()
    };
    c.bench_function("rhs_evaluation", |b| {
        b.iter(|| {
            let s = black_box(&s);
            derivatives(black_box(&ship), &cond, s.psi, s.velocity(), &s.actuators())
        })
    });
    let orders = Orders { rudder: 0.4, n };
    c.bench_function("rk4_step", |b| {
        b.iter(|| step(black_box(&ship), &Calm, black_box(&s), &orders, 1.0))
    });
    for dt in [16.0, 1.0] {
        let settings = TurningSettings::new(35f64.to_radians(), dt);
        c.bench_function(&format!("turning_circle_35deg_360deg_dt{dt}s"), |b| {
            b.iter(|| turning_circle(black_box(&ship), &Calm, &settings).expect("turn"))
        });
    }

    // What `shiproute.turning_circle("kvlcc2", 35, "stbd", scale="model")` costs in the library,
    // next to the bare turn at the same (default) step: the report without the IMO check must
    // cost about what the turn costs; with `imo: true` it runs the seven calm-water manoeuvres.
    let model = Ship::load("kvlcc2", "model").expect("built-in ship");
    let dt = front::report::default_dt(&model);
    let bare = TurningSettings::new(35f64.to_radians(), dt);
    c.bench_function("model_turn_bare_default_dt", |b| {
        b.iter(|| turning_circle(black_box(&model), &Calm, &bare).expect("turn"))
    });
    for imo in [false, true] {
        let req = front::report::TurningRequest {
            imo,
            ..Default::default()
        };
        c.bench_function(&format!("model_turn_report_imo_{imo}"), |b| {
            b.iter(|| front::report::turning(black_box(&model), &Calm, &req).expect("report"))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
