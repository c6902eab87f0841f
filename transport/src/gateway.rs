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

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use swarm_wire::control::Status;
use swarm_wire::spec::{Claims, GatewaySide, GatewaySpec, HostClaim};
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
/// `lease` is how long a silent link lives: after that, zenoh closes it and the other
/// side's liveliness tokens vanish (keep-alives go four times a lease).
pub fn open_session(
    endpoint: &str,
    listen: bool,
    lease: Duration,
) -> Result<zenoh::Session, Error> {
    let mut config = zenoh::Config::default();
    let set = |config: &mut zenoh::Config, key: &str, value: &str| {
        config
            .insert_json5(key, value)
            .map_err(|e| -> Error { format!("zenoh setting {key}: {e}").into() })
    };
    set(&mut config, "mode", "\"peer\"")?;
    set(&mut config, "scouting/multicast/enabled", "false")?;
    set(
        &mut config,
        "transport/link/tx/lease",
        &lease.as_millis().max(100).to_string(),
    )?;
    set(&mut config, "transport/link/tx/keep_alive", "4")?;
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

/// How long a silent link lives before the other side counts as gone: the run's robot
/// deadline `D`, so that a lost robots' host is treated like a robot that stopped answering.
pub fn link_lease(spec: &RunSpec) -> Duration {
    Duration::from_secs_f64(spec.deadline_s)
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
/// launcher must know (ready, a robots' host joined or was lost, progress).
pub fn run(
    spec: &RunSpec,
    stop: StopRequested,
    status: &mut dyn FnMut(Status),
) -> Result<bool, Error> {
    let gateway = spec.gateway.as_ref().ok_or("the run spec has no gateway")?;
    match &gateway.side {
        GatewaySide::Listen { endpoint } => run_side(spec, gateway, endpoint, stop, status),
        GatewaySide::Connect {
            endpoint,
            link_run,
            host,
        } => {
            let share = gateway
                .hosts
                .first()
                .ok_or("a robots' host's gateway spec names no share")?;
            let shards = share.shards.first..share.shards.last + 1;
            host_side(spec, endpoint, link_run, host, shards, stop, status)
        }
    }
}

/// The name of the robots' host whose liveliness token `key` is (`swarm/<run>/host/<name>`).
fn host_name(key: &str) -> String {
    key.rsplit('/').next().unwrap_or("?").to_string()
}

/// The gateway on the run's host: it admits one robots' host per share, stands in for all
/// their shards toward the world and the monitor, and for a lost host's robots.
fn run_side(
    spec: &RunSpec,
    gateway: &GatewaySpec,
    endpoint: &str,
    stop: StopRequested,
    status: &mut dyn FnMut(Status),
) -> Result<bool, Error> {
    let run = spec.run.clone();
    let limits: Limits = spec.limits();
    let ticks = spec.ticks();
    let mut answers = Answers::new(gateway);
    let remote = answers.remote.clone();
    let session = open_session(endpoint, true, link_lease(spec))?;
    let _alive = session
        .liveliness()
        .declare_token(keys::run_alive(&run))
        .wait()
        .map_err(zerr("liveliness token"))?;
    let claims = Arc::new(Mutex::new(Claims::new(gateway)));
    let _plan = {
        let (plan, claims, gateway) = (spec.to_json(), claims.clone(), gateway.clone());
        session
            .declare_queryable(keys::plan(&run))
            .callback(move |query| {
                let claim = query
                    .payload()
                    .and_then(|p| serde_json::from_slice::<HostClaim>(&p.to_bytes()).ok());
                let answer = match claim {
                    None => Err(
                        "a robots' host must say its name and robots (a `swarm host` \
                                 of another version?)"
                            .to_string(),
                    ),
                    Some(claim) => {
                        let mut claims = claims.lock().unwrap_or_else(|p| p.into_inner());
                        claims.admit(&gateway, &claim).map_err(|why| {
                            tracing::warn!("refused robots' host {}: {why}", claim.name);
                            why
                        })
                    }
                };
                let _ = match answer {
                    Ok(_) => query.reply(query.key_expr().clone(), plan.clone()).wait(),
                    Err(why) => query.reply_err(why).wait(),
                };
            })
            .wait()
            .map_err(zerr("plan queryable"))?
    };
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
    let batches = StandInBatches::create(&run, &remote, limits)?;
    // Per remote shard, the highest tick whose bits went onto the link.
    let sent: Arc<Vec<AtomicU32>> = Arc::new(remote.iter().map(|_| AtomicU32::new(0)).collect());
    let done = Arc::new(AtomicBool::new(false));

    let mut down = Vec::new();
    for (i, shard) in remote.iter().copied().enumerate() {
        let (session, run, sent, done, stop) = (
            session.clone(),
            run.clone(),
            sent.clone(),
            done.clone(),
            stop.clone(),
        );
        down.push(std::thread::spawn(move || -> Result<(), Error> {
            let ports = StandInBits::create(&run, shard, limits)?;
            let publisher = reliable_publisher(&session, keys::bits(&run, shard))?;
            let mut buf = Vec::new();
            let slot = &sent[i];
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

    let mut batch = Vec::new();
    let result = loop {
        if stop() {
            break Ok(false);
        }
        if answers.answered.iter().all(|t| *t >= ticks) {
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
            let name = host_name(sample.key_expr().as_str());
            let share = claims
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .share_of(&name);
            let Some(share) = share else {
                tracing::warn!(
                    "robots' host {name} is on the link but was not admitted to this run"
                );
                continue;
            };
            let robots = gateway.hosts[share].robots;
            match sample.kind() {
                SampleKind::Put if answers.lost[share] => tracing::warn!(
                    "robots' host {name} (robots {robots}) is back after it was counted lost; \
                     its robots stay lost"
                ),
                SampleKind::Put => {
                    tracing::info!("robots' host {name} (robots {robots}) joined");
                    status(Status::HostJoined {
                        name,
                        share: share as u32,
                    });
                }
                SampleKind::Delete if !answers.lost[share] => {
                    // What the host sent before it left is still queued: take it first. A
                    // host that has answered every tick finished; it is not lost.
                    while let Ok(Some(sample)) = estimates.try_recv() {
                        answers.take(&sample.payload().to_bytes(), &mut batch, &batches)?;
                    }
                    if answers.share_done(share, ticks) {
                        tracing::info!("robots' host {name} (robots {robots}) finished");
                        continue;
                    }
                    answers.lost[share] = true;
                    let from = answers.first_unanswered(share);
                    tracing::warn!(
                        "robots' host {name} (robots {robots}) is gone from tick {from} on"
                    );
                    status(Status::HostLost {
                        share: share as u32,
                        tick: from,
                    });
                }
                SampleKind::Delete => {}
            }
        }
        answers.stand_in_for_lost(&sent, limits, &mut batch, &batches)?;
        let wait = if answers.lost.iter().any(|l| *l) {
            Duration::from_millis(1)
        } else {
            Duration::from_millis(50)
        };
        match estimates.recv_timeout(wait) {
            Ok(Some(sample)) => answers.take(&sample.payload().to_bytes(), &mut batch, &batches)?,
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

/// What the run's gateway knows of each remote shard's answers (index `i` of
/// `remote`) and of each share's host.
struct Answers {
    remote: Vec<u32>,
    share_of: Vec<usize>,
    /// The last tick whose batch reached the monitor.
    answered: Vec<u32>,
    /// Whether the shard's hello reached the monitor.
    helloed: Vec<bool>,
    /// Per share: its host is gone and its robots are stood in for.
    lost: Vec<bool>,
}

impl Answers {
    /// Nothing answered yet for the remote shards of `gateway`.
    fn new(gateway: &GatewaySpec) -> Self {
        let (remote, share_of): (Vec<u32>, Vec<usize>) =
            gateway.remote_shards().into_iter().unzip();
        Self {
            answered: vec![0; remote.len()],
            helloed: vec![false; remote.len()],
            lost: vec![false; gateway.hosts.len()],
            remote,
            share_of,
        }
    }

    /// Stands in, toward the monitor, for every tick the world has sent (`sent`, per
    /// remote shard) a lost host's shards and no one will answer.
    fn stand_in_for_lost(
        &mut self,
        sent: &[AtomicU32],
        limits: Limits,
        batch: &mut Vec<EstimateMsg>,
        batches: &StandInBatches,
    ) -> Result<(), Error> {
        for (i, shard) in self.remote.iter().copied().enumerate() {
            if !self.lost[self.share_of[i]] {
                continue;
            }
            let robots = limits.shard_robots(shard);
            if !self.helloed[i] {
                batch.clear();
                batch.extend(robots.clone().map(|r| EstimateMsg::missing(r, HELLO_TICK)));
                batches.publish(EstimateBatchHeader::new(HELLO_TICK, shard, 0), batch)?;
                self.helloed[i] = true;
            }
            let through = sent[i].load(Ordering::Acquire);
            while self.answered[i] < through {
                let tick = self.answered[i] + 1;
                batch.clear();
                batch.extend(robots.clone().map(|r| EstimateMsg::missing(r, tick)));
                batches.publish(EstimateBatchHeader::new(tick, shard, 0), batch)?;
                self.answered[i] = tick;
            }
        }
        Ok(())
    }

    /// Hands the monitor one batch from the link, unless its host is counted lost (its
    /// robots are stood in for already).
    fn take(
        &mut self,
        payload: &[u8],
        batch: &mut Vec<EstimateMsg>,
        batches: &StandInBatches,
    ) -> Result<(), Error> {
        let h = bytes::decode_batch(payload, batch)?;
        let i = self
            .remote
            .iter()
            .position(|k| *k == h.shard)
            .ok_or_else(|| format!("a batch of shard {}, which is not remote", h.shard))?;
        if self.lost[self.share_of[i]] {
            return Ok(());
        }
        batches.publish(h, batch)?;
        if h.tick == HELLO_TICK {
            self.helloed[i] = true;
        } else {
            self.answered[i] = h.tick;
        }
        Ok(())
    }

    fn shards_of(&self, share: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.remote.len()).filter(move |i| self.share_of[*i] == share)
    }

    /// Whether share `share` answered every one of `ticks` ticks.
    fn share_done(&self, share: usize, ticks: u32) -> bool {
        self.shards_of(share).all(|i| self.answered[i] >= ticks)
    }

    /// The first tick share `share` has not answered on every shard.
    fn first_unanswered(&self, share: usize) -> u32 {
        self.shards_of(share)
            .map(|i| self.answered[i])
            .min()
            .unwrap_or(0)
            + 1
    }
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
    let session = open_session(endpoint, false, link_lease(spec))?;
    let runs = session
        .liveliness()
        .declare_subscriber(keys::run_alive(&run))
        .history(true)
        .wait()
        .map_err(zerr("run liveliness"))?;
    // Only this host's shards' bits cross to it, each shard's in order, into one queue.
    let (bits_tx, bits_rx) = std::sync::mpsc::channel();
    let mut bits_in = Vec::new();
    for shard in shards.clone() {
        let tx = bits_tx.clone();
        bits_in.push(
            session
                .declare_subscriber(keys::bits(&run, shard))
                .callback(move |sample| {
                    let _ = tx.send((shard, sample));
                })
                .wait()
                .map_err(zerr("bits subscriber"))?,
        );
    }
    drop(bits_tx);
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
                let (shard, sample) = match bits_rx.recv_timeout(POLL) {
                    Ok(bits) => bits,
                    Err(std::sync::mpsc::RecvTimeoutError::Timeout) => continue,
                    Err(e) => return Err(format!("bits from the link: {e}").into()),
                };
                let payload = sample.payload().to_bytes();
                let (h, bits) = bytes::decode_bits(&payload)?;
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
    let mut finished_at: Option<Instant> = None;
    let started = Instant::now();
    let result = loop {
        if stop() {
            break Ok(false);
        }
        let mut run_gone = false;
        while let Ok(Some(sample)) = runs.try_recv() {
            match sample.kind() {
                SampleKind::Put => run_seen = true,
                SampleKind::Delete => run_gone = true,
            }
        }
        if forwarded.iter().all(|t| *t >= ticks) {
            // Every batch is on its way: stay on the link until the run, which leaves once
            // it has them all, is gone (or a lease has passed), so that closing this
            // session cannot cut off the last of them.
            let finished = *finished_at.get_or_insert_with(Instant::now);
            if run_gone || finished.elapsed() > link_lease(spec) {
                break Ok(true);
            }
            std::thread::sleep(Duration::from_millis(5));
            continue;
        }
        if down.is_finished() {
            break Err("the bits thread ended early".into());
        }
        if run_gone {
            break Err(format!(
                "the link to the run's host is gone (silent for {:.1} s, the link lease)",
                link_lease(spec).as_secs_f64()
            )
            .into());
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_share_is_done_only_when_each_of_its_shards_answered_every_tick() {
        // Shards 1 and 2 are share 0, shard 3 is share 1.
        let mut answers = Answers {
            remote: vec![1, 2, 3],
            share_of: vec![0, 0, 1],
            answered: vec![300, 299, 300],
            helloed: vec![true; 3],
            lost: vec![false; 2],
        };
        assert!(!answers.share_done(0, 300));
        assert_eq!(answers.first_unanswered(0), 300);
        assert!(answers.share_done(1, 300));
        answers.answered[1] = 300;
        assert!(answers.share_done(0, 300));
    }

    #[test]
    fn a_hosts_name_comes_from_its_liveliness_key() {
        assert_eq!(host_name(&keys::host("abc", "lab-2")), "lab-2");
    }
}

/// Why `swarm host` could not get its part of a run.
#[derive(Debug)]
pub enum AttachError {
    /// No run answered, or the link failed.
    Unreachable(String),
    /// The run answered and refused the claim (why, in the run's words).
    Refused(String),
}

/// Asks `endpoint` for the spec of the run listening there, claiming `claim`'s robots,
/// until the run answers or `timeout` passes (what `swarm host` does first).
pub fn fetch_spec(
    endpoint: &str,
    claim: &HostClaim,
    timeout: Duration,
) -> Result<RunSpec, AttachError> {
    let unreachable = |e: String| AttachError::Unreachable(e);
    let session = open_session(endpoint, false, Duration::from_secs(10))
        .map_err(|e| unreachable(e.to_string()))?;
    let asked = serde_json::to_vec(claim).map_err(|e| unreachable(e.to_string()))?;
    let deadline = Instant::now() + timeout;
    while Instant::now() < deadline {
        let replies = session
            .get(keys::ANY_PLAN)
            .payload(asked.clone())
            .timeout(Duration::from_secs(1))
            .wait()
            .map_err(|e| unreachable(format!("asking {endpoint} for its run: {e}")))?;
        if let Ok(reply) = replies.recv() {
            match reply.result() {
                Ok(sample) => {
                    let text = String::from_utf8_lossy(&sample.payload().to_bytes()).into_owned();
                    return RunSpec::from_json(&text).map_err(|e| {
                        unreachable(format!(
                            "the run on {endpoint} sent a spec this swarm cannot use: {e}"
                        ))
                    });
                }
                Err(refusal) => {
                    let why = String::from_utf8_lossy(&refusal.payload().to_bytes()).into_owned();
                    return Err(AttachError::Refused(format!(
                        "the run on {endpoint} refused this host: {why}"
                    )));
                }
            }
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    Err(unreachable(format!(
        "no run answered on {endpoint} within {:.0} s (start it with `swarm run --listen {endpoint} --remote-robots ...`)",
        timeout.as_secs_f64()
    )))
}
