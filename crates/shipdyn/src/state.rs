//! Plain state, order and derivative structs (`Copy`, SI units).

/// Full simulation state: rigid-body motion plus actuator states.
///
/// `u`, `v` are *water-relative* velocities (equal to over-ground velocities in still water);
/// `x`, `y` is the midship position over ground. `psi` is kept continuous (not wrapped) so
/// heading changes can be read off directly; wrap it with [`crate::units::wrap_pi`] for display.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ShipState {
    /// Time \[s\].
    pub t: f64,
    /// North position of midship \[m\].
    pub x: f64,
    /// East position of midship \[m\].
    pub y: f64,
    /// Heading, clockwise from north \[rad\], continuous.
    pub psi: f64,
    /// Surge velocity through the water \[m/s\].
    pub u: f64,
    /// Sway velocity of midship through the water, positive to starboard \[m/s\].
    pub v: f64,
    /// Yaw rate, positive to starboard \[rad/s\].
    pub r: f64,
    /// Actual rudder angle, positive = starboard turn \[rad\].
    pub delta: f64,
    /// Actual propeller speed \[rev/s\].
    pub n: f64,
}

impl ShipState {
    /// Straight-ahead state at speed `u` \[m/s\], heading `psi` \[rad\] and propeller speed `n`.
    pub fn straight(u: f64, psi: f64, n: f64) -> Self {
        ShipState {
            u,
            psi,
            n,
            ..Default::default()
        }
    }

    /// Speed through the water \[m/s\].
    #[inline]
    pub fn speed(&self) -> f64 {
        (self.u * self.u + self.v * self.v).sqrt()
    }

    /// True when every component is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.t.is_finite()
            && self.x.is_finite()
            && self.y.is_finite()
            && self.psi.is_finite()
            && self.u.is_finite()
            && self.v.is_finite()
            && self.r.is_finite()
            && self.delta.is_finite()
            && self.n.is_finite()
    }
}

/// Actuator orders: what the helmsman/engine telegraph asks for.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Orders {
    /// Ordered rudder angle \[rad\], positive = starboard turn (saturated at the ship's limit).
    pub rudder: f64,
    /// Ordered propeller speed \[rev/s\].
    pub n: f64,
}

/// Time derivative of the rigid-body part of the state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StateDot {
    /// dx/dt, north velocity over ground \[m/s\].
    pub x: f64,
    /// dy/dt, east velocity over ground \[m/s\].
    pub y: f64,
    /// dψ/dt \[rad/s\].
    pub psi: f64,
    /// du/dt \[m/s²\].
    pub u: f64,
    /// dv/dt \[m/s²\].
    pub v: f64,
    /// dr/dt \[rad/s²\].
    pub r: f64,
}

/// Water-relative body velocity: what the force models see of the ship's motion.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyVelocity {
    /// Surge velocity through the water \[m/s\].
    pub u: f64,
    /// Sway velocity of midship through the water, positive to starboard \[m/s\].
    pub v: f64,
    /// Yaw rate, positive to starboard \[rad/s\].
    pub r: f64,
}

impl BodyVelocity {
    /// Surge `u`, sway `v` \[m/s\] and yaw rate `r` \[rad/s\].
    #[inline]
    pub const fn new(u: f64, v: f64, r: f64) -> Self {
        BodyVelocity { u, v, r }
    }
}

/// Actual actuator values at one instant: rudder angle with its sine and cosine (computed once
/// and shared by every right-hand-side evaluation at the same angle, see [`Actuators::at`]) and
/// propeller speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuators {
    delta: f64,
    sin_delta: f64,
    cos_delta: f64,
    n: f64,
}

impl Default for Actuators {
    fn default() -> Self {
        Actuators::new(0.0, 0.0)
    }
}

impl Actuators {
    /// Rudder angle `delta` \[rad\] (positive = starboard turn) and propeller speed `n` \[rev/s\].
    #[inline]
    pub fn new(delta: f64, n: f64) -> Self {
        let (sin_delta, cos_delta) = delta.sin_cos();
        Actuators {
            delta,
            sin_delta,
            cos_delta,
            n,
        }
    }

    /// The actuators at another rudder angle and propeller speed, reusing this value's sine
    /// and cosine when the angle is the same (bit for bit what [`Actuators::new`] gives).
    #[inline]
    pub fn at(&self, delta: f64, n: f64) -> Self {
        if delta.to_bits() == self.delta.to_bits() {
            Actuators { n, ..*self }
        } else {
            Actuators::new(delta, n)
        }
    }

    /// Rudder angle \[rad\].
    #[inline]
    pub fn delta(&self) -> f64 {
        self.delta
    }

    /// (sin δ, cos δ).
    #[inline]
    pub fn sin_cos_delta(&self) -> (f64, f64) {
        (self.sin_delta, self.cos_delta)
    }

    /// Propeller speed \[rev/s\].
    #[inline]
    pub fn n(&self) -> f64 {
        self.n
    }
}

impl ShipState {
    /// The water-relative body velocity (u, v, r).
    #[inline]
    pub fn velocity(&self) -> BodyVelocity {
        BodyVelocity::new(self.u, self.v, self.r)
    }

    /// The actual actuator values (δ, n).
    #[inline]
    pub fn actuators(&self) -> Actuators {
        Actuators::new(self.delta, self.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actuators_reuse_the_rudder_trigonometry_bit_for_bit() {
        let a = Actuators::new(0.4, 1.5);
        for (d, n) in [(0.4, 2.0), (0.41, 1.5), (-0.4, 1.5), (0.0, 0.0)] {
            let b = a.at(d, n);
            assert_eq!(b, Actuators::new(d, n));
            assert_eq!(b.delta(), d);
            assert_eq!(b.n(), n);
            let (s, c) = b.sin_cos_delta();
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (d.sin().to_bits(), d.cos().to_bits())
            );
        }
        let s = ShipState {
            u: 1.0,
            v: 2.0,
            r: 3.0,
            delta: 0.2,
            n: 4.0,
            ..Default::default()
        };
        assert_eq!(s.velocity(), BodyVelocity::new(1.0, 2.0, 3.0));
        assert_eq!(s.actuators(), Actuators::new(0.2, 4.0));
    }
}
