//! Wave forces: the mean second-order drift forces of Ankudinov & Jakobsen (seed 000 eq. 36)
//! and the added resistance in waves of Sasaki (2008) as used in seed 001 (eqs. 19–22).
//!
//! Seed 000 eq. 36, with β the direction in which the waves travel relative to the bow
//! (β = π: head seas), L = L_WL, T = draught, H = H_1/3:
//!
//! X_WD = 0.0388 ρ g B C_B H² f cos β, Y_WD = 0.0388 ρ g L H² f sin β,
//! N_WD = −0.125 ρ g L T H² f cos β sin β − 0.03 Y_WD L, f = sin²(T / (2H)).
//!
//! *Reconstruction*: taken literally, f = sin²(T/(2H)) oscillates between 0 and 1 as H varies
//! (for KVLCC2, T/(2H) = 10.4 rad at H = 1 m), which has no physical meaning: drift forces grow
//! monotonically with wave height. We read f as the draught factor that rises from 0 for a hull
//! much shallower than the waves to 1 for a hull that reflects them fully, i.e.
//! f = sin²(min(T/(2H), π/2)); for every ship and sea state of this project (T ≥ π H) f = 1.
//!
//! Seed 001 eqs. 19–22 (Sasaki 2008), for head seas:
//! R_AW = C1 · ½ ρ g (1 + C2 F_nB^0.8) H² B B_fcp², F_nB = V/√(gB),
//! B_fcp² = 1 / (1 + 2 (1 − C_pf) C_pf)², C1 = 0.46, C2 = 2.0 for B_fcp > 0.3, else
//! C2 = 2.0 + 60 (0.3 − B_fcp). *Reconstruction*: eq. 22 is printed "60(0.3 + B_fxp)", which
//! would jump from 2 to 20 at B_fcp = 0.3; the sign is taken as minus so that C2 is continuous.
//! Outside head seas the resistance is scaled by (1 + cos χ)/2 (χ = 0 head seas, π following),
//! our choice, since Sasaki's formula is for head seas only.
//!
//! Which surge term applies is a ship setting (`[waves] surge = "ankudinov" | "sasaki"`),
//! because both describe the same mean surge force; sway and yaw always come from eq. 36.

use serde::Deserialize;

use super::Forces;
use crate::error::{short_number, Error, Result};
use crate::ship::Particulars;
use crate::units::G;

/// `[waves]` block of a ship file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WavesFile {
    /// Waterline length \[m\] at the ship of length `for_lpp_m` (default: the hull's waterline,
    /// see [`WaveParams`]'s constructor).
    pub lwl_m: Option<f64>,
    /// Lpp of the ship `lwl_m` belongs to \[m\]: at a scale of another Lpp, L_WL scales with
    /// Lpp/this (as `[wind] for_lpp_m`). Required with `lwl_m` when the file has several
    /// scales; without `lwl_m` the default follows each scale's Lpp anyway.
    pub for_lpp_m: Option<f64>,
    /// Prismatic coefficient of the fore body C_pf (default C_B / 0.99).
    pub cpf: Option<f64>,
    /// Surge term: `"ankudinov"` (seed 000 eq. 36, default) or `"sasaki"` (seed 001 eq. 19).
    pub surge: Option<String>,
}

/// Which mean surge force in waves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WaveSurge {
    /// X_WD of seed 000 eq. 36.
    Ankudinov,
    /// R_AW of seed 001 eq. 19.
    Sasaki,
}

/// Range of L_WL/L_pp accepted in `[waves] lwl_m` (see [`WaveParams`]'s constructor).
pub const LWL_OVER_LPP: (f64, f64) = (0.8, 1.2);

/// Validated wave-force parameters (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveParams {
    /// Waterline length \[m\].
    pub lwl: f64,
    /// Beam \[m\].
    pub beam: f64,
    /// Draught \[m\].
    pub draft: f64,
    /// Block coefficient.
    pub cb: f64,
    /// Fore-body prismatic coefficient.
    pub cpf: f64,
    /// Water density \[kg/m³\].
    pub rho: f64,
    /// Surge model.
    pub surge: WaveSurge,
}

/// Default L_WL/L_pp of a hull whose data give no waterline (the MMG set): KVLCC2's
/// 325.5 m / 320 m = 1.01719 (seed 000 Table 1), rounded.
pub const DEFAULT_LWL_OVER_LPP: f64 = 1.017;

impl WaveParams {
    /// Binds `[waves]` to the particulars of the scale being built. `hull_lwl` is the hull's
    /// own waterline \[m\] where its data give one (an empirical or Kijima hull:
    /// `[hull] lwl_over_lpp` × Lpp, itself 1 × Lpp by default).
    ///
    /// *Decision* (L_WL default): without `lwl_m`, L_WL is the hull's waterline, so that one
    /// ship file has one waterline: the empirical KVLCC2 files give `lwl_over_lpp = 1.01719`
    /// (325.5 m) and their wave forces used 1.017 Lpp (325.44 m); container300's hull takes
    /// L_WL = Lpp (its assumed default) and its waves used 1.017 Lpp. Only a hull without a
    /// waterline in its data (MMG) falls back to [`DEFAULT_LWL_OVER_LPP`] × Lpp.
    pub(crate) fn new(
        file: Option<&WavesFile>,
        p: &Particulars,
        hull_lwl: Option<f64>,
        scales: &[&str],
    ) -> Result<WaveParams> {
        let lwl = match file.and_then(|f| f.lwl_m.map(|l| (l, f.for_lpp_m))) {
            None => hull_lwl.unwrap_or(DEFAULT_LWL_OVER_LPP * p.lpp),
            Some((l, for_lpp)) => {
                let lambda = crate::ship::length_ratio("waves", for_lpp, p.lpp, scales)?;
                // L_WL/L_pp of real hulls is about 0.97 to 1.05 (a bulb or a raked stem reaches
                // beyond the FP, a transom stern may end before the AP); 0.8 to 1.2 leaves room
                // and still refuses a length of another scale (325.5 m on a 7 m model).
                let at = for_lpp.unwrap_or(p.lpp);
                let ratio = l / at;
                if !(ratio >= LWL_OVER_LPP.0 && ratio <= LWL_OVER_LPP.1) {
                    return Err(Error::invalid(
                        "waves.lwl_m",
                        short_number(l),
                        &format!(
                            "expected {} Lpp <= lwl_m <= {} Lpp ({} to {} m for Lpp = {} m)",
                            LWL_OVER_LPP.0,
                            LWL_OVER_LPP.1,
                            short_number(LWL_OVER_LPP.0 * at),
                            short_number(LWL_OVER_LPP.1 * at),
                            short_number(at)
                        ),
                    ));
                }
                l * lambda
            }
        };
        let cpf = file.and_then(|f| f.cpf).unwrap_or((p.cb / 0.99).min(1.0));
        if !(cpf.is_finite() && cpf > 0.0 && cpf <= 1.0) {
            return Err(Error::invalid("waves.cpf", cpf, "expected 0 < C_pf <= 1"));
        }
        let surge = match file.and_then(|f| f.surge.as_deref()) {
            None | Some("ankudinov") => WaveSurge::Ankudinov,
            Some("sasaki") => WaveSurge::Sasaki,
            Some(other) => {
                return Err(Error::invalid(
                    "waves.surge",
                    other,
                    "expected \"ankudinov\" or \"sasaki\"",
                ))
            }
        };
        Ok(WaveParams {
            lwl,
            beam: p.beam,
            draft: p.draft,
            cb: p.cb,
            cpf,
            rho: p.rho,
            surge,
        })
    }

    /// Draught factor f of eq. 36 (see the module doc for the reconstruction).
    #[inline]
    pub fn draught_factor(&self, hs: f64) -> f64 {
        let a = (self.draft / (2.0 * hs)).min(std::f64::consts::FRAC_PI_2);
        if a == std::f64::consts::FRAC_PI_2 {
            // sin(π/2 rounded) = 1 − 1.9e-33 rounds to exactly 1 (checked by a test), so this
            // is `a.sin()²` bit for bit without the call: every sea state of a ship whose
            // draught is at least π H_1/3 (all of this project's), once per force evaluation.
            return 1.0;
        }
        let s = a.sin();
        s * s
    }

    /// Sasaki's head-sea added resistance \[N\] at speed `speed` \[m/s\] in H_1/3 = `hs` \[m\].
    pub fn added_resistance_head(&self, speed: f64, hs: f64) -> f64 {
        let fnb = speed / (G * self.beam).sqrt();
        let d = 1.0 + 2.0 * (1.0 - self.cpf) * self.cpf;
        let bfcp2 = 1.0 / (d * d);
        let bfcp = bfcp2.sqrt();
        let c2 = if bfcp > 0.3 {
            2.0
        } else {
            2.0 + 60.0 * (0.3 - bfcp)
        };
        0.46 * 0.5
            * self.rho
            * G
            * (1.0 + c2 * fnb.max(0.0).powf(0.8))
            * hs
            * hs
            * self.beam
            * bfcp2
    }

    /// Mean wave forces about midship for H_1/3 = `hs` \[m\] from `from` \[rad\], heading `psi`
    /// \[rad\] and speed through the water `speed` \[m/s\].
    #[inline]
    pub fn forces(&self, hs: f64, from: f64, psi: f64, speed: f64) -> Forces {
        self.forces_rel(
            hs,
            crate::fastmath::rel_sin_cos(from.sin_cos(), psi.sin_cos()),
            speed,
        )
    }

    /// [`WaveParams::forces`] with the waves' direction off the bow given as
    /// (sin, cos)(from − ψ) (see [`crate::forces::wind::WindAreas::forces_rel`]). The waves
    /// travel toward β = from + π − ψ, so sin β = −sin(from − ψ) and cos β = −cos(from − ψ),
    /// and Sasaki's χ = from − ψ needs no call either.
    #[inline]
    pub fn forces_rel(&self, hs: f64, rel_sin_cos: (f64, f64), speed: f64) -> Forces {
        if hs <= 0.0 {
            return Forces::default();
        }
        let f = self.draught_factor(hs);
        let rg = self.rho * G * hs * hs * f;
        // Direction of travel of the waves relative to the bow, β = from + π − ψ.
        let (sb, cb) = (-rel_sin_cos.0, -rel_sin_cos.1);
        let y = 0.0388 * rg * self.lwl * sb;
        let n = -0.125 * rg * self.lwl * self.draft * cb * sb - 0.03 * y * self.lwl;
        let x = match self.surge {
            WaveSurge::Ankudinov => 0.0388 * rg * self.beam * self.cb * cb,
            WaveSurge::Sasaki => {
                -self.added_resistance_head(speed, hs) * 0.5 * (1.0 + rel_sin_cos.1)
            }
        };
        Forces { x, y, n }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The draught factor's shortcut at T/(2H) ≥ π/2 is the formula bit for bit: this libm's
    /// sin(π/2) is exactly 1, and below the cap the formula is evaluated as before.
    #[test]
    fn draught_factor_shortcut_is_the_formula() {
        let s = std::f64::consts::FRAC_PI_2.sin();
        assert_eq!((s * s).to_bits(), 1.0f64.to_bits());
        let w = WaveParams {
            lwl: 325.0,
            beam: 58.0,
            draft: 20.8,
            cb: 0.81,
            cpf: 0.82,
            rho: 1025.0,
            surge: WaveSurge::Ankudinov,
        };
        for hs in [
            0.01,
            0.5,
            1.0,
            2.0,
            4.0,
            6.6,
            6.62,
            6.7,
            10.0,
            20.0,
            1e3,
            f64::NAN,
        ] {
            let a = (w.draft / (2.0 * hs)).min(std::f64::consts::FRAC_PI_2);
            let s = a.sin();
            assert_eq!(
                w.draught_factor(hs).to_bits(),
                (s * s).to_bits(),
                "H = {hs}"
            );
        }
        // Below the cap the factor falls under 1 (T/(2H) < π/2 from H = 6.62 m for T = 20.8 m).
        assert!(w.draught_factor(10.0) < 1.0);
        assert_eq!(w.draught_factor(6.6), 1.0);
    }
}
