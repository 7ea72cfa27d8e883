//! Safe-transit envelope of a lane-keeping passage (seed 000's closing question): for which
//! wind, current and sea does the optimal rudder schedule keep the whole hull in the lane?
//!
//! An envelope file ([`file::EnvelopeFile`]) names a base passage scenario (ship, waterway,
//! passages, control, objective, optimiser) and the axes to sweep: ships, passages
//! (lane and direction), current speeds toward one direction, wind directions and a wind-speed
//! range whose step is the tolerance. The sea follows the wind by a [`waves::WaveRule`] and
//! comes from the wind direction.
//!
//! Every **point** is one full optimisation ([`passage::Scenario::run_case`]) whose outcome is
//! the best cost, whether the whole hull stays in the lane, the smallest margin of the hull
//! to the lane boundary and the largest rudder order used ([`PointResult`]).
//!
//! A **line** is one (ship, passage, current, wind direction): its boundary is the largest
//! wind of the grid `min, min + tol, …, max` at which the hull stays in the lane. In
//! `bisection` mode the boundary is found by bisection on the grid index (2 + ⌈log₂ N⌉ points
//! instead of N + 1), assuming that a stronger wind never makes the passage easier; `grid`
//! mode evaluates every grid point and reports where that assumption fails
//! ([`LineResult::monotone`]); `scan_kn` makes bisection scan upward in coarse steps to the
//! first out-of-lane wind before bisecting below it. Lines run in parallel with rayon; every point is a
//! deterministic seeded search, so results are bit-identical for any thread count.
//!
//! **Calm air** (a lowest grid wind of 0 kn with no waves, [`Envelope::calm_shared`]) is the
//! same problem for every wind direction: the dynamics skip the wind and wave forces when the
//! speed or height is zero, so the direction is never read. That point is optimised once per
//! (ship, passage, current) and reported on every direction's line (its copies differ only in
//! `wind_from_deg`); [`EnvelopeResult::shared_points`] counts the copies and
//! [`EnvelopeResult::objective_evaluations`] counts the shared search once.

pub mod file;
pub mod load;
pub mod plot;
pub mod waves;

use std::path::{Path, PathBuf};

use front::source::quoted;
use passage::{CaseDef, MethodKind, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};
use shipdyn::environment::Conditions;
use waterway::Pose;

use file::EnvelopeFile;
use waves::WaveRule;

/// Everything that can go wrong with an envelope; every message names the file and field.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EnvelopeError {
    /// An output file could not be written.
    #[error("{file}: {message}")]
    Io {
        /// File.
        file: String,
        /// OS message.
        message: String,
    },
    /// A value is out of range or inconsistent.
    #[error("{file}: invalid {field} = {value}: {reason}")]
    Invalid {
        /// File.
        file: String,
        /// Dotted field name.
        field: String,
        /// Offending value, as written (strings quoted).
        value: String,
        /// What was expected.
        reason: String,
        /// Names the value may have meant (for "did you mean").
        candidates: Vec<String>,
    },
    /// An error already placed in the file it is about (the base scenario, a ship file).
    #[error("{0}")]
    Located(front::Error),
    /// A point's search failed (boxed: the error stays small on the hot `Result`s).
    #[error("{0}")]
    Scenario(Box<ScenarioError>),
    /// A point's best cost is not a finite number (the ship left the model's range): the
    /// sweep failed, it is never reported as a result.
    #[error("point {point}: the best cost is {cost}, not a finite number: the run failed")]
    NotFinite {
        /// The point's case name.
        point: String,
        /// The cost.
        cost: f64,
    },
    /// Task outputs handed to [`Envelope::gather`] that are not the envelope's tasks.
    #[error("{0}")]
    Gather(String),
}

impl From<ScenarioError> for EnvelopeError {
    fn from(e: ScenarioError) -> Self {
        EnvelopeError::Scenario(Box::new(e))
    }
}

impl From<EnvelopeError> for front::Error {
    /// Input errors (exit 2, `InputError`) for what the user wrote, run failures (exit 1,
    /// `SimulationError`) for a point that failed or a file that could not be written.
    fn from(e: EnvelopeError) -> front::Error {
        match e {
            EnvelopeError::Located(e) => e,
            EnvelopeError::Invalid { .. } => front::Error::input(e.to_string()),
            EnvelopeError::Gather(m) => front::Error::input(m),
            // The boundary's own error, already classified.
            EnvelopeError::Scenario(s) => *s,
            other => front::Error::run(other.to_string()),
        }
    }
}

/// Highest wind speed an envelope may sweep \[kn\]: the boundary's range of every wind
/// (`front::conditions`).
pub const MAX_WIND_KN: f64 = front::conditions::MAX_WIND_KN;
/// Highest current \[kn\] (the boundary's range; the Bosporus surface current rarely
/// exceeds 7 kn).
pub const MAX_CURRENT_KN: f64 = front::conditions::MAX_CURRENT_KN;
/// Highest significant wave height \[m\] (the boundary's range).
pub const MAX_HS_M: f64 = front::conditions::MAX_WAVE_HS_M;
/// Most grid points on one line.
pub const MAX_GRID: usize = 10_001;

/// One swept ship: its name as written and the base scenario rebuilt around it.
#[derive(Debug, Clone)]
pub struct ShipAxis {
    /// Name or path as written in `axes.ships`.
    pub name: String,
    /// The base scenario with this ship.
    pub scenario: Scenario,
}

/// A validated envelope.
#[derive(Debug, Clone)]
pub struct Envelope {
    /// Where it came from.
    pub file: String,
    /// The raw file.
    pub raw: EnvelopeFile,
    /// Ships (each with its scenario).
    pub ships: Vec<ShipAxis>,
    /// Passage keys.
    pub passages: Vec<String>,
    /// Currents \[kn\].
    pub currents_kn: Vec<f64>,
    /// Current direction, toward \[deg\].
    pub current_to_deg: f64,
    /// Wind directions, from \[deg\].
    pub wind_from_deg: Vec<f64>,
    /// Wind grid \[kn\] (`min` to `max` by the tolerance; the last step may be shorter).
    pub wind_grid_kn: Vec<f64>,
    /// The sea.
    pub waves: WaveRule,
    /// Optimiser of every point.
    pub method: MethodKind,
    /// Rudder bound \[deg\].
    pub rudder_max_deg: f64,
    /// Bisection (`true`) or the full grid.
    pub bisection: bool,
    /// Tolerance of the boundary \[kn\].
    pub tolerance_kn: f64,
    /// Bisection: grid steps of the upward scan before bisecting (0: no scan).
    pub scan_steps: usize,
    /// Optimise a calm-air point once per (ship, passage, current) and report it on every
    /// wind direction's line (default `true`; `false` optimises it on every line, as before,
    /// with the same results bit for bit).
    pub share_calm: bool,
}

/// One (ship, passage, current, wind direction).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// Index into [`Envelope::ships`].
    pub ship: usize,
    /// Index into [`Envelope::passages`].
    pub passage: usize,
    /// Index into [`Envelope::currents_kn`].
    pub current: usize,
    /// Index into [`Envelope::wind_from_deg`].
    pub direction: usize,
}

/// One unit of work of a sweep ([`Envelope::tasks`]): whole lines, or one grid wind of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Task {
    /// Index into [`Envelope::lines`] of the task's first line.
    pub line: usize,
    /// Number of consecutive lines of the task: the wind directions of one (ship, passage,
    /// current) when they share their calm-air point (bisection: their lines; grid: the calm
    /// point, reported on each), else 1.
    pub lines: usize,
    /// Index into [`Envelope::wind_grid_kn`] (grid mode); `None`: the lines' bisection.
    pub wind: Option<usize>,
}

/// What one task returns ([`Envelope::run_task`]); [`Envelope::gather`] assembles the sweep
/// from them. Serialisable, so that a task can run in another process (Dask).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct TaskOutput {
    /// The task's index.
    pub task: usize,
    /// A bisection task's lines (empty in grid mode).
    pub lines: Vec<LineResult>,
    /// The task's points, line by line, wind ascending (a shared calm-air point once per line).
    pub points: Vec<PointResult>,
}

/// Outcome of one point (one optimisation).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PointResult {
    /// Ship.
    pub ship: String,
    /// Passage key.
    pub passage: String,
    /// Current \[kn\].
    pub current_kn: f64,
    /// Current toward \[deg\].
    pub current_to_deg: f64,
    /// Wind from \[deg\] (the waves come from here too).
    pub wind_from_deg: f64,
    /// Wind \[kn\].
    pub wind_kn: f64,
    /// Significant wave height \[m\].
    pub wave_hs_m: f64,
    /// Best cost \[m s\].
    pub cost: f64,
    /// The whole hull stays inside the lane for the whole passage.
    pub within_lane: bool,
    /// Smallest distance of a hull vertex inside the lane boundary over the passage \[m\];
    /// negative: the farthest a vertex got outside.
    pub min_lane_margin_m: f64,
    /// Largest |rudder order| of the best schedule \[deg\].
    pub max_rudder_deg: f64,
    /// Largest |actual rudder angle| \[deg\].
    pub max_rudder_angle_deg: f64,
    /// Largest |cross-track distance| of the centre of gravity \[m\].
    pub max_abs_xte_m: f64,
    /// Smallest hull clearance to land \[m\] (capped at 2000).
    pub min_land_clearance_m: f64,
    /// Objective evaluations of the search.
    pub evaluations: usize,
    /// The best rudder orders \[deg\].
    pub rudder_schedule_deg: Vec<f64>,
}

/// The boundary of one line.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct LineResult {
    /// Ship.
    pub ship: String,
    /// Passage key.
    pub passage: String,
    /// Current \[kn\].
    pub current_kn: f64,
    /// Wind from \[deg\].
    pub wind_from_deg: f64,
    /// Largest grid wind at which the hull stays in the lane, every lower grid wind being
    /// in-lane too (bisection: assuming so) \[kn\]; `None`: out of the lane at the lowest wind.
    pub limit_wind_kn: Option<f64>,
    /// The next grid wind, the first found out of the lane; `None`: in the lane up to the
    /// highest wind of the grid.
    pub first_out_wind_kn: Option<f64>,
    /// Grid mode: no in-lane wind above the first out-of-lane one (bisection: `None`, not
    /// checked).
    pub monotone: Option<bool>,
    /// Points evaluated on this line.
    pub points: usize,
}

/// The whole sweep.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EnvelopeResult {
    /// Envelope name.
    pub name: String,
    /// `bisection` or `grid`.
    pub mode: String,
    /// Optimiser.
    pub method: String,
    /// Objective evaluations allowed per point.
    pub max_evals: usize,
    /// Rudder bound \[deg\].
    pub rudder_max_deg: f64,
    /// Boundary tolerance (wind grid step) \[kn\].
    pub tolerance_kn: f64,
    /// Wave rule name.
    pub wave_rule: String,
    /// Lines.
    pub lines: Vec<LineResult>,
    /// Points evaluated, line by line, wind ascending (a shared calm-air point on every
    /// line that evaluates it).
    pub points: Vec<PointResult>,
    /// Points a dense grid needs (lines × grid winds).
    pub grid_points: usize,
    /// Points evaluated (reported in `points`).
    pub evaluated_points: usize,
    /// Points whose optimisation is another point's: the calm-air point of every wind
    /// direction but the first of each (ship, passage, current), computed once and shared.
    pub shared_points: usize,
    /// Optimisations run: `evaluated_points - shared_points`.
    pub optimised_points: usize,
    /// Objective evaluations run: the sum of `evaluations` over the points, each shared
    /// search counted once.
    pub objective_evaluations: usize,
}

impl EnvelopeResult {
    /// Points the bisection saved against the dense grid.
    pub fn points_saved(&self) -> usize {
        self.grid_points - self.evaluated_points
    }
}

impl Envelope {
    /// Validates a parsed file (`file` names it in errors, `base` resolves its relative
    /// paths); reading and parsing are [`load`]'s, which also places the errors in the file.
    pub fn from_file(
        raw: EnvelopeFile,
        file: &str,
        base: &Path,
    ) -> Result<Envelope, EnvelopeError> {
        let bad =
            |field: &str, value: &dyn std::fmt::Display, reason: &str| EnvelopeError::Invalid {
                file: file.into(),
                field: field.into(),
                value: value.to_string(),
                reason: reason.into(),
                candidates: Vec::new(),
            };
        let with = |e: EnvelopeError, names: &[&str]| match e {
            EnvelopeError::Invalid {
                file,
                field,
                value,
                reason,
                ..
            } => EnvelopeError::Invalid {
                file,
                field,
                value,
                reason,
                candidates: names.iter().map(|s| s.to_string()).collect(),
            },
            e => e,
        };
        let resolve = |p: &str| {
            let pb = PathBuf::from(p);
            if pb.is_absolute() {
                pb
            } else {
                base.join(pb)
            }
        };
        let a = &raw.axes;
        // Axes first: cheap, and the most likely typos.
        let range_list = |field: &str, v: &[f64], lo: f64, hi: f64, what: &str| {
            if v.is_empty() {
                return Err(bad(
                    field,
                    &"[]",
                    "the axis is empty: give at least one value",
                ));
            }
            for (i, x) in v.iter().enumerate() {
                if !(x.is_finite() && *x >= lo && *x <= hi) {
                    return Err(bad(
                        &format!("{field}[{i}]"),
                        &front::source::short_number(*x),
                        &format!("expected {what} in {lo}..={hi}"),
                    ));
                }
                // A value given twice would run its lines twice and write the same files.
                if let Some(j) = v[..i].iter().position(|y| y == x) {
                    return Err(bad(
                        &format!("{field}[{i}]"),
                        &front::source::short_number(*x),
                        &format!("given twice (also {field}[{j}]): give each value once"),
                    ));
                }
            }
            Ok(())
        };
        range_list(
            "axes.wind_from_deg",
            &a.wind_from_deg,
            0.0,
            360.0,
            "a direction [deg]",
        )?;
        range_list(
            "axes.current_kn",
            &a.current_kn,
            0.0,
            MAX_CURRENT_KN,
            "a current speed [kn]",
        )?;
        if !(a.current_to_deg.is_finite() && (0.0..=360.0).contains(&a.current_to_deg)) {
            return Err(bad(
                "axes.current_to_deg",
                &a.current_to_deg,
                "expected a direction in 0..=360 [deg]",
            ));
        }
        let w = a.wind_kn;
        for (f, v) in [("axes.wind_kn.min", w.min), ("axes.wind_kn.max", w.max)] {
            if !(v.is_finite() && (0.0..=MAX_WIND_KN).contains(&v)) {
                return Err(bad(
                    f,
                    &v,
                    &format!("expected a wind speed in 0..={MAX_WIND_KN} [kn]"),
                ));
            }
        }
        if w.max < w.min {
            return Err(bad(
                "axes.wind_kn.max",
                &w.max,
                &format!("expected >= axes.wind_kn.min = {}", w.min),
            ));
        }
        let tol = raw.tolerance_kn;
        if !(tol.is_finite() && tol > 0.0) {
            return Err(bad("tolerance_kn", &tol, "expected a tolerance > 0 [kn]"));
        }
        let steps = ((w.max - w.min) / tol).ceil();
        if steps + 1.0 > MAX_GRID as f64 {
            return Err(bad(
                "tolerance_kn",
                &tol,
                &format!(
                    "the wind grid would have {} points (at most {MAX_GRID})",
                    steps + 1.0
                ),
            ));
        }
        let n = steps as usize;
        let wind_grid_kn: Vec<f64> = (0..=n)
            .map(|i| (w.min + i as f64 * tol).min(w.max))
            .collect();
        let scan_steps = match raw.scan_kn {
            None => 0,
            Some(sk) => {
                let k = sk / tol;
                if !(sk.is_finite() && k >= 1.0 - 1e-9 && (k - k.round()).abs() < 1e-6) {
                    return Err(bad(
                        "scan_kn",
                        &sk,
                        &format!("expected a whole multiple (>= 1) of tolerance_kn = {tol}"),
                    ));
                }
                k.round() as usize
            }
        };
        if a.passages.is_empty() {
            return Err(bad(
                "axes.passages",
                &"[]",
                "the axis is empty: name at least one passage of the base scenario",
            ));
        }
        let bisection = match raw.mode.as_str() {
            "bisection" => true,
            "grid" => false,
            other => {
                return Err(with(
                    bad("mode", &quoted(other), "expected \"bisection\" or \"grid\""),
                    &["bisection", "grid"],
                ))
            }
        };
        let waves =
            match raw.waves.rule.as_str() {
                "none" => WaveRule::None,
                "fully-developed" => WaveRule::FullyDeveloped,
                "fixed" => {
                    let h = raw.waves.hs_m.ok_or_else(|| {
                        bad(
                            "waves.rule",
                            &quoted("fixed"),
                            "rule \"fixed\" needs waves.hs_m [m]",
                        )
                    })?;
                    if !(h.is_finite() && (0.0..=MAX_HS_M).contains(&h)) {
                        return Err(bad(
                            "waves.hs_m",
                            &h,
                            &format!("expected a wave height in 0..={MAX_HS_M} [m]"),
                        ));
                    }
                    WaveRule::Fixed(h)
                }
                "fetch-limited" => {
                    let f = raw.waves.fetch_km.ok_or_else(|| {
                        bad(
                            "waves.rule",
                            &quoted("fetch-limited"),
                            "rule \"fetch-limited\" needs waves.fetch_km [km]",
                        )
                    })?;
                    if !(f.is_finite() && f > 0.0 && f <= 5000.0) {
                        return Err(bad(
                            "waves.fetch_km",
                            &f,
                            "expected a fetch in (0, 5000] [km]",
                        ));
                    }
                    WaveRule::FetchLimited(f * 1000.0)
                }
                other => return Err(with(
                    bad(
                        "waves.rule",
                        &quoted(other),
                        "expected \"fetch-limited\", \"fully-developed\", \"fixed\" or \"none\"",
                    ),
                    &["fetch-limited", "fully-developed", "fixed", "none"],
                )),
            };
        let hs_top = waves.hs_m(w.max);
        if hs_top > MAX_HS_M {
            return Err(bad(
                "waves.rule",
                &quoted(&raw.waves.rule),
                &format!(
                    "gives {hs_top:.1} m at axes.wind_kn.max = {} kn (at most {MAX_HS_M} m)",
                    w.max
                ),
            ));
        }
        if !(raw.rudder_max_deg.is_finite() && raw.rudder_max_deg > 0.0) {
            return Err(bad(
                "rudder_max_deg",
                &raw.rudder_max_deg,
                "expected a rudder bound > 0 [deg]",
            ));
        }

        // The base scenario, then one copy per ship.
        let base_path = resolve(&raw.base);
        if let Some(problem) = front::source::file_problem(&base_path) {
            return Err(bad(
                "base",
                &quoted(&raw.base),
                &format!("expected a passage scenario TOML: {problem}"),
            ));
        }
        let mut base_sc = passage::load::load(&base_path)
            .map_err(EnvelopeError::Located)?
            .scenario;
        // The sweep's points search with the portfolio's own beam shares, not the base's
        // (scenarios/bosporus.toml sets `beam_fraction`, `state_beam_fraction`, the state
        // beams' cell scales, horizons and jitters, basin switching and a race of three chains
        // for its 40 000-evaluation matrix): the envelope's
        // 3 000-evaluation points, figures and verdicts were measured with the defaults.
        let shares = passage::file::OptimizerSection::default();
        let opt = &mut base_sc.raw.optimizer;
        opt.beam_fraction = shares.beam_fraction;
        opt.state_beam_fraction = shares.state_beam_fraction;
        opt.state_beam_cell_scale = shares.state_beam_cell_scale;
        opt.state_beam_cell_scales = shares.state_beam_cell_scales;
        opt.basin_stall_fraction = shares.basin_stall_fraction;
        opt.state_beam_turn_s = shares.state_beam_turn_s;
        opt.state_beam_turns_s = shares.state_beam_turns_s;
        opt.state_beam_cell_jitters = shares.state_beam_cell_jitters;
        opt.race_fraction = shares.race_fraction;
        opt.ils_chains = shares.ils_chains;
        // Checked here, at the envelope's own fields: 10 000 001 used to be reported at
        // axes.ships[0] as an `optimizer.max_evals` of the base, and passed unchecked (and
        // ran) without a ships axis or as the quick budget.
        let max = passage::MAX_EVALS;
        for (field, v) in [
            ("max_evals", raw.max_evals),
            ("quick_max_evals", raw.quick_max_evals),
        ] {
            match v {
                Some(0) => return Err(bad(field, &0, "expected at least 1 evaluation")),
                Some(m) if m > max => {
                    return Err(bad(
                        field,
                        &m,
                        &format!("expected 1 <= {field} <= {max} evaluations per point"),
                    ))
                }
                _ => {}
            }
        }
        if let Some(m) = raw.max_evals {
            base_sc.raw.optimizer.max_evals = m;
        }
        if let Some(q) = raw.quick_max_evals {
            base_sc.raw.optimizer.quick_max_evals = q;
        }
        // The orders lie on the base's lattice within the bound: a bound below one grid step
        // leaves 0 as the only order, and the lattice searches panicked on it.
        let lattice = base_sc.raw.control.lattice_deg;
        if raw.rudder_max_deg < lattice - 1e-9 {
            return Err(bad(
                "rudder_max_deg",
                &raw.rudder_max_deg,
                &format!(
                    "expected rudder_max_deg >= {lattice} [deg], the base's control.lattice_deg (the orders lie on that lattice within the bound)"
                ),
            ));
        }
        let method = match raw.method.as_deref() {
            None => base_sc.methods[0],
            Some("portfolio") => MethodKind::Portfolio,
            Some("hooke-jeeves") => MethodKind::HookeJeeves,
            Some("powell") => MethodKind::Powell,
            Some(other) => {
                return Err(with(
                    bad(
                        "method",
                        &quoted(other),
                        "expected \"portfolio\", \"hooke-jeeves\" or \"powell\"",
                    ),
                    &["portfolio", "hooke-jeeves", "powell"],
                ))
            }
        };
        front::safe_name("name", &raw.name).map_err(|f| bad(&f.field, &f.value, &f.reason))?;
        for (field, names) in [("axes.passages", &a.passages), ("axes.ships", &a.ships)] {
            for (i, p) in names.iter().enumerate() {
                if let Some(j) = names[..i].iter().position(|q| q == p) {
                    return Err(bad(
                        &format!("{field}[{i}]"),
                        &quoted(p),
                        &format!("given twice (also {field}[{j}]): give each value once"),
                    ));
                }
            }
        }
        for (i, p) in a.passages.iter().enumerate() {
            if !base_sc.passages.iter().any(|d| &d.key == p) {
                let keys: Vec<&str> = base_sc.passages.iter().map(|d| d.key.as_str()).collect();
                return Err(with(
                    bad(
                        &format!("axes.passages[{i}]"),
                        &quoted(p),
                        &format!(
                            "no such passage in {} (have: {})",
                            raw.base,
                            keys.join(", ")
                        ),
                    ),
                    &keys,
                ));
            }
        }
        let base_dir = base_path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        let mut ships = Vec::new();
        if a.ships.is_empty() {
            ships.push(ShipAxis {
                name: base_sc.raw.ship.name.clone(),
                scenario: base_sc.clone(),
            });
        }
        for (i, s) in a.ships.iter().enumerate() {
            let mut r = base_sc.raw.clone();
            // The boundary's one ship rule: a built-in name, else a path relative to the
            // envelope file; the ship file's own errors are placed in that file.
            let field = format!("axes.ships[{i}]");
            r.ship.name = match front::ship::resolve(s, base) {
                Some(front::ship::ShipRef::File(p)) => p.display().to_string(),
                Some(front::ship::ShipRef::BuiltIn(n)) => n,
                None => {
                    let names = front::ship::built_in_names();
                    return Err(with(
                        bad(
                            &field,
                            &quoted(s),
                            &format!(
                                "not a built-in ship ({}) and no such file ({})",
                                names.join(", "),
                                front::ship::joined(base, s).display()
                            ),
                        ),
                        &names,
                    ));
                }
            };
            let mut sc = Scenario::from_file(r, &base_sc.file, &base_dir).map_err(|e| match e {
                front::scenario::Problem::Located(e) => EnvelopeError::Located(e),
                e => bad(&field, &quoted(s), &e.to_string()),
            })?;
            sc.raw.optimizer.max_evals = base_sc.raw.optimizer.max_evals;
            ships.push(ShipAxis {
                name: s.clone(),
                scenario: sc,
            });
        }
        for s in &ships {
            let max = s.scenario.ship.particulars.rudder_max.to_degrees();
            if raw.rudder_max_deg > max + 1e-9 {
                return Err(bad(
                    "rudder_max_deg",
                    &raw.rudder_max_deg,
                    &format!("expected <= {max} (the limit of ship {})", s.name),
                ));
            }
        }
        Ok(Envelope {
            file: file.into(),
            ships,
            passages: a.passages.clone(),
            currents_kn: a.current_kn.clone(),
            current_to_deg: a.current_to_deg,
            wind_from_deg: a.wind_from_deg.clone(),
            wind_grid_kn,
            waves,
            method,
            rudder_max_deg: raw.rudder_max_deg,
            bisection,
            tolerance_kn: tol,
            scan_steps,
            share_calm: true,
            raw,
        })
    }

    /// Whether the lowest grid wind is calm air over a calm sea (0 kn, no waves), a problem
    /// that is the same for every wind direction, and the sweep shares it
    /// ([`Envelope::share_calm`], more than one direction).
    pub fn calm_shared(&self) -> bool {
        self.share_calm
            && self.wind_from_deg.len() > 1
            && self.wind_grid_kn[0] == 0.0
            && self.waves.hs_m(0.0) == 0.0
    }

    /// Lines per group that share a calm-air point (the wind directions), else 1.
    fn group(&self) -> usize {
        if self.calm_shared() {
            self.wind_from_deg.len()
        } else {
            1
        }
    }

    /// A shared calm-air point as the point of `line`: the same optimisation, the line's wind
    /// direction.
    fn relabel(&self, p: &PointResult, line: &Line) -> PointResult {
        PointResult {
            wind_from_deg: self.wind_from_deg[line.direction],
            ..p.clone()
        }
    }

    /// Every line, ship-major, then passage, current, wind direction.
    pub fn lines(&self) -> Vec<Line> {
        let mut out = Vec::new();
        for ship in 0..self.ships.len() {
            for passage in 0..self.passages.len() {
                for current in 0..self.currents_kn.len() {
                    for direction in 0..self.wind_from_deg.len() {
                        out.push(Line {
                            ship,
                            passage,
                            current,
                            direction,
                        });
                    }
                }
            }
        }
        out
    }

    /// The case (matrix row) of a line at grid wind `wind_kn`.
    pub fn case(&self, line: &Line, wind_kn: f64) -> Result<CaseDef, EnvelopeError> {
        let dir = self.wind_from_deg[line.direction];
        let cur = self.currents_kn[line.current];
        let hs = self.waves.hs_m(wind_kn);
        let conditions =
            Conditions::from_user_units(cur, self.current_to_deg, wind_kn, dir, hs, dir).map_err(
                |e| EnvelopeError::Invalid {
                    file: self.file.clone(),
                    field: "axes".into(),
                    value: format!("wind {wind_kn} kn from {dir}, current {cur} kn"),
                    reason: e.to_string(),
                    candidates: Vec::new(),
                },
            )?;
        let passage = self.passages[line.passage].clone();
        Ok(CaseDef {
            name: format!(
                "{}-{}-c{}-w{}@{}",
                self.ships[line.ship].name, passage, cur, wind_kn, dir
            ),
            passage,
            condition: format!("envelope-c{cur}-w{wind_kn}@{dir}"),
            conditions,
            rudder_max_deg: self.rudder_max_deg,
            max_evals: None,
        })
    }

    /// One optimisation: the point of `line` at grid wind `wind_kn`.
    pub fn point(&self, line: &Line, wind_kn: f64) -> Result<PointResult, EnvelopeError> {
        let sc = &self.ships[line.ship].scenario;
        let case = self.case(line, wind_kn)?;
        let run = sc.run_case(&case, self.method)?;
        if !run.result.cost.is_finite() {
            return Err(EnvelopeError::NotFinite {
                point: case.name,
                cost: run.result.cost,
            });
        }
        let p = sc.passage(&case);
        let poly = p.lane.polygon();
        let tr = &run.record.trajectory;
        let mut margin = f64::INFINITY;
        for k in 0..tr.x.len() {
            let hp = p.hull.place(Pose::new(tr.x[k], tr.y[k], tr.psi[k]));
            for &v in hp.vertices() {
                margin = margin.min(-poly.signed_distance(v));
            }
        }
        let r = &run.result;
        Ok(PointResult {
            ship: self.ships[line.ship].name.clone(),
            passage: case.passage.clone(),
            current_kn: self.currents_kn[line.current],
            current_to_deg: self.current_to_deg,
            wind_from_deg: self.wind_from_deg[line.direction],
            wind_kn,
            wave_hs_m: self.waves.hs_m(wind_kn),
            cost: r.cost,
            within_lane: r.within_lane,
            min_lane_margin_m: margin,
            max_rudder_deg: r
                .rudder_schedule_deg
                .iter()
                .fold(0.0f64, |a, b| a.max(b.abs())),
            max_rudder_angle_deg: tr
                .rudder
                .iter()
                .fold(0.0f64, |a, b| a.max(b.abs()))
                .to_degrees(),
            max_abs_xte_m: r.max_abs_xte_m,
            min_land_clearance_m: r.min_land_clearance_m,
            evaluations: r.evaluations,
            rudder_schedule_deg: r.rudder_schedule_deg.clone(),
        })
    }

    /// The boundary of one line and its evaluated points (wind ascending).
    pub fn run_line(
        &self,
        line: &Line,
        done: &(dyn Fn(&PointResult) + Sync),
    ) -> Result<(LineResult, Vec<PointResult>), EnvelopeError> {
        self.run_line_from(line, None, done)
    }

    /// [`Envelope::run_line`] with the point at the lowest grid wind already optimised
    /// (`calm`: a shared calm-air point, reported with this line's direction, `done` not
    /// called for it).
    fn run_line_from(
        &self,
        line: &Line,
        calm: Option<&PointResult>,
        done: &(dyn Fn(&PointResult) + Sync),
    ) -> Result<(LineResult, Vec<PointResult>), EnvelopeError> {
        let g = &self.wind_grid_kn;
        let n = g.len() - 1;
        let mut pts: Vec<Option<PointResult>> = vec![None; g.len()];
        pts[0] = calm.map(|p| self.relabel(p, line));
        let mut eval = |i: usize| -> Result<bool, EnvelopeError> {
            if pts[i].is_none() {
                let p = self.point(line, g[i])?;
                done(&p);
                pts[i] = Some(p);
            }
            Ok(pts[i].as_ref().is_some_and(|p| p.within_lane))
        };
        let (limit, first_out, monotone) = if self.bisection {
            // Bracket: in the lane at lo, out at hi (None: in up to the top).
            let bracket = if !eval(0)? {
                None
            } else if self.scan_steps > 0 {
                let (mut lo, mut hi) = (0, None);
                while lo < n {
                    let j = (lo + self.scan_steps).min(n);
                    if !eval(j)? {
                        hi = Some(j);
                        break;
                    }
                    lo = j;
                }
                Some((lo, hi))
            } else if eval(n)? {
                Some((n, None))
            } else {
                Some((0, Some(n)))
            };
            if let Some((lo, hi)) = bracket {
                let Some(mut hi) = hi else {
                    return self.finish_line(line, pts, Some(lo), None, None);
                };
                let mut lo = lo;
                while hi - lo > 1 {
                    let mid = lo + (hi - lo) / 2;
                    if eval(mid)? {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                (Some(lo), Some(hi), None)
            } else {
                (None, Some(0), None)
            }
        } else {
            let inside: Vec<bool> = (0..=n).map(&mut eval).collect::<Result<_, _>>()?;
            match inside.iter().position(|b| !b) {
                None => (Some(n), None, Some(true)),
                Some(k) => (
                    k.checked_sub(1),
                    Some(k),
                    Some(!inside[k..].iter().any(|b| *b)),
                ),
            }
        };
        self.finish_line(line, pts, limit, first_out, monotone)
    }

    fn finish_line(
        &self,
        line: &Line,
        pts: Vec<Option<PointResult>>,
        limit: Option<usize>,
        first_out: Option<usize>,
        monotone: Option<bool>,
    ) -> Result<(LineResult, Vec<PointResult>), EnvelopeError> {
        let g = &self.wind_grid_kn;
        let points: Vec<PointResult> = pts.into_iter().flatten().collect();
        let lr = LineResult {
            ship: self.ships[line.ship].name.clone(),
            passage: self.passages[line.passage].clone(),
            current_kn: self.currents_kn[line.current],
            wind_from_deg: self.wind_from_deg[line.direction],
            limit_wind_kn: limit.map(|i| g[i]),
            first_out_wind_kn: first_out.map(|i| g[i]),
            monotone,
            points: points.len(),
        };
        Ok((lr, points))
    }

    /// The sweep with the quick budget (`quick_max_evals` of the envelope, else of the base
    /// scenario, instead of `max_evals`), for CI and smoke tests.
    pub fn quick(mut self) -> Envelope {
        for s in &mut self.ships {
            s.scenario.raw.optimizer.max_evals = s.scenario.raw.optimizer.quick_max_evals;
        }
        self
    }

    /// The units of work of the sweep, in order: in bisection mode one per line (its points
    /// depend on each other), or per group of lines sharing their calm-air point (the wind
    /// directions of one ship, passage and current: the point is optimised once, then the
    /// lines run on the rayon pool); in grid mode one per (line, grid wind), the shared
    /// calm-air point once per group.
    pub fn tasks(&self) -> Vec<Task> {
        let lines = self.lines().len();
        let group = self.group();
        if self.bisection {
            (0..lines)
                .step_by(group)
                .map(|line| Task {
                    line,
                    lines: group,
                    wind: None,
                })
                .collect()
        } else {
            let g = self.wind_grid_kn.len();
            let mut out = Vec::with_capacity(lines * g);
            for line in 0..lines {
                for wind in 0..g {
                    let n = if wind == 0 && group > 1 {
                        if line % group != 0 {
                            continue;
                        }
                        group
                    } else {
                        1
                    };
                    out.push(Task {
                        line,
                        lines: n,
                        wind: Some(wind),
                    });
                }
            }
            out
        }
    }

    /// Runs task `k` of [`Envelope::tasks`] (on the current thread and rayon pool), calling
    /// `done(point)` after every point. The output depends on nothing but the envelope and `k`:
    /// a task run in another process or on another host gives the same bits.
    pub fn run_task(
        &self,
        k: usize,
        done: &(dyn Fn(&PointResult) + Sync),
    ) -> Result<TaskOutput, EnvelopeError> {
        let tasks = self.tasks();
        let Some(t) = tasks.get(k) else {
            return Err(EnvelopeError::Gather(format!(
                "{}: invalid task = {k}: expected 0 <= task < {}",
                self.file,
                tasks.len()
            )));
        };
        let lines = &self.lines()[t.line..t.line + t.lines];
        // A group's calm-air point, optimised once.
        let calm = if t.lines > 1 {
            let p = self.point(&lines[0], self.wind_grid_kn[0])?;
            done(&p);
            Some(p)
        } else {
            None
        };
        match t.wind {
            None => {
                use rayon::prelude::*;
                let runs: Vec<(LineResult, Vec<PointResult>)> = lines
                    .par_iter()
                    .map(|l| self.run_line_from(l, calm.as_ref(), done))
                    .collect::<Result<_, _>>()?;
                let mut out = TaskOutput {
                    task: k,
                    lines: Vec::with_capacity(runs.len()),
                    points: Vec::new(),
                };
                for (l, points) in runs {
                    out.lines.push(l);
                    out.points.extend(points);
                }
                Ok(out)
            }
            Some(i) => {
                let points = match &calm {
                    Some(p) => lines.iter().map(|l| self.relabel(p, l)).collect(),
                    None => {
                        let p = self.point(&lines[0], self.wind_grid_kn[i])?;
                        done(&p);
                        vec![p]
                    }
                };
                Ok(TaskOutput {
                    task: k,
                    lines: Vec::new(),
                    points,
                })
            }
        }
    }

    /// The sweep from the outputs of every task (in any order, each exactly once), as
    /// [`Envelope::run`] assembles it.
    pub fn gather(&self, mut outputs: Vec<TaskOutput>) -> Result<EnvelopeResult, EnvelopeError> {
        let tasks = self.tasks();
        outputs.sort_by_key(|o| o.task);
        let bad = |what: String| {
            EnvelopeError::Gather(format!(
                "{}: task outputs do not match the envelope's {} tasks: {what}",
                self.file,
                tasks.len()
            ))
        };
        if outputs.len() != tasks.len() {
            return Err(bad(format!("got {} outputs", outputs.len())));
        }
        for (k, (o, t)) in outputs.iter().zip(&tasks).enumerate() {
            let ok = o.task == k
                && match t.wind {
                    None => o.lines.len() == t.lines,
                    Some(_) => o.lines.is_empty() && o.points.len() == t.lines,
                };
            if !ok {
                return Err(bad(format!("output {k} is not task {k}")));
            }
        }
        let lines = self.lines();
        let mut res = EnvelopeResult {
            name: self.raw.name.clone(),
            mode: if self.bisection { "bisection" } else { "grid" }.into(),
            method: self.method.name().into(),
            max_evals: self.ships[0].scenario.raw.optimizer.max_evals,
            rudder_max_deg: self.rudder_max_deg,
            tolerance_kn: self.tolerance_kn,
            wave_rule: self.waves.name().into(),
            lines: Vec::new(),
            points: Vec::new(),
            grid_points: lines.len() * self.wind_grid_kn.len(),
            evaluated_points: 0,
            shared_points: 0,
            optimised_points: 0,
            objective_evaluations: 0,
        };
        // A task's shared calm-air point is reported on each of its lines, optimised once.
        let mut shared_evaluations = 0;
        for (o, t) in outputs.iter().zip(&tasks) {
            if t.lines > 1 {
                let copies = t.lines - 1;
                res.shared_points += copies;
                shared_evaluations += o.points[0].evaluations * copies;
            }
        }
        if self.bisection {
            for o in outputs {
                res.lines.extend(o.lines);
                res.points.extend(o.points);
            }
        } else {
            let g = self.wind_grid_kn.len();
            let mut grid: Vec<Option<PointResult>> = vec![None; lines.len() * g];
            for (o, t) in outputs.into_iter().zip(&tasks) {
                let wind = t.wind.unwrap_or(0);
                for (j, p) in o.points.into_iter().enumerate() {
                    grid[(t.line + j) * g + wind] = Some(p);
                }
            }
            let mut it = grid.into_iter().flatten();
            for l in &lines {
                let chunk: Vec<PointResult> = it.by_ref().take(g).collect();
                res.lines.push(self.grid_line(l, &chunk));
                res.points.extend(chunk);
            }
        }
        res.evaluated_points = res.points.len();
        res.optimised_points = res.evaluated_points - res.shared_points;
        res.objective_evaluations =
            res.points.iter().map(|p| p.evaluations).sum::<usize>() - shared_evaluations;
        Ok(res)
    }

    /// The sweep on the current rayon pool.
    pub fn run(&self) -> Result<EnvelopeResult, EnvelopeError> {
        self.run_with_progress(&|_| {})
    }

    /// Like [`Envelope::run`], calling `done(point)` after every point (from worker threads):
    /// every task of [`Envelope::tasks`] in parallel, then [`Envelope::gather`].
    pub fn run_with_progress(
        &self,
        done: &(dyn Fn(&PointResult) + Sync),
    ) -> Result<EnvelopeResult, EnvelopeError> {
        use rayon::prelude::*;
        let n = self.tasks().len();
        let outputs: Vec<TaskOutput> = (0..n)
            .into_par_iter()
            .map(|k| self.run_task(k, done))
            .collect::<Result<_, _>>()?;
        self.gather(outputs)
    }

    /// Most optimisations the sweep runs (all points in grid mode; in bisection mode
    /// 1 + the scan or 1, + ⌈log₂⌉ of the bracket per line), less the shared calm-air points,
    /// for a progress bar (`done` is called once per optimisation).
    pub fn max_points(&self) -> usize {
        let lines = self.lines().len();
        let g = self.wind_grid_kn.len();
        if !self.bisection {
            return lines * g - self.shared_points();
        }
        let n = g - 1;
        let log2 = |m: usize| (usize::BITS - m.saturating_sub(1).leading_zeros()) as usize;
        let per_line = if self.scan_steps > 0 {
            1 + n.div_ceil(self.scan_steps) + log2(self.scan_steps)
        } else {
            2 + log2(n)
        };
        lines * per_line.min(g) - self.shared_points()
    }

    /// Points a sweep reports without optimising them: the calm-air point of every line but
    /// the first of its group ([`Envelope::calm_shared`]); every line evaluates its lowest wind.
    pub fn shared_points(&self) -> usize {
        let lines = self.lines().len();
        lines - lines / self.group()
    }

    fn grid_line(&self, line: &Line, pts: &[PointResult]) -> LineResult {
        let g = &self.wind_grid_kn;
        let first = pts.iter().position(|p| !p.within_lane);
        LineResult {
            ship: self.ships[line.ship].name.clone(),
            passage: self.passages[line.passage].clone(),
            current_kn: self.currents_kn[line.current],
            wind_from_deg: self.wind_from_deg[line.direction],
            limit_wind_kn: match first {
                None => g.last().copied(),
                Some(k) => k.checked_sub(1).map(|i| g[i]),
            },
            first_out_wind_kn: first.map(|k| g[k]),
            monotone: Some(first.is_none_or(|k| !pts[k..].iter().any(|p| p.within_lane))),
            points: pts.len(),
        }
    }
}

/// `envelope.csv`: one row per point.
pub fn csv(res: &EnvelopeResult) -> String {
    let mut s = String::from(
        "ship,passage,current_kn,current_to_deg,wind_from_deg,wind_kn,wave_hs_m,cost,within_lane,min_lane_margin_m,max_rudder_deg,max_rudder_angle_deg,max_abs_xte_m,min_land_clearance_m,evaluations\n",
    );
    for p in &res.points {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            csv_field(&p.ship),
            csv_field(&p.passage),
            p.current_kn,
            p.current_to_deg,
            p.wind_from_deg,
            p.wind_kn,
            p.wave_hs_m,
            p.cost,
            p.within_lane,
            p.min_lane_margin_m,
            p.max_rudder_deg,
            p.max_rudder_angle_deg,
            p.max_abs_xte_m,
            p.min_land_clearance_m,
            p.evaluations
        ));
    }
    s
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Writes `envelope.json`, `envelope.csv` and one polar plot per (ship, passage, current),
/// `polar_SHIP_PASSAGE_cCURRENT.svg` and `.png`, into `dir` (created if needed). Each file is written to a temporary name and renamed
/// (`recording::atomic`, whose temporaries a Ctrl-C handler removes), so none is left
/// half-written. Returns the paths written.
pub fn write_outputs(
    res: &EnvelopeResult,
    dir: &Path,
    wind_max_kn: f64,
) -> Result<Vec<PathBuf>, EnvelopeError> {
    std::fs::create_dir_all(dir).map_err(|e| EnvelopeError::Io {
        file: dir.display().to_string(),
        message: e.to_string(),
    })?;
    let json = serde_json::to_string_pretty(res).map_err(|e| EnvelopeError::Io {
        file: "envelope.json".into(),
        message: e.to_string(),
    })?;
    let mut files = vec![
        ("envelope.json".to_string(), json.into_bytes()),
        ("envelope.csv".to_string(), csv(res).into_bytes()),
    ];
    for (stem, canvas) in plot::polar_charts(res, wind_max_kn) {
        let png = canvas.to_png().map_err(|e| EnvelopeError::Io {
            file: format!("{stem}.png"),
            message: e.to_string(),
        })?;
        files.push((format!("{stem}.svg"), canvas.to_svg().into_bytes()));
        files.push((format!("{stem}.png"), png));
    }
    let mut out = Vec::new();
    for (name, bytes) in files {
        let path = dir.join(&name);
        recording::atomic::write_atomic(&path, &bytes).map_err(|e| EnvelopeError::Io {
            file: path.display().to_string(),
            message: format!("{e:#}"),
        })?;
        out.push(path);
    }
    Ok(out)
}

/// MCAP recordings (Foxglove) of the boundary: for every (ship, passage, current) with a
/// boundary inside the wind range, the line whose last in-lane point has the smallest lane
/// margin gives two files, `boundary_SHIP_PASSAGE_cCURRENT_in.mcap` (that worst in-lane point)
/// and `..._out.mcap` (the first out-of-lane point above it). The trajectories are re-simulated
/// from the points' best schedules ([`passage::Scenario::evaluate`], same cost bit for bit).
/// Returns the paths written.
pub fn write_boundary_mcaps(
    env: &Envelope,
    res: &EnvelopeResult,
    dir: &Path,
) -> Result<Vec<PathBuf>, EnvelopeError> {
    std::fs::create_dir_all(dir).map_err(|e| EnvelopeError::Io {
        file: dir.display().to_string(),
        message: e.to_string(),
    })?;
    let lines = env.lines();
    let point = |lr: &LineResult, w: f64| {
        res.points.iter().find(|p| {
            p.ship == lr.ship
                && p.passage == lr.passage
                && p.current_kn == lr.current_kn
                && p.wind_from_deg == lr.wind_from_deg
                && p.wind_kn == w
        })
    };
    // Worst boundary line of each group, in line order.
    let mut groups: Vec<(usize, &Line, &LineResult, &PointResult, &PointResult)> = Vec::new();
    for (line, lr) in lines.iter().zip(&res.lines) {
        let (Some(lim), Some(out)) = (lr.limit_wind_kn, lr.first_out_wind_kn) else {
            continue;
        };
        let (Some(pin), Some(pout)) = (point(lr, lim), point(lr, out)) else {
            continue;
        };
        let key = line.ship * 1_000_000 + line.passage * 1000 + line.current;
        match groups.iter_mut().find(|g| g.0 == key) {
            Some(g) if pin.min_lane_margin_m < g.3.min_lane_margin_m => {
                *g = (key, line, lr, pin, pout)
            }
            Some(_) => {}
            None => groups.push((key, line, lr, pin, pout)),
        }
    }
    let mut out = Vec::new();
    for (_, line, lr, pin, pout) in groups {
        let sc = &env.ships[line.ship].scenario;
        let start_ns = recording::case::start_ns(sc).map_err(|message| EnvelopeError::Io {
            file: sc.file.clone(),
            message,
        })?;
        for (p, tag) in [(pin, "in"), (pout, "out")] {
            let case = env.case(line, p.wind_kn)?;
            let mut run = sc.evaluate(&case, &p.rudder_schedule_deg)?;
            run.result.optimizer = env.method.name().into();
            run.result.evaluations = p.evaluations;
            let mut one = sc.clone();
            one.cases = vec![case];
            one.methods = vec![env.method];
            let path = dir.join(format!(
                "boundary_{}_{}_c{}_{}.mcap",
                recording::case::file_stem(&lr.ship),
                recording::case::file_stem(&lr.passage),
                recording::case::file_stem(&lr.current_kn.to_string()),
                tag
            ));
            recording::case::write(&one, 0, &run, start_ns, &path).map_err(|e| {
                EnvelopeError::Io {
                    file: path.display().to_string(),
                    message: format!("{e:#}"),
                }
            })?;
            out.push(path);
        }
    }
    Ok(out)
}
