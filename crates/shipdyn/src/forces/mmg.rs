//! MMG standard method (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37–52).
//!
//! Non-dimensionalisation (their eq. 3, origin at midship):
//! X', Y' = X / (½ ρ L d U²), N' = N / (½ ρ L² d U²), v' = v_m / U, r' = r L / U,
//! U = √(u² + v_m²). Rudder and hull-interaction lever arms x_R = x'_R L, x_H = x'_H L are
//! dimensional in the force formulas.

use serde::Deserialize;

use super::{Forces, HullModel, Motion, PropellerModel, PropellerState, RudderModel};
use crate::error::{Error, Result};
use crate::ship::Particulars;
use crate::state::Actuators;

fn check_finite(block: &str, fields: &[(&str, f64)]) -> Result<()> {
    for (name, v) in fields {
        if !v.is_finite() {
            return Err(Error::invalid(
                &format!("{block}.{name}"),
                v,
                "expected a finite number",
            ));
        }
    }
    Ok(())
}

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
        check_finite(
            "hull",
            &[
                ("mx_prime", c.mx_prime),
                ("my_prime", c.my_prime),
                ("jz_prime", c.jz_prime),
                ("r0_prime", c.r0_prime),
                ("x_vv", c.x_vv),
                ("x_vr", c.x_vr),
                ("x_rr", c.x_rr),
                ("x_vvvv", c.x_vvvv),
                ("y_v", c.y_v),
                ("y_r", c.y_r),
                ("y_vvv", c.y_vvv),
                ("y_vvr", c.y_vvr),
                ("y_vrr", c.y_vrr),
                ("y_rrr", c.y_rrr),
                ("n_v", c.n_v),
                ("n_r", c.n_r),
                ("n_vvv", c.n_vvv),
                ("n_vvr", c.n_vvr),
                ("n_vrr", c.n_vrr),
                ("n_rrr", c.n_rrr),
            ],
        )?;
        for (name, v) in [
            ("mx_prime", c.mx_prime),
            ("my_prime", c.my_prime),
            ("jz_prime", c.jz_prime),
        ] {
            if v < 0.0 {
                return Err(Error::invalid(
                    &format!("hull.{name}"),
                    v,
                    "added mass must be >= 0",
                ));
            }
        }
        Ok(())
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
        check_finite(
            "propeller",
            &[
                ("t_p", self.t_p),
                ("w_p0", self.w_p0),
                ("k_t[0]", self.k_t[0]),
                ("k_t[1]", self.k_t[1]),
                ("k_t[2]", self.k_t[2]),
                ("xp_prime", self.xp_prime),
                ("c1", self.c1),
                ("c2_beta_pos", self.c2_beta_pos),
                ("c2_beta_neg", self.c2_beta_neg),
            ],
        )?;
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
        // K_T(0) = k0 is the bollard-pull thrust coefficient: a propeller that does not push
        // at J = 0 can hold no speed (every approach speed would fail later, far from here).
        if self.k_t[0] <= 0.0 {
            return Err(Error::invalid(
                "propeller.k_t",
                format!("[{}, {}, {}]", self.k_t[0], self.k_t[1], self.k_t[2]),
                "expected K_T(J = 0) = k_t[0] > 0 (a propeller that pushes at bollard pull)",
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
        check_finite(
            "rudder",
            &[
                ("t_r", self.t_r),
                ("a_h", self.a_h),
                ("xh_prime", self.xh_prime),
                ("xr_prime", self.xr_prime),
                ("epsilon", self.epsilon),
                ("kappa", self.kappa),
                ("lr_prime", self.lr_prime),
                ("gamma_r_beta_neg", self.gamma_r_beta_neg),
                ("gamma_r_beta_pos", self.gamma_r_beta_pos),
                ("f_alpha", self.f_alpha),
            ],
        )?;
        if self.f_alpha <= 0.0 {
            return Err(Error::invalid(
                "rudder.f_alpha",
                self.f_alpha,
                "expected f_alpha > 0",
            ));
        }
        Ok(())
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
