//! The default manoeuvre step (`front::report::default_dt`) is chosen by accuracy: for every
//! built-in ship and particular set, the 35° turning indices (advance and transfer at 90°,
//! tactical diameter) at the default step lie within 0.1 % of their dt → 0 limit
//! (Richardson extrapolation of L/V/512 and L/V/1024, RK4: error ~ dt^4). The study behind it
//! is `cargo run --release -p shiproute-front --example dt_study`: every built-in ship is
//! within 0.1 % up to L/V/2; the default, L/V/40, keeps the time series smooth for output and
//! is within 1e-6 of the limit.

use shipdyn::environment::Calm;
use shipdyn::manoeuvre::{turning_circle, TurningSettings};
use shipdyn::Ship;

fn indices(ship: &Ship, dt: f64) -> [f64; 3] {
    let max = ship.particulars.rudder_max.min(35f64.to_radians());
    let t = turning_circle(ship, &Calm, &TurningSettings::new(max, dt)).expect("turn");
    let e90 = t.event(90.0).copied().expect("90° reached");
    let e180 = t.event(180.0).copied().expect("180° reached");
    [e90.advance, e90.transfer, e180.transfer]
}

#[test]
fn default_step_is_within_a_tenth_of_a_percent_of_the_limit_for_every_built_in_ship() {
    let mut checked = 0;
    for name in front::ship::built_in_names() {
        for scale in ["full", "model"] {
            let Ok(ship) = front::ship::load(name, scale) else {
                continue;
            };
            let lv = ship.l_over_v();
            let fine = indices(&ship, lv / 1024.0);
            let half = indices(&ship, lv / 512.0);
            let dt = front::report::default_dt(&ship);
            let at_default = indices(&ship, dt);
            for (i, what) in ["advance", "transfer", "tactical diameter"]
                .iter()
                .enumerate()
            {
                let limit = fine[i] + (fine[i] - half[i]) / 15.0;
                let err = ((at_default[i] - limit) / limit).abs();
                assert!(
                    err <= 1e-3,
                    "{name} {scale}: {what} at the default dt = {dt} s is {} m, {err:.2e} off the limit {limit} m",
                    at_default[i]
                );
                // The extrapolation itself is sound: the two fine steps agree to 1e-6.
                assert!(
                    ((fine[i] - half[i]) / limit).abs() < 1e-6,
                    "{name} {scale} {what}"
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 5, "only {checked} ship/scale pairs");
}
