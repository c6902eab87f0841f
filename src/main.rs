//! The `swarm` binary: the launcher and every process of a swarm run (the library's
//! [`swarm::main`]). One binary, so a launcher never starts a stale or missing robot build.

fn main() -> std::process::ExitCode {
    swarm::main()
}
