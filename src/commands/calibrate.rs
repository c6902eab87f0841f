//! `swarm calibrate`: measures a walk scenario's model (P, per-cell collision rate) on many
//! in-process runs and writes the model file the scenario references.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use swarm_config::{Motion, Overrides, Scenario};
use swarm_world::calibrate::calibrate;

use anyhow::Context as _;

use crate::cli::CalibrateArgs;
use crate::error::{Error, Result};

/// `swarm calibrate`.
pub fn run(args: CalibrateArgs) -> Result<()> {
    let scenario = Scenario::load_uncalibrated(&args.scenario, Overrides::default())
        .map_err(Error::bad_input)?;
    if !matches!(scenario.motion, Motion::Walk(_)) {
        return Err(Error::bad_input(format!(
            "{}: field `motion.mode`: calibration measures walk scenarios; markov \
             scenarios state P themselves",
            args.scenario
        )));
    }
    let out = args
        .out
        .clone()
        .or_else(|| scenario.calibration_path())
        .expect("walk scenarios name a calibration file");
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty())
        && !parent.is_dir()
    {
        return Err(Error::bad_input(format!(
            "--out {}: {} is not a directory",
            out.display(),
            parent.display()
        )));
    }

    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::new(u64::from(args.runs))
    } else {
        ProgressBar::with_draw_target(Some(u64::from(args.runs)), ProgressDrawTarget::hidden())
    };
    bar.set_style(
        ProgressStyle::with_template("calibrating [{bar:40}] {pos}/{len} runs  eta {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let cal = calibrate(&scenario, args.runs, args.seed, |done| {
        bar.set_position(u64::from(done))
    });
    bar.finish_and_clear();

    crate::output::write_atomic(&out, cal.to_toml().as_bytes())
        .with_context(|| format!("writing {}", out.display()))?;
    say!(
        "{}: {} runs x {} ticks x {} robots",
        scenario.name,
        cal.runs,
        cal.ticks_per_run,
        cal.robots
    );
    say!("cell  visits      Prob(bit=1 | cell)   P(stay)");
    for j in 0..cal.visits.len() {
        say!(
            "{j:<5} {:<11} {:<20.4} {:.4}",
            cal.visits[j],
            cal.collision_rate[j],
            cal.transition[j][j]
        );
    }
    say!(
        "mutual information bit/cell: {:.2} millibit per interval",
        1000.0 * cal.mutual_information_bits
    );
    say!("wrote {}", out.display());
    Ok(())
}
