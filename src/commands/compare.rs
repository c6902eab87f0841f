//! `swarm compare`: the estimators side by side on the same worlds. Every seed's world is
//! run once per estimator in this process (the same code as `swarm run --in-process`), then
//! once more with robot processes per estimator to show the traces are identical. A second
//! sweep does the same for sensor noise, with the robots told the true noise and told none.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use swarm_config::{Estimator, Motion, Overrides, Scenario};
use swarm_monitor::Report;

use crate::cli::CompareArgs;
use crate::error::{Error, Result};
use crate::run::inprocess::simulate;

/// Mean and spread of one metric over the seeds.
#[derive(Debug, Clone, Serialize)]
pub struct Spread {
    pub mean: f64,
    /// Sample standard deviation over seeds (0 for a single seed).
    pub sd: f64,
    pub min: f64,
    pub max: f64,
    pub per_seed: Vec<f64>,
}

impl Spread {
    pub(crate) fn of(values: Vec<f64>) -> Self {
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = if values.len() > 1 {
            values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
        } else {
            0.0
        };
        Self {
            mean,
            sd: var.sqrt(),
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            per_seed: values,
        }
    }

    pub(crate) fn cell(&self) -> String {
        format!("{:.3} ± {:.3}", self.mean, self.sd)
    }
}

/// The four numbers the tables show, over the seeds.
#[derive(Debug, Clone, Serialize)]
pub struct Metrics {
    pub exact: Spread,
    pub within_one: Spread,
    /// Mean posterior entropy over robots and ticks, nats.
    pub mean_entropy: Spread,
    pub calibration_error: Spread,
    /// The offline smoother's exact accuracy on the same ticks as this estimator.
    pub smoother_exact: Spread,
    /// Estimates scored per seed (a lag of L leaves the last L ticks unscored).
    pub scored: u64,
}

impl Metrics {
    fn of(reports: &[Report]) -> Self {
        let pick = |f: &dyn Fn(&Report) -> f64| Spread::of(reports.iter().map(f).collect());
        Self {
            exact: pick(&|r| r.accuracy.exact),
            within_one: pick(&|r| r.accuracy.within_one),
            mean_entropy: pick(&|r| mean_entropy(r)),
            calibration_error: pick(&|r| r.calibration.expected_calibration_error),
            smoother_exact: pick(&|r| r.baselines.smoother_exact),
            scored: reports.first().map_or(0, |r| r.accuracy.scored),
        }
    }
}

fn mean_entropy(r: &Report) -> f64 {
    let finite: Vec<f64> = r
        .entropy
        .mean_per_tick
        .iter()
        .copied()
        .filter(|h| h.is_finite())
        .collect();
    finite.iter().sum::<f64>() / finite.len().max(1) as f64
}

#[derive(Debug, Clone, Serialize)]
pub struct EstimatorRow {
    pub estimator: String,
    pub lag: u32,
    #[serde(flatten)]
    pub metrics: Metrics,
}

#[derive(Debug, Clone, Serialize)]
pub struct Bounds {
    /// Offline forward-backward smoother over each robot's whole bit sequence.
    pub smoother_exact: Spread,
    pub smoother_within_one: Spread,
    /// `argmax P^(k-1) mu_bar`, no bits at all.
    pub prediction_only_exact: Spread,
    pub uniform_exact: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct NoiseRow {
    pub miss: f64,
    pub false_alarm: f64,
    /// Whether the robots' emission model included the noise.
    pub robots_told: bool,
    #[serde(flatten)]
    pub metrics: Metrics,
}

#[derive(Debug, Clone, Serialize)]
pub struct ProcessCheck {
    pub estimator: String,
    pub seed: u64,
    /// The multi-process trace equals the in-process one byte for byte.
    pub identical: bool,
    pub trace_bytes: usize,
    pub robot_processes: u64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub scenario: String,
    pub robots: usize,
    pub ticks: u32,
    pub seeds: Vec<u64>,
    pub estimators: Vec<EstimatorRow>,
    pub bounds: Bounds,
    /// Estimator of the noise sweep.
    pub noise_estimator: String,
    pub noise: Vec<NoiseRow>,
    pub multi_process: Vec<ProcessCheck>,
    /// Estimators left out, and why.
    pub skipped: Vec<String>,
}

/// What the command line asked for, checked before anything runs or is written.
struct Plan {
    base: Overrides,
    scenario: String,
    seeds: Vec<u64>,
    estimators: Vec<Estimator>,
    noise: Vec<f64>,
    skipped: Vec<String>,
    out: PathBuf,
}

fn plan(args: &CompareArgs) -> Result<Plan, String> {
    let seeds = crate::cli::parse_values(&args.seeds)
        .map_err(|e| format!("--seeds {}: {e}", args.seeds))?;
    let mut estimators = Vec::new();
    for word in args.estimators.split(',') {
        let e: Estimator = word
            .trim()
            .parse()
            .map_err(|e| format!("--estimators {}: {e}", args.estimators))?;
        if !estimators.contains(&e) {
            estimators.push(e);
        }
    }
    let mut noise = Vec::new();
    for word in args.noise.split(',').filter(|w| !w.trim().is_empty()) {
        let v: f64 = word
            .trim()
            .parse()
            .map_err(|_| format!("--noise {}: `{word}` is not a number", args.noise))?;
        if !(0.0..0.5).contains(&v) {
            return Err(format!(
                "--noise {}: {v} is not a probability in [0, 0.5)",
                args.noise
            ));
        }
        noise.push(v);
    }
    let base = Overrides {
        robots: args.robots,
        ticks: args.ticks,
        ..Overrides::default()
    };
    let scenario = Scenario::load(&args.scenario, base).map_err(|e| e.to_string())?;
    let mut skipped = Vec::new();
    estimators.retain(|e| {
        let fits = match e {
            Estimator::CountAware => matches!(scenario.motion, Motion::Markov),
            _ => e.lag() < scenario.ticks,
        };
        if !fits {
            skipped.push(format!("{e}: not applicable to {}", scenario.name));
        }
        fits
    });
    if estimators.is_empty() {
        return Err(format!(
            "--estimators {}: none applies to {}",
            args.estimators, scenario.name
        ));
    }
    let out = out_dir(args, &scenario.name, seeds[0])?;
    Ok(Plan {
        base,
        scenario: args.scenario.clone(),
        seeds,
        estimators,
        noise,
        skipped,
        out,
    })
}

pub(crate) const COMPARE_JSON: &str = "compare.json";

/// `swarm compare` of robots that only localize: by estimator. (Robots that act are
/// compared by controller, `super::compare_control`; `super::compare` chooses.)
pub fn run(args: CompareArgs) -> Result<()> {
    let plan = plan(&args).map_err(Error::BadInput)?;
    let result = compare(&plan, &args).map(|c| {
        let identical = c.multi_process.iter().all(|p| p.identical);
        (markdown(&c), identical)
    });
    conclude(result, &plan.out, args.quiet)
}

/// The output directory of a comparison: `--out`, or `runs/compare-<scenario>-...`; one
/// that holds an earlier comparison is refused.
pub(crate) fn out_dir(
    args: &CompareArgs,
    scenario: &str,
    first_seed: u64,
) -> Result<PathBuf, String> {
    let out = args.out.clone().unwrap_or_else(|| {
        crate::output::default_out_dir(&format!("compare-{scenario}"), first_seed)
    });
    if out.join(COMPARE_JSON).exists() {
        return Err(format!(
            "--out {}: holds an earlier comparison ({COMPARE_JSON}); choose another directory",
            out.display()
        ));
    }
    crate::output::check_out_dir(&out)?;
    Ok(out)
}

/// Prints a comparison's tables (`markdown`) unless `quiet`; exit 1 if a multi-process
/// trace was not the in-process one (`identical` false) or the comparison failed.
pub(crate) fn conclude(
    result: Result<(String, bool), String>,
    out: &Path,
    quiet: bool,
) -> Result<()> {
    let (tables, identical) = result.map_err(Error::failed)?;
    if !quiet {
        say!("{}", tables.trim_end());
        say!("wrote {}", out.display());
    }
    if !identical {
        return Err(Error::failed(
            "a multi-process trace differs from the in-process one",
        ));
    }
    Ok(())
}

fn load(plan: &Plan, overrides: Overrides) -> Result<Scenario, String> {
    crate::run::plan::load_scenario(&plan.scenario, overrides)
}

fn compare(plan: &Plan, args: &CompareArgs) -> Result<Comparison, String> {
    let seeds = &plan.seeds;
    let noise_cases = plan.noise.len() * plan.noise.len() * 2;
    let processes = if args.no_multi_process {
        0
    } else {
        plan.estimators.len()
    };
    let total = (plan.estimators.len() + noise_cases) * seeds.len() + processes;
    let bar = progress_bar(args.quiet, total);

    let sweep = |overrides: Overrides, label: String| -> Result<Vec<Report>, String> {
        bar.set_message(label);
        let scenario = load(plan, overrides)?;
        seeds
            .iter()
            .map(|&seed| {
                let (report, _) = simulate::<std::io::Sink>(&scenario, seed, None, &|| false)
                    .map_err(|e| e.to_string())?;
                bar.inc(1);
                Ok(report)
            })
            .collect()
    };

    let mut estimators = Vec::new();
    let mut forward_reports = None;
    for &estimator in &plan.estimators {
        let reports = sweep(
            Overrides {
                estimator: Some(estimator),
                ..plan.base
            },
            estimator.to_string(),
        )?;
        estimators.push(EstimatorRow {
            estimator: estimator.to_string(),
            lag: estimator.lag(),
            metrics: Metrics::of(&reports),
        });
        if forward_reports.is_none() || estimator == Estimator::Forward {
            forward_reports = Some(reports);
        }
    }
    let reference = forward_reports.expect("at least one estimator");
    let spread = |f: &dyn Fn(&Report) -> f64| Spread::of(reference.iter().map(f).collect());
    let bounds = Bounds {
        smoother_exact: spread(&|r| r.baselines.smoother_exact),
        smoother_within_one: spread(&|r| r.baselines.smoother_within_one),
        prediction_only_exact: spread(&|r| r.baselines.prediction_only_exact),
        uniform_exact: reference[0].baselines.uniform_exact,
    };

    let noise = noise_rows(plan, &sweep)?;
    std::fs::create_dir_all(&plan.out).map_err(|e| format!("{}: {e}", plan.out.display()))?;
    let mut multi_process = Vec::new();
    if !args.no_multi_process {
        for &estimator in &plan.estimators {
            bar.set_message(format!("{estimator} multi-process"));
            multi_process.push(check_processes(plan, estimator, seeds[0])?);
            bar.inc(1);
        }
    }
    bar.finish_and_clear();

    let scenario = load(plan, plan.base)?;
    let comparison = Comparison {
        scenario: scenario.name.clone(),
        robots: scenario.model.robots,
        ticks: scenario.ticks,
        seeds: seeds.clone(),
        estimators,
        bounds,
        noise_estimator: Estimator::Forward.to_string(),
        noise,
        multi_process,
        skipped: plan.skipped.clone(),
    };
    write_outputs(&plan.out, &comparison)?;
    Ok(comparison)
}

/// A progress bar of `total` runs on stderr (hidden with `--quiet` or off a terminal).
pub(crate) fn progress_bar(quiet: bool, total: usize) -> ProgressBar {
    let bar = if quiet || !std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::hidden())
    } else {
        ProgressBar::new(total as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{msg:<28} [{bar:40}] {pos}/{len} runs  eta {eta}")
            .expect("valid template"),
    );
    bar
}

/// The forward filter under every pair of miss and false-alarm rates of the plan, with the
/// robots told the noise and not; `sweep` runs one setting over every seed.
fn noise_rows(
    plan: &Plan,
    sweep: &dyn Fn(Overrides, String) -> Result<Vec<Report>, String>,
) -> Result<Vec<NoiseRow>, String> {
    let mut noise = Vec::new();
    for &miss in &plan.noise {
        for &false_alarm in &plan.noise {
            for robots_told in [true, false] {
                let reports = sweep(
                    Overrides {
                        miss: Some(miss),
                        false_alarm: Some(false_alarm),
                        noise_unaware: !robots_told,
                        ..plan.base
                    },
                    format!(
                        "noise {miss}/{false_alarm} {}",
                        if robots_told { "told" } else { "untold" }
                    ),
                )?;
                noise.push(NoiseRow {
                    miss,
                    false_alarm,
                    robots_told,
                    metrics: Metrics::of(&reports),
                });
            }
        }
    }

    Ok(noise)
}

/// Runs `estimator` at `seed` with robot processes and compares its trace with the
/// in-process one.
fn check_processes(plan: &Plan, estimator: Estimator, seed: u64) -> Result<ProcessCheck, String> {
    let dir = plan
        .out
        .join("multi-process")
        .join(estimator.to_string().replace(':', "-"));
    let scenario = load(
        plan,
        Overrides {
            estimator: Some(estimator),
            ..plan.base
        },
    )?;
    let run = MultiProcessRun {
        scenario_arg: &plan.scenario,
        robots: plan.base.robots,
        ticks: plan.base.ticks,
        extra: &["--estimator".into(), estimator.to_string()],
        what: &estimator.to_string(),
    };
    let (identical, trace_bytes, report) = run.matches(&scenario, seed, &dir)?;
    Ok(ProcessCheck {
        estimator: estimator.to_string(),
        seed,
        identical,
        trace_bytes,
        robot_processes: report.robot_processes as u64,
    })
}

/// A `swarm run` with robot processes, to be checked against the same run in this process.
pub(crate) struct MultiProcessRun<'a> {
    /// `--scenario` as the user gave it.
    pub scenario_arg: &'a str,
    /// `--robots`, `--ticks` as the user gave them.
    pub robots: Option<u32>,
    pub ticks: Option<u32>,
    /// Further flags of the run.
    pub extra: &'a [String],
    /// What it is, for an error message.
    pub what: &'a str,
}

impl MultiProcessRun<'_> {
    /// Runs it at `seed` into `dir` and compares its trace with `scenario` simulated here:
    /// whether they are the same bytes, the trace's length, and the run's report.
    pub(crate) fn matches(
        &self,
        scenario: &Scenario,
        seed: u64,
        dir: &Path,
    ) -> Result<(bool, usize, Report), String> {
        let exe = std::env::current_exe().map_err(|e| e.to_string())?;
        let mut cmd = Command::new(exe);
        cmd.args(["run", "--quiet", "--scenario", self.scenario_arg])
            .args(["--seed", &seed.to_string()])
            .args(self.extra)
            .arg("--out")
            .arg(dir)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
        if let Some(n) = self.robots {
            cmd.args(["--robots", &n.to_string()]);
        }
        if let Some(k) = self.ticks {
            cmd.args(["--ticks", &k.to_string()]);
        }
        let output = cmd.output().map_err(|e| e.to_string())?;
        if !output.status.success() {
            let stderr = String::from_utf8_lossy(&output.stderr);
            return Err(format!(
                "multi-process run of {}: {}",
                self.what,
                stderr.lines().last().unwrap_or("failed")
            ));
        }
        let (_, agg) =
            simulate(scenario, seed, Some(Vec::new()), &|| false).map_err(|e| e.to_string())?;
        let expected = agg
            .into_trace()
            .map_err(|e| e.to_string())?
            .unwrap_or_default();
        let actual = std::fs::read(dir.join(crate::output::TRACE))
            .map_err(|e| format!("{}: {e}", dir.display()))?;
        let Some(swarm_monitor::ReportFile::Monitor(report)) = swarm_monitor::ReportFile::read(dir)
        else {
            return Err(format!("{}: no report of the monitor", dir.display()));
        };
        Ok((actual == expected, actual.len(), *report))
    }
}

fn write_outputs(dir: &Path, c: &Comparison) -> Result<(), String> {
    let io = |e: std::io::Error| format!("{}: {e}", dir.display());
    std::fs::write(
        dir.join("compare.md"),
        format!(
            "# {} over seeds {:?}\n\n{}",
            c.scenario,
            c.seeds,
            markdown(c)
        ),
    )
    .map_err(io)?;
    let lagged: Vec<(f64, f64, f64)> = c
        .estimators
        .iter()
        .filter(|r| r.estimator == "forward" || r.estimator.starts_with("fixed-lag"))
        .map(|r| (f64::from(r.lag), r.metrics.exact.mean, r.metrics.exact.sd))
        .collect();
    let mut levels = vec![
        (
            "offline smoother (bound)".to_string(),
            c.bounds.smoother_exact.mean,
        ),
        (
            "prediction only".to_string(),
            c.bounds.prediction_only_exact.mean,
        ),
        ("uniform guess".to_string(), c.bounds.uniform_exact),
    ];
    if let Some(r) = c.estimators.iter().find(|r| r.estimator == "count-aware") {
        levels.push(("count-aware".to_string(), r.metrics.exact.mean));
    }
    swarm_monitor::plots::write_lag_plot(
        dir,
        &format!(
            "{}: exact localization against lag ({} seeds)",
            c.scenario,
            c.seeds.len()
        ),
        &lagged,
        &levels,
    )?;
    // Written last and atomically: its presence means the rest is there.
    let json = serde_json::to_string_pretty(c).expect("comparison serialises") + "\n";
    crate::output::write_atomic(&dir.join(COMPARE_JSON), json.as_bytes()).map_err(io)
}

/// The table of the forward filter under sensor noise, as markdown.
fn noise_markdown(c: &Comparison) -> String {
    use crate::output::markdown_table;
    let mut s = format!(
        "\nSensor noise, {} estimator, robots told the true noise or none:\n\n",
        c.noise_estimator
    );
    s += &markdown_table(
        &[
            "miss",
            "false alarm",
            "robots told",
            "exact",
            "within one",
            "mean entropy (nats)",
            "calibration error",
        ],
        c.noise.iter().map(|r| {
            let m = &r.metrics;
            vec![
                r.miss.to_string(),
                r.false_alarm.to_string(),
                if r.robots_told { "yes" } else { "no" }.into(),
                m.exact.cell(),
                m.within_one.cell(),
                m.mean_entropy.cell(),
                m.calibration_error.cell(),
            ]
        }),
    );
    s
}

/// The tables, as markdown.
pub fn markdown(c: &Comparison) -> String {
    use crate::output::markdown_table;
    let mut s = format!(
        "Estimators, {} robots, {} ticks, mean ± sd over {} seeds:\n\n",
        c.robots,
        c.ticks,
        c.seeds.len()
    );
    let b = &c.bounds;
    let blank = String::new;
    let mut rows: Vec<Vec<String>> = c
        .estimators
        .iter()
        .map(|r| {
            let m = &r.metrics;
            vec![
                r.estimator.clone(),
                m.exact.cell(),
                m.within_one.cell(),
                m.mean_entropy.cell(),
                m.calibration_error.cell(),
                m.smoother_exact.cell(),
            ]
        })
        .collect();
    rows.push(vec![
        "offline smoother (bound), all ticks".into(),
        b.smoother_exact.cell(),
        b.smoother_within_one.cell(),
        blank(),
        blank(),
        blank(),
    ]);
    rows.push(vec![
        "prediction only".into(),
        b.prediction_only_exact.cell(),
        blank(),
        blank(),
        blank(),
        blank(),
    ]);
    rows.push(vec![
        "uniform guess".into(),
        format!("{:.3}", b.uniform_exact),
        blank(),
        blank(),
        blank(),
        blank(),
    ]);
    s += &markdown_table(
        &[
            "estimator",
            "exact",
            "within one",
            "mean entropy (nats)",
            "calibration error",
            "smoother on the same ticks",
        ],
        rows,
    );
    if !c.noise.is_empty() {
        s += &noise_markdown(c);
    }
    if let Some(first) = c.multi_process.first() {
        s += &format!(
            "\nMulti-process check (one robot process each, seed {}):\n\n",
            first.seed
        );
        s += &markdown_table(
            &[
                "estimator",
                "robot processes",
                "trace identical to in-process",
            ],
            c.multi_process.iter().map(|p| {
                vec![
                    p.estimator.clone(),
                    p.robot_processes.to_string(),
                    if p.identical { "yes" } else { "NO" }.into(),
                ]
            }),
        );
    }
    for note in &c.skipped {
        s += &format!("\nSkipped: {note}\n");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_reports_the_sample_standard_deviation() {
        let s = Spread::of(vec![1.0, 2.0, 3.0]);
        assert_eq!((s.mean, s.sd, s.min, s.max), (2.0, 1.0, 1.0, 3.0));
    }
}
