//! The run spec: the one typed description of a run, resolved once by the launcher and
//! read by every process of the run (and by `swarm host` over the link). No process reads
//! the scenario file, and no setting travels as a command-line flag: a child gets the path
//! of the spec and its role and index, nothing else.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use swarm_config::Scenario;

use crate::settings::Limits;

/// Name of the spec file in a run's directory.
pub const SPEC_FILE: &str = "spec.json";

/// Everything a process of a run needs to know, as the launcher resolved it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSpec {
    /// [`crate::PROTOCOL_VERSION`] of the launcher that wrote it.
    pub protocol: u32,
    /// Run id: namespaces every service and shared-memory file of the run on this host.
    pub run: String,
    /// The scenario, validated, with the command line's overrides applied.
    pub scenario: Scenario,
    /// Seed of the world's random streams.
    pub seed: u64,
    /// Ticks the world may run ahead of the slowest robot (1 = lockstep).
    pub window: u32,
    /// Robots per shard process.
    pub shard_size: u32,
    /// Directory the monitor writes the trace and report to (`None` on a robots' host).
    pub out: Option<PathBuf>,
    /// Whether the monitor writes a trace.
    pub trace: bool,
    /// The trace's file format (`trace.csv` or `trace.parquet`).
    #[serde(default)]
    pub trace_format: swarm_config::TraceFormat,
    /// Log filter of every process (`info`, `swarm=debug`, ...), if the user gave one.
    pub log_level: Option<String>,
    /// The zenoh gateway of this host, if some robots live on another one.
    pub gateway: Option<GatewaySpec>,
    /// The robot deadline `D` in seconds, from which every role's deadline follows
    /// ([`crate::deadline`]).
    pub deadline_s: f64,
    /// Seconds the launcher waits for every robot to say hello.
    pub connect_timeout_s: f64,
    /// Robots that run a program of the user's instead of `swarm robot`; where ranges
    /// overlap, the later entry wins.
    #[serde(default)]
    pub robot_programs: Vec<RobotProgram>,
    /// Address the monitor serves the live view on (`--live`), if any.
    #[serde(default)]
    pub live: Option<String>,
    /// Ticks per second the world publishes at most (`--tick-rate`), to watch a run at a
    /// human speed; `None`: as fast as the robots answer. Pacing changes when ticks
    /// happen, never what they hold.
    #[serde(default)]
    pub tick_rate: Option<f64>,
    /// Walk worlds: the world publishes every robot's position every this many ticks
    /// (0: never), and the monitor records them in `positions.bin`.
    #[serde(default)]
    pub positions_every: u32,
    /// How robot programs are contained: sandboxed (the default) or not (`--no-sandbox`).
    #[serde(default)]
    pub sandbox: Sandbox,
}

/// How the robot programs of a run are contained (`docs/security.md`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sandbox {
    /// Each robot program runs in a sandbox of its own that shows it its own services and
    /// nothing else of the run, with these limits.
    Isolated(SandboxLimits),
    /// `--no-sandbox`: robot programs run as the user, with everything the user can reach.
    None,
}

impl Default for Sandbox {
    fn default() -> Self {
        Sandbox::Isolated(SandboxLimits::default())
    }
}

impl Sandbox {
    /// The name the report gives it: `isolated` or `none`.
    pub fn name(&self) -> &'static str {
        match self {
            Sandbox::Isolated(_) => "isolated",
            Sandbox::None => "none",
        }
    }
}

/// What a sandboxed robot program may use.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SandboxLimits {
    /// Address space, MiB (`RLIMIT_AS`).
    pub memory_mib: u64,
    /// Processes and threads it may have at once (`RLIMIT_NPROC`, counted in its own user
    /// namespace).
    pub tasks: u64,
    /// Open files (`RLIMIT_NOFILE`).
    pub files: u64,
    /// Largest file it may write, MiB (`RLIMIT_FSIZE`).
    pub file_size_mib: u64,
    /// CPU seconds before the kernel ends it (`RLIMIT_CPU`); `None`: no limit.
    pub cpu_s: Option<u64>,
    /// Directories (and files) hidden from it besides the run's own (`--sandbox-hide`; a
    /// robots' host's credential).
    pub hidden: Vec<PathBuf>,
}

impl Default for SandboxLimits {
    fn default() -> Self {
        Self {
            memory_mib: 2048,
            tasks: 64,
            files: 256,
            file_size_mib: 64,
            cpu_s: None,
            hidden: Vec::new(),
        }
    }
}

/// A program of the user's that runs as robots `robots` (see `docs/robot-protocol.md`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RobotProgram {
    /// The robots it runs as, one process each.
    pub robots: IndexRange,
    /// Program and arguments, as `execvp` gets them (no shell).
    pub command: Vec<String>,
}

impl RobotProgram {
    /// The command as one line, as the report names the program.
    pub fn label(&self) -> String {
        self.command.join(" ")
    }
}

/// File name of the model file next to the spec: what a robot may know.
pub const MODEL_FILE: &str = "model.json";

/// `model.json`: everything a robot program may know about its run, and nothing else (no
/// true cell, no other robot's data). The launcher writes it once before any robot starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotModel {
    /// [`crate::PROTOCOL_VERSION`].
    pub protocol: u32,
    /// Run id.
    pub run: String,
    /// Robots in the swarm.
    pub robots: u32,
    /// Ticks of the run: a robot is done once it has answered the last one.
    pub ticks: u32,
    /// Ticks the world may run ahead of the slowest robot: a wake-up brings up to this many.
    pub window: u32,
    /// Robots per shard: robot `i` belongs to shard `i / shard_size` and wakes it with event
    /// id `i % shard_size`.
    pub shard_size: u32,
    /// The robot deadline `D`, seconds.
    pub deadline_s: f64,
    /// Seconds the launcher waits for every robot to say hello: the longest a robot may
    /// wait for its first observation.
    #[serde(default = "default_connect_timeout_s")]
    pub connect_timeout_s: f64,
    /// The swarm's model: `P`, `mu_bar`, cell areas, `N`, `r`, emission, sensor noise.
    pub model: swarm_config::Model,
}

fn default_connect_timeout_s() -> f64 {
    60.0
}

impl RobotModel {
    /// The model file of `spec`'s run.
    pub fn of(spec: &RunSpec) -> Self {
        Self {
            protocol: spec.protocol,
            run: spec.run.clone(),
            robots: spec.robots(),
            ticks: spec.ticks(),
            window: spec.window,
            shard_size: spec.shard_size,
            deadline_s: spec.deadline_s,
            connect_timeout_s: spec.connect_timeout_s,
            model: spec.scenario.model.clone(),
        }
    }

    /// The sizes every side of the run agrees on.
    pub fn limits(&self) -> Limits {
        Limits {
            robots: self.robots,
            window: self.window,
            shard_size: self.shard_size,
            robots_act: self.model.robots_act(),
        }
    }

    /// Reads a model file.
    pub fn read(path: &Path) -> Result<Self, SpecError> {
        let text = std::fs::read_to_string(path).map_err(|source| SpecError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let model: Self = serde_json::from_str(&text).map_err(|e| SpecError::Invalid {
            path: path.to_path_buf(),
            problem: e.to_string(),
        })?;
        if model.protocol != crate::PROTOCOL_VERSION {
            return Err(SpecError::Invalid {
                path: path.to_path_buf(),
                problem: format!(
                    "protocol version {}, this swarm speaks {}",
                    model.protocol,
                    crate::PROTOCOL_VERSION
                ),
            });
        }
        Ok(model)
    }
}

/// How a robot process starts: with the run, or restarted while it goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum Start {
    /// With the run: its first tick is 1.
    #[default]
    Fresh,
    /// Restarted after its process ended: it joins at the first tick it is sent
    /// (`swarm robot --join`, [`env::JOIN`] = 1).
    Rejoin,
}

impl Start {
    /// `Rejoin` if `join` (a command-line flag).
    pub fn from_flag(join: bool) -> Self {
        if join { Self::Rejoin } else { Self::Fresh }
    }

    /// The value of [`env::JOIN`]: `1` for a robot that rejoins, else `0`.
    pub fn env_value(self) -> &'static str {
        match self {
            Self::Fresh => "0",
            Self::Rejoin => "1",
        }
    }

    /// From the value of [`env::JOIN`] (unset or anything but `1`: fresh).
    pub fn from_env_value(value: Option<&str>) -> Self {
        Self::from_flag(value == Some("1"))
    }
}

/// The environment a robot program is started with (besides the launcher's own).
pub mod env {
    /// Run id.
    pub const RUN: &str = "SWARM_RUN";
    /// The robot's index in the swarm.
    pub const ROBOT: &str = "SWARM_ROBOT";
    /// Path of the run spec (`spec.json`).
    pub const SPEC: &str = "SWARM_SPEC";
    /// Path of the model file (`model.json`).
    pub const MODEL: &str = "SWARM_MODEL";
    /// iceoryx2 root path of the run (`config.global.root_path`).
    pub const IOX_ROOT: &str = "SWARM_IOX_ROOT";
    /// iceoryx2 file-name prefix of the run (`config.global.prefix`).
    pub const IOX_PREFIX: &str = "SWARM_IOX_PREFIX";
    /// `1` when the robot was started again after a crash: it joins at the first tick it
    /// is sent, from the prediction `P^(k-1) mu_bar`.
    pub const JOIN: &str = "SWARM_JOIN";
    /// The robot's process id as the run's host sees it: what it puts in its answers. A
    /// sandboxed robot lives in a PID namespace of its own, where its own id is 1.
    pub const PID: &str = "SWARM_PID";
}

/// What a host's gateway bridges.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct GatewaySpec {
    /// The shares of the swarm that run on robots' hosts, one host each: on the run's host
    /// every share, on a robots' host its own one.
    pub hosts: Vec<RemoteShare>,
    /// Which side of the link this host is.
    pub side: GatewaySide,
}

/// The robots one robots' host runs, and the shards they fill.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct RemoteShare {
    /// The robots, as given to `swarm run --remote-robots`.
    pub robots: IndexRange,
    /// The shards those robots fill exactly.
    pub shards: IndexRange,
}

impl GatewaySpec {
    /// Whether shard `shard` runs on some robots' host.
    pub fn is_remote_shard(&self, shard: u32) -> bool {
        self.share_of_shard(shard).is_some()
    }

    /// Whether robot `robot` runs on some robots' host.
    pub fn is_remote_robot(&self, robot: u32) -> bool {
        self.hosts.iter().any(|h| h.robots.contains(robot))
    }

    /// The index in [`Self::hosts`] of the share that holds shard `shard`.
    pub fn share_of_shard(&self, shard: u32) -> Option<usize> {
        self.hosts.iter().position(|h| h.shards.contains(shard))
    }

    /// Every remote shard with the index of its share, share by share.
    pub fn remote_shards(&self) -> Vec<(u32, usize)> {
        self.hosts
            .iter()
            .enumerate()
            .flat_map(|(share, h)| h.shards.indices().map(move |k| (k, share)))
            .collect()
    }

    /// The shares' robot ranges as the command line writes them: `15..29,30..44`.
    pub fn robot_ranges(&self) -> String {
        IndexRange::join(self.hosts.iter().map(|h| &h.robots))
    }
}

/// What `swarm host` asks the run for when it attaches: to run `robots` under `name`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct HostClaim {
    /// The host's name (`swarm host --name`).
    pub name: String,
    /// The robots it asks for (`swarm host --robots`).
    pub robots: IndexRange,
    /// A number the `swarm host` process draws once: the same process asking again (its
    /// first answer lost) gets the same answer, another process under a name in use is
    /// refused.
    #[serde(default)]
    pub instance: u64,
}

/// Which robots' host has taken each share of a run: what the run's gateway admits by.
#[derive(Debug, Clone, Default)]
pub struct Claims {
    taken: Vec<Option<(String, u64)>>,
}

impl Claims {
    /// No share taken yet.
    pub fn new(gateway: &GatewaySpec) -> Self {
        Self {
            taken: vec![None; gateway.hosts.len()],
        }
    }

    /// The host that took share `share`, if one did.
    pub fn host(&self, share: usize) -> Option<&str> {
        self.taken
            .get(share)
            .and_then(|t| t.as_ref().map(|(name, _)| name.as_str()))
    }

    /// The share host `name` took.
    pub fn share_of(&self, name: &str) -> Option<usize> {
        self.taken
            .iter()
            .position(|t| t.as_ref().is_some_and(|(n, _)| n == name))
    }

    /// Admits `claim` to the share whose robots it names exactly, and returns that share;
    /// a host asking again under the same name gets the same share. Refused, with what to
    /// do instead: robots that are not one of the shares (not remote at all, or cutting
    /// across shares), a share another host has taken, a name another share's host has.
    pub fn admit(&mut self, gateway: &GatewaySpec, claim: &HostClaim) -> Result<usize, String> {
        let asked = claim.robots;
        let shares = gateway.robot_ranges();
        let Some(share) = gateway.hosts.iter().position(|h| h.robots == asked) else {
            return Err(if gateway.hosts.iter().any(|h| h.robots.overlaps(&asked)) {
                format!(
                    "robots {asked} cut across this run's remote shares ({shares}); a host \
                     runs exactly one of them"
                )
            } else {
                format!("robots {asked} are not remote in this run (its remote shares: {shares})")
            });
        };
        if let Some(other) = self.share_of(&claim.name).filter(|s| *s != share) {
            return Err(format!(
                "host name {} is taken by the host of robots {}; give this host another --name",
                claim.name, gateway.hosts[other].robots
            ));
        }
        match &self.taken[share] {
            Some((holder, _)) if *holder != claim.name => Err(format!(
                "robots {asked} are already host {holder}'s (free shares: {})",
                self.free(gateway)
            )),
            Some((holder, instance)) if *instance != claim.instance => Err(format!(
                "host name {holder} is in use: a robots' host of that name already runs \
                 robots {asked}; a second one cannot take its place"
            )),
            _ => {
                self.taken[share] = Some((claim.name.clone(), claim.instance));
                Ok(share)
            }
        }
    }

    /// The robot ranges no host has taken yet, `A..B,C..D` (`none` when all are).
    pub fn free(&self, gateway: &GatewaySpec) -> String {
        let free = IndexRange::join(
            gateway
                .hosts
                .iter()
                .zip(&self.taken)
                .filter(|(_, t)| t.is_none())
                .map(|(h, _)| &h.robots),
        );
        if free.is_empty() { "none".into() } else { free }
    }
}

/// The two ends of a zenoh link.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GatewaySide {
    /// The run's host: world and monitor here, listening on `endpoint`.
    Listen {
        /// zenoh endpoint, e.g. `tcp/0.0.0.0:7447`.
        endpoint: String,
        /// The credentials a robots' host must present (zenoh's user/password
        /// authentication), one `user:password` line per share: see [`credential_user`].
        dictionary: std::path::PathBuf,
    },
    /// A robots' host, connected to the run's `endpoint`.
    Connect {
        /// The run's zenoh endpoint.
        endpoint: String,
        /// The run id on the link (this host's own namespace is [`RunSpec::run`]).
        link_run: String,
        /// This host's name in the run's report.
        host: String,
        /// The file holding the `user:password` the run handed out for this host's share
        /// (`swarm host --credential`).
        credential: std::path::PathBuf,
    },
}

/// The user name of share `share`'s credential on the zenoh link (`host-<share>`).
pub fn credential_user(share: usize) -> String {
    format!("host-{share}")
}

/// A user name and password of zenoh's user/password authentication, as the run writes it
/// (`user:password` on one line).
#[derive(Clone, PartialEq, Eq)]
pub struct Credential {
    /// The user name.
    pub user: String,
    /// The password.
    pub password: String,
}

impl std::fmt::Debug for Credential {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Credential {{ user: {:?}, password: *** }}", self.user)
    }
}

impl Credential {
    /// Reads `user:password` from `text` (surrounding white space ignored).
    pub fn parse(text: &str) -> Result<Self, String> {
        let line = text.trim();
        let (user, password) = line
            .split_once(':')
            .ok_or("expected one line `user:password`")?;
        let (user, password) = (user.trim(), password.trim());
        if user.is_empty() || password.is_empty() || password.contains(char::is_whitespace) {
            return Err("expected one line `user:password`, neither empty".into());
        }
        Ok(Self {
            user: user.into(),
            password: password.into(),
        })
    }

    /// Reads the credential file at `path`.
    pub fn read(path: &std::path::Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
        Self::parse(&text)
    }

    /// The line the file holds.
    pub fn line(&self) -> String {
        format!("{}:{}\n", self.user, self.password)
    }
}

/// Indices `first..=last`, written `A..B` with both ends included: robots, shards, seeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct IndexRange {
    /// The first index.
    pub first: u32,
    /// The last index (included).
    pub last: u32,
}

impl IndexRange {
    /// The indices, in order.
    pub fn indices(&self) -> std::ops::RangeInclusive<u32> {
        self.first..=self.last
    }

    /// Whether `i` is in the range.
    pub fn contains(&self, i: u32) -> bool {
        (self.first..=self.last).contains(&i)
    }

    /// Ranges as the command line lists them: `15..29,30..44`.
    pub fn join<'a>(ranges: impl IntoIterator<Item = &'a IndexRange>) -> String {
        let ranges: Vec<String> = ranges.into_iter().map(|r| r.to_string()).collect();
        ranges.join(",")
    }

    /// Whether the two ranges share an index.
    pub fn overlaps(&self, other: &IndexRange) -> bool {
        self.first <= other.last && other.first <= self.last
    }

    /// How many indices it holds.
    pub fn len(&self) -> u32 {
        self.last - self.first + 1
    }

    /// Never: a range holds at least its first index.
    pub fn is_empty(&self) -> bool {
        false
    }
}

impl std::fmt::Display for IndexRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}..{}", self.first, self.last)
    }
}

impl std::str::FromStr for IndexRange {
    type Err = String;

    /// `A..B` (both included), or a single index `A`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let number = |t: &str| {
            t.trim()
                .parse::<u32>()
                .map_err(|_| format!("{:?} is not a whole number", t.trim()))
        };
        let (first, last) = match s.split_once("..") {
            Some((a, b)) => (number(a)?, number(b.strip_prefix('=').unwrap_or(b))?),
            None => {
                let i =
                    number(s).map_err(|_| format!("expected A..B (both included), got {s:?}"))?;
                (i, i)
            }
        };
        if first > last {
            return Err(format!("{s}: the first index comes after the last"));
        }
        Ok(Self { first, last })
    }
}

/// Why a spec could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum SpecError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The spec file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The file is not a spec of this version.
    #[error("{path}: not a run spec of this swarm: {problem}")]
    Invalid {
        /// The spec file.
        path: PathBuf,
        /// What is wrong.
        problem: String,
    },
}

impl RunSpec {
    /// The sizes every side of the run agrees on.
    pub fn limits(&self) -> Limits {
        Limits {
            robots: self.robots(),
            window: self.window,
            shard_size: self.shard_size,
            robots_act: self.scenario.model.robots_act(),
        }
    }

    /// Robots in the swarm.
    pub fn robots(&self) -> u32 {
        self.scenario.model.robots as u32
    }

    /// Ticks of the run.
    pub fn ticks(&self) -> u32 {
        self.scenario.ticks
    }

    /// The run's deadlines on a machine whose load factor is `load_factor`.
    pub fn deadlines(&self, load_factor: f64) -> crate::deadline::Deadlines {
        crate::deadline::Deadlines::new(
            std::time::Duration::from_secs_f64(self.deadline_s),
            load_factor,
        )
    }

    /// How long the launcher waits for every robot to connect.
    pub fn connect_timeout(&self) -> std::time::Duration {
        std::time::Duration::from_secs_f64(self.connect_timeout_s)
    }

    /// The program robot `robot` runs, if it is not the built-in one.
    pub fn program_of(&self, robot: u32) -> Option<&RobotProgram> {
        self.robot_programs
            .iter()
            .rev()
            .find(|p| p.robots.contains(robot))
    }

    /// Whether robot `robot` runs a program of the user's in a sandbox (and so has an
    /// iceoryx2 namespace of its own).
    pub fn is_sandboxed(&self, robot: u32) -> bool {
        matches!(self.sandbox, Sandbox::Isolated(_)) && self.program_of(robot).is_some()
    }

    /// What robot `robot` runs, as the report names it: the program's command line, or
    /// `swarm robot (<estimator>)`.
    pub fn program_label(&self, robot: u32) -> String {
        self.program_of(robot).map_or_else(
            || format!("swarm robot ({})", self.scenario.estimator),
            RobotProgram::label,
        )
    }

    /// The spec as JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a run spec is plain data") + "\n"
    }

    /// A spec from JSON text; refuses another protocol version.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let spec: RunSpec = serde_json::from_str(text).map_err(|e| e.to_string())?;
        if spec.protocol != crate::PROTOCOL_VERSION {
            return Err(format!(
                "protocol version {}, this swarm speaks {}",
                spec.protocol,
                crate::PROTOCOL_VERSION
            ));
        }
        Ok(spec)
    }

    /// Reads the spec at `path`.
    pub fn read(path: &Path) -> Result<Self, SpecError> {
        let text = std::fs::read_to_string(path).map_err(|source| SpecError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json(&text).map_err(|problem| SpecError::Invalid {
            path: path.to_path_buf(),
            problem,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::{Overrides, Scenario};

    fn spec_of(scenario: &str) -> RunSpec {
        RunSpec {
            protocol: crate::PROTOCOL_VERSION,
            run: "abc".into(),
            scenario: Scenario::load(scenario, Overrides::default()).unwrap(),
            seed: 7,
            window: 4,
            shard_size: 20,
            out: Some("/tmp/x".into()),
            trace: true,
            trace_format: Default::default(),
            log_level: None,
            gateway: None,
            deadline_s: 5.0,
            connect_timeout_s: 60.0,
            robot_programs: Vec::new(),
            live: None,
            tick_rate: None,
            positions_every: 0,
            sandbox: Sandbox::default(),
        }
    }

    fn range(first: u32, last: u32) -> IndexRange {
        IndexRange { first, last }
    }

    fn three_shares() -> GatewaySpec {
        GatewaySpec {
            hosts: vec![
                RemoteShare {
                    robots: range(15, 29),
                    shards: range(1, 1),
                },
                RemoteShare {
                    robots: range(30, 44),
                    shards: range(2, 2),
                },
            ],
            side: GatewaySide::Listen {
                endpoint: "tcp/127.0.0.1:7447".into(),
                dictionary: "credentials/dictionary".into(),
            },
        }
    }

    #[test]
    fn a_credential_is_one_user_password_line_and_its_debug_form_hides_the_password() {
        let c = Credential::parse("host-1:0123abcd\n").unwrap();
        assert_eq!(
            (c.user.as_str(), c.password.as_str()),
            ("host-1", "0123abcd")
        );
        assert_eq!(Credential::parse(&c.line()).unwrap(), c);
        assert!(!format!("{c:?}").contains("0123abcd"));
        for bad in ["", "host-1", "host-1:", ":pw", "host-1:a b"] {
            assert!(Credential::parse(bad).is_err(), "{bad:?} accepted");
        }
    }

    fn claim(name: &str, first: u32, last: u32) -> HostClaim {
        HostClaim {
            name: name.into(),
            robots: range(first, last),
            instance: 1,
        }
    }

    #[test]
    fn a_second_host_under_a_name_in_use_is_refused_while_the_same_host_asking_again_is_not() {
        let g = three_shares();
        let mut claims = Claims::new(&g);
        assert_eq!(claims.admit(&g, &claim("lab2", 30, 44)), Ok(1));
        let impostor = HostClaim {
            instance: 2,
            ..claim("lab2", 30, 44)
        };
        let refused = claims.admit(&g, &impostor).unwrap_err();
        assert!(refused.contains("host name lab2 is in use"), "{refused}");
        assert_eq!(claims.admit(&g, &claim("lab2", 30, 44)), Ok(1));
    }

    #[test]
    fn a_host_is_admitted_to_the_share_it_names_and_again_under_the_same_name() {
        let g = three_shares();
        let mut claims = Claims::new(&g);
        assert_eq!(claims.admit(&g, &claim("lab2", 30, 44)), Ok(1));
        assert_eq!(claims.admit(&g, &claim("lab2", 30, 44)), Ok(1));
        assert_eq!(claims.free(&g), "15..29");
        assert_eq!(claims.admit(&g, &claim("lab1", 15, 29)), Ok(0));
        assert_eq!(claims.free(&g), "none");
        assert_eq!(claims.host(0), Some("lab1"));
        assert_eq!(claims.share_of("lab2"), Some(1));
    }

    #[test]
    fn overlapping_unknown_and_taken_claims_are_refused_saying_what_is_free() {
        let g = three_shares();
        let mut claims = Claims::new(&g);
        claims.admit(&g, &claim("lab1", 15, 29)).unwrap();
        let taken = claims.admit(&g, &claim("lab9", 15, 29)).unwrap_err();
        assert!(
            taken.contains("already host lab1's") && taken.contains("30..44"),
            "{taken}"
        );
        let across = claims.admit(&g, &claim("lab9", 20, 35)).unwrap_err();
        assert!(
            across.contains("cut across") && across.contains("15..29,30..44"),
            "{across}"
        );
        let local = claims.admit(&g, &claim("lab9", 0, 14)).unwrap_err();
        assert!(local.contains("not remote"), "{local}");
        let name = claims.admit(&g, &claim("lab1", 30, 44)).unwrap_err();
        assert!(name.contains("another --name"), "{name}");
        assert_eq!(claims.free(&g), "30..44", "a refusal takes nothing");
    }

    #[test]
    fn a_spec_comes_back_from_json_bit_for_bit() {
        for name in ["ring10", "static10", "track4", "track4-uniform"] {
            let spec = spec_of(name);
            let back = RunSpec::from_json(&spec.to_json()).unwrap();
            assert_eq!(back, spec, "{name}");
            // PartialEq on f64 equates 0.0 and -0.0: compare the bits of the model too.
            let bits = |s: &RunSpec| -> Vec<u64> {
                let m = &s.scenario.model;
                m.transition
                    .iter()
                    .flatten()
                    .chain(&m.initial)
                    .chain(&m.areas)
                    .map(|v| v.to_bits())
                    .collect()
            };
            assert_eq!(bits(&back), bits(&spec), "{name}");
            assert_eq!(
                back.scenario.model.transition_matrix(),
                spec.scenario.model.transition_matrix()
            );
        }
    }

    #[test]
    fn a_spec_of_another_protocol_version_is_refused() {
        let mut spec = spec_of("ring10");
        spec.protocol += 1;
        let err = RunSpec::from_json(&spec.to_json()).unwrap_err();
        assert!(err.contains("protocol version"), "{err}");
        assert!(RunSpec::from_json("{}").is_err());
    }
}
