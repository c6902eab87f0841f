//! The model every robot knows: the hidden Markov model `(P, G, mu_bar)` of the paper.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::control::Control;
use crate::overlap;
use crate::sensor::SensorNoise;

/// What a robot may know about the swarm: motion, initial distribution, cell areas, swarm
/// size and robot radius. Never positions, never another robot's data.
///
/// Serialised as its fields; `P` as a matrix is rebuilt from `transition` when read back.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "ModelFields")]
pub struct Model {
    /// Column-stochastic `P[i][j] = Prob(q(k+1) = i | q(k) = j)`, stored as rows.
    pub transition: Vec<Vec<f64>>,
    /// `mu_bar`: the distribution of the first tick's cell.
    pub initial: Vec<f64>,
    /// `|D_j|` in m², computed from the geometry.
    pub areas: Vec<f64>,
    /// `N`, the number of robots in the swarm.
    pub robots: usize,
    /// `r`, the robot disc radius in metres.
    pub radius: f64,
    /// Whether cell `M-1` neighbours cell `0`.
    pub ring: bool,
    /// What the robots take as `Prob(contact | cell)`.
    pub emission: Emission,
    /// What the robots assume about their sensor's errors (a perfect sensor unless told).
    pub sensor: SensorNoise,
    /// `(width, height)` of each cell when the cells are rectangles: the map a robot needs
    /// to know how walls clip its contact disc.
    pub cell_sizes: Option<Vec<[f64; 2]>>,
    /// Robots that act: every robot's target, the stay rule, the actuation delay and the
    /// occupancy the emission assumes (`None`: an open-loop run).
    pub control: Option<Control>,
    #[serde(skip)]
    matrix: DMatrix<f64>,
}

/// [`Model`] as it is written: every field but the matrix derived from `transition`.
#[derive(Deserialize)]
struct ModelFields {
    transition: Vec<Vec<f64>>,
    initial: Vec<f64>,
    areas: Vec<f64>,
    robots: usize,
    radius: f64,
    ring: bool,
    emission: Emission,
    sensor: SensorNoise,
    cell_sizes: Option<Vec<[f64; 2]>>,
    #[serde(default)]
    control: Option<Control>,
}

impl From<ModelFields> for Model {
    fn from(f: ModelFields) -> Self {
        let model = Model::new(f.transition, f.initial, f.areas, f.robots, f.radius, f.ring)
            .with_emission(f.emission)
            .with_sensor(f.sensor)
            .with_control(f.control);
        match f.cell_sizes {
            Some(sizes) => model.with_cell_sizes(sizes),
            None => model,
        }
    }
}

impl Model {
    /// A model with the paper's emission and a perfect sensor.
    pub fn new(
        transition: Vec<Vec<f64>>,
        initial: Vec<f64>,
        areas: Vec<f64>,
        robots: usize,
        radius: f64,
        ring: bool,
    ) -> Self {
        let m = areas.len();
        let matrix = DMatrix::from_fn(m, m, |i, j| transition[i][j]);
        Self {
            transition,
            initial,
            areas,
            robots,
            radius,
            ring,
            emission: Emission::MeanField,
            sensor: SensorNoise::NONE,
            cell_sizes: None,
            control: None,
            matrix,
        }
    }

    /// The same model with `control` (robots that act), or open-loop with `None`.
    pub fn with_control(mut self, control: Option<Control>) -> Self {
        self.control = control;
        self
    }

    /// Whether the robots' own actions steer the world.
    pub fn robots_act(&self) -> bool {
        self.control
            .as_ref()
            .is_some_and(|c| c.controller.robots_act())
    }

    /// The same model with another emission.
    pub fn with_emission(mut self, emission: Emission) -> Self {
        self.emission = emission;
        self
    }

    /// The same model with the sensor noise the robots assume.
    pub fn with_sensor(mut self, sensor: SensorNoise) -> Self {
        self.sensor = sensor;
        self
    }

    /// The same model with each rectangle cell's `(width, height)`.
    pub fn with_cell_sizes(mut self, sizes: Vec<[f64; 2]>) -> Self {
        self.cell_sizes = Some(sizes);
        self
    }

    /// The corrected mean-field emission for rectangle cells (see
    /// [`Emission::MeanFieldCorrected`]); `None` without cell sizes.
    pub fn corrected_emission(&self) -> Option<Emission> {
        Some(Emission::corrected(self.cell_sizes.as_ref()?, self.radius))
    }

    /// `M`, the number of cells.
    pub fn cells(&self) -> usize {
        self.areas.len()
    }

    /// `P` as a matrix.
    pub fn transition_matrix(&self) -> &DMatrix<f64> {
        &self.matrix
    }

    /// `mu_bar` as a vector.
    pub fn initial_vector(&self) -> DVector<f64> {
        DVector::from_column_slice(&self.initial)
    }

    /// Area of the disc a second robot's centre must fall into for the two to overlap:
    /// `A = pi (2r)^2`.
    pub fn contact_area(&self) -> f64 {
        std::f64::consts::PI * (2.0 * self.radius).powi(2)
    }

    /// `Prob(bit = 1 | cell)` per cell at a tick whose mean-field occupancy is `mu`: the
    /// contact probability of the emission model (Poisson, corrected Poisson, or the
    /// calibrated rates, which do not depend on `mu`), read through the assumed sensor,
    /// `(1 - miss) phi_j + false_alarm (1 - phi_j)`.
    pub fn collision_probability(&self, occupancy: &DVector<f64>) -> DVector<f64> {
        let mut phi = match &self.emission {
            Emission::MeanField => self.mean_field_collision_probability(occupancy),
            Emission::MeanFieldCorrected { contact_area } => {
                let others = self.robots.saturating_sub(1) as f64;
                DVector::from_iterator(
                    self.cells(),
                    occupancy
                        .iter()
                        .zip(&self.areas)
                        .zip(contact_area)
                        .map(|((mu, area), a)| 1.0 - (-(mu * others / area) * a).exp()),
                )
            }
            Emission::Calibrated { collision_rate } => DVector::from_column_slice(collision_rate),
        };
        if !self.sensor.is_perfect() {
            phi.apply(|p| *p = self.sensor.reading_probability(*p));
        }
        phi
    }

    /// Mean-field collision probability per cell for a given occupancy `mu` (fractions of the
    /// swarm per cell), from the Poisson point-process model:
    /// `lambda_j = mu_j N / |D_j|`, `phi_j = 1 - exp(-lambda_j A)`.
    pub fn mean_field_collision_probability(&self, occupancy: &DVector<f64>) -> DVector<f64> {
        let a = self.contact_area();
        let n = self.robots as f64;
        DVector::from_iterator(
            self.cells(),
            occupancy
                .iter()
                .zip(&self.areas)
                .map(|(mu, area)| 1.0 - (-(mu * n / area) * a).exp()),
        )
    }

    /// Signed localization error `estimate - truth`, wrapped into `(-M/2, M/2]` on a ring.
    pub fn cell_error(&self, estimate: usize, truth: usize) -> i64 {
        cell_error(estimate, truth, self.cells(), self.ring)
    }
}

/// Signed localization error `estimate - truth` among `cells` cells, wrapped into
/// `(-M/2, M/2]` on a ring ([`Model::cell_error`] for callers without a model).
pub fn cell_error(estimate: usize, truth: usize, cells: usize, ring: bool) -> i64 {
    let m = cells as i64;
    let raw = estimate as i64 - truth as i64;
    if !ring {
        return raw;
    }
    let mut e = raw.rem_euclid(m);
    if 2 * e > m {
        e -= m;
    }
    e
}

impl Emission {
    /// [`Emission::MeanFieldCorrected`] for rectangle cells of `sizes` (`[width, height]`)
    /// and robots of radius `radius`.
    pub fn corrected(sizes: &[[f64; 2]], radius: f64) -> Self {
        Emission::MeanFieldCorrected {
            contact_area: sizes
                .iter()
                .map(|[w, h]| overlap::mean_contact_area(*w, *h, 2.0 * radius))
                .collect(),
        }
    }
}

/// Where a robot's `Prob(bit = 1 | cell)` comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Emission {
    /// The paper's Poisson model from `mu(k)`, `N`, `r` and the cell areas.
    MeanField,
    /// The Poisson model with its two known biases removed: a robot meets the `N - 1`
    /// others, not `N`, and its contact disc is clipped by the walls of its cell,
    /// `phi_j = 1 - exp(-mu_j (N - 1) a_j / |D_j|)` with `a_j = E_x |B(x, 2r) ∩ D_j|`.
    MeanFieldCorrected {
        /// `a_j` per cell, m².
        contact_area: Vec<f64>,
    },
    /// Rates measured by calibration, one per cell.
    Calibrated {
        /// `Prob(bit = 1 | cell)` per cell.
        collision_rate: Vec<f64>,
    },
}

/// A posterior as messages carry it: `f32`, the first `p.len()` (at most
/// [`crate::MAX_CELLS`]) entries valid, the rest zero.
pub fn fixed_size_posterior(p: &[f64]) -> [f32; crate::MAX_CELLS] {
    let mut out = [0.0f32; crate::MAX_CELLS];
    for (slot, v) in out.iter_mut().zip(p) {
        *slot = *v as f32;
    }
    out
}

/// The unique stationary distribution `pi = P pi`, `sum pi = 1`, or `None` when `P` has
/// none or several (for example `P = I`).
pub fn stationary_distribution(transition: &[Vec<f64>]) -> Option<Vec<f64>> {
    let m = transition.len();
    // Solve (P - I) pi = 0 with the last equation replaced by sum(pi) = 1.
    let mut a = DMatrix::from_fn(m, m, |i, j| transition[i][j] - f64::from(u8::from(i == j)));
    let mut b = DVector::zeros(m);
    for j in 0..m {
        a[(m - 1, j)] = 1.0;
    }
    b[m - 1] = 1.0;
    let lu = a.lu();
    let pi = lu.solve(&b)?;
    let p = DMatrix::from_fn(m, m, |i, j| transition[i][j]);
    let residual = (&p * &pi - &pi).amax();
    if residual > 1e-9 || pi.iter().any(|v| !v.is_finite() || *v < -1e-12) {
        return None;
    }
    Some(pi.iter().map(|v| v.max(0.0)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_cell() -> Model {
        Model::new(
            vec![vec![0.9, 0.2], vec![0.1, 0.8]],
            vec![0.5, 0.5],
            vec![1.0, 2.0],
            10,
            0.05,
            false,
        )
    }

    #[test]
    fn collision_probability_follows_the_poisson_formula() {
        let model = two_cell();
        let phi = model.collision_probability(&DVector::from_vec(vec![0.5, 0.5]));
        let a = std::f64::consts::PI * 0.01;
        assert!((phi[0] - (1.0 - (-5.0 * a).exp())).abs() < 1e-15);
        assert!((phi[1] - (1.0 - (-2.5 * a).exp())).abs() < 1e-15);
    }

    #[test]
    fn a_perfect_sensor_gives_the_papers_emission_exactly() {
        let paper = two_cell();
        let told_perfect = two_cell().with_sensor(SensorNoise::NONE);
        let mu = DVector::from_vec(vec![0.3, 0.7]);
        let a = paper.collision_probability(&mu);
        let b = told_perfect.collision_probability(&mu);
        assert_eq!(a, b);
        let a_pi = std::f64::consts::PI * 0.01;
        assert_eq!(a[0], 1.0 - (-(0.3 * 10.0 / 1.0) * a_pi).exp());
    }

    #[test]
    fn sensor_noise_mixes_the_contact_probability() {
        let noisy = two_cell().with_sensor(SensorNoise {
            miss: 0.1,
            false_alarm: 0.1,
        });
        let mu = DVector::from_vec(vec![0.5, 0.5]);
        let phi = two_cell().collision_probability(&mu);
        let read = noisy.collision_probability(&mu);
        for j in 0..2 {
            assert!((read[j] - (0.9 * phi[j] + 0.1 * (1.0 - phi[j]))).abs() < 1e-15);
        }
    }

    #[test]
    fn the_corrected_mean_field_counts_n_minus_one_others_and_clips_at_walls() {
        let model = two_cell().with_cell_sizes(vec![[1.0, 1.0], [2.0, 1.0]]);
        let corrected = model
            .clone()
            .with_emission(model.corrected_emission().unwrap());
        let mu = DVector::from_vec(vec![0.5, 0.5]);
        let paper = model.collision_probability(&mu);
        let fixed = corrected.collision_probability(&mu);
        for j in 0..2 {
            assert!(
                fixed[j] < paper[j],
                "cell {j}: {} vs {}",
                fixed[j],
                paper[j]
            );
        }
        let Emission::MeanFieldCorrected { contact_area } = &corrected.emission else {
            unreachable!()
        };
        // Disc of radius 0.1 in a 1 x 1 cell: pi 0.01 - (4/3) 0.001 * 2 = 0.028749.
        assert!(
            (contact_area[0] - 0.028749).abs() < 2e-4,
            "{}",
            contact_area[0]
        );
        let expected = 1.0 - (-(0.5 * 9.0 / 1.0) * contact_area[0]).exp();
        assert!((fixed[0] - expected).abs() < 1e-15);
    }

    #[test]
    fn stationary_distribution_of_a_two_state_chain_is_exact() {
        let pi = stationary_distribution(&two_cell().transition).unwrap();
        // Balance: 0.1 pi_0 = 0.2 pi_1.
        assert!((pi[0] - 2.0 / 3.0).abs() < 1e-12);
        assert!((pi[1] - 1.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn identity_has_no_unique_stationary_distribution() {
        assert!(stationary_distribution(&[vec![1.0, 0.0], vec![0.0, 1.0]]).is_none());
    }

    #[test]
    fn ring_errors_wrap_into_half_open_interval() {
        let mut model = Model::new(
            vec![vec![0.1; 10]; 10],
            vec![0.1; 10],
            vec![1.0; 10],
            1,
            0.01,
            true,
        );
        assert_eq!(model.cell_error(5, 0), 5);
        assert_eq!(model.cell_error(0, 5), 5);
        assert_eq!(model.cell_error(9, 0), -1);
        assert_eq!(model.cell_error(0, 9), 1);
        assert_eq!(model.cell_error(6, 0), -4);
        model.ring = false;
        assert_eq!(model.cell_error(9, 0), 9);
    }
}
