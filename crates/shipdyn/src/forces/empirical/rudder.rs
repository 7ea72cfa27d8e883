//! The seed 000 rudder (eqs. 20–30): MMG-type normal force with Fujii's lift slope,
//! momentum-theory slipstream and Inoue's flow rectification γ = C_P C_S.

use serde::Deserialize;

use super::check_range;
use crate::error::{Error, Result};
use crate::forces::{Forces, Motion, PropellerState, RudderModel};
use crate::ship::Particulars;
use crate::state::Actuators;

use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------------
// Rudder
// ---------------------------------------------------------------------------------------------

fn default_xr_prime() -> f64 {
    -0.5
}
fn default_xh_prime() -> f64 {
    -0.45
}
fn default_epsilon() -> f64 {
    1.0
}

/// `[rudder] model = "empirical"`. Every coefficient of the rudder model has a field; an
/// absent field takes the default named on it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalRudderFile {
    /// Rudder position x'_R = x_R/L_pp (default −0.5, the aft perpendicular).
    #[serde(default = "default_xr_prime")]
    pub xr_prime: f64,
    /// Position of the additional hull lateral force x'_H (default −0.45, paper §2.3).
    #[serde(default = "default_xh_prime")]
    pub xh_prime: f64,
    /// ε = (1 − w_R)/(1 − w_P) (eq. 25; default 1: the paper gives no value).
    #[serde(default = "default_epsilon")]
    pub epsilon: f64,
    /// Propeller pitch ratio for the slip ratio of eq. 28 (default: the empirical propeller's).
    pub pitch_ratio: Option<f64>,
    /// Propeller position x'_P for the slipstream distance (default: the empirical
    /// propeller's).
    pub xp_prime: Option<f64>,
    /// Rudder force increase factor a_H (default eq. 21: 0.62 (C_B − 0.6) + 0.227).
    pub a_h: Option<f64>,
    /// Normal-force slope f_α \[1/rad\] (default eq. 22, Fujii: 6.13 λ/(λ + 2.25), λ = H_R²/A_R).
    pub f_alpha: Option<f64>,
    /// Slipstream factor K_M of eq. 24 (κ in MMG) (default: see [`EmpiricalRudder::new`]).
    pub k_m: Option<f64>,
    /// Steering-resistance deduction t_R in X_R = −(1 − t_R) F_N sin δ (default: see
    /// [`EmpiricalRudder::new`]).
    pub t_r: Option<f64>,
    /// Effective rudder lever for the inflow angle, β_R = β − l'_R r' (default eq. 30:
    /// l'_R = 2 x'_R).
    pub lr_prime: Option<f64>,
    /// Ratio η of propeller diameter to rudder span in eq. 24 (default D_P/H_R, at most 1).
    pub eta: Option<f64>,
    /// Inoue's hull flow-rectification slope K₃ (default 0.45, eq. 29).
    pub k3: Option<f64>,
    /// Inoue's hull flow-rectification saturation C_S0 (default 0.5, eq. 29).
    pub cs0: Option<f64>,
    /// Movable fraction of `rudder_area_m2` on which the normal force acts (default 1); the
    /// aspect ratio λ of Fujii's slope stays on the whole area.
    pub movable_area_ratio: Option<f64>,
}

/// Default steering-resistance deduction t_R (Yoshimura & Masumoto 2012), see
/// [`EmpiricalRudder::t_r`].
pub const DEFAULT_T_R: f64 = 0.39;

/// Inoue's hull flow-rectification slope K₃ (paper eq. 29).
pub const RUDDER_K3: f64 = 0.45;
/// Inoue's hull flow-rectification saturation C_S0 (paper eq. 29).
pub const RUDDER_CS0: f64 = 0.5;

/// The paper's rudder (eqs. 20–30) with the geometry-derived constants precomputed.
#[derive(Debug, Clone)]
pub struct EmpiricalRudder {
    /// Rudder normal-force slope f_α = 6.13 λ/(λ + 2.25) \[1/rad\] (Fujii), λ = H_R²/A_R.
    pub f_alpha: f64,
    /// a_H = 0.62 (C_B − 0.6) + 0.227.
    pub a_h: f64,
    /// x'_R.
    pub xr_prime: f64,
    /// x'_H.
    pub xh_prime: f64,
    /// ε.
    pub epsilon: f64,
    /// η = D_P/H_R (capped at 1).
    pub eta: f64,
    /// Slipstream factor K_M at the rudder (MMG's κ): the fraction of the far-wake velocity
    /// increase of the propeller that reaches the rudder.
    ///
    /// Default κ = 0.55 − 0.8 C_B B/L, the regression on the particulars tabulated by Sukas,
    /// Kinaci & Bal (2019, "Theoretical background and application of MANSIM for ship
    /// maneuvering simulations", Ocean Eng. 192:106239) and coded in the public `mmgdynamics`
    /// package: 0.433 for KVLCC2 (its captive-model MMG value is 0.50), 0.483 for container300.
    ///
    /// Decision: the seed only describes K_M ("0.5 at the propeller, 1.0 far downstream") and
    /// gives no value. The axial-momentum (actuator-disc, Söding 1982) development at the
    /// rudder stock, ½(1 + ξ/√(1 + ξ²)) with ξ the distance over the propeller radius, gives
    /// 0.896 for KVLCC2: inviscid, without the mixing of the slipstream with the hull wake
    /// and without the rudder's chordwise extent, and far above every measured κ (MMG sets
    /// of tankers and container ships lie at 0.5–0.7). It doubled the rudder force in the turn
    /// (`EMPIRICAL.md` §6). The regression is used; the actuator-disc value can be given with
    /// `k_m`.
    pub k_m: f64,
    /// Propeller P/D.
    pub pitch_ratio: f64,
    /// Steering-resistance deduction t_R in X_R = −(1 − t_R) F_N sin δ.
    ///
    /// Default 0.39, the value of Yoshimura & Masumoto (2012, "Hydrodynamic database and
    /// manoeuvring prediction method with medium high-speed merchant ships and fishing
    /// vessels", MARSIM 2012) for single-screw merchant ships (KVLCC2 captive: 0.387).
    ///
    /// Decision: the seed prints X_R = −F_N sin δ, but introduces the rudder as "the standard
    /// MMG formulation \[27\]", whose X_R carries (1 − t_R) (the rudder's drag is partly
    /// recovered by the hull). Without it the rudder drag equals the thrust in a hard-over turn
    /// of KVLCC2 and the ship stalls; the MMG factor is restored.
    pub t_r: f64,
    /// Movable fraction of the rudder area carrying F_N.
    pub movable_area_ratio: f64,
    /// l'_R in β_R = β − l'_R r'.
    pub lr_prime: f64,
    /// Flow-rectification slope K₃.
    pub k3: f64,
    /// Flow-rectification saturation C_S0.
    pub cs0: f64,
    half_rho_ar_falpha: f64,
    x_r: f64,
    x_h: f64,
}

impl EmpiricalRudder {
    /// Builds the rudder; `prop` = (P/D, x'_P) of an empirical propeller, if there is one.
    pub fn new(
        f: &EmpiricalRudderFile,
        p: &Particulars,
        prop: Option<(f64, f64)>,
    ) -> Result<EmpiricalRudder> {
        let xr_prime = check_range(
            "rudder.xr_prime",
            f.xr_prime,
            -0.6,
            -0.3,
            "expected -0.6 <= x'_R <= -0.3",
        )?;
        let xh_prime = check_range(
            "rudder.xh_prime",
            f.xh_prime,
            -0.6,
            0.0,
            "expected -0.6 <= x'_H <= 0",
        )?;
        let epsilon = check_range("rudder.epsilon", f.epsilon, 0.3, 2.0, "expected 0.3..2")?;
        let missing = |what: &str| {
            Error::invalid(
                &format!("rudder.{what}"),
                "missing",
                "give it, or use an empirical [propeller] block",
            )
        };
        let pitch_ratio = match (f.pitch_ratio, prop) {
            (Some(pd), _) => pd,
            (None, Some((pd, _))) => pd,
            (None, None) => return Err(missing("pitch_ratio")),
        };
        let pitch_ratio = check_range(
            "rudder.pitch_ratio",
            pitch_ratio,
            0.3,
            2.0,
            "expected 0.3..2",
        )?;
        let xp_prime = match (f.xp_prime, prop) {
            (Some(x), _) => x,
            (None, Some((_, x))) => x,
            (None, None) => return Err(missing("xp_prime")),
        };
        if !(xp_prime.is_finite() && xp_prime > xr_prime) {
            return Err(Error::invalid(
                "rudder.xp_prime",
                xp_prime,
                "the propeller must be forward of the rudder (x'_P > x'_R)",
            ));
        }
        let opt = |key: &str, v: Option<f64>, default: f64, lo: f64, hi: f64| -> Result<f64> {
            match v {
                None => Ok(default),
                Some(x) => check_range(
                    &format!("rudder.{key}"),
                    x,
                    lo,
                    hi,
                    &format!("expected {lo} ..= {hi}"),
                ),
            }
        };
        // Aspect ratio λ = H_R²/A_R; Fujii's normal-force slope (paper eq. 22).
        let lambda = p.rudder_span * p.rudder_span / p.rudder_area;
        let f_alpha = opt(
            "f_alpha",
            f.f_alpha,
            6.13 * lambda / (lambda + 2.25),
            0.5,
            7.0,
        )?;
        // a_H = 0.62 (C_B − 0.6) + 0.227 (paper eq. 21).
        let a_h = opt("a_h", f.a_h, 0.62 * (p.cb - 0.6) + 0.227, 0.0, 1.0)?;
        // η = D_P/H_R (eq. 24); the momentum formula assumes the slipstream no wider than the
        // rudder, so η is capped at 1.
        let eta = opt(
            "eta",
            f.eta,
            (p.prop_diameter / p.rudder_span).min(1.0),
            0.0,
            1.0,
        )?;
        // K_M (eq. 24; MMG's κ): the regression on the particulars κ = 0.55 − 0.8 C_B B/L
        // (see the field doc of `k_m` on the struct for the source and the alternative).
        let k_m = opt("k_m", f.k_m, 0.55 - 0.8 * p.cb * p.beam / p.lpp, 0.0, 1.0)?;
        // t_R (the MMG factor the seed's eq. 20 lost): 0.39, see the field doc.
        let t_r = opt("t_r", f.t_r, DEFAULT_T_R, 0.0, 0.9)?;
        let movable = opt("movable_area_ratio", f.movable_area_ratio, 1.0, 0.3, 1.0)?;
        let lr_prime = opt("lr_prime", f.lr_prime, 2.0 * xr_prime, -2.0, 0.0)?;
        let k3 = opt("k3", f.k3, RUDDER_K3, 0.0, 10.0)?;
        let cs0 = opt("cs0", f.cs0, RUDDER_CS0, 0.0, 2.0)?;
        Ok(EmpiricalRudder {
            f_alpha,
            a_h,
            xr_prime,
            xh_prime,
            epsilon,
            eta,
            k_m,
            pitch_ratio,
            t_r,
            lr_prime,
            k3,
            cs0,
            half_rho_ar_falpha: 0.5 * p.rho * movable * p.rudder_area * f_alpha,
            movable_area_ratio: movable,
            x_r: xr_prime * p.lpp,
            x_h: xh_prime * p.lpp,
        })
    }

    /// Propeller flow-rectification C_P = 1/√(1 + 0.6 η (2 − 1.4 s) s/(1 − s)²) at slip ratio
    /// `s` (paper eq. 28).
    #[inline]
    pub fn c_p(&self, s: f64) -> f64 {
        1.0 / (1.0 + 0.6 * self.eta * (2.0 - 1.4 * s) * s / ((1.0 - s) * (1.0 - s))).sqrt()
    }

    /// Hull flow-rectification C_S = min(K₃ |β_R|, C_S0) (paper eq. 29, with |β_R|).
    #[inline]
    pub fn c_s(&self, beta_r: f64) -> f64 {
        (self.k3 * beta_r.abs()).min(self.cs0)
    }
}

impl RudderModel for EmpiricalRudder {
    /// Paper eqs. 20–30:
    /// ```text
    /// X_R = −(1 − t_R) F_N sin δ,  Y_R = −(1 + a_H) F_N cos δ,  N_R = −(x_R + a_H x_H) F_N cos δ
    /// F_N = ½ρ f_α A_R U_R² sin α_R,  U_R² = u_R² + v_R²,  α_R = δ − atan(v_R/u_R)
    /// u_R = ε u (1 − w_P) √(η [1 + K_M (√(1 + 8K_T/(πJ²)) − 1)]² + 1 − η)
    /// v_R = U γ β_R,  γ = C_P C_S,  β_R = β − l'_R r',  l'_R = 2 x'_R
    /// C_P = 1/√(1 + 0.6 η (2 − 1.4 s) s/(1 − s)²),  s = 1 − u(1 − w_P)/(n P) = 1 − J/(P/D)
    /// C_S = K₃ |β_R| for |β_R| ≤ C_S0/K₃, else C_S0   (K₃ = 0.45, C_S0 = 0.5)
    /// ```
    /// Reconstruction decisions:
    /// - X_R carries the MMG factor (1 − t_R) that the printed eq. 20 lost (see
    ///   [`EmpiricalRudder::t_r`]); K_M is a regression (see [`EmpiricalRudder::k_m`]); F_N
    ///   acts on the movable part of the area (`movable_area_ratio`).
    /// - α_R uses atan2, the exact form of the paper's "tan⁻¹(v_R/u_R) ≅ v_R/u_R".
    /// - C_S: the printed K₃ β_R (Inoue et al. 1981) makes γ β_R even in β_R, i.e. the same
    ///   inflow for a drift to either side; with |β_R| the rudder inflow is odd in β_R (port
    ///   and starboard symmetric, as the paper assumes). β_R in radians, as the open Inoue
    ///   implementations use it. Consequence: at small drift the hull straightens the flow
    ///   completely (v_R ∝ β_R|β_R|), so the rudder adds no linear course stability.
    /// - s = 1 − J/(P/D) (the paper's "P is the propeller pitch ratio" must be the pitch
    ///   P = (P/D) D for s to be a slip ratio), clamped to \[0, 0.95\] (the formula diverges at
    ///   bollard pull); s = 0 when the propeller does not turn ahead.
    /// - The slipstream term is evaluated as u_A [1 + K_M (√(1 + C_Th) − 1)] =
    ///   (1 − K_M) u_A + K_M √(u_A² + 8 K_T (nD)²/π), identical for J > 0 and finite at
    ///   J = 0 (bollard pull, or u passing through zero in a spin), where the printed form
    ///   needs J in a denominator; negative K_T (windmilling) adds no slipstream.
    /// - u_R = ε √(η u_slip² + (1 − η) u_A²) is eq. 24 with u_A inside the root; ε u_R ≥ 0, so
    ///   a ship moving astern sees the rudder from the propeller side only, which the paper's
    ///   model does not cover anyway.
    #[inline]
    fn rudder_forces_motion(
        &self,
        p: &Particulars,
        m: &Motion,
        act: &Actuators,
        prop: &PropellerState,
    ) -> Forces {
        let delta = act.delta();
        // Floored as for the hull when |r'| > R'_max (identical below): finite v_R as U → 0.
        let Some(sc) = m.hull_scaling() else {
            return Forces::default();
        };
        // Beyond the floor β → −v/U_s, as in the MMG rudder (bounded lateral inflow).
        let beta = if sc.speed == m.speed {
            m.beta
        } else {
            -sc.v_prime
        };
        let beta_r = beta - self.lr_prime * sc.r_prime;
        let s = if prop.n > 0.0 {
            (1.0 - prop.j / self.pitch_ratio).clamp(0.0, 0.95)
        } else {
            0.0
        };
        let gamma = self.c_p(s) * self.c_s(beta_r);
        let v_r = sc.speed * gamma * beta_r;
        // u_A [1 + K_M (√(1 + 8K_T/(πJ²)) − 1)] written as (1 − K_M) u_A + K_M √(u_A² + C):
        let u_a = m.u * prop.one_minus_wp;
        let nd = prop.n * p.prop_diameter;
        let jet = (u_a * u_a + 8.0 / PI * prop.kt.max(0.0) * nd * nd).sqrt();
        let u_slip = (1.0 - self.k_m) * u_a + self.k_m * jet;
        let u_r = self.epsilon * (self.eta * u_slip * u_slip + (1.0 - self.eta) * u_a * u_a).sqrt();
        let alpha_r = delta - v_r.atan2(u_r);
        let f_n = self.half_rho_ar_falpha * (u_r * u_r + v_r * v_r) * alpha_r.sin();
        let (sd, cd) = act.sin_cos_delta();
        Forces {
            x: -(1.0 - self.t_r) * f_n * sd,
            y: -(1.0 + self.a_h) * f_n * cd,
            n: -(self.x_r + self.a_h * self.x_h) * f_n * cd,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flow_rectification_is_odd_and_saturates() {
        let s = crate::Ship::load("kvlcc2-empirical", "full").unwrap();
        let crate::ship::Rudder::Empirical(r) = &s.rudder else {
            panic!("empirical rudder expected")
        };
        assert_eq!(r.c_s(0.2), r.c_s(-0.2));
        assert!((r.c_s(0.2) - 0.09).abs() < 1e-12);
        assert_eq!(r.c_s(2.0), RUDDER_CS0);
    }
}
