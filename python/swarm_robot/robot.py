"""What a user writes: a `Robot` that decides, and the `Answer` it gives each tick."""

from dataclasses import dataclass
from typing import Optional, Sequence

from .model import Model
from .wire import ACTION_DEFAULT


@dataclass
class Answer:
    """A robot's answer to one tick."""

    estimate: int
    """The cell it believes it is in, 0..M-1."""
    posterior: Sequence[float]
    """Its belief over the M cells, summing to 1."""
    entropy: Optional[float] = None
    """The posterior's entropy in nats; computed from `posterior` when None."""
    action: int = ACTION_DEFAULT
    """In a run whose robots act: ACTION_MOVE, ACTION_STAY or ACTION_HEADING."""
    heading: float = 0.0
    """With ACTION_HEADING, radians anticlockwise from +x."""


class Robot:
    """A robot of the swarm. Subclass it and write what the robot decides; `swarm_robot.run`
    does the protocol (environment, services, hello, wake-ups, answers, restarts,
    deadlines, signals, the end).

    Each robot is a process of its own and knows only `model` and its own bits."""

    def on_start(self, model: Model, robot: int, first_tick: int) -> None:
        """Called once, before the first bit: `first_tick` is 1, or for a robot started
        again after its process died (`--restart-robots`) the first tick it is sent (start
        from the prediction P^(first_tick - 1) mu_bar)."""

    def step(self, tick: int, collided: bool) -> Optional[Answer]:
        """The answer after the bit of `tick`. Ticks come in increasing order; one may be
        missing (predict through it). None answers nothing (the shard then stands in)."""
        raise NotImplementedError
