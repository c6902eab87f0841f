"""`python -m swarm_robot`: the paper's robot (the forward filter, and `home` where robots
act) as a robot program, or `--help`."""

import argparse
import sys

from .filters import ForwardFilter
from .robot import Robot
from .runtime import run


class PaperRobot(Robot):
    """The paper's forward filter, as the built-in robot runs it."""

    def on_start(self, model, robot, first_tick):
        self.filter = ForwardFilter(model, first_tick, robot)

    def step(self, tick, collided):
        return self.filter.observe(tick, collided)


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m swarm_robot",
        description="Run the paper's robot (the HMM forward filter over the mean-field "
        "collision model; the home controller where robots act) as one robot of a swarm run: "
        "swarm run --robot-cmd 'PYTHON -m swarm_robot'. It reads the launcher's environment "
        "(SWARM_RUN, SWARM_ROBOT, SWARM_MODEL, SWARM_IOX_ROOT, SWARM_IOX_PREFIX, SWARM_JOIN, "
        "SWARM_PID); write your own robot by subclassing swarm_robot.Robot.",
    )
    parser.parse_args()
    sys.exit(run(PaperRobot))


if __name__ == "__main__":
    main()
