//! Warnings that would come once per robot (a robot program that fails for every robot
//! of a swarm of thousands): the first few name their robot, the rest are counted and
//! summed up once, so that the log stays readable and nothing goes unsaid.

/// Robots named in warnings of one kind before the rest are only counted.
pub const NAMED: u32 = 10;

/// The warnings of one kind so far.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RepeatedWarning {
    named: u32,
    unnamed: u32,
}

impl RepeatedWarning {
    /// Whether this warning is to be given (one of the first [`NAMED`]); otherwise it is
    /// counted for the summary.
    pub fn give(&mut self) -> bool {
        if self.named < NAMED {
            self.named += 1;
            true
        } else {
            self.unnamed += 1;
            false
        }
    }

    /// Warnings counted and not given.
    pub fn unnamed(&self) -> u32 {
        self.unnamed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_ten_warnings_are_given_and_the_rest_only_counted() {
        let mut w = RepeatedWarning::default();
        let given = (0..25).filter(|_| w.give()).count();
        assert_eq!((given, w.unnamed()), (10, 15));
    }
}
