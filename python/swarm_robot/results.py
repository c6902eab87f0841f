"""A finished run's files as data: the trace as a data frame, statistics per tick, and the
report as an object."""

import json
import os
from dataclasses import dataclass
from typing import Any, Optional


@dataclass
class Report:
    """`report.json`, with its common fields named; `raw` holds all of it."""

    raw: dict

    @property
    def complete(self) -> bool:
        return bool(self.raw["complete"])

    @property
    def robots(self) -> int:
        return int(self.raw["robots"])

    @property
    def ticks(self) -> int:
        return int(self.raw["ticks"])

    @property
    def exact(self) -> float:
        """Share of scored estimates equal to the true cell."""
        return float(self.raw["accuracy"]["exact"])

    @property
    def within_one(self) -> float:
        return float(self.raw["accuracy"]["within_one"])

    @property
    def lost(self) -> int:
        return int(self.raw["lost"])

    @property
    def late(self) -> int:
        return int(self.raw["late"])

    @property
    def programs(self) -> list:
        return list(self.raw.get("programs", []))

    def __getitem__(self, key: str) -> Any:
        return self.raw[key]


@dataclass
class Run:
    """A run directory read back."""

    trace: Any
    """One row per tick and robot: tick, robot, true_cell, estimate (missing where no
    estimate arrived: lost, late or rejected), collided (bool), entropy, and `error` (the
    estimate minus the true cell, wrapped on a ring)."""
    per_tick: Any
    """Per tick: scored, exact, within_one (shares of the scored estimates), missing,
    mean_entropy (pandas: indexed by tick; polars: a `tick` column)."""
    report: Report


_TRACE_FILES = ("trace.parquet", "trace.csv")


def _trace_path(run_dir: str) -> str:
    for name in _TRACE_FILES:
        path = os.path.join(run_dir, name)
        if os.path.exists(path):
            return path
    raise FileNotFoundError(f"{run_dir}: no trace.csv or trace.parquet (a run with --no-trace?)")


def read_run(run_dir: str, backend: Optional[str] = None) -> Run:
    """Reads the trace (`trace.csv` or `trace.parquet`) and `report.json` of `run_dir`
    into data frames of `backend`: "pandas" or "polars"; by default pandas if it is
    installed, else polars (neither is a dependency of the package: `pip install pandas`,
    and pyarrow for a Parquet trace, or `pip install polars`)."""
    with open(os.path.join(run_dir, "report.json")) as f:
        report = Report(json.load(f))
    model = report.raw["model"]
    cells, ring = len(model["initial"]), bool(model["ring"])
    path = _trace_path(run_dir)
    if backend is None:
        try:
            import pandas  # noqa: F401

            backend = "pandas"
        except ImportError:
            backend = "polars"
    if backend == "pandas":
        trace, per_tick = _pandas_frames(path, cells, ring)
    elif backend == "polars":
        trace, per_tick = _polars_frames(path, cells, ring)
    else:
        raise ValueError(f"backend: {backend!r} is neither 'pandas' nor 'polars'")
    return Run(trace=trace, per_tick=per_tick, report=report)


def _wrap(error, cells: int):
    """An error `estimate - true_cell` wrapped into (-M/2, M/2] on a ring of M cells."""
    half = cells // 2
    return ((error + half) % cells) - half


def _pandas_frames(path: str, cells: int, ring: bool):
    import pandas as pd  # optional: only this backend needs it

    types = {"tick": "int64", "robot": "int64", "true_cell": "int64", "estimate": "Int64", "collided": "int64", "entropy": "float64"}
    if path.endswith(".parquet"):
        trace = pd.read_parquet(path, dtype_backend="numpy_nullable").astype(types)
    else:
        # round_trip: pandas' default float parser can be an ulp off the written value.
        trace = pd.read_csv(path, dtype=types, float_precision="round_trip")
    trace["collided"] = trace["collided"].astype(bool)
    error = trace["estimate"] - trace["true_cell"]
    if ring:
        error = _wrap(error, cells)
        error = error.where(error != -(cells // 2), cells // 2) if cells % 2 == 0 else error
    trace["error"] = error
    scored = trace["estimate"].notna()
    grouped = trace.assign(
        scored=scored,
        exact=scored & (trace["error"] == 0).fillna(False),
        within=scored & (trace["error"].abs() <= 1).fillna(False),
        missing=~scored,
    ).groupby("tick")
    counts = grouped[["scored", "exact", "within", "missing"]].sum()
    per_tick = pd.DataFrame(
        {
            "scored": counts["scored"],
            "exact": counts["exact"] / counts["scored"].where(counts["scored"] > 0),
            "within_one": counts["within"] / counts["scored"].where(counts["scored"] > 0),
            "missing": counts["missing"],
            "mean_entropy": grouped["entropy"].mean(),
        }
    )
    return trace, per_tick


def _polars_frames(path: str, cells: int, ring: bool):
    import polars as pl  # optional: only this backend needs it

    schema = {"tick": pl.Int64, "robot": pl.Int64, "true_cell": pl.Int64, "estimate": pl.Int64, "collided": pl.Int64, "entropy": pl.Float64}
    if path.endswith(".parquet"):
        trace = pl.read_parquet(path).with_columns([pl.col(k).cast(v) for k, v in schema.items()])
    else:
        trace = pl.read_csv(path, schema=schema)
    error = pl.col("estimate") - pl.col("true_cell")
    if ring:
        error = _wrap(error, cells)
        if cells % 2 == 0:
            error = pl.when(error == -(cells // 2)).then(cells // 2).otherwise(error)
    trace = trace.with_columns(pl.col("collided").cast(pl.Boolean), error.alias("error"))
    scored = pl.col("estimate").is_not_null()
    per_tick = (
        trace.group_by("tick", maintain_order=True)
        .agg(
            scored.sum().alias("scored"),
            (scored & (pl.col("error") == 0)).sum().alias("exact"),
            (scored & (pl.col("error").abs() <= 1)).sum().alias("within"),
            (~scored).sum().alias("missing"),
            pl.col("entropy").mean().alias("mean_entropy"),
        )
        .with_columns(
            (pl.col("exact") / pl.when(pl.col("scored") > 0).then(pl.col("scored"))).alias("exact"),
            (pl.col("within") / pl.when(pl.col("scored") > 0).then(pl.col("scored"))).alias("within_one"),
        )
        .select("tick", "scored", "exact", "within_one", "missing", "mean_entropy")
        .sort("tick")
    )
    return trace, per_tick
