//! Exit codes. Which error gives which code is [`crate::error::Error::code`].

/// Input the program cannot use: a bad flag, scenario, path or machine limit.
pub const BAD_INPUT: u8 = 2;

/// A run stopped by SIGINT (128 + 2); SIGTERM gives 143, SIGHUP 129.
pub const INTERRUPTED: u8 = 130;

/// What `--listen` and `swarm host` say when the binary has no gateway.
pub const NO_ZENOH: &str = "{flag}: this swarm was built without the zenoh gateway; build it \
    with `cargo build --release --features zenoh` (or run `cargo run --release --features \
    zenoh -- ...`)";
