"""Body and SpinState: every constructor, the same report as `tumble spin --json`, attitude and
Euler angles vectorised over times."""

import json

import numpy as np
import pytest

import tumble
from conftest import plain


def spin_json(cli, *args):
    return json.loads(cli("spin", *args, "--json"))


def test_body_constructors():
    b = tumble.Body((3.0, 6.0, 5.0))
    assert b.axis_order == (1, 2, 0)
    assert b.semi_axes_km == (6.0, 5.0, 3.0)
    i_l, i_i, i_s = b.moments_km2
    assert i_l == (25.0 + 9.0) / 5.0 and i_l < i_i < i_s
    m = tumble.Body.from_moments_km2(b.moments_km2)
    assert m.moments_km2 == b.moments_km2 and m.semi_axes_km is None
    assert tumble.Body.from_semi_axes_km([6, 5, 3]).moments_km2 == b.moments_km2
    assert not b.is_spherical and tumble.Body((2, 2, 2)).is_spherical


@pytest.mark.parametrize(
    "make,flags",
    [
        (
            lambda b: tumble.SpinState.from_periods_l(b, mode="LAM", p_phi_l_days=0.171, p_psi_days=0.493),
            ["--mode", "lam", "--p-phi-l-days", "0.171", "--p-psi-days", "0.493"],
        ),
        (
            lambda b: tumble.SpinState.from_periods_s(b, mode="SAM", p_phi_s_days=0.1, p_psi_days=0.35),
            ["--mode", "sam", "--p-phi-s-days", "0.1", "--p-psi-days", "0.35"],
        ),
        (
            lambda b: tumble.SpinState.from_omega(b, [3.0, -1.0, 20.0]),
            ["--omega-rad-per-day=3,-1,20"],
        ),
        (
            lambda b: tumble.SpinState.from_energy_momentum(b, energy_km2_per_day2=500.0, momentum_km2_per_day=90.0),
            ["--energy-km2-per-day2", "500", "--momentum-km2-per-day", "90"],
        ),
        (
            lambda b: tumble.SpinState.from_m2e(b, m2e_km2=10.0, energy_km2_per_day2=300.0),
            ["--m2e-km2", "10", "--energy-km2-per-day2", "300"],
        ),
    ],
)
def test_every_constructor_reports_what_the_cli_reports(cli, make, flags):
    state = make(tumble.Body((6.0, 5.0, 3.0)))
    assert plain(state.report()) == spin_json(cli, "--semi-axes-km", "6,5,3", *flags)
    assert plain(state.report(both=True)) == spin_json(cli, "--semi-axes-km", "6,5,3", *flags, "--both")


def test_moments_body_matches_the_cli(cli):
    b = tumble.Body.from_moments_km2((12.2, 9.0, 6.8))
    s = tumble.SpinState.from_periods_l(b, mode="LAM", p_phi_l_days=0.2, p_psi_days=0.6)
    want = spin_json(cli, "--moments-km2", "12.2,9.0,6.8", "--mode", "lam",
                     "--p-phi-l-days", "0.2", "--p-psi-days", "0.6")
    assert plain(s.report()) == want


def test_periods_and_properties():
    b = tumble.Body((6.0, 5.0, 3.0))
    s = tumble.SpinState.from_periods_l(b, mode="LAM", p_phi_l_days=0.171, p_psi_days=0.493)
    p = s.periods()
    assert abs(p.p_phi_l_days - 0.171) < 1e-12 and abs(p.p_psi_days - 0.493) < 1e-12
    assert abs(1 / p.p_phi_s_days - (1 / p.p_phi_l_days + 1 / p.p_psi_days)) < 1e-12
    assert dict(p.as_dict())["p_psi_days"] == p.p_psi_days
    assert s.mode == "LAM" and 0 < s.k2 < 1 and s.k2 + s.k2_complement == pytest.approx(1)
    assert s.body.moments_km2 == b.moments_km2
    assert s.bounds()["mode"] == "LAM"
    both = tumble.SpinState.solve_periods_l(b, p_phi_l_days=0.171, p_psi_days=0.493)
    assert "LAM" in both and both["LAM"].periods().p_psi_days == p.p_psi_days
    sboth = tumble.SpinState.solve_periods_s(b, p_phi_s_days=p.p_phi_s_days, p_psi_days=p.p_psi_days)
    assert "LAM" in sboth
    shifted = s.with_initial_phi(convention="S", phi_rad=0.5)
    assert shifted.euler_angles(0.0, "S")[0] == 0.5
    assert s.exact_reference().periods().p_psi_days == pytest.approx(p.p_psi_days, rel=1e-12)


def test_attitude_and_angles_are_vectorised():
    s = tumble.SpinState.from_periods_l(tumble.Body((6, 5, 3)), mode="LAM", p_phi_l_days=0.171, p_psi_days=0.493)
    t = np.linspace(0.0, 2.0, 101)
    q = s.attitude(t)
    assert q.shape == (101, 4) and q.dtype == np.float64
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0) and (q[:, 0] >= 0).all()
    assert np.array_equal(s.attitude(t[7]), q[7])
    r = s.attitude_matrix(t)
    assert r.shape == (101, 3, 3)
    assert np.allclose(r[5] @ r[5].T, np.eye(3))
    for conv in ("L", "S"):
        e = s.euler_angles(t, conv)
        assert e.shape == (101, 3)
        assert ((e[:, 1] >= 0) & (e[:, 1] <= np.pi)).all()
        assert np.array_equal(s.euler_angles(t[3], convention=conv), e[3])
        assert s.euler_rates(t, conv).shape == (101, 3)
    assert s.omega_body_rad_per_day(t).shape == (101, 3)
    # Integer times convert exactly; a list works too.
    assert np.array_equal(s.attitude(np.arange(3)), s.attitude([0.0, 1.0, 2.0]))


def test_dynamics_errors_carry_the_library_messages():
    with pytest.raises(tumble.TumbleError, match="semi-axis 1 must be a positive"):
        tumble.Body((6.0, -5.0, 3.0))
    with pytest.raises(tumble.TumbleError, match="triangle inequality"):
        tumble.Body.from_moments_km2((1.0, 1.0, 5.0))
    with pytest.raises(tumble.TumbleError, match="below the minimum"):
        tumble.SpinState.from_periods_l(tumble.Body((6, 5, 3)), mode="LAM", p_phi_l_days=1.0, p_psi_days=0.5)
    with pytest.raises(tumble.TumbleError, match="unknown rotation mode"):
        tumble.SpinState.from_periods_l(tumble.Body((6, 5, 3)), mode="XAM", p_phi_l_days=1.0, p_psi_days=0.5)
    with pytest.raises(tumble.TumbleError, match="sphere"):
        tumble.SpinState.from_omega(tumble.Body((2, 2, 2)), [1.0, 2.0, 3.0])
    with pytest.raises(tumble.TumbleError, match="takes 3 numbers"):
        tumble.Body((6.0, 5.0))
    assert issubclass(tumble.TumbleError, ValueError)


def test_bad_times_are_refused():
    s = tumble.SpinState.from_periods_l(tumble.Body((6, 5, 3)), mode="LAM", p_phi_l_days=0.171, p_psi_days=0.493)
    with pytest.raises(tumble.TumbleError, match=r"t_days\[1\] is NaN"):
        s.attitude([0.0, np.nan])
    with pytest.raises(tumble.TumbleError, match="inf"):
        s.euler_angles(np.inf)
    with pytest.raises(tumble.TumbleError, match="1-D"):
        s.attitude(np.zeros((2, 2)))
    with pytest.raises(tumble.TumbleError, match="complex"):
        s.attitude(np.array([1j]))
    with pytest.raises(tumble.TumbleError, match="dtype"):
        s.attitude(["a", "b"])
    with pytest.raises(tumble.TumbleError, match="dtype"):
        s.attitude(np.array([object()]))
    with pytest.raises(tumble.TumbleError, match="2\\^53"):
        s.attitude(np.array([2**60], dtype=np.int64))
    with pytest.raises(tumble.TumbleError, match="unknown Euler-angle convention"):
        s.euler_angles(0.0, "X")
