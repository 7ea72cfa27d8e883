//! `optimize`: the scenario matrix of `passage` (what `shiproute optimize` runs), and
//! the place reserved for MCAP output.
//!
//! A scenario is a TOML path or a dict with the same schema, loaded by `passage::load`, the
//! loader `shiproute optimize` uses: the same file gets the same message, `FILE:LINE:COL:
//! invalid FIELD = VALUE: REASON; did you mean ...`. A dict is converted to a `toml::Value`
//! (`conv::toml_value`: floats bit for bit, NaN kept so that the validation names the field,
//! nesting depth limited) and goes through the same parse and validation, its messages naming
//! the field without a line, its paths relative to `base_dir`. Loading, the run and the geographic conversion happen
//! inside `py.detach`, the run on a rayon pool of `threads` workers.
//!
//! With `mcap_dir`, the MCAP recording of every row is written there (after the run, still
//! without the GIL) by `recording::case::write_all`, the function `shiproute optimize` uses:
//! same bytes, same file names (`CASE-OPTIMIZER.mcap`).

use std::path::PathBuf;

use numpy::IntoPyArray;
use passage::{CaseRun, Scenario};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use waterway::{LatLon, Vec2};

use crate::conv::{scenario_arg, to_py, trajectory_dict, ScenarioArg};
use crate::errors::{front_err, input_error, scenario_err, simulation_error};

/// The `scenario` argument (a path, or a dict with `base_dir`) of `optimize` and `Passage`.
pub(crate) fn source(
    scenario: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
) -> PyResult<ScenarioArg> {
    scenario_arg(scenario, base_dir, "a scenario")
}

/// Loads it through the boundary's located loader (`passage::load`, the CLI's), so that a bad
/// file raises the text `shiproute optimize FILE` prints.
pub(crate) fn load(arg: &ScenarioArg) -> PyResult<passage::load::Loaded> {
    arg.source()
        .and_then(|(src, base)| passage::load::from_source(&src, &base))
        .map_err(front_err)
}

/// One (case x method) run with its trajectory's geographic positions.
type Row = (CaseRun, Vec<LatLon>);

/// Loads, runs the matrix on a pool of `threads` and converts every trajectory to latitude and
/// longitude. Runs without the GIL.
fn run(
    source: ScenarioArg,
    threads: usize,
    mcap: Option<(PathBuf, Option<u64>)>,
) -> PyResult<(Scenario, Vec<Row>)> {
    let loaded = load(&source)?;
    let sc = loaded.scenario;
    // The folder is checked (and created) once the scenario is valid and before the run, as
    // `shiproute optimize --output` and `route(mcap_dir=...)` do: one that cannot be written
    // is bad input (it used to be a SimulationError after the whole matrix had run).
    if let Some((d, _)) = &mcap {
        front::output::prepare_dir("mcap_dir", d).map_err(front_err)?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| simulation_error(format!("cannot start the worker threads: {e}")))?;
    let runs = pool.install(|| sc.run()).map_err(scenario_err)?;
    passage::load::check_costs(&runs).map_err(front_err)?;
    if let Some((dir, start_ns)) = mcap {
        let start_ns = match start_ns {
            Some(t) => t,
            None => recording::case::start_ns(&sc).map_err(input_error)?,
        };
        recording::case::write_all(&sc, &runs, start_ns, &dir)
            .map_err(|e| simulation_error(format!("{e:#}")))?;
    }
    let rows = runs
        .into_iter()
        .map(|r| {
            let t = &r.record.trajectory;
            let geo = (t.x.iter().zip(&t.y))
                .map(|(&x, &y)| sc.waterway.to_geo(Vec2::new(x, y)))
                .collect();
            (r, geo)
        })
        .collect();
    Ok((sc, rows))
}

/// One row: the `CaseResult` dict (exactly a row of the CLI's `--json`) plus `trajectory`.
fn case_dict<'py>(py: Python<'py>, run: CaseRun, geo: Vec<LatLon>) -> PyResult<Bound<'py, PyAny>> {
    let d = to_py(py, &run.result)?;
    let r = run.record;
    let t = trajectory_dict(py, r.trajectory)?;
    let lat: Vec<f64> = geo.iter().map(|g| g.lat).collect();
    let lon: Vec<f64> = geo.iter().map(|g| g.lon).collect();
    t.set_item("lat_deg", lat.into_pyarray(py))?;
    t.set_item("lon_deg", lon.into_pyarray(py))?;
    t.set_item("xte_m", r.xte.into_pyarray(py))?;
    t.set_item("cg_outside_lane_m", r.cg_outside.into_pyarray(py))?;
    t.set_item("hull_outside_lane_m", r.hull_outside.into_pyarray(py))?;
    t.set_item("hull_inside_lane", r.hull_inside.into_pyarray(py))?;
    t.set_item("land_clearance_m", r.land_clearance.into_pyarray(py))?;
    d.set_item("trajectory", t)?;
    Ok(d)
}

/// Runs a scenario matrix: every case with every optimiser, in parallel (`shiproute optimize`).
///
/// scenario: a path (str or os.PathLike) to a scenario TOML, its file paths relative to its
/// folder, or a dict with the same schema (e.g. from tomllib), its file paths relative to
/// base_dir (default: the current directory). threads: worker threads (default: all cores).
/// Runs without the GIL; the results do not depend on threads.
///
/// Returns {"scenario": name, "cases": [...]}, one case per (case x optimizer) in matrix order,
/// each the row of `shiproute optimize --json` (name, passage, condition, rudder_max_deg [deg],
/// optimizer, cost [m s], mean_abs_xte_m, max_abs_xte_m [m], time_outside_lane_s [s],
/// max_hull_outside_lane_m [m], within_lane, cg_within_lane, min_land_clearance_m [m],
/// evaluations, best_start, wall_s [s], hold_s [s], rudder_schedule_deg [deg], propeller_rpm
/// [rpm]) plus "trajectory": the best schedule's passage as float64 arrays (the trajectory
/// keys of simulate, plus lat_deg, lon_deg [deg], xte_m, cg_outside_lane_m,
/// hull_outside_lane_m, land_clearance_m [m]) and the bool array hull_inside_lane.
/// A bad scenario raises InputError (a ValueError) naming the file, field and value.
///
/// mcap_dir: when given, one MCAP recording (Foxglove) per row is written into that folder
/// (created if missing), the files `shiproute optimize` writes: CASE-OPTIMIZER.mcap.
/// start_time: RFC 3339 time of t = 0 of the recordings (default: the scenario's
/// start_time_utc, else "2026-01-01T00:00:00Z").
#[pyfunction]
#[pyo3(signature = (scenario, threads = None, base_dir = None, mcap_dir = None, start_time = None))]
fn optimize<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    threads: Option<crate::conv::Count>,
    base_dir: Option<PathBuf>,
    mcap_dir: Option<PathBuf>,
    start_time: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let threads = crate::conv::threads(threads)?;
    let source = source(scenario, base_dir)?;
    let start_ns = start_time
        .map(|s| crate::recording::start_ns(Some(s)))
        .transpose()?;
    let (sc, rows) = py.detach(|| run(source, threads, mcap_dir.map(|d| (d, start_ns))))?;
    let cases = rows
        .into_iter()
        .map(|(r, geo)| case_dict(py, r, geo))
        .collect::<PyResult<Vec<_>>>()?;
    let out = PyDict::new(py);
    out.set_item("scenario", &sc.raw.name)?;
    out.set_item("cases", cases)?;
    Ok(out)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    Ok(())
}
