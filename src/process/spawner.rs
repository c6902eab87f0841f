//! The robot spawner: a process that reads the run spec once and then forks the run's
//! built-in robots from itself, without exec. A robot forked this way skips what every
//! exec pays again (loading and relocating the binary, parsing the command line and the
//! spec, setting up logging) and shares those pages with the spawner copy-on-write.
//!
//! The spawner holds no iceoryx2 resource and runs one thread, so a fork copies nothing a
//! robot must not have; each robot creates its own node after the fork. Every robot is
//! forked as the launcher's child, not the spawner's ([`fork_for_parent`]): the launcher
//! reaps it, reads its CPU time and sees it die exactly as it sees an exec'd child.
//!
//! Protocol on the spawner's stdin and stdout, one line each way per robot: the launcher
//! writes `ROBOT JOIN` (`JOIN` 1 for a restarted robot), the spawner answers the robot's
//! process id, or `error: REASON`. End of input ends the spawner.

use std::io::{BufRead, Write};

use swarm_wire::RunSpec;
use swarm_wire::spec::Start;

use super::load;
use crate::cli::SpawnerArgs;

/// `swarm spawner --spec FILE [--title-room ...]`.
pub fn main(args: SpawnerArgs) -> crate::error::Result<()> {
    let mut spec = Some(load(&args.process)?);
    let title = Title::of_this_process();
    // Looked up once here, so that no forked robot reads cgroup files for it again.
    let _ = swarm_wire::deadline::machine_load_factor();
    let spec_path = args.process.spec.display().to_string();
    let exe = std::env::args().next().unwrap_or_else(|| "swarm".into());
    let launcher = rustix::process::getppid().map_or(0, |p| p.as_raw_nonzero().get());
    let stdin = std::io::stdin();
    let mut stdout = std::io::stdout();
    // The robot programs' stderr, which the launcher hands on as descriptor 3 when it has
    // sandboxed ones to start.
    let program_stderr = rustix::io::fcntl_getfd(unsafe {
        // SAFETY: only asks whether descriptor 3 is open.
        std::os::fd::BorrowedFd::borrow_raw(PROGRAM_STDERR)
    })
    .is_ok()
    .then_some(PROGRAM_STDERR);
    let mut filters = None;
    for line in stdin.lock().lines().map_while(Result::ok) {
        let reply = parse_request(&line)
            .and_then(|(robot, start)| {
                if let Some(command) = spec
                    .as_ref()
                    .filter(|s| s.is_sandboxed(robot))
                    .and_then(|s| s.program_of(robot))
                    .map(|p| p.command.clone())
                {
                    let spec = spec.as_ref().expect("the spawner holds the spec");
                    return fork_sandboxed(
                        spec,
                        &args.process.spec,
                        &command,
                        robot,
                        start,
                        launcher,
                        program_stderr,
                        &mut filters,
                    );
                }
                let text = robot_command_line(&exe, &spec_path, robot, start);
                let rename = || {
                    if let Some(title) = &title {
                        title.write(&text);
                    }
                };
                fork_robot(&mut spec, robot, start, launcher, rename)
            })
            .map_or_else(|e| format!("error: {e}"), |pid| pid.to_string());
        if writeln!(stdout, "{reply}")
            .and_then(|()| stdout.flush())
            .is_err()
        {
            break;
        }
    }
    Ok(())
}

/// Where the spawner finds the robot programs' stderr.
const PROGRAM_STDERR: i32 = 3;

/// Forks robot `robot`'s program `command` into a sandbox of its own
/// ([`crate::sandbox`]) as a child of the launcher; returns its process id.
#[allow(clippy::too_many_arguments)]
fn fork_sandboxed(
    spec: &RunSpec,
    spec_path: &std::path::Path,
    command: &[String],
    robot: u32,
    start: Start,
    launcher: i32,
    stderr: Option<i32>,
    filters: &mut Option<std::sync::Arc<crate::sandbox::Filters>>,
) -> Result<i32, String> {
    let swarm_wire::spec::Sandbox::Isolated(limits) = &spec.sandbox else {
        return Err(format!("robot {robot} is not sandboxed"));
    };
    let filters = match filters {
        Some(f) => f.clone(),
        None => filters
            .insert(std::sync::Arc::new(crate::sandbox::Filters::build()?))
            .clone(),
    };
    let prepared =
        crate::sandbox::Prepared::new(spec, spec_path, command, robot, start, limits, filters)?;
    let namespaces =
        (libc::CLONE_NEWUSER | libc::CLONE_NEWNS | libc::CLONE_NEWPID | libc::CLONE_NEWIPC) as u64;
    // SAFETY: this process runs one thread and holds no iceoryx2 resource; the robot's
    // branch never returns.
    match unsafe { fork_for_parent(namespaces) } {
        Ok(0) => crate::sandbox::enter_and_exec(&prepared, launcher, stderr),
        Ok(pid) => Ok(pid),
        Err(e) => Err(format!(
            "forking robot {robot} into its sandbox failed: {e}"
        )),
    }
}

/// `ROBOT JOIN` as (robot, start).
fn parse_request(line: &str) -> Result<(u32, Start), String> {
    let mut words = line.split_whitespace();
    let robot = words.next().and_then(|w| w.parse().ok());
    let start = words.next().and_then(|w| match w {
        "0" => Some(Start::Fresh),
        "1" => Some(Start::Rejoin),
        _ => None,
    });
    match (robot, start, words.next()) {
        (Some(robot), Some(start), None) => Ok((robot, start)),
        _ => Err(format!("request `{line}` is not `ROBOT JOIN`")),
    }
}

/// Forks robot `robot` as a child of the launcher; returns the robot's process id. The spec
/// is taken only in the robot's copy of this process.
fn fork_robot(
    spec: &mut Option<RunSpec>,
    robot: u32,
    start: Start,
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
    // SAFETY: this process runs one thread and holds no iceoryx2 resource; the robot's
    // branch never returns.
    match unsafe { fork_for_parent(0) } {
        Ok(0) => {
            rename();
            let spec = spec.take().expect("the spawner holds the spec");
            robot_child(spec, robot, start, launcher)
        }
        Ok(pid) => Ok(pid),
        Err(e) => Err(format!("forking robot {robot} failed: {e}")),
    }
}

/// `fork(2)` whose child is this process's parent's child, not its own (`clone3` with
/// `CLONE_PARENT`): a forked robot is the launcher's child from its first instruction, so
/// the launcher (its child subreaper) reaps it, reads its CPU time and sees it die exactly
/// as it sees an exec'd child, with no middle process to fork through, wait for and tear
/// down. The rest is what glibc's `fork` does for a process of one thread: the child's
/// thread id is written into the word glibc keeps it in (`CLONE_CHILD_SETTID` and
/// `CLONE_CHILD_CLEARTID` on the address `PR_GET_TID_ADDRESS` gives), and the child
/// registers this thread's robust-futex list with the kernel again. Where `clone3` is
/// refused with ENOSYS, as container runtimes' default seccomp filters do (Docker's among
/// them) so that callers fall back, the same is asked of `clone`.
///
/// `namespaces` are `CLONE_NEW*` flags: the child starts in new namespaces of those kinds
/// (a sandboxed robot program's).
///
/// # Safety
/// As for `fork`: the calling process must run one thread.
unsafe fn fork_for_parent(namespaces: u64) -> std::io::Result<i32> {
    let thread = ThisThread::get()?;
    // SAFETY: as the caller promised.
    match unsafe { fork_for_parent_by(CloneCall::Clone3, &thread, namespaces) } {
        // SAFETY: as the caller promised.
        Err(e) if e.raw_os_error() == Some(libc::ENOSYS) => unsafe {
            fork_for_parent_by(CloneCall::Clone, &thread, namespaces)
        },
        forked => forked,
    }
}

/// What glibc's `fork` hands on to the child about the calling thread: where glibc keeps
/// its thread id, and its robust-futex list.
struct ThisThread {
    tid_word: *mut libc::c_int,
    robust_head: *mut libc::c_void,
    robust_len: libc::size_t,
}

impl ThisThread {
    fn get() -> std::io::Result<Self> {
        let mut thread = Self {
            tid_word: std::ptr::null_mut(),
            robust_head: std::ptr::null_mut(),
            robust_len: 0,
        };
        // SAFETY: both calls only write the pointers given.
        unsafe {
            if libc::prctl(
                libc::PR_GET_TID_ADDRESS,
                &mut thread.tid_word as *mut *mut libc::c_int,
            ) != 0
                || thread.tid_word.is_null()
            {
                return Err(std::io::Error::other(
                    "the kernel does not say where this thread's id is kept (PR_GET_TID_ADDRESS)",
                ));
            }
            if libc::syscall(
                libc::SYS_get_robust_list,
                0,
                &mut thread.robust_head as *mut *mut libc::c_void,
                &mut thread.robust_len as *mut libc::size_t,
            ) != 0
            {
                return Err(std::io::Error::last_os_error());
            }
        }
        Ok(thread)
    }
}

/// The system call [`fork_for_parent_by`] makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CloneCall {
    Clone3,
    /// The older `clone`, whose order of arguments differs between architectures: only on
    /// x86-64 here, elsewhere ENOSYS (and robots start by exec).
    Clone,
}

/// [`fork_for_parent`] through `call`, for the calling `thread`.
///
/// # Safety
/// As for `fork`: the calling process must run one thread, the one `thread` describes.
unsafe fn fork_for_parent_by(
    call: CloneCall,
    thread: &ThisThread,
    namespaces: u64,
) -> std::io::Result<i32> {
    // No exit signal of its own: with `CLONE_PARENT` the child's is this process's, the
    // SIGCHLD its launcher gets for its children.
    let flags = (libc::CLONE_PARENT | libc::CLONE_CHILD_SETTID | libc::CLONE_CHILD_CLEARTID) as u64
        | namespaces;
    // SAFETY: a fork-like clone (no new stack: the child runs on its copy of this one).
    let pid = match call {
        CloneCall::Clone3 => {
            // SAFETY: an all-zero `clone_args` is a valid one (no optional field given).
            let mut args: libc::clone_args = unsafe { std::mem::zeroed() };
            args.flags = flags;
            args.child_tid = thread.tid_word as u64;
            // SAFETY: as above; `args` lives across the call, whose size is given.
            unsafe {
                libc::syscall(
                    libc::SYS_clone3,
                    &mut args as *mut libc::clone_args,
                    std::mem::size_of::<libc::clone_args>(),
                )
            }
        }
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above: a fork-like clone with no new stack.
        CloneCall::Clone => unsafe {
            libc::syscall(
                libc::SYS_clone,
                flags as libc::c_ulong,
                0usize,
                std::ptr::null_mut::<libc::c_int>(),
                thread.tid_word,
                0usize,
            )
        },
        #[cfg(not(target_arch = "x86_64"))]
        CloneCall::Clone => return Err(std::io::Error::from_raw_os_error(libc::ENOSYS)),
    };
    if pid < 0 {
        return Err(std::io::Error::last_os_error());
    }
    if pid == 0 {
        // SAFETY: the list head lives in this thread's copy of its control block.
        unsafe {
            libc::syscall(
                libc::SYS_set_robust_list,
                thread.robust_head,
                thread.robust_len,
            )
        };
    }
    Ok(pid as i32)
}

/// The robot's side of the fork: stdin and stdout from `/dev/null` (the spawner's are its
/// pipes to the launcher), no other inherited descriptor, bound to die with the launcher,
/// then the robot itself; never returns.
fn robot_child(spec: RunSpec, robot: u32, start: Start, launcher: i32) -> ! {
    // SAFETY: plain system calls on this process's own descriptors.
    unsafe {
        let null = libc::open(c"/dev/null".as_ptr(), libc::O_RDWR);
        if null >= 0 {
            libc::dup2(null, 0);
            libc::dup2(null, 1);
        }
        libc::syscall(libc::SYS_close_range, 3u32, u32::MAX, 0u32);
    }
    // Die with the launcher, even if it is SIGKILLed; if it is gone already, leave now.
    let _ = rustix::process::set_parent_process_death_signal(Some(rustix::process::Signal::TERM));
    let parent = rustix::process::getppid().map_or(0, |p| p.as_raw_nonzero().get());
    if parent != launcher {
        // SAFETY: leaving the forked process without running the spawner's exit code.
        unsafe { libc::_exit(1) };
    }
    let code = match super::robot::run(spec, robot, start) {
        Ok(()) => 0,
        Err(e) => {
            let _ = e.report(Some(&format!("robot {robot}")));
            e.code()
        }
    };
    let _ = std::io::stderr().flush();
    // SAFETY: as above: the robot's ports were dropped by `run`; nothing else is owed.
    unsafe { libc::_exit(i32::from(code)) }
}

/// The command line of robot `robot` as the launcher would exec it.
fn robot_command_line(exe: &str, spec: &str, robot: u32, start: Start) -> Vec<String> {
    let role = crate::run::lifecycle::Role::Robot(robot);
    let mut words = vec![exe.to_string()];
    words.extend(crate::run::command_line::child_args(
        role,
        std::path::Path::new(spec),
        start,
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
    use super::{
        CloneCall, ThisThread, fork_for_parent, fork_for_parent_by, parse_request,
        robot_command_line,
    };
    use swarm_wire::spec::Start;

    /// A helper process (forked normally, so of one thread) forks a child for its parent,
    /// this test; the child takes a robust lock shared with the test and dies holding it.
    /// The test can wait for the child only if it is its own, and finds the lock's owner
    /// dead only if the child's thread id and robust-futex list were set up as glibc's
    /// `fork` sets them (otherwise the lock would still look held by the helper).
    #[test]
    fn a_child_forked_for_the_parent_is_the_parents_and_its_robust_locks_die_with_it() {
        child_of_the_parent_holds_a_robust_lock_that_dies_with_it(Fork::By(CloneCall::Clone3));
        #[cfg(target_arch = "x86_64")]
        child_of_the_parent_holds_a_robust_lock_that_dies_with_it(Fork::By(CloneCall::Clone));
    }

    /// As in a container whose seccomp filter answers `clone3` with ENOSYS.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn where_clone3_is_refused_a_child_is_still_forked_for_the_parent() {
        child_of_the_parent_holds_a_robust_lock_that_dies_with_it(Fork::WithoutClone3);
    }

    #[derive(Debug, Clone, Copy)]
    enum Fork {
        By(CloneCall),
        /// `fork_for_parent` in a helper whose `clone3` fails with ENOSYS.
        #[cfg(target_arch = "x86_64")]
        WithoutClone3,
    }

    /// Makes `clone3` fail with ENOSYS in this process from now on (a seccomp filter).
    #[cfg(target_arch = "x86_64")]
    fn refuse_clone3() {
        const LOAD_SYSCALL_NUMBER: u16 = 0x20; // BPF_LD | BPF_W | BPF_ABS, offset 0: `nr`
        const JUMP_IF_EQUAL: u16 = 0x15; // BPF_JMP | BPF_JEQ | BPF_K
        const RETURN: u16 = 0x06; // BPF_RET | BPF_K
        const SECCOMP_RET_ERRNO: u32 = 0x0005_0000;
        const SECCOMP_RET_ALLOW: u32 = 0x7fff_0000;
        let op = |code, jt, jf, k| libc::sock_filter { code, jt, jf, k };
        let mut program = [
            op(LOAD_SYSCALL_NUMBER, 0, 0, 0),
            op(JUMP_IF_EQUAL, 0, 1, libc::SYS_clone3 as u32),
            op(RETURN, 0, 0, SECCOMP_RET_ERRNO | libc::ENOSYS as u32),
            op(RETURN, 0, 0, SECCOMP_RET_ALLOW),
        ];
        let filter = libc::sock_fprog {
            len: program.len() as u16,
            filter: program.as_mut_ptr(),
        };
        // SAFETY: a filter that only turns one system call into an error.
        unsafe {
            assert_eq!(libc::prctl(libc::PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0), 0);
            assert_eq!(
                libc::prctl(libc::PR_SET_SECCOMP, libc::SECCOMP_MODE_FILTER, &filter),
                0
            );
            let refused = fork_for_parent_by(CloneCall::Clone3, &ThisThread::get().unwrap(), 0);
            assert_eq!(
                refused.map_err(|e| e.raw_os_error()),
                Err(Some(libc::ENOSYS))
            );
        }
    }

    fn child_of_the_parent_holds_a_robust_lock_that_dies_with_it(fork: Fork) {
        // SAFETY: a shared anonymous mapping for one mutex, set up before any fork; the
        // forked processes only make system calls, lock the mutex and `_exit`.
        unsafe {
            let size = std::mem::size_of::<libc::pthread_mutex_t>();
            let shared = libc::mmap(
                std::ptr::null_mut(),
                size,
                libc::PROT_READ | libc::PROT_WRITE,
                libc::MAP_SHARED | libc::MAP_ANONYMOUS,
                -1,
                0,
            );
            assert_ne!(shared, libc::MAP_FAILED);
            let mutex = shared.cast::<libc::pthread_mutex_t>();
            let mut attr: libc::pthread_mutexattr_t = std::mem::zeroed();
            libc::pthread_mutexattr_init(&mut attr);
            libc::pthread_mutexattr_setpshared(&mut attr, libc::PTHREAD_PROCESS_SHARED);
            libc::pthread_mutexattr_setrobust(&mut attr, libc::PTHREAD_MUTEX_ROBUST);
            assert_eq!(libc::pthread_mutex_init(mutex, &attr), 0);
            let mut pipe = [0; 2];
            assert_eq!(libc::pipe(pipe.as_mut_ptr()), 0);
            let helper = libc::fork();
            if helper == 0 {
                // A panic here must end the helper, not run the test harness on in it.
                let code = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    let forked = match fork {
                        Fork::By(call) => {
                            ThisThread::get().and_then(|t| fork_for_parent_by(call, &t, 0))
                        }
                        #[cfg(target_arch = "x86_64")]
                        Fork::WithoutClone3 => {
                            refuse_clone3();
                            fork_for_parent(0)
                        }
                    };
                    match forked {
                        Ok(0) => {
                            let locked = libc::pthread_mutex_lock(mutex) == 0;
                            libc::_exit(if locked { 0 } else { 3 })
                        }
                        Ok(child) => {
                            let written = libc::write(pipe[1], (&raw const child).cast(), 4);
                            i32::from(written != 4)
                        }
                        Err(_) => 2,
                    }
                }))
                .unwrap_or(4);
                libc::_exit(code);
            }
            let mut status = 0;
            assert_eq!(libc::waitpid(helper, &mut status, 0), helper);
            assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0);
            let mut child = 0i32;
            assert_eq!(libc::read(pipe[0], (&raw mut child).cast(), 4), 4);
            assert_eq!(
                libc::waitpid(child, &mut status, 0),
                child,
                "{fork:?}: not our child"
            );
            assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0);
            assert_eq!(
                libc::pthread_mutex_trylock(mutex),
                libc::EOWNERDEAD,
                "{fork:?}"
            );
            // The lock is now this thread's, on its robust list: given back before its
            // memory goes, or the next robust lock this thread takes links to unmapped
            // memory (glibc writes into the list's head entry). The first test takes two
            // in one thread: it crashed the harness about once in thirty runs, whenever
            // another test's mapping had taken the first one's address.
            assert_eq!(libc::pthread_mutex_consistent(mutex), 0);
            assert_eq!(libc::pthread_mutex_unlock(mutex), 0);
            libc::close(pipe[0]);
            libc::close(pipe[1]);
            libc::munmap(shared, size);
        }
    }

    #[test]
    fn a_robot_is_titled_with_the_command_line_swarm_robot_would_have() {
        assert_eq!(
            robot_command_line("swarm", "/r/spec.json", 7, Start::Rejoin).join(" "),
            "swarm robot --spec /r/spec.json --robot 7 --join"
        );
    }

    #[test]
    fn requests_name_a_robot_and_whether_it_joins_and_nothing_else() {
        assert_eq!(parse_request("12 0"), Ok((12, Start::Fresh)));
        assert_eq!(parse_request("3 1"), Ok((3, Start::Rejoin)));
        for bad in ["", "12", "x 0", "12 2", "12 0 7", "-1 0"] {
            assert!(parse_request(bad).is_err(), "{bad:?} accepted");
        }
    }
}
