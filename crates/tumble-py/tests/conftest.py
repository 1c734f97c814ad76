"""Shared fixtures: the CLI binary (the reference every binding is compared with, bit for bit),
the example scenario and an observed series made by the CLI."""

import csv
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[3]


def read_csv(path):
    """Columns of a CSV written by the CLI, parsed with Python's float (exact for the
    shortest round-trip text the CLI writes)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


@pytest.fixture(scope="session")
def tumble_bin():
    """The CLI: $TUMBLE_BIN or target/release/tumble. Missing is a failure, not a skip: without
    it nothing is compared."""
    path = Path(os.environ.get("TUMBLE_BIN", REPO / "target" / "release" / "tumble"))
    if not path.is_file():
        pytest.fail(
            f"the tumble CLI is missing at {path}: build it with "
            "`cargo build --release -p tumble-cli` or set TUMBLE_BIN"
        )
    return path


@pytest.fixture(scope="session")
def cli(tumble_bin):
    """Run the CLI; returns its stdout (fails the test on a non-zero exit)."""

    def run(*args, cwd=None):
        out = subprocess.run(
            [str(tumble_bin), *map(str, args)], capture_output=True, text=True, cwd=cwd
        )
        assert out.returncode == 0, f"tumble {' '.join(map(str, args))}: {out.stderr}"
        return out.stdout

    return run


@pytest.fixture(scope="session")
def example_toml():
    return REPO / "examples" / "lam_ellipsoid_fixed.toml"


@pytest.fixture(scope="session")
def simulated(cli, example_toml, tmp_path_factory):
    """The example's lightcurve.csv from `tumble simulate`."""
    out = tmp_path_factory.mktemp("sim") / "run"
    cli("simulate", example_toml, "--out", out)
    return out / "lightcurve.csv"


@pytest.fixture(scope="session")
def observed(cli, simulated, tmp_path_factory):
    """`tumble observe --seed 1` of the example's lightcurve: about 330 points over 10 days."""
    path = tmp_path_factory.mktemp("obs") / "observed.csv"
    cli("observe", simulated, "--out", path, "--seed", 1)
    return path


@pytest.fixture(scope="session")
def short_observed(cli, tmp_path_factory):
    """A short observed series for analyze and invert (fast): 3 days of the example, observed."""
    d = tmp_path_factory.mktemp("short")
    toml = (REPO / "examples" / "lam_ellipsoid_fixed.toml").read_text()
    toml = toml.replace("end_days = 10.0", "end_days = 3.0").replace(
        "step_minutes = 10.0", "step_minutes = 15.0"
    )
    (d / "short.toml").write_text(toml)
    cli("simulate", d / "short.toml", "--out", d / "run")
    cli(
        "observe", d / "run" / "lightcurve.csv", "--out", d / "observed.csv",
        "--seed", 2, "--hours-per-night", 12, "--drop-fraction", 0.1, "--noise-mag", 0.02,
    )
    return d / "observed.csv"


def load_json(text):
    return json.loads(text)


def plain(x):
    """A binding's result with arrays as lists (NaN as None, as JSON writes non-finite
    values), for an exact comparison with the CLI's JSON."""
    if isinstance(x, np.ndarray):
        return [None if not np.isfinite(v) else float(v) for v in x.tolist()]
    if isinstance(x, dict):
        return {k: plain(v) for k, v in x.items()}
    if isinstance(x, list):
        return [plain(v) for v in x]
    if isinstance(x, float) and not np.isfinite(x):
        return None
    return x
