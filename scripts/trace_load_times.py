"""Times loading a run's trace as CSV and as Parquet with pandas, polars and DuckDB (each
the best of two reads): `python scripts/trace_load_times.py TRACE.csv TRACE.parquet`, in a
venv with pandas, pyarrow, polars and duckdb. The figures of
docs/bench/runs/2026-12-24-parquet-trace came from it."""
import sys, time
import pandas as pd, polars as pl, duckdb
csv, pq = sys.argv[1], sys.argv[2]
def t(label, f, reps=2):
    best = None
    for _ in range(reps):
        s = time.perf_counter(); n = f(); d = time.perf_counter() - s
        best = d if best is None or d < best else best
    print(f"{label}: {best:.2f} s ({n} rows)", flush=True)
t("pandas csv", lambda: len(pd.read_csv(csv)))
t("pandas parquet", lambda: len(pd.read_parquet(pq)))
t("polars csv", lambda: pl.read_csv(csv).height)
t("polars parquet", lambda: pl.read_parquet(pq).height)
t("duckdb csv", lambda: duckdb.sql(f"select * from read_csv('{csv}')").df().shape[0])
t("duckdb parquet", lambda: duckdb.sql(f"select * from read_parquet('{pq}')").df().shape[0])
