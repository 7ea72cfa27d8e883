//! Simulating a recorded manoeuvre with its recorded inputs (output-error model).
//!
//! The ship starts straight at the first sample with heading ψ₀ and surge u₀ (v = r = 0);
//! between two samples the integrator takes equal RK4 sub-steps of at most `dt_max`, with the
//! rudder angle and propeller speed interpolated linearly between the recorded values at each
//! RK stage time, so the outputs land exactly on the recorded times whatever the sampling.
//! The recorded rudder is the *actual* angle, so no actuator model is applied, except that the
//! rudder's history between two samples follows the steering gear where the samples show it
//! stopping or starting a full-rate move inside the interval (see `steering_kink`): the
//! interval is then integrated in two pieces, split at the kink.

use shipdyn::dynamics::derivatives;
use shipdyn::environment::Conditions;
use shipdyn::Ship;

use crate::trial::{Sensors, Trial};

/// Initial conditions of one simulated trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Initial {
    /// Heading at the first sample \[rad\].
    pub psi: f64,
    /// Surge at the first sample \[m/s\].
    pub u: f64,
}

/// Simulated outputs at the trial's sample times (buffers reused between calls).
#[derive(Debug, Clone, Default)]
pub struct SimOutput {
    /// Antenna north position relative to the start midship \[m\].
    pub x: Vec<f64>,
    /// Antenna east position relative to the start midship \[m\].
    pub y: Vec<f64>,
    /// Midship north \[m\].
    pub xm: Vec<f64>,
    /// Midship east \[m\].
    pub ym: Vec<f64>,
    /// Heading \[rad\].
    pub psi: Vec<f64>,
    /// Speed through the water \[m/s\].
    pub speed: Vec<f64>,
    /// Yaw rate \[rad/s\].
    pub r: Vec<f64>,
}

impl SimOutput {
    fn resize(&mut self, n: usize) {
        for v in [
            &mut self.x,
            &mut self.y,
            &mut self.xm,
            &mut self.ym,
            &mut self.psi,
            &mut self.speed,
            &mut self.r,
        ] {
            v.clear();
            v.resize(n, f64::NAN);
        }
    }
}

#[derive(Clone, Copy)]
struct S {
    x: f64,
    y: f64,
    psi: f64,
    u: f64,
    v: f64,
    r: f64,
}

#[inline]
fn rhs(ship: &Ship, s: &S, d: f64, n: f64) -> [f64; 6] {
    let vel = shipdyn::BodyVelocity::new(s.u, s.v, s.r);
    let act = shipdyn::Actuators::new(d, n);
    let k = derivatives(ship, &Conditions::default(), s.psi, vel, &act);
    [k.x, k.y, k.psi, k.u, k.v, k.r]
}

#[inline]
fn add(s: &S, k: &[f64; 6], h: f64) -> S {
    S {
        x: s.x + h * k[0],
        y: s.y + h * k[1],
        psi: s.psi + h * k[2],
        u: s.u + h * k[3],
        v: s.v + h * k[4],
        r: s.r + h * k[5],
    }
}

/// RK4 over `span` seconds in equal sub-steps of at most `dt_max`, the rudder angle and the
/// propeller speed linear in time from their values at the start to those at the end.
#[inline]
fn segment(ship: &Ship, mut s: S, span: f64, d: (f64, f64), n: (f64, f64), dt_max: f64) -> S {
    let m = (span / dt_max).ceil().max(1.0) as usize;
    let h = span / m as f64;
    let (d0, d1) = d;
    let (n0, n1) = n;
    for j in 0..m {
        let a = j as f64 / m as f64;
        let b = (j as f64 + 0.5) / m as f64;
        let c = (j + 1) as f64 / m as f64;
        let (da, db, dc) = (d0 + a * (d1 - d0), d0 + b * (d1 - d0), d0 + c * (d1 - d0));
        let (na, nb, nc) = (n0 + a * (n1 - n0), n0 + b * (n1 - n0), n0 + c * (n1 - n0));
        let k1 = rhs(ship, &s, da, na);
        let k2 = rhs(ship, &add(&s, &k1, 0.5 * h), db, nb);
        let k3 = rhs(ship, &add(&s, &k2, 0.5 * h), db, nb);
        let k4 = rhs(ship, &add(&s, &k3, h), dc, nc);
        let mut k = [0.0; 6];
        for q in 0..6 {
            k[q] = (k1[q] + 2.0 * (k2[q] + k3[q]) + k4[q]) / 6.0;
        }
        s = add(&s, &k, h);
    }
    s
}

/// The direction (±1) of sample interval `j` when the recorded rudder moves through it at the
/// steering gear's full rate (within 1 % and the 1e-4° of the CSV's rounding), else 0.
#[inline]
fn full_rate(trial: &Trial, j: usize, rate: f64) -> f64 {
    if j + 1 >= trial.len() {
        return 0.0;
    }
    let h = trial.t[j + 1] - trial.t[j];
    let d = trial.rudder[j + 1] - trial.rudder[j];
    let tol = 0.01 * rate * h + 2e-6;
    if (d.abs() - rate * h).abs() <= tol {
        d.signum()
    } else {
        0.0
    }
}

/// Where, inside sample interval `i`, the steering gear stopped or started moving: the rudder
/// turns at a constant rate (the ship's `rudder_rate`) or stands still, so an interval whose
/// recorded change is less than the full rate, next to one at the full rate in the same
/// direction, holds a kink. After a full-rate interval the rudder reached its order
/// early (ramp, then hold: the kink at t_i + |Δδ|/rate); before one it started late (hold,
/// then ramp: at t_{i+1} − |Δδ|/rate). Returns (time, rudder angle) of the kink, or `None`
/// where linear interpolation is the history (a steady rudder, a full-rate interval, a move
/// that starts and ends inside one interval, a rate the model's gear cannot reach).
///
/// Without it the re-simulation spreads the last part of every rudder move over the whole
/// interval: on noise-free synthetic trials (steering gear 2.34°/s, 1 s samples) the fit
/// then misses the truth by up to 0.13 SE (s² 5 × 10⁻⁶ of the noise); with it, by < 10⁻³ SE
/// (s² 10⁻¹³), see `tests/rudder_input.rs`.
#[inline]
fn steering_kink(trial: &Trial, i: usize, rate: f64) -> Option<(f64, f64)> {
    if !(rate.is_finite() && rate > 0.0) {
        return None;
    }
    let (t0, t1) = (trial.t[i], trial.t[i + 1]);
    let (d0, d1) = (trial.rudder[i], trial.rudder[i + 1]);
    let d = d1 - d0;
    if d.abs() <= 2e-6 || full_rate(trial, i, rate) != 0.0 {
        return None;
    }
    let run = d.abs() / rate;
    if run >= t1 - t0 {
        return None;
    }
    let dir = d.signum();
    if i > 0 && full_rate(trial, i - 1, rate) == dir {
        return Some((t0 + run, d1));
    }
    if full_rate(trial, i + 1, rate) == dir {
        return Some((t1 - run, d0));
    }
    None
}

/// Simulates `trial` with `ship` from `init`; fills `out` at every sample time. Returns false
/// (outputs partly NaN) when the state stops being finite or the speed exceeds three times the
/// initial speed (a model outside its validity, never a valid prediction). Allocation-free once
/// `out` has grown to the trial's length.
pub fn simulate(
    ship: &Ship,
    trial: &Trial,
    sensors: &Sensors,
    init: Initial,
    dt_max: f64,
    out: &mut SimOutput,
) -> bool {
    let nt = trial.len();
    out.resize(nt);
    let lever = ship.particulars.xg + sensors.antenna_forward;
    let side = sensors.antenna_starboard;
    let mut s = S {
        x: 0.0,
        y: 0.0,
        psi: init.psi,
        u: init.u,
        v: 0.0,
        r: 0.0,
    };
    let limit = 3.0 * init.u.abs().max(0.1);
    let record = |out: &mut SimOutput, i: usize, s: &S| {
        let (sn, cs) = s.psi.sin_cos();
        out.xm[i] = s.x;
        out.ym[i] = s.y;
        out.x[i] = s.x + cs * lever - sn * side;
        out.y[i] = s.y + sn * lever + cs * side;
        out.psi[i] = s.psi;
        out.speed[i] = (s.u * s.u + s.v * s.v).sqrt();
        out.r[i] = s.r;
    };
    record(out, 0, &s);
    let rate = ship.particulars.rudder_rate;
    for i in 0..nt - 1 {
        let (t0, t1) = (trial.t[i], trial.t[i + 1]);
        let (d0, d1) = (trial.rudder[i], trial.rudder[i + 1]);
        let (n0, n1) = (trial.n[i], trial.n[i + 1]);
        match steering_kink(trial, i, rate) {
            Some((tk, dk)) => {
                let nk = n0 + (tk - t0) / (t1 - t0) * (n1 - n0);
                s = segment(ship, s, tk - t0, (d0, dk), (n0, nk), dt_max);
                s = segment(ship, s, t1 - tk, (dk, d1), (nk, n1), dt_max);
            }
            None => s = segment(ship, s, t1 - t0, (d0, d1), (n0, n1), dt_max),
        }
        let ok = [s.x, s.y, s.psi, s.u, s.v, s.r]
            .iter()
            .all(|v| v.is_finite())
            && (s.u * s.u + s.v * s.v).sqrt() <= limit;
        if !ok {
            return false;
        }
        record(out, i + 1, &s);
    }
    true
}

/// Initial conditions estimated from the approach: the samples in the first `window` seconds
/// (at least two), assumed straight and steady. Heading = mean of the headings; surge = mean of
/// the speed log if there is one, else the distance between the mean positions of the first
/// and second halves of the window over their time difference.
pub fn initial_from_data(trial: &Trial, window: f64) -> Initial {
    let t0 = trial.t[0];
    let mut end = trial.t.iter().take_while(|&&t| t <= t0 + window).count();
    end = end.clamp(2.min(trial.len()), trial.len());
    let mean = |v: &[f64]| {
        let (s, c) = v
            .iter()
            .filter(|x| !x.is_nan())
            .fold((0.0, 0usize), |(s, c), x| (s + x, c + 1));
        if c == 0 {
            f64::NAN
        } else {
            s / c as f64
        }
    };
    let psi = mean(&trial.psi[..end]);
    let psi = if psi.is_nan() { 0.0 } else { psi };
    let log = trial
        .speed
        .as_ref()
        .map(|sp| mean(&sp[..end]))
        .filter(|v| !v.is_nan());
    let u = log.unwrap_or_else(|| {
        let h = end / 2;
        let (t_a, t_b) = (mean(&trial.t[..h.max(1)]), mean(&trial.t[h.max(1)..end]));
        let dx = mean(&trial.x[h.max(1)..end]) - mean(&trial.x[..h.max(1)]);
        let dy = mean(&trial.y[h.max(1)..end]) - mean(&trial.y[..h.max(1)]);
        let u = (dx * dx + dy * dy).sqrt() / (t_b - t_a);
        if u.is_finite() {
            u
        } else {
            1.0
        }
    });
    Initial { psi, u }
}

/// Residual layout of one trial: per sample x, y, ψ, then speed and yaw rate where logged.
pub fn residual_count(trial: &Trial) -> usize {
    trial.len() * (3 + trial.speed.is_some() as usize + trial.r.is_some() as usize)
}

/// Number of observations a trial contributes (non-missing outputs; a fix counts twice).
pub fn observation_count(trial: &Trial) -> usize {
    let valid = |v: &[f64]| v.iter().filter(|x| !x.is_nan()).count();
    2 * valid(&trial.x)
        + valid(&trial.psi)
        + trial.speed.as_deref().map_or(0, valid)
        + trial.r.as_deref().map_or(0, valid)
}

/// Weighted residuals (simulated − measured) / σ of one trial into `res` (length
/// [`residual_count`]); a missing sample gives 0. The constant position offset between the
/// simulated and the measured track (the unknown start position) is removed in closed form
/// (its least-squares value, the mean position residual). Returns the number of observations
/// actually compared. A failed simulation must not be passed here.
pub fn residuals(trial: &Trial, sensors: &Sensors, sim: &SimOutput, res: &mut [f64]) -> usize {
    let (mut ox, mut oy, mut c) = (0.0, 0.0, 0usize);
    for i in 0..trial.len() {
        if !trial.x[i].is_nan() {
            ox += sim.x[i] - trial.x[i];
            oy += sim.y[i] - trial.y[i];
            c += 1;
        }
    }
    if c > 0 {
        ox /= c as f64;
        oy /= c as f64;
    }
    let per = 3 + trial.speed.is_some() as usize + trial.r.is_some() as usize;
    let mut used = 0;
    for i in 0..trial.len() {
        let b = &mut res[i * per..(i + 1) * per];
        if trial.x[i].is_nan() {
            b[0] = 0.0;
            b[1] = 0.0;
        } else {
            b[0] = (sim.x[i] - trial.x[i] - ox) / sensors.position_sigma;
            b[1] = (sim.y[i] - trial.y[i] - oy) / sensors.position_sigma;
            used += 2;
        }
        if trial.psi[i].is_nan() {
            b[2] = 0.0;
        } else {
            b[2] = (sim.psi[i] - trial.psi[i]) / sensors.heading_sigma;
            used += 1;
        }
        let mut q = 3;
        if let Some(sp) = &trial.speed {
            b[q] = if sp[i].is_nan() {
                0.0
            } else {
                used += 1;
                (sim.speed[i] - sp[i]) / sensors.speed_sigma
            };
            q += 1;
        }
        if let Some(r) = &trial.r {
            b[q] = if r[i].is_nan() {
                0.0
            } else {
                used += 1;
                (sim.r[i] - r[i]) / sensors.yaw_rate_sigma
            };
        }
    }
    used
}
