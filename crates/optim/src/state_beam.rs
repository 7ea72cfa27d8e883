//! State-bucketed beam search (approximate dynamic programming) over the prefixes of a
//! [`Sequential`] lattice problem.
//!
//! For a staged objective the checkpoint at the end of stage `k` (state and partial cost)
//! depends on `x[..=k]` alone, and the cost of the remaining stages depends on the state alone.
//! Two prefixes that reach the **same state** therefore have the same best completion, and the
//! one with the higher partial cost can never be part of a better point: it is *dominated*.
//! Keeping the cheapest prefix per state is Bellman's dynamic programming; it is exact when the
//! states are few and discrete (the double integrator of the tests), and approximate when the
//! state is continuous.
//!
//! [`StateBeam`] makes it approximate in two controlled ways:
//!
//! * **state cells**: the problem maps a checkpoint to a few features in units of a cell
//!   ([`Sequential::state_features`]); prefixes whose features floor to the same integers
//!   (times [`StateBeam::cell_scale`]) share a cell, and only the cheapest (ties by generation
//!   order) is kept;
//! * **a cap on cells**: at most `cells` cells survive each stage, ranked by a
//!   [`Ranking`]: the partial cost alone (a truncated DP), or the cost of the prefix completed
//!   by the incumbent's suffix or a base policy (which also offers every completed point as an
//!   answer).
//!
//! Each stage extends every kept prefix by every lattice value of `x[k]`; an extension costs
//! one stage, because the checkpoint of its parent is kept. The answer is the best complete
//! point: a prefix of the last stage or a completion. Work is counted in stages and reported in
//! evaluation equivalents (stages simulated / number of stages, rounded up), as for
//! [`BeamSearch`](crate::BeamSearch), and the cap is chosen so that an upper bound of the
//! work fits the budget ([`StateBeam::cost_estimate`]).
//!
//! Extensions and completions are computed concurrently into buffers indexed by candidate;
//! bucketing, ranking and the incumbent are decided sequentially afterwards with ties broken
//! by index, so the result is bit-identical for any number of threads. All buffers are sized
//! in the first stages and reused: later stages allocate nothing.

use rayon::prelude::*;

use crate::beam::{check_stages, Sequential};
use crate::eval::sanitize;
use crate::grid::Grid;
use crate::rng::Rng;
use crate::Error;

/// How the state beam ranks the cells of a stage when more than the cap are reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ranking {
    /// The partial cost of the cell's prefix (no completion: a truncated DP).
    Partial,
    /// The partial cost plus the problem's cheap estimate of the cost to go
    /// ([`Sequential::cost_to_go`]), also deciding which prefix a cell keeps.
    Estimate,
    /// The cost of the prefix completed by the suffix of the best complete point so far.
    Incumbent,
    /// The cost of the prefix completed by base policy `p` of the problem.
    Policy(usize),
}

/// State-bucketed beam search (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct StateBeam {
    /// Prefixes kept per stage (the cap; one per cell with `per_cell = 1`); `0` (default): the
    /// most that fit the budget, at most `max_cells`. A number above what fits is reduced to
    /// it.
    pub cells: usize,
    /// Cap of the automatic cell count. Default `4096`.
    pub max_cells: usize,
    /// Multiplies every cell of the problem (> 0; larger: coarser cells, more merging).
    /// Default `1.0`.
    pub cell_scale: f64,
    /// Shift of the cell grid, in cells (finite): a feature `v` (in the problem's cell units)
    /// lies in cell `floor(v / cell_scale + cell_offset + jitter_j)`. Default `0.0`. Runs with
    /// different offsets merge different prefixes, so they form an ensemble of DPs.
    pub cell_offset: f64,
    /// Seed of a per-feature shift of the cell grid: `0` (default) none; otherwise feature `j`
    /// is also shifted by a uniform number in `[0, 1)` drawn from this seed and `j` alone.
    pub cell_jitter: u64,
    /// Prefixes kept per cell (>= 1; the cheapest by partial cost). `1` (default) is the
    /// dominance rule; more keep some of the spread of states inside a coarse cell.
    pub per_cell: usize,
    /// Ranking of the cells under the cap. Default [`Ranking::Partial`].
    pub ranking: Ranking,
    /// With [`Ranking::Partial`], the share of the cap (in `[0, 1]`) filled by the
    /// **estimate** (partial cost plus [`Sequential::cost_to_go`], or
    /// [`Sequential::cost_to_go_over`] with a [`horizon`](Self::horizon)) after the cheapest
    /// `1 − share` by partial cost: a hedge between the truncated DP and the look-ahead, which
    /// keeps the prefixes that are cheap so far and those that promise a cheap future. Cells
    /// still keep their cheapest prefix by partial cost. Default `0.0` (off).
    pub estimate_share: f64,
    /// Horizon of [`Ranking::Estimate`]'s cost-to-go in stages (> 0, finite):
    /// [`Sequential::cost_to_go_over`] with it; `None` (default): [`Sequential::cost_to_go`].
    pub horizon: Option<f64>,
    /// With a completing ranking, the cells (cheapest by partial cost) completed per stage, as
    /// a multiple of the cap (>= 1). Default `2.0`.
    pub screen: f64,
    /// Values tried per stage: all of the lattice (`None`, default) or those within `r`
    /// spacings of the incumbent's value at that stage (`Some(r)`: a dynamic programme over a
    /// neighbourhood of the incumbent, which may change many variables at once).
    pub radius: Option<i64>,
    /// Budget in evaluation equivalents. Default `10_000`.
    pub max_evals: usize,
    /// Compute extensions and completions concurrently. Default `true`.
    pub parallel: bool,
}

impl Default for StateBeam {
    fn default() -> Self {
        StateBeam {
            cells: 0,
            max_cells: 4096,
            cell_scale: 1.0,
            cell_offset: 0.0,
            cell_jitter: 0,
            per_cell: 1,
            ranking: Ranking::Partial,
            estimate_share: 0.0,
            horizon: None,
            screen: 2.0,
            radius: None,
            max_evals: 10_000,
            parallel: true,
        }
    }
}

/// Outcome of [`StateBeam::minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct StateBeamResult {
    /// Best complete point (real units, on the lattice).
    pub x: Vec<f64>,
    /// Its cost (`+inf` if none was finite).
    pub f: f64,
    /// Evaluation equivalents used (`ceil(stages simulated / stages)`).
    pub evaluations: usize,
    /// Stages simulated.
    pub stages_simulated: u64,
    /// Prefixes kept per stage (the cap used; 0 if the budget did not allow a single one).
    pub cells: usize,
    /// Extensions dropped because a cheaper prefix reached the same cell.
    pub merged: u64,
    /// Cells dropped by the cap.
    pub capped: u64,
    /// `(evaluation equivalents so far, best cost so far)` after every improvement.
    pub trace: Vec<(usize, f64)>,
}

/// A candidate of the extension loop with its prefix row, feature and key buffers.
type Ext<'a, C> = (
    usize,
    (
        (&'a mut Cand<C>, &'a mut [f64]),
        (&'a mut [f64], &'a mut [i64]),
    ),
);

/// One extension of a stage.
struct Cand<C> {
    cp: C,
    ok: bool,
    /// The partial cost (plus the cost-to-go estimate under [`Ranking::Estimate`]; the final
    /// cost at the last stage).
    partial: f64,
    score: f64,
    screened: bool,
}

impl StateBeam {
    /// This state beam ranked with a look-ahead of `h` stages: for `h > 0`
    /// [`Ranking::Estimate`] over [`horizon`](Self::horizon) `h`, for `h = 0`
    /// [`Ranking::Partial`] (a member of the portfolio's DP ensemble,
    /// [`Portfolio::state_beam_horizons`](crate::Portfolio::state_beam_horizons)).
    pub fn with_look_ahead(self, h: f64) -> StateBeam {
        let (ranking, horizon) = if h > 0.0 {
            (Ranking::Estimate, Some(h))
        } else {
            (Ranking::Partial, None)
        };
        StateBeam {
            ranking,
            horizon,
            ..self
        }
    }

    fn completes(&self) -> bool {
        matches!(self.ranking, Ranking::Incumbent | Ranking::Policy(_))
    }

    /// The shift of each of `nf` features' cell grid ([`cell_offset`](Self::cell_offset) plus
    /// the seeded jitter), in cells.
    pub fn offsets(&self, nf: usize) -> Vec<f64> {
        (0..nf)
            .map(|j| {
                if self.cell_jitter == 0 {
                    self.cell_offset
                } else {
                    let mut r = Rng::for_task(self.cell_jitter, j as u64);
                    self.cell_offset + r.uniform()
                }
            })
            .collect()
    }

    fn screen_count(&self, cells: usize) -> usize {
        ((cells as f64 * self.screen.max(1.0)).ceil() as usize).max(cells)
    }

    /// Upper bound of the evaluation equivalents of a run keeping `cells` cells per stage on
    /// `grid` with `starts` start points (each start, the policy's own point where the ranking
    /// needs one, every extension and every completion).
    pub fn cost_estimate(&self, grid: &Grid, cells: usize, starts: usize) -> usize {
        let n = grid.dim() as u64;
        if n == 0 {
            return starts.max(1);
        }
        let mut stages = (starts as u64 + 1) * n;
        let mut m = 1u64;
        for k in 0..grid.dim() {
            let span = match self.radius {
                Some(r) => (2 * r.max(0) + 1).min(grid.span(k)),
                None => grid.span(k),
            };
            let ext = m * span as u64;
            stages += ext;
            if self.completes() && (k as u64) + 1 < n {
                stages += ext.min(self.screen_count(cells) as u64) * (n - k as u64 - 1);
            }
            m = ext.min(cells as u64);
        }
        stages.div_ceil(n) as usize
    }

    /// The most cells per stage (at most `max`, 0 if not even one) whose
    /// [`cost_estimate`](Self::cost_estimate) fits `budget`.
    pub fn cells_for(&self, grid: &Grid, budget: usize, starts: usize, max: usize) -> usize {
        if self.cost_estimate(grid, 1, starts) > budget {
            return 0;
        }
        let (mut lo, mut hi) = (1usize, max.max(1));
        while lo < hi {
            let mid = lo + (hi - lo).div_ceil(2);
            if self.cost_estimate(grid, mid, starts) <= budget {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        lo
    }

    /// Minimises `problem` over the lattice `grid` (one variable per stage). The `starts`
    /// (real units, rounded to the lattice; each evaluated and counted) are the first
    /// incumbents, so the result is never worse than the best of them.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a zero budget, a non-positive or non-finite `cell_scale`,
    /// a `screen` below 1, a problem without state features, a policy the problem does not
    /// have, or a grid or start whose dimension is not the problem's number of stages.
    pub fn minimize<P: Sequential>(
        &self,
        problem: &P,
        grid: &Grid,
        starts: &[Vec<f64>],
    ) -> Result<StateBeamResult, Error>
    where
        P::Checkpoint: Sync,
    {
        if self.max_evals == 0 {
            return Err(Error::invalid("max_evals", 0, "the budget must be >= 1"));
        }
        if !(self.cell_scale.is_finite() && self.cell_scale > 0.0) {
            return Err(Error::invalid(
                "cell_scale",
                self.cell_scale,
                "must be finite and > 0",
            ));
        }
        if !self.cell_offset.is_finite() {
            return Err(Error::invalid(
                "cell_offset",
                self.cell_offset,
                "must be finite",
            ));
        }
        if !(0.0..=1.0).contains(&self.estimate_share) {
            return Err(Error::invalid(
                "estimate_share",
                self.estimate_share,
                "must be in [0, 1]",
            ));
        }
        if self.estimate_share > 0.0 && self.ranking != Ranking::Partial {
            return Err(Error::invalid(
                "estimate_share",
                self.estimate_share,
                "mixes the partial-cost ranking with the estimate: needs Ranking::Partial",
            ));
        }
        if let Some(h) = self.horizon {
            if !(h.is_finite() && h > 0.0) {
                return Err(Error::invalid("horizon", h, "must be finite and > 0"));
            }
        }
        if self.per_cell == 0 {
            return Err(Error::invalid("per_cell", 0, "must be >= 1"));
        }
        if self.screen.is_nan() || self.screen < 1.0 {
            return Err(Error::invalid("screen", self.screen, "must be >= 1"));
        }
        let nf = problem.features();
        if nf == 0 {
            return Err(Error::invalid(
                "problem",
                "0 features",
                "the state beam needs state features (Sequential::features)",
            ));
        }
        if let Ranking::Policy(p) = self.ranking {
            if p >= problem.policies() {
                return Err(Error::invalid(
                    "ranking",
                    format!("policy {p}"),
                    format!("the problem has {} base policies", problem.policies()),
                ));
            }
        }
        let n = problem.stages();
        check_stages(n, grid, starts)?;
        let nn = n.max(1) as u64;
        let equiv = |s: u64| s.div_ceil(nn) as usize;
        let h = grid.spacing;
        let mut spent = 0u64;
        let mut best_x: Vec<f64> = grid.real(&grid.lo);
        let mut best_f = f64::INFINITY;
        let mut trace = Vec::new();
        // The starts, then (for a completing ranking without a start) the policy's own point.
        for x in starts {
            let x = grid.real(&grid.nearest(x));
            let (f, s) = finish_from(problem, problem.initial(), 0, &x);
            spent += s;
            if f < best_f {
                best_f = f;
                best_x.copy_from_slice(&x);
                trace.push((equiv(spent), f));
            }
        }
        let fit = self.cells_for(grid, self.max_evals, starts.len(), self.max_cells);
        let cells = if self.cells == 0 {
            fit
        } else {
            self.cells.min(fit)
        };
        let mut result = StateBeamResult {
            x: Vec::new(),
            f: f64::INFINITY,
            evaluations: 0,
            stages_simulated: 0,
            cells,
            merged: 0,
            capped: 0,
            trace: Vec::new(),
        };
        if cells > 0 && n > 0 {
            let need_inc = self.completes() && best_f == f64::INFINITY;
            if need_inc || matches!(self.ranking, Ranking::Policy(_)) {
                let p = match self.ranking {
                    Ranking::Policy(p) => p,
                    _ => 0,
                };
                let mut x = vec![0.0; n];
                let (f, s) = rollout(problem, grid, problem.initial(), 0, p, &mut x);
                spent += s;
                if f < best_f {
                    best_f = f;
                    best_x.copy_from_slice(&x);
                    trace.push((equiv(spent), f));
                }
            }
            let vmax = (0..n).map(|k| grid.span(k) as usize).max().unwrap_or(1);
            let cap = cells * vmax;
            // Members of the current stage: prefixes (rows of n reals) and checkpoints.
            let mut mem_x = vec![0.0; n];
            let mut mem_cp = vec![problem.initial()];
            let mut next_x: Vec<f64> = Vec::with_capacity(cells * n);
            let mut next_cp: Vec<P::Checkpoint> = Vec::with_capacity(cells);
            let mut cands: Vec<Cand<P::Checkpoint>> = Vec::with_capacity(cap);
            let mut cand_x: Vec<f64> = Vec::with_capacity(cap * n);
            let mut keys: Vec<i64> = Vec::with_capacity(cap * nf);
            let mut feats: Vec<f64> = Vec::with_capacity(cap * nf);
            let mut order: Vec<usize> = Vec::with_capacity(cap);
            let mut reps: Vec<usize> = Vec::with_capacity(cap);
            let scale = self.cell_scale;
            let offsets = self.offsets(nf);
            let estimate = self.ranking == Ranking::Estimate;
            let horizon = self.horizon;
            let per_cell = self.per_cell;
            for k in 0..n {
                let (lo, vals) = match self.radius {
                    Some(r) => {
                        let c = grid.clamp_index(k, best_x[k] / h);
                        let a = (c - r.max(0)).max(grid.lo[k]);
                        let b = (c + r.max(0)).min(grid.hi[k]);
                        (a, (b - a + 1) as usize)
                    }
                    None => (grid.lo[k], grid.span(k) as usize),
                };
                let m = mem_cp.len();
                let count = m * vals;
                // Grow the buffers to this stage's extensions (only in the first stages).
                while cands.len() < count {
                    cands.push(Cand {
                        cp: problem.initial(),
                        ok: false,
                        partial: f64::INFINITY,
                        score: f64::INFINITY,
                        screened: false,
                    });
                }
                if cand_x.len() < count * n {
                    cand_x.resize(count * n, 0.0);
                }
                if keys.len() < count * nf {
                    keys.resize(count * nf, 0);
                    feats.resize(count * nf, 0.0);
                }
                // 1. Extend every member by every value.
                let extend = |(i, ((c, x), (f, key))): Ext<'_, P::Checkpoint>| {
                    let parent = i / vals;
                    x[..k].copy_from_slice(&mem_x[parent * n..parent * n + k]);
                    x[k] = (lo + (i % vals) as i64) as f64 * h;
                    c.cp.clone_from(&mem_cp[parent]);
                    c.screened = false;
                    c.score = f64::INFINITY;
                    c.ok = problem.advance(&mut c.cp, k, x);
                    c.partial = if c.ok {
                        if k + 1 == n {
                            sanitize(problem.finish(&c.cp))
                        } else if estimate {
                            let togo = match horizon {
                                Some(h) => problem.cost_to_go_over(&c.cp, h),
                                None => problem.cost_to_go(&c.cp),
                            };
                            sanitize(problem.partial_cost(&c.cp) + togo)
                        } else {
                            sanitize(problem.partial_cost(&c.cp))
                        }
                    } else {
                        f64::INFINITY
                    };
                    if c.ok {
                        problem.state_features(&c.cp, f);
                        for ((q, &v), &o) in key.iter_mut().zip(f.iter()).zip(&offsets) {
                            let z = (v / scale + o).floor();
                            if z.is_finite() && z.abs() < 9e15 {
                                *q = z as i64;
                            } else {
                                c.ok = false;
                            }
                        }
                        c.ok &= c.partial.is_finite();
                    }
                };
                let it_c = &mut cands[..count];
                let it_x = &mut cand_x[..count * n];
                let it_f = &mut feats[..count * nf];
                let it_k = &mut keys[..count * nf];
                if self.parallel && count > 1 {
                    it_c.par_iter_mut()
                        .zip(it_x.par_chunks_mut(n))
                        .zip(it_f.par_chunks_mut(nf).zip(it_k.par_chunks_mut(nf)))
                        .enumerate()
                        .for_each(extend);
                } else {
                    it_c.iter_mut()
                        .zip(it_x.chunks_mut(n))
                        .zip(it_f.chunks_mut(nf).zip(it_k.chunks_mut(nf)))
                        .enumerate()
                        .for_each(extend);
                }
                spent += count as u64;
                // 2. One prefix per cell: the cheapest (ties by index).
                order.clear();
                order.extend((0..count).filter(|&i| cands[i].ok));
                let key = |i: usize| &keys[i * nf..(i + 1) * nf];
                order.sort_unstable_by(|&a, &b| {
                    key(a)
                        .cmp(key(b))
                        .then(cands[a].partial.total_cmp(&cands[b].partial))
                        .then(a.cmp(&b))
                });
                reps.clear();
                let mut run = 0;
                for (j, &i) in order.iter().enumerate() {
                    run = if j > 0 && key(order[j - 1]) == key(i) {
                        run + 1
                    } else {
                        0
                    };
                    if run < per_cell {
                        reps.push(i);
                    }
                }
                result.merged += (order.len() - reps.len()) as u64;
                if reps.is_empty() {
                    break;
                }
                // By partial cost (ties by index).
                reps.sort_unstable_by(|&a, &b| {
                    cands[a]
                        .partial
                        .total_cmp(&cands[b].partial)
                        .then(a.cmp(&b))
                });
                if k + 1 == n {
                    // Complete points: the cheapest is the answer of the last stage.
                    let i = reps[0];
                    if cands[i].partial < best_f {
                        best_f = cands[i].partial;
                        best_x.copy_from_slice(&cand_x[i * n..(i + 1) * n]);
                        trace.push((equiv(spent), best_f));
                    }
                    break;
                }
                // 3. Rank under the cap.
                let mixed = ((cells as f64 * self.estimate_share).round() as usize).min(cells);
                if mixed > 0 && reps.len() > cells {
                    // The cheapest `cells - mixed` by partial cost stay; the rest of the cap
                    // goes to the best of the others by estimate (ties by index).
                    let keep = cells - mixed;
                    for &i in &reps[keep..] {
                        cands[i].screened = true;
                    }
                    let estimate = |c: &mut Cand<P::Checkpoint>| {
                        if c.screened {
                            let togo = match horizon {
                                Some(h) => problem.cost_to_go_over(&c.cp, h),
                                None => problem.cost_to_go(&c.cp),
                            };
                            c.score = sanitize(c.partial + togo);
                        }
                    };
                    if self.parallel {
                        cands[..count].par_iter_mut().for_each(estimate);
                    } else {
                        cands[..count].iter_mut().for_each(estimate);
                    }
                    reps[keep..].sort_unstable_by(|&a, &b| {
                        cands[a].score.total_cmp(&cands[b].score).then(a.cmp(&b))
                    });
                }
                if self.completes() && reps.len() > cells {
                    let screened = self.screen_count(cells).min(reps.len());
                    for &i in &reps[..screened] {
                        cands[i].screened = true;
                    }
                    let inc = &best_x;
                    let ranking = self.ranking;
                    let complete = |(c, x): (&mut Cand<P::Checkpoint>, &mut [f64])| {
                        if !c.screened {
                            return;
                        }
                        let cp = c.cp.clone();
                        let (f, _) = match ranking {
                            Ranking::Policy(p) => rollout(problem, grid, cp, k + 1, p, x),
                            _ => {
                                x[k + 1..].copy_from_slice(&inc[k + 1..]);
                                finish_from(problem, cp, k + 1, x)
                            }
                        };
                        c.score = f;
                    };
                    let it_c = &mut cands[..count];
                    let it_x = &mut cand_x[..count * n];
                    if self.parallel {
                        it_c.par_iter_mut()
                            .zip(it_x.par_chunks_mut(n))
                            .for_each(complete);
                    } else {
                        it_c.iter_mut().zip(it_x.chunks_mut(n)).for_each(complete);
                    }
                    spent += screened as u64 * (n - k - 1) as u64;
                    // Every completion is a complete point: offer them in rank order.
                    for &i in &reps[..screened] {
                        if cands[i].score < best_f {
                            best_f = cands[i].score;
                            best_x.copy_from_slice(&cand_x[i * n..(i + 1) * n]);
                            trace.push((equiv(spent), best_f));
                        }
                    }
                    reps.truncate(screened);
                    reps.sort_unstable_by(|&a, &b| {
                        cands[a].score.total_cmp(&cands[b].score).then(a.cmp(&b))
                    });
                }
                if reps.len() > cells {
                    result.capped += (reps.len() - cells) as u64;
                    reps.truncate(cells);
                }
                // 4. The survivors are the next stage's members (in rank order).
                next_x.clear();
                next_cp.clear();
                for &i in &reps {
                    next_x.extend_from_slice(&cand_x[i * n..(i + 1) * n]);
                    next_cp.push(cands[i].cp.clone());
                }
                std::mem::swap(&mut mem_x, &mut next_x);
                std::mem::swap(&mut mem_cp, &mut next_cp);
            }
        }
        result.x = best_x;
        result.f = best_f;
        result.evaluations = equiv(spent);
        result.stages_simulated = spent;
        result.trace = trace;
        Ok(result)
    }
}

/// The cost of `x` resumed from `cp` at stage `k`, and the stages simulated.
fn finish_from<P: Sequential>(
    problem: &P,
    mut cp: P::Checkpoint,
    k: usize,
    x: &[f64],
) -> (f64, u64) {
    let n = problem.stages();
    for j in k..n {
        if !problem.advance(&mut cp, j, x) {
            return (f64::INFINITY, (j - k + 1) as u64);
        }
    }
    (sanitize(problem.finish(&cp)), (n - k) as u64)
}

/// Completes `x` (stages `..k` simulated into `cp`) by base policy `p`, writing the decisions
/// into `x[k..]`; returns the cost and the stages simulated.
fn rollout<P: Sequential>(
    problem: &P,
    grid: &Grid,
    mut cp: P::Checkpoint,
    k: usize,
    p: usize,
    x: &mut [f64],
) -> (f64, u64) {
    let n = problem.stages();
    for j in k..n {
        let d = problem.base_decision(&cp, j, p);
        x[j] = grid.clamp_index(j, d / grid.spacing) as f64 * grid.spacing;
        if !problem.advance(&mut cp, j, x) {
            for (i, v) in x.iter_mut().enumerate().skip(j + 1) {
                *v = grid.lo[i] as f64 * grid.spacing;
            }
            return (f64::INFINITY, (j - k + 1) as u64);
        }
    }
    (sanitize(problem.finish(&cp)), (n - k) as u64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::tests::{dp_optimum, grid, Track, TARGET};
    use crate::Staged;

    /// Runs `sb` from `starts` with and without threads and checks what every run must
    /// give: bit-identical results, within its budget, the true cost of its schedule, no
    /// better than the DP optimum `opt` and no worse than any start. Returns the run.
    fn checked_run(sb: &StateBeam, starts: &[Vec<f64>], opt: f64) -> StateBeamResult {
        let g = grid();
        let r = sb.minimize(&Track, &g, starts).unwrap();
        assert!(r.evaluations <= sb.max_evals, "{sb:?}: {r:?}");
        assert!(r.f >= opt - 1e-9, "{sb:?}: {} below the optimum {opt}", r.f);
        assert_eq!(r.f, Track.cost_plain(&r.x));
        for s in starts {
            assert!(r.f <= Track.cost_plain(s), "{sb:?}: worse than a start");
        }
        let seq = StateBeam {
            parallel: false,
            ..sb.clone()
        }
        .minimize(&Track, &g, starts)
        .unwrap();
        assert_eq!(seq, r);
        r
    }

    #[test]
    fn exact_cells_find_the_dp_optimum() {
        let g = grid();
        let opt = dp_optimum();
        let sb = StateBeam {
            max_evals: 1_000_000,
            max_cells: 100_000,
            ..StateBeam::default()
        };
        let r = sb.minimize(&Track, &g, &[]).unwrap();
        // Positions and velocities are integers: cells of 1 merge only equal states, and the
        // cap is above the number of reachable states, so this is exact DP.
        assert_eq!(r.capped, 0, "{r:?}");
        assert!(r.merged > 0);
        assert!((r.f - opt).abs() < 1e-9, "{} vs {opt}", r.f);
        assert_eq!(r.f, Track.cost_plain(&r.x));
        assert!(r.evaluations as u64 * TARGET.len() as u64 >= r.stages_simulated);
        assert!(r.evaluations <= sb.cost_estimate(&g, r.cells, 0));
        // Bit-identical without threads.
        let seq = StateBeam {
            parallel: false,
            ..sb.clone()
        }
        .minimize(&Track, &g, &[])
        .unwrap();
        assert_eq!(seq, r);
    }

    #[test]
    fn a_cell_offset_shifts_the_grid() {
        let g = grid();
        let opt = dp_optimum();
        let base = StateBeam {
            cell_scale: 2.0,
            max_evals: 300,
            ..StateBeam::default()
        };
        let r0 = base.minimize(&Track, &g, &[]).unwrap();
        // A whole-cell shift renames the cells: the same merges, the same answer.
        let r1 = StateBeam {
            cell_offset: 1.0,
            ..base.clone()
        }
        .minimize(&Track, &g, &[])
        .unwrap();
        assert_eq!(r1, r0);
        // Integer states in cells of 1: any shift still merges equal states only (exact DP).
        let exact = StateBeam {
            max_evals: 1_000_000,
            max_cells: 100_000,
            cell_offset: 0.5,
            ..StateBeam::default()
        };
        let r = exact.minimize(&Track, &g, &[]).unwrap();
        assert!((r.f - opt).abs() < 1e-9, "{} vs {opt}", r.f);
        // Half-cell shifts and seeded jitters change the merges of coarse cells; each run is
        // within budget, a true cost and bit-identical without threads.
        let mut differ = false;
        for (offset, jitter) in [(0.5, 0), (0.0, 7), (0.25, 11)] {
            let sb = StateBeam {
                cell_offset: offset,
                cell_jitter: jitter,
                ..base.clone()
            };
            let off = sb.offsets(2);
            assert!(
                off.iter().all(|o| (offset..offset + 1.0).contains(o)),
                "{off:?}"
            );
            if jitter != 0 {
                assert_ne!(off[0], off[1]);
                assert_eq!(off, sb.offsets(2));
            }
            let r = checked_run(&sb, &[], opt);
            differ |= r.merged != r0.merged || r.f != r0.f;
        }
        assert!(differ, "no shift changed the merges");
    }

    #[test]
    fn a_horizon_selects_the_problems_horizon_estimate() {
        let g = grid();
        let opt = dp_optimum();
        let x0 = [1.0, 1.0, 0.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 2.0];
        let base = StateBeam {
            ranking: Ranking::Estimate,
            max_evals: 60,
            ..StateBeam::default()
        };
        let r0 = base.minimize(&Track, &g, &[x0.to_vec()]).unwrap();
        let mut differ = false;
        for h in [0.5, 2.0, 8.0] {
            let sb = StateBeam {
                horizon: Some(h),
                ..base.clone()
            };
            let r = checked_run(&sb, &[x0.to_vec()], opt);
            differ |= r.f != r0.f || r.merged != r0.merged;
            // Only the estimate ranking reads it.
            let partial = |horizon| StateBeam {
                ranking: Ranking::Partial,
                horizon,
                ..base.clone()
            };
            assert_eq!(
                partial(Some(h)).minimize(&Track, &g, &[]).unwrap(),
                partial(None).minimize(&Track, &g, &[]).unwrap()
            );
        }
        assert!(differ, "no horizon changed the ranking");
    }

    #[test]
    fn an_estimate_share_mixes_the_rankings() {
        let g = grid();
        let opt = dp_optimum();
        let x0 = [1.0, 1.0, 0.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 2.0];
        let base = StateBeam {
            max_evals: 60,
            ..StateBeam::default()
        };
        let r0 = base.minimize(&Track, &g, &[x0.to_vec()]).unwrap();
        assert!(r0.capped > 0);
        // Track's own estimate is 0: the estimate is the partial cost, so any share ranks as
        // the partial cost does.
        for share in [0.5, 1.0] {
            let sb = StateBeam {
                estimate_share: share,
                ..base.clone()
            };
            assert_eq!(sb.minimize(&Track, &g, &[x0.to_vec()]).unwrap(), r0);
        }
        // With its horizon estimate (a speed penalty) the shared part of the cap changes.
        let mut differ = false;
        for (share, h) in [(0.25, 2.0), (0.5, 2.0), (1.0, 8.0)] {
            let sb = StateBeam {
                estimate_share: share,
                horizon: Some(h),
                ..base.clone()
            };
            let r = checked_run(&sb, &[x0.to_vec()], opt);
            differ |= r.f != r0.f || r.x != r0.x;
        }
        assert!(differ, "no estimate share changed the beam");
    }

    #[test]
    fn capped_and_coarse_cells_stay_near_the_optimum_within_budget() {
        let g = grid();
        let opt = dp_optimum();
        let x0 = [1.0, 1.0, 0.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 2.0];
        let f0 = Track.cost_plain(&x0);
        for ranking in [
            Ranking::Partial,
            Ranking::Estimate,
            Ranking::Incumbent,
            Ranking::Policy(0),
        ] {
            for (scale, budget) in [(1.0, 300), (2.0, 300), (1.0, 40), (3.0, 100)] {
                let sb = StateBeam {
                    cell_scale: scale,
                    ranking,
                    max_evals: budget,
                    ..StateBeam::default()
                };
                let r = checked_run(&sb, &[x0.to_vec()], opt);
                assert!(r.cells > 0);
                assert!(
                    r.f <= 2.0 * opt + 1e-9,
                    "{ranking:?} scale {scale} budget {budget}: {} vs optimum {opt}",
                    r.f
                );
            }
        }
        // A budget below one cell keeps the start.
        let r = StateBeam {
            max_evals: 2,
            ..StateBeam::default()
        }
        .minimize(&Track, &g, &[x0.to_vec()])
        .unwrap();
        assert_eq!((r.cells, r.f), (0, f0));
    }

    #[test]
    fn a_radius_searches_around_the_incumbent() {
        let g = grid();
        let opt = dp_optimum();
        let x0 = [1.0, 1.0, 0.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 2.0];
        let f0 = Track.cost_plain(&x0);
        for ranking in [Ranking::Partial, Ranking::Incumbent] {
            let sb = StateBeam {
                radius: Some(1),
                ranking,
                max_evals: 200,
                ..StateBeam::default()
            };
            let r = checked_run(&sb, &[x0.to_vec()], opt);
            assert!(r.f < f0, "{ranking:?}: {} vs {f0}", r.f);
            // Three values per stage: the cap fits more prefixes than with all seven.
            let all = StateBeam {
                radius: None,
                ..sb.clone()
            };
            assert!(sb.cells_for(&g, 200, 1, 4096) > all.cells_for(&g, 200, 1, 4096));
        }
    }

    #[test]
    fn bad_settings_are_refused() {
        let g = grid();
        let bad = [
            StateBeam {
                max_evals: 0,
                ..StateBeam::default()
            },
            StateBeam {
                cell_scale: 0.0,
                ..StateBeam::default()
            },
            StateBeam {
                screen: 0.5,
                ..StateBeam::default()
            },
            StateBeam {
                per_cell: 0,
                ..StateBeam::default()
            },
            StateBeam {
                cell_offset: f64::NAN,
                ..StateBeam::default()
            },
            StateBeam {
                horizon: Some(0.0),
                ..StateBeam::default()
            },
            StateBeam {
                estimate_share: 1.5,
                ..StateBeam::default()
            },
            StateBeam {
                estimate_share: 0.5,
                ranking: Ranking::Estimate,
                ..StateBeam::default()
            },
            StateBeam {
                ranking: Ranking::Policy(1),
                ..StateBeam::default()
            },
        ];
        for sb in bad {
            assert!(sb.minimize(&Track, &g, &[]).is_err(), "{sb:?}");
        }
        assert!(StateBeam::default()
            .minimize(&Track, &g, &[vec![0.0; 3]])
            .is_err());
    }
}
