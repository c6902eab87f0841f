//! How walls cut a robot's collision disc: for a robot at `x` in a rectangular cell, the
//! share `c(x) = |B(x, 2r) ∩ D| / |D|` of the cell in which a second robot's centre would
//! touch it. Robots near a wall have fewer places to be hit from, which the paper's
//! mean-field model (`c = pi (2r)^2 / |D|` everywhere) ignores.

/// Points per axis of the grid of robot positions over which `c(x)` is averaged (midpoint
/// rule over the whole cell; even, so the grid is symmetric about the cell's centre).
pub const POSITIONS_PER_AXIS: usize = 48;

/// Strips per disc in [`disc_rectangle_overlap`] (midpoint rule in the angle).
const STRIPS: usize = 128;

/// Area of the disc of radius `radius` centred at `(cx, cy)` that lies inside the
/// rectangle `[0, width] x [0, height]`: `∫ |[cy - s(u), cy + s(u)] ∩ [0, height]| du`
/// over `u ∈ [cx - radius, cx + radius] ∩ [0, width]`, with `s(u) = sqrt(radius² - (u - cx)²)`.
/// Integrated in `u = cx + radius sin(theta)`, which removes the square-root edges.
pub fn disc_rectangle_overlap(cx: f64, cy: f64, radius: f64, width: f64, height: f64) -> f64 {
    let lo = (cx - radius).max(0.0);
    let hi = (cx + radius).min(width);
    if hi <= lo {
        return 0.0;
    }
    let angle = |u: f64| ((u - cx) / radius).clamp(-1.0, 1.0).asin();
    let (t0, t1) = (angle(lo), angle(hi));
    let dt = (t1 - t0) / STRIPS as f64;
    let mut area = 0.0;
    for k in 0..STRIPS {
        let t = t0 + (k as f64 + 0.5) * dt;
        let s = radius * t.cos();
        let chord = (cy + s).min(height) - (cy - s).max(0.0);
        area += chord.max(0.0) * radius * t.cos();
    }
    area * dt
}

/// `c(x)` over a `POSITIONS_PER_AXIS²` midpoint grid of a `width x height` cell, for a
/// contact distance `contact` (`2r`). The cell is symmetric about both of its centre lines,
/// so only the grid's lower-left quarter is returned; every value has equal weight, and
/// `E_x[f(c(x))]` is the plain mean of `f` over the returned values.
pub fn contact_shares(width: f64, height: f64, contact: f64) -> Vec<f64> {
    let n = POSITIONS_PER_AXIS;
    let area = width * height;
    let mut shares = Vec::with_capacity(n * n / 4);
    for i in 0..n / 2 {
        let x = (i as f64 + 0.5) * width / n as f64;
        for j in 0..n / 2 {
            let y = (j as f64 + 0.5) * height / n as f64;
            shares.push(disc_rectangle_overlap(x, y, contact, width, height) / area);
        }
    }
    shares
}

/// The mean clipped contact area `E_x |B(x, 2r) ∩ D|` of a `width x height` cell, in m².
pub fn mean_contact_area(width: f64, height: f64, contact: f64) -> f64 {
    let shares = contact_shares(width, height, contact);
    shares.iter().sum::<f64>() / shares.len() as f64 * width * height
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_disc_far_from_every_wall_keeps_its_whole_area() {
        let a = disc_rectangle_overlap(0.5, 0.5, 0.1, 1.0, 1.0);
        assert!((a - PI * 0.01).abs() < 1e-6 * PI * 0.01, "{a}");
    }

    #[test]
    fn a_disc_centred_on_a_wall_keeps_half_and_in_a_corner_a_quarter() {
        let full = PI * 0.01;
        let half = disc_rectangle_overlap(0.0, 0.5, 0.1, 1.0, 1.0);
        let quarter = disc_rectangle_overlap(0.0, 0.0, 0.1, 1.0, 1.0);
        assert!((half - full / 2.0).abs() < 1e-5, "{half}");
        assert!((quarter - full / 4.0).abs() < 1e-5, "{quarter}");
    }

    #[test]
    fn a_disc_larger_than_the_cell_covers_all_of_it() {
        let a = disc_rectangle_overlap(0.05, 0.05, 1.0, 0.1, 0.1);
        assert!((a - 0.01).abs() < 1e-9, "{a}");
    }

    #[test]
    fn walls_shrink_the_mean_contact_area_by_the_expected_margin() {
        // Steiner-type estimate for a small disc: the mean clipped area of a disc of radius
        // R in a w x h box is pi R^2 - (4/3) R^3 (w + h) / (w h) + O(R^4) (half-plane loss
        // 2R^3/3 per unit of wall length, spread over the area).
        let (w, h, r) = (1.0, 0.5, 0.05);
        let expected = PI * r * r - 4.0 / 3.0 * r.powi(3) * (w + h) / (w * h);
        let got = mean_contact_area(w, h, r);
        assert!(
            (got - expected).abs() < 0.01 * PI * r * r,
            "{got} vs {expected}"
        );
        assert!(got < PI * r * r);
    }
}
