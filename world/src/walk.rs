//! The paper's section IV world: robots drive continuously (`dx/dt = u`) around a loop
//! track, redrawing their heading every interval `T`; walls reflect them and robots that
//! touch back off from each other and draw a new heading.

use std::f64::consts::{PI, TAU};

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swarm_config::{Action, Geometry, Heading, LoopTrack, Motion, Scenario, Walk};

use crate::contact::ContactGrid;
use crate::markov::TickTruth;

/// Continuous random-walk world on a loop track.
#[derive(Debug, Clone)]
pub struct WalkWorld {
    rng: ChaCha8Rng,
    track: LoopTrack,
    walk: Walk,
    radius: f64,
    substeps: usize,
    grid: ContactGrid,
    positions: Vec<[f64; 2]>,
    headings: Vec<f64>,
    cells: Vec<u16>,
    collided: Vec<bool>,
    pairs: Vec<(u32, u32)>,
    regions: Vec<u16>,
    /// Robots that stay put during the current interval.
    stopped: Vec<bool>,
    tick: u32,
}

impl WalkWorld {
    /// A world for a walk scenario, seeded. Robots start uniformly over the free space,
    /// without overlapping. Panics if the scenario is not a walk on a loop track (the
    /// scenario validation guarantees the pairing).
    pub fn new(scenario: &Scenario, seed: u64) -> Self {
        let Geometry::LoopTrack(track) = scenario.geometry else {
            panic!("walk mode needs a loop track");
        };
        let Motion::Walk(walk) = scenario.motion.clone() else {
            panic!("not a walk scenario");
        };
        let radius = scenario.model.radius;
        let n = scenario.model.robots;
        let mut world = Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            track,
            substeps: (walk.interval / walk.substep).round().max(1.0) as usize,
            walk,
            radius,
            grid: ContactGrid::new(&[(track.width, track.height)], 2.0 * radius),
            positions: Vec::with_capacity(n),
            headings: vec![0.0; n],
            cells: vec![0; n],
            collided: vec![false; n],
            pairs: Vec::new(),
            regions: vec![0; n],
            stopped: vec![false; n],
            tick: 0,
        };
        world.place_robots(n);
        world
    }

    fn place_robots(&mut self, n: usize) {
        let r = self.radius;
        let min_sq = (2.0 * r) * (2.0 * r);
        for _ in 0..n {
            let mut best = None;
            for _attempt in 0..100_000 {
                let x = r + self.rng.random::<f64>() * (self.track.width - 2.0 * r);
                let y = r + self.rng.random::<f64>() * (self.track.height - 2.0 * r);
                if self.inside_block(x, y) {
                    continue;
                }
                let free = self.positions.iter().all(|p| {
                    let (dx, dy) = (p[0] - x, p[1] - y);
                    dx * dx + dy * dy >= min_sq
                });
                if free {
                    best = Some([x, y]);
                    break;
                }
            }
            // Validation keeps the swarm far below the free area, so a spot is found.
            self.positions
                .push(best.expect("no free spot for a robot on the track"));
        }
    }

    /// Whether a centre at `(x, y)` would put the disc into the central block.
    fn inside_block(&self, x: f64, y: f64) -> bool {
        let [x0, y0, x1, y1] = self.track.block();
        let r = self.radius;
        x > x0 - r && x < x1 + r && y > y0 - r && y < y1 + r
    }

    fn draw_heading(&mut self, i: usize) -> f64 {
        match self.walk.heading {
            Heading::Uniform => self.rng.random::<f64>() * TAU,
            Heading::AlongTrack { spread } => {
                let [x, y] = self.positions[i];
                let cell = self.track.cell_of(x, y);
                self.track.tangent(cell) + (2.0 * self.rng.random::<f64>() - 1.0) * spread
            }
        }
    }

    /// Keeps robot `i` inside the arena and out of the block, reflecting its heading off
    /// the wall it hit.
    fn reflect(&mut self, i: usize) {
        let r = self.radius;
        let (w, h) = (self.track.width, self.track.height);
        let [mut x, mut y] = self.positions[i];
        let mut heading = self.headings[i];
        if x < r {
            x = 2.0 * r - x;
            heading = PI - heading;
        } else if x > w - r {
            x = 2.0 * (w - r) - x;
            heading = PI - heading;
        }
        if y < r {
            y = 2.0 * r - y;
            heading = -heading;
        } else if y > h - r {
            y = 2.0 * (h - r) - y;
            heading = -heading;
        }
        if self.inside_block(x, y) {
            // Push out through the nearest face of the block grown by r.
            let [x0, y0, x1, y1] = self.track.block();
            let faces = [
                (x - (x0 - r), 0),
                ((x1 + r) - x, 1),
                (y - (y0 - r), 2),
                ((y1 + r) - y, 3),
            ];
            let (depth, face) = faces
                .into_iter()
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .expect("four faces");
            match face {
                0 => x -= 2.0 * depth,
                1 => x += 2.0 * depth,
                2 => y -= 2.0 * depth,
                _ => y += 2.0 * depth,
            }
            heading = if face < 2 { PI - heading } else { -heading };
        }
        self.positions[i] = [x.clamp(r, w - r), y.clamp(r, h - r)];
        self.headings[i] = heading;
    }

    /// Separates two touching robots to exactly the contact distance along the line of
    /// their centres.
    fn back_off(&mut self, i: usize, j: usize) {
        let [xi, yi] = self.positions[i];
        let [xj, yj] = self.positions[j];
        let (mut dx, mut dy) = (xj - xi, yj - yi);
        let mut d = (dx * dx + dy * dy).sqrt();
        if d < 1e-12 {
            let a = self.rng.random::<f64>() * TAU;
            (dx, dy, d) = (a.cos(), a.sin(), 1.0);
        }
        let push = (2.0 * self.radius * (1.0 + 1e-9) - d.min(2.0 * self.radius)) / 2.0;
        let (ux, uy) = (dx / d, dy / d);
        self.positions[i] = [xi - ux * push, yi - uy * push];
        self.positions[j] = [xj + ux * push, yj + uy * push];
    }

    /// `N`.
    pub fn robots(&self) -> usize {
        self.positions.len()
    }

    /// Every robot's centre, m.
    pub fn positions(&self) -> &[[f64; 2]] {
        &self.positions
    }

    /// Advances one interval `[t_k, t_{k+1})`. The true cell is the one holding the robot's
    /// centre at `t_k`; the bit is whether its disc overlapped another's at any sub-step of
    /// the interval.
    pub fn step(&mut self) -> TickTruth<'_> {
        self.step_acting(&[])
    }

    /// [`Self::step`] with robot `i`'s heading change replaced by `actions[i]` where there
    /// is one: [`Action::Stay`] stops it for the interval (others may still push it),
    /// [`Action::Heading`] sets its heading. The random heading is drawn in any case, so a
    /// robot's random numbers do not depend on what any robot did.
    pub fn step_acting(&mut self, actions: &[Action]) -> TickTruth<'_> {
        self.tick += 1;
        for i in 0..self.positions.len() {
            let [x, y] = self.positions[i];
            self.cells[i] = self.track.cell_of(x, y) as u16;
            self.headings[i] = self.draw_heading(i);
            self.stopped[i] = false;
            match actions.get(i) {
                Some(Action::Stay) => self.stopped[i] = true,
                Some(Action::Heading(h)) => self.headings[i] = f64::from(*h),
                _ => {}
            }
            self.collided[i] = false;
        }
        let step = self.walk.speed * self.walk.substep;
        for _ in 0..self.substeps {
            for i in 0..self.positions.len() {
                if self.stopped[i] {
                    continue;
                }
                let h = self.headings[i];
                self.positions[i][0] += step * h.cos();
                self.positions[i][1] += step * h.sin();
                self.reflect(i);
            }
            self.grid
                .pairs(&self.regions, &self.positions, &mut self.pairs);
            let pairs = std::mem::take(&mut self.pairs);
            for &(i, j) in &pairs {
                let (i, j) = (i as usize, j as usize);
                self.collided[i] = true;
                self.collided[j] = true;
                self.back_off(i, j);
                self.reflect(i);
                self.reflect(j);
                self.headings[i] = self.draw_heading(i);
                self.headings[j] = self.draw_heading(j);
            }
            self.pairs = pairs;
        }
        TickTruth {
            tick: self.tick,
            cells: &self.cells,
            collided: &self.collided,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::Overrides;

    fn scenario(name: &str) -> Scenario {
        Scenario::load_uncalibrated(name, Overrides::default()).unwrap()
    }

    #[test]
    fn a_robot_told_to_stop_stays_put_unless_another_pushes_it_and_a_heading_is_followed() {
        let s = scenario("track4");
        let mut w = WalkWorld::new(&s, 3);
        w.step();
        let before = w.positions().to_vec();
        let stay = vec![Action::Stay; w.robots()];
        let collided = w.step_acting(&stay).collided.to_vec();
        for (i, (a, b)) in before.iter().zip(w.positions()).enumerate() {
            if !collided[i] {
                assert_eq!(a, b, "robot {i} moved while stopped");
            }
        }
        // Heading 0 (+x) for robot 0, everyone else stopped: it drives along x (walls
        // reflect x only), so unless another robot pushes it its y stays and its x moves.
        let mut actions = stay.clone();
        actions[0] = Action::Heading(0.0);
        let [x0, y0] = w.positions()[0];
        let truth = w.step_acting(&actions);
        if !truth.collided[0] {
            let [x1, y1] = w.positions()[0];
            assert_eq!(y1, y0, "heading 0 keeps y");
            assert_ne!(x1, x0, "heading 0 moves x");
        }
    }

    #[test]
    fn same_seed_gives_the_same_walk() {
        let s = scenario("track4");
        let run = |seed| {
            let mut w = WalkWorld::new(&s, seed);
            (0..50)
                .map(|_| {
                    let t = w.step();
                    (t.cells.to_vec(), t.collided.to_vec())
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(4), run(4));
        assert_ne!(run(4), run(5));
    }

    #[test]
    fn robots_stay_in_the_free_space_of_the_track() {
        let s = scenario("track4");
        let Geometry::LoopTrack(track) = s.geometry else {
            unreachable!()
        };
        let r = s.model.radius;
        let mut w = WalkWorld::new(&s, 9);
        for _ in 0..300 {
            w.step();
            for &[x, y] in w.positions() {
                assert!(x >= r - 1e-9 && x <= track.width - r + 1e-9, "x {x}");
                assert!(y >= r - 1e-9 && y <= track.height - r + 1e-9, "y {y}");
                assert!(!w.inside_block(x, y), "({x}, {y}) inside the block");
            }
        }
    }

    #[test]
    fn traversing_robots_circulate_anticlockwise() {
        let s = scenario("track4");
        let mut w = WalkWorld::new(&s, 2);
        let mut forward = 0;
        let mut backward = 0;
        let mut last = w.step().cells.to_vec();
        for _ in 0..600 {
            let now = w.step().cells.to_vec();
            for (a, b) in last.iter().zip(&now) {
                if (a + 1) % 4 == *b {
                    forward += 1;
                } else if (b + 1) % 4 == *a {
                    backward += 1;
                }
            }
            last = now;
        }
        assert!(
            forward > 2 * backward.max(1),
            "forward {forward} backward {backward}"
        );
    }
}
