//! What a shard checks in every estimate a robot sends: robots are programs of anyone's,
//! so nothing a robot says enters the run's statistics unchecked.

use serde::{Deserialize, Serialize};

use crate::messages::{EstimateMsg, MAX_CELLS, REJECTION_REASONS, StandIn};

/// How far a posterior's sum may be from 1 (it travels as `f32`).
pub const SUM_TOLERANCE: f32 = 1e-3;

/// Why a shard rejected an estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Rejection {
    /// `robot` is not the robot whose service it came on.
    WrongRobot,
    /// A tick the robot was never sent.
    NeverSentTick,
    /// A tick the robot had already answered.
    Duplicate,
    /// `estimate` is not a cell, `0..M`.
    EstimateOutOfRange,
    /// `cells` is not the run's `M`.
    WrongCellCount,
    /// The posterior has a NaN, an infinite or negative entry, an entry beyond `M`, or does
    /// not sum to 1 within [`SUM_TOLERANCE`].
    BadPosterior,
    /// `entropy` is NaN, negative or above `ln M`.
    BadEntropy,
    /// It claims to be a shard's stand-in (`stand_in` set, or process id 0).
    ForgedStandIn,
    /// `action` is no known code, or its heading is not a finite number.
    BadAction,
    /// More estimates in one sample than ticks a robot can have to answer (the window):
    /// the rest of the sample is not read.
    Flood,
}

impl Rejection {
    /// The stand-in a shard sends for a tick whose answer it rejected for this reason,
    /// which it carries in `estimate` (its [`Rejection::code`]), so a robots' host's
    /// rejections reach the run's report.
    pub fn stand_in(self, robot: u32, tick: u32) -> EstimateMsg {
        EstimateMsg {
            stand_in: StandIn::Rejected as u16,
            estimate: self.code(),
            ..EstimateMsg::missing(robot, tick)
        }
    }

    /// Why the shard rejected the answer `m` stands in for; `None` if it is no such
    /// stand-in or names no known reason.
    pub fn of_stand_in(m: &EstimateMsg) -> Option<Self> {
        m.is_rejected()
            .then(|| Self::from_code(m.estimate))
            .flatten()
    }

    /// Every reason, in the order reports list them.
    pub const ALL: [Rejection; REJECTION_REASONS] = [
        Rejection::WrongRobot,
        Rejection::NeverSentTick,
        Rejection::Duplicate,
        Rejection::EstimateOutOfRange,
        Rejection::WrongCellCount,
        Rejection::BadPosterior,
        Rejection::BadEntropy,
        Rejection::ForgedStandIn,
        Rejection::BadAction,
        Rejection::Flood,
    ];

    /// Its number on the wire (in a rejected stand-in's `estimate`): its place in [`ALL`](Self::ALL).
    pub fn code(self) -> u16 {
        Self::ALL
            .iter()
            .position(|r| *r == self)
            .expect("every reason is in ALL") as u16
    }

    /// The reason numbered `code`, if there is one.
    pub fn from_code(code: u16) -> Option<Self> {
        Self::ALL.get(usize::from(code)).copied()
    }
}

impl std::fmt::Display for Rejection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let name = serde_json::to_value(self).expect("a unit variant serialises");
        write!(f, "{}", name.as_str().expect("a unit variant is a string"))
    }
}

/// Checks what an estimate says about itself, for robot `robot` of a run of `cells` cells:
/// everything but whether its tick was sent or already answered, which only the shard
/// knows: [`check_sender`], then [`check_content`].
pub fn check_fields(m: &EstimateMsg, robot: u32, cells: usize) -> Result<(), Rejection> {
    check_sender(m, robot).and_then(|()| check_content(m, cells))
}

/// Whether a message names robot `robot`, whose service it came on. One that does not
/// answers nothing.
pub fn check_sender(m: &EstimateMsg, robot: u32) -> Result<(), Rejection> {
    if m.robot != robot {
        return Err(Rejection::WrongRobot);
    }
    Ok(())
}

/// What a hello must be: from robot `robot`, and no stand-in.
pub fn check_hello(m: &EstimateMsg, robot: u32) -> Result<(), Rejection> {
    check_sender(m, robot).and_then(|()| not_a_stand_in(m))
}

fn not_a_stand_in(m: &EstimateMsg) -> Result<(), Rejection> {
    if m.stand_in != StandIn::None as u16 || m.pid == 0 {
        return Err(Rejection::ForgedStandIn);
    }
    Ok(())
}

/// What an estimate from its own robot says, in a run of `cells` cells: no stand-in, a
/// cell, a distribution, an entropy. One that fails still answers its tick (badly).
pub fn check_content(m: &EstimateMsg, cells: usize) -> Result<(), Rejection> {
    not_a_stand_in(m)?;
    if usize::from(m.cells) != cells {
        return Err(Rejection::WrongCellCount);
    }
    if usize::from(m.estimate) >= cells {
        return Err(Rejection::EstimateOutOfRange);
    }
    let (valid, rest) = m.posterior.split_at(cells.min(MAX_CELLS));
    if valid.iter().any(|p| !p.is_finite() || *p < 0.0)
        || rest.iter().any(|p| *p != 0.0)
        || (valid.iter().sum::<f32>() - 1.0).abs() > SUM_TOLERANCE
    {
        return Err(Rejection::BadPosterior);
    }
    let most = (cells as f64).ln() + 1e-6;
    if !(m.entropy.is_finite() && (0.0..=most).contains(&m.entropy)) {
        return Err(Rejection::BadEntropy);
    }
    if m.action().is_none() {
        return Err(Rejection::BadAction);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn good() -> EstimateMsg {
        let mut m = EstimateMsg::hello(7, 4242);
        m.tick = 3;
        m.cells = 4;
        m.estimate = 1;
        m.posterior[..4].copy_from_slice(&[0.1, 0.6, 0.2, 0.1]);
        m.entropy = 1.0;
        m
    }

    #[test]
    fn a_well_formed_estimate_passes_and_each_kind_of_bad_field_is_named() {
        assert_eq!(check_fields(&good(), 7, 4), Ok(()));
        type Spoil = fn(&mut EstimateMsg);
        let cases: [(Spoil, Rejection); 13] = [
            (|m| m.robot = 8, Rejection::WrongRobot),
            (|m| m.stand_in = 2, Rejection::ForgedStandIn),
            (|m| m.pid = 0, Rejection::ForgedStandIn),
            (|m| m.cells = 5, Rejection::WrongCellCount),
            (|m| m.estimate = 4, Rejection::EstimateOutOfRange),
            (|m| m.posterior[2] = f32::NAN, Rejection::BadPosterior),
            (|m| m.posterior[0] = -0.1, Rejection::BadPosterior),
            (|m| m.posterior[1] = 0.7, Rejection::BadPosterior),
            (|m| m.posterior[9] = 0.01, Rejection::BadPosterior),
            (|m| m.entropy = f64::NAN, Rejection::BadEntropy),
            (|m| m.entropy = 1.5, Rejection::BadEntropy),
            (|m| m.action = 9, Rejection::BadAction),
            (
                |m| (m.action, m.heading) = (3, f32::INFINITY),
                Rejection::BadAction,
            ),
        ];
        for (spoil, reason) in cases {
            let mut m = good();
            spoil(&mut m);
            assert_eq!(check_fields(&m, 7, 4), Err(reason), "{m:?}");
        }
        assert_eq!(Rejection::BadPosterior.to_string(), "bad-posterior");
    }
}
