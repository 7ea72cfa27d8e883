//! MMG standard method (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37–52).
//!
//! Non-dimensionalisation (their eq. 3, origin at midship):
//! X', Y' = X / (½ ρ L d U²), N' = N / (½ ρ L² d U²), v' = v_m / U, r' = r L / U,
//! U = √(u² + v_m²). Rudder and hull-interaction lever arms x_R = x'_R L, x_H = x'_H L are
//! dimensional in the force formulas.

use serde::Deserialize;

use super::{Forces, HullModel, Motion, PropellerModel, PropellerState, RudderModel};
use crate::error::{short_number, Error, Result};
use crate::ship::Particulars;
use crate::state::Actuators;

/// Every field within `[lo, hi]` (NaN and infinities fail), else an error naming the block,
/// the field, the value and the range.
pub(crate) fn check_ranges(block: &str, fields: &[(&str, f64, (f64, f64))]) -> Result<()> {
    for &(name, v, (lo, hi)) in fields {
        if !(v >= lo && v <= hi) {
            return Err(Error::invalid(
                &format!("{block}.{name}"),
                short_number(v),
                &format!("expected {lo} <= {name} <= {hi}"),
            ));
        }
    }
    Ok(())
}

// Ship-file ranges of the MMG coefficients: physically generous, so that only a wild value
// (another non-dimensionalisation, a slipped decimal point, 1e308) is refused, which used to
// end as a diverged run. Based on the spread of published sets in this non-dimensionalisation
// (MMG, origin at midship, L = Lpp): KVLCC2 (Yasukawa & Yoshimura 2015, Tables 1-4, the
// bundled set), and the training ship Seiun Maru (C_B 0.51) and a Rhine motor ship (C_B 0.90,
// L/B 9.6) from the Yoshimura & Masumoto (2012) database and regressions. Over those:
// |Y'_v, Y'_r, N'_v, N'_r| <= 0.32, |X'_vv, X'_vr, X'_rr| <= 0.36 (0.355 the largest X'_rr
// quoted for Seiun Maru), the third- and fourth-order terms <= 1.61 (Y'_vvv), m'_x 0.009-0.022,
// m'_y 0.04-0.22, J'_z <= 0.011, R'_0 0.016-0.026, k_t = [0.29..0.40, -0.28..-0.40, -0.14..0],
// C1 2, C2 1.1-1.6, t_R 0.34-0.39, a_H 0.24-0.41, x'_H -0.40..-0.46, epsilon 1.03-2.47,
// kappa 0.48-0.68, l'_R -0.71..-0.95, gamma_R 0.31-0.64, f_alpha 2.45-2.88. Each range is 5 to
// 10 times the largest published magnitude (the rudder and propeller factors, which have
// physical limits, to those limits: a fraction in [0, 1], a position inside the hull aft of
// midship, a lift slope below the 2 pi of thin-aerofoil theory, here 7).
/// Largest |X'_vv|, |X'_vr|, |X'_rr| and first-order |Y'|, |N'| derivative accepted.
pub const MAX_LOW_ORDER: f64 = 2.0;
/// Largest |coefficient| of a third- or fourth-order hull term accepted.
pub const MAX_HIGH_ORDER: f64 = 10.0;
// The ranges as (lo, hi) pairs (constants, so that the validation below is one table).
const LOW: (f64, f64) = (-MAX_LOW_ORDER, MAX_LOW_ORDER);
const HIGH: (f64, f64) = (-MAX_HIGH_ORDER, MAX_HIGH_ORDER);
const KT_SLOPE: (f64, f64) = (-2.0, 2.0);
const KQ_SLOPE: (f64, f64) = (-1.0, 1.0);
const AFT_OF_MIDSHIP: (f64, f64) = (-0.6, 0.0);
const RUDDER_POSITION: (f64, f64) = (-0.6, -0.3);
const RUDDER_LEVER: (f64, f64) = (-2.0, 0.0);

/// MMG hull coefficients and added masses (all non-dimensional, MMG scaling above).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct MmgHullCoefficients {
    /// m'_x, surge added mass.
    pub mx_prime: f64,
    /// m'_y, sway added mass.
    pub my_prime: f64,
    /// J'_z, yaw added moment of inertia.
    pub jz_prime: f64,
    /// R'_0, straight-ahead resistance coefficient at the approach speed.
    pub r0_prime: f64,
    pub x_vv: f64,
    pub x_vr: f64,
    pub x_rr: f64,
    pub x_vvvv: f64,
    pub y_v: f64,
    pub y_r: f64,
    pub y_vvv: f64,
    pub y_vvr: f64,
    pub y_vrr: f64,
    pub y_rrr: f64,
    pub n_v: f64,
    pub n_r: f64,
    pub n_vvv: f64,
    pub n_vvr: f64,
    pub n_vrr: f64,
    pub n_rrr: f64,
}

impl MmgHullCoefficients {
    pub(crate) fn validate(&self) -> Result<()> {
        let c = self;
        check_ranges(
            "hull",
            &[
                ("mx_prime", c.mx_prime, (0.0, 0.2)),
                ("my_prime", c.my_prime, (0.0, 2.0)),
                ("jz_prime", c.jz_prime, (0.0, 0.2)),
                ("r0_prime", c.r0_prime, (0.0, 0.2)),
                ("x_vv", c.x_vv, LOW),
                ("x_vr", c.x_vr, LOW),
                ("x_rr", c.x_rr, LOW),
                ("x_vvvv", c.x_vvvv, HIGH),
                ("y_v", c.y_v, LOW),
                ("y_r", c.y_r, LOW),
                ("y_vvv", c.y_vvv, HIGH),
                ("y_vvr", c.y_vvr, HIGH),
                ("y_vrr", c.y_vrr, HIGH),
                ("y_rrr", c.y_rrr, HIGH),
                ("n_v", c.n_v, LOW),
                ("n_r", c.n_r, LOW),
                ("n_vvv", c.n_vvv, HIGH),
                ("n_vvr", c.n_vvr, HIGH),
                ("n_vrr", c.n_vrr, HIGH),
                ("n_rrr", c.n_rrr, HIGH),
            ],
        )
    }
}

/// MMG hull polynomial with its dimensional factors precomputed.
#[derive(Debug, Clone)]
pub struct MmgHull {
    /// The coefficient set.
    pub c: MmgHullCoefficients,
    pub(crate) half_rho_l_d: f64,
    pub(crate) lpp: f64,
}

impl MmgHull {
    /// Binds a coefficient set to particulars.
    pub fn new(c: MmgHullCoefficients, p: &Particulars) -> Self {
        MmgHull {
            c,
            half_rho_l_d: 0.5 * p.rho * p.lpp * p.draft,
            lpp: p.lpp,
        }
    }
}

impl MmgHull {
    /// Added masses from m'_x, m'_y, J'_z (MMG scaling).
    pub fn added_masses(&self, p: &Particulars) -> crate::ship::AddedMasses {
        let q = 0.5 * p.rho * p.lpp * p.lpp * p.draft;
        crate::ship::AddedMasses {
            mx: self.c.mx_prime * q,
            my: self.c.my_prime * q,
            jz: self.c.jz_prime * q * p.lpp * p.lpp,
        }
    }
}

impl MmgHullCoefficients {
    /// The non-dimensional hull forces (X'_H, Y'_H, N'_H) at (v', r'), Yasukawa & Yoshimura
    /// (2015) eq. 8 (see [`MmgHull`]'s `hull_forces`). One expression for the scalar path and
    /// the lockstep lanes ([`crate::lanes`]), so both round alike.
    #[inline(always)]
    pub(crate) fn polynomial(&self, vp: f64, rp: f64) -> (f64, f64, f64) {
        let c = self;
        let v2 = vp * vp;
        let r2 = rp * rp;
        let xh = -c.r0_prime + c.x_vv * v2 + c.x_vr * vp * rp + c.x_rr * r2 + c.x_vvvv * v2 * v2;
        let yh = c.y_v * vp
            + c.y_r * rp
            + c.y_vvv * v2 * vp
            + c.y_vvr * v2 * rp
            + c.y_vrr * vp * r2
            + c.y_rrr * r2 * rp;
        let nh = c.n_v * vp
            + c.n_r * rp
            + c.n_vvv * v2 * vp
            + c.n_vvr * v2 * rp
            + c.n_vrr * vp * r2
            + c.n_rrr * r2 * rp;
        (xh, yh, nh)
    }
}

impl HullModel for MmgHull {
    /// Yasukawa & Yoshimura (2015) eq. 8:
    /// X'_H = −R'_0 + X'_vv v'² + X'_vr v' r' + X'_rr r'² + X'_vvvv v'⁴,
    /// Y'_H = Y'_v v' + Y'_r r' + Y'_vvv v'³ + Y'_vvr v'² r' + Y'_vrr v' r'² + Y'_rrr r'³, N'_H alike.
    #[inline]
    fn hull_forces(&self, u: f64, v: f64, r: f64) -> Forces {
        self.hull_forces_motion(&Motion::new(u, v, r, self.lpp))
    }

    /// Evaluated at [`Motion::hull_scaling`]: the polynomial as published while |r'| ≤ 2, with
    /// the speed floored at |r| L / 2 beyond (finite forces as U → 0 while turning).
    #[inline]
    fn hull_forces_motion(&self, m: &Motion) -> Forces {
        let Some(s) = m.hull_scaling() else {
            return Forces::default();
        };
        let (xh, yh, nh) = self.c.polynomial(s.v_prime, s.r_prime);
        let q = self.half_rho_l_d * s.speed * s.speed;
        Forces {
            x: q * xh,
            y: q * yh,
            n: q * self.lpp * nh,
        }
    }
}

/// MMG propeller: K_T(J) quadratic, thrust deduction and the C1/C2 manoeuvring wake.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MmgPropeller {
    /// Thrust deduction factor t_P.
    pub t_p: f64,
    /// Wake fraction straight ahead w_P0.
    pub w_p0: f64,
    /// K_T polynomial coefficients \[k0, k1, k2\]: K_T = k0 + k1 J + k2 J².
    pub k_t: [f64; 3],
    /// Propeller position x'_P = x_P / L (negative aft of midship).
    pub xp_prime: f64,
    /// K_Q polynomial coefficients \[q0, q1, q2\] (optional; needed for torque, power, fuel).
    pub k_q: Option<[f64; 3]>,
    /// Wake-change coefficient C1.
    pub c1: f64,
    /// C2 for β_P > 0.
    pub c2_beta_pos: f64,
    /// C2 for β_P ≤ 0.
    pub c2_beta_neg: f64,
}

impl MmgPropeller {
    pub(crate) fn validate(&self) -> Result<()> {
        let [k0, k1, k2] = self.k_t;
        // K_T(0) = k0 is the bollard-pull thrust coefficient: a propeller that does not push
        // at J = 0 can hold no speed (every approach speed would fail later, far from here).
        if !(k0.is_finite() && k0 > 0.0) {
            return Err(Error::invalid(
                "propeller.k_t",
                format!("[{k0}, {k1}, {k2}]"),
                "expected K_T(J = 0) = k_t[0] > 0 (a propeller that pushes at bollard pull)",
            ));
        }
        check_ranges(
            "propeller",
            &[
                ("k_t[0]", k0, (0.0, 1.0)),
                ("k_t[1]", k1, KT_SLOPE),
                ("k_t[2]", k2, KT_SLOPE),
                ("xp_prime", self.xp_prime, AFT_OF_MIDSHIP),
                ("c1", self.c1, (0.0, 10.0)),
                ("c2_beta_pos", self.c2_beta_pos, (0.0, 5.0)),
                ("c2_beta_neg", self.c2_beta_neg, (0.0, 5.0)),
            ],
        )?;
        if let Some([q0, q1, q2]) = self.k_q {
            check_ranges(
                "propeller",
                &[
                    ("k_q[0]", q0, (0.0, 0.2)),
                    ("k_q[1]", q1, KQ_SLOPE),
                    ("k_q[2]", q2, KQ_SLOPE),
                ],
            )?;
        }
        if !(0.0..1.0).contains(&self.t_p) {
            return Err(Error::invalid(
                "propeller.t_p",
                self.t_p,
                "expected 0 <= t_P < 1",
            ));
        }
        if !(0.0..1.0).contains(&self.w_p0) {
            return Err(Error::invalid(
                "propeller.w_p0",
                self.w_p0,
                "expected 0 <= w_P0 < 1",
            ));
        }
        Ok(())
    }

    /// Open-water thrust coefficient K_T(J).
    #[inline]
    pub fn kt(&self, j: f64) -> f64 {
        self.k_t[0] + j * (self.k_t[1] + j * self.k_t[2])
    }
}

impl PropellerModel for MmgPropeller {
    fn torque_coefficient(&self, j: f64) -> Option<f64> {
        self.k_q.map(|q| q[0] + j * (q[1] + j * q[2]))
    }

    /// Yasukawa & Yoshimura (2015) eqs. 14–16:
    /// X_P = (1 − t_P) ρ n² D_P⁴ K_T(J_P), J_P = u (1 − w_P) / (n D_P),
    /// (1 − w_P) = (1 − w_P0) \[1 + (1 − exp(−C1 |β_P|)) (C2 − 1)\], β_P = β − x'_P r',
    /// β = atan(−v_m / u); C2 depends on the sign of β_P.
    #[inline]
    fn propeller_motion(&self, p: &Particulars, m: &Motion, n: f64) -> PropellerState {
        let beta_p = m.beta - self.xp_prime * m.r_prime;
        let c2 = if beta_p > 0.0 {
            self.c2_beta_pos
        } else {
            self.c2_beta_neg
        };
        let one_minus_wp =
            (1.0 - self.w_p0) * (1.0 + (1.0 - (-self.c1 * beta_p.abs()).exp()) * (c2 - 1.0));
        PropellerState::open_water(p, m.u, n, one_minus_wp, self.t_p, |j| self.kt(j))
    }
}

/// Advance ratio below which the rudder slipstream is evaluated without J in a denominator.
const MIN_J_FORM: f64 = 0.01;

/// MMG rudder: slipstream-accelerated inflow and flow straightening.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MmgRudder {
    /// Steering resistance deduction factor t_R.
    pub t_r: f64,
    /// Rudder force increase factor a_H.
    pub a_h: f64,
    /// Position of the additional lateral force x'_H.
    pub xh_prime: f64,
    /// Rudder position x'_R.
    pub xr_prime: f64,
    /// Wake ratio rudder/propeller ε = (1 − w_R)/(1 − w_P).
    pub epsilon: f64,
    /// Propeller slipstream coefficient κ.
    pub kappa: f64,
    /// Effective longitudinal rudder coordinate l'_R.
    pub lr_prime: f64,
    /// Flow-straightening coefficient for β_R < 0.
    pub gamma_r_beta_neg: f64,
    /// Flow-straightening coefficient for β_R > 0.
    pub gamma_r_beta_pos: f64,
    /// Rudder normal-force gradient f_α \[1/rad\].
    pub f_alpha: f64,
}

impl MmgRudder {
    pub(crate) fn validate(&self) -> Result<()> {
        if !(self.f_alpha.is_finite() && self.f_alpha > 0.0) {
            return Err(Error::invalid(
                "rudder.f_alpha",
                self.f_alpha,
                "expected f_alpha > 0",
            ));
        }
        check_ranges(
            "rudder",
            &[
                ("t_r", self.t_r, (0.0, 0.9)),
                ("a_h", self.a_h, (0.0, 1.0)),
                ("xh_prime", self.xh_prime, AFT_OF_MIDSHIP),
                ("xr_prime", self.xr_prime, RUDDER_POSITION),
                ("epsilon", self.epsilon, (0.1, 3.0)),
                ("kappa", self.kappa, (0.0, 1.0)),
                ("lr_prime", self.lr_prime, RUDDER_LEVER),
                ("gamma_r_beta_neg", self.gamma_r_beta_neg, (0.0, 2.0)),
                ("gamma_r_beta_pos", self.gamma_r_beta_pos, (0.0, 2.0)),
                ("f_alpha", self.f_alpha, (0.0, 7.0)),
            ],
        )
    }
}

impl RudderModel for MmgRudder {
    /// Yasukawa & Yoshimura (2015) eqs. 23–46:
    /// u_R = ε u (1 − w_P) √(η {1 + κ (√(1 + 8 K_T/(π J²)) − 1)}² + (1 − η)), η = D_P / H_R,
    /// v_R = U γ_R β_R, β_R = β − l'_R r', α_R = δ − atan(v_R / u_R),
    /// F_N = ½ ρ A_R f_α (u_R² + v_R²) sin α_R,
    /// X_R = −(1 − t_R) F_N sin δ, Y_R = −(1 + a_H) F_N cos δ, N_R = −(x_R + a_H x_H) F_N cos δ.
    ///
    /// Below J = 0.01 (bollard pull, u through zero, astern) the slipstream is evaluated in a
    /// form without J in a denominator (equal for J > 0), and a negative K_T (propeller
    /// windmilling) adds no slipstream; the old floor J ≥ 10⁻⁶ gave u_R ≈ 10⁵ u there.
    #[inline]
    fn rudder_forces_motion(
        &self,
        p: &Particulars,
        m: &Motion,
        act: &Actuators,
        prop: &PropellerState,
    ) -> Forces {
        // The speed and r' of the prime system, floored as for the hull when |r'| > R'_max
        // (identical below), so that v_R stays finite as U → 0 in a turn.
        let Some(s) = m.hull_scaling() else {
            return Forces::default();
        };
        let u = m.u;
        // Beyond the floor the drift angle is replaced by −v/U_s (its small-angle value):
        // U_s β_R = −v − l'_R r L is then the lateral inflow of a rotating hull, bounded by the
        // rudder's own speed, where β (up to ±π) would make it several times larger.
        let beta = if s.speed == m.speed {
            m.beta
        } else {
            -s.v_prime
        };
        let beta_r = beta - self.lr_prime * s.r_prime;
        let gamma = if beta_r < 0.0 {
            self.gamma_r_beta_neg
        } else {
            self.gamma_r_beta_pos
        };
        let v_r = s.speed * gamma * beta_r;
        let eta = p.prop_diameter / p.rudder_span;
        let u_r = if prop.j >= MIN_J_FORM {
            let j = prop.j;
            let load = (1.0 + 8.0 * prop.kt.max(0.0) / (std::f64::consts::PI * j * j)).sqrt() - 1.0;
            let slip = 1.0 + self.kappa * load;
            self.epsilon * u * prop.one_minus_wp * (eta * slip * slip + (1.0 - eta)).sqrt()
        } else {
            // The same expression without J in a denominator, u_A {1 + κ (√(1 + C) − 1)} =
            // (1 − κ) u_A + κ √(u_A² + 8 K_T (n D)²/π): equal for J > 0, finite at bollard pull
            // and when u passes through zero (where the form above grows like 1/J).
            let u_a = u * prop.one_minus_wp;
            let nd = prop.n * p.prop_diameter;
            let jet = (u_a * u_a + 8.0 / std::f64::consts::PI * prop.kt.max(0.0) * nd * nd).sqrt();
            let u_slip = (1.0 - self.kappa) * u_a + self.kappa * jet;
            self.epsilon * (eta * u_slip * u_slip + (1.0 - eta) * u_a * u_a).sqrt()
        };
        // F_N = ½ ρ A_R f_α U_R² sin(δ − φ) with tan φ = v_R/u_R, expanded so that no inverse
        // trigonometric function is needed: U_R² sin(δ − φ) = U_R (u_R sin δ − v_R cos δ).
        let (sd, cd) = act.sin_cos_delta();
        let big_u_r = (u_r * u_r + v_r * v_r).sqrt();
        let f_n = 0.5 * p.rho * p.rudder_area * self.f_alpha * big_u_r * (u_r * sd - v_r * cd);
        let x_r = self.xr_prime * p.lpp;
        let x_h = self.xh_prime * p.lpp;
        Forces {
            x: -(1.0 - self.t_r) * f_n * sd,
            y: -(1.0 + self.a_h) * f_n * cd,
            n: -(x_r + self.a_h * x_h) * f_n * cd,
        }
    }
}
