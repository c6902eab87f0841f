//! The launcher's side of the robot spawner (`swarm spawner`, [`crate::process::spawner`]):
//! one request line per built-in robot, answered with the forked robot's process id. The
//! robots become the launcher's own children (it is their child subreaper), so they are
//! reaped, measured and signalled like every other process of the run.

use std::io::{BufRead, BufReader, Write};
use std::os::fd::AsFd;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Duration;

/// How long the launcher waits for the spawner to answer one request: a stopped or hung
/// spawner must not hang the run.
const ANSWER_TIMEOUT: Duration = Duration::from_secs(10);

/// Makes this process the child subreaper of its descendants: a process whose parent exits
/// is re-parented here, not to init. The spawner's robots rely on it.
pub fn become_subreaper() -> Result<(), String> {
    // SAFETY: prctl with integer arguments only.
    if unsafe { libc::prctl(libc::PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) } != 0 {
        return Err(format!(
            "becoming the robots' subreaper: {}",
            std::io::Error::last_os_error()
        ));
    }
    Ok(())
}

/// A running spawner.
pub struct Spawner {
    child: Child,
    requests: ChildStdin,
    answers: BufReader<ChildStdout>,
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
        })
    }

    /// The spawner's process id.
    pub fn pid(&self) -> i32 {
        self.child.id() as i32
    }

    /// Forks robot `robot` (`join`: a restarted robot); returns its process id.
    pub fn spawn(&mut self, robot: u32, join: bool) -> Result<i32, String> {
        let gone = |e: std::io::Error| format!("the robot spawner is gone: {e}");
        writeln!(self.requests, "{robot} {}", u8::from(join))
            .and_then(|()| self.requests.flush())
            .map_err(gone)?;
        if self.answers.buffer().is_empty() && !readable(&self.answers, ANSWER_TIMEOUT) {
            return Err(format!(
                "the robot spawner did not answer within {} s (stopped or hung)",
                ANSWER_TIMEOUT.as_secs()
            ));
        }
        let mut line = String::new();
        match self.answers.read_line(&mut line) {
            Ok(0) => Err("the robot spawner ended".into()),
            Ok(_) => {
                let line = line.trim_end();
                match line.strip_prefix("error: ") {
                    Some(reason) => Err(format!("spawning robot {robot}: {reason}")),
                    None => line
                        .parse()
                        .map_err(|_| format!("the robot spawner answered `{line}`")),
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
