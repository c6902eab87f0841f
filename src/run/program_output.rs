//! Where robot programs of the user's (`--robot-cmd`) write their stderr: one pipe shared by
//! all of them, which a thread of the launcher copies to the launcher's own stderr.
//!
//! Handed the launcher's stderr itself, a robot program that logs dies with it: a closed
//! pipe (`swarm run 2>&1 | head`) kills a C program by SIGPIPE, makes Rust's `eprintln!`
//! panic and Python's `print` raise. Through this pipe the program's writes always
//! succeed: what the launcher's stderr refuses (closed, full, failing) or does not take
//! within [`PATIENCE`] is dropped and counted, and the program goes on. Lines are copied
//! whole where they fit in one atomic pipe write, so they do not mix with the launcher's
//! own. Two descriptors in the launcher, whatever the swarm's size.

use std::io;
use std::os::fd::{AsFd, BorrowedFd, OwnedFd};
use std::process::Stdio;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use rustix::event::{PollFd, PollFlags, Timespec, poll};
use rustix::io::Errno;

/// How long a copy waits for the launcher's stderr to take more before it drops what it
/// holds.
pub const PATIENCE: Duration = Duration::from_millis(200);

/// The pipe's buffer: room for bursts while the launcher's stderr is slow.
const PIPE_BYTES: usize = 1 << 20;

/// The most written to the launcher's stderr at once: a pipe's atomic write.
const ATOMIC_WRITE: usize = 4096;

/// The robot programs' stderr and its copy to the launcher's.
pub struct ProgramOutput {
    write: OwnedFd,
    dropped: Arc<AtomicU64>,
    copied: mpsc::Receiver<()>,
}

impl ProgramOutput {
    /// Opens the pipe and starts copying it to this process's stderr.
    pub fn start() -> io::Result<Self> {
        let (read, write) = rustix::pipe::pipe_with(rustix::pipe::PipeFlags::CLOEXEC)?;
        // A smaller buffer only means robot programs wait sooner for a slow stderr.
        let _ = rustix::pipe::fcntl_setpipe_size(&read, PIPE_BYTES);
        let dropped = Arc::new(AtomicU64::new(0));
        let counter = dropped.clone();
        let (done, copied) = mpsc::channel();
        std::thread::Builder::new()
            .name("robot-stderr".into())
            .spawn(move || {
                copy(&read, io::stderr().as_fd(), &counter);
                let _ = done.send(());
            })?;
        Ok(Self {
            write,
            dropped,
            copied,
        })
    }

    /// The pipe's write end as a raw descriptor, for a child to take at exec (the
    /// launcher keeps it open until [`ProgramOutput::finish`]).
    pub fn raw_writer(&self) -> io::Result<std::os::fd::RawFd> {
        Ok(std::os::fd::AsRawFd::as_raw_fd(&self.write))
    }

    /// The stderr to give a robot program.
    pub fn stderr(&self) -> io::Result<Stdio> {
        Ok(Stdio::from(self.write.try_clone()?))
    }

    /// Once every robot program has ended: waits up to `wait` for the copy to take in
    /// what they wrote last, and says how many bytes were dropped.
    pub fn finish(self, wait: Duration) -> u64 {
        drop(self.write);
        let _ = self.copied.recv_timeout(wait);
        self.dropped.load(Ordering::Relaxed)
    }
}

/// Copies `from` to `to` until every writer of `from` is gone, dropping (and counting in
/// `dropped`) what `to` refuses or does not take within [`PATIENCE`].
fn copy(from: &OwnedFd, to: BorrowedFd<'_>, dropped: &AtomicU64) {
    let mut buf = vec![0u8; 64 * 1024];
    let mut open = true;
    loop {
        let n = match rustix::io::read(from, &mut buf) {
            Ok(0) => return,
            Ok(n) => n,
            Err(Errno::INTR) => continue,
            Err(_) => return,
        };
        let mut rest = &buf[..n];
        while !rest.is_empty() {
            if !open || !writable(to) {
                dropped.fetch_add(rest.len() as u64, Ordering::Relaxed);
                break;
            }
            let chunk = whole_lines(rest, ATOMIC_WRITE);
            match rustix::io::write(to, chunk) {
                Ok(k) => rest = &rest[k..],
                Err(Errno::INTR | Errno::AGAIN) => {}
                Err(_) => open = false,
            }
        }
    }
}

/// Whether `fd` takes a write within [`PATIENCE`] (false if it is closed or failing). A
/// signal that interrupts the wait (the launcher's SIGCHLD, whenever a child ends) does not
/// count as a refusal: the wait goes on for what is left of the patience.
fn writable(fd: BorrowedFd<'_>) -> bool {
    writable_within(fd, PATIENCE)
}

/// Whether `fd` takes a write within `patience`, signals or not (see [`writable`]).
fn writable_within(fd: BorrowedFd<'_>, patience: Duration) -> bool {
    let until = Instant::now() + patience;
    loop {
        let mut fds = [PollFd::new(&fd, PollFlags::OUT)];
        let left = until.saturating_duration_since(Instant::now());
        let wait = Timespec {
            tv_sec: left.as_secs() as _,
            tv_nsec: left.subsec_nanos() as _,
        };
        match poll(&mut fds, Some(&wait)) {
            Ok(1) => {
                let got = fds[0].revents();
                return got.contains(PollFlags::OUT)
                    && !got.intersects(PollFlags::ERR | PollFlags::HUP);
            }
            Err(Errno::INTR) if !left.is_zero() => {}
            _ => return false,
        }
    }
}

/// The start of `bytes`, at most `most` long, cut after its last newline if it has one
/// there.
fn whole_lines(bytes: &[u8], most: usize) -> &[u8] {
    let head = &bytes[..bytes.len().min(most)];
    if head.len() == bytes.len() {
        return head;
    }
    match head.iter().rposition(|&b| b == b'\n') {
        Some(last) => &head[..=last],
        None => head,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chunk_ends_after_its_last_whole_line_unless_it_has_none() {
        assert_eq!(whole_lines(b"ab\ncd\nef", 7), b"ab\ncd\n");
        assert_eq!(whole_lines(b"ab\ncd", 10), b"ab\ncd");
        assert_eq!(whole_lines(b"abcdef", 4), b"abcd");
    }

    #[test]
    fn what_a_closed_stderr_refuses_is_counted_and_the_writers_never_see_an_error() {
        let (read, write) = rustix::pipe::pipe_with(rustix::pipe::PipeFlags::CLOEXEC).unwrap();
        let (to_read, to) = rustix::pipe::pipe_with(rustix::pipe::PipeFlags::CLOEXEC).unwrap();
        drop(to_read);
        let dropped = Arc::new(AtomicU64::new(0));
        let counter = dropped.clone();
        let copier = std::thread::spawn(move || copy(&read, to.as_fd(), &counter));
        let line = b"robot 3: a log line\n";
        for _ in 0..1000 {
            assert_eq!(rustix::io::write(&write, line).unwrap(), line.len());
        }
        drop(write);
        copier.join().unwrap();
        assert_eq!(dropped.load(Ordering::Relaxed), 1000 * line.len() as u64);
    }

    #[test]
    fn what_the_stderr_takes_arrives_whole_and_in_order() {
        let (read, write) = rustix::pipe::pipe_with(rustix::pipe::PipeFlags::CLOEXEC).unwrap();
        let (to_read, to) = rustix::pipe::pipe_with(rustix::pipe::PipeFlags::CLOEXEC).unwrap();
        let dropped = Arc::new(AtomicU64::new(0));
        let counter = dropped.clone();
        let copier = std::thread::spawn(move || copy(&read, to.as_fd(), &counter));
        let reader = std::thread::spawn(move || {
            let mut all = Vec::new();
            let mut buf = [0u8; 8192];
            while let Ok(n @ 1..) = rustix::io::read(&to_read, &mut buf) {
                all.extend_from_slice(&buf[..n]);
            }
            all
        });
        let mut sent = Vec::new();
        for i in 0..5000 {
            let line = format!("robot {i}: line\n");
            rustix::io::write(&write, line.as_bytes()).unwrap();
            sent.extend_from_slice(line.as_bytes());
        }
        drop(write);
        copier.join().unwrap();
        assert_eq!(reader.join().unwrap(), sent);
        assert_eq!(dropped.load(Ordering::Relaxed), 0);
    }

    #[test]
    fn a_signal_while_the_stderr_is_full_does_not_drop_what_it_takes_in_time() {
        // A handled signal interrupts `poll`, as the launcher's SIGCHLD does.
        let _ = signal_hook::flag::register(
            signal_hook::consts::SIGWINCH,
            Arc::new(std::sync::atomic::AtomicBool::new(false)),
        );
        let (to_read, to) = rustix::pipe::pipe_with(rustix::pipe::PipeFlags::CLOEXEC).unwrap();
        rustix::fs::fcntl_setfl(&to, rustix::fs::OFlags::NONBLOCK).unwrap();
        while rustix::io::write(&to, &[0u8; 4096]).is_ok() {}
        assert!(!writable(to.as_fd()), "a full pipe takes nothing");
        // SAFETY: the id of this thread, which outlives the signal sent to it below.
        let me = unsafe { libc::pthread_self() };
        let reader = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(20));
            // SAFETY: `me` is the test's thread, blocked in `writable` until it returns.
            unsafe { libc::pthread_kill(me, libc::SIGWINCH) };
            std::thread::sleep(Duration::from_millis(30));
            let mut buf = vec![0u8; 64 * 1024];
            let _ = rustix::io::read(&to_read, &mut buf);
            to_read
        });
        assert!(
            writable_within(to.as_fd(), Duration::from_secs(10)),
            "the stderr takes more 50 ms in; the signal came at 20 ms"
        );
        drop(reader.join().unwrap());
    }
}
