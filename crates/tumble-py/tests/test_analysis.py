"""analyze and invert: the same summary and report as `tumble analyze --json` and
`tumble invert --json` on the same series (small inputs, to keep the run short)."""

import json

import numpy as np
import pytest

import tumble
from conftest import plain, read_csv

# A quick inversion: few seeds and starts (the CLI gets the same flags).
QUICK = {"seeds": 3, "random_starts": 2, "fits_per_seed": 1, "polished_per_model": 1,
         "profiled": 0, "restart_above_reduced_chi2": None, "phase_deg": 16.3}
QUICK_FLAGS = ["--seeds", 3, "--random-starts", 2, "--fits-per-seed", 1, "--polished-per-model", 1,
               "--profiled", 0, "--no-restart", "--phase-deg", 16.3]


@pytest.fixture(scope="module")
def analyzed(cli, short_observed, tmp_path_factory):
    out = tmp_path_factory.mktemp("an") / "out"
    want = json.loads(cli("analyze", short_observed, "--out", out, "--json", "--order", 3))
    s = read_csv(short_observed)
    got = tumble.analyze(s["time_days"], s["mag"], s["mag_err"], order=3,
                         name=str(short_observed), time_scale="days")
    return got, want


def test_analyze_is_the_cli_summary(analyzed):
    got, want = analyzed
    assert plain(got) == want


def test_analyze_gives_arrays_and_keys(analyzed):
    got, _ = analyzed
    assert isinstance(got["seed_bases_per_hour"], np.ndarray)
    assert got["seed_bases_per_hour"].dtype == np.float64
    assert got["n_points"] > 0 and "verdict" in got


def test_analyze_with_blocks_is_the_cli(cli, short_observed, tmp_path):
    s = read_csv(short_observed)
    night = np.floor(s["time_days"]).astype(int)
    path = tmp_path / "blocks.csv"
    with open(path, "w") as f:
        f.write("time_days,mag,mag_err,night\n")
        for t, m, e, n in zip(s["time_days"], s["mag"], s["mag_err"], night):
            f.write(f"{float(t)!r},{float(m)!r},{float(e)!r},n{n}\n")
    want = json.loads(cli("analyze", path, "--out", tmp_path / "out", "--json", "--order", 3,
                          "--block-col", "night"))
    got = tumble.analyze(s["time_days"], s["mag"], s["mag_err"], order=3,
                         block=[f"n{n}" for n in night], name=str(path))
    assert plain(got) == want


def test_analyze_input_checks(short_observed):
    s = read_csv(short_observed)
    t, m = s["time_days"], s["mag"]
    with pytest.raises(tumble.TumbleError, match="3 labels"):
        tumble.analyze(t, m, block=[0, 1, 2])
    with pytest.raises(tumble.TumbleError, match="zero_point"):
        tumble.analyze(t, m, zero_point="floating")
    with pytest.raises(tumble.TumbleError, match="b_over_a takes 2"):
        tumble.analyze(t, m, b_over_a=(0.1, 0.5, 0.9))
    with pytest.raises(tumble.TumbleError, match="inf"):
        tumble.analyze(np.where(np.arange(len(t)) == 0, np.inf, t), m)
    with pytest.raises(tumble.TumbleError, match="fmax_per_hour"):
        tumble.analyze(t, m, fmax_per_hour=0.0)


def without_timing(report):
    # The wall time and the throughput are the only fields that differ between runs.
    return {k: v for k, v in report.items() if k not in ("elapsed_s", "model_points_per_s")}


def test_invert_is_the_cli_report(cli, short_observed, tmp_path):
    flags = [str(f) for f in QUICK_FLAGS]
    want = json.loads(cli("invert", short_observed, "--out", tmp_path / "inv", "--json", "--order", 3, *flags))
    s = read_csv(short_observed)
    got = tumble.invert(s["time_days"], s["mag"], s["mag_err"], order=3, **QUICK)
    assert without_timing(plain(got)) == without_timing(want)
    assert got["solutions"], "the inversion found no solution"


def test_invert_from_a_prior_summary_and_seed_hours(analyzed, short_observed):
    got, _ = analyzed
    s = read_csv(short_observed)
    rep = tumble.invert(s["time_days"], s["mag"], s["mag_err"], order=3, analysis_summary=got,
                        seed_hours=["LAM:4.104,11.832"], **QUICK)
    assert rep["solutions"]
    with pytest.raises(tumble.TumbleError, match="seed_hours"):
        tumble.invert(s["time_days"], s["mag"], seed_hours=["XAM:1"], **QUICK)
    with pytest.raises(tumble.TumbleError, match="law"):
        tumble.invert(s["time_days"], s["mag"], law="phong", **QUICK)
