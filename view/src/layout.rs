//! The run as the page draws it: every cell as a polygon to scale, and what does not change
//! during the run.

use serde::Serialize;
use swarm_config::{Geometry, Motion, Scenario};

/// Gap between two rectangle cells drawn side by side, as a fraction of the widest cell.
const GAP: f64 = 0.06;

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
    /// `[x0, y0, x1, y1]` around every cell.
    pub bounds: [f64; 4],
    /// Robot `i`'s target cell, in a run with control.
    pub targets: Option<Vec<u16>>,
    /// Robot disc radius, m (walk worlds draw the discs to scale).
    pub radius: f64,
}

impl Layout {
    /// The layout of `scenario` run with `seed`, for a `mode` page.
    pub fn of(scenario: &Scenario, seed: u64, mode: &str) -> Self {
        let cells = cell_polygons(&scenario.geometry);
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
            walk: matches!(scenario.motion, Motion::Walk(_)),
            ring: scenario.model.ring,
            cells,
            bounds,
            targets: scenario.model.control.as_ref().map(|c| c.targets.clone()),
            radius: scenario.model.radius,
        }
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
        assert!((width(&layout.cells[4]) - 0.09).abs() < 1e-12);
        assert!(!layout.walk);
        let track = Scenario::load_uncalibrated("track4", Overrides::default()).unwrap();
        let layout = Layout::of(&track, 1, "replay");
        assert_eq!(layout.cells.len(), 4);
        assert!(layout.walk);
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
