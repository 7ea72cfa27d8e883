//! Stage-wise beam search with rollouts for *sequential* lattice problems.
//!
//! A [`Sequential`] problem is a [`Staged`] objective (variable `k` acts from stage `k` on)
//! that also offers a **base policy**: a decision for stage `k` computed from the checkpoint
//! at the start of stage `k` (a feedback law, a greedy rule). [`BeamSearch`] fixes the
//! variables stage by stage. At stage `k` every prefix of the beam is extended by every lattice
//! value of `x[k]`; the extension costs one stage, because the checkpoint at the end of the
//! prefix is kept with it. Each extension is then **completed** to a full point by one or two
//! tails, and scored by the cost of the completed point:
//!
//! * the *policy* tail: stages `k+1..` decided by the base policy from the simulated state
//!   (a rollout in the sense of Bertsekas, Tsitsiklis & Wu 1997, "Rollout algorithms for
//!   combinatorial optimization", J. Heuristics 3);
//! * the *incumbent* tail: stages `k+1..` copied from the best complete point found so far
//!   (the "fortified" rollout that can never lose the incumbent).
//!
//! The `width` best extensions (by score, ties by generation order) form the next beam. Every
//! completed point is a candidate answer; the best is returned. With `width = 1` and the
//! policy tail this is the classical rollout algorithm, whose result is never worse than the
//! base policy alone (the policy's own point is completed at stage 0 and kept as incumbent).
//!
//! Work is counted in stages and reported in **evaluation equivalents**: simulated stages
//! divided by the number of stages, rounded up, so the budget compares with searches that
//! evaluate whole points. Candidates of a stage are evaluated concurrently and collected in
//! generation order; selection happens afterwards, so the result is bit-identical for any
//! number of threads.

use rayon::prelude::*;

use crate::eval::sanitize;
use crate::grid::Grid;
use crate::{Error, Staged};

/// A [`Staged`] objective with a base policy for rollouts.
pub trait Sequential: Staged {
    /// Number of base policies offered (>= 1; a [`Portfolio`](crate::Portfolio) runs one beam
    /// per policy). Default 1.
    fn policies(&self) -> usize {
        1
    }

    /// Base policy `policy`'s value of variable `k` (real units) given the checkpoint at the
    /// start of stage `k`. The search rounds it to the lattice and clamps it into the bounds,
    /// so any finite value is acceptable; a NaN maps to the lower bound.
    fn base_decision(&self, cp: &Self::Checkpoint, k: usize, policy: usize) -> f64;

    /// Number of state features offered to [`StateBeam`](crate::StateBeam) (0: none, the
    /// default; the state beam then refuses the problem).
    fn features(&self) -> usize {
        0
    }

    /// Writes the [`features`](Self::features) state features of the checkpoint `cp` (at a
    /// stage boundary) into `out`, each **in units of its cell**: two checkpoints of the same
    /// stage whose features floor to the same integers are taken to have the same future, and
    /// the state beam keeps only the cheaper. A non-finite feature drops the prefix. Default:
    /// nothing.
    fn state_features(&self, cp: &Self::Checkpoint, out: &mut [f64]) {
        let _ = (cp, out);
    }

    /// The cost accumulated up to the checkpoint `cp` (additive objectives: the finished cost
    /// of the prefix). Default: [`Staged::finish`] of `cp`.
    fn partial_cost(&self, cp: &Self::Checkpoint) -> f64 {
        self.finish(cp)
    }

    /// A cheap estimate of the cost still to come from the checkpoint `cp` (a heuristic, no
    /// simulation), for [`Ranking::Estimate`](crate::Ranking::Estimate). Default `0`.
    fn cost_to_go(&self, cp: &Self::Checkpoint) -> f64 {
        let _ = cp;
        0.0
    }

    /// [`cost_to_go`](Self::cost_to_go) over a horizon of `stages` stages (a positive real;
    /// [`StateBeam::horizon`](crate::StateBeam::horizon)), for problems whose estimate looks a
    /// given time ahead. Default: [`cost_to_go`](Self::cost_to_go), whatever the horizon.
    fn cost_to_go_over(&self, cp: &Self::Checkpoint, stages: f64) -> f64 {
        let _ = stages;
        self.cost_to_go(cp)
    }
}

/// How the beam's extensions are completed for scoring.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tail {
    /// The base policy decides the remaining stages.
    Policy,
    /// The remaining stages are copied from the incumbent (best complete point so far).
    Incumbent,
    /// Both; the extension's score is the better of the two completions.
    Both,
}

/// Stage-wise beam search with rollout completions (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamSearch {
    /// Prefixes kept per stage (>= 1). Default `8`.
    pub width: usize,
    /// Completion of the extensions. Default [`Tail::Both`].
    pub tail: Tail,
    /// Budget in evaluation equivalents (stages / number of stages). Default `10_000`. The
    /// search stops before a stage whose candidates would exceed it and returns the best
    /// complete point found so far (the start and the policy's own point are always evaluated,
    /// so at least two equivalents are used).
    pub max_evals: usize,
    /// Which of the problem's base policies completes the extensions. Default `0`.
    pub policy: usize,
    /// Evaluate each stage's candidates concurrently. Default `true`.
    pub parallel: bool,
}

impl Default for BeamSearch {
    fn default() -> Self {
        BeamSearch {
            width: 8,
            tail: Tail::Both,
            max_evals: 10_000,
            policy: 0,
            parallel: true,
        }
    }
}

/// Outcome of [`BeamSearch::minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct BeamResult {
    /// Best complete point (real units, on the lattice).
    pub x: Vec<f64>,
    /// Its cost (`+inf` if no completion was finite).
    pub f: f64,
    /// Evaluation equivalents used (`ceil(stages simulated / stages)`).
    pub evaluations: usize,
    /// Stages simulated.
    pub stages_simulated: u64,
    /// Stages fixed by the beam before it ended (the number of stages when it ran to the end).
    pub stages_fixed: usize,
    /// `(evaluation equivalents so far, best cost so far)` after every improvement.
    pub trace: Vec<(usize, f64)>,
}

struct Member<C> {
    prefix: Vec<i64>,
    cp: C,
}

struct Cand<C> {
    /// Index of the beam member extended.
    parent: usize,
    value: i64,
    /// Checkpoint after stage k.
    cp: Option<C>,
    score: f64,
    /// The completed point achieving `score`.
    full: Vec<i64>,
    stages: u64,
}

impl BeamSearch {
    /// Evaluation equivalents a run of width `width` with tail `tail` needs on `grid` (an upper
    /// bound: every stage's extensions and completions, the start and the policy's point).
    pub fn cost_estimate(grid: &Grid, width: usize, tail: Tail) -> usize {
        let n = grid.dim();
        if n == 0 {
            return 2;
        }
        let tails: u64 = if tail == Tail::Both { 2 } else { 1 };
        let mut stages = 2 * n as u64;
        let mut w = 1u64;
        for k in 0..n {
            let vals = grid.span(k) as u64;
            stages += w * vals * (1 + tails * (n - k - 1) as u64);
            w = (w * vals).min(width as u64);
        }
        stages.div_ceil(n as u64) as usize
    }

    /// The widest beam (at most `max_width`, at least 1) whose
    /// [`cost_estimate`](Self::cost_estimate) fits `budget`.
    pub fn width_for(grid: &Grid, budget: usize, tail: Tail, max_width: usize) -> usize {
        let mut w = 1;
        while w < max_width && Self::cost_estimate(grid, w + 1, tail) <= budget {
            w += 1;
        }
        w
    }

    /// Minimises `problem` over the lattice `grid` (one variable per stage). The best of the
    /// `starts` (real units, rounded to the lattice; each evaluated and counted) is the first
    /// incumbent.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a zero width or budget, a policy the problem does not
    /// have, or a grid or start whose dimension is not the problem's number of stages.
    pub fn minimize<P: Sequential>(
        &self,
        problem: &P,
        grid: &Grid,
        starts: &[Vec<f64>],
    ) -> Result<BeamResult, Error>
    where
        P::Checkpoint: Sync,
    {
        if self.width == 0 {
            return Err(Error::invalid("width", 0, "the beam must keep >= 1 prefix"));
        }
        if self.max_evals == 0 {
            return Err(Error::invalid("max_evals", 0, "the budget must be >= 1"));
        }
        if self.policy >= problem.policies() {
            return Err(Error::invalid(
                "policy",
                self.policy,
                format!("the problem has {} base policies", problem.policies()),
            ));
        }
        let n = problem.stages();
        check_stages(n, grid, starts)?;
        let budget = self.max_evals as u64 * n.max(1) as u64;
        let mut spent: u64 = 0;
        let equiv = |s: u64| s.div_ceil(n.max(1) as u64) as usize;
        let mut best: Option<(Vec<i64>, f64)> = None;
        let mut trace = Vec::new();
        let mut offer = |best: &mut Option<(Vec<i64>, f64)>, x: &[i64], f: f64, spent: u64| {
            if best.as_ref().is_none_or(|(_, bf)| f < *bf) {
                *best = Some((x.to_vec(), f));
                trace.push((equiv(spent), f));
            }
        };
        // The incumbent and the policy's own point.
        for x in starts {
            let xi = grid.nearest(x);
            let (f, s) = complete(problem, grid, &problem.initial(), &xi, 0);
            spent += s;
            offer(&mut best, &xi, f, spent);
        }
        if self.tail != Tail::Incumbent || best.is_none() {
            let (f, s, full) = rollout(problem, grid, problem.initial(), vec![], 0, self.policy);
            spent += s;
            offer(&mut best, &full, f, spent);
        }
        if n == 0 {
            let (x, f) = best.unwrap_or((Vec::new(), f64::INFINITY));
            return Ok(BeamResult {
                x: grid.real(&x),
                f,
                evaluations: equiv(spent),
                stages_simulated: spent,
                stages_fixed: 0,
                trace,
            });
        }
        let mut beam = vec![Member {
            prefix: Vec::new(),
            cp: problem.initial(),
        }];
        let mut fixed = 0;
        for k in 0..n {
            let tails = if self.tail == Tail::Both { 2 } else { 1 };
            let vals = grid.span(k) as u64;
            // Upper bound on this stage's work: one stage per extension, then the tails.
            let need = beam.len() as u64 * vals * (1 + tails * (n - k - 1) as u64);
            if spent + need > budget {
                break;
            }
            let inc: Vec<i64> = best.as_ref().map(|(x, _)| x.clone()).unwrap_or_default();
            let jobs: Vec<(usize, i64)> = (0..beam.len())
                .flat_map(|b| (grid.lo[k]..=grid.hi[k]).map(move |v| (b, v)))
                .collect();
            let run = |&(b, v): &(usize, i64)| -> Cand<P::Checkpoint> {
                let m = &beam[b];
                let mut prefix = m.prefix.clone();
                prefix.push(v);
                let mut x = grid.real(&prefix);
                x.resize(n, 0.0);
                let mut cp = m.cp.clone();
                let ok = problem.advance(&mut cp, k, &x);
                let mut c = Cand {
                    parent: b,
                    value: v,
                    cp: None,
                    score: f64::INFINITY,
                    full: Vec::new(),
                    stages: 1,
                };
                if !ok {
                    return c;
                }
                if matches!(self.tail, Tail::Policy | Tail::Both) {
                    let (f, s, full) = rollout(
                        problem,
                        grid,
                        cp.clone(),
                        prefix.clone(),
                        k + 1,
                        self.policy,
                    );
                    c.stages += s;
                    c.score = f;
                    c.full = full;
                }
                if matches!(self.tail, Tail::Incumbent | Tail::Both) && inc.len() == n {
                    let mut full = prefix.clone();
                    full.extend_from_slice(&inc[k + 1..]);
                    let (f, s) = complete(problem, grid, &cp, &full, k + 1);
                    c.stages += s;
                    if f < c.score || c.full.is_empty() {
                        c.score = f;
                        c.full = full;
                    }
                }
                c.cp = Some(cp);
                c
            };
            let cands: Vec<Cand<P::Checkpoint>> = if self.parallel && jobs.len() > 1 {
                jobs.par_iter().map(run).collect()
            } else {
                jobs.iter().map(run).collect()
            };
            for c in &cands {
                spent += c.stages;
                if !c.full.is_empty() {
                    offer(&mut best, &c.full, c.score, spent);
                }
            }
            let mut order: Vec<usize> = (0..cands.len())
                .filter(|&i| cands[i].cp.is_some())
                .collect();
            order.sort_by(|&a, &b| cands[a].score.total_cmp(&cands[b].score).then(a.cmp(&b)));
            order.truncate(self.width);
            if order.is_empty() {
                break;
            }
            let mut cands: Vec<Option<Cand<P::Checkpoint>>> = cands.into_iter().map(Some).collect();
            beam = order
                .iter()
                .map(|&i| {
                    let c = cands[i].take().expect("each candidate is taken once");
                    let mut prefix = beam[c.parent].prefix.clone();
                    prefix.push(c.value);
                    Member {
                        prefix,
                        cp: c.cp.expect("filtered on a checkpoint"),
                    }
                })
                .collect();
            fixed = k + 1;
        }
        let (x, f) = best.unwrap_or_else(|| (grid.lo.clone(), f64::INFINITY));
        Ok(BeamResult {
            x: grid.real(&x),
            f,
            evaluations: equiv(spent),
            stages_simulated: spent,
            stages_fixed: fixed,
            trace,
        })
    }
}

/// The lattice and every start have one variable per stage of a problem with `n` stages.
pub(crate) fn check_stages(n: usize, grid: &Grid, starts: &[Vec<f64>]) -> Result<(), Error> {
    if grid.dim() != n {
        return Err(Error::invalid(
            "grid",
            format!("{} variables", grid.dim()),
            format!("the problem has {n} stages"),
        ));
    }
    for (i, x) in starts.iter().enumerate() {
        if x.len() != n {
            return Err(Error::invalid(
                format!("starts[{i}]"),
                format!("{} variables", x.len()),
                format!("the problem has {n} stages"),
            ));
        }
    }
    Ok(())
}

/// Completes `prefix` (stages `..k` simulated into `cp`) by the base policy; returns the cost,
/// the stages simulated and the full point.
fn rollout<P: Sequential>(
    problem: &P,
    grid: &Grid,
    mut cp: P::Checkpoint,
    mut prefix: Vec<i64>,
    k: usize,
    policy: usize,
) -> (f64, u64, Vec<i64>) {
    let n = problem.stages();
    let mut x = grid.real(&prefix);
    x.resize(n, 0.0);
    let mut stages = 0;
    for j in k..n {
        let d = problem.base_decision(&cp, j, policy);
        let v = grid.clamp_index(j, d / grid.spacing);
        prefix.push(v);
        x[j] = v as f64 * grid.spacing;
        stages += 1;
        if !problem.advance(&mut cp, j, &x) {
            prefix.extend(grid.lo[j + 1..].iter().copied());
            return (f64::INFINITY, stages, prefix);
        }
    }
    (sanitize(problem.finish(&cp)), stages, prefix)
}

/// The cost of the full point `full` resumed from `cp` at stage `k` (stages `k..`).
fn complete<P: Sequential>(
    problem: &P,
    grid: &Grid,
    cp: &P::Checkpoint,
    full: &[i64],
    k: usize,
) -> (f64, u64) {
    let x = grid.real(full);
    let mut cp = cp.clone();
    let mut stages = 0;
    for j in k..problem.stages() {
        stages += 1;
        if !problem.advance(&mut cp, j, &x) {
            return (f64::INFINITY, stages);
        }
    }
    (sanitize(problem.finish(&cp)), stages)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::Bounds;

    /// A discrete double integrator tracking a target path: state (position, velocity), the
    /// control is an acceleration held over a stage; cost = Σ (pos − target)² + tiny effort.
    pub(crate) struct Track;
    pub(crate) const TARGET: [f64; 10] = [0.0, 1.0, 3.0, 4.0, 4.0, 3.0, 1.0, 0.0, 0.0, 2.0];
    impl Staged for Track {
        type Checkpoint = (f64, f64, f64);
        fn stages(&self) -> usize {
            TARGET.len()
        }
        fn initial(&self) -> (f64, f64, f64) {
            (0.0, 0.0, 0.0)
        }
        fn advance(&self, cp: &mut (f64, f64, f64), k: usize, x: &[f64]) -> bool {
            cp.1 += x[k];
            cp.0 += cp.1;
            cp.2 += (cp.0 - TARGET[k]).powi(2);
            true
        }
        fn finish(&self, cp: &(f64, f64, f64)) -> f64 {
            cp.2
        }
    }
    impl Sequential for Track {
        /// A PD law toward the next target point.
        fn base_decision(&self, cp: &(f64, f64, f64), k: usize, _policy: usize) -> f64 {
            0.5 * (TARGET[k] - cp.0) - 0.7 * cp.1
        }

        /// Position and velocity: integral on the integer lattice, so cells of 1 merge only
        /// equal states (exact dominance).
        fn features(&self) -> usize {
            2
        }

        fn state_features(&self, cp: &(f64, f64, f64), out: &mut [f64]) {
            out[0] = cp.0;
            out[1] = cp.1;
        }

        /// A horizon-scaled speed penalty (`stages` × velocity²), to exercise
        /// [`StateBeam::horizon`](crate::StateBeam::horizon).
        fn cost_to_go_over(&self, cp: &(f64, f64, f64), stages: f64) -> f64 {
            stages * cp.1 * cp.1
        }
    }

    pub(crate) fn grid() -> Grid {
        Grid::new(&Bounds::uniform(TARGET.len(), -3.0, 3.0).unwrap(), 1.0).unwrap()
    }

    /// Exhaustive optimum over the 7^10 lattice by dynamic programming on (pos, vel) integer
    /// states (positions and velocities stay integral).
    pub(crate) fn dp_optimum() -> f64 {
        use std::collections::HashMap;
        let mut layer: HashMap<(i64, i64), f64> = HashMap::new();
        layer.insert((0, 0), 0.0);
        for &t in &TARGET {
            let mut next: HashMap<(i64, i64), f64> = HashMap::new();
            for (&(p, v), &c) in &layer {
                for a in -3..=3 {
                    let nv = v + a;
                    let np = p + nv;
                    let nc = c + (np as f64 - t).powi(2);
                    let e = next.entry((np, nv)).or_insert(f64::INFINITY);
                    if nc < *e {
                        *e = nc;
                    }
                }
            }
            layer = next;
        }
        layer.values().copied().fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn rollout_beats_the_policy_and_a_wide_beam_finds_the_optimum() {
        let g = grid();
        let opt = dp_optimum();
        let policy = {
            let (f, _, _) = rollout(&Track, &g, Track.initial(), vec![], 0, 0);
            f
        };
        let r1 = BeamSearch {
            width: 1,
            tail: Tail::Policy,
            ..BeamSearch::default()
        }
        .minimize(&Track, &g, &[])
        .unwrap();
        assert!(r1.f <= policy, "{} > {policy}", r1.f);
        assert_eq!(r1.f, Track.cost_plain(&r1.x));
        let wide = BeamSearch {
            width: 64,
            ..BeamSearch::default()
        };
        let rw = wide.minimize(&Track, &g, &[]).unwrap();
        assert_eq!(rw.stages_fixed, TARGET.len());
        assert!(rw.f <= r1.f);
        assert!((rw.f - opt).abs() < 1e-9, "beam {} vs optimum {opt}", rw.f);
        assert_eq!(rw.f, Track.cost_plain(&rw.x));
        // Work accounting: every stage simulated is counted.
        assert!(rw.evaluations as u64 * TARGET.len() as u64 >= rw.stages_simulated);
        // Thread count does not matter.
        let seq = BeamSearch {
            parallel: false,
            ..wide.clone()
        }
        .minimize(&Track, &g, &[])
        .unwrap();
        assert_eq!(seq, rw);
    }

    #[test]
    fn incumbent_tail_never_loses_the_start_and_budget_is_kept() {
        let g = grid();
        let x0 = [1.0, 1.0, 0.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 2.0];
        let f0 = Track.cost_plain(&x0);
        let r = BeamSearch {
            width: 2,
            tail: Tail::Incumbent,
            ..BeamSearch::default()
        }
        .minimize(&Track, &g, &[x0.to_vec()])
        .unwrap();
        assert!(r.f <= f0);
        for budget in [1, 3, 20] {
            let r = BeamSearch {
                width: 4,
                max_evals: budget,
                ..BeamSearch::default()
            }
            .minimize(&Track, &g, &[x0.to_vec()])
            .unwrap();
            assert!(
                r.evaluations <= budget.max(2),
                "{budget}: {}",
                r.evaluations
            );
            assert!(r.f <= f0);
        }
        assert!(BeamSearch {
            width: 0,
            ..BeamSearch::default()
        }
        .minimize(&Track, &g, &[])
        .is_err());
        assert!(BeamSearch::default()
            .minimize(&Track, &g, &[vec![0.0; 3]])
            .is_err());
    }
}
