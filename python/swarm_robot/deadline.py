"""A robot's silence deadline as the Rust robots keep it (`swarm_wire::deadline`).

The shard tells a quiet robot it is still here once per robot deadline `D` stretched by
the machine's load factor `max(1, load1 / cores)`; a robot gives its shard up after
`10 D`, stretched by the same factor, of active time without a word. Counting wall-clock
time against an unstretched `10 D` gave up a live shard on a loaded machine.
"""

import os
import time

# Longest step the active clock counts between two looks (`swarm_wire::deadline::MAX_STEP`).
MAX_STEP_S = 0.1


def load_factor(loadavg: str, cores: int) -> float:
    """`max(1, load1 / cores)` from `/proc/loadavg`'s text; 1 if it cannot be read
    (`swarm_wire::deadline::load_factor`)."""
    try:
        load1 = float(loadavg.split()[0])
    except (IndexError, ValueError):
        load1 = 0.0
    if load1 != load1:  # NaN
        load1 = 0.0
    return max(1.0, load1 / max(1, cores))


def machine_load_factor(cores: int) -> float:
    """The load factor now; 1 where `/proc/loadavg` cannot be read."""
    try:
        with open("/proc/loadavg") as f:
            return load_factor(f.read(), cores)
    except OSError:
        return 1.0


class Watch:
    """Active time (a reading adds the time since the last one, at most `MAX_STEP_S`: a
    suspended run misses no deadline) and the silence deadline at the current load, read
    again at most once a second."""

    def __init__(self, deadline_s: float):
        self.deadline_s = deadline_s
        self.total = 0.0
        self.last = time.monotonic()
        try:
            self.cores = len(os.sched_getaffinity(0))
        except (AttributeError, OSError):
            self.cores = os.cpu_count() or 1
        self.factor = machine_load_factor(self.cores)
        self.refreshed = 0.0

    def now(self) -> float:
        """Active seconds since this watch was made."""
        t = time.monotonic()
        self.total += min(max(t - self.last, 0.0), MAX_STEP_S)
        self.last = max(t, self.last)
        return self.total

    def silence(self) -> float:
        """How long to wait for a silent shard before giving it up: `10 D` at the current load."""
        now = self.now()
        if now - self.refreshed >= 1.0:
            self.refreshed = now
            self.factor = machine_load_factor(self.cores)
        return 10.0 * self.deadline_s * self.factor
