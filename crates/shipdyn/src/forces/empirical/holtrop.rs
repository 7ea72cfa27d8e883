//! Holtrop & Mennen (1982) hull-form estimates: wetted surface, form factor, correlation
//! allowance, ITTC-1957 friction, wake fraction and thrust deduction (used by the empirical
//! hull's resistance and the empirical propeller's defaults).

use serde::Deserialize;

use super::check_range;
use crate::error::{Error, Result};
use crate::ship::Particulars;

// ---------------------------------------------------------------------------------------------
// Hull: form data, Holtrop–Mennen (1982)
// ---------------------------------------------------------------------------------------------

/// `[hull] model = "empirical"`: hull-form data beyond the particulars, needed only by the
/// Holtrop–Mennen resistance, wake and thrust-deduction estimates (the derivatives use the
/// particulars alone). All entries are scale-independent, like the particulars' ratios.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalHullFile {
    /// Waterline length over L_pp \[-\] (default 1).
    pub lwl_over_lpp: Option<f64>,
    /// Midship-section coefficient C_M \[-\].
    pub midship_coefficient: f64,
    /// Longitudinal centre of buoyancy, % of L_WL forward of ½L_WL (Holtrop's lcb) \[-\].
    pub lcb_percent: f64,
    /// Waterplane coefficient C_WP \[-\] (default (1 + 2 C_B)/3 on L_WL).
    pub waterplane_coefficient: Option<f64>,
    /// Holtrop's stern-shape coefficient C_stern (−25 pram with gondola, −10 V, 0 normal,
    /// +10 U with Hogner stern) \[-\] (default 0).
    #[serde(default)]
    pub stern_coefficient: f64,
    /// Kinematic viscosity \[m²/s\] (default ITTC 7.5-02-01-03 at 15 °C: 1.1892e-6 for sea
    /// water, 1.1386e-6 for fresh water, chosen by the scale's density, fresh below
    /// 1010 kg/m³). A value given here is the water's, used at every scale: a file whose scales
    /// are in different water (sea and fresh) refuses it (`ShipFile::build`).
    pub kinematic_viscosity_m2_s: Option<f64>,
}

/// The kinematic viscosity \[m²/s\] of water of density `rho` \[kg/m³\] when a file gives none:
/// ITTC 7.5-02-01-03 at 15 °C, 1.1386e-6 for fresh water (below 1010 kg/m³), else 1.1892e-6
/// for sea water.
pub fn default_viscosity(rho: f64) -> f64 {
    if rho < 1010.0 {
        1.1386e-6
    } else {
        1.1892e-6
    }
}

/// Waterline length \[m\] below which a hull is taken as a towing-tank model (no correlation
/// allowance C_A); the largest basin models are about 12 m long.
pub const MODEL_SCALE_MAX_LWL_M: f64 = 20.0;

/// Hull form in Holtrop–Mennen's terms (all on the waterline length), bound to particulars.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullForm {
    /// Waterline length \[m\].
    pub lwl: f64,
    /// Beam \[m\].
    pub beam: f64,
    /// Draught \[m\].
    pub draft: f64,
    /// Displacement volume \[m³\].
    pub displacement: f64,
    /// Block coefficient on L_WL \[-\].
    pub cb: f64,
    /// Midship coefficient \[-\].
    pub cm: f64,
    /// Prismatic coefficient on L_WL \[-\].
    pub cp: f64,
    /// lcb, % L_WL forward of ½L_WL \[-\].
    pub lcb: f64,
    /// C_stern \[-\].
    pub c_stern: f64,
    /// Wetted surface \[m²\].
    pub wetted_surface: f64,
    /// Form factor 1 + k₁ \[-\].
    pub form_factor: f64,
    /// Correlation allowance C_A \[-\].
    pub c_a: f64,
    /// Kinematic viscosity \[m²/s\].
    pub nu: f64,
}

/// ITTC-1957 model–ship correlation line C_F = 0.075 / (log₁₀ Re − 2)²; Re is floored at 10⁵
/// (the line is not meant below that and the force vanishes with u² there anyway).
#[inline]
pub fn ittc57(re: f64) -> f64 {
    let l = re.max(1e5).log10() - 2.0;
    0.075 / (l * l)
}

impl HullForm {
    /// Binds the form data to the particulars and evaluates the Holtrop–Mennen (1982) form
    /// factor, wetted surface and correlation allowance.
    pub fn new(f: &EmpiricalHullFile, p: &Particulars) -> Result<HullForm> {
        let lwl = p.lpp
            * match f.lwl_over_lpp {
                None => 1.0,
                Some(r) => check_range("hull.lwl_over_lpp", r, 0.9, 1.1, "expected 0.9..1.1")?,
            };
        let cm = check_range(
            "hull.midship_coefficient",
            f.midship_coefficient,
            0.5,
            1.0,
            "expected 0.5 <= C_M <= 1",
        )?;
        let lcb = check_range(
            "hull.lcb_percent",
            f.lcb_percent,
            -10.0,
            10.0,
            "expected lcb within ±10 % of L_WL",
        )?;
        let c_stern = check_range(
            "hull.stern_coefficient",
            f.stern_coefficient,
            -25.0,
            10.0,
            "expected -25 <= C_stern <= 10",
        )?;
        let nu = match f.kinematic_viscosity_m2_s {
            Some(nu) => check_range(
                "hull.kinematic_viscosity_m2_s",
                nu,
                1e-7,
                1e-4,
                "expected a kinematic viscosity in m^2/s",
            )?,
            None => default_viscosity(p.rho),
        };
        let (b, t) = (p.beam, p.draft);
        let cb = p.displacement / (lwl * b * t);
        let cp = cb / cm;
        if !(cb > 0.3 && cb < 0.95 && cp > 0.3 && cp < 0.95) {
            return Err(Error::invalid(
                "hull",
                format!("C_B = {cb:.4}, C_P = {cp:.4} on L_WL"),
                "outside the Holtrop-Mennen range (0.3..0.95)",
            ));
        }
        let cwp = match f.waterplane_coefficient {
            None => (1.0 + 2.0 * cb) / 3.0,
            Some(c) => check_range(
                "hull.waterplane_coefficient",
                c,
                cb,
                1.0,
                "expected C_B <= C_WP <= 1",
            )?,
        };
        // Holtrop & Mennen (1982) wetted surface, without bulb (A_BT = 0):
        // S = L (2T + B) √C_M (0.453 + 0.4425 C_B − 0.2862 C_M − 0.003467 B/T + 0.3696 C_WP).
        let wetted_surface = lwl
            * (2.0 * t + b)
            * cm.sqrt()
            * (0.453 + 0.4425 * cb - 0.2862 * cm - 0.003467 * b / t + 0.3696 * cwp);
        // Form factor (Holtrop & Mennen 1982):
        // 1 + k₁ = 0.93 + 0.487118 c₁₄ (B/L)^1.06806 (T/L)^0.46106 (L/L_R)^0.121563
        //          (L³/∇)^0.36486 (1 − C_P)^−0.604247,
        // L_R = L (1 − C_P + 0.06 C_P lcb / (4 C_P − 1)), c₁₄ = 1 + 0.011 C_stern.
        let lr = lwl * (1.0 - cp + 0.06 * cp * lcb / (4.0 * cp - 1.0));
        let c14 = 1.0 + 0.011 * c_stern;
        let form_factor = 0.93
            + 0.487118
                * c14
                * (b / lwl).powf(1.06806)
                * (t / lwl).powf(0.46106)
                * (lwl / lr).powf(0.121563)
                * (lwl.powi(3) / p.displacement).powf(0.36486)
                * (1.0 - cp).powf(-0.604247);
        // Correlation allowance (Holtrop & Mennen 1982), no bulb (c₂ = 1):
        // C_A = 0.006 (L + 100)^−0.16 − 0.00205 + 0.003 √(L/7.5) C_B⁴ c₂ (0.04 − c₄),
        // c₄ = min(T_F/L, 0.04) (the last term vanishes for both built-in ships).
        // C_A is the model–ship correlation allowance: it belongs to the ship, and a model in
        // the basin (every tank model is shorter than MODEL_SCALE_MAX_LWL_M) has none, its
        // resistance being (1 + k₁) C_F(Re_model) by the ITTC-1957 definition.
        let c4 = (t / lwl).min(0.04);
        let c_a = if lwl < MODEL_SCALE_MAX_LWL_M {
            0.0
        } else {
            0.006 * (lwl + 100.0).powf(-0.16) - 0.00205
                + 0.003 * (lwl / 7.5).sqrt() * cb.powi(4) * (0.04 - c4)
        };
        Ok(HullForm {
            lwl,
            beam: b,
            draft: t,
            displacement: p.displacement,
            cb,
            cm,
            cp,
            lcb,
            c_stern,
            wetted_surface,
            form_factor,
            c_a,
            nu,
        })
    }

    /// Viscous resistance coefficient C_V = (1 + k₁) C_F(Re) + C_A at speed `u` \[m/s\].
    #[inline]
    pub fn c_v(&self, u: f64) -> f64 {
        self.form_factor * ittc57(u.abs() * self.lwl / self.nu) + self.c_a
    }

    /// Holtrop & Mennen (1982) effective wake fraction, single screw, at speed `u` \[m/s\] for a
    /// propeller of diameter `d` \[m\]:
    /// w = c₉ C_V (L/T_A)(0.0661875 + 1.21756 c₁₁ C_V/(1 − C_P1)) + 0.24558 √(B/(L(1 − C_P1)))
    ///     − 0.09726/(0.95 − C_P) + 0.11434/(0.95 − C_B) + 0.75 C_stern C_V + 0.002 C_stern,
    /// c₈ = B S/(L D T_A) (B/T_A < 5) or S(7B/T_A − 25)/(L D (B/T_A − 3)); c₉ = c₈ (c₈ < 28) or
    /// 32 − 16/(c₈ − 24); c₁₁ = T_A/D (T_A/D < 2) or 0.0833333 (T_A/D)³ + 1.33333;
    /// C_P1 = 1.45 C_P − 0.315 − 0.0225 lcb.
    pub fn holtrop_wake(&self, u: f64, d: f64) -> f64 {
        let (l, b, ta) = (self.lwl, self.beam, self.draft);
        let s = self.wetted_surface;
        let cv = self.c_v(u);
        let c8 = if b / ta < 5.0 {
            b * s / (l * d * ta)
        } else {
            s * (7.0 * b / ta - 25.0) / (l * d * (b / ta - 3.0))
        };
        let c9 = if c8 < 28.0 {
            c8
        } else {
            32.0 - 16.0 / (c8 - 24.0)
        };
        let c11 = if ta / d < 2.0 {
            ta / d
        } else {
            0.0833333 * (ta / d).powi(3) + 1.33333
        };
        let cp1 = self.cp1();
        c9 * cv * (l / ta) * (0.0661875 + 1.21756 * c11 * cv / (1.0 - cp1))
            + 0.24558 * (b / (l * (1.0 - cp1))).sqrt()
            - 0.09726 / (0.95 - self.cp)
            + 0.11434 / (0.95 - self.cb)
            + 0.75 * self.c_stern * cv
            + 0.002 * self.c_stern
    }

    /// Holtrop & Mennen (1982) thrust deduction, single screw, propeller diameter `d` \[m\]:
    /// t = 0.001979 L/(B − B C_P1) + 1.0585 c₁₀ − 0.00524 − 0.1418 D²/(B T) + 0.0015 C_stern,
    /// c₁₀ = B/L (L/B > 5.2) or 0.25 − 0.003328402/(B/L − 0.134615385).
    pub fn holtrop_thrust_deduction(&self, d: f64) -> f64 {
        let (l, b, t) = (self.lwl, self.beam, self.draft);
        let c10 = if l / b > 5.2 {
            b / l
        } else {
            0.25 - 0.003328402 / (b / l - 0.134615385)
        };
        0.001979 * l / (b - b * self.cp1()) + 1.0585 * c10 - 0.00524 - 0.1418 * d * d / (b * t)
            + 0.0015 * self.c_stern
    }

    fn cp1(&self) -> f64 {
        1.45 * self.cp - 0.315 - 0.0225 * self.lcb
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ittc57_line() {
        // Re = 1e9: 0.075/(9 − 2)² = 0.0015306
        assert!((ittc57(1e9) - 0.075 / 49.0).abs() < 1e-12);
    }
}
