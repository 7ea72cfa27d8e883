//! Global searches on a lattice: the lattice polish (a local-optimality certificate), iterated
//! local search, and the [`Portfolio`] that runs beam searches (staged problems), multi-start
//! Hooke–Jeeves, IPOP-CMA-ES and iterated local search under one evaluation budget and polishes
//! the best point.

use rayon::prelude::*;

use crate::beam::{BeamSearch, Sequential, Tail};
use crate::cmaes::CmaEs;
use crate::eval::{Below, Evaluator, Exhausted};
use crate::grid::Grid;
use crate::rng::Rng;
use crate::state_beam::StateBeam;
use crate::{Bounds, Error, HookeJeeves};

/// Steps of the polish neighbourhood, in lattice spacings.
const POLISH_STEPS: [i64; 4] = [1, -1, 2, -2];

/// Size of the ±1, ±2 part of the polish neighbourhood of a point with `n` variables (upper
/// bound: moves that leave the box are skipped): `4n` single moves and `16·n(n−1)/2` pair
/// moves. The wide single moves add at most `values − 5` per variable.
pub fn polish_neighbourhood(n: usize) -> usize {
    4 * n + 16 * n * n.saturating_sub(1) / 2
}

/// Variables with at most this many lattice values are also polished by **wide single
/// moves**: to every other value of their range, not only ±1, ±2 spacings.
pub const POLISH_WIDE_MAX: i64 = 64;

/// Wide single moves of the polish at a point of `grid`: every value beyond ±2 spacings of
/// each variable with at most [`POLISH_WIDE_MAX`] values (at most; fewer near a bound).
pub fn polish_wide_singles(grid: &Grid) -> usize {
    (0..grid.dim())
        .map(|i| grid.span(i))
        .filter(|&v| v <= POLISH_WIDE_MAX)
        .map(|v| v.saturating_sub(5) as usize)
        .sum()
}

/// Index of the first smallest of `vals` that is below `bound` (`None` if none is). The
/// evaluator's values are sanitised (never NaN), so ties go to the earlier candidate.
fn first_min_below(vals: &[f64], bound: f64) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (k, &v) in vals.iter().enumerate() {
        if v < best.map_or(bound, |b| vals[b]) {
            best = Some(k);
        }
    }
    best
}

/// Best-improvement descent over all single moves of ±1 and ±2 lattice spacings, then the
/// wide single moves (every other value of each variable with at most [`POLISH_WIDE_MAX`]
/// values), then all pair moves of ±1 and ±2 spacings, until none improves: the point is then
/// **certified** locally optimal on the lattice for that neighbourhood (`certified` in
/// [`PolishResult`]). Pairs `(i, j)` are tried in batches of fixed `i`, and the best improving
/// move of the first batch that has one is taken. Batches are evaluated concurrently; the
/// result does not depend on the thread count.
///
/// The wide singles were added because a chain's moves are small: the Bosporus N ideal ±35°
/// chain ended at a point certified for ±1, ±2 whose 17th order was −35° where +35° is 5.3 m s
/// cheaper (the orders near the end only steer the last minutes, so a full swing there is one
/// move, not a path of small ones). They cost at most `n · (values − 5)` evaluations more per
/// pass, few against the pairs' `8 n (n − 1)`.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticePolish {
    /// Evaluation budget (>= 1). Default `20_000`.
    pub max_evals: usize,
    /// Evaluate batches concurrently. Default `true`.
    pub parallel: bool,
}

impl Default for LatticePolish {
    fn default() -> Self {
        LatticePolish {
            max_evals: 20_000,
            parallel: true,
        }
    }
}

/// Outcome of [`LatticePolish::minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct PolishResult {
    /// Polished point (real units, on the lattice).
    pub x: Vec<f64>,
    /// Its cost.
    pub f: f64,
    /// Objective calls.
    pub evaluations: usize,
    /// No single or pair move of ±1, ±2 spacings and no single move to another value (of a
    /// variable with at most [`POLISH_WIDE_MAX`] values) improves `f` (the full neighbourhood
    /// was evaluated at `x`).
    pub certified: bool,
    /// Moves taken.
    pub moves: usize,
}

impl LatticePolish {
    /// Polishes `x0` (rounded to `grid`).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a zero budget or an `x0` of the wrong dimension.
    pub fn minimize<F>(&self, f: F, x0: &[f64], grid: &Grid) -> Result<PolishResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        if self.max_evals == 0 {
            return Err(Error::invalid("max_evals", 0, "the budget must be >= 1"));
        }
        check_dim(x0, grid)?;
        let mut ev = Evaluator::new(&f, self.max_evals, self.parallel, true);
        let (x, fx, certified, moves) = polish_in(&mut ev, grid, grid.nearest(x0), None);
        Ok(PolishResult {
            x: grid.real(&x),
            f: fx,
            evaluations: ev.evals,
            certified,
            moves,
        })
    }
}

fn check_dim(x0: &[f64], grid: &Grid) -> Result<(), Error> {
    if x0.len() != grid.dim() {
        return Err(Error::invalid(
            "x0",
            format!("{} variables", x0.len()),
            format!("the lattice has {} variables", grid.dim()),
        ));
    }
    if let Some((i, v)) = x0.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(Error::invalid(format!("x0[{i}]"), v, "must be finite"));
    }
    Ok(())
}

/// The polish inside an evaluator: (point, cost, certified, moves). On budget exhaustion the
/// best point seen by this polish is returned, uncertified.
fn polish_in<F>(
    ev: &mut Evaluator<'_, F>,
    grid: &Grid,
    mut x: Vec<i64>,
    fx: Option<f64>,
) -> (Vec<i64>, f64, bool, usize)
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let n = x.len();
    let mut fx = match fx {
        Some(v) => v,
        None => match ev.eval(&grid.real(&x)) {
            Ok(v) => v,
            Err(Exhausted) => return (x, f64::INFINITY, false, 0),
        },
    };
    let ok = |i: usize, v: i64| v >= grid.lo[i] && v <= grid.hi[i];
    let mut moves = 0;
    'outer: loop {
        // Batches: the singles, the wide singles, then the pairs (i, ·) for each i.
        for batch in 0..=n + 1 {
            let mut cand: Vec<Vec<i64>> = Vec::new();
            if batch == 0 {
                for i in 0..n {
                    for d in POLISH_STEPS {
                        if ok(i, x[i] + d) {
                            let mut y = x.clone();
                            y[i] += d;
                            cand.push(y);
                        }
                    }
                }
            } else if batch == 1 {
                for i in 0..n {
                    if grid.span(i) > POLISH_WIDE_MAX {
                        continue;
                    }
                    for v in grid.lo[i]..=grid.hi[i] {
                        if (v - x[i]).abs() > 2 {
                            let mut y = x.clone();
                            y[i] = v;
                            cand.push(y);
                        }
                    }
                }
            } else {
                let i = batch - 2;
                for j in (i + 1)..n {
                    for di in POLISH_STEPS {
                        for dj in POLISH_STEPS {
                            if ok(i, x[i] + di) && ok(j, x[j] + dj) {
                                let mut y = x.clone();
                                y[i] += di;
                                y[j] += dj;
                                cand.push(y);
                            }
                        }
                    }
                }
            }
            if cand.is_empty() {
                continue;
            }
            let pts: Vec<Vec<f64>> = cand.iter().map(|y| grid.real(y)).collect();
            let vals = match ev.eval_batch_below(&pts, fx) {
                Ok(v) => v,
                Err(Exhausted) => {
                    // Take the best of what was evaluated, uncertified.
                    let (bx, bf) = ev.best();
                    if bf < fx {
                        return (grid.nearest(bx), bf, false, moves + 1);
                    }
                    return (x, fx, false, moves);
                }
            };
            if let Some(b) = first_min_below(&vals, fx) {
                x = cand.swap_remove(b);
                fx = vals[b];
                moves += 1;
                continue 'outer;
            }
        }
        return (x, fx, true, moves);
    }
}

/// Iterated local search on a lattice: descend from the start, then repeatedly **kick** the
/// current point (2–4 random variables by ±1–3 spacings, or a block of 2–6 consecutive
/// variables shifted together by ±1–2 spacings), descend again from the kicked variables and
/// their neighbours only (a don't-look descent, see [`IlsSettings`]), and accept the result by
/// [`IlsSettings::accept`]; repeat until the budget is spent. Seeded; evaluated points are
/// cached.
#[derive(Debug, Clone, PartialEq)]
pub struct IteratedLocalSearch {
    /// Evaluation budget (>= 1). Default `5_000`.
    pub max_evals: usize,
    /// Seed. Default `0`.
    pub seed: u64,
    /// Acceptance and restarts.
    pub settings: IlsSettings,
    /// Evaluate batches concurrently. Default `true`.
    pub parallel: bool,
}

impl Default for IteratedLocalSearch {
    fn default() -> Self {
        IteratedLocalSearch {
            max_evals: 5_000,
            seed: 0,
            settings: IlsSettings::default(),
            parallel: true,
        }
    }
}

impl IteratedLocalSearch {
    /// Runs from `x0` (rounded to `grid`); returns (best point, cost, evaluations).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a zero budget, an `x0` of the wrong dimension or a
    /// negative or non-finite `settings.accept`.
    pub fn minimize<F>(
        &self,
        f: F,
        x0: &[f64],
        grid: &Grid,
    ) -> Result<(Vec<f64>, f64, usize), Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        if self.max_evals == 0 {
            return Err(Error::invalid("max_evals", 0, "the budget must be >= 1"));
        }
        self.settings.check()?;
        check_dim(x0, grid)?;
        let mut c = Chain::new(
            &f,
            None,
            self.parallel,
            Rng::new(self.seed),
            grid.nearest(x0),
            None,
        );
        c.advance(grid, &self.settings, self.max_evals);
        let (x, fx, ev) = c.best();
        let evals = ev.evals;
        Ok((grid.real(&x), fx, evals))
    }
}

/// Acceptance of an [`IteratedLocalSearch`] chain (also the chains of a [`Portfolio`]).
///
/// The descent after a kick is a **don't-look** descent: only the kicked variables and their
/// neighbours are *active*; the lowest active variable `i` is examined with the moves ±1 of
/// `x[i]` and the two opposite pair moves `(x[i] ± 1, x[i+1] ∓ 1)` (a change of timing), the
/// best improving one is taken and wakes `i−1..=i+2`, and a variable without one goes to
/// sleep. A kick therefore costs tens of evaluations instead of a full pattern search, so a
/// chain makes hundreds of kicks; the final [`LatticePolish`] of a portfolio checks the wider
/// neighbourhood. Measured on the Bosporus passages (README, "How sure we are"): this chain
/// with `accept = 0.01` reached 2–25 % lower costs than a perturb-and-Hooke–Jeeves chain under
/// the same budget.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IlsSettings {
    /// Accept the kicked-and-descended point if its cost is below `(1 + accept) ×` the current
    /// one (`0`: only strictly better points; the best point is kept apart either way).
    /// Default `0.01`.
    pub accept: f64,
    /// After this many kicks without a new best point the chain returns to the best point.
    /// Default `30`.
    pub restart_after: usize,
    /// Also kick by timing (a block of orders moved one step earlier or later) and by
    /// saturation (1–3 consecutive variables to a bound). Default `false`.
    pub shift_kicks: bool,
    /// The descent takes the first improving move of a variable instead of the best one
    /// (moves evaluated one at a time). Default `false`.
    pub first_improvement: bool,
    /// Restart on stall (0: never): after this many evaluations without a new best point of
    /// the current *episode*, the chain starts a new episode from its best point with a third
    /// of the variables redrawn at random; within an episode it returns to the episode's best
    /// point after `restart_after` idle kicks. Default `0`.
    pub stall_evals: usize,
    /// Relinking rounds ([`Portfolio::elite_size`]) use one-point crossover at every stage
    /// boundary instead of the greedy path. Default `false`.
    pub crossover: bool,
    /// On each return to the episode's best point, once per point: the wide neighbourhood
    /// (every variable to every value more than one spacing away), best improvement,
    /// descended. Default `false`.
    pub wide_moves: bool,
}

impl Default for IlsSettings {
    fn default() -> Self {
        IlsSettings {
            accept: 0.01,
            restart_after: 30,
            shift_kicks: false,
            first_improvement: false,
            stall_evals: 0,
            crossover: false,
            wide_moves: false,
        }
    }
}

impl IlsSettings {
    fn check(&self) -> Result<(), Error> {
        if !(self.accept.is_finite() && self.accept >= 0.0) {
            return Err(Error::invalid(
                "accept",
                self.accept,
                "must be finite and >= 0",
            ));
        }
        Ok(())
    }
}

/// Candidate moves of the don't-look descent at variable `i` of `x`: `x[i] ± 1` and the two
/// opposite pair moves of `(i, i+1)`, those inside the box.
fn moves_at(grid: &Grid, x: &[i64], i: usize, out: &mut Vec<Vec<i64>>) {
    out.clear();
    let ok = |j: usize, v: i64| v >= grid.lo[j] && v <= grid.hi[j];
    for d in [1, -1] {
        if ok(i, x[i] + d) {
            let mut y = x.to_vec();
            y[i] += d;
            out.push(y);
        }
    }
    if i + 1 < x.len() {
        for (di, dj) in [(1, -1), (-1, 1)] {
            if ok(i, x[i] + di) && ok(i + 1, x[i + 1] + dj) {
                let mut y = x.to_vec();
                y[i] += di;
                y[i + 1] += dj;
                out.push(y);
            }
        }
    }
}

/// Best-improvement descent restricted to the `active` coordinates (don't-look bits): the
/// lowest active coordinate is examined ([`moves_at`]); an improving move re-activates the
/// coordinates next to it, a coordinate without one goes to sleep. Ends when none is active
/// or the budget is spent (`None`).
fn dl_descent<F>(
    ev: &mut Evaluator<'_, F>,
    grid: &Grid,
    x: &mut Vec<i64>,
    fx: &mut f64,
    active: &mut [bool],
    first: bool,
) -> Option<()>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let n = x.len();
    let mut cand: Vec<Vec<i64>> = Vec::new();
    while let Some(i) = active.iter().position(|&a| a) {
        moves_at(grid, x, i, &mut cand);
        let mut best: Option<usize> = None;
        let mut vals: Vec<f64> = Vec::new();
        if first {
            for y in &cand {
                let v = ev.eval(&grid.real(y)).ok()?;
                vals.push(v);
                if v < *fx {
                    best = Some(vals.len() - 1);
                    break;
                }
            }
        } else {
            let pts: Vec<Vec<f64>> = cand.iter().map(|y| grid.real(y)).collect();
            vals = ev.eval_batch_below(&pts, *fx).ok()?;
            best = first_min_below(&vals, *fx);
        }
        match best {
            Some(b) => {
                *x = cand.swap_remove(b);
                *fx = vals[b];
                for a in active
                    .iter_mut()
                    .take((i + 3).min(n))
                    .skip(i.saturating_sub(1))
                {
                    *a = true;
                }
            }
            None => active[i] = false,
        }
    }
    Some(())
}

/// One resumable [`IteratedLocalSearch`] chain: its own evaluator (budget and cache), random
/// stream, current point and best point. [`Chain::advance`] runs it for more evaluations;
/// a chain advanced in several pieces makes exactly the kicks of one advanced at once, except
/// that a kick cut short by the end of a piece is not taken up again.
struct Chain<'a, F> {
    ev: Evaluator<'a, F>,
    rng: Rng,
    x: Vec<i64>,
    fx: f64,
    xb: Vec<i64>,
    fb: f64,
    since: usize,
    /// Best point of the current episode (the restart point of the chain; equal to the best
    /// point while [`IlsSettings::stall_evals`] is 0) and the evaluation count when it last
    /// improved.
    ex: Vec<i64>,
    fex: f64,
    ex_at: usize,
    /// The last point whose wide neighbourhood was evaluated.
    wide_checked: Vec<i64>,
    descended: bool,
    active: Vec<bool>,
    /// The distinct local optima this chain reached (see [`Elite`]); capacity 0: none kept.
    elite: Elite,
    /// Evaluation count when the best point last improved.
    best_at: usize,
    /// Give the basin up (stop advancing) after this many evaluations without a new best
    /// point (0: never); `gave_up` says it did.
    give_up: usize,
    gave_up: bool,
}

/// An elite pool: at most `cap` points, the best ones found, pairwise at least `dmin`
/// variables apart (a newcomer closer than that to a member replaces it only if better).
#[derive(Debug, Clone, Default)]
struct Elite {
    cap: usize,
    dmin: usize,
    members: Vec<(Vec<i64>, f64)>,
}

fn hamming(a: &[i64], b: &[i64]) -> usize {
    a.iter().zip(b).filter(|(p, q)| p != q).count()
}

impl Elite {
    fn new(cap: usize, dmin: usize) -> Self {
        Elite {
            cap,
            dmin: dmin.max(1),
            members: Vec::new(),
        }
    }

    /// Offers `x` with cost `f`; keeps the members sorted by cost (ties: first come).
    fn offer(&mut self, x: &[i64], f: f64) {
        if self.cap == 0 || !f.is_finite() {
            return;
        }
        let near: Vec<usize> = (0..self.members.len())
            .filter(|&i| hamming(&self.members[i].0, x) < self.dmin)
            .collect();
        if !near.is_empty() {
            // Better than every close member: it replaces them.
            if near.iter().all(|&i| f < self.members[i].1) {
                for &i in near.iter().rev() {
                    self.members.remove(i);
                }
            } else {
                return;
            }
        } else if self.members.len() >= self.cap {
            if f < self.members[self.members.len() - 1].1 {
                self.members.pop();
            } else {
                return;
            }
        }
        let at = self.members.partition_point(|m| m.1 <= f);
        self.members.insert(at, (x.to_vec(), f));
    }
}

/// One-point crossover at every stage boundary: the children `a[..k] ++ b[k..]` for
/// `k = 1..n` that differ from both parents (one batch). For a staged problem the state
/// after stage `k` depends on the prefix alone, so a child follows `a` exactly up to the cut.
/// Returns the best child (`None` if there is none or the budget ran out).
fn crossover_scan<F>(
    ev: &mut Evaluator<'_, F>,
    grid: &Grid,
    a: &[i64],
    b: &[i64],
) -> Option<(Vec<i64>, f64)>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let n = a.len();
    let mut kids: Vec<Vec<i64>> = Vec::new();
    for k in 1..n {
        let mut y = a[..k].to_vec();
        y.extend_from_slice(&b[k..]);
        if y != a && y != b && kids.last() != Some(&y) {
            kids.push(y);
        }
    }
    if kids.is_empty() {
        return None;
    }
    let pts: Vec<Vec<f64>> = kids.iter().map(|y| grid.real(y)).collect();
    let vals = ev.eval_batch(&pts).ok()?;
    let k = first_min_below(&vals, f64::INFINITY).unwrap_or(0);
    Some((kids.swap_remove(k), vals[k]))
}

/// Greedy path relinking from `a` towards the guide `b`: at each step every variable where
/// the current point still differs from `b` is tried with `b`'s value (one batch), and the
/// best of them is taken; the walk stops one step short of `b`. Returns the best point of the
/// walk (`None` if `a` and `b` differ in fewer than 2 variables or the budget ran out before
/// one step).
fn relink_path<F>(
    ev: &mut Evaluator<'_, F>,
    grid: &Grid,
    a: &[i64],
    b: &[i64],
) -> Option<(Vec<i64>, f64)>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let mut x = a.to_vec();
    let mut diff: Vec<usize> = (0..a.len()).filter(|&i| a[i] != b[i]).collect();
    let mut best: Option<(Vec<i64>, f64)> = None;
    while diff.len() > 1 {
        let cand: Vec<Vec<f64>> = diff
            .iter()
            .map(|&i| {
                let mut y = x.clone();
                y[i] = b[i];
                grid.real(&y)
            })
            .collect();
        let Ok(vals) = ev.eval_batch(&cand) else {
            break;
        };
        let k = first_min_below(&vals, f64::INFINITY).unwrap_or(0);
        x[diff[k]] = b[diff[k]];
        diff.remove(k);
        if best.as_ref().is_none_or(|(_, bf)| vals[k] < *bf) {
            best = Some((x.clone(), vals[k]));
        }
    }
    best
}

impl<'a, F: Fn(&[f64]) -> f64 + Sync> Chain<'a, F> {
    /// A chain from `x0` (cost `f0` if known: then it spends nothing on it); `below`, the
    /// bounded form of `f` for its descents, if there is one.
    fn new(
        f: &'a F,
        below: Option<&'a Below<'a>>,
        parallel: bool,
        rng: Rng,
        x0: Vec<i64>,
        f0: Option<f64>,
    ) -> Self {
        let n = x0.len();
        Chain {
            ev: Evaluator::new(f, 0, parallel, true).with_below(below),
            rng,
            xb: x0.clone(),
            ex: x0.clone(),
            fex: f0.unwrap_or(f64::INFINITY),
            ex_at: 0,
            wide_checked: Vec::new(),
            x: x0,
            fx: f0.unwrap_or(f64::NAN),
            fb: f0.unwrap_or(f64::INFINITY),
            since: 0,
            descended: false,
            active: vec![true; n],
            elite: Elite::default(),
            best_at: 0,
            give_up: 0,
            gave_up: false,
        }
    }

    /// One round of path relinking between the chain's best point and every member of its
    /// elite pool, in both directions, for up to `evals` more evaluations (what is left goes to
    /// the next [`Chain::advance`]). The best point of each walk is descended (all variables
    /// active) and offered to the pool; a point better than the chain's best becomes its
    /// current and best point.
    fn relink(&mut self, grid: &Grid, s: &IlsSettings, evals: usize) {
        self.ev.max_evals += evals;
        let anchor = self.xb.clone();
        let guides: Vec<Vec<i64>> = self
            .elite
            .members
            .iter()
            .filter(|m| hamming(&m.0, &anchor) >= 2)
            .map(|m| m.0.clone())
            .collect();
        for g in &guides {
            for (a, b) in [(&anchor, g), (g, &anchor)] {
                if self.ev.remaining() == 0 {
                    break;
                }
                let walk = if s.crossover {
                    crossover_scan(&mut self.ev, grid, a, b)
                } else {
                    relink_path(&mut self.ev, grid, a, b)
                };
                let Some((mut y, mut fy)) = walk else {
                    continue;
                };
                self.active.iter_mut().for_each(|v| *v = true);
                let _ = dl_descent(
                    &mut self.ev,
                    grid,
                    &mut y,
                    &mut fy,
                    &mut self.active,
                    s.first_improvement,
                );
                self.elite.offer(&y, fy);
                self.adopt(&y, fy);
            }
        }
        self.sync_best(grid);
    }

    /// Best point and cost of the chain so far.
    fn best(&self) -> (Vec<i64>, f64, &Evaluator<'a, F>) {
        (self.xb.clone(), self.fb, &self.ev)
    }

    /// Moves the chain (current and best point) to `x` with cost `fx`, if that is better than
    /// its best (e.g. the polished best point).
    fn adopt(&mut self, x: &[i64], fx: f64) {
        if fx < self.fb {
            self.xb = x.to_vec();
            self.fb = fx;
            self.best_at = self.ev.evals;
            self.x = x.to_vec();
            self.fx = fx;
            self.ex = x.to_vec();
            self.fex = fx;
            self.ex_at = self.ev.evals;
            self.since = 0;
        }
    }

    /// Keeps `y` (cost `fy`) as the chain's best and as its episode's best point where it is
    /// better than them; returns whether it is a new episode best.
    fn keep_best(&mut self, y: &[i64], fy: f64) -> bool {
        if fy < self.fb {
            self.xb = y.to_vec();
            self.fb = fy;
            self.best_at = self.ev.evals;
        }
        if fy < self.fex {
            self.ex = y.to_vec();
            self.fex = fy;
            self.ex_at = self.ev.evals;
            true
        } else {
            false
        }
    }

    /// Runs the chain for `evals` more evaluations.
    fn advance(&mut self, grid: &Grid, s: &IlsSettings, evals: usize) {
        self.ev.max_evals += evals;
        if self.fx.is_nan() {
            match self.ev.eval(&grid.real(&self.x)) {
                Ok(v) => {
                    self.fx = v;
                    self.fb = v;
                    self.fex = v;
                }
                Err(Exhausted) => return,
            }
        }
        if !self.descended {
            self.descended = true;
            let ok = dl_descent(
                &mut self.ev,
                grid,
                &mut self.x,
                &mut self.fx,
                &mut self.active,
                s.first_improvement,
            );
            let (x, fx) = (self.x.clone(), self.fx);
            self.keep_best(&x, fx);
            if ok.is_none() {
                self.sync_best(grid);
                return;
            }
        }
        // A lattice of one point has no kick that moves (the loop below would spin).
        let stuck = (0..grid.dim()).all(|i| grid.span(i) <= 1);
        while !stuck && self.ev.remaining() > 0 {
            if self.give_up > 0 && self.ev.evals - self.best_at >= self.give_up {
                // What is left goes back to the portfolio, not to a later advance.
                self.gave_up = true;
                self.ev.max_evals = self.ev.evals;
                break;
            }
            let mut y = self.x.clone();
            let active = &mut self.active;
            active.iter_mut().for_each(|a| *a = false);
            kick(&mut self.rng, grid, s, &mut y, active);
            if y == self.x {
                continue;
            }
            let Ok(mut fy) = self.ev.eval(&grid.real(&y)) else {
                break;
            };
            let done = dl_descent(
                &mut self.ev,
                grid,
                &mut y,
                &mut fy,
                active,
                s.first_improvement,
            )
            .is_none();
            if !done {
                self.elite.offer(&y, fy);
            }
            if self.keep_best(&y, fy) {
                self.since = 0;
            } else {
                self.since += 1;
            }
            let thresh = if self.fx > 0.0 {
                self.fx * (1.0 + s.accept)
            } else {
                self.fx
            };
            if fy < self.fx || (s.accept > 0.0 && fy < thresh) {
                self.x = y;
                self.fx = fy;
            }
            if self.since >= s.restart_after {
                self.x = self.ex.clone();
                self.fx = self.fex;
                self.since = 0;
                if s.wide_moves && self.wide_checked != self.ex && self.wide(grid, s).is_none() {
                    break;
                }
            }
            if done {
                break;
            }
            if s.stall_evals > 0
                && self.ev.evals - self.ex_at >= s.stall_evals
                && self.new_episode(grid, s).is_none()
            {
                break;
            }
        }
        self.sync_best(grid);
    }

    /// The wide neighbourhood of the episode's best point: every variable set to every other
    /// value of its range (one batch); the best improving move is taken, descended from the
    /// moved variable and its neighbours, and becomes the current and episode-best point.
    /// `None` when the budget ran out.
    fn wide(&mut self, grid: &Grid, s: &IlsSettings) -> Option<()> {
        self.wide_checked = self.ex.clone();
        let n = self.ex.len();
        let mut cand: Vec<(usize, Vec<i64>)> = Vec::new();
        for i in 0..n {
            for v in grid.lo[i]..=grid.hi[i] {
                if (v - self.ex[i]).abs() > 1 {
                    let mut y = self.ex.clone();
                    y[i] = v;
                    cand.push((i, y));
                }
            }
        }
        let pts: Vec<Vec<f64>> = cand.iter().map(|(_, y)| grid.real(y)).collect();
        let vals = self.ev.eval_batch_below(&pts, self.fex).ok()?;
        let Some(b) = first_min_below(&vals, self.fex) else {
            return Some(());
        };
        let (i, mut y) = cand.swap_remove(b);
        let mut fy = vals[b];
        self.active.iter_mut().for_each(|a| *a = false);
        for a in self
            .active
            .iter_mut()
            .take((i + 2).min(n))
            .skip(i.saturating_sub(1))
        {
            *a = true;
        }
        let r = dl_descent(
            &mut self.ev,
            grid,
            &mut y,
            &mut fy,
            &mut self.active,
            s.first_improvement,
        );
        self.keep_best(&y, fy);
        self.x = y;
        self.fx = fy;
        r
    }

    /// Ends a stalled episode: its best point goes to the elite pool and the chain restarts
    /// from the best point with `max(2, n/3)` random variables redrawn uniformly, descended
    /// (all variables active). `None` when the budget ran out.
    fn new_episode(&mut self, grid: &Grid, s: &IlsSettings) -> Option<()> {
        self.elite.offer(&self.ex, self.fex);
        let n = self.x.len();
        let mut y = self.xb.clone();
        let mut idx: Vec<usize> = (0..n).collect();
        for t in 0..(n / 3).max(2).min(n) {
            let j = t + self.rng.below(n - t);
            idx.swap(t, j);
            let i = idx[t];
            y[i] = self.rng.int_in(grid.lo[i], grid.hi[i]);
        }
        self.active.iter_mut().for_each(|a| *a = true);
        let mut fy = self.ev.eval(&grid.real(&y)).ok()?;
        let r = dl_descent(
            &mut self.ev,
            grid,
            &mut y,
            &mut fy,
            &mut self.active,
            s.first_improvement,
        );
        if fy < self.fb {
            self.xb = y.clone();
            self.fb = fy;
        }
        self.ex = y.clone();
        self.fex = fy;
        self.ex_at = self.ev.evals;
        self.x = y;
        self.fx = fy;
        self.since = 0;
        r
    }

    /// Takes the evaluator's best point if a cut-short descent found a better one.
    fn sync_best(&mut self, grid: &Grid) {
        let (bx, bf) = self.ev.best();
        if bf < self.fb {
            self.xb = grid.nearest(bx);
            self.fb = bf;
            self.best_at = self.ev.evals;
        }
        if self.fb < self.fex {
            self.ex = self.xb.clone();
            self.fex = self.fb;
            self.ex_at = self.ev.evals;
        }
    }
}

/// Kicks `y` in place (see [`IteratedLocalSearch`]) and marks the kicked variables and their
/// neighbours in `active`; the result is clamped into the box.
fn kick(rng: &mut Rng, grid: &Grid, s: &IlsSettings, y: &mut [i64], active: &mut [bool]) {
    let n = y.len();
    let sign = |r: &mut Rng| if r.below(2) == 0 { 1 } else { -1 };
    let touch = |i: usize, active: &mut [bool]| {
        for a in active
            .iter_mut()
            .take((i + 2).min(n))
            .skip(i.saturating_sub(1))
        {
            *a = true;
        }
    };
    let kinds = if s.shift_kicks { 4 } else { 2 };
    match rng.below(kinds) {
        0 => {
            let k = 2 + rng.below(3);
            for _ in 0..k {
                let i = rng.below(n);
                y[i] += sign(rng) * (1 + rng.below(3) as i64);
                touch(i, active);
            }
        }
        1 => {
            let i = rng.below(n);
            let len = 2 + rng.below(5);
            let d = sign(rng) * (1 + rng.below(2) as i64);
            for (j, v) in y.iter_mut().enumerate().skip(i).take(len) {
                *v += d;
                touch(j, active);
            }
        }
        2 => {
            // Timing: a block of 2–8 orders moved one hold earlier or later (the order
            // before or after it repeated).
            let len = (2 + rng.below(7)).min(n);
            let i = rng.below(n - len + 1);
            let x: Vec<i64> = y.to_vec();
            if rng.below(2) == 0 {
                // Earlier: y[j] = x[j+1] on i..i+len (the last keeps its value if at the end).
                for j in i..i + len {
                    y[j] = x[(j + 1).min(n - 1)];
                    touch(j, active);
                }
            } else {
                for j in i..i + len {
                    y[j] = x[j.saturating_sub(1)];
                    touch(j, active);
                }
            }
        }
        _ => {
            // Saturation: 1–3 consecutive orders to a bound.
            let len = 1 + rng.below(3);
            let i = rng.below(n);
            let up = rng.below(2) == 0;
            for (j, v) in y.iter_mut().enumerate().skip(i).take(len) {
                *v = if up { grid.hi[j] } else { grid.lo[j] };
                touch(j, active);
            }
        }
    }
    for (i, v) in y.iter_mut().enumerate() {
        *v = (*v).clamp(grid.lo[i], grid.hi[i]);
    }
}

/// A named start point of a [`Portfolio`].
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    /// Label for reports (`zero`, `pilot`, `nested:N-ideal-20`, ...).
    pub label: String,
    /// The point (real units; rounded to the lattice).
    pub x: Vec<f64>,
}

/// One independent run of a portfolio.
#[derive(Debug, Clone, PartialEq)]
pub struct PortfolioRun {
    /// `beam`, `state-beam`, `hooke-jeeves`, `cma-es` or `ils`.
    pub method: &'static str,
    /// Start label (`beam:0`, `random:3`, `best-2`...).
    pub start: String,
    /// Best point of the run.
    pub x: Vec<f64>,
    /// Its cost.
    pub f: f64,
    /// Objective calls of the run.
    pub evaluations: usize,
}

/// Best cost against evaluations for one method of a portfolio.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodTrace {
    /// `beam`, `state-beam`, `hooke-jeeves`, `cma-es`, `ils` or `polish`.
    pub method: &'static str,
    /// `(evaluations spent on this method so far, best cost this method has found so far)`;
    /// the runs of a method are laid end to end in run order. The `ils` and `polish` traces
    /// start at the evaluation count of the earlier phases.
    pub points: Vec<(usize, f64)>,
}

/// Outcome of [`Portfolio::minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct PortfolioResult {
    /// Best point (real units, on the lattice).
    pub x: Vec<f64>,
    /// Its cost.
    pub f: f64,
    /// Objective calls of all phases (<= the budget).
    pub evaluations: usize,
    /// The final polish found no improving single or pair move of ±1, ±2 spacings nor
    /// single move to another value ([`LatticePolish`]).
    pub certified: bool,
    /// Every independent run (phase 0: the beams; phase 1: Hooke–Jeeves from each start and
    /// from the random starts, the CMA-ES runs; phase 2: the iterated-local-search chains), in
    /// a fixed order.
    pub runs: Vec<PortfolioRun>,
    /// Index into `runs` of the run whose point the polish started from.
    pub best_run: usize,
    /// How many runs reached within 1 % of the final cost.
    pub runs_within_1pct: usize,
    /// Convergence traces per method.
    pub traces: Vec<MethodTrace>,
}

/// A portfolio of global lattice searches under one evaluation budget; the default method of
/// the passage matrix.
///
/// 0. **Phase 0** (only [`Portfolio::minimize_sequential`], for a [`Sequential`] problem):
///    one [`BeamSearch`] per base policy under `beam_fraction` of the budget less the polish
///    reserve.
/// 1. **Phase 1** (`phase1_fraction` of the budget left after the polish reserve of twice the
///    polish neighbourhood and phase 0, split evenly between its
///    runs, all run concurrently): lattice Hooke–Jeeves from every given start and from
///    `random_starts` seeded random lattice points; `cma_runs` IPOP-CMA-ES runs.
/// 2. **Phase 2**: `ils_chains` [`IteratedLocalSearch`] chains (settings `ils`) from the best
///    distinct phase-0/1 points, sharing what is left of the budget less the polish reserve
///    (`polish_reserve` polish neighbourhoods, at most a third of the budget) by **successive
///    halving**: in each of `1 + ⌈log2 chains⌉` rounds of equal budget the chains still
///    running advance concurrently, then the better half of them (by best cost, ties by chain
///    order) goes on. With `elite_size > 0` each chain's advance is cut into `relink_rounds`
///    pieces, each ILS followed by a round of path relinking (or stage-boundary crossover)
///    between the chain's best point and its elite pool.
/// 3. **Polish** of the best point with the rest ([`LatticePolish`]): certified if the whole
///    neighbourhood was evaluated without improvement. While more than 1.25 reserves are left
///    after a certified polish, the best chain goes on from the polished point with all but
///    one reserve, and a better point it finds is polished again.
///
/// Every run draws from its own stream `Rng::for_task(seed, run)`, and all comparisons happen
/// in run order after the concurrent work, so the result is bit-identical for any number of
/// threads. A given start is evaluated first by its Hooke–Jeeves run, so the result is never
/// worse than any start; a budget below one evaluation per phase-1 run is refused, and phase 0
/// leaves at least that much, so the portfolio never spends more than `max_evals`.
#[derive(Debug, Clone, PartialEq)]
pub struct Portfolio {
    /// Total evaluation budget (at least one evaluation per phase-1 run: the starts, the
    /// random starts and the CMA-ES runs). Default `20_000`.
    pub max_evals: usize,
    /// Seed. Default `0`.
    pub seed: u64,
    /// Lattice spacing (> 0). Default `1.0`.
    pub lattice: f64,
    /// Initial Hooke–Jeeves step (a multiple of the spacing). Default `2.0`.
    pub hj_initial_step: f64,
    /// Hooke–Jeeves runs from seeded random lattice points. Default `2`.
    pub random_starts: usize,
    /// Independent IPOP-CMA-ES runs. Default `1`.
    pub cma_runs: usize,
    /// Iterated-local-search chains (several: by successive halving). Default `1`: on the
    /// Bosporus passages one long chain beat four halved ones and two or four independent
    /// shorter ones from the same points (README, "How sure we are").
    pub ils_chains: usize,
    /// A **race** instead of successive halving (0: off): with several chains, each first
    /// advances by this fraction of the phase-2 budget, then the best of them (ties by chain
    /// order) goes on alone with the rest. In `[0, 1/ils_chains]`. Default `0`.
    pub race_fraction: f64,
    /// **Basin switching** (0: off), as a fraction of the phase-2 budget in `[0, 1]`: a chain
    /// that finds no better point for that many evaluations gives its basin up, and the best
    /// chain that lost the race or a halving round (and had not given up) goes on, or, when
    /// none is left, a new chain starts from the next best distinct phase-0/1 point (a
    /// beam's, another state beam's, a Hooke–Jeeves run's), with what is left of the phase-2
    /// budget, as long as that is at least as many evaluations (otherwise the last chain goes
    /// on). Default `0`.
    pub basin_stall: f64,
    /// Fraction of the budget (less the polish reserve) given to phase 1, in `[0, 1]`.
    /// Default `0.1`.
    pub phase1_fraction: f64,
    /// Fraction of the budget (less the polish reserve) given to the beam searches of
    /// [`Portfolio::minimize_sequential`] (one per base policy), in `[0, 1]`; ignored by
    /// [`Portfolio::minimize`]. Default `0.25`.
    pub beam_fraction: f64,
    /// Widest beam (the width is the largest that fits the beam's share). Default `64`.
    pub beam_max_width: usize,
    /// Fraction of the budget (less the polish reserve) given to a [`StateBeam`] (settings
    /// `state_beam`, its budget this share) at the end of phase 0 of
    /// [`Portfolio::minimize_sequential`], from the best of the starts and the beams' points;
    /// its point joins the candidates of the chains (method `state-beam`). Ignored for problems
    /// without state features and by [`Portfolio::minimize`]; `beam_fraction +
    /// state_beam_fraction` at most 1. Default `0` (off).
    pub state_beam_fraction: f64,
    /// The state beam of phase 0 (its `max_evals` is replaced by its share).
    pub state_beam: StateBeam,
    /// A **DP ensemble**: the cell scales of several state beams (settings `state_beam`
    /// otherwise) that split the state-beam share evenly, run one after the other; every
    /// answer is a candidate of the chains (start `state-beam:K`). Which basin one state beam
    /// ends in depends on its cell grid, so several grids are several draws. Empty (default):
    /// one state beam at `state_beam.cell_scale`.
    pub state_beam_scales: Vec<f64>,
    /// The rankings of the ensemble's members, one per entry of
    /// [`state_beam_scales`](Self::state_beam_scales): `h > 0` ranks that member by
    /// [`Ranking::Estimate`](crate::Ranking::Estimate) over `h` stages
    /// ([`StateBeam::horizon`]), `0` by [`Ranking::Partial`](crate::Ranking::Partial). How far
    /// ahead a ranking should look depends on the problem and on the cell grid (a fine grid
    /// keeps more states apart, so a longer look-ahead can choose among them), so several
    /// (scale, horizon) pairs are several draws. Empty (default): every member ranks as
    /// `state_beam`.
    pub state_beam_horizons: Vec<f64>,
    /// The cell-grid jitters of the ensemble's members ([`StateBeam::cell_jitter`]: 0 none,
    /// otherwise the seed of a per-feature shift), one per entry of
    /// [`state_beam_scales`](Self::state_beam_scales). A shifted grid merges other prefixes,
    /// so one scale with several jitters is several draws. Empty (default): every member
    /// uses `state_beam.cell_jitter`.
    pub state_beam_jitters: Vec<u64>,
    /// Evaluations held back for the final polish, in polish neighbourhoods
    /// ([`polish_neighbourhood`] plus [`polish_wide_singles`]; at most a third of the budget).
    /// Default `1.1`.
    pub polish_reserve: f64,
    /// Acceptance of the iterated-local-search chains.
    pub ils: IlsSettings,
    /// Elite pool of each chain for path relinking (0: no relinking). A chain keeps the best
    /// `elite_size` distinct local optima it reached (and the phase-0/1 points), pairwise at
    /// least `max(2, n/6)` variables apart. Default `0`.
    pub elite_size: usize,
    /// Relinking rounds per chain: its budget is cut into this many pieces, each an ILS
    /// advance followed by a relinking round (best point ↔ every elite member, both
    /// directions, each walk's best point descended). Default `4`.
    pub relink_rounds: usize,
    /// Share of each piece held for its relinking round, in `[0, 1]`; what a round leaves
    /// goes on to the chain. Default `0.2`.
    pub relink_fraction: f64,
    /// Evaluate batches concurrently. Default `true`.
    pub parallel: bool,
}

impl Default for Portfolio {
    fn default() -> Self {
        Portfolio {
            max_evals: 20_000,
            seed: 0,
            lattice: 1.0,
            hj_initial_step: 2.0,
            random_starts: 2,
            cma_runs: 1,
            ils_chains: 1,
            race_fraction: 0.0,
            basin_stall: 0.0,
            phase1_fraction: 0.1,
            beam_fraction: 0.25,
            beam_max_width: 64,
            state_beam_fraction: 0.0,
            state_beam: StateBeam::default(),
            state_beam_scales: Vec::new(),
            state_beam_horizons: Vec::new(),
            state_beam_jitters: Vec::new(),
            polish_reserve: 1.1,
            ils: IlsSettings::default(),
            elite_size: 0,
            relink_rounds: 4,
            relink_fraction: 0.2,
            parallel: true,
        }
    }
}

/// The phase-0 runs a portfolio is given: `(grid, budget, starts) -> runs`.
type Phase0<'a> = dyn Fn(&Grid, usize, &[Vec<f64>]) -> Vec<RunOut> + Sync + 'a;

struct RunOut {
    run: PortfolioRun,
    idx: Vec<i64>,
    trace: Vec<(usize, f64)>,
}

impl Portfolio {
    /// Minimises `f` over the lattice points inside `bounds` (finite), from `starts` plus the
    /// seeded random starts.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a zero budget, a bad spacing or step, infinite bounds, or
    /// a start of the wrong dimension or with a non-finite entry; a portfolio with no run at
    /// all (no start, no random start, no CMA-ES run).
    pub fn minimize<F>(
        &self,
        f: F,
        starts: &[Start],
        bounds: &Bounds,
    ) -> Result<PortfolioResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        self.run(&f, None, starts, bounds, None)
    }

    /// [`Portfolio::minimize`] for a [`Sequential`] problem whose cost `f` is (for instance
    /// the [`StagedCache`](crate::StagedCache) of `problem`): a **phase 0** first runs one
    /// [`BeamSearch`] per base policy of `problem` ([`Tail::Both`], started from the best of
    /// `starts`), sharing `beam_fraction` of the budget less the polish reserve; each is as
    /// wide as its share allows ([`BeamSearch::width_for`], at most `beam_max_width`). The
    /// beams' points join the phase-1 runs (method `beam`, start `beam:POLICY`) as candidates
    /// for the iterated-local-search chains and the polish; their work is charged in
    /// evaluation equivalents. `f` and `problem` must be the same objective.
    ///
    /// # Errors
    /// As [`Portfolio::minimize`]; a `beam_fraction` outside `[0, 1]`.
    pub fn minimize_sequential<F, P>(
        &self,
        f: F,
        problem: &P,
        starts: &[Start],
        bounds: &Bounds,
    ) -> Result<PortfolioResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
        P: Sequential,
        P::Checkpoint: Sync,
    {
        self.sequential(&f, None, problem, starts, bounds)
    }

    /// [`Portfolio::minimize_sequential`] with a **bounded evaluation** `below(x, bound)` of
    /// the same objective: the cost of `x` if it is below `bound`, otherwise any value
    /// `>= bound` (for instance [`StagedCache::cost_below`](crate::StagedCache::cost_below),
    /// which stops simulating once [`Staged::lower_bound`](crate::Staged::lower_bound)
    /// reaches the bound). It is used where a phase only compares trial points with a bound:
    /// the iterated-local-search chains' descents (against the current cost) and the polish
    /// (against the point being polished), so a rejected trial costs less. Every decision,
    /// count, trace and the result are those of `minimize_sequential(f, ..)`; only the work
    /// differs.
    ///
    /// # Errors
    /// As [`Portfolio::minimize_sequential`].
    pub fn minimize_sequential_bounded<F, B, P>(
        &self,
        f: F,
        below: B,
        problem: &P,
        starts: &[Start],
        bounds: &Bounds,
    ) -> Result<PortfolioResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
        B: Fn(&[f64], f64) -> f64 + Sync,
        P: Sequential,
        P::Checkpoint: Sync,
    {
        self.sequential(&f, Some(&below), problem, starts, bounds)
    }

    fn sequential<'a, F, P>(
        &self,
        f: &'a F,
        below: Option<&'a Below<'a>>,
        problem: &P,
        starts: &[Start],
        bounds: &Bounds,
    ) -> Result<PortfolioResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
        P: Sequential,
        P::Checkpoint: Sync,
    {
        let both = self.beam_fraction + self.state_beam_fraction;
        if self.state_beam_fraction < 0.0 || !(0.0..=1.0).contains(&both) {
            return Err(Error::invalid(
                "state_beam_fraction",
                self.state_beam_fraction,
                "must be >= 0, with beam_fraction + state_beam_fraction <= 1",
            ));
        }
        if !(0.0..=1.0).contains(&self.beam_fraction) {
            return Err(Error::invalid(
                "beam_fraction",
                self.beam_fraction,
                "must lie in [0, 1]",
            ));
        }
        if let Some(s) = self
            .state_beam_scales
            .iter()
            .find(|s| !(s.is_finite() && **s > 0.0))
        {
            return Err(Error::invalid(
                "state_beam_scales",
                s,
                "every cell scale must be finite and > 0",
            ));
        }
        // The members' lists: empty, or one entry per cell scale.
        let scales = self.state_beam_scales.len();
        for (field, len, what) in [
            (
                "state_beam_horizons",
                self.state_beam_horizons.len(),
                "horizons",
            ),
            (
                "state_beam_jitters",
                self.state_beam_jitters.len(),
                "jitters",
            ),
        ] {
            if len != 0 && len != scales {
                return Err(Error::invalid(
                    field,
                    format!("{len} {what}"),
                    format!("needs one per cell scale of state_beam_scales ({scales})"),
                ));
            }
        }
        if let Some(h) = self
            .state_beam_horizons
            .iter()
            .find(|h| !(h.is_finite() && **h >= 0.0))
        {
            return Err(Error::invalid(
                "state_beam_horizons",
                h,
                "every horizon must be finite and >= 0 (0: the partial cost)",
            ));
        }
        let beams = |grid: &Grid, budget: usize, xs: &[Vec<f64>]| -> Vec<RunOut> {
            let np = problem.policies();
            let share = budget / np.max(1);
            if share <= xs.len() + 2 || problem.stages() != grid.dim() {
                return Vec::new();
            }
            let width = BeamSearch::width_for(grid, share, Tail::Both, self.beam_max_width.max(1));
            (0..np)
                .filter_map(|pol| {
                    let b = BeamSearch {
                        width,
                        tail: Tail::Both,
                        max_evals: share,
                        policy: pol,
                        parallel: self.parallel,
                    };
                    let r = b.minimize(problem, grid, xs).ok()?;
                    let idx = grid.nearest(&r.x);
                    Some(RunOut {
                        run: PortfolioRun {
                            method: "beam",
                            start: format!("beam:{pol}"),
                            x: grid.real(&idx),
                            f: r.f,
                            evaluations: r.evaluations,
                        },
                        idx,
                        trace: r.trace,
                    })
                })
                .collect()
        };
        // The state beam's share of phase 0, from the starts and the beams' points.
        let phase0 = |grid: &Grid, budget: usize, xs: &[Vec<f64>]| -> Vec<RunOut> {
            let sb = if both > 0.0 {
                (budget as f64 * self.state_beam_fraction / both) as usize
            } else {
                0
            };
            let mut out = beams(grid, budget - sb, xs);
            if sb == 0 || problem.features() == 0 || problem.stages() != grid.dim() {
                return out;
            }
            let mut from = xs.to_vec();
            from.extend(out.iter().map(|r| r.run.x.clone()));
            let one = [self.state_beam.cell_scale];
            let scales: &[f64] = if self.state_beam_scales.is_empty() {
                &one
            } else {
                &self.state_beam_scales
            };
            let per = sb / scales.len();
            for (k, &scale) in scales.iter().enumerate() {
                let mut run = StateBeam {
                    max_evals: per.max(1),
                    cell_scale: scale,
                    parallel: self.parallel,
                    ..self.state_beam.clone()
                };
                if let Some(&h) = self.state_beam_horizons.get(k) {
                    run = run.with_look_ahead(h);
                }
                if let Some(&j) = self.state_beam_jitters.get(k) {
                    run.cell_jitter = j;
                }
                if let Ok(r) = run.minimize(problem, grid, &from) {
                    let idx = grid.nearest(&r.x);
                    out.push(RunOut {
                        run: PortfolioRun {
                            method: "state-beam",
                            start: if scales.len() == 1 {
                                "state-beam".into()
                            } else {
                                format!("state-beam:{k}")
                            },
                            x: grid.real(&idx),
                            f: r.f,
                            evaluations: r.evaluations,
                        },
                        idx,
                        trace: r.trace,
                    });
                }
            }
            out
        };
        self.run(f, below, starts, bounds, Some(&phase0))
    }

    fn run<'a, F>(
        &self,
        f: &'a F,
        below: Option<&'a Below<'a>>,
        starts: &[Start],
        bounds: &Bounds,
        phase0: Option<&Phase0<'_>>,
    ) -> Result<PortfolioResult, Error>
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        if self.max_evals == 0 {
            return Err(Error::invalid("max_evals", 0, "the budget must be >= 1"));
        }
        self.ils.check()?;
        if !(0.0..=1.0).contains(&self.phase1_fraction) {
            return Err(Error::invalid(
                "phase1_fraction",
                self.phase1_fraction,
                "must lie in [0, 1]",
            ));
        }
        if !(self.race_fraction >= 0.0 && self.race_fraction * self.ils_chains.max(1) as f64 <= 1.0)
        {
            return Err(Error::invalid(
                "race_fraction",
                self.race_fraction,
                format!(
                    "must lie in [0, 1/ils_chains] = [0, {}]",
                    1.0 / self.ils_chains.max(1) as f64
                ),
            ));
        }
        if !(0.0..=1.0).contains(&self.basin_stall) {
            return Err(Error::invalid(
                "basin_stall",
                self.basin_stall,
                "must lie in [0, 1]",
            ));
        }
        if !(0.0..=1.0).contains(&self.relink_fraction) {
            return Err(Error::invalid(
                "relink_fraction",
                self.relink_fraction,
                "must lie in [0, 1]",
            ));
        }
        let grid = Grid::new(bounds, self.lattice)?;
        let k = self.hj_initial_step / self.lattice;
        if !(k >= 1.0 && (k - k.round()).abs() < 1e-9) {
            return Err(Error::invalid(
                "hj_initial_step",
                self.hj_initial_step,
                format!(
                    "must be a positive multiple of the spacing {}",
                    self.lattice
                ),
            ));
        }
        for (i, s) in starts.iter().enumerate() {
            check_dim(&s.x, &grid).map_err(|e| match e {
                Error::InvalidSetting { value, reason, .. } => {
                    Error::invalid(format!("starts[{i}] ({})", s.label), value, reason)
                }
            })?;
        }
        let n = grid.dim();
        let tasks1 = starts.len() + self.random_starts + self.cma_runs;
        if tasks1 == 0 {
            return Err(Error::invalid(
                "starts",
                "[]",
                "give a start point, a random start or a CMA-ES run",
            ));
        }
        if tasks1 > self.max_evals {
            return Err(Error::invalid(
                "max_evals",
                self.max_evals,
                format!(
                    "the budget must cover one evaluation per phase-1 run: {} starts + {} \
                     random starts + {} CMA-ES runs = {tasks1}",
                    starts.len(),
                    self.random_starts,
                    self.cma_runs
                ),
            ));
        }
        let hood = polish_neighbourhood(n) + polish_wide_singles(&grid);
        let reserve = ((self.polish_reserve * hood as f64) as usize).min(self.max_evals / 3);
        // Phase 0: the beams (sequential problems only).
        let out0: Vec<RunOut> = match phase0 {
            Some(p0) => {
                let share = (self.beam_fraction + self.state_beam_fraction).min(1.0);
                // Phase 1 needs one evaluation per run after phase 0 (a bound that only
                // small budgets reach).
                let b = (((self.max_evals - reserve) as f64 * share) as usize)
                    .min(self.max_evals.saturating_sub(reserve + tasks1));
                let xs: Vec<Vec<f64>> = starts.iter().map(|s| s.x.clone()).collect();
                p0(&grid, b, &xs)
            }
            None => Vec::new(),
        };
        let used0: usize = out0.iter().map(|r| r.run.evaluations).sum();
        let phase1 =
            (self.max_evals.saturating_sub(reserve + used0) as f64 * self.phase1_fraction) as usize;
        let share = (phase1 / tasks1).max(1);
        let hj = HookeJeeves {
            initial_step: self.hj_initial_step,
            lattice: Some(self.lattice),
            max_evals: usize::MAX,
            parallel: self.parallel,
            ..HookeJeeves::default()
        };
        let grid = &grid;
        // Phase 1.
        let out1: Vec<RunOut> = (0..tasks1)
            .into_par_iter()
            .map(|t| {
                let mut rng = Rng::for_task(self.seed, t as u64);
                let mut ev = Evaluator::new(f, share, self.parallel, true);
                if t < starts.len() + self.random_starts {
                    let (label, x0) = if t < starts.len() {
                        (starts[t].label.clone(), grid.nearest(&starts[t].x))
                    } else {
                        let x: Vec<i64> =
                            (0..n).map(|i| rng.int_in(grid.lo[i], grid.hi[i])).collect();
                        (format!("random:{}", t - starts.len()), x)
                    };
                    hj.lattice_in(&mut ev, grid, x0);
                    finish_run("hooke-jeeves", label, &ev, grid)
                } else {
                    let c = t - starts.len() - self.random_starts;
                    let cma = CmaEs {
                        max_evals: share,
                        seed: rng.next_u64(),
                        parallel: self.parallel,
                        ..CmaEs::default()
                    };
                    match cma.minimize_lattice(f, None, grid) {
                        Ok(r) => RunOut {
                            idx: grid.nearest(&r.result.x),
                            run: PortfolioRun {
                                method: "cma-es",
                                start: format!("cma:{c}"),
                                x: r.result.x,
                                f: r.result.f,
                                evaluations: r.result.evaluations,
                            },
                            trace: r.trace,
                        },
                        // Settings are valid by construction; keep the run empty otherwise.
                        Err(_) => finish_run("cma-es", format!("cma:{c}"), &ev, grid),
                    }
                }
            })
            .collect();
        let mut out1 = out1;
        out1.splice(0..0, out0);
        let used1: usize = out1.iter().map(|r| r.run.evaluations).sum();
        // Phase 2: ILS chains from the best distinct phase-1 points, by successive halving:
        // each round gets an equal share of the budget, split among the chains still running,
        // and the better half of them (ties by chain order) goes on to the next round.
        let mut order: Vec<usize> = (0..out1.len()).collect();
        order.sort_by(|&a, &b| out1[a].run.f.total_cmp(&out1[b].run.f).then(a.cmp(&b)));
        let mut seeds: Vec<usize> = Vec::new();
        for &i in &order {
            if seeds.len() >= self.ils_chains {
                break;
            }
            if out1[i].run.f.is_finite() && seeds.iter().all(|&j| out1[j].idx != out1[i].idx) {
                seeds.push(i);
            }
        }
        let mut chains: Vec<Chain<'_, F>> = seeds
            .iter()
            .enumerate()
            .map(|(c, &i)| {
                let mut ch = Chain::new(
                    f,
                    below,
                    self.parallel,
                    Rng::for_task(self.seed, (tasks1 + c) as u64),
                    out1[i].idx.clone(),
                    Some(out1[i].run.f),
                );
                ch.elite = Elite::new(self.elite_size, (n / 6).max(2));
                for &j in &order {
                    ch.elite.offer(&out1[j].idx, out1[j].run.f);
                }
                ch
            })
            .collect();
        let left2 = self.max_evals.saturating_sub(used1 + reserve);
        // Basin switching: evaluations without a new best point after which a chain gives up.
        let stall = (left2 as f64 * self.basin_stall) as usize;
        for ch in &mut chains {
            ch.give_up = stall;
        }
        let mut alive: Vec<usize> = (0..chains.len()).collect();
        let mut rounds = 1;
        while (1usize << (rounds - 1)) < chains.len() {
            rounds += 1;
        }
        let mut spent2 = 0usize;
        if self.race_fraction > 0.0 && chains.len() > 1 {
            // The race: every chain one short leg, then the leader alone.
            let leg = (left2 as f64 * self.race_fraction) as usize;
            chains
                .par_iter_mut()
                .for_each(|ch| self.advance_chain(ch, grid, leg));
            spent2 = chains.iter().map(|c| c.ev.evals).sum();
            alive.sort_by(|&a, &b| chains[a].fb.total_cmp(&chains[b].fb).then(a.cmp(&b)));
            alive.truncate(1);
            let w = alive[0];
            let rest = left2.saturating_sub(spent2);
            self.advance_chain(&mut chains[w], grid, rest);
            // What the leader spent (less than `rest` when it gave its basin up): basin
            // switching below has only what is left after it.
            spent2 = chains.iter().map(|c| c.ev.evals).sum();
            rounds = 0;
        }
        for r in 0..rounds {
            if alive.is_empty() {
                break;
            }
            let round = (left2 - spent2) / (rounds - r);
            let share = round / alive.len();
            if share == 0 {
                break;
            }
            chains
                .par_iter_mut()
                .enumerate()
                .filter(|(c, _)| alive.contains(c))
                .for_each(|(_, ch)| self.advance_chain(ch, grid, share));
            spent2 = chains.iter().map(|c| c.ev.evals).sum();
            alive.sort_by(|&a, &b| chains[a].fb.total_cmp(&chains[b].fb).then(a.cmp(&b)));
            alive.truncate(alive.len().div_ceil(2));
            alive.sort_unstable();
        }
        // Basin switching: while the last chain gave its basin up and enough budget is left,
        // the best loser of the race (or of the halving rounds) goes on, or when none is
        // left a new chain from the next best distinct point not yet chained.
        let mut winner = alive.first().copied();
        if stall > 0 {
            // The chains that lost the race or a halving round (and had not given up), best
            // first: each has spent at least a leg in its basin, so when the leader gives its
            // basin up the best of them goes on before a chain opens a new one.
            let mut losers: Vec<usize> = (0..chains.len())
                .filter(|c| !alive.contains(c) && !chains[*c].gave_up)
                .collect();
            losers.sort_by(|&a, &b| chains[a].fb.total_cmp(&chains[b].fb).then(a.cmp(&b)));
            let mut last = winner;
            while let Some(c) = last {
                let left = left2.saturating_sub(spent2);
                if !chains[c].gave_up {
                    break;
                }
                if left >= stall && !losers.is_empty() {
                    let k = losers.remove(0);
                    let ch = &mut chains[k];
                    // A fresh allowance of `left` (nothing of its last leg carries over).
                    ch.ev.max_evals = ch.ev.evals;
                    ch.best_at = ch.ev.evals;
                    self.advance_chain(ch, grid, left);
                    spent2 = chains.iter().map(|c| c.ev.evals).sum();
                    last = Some(k);
                    continue;
                }
                let next = order.iter().copied().find(|&i| {
                    out1[i].run.f.is_finite()
                        && !seeds.contains(&i)
                        && chains.iter().all(|ch| ch.xb != out1[i].idx)
                        && seeds.iter().all(|&j| out1[j].idx != out1[i].idx)
                });
                let (Some(i), true) = (next, left >= stall) else {
                    // No basin left to try, or too little budget for one: the last chain
                    // goes on with the rest.
                    let ch = &mut chains[c];
                    ch.give_up = 0;
                    ch.gave_up = false;
                    self.advance_chain(ch, grid, left);
                    break;
                };
                seeds.push(i);
                let mut ch = Chain::new(
                    f,
                    below,
                    self.parallel,
                    Rng::for_task(self.seed, (tasks1 + chains.len()) as u64),
                    out1[i].idx.clone(),
                    Some(out1[i].run.f),
                );
                ch.give_up = stall;
                self.advance_chain(&mut ch, grid, left);
                chains.push(ch);
                spent2 = chains.iter().map(|c| c.ev.evals).sum();
                last = Some(chains.len() - 1);
            }
            // The best chain goes on after the polish.
            winner = (0..chains.len())
                .min_by(|&a, &b| chains[a].fb.total_cmp(&chains[b].fb).then(a.cmp(&b)));
        }
        // Phase 3: polish the best point; while the budget allows another polish after it,
        // the best chain goes on from the polished point, and a better point is polished again.
        let best_of = |chains: &[Chain<'_, F>]| -> (usize, Vec<i64>, f64) {
            let mut b = (usize::MAX, Vec::new(), f64::INFINITY);
            for (i, r) in out1.iter().enumerate() {
                if r.run.f < b.2 || b.0 == usize::MAX {
                    b = (i, r.idx.clone(), r.run.f);
                }
            }
            for (c, ch) in chains.iter().enumerate() {
                if ch.fb < b.2 {
                    b = (out1.len() + c, ch.xb.clone(), ch.fb);
                }
            }
            b
        };
        let (mut best_run, mut px, mut pf) = best_of(&chains);
        let mut certified = false;
        let mut ppts: Vec<(usize, f64)> = Vec::new();
        let mut pevals = 0usize;
        loop {
            let used: usize = used1 + chains.iter().map(|c| c.ev.evals).sum::<usize>() + pevals;
            let left = self.max_evals.saturating_sub(used);
            if left == 0 {
                break;
            }
            let mut ev = Evaluator::new(f, left, self.parallel, true).with_below(below);
            let (x, fx, cert, _) = polish_in(&mut ev, grid, px.clone(), Some(pf));
            ppts.push((used, pf));
            for &(e, v) in &ev.trace {
                if v < pf {
                    ppts.push((used + e, v));
                }
            }
            if fx < pf {
                px = x;
                pf = fx;
            }
            certified = cert;
            pevals += ev.evals;
            let left = left - ev.evals;
            let Some(w) = winner else { break };
            if !cert || left < reserve + reserve / 4 {
                break;
            }
            chains[w].adopt(&px, pf);
            // A chain that gave its basin up gets a fresh allowance from the polished point.
            chains[w].best_at = chains[w].ev.evals;
            chains[w].gave_up = false;
            chains[w].advance(grid, &self.ils, left - reserve);
            if chains[w].fb < pf {
                px = chains[w].xb.clone();
                pf = chains[w].fb;
                best_run = out1.len() + w;
                certified = false;
            } else {
                break;
            }
        }
        let used2: usize = chains.iter().map(|c| c.ev.evals).sum();
        let out2: Vec<RunOut> = chains
            .iter()
            .enumerate()
            .map(|(c, ch)| RunOut {
                run: PortfolioRun {
                    method: "ils",
                    start: format!("best-{}", c + 1),
                    x: grid.real(&ch.xb),
                    f: ch.fb,
                    evaluations: ch.ev.evals,
                },
                idx: ch.xb.clone(),
                trace: ch.ev.trace.clone(),
            })
            .collect();
        let all: Vec<&RunOut> = out1.iter().chain(&out2).collect();
        if best_run == usize::MAX {
            best_run = 0;
        }
        let fbest = pf;
        let thresh = if fbest > 0.0 {
            fbest * 1.01
        } else {
            fbest + 0.01 * fbest.abs()
        };
        let runs_within_1pct = all.iter().filter(|r| r.run.f <= thresh).count();
        // Traces per method.
        let mut traces: Vec<MethodTrace> = Vec::new();
        let beams_used: usize = out1
            .iter()
            .filter(|r| r.run.method == "beam")
            .map(|r| r.run.evaluations)
            .sum();
        for (method, group, offset) in [
            ("beam", &out1, 0usize),
            ("state-beam", &out1, beams_used),
            ("hooke-jeeves", &out1, 0),
            ("cma-es", &out1, 0),
            ("ils", &out2, used1),
        ] {
            let mut pts = Vec::new();
            let mut spent = offset;
            let mut best = f64::INFINITY;
            for r in group.iter().filter(|r| r.run.method == method) {
                for &(e, v) in &r.trace {
                    if v < best {
                        best = v;
                        pts.push((spent + e, v));
                    }
                }
                spent += r.run.evaluations;
            }
            if !pts.is_empty() {
                pts.push((spent, best));
                traces.push(MethodTrace {
                    method,
                    points: pts,
                });
            }
        }
        let mut pts = Vec::new();
        let mut cur = f64::INFINITY;
        for &(e, v) in &ppts {
            if v < cur {
                cur = v;
                pts.push((e, v));
            }
        }
        pts.push((used1 + used2 + pevals, fbest));
        traces.push(MethodTrace {
            method: "polish",
            points: pts,
        });
        Ok(PortfolioResult {
            x: grid.real(&px),
            f: fbest,
            evaluations: used1 + used2 + pevals,
            certified,
            runs: all.iter().map(|r| r.run.clone()).collect(),
            best_run,
            runs_within_1pct,
            traces,
        })
    }
}

impl Portfolio {
    /// Advances `ch` by `evals`: one ILS advance, or with an elite pool `relink_rounds`
    /// pieces of ILS advance and relinking round.
    fn advance_chain<F>(&self, ch: &mut Chain<'_, F>, grid: &Grid, evals: usize)
    where
        F: Fn(&[f64]) -> f64 + Sync,
    {
        if self.elite_size == 0 || self.relink_rounds == 0 {
            ch.advance(grid, &self.ils, evals);
            return;
        }
        let r = self.relink_rounds;
        let mut given = 0usize;
        for k in 0..r {
            let piece = evals * (k + 1) / r - given;
            given += piece;
            let rl = (piece as f64 * self.relink_fraction) as usize;
            ch.advance(grid, &self.ils, piece - rl);
            ch.relink(grid, &self.ils, rl);
        }
    }
}

fn finish_run<F>(method: &'static str, start: String, ev: &Evaluator<'_, F>, grid: &Grid) -> RunOut
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let (x, f) = ev.best();
    let idx = if x.is_empty() {
        grid.lo.clone()
    } else {
        grid.nearest(x)
    };
    RunOut {
        run: PortfolioRun {
            method,
            start,
            x: grid.real(&idx),
            f,
            evaluations: ev.evals,
        },
        idx,
        trace: ev.trace.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::tests::{dp_optimum, Track, TARGET};
    use crate::Staged;

    fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(f)
    }

    #[test]
    fn a_dp_ensemble_and_a_race_keep_the_budget_and_the_thread_count_changes_nothing() {
        let b = Bounds::uniform(TARGET.len(), -3.0, 3.0).unwrap();
        let x0 = vec![1.0, 1.0, 0.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 2.0];
        let f0 = Track.cost_plain(&x0);
        let starts = [Start {
            label: "x0".into(),
            x: x0.clone(),
        }];
        let base = Portfolio {
            max_evals: 3_000,
            seed: 5,
            beam_fraction: 0.0,
            state_beam_fraction: 0.3,
            state_beam: StateBeam {
                cell_scale: 2.0,
                ..StateBeam::default()
            },
            ..Portfolio::default()
        };
        let f = |x: &[f64]| Track.cost_plain(x);
        let run = |pf: &Portfolio, threads| {
            in_pool(threads, || {
                pf.minimize_sequential(f, &Track, &starts, &b).unwrap()
            })
        };
        // A one-scale list is the single state beam at that scale, bit for bit.
        let one = run(&base, 1);
        let listed = Portfolio {
            state_beam_scales: vec![2.0],
            ..base.clone()
        };
        assert_eq!(run(&listed, 1), one);
        // A member's horizon is its ranking: 0 the partial cost (the default state beam's),
        // h > 0 the estimate over h stages, bit for bit as a state beam set that way.
        let partial = Portfolio {
            state_beam_scales: vec![2.0],
            state_beam_horizons: vec![0.0],
            ..base.clone()
        };
        assert_eq!(run(&partial, 1), one);
        let estimate = Portfolio {
            state_beam: StateBeam {
                ranking: crate::Ranking::Estimate,
                horizon: Some(1.5),
                ..base.state_beam.clone()
            },
            ..base.clone()
        };
        let member = Portfolio {
            state_beam_scales: vec![2.0],
            state_beam_horizons: vec![1.5],
            ..base.clone()
        };
        assert_eq!(run(&member, 1), run(&estimate, 1));
        // A member's jitter is its cell grid's shift, bit for bit as a state beam set that way.
        let shifted = Portfolio {
            state_beam: StateBeam {
                cell_jitter: 7,
                ..base.state_beam.clone()
            },
            ..base.clone()
        };
        let jittered = Portfolio {
            state_beam_scales: vec![2.0],
            state_beam_jitters: vec![7],
            ..base.clone()
        };
        assert_eq!(run(&jittered, 1), run(&shifted, 1));
        let hood =
            polish_neighbourhood(TARGET.len()) + polish_wide_singles(&Grid::new(&b, 1.0).unwrap());
        let reserve = ((base.polish_reserve * hood as f64) as usize).min(base.max_evals / 3);
        let share = ((base.max_evals - reserve) as f64 * 0.3) as usize;
        for (scales, chains, race, stall) in [
            (vec![1.0, 2.0, 3.0], 1, 0.0, 0.0),
            (vec![1.5, 3.0], 3, 0.0, 0.0),
            (vec![1.0, 2.0, 3.0], 3, 0.1, 0.0),
            (vec![], 2, 0.2, 0.0),
            (vec![1.0, 2.0, 3.0], 1, 0.0, 0.05),
            (vec![1.0, 2.0, 3.0], 2, 0.0, 0.05),
            // A race whose leader gives its basin up: the next chain gets only what the
            // leader left (it used to get the leader's whole allowance again).
            (vec![1.0, 2.0, 3.0], 3, 0.1, 0.3),
        ] {
            let pf = Portfolio {
                state_beam_scales: scales.clone(),
                ils_chains: chains,
                race_fraction: race,
                basin_stall: stall,
                ..base.clone()
            };
            let r1 = run(&pf, 1);
            assert_eq!(run(&pf, 2), r1, "{scales:?} {chains} {race} {stall}");
            assert!(r1.evaluations <= pf.max_evals, "{}", r1.evaluations);
            // The chains keep to what phases 0 and 1 leave less the polish reserve.
            let by = |ils: bool| -> usize {
                r1.runs
                    .iter()
                    .filter(|r| (r.method == "ils") == ils)
                    .map(|r| r.evaluations)
                    .sum()
            };
            assert!(
                by(true) <= pf.max_evals - reserve - by(false),
                "{:?}",
                r1.runs
            );
            assert!(r1.f <= f0 && r1.f >= dp_optimum() - 1e-9);
            assert_eq!(r1.f, Track.cost_plain(&r1.x));
            let dps: Vec<&PortfolioRun> = r1
                .runs
                .iter()
                .filter(|r| r.method == "state-beam")
                .collect();
            assert_eq!(dps.len(), scales.len().max(1), "{:?}", r1.runs);
            let used: usize = dps.iter().map(|r| r.evaluations).sum();
            assert!(used <= share, "{used} > {share}");
            for (k, d) in dps.iter().enumerate() {
                assert!(d.f <= f0);
                assert_eq!(d.f, Track.cost_plain(&d.x));
                if scales.len() > 1 {
                    assert_eq!(d.start, format!("state-beam:{k}"));
                }
            }
            let chains_run = r1.runs.iter().filter(|r| r.method == "ils").count();
            if stall == 0.0 {
                assert_eq!(chains_run, chains);
            } else if race > 0.0 {
                // The leader gives its basin up to the best race loser, which goes on beyond
                // its leg.
                let evals: Vec<usize> = r1
                    .runs
                    .iter()
                    .filter(|r| r.method == "ils")
                    .map(|r| r.evaluations)
                    .collect();
                let leg = evals.iter().min().copied().unwrap_or(0);
                assert!(evals.iter().filter(|&&e| e > leg).count() >= 2, "{evals:?}");
            } else {
                // A chain that stalls gives its basin up to a chain from the next point.
                assert!(chains_run > chains, "{:?}", r1.runs);
            }
        }
        // The race: the leader goes on alone, so the other chains stop after one leg.
        let race = Portfolio {
            ils_chains: 3,
            race_fraction: 0.1,
            ..base.clone()
        };
        let r = run(&race, 1);
        let legs: Vec<usize> = r
            .runs
            .iter()
            .filter(|r| r.method == "ils")
            .map(|r| r.evaluations)
            .collect();
        assert_eq!(
            legs.iter()
                .filter(|&&e| e > legs.iter().min().copied().unwrap_or(0))
                .count(),
            1,
            "{legs:?}"
        );
        // Bad settings are refused.
        for bad in [
            Portfolio {
                state_beam_scales: vec![2.0, 0.0],
                ..base.clone()
            },
            Portfolio {
                state_beam_scales: vec![f64::NAN],
                ..base.clone()
            },
            Portfolio {
                state_beam_scales: vec![2.0, 3.0],
                state_beam_horizons: vec![1.0],
                ..base.clone()
            },
            Portfolio {
                state_beam_horizons: vec![1.0],
                ..base.clone()
            },
            Portfolio {
                state_beam_scales: vec![2.0],
                state_beam_horizons: vec![-1.0],
                ..base.clone()
            },
            Portfolio {
                state_beam_scales: vec![2.0],
                state_beam_horizons: vec![f64::INFINITY],
                ..base.clone()
            },
            Portfolio {
                state_beam_scales: vec![2.0, 3.0],
                state_beam_jitters: vec![1],
                ..base.clone()
            },
            Portfolio {
                ils_chains: 4,
                race_fraction: 0.3,
                ..base.clone()
            },
            Portfolio {
                race_fraction: -0.1,
                ..base.clone()
            },
            Portfolio {
                basin_stall: 1.5,
                ..base.clone()
            },
        ] {
            assert!(bad.minimize_sequential(f, &Track, &starts, &b).is_err());
        }
    }

    /// Small budgets: every phase-1 run gets its one evaluation and the total stays within the
    /// budget, with or without phase 0; fewer evaluations than phase-1 runs are refused.
    #[test]
    fn a_small_budget_is_kept_or_refused() {
        let b = Bounds::uniform(TARGET.len(), -3.0, 3.0).unwrap();
        let starts: Vec<Start> = (0..4)
            .map(|k| Start {
                label: format!("s{k}"),
                x: vec![k as f64 - 1.5; TARGET.len()],
            })
            .collect();
        let f = |x: &[f64]| Track.cost_plain(x);
        for (beam, sb) in [(0.0, 0.0), (0.5, 0.5), (0.0, 1.0)] {
            // 4 starts + 2 random starts + 1 CMA-ES run = 7 phase-1 runs.
            for max_evals in [7, 8, 12, 30, 100] {
                let pf = Portfolio {
                    max_evals,
                    seed: 2,
                    random_starts: 2,
                    cma_runs: 1,
                    beam_fraction: beam,
                    state_beam_fraction: sb,
                    state_beam: StateBeam {
                        cell_scale: 2.0,
                        ..StateBeam::default()
                    },
                    ..Portfolio::default()
                };
                let r = pf.minimize_sequential(f, &Track, &starts, &b).unwrap();
                assert!(r.evaluations <= max_evals, "{beam} {sb} {max_evals}: {r:?}");
                let spent: usize = r.runs.iter().map(|r| r.evaluations).sum();
                assert!(spent <= max_evals, "{beam} {sb} {max_evals}: {spent}");
                // Never worse than a start.
                let best_start = starts
                    .iter()
                    .map(|s| Track.cost_plain(&s.x))
                    .fold(f64::INFINITY, f64::min);
                assert!(r.f <= best_start);
                let short = Portfolio {
                    max_evals: 6,
                    ..pf.clone()
                };
                let e = short
                    .minimize_sequential(f, &Track, &starts, &b)
                    .unwrap_err()
                    .to_string();
                assert!(e.contains("max_evals") && e.contains("= 7"), "{e}");
                assert!(short.minimize(f, &starts, &b).is_err());
            }
        }
    }
}
