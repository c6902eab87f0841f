//! The paper's Fig. 3 check of the collision model: drop robots uniformly in a square and
//! count how often a robot's disc overlaps another's, against the Poisson prediction.
//!
//! Convention: all `N` robots are dropped at once and every robot is scored, so a robot
//! sees `N - 1` others and the model is `1 - exp(-(N-1) A / |D|)`, `A = pi (2r)^2`.
//! Walls: robot centres are uniform over the whole square and nothing wraps around, so a
//! robot near a wall has part of its contact disc outside the square, where no centre can
//! be. This boundary effect lowers the Monte Carlo rate by about `8 (2r) / (3 pi side)`
//! relative (0.7 % for the paper's setting), below the Monte Carlo noise.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::contact::ContactGrid;

/// Poisson-model probability that a robot among `robots` in a `side x side` square collides.
pub fn poisson_collision_probability(radius: f64, side: f64, robots: usize) -> f64 {
    let contact_area = std::f64::consts::PI * (2.0 * radius).powi(2);
    let others = robots.saturating_sub(1) as f64;
    1.0 - (-others * contact_area / (side * side)).exp()
}

/// Fraction of robots (over `trials` independent drops of `robots` robots) whose disc
/// overlaps another's.
pub fn monte_carlo_collision_probability(
    radius: f64,
    side: f64,
    robots: usize,
    trials: usize,
    seed: u64,
) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut grid = ContactGrid::new(&[(side, side)], 2.0 * radius);
    let regions = vec![0u16; robots];
    let mut positions = vec![[0.0; 2]; robots];
    let mut collided = vec![false; robots];
    let mut hits = 0u64;
    for _ in 0..trials {
        for p in positions.iter_mut() {
            *p = [rng.random::<f64>() * side, rng.random::<f64>() * side];
        }
        grid.detect(&regions, &positions, &mut collided);
        hits += collided.iter().filter(|c| **c).count() as u64;
    }
    hits as f64 / (trials * robots).max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_robots_in_a_big_square_collide_as_often_as_the_contact_area_says() {
        // With one other robot the exact answer is the contact area over the square,
        // less the boundary effect; the Poisson model gives 1 - exp(-A/|D|) ≈ A/|D|.
        let mc = monte_carlo_collision_probability(0.05, 1.0, 2, 200_000, 3);
        let model = poisson_collision_probability(0.05, 1.0, 2);
        assert!((mc - model).abs() < 0.003, "mc {mc} model {model}");
    }

    #[test]
    fn monte_carlo_matches_the_poisson_model_in_a_reduced_fig3() {
        for n in [10, 60, 120] {
            let mc = monte_carlo_collision_probability(0.01, 1.0, n, 1500, n as u64);
            let model = poisson_collision_probability(0.01, 1.0, n);
            assert!((mc - model).abs() < 0.005, "N = {n}: mc {mc} model {model}");
        }
    }
}
