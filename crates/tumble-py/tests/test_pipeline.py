"""simulate, observe, spectrum and identify: the same numbers as the CLI on the same inputs,
compared with == (the CLI writes shortest round-trip floats, so parsing gives its exact f64)."""

import json

import numpy as np
import pytest

import tumble
from conftest import plain, read_csv

EXAMPLE_DICT = {
    "shape": {"kind": "ellipsoid", "semi_axes_km": [6.0, 5.0, 3.0], "resolution": 24},
    "spin": {"mode": "LAM", "p_phi_l_days": 0.171, "p_psi_days": 0.493},
    "geometry": {"observer": [1.0, 0.0, 0.5], "sun": [1.0, 0.3, 0.4]},
    "scattering": {"law": "lommel-seeliger", "w": 0.1},
    "times": {"start_days": 0.0, "end_days": 10.0, "step_minutes": 10.0},
}


def test_simulate_is_the_cli_lightcurve(example_toml, simulated):
    want = read_csv(simulated)
    lc = tumble.simulate(example_toml)
    assert np.array_equal(lc.t_days, want["time_days"])
    assert np.array_equal(lc.flux, want["flux"])
    assert np.array_equal(lc.mag, want["mag"])
    assert lc.phase_rad.shape == lc.t_days.shape
    assert lc.state.mode == "LAM" and "[shape]" in lc.resolved_toml
    # The same scenario as a dict (integers where the file has floats), as TOML text, as a str path.
    d = dict(EXAMPLE_DICT, shape=dict(EXAMPLE_DICT["shape"], semi_axes_km=[6, 5, 3]))
    for s in (d, example_toml.read_text(), str(example_toml)):
        assert np.array_equal(tumble.simulate(s).mag, want["mag"])


def test_simulate_errors_name_the_key(tmp_path):
    bad = dict(EXAMPLE_DICT, spin={"mode": "LAM", "p_phi_l_days": 0.171})
    with pytest.raises(tumble.TumbleError, match="spin"):
        tumble.simulate(bad)
    with pytest.raises(tumble.TumbleError, match="unknown field"):
        tumble.simulate(dict(EXAMPLE_DICT, colour={}))
    with pytest.raises(tumble.TumbleError, match="cannot read"):
        tumble.simulate(tmp_path / "missing.toml")
    with pytest.raises(tumble.TumbleError, match="finite"):
        tumble.simulate(dict(EXAMPLE_DICT, spin=dict(EXAMPLE_DICT["spin"], p_psi_days=float("nan"))))
    with pytest.raises(tumble.TumbleError):
        tumble.simulate(42)


@pytest.mark.parametrize(
    "kwargs,flags",
    [
        ({}, []),
        ({"hours_per_night": 6.0, "night_start_days": 0.25, "drop_fraction": 0.1, "noise_mag": 0.0},
         ["--hours-per-night", 6, "--night-start-days", 0.25, "--drop-fraction", 0.1, "--noise-mag", 0]),
    ],
)
def test_observe_is_the_cli(cli, simulated, tmp_path, kwargs, flags):
    lc = read_csv(simulated)
    out = tmp_path / "o.csv"
    cli("observe", simulated, "--out", out, "--seed", 7, *flags)
    want = read_csv(out)
    got = tumble.observe(lc["time_days"], lc["mag"], seed=7, **kwargs)
    assert np.array_equal(got["t_days"], want["time_days"])
    assert np.array_equal(got["mag"], want["mag"])
    if "mag_err" in want:
        assert np.array_equal(got["mag_err"], want["mag_err"])
    else:
        assert got["mag_err"] is None


def test_observe_with_windows(cli, simulated, tmp_path):
    lc = read_csv(simulated)
    (tmp_path / "w.csv").write_text("start_days,end_days\n0.5,1.5\n3,4.25\n")
    cli("observe", simulated, "--out", tmp_path / "o.csv", "--seed", 3, "--windows", tmp_path / "w.csv")
    want = read_csv(tmp_path / "o.csv")
    got = tumble.observe(lc["time_days"], lc["mag"], seed=3, windows=[(0.5, 1.5), (3, 4.25)])
    assert np.array_equal(got["t_days"], want["time_days"]) and np.array_equal(got["mag"], want["mag"])
    with pytest.raises(tumble.TumbleError, match="start_days < end_days"):
        tumble.observe(lc["time_days"], lc["mag"], seed=3, windows=[(2.0, 1.0)])
    with pytest.raises(tumble.TumbleError, match="drop_fraction"):
        tumble.observe(lc["time_days"], lc["mag"], seed=3, drop_fraction=1.5)


def spectrum_of_cli(cli, path, tmp_path, flags):
    out = tmp_path / "spec"
    cli("spectrum", path, "--out", out, *flags)
    files = {"spectrum": read_csv(out / "spectrum.csv"),
             "peaks": json.loads((out / "peaks.json").read_text())}
    if (out / "window.csv").exists():
        files["window"] = read_csv(out / "window.csv")
    files["summary"] = json.loads((out / "summary.json").read_text())
    return files


@pytest.mark.parametrize(
    "method,kwargs,flags",
    [
        ("lomb-scargle", {}, []),
        ("dirty", {"fmax_cpd": 15.0}, ["--fmax-cpd", 15]),
        ("clean", {"fmax_cpd": 12.0, "max_iterations": 200}, ["--fmax-cpd", 12, "--max-iterations", 200]),
        ("lomb-scargle", {"fast_rel_tol": 1e-6, "min_snr": 3.0}, ["--fast-rel-tol", 1e-6, "--min-snr", 3]),
    ],
)
def test_spectrum_is_the_cli(cli, observed, tmp_path, method, kwargs, flags):
    s = read_csv(observed)
    want = spectrum_of_cli(cli, observed, tmp_path, ["--method", method, *flags])
    got = tumble.spectrum(s["time_days"], s["mag"], s["mag_err"], method=method, **kwargs)
    assert np.array_equal(got.freq_cpd, want["spectrum"]["freq_cpd"])
    assert np.array_equal(got.power, want["spectrum"]["power"])
    if "amplitude" in want["spectrum"]:
        assert np.array_equal(got.amplitude, want["spectrum"]["amplitude"])
    else:
        assert got.amplitude is None
    if "window" in want:
        assert np.array_equal(got.window_freq_cpd, want["window"]["freq_cpd"])
        assert np.array_equal(got.window_power, want["window"]["power"])
    assert plain(got.peaks) == want["peaks"]
    assert got.resolution_cpd == want["summary"]["resolution_cpd"]
    assert got.time_origin_days == want["summary"]["time_origin_days"]
    assert (got.clean is not None) == (method == "clean")


def test_fft_spectrum_is_the_cli(cli, simulated, tmp_path):
    lc = read_csv(simulated)
    want = spectrum_of_cli(cli, simulated, tmp_path, ["--method", "fft", "--ignore-errors"])
    got = tumble.spectrum(lc["time_days"], lc["mag"], method="fft")
    assert np.array_equal(got.power, want["spectrum"]["power"])
    assert np.array_equal(got.amplitude, want["spectrum"]["amplitude"])
    assert plain(got.peaks) == want["peaks"]
    # A padding factor whose transform cannot be allocated is refused, not an abort.
    with pytest.raises(tumble.TumbleError, match="zero_pad_factor"):
        tumble.spectrum(lc["time_days"], lc["mag"], method="fft", zero_pad=10**9)


def test_spectrum_input_checks(observed):
    s = read_csv(observed)
    t, m = s["time_days"], s["mag"]
    with pytest.raises(tumble.TumbleError, match="one length"):
        tumble.spectrum(t, m[:-1])
    with pytest.raises(tumble.TumbleError, match=r"mag\[2\] is NaN"):
        tumble.spectrum(t, np.where(np.arange(len(m)) == 2, np.nan, m))
    with pytest.raises(tumble.TumbleError, match="1-D"):
        tumble.spectrum(np.vstack([t, t]), m)
    with pytest.raises(tumble.TumbleError, match="complex"):
        tumble.spectrum(t, m.astype(complex))
    with pytest.raises(tumble.TumbleError, match="positive"):
        tumble.spectrum(t, m, -s["mag_err"])
    with pytest.raises(tumble.TumbleError, match="method"):
        tumble.spectrum(t, m, method="wavelet")
    with pytest.raises(tumble.TumbleError, match="fmax_cpd"):
        tumble.spectrum(t, m, fmax_cpd=-1.0)
    with pytest.raises(tumble.TumbleError, match="evenly sampled"):
        tumble.spectrum(t, m, method="fft")
    with pytest.raises(tumble.TumbleError, match="at least 3 points"):
        tumble.spectrum([0.0, 1.0], [0.1, 0.2])
    with pytest.raises(TypeError):
        tumble.spectrum(t, m, None, "dirty")  # options are keyword-only
    # Integer magnitudes convert exactly.
    ints = tumble.spectrum(t, np.round(m * 1000).astype(np.int32))
    assert np.array_equal(ints.power, tumble.spectrum(t, np.round(m * 1000)).power)


def test_identify_is_the_cli(cli, observed, tmp_path):
    s = read_csv(observed)
    out = tmp_path / "spec"
    cli("spectrum", observed, "--out", out)
    want = json.loads(cli("identify", out / "peaks.json", "--p-phi-l-days", 0.171,
                          "--p-psi-days", 0.493, "--mode", "lam", "--json"))
    sp = tumble.spectrum(s["time_days"], s["mag"], s["mag_err"])
    got = tumble.identify(sp.peaks, p_phi_l_days=0.171, p_psi_days=0.493,
                          resolution_cpd=sp.resolution_cpd, mode="LAM")
    assert plain(got) == want
    # S-convention periods name the same lines; plain frequencies work too.
    p_phi_s = 1 / (1 / 0.171 + 1 / 0.493)
    want_s = json.loads(cli("identify", out / "peaks.json", "--p-phi-s-days", repr(p_phi_s),
                            "--p-psi-days", 0.493, "--json"))
    got_s = tumble.identify(sp.peaks, p_phi_s_days=p_phi_s, p_psi_days=0.493,
                            resolution_cpd=sp.resolution_cpd)
    assert plain(got_s) == want_s
    freqs = np.array([p["freq_cpd"] for p in sp.peaks])
    named = tumble.identify(freqs, p_phi_l_days=0.171, p_psi_days=0.493,
                            resolution_cpd=sp.resolution_cpd)
    assert [p["freq_cpd"] for p in named] == list(freqs)
    with pytest.raises(tumble.TumbleError, match="one of p_phi_l_days"):
        tumble.identify(freqs, p_psi_days=0.493, resolution_cpd=0.1)
    with pytest.raises(tumble.TumbleError, match="positive"):
        tumble.identify(freqs, p_phi_l_days=-1.0, p_psi_days=0.493, resolution_cpd=0.1)
    with pytest.raises(tumble.TumbleError, match="no number"):
        tumble.identify([{"freq_cpd": 1.0}], p_phi_l_days=0.171, p_psi_days=0.493, resolution_cpd=0.1)
