//! The paper's section III world: robots jump between cells by the Markov chain `P` and are
//! dropped uniformly inside their cell every tick.

use rand::RngExt;
use rand::SeedableRng;
use rand::distr::Distribution;
use rand::distr::weighted::WeightedIndex;
use rand_chacha::ChaCha8Rng;
use swarm_config::{Action, Scenario};

use crate::contact::ContactGrid;

/// The truth of one tick: every robot's cell and collision bit.
#[derive(Debug, Clone, Copy)]
pub struct TickTruth<'a> {
    /// The tick, from 1.
    pub tick: u32,
    /// Every robot's true cell.
    pub cells: &'a [u16],
    /// Every robot's bit (after sensor noise).
    pub collided: &'a [bool],
}

/// Markov-jump world. Owns every robot's true cell and position; nothing else in the
/// system ever sees them.
#[derive(Debug, Clone)]
pub struct MarkovWorld {
    rng: ChaCha8Rng,
    /// Column `j` of `P` as a sampling distribution over the next cell.
    next_cell: Vec<WeightedIndex<f64>>,
    first_cell: WeightedIndex<f64>,
    sizes: Vec<(f64, f64)>,
    grid: ContactGrid,
    cells: Vec<u16>,
    positions: Vec<[f64; 2]>,
    collided: Vec<bool>,
    tick: u32,
}

impl MarkovWorld {
    /// A world for `scenario`, seeded: the same seed gives the same cells and bits.
    pub fn new(scenario: &Scenario, seed: u64) -> Self {
        let model = &scenario.model;
        let m = model.cells();
        let p = model.transition_matrix();
        let next_cell = (0..m)
            .map(|j| {
                WeightedIndex::new(p.column(j).iter().copied())
                    .expect("validated column of P is a distribution")
            })
            .collect();
        let first_cell = WeightedIndex::new(model.initial.iter().copied())
            .expect("validated initial distribution");
        let sizes: Vec<(f64, f64)> = (0..m).map(|j| scenario.geometry.cell_size(j)).collect();
        let n = model.robots;
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            next_cell,
            first_cell,
            grid: ContactGrid::new(&sizes, 2.0 * model.radius),
            sizes,
            cells: vec![0; n],
            positions: vec![[0.0; 2]; n],
            collided: vec![false; n],
            tick: 0,
        }
    }

    /// `N`.
    pub fn robots(&self) -> usize {
        self.cells.len()
    }

    /// Advances one tick: jump (draw the first cell from `mu_bar` on tick 1), drop every
    /// robot uniformly in its cell, then record who overlaps someone in the same cell.
    pub fn step(&mut self) -> TickTruth<'_> {
        self.step_acting(&[])
    }

    /// [`Self::step`] with robot `i`'s move replaced by `actions[i]` where there is one:
    /// [`Action::Stay`] keeps it in its cell (its column of `P` is the identity for this
    /// move). The jump is drawn in any case, so a robot's random numbers do not depend on
    /// what any robot did: runs with different controllers share them.
    pub fn step_acting(&mut self, actions: &[Action]) -> TickTruth<'_> {
        self.tick += 1;
        for i in 0..self.cells.len() {
            let cell = if self.tick == 1 {
                self.first_cell.sample(&mut self.rng)
            } else {
                let jump = self.next_cell[self.cells[i] as usize].sample(&mut self.rng);
                match actions.get(i) {
                    Some(Action::Stay) => self.cells[i] as usize,
                    _ => jump,
                }
            };
            self.cells[i] = cell as u16;
            let (w, h) = self.sizes[cell];
            self.positions[i] = [self.rng.random::<f64>() * w, self.rng.random::<f64>() * h];
        }
        self.grid
            .detect(&self.cells, &self.positions, &mut self.collided);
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

    fn ring10() -> Scenario {
        Scenario::load("ring10", Overrides::default()).unwrap()
    }

    fn run(seed: u64, ticks: usize) -> Vec<(Vec<u16>, Vec<bool>)> {
        let mut world = MarkovWorld::new(&ring10(), seed);
        (0..ticks)
            .map(|_| {
                let t = world.step();
                (t.cells.to_vec(), t.collided.to_vec())
            })
            .collect()
    }

    #[test]
    fn same_seed_gives_the_same_cells_and_bits() {
        assert_eq!(run(7, 50), run(7, 50));
        assert_ne!(run(7, 50), run(8, 50));
    }

    #[test]
    fn robots_that_stay_keep_their_cell_and_the_others_draw_the_same_numbers() {
        let scenario = ring10();
        let mut acting = MarkovWorld::new(&scenario, 5);
        let mut free = MarkovWorld::new(&scenario, 5);
        acting.step();
        free.step();
        for _ in 0..50 {
            let before = acting.step().cells.to_vec();
            let mut stay = vec![Action::Default; 45];
            stay[..10].fill(Action::Stay);
            let after = acting.step_acting(&stay).cells.to_vec();
            assert_eq!(after[..10], before[..10], "staying robots keep their cell");
            free.step();
            let free_cells = free.step().cells.to_vec();
            // Robot 10 and up never stayed: with the same draws they are where the
            // open-loop world puts them.
            assert_eq!(after[10..], free_cells[10..]);
        }
    }

    #[test]
    fn robots_only_move_forward_on_the_congestion_ring() {
        let trace = run(3, 100);
        for pair in trace.windows(2) {
            for (a, b) in pair[0].0.iter().zip(&pair[1].0) {
                assert!(b == a || *b == (a + 1) % 10, "jump {a} -> {b}");
            }
        }
    }

    #[test]
    fn collision_rate_matches_the_mean_field_model_in_the_stationary_ring() {
        // ring10 starts stationary, so the occupancy stays mu_bar; compare the collision
        // frequency per cell with the Poisson model counting N-1 other robots.
        let scenario = ring10();
        let model = &scenario.model;
        let mut world = MarkovWorld::new(&scenario, 11);
        let m = model.cells();
        let (mut hits, mut visits) = (vec![0.0; m], vec![0.0; m]);
        for _ in 0..4000 {
            let t = world.step();
            for (c, hit) in t.cells.iter().zip(t.collided) {
                visits[*c as usize] += 1.0;
                hits[*c as usize] += f64::from(u8::from(*hit));
            }
        }
        let n = model.robots as f64;
        for j in 0..m {
            let others = model.initial[j] * (n - 1.0);
            let density = others / model.areas[j];
            // Walls clip the contact disc, so the measured rate sits somewhat below the
            // unclipped Poisson rate, never above it by more than noise.
            let poisson = 1.0 - (-density * model.contact_area()).exp();
            let rate = hits[j] / visits[j];
            assert!(
                rate < poisson + 0.03,
                "cell {j}: rate {rate} vs model {poisson}"
            );
            assert!(
                rate > 0.5 * poisson,
                "cell {j}: rate {rate} vs model {poisson}"
            );
        }
    }
}
