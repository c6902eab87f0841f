//! `swarm run`: plan the run, write its spec, start and supervise its processes (or run it
//! in this process), print the summary.

pub mod clean;
pub mod command_line;
pub mod credentials;
pub mod inprocess;
pub mod lifecycle;
pub mod machine;
pub mod plan;
pub mod program_output;
pub mod references;
pub mod resources;
pub mod spawner;
pub mod supervisor;

use std::time::Duration;

use crate::cli::RunArgs;
use crate::error::{Error, Result};
use crate::output;

/// `swarm run`.
pub fn run(args: RunArgs) -> Result<()> {
    if args.in_process && !args.robot_cmd.is_empty() {
        return Err(Error::bad_input(
            "--robot-cmd: robot programs need robot processes; drop --in-process",
        ));
    }
    if args.live_linger.is_some() && args.live.is_none() {
        return Err(Error::bad_input(
            "--live-linger: needs --live (it keeps serving a live run's replay once the run is over)",
        ));
    }
    if args.in_process && args.live.is_some() {
        return Err(Error::bad_input(
            "--live: an --in-process run is over before a browser connects; use `swarm view` on its directory",
        ));
    }
    let plan = plan::plan(&args).map_err(Error::bad_input)?;
    let _claim = output::claim_out_dir(&plan.out).map_err(Error::bad_input)?;
    if args.in_process {
        return inprocess::run(&plan, args.quiet);
    }
    let spec_path = plan.out.join(swarm_wire::spec::SPEC_FILE);
    output::write_atomic(&spec_path, plan.spec.to_json().as_bytes())
        .and_then(|_| write_model_file(&plan.spec, &plan.out))
        .map_err(|e| Error::write(spec_path.display(), e))?;
    // Off loopback, the live view needs a token: made here, printed in its URL, and
    // handed to the monitor in its environment alone.
    let live_token = plan
        .spec
        .live
        .as_deref()
        .and_then(|a| a.parse::<std::net::SocketAddr>().ok())
        .filter(|a| !a.ip().is_loopback())
        .map(|_| swarm_view::server::new_token());
    let options = supervisor::Options {
        connect_timeout: Duration::from_secs_f64(args.connect_timeout.max(1.0)),
        restart_robots: args.restart_robots,
        stop_grace: Duration::from_secs_f64(args.stop_grace),
        quiet: args.quiet,
        live_token: live_token.clone(),
    };
    if let Some(addr) = &plan.spec.live {
        match &live_token {
            Some(token) => {
                tracing::warn!(
                    "the live view listens on {addr}, beyond this machine: it answers only \
                     requests with its token, which the URL below carries"
                );
                say!("live view: http://{addr}/?token={token}");
            }
            // Asked for, so shown even with --quiet.
            None => say!("live view: http://{addr}/"),
        }
    }
    if let Some(gateway) = &plan.spec.gateway {
        let files = credentials::write(&plan.out, gateway.hosts.len())
            .map_err(|e| Error::write(credentials::dir(&plan.out).display(), e))?;
        if !args.quiet {
            say!("robots' hosts: start one of these on each (its credential file copied there)");
            for (share, file) in gateway.hosts.iter().zip(&files) {
                say!(
                    "  swarm host --connect {} --robots {} --credential {} --name NAME",
                    args.listen.as_deref().unwrap_or("?"),
                    share.robots,
                    file.display()
                );
            }
        }
    }
    let site = plan::main_site(&plan.spec, args.stop_on_host_loss);
    let ended = supervisor::run_site(&plan.spec, &spec_path, &options, site);
    credentials::remove(&plan.out);
    output::print_summary(&plan.out, args.quiet);
    if let Some(addr) = &plan.spec.live
        && ended.is_ok()
    {
        linger(&plan, addr, live_token, args.live_linger, args.quiet);
    }
    ended
}

/// After a --live run that ended on its own: serves its replay on the same address for
/// `linger` seconds (default: until Ctrl-C on an interactive terminal, else not at all),
/// so that the page switches to it instead of losing its server.
fn linger(plan: &plan::Plan, addr: &str, token: Option<String>, linger: Option<f64>, quiet: bool) {
    use std::io::IsTerminal;
    let later = format!("swarm view {}", plan.out.display());
    let interactive = std::io::stdin().is_terminal() && std::io::stderr().is_terminal();
    // None: no lingering; Some(None): until Ctrl-C; Some(Some(s)): for s seconds.
    let lingering = match linger {
        Some(s) if s > 0.0 => Some(Some(s)),
        Some(_) => None,
        None if interactive => Some(None),
        None => None,
    };
    let traced = swarm_config::TraceFormat::found_in(&plan.out).is_some();
    let (Some(seconds), true) = (lingering, traced) else {
        if !quiet {
            say!("replay it: {later}");
        }
        return;
    };
    let _ = crate::commands::view::serve(&plan.out, addr, token, seconds, |url| {
        let until = seconds.map_or("until Ctrl-C".to_string(), |s| format!("for {s} s"));
        say!("the run is over: its replay stays at {url} {until} (later: {later})");
    });
}

/// Writes `model.json` (what a robot program may know) into `dir`.
pub fn write_model_file(spec: &swarm_wire::RunSpec, dir: &std::path::Path) -> std::io::Result<()> {
    let model = swarm_wire::spec::RobotModel::of(spec);
    let text = serde_json::to_string_pretty(&model).expect("a model is plain data") + "\n";
    output::write_atomic(&dir.join(swarm_wire::spec::MODEL_FILE), text.as_bytes())
}
