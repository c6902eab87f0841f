//! Fixed-lag smoothing: `Prob(q(k-L) | bits 1..k)`, the posterior of the tick `L` ticks
//! back given every bit up to now. The `L` later bits can only sharpen it, so it is never
//! worse on average than the forward filter's `Prob(q(k-L) | bits 1..k-L)`, at the price of
//! reporting `L` ticks late.

use std::collections::VecDeque;

use nalgebra::DVector;

use crate::filter::SparseTransition;

/// The last `L + 1` filtered posteriors and likelihoods, and the backward pass over them.
#[derive(Debug, Clone)]
pub struct FixedLag {
    lag: usize,
    backward: SparseTransition,
    /// `(filtered posterior alpha_t, likelihood G_t)` for ticks `k-L..=k`, oldest first.
    window: VecDeque<(DVector<f64>, DVector<f64>)>,
    smoothed: DVector<f64>,
    beta: DVector<f64>,
    scratch: DVector<f64>,
}

impl FixedLag {
    /// A smoother `lag` ticks back for a chain with transition `transition` (`P`).
    pub fn new(lag: u32, transition: &SparseTransition, cells: usize) -> Self {
        Self {
            lag: lag as usize,
            backward: transition.transpose(),
            window: VecDeque::with_capacity(lag as usize + 1),
            smoothed: DVector::zeros(cells),
            beta: DVector::zeros(cells),
            scratch: DVector::zeros(cells),
        }
    }

    /// `L`, the ticks between the tick published and the tick estimated.
    pub fn lag(&self) -> u32 {
        self.lag as u32
    }

    /// The last smoothed posterior, once there is one.
    pub fn smoothed(&self) -> Option<&DVector<f64>> {
        (self.window.len() == self.lag + 1).then_some(&self.smoothed)
    }

    /// Takes tick `k`'s filtered posterior and likelihood (all ones for a tick that never
    /// arrived). Once `L + 1` ticks are in, returns the smoothed posterior of tick `k - L`:
    /// `gamma ∝ alpha_{k-L} .* beta`, with `beta = 1` at tick `k` and
    /// `beta_t = P^T (G_{t+1} .* beta_{t+1})` going back, normalised at every step.
    /// With `L = 0` that is `alpha_k` itself, unchanged.
    pub fn push(
        &mut self,
        filtered: &DVector<f64>,
        likelihood: &DVector<f64>,
    ) -> Option<&DVector<f64>> {
        if self.window.len() == self.lag + 1 {
            let (mut alpha, mut g) = self.window.pop_front().expect("a full window");
            alpha.copy_from(filtered);
            g.copy_from(likelihood);
            self.window.push_back((alpha, g));
        } else {
            self.window
                .push_back((filtered.clone(), likelihood.clone()));
        }
        if self.window.len() < self.lag + 1 {
            return None;
        }
        if self.lag == 0 {
            self.smoothed.copy_from(filtered);
            return Some(&self.smoothed);
        }
        self.beta.fill(1.0);
        for (_, g) in self.window.iter().skip(1).rev() {
            self.scratch.copy_from(g);
            self.scratch.component_mul_assign(&self.beta);
            self.backward.apply(&self.scratch, &mut self.beta);
            let total = self.beta.sum();
            if total > 0.0 && total.is_finite() {
                self.beta /= total;
            } else {
                self.beta.fill(1.0);
            }
        }
        let alpha = &self.window[0].0;
        self.smoothed.copy_from(alpha);
        self.smoothed.component_mul_assign(&self.beta);
        let total = self.smoothed.sum();
        if total > 0.0 && total.is_finite() {
            self.smoothed /= total;
        } else {
            self.smoothed.copy_from(alpha);
        }
        Some(&self.smoothed)
    }
}
