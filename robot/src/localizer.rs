//! A robot's whole localization: the mean-field collision model that turns a bit into a
//! likelihood, and the filter that accumulates them. Input: the robot's own `(tick, bit)`
//! pairs, nothing else.

use nalgebra::DVector;
use swarm_config::Model;

use crate::filter::ForwardFilter;

/// The robot's emission model `Prob(gamma(k) = 1 | q(k) = j)`. Tracks the swarm's expected
/// occupancy `mu(k) = P^(k-1) mu_bar` and gives the mean-field
/// `phi_j(k) = 1 - exp(-mu_j(k) N A / |D_j|)`, or the calibrated per-cell rate when the
/// scenario's model is calibrated.
#[derive(Debug, Clone)]
pub struct EmissionModel {
    model: Model,
    occupancy: DVector<f64>,
    scratch: DVector<f64>,
    /// Tick whose occupancy `occupancy` holds.
    tick: u32,
    collision: DVector<f64>,
}

impl EmissionModel {
    pub fn new(model: &Model) -> Self {
        let occupancy = model.initial_vector();
        Self {
            collision: model.collision_probability(&occupancy),
            scratch: occupancy.clone(),
            occupancy,
            model: model.clone(),
            tick: 1,
        }
    }

    /// Moves the occupancy forward to `tick` (never backward).
    pub fn advance_to(&mut self, tick: u32) {
        let changed = self.tick < tick;
        while self.tick < tick {
            self.model
                .transition_matrix()
                .mul_to(&self.occupancy, &mut self.scratch);
            std::mem::swap(&mut self.occupancy, &mut self.scratch);
            self.tick += 1;
        }
        if changed {
            self.collision = self.model.collision_probability(&self.occupancy);
        }
    }

    /// `mu(k)` at the current tick.
    pub fn occupancy(&self) -> &DVector<f64> {
        &self.occupancy
    }

    /// `phi(k)` at the current tick.
    pub fn collision_probability(&self) -> &DVector<f64> {
        &self.collision
    }

    /// `G_gamma(k)`: `phi(k)` for a collision, `1 - phi(k)` otherwise.
    pub fn likelihood(&self, collided: bool, out: &mut DVector<f64>) {
        if collided {
            out.copy_from(&self.collision);
        } else {
            out.iter_mut()
                .zip(self.collision.iter())
                .for_each(|(o, phi)| *o = 1.0 - phi);
        }
    }
}

/// What a robot reports after a tick.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    pub tick: u32,
    /// PMAP cell.
    pub cell: usize,
    /// Entropy of the posterior in nats.
    pub entropy: f64,
    /// Ticks before this one that never arrived and were predicted through.
    pub gap: u32,
}

/// One robot's localizer: feed it `(tick, collided)` in increasing tick order.
#[derive(Debug, Clone)]
pub struct Localizer {
    emission: EmissionModel,
    filter: ForwardFilter,
    likelihood: DVector<f64>,
    /// Last tick processed (0 before the first).
    last_tick: u32,
}

impl Localizer {
    /// A localizer starting before tick 1, from `mu_bar`.
    pub fn new(model: &Model) -> Self {
        Self::joining_at(model, 1)
    }

    /// A localizer that joins a run at `tick` (a restarted robot): its prior is the
    /// prediction alone, `P^(tick-1) mu_bar`.
    pub fn joining_at(model: &Model, tick: u32) -> Self {
        let mut emission = EmissionModel::new(model);
        emission.advance_to(tick.max(1));
        Self {
            filter: ForwardFilter::new(
                model.transition_matrix().clone(),
                emission.occupancy().clone(),
            ),
            emission,
            likelihood: DVector::zeros(model.cells()),
            last_tick: tick.max(1) - 1,
        }
    }

    /// Processes the bit of `tick`. Ticks between the last one and this one are predicted
    /// through (no observation) and counted in the returned `gap`. A tick at or before the
    /// last one is a duplicate and returns `None`.
    pub fn observe(&mut self, tick: u32, collided: bool) -> Option<Estimate> {
        if tick <= self.last_tick {
            return None;
        }
        let gap = tick - self.last_tick - 1;
        for _ in 0..gap {
            self.filter.skip();
        }
        self.emission.advance_to(tick);
        self.emission.likelihood(collided, &mut self.likelihood);
        self.filter.observe(&self.likelihood);
        self.last_tick = tick;
        let (cell, entropy) = self.filter.estimate_and_entropy();
        Some(Estimate {
            tick,
            cell,
            entropy,
            gap,
        })
    }

    pub fn posterior(&self) -> &DVector<f64> {
        self.filter.posterior()
    }

    pub fn last_tick(&self) -> u32 {
        self.last_tick
    }
}

/// The filters of a whole swarm in one process (in-process mode): one emission model per
/// tick serves every robot, since it depends only on the tick. Each filter still sees only
/// its own robot's bit, and the numbers are exactly those of [`Localizer`].
#[derive(Debug, Clone)]
pub struct SwarmFilters {
    emission: EmissionModel,
    filters: Vec<ForwardFilter>,
    given_collision: DVector<f64>,
    given_none: DVector<f64>,
    last_tick: u32,
}

impl SwarmFilters {
    pub fn new(model: &Model) -> Self {
        let emission = EmissionModel::new(model);
        let filter = ForwardFilter::new(
            model.transition_matrix().clone(),
            emission.occupancy().clone(),
        );
        Self {
            filters: vec![filter; model.robots],
            given_collision: DVector::zeros(model.cells()),
            given_none: DVector::zeros(model.cells()),
            emission,
            last_tick: 0,
        }
    }

    /// Processes tick `tick` (the next one) with every robot's own bit; `estimate(robot,
    /// estimate, posterior)` receives the results in robot order.
    pub fn observe(
        &mut self,
        tick: u32,
        bits: &[bool],
        mut estimate: impl FnMut(usize, Estimate, &DVector<f64>),
    ) {
        assert_eq!(tick, self.last_tick + 1, "in-process ticks come in order");
        self.emission.advance_to(tick);
        self.emission.likelihood(true, &mut self.given_collision);
        self.emission.likelihood(false, &mut self.given_none);
        for (robot, (filter, bit)) in self.filters.iter_mut().zip(bits).enumerate() {
            filter.observe(if *bit {
                &self.given_collision
            } else {
                &self.given_none
            });
            let (cell, entropy) = filter.estimate_and_entropy();
            estimate(
                robot,
                Estimate {
                    tick,
                    cell,
                    entropy,
                    gap: 0,
                },
                filter.posterior(),
            );
        }
        self.last_tick = tick;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two cells, `P = [[0.9, 0.2], [0.1, 0.8]]`, `mu_bar = (0.5, 0.5)`, areas 1 and 2 m²,
    /// N = 10, r = 0.05 m, so `A = pi (0.1)^2` and `N A = 0.1 pi`.
    fn two_cell() -> Model {
        Model::new(
            vec![vec![0.9, 0.2], vec![0.1, 0.8]],
            vec![0.5, 0.5],
            vec![1.0, 2.0],
            10,
            0.05,
            false,
        )
    }

    #[test]
    fn filter_matches_a_hand_computed_two_cell_case_over_three_ticks() {
        // Worked by hand (A = 0.0314159), bits 1, 0, 1:
        // k=1: mu = (0.5, 0.5)      phi = 1 - exp(-N A mu_j / |D_j|) = (0.145364, 0.075535)
        //      delta_1 ∝ (0.5 * 0.145364, 0.5 * 0.075535) = (0.072682, 0.037767)
        //              = (0.658057, 0.341943)
        // k=2: mu = P mu = (0.55, 0.45)                  phi = (0.158684, 0.068245)
        //      pred = P delta_1 = (0.660640, 0.339360)
        //      delta_2 ∝ pred .* (1 - phi) = (0.555807, 0.316200) = (0.637388, 0.362612)
        // k=3: mu = (0.585, 0.415)                        phi = (0.167884, 0.063109)
        //      pred = P delta_2 = (0.646172, 0.353828)
        //      delta_3 ∝ pred .* phi = (0.108482, 0.022330) = (0.829299, 0.170701)
        let mut loc = Localizer::new(&two_cell());
        let expected = [
            (true, [0.658057, 0.341943]),
            (false, [0.637388, 0.362612]),
            (true, [0.829299, 0.170701]),
        ];
        for (k, (bit, delta)) in expected.iter().enumerate() {
            let est = loc.observe(k as u32 + 1, *bit).unwrap();
            let post = loc.posterior();
            for j in 0..2 {
                assert!(
                    (post[j] - delta[j]).abs() < 1e-6,
                    "tick {}: delta({j}) = {} expected {}",
                    k + 1,
                    post[j],
                    delta[j]
                );
            }
            assert_eq!(est.cell, 0);
            let h = -(delta[0] * f64::ln(delta[0]) + delta[1] * f64::ln(delta[1]));
            assert!((est.entropy - h).abs() < 1e-5);
        }
    }

    #[test]
    fn hundred_thousand_ticks_stay_finite_normalised_and_in_entropy_bounds() {
        let model = Model::new(
            vec![
                vec![1.0, 0.0, 0.0],
                vec![0.0, 1.0, 0.0],
                vec![0.0, 0.0, 1.0],
            ],
            vec![0.2, 0.3, 0.5],
            vec![0.01, 0.02, 0.5],
            40,
            0.02,
            false,
        );
        let mut loc = Localizer::new(&model);
        let max_entropy = (model.cells() as f64).ln();
        let mut state = 99u64;
        for k in 1..=100_000u32 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let est = loc.observe(k, state % 3 == 0).unwrap();
            let post = loc.posterior();
            let sum: f64 = post.iter().sum();
            assert!(post.iter().all(|p| p.is_finite() && *p >= 0.0), "tick {k}");
            assert!((sum - 1.0).abs() < 1e-9, "tick {k}: sum {sum}");
            assert!(est.entropy >= 0.0 && est.entropy <= max_entropy + 1e-12);
        }
    }

    #[test]
    fn missing_ticks_are_predicted_through_and_counted() {
        let model = two_cell();
        let mut with_gap = Localizer::new(&model);
        with_gap.observe(1, true);
        let est = with_gap.observe(4, false).unwrap();
        assert_eq!(est.gap, 2);
        assert_eq!(with_gap.observe(4, false), None, "duplicate tick ignored");

        // The same as skipping the filter by hand for ticks 2 and 3.
        let mut emission = EmissionModel::new(&model);
        let mut filter =
            ForwardFilter::new(model.transition_matrix().clone(), model.initial_vector());
        let mut g = DVector::zeros(2);
        emission.likelihood(true, &mut g);
        filter.observe(&g);
        filter.skip();
        filter.skip();
        emission.advance_to(4);
        emission.likelihood(false, &mut g);
        filter.observe(&g);
        assert_eq!(filter.posterior(), with_gap.posterior());
    }

    #[test]
    fn swarm_filters_give_exactly_the_estimates_of_separate_localizers() {
        let model = Model::new(
            vec![
                vec![0.9, 0.2, 0.0],
                vec![0.1, 0.7, 0.3],
                vec![0.0, 0.1, 0.7],
            ],
            vec![0.2, 0.5, 0.3],
            vec![1.0, 2.0, 0.5],
            3,
            0.05,
            false,
        );
        let mut swarm = SwarmFilters::new(&model);
        let mut alone: Vec<Localizer> = (0..3).map(|_| Localizer::new(&model)).collect();
        for tick in 1..=200u32 {
            let bits: Vec<bool> = (0..3).map(|r| (tick * 7 + r * 3) % 5 == 0).collect();
            swarm.observe(tick, &bits, |robot, est, posterior| {
                assert_eq!(Some(est), alone[robot].observe(tick, bits[robot]));
                assert_eq!(posterior, alone[robot].posterior());
            });
        }
    }

    #[test]
    fn a_robot_joining_late_starts_from_the_prediction_alone() {
        let model = two_cell();
        let loc = Localizer::joining_at(&model, 3);
        assert_eq!(loc.last_tick(), 2);
        let p = model.transition_matrix();
        let expected = p * p * model.initial_vector();
        assert!((loc.posterior() - expected).amax() < 1e-15);
    }
}
