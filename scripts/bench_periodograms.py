#!/usr/bin/env python3
"""Side-by-side Lomb-Scargle benchmark: astropy (method "fast" and the exact "cython"), nifty-ls
(finufft backend), and tumble (direct and fast).

Data: ../shared/bench-data/{small,large}.csv (t_days, mag, err; the README there is the answer key).
Grid (the issue's): f = 0.01 + k df, df = 0.1/T, up to 20 c/d (Nf 5863 small, 23871 large).
Options: floating mean, centred data, weights 1/err^2, standard normalisation, everywhere.

Timings are compute only (data loaded and the grid built beforehand), medians over repeats, in
one session. Accuracy: max |p - p_exact| / max p_exact, against astropy's exact "cython" power.

tumble is measured by its criterion bench, run from this script:
    cargo bench -p tumble --bench periodogram
(criterion's median is read from <target>/criterion/periodogram_<set>/<bench>/new/estimates.json;
<target> is $CARGO_TARGET_DIR or <workspace>/target). --no-cargo reads the last results instead.

Usage (Python venv with numpy, astropy, nifty-ls):
    python3 -m venv /tmp/lsvenv && /tmp/lsvenv/bin/pip install numpy astropy nifty-ls
    /tmp/lsvenv/bin/python scripts/bench_periodograms.py [--workspace DIR] [--no-cargo]
        [--repeats 15] [--exact-repeats 3] [--skip-exact-large]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, ".."))
DATA = os.path.normpath(os.path.join(ROOT, "..", "shared", "bench-data"))


def load(name):
    d = np.loadtxt(os.path.join(DATA, f"{name}.csv"), delimiter=",", skiprows=1)
    return d[:, 0], d[:, 1], d[:, 2]


def grid(t):
    span = t.max() - t.min()
    df = 0.1 / span
    # Same count as tumble's FreqGrid::from_range (a relative slack of 4 eps keeps an exact end).
    nf = int(np.floor((20.0 - 0.01) / df * (1 + 4 * np.finfo(float).eps))) + 1
    return 0.01, df, nf


def median_time(fn, repeats):
    fn()  # warm-up (plans, caches, thread pools)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def run_cargo(workspace):
    cmd = ["cargo", "bench", "-p", "tumble", "--bench", "periodogram"]
    print("running:", " ".join(cmd), "in", workspace, file=sys.stderr)
    subprocess.run(cmd, cwd=workspace, check=True, stdout=subprocess.DEVNULL)


def tumble_median(workspace, name, bench):
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(workspace, "target"))
    path = os.path.join(target, "criterion", f"periodogram_{name}", bench, "new", "estimates.json")
    try:
        with open(path) as fh:
            return json.load(fh)["median"]["point_estimate"] * 1e-9
    except FileNotFoundError:
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workspace", default=ROOT, help="tumble workspace to bench (default: this repo)")
    ap.add_argument("--no-cargo", action="store_true", help="read the last criterion results only")
    ap.add_argument("--repeats", type=int, default=15, help="repeats of the fast methods")
    ap.add_argument("--exact-repeats", type=int, default=3, help="repeats of astropy's exact method")
    ap.add_argument("--skip-exact-large", action="store_true", help="skip astropy cython on large (~20 s)")
    args = ap.parse_args()

    from astropy.timeseries import LombScargle
    try:
        import nifty_ls
    except ImportError:
        nifty_ls = None
        print("nifty-ls is not installed: its rows are skipped", file=sys.stderr)

    if not args.no_cargo:
        run_cargo(args.workspace)

    rows = []
    for name in ("small", "large"):
        t, y, dy = load(name)
        fmin, df, nf = grid(t)
        freq = fmin + df * np.arange(nf)
        ls = LombScargle(t, y, dy)
        exact = None
        if not (name == "large" and args.skip_exact_large):
            exact = ls.power(freq, method="cython")
            sec = median_time(lambda: ls.power(freq, method="cython"), args.exact_repeats)
            rows.append((name, len(t), nf, "astropy cython (exact)", sec, 0.0))

        def acc(p):
            if exact is None:
                return float("nan")
            return float(np.max(np.abs(p - exact)) / np.max(exact))

        p = ls.power(freq, method="fast")
        sec = median_time(lambda: ls.power(freq, method="fast"), args.repeats)
        rows.append((name, len(t), nf, "astropy fast", sec, acc(p)))
        if nifty_ls is not None:
            def nifty():
                return nifty_ls.lombscargle(t, y, dy, fmin=fmin, fmax=fmin + df * (nf - 1), Nf=nf,
                                            backend="finufft").power
            p = nifty()
            sec = median_time(nifty, args.repeats)
            rows.append((name, len(t), nf, "nifty-ls finufft (eps 1e-9)", sec, acc(p)))
        for bench, label in (("ls_direct", "tumble direct (exact)"), ("ls_fast_1e-6", "tumble fast rel_tol 1e-6")):
            sec = tumble_median(args.workspace, name, bench)
            if sec is not None:
                rows.append((name, len(t), nf, label + " [criterion]", sec, float("nan")))

    print(f"{'set':6} {'N':>6} {'Nf':>6}  {'method':40} {'median':>11}  {'max|dp|/max p':>14}")
    for name, n, nf, label, sec, err in rows:
        ms = sec * 1e3
        txt = f"{ms:9.3f} ms" if ms < 1e4 else f"{sec:9.2f} s "
        e = "" if err != err else f"{err:14.2e}"
        print(f"{name:6} {n:6d} {nf:6d}  {label:40} {txt}  {e}")
    print(f"(cpus: {os.cpu_count()}; load average at the end: {os.getloadavg()[0]:.2f}; tumble's "
          "accuracy is checked by its tests against its direct sums)")


if __name__ == "__main__":
    main()
