//! Hosts of their own on one Linux machine, for testing and measuring runs whose robots
//! live on several hosts: each host is a network namespace (`ip netns`) with one veth
//! link to a bridge in the run's namespace, and every robots' host gets a mount
//! namespace (`unshare -m`) with a private tmpfs on `/dev/shm`. The hosts then share
//! nothing but the link: not the loopback, not shared memory.
//!
//! ```text
//!   run namespace                       host namespace k
//!   br0 10.88.0.1/24 ── v<lab>h<k> ═══ p<lab>h<k> 10.88.0.(k+2)/24
//! ```
//!
//! Needs root (CAP_SYS_ADMIN and CAP_NET_ADMIN) and iproute2; [`Lab::available`] says
//! why not where it is missing. Link faults use `tc` (netem where the kernel has it).
//! Dropping a [`Lab`] kills what is left in its namespaces and deletes them.

#![forbid(unsafe_code)]

use std::ffi::OsStr;
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};

/// The lab's subnet: the run's side is `.1`, robots' host `k` is `.(k + 2)`.
const SUBNET: &str = "10.88.0";

/// A name no other lab or probe of this process uses: the pid and a counter.
fn unique_id() -> String {
    static NEXT: AtomicU32 = AtomicU32::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    format!("{:05x}{n:x}", std::process::id() & 0xfffff)
}

/// A run's namespace and its robots' hosts' namespaces, linked by a bridge.
#[derive(Debug)]
pub struct Lab {
    id: String,
    hosts: usize,
}

/// A link impairment, as `tc` gets it on both ends of a host's link.
#[derive(Debug, Clone, PartialEq)]
pub enum Impairment {
    /// `netem delay <ms>ms loss <percent>%`: delay and random loss.
    DelayLoss { delay_ms: u32, loss_percent: f64 },
    /// `tbf rate <kbit>kbit burst <bytes> limit <bytes>`: a slow link with a short queue,
    /// which drops what overflows it (TCP sees loss and retransmits).
    SlowLink { kbit: u32, burst: u32, limit: u32 },
}

impl Impairment {
    fn tc_args(&self) -> Vec<String> {
        match self {
            Impairment::DelayLoss {
                delay_ms,
                loss_percent,
            } => vec![
                "netem".into(),
                "delay".into(),
                format!("{delay_ms}ms"),
                "loss".into(),
                format!("{loss_percent}%"),
            ],
            Impairment::SlowLink { kbit, burst, limit } => vec![
                "tbf".into(),
                "rate".into(),
                format!("{kbit}kbit"),
                "burst".into(),
                burst.to_string(),
                "limit".into(),
                limit.to_string(),
            ],
        }
    }
}

/// Runs `ip` (or any program) and says what failed.
fn sh(program: &str, args: &[&str]) -> Result<String, String> {
    let out = Command::new(program)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| format!("{program}: {e}"))?;
    if out.status.success() {
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    } else {
        Err(format!(
            "{program} {}: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        ))
    }
}

/// `program args` inside network namespace `ns` (`ip netns exec`).
fn in_ns(ns: &str, program_and_args: &[&str]) -> Result<String, String> {
    let mut all = vec!["netns", "exec", ns];
    all.extend_from_slice(program_and_args);
    sh("ip", &all)
}

impl Lab {
    /// Whether this machine lets a process make hosts of their own; `Err` says why not
    /// (not root, no iproute2, namespaces refused).
    pub fn available() -> Result<(), String> {
        let probe = format!("swprobe{}", unique_id());
        sh("ip", &["netns", "add", &probe])
            .map_err(|e| format!("network namespaces are not available here: {e}"))?;
        let mounts = in_ns(
            &probe,
            &[
                "unshare",
                "-m",
                "sh",
                "-c",
                "mount -t tmpfs swarm-shm /dev/shm",
            ],
        );
        let _ = sh("ip", &["netns", "del", &probe]);
        mounts.map(|_| ()).map_err(|e| {
            format!("a private /dev/shm (unshare -m, mount -t tmpfs) is not available here: {e}")
        })
    }

    /// A run namespace and `hosts` robots' hosts, each linked to the run's bridge.
    pub fn new(hosts: usize) -> Result<Self, String> {
        let lab = Self {
            id: unique_id(),
            hosts,
        };
        lab.build()?;
        Ok(lab)
    }

    fn build(&self) -> Result<(), String> {
        let run = self.run_namespace();
        sh("ip", &["netns", "add", &run])?;
        let in_run = |args: &[&str]| in_ns(&run, &[&["ip"], args].concat());
        in_run(&["link", "set", "lo", "up"])?;
        in_run(&["link", "add", "br0", "type", "bridge"])?;
        in_run(&["addr", "add", &format!("{SUBNET}.1/24"), "dev", "br0"])?;
        in_run(&["link", "set", "br0", "up"])?;
        for k in 0..self.hosts {
            let host = self.host_namespace(k);
            let (outer, inner) = (self.run_port(k), self.host_port(k));
            sh("ip", &["netns", "add", &host])?;
            sh(
                "ip",
                &[
                    "link", "add", &outer, "type", "veth", "peer", "name", &inner,
                ],
            )?;
            sh("ip", &["link", "set", &outer, "netns", &run])?;
            sh("ip", &["link", "set", &inner, "netns", &host])?;
            in_run(&["link", "set", &outer, "master", "br0"])?;
            in_run(&["link", "set", &outer, "up"])?;
            let in_host = |args: &[&str]| in_ns(&host, &[&["ip"], args].concat());
            in_host(&["link", "set", "lo", "up"])?;
            in_host(&[
                "addr",
                "add",
                &format!("{}/24", self.host_address(k)),
                "dev",
                &inner,
            ])?;
            in_host(&["link", "set", &inner, "up"])?;
        }
        Ok(())
    }

    /// The run's namespace.
    pub fn run_namespace(&self) -> String {
        format!("swl{}r", self.id)
    }

    /// Robots' host `k`'s namespace.
    pub fn host_namespace(&self, k: usize) -> String {
        format!("swl{}h{k}", self.id)
    }

    /// The run's address on the lab's link.
    pub fn run_address(&self) -> String {
        format!("{SUBNET}.1")
    }

    /// Robots' host `k`'s address.
    pub fn host_address(&self, k: usize) -> String {
        format!("{SUBNET}.{}", k + 2)
    }

    /// Host `k`'s link end on the run's bridge (in the run's namespace).
    fn run_port(&self, k: usize) -> String {
        format!("v{}h{k}", self.id)
    }

    /// Host `k`'s link end in its own namespace.
    fn host_port(&self, k: usize) -> String {
        format!("p{}h{k}", self.id)
    }

    /// Both ends of host `k`'s link: (namespace, device) on the run's side, then the host's.
    fn link_ends(&self, k: usize) -> [(String, String); 2] {
        [
            (self.run_namespace(), self.run_port(k)),
            (self.host_namespace(k), self.host_port(k)),
        ]
    }

    /// The hosts in the lab.
    pub fn hosts(&self) -> usize {
        self.hosts
    }

    /// `program args` in the run's namespace (the machine's own `/dev/shm`).
    pub fn run_command<I, S>(&self, program: &Path, args: I) -> Command
    where
        I: IntoIterator<Item = S>,
        S: AsRef<OsStr>,
    {
        let mut cmd = Command::new("ip");
        cmd.args(["netns", "exec", &self.run_namespace()])
            .arg(program)
            .args(args);
        cmd
    }

    /// `program args` on robots' host `k`: in its network namespace and in a mount
    /// namespace of its own with an empty tmpfs on `/dev/shm`. When the program has
    /// exited, what is left in that `/dev/shm` is listed, one name a line, in `leftovers`
    /// (the tmpfs vanishes with the namespace, so this is the only way to see it), and the
    /// command exits with the program's code.
    pub fn host_command<I, S>(&self, k: usize, program: &Path, args: I, leftovers: &Path) -> Command
    where
        I: IntoIterator<Item = S>,
        S: AsRef<OsStr>,
    {
        let mut cmd = Command::new("ip");
        cmd.args(["netns", "exec", &self.host_namespace(k)])
            .args(["unshare", "-m", "--propagation", "private", "sh", "-c"])
            .arg(
                "mount -t tmpfs -o size=1g swarm-shm /dev/shm || exit 97; \
                 \"$@\"; code=$?; ls -A /dev/shm > \"$SWARM_LAB_LEFT\"; exit $code",
            )
            .arg("sh")
            .arg(program)
            .args(args)
            .env("SWARM_LAB_LEFT", leftovers);
        cmd
    }

    /// Sets robots' host `k`'s link down (`up = false`) or up again, at the run's bridge.
    pub fn set_link(&self, k: usize, up: bool) -> Result<(), String> {
        let state = if up { "up" } else { "down" };
        in_ns(
            &self.run_namespace(),
            &["ip", "link", "set", &self.run_port(k), state],
        )
        .map(|_| ())
    }

    /// Puts `impairment` on both ends of robots' host `k`'s link (each end shapes what it
    /// sends). `Err` when the kernel lacks the queueing discipline (netem is a module that
    /// some kernels do not have).
    pub fn impair(&self, k: usize, impairment: &Impairment) -> Result<(), String> {
        let discipline = impairment.tc_args();
        let discipline: Vec<&str> = discipline.iter().map(String::as_str).collect();
        for (ns, dev) in self.link_ends(k) {
            let add = ["tc", "qdisc", "add", "dev", &dev, "root"];
            in_ns(&ns, &[&add[..], &discipline].concat())?;
        }
        Ok(())
    }

    /// Packets the impairment on host `k`'s link dropped so far, both ends together (from
    /// `tc -s qdisc`).
    pub fn dropped(&self, k: usize) -> u64 {
        self.link_ends(k)
            .iter()
            .filter_map(|(ns, dev)| in_ns(ns, &["tc", "-s", "qdisc", "show", "dev", dev]).ok())
            .map(|text| dropped_in(&text))
            .sum()
    }

    /// Process ids still running in any of the lab's namespaces.
    pub fn pids(&self) -> Vec<u32> {
        let mut all = Vec::new();
        for ns in self.namespaces() {
            if let Ok(text) = sh("ip", &["netns", "pids", &ns]) {
                all.extend(
                    text.split_whitespace()
                        .filter_map(|p| p.parse::<u32>().ok()),
                );
            }
        }
        all
    }

    fn namespaces(&self) -> Vec<String> {
        let mut all = vec![self.run_namespace()];
        all.extend((0..self.hosts).map(|k| self.host_namespace(k)));
        all
    }
}

/// The `dropped N` counts of `tc -s qdisc show` output, summed.
fn dropped_in(text: &str) -> u64 {
    let words: Vec<&str> = text.split_whitespace().collect();
    words
        .windows(2)
        .filter(|w| w[0] == "(dropped" || w[0] == "dropped")
        .filter_map(|w| w[1].trim_end_matches(',').parse::<u64>().ok())
        .sum()
}

impl Drop for Lab {
    fn drop(&mut self) {
        for pid in self.pids() {
            let _ = sh("kill", &["-KILL", &pid.to_string()]);
        }
        for ns in self.namespaces() {
            let _ = sh("ip", &["netns", "del", &ns]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drop_counts_are_read_from_tc_statistics() {
        let text = " Sent 6216 bytes 53 pkt (dropped 7, overlimits 0 requeues 0)\n backlog 0b 0p requeues 0\n";
        assert_eq!(dropped_in(text), 7);
    }
}
