"""Watch a swarm run from outside: print its accuracy as it goes.

`PYTHON examples/python/observer.py RUN_DIR` while `swarm run --out RUN_DIR` goes, PYTHON
a Python with `pip install ./python`; it ends after the run's last tick (or after 60 s
without a frame). `swarm_robot.Observer` subscribes to the run's `swarm/<run>/live`
service from nothing but its directory (docs/robot-protocol.md, "Observers").
"""

import sys

import iceoryx2 as iox2

from swarm_robot import Observer


def main() -> int:
    iox2.set_log_level(iox2.LogLevel.Error)
    last = None
    for frame in Observer(sys.argv[1]).frames():
        tick, ticks, scored, exact = frame["tick"], frame["ticks"], frame["scored"], frame["exact"]
        share = exact / scored if scored else float("nan")
        print(
            f"tick {tick}/{ticks}: exact {exact}/{scored} = {share:.4f}, "
            f"within one {frame['within_one']}, lost {frame['lost']}",
            flush=True,
        )
        last = frame
    if last is None or last["tick"] < last["ticks"]:
        print("no frame for 60 s", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
