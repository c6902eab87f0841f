//! The launcher's side of the robot spawner (`swarm spawner`, [`crate::process::spawner`]):
//! one request line per built-in robot, answered with the forked robot's process id. The
//! robots become the launcher's own children (it is their child subreaper), so they are
//! reaped, measured and signalled like every other process of the run.
//!
//! Requests may run ahead of their answers ([`Spawner::request`], [`Spawner::answer`]): the
//! spawner then forks the next robot while the launcher takes in the last one, and neither
//! waits for the other between robots.

use std::collections::VecDeque;
use std::io::{BufRead, BufReader, Write};
use std::os::fd::AsFd;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Duration;

use swarm_wire::spec::Start;

/// How long the launcher waits for the spawner to answer one request: a stopped or hung
/// spawner must not hang the run.
const ANSWER_TIMEOUT: Duration = Duration::from_secs(10);

/// Makes this process the child subreaper of its descendants: a process whose parent exits
/// is re-parented here, not to init. The spawner's robots rely on it.
pub fn become_subreaper() -> Result<(), String> {
    // rustix takes a process id for the flag: any one that is not 0 sets it.
    rustix::process::set_child_subreaper(Some(rustix::process::getpid()))
        .map_err(|e| format!("becoming the robots' subreaper: {e}"))
}

/// Why the spawner did not fork a robot.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// It answered that it could not (the fork failed, say); it still answers the
    /// requests after this one.
    Refused(String),
    /// It did not answer: stopped, hung, gone, or it answered nonsense. Requests after this
    /// one may never be answered.
    Lost(String),
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::Refused(why) | Refusal::Lost(why) => f.write_str(why),
        }
    }
}

/// A running spawner.
pub struct Spawner {
    child: Child,
    requests: ChildStdin,
    answers: BufReader<ChildStdout>,
    /// Robots asked for and not yet answered, oldest first.
    pending: VecDeque<u32>,
}

impl Spawner {
    /// Starts `command` (`swarm spawner --spec FILE`, with whatever the supervisor sets on
    /// every child) with piped stdin and stdout.
    pub fn start(mut command: Command) -> Result<Self, String> {
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("starting the robot spawner: {e}"))?;
        let requests = child.stdin.take().expect("piped stdin");
        let answers = BufReader::new(child.stdout.take().expect("piped stdout"));
        Ok(Self {
            child,
            requests,
            answers,
            pending: VecDeque::new(),
        })
    }

    /// The spawner's process id.
    pub fn pid(&self) -> i32 {
        self.child.id() as i32
    }

    /// Forks robot `robot` (`start`: fresh or restarted) and waits for it; returns its
    /// process id. Answers to earlier requests must have been taken.
    pub fn spawn(&mut self, robot: u32, start: Start) -> Result<i32, Refusal> {
        debug_assert!(
            self.pending.is_empty(),
            "answers of earlier requests not taken"
        );
        self.request(robot, start)?;
        self.answer().expect("one request pending").1
    }

    /// Asks for robot `robot` (`start`: fresh or restarted) without waiting for it; its
    /// answer comes, in the order asked, from [`Spawner::answer`].
    pub fn request(&mut self, robot: u32, start: Start) -> Result<(), Refusal> {
        writeln!(self.requests, "{robot} {}", start.env_value())
            .and_then(|()| self.requests.flush())
            .map_err(|e| Refusal::Lost(format!("the robot spawner is gone: {e}")))?;
        self.pending.push_back(robot);
        Ok(())
    }

    /// How many requests wait for their answer.
    pub fn pending(&self) -> usize {
        self.pending.len()
    }

    /// The robots of the requests not answered yet, oldest first; they are forgotten.
    pub fn take_pending(&mut self) -> Vec<u32> {
        self.pending.drain(..).collect()
    }

    /// The answer to the oldest request not answered yet: its robot, and the robot's
    /// process id or why there is none; `None` if no request waits.
    pub fn answer(&mut self) -> Option<(u32, Result<i32, Refusal>)> {
        let robot = self.pending.pop_front()?;
        Some((robot, self.read_answer(robot)))
    }

    fn read_answer(&mut self, robot: u32) -> Result<i32, Refusal> {
        let gone = |e: std::io::Error| Refusal::Lost(format!("the robot spawner is gone: {e}"));
        if self.answers.buffer().is_empty() && !readable(&self.answers, ANSWER_TIMEOUT) {
            return Err(Refusal::Lost(format!(
                "the robot spawner did not answer within {} s (stopped or hung)",
                ANSWER_TIMEOUT.as_secs()
            )));
        }
        let mut line = String::new();
        match self.answers.read_line(&mut line) {
            Ok(0) => Err(Refusal::Lost("the robot spawner ended".into())),
            Ok(_) => {
                let line = line.trim_end();
                match line.strip_prefix("error: ") {
                    Some(reason) => Err(Refusal::Refused(format!(
                        "spawning robot {robot}: {reason}"
                    ))),
                    None => line
                        .parse()
                        .map_err(|_| Refusal::Lost(format!("the robot spawner answered `{line}`"))),
                }
            }
            Err(e) => Err(gone(e)),
        }
    }

    /// Ends a spawner that failed: SIGKILL at once, so that a hung one cannot fork a robot
    /// the launcher has started another way meanwhile.
    pub fn abandon(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// Ends the spawner: end of input, then SIGKILL if it has not left within a second.
    pub fn finish(mut self) {
        drop(self.requests);
        for _ in 0..100 {
            // Reaped already (the supervisor waits for any child) or exited now.
            if !matches!(self.child.try_wait(), Ok(None)) {
                return;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// How long a robot a failed spawner forked a moment ago gets to take its own command line
/// (it does at once unless stopped) before it is killed.
const UNNAMED_GRACE: Duration = Duration::from_secs(2);

/// What a failed spawner left running, once it has been ended: the robots it forked and
/// never reported (it died or stopped between the fork and the answer), as (robot, process
/// id), and how many processes were killed. The robots run normally and can be taken on as
/// they are; started again by exec, a robot would run twice, and a new process could not
/// take the old one's place in its shard.
#[derive(Debug, Default)]
pub struct LeftBehind {
    pub robots: Vec<(u32, i32)>,
    /// Robots forked a moment ago that had not taken their robot's command line within
    /// [`UNNAMED_GRACE`] (they hold no iceoryx2 resource yet), and robots whose command line
    /// names no robot.
    pub killed: usize,
}

/// Finds what a failed spawner left among this launcher's children (it is their
/// subreaper): processes of its own binary running as `spawner` or `robot` whose ids are
/// not `known`. A robot forked a moment ago still shows the spawner's command line: those
/// are waited for up to [`UNNAMED_GRACE`], then killed, so that every robot counted says
/// which one it is.
pub fn left_behind(known: impl Fn(i32) -> bool) -> LeftBehind {
    let mut left = LeftBehind::default();
    let exe = std::fs::read_link("/proc/self/exe").ok();
    // Processes already sent SIGKILL, which may take a moment to die.
    let mut killed = std::collections::HashSet::new();
    let started = std::time::Instant::now();
    loop {
        let (unnamed, robots) = unknown_children(&known, exe.as_deref());
        if unnamed.is_empty() {
            for (pid, robot) in robots {
                match robot {
                    Some(robot) => left.robots.push((robot, pid)),
                    None => {
                        kill(pid);
                        killed.insert(pid);
                    }
                }
            }
            left.killed = killed.len();
            return left;
        }
        if started.elapsed() > UNNAMED_GRACE {
            for pid in unnamed {
                if killed.insert(pid) {
                    kill(pid);
                }
            }
        }
        std::thread::sleep(Duration::from_millis(1));
    }
}

/// Live children of this process running its binary `exe` and not `known`: those that show
/// the spawner's command line, and those that show a robot's, with the robot's index if it
/// names one.
fn unknown_children(
    known: &impl Fn(i32) -> bool,
    exe: Option<&std::path::Path>,
) -> (Vec<i32>, Vec<(i32, Option<u32>)>) {
    let (mut unnamed, mut robots) = (Vec::new(), Vec::new());
    for p in live_children() {
        if known(p.pid) || p.exe().ok().as_deref() != exe {
            continue;
        }
        let Ok(args) = p.cmdline() else { continue };
        match args.get(1).map(String::as_str) {
            Some("spawner") => unnamed.push(p.pid),
            Some("robot") => {
                let index = args.iter().position(|a| a == "--robot");
                let robot = index.and_then(|i| args.get(i + 1)?.parse().ok());
                robots.push((p.pid, robot));
            }
            _ => {}
        }
    }
    (unnamed, robots)
}

/// The children of this process that have not exited; as a subreaper, it also has those
/// whose own parent is gone.
pub fn live_children() -> Vec<procfs::process::Process> {
    let me = std::process::id() as i32;
    procfs::process::all_processes().map_or_else(
        |_| Vec::new(),
        |all| {
            all.flatten()
                .filter(|p| p.stat().is_ok_and(|s| s.ppid == me && s.state != 'Z'))
                .collect()
        },
    )
}

/// SIGKILL to process `pid`, one of this process's children.
pub fn kill(pid: i32) {
    if let Some(pid) = rustix::process::Pid::from_raw(pid) {
        let _ = rustix::process::kill_process(pid, rustix::process::Signal::KILL);
    }
}

/// Whether `answers` has something to read within `timeout`.
fn readable(answers: &BufReader<ChildStdout>, timeout: Duration) -> bool {
    let fd = answers.get_ref().as_fd();
    let mut fds = [rustix::event::PollFd::new(
        &fd,
        rustix::event::PollFlags::IN,
    )];
    let timeout = rustix::event::Timespec::try_from(timeout).ok();
    loop {
        match rustix::event::poll(&mut fds, timeout.as_ref()) {
            Ok(n) => return n > 0,
            Err(rustix::io::Errno::INTR) => {}
            Err(_) => return false,
        }
    }
}
