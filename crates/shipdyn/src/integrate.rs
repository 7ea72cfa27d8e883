//! Fixed-step classic Runge–Kutta (RK4) with exact actuator motion.
//!
//! The rudder and the propeller speed move toward their orders at their maximum rates and stop
//! there (a rate-limited, saturated actuator). Over one step the orders are held, so the actual
//! angle is known in closed form at every RK stage; where an actuator reaches its order inside
//! a step (a kink in its time history) the step is split at that instant, so that the scheme
//! keeps its fourth order (see the convergence test).

use crate::dynamics::{derivatives, derivatives_sin_cos, FromTrig};
use crate::environment::Environment;
use crate::ship::Ship;
use crate::state::{Actuators, BodyVelocity, Orders, ShipState, StateDot};

/// Moves `from` toward `to` by at most `max_change` (≥ 0).
#[inline]
pub fn move_toward(from: f64, to: f64, max_change: f64) -> f64 {
    let d = to - from;
    if d.abs() <= max_change {
        to
    } else {
        from + max_change.copysign(d)
    }
}

/// Saturates the rudder order at the ship's limit.
#[inline]
pub fn saturate_rudder(ship: &Ship, rudder: f64) -> f64 {
    let m = ship.particulars.rudder_max;
    rudder.clamp(-m, m)
}

#[inline]
fn actuators(ship: &Ship, s: &ShipState, rudder_cmd: f64, n_cmd: f64, tau: f64) -> (f64, f64) {
    let p = &ship.particulars;
    let delta = move_toward(s.delta, rudder_cmd, p.rudder_rate * tau);
    let n = if p.prop_rate.is_finite() {
        move_toward(s.n, n_cmd, p.prop_rate * tau)
    } else {
        n_cmd
    };
    (delta, n)
}

/// The actuators at the start, middle and end of a step of length `dt` (sin δ and cos δ once
/// per distinct rudder angle: one per step while the rudder rests), and the end values (δ, n).
#[inline]
pub(crate) fn actuators_at(
    ship: &Ship,
    s: &ShipState,
    rudder_cmd: f64,
    n_cmd: f64,
    dt: f64,
) -> ((Actuators, Actuators, Actuators), f64, f64) {
    actuators_at_from(ship, s, rudder_cmd, n_cmd, dt, &StepMemo::default())
}

/// [`actuators_at`] with the start's sin δ and cos δ from `memo` when it has that angle.
#[inline]
fn actuators_at_from(
    ship: &Ship,
    s: &ShipState,
    rudder_cmd: f64,
    n_cmd: f64,
    dt: f64,
    memo: &StepMemo,
) -> ((Actuators, Actuators, Actuators), f64, f64) {
    let (d0, n0) = actuators(ship, s, rudder_cmd, n_cmd, 0.0);
    let (dh, nh) = actuators(ship, s, rudder_cmd, n_cmd, 0.5 * dt);
    let (d1, n1) = actuators(ship, s, rudder_cmd, n_cmd, dt);
    let a0 = memo.actuators(d0, n0);
    let ah = a0.at(dh, nh);
    let a1 = ah.at(d1, n1);
    ((a0, ah, a1), d1, n1)
}

/// Times inside (0, `dt`) at which an actuator reaches its order (sorted), and how many.
#[inline]
pub(crate) fn actuator_kinks(
    ship: &Ship,
    s: &ShipState,
    rudder_cmd: f64,
    n_cmd: f64,
    dt: f64,
) -> ([f64; 2], usize) {
    let p = &ship.particulars;
    let eps = 1e-12 * dt;
    let t_rudder = (rudder_cmd - s.delta).abs() / p.rudder_rate;
    let t_prop = if p.prop_rate.is_finite() {
        (n_cmd - s.n).abs() / p.prop_rate
    } else {
        0.0
    };
    let mut kinks = [f64::INFINITY; 2];
    let mut count = 0;
    for k in [t_rudder, t_prop] {
        if k > eps && k < dt - eps {
            kinks[count] = k;
            count += 1;
        }
    }
    if count == 2 && kinks[1] < kinks[0] {
        kinks.swap(0, 1);
    }
    (kinks, count)
}

/// What consecutive RK4 steps of one trajectory can share, bit for bit: the actuators at the
/// end of the last step (with sin δ and cos δ, which the next step's first stage needs again
/// while the rudder is where it ended) and sin ψ, cos ψ of the last heading asked for (the
/// first stage of a step evaluates the right-hand side at the state the caller has just
/// looked at, e.g. for its centre of gravity: [`StepMemo::sin_cos_psi`]).
///
/// It also holds sin and cos of the directions the wind and the waves come from, which
/// every stage needs and which change only with the conditions (never, in a uniform field).
///
/// Every entry is keyed by the bits of its angle and only replaces a call that would have
/// been made with exactly those bits, so [`step_memo`] is [`step`] bit for bit whatever the
/// memo holds (a fresh one, or one from another trajectory).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepMemo {
    act: Option<Actuators>,
    psi: Option<(u64, f64, f64)>,
    dirs: DirMemo,
}

/// sin and cos of the last wind and wave directions asked for, by the angle's bits.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct DirMemo {
    wind: Option<(u64, f64, f64)>,
    wave: Option<(u64, f64, f64)>,
}

/// `angle.sin_cos()` from `entry` when it holds `angle`'s bits, else computed and remembered.
#[inline]
fn sin_cos_memo(entry: &mut Option<(u64, f64, f64)>, angle: f64) -> (f64, f64) {
    let bits = angle.to_bits();
    match *entry {
        Some((b, s, c)) if b == bits => (s, c),
        _ => {
            let (s, c) = angle.sin_cos();
            *entry = Some((bits, s, c));
            (s, c)
        }
    }
}

impl FromTrig for DirMemo {
    #[inline]
    fn wind_from(&mut self, from: f64) -> (f64, f64) {
        sin_cos_memo(&mut self.wind, from)
    }
    #[inline]
    fn wave_from(&mut self, from: f64) -> (f64, f64) {
        sin_cos_memo(&mut self.wave, from)
    }
}

impl StepMemo {
    /// `psi.sin_cos()`, from the memo when `psi` has the bits of the last heading asked for
    /// (then remembered for the next step's first stage).
    #[inline]
    pub fn sin_cos_psi(&mut self, psi: f64) -> (f64, f64) {
        sin_cos_memo(&mut self.psi, psi)
    }

    /// The actuators at (`delta`, `n`), reusing the remembered sin δ and cos δ when the angle
    /// has the same bits ([`Actuators::at`]).
    #[inline]
    fn actuators(&self, delta: f64, n: f64) -> Actuators {
        match &self.act {
            Some(a) => a.at(delta, n),
            None => Actuators::new(delta, n),
        }
    }
}

/// The right-hand side at `s` advanced by `h` along `d`, with the heading's (sin, cos) from
/// `sin_cos` (which must be `f64::sin_cos` or give its bits) and the wind's and waves'
/// directions' from `dirs`.
#[inline]
#[allow(clippy::too_many_arguments)]
fn rhs_with<E: Environment + ?Sized>(
    ship: &Ship,
    env: &E,
    s: &ShipState,
    d: &StateDot,
    h: f64,
    act: &Actuators,
    sin_cos: impl FnOnce(f64) -> (f64, f64),
    dirs: &mut impl FromTrig,
) -> StateDot {
    let t = s.t + h;
    let x = s.x + h * d.x;
    let y = s.y + h * d.y;
    let mut cond = env.at(t, x, y);
    if let Some(g) = env.current_gradient(t, x, y) {
        cond.current_gradient = g;
    }
    let vel = BodyVelocity::new(s.u + h * d.u, s.v + h * d.v, s.r + h * d.r);
    let psi = s.psi + h * d.psi;
    derivatives_sin_cos(ship, &cond, sin_cos(psi), dirs, vel, act).0
}

/// One RK4 step of length `dt` with the actuators in closed form and no kink inside; the first
/// stage's rudder and heading trigonometry from `memo` where it has them, the end actuators
/// left in it.
#[inline]
fn rk4_smooth<E: Environment + ?Sized>(
    ship: &Ship,
    env: &E,
    s: &ShipState,
    rudder_cmd: f64,
    n_cmd: f64,
    dt: f64,
    memo: &mut StepMemo,
) -> ShipState {
    let zero = StateDot::default();
    let ((a0, ah, a1), d1, n1) = actuators_at_from(ship, s, rudder_cmd, n_cmd, dt, memo);
    memo.act = Some(a1);
    let last_psi = &mut memo.psi;
    let dirs = &mut memo.dirs;
    let k1 = rhs_with(
        ship,
        env,
        s,
        &zero,
        0.0,
        &a0,
        |p| sin_cos_memo(last_psi, p),
        dirs,
    );
    let k2 = rhs_with(ship, env, s, &k1, 0.5 * dt, &ah, f64::sin_cos, dirs);
    let k3 = rhs_with(ship, env, s, &k2, 0.5 * dt, &ah, f64::sin_cos, dirs);
    let k4 = rhs_with(ship, env, s, &k3, dt, &a1, f64::sin_cos, dirs);
    let w = dt / 6.0;
    ShipState {
        t: s.t + dt,
        x: s.x + w * (k1.x + 2.0 * (k2.x + k3.x) + k4.x),
        y: s.y + w * (k1.y + 2.0 * (k2.y + k3.y) + k4.y),
        psi: s.psi + w * (k1.psi + 2.0 * (k2.psi + k3.psi) + k4.psi),
        u: s.u + w * (k1.u + 2.0 * (k2.u + k3.u) + k4.u),
        v: s.v + w * (k1.v + 2.0 * (k2.v + k3.v) + k4.v),
        r: s.r + w * (k1.r + 2.0 * (k2.r + k3.r) + k4.r),
        delta: d1,
        n: n1,
    }
}

/// Advances `s` by `dt` \[s\] under `orders` held constant over the step.
///
/// The rudder order is first saturated at the ship's limit. Allocation-free.
#[inline]
pub fn step<E: Environment + ?Sized>(
    ship: &Ship,
    env: &E,
    s: &ShipState,
    orders: &Orders,
    dt: f64,
) -> ShipState {
    step_memo(ship, env, s, orders, dt, &mut StepMemo::default())
}

/// [`step`], bit for bit, sharing trigonometry with the steps before and after it through
/// `memo` (one per trajectory: the rudder's sin/cos at the step's start and the heading's at
/// its first stage come from the previous step or from the caller's
/// [`StepMemo::sin_cos_psi`] of the state it was given). Allocation-free.
#[inline]
pub fn step_memo<E: Environment + ?Sized>(
    ship: &Ship,
    env: &E,
    s: &ShipState,
    orders: &Orders,
    dt: f64,
    memo: &mut StepMemo,
) -> ShipState {
    let rudder_cmd = saturate_rudder(ship, orders.rudder);
    let n_cmd = orders.n;
    let eps = 1e-12 * dt;
    let (kinks, count) = actuator_kinks(ship, s, rudder_cmd, n_cmd, dt);
    if count == 0 {
        return rk4_smooth(ship, env, s, rudder_cmd, n_cmd, dt, memo);
    }
    let mut cur = *s;
    let mut done = 0.0;
    for &k in &kinks[..count] {
        if k - done > eps {
            cur = rk4_smooth(ship, env, &cur, rudder_cmd, n_cmd, k - done, memo);
            done = k;
        }
    }
    let mut out = rk4_smooth(ship, env, &cur, rudder_cmd, n_cmd, dt - done, memo);
    // Land exactly on the step end time.
    out.t = s.t + dt;
    out
}

/// State derivative at `s` with its actual actuator values (for interpolation and output).
#[inline]
pub fn state_derivative<E: Environment + ?Sized>(ship: &Ship, env: &E, s: &ShipState) -> StateDot {
    let mut cond = env.at(s.t, s.x, s.y);
    if let Some(g) = env.current_gradient(s.t, s.x, s.y) {
        cond.current_gradient = g;
    }
    derivatives(ship, &cond, s.psi, s.velocity(), &s.actuators())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::{Conditions, Uniform};

    fn bits(s: &ShipState) -> [u64; 9] {
        [s.t, s.x, s.y, s.psi, s.u, s.v, s.r, s.delta, s.n].map(f64::to_bits)
    }

    /// A trajectory stepped with one memo carried along (and the heading's trigonometry asked
    /// for after every step, as the passage objective does for its centre of gravity) is
    /// [`step`]'s bit for bit: rudder resting and moving, orders that split a step at the
    /// actuator kink, ±0 rudder orders, a heading through ±0, every hull model, calm water,
    /// a current, and wind + waves + a current gradient; also with a memo left by another
    /// trajectory.
    #[test]
    fn step_memo_is_step_bit_for_bit() {
        let mut wavy = Conditions::from_user_units(1.5, 40.0, 25.0, 200.0, 2.5, 170.0).unwrap();
        wavy.current_gradient = [[1e-4, -2e-5], [3e-5, 0.0]];
        let envs = [
            Uniform(Conditions::default()),
            Uniform(Conditions::from_user_units(2.0, 300.0, 0.0, 0.0, 0.0, 0.0).unwrap()),
            Uniform(wavy),
        ];
        let orders = [0.6, -0.6, 0.1, -0.0, 0.0, 0.35, 0.35, -0.2];
        let mut stale = StepMemo::default();
        for name in ["kvlcc2", "kvlcc2-empirical", "kvlcc2-kijima"] {
            let ship = Ship::load(name, "full").unwrap();
            let u0 = ship.particulars.approach_speed;
            let n0 = ship.self_propulsion_rps(u0).unwrap();
            for env in &envs {
                for (dt, psi0) in [(2.0, 0.0), (1.3, -0.0), (5.0, 2.5)] {
                    let mut s = ShipState::straight(u0, psi0, n0);
                    let mut plain = s;
                    let mut memo = stale;
                    for k in 0..160 {
                        let o = Orders {
                            rudder: orders[(k / 7) % orders.len()],
                            n: if k % 50 < 40 { n0 } else { 0.8 * n0 },
                        };
                        s = step_memo(&ship, env, &s, &o, dt, &mut memo);
                        plain = step(&ship, env, &plain, &o, dt);
                        assert_eq!(bits(&s), bits(&plain), "{name} step {k}");
                        let (sn, c) = memo.sin_cos_psi(s.psi);
                        let (ws, wc) = s.psi.sin_cos();
                        assert_eq!((sn.to_bits(), c.to_bits()), (ws.to_bits(), wc.to_bits()));
                    }
                    stale = memo;
                }
            }
        }
    }
}
