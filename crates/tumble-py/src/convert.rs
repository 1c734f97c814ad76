//! Conversions at the boundary: Python inputs checked and turned into Rust values (every check
//! here, so that nothing reachable from Python panics), and the library's serde reports turned
//! into Python objects.

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::Value;

use crate::TumbleError;

/// Integers beyond this magnitude do not all have an f64: refused rather than rounded.
const MAX_EXACT_INT: i64 = 1 << 53;

/// A raised [`TumbleError`] with `message`.
pub(crate) fn error(message: impl Into<String>) -> PyErr {
    TumbleError::new_err(message.into())
}

/// A library error raised with its own message.
pub(crate) fn lib_err(e: impl std::fmt::Display) -> PyErr {
    error(e.to_string())
}

/// A 1-D (or scalar) array-like of real numbers as f64, and whether it was a scalar.
///
/// Floats are taken as they are; integers are converted when every value is exact in f64
/// (|v| <= 2^53); booleans, complex numbers, strings, objects and datetimes are refused, as are
/// 2-D input and non-finite values (when `finite`), each with the argument's name.
pub(crate) fn float_array(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    name: &str,
    finite: bool,
) -> PyResult<(Vec<f64>, bool)> {
    let np = py.import("numpy")?;
    let arr = np
        .call_method1("asarray", (obj,))
        .map_err(|e| error(format!("{name}: not an array of numbers ({e})")))?;
    let dtype = arr.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    let dtype_name: String = dtype.getattr("name")?.extract()?;
    let ndim: usize = arr.getattr("ndim")?.extract()?;
    if ndim > 1 {
        let shape = arr.getattr("shape")?.str()?.to_string();
        return Err(error(format!(
            "{name} must be a 1-D array (or a scalar), got shape {shape}"
        )));
    }
    match kind.as_str() {
        "f" => {}
        "i" | "u" => {
            let size: usize = arr.getattr("size")?.extract()?;
            if size > 0 {
                // Compared as Python integers: no overflow whatever the integer type.
                let lo: i128 = arr.call_method0("min")?.extract()?;
                let hi: i128 = arr.call_method0("max")?.extract()?;
                let limit = i128::from(MAX_EXACT_INT);
                if lo < -limit || hi > limit {
                    return Err(error(format!(
                        "{name}: integer values beyond 2^53 have no exact float64; convert them \
                         yourself (got {dtype_name} from {lo} to {hi})"
                    )));
                }
            }
        }
        _ => {
            return Err(error(format!(
                "{name} must hold real numbers (float or integer), got dtype {dtype_name}"
            )));
        }
    }
    let as_f64 = np.call_method1(
        "ascontiguousarray",
        (arr.call_method1("astype", ("float64",))?,),
    )?;
    let flat = as_f64.call_method1("reshape", (-1,))?;
    let ro: PyReadonlyArray1<'_, f64> = flat.extract()?;
    let values = ro
        .as_slice()
        .map_err(|e| error(format!("{name}: {e}")))?
        .to_vec();
    if finite {
        check_finite(name, &values)?;
    }
    Ok((values, ndim == 0))
}

/// Every value finite, or an error naming the first that is not.
pub(crate) fn check_finite(name: &str, values: &[f64]) -> PyResult<()> {
    match values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        Some((k, v)) => Err(error(format!(
            "{name}[{k}] is {v}: every value must be finite (no NaN or inf)"
        ))),
        None => Ok(()),
    }
}

/// A finite float argument (an error naming it otherwise).
pub(crate) fn finite(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(error(format!("{name} must be finite, got {v}")))
    }
}

/// Exactly `N` finite numbers.
pub(crate) fn fixed<const N: usize>(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    name: &str,
) -> PyResult<[f64; N]> {
    let (v, _) = float_array(py, obj, name, true)?;
    v.try_into()
        .map_err(|v: Vec<f64>| error(format!("{name} takes {N} numbers, got {}", v.len())))
}

/// Columns `(t, mag, err)` of one series: equal lengths, finite, positive errors.
pub(crate) struct Columns {
    pub t_days: Vec<f64>,
    pub mag: Vec<f64>,
    pub err: Option<Vec<f64>>,
}

pub(crate) fn columns(
    py: Python<'_>,
    t_days: &Bound<'_, PyAny>,
    mag: &Bound<'_, PyAny>,
    err: Option<&Bound<'_, PyAny>>,
) -> PyResult<Columns> {
    let (t, _) = float_array(py, t_days, "t_days", true)?;
    let (m, _) = float_array(py, mag, "mag", true)?;
    let e = match err {
        Some(e) if !e.is_none() => Some(float_array(py, e, "err", true)?.0),
        _ => None,
    };
    if t.len() != m.len() || e.as_ref().is_some_and(|e| e.len() != t.len()) {
        return Err(error(format!(
            "t_days, mag and err must have one length, got {}, {} and {}",
            t.len(),
            m.len(),
            e.as_ref()
                .map_or("no err".to_string(), |e| e.len().to_string())
        )));
    }
    if t.is_empty() {
        return Err(error("t_days is empty"));
    }
    if let Some(e) = &e
        && let Some((k, v)) = e.iter().enumerate().find(|(_, v)| **v <= 0.0)
    {
        return Err(error(format!("err[{k}] is {v}: errors must be positive")));
    }
    Ok(Columns {
        t_days: t,
        mag: m,
        err: e,
    })
}

/// Block labels (any values, compared by their `str`), numbered in order of first appearance,
/// with the names in that order (as a CSV's block column is read).
pub(crate) fn block_labels(
    obj: &Bound<'_, PyAny>,
    n: usize,
) -> PyResult<(Vec<usize>, Vec<String>)> {
    let mut names: Vec<String> = Vec::new();
    let mut index = Vec::with_capacity(n);
    let iter = obj
        .try_iter()
        .map_err(|_| error("block must be a sequence of labels, one per point"))?;
    for item in iter {
        let item = item?;
        let label = item.str()?.to_string();
        let k = match names.iter().position(|s| *s == label) {
            Some(k) => k,
            None => {
                names.push(label);
                names.len() - 1
            }
        };
        index.push(k);
    }
    if index.len() != n {
        return Err(error(format!(
            "block has {} labels for {n} points",
            index.len()
        )));
    }
    Ok((index, names))
}

/// A float64 array of `v`.
pub(crate) fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// A serde value as Python: objects become dicts, lists of numbers holding a float become float64
/// arrays (`null`, a non-finite value, becomes NaN), other lists stay lists.
pub(crate) fn to_py(py: Python<'_>, v: &Value) -> PyResult<Py<PyAny>> {
    Ok(match v {
        Value::Null => py.None(),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any().unbind(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any().unbind()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any().unbind()
            } else {
                PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN))
                    .into_any()
                    .unbind()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any().unbind(),
        Value::Array(items) => {
            let numeric = items
                .iter()
                .all(|x| x.is_null() || x.as_number().is_some_and(|n| n.is_f64()));
            let any_float = items.iter().any(Value::is_f64);
            if numeric && any_float {
                let values = items
                    .iter()
                    .map(|x| x.as_f64().unwrap_or(f64::NAN))
                    .collect();
                array(py, values).into_any().unbind()
            } else {
                let list = PyList::empty(py);
                for x in items {
                    list.append(to_py(py, x)?)?;
                }
                list.into_any().unbind()
            }
        }
        Value::Object(map) => {
            let d = PyDict::new(py);
            for (k, x) in map {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any().unbind()
        }
    })
}

/// A serde-serialisable library report as Python ([`to_py`]).
pub(crate) fn report_to_py<T: serde::Serialize>(py: Python<'_>, report: &T) -> PyResult<Py<PyAny>> {
    let v = serde_json::to_value(report).map_err(lib_err)?;
    to_py(py, &v)
}

/// A Python value (dicts, lists, tuples, numbers, strings, paths, numpy values) as JSON, for the
/// library's serde types (a scenario given as a dict).
pub(crate) fn from_py(obj: &Bound<'_, PyAny>, at: &str) -> PyResult<Value> {
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if obj.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(obj.extract()?));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Value::from(i));
        }
        return Ok(Value::from(
            obj.extract::<u64>()
                .map_err(|_| error(format!("{at}: integer out of range")))?,
        ));
    }
    if obj.is_instance_of::<PyFloat>() {
        let v: f64 = obj.extract()?;
        return serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| error(format!("{at} is {v}: values must be finite")));
    }
    if obj.is_instance_of::<PyString>() {
        return Ok(Value::String(obj.extract()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                error(format!(
                    "{at}: keys must be strings, got {}",
                    k.repr().map_or_else(|_| "?".into(), |r| r.to_string())
                ))
            })?;
            let path = if at.is_empty() {
                key.clone()
            } else {
                format!("{at}.{key}")
            };
            map.insert(key, from_py(&v, &path)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (k, item) in obj.try_iter()?.enumerate() {
            out.push(from_py(&item?, &format!("{at}[{k}]"))?);
        }
        return Ok(Value::Array(out));
    }
    // numpy arrays and scalars: through their Python values.
    if obj.hasattr("tolist")? {
        return from_py(&obj.call_method0("tolist")?, at);
    }
    // Paths (os.PathLike).
    if obj.hasattr("__fspath__")? {
        let s = obj.call_method0("__fspath__")?;
        return from_py(&s, at);
    }
    Err(error(format!(
        "{at}: cannot use a value of type {}",
        obj.get_type().name()?
    )))
}
