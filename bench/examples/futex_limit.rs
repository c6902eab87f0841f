//! The bench's futex limit alone, for profiling it beside a run:
//! `cargo run --release -p swarm-bench --example futex_limit -- ROBOTS TICKS`.

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<u32>());
    let (Some(Ok(robots)), Some(Ok(ticks))) = (args.next(), args.next()) else {
        eprintln!("usage: futex_limit ROBOTS TICKS");
        std::process::exit(2);
    };
    match swarm_bench::futex::run(robots as usize, ticks) {
        Ok(rate) => println!("{robots} processes, {ticks} ticks: {rate:.0} wake-ups/s"),
        Err(e) => {
            eprintln!("futex_limit: {e}");
            std::process::exit(1);
        }
    }
}
