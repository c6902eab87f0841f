//! Directions for `home` on a controlled scenario, measured one by one: the stay rule
//! (argmax, a posterior threshold, hysteresis) and the estimator (the forward filter, and
//! one whose state carries a latent crowding factor of the robot's own cell that it infers
//! from its own recent bits). Everything else is the runtime's own arithmetic: the world,
//! the controlled mean field, the actuation delay. No truth reaches a robot.
//! `cargo run --release --example home_directions [SCENARIO] [FIRST_SEED] [LAST_SEED]`
//! (default ring10-home, seeds 1 to 10). Environment: `ONLY=a|b` runs the rows whose label
//! contains `a` or `b`; `ENTER`, `KEEP` set the hysteresis the crowding rows use (0.25,
//! 0.15); `LOOKAHEAD=1` decides on the belief of the cell the action will act on, after
//! the moves already chosen (the mean field still simulates the plain rule); `TEMPER=a`
//! weighs the bit of a robot that did not move since its last one by the power `a`;
//! `GAIN=g` makes a robot that would stay move anyway when a move would raise its
//! target's probability by a factor of at least `g` (it believes it is just before it).

use nalgebra::DVector;
use swarm_config::{Occupancy, Overrides, Scenario, StayRule};
use swarm_robot::filter::{SparseTransition, forward_update, predict};
use swarm_robot::{HomeController, PendingActions, mean_field};
use swarm_world::control::{Actuation, at_target};

/// The robot's estimator.
#[derive(Debug, Clone, Copy)]
enum Estimator {
    Forward,
    /// (cell, crowding level): level `c` scales the cell's collision intensity,
    /// `Prob(bit) = 1 - (1 - phi_j)^c`; levels `1 + spread * z` for z in -1.5..1.5 by 0.5,
    /// prior weights a normal's; each tick the level is drawn afresh with probability
    /// `renew`, and always when the robot enters another cell.
    Crowding {
        spread: f64,
        renew: f64,
    },
}

const Z: [f64; 7] = [-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5];

struct Levels {
    scale: Vec<f64>,
    weight: Vec<f64>,
}

impl Levels {
    fn new(spread: f64) -> Self {
        let scale: Vec<f64> = Z.iter().map(|z| (1.0 + spread * z).max(0.05)).collect();
        let raw: Vec<f64> = Z.iter().map(|z| (-z * z / 2.0).exp()).collect();
        let total: f64 = raw.iter().sum();
        Self {
            scale,
            weight: raw.iter().map(|w| w / total).collect(),
        }
    }
}

/// One robot's crowding filter: belief over (cell, level), cell-major.
struct CrowdingFilter {
    k: usize,
    prediction: Vec<f64>,
    belief: Vec<f64>,
    cells: Vec<f64>,
}

impl CrowdingFilter {
    fn new(initial: &[f64], levels: &Levels) -> Self {
        let k = levels.scale.len();
        let prediction: Vec<f64> = initial
            .iter()
            .flat_map(|m| levels.weight.iter().map(move |w| m * w))
            .collect();
        Self {
            k,
            belief: prediction.clone(),
            prediction,
            cells: initial.to_vec(),
        }
    }

    fn observe(&mut self, phi: &[f64], levels: &Levels, bit: bool) {
        let mut total = 0.0;
        for (j, p) in phi.iter().enumerate() {
            for l in 0..self.k {
                let q = 1.0 - (1.0 - p).powf(levels.scale[l]);
                let i = j * self.k + l;
                self.belief[i] = self.prediction[i] * if bit { q } else { 1.0 - q };
                total += self.belief[i];
            }
        }
        if total > 0.0 && total.is_finite() {
            self.belief.iter_mut().for_each(|b| *b /= total);
        } else {
            self.belief.copy_from_slice(&self.prediction);
        }
        for j in 0..self.cells.len() {
            self.cells[j] = self.belief[j * self.k..(j + 1) * self.k].iter().sum();
        }
    }

    fn predict(&mut self, transition: &SparseTransition, levels: &Levels, renew: f64, stays: bool) {
        let m = self.cells.len();
        let mut inflow = vec![0.0; m];
        let mut keep = vec![0.0; m];
        if stays {
            keep.iter_mut().for_each(|s| *s = 1.0);
        } else {
            for &(i, j, p) in transition.entries() {
                if i == j {
                    keep[i] = p;
                } else {
                    inflow[i] += p * self.cells[j];
                }
            }
        }
        for i in 0..m {
            for l in 0..self.k {
                let x = i * self.k + l;
                let same =
                    (1.0 - renew) * self.belief[x] + renew * levels.weight[l] * self.cells[i];
                self.prediction[x] = keep[i] * same + inflow[i] * levels.weight[l];
            }
        }
        let total: f64 = self.prediction.iter().sum();
        self.prediction.iter_mut().for_each(|p| *p /= total);
    }
}

/// `LOOKAHEAD=1`: the belief of the cell the action of `tick` will act on, after the moves
/// already chosen (those after ticks `tick..tick + delay`).
fn look_ahead(
    posterior: &[f64],
    pending: &PendingActions,
    tick: u32,
    delay: u32,
    transition: &SparseTransition,
) -> Vec<f64> {
    let mut look = posterior.to_vec();
    let mut next = vec![0.0; posterior.len()];
    for t in tick..tick + delay {
        if !pending.applying_after(t).stays() {
            transition.apply_to_slice(&look, &mut next);
            look.copy_from_slice(&next);
        }
    }
    look
}

/// `GAIN=g`: a robot that would stay moves anyway when moving makes it more likely to be
/// at its `target` after the move by a factor of at least `g` (it believes it is just
/// before its target).
fn move_on_anyway(
    g: f64,
    action: swarm_config::Action,
    posterior: &[f64],
    target: usize,
    transition: &SparseTransition,
) -> swarm_config::Action {
    if action != swarm_config::Action::Stay {
        return action;
    }
    let mut next = vec![0.0; posterior.len()];
    transition.apply_to_slice(posterior, &mut next);
    if next[target] > g * posterior[target] {
        swarm_config::Action::Move
    } else {
        action
    }
}

/// Mean fraction at target over the second half.
fn run(scenario: &Scenario, seed: u64, stay: StayRule, estimator: Estimator) -> f64 {
    let lookahead = std::env::var("LOOKAHEAD").is_ok();
    let temper: f64 = std::env::var("TEMPER").map_or(1.0, |v| v.parse().unwrap());
    let gain: Option<f64> = std::env::var("GAIN").ok().map(|v| v.parse().unwrap());
    let mut model = scenario.model.clone();
    if let Some(c) = model.control.as_mut() {
        c.stay = stay;
    }
    let model = mean_field::with_controlled_occupancy(model, scenario.ticks);
    let control = model.control.clone().expect("a scenario with control");
    let plain = model.clone().with_control(None);
    let (n, m) = (model.robots, model.cells());
    let transition = SparseTransition::new(model.transition_matrix());
    let mut predictions = model.initial.repeat(n);
    let mut posteriors = predictions.clone();
    let spread = match estimator {
        Estimator::Crowding { spread, .. } => spread,
        Estimator::Forward => 0.0,
    };
    let levels = Levels::new(spread);
    let mut crowding: Vec<CrowdingFilter> = (0..n)
        .map(|_| CrowdingFilter::new(&model.initial, &levels))
        .collect();
    let mut pending = vec![PendingActions::new(control.actuation_delay); n];
    let mut home: Vec<HomeController> = (0..n).map(|r| HomeController::of(&control, r)).collect();
    let mut world = swarm_world::World::new(scenario, seed);
    let mut actuation = Actuation::new(scenario);
    let mut cells = vec![0u16; n];
    let mut at = Vec::new();
    for tick in 1..=scenario.ticks {
        let truth = world.step_acting(actuation.actions_for(tick, &cells));
        cells.copy_from_slice(truth.cells);
        let bits = truth.collided.to_vec();
        let controlled = control.controlled.as_ref().expect("computed");
        let mu = DVector::from_column_slice(controlled.at(tick).0);
        let phi = plain.collision_probability(&mu);
        for r in 0..n {
            let post: &[f64] = match estimator {
                Estimator::Forward => {
                    // TEMPER=a: a robot that did not move since its last bit weighs the
                    // new one by the power a (its bits are correlated through its cell's
                    // persistent crowd).
                    let parked = tick > 1 && pending[r].applying_after(tick - 1).stays();
                    let alpha = if parked { temper } else { 1.0 };
                    let likelihood: Vec<f64> = phi
                        .iter()
                        .map(|p| if bits[r] { *p } else { 1.0 - p })
                        .map(|l| if alpha == 1.0 { l } else { l.powf(alpha) })
                        .collect();
                    forward_update(
                        &predictions[r * m..(r + 1) * m],
                        &mut posteriors[r * m..(r + 1) * m],
                        &likelihood,
                    );
                    &posteriors[r * m..(r + 1) * m]
                }
                Estimator::Crowding { .. } => {
                    crowding[r].observe(phi.as_slice(), &levels, bits[r]);
                    &crowding[r].cells
                }
            };
            let action = if lookahead {
                let look = look_ahead(
                    post,
                    &pending[r],
                    tick,
                    control.actuation_delay,
                    &transition,
                );
                home[r].decide(&look)
            } else {
                home[r].decide(post)
            };
            let action = match gain {
                Some(g) => {
                    move_on_anyway(g, action, post, control.targets[r] as usize, &transition)
                }
                None => action,
            };
            pending[r].record(tick, action);
            actuation.take_in(tick, r, action);
            let applies = pending[r].applying_after(tick).stays();
            match estimator {
                Estimator::Forward => {
                    let (post, pred) = (
                        &posteriors[r * m..(r + 1) * m],
                        &mut predictions[r * m..(r + 1) * m],
                    );
                    predict(&transition, post, pred, applies);
                }
                Estimator::Crowding { renew, .. } => {
                    crowding[r].predict(&transition, &levels, renew, applies)
                }
            }
        }
        at.push(f64::from(at_target(&cells, &control.targets)) / n as f64);
    }
    let half = &at[at.len() / 2..];
    half.iter().sum::<f64>() / half.len() as f64
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "ring10-home".into());
    let first: u64 = args.next().map_or(Ok(1), |s| s.parse())?;
    let last: u64 = args.next().map_or(Ok(10), |s| s.parse())?;
    let overrides = Overrides {
        occupancy: Some(Occupancy::Controlled),
        ..Overrides::default()
    };
    let scenario = Scenario::load(&name, overrides)?;
    let mut variants: Vec<(String, StayRule, Estimator)> = vec![(
        "argmax, forward".into(),
        StayRule::Argmax,
        Estimator::Forward,
    )];
    for p in [0.2, 0.25, 0.3, 0.35, 0.4] {
        variants.push((
            format!("posterior >= {p}, forward"),
            StayRule::PosteriorAtLeast(p),
            Estimator::Forward,
        ));
    }
    for enter in [0.2, 0.25, 0.3, 0.35, 0.4] {
        for keep in [0.02, 0.05, 0.1, 0.15, 0.2] {
            variants.push((
                format!("hysteresis {enter}/{keep}, forward"),
                StayRule::Hysteresis { enter, keep },
                Estimator::Forward,
            ));
        }
    }
    let best = StayRule::Hysteresis {
        enter: std::env::var("ENTER").map_or(0.25, |v| v.parse().unwrap()),
        keep: std::env::var("KEEP").map_or(0.15, |v| v.parse().unwrap()),
    };
    for spread in [0.2, 0.35, 0.5] {
        for renew in [0.01, 0.03, 0.1] {
            for (name, rule) in [("argmax", StayRule::Argmax), ("best hysteresis", best)] {
                variants.push((
                    format!("{name}, crowding spread {spread} renew {renew}"),
                    rule,
                    Estimator::Crowding { spread, renew },
                ));
            }
        }
    }
    let filter = std::env::var("ONLY").ok();
    for (label, stay, estimator) in variants {
        if filter
            .as_ref()
            .is_some_and(|f| !f.split('|').any(|part| label.contains(part)))
        {
            continue;
        }
        let values: Vec<f64> = (first..=last)
            .map(|seed| run(&scenario, seed, stay, estimator))
            .collect();
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        let sd = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>()
            / (values.len() as f64 - 1.0).max(1.0))
        .sqrt();
        println!("{mean:.3} ± {sd:.3}  {label}");
    }
    Ok(())
}
