//! `swarm host`: robots on this machine for a run started elsewhere. Asks the run's
//! gateway for the run's plan over zenoh, then starts, in this host's own iceoryx2
//! namespace, the shards and robot processes of its range and a gateway that links them
//! to the run. The robots are the same processes as in a local run.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::Parser;
use zenoh::Wait;

use crate::cli::{HostArgs, ModelArgs, RunArgs};
use crate::gateway::{keys, open_session};
use crate::launcher::{Plan, ServedPlan, ServedScenario, Site};

fn bad_input(message: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {message}");
    ExitCode::from(crate::EXIT_BAD_INPUT)
}

/// The model flags of the run, parsed back from the plan.
#[derive(Parser)]
struct ModelFlags {
    #[command(flatten)]
    model: ModelArgs,
}

/// Asks `endpoint` for a run's plan until one answers or `timeout` passes.
fn fetch_plan(endpoint: &str, timeout: Duration) -> Result<ServedPlan, String> {
    let session = open_session(endpoint, false).map_err(|e| e.to_string())?;
    let deadline = Instant::now() + timeout;
    while Instant::now() < deadline {
        let replies = session
            .get(keys::ANY_PLAN)
            .timeout(Duration::from_secs(1))
            .wait()
            .map_err(|e| format!("asking {endpoint} for its run: {e}"))?;
        while let Ok(reply) = replies.recv() {
            if let Ok(sample) = reply.result()
                && let Ok(plan) = serde_json::from_slice(&sample.payload().to_bytes())
            {
                return Ok(plan);
            }
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    Err(format!(
        "no run answered on {endpoint} within {:.0} s (start it with `swarm run --listen {endpoint} --remote-robots ...`)",
        timeout.as_secs_f64()
    ))
}

pub fn run(args: HostArgs) -> ExitCode {
    if args.name.is_empty()
        || !args
            .name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-')
    {
        return bad_input(format!(
            "--name {:?}: use letters, digits and '-' only",
            args.name
        ));
    }
    let plan = match fetch_plan(&args.connect, Duration::from_secs_f64(args.connect_timeout)) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    match attach(&args, &plan) {
        Ok(code) => code,
        Err(e) => bad_input(e),
    }
}

fn attach(args: &HostArgs, served: &ServedPlan) -> Result<ExitCode, String> {
    let run = served.run.clone();
    if served.remote_robots != args.robots {
        return Err(format!(
            "--robots {}: the run on {} places robots {} on this host",
            args.robots, args.connect, served.remote_robots
        ));
    }
    let (seed, shard_size, shards) = (served.seed, served.shard_size, served.shards.clone());
    let dir = std::env::temp_dir().join(format!("swarm-host-{run}-{}", args.name));
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let scenario_arg = match &served.scenario {
        ServedScenario::Builtin(name) => name.clone(),
        ServedScenario::File { name, toml } => {
            let path = dir.join(name.as_deref().unwrap_or("scenario.toml"));
            std::fs::write(&path, toml).map_err(|e| format!("{}: {e}", path.display()))?;
            path.display().to_string()
        }
    };
    let model_args = std::iter::once("swarm".to_string()).chain(served.model_args.clone());
    let model = ModelFlags::try_parse_from(model_args)
        .map_err(|e| format!("the run's model flags: {e}"))?
        .model;
    let run_args = RunArgs {
        scenario: scenario_arg,
        robots: Some(served.robots),
        ticks: Some(served.ticks),
        seed: Some(seed),
        model,
        out: Some(dir.clone()),
        window: served.window,
        shard_size: Some(shard_size),
        quiet: args.quiet,
        log_level: args.log_level.clone(),
        ..RunArgs::default()
    };
    let overrides = run_args.model.overrides(run_args.robots, run_args.ticks);
    let scenario =
        swarm_config::Scenario::load(&run_args.scenario, overrides).map_err(|e| e.to_string())?;
    let plan = Plan {
        scenario,
        seed,
        out: dir.clone(),
        window: run_args.window,
        shard_size,
        remote: None,
    };
    let site = Site {
        run: format!("{run}-{}", args.name),
        main: false,
        shards: shards.clone().collect(),
        robots: args.robots.indices().collect(),
        gateway: Some(vec![
            "gateway".into(),
            "--connect".into(),
            args.connect.clone(),
            "--link-run".into(),
            run.clone(),
            "--host-name".into(),
            args.name.clone(),
            "--shards".into(),
            format!("{}..{}", shards.start, shards.end),
        ]),
        host_label: args.name.clone(),
        stop_on_host_loss: false,
    };
    if !args.quiet {
        println!(
            "host {}: robots {} of run {run} (shards {}..{})",
            args.name, args.robots, shards.start, shards.end
        );
    }
    let code = crate::launcher::run_site(&plan, &run_args, site);
    let _ = std::fs::remove_dir_all(&dir);
    Ok(code)
}
