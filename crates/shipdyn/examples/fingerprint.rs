//! Prints a bit-exact fingerprint of the physics (for checking that a refactor or an
//! optimisation changes no result): the right-hand side on a grid of states and conditions,
//! and 35° turning circles and 20/20 zigzags, for every built-in ship at every scale.
//! `cargo run --release -p shipdyn --example fingerprint` before and after; the lines must agree.
use shipdyn::environment::{Calm, Conditions, Uniform};
use shipdyn::integrate::state_derivative;
use shipdyn::manoeuvre::{turning_circle, zigzag, TurningSettings, ZigzagSettings};
use shipdyn::{ShipFile, ShipState};

/// FNV-1a over the bits of `xs`.
fn mix(h: &mut u64, xs: &[f64]) {
    for x in xs {
        for b in x.to_bits().to_le_bytes() {
            *h ^= b as u64;
            *h = h.wrapping_mul(0x100_0000_01b3);
        }
    }
}

fn main() -> Result<(), shipdyn::Error> {
    let envs = [
        Conditions::default(),
        Conditions::from_user_units(1.5, 40.0, 25.0, 300.0, 2.0, 200.0)?,
    ];
    for name in shipdyn::ship::built_in_names() {
        let file = ShipFile::built_in(name)?;
        for scale in file.scale_names() {
            let ship = file.build(scale)?;
            let u0 = ship.particulars.approach_speed;
            let n0 = ship.self_propulsion_rps(u0)?;
            let mut h = 0xcbf2_9ce4_8422_2325u64;
            for c in &envs {
                for iu in -2..=6 {
                    for iv in -3..=3 {
                        for ir in -3..=3 {
                            for id in -2..=2 {
                                let s = ShipState {
                                    psi: 0.1 * iu as f64,
                                    u: u0 * iu as f64 / 4.0,
                                    v: 0.1 * u0 * iv as f64,
                                    r: 0.3 * u0 / ship.particulars.lpp * ir as f64,
                                    delta: 0.3 * id as f64,
                                    n: n0 * (1.0 + 0.2 * id as f64),
                                    ..Default::default()
                                };
                                let d = state_derivative(&ship, &Uniform(*c), &s);
                                mix(&mut h, &[d.x, d.y, d.psi, d.u, d.v, d.r]);
                            }
                        }
                    }
                }
            }
            let dt = ship.l_over_v() / 40.0;
            for side in [1.0, -1.0] {
                let t = turning_circle(&ship, &Calm, &TurningSettings::new(side * 0.61, dt))?;
                let tr = &t.trajectory;
                for i in 0..tr.len() {
                    let s = tr.state(i);
                    mix(&mut h, &[s.t, s.x, s.y, s.psi, s.u, s.v, s.r, s.delta, s.n]);
                }
                let a = 20f64.to_radians();
                let z = zigzag(&ship, &Calm, &ZigzagSettings::new(a, a, side > 0.0, dt))?;
                mix(&mut h, &z.overshoots);
            }
            println!("{name} {scale}: {h:016x}");
        }
    }
    Ok(())
}
