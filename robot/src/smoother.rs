//! The offline bound: the forward-backward smoother over a robot's whole bit sequence,
//! `Prob(q(k) = j | all bits)`. No causal or lagged estimator can beat its PMAP accuracy
//! on average, which makes it the yardstick for every estimator.

use nalgebra::DVector;
use swarm_config::Model;

use crate::emission::EmissionModel;
use crate::filter::ForwardFilter;

/// Smoothed posteriors of ticks `1..=bits.len()` given every bit:
/// `gamma_k ∝ alpha_k .* beta_k`, with the scaled forward pass `alpha_k` (the filter) and
/// the backward pass `beta_K = 1`, `beta_k = P^T (G_gamma(k+1) .* beta_{k+1})`, both
/// normalised every step.
pub fn smooth(model: &Model, bits: &[bool]) -> Vec<DVector<f64>> {
    let mut out = vec![DVector::zeros(model.cells()); bits.len()];
    Smoother::new(model).smooth_with(bits, |k, gamma| out[k].copy_from_slice(gamma));
    out
}

/// The smoother for many robots of one model: the likelihoods of both bits at every tick
/// are computed once and shared, and the passes reuse their buffers.
#[derive(Debug, Clone)]
pub struct Smoother {
    model: Model,
    emission: EmissionModel,
    /// `P^T`, for the backward pass.
    transposed: crate::filter::SparseTransition,
    /// `(G_1(k), G_0(k))` for ticks `1..=likelihoods.len()`.
    likelihoods: Vec<(DVector<f64>, DVector<f64>)>,
    /// Filtered posteriors of the sequence being smoothed, `M` per tick.
    forward: Vec<f64>,
}

impl Smoother {
    /// A smoother for robots of `model`.
    pub fn new(model: &Model) -> Self {
        Self {
            model: model.clone(),
            emission: EmissionModel::new(model),
            transposed: crate::filter::SparseTransition::new(model.transition_matrix()).transpose(),
            likelihoods: Vec::new(),
            forward: Vec::new(),
        }
    }

    fn likelihood(&mut self, tick: usize, bit: bool) -> &DVector<f64> {
        let m = self.model.cells();
        while self.likelihoods.len() < tick {
            self.emission.advance_to(self.likelihoods.len() as u32 + 1);
            let (mut hit, mut miss) = (DVector::zeros(m), DVector::zeros(m));
            self.emission.likelihood(true, &mut hit);
            self.emission.likelihood(false, &mut miss);
            self.likelihoods.push((hit, miss));
        }
        let (hit, miss) = &self.likelihoods[tick - 1];
        if bit { hit } else { miss }
    }

    /// Calls `each(k - 1, gamma_k)` for ticks `k = K..=1` (backwards) with the smoothed
    /// posterior of one robot's bit sequence.
    pub fn smooth_with(&mut self, bits: &[bool], mut each: impl FnMut(usize, &[f64])) {
        let m = self.model.cells();
        let mut filter = ForwardFilter::new(
            self.model.transition_matrix().clone(),
            self.model.initial_vector(),
        );
        let mut forward = std::mem::take(&mut self.forward);
        forward.clear();
        for (k, bit) in bits.iter().enumerate() {
            filter.observe(self.likelihood(k + 1, *bit));
            forward.extend_from_slice(filter.posterior().as_slice());
        }
        let mut beta = DVector::from_element(m, 1.0);
        let mut scratch = DVector::zeros(m);
        let mut gamma = vec![0.0; m];
        for k in (0..bits.len()).rev() {
            let alpha = &forward[k * m..(k + 1) * m];
            let mut total = 0.0;
            for ((g, a), b) in gamma.iter_mut().zip(alpha).zip(beta.iter()) {
                *g = a * b;
                total += *g;
            }
            if total > 0.0 && total.is_finite() {
                gamma.iter_mut().for_each(|g| *g /= total);
            } else {
                gamma.copy_from_slice(alpha);
            }
            each(k, &gamma);
            if k > 0 {
                scratch.copy_from(self.likelihood(k + 1, bits[k]));
                scratch.component_mul_assign(&beta);
                self.transposed.apply(&scratch, &mut beta);
                let total = beta.sum();
                if total > 0.0 && total.is_finite() {
                    beta /= total;
                } else {
                    beta.fill(1.0);
                }
            }
        }
        self.forward = forward;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoother_matches_a_hand_computed_two_cell_case_over_three_ticks() {
        // The model and bits (1, 0, 1) of the filter's hand-computed case. Unnormalised
        // forward alpha_k and backward beta_k (beta_3 = 1, beta_k = P^T (G_{k+1} .* beta_{k+1}))
        // give gamma_k ∝ alpha_k .* beta_k:
        // gamma_1 = (0.732764, 0.267236), gamma_2 = (0.766974, 0.233026), and gamma_3 is the
        // filtered posterior (0.829299, 0.170701).
        let model = crate::test_models::two_cell();
        let g = smooth(&model, &[true, false, true]);
        let expected = [
            [0.732764, 0.267236],
            [0.766974, 0.233026],
            [0.829299, 0.170701],
        ];
        for (k, e) in expected.iter().enumerate() {
            for j in 0..2 {
                assert!(
                    (g[k][j] - e[j]).abs() < 1e-6,
                    "tick {}: {} vs {}",
                    k + 1,
                    g[k][j],
                    e[j]
                );
            }
        }
    }

    #[test]
    fn the_last_smoothed_posterior_is_the_filtered_one() {
        let model = crate::test_models::three_cell_ring();
        let bits: Vec<bool> = (0..50).map(|k| k % 3 == 1 || k % 7 == 0).collect();
        let smoothed = smooth(&model, &bits);
        let mut loc = crate::Localizer::new(&model, swarm_config::Estimator::Forward);
        for (k, b) in bits.iter().enumerate() {
            loc.observe(k as u32 + 1, *b);
        }
        assert!((smoothed.last().unwrap() - loc.posterior()).amax() < 1e-12);
    }
}
