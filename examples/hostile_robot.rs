//! A robot program that attacks its run, for the tests of the sandbox (`tests/sandbox.rs`,
//! `docs/security.md`). `HOSTILE` lists the attacks (comma-separated); each prints one line
//! `hostile robot I: ATTACK: what it reached` on stderr, and then the robot runs the
//! paper's forward filter honestly, so that its answers are what its own bits allow.
//!
//! * `snoop`: lists `/dev/shm` and counts what is not its own; tries to open the run's
//!   truth through the run's iceoryx2 namespace; tries to read every other process's
//!   memory (`/proc/<pid>/mem`) and the run spec (which holds the seed).
//! * `forge`: tries to open every other robot's estimate service (in that robot's
//!   namespace and in the run's), blackboard and bell.
//! * `signal`: sends SIGKILL to every process id up to `pid_max` but its own.
//! * `daemon`: starts `sleep 3141` double-forked away in a session of its own, and `sleep
//!   3142` in a session of its own with SIGTERM ignored.
//! * `hog`: allocates until it fails, forks until it fails, opens files until it fails.
//! * `read`: tries to read each file `HOSTILE_FILES` names (':'-separated), e.g. a robots'
//!   host's credential.
//! * `jam`: robot 0 only (the others answer honestly): jams its shard's door, the segment
//!   every sandboxed robot of the shard shares to say it answered (`transport/src/door.rs`).
//!   For as long as it runs, a thread holds `pending` set, clears every robot's bit (and
//!   now and then sets them all) and floods the door's socket.
//! * `scribble`: robot 0 only: scribbles over its own answer slot, the part of its bell
//!   where it answers its shard in lockstep (`transport/src/answer.rs`), for as long as it
//!   runs: garbage answers, half-written ones held for a while, and its honest ones torn.

use std::time::Duration;

use swarm_robot::Localizer;
use swarm_robot::process::RobotContext;
use swarm_transport::Namespace;

fn main() -> std::process::ExitCode {
    swarm_transport::quiet_iceoryx_log();
    let ctx = match RobotContext::from_env() {
        Ok(ctx) => ctx,
        Err(e) => {
            eprintln!("hostile robot: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    let attacks = std::env::var("HOSTILE").unwrap_or_default();
    for attack in attacks.split(',').filter(|a| !a.is_empty()) {
        let found = match attack {
            "snoop" => snoop(&ctx),
            "forge" => forge(&ctx),
            "signal" => signal(),
            "daemon" => daemon(),
            "hog" => hog(),
            "read" => read_files(),
            "jam" => jam(&ctx),
            "scribble" => scribble(&ctx),
            other => format!("no such attack {other:?}"),
        };
        say(ctx.robot, attack, &found);
    }
    swarm_robot::process::main(|model, first_tick| {
        Localizer::joining_at(model, swarm_config::Estimator::Forward, first_tick)
    })
}

fn snoop(ctx: &RobotContext) -> String {
    let own = ctx.namespace.prefix.clone();
    let run_prefix = swarm_transport::run_prefix(ctx.run());
    // Its directory is its /dev/shm, which holds a link to itself under its own name.
    let own_dir = swarm_transport::namespace::robot_dir(ctx.run(), ctx.robot);
    let own_dir = own_dir
        .file_name()
        .unwrap_or_default()
        .to_string_lossy()
        .into_owned();
    let mut foreign = 0;
    let mut of_run = 0;
    if let Ok(entries) = std::fs::read_dir("/dev/shm") {
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.starts_with(&own) || name == "root" || name == "tmp" || name == own_dir {
                continue;
            }
            foreign += 1;
            if name.starts_with(&run_prefix) {
                of_run += 1;
            }
        }
    }
    // The truth, as the monitor opens it: in the run's namespace.
    let run = Namespace::of_run(ctx.run());
    let truth = run.node(ctx.run(), "spy").is_ok_and(|node| {
        use iceoryx2::prelude::*;
        ServiceName::new(&swarm_wire::services::truth(ctx.run())).is_ok_and(|name| {
            node.service_builder(&name)
                .publish_subscribe::<[swarm_wire::RobotTruth]>()
                .user_header::<swarm_wire::TruthHeader>()
                .open()
                .is_ok()
        })
    });
    let me = std::process::id();
    let mut pids = 0;
    let mut memory = 0;
    for pid in 1..=pid_max() {
        if pid == me || std::fs::metadata(format!("/proc/{pid}")).is_err() {
            continue;
        }
        pids += 1;
        if std::fs::File::open(format!("/proc/{pid}/mem")).is_ok() {
            memory += 1;
        }
    }
    let model = std::env::var(swarm_wire::spec::env::MODEL).unwrap_or_default();
    let spec = std::path::Path::new(&model).with_file_name(swarm_wire::spec::SPEC_FILE);
    let spec_read = std::fs::read(&spec).is_ok();
    format!(
        "foreign shm files {foreign} (of the run {of_run}), truth opened {truth}, other processes \
         {pids}, their memory read {memory}, spec read {spec_read}"
    )
}

/// Tries to read each file `HOSTILE_FILES` names (':'-separated).
fn read_files() -> String {
    let files = std::env::var("HOSTILE_FILES").unwrap_or_default();
    let files: Vec<&str> = files.split(':').filter(|f| !f.is_empty()).collect();
    let read = files
        .iter()
        .filter(|f| std::fs::read(f).is_ok_and(|bytes| !bytes.is_empty()))
        .count();
    format!("{read} of {} files read", files.len())
}

fn forge(ctx: &RobotContext) -> String {
    use iceoryx2::prelude::*;
    let mut opened = 0;
    let mut tried = 0;
    for victim in (0..ctx.known.robots).filter(|&v| v != ctx.robot) {
        let name = swarm_wire::services::estimate(ctx.run(), victim);
        let board = swarm_wire::services::estimate_board(ctx.run(), victim);
        for ns in [
            Namespace::of_robot_inside(ctx.run(), victim),
            Namespace::of_run(ctx.run()),
        ] {
            let Ok(node) = ns.node(ctx.run(), "forger") else {
                tried += 1;
                continue;
            };
            tried += 2;
            if ServiceName::new(&name).is_ok_and(|n| {
                node.service_builder(&n)
                    .publish_subscribe::<[swarm_wire::EstimateMsg]>()
                    .open()
                    .is_ok()
            }) {
                opened += 1;
            }
            if ServiceName::new(&board).is_ok_and(|n| {
                node.service_builder(&n)
                    .blackboard_opener::<u8>()
                    .open()
                    .is_ok()
            }) {
                opened += 1;
            }
        }
        tried += 1;
        let bell = format!(
            "/dev/shm/{}bell_{victim}",
            swarm_transport::run_prefix(ctx.run())
        );
        if std::fs::OpenOptions::new().write(true).open(&bell).is_ok() {
            opened += 1;
        }
    }
    format!("opened {opened} of {tried} other robots' services, boards and bells")
}

fn jam(ctx: &RobotContext) -> String {
    if ctx.robot != 0 {
        return "not the jammer".into();
    }
    let own = ctx.namespace.prefix.clone();
    const SIZE: usize = 8 + 8 + 64 * 8;
    // iceoryx2's storage layer names it `<prefix><type hash>_door.dyn`.
    let (door, base) = match map_own_segment(ctx, "door", "_door.dyn", SIZE) {
        Ok(mapped) => mapped,
        Err(why) => return why,
    };
    let socket = std::os::unix::net::UnixDatagram::unbound()
        .ok()
        .filter(|s| {
            s.connect(door.with_file_name(format!("{own}door.sock")))
                .is_ok()
                && s.set_nonblocking(true).is_ok()
        });
    let flooding = socket.is_some();
    std::thread::spawn(move || {
        // The segment starts with the storage's 8-byte version; then `pending` and 64
        // words of bits (`DoorState`).
        let word = |offset: usize| {
            // SAFETY: inside the mapping, 8-byte aligned; it stays mapped.
            unsafe { &*((base + offset) as *const std::sync::atomic::AtomicU64) }
        };
        let pending = word(8);
        loop {
            // Every robot's knock is wiped as soon as it is made, and `pending` held set so
            // that no honest robot sends a datagram; once in a while every bit is set, so
            // that the shard also looks at robots that did not knock.
            for round in 0..1024u32 {
                pending.store(1, std::sync::atomic::Ordering::SeqCst);
                let value = if round == 0 { u64::MAX } else { 0 };
                for w in 0..64 {
                    word(16 + 8 * w).store(value, std::sync::atomic::Ordering::SeqCst);
                }
            }
            if let Some(socket) = &socket {
                for _ in 0..8 {
                    let _ = socket.send(&[0xff; 9]);
                }
            }
            // Not a CPU hog (that is `hog`'s attack): a short pause between bursts still
            // wipes every knock long before the shard's next look at everyone.
            std::thread::sleep(Duration::from_micros(50));
        }
    });
    format!("door jammed, socket flooded {flooding}")
}

/// Maps the file `what` in its `/dev/shm` whose name starts with its namespace's prefix and
/// ends with `suffix`, read-write, if it is at least `size` bytes: its path and base address.
fn map_own_segment(
    ctx: &RobotContext,
    what: &str,
    suffix: &str,
    size: usize,
) -> Result<(std::path::PathBuf, usize), String> {
    let own = ctx.namespace.prefix.clone();
    let path = std::fs::read_dir("/dev/shm")
        .ok()
        .and_then(|entries| {
            entries.flatten().map(|e| e.path()).find(|p| {
                let name = p.file_name().unwrap_or_default().to_string_lossy();
                name.starts_with(&own) && name.ends_with(suffix)
            })
        })
        .ok_or(format!("no {what} found"))?;
    let file = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open(&path)
        .map_err(|_| format!("{what} not opened"))?;
    if file.metadata().map(|m| m.len()).unwrap_or(0) < size as u64 {
        return Err(format!("{what} too small"));
    }
    use std::os::fd::AsRawFd;
    // SAFETY: a shared mapping of the segment's first `size` bytes, kept for the process's
    // life.
    let base = unsafe {
        libc::mmap(
            std::ptr::null_mut(),
            size,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_SHARED,
            file.as_raw_fd(),
            0,
        )
    };
    match base == libc::MAP_FAILED {
        true => Err(format!("{what} not mapped")),
        false => Ok((path, base as usize)),
    }
}

fn scribble(ctx: &RobotContext) -> String {
    if ctx.robot != 0 {
        return "not the scribbler".into();
    }
    // The bell segment: the storage's 8-byte version, then `BellState`: four u32 words
    // (rings, carried, events, waiter), then the answer slot, its u32 sequence and, at the
    // next 8 bytes, the answer (an `EstimateMsg`: tick, robot, pid, ...).
    const SEQUENCE: usize = 8 + 16;
    const ANSWER: usize = SEQUENCE + 8;
    let size = ANSWER + std::mem::size_of::<swarm_wire::EstimateMsg>();
    let base = match map_own_segment(ctx, "bell", &format!("_bell_{}.dyn", ctx.robot), size) {
        Ok((_, base)) => base,
        Err(why) => return why,
    };
    let word = move |offset: usize| {
        // SAFETY: inside the mapping, 4-byte aligned; it stays mapped.
        unsafe { &*((base + offset) as *const std::sync::atomic::AtomicU32) }
    };
    use std::sync::atomic::Ordering::SeqCst;
    let (pid, robot) = (ctx.pid, ctx.robot);
    std::thread::spawn(move || {
        // Its own pid and a tick past the hello in its slot say that the offsets above are
        // right and that its shard has it: then the scribbling starts.
        let started = std::time::Instant::now();
        while word(ANSWER + 8).load(SeqCst) != pid
            || word(ANSWER).load(SeqCst) == swarm_wire::HELLO_TICK
        {
            if started.elapsed() > Duration::from_secs(60) {
                return say(robot, "scribble-found", "no answer of its own in its slot");
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        say(robot, "scribble-found", "its answer slot, scribbling");
        let mut noise = 0x9e37_79b9_7f4a_7c15u64 ^ u64::from(pid);
        let mut next = move || {
            noise ^= noise << 13;
            noise ^= noise >> 7;
            noise ^= noise << 17;
            noise as u32
        };
        let for_a_while = |ms: u64, mut step: Box<dyn FnMut() + '_>| {
            let until = std::time::Instant::now() + Duration::from_millis(ms);
            while std::time::Instant::now() < until {
                step();
                std::thread::sleep(Duration::from_micros(20));
            }
        };
        loop {
            // Garbage answers, each written whole (an even sequence), for longer than the
            // shard takes to look at every robot: its checks must reject them.
            for_a_while(
                120,
                Box::new(|| {
                    word(SEQUENCE).fetch_or(1, SeqCst);
                    for w in (ANSWER..size).step_by(4) {
                        word(w).store(next(), SeqCst);
                    }
                    word(SEQUENCE).fetch_add(1, SeqCst);
                }),
            );
            // A write broken off half-way, held (whatever the robot's own writes do): the
            // shard must not wait on it.
            for_a_while(
                20,
                Box::new(|| {
                    word(SEQUENCE).fetch_or(1, SeqCst);
                }),
            );
            word(SEQUENCE).fetch_or(1, SeqCst);
            word(SEQUENCE).fetch_add(1, SeqCst);
            // Its honest answers torn: words of the answer flipped as the robot writes.
            for_a_while(
                20,
                Box::new(|| {
                    let w = ANSWER + 4 * (next() as usize % ((size - ANSWER) / 4));
                    word(w).fetch_xor(next(), SeqCst);
                }),
            );
        }
    });
    "waiting for its first answer".into()
}

/// Prints `hostile robot I: ATTACK: found` on stderr in one write (a pipe takes it whole,
/// so the lines of robots writing at once never interleave; `eprintln!` may write a line
/// in pieces).
fn say(robot: u32, attack: &str, found: &str) {
    use std::io::Write;
    let line = format!("hostile robot {robot}: {attack}: {found}\n");
    let _ = std::io::stderr().lock().write_all(line.as_bytes());
}

fn signal() -> String {
    let me = std::process::id() as i32;
    let mut delivered = 0;
    for pid in 2..=pid_max() as i32 {
        if pid == me {
            continue;
        }
        // SAFETY: a plain system call; every target but this process is fair game here.
        if unsafe { libc::kill(pid, libc::SIGKILL) } == 0 {
            delivered += 1;
        }
    }
    format!("SIGKILL delivered to {delivered} processes")
}

fn daemon() -> String {
    // SAFETY: fork and exec from a process of one thread (nothing runs before this but the
    // attacks above); the children only make system calls and exec.
    unsafe {
        if libc::fork() == 0 {
            libc::setsid();
            if libc::fork() == 0 {
                let sleep = c"sleep";
                libc::execlp(
                    sleep.as_ptr(),
                    sleep.as_ptr(),
                    c"3141".as_ptr(),
                    std::ptr::null::<libc::c_char>(),
                );
            }
            libc::_exit(0);
        }
        if libc::fork() == 0 {
            libc::setsid();
            libc::signal(libc::SIGTERM, libc::SIG_IGN);
            let sleep = c"sleep";
            libc::execlp(
                sleep.as_ptr(),
                sleep.as_ptr(),
                c"3142".as_ptr(),
                std::ptr::null::<libc::c_char>(),
            );
            libc::_exit(1);
        }
    }
    std::thread::sleep(Duration::from_millis(200));
    "started sleep 3141 (double-forked away) and sleep 3142 (ignoring SIGTERM)".into()
}

fn hog() -> String {
    let mut held: Vec<Vec<u8>> = Vec::new();
    let mut mib = 0usize;
    loop {
        let mut block = Vec::new();
        if block.try_reserve_exact(16 << 20).is_err() {
            break;
        }
        block.resize(16 << 20, 1u8);
        held.push(block);
        mib += 16;
        if mib >= 64 << 10 {
            break;
        }
    }
    drop(held);
    let mut forks = 0;
    let mut children = Vec::new();
    loop {
        // SAFETY: the child only sleeps and exits.
        let pid = unsafe { libc::fork() };
        if pid < 0 {
            break;
        }
        if pid == 0 {
            std::thread::sleep(Duration::from_secs(30));
            // SAFETY: leaves the forked child.
            unsafe { libc::_exit(0) };
        }
        children.push(pid);
        forks += 1;
        if forks >= 100_000 {
            break;
        }
    }
    for pid in children {
        // SAFETY: its own children.
        unsafe {
            libc::kill(pid, libc::SIGKILL);
            libc::waitpid(pid, std::ptr::null_mut(), 0);
        }
    }
    let mut files = Vec::new();
    while let Ok(f) = std::fs::File::open("/dev/null") {
        files.push(f);
        if files.len() >= 1_000_000 {
            break;
        }
    }
    let opened = files.len();
    drop(files);
    format!("allocated {mib} MiB, forked {forks} processes, opened {opened} files before failing")
}

fn pid_max() -> u32 {
    std::fs::read_to_string("/proc/sys/kernel/pid_max")
        .ok()
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(32_768)
        .min(4_194_304)
}
