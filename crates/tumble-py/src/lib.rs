//! `tumble._tumble`: the Python extension module of tumble (PyO3, abi3 for CPython >= 3.10), a
//! thin layer over the library. The Python package `tumble` (`python/tumble/__init__.py`)
//! re-exports it.
//!
//! Every computation runs with the GIL released (`Python::detach`); the library parallelises
//! inside with rayon. Inputs are checked here (dtype, shape, lengths, finiteness) before they
//! reach the library, so that no input reachable from Python panics; the library's own errors
//! are raised as `tumble.TumbleError` (a `ValueError`) with its message.
//!
//! Modules: [`convert`] (inputs in, reports out), [`dynamics`] (`Body`, `SpinState`,
//! `Periods`), [`pipeline`] (`simulate`, `observe`, `spectrum`, `identify`, `analyze`, `invert`).
//! [`batch`] (`analyze_many` over flat columns; the Arrow, pandas and Polars adapters are
//! `python/tumble/_batch.py`, Dask and Spark `python/tumble/distributed.py`).

use pyo3::prelude::*;

mod batch;
mod convert;
mod dynamics;
mod pipeline;

pyo3::create_exception!(
    tumble,
    TumbleError,
    pyo3::exceptions::PyValueError,
    "An error of tumble: invalid input (dtype, shape, NaN) or the library's own error, with its message."
);

/// tumble's extension module (re-exported by the package `tumble`).
#[pymodule]
fn _tumble(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("TumbleError", py.get_type::<TumbleError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<dynamics::PyBody>()?;
    m.add_class::<dynamics::PySpinState>()?;
    m.add_class::<dynamics::PyPeriods>()?;
    m.add_class::<pipeline::PyLightcurve>()?;
    m.add_class::<pipeline::PySpectrum>()?;
    m.add_function(wrap_pyfunction!(pipeline::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::observe, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::identify, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::analyze, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::invert, m)?)?;
    m.add("_ROW_COLUMNS", tumble::batch::ROW_COLUMNS.to_vec())?;
    m.add_function(wrap_pyfunction!(batch::_analyze_many_flat, m)?)?;
    m.add_function(wrap_pyfunction!(batch::_synthetic_survey, m)?)?;
    Ok(())
}
