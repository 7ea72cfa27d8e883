//! Hull lateral force and yaw moment of Kijima, Katsuno, Nakiri & Furukawa (1990), "On the
//! manoeuvring performance of a ship with the parameter of loading condition", J. Soc. Naval
//! Arch. Japan 168:141–148 — the second empirical hull model (`[hull] model = "kijima"`).
//!
//! Kijima's regressions are written in the drift angle β and r' = rL/U, MMG scaling
//! (Y' = Y/(½ρLdU²), N' = N/(½ρL²dU²)), with quadratic (not cubic) nonlinear terms:
//!
//! ```text
//! Y'_H = Y'_β β + Y'_r r' + Y'_ββ β|β| + Y'_rr r'|r'| + (Y'_ββr β + Y'_βrr r') β r'
//! N'_H = N'_β β + N'_r r' + N'_ββ β|β| + N'_rr r'|r'| + (N'_ββr β + N'_βrr r') β r'
//! ```
//!
//! β = atan2(−v, u) at midship, so Y'_β = −Y'_v and N'_β = −N'_v of the v' form. Every term
//! is at most quadratic in (β, r') times U², so U² r'² = r² L² stays finite as U → 0; the
//! speed floor of [`crate::forces::Motion::hull_scaling`] is applied as for the other hulls.
//!
//! The paper gives Y and N only. Surge force, resistance and added masses are the seed 000
//! ones of [`super::EmpiricalHull`] (Ankudinov X'_vv, X'_vr, X'_rr; Holtrop–Mennen
//! resistance; Clarke added masses), so that the two empirical hulls differ exactly in the
//! lateral force and yaw moment. Kijima used Motora's charts for the added masses, which are
//! not formulas; Clarke's regressions stand in for them.

use super::holtrop::EmpiricalHullFile;
use super::hull::EmpiricalHull;
use crate::error::Result;
use crate::forces::{Forces, HullModel, Motion};
use crate::ship::{AddedMasses, Particulars};

use std::f64::consts::PI;

/// Kijima et al. (1990) derivatives, MMG scaling, β form (k = 2d/L).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KijimaDerivatives {
    /// Y'_β = (π/2) k + 1.4 C_B B/L.
    pub y_b: f64,
    /// Y'_r = (m' + m'_x) − 1.5 C_B B/L: Kijima regresses the total Y'_r − (m' + m'_x)
    /// = −1.5 C_B B/L; the centripetal (m + m_x) u r is added by the equations of motion, so the
    /// hull keeps the rest (KVLCC2: 0.095; captive MMG set 0.083).
    pub y_r: f64,
    /// N'_β = k.
    pub n_b: f64,
    /// N'_r = −0.54 k + k².
    pub n_r: f64,
    /// Y'_ββ = 2.5 d(1 − C_B)/B + 0.5.
    pub y_bb: f64,
    /// Y'_rr = 0.343 d C_B/B − 0.07.
    pub y_rr: f64,
    /// Y'_ββr = 5.95 d(1 − C_B)/B (KVLCC2: 0.405; captive Y'_vvr 0.379).
    pub y_bbr: f64,
    /// Y'_βrr = 0.65 − 1.5 d C_B/B (**sign set by the physics**).
    ///
    /// Decision: copies print 1.5 d C_B/B − 0.65, negative for every usual hull (−0.214 for
    /// KVLCC2), i.e. a β r'² force pushing the stern out of the turn. In the v' form that is
    /// Y'_vrr = −Y'_βrr > 0, against the captive value (−0.391), Ankudinov's Y'_v/2.5 and
    /// every other regression, and against cross-flow drag (the lateral force of a yawing
    /// hull in drift opposes the drift). The magnitude is kept, the sign follows the physics.
    pub y_brr: f64,
    /// N'_ββ = −0.96 d(1 − C_B)/B + 0.066.
    pub n_bb: f64,
    /// N'_rr = 0.5 C_B B/L − 0.09 (negative for C_B B/L < 0.18: yaw damping).
    pub n_rr: f64,
    /// N'_ββr = −(0.5 d C_B/B − 0.05) (**sign set by the physics**).
    ///
    /// Decision: the printed 0.5 d C_B/B − 0.05 is positive for every usual hull (+0.095 for
    /// KVLCC2): a β² r' moment that turns the bow further into the turn. In the v' form this
    /// is N'_vvr, measured −0.294 on KVLCC2 and negative in Lee's (−0.011 L² units = −0.167
    /// MMG) and Yoshimura's regressions; yaw damping in a drifting turn requires it ≤ 0.
    pub n_bbr: f64,
    /// N'_βrr = −[57.5 (C_B B/L)² − 18.4 C_B B/L + 1.6] (negative for every C_B B/L: the
    /// quadratic has no real root; in the v' form N'_vrr = −N'_βrr > 0, the sign of the
    /// KVLCC2 captive value +0.055).
    pub n_brr: f64,
}

impl KijimaDerivatives {
    /// From L, B, d \[m\], C_B and the non-dimensional mass m' = ∇/(½L²d) and surge added
    /// mass m'_x (MMG scaling).
    pub fn new(l: f64, b: f64, d: f64, cb: f64, m_prime: f64, mx_prime: f64) -> Self {
        let k = 2.0 * d / l;
        let cbbl = cb * b / l;
        let d1cb_b = d * (1.0 - cb) / b;
        let dcb_b = d * cb / b;
        KijimaDerivatives {
            y_b: 0.5 * PI * k + 1.4 * cbbl,
            y_r: m_prime + mx_prime - 1.5 * cbbl,
            n_b: k,
            n_r: -0.54 * k + k * k,
            y_bb: 2.5 * d1cb_b + 0.5,
            y_rr: 0.343 * dcb_b - 0.07,
            y_bbr: 5.95 * d1cb_b,
            y_brr: 0.65 - 1.5 * dcb_b,
            n_bb: -0.96 * d1cb_b + 0.066,
            n_rr: 0.5 * cbbl - 0.09,
            n_bbr: -(0.5 * dcb_b - 0.05),
            n_brr: -(57.5 * cbbl * cbbl - 18.4 * cbbl + 1.6),
        }
    }
}

/// `[hull] model = "kijima"`: Kijima et al. (1990) Y and N, seed 000 surge force.
#[derive(Debug, Clone)]
pub struct KijimaHull {
    /// The derivatives.
    pub k: KijimaDerivatives,
    /// The seed 000 hull, for the surge force, resistance, form data and added masses.
    pub base: EmpiricalHull,
    half_rho_l_d: f64,
    lpp: f64,
}

impl KijimaHull {
    /// From the particulars and the hull-form block (the same fields as `model =
    /// "empirical"`).
    pub fn new(f: &EmpiricalHullFile, p: &Particulars) -> Result<KijimaHull> {
        let base = EmpiricalHull::new(f, p)?;
        let q = 0.5 * p.rho * p.lpp * p.lpp * p.draft;
        let m_prime = p.rho * p.displacement / q;
        let mx_prime = base.added_masses().mx / q;
        Ok(KijimaHull {
            k: KijimaDerivatives::new(p.lpp, p.beam, p.draft, p.cb, m_prime, mx_prime),
            base,
            half_rho_l_d: 0.5 * p.rho * p.lpp * p.draft,
            lpp: p.lpp,
        })
    }

    /// Added masses (Clarke, as the seed 000 hull).
    pub fn added_masses(&self) -> AddedMasses {
        self.base.added_masses()
    }
}

impl HullModel for KijimaHull {
    #[inline]
    fn hull_forces(&self, u: f64, v: f64, r: f64) -> Forces {
        self.hull_forces_motion(&Motion::new(u, v, r, self.lpp))
    }

    /// Kijima's polynomial at β = atan2(−v, |u|) (the drift angle mirrored for a ship moving
    /// astern, where the regression does not apply: the forces stay bounded and continuous
    /// through u = 0, and a ship going straight astern feels no lateral force) and at the
    /// floored scaling of [`Motion::hull_scaling`].
    #[inline]
    fn hull_forces_motion(&self, m: &Motion) -> Forces {
        let x = self.base.surge_force(m.u, m.v, m.r);
        let Some(s) = m.hull_scaling() else {
            return Forces { x, y: 0.0, n: 0.0 };
        };
        let c = &self.k;
        let beta = if m.u >= 0.0 {
            m.beta
        } else {
            crate::fastmath::atan2(-m.v, -m.u)
        };
        let rp = s.r_prime;
        let y = c.y_b * beta
            + c.y_r * rp
            + c.y_bb * beta * beta.abs()
            + c.y_rr * rp * rp.abs()
            + (c.y_bbr * beta + c.y_brr * rp) * beta * rp;
        let n = c.n_b * beta
            + c.n_r * rp
            + c.n_bb * beta * beta.abs()
            + c.n_rr * rp * rp.abs()
            + (c.n_bbr * beta + c.n_brr * rp) * beta * rp;
        let q = self.half_rho_l_d * s.speed * s.speed;
        Forces {
            x,
            y: q * y,
            n: q * self.lpp * n,
        }
    }
}
