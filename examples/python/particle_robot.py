"""A robot with an estimator of its own: a particle filter over the cells, on the
`swarm_robot` package. Each particle is a cell; each tick the particles move by P, are
weighted by how likely the robot's bit is in their cell, and are resampled. Seeded by the
robot's index, so a run is the same every time.

`swarm run --robot-cmd 'PYTHON examples/python/particle_robot.py'` (PYTHON with
`pip install ./python`); its accuracy is the report's `programs` entry for it.
"""

import numpy as np

from swarm_robot import Emission, Robot, Answer, main

PARTICLES = 400


class ParticleRobot(Robot):
    def on_start(self, model, robot, first_tick):
        self.rng = np.random.default_rng(robot)
        self.cumulative = np.cumsum(model.transition, axis=0)  # per column: where a move lands
        self.emission = Emission(model)
        self.emission.advance_to(first_tick)
        self.cells = model.cells
        self.particles = self.rng.choice(self.cells, PARTICLES, p=self.emission.mu / self.emission.mu.sum())
        self.at = first_tick  # the tick the particles are drawn for

    def move(self):
        u = self.rng.random(PARTICLES)
        cdf = self.cumulative[:, self.particles]  # cells x particles
        self.particles = np.minimum((u[None, :] > cdf).sum(axis=0), self.cells - 1)

    def step(self, tick, collided):
        for _ in range(self.at, tick):  # a move per tick since (ticks never sent: no bit)
            self.move()
        self.at = tick
        self.emission.advance_to(tick)
        phi = np.array(self.emission.phi)
        weights = phi[self.particles] if collided else 1.0 - phi[self.particles]
        if weights.sum() > 0.0:
            self.particles = self.rng.choice(self.particles, PARTICLES, p=weights / weights.sum())
        counts = np.bincount(self.particles, minlength=self.cells)
        posterior = counts / counts.sum()
        return Answer(estimate=int(np.argmax(posterior)), posterior=posterior.tolist())


if __name__ == "__main__":
    main(ParticleRobot)
