//! Hooke–Jeeves pattern search with a parallel exploratory move and an
//! integer lattice mode.

use crate::bounds::{self, Bounds};
use crate::eval::{Evaluator, Exhausted};
use crate::{Error, HistoryEntry, OptimResult, Termination};

/// How the exploratory move around a point is carried out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Exploration {
    /// Parallel-friendly exploration (the default).
    ///
    /// All `2n` trial points `c ± h·e_i` around the centre `c` (and `c`
    /// itself when its cost is not known yet, i.e. after a pattern move) are
    /// evaluated as one batch, concurrently when
    /// [`HookeJeeves::parallel`] is set. Then, in fixed index order:
    ///
    /// 1. for every coordinate `i`, the better of `c + h·e_i` and `c - h·e_i`
    ///    is kept if it is strictly better than `c` (tie: `+` wins);
    /// 2. if no coordinate improved, the exploration failed;
    /// 3. the best single trial point is taken (ties: lowest batch index);
    /// 4. if two or more coordinates improved, the *combined* point (`c` with
    ///    every improving coordinate replaced by its kept value) is evaluated
    ///    as well and replaces the best single point if strictly better.
    ///
    /// Costs are never summed or reduced in floating point across threads,
    /// so the result is bit-identical for any number of threads.
    #[default]
    Batch,
    /// The classic sequential exploration of Hooke & Jeeves (1961): for
    /// `i = 0..n`, try `x + h·e_i`, and only if that is not better try
    /// `x - h·e_i`; a success moves `x` before coordinate `i + 1` is tried.
    /// One evaluation at a time: no parallelism inside a run.
    Sequential,
}

/// Hooke–Jeeves pattern search (direct search, derivative free).
///
/// # Algorithm
/// With base point `b`, previous base `b_prev` and step `h`, one iteration
/// is:
///
/// 1. *Pattern move* (only right after a successful iteration):
///    `p = clamp(b + (b - b_prev))`; explore around `p`. If the exploration
///    result `x` satisfies `f(x) < f(b)`, then `b_prev = b`, `b = x` and the
///    iteration ends (the next one makes a longer pattern move).
/// 2. Otherwise explore around `b` itself. On success (`f(x) < f(b)`):
///    `b_prev = b`, `b = x`.
/// 3. If that also failed, the step shrinks: `h = shrink·h`. When the new
///    step would be below `min_step`, the search stops
///    ([`Termination::StepTolerance`]).
///
/// Only strict improvements are accepted, so cycling is impossible and the
/// base point is always the best point evaluated so far. The exploration
/// is [`Exploration::Batch`] (default) or the classic
/// [`Exploration::Sequential`]. All trial points are projected onto the box
/// bounds coordinate-wise; a trial point that the projection maps back onto
/// its centre is not evaluated.
///
/// # Lattice mode
/// With `lattice: Some(s)` every variable lives on the grid `k·s`
/// (`k` integer). Points are stored as `i64` indices and converted to
/// `k as f64 * s` only for evaluation, so every evaluated point lies exactly
/// on the lattice (no float drift). The start point is rounded to the
/// nearest lattice point inside the bounds; the bounds become index ranges
/// `ceil(lower/s)..=floor(upper/s)` (with a relative tolerance of `1e-9` on
/// the ratio, so `-35/5` is exactly index `-7`). `initial_step` must be a
/// positive integer multiple of `s`; a shrink is
/// `k ← max(1, floor(shrink·k))` lattice spacings, and the search stops when
/// an exploration fails at one spacing (`min_step` is ignored). Revisited
/// lattice points are served from a cache when [`HookeJeeves::cache`] is
/// set, and do not count as evaluations.
///
/// # Determinism
/// For a deterministic objective, the result (point, cost, counts, history)
/// is bit-identical whatever the rayon thread count and whether `parallel`
/// is set.
///
/// # Example
/// ```
/// use optim::{Bounds, HookeJeeves, Termination};
///
/// // 3 rudder-like orders on a 5-degree lattice within ±35 degrees.
/// let target = [12.0, -31.0, 40.0];
/// let cost = |x: &[f64]| x.iter().zip(&target).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
/// let hj = HookeJeeves { initial_step: 20.0, lattice: Some(5.0), ..HookeJeeves::default() };
/// let bounds = Bounds::uniform(3, -35.0, 35.0)?;
/// let r = hj.minimize(cost, &[0.0, 0.0, 0.0], Some(&bounds))?;
/// assert_eq!(r.x, vec![10.0, -30.0, 35.0]);
/// assert_eq!(r.termination, Termination::StepTolerance);
///
/// // Continuous mode.
/// let r = HookeJeeves::default().minimize(optim::test_functions::rosenbrock, &[-1.2, 1.0], None)?;
/// assert!((r.x[0] - 1.0).abs() < 1e-4 && (r.x[1] - 1.0).abs() < 1e-4);
/// # Ok::<(), optim::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct HookeJeeves {
    /// Initial exploration step, in variable units (> 0). Default `1.0`.
    /// In lattice mode it must be an integer multiple of the spacing.
    pub initial_step: f64,
    /// Continuous mode: stop once the step would fall below this (> 0).
    /// Ignored in lattice mode. Default `1e-8`.
    pub min_step: f64,
    /// Step reduction factor after a failed exploration, in `(0, 1)`.
    /// Default `0.5`.
    pub shrink: f64,
    /// Evaluation budget (>= 1), never exceeded. Default `100_000`.
    pub max_evals: usize,
    /// Iteration cap (>= 1). Default `100_000`.
    pub max_iters: usize,
    /// Lattice spacing: `Some(s)` restricts every variable to multiples of
    /// `s` (> 0, finite). Default `None` (continuous).
    pub lattice: Option<f64>,
    /// Exploratory-move variant. Default [`Exploration::Batch`].
    pub exploration: Exploration,
    /// Evaluate the points of a batch concurrently with rayon (in the
    /// current rayon thread pool). Does not change the result. Default
    /// `true`.
    pub parallel: bool,
    /// Lattice mode: remember every evaluated lattice point and never call
    /// the objective twice for the same point. Ignored in continuous mode.
    /// Default `true`.
    pub cache: bool,
}

impl Default for HookeJeeves {
    fn default() -> Self {
        HookeJeeves {
            initial_step: 1.0,
            min_step: 1e-8,
            shrink: 0.5,
            max_evals: 100_000,
            max_iters: 100_000,
            lattice: None,
            exploration: Exploration::Batch,
            parallel: true,
            cache: true,
        }
    }
}

/// Relative tolerance used to decide that a ratio is an integer.
const LATTICE_RATIO_TOL: f64 = 1e-9;
/// Largest lattice index magnitude (keeps `k as f64` exact and `2k` in range).
const MAX_INDEX: i64 = 1 << 52;

fn integer_ratio(q: f64) -> Option<f64> {
    let r = q.round();
    ((q - r).abs() <= LATTICE_RATIO_TOL * r.abs().max(1.0)).then_some(r)
}

fn to_index(v: f64) -> i64 {
    // `v` is integral; saturate into the supported index range.
    v.clamp(-(MAX_INDEX as f64), MAX_INDEX as f64) as i64
}

impl HookeJeeves {
    /// Checks the settings (independently of any problem).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a non-positive or non-finite
    /// `initial_step`/`min_step`, `shrink` outside `(0, 1)`, a zero budget or
    /// iteration cap, a non-positive lattice spacing, or (lattice mode) an
    /// `initial_step` that is not a multiple of the spacing.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.initial_step.is_finite() && self.initial_step > 0.0) {
            return Err(Error::invalid(
                "initial_step",
                self.initial_step,
                "must be finite and > 0",
            ));
        }
        if self.lattice.is_none() && !(self.min_step.is_finite() && self.min_step > 0.0) {
            return Err(Error::invalid(
                "min_step",
                self.min_step,
                "must be finite and > 0",
            ));
        }
        if !(self.shrink > 0.0 && self.shrink < 1.0) {
            return Err(Error::invalid(
                "shrink",
                self.shrink,
                "must lie strictly between 0 and 1",
            ));
        }
        if self.max_evals == 0 {
            return Err(Error::invalid("max_evals", 0, "the budget must be >= 1"));
        }
        if self.max_iters == 0 {
            return Err(Error::invalid("max_iters", 0, "must be >= 1"));
        }
        if let Some(s) = self.lattice {
            if !(s.is_finite() && s > 0.0) {
                return Err(Error::invalid(
                    "lattice",
                    s,
                    "the lattice spacing must be finite and > 0",
                ));
            }
            if !integer_ratio(self.initial_step / s).is_some_and(|k| k >= 1.0) {
                return Err(Error::invalid(
                    "initial_step",
                    self.initial_step,
                    format!("must be a positive integer multiple of the lattice spacing {s}"),
                ));
            }
        }
        Ok(())
    }

    /// Minimises `f` from `x0`, optionally inside `bounds`.
    ///
    /// `f` may return NaN or ±inf: such a cost is treated as `+inf` (worse
    /// than any finite cost) and counted in
    /// [`OptimResult::nonfinite_evaluations`].
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for invalid settings (see
    /// [`HookeJeeves::validate`]), invalid bounds, an empty or non-finite
    /// `x0`, a dimension mismatch, `x0` outside the bounds, or (lattice mode)
    /// a variable whose bounds contain no lattice point.
    pub fn minimize<F>(
        &self,
        f: F,
        x0: &[f64],
        bounds: Option<&Bounds>,
    ) -> Result<OptimResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        self.validate()?;
        let (lo, hi) = bounds::resolve(bounds, x0)?;
        match self.lattice {
            None => {
                let space = Continuous {
                    lo,
                    hi,
                    shrink: self.shrink,
                    min_step: self.min_step,
                };
                Ok(self.run(&space, &f, x0.to_vec(), self.initial_step, false))
            }
            Some(s) => {
                let mut lo_idx = Vec::with_capacity(lo.len());
                let mut hi_idx = Vec::with_capacity(hi.len());
                for (i, (&l, &h)) in lo.iter().zip(&hi).enumerate() {
                    let li = if l == f64::NEG_INFINITY {
                        -MAX_INDEX
                    } else {
                        let q = l / s;
                        to_index(integer_ratio(q).unwrap_or_else(|| q.ceil()))
                    };
                    let hi_i = if h == f64::INFINITY {
                        MAX_INDEX
                    } else {
                        let q = h / s;
                        to_index(integer_ratio(q).unwrap_or_else(|| q.floor()))
                    };
                    if li > hi_i {
                        return Err(Error::invalid(
                            format!("bounds[{i}]"),
                            format!("[{l}, {h}]"),
                            format!(
                                "the interval contains no point of the lattice with spacing {s}"
                            ),
                        ));
                    }
                    lo_idx.push(li);
                    hi_idx.push(hi_i);
                }
                let start: Vec<i64> = x0
                    .iter()
                    .enumerate()
                    .map(|(i, &v)| to_index((v / s).round()).clamp(lo_idx[i], hi_idx[i]))
                    .collect();
                // Validated above: the ratio is an integer >= 1.
                let k = to_index((self.initial_step / s).round()).max(1);
                let space = Lattice {
                    lo: lo_idx,
                    hi: hi_idx,
                    spacing: s,
                    shrink: self.shrink,
                };
                Ok(self.run(&space, &f, start, k, self.cache))
            }
        }
    }

    fn run<S: Space, F>(
        &self,
        space: &S,
        f: &F,
        x0: Vec<S::C>,
        h0: S::C,
        cache: bool,
    ) -> OptimResult
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        let mut ev = Evaluator::new(f, self.max_evals, self.parallel, cache);
        let mut history = Vec::new();
        let mut iterations = 0;
        let mut last = None;
        let outcome = self.iterate(
            space,
            &mut ev,
            x0,
            h0,
            &mut iterations,
            &mut history,
            &mut last,
        );
        let termination = match outcome {
            Ok(t) => t,
            Err(Exhausted) => {
                let (_, best_f) = ev.best();
                let step = history
                    .last()
                    .map_or(space.step_real(h0), |e: &HistoryEntry| e.step);
                history.push(HistoryEntry {
                    iteration: iterations,
                    evaluations: ev.evals,
                    best_f,
                    step,
                });
                Termination::MaxEvaluations
            }
        };
        let (x, fbest) = ev.best();
        OptimResult {
            x: x.to_vec(),
            f: fbest,
            evaluations: ev.evals,
            nonfinite_evaluations: ev.nonfinite,
            cache_hits: ev.cache_hits,
            iterations,
            termination,
            history,
        }
    }

    /// Lattice Hooke–Jeeves from `start` (indices of `grid`) inside a caller's evaluator
    /// (shared budget, cache and trace): returns this run's final base point and cost (`None`
    /// if not even the start could be evaluated) and why it stopped.
    pub(crate) fn lattice_in<F>(
        &self,
        ev: &mut Evaluator<'_, F>,
        grid: &crate::Grid,
        start: Vec<i64>,
    ) -> (Option<(Vec<i64>, f64)>, Termination)
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        let space = Lattice {
            lo: grid.lo.clone(),
            hi: grid.hi.clone(),
            spacing: grid.spacing,
            shrink: self.shrink,
        };
        let k = to_index((self.initial_step / grid.spacing).round()).max(1);
        let mut history = Vec::new();
        let mut iterations = 0;
        let mut last = None;
        let t = self
            .iterate(
                &space,
                ev,
                start,
                k,
                &mut iterations,
                &mut history,
                &mut last,
            )
            .unwrap_or(Termination::MaxEvaluations);
        (last, t)
    }

    #[allow(clippy::too_many_arguments)]
    fn iterate<S: Space, F>(
        &self,
        space: &S,
        ev: &mut Evaluator<'_, F>,
        x0: Vec<S::C>,
        h0: S::C,
        iterations: &mut usize,
        history: &mut Vec<HistoryEntry>,
        last: &mut Option<(Vec<S::C>, f64)>,
    ) -> Result<Termination, Exhausted>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        let mut h = h0;
        let mut base = x0;
        let mut fbase = ev.eval(&space.to_real(&base))?;
        *last = Some((base.clone(), fbase));
        let mut prev: Option<Vec<S::C>> = None;
        history.push(HistoryEntry {
            iteration: 0,
            evaluations: ev.evals,
            best_f: fbase,
            step: space.step_real(h),
        });
        loop {
            if *iterations >= self.max_iters {
                return Ok(Termination::MaxIterations);
            }
            *iterations += 1;
            let mut moved = false;
            if let Some(pv) = prev.take() {
                let p: Vec<S::C> = (0..base.len())
                    .map(|i| space.pattern(i, base[i], pv[i]))
                    .collect();
                if p != base {
                    let (x, fx) = self.explore(space, ev, p, None, h)?;
                    if fx < fbase {
                        prev = Some(std::mem::replace(&mut base, x));
                        fbase = fx;
                        moved = true;
                        *last = Some((base.clone(), fbase));
                    }
                }
            }
            if !moved {
                let (x, fx) = self.explore(space, ev, base.clone(), Some(fbase), h)?;
                if fx < fbase {
                    prev = Some(std::mem::replace(&mut base, x));
                    fbase = fx;
                    moved = true;
                    *last = Some((base.clone(), fbase));
                }
            }
            let mut converged = false;
            if !moved {
                match space.shrink(h) {
                    Some(h2) => h = h2,
                    None => converged = true,
                }
            }
            history.push(HistoryEntry {
                iteration: *iterations,
                evaluations: ev.evals,
                best_f: fbase,
                step: space.step_real(h),
            });
            if converged {
                return Ok(Termination::StepTolerance);
            }
        }
    }

    /// Exploratory move around `center`; returns the resulting point and its
    /// cost (the centre itself if nothing improved).
    fn explore<S: Space, F>(
        &self,
        space: &S,
        ev: &mut Evaluator<'_, F>,
        center: Vec<S::C>,
        fcenter: Option<f64>,
        h: S::C,
    ) -> Result<(Vec<S::C>, f64), Exhausted>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        match self.exploration {
            Exploration::Batch => explore_batch(space, ev, center, fcenter, h),
            Exploration::Sequential => explore_sequential(space, ev, center, fcenter, h),
        }
    }
}

fn explore_sequential<S: Space, F>(
    space: &S,
    ev: &mut Evaluator<'_, F>,
    center: Vec<S::C>,
    fcenter: Option<f64>,
    h: S::C,
) -> Result<(Vec<S::C>, f64), Exhausted>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let mut cur = center;
    let mut fcur = match fcenter {
        Some(v) => v,
        None => ev.eval(&space.to_real(&cur))?,
    };
    for i in 0..cur.len() {
        for up in [true, false] {
            let v = space.moved(i, cur[i], h, up);
            if v == cur[i] {
                continue;
            }
            let old = std::mem::replace(&mut cur[i], v);
            let ft = ev.eval(&space.to_real(&cur))?;
            if ft < fcur {
                fcur = ft;
                break;
            }
            cur[i] = old;
        }
    }
    Ok((cur, fcur))
}

fn explore_batch<S: Space, F>(
    space: &S,
    ev: &mut Evaluator<'_, F>,
    center: Vec<S::C>,
    fcenter: Option<f64>,
    h: S::C,
) -> Result<(Vec<S::C>, f64), Exhausted>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let n = center.len();
    // Batch: [centre (if its cost is unknown)], then for each coordinate
    // its `+h` and `-h` trial points (when they differ from the centre).
    let mut trials: Vec<(usize, S::C)> = Vec::with_capacity(2 * n);
    for (i, &c) in center.iter().enumerate() {
        for up in [true, false] {
            let v = space.moved(i, c, h, up);
            if v != c {
                trials.push((i, v));
            }
        }
    }
    let offset = usize::from(fcenter.is_none());
    let mut pts: Vec<Vec<f64>> = Vec::with_capacity(offset + trials.len());
    let center_real = space.to_real(&center);
    if fcenter.is_none() {
        pts.push(center_real.clone());
    }
    for &(i, v) in &trials {
        let mut p = center_real.clone();
        p[i] = space.real(v);
        pts.push(p);
    }
    let vals = ev.eval_batch(&pts)?;
    // Lazily: without trial moves (a one-point lattice) and with the centre known, `vals` is
    // empty.
    let fc = fcenter.unwrap_or_else(|| vals[0]);

    let mut chosen: Vec<Option<(S::C, f64)>> = vec![None; n];
    let mut best: Option<(usize, f64)> = None;
    for (k, &(i, v)) in trials.iter().enumerate() {
        let fv = vals[offset + k];
        if fv < fc && chosen[i].is_none_or(|(_, fo)| fv < fo) {
            chosen[i] = Some((v, fv));
        }
        if fv < best.map_or(fc, |(_, fb)| fb) {
            best = Some((k, fv));
        }
    }
    let Some((kbest, fbest)) = best else {
        return Ok((center, fc));
    };
    let mut result = center.clone();
    result[trials[kbest].0] = trials[kbest].1;
    let mut fresult = fbest;
    if chosen.iter().filter(|c| c.is_some()).count() >= 2 {
        let mut comb = center;
        for (c, ch) in comb.iter_mut().zip(&chosen) {
            if let Some((v, _)) = ch {
                *c = *v;
            }
        }
        let fcomb = ev.eval(&space.to_real(&comb))?;
        if fcomb < fresult {
            result = comb;
            fresult = fcomb;
        }
    }
    Ok((result, fresult))
}

/// Coordinate arithmetic of the search space (continuous or lattice).
trait Space: Sync {
    /// One coordinate (`f64`, or an `i64` lattice index); also the step type.
    type C: Copy + PartialEq + Send + Sync;
    /// `c ± h`, projected onto the bounds of variable `i`.
    fn moved(&self, i: usize, c: Self::C, h: Self::C, up: bool) -> Self::C;
    /// `base + (base - prev)`, projected onto the bounds of variable `i`.
    fn pattern(&self, i: usize, base: Self::C, prev: Self::C) -> Self::C;
    /// Coordinate value passed to the objective.
    fn real(&self, c: Self::C) -> f64;
    /// Step in variable units.
    fn step_real(&self, h: Self::C) -> f64;
    /// Next smaller step, or `None` when the search has converged.
    fn shrink(&self, h: Self::C) -> Option<Self::C>;
    fn to_real(&self, p: &[Self::C]) -> Vec<f64> {
        p.iter().map(|&c| self.real(c)).collect()
    }
}

struct Continuous {
    lo: Vec<f64>,
    hi: Vec<f64>,
    shrink: f64,
    min_step: f64,
}

impl Space for Continuous {
    type C = f64;
    fn moved(&self, i: usize, c: f64, h: f64, up: bool) -> f64 {
        let v = if up { c + h } else { c - h };
        v.max(self.lo[i]).min(self.hi[i])
    }
    fn pattern(&self, i: usize, base: f64, prev: f64) -> f64 {
        (base + (base - prev)).max(self.lo[i]).min(self.hi[i])
    }
    fn real(&self, c: f64) -> f64 {
        c
    }
    fn step_real(&self, h: f64) -> f64 {
        h
    }
    fn shrink(&self, h: f64) -> Option<f64> {
        let h2 = h * self.shrink;
        (h2 >= self.min_step).then_some(h2)
    }
}

struct Lattice {
    lo: Vec<i64>,
    hi: Vec<i64>,
    spacing: f64,
    shrink: f64,
}

impl Space for Lattice {
    type C = i64;
    fn moved(&self, i: usize, c: i64, h: i64, up: bool) -> i64 {
        let v = if up {
            c.saturating_add(h)
        } else {
            c.saturating_sub(h)
        };
        v.clamp(self.lo[i], self.hi[i])
    }
    fn pattern(&self, i: usize, base: i64, prev: i64) -> i64 {
        base.saturating_add(base.saturating_sub(prev))
            .clamp(self.lo[i], self.hi[i])
    }
    fn real(&self, c: i64) -> f64 {
        c as f64 * self.spacing
    }
    fn step_real(&self, h: i64) -> f64 {
        h as f64 * self.spacing
    }
    fn shrink(&self, h: i64) -> Option<i64> {
        (h > 1).then(|| ((h as f64 * self.shrink).floor() as i64).clamp(1, h - 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_step_shrinks_to_one_spacing_then_stops() {
        let l = Lattice {
            lo: vec![-7],
            hi: vec![7],
            spacing: 5.0,
            shrink: 0.5,
        };
        let mut h = 7;
        let mut seq = vec![h];
        while let Some(h2) = l.shrink(h) {
            h = h2;
            seq.push(h);
        }
        assert_eq!(seq, vec![7, 3, 1]);
        // A shrink factor close to 1 still strictly decreases the step.
        let l = Lattice { shrink: 0.99, ..l };
        assert_eq!(l.shrink(3), Some(2));
        assert_eq!(l.moved(0, 6, 3, true), 7);
        assert_eq!(l.pattern(0, -6, 0), -7);
        assert_eq!(l.real(-7), -35.0);
    }

    #[test]
    fn integer_ratio_tolerance() {
        assert_eq!(integer_ratio(-0.3 / 0.1), Some(-3.0));
        assert_eq!(integer_ratio(35.0 / 5.0), Some(7.0));
        assert_eq!(integer_ratio(7.0 / 5.0), None);
    }
}
