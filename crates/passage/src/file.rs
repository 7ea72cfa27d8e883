//! Raw scenario file: exactly what the TOML (or a JSON/dict) says, units in every key.
//! Converted to SI and checked in [`super::Scenario::from_file`].

use std::collections::BTreeMap;

use front::scenario::{Lane, Method};
use serde::Deserialize;

front::scenario_file! {
    /// A whole scenario file (after the kit's header, `name` and `description`).
    pub struct ScenarioFile {
        /// Start time of the simulated passages (RFC 3339, UTC), used for output time stamps.
        #[serde(default)]
        pub start_time_utc: Option<String>,
        /// The ship and its approach.
        pub ship: ShipSection,
        /// Waterway geometry files.
        pub waterway: WaterwaySection,
        /// Passages by key (e.g. `N`, `S`).
        pub passage: BTreeMap<String, PassageSection>,
        /// Rudder-order parametrisation and time step.
        pub control: ControlSection,
        /// Cost function settings.
        #[serde(default)]
        pub objective: ObjectiveSection,
        /// Optimiser settings.
        #[serde(default)]
        pub optimizer: OptimizerSection,
        /// Environmental conditions by key (e.g. `ideal`, `moderate`).
        pub condition: BTreeMap<String, ConditionSection>,
        /// The scenario matrix: one row per case.
        #[serde(default)]
        pub case: Vec<CaseSection>,
    }
}

/// `[ship]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipSection {
    /// Built-in ship name or path to a ship TOML (relative to the scenario file).
    pub name: String,
    /// Particular set (default `full`).
    #[serde(default = "default_scale")]
    pub scale: String,
    /// Calm-water speed whose propeller rpm is held through the passage \[kn\].
    pub speed_kn: f64,
    /// Override of the ship file's rudder rate \[deg/s\], in `[0.1, 20]`.
    pub rudder_rate_deg_s: Option<f64>,
}

fn default_scale() -> String {
    "full".to_string()
}

/// `[waterway]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaterwaySection {
    /// TSS GeoJSON (relative to the scenario file).
    pub tss_geojson: String,
    /// Land GeoJSON (relative to the scenario file).
    pub land_geojson: String,
}

/// `[passage.KEY]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassageSection {
    /// `northbound` or `southbound`: the lane whose centre line the ship keeps.
    pub lane: Lane,
    /// Start position latitude \[deg\]; the ship starts on the lane centre line nearest to it.
    pub start_lat_deg: f64,
    /// Start position longitude \[deg\].
    pub start_lon_deg: f64,
    /// Passage duration \[s\].
    pub duration_s: f64,
}

/// `[control]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlSection {
    /// Each rudder order is held this long \[s\].
    pub hold_s: f64,
    /// Rudder orders lie on this grid \[deg\] (Hooke–Jeeves lattice).
    pub lattice_deg: f64,
    /// Integration step \[s\]; must divide `hold_s`.
    pub dt_s: f64,
}

/// `[objective]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSection {
    /// Weight of the time-integrated distance of the centre of gravity outside the lane,
    /// relative to the time-integrated cross-track distance (default 10).
    #[serde(default = "default_outside_weight")]
    pub outside_lane_weight: f64,
    /// Weight of the rudder-activity term, per degree of order change \[m s/deg\]
    /// (default 0: seed 000's cost).
    #[serde(default)]
    pub rudder_change_weight: f64,
}

impl Default for ObjectiveSection {
    fn default() -> Self {
        ObjectiveSection {
            outside_lane_weight: default_outside_weight(),
            rudder_change_weight: 0.0,
        }
    }
}

fn default_outside_weight() -> f64 {
    10.0
}

/// `[optimizer]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizerSection {
    /// Methods to run on every case (the kit's serde enum): `portfolio` (the default: multi-start Hooke–Jeeves,
    /// CMA-ES, iterated local search and a certified lattice polish under one budget),
    /// `hooke-jeeves`, `powell`.
    #[serde(default = "default_methods")]
    pub methods: Vec<Method>,
    /// Objective evaluations: per case for `portfolio`, per start for `hooke-jeeves` and
    /// `powell`.
    #[serde(default = "default_max_evals")]
    pub max_evals: usize,
    /// The budget used instead of `max_evals` in quick runs (`shiproute optimize --quick`,
    /// CI tests), 1 to `MAX_EVALS` as `max_evals`.
    #[serde(default = "default_quick_max_evals")]
    pub quick_max_evals: usize,
    /// Initial Hooke–Jeeves step \[deg\] (a whole multiple of the lattice, at most 90).
    #[serde(default = "default_hj_step")]
    pub hj_initial_step_deg: f64,
    /// Initial Powell step \[deg\], in `(0, 90]`.
    #[serde(default = "default_powell_step")]
    pub powell_initial_step_deg: f64,
    /// Start points: `"zero"` (rudder amidships), `"pilot"` (a look-ahead track-keeping
    /// helmsman sampled at the hold times and snapped to the lattice), `"random:N"` (N seeded
    /// random lattice points; portfolio only) and `{ schedule = [deg, ...] }` (one order per
    /// hold). Portfolio: the starts (`random:N` counted N times) and `cma_runs` together at
    /// most the smallest budget (`quick_max_evals`, `max_evals`, a case's `max_evals`), one
    /// evaluation each at least.
    #[serde(default = "default_starts")]
    pub starts: Vec<StartSection>,
    /// Seed of every random choice of the portfolio (seeded per run, not per thread).
    #[serde(default)]
    pub seed: u64,
    /// Portfolio: independent IPOP-CMA-ES runs. Default 0: on the Bosporus matrix they never
    /// gave the best point, and their share of the budget serves the ILS chain better.
    #[serde(default = "default_cma_runs")]
    pub cma_runs: usize,
    /// Portfolio: iterated-local-search chains. Default 1 (one long chain beat two or four
    /// shorter ones by successive halving on the Bosporus matrix; with the ten-state-beam
    /// ensemble, `scenarios/bosporus.toml` races three, `race_fraction`).
    #[serde(default = "default_ils_chains")]
    pub ils_chains: usize,
    /// Portfolio: share of the budget (less the polish reserve) for the beam searches over the
    /// holds, one per base policy, in `[0, 1]`. Default 0.25.
    #[serde(default = "default_beam_fraction")]
    pub beam_fraction: f64,
    /// Portfolio: share of the budget (less the polish reserve) for the state beam (the
    /// dominance DP over hold prefixes, `optim::StateBeam`), in `[0, 1 - beam_fraction]`.
    /// Default 0 (off; `scenarios/bosporus.toml` sets it).
    #[serde(default)]
    pub state_beam_fraction: f64,
    /// Portfolio: the state beam's cell sizes as a multiple of the passage's
    /// (`passage::objective::STATE_CELLS`), in `[0.001, 1000]`. Default 1.
    #[serde(default = "default_cell_scale")]
    pub state_beam_cell_scale: f64,
    /// Portfolio: a **DP ensemble**, one state beam per cell scale (each in `[0.001, 1000]`, at
    /// most 16), splitting the state-beam share evenly; every answer is a chain candidate.
    /// Which basin a state beam ends in depends on its cell grid, so several grids are several
    /// draws. Empty (default): one state beam at `state_beam_cell_scale`.
    #[serde(default)]
    pub state_beam_cell_scales: Vec<f64>,
    /// Portfolio: **basin switching** (`optim::Portfolio::basin_stall`), as a fraction of the
    /// chains' budget in `[0, 1]`: an iterated-local-search chain that finds no better point
    /// for that many evaluations gives its basin up, and a new chain starts from the next best
    /// distinct point of the beams, the state beam(s) and Hooke–Jeeves with what is left.
    /// 0 (default): off.
    #[serde(default)]
    pub basin_stall_fraction: f64,
    /// Portfolio: the state beam's **lane-aware ranking**, a horizon in seconds in
    /// `[0, 1800]`: above 0 the state beam ranks its cells by the partial cost plus the
    /// cost-to-go of `passage::objective::TurnModel` over that horizon (a kinematic ship that
    /// turns back to the centre line ahead no faster than this ship can), instead of by the
    /// partial cost alone, so that a prefix that swings wide before a bend is not dropped as
    /// the costliest so far. 0 (default): the partial cost.
    #[serde(default)]
    pub state_beam_turn_s: f64,
    /// Portfolio: the lane-aware horizon \[s\] of each member of the DP ensemble, one per
    /// entry of `state_beam_cell_scales` (each in `[0, 1800]`; 0 ranks that member by the
    /// partial cost): a fine cell grid keeps more states apart, and a longer look-ahead can
    /// choose among them, so (cell scale, horizon) pairs are several draws. Empty (default):
    /// every member ranks by `state_beam_turn_s`.
    #[serde(default)]
    pub state_beam_turns_s: Vec<f64>,
    /// Portfolio: the cell-grid jitter of each member of the DP ensemble, one per entry of
    /// `state_beam_cell_scales` (`optim::StateBeam::cell_jitter`: 0 none, otherwise the seed
    /// of a shift of every feature's cell grid by a uniform fraction of a cell). A shifted
    /// grid merges other prefixes, so one (scale, horizon) pair with two jitters is two
    /// draws. Empty (default): no member is shifted.
    #[serde(default)]
    pub state_beam_cell_jitters: Vec<u64>,
    /// Portfolio: a **race** of the iterated-local-search chains
    /// (`optim::Portfolio::race_fraction`), as a fraction of the chains' budget in
    /// `[0, 1/ils_chains]`: every chain (one per best distinct point) first advances by that
    /// share, then the best of them goes on alone. 0 (default): successive halving.
    #[serde(default)]
    pub race_fraction: f64,
}

/// One entry of `optimizer.starts` (the kit's start points).
pub use front::scenario::Start as StartSection;

impl Default for OptimizerSection {
    fn default() -> Self {
        OptimizerSection {
            methods: default_methods(),
            max_evals: default_max_evals(),
            quick_max_evals: default_quick_max_evals(),
            hj_initial_step_deg: default_hj_step(),
            powell_initial_step_deg: default_powell_step(),
            starts: default_starts(),
            seed: 0,
            cma_runs: default_cma_runs(),
            ils_chains: default_ils_chains(),
            beam_fraction: default_beam_fraction(),
            state_beam_fraction: 0.0,
            state_beam_cell_scale: default_cell_scale(),
            state_beam_cell_scales: Vec::new(),
            basin_stall_fraction: 0.0,
            state_beam_turn_s: 0.0,
            state_beam_turns_s: Vec::new(),
            state_beam_cell_jitters: Vec::new(),
            race_fraction: 0.0,
        }
    }
}

fn default_methods() -> Vec<Method> {
    vec![Method::Portfolio]
}
fn default_max_evals() -> usize {
    2000
}
fn default_quick_max_evals() -> usize {
    1500
}
fn default_hj_step() -> f64 {
    10.0
}
fn default_powell_step() -> f64 {
    5.0
}
fn default_starts() -> Vec<StartSection> {
    vec![StartSection::Zero, StartSection::Pilot]
}
fn default_cma_runs() -> usize {
    0
}
fn default_ils_chains() -> usize {
    1
}
fn default_beam_fraction() -> f64 {
    0.25
}
fn default_cell_scale() -> f64 {
    1.0
}

/// `[condition.KEY]`: uniform wind, current and waves (the boundary's schema and ranges).
pub use front::conditions::UserConditions as ConditionSection;

/// `[[case]]`: one row of the matrix.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseSection {
    /// Case name (default `PASSAGE-CONDITION-RUDDER`).
    pub name: Option<String>,
    /// Passage key.
    pub passage: String,
    /// Condition key.
    pub condition: String,
    /// Rudder orders lie within ± this \[deg\]: from `control.lattice_deg` (the orders lie on
    /// that lattice) to the ship's limit.
    pub rudder_max_deg: f64,
    /// This case's evaluation budget instead of `optimizer.max_evals` (a case with more
    /// orders may need more); `--quick` runs use `optimizer.quick_max_evals` for every case.
    pub max_evals: Option<usize>,
}
