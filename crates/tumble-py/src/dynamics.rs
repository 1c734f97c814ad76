//! `Body`, `SpinState` and `Periods`: the library's `tumble::dynamics`, vectorised over numpy
//! arrays of times.

use numpy::IntoPyArray;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tumble::dynamics::report::SpinReport;
use tumble::dynamics::{Body, Convention, Mode, PeriodSolutions, SpinState};

use crate::convert::{error, finite, fixed, float_array, lib_err, report_to_py};

fn mode_of(name: &str) -> PyResult<Mode> {
    name.parse::<Mode>().map_err(lib_err)
}

fn convention_of(name: &str) -> PyResult<Convention> {
    name.parse::<Convention>().map_err(lib_err)
}

/// A rigid body by its principal moments of inertia per unit mass (km^2), sorted
/// ``I_l <= I_i <= I_s`` (long, intermediate, short axis).
///
/// Build it with ``Body.from_semi_axes_km((a, b, c))`` (a homogeneous ellipsoid, axes in any
/// order) or ``Body.from_moments_km2((I1, I2, I3))``; ``Body((a, b, c))`` is the first.
#[pyclass(name = "Body", module = "tumble", frozen, from_py_object)]
#[derive(Clone)]
pub struct PyBody {
    pub(crate) inner: Body,
}

#[pymethods]
impl PyBody {
    /// A homogeneous ellipsoid from its three semi-axes in km, in any order.
    #[new]
    fn new(py: Python<'_>, semi_axes_km: &Bound<'_, PyAny>) -> PyResult<Self> {
        Self::from_semi_axes_km(py, semi_axes_km)
    }

    /// A homogeneous ellipsoid from its three semi-axes in km, in any order (sorted; see
    /// ``axis_order``).
    #[staticmethod]
    fn from_semi_axes_km(py: Python<'_>, semi_axes_km: &Bound<'_, PyAny>) -> PyResult<Self> {
        let a = fixed::<3>(py, semi_axes_km, "semi_axes_km")?;
        Ok(PyBody {
            inner: Body::from_semi_axes_km(a).map_err(lib_err)?,
        })
    }

    /// A body from its principal moments per unit mass in km^2, in any order; they must satisfy
    /// the triangle inequality ``I_l + I_i >= I_s``.
    #[staticmethod]
    fn from_moments_km2(py: Python<'_>, moments_km2: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m = fixed::<3>(py, moments_km2, "moments_km2")?;
        Ok(PyBody {
            inner: Body::from_moments_km2(m).map_err(lib_err)?,
        })
    }

    /// ``(I_l, I_i, I_s)`` per unit mass, km^2, ascending.
    #[getter]
    fn moments_km2(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.inner.moments_km2();
        (a, b, c)
    }

    /// Which input index became the long, intermediate and short axis.
    #[getter]
    fn axis_order(&self) -> (usize, usize, usize) {
        let [a, b, c] = self.inner.axis_order();
        (a, b, c)
    }

    /// The sorted semi-axes ``a >= b >= c`` (km) of an ellipsoid, ``None`` for a body given by
    /// its moments.
    #[getter]
    fn semi_axes_km(&self) -> Option<(f64, f64, f64)> {
        self.inner.semi_axes_km().map(|[a, b, c]| (a, b, c))
    }

    /// True when all three moments are equal (no NPA rotation exists).
    #[getter]
    fn is_spherical(&self) -> bool {
        self.inner.is_spherical()
    }

    fn __repr__(&self) -> String {
        let [a, b, c] = self.inner.moments_km2();
        match self.inner.semi_axes_km() {
            Some([x, y, z]) => format!("Body(semi_axes_km=({x:?}, {y:?}, {z:?}))"),
            None => format!("Body.from_moments_km2(({a:?}, {b:?}, {c:?}))"),
        }
    }
}

/// Component periods of a spin state, days (eq 9: ``p_psi_days`` is the same in both
/// conventions; eq 10: ``1/p_phi_s_days = 1/p_phi_l_days + 1/p_psi_days``).
#[pyclass(name = "Periods", module = "tumble", frozen, get_all)]
pub struct PyPeriods {
    /// P_psi, days.
    p_psi_days: f64,
    /// P_phi in the L-convention, days.
    p_phi_l_days: f64,
    /// P_phi in the S-convention, days.
    p_phi_s_days: f64,
    /// P_theta in the L-convention, days.
    p_theta_l_days: f64,
    /// P_theta in the S-convention, days.
    p_theta_s_days: f64,
}

#[pymethods]
impl PyPeriods {
    /// The periods as a dict (the same names).
    fn as_dict(&self) -> Vec<(&'static str, f64)> {
        vec![
            ("p_psi_days", self.p_psi_days),
            ("p_phi_l_days", self.p_phi_l_days),
            ("p_phi_s_days", self.p_phi_s_days),
            ("p_theta_l_days", self.p_theta_l_days),
            ("p_theta_s_days", self.p_theta_s_days),
        ]
    }

    fn __repr__(&self) -> String {
        format!(
            "Periods(p_psi_days={:?}, p_phi_l_days={:?}, p_phi_s_days={:?}, p_theta_l_days={:?}, \
             p_theta_s_days={:?})",
            self.p_psi_days,
            self.p_phi_l_days,
            self.p_phi_s_days,
            self.p_theta_l_days,
            self.p_theta_s_days
        )
    }
}

/// A torque-free spin state of a body (exact, closed form; ``docs/CONVENTIONS.md``).
///
/// Constructors: ``from_periods_l``, ``from_periods_s`` (the inverse problem), ``from_omega``,
/// ``from_energy_momentum``, ``from_m2e``; ``solve_periods_l`` / ``solve_periods_s`` give the
/// solutions in both modes. Time-dependent methods take ``t_days`` as a float or a 1-D array.
#[pyclass(name = "SpinState", module = "tumble", frozen)]
pub struct PySpinState {
    pub(crate) inner: SpinState,
    /// The period request the state was solved from (convention, P_phi, P_psi), whose solutions
    /// in both modes `report` gives, as `tumble spin` does.
    pub(crate) request: Option<(Convention, f64, f64)>,
}

impl From<SpinState> for PySpinState {
    fn from(inner: SpinState) -> Self {
        PySpinState {
            inner,
            request: None,
        }
    }
}

/// The solutions of a period request that exist, as a dict by mode name.
fn solutions(
    py: Python<'_>,
    sols: PeriodSolutions,
    request: (Convention, f64, f64),
) -> PyResult<Py<PyDict>> {
    let d = PyDict::new(py);
    for (name, sol) in [("LAM", sols.lam), ("SAM", sols.sam)] {
        if let Ok(s) = sol {
            let state = PySpinState {
                inner: s,
                request: Some(request),
            };
            d.set_item(name, Py::new(py, state)?)?;
        }
    }
    Ok(d.unbind())
}

impl PySpinState {
    /// Evaluate `f` at every time (GIL released), rows of `N` values; a scalar time gives one row.
    fn rows<'py, const N: usize>(
        &self,
        py: Python<'py>,
        t_days: &Bound<'py, PyAny>,
        f: impl Fn(&SpinState, f64) -> [f64; N] + Send + Sync,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (t, scalar) = float_array(py, t_days, "t_days", true)?;
        let state = &self.inner;
        let flat: Vec<f64> = py.detach(|| t.iter().flat_map(|&t| f(state, t)).collect());
        if scalar {
            return Ok(numpy::PyArray1::from_vec(py, flat).into_any());
        }
        let arr = Array2::from_shape_vec((t.len(), N), flat)
            .map_err(|e| error(format!("internal shape error: {e}")))?;
        Ok(arr.into_pyarray(py).into_any())
    }
}

#[pymethods]
impl PySpinState {
    /// From the mode (``"LAM"`` or ``"SAM"``) and the L-convention periods ``P_phi_L``,
    /// ``P_psi`` (days): the inverse problem. Raises ``TumbleError`` when the ratio is below
    /// what the shape admits in that mode.
    #[staticmethod]
    #[pyo3(signature = (body, *, mode, p_phi_l_days, p_psi_days))]
    fn from_periods_l(
        py: Python<'_>,
        body: &PyBody,
        mode: &str,
        p_phi_l_days: f64,
        p_psi_days: f64,
    ) -> PyResult<Self> {
        let mode = mode_of(mode)?;
        let b = body.inner;
        let s = py
            .detach(|| SpinState::from_periods_l(&b, mode, p_phi_l_days, p_psi_days))
            .map_err(lib_err)?;
        Ok(PySpinState {
            inner: s,
            request: Some((Convention::L, p_phi_l_days, p_psi_days)),
        })
    }

    /// From the mode and the S-convention periods ``P_phi_S``, ``P_psi`` (days).
    #[staticmethod]
    #[pyo3(signature = (body, *, mode, p_phi_s_days, p_psi_days))]
    fn from_periods_s(
        py: Python<'_>,
        body: &PyBody,
        mode: &str,
        p_phi_s_days: f64,
        p_psi_days: f64,
    ) -> PyResult<Self> {
        let mode = mode_of(mode)?;
        let b = body.inner;
        let s = py
            .detach(|| SpinState::from_periods_s(&b, mode, p_phi_s_days, p_psi_days))
            .map_err(lib_err)?;
        Ok(PySpinState {
            inner: s,
            request: Some((Convention::S, p_phi_s_days, p_psi_days)),
        })
    }

    /// The states with L-convention periods ``(P_phi_L, P_psi)`` in each mode that has them:
    /// a dict ``{"LAM": SpinState, "SAM": SpinState}`` without the modes that do not.
    #[staticmethod]
    #[pyo3(signature = (body, *, p_phi_l_days, p_psi_days))]
    fn solve_periods_l(
        py: Python<'_>,
        body: &PyBody,
        p_phi_l_days: f64,
        p_psi_days: f64,
    ) -> PyResult<Py<PyDict>> {
        let b = body.inner;
        let sols = py.detach(|| tumble::dynamics::solve_periods_l(&b, p_phi_l_days, p_psi_days));
        solutions(py, sols, (Convention::L, p_phi_l_days, p_psi_days))
    }

    /// As ``solve_periods_l`` for S-convention periods ``(P_phi_S, P_psi)``.
    #[staticmethod]
    #[pyo3(signature = (body, *, p_phi_s_days, p_psi_days))]
    fn solve_periods_s(
        py: Python<'_>,
        body: &PyBody,
        p_phi_s_days: f64,
        p_psi_days: f64,
    ) -> PyResult<Py<PyDict>> {
        let b = body.inner;
        let sols = py.detach(|| tumble::dynamics::solve_periods_s(&b, p_phi_s_days, p_psi_days));
        solutions(py, sols, (Convention::S, p_phi_s_days, p_psi_days))
    }

    /// From the body angular velocity ``(W_l, W_i, W_s)`` at t = 0, rad/day (any signs).
    #[staticmethod]
    fn from_omega(
        py: Python<'_>,
        body: &PyBody,
        omega_rad_per_day: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let w = fixed::<3>(py, omega_rad_per_day, "omega_rad_per_day")?;
        let b = body.inner;
        let s = py
            .detach(|| SpinState::from_omega(&b, w))
            .map_err(lib_err)?;
        Ok(s.into())
    }

    /// From the energy ``E/mu`` (km^2/day^2) and angular momentum ``M/mu`` (km^2/day).
    #[staticmethod]
    #[pyo3(signature = (body, *, energy_km2_per_day2, momentum_km2_per_day))]
    fn from_energy_momentum(
        py: Python<'_>,
        body: &PyBody,
        energy_km2_per_day2: f64,
        momentum_km2_per_day: f64,
    ) -> PyResult<Self> {
        let b = body.inner;
        let s = py
            .detach(|| {
                SpinState::from_energy_momentum(&b, energy_km2_per_day2, momentum_km2_per_day)
            })
            .map_err(lib_err)?;
        Ok(s.into())
    }

    /// From ``M^2/(2E)`` (km^2) and the energy ``E/mu`` (km^2/day^2).
    #[staticmethod]
    #[pyo3(signature = (body, *, m2e_km2, energy_km2_per_day2))]
    fn from_m2e(
        py: Python<'_>,
        body: &PyBody,
        m2e_km2: f64,
        energy_km2_per_day2: f64,
    ) -> PyResult<Self> {
        let b = body.inner;
        let s = py
            .detach(|| SpinState::from_m2e(&b, m2e_km2, energy_km2_per_day2))
            .map_err(lib_err)?;
        Ok(s.into())
    }

    /// The same motion with the initial precession angle of one convention (``"L"`` or
    /// ``"S"``) set to ``phi_rad``.
    #[pyo3(signature = (*, convention, phi_rad))]
    fn with_initial_phi(&self, convention: &str, phi_rad: f64) -> PyResult<Self> {
        let c = convention_of(convention)?;
        let phi = finite("phi_rad", phi_rad)?;
        Ok(PySpinState {
            inner: self.inner.clone().with_initial_phi(c, phi),
            request: self.request,
        })
    }

    /// A copy that evaluates phi by Carlson's R_J at every call (the exact reference route).
    fn exact_reference(&self) -> Self {
        PySpinState {
            inner: self.inner.exact_reference(),
            request: self.request,
        }
    }

    /// The body.
    #[getter]
    fn body(&self) -> PyBody {
        PyBody {
            inner: *self.inner.body(),
        }
    }

    /// ``"LAM"`` (long-axis mode) or ``"SAM"`` (short-axis mode).
    #[getter]
    fn mode(&self) -> String {
        self.inner.mode().to_string()
    }

    /// The elliptic parameter m = k^2 of the motion (never the modulus k).
    #[getter]
    fn k2(&self) -> f64 {
        self.inner.k2()
    }

    /// 1 - m, the complementary parameter.
    #[getter]
    fn k2_complement(&self) -> f64 {
        self.inner.k2_complement()
    }

    /// ``M^2/(2E)`` per unit mass, km^2.
    #[getter]
    fn m2e_km2(&self) -> f64 {
        self.inner.m2e_km2()
    }

    /// Rotational energy per unit mass, km^2/day^2.
    #[getter]
    fn energy_km2_per_day2(&self) -> f64 {
        self.inner.energy_km2_per_day2()
    }

    /// Angular momentum per unit mass, km^2/day.
    #[getter]
    fn momentum_km2_per_day(&self) -> f64 {
        self.inner.momentum_km2_per_day()
    }

    /// The state variable x in [0, 1): 0 at principal-axis rotation, 1 at the separatrix.
    #[getter]
    fn x(&self) -> f64 {
        self.inner.x()
    }

    /// d tau / dt, 1/day.
    #[getter]
    fn taudot_per_day(&self) -> f64 {
        self.inner.taudot_per_day()
    }

    /// +1 on the paper's branch, -1 on its mirror.
    #[getter]
    fn branch_sign(&self) -> f64 {
        self.inner.branch_sign()
    }

    /// The time offset of the motion, days.
    #[getter]
    fn time_offset_days(&self) -> f64 {
        self.inner.time_offset_days()
    }

    /// True for rotation about a principal axis (not tumbling).
    #[getter]
    fn is_principal_axis(&self) -> bool {
        self.inner.is_principal_axis()
    }

    /// True when phi is evaluated by the Fourier fast path.
    #[getter]
    fn uses_fast_path(&self) -> bool {
        self.inner.uses_fast_path()
    }

    /// The component periods (days).
    fn periods(&self) -> PyPeriods {
        let p = self.inner.periods();
        PyPeriods {
            p_psi_days: p.psi_days,
            p_phi_l_days: p.phi_l_days,
            p_phi_s_days: p.phi_s_days,
            p_theta_l_days: p.theta_l_days,
            p_theta_s_days: p.theta_s_days,
        }
    }

    /// The Appendix-A period bounds at this angular momentum, as a dict (days).
    fn bounds(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        report_to_py(py, &self.inner.bounds())
    }

    /// The state as ``tumble spin --json`` reports it (a dict); ``both`` also reports the state
    /// with the same periods in the other mode.
    #[pyo3(signature = (*, both = false))]
    fn report(&self, py: Python<'_>, both: bool) -> PyResult<Py<PyAny>> {
        let p = self.inner.periods();
        let body = *self.inner.body();
        // The solutions of the request the state came from, else of its L-convention periods.
        let (convention, p_phi, p_psi) =
            self.request
                .unwrap_or((Convention::L, p.phi_l_days, p.psi_days));
        let sols = py.detach(|| match convention {
            Convention::L => tumble::dynamics::solve_periods_l(&body, p_phi, p_psi),
            Convention::S => tumble::dynamics::solve_periods_s(&body, p_phi, p_psi),
        });
        let other = sols.get(self.inner.mode().other());
        report_to_py(py, &SpinReport::new(&self.inner, other, both))
    }

    /// The attitude at ``t_days`` as unit quaternions ``(w, x, y, z)`` with ``w >= 0``
    /// (body to inertial, inertial Z along M): shape (n, 4), or (4,) for a scalar time.
    fn attitude<'py>(
        &self,
        py: Python<'py>,
        t_days: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.rows::<4>(py, t_days, |s, t| s.attitude(t).quaternion())
    }

    /// The attitude at ``t_days`` as row-major rotation matrices (columns: the body axes l, i, s
    /// in inertial coordinates): shape (n, 9), reshape to (n, 3, 3); (9,) for a scalar time.
    fn attitude_matrix<'py>(
        &self,
        py: Python<'py>,
        t_days: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let out = self.rows::<9>(py, t_days, |s, t| {
            let m = s.attitude(t).matrix;
            [
                m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
            ]
        })?;
        let ndim: usize = out.getattr("ndim")?.extract()?;
        if ndim == 2 {
            out.call_method1("reshape", ((-1, 3, 3),))
        } else {
            out.call_method1("reshape", ((3, 3),))
        }
    }

    /// Euler angles ``(phi, theta, psi)`` in radians of a convention (``"L"`` or ``"S"``):
    /// shape (n, 3), or (3,) for a scalar time. phi is continuous, theta in [0, pi], psi
    /// wrapped to (-pi, pi].
    #[pyo3(signature = (t_days, convention = "L"))]
    fn euler_angles<'py>(
        &self,
        py: Python<'py>,
        t_days: &Bound<'py, PyAny>,
        convention: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let c = convention_of(convention)?;
        self.rows::<3>(py, t_days, move |s, t| {
            let a = s.euler_angles(t, c);
            [a.phi_rad, a.theta_rad, a.psi_rad]
        })
    }

    /// Time derivatives ``(phi_dot, theta_dot, psi_dot)`` of the Euler angles, rad/day.
    #[pyo3(signature = (t_days, convention = "L"))]
    fn euler_rates<'py>(
        &self,
        py: Python<'py>,
        t_days: &Bound<'py, PyAny>,
        convention: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let c = convention_of(convention)?;
        self.rows::<3>(py, t_days, move |s, t| {
            let r = s.euler_rates(t, c);
            [
                r.phi_dot_rad_per_day,
                r.theta_dot_rad_per_day,
                r.psi_dot_rad_per_day,
            ]
        })
    }

    /// The body angular velocity ``(W_l, W_i, W_s)``, rad/day: shape (n, 3) or (3,).
    fn omega_body_rad_per_day<'py>(
        &self,
        py: Python<'py>,
        t_days: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.rows::<3>(py, t_days, |s, t| s.omega_body_rad_per_day(t))
    }

    fn __repr__(&self) -> String {
        let p = self.inner.periods();
        format!(
            "SpinState(mode={}, p_phi_l_days={:?}, p_psi_days={:?}, k2={:?})",
            self.inner.mode(),
            p.phi_l_days,
            p.psi_days,
            self.inner.k2()
        )
    }
}
