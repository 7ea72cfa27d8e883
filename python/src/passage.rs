//! `Passage(scenario, case)`: the passage objective of one case as a Python callable, for
//! users who drive it with scipy, `cma` or their own search.
//!
//! The scenario (a TOML path, or a dict with the same schema and `base_dir`) is loaded once;
//! `cost` evaluates one schedule, `cost_batch` many in parallel on a rayon pool with the GIL
//! released, `simulate` records one (the row `shiproute evaluate --json` prints plus the
//! trajectory). Costs are bit-identical to the ones `optimize` reports.

use std::path::PathBuf;
use std::sync::Arc;

use numpy::{ndarray, IntoPyArray, PyArray1, PyArrayDyn};
use passage::Scenario;
use pyo3::prelude::*;
use rayon::prelude::*;

use crate::conv::{f64_array, f64_vec_any, to_py, trajectory_dict};
use crate::errors::{input_error, scenario_err, simulation_error};

/// The passage objective of one case of a scenario.
///
/// Passage(scenario, case, base_dir=None): scenario is a TOML path or a dict (paths relative
/// to base_dir), case a case name (e.g. "N-ideal-35"). Attributes: orders (number of rudder
/// orders, one per hold), rudder_max_deg, lattice_deg, hold_s. cost(x) [m s] of the orders x
/// [deg]; cost_batch(X, threads=None) for an array of schedules along its last axis, in parallel
/// without the GIL; simulate(x) the result row and trajectory; pilot_start() the helmsman's
/// schedule. A bad scenario, case or schedule (one with an order beyond rudder_max_deg
/// included) raises InputError.
#[pyclass(module = "shiproute._core", frozen)]
pub struct Passage {
    sc: Arc<Scenario>,
    case: usize,
    orders: usize,
}

impl Passage {
    /// The schedule `x` of this case, as `shiproute evaluate --schedule` checks it
    /// ([`passage::Scenario::check_schedule`]): one order per hold, each finite and within the
    /// case's rudder bound, else an `InputError` in the CLI's words, the field named `name`.
    /// (`cost` used to evaluate orders beyond the bound as given, with only the ship's own
    /// rudder limit applying, and NaN had a message of its own.)
    fn check(&self, x: &[f64], name: &str) -> PyResult<()> {
        self.sc
            .check_schedule(&self.sc.cases[self.case], x, name)
            .map_err(|e| input_error(e.to_string()))
    }
}

#[pymethods]
impl Passage {
    #[new]
    #[pyo3(signature = (scenario, case, base_dir = None))]
    fn new(
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        case: &str,
        base_dir: Option<PathBuf>,
    ) -> PyResult<Self> {
        let sc = crate::optim::load(&crate::optim::source(scenario, base_dir)?)?.scenario;
        let idx = sc.case_index(case, "case").map_err(input_error)?;
        let orders = py.detach(|| sc.passage(&sc.cases[idx]).orders());
        Ok(Passage {
            sc: Arc::new(sc),
            case: idx,
            orders,
        })
    }

    /// Number of rudder orders (one per hold).
    #[getter]
    fn orders(&self) -> usize {
        self.orders
    }

    /// The case's rudder bound [deg].
    #[getter]
    fn rudder_max_deg(&self) -> f64 {
        self.sc.cases[self.case].rudder_max_deg
    }

    /// The rudder-order grid [deg].
    #[getter]
    fn lattice_deg(&self) -> f64 {
        self.sc.raw.control.lattice_deg
    }

    /// Each order is held this long [s].
    #[getter]
    fn hold_s(&self) -> f64 {
        self.sc.raw.control.hold_s
    }

    /// Cost [m s] of the rudder orders x [deg], each within the case's rudder bound
    /// (`rudder_max_deg`; an order beyond it raises InputError).
    fn cost(&self, py: Python<'_>, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x = f64_vec_any(x, "x [deg]", false)?;
        self.check(&x, "x")?;
        let sc = &self.sc;
        let case = &sc.cases[self.case];
        Ok(py.detach(|| sc.passage(case).cost(&x)))
    }

    /// Costs [m s] of the schedules along the last axis of X [deg] (shape (..., orders), any
    /// real dtype, converted to float64; the result has the leading shape, a 0-d array for one
    /// schedule), evaluated in parallel on `threads` workers (default: all cores) without the
    /// GIL; the values do not depend on threads. Every order within the case's rudder bound.
    #[pyo3(signature = (x, threads = None))]
    fn cost_batch<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        threads: Option<crate::conv::Count>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        // The same range and message as every `threads=` (a negative count used to be an
        // OverflowError of the argument conversion).
        let threads = crate::conv::threads(threads)?;
        // Integer, float32 or bool arrays (and lists) are converted, as `simulate` converts
        // them (they used to be pyo3's two-line "type mismatch" TypeError).
        let x = f64_array(x, "X [deg]")?;
        let a = x.as_array();
        let shape = a.shape().to_vec();
        if shape.last() != Some(&self.orders) {
            return Err(input_error(format!(
                "X: expected shape (..., {}) with one schedule along the last axis, got {:?}",
                self.orders, shape
            )));
        }
        let lead = &shape[..shape.len() - 1];
        // Row-major copy: schedule i is flat[i * orders..(i + 1) * orders].
        let flat: Vec<f64> = a.iter().copied().collect();
        let index = |p: usize| {
            let mut idx = Vec::with_capacity(shape.len());
            let mut rest = p;
            for d in shape.iter().rev() {
                idx.push(rest % d);
                rest /= d;
            }
            idx.reverse();
            let idx: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
            format!("X[{}]", idx.join(", "))
        };
        let sc = &self.sc;
        let case = &sc.cases[self.case];
        front::scenario::rudder_orders(&flat, case.rudder_max_deg, &case.name, index)
            .map_err(|e| input_error(e.to_string()))?;
        let n = self.orders;
        let out = py.detach(|| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .map_err(|e| format!("cannot start the worker threads: {e}"))?;
            let p = sc.passage(case);
            let costs: Vec<f64> = if n == 0 {
                let m = lead.iter().product();
                vec![p.cost(&[]); m]
            } else {
                pool.install(|| flat.par_chunks(n).map(|r| p.cost(r)).collect())
            };
            Ok::<Vec<f64>, String>(costs)
        });
        let costs = out.map_err(simulation_error)?;
        let arr = ndarray::ArrayD::from_shape_vec(ndarray::IxDyn(lead), costs)
            .map_err(|e| simulation_error(format!("result shape: {e}")))?;
        Ok(arr.into_pyarray(py))
    }

    /// The result row of `shiproute evaluate --json` for x [deg] (orders within the case
    /// bound) plus "trajectory" (time histories as float64 arrays, xte_m).
    fn simulate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let x = f64_vec_any(x, "x [deg]", false)?;
        self.check(&x, "x")?;
        let sc = &self.sc;
        let case = &sc.cases[self.case];
        let run = py.detach(|| sc.evaluate(case, &x)).map_err(scenario_err)?;
        let d = to_py(py, &run.result)?;
        let t = trajectory_dict(py, run.record.trajectory)?;
        t.set_item("xte_m", run.record.xte.into_pyarray(py))?;
        t.set_item(
            "hull_outside_lane_m",
            run.record.hull_outside.into_pyarray(py),
        )?;
        d.set_item("trajectory", t)?;
        Ok(d)
    }

    /// The look-ahead helmsman's schedule [deg] (the "pilot" start).
    fn pilot_start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let sc = &self.sc;
        let case = &sc.cases[self.case];
        let lattice = sc.raw.control.lattice_deg;
        let v = py.detach(|| sc.passage(case).pilot_start(lattice, case.rudder_max_deg));
        v.into_pyarray(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "Passage({:?}, case={:?}, orders={})",
            self.sc.raw.name, self.sc.cases[self.case].name, self.orders
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Passage>()?;
    Ok(())
}
