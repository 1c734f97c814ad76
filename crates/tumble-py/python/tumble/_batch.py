"""``analyze_many``: the blind analysis of many objects in one call, parallel in Rust.

The table holds one row per object with list columns ``t`` (days), ``mag`` and optional ``err``
(mag) and ``block`` (integer labels; each block gets its own fitted zero point). A pyarrow Table
or RecordBatch, a pandas DataFrame (object columns of arrays or ``pd.ArrowDtype`` lists) and a
Polars DataFrame are accepted; Arrow list columns are handed to Rust as their offsets and values
without a copy. The result is a pyarrow Table with one row per object in input order: the kept
columns (``id`` by default) and the result columns of ``tumble::batch`` (``verdict``,
``tumbling``, ``f1_cpd``, ``sigma_f1_cpd``, ``f2_cpd``, ``sigma_f2_cpd``, ``delta_bic``, the best
reading, ``error``...). An object that cannot be analysed gets a row whose ``error`` says why;
absent values are null.

pyarrow is needed for tables (``pip install pyarrow``); numpy is the package's only hard
dependency.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from tumble._tumble import _ROW_COLUMNS, TumbleError, _analyze_many_flat

#: The result columns, in order (the library's ``tumble::batch::ROW_COLUMNS``).
RESULT_COLUMNS = tuple(_ROW_COLUMNS)
# Their Arrow types: these are uint64 and bool, the strings string, the rest float64.
UINT_COLUMNS = ("n_points", "readings", "indistinguishable_readings")
BOOL_COLUMNS = ("tumbling", "cannot_answer")
STR_COLUMNS = ("verdict", "reading_mode", "reading_basis", "error")


def _pyarrow():
    try:
        import pyarrow as pa
    except ImportError as e:  # pragma: no cover - exercised only without pyarrow
        raise ImportError("tumble.analyze_many needs pyarrow: pip install pyarrow") from e
    return pa


def _to_arrow(table: Any):
    """Any accepted table as a pyarrow Table."""
    pa = _pyarrow()
    if isinstance(table, pa.Table):
        return table
    if isinstance(table, pa.RecordBatch):
        return pa.Table.from_batches([table])
    mod = type(table).__module__
    if mod.startswith("polars"):
        return table.to_arrow()
    if mod.startswith("pandas"):
        return pa.Table.from_pandas(table, preserve_index=False)
    if isinstance(table, dict):
        return pa.table(table)
    raise TumbleError(
        f"analyze_many takes a pyarrow Table or RecordBatch, a pandas or Polars DataFrame, or a "
        f"dict of columns; got {type(table).__name__}"
    )


def _list_column(pa, table, name: str, value_type):
    """The column as one (Large)ListArray of `value_type`, or None if absent."""
    if name not in table.column_names:
        return None
    col = table.column(name).combine_chunks()
    t = col.type
    if not (pa.types.is_list(t) or pa.types.is_large_list(t)):
        raise TumbleError(f"column {name} must be a list column (one list per object), found {t}")
    vt = t.value_type
    if vt != value_type:
        ok = pa.types.is_floating(vt) or pa.types.is_integer(vt)
        if not ok:
            raise TumbleError(f"column {name} must hold numbers, found list<{vt}>")
        # Integers to float (exact below 2^53) or float32 to float64; a lossy cast fails.
        col = col.cast(pa.large_list(value_type) if pa.types.is_large_list(t) else pa.list_(value_type))
    return col


def _offsets_and_values(col):
    """The offsets (from 0) and the values a list array covers, without a copy where possible."""
    offsets = col.offsets.to_numpy(zero_copy_only=False).astype(np.int64, copy=False)
    values = col.values
    start, stop = int(offsets[0]), int(offsets[-1])
    values = values.slice(start, stop - start)
    if values.null_count:
        arr = values.to_numpy(zero_copy_only=False)
    else:
        arr = values.to_numpy(zero_copy_only=values.type != _pyarrow().bool_())
    return offsets - start, np.ascontiguousarray(arr)


def analyze_many(
    table: Any,
    *,
    preset: str = "full",
    keep: Sequence[str] | None = None,
):
    """Analyse every object of ``table`` (module docs); returns a pyarrow Table.

    ``preset``: ``"full"`` (the analysis of ``tumble analyze``), ``"screen"`` (cheaper, for
    surveys) or ``"quick"`` (a survey's first stage: flags and periods, the reading columns
    null). ``keep``: input columns copied to the output before the results (default ``id``
    when present). The rows are bit-identical to ``tumble analyze-many`` on the same table.
    """
    pa = _pyarrow()
    tbl = _to_arrow(table)
    if keep is None:
        keep = ["id"] if "id" in tbl.column_names else []
    for k in keep:
        if k not in tbl.column_names:
            raise TumbleError(f"keep names column {k}, which the table lacks")
        if k in RESULT_COLUMNS:
            raise TumbleError(f"keep {k}: the output has a result column of that name")
    cols = {}
    for name, vt in (("t", pa.float64()), ("mag", pa.float64()), ("err", pa.float64()), ("block", pa.int64())):
        c = _list_column(pa, tbl, name, vt)
        if c is None and name in ("t", "mag"):
            raise TumbleError(f"no column {name} (list columns t, mag, optional err and block)")
        cols[name] = c
    n = tbl.num_rows
    # Objects whose lists are null or of different lengths get an error row; their points are
    # left out of the flat columns.
    lengths = {}
    for k, c in cols.items():
        if c is None:
            continue
        ln = c.value_lengths().fill_null(-1).to_numpy(zero_copy_only=False).astype(np.int64)
        # A list holding a null value counts as null (the CLI's rule).
        start = int(c.offsets[0].as_py())
        vals = c.values.slice(start, int(c.offsets[-1].as_py()) - start)
        if vals.null_count:
            where = np.flatnonzero(vals.is_null().to_numpy(zero_copy_only=False))
            rel = c.offsets.to_numpy(zero_copy_only=False).astype(np.int64) - start
            ln[np.searchsorted(rel, where, side="right") - 1] = -1
        lengths[k] = ln
    bad: dict[int, str] = {}
    nt = lengths["t"]
    for name in ("t", "mag", "err", "block"):
        if name not in lengths:
            continue
        ln = lengths[name]
        for k in np.flatnonzero(ln < 0):
            bad.setdefault(int(k), f"{name} is null or holds a null")
        if name != "t":
            for k in np.flatnonzero((ln != nt) & (ln >= 0) & (nt >= 0)):
                bad.setdefault(int(k), f"t has {nt[k]} points but {name} has {ln[k]}")
    flat = {}
    if not bad:
        offsets = None
        for name, c in cols.items():
            if c is None:
                flat[name] = None
                continue
            o, v = _offsets_and_values(c)
            offsets = o if offsets is None else offsets
            flat[name] = v
    else:
        good = np.ones(n, dtype=bool)
        good[list(bad)] = False
        keep_len = np.where(good, np.maximum(nt, 0), 0)
        offsets = np.concatenate([[0], np.cumsum(keep_len)]).astype(np.int64)
        for name, c in cols.items():
            if c is None:
                flat[name] = None
                continue
            parts = [c[k].values.to_numpy(zero_copy_only=False) for k in range(n) if good[k]]
            dtype = np.int64 if name == "block" else np.float64
            flat[name] = np.ascontiguousarray(np.concatenate(parts) if parts else np.empty(0), dtype=dtype)
    for name in ("t", "mag", "err"):
        if flat.get(name) is not None:
            flat[name] = np.ascontiguousarray(flat[name], dtype=np.float64)
    if flat.get("block") is not None:
        flat["block"] = np.ascontiguousarray(flat["block"], dtype=np.int64)
    out = _analyze_many_flat(
        np.ascontiguousarray(offsets, dtype=np.int64),
        flat["t"],
        flat["mag"],
        flat.get("err"),
        flat.get("block"),
        preset=preset,
    )
    for k, why in bad.items():
        _fail_row(out, k, why)
    arrays = [tbl.column(k) for k in keep]
    fields = [tbl.schema.field(k) for k in keep]
    for name in RESULT_COLUMNS:
        v = out[name]
        valid = out.get(f"{name}__valid")
        if valid is not None:
            arrays.append(pa.array(v, type=pa.float64(), mask=~valid))
        elif name in UINT_COLUMNS:
            arrays.append(pa.array(v, type=pa.uint64()))
        elif name in BOOL_COLUMNS:
            arrays.append(pa.array(v, type=pa.bool_()))
        else:
            arrays.append(pa.array(v, type=pa.string()))
        fields.append(pa.field(name, arrays[-1].type))
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields))


def _fail_row(out: dict, k: int, why: str) -> None:
    """Make row ``k`` the row of an object that could not be analysed (as the CLI does)."""
    for name in RESULT_COLUMNS:
        valid = out.get(f"{name}__valid")
        if valid is not None:
            out[name][k] = np.nan
            valid[k] = False
        elif name in UINT_COLUMNS:
            out[name][k] = 0
        elif name in BOOL_COLUMNS:
            out[name][k] = False
        else:
            out[name][k] = None
    out["error"][k] = why


def synthetic_survey(n_objects: int, *, first_case: int = 0, max_points: int = 300, seed: int = 1):
    """A synthetic survey as a pyarrow Table: the injection-recovery harness's random tumblers and
    principal-axis controls (seeded, calibrated photometry, at most ``max_points`` points each),
    the same objects as ``tumble survey``: columns ``id``, ``t``, ``mag``, ``err`` (lists) and the
    truth (``true_mode``, null for a control, ``true_p_phi_l_days``, ``true_p_psi_days``)."""
    pa = _pyarrow()
    from tumble._tumble import _synthetic_survey

    s = _synthetic_survey(n_objects, first_case=first_case, max_points=max_points, seed=seed)
    offsets = pa.array(s["offsets"].astype(np.int32))
    lists = {k: pa.ListArray.from_arrays(offsets, pa.array(s[k])) for k in ("t", "mag", "err")}
    return pa.table(
        {
            "id": pa.array(s["id"]),
            **lists,
            "true_mode": pa.array(s["true_mode"], pa.string()),
            "true_p_phi_l_days": pa.array(s["true_p_phi_l_days"]),
            "true_p_psi_days": pa.array(s["true_p_psi_days"]),
        }
    )
