"""Watch a swarm run from outside: print its accuracy as it goes.

Subscribes to the run's `swarm/<run>/live` service (docs/robot-protocol.md, "Observers")
over iceoryx2's own binding; needs nothing from the run but its directory (the run id is
in `spec.json`). `PYTHON examples/python/observer.py RUN_DIR` while `swarm run --out RUN_DIR`
goes; it ends after the run's last tick (or after 60 s without a frame).
"""

import ctypes
import json
import os
import sys
import time

import iceoryx2 as iox2


class LiveFrame(ctypes.Structure):
    """swarm::v4::LiveFrame: how the run stands at one finished tick."""

    _fields_ = [
        ("tick", ctypes.c_uint32),
        ("ticks", ctypes.c_uint32),
        ("scored", ctypes.c_uint32),
        ("exact", ctypes.c_uint32),
        ("within_one", ctypes.c_uint32),
        ("at_target", ctypes.c_uint32),
        ("lost", ctypes.c_uint64),
        ("late", ctypes.c_uint64),
        ("rejected", ctypes.c_uint64),
        ("mean_entropy", ctypes.c_double),
    ]

    @staticmethod
    def type_name() -> str:
        return "swarm::v4::LiveFrame"


def open_live(run: str, deadline: float):
    cfg = iox2.config.default()
    cfg.global_cfg.prefix = iox2.FileName.new(f"swarm_{run}_")
    cfg.global_cfg.root_path = iox2.Path.new(f"/dev/shm/swarm_{run}_root/")
    cfg.global_cfg.node.cleanup_dead_nodes_on_creation = False
    cfg.global_cfg.node.cleanup_dead_nodes_on_destruction = False
    cfg.global_cfg.service.cleanup_dead_nodes_on_open = False
    node = iox2.NodeBuilder.new().config(cfg).create(iox2.ServiceType.Ipc)
    name = iox2.ServiceName.new(f"swarm/{run}/live")
    while True:
        try:
            service = node.service_builder(name).publish_subscribe(LiveFrame).open()
            return node, service.subscriber_builder().create()
        except Exception:  # the monitor has not created it yet
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)


def main() -> int:
    run_dir = sys.argv[1]
    deadline = time.monotonic() + 60.0
    while not os.path.exists(os.path.join(run_dir, "spec.json")):
        if time.monotonic() > deadline:
            print(f"{run_dir}: no spec.json", file=sys.stderr)
            return 1
        time.sleep(0.05)
    with open(os.path.join(run_dir, "spec.json")) as f:
        run = json.load(f)["run"]
    iox2.set_log_level(iox2.LogLevel.Error)
    node, live = open_live(run, deadline)
    heard = time.monotonic()
    while True:
        sample = live.receive()
        if sample is None:
            if time.monotonic() - heard > 60.0:
                print("no frame for 60 s", file=sys.stderr)
                return 1
            time.sleep(0.02)
            continue
        frame = sample.payload().contents
        tick, ticks, scored, exact = frame.tick, frame.ticks, frame.scored, frame.exact
        within, lost = frame.within_one, frame.lost
        del frame
        sample.delete()
        heard = time.monotonic()
        share = exact / scored if scored else float("nan")
        print(f"tick {tick}/{ticks}: exact {exact}/{scored} = {share:.4f}, within one {within}, lost {lost}", flush=True)
        if tick >= ticks:
            return 0


if __name__ == "__main__":
    sys.exit(main())
