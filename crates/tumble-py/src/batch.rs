//! `analyze_many`: the blind analysis of many objects, handed over as the flat columns of
//! [`tumble::batch::Objects`] (an Arrow list column's offsets and values, taken without a copy by
//! `python/tumble/_batch.py`), returned as one numpy array per result column.

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tumble::batch::{self, Column, Objects, Preset};
use tumble::progress::NoProgress;

use crate::convert::{error, lib_err};

/// The contiguous f64 values of an array (the Python layer makes them so).
fn slice<'a, T: numpy::Element>(a: &'a PyReadonlyArray1<'_, T>, name: &str) -> PyResult<&'a [T]> {
    a.as_slice()
        .map_err(|_| error(format!("{name} must be a contiguous 1-D array")))
}

/// `_analyze_many_flat(offsets, t_days, mag, mag_err=None, block=None, *, preset)`: a dict of
/// result columns (numpy arrays; a float column comes with a `<name>__valid` mask, a string
/// column as a list with None).
#[pyfunction]
#[pyo3(signature = (offsets, t_days, mag, mag_err=None, block=None, *, preset="full"))]
#[allow(clippy::too_many_arguments)]
pub fn _analyze_many_flat<'py>(
    py: Python<'py>,
    offsets: PyReadonlyArray1<'py, i64>,
    t_days: PyReadonlyArray1<'py, f64>,
    mag: PyReadonlyArray1<'py, f64>,
    mag_err: Option<PyReadonlyArray1<'py, f64>>,
    block: Option<PyReadonlyArray1<'py, i64>>,
    preset: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let preset = Preset::from_name(preset).map_err(lib_err)?;
    let offsets: Vec<usize> = slice(&offsets, "offsets")?
        .iter()
        .map(|&o| usize::try_from(o).map_err(|_| error(format!("offsets: negative value {o}"))))
        .collect::<PyResult<_>>()?;
    let t = slice(&t_days, "t")?;
    let m = slice(&mag, "mag")?;
    let e = mag_err.as_ref().map(|a| slice(a, "err")).transpose()?;
    let b = block.as_ref().map(|a| slice(a, "block")).transpose()?;
    let objects = Objects::new(&offsets, t, m, e, b).map_err(lib_err)?;
    let opts = preset.options();
    let rows = py
        .detach(|| batch::analyze_many(&objects, &opts, &NoProgress))
        .map_err(lib_err)?;
    let out = PyDict::new(py);
    for (name, column) in batch::row_columns(&rows) {
        match column {
            Column::U64(v) => out.set_item(name, PyArray1::from_vec(py, v))?,
            Column::Bool(v) => out.set_item(name, PyArray1::from_vec(py, v))?,
            Column::F64(v) => {
                let valid: Vec<bool> = v.iter().map(Option::is_some).collect();
                let values: Vec<f64> = v.iter().map(|x| x.unwrap_or(f64::NAN)).collect();
                out.set_item(name, PyArray1::from_vec(py, values))?;
                out.set_item(format!("{name}__valid"), PyArray1::from_vec(py, valid))?;
            }
            Column::Str(v) => out.set_item(name, v)?,
        }
    }
    Ok(out)
}

/// `_synthetic_survey(n_objects, *, first_case, max_points, seed)`: the flat columns of
/// [`tumble::batch::synthetic_survey`] and each object's truth, as numpy arrays.
#[pyfunction]
#[pyo3(signature = (n_objects, *, first_case=0, max_points=300, seed=1))]
pub fn _synthetic_survey<'py>(
    py: Python<'py>,
    n_objects: usize,
    first_case: usize,
    max_points: usize,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    if n_objects == 0 || max_points < 20 {
        return Err(error(format!(
            "n_objects must be positive and max_points at least 20, got {n_objects} and {max_points}"
        )));
    }
    let s =
        py.detach(|| batch::synthetic_survey(n_objects, first_case, max_points, seed, &NoProgress));
    let out = PyDict::new(py);
    let offsets: Vec<i64> = s.offsets.iter().map(|&o| o as i64).collect();
    out.set_item("offsets", PyArray1::from_vec(py, offsets))?;
    out.set_item("t", PyArray1::from_vec(py, s.t_days))?;
    out.set_item("mag", PyArray1::from_vec(py, s.mag))?;
    out.set_item("err", PyArray1::from_vec(py, s.mag_err))?;
    let id: Vec<i64> = s.truth.iter().map(|t| t.case as i64).collect();
    out.set_item("id", PyArray1::from_vec(py, id))?;
    let mode: Vec<Option<&str>> = s.truth.iter().map(|t| t.mode.map(|m| m.name())).collect();
    out.set_item("true_mode", mode)?;
    let p_phi: Vec<f64> = s.truth.iter().map(|t| t.p_phi_l_days).collect();
    let p_psi: Vec<f64> = s.truth.iter().map(|t| t.p_psi_days).collect();
    out.set_item("true_p_phi_l_days", PyArray1::from_vec(py, p_phi))?;
    out.set_item("true_p_psi_days", PyArray1::from_vec(py, p_psi))?;
    Ok(out)
}
