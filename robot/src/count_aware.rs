//! The count-aware estimator: a forward filter over the pair (cell, number of other robots
//! in that cell).
//!
//! The paper's filter assumes every cell always holds its mean number of robots. Where
//! occupancy persists (with `P = I` the counts never change), a robot's bits say more
//! than "which cell": they say how crowded its own cell really is. Tracking the count as
//! part of the state lets the filter learn that density instead of being confidently
//! wrong when its cell happens to hold more or fewer robots than the mean.

use nalgebra::DVector;
use swarm_config::{Model, overlap};

use crate::filter::{SparseTransition, argmax_lowest, entropy};

/// Smallest prior weight, relative to the largest, that a count keeps; the binomial tails
/// beyond it are dropped and the rest renormalised.
const PRIOR_CUTOFF: f64 = 1e-12;

/// The count hypotheses of every cell: for each, its prior weight and
/// `Prob(bit = 1 | cell, count)`.
#[derive(Debug, Clone, PartialEq)]
pub struct CountModel {
    /// Per cell: `(prior weight, Prob(bit = 1))` for each count hypothesis kept.
    cells: Vec<Vec<(f64, f64)>>,
    /// Per cell: the number of other robots each hypothesis stands for.
    counts: Vec<Vec<f64>>,
}

impl CountModel {
    /// The count model of a rectangle-cell scenario.
    ///
    /// Prior: the other `N - 1` robots are each in cell `j` with probability `mu_bar_j`,
    /// so the count is `Binomial(N - 1, mu_bar_j)` (exact for `P = I` and for a swarm
    /// started at its stationary distribution).
    /// Emission: with `n` others uniform in the cell, a robot at `x` meets none of them
    /// with probability `(1 - c_j(x))^n`, `c_j(x) = |B(x, 2r) ∩ D_j| / |D_j|`; averaged
    /// over the robot's own uniform position, `Prob(contact | j, n) = 1 - E_x[(1 - c_j(x))^n]`.
    /// The contact probability is then read through the robots' assumed sensor noise.
    ///
    /// `None` when the model has no cell sizes (the cells are not rectangles).
    pub fn exact(model: &Model) -> Option<Self> {
        let sizes = model.cell_sizes.as_ref()?;
        let others = model.robots.saturating_sub(1) as u64;
        let contact = 2.0 * model.radius;
        let mut cells = Vec::with_capacity(sizes.len());
        let mut counts = Vec::with_capacity(sizes.len());
        for ([w, h], &mu) in sizes.iter().zip(&model.initial) {
            let shares = overlap::contact_shares(*w, *h, contact);
            let prior = binomial(others, mu);
            counts.push(prior.iter().map(|(n, _)| *n as f64).collect());
            cells.push(
                prior
                    .iter()
                    .map(|&(n, weight)| {
                        let meets_none =
                            shares.iter().map(|c| (1.0 - c).powi(n as i32)).sum::<f64>()
                                / shares.len() as f64;
                        (weight, model.sensor.reading_probability(1.0 - meets_none))
                    })
                    .collect(),
            );
        }
        Some(Self { cells, counts })
    }

    /// One hypothesis per cell with the given `Prob(bit = 1 | cell)`: the count is taken as
    /// known, and the filter reduces to the forward filter with that emission.
    /// `counts[j]` is the count the hypothesis of cell `j` stands for (only reported).
    pub fn point_mass(collision_probability: &DVector<f64>, counts: &[f64]) -> Self {
        Self {
            cells: collision_probability
                .iter()
                .map(|p| vec![(1.0, *p)])
                .collect(),
            counts: counts.iter().map(|n| vec![*n]).collect(),
        }
    }

    /// Number of count hypotheses kept for `cell`.
    pub fn hypotheses(&self, cell: usize) -> usize {
        self.cells[cell].len()
    }
}

/// `(n, Prob(n))` for `n ~ Binomial(trials, p)`, tails below [`PRIOR_CUTOFF`] of the mode
/// dropped and the rest renormalised. Computed in logs, so large `trials` do not overflow.
fn binomial(trials: u64, p: f64) -> Vec<(u64, f64)> {
    if p <= 0.0 {
        return vec![(0, 1.0)];
    }
    if p >= 1.0 {
        return vec![(trials, 1.0)];
    }
    let mut ln_factorial = vec![0.0; trials as usize + 1];
    for k in 1..=trials as usize {
        ln_factorial[k] = ln_factorial[k - 1] + (k as f64).ln();
    }
    let n = trials as usize;
    let ln_pmf: Vec<f64> = (0..=n)
        .map(|k| {
            ln_factorial[n] - ln_factorial[k] - ln_factorial[n - k]
                + k as f64 * p.ln()
                + (n - k) as f64 * (1.0 - p).ln()
        })
        .collect();
    let peak = ln_pmf.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let kept: Vec<(u64, f64)> = ln_pmf
        .iter()
        .enumerate()
        .map(|(k, l)| (k as u64, (l - peak).exp()))
        .filter(|(_, w)| *w >= PRIOR_CUTOFF)
        .collect();
    let total: f64 = kept.iter().map(|(_, w)| w).sum();
    kept.into_iter().map(|(k, w)| (k, w / total)).collect()
}

/// Forward filter over (cell, count).
///
/// Motion: the cell moves by `P`. A robot that stays keeps its count (the persistence the
/// estimator exists for); one that moves meets a fresh count drawn from the new cell's
/// prior. With `P = I` this is exact; elsewhere it is a model, like the mean field.
/// Observation: the belief of each (cell, count) is weighted by `Prob(bit | cell, count)`.
/// Normalised every tick; the cell posterior is the belief summed over counts.
#[derive(Debug, Clone)]
pub struct CountAwareFilter {
    counts: CountModel,
    /// `P(i, i)` per cell: staying keeps the count.
    stay: Vec<f64>,
    /// The off-diagonal entries `(i, j, P(i, j))`: moving draws a fresh count.
    moves: Vec<(usize, usize, f64)>,
    /// Start of each cell's hypotheses in `prediction` / `belief`.
    offsets: Vec<usize>,
    /// The belief predicted for the next tick.
    prediction: Vec<f64>,
    /// The belief after the last tick.
    belief: Vec<f64>,
    /// The belief summed over counts (each cell's mass).
    posterior: DVector<f64>,
    /// Scratch: the mass flowing into each cell from the others.
    inflow: Vec<f64>,
}

impl CountAwareFilter {
    /// A filter whose first prediction is `cells` over cells times each cell's count prior.
    pub fn new(counts: CountModel, model: &Model, cells: &DVector<f64>) -> Self {
        let mut offsets = Vec::with_capacity(counts.cells.len() + 1);
        let mut prediction = Vec::new();
        for (j, hyps) in counts.cells.iter().enumerate() {
            offsets.push(prediction.len());
            prediction.extend(hyps.iter().map(|(w, _)| cells[j] * w));
        }
        offsets.push(prediction.len());
        let m = counts.cells.len();
        let (mut stay, mut moves) = (vec![0.0; m], Vec::new());
        for &(i, j, p) in SparseTransition::new(model.transition_matrix()).entries() {
            if i == j {
                stay[i] = p;
            } else {
                moves.push((i, j, p));
            }
        }
        Self {
            stay,
            moves,
            belief: prediction.clone(),
            prediction,
            offsets,
            posterior: cells.clone(),
            inflow: vec![0.0; m],
            counts,
        }
    }

    /// Folds in one tick's bit and moves the prediction on. An observation no hypothesis
    /// can explain is ignored (the belief is the prediction).
    pub fn observe(&mut self, collided: bool) {
        let mut total = 0.0;
        for (j, hyps) in self.counts.cells.iter().enumerate() {
            let range = self.offsets[j]..self.offsets[j + 1];
            for ((b, pred), (_, p)) in self.belief[range.clone()]
                .iter_mut()
                .zip(&self.prediction[range])
                .zip(hyps)
            {
                *b = pred * if collided { *p } else { 1.0 - p };
                total += *b;
            }
        }
        if total > 0.0 && total.is_finite() {
            self.belief.iter_mut().for_each(|b| *b /= total);
        } else {
            self.belief.copy_from_slice(&self.prediction);
        }
        self.advance();
    }

    /// A tick without observation: the belief is the prediction, which moves on.
    pub fn skip(&mut self) {
        self.belief.copy_from_slice(&self.prediction);
        self.advance();
    }

    fn advance(&mut self) {
        let m = self.counts.cells.len();
        for j in 0..m {
            self.posterior[j] = self.belief[self.offsets[j]..self.offsets[j + 1]]
                .iter()
                .sum();
        }
        self.inflow.fill(0.0);
        for &(i, j, p) in &self.moves {
            self.inflow[i] += p * self.posterior[j];
        }
        let mut total = 0.0;
        for (i, hyps) in self.counts.cells.iter().enumerate() {
            let range = self.offsets[i]..self.offsets[i + 1];
            for ((pred, b), (w, _)) in self.prediction[range.clone()]
                .iter_mut()
                .zip(&self.belief[range])
                .zip(hyps)
            {
                *pred = self.stay[i] * b + self.inflow[i] * w;
                total += *pred;
            }
        }
        self.prediction.iter_mut().for_each(|p| *p /= total);
    }

    /// The cell posterior: the belief summed over counts.
    pub fn posterior(&self) -> &DVector<f64> {
        &self.posterior
    }

    /// PMAP cell and entropy of the cell posterior.
    pub fn estimate_and_entropy(&self) -> (usize, f64) {
        (
            argmax_lowest(self.posterior.as_slice()),
            entropy(self.posterior.as_slice()),
        )
    }

    /// Expected number of other robots in `cell` given the bits so far and that the robot
    /// is in that cell; `None` if the robot cannot be there.
    pub fn expected_count(&self, cell: usize) -> Option<f64> {
        let range = self.offsets[cell]..self.offsets[cell + 1];
        let mass: f64 = self.belief[range.clone()].iter().sum();
        (mass > 0.0).then(|| {
            self.belief[range]
                .iter()
                .zip(&self.counts.counts[cell])
                .map(|(b, n)| b * n)
                .sum::<f64>()
                / mass
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emission::EmissionModel;
    use crate::filter::ForwardFilter;

    #[test]
    fn the_binomial_prior_sums_to_one_with_the_right_mean() {
        let prior = binomial(44, 0.1);
        let total: f64 = prior.iter().map(|(_, w)| w).sum();
        let mean: f64 = prior.iter().map(|(n, w)| *n as f64 * w).sum();
        assert!((total - 1.0).abs() < 1e-12);
        assert!((mean - 4.4).abs() < 1e-9, "{mean}");
        // Exact value: C(44, 4) 0.1^4 0.9^40.
        let p4 = prior.iter().find(|(n, _)| *n == 4).unwrap().1;
        assert!(
            (p4 - 135_751.0 * 1e-4 * 0.9f64.powi(40)).abs() < 1e-12,
            "{p4}"
        );
        // Large swarms keep a narrow band of counts.
        assert!(binomial(100_000, 0.1).len() < 2_000);
    }

    #[test]
    fn with_a_point_mass_count_prior_it_gives_the_forward_filters_estimates() {
        // A moving swarm started at its stationary distribution, so mu(k) and with it the
        // forward filter's emission stay constant.
        let p = vec![
            vec![0.6, 0.0, 0.3],
            vec![0.4, 0.7, 0.0],
            vec![0.0, 0.3, 0.7],
        ];
        let pi = swarm_config::model::stationary_distribution(&p).unwrap();
        let model = Model::new(p, pi, vec![0.5, 1.0, 2.0], 30, 0.05, true);
        let emission = EmissionModel::new(&model);
        let phi = emission.collision_probability().clone();
        let counts: Vec<f64> = model.initial.iter().map(|m| m * 30.0).collect();
        let mut counted = CountAwareFilter::new(
            CountModel::point_mass(&phi, &counts),
            &model,
            &model.initial_vector(),
        );
        let mut forward =
            ForwardFilter::new(model.transition_matrix().clone(), model.initial_vector());
        let mut g = DVector::zeros(3);
        for k in 0..2_000u32 {
            let bit = (k * 2_654_435_761u32).rotate_left(7).is_multiple_of(5);
            emission.likelihood(bit, &mut g);
            forward.observe(&g);
            counted.observe(bit);
            assert_eq!(
                counted.estimate_and_entropy().0,
                forward.estimate(),
                "tick {k}"
            );
            assert!(
                (counted.posterior() - forward.posterior()).amax() < 1e-12,
                "tick {k}"
            );
            if k % 17 == 0 {
                forward.skip();
                counted.skip();
            }
        }
    }

    #[test]
    fn repeated_bits_teach_it_the_density_of_a_static_cell() {
        // One cell: all 44 others are in it. Two equal cells, P = I: a robot that keeps
        // colliding expects many more than the prior's 22 others, one that never does fewer.
        let model = Model::new(vec![vec![1.0]], vec![1.0], vec![0.04], 45, 0.03, false)
            .with_cell_sizes(vec![[0.2, 0.2]]);
        let counts = CountModel::exact(&model).unwrap();
        let filter = CountAwareFilter::new(counts, &model, &model.initial_vector());
        let prior_mean = filter.expected_count(0).unwrap();
        assert!((prior_mean - 44.0).abs() < 1e-6, "{prior_mean}");
        let model = Model::new(
            vec![vec![1.0, 0.0], vec![0.0, 1.0]],
            vec![0.5, 0.5],
            vec![1.0, 1.0],
            45,
            0.03,
            false,
        )
        .with_cell_sizes(vec![[1.0, 1.0], [1.0, 1.0]]);
        let counts = CountModel::exact(&model).unwrap();
        let mut crowded = CountAwareFilter::new(counts.clone(), &model, &model.initial_vector());
        let mut empty = crowded.clone();
        let before = crowded.expected_count(0).unwrap();
        for _ in 0..300 {
            crowded.observe(true);
            empty.observe(false);
        }
        let after = crowded.expected_count(0).unwrap();
        assert!((before - 22.0).abs() < 1e-6, "{before}");
        assert!(empty.expected_count(0).unwrap() < before - 5.0);
        assert!(after > before + 5.0, "expected count {before} -> {after}");
    }
}
