"""The robot protocol's loop (docs/robot-protocol.md) around a user's `Robot`."""

import math
import os
import signal
import sys
import time
from typing import Callable, Union

import iceoryx2 as iox2

from .deadline import Watch
from .model import Model
from .robot import Answer, Robot
from .wire import (
    MAX_PER_SAMPLE,
    NEXT_TICK_CONTACT,
    NEXT_TICK_NO_CONTACT,
    RUN_OVER,
    STILL_HERE,
    Estimate,
    Observation,
    observations_in,
)


class Ports:
    """The robot's four services in its run's namespace, as the shard made them."""

    def __init__(self, model: Model, run: str, robot: int):
        cfg = iox2.config.default()
        cfg.global_cfg.prefix = iox2.FileName.new(os.environ["SWARM_IOX_PREFIX"])
        cfg.global_cfg.root_path = iox2.Path.new(os.environ["SWARM_IOX_ROOT"])
        cfg.global_cfg.node.cleanup_dead_nodes_on_creation = False
        cfg.global_cfg.node.cleanup_dead_nodes_on_destruction = False
        cfg.global_cfg.service.cleanup_dead_nodes_on_open = False
        self.node = (
            iox2.NodeBuilder.new()
            .name(iox2.NodeName.new(f"robot-{robot}"))
            .config(cfg)
            .signal_handling_mode(iox2.SignalHandlingMode.Disabled)
            .create(iox2.ServiceType.Ipc)
        )

        def service(kind: str, who: str, i: int):
            return self.node.service_builder(iox2.ServiceName.new(f"swarm/{run}/{who}/{i}/{kind}"))

        self.collision = (
            service("collision", "robot", robot)
            .publish_subscribe(iox2.Slice[Observation])
            .open()
            .subscriber_builder()
            .buffer_size(model.window + 1)
            .create()
        )
        self.wake = service("wake", "robot", robot).event().open().listener_builder().create()
        self.per_sample = min(model.window, MAX_PER_SAMPLE)
        self.estimates = (
            service("estimate", "robot", robot)
            .publish_subscribe(iox2.Slice[Estimate])
            .open()
            .publisher_builder()
            .initial_max_slice_len(self.per_sample)
            .backpressure_strategy(iox2.BackpressureStrategy.DiscardData)  # drop, never block
            .create()
        )
        shard = model.shard_size
        self.shard_wake = service("wake", "shard", robot // shard).event().open().notifier_builder().create()
        self.my_id = iox2.EventId.new(robot % shard)

    def publish(self, answers: list) -> int:
        """Sends `answers` and rings the shard; 0 if a sample reached no shard."""
        reached = 1
        for start in range(0, len(answers), self.per_sample):
            part = answers[start : start + self.per_sample]
            sample = self.estimates.loan_slice_uninit(len(part))
            for k, e in enumerate(part):
                sample.payload()[k] = e
            reached = min(reached, sample.assume_init().send())
        self.shard_wake.notify_with_custom_event_id(self.my_id)
        return reached

    def wait(self, newest):
        """Waits up to 0.1 s: the observations of one wake-up as (tick, collided,
        published_ns), whether the shard said the run is over, and whether it said it is
        still here (with nothing to hand on)."""
        woken = self.wake.timed_wait(iox2.Duration.from_millis(100))
        seen = []
        # Event id 1 or 2 is itself the observation of the tick after the newest one this
        # robot was given; it comes before any sample of this wake-up.
        carried = [(a.id.as_value - 1, a.count) for a in woken if a.id.as_value in (NEXT_TICK_NO_CONTACT, NEXT_TICK_CONTACT)]
        if len(carried) == 1 and carried[0][1] == 1 and newest is not None:
            seen.append((newest + 1, carried[0][0], 0))
        while (sample := self.collision.receive()) is not None:
            obs = sample.payload()
            seen += [(o.tick, o.collided, o.published_ns) for o in (obs[k] for k in range(observations_in(obs)))]
            del obs
            sample.delete()  # hand the sample back to the shard now, not when collected
        ids = {a.id.as_value for a in woken}
        return seen, RUN_OVER in ids, STILL_HERE in ids


def _estimate(answer: Answer, tick: int, robot: int, pid: int, cells: int, gap: int, published_ns: int) -> Estimate:
    e = Estimate(tick=tick, robot=robot, pid=pid, estimate=answer.estimate, cells=cells, gap=gap)
    e.action, e.heading = answer.action, answer.heading
    e.about, e.observation_published_ns = tick, published_ns
    entropy = answer.entropy
    if entropy is None:
        entropy = -sum(x * math.log(x) for x in answer.posterior if x > 0.0)
    e.entropy = entropy
    for j in range(cells):
        e.posterior[j] = answer.posterior[j]
    return e


def run(robot: Union[Robot, Callable[[], Robot]]) -> int:
    """Runs `robot` (an instance, or a class or factory to make one) as the robot the
    launcher's environment names, to the end of the run; returns the exit code."""
    me = robot if isinstance(robot, Robot) else robot()
    index = int(os.environ["SWARM_ROBOT"])
    joining = os.environ.get("SWARM_JOIN") == "1"
    model = Model.read(os.environ["SWARM_MODEL"])
    stop = []
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, lambda *_: stop.append(1))
    iox2.set_log_level(iox2.LogLevel.Warn)
    ports = Ports(model, os.environ["SWARM_RUN"], index)
    # As the run's host sees it: in its sandbox this process is 1 of a PID namespace of its own.
    pid = int(os.environ.get("SWARM_PID", os.getpid()))
    started = time.monotonic()
    while ports.publish([Estimate(tick=0, robot=index, pid=pid)]) == 0:
        if stop or time.monotonic() - started > 30.0:
            return 130 if stop else 1
        time.sleep(0.01)

    last = None  # the last tick answered (or, before the first, first_tick - 1)
    if not joining:
        me.on_start(model, index, 1)
        last = 0
    newest = None  # the newest tick this robot was given
    watch = Watch(model.deadline_s)
    heard = watch.now() + model.connect_timeout_s
    while last is None or last < model.ticks:
        if stop:
            return 130
        seen, _, still_here = ports.wait(newest)
        if still_here:
            heard = watch.now()
        if seen:
            newest = max(newest or 0, max(tick for tick, _, _ in seen))
        answers = []
        for tick, collided, published_ns in seen:
            if last is None:
                me.on_start(model, index, tick)
                last = tick - 1
            if tick <= last:
                continue
            answer = me.step(tick, collided != 0)
            gap, last = tick - last - 1, tick
            if answer is not None:
                answers.append(_estimate(answer, tick, index, pid, model.cells, gap, published_ns))
        if answers:
            heard = watch.now()
            if ports.publish(answers) == 0:
                print(f"robot {index}: estimates reached no shard", file=sys.stderr)
                return 1
        elif (silent := watch.now() - heard) > watch.silence():
            print(f"robot {index}: no observation for {silent:.1f} s", file=sys.stderr)
            return 1
    # Every tick is answered. Stay until the shard says the run is over, so that this
    # process's exit takes no CPU from robots still answering the last ticks; leave anyway
    # on a signal or once the shard has been silent too long.
    heard = watch.now()
    while not stop and watch.now() - heard < watch.silence():
        _, over, still_here = ports.wait(newest)
        if over:
            return 0
        if still_here:
            heard = watch.now()
    why = "stopped" if stop else f"no word from its shard for {watch.now() - heard:.1f} s"
    print(f"robot {index}: {why} before its shard said the run is over", file=sys.stderr)
    return 0


def main(robot: Union[Robot, Callable[[], Robot]]) -> None:
    """`run(robot)`, exiting the process with its code."""
    sys.exit(run(robot))
