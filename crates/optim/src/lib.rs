//! # optim — deterministic, parallel direct-search optimisers
//!
//! Derivative-free minimisation of `f: Fn(&[f64]) -> f64 + Sync` over `R^n`
//! or a box, independent of any ship code:
//!
//! * [`HookeJeeves`] — Hooke–Jeeves pattern search (1961) whose exploratory
//!   points are evaluated concurrently with rayon, with an exact integer
//!   **lattice mode** (e.g. rudder orders in multiples of 5° within ±35°);
//! * [`Powell`] — Powell's conjugate-direction method (1964, Numerical
//!   Recipes variant) with a bounded bracket + Brent line search;
//! * [`run_many`] / [`multi_start`] — independent runs in parallel, results
//!   in input order;
//! * global lattice searches: [`CmaEs`] (IPOP restarts, lattice-rounded),
//!   [`IteratedLocalSearch`], [`LatticePolish`] (all single and pair moves of
//!   ±1, ±2 spacings and every single move to another value: a local-optimality
//!   certificate) and the [`Portfolio`] that
//!   runs multi-start Hooke–Jeeves, CMA-ES and iterated local search under one
//!   evaluation budget and polishes the best point;
//! * [`BeamSearch`] — stage-wise beam search with rollout completions for [`Sequential`]
//!   problems (staged objectives with a base policy);
//! * [`StateBeam`] — state-bucketed beam search (approximate dynamic programming) for
//!   [`Sequential`] problems that offer state features: the cheapest prefix per state cell;
//! * [`StagedCache`] — prefix-state caching for objectives whose variable `k`
//!   acts from stage `k` on (costs bit-identical to the plain evaluation);
//! * [`rng::Rng`] — the seeded generator behind every random choice.
//!
//! The solvers never see a ship type: applications (the Bosporus passage in
//! the `passage` crate, the WOP planner) build their objectives on top.
//!
//! Every result is **bit-identical for any rayon thread count** (for a
//! deterministic objective): parallel evaluations only fill a vector in
//! index order, and all comparisons and reductions are done sequentially
//! afterwards with ties broken by index.
//!
//! A non-finite cost (NaN, ±inf) is treated as `+inf` — worse than any
//! finite cost — and counted in [`OptimResult::nonfinite_evaluations`].
//! Budgets ([`HookeJeeves::max_evals`], [`Powell::max_evals`]) count calls of
//! the objective and are never exceeded.
//!
//! ```
//! use optim::{Bounds, HookeJeeves};
//! let f = |x: &[f64]| (x[0] - 0.3).powi(2) + (x[1] + 2.0).powi(2);
//! let b = Bounds::new(vec![-1.0, -1.0], vec![1.0, 1.0])?;
//! let r = HookeJeeves::default().minimize(f, &[0.0, 0.0], Some(&b))?;
//! assert!((r.x[0] - 0.3).abs() < 1e-7 && r.x[1] == -1.0);
//! # Ok::<(), optim::Error>(())
//! ```
#![deny(missing_docs)]

mod beam;
mod bounds;
mod cmaes;
mod error;
mod eval;
mod grid;
mod hooke_jeeves;
pub mod linalg;
mod parallel;
mod portfolio;
mod powell;
mod result;
pub mod rng;
mod staged;
mod state_beam;
pub mod test_functions;

pub use beam::{BeamResult, BeamSearch, Sequential, Tail};
pub use bounds::Bounds;
pub use cmaes::{CmaEs, CmaResult};
pub use error::Error;
pub use grid::Grid;
pub use hooke_jeeves::{Exploration, HookeJeeves};
pub use parallel::{multi_start, run_many, Job, Method, Minimizer, MultiStartResult, OptimJob};
pub use portfolio::{
    polish_neighbourhood, polish_wide_singles, IlsSettings, IteratedLocalSearch, LatticePolish,
    MethodTrace, PolishResult, Portfolio, PortfolioResult, PortfolioRun, Start, POLISH_WIDE_MAX,
};
pub use powell::Powell;
pub use result::{HistoryEntry, OptimResult, Termination};
pub use staged::{CacheStats, Staged, StagedCache};
pub use state_beam::{Ranking, StateBeam, StateBeamResult};
