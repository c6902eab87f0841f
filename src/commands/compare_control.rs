//! `swarm compare` on a scenario whose robots act: the controllers side by side on the
//! same worlds. Per seed, `home` with each emission occupancy (controlled, open-loop) runs
//! in this process; the world-decided references `blind` and `oracle` come with every run
//! on the same seed. Then `home` runs once more with robot processes per occupancy (and at
//! the largest window the delay allows) to show the traces equal the in-process ones.

use std::path::{Path, PathBuf};

use serde::Serialize;
use swarm_config::{Controller, Occupancy, Overrides, Scenario};
use swarm_monitor::Report;
use swarm_monitor::control::HomeStats;

use super::compare::{COMPARE_JSON, MultiProcessRun, Spread, conclude, out_dir};
use crate::cli::CompareArgs;
use crate::error::{Error, Result};
use crate::run::inprocess::simulate;
use crate::run::plan::load_scenario;

/// One seed: the mean fraction at target over the second half, per controller.
#[derive(Debug, Clone, Serialize)]
pub struct SeedRow {
    pub seed: u64,
    pub blind: f64,
    pub home_open_loop: f64,
    pub home_controlled: f64,
    pub oracle: f64,
    /// Exact localization of the `home` robots (controlled occupancy).
    pub exact_controlled: f64,
    /// Exact localization of the `home` robots (open-loop occupancy).
    pub exact_open_loop: f64,
}

/// A multi-process run checked against the in-process one.
#[derive(Debug, Clone, Serialize)]
pub struct ProcessCheck {
    pub occupancy: String,
    pub window: u32,
    pub seed: u64,
    pub identical: bool,
    pub robot_processes: u64,
    pub default_actions: u64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ControlComparison {
    pub scenario: String,
    pub robots: usize,
    pub ticks: u32,
    pub actuation_delay: u32,
    pub stay_when: String,
    /// First tick of the second half the means are over.
    pub second_half_from_tick: u32,
    pub seeds: Vec<SeedRow>,
    pub blind: Spread,
    pub home_open_loop: Spread,
    pub home_controlled: Spread,
    pub oracle: Spread,
    pub multi_process: Vec<ProcessCheck>,
}

pub fn run(args: &CompareArgs) -> Result<()> {
    let (seeds, out) = plan(args).map_err(Error::BadInput)?;
    let result = compare(args, &seeds, &out).map(|c| {
        let identical = c.multi_process.iter().all(|p| p.identical);
        (markdown(&c), identical)
    });
    conclude(result, &out, args.quiet)
}

fn overrides(args: &CompareArgs, occupancy: Occupancy) -> Overrides {
    Overrides {
        robots: args.robots,
        ticks: args.ticks,
        controller: Some(Controller::Home),
        occupancy: Some(occupancy),
        ..Overrides::default()
    }
}

fn plan(args: &CompareArgs) -> Result<(Vec<u64>, PathBuf), String> {
    let seeds = crate::cli::parse_values(&args.seeds)
        .map_err(|e| format!("--seeds {}: {e}", args.seeds))?;
    let scenario = Scenario::load(&args.scenario, overrides(args, Occupancy::Controlled))
        .map_err(|e| e.to_string())?;
    let out = out_dir(args, &scenario.name, seeds[0])?;
    Ok((seeds, out))
}

fn second_half(report: &Report, controller: Controller) -> Option<&HomeStats> {
    let c = report.control.as_ref()?;
    std::iter::once(&c.run)
        .chain(&c.references)
        .find(|s| s.controller == controller)
}

fn compare(args: &CompareArgs, seeds: &[u64], out: &Path) -> Result<ControlComparison, String> {
    let controlled = load_scenario(&args.scenario, overrides(args, Occupancy::Controlled))?;
    let open_loop = load_scenario(&args.scenario, overrides(args, Occupancy::OpenLoop))?;
    let mut rows = Vec::new();
    // Per controller, the sum over seeds of the fraction at target per tick.
    let mut curves: Vec<(String, Vec<f64>)> = Vec::new();
    let mut add_curve =
        |label: &str, values: &[f64]| match curves.iter_mut().find(|(l, _)| l == label) {
            Some((_, sum)) => sum.iter_mut().zip(values).for_each(|(s, v)| *s += v),
            None => curves.push((label.to_string(), values.to_vec())),
        };
    let bar = super::compare::progress_bar(args.quiet, seeds.len());
    bar.set_message("seeds, in process");
    for &seed in seeds {
        let (with_controlled, _) = simulate::<std::io::Sink>(&controlled, seed, None, &|| false)
            .map_err(|e| e.to_string())?;
        let (with_open_loop, _) = simulate::<std::io::Sink>(&open_loop, seed, None, &|| false)
            .map_err(|e| e.to_string())?;
        bar.inc(1);
        fn pick(r: &Report, c: Controller) -> Result<&HomeStats, String> {
            second_half(r, c).ok_or_else(|| "a run without control".to_string())
        }
        let (home_c, home_o) = (
            pick(&with_controlled, Controller::Home)?,
            pick(&with_open_loop, Controller::Home)?,
        );
        let (blind, oracle) = (
            pick(&with_controlled, Controller::Blind)?,
            pick(&with_controlled, Controller::Oracle)?,
        );
        add_curve("home, controlled occupancy", &home_c.at_target);
        add_curve("home, open-loop occupancy", &home_o.at_target);
        add_curve("blind (reference)", &blind.at_target);
        add_curve("oracle (reference)", &oracle.at_target);
        rows.push(SeedRow {
            seed,
            blind: blind.mean_at_target_second_half,
            home_open_loop: home_o.mean_at_target_second_half,
            home_controlled: home_c.mean_at_target_second_half,
            oracle: oracle.mean_at_target_second_half,
            exact_controlled: with_controlled.accuracy.exact,
            exact_open_loop: with_open_loop.accuracy.exact,
        });
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let multi_process = if args.no_multi_process {
        Vec::new()
    } else {
        bar.set_message("multi-process checks");
        check_every_case(args, out, &controlled, &open_loop, seeds[0])?
    };
    bar.finish_and_clear();
    let n = seeds.len() as f64;
    for (_, sum) in curves.iter_mut() {
        sum.iter_mut().for_each(|v| *v /= n);
    }
    let control = controlled.model.control.as_ref().ok_or("no control")?;
    let c = ControlComparison {
        scenario: controlled.name.clone(),
        robots: controlled.model.robots,
        ticks: controlled.ticks,
        actuation_delay: control.actuation_delay,
        stay_when: control.stay.to_string(),
        second_half_from_tick: controlled.ticks / 2 + 1,
        blind: Spread::of(rows.iter().map(|r| r.blind).collect()),
        home_open_loop: Spread::of(rows.iter().map(|r| r.home_open_loop).collect()),
        home_controlled: Spread::of(rows.iter().map(|r| r.home_controlled).collect()),
        oracle: Spread::of(rows.iter().map(|r| r.oracle).collect()),
        seeds: rows,
        multi_process,
    };
    write_outputs(out, &c, &curves)?;
    Ok(c)
}

/// The multi-process checks: `home` with robot processes under the controlled occupancy
/// in lockstep and at the window `d + 1`, and under the open-loop one, each against the
/// in-process trace.
fn check_every_case(
    args: &CompareArgs,
    out: &Path,
    controlled: &Scenario,
    open_loop: &Scenario,
    seed: u64,
) -> Result<Vec<ProcessCheck>, String> {
    let delay = controlled
        .model
        .control
        .as_ref()
        .map_or(0, |c| c.actuation_delay);
    let cases = [
        (Occupancy::Controlled, controlled, 1),
        (Occupancy::Controlled, controlled, delay + 1),
        (Occupancy::OpenLoop, open_loop, 1),
    ];
    let mut multi_process = Vec::new();
    for (occupancy, scenario, window) in cases {
        multi_process.push(check_processes(
            args, out, scenario, occupancy, window, seed,
        )?);
    }
    multi_process.dedup_by(|a, b| a.occupancy == b.occupancy && a.window == b.window);
    Ok(multi_process)
}

/// Writes the comparison's plot, `compare.md` and `compare.json` into `out`.
fn write_outputs(
    out: &Path,
    c: &ControlComparison,
    curves: &[(String, Vec<f64>)],
) -> Result<(), String> {
    swarm_monitor::plots::write_fraction_plot(
        out,
        swarm_monitor::plots::AT_TARGET_PLOT,
        &format!(
            "{}: robots at their target (mean of {} seeds)",
            c.scenario,
            c.seeds.len()
        ),
        "fraction of robots at their target",
        curves,
    )?;
    let io = |e: std::io::Error| format!("{}: {e}", out.display());
    std::fs::write(
        out.join("compare.md"),
        format!(
            "# {} over {} seeds\n\n{}",
            c.scenario,
            c.seeds.len(),
            markdown(c)
        ),
    )
    .map_err(io)?;
    let json = serde_json::to_string_pretty(&c).expect("comparison serialises") + "\n";
    crate::output::write_atomic(&out.join(COMPARE_JSON), json.as_bytes()).map_err(io)?;
    Ok(())
}

/// Runs `home` with robot processes and compares its trace with the in-process one.
fn check_processes(
    args: &CompareArgs,
    out: &Path,
    scenario: &Scenario,
    occupancy: Occupancy,
    window: u32,
    seed: u64,
) -> Result<ProcessCheck, String> {
    let dir = out
        .join("multi-process")
        .join(format!("{occupancy}-window{window}"));
    let extra: Vec<String> = [
        "--controller",
        "home",
        "--occupancy",
        &occupancy.to_string(),
        "--window",
        &window.to_string(),
    ]
    .map(String::from)
    .to_vec();
    let run = MultiProcessRun {
        scenario_arg: &args.scenario,
        robots: args.robots,
        ticks: args.ticks,
        extra: &extra,
        what: &format!("home ({occupancy}, window {window})"),
    };
    let (identical, _, report) = run.matches(scenario, seed, &dir)?;
    Ok(ProcessCheck {
        occupancy: occupancy.to_string(),
        window,
        seed,
        identical,
        robot_processes: report.robot_processes as u64,
        default_actions: report.control.map_or(0, |c| c.default_actions),
    })
}

/// The tables, as markdown.
pub fn markdown(c: &ControlComparison) -> String {
    use crate::output::markdown_table;
    let f = |v: f64| format!("{v:.3}");
    let ratio = |a: f64, b: f64| format!("{:.1}x", a / b);
    let mut s = format!(
        "Mean fraction of robots at their target over ticks {}..{}, {} robots, actuation \
         delay {}, `home` stays while {}:\n\n",
        c.second_half_from_tick, c.ticks, c.robots, c.actuation_delay, c.stay_when
    );
    let mut rows: Vec<Vec<String>> = c
        .seeds
        .iter()
        .map(|r| {
            vec![
                r.seed.to_string(),
                f(r.blind),
                f(r.home_open_loop),
                f(r.home_controlled),
                f(r.oracle),
                ratio(r.home_controlled, r.blind),
                format!("{:.3} / {:.3}", r.exact_open_loop, r.exact_controlled),
            ]
        })
        .collect();
    rows.push(vec![
        "mean ± sd".into(),
        c.blind.cell(),
        c.home_open_loop.cell(),
        c.home_controlled.cell(),
        c.oracle.cell(),
        ratio(c.home_controlled.mean, c.blind.mean),
        String::new(),
    ]);
    s += &markdown_table(
        &[
            "seed",
            "blind",
            "home, open-loop emission",
            "home, controlled emission",
            "oracle",
            "controlled / blind",
            "exact localization (open-loop / controlled)",
        ],
        rows,
    );
    if let Some(first) = c.multi_process.first() {
        s += &format!(
            "\nMulti-process check (`home`, one robot process each, seed {}):\n\n",
            first.seed
        );
        s += &markdown_table(
            &[
                "occupancy",
                "window",
                "robot processes",
                "default actions",
                "trace identical to in-process",
            ],
            c.multi_process.iter().map(|p| {
                vec![
                    p.occupancy.clone(),
                    p.window.to_string(),
                    p.robot_processes.to_string(),
                    p.default_actions.to_string(),
                    if p.identical { "yes" } else { "NO" }.into(),
                ]
            }),
        );
    }
    s
}
