//! Force models. Each source returns [`Forces`] (surge X \[N\], sway Y \[N\], yaw N \[N m\] about
//! midship, body axes x forward, y starboard, N positive turning the bow to starboard), and the
//! total is their sum.
//!
//! The models sit behind small traits ([`HullModel`], [`PropellerModel`], [`RudderModel`]) so
//! that coefficient sets are interchangeable and each force can be tested alone. Inputs are the
//! *water-relative* surge `u`, midship sway `v` \[m/s\] and yaw rate `r` \[rad/s\].

pub mod empirical;
pub mod mmg;
pub mod waves;
pub mod wind;

use std::ops::{Add, AddAssign};

use crate::ship::Particulars;
use crate::state::{Actuators, BodyVelocity};

/// Surge force, sway force and yaw moment about midship.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Forces {
    /// Surge force, positive forward \[N\].
    pub x: f64,
    /// Sway force, positive to starboard \[N\].
    pub y: f64,
    /// Yaw moment about midship, positive bow to starboard \[N m\].
    pub n: f64,
}

impl Add for Forces {
    type Output = Forces;
    #[inline]
    fn add(self, o: Forces) -> Forces {
        Forces {
            x: self.x + o.x,
            y: self.y + o.y,
            n: self.n + o.n,
        }
    }
}

impl AddAssign for Forces {
    #[inline]
    fn add_assign(&mut self, o: Forces) {
        self.x += o.x;
        self.y += o.y;
        self.n += o.n;
    }
}

/// What the propeller model hands to the rudder model and to the power calculation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PropellerState {
    /// Effective surge force of the propeller, (1 - t_P) T \[N\].
    pub thrust_x: f64,
    /// Open-water thrust T \[N\].
    pub thrust: f64,
    /// Thrust coefficient K_T at the operating point \[-\].
    pub kt: f64,
    /// Advance ratio J_P \[-\].
    pub j: f64,
    /// Effective wake fraction factor 1 - w_P \[-\].
    pub one_minus_wp: f64,
    /// Propeller speed \[rev/s\].
    pub n: f64,
}

/// Water-relative motion with the quantities every force model needs, computed once per
/// right-hand-side evaluation (the hull scaling included, shared by hull and rudder).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Motion {
    /// Surge velocity \[m/s\].
    pub u: f64,
    /// Midship sway velocity \[m/s\].
    pub v: f64,
    /// Yaw rate \[rad/s\].
    pub r: f64,
    /// Speed U = √(u² + v²) \[m/s\].
    pub speed: f64,
    /// Drift angle at midship β = atan2(−v, u) \[rad\] (0 when U = 0).
    pub beta: f64,
    /// Non-dimensional yaw rate r' = r L / U (0 when U = 0).
    pub r_prime: f64,
    scaling: Option<HullScaling>,
}

impl Motion {
    /// Builds the motion for a ship of length `lpp` \[m\].
    #[inline]
    pub fn new(u: f64, v: f64, r: f64, lpp: f64) -> Motion {
        let speed = (u * u + v * v).sqrt();
        let mut m = if speed > 0.0 {
            Motion {
                u,
                v,
                r,
                speed,
                beta: crate::fastmath::atan2(-v, u),
                r_prime: r * lpp / speed,
                scaling: None,
            }
        } else {
            Motion {
                u,
                v,
                r,
                ..Default::default()
            }
        };
        m.scaling = m.compute_scaling(lpp);
        m
    }

    /// [`Motion::new`] from a [`BodyVelocity`].
    #[inline]
    pub fn from_velocity(vel: BodyVelocity, lpp: f64) -> Motion {
        Motion::new(vel.u, vel.v, vel.r, lpp)
    }

    /// The water-relative body velocity.
    #[inline]
    pub fn velocity(&self) -> BodyVelocity {
        BodyVelocity::new(self.u, self.v, self.r)
    }
}

/// Largest non-dimensional yaw rate |r'| = |r| L/U at which the hull polynomials are evaluated
/// as they stand. Beyond it (a turn tighter than a circle of one ship length, reached only as
/// the speed goes to zero while the ship still turns) they are evaluated with the speed
/// floored at U_s = |r| L / R'_max, see [`Motion::hull_scaling`].
pub const R_PRIME_MAX: f64 = 2.0;

/// Speed and non-dimensional velocities at which a hull polynomial is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullScaling {
    /// Scaling speed U_s \[m/s\] (forces ∝ U_s²).
    pub speed: f64,
    /// v' = v / U_s.
    pub v_prime: f64,
    /// r' = r L / U_s (|r'| ≤ R'_max).
    pub r_prime: f64,
}

impl Motion {
    /// Scaling for the hull polynomials (MMG, empirical, Kijima): (U, v/U, rL/U) while
    /// |r'| ≤ [`R_PRIME_MAX`] — bit for bit the usual prime system — and (U_s, v/U_s, ±R'_max)
    /// with U_s = |r| L / R'_max beyond, including U = 0 with r ≠ 0. Computed once in
    /// [`Motion::new`] (for the length given there) and shared by the hull and rudder models.
    ///
    /// Why: every term of the polynomials is U² × (v'ⁱ r'ʲ); the cubic r'³ term is r³L³/U and
    /// grows without bound as U → 0 at a finite yaw rate (the "1/U" of the cubic form). With
    /// the floor the forces scale like (|r| L)², the cross-flow scaling of a hull rotating
    /// in still water, and stay finite and continuous (the two branches agree at
    /// |r'| = R'_max). `None` when the ship neither moves nor turns (all hull forces vanish).
    #[inline]
    pub fn hull_scaling(&self) -> Option<HullScaling> {
        self.scaling
    }

    #[inline]
    fn compute_scaling(&self, lpp: f64) -> Option<HullScaling> {
        if self.speed > 0.0 && self.r_prime.abs() <= R_PRIME_MAX {
            Some(HullScaling {
                speed: self.speed,
                v_prime: self.v / self.speed,
                r_prime: self.r_prime,
            })
        } else if self.r != 0.0 && self.r.is_finite() {
            let us = self.r.abs() * lpp / R_PRIME_MAX;
            Some(HullScaling {
                speed: us,
                v_prime: self.v / us,
                r_prime: R_PRIME_MAX.copysign(self.r),
            })
        } else {
            None
        }
    }
}

impl PropellerState {
    /// The open-water operating point shared by the propeller models: advance ratio
    /// J = u (1 − w_P) / (n D_P), thrust T = ρ n² D_P⁴ K_T(J), effective surge force (1 − t) T.
    #[inline]
    pub fn open_water(
        p: &Particulars,
        u: f64,
        n: f64,
        one_minus_wp: f64,
        thrust_deduction: f64,
        kt: impl Fn(f64) -> f64,
    ) -> PropellerState {
        let dp = p.prop_diameter;
        let nd = n * dp;
        let ua = u * one_minus_wp;
        let j = if nd.abs() > 1e-12 { ua / nd } else { 0.0 };
        let kt = kt(j);
        let thrust = p.rho * nd * nd * dp * dp * kt;
        PropellerState {
            thrust_x: (1.0 - thrust_deduction) * thrust,
            thrust,
            kt,
            j,
            one_minus_wp,
            n,
        }
    }
}

/// Hull forces from the water-relative motion.
pub trait HullModel {
    /// Hull forces at surge `u`, midship sway `v` \[m/s\] and yaw rate `r` \[rad/s\].
    fn hull_forces(&self, u: f64, v: f64, r: f64) -> Forces;
    /// Hull forces from a precomputed [`Motion`] (override to reuse U, β, r').
    #[inline]
    fn hull_forces_motion(&self, m: &Motion) -> Forces {
        self.hull_forces(m.u, m.v, m.r)
    }
}

/// Propeller thrust.
pub trait PropellerModel {
    /// Propeller state at propeller speed `n` \[rev/s\] from a precomputed [`Motion`].
    fn propeller_motion(&self, p: &Particulars, m: &Motion, n: f64) -> PropellerState;
    /// Propeller state at water-relative (`u`, `v`, `r`) and propeller speed `n` \[rev/s\].
    #[inline]
    fn propeller(&self, p: &Particulars, u: f64, v: f64, r: f64, n: f64) -> PropellerState {
        self.propeller_motion(p, &Motion::new(u, v, r, p.lpp), n)
    }
    /// Open-water torque coefficient K_Q(J), if the model has one (default: none).
    fn torque_coefficient(&self, _j: f64) -> Option<f64> {
        None
    }
}

/// Rudder forces.
pub trait RudderModel {
    /// Rudder forces at the actual rudder angle of `act` (positive = starboard turn) from a
    /// precomputed [`Motion`].
    fn rudder_forces_motion(
        &self,
        p: &Particulars,
        m: &Motion,
        act: &Actuators,
        prop: &PropellerState,
    ) -> Forces;
    /// Rudder forces at the water-relative body velocity `vel` and rudder angle `delta` \[rad\].
    #[inline]
    fn rudder_forces(
        &self,
        p: &Particulars,
        vel: BodyVelocity,
        delta: f64,
        prop: &PropellerState,
    ) -> Forces {
        self.rudder_forces_motion(
            p,
            &Motion::from_velocity(vel, p.lpp),
            &Actuators::new(delta, prop.n),
            prop,
        )
    }
}
