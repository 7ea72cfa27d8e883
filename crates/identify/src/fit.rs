//! Output-error identification of free MMG coefficients from recorded manoeuvres.
//!
//! **Cost.** Every fitted trial is re-simulated with its recorded inputs ([`crate::sim`]); the
//! residuals (simulated − measured)/σ of the antenna position, heading, speed log and yaw rate
//! (σ from [`Sensors`]) are stacked, and the cost is their sum of squares — the negative
//! log-likelihood of white Gaussian sensor noise up to a constant. Each trial's start position
//! is eliminated in closed form (variable projection: the mean position residual), and each
//! trial's initial heading ψ₀ and surge u₀ are nuisance parameters estimated with the
//! coefficients (their starting values come from the straight approach), so that errors in the
//! initial state do not leak into the coefficients.
//!
//! **Global stage.** Multi-start Hooke–Jeeves pattern search (`optim::multi_start` with
//! `optim::HookeJeeves`, continuous mode, bounded) over the free coefficients scaled to
//! \[0, 1\] within their bounds, from the starting model and from seeded random points of the
//! box (`optim::rng::Rng`); nuisance parameters fixed at their approach estimates. The
//! lattice-oriented portfolio of `optim` (CMA-ES / iterated local search on a lattice) is not
//! used: the coefficients are continuous.
//!
//! **Refinement.** Levenberg–Marquardt, implemented here (no external crate): central
//! finite-difference Jacobian (step 10⁻⁴ of each coefficient's bound range, 10⁻⁵ rad for ψ₀,
//! 10⁻⁴ m/s for u₀), Marquardt's diagonal scaling (JᵀJ + λ diag JᵀJ), λ ÷3 on success, ×4 on
//! failure, steps projected onto the bounds. Every column is computed independently and the
//! reductions are sequential, so the result is bit-identical for any number of threads.
//!
//! **Uncertainty.** Covariance C = s² (JᵀJ)⁻¹ at the optimum, with the a-posteriori variance
//! factor s² = cost / (N − p) (N observations, p parameters including the nuisances and the
//! eliminated start positions); s² ≈ 1 means the residuals match the stated sensor σ. The
//! inverse is taken through the eigen decomposition of the correlation-scaled information
//! matrix D^-½ JᵀJ D^-½; a coefficient is reported **not identifiable** when it loads (|v| >
//! 0.3) on an eigen-direction whose eigenvalue is below `singular_tol` × the largest, when its
//! standard error exceeds half its magnitude, or when it ends on a bound.

use rayon::prelude::*;
use shipdyn::Ship;

use crate::error::{Error, Result};
use crate::linalg::{cholesky_solve, symmetric_eigen};
use crate::model;
use crate::sim::{
    initial_from_data, observation_count, residual_count, residuals, simulate, Initial, SimOutput,
};
use crate::trial::{Sensors, Trial};

/// A coefficient named free, with its bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct Free {
    /// Coefficient name (see [`model::COEFFICIENTS`]).
    pub name: String,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

impl Free {
    /// A free coefficient with bounds.
    pub fn new(name: &str, lower: f64, upper: f64) -> Free {
        Free {
            name: name.to_string(),
            lower,
            upper,
        }
    }
}

/// Settings of an identification.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// The free coefficients.
    pub free: Vec<Free>,
    /// Largest integration step \[s\].
    pub dt: f64,
    /// Approach window for the initial-state estimates \[s\].
    pub init_window: f64,
    /// Evaluation budget of the global stage (0 = skip it).
    pub global_evals: usize,
    /// Random starts of the global stage besides the starting model.
    pub global_starts: usize,
    /// Seed of the global stage's random starts.
    pub seed: u64,
    /// Most Levenberg–Marquardt iterations.
    pub lm_iterations: usize,
    /// Estimate each trial's ψ₀ and u₀ with the coefficients.
    pub fit_initial: bool,
    /// Relative eigenvalue below which a direction counts as near-singular.
    pub singular_tol: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            free: Vec::new(),
            dt: 1.0,
            init_window: 20.0,
            global_evals: 400,
            global_starts: 2,
            seed: 1,
            lm_iterations: 40,
            fit_initial: true,
            singular_tol: 1e-6,
        }
    }
}

/// One identified coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct Coefficient {
    /// Name.
    pub name: String,
    /// Starting value.
    pub start: f64,
    /// Estimate.
    pub estimate: f64,
    /// Standard error (infinite when the information matrix is singular in its direction).
    pub std_error: f64,
    /// Whether the data identify it (see the module documentation).
    pub identifiable: bool,
    /// Why not, when not.
    pub reason: Option<String>,
}

/// Result of an identification.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The identified ship (starting ship with the estimates set).
    pub ship: Ship,
    /// Free coefficients with estimates and standard errors.
    pub coefficients: Vec<Coefficient>,
    /// Correlation matrix of the coefficients (row-major, p × p).
    pub correlation: Vec<f64>,
    /// Cost (Σ weighted residual²) of the starting model, after the global stage, final.
    pub cost_start: f64,
    /// Cost after the global stage.
    pub cost_global: f64,
    /// Final cost.
    pub cost: f64,
    /// Observations compared.
    pub observations: usize,
    /// A-posteriori variance factor s².
    pub variance_factor: f64,
    /// Eigenvalues of the correlation-scaled information matrix (ascending).
    pub eigenvalues: Vec<f64>,
    /// Estimated initial conditions per trial.
    pub initial: Vec<Initial>,
    /// Objective evaluations (full re-simulations of all trials or of one trial).
    pub evaluations: usize,
    /// Levenberg–Marquardt iterations taken.
    pub lm_iterations: usize,
    /// Warnings (near-singular directions, bounds).
    pub warnings: Vec<String>,
}

struct Problem<'a> {
    base: Ship,
    idx: Vec<usize>,
    trials: &'a [Trial],
    sensors: Sensors,
    dt: f64,
    offsets: Vec<usize>,
    total: usize,
}

thread_local! {
    static BUF: std::cell::RefCell<SimOutput> = std::cell::RefCell::new(SimOutput::default());
}

impl Problem<'_> {
    fn ship(&self, coef: &[f64]) -> Ship {
        let mut s = self.base.clone();
        // Indices were validated when the problem was built.
        let _ = model::set(&mut s, &self.idx, coef);
        s
    }

    /// Residuals of trial `k` into `res`; false when the simulation failed.
    fn trial(&self, ship: &Ship, k: usize, init: Initial, res: &mut [f64]) -> bool {
        BUF.with(|b| {
            let out = &mut b.borrow_mut();
            if simulate(ship, &self.trials[k], &self.sensors, init, self.dt, out) {
                residuals(&self.trials[k], &self.sensors, out, res);
                true
            } else {
                false
            }
        })
    }

    /// All residuals (trials in parallel, each into its own block).
    fn all(&self, coef: &[f64], inits: &[Initial], res: &mut [f64]) -> bool {
        let ship = self.ship(coef);
        let mut blocks: Vec<&mut [f64]> = Vec::with_capacity(self.trials.len());
        let mut rest = res;
        for k in 0..self.trials.len() {
            let (a, b) = rest.split_at_mut(self.offsets[k + 1] - self.offsets[k]);
            blocks.push(a);
            rest = b;
        }
        let ok: Vec<bool> = blocks
            .into_par_iter()
            .enumerate()
            .map(|(k, b)| self.trial(&ship, k, inits[k], b))
            .collect();
        ok.into_iter().all(|o| o)
    }

    fn cost(&self, coef: &[f64], inits: &[Initial]) -> f64 {
        let mut r = vec![0.0; self.total];
        if self.all(coef, inits, &mut r) {
            r.iter().map(|v| v * v).sum()
        } else {
            f64::INFINITY
        }
    }
}

fn unpack(theta: &[f64], p: usize, base: &[Initial], fit_initial: bool) -> Vec<Initial> {
    if !fit_initial {
        return base.to_vec();
    }
    (0..base.len())
        .map(|k| Initial {
            psi: theta[p + 2 * k],
            u: theta[p + 2 * k + 1],
        })
        .collect()
}

/// Identifies the free coefficients of `start` from `trials` (see the module documentation).
pub fn identify(
    start: &Ship,
    trials: &[Trial],
    sensors: &Sensors,
    settings: &Settings,
) -> Result<Fit> {
    sensors.validate()?;
    if trials.is_empty() {
        return Err(Error::setting(
            "fit",
            "[]",
            "name at least one trial to fit",
        ));
    }
    if settings.free.is_empty() {
        return Err(Error::setting(
            "free",
            "[]",
            "name at least one free coefficient",
        ));
    }
    if !(settings.dt.is_finite() && settings.dt > 0.0) {
        return Err(Error::setting("dt_s", settings.dt, "expected a step > 0"));
    }
    let mut idx = Vec::new();
    let mut lower = Vec::new();
    let mut upper = Vec::new();
    let mut x0 = Vec::new();
    for f in &settings.free {
        let k = model::coefficient_index(&f.name)?;
        if idx.contains(&k) {
            return Err(Error::setting("free", &f.name, "named twice"));
        }
        let v = model::get(start, k)?;
        if !(f.lower.is_finite() && f.upper.is_finite() && f.lower < f.upper) {
            return Err(Error::setting(
                &format!("{}.bounds", f.name),
                format!("[{}, {}]", f.lower, f.upper),
                "expected finite lower < upper",
            ));
        }
        if !(f.lower..=f.upper).contains(&v) {
            return Err(Error::setting(
                &f.name,
                v,
                format!(
                    "the starting value lies outside the bounds [{}, {}]",
                    f.lower, f.upper
                ),
            ));
        }
        idx.push(k);
        lower.push(f.lower);
        upper.push(f.upper);
        x0.push(v);
    }
    let n_sp = start.self_propulsion_rps(start.particulars.approach_speed)?;
    for t in trials {
        t.check_inputs(start.particulars.rudder_max, n_sp)?;
    }
    let p = idx.len();
    let mut offsets = vec![0];
    for t in trials {
        offsets.push(offsets.last().copied().unwrap_or(0) + residual_count(t));
    }
    let total = *offsets.last().unwrap_or(&0);
    let prob = Problem {
        base: start.clone(),
        idx,
        trials,
        sensors: *sensors,
        dt: settings.dt,
        offsets,
        total,
    };
    let init0: Vec<Initial> = trials
        .iter()
        .map(|t| initial_from_data(t, settings.init_window))
        .collect();
    let mut evaluations = 0usize;
    let cost_start = prob.cost(&x0, &init0);
    evaluations += 1;
    if !cost_start.is_finite() {
        return Err(Error::setting(
            "start",
            &start.name,
            "the starting model does not simulate the fitted trials (diverged)",
        ));
    }

    // Global stage on the unit box.
    let range: Vec<f64> = (0..p).map(|j| upper[j] - lower[j]).collect();
    let (coef, cost_global, global) = global_stage(
        |c: &[f64]| prob.cost(c, &init0),
        &x0,
        &lower,
        &upper,
        cost_start,
        settings,
    )?;
    evaluations += global;

    // Levenberg–Marquardt on coefficients + nuisances.
    let nt = trials.len();
    let fit_init = settings.fit_initial;
    let np = p + if fit_init { 2 * nt } else { 0 };
    let mut theta = coef.clone();
    if fit_init {
        for i in &init0 {
            theta.push(i.psi);
            theta.push(i.u);
        }
    }
    let steps: Vec<f64> = (0..np)
        .map(|j| {
            if j < p {
                1e-4 * range[j]
            } else if (j - p) % 2 == 0 {
                1e-5
            } else {
                1e-4
            }
        })
        .collect();
    let project = |th: &mut [f64]| {
        for j in 0..p {
            th[j] = th[j].clamp(lower[j], upper[j]);
        }
        for j in p..np {
            if (j - p) % 2 == 1 {
                th[j] = th[j].max(0.1);
            }
        }
    };
    let residual = |th: &[f64], r: &mut [f64]| -> bool {
        prob.all(&th[..p], &unpack(th, p, &init0, fit_init), r)
    };
    // Central-difference Jacobian, column-major (np columns of `total`).
    let jacobian = |th: &[f64]| -> Vec<Vec<f64>> {
        (0..np)
            .into_par_iter()
            .map(|j| {
                let mut col = vec![0.0; total];
                let h = steps[j];
                let mut a = th.to_vec();
                let mut b = th.to_vec();
                a[j] += h;
                b[j] -= h;
                if j < p {
                    let mut ra = vec![0.0; total];
                    let mut rb = vec![0.0; total];
                    let ok = residual(&a, &mut ra) && residual(&b, &mut rb);
                    if ok {
                        for i in 0..total {
                            col[i] = (ra[i] - rb[i]) / (2.0 * h);
                        }
                    }
                } else {
                    let k = (j - p) / 2;
                    let ship = prob.ship(&th[..p]);
                    let (o0, o1) = (prob.offsets[k], prob.offsets[k + 1]);
                    let mut ra = vec![0.0; o1 - o0];
                    let mut rb = vec![0.0; o1 - o0];
                    let ia = unpack(&a, p, &init0, true)[k];
                    let ib = unpack(&b, p, &init0, true)[k];
                    if prob.trial(&ship, k, ia, &mut ra) && prob.trial(&ship, k, ib, &mut rb) {
                        for i in 0..o1 - o0 {
                            col[o0 + i] = (ra[i] - rb[i]) / (2.0 * h);
                        }
                    }
                }
                col
            })
            .collect()
    };
    let mut r = vec![0.0; total];
    if !residual(&theta, &mut r) {
        return Err(Error::setting(
            "start",
            &start.name,
            "the model diverged after the global stage",
        ));
    }
    evaluations += 1;
    let lm = levenberg_marquardt(
        theta,
        r,
        &residual,
        &jacobian,
        &project,
        &steps,
        settings.lm_iterations,
    );
    evaluations += lm.evaluations;
    let (theta, r, cost, iterations) = (lm.theta, lm.r, lm.cost, lm.iterations);

    // Covariance at the optimum.
    let jac = jacobian(&theta);
    evaluations += 2 * np;
    let (a, _) = normal(&jac, &r);
    let observations = trials.iter().map(observation_count).sum::<usize>();
    let dof = observations.saturating_sub(np + 2 * nt).max(1);
    let s2 = cost / dof as f64;
    let Uncertainty {
        coefficients,
        correlation,
        eigenvalues: ev,
        warnings,
    } = uncertainty(&a, s2, &settings.free, &x0, &theta, settings.singular_tol);
    let ship = prob.ship(&theta[..p]);
    Ok(Fit {
        ship,
        coefficients,
        correlation,
        cost_start,
        cost_global,
        cost,
        observations,
        variance_factor: s2,
        eigenvalues: ev,
        initial: unpack(&theta, p, &init0, fit_init),
        evaluations,
        lm_iterations: iterations,
        warnings,
    })
}

/// Normal equations JᵀJ (row-major) and Jᵀr from a column-major Jacobian.
pub(crate) fn normal(jac: &[Vec<f64>], r: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let np = jac.len();
    let mut a = vec![0.0; np * np];
    let mut g = vec![0.0; np];
    for i in 0..np {
        for j in i..np {
            let s: f64 = jac[i].iter().zip(&jac[j]).map(|(x, y)| x * y).sum();
            a[i * np + j] = s;
            a[j * np + i] = s;
        }
        g[i] = jac[i].iter().zip(r).map(|(x, y)| x * y).sum();
    }
    (a, g)
}

/// Result of [`levenberg_marquardt`].
pub(crate) struct LmOutcome {
    pub theta: Vec<f64>,
    pub r: Vec<f64>,
    pub cost: f64,
    pub iterations: usize,
    pub evaluations: usize,
}

/// The global stage of both fits: Hooke–Jeeves from the starting model and from
/// `settings.global_starts` random points of the unit box (seeded by `settings.seed`), each
/// with an equal share of `settings.global_evals`, on the coefficients scaled to `[0, 1]` by
/// their bounds. Returns the best coefficients (the start `x0` unless a run beats
/// `cost_start`), their cost and the evaluations used; with a zero budget it evaluates nothing.
pub(crate) fn global_stage<F>(
    cost: F,
    x0: &[f64],
    lower: &[f64],
    upper: &[f64],
    cost_start: f64,
    settings: &Settings,
) -> Result<(Vec<f64>, f64, usize)>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let p = x0.len();
    if settings.global_evals == 0 {
        return Ok((x0.to_vec(), cost_start, 0));
    }
    let range: Vec<f64> = (0..p).map(|j| upper[j] - lower[j]).collect();
    let to_coef = |w: &[f64]| -> Vec<f64> { (0..p).map(|j| lower[j] + w[j] * range[j]).collect() };
    let w0: Vec<f64> = (0..p).map(|j| (x0[j] - lower[j]) / range[j]).collect();
    let mut starts = vec![w0];
    let mut rng = optim::rng::Rng::new(settings.seed);
    for _ in 0..settings.global_starts {
        starts.push((0..p).map(|_| rng.uniform()).collect());
    }
    let hj = optim::HookeJeeves {
        initial_step: 0.125,
        min_step: 1e-3,
        max_evals: (settings.global_evals / starts.len()).max(1),
        ..Default::default()
    };
    let unit = optim::Bounds::uniform(p, 0.0, 1.0)?;
    let f = |w: &[f64]| cost(&to_coef(w));
    let ms = optim::multi_start(&hj, &f, &starts, Some(&unit))?;
    let evaluations = ms.runs.iter().map(|r| r.evaluations).sum::<usize>();
    let best = ms.best();
    if best.f < cost_start {
        Ok((to_coef(&best.x), best.f, evaluations))
    } else {
        Ok((x0.to_vec(), cost_start, evaluations))
    }
}

/// Levenberg–Marquardt from `theta` (residuals `r` there): see the module documentation.
/// `steps` are the finite-difference steps (the stop test compares moves with 10⁴ × step).
pub(crate) fn levenberg_marquardt(
    mut theta: Vec<f64>,
    mut r: Vec<f64>,
    residual: &(dyn Fn(&[f64], &mut [f64]) -> bool + Sync),
    jacobian: &(dyn Fn(&[f64]) -> Vec<Vec<f64>> + Sync),
    project: &dyn Fn(&mut [f64]),
    steps: &[f64],
    max_iter: usize,
) -> LmOutcome {
    let np = theta.len();
    let total = r.len();
    let mut evaluations = 0;
    let mut cost: f64 = r.iter().map(|v| v * v).sum();
    let mut lambda = 1e-3;
    let mut iterations = 0;
    for _ in 0..max_iter {
        iterations += 1;
        let jac = jacobian(&theta);
        evaluations += 2 * np;
        let (a, g) = normal(&jac, &r);
        let dmax = (0..np).map(|i| a[i * np + i]).fold(0.0, f64::max);
        let mut accepted = false;
        let mut rel_step = 0.0f64;
        let mut gain = 0.0;
        for _ in 0..12 {
            let mut m = a.clone();
            for i in 0..np {
                m[i * np + i] += lambda * a[i * np + i].max(1e-12 * dmax);
            }
            let neg: Vec<f64> = g.iter().map(|v| -v).collect();
            let Some(d) = cholesky_solve(&m, &neg, np) else {
                lambda *= 4.0;
                continue;
            };
            let mut tn: Vec<f64> = theta.iter().zip(&d).map(|(t, d)| t + d).collect();
            project(&mut tn);
            let mut rn = vec![0.0; total];
            evaluations += 1;
            let cn = if residual(&tn, &mut rn) {
                rn.iter().map(|v| v * v).sum()
            } else {
                f64::INFINITY
            };
            if cn < cost {
                rel_step = (0..np)
                    .map(|j| (tn[j] - theta[j]).abs() / (steps[j] * 1e4))
                    .fold(0.0, f64::max);
                gain = cost - cn;
                theta = tn;
                r = rn;
                cost = cn;
                lambda = (lambda / 3.0).max(1e-12);
                accepted = true;
                break;
            }
            lambda *= 4.0;
        }
        if !accepted || (gain <= 1e-10 * cost.max(1.0) && rel_step < 1e-7) {
            break;
        }
    }
    LmOutcome {
        theta,
        r,
        cost,
        iterations,
        evaluations,
    }
}

/// Standard errors, correlations and identifiability of the first `free.len()` parameters.
pub(crate) struct Uncertainty {
    pub coefficients: Vec<Coefficient>,
    pub correlation: Vec<f64>,
    pub eigenvalues: Vec<f64>,
    pub warnings: Vec<String>,
}

/// Uncertainty from the information matrix `a` = JᵀJ (all parameters, the free coefficients
/// first) and the variance factor `s2` (see the module documentation).
pub(crate) fn uncertainty(
    a: &[f64],
    s2: f64,
    free: &[Free],
    x0: &[f64],
    theta: &[f64],
    singular_tol: f64,
) -> Uncertainty {
    let np = theta.len();
    let p = free.len();
    let lower: Vec<f64> = free.iter().map(|f| f.lower).collect();
    let upper: Vec<f64> = free.iter().map(|f| f.upper).collect();
    let d: Vec<f64> = (0..np).map(|i| a[i * np + i]).collect();
    let mut an = vec![0.0; np * np];
    for i in 0..np {
        for j in 0..np {
            let den = (d[i] * d[j]).sqrt();
            an[i * np + j] = if den > 0.0 {
                a[i * np + j] / den
            } else {
                (i == j) as u8 as f64
            };
        }
    }
    let (ev, vecs) = symmetric_eigen(&an, np);
    let emax = ev.last().copied().unwrap_or(1.0).max(f64::MIN_POSITIVE);
    // Covariance of the coefficients: s² D^-½ V Λ⁻¹ Vᵀ D^-½ (infinite along null directions).
    let cov = |i: usize, j: usize| -> f64 {
        let mut s = 0.0;
        for k in 0..np {
            let w = vecs[i * np + k] * vecs[j * np + k];
            if ev[k] <= 1e-14 * emax {
                if w.abs() > 1e-12 {
                    return if i == j { f64::INFINITY } else { f64::NAN };
                }
                continue;
            }
            s += w / ev[k];
        }
        s2 * s / (d[i] * d[j]).sqrt()
    };
    let mut warnings = Vec::new();
    let mut coefficients = Vec::new();
    let mut flagged = vec![Vec::<String>::new(); p];
    for k in 0..np {
        if ev[k] < singular_tol * emax {
            let names: Vec<String> = (0..p)
                .filter(|&i| vecs[i * np + k].abs() > 0.3)
                .map(|i| free[i].name.clone())
                .collect();
            if !names.is_empty() {
                warnings.push(format!(
                    "near-singular direction (relative eigenvalue {:.2e}) involving {}",
                    ev[k] / emax,
                    names.join(", ")
                ));
                for i in 0..p {
                    if vecs[i * np + k].abs() > 0.3 {
                        flagged[i].push(format!("near-singular direction ({:.1e})", ev[k] / emax));
                    }
                }
            }
        }
    }
    for i in 0..p {
        let se = cov(i, i).sqrt();
        let est = theta[i];
        if se.is_nan() || se > 0.5 * est.abs() {
            flagged[i].push(format!("standard error {se:.3e} exceeds half the estimate"));
        }
        if est <= lower[i] || est >= upper[i] {
            flagged[i].push(format!("ended on a bound ({est})"));
        }
        if !flagged[i].is_empty() {
            warnings.push(format!(
                "{} not identifiable from these trials: {}",
                free[i].name,
                flagged[i].join("; ")
            ));
        }
        coefficients.push(Coefficient {
            name: free[i].name.clone(),
            start: x0[i],
            estimate: est,
            std_error: se,
            identifiable: flagged[i].is_empty(),
            reason: (!flagged[i].is_empty()).then(|| flagged[i].join("; ")),
        });
    }
    let mut correlation = vec![0.0; p * p];
    for i in 0..p {
        for j in 0..p {
            correlation[i * p + j] = cov(i, j) / (cov(i, i) * cov(j, j)).sqrt();
        }
    }
    Uncertainty {
        coefficients,
        correlation,
        eigenvalues: ev,
        warnings,
    }
}
