//! `swarm compare` on a scenario whose robots act: the controllers side by side on the
//! same worlds. Per seed, the task's own controller (`home`, or `spread` for a target
//! occupancy) with each emission occupancy (controlled, open-loop) runs in this process;
//! the world-decided references `blind` and `oracle` come with every run on the same seed.
//! Then it runs once more with robot processes per occupancy (and at the largest window
//! the delay allows) to show the traces equal the in-process ones. The home task is judged
//! by the fraction of robots at their target, the spread task by the distance of the
//! occupancy to its target (with the mean field's prediction beside it).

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

/// One seed: the task's figure over the second half (the mean fraction at target, or the
/// mean distance to the target occupancy), per controller.
#[derive(Debug, Clone, Serialize)]
pub struct SeedRow {
    pub seed: u64,
    pub blind: f64,
    pub robots_open_loop: f64,
    pub robots_controlled: f64,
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
    /// The robots' controller: `home` or `spread`.
    pub controller: Controller,
    pub stay_when: String,
    /// First tick of the second half the means are over.
    pub second_half_from_tick: u32,
    pub seeds: Vec<SeedRow>,
    pub blind: Spread,
    pub robots_open_loop: Spread,
    pub robots_controlled: Spread,
    pub oracle: Spread,
    /// The spread task: the mean field's prediction of the distance, `N` robots drawn
    /// around its occupancy (the same for every seed).
    pub predicted_sampled: Option<f64>,
    /// The spread task: the distance of the mean-field occupancy itself.
    pub predicted_mean_field: Option<f64>,
    pub multi_process: Vec<ProcessCheck>,
}

/// The scenario's task: home (per-robot target cells) or spread (a target occupancy).
fn task_controller(scenario: &Scenario) -> Controller {
    match scenario.model.control.as_ref() {
        Some(c) if c.spread.is_some() => Controller::Spread,
        _ => Controller::Home,
    }
}

/// The task's figure of one controller's statistics, and its curve.
fn figure(stats: &HomeStats) -> (f64, &[f64]) {
    match stats.mean_distance_second_half {
        Some(d) => (d, &stats.distance),
        None => (stats.mean_at_target_second_half, &stats.at_target),
    }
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
    let acting = task_controller(&controlled);
    let predicted = crate::run::references::predicted_distance(&controlled);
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
        let (robots_c, robots_o) = (
            figure(pick(&with_controlled, acting)?),
            figure(pick(&with_open_loop, acting)?),
        );
        let (blind, oracle) = (
            figure(pick(&with_controlled, Controller::Blind)?),
            figure(pick(&with_controlled, Controller::Oracle)?),
        );
        add_curve(&format!("{acting}, controlled occupancy"), robots_c.1);
        add_curve(&format!("{acting}, open-loop occupancy"), robots_o.1);
        add_curve("blind (reference)", blind.1);
        add_curve("oracle (reference)", oracle.1);
        rows.push(SeedRow {
            seed,
            blind: blind.0,
            robots_open_loop: robots_o.0,
            robots_controlled: robots_c.0,
            oracle: oracle.0,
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
        controller: acting,
        stay_when: match &control.spread {
            Some(task) => task.belief.to_string(),
            None => control.stay.to_string(),
        },
        second_half_from_tick: controlled.ticks / 2 + 1,
        blind: Spread::of(rows.iter().map(|r| r.blind).collect()),
        robots_open_loop: Spread::of(rows.iter().map(|r| r.robots_open_loop).collect()),
        robots_controlled: Spread::of(rows.iter().map(|r| r.robots_controlled).collect()),
        oracle: Spread::of(rows.iter().map(|r| r.oracle).collect()),
        predicted_sampled: predicted.as_ref().map(|p| p.sampled),
        predicted_mean_field: predicted.as_ref().map(|p| p.mean_field),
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
    let (title, axis) = match c.controller {
        Controller::Spread => (
            "distance of the occupancy to its target",
            "total variation distance to the target occupancy",
        ),
        _ => (
            "robots at their target",
            "fraction of robots at their target",
        ),
    };
    swarm_monitor::plots::write_fraction_plot(
        out,
        swarm_monitor::plots::AT_TARGET_PLOT,
        &format!("{}: {title} (mean of {} seeds)", c.scenario, c.seeds.len()),
        axis,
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

/// Runs the task's controller with robot processes and compares its trace with the
/// in-process one.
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
    let acting = task_controller(scenario).to_string();
    let extra: Vec<String> = [
        "--controller",
        &acting,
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
        what: &format!("{acting} ({occupancy}, window {window})"),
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
    let mut s = match c.controller {
        Controller::Spread => spread_markdown(c),
        _ => home_markdown(c),
    };
    if let Some(first) = c.multi_process.first() {
        s += &format!(
            "\nMulti-process check (`{}`, one robot process each, seed {}):\n\n",
            c.controller, first.seed
        );
        s += &crate::output::markdown_table(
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

/// The home task's table: the fraction at target per seed and controller.
fn home_markdown(c: &ControlComparison) -> String {
    let ratio = |a: f64, b: f64| format!("{:.1}x", a / b);
    let s = format!(
        "Mean fraction of robots at their target over ticks {}..{}, {} robots, actuation \
         delay {}, `home` stays while {}:\n\n",
        c.second_half_from_tick, c.ticks, c.robots, c.actuation_delay, c.stay_when
    );
    let rows = seed_rows(
        c,
        |r| ratio(r.robots_controlled, r.blind),
        ratio(c.robots_controlled.mean, c.blind.mean),
    );
    s + &crate::output::markdown_table(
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
    )
}

/// The spread task's table: the distance to the target occupancy per seed and controller,
/// where the robots stand between blind (0) and the oracle (1), and the mean field's
/// prediction.
fn spread_markdown(c: &ControlComparison) -> String {
    let f = |v: f64| format!("{v:.3}");
    // How far from blind towards the oracle: 0 = blind, 1 = the oracle.
    let towards = |robots: f64, blind: f64, oracle: f64| {
        format!("{:.2}", (blind - robots) / (blind - oracle))
    };
    let mut s = format!(
        "Mean total variation distance between the true occupancy and the target over ticks \
         {}..{} (lower is better), {} robots, actuation delay {}, a `spread` robot {}:\n\n",
        c.second_half_from_tick, c.ticks, c.robots, c.actuation_delay, c.stay_when
    );
    let rows = seed_rows(
        c,
        |r| towards(r.robots_controlled, r.blind, r.oracle),
        towards(c.robots_controlled.mean, c.blind.mean, c.oracle.mean),
    );
    s += &crate::output::markdown_table(
        &[
            "seed",
            "blind",
            "spread, open-loop emission",
            "spread, controlled emission",
            "oracle",
            "blind → oracle (controlled)",
            "exact localization (open-loop / controlled)",
        ],
        rows,
    );
    if let (Some(sampled), Some(mean_field)) = (c.predicted_sampled, c.predicted_mean_field) {
        s += &format!(
            "\nThe mean field's prediction for `spread` (controlled emission): {} for {} robots \
             drawn around its occupancy, {} for the occupancy itself (infinitely many \
             robots); measured {}.\n",
            f(sampled),
            c.robots,
            f(mean_field),
            c.robots_controlled.cell()
        );
    }
    s
}

/// One row per seed and the mean ± sd row: blind, the robots with each emission, the
/// oracle, `relative` (the robots against the references) and the robots' localization.
fn seed_rows(
    c: &ControlComparison,
    relative: impl Fn(&SeedRow) -> String,
    relative_of_means: String,
) -> Vec<Vec<String>> {
    let f = |v: f64| format!("{v:.3}");
    let mut rows: Vec<Vec<String>> = c
        .seeds
        .iter()
        .map(|r| {
            vec![
                r.seed.to_string(),
                f(r.blind),
                f(r.robots_open_loop),
                f(r.robots_controlled),
                f(r.oracle),
                relative(r),
                format!("{:.3} / {:.3}", r.exact_open_loop, r.exact_controlled),
            ]
        })
        .collect();
    rows.push(vec![
        "mean ± sd".into(),
        c.blind.cell(),
        c.robots_open_loop.cell(),
        c.robots_controlled.cell(),
        c.oracle.cell(),
        relative_of_means,
        String::new(),
    ]);
    rows
}
