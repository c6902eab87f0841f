//! The collision sensor's errors.

use serde::{Deserialize, Serialize};

/// An imperfect one-bit contact sensor: a real contact is missed with probability `miss`,
/// and a tick without contact reads as one with probability `false_alarm`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SensorNoise {
    /// Probability that a real contact reads as none.
    pub miss: f64,
    /// Probability per tick that a tick without contact reads as one.
    pub false_alarm: f64,
}

impl SensorNoise {
    /// A perfect sensor.
    pub const NONE: SensorNoise = SensorNoise {
        miss: 0.0,
        false_alarm: 0.0,
    };

    /// Whether it never errs.
    pub fn is_perfect(&self) -> bool {
        self.miss == 0.0 && self.false_alarm == 0.0
    }

    /// `Prob(bit = 1)` when the true contact probability is `contact`:
    /// `(1 - miss) contact + false_alarm (1 - contact)`. A perfect sensor returns `contact`
    /// unchanged, bit for bit.
    pub fn reading_probability(&self, contact: f64) -> f64 {
        if self.is_perfect() {
            return contact;
        }
        (1.0 - self.miss) * contact + self.false_alarm * (1.0 - contact)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_perfect_sensor_leaves_the_probability_exactly_as_it_was() {
        for p in [0.0, 1e-300, 0.123456789, 0.5, 1.0 - 1e-16, 1.0] {
            assert_eq!(
                SensorNoise::NONE.reading_probability(p).to_bits(),
                p.to_bits()
            );
        }
    }

    #[test]
    fn noise_mixes_contact_and_no_contact() {
        let s = SensorNoise {
            miss: 0.1,
            false_alarm: 0.2,
        };
        assert!((s.reading_probability(0.0) - 0.2).abs() < 1e-15);
        assert!((s.reading_probability(1.0) - 0.9).abs() < 1e-15);
        assert!((s.reading_probability(0.5) - (0.45 + 0.1)).abs() < 1e-15);
    }
}
