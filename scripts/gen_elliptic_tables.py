#!/usr/bin/env python3
"""Generate the arbitrary-precision reference tables for tumble::elliptic.

Writes CSV files to crates/tumble/tests/data/elliptic/ (run from the repository root):
  jacobi.csv      sn, cn, dn, am, E(am u), Pi(n; am u) at (m or mc, u, n)
  complete.csv    K, E, Pi(n) at (m or mc, n)
  incomplete.csv  F, E, Pi(n) at (mc, phi, n), plus for the m -> 1 corner the values at the
                  rounded double m = fl(1 - mc), which is what an m-parameterised library receives.

Inputs are the exact doubles the Rust tests feed (written with repr(), which round-trips).
`kind` says which input is the parameter: "m" means Jacobi::new(m), "mc" means
Jacobi::from_mc(mc) with m = 1 - mc computed here in high precision from the double mc.
Every reference value x is written as two doubles, x_hi = fl(x) and x_lo = fl(x - x_hi), so that
the tests measure the error against the 40-digit value and not against its rounding.
Region labels: "uniform" (m uniform in [0, 1)), "near1" (mc = 10^U(-12, -1)), "zero" (m = 0),
"corner" (mc = 10^U(-14, -8), phi near pi/2).

Dependencies: mpmath (1.3). Fixed seed; rerunning reproduces the files byte for byte.
"""
import csv
import os
import random
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 50
SEED = 20261212
# TUMBLE_TABLE_OUT redirects the output (CI regenerates into a temporary folder and compares).
OUT = os.environ.get("TUMBLE_TABLE_OUT") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "crates", "tumble", "tests", "data", "elliptic")

N_JACOBI_UNIFORM = 700
N_JACOBI_NEAR1 = 700
N_JACOBI_ZERO = 60
N_COMPLETE_UNIFORM = 200
N_COMPLETE_NEAR1 = 200
N_INC_UNIFORM = 400
N_INC_NEAR1 = 400
N_INC_CORNER = 300


def split(x):
    """Return (hi, lo) doubles with hi + lo = x to ~1e-32 relative."""
    hi = float(x)
    lo = float(x - mpf(hi))
    return repr(hi), repr(lo)


def param(kind, p):
    """High-precision m from the exact double input."""
    return mpf(p) if kind == "m" else 1 - mpf(p)


def sample_u(rng, K):
    """u in [0, 8K]; one in four sits within 10^U(-15,-3) of a multiple of K (zeros of sn, cn)."""
    r = rng.random()
    if r < 0.25:
        j = rng.randint(1, 8)
        off = 10 ** rng.uniform(-15, -3) * rng.choice([-1.0, 1.0])
        u = float(j * K) + off * float(K)
        return max(u, 0.0)
    if r < 0.3:
        return -rng.uniform(0, 8 * float(K))
    return rng.uniform(0, 8 * float(K))


def jacobi_row(kind, p, u, region, n):
    m = param(kind, p)
    uu = mpf(u)
    sn = mpmath.ellipfun("sn", uu, m=m)
    cn = mpmath.ellipfun("cn", uu, m=m)
    dn = mpmath.ellipfun("dn", uu, m=m)
    K = mpmath.ellipk(m)
    # continuous amplitude: u = 2Kj + r, |r| <= K, am = j pi + atan2(sn r, cn r)
    j = mpmath.nint(uu / (2 * K))
    sign = -1 if int(j) % 2 else 1
    phi_r = mpmath.atan2(sign * sn, sign * cn)
    am = j * mp.pi + phi_r
    # E(am u) and Pi(n; am u) with continuous amplitude
    e_am = 2 * j * mpmath.ellipe(m) + mpmath.ellipe(phi_r, m)
    pi_am = mpmath.ellippi(mpf(n), phi_r, m)
    if j != 0:
        pi_am += 2 * j * mpmath.ellippi(mpf(n), m)
    return [region, kind, repr(p), repr(u), *split(sn), *split(cn), *split(dn), *split(am),
            repr(n), *split(e_am), *split(pi_am)]


def gen_jacobi(rng):
    rows = []
    for _ in range(N_JACOBI_UNIFORM):
        p = rng.random()
        K = mpmath.ellipk(param("m", p))
        rows.append(jacobi_row("m", p, sample_u(rng, K), "uniform", sample_n(rng)))
    for _ in range(N_JACOBI_NEAR1):
        p = 10 ** rng.uniform(-12, -1)
        K = mpmath.ellipk(param("mc", p))
        rows.append(jacobi_row("mc", p, sample_u(rng, K), "near1", sample_n(rng)))
    for _ in range(N_JACOBI_ZERO):
        rows.append(jacobi_row("m", 0.0, sample_u(rng, mp.pi / 2), "zero", sample_n(rng)))
    return ["region", "kind", "param", "u", "sn", "sn_lo", "cn", "cn_lo", "dn", "dn_lo", "am",
            "am_lo", "n", "e_am", "e_am_lo", "pi_am", "pi_am_lo"], rows


def sample_n(rng):
    r = rng.random()
    if r < 0.6:
        return -(10 ** rng.uniform(-3, 3))
    if r < 0.9:
        return rng.uniform(0, 0.99)
    return 1 - 10 ** rng.uniform(-6, -2)


def gen_complete(rng):
    rows = []
    for region, count in (("uniform", N_COMPLETE_UNIFORM), ("near1", N_COMPLETE_NEAR1)):
        for _ in range(count):
            if region == "uniform":
                kind, p = "m", rng.random()
            else:
                kind, p = "mc", 10 ** rng.uniform(-12, -1)
            m = param(kind, p)
            n = sample_n(rng)
            rows.append([region, kind, repr(p), repr(n), *split(mpmath.ellipk(m)),
                         *split(mpmath.ellipe(m)), *split(mpmath.ellippi(mpf(n), m))])
    return ["region", "kind", "param", "n", "k", "k_lo", "e", "e_lo", "pi", "pi_lo"], rows


def inc_values(n, phi, m):
    """F, E, Pi with the quasi-periodic extension: phi = j pi + r, |r| <= pi/2."""
    ph = mpf(phi)
    j = mpmath.nint(ph / mp.pi)
    r = ph - j * mp.pi
    f = mpmath.ellipf(r, m) + 2 * j * mpmath.ellipk(m)
    e = mpmath.ellipe(r, m) + 2 * j * mpmath.ellipe(m)
    p = mpmath.ellippi(mpf(n), r, m) + (2 * j * mpmath.ellippi(mpf(n), m) if j != 0 else 0)
    return f, e, p


def gen_incomplete(rng):
    rows = []
    for region, count in (("uniform", N_INC_UNIFORM), ("near1", N_INC_NEAR1),
                          ("corner", N_INC_CORNER)):
        for _ in range(count):
            if region == "uniform":
                mc = 1.0 - rng.random()  # exact double in (0, 1]
            elif region == "near1":
                mc = 10 ** rng.uniform(-12, -1)
            else:
                mc = 10 ** rng.uniform(-14, -8)
            r = rng.random()
            if region == "corner" or r < 0.2:
                phi = mpmath.pi / 2 - (10 ** rng.uniform(-10, -1)) * rng.choice([-1, 1])
                phi = float(phi)
            elif r < 0.4:
                phi = rng.uniform(-10, 10)
            else:
                phi = rng.uniform(0, float(mp.pi / 2))
            n = sample_n(rng)
            m = 1 - mpf(mc)
            f, e, p = inc_values(n, phi, m)
            row = [region, repr(mc), repr(phi), repr(n), *split(f), *split(e), *split(p)]
            # reference at the double m an m-parameterised library (ellip) actually receives
            md = 1.0 - mc
            if md < 1.0:
                f2, e2, p2 = inc_values(n, phi, mpf(md))
                row += [repr(md), *split(f2), *split(e2), *split(p2)]
            else:
                row += ["", "", "", "", "", "", ""]
            rows.append(row)
    return ["region", "mc", "phi", "n", "f", "f_lo", "e", "e_lo", "pi", "pi_lo", "m_double",
            "f_m", "f_m_lo", "e_m", "e_m_lo", "pi_m", "pi_m_lo"], rows


def write(name, header, rows):
    path = os.path.join(OUT, name)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    print(f"{path}: {len(rows)} rows", file=sys.stderr)


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(SEED)
    write("jacobi.csv", *gen_jacobi(rng))
    write("complete.csv", *gen_complete(rng))
    write("incomplete.csv", *gen_incomplete(rng))


if __name__ == "__main__":
    main()
