"""Type stubs of tumble's extension module (re-exported by ``tumble``)."""

from os import PathLike
from typing import Any, Literal, Mapping, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Float64Array = npt.NDArray[np.float64]
Mode = Literal["LAM", "SAM", "lam", "sam"]
Convention = Literal["L", "S", "l", "s"]

class TumbleError(ValueError):
    """Invalid input (dtype, shape, NaN) or the library's own error, with its message."""

class Body:
    """A rigid body by its principal moments of inertia per unit mass (km^2), sorted
    ``I_l <= I_i <= I_s``. ``Body((a, b, c))`` is ``Body.from_semi_axes_km((a, b, c))``."""
    def __init__(self, semi_axes_km: ArrayLike) -> None: ...
    @staticmethod
    def from_semi_axes_km(semi_axes_km: ArrayLike) -> Body:
        """A homogeneous ellipsoid from its three semi-axes in km, in any order."""
    @staticmethod
    def from_moments_km2(moments_km2: ArrayLike) -> Body:
        """A body from its principal moments per unit mass in km^2, in any order."""
    @property
    def moments_km2(self) -> tuple[float, float, float]:
        """``(I_l, I_i, I_s)``, km^2, ascending."""
    @property
    def axis_order(self) -> tuple[int, int, int]:
        """Which input index became the long, intermediate and short axis."""
    @property
    def semi_axes_km(self) -> tuple[float, float, float] | None:
        """The sorted semi-axes of an ellipsoid (km), ``None`` for a body given by moments."""
    @property
    def is_spherical(self) -> bool:
        """True when all three moments are equal."""

class Periods:
    """Component periods of a spin state, days."""
    @property
    def p_psi_days(self) -> float: ...
    @property
    def p_phi_l_days(self) -> float: ...
    @property
    def p_phi_s_days(self) -> float: ...
    @property
    def p_theta_l_days(self) -> float: ...
    @property
    def p_theta_s_days(self) -> float: ...
    def as_dict(self) -> dict[str, float]:
        """The periods as a dict with the same names."""

class SpinState:
    """A torque-free spin state of a body (exact, closed form). Time-dependent methods take
    ``t_days`` as a float or a 1-D array and return one row per time."""
    @staticmethod
    def from_periods_l(body: Body, *, mode: Mode, p_phi_l_days: float, p_psi_days: float) -> SpinState:
        """The inverse problem from the L-convention periods (days)."""
    @staticmethod
    def from_periods_s(body: Body, *, mode: Mode, p_phi_s_days: float, p_psi_days: float) -> SpinState:
        """The inverse problem from the S-convention periods (days)."""
    @staticmethod
    def solve_periods_l(body: Body, *, p_phi_l_days: float, p_psi_days: float) -> dict[str, SpinState]:
        """The states with these L-convention periods in each mode that has them."""
    @staticmethod
    def solve_periods_s(body: Body, *, p_phi_s_days: float, p_psi_days: float) -> dict[str, SpinState]:
        """The states with these S-convention periods in each mode that has them."""
    @staticmethod
    def from_omega(body: Body, omega_rad_per_day: ArrayLike) -> SpinState:
        """From the body angular velocity ``(W_l, W_i, W_s)`` at t = 0, rad/day."""
    @staticmethod
    def from_energy_momentum(body: Body, *, energy_km2_per_day2: float, momentum_km2_per_day: float) -> SpinState:
        """From the energy and angular momentum per unit mass."""
    @staticmethod
    def from_m2e(body: Body, *, m2e_km2: float, energy_km2_per_day2: float) -> SpinState:
        """From ``M^2/(2E)`` (km^2) and the energy per unit mass."""
    def with_initial_phi(self, *, convention: Convention, phi_rad: float) -> SpinState:
        """The same motion with the initial precession angle of a convention set."""
    def exact_reference(self) -> SpinState:
        """A copy that evaluates phi by Carlson's R_J at every call."""
    @property
    def body(self) -> Body: ...
    @property
    def mode(self) -> str:
        """``"LAM"`` or ``"SAM"``."""
    @property
    def k2(self) -> float:
        """The elliptic parameter m = k^2 (never the modulus)."""
    @property
    def k2_complement(self) -> float: ...
    @property
    def m2e_km2(self) -> float: ...
    @property
    def energy_km2_per_day2(self) -> float: ...
    @property
    def momentum_km2_per_day(self) -> float: ...
    @property
    def x(self) -> float: ...
    @property
    def taudot_per_day(self) -> float: ...
    @property
    def branch_sign(self) -> float: ...
    @property
    def time_offset_days(self) -> float: ...
    @property
    def is_principal_axis(self) -> bool: ...
    @property
    def uses_fast_path(self) -> bool: ...
    def periods(self) -> Periods:
        """The component periods (days)."""
    def bounds(self) -> dict[str, Any]:
        """The Appendix-A period bounds at this angular momentum."""
    def report(self, *, both: bool = False) -> dict[str, Any]:
        """The state as ``tumble spin --json`` reports it."""
    def attitude(self, t_days: ArrayLike) -> Float64Array:
        """Unit quaternions ``(w, x, y, z)``, shape (n, 4) or (4,)."""
    def attitude_matrix(self, t_days: ArrayLike) -> Float64Array:
        """Rotation matrices body to inertial, shape (n, 3, 3) or (3, 3)."""
    def euler_angles(self, t_days: ArrayLike, convention: Convention = "L") -> Float64Array:
        """``(phi, theta, psi)`` in radians, shape (n, 3) or (3,)."""
    def euler_rates(self, t_days: ArrayLike, convention: Convention = "L") -> Float64Array:
        """``(phi_dot, theta_dot, psi_dot)`` in rad/day, shape (n, 3) or (3,)."""
    def omega_body_rad_per_day(self, t_days: ArrayLike) -> Float64Array:
        """``(W_l, W_i, W_s)`` in rad/day, shape (n, 3) or (3,)."""

class Lightcurve:
    """A rendered lightcurve (``tumble simulate``'s ``lightcurve.csv``)."""
    @property
    def t_days(self) -> Float64Array: ...
    @property
    def flux(self) -> Float64Array: ...
    @property
    def mag(self) -> Float64Array: ...
    @property
    def phase_rad(self) -> Float64Array: ...
    @property
    def state(self) -> SpinState: ...
    @property
    def resolved_toml(self) -> str: ...

class Spectrum:
    """A spectrum with its peaks (``tumble spectrum``'s files)."""
    @property
    def method(self) -> str: ...
    @property
    def freq_cpd(self) -> Float64Array: ...
    @property
    def power(self) -> Float64Array: ...
    @property
    def amplitude(self) -> Float64Array | None: ...
    @property
    def window_freq_cpd(self) -> Float64Array | None: ...
    @property
    def window_power(self) -> Float64Array | None: ...
    @property
    def peaks(self) -> list[dict[str, Any]]: ...
    @property
    def clean(self) -> dict[str, Any] | None: ...
    @property
    def time_origin_days(self) -> float: ...
    @property
    def span_days(self) -> float: ...
    @property
    def resolution_cpd(self) -> float: ...

def simulate(scenario: Mapping[str, Any] | str | PathLike[str], *, base_dir: str | PathLike[str] | None = None) -> Lightcurve:
    """Render a scenario (a dict, a TOML text or a TOML file's path) as ``tumble simulate``."""

def observe(
    t_days: ArrayLike,
    mag: ArrayLike,
    err: ArrayLike | None = None,
    *,
    seed: int,
    hours_per_night: float = 8.0,
    night_start_days: float = 0.0,
    windows: Sequence[tuple[float, float]] | None = None,
    drop_fraction: float = 0.3,
    noise_mag: float = 0.05,
) -> dict[str, Float64Array | None]:
    """An observing run applied to a lightcurve, as ``tumble observe``."""

def spectrum(
    t_days: ArrayLike,
    mag: ArrayLike,
    err: ArrayLike | None = None,
    *,
    method: Literal["lomb-scargle", "dirty", "clean", "fft"] = "lomb-scargle",
    fmax_cpd: float = 20.0,
    fmin_cpd: float = 0.0,
    oversampling: float = 10.0,
    fast_rel_tol: float | None = None,
    gain: float = 0.5,
    max_iterations: int = 500,
    noise_threshold_mag: float | None = None,
    zero_pad: int = 4,
    taper: Literal["none", "hann"] = "none",
    min_snr: float = 4.0,
    noise_window_cpd: float | None = None,
    max_peaks: int = 30,
) -> Spectrum:
    """The spectrum of a series with its peaks, as ``tumble spectrum``."""

def identify(
    peaks: Sequence[Mapping[str, Any]] | ArrayLike,
    *,
    p_psi_days: float,
    resolution_cpd: float,
    p_phi_l_days: float | None = None,
    p_phi_s_days: float | None = None,
    mode: Mode | None = None,
    power: ArrayLike | None = None,
) -> list[dict[str, Any]]:
    """Peaks named as ``n/P_phi + m/P_psi``, as ``tumble identify --json``."""

def analyze(
    t_days: ArrayLike,
    mag: ArrayLike,
    err: ArrayLike | None = None,
    *,
    block: Sequence[Any] | ArrayLike | None = None,
    zero_point: Literal["auto", "fit", "fixed"] = "auto",
    order: int = 4,
    fmax_per_hour: float | None = None,
    fmin_per_hour: float | None = None,
    seed_peaks: int = 6,
    seed_per_hour: ArrayLike | None = None,
    global_scan: bool = False,
    global_fmax_per_hour: float | None = None,
    candidates: int = 10,
    b_over_a: tuple[float, float] | None = None,
    c_over_a: tuple[float, float] | None = None,
    semi_axes_km: ArrayLike | None = None,
    published_period_hours: float | None = None,
    published_per_hour: tuple[float, float] | None = None,
    name: str = "array",
    time_scale: str = "days",
) -> dict[str, Any]:
    """The blind analysis's summary, as ``tumble analyze``'s ``summary.json``."""

def invert(
    t_days: ArrayLike,
    mag: ArrayLike,
    err: ArrayLike | None = None,
    *,
    block: Sequence[Any] | ArrayLike | None = None,
    zero_point: Literal["auto", "fit", "fixed"] = "auto",
    order: int = 4,
    fmax_per_hour: float | None = None,
    fmin_per_hour: float | None = None,
    seed_peaks: int = 6,
    seed_per_hour: ArrayLike | None = None,
    global_scan: bool = False,
    global_fmax_per_hour: float | None = None,
    candidates: int = 10,
    b_over_a: tuple[float, float] | None = None,
    c_over_a: tuple[float, float] | None = None,
    semi_axes_km: ArrayLike | None = None,
    phase_deg: float | None = None,
    seeds: int = 200,
    search_seed: int = 1,
    noise_widths: float = 1.0,
    law: Literal["lommel-seeliger", "lambert", "hapke-c", "hapke-s"] = "lommel-seeliger",
    facet_resolution: int = 12,
    min_axis_ratio: float = ...,
    profiled: int = 1,
    random_starts: int = 24,
    fits_per_seed: int = 3,
    polished_per_model: int = 4,
    restart_above_reduced_chi2: float | None = 1.5,
    seed_hours: Sequence[str] | None = None,
    lattice_seeds: bool = False,
    alternative_seeds: int = 0,
    analysis_summary: Mapping[str, Any] | str | None = None,
) -> dict[str, Any]:
    """The physical-model inversion's report, as ``tumble invert``'s ``solutions.json``."""

_ROW_COLUMNS: list[str]

def _analyze_many_flat(
    offsets: npt.NDArray[np.int64],
    t_days: npt.NDArray[np.float64],
    mag: npt.NDArray[np.float64],
    mag_err: npt.NDArray[np.float64] | None = None,
    block: npt.NDArray[np.int64] | None = None,
    *,
    preset: str = "full",
) -> dict[str, Any]:
    """The result columns of many objects given as flat columns (use :func:`tumble.analyze_many`)."""
    ...

def _synthetic_survey(
    n_objects: int, *, first_case: int = 0, max_points: int = 300, seed: int = 1
) -> dict[str, Any]:
    """The flat columns of a synthetic survey (use :func:`tumble.synthetic_survey`)."""
    ...
