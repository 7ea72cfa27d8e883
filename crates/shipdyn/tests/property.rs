//! Property test over random states, for every ship file in `ships/` and every scale it has:
//! the hull, propeller and rudder forces are finite and stay inside a physical envelope, also
//! where the regressions do not apply (u → 0, u < 0, drift beyond 90°, very large r').
//!
//! States: u ∈ [−0.2 U₀, 1.2 U₀], v ∈ [−U₀, U₀] (with u ≤ 0 this reaches drift angles beyond
//! 90°), r ∈ [−2 U₀/L, 2 U₀/L] (at full speed a circle of one ship length; with u, v → 0 it is
//! r' → ∞), propeller speed n ∈ [0, 1.2 n₀] (n₀ the self-propulsion speed at U₀), rudder
//! angle within its limit; plus the corner states (everything zero, pure rotation, bollard
//! pull, straight astern, pure sway). Generator: a fixed-seed xorshift, so the test is
//! deterministic.
//!
//! Envelopes (V = √(u² + v²) + |r| L/2 is the largest water speed of any point of the hull;
//! T the draught):
//! - hull: |X|, |Y| ≤ 10 · ½ρ L T V² and |N| ≤ 10 · ½ρ L² T V². A flat plate of the hull's
//!   lateral area L T held broadside to the flow carries about 2 · ½ρ L T V² (C_D ≈ 2); the
//!   regressions extrapolated to |r'| = 2 reach about 4.5 (MMG Y) of it; 10 leaves margin
//!   and still catches the 1/U blow-up of the cubic terms (10⁴ and more at u = 10⁻³ U₀).
//! - propeller: |T| ≤ ρ D² (|n| D + |u|)², i.e. |K_T| ≤ 1 with the advance speed included
//!   (real open-water K_T at bollard pull is 0.3–0.5).
//! - rudder: |Y_R|, |X_R| ≤ 2 · ½ρ A_R · 6.13 · V_R² and |N_R| ≤ L times that, with
//!   V_R = 2 (|u| + |n| D) + V: Fujii's slope at infinite aspect ratio (6.13), a force-increase
//!   factor 1 + a_H ≤ 2, and an inflow no faster than the propeller jet (≤ |u| + 1.2 |n| D
//!   for K_T ≤ 0.5) plus the hull speed.

use shipdyn::environment::Calm;
use shipdyn::ship::built_in_names;
use shipdyn::{Ship, ShipFile};

struct XorShift(u64);

impl XorShift {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi].
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

fn check(ship: &Ship, name: &str, u: f64, v: f64, r: f64, delta: f64, n: f64) {
    let p = &ship.particulars;
    let l = p.lpp;
    let vel = shipdyn::BodyVelocity::new(u, v, r);
    let act = shipdyn::Actuators::new(delta, n);
    let b = shipdyn::dynamics::forces(ship, &Default::default(), 0.0, vel, &act);
    let what = format!("{name}: u {u:.4}, v {v:.4}, r {r:.6}, delta {delta:.3}, n {n:.4}");
    for (part, f) in [
        ("hull", b.hull),
        ("propeller", b.propeller),
        ("rudder", b.rudder),
    ] {
        assert!(
            f.x.is_finite() && f.y.is_finite() && f.n.is_finite(),
            "{what}: {part} {f:?}"
        );
    }
    let vv = (u * u + v * v).sqrt() + r.abs() * l / 2.0;
    let hull = 10.0 * 0.5 * p.rho * l * p.draft * vv * vv;
    let h = b.hull;
    assert!(
        h.x.abs() <= hull && h.y.abs() <= hull && h.n.abs() <= hull * l,
        "{what}: hull {h:?} beyond {hull:.3e}"
    );
    let d = p.prop_diameter;
    let prop = p.rho * d * d * (n.abs() * d + u.abs()).powi(2);
    assert!(
        b.propeller.x.abs() <= prop && b.prop_state.thrust.abs() <= prop,
        "{what}: thrust {:?} beyond {prop:.3e}",
        b.prop_state
    );
    let vr = 2.0 * (u.abs() + n.abs() * d) + vv;
    let rud = 2.0 * 0.5 * p.rho * p.rudder_area * 6.13 * vr * vr;
    let rf = b.rudder;
    assert!(
        rf.x.abs() <= rud && rf.y.abs() <= rud && rf.n.abs() <= rud * l,
        "{what}: rudder {rf:?} beyond {rud:.3e}"
    );
    // The right-hand side is finite too.
    let sd = shipdyn::dynamics::derivatives(ship, &Default::default(), 0.0, vel, &act);
    assert!(
        sd.u.is_finite() && sd.v.is_finite() && sd.r.is_finite(),
        "{what}: derivatives {sd:?}"
    );
}

/// Every `ships/*.toml` is a built-in ship, so the loop below covers the directory.
#[test]
fn every_ship_file_is_built_in() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../ships");
    let names = built_in_names();
    let mut count = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        if path.extension().and_then(|x| x.to_str()) == Some("toml") {
            let stem = path.file_stem().unwrap().to_str().unwrap().to_string();
            assert!(names.contains(&stem.as_str()), "{stem} is not built in");
            count += 1;
        }
    }
    assert_eq!(count, names.len());
}

#[test]
fn forces_are_finite_and_bounded_for_random_states() {
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    let _ = Calm;
    for name in built_in_names() {
        let file = ShipFile::load(name).unwrap();
        for scale in file.scale_names() {
            let ship = file.build(scale).unwrap();
            let label = format!("{name}/{scale}");
            let p = ship.particulars;
            let u0 = p.approach_speed;
            let n0 = ship.self_propulsion_rps(u0).unwrap();
            let rmax = 2.0 * u0 / p.lpp;
            let dmax = p.rudder_max;
            // Corner states.
            for (u, v, r, n) in [
                (0.0, 0.0, 0.0, 0.0),
                (0.0, 0.0, 0.0, n0),
                (0.0, 0.0, rmax, n0),
                (0.0, 0.0, -rmax, 0.0),
                (1e-9 * u0, 0.0, rmax, n0),
                (-0.2 * u0, 0.0, 0.0, n0),
                (-0.2 * u0, 0.3 * u0, rmax, 0.0),
                (0.0, u0, 0.0, n0),
                (0.0, -u0, rmax, 1e-9 * n0),
                (u0, 0.0, 0.0, 1e-9 * n0),
            ] {
                for delta in [-dmax, 0.0, dmax] {
                    check(&ship, &label, u, v, r, delta, n);
                }
            }
            for _ in 0..4000 {
                let u = rng.range(-0.2 * u0, 1.2 * u0);
                let v = rng.range(-u0, u0);
                let r = rng.range(-rmax, rmax);
                let n = rng.range(0.0, 1.2 * n0);
                let delta = rng.range(-dmax, dmax);
                check(&ship, &label, u, v, r, delta, n);
                // The same state at a hundredth of the speed: r' a hundred times larger.
                check(&ship, &label, 0.01 * u, 0.01 * v, r, delta, n);
            }
        }
    }
}

/// The hull forces are continuous through the speed floor |r'| = R'_max (the two branches
/// of `Motion::hull_scaling` meet) and through u = 0.
#[test]
fn hull_forces_continuous_at_the_speed_floor() {
    use shipdyn::forces::R_PRIME_MAX;
    for name in built_in_names() {
        let ship = Ship::load(name, "full").unwrap();
        let l = ship.particulars.lpp;
        let u0 = ship.particulars.approach_speed;
        let r = 0.5 * u0 / l;
        // U = r L / R'_max exactly at the switch; compare just inside and just outside.
        let ucrit = r * l / R_PRIME_MAX;
        let a = ship.hull_forces(ucrit * (1.0 + 1e-9), 0.0, r);
        let b = ship.hull_forces(ucrit * (1.0 - 1e-9), 0.0, r);
        let scale = a.x.abs().max(a.y.abs()).max(a.n.abs() / l).max(1.0);
        for (x, y) in [(a.x, b.x), (a.y, b.y), (a.n / l, b.n / l)] {
            assert!((x - y).abs() < 1e-6 * scale, "{name}: {a:?} vs {b:?}");
        }
        let p = ship.hull_forces(1e-9, 0.2 * u0, r);
        let m = ship.hull_forces(-1e-9, 0.2 * u0, r);
        let scale = p.y.abs().max(p.n.abs() / l).max(1.0);
        assert!((p.y - m.y).abs() < 1e-3 * scale, "{name}: {p:?} vs {m:?}");
        assert!(
            (p.n - m.n).abs() / l < 1e-3 * scale,
            "{name}: {p:?} vs {m:?}"
        );
    }
}
