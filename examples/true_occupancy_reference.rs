//! The upper mark for emission models under control: `home` robots on a controlled
//! scenario whose emission uses the swarm's *true* occupancy of every tick (which no real
//! robot can know), against the same controller with the controlled mean field and with
//! the open-loop occupancy. Everything else is the runtime's own arithmetic: the world, the
//! filter steps, the stay rule and the actuation delay.
//! `cargo run --release --example true_occupancy_reference [SCENARIO] [SEEDS]`

use nalgebra::DVector;
use swarm_config::{Occupancy, Overrides, Scenario};
use swarm_robot::filter::{SparseTransition, forward_update, predict};
use swarm_robot::{EmissionModel, HomeController, PendingActions, mean_field};
use swarm_world::control::{Actuation, at_target};

/// Mean fraction at target over the second half, with the occupancy `occupancy(tick, true
/// occupancy)` in the emission.
fn run(scenario: &Scenario, seed: u64, mode: &str) -> f64 {
    let model = mean_field::with_controlled_occupancy(scenario.model.clone(), scenario.ticks);
    let control = model.control.clone().expect("a scenario with control");
    let plain = model.clone().with_control(None);
    let (n, m) = (model.robots, model.cells());
    let transition = SparseTransition::new(model.transition_matrix());
    let mut predictions = model.initial.repeat(n);
    let mut posteriors = predictions.clone();
    let mut pending = vec![PendingActions::new(control.actuation_delay); n];
    let mut home: Vec<HomeController> = (0..n).map(|r| HomeController::of(&control, r)).collect();
    let mut world = swarm_world::World::new(scenario, seed);
    let mut actuation = Actuation::new(scenario);
    let mut open_loop = EmissionModel::new(&plain);
    let mut cells = vec![0u16; n];
    let mut at = Vec::new();
    for tick in 1..=scenario.ticks {
        let truth = world.step_acting(actuation.actions_for(tick, &cells));
        cells.copy_from_slice(truth.cells);
        let bits = truth.collided.to_vec();
        let mu = match mode {
            "true" => {
                let mut counts = DVector::zeros(m);
                cells.iter().for_each(|c| counts[usize::from(*c)] += 1.0);
                counts / n as f64
            }
            "controlled" => {
                let c = control.controlled.as_ref().expect("computed");
                DVector::from_column_slice(c.at(tick).0)
            }
            _ => {
                open_loop.advance_to(tick);
                open_loop.occupancy().clone()
            }
        };
        let phi = plain.collision_probability(&mu);
        for r in 0..n {
            let likelihood: Vec<f64> = phi
                .iter()
                .map(|p| if bits[r] { *p } else { 1.0 - p })
                .collect();
            let (post, pred) = (
                &mut posteriors[r * m..(r + 1) * m],
                &mut predictions[r * m..(r + 1) * m],
            );
            forward_update(pred, post, &likelihood);
            let action = home[r].decide(post);
            pending[r].record(tick, action);
            actuation.take_in(tick, r, action);
            predict(
                &transition,
                post,
                pred,
                pending[r].applying_after(tick).stays(),
            );
        }
        at.push(f64::from(at_target(&cells, &control.targets)) / n as f64);
    }
    let half = &at[at.len() / 2..];
    half.iter().sum::<f64>() / half.len() as f64
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "ring10-home".into());
    let seeds: u64 = args.next().map_or(Ok(10), |s| s.parse())?;
    let overrides = Overrides {
        occupancy: Some(Occupancy::Controlled),
        ..Overrides::default()
    };
    let scenario = Scenario::load(&name, overrides)?;
    println!("seed  open-loop  controlled  true (cheating)");
    let mut sums = [0.0; 3];
    for seed in 1..=seeds {
        let row: Vec<f64> = ["open-loop", "controlled", "true"]
            .iter()
            .map(|mode| run(&scenario, seed, mode))
            .collect();
        sums.iter_mut().zip(&row).for_each(|(s, v)| *s += v);
        println!(
            "{seed:>4}  {:>9.3}  {:>10.3}  {:>15.3}",
            row[0], row[1], row[2]
        );
    }
    let k = seeds as f64;
    println!(
        "mean  {:>9.3}  {:>10.3}  {:>15.3}",
        sums[0] / k,
        sums[1] / k,
        sums[2] / k
    );
    Ok(())
}
