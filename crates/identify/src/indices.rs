//! Indices-only identification: the weaker target of published manoeuvring indices (advance,
//! transfer, tactical diameter, zigzag overshoots, as in MARIN's KVLCC2 free-running tests)
//! instead of time series.
//!
//! Each target manoeuvre is simulated as the standard manoeuvre of `shipdyn::manoeuvre`
//! (approach at the ship's approach speed, self-propulsion rpm, rate-limited rudder), and the
//! residuals (simulated − target)/σ are the lengths over L_pp with σ_L and the overshoots with
//! σ_os. The σ are the stated scatter of the target data, not sensor noise (for MARIN's tests
//! the default 0.05 L and 1° are assumptions, said so in the report). The fit is the same as
//! for trials (multi-start Hooke–Jeeves over the free coefficients, then Levenberg–Marquardt,
//! covariance s²(JᵀJ)⁻¹ with s² = cost/(N − p)); with a handful of indices, only very few
//! coefficients can be identifiable, and the warnings say which are not.

use rayon::prelude::*;
use shipdyn::environment::Calm;
use shipdyn::manoeuvre::{turning_circle, zigzag, TurningSettings, ZigzagSettings};
use shipdyn::Ship;

use crate::error::{Error, Result};
use crate::fit::{global_stage, levenberg_marquardt, normal, uncertainty, Fit, Settings};
use crate::model;

/// One indices target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// Turning circle at `rudder` \[rad\]: advance, transfer, tactical diameter over L_pp.
    Turn {
        /// Rudder \[rad\] (negative = port).
        rudder: f64,
        /// Advance / L.
        advance_l: f64,
        /// Transfer / L.
        transfer_l: f64,
        /// Tactical diameter / L.
        tactical_diameter_l: f64,
    },
    /// Zigzag δ/ψ: first and second overshoots \[rad\].
    Zigzag {
        /// Rudder \[rad\].
        rudder: f64,
        /// Check angle \[rad\].
        check: f64,
        /// First to starboard.
        first_starboard: bool,
        /// First and second overshoot \[rad\].
        overshoots: [f64; 2],
    },
}

impl Target {
    /// Number of residuals.
    pub fn len(&self) -> usize {
        match self {
            Target::Turn { .. } => 3,
            Target::Zigzag { .. } => 2,
        }
    }

    /// Always false (every target has indices).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The same indices simulated with `ship` (lengths over L_pp, overshoots in rad); `None`
    /// when the manoeuvre fails.
    pub fn simulate(&self, ship: &Ship, dt: f64) -> Option<Vec<f64>> {
        let l = ship.particulars.lpp;
        match *self {
            Target::Turn { rudder, .. } => {
                let t = turning_circle(ship, &Calm, &TurningSettings::new(rudder, dt)).ok()?;
                Some(vec![
                    t.advance()? / l,
                    t.transfer()? / l,
                    t.tactical_diameter()? / l,
                ])
            }
            Target::Zigzag {
                rudder,
                check,
                first_starboard,
                ..
            } => {
                let z = zigzag(
                    ship,
                    &Calm,
                    &ZigzagSettings::new(rudder, check, first_starboard, dt),
                )
                .ok()?;
                (z.overshoots.len() >= 2).then(|| z.overshoots[..2].to_vec())
            }
        }
    }

    fn values(&self) -> Vec<f64> {
        match *self {
            Target::Turn {
                advance_l,
                transfer_l,
                tactical_diameter_l,
                ..
            } => vec![advance_l, transfer_l, tactical_diameter_l],
            Target::Zigzag { overshoots, .. } => overshoots.to_vec(),
        }
    }
}

/// Scatter of the target indices.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IndexSigma {
    /// σ of advance, transfer, tactical diameter over L_pp.
    pub length_l: f64,
    /// σ of an overshoot \[rad\].
    pub overshoot: f64,
}

impl Default for IndexSigma {
    /// 0.05 L and 1° (assumed scatter of free-running model tests).
    fn default() -> Self {
        IndexSigma {
            length_l: 0.05,
            overshoot: 1f64.to_radians(),
        }
    }
}

fn residuals(
    ship: &Ship,
    targets: &[Target],
    sigma: &IndexSigma,
    dt: f64,
    out: &mut [f64],
) -> bool {
    let sims: Vec<Option<Vec<f64>>> = targets.par_iter().map(|t| t.simulate(ship, dt)).collect();
    let mut k = 0;
    for (t, s) in targets.iter().zip(sims) {
        let Some(s) = s else { return false };
        let sg = match t {
            Target::Turn { .. } => sigma.length_l,
            Target::Zigzag { .. } => sigma.overshoot,
        };
        for (a, b) in s.iter().zip(t.values()) {
            out[k] = (a - b) / sg;
            k += 1;
        }
    }
    true
}

/// Identifies `settings.free` of `start` from indices `targets` (see the module documentation;
/// `settings.dt` is the manoeuvre step). The [`Fit`] has no initial states; its observations
/// are the targets' indices, its evaluations each simulate every target.
pub fn identify_indices(
    start: &Ship,
    targets: &[Target],
    sigma: &IndexSigma,
    settings: &Settings,
) -> Result<Fit> {
    if targets.is_empty() || settings.free.is_empty() {
        return Err(Error::setting(
            "targets",
            "[]",
            "need targets and free coefficients",
        ));
    }
    if !(sigma.length_l > 0.0 && sigma.overshoot > 0.0) {
        return Err(Error::setting(
            "sigma",
            format!("{sigma:?}"),
            "expected sigmas > 0",
        ));
    }
    let p = settings.free.len();
    let idx = settings
        .free
        .iter()
        .map(|f| model::coefficient_index(&f.name))
        .collect::<Result<Vec<_>>>()?;
    let x0 = idx
        .iter()
        .map(|&k| model::get(start, k))
        .collect::<Result<Vec<_>>>()?;
    for (f, v) in settings.free.iter().zip(&x0) {
        if !(f.lower < f.upper && (f.lower..=f.upper).contains(v)) {
            return Err(Error::setting(
                &f.name,
                v,
                format!("start outside the bounds [{}, {}]", f.lower, f.upper),
            ));
        }
    }
    let lower: Vec<f64> = settings.free.iter().map(|f| f.lower).collect();
    let upper: Vec<f64> = settings.free.iter().map(|f| f.upper).collect();
    let range: Vec<f64> = (0..p).map(|j| upper[j] - lower[j]).collect();
    let total: usize = targets.iter().map(Target::len).sum();
    let ship_of = |c: &[f64]| {
        let mut s = start.clone();
        let _ = model::set(&mut s, &idx, c);
        s
    };
    let residual =
        |c: &[f64], r: &mut [f64]| residuals(&ship_of(c), targets, sigma, settings.dt, r);
    let cost = |c: &[f64]| {
        let mut r = vec![0.0; total];
        if residual(c, &mut r) {
            r.iter().map(|v| v * v).sum()
        } else {
            f64::INFINITY
        }
    };
    let cost_start = cost(&x0);
    if !cost_start.is_finite() {
        return Err(Error::setting(
            "start",
            &start.name,
            "the starting model fails a target manoeuvre",
        ));
    }
    let (coef, cost_global, global) =
        global_stage(cost, &x0, &lower, &upper, cost_start, settings)?;
    let mut evaluations = 1 + global;
    let steps: Vec<f64> = range.iter().map(|r| 1e-4 * r).collect();
    let project = |th: &mut [f64]| {
        for j in 0..p {
            th[j] = th[j].clamp(lower[j], upper[j]);
        }
    };
    let jacobian = |th: &[f64]| -> Vec<Vec<f64>> {
        (0..p)
            .into_par_iter()
            .map(|j| {
                let (mut a, mut b) = (th.to_vec(), th.to_vec());
                a[j] += steps[j];
                b[j] -= steps[j];
                let (mut ra, mut rb) = (vec![0.0; total], vec![0.0; total]);
                if residual(&a, &mut ra) && residual(&b, &mut rb) {
                    ra.iter()
                        .zip(&rb)
                        .map(|(x, y)| (x - y) / (2.0 * steps[j]))
                        .collect()
                } else {
                    vec![0.0; total]
                }
            })
            .collect()
    };
    let mut r = vec![0.0; total];
    if !residual(&coef, &mut r) {
        return Err(Error::setting(
            "start",
            &start.name,
            "the model fails after the global stage",
        ));
    }
    let lm = levenberg_marquardt(
        coef,
        r,
        &residual,
        &jacobian,
        &project,
        &steps,
        settings.lm_iterations,
    );
    let jac = jacobian(&lm.theta);
    evaluations += 1 + lm.evaluations + 2 * p;
    let (a, _) = normal(&jac, &lm.r);
    let s2 = lm.cost / (total.saturating_sub(p).max(1)) as f64;
    let u = uncertainty(
        &a,
        s2,
        &settings.free,
        &x0,
        &lm.theta,
        settings.singular_tol,
    );
    Ok(Fit {
        ship: ship_of(&lm.theta),
        coefficients: u.coefficients,
        correlation: u.correlation,
        cost_start,
        cost_global,
        cost: lm.cost,
        observations: total,
        variance_factor: s2,
        eigenvalues: u.eigenvalues,
        initial: Vec::new(),
        evaluations,
        lm_iterations: lm.iterations,
        warnings: u.warnings,
    })
}
