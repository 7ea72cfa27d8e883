//! Wind forces and moment from the relative wind (seed 000 eqs. 32–35), with the coefficient
//! curves of Isherwood's regression for merchant ships.
//!
//! X_W = ½ ρ_a U_Wr² A_T C_X(γ), Y_W = ½ ρ_a U_Wr² A_L C_Y(γ), N_W = ½ ρ_a U_Wr² A_L L_OA C_N(γ),
//! about midship, where U_Wr and γ are the speed and the *from*-angle of the apparent wind
//! relative to the bow (γ > 0: from starboard). The apparent wind is the true wind minus the
//! ship's velocity **over ground** (seed 000 eq. 34), rotated into body axes; eq. 35's
//! `arctan(U_Wy/U_Wx) − ψ` is written here with `atan2` so all quadrants are right.
//!
//! Coefficients: Isherwood, R. M. (1972), "Wind resistance of merchant ships", Trans. RINA 115,
//! 327–338, Tables 1–3 (regression coefficients A0–A6, B0–B6, C0–C5 at 10° steps of the
//! relative wind angle, for C_X = −(A0 + A1·2A_L/L² + A2·2A_T/B² + A3·L/B + A4·S/L + A5·C/L +
//! A6·M) etc.; the table values as tabulated in Fossen's Marine Systems Simulator,
//! `isherwood72.m`). Sign conventions here: C_X > 0 pushes ahead; Isherwood's C_Y > 0 pushes the
//! ship away from the wind (so Y = −sgn γ · …); his C_N > 0 turns the bow away from the wind
//! (a centroid forward of midship gives C_N > 0 at beam wind), so N = −sgn γ · … . The curves
//! are evaluated once per ship at build time and interpolated linearly in γ.
//!
//! **Fujiwara** (`[wind] model = "fujiwara"`, the issue's `wind_model`): Fujiwara, T., Ueno, M.
//! and Ikeda, Y. (2005), "A new estimation method of wind forces and moments acting on ships on
//! the basis of physical component models", J. JASNAOE 2, 243–255 (doi:10.2534/jjasnaoe.2.243),
//! the model seed 001 cites (as its 2001 symposium version) for its Figure 4. C_X and C_Y are
//! sums of physical components (eqs. 7, 8), with ψ the apparent-wind angle off the bow:
//!
//! C_X = C_LF cos ψ + C_XLI (sin ψ − ½ sin ψ cos² ψ) sin ψ cos ψ + C_ALF sin ψ cos³ ψ,
//! C_Y = C_CF sin² ψ + C_YLI (cos ψ + ½ sin² ψ cos ψ) sin ψ cos ψ,
//!
//! (longitudinal friction/form drag C_LF, cross-flow drag C_CF, induced-lift components C_XLI,
//! C_YLI, and C_ALF), each a linear regression in the above-water particulars L_OA, B, A_F
//! (= A_T), A_L, A_OD (lateral area of the structures on deck), C (centroid of A_L from
//! midship, + forward), H_C (its height above the waterline) and H_BR (top of the
//! superstructure above the waterline), fitted separately for 0–90° and 90–180° (eqs. 12,
//! 14–22, Table 3). The yaw moment is C_Y times a centre of effort (eq. 25):
//! C_N = C_Y (0.927 C/L_OA − 0.149 (ψ − π/2)). Every term but C_CF sin² ψ carries cos ψ, so
//! both regressions meet at 90° (C_X = 0, C_Y = C_CF, C_N = 0.927 C_CF C/L_OA).
//!
//! *Reconstruction.* We could not read the paper itself; its equations and Table 3 are taken
//! from three independent public transcriptions (a course script citing the J-STAGE scan page
//! by page, and two ship-performance codes) that agree digit for digit. A fourth (ShipMMG.jl)
//! differs in four entries (β₁₀ −0.992 for −0.922, 0.297 for 0.927 in eq. 25, δ₂₄ −0.341 for
//! −5.481, A_F for A_OD in γ₂₁); we take the majority, which is also the one where eq. 25 puts
//! the centre of effort of a beam wind near the area's centroid (0.927 C, not 0.297 C). Sign
//! conventions map onto Isherwood's above: Fujiwara's C_X < 0 in a head wind (resistance),
//! C_Y = C_CF > 0 in a beam wind is the force away from the wind, and C_N > 0 (centroid
//! forward) turns the bow away from the wind. The coefficients are evaluated exactly at each
//! angle (no table); the moment is taken about midship with the lever arm L_OA C_N.
//!
//! *No check against printed per-ship values yet.* The paper's appendix reportedly works
//! one ship, a Ro-Ro passenger ship (Table A-1, Fig. 14, against wind-tunnel data), but a
//! second literature search found no public copy of its particulars, nor any other source
//! (the 2001 symposium version, Ueno et al. 2012, ShipMMG.jl and other public codes) that
//! prints L_OA, B, A_F, A_L, A_OD, C, H_C, H_BR together with C_X/C_Y/C_N for one ship, so
//! `tests/sources.rs` works Table 3 and the equations by hand for container300 instead.
// The table holds Isherwood's fitted values; 3.14 there is a regression coefficient, not π.
#![allow(clippy::approx_constant)]

use serde::Deserialize;

use super::Forces;
use crate::error::{Error, Result};
use crate::ship::Particulars;

/// Isherwood (1972) longitudinal-force regression: γ = 0, 10, …, 180°; A0..A6.
const ISHERWOOD_A: [[f64; 7]; 19] = [
    [2.152, -5.00, 0.243, -0.164, 0.0, 0.0, 0.0],
    [1.714, -3.33, 0.145, -0.121, 0.0, 0.0, 0.0],
    [1.818, -3.97, 0.211, -0.143, 0.0, 0.0, 0.033],
    [1.965, -4.81, 0.243, -0.154, 0.0, 0.0, 0.041],
    [2.333, -5.99, 0.247, -0.190, 0.0, 0.0, 0.042],
    [1.726, -6.54, 0.189, -0.173, 0.348, 0.0, 0.048],
    [0.913, -4.68, 0.0, -0.104, 0.482, 0.0, 0.052],
    [0.457, -2.88, 0.0, -0.068, 0.346, 0.0, 0.043],
    [0.341, -0.91, 0.0, -0.031, 0.0, 0.0, 0.032],
    [0.355, 0.0, 0.0, 0.0, -0.247, 0.0, 0.018],
    [0.601, 0.0, 0.0, 0.0, -0.372, 0.0, -0.020],
    [0.651, 1.29, 0.0, 0.0, -0.582, 0.0, -0.031],
    [0.564, 2.54, 0.0, 0.0, -0.748, 0.0, -0.024],
    [-0.142, 3.58, 0.0, 0.047, -0.700, 0.0, -0.028],
    [-0.677, 3.64, 0.0, 0.069, -0.529, 0.0, -0.032],
    [-0.723, 3.14, 0.0, 0.064, -0.475, 0.0, -0.032],
    [-2.148, 2.56, 0.0, 0.081, 0.0, 1.27, -0.027],
    [-2.707, 3.97, -0.175, 0.126, 0.0, 1.81, 0.0],
    [-2.529, 3.76, -0.174, 0.128, 0.0, 1.55, 0.0],
];

/// Isherwood (1972) lateral-force regression: B0..B6 (B6 multiplies A_SS/A_L).
const ISHERWOOD_B: [[f64; 7]; 19] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.096, 0.22, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.176, 0.71, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.225, 1.38, 0.0, 0.023, 0.0, -0.29, 0.0],
    [0.329, 1.82, 0.0, 0.043, 0.0, -0.59, 0.0],
    [1.164, 1.26, 0.121, 0.0, -0.242, -0.95, 0.0],
    [1.163, 0.96, 0.101, 0.0, -0.177, -0.88, 0.0],
    [0.916, 0.53, 0.069, 0.0, 0.0, -0.65, 0.0],
    [0.844, 0.55, 0.082, 0.0, 0.0, -0.54, 0.0],
    [0.889, 0.0, 0.138, 0.0, 0.0, -0.66, 0.0],
    [0.799, 0.0, 0.155, 0.0, 0.0, -0.55, 0.0],
    [0.797, 0.0, 0.151, 0.0, 0.0, -0.55, 0.0],
    [0.996, 0.0, 0.184, 0.0, -0.212, -0.66, 0.34],
    [1.014, 0.0, 0.191, 0.0, -0.280, -0.69, 0.44],
    [0.784, 0.0, 0.166, 0.0, -0.209, -0.53, 0.38],
    [0.536, 0.0, 0.176, -0.029, -0.163, 0.0, 0.27],
    [0.251, 0.0, 0.106, -0.022, 0.0, 0.0, 0.0],
    [0.125, 0.0, 0.046, -0.012, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
];

/// Isherwood (1972) yaw-moment regression: C0..C5.
const ISHERWOOD_C: [[f64; 6]; 19] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0596, 0.061, 0.0, 0.0, 0.0, -0.074],
    [0.1106, 0.204, 0.0, 0.0, 0.0, -0.170],
    [0.2258, 0.245, 0.0, 0.0, 0.0, -0.380],
    [0.2017, 0.457, 0.0, 0.0067, 0.0, -0.472],
    [0.1759, 0.573, 0.0, 0.0118, 0.0, -0.523],
    [0.1925, 0.480, 0.0, 0.0115, 0.0, -0.546],
    [0.2133, 0.315, 0.0, 0.0081, 0.0, -0.526],
    [0.1827, 0.254, 0.0, 0.0053, 0.0, -0.443],
    [0.2627, 0.0, 0.0, 0.0, 0.0, -0.508],
    [0.2102, 0.0, -0.0195, 0.0, 0.0335, -0.492],
    [0.1567, 0.0, -0.0258, 0.0, 0.0497, -0.457],
    [0.0801, 0.0, -0.0311, 0.0, 0.0740, -0.396],
    [-0.0189, 0.0, -0.0488, 0.0101, 0.1128, -0.420],
    [0.0256, 0.0, -0.0422, 0.0100, 0.0889, -0.463],
    [0.0552, 0.0, -0.0381, 0.0109, 0.0689, -0.476],
    [0.0881, 0.0, -0.0306, 0.0091, 0.0366, -0.415],
    [0.0851, 0.0, -0.0122, 0.0025, 0.0, -0.220],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
];

/// Wind block of a ship file: above-water geometry for Isherwood's or Fujiwara's regression.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindFile {
    /// Coefficient model: `"isherwood"` (default) or `"fujiwara"` (Fujiwara, Ueno & Ikeda 2005;
    /// needs `superstructure_area_m2` = A_OD, `centroid_from_bow_m`, `centroid_height_m` and
    /// `bridge_height_m`).
    pub model: Option<String>,
    /// Frontal (transverse) projected area above the waterline A_T \[m²\].
    pub frontal_area_m2: f64,
    /// Lateral projected area above the waterline A_L \[m²\].
    pub lateral_area_m2: f64,
    /// Length overall \[m\] (default: 1.03 Lpp).
    pub loa_m: Option<f64>,
    /// Lateral projected area of the superstructure A_SS \[m²\] (default 0.2 A_L); for
    /// Fujiwara A_OD, the lateral area of everything on deck (superstructure and cargo).
    pub superstructure_area_m2: Option<f64>,
    /// Height of the lateral-area centroid above the waterline H_C \[m\] (Fujiwara).
    pub centroid_height_m: Option<f64>,
    /// Height of the top of the superstructure (bridge) above the waterline H_BR \[m\]
    /// (Fujiwara).
    pub bridge_height_m: Option<f64>,
    /// Perimeter of the lateral projection without waterline and masts, S \[m\]
    /// (default L_OA + 2 A_L / L_OA, a box of the mean height).
    pub lateral_perimeter_m: Option<f64>,
    /// Distance of the lateral-area centroid from the bow, C \[m\] (default 0.5 L_OA).
    pub centroid_from_bow_m: Option<f64>,
    /// Number of distinct groups of masts or king posts, M (default 1).
    pub mast_groups: Option<f64>,
    /// Air density \[kg/m³\] (default 1.225).
    pub rho_air_kg_m3: Option<f64>,
    /// Lpp of the ship these dimensions belong to \[m\] (default: the scale being built, in a
    /// file with one scale; required in a file with several). At another scale (a model) areas
    /// scale with (Lpp/this)² and lengths with Lpp/this.
    pub for_lpp_m: Option<f64>,
}

/// Validated wind model: areas and the ship's coefficient curves at 10° steps.
#[derive(Debug, Clone, PartialEq)]
pub struct WindAreas {
    /// Frontal area A_T \[m²\].
    pub frontal_area: f64,
    /// Lateral area A_L \[m²\].
    pub lateral_area: f64,
    /// Length overall \[m\].
    pub loa: f64,
    /// Air density \[kg/m³\].
    pub rho_air: f64,
    /// C_X, C_Y, C_N at γ = 0, 10, …, 180° (sign conventions of the module doc; for Fujiwara
    /// the exact values at those angles, for plots and tables).
    pub curves: [[f64; 3]; 19],
    /// Fujiwara's component coefficients, when that model is chosen (then used at every angle
    /// instead of the 10° table).
    pub fujiwara: Option<Fujiwara>,
}

/// Fujiwara, Ueno & Ikeda (2005) Table 3: α (C_CF, eq. 12); per half (0–90°, 90–180°) β (C_LF,
/// eqs. 14–15), γ (C_YM of C_YLI = π A_L/L² + C_YM, eqs. 16–18), δ (C_XLI, eqs. 19–20),
/// ε (C_ALF, eqs. 21–22). The regressors are listed in [`Fujiwara::new`].
pub const FUJIWARA_ALPHA: [f64; 3] = [0.404, 0.368, 0.902];
/// β₁ⱼ (0–90°) and β₂ⱼ (90–180°).
pub const FUJIWARA_BETA: ([f64; 3], [f64; 5]) = (
    [-0.922, 0.507, 1.162],
    [0.018, -5.091, 10.367, -3.011, -0.341],
);
/// γ₁ⱼ and γ₂ⱼ.
pub const FUJIWARA_GAMMA: ([f64; 2], [f64; 2]) = ([0.116, 3.345], [0.446, 2.192]);
/// δ₁ⱼ and δ₂ⱼ.
pub const FUJIWARA_DELTA: ([f64; 3], [f64; 5]) = (
    [0.458, 3.245, -2.313],
    [-1.901, 12.727, 24.407, -40.310, -5.481],
);
/// ε₁ⱼ and ε₂ⱼ.
pub const FUJIWARA_EPSILON: ([f64; 3], [f64; 2]) = ([-0.585, -0.906, 3.239], [-0.314, -1.117]);

/// Fujiwara's physical-component coefficients of one ship (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fujiwara {
    /// Cross-flow drag C_CF (both halves).
    pub c_cf: f64,
    /// (C_LF, C_XLI, C_ALF, C_YLI) for 0 ≤ ψ ≤ 90°.
    pub head: [f64; 4],
    /// (C_LF, C_XLI, C_ALF, C_YLI) for 90° < ψ ≤ 180°.
    pub stern: [f64; 4],
    /// C / L_OA (centroid of A_L from midship, + forward).
    pub c_over_l: f64,
}

impl Fujiwara {
    /// The coefficients from L_OA, B, A_F, A_L, A_OD, C (from midship, + forward), H_C, H_BR
    /// \[m, m²\].
    #[allow(clippy::too_many_arguments)]
    pub fn new(l: f64, b: f64, af: f64, al: f64, aod: f64, c: f64, hc: f64, hbr: f64) -> Self {
        let [a0, a1, a2] = FUJIWARA_ALPHA;
        let c_cf = a0 + a1 * af / (b * hbr) + a2 * hbr / l;
        let (b1, b2) = FUJIWARA_BETA;
        let (g1, g2) = FUJIWARA_GAMMA;
        let (d1, d2) = FUJIWARA_DELTA;
        let (e1, e2) = FUJIWARA_EPSILON;
        let pi_al = std::f64::consts::PI * al / (l * l);
        let head = [
            b1[0] + b1[1] * al / (l * b) + b1[2] * c / l,
            d1[0] + d1[1] * al / (l * hbr) + d1[2] * af / (b * hbr),
            e1[0] + e1[1] * aod / al + e1[2] * b / l,
            pi_al + g1[0] + g1[1] * af / (l * b),
        ];
        let stern = [
            b2[0] + b2[1] * b / l + b2[2] * hc / l + b2[3] * aod / (l * l) + b2[4] * af / (b * b),
            d2[0]
                + d2[1] * al / (l * hbr)
                + d2[2] * af / al
                + d2[3] * b / l
                + d2[4] * af / (b * hbr),
            e2[0] + e2[1] * aod / al,
            pi_al + g2[0] + g2[1] * aod / (l * l),
        ];
        Fujiwara {
            c_cf,
            head,
            stern,
            c_over_l: c / l,
        }
    }

    /// (C_X, C_Y, C_N) at the apparent-wind angle `psi` \[rad\] off the bow, 0 ≤ ψ ≤ π
    /// (eqs. 7, 8, 25).
    #[inline]
    pub fn at(&self, psi: f64) -> [f64; 3] {
        let psi = psi.clamp(0.0, std::f64::consts::PI);
        let (s, c) = psi.sin_cos();
        let [lf, xli, alf, yli] = if psi <= std::f64::consts::FRAC_PI_2 {
            self.head
        } else {
            self.stern
        };
        let sc = s * c;
        let cx = lf * c + xli * (s - 0.5 * s * c * c) * sc + alf * sc * c * c;
        let cy = self.c_cf * s * s + yli * (c + 0.5 * s * s * c) * sc;
        let cn = cy * (0.927 * self.c_over_l - 0.149 * (psi - std::f64::consts::FRAC_PI_2));
        [cx, cy, cn]
    }
}

impl WindFile {
    pub(crate) fn validate(&self, p: &Particulars, scales: &[&str]) -> Result<WindAreas> {
        let pos = |n: &str, v: f64| -> Result<f64> {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(Error::invalid(
                    &format!("wind.{n}"),
                    v,
                    "expected a value > 0",
                ))
            }
        };
        let lambda = crate::ship::length_ratio("wind", self.for_lpp_m, p.lpp, scales)?;
        let at = pos("frontal_area_m2", self.frontal_area_m2)? * lambda * lambda;
        let al = pos("lateral_area_m2", self.lateral_area_m2)? * lambda * lambda;
        // Above-water areas of a hull no higher than it is long (1e308 m2 used to be accepted).
        let l2 = p.lpp * p.lpp;
        for (n, a, v) in [
            ("frontal_area_m2", at, self.frontal_area_m2),
            ("lateral_area_m2", al, self.lateral_area_m2),
        ] {
            if a > l2 {
                return Err(Error::invalid(
                    &format!("wind.{n}"),
                    crate::error::short_number(v),
                    "expected an area <= Lpp^2 (at the ship's length, for_lpp_m)",
                ));
            }
        }
        let loa = match self.loa_m {
            Some(l) => pos("loa_m", l)? * lambda,
            None => 1.03 * p.lpp,
        };
        let ass = self
            .superstructure_area_m2
            .map(|a| a * lambda * lambda)
            .unwrap_or(0.2 * al);
        if !(ass.is_finite() && ass >= 0.0 && ass <= al) {
            return Err(Error::invalid(
                "wind.superstructure_area_m2",
                ass,
                "expected 0 <= A_SS <= A_L",
            ));
        }
        let s = match self.lateral_perimeter_m {
            Some(v) => pos("lateral_perimeter_m", v)? * lambda,
            None => loa + 2.0 * al / loa,
        };
        let c = match self.centroid_from_bow_m {
            Some(v) => pos("centroid_from_bow_m", v)? * lambda,
            None => 0.5 * loa,
        };
        if c > loa {
            return Err(Error::invalid(
                "wind.centroid_from_bow_m",
                c,
                "expected a distance <= L_OA",
            ));
        }
        let m = self.mast_groups.unwrap_or(1.0);
        if !(m.is_finite() && (0.0..=20.0).contains(&m)) {
            return Err(Error::invalid(
                "wind.mast_groups",
                crate::error::short_number(m),
                "expected a count 0 <= mast_groups <= 20",
            ));
        }
        let rho_air = pos("rho_air_kg_m3", self.rho_air_kg_m3.unwrap_or(1.225))?;
        let fujiwara = match self.model.as_deref() {
            None | Some("isherwood") => None,
            Some("fujiwara") => {
                let need = |n: &str, v: Option<f64>| -> Result<f64> {
                    v.ok_or_else(|| {
                        Error::invalid(
                            &format!("wind.{n}"),
                            "missing",
                            "required by model = \"fujiwara\"",
                        )
                    })
                };
                need("superstructure_area_m2", self.superstructure_area_m2)?;
                need("centroid_from_bow_m", self.centroid_from_bow_m)?;
                let hc = pos(
                    "centroid_height_m",
                    need("centroid_height_m", self.centroid_height_m)?,
                )? * lambda;
                let hbr = pos(
                    "bridge_height_m",
                    need("bridge_height_m", self.bridge_height_m)?,
                )? * lambda;
                if hc >= hbr {
                    return Err(Error::invalid(
                        "wind.centroid_height_m",
                        hc,
                        "expected H_C below bridge_height_m (H_BR)",
                    ));
                }
                if ass <= 0.0 {
                    return Err(Error::invalid(
                        "wind.superstructure_area_m2",
                        ass,
                        "expected A_OD > 0 for model = \"fujiwara\"",
                    ));
                }
                Some(Fujiwara::new(
                    loa,
                    p.beam,
                    at,
                    al,
                    ass,
                    0.5 * loa - c,
                    hc,
                    hbr,
                ))
            }
            Some(other) => {
                return Err(Error::invalid(
                    "wind.model",
                    format!("{other:?}"),
                    "expected \"isherwood\" or \"fujiwara\"",
                ))
            }
        };
        let b = p.beam;
        let r = [
            2.0 * al / (loa * loa),
            2.0 * at / (b * b),
            loa / b,
            s / loa,
            c / loa,
        ];
        let mut curves = [[0.0; 3]; 19];
        for (k, cv) in curves.iter_mut().enumerate() {
            if let Some(f) = &fujiwara {
                *cv = f.at((10.0 * k as f64).to_radians());
                continue;
            }
            let a = &ISHERWOOD_A[k];
            let bb = &ISHERWOOD_B[k];
            let cc = &ISHERWOOD_C[k];
            let cx = -(a[0]
                + a[1] * r[0]
                + a[2] * r[1]
                + a[3] * r[2]
                + a[4] * r[3]
                + a[5] * r[4]
                + a[6] * m);
            let cy = bb[0]
                + bb[1] * r[0]
                + bb[2] * r[1]
                + bb[3] * r[2]
                + bb[4] * r[3]
                + bb[5] * r[4]
                + bb[6] * ass / al;
            let cn =
                cc[0] + cc[1] * r[0] + cc[2] * r[1] + cc[3] * r[2] + cc[4] * r[3] + cc[5] * r[4];
            *cv = [cx, cy, cn];
        }
        Ok(WindAreas {
            frontal_area: at,
            lateral_area: al,
            loa,
            rho_air,
            curves,
            fujiwara,
        })
    }
}

impl WindAreas {
    /// (C_X, C_Y, C_N) at |γ| \[rad\] in \[0, π\]: Isherwood linear between the 10° table
    /// points, Fujiwara exact.
    #[inline]
    pub fn coefficients(&self, gamma_abs: f64) -> [f64; 3] {
        if let Some(f) = &self.fujiwara {
            return f.at(gamma_abs);
        }
        let s = (gamma_abs.to_degrees() / 10.0).clamp(0.0, 18.0);
        // `s` is in [0, 18] (or NaN, which both casts map to 0), where truncation is floor:
        // the cast alone gives the same index without a call to `floor` (no SSE4.1 rounding
        // instruction on the baseline x86-64 target).
        let i = (s as usize).min(17);
        let f = s - i as f64;
        let (a, b) = (&self.curves[i], &self.curves[i + 1]);
        [
            a[0] + f * (b[0] - a[0]),
            a[1] + f * (b[1] - a[1]),
            a[2] + f * (b[2] - a[2]),
        ]
    }

    /// Wind forces about midship for a true wind `speed` \[m/s\] from `from` \[rad\], ship heading
    /// `psi` \[rad\] and ship velocity over ground in body axes (`ug`, `vg`) \[m/s\].
    #[inline]
    pub fn forces(&self, speed: f64, from: f64, psi: f64, ug: f64, vg: f64) -> Forces {
        self.forces_rel(
            speed,
            crate::fastmath::rel_sin_cos(from.sin_cos(), psi.sin_cos()),
            ug,
            vg,
        )
    }

    /// [`WindAreas::forces`] with the wind's direction off the bow given as
    /// (sin, cos)(from − ψ) = [`crate::fastmath::rel_sin_cos`] of (sin, cos) of `from` and of
    /// ψ: the right-hand side has ψ's and remembers `from`'s across steps, so the wind costs
    /// no trigonometric call per evaluation. The apparent-wind angle is
    /// [`crate::fastmath::atan2_circle`] (a wind from abaft puts it in the left half-plane).
    #[inline]
    pub fn forces_rel(&self, speed: f64, rel_sin_cos: (f64, f64), ug: f64, vg: f64) -> Forces {
        // True wind velocity (toward) in body axes, then apparent = true − ship.
        let (s, c) = rel_sin_cos;
        let ax = -speed * c - ug;
        let ay = -speed * s - vg;
        let q = 0.5 * self.rho_air * (ax * ax + ay * ay);
        if q == 0.0 {
            return Forces::default();
        }
        let gamma = crate::fastmath::atan2_circle(-ay, -ax);
        let [cx, cy, cn] = self.coefficients(gamma.abs());
        let sg = if gamma >= 0.0 { 1.0 } else { -1.0 };
        Forces {
            x: q * self.frontal_area * cx,
            y: -sg * q * self.lateral_area * cy,
            n: -sg * q * self.lateral_area * self.loa * cn,
        }
    }
}

#[cfg(test)]
mod tests {
    /// The wind force through the subtraction formulas and the whole-circle atan2 against
    /// the direct form, (from − ψ).sin_cos() and `f64::atan2`, for both built-in ships with
    /// wind areas (Isherwood) and container300 with Fujiwara's coefficients (the assumed
    /// areas of `tests/sources.rs`), over winds from every side, headings round the circle
    /// and ship velocities ahead and astern: the same to 1e-12 of the force's scale.
    #[test]
    fn forces_match_the_direct_angle_form() {
        let fujiwara = include_str!("../../../../ships/container300.toml").replace(
            "[wind]\n",
            "[wind]\nmodel = \"fujiwara\"\nsuperstructure_area_m2 = 5200.0\n\
             centroid_from_bow_m = 153.0\ncentroid_height_m = 14.4\nbridge_height_m = 41.0\n",
        );
        let ships = [
            crate::Ship::load("kvlcc2", "full").unwrap(),
            crate::Ship::load("container300", "full").unwrap(),
            crate::ShipFile::from_toml(&fujiwara, "container300 fujiwara")
                .unwrap()
                .build("full")
                .unwrap(),
        ];
        assert!(ships[2].wind.as_ref().unwrap().fujiwara.is_some());
        for (name, ship) in ["kvlcc2", "container300", "container300 fujiwara"]
            .iter()
            .zip(&ships)
        {
            let w = ship.wind.as_ref().unwrap();
            let mut worst: f64 = 0.0;
            for i in 0..72 {
                let from = (i as f64 * 5.0 + 0.3).to_radians();
                for j in 0..36 {
                    let psi = (j as f64 * 10.0 - 175.0).to_radians();
                    for (speed, ug, vg) in [(20.0, 5.0, 0.3), (8.0, 7.5, -0.8), (15.0, -1.0, 0.0)] {
                        let got = w.forces(speed, from, psi, ug, vg);
                        let (s, c) = (from - psi).sin_cos();
                        let (ax, ay) = (-speed * c - ug, -speed * s - vg);
                        let q = 0.5 * w.rho_air * (ax * ax + ay * ay);
                        let gamma = (-ay).atan2(-ax);
                        let [cx, cy, cn] = w.coefficients(gamma.abs());
                        let sg = if gamma >= 0.0 { 1.0 } else { -1.0 };
                        let scale = q * w.lateral_area * w.loa;
                        let want = [
                            q * w.frontal_area * cx,
                            -sg * q * w.lateral_area * cy,
                            -sg * scale * cn,
                        ];
                        for (g, e) in [got.x, got.y, got.n].iter().zip(want) {
                            worst = worst.max((g - e).abs() / scale);
                        }
                    }
                }
            }
            assert!(worst < 1e-12, "{name}: {worst:e}");
        }
    }

    /// The table index of [`super::WindAreas::coefficients`] by cast is the floor's on every
    /// input the clamp lets through (a sweep over [0, 18] at 1/64 degree steps, the ends,
    /// the values either side of each table point, and NaN).
    #[test]
    fn table_index_by_cast_is_the_floor() {
        let mut xs: Vec<f64> = (0..=180 * 64 * 10)
            .map(|k| (k as f64 / 64.0).to_radians().to_degrees() / 10.0)
            .collect();
        for k in 0..=18 {
            let t = k as f64;
            xs.extend([t, t.next_down(), t.next_up()]);
        }
        xs.push(f64::NAN);
        for x in xs {
            let s = x.clamp(0.0, 18.0);
            assert_eq!((s as usize).min(17), (s.floor() as usize).min(17), "{x}");
        }
    }
}
