//! The forked children of a measurement: the one way the harness forks a process that runs
//! a closure and leaves, and the one way it reaps them.
//!
//! A child dies with its parent (`PR_SET_PDEATHSIG`), so a bench that is killed leaves no
//! robot behind. Fork only while the process runs one thread and holds no iceoryx2
//! resource: the child gets a copy of this thread alone.

use rustix::process::{Pid, Signal, WaitOptions};

/// Forks a child that runs `main` and leaves with exit code 0 when it returns `Ok`, else
/// 1 with the error on stderr. The caller must run one thread (see the module).
pub fn fork(main: impl FnOnce() -> Result<(), String>) -> Result<Pid, String> {
    let parent = rustix::process::getpid();
    // SAFETY: the caller runs one thread and holds no iceoryx2 resource (the module's
    // rule), so the child's copy of the process is consistent; the child never returns
    // from this function (it leaves with `_exit`).
    let pid = unsafe { libc::fork() };
    if pid < 0 {
        return Err(format!("fork failed: {}", std::io::Error::last_os_error()));
    }
    if pid > 0 {
        return Ok(Pid::from_raw(pid).expect("a forked child's pid is positive"));
    }
    let orphaned = rustix::process::set_parent_process_death_signal(Some(Signal::KILL)).is_err()
        || rustix::process::getppid() != Some(parent);
    let code = if orphaned {
        1
    } else {
        match main() {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("forked process {}: {e}", std::process::id());
                1
            }
        }
    };
    // SAFETY: ends the forked child without running the parent's exit handlers or
    // destructors, which belong to the parent's copy.
    unsafe { libc::_exit(code) }
}

/// Forks one child per item, each running `main(item)`; if a fork fails, those forked
/// already are killed and reaped.
pub fn fork_each<T>(
    items: impl Iterator<Item = T>,
    main: impl Fn(T) -> Result<(), String>,
) -> Result<Vec<Pid>, String> {
    let mut children = Vec::new();
    for item in items {
        match fork(|| main(item)) {
            Ok(pid) => children.push(pid),
            Err(e) => {
                reap(&children, Reap::Kill);
                return Err(e);
            }
        }
    }
    Ok(children)
}

/// How [`reap`] ends the children it waits for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reap {
    /// Waits for each to exit on its own.
    Wait,
    /// Kills each first (SIGKILL).
    Kill,
}

/// Waits for `children` to exit (killing them first with [`Reap::Kill`]); how many of
/// those reaped here failed (exited other than 0, or by a signal).
pub fn reap(children: &[Pid], how: Reap) -> usize {
    let mut failed = 0;
    for &pid in children {
        if how == Reap::Kill {
            let _ = rustix::process::kill_process(pid, Signal::KILL);
        }
        if let Ok(Some((_, status))) = rustix::process::waitpid(Some(pid), WaitOptions::empty())
            && status.exit_status() != Some(0)
        {
            failed += 1;
        }
    }
    failed
}

/// Whether one of `children` has exited (it is reaped then).
pub fn one_exited(children: &[Pid]) -> bool {
    children.iter().any(|&pid| {
        matches!(
            rustix::process::waitpid(Some(pid), WaitOptions::NOHANG),
            Ok(Some(_))
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_forked_childs_failure_is_counted_when_it_is_reaped() {
        let children = fork_each(0..3, |i| {
            if i == 1 {
                Err("the second one fails".into())
            } else {
                Ok(())
            }
        })
        .unwrap();
        assert_eq!(children.len(), 3);
        assert_eq!(reap(&children, Reap::Wait), 1);
    }

    #[test]
    fn a_killed_child_counts_as_failed_and_is_gone() {
        let child = fork(|| {
            std::thread::sleep(std::time::Duration::from_secs(60));
            Ok(())
        })
        .unwrap();
        assert!(!one_exited(&[child]));
        assert_eq!(reap(&[child], Reap::Kill), 1);
        assert!(rustix::process::test_kill_process(child).is_err());
    }
}
