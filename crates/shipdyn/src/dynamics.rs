//! Equations of motion: the right-hand side, a pure function of ship, conditions, state and
//! actual actuator values. No allocation; evaluated millions of times inside optimisers.
//!
//! MMG form about midship (Yasukawa & Yoshimura 2015, eq. 4), with the x_G coupling solved
//! exactly as a 2×2 system for sway and yaw:
//!
//! ```text
//! (m + m_x) u̇ − (m + m_y) v r − x_G m r² = X
//! (m + m_y) v̇ + x_G m ṙ                  = Y − (m + m_x) u r
//! x_G m v̇ + (I_zG + x_G² m + J_z) ṙ      = N − x_G m u r
//! ```
//! Kinematics: ẋ = u cos ψ − v sin ψ + c_N, ẏ = u sin ψ + v cos ψ + c_E, ψ̇ = r, where u, v
//! are water-relative and (c_N, c_E) is the current: a uniform current carries the ship
//! without changing its water-relative motion.
//!
//! *Current.* Seed 001 eq. 1 writes the equations in over-ground velocities, which brings in
//! current terms (u_c0 sin ψ − v_c0 cos ψ)(m_y − m_x …) r. Written in water-relative velocities,
//! as here, those terms vanish for a uniform current (Fossen 2011, §10.3: exact for an
//! irrotational constant current), and a current that varies in time only leaves the relative
//! motion unchanged (the Froude–Krylov and added-mass forces accelerate the ship with the water).
//! A current that varies in *space* adds the kinematic term −(V_r · ∇) V_c to the relative
//! acceleration (the ship moving through the water meets water of another velocity); its
//! vorticity yaw moment is neglected. The term is evaluated only where the environment reports
//! a gradient.
//!
//! *Wind and waves* add [`crate::forces::wind`] and [`crate::forces::waves`] forces; each is
//! skipped when its speed or height is zero, so a zero environment reproduces calm water bit
//! for bit. Their directions off the bow are formed from the (sin, cos) of the heading and of
//! the direction they come from ([`crate::fastmath::rel_sin_cos`]), not by a sine of the
//! angle difference: the heading's are at hand, and the direction's change only with the
//! conditions.

use crate::environment::Conditions;
use crate::forces::{Forces, Motion, PropellerState};
use crate::ship::Ship;
use crate::state::{Actuators, BodyVelocity, StateDot};

/// Forces by source at one instant (for output channels and tests).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ForceBreakdown {
    /// Hull forces.
    pub hull: Forces,
    /// Propeller: surge force (1 − t_P) T.
    pub propeller: Forces,
    /// Rudder forces.
    pub rudder: Forces,
    /// Wind forces.
    pub wind: Forces,
    /// Mean wave forces (drift / added resistance).
    pub waves: Forces,
    /// Propeller operating point.
    pub prop_state: PropellerState,
}

impl ForceBreakdown {
    /// Sum of all sources.
    #[inline]
    pub fn total(&self) -> Forces {
        self.hull + self.propeller + self.rudder + self.wind + self.waves
    }
}

/// All forces at heading `psi` \[rad\], water-relative body velocity `vel` and actual
/// actuators `act` (rudder angle, propeller speed) in conditions `cond`.
#[inline]
pub fn forces(
    ship: &Ship,
    cond: &Conditions,
    psi: f64,
    vel: BodyVelocity,
    act: &Actuators,
) -> ForceBreakdown {
    forces_with(ship, cond, || psi.sin_cos(), &mut Fresh, vel, act)
}

/// Where the right-hand side finds (sin, cos) of the directions the wind and the waves come
/// from: computed afresh ([`Fresh`]) or remembered per trajectory by the angle's bits
/// ([`crate::integrate::StepMemo`]); both give `from.sin_cos()` bit for bit.
pub(crate) trait FromTrig {
    /// (sin, cos) of the direction the wind comes from.
    fn wind_from(&mut self, from: f64) -> (f64, f64);
    /// (sin, cos) of the direction the waves come from.
    fn wave_from(&mut self, from: f64) -> (f64, f64);
}

/// [`FromTrig`] without memory.
pub(crate) struct Fresh;

/// (sin, cos) of the directions the wind and the waves come from, for a source that has them
/// without a trigonometric call: a weather field interpolates each direction as a vector, and
/// its normalised components are the (sin, cos) that `from.sin_cos()` would give (to
/// rounding). Calm: (0, 1), the direction 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Directions {
    /// (sin, cos) of the direction the wind comes from.
    pub wind_from: (f64, f64),
    /// (sin, cos) of the direction the waves come from.
    pub wave_from: (f64, f64),
}

impl FromTrig for Directions {
    #[inline]
    fn wind_from(&mut self, _from: f64) -> (f64, f64) {
        self.wind_from
    }
    #[inline]
    fn wave_from(&mut self, _from: f64) -> (f64, f64) {
        self.wave_from
    }
}

impl FromTrig for Fresh {
    #[inline]
    fn wind_from(&mut self, from: f64) -> (f64, f64) {
        from.sin_cos()
    }
    #[inline]
    fn wave_from(&mut self, from: f64) -> (f64, f64) {
        from.sin_cos()
    }
}

/// [`forces`] with (sin ψ, cos ψ) from `sin_cos_psi`, called only when a force needs it (wind
/// and waves, for their directions off the bow and the ship's velocity over ground): the
/// right-hand side passes the values it computes anyway for the kinematics. The directions
/// the wind and waves come from are fixed in the earth frame; their (sin, cos) come from
/// `dirs`, and the angle off the bow from [`crate::fastmath::rel_sin_cos`].
#[inline]
fn forces_with(
    ship: &Ship,
    cond: &Conditions,
    sin_cos_psi: impl FnOnce() -> (f64, f64),
    dirs: &mut impl FromTrig,
    vel: BodyVelocity,
    act: &Actuators,
) -> ForceBreakdown {
    let m = Motion::from_velocity(vel, ship.particulars.lpp);
    let (hull, prop_state, rudder) = ship.forces_motion(&m, act);
    let windy = cond.wind_speed > 0.0 && ship.wind.is_some();
    let wavy = cond.wave_height > 0.0;
    let (s, c) = if windy || wavy {
        sin_cos_psi()
    } else {
        (0.0, 1.0)
    };
    let mut wind = Forces::default();
    if let (true, Some(w)) = (windy, &ship.wind) {
        // Ship velocity over ground in body axes = relative + current.
        let cx = cond.current_north * c + cond.current_east * s;
        let cy = -cond.current_north * s + cond.current_east * c;
        let rel = crate::fastmath::rel_sin_cos(dirs.wind_from(cond.wind_from), (s, c));
        wind = w.forces_rel(cond.wind_speed, rel, vel.u + cx, vel.v + cy);
    }
    let waves = if wavy {
        let rel = crate::fastmath::rel_sin_cos(dirs.wave_from(cond.wave_from), (s, c));
        ship.waves.forces_rel(cond.wave_height, rel, m.speed)
    } else {
        Forces::default()
    };
    ForceBreakdown {
        hull,
        propeller: Forces {
            x: prop_state.thrust_x,
            y: 0.0,
            n: 0.0,
        },
        rudder,
        wind,
        waves,
        prop_state,
    }
}

/// Rigid-body accelerations from total forces (the 2×2 sway–yaw system uses the inverse
/// precomputed when the ship was built).
#[inline]
pub fn accelerations(ship: &Ship, vel: BodyVelocity, f: Forces) -> (f64, f64, f64) {
    let BodyVelocity { u, v, r } = vel;
    let i = &ship.inertia;
    let m = i.mass;
    let xg = ship.particulars.xg;
    let du = (f.x + (m + i.my) * v * r + xg * m * r * r) / (m + i.mx);
    let b1 = f.y - (m + i.mx) * u * r;
    let b2 = f.n - xg * m * u * r;
    let inv = &i.sway_yaw_inverse;
    let dv = inv[0] * b1 + inv[1] * b2;
    let dr = inv[2] * b1 + inv[3] * b2;
    (du, dv, dr)
}

/// The right-hand side: state derivative at heading `psi` \[rad\], water-relative body
/// velocity `vel` and actual actuators `act`, in `cond` (current).
#[inline]
pub fn derivatives(
    ship: &Ship,
    cond: &Conditions,
    psi: f64,
    vel: BodyVelocity,
    act: &Actuators,
) -> StateDot {
    derivatives_and_propeller(ship, cond, psi, vel, act).0
}

/// [`derivatives`] and the propeller's operating point of the same evaluation (for the
/// power of the state, [`crate::propulsion::power_at_advance`], without a second force
/// evaluation).
#[inline]
pub fn derivatives_and_propeller(
    ship: &Ship,
    cond: &Conditions,
    psi: f64,
    vel: BodyVelocity,
    act: &Actuators,
) -> (StateDot, PropellerState) {
    derivatives_sin_cos(ship, cond, psi.sin_cos(), &mut Fresh, vel, act)
}

/// [`derivatives_and_propeller`] with the directions the wind and the waves come from given by
/// their (sin, cos) in `dirs`; `cond.wind_from` and `cond.wave_from` are not read (a source
/// such as `weather::Sample::directed_conditions` leaves them NaN).
#[inline]
pub fn derivatives_and_propeller_directed(
    ship: &Ship,
    cond: &Conditions,
    mut dirs: Directions,
    psi: f64,
    vel: BodyVelocity,
    act: &Actuators,
) -> (StateDot, PropellerState) {
    derivatives_sin_cos(ship, cond, psi.sin_cos(), &mut dirs, vel, act)
}

/// [`derivatives_and_propeller`] with (sin ψ, cos ψ) given: `sin_cos_psi` must be the heading's
/// `psi.sin_cos()` (an integrator that already has it, [`crate::integrate::StepMemo`], saves
/// the call; the result is then bit for bit the same), and the wind's and waves' directions'
/// (sin, cos) from `dirs`.
#[inline]
pub(crate) fn derivatives_sin_cos(
    ship: &Ship,
    cond: &Conditions,
    sin_cos_psi: (f64, f64),
    dirs: &mut impl FromTrig,
    vel: BodyVelocity,
    act: &Actuators,
) -> (StateDot, PropellerState) {
    let (s, c) = sin_cos_psi;
    let all = forces_with(ship, cond, || (s, c), dirs, vel, act);
    let f = all.total();
    let BodyVelocity { u, v, r } = vel;
    let (mut du, mut dv, dr) = accelerations(ship, vel, f);
    let vn = u * c - v * s;
    let ve = u * s + v * c;
    let g = &cond.current_gradient;
    if g[0][0] != 0.0 || g[0][1] != 0.0 || g[1][0] != 0.0 || g[1][1] != 0.0 {
        // −(V_r · ∇) V_c in earth axes, rotated into body axes.
        let an = -(g[0][0] * vn + g[0][1] * ve);
        let ae = -(g[1][0] * vn + g[1][1] * ve);
        du += an * c + ae * s;
        dv += -an * s + ae * c;
    }
    (
        StateDot {
            x: vn + cond.current_north,
            y: ve + cond.current_east,
            psi: r,
            u: du,
            v: dv,
            r: dr,
        },
        all.prop_state,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::Conditions;

    /// Directions given as `from.sin_cos()` reproduce the plain right-hand side bit for bit
    /// (wind, waves and current, every built-in ship with wind areas), whatever the angle
    /// fields of the conditions hold.
    #[test]
    fn directed_derivatives_are_the_plain_ones() {
        for name in ["kvlcc2", "container300", "kvlcc2-empirical"] {
            let ship = Ship::load(name, "full").unwrap();
            let u0 = ship.particulars.approach_speed;
            let n = ship.self_propulsion_rps(u0).unwrap();
            for k in 0..40 {
                let cond = Conditions::from_user_units(
                    1.5,
                    k as f64 * 9.0,
                    25.0,
                    k as f64 * 17.0 - 100.0,
                    2.0,
                    k as f64 * 23.0,
                )
                .unwrap();
                let psi = k as f64 * 0.37 - 3.0;
                let vel =
                    BodyVelocity::new(0.9 * u0, 0.05 * u0 - 0.01 * k as f64, 0.001 * k as f64);
                let act = Actuators::new(0.3 - 0.02 * k as f64, n);
                let plain = derivatives_and_propeller(&ship, &cond, psi, vel, &act);
                let dirs = Directions {
                    wind_from: cond.wind_from.sin_cos(),
                    wave_from: cond.wave_from.sin_cos(),
                };
                let blind = Conditions {
                    wind_from: f64::NAN,
                    wave_from: f64::NAN,
                    ..cond
                };
                let directed =
                    derivatives_and_propeller_directed(&ship, &blind, dirs, psi, vel, &act);
                assert_eq!(format!("{plain:?}"), format!("{directed:?}"), "{name} {k}");
            }
        }
    }
}
