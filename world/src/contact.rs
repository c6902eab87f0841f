//! Contact detection in `O(N)`: robots are bucketed in a uniform grid whose spacing is the
//! contact distance `2r`, so a robot only needs to be compared with the robots of its own
//! bucket and the eight around it.

/// Most buckets a grid holds (4 bytes each, plus what `build` clears per step).
pub const MAX_BUCKETS: usize = 1 << 20;

/// A rectangular region searched for contacts; robots in different regions never touch
/// (in markov mode every cell is a region of its own).
#[derive(Debug, Clone, Copy)]
struct Region {
    first_bucket: usize,
    columns: usize,
    rows: usize,
}

/// Reusable bucket grid over a set of rectangular regions.
#[derive(Debug, Clone)]
pub struct ContactGrid {
    /// Bucket side: the contact distance, or more where that would make too many buckets.
    spacing: f64,
    contact_distance: f64,
    regions: Vec<Region>,
    bucket_starts: Vec<u32>,
    bucket_of: Vec<u32>,
    sorted: Vec<u32>,
    /// Positions in bucket order (`sorted_positions[k]` is robot `sorted[k]`'s), so a
    /// bucket's robots are compared from contiguous memory.
    sorted_positions: Vec<[f64; 2]>,
    /// `rank[i]`: where robot `i` stands in the bucket order (`sorted[rank[i]] == i`).
    rank: Vec<u32>,
    fill: Vec<u32>,
}

impl ContactGrid {
    /// `sizes[j]` is the `(width, height)` of region `j`; `contact_distance` is `2r`.
    ///
    /// Buckets are `2r` wide unless that makes more than [`MAX_BUCKETS`] of them (robots
    /// tiny against their cells); then they are wider, which costs comparisons, not
    /// correctness: a contact still lies within the 3 x 3 buckets around a robot.
    pub fn new(sizes: &[(f64, f64)], contact_distance: f64) -> Self {
        let count = |s: f64| -> f64 {
            sizes
                .iter()
                .map(|&(w, h)| (w / s).ceil().max(1.0) * (h / s).ceil().max(1.0))
                .sum()
        };
        let mut spacing = contact_distance;
        while count(spacing) > MAX_BUCKETS as f64 {
            spacing *= (count(spacing) / MAX_BUCKETS as f64).sqrt().max(1.01);
        }
        let mut regions = Vec::with_capacity(sizes.len());
        let mut buckets = 0;
        for &(w, h) in sizes {
            let columns = ((w / spacing).ceil() as usize).max(1);
            let rows = ((h / spacing).ceil() as usize).max(1);
            regions.push(Region {
                first_bucket: buckets,
                columns,
                rows,
            });
            buckets += columns * rows;
        }
        Self {
            spacing,
            contact_distance,
            regions,
            bucket_starts: vec![0; buckets + 1],
            bucket_of: Vec::new(),
            sorted: Vec::new(),
            sorted_positions: Vec::new(),
            rank: Vec::new(),
            fill: Vec::new(),
        }
    }

    fn bucket(&self, region: &Region, x: f64, y: f64) -> (usize, usize) {
        let c = ((x / self.spacing) as usize).min(region.columns - 1);
        let r = ((y / self.spacing) as usize).min(region.rows - 1);
        (c, r)
    }

    /// Sorts robots into buckets (a counting sort, `O(N + buckets)`).
    fn build(&mut self, regions: &[u16], positions: &[[f64; 2]]) {
        let n = positions.len();
        self.bucket_of.clear();
        self.bucket_starts.iter_mut().for_each(|s| *s = 0);
        for i in 0..n {
            let region = self.regions[regions[i] as usize];
            let (c, r) = self.bucket(&region, positions[i][0], positions[i][1]);
            let b = region.first_bucket + r * region.columns + c;
            self.bucket_of.push(b as u32);
            self.bucket_starts[b + 1] += 1;
        }
        for b in 1..self.bucket_starts.len() {
            self.bucket_starts[b] += self.bucket_starts[b - 1];
        }
        self.sorted.resize(n, 0);
        self.sorted_positions.resize(n, [0.0; 2]);
        self.rank.resize(n, 0);
        self.fill.clone_from(&self.bucket_starts);
        for (i, (&b, position)) in self.bucket_of.iter().zip(positions).enumerate() {
            let k = self.fill[b as usize] as usize;
            self.sorted[k] = i as u32;
            self.rank[i] = k as u32;
            self.sorted_positions[k] = *position;
            self.fill[b as usize] += 1;
        }
    }

    /// Calls `f(m)` for every robot at place `m != k` of the bucket order that lies within
    /// the contact distance of the robot at place `k` (in `region`), until `f` returns
    /// false. The three buckets of a row of the 3 x 3 neighbourhood are contiguous in bucket
    /// order, so each row is one run of positions.
    fn for_each_contact(&self, k: usize, region: Region, mut f: impl FnMut(usize) -> bool) {
        let [x, y] = self.sorted_positions[k];
        let (c, r) = self.bucket(&region, x, y);
        let limit = self.contact_distance * self.contact_distance;
        for rr in r.saturating_sub(1)..=(r + 1).min(region.rows - 1) {
            let row = region.first_bucket + rr * region.columns;
            let lo = self.bucket_starts[row + c.saturating_sub(1)] as usize;
            let hi = self.bucket_starts[row + (c + 1).min(region.columns - 1) + 1] as usize;
            for (m, [px, py]) in self.sorted_positions[lo..hi].iter().enumerate() {
                let (dx, dy) = (px - x, py - y);
                if dx * dx + dy * dy < limit && lo + m != k && !f(lo + m) {
                    return;
                }
            }
        }
    }

    /// Sets `collided[i]` to whether robot `i`'s disc overlaps any other robot's disc in the
    /// same region (centre distance below the contact distance). Positions are relative to
    /// their region's lower-left corner.
    pub fn detect(&mut self, regions: &[u16], positions: &[[f64; 2]], collided: &mut [bool]) {
        self.build(regions, positions);
        for (k, &i) in self.sorted.iter().enumerate() {
            let i = i as usize;
            let mut hit = false;
            self.for_each_contact(k, self.regions[regions[i] as usize], |_| {
                hit = true;
                false
            });
            collided[i] = hit;
        }
    }

    /// Every overlapping pair `(i, j)`, `i < j`, of the same region, into `pairs`.
    pub fn pairs(&mut self, regions: &[u16], positions: &[[f64; 2]], pairs: &mut Vec<(u32, u32)>) {
        self.build(regions, positions);
        pairs.clear();
        for (i, &region) in regions.iter().enumerate().take(positions.len()) {
            let k = self.rank[i] as usize;
            self.for_each_contact(k, self.regions[region as usize], |m| {
                let j = self.sorted[m] as usize;
                if i < j {
                    pairs.push((i as u32, j as u32));
                }
                true
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute_force(regions: &[u16], positions: &[[f64; 2]], d: f64) -> Vec<bool> {
        (0..positions.len())
            .map(|i| {
                (0..positions.len()).any(|j| {
                    j != i
                        && regions[i] == regions[j]
                        && (positions[i][0] - positions[j][0])
                            .hypot(positions[i][1] - positions[j][1])
                            < d
                })
            })
            .collect()
    }

    #[test]
    fn grid_finds_exactly_the_pairs_a_brute_force_search_finds() {
        let sizes = [(0.2, 0.2), (0.09, 0.2), (0.5, 0.13)];
        let d = 0.06;
        let mut grid = ContactGrid::new(&sizes, d);
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _round in 0..50 {
            let n = 60;
            let regions: Vec<u16> = (0..n).map(|_| (next() * 3.0) as u16).collect();
            let positions: Vec<[f64; 2]> = regions
                .iter()
                .map(|&g| {
                    let (w, h) = sizes[g as usize];
                    [next() * w, next() * h]
                })
                .collect();
            let mut got = vec![false; n];
            grid.detect(&regions, &positions, &mut got);
            assert_eq!(got, brute_force(&regions, &positions, d));
            let mut pairs = Vec::new();
            grid.pairs(&regions, &positions, &mut pairs);
            let mut from_pairs = vec![false; n];
            for (i, j) in &pairs {
                assert!(i < j);
                from_pairs[*i as usize] = true;
                from_pairs[*j as usize] = true;
            }
            assert_eq!(from_pairs, got);
        }
    }

    #[test]
    fn robots_tiny_against_their_cells_get_a_coarser_grid_that_finds_the_same_contacts() {
        // 2e6 x 2e6 buckets at the contact distance: far beyond MAX_BUCKETS.
        let sizes = [(1000.0, 1000.0)];
        let d = 0.0005;
        let mut grid = ContactGrid::new(&sizes, d);
        assert!(grid.bucket_starts.len() <= MAX_BUCKETS + 1);
        let positions = vec![
            [10.0, 10.0],
            [10.0004, 10.0],
            [10.0006, 10.0],
            [999.9999, 999.9999],
            [500.0, 500.0],
        ];
        let regions = vec![0u16; positions.len()];
        let mut got = vec![false; positions.len()];
        grid.detect(&regions, &positions, &mut got);
        assert_eq!(got, brute_force(&regions, &positions, d));
        assert_eq!(got, vec![true, true, true, false, false]);
        // Not even infinite sizes make it allocate without bound.
        let huge = ContactGrid::new(&[(f64::INFINITY, 1e300)], 1e-300);
        assert!(huge.bucket_starts.len() <= MAX_BUCKETS + 1);
    }

    #[test]
    fn robots_in_different_regions_never_touch() {
        let mut grid = ContactGrid::new(&[(1.0, 1.0), (1.0, 1.0)], 0.1);
        let mut got = vec![true; 2];
        grid.detect(&[0, 1], &[[0.5, 0.5], [0.5, 0.5]], &mut got);
        assert_eq!(got, vec![false, false]);
        grid.detect(&[1, 1], &[[0.5, 0.5], [0.55, 0.5]], &mut got);
        assert_eq!(got, vec![true, true]);
    }
}
