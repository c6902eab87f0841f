//! The sensor between a robot's true contacts and the bit it receives.

use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use swarm_config::SensorNoise;

/// Stream of the world's seed that drives sensor noise. A stream of its own keeps the
/// motion, and so every true contact, identical with and without noise for the same seed.
const NOISE_STREAM: u64 = 0x5e_5e;

/// Turns true contacts into sensor readings: each contact is missed with probability
/// `miss`, each tick without contact reads as one with probability `false_alarm`.
#[derive(Debug, Clone)]
pub struct NoisySensor {
    noise: SensorNoise,
    rng: ChaCha8Rng,
    readings: Vec<bool>,
}

impl NoisySensor {
    /// A sensor with `noise` for `robots` robots, on its own random stream from `seed`.
    pub fn new(noise: SensorNoise, seed: u64, robots: usize) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(NOISE_STREAM);
        Self {
            noise,
            rng,
            readings: vec![false; robots],
        }
    }

    /// One reading per robot, in robot order (one random draw per robot per tick).
    pub fn read(&mut self, contacts: &[bool]) -> &[bool] {
        for (reading, &contact) in self.readings.iter_mut().zip(contacts) {
            let u: f64 = self.rng.random();
            *reading = if contact {
                u >= self.noise.miss
            } else {
                u < self.noise.false_alarm
            };
        }
        &self.readings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_err_at_the_configured_rates() {
        let noise = SensorNoise {
            miss: 0.1,
            false_alarm: 0.05,
        };
        let mut sensor = NoisySensor::new(noise, 3, 1000);
        let contacts: Vec<bool> = (0..1000).map(|i| i % 2 == 0).collect();
        let (mut missed, mut false_alarms) = (0u32, 0u32);
        for _ in 0..100 {
            let r = sensor.read(&contacts);
            for (c, b) in contacts.iter().zip(r) {
                missed += u32::from(*c && !*b);
                false_alarms += u32::from(!*c && *b);
            }
        }
        // 50,000 draws each: the standard error is about 0.0013 and 0.001.
        let miss = f64::from(missed) / 50_000.0;
        let fa = f64::from(false_alarms) / 50_000.0;
        assert!((miss - 0.1).abs() < 0.006, "miss rate {miss}");
        assert!((fa - 0.05).abs() < 0.005, "false-alarm rate {fa}");
    }
}
