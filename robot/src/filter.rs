//! The HMM forward filter (the paper's Algorithm 1), normalised at every step.

use nalgebra::{DMatrix, DVector};

/// Posterior over cells from a robot's own collision bits.
///
/// Holds the prediction for the next tick, `P delta_k` (or `mu_bar` before the first
/// tick). An observation with likelihood `G_gamma(k)` turns it into
/// `delta_k = (P delta_{k-1}) .* G_gamma(k) / sum(...)`; normalising every step is the
/// scaled forward algorithm, so `alpha` never underflows however long the run.
#[derive(Debug, Clone)]
pub struct ForwardFilter {
    transition: SparseTransition,
    prediction: DVector<f64>,
    posterior: DVector<f64>,
}

/// `P` by columns, non-zero entries only: most motion models move a robot to few cells
/// (two on the congestion ring, one for `P = I`), so the prediction `P delta` costs a few
/// multiplications per cell instead of `M`. Skipping exact zeros changes no result.
#[derive(Debug, Clone)]
pub struct SparseTransition {
    cells: usize,
    /// `(row, column, P[row][column])` in column order.
    entries: Vec<(usize, usize, f64)>,
}

impl SparseTransition {
    /// The non-zero entries of `p`.
    pub fn new(p: &DMatrix<f64>) -> Self {
        let mut entries = Vec::new();
        for j in 0..p.ncols() {
            for i in 0..p.nrows() {
                if p[(i, j)] != 0.0 {
                    entries.push((i, j, p[(i, j)]));
                }
            }
        }
        Self {
            cells: p.nrows(),
            entries,
        }
    }

    /// The transpose `P^T`, for backward passes.
    pub fn transpose(&self) -> Self {
        let mut entries: Vec<(usize, usize, f64)> =
            self.entries.iter().map(|&(i, j, p)| (j, i, p)).collect();
        entries.sort_by_key(|&(i, j, _)| (j, i));
        Self {
            cells: self.cells,
            entries,
        }
    }

    /// `(row, column, P[row][column])` of every non-zero entry, in column order.
    pub fn entries(&self) -> &[(usize, usize, f64)] {
        &self.entries
    }

    /// `out = P x`.
    pub fn apply(&self, x: &DVector<f64>, out: &mut DVector<f64>) {
        self.apply_to_slice(x.as_slice(), out.as_mut_slice());
    }

    /// `out = P x` on plain slices.
    pub fn apply_to_slice(&self, x: &[f64], out: &mut [f64]) {
        debug_assert_eq!(out.len(), self.cells);
        out.fill(0.0);
        for &(i, j, p) in &self.entries {
            out[i] += p * x[j];
        }
    }
}

impl ForwardFilter {
    /// A filter whose first prediction is `initial` (`mu_bar`, or `P^(k-1) mu_bar` for a
    /// robot that joins at tick `k`).
    pub fn new(transition: DMatrix<f64>, initial: DVector<f64>) -> Self {
        Self {
            transition: SparseTransition::new(&transition),
            posterior: initial.clone(),
            prediction: initial,
        }
    }

    /// Folds in one tick's observation given as its likelihood per cell,
    /// `likelihood[j] = Prob(gamma(k) | q(k) = j)`, and moves the prediction on by `P`.
    ///
    /// If no cell can explain the observation (all products zero), the observation is
    /// ignored and the posterior is the prediction: the filter never divides by zero.
    pub fn observe(&mut self, likelihood: &DVector<f64>) {
        forward_step(
            &self.transition,
            self.prediction.as_mut_slice(),
            self.posterior.as_mut_slice(),
            likelihood.as_slice(),
        );
    }

    /// [`Self::estimate`] and [`Self::entropy`] in one pass over the posterior.
    pub fn estimate_and_entropy(&self) -> (usize, f64) {
        estimate_and_entropy(self.posterior.as_slice())
    }

    /// A tick without observation (a message that never came): the posterior is the
    /// prediction, and the prediction moves on by `P`.
    pub fn skip(&mut self) {
        self.posterior.copy_from(&self.prediction);
        self.advance();
    }

    /// [`Self::observe`] without the move: the posterior of this tick only. The
    /// prediction is then made by [`Self::predict`], once the robot knows how it moves.
    pub fn update(&mut self, likelihood: &DVector<f64>) {
        forward_update(
            self.prediction.as_slice(),
            self.posterior.as_mut_slice(),
            likelihood.as_slice(),
        );
    }

    /// [`Self::skip`] without the move.
    pub fn update_without_observation(&mut self) {
        self.posterior.copy_from(&self.prediction);
    }

    /// The prediction for the next tick: `P posterior`, or the posterior itself when the
    /// robot stays.
    pub fn predict(&mut self, stays: bool) {
        predict(
            &self.transition,
            self.posterior.as_slice(),
            self.prediction.as_mut_slice(),
            stays,
        );
    }

    /// `prediction = P posterior`. P is column-stochastic, so the prediction sums to one
    /// up to rounding, and every observation normalises again.
    fn advance(&mut self) {
        self.transition.apply(&self.posterior, &mut self.prediction);
    }

    /// `delta_k`, the posterior after the last tick.
    pub fn posterior(&self) -> &DVector<f64> {
        &self.posterior
    }

    /// PMAP estimate `argmax_j delta_k(j)`; ties go to the lowest cell index.
    pub fn estimate(&self) -> usize {
        argmax_lowest(self.posterior.as_slice())
    }

    /// Entropy `E_k = -sum_j delta_k(j) ln delta_k(j)` in nats (`0 ln 0 = 0`).
    pub fn entropy(&self) -> f64 {
        entropy(self.posterior.as_slice())
    }
}

/// One step of the forward filter on plain slices, the arithmetic of
/// [`ForwardFilter::observe`] (which calls it): `posterior = prediction .* likelihood`,
/// normalised (or the prediction itself if nothing explains the observation), then
/// `prediction = P posterior`. Filters stored side by side share one `transition`.
pub fn forward_step(
    transition: &SparseTransition,
    prediction: &mut [f64],
    posterior: &mut [f64],
    likelihood: &[f64],
) {
    forward_update(prediction, posterior, likelihood);
    predict(transition, posterior, prediction, false);
}

/// The observation half of [`forward_step`]: `posterior = prediction .* likelihood`,
/// normalised, or the prediction itself if nothing explains the observation.
pub fn forward_update(prediction: &[f64], posterior: &mut [f64], likelihood: &[f64]) {
    let mut total = 0.0;
    for ((post, pred), l) in posterior.iter_mut().zip(prediction.iter()).zip(likelihood) {
        *post = pred * l;
        total += *post;
    }
    if total > 0.0 && total.is_finite() {
        let scale = 1.0 / total;
        posterior.iter_mut().for_each(|p| *p *= scale);
    } else {
        posterior.copy_from_slice(prediction);
    }
}

/// The motion half of [`forward_step`]: `prediction = P posterior`, or, for a robot that
/// stays (`stays`: its column of `P` is the identity for this move), the posterior itself.
pub fn predict(
    transition: &SparseTransition,
    posterior: &[f64],
    prediction: &mut [f64],
    stays: bool,
) {
    if stays {
        prediction.copy_from_slice(posterior);
    } else {
        transition.apply_to_slice(posterior, prediction);
    }
}

/// PMAP estimate (ties to the lowest cell) and entropy in nats of a posterior, in one pass.
pub fn estimate_and_entropy(p: &[f64]) -> (usize, f64) {
    let mut best = 0;
    let mut h = 0.0;
    for (i, v) in p.iter().enumerate() {
        if *v > p[best] {
            best = i;
        }
        if *v > 0.0 {
            h -= v * v.ln();
        }
    }
    (best, h)
}

/// Index of the largest value; ties go to the lowest index.
pub use swarm_config::argmax_lowest;

/// Shannon entropy in nats of a distribution, with `0 ln 0 = 0`.
pub fn entropy(p: &[f64]) -> f64 {
    -p.iter()
        .filter(|v| **v > 0.0)
        .map(|v| v * v.ln())
        .sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_go_to_the_lowest_index() {
        assert_eq!(argmax_lowest(&[0.25, 0.5, 0.5, 0.25]), 1);
        assert_eq!(argmax_lowest(&[0.5, 0.5]), 0);
    }

    #[test]
    fn entropy_of_uniform_is_log_m_and_of_point_mass_is_zero() {
        assert!((entropy(&[0.25; 4]) - 4f64.ln()).abs() < 1e-15);
        assert_eq!(entropy(&[0.0, 1.0, 0.0]), 0.0);
    }

    #[test]
    fn one_pass_estimate_and_entropy_equal_the_separate_ones() {
        let p = DMatrix::identity(4, 4);
        let mut f = ForwardFilter::new(p, DVector::from_vec(vec![0.1, 0.4, 0.4, 0.1]));
        f.observe(&DVector::from_vec(vec![0.9, 0.3, 0.3, 0.0]));
        assert_eq!(f.estimate_and_entropy(), (f.estimate(), f.entropy()));
    }

    #[test]
    fn sparse_transition_equals_the_dense_product() {
        let p = DMatrix::from_row_slice(3, 3, &[0.5, 0.0, 0.2, 0.5, 1.0, 0.0, 0.0, 0.0, 0.8]);
        let x = DVector::from_vec(vec![0.3, 0.6, 0.1]);
        let mut out = DVector::zeros(3);
        SparseTransition::new(&p).apply(&x, &mut out);
        assert!((out - &p * &x).amax() < 1e-15);
    }

    #[test]
    fn a_robot_that_stays_predicts_its_posterior_and_one_that_moves_predicts_p_times_it() {
        // P = [[0.9, 0.2], [0.1, 0.8]], prior (0.5, 0.5), likelihood (0.6, 0.2):
        // posterior = (0.3, 0.1) / 0.4 = (0.75, 0.25);
        // move: P posterior = (0.9 * 0.75 + 0.2 * 0.25, 0.1 * 0.75 + 0.8 * 0.25) = (0.725, 0.275);
        // stay: (0.75, 0.25).
        let p = DMatrix::from_row_slice(2, 2, &[0.9, 0.2, 0.1, 0.8]);
        let likelihood = DVector::from_vec(vec![0.6, 0.2]);
        let mut moving = ForwardFilter::new(p.clone(), DVector::from_vec(vec![0.5, 0.5]));
        let mut staying = moving.clone();
        for (f, stays) in [(&mut moving, false), (&mut staying, true)] {
            f.update(&likelihood);
            f.predict(stays);
            f.update_without_observation();
        }
        let close = |a: &DVector<f64>, b: [f64; 2]| {
            (a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15
        };
        assert!(
            close(moving.posterior(), [0.725, 0.275]),
            "{}",
            moving.posterior()
        );
        assert!(
            close(staying.posterior(), [0.75, 0.25]),
            "{}",
            staying.posterior()
        );
        // update + predict(move) is observe, bit for bit.
        let mut whole = ForwardFilter::new(p, DVector::from_vec(vec![0.5, 0.5]));
        let mut halves = whole.clone();
        whole.observe(&likelihood);
        halves.update(&likelihood);
        halves.predict(false);
        whole.skip();
        halves.update_without_observation();
        assert_eq!(whole.posterior(), halves.posterior());
    }

    #[test]
    fn impossible_observation_leaves_the_prediction() {
        let p = DMatrix::identity(2, 2);
        let mut f = ForwardFilter::new(p, DVector::from_vec(vec![0.3, 0.7]));
        f.observe(&DVector::from_vec(vec![0.0, 0.0]));
        assert_eq!(f.posterior().as_slice(), &[0.3, 0.7]);
    }
}
