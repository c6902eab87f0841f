//! `view_flood HOST:PORT IDLE STREAMS`: a client that floods a live view (for
//! `tests/live_access.rs`). It opens IDLE connections that send nothing, then asks for
//! STREAMS event streams (`GET /events`), keeps every connection it got, prints one line
//!
//! ```text
//! idle_connected 4000 idle_failed 0 streams_open 3 streams_refused 497 streams_failed 0
//! ```
//!
//! and holds everything open until its standard input closes. One process can hold only
//! as many connections as its open-file limit allows (20,000 here), so a test runs several.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;

/// How long one connection attempt may take (a full accept queue makes the kernel retry
/// the handshake; a refusal is not a hang).
const CONNECT_TIMEOUT: Duration = Duration::from_secs(10);

#[derive(Default)]
struct Tally {
    idle_connected: usize,
    idle_failed: usize,
    streams_open: usize,
    streams_refused: usize,
    streams_failed: usize,
}

/// Asks for an event stream; the connection when the view answered `200`.
fn ask_for_events(addr: SocketAddr, tally: &mut Tally) -> Option<TcpStream> {
    let Ok(mut stream) = TcpStream::connect_timeout(&addr, CONNECT_TIMEOUT) else {
        tally.streams_failed += 1;
        return None;
    };
    let request = format!("GET /events HTTP/1.1\r\nHost: {addr}\r\n\r\n");
    let mut head = [0u8; 12];
    let answered = stream.set_read_timeout(Some(CONNECT_TIMEOUT)).is_ok()
        && stream.write_all(request.as_bytes()).is_ok()
        && stream.read_exact(&mut head).is_ok();
    if !answered {
        tally.streams_failed += 1;
        return None;
    }
    if head.starts_with(b"HTTP/1.1 200") {
        tally.streams_open += 1;
        Some(stream)
    } else {
        tally.streams_refused += 1;
        None
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: view_flood HOST:PORT IDLE STREAMS";
    let [addr, idle, streams] = args.as_slice() else {
        panic!("{usage}");
    };
    let addr: SocketAddr = addr.parse().expect(usage);
    let idle: usize = idle.parse().expect(usage);
    let streams: usize = streams.parse().expect(usage);
    // Every connection is a descriptor: use the whole hard limit.
    let limit = rustix::process::getrlimit(rustix::process::Resource::Nofile);
    rustix::process::setrlimit(
        rustix::process::Resource::Nofile,
        rustix::process::Rlimit {
            current: limit.maximum,
            maximum: limit.maximum,
        },
    )
    .expect("raising the soft open-file limit to the hard one");

    let mut tally = Tally::default();
    let mut held = Vec::with_capacity(idle + streams);
    for _ in 0..idle {
        match TcpStream::connect_timeout(&addr, CONNECT_TIMEOUT) {
            Ok(s) => {
                tally.idle_connected += 1;
                held.push(s);
            }
            Err(_) => tally.idle_failed += 1,
        }
    }
    for _ in 0..streams {
        held.extend(ask_for_events(addr, &mut tally));
    }
    println!(
        "idle_connected {} idle_failed {} streams_open {} streams_refused {} streams_failed {}",
        tally.idle_connected,
        tally.idle_failed,
        tally.streams_open,
        tally.streams_refused,
        tally.streams_failed
    );
    std::io::stdout().flush().expect("stdout");
    // Hold every connection until the test lets go.
    let _ = std::io::stdin().read_to_end(&mut Vec::new());
    drop(held);
}
