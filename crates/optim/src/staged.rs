//! Prefix-state caching for *staged* objectives.
//!
//! Many simulation objectives have a time structure: variable `k` only acts from stage `k` on
//! (a rudder order held over the `k`-th interval, a set point switched at `t_k`...). The state
//! at the start of stage `k` then depends on `x[..k]` alone, and a trial point that differs from
//! an earlier one first at index `k` only has to be simulated from stage `k`.
//!
//! [`StagedCache`] keeps, for a bounded number of recently evaluated points, the
//! [`Staged::Checkpoint`] at every stage boundary, keyed by the bit patterns of the point. An
//! evaluation looks up the stored point with the longest common prefix, resumes from its
//! checkpoint and stores its own checkpoints for later trials. Because a checkpoint carries
//! everything the remaining stages read (state and partial cost), the resumed computation
//! performs exactly the floating-point operations of a full run: **costs are bit-identical to
//! [`Staged::cost_plain`]** whatever was cached, in which order, or on how many threads.
//!
//! Only the amount of work saved (the counters in [`CacheStats`]) depends on the evaluation
//! order and therefore, under parallel evaluation, on thread timing.
//!
//! Memory: `capacity` slots of `stages` checkpoints each, allocated once; after warm-up an
//! evaluation allocates nothing (slot buffers are reused in place).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// An objective evaluated stage by stage, with `x[k]` acting from stage `k` on.
pub trait Staged: Sync {
    /// Everything the remaining stages need: the simulation state and the partial cost.
    type Checkpoint: Clone + Send;

    /// Number of stages = number of variables.
    fn stages(&self) -> usize;

    /// The checkpoint before stage 0.
    fn initial(&self) -> Self::Checkpoint;

    /// Advances `cp` (the checkpoint at the start of stage `k`) through stage `k` under the
    /// point `x` (only `x[..=k]` may be read). Returns `false` if the computation broke down
    /// (non-finite state): the cost is then `+inf`.
    fn advance(&self, cp: &mut Self::Checkpoint, k: usize, x: &[f64]) -> bool;

    /// The cost from the checkpoint after the last stage.
    fn finish(&self, cp: &Self::Checkpoint) -> f64;

    /// A lower bound on the cost of every point whose stages up to `cp` were these, i.e. on
    /// [`Staged::finish`] of every checkpoint reached from `cp` (for a cost that adds
    /// non-negative terms stage by stage: the cost so far). [`StagedCache::cost_below`] stops
    /// an evaluation once it reaches the caller's bound. Default `-inf` (no bound: every
    /// evaluation runs to the end).
    fn lower_bound(&self, cp: &Self::Checkpoint) -> f64 {
        let _ = cp;
        f64::NEG_INFINITY
    }

    /// The cost of `x` without any cache (all stages from the start). `x.len()` must equal
    /// [`Staged::stages`].
    fn cost_plain(&self, x: &[f64]) -> f64 {
        let mut cp = self.initial();
        for k in 0..self.stages() {
            if !self.advance(&mut cp, k, x) {
                return f64::INFINITY;
            }
        }
        self.finish(&cp)
    }
}

/// Work counters of a [`StagedCache`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CacheStats {
    /// Calls of [`StagedCache::cost`].
    pub evaluations: u64,
    /// Stages simulated.
    pub stages_simulated: u64,
    /// Stages a plain evaluation would have simulated (`evaluations × stages`, less stages
    /// skipped after a breakdown).
    pub stages_requested: u64,
    /// Evaluations of [`StagedCache::cost_below`] that stopped at their bound.
    pub stopped_at_bound: u64,
}

impl CacheStats {
    /// Fraction of the requested stages that were simulated (1 without a cache hit).
    pub fn simulated_fraction(&self) -> f64 {
        if self.stages_requested == 0 {
            1.0
        } else {
            self.stages_simulated as f64 / self.stages_requested as f64
        }
    }
}

struct Slot<C> {
    key: Vec<u64>,
    /// `cps[k]` = checkpoint at the *end* of stage `k`; `cps.len() <= key.len()`.
    cps: Vec<C>,
    last_used: u64,
    busy: bool,
}

struct Slots<C> {
    slots: Vec<Slot<C>>,
    clock: u64,
}

/// A bounded, thread-safe prefix-checkpoint cache around a [`Staged`] objective.
///
/// ```
/// use optim::{Staged, StagedCache};
/// // Cost = sum over stages of (running sum)^2: stage k adds x[k] to the state.
/// struct Acc;
/// impl Staged for Acc {
///     type Checkpoint = (f64, f64);
///     fn stages(&self) -> usize { 4 }
///     fn initial(&self) -> (f64, f64) { (0.0, 0.0) }
///     fn advance(&self, cp: &mut (f64, f64), k: usize, x: &[f64]) -> bool {
///         cp.0 += x[k];
///         cp.1 += cp.0 * cp.0;
///         true
///     }
///     fn finish(&self, cp: &(f64, f64)) -> f64 { cp.1 }
/// }
/// let cache = StagedCache::new(&Acc, 8);
/// let a = cache.cost(&[1.0, 2.0, 3.0, 4.0]);
/// let b = cache.cost(&[1.0, 2.0, 3.0, 5.0]); // resumes at stage 3
/// assert_eq!(a, Acc.cost_plain(&[1.0, 2.0, 3.0, 4.0]));
/// assert_eq!(b, Acc.cost_plain(&[1.0, 2.0, 3.0, 5.0]));
/// assert_eq!(cache.stats().stages_simulated, 4 + 1);
/// ```
pub struct StagedCache<'p, P: Staged> {
    problem: &'p P,
    inner: Mutex<Slots<P::Checkpoint>>,
    evaluations: AtomicU64,
    simulated: AtomicU64,
    requested: AtomicU64,
    stopped: AtomicU64,
}

impl<'p, P: Staged> StagedCache<'p, P> {
    /// A cache of `capacity` points (0 disables caching: every call is a plain evaluation).
    /// Give it at least twice the number of threads that evaluate concurrently, plus the few
    /// points a search keeps coming back to (a pattern search's centre).
    pub fn new(problem: &'p P, capacity: usize) -> Self {
        let n = problem.stages();
        let slots = (0..capacity)
            .map(|_| Slot {
                key: Vec::with_capacity(n),
                cps: Vec::with_capacity(n),
                last_used: 0,
                busy: false,
            })
            .collect();
        StagedCache {
            problem,
            inner: Mutex::new(Slots { slots, clock: 0 }),
            evaluations: AtomicU64::new(0),
            simulated: AtomicU64::new(0),
            requested: AtomicU64::new(0),
            stopped: AtomicU64::new(0),
        }
    }

    /// The wrapped objective.
    pub fn problem(&self) -> &'p P {
        self.problem
    }

    /// Work counters so far.
    pub fn stats(&self) -> CacheStats {
        CacheStats {
            evaluations: self.evaluations.load(Ordering::Relaxed),
            stages_simulated: self.simulated.load(Ordering::Relaxed),
            stages_requested: self.requested.load(Ordering::Relaxed),
            stopped_at_bound: self.stopped.load(Ordering::Relaxed),
        }
    }

    /// Bit-identical to `self.problem().cost_plain(x)`. A point of the wrong length is
    /// evaluated plainly (the objective decides what that means) and not cached.
    pub fn cost(&self, x: &[f64]) -> f64 {
        self.cost_below(x, f64::INFINITY)
    }

    /// A **bounded evaluation**: [`StagedCache::cost`] of `x` if that is below `bound`;
    /// otherwise some value `>= bound`, because the evaluation stops after the first stage at
    /// whose end [`Staged::lower_bound`] reaches `bound` (and returns that lower bound). A
    /// bound that is not finite asks for the exact cost. The
    /// checkpoints up to there are cached as usual. A search that only compares trial points
    /// with a bound (a descent against its current cost) thus skips the rest of the
    /// simulation of the points it rejects, and takes exactly the decisions it takes with
    /// `cost`. Stages it skips count as requested, not as simulated.
    pub fn cost_below(&self, x: &[f64], bound: f64) -> f64 {
        let n = self.problem.stages();
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        if x.len() != n {
            self.requested.fetch_add(n as u64, Ordering::Relaxed);
            self.simulated.fetch_add(n as u64, Ordering::Relaxed);
            return self.problem.cost_plain(x);
        }
        // 1. Take the least recently used free slot as this evaluation's buffer and seed it
        //    with the checkpoints of the longest stored common prefix.
        let taken = {
            let mut g = self.inner.lock().unwrap_or_else(|e| e.into_inner());
            let Slots { slots, clock } = &mut *g;
            *clock += 1;
            let now = *clock;
            let mut best: Option<(usize, usize)> = None; // (slot, prefix length)
            let mut victim: Option<usize> = None;
            for (i, s) in slots.iter().enumerate() {
                if s.busy {
                    continue;
                }
                let m = s
                    .key
                    .iter()
                    .zip(x)
                    .take(s.cps.len())
                    .take_while(|(a, b)| **a == b.to_bits())
                    .count();
                if m > 0 && best.is_none_or(|(_, bm)| m > bm) {
                    best = Some((i, m));
                }
                if victim.is_none_or(|v| s.last_used < slots[v].last_used) {
                    victim = Some(i);
                }
            }
            victim.map(|v| {
                let m = best.map_or(0, |(_, m)| m);
                let mut cps = std::mem::take(&mut slots[v].cps);
                match best {
                    Some((b, _)) if b == v => cps.truncate(m),
                    Some((b, _)) => {
                        slots[b].last_used = now;
                        cps.clear();
                        cps.extend_from_slice(&slots[b].cps[..m]);
                    }
                    None => cps.clear(),
                }
                let slot = &mut slots[v];
                slot.busy = true;
                slot.last_used = now;
                slot.key.clear();
                (v, cps)
            })
        };
        let Some((v, mut cps)) = taken else {
            // Every slot is busy (capacity below the number of concurrent evaluations).
            self.requested.fetch_add(n as u64, Ordering::Relaxed);
            self.simulated.fetch_add(n as u64, Ordering::Relaxed);
            return self.problem.cost_plain(x);
        };
        // 2. Simulate the remaining stages, storing each checkpoint; with a finite bound,
        //    stop at the end of the first stage (or at the resumed checkpoint) whose lower
        //    bound reaches it.
        let start = cps.len();
        let mut cp = match cps.last() {
            Some(c) => c.clone(),
            None => self.problem.initial(),
        };
        let reached = |cp: &P::Checkpoint| {
            if bound.is_finite() {
                let lb = self.problem.lower_bound(cp);
                (lb >= bound).then_some(lb)
            } else {
                None
            }
        };
        let mut ok = true;
        let mut cut = None;
        for k in start..n {
            if k > 0 {
                cut = reached(&cp);
                if cut.is_some() {
                    break;
                }
            }
            if !self.problem.advance(&mut cp, k, x) {
                ok = false;
                break;
            }
            cps.push(cp.clone());
        }
        let done = cps.len() - start + usize::from(!ok);
        self.simulated.fetch_add(done as u64, Ordering::Relaxed);
        let req = if cut.is_some() {
            self.stopped.fetch_add(1, Ordering::Relaxed);
            n
        } else {
            start + done
        };
        self.requested.fetch_add(req as u64, Ordering::Relaxed);
        let cost = if let Some(lb) = cut {
            lb
        } else if ok {
            self.problem.finish(&cp)
        } else {
            f64::INFINITY
        };
        // 3. Give the slot back, keyed by this point.
        {
            let mut g = self.inner.lock().unwrap_or_else(|e| e.into_inner());
            let slot = &mut g.slots[v];
            slot.key.clear();
            slot.key.extend(x.iter().map(|a| a.to_bits()));
            slot.cps = cps;
            slot.busy = false;
        }
        cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chaotic staged map: any change of an early variable changes every later bit.
    struct Logistic;
    impl Staged for Logistic {
        type Checkpoint = (f64, f64);
        fn stages(&self) -> usize {
            12
        }
        fn initial(&self) -> (f64, f64) {
            (0.3, 0.0)
        }
        fn advance(&self, cp: &mut (f64, f64), k: usize, x: &[f64]) -> bool {
            for _ in 0..7 {
                cp.0 = (3.7 + 0.01 * x[k]) * cp.0 * (1.0 - cp.0);
                cp.1 += cp.0.sin() * (1.0 + k as f64);
            }
            if x[k] > 1e6 {
                return false;
            }
            cp.0.is_finite()
        }
        fn finish(&self, cp: &(f64, f64)) -> f64 {
            cp.1
        }
    }

    fn lcg(s: &mut u64) -> u64 {
        *s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *s >> 33
    }

    #[test]
    fn bit_identical_on_random_neighbours_and_saves_work() {
        let cache = StagedCache::new(&Logistic, 6);
        let mut s = 7u64;
        let mut x: Vec<f64> = (0..12).map(|_| (lcg(&mut s) % 15) as f64 - 7.0).collect();
        for t in 0..400 {
            let mut y = x.clone();
            let i = (lcg(&mut s) % 12) as usize;
            y[i] += (lcg(&mut s) % 5) as f64 - 2.0;
            if t % 50 == 0 {
                y[(lcg(&mut s) % 12) as usize] = 2e6; // breakdown
            }
            let c = cache.cost(&y);
            let p = Logistic.cost_plain(&y);
            assert_eq!(c.to_bits(), p.to_bits(), "trial {t}: {y:?}");
            if t % 3 == 0 && c.is_finite() {
                x = y;
            }
        }
        let st = cache.stats();
        assert_eq!(st.evaluations, 400);
        assert!(st.simulated_fraction() < 0.8, "{st:?}");
        // Wrong length and zero capacity fall back to the plain evaluation.
        let none = StagedCache::new(&Logistic, 0);
        assert_eq!(none.cost(&x).to_bits(), Logistic.cost_plain(&x).to_bits());
        assert_eq!(none.stats().simulated_fraction(), 1.0);
    }

    #[test]
    fn parallel_use_is_bit_identical() {
        use rayon::prelude::*;
        let cache = StagedCache::new(&Logistic, 16);
        let pts: Vec<Vec<f64>> = (0..300)
            .map(|j| {
                (0..12)
                    .map(|k| ((j * 7 + k * 3) % 11) as f64 - 5.0 + (k >= j % 12) as u8 as f64)
                    .collect()
            })
            .collect();
        let a: Vec<u64> = pts.par_iter().map(|p| cache.cost(p).to_bits()).collect();
        let b: Vec<u64> = pts
            .iter()
            .map(|p| Logistic.cost_plain(p).to_bits())
            .collect();
        assert_eq!(a, b);
    }

    /// A damped sum with a non-negative running cost: the cost so far bounds the cost.
    struct Damped;
    impl Staged for Damped {
        type Checkpoint = (f64, f64);
        fn stages(&self) -> usize {
            10
        }
        fn initial(&self) -> (f64, f64) {
            (1.0, 0.0)
        }
        fn advance(&self, cp: &mut (f64, f64), k: usize, x: &[f64]) -> bool {
            cp.0 = 0.8 * cp.0 + x[k] - 0.1 * (k as f64).sin();
            cp.1 += cp.0 * cp.0;
            true
        }
        fn finish(&self, cp: &(f64, f64)) -> f64 {
            cp.1
        }
        fn lower_bound(&self, cp: &(f64, f64)) -> f64 {
            cp.1
        }
    }

    #[test]
    fn a_bounded_evaluation_is_exact_below_its_bound_and_stops_above_it() {
        let cache = StagedCache::new(&Damped, 4);
        let mut s = 11u64;
        for t in 0..300 {
            let x: Vec<f64> = (0..10).map(|_| (lcg(&mut s) % 7) as f64 - 3.0).collect();
            let exact = Damped.cost_plain(&x);
            let bound = exact * [0.3, 0.9, 1.0, 1.1, 2.0][t % 5];
            let v = cache.cost_below(&x, bound);
            if exact < bound {
                assert_eq!(v.to_bits(), exact.to_bits(), "trial {t}");
            } else {
                assert!(v >= bound && v <= exact, "trial {t}: {v} {bound} {exact}");
            }
            // Whatever the cut left cached, the exact cost is bit for bit the plain one.
            assert_eq!(cache.cost(&x).to_bits(), exact.to_bits(), "trial {t}");
        }
        let st = cache.stats();
        assert!(st.stopped_at_bound > 50, "{st:?}");
        assert_eq!(st.stages_requested, 600 * 10);
        // Without a lower bound (the default) nothing stops, and a bound that is not finite
        // asks for the exact cost.
        let plain = StagedCache::new(&Logistic, 4);
        let x = [1.0; 12];
        for bound in [-1e300, f64::NEG_INFINITY, f64::NAN] {
            assert_eq!(
                plain.cost_below(&x, bound).to_bits(),
                Logistic.cost_plain(&x).to_bits()
            );
        }
        assert_eq!(plain.stats().stopped_at_bound, 0);
        let y = [0.5; 10];
        assert_eq!(
            cache.cost_below(&y, f64::NEG_INFINITY).to_bits(),
            Damped.cost_plain(&y).to_bits()
        );
    }
}
