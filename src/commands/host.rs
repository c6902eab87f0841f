//! `swarm host`: robots on this machine for a run started elsewhere. Asks the run's
//! gateway for the run's spec over zenoh, then starts, in this host's own iceoryx2
//! namespace, the shards and robot processes of its range and a gateway that links them
//! to the run. The robots are the same processes as in a local run.

use crate::cli::HostArgs;
use crate::error::{Error, Result};

/// `swarm host --connect EP --robots A..B [--name NAME]`.
#[cfg(feature = "zenoh")]
pub fn run(args: HostArgs) -> Result<()> {
    use std::time::Duration;
    if args.name.is_empty()
        || !args
            .name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-')
    {
        return Err(Error::bad_input(format!(
            "--name {:?}: use letters, digits and '-' only",
            args.name
        )));
    }
    use swarm_transport::gateway::{AttachError, fetch_spec};
    let credential = std::fs::canonicalize(&args.credential)
        .map_err(|e| e.to_string())
        .and_then(|path| Ok((swarm_wire::spec::Credential::read(&path)?, path)))
        .map_err(|e| {
            Error::bad_input(format!(
                "--credential {}: {e} (the file `swarm run --listen` wrote for these robots)",
                args.credential.display()
            ))
        })?;
    let timeout = Duration::from_secs_f64(args.connect_timeout);
    let claim = swarm_wire::spec::HostClaim {
        name: args.name.clone(),
        robots: args.robots,
        // Tells this process from another under the same name.
        instance: u64::from(std::process::id()) << 32
            ^ std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos() as u64),
    };
    let served = match fetch_spec(&args.connect, &credential.0, &claim, timeout) {
        Ok(s) => s,
        Err(AttachError::Refused(why)) => return Err(Error::BadInput(why)),
        Err(AttachError::Unreachable(e)) => return Err(Error::failed(e)),
    };
    attach(&args, served, credential.1)
}

/// Without the feature there is no link to attach over.
#[cfg(not(feature = "zenoh"))]
pub fn run(_args: HostArgs) -> Result<()> {
    Err(Error::no_zenoh("swarm host"))
}

/// Starts this host's part of the run `served` describes and supervises it to the end.
#[cfg(feature = "zenoh")]
fn attach(
    args: &HostArgs,
    served: swarm_wire::RunSpec,
    credential: std::path::PathBuf,
) -> Result<()> {
    use std::time::Duration;

    use swarm_wire::spec::{GatewaySide, GatewaySpec, SPEC_FILE, Sandbox};

    use crate::run::plan::Site;
    use crate::run::supervisor::{Options, run_site};

    let run = served.run.clone();
    let share = served
        .gateway
        .as_ref()
        .and_then(|g| g.hosts.iter().find(|h| h.robots == args.robots).copied())
        .ok_or_else(|| {
            Error::bad_input(format!(
                "--robots {}: the run on {} has no such remote share",
                args.robots, args.connect
            ))
        })?;
    // The same checks as a local run's, for this host's share: refused here, before
    // anything is started, rather than failing half-way.
    let robots_here = share.robots.len();
    crate::run::machine::raise_open_file_limit();
    let kind = if share.robots.indices().any(|r| served.is_sandboxed(r)) {
        crate::run::machine::ShardRobots::Sandboxed
    } else {
        crate::run::machine::ShardRobots::InRunNamespace
    };
    crate::run::machine::check_open_files(served.shard_size, kind).map_err(Error::BadInput)?;
    crate::run::machine::check_machine_limits(robots_here, served.shard_size)
        .map_err(Error::BadInput)?;
    crate::run::machine::check_shm(
        &format!("--robots {}", args.robots),
        robots_here,
        served.window,
    )
    .map_err(Error::BadInput)?;
    let dir = tempfile::Builder::new()
        .prefix(&format!("swarm-host-{run}-{}-", args.name))
        .tempdir()
        .map_err(|e| Error::write("a directory for this host's spec", e))?;
    // The run's host's hidden directories mean nothing here; this host's robot programs
    // must not read its credential.
    let sandbox = match served.sandbox.clone() {
        Sandbox::Isolated(mut limits) => {
            limits.hidden = vec![credential.clone()];
            Sandbox::Isolated(limits)
        }
        Sandbox::None => Sandbox::None,
    };
    // This host's own namespace, no output of its own, and the link's far side.
    let spec = swarm_wire::RunSpec {
        sandbox,
        run: format!("{run}-{}", args.name),
        out: None,
        trace: false,
        log_level: args.log_level.clone().or(served.log_level.clone()),
        gateway: Some(GatewaySpec {
            hosts: vec![share],
            side: GatewaySide::Connect {
                endpoint: args.connect.clone(),
                link_run: run.clone(),
                host: args.name.clone(),
                credential,
            },
        }),
        ..served
    };
    let spec_path = dir.path().join(SPEC_FILE);
    crate::output::write_atomic(&spec_path, spec.to_json().as_bytes())
        .and_then(|_| crate::run::write_model_file(&spec, dir.path()))
        .map_err(|e| Error::write(spec_path.display(), e))?;
    let site = Site {
        main: false,
        shards: share.shards.indices().collect(),
        robots: args.robots.indices().collect(),
        stop_on_host_loss: false,
    };
    if !args.quiet {
        say!(
            "host {}: robots {} of run {run} (shards {})",
            args.name,
            args.robots,
            share.shards
        );
    }
    let options = Options {
        connect_timeout: Duration::from_secs(60),
        restart_robots: false,
        stop_grace: Duration::from_secs(2),
        quiet: args.quiet,
        live_token: None,
    };
    run_site(&spec, &spec_path, &options, site)
}
