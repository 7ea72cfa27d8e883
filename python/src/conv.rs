//! Python ↔ Rust conversions: array-likes to `Vec<f64>` with dtype coercion, ship arguments,
//! trajectories to dicts of numpy arrays, serde values to Python objects, Python values to TOML
//! values (scenario dicts).

use std::path::PathBuf;
use std::sync::Arc;

use numpy::{IntoPyArray, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple};
use shipdyn::trajectory::Trajectory;

use crate::errors::{front_err, input_error, shipdyn_err};
use crate::ship::Ship;

/// `obj` (an array of any real dtype: bool, integer or float, or a list) as a float64 array
/// of any shape; other dtypes are a TypeError naming `name`. Values are not checked.
pub fn f64_array<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let np = obj.py().import("numpy")?;
    let arr = np.call_method1("asarray", (obj,))?;
    let kind = arr.getattr("dtype")?.getattr("kind")?.extract::<String>()?;
    if !matches!(kind.as_str(), "b" | "i" | "u" | "f") {
        let dtype = arr.getattr("dtype")?.str()?.to_string();
        return Err(PyTypeError::new_err(format!(
            "{name}: expected real numbers, got an array of dtype {dtype}"
        )));
    }
    arr.call_method1("astype", ("float64",))?.extract()
}

/// Any real array-like (list, tuple, numpy array of bool/int/uint/float, scalar when
/// `allow_scalar`) as a vector of finite `f64`; `name` (with its unit) appears in errors.
///
/// Rejected: complex, string or object dtypes (`TypeError`); more than one dimension, a 0-d
/// value where an array is required, or a NaN/infinite element (`InputError`, a `ValueError`).
pub fn f64_vec(obj: &Bound<'_, PyAny>, name: &str, allow_scalar: bool) -> PyResult<Vec<f64>> {
    let v = f64_vec_any(obj, name, allow_scalar)?;
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(input_error(format!("{name}[{i}] = {} is not finite", v[i])));
    }
    Ok(v)
}

/// [`f64_vec`] that leaves NaN and infinite elements to the caller's own check (a rudder
/// schedule's, whose message names the bound as well).
pub fn f64_vec_any(obj: &Bound<'_, PyAny>, name: &str, allow_scalar: bool) -> PyResult<Vec<f64>> {
    let arr = f64_array(obj, name)?;
    match arr.ndim() {
        1 => {}
        0 if allow_scalar => {}
        0 => {
            return Err(input_error(format!(
                "{name}: expected a 1-D array, got a scalar"
            )))
        }
        d => {
            return Err(input_error(format!(
                "{name}: expected a 1-D array, got {d} dimensions (shape {:?})",
                arr.shape()
            )))
        }
    }
    // `iter` works on non-contiguous views too (`as_slice` does not).
    Ok(arr.as_array().iter().copied().collect())
}

/// Rejects a NaN or infinite scalar with the library's message format.
pub fn finite(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(shipdyn_err(shipdyn::Error::invalid(
            name,
            v,
            "expected a finite number",
        )))
    }
}

/// A `Ship`, or a built-in name / TOML path (`str` or `os.PathLike`) loaded at `scale`
/// (default `"full"`). With a `Ship`, a `scale` that differs from the ship's is an error.
pub fn ship_arg(obj: &Bound<'_, PyAny>, scale: Option<&str>) -> PyResult<Arc<shipdyn::Ship>> {
    if let Ok(s) = obj.cast::<Ship>() {
        let s = s.get();
        return match scale {
            Some(sc) if sc != s.inner.scale => Err(input_error(format!(
                "scale = '{sc}' given with a Ship built at scale '{}': load Ship(name, scale='{sc}')",
                s.inner.scale
            ))),
            _ => Ok(Arc::clone(&s.inner)),
        };
    }
    let path: PathBuf = obj.extract().map_err(|_| {
        PyTypeError::new_err("ship: expected a Ship, a built-in ship name or a path to a TOML file")
    })?;
    let name = path.to_string_lossy().into_owned();
    let scale = scale.unwrap_or("full");
    let ship = obj
        .py()
        .detach(|| front::ship::load(&name, scale))
        .map_err(front_err)?;
    Ok(Arc::new(ship))
}

/// A trajectory as a dict of float64 arrays with unit-suffixed keys: the columns of
/// `front::columns`, the CSV's.
pub fn trajectory_dict<'py>(py: Python<'py>, t: Trajectory) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for c in front::columns::COLUMNS {
        d.set_item(c.name, front::columns::column(&t, c).into_pyarray(py))?;
    }
    Ok(d)
}

/// A serde value as Python objects, through the same JSON text the CLI prints (`NaN` → `None`,
/// exactly as `--json` writes `null`).
pub fn to_py<'py, T: serde::Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// A Python value (e.g. a scenario dict) as a TOML value; `None` means "absent". `file` and `at`
/// (the dotted field, `case[1].name`, empty at the top) name the place in errors. Accepted: str,
/// bool, int (64-bit), float (bit for bit, NaN included), mappings with str keys, lists and
/// tuples, `os.PathLike`, and numpy scalars and arrays (through `tolist()`).
pub fn toml_value(obj: &Bound<'_, PyAny>, file: &str, at: &str) -> PyResult<Option<toml::Value>> {
    toml_value_at(obj, file, at, 0)
}

/// Name of a dict scenario in messages (where a file would be named).
pub const DICT_FILE: &str = "<dict>";

/// The `scenario` argument of the functions that run a scenario file (`optimize`, `Passage`,
/// `envelope`, `EnvelopeSweep`, `route`, `identify`): a path to a TOML file, or a dict of the
/// same schema whose relative paths resolve against `base_dir`.
pub(crate) enum ScenarioArg {
    /// A TOML file (its relative paths resolve against its folder).
    File(PathBuf),
    /// A dict converted to TOML (`toml_value`) and the folder its paths resolve against.
    Dict(toml::Value, PathBuf),
}

/// Reads the `scenario` and `base_dir` arguments; `kind` names the file with its article in
/// messages ("a scenario", "an envelope"). Not a path and not a mapping: `TypeError`;
/// `base_dir` with a path: `InputError`.
pub(crate) fn scenario_arg(
    scenario: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
    kind: &str,
) -> PyResult<ScenarioArg> {
    if scenario.cast::<PyMapping>().is_ok() {
        let value = toml_value(scenario, DICT_FILE, "")?
            .unwrap_or_else(|| toml::Value::Table(toml::Table::new()));
        return Ok(ScenarioArg::Dict(
            value,
            base_dir.unwrap_or_else(|| PathBuf::from(".")),
        ));
    }
    let path: PathBuf = scenario.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "scenario: expected a path to {kind} TOML (str or os.PathLike) or a dict"
        ))
    })?;
    if base_dir.is_some() {
        return Err(input_error(format!(
            "base_dir is for {kind} dict: the paths in {kind} TOML are relative to its folder"
        )));
    }
    Ok(ScenarioArg::File(path))
}

impl ScenarioArg {
    /// The text to parse (a file read, or the dict written as TOML, its messages naming fields
    /// without line and column) and the folder its relative paths resolve against: what every
    /// loader's `from_source` takes, so that a file gets the CLI's messages. Reads the file:
    /// call it without the GIL.
    pub(crate) fn source(&self) -> Result<(front::Source, PathBuf), front::Error> {
        match self {
            ScenarioArg::File(path) => {
                Ok((front::Source::read(path)?, front::source::base_of(path)))
            }
            ScenarioArg::Dict(value, base) => Ok((
                front::scenario::dict_source(value, DICT_FILE)?,
                base.clone(),
            )),
        }
    }
}

/// Deepest nesting of lists and mappings accepted in a scenario dict (the schema needs 4): a
/// self-referencing dict or a list nested 15 000 deep is an `InputError`, not a crashed
/// interpreter.
pub const MAX_DEPTH: usize = 32;

fn toml_value_at(
    obj: &Bound<'_, PyAny>,
    file: &str,
    at: &str,
    depth: usize,
) -> PyResult<Option<toml::Value>> {
    use toml::Value as V;
    if depth > MAX_DEPTH {
        let shown: String = at.chars().take(80).collect();
        let more = if at.chars().count() > 80 { "..." } else { "" };
        return Err(input_error(format!(
            "{file}: invalid {shown}{more}: nested deeper than {MAX_DEPTH} levels (a dict that contains itself?)"
        )));
    }
    let type_name = || {
        obj.get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_default()
    };
    let place = if at.is_empty() { "scenario" } else { at };
    Ok(Some(if obj.is_none() {
        return Ok(None);
    } else if let Ok(b) = obj.cast::<PyBool>() {
        V::Boolean(b.is_true())
    } else if let Ok(s) = obj.cast::<PyString>() {
        V::String(s.to_cow()?.into_owned())
    } else if obj.is_instance_of::<PyInt>() {
        match obj.extract::<i64>() {
            Ok(i) => V::Integer(i),
            // Beyond 64 bits: as a float, so that the field's own range check names it.
            Err(_) => V::Float(obj.extract::<f64>().map_err(|_| {
                input_error(format!(
                    "{file}: invalid {place}: an integer too large for a float"
                ))
            })?),
        }
    } else if let Ok(f) = obj.cast::<PyFloat>() {
        V::Float(f.value())
    } else if let Ok(m) = obj.cast::<PyMapping>() {
        let mut table = toml::Table::new();
        for item in m.items()?.iter() {
            let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
            let key: String = k.extract().map_err(|_| {
                PyTypeError::new_err(format!("{file}: {place}: keys must be str, got {k:?}"))
            })?;
            let field = if at.is_empty() {
                key.clone()
            } else {
                format!("{at}.{key}")
            };
            if let Some(v) = toml_value_at(&v, file, &field, depth + 1)? {
                table.insert(key, v);
            }
        }
        V::Table(table)
    } else if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            let at = format!("{place}[{i}]");
            let v = toml_value_at(&v?, file, &at, depth + 1)?
                // TOML has no null: None as a table value means "absent", in a list it is a
                // bad value of the scenario (InputError, like any other bad value).
                .ok_or_else(|| {
                    input_error(format!(
                        "{file}: invalid {at} = None: a list element must be a value (TOML has no null)"
                    ))
                })?;
            items.push(v);
        }
        V::Array(items)
    } else if obj.hasattr("__fspath__")? {
        V::String(obj.extract::<PathBuf>()?.to_string_lossy().into_owned())
    } else if obj.hasattr("tolist")? {
        return toml_value_at(&obj.call_method0("tolist")?, file, at, depth + 1);
    } else {
        return Err(PyTypeError::new_err(format!(
            "{file}: {place}: cannot use a {} (expected str, bool, int, float, dict or list)",
            type_name()
        )));
    }))
}

/// A count argument (`threads=`, a task index) as given: any Python int, however large. One
/// beyond `i64` is kept as its text, so that the range check refuses it with its range like
/// any other value (pyo3's own conversion raised `OverflowError: Python int too large to
/// convert to C long`); a float or a string stays a `TypeError`.
pub struct Count(pub Result<i64, String>);

impl<'a, 'py> FromPyObject<'a, 'py> for Count {
    type Error = PyErr;

    fn extract(obj: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        match obj.extract::<i64>() {
            Ok(n) => Ok(Count(Ok(n))),
            Err(_) if obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<PyBool>() => {
                Ok(Count(Err(obj.str()?.to_string())))
            }
            Err(e) => Err(e),
        }
    }
}

/// Worker threads of a `threads=` argument: [`front::threads`], the range and message of every
/// front end (default all cores).
pub fn threads(arg: Option<Count>) -> PyResult<usize> {
    match arg {
        None => front::threads("threads", None),
        Some(Count(Ok(n))) => front::threads("threads", Some(n)),
        Some(Count(Err(text))) => front::threads_text("threads", Some(&text)),
    }
    .map_err(front_err)
}
