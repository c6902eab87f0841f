"""Write a robot of the `swarm` runtime in Python, and read a run's results as data.

    from swarm_robot import Robot, ForwardFilter, main

    class Paper(Robot):
        def on_start(self, model, robot, first_tick):
            self.filter = ForwardFilter(model, first_tick, robot)

        def step(self, tick, collided):
            return self.filter.observe(tick, collided)

    main(Paper)

and run it with `swarm run --robot-cmd 'python my_robot.py'`. The package speaks the robot
protocol (docs/robot-protocol.md); you write only what the robot decides.
"""

from .filters import ForwardFilter, Home, Spread, coin
from .model import Emission, Model
from .observer import Observer
from .results import Report, Run, read_run
from .robot import Answer, Robot
from .runtime import main, run
from .wire import (
    ACTION_DEFAULT,
    ACTION_HEADING,
    ACTION_MOVE,
    ACTION_STAY,
    PROTOCOL_VERSION,
    Estimate,
    LiveFrame,
    Observation,
    observations_in,
)

__all__ = [
    "ACTION_DEFAULT",
    "ACTION_HEADING",
    "ACTION_MOVE",
    "ACTION_STAY",
    "PROTOCOL_VERSION",
    "Answer",
    "Emission",
    "Estimate",
    "ForwardFilter",
    "Home",
    "Spread",
    "coin",
    "LiveFrame",
    "Model",
    "Observation",
    "Observer",
    "Report",
    "Run",
    "read_run",
    "Robot",
    "main",
    "observations_in",
    "run",
]
