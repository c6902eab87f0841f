//! How far a posterior can be trusted: when the filter says "cell j with probability p",
//! is it right a fraction p of the time?

use serde::{Deserialize, Serialize};

/// Confidence bins `[0, 0.1), [0.1, 0.2), ..., [0.9, 1.0]`.
pub const BINS: usize = 10;

/// Smallest probability taken for the true cell in the log-likelihood (an `f32` posterior
/// can round a tiny probability to zero).
const FLOOR: f64 = 1e-12;

#[derive(Debug, Clone, Copy, Default)]
struct Bin {
    count: u64,
    confidence: f64,
    correct: u64,
}

/// Running reliability statistics over scored estimates.
#[derive(Debug, Clone, Default)]
pub struct Reliability {
    bins: [Bin; BINS],
    log_likelihood: f64,
    count: u64,
}

/// One bin of the reliability diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReliabilityBin {
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Lower edge of the confidence bin.
    pub lower: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Upper edge of the confidence bin.
    pub upper: f64,
    /// Estimates in the bin.
    pub count: u64,
    /// Mean probability the robots gave to their own estimate in this bin.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub mean_confidence: f64,
    /// Fraction of those estimates that were right.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub accuracy: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// The reliability diagram and the scores drawn from it.
pub struct CalibrationStats {
    /// Ten equal confidence bins.
    pub bins: Vec<ReliabilityBin>,
    /// `ECE = sum_b (n_b / n) |accuracy_b - confidence_b|`: 0 for a perfectly calibrated
    /// posterior, large for one that is confident and wrong.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub expected_calibration_error: f64,
    /// Mean of `ln delta_k(true cell)` (nats; higher is better, `-ln M` for a uniform guess).
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub mean_log_likelihood_true_cell: f64,
}

impl Reliability {
    /// Adds one estimate: the probability its robot gave to the cell it chose, whether that
    /// was the true cell, and the probability it gave to the true cell.
    pub fn add(&mut self, confidence: f64, correct: bool, true_cell_probability: f64) {
        let b = ((confidence * BINS as f64) as usize).min(BINS - 1);
        let bin = &mut self.bins[b];
        bin.count += 1;
        bin.confidence += confidence;
        bin.correct += u64::from(correct);
        self.log_likelihood += true_cell_probability.max(FLOOR).ln();
        self.count += 1;
    }

    /// The diagram and its scores.
    pub fn stats(&self) -> CalibrationStats {
        let n = self.count.max(1) as f64;
        let bins: Vec<ReliabilityBin> = self
            .bins
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let c = b.count.max(1) as f64;
                ReliabilityBin {
                    lower: i as f64 / BINS as f64,
                    upper: (i + 1) as f64 / BINS as f64,
                    count: b.count,
                    mean_confidence: b.confidence / c,
                    accuracy: b.correct as f64 / c,
                }
            })
            .collect();
        let ece = bins
            .iter()
            .map(|b| b.count as f64 / n * (b.accuracy - b.mean_confidence).abs())
            .sum();
        CalibrationStats {
            bins,
            expected_calibration_error: ece,
            mean_log_likelihood_true_cell: self.log_likelihood / n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ece_weights_each_bins_gap_by_its_share_of_estimates() {
        let mut r = Reliability::default();
        // Two confident estimates (0.95), one right: gap 0.45 on 2 of 6 estimates.
        r.add(0.95, true, 0.95);
        r.add(0.95, false, 0.01);
        // Four at 0.25, one right: perfectly calibrated, gap 0.
        r.add(0.25, true, 0.25);
        for _ in 0..3 {
            r.add(0.25, false, 0.2);
        }
        let s = r.stats();
        assert!((s.expected_calibration_error - 2.0 / 6.0 * 0.45).abs() < 1e-12);
        assert_eq!(s.bins[9].count, 2);
        assert_eq!(s.bins[2].count, 4);
        assert!((s.bins[2].accuracy - 0.25).abs() < 1e-12);
        let ll = (0.95f64.ln() + 0.01f64.ln() + 0.25f64.ln() + 3.0 * 0.2f64.ln()) / 6.0;
        assert!((s.mean_log_likelihood_true_cell - ll).abs() < 1e-12);
    }

    #[test]
    fn certainty_one_lands_in_the_top_bin() {
        let mut r = Reliability::default();
        r.add(1.0, true, 1.0);
        assert_eq!(r.stats().bins[BINS - 1].count, 1);
        assert_eq!(r.stats().expected_calibration_error, 0.0);
    }
}
