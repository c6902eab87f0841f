//! Figures as SVG and PNG. The PNG backend draws text with the DejaVu Sans font compiled
//! into the binary, so no system font (or fontconfig) is needed.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

type PlotResult = Result<(), String>;

const SIZE: (u32, u32) = (960, 540);

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

/// A figure that can be drawn on any plotters backend.
trait Chart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static;
}

/// Draws `chart` once as `<stem>.svg` and once as `<stem>.png`; returns both paths.
fn render(dir: &Path, stem: &str, chart: &impl Chart) -> Result<Vec<PathBuf>, String> {
    register_font();
    let svg = dir.join(format!("{stem}.svg"));
    let png = dir.join(format!("{stem}.png"));
    {
        let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        chart.draw(&root)?;
        root.present()
            .map_err(|err| format!("{}: {err}", svg.display()))?;
    }
    {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        chart.draw(&root)?;
        root.present()
            .map_err(|err| format!("{}: {err}", png.display()))?;
    }
    Ok(vec![svg, png])
}

/// Generic over the backend: one chart function serves SVG and PNG.
macro_rules! chart_fn {
    ($name:ident, $data:ty, |$root:ident, $d:ident| $body:block) => {
        struct $name<'a>(&'a $data);
        impl Chart for $name<'_> {
            fn draw<DB: DrawingBackend>(&self, $root: &DrawingArea<DB, Shift>) -> PlotResult
            where
                DB::ErrorType: 'static,
            {
                let $d = self.0;
                $body
            }
        }
    };
}

fn e<E: std::fmt::Display>(err: E) -> String {
    err.to_string()
}

/// What the per-run figures show.
#[derive(Debug, Clone, Default)]
pub struct RunSeries {
    /// Title over every figure.
    pub title: String,
    /// Number of cells.
    pub cells: usize,
    /// The robot followed in the single-robot figures.
    pub robot: u32,
    /// Tick numbers.
    pub ticks: Vec<u32>,
    /// The plotted robot's true cell per tick.
    pub true_cell: Vec<Option<u16>>,
    /// Its estimate per tick.
    pub estimate: Vec<Option<u16>>,
    /// Its posterior entropy per tick.
    pub entropy: Vec<Option<f64>>,
    /// Mean entropy over all robots per tick.
    pub mean_entropy: Vec<f64>,
    /// `ln M`.
    pub max_entropy: f64,
    /// `(error, count)` sorted by error.
    pub errors: Vec<(i64, u64)>,
}

chart_fn!(CellsChart, RunSeries, |root, d| {
    let last = d.ticks.last().copied().unwrap_or(1).max(1);
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("{}: true and estimated cell of robot {}", d.title, d.robot),
            ("sans-serif", 24),
        )
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(52)
        .build_cartesian_2d(0u32..last + 1, -0.5f64..(d.cells as f64 - 0.5))
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("tick")
        .y_desc("cell")
        .y_labels(d.cells.min(20))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    let points = |v: &[Option<u16>]| -> Vec<(u32, f64)> {
        d.ticks
            .iter()
            .zip(v)
            .filter_map(|(t, c)| c.map(|c| (*t, f64::from(c))))
            .collect()
    };
    chart
        .draw_series(LineSeries::new(points(&d.true_cell), BLUE.stroke_width(2)))
        .map_err(e)?
        .label("true cell")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series(
            points(&d.estimate)
                .into_iter()
                .map(|p| Circle::new(p, 2, RED.filled())),
        )
        .map_err(e)?
        .label("estimate (PMAP)")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, RED.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .draw()
        .map_err(e)
});

chart_fn!(EntropyChart, RunSeries, |root, d| {
    let last = d.ticks.last().copied().unwrap_or(1).max(1);
    let top = d.max_entropy * 1.05 + 1e-9;
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("{}: posterior entropy", d.title),
            ("sans-serif", 24),
        )
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(0u32..last + 1, 0f64..top)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("tick")
        .y_desc("entropy (nats)")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    let robot: Vec<(u32, f64)> = d
        .ticks
        .iter()
        .zip(&d.entropy)
        .filter_map(|(t, h)| h.map(|h| (*t, h)))
        .collect();
    chart
        .draw_series(LineSeries::new(robot, RED.stroke_width(1)))
        .map_err(e)?
        .label(format!("robot {}", d.robot))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    let mean: Vec<(u32, f64)> = d
        .ticks
        .iter()
        .zip(&d.mean_entropy)
        .filter(|(_, h)| h.is_finite())
        .map(|(t, h)| (*t, *h))
        .collect();
    chart
        .draw_series(LineSeries::new(mean, BLUE.stroke_width(2)))
        .map_err(e)?
        .label("mean over robots")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series(LineSeries::new(
            [(0, d.max_entropy), (last + 1, d.max_entropy)],
            BLACK.mix(0.5),
        ))
        .map_err(e)?
        .label("ln M (knows nothing)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.5)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .draw()
        .map_err(e)
});

chart_fn!(ErrorChart, RunSeries, |root, d| {
    let total: u64 = d.errors.iter().map(|(_, c)| c).sum::<u64>().max(1);
    let lo = d.errors.first().map_or(-1, |(k, _)| *k).min(-1);
    let hi = d.errors.last().map_or(1, |(k, _)| *k).max(1);
    let peak = d
        .errors
        .iter()
        .map(|(_, c)| *c as f64 / total as f64)
        .fold(0.0, f64::max);
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("{}: localization error (estimate - truth)", d.title),
            ("sans-serif", 24),
        )
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d((lo..hi).into_segmented(), 0f64..(peak * 1.15).max(0.05))
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("error (cells)")
        .y_desc("fraction of estimates")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    chart
        .draw_series(
            Histogram::vertical(&chart)
                .style(BLUE.mix(0.7).filled())
                .margin(4)
                .data(d.errors.iter().map(|(k, c)| (*k, *c as f64 / total as f64))),
        )
        .map_err(e)?;
    Ok(())
});

/// Writes `cells`, `entropy` and `errors` figures (SVG and PNG) into `dir`.
pub fn write_run_plots(dir: &Path, series: &RunSeries) -> Result<Vec<PathBuf>, String> {
    let mut files = render(dir, "cells", &CellsChart(series))?;
    files.extend(render(dir, "entropy", &EntropyChart(series))?);
    files.extend(render(dir, "errors", &ErrorChart(series))?);
    Ok(files)
}

/// One row of the Fig. 3 comparison.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct CollideRow {
    /// Robots dropped.
    pub robots: usize,
    /// Monte Carlo collision rate.
    pub monte_carlo: f64,
    /// The Poisson model's rate.
    pub poisson: f64,
}

chart_fn!(CollideChart, [CollideRow], |root, d| {
    let max_n = d.iter().map(|r| r.robots).max().unwrap_or(1) as f64;
    let top = d
        .iter()
        .map(|r| r.monte_carlo.max(r.poisson))
        .fold(0.0, f64::max)
        * 1.1;
    let mut chart = ChartBuilder::on(root)
        .caption(
            "Collision probability: Monte Carlo vs Poisson model",
            ("sans-serif", 24),
        )
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(0f64..max_n * 1.05, 0f64..top.max(1e-3))
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("robots N")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_desc("collision probability")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    let pts = |f: fn(&CollideRow) -> f64| -> Vec<(f64, f64)> {
        d.iter().map(|r| (r.robots as f64, f(r))).collect()
    };
    chart
        .draw_series(LineSeries::new(pts(|r| r.poisson), BLUE.stroke_width(2)))
        .map_err(e)?
        .label("Poisson model")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series(
            pts(|r| r.monte_carlo)
                .into_iter()
                .map(|p| Cross::new(p, 5, RED.stroke_width(2))),
        )
        .map_err(e)?
        .label("Monte Carlo")
        .legend(|(x, y)| Cross::new((x + 10, y), 5, RED.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .draw()
        .map_err(e)
});

/// Writes the Fig. 3 figure (`collide.svg`, `collide.png`) into `dir`.
pub fn write_collide_plot(dir: &Path, rows: &[CollideRow]) -> Result<Vec<PathBuf>, String> {
    render(dir, "collide", &CollideChart(rows))
}

/// Several named series of `(x, y)` points on a log-scale y axis.
struct LineChart<'a> {
    title: &'a str,
    x_desc: &'a str,
    y_desc: &'a str,
    lines: &'a [(String, Vec<(f64, f64)>)],
}

impl Chart for LineChart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        let points = self.lines.iter().flat_map(|(_, p)| p.iter());
        let (mut x_max, mut y_min, mut y_max) = (1.0f64, f64::INFINITY, 1.0f64);
        for &(x, y) in points {
            x_max = x_max.max(x);
            y_min = y_min.min(y);
            y_max = y_max.max(y);
        }
        let y_min = if y_min.is_finite() {
            (y_min / 2.0).max(1.0)
        } else {
            1.0
        };
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, ("sans-serif", 24))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(0f64..x_max * 1.05, (y_min..y_max * 30.0).log_scale())
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(self.x_desc)
            .y_desc(self.y_desc)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        for (i, (label, pts)) in self.lines.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))
                .map_err(e)?
                .label(label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(pts.iter().map(|p| Circle::new(*p, 3, color.filled())))
                .map_err(e)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(e)
    }
}

/// Writes `<stem>.svg` and `<stem>.png`: one line per named series, log-scale y.
pub fn write_line_plot(
    dir: &Path,
    stem: &str,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    lines: &[(String, Vec<(f64, f64)>)],
) -> Result<(), String> {
    render(
        dir,
        stem,
        &LineChart {
            title,
            x_desc,
            y_desc,
            lines,
        },
    )
    .map(|_| ())
}

struct ReliabilityChart<'a> {
    title: &'a str,
    stats: &'a crate::calibration::CalibrationStats,
}

impl Chart for ReliabilityChart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!(
                    "{}: reliability of the posterior (ECE {:.3})",
                    self.title, self.stats.expected_calibration_error
                ),
                ("sans-serif", 24),
            )
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..1f64, 0f64..1f64)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("probability the robot gave its estimate")
            .y_desc("fraction of estimates that were right")
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new([(0.0, 0.0), (1.0, 1.0)], BLACK.mix(0.5)))
            .map_err(e)?
            .label("perfectly calibrated")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.5)));
        let used: Vec<_> = self.stats.bins.iter().filter(|b| b.count > 0).collect();
        chart
            .draw_series(used.iter().map(|b| {
                Rectangle::new(
                    [(b.lower + 0.01, 0.0), (b.upper - 0.01, b.accuracy)],
                    BLUE.mix(0.5).filled(),
                )
            }))
            .map_err(e)?
            .label("accuracy per confidence bin")
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], BLUE.mix(0.5).filled()));
        chart
            .draw_series(
                used.iter()
                    .map(|b| Circle::new((b.mean_confidence, b.accuracy), 4, RED.filled())),
            )
            .map_err(e)?
            .label("(mean confidence, accuracy)")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, RED.filled()));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .draw()
            .map_err(e)
    }
}

/// Writes the reliability diagram (`reliability.svg`, `reliability.png`) into `dir`.
pub fn write_reliability_plot(
    dir: &Path,
    title: &str,
    stats: &crate::calibration::CalibrationStats,
) -> Result<(), String> {
    render(dir, "reliability", &ReliabilityChart { title, stats }).map(|_| ())
}

struct LagChart<'a> {
    title: &'a str,
    lagged: &'a [(f64, f64, f64)],
    levels: &'a [(String, f64)],
}

impl Chart for LagChart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        let max_lag = self.lagged.iter().map(|p| p.0).fold(1.0f64, f64::max);
        let top = self
            .lagged
            .iter()
            .map(|p| p.1 + p.2)
            .chain(self.levels.iter().map(|l| l.1))
            .fold(0.1f64, f64::max);
        let y_max = (top * 1.15).min(1.0);
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.5f64..max_lag + 0.5, 0f64..y_max)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("lag L in ticks (0 = forward filter)")
            .y_desc("fraction of estimates exactly right")
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        let palette = [RED, RGBColor(0, 140, 0), RGBColor(100, 100, 100), MAGENTA];
        for (i, (name, level)) in self.levels.iter().enumerate() {
            let color = palette[i % palette.len()];
            chart
                .draw_series(DashedLineSeries::new(
                    [(-0.5, *level), (max_lag + 0.5, *level)],
                    8,
                    5,
                    color.stroke_width(2),
                ))
                .map_err(e)?
                .label(format!("{name}: {level:.3}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
        chart
            .draw_series(LineSeries::new(
                self.lagged.iter().map(|p| (p.0, p.1)),
                BLUE.stroke_width(2),
            ))
            .map_err(e)?
            .label("forward / fixed-lag:L, mean ± sd over seeds")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(self.lagged.iter().map(|p| {
                PathElement::new(
                    vec![(p.0, p.1 - p.2), (p.0, p.1 + p.2)],
                    BLUE.stroke_width(2),
                )
            }))
            .map_err(e)?;
        chart
            .draw_series(
                self.lagged
                    .iter()
                    .map(|p| Circle::new((p.0, p.1), 4, BLUE.filled())),
            )
            .map_err(e)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(e)
    }
}

/// Writes `accuracy-vs-lag.svg` and `.png` into `dir`: exact accuracy `(lag, mean, sd)` of
/// the forward (lag 0) and fixed-lag estimators, with each named level (the smoother
/// bound, baselines, other estimators) as a dashed line.
pub fn write_lag_plot(
    dir: &Path,
    title: &str,
    lagged: &[(f64, f64, f64)],
    levels: &[(String, f64)],
) -> Result<(), String> {
    render(
        dir,
        "accuracy-vs-lag",
        &LagChart {
            title,
            lagged,
            levels,
        },
    )
    .map(|_| ())
}

/// Fractions (0 to 1) against the tick, one named line each.
struct FractionChart<'a> {
    title: &'a str,
    y_desc: &'a str,
    lines: &'a [(String, Vec<f64>)],
}

impl Chart for FractionChart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        let ticks = self
            .lines
            .iter()
            .map(|(_, v)| v.len())
            .max()
            .unwrap_or(1)
            .max(1);
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, ("sans-serif", 24))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(1f64..ticks as f64, 0f64..1.05f64)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("tick")
            .y_desc(self.y_desc)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.1}"))
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        for (i, (label, values)) in self.lines.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            let points = values
                .iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .map(|(k, v)| (k as f64 + 1.0, *v));
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(2)))
                .map_err(e)?
                .label(label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::MiddleRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .draw()
            .map_err(e)
    }
}

/// Writes `<stem>.svg` and `<stem>.png`: fractions per tick, one line per named series
/// (robots at their target under each controller).
pub fn write_fraction_plot(
    dir: &Path,
    stem: &str,
    title: &str,
    y_desc: &str,
    lines: &[(String, Vec<f64>)],
) -> Result<Vec<PathBuf>, String> {
    render(
        dir,
        stem,
        &FractionChart {
            title,
            y_desc,
            lines,
        },
    )
}

/// The file stem of a controlled run's figure of robots at their target.
pub const AT_TARGET_PLOT: &str = "at_target";

/// Writes `at_target.svg` and `.png` of a controlled run: this run and its references.
pub fn write_at_target_plot(
    dir: &Path,
    title: &str,
    control: &crate::control::ControlReport,
) -> Result<Vec<PathBuf>, String> {
    let lines: Vec<(String, Vec<f64>)> = std::iter::once(&control.run)
        .chain(&control.references)
        .map(|s| (s.controller.to_string(), s.at_target.clone()))
        .collect();
    write_fraction_plot(
        dir,
        AT_TARGET_PLOT,
        &format!("{title}: robots at their target"),
        "fraction of robots at their target",
        &lines,
    )
}
