"""Many objects beyond one machine, on existing engines: Dask and Spark.

Both run :func:`tumble.analyze_many` on pieces of a table, and nothing else: each row depends on
its object's points and the preset alone, so the rows are bit-identical to ``tumble analyze-many``
(Rust, streamed by row group) on the same objects, whatever the partitioning. There is no
scheduler here; the engine places the work.

Dask::

    from dask.distributed import Client, LocalCluster
    import tumble.distributed as td
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    rows = td.dask_analyze_parquet("survey.parquet", preset="screen")   # a dask DataFrame
    rows.to_parquet("rows/")                                             # or .compute()

Spark (``mapInArrow``)::

    from pyspark.sql import SparkSession
    spark = SparkSession.builder.master("local[2]").getOrCreate()
    df = spark.read.parquet("survey.parquet")
    rows = td.spark_analyze(df, preset="screen")                          # a Spark DataFrame

Each worker needs ``tumble`` (and pyarrow) installed. Inside a worker the Rust analysis is
parallel over the cores it may use (``RAYON_NUM_THREADS``); give Dask one thread per worker
process and Spark one task slot per core, or set ``RAYON_NUM_THREADS=1`` in the workers, so that
the two levels do not oversubscribe the cores.
"""

from __future__ import annotations

from typing import Iterable, Iterator, Sequence

from tumble._batch import BOOL_COLUMNS as _BOOL_COLUMNS
from tumble._batch import RESULT_COLUMNS, analyze_many
from tumble._batch import STR_COLUMNS as _STR_COLUMNS
from tumble._batch import UINT_COLUMNS as _UINT_COLUMNS


def result_schema(keep_fields: Sequence = ()):
    """The pyarrow schema of :func:`tumble.analyze_many`'s output, after the kept fields."""
    import pyarrow as pa

    fields = list(keep_fields)
    for name in RESULT_COLUMNS:
        if name in _UINT_COLUMNS:
            t = pa.uint64()
        elif name in _BOOL_COLUMNS:
            t = pa.bool_()
        elif name in _STR_COLUMNS:
            t = pa.string()
        else:
            t = pa.float64()
        fields.append(pa.field(name, t))
    return pa.schema(fields)


def _pandas_meta(keep_fields: Sequence):
    import pandas as pd

    schema = result_schema(keep_fields)
    return schema.empty_table().to_pandas(types_mapper=pd.ArrowDtype)


def dask_analyze(ddf, *, preset: str = "full", keep: Sequence[str] | None = None):
    """``analyze_many`` over every partition of a Dask DataFrame (``map_partitions``).

    Read the Parquet file with ``dtype_backend="pyarrow"`` (as :func:`dask_analyze_parquet`
    does), so that the list columns stay Arrow lists. Returns a Dask DataFrame with one row per
    object, in partition order, with ``pd.ArrowDtype`` columns (nulls kept).
    """
    import pandas as pd
    import pyarrow as pa

    if keep is None:
        keep = ["id"] if "id" in ddf.columns else []
    sample = pa.Schema.from_pandas(ddf._meta, preserve_index=False)
    keep_fields = [sample.field(k) for k in keep]

    def one(part: pd.DataFrame) -> pd.DataFrame:
        table = pa.Table.from_pandas(part, preserve_index=False)
        out = analyze_many(table, preset=preset, keep=keep)
        return out.to_pandas(types_mapper=pd.ArrowDtype)

    return ddf.map_partitions(one, meta=_pandas_meta(keep_fields))


def dask_analyze_parquet(path, *, preset: str = "full", keep: Sequence[str] | None = None, **read_kwargs):
    """:func:`dask_analyze` over ``dask.dataframe.read_parquet(path)`` (one partition per row
    group or file, as Dask chooses)."""
    import dask.dataframe as dd

    read_kwargs.setdefault("dtype_backend", "pyarrow")
    return dask_analyze(dd.read_parquet(path, **read_kwargs), preset=preset, keep=keep)


def spark_schema(keep_fields: Sequence = ()) -> str:
    """The Spark DDL of the output: unsigned counts become ``long`` (Spark has no unsigned)."""
    parts = [f"`{f.name}` {_spark_type(f.type)}" for f in keep_fields]
    for name in RESULT_COLUMNS:
        if name in _UINT_COLUMNS:
            t = "long"
        elif name in _BOOL_COLUMNS:
            t = "boolean"
        elif name in _STR_COLUMNS:
            t = "string"
        else:
            t = "double"
        parts.append(f"`{name}` {t}")
    return ", ".join(parts)


def _spark_type(t) -> str:
    import pyarrow as pa

    if pa.types.is_integer(t):
        return "long"
    if pa.types.is_floating(t):
        return "double"
    if pa.types.is_string(t) or pa.types.is_large_string(t):
        return "string"
    if pa.types.is_boolean(t):
        return "boolean"
    raise TypeError(f"a kept column of Arrow type {t} has no Spark type here")


def spark_analyze(df, *, preset: str = "full", keep: Sequence[str] | None = None):
    """``analyze_many`` over a Spark DataFrame with ``mapInArrow``: each Arrow batch a task
    receives is analysed as one table. Returns a Spark DataFrame (counts as ``long``)."""
    import pyarrow as pa

    if keep is None:
        keep = ["id"] if "id" in df.columns else []
    from pyspark.sql.pandas.types import to_arrow_schema

    arrow_in = to_arrow_schema(df.schema)
    keep_fields = [arrow_in.field(k) for k in keep]
    ddl = spark_schema(keep_fields)
    out_schema = pa.schema(
        [pa.field(f.name, pa.int64() if f.name in _UINT_COLUMNS else f.type) for f in result_schema(keep_fields)]
    )

    def run(batches: Iterable[pa.RecordBatch]) -> Iterator[pa.RecordBatch]:
        for b in batches:
            if b.num_rows == 0:
                continue
            out = analyze_many(b, preset=preset, keep=keep).cast(out_schema)
            yield from out.to_batches()

    return df.mapInArrow(run, ddl)
