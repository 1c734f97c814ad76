#!/usr/bin/env python3
"""Reference values of the Lomb-Scargle periodogram from astropy, for tumble's tests.

Writes to crates/tumble/tests/data/lomb_scargle/ (run from anywhere):
  series.csv  t_days,mag,mag_err: 160 points on 12 "nights" (6 h each) with random drops, a sine
              plus a harmonic plus Gaussian noise, heteroscedastic errors. Fixed seed.
  power.csv   freq_cpd and one column per case "<normalization>_<fm>_<cd>_<dy>", fm = fit_mean,
              cd = center_data (1/0), dy = "err" (weights 1/mag_err^2) or "noerr".
              Grid: f = 0.05 + k * 0.04 c/d, k = 0..249 (to 10.01 c/d).
  fap.csv     power,fap_err,fap_noerr: astropy's Baluev false-alarm probability (standard
              normalisation, fit_mean, center_data, maximum frequency = the grid's last frequency).

Powers are astropy's exact "cython" method; the script checks that "slow" agrees to 1e-12
(relative to the largest power).
Numbers are written with repr() (round-trip exact).

Environment used: python 3.11, numpy 2.4.6, astropy 8.0.3, scipy (for astropy's Baluev FAP):
  python3 -m venv /tmp/lsvenv && /tmp/lsvenv/bin/pip install numpy astropy scipy
  /tmp/lsvenv/bin/python scripts/lomb_scargle_reference.py
"""
import os

import numpy as np
from astropy.timeseries import LombScargle

SEED = 20261212
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "crates", "tumble", "tests",
                   "data", "lomb_scargle")

rng = np.random.default_rng(SEED)
# 12 nights of 6 h, 10-min cadence, keep ~45 % of the slots at random -> about 160 points.
slots = np.concatenate([k + np.arange(36) * (10 / 1440) for k in range(12)])
keep = rng.random(slots.size) < 0.37
# Days since the start: with a JD origin (2.46e6 d) astropy's phases 2 pi f t lose ~3e-8 rad to
# rounding and its methods disagree at 1e-9; tumble centres the times (tested separately).
t = slots[keep][:160]
n = t.size
dy = rng.uniform(0.02, 0.08, n)
f_true = 3.217
y = (14.0 + 0.15 * np.cos(2 * np.pi * f_true * t + 0.4) + 0.05 * np.cos(4 * np.pi * f_true * t + 1.1)
     + dy * rng.standard_normal(n))
freq = 0.05 + np.arange(250) * 0.04

cases = []
for dyname, dyv in (("err", dy), ("noerr", None)):
    for fm, cd in ((1, 1), (0, 1), (0, 0)):
        cases.append(("standard", fm, cd, dyname, dyv))
    for norm in ("model", "log", "psd"):
        cases.append((norm, 1, 1, dyname, dyv))

columns = {}
for norm, fm, cd, dyname, dyv in cases:
    ls = LombScargle(t, y, dyv, fit_mean=bool(fm), center_data=bool(cd), normalization=norm)
    p = ls.power(freq, method="cython")
    slow = ls.power(freq, method="slow")
    assert np.max(np.abs(p - slow)) <= 1e-12 * np.max(np.abs(p)), (norm, fm, cd, dyname)
    columns[f"{norm}_{fm}_{cd}_{dyname}"] = p

os.makedirs(OUT, exist_ok=True)
with open(os.path.join(OUT, "series.csv"), "w") as fh:
    fh.write("t_days,mag,mag_err\n")
    for row in zip(t, y, dy):
        fh.write(",".join(repr(float(v)) for v in row) + "\n")
with open(os.path.join(OUT, "power.csv"), "w") as fh:
    names = list(columns)
    fh.write("freq_cpd," + ",".join(names) + "\n")
    for k, f in enumerate(freq):
        fh.write(repr(float(f)) + "," + ",".join(repr(float(columns[c][k])) for c in names) + "\n")

powers = np.array([0.12, 0.16, 0.2, 0.25, 0.3, 0.4])
with open(os.path.join(OUT, "fap.csv"), "w") as fh:
    fh.write("power,fap_err,fap_noerr\n")
    faps = []
    for dyv in (dy, None):
        ls = LombScargle(t, y, dyv)
        # astropy snaps fmax to its own autofrequency grid of step 1/(T samples_per_peak): choose
        # samples_per_peak so that this grid is ours and fmax is exactly freq[-1].
        spp = 1.0 / (0.04 * (t.max() - t.min()))
        faps.append(ls.false_alarm_probability(powers, method="baluev", samples_per_peak=spp,
                                               minimum_frequency=freq[0], maximum_frequency=freq[-1]))
    for k, z in enumerate(powers):
        fh.write(f"{float(z)!r},{float(faps[0][k])!r},{float(faps[1][k])!r}\n")
print(f"n = {n}, {len(columns)} cases x {freq.size} frequencies written to {os.path.normpath(OUT)}")
