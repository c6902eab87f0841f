"""A swarm robot in Python: the paper's forward filter over iceoryx2's own binding.

Speaks the robot protocol (docs/robot-protocol.md) with nothing but the environment the
launcher sets and the model file: `swarm run --robot-cmd 'PYTHON examples/python/robot.py'`
with PYTHON a Python that has `iceoryx2==0.10.0` and numpy (see README, "Your own robot").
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


class Observation(ctypes.Structure):
    """swarm::v2::Observation: the robot's own bit of one tick."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("collided", ctypes.c_uint8),
        ("_reserved", ctypes.c_uint8 * 3),
        ("published_ns", ctypes.c_uint64),
    ]

    @staticmethod
    def type_name() -> str:
        return "swarm::v2::Observation"


class Estimate(ctypes.Structure):
    """swarm::v2::Estimate: the robot's answer to one tick (tick 0: the hello)."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("robot", ctypes.c_uint32),
        ("pid", ctypes.c_uint32),
        ("estimate", ctypes.c_uint16),
        ("cells", ctypes.c_uint16),
        ("gap", ctypes.c_uint32),
        ("about", ctypes.c_uint32),
        ("stand_in", ctypes.c_uint32),
        ("_reserved", ctypes.c_uint32),
        ("entropy", ctypes.c_double),
        ("observation_published_ns", ctypes.c_uint64),
        ("posterior", ctypes.c_float * MAX_CELLS),
    ]

    @staticmethod
    def type_name() -> str:
        return "swarm::v2::Estimate"


class Emission:
    """Prob(bit = 1 | cell) at tick k from mu(k) = P^(k-1) mu_bar, as the protocol gives it."""

    def __init__(self, model: dict):
        self.p = np.array(model["transition"], dtype=np.float64)
        self.mu = np.array(model["initial"], dtype=np.float64)
        self.areas = np.array(model["areas"], dtype=np.float64)
        self.n = float(model["robots"])
        self.contact = math.pi * (2.0 * model["radius"]) ** 2
        self.emission = model["emission"]
        self.miss = model["sensor"]["miss"]
        self.false_alarm = model["sensor"]["false_alarm"]
        self.tick = 1
        self.fixed = False
        self.phi = self._phi()

    def _phi(self) -> np.ndarray:
        if self.emission == "mean-field":
            phi = 1.0 - np.exp(-(self.mu * self.n / self.areas) * self.contact)
        elif "mean-field-corrected" in self.emission:
            a = np.array(self.emission["mean-field-corrected"]["contact_area"])
            phi = 1.0 - np.exp(-(self.mu * (self.n - 1.0) / self.areas) * a)
        else:
            phi = np.array(self.emission["calibrated"]["collision_rate"], dtype=np.float64)
        if self.miss != 0.0 or self.false_alarm != 0.0:
            phi = (1.0 - self.miss) * phi + self.false_alarm * (1.0 - phi)
        return phi

    def advance_to(self, tick: int) -> None:
        while self.tick < tick and not self.fixed:
            nxt = self.p @ self.mu
            self.fixed = bool(np.array_equal(nxt, self.mu))
            self.mu = nxt
            self.tick += 1
            if not self.fixed:
                self.phi = self._phi()
        self.tick = max(self.tick, tick)


class ForwardFilter:
    """delta_k = (P delta_(k-1)) .* L_k / sum, the estimate argmax delta_k (lowest on ties)."""

    def __init__(self, model: dict, first_tick: int):
        self.emission = Emission(model)
        self.emission.advance_to(first_tick)
        self.p = self.emission.p
        self.prediction = self.emission.mu.copy()
        self.posterior = self.prediction.copy()
        self.last_tick = first_tick - 1

    def observe(self, tick: int, collided: bool):
        if tick <= self.last_tick:
            return None
        gap = tick - self.last_tick - 1
        for _ in range(gap):
            self.posterior = self.prediction.copy()
            self.prediction = self.p @ self.posterior
        self.last_tick = tick
        self.emission.advance_to(tick)
        phi = self.emission.phi
        post = self.prediction * (phi if collided else 1.0 - phi)
        total = post.sum()
        self.posterior = post / total if total > 0.0 and math.isfinite(total) else self.prediction.copy()
        self.prediction = self.p @ self.posterior
        nonzero = self.posterior[self.posterior > 0.0]
        return int(np.argmax(self.posterior)), float(-(nonzero * np.log(nonzero)).sum()), gap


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

    pid = os.getpid()
    started = time.monotonic()
    while publish([Estimate(tick=0, robot=robot, pid=pid)]) == 0:
        if stop or time.monotonic() - started > 30.0:
            return 130 if stop else 1
        time.sleep(0.01)

    filt = None if joining else ForwardFilter(model, 1)
    answered, cells = 0, len(model["initial"])
    heard = time.monotonic() + 60.0
    silence = 10.0 * known["deadline_s"]
    while answered < known["ticks"]:
        if stop:
            return 130
        wake.timed_wait(iox2.Duration.from_millis(100))
        answers = []
        seen = []
        while (sample := collision.receive()) is not None:
            obs = sample.payload()
            seen += [(o.tick, o.collided, o.published_ns) for o in (obs[k] for k in range(obs.number_of_elements))]
            del obs
            sample.delete()  # hand the sample back to the shard now, not when collected
        for tick, collided, published_ns in seen:
            if filt is None:
                filt = ForwardFilter(model, tick)
            result = filt.observe(tick, collided != 0)
            if result is not None:
                cell, entropy, gap = result
                e = Estimate(tick=tick, robot=robot, pid=pid, estimate=cell, cells=cells, gap=gap)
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
