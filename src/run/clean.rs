//! `swarm clean`, and the clean-up a starting launcher does: the shared memory of runs none
//! of whose processes is alive.

use std::time::Duration;

use swarm_transport::cleanup;

use crate::cli::CleanArgs;

/// How long a run's files must have been left alone before a launcher starting another run
/// may take it for stale: a run that is starting has files whose nodes are not yet alive.
const STALE_AFTER: Duration = Duration::from_secs(30);

/// Removes the shared memory of earlier runs none of whose processes is alive; with
/// `settled`, only of runs none of whose files changed in the last [`STALE_AFTER`] (so a
/// launcher never removes another launcher's run while it starts). Returns each run removed
/// with how many files it had, and how many runs it kept.
pub fn remove_stale_runs(settled: bool) -> (Vec<(String, usize)>, usize) {
    let mut removed = Vec::new();
    let mut kept = 0;
    for run in cleanup::runs_with_files() {
        if settled
            && cleanup::last_change(&run)
                .and_then(|t| t.elapsed().ok())
                .is_some_and(|age| age < STALE_AFTER)
        {
            kept += 1;
            continue;
        }
        match cleanup::remove_run(&run) {
            Ok(n) => {
                crate::sandbox::remove_task_groups(&run);
                removed.push((run, n));
            }
            Err(_) => kept += 1,
        }
    }
    (removed, kept)
}

/// `swarm clean [--dry-run]`.
pub fn clean(args: CleanArgs) -> crate::error::Result<()> {
    if args.dry_run {
        for run in &cleanup::runs_with_files() {
            let nodes = cleanup::count_nodes(run).unwrap_or_default();
            let verdict = if nodes.alive > 0 {
                "alive, would be kept"
            } else {
                "would be removed"
            };
            say!(
                "run {run}: {} files, {} live and {} dead nodes: {verdict}",
                cleanup::file_count(run),
                nodes.alive,
                nodes.dead
            );
        }
        return Ok(());
    }
    let (removed, kept) = remove_stale_runs(false);
    for (run, n) in &removed {
        say!("run {run}: removed {n} files");
    }
    say!(
        "removed {} files of {} runs; {kept} runs kept",
        removed.iter().map(|(_, n)| n).sum::<usize>(),
        removed.len(),
    );
    Ok(())
}
