#!/usr/bin/env python3
"""Where a lockstep run's time goes, per robot-tick and per role.

Starts `swarm run --robots N --keep-density --no-trace` and, once every robot has
connected and ticks flow, measures for a few seconds each:

1. counters: CPU (schedstat), voluntary and involuntary context switches, minor page faults
   of every process by role (world, monitor, shard, robot, launcher, spawner), and the
   system calls of a sample of them (`perf stat` on syscall tracepoints, counting only);
2. a CPU profile: `perf record -e cpu-clock` over the whole machine, the leaf symbol of
   each sample, summed by role.

Per robot-tick figures divide by N x the ticks of the window, taken from the run's own
rate over its whole tick phase (the report), so they are means over the phase. Needs root
(or perf_event_paranoid <= 0) and `perf`. Prints Markdown.

    python3 scripts/profile_lockstep.py --robots 1000 [--swarm target/release/swarm]

"""

import argparse
import collections
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROLES = ("world", "monitor", "shard", "robot", "spawner", "run")
SYSCALLS = (
    "futex",
    "sendto",
    "recvfrom",
    "recvmsg",
    "sendmsg",
    "poll",
    "ppoll",
    "epoll_wait",
    "epoll_pwait",
    "clock_nanosleep",
    "sched_yield",
    "read",
    "write",
    "mmap",
    "munmap",
)


def role_of(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            args = f.read().split(b"\0")
    except OSError:
        return None
    # A robot program of the SDK's (`--robot-cmd .../swarm-sdk-robot`) is a robot too.
    if args[0].endswith(b"swarm-sdk-robot"):
        return "robot"
    if len(args) < 2 or not args[0].endswith(b"swarm"):
        return None
    role = args[1].decode(errors="replace")
    return role if role in ROLES else None


def processes():
    """pid -> role of every swarm process of this machine (run one run at a time)."""
    found = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            role = role_of(int(entry))
            if role is not None:
                found[int(entry)] = role
    return found


def sample(pid):
    """(cpu ns, voluntary, involuntary, minor faults) of `pid`, or None if it is gone."""
    try:
        with open(f"/proc/{pid}/schedstat") as f:
            cpu = int(f.read().split()[0])
        with open(f"/proc/{pid}/status") as f:
            status = f.read()
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read().rsplit(")", 1)[1].split()
    except OSError:
        return None
    vol = int(re.search(r"^voluntary_ctxt_switches:\s+(\d+)", status, re.M).group(1))
    invol = int(re.search(r"^nonvoluntary_ctxt_switches:\s+(\d+)", status, re.M).group(1))
    minflt = int(stat[7])  # field 10 of stat, counted after the command
    return (cpu, vol, invol, minflt)


def wait_connected(log_path, timeout):
    start = time.time()
    while time.time() - start < timeout:
        with open(log_path, errors="replace") as f:
            if "robots connected" in f.read():
                return True
        time.sleep(0.1)
    return False


def perf_stat_syscalls(pids, seconds):
    """{pid: {syscall: count}} of `pids` over `seconds`, from perf stat's counting mode."""
    events = ",".join(
        ["raw_syscalls:sys_enter"] + [f"syscalls:sys_enter_{s}" for s in SYSCALLS]
    )
    out = subprocess.run(
        ["perf", "stat", "-x", ",", "--per-thread", "-e", events,
         "-p", ",".join(map(str, pids)), "--", "sleep", str(seconds)],
        capture_output=True, text=True,
    ).stderr
    counts = collections.defaultdict(dict)
    for line in out.splitlines():
        parts = line.split(",")
        # comm-pid,count,unit,event,...
        if len(parts) < 4 or not parts[1].strip().isdigit():
            continue
        pid = int(parts[0].rsplit("-", 1)[1])
        event = parts[3].split(":")[-1].replace("sys_enter_", "")
        event = "all" if event == "sys_enter" else event
        counts[pid][event] = counts[pid].get(event, 0) + int(parts[1])
    return counts


def perf_profile(roles, seconds, out_dir):
    """{role: Counter(symbol -> samples)} of a whole-machine cpu-clock profile."""
    data = os.path.join(out_dir, "perf.data")
    subprocess.run(
        ["perf", "record", "-q", "-e", "cpu-clock", "-F", "1999", "-a", "-o", data,
         "--", "sleep", str(seconds)],
        check=True, capture_output=True,
    )
    return samples_by_role(data, roles)


def samples_by_role(data, roles):
    """{role: Counter(symbol -> samples)} of the perf.data file `data`."""
    script = subprocess.run(
        ["perf", "script", "-i", data, "-F", "pid,ip,sym,dso"],
        capture_output=True, text=True, check=True,
    ).stdout
    by_role = collections.defaultdict(collections.Counter)
    for line in script.splitlines():
        parts = line.split(None, 2)
        if len(parts) < 2 or not parts[0].isdigit():
            continue
        pid = int(parts[0])
        rest = line.split(None, 1)[1].strip()
        sym = re.sub(r"^[0-9a-f]+\s+", "", rest)
        sym = re.sub(r"\+0x[0-9a-f]+", "", sym)
        kernel = "[kernel.kallsyms]" in sym
        sym = re.sub(r"\s+\([^()]*\)$", "", sym).strip() or "?"
        role = roles.get(pid, "idle" if pid == 0 else "other")
        by_role[role][("k " if kernel else "u ") + sym] += 1
    return by_role


def print_profile(title, profile, top):
    total = sum(sum(c.values()) for c in profile.values())
    print(f"{title}: {total} samples of cpu-clock at 1999 Hz on both cores; "
          "each figure a share of all samples, (k) in the kernel.\n")
    for role in sorted(profile, key=lambda r: -sum(profile[r].values())):
        count = sum(profile[role].values())
        kernel = sum(n for s, n in profile[role].items() if s.startswith("k "))
        print(f"- **{role}** {100 * count / total:.1f} % "
              f"(kernel {100 * kernel / max(count, 1):.0f} % of it): " + ", ".join(
                  f"{s[2:]}{' (k)' if s[0] == 'k' else ''} {100 * n / total:.1f}"
                  for s, n in profile[role].most_common(top)))
    print()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--robots", type=int, default=1000)
    parser.add_argument("--swarm", default="target/release/swarm")
    parser.add_argument("--seconds", type=float, default=4.0)
    parser.add_argument("--sampled-robots", type=int, default=20)
    parser.add_argument("--top", type=int, default=12)
    parser.add_argument("--window", type=int, default=1)
    parser.add_argument("--ticks", type=int, help="default: enough for both phases")
    parser.add_argument("--startup", action="store_true",
                        help="also profile the start-up, first spawn to every robot connected")
    parser.add_argument("--extra", default="", help="more arguments for swarm run")
    opts = parser.parse_args()
    if shutil.which("perf") is None:
        sys.exit("perf is not installed")
    work = tempfile.mkdtemp(prefix="swarm-profile-")
    # Long enough for the three phases at this machine's rates, whatever N is.
    ticks = opts.ticks or max(400, int(40 * 150_000 / opts.robots))
    log_path = os.path.join(work, "run.log")
    cmd = [opts.swarm, "run", "--robots", str(opts.robots), "--keep-density", "--no-trace",
           "--ticks", str(ticks), "--window", str(opts.window),
           "--out", os.path.join(work, "run")] + opts.extra.split()
    if opts.startup:
        # Phase 0: where start-up goes, first spawn to every robot connected.
        recorder = subprocess.Popen(
            ["perf", "record", "-q", "-e", "cpu-clock", "-F", "1999", "-a",
             "-o", os.path.join(work, "startup.data")],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(0.5)
    with open(log_path, "w") as log:
        launcher = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
    connected = wait_connected(log_path, 120)
    if opts.startup:
        start_roles = processes()
        recorder.send_signal(2)
        recorder.wait()
    if not connected:
        launcher.kill()
        sys.exit(f"the robots did not connect; see {log_path}")
    time.sleep(1.0)
    roles = processes()
    by_role = collections.defaultdict(list)
    for pid, role in roles.items():
        by_role[role].append(pid)

    # Phase 1: /proc counters and the syscalls of a sample, over the same seconds.
    before = {pid: sample(pid) for pid in roles}
    sampled = by_role["world"] + by_role["monitor"] + by_role["shard"][:1]
    robots = sorted(by_role["robot"])
    step = max(1, len(robots) // opts.sampled_robots)
    sampled += robots[::step][: opts.sampled_robots]
    t0 = time.time()
    syscalls = perf_stat_syscalls(sampled, opts.seconds)
    elapsed = time.time() - t0
    after = {pid: sample(pid) for pid in roles}

    # Phase 2: where the CPU goes.
    profile = perf_profile(roles, opts.seconds, work)
    launcher.wait()
    with open(os.path.join(work, "run", "report.json")) as f:
        report = json.load(f)
    rate = report["timing"]["robot_updates_per_s"]
    robot_ticks = rate * elapsed

    print(f"# Lockstep profile, N = {opts.robots}, window {opts.window}\n")
    print(f"`{' '.join(cmd[1:])}`; {rate:,.0f} robot updates/s over the run, "
          f"{elapsed:.1f} s of counters = {robot_ticks:,.0f} robot-ticks.\n")
    print("| role | processes | CPU µs | voluntary switches | involuntary | minor faults |")
    print("|---|---|---|---|---|---|")
    for role in ROLES:
        pids = [p for p in by_role.get(role, []) if before.get(p) and after.get(p)]
        if not pids:
            continue
        d = [sum(after[p][i] - before[p][i] for p in pids) for i in range(4)]
        print(f"| {role} | {len(pids)} | {d[0] / 1e3 / robot_ticks:.2f} | "
              f"{d[1] / robot_ticks:.3f} | {d[2] / robot_ticks:.3f} | {d[3] / robot_ticks:.4f} |")
    print("\nper robot-tick (counters of every process of the role, summed).\n")

    print("| role | sampled | " + " | ".join(("all",) + SYSCALLS) + " |")
    print("|---|---|" + "---|" * (len(SYSCALLS) + 1))
    for role in ("world", "monitor", "shard", "robot"):
        pids = [p for p in sampled if roles[p] == role and p in syscalls]
        if not pids:
            continue
        # Scaled to the whole role: a shard sample stands for every shard, a robot's for all.
        scale = len(by_role[role]) / len(pids)
        cells = []
        for call in ("all",) + SYSCALLS:
            total = sum(syscalls[p].get(call, 0) for p in pids) * scale
            cells.append(f"{total / robot_ticks:.3f}" if total else "–")
        print(f"| {role} | {len(pids)} | " + " | ".join(cells) + " |")
    print("\nsystem calls per robot-tick, the role's sample scaled to all its processes.\n")

    print_profile(f"CPU profile of the ticks ({opts.seconds} s)", profile, opts.top)
    if opts.startup:
        start = samples_by_role(os.path.join(work, "startup.data"), start_roles)
        print_profile("CPU profile of the start-up (first spawn to every robot connected)",
                      start, opts.top)
    print(f"\nrun directory: {work}")


if __name__ == "__main__":
    main()
