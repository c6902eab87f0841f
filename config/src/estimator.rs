//! Which estimator a robot runs on its own bits.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Largest lag `fixed-lag:L` accepts: the robot keeps `L + 1` posteriors and likelihoods.
pub const MAX_LAG: u32 = 1000;

/// A robot's estimator. Every one sees only the robot's own bits.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Estimator {
    /// The paper's HMM forward filter: `Prob(q(k) | bits 1..k)`, published at tick `k`.
    #[default]
    Forward,
    /// `Prob(q(k-L) | bits 1..k)`: the forward filter plus an `L`-step backward pass,
    /// published at tick `k` about tick `k - L`. Trades `L` ticks of delay for accuracy.
    FixedLag(u32),
    /// A forward filter over (cell, number of other robots in that cell), with a binomial
    /// prior on the count: learns the local density from repeated bits instead of assuming
    /// the mean-field one. For worlds where occupancy persists.
    CountAware,
}

impl Estimator {
    /// Ticks between the tick an estimate is published and the tick it is about.
    pub fn lag(self) -> u32 {
        match self {
            Estimator::FixedLag(l) => l,
            _ => 0,
        }
    }
}

impl fmt::Display for Estimator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Estimator::Forward => write!(f, "forward"),
            Estimator::FixedLag(l) => write!(f, "fixed-lag:{l}"),
            Estimator::CountAware => write!(f, "count-aware"),
        }
    }
}

impl FromStr for Estimator {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "forward" => Ok(Estimator::Forward),
            "count-aware" => Ok(Estimator::CountAware),
            _ => {
                let Some(lag) = s.strip_prefix("fixed-lag:") else {
                    return Err(format!(
                        "unknown estimator {s:?}; expected forward, fixed-lag:L or count-aware"
                    ));
                };
                let lag: u32 = lag.parse().map_err(|_| {
                    format!("fixed-lag needs a whole number of ticks, as in fixed-lag:5; got {s:?}")
                })?;
                if lag > MAX_LAG {
                    return Err(format!(
                        "fixed-lag:{lag} exceeds the largest lag, {MAX_LAG}"
                    ));
                }
                Ok(Estimator::FixedLag(lag))
            }
        }
    }
}

impl Serialize for Estimator {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Estimator {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        String::deserialize(deserializer)?
            .parse()
            .map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimators_round_trip_through_their_names() {
        for e in [
            Estimator::Forward,
            Estimator::FixedLag(0),
            Estimator::FixedLag(5),
            Estimator::CountAware,
        ] {
            assert_eq!(e.to_string().parse::<Estimator>(), Ok(e));
        }
    }

    #[test]
    fn malformed_estimators_are_rejected_with_the_expected_form() {
        assert!(
            "backward"
                .parse::<Estimator>()
                .unwrap_err()
                .contains("fixed-lag:L")
        );
        assert!(
            "fixed-lag:x"
                .parse::<Estimator>()
                .unwrap_err()
                .contains("whole number")
        );
        assert!("fixed-lag:-1".parse::<Estimator>().is_err());
        assert!(
            "fixed-lag:1001"
                .parse::<Estimator>()
                .unwrap_err()
                .contains("1000")
        );
    }
}
