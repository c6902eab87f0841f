//! `swarm host`: robots on this machine for a run started elsewhere. Asks the run's
//! gateway for the run's plan over zenoh, then starts, in this host's own iceoryx2
//! namespace, the shards and robot processes of its range and a gateway that links them
//! to the run. The robots are the same processes as in a local run.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::Parser;
use zenoh::Wait;

use crate::cli::{HostArgs, ModelArgs, RunArgs, parse_robot_range};
use crate::gateway::{keys, open_session};
use crate::launcher::{Plan, Site};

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
fn fetch_plan(endpoint: &str, timeout: Duration) -> Result<serde_json::Value, String> {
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

fn attach(args: &HostArgs, served: &serde_json::Value) -> Result<ExitCode, String> {
    let field = |k: &str| {
        served
            .get(k)
            .ok_or_else(|| format!("the run's plan has no {k}"))
    };
    let number = |k: &str| -> Result<u64, String> {
        field(k)?
            .as_u64()
            .ok_or_else(|| format!("the run's plan: {k} is not a number"))
    };
    let run = field("run")?.as_str().unwrap_or_default().to_string();
    let remote = field("remote_robots")?;
    let expected = parse_robot_range(&format!("{}..{}", remote[0], remote[1]))?;
    if expected != args.robots {
        return Err(format!(
            "--robots {}: the run on {} places robots {expected} on this host",
            args.robots, args.connect
        ));
    }
    let (seed, shard_size) = (number("seed")?, number("shard_size")? as u32);
    let shards = field("shards")?;
    let shards = shards[0].as_u64().unwrap_or(0) as u32..shards[1].as_u64().unwrap_or(0) as u32;
    let dir = std::env::temp_dir().join(format!("swarm-host-{run}-{}", args.name));
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let scenario = field("scenario")?;
    let scenario_arg = match (scenario.get("builtin"), scenario.get("toml")) {
        (Some(name), _) => name.as_str().unwrap_or_default().to_string(),
        (None, Some(text)) => {
            let name = scenario["file"].as_str().unwrap_or("scenario.toml");
            let path = dir.join(name);
            std::fs::write(&path, text.as_str().unwrap_or_default())
                .map_err(|e| format!("{}: {e}", path.display()))?;
            path.display().to_string()
        }
        _ => return Err("the run's plan names no scenario".into()),
    };
    let mut model_args = vec!["swarm".to_string()];
    model_args.extend(
        field("model_args")?
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|a| a.as_str().map(String::from)),
    );
    let model = ModelFlags::try_parse_from(&model_args)
        .map_err(|e| format!("the run's model flags: {e}"))?
        .model;
    let run_args = RunArgs {
        scenario: scenario_arg,
        robots: Some(number("robots")? as u32),
        ticks: Some(number("ticks")? as u32),
        seed: Some(seed),
        model,
        out: Some(dir.clone()),
        window: number("window")? as u32,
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
        robots: (args.robots.first..=args.robots.last).collect(),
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
