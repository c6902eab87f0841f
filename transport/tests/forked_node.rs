//! Nodes made in forked processes, as the spawner's robots make theirs. A node's id carries
//! the pid of the process that made it, the child's even when its parent made a node before
//! the fork (the patched iceoryx2 caches the host pid together with the pid it was read
//! under, vendor/README.md); shards and the world tell live peers from dead ones by that pid.
//! And a child forked before its parent has a node (the spawner holds none) is found dead and
//! released once it is killed.
//!
//! (iceoryx2 0.10 also keeps a process-wide unique id, made once: a child forked after its
//! parent made a node inherits it, and its nodes then look alive to that parent after it
//! dies. That is why the spawner makes no node, and this file forks the first child before
//! the parent has one.)

use std::io::{Read, Write};

use iceoryx2::prelude::*;

fn node(config: &Config) -> Node<ipc::Service> {
    NodeBuilder::new()
        .config(config)
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<ipc::Service>()
        .expect("node")
}

fn pid_of(node: &Node<ipc::Service>) -> i32 {
    node.id().pid::<ipc::Service>().expect("node pid").value()
}

/// What a child forked by [`fork_answering`] does once it has answered.
#[derive(Clone, Copy, PartialEq)]
enum Then {
    /// Leaves with `_exit`.
    Exit,
    /// Waits with whatever it made, until its parent kills it.
    WaitToBeKilled,
}

/// Forks a child that runs `f` and writes its answer; returns the child's pid and that
/// answer once the child has left or been killed (`then`), and been reaped.
fn fork_answering(then: Then, f: impl FnOnce() -> [i32; 2]) -> (i32, [i32; 2]) {
    let (mut from_child, mut to_parent) = std::io::pipe().expect("pipe");
    // SAFETY: the child runs `f`, writes its answer and then leaves with `_exit` or waits
    // for SIGKILL; it never returns into the test harness.
    let child = unsafe { libc::fork() };
    assert!(child >= 0, "fork: {}", std::io::Error::last_os_error());
    if child == 0 {
        drop(from_child);
        let answer = f();
        let bytes: Vec<u8> = answer.iter().flat_map(|v| v.to_ne_bytes()).collect();
        let _ = to_parent.write_all(&bytes);
        if then == Then::WaitToBeKilled {
            loop {
                // SAFETY: waits for the parent's SIGKILL.
                unsafe { libc::pause() };
            }
        }
        // SAFETY: leaving the forked child without the harness's exit code.
        unsafe { libc::_exit(0) };
    }
    drop(to_parent);
    let mut bytes = [0u8; 8];
    let read = from_child.read_exact(&mut bytes);
    // SAFETY: killing and reaping our own child.
    unsafe {
        if then == Then::WaitToBeKilled {
            libc::kill(child, libc::SIGKILL);
        }
        libc::waitpid(child, std::ptr::null_mut(), 0);
    }
    read.expect("the child's answer");
    let answer = [0, 1].map(|i| i32::from_ne_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap()));
    (child, answer)
}

/// Forks a child that makes a node of `config` and keeps it until it is killed; returns
/// the child's pid and the pid in its node's id.
fn node_of_a_killed_child(config: &Config) -> [i32; 2] {
    let (child, [node_pid, _]) = fork_answering(Then::WaitToBeKilled, || {
        let node = node(config);
        let pid = pid_of(&node);
        // Held until the child is killed.
        std::mem::forget(node);
        [pid, 0]
    });
    [child, node_pid]
}

/// Removes a run's files when the test ends, passed or not.
struct RunFiles(String);

impl Drop for RunFiles {
    fn drop(&mut self) {
        for path in swarm_transport::cleanup::run_files(&self.0) {
            let _ = std::fs::remove_dir_all(&path).or_else(|_| std::fs::remove_file(&path));
        }
    }
}

#[test]
fn a_node_made_after_a_fork_carries_the_childs_pid_and_a_killed_childs_node_is_released() {
    swarm_transport::quiet_iceoryx_log();
    let run = format!("t{}forked", std::process::id());
    let config = swarm_transport::run_config(&run).expect("config");
    let _files = RunFiles(run.clone());

    // As the spawner: no node in the parent.
    let [first, first_node_pid] = node_of_a_killed_child(&config);
    // A parent that made a node (and so read its host pid) before the fork, in a process of
    // its own; this process has made no node and listed none yet (see the top of the file).
    let (_, [second, second_node_pid]) = fork_answering(Then::Exit, || {
        let parent_node = node(&config);
        if pid_of(&parent_node) != std::process::id() as i32 {
            return [-1, pid_of(&parent_node)];
        }
        node_of_a_killed_child(&config)
    });
    assert_eq!(first_node_pid, first);
    assert!(second > 0, "the parent's node has pid {second_node_pid}");
    assert_eq!(
        second_node_pid, second,
        "the child's node has its parent's pid"
    );

    // The two children's nodes (the second one's parent dropped its own before it left).
    let count = swarm_transport::cleanup::remove_dead_nodes(&run).expect("listing nodes");
    assert_eq!((count.alive, count.dead), (0, 2), "{count:?}");
    assert_eq!(
        swarm_transport::cleanup::count_nodes(&run).expect("listing nodes"),
        Default::default(),
        "the dead nodes were not released"
    );
    swarm_transport::cleanup::remove_run(&run).expect("removing the run's files");
    assert_eq!(swarm_transport::cleanup::file_count(&run), 0);
}
