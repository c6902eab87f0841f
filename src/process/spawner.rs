//! The robot spawner: a process that reads the run spec once and then forks the run's
//! built-in robots from itself, without exec. A robot forked this way skips what every
//! exec pays again (loading and relocating the binary, parsing the command line and the
//! spec, setting up logging) and shares those pages with the spawner copy-on-write.
//!
//! The spawner holds no iceoryx2 resource and runs one thread, so a fork copies nothing a
//! robot must not have; each robot creates its own node after the fork. Every robot is
//! forked through a short-lived middle process that exits at once, so the robot is
//! re-parented to the launcher (a child subreaper): the launcher reaps it, reads its CPU
//! time and sees it die exactly as it sees an exec'd child.
//!
//! Protocol on the spawner's stdin and stdout, one line each way per robot: the launcher
//! writes `ROBOT JOIN` (`JOIN` 1 for a restarted robot), the spawner answers the robot's
//! process id, or `error: REASON`. End of input ends the spawner.

use std::io::{BufRead, Read, Write};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use swarm_wire::RunSpec;

use super::load;
use crate::cli::SpawnerArgs;

/// How long a forked robot waits for its middle process to exit before it gives up.
const REPARENT_TIMEOUT: Duration = Duration::from_secs(10);

/// The argument that makes room in the spawner's command line for a robot's (see
/// [`Title`]): longer than what a robot's adds (`--robot 4294967295 --join`, and `robot`
/// is shorter than `spawner`).
pub const TITLE_ROOM: &str = "................................";

/// `swarm spawner --spec FILE [--title-room ...]`.
pub fn main(args: SpawnerArgs) -> ExitCode {
    let mut spec = match load(&args.process) {
        Ok(s) => Some(s),
        Err(code) => return code,
    };
    let title = Title::of_this_process();
    // Looked up once here, so that no forked robot reads cgroup files for it again.
    let _ = swarm_wire::deadline::machine_load_factor();
    let spec_path = args.process.spec.display().to_string();
    let exe = std::env::args().next().unwrap_or_else(|| "swarm".into());
    let launcher = rustix::process::getppid().map_or(0, |p| p.as_raw_nonzero().get());
    let stdin = std::io::stdin();
    let mut stdout = std::io::stdout();
    for line in stdin.lock().lines().map_while(Result::ok) {
        let reply = parse_request(&line)
            .and_then(|(robot, join)| {
                let text = robot_command_line(&exe, &spec_path, robot, join);
                let rename = || {
                    if let Some(title) = &title {
                        title.write(&text);
                    }
                };
                fork_robot(&mut spec, robot, join, launcher, rename)
            })
            .map_or_else(|e| format!("error: {e}"), |pid| pid.to_string());
        if writeln!(stdout, "{reply}")
            .and_then(|()| stdout.flush())
            .is_err()
        {
            break;
        }
    }
    ExitCode::SUCCESS
}

/// `ROBOT JOIN` as (robot, join).
fn parse_request(line: &str) -> Result<(u32, bool), String> {
    let mut words = line.split_whitespace();
    let robot = words.next().and_then(|w| w.parse().ok());
    let join = words.next().and_then(|w| match w {
        "0" => Some(false),
        "1" => Some(true),
        _ => None,
    });
    match (robot, join, words.next()) {
        (Some(robot), Some(join), None) => Ok((robot, join)),
        _ => Err(format!("request `{line}` is not `ROBOT JOIN`")),
    }
}

/// Forks robot `robot` through a middle process that exits at once; returns the robot's
/// process id. The spec is taken only in the robot's copy of this process.
fn fork_robot(
    spec: &mut Option<RunSpec>,
    robot: u32,
    join: bool,
    launcher: i32,
    rename: impl FnOnce(),
) -> Result<i32, String> {
    let robots = spec.as_ref().map_or(0, RunSpec::robots);
    if robot >= robots {
        return Err(format!(
            "robot {robot}: the run has robots 0..{}",
            robots - 1
        ));
    }
    let (mut from_middle, mut to_spawner) = std::io::pipe().map_err(|e| format!("pipe: {e}"))?;
    // SAFETY: this process runs one thread and holds no iceoryx2 resource; the middle
    // process only forks, writes one number and leaves with `_exit`.
    let middle = unsafe { libc::fork() };
    if middle == 0 {
        drop(from_middle);
        // SAFETY: as above; the robot's branch never returns.
        let (middle, pid) = unsafe { (libc::getpid(), libc::fork()) };
        if pid == 0 {
            drop(to_spawner);
            rename();
            let spec = spec.take().expect("the spawner holds the spec");
            robot_child(spec, robot, join, middle, launcher);
        }
        let _ = to_spawner.write_all(&pid.to_ne_bytes());
        // SAFETY: leaving the middle process without running the spawner's exit code.
        unsafe { libc::_exit(i32::from(pid < 0)) };
    }
    drop(to_spawner);
    if middle < 0 {
        return Err(format!("fork: {}", std::io::Error::last_os_error()));
    }
    let mut bytes = [0u8; 4];
    let read = from_middle.read_exact(&mut bytes);
    // SAFETY: reaping our own child.
    unsafe {
        let mut status = 0;
        while libc::waitpid(middle, &mut status, 0) < 0
            && std::io::Error::last_os_error().kind() == std::io::ErrorKind::Interrupted
        {}
    }
    let pid = i32::from_ne_bytes(bytes);
    if read.is_err() || pid <= 0 {
        return Err(format!("forking robot {robot} failed"));
    }
    Ok(pid)
}

/// The robot's side of the fork: stdin and stdout from `/dev/null` (the spawner's are its
/// pipes to the launcher), no other inherited descriptor, re-parented to the launcher and
/// bound to die with it, then the robot itself; never returns.
fn robot_child(spec: RunSpec, robot: u32, join: bool, middle: i32, launcher: i32) -> ! {
    // SAFETY: plain system calls on this process's own descriptors.
    unsafe {
        let null = libc::open(c"/dev/null".as_ptr(), libc::O_RDWR);
        if null >= 0 {
            libc::dup2(null, 0);
            libc::dup2(null, 1);
        }
        libc::syscall(libc::SYS_close_range, 3u32, u32::MAX, 0u32);
    }
    let parent = || rustix::process::getppid().map_or(0, |p| p.as_raw_nonzero().get());
    let started = Instant::now();
    // Until the middle process has exited; then the parent is the launcher, or something
    // else if the launcher is gone already.
    while parent() == middle {
        if started.elapsed() > REPARENT_TIMEOUT {
            tracing::error!(
                "robot {robot}: its middle process {middle} has not exited within {} s",
                REPARENT_TIMEOUT.as_secs()
            );
            // SAFETY: leaving the forked process without running the spawner's exit code.
            unsafe { libc::_exit(1) };
        }
        std::thread::sleep(Duration::from_micros(50));
    }
    // Die with the launcher, even if it is SIGKILLed; if it is gone already, leave now.
    let _ = rustix::process::set_parent_process_death_signal(Some(rustix::process::Signal::TERM));
    if parent() != launcher {
        // SAFETY: as above.
        unsafe { libc::_exit(1) };
    }
    let code = super::robot::run(spec, robot, join);
    let _ = std::io::stderr().flush();
    // SAFETY: as above: the robot's ports were dropped by `run`; nothing else is owed.
    unsafe { libc::_exit(i32::from(code)) }
}

/// The command line of robot `robot` as the launcher would exec it.
fn robot_command_line(exe: &str, spec: &str, robot: u32, join: bool) -> Vec<String> {
    let role = crate::run::lifecycle::Role::Robot(robot);
    let mut words = vec![exe.to_string()];
    words.extend(crate::run::supervisor::child_args(
        role,
        std::path::Path::new(spec),
        join,
    ));
    words
}

/// This process's command line in its own memory (`/proc/self/cmdline` reads it from
/// there): a forked robot writes its own over it, so that `ps` and `pgrep -f` show each
/// robot as `swarm robot --spec FILE --robot I` rather than as the spawner.
struct Title {
    start: usize,
    len: usize,
}

impl Title {
    fn of_this_process() -> Option<Self> {
        let stat = procfs::process::Process::myself().ok()?.stat().ok()?;
        let (start, end) = (stat.arg_start?, stat.arg_end?);
        (end > start).then(|| Self {
            start: start as usize,
            len: (end - start) as usize,
        })
    }

    /// Writes `words`, each ended by a NUL, and zeroes the rest; words that do not fit are
    /// left out whole.
    fn write(&self, words: &[String]) {
        let mut text = Vec::with_capacity(self.len);
        for word in words {
            if text.len() + word.len() + 1 > self.len {
                break;
            }
            text.extend_from_slice(word.as_bytes());
            text.push(0);
        }
        text.resize(self.len, 0);
        // SAFETY: `start..start + len` is this process's argument area, written by the
        // kernel at exec; a forked robot no longer needs the spawner's arguments there.
        unsafe { std::ptr::copy_nonoverlapping(text.as_ptr(), self.start as *mut u8, self.len) };
    }
}

#[cfg(test)]
mod tests {
    use super::{parse_request, robot_command_line};

    #[test]
    fn a_robot_is_titled_with_the_command_line_swarm_robot_would_have() {
        assert_eq!(
            robot_command_line("swarm", "/r/spec.json", 7, true).join(" "),
            "swarm robot --spec /r/spec.json --robot 7 --join"
        );
    }

    #[test]
    fn requests_name_a_robot_and_whether_it_joins_and_nothing_else() {
        assert_eq!(parse_request("12 0"), Ok((12, false)));
        assert_eq!(parse_request("3 1"), Ok((3, true)));
        for bad in ["", "12", "x 0", "12 2", "12 0 7", "-1 0"] {
            assert!(parse_request(bad).is_err(), "{bad:?} accepted");
        }
    }
}
