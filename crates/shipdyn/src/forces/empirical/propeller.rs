//! The seed 000 propeller (eqs. 16–19): X_P = (1 − t) ρ n² D⁴ K_T(J), Inoue's drift-corrected
//! wake, Holtrop–Mennen w and t, B-series K_T/K_Q unless the ship file gives them.

use serde::Deserialize;

use super::bseries::{bseries_cubic, BSERIES_KQ, BSERIES_KT};
use super::check_range;
use super::holtrop::HullForm;
use crate::error::{Error, Result};
use crate::forces::mmg::check_ranges;
use crate::forces::{Motion, PropellerModel, PropellerState};
use crate::ship::Particulars;

/// `[propeller] model = "empirical"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalPropellerFile {
    /// Number of blades Z (B-series: 2..7).
    pub blades: u32,
    /// Pitch ratio P/D at 0.7 R (B-series: 0.5..1.4).
    pub pitch_ratio: f64,
    /// Expanded blade-area ratio A_E/A_0 (B-series: 0.3..1.05).
    pub area_ratio: f64,
    /// Propeller position x'_P = x_P / L_pp (negative aft of midship), for β_P (eq. 19).
    pub xp_prime: f64,
    /// Straight-ahead wake fraction w (default: Holtrop–Mennen 1982 at the approach speed).
    pub wake_fraction: Option<f64>,
    /// Thrust deduction t (default: Holtrop–Mennen 1982).
    pub thrust_deduction: Option<f64>,
    /// Open-water K_T = k0 + k1 J + k2 J² (default: the B-series regression).
    pub k_t: Option<[f64; 3]>,
    /// Open-water K_Q = q0 + q1 J + q2 J² (default: the B-series regression).
    pub k_q: Option<[f64; 3]>,
    /// Wake-change constant K₁ in w_P = w exp(K₁ β_P²) (default −4, Inoue et al. 1981, eq. 18).
    pub wake_k1: Option<f64>,
}

/// The paper's propeller (eqs. 16–19) with its open-water curves reduced to cubics in J.
#[derive(Debug, Clone)]
pub struct EmpiricalPropeller {
    /// Straight-ahead wake fraction w.
    pub wake_fraction: f64,
    /// Thrust deduction t.
    pub thrust_deduction: f64,
    /// x'_P.
    pub xp_prime: f64,
    /// P/D.
    pub pitch_ratio: f64,
    /// Wake-change constant K₁.
    pub wake_k1: f64,
    /// K_T(J) = Σ kt\[i\] Jⁱ.
    pub kt_poly: [f64; 4],
    /// K_Q(J) = Σ kq\[i\] Jⁱ.
    pub kq_poly: [f64; 4],
}

/// Largest advance ratio at which the open-water polynomials are evaluated (above the
/// zero-thrust J of every B-series propeller, P/D ≤ 1.4).
pub const J_MAX: f64 = 1.6;

/// Inoue et al. (1981) wake-change constant K₁ (paper eq. 18).
pub const WAKE_K1: f64 = -4.0;

impl EmpiricalPropeller {
    /// Builds the propeller; `form` (the empirical hull's) supplies Holtrop–Mennen w and t where
    /// the block does not give them.
    pub fn new(
        f: &EmpiricalPropellerFile,
        p: &Particulars,
        form: Option<&HullForm>,
    ) -> Result<EmpiricalPropeller> {
        let z = f.blades;
        if !(2..=7).contains(&z) {
            return Err(Error::invalid(
                "propeller.blades",
                z,
                "the Wageningen B-series covers 2 to 7 blades",
            ));
        }
        let pd = check_range(
            "propeller.pitch_ratio",
            f.pitch_ratio,
            0.5,
            1.4,
            "the Wageningen B-series covers 0.5 <= P/D <= 1.4",
        )?;
        let ae = check_range(
            "propeller.area_ratio",
            f.area_ratio,
            0.3,
            1.05,
            "the Wageningen B-series covers 0.3 <= AE/A0 <= 1.05",
        )?;
        let xp_prime = check_range(
            "propeller.xp_prime",
            f.xp_prime,
            -0.6,
            0.0,
            "expected -0.6 <= x'_P <= 0 (aft of midship)",
        )?;
        let need_form = |what: &str| {
            Error::invalid(
                &format!("propeller.{what}"),
                "missing",
                "give it, or use an empirical [hull] block so that Holtrop-Mennen can estimate it",
            )
        };
        let w = match (f.wake_fraction, form) {
            (Some(w), _) => w,
            (None, Some(h)) => h.holtrop_wake(p.approach_speed, p.prop_diameter),
            (None, None) => return Err(need_form("wake_fraction")),
        };
        let t = match (f.thrust_deduction, form) {
            (Some(t), _) => t,
            (None, Some(h)) => h.holtrop_thrust_deduction(p.prop_diameter),
            (None, None) => return Err(need_form("thrust_deduction")),
        };
        let w = check_range(
            "propeller.wake_fraction",
            w,
            0.0,
            0.7,
            "expected 0 <= w <= 0.7",
        )?;
        let t = check_range(
            "propeller.thrust_deduction",
            t,
            0.0,
            0.5,
            "expected 0 <= t <= 0.5",
        )?;
        let zf = f64::from(z);
        let kt_poly = match f.k_t {
            Some(k) => {
                // The MMG propeller's ranges (crates/shipdyn/src/forces/mmg.rs).
                check_ranges(
                    "propeller",
                    &[
                        ("k_t[0]", k[0], (0.0, 1.0)),
                        ("k_t[1]", k[1], (-2.0, 2.0)),
                        ("k_t[2]", k[2], (-2.0, 2.0)),
                    ],
                )?;
                [k[0], k[1], k[2], 0.0]
            }
            None => bseries_cubic(&BSERIES_KT, pd, ae, zf),
        };
        let kq_poly = match f.k_q {
            Some(k) => {
                check_ranges(
                    "propeller",
                    &[
                        ("k_q[0]", k[0], (0.0, 0.2)),
                        ("k_q[1]", k[1], (-1.0, 1.0)),
                        ("k_q[2]", k[2], (-1.0, 1.0)),
                    ],
                )?;
                [k[0], k[1], k[2], 0.0]
            }
            None => bseries_cubic(&BSERIES_KQ, pd, ae, zf),
        };
        if !(kt_poly[0] > 0.0 && kq_poly[0] > 0.0) {
            return Err(Error::invalid(
                "propeller",
                format!("K_T(0) = {:.4}, K_Q(0) = {:.5}", kt_poly[0], kq_poly[0]),
                "expected positive bollard thrust and torque",
            ));
        }
        let wake_k1 = match f.wake_k1 {
            None => WAKE_K1,
            Some(k) => check_range(
                "propeller.wake_k1",
                k,
                -20.0,
                0.0,
                "expected -20 <= K1 <= 0 (the wake falls off with the inflow angle)",
            )?,
        };
        Ok(EmpiricalPropeller {
            wake_k1,
            wake_fraction: w,
            thrust_deduction: t,
            xp_prime,
            pitch_ratio: pd,
            kt_poly,
            kq_poly,
        })
    }

    /// Open-water thrust coefficient K_T(J), J held in \[0, [`J_MAX`]\].
    ///
    /// The regression is a fit over the first quadrant (0 ≤ J ≤ the zero-thrust J, at most
    /// about 1.4). Outside, its cubic grows like J³, and the thrust ρ n² D⁴ K_T = ρ D u_A³/n
    /// would grow without bound as n → 0 at a finite speed (a stopping engine) or as u turns
    /// negative. Held at the ends, the thrust stays ρ n² D⁴ K_T(0) ≥ … ≥ ρ n² D⁴ K_T(J_MAX)
    /// and vanishes with n; inside the range it is the regression, bit for bit.
    #[inline]
    pub fn kt(&self, j: f64) -> f64 {
        let j = j.clamp(0.0, J_MAX);
        let c = &self.kt_poly;
        c[0] + j * (c[1] + j * (c[2] + j * c[3]))
    }

    /// Open-water torque coefficient K_Q(J) (for torque, delivered power and fuel:
    /// Q = ρ n² D⁵ K_Q), J held as in [`EmpiricalPropeller::kt`].
    #[inline]
    pub fn kq(&self, j: f64) -> f64 {
        let j = j.clamp(0.0, J_MAX);
        let c = &self.kq_poly;
        c[0] + j * (c[1] + j * (c[2] + j * c[3]))
    }
}

impl PropellerModel for EmpiricalPropeller {
    /// K_Q(J): the ship file's polynomial or the B-series regression.
    fn torque_coefficient(&self, j: f64) -> Option<f64> {
        Some(self.kq(j))
    }

    /// Paper eqs. 16–19: X_P = (1 − t) ρ n² D⁴ K_T(J_P), J_P = u (1 − w_P)/(n D),
    /// w_P = w exp(K₁ β_P²) with K₁ = −4, β_P = β − x'_P r'. The propeller gives no sway force
    /// or yaw moment (paper: "thrust in the x-direction").
    #[inline]
    fn propeller_motion(&self, p: &Particulars, m: &Motion, n: f64) -> PropellerState {
        let beta_p = m.beta - self.xp_prime * m.r_prime;
        let wp = self.wake_fraction * (self.wake_k1 * beta_p * beta_p).exp();
        let one_minus_wp = 1.0 - wp;
        PropellerState::open_water(p, m.u, n, one_minus_wp, self.thrust_deduction, |j| {
            self.kt(j)
        })
    }
}
