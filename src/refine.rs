//! Stage 4b, refinement: Lloyd iterations (Lloyd 1982) that move the farthest-point clusters of
//! a component towards a partition whose lights cast better shadows.
//!
//! Farthest-point insertion fixes where centres go but never moves them, so its cells are far
//! from the best ones a light count allows (README, "The method, stage by stage"). Each
//! iteration here
//! 1. puts every centre at its cell's weighted mean direction, weighted by e^β
//!    ([`CENTROID_EXPONENT`]): a little above the energy, so centres lean to the light;
//! 2. gives every point to the centre c that minimises |p − c|²·(E_c / Ē)^γ
//!    ([`SIZE_EXPONENT`]), E_c the cell's energy and Ē the mean: a multiplicatively weighted
//!    Voronoi diagram in which bright cells shrink and dim ones grow. Shadow error goes as
//!    Σ E²·r (crate::partition) while plain Voronoi cells equalise Σ E·r²; γ = 0 is k-means.
//!
//! Candidates for a point are its cell's centre and the [`NEIGHBOURS`] centres nearest that
//! centre, so an iteration costs O(points × NEIGHBOURS) however many lights there are. Iterations stop
//! when no point moves, or after [`ITERATIONS`]. The output is deterministic: every step is a
//! pure function of the previous assignment, ties go to the lower cell index.
//!
//! The exponents were chosen on the shared maps by the fidelity metrics (README, "Measuring
//! fidelity").

use crate::partition::{direction_of, Cell, Point};
use glam::{DVec3, Vec3};
use rayon::prelude::*;

/// β: centres are the e^β-weighted mean direction of their cells during refinement (a light's
/// own direction stays the energy-weighted mean, crate::lights).
pub const CENTROID_EXPONENT: f64 = 1.15;
/// γ: how much a cell's energy shrinks it.
pub const SIZE_EXPONENT: f64 = 0.25;
/// At most this many iterations.
pub const ITERATIONS: usize = 40;
/// Refinement may be stopped after a multiple of this many iterations and resumed by another
/// call (crate::pipeline does, to choose between candidates half-way): the resumed run finds
/// neighbours and looks at every point where an unbroken run would.
pub const RESUME_EVERY: usize = NEIGHBOURS_EVERY;
/// A point may move to the cells of this many centres nearest to its own cell's centre.
pub const NEIGHBOURS: usize = 16;
/// Centres move little from one iteration to the next: their neighbours are found again only
/// this often (a search of about 2√(NEIGHBOURS·k) centres for each of the k).
const NEIGHBOURS_EVERY: usize = 8;
/// Allowance for f32 rounding in the skip test of Hamerly's bound, relative to the largest √s.
const MARGIN_ROUNDING: f32 = 1e-5;

/// Refines `cells`, a partition of `points`, for at most `iterations` iterations, and returns the
/// non-empty cells, each with the member nearest its centre as `centre`, in the order of the
/// cells given.
pub fn refine(points: &[Point], cells: Vec<Cell>, iterations: usize) -> Vec<Cell> {
    if cells.len() < 2 {
        return cells;
    }
    let k = cells.len();
    let mut owner = vec![0u32; points.len()];
    for (c, cell) in cells.iter().enumerate() {
        for &i in &cell.members {
            owner[i as usize] = c as u32;
        }
    }
    let weight: Vec<f64> = points.iter().map(|p| p.energy.max(0.0).powf(CENTROID_EXPONENT)).collect();
    let mut sums = CellSums::new(points, &weight, &owner, k);
    let mut centres: Vec<Vec3> = (0..k).map(|c| sums.centre(c)).collect();
    let mut near = Vec::new();
    // Hamerly's bound (Hamerly 2010), in units of √cost = √s_c·|p − c|: how far the best
    // candidate of each point was ahead of the second at its last evaluation, minus the most
    // its own and any other candidate's √cost can have changed since. A point whose margin
    // stays positive keeps its cell without being looked at; late iterations move a few % of
    // the points.
    let mut margin = vec![f32::NEG_INFINITY; points.len()];
    let (mut previous_centres, mut previous_root) = (centres.clone(), vec![1.0f32; k]);
    for iteration in 0..iterations {
        let mean = sums.energy.iter().sum::<f64>() / k as f64;
        if mean <= 0.0 {
            break; // a black component: nothing to place
        }
        // A floor keeps an empty or black cell from claiming every point near it.
        let scale: Vec<f32> = sums.energy.iter().map(|&e| ((e.max(0.0) + 1e-3 * mean) / mean).powf(SIZE_EXPONENT) as f32).collect();
        let root: Vec<f32> = scale.iter().map(|s| s.sqrt()).collect();
        if iteration % NEIGHBOURS_EVERY == 0 {
            near = nearest_centres(&centres);
            margin.fill(f32::NEG_INFINITY); // new candidate sets: look at every point
        } else {
            // How much √cost towards each centre can have changed: |p − c| ≤ 2 on the sphere.
            let drift: Vec<f32> =
                (0..k).map(|c| root[c] * (centres[c] - previous_centres[c]).length() + 2.0 * (root[c] - previous_root[c]).abs()).collect();
            let rounding = MARGIN_ROUNDING * root.iter().copied().fold(1.0, f32::max);
            let slack: Vec<f32> =
                (0..k).map(|c| drift[c] + near[c].iter().fold(drift[c], |m, &o| m.max(drift[o as usize])) + rounding).collect();
            margin.par_iter_mut().zip(&owner).for_each(|(m, &own)| *m -= slack[own as usize]);
        }
        let next: Vec<u32> = points
            .par_iter()
            .zip(&owner)
            .zip(margin.par_iter_mut())
            .map(|((p, &own), margin)| {
                if *margin > 0.0 {
                    return own;
                }
                let cost = |c: u32| (p.dir - centres[c as usize]).length_squared() * scale[c as usize];
                let (mut best, mut second) = ((own, cost(own)), f32::INFINITY);
                for &c in &near[own as usize] {
                    let d = cost(c);
                    if d < best.1 || (d == best.1 && c < best.0) {
                        second = best.1;
                        best = (c, d);
                    } else {
                        second = second.min(d);
                    }
                }
                *margin = second.sqrt() - best.1.sqrt();
                best.0
            })
            .collect();
        (previous_centres, previous_root) = (centres.clone(), root);
        // Only the cells that gained or lost a point move their centres.
        let mut changed = vec![false; k];
        for (i, (from, &to)) in owner.iter_mut().zip(&next).enumerate() {
            if *from != to {
                sums.shift(points, &weight, i, *from as usize, to as usize);
                (changed[*from as usize], changed[to as usize], *from) = (true, true, to);
            }
        }
        if !changed.contains(&true) {
            break;
        }
        for c in (0..k).filter(|&c| changed[c]) {
            centres[c] = sums.centre(c);
        }
    }
    let mut members = vec![Vec::new(); k];
    for (i, &c) in owner.iter().enumerate() {
        members[c as usize].push(i as u32);
    }
    members
        .into_iter()
        .zip(&centres)
        .filter(|(m, _)| !m.is_empty())
        .map(|(members, c)| {
            let centre = *members
                .iter()
                .min_by(|&&a, &&b| {
                    let (da, db) = ((points[a as usize].dir - *c).length_squared(), (points[b as usize].dir - *c).length_squared());
                    da.total_cmp(&db).then(a.cmp(&b))
                })
                .expect("non-empty");
            Cell { centre, members }
        })
        .collect()
}

/// What each cell's centre and size are made from, kept up to date as points move between
/// cells (a late iteration moves a few % of the points; summing every cell afresh each
/// iteration cost more than the moves).
struct CellSums {
    count: Vec<u32>,
    /// Σ max(e, 0): the cell's energy.
    energy: Vec<f64>,
    /// Σ e^β·d: the centre's direction.
    weighted: Vec<DVec3>,
    /// Σ d: the direction of a black cell.
    plain: Vec<DVec3>,
}

impl CellSums {
    fn new(points: &[Point], weight: &[f64], owner: &[u32], k: usize) -> Self {
        let mut sums = CellSums { count: vec![0; k], energy: vec![0.0; k], weighted: vec![DVec3::ZERO; k], plain: vec![DVec3::ZERO; k] };
        for (i, &c) in owner.iter().enumerate() {
            sums.add(points, weight, i, c as usize, 1.0);
        }
        sums
    }

    /// Adds point `i` to cell `c` (`sign` 1) or takes it out (−1).
    fn add(&mut self, points: &[Point], weight: &[f64], i: usize, c: usize, sign: f64) {
        let d = points[i].dir.as_dvec3();
        self.count[c] = if sign > 0.0 { self.count[c] + 1 } else { self.count[c] - 1 };
        self.energy[c] += sign * points[i].energy.max(0.0);
        self.weighted[c] += sign * weight[i] * d;
        self.plain[c] += sign * d;
    }

    fn shift(&mut self, points: &[Point], weight: &[f64], i: usize, from: usize, to: usize) {
        self.add(points, weight, i, from, -1.0);
        self.add(points, weight, i, to, 1.0);
    }

    /// The cell's weighted mean direction (+Z for an empty cell).
    fn centre(&self, c: usize) -> Vec3 {
        if self.count[c] == 0 {
            return Vec3::Z;
        }
        direction_of(self.weighted[c], self.plain[c])
    }
}

/// For each centre, the [`NEIGHBOURS`] other centres nearest to it, ties to the lower index.
///
/// Centres sorted by z are scanned outwards from each one's place until z alone puts the rest
/// farther than the nearest found: |a − b|² ≥ (a_z − b_z)², in f32 too (a sum of squares rounds
/// to no less than one of its terms). Centres on the sphere are uniform in z where they are
/// uniform in area (Archimedes), so a centre scans about 2√(NEIGHBOURS·k) of them, not all k.
/// Scanning all k was 95% of the first ten minutes of a run at 100000 lights; at 10000 on
/// blender-data_studio the run takes 16.1 s instead of 20.6 s, the same rig byte for byte.
fn nearest_centres(centres: &[Vec3]) -> Vec<Vec<u32>> {
    let mut by_z: Vec<u32> = (0..centres.len() as u32).collect();
    by_z.sort_by(|&a, &b| centres[a as usize].z.total_cmp(&centres[b as usize].z).then(a.cmp(&b)));
    let mut place = vec![0usize; centres.len()];
    for (i, &c) in by_z.iter().enumerate() {
        place[c as usize] = i;
    }
    (0..centres.len())
        .into_par_iter()
        .map(|a| {
            let ca = centres[a];
            // The nearest so far, ascending by (distance², index).
            let mut best: Vec<(f32, u32)> = Vec::with_capacity(NEIGHBOURS + 1);
            let mut offer = |b: u32| {
                let entry = ((ca - centres[b as usize]).length_squared(), b);
                let at = best.partition_point(|e| e.0.total_cmp(&entry.0).then(e.1.cmp(&entry.1)).is_lt());
                if at < NEIGHBOURS {
                    best.insert(at, entry);
                    best.truncate(NEIGHBOURS);
                }
                let dz = ca.z - centres[b as usize].z;
                best.len() == NEIGHBOURS && dz * dz > best[NEIGHBOURS - 1].0
            };
            let (mut down, mut up) = (by_z[..place[a]].iter().rev(), by_z[place[a] + 1..].iter());
            let (mut down_done, mut up_done) = (false, false);
            while !(down_done && up_done) {
                if !down_done {
                    down_done = down.next().is_none_or(|&b| offer(b));
                }
                if !up_done {
                    up_done = up.next().is_none_or(|&b| offer(b));
                }
            }
            best.iter().map(|&(_, b)| b).collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::partition::{share_lights, Point};
    use crate::sphere::LatLong;
    use glam::DVec3;

    /// A dim sky with a bright spot: points of a 128×64 map.
    fn sky_with_spot() -> Vec<Point> {
        let grid = LatLong::new(128, 64);
        (0..grid.len())
            .map(|i| {
                let (x, y) = (i % grid.width, i / grid.width);
                let solid_angle = grid.texel_solid_angle(y);
                let bright = (30..33).contains(&x) && (20..23).contains(&y);
                let energy = solid_angle * if bright { 5000.0 } else { 1.0 + (x % 9) as f64 * 0.1 };
                Point { dir: grid.texel_dir(x, y).as_vec3(), solid_angle, energy }
            })
            .collect()
    }

    #[test]
    fn refinement_keeps_a_partition_and_lowers_the_weighted_cost() {
        let points = sky_with_spot();
        let cells = share_lights(24, std::slice::from_ref(&points), &[0], 1.0).remove(0);
        // Σ over cells of E·Σ e·|p − c|: the E²·r shadow cost, as a sum over members.
        let cost = |cells: &[Cell]| -> f64 {
            cells
                .iter()
                .map(|c| {
                    let e: f64 = c.members.iter().map(|&i| points[i as usize].energy).sum();
                    let mut mean = DVec3::ZERO;
                    for &i in &c.members {
                        mean += points[i as usize].dir.as_dvec3() * points[i as usize].energy;
                    }
                    let mean = mean.normalize();
                    e * c
                        .members
                        .iter()
                        .map(|&i| points[i as usize].energy * (points[i as usize].dir.as_dvec3() - mean).length())
                        .sum::<f64>()
                })
                .sum()
        };
        let before = cost(&cells);
        let refined = refine(&points, cells, ITERATIONS);
        assert!(refined.len() <= 24 && refined.len() >= 20);
        let mut all: Vec<u32> = refined.iter().flat_map(|c| c.members.clone()).collect();
        all.sort_unstable();
        assert_eq!(all, (0..points.len() as u32).collect::<Vec<_>>(), "every point in exactly one cell");
        assert!(refined.iter().all(|c| c.members.contains(&c.centre)));
        let after = cost(&refined);
        assert!(after < 0.9 * before, "shadow cost {before} → {after}");
    }

    #[test]
    fn refinement_resumes_where_it_stopped() {
        let points = sky_with_spot();
        let cells = share_lights(16, std::slice::from_ref(&points), &[0], 1.0).remove(0);
        let unbroken = refine(&points, cells.clone(), ITERATIONS);
        let paused = refine(&points, cells, 2 * RESUME_EVERY);
        assert_eq!(paused.len(), 16, "no cell emptied, so no cell was dropped");
        assert_ne!(paused, unbroken, "still moving when paused");
        assert_eq!(refine(&points, paused, ITERATIONS - 2 * RESUME_EVERY), unbroken);
    }

    #[test]
    fn each_centre_keeps_only_its_nearest_neighbours() {
        // Every 7th texel of the test map, and each of the first 40 once more: ties at zero.
        let mut centres: Vec<Vec3> = sky_with_spot().iter().step_by(7).map(|p| p.dir).collect();
        centres.extend_from_within(..40);
        let near = nearest_centres(&centres);
        assert_eq!(near.len(), centres.len());
        assert!(near.iter().all(|n| n.capacity() < 2 * NEIGHBOURS), "memory per centre grows with the centres");
        for (a, near) in near.iter().enumerate() {
            let mut all: Vec<(f32, u32)> = (0..centres.len() as u32)
                .filter(|&b| b as usize != a)
                .map(|b| ((centres[a] - centres[b as usize]).length_squared(), b))
                .collect();
            all.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
            let mut found = near.clone();
            found.sort_unstable();
            let mut expected: Vec<u32> = all[..NEIGHBOURS].iter().map(|e| e.1).collect();
            expected.sort_unstable();
            assert_eq!(found, expected, "centre {a}");
        }
    }

    #[test]
    fn refinement_is_deterministic() {
        let points = sky_with_spot();
        let cells = share_lights(16, std::slice::from_ref(&points), &[0], 1.0).remove(0);
        assert_eq!(refine(&points, cells.clone(), ITERATIONS), refine(&points, cells, ITERATIONS));
    }
}
