"""A synthetic survey through Dask: make it, analyse every object, report the throughput and how
often the screen is right.

    python examples/survey_dask.py --objects 100000 --workers 2 --out survey/

``--preset quick`` (the default) is the survey's first stage (flags and periods, no readings);
``screen`` and ``full`` also read the flagged objects, some 40 and 150 times slower.

1. The survey: ``tumble.synthetic_survey`` (the injection-recovery harness's random tumblers and
   principal-axis controls, calibrated photometry, at most 300 points each), written as Parquet
   one row group at a time (memory does not grow with the survey).
2. The analysis: ``tumble.distributed.dask_analyze_parquet`` on a ``LocalCluster`` of worker
   processes, one thread each (the Rust analysis on one thread inside), one partition per row
   group, written to ``OUT/rows.parquet/``.
3. The report (``OUT/summary.json`` and stdout): objects per second, in all and per worker, and
   against the truth the fraction of tumblers flagged as tumbling and of controls flagged
   (false alarms), each with its 95% Wilson interval.

Needs tumble, pyarrow and dask[distributed].
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import pyarrow.parquet as pq

import tumble


def wilson(k: int, n: int, z: float = 1.96):
    """The 95% Wilson score interval of k successes in n."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (c - h, c + h)


def make_survey(path: Path, n: int, row_group: int, seed: int) -> float:
    """Write the survey; returns the seconds it took."""
    t0 = time.perf_counter()
    writer = None
    for first in range(0, n, row_group):
        part = tumble.synthetic_survey(min(row_group, n - first), first_case=first, seed=seed)
        if writer is None:
            writer = pq.ParquetWriter(path, part.schema)
        writer.write_table(part, row_group_size=row_group)
    writer.close()
    return time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--objects", type=int, default=2000)
    ap.add_argument("--row-group", type=int, default=500)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--preset", default="quick", choices=["quick", "screen", "full"])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", type=Path, default=Path("survey"))
    args = ap.parse_args(argv)

    import dask.dataframe as dd  # noqa: F401  (checked before the work)
    from dask.distributed import Client, LocalCluster

    import tumble.distributed as td

    args.out.mkdir(parents=True, exist_ok=True)
    survey = args.out / "survey.parquet"
    t_make = make_survey(survey, args.objects, args.row_group, args.seed)
    n = pq.ParquetFile(survey).metadata.num_rows

    with LocalCluster(
        n_workers=args.workers,
        threads_per_worker=1,
        processes=True,
        env={"RAYON_NUM_THREADS": "1"},
    ) as cluster, Client(cluster):
        t0 = time.perf_counter()
        rows = td.dask_analyze_parquet(survey, preset=args.preset, split_row_groups=True)
        rows.to_parquet(args.out / "rows.parquet", write_index=False)
        t_analyze = time.perf_counter() - t0

    res = pq.read_table(args.out / "rows.parquet").sort_by("id")
    truth = pq.read_table(survey, columns=["id", "true_mode"]).sort_by("id")
    assert res.column("id").equals(truth.column("id"))
    tumbler = [m is not None for m in truth.column("true_mode").to_pylist()]
    flagged = res.column("tumbling").to_pylist()
    failed = sum(e is not None for e in res.column("error").to_pylist())
    n_t = sum(tumbler)
    n_c = len(tumbler) - n_t
    k_t = sum(f for f, t in zip(flagged, tumbler) if t)
    k_c = sum(f for f, t in zip(flagged, tumbler) if not t)
    summary = {
        "objects": n,
        "preset": args.preset,
        "workers": args.workers,
        "survey_seconds": round(t_make, 3),
        "analysis_seconds": round(t_analyze, 3),
        "objects_per_second": round(n / t_analyze, 3),
        "objects_per_second_per_worker": round(n / t_analyze / args.workers, 3),
        "failed": failed,
        "tumblers": n_t,
        "tumblers_flagged": k_t,
        "tumblers_flagged_fraction": k_t / n_t if n_t else None,
        "tumblers_flagged_95": wilson(k_t, n_t),
        "controls": n_c,
        "controls_flagged": k_c,
        "controls_flagged_fraction": k_c / n_c if n_c else None,
        "controls_flagged_95": wilson(k_c, n_c),
    }
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))
    return summary


if __name__ == "__main__":
    main()
