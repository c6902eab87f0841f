//! Links the robot program the bench runs (`src/bin/swarm-sdk-robot.rs`) without PIE; every
//! other binary keeps the platform's default (position-independent, ASLR).

fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo::rustc-link-arg-bin=swarm-sdk-robot=-no-pie");
    }
    println!("cargo::rerun-if-changed=build.rs");
}
