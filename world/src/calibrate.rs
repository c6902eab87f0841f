//! Calibration of a walk scenario: the Markov chain and the per-cell collision rate that
//! the robots' filter uses, measured on many independent in-process runs of the walk.

use swarm_config::{Calibration, Scenario};

use crate::World;

/// Seed of calibration run `run`: mixed away from the small seeds users run with
/// (1, 2, ...), so a scenario is never scored on the very walks its model was fitted to.
pub fn calibration_seed(seed: u64, run: u32) -> u64 {
    let mut z = seed ^ 0xCA11_B8A7_E000_0000 ^ (u64::from(run) << 32 | u64::from(run));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Runs `runs` walks of the scenario's length and counts, per robot and interval, the
/// cell transitions `t_k -> t_{k+1}` and whether the bit of `[t_k, t_{k+1})` was set.
/// `progress` is called after every run.
pub fn calibrate(
    scenario: &Scenario,
    runs: u32,
    seed: u64,
    mut progress: impl FnMut(u32),
) -> Calibration {
    let m = scenario.model.cells();
    let mut transitions = vec![vec![0u64; m]; m];
    let mut visits = vec![0u64; m];
    let mut hits = vec![0u64; m];
    let mut first = vec![0u64; m];
    for run in 0..runs {
        let mut world = World::new(scenario, calibration_seed(seed, run));
        let mut previous: Vec<u16> = Vec::new();
        for tick in 0..scenario.ticks {
            let truth = world.step();
            for (i, (&cell, &bit)) in truth.cells.iter().zip(truth.collided).enumerate() {
                let c = cell as usize;
                visits[c] += 1;
                hits[c] += u64::from(bit);
                if tick == 0 {
                    first[c] += 1;
                } else {
                    transitions[c][previous[i] as usize] += 1;
                }
            }
            previous.clear();
            previous.extend_from_slice(truth.cells);
        }
        progress(run + 1);
    }

    let transition = column_normalise(&transitions);
    let total_first: u64 = first.iter().sum();
    let initial = first
        .iter()
        .map(|c| *c as f64 / total_first.max(1) as f64)
        .collect();
    let collision_rate = hits
        .iter()
        .zip(&visits)
        .map(|(h, v)| if *v > 0 { *h as f64 / *v as f64 } else { 0.0 })
        .collect();
    Calibration {
        scenario: scenario.name.clone(),
        runs,
        seed,
        ticks_per_run: scenario.ticks,
        robots: scenario.model.robots as u32,
        transition,
        initial,
        collision_rate,
        mutual_information_bits: mutual_information_bits(&visits, &hits),
        visits,
    }
}

/// `P[i][j] = count(j -> i) / count(j -> any)`; a cell never left from keeps its robots.
fn column_normalise(counts: &[Vec<u64>]) -> Vec<Vec<f64>> {
    let m = counts.len();
    let mut p = vec![vec![0.0; m]; m];
    for j in 0..m {
        let total: u64 = counts.iter().map(|row| row[j]).sum();
        for i in 0..m {
            p[i][j] = if total > 0 {
                counts[i][j] as f64 / total as f64
            } else {
                f64::from(u8::from(i == j))
            };
        }
    }
    p
}

/// `I(bit; cell) = sum_{c,b} p(c,b) log2(p(c,b) / (p(c) p(b)))` from the per-cell visit
/// and collision counts: how much one bit tells about the cell, on average.
pub fn mutual_information_bits(visits: &[u64], hits: &[u64]) -> f64 {
    let total: u64 = visits.iter().sum();
    if total == 0 {
        return 0.0;
    }
    let total = total as f64;
    let p_hit = hits.iter().sum::<u64>() as f64 / total;
    let mut mi = 0.0;
    for (v, h) in visits.iter().zip(hits) {
        let p_cell = *v as f64 / total;
        for (joint, p_bit) in [
            (*h as f64 / total, p_hit),
            ((v - h) as f64 / total, 1.0 - p_hit),
        ] {
            if joint > 0.0 {
                mi += joint * (joint / (p_cell * p_bit)).log2();
            }
        }
    }
    mi.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::Overrides;

    fn small() -> Scenario {
        Scenario::load_uncalibrated(
            "track4",
            Overrides {
                ticks: Some(60),
                ..Overrides::default()
            },
        )
        .unwrap()
    }

    #[test]
    fn calibration_is_deterministic_and_its_columns_sum_to_one() {
        let s = small();
        let a = calibrate(&s, 3, 7, |_| {});
        let b = calibrate(&s, 3, 7, |_| {});
        assert_eq!(a, b);
        assert_ne!(a, calibrate(&s, 3, 8, |_| {}));
        for j in 0..4 {
            let sum: f64 = a.transition.iter().map(|row| row[j]).sum();
            assert!((sum - 1.0).abs() < 1e-12, "column {j} sums to {sum}");
        }
        assert_eq!(a.visits.iter().sum::<u64>(), 3 * 60 * 12);
    }

    #[test]
    fn mutual_information_is_zero_without_dependence_and_one_bit_for_a_perfect_sensor() {
        assert!(mutual_information_bits(&[100, 100], &[30, 30]).abs() < 1e-12);
        assert!((mutual_information_bits(&[100, 100], &[100, 0]) - 1.0).abs() < 1e-12);
    }
}
