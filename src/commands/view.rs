//! `swarm view RUN_DIR`: the live view's page over a finished run's files, with a tick
//! slider and play/pause.

use std::time::{Duration, Instant};

use swarm_monitor::ReportFile;
use swarm_view::replay::Replay;
use swarm_view::{Layout, server::Server};
use swarm_wire::RunSpec;

use crate::cli::ViewArgs;
use crate::error::{Error, Result};
use crate::signals::StopFlag;

/// `swarm view RUN_DIR`.
pub fn run(args: ViewArgs) -> Result<()> {
    serve(&args.run_dir, &args.addr, None, args.for_seconds, |url| {
        say!("view of {}: {url}", args.run_dir.display())
    })
}

/// Serves the replay of the finished run in `dir` on `addr` (requiring `token` where a
/// token is required; a new one if `None`) for `for_seconds`, or until interrupted;
/// `announce` is given its URL once it listens.
pub fn serve(
    dir: &std::path::Path,
    addr: &str,
    token: Option<String>,
    for_seconds: Option<f64>,
    announce: impl FnOnce(&str),
) -> Result<()> {
    let spec = match RunSpec::read(&dir.join(swarm_wire::spec::SPEC_FILE)) {
        Ok(s) => s,
        Err(e) => {
            return Err(Error::bad_input(format!(
                "{}: not a run directory: {e}",
                dir.display()
            )));
        }
    };
    // The spec's own size must be one a run could have had: the replay is as big.
    if let Err(e) = crate::run::machine::check_run_size(spec.robots(), spec.ticks()) {
        return Err(Error::bad_input(format!(
            "{}: {e}",
            dir.join(swarm_wire::spec::SPEC_FILE).display()
        )));
    }
    let report_path = dir.join(crate::output::REPORT);
    let report = match ReportFile::read(dir) {
        Some(ReportFile::Monitor(report)) => report,
        Some(ReportFile::Launcher(_)) => {
            return Err(Error::bad_input(format!(
                "{}: written by the launcher, not the monitor (the run never finished a tick)",
                report_path.display()
            )));
        }
        None if report_path.exists() => {
            let why = std::fs::read_to_string(&report_path)
                .map_err(|e| e.to_string())
                .and_then(|t| {
                    serde_json::from_str::<serde_json::Value>(&t).map_err(|e| e.to_string())
                })
                .map_or_else(|e| e, |_| "JSON, but not a report of this swarm".into());
            return Err(Error::bad_input(format!(
                "{}: corrupt: {why}",
                report_path.display()
            )));
        }
        None => {
            return Err(Error::bad_input(format!(
                "{}: no report.json (the run never finished a tick)",
                dir.display()
            )));
        }
    };
    if swarm_config::TraceFormat::found_in(dir).is_none() {
        return Err(Error::bad_input(format!(
            "{}: no trace.csv or trace.parquet (a run with --no-trace cannot be replayed)",
            dir.display()
        )));
    }
    let first_missing: Vec<(u32, u32)> = report
        .missing_robots
        .iter()
        .map(|m| (m.robot, m.first_missing_tick))
        .collect();
    let replay = match Replay::read(dir, &spec.scenario, report.estimator, &first_missing) {
        Ok(r) => r,
        Err(e) => return Err(Error::bad_input(e)),
    };
    let mut layout = Layout::of(&spec.scenario, spec.seed, "replay");
    layout.injected = report
        .injected
        .iter()
        .filter(|i| i.was_done())
        .map(|i| swarm_view::layout::Mark {
            tick: i.tick,
            what: i.what.clone(),
        })
        .collect();
    let server = match Server::start_with_token(
        addr,
        layout,
        replay.board,
        Some(replay.posterior_of),
        token,
    ) {
        Ok(s) => s,
        Err(e) => return Err(Error::bad_input(format!("--addr {e}"))),
    };
    announce(&server.url());
    let stop = StopFlag::install();
    let started = Instant::now();
    while !stop.is_set()
        && for_seconds.is_none_or(|s| started.elapsed() < Duration::from_secs_f64(s))
    {
        std::thread::sleep(Duration::from_millis(100));
    }
    drop(server);
    Ok(())
}
