"""A finished run's files as data: the trace as a data frame, statistics per tick, and the
report as an object."""

import json
import os
from dataclasses import dataclass
from typing import Any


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
    mean_entropy."""
    report: Report


def read_run(run_dir: str) -> Run:
    """Reads `trace.csv` and `report.json` of `run_dir` into pandas data frames (pandas
    must be installed: `pip install pandas`)."""
    import pandas as pd  # optional: only this function needs it

    with open(os.path.join(run_dir, "report.json")) as f:
        report = Report(json.load(f))
    model = report.raw["model"]
    cells, ring = len(model["initial"]), bool(model["ring"])
    trace = pd.read_csv(
        os.path.join(run_dir, "trace.csv"),
        dtype={"tick": "int64", "robot": "int64", "true_cell": "int64", "estimate": "Int64", "collided": "int64", "entropy": "float64"},
    )
    trace["collided"] = trace["collided"].astype(bool)
    error = trace["estimate"] - trace["true_cell"]
    if ring:
        error = ((error + cells // 2) % cells) - cells // 2  # into (-M/2, M/2]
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
    return Run(trace=trace, per_tick=per_tick, report=report)
