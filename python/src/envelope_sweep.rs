//! `envelope(...)` and `EnvelopeSweep`: the safe-transit envelope of the `envelope` crate, what
//! `shiproute envelope` runs.
//!
//! An envelope is a TOML path or a dict with the same schema, loaded by `envelope::load` (the
//! loader of the CLI: same file, same message). `envelope()` runs the whole sweep on a rayon
//! pool without the GIL and returns the dict of `envelope.json`. `EnvelopeSweep` holds a
//! loaded envelope and runs one task (`run_task(k)`: bisection lines, or a grid point) at a
//! time without the GIL, and `gather`s the task outputs into the same dict: the pieces that
//! `shiproute.distributed` hands to Dask workers.

use std::path::PathBuf;
use std::sync::Arc;

use ::envelope::{Envelope, EnvelopeResult, TaskOutput};
use pyo3::prelude::*;
use pyo3::types::PyList;
use serde::Deserialize;

use crate::conv::{scenario_arg, to_py, toml_value};
use crate::errors::{front_err, input_error};

/// Loads an envelope from a path or a dict (paths relative to `base_dir`), without the GIL.
fn load(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
    quick: bool,
) -> PyResult<Envelope> {
    let arg = scenario_arg(scenario, base_dir, "an envelope")?;
    let env = py
        .detach(|| {
            let (src, base) = arg.source()?;
            ::envelope::load::from_source(&src, &base)
        })
        .map_err(front_err)?;
    Ok(if quick { env.quick() } else { env })
}

/// Writes the output files of `res` into `dir` (checked before the run): what the CLI writes.
fn write(
    env: &Envelope,
    res: &EnvelopeResult,
    dir: &std::path::Path,
    mcap: bool,
) -> Result<(), front::Error> {
    let wind_max = env.wind_grid_kn.last().copied().unwrap_or(1.0);
    ::envelope::write_outputs(res, dir, wind_max)
        .and_then(|_| {
            if mcap {
                ::envelope::write_boundary_mcaps(env, res, dir).map(|_| ())
            } else {
                Ok(())
            }
        })
        .map_err(front::Error::from)
}

/// A rayon pool of `threads` workers.
fn pool(threads: usize) -> Result<rayon::ThreadPool, front::Error> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| front::Error::run(format!("cannot start the worker threads: {e}")))
}

fn check_output(output: &Option<PathBuf>) -> PyResult<()> {
    match output {
        Some(d) => front::output::prepare_dir("output", d).map_err(front_err),
        None => Ok(()),
    }
}

/// Safe-transit envelope (``shiproute envelope``): for every (ship, passage, current, wind
/// direction) the largest wind that keeps the hull in the lane, each point one optimisation.
///
/// scenario: a path to an envelope TOML (e.g. scenarios/bosporus_envelope.toml) or a dict with
/// the same schema (its paths relative to base_dir, default the current directory). threads:
/// worker threads (default: all cores); the result does not depend on it. quick: the quick
/// budget (quick_max_evals). output: a folder to write what the CLI writes (envelope.json,
/// envelope.csv, polar plots, and with mcap the boundary MCAPs). Runs without the GIL.
///
/// Returns the dict of envelope.json (the CLI's --json): name, mode, method, max_evals,
/// rudder_max_deg [deg], tolerance_kn [kn], wave_rule, lines (ship, passage, current_kn,
/// wind_from_deg, limit_wind_kn, first_out_wind_kn, monotone, points), points (one per
/// optimisation: wind_kn, wave_hs_m, cost [m s], within_lane, min_lane_margin_m, max_rudder_deg,
/// ..., rudder_schedule_deg), grid_points, evaluated_points, shared_points (calm-air points
/// optimised once and reported on every wind direction), optimised_points,
/// objective_evaluations (each shared search once).
#[pyfunction(name = "envelope")]
#[pyo3(signature = (scenario, threads = None, output = None, base_dir = None, quick = false, mcap = true))]
fn run_envelope<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    threads: Option<crate::conv::Count>,
    output: Option<PathBuf>,
    base_dir: Option<PathBuf>,
    quick: bool,
    mcap: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let threads = crate::conv::threads(threads)?;
    let env = load(py, scenario, base_dir, quick)?;
    check_output(&output)?;
    let res = py
        .detach(|| {
            let res = pool(threads)?.install(|| env.run().map_err(front::Error::from))?;
            if let Some(d) = &output {
                write(&env, &res, d, mcap)?;
            }
            Ok::<_, front::Error>(res)
        })
        .map_err(front_err)?;
    to_py(py, &res)
}

/// A loaded envelope, run task by task: the unit of work ``shiproute.distributed`` sends to
/// Dask workers.
///
/// EnvelopeSweep(scenario, base_dir=None, quick=False) loads it as envelope() does. tasks: the
/// number of tasks (one per line in bisection mode, or per ship, passage and current where
/// the wind directions share a calm-air point; one per grid point in grid mode, a shared
/// calm-air point once);
/// run_task(k) runs task k without the GIL and returns its output (a dict); gather(outputs,
/// output=None, mcap=True) assembles the outputs of every task, in any order, into the dict
/// envelope() returns, bit for bit, and writes the files when output is given.
#[pyclass(module = "shiproute._core", frozen)]
pub struct EnvelopeSweep {
    env: Arc<Envelope>,
}

#[pymethods]
impl EnvelopeSweep {
    #[new]
    #[pyo3(signature = (scenario, base_dir = None, quick = false))]
    fn new(
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        base_dir: Option<PathBuf>,
        quick: bool,
    ) -> PyResult<Self> {
        Ok(EnvelopeSweep {
            env: Arc::new(load(py, scenario, base_dir, quick)?),
        })
    }

    /// Number of tasks.
    #[getter]
    fn tasks(&self) -> usize {
        self.env.tasks().len()
    }

    /// The envelope's name.
    #[getter]
    fn name(&self) -> String {
        self.env.raw.name.clone()
    }

    /// Points a dense grid needs (lines x grid winds).
    #[getter]
    fn grid_points(&self) -> usize {
        self.env.lines().len() * self.env.wind_grid_kn.len()
    }

    /// Runs task k (0 <= k < tasks) on `threads` rayon workers (default 1: the task is the
    /// unit of parallelism) without the GIL; returns {"task", "lines", "points"}.
    #[pyo3(signature = (k, threads = None))]
    fn run_task<'py>(
        &self,
        py: Python<'py>,
        k: crate::conv::Count,
        threads: Option<crate::conv::Count>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let threads = crate::conv::threads(Some(threads.unwrap_or(crate::conv::Count(Ok(1)))))?;
        // A negative or huge index is the same input error as one past the end (they used to
        // be an OverflowError of the argument conversion).
        let shown = match &k.0 {
            Ok(k) => k.to_string(),
            Err(text) => text.clone(),
        };
        let Some(k) = k.0.ok().and_then(|k| usize::try_from(k).ok()) else {
            return Err(input_error(format!(
                "{}: invalid task = {shown}: expected 0 <= task < {}",
                self.env.file,
                self.env.tasks().len()
            )));
        };
        let env = &self.env;
        let out = py
            .detach(|| {
                pool(threads)?.install(|| env.run_task(k, &|_| {}).map_err(front::Error::from))
            })
            .map_err(front_err)?;
        to_py(py, &out)
    }

    /// The sweep from the outputs of every task (a list of run_task results, any order).
    #[pyo3(signature = (outputs, output = None, mcap = true))]
    fn gather<'py>(
        &self,
        py: Python<'py>,
        outputs: &Bound<'py, PyList>,
        output: Option<PathBuf>,
        mcap: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        check_output(&output)?;
        let mut outs = Vec::with_capacity(outputs.len());
        for (i, o) in outputs.iter().enumerate() {
            let at = format!("outputs[{i}]");
            let value = toml_value(&o, "gather", &at)?
                .ok_or_else(|| input_error(format!("gather: {at} is None")))?;
            let t = TaskOutput::deserialize(value).map_err(|e| {
                input_error(format!(
                    "gather: {at}: not a task output: {}",
                    e.to_string().trim_end()
                ))
            })?;
            outs.push(t);
        }
        let env = &self.env;
        let res = py
            .detach(|| {
                let res = env.gather(outs)?;
                if let Some(d) = &output {
                    write(env, &res, d, mcap)?;
                }
                Ok::<_, front::Error>(res)
            })
            .map_err(front_err)?;
        to_py(py, &res)
    }

    fn __repr__(&self) -> String {
        format!(
            "EnvelopeSweep({:?}, tasks={})",
            self.env.raw.name,
            self.env.tasks().len()
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run_envelope, m)?)?;
    m.add_class::<EnvelopeSweep>()?;
    Ok(())
}
