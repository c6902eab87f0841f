"""A swarm robot in Python: the paper's forward filter over iceoryx2's own binding.

Speaks the robot protocol (docs/robot-protocol.md) with nothing but the environment the
launcher sets and the model file: `swarm run --robot-cmd 'PYTHON examples/python/robot.py'`
with PYTHON a Python that has `iceoryx2==0.10.0` and numpy (see README, "Your own robot").

In a run whose robots act (`control.controller` = "home" in the model file) it also
decides, after every tick, whether to stay or move: it stays while it believes it is at its
target cell, and its filter predicts with what it chose (stay: its posterior; move: P times
it). The filter's arithmetic follows the built-in one operation by operation, so that the
same bits give the same numbers and the same actions.
"""

import ctypes
import json
import math
import os
import signal
import sys
import time

import iceoryx2 as iox2
import numpy as np

MAX_CELLS = 32
MAX_PER_SAMPLE = 64


def observations_in(payload):
    """How many observations a received slice holds. iceoryx2 0.10.0's Python binding
    reports a slice's length in bytes, not elements (`docs/robot-protocol.md`, "Python"):
    reading `number_of_elements` entries reads past what the shard sent, into stale
    observations of earlier samples."""
    size = ctypes.sizeof(Observation)
    if payload.number_of_elements % size:
        raise RuntimeError(f"a collision sample of {payload.number_of_elements} bytes is no whole number of observations")
    return payload.number_of_elements // size


class Observation(ctypes.Structure):
    """swarm::v4::Observation: the robot's own bit of one tick."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("collided", ctypes.c_uint8),
        ("_reserved", ctypes.c_uint8 * 3),
        ("published_ns", ctypes.c_uint64),
    ]

    @staticmethod
    def type_name() -> str:
        return "swarm::v4::Observation"


class Estimate(ctypes.Structure):
    """swarm::v4::Estimate: the robot's answer to one tick (tick 0: the hello)."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("robot", ctypes.c_uint32),
        ("pid", ctypes.c_uint32),
        ("estimate", ctypes.c_uint16),
        ("cells", ctypes.c_uint16),
        ("gap", ctypes.c_uint32),
        ("about", ctypes.c_uint32),
        ("stand_in", ctypes.c_uint16),
        ("action", ctypes.c_uint16),
        ("heading", ctypes.c_float),
        ("entropy", ctypes.c_double),
        ("observation_published_ns", ctypes.c_uint64),
        ("posterior", ctypes.c_float * MAX_CELLS),
    ]

    @staticmethod
    def type_name() -> str:
        return "swarm::v4::Estimate"

# Action codes of the Estimate's `action` field.
ACTION_DEFAULT, ACTION_MOVE, ACTION_STAY = 0, 1, 2
# The wake-up event id with which a shard says the run is over.
RUN_OVER = 3


class Emission:
    """Prob(bit = 1 | cell) at tick k from mu(k) = P^(k-1) mu_bar, as the protocol gives it;
    for robots that act on a controlled occupancy, read from the model file instead."""

    def __init__(self, model: dict):
        self.p = np.array(model["transition"], dtype=np.float64)
        self.mu = np.array(model["initial"], dtype=np.float64)
        self.areas = np.array(model["areas"], dtype=np.float64)
        self.n = float(model["robots"])
        self.contact = math.pi * (2.0 * model["radius"]) ** 2
        self.emission = model["emission"]
        self.miss = model["sensor"]["miss"]
        self.false_alarm = model["sensor"]["false_alarm"]
        control = model.get("control") or {}
        acting = control.get("controller") == "home" and control.get("occupancy") == "controlled"
        self.controlled = control.get("controlled") if acting else None
        self.tick = 1
        self.fixed = False
        self.phi = self._phi()

    def _phi(self) -> list:
        if self.controlled is not None:
            table = self.controlled["collision"]
            k = self.tick - 1
            return list(table[k] if k < len(table) else self.controlled["tail_collision"])
        if self.emission == "mean-field":
            phi = 1.0 - np.exp(-(self.mu * self.n / self.areas) * self.contact)
        elif "mean-field-corrected" in self.emission:
            a = np.array(self.emission["mean-field-corrected"]["contact_area"])
            phi = 1.0 - np.exp(-(self.mu * (self.n - 1.0) / self.areas) * a)
        else:
            phi = np.array(self.emission["calibrated"]["collision_rate"], dtype=np.float64)
        if self.miss != 0.0 or self.false_alarm != 0.0:
            phi = (1.0 - self.miss) * phi + self.false_alarm * (1.0 - phi)
        return [float(x) for x in phi]

    def advance_to(self, tick: int) -> None:
        if self.controlled is not None:
            if tick > self.tick:
                self.tick = tick
                self.phi = self._phi()
            return
        while self.tick < tick and not self.fixed:
            nxt = self.p @ self.mu
            self.fixed = bool(np.array_equal(nxt, self.mu))
            self.mu = nxt
            self.tick += 1
            if not self.fixed:
                self.phi = self._phi()
        self.tick = max(self.tick, tick)


class Home:
    """The `home` controller: stay while the belief says the robot is at its target."""

    def __init__(self, control: dict, robot: int):
        self.target = control["targets"][robot]
        rule = control["stay"]
        self.at_least = rule["posterior-at-least"] if isinstance(rule, dict) else None
        self.delay = control["actuation_delay"]
        self.chosen = {}  # tick -> action code, the last delay + 1 of them

    def decide(self, tick: int, posterior: list) -> int:
        if self.at_least is None:
            best = 0
            for j in range(1, len(posterior)):
                if posterior[j] > posterior[best]:
                    best = j
            stays = best == self.target
        else:
            stays = posterior[self.target] >= self.at_least
        self.record(tick, ACTION_STAY if stays else ACTION_MOVE)
        return self.chosen[tick]

    def record(self, tick: int, action: int) -> None:
        self.chosen[tick] = action
        self.chosen.pop(tick - self.delay - 1, None)

    def stays_after(self, tick: int) -> bool:
        """Whether the move after `tick` keeps the robot in place: the action of tick - d."""
        return self.chosen.get(tick - self.delay, ACTION_DEFAULT) == ACTION_STAY


class ForwardFilter:
    """delta_k = (P delta_(k-1)) .* L_k / sum, the estimate argmax delta_k (lowest on ties).

    Plain floats in the built-in filter's order of operations: P's non-zero entries column
    by column, a running sum, a multiplication by its reciprocal."""

    def __init__(self, model: dict, first_tick: int, home):
        self.emission = Emission(model)
        self.emission.advance_to(first_tick)
        p = model["transition"]
        cells = len(p)
        self.entries = [(i, j, p[i][j]) for j in range(cells) for i in range(cells) if p[i][j] != 0.0]
        self.prediction = [float(x) for x in self.emission.mu]
        self.posterior = list(self.prediction)
        self.last_tick = first_tick - 1
        self.home = home

    def _predict(self, tick: int) -> None:
        if self.home is not None and self.home.stays_after(tick):
            self.prediction = list(self.posterior)
            return
        out = [0.0] * len(self.posterior)
        for i, j, p in self.entries:
            out[i] += p * self.posterior[j]
        self.prediction = out

    def observe(self, tick: int, collided: bool):
        """(estimate, entropy, gap, action code) after the bit of `tick`, None for a repeat."""
        if tick <= self.last_tick:
            return None
        gap = tick - self.last_tick - 1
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
        best, entropy = 0, 0.0
        for j, x in enumerate(self.posterior):
            if x > self.posterior[best]:
                best = j
            if x > 0.0:
                entropy -= x * math.log(x)
        return best, entropy, gap, action


def main() -> int:
    run, robot = os.environ["SWARM_RUN"], int(os.environ["SWARM_ROBOT"])
    joining = os.environ.get("SWARM_JOIN") == "1"
    with open(os.environ["SWARM_MODEL"]) as f:
        known = json.load(f)
    model, window, shard_size = known["model"], known["window"], known["shard_size"]
    stop = []
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, lambda *_: stop.append(1))

    iox2.set_log_level(iox2.LogLevel.Warn)
    cfg = iox2.config.default()
    cfg.global_cfg.prefix = iox2.FileName.new(os.environ["SWARM_IOX_PREFIX"])
    cfg.global_cfg.root_path = iox2.Path.new(os.environ["SWARM_IOX_ROOT"])
    cfg.global_cfg.node.cleanup_dead_nodes_on_creation = False
    cfg.global_cfg.node.cleanup_dead_nodes_on_destruction = False
    cfg.global_cfg.service.cleanup_dead_nodes_on_open = False
    node = (
        iox2.NodeBuilder.new()
        .name(iox2.NodeName.new(f"robot-{robot}"))
        .config(cfg)
        .signal_handling_mode(iox2.SignalHandlingMode.Disabled)
        .create(iox2.ServiceType.Ipc)
    )

    def service(kind: str, who: str, i: int):
        return node.service_builder(iox2.ServiceName.new(f"swarm/{run}/{who}/{i}/{kind}"))

    collision = (
        service("collision", "robot", robot)
        .publish_subscribe(iox2.Slice[Observation])
        .open()
        .subscriber_builder()
        .buffer_size(window + 1)
        .create()
    )
    wake = service("wake", "robot", robot).event().open().listener_builder().create()
    per_sample = min(window, MAX_PER_SAMPLE)
    estimates = (
        service("estimate", "robot", robot)
        .publish_subscribe(iox2.Slice[Estimate])
        .open()
        .publisher_builder()
        .initial_max_slice_len(per_sample)
        .backpressure_strategy(iox2.BackpressureStrategy.DiscardData)  # drop, never block
        .create()
    )
    shard_wake = service("wake", "shard", robot // shard_size).event().open().notifier_builder().create()
    my_id = iox2.EventId.new(robot % shard_size)

    def publish(answers: list) -> int:
        reached = 1
        for start in range(0, len(answers), per_sample):
            part = answers[start : start + per_sample]
            sample = estimates.loan_slice_uninit(len(part))
            for k, e in enumerate(part):
                sample.payload()[k] = e
            reached = min(reached, sample.assume_init().send())
        shard_wake.notify_with_custom_event_id(my_id)
        return reached

    # As the run's host sees it: in its sandbox this process is 1 of a PID namespace of its own.
    pid = int(os.environ.get("SWARM_PID", os.getpid()))
    started = time.monotonic()
    while publish([Estimate(tick=0, robot=robot, pid=pid)]) == 0:
        if stop or time.monotonic() - started > 30.0:
            return 130 if stop else 1
        time.sleep(0.01)

    control = model.get("control") or {}
    home = (lambda: Home(control, robot)) if control.get("controller") == "home" else (lambda: None)
    filt = None if joining else ForwardFilter(model, 1, home())
    answered, cells = 0, len(model["initial"])
    newest = None  # the newest tick this robot was given
    heard = time.monotonic() + 60.0
    silence = 10.0 * known["deadline_s"]
    while answered < known["ticks"]:
        if stop:
            return 130
        woken = wake.timed_wait(iox2.Duration.from_millis(100))
        answers = []
        seen = []
        # Event id 1 or 2 is itself the observation (no contact / contact) of the tick after
        # the newest one this robot was given; it comes before any sample of this wake-up.
        carried = [(a.id.as_value - 1, a.count) for a in woken if a.id.as_value in (1, 2)]
        if len(carried) == 1 and carried[0][1] == 1 and newest is not None:
            seen.append((newest + 1, carried[0][0], 0))
        while (sample := collision.receive()) is not None:
            obs = sample.payload()
            seen += [(o.tick, o.collided, o.published_ns) for o in (obs[k] for k in range(observations_in(obs)))]
            del obs
            sample.delete()  # hand the sample back to the shard now, not when collected
        if seen:
            newest = max(newest or 0, max(tick for tick, _, _ in seen))
        for tick, collided, published_ns in seen:
            if filt is None:
                filt = ForwardFilter(model, tick, home())
            result = filt.observe(tick, collided != 0)
            if result is not None:
                cell, entropy, gap, action = result
                e = Estimate(tick=tick, robot=robot, pid=pid, estimate=cell, cells=cells, gap=gap)
                e.action = action
                e.about, e.entropy, e.observation_published_ns = tick, entropy, published_ns
                for j in range(cells):
                    e.posterior[j] = filt.posterior[j]
                answers.append(e)
                answered = max(answered, tick)
        if answers:
            heard = time.monotonic()
            if publish(answers) == 0:
                print(f"robot {robot}: estimates reached no shard", file=sys.stderr)
                return 1
        elif time.monotonic() - heard > silence:
            print(f"robot {robot}: no observation for {silence:.0f} s", file=sys.stderr)
            return 1
    # Every tick is answered. Stay until the shard says the run is over (event id 3), so
    # that this process's exit takes no CPU from robots still answering the last ticks;
    # leave anyway on a signal or once the shard has been silent too long.
    heard = time.monotonic()
    while not stop and time.monotonic() - heard < silence:
        if any(a.id.as_value == RUN_OVER for a in wake.timed_wait(iox2.Duration.from_millis(100))):
            return 0
    why = "stopped" if stop else f"no word from its shard for {silence:.0f} s"
    print(f"robot {robot}: {why} before its shard said the run is over", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
