"""The paper's forward filter and the `home` and `spread` controllers, operation by
operation as the built-in robot computes them (the same bits give the same numbers and
actions)."""

import math
from typing import Optional

from .model import Emission, Model
from .robot import Answer
from .wire import ACTION_DEFAULT, ACTION_MOVE, ACTION_STAY


def argmax(values: list) -> int:
    """Index of the largest value, the lowest on ties (`swarm_config::argmax_lowest`)."""
    best = 0
    for j in range(1, len(values)):
        if values[j] > values[best]:
            best = j
    return best


class Home:
    """The `home` controller: stay while the belief says the robot is at its target."""

    def __init__(self, control: dict, robot: int):
        self.target = control["targets"][robot]
        rule = control["stay"]
        # argmax: None; posterior-at-least p: (p, p); hysteresis: (enter, keep).
        self.at_least: Optional[tuple] = None
        if isinstance(rule, dict) and "posterior-at-least" in rule:
            self.at_least = (rule["posterior-at-least"], rule["posterior-at-least"])
        elif isinstance(rule, dict) and "hysteresis" in rule:
            self.at_least = (rule["hysteresis"]["enter"], rule["hysteresis"]["keep"])
        self.staying = False  # the last decision was to stay
        self.delay = control["actuation_delay"]
        self.chosen = {}  # tick -> action code, the last delay + 1 of them

    def decide(self, tick: int, posterior: list) -> int:
        """The action of `tick` from the posterior after its bit (one call per tick
        observed, in tick order: a hysteresis rule looks at the last decision)."""
        if self.at_least is None:
            stays = argmax(posterior) == self.target
        else:
            enter, keep = self.at_least
            stays = posterior[self.target] >= (keep if self.staying else enter)
        self.staying = stays
        self.record(tick, ACTION_STAY if stays else ACTION_MOVE)
        return self.chosen[tick]

    def record(self, tick: int, action: int) -> None:
        self.chosen[tick] = action
        self.chosen.pop(tick - self.delay - 1, None)

    def stays_after(self, tick: int) -> bool:
        """Whether the move after `tick` keeps the robot in place: the action of tick - d."""
        return self.chosen.get(tick - self.delay, ACTION_DEFAULT) == ACTION_STAY


_MASK = (1 << 64) - 1


def coin(robot: int, tick: int) -> float:
    """A robot's own random number in [0, 1) for `tick`, the very number the built-in
    robots and the world's oracle draw (`swarm_config::coin`: splitmix64's finaliser of
    robot * 2^32 + tick, its top 53 bits)."""
    z = (((robot << 32) | tick) + 0x9E3779B97F4A7C15) & _MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
    z ^= z >> 31
    return (z >> 11) / float(1 << 53)


class Spread(Home):
    """The `spread` controller: move with the probability m of the estimated cell (or
    sum_j posterior_j m_j with `spread_by = "posterior"`), drawn with the robot's coin."""

    def __init__(self, control: dict, robot: int):
        super().__init__(control, robot)
        task = control["spread"]
        self.robot = robot
        self.move_probability = task["move_probability"]
        self.by_posterior = task.get("belief", "argmax") == "posterior"

    def decide(self, tick: int, posterior: list) -> int:
        """The action of `tick` from the posterior after its bit."""
        if self.by_posterior:
            moves = 0.0
            for p, m in zip(posterior, self.move_probability):
                moves += p * m
        else:
            moves = self.move_probability[argmax(posterior)]
        self.record(tick, ACTION_MOVE if coin(self.robot, tick) < moves else ACTION_STAY)
        return self.chosen[tick]


class ForwardFilter:
    """delta_k = (P delta_(k-1)) .* L_k / sum, the estimate argmax delta_k (lowest on ties).

    Starts at `first_tick` from the prediction P^(first_tick - 1) mu_bar. In a run whose
    robots act it decides with `Home` (or `Spread`) and predicts with what it chose. Plain floats in the
    built-in filter's order of operations: P's non-zero entries column by column, a running
    sum, a multiplication by its reciprocal."""

    def __init__(self, model: Model, first_tick: int, robot: int):
        self.emission = Emission(model)
        self.emission.advance_to(first_tick)
        p = model.transition.tolist()
        cells = len(p)
        self.entries = [(i, j, p[i][j]) for j in range(cells) for i in range(cells) if p[i][j] != 0.0]
        self.prediction = [float(x) for x in self.emission.mu]
        self.posterior = list(self.prediction)
        self.last_tick = first_tick - 1
        self.home: Optional[Home] = None
        if model.robots_act:
            spread = model.control.get("controller") == "spread"
            self.home = (Spread if spread else Home)(model.control, robot)

    def _predict(self, tick: int) -> None:
        if self.home is not None and self.home.stays_after(tick):
            self.prediction = list(self.posterior)
            return
        out = [0.0] * len(self.posterior)
        for i, j, p in self.entries:
            out[i] += p * self.posterior[j]
        self.prediction = out

    def observe(self, tick: int, collided: bool) -> Optional[Answer]:
        """The answer after the bit of `tick` (ticks skipped since the last one are
        predicted through); None for a tick already seen."""
        if tick <= self.last_tick:
            return None
        for skipped in range(self.last_tick + 1, tick):
            self.posterior = list(self.prediction)
            if self.home is not None:
                self.home.record(skipped, ACTION_DEFAULT)
            self._predict(skipped)
        self.last_tick = tick
        self.emission.advance_to(tick)
        phi = self.emission.phi
        post = [0.0] * len(phi)
        total = 0.0
        for j, (pred, f) in enumerate(zip(self.prediction, phi)):
            post[j] = pred * (f if collided else 1.0 - f)
            total += post[j]
        if total > 0.0 and math.isfinite(total):
            scale = 1.0 / total
            self.posterior = [x * scale for x in post]
        else:
            self.posterior = list(self.prediction)
        action = ACTION_DEFAULT if self.home is None else self.home.decide(tick, self.posterior)
        self._predict(tick)
        entropy = 0.0
        for x in self.posterior:
            if x > 0.0:
                entropy -= x * math.log(x)
        return Answer(
            estimate=argmax(self.posterior), posterior=self.posterior, entropy=entropy, action=action
        )
