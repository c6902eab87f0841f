"""A swarm robot in Python on the `swarm_robot` package (python/): the paper's forward
filter, and in a run whose robots act the `home` controller (stay while it believes it is
at its target cell). The package speaks the robot protocol; this file is what the robot
decides. Run it with `swarm run --robot-cmd 'PYTHON examples/python/robot.py'`, PYTHON a
Python with `pip install ./python` (docs/own-robot.md).

The filter's arithmetic follows the built-in robot's operation by operation, so the same
bits give the same estimates, byte for byte in the trace.
"""

from swarm_robot import ForwardFilter, Robot, main


class PaperRobot(Robot):
    def on_start(self, model, robot, first_tick):
        # From the prediction P^(first_tick - 1) mu_bar; acts with `home` where robots act.
        self.filter = ForwardFilter(model, first_tick, robot)

    def step(self, tick, collided):
        return self.filter.observe(tick, collided)


if __name__ == "__main__":
    main(PaperRobot)
