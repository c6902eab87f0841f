//! The live view's hold on a run's pace: pause, resume, one tick at a time, a tick rate.
//! The page posts a [`PaceCommand`]; the monitor reads the [`PaceState`] every time it
//! looks and hands it to the world with its progress, and the world holds its next tick
//! or lets it out. Pacing changes when ticks happen, never what they hold.

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};

use serde::{Deserialize, Serialize};

/// The slowest rate the page may ask for, ticks per second (the monitor raises it further
/// to one tick per `--deadline` where that is shorter than a second).
pub const MIN_TICKS_PER_S: f64 = 1.0;
/// The fastest rate the page may ask for, ticks per second.
pub const MAX_TICKS_PER_S: f64 = 10_000.0;

/// A rate the page may not ask for.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("ticks_per_s: {0} is not within {MIN_TICKS_PER_S}..={MAX_TICKS_PER_S}")]
pub struct RateOutOfRange(pub f64);

/// What the page may ask of the run's pace (the JSON body of `POST /pace`).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(tag = "action", rename_all = "lowercase")]
pub enum PaceCommand {
    /// Hold every tick from the next on.
    Pause,
    /// Let the ticks go again.
    Resume,
    /// While paused: let exactly one more tick out (ignored while running).
    Step,
    /// At most `ticks_per_s` ticks a second; `null` goes back to the run's own pace.
    Rate {
        /// Ticks per second, [`MIN_TICKS_PER_S`] to [`MAX_TICKS_PER_S`].
        ticks_per_s: Option<f64>,
    },
}

/// The pace the view asks for, as the monitor hands it on.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PaceState {
    /// Whether ticks are held.
    pub paused: bool,
    /// Single steps asked for since the run began.
    pub steps: u32,
    /// The rate asked for in thousandths of a tick per second; 0: the run's own.
    pub tick_rate_millihertz: u32,
}

/// The pace the view asks for, shared between the server's thread and the monitor.
#[derive(Debug, Default)]
pub struct PaceControl {
    paused: AtomicBool,
    steps: AtomicU32,
    tick_rate_millihertz: AtomicU32,
}

impl PaceControl {
    /// Takes in `command`; a rate out of range is refused.
    pub fn apply(&self, command: PaceCommand) -> Result<(), RateOutOfRange> {
        match command {
            PaceCommand::Pause => self.paused.store(true, Ordering::Release),
            PaceCommand::Resume => self.paused.store(false, Ordering::Release),
            PaceCommand::Step => {
                if self.paused.load(Ordering::Acquire) {
                    self.steps.fetch_add(1, Ordering::AcqRel);
                }
            }
            PaceCommand::Rate { ticks_per_s: None } => {
                self.tick_rate_millihertz.store(0, Ordering::Release);
            }
            PaceCommand::Rate {
                ticks_per_s: Some(rate),
            } => {
                if !(MIN_TICKS_PER_S..=MAX_TICKS_PER_S).contains(&rate) {
                    return Err(RateOutOfRange(rate));
                }
                let millihertz = (rate * 1000.0).round() as u32;
                self.tick_rate_millihertz
                    .store(millihertz, Ordering::Release);
            }
        }
        Ok(())
    }

    /// The pace asked for now.
    pub fn state(&self) -> PaceState {
        PaceState {
            paused: self.paused.load(Ordering::Acquire),
            steps: self.steps.load(Ordering::Acquire),
            tick_rate_millihertz: self.tick_rate_millihertz.load(Ordering::Acquire),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn command(json: &str) -> Result<PaceCommand, serde_json::Error> {
        serde_json::from_str(json)
    }

    #[test]
    fn steps_count_only_while_paused() {
        let pace = PaceControl::default();
        pace.apply(PaceCommand::Step).unwrap();
        assert_eq!(pace.state().steps, 0);
        pace.apply(PaceCommand::Pause).unwrap();
        pace.apply(PaceCommand::Step).unwrap();
        pace.apply(PaceCommand::Step).unwrap();
        assert_eq!(
            pace.state(),
            PaceState {
                paused: true,
                steps: 2,
                tick_rate_millihertz: 0
            }
        );
        pace.apply(PaceCommand::Resume).unwrap();
        assert!(!pace.state().paused);
    }

    #[test]
    fn a_rate_is_kept_in_thousandths_and_checked() {
        let pace = PaceControl::default();
        pace.apply(command(r#"{"action":"rate","ticks_per_s":2.5}"#).unwrap())
            .unwrap();
        assert_eq!(pace.state().tick_rate_millihertz, 2500);
        let refused = pace.apply(PaceCommand::Rate {
            ticks_per_s: Some(0.0),
        });
        assert!(refused.unwrap_err().to_string().contains("ticks_per_s"));
        assert!(
            pace.apply(PaceCommand::Rate {
                ticks_per_s: Some(f64::NAN)
            })
            .is_err()
        );
        pace.apply(command(r#"{"action":"rate","ticks_per_s":null}"#).unwrap())
            .unwrap();
        assert_eq!(pace.state().tick_rate_millihertz, 0);
    }

    #[test]
    fn the_page_may_send_only_the_four_commands() {
        assert_eq!(
            command(r#"{"action":"pause"}"#).unwrap(),
            PaceCommand::Pause
        );
        assert!(command(r#"{"action":"faster"}"#).is_err());
        assert!(command("pause").is_err());
    }
}
