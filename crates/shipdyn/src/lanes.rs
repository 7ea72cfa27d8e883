//! The right-hand side and the RK4 step for `N` independent trajectories in lockstep, in
//! structure-of-arrays form (one `[f64; N]` per quantity), **bit-identical per trajectory to
//! the scalar path** ([`crate::dynamics::derivatives`], [`crate::integrate::step`]).
//!
//! Why: one right-hand-side evaluation is a chain of four square roots, five divisions and an
//! exp in series (see BENCHMARKS.md); a single trajectory waits on that chain. `N` trajectories
//! evaluated together give the core `N` independent chains, and the arithmetic of each step of
//! the chain runs as one vector instruction over the lanes (LLVM vectorises the per-lane loops
//! over `[f64; N]`: SSE2 `mulpd`/`divpd`/`sqrtpd` on the default x86-64 target, wider with
//! `-C target-cpu`).
//!
//! How bit-identity is kept: every lane performs the same IEEE operations in the same order as
//! the scalar code (Rust never contracts `a * b + c` into an FMA, so vector and scalar
//! multiplications and additions round alike; `sqrt` and `/` are correctly rounded in both).
//! Branches become selects of values computed on both sides, each side the scalar expression.
//! The transcendental functions stay the scalar implementations, called lane by lane: glibc's
//! `sin_cos` of the heading and of the rudder angle, glibc's `exp` of the wake fraction, and
//! `f64::atan2` where the surge is not positive; the drift angle's `atan` is the in-house
//! Cephes form of [`crate::fastmath`], written here once more over lanes with the same
//! operations (its reductions as selects). The force models are evaluated in SoA form for the
//! MMG hull, propeller and rudder; a ship with another model, wind or waves takes the scalar
//! code for that part, lane by lane, added in the scalar order. The tests compare every lane
//! with the scalar result bit for bit.

use crate::dynamics::derivatives;
use crate::environment::{Conditions, Environment};
use crate::fastmath::rel_sin_cos;
use crate::forces::mmg::{MmgHull, MmgPropeller, MmgRudder};
use crate::forces::{Forces, R_PRIME_MAX};
use crate::integrate::{actuator_kinks, actuators_at, saturate_rudder, step};
use crate::ship::{Hull, Propeller, Rudder, Ship};
use crate::state::{Actuators, BodyVelocity, Orders, ShipState, StateDot};

/// Lanes of the batched turning circles and of [`step_lanes`] callers that do not choose:
/// eight trajectories give the core enough independent work to hide the latency chain.
pub const DEFAULT_LANES: usize = 8;

type L<const N: usize> = [f64; N];

#[inline(always)]
fn lanes<const N: usize>(f: impl FnMut(usize) -> f64) -> L<N> {
    std::array::from_fn(f)
}

/// The MMG models of `ship` when all three are MMG (the structure-of-arrays forces).
fn mmg_models(ship: &Ship) -> Option<(&MmgHull, &MmgPropeller, &MmgRudder)> {
    match (&ship.hull, &ship.propeller, &ship.rudder) {
        (Hull::Mmg(h), Propeller::Mmg(p), Rudder::Mmg(r)) => Some((h, p, r)),
        _ => None,
    }
}

/// State derivative lanes, structure of arrays.
#[derive(Clone, Copy)]
struct DotLanes<const N: usize> {
    x: L<N>,
    y: L<N>,
    psi: L<N>,
    u: L<N>,
    v: L<N>,
    r: L<N>,
}

impl<const N: usize> DotLanes<N> {
    fn zero() -> Self {
        DotLanes {
            x: [0.0; N],
            y: [0.0; N],
            psi: [0.0; N],
            u: [0.0; N],
            v: [0.0; N],
            r: [0.0; N],
        }
    }

    fn from_dots(d: &[StateDot; N]) -> Self {
        DotLanes {
            x: lanes(|i| d[i].x),
            y: lanes(|i| d[i].y),
            psi: lanes(|i| d[i].psi),
            u: lanes(|i| d[i].u),
            v: lanes(|i| d[i].v),
            r: lanes(|i| d[i].r),
        }
    }

    fn dot(&self, i: usize) -> StateDot {
        StateDot {
            x: self.x[i],
            y: self.y[i],
            psi: self.psi[i],
            u: self.u[i],
            v: self.v[i],
            r: self.r[i],
        }
    }
}

/// State lanes (the rigid-body part and time), structure of arrays.
#[derive(Clone, Copy)]
struct StateLanes<const N: usize> {
    t: L<N>,
    x: L<N>,
    y: L<N>,
    psi: L<N>,
    u: L<N>,
    v: L<N>,
    r: L<N>,
}

impl<const N: usize> StateLanes<N> {
    fn from_states(s: &[ShipState; N]) -> Self {
        StateLanes {
            t: lanes(|i| s[i].t),
            x: lanes(|i| s[i].x),
            y: lanes(|i| s[i].y),
            psi: lanes(|i| s[i].psi),
            u: lanes(|i| s[i].u),
            v: lanes(|i| s[i].v),
            r: lanes(|i| s[i].r),
        }
    }
}

/// Cephes `atan` over lanes: [`crate::fastmath::atan`] with its three reductions as selects.
#[inline(always)]
fn atan_lanes<const N: usize>(x: &L<N>) -> L<N> {
    use crate::fastmath::{MOREBITS, P, Q, T3P8};
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    let a: L<N> = lanes(|i| x[i].abs());
    let big: L<N> = lanes(|i| -1.0 / a[i]);
    let mid: L<N> = lanes(|i| (a[i] - 1.0) / (a[i] + 1.0));
    let mut out = [0.0; N];
    for i in 0..N {
        let (y0, z, extra) = if a[i] > T3P8 {
            (FRAC_PI_2, big[i], MOREBITS)
        } else if a[i] > 0.66 {
            (FRAC_PI_4, mid[i], 0.5 * MOREBITS)
        } else {
            (0.0, a[i], 0.0)
        };
        let z2 = z * z;
        let p = (((P[0] * z2 + P[1]) * z2 + P[2]) * z2 + P[3]) * z2 + P[4];
        let q = ((((z2 + Q[0]) * z2 + Q[1]) * z2 + Q[2]) * z2 + Q[3]) * z2 + Q[4];
        let r = y0 + (z * z2 * p / q + z + extra);
        out[i] = r.copysign(x[i]);
    }
    out
}

/// Forces of the MMG hull, propeller and rudder over lanes, summed in the scalar order
/// (hull + propeller + rudder + wind + waves, [`crate::dynamics::ForceBreakdown::total`]).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn mmg_forces<const N: usize>(
    ship: &Ship,
    (hull, prop, rud): (&MmgHull, &MmgPropeller, &MmgRudder),
    cond: &[Conditions; N],
    sc: &(L<N>, L<N>),
    u: &L<N>,
    v: &L<N>,
    r: &L<N>,
    act: &[Actuators; N],
) -> (L<N>, L<N>, L<N>) {
    let p = &ship.particulars;
    let lpp = p.lpp;
    // Motion::new.
    let speed_raw: L<N> = lanes(|i| (u[i] * u[i] + v[i] * v[i]).sqrt());
    let moving: [bool; N] = std::array::from_fn(|i| speed_raw[i] > 0.0);
    let ratio: L<N> = lanes(|i| -v[i] / u[i]);
    let mut beta = atan_lanes(&ratio);
    for i in 0..N {
        // fastmath::atan2 takes f64::atan2 unless u > 0 (u ≤ 0 or NaN).
        let positive = u[i] > 0.0;
        if !positive && moving[i] {
            beta[i] = (-v[i]).atan2(u[i]);
        }
    }
    let rp_raw: L<N> = lanes(|i| r[i] * lpp / speed_raw[i]);
    let speed: L<N> = lanes(|i| if moving[i] { speed_raw[i] } else { 0.0 });
    let beta: L<N> = lanes(|i| if moving[i] { beta[i] } else { 0.0 });
    let r_prime: L<N> = lanes(|i| if moving[i] { rp_raw[i] } else { 0.0 });
    // Motion::compute_scaling.
    let prime: [bool; N] =
        std::array::from_fn(|i| speed[i] > 0.0 && r_prime[i].abs() <= R_PRIME_MAX);
    let floored: [bool; N] = std::array::from_fn(|i| r[i] != 0.0 && r[i].is_finite());
    let has: [bool; N] = std::array::from_fn(|i| prime[i] || floored[i]);
    let us: L<N> = lanes(|i| r[i].abs() * lpp / R_PRIME_MAX);
    let s_speed: L<N> = lanes(|i| if prime[i] { speed[i] } else { us[i] });
    let vp: L<N> = lanes(|i| v[i] / s_speed[i]);
    let rp: L<N> = lanes(|i| {
        if prime[i] {
            r_prime[i]
        } else {
            R_PRIME_MAX.copysign(r[i])
        }
    });

    // MmgHull::hull_forces_motion.
    let mut hx = [0.0; N];
    let mut hy = [0.0; N];
    let mut hn = [0.0; N];
    for i in 0..N {
        let (xh, yh, nh) = hull.c.polynomial(vp[i], rp[i]);
        let q = hull.half_rho_l_d * s_speed[i] * s_speed[i];
        let (x, y, n) = (q * xh, q * yh, q * hull.lpp * nh);
        hx[i] = if has[i] { x } else { 0.0 };
        hy[i] = if has[i] { y } else { 0.0 };
        hn[i] = if has[i] { n } else { 0.0 };
    }

    // MmgPropeller::propeller_motion and PropellerState::open_water.
    let beta_p: L<N> = lanes(|i| beta[i] - prop.xp_prime * r_prime[i]);
    let arg: L<N> = lanes(|i| -prop.c1 * beta_p[i].abs());
    let e: L<N> = lanes(|i| arg[i].exp());
    let dp = p.prop_diameter;
    let n_p: L<N> = lanes(|i| act[i].n());
    let mut omwp = [0.0; N];
    let mut j = [0.0; N];
    let mut kt = [0.0; N];
    let mut thrust_x = [0.0; N];
    for i in 0..N {
        let c2 = if beta_p[i] > 0.0 {
            prop.c2_beta_pos
        } else {
            prop.c2_beta_neg
        };
        omwp[i] = (1.0 - prop.w_p0) * (1.0 + (1.0 - e[i]) * (c2 - 1.0));
        let nd = n_p[i] * dp;
        let ua = u[i] * omwp[i];
        let jj = ua / nd;
        j[i] = if nd.abs() > 1e-12 { jj } else { 0.0 };
        kt[i] = prop.kt(j[i]);
        let thrust = p.rho * nd * nd * dp * dp * kt[i];
        thrust_x[i] = (1.0 - prop.t_p) * thrust;
    }

    // MmgRudder::rudder_forces_motion.
    let eta = p.prop_diameter / p.rudder_span;
    let mut v_r = [0.0; N];
    let mut sq_in = [0.0; N];
    let mut jet_in = [0.0; N];
    let mut u_a = [0.0; N];
    for i in 0..N {
        let b = if s_speed[i] == speed[i] {
            beta[i]
        } else {
            -vp[i]
        };
        let beta_r = b - rud.lr_prime * rp[i];
        let gamma = if beta_r < 0.0 {
            rud.gamma_r_beta_neg
        } else {
            rud.gamma_r_beta_pos
        };
        v_r[i] = s_speed[i] * gamma * beta_r;
        let jj = j[i];
        let load_in = 1.0 + 8.0 * kt[i].max(0.0) / (std::f64::consts::PI * jj * jj);
        sq_in[i] = load_in;
        u_a[i] = u[i] * omwp[i];
        let nd = n_p[i] * p.prop_diameter;
        jet_in[i] = u_a[i] * u_a[i] + 8.0 / std::f64::consts::PI * kt[i].max(0.0) * nd * nd;
    }
    let load_sqrt: L<N> = lanes(|i| sq_in[i].sqrt());
    let jet: L<N> = lanes(|i| jet_in[i].sqrt());
    let mut ur_in = [0.0; N];
    let mut ur_pre = [0.0; N];
    for i in 0..N {
        if j[i] >= 0.01 {
            let load = load_sqrt[i] - 1.0;
            let slip = 1.0 + rud.kappa * load;
            ur_pre[i] = rud.epsilon * u[i] * omwp[i];
            ur_in[i] = eta * slip * slip + (1.0 - eta);
        } else {
            let u_slip = (1.0 - rud.kappa) * u_a[i] + rud.kappa * jet[i];
            ur_pre[i] = rud.epsilon;
            ur_in[i] = eta * u_slip * u_slip + (1.0 - eta) * u_a[i] * u_a[i];
        }
    }
    let u_r: L<N> = lanes(|i| ur_pre[i] * ur_in[i].sqrt());
    let big_u_r: L<N> = lanes(|i| (u_r[i] * u_r[i] + v_r[i] * v_r[i]).sqrt());
    let x_r = rud.xr_prime * p.lpp;
    let x_h = rud.xh_prime * p.lpp;
    let mut fx = [0.0; N];
    let mut fy = [0.0; N];
    let mut fnn = [0.0; N];
    for i in 0..N {
        let (sd, cd) = act[i].sin_cos_delta();
        let f_n =
            0.5 * p.rho * p.rudder_area * rud.f_alpha * big_u_r[i] * (u_r[i] * sd - v_r[i] * cd);
        let rx = -(1.0 - rud.t_r) * f_n * sd;
        let ry = -(1.0 + rud.a_h) * f_n * cd;
        let rn = -(x_r + rud.a_h * x_h) * f_n * cd;
        let (rx, ry, rn) = if has[i] {
            (rx, ry, rn)
        } else {
            (0.0, 0.0, 0.0)
        };
        fx[i] = hx[i] + thrust_x[i] + rx;
        fy[i] = hy[i] + 0.0 + ry;
        fnn[i] = hn[i] + 0.0 + rn;
    }

    // Wind and waves: the scalar models, lane by lane, where they act.
    for i in 0..N {
        let cd = &cond[i];
        let (s, c) = (sc.0[i], sc.1[i]);
        let mut wind = Forces::default();
        if cd.wind_speed > 0.0 {
            if let Some(w) = &ship.wind {
                let cx = cd.current_north * c + cd.current_east * s;
                let cy = -cd.current_north * s + cd.current_east * c;
                let rel = rel_sin_cos(cd.wind_from.sin_cos(), (s, c));
                wind = w.forces_rel(cd.wind_speed, rel, u[i] + cx, v[i] + cy);
            }
        }
        let waves = if cd.wave_height > 0.0 {
            let rel = rel_sin_cos(cd.wave_from.sin_cos(), (s, c));
            ship.waves.forces_rel(cd.wave_height, rel, speed[i])
        } else {
            Forces::default()
        };
        fx[i] = fx[i] + wind.x + waves.x;
        fy[i] = fy[i] + wind.y + waves.y;
        fnn[i] = fnn[i] + wind.n + waves.n;
    }
    (fx, fy, fnn)
}

/// The right-hand side over lanes: [`derivatives`] of each lane, bit for bit.
#[inline(always)]
fn derivatives_soa<const N: usize>(
    ship: &Ship,
    cond: &[Conditions; N],
    psi: &L<N>,
    u: &L<N>,
    v: &L<N>,
    r: &L<N>,
    act: &[Actuators; N],
) -> DotLanes<N> {
    let Some(models) = mmg_models(ship) else {
        let d: [StateDot; N] = std::array::from_fn(|i| {
            derivatives(
                ship,
                &cond[i],
                psi[i],
                BodyVelocity::new(u[i], v[i], r[i]),
                &act[i],
            )
        });
        return DotLanes::from_dots(&d);
    };
    let mut sn = [0.0; N];
    let mut cs = [0.0; N];
    for i in 0..N {
        (sn[i], cs[i]) = psi[i].sin_cos();
    }
    let (fx, fy, fnn) = mmg_forces(ship, models, cond, &(sn, cs), u, v, r, act);
    // dynamics::accelerations.
    let inr = &ship.inertia;
    let m = inr.mass;
    let xg = ship.particulars.xg;
    let inv = &inr.sway_yaw_inverse;
    let mut out = DotLanes::zero();
    for i in 0..N {
        let (u, v, r) = (u[i], v[i], r[i]);
        let du = (fx[i] + (m + inr.my) * v * r + xg * m * r * r) / (m + inr.mx);
        let b1 = fy[i] - (m + inr.mx) * u * r;
        let b2 = fnn[i] - xg * m * u * r;
        let dv = inv[0] * b1 + inv[1] * b2;
        let dr = inv[2] * b1 + inv[3] * b2;
        let (s, c) = (sn[i], cs[i]);
        let vn = u * c - v * s;
        let ve = u * s + v * c;
        out.x[i] = vn + cond[i].current_north;
        out.y[i] = ve + cond[i].current_east;
        out.psi[i] = r;
        out.u[i] = du;
        out.v[i] = dv;
        out.r[i] = dr;
    }
    // The current-gradient term, where a lane has one (dynamics::derivatives).
    for i in 0..N {
        let g = &cond[i].current_gradient;
        if g[0][0] != 0.0 || g[0][1] != 0.0 || g[1][0] != 0.0 || g[1][1] != 0.0 {
            let (s, c) = (sn[i], cs[i]);
            let (u, v) = (u[i], v[i]);
            let vn = u * c - v * s;
            let ve = u * s + v * c;
            let an = -(g[0][0] * vn + g[0][1] * ve);
            let ae = -(g[1][0] * vn + g[1][1] * ve);
            out.u[i] += an * c + ae * s;
            out.v[i] += -an * s + ae * c;
        }
    }
    out
}

/// [`derivatives`] for `N` lanes at once: lane `i` of the result is bit for bit
/// `derivatives(ship, &cond[i], psi[i], vel[i], &act[i])`.
pub fn derivatives_lanes<const N: usize>(
    ship: &Ship,
    cond: &[Conditions; N],
    psi: &[f64; N],
    vel: &[BodyVelocity; N],
    act: &[Actuators; N],
) -> [StateDot; N] {
    let u = lanes(|i| vel[i].u);
    let v = lanes(|i| vel[i].v);
    let r = lanes(|i| vel[i].r);
    let d = derivatives_soa(ship, cond, psi, &u, &v, &r, act);
    std::array::from_fn(|i| d.dot(i))
}

/// Conditions of each lane at (t, x, y), with the current gradient where the environment has one
/// (as `integrate::rhs` and [`crate::integrate::state_derivative`] fill them).
#[inline(always)]
fn conditions<E: Environment + ?Sized, const N: usize>(
    env: &E,
    t: &L<N>,
    x: &L<N>,
    y: &L<N>,
) -> [Conditions; N] {
    std::array::from_fn(|i| {
        let mut c = env.at(t[i], x[i], y[i]);
        if let Some(g) = env.current_gradient(t[i], x[i], y[i]) {
            c.current_gradient = g;
        }
        c
    })
}

/// One RK4 stage over lanes (`integrate::rhs`).
#[inline(always)]
fn rhs_lanes<E: Environment + ?Sized, const N: usize>(
    ship: &Ship,
    env: &E,
    s: &StateLanes<N>,
    d: &DotLanes<N>,
    h: &L<N>,
    act: &[Actuators; N],
) -> DotLanes<N> {
    let t = lanes(|i| s.t[i] + h[i]);
    let x = lanes(|i| s.x[i] + h[i] * d.x[i]);
    let y = lanes(|i| s.y[i] + h[i] * d.y[i]);
    let cond = conditions(env, &t, &x, &y);
    let u = lanes(|i| s.u[i] + h[i] * d.u[i]);
    let v = lanes(|i| s.v[i] + h[i] * d.v[i]);
    let r = lanes(|i| s.r[i] + h[i] * d.r[i]);
    let psi = lanes(|i| s.psi[i] + h[i] * d.psi[i]);
    derivatives_soa(ship, &cond, &psi, &u, &v, &r, act)
}

/// `integrate::rk4_smooth` over lanes (orders held, no actuator kink inside the step).
fn rk4_smooth_lanes<E: Environment + ?Sized, const N: usize>(
    ship: &Ship,
    env: &E,
    s: &[ShipState; N],
    cmd: &[(f64, f64); N],
    dt: &L<N>,
) -> [ShipState; N] {
    let zero = DotLanes::zero();
    let mut a0 = [Actuators::default(); N];
    let mut ah = [Actuators::default(); N];
    let mut a1 = [Actuators::default(); N];
    let mut d1 = [0.0; N];
    let mut n1 = [0.0; N];
    for i in 0..N {
        let (rc, nc) = cmd[i];
        let (acts, d, n) = actuators_at(ship, &s[i], rc, nc, dt[i]);
        (a0[i], ah[i], a1[i]) = acts;
        d1[i] = d;
        n1[i] = n;
    }
    let sl = StateLanes::from_states(s);
    let half: L<N> = lanes(|i| 0.5 * dt[i]);
    let k1 = rhs_lanes(ship, env, &sl, &zero, &[0.0; N], &a0);
    let k2 = rhs_lanes(ship, env, &sl, &k1, &half, &ah);
    let k3 = rhs_lanes(ship, env, &sl, &k2, &half, &ah);
    let k4 = rhs_lanes(ship, env, &sl, &k3, dt, &a1);
    let w: L<N> = lanes(|i| dt[i] / 6.0);
    let comb = |s: &L<N>, a: &L<N>, b: &L<N>, c: &L<N>, d: &L<N>| -> L<N> {
        lanes(|i| s[i] + w[i] * (a[i] + 2.0 * (b[i] + c[i]) + d[i]))
    };
    let x = comb(&sl.x, &k1.x, &k2.x, &k3.x, &k4.x);
    let y = comb(&sl.y, &k1.y, &k2.y, &k3.y, &k4.y);
    let psi = comb(&sl.psi, &k1.psi, &k2.psi, &k3.psi, &k4.psi);
    let u = comb(&sl.u, &k1.u, &k2.u, &k3.u, &k4.u);
    let v = comb(&sl.v, &k1.v, &k2.v, &k3.v, &k4.v);
    let r = comb(&sl.r, &k1.r, &k2.r, &k3.r, &k4.r);
    std::array::from_fn(|i| ShipState {
        t: s[i].t + dt[i],
        x: x[i],
        y: y[i],
        psi: psi[i],
        u: u[i],
        v: v[i],
        r: r[i],
        delta: d1[i],
        n: n1[i],
    })
}

/// [`step`] for `N` lanes at once: lane `i` of the result is bit for bit
/// `step(ship, env, &s[i], &orders[i], dt)`. A lane whose actuator reaches its order inside
/// the step (a split step) is computed by [`step`] itself.
pub fn step_lanes<E: Environment + ?Sized, const N: usize>(
    ship: &Ship,
    env: &E,
    s: &[ShipState; N],
    orders: &[Orders; N],
    dt: f64,
) -> [ShipState; N] {
    step_lanes_dt(ship, env, s, orders, &[dt; N])
}

/// [`step_lanes`] with a step length per lane.
pub fn step_lanes_dt<E: Environment + ?Sized, const N: usize>(
    ship: &Ship,
    env: &E,
    s: &[ShipState; N],
    orders: &[Orders; N],
    dt: &[f64; N],
) -> [ShipState; N] {
    let mut cmd = [(0.0, 0.0); N];
    let mut split = [false; N];
    for i in 0..N {
        let rc = saturate_rudder(ship, orders[i].rudder);
        let nc = orders[i].n;
        cmd[i] = (rc, nc);
        split[i] = actuator_kinks(ship, &s[i], rc, nc, dt[i]).1 > 0;
    }
    let mut out = if split.iter().all(|&k| k) {
        *s
    } else {
        rk4_smooth_lanes(ship, env, s, &cmd, dt)
    };
    for i in 0..N {
        if split[i] {
            out[i] = step(ship, env, &s[i], &orders[i], dt[i]);
        }
    }
    out
}

/// [`crate::integrate::state_derivative`] for `N` lanes at once, bit for bit per lane.
pub fn state_derivative_lanes<E: Environment + ?Sized, const N: usize>(
    ship: &Ship,
    env: &E,
    s: &[ShipState; N],
) -> [StateDot; N] {
    let sl = StateLanes::from_states(s);
    let cond = conditions(env, &sl.t, &sl.x, &sl.y);
    let act: [Actuators; N] = std::array::from_fn(|i| s[i].actuators());
    let d = derivatives_soa(ship, &cond, &sl.psi, &sl.u, &sl.v, &sl.r, &act);
    std::array::from_fn(|i| d.dot(i))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::{Calm, Uniform};

    /// A spread of states: straight, turning, drifting, astern, stopped, spinning in place,
    /// bollard pull, |r'| beyond the floor, and propeller stopped.
    fn states(ship: &Ship) -> Vec<ShipState> {
        let u0 = ship.particulars.approach_speed;
        let l = ship.particulars.lpp;
        let n = ship.self_propulsion_rps(u0).unwrap();
        let mut out = Vec::new();
        for (k, &(u, v, r, d, nn)) in [
            (u0, 0.0, 0.0, 0.0, n),
            (0.8 * u0, -0.1 * u0, 0.3 * u0 / l, 0.61, n),
            (0.7 * u0, 0.12 * u0, -0.35 * u0 / l, -0.61, n),
            (0.5 * u0, 0.3 * u0, 0.5 * u0 / l, 0.2, 0.5 * n),
            (-0.3 * u0, 0.05 * u0, 0.1 * u0 / l, 0.3, -n),
            (0.0, 0.0, 0.0, 0.0, n),
            (0.0, 0.0, 0.02 * u0 / l, 0.6, n),
            (1e-3 * u0, 0.0, 0.3 * u0 / l, 0.6, n),
            (0.6 * u0, -0.05 * u0, 0.2 * u0 / l, 0.4, 0.0),
            (0.2 * u0, -2.0 * u0, 0.1 * u0 / l, -0.2, n),
            (0.05 * u0, 0.0, 0.0, 0.0, n),
        ]
        .iter()
        .enumerate()
        {
            out.push(ShipState {
                t: 3.0 * k as f64,
                x: 100.0 * k as f64,
                y: -50.0 * k as f64,
                psi: -3.0 + 0.9 * k as f64,
                u,
                v,
                r,
                delta: d,
                n: nn,
            });
        }
        out
    }

    fn envs() -> Vec<Uniform> {
        let mut wavy = Conditions::from_user_units(1.5, 40.0, 25.0, 200.0, 2.5, 170.0).unwrap();
        let calm_current = Conditions::from_user_units(2.0, 300.0, 0.0, 0.0, 0.0, 0.0).unwrap();
        wavy.current_gradient = [[1e-4, -2e-5], [3e-5, 0.0]];
        vec![
            Uniform(Conditions::default()),
            Uniform(calm_current),
            Uniform(wavy),
        ]
    }

    fn check<const N: usize>(ship: &Ship, env: &Uniform, all: &[ShipState]) {
        for start in 0..all.len() {
            let s: [ShipState; N] = std::array::from_fn(|i| all[(start + i) % all.len()]);
            let cond: [Conditions; N] = std::array::from_fn(|i| env.at(s[i].t, s[i].x, s[i].y));
            let psi = std::array::from_fn(|i| s[i].psi);
            let vel = std::array::from_fn(|i| s[i].velocity());
            let act = std::array::from_fn(|i| s[i].actuators());
            let d = derivatives_lanes(ship, &cond, &psi, &vel, &act);
            let orders: [Orders; N] = std::array::from_fn(|i| Orders {
                rudder: [0.61, -0.61, s[i].delta, 0.1][i % 4],
                n: s[i].n,
            });
            let dt = ship.l_over_v() / 40.0;
            let next = step_lanes(ship, env, &s, &orders, dt);
            let dn = state_derivative_lanes(ship, env, &next);
            for i in 0..N {
                let want = derivatives(ship, &cond[i], psi[i], vel[i], &act[i]);
                let bits = |d: &StateDot| [d.x, d.y, d.psi, d.u, d.v, d.r].map(f64::to_bits);
                assert_eq!(
                    bits(&d[i]),
                    bits(&want),
                    "{} rhs lane {i} of {N}",
                    ship.name
                );
                let want = step(ship, env, &s[i], &orders[i], dt);
                let sb = |s: &ShipState| {
                    [s.t, s.x, s.y, s.psi, s.u, s.v, s.r, s.delta, s.n].map(f64::to_bits)
                };
                assert_eq!(
                    sb(&next[i]),
                    sb(&want),
                    "{} step lane {i} of {N}",
                    ship.name
                );
                let want = crate::integrate::state_derivative(ship, env, &want);
                assert_eq!(
                    bits(&dn[i]),
                    bits(&want),
                    "{} dot lane {i} of {N}",
                    ship.name
                );
            }
        }
    }

    #[test]
    fn lanes_equal_the_scalar_path_bit_for_bit() {
        for name in ["kvlcc2", "kvlcc2-empirical", "kvlcc2-kijima"] {
            for scale in ["full", "model"] {
                let ship = Ship::load(name, scale).unwrap();
                let all = states(&ship);
                for env in envs() {
                    check::<1>(&ship, &env, &all);
                    check::<2>(&ship, &env, &all);
                    check::<4>(&ship, &env, &all);
                    check::<8>(&ship, &env, &all);
                }
            }
        }
        // A calm environment type (no gradient method) as the manoeuvres use it.
        let ship = Ship::load("kvlcc2", "full").unwrap();
        let s = states(&ship);
        let s4: [ShipState; 4] = std::array::from_fn(|i| s[i]);
        let o: [Orders; 4] = std::array::from_fn(|i| Orders {
            rudder: 0.6,
            n: s[i].n,
        });
        let a = step_lanes(&ship, &Calm, &s4, &o, 1.0);
        for i in 0..4 {
            assert_eq!(a[i], step(&ship, &Calm, &s4[i], &o[i], 1.0));
        }
    }
}
