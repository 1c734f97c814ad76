"""tumble: exact torque-free non-principal-axis rotation of small bodies, their lightcurves,
spectra, blind analysis and physical-model inversion.

A thin layer over the Rust library ``tumble`` (the same numbers as the ``tumble`` CLI on the same
inputs). Times are in days, frequencies in cycles/day (``*_cpd``) unless a name says otherwise
(``*_per_hour``, ``*_hours``); the elliptic parameter is m = k^2 (``SpinState.k2``). Options are
keyword-only. Errors are raised as :class:`TumbleError` (a ``ValueError``) with the library's
message.

Functions: :func:`simulate`, :func:`observe`, :func:`spectrum`, :func:`identify`,
:func:`analyze`, :func:`invert`, :func:`analyze_many` (many objects from an Arrow, pandas or
Polars table; :mod:`tumble.distributed` runs it on Dask and Spark). Classes: :class:`Body`, :class:`SpinState`, :class:`Periods`,
:class:`Lightcurve`, :class:`Spectrum`.
"""

from tumble._tumble import (
    Body,
    Lightcurve,
    Periods,
    Spectrum,
    SpinState,
    TumbleError,
    __version__,
    analyze,
    identify,
    invert,
    observe,
    simulate,
    spectrum,
)
from tumble._batch import RESULT_COLUMNS, analyze_many, synthetic_survey

__all__ = [
    "Body",
    "Lightcurve",
    "Periods",
    "Spectrum",
    "SpinState",
    "TumbleError",
    "__version__",
    "RESULT_COLUMNS",
    "analyze",
    "analyze_many",
    "identify",
    "invert",
    "observe",
    "simulate",
    "spectrum",
    "synthetic_survey",
]
