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

use swarm_wire::control::{Ending, Status};
use swarm_wire::spec::{Claims, Credential, GatewaySide, GatewaySpec, HostClaim};
use swarm_wire::{EstimateBatchHeader, EstimateMsg, HELLO_TICK, RunSpec, bytes, keys};
use zenoh::Wait;
use zenoh::qos::CongestionControl;
use zenoh::sample::SampleKind;

use crate::{Error, HostBatches, HostBits, Limits, StandInBatches, StandInBits};

/// How long the gateway blocks in one wait before it looks at its stop flag again.
const POLL: Duration = Duration::from_millis(100);

/// Tells the gateway to stop (a signal arrived); polled between waits.
pub type StopRequested = Arc<dyn Fn() -> bool + Send + Sync>;

/// The robots' hosts (by share) whose link the launcher asked the run's gateway to cut
/// since the last call (a fault injected from the live page).
pub type CutsAsked = Box<dyn FnMut() -> Vec<u32>>;

fn zerr(context: &str) -> impl Fn(zenoh::Error) -> Error + '_ {
    move |e| format!("{context}: {e}").into()
}

/// Which end of the link a session is, and how it proves or checks who is on the other.
#[derive(Debug, Clone, Copy)]
pub enum End<'a> {
    /// The run's end: listens, and admits only a peer whose user and password are in
    /// `dictionary` (one `user:password` line per share, zenoh's user/password
    /// authentication: a challenge answered with an HMAC, the password never sent).
    Listen {
        /// The dictionary file.
        dictionary: &'a std::path::Path,
    },
    /// A robots' host's end: connects, presenting `credential` (without one, the run's end
    /// refuses the link).
    Connect {
        /// The user and password the run handed out.
        credential: Option<&'a Credential>,
    },
}

/// A zenoh session in peer mode that listens on or connects to `endpoint` only (no
/// multicast discovery, so two runs on one network never find each other by accident),
/// authenticated as `end` says. `lease` is how long a silent link lives: after that,
/// zenoh closes it and the other side's liveliness tokens vanish (keep-alives go four
/// times a lease).
pub fn open_session(endpoint: &str, end: End, lease: Duration) -> Result<zenoh::Session, Error> {
    let mut config = zenoh::Config::default();
    let set = |config: &mut zenoh::Config, key: &str, value: &str| {
        config
            .insert_json5(key, value)
            .map_err(|e| -> Error { format!("zenoh setting {key}: {e}").into() })
    };
    let text = |value: &str| serde_json::Value::from(value).to_string();
    set(&mut config, "mode", "\"peer\"")?;
    set(&mut config, "scouting/multicast/enabled", "false")?;
    set(
        &mut config,
        "transport/link/tx/lease",
        &lease.as_millis().max(100).to_string(),
    )?;
    set(&mut config, "transport/link/tx/keep_alive", "4")?;
    let endpoints = format!("[{}]", text(endpoint));
    match end {
        End::Listen { dictionary } => {
            set(&mut config, "listen/endpoints", &endpoints)?;
            set(
                &mut config,
                "transport/auth/usrpwd/dictionary_file",
                &text(&dictionary.to_string_lossy()),
            )?;
        }
        End::Connect { credential } => {
            set(&mut config, "connect/endpoints", &endpoints)?;
            set(&mut config, "listen/endpoints", "[]")?;
            if let Some(c) = credential {
                set(&mut config, "transport/auth/usrpwd/user", &text(&c.user))?;
                set(
                    &mut config,
                    "transport/auth/usrpwd/password",
                    &text(&c.password),
                )?;
            }
        }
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

/// Runs the gateway of `spec` (which must have one) until the run ends: `Completed` when
/// every tick crossed, `Interrupted` when `stop` asked it to end. `status` hears what the
/// launcher must know (ready, a robots' host joined or was lost, progress).
pub fn run(
    spec: &RunSpec,
    stop: StopRequested,
    cuts: CutsAsked,
    status: &mut dyn FnMut(Status),
) -> Result<Ending, Error> {
    let gateway = spec.gateway.as_ref().ok_or("the run spec has no gateway")?;
    match &gateway.side {
        GatewaySide::Listen {
            endpoint,
            dictionary,
        } => run_side(spec, gateway, endpoint, dictionary, stop, cuts, status),
        GatewaySide::Connect {
            endpoint,
            link_run,
            host,
            credential,
        } => {
            let credential = Credential::read(credential)
                .map_err(|e| format!("the credential file {}: {e}", credential.display()))?;
            let share = gateway
                .hosts
                .first()
                .ok_or("a robots' host's gateway spec names no share")?;
            let shards = share.shards.first..share.shards.last + 1;
            let link = Link {
                endpoint,
                run: link_run,
                credential: &credential,
            };
            host_side(spec, link, host, shards, stop, status)
        }
    }
}

/// The run a robots' host links to: where, which run, with what credential.
#[derive(Debug, Clone, Copy)]
struct Link<'a> {
    endpoint: &'a str,
    run: &'a str,
    credential: &'a Credential,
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
    dictionary: &std::path::Path,
    stop: StopRequested,
    mut cuts: CutsAsked,
    status: &mut dyn FnMut(Status),
) -> Result<Ending, Error> {
    let run = spec.run.clone();
    let limits: Limits = spec.limits();
    let ticks = spec.ticks();
    let mut answers = Answers::new(gateway, limits, spec.scenario.model.cells());
    let remote = answers.remote.clone();
    let session = open_session(endpoint, End::Listen { dictionary }, link_lease(spec))?;
    let _alive = session
        .liveliness()
        .declare_token(keys::run_alive(&run))
        .wait()
        .map_err(zerr("liveliness token"))?;
    let claims = Arc::new(Mutex::new(Claims::new(gateway)));
    let _plan = serve_the_plan(&session, spec, gateway, claims.clone())?;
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
    let relay = BitsRelay {
        session: session.clone(),
        run: run.clone(),
        limits,
        ticks,
        // Per remote shard, the highest tick whose bits went onto the link.
        sent: Arc::new(remote.iter().map(|_| AtomicU32::new(0)).collect()),
        cut: Arc::new(remote.iter().map(|_| AtomicBool::new(false)).collect()),
        done: Arc::new(AtomicBool::new(false)),
        stop: stop.clone(),
    };
    let mut down: Vec<_> = (remote.iter().copied().enumerate())
        .map(|(i, shard)| relay.spawn(i, shard))
        .collect();
    status(Status::Ready);

    let link = RunSideLink {
        gateway,
        claims: &claims,
        estimates: &estimates,
        sent: &relay.sent,
        batches: &batches,
        ticks,
    };
    let mut batch = Vec::new();
    let result = loop {
        if stop() {
            break Ok(Ending::Interrupted);
        }
        if answers.answered.iter().all(|t| *t >= ticks) {
            break Ok(Ending::Completed);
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
            link.host_changed(&mut answers, &sample, &mut batch, status)?;
        }
        for share in cuts() {
            answers.cut(share as usize, &relay.cut, status);
        }
        answers.stand_in_for_lost(&relay.sent, limits, &mut batch, &batches)?;
        let wait = if answers.lost.iter().any(|l| *l) {
            Duration::from_millis(1)
        } else {
            Duration::from_millis(50)
        };
        match estimates.recv_timeout(wait) {
            Ok(Some(sample)) => link.take(&mut answers, &sample, &mut batch)?,
            Ok(None) => {}
            Err(e) => break Err(format!("estimates from the link: {e}").into()),
        }
    };
    relay.done.store(true, Ordering::Release);
    for handle in down {
        let _ = handle.join();
    }
    answers.report_rejected(status);
    result
}

/// Answers robots' hosts' queries for the run's plan: a host whose claim (name, robots)
/// [`Claims::admit`] admits gets the spec without its seed, any other an error saying why.
fn serve_the_plan(
    session: &zenoh::Session,
    spec: &RunSpec,
    gateway: &GatewaySpec,
    claims: Arc<Mutex<Claims>>,
) -> Result<zenoh::query::Queryable<()>, Error> {
    // A robots' host runs shards and robots: it needs no seed (from which the run's
    // truth follows) and no output directory.
    let plan = RunSpec {
        seed: 0,
        out: None,
        ..spec.clone()
    }
    .to_json();
    let gateway = gateway.clone();
    session
        .declare_queryable(keys::plan(&spec.run))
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
        .map_err(zerr("plan queryable"))
}

/// What a thread that carries one remote shard's bits from the world onto the link needs.
struct BitsRelay {
    session: zenoh::Session,
    run: String,
    limits: Limits,
    ticks: u32,
    /// Per remote shard, the highest tick whose bits went onto the link.
    sent: Arc<Vec<AtomicU32>>,
    /// Per remote shard, whether its host's link was cut: its bits are taken from the
    /// world (and counted as sent, so that they are stood in for) but go nowhere.
    cut: Arc<Vec<AtomicBool>>,
    /// The run side is done: the threads end.
    done: Arc<AtomicBool>,
    stop: StopRequested,
}

impl BitsRelay {
    /// Starts the thread of remote shard `shard` (index `i` of the remote shards).
    fn spawn(&self, i: usize, shard: u32) -> std::thread::JoinHandle<Result<(), Error>> {
        let (session, run, sent, cut, done, stop) = (
            self.session.clone(),
            self.run.clone(),
            self.sent.clone(),
            self.cut.clone(),
            self.done.clone(),
            self.stop.clone(),
        );
        let (limits, ticks) = (self.limits, self.ticks);
        std::thread::spawn(move || -> Result<(), Error> {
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
                    // Counted as sent before it goes: the answer can come back before `put`
                    // returns, and an answer to a tick not sent is refused.
                    slot.store(header.tick, Ordering::Release);
                    if cut[i].load(Ordering::Acquire) {
                        return;
                    }
                    if let Err(e) = publisher.put(std::mem::take(&mut buf)).wait() {
                        error = Some(e);
                    }
                })?;
                if let Some(e) = error {
                    return Err(format!("bits of shard {shard} onto the link: {e}").into());
                }
            }
            Ok(())
        })
    }
}

type SampleQueue =
    zenoh::pubsub::Subscriber<zenoh::handlers::FifoChannelHandler<zenoh::sample::Sample>>;

/// What the run side's loop reads and hands on.
struct RunSideLink<'a> {
    gateway: &'a GatewaySpec,
    claims: &'a Mutex<Claims>,
    estimates: &'a SampleQueue,
    sent: &'a [AtomicU32],
    batches: &'a StandInBatches,
    ticks: u32,
}

impl RunSideLink<'_> {
    /// A batch from the link, checked and handed to the monitor ([`Answers::take`]).
    fn take(
        &self,
        answers: &mut Answers,
        sample: &zenoh::sample::Sample,
        batch: &mut Vec<EstimateMsg>,
    ) -> Result<(), Error> {
        answers.take(
            sample.key_expr().as_str(),
            &sample.payload().to_bytes(),
            self.sent,
            batch,
            self.batches,
        )
    }

    /// A robots' host's liveliness token came or went: it joined, or it left (finished,
    /// or lost: then its robots are stood in for from the first tick they never answered).
    fn host_changed(
        &self,
        answers: &mut Answers,
        sample: &zenoh::sample::Sample,
        batch: &mut Vec<EstimateMsg>,
        status: &mut dyn FnMut(Status),
    ) -> Result<(), Error> {
        let name = host_name(sample.key_expr().as_str());
        let share = self
            .claims
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .share_of(&name);
        let Some(share) = share else {
            tracing::warn!("robots' host {name} is on the link but was not admitted to this run");
            return Ok(());
        };
        let robots = self.gateway.hosts[share].robots;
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
                // What the host sent before it left is still queued: take it first. A host
                // that has answered every tick finished; it is not lost.
                while let Ok(Some(sample)) = self.estimates.try_recv() {
                    self.take(answers, &sample, batch)?;
                }
                if answers.share_done(share, self.ticks) {
                    tracing::info!("robots' host {name} (robots {robots}) finished");
                    return Ok(());
                }
                let from = answers.lose(share);
                tracing::warn!("robots' host {name} (robots {robots}) is gone from tick {from} on");
                status(Status::HostLost {
                    share: share as u32,
                    tick: from,
                });
            }
            SampleKind::Delete => {}
        }
        Ok(())
    }
}

/// Why the run's gateway refused a batch from a robots' host.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum BatchRejection {
    /// It does not decode, or does not hold exactly its shard's robots of one tick.
    Malformed,
    /// Its header names another shard than the key it came on.
    NotItsShard,
    /// A tick already answered (or a second hello).
    Duplicate,
    /// A tick whose bits have not gone out yet.
    NeverSentTick,
    /// A tick after one not answered yet.
    OutOfOrder,
}

impl BatchRejection {
    fn name(self) -> &'static str {
        match self {
            BatchRejection::Malformed => "malformed-batch",
            BatchRejection::NotItsShard => "not-its-shard",
            BatchRejection::Duplicate => "duplicate",
            BatchRejection::NeverSentTick => "never-sent-tick",
            BatchRejection::OutOfOrder => "out-of-order",
        }
    }
}

/// The shard `k` of key `swarm/<run>/shard/<k>/estimates`.
fn shard_of_key(key: &str) -> Option<u32> {
    let mut parts = key.rsplit('/');
    (parts.next()? == "estimates").then_some(())?;
    let k = parts.next()?.parse().ok()?;
    (parts.next()? == "shard").then_some(k)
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
    limits: Limits,
    cells: usize,
    /// Batches refused, per share and reason.
    rejected: std::collections::BTreeMap<(usize, BatchRejection), u64>,
    /// Estimates of accepted batches replaced by stand-ins, per robot and reason.
    robot_rejected: std::collections::BTreeMap<(u32, swarm_wire::checks::Rejection), u64>,
    /// Messages of a share's robots its host's shards rejected that answered no tick (as
    /// the batches' headers count them), per share and reason.
    answered_nothing: std::collections::BTreeMap<(usize, swarm_wire::checks::Rejection), u64>,
    /// Messages whose key named no remote shard.
    unattributed: u64,
}

impl Answers {
    /// Nothing answered yet for the remote shards of `gateway`, in a run of `limits` whose
    /// model has `cells` cells.
    fn new(gateway: &GatewaySpec, limits: Limits, cells: usize) -> Self {
        let (remote, share_of): (Vec<u32>, Vec<usize>) =
            gateway.remote_shards().into_iter().unzip();
        Self {
            answered: vec![0; remote.len()],
            helloed: vec![false; remote.len()],
            lost: vec![false; gateway.hosts.len()],
            remote,
            share_of,
            limits,
            cells,
            rejected: Default::default(),
            robot_rejected: Default::default(),
            answered_nothing: Default::default(),
            unattributed: 0,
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

    /// Hands the monitor one batch from the link, published on key `key`, unless its host
    /// is counted lost (its robots are stood in for already), or the batch is refused
    /// ([`Answers::check`]): a robots' host is untrusted, and nothing it sends may crash,
    /// stall or run ahead the run.
    fn take(
        &mut self,
        key: &str,
        payload: &[u8],
        sent: &[AtomicU32],
        batch: &mut Vec<EstimateMsg>,
        batches: &StandInBatches,
    ) -> Result<(), Error> {
        let Some(i) = shard_of_key(key).and_then(|k| self.remote.iter().position(|r| *r == k))
        else {
            self.unattributed += 1;
            return Ok(());
        };
        let share = self.share_of[i];
        if self.lost[share] {
            return Ok(());
        }
        let through = sent[i].load(Ordering::Acquire);
        match self.check(i, payload, through, batch) {
            Ok(h) => {
                for (reason, &count) in swarm_wire::checks::Rejection::ALL
                    .iter()
                    .zip(&h.answered_nothing)
                {
                    if count > 0 {
                        *self.answered_nothing.entry((share, *reason)).or_default() +=
                            u64::from(count);
                    }
                }
                batches.publish(h, batch)?;
                if h.tick == HELLO_TICK {
                    self.helloed[i] = true;
                } else {
                    self.answered[i] = h.tick;
                }
            }
            Err(reason) => {
                let n = self.rejected.entry((share, reason)).or_default();
                if *n == 0 {
                    tracing::warn!(
                        "robots' host of share {share} sent a batch for shard {} rejected as \
                         {}; it is counted in the report and never scored",
                        self.remote[i],
                        reason.name()
                    );
                }
                *n += 1;
            }
        }
        Ok(())
    }

    /// Decodes `payload`, a batch for remote shard `i` (by the key it came on), into
    /// `batch` and checks it as a robot's answers are checked: the shard its key names,
    /// exactly that shard's robots in order, the next tick not yet answered and already
    /// sent (`through`), every estimate in range (one that is not is replaced by a stand-in
    /// and counted per robot).
    fn check(
        &mut self,
        i: usize,
        payload: &[u8],
        through: u32,
        batch: &mut Vec<EstimateMsg>,
    ) -> Result<EstimateBatchHeader, BatchRejection> {
        let shard = self.remote[i];
        let h = bytes::decode_batch(payload, batch).map_err(|_| BatchRejection::Malformed)?;
        if h.shard != shard {
            return Err(BatchRejection::NotItsShard);
        }
        let robots = self.limits.shard_robots(shard);
        let in_order = batch.len() == robots.len()
            && batch
                .iter()
                .zip(robots.clone())
                .all(|(m, r)| m.robot == r && m.tick == h.tick)
            && h.delivered as usize <= robots.len();
        if !in_order {
            return Err(BatchRejection::Malformed);
        }
        if h.tick == HELLO_TICK {
            return if self.helloed[i] {
                Err(BatchRejection::Duplicate)
            } else {
                Ok(h)
            };
        }
        if h.tick <= self.answered[i] {
            return Err(BatchRejection::Duplicate);
        }
        if h.tick > through {
            return Err(BatchRejection::NeverSentTick);
        }
        if h.tick != self.answered[i] + 1 {
            return Err(BatchRejection::OutOfOrder);
        }
        use swarm_wire::checks::Rejection;
        for m in batch.iter_mut() {
            // The host's shards stand in for their late, lost and rejected robots; what
            // they rejected counts here, so that it reaches the run's report.
            let verdict = match m.stand_in {
                0 => swarm_wire::checks::check_content(m, self.cells),
                1 | 2 => Ok(()),
                3 => Err(Rejection::of_stand_in(m).unwrap_or(Rejection::ForgedStandIn)),
                _ => Err(Rejection::ForgedStandIn),
            };
            if let Err(reason) = verdict {
                *self.robot_rejected.entry((m.robot, reason)).or_default() += 1;
                *m = reason.stand_in(m.robot, h.tick);
            }
        }
        Ok(h)
    }

    /// Tells the launcher what was rejected, one status line per host and reason and per
    /// robot and reason.
    fn report_rejected(&self, status: &mut dyn FnMut(Status)) {
        for (&(share, reason), &count) in &self.rejected {
            status(Status::HostRejected {
                share: share as u32,
                reason: reason.name().into(),
                count,
            });
        }
        for (&(share, reason), &count) in &self.answered_nothing {
            status(Status::HostRobotsRejected {
                share: share as u32,
                reason,
                count,
            });
        }
        for (&(robot, reason), &count) in &self.robot_rejected {
            status(Status::Rejected {
                robot,
                reason,
                count,
            });
        }
        if self.unattributed > 0 {
            tracing::warn!(
                "{} messages on the link named no remote shard of this run; they were dropped",
                self.unattributed
            );
        }
    }

    /// Cuts the link of the robots' host of share `share` (the launcher asked): its bits
    /// go nowhere from now on, nothing it sends is taken, and its robots are stood in for
    /// from the first tick they did not answer, as for a host whose link went down.
    fn cut(&mut self, share: usize, cut: &[AtomicBool], status: &mut dyn FnMut(Status)) {
        if share >= self.lost.len() || self.lost[share] {
            return;
        }
        for i in self.shards_of(share) {
            cut[i].store(true, Ordering::Release);
        }
        let from = self.lose(share);
        tracing::warn!(
            "the link of robots' host {share} was cut; its robots count as lost from tick {from} on"
        );
        status(Status::HostLost {
            share: share as u32,
            tick: from,
        });
    }

    /// Counts the host of share `share` lost: its robots are stood in for from the first
    /// tick they did not answer, which it returns.
    fn lose(&mut self, share: usize) -> u32 {
        self.lost[share] = true;
        self.first_unanswered(share)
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
    link: Link,
    name: &str,
    shards: std::ops::Range<u32>,
    stop: StopRequested,
    status: &mut dyn FnMut(Status),
) -> Result<Ending, Error> {
    let local = spec.run.clone();
    let run = link.run.to_string();
    let limits = spec.limits();
    let ticks = spec.ticks();
    let end = End::Connect {
        credential: Some(link.credential),
    };
    let session = open_session(link.endpoint, end, link_lease(spec))?;
    let runs = session
        .liveliness()
        .declare_subscriber(keys::run_alive(&run))
        .history(true)
        .wait()
        .map_err(zerr("run liveliness"))?;
    let (_bits_in, bits_rx) = subscribe_to_bits(&session, &run, shards.clone())?;
    let publishers = (shards.clone())
        .map(|shard| reliable_publisher(&session, keys::estimates(&run, shard)))
        .collect::<Result<Vec<_>, _>>()?;
    let batches = HostBatches::create(&local, shards.clone(), limits)?;
    let done = Arc::new(AtomicBool::new(false));
    let down = hand_bits_to_shards(&local, shards.clone(), limits, bits_rx, &done, &stop);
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
            break Ok(Ending::Interrupted);
        }
        let run_gone = run_news(&runs, &mut run_seen);
        if forwarded.iter().all(|t| *t >= ticks) {
            // Every batch is on its way: stay on the link until the run, which leaves once
            // it has them all, is gone (or a lease has passed), so that closing this
            // session cannot cut off the last of them.
            let finished = *finished_at.get_or_insert_with(Instant::now);
            if run_gone || finished.elapsed() > link_lease(spec) {
                break Ok(Ending::Completed);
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
        if let Err(e) = forward(
            &batches,
            &publishers,
            shards.start,
            &mut forwarded,
            &mut buf,
        ) {
            break Err(e);
        }
        let progress = forwarded.iter().min().copied().unwrap_or(0);
        if progress > reported {
            status(Status::Progress { tick: progress });
            reported = progress;
        }
    };
    done.store(true, Ordering::Release);
    match down.join() {
        Ok(Err(e)) if result.is_ok() => Err(e),
        Err(_) => Err("the bits thread panicked".into()),
        _ => result,
    }
}

/// What the run's liveliness token did since the last look: whether it is gone (and
/// `seen` once it was there).
fn run_news(runs: &SampleQueue, seen: &mut bool) -> bool {
    let mut gone = false;
    while let Ok(Some(sample)) = runs.try_recv() {
        match sample.kind() {
            SampleKind::Put => *seen = true,
            SampleKind::Delete => gone = true,
        }
    }
    gone
}

/// Publishes every batch the host's shards handed on since the last look onto the link;
/// `forwarded[i]` is the newest tick of shard `first + i` on its way.
fn forward(
    batches: &HostBatches,
    publishers: &[zenoh::pubsub::Publisher<'_>],
    first: u32,
    forwarded: &mut [u32],
    buf: &mut Vec<u8>,
) -> Result<(), Error> {
    let mut error = None;
    batches.drain(|h, batch| {
        bytes::encode_batch(h, batch, buf);
        let i = (h.shard - first) as usize;
        if let Err(e) = publishers[i].put(std::mem::take(buf)).wait() {
            error = Some(e);
        }
        if h.tick != HELLO_TICK {
            forwarded[i] = h.tick;
        }
    })?;
    match error {
        Some(e) => Err(format!("estimates onto the link: {e}").into()),
        None => Ok(()),
    }
}

type BitsQueue = std::sync::mpsc::Receiver<(u32, zenoh::sample::Sample)>;

/// Subscribes to the bits of this host's `shards` only, each shard's in order, into one
/// queue; the subscribers must live as long as the queue is read.
fn subscribe_to_bits(
    session: &zenoh::Session,
    run: &str,
    shards: std::ops::Range<u32>,
) -> Result<(Vec<zenoh::pubsub::Subscriber<()>>, BitsQueue), Error> {
    let (bits_tx, bits_rx) = std::sync::mpsc::channel();
    let mut bits_in = Vec::new();
    for shard in shards {
        let tx = bits_tx.clone();
        bits_in.push(
            session
                .declare_subscriber(keys::bits(run, shard))
                .callback(move |sample| {
                    let _ = tx.send((shard, sample));
                })
                .wait()
                .map_err(zerr("bits subscriber"))?,
        );
    }
    Ok((bits_in, bits_rx))
}

/// A thread that hands the bits from the link to this host's shards (in run `local`'s
/// namespace) until `done` or `stop`.
fn hand_bits_to_shards(
    local: &str,
    shards: std::ops::Range<u32>,
    limits: Limits,
    bits_rx: BitsQueue,
    done: &Arc<AtomicBool>,
    stop: &StopRequested,
) -> std::thread::JoinHandle<Result<(), Error>> {
    let (done, stop, local) = (done.clone(), stop.clone(), local.to_string());
    std::thread::spawn(move || -> Result<(), Error> {
        let ports = HostBits::create(&local, shards, limits)?;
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
            limits: test_limits(),
            cells: 10,
            rejected: Default::default(),
            robot_rejected: Default::default(),
            answered_nothing: Default::default(),
            unattributed: 0,
        };
        assert!(!answers.share_done(0, 300));
        assert_eq!(answers.first_unanswered(0), 300);
        assert!(answers.share_done(1, 300));
        answers.answered[1] = 300;
        assert!(answers.share_done(0, 300));
    }

    /// 45 robots in shards of 15: shards 1 and 2 on one host, nothing else remote.
    fn test_limits() -> Limits {
        Limits {
            robots: 45,
            window: 1,
            shard_size: 15,
            robots_act: false,
        }
    }

    fn one_share() -> Answers {
        let gateway = GatewaySpec {
            hosts: vec![swarm_wire::spec::RemoteShare {
                robots: "15..44".parse().unwrap(),
                shards: "1..2".parse().unwrap(),
            }],
            side: GatewaySide::Listen {
                endpoint: "tcp/127.0.0.1:7447".into(),
                dictionary: "credentials/dictionary".into(),
            },
        };
        Answers::new(&gateway, test_limits(), 10)
    }

    /// The bytes of a batch of `shard` for `tick`, each robot answering `cell` (its
    /// robots are 15 per shard, from `15 * shard`).
    fn batch_bytes(shard: u32, tick: u32, cell: u16) -> Vec<u8> {
        let estimates: Vec<EstimateMsg> = (shard * 15..shard * 15 + 15)
            .map(|r| {
                let mut m = EstimateMsg::hello(r, 100 + r);
                m.tick = tick;
                m.estimate = cell;
                m.cells = 10;
                m.posterior = swarm_wire::wire_posterior(&[0.1; 10]);
                m.entropy = 1.0;
                m
            })
            .collect();
        let mut out = Vec::new();
        bytes::encode_batch(
            &EstimateBatchHeader::new(tick, shard, 15),
            &estimates,
            &mut out,
        );
        out
    }

    #[test]
    fn a_hosts_batches_are_taken_only_in_order_for_its_shards_and_sent_ticks() {
        let mut a = one_share();
        let mut batch = Vec::new();
        let hello = batch_bytes(1, HELLO_TICK, 0);
        assert!(a.check(0, &hello, 0, &mut batch).is_ok());
        a.helloed[0] = true;
        assert_eq!(
            a.check(0, &hello, 0, &mut batch),
            Err(BatchRejection::Duplicate)
        );
        // Nine bytes of garbage, a batch of the other shard on this one's key, one robot
        // too few, a robot not the shard's.
        assert_eq!(
            a.check(0, &[7; 9], 5, &mut batch),
            Err(BatchRejection::Malformed)
        );
        assert_eq!(
            a.check(0, &batch_bytes(2, 1, 0), 5, &mut batch),
            Err(BatchRejection::NotItsShard)
        );
        let short = batch_bytes(1, 1, 0);
        let cut = &short[..short.len() - 176];
        assert_eq!(
            a.check(0, cut, 5, &mut batch),
            Err(BatchRejection::Malformed)
        );
        // Ticks: not sent yet, skipping one, the next, then again.
        assert_eq!(
            a.check(0, &batch_bytes(1, 1_001, 0), 5, &mut batch),
            Err(BatchRejection::NeverSentTick)
        );
        assert_eq!(
            a.check(0, &batch_bytes(1, 2, 0), 5, &mut batch),
            Err(BatchRejection::OutOfOrder)
        );
        assert!(a.check(0, &batch_bytes(1, 1, 0), 5, &mut batch).is_ok());
        a.answered[0] = 1;
        assert_eq!(
            a.check(0, &batch_bytes(1, 1, 0), 5, &mut batch),
            Err(BatchRejection::Duplicate)
        );
        // An estimate out of range is stood in for and counted against its robot.
        let h = a.check(0, &batch_bytes(1, 2, 12), 5, &mut batch).unwrap();
        assert_eq!(h.tick, 2);
        assert!(batch.iter().all(|m| m.stand_in == 3), "rejected stand-ins");
        assert_eq!(a.robot_rejected.values().sum::<u64>(), 15);
    }

    #[test]
    fn what_a_hosts_shard_rejected_is_counted_per_robot_and_reason_on_the_runs_side() {
        use swarm_wire::checks::Rejection;
        let mut a = one_share();
        a.helloed[0] = true;
        let mut batch = Vec::new();
        let mut estimates: Vec<EstimateMsg> = Vec::new();
        let h = a
            .check(0, &batch_bytes(1, 1, 0), 5, &mut estimates)
            .unwrap();
        // The host's shard rejected robot 15's answer and stood in for robot 16 as late.
        estimates[0] = Rejection::BadPosterior.stand_in(15, 1);
        estimates[1] = EstimateMsg::late(16, 1);
        // And a stand-in whose reason is no reason is the host's own forgery.
        let mut unknown = Rejection::Flood.stand_in(17, 1);
        unknown.estimate = 999;
        estimates[2] = unknown;
        let mut bytes_out = Vec::new();
        bytes::encode_batch(&h, &estimates, &mut bytes_out);
        a.check(0, &bytes_out, 5, &mut batch).unwrap();
        assert_eq!(
            Rejection::of_stand_in(&batch[0]),
            Some(Rejection::BadPosterior)
        );
        assert!(batch[1].is_late());
        let counted: Vec<_> = a.robot_rejected.iter().map(|(k, v)| (*k, *v)).collect();
        assert_eq!(
            counted,
            [
                ((15, Rejection::BadPosterior), 1),
                ((17, Rejection::ForgedStandIn), 1)
            ]
        );
    }

    #[test]
    fn a_batchs_shard_comes_from_the_key_it_was_published_on() {
        assert_eq!(shard_of_key(&keys::estimates("abc", 7)), Some(7));
        assert_eq!(shard_of_key("swarm/abc/shard/x/estimates"), None);
        assert_eq!(shard_of_key("swarm/abc/shard/7/bits"), None);
        assert_eq!(shard_of_key("garbage"), None);
    }

    #[test]
    fn a_hosts_name_comes_from_its_liveliness_key() {
        assert_eq!(host_name(&keys::host("abc", "lab-2")), "lab-2");
    }
}

/// Publishes `payloads` on `key`, in order, over a session of its own connected to
/// `endpoint` (presenting `credential`, if any), once the link is up: what a peer on the
/// link can do with no part in the run (the tests of the run's gateway play such a peer).
pub fn publish_raw(
    endpoint: &str,
    credential: Option<&Credential>,
    key: &str,
    payloads: &[Vec<u8>],
) -> Result<(), Error> {
    let session = open_session(
        endpoint,
        End::Connect { credential },
        Duration::from_secs(10),
    )?;
    // A put before the link has exchanged its declarations reaches no one.
    std::thread::sleep(Duration::from_millis(500));
    for payload in payloads {
        session
            .put(key.to_string(), payload.clone())
            .congestion_control(CongestionControl::Block)
            .wait()
            .map_err(zerr("publishing"))?;
    }
    std::thread::sleep(Duration::from_millis(200));
    session.close().wait().map_err(zerr("closing"))?;
    Ok(())
}

/// What a peer on the link connected to `endpoint` (presenting `credential`, if any) hears
/// of the run in `listening`: every sample on `swarm/**`, every liveliness token there and
/// every reply to a plan query, counted (the tests of the run's gateway play such a peer).
pub fn eavesdrop(
    endpoint: &str,
    credential: Option<&Credential>,
    listening: Duration,
) -> Result<u64, Error> {
    let session = open_session(
        endpoint,
        End::Connect { credential },
        Duration::from_secs(10),
    )?;
    let heard = Arc::new(std::sync::atomic::AtomicU64::new(0));
    let h = heard.clone();
    let _samples = session
        .declare_subscriber("swarm/**")
        .callback(move |_| {
            h.fetch_add(1, Ordering::Relaxed);
        })
        .wait()
        .map_err(zerr("subscribing"))?;
    let until = Instant::now() + listening;
    while Instant::now() < until {
        let tokens = session
            .liveliness()
            .get("swarm/**")
            .timeout(Duration::from_millis(500))
            .wait()
            .map_err(zerr("liveliness query"))?;
        let replies = session
            .get(keys::ANY_PLAN)
            .payload(b"{}".to_vec())
            .timeout(Duration::from_millis(500))
            .wait()
            .map_err(zerr("plan query"))?;
        let answered = tokens.iter().count() + replies.iter().count();
        heard.fetch_add(answered as u64, Ordering::Relaxed);
    }
    session.close().wait().map_err(zerr("closing"))?;
    Ok(heard.load(Ordering::Relaxed))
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
    credential: &Credential,
    claim: &HostClaim,
    timeout: Duration,
) -> Result<RunSpec, AttachError> {
    let unreachable = |e: String| AttachError::Unreachable(e);
    let end = End::Connect {
        credential: Some(credential),
    };
    let session = open_session(endpoint, end, Duration::from_secs(10))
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
        "no run answered on {endpoint} within {:.0} s: is one listening there (`swarm run \
         --listen {endpoint} --remote-robots ...`), and is --credential the file that run \
         wrote for these robots? A run refuses a link whose credential is not its own",
        timeout.as_secs_f64()
    )))
}
