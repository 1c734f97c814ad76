#!/usr/bin/env python3
"""Vectorised numpy reference of the Lambert lightcurve sum, for the side-by-side benchmark with
`cargo bench -p tumble --bench rendering`.

For each of T attitudes the body-frame Sun and observer directions s_t, o_t, and for each of F
facets the unit normal n_f and area A_f:  F_t = sum_f A_f max(0, n_f.s_t) max(0, n_f.o_t).
Written the way a numpy user would (one matrix product per direction, chunked over time to bound
memory). Prints the median wall time over repeats and facet-evaluations per second, float64 and
float32. Usage: python3 lambert_numpy.py [facets] [times] [repeats]
"""
import sys
import time

import numpy as np


def lambert_sum(normals, areas, s, o, chunk=256):
    out = np.empty(len(s), dtype=normals.dtype)
    for a in range(0, len(s), chunk):
        mu0 = np.maximum(s[a:a + chunk] @ normals.T, 0)   # (chunk, F)
        mu = np.maximum(o[a:a + chunk] @ normals.T, 0)
        out[a:a + chunk] = (mu0 * mu) @ areas
    return out


def main():
    facets = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    times = int(sys.argv[2]) if len(sys.argv) > 2 else 8640
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    rng = np.random.default_rng(1)
    n = rng.normal(size=(facets, 3))
    n /= np.linalg.norm(n, axis=1)[:, None]
    areas = rng.uniform(0.5, 1.5, size=facets)
    s = rng.normal(size=(times, 3))
    s /= np.linalg.norm(s, axis=1)[:, None]
    o = rng.normal(size=(times, 3))
    o /= np.linalg.norm(o, axis=1)[:, None]
    for dtype in (np.float64, np.float32):
        args = [x.astype(dtype) for x in (n, areas, s, o)]
        lambert_sum(*args)  # warm up
        walls = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            lambert_sum(*args)
            walls.append(time.perf_counter() - t0)
        med = float(np.median(walls))
        print(f"numpy {np.dtype(dtype).name}: {facets} facets x {times} times: median {med:.3f} s, "
              f"{facets * times / med:.3e} facet-evaluations/s")


if __name__ == "__main__":
    main()
