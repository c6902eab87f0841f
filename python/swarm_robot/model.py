"""What a robot may know: the run's `model.json` (docs/robot-protocol.md), typed."""

import json
import math
from dataclasses import dataclass
from typing import Optional

import numpy as np


@dataclass(frozen=True)
class Model:
    """The model file of a run: the swarm's layout and motion, and the run's settings."""

    run: str
    robots: int
    """N, robots of the swarm."""
    ticks: int
    """The last tick."""
    window: int
    """The most ticks one wake-up brings."""
    shard_size: int
    """S: robot i belongs to shard i // S."""
    deadline_s: float
    connect_timeout_s: float
    transition: np.ndarray
    """P, M x M, column-stochastic: P[i, j] = Prob(next cell i | cell j)."""
    initial: np.ndarray
    """mu_bar, the distribution of a robot's cell at tick 1."""
    areas: np.ndarray
    """Each cell's area, m^2."""
    radius: float
    ring: bool
    emission: object
    """"mean-field", {"mean-field-corrected": ...} or {"calibrated": ...}."""
    miss: float
    false_alarm: float
    cell_sizes: Optional[list]
    control: Optional[dict]
    """None in an open-loop run; otherwise targets, stay rule, delay, occupancy, and for the
    spread task `spread` (target, move_probability, belief)."""
    raw: dict
    """The file as read, for fields this class does not name."""

    @property
    def cells(self) -> int:
        """M, the number of cells."""
        return len(self.initial)

    @property
    def robots_act(self) -> bool:
        """Whether the world moves this run's robots by the actions they send."""
        return bool(self.control) and self.control.get("controller") in ("home", "spread")

    @staticmethod
    def read(path: str) -> "Model":
        """Reads the model file at `path` (the launcher's `SWARM_MODEL`)."""
        with open(path) as f:
            known = json.load(f)
        m = known["model"]
        return Model(
            run=known["run"],
            robots=known["robots"],
            ticks=known["ticks"],
            window=known["window"],
            shard_size=known["shard_size"],
            deadline_s=known["deadline_s"],
            connect_timeout_s=known.get("connect_timeout_s", 60.0),
            transition=np.array(m["transition"], dtype=np.float64),
            initial=np.array(m["initial"], dtype=np.float64),
            areas=np.array(m["areas"], dtype=np.float64),
            radius=m["radius"],
            ring=m["ring"],
            emission=m["emission"],
            miss=m["sensor"]["miss"],
            false_alarm=m["sensor"]["false_alarm"],
            cell_sizes=m.get("cell_sizes"),
            control=m.get("control"),
            raw=known,
        )

    def collision_probability(self, occupancy: np.ndarray) -> list:
        """Prob(bit = 1 | cell) per cell for the swarm's expected `occupancy` mu(k), through
        the sensor the robots assume (the protocol's formulas)."""
        n, emission = float(self.robots), self.emission
        if emission == "mean-field":
            contact = math.pi * (2.0 * self.radius) ** 2
            phi = 1.0 - np.exp(-(occupancy * n / self.areas) * contact)
        elif "mean-field-corrected" in emission:
            a = np.array(emission["mean-field-corrected"]["contact_area"])
            phi = 1.0 - np.exp(-(occupancy * (n - 1.0) / self.areas) * a)
        else:
            phi = np.array(emission["calibrated"]["collision_rate"], dtype=np.float64)
        if self.miss != 0.0 or self.false_alarm != 0.0:
            phi = (1.0 - self.miss) * phi + self.false_alarm * (1.0 - phi)
        return [float(x) for x in phi]


class Emission:
    """Prob(bit = 1 | cell) at tick k, from mu(k) = P^(k-1) mu_bar; for robots that act on
    a controlled occupancy, read from the model file instead."""

    def __init__(self, model: Model):
        self.model = model
        self.mu = model.initial.copy()
        control = model.control or {}
        acting = model.robots_act and control.get("occupancy") == "controlled"
        self.controlled = control.get("controlled") if acting else None
        self.tick = 1
        self.fixed = False
        self.phi = self._phi()

    def _phi(self) -> list:
        if self.controlled is not None:
            table = self.controlled["collision"]
            k = self.tick - 1
            return list(table[k] if k < len(table) else self.controlled["tail_collision"])
        return self.model.collision_probability(self.mu)

    def advance_to(self, tick: int) -> None:
        """Moves mu and phi on to `tick` (never back)."""
        if self.controlled is not None:
            if tick > self.tick:
                self.tick = tick
                self.phi = self._phi()
            return
        p = self.model.transition
        while self.tick < tick and not self.fixed:
            nxt = p @ self.mu
            self.fixed = bool(np.array_equal(nxt, self.mu))
            self.mu = nxt
            self.tick += 1
            if not self.fixed:
                self.phi = self._phi()
        self.tick = max(self.tick, tick)
