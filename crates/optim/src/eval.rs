//! Budgeted, NaN-safe, optionally parallel and cached objective evaluation.

use rayon::prelude::*;
use std::collections::HashMap;

/// A **bounded evaluation** `(x, bound) -> v`: the cost of `x` if it is below `bound`,
/// otherwise any value `>= bound` (a lower bound of the cost: the evaluation may stop as soon
/// as it knows the point cannot get below `bound`, [`StagedCache::cost_below`]). A search
/// that only asks "is it below the bound?" takes the same decisions as with exact costs.
///
/// [`StagedCache::cost_below`]: crate::StagedCache::cost_below
pub(crate) type Below<'a> = dyn Fn(&[f64], f64) -> f64 + Sync + 'a;

/// The evaluation budget ran out: the caller must stop and report the best
/// point recorded by the [`Evaluator`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Exhausted;

/// Map every non-finite cost (NaN, +inf, -inf) to `+inf`, so that it is worse
/// than any finite cost and comparisons never see a NaN.
#[inline]
pub(crate) fn sanitize(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        f64::INFINITY
    }
}

pub(crate) struct Evaluator<'a, F> {
    f: &'a F,
    /// The bounded form of `f` ([`Evaluator::eval_batch_below`]); `None`: `f` always.
    below: Option<&'a Below<'a>>,
    parallel: bool,
    pub(crate) max_evals: usize,
    pub(crate) evals: usize,
    pub(crate) nonfinite: usize,
    pub(crate) cache_hits: usize,
    /// Evaluated points: `(value, exact)`; `exact = false`: a lower bound left by a bounded
    /// evaluation that stopped early (asked for again with a higher bound or exactly, the
    /// point is evaluated again, not counted: a plain evaluator would have had it cached).
    cache: Option<HashMap<Vec<u64>, (f64, bool)>>,
    best_x: Vec<f64>,
    best_f: f64,
    has_best: bool,
    /// `(evaluations, best cost)` after every improvement of the best point.
    pub(crate) trace: Vec<(usize, f64)>,
}

fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

impl<'a, F: Fn(&[f64]) -> f64 + Sync> Evaluator<'a, F> {
    pub(crate) fn new(f: &'a F, max_evals: usize, parallel: bool, cache: bool) -> Self {
        Evaluator {
            f,
            below: None,
            parallel,
            max_evals,
            evals: 0,
            nonfinite: 0,
            cache_hits: 0,
            cache: cache.then(HashMap::new),
            best_x: Vec::new(),
            best_f: f64::INFINITY,
            has_best: false,
            trace: Vec::new(),
        }
    }

    /// The same evaluator with a bounded form of `f` for [`Evaluator::eval_batch_below`].
    pub(crate) fn with_below(mut self, below: Option<&'a Below<'a>>) -> Self {
        self.below = below;
        self
    }

    /// Best point evaluated so far and its (sanitised) cost. Ties keep the
    /// earliest evaluated point.
    pub(crate) fn best(&self) -> (&[f64], f64) {
        (&self.best_x, self.best_f)
    }

    /// Evaluations left in the budget.
    pub(crate) fn remaining(&self) -> usize {
        self.max_evals.saturating_sub(self.evals)
    }

    /// Records a bounded evaluation: a value at or above `bound` (which the caller chose at or
    /// above the best cost) may be a lower bound only, and is never a new best point.
    fn record_below(&mut self, x: &[f64], raw: f64, bound: f64) -> f64 {
        if raw.is_finite() && raw >= bound {
            self.evals += 1;
            if let Some(c) = self.cache.as_mut() {
                c.insert(key(x), (raw, false));
            }
            return raw;
        }
        self.record(x, raw)
    }

    fn record(&mut self, x: &[f64], raw: f64) -> f64 {
        self.evals += 1;
        let v = sanitize(raw);
        if !raw.is_finite() {
            self.nonfinite += 1;
        }
        if !self.has_best || v < self.best_f {
            self.has_best = true;
            self.best_f = v;
            self.best_x.clear();
            self.best_x.extend_from_slice(x);
            self.trace.push((self.evals, v));
        }
        if let Some(c) = self.cache.as_mut() {
            c.insert(key(x), (v, true));
        }
        v
    }

    /// Evaluates one point.
    pub(crate) fn eval(&mut self, x: &[f64]) -> Result<f64, Exhausted> {
        if let Some(&(v, exact)) = self.cache.as_ref().and_then(|c| c.get(&key(x))) {
            self.cache_hits += 1;
            if exact {
                return Ok(v);
            }
            // Known only as a lower bound: evaluated again, not counted.
            let v = sanitize((self.f)(x));
            if let Some(c) = self.cache.as_mut() {
                c.insert(key(x), (v, true));
            }
            return Ok(v);
        }
        if self.evals >= self.max_evals {
            return Err(Exhausted);
        }
        let raw = (self.f)(x);
        Ok(self.record(x, raw))
    }

    /// Evaluates a batch of points (concurrently when `parallel`), returning
    /// the sanitised costs in input order.
    ///
    /// Book-keeping (counting, best point, cache) is done afterwards in input
    /// order, so the outcome does not depend on the number of threads. If the
    /// budget cannot cover the whole batch, the first points (in input order)
    /// that fit are evaluated and recorded and `Err(Exhausted)` is returned.
    pub(crate) fn eval_batch(&mut self, xs: &[Vec<f64>]) -> Result<Vec<f64>, Exhausted> {
        self.eval_batch_below(xs, f64::INFINITY)
    }

    /// [`Evaluator::eval_batch`] for a caller that only needs to know which points are below
    /// `bound` and by how much: a returned value at or above `bound` may be a lower bound
    /// only. With a bounded form of `f` ([`Evaluator::with_below`]) the evaluations may stop
    /// early; counting, the best point and the trace are exactly those of `eval_batch` (the
    /// bound is raised to the best cost so far, so a point that stopped early was not a new
    /// best point either).
    pub(crate) fn eval_batch_below(
        &mut self,
        xs: &[Vec<f64>],
        bound: f64,
    ) -> Result<Vec<f64>, Exhausted> {
        let bound = match self.below {
            Some(_) => bound.max(self.best_f),
            None => f64::INFINITY,
        };
        let mut out = vec![f64::INFINITY; xs.len()];
        let mut todo: Vec<usize> = Vec::with_capacity(xs.len());
        // (duplicate index, index of its first occurrence in `xs`)
        let mut dups: Vec<(usize, usize)> = Vec::new();
        // Cached only as a lower bound below `bound`: evaluated again, not counted.
        let mut redo: Vec<usize> = Vec::new();
        if let Some(cache) = self.cache.as_ref() {
            let mut pending: HashMap<Vec<u64>, usize> = HashMap::new();
            for (k, x) in xs.iter().enumerate() {
                let kx = key(x);
                if let Some(&(v, exact)) = cache.get(&kx) {
                    self.cache_hits += 1;
                    if exact || v >= bound {
                        out[k] = v;
                    } else {
                        redo.push(k);
                    }
                } else if let Some(&first) = pending.get(&kx) {
                    dups.push((k, first));
                    self.cache_hits += 1;
                } else {
                    pending.insert(kx, k);
                    todo.push(k);
                }
            }
        } else {
            todo.extend(0..xs.len());
        }
        let remaining = self.max_evals.saturating_sub(self.evals);
        let exhausted = todo.len() > remaining;
        todo.truncate(remaining);

        let f = self.f;
        let n_todo = todo.len();
        todo.extend_from_slice(&redo);
        let below = self.below;
        let call = |k: &usize| match below {
            Some(b) if bound < f64::INFINITY => b(&xs[*k], bound),
            _ => f(&xs[*k]),
        };
        let raw: Vec<f64> = if self.parallel && todo.len() > 1 {
            todo.par_iter().map(call).collect()
        } else {
            todo.iter().map(call).collect()
        };
        for (i, (&k, r)) in todo.iter().zip(raw).enumerate() {
            if i < n_todo {
                out[k] = self.record_below(&xs[k], r, bound);
            } else {
                let v = sanitize(r);
                out[k] = v;
                if let Some(c) = self.cache.as_mut() {
                    c.insert(key(&xs[k]), (v, v < bound));
                }
            }
        }
        if exhausted {
            return Err(Exhausted);
        }
        for (k, first) in dups {
            out[k] = out[first];
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_truncated_to_budget_in_index_order() {
        let f = |x: &[f64]| x[0];
        let mut ev = Evaluator::new(&f, 3, true, false);
        let pts: Vec<Vec<f64>> = [5.0, 4.0, 3.0, 2.0, 1.0].iter().map(|&v| vec![v]).collect();
        assert_eq!(ev.eval_batch(&pts), Err(Exhausted));
        assert_eq!(ev.evals, 3);
        // Only the first three points were evaluated: the best is 3.0.
        assert_eq!(ev.best(), (&[3.0][..], 3.0));
        assert_eq!(ev.eval(&[0.0]), Err(Exhausted));
    }

    #[test]
    fn cache_and_duplicates_and_nan() {
        let f = |x: &[f64]| if x[0] < 0.0 { f64::NAN } else { x[0] };
        let mut ev = Evaluator::new(&f, 100, false, true);
        let pts = vec![vec![1.0], vec![-1.0], vec![1.0], vec![2.0]];
        let v = ev.eval_batch(&pts);
        assert_eq!(v, Ok(vec![1.0, f64::INFINITY, 1.0, 2.0]));
        assert_eq!((ev.evals, ev.cache_hits, ev.nonfinite), (3, 1, 1));
        assert_eq!(ev.eval(&[2.0]), Ok(2.0));
        assert_eq!((ev.evals, ev.cache_hits), (3, 2));
        assert_eq!(sanitize(f64::NEG_INFINITY), f64::INFINITY);
    }

    #[test]
    fn bounded_batches_count_and_cache_like_exact_ones() {
        // The exact cost is x[0]; the bounded form stops at the bound (returns it).
        let f = |x: &[f64]| x[0];
        let below = |x: &[f64], b: f64| if x[0] >= b { b } else { x[0] };
        let mut ev = Evaluator::new(&f, 100, false, true).with_below(Some(&below));
        let mut plain = Evaluator::new(&f, 100, false, true);
        // No best point yet: the first batch is exact (a point could be the first best).
        let pts: Vec<Vec<f64>> = [5.0, 3.0, 4.0].iter().map(|&v| vec![v]).collect();
        assert_eq!(ev.eval_batch_below(&pts, 1.0), Ok(vec![5.0, 3.0, 4.0]));
        plain.eval_batch(&pts).unwrap();
        // Now bounded at max(bound, best) = max(2, 3) = 3: 6 and 7 stop there.
        let pts: Vec<Vec<f64>> = [6.0, 2.5, 7.0].iter().map(|&v| vec![v]).collect();
        assert_eq!(ev.eval_batch_below(&pts, 2.0), Ok(vec![3.0, 2.5, 3.0]));
        plain.eval_batch(&pts).unwrap();
        assert_eq!((ev.evals, ev.best()), (plain.evals, plain.best()));
        assert_eq!(ev.trace, plain.trace);
        // A point known only as a lower bound is evaluated again when asked exactly or with a
        // higher bound, and not counted again.
        assert_eq!(ev.eval(&[6.0]), Ok(6.0));
        assert_eq!(ev.eval_batch_below(&[vec![7.0]], 10.0), Ok(vec![7.0]));
        assert_eq!(ev.evals, 6);
        assert_eq!(ev.cache_hits, 2);
        // Without a bounded form the bound changes nothing.
        assert_eq!(plain.eval_batch_below(&[vec![9.0]], 1.0), Ok(vec![9.0]));
    }
}
