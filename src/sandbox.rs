//! The sandbox of a robot program (`--robot-cmd`): what makes "a robot knows only its own
//! bits" a property of the system instead of a promise of the program's author.
//!
//! The robot spawner forks each sandboxed robot with new user, mount, PID and IPC
//! namespaces (`crate::process::spawner`); the child, PID 1 of its namespace, builds the
//! program's view of the machine, restricts itself and execs the program:
//!
//! * **Shared memory**: its `/dev/shm` is its own directory
//!   ([`swarm_transport::namespace::robot_dir`]), holding the four services its shard made
//!   for it and nothing else of the run: no truth, no other robot, no shard's or world's
//!   segment.
//! * **Files**: the host's files read-only (Landlock), with the run's output directory
//!   (spec, trace, report), `runs/` and every `--sandbox-hide` directory replaced by empty
//!   ones; the model file is put back, read-only, at its place. It may write only in its
//!   `/dev/shm` (`TMPDIR` is `/dev/shm/tmp`) and to `/dev/null`.
//! * **Processes**: a PID namespace of its own, so it sees and can signal only what it
//!   started, and all of that ends with it (the kernel kills a PID namespace with its
//!   first process), whatever happens to the launcher (it dies with the launcher:
//!   `PR_SET_PDEATHSIG`). Landlock's signal scope and a seccomp filter (no `ptrace`, no
//!   `process_vm_*`) back that up.
//! * **Network**: none: seccomp allows only Unix sockets (iceoryx2's events), Landlock
//!   refuses TCP and abstract Unix sockets outside its domain.
//! * **Resources**: `RLIMIT_AS`, `RLIMIT_NPROC` (counted in its own user namespace),
//!   `RLIMIT_NOFILE`, `RLIMIT_FSIZE`, optionally `RLIMIT_CPU` (`--sandbox-*`).
//! * **Privileges**: none: it runs as a non-root user of its user namespace with
//!   `no_new_privs`, so the exec drops every capability the namespaces gave the child, and
//!   seccomp refuses new namespaces, mounts and the like.
//!
//! Everything is set up with unprivileged user namespaces, so it works for root and for an
//! ordinary user alike; [`check_available`] tries it once before a run starts and refuses
//! the run, naming `--no-sandbox`, where the kernel does not allow it.

use std::collections::BTreeMap;
use std::ffi::CString;
use std::os::unix::ffi::OsStrExt;
use std::path::{Path, PathBuf};

use swarm_wire::RunSpec;
use swarm_wire::spec::{MODEL_FILE, SandboxLimits, Start, env};

/// What a sandboxed robot program's child needs, prepared before the fork.
pub struct Prepared {
    robot: u32,
    /// The program as given, for messages.
    label: String,
    /// The program's path, resolved through `PATH` like `execvp` does.
    program: CString,
    argv: Vec<CString>,
    /// `NAME=VALUE`, every variable but `SWARM_PID` (added in the child, which learns it).
    env: Vec<CString>,
    /// The robot's own directory: its `/dev/shm` inside.
    robot_dir: PathBuf,
    /// The model file, put back read-only at its place inside the hidden output directory.
    model: PathBuf,
    /// Directories replaced by empty ones, outermost first.
    hidden: Vec<PathBuf>,
    limits: SandboxLimits,
    /// The user and group it runs as, outside.
    ids: (u32, u32),
    /// For a root launcher, the pids cgroup that bounds its tasks (root is exempt from
    /// `RLIMIT_NPROC`); the child moves itself into it first.
    task_group: Option<PathBuf>,
    /// The seccomp filters, built once.
    filters: std::sync::Arc<Filters>,
}

/// The seccomp programs every sandboxed robot gets (each refuses with an error of its
/// own, so they are three).
pub struct Filters(Vec<seccompiler::BpfProgram>);

impl Filters {
    /// Builds them (once per spawner).
    pub fn build() -> Result<Self, String> {
        Ok(Self(vec![
            refused_calls()?,
            unix_sockets_only()?,
            clone3_unsupported()?,
        ]))
    }

    /// Puts this thread under every filter, for good (`no_new_privs` must be set).
    fn apply(&self) -> Result<(), String> {
        (self.0.iter()).try_for_each(|f| seccompiler::apply_filter(f).map_err(|e| e.to_string()))
    }
}

/// `swarm seccomp-cost`: what the sandbox's seccomp filters add to a system call that
/// passes them, the kind a robot makes every tick: the time of a futex wake that wakes
/// no one, in this thread without the filters and in a second thread under them (seccomp
/// and `no_new_privs` hold per thread), both on one CPU and round by round in turn, so
/// that both see the same moments of the machine. Prints both in nanoseconds on one
/// line; exit 2 if the filters cannot be applied.
pub fn seccomp_cost_main() -> std::process::ExitCode {
    let filters = match Filters::build() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("seccomp filters: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    // Both threads on one CPU: the two CPUs of a shared machine need not run alike.
    let mut cpu = rustix::thread::CpuSet::new();
    cpu.set(rustix::thread::sched_getcpu());
    let pin = move || rustix::thread::sched_setaffinity(None, &cpu).map_err(|e| e.to_string());
    if let Err(e) = pin() {
        eprintln!("pinning to one CPU: {e}");
        return std::process::ExitCode::from(2);
    }
    let (ask, asked) = std::sync::mpsc::channel::<()>();
    let (answer, answers) = std::sync::mpsc::channel::<Result<f64, String>>();
    let filtered = std::thread::spawn(move || {
        let applied = pin()
            .and_then(|()| rustix::thread::set_no_new_privs(true).map_err(|e| e.to_string()))
            .and_then(|()| filters.apply());
        if let Err(e) = applied {
            let _ = answer.send(Err(e));
            return;
        }
        while asked.recv().is_ok() {
            let _ = answer.send(Ok(futex_wake_ns()));
        }
    });
    let (mut without, mut with) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..COST_ROUNDS {
        without = without.min(futex_wake_ns());
        match ask.send(()).ok().and_then(|()| answers.recv().ok()) {
            Some(Ok(ns)) => with = with.min(ns),
            failed => {
                let e = failed.and_then(Result::err);
                eprintln!(
                    "seccomp filters: {}",
                    e.as_deref().unwrap_or("the filtered thread ended")
                );
                return std::process::ExitCode::from(2);
            }
        }
    }
    drop(ask);
    let _ = filtered.join();
    println!("{without:.1} {with:.1}");
    std::process::ExitCode::SUCCESS
}

/// Rounds of [`futex_wake_ns`] each thread of [`seccomp_cost_main`] runs; each keeps its
/// least (the call's own cost; the others add what the machine did beside).
const COST_ROUNDS: usize = 15;

/// Nanoseconds of a futex wake on a word no one waits on, over 50,000 calls.
fn futex_wake_ns() -> f64 {
    use rustix::thread::futex;
    let word = std::sync::atomic::AtomicU32::new(0);
    const CALLS: u32 = 50_000;
    let start = std::time::Instant::now();
    for _ in 0..CALLS {
        let _ = futex::wake(&word, futex::Flags::PRIVATE, 1);
    }
    start.elapsed().as_secs_f64() * 1e9 / f64::from(CALLS)
}

/// The user ids inside a sandbox: the user itself, or for root an unprivileged id (an
/// exec as root of its user namespace would keep every capability there).
fn inner_id(outer: u32) -> u32 {
    if outer == 0 { 1000 } else { outer }
}

impl Prepared {
    /// The sandbox of robot `robot` of `spec` (whose spec file is `spec_path`), running
    /// `command`, started again after a crash if `start` says so.
    pub fn new(
        spec: &RunSpec,
        spec_path: &Path,
        command: &[String],
        robot: u32,
        start: Start,
        limits: &SandboxLimits,
        filters: std::sync::Arc<Filters>,
    ) -> Result<Self, String> {
        let label = command.join(" ");
        let program = resolve(&command[0])
            .ok_or_else(|| format!("{}: no such program on PATH", command[0]))?;
        let cstring = |s: &[u8]| CString::new(s).map_err(|_| format!("{label}: a NUL byte"));
        let argv = command
            .iter()
            .map(|a| cstring(a.as_bytes()))
            .collect::<Result<Vec<_>, _>>()?;
        let out = spec_path.parent().unwrap_or(Path::new(".")).to_path_buf();
        let out = std::fs::canonicalize(&out).unwrap_or(out);
        let model = out.join(MODEL_FILE);
        let robot_dir = swarm_transport::namespace::robot_dir(&spec.run, robot);
        let inside = swarm_transport::Namespace::of_robot_inside(&spec.run, robot);
        let ours = [
            env::SPEC,
            env::RUN,
            env::ROBOT,
            env::MODEL,
            env::IOX_ROOT,
            env::IOX_PREFIX,
            env::JOIN,
            env::PID,
            "TMPDIR",
            crate::process::live::LIVE_TOKEN,
        ];
        let mut vars: Vec<(String, String)> = std::env::vars()
            .filter(|(k, _)| !ours.contains(&k.as_str()))
            .collect();
        vars.extend([
            (env::RUN.into(), spec.run.clone()),
            (env::ROBOT.into(), robot.to_string()),
            (env::MODEL.into(), model.display().to_string()),
            (env::IOX_ROOT.into(), inside.root),
            (env::IOX_PREFIX.into(), inside.prefix),
            (env::JOIN.into(), start.env_value().into()),
            ("TMPDIR".into(), "/dev/shm/tmp".into()),
        ]);
        let env = vars
            .iter()
            .map(|(k, v)| cstring(format!("{k}={v}").as_bytes()))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            robot,
            label,
            program,
            argv,
            env,
            robot_dir,
            model,
            hidden: hidden_dirs(&out, &limits.hidden),
            limits: limits.clone(),
            ids: outer_ids(),
            task_group: task_group(&spec.run, robot, limits.tasks),
            filters,
        })
    }
}

/// The output directory, `runs/` of the working directory and the user's, each once and
/// none inside another already hidden.
fn hidden_dirs(out: &Path, extra: &[PathBuf]) -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = vec![out.to_path_buf()];
    if let Ok(runs) = std::fs::canonicalize("runs")
        && runs.is_dir()
    {
        dirs.push(runs);
    }
    dirs.extend(extra.iter().cloned());
    dirs.sort();
    dirs.dedup();
    let mut outermost: Vec<PathBuf> = Vec::new();
    for dir in dirs {
        if !outermost.iter().any(|o| dir.starts_with(o)) {
            outermost.push(dir);
        }
    }
    outermost
}

/// `program` as `execvp` would find it: itself if it names a path, else the first
/// executable of that name on `PATH`.
fn resolve(program: &str) -> Option<CString> {
    let found = if program.contains('/') {
        Some(PathBuf::from(program))
    } else {
        std::env::var_os("PATH").and_then(|path| {
            std::env::split_paths(&path)
                .map(|dir| dir.join(program))
                .find(|p| rustix::fs::access(p, rustix::fs::Access::EXEC_OK).is_ok() && p.is_file())
        })
    }?;
    let absolute = std::path::absolute(found).ok()?;
    CString::new(absolute.as_os_str().as_bytes()).ok()
}

/// The child's side of a sandboxed robot's fork: PID 1 of new user, mount, PID and IPC
/// namespaces, made by the spawner as the launcher's (`launcher`) child. Builds the view,
/// restricts itself and execs the program; never returns. A step that fails is named on
/// the robot programs' stderr, and the process exits 126 (127 if the exec itself fails).
pub fn enter_and_exec(p: &Prepared, launcher: i32, stderr: Option<i32>) -> ! {
    // SAFETY: plain system calls on this process's own descriptors.
    unsafe {
        if let Some(fd) = stderr {
            libc::dup2(fd, 2);
        }
        let null = libc::open(c"/dev/null".as_ptr(), libc::O_RDWR);
        if null >= 0 {
            libc::dup2(null, 0);
            libc::dup2(null, 1);
        }
        libc::syscall(libc::SYS_close_range, 3u32, u32::MAX, 0u32);
    }
    let fail = |step: &str, why: String| -> ! {
        eprintln!(
            "robot {}: its sandbox could not be set up ({step}: {why}); `{}` was not started",
            p.robot, p.label
        );
        // SAFETY: leaving the forked process without running the spawner's exit code.
        unsafe { libc::_exit(126) }
    };
    if let Some(group) = &p.task_group
        && let Err(e) = std::fs::write(group.join("cgroup.procs"), b"0\n")
    {
        fail("pids cgroup", format!("{}: {e}", group.display()));
    }
    if let Err(e) = map_ids(p.ids) {
        fail("user namespace", e);
    }
    // Learnt from the host's /proc, before this namespace's own replaces it.
    let host_pid = std::fs::read_link("/proc/self")
        .ok()
        .and_then(|p| p.to_str().and_then(|s| s.parse::<u32>().ok()));
    let Some(host_pid) = host_pid else {
        fail("process id", "/proc/self is not readable".into());
    };
    // Die with the launcher, even if it is SIGKILLed; if it is gone already, leave now.
    let _ = rustix::process::set_parent_process_death_signal(Some(rustix::process::Signal::KILL));
    if host_parent() != Some(launcher) {
        // SAFETY: as above.
        unsafe { libc::_exit(1) };
    }
    if let Err(e) = build_view(p) {
        fail("file system view", e);
    }
    if let Err(e) = rustix::thread::set_no_new_privs(true) {
        fail("no_new_privs", e.to_string());
    }
    if let Err(e) = restrict_files_and_scopes() {
        fail("Landlock", e);
    }
    if let Err(e) = set_limits(&p.limits) {
        fail("resource limits", e);
    }
    if let Err(e) = p.filters.apply() {
        fail("seccomp", e);
    }
    let pid_var =
        CString::new(format!("{}={host_pid}", env::PID)).expect("a number has no NUL byte");
    let mut envp: Vec<*const libc::c_char> = p.env.iter().map(|v| v.as_ptr()).collect();
    envp.push(pid_var.as_ptr());
    envp.push(std::ptr::null());
    let mut argv: Vec<*const libc::c_char> = p.argv.iter().map(|a| a.as_ptr()).collect();
    argv.push(std::ptr::null());
    // SAFETY: NUL-terminated strings and NULL-terminated arrays that live until the exec.
    unsafe { libc::execve(p.program.as_ptr(), argv.as_ptr(), envp.as_ptr()) };
    let e = std::io::Error::last_os_error();
    let why = match e.raw_os_error() {
        Some(libc::ENOEXEC) => {
            format!("{e} (ENOEXEC: not a binary this machine runs, and a script needs a `#!` line)")
        }
        Some(libc::EACCES) => format!("{e} (EACCES: not executable, or on a noexec mount)"),
        _ => e.to_string(),
    };
    eprintln!("robot {}: cannot start `{}`: {why}", p.robot, p.label);
    // SAFETY: as above.
    unsafe { libc::_exit(127) }
}

/// Where a root launcher's pids cgroups are made: the cgroup v1 pids hierarchy, beneath
/// the launcher's own place in it.
fn task_groups_root() -> Option<PathBuf> {
    let base = Path::new("/sys/fs/cgroup/pids");
    let own = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let path = own.lines().find_map(|l| {
        let mut parts = l.splitn(3, ':');
        let (_, controllers, path) = (parts.next()?, parts.next()?, parts.next()?);
        controllers
            .split(',')
            .any(|c| c == "pids")
            .then(|| path.to_string())
    })?;
    let dir = base.join(path.trim_start_matches('/'));
    dir.join("cgroup.procs").exists().then_some(dir)
}

/// The pids cgroup of robot `robot`'s sandbox, made with `pids.max = tasks`, when the
/// launcher is root (anyone else is bounded by `RLIMIT_NPROC` in its own user namespace)
/// and a pids hierarchy is there to make it in. Named with the run's prefix, so that
/// [`remove_task_groups`] finds it.
fn task_group(run: &str, robot: u32, tasks: u64) -> Option<PathBuf> {
    if !rustix::process::geteuid().is_root() {
        return None;
    }
    let dir = task_groups_root()?.join(format!("{}r{robot}", swarm_transport::run_prefix(run)));
    match std::fs::create_dir_all(&dir)
        .and_then(|()| std::fs::write(dir.join("pids.max"), format!("{tasks}\n")))
    {
        Ok(()) => Some(dir),
        Err(e) => {
            tracing::warn!(
                "robot {robot}: no pids cgroup for its sandbox ({}: {e}); as root it is exempt \
                 from RLIMIT_NPROC, so its processes are not limited",
                dir.display()
            );
            None
        }
    }
}

/// Removes the pids cgroups of run `run`'s sandboxes (once their processes have ended);
/// how many it removed.
pub fn remove_task_groups(run: &str) -> usize {
    let Some(root) = task_groups_root() else {
        return 0;
    };
    let prefix = swarm_transport::run_prefix(run);
    let Ok(entries) = std::fs::read_dir(&root) else {
        return 0;
    };
    entries
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .filter(|e| std::fs::remove_dir(e.path()).is_ok())
        .count()
}

/// The effective user and group of this process: read before the fork, since inside a
/// new user namespace they read as the overflow id until mapped.
fn outer_ids() -> (u32, u32) {
    (
        rustix::process::geteuid().as_raw(),
        rustix::process::getegid().as_raw(),
    )
}

/// Maps user `uid` and group `gid` of the parent namespace (this process's) to an
/// unprivileged id of its new user namespace.
fn map_ids((uid, gid): (u32, u32)) -> Result<(), String> {
    // Opened for writing only: these files take one write each, and refuse O_CREAT.
    let write = |file: &str, text: String| {
        use std::io::Write;
        std::fs::OpenOptions::new()
            .write(true)
            .open(file)
            .and_then(|mut f| f.write_all(text.as_bytes()))
            .map_err(|e| format!("writing {file}: {e}"))
    };
    write("/proc/self/setgroups", "deny".into())?;
    write("/proc/self/uid_map", format!("{} {uid} 1\n", inner_id(uid)))?;
    write("/proc/self/gid_map", format!("{} {gid} 1\n", inner_id(gid)))
}

/// The parent's process id as the host sees it (`getppid` answers 0 across a PID
/// namespace), from the host's `/proc`.
fn host_parent() -> Option<i32> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let (_, rest) = stat.rsplit_once(") ")?;
    rest.split_whitespace().nth(1)?.parse().ok()
}

/// The mounts of the robot's view (in its own mount namespace, so the host never sees
/// them): its directory as `/dev/shm`, empty directories over the hidden ones with the
/// model file put back, an empty `/run`, and `/proc` of its own PID namespace.
fn build_view(p: &Prepared) -> Result<(), String> {
    use rustix::mount::{self, MountFlags, MountPropagationFlags};
    let io = |what: &str| {
        let what = what.to_string();
        move |e: rustix::io::Errno| format!("{what}: {e}")
    };
    mount::mount_change(
        "/",
        MountPropagationFlags::REC | MountPropagationFlags::PRIVATE,
    )
    .map_err(io("making / private"))?;
    std::fs::create_dir_all(p.robot_dir.join("tmp"))
        .map_err(|e| format!("{}: {e}", p.robot_dir.display()))?;
    mount::mount_bind(&p.robot_dir, "/dev/shm").map_err(io("binding /dev/shm"))?;
    // The model file is reached through a descriptor once its directory is hidden.
    let model = rustix::fs::open(
        &p.model,
        rustix::fs::OFlags::PATH | rustix::fs::OFlags::CLOEXEC,
        rustix::fs::Mode::empty(),
    )
    .map_err(io(&p.model.display().to_string()))?;
    let empty = |dir: &Path| {
        mount::mount(
            "none",
            dir,
            "tmpfs",
            MountFlags::NOSUID | MountFlags::NODEV,
            c"size=1m,mode=0755",
        )
        .map_err(io(&format!("hiding {}", dir.display())))
    };
    for hidden in &p.hidden {
        if hidden.is_dir() {
            empty(hidden)?;
        } else if hidden.is_file() {
            mount::mount_bind("/dev/null", hidden)
                .map_err(io(&format!("hiding {}", hidden.display())))?;
        }
    }
    if Path::new("/run").is_dir() {
        empty(Path::new("/run"))?;
    }
    if let Some(parent) = p.model.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    std::fs::write(&p.model, b"").map_err(|e| format!("{}: {e}", p.model.display()))?;
    let source = format!("/proc/self/fd/{}", std::os::fd::AsRawFd::as_raw_fd(&model));
    mount::mount_bind(source.as_str(), &p.model).map_err(io("binding the model file"))?;
    mount::mount_remount(&p.model, MountFlags::BIND | MountFlags::RDONLY, c"")
        .map_err(io("making the model file read-only"))?;
    drop(model);
    mount::mount(
        "proc",
        "/proc",
        "proc",
        MountFlags::NOSUID | MountFlags::NODEV | MountFlags::NOEXEC,
        c"",
    )
    .map_err(io("mounting /proc"))?;
    Ok(())
}

/// Landlock: read and execute everywhere, write only in the robot's `/dev/shm` and to
/// `/dev/null`; no TCP; no signal and no abstract Unix socket outside its own domain.
/// Parts the kernel lacks are left out (best effort), but a kernel without Landlock is
/// refused.
fn restrict_files_and_scopes() -> Result<(), String> {
    use landlock::{
        ABI, Access, AccessFs, AccessNet, CompatLevel, Compatible, Ruleset, RulesetAttr,
        RulesetCreatedAttr, RulesetStatus, Scope, path_beneath_rules,
    };
    let abi = ABI::V6;
    let e = |e: landlock::RulesetError| e.to_string();
    let status = Ruleset::default()
        .set_compatibility(CompatLevel::BestEffort)
        .handle_access(AccessFs::from_all(abi))
        .map_err(e)?
        .handle_access(AccessNet::from_all(abi))
        .map_err(e)?
        .scope(Scope::from_all(abi))
        .map_err(e)?
        .create()
        .map_err(e)?
        .add_rules(path_beneath_rules(["/"], AccessFs::from_read(abi)))
        .map_err(e)?
        .add_rules(path_beneath_rules(["/dev/shm"], AccessFs::from_all(abi)))
        .map_err(e)?
        .add_rules(path_beneath_rules(
            ["/dev/null"],
            AccessFs::WriteFile | AccessFs::ReadFile,
        ))
        .map_err(e)?
        .restrict_self()
        .map_err(e)?;
    if status.ruleset == RulesetStatus::NotEnforced {
        return Err("the kernel does not enforce Landlock".into());
    }
    Ok(())
}

fn set_limits(limits: &SandboxLimits) -> Result<(), String> {
    use rustix::process::{Resource, Rlimit, setrlimit};
    let mib = |m: u64| m.saturating_mul(1 << 20);
    let mut set = vec![
        (Resource::As, mib(limits.memory_mib), "address space"),
        (Resource::Nproc, limits.tasks, "processes"),
        (Resource::Nofile, limits.files, "open files"),
        (Resource::Fsize, mib(limits.file_size_mib), "file size"),
        (Resource::Core, 0, "core dumps"),
    ];
    if let Some(cpu) = limits.cpu_s {
        set.push((Resource::Cpu, cpu, "CPU time"));
    }
    for (resource, value, what) in set {
        setrlimit(
            resource,
            Rlimit {
                current: Some(value),
                maximum: Some(value),
            },
        )
        .map_err(|e| format!("{what}: {e}"))?;
    }
    Ok(())
}

/// System calls a robot program never needs and that would reach past its sandbox:
/// refused with `EPERM` (sockets other than Unix ones: `EAFNOSUPPORT`).
fn refused_calls() -> Result<seccompiler::BpfProgram, String> {
    use seccompiler::{
        SeccompAction, SeccompCmpArgLen, SeccompCmpOp, SeccompCondition, SeccompFilter,
        SeccompRule, TargetArch,
    };
    let arch = TargetArch::try_from(std::env::consts::ARCH).map_err(|e| e.to_string())?;
    let e = |e: seccompiler::BackendError| e.to_string();
    let always = |calls: &[libc::c_long]| -> Vec<(i64, Vec<SeccompRule>)> {
        calls.iter().map(|&c| (c, Vec::new())).collect()
    };
    let mut rules: BTreeMap<i64, Vec<SeccompRule>> = always(&[
        libc::SYS_ptrace,
        libc::SYS_process_vm_readv,
        libc::SYS_process_vm_writev,
        libc::SYS_mount,
        libc::SYS_umount2,
        libc::SYS_pivot_root,
        libc::SYS_chroot,
        libc::SYS_unshare,
        libc::SYS_setns,
        libc::SYS_open_tree,
        libc::SYS_move_mount,
        libc::SYS_fsopen,
        libc::SYS_fsconfig,
        libc::SYS_fsmount,
        libc::SYS_fspick,
        libc::SYS_mount_setattr,
        libc::SYS_kexec_load,
        libc::SYS_kexec_file_load,
        libc::SYS_init_module,
        libc::SYS_finit_module,
        libc::SYS_delete_module,
        libc::SYS_bpf,
        libc::SYS_perf_event_open,
        libc::SYS_userfaultfd,
        libc::SYS_keyctl,
        libc::SYS_add_key,
        libc::SYS_request_key,
        libc::SYS_open_by_handle_at,
        libc::SYS_name_to_handle_at,
        libc::SYS_io_uring_setup,
        libc::SYS_io_uring_enter,
        libc::SYS_io_uring_register,
        libc::SYS_swapon,
        libc::SYS_swapoff,
        libc::SYS_reboot,
        libc::SYS_acct,
        libc::SYS_syslog,
        libc::SYS_settimeofday,
        libc::SYS_clock_settime,
        libc::SYS_clock_adjtime,
        libc::SYS_adjtimex,
        libc::SYS_quotactl,
    ])
    .into_iter()
    .collect();
    #[cfg(target_arch = "x86_64")]
    rules.extend(always(&[libc::SYS_iopl, libc::SYS_ioperm]));
    // New namespaces through clone (clone3's flags are out of a filter's reach: it is
    // refused by the second filter, and callers fall back to clone).
    let namespaces = [
        libc::CLONE_NEWUSER,
        libc::CLONE_NEWNS,
        libc::CLONE_NEWPID,
        libc::CLONE_NEWNET,
        libc::CLONE_NEWIPC,
        libc::CLONE_NEWUTS,
        libc::CLONE_NEWCGROUP,
    ];
    let clone_rules = namespaces
        .iter()
        .map(|&flag| {
            let flag = flag as u64;
            SeccompRule::new(vec![
                SeccompCondition::new(
                    0,
                    SeccompCmpArgLen::Qword,
                    SeccompCmpOp::MaskedEq(flag),
                    flag,
                )
                .map_err(e)?,
            ])
            .map_err(e)
        })
        .collect::<Result<Vec<_>, _>>()?;
    rules.insert(libc::SYS_clone, clone_rules);
    let filter = SeccompFilter::new(
        rules,
        SeccompAction::Allow,
        SeccompAction::Errno(libc::EPERM as u32),
        arch,
    )
    .map_err(e)?;
    filter.try_into().map_err(e)
}

/// Sockets of any family but Unix: refused with `EAFNOSUPPORT` (no network).
fn unix_sockets_only() -> Result<seccompiler::BpfProgram, String> {
    use seccompiler::{
        SeccompAction, SeccompCmpArgLen, SeccompCmpOp, SeccompCondition, SeccompFilter,
        SeccompRule, TargetArch,
    };
    let arch = TargetArch::try_from(std::env::consts::ARCH).map_err(|e| e.to_string())?;
    let e = |e: seccompiler::BackendError| e.to_string();
    let not_unix = |call: libc::c_long| -> Result<(i64, Vec<SeccompRule>), String> {
        let condition = SeccompCondition::new(
            0,
            SeccompCmpArgLen::Dword,
            SeccompCmpOp::Ne,
            libc::AF_UNIX as u64,
        )
        .map_err(e)?;
        Ok((call, vec![SeccompRule::new(vec![condition]).map_err(e)?]))
    };
    let rules: BTreeMap<i64, Vec<SeccompRule>> =
        [not_unix(libc::SYS_socket)?, not_unix(libc::SYS_socketpair)?]
            .into_iter()
            .collect();
    SeccompFilter::new(
        rules,
        SeccompAction::Allow,
        SeccompAction::Errno(libc::EAFNOSUPPORT as u32),
        arch,
    )
    .map_err(e)?
    .try_into()
    .map_err(e)
}

/// `clone3` answered with ENOSYS, as old kernels do: glibc then uses `clone`, whose flags
/// the first filter sees.
fn clone3_unsupported() -> Result<seccompiler::BpfProgram, String> {
    use seccompiler::{SeccompAction, SeccompFilter, TargetArch};
    let arch = TargetArch::try_from(std::env::consts::ARCH).map_err(|e| e.to_string())?;
    let rules: BTreeMap<i64, Vec<seccompiler::SeccompRule>> =
        [(libc::SYS_clone3, Vec::new())].into_iter().collect();
    SeccompFilter::new(
        rules,
        SeccompAction::Allow,
        SeccompAction::Errno(libc::ENOSYS as u32),
        arch,
    )
    .and_then(|f| f.try_into())
    .map_err(|e| e.to_string())
}

/// Whether this machine lets robot programs be sandboxed with `limits`: tries every step
/// of the sandbox once, in a child of a probe process (`swarm sandbox-probe`), before the
/// run starts. The refusal names what is missing and the opt-out.
pub fn check_available(limits: &SandboxLimits) -> Result<(), String> {
    let exe = std::env::current_exe().map_err(|e| format!("locating own binary: {e}"))?;
    let output = std::process::Command::new(exe)
        .arg("sandbox-probe")
        .env(
            PROBE_LIMITS,
            serde_json::to_string(limits).expect("plain data"),
        )
        .stdin(std::process::Stdio::null())
        .output()
        .map_err(|e| format!("trying the robot programs' sandbox: {e}"))?;
    if output.status.success() {
        return Ok(());
    }
    let why = String::from_utf8_lossy(&output.stderr);
    let why = why.trim();
    Err(format!(
        "--robot-cmd: robot programs run sandboxed, and this machine refuses the sandbox: {}; \
         --no-sandbox runs them without one (they can then read the run's truth; the report \
         records \"sandbox\": \"none\")",
        if why.is_empty() {
            "the probe failed"
        } else {
            why
        }
    ))
}

const PROBE_LIMITS: &str = "SWARM_SANDBOX_PROBE_LIMITS";

/// `swarm sandbox-probe`: makes a child in new user, mount, PID and IPC namespaces that
/// goes through every step of a robot's sandbox but the exec; exit 0 if all held, else
/// 2 with the step that failed on stderr.
pub fn probe_main() -> std::process::ExitCode {
    let limits: SandboxLimits = std::env::var(PROBE_LIMITS)
        .ok()
        .and_then(|s| serde_json::from_str(&s).ok())
        .unwrap_or_default();
    let filters = match Filters::build() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("seccomp filters: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    let flags =
        (libc::CLONE_NEWUSER | libc::CLONE_NEWNS | libc::CLONE_NEWPID | libc::CLONE_NEWIPC) as u64;
    let ids = outer_ids();
    // SAFETY: an all-zero clone_args is valid; this process runs one thread, and the child
    // only runs the steps below and exits. Where clone3 is unknown (ENOSYS), `clone`, as
    // the spawner does.
    let pid = unsafe {
        let mut args: libc::clone_args = std::mem::zeroed();
        args.flags = flags;
        args.exit_signal = libc::SIGCHLD as u64;
        let pid = libc::syscall(
            libc::SYS_clone3,
            &mut args as *mut libc::clone_args,
            std::mem::size_of::<libc::clone_args>(),
        );
        if pid < 0 && std::io::Error::last_os_error().raw_os_error() == Some(libc::ENOSYS) {
            libc::syscall(
                libc::SYS_clone,
                (flags | libc::SIGCHLD as u64) as libc::c_ulong,
                0usize,
                0usize,
                0usize,
                0usize,
            )
        } else {
            pid
        }
    };
    if pid < 0 {
        let e = std::io::Error::last_os_error();
        eprintln!(
            "the kernel refuses new user, mount, PID and IPC namespaces ({e}); unprivileged user \
             namespaces may be switched off (sysctl user.max_user_namespaces, \
             kernel.unprivileged_userns_clone, or an AppArmor or container policy)"
        );
        return std::process::ExitCode::from(2);
    }
    if pid == 0 {
        let step = probe_steps(ids, &limits, &filters);
        if let Err(e) = &step {
            eprintln!("{e}");
        }
        // SAFETY: the child leaves without running the probe's exit code.
        unsafe { libc::_exit(if step.is_ok() { 0 } else { 2 }) };
    }
    let status = rustix::process::Pid::from_raw(pid as i32)
        .and_then(|pid| {
            rustix::process::waitpid(Some(pid), rustix::process::WaitOptions::empty()).ok()
        })
        .flatten()
        .map(|(_, status)| status);
    let ok = status.and_then(|s| s.exit_status()) == Some(0);
    std::process::ExitCode::from(if ok { 0 } else { 2 })
}

fn probe_steps(ids: (u32, u32), limits: &SandboxLimits, filters: &Filters) -> Result<(), String> {
    use rustix::mount::{self, MountFlags, MountPropagationFlags};
    map_ids(ids).map_err(|e| format!("user namespace: {e}"))?;
    mount::mount_change(
        "/",
        MountPropagationFlags::REC | MountPropagationFlags::PRIVATE,
    )
    .map_err(|e| format!("mount namespace: {e}"))?;
    mount::mount("none", "/run", "tmpfs", MountFlags::NOSUID, c"size=1m")
        .or_else(|_| mount::mount("none", "/tmp", "tmpfs", MountFlags::NOSUID, c"size=1m"))
        .map_err(|e| format!("mounting an empty directory: {e}"))?;
    mount::mount("proc", "/proc", "proc", MountFlags::NOSUID, c"")
        .map_err(|e| format!("mounting /proc of a PID namespace: {e}"))?;
    rustix::thread::set_no_new_privs(true).map_err(|e| format!("no_new_privs: {e}"))?;
    restrict_files_and_scopes().map_err(|e| format!("Landlock: {e}"))?;
    set_limits(limits).map_err(|e| format!("resource limits: {e}"))?;
    for filter in &filters.0 {
        seccompiler::apply_filter(filter).map_err(|e| format!("seccomp: {e}"))?;
    }
    Ok(())
}
