"""Watching a run from outside: its `swarm/<run>/live` frames (docs/robot-protocol.md,
"Observers"), from nothing but the run's directory."""

import json
import os
import time
from typing import Iterator, Optional

import iceoryx2 as iox2

from .wire import LiveFrame


class Observer:
    """Frames of the run whose output directory is `run_dir`, as the monitor publishes
    them (at most ten a second, and the last tick's)."""

    def __init__(self, run_dir: str, timeout_s: float = 60.0):
        deadline = time.monotonic() + timeout_s
        spec = os.path.join(run_dir, "spec.json")
        while not os.path.exists(spec):
            if time.monotonic() > deadline:
                raise TimeoutError(f"{run_dir}: no spec.json within {timeout_s} s")
            time.sleep(0.05)
        with open(spec) as f:
            self.run = json.load(f)["run"]
        cfg = iox2.config.default()
        cfg.global_cfg.prefix = iox2.FileName.new(f"swarm_{self.run}_")
        cfg.global_cfg.root_path = iox2.Path.new(f"/dev/shm/swarm_{self.run}_root/")
        cfg.global_cfg.node.cleanup_dead_nodes_on_creation = False
        cfg.global_cfg.node.cleanup_dead_nodes_on_destruction = False
        cfg.global_cfg.service.cleanup_dead_nodes_on_open = False
        self.node = iox2.NodeBuilder.new().config(cfg).create(iox2.ServiceType.Ipc)
        name = iox2.ServiceName.new(f"swarm/{self.run}/live")
        while True:
            try:
                service = self.node.service_builder(name).publish_subscribe(LiveFrame).open()
                self.live = service.subscriber_builder().create()
                return
            except Exception:  # the monitor has not created it yet
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.05)

    def next_frame(self, timeout_s: float = 60.0) -> Optional[dict]:
        """The next frame as a dict of LiveFrame's fields; None after `timeout_s` without one."""
        heard = time.monotonic()
        while True:
            sample = self.live.receive()
            if sample is not None:
                frame = sample.payload().contents
                out = {name: getattr(frame, name) for name, _ in LiveFrame._fields_}
                del frame
                sample.delete()
                return out
            if time.monotonic() - heard > timeout_s:
                return None
            time.sleep(0.02)

    def frames(self, timeout_s: float = 60.0) -> Iterator[dict]:
        """Every frame until the run's last tick (or `timeout_s` without one)."""
        while (frame := self.next_frame(timeout_s)) is not None:
            yield frame
            if frame["tick"] >= frame["ticks"]:
                return
