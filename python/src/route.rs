//! Weather routing (the `route` crate): `route(scenario)` runs a routing scenario as
//! `shiproute route --json` does and returns the same keys; `read_weather(path)` returns the
//! variables of a GRIB2 or CF NetCDF file as numpy arrays, for cross-checks with xarray.

use std::path::PathBuf;

use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::conv::{scenario_arg, to_py};
use crate::errors::{front_err, input_error};

/// The scenario: a TOML path, or a dict of the same schema (paths in it relative to
/// `base_dir`, default the current folder). Messages are the CLI's; a dict's name the field
/// without a line and column.
fn load(scenario: &Bound<'_, PyAny>, base_dir: Option<PathBuf>) -> PyResult<route::Scenario> {
    let arg = scenario_arg(scenario, base_dir, "a routing scenario")?;
    arg.source()
        .and_then(|(src, base)| route::scenario::from_source(&src, &base))
        .map_err(front_err)
}

/// Runs a weather-routing scenario (seed 001): per case (direction x departure) the great
/// circle, the seed's Powell from it and the optimised route (DP lattice, then Powell).
///
/// scenario: path to a routing TOML (e.g. scenarios/transpacific.toml) or a dict of the same
/// schema; threads: worker threads (default all cores; the result is bit-identical for any
/// number); mcap_dir: write CASE.mcap per case there (the optimised voyage with the weather
/// met, as `shiproute route` writes it); quick: the scenario's quick budget (CLI --quick);
/// base_dir: the folder relative paths of a dict resolve against.
///
/// Returns {"scenario", "cases": [{"name", "direction", "departure_utc", "great_circle",
/// "seed_powell", "optimized": {"fuel_t", "distance_nm", "time_h", "mean_bhp_kw", "max_hs_m",
/// "max_xte_m", "rpm", "feasible", "infeasible", "offsets_nm", "waypoints", "fixed_leg"},
/// "dp_fuel_t", "dp_offsets_nm",
/// "dp_waypoints", "saving_t", "saving_pct", "evaluations"}]}: the keys of `--json`. The GIL
/// is released during the run. Bad input raises InputError with the CLI's message.
#[pyfunction]
#[pyo3(name = "route")]
#[pyo3(signature = (scenario, threads = None, mcap_dir = None, quick = false, base_dir = None))]
fn route_scenario<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    threads: Option<crate::conv::Count>,
    mcap_dir: Option<PathBuf>,
    quick: bool,
    base_dir: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let sc = load(scenario, base_dir)?;
    let threads = crate::conv::threads(threads)?;
    if let Some(d) = &mcap_dir {
        front::output::prepare_dir("mcap_dir", d).map_err(front_err)?;
    }
    let report = py
        .detach(|| -> Result<route::Report, front::Error> {
            let field = route::scenario::scenario_weather(&sc)?;
            let report = route::run_scenario(&sc, &field, Some(threads), quick)?;
            if let Some(d) = &mcap_dir {
                let setup = route::scenario::Setup::new(&sc, quick)?;
                for c in &report.cases {
                    let name = format!("{}.mcap", front::source::file_stem(&c.name));
                    recording::ocean::write_case(&d.join(name), &sc, &field, &setup, c)
                        .map_err(|e| front::Error::run(format!("{e:#}")))?;
                }
            }
            Ok(report)
        })
        .map_err(front_err)?;
    to_py(py, &report)
}

/// The variables of one GRIB2 (.grib2/.grb2) or CF NetCDF (.nc) file as the shiproute readers
/// see them, for cross-checks with xarray or eccodes.
///
/// Returns {"variables": {name: {"lat": (nlat,) [deg, south to north], "lon": (nlon,) [deg,
/// as the grid declares them], "time": (ntime,) [s since 1970-01-01 UTC], "values": (ntime,
/// nlat, nlon) float64 with NaN where missing}}, and "lat", "lon", "time" of the first
/// variable}. A file that cannot be read raises InputError naming it.
#[pyfunction]
fn read_weather<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let vars = py
        .detach(|| weather::read_variables(&path))
        .map_err(|e| input_error(e.to_string()))?;
    let out = PyDict::new(py);
    let all = PyDict::new(py);
    let axes = |v: &weather::FileVariable| {
        let g = v.grid;
        (
            (0..g.nlat()).map(|j| g.lat(j)).collect::<Vec<f64>>(),
            (0..g.nlon()).map(|i| g.lon(i)).collect::<Vec<f64>>(),
        )
    };
    for (k, v) in vars.iter().enumerate() {
        let (lat, lon) = axes(v);
        let d = PyDict::new(py);
        let shape = (v.times.len(), lat.len(), lon.len());
        let values: Vec<f64> = v.values.iter().map(|&x| f64::from(x)).collect();
        let arr = Array3::from_shape_vec(shape, values)
            .map_err(|e| input_error(format!("{}: {}: {e}", path.display(), v.name)))?;
        if k == 0 {
            out.set_item("lat", PyArray1::from_vec(py, lat.clone()))?;
            out.set_item("lon", PyArray1::from_vec(py, lon.clone()))?;
            out.set_item("time", PyArray1::from_vec(py, v.times.clone()))?;
        }
        d.set_item("lat", PyArray1::from_vec(py, lat))?;
        d.set_item("lon", PyArray1::from_vec(py, lon))?;
        d.set_item("time", PyArray1::from_vec(py, v.times.clone()))?;
        d.set_item("values", arr.into_pyarray(py))?;
        all.set_item(&v.name, d)?;
    }
    out.set_item("variables", all)?;
    Ok(out)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(route_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(read_weather, m)?)?;
    Ok(())
}
