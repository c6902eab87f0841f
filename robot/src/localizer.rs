//! A robot's whole localization: the mean-field collision model that turns a bit into a
//! likelihood, and the filter that accumulates them. Input: the robot's own `(tick, bit)`
//! pairs, nothing else.

use nalgebra::DVector;
use swarm_config::{Action, Estimator, Model};

use crate::control::{PendingActions, RobotController};
use crate::count_aware::{CountAwareFilter, CountModel};
use crate::emission::EmissionModel;
use crate::filter::{
    ForwardFilter, SparseTransition, argmax_lowest, entropy, estimate_and_entropy, forward_step,
};
use crate::fixed_lag::FixedLag;

/// What a robot reports after a tick.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// Tick whose bit produced this estimate (when it is published).
    pub tick: u32,
    /// Tick the estimate is about: `tick` for the forward and count-aware estimators,
    /// `tick - L` for `fixed-lag:L`; 0 while a lagged estimator has not seen `L + 1` ticks.
    pub about: u32,
    /// PMAP cell.
    pub cell: usize,
    /// Entropy of the posterior in nats.
    pub entropy: f64,
    /// Ticks before this one that never arrived and were predicted through.
    pub gap: u32,
    /// What the robot asks the world to do with it ([`Action::Default`] for a robot that
    /// does not act).
    pub action: Action,
}

/// The estimator behind a [`Localizer`].
#[derive(Debug, Clone)]
enum Core {
    Forward(ForwardFilter),
    FixedLag(ForwardFilter, Box<FixedLag>),
    CountAware(Box<CountAwareFilter>),
}

/// One robot's localizer: feed it `(tick, collided)` in increasing tick order.
#[derive(Debug, Clone)]
pub struct Localizer {
    emission: EmissionModel,
    core: Core,
    likelihood: DVector<f64>,
    /// All ones: the likelihood of a tick that never arrived.
    no_observation: DVector<f64>,
    /// Last tick processed (0 before the first).
    last_tick: u32,
    /// Tick the current posterior is about (0: none yet).
    about: u32,
    /// A robot that acts: its controller and the actions on their way to the wheels.
    acting: Option<(RobotController, PendingActions)>,
}

impl Localizer {
    /// A localizer starting before tick 1, from `mu_bar`.
    pub fn new(model: &Model, estimator: Estimator) -> Self {
        Self::joining_at(model, estimator, 1)
    }

    /// A localizer that joins a run at `tick` (a restarted robot): its prior is the
    /// prediction alone, `P^(tick-1) mu_bar`.
    ///
    /// # Panics
    /// For `count-aware` on a model without cell sizes, which scenario validation rejects.
    pub fn joining_at(model: &Model, estimator: Estimator, tick: u32) -> Self {
        let mut emission = EmissionModel::new(model);
        emission.advance_to(tick.max(1));
        let prior = emission.occupancy().clone();
        let forward = || ForwardFilter::new(model.transition_matrix().clone(), prior.clone());
        let core = match estimator {
            Estimator::Forward => Core::Forward(forward()),
            Estimator::FixedLag(lag) => {
                let sparse = SparseTransition::new(model.transition_matrix());
                Core::FixedLag(
                    forward(),
                    Box::new(FixedLag::new(lag, &sparse, model.cells())),
                )
            }
            Estimator::CountAware => {
                let counts = CountModel::exact(model)
                    .expect("count-aware is validated to have rectangle cells");
                Core::CountAware(Box::new(CountAwareFilter::new(counts, model, &prior)))
            }
        };
        Self {
            emission,
            core,
            likelihood: DVector::zeros(model.cells()),
            no_observation: DVector::from_element(model.cells(), 1.0),
            last_tick: tick.max(1) - 1,
            about: 0,
            acting: None,
        }
    }

    /// Robot `robot` of a run whose robots act (`model.control` with controller `home`):
    /// the localizer decides an action after every tick, and its prediction follows the
    /// action it chose (stay: the posterior itself; move: `P` times it). Without such
    /// control, the localizer unchanged.
    ///
    /// # Panics
    /// For an estimator other than `forward`, which scenario validation rejects.
    pub fn acting_as(mut self, model: &Model, robot: usize) -> Self {
        if let Some(control) = model.control.as_ref().filter(|c| c.controller.robots_act()) {
            assert!(
                matches!(self.core, Core::Forward(_)),
                "robots act on the forward filter"
            );
            self.acting = Some((
                RobotController::of(control, robot, robot),
                PendingActions::new(control.actuation_delay),
            ));
        }
        self
    }

    /// Processes the bit of `tick`. Ticks between the last one and this one are predicted
    /// through (no observation) and counted in the returned `gap`. A tick at or before the
    /// last one is a duplicate and returns `None`.
    pub fn observe(&mut self, tick: u32, collided: bool) -> Option<Estimate> {
        if tick <= self.last_tick {
            return None;
        }
        let gap = tick - self.last_tick - 1;
        for skipped in self.last_tick + 1..tick {
            match &mut self.core {
                Core::Forward(f) => match &mut self.acting {
                    None => f.skip(),
                    // A tick never answered carries no action: the world applies the default.
                    Some((_, pending)) => {
                        f.update_without_observation();
                        pending.record(skipped, Action::Default);
                        f.predict(pending.applying_after(skipped).stays());
                    }
                },
                Core::FixedLag(f, lag) => {
                    f.skip();
                    let l = lag.lag();
                    self.about = lag
                        .push(f.posterior(), &self.no_observation)
                        .map_or(0, |_| skipped - l);
                }
                Core::CountAware(f) => f.skip(),
            }
        }
        self.emission.advance_to(tick);
        let mut action = Action::Default;
        let (cell, entropy) = match &mut self.core {
            Core::Forward(f) => {
                self.emission.likelihood(collided, &mut self.likelihood);
                match &mut self.acting {
                    None => f.observe(&self.likelihood),
                    Some((controller, pending)) => {
                        f.update(&self.likelihood);
                        action = controller.decide(tick, f.posterior().as_slice());
                        pending.record(tick, action);
                        f.predict(pending.applying_after(tick).stays());
                    }
                }
                self.about = tick;
                f.estimate_and_entropy()
            }
            Core::FixedLag(f, lag) => {
                self.emission.likelihood(collided, &mut self.likelihood);
                f.observe(&self.likelihood);
                let l = lag.lag();
                match lag.push(f.posterior(), &self.likelihood) {
                    Some(smoothed) => {
                        self.about = tick - l;
                        (
                            argmax_lowest(smoothed.as_slice()),
                            entropy(smoothed.as_slice()),
                        )
                    }
                    None => {
                        self.about = 0;
                        f.estimate_and_entropy()
                    }
                }
            }
            Core::CountAware(f) => {
                f.observe(collided);
                self.about = tick;
                f.estimate_and_entropy()
            }
        };
        self.last_tick = tick;
        Some(Estimate {
            tick,
            about: self.about,
            cell,
            entropy,
            gap,
            action,
        })
    }

    /// The posterior the last estimate is about (while a lagged estimator warms up, the
    /// filtered one of the last tick).
    pub fn posterior(&self) -> &DVector<f64> {
        match &self.core {
            Core::Forward(f) => f.posterior(),
            Core::FixedLag(f, lag) => lag.smoothed().unwrap_or(f.posterior()),
            Core::CountAware(f) => f.posterior(),
        }
    }

    /// The last tick it has processed.
    pub fn last_tick(&self) -> u32 {
        self.last_tick
    }
}

/// The filters of a whole swarm in one process (in-process mode). Each filter still sees
/// only its own robot's bit, and the numbers are exactly those of [`Localizer`]. For the
/// forward filter one emission model per tick serves every robot, since it depends only
/// on the tick.
#[derive(Debug, Clone)]
pub enum SwarmFilters {
    /// Forward filters sharing one transition and emission.
    Shared(Box<SharedForward>),
    /// One estimator per robot.
    Separate(Vec<Localizer>),
}

/// Forward filters sharing one emission model and one transition matrix, their states
/// side by side: robot `r`'s posterior is `posteriors[r * cells..(r + 1) * cells]`, and
/// likewise its prediction. Same arithmetic as one [`ForwardFilter`] per robot
/// ([`forward_step`]), with the swarm's state in two contiguous arrays.
#[derive(Debug, Clone)]
pub struct SharedForward {
    emission: EmissionModel,
    transition: SparseTransition,
    cells: usize,
    posteriors: Vec<f64>,
    predictions: Vec<f64>,
    given_collision: DVector<f64>,
    given_none: DVector<f64>,
    last_tick: u32,
}

impl SwarmFilters {
    /// Forward filters for every robot of `model`.
    pub fn new(model: &Model, estimator: Estimator) -> Self {
        if model.robots_act() {
            let acting = (0..model.robots)
                .map(|r| Localizer::new(model, estimator).acting_as(model, r))
                .collect();
            return Self::Separate(acting);
        }
        if estimator != Estimator::Forward {
            let one = Localizer::new(model, estimator);
            return Self::Separate(vec![one; model.robots]);
        }
        let emission = EmissionModel::new(model);
        let cells = model.cells();
        let initial = emission.occupancy().as_slice().repeat(model.robots);
        Self::Shared(Box::new(SharedForward {
            transition: SparseTransition::new(model.transition_matrix()),
            cells,
            posteriors: initial.clone(),
            predictions: initial,
            given_collision: DVector::zeros(model.cells()),
            given_none: DVector::zeros(model.cells()),
            emission,
            last_tick: 0,
        }))
    }

    /// Robot `robot`'s posterior after the last tick.
    pub fn posterior(&self, robot: usize) -> &[f64] {
        match self {
            Self::Shared(shared) => {
                &shared.posteriors[robot * shared.cells..(robot + 1) * shared.cells]
            }
            Self::Separate(localizers) => localizers[robot].posterior().as_slice(),
        }
    }

    /// Processes tick `tick` (the next one) with every robot's own bit; `estimate(robot,
    /// estimate, posterior)` receives the results in robot order.
    pub fn observe(
        &mut self,
        tick: u32,
        bits: &[bool],
        mut estimate: impl FnMut(usize, Estimate, &[f64]),
    ) {
        let shared = match self {
            Self::Shared(shared) => shared,
            Self::Separate(localizers) => {
                for (robot, (loc, bit)) in localizers.iter_mut().zip(bits).enumerate() {
                    let e = loc
                        .observe(tick, *bit)
                        .expect("in-process ticks come in order");
                    estimate(robot, e, loc.posterior().as_slice());
                }
                return;
            }
        };
        assert_eq!(tick, shared.last_tick + 1, "in-process ticks come in order");
        shared.emission.advance_to(tick);
        shared
            .emission
            .likelihood(true, &mut shared.given_collision);
        shared.emission.likelihood(false, &mut shared.given_none);
        let states = shared
            .posteriors
            .chunks_exact_mut(shared.cells)
            .zip(shared.predictions.chunks_exact_mut(shared.cells));
        for (robot, ((posterior, prediction), bit)) in states.zip(bits).enumerate() {
            let likelihood = if *bit {
                &shared.given_collision
            } else {
                &shared.given_none
            };
            forward_step(
                &shared.transition,
                prediction,
                posterior,
                likelihood.as_slice(),
            );
            let (cell, entropy) = estimate_and_entropy(posterior);
            estimate(
                robot,
                Estimate {
                    tick,
                    about: tick,
                    cell,
                    entropy,
                    gap: 0,
                    action: Action::Default,
                },
                posterior,
            );
        }
        shared.last_tick = tick;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{three_cell_ring, two_cell};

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
        let mut loc = Localizer::new(&two_cell(), Estimator::Forward);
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
        let mut loc = Localizer::new(&model, Estimator::Forward);
        let max_entropy = (model.cells() as f64).ln();
        let mut state = 99u64;
        for k in 1..=100_000u32 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let est = loc.observe(k, state.is_multiple_of(3)).unwrap();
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
        let mut with_gap = Localizer::new(&model, Estimator::Forward);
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
        let mut swarm = SwarmFilters::new(&model, Estimator::Forward);
        let mut alone: Vec<Localizer> = (0..3)
            .map(|_| Localizer::new(&model, Estimator::Forward))
            .collect();
        for tick in 1..=200u32 {
            let bits: Vec<bool> = (0..3).map(|r| (tick * 7 + r * 3) % 5 == 0).collect();
            swarm.observe(tick, &bits, |robot, est, posterior| {
                assert_eq!(est.about, tick);
                assert_eq!(Some(est), alone[robot].observe(tick, bits[robot]));
                assert_eq!(posterior, alone[robot].posterior().as_slice());
            });
        }
    }

    #[test]
    fn fixed_lag_zero_equals_the_forward_filter_bit_for_bit() {
        let model = two_cell();
        let mut forward = Localizer::new(&model, Estimator::Forward);
        let mut lag0 = Localizer::new(&model, Estimator::FixedLag(0));
        for tick in 1..=500u32 {
            if tick % 41 == 0 {
                continue;
            }
            let bit = (tick * 7) % 3 == 0;
            assert_eq!(forward.observe(tick, bit), lag0.observe(tick, bit));
            let (a, b) = (forward.posterior(), lag0.posterior());
            assert!(
                a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.to_bits() == y.to_bits())
            );
        }
    }

    #[test]
    fn fixed_lag_equals_the_smoother_over_the_bits_seen_so_far() {
        let model = three_cell_ring();
        let bits: Vec<bool> = (0..60).map(|k| k % 3 == 1 || k % 7 == 0).collect();
        let mut lagged = Localizer::new(&model, Estimator::FixedLag(4));
        for (k, bit) in bits.iter().enumerate() {
            let tick = k as u32 + 1;
            let est = lagged.observe(tick, *bit).unwrap();
            if tick <= 4 {
                assert_eq!(est.about, 0, "warming up at tick {tick}");
                continue;
            }
            assert_eq!(est.about, tick - 4);
            let smoothed = crate::smooth(&model, &bits[..=k]);
            let expected = &smoothed[est.about as usize - 1];
            assert!(
                (lagged.posterior() - expected).amax() < 1e-12,
                "tick {tick}: {} vs {expected}",
                lagged.posterior()
            );
            assert_eq!(est.cell, argmax_lowest(expected.as_slice()));
        }
    }

    #[test]
    fn count_aware_runs_in_a_localizer_and_stays_normalised() {
        let model = two_cell().with_cell_sizes(vec![[1.0, 1.0], [2.0, 1.0]]);
        let mut loc = Localizer::new(&model, Estimator::CountAware);
        for tick in 1..=1_000u32 {
            let est = loc.observe(tick, tick % 9 == 0).unwrap();
            assert_eq!(est.about, tick);
            assert!((loc.posterior().sum() - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn an_acting_robot_predicts_with_the_action_it_chose() {
        // Two cells, robot 0 aims at cell 0, stays while argmax = 0, delay 0: after tick 1
        // (bit 1) its posterior is (0.658057, 0.341943), argmax 0, so it stays and its
        // prediction for tick 2 is that posterior itself, not P times it (0.660640, ...).
        let mut model = two_cell();
        model.control = Some(swarm_config::Control {
            controller: swarm_config::Controller::Home,
            targets: vec![0; 10],
            targets_rule: "list".into(),
            stay: swarm_config::StayRule::Argmax,
            actuation_delay: 0,
            occupancy: swarm_config::Occupancy::OpenLoop,
            controlled: None,
            spread: None,
        });
        let mut acting = Localizer::new(&model, Estimator::Forward).acting_as(&model, 0);
        let first = acting.observe(1, true).unwrap();
        assert_eq!(first.action, Action::Stay);
        let delta_1 = acting.posterior().clone();
        // Tick 2, bit 0: delta_2 ∝ delta_1 .* (1 - phi(2)), phi(2) from mu(2) = P mu_bar.
        let mut emission = EmissionModel::new(&model);
        emission.advance_to(2);
        let mut g = DVector::zeros(2);
        emission.likelihood(false, &mut g);
        let expected = delta_1.component_mul(&g);
        let expected = &expected / expected.sum();
        let second = acting.observe(2, false).unwrap();
        assert!((acting.posterior() - &expected).amax() < 1e-15);
        // A robot that does not act moves by P and ends elsewhere.
        let mut passive = Localizer::new(&model, Estimator::Forward);
        passive.observe(1, true);
        let passive_second = passive.observe(2, false).unwrap();
        assert_eq!(passive_second.action, Action::Default);
        assert!((passive.posterior() - &expected).amax() > 1e-3);
        assert_eq!(second.cell, 0);
        // With delay 1 the first move is the default whatever the robot chose.
        model.control.as_mut().unwrap().actuation_delay = 1;
        let mut delayed = Localizer::new(&model, Estimator::Forward).acting_as(&model, 0);
        delayed.observe(1, true);
        delayed.observe(2, false);
        assert!((delayed.posterior() - passive.posterior()).amax() < 1e-15);
    }

    #[test]
    fn a_robot_joining_late_starts_from_the_prediction_alone() {
        let model = two_cell();
        let loc = Localizer::joining_at(&model, Estimator::Forward, 3);
        assert_eq!(loc.last_tick(), 2);
        let p = model.transition_matrix();
        let expected = p * p * model.initial_vector();
        assert!((loc.posterior() - expected).amax() < 1e-15);
    }
}
