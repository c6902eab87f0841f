//! The run as the page draws it: every cell as a polygon to scale, and what does not change
//! during the run.

use serde::Serialize;
use swarm_config::{Geometry, Motion, Scenario};

/// Gap between two rectangle cells drawn side by side, as a fraction of the widest cell.
const GAP: f64 = 0.06;

/// Width over height of the box a jump world's rectangles are reshaped into: the page's
/// world canvas, 868 × 488 px inside its margins.
const PAGE_ASPECT: f64 = 868.0 / 488.0;

/// How the cells' polygons relate to the world's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Drawn {
    /// Shapes and sizes as the world has them (walk worlds: positions are drawn in them).
    ToScale,
    /// Areas as the world has them, shapes stretched to fill the page (jump worlds, which
    /// simulate only each robot's cell: a strip of cells 100 times longer than wide would
    /// leave the page a line).
    AreasToScale,
}

/// What the page needs once: the cells, the swarm, the run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Layout {
    /// Scenario name.
    pub scenario: String,
    /// `"live"` or `"replay"`.
    pub mode: String,
    /// Robots in the swarm.
    pub robots: usize,
    /// Ticks of the run.
    pub ticks: u32,
    /// Seed of the world.
    pub seed: u64,
    /// Whether the robots walk (their positions are drawn) or jump (dots inside their cell).
    pub walk: bool,
    /// Whether cell `M-1` neighbours cell 0 (errors wrap).
    pub ring: bool,
    /// Every cell as a polygon `[[x, y], ...]` in metres, y up.
    pub cells: Vec<Vec<[f64; 2]>>,
    /// Whether `cells` are the world's shapes or only its areas.
    pub drawn: Drawn,
    /// `[x0, y0, x1, y1]` around every cell.
    pub bounds: [f64; 4],
    /// Robot `i`'s target cell, in a run of the home task.
    pub targets: Option<Vec<u16>>,
    /// The target occupancy, in a run of the spread task.
    pub target_occupancy: Option<Vec<f64>>,
    /// Robot disc radius, m (walk worlds draw the discs to scale).
    pub radius: f64,
    /// The robots of each robots' host of the run (`A..B`), by share: a live page may cut
    /// a host's link.
    pub hosts: Vec<String>,
    /// Faults injected from the live page, for the timeline (a replay's, from its
    /// report; a live page learns them from its event stream).
    pub injected: Vec<Mark>,
}

/// A mark on the page's timeline: what happened at which tick.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mark {
    /// The last complete tick when it happened.
    pub tick: u32,
    /// In words.
    pub what: String,
}

impl Layout {
    /// The layout of `scenario` run with `seed`, for a `mode` page.
    pub fn of(scenario: &Scenario, seed: u64, mode: &str) -> Self {
        let walk = matches!(scenario.motion, Motion::Walk(_));
        let (geometry, drawn) = match &scenario.geometry {
            Geometry::Rectangles { widths, length } if !walk => {
                (fill_page(widths, *length), Drawn::AreasToScale)
            }
            geometry => (geometry.clone(), Drawn::ToScale),
        };
        let cells = cell_polygons(&geometry);
        let mut bounds = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for [x, y] in cells.iter().flatten() {
            bounds = [
                bounds[0].min(*x),
                bounds[1].min(*y),
                bounds[2].max(*x),
                bounds[3].max(*y),
            ];
        }
        Self {
            scenario: scenario.name.clone(),
            mode: mode.to_string(),
            robots: scenario.model.robots,
            ticks: scenario.ticks,
            seed,
            walk,
            ring: scenario.model.ring,
            cells,
            drawn,
            bounds,
            targets: scenario
                .model
                .control
                .as_ref()
                .and_then(|c| c.home_targets())
                .map(<[u16]>::to_vec),
            target_occupancy: scenario
                .model
                .control
                .as_ref()
                .and_then(|c| c.spread.as_ref())
                .map(|t| t.target.clone()),
            radius: scenario.model.radius,
            hosts: Vec::new(),
            injected: Vec::new(),
        }
    }
}

/// Rectangles of the same areas as `widths` × `length`, side by side, stretched so that
/// the row (gaps included) has the page's aspect.
fn fill_page(widths: &[f64], length: f64) -> Geometry {
    let widest = widths.iter().copied().fold(0.0, f64::max);
    let row = widths.iter().sum::<f64>() + GAP * widest * (widths.len().max(1) - 1) as f64;
    let stretch = (PAGE_ASPECT * length / row).sqrt();
    Geometry::Rectangles {
        widths: widths.iter().map(|w| w * stretch).collect(),
        length: length / stretch,
    }
}

/// Rectangles side by side in cell order (their true sizes, a small gap between); the loop
/// track's four sides as the trapezoids its corner diagonals cut.
fn cell_polygons(geometry: &Geometry) -> Vec<Vec<[f64; 2]>> {
    match geometry {
        Geometry::Rectangles { widths, length } => {
            let gap = GAP * widths.iter().copied().fold(0.0, f64::max);
            let mut x = 0.0;
            widths
                .iter()
                .map(|w| {
                    let cell = vec![[x, 0.0], [x + w, 0.0], [x + w, *length], [x, *length]];
                    x += w + gap;
                    cell
                })
                .collect()
        }
        Geometry::LoopTrack(track) => {
            let [b, r, t, l] = track.widths;
            let (w, h) = (track.width, track.height);
            vec![
                vec![[0.0, 0.0], [w, 0.0], [w - r, b], [l, b]],
                vec![[w, 0.0], [w, h], [w - r, h - t], [w - r, b]],
                vec![[w, h], [0.0, h], [l, h - t], [w - r, h - t]],
                vec![[0.0, h], [0.0, 0.0], [l, b], [l, h - t]],
            ]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::Overrides;

    #[test]
    fn ring10_is_ten_rectangles_of_the_papers_widths_and_track4_four_sides() {
        let ring = Scenario::load("ring10", Overrides::default()).unwrap();
        let layout = Layout::of(&ring, 1, "live");
        assert_eq!(layout.cells.len(), 10);
        let width = |c: &Vec<[f64; 2]>| c[1][0] - c[0][0];
        assert!(!layout.walk);
        assert_eq!(layout.drawn, Drawn::AreasToScale);
        // Stretched to the page's aspect, every cell keeps its area.
        let [x0, y0, x1, y1] = layout.bounds;
        assert!(((x1 - x0) / (y1 - y0) - PAGE_ASPECT).abs() < 1e-9);
        let Geometry::Rectangles { widths, length } = &ring.geometry else {
            panic!("ring10 is rectangles")
        };
        assert!((widths[4] - 0.09).abs() < 1e-12);
        for (cell, w) in layout.cells.iter().zip(widths) {
            let area = width(cell) * (cell[2][1] - cell[1][1]);
            assert!(
                (area - w * length).abs() < 1e-12,
                "{area} vs {}",
                w * length
            );
        }
        let track = Scenario::load_uncalibrated("track4", Overrides::default()).unwrap();
        let layout = Layout::of(&track, 1, "replay");
        assert_eq!(layout.cells.len(), 4);
        assert!(layout.walk);
        assert_eq!(layout.drawn, Drawn::ToScale);
        // The four sides tile the arena minus the block: their areas are the model's.
        for (cell, area) in layout.cells.iter().zip(&track.model.areas) {
            let shoelace: f64 = (0..cell.len())
                .map(|i| {
                    let (a, b) = (cell[i], cell[(i + 1) % cell.len()]);
                    a[0] * b[1] - b[0] * a[1]
                })
                .sum::<f64>()
                .abs()
                / 2.0;
            assert!((shoelace - area).abs() < 1e-9, "{shoelace} vs {area}");
        }
    }
}
