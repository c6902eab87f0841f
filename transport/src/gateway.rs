//! The zenoh gateway (feature `zenoh`): the bridge between one host's iceoryx2 services and the zenoh link
//! between hosts. Robots never see it: they keep talking to their local shard.
//!
//! On the run's host (`--listen`) the gateway takes the place of the remote shards: it
//! reads their bits from the world and publishes them on `swarm/<run>/shard/<k>/bits`, and
//! hands the monitor the estimate batches that come back on
//! `swarm/<run>/shard/<k>/estimates`. On a robots' host (`--connect`) it takes the place of
//! the world and the monitor for the local shards, in that host's own iceoryx2 namespace.
//! One message per shard and tick each way; zenoh's reliable, blocking publication keeps
//! them in order and never drops one, so a stalled link holds the world back through the
//! window like a slow robot would.
//!
//! Liveliness tokens tell each side whether the other is there: `swarm/<run>/run` for the
//! run's host and `swarm/<run>/host/<name>` for a robots' host. When a robots' host goes
//! away, the gateway on the run's host stands in for its robots (missing estimates, which
//! the monitor counts as lost) and says so on its status line, and the run goes on.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::time::{Duration, Instant};

use swarm_wire::control::Status;
use swarm_wire::spec::GatewaySide;
use swarm_wire::{EstimateBatchHeader, EstimateMsg, HELLO_TICK, RunSpec, bytes, keys};
use zenoh::Wait;
use zenoh::qos::CongestionControl;
use zenoh::sample::SampleKind;

use crate::{Error, HostBatches, HostBits, Limits, StandInBatches, StandInBits};

/// How long the gateway blocks in one wait before it looks at its stop flag again.
const POLL: Duration = Duration::from_millis(100);

/// Tells the gateway to stop (a signal arrived); polled between waits.
pub type StopRequested = Arc<dyn Fn() -> bool + Send + Sync>;

fn zerr(context: &str) -> impl Fn(zenoh::Error) -> Error + '_ {
    move |e| format!("{context}: {e}").into()
}

/// A zenoh session in peer mode that listens on or connects to `endpoint` only (no
/// multicast discovery, so two runs on one network never find each other by accident).
pub fn open_session(endpoint: &str, listen: bool) -> Result<zenoh::Session, Error> {
    let mut config = zenoh::Config::default();
    let set = |config: &mut zenoh::Config, key: &str, value: &str| {
        config
            .insert_json5(key, value)
            .map_err(|e| -> Error { format!("zenoh setting {key}: {e}").into() })
    };
    set(&mut config, "mode", "\"peer\"")?;
    set(&mut config, "scouting/multicast/enabled", "false")?;
    let endpoints = format!("[{}]", serde_json::Value::from(endpoint));
    if listen {
        set(&mut config, "listen/endpoints", &endpoints)?;
    } else {
        set(&mut config, "connect/endpoints", &endpoints)?;
        set(&mut config, "listen/endpoints", "[]")?;
    }
    zenoh::open(config)
        .wait()
        .map_err(|e| format!("zenoh on {endpoint}: {e}").into())
}

/// A publisher on `key` that blocks instead of dropping when the link is congested: the
/// messages of a run are never lost, and a stalled link holds the world back.
fn reliable_publisher(
    session: &zenoh::Session,
    key: String,
) -> Result<zenoh::pubsub::Publisher<'static>, Error> {
    session
        .declare_publisher(key.clone())
        .congestion_control(CongestionControl::Block)
        .wait()
        .map_err(|e| format!("publisher on {key}: {e}").into())
}

/// Runs the gateway of `spec` (which must have one) until the run ends: `Ok(true)` when
/// every tick crossed, `Ok(false)` when `stop` asked it to end. `status` hears what the
/// launcher must know (ready, the robots' host joined or was lost, progress).
pub fn run(
    spec: &RunSpec,
    stop: StopRequested,
    status: &mut dyn FnMut(Status),
) -> Result<bool, Error> {
    let gateway = spec.gateway.as_ref().ok_or("the run spec has no gateway")?;
    let shards = gateway.shards.first..gateway.shards.last + 1;
    match &gateway.side {
        GatewaySide::Listen { endpoint } => run_side(spec, endpoint, shards, stop, status),
        GatewaySide::Connect {
            endpoint,
            link_run,
            host,
        } => host_side(spec, endpoint, link_run, host, shards, stop, status),
    }
}

/// The gateway on the run's host.
fn run_side(
    spec: &RunSpec,
    endpoint: &str,
    shards: std::ops::Range<u32>,
    stop: StopRequested,
    status: &mut dyn FnMut(Status),
) -> Result<bool, Error> {
    let run = spec.run.clone();
    let limits: Limits = spec.limits();
    let ticks = spec.ticks();
    let session = open_session(endpoint, true)?;
    let _alive = session
        .liveliness()
        .declare_token(keys::run_alive(&run))
        .wait()
        .map_err(zerr("liveliness token"))?;
    let plan = spec.to_json();
    let _plan = session
        .declare_queryable(keys::plan(&run))
        .callback(move |query| {
            let _ = query.reply(query.key_expr().clone(), plan.clone()).wait();
        })
        .wait()
        .map_err(zerr("plan queryable"))?;
    let hosts = session
        .liveliness()
        .declare_subscriber(keys::all_hosts(&run))
        .history(true)
        .wait()
        .map_err(zerr("host liveliness"))?;
    let estimates = session
        .declare_subscriber(keys::all_estimates(&run))
        .wait()
        .map_err(zerr("estimates subscriber"))?;
    let batches = StandInBatches::create(&run, shards.clone(), limits)?;
    // Per remote shard, the highest tick whose bits went onto the link.
    let sent: Arc<Vec<AtomicU32>> = Arc::new(shards.clone().map(|_| AtomicU32::new(0)).collect());
    let done = Arc::new(AtomicBool::new(false));

    let mut down = Vec::new();
    for shard in shards.clone() {
        let (session, run, sent, done, stop) = (
            session.clone(),
            run.clone(),
            sent.clone(),
            done.clone(),
            stop.clone(),
        );
        let first = shards.start;
        down.push(std::thread::spawn(move || -> Result<(), Error> {
            let ports = StandInBits::create(&run, shard, limits)?;
            let publisher = reliable_publisher(&session, keys::bits(&run, shard))?;
            let mut buf = Vec::new();
            let slot = &sent[(shard - first) as usize];
            while slot.load(Ordering::Acquire) < ticks && !done.load(Ordering::Acquire) {
                if stop() {
                    return Ok(());
                }
                ports.wait(POLL)?;
                let mut error = None;
                ports.drain_bits(|header, bits| {
                    bytes::encode_bits(header, bits, &mut buf);
                    if let Err(e) = publisher.put(std::mem::take(&mut buf)).wait() {
                        error = Some(e);
                    }
                    slot.store(header.tick, Ordering::Release);
                })?;
                if let Some(e) = error {
                    return Err(format!("bits of shard {shard} onto the link: {e}").into());
                }
            }
            Ok(())
        }));
    }
    status(Status::Ready);

    let count = shards.len();
    // Per shard: the last tick whose batch reached the monitor, and whether its hello did.
    let mut answered = vec![0u32; count];
    let mut helloed = vec![false; count];
    let mut lost = false;
    let mut batch = Vec::new();
    let result = loop {
        if stop() {
            break Ok(false);
        }
        if answered.iter().all(|t| *t >= ticks) {
            break Ok(true);
        }
        if let Some(t) = down.iter().position(|d| d.is_finished()) {
            let handle = down.swap_remove(t);
            match handle.join() {
                Ok(Ok(())) => {}
                Ok(Err(e)) => break Err(e),
                Err(_) => break Err("a bits thread panicked".into()),
            }
        }
        while let Ok(Some(sample)) = hosts.try_recv() {
            let name = sample
                .key_expr()
                .as_str()
                .rsplit('/')
                .next()
                .unwrap_or("?")
                .to_string();
            match sample.kind() {
                SampleKind::Put => {
                    tracing::info!("robots' host {name} joined");
                    status(Status::HostJoined { name });
                }
                SampleKind::Delete if !lost => {
                    lost = true;
                    let from = answered.iter().min().copied().unwrap_or(0) + 1;
                    tracing::warn!("robots' host {name} is gone from tick {from} on");
                    status(Status::HostLost { tick: from });
                }
                SampleKind::Delete => {}
            }
        }
        if lost {
            // Stand in for every tick the world has sent and no one will answer.
            for (i, shard) in shards.clone().enumerate() {
                let robots = limits.shard_robots(shard);
                if !helloed[i] {
                    batch.clear();
                    batch.extend(robots.clone().map(|r| EstimateMsg::missing(r, HELLO_TICK)));
                    batches.publish(EstimateBatchHeader::new(HELLO_TICK, shard, 0), &batch)?;
                    helloed[i] = true;
                }
                let through = sent[i].load(Ordering::Acquire);
                while answered[i] < through {
                    let tick = answered[i] + 1;
                    batch.clear();
                    batch.extend(robots.clone().map(|r| EstimateMsg::missing(r, tick)));
                    batches.publish(EstimateBatchHeader::new(tick, shard, 0), &batch)?;
                    answered[i] = tick;
                }
            }
            std::thread::sleep(Duration::from_millis(1));
            continue;
        }
        match estimates.recv_timeout(Duration::from_millis(50)) {
            Ok(Some(sample)) => {
                let payload = sample.payload().to_bytes();
                let h = bytes::decode_batch(&payload, &mut batch)?;
                // Refuses a shard that is not remote, so the index below is in range.
                batches.publish(h, &batch)?;
                let i = (h.shard - shards.start) as usize;
                if h.tick == HELLO_TICK {
                    helloed[i] = true;
                } else {
                    answered[i] = h.tick;
                }
            }
            Ok(None) => {}
            Err(e) => break Err(format!("estimates from the link: {e}").into()),
        }
    };
    done.store(true, Ordering::Release);
    for handle in down {
        let _ = handle.join();
    }
    result
}

/// The gateway on a robots' host.
fn host_side(
    spec: &RunSpec,
    endpoint: &str,
    link_run: &str,
    name: &str,
    shards: std::ops::Range<u32>,
    stop: StopRequested,
    status: &mut dyn FnMut(Status),
) -> Result<bool, Error> {
    let local = spec.run.clone();
    let run = link_run.to_string();
    let limits = spec.limits();
    let ticks = spec.ticks();
    let session = open_session(endpoint, false)?;
    let runs = session
        .liveliness()
        .declare_subscriber(keys::run_alive(&run))
        .history(true)
        .wait()
        .map_err(zerr("run liveliness"))?;
    let bits_in = session
        .declare_subscriber(keys::all_bits(&run))
        .wait()
        .map_err(zerr("bits subscriber"))?;
    let mut publishers = Vec::new();
    for shard in shards.clone() {
        publishers.push(reliable_publisher(&session, keys::estimates(&run, shard))?);
    }
    let batches = HostBatches::create(&local, shards.clone(), limits)?;
    let done = Arc::new(AtomicBool::new(false));
    let down = {
        let (done, stop, local, shards) =
            (done.clone(), stop.clone(), local.clone(), shards.clone());
        std::thread::spawn(move || -> Result<(), Error> {
            let ports = HostBits::create(&local, shards.clone(), limits)?;
            while !done.load(Ordering::Acquire) && !stop() {
                let Some(sample) = bits_in
                    .recv_timeout(POLL)
                    .map_err(|e| format!("bits from the link: {e}"))?
                else {
                    continue;
                };
                let payload = sample.payload().to_bytes();
                let (h, bits) = bytes::decode_bits(&payload)?;
                let shard = shard_of(sample.key_expr().as_str())
                    .ok_or_else(|| format!("bits on {}", sample.key_expr()))?;
                if !shards.contains(&shard) {
                    continue;
                }
                if !ports.send(shard, h, bits)? {
                    return Err(
                        format!("tick {}: no local shard {shard} took its bits", h.tick).into(),
                    );
                }
            }
            Ok(())
        })
    };
    // Announce this host only once its ports are up, so the run's host never sends into
    // the void.
    let _token = session
        .liveliness()
        .declare_token(keys::host(&run, name))
        .wait()
        .map_err(zerr("liveliness token"))?;
    status(Status::Ready);

    let mut forwarded = vec![0u32; shards.len()];
    let mut reported = 0;
    let mut buf = Vec::new();
    let mut run_seen = false;
    let started = Instant::now();
    let result = loop {
        if stop() {
            break Ok(false);
        }
        if forwarded.iter().all(|t| *t >= ticks) {
            break Ok(true);
        }
        if down.is_finished() {
            break Err("the bits thread ended early".into());
        }
        while let Ok(Some(sample)) = runs.try_recv() {
            match sample.kind() {
                SampleKind::Put => run_seen = true,
                SampleKind::Delete => return Err("the run's host is gone".into()),
            }
        }
        if !run_seen && started.elapsed() > Duration::from_secs(30) {
            break Err(format!("no run {run} on the link").into());
        }
        batches.wait(POLL)?;
        let mut error = None;
        batches.drain(|h, batch| {
            bytes::encode_batch(h, batch, &mut buf);
            let i = (h.shard - shards.start) as usize;
            if let Err(e) = publishers[i].put(std::mem::take(&mut buf)).wait() {
                error = Some(e);
            }
            if h.tick != HELLO_TICK {
                forwarded[i] = h.tick;
            }
        })?;
        if let Some(e) = error {
            break Err(format!("estimates onto the link: {e}").into());
        }
        let progress = forwarded.iter().min().copied().unwrap_or(0);
        if progress > reported {
            status(Status::Progress { tick: progress });
            reported = progress;
        }
    };
    done.store(true, Ordering::Release);
    match down.join() {
        Ok(Err(e)) if result.is_ok() => return Err(e),
        Err(_) => return Err("the bits thread panicked".into()),
        _ => {}
    }
    result
}

/// `k` of `swarm/<run>/shard/<k>/bits`.
fn shard_of(key: &str) -> Option<u32> {
    let mut parts = key.rsplit('/');
    parts.next()?;
    parts.next()?.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_numbers_come_from_the_key() {
        assert_eq!(shard_of(&keys::bits("abc", 12)), Some(12));
        assert_eq!(shard_of("swarm/abc/run"), None);
    }
}

/// Asks `endpoint` for the spec of the run listening there until one answers or `timeout`
/// passes (what `swarm host` does first).
pub fn fetch_spec(endpoint: &str, timeout: Duration) -> Result<RunSpec, String> {
    let session = open_session(endpoint, false).map_err(|e| e.to_string())?;
    let deadline = Instant::now() + timeout;
    while Instant::now() < deadline {
        let replies = session
            .get(keys::ANY_PLAN)
            .timeout(Duration::from_secs(1))
            .wait()
            .map_err(|e| format!("asking {endpoint} for its run: {e}"))?;
        while let Ok(reply) = replies.recv() {
            if let Ok(sample) = reply.result() {
                let text = String::from_utf8_lossy(&sample.payload().to_bytes()).into_owned();
                return RunSpec::from_json(&text).map_err(|e| {
                    format!("the run on {endpoint} sent a spec this swarm cannot use: {e}")
                });
            }
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    Err(format!(
        "no run answered on {endpoint} within {:.0} s (start it with `swarm run --listen {endpoint} --remote-robots ...`)",
        timeout.as_secs_f64()
    ))
}
