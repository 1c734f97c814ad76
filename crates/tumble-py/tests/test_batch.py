"""analyze_many over Arrow, pandas and Polars, and tumble.distributed on Dask and Spark: every row
equals `tumble analyze-many` (Rust, streamed by row group) on the same Parquet file, value for
value; bad objects get the CLI's error rows; bad tables raise TumbleError. The engines (pyarrow,
pandas, Polars, Dask, pyspark) are imported, not skipped when missing: `.ci/run` installs them."""

import os
import sys

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

import tumble

# Objects of the engine comparison (TUMBLE_BATCH_OBJECTS overrides: the 10,000-object run of the
# project's notes uses the same test).
N_OBJECTS = int(os.environ.get("TUMBLE_BATCH_OBJECTS", "24"))
# The preset of the engine comparison (TUMBLE_BATCH_PRESET overrides).
PRESET = os.environ.get("TUMBLE_BATCH_PRESET", "screen")
ROW_GROUP = max(1, N_OBJECTS // 3)


def values(table):
    """Column name -> list of values (nulls as None, NaN as "NaN" so that NaN equals NaN): the
    comparison that ignores only the nullability flags a pandas or Spark round trip changes."""
    def same_nan(v):
        return "NaN" if isinstance(v, float) and v != v else v

    return {
        name: [same_nan(v) for v in table.column(name).to_pylist()] for name in table.column_names
    }


@pytest.fixture(scope="module")
def survey(cli, tmp_path_factory):
    """A synthetic survey (`tumble survey`) and its rows from `tumble analyze-many`."""
    d = tmp_path_factory.mktemp("batch")
    path = d / "survey.parquet"
    cli("survey", "--objects", N_OBJECTS, "--points", 300, "--row-group", ROW_GROUP, "--out", path)
    rows = d / "rows.parquet"
    cli("analyze-many", path, "--preset", PRESET, "--out", rows)
    return path, pq.read_table(rows)


def test_arrow_pandas_and_polars_give_the_cli_rows(survey):
    path, cli_rows = survey
    table = pq.read_table(path)
    out = tumble.analyze_many(table, preset=PRESET)
    # Arrow in: the same schema (the kept id keeps its field) and the same values.
    assert out.schema == cli_rows.schema
    assert out.equals(cli_rows)
    want = values(cli_rows)
    assert values(tumble.analyze_many(table.to_pandas(), preset=PRESET)) == want
    assert values(tumble.analyze_many(table.to_batches()[0], preset=PRESET)) == values(
        cli_rows.slice(0, table.to_batches()[0].num_rows)
    )
    import polars as pl

    assert values(tumble.analyze_many(pl.from_arrow(table), preset=PRESET)) == want
    assert list(out.column_names) == ["id", *tumble.RESULT_COLUMNS]


def test_the_quick_preset_gives_the_cli_rows_and_reads_nothing(survey, cli, tmp_path):
    path, _ = survey
    rows = tmp_path / "quick.parquet"
    cli("analyze-many", path, "--preset", "quick", "--out", rows)
    want = pq.read_table(rows)
    got = tumble.analyze_many(pq.read_table(path), preset="quick")
    assert got.equals(want)
    assert got.column("reading_mode").null_count == got.num_rows
    assert sum(got.column("tumbling").to_pylist()) > 0


def test_synthetic_survey_is_the_cli_survey(survey):
    path, _ = survey
    want = pq.read_table(path)
    got = tumble.synthetic_survey(N_OBJECTS, max_points=300, seed=1)
    assert values(got) == values(want)
    with pytest.raises(tumble.TumbleError, match="max_points at least 20"):
        tumble.synthetic_survey(3, max_points=5)


def bad_table():
    """A good object, lists of different lengths, a NaN, a null list and a list holding a null."""
    t = np.arange(120) * 0.01
    m = 0.3 * np.sin(2 * np.pi * 5.0 * t) + 0.01 * np.sin(37.3 * np.arange(120.0) ** 2)
    nan = m.copy()
    nan[7] = np.nan
    with_null = list(m)
    with_null[3] = None
    return pa.table(
        {
            "id": pa.array([10, 11, 12, 13, 14], pa.int64()),
            "t": pa.array([list(t), list(t[:100]), list(t), None, list(t)], pa.list_(pa.float64())),
            "mag": pa.array([list(m), list(m), list(nan), list(m), with_null], pa.list_(pa.float64())),
        }
    )


def test_bad_objects_get_the_cli_error_rows(cli, tmp_path):
    table = bad_table()
    path = tmp_path / "bad.parquet"
    pq.write_table(table, path)
    cli("analyze-many", path, "--preset", PRESET, "--out", tmp_path / "rows.parquet")
    want = pq.read_table(tmp_path / "rows.parquet")
    out = tumble.analyze_many(table, preset=PRESET)
    assert values(out) == values(want)
    errors = out.column("error").to_pylist()
    assert errors[0] is None
    assert errors[1] == "t has 100 points but mag has 120"
    assert "mag" in errors[2]
    assert errors[3] == "t is null or holds a null"
    assert errors[4] == "mag is null or holds a null"


@pytest.mark.parametrize(
    "table, message",
    [
        ([1, 2, 3], "analyze_many takes a pyarrow Table"),
        (pa.table({"t": [[0.0, 1.0]]}), "no column mag"),
        (pa.table({"t": [0.0, 1.0], "mag": [1.0, 2.0]}), "column t must be a list column"),
        (pa.table({"t": [["a"]], "mag": [[1.0]]}), "column t must hold numbers"),
    ],
)
def test_bad_tables_raise(table, message):
    with pytest.raises(tumble.TumbleError, match=message):
        tumble.analyze_many(table)


def test_bad_options_raise():
    table = bad_table()
    with pytest.raises(tumble.TumbleError, match='unknown preset "fast"'):
        tumble.analyze_many(table, preset="fast")
    with pytest.raises(tumble.TumbleError, match="keep names column name"):
        tumble.analyze_many(table, keep=["name"])
    with pytest.raises(tumble.TumbleError, match="offsets"):
        tumble._tumble._analyze_many_flat(
            np.array([0, 5]), np.arange(3.0), np.arange(3.0), preset=PRESET
        )


def test_dask_gives_the_cli_rows(survey):
    import dask.dataframe as dd
    from dask.distributed import Client, LocalCluster

    import tumble.distributed as td

    path, cli_rows = survey
    # Worker processes, one thread each, with the Rust analysis on one thread inside.
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, env={"RAYON_NUM_THREADS": "1"}
    ) as cluster, Client(cluster):
        ddf = dd.read_parquet(path, dtype_backend="pyarrow", split_row_groups=True)
        assert ddf.npartitions == pq.ParquetFile(path).num_row_groups
        got = td.dask_analyze(ddf, preset=PRESET).compute()
    table = pa.Table.from_pandas(got, preserve_index=False)
    assert values(table) == values(cli_rows)


def test_spark_gives_the_cli_rows(survey, tmp_path):
    from pyspark.sql import SparkSession

    import tumble.distributed as td

    path, cli_rows = survey
    # The workers run this interpreter (the one with tumble and pyarrow installed).
    os.environ["PYSPARK_PYTHON"] = sys.executable
    spark = (
        SparkSession.builder.master("local[2]")
        .appName("tumble-test")
        .config("spark.ui.enabled", "false")
        .config("spark.sql.shuffle.partitions", "2")
        .config("spark.pyspark.python", sys.executable)
        .config("spark.executorEnv.RAYON_NUM_THREADS", "1")
        .getOrCreate()
    )
    try:
        df = spark.read.parquet(str(path))
        rows = td.spark_analyze(df, preset=PRESET)
        got = rows.toArrow().sort_by("id")
    finally:
        spark.stop()
    want = cli_rows.sort_by("id")
    # Spark has no unsigned integers: the counts come back as int64, with the same values.
    assert values(got) == values(want)
    assert got.schema.field("n_points").type == pa.int64()


def test_survey_example_reports_throughput_and_recovery(tmp_path):
    """examples/survey_dask.py on a small survey: every object analysed, the counts add up."""
    import importlib.util

    from conftest import REPO

    spec = importlib.util.spec_from_file_location("survey_dask", REPO / "examples" / "survey_dask.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    s = mod.main(["--objects", "12", "--row-group", "6", "--workers", "2", "--out", str(tmp_path)])
    assert s["objects"] == 12
    assert s["tumblers"] + s["controls"] == 12
    assert s["failed"] == 0
    assert s["objects_per_second"] > 0
    lo, hi = mod.wilson(3, 10)
    # The Wilson interval of 3 in 10 (a textbook value: 0.108 to 0.603).
    assert abs(lo - 0.1078) < 1e-3 and abs(hi - 0.6032) < 1e-3
    assert (tmp_path / "summary.json").is_file()
