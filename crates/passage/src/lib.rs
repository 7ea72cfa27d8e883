//! Scenario files and the parallel scenario matrix: the Strait of Istanbul passage of seed 000
//! (§4, Table 2) and any other lane-keeping passage written in the same schema.
//!
//! Pipeline: TOML/JSON → [`file::ScenarioFile`] (raw, units in keys) → [`Scenario`] (validated,
//! SI, ship built, waterway loaded) → one [`objective::Passage`] objective per case → Hooke–Jeeves
//! (lattice) and Powell from each start, every (case × method) job in parallel with rayon,
//! results in matrix order → [`CaseResult`] rows.

pub mod best_known;
pub mod file;
pub mod load;
pub mod objective;
pub mod plot;

/// The solver crate, re-exported for front ends and benches.
pub use optim;

use std::path::Path;
use std::time::Instant;

use serde::{Deserialize, Serialize};
use shipdyn::environment::{Conditions, Uniform};
use shipdyn::{Ship, ShipState};
use waterway::{Direction, HullOutline, LatLon, Waterway};

use file::{ScenarioFile, StartSection};
use front::scenario::Lane;
pub use objective::{Passage, PassageRecord};
use optim::{multi_start, Bounds, HookeJeeves, Powell};

use front::scenario::Problem;
/// Errors of loading and running a scenario: the boundary's one error type (input or run
/// failure), every loading error located in its file by the scenario kit
/// ([`front::scenario::Problem::place`]).
pub use front::Error as ScenarioError;
use front::FieldError;

/// Keys as a list for messages (`N, S`).
fn join(keys: &[&String]) -> String {
    keys.iter()
        .map(|k| k.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Highest approach speed accepted \[kn\] (the kit's).
pub use front::scenario::MAX_SPEED_KN;
/// Smallest integration step accepted \[s\].
pub const MIN_DT_S: f64 = 1e-3;
/// Longest passage accepted \[s\] (one day).
pub const MAX_DURATION_S: f64 = 86_400.0;
/// Most objective evaluations per method and start.
pub const MAX_EVALS: usize = 10_000_000;

/// Most integration steps one passage may take (`duration_s / control.dt_s`): a guard against
/// typos such as `dt_s = 0.0001` that would run for hours and record gigabytes. Stricter than
/// `shipdyn::error::MAX_STEPS` (the guard of one simulation call), because every objective
/// evaluation integrates the whole passage, thousands of times per case.
pub const MAX_PASSAGE_STEPS: f64 = 1e6;

/// Points whose hold-boundary states the prefix cache of one (case × method) run keeps
/// (64 × 18 checkpoints of about 100 bytes: ~120 kB per run).
pub const PREFIX_CACHE_SLOTS: usize = 64;

/// Optimisation method: the kit's serde enum (`portfolio`, `hooke-jeeves`, `powell`).
pub use front::scenario::Method as MethodKind;

/// A validated passage.
#[derive(Debug, Clone)]
pub struct PassageDef {
    /// Key (`N`, `S`).
    pub key: String,
    /// Lane direction.
    pub direction: Direction,
    /// Requested start position.
    pub start: LatLon,
    /// Duration \[s\].
    pub duration: f64,
}

/// A validated case (matrix row).
#[derive(Debug, Clone)]
pub struct CaseDef {
    /// Case name.
    pub name: String,
    /// Passage key.
    pub passage: String,
    /// Condition key.
    pub condition: String,
    /// Conditions (SI).
    pub conditions: Conditions,
    /// Rudder bound \[deg\].
    pub rudder_max_deg: f64,
    /// The case's own evaluation budget (`[[case]] max_evals`), instead of
    /// `optimizer.max_evals`; `None` for the scenario's.
    pub max_evals: Option<usize>,
}

/// A validated scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Where it came from (for messages and output metadata).
    pub file: String,
    /// The raw file.
    pub raw: ScenarioFile,
    /// The ship.
    pub ship: Ship,
    /// The waterway.
    pub waterway: Waterway,
    /// Passages.
    pub passages: Vec<PassageDef>,
    /// Matrix rows.
    pub cases: Vec<CaseDef>,
    /// Methods.
    pub methods: Vec<MethodKind>,
    /// Propeller speed for the calm-water speed \[rev/s\].
    pub n: f64,
}

impl Scenario {
    /// Loads a scenario TOML file (relative paths inside are relative to its folder), every
    /// error located (`FILE:LINE:COL: ...`): [`load::load`] without the start time.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        load::load(path).map(|l| l.scenario)
    }

    /// Parses TOML text; `file` names it in errors, `base` resolves relative paths.
    pub fn from_toml_str(text: &str, file: &str, base: &Path) -> Result<Scenario, ScenarioError> {
        load::from_source(&front::Source::new(file, text), base).map(|l| l.scenario)
    }

    /// Validates a raw file; [`Problem::place`] locates what it returns in the file's text
    /// (as [`load::from_source`] does).
    pub fn from_file(raw: ScenarioFile, file: &str, base: &Path) -> Result<Scenario, Problem> {
        let bad = |field: &str, value: &dyn std::fmt::Display, reason: &str| {
            Problem::Field(FieldError::new(field, value, reason))
        };
        let resolve = |p: &str| front::ship::joined(base, p);
        front::scenario::header(&raw.name)?;
        front::scenario::start_time("start_time_utc", raw.start_time_utc.as_deref())?;
        // Ship: the one rule of the boundary (a built-in name, else a path relative to the
        // scenario).
        let mut ship = front::scenario::ship(&raw.ship.name, &raw.ship.scale, base, "ship")?;
        if let Some(rate) = raw.ship.rudder_rate_deg_s {
            if !(rate.is_finite() && rate > 0.0) {
                return Err(bad(
                    "ship.rudder_rate_deg_s",
                    &front::source::short_number(rate),
                    "expected a rate > 0",
                ));
            }
            // From 0.1 deg/s, the lowest rate a ship file may give (5e-324 passed: a rudder that
            // never moves).
            front::in_range("ship.rudder_rate_deg_s", rate, 0.1, 20.0, "deg/s")?;
            ship.particulars.rudder_rate = rate.to_radians();
        }
        let speed_kn = front::scenario::speed_kn("ship.speed_kn", raw.ship.speed_kn)?;
        let n = ship
            .self_propulsion_rps(shipdyn::units::kn_to_mps(speed_kn))
            .map_err(|e| Problem::table("ship", e))?;

        let tss = resolve(&raw.waterway.tss_geojson);
        let land = resolve(&raw.waterway.land_geojson);
        for (field, name, p) in [
            ("waterway.tss_geojson", &raw.waterway.tss_geojson, &tss),
            ("waterway.land_geojson", &raw.waterway.land_geojson, &land),
        ] {
            if let Some(why) = front::source::file_problem(p) {
                return Err(bad(field, &front::source::quoted(name), &why));
            }
        }
        let waterway = Waterway::from_files(&tss, &land, None)
            .map_err(|e| Problem::table("waterway", ScenarioError::input(e.to_string())))?;

        let c = &raw.control;
        if !(c.hold_s.is_finite() && c.hold_s > 0.0) {
            return Err(bad("control.hold_s", &c.hold_s, "expected a hold time > 0"));
        }
        if !(c.lattice_deg.is_finite() && c.lattice_deg > 0.0) {
            return Err(bad(
                "control.lattice_deg",
                &c.lattice_deg,
                "expected a grid spacing > 0",
            ));
        }
        if !(c.dt_s.is_finite() && c.dt_s > 0.0) {
            return Err(bad("control.dt_s", &c.dt_s, "expected a time step > 0"));
        }
        front::in_range("control.hold_s", c.hold_s, 0.0, 3600.0, "s")?;
        front::in_range("control.lattice_deg", c.lattice_deg, 0.0, 90.0, "deg")?;
        front::in_range("control.dt_s", c.dt_s, MIN_DT_S, 60.0, "s")?;
        // A hold shorter than one step (1e-300 s used to pass the divisibility test below, as
        // 0 steps, and ask for 2^64 - 1 orders).
        if c.hold_s < c.dt_s {
            return Err(bad(
                "control.hold_s",
                &front::source::short_number(c.hold_s),
                &format!(
                    "expected control.dt_s = {} <= hold_s <= 3600 s",
                    front::source::short_number(c.dt_s)
                ),
            ));
        }
        let ratio = c.hold_s / c.dt_s;
        if (ratio - ratio.round()).abs() > 1e-9 {
            return Err(bad(
                "control.dt_s",
                &c.dt_s,
                &format!("must divide control.hold_s = {}", c.hold_s),
            ));
        }
        let w = raw.objective.outside_lane_weight;
        if !(w.is_finite() && w >= 0.0) {
            return Err(bad(
                "objective.outside_lane_weight",
                &front::source::short_number(w),
                "expected a weight >= 0",
            ));
        }
        front::in_range("objective.outside_lane_weight", w, 0.0, 1e6, "")?;
        let w = raw.objective.rudder_change_weight;
        if !(w.is_finite() && w >= 0.0) {
            return Err(bad(
                "objective.rudder_change_weight",
                &front::source::short_number(w),
                "expected a weight >= 0 [m s per degree of order change]",
            ));
        }
        front::in_range("objective.rudder_change_weight", w, 0.0, 1e6, "m s/deg")?;

        let mut passages = Vec::new();
        for (key, p) in &raw.passage {
            let direction = match p.lane {
                Lane::Northbound => Direction::Northbound,
                Lane::Southbound => Direction::Southbound,
            };
            let start = LatLon {
                lat: p.start_lat_deg,
                lon: p.start_lon_deg,
            };
            if !start.is_valid() {
                return Err(bad(
                    &format!("passage.{key}.start_lat_deg"),
                    &format!("{}, {}", start.lat, start.lon),
                    "expected a valid latitude and longitude",
                ));
            }
            if !waterway.tss_bbox().contains(start) {
                return Err(bad(
                    &format!("passage.{key}.start_lat_deg"),
                    &format!("{}, {}", start.lat, start.lon),
                    "the start lies outside the traffic separation scheme",
                ));
            }
            let local = waterway.to_local(start);
            if waterway.land().contains(local) {
                return Err(bad(
                    &format!("passage.{key}.start_lat_deg"),
                    &format!("{}, {}", start.lat, start.lon),
                    "the start lies on land",
                ));
            }
            if !(p.duration_s.is_finite() && p.duration_s > 0.0) {
                return Err(bad(
                    &format!("passage.{key}.duration_s"),
                    &front::source::short_number(p.duration_s),
                    "expected a duration > 0",
                ));
            }
            front::in_range(
                &format!("passage.{key}.duration_s"),
                p.duration_s,
                c.hold_s,
                MAX_DURATION_S,
                "s (at least one control.hold_s)",
            )?;
            if p.duration_s / c.dt_s > MAX_PASSAGE_STEPS {
                return Err(bad(
                    &format!("passage.{key}.duration_s"),
                    &p.duration_s,
                    &format!(
                        "expected at most {MAX_PASSAGE_STEPS} integration steps (duration_s / control.dt_s = {})",
                        p.duration_s / c.dt_s
                    ),
                ));
            }
            passages.push(PassageDef {
                key: key.clone(),
                direction,
                start,
                duration: p.duration_s,
            });
        }

        let mut conditions_si = std::collections::BTreeMap::new();
        for (key, cnd) in &raw.condition {
            let c = cnd.check(&format!("condition.{key}."))?;
            conditions_si.insert(key.clone(), c);
        }
        if raw.case.is_empty() {
            return Err(bad(
                "case",
                &"[]",
                "the scenario matrix is empty: add at least one [[case]]",
            ));
        }
        let mut cases = Vec::new();
        for (i, row) in raw.case.iter().enumerate() {
            let f = |k: &str| format!("case[{i}].{k}");
            if !raw.passage.contains_key(&row.passage) {
                let keys: Vec<_> = raw.passage.keys().collect();
                return Err(FieldError::new(
                    f("passage"),
                    front::source::quoted(&row.passage),
                    format!("no such passage (have: {})", join(&keys)),
                )
                .with_candidates(&keys)
                .into());
            }
            let conditions = *conditions_si.get(&row.condition).ok_or_else(|| {
                let keys: Vec<_> = raw.condition.keys().collect();
                FieldError::new(
                    f("condition"),
                    front::source::quoted(&row.condition),
                    format!("no such condition (have: {})", join(&keys)),
                )
                .with_candidates(&keys)
            })?;
            let max = ship.particulars.rudder_max.to_degrees();
            if !(row.rudder_max_deg.is_finite()
                && row.rudder_max_deg > 0.0
                && row.rudder_max_deg <= max + 1e-9)
            {
                return Err(bad(
                    &f("rudder_max_deg"),
                    &row.rudder_max_deg,
                    &format!("expected 0 < rudder_max_deg <= {max} (the ship's limit)"),
                ));
            }
            // The orders lie on the control.lattice_deg grid within the bound: a bound below
            // one grid step leaves 0 as the only order, and the lattice searches panicked on
            // it (Hooke–Jeeves found no neighbour to explore).
            if row.rudder_max_deg < c.lattice_deg - 1e-9 {
                return Err(bad(
                    &f("rudder_max_deg"),
                    &row.rudder_max_deg,
                    &format!(
                        "expected control.lattice_deg = {} <= rudder_max_deg <= {max} (the ship's limit): the orders lie on the lattice within the bound",
                        c.lattice_deg
                    ),
                ));
            }
            if let Some(m) = row.max_evals {
                if m == 0 || m > MAX_EVALS {
                    return Err(bad(
                        &f("max_evals"),
                        &m,
                        &format!("expected 1 <= max_evals <= {MAX_EVALS} evaluations"),
                    ));
                }
            }
            let name = row.name.clone().unwrap_or_else(|| {
                format!("{}-{}-{}", row.passage, row.condition, row.rudder_max_deg)
            });
            front::safe_name(&f("name"), &name).map_err(|mut e| {
                if row.name.is_none() {
                    // The case has no name of its own: say where the one checked came from
                    // (rudder_max_deg = 5e-324 made a 300-character name nobody wrote).
                    e.reason.push_str(
                        " (the default name PASSAGE-CONDITION-RUDDER_MAX_DEG: give the case a name)",
                    );
                }
                e
            })?;
            let stem = front::source::file_stem(&name);
            // Compared without letter case: `N-ideal-20` and `n-ideal-20` are one file on a
            // case-insensitive file system (macOS, Windows), and the second row's files would
            // overwrite the first's.
            if let Some((j, other)) = cases.iter().enumerate().find(|(_, c): &(usize, &CaseDef)| {
                front::source::file_stem(&c.name).eq_ignore_ascii_case(&stem)
            }) {
                return Err(bad(
                    &f("name"),
                    &front::source::quoted(&name),
                    &format!(
                        "case[{j}] is named {:?}: two cases may not share a name (after making it a file name, letter case aside: {stem:?})",
                        other.name
                    ),
                ));
            }
            cases.push(CaseDef {
                name,
                passage: row.passage.clone(),
                condition: row.condition.clone(),
                conditions,
                rudder_max_deg: row.rudder_max_deg,
                max_evals: row.max_evals,
            });
        }
        let methods = raw.optimizer.methods.clone();
        if methods.is_empty() {
            return Err(bad("optimizer.methods", &"[]", "name at least one method"));
        }
        for (i, m) in methods.iter().enumerate() {
            if let Some(j) = methods[..i].iter().position(|x| x == m) {
                return Err(bad(
                    &format!("optimizer.methods[{i}]"),
                    &front::source::quoted(m.name()),
                    &format!("already listed as optimizer.methods[{j}]"),
                ));
            }
        }
        // A NaN or infinite order of a `{ schedule = [...] }` start is checked with the other
        // orders below, in the words of every door that takes a schedule
        // (`front::scenario::rudder_orders`: "expected a finite order within ±35 deg...").
        if raw.optimizer.quick_max_evals == 0 {
            return Err(bad(
                "optimizer.quick_max_evals",
                &0,
                "expected at least 1 evaluation",
            ));
        }
        // The quick budget replaces max_evals (`--quick`): the same ceiling (10 000 001 used to
        // pass and run).
        if raw.optimizer.quick_max_evals > MAX_EVALS {
            return Err(bad(
                "optimizer.quick_max_evals",
                &raw.optimizer.quick_max_evals,
                &format!("expected at most {MAX_EVALS} evaluations per method and start"),
            ));
        }
        if raw.optimizer.starts.is_empty() {
            return Err(bad("optimizer.starts", &"[]", "name at least one start"));
        }
        if raw.optimizer.max_evals == 0 {
            return Err(bad(
                "optimizer.max_evals",
                &0,
                "expected at least 1 evaluation",
            ));
        }
        if raw.optimizer.max_evals > MAX_EVALS {
            return Err(bad(
                "optimizer.max_evals",
                &raw.optimizer.max_evals,
                &format!("expected at most {MAX_EVALS} evaluations per method and start"),
            ));
        }
        let o = &raw.optimizer;
        if !(0.0..=1.0).contains(&o.beam_fraction) {
            return Err(bad(
                "optimizer.beam_fraction",
                &o.beam_fraction,
                "expected a share in [0, 1]",
            ));
        }
        if !(o.state_beam_fraction >= 0.0 && o.state_beam_fraction <= 1.0 - o.beam_fraction) {
            return Err(bad(
                "optimizer.state_beam_fraction",
                &o.state_beam_fraction,
                &format!(
                    "expected a share in [0, 1 - optimizer.beam_fraction] = [0, {}]",
                    1.0 - o.beam_fraction
                ),
            ));
        }
        // From 0.001: the cell keys are `floor(v / (cell · scale))` as i64, and a scale near
        // 1e-300 saturated them (every cell of one sign became one).
        let scale_ok = |s: f64| (0.001..=1000.0).contains(&s);
        if !scale_ok(o.state_beam_cell_scale) {
            return Err(bad(
                "optimizer.state_beam_cell_scale",
                &o.state_beam_cell_scale,
                "expected a factor in [0.001, 1000]",
            ));
        }
        if o.state_beam_cell_scales.len() > 16 {
            return Err(bad(
                "optimizer.state_beam_cell_scales",
                &format!("{} scales", o.state_beam_cell_scales.len()),
                "expected at most 16 cell scales",
            ));
        }
        if let Some((i, v)) = o
            .state_beam_cell_scales
            .iter()
            .enumerate()
            .find(|(_, v)| !scale_ok(**v))
        {
            return Err(bad(
                &format!("optimizer.state_beam_cell_scales[{i}]"),
                v,
                "expected a factor in [0.001, 1000]",
            ));
        }
        if !(0.0..=1.0).contains(&o.basin_stall_fraction) {
            return Err(bad(
                "optimizer.basin_stall_fraction",
                &o.basin_stall_fraction,
                "expected a share in [0, 1] (0: off)",
            ));
        }
        // The lane-aware horizons, the single one and the ensemble's: one range, one message.
        let turn_ok = |t: &f64| (0.0..=1800.0).contains(t);
        let turn_range = "expected a horizon in [0, 1800] s (0: rank by the partial cost)";
        if !turn_ok(&o.state_beam_turn_s) {
            return Err(bad(
                "optimizer.state_beam_turn_s",
                &o.state_beam_turn_s,
                turn_range,
            ));
        }
        // The ensemble's per-member lists: empty, or one entry per cell scale.
        let scales = o.state_beam_cell_scales.len();
        let one_per_scale = |field: &str, len: usize, what: &str| {
            if len == 0 || len == scales {
                return Ok(());
            }
            Err(bad(
                &format!("optimizer.{field}"),
                &format!("{len} {what}s"),
                &format!(
                    "expected one {what} per entry of optimizer.state_beam_cell_scales ({scales})"
                ),
            ))
        };
        let turns = &o.state_beam_turns_s;
        one_per_scale("state_beam_turns_s", turns.len(), "horizon")?;
        if let Some((i, v)) = turns.iter().enumerate().find(|(_, v)| !turn_ok(v)) {
            return Err(bad(
                &format!("optimizer.state_beam_turns_s[{i}]"),
                v,
                turn_range,
            ));
        }
        one_per_scale(
            "state_beam_cell_jitters",
            o.state_beam_cell_jitters.len(),
            "jitter seed",
        )?;
        let chains = o.ils_chains.max(1);
        if !(o.race_fraction >= 0.0 && o.race_fraction * chains as f64 <= 1.0) {
            return Err(bad(
                "optimizer.race_fraction",
                &o.race_fraction,
                &format!("expected a share in [0, 1/ils_chains] = [0, 1/{chains}] (0: off)"),
            ));
        }
        // The portfolio's first phase gives every start, random start and CMA-ES run at least
        // one evaluation, whatever the budget: more runs than the smallest budget overran it
        // (`random:100000` under 300 evaluations made 100 021), `cma_runs = 1000000` ran on
        // for minutes and `cma_runs = 9223372036854775807` panicked (capacity overflow).
        if methods.contains(&front::scenario::Method::Portfolio) {
            let mut runs = o.cma_runs;
            for st in &o.starts {
                runs = runs.saturating_add(match st {
                    StartSection::Random(k) => *k,
                    _ => 1,
                });
            }
            let starts = runs - o.cma_runs;
            let mut budget = (o.quick_max_evals, "optimizer.quick_max_evals".to_string());
            for case in &cases {
                let b = match case.max_evals {
                    Some(m) => (m, format!("the max_evals of case {}", case.name)),
                    None => (o.max_evals, "optimizer.max_evals".to_string()),
                };
                if b.0 < budget.0 {
                    budget = b;
                }
            }
            if runs > budget.0 {
                let (field, value) = if o.cma_runs > 0 && starts <= budget.0 {
                    ("optimizer.cma_runs", o.cma_runs.to_string())
                } else {
                    (
                        "optimizer.starts",
                        front::source::quoted(&format!("{starts} runs")),
                    )
                };
                return Err(bad(
                    field,
                    &value,
                    &format!(
                        "expected at most {} portfolio runs, one evaluation each of the smallest budget ({} = {}); the starts (random:N counted N times) and optimizer.cma_runs make {runs}",
                        budget.0, budget.1, budget.0
                    ),
                ));
            }
        }
        let hj = raw.optimizer.hj_initial_step_deg / raw.control.lattice_deg;
        // At most 90 deg, as the Powell step (1e308 used to pass: a whole multiple of the
        // lattice in floating point).
        if !(hj >= 1.0
            && (hj - hj.round()).abs() < 1e-9
            && raw.optimizer.hj_initial_step_deg <= 90.0)
        {
            return Err(bad(
                "optimizer.hj_initial_step_deg",
                &raw.optimizer.hj_initial_step_deg,
                &format!(
                    "expected a whole multiple (>= 1) of control.lattice_deg = {}, at most 90 deg",
                    raw.control.lattice_deg
                ),
            ));
        }
        if !(raw.optimizer.powell_initial_step_deg.is_finite()
            && raw.optimizer.powell_initial_step_deg > 0.0
            && raw.optimizer.powell_initial_step_deg <= 90.0)
        {
            return Err(bad(
                "optimizer.powell_initial_step_deg",
                &raw.optimizer.powell_initial_step_deg,
                "expected a step in (0, 90] deg",
            ));
        }
        // Explicit schedules must fit every case: one order per hold, within its rudder bound.
        let hold = raw.control.hold_s;
        for (i, st) in raw.optimizer.starts.iter().enumerate() {
            let StartSection::Schedule(schedule) = st else {
                continue;
            };
            for case in &cases {
                let Some(p) = passages.iter().find(|p| p.key == case.passage) else {
                    continue;
                };
                let steps = (p.duration / raw.control.dt_s).round();
                let orders = (steps * raw.control.dt_s / hold).ceil() as usize;
                if schedule.len() != orders {
                    return Err(bad(
                        &format!("optimizer.starts[{i}].schedule"),
                        &front::source::quoted(&format!("{} orders", schedule.len())),
                        &format!(
                            "case {} needs {orders} orders (one per {hold} s hold)",
                            case.name
                        ),
                    ));
                }
                // The same check and wording as every other door that takes a schedule.
                front::scenario::rudder_orders(schedule, case.rudder_max_deg, &case.name, |j| {
                    format!("optimizer.starts[{i}].schedule[{j}]")
                })?;
            }
        }
        Ok(Scenario {
            file: file.into(),
            raw,
            ship,
            waterway,
            passages,
            cases,
            methods,
            n,
        })
    }

    /// The case's objective as the searches see it: [`Scenario::passage`] with the lane-aware
    /// cost-to-go of `optimizer.state_beam_turn_s` when that is set, or of the longest of
    /// `optimizer.state_beam_turns_s` (each member of the DP ensemble passes its own
    /// horizon, [`Scenario::state_beam_horizons`]); read only by the state beam's Estimate
    /// ranking, [`Scenario::state_beam`]: the cost is the same bit for bit.
    pub fn search_passage(&self, case: &CaseDef) -> Passage<'_> {
        let mut p = self.passage(case);
        let o = &self.raw.optimizer;
        let turn_s = if o.state_beam_turn_s > 0.0 {
            o.state_beam_turn_s
        } else {
            o.state_beam_turns_s.iter().copied().fold(0.0, f64::max)
        };
        if turn_s > 0.0 {
            p.turn_model = Some(p.turn_model(case.rudder_max_deg, turn_s));
        }
        p
    }

    /// The state beam's settings from `[optimizer]`: the cell scale, and the Estimate ranking
    /// (by [`Scenario::search_passage`]'s cost-to-go) when `state_beam_turn_s` is set, else
    /// the partial cost. Its budget is the portfolio's share.
    pub fn state_beam(&self) -> optim::StateBeam {
        let o = &self.raw.optimizer;
        optim::StateBeam {
            cell_scale: o.state_beam_cell_scale,
            ranking: if o.state_beam_turn_s > 0.0 {
                optim::Ranking::Estimate
            } else {
                optim::Ranking::Partial
            },
            ..optim::StateBeam::default()
        }
    }

    /// The horizons of the DP ensemble's members in holds (`optimizer.state_beam_turns_s` over
    /// `control.hold_s`; 0: the partial cost), for [`optim::Portfolio::state_beam_horizons`].
    pub fn state_beam_horizons(&self) -> Vec<f64> {
        let hold = self.raw.control.hold_s;
        let o = &self.raw.optimizer;
        o.state_beam_turns_s.iter().map(|t| t / hold).collect()
    }

    /// The objective of one case.
    pub fn passage(&self, case: &CaseDef) -> Passage<'_> {
        // Cases were validated against the passage keys.
        let p = self
            .passages
            .iter()
            .find(|p| p.key == case.passage)
            .unwrap_or(&self.passages[0]);
        let lane = self.waterway.lane(p.direction);
        let centre = lane.centre_line();
        let pos = centre.locate(self.waterway.to_local(p.start));
        let start = centre.point_at(pos.chainage);
        let psi = centre.course_at(pos.chainage);
        let u = shipdyn::units::kn_to_mps(self.raw.ship.speed_kn);
        let xg = self.ship.particulars.xg;
        // The centre of gravity starts on the centre line.
        let mut init = ShipState::straight(u, psi, self.n);
        init.x = start.x - xg * psi.cos();
        init.y = start.y - xg * psi.sin();
        let dt = self.raw.control.dt_s;
        let pp = &self.ship.particulars;
        let hull = HullOutline::pointed(pp.lpp * 1.03, pp.beam)
            .or_else(|_| HullOutline::pointed(pp.lpp, pp.beam))
            .expect("particulars were validated positive");
        Passage {
            ship: &self.ship,
            lane,
            land: self.waterway.land(),
            hull,
            env: Uniform(case.conditions),
            init,
            n: self.n,
            hold: self.raw.control.hold_s,
            dt,
            steps: (p.duration / dt).round() as usize,
            outside_weight: self.raw.objective.outside_lane_weight,
            rudder_change_weight: self.raw.objective.rudder_change_weight,
            state_cells: objective::STATE_CELLS,
            cost_to_go_s: objective::COST_TO_GO_S,
            turn_model: None,
        }
    }

    /// The matrix with the quick budget (`optimizer.quick_max_evals` instead of `max_evals`),
    /// for CI tests and `shiproute optimize --quick`.
    pub fn quick(mut self) -> Scenario {
        self.raw.optimizer.max_evals = self.raw.optimizer.quick_max_evals;
        for c in &mut self.cases {
            c.max_evals = None;
        }
        for c in &mut self.raw.case {
            c.max_evals = None;
        }
        self
    }

    /// The evaluation budget of `case` per method and start: its own `max_evals` or the
    /// scenario's `optimizer.max_evals`.
    pub fn max_evals(&self, case: &CaseDef) -> usize {
        case.max_evals.unwrap_or(self.raw.optimizer.max_evals)
    }

    /// Evaluation budget of one (case × method) row as `(runs, max_evals)`: the row may use
    /// `runs × max_evals` evaluations. Hooke–Jeeves and Powell run `max_evals` from each of
    /// the case's starts (`zero`, `pilot`, explicit schedules, plus the nested start of a case
    /// nested above another); the portfolio shares one `max_evals` among all its runs.
    pub fn row_budget(&self, case: usize, method: MethodKind) -> (usize, usize) {
        let m = self.max_evals(&self.cases[case]);
        match method {
            MethodKind::Portfolio => (1, m),
            _ => {
                let nested = usize::from(!self.nested_below(case).is_empty());
                let starts = self.starts(&self.cases[case]).0.len() + nested;
                (starts.max(1), m)
            }
        }
    }

    /// Runs every (case × method) in parallel on the current rayon pool; rows come back in
    /// matrix order (case-major, then method) whatever the thread count.
    pub fn run(&self) -> Result<Vec<CaseRun>, ScenarioError> {
        self.run_with_progress(&|_| {})
    }

    /// Like [`Scenario::run`], calling `done(row_index)` as each row finishes.
    pub fn run_with_progress(
        &self,
        done: &(dyn Fn(usize) + Sync),
    ) -> Result<Vec<CaseRun>, ScenarioError> {
        self.run_observed(done, &|_, _| {})
    }

    /// The cases whose best schedules start case `c` (**nested bounds**): same passage and
    /// condition, a smaller rudder limit. Every schedule of such a case is feasible for `c`
    /// and costs the same there, so `c` is never reported worse than them.
    pub fn nested_below(&self, c: usize) -> Vec<usize> {
        let me = &self.cases[c];
        (0..self.cases.len())
            .filter(|&o| {
                let d = &self.cases[o];
                o != c
                    && d.passage == me.passage
                    && d.condition == me.condition
                    && d.rudder_max_deg < me.rudder_max_deg
            })
            .collect()
    }

    /// Like [`Scenario::run_with_progress`], also calling `evaluated(row_index, cost)` after
    /// every objective evaluation (from the worker threads, so keep it cheap: counters, no
    /// I/O). For progress display only: the results are those of [`Scenario::run`].
    ///
    /// Cases run in **chains**: the cases of one passage and condition form a chain, run in
    /// increasing rudder limit, and a case starts from the best schedule (over all methods) of
    /// the cases nested below it ([`Scenario::nested_below`], start `nested:CASE`). Chains run
    /// concurrently, and so do the methods of a case; a case waits only for its own chain, so a
    /// long case elsewhere in the matrix does not hold it up. The rows depend only on the
    /// scenario, not on the thread count or the order in which chains finish.
    pub fn run_observed(
        &self,
        done: &(dyn Fn(usize) + Sync),
        evaluated: &(dyn Fn(usize, f64) + Sync),
    ) -> Result<Vec<CaseRun>, ScenarioError> {
        let slots: Vec<std::sync::Mutex<Option<CaseRun>>> = (0..self.rows())
            .map(|_| std::sync::Mutex::new(None))
            .collect();
        let keep = |i: usize, run: CaseRun| -> Result<(), ScenarioError> {
            *slots[i].lock().unwrap_or_else(|e| e.into_inner()) = Some(run);
            done(i);
            Ok(())
        };
        self.run_resumable(vec![None; self.rows()], &keep, evaluated)?;
        Ok(slots
            .into_iter()
            .filter_map(|m| m.into_inner().unwrap_or_else(|e| e.into_inner()))
            .collect())
    }

    /// Rows of the matrix: cases × methods.
    pub fn rows(&self) -> usize {
        self.cases.len() * self.methods.len()
    }

    /// The engine of [`Scenario::run_observed`], for runs that write each row as it finishes
    /// and resume after an interruption. `prior[i]` is row `i` (matrix order) when it finished
    /// in an earlier run of the same scenario: it is not run again, and its best schedule is
    /// what a case nested above it starts from, exactly as if it had just been computed (so a
    /// resumed matrix gives the rows of an uninterrupted one, bit for bit, provided the prior
    /// results carry their numbers exactly). Each row that runs is handed to `finished` (from
    /// a worker thread) as soon as it is done; an error from `finished` stops the run after
    /// the rows running concurrently with it. Returns every row's result in matrix order.
    pub fn run_resumable<E: From<ScenarioError> + Send>(
        &self,
        prior: Vec<Option<CaseResult>>,
        finished: &(dyn Fn(usize, CaseRun) -> Result<(), E> + Sync),
        evaluated: &(dyn Fn(usize, f64) + Sync),
    ) -> Result<Vec<CaseResult>, E> {
        use rayon::prelude::*;
        let nm = self.methods.len();
        if prior.len() != self.rows() {
            return Err(ScenarioError::run(format!(
                "{}: {} prior rows given, the matrix has {}",
                self.file,
                prior.len(),
                self.rows()
            ))
            .into());
        }
        // Chains in order of their first case; cases in a chain by rudder limit, then file
        // order (equal limits are not nested, so their order does not matter).
        let mut chains: Vec<Vec<usize>> = Vec::new();
        for c in 0..self.cases.len() {
            let me = &self.cases[c];
            match chains.iter_mut().find(|ch| {
                let o = &self.cases[ch[0]];
                o.passage == me.passage && o.condition == me.condition
            }) {
                Some(ch) => ch.push(c),
                None => chains.push(vec![c]),
            }
        }
        for ch in &mut chains {
            ch.sort_by(|&a, &b| {
                self.cases[a]
                    .rudder_max_deg
                    .total_cmp(&self.cases[b].rudder_max_deg)
                    .then(a.cmp(&b))
            });
        }
        // Longest chains first, by evaluation budget × rudder orders (a proxy for the
        // simulated steps): a long case handed out last kept the other threads idle at the
        // end (2 threads: 26.0 s wall for 46.9 CPU-s with the 36-order case last). Each
        // chain is its own task (`with_max_len(1)`), and rows are gathered by index, so the
        // order changes nothing but the schedule. The sort is stable: ties keep file order.
        chains.sort_by_key(|ch| std::cmp::Reverse(self.chain_work(ch)));
        let prior = &prior;
        let out: Vec<Result<Vec<(usize, CaseResult)>, E>> = chains
            .par_iter()
            .with_max_len(1)
            .map(|ch| {
                // rows of this chain so far (prior or just run), in chain order
                let mut got: Vec<(usize, CaseResult)> = Vec::new();
                for &c in ch {
                    let below = self.nested_below(c);
                    let mut best: Option<&CaseResult> = None;
                    for (i, r) in &got {
                        if below.contains(&(i / nm)) && best.is_none_or(|b| r.cost < b.cost) {
                            best = Some(r);
                        }
                    }
                    let extra: Vec<(String, Vec<f64>)> = best
                        .map(|b| (format!("nested:{}", b.name), b.rudder_schedule_deg.clone()))
                        .into_iter()
                        .collect();
                    let rows: Vec<Result<CaseResult, E>> = (0..nm)
                        .into_par_iter()
                        .map(|m| {
                            let i = c * nm + m;
                            if let Some(r) = &prior[i] {
                                return Ok(r.clone());
                            }
                            let run = self.run_case_with(
                                &self.cases[c],
                                self.methods[m],
                                &extra,
                                &|cost| evaluated(i, cost),
                            )?;
                            let result = run.result.clone();
                            finished(i, run)?;
                            Ok(result)
                        })
                        .collect();
                    for (m, r) in rows.into_iter().enumerate() {
                        got.push((c * nm + m, r?));
                    }
                }
                Ok(got)
            })
            .collect();
        let mut rows: Vec<Option<CaseResult>> = (0..self.rows()).map(|_| None).collect();
        for ch in out {
            for (i, r) in ch? {
                rows[i] = Some(r);
            }
        }
        Ok(rows.into_iter().flatten().collect())
    }

    /// The work of one case for scheduling the matrix: its evaluation budget times its
    /// number of rudder orders (an evaluation simulates up to that many holds).
    pub fn case_work(&self, case: &CaseDef) -> usize {
        self.max_evals(case)
            .saturating_mul(self.passage(case).orders())
    }

    /// The work of a chain of cases: the sum of its cases' [`Scenario::case_work`].
    fn chain_work(&self, chain: &[usize]) -> usize {
        chain
            .iter()
            .map(|&c| self.case_work(&self.cases[c]))
            .fold(0, usize::saturating_add)
    }

    /// Optimises one case with one method (no nested start).
    pub fn run_case(&self, case: &CaseDef, method: MethodKind) -> Result<CaseRun, ScenarioError> {
        self.run_case_observed(case, method, &|_| {})
    }

    /// Like [`Scenario::run_case`], calling `evaluated(cost)` after every objective evaluation.
    pub fn run_case_observed(
        &self,
        case: &CaseDef,
        method: MethodKind,
        evaluated: &(dyn Fn(f64) + Sync),
    ) -> Result<CaseRun, ScenarioError> {
        self.run_case_with(case, method, &[], evaluated)
    }

    /// The start points of a case: `(label, schedule)` for `zero`, `pilot` and explicit
    /// schedules in file order, and the number of seeded random starts (`random:N`, summed).
    pub fn starts(&self, case: &CaseDef) -> (Vec<(String, Vec<f64>)>, usize) {
        let passage = self.passage(case);
        let n = passage.orders();
        let lattice = self.raw.control.lattice_deg;
        let mut out = Vec::new();
        let mut random = 0;
        for st in &self.raw.optimizer.starts {
            match st {
                StartSection::Pilot => out.push((
                    st.label(),
                    passage.pilot_start(lattice, case.rudder_max_deg),
                )),
                StartSection::Random(k) => random += k,
                StartSection::Zero => out.push((st.label(), vec![0.0; n])),
                StartSection::Schedule(schedule) => out.push((st.label(), schedule.clone())),
            }
        }
        (out, random)
    }

    /// Optimises one case with one method, with `extra` starts (label, schedule) after the
    /// scenario's own.
    pub fn run_case_with(
        &self,
        case: &CaseDef,
        method: MethodKind,
        extra: &[(String, Vec<f64>)],
        evaluated: &(dyn Fn(f64) + Sync),
    ) -> Result<CaseRun, ScenarioError> {
        let t0 = Instant::now();
        let o = &self.raw.optimizer;
        let passage = self.search_passage(case);
        let n = passage.orders();
        let lattice = self.raw.control.lattice_deg;
        let max = case.rudder_max_deg;
        let optim_err =
            |e: optim::Error| ScenarioError::input(format!("{}: optimizer: {e}", self.file));
        let bounds = Bounds::uniform(n, -max, max).map_err(optim_err)?;
        let (mut starts, random) = self.starts(case);
        starts.extend(extra.iter().cloned());
        // Bit-identical to `passage.cost`, resuming each trial from its first changed hold.
        let cache = optim::StagedCache::new(&passage, PREFIX_CACHE_SLOTS);
        let f = |x: &[f64]| {
            let c = cache.cost(x);
            evaluated(c);
            c
        };
        // The same cost where a search only asks "below this bound?": a rejected trial stops
        // once its cost so far reaches the bound (the same decisions, less simulation).
        let below = |x: &[f64], bound: f64| {
            let c = cache.cost_below(x, bound);
            evaluated(c);
            c
        };
        let max_evals = self.max_evals(case);
        let points: Vec<Vec<f64>> = starts.iter().map(|(_, x)| x.clone()).collect();
        let (x, evaluations, best_start, quality, convergence) = match method {
            MethodKind::HookeJeeves | MethodKind::Powell => {
                let ms = if method == MethodKind::HookeJeeves {
                    let hj = HookeJeeves {
                        initial_step: o.hj_initial_step_deg,
                        lattice: Some(lattice),
                        max_evals,
                        ..HookeJeeves::default()
                    };
                    multi_start(&hj, &f, &points, Some(&bounds))
                } else {
                    let pw = Powell {
                        initial_step: o.powell_initial_step_deg,
                        max_evals,
                        ftol: 1e-6,
                        ..Powell::default()
                    };
                    multi_start(&pw, &f, &points, Some(&bounds))
                }
                .map_err(optim_err)?;
                let best = ms.best();
                let evaluations: usize = ms.runs.iter().map(|r| r.evaluations).sum();
                let thresh = within_1pct(best.f);
                let quality = Quality {
                    runs: ms.runs.len(),
                    runs_within_1pct: ms.runs.iter().filter(|r| r.f <= thresh).count(),
                    certified: None,
                    best_method: method.name().into(),
                };
                // One trace: the runs laid end to end.
                let mut pts = Vec::new();
                let (mut spent, mut fb) = (0, f64::INFINITY);
                for r in &ms.runs {
                    for h in &r.history {
                        if h.best_f < fb {
                            fb = h.best_f;
                            pts.push((spent + h.evaluations, fb));
                        }
                    }
                    spent += r.evaluations;
                }
                pts.push((spent, fb));
                let trace = optim::MethodTrace {
                    method: method.name(),
                    points: pts,
                };
                (
                    best.x.clone(),
                    evaluations,
                    starts[ms.best_index].0.clone(),
                    quality,
                    vec![trace],
                )
            }
            MethodKind::Portfolio => {
                let pf = optim::Portfolio {
                    max_evals,
                    seed: o.seed,
                    lattice,
                    hj_initial_step: o.hj_initial_step_deg,
                    random_starts: random,
                    cma_runs: o.cma_runs,
                    ils_chains: o.ils_chains,
                    beam_fraction: o.beam_fraction,
                    state_beam_fraction: o.state_beam_fraction,
                    state_beam: self.state_beam(),
                    state_beam_scales: o.state_beam_cell_scales.clone(),
                    state_beam_horizons: self.state_beam_horizons(),
                    state_beam_jitters: o.state_beam_cell_jitters.clone(),
                    basin_stall: o.basin_stall_fraction,
                    race_fraction: o.race_fraction,
                    ..optim::Portfolio::default()
                };
                let st: Vec<optim::Start> = starts
                    .iter()
                    .map(|(label, x)| optim::Start {
                        label: label.clone(),
                        x: x.clone(),
                    })
                    .collect();
                let r = pf
                    .minimize_sequential_bounded(f, below, &passage, &st, &bounds)
                    .map_err(optim_err)?;
                let best = &r.runs[r.best_run];
                let quality = Quality {
                    runs: r.runs.len(),
                    runs_within_1pct: r.runs_within_1pct,
                    certified: Some(r.certified),
                    best_method: best.method.into(),
                };
                (r.x, r.evaluations, best.start.clone(), quality, r.traces)
            }
        };
        let (cost, record) = passage.record(&x);
        let mut summary = CaseResult::new(
            self,
            case,
            method,
            &passage,
            &x,
            cost,
            &record,
            evaluations,
            t0.elapsed().as_secs_f64(),
        );
        summary.best_start = best_start;
        summary.quality = quality;
        Ok(CaseRun {
            result: summary,
            record,
            convergence,
            cache: cache.stats(),
        })
    }

    /// Checks a given schedule against a case, as [`Scenario::evaluate`] does: one order per
    /// hold, each finite and within the case's rudder bound
    /// ([`front::scenario::rudder_orders`], the one wording of the bound). `field` names the
    /// schedule in the message (`--schedule` for the CLI, `x` for Python), so that every door
    /// says the same thing about the same schedule.
    pub fn check_schedule(
        &self,
        case: &CaseDef,
        schedule_deg: &[f64],
        field: &str,
    ) -> Result<(), FieldError> {
        let passage = self.passage(case);
        let n = passage.orders();
        if schedule_deg.len() != n {
            return Err(FieldError::new(
                field,
                format!("{} orders", schedule_deg.len()),
                format!(
                    "case {} needs {n} orders (one per {} s hold)",
                    case.name, passage.hold
                ),
            ));
        }
        front::scenario::rudder_orders(schedule_deg, case.rudder_max_deg, &case.name, |j| {
            format!("{field}[{j}]")
        })
    }

    /// Evaluates a given schedule on a case (the `shiproute evaluate` command): checks its
    /// length and bound ([`Scenario::check_schedule`], the field named `schedule` in this
    /// file) and records the passage.
    pub fn evaluate(&self, case: &CaseDef, schedule_deg: &[f64]) -> Result<CaseRun, ScenarioError> {
        let t0 = Instant::now();
        self.check_schedule(case, schedule_deg, "schedule")
            .map_err(|e| Problem::from(e).in_file(&self.file))?;
        let passage = self.passage(case);
        let (cost, record) = passage.record(schedule_deg);
        let mut summary = CaseResult::new(
            self,
            case,
            MethodKind::Portfolio,
            &passage,
            schedule_deg,
            cost,
            &record,
            1,
            t0.elapsed().as_secs_f64(),
        );
        summary.optimizer = "given".into();
        summary.best_start = "schedule".into();
        summary.quality.best_method = "given".into();
        Ok(CaseRun {
            result: summary,
            record,
            convergence: Vec::new(),
            cache: optim::CacheStats::default(),
        })
    }

    /// Case by name.
    pub fn case(&self, name: &str) -> Option<&CaseDef> {
        self.cases.iter().find(|c| c.name == name)
    }

    /// The index of the case `name`, else the one message of every door that takes a case
    /// name (`shiproute evaluate --case`, Python's `Passage(scenario, case)`), the argument
    /// named `arg`: `FILE: invalid ARG = "X" (did you mean "Y"?): expected one of A, B, ...`.
    /// (Python's message used to lack the "did you mean".)
    pub fn case_index(&self, name: &str, arg: &str) -> Result<usize, String> {
        if let Some(i) = self.cases.iter().position(|c| c.name == name) {
            return Ok(i);
        }
        let names: Vec<&str> = self.cases.iter().map(|c| c.name.as_str()).collect();
        let hint = front::source::did_you_mean(name, &names)
            .map(|s| format!(" (did you mean {s:?}?)"))
            .unwrap_or_default();
        Err(format!(
            "{}: invalid {arg} = {name:?}{hint}: expected one of {}",
            self.file,
            names.join(", ")
        ))
    }
}

/// The cost a run must reach to count as "within 1 %" of `best`.
fn within_1pct(best: f64) -> f64 {
    if best >= 0.0 {
        best * 1.01
    } else {
        best + 0.01 * best.abs()
    }
}

/// One (case × method) outcome: the report row, the recorded best trajectory and the
/// convergence traces.
#[derive(Debug, Clone)]
pub struct CaseRun {
    /// The row.
    pub result: CaseResult,
    /// The best trajectory, recorded.
    pub record: PassageRecord,
    /// Best cost against evaluations, one trace per method of the row.
    pub convergence: Vec<optim::MethodTrace>,
    /// Work of the prefix-state cache (how many holds were simulated; depends on thread
    /// timing, unlike everything else).
    pub cache: optim::CacheStats,
}

/// How trustworthy a row's best cost is.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct Quality {
    /// Independent runs (starts, random starts, CMA-ES runs, ILS chains).
    pub runs: usize,
    /// Runs whose best cost is within 1 % of the row's best.
    pub runs_within_1pct: usize,
    /// Portfolio: the final polish evaluated every single and pair move of ±1, ±2 lattice
    /// steps and every single order moved to any other value without improvement (a lattice
    /// local optimum); `None` for the other methods.
    pub certified: Option<bool>,
    /// Method of the run that found the point the polish started from.
    pub best_method: String,
}

/// One row of the results (the JSON of `shiproute optimize --json`, per case and method).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CaseResult {
    /// Case name.
    pub name: String,
    /// Passage key (`N` or `S`).
    pub passage: String,
    /// Condition key.
    pub condition: String,
    /// Rudder bound \[deg\].
    pub rudder_max_deg: f64,
    /// `portfolio`, `hooke-jeeves` or `powell` (`given` for `shiproute evaluate`).
    pub optimizer: String,
    /// Cost of the best schedule \[m s\].
    pub cost: f64,
    /// Time-mean |cross-track distance| of the centre of gravity \[m\].
    pub mean_abs_xte_m: f64,
    /// Largest |cross-track distance| \[m\].
    pub max_abs_xte_m: f64,
    /// Time during which part of the hull is outside the lane \[s\].
    pub time_outside_lane_s: f64,
    /// Largest distance of a hull vertex outside the lane \[m\].
    pub max_hull_outside_lane_m: f64,
    /// The whole hull stays inside the lane for the whole passage.
    pub within_lane: bool,
    /// The centre of gravity stays inside the lane for the whole passage.
    pub cg_within_lane: bool,
    /// Smallest hull clearance to land \[m\] (capped at 2000).
    pub min_land_clearance_m: f64,
    /// Objective evaluations (all starts).
    pub evaluations: usize,
    /// Label of the start (or run: `random:3`, `cma:0`, `best-1`, `nested:N-ideal-20`) that
    /// led to the best schedule.
    pub best_start: String,
    /// Wall time of this row \[s\].
    pub wall_s: f64,
    /// Each order holds this long \[s\].
    pub hold_s: f64,
    /// The best rudder orders \[deg\], one per hold.
    pub rudder_schedule_deg: Vec<f64>,
    /// Sign changes between consecutive non-zero orders.
    pub rudder_reversals: usize,
    /// Σ |δ_k − δ_{k−1}| from amidships \[deg\].
    pub total_order_change_deg: f64,
    /// Weight of the rudder-activity term used \[m s/deg\].
    pub rudder_change_weight: f64,
    /// Propeller speed held \[rpm\].
    pub propeller_rpm: f64,
    /// Search quality.
    pub quality: Quality,
}

impl CaseResult {
    #[allow(clippy::too_many_arguments)]
    fn new(
        sc: &Scenario,
        case: &CaseDef,
        method: MethodKind,
        passage: &Passage,
        x: &[f64],
        cost: f64,
        rec: &PassageRecord,
        evaluations: usize,
        wall_s: f64,
    ) -> CaseResult {
        let dt = passage.dt;
        let nrec = rec.xte.len();
        let duration = dt * (nrec.saturating_sub(1)) as f64;
        let mut integral = 0.0;
        for k in 1..nrec {
            integral += 0.5 * dt * (rec.xte[k - 1].abs() + rec.xte[k].abs());
        }
        let outside_steps = rec.hull_inside.iter().filter(|b| !**b).count();
        CaseResult {
            name: case.name.clone(),
            passage: case.passage.clone(),
            condition: case.condition.clone(),
            rudder_max_deg: case.rudder_max_deg,
            optimizer: method.name().into(),
            cost,
            mean_abs_xte_m: if duration > 0.0 {
                integral / duration
            } else {
                0.0
            },
            max_abs_xte_m: rec.xte.iter().fold(0.0f64, |a, b| a.max(b.abs())),
            time_outside_lane_s: outside_steps as f64 * dt,
            max_hull_outside_lane_m: rec.hull_outside.iter().fold(0.0f64, |a, b| a.max(*b)),
            within_lane: outside_steps == 0,
            cg_within_lane: rec.cg_outside.iter().all(|d| *d == 0.0),
            min_land_clearance_m: rec
                .land_clearance
                .iter()
                .fold(f64::INFINITY, |a, b| a.min(*b)),
            evaluations,
            best_start: String::new(),
            wall_s,
            hold_s: passage.hold,
            rudder_schedule_deg: x.to_vec(),
            rudder_reversals: Passage::reversals(x),
            total_order_change_deg: passage.total_order_change_deg(x),
            rudder_change_weight: passage.rudder_change_weight,
            propeller_rpm: shipdyn::units::rps_to_rpm(sc.n),
            quality: Quality::default(),
        }
    }
}
