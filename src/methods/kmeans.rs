//! Weighted k-means on directions, as HDR Shop's LightGen plug-in does: every texel goes to the
//! nearest of N centres, and each centre moves to its texels' energy-weighted mean direction
//! (Lloyd's iteration). Seeded deterministically with the median-cut regions' centroids; stops
//! when no texel changes cluster, or after [`ITERATIONS`].
//!
//! The assignment is brute force's without its cost: the texels are taken in tiles of about
//! 3°, and a texel of a tile can only be nearest to a centre within 2r (r, the tile's angular
//! radius) of the centre nearest to the tile's own centre, by the triangle inequality on the
//! sphere, so the other centres are not tried. The candidates are tried in the order brute
//! force tries them all, so every texel gets the centre it would (an 8K map at 256 lights:
//! 57 s, now 6; BENCHMARKS.md).

use crate::input::EnvMap;
use crate::sphere::LatLong;
use glam::{DVec3, Vec3};
use rayon::prelude::*;
use std::ops::Range;

/// At most this many Lloyd iterations.
pub const ITERATIONS: usize = 12;

/// Angle added to a tile's candidate bound, generously: the texels are assigned by f32 dot
/// products, two within 1e-6 of each other ordered either way (an angle of up to
/// acos(1 − 1e-6) = 1.4e-3 rad), and the f32 directions are unit only to 1e-7.
const ROUNDING_SLACK: f64 = 1e-2;

/// A rectangle of texels: its columns and rows, its centre direction and angular radius.
struct Tile {
    columns: Range<usize>,
    rows: Range<usize>,
    centre: DVec3,
    radius: f64,
}

/// The grid's tiles in bands of rows, each band a run of the texel order; about 3° square
/// (128 across the map) whatever its resolution.
fn tiles(grid: LatLong, dirs: &[Vec3]) -> Vec<Vec<Tile>> {
    let side = (grid.width / 128).max(1);
    let bands = (0..grid.height).step_by(side).map(|y| y..(y + side).min(grid.height));
    bands
        .map(|rows| {
            let columns = (0..grid.width).step_by(side).map(|x| x..(x + side).min(grid.width));
            columns
                .map(|columns| {
                    let texels = rows.clone().flat_map(|y| columns.clone().map(move |x| dirs[y * grid.width + x].as_dvec3()));
                    let (centre, radius) = crate::sphere::bounding_cone(texels);
                    Tile { columns, rows: rows.clone(), centre, radius }
                })
                .collect()
        })
        .collect()
}

/// The nearest centre to each texel, by the largest f32 dot and the lowest index among equals.
fn assign(grid: LatLong, dirs: &[Vec3], tiles: &[Vec<Tile>], centres: &[Vec3]) -> Vec<u32> {
    let mut assignment = vec![0u32; grid.len()];
    // Every band but the last is a tile high: the bands are the assignment's chunks of that many rows.
    let band_len = tiles[0][0].rows.len() * grid.width;
    assignment.par_chunks_mut(band_len).zip(tiles).for_each(|(out, band)| {
        let first_row = band[0].rows.start;
        let (mut dots, mut candidates) = (Vec::new(), Vec::new());
        for tile in band {
            dots.clear();
            dots.extend(centres.iter().map(|c| tile.centre.dot(c.as_dvec3())));
            let nearest = dots.iter().copied().fold(-1.0, f64::max).clamp(-1.0, 1.0).acos();
            let reach = (nearest + 2.0 * tile.radius + ROUNDING_SLACK).min(std::f64::consts::PI).cos();
            candidates.clear();
            candidates.extend((0..centres.len()).filter(|&k| dots[k] >= reach));
            for y in tile.rows.clone() {
                for x in tile.columns.clone() {
                    let d = dirs[y * grid.width + x];
                    let mut best = (0u32, f32::MIN);
                    for &k in &candidates {
                        let dot = centres[k].dot(d);
                        if dot > best.1 {
                            best = (k as u32, dot);
                        }
                    }
                    out[(y - first_row) * grid.width + x] = best.0;
                }
            }
        }
    });
    assignment
}

/// Each cluster's energy-weighted mean direction (its plain mean where it has no energy), its
/// texels added in ascending order; `None` for a cluster of no texel.
fn centroids(assignment: &[u32], clusters: usize, dirs: &[Vec3], energy: &[f64]) -> Vec<Option<Vec3>> {
    let mut sums = vec![None; clusters];
    for ((&k, d), &e) in assignment.iter().zip(dirs).zip(energy) {
        let (weighted, plain) = sums[k as usize].get_or_insert((DVec3::ZERO, DVec3::ZERO));
        *weighted += d.as_dvec3() * e;
        *plain += d.as_dvec3();
    }
    sums.into_iter().map(|sum| sum.map(|(weighted, plain)| crate::partition::direction_of(weighted, plain))).collect()
}

/// N clusters of the map, as texel lists (empty clusters dropped).
pub fn clusters(map: &EnvMap, n: usize) -> Vec<Vec<u32>> {
    let grid = map.grid;
    let dirs: Vec<Vec3> = (0..grid.len()).map(|i| map.table().dir_of(i).as_vec3()).collect();
    let energy: Vec<f64> = (0..grid.len()).map(|i| map.texel_energy(i)).collect();
    let regions = super::median_cut::clusters(map, n);
    let mut assignment = vec![0u32; grid.len()];
    for (k, region) in regions.iter().enumerate() {
        for &t in region {
            assignment[t as usize] = k as u32;
        }
    }
    let mut centres: Vec<Vec3> = centroids(&assignment, regions.len(), &dirs, &energy).into_iter().map(|c| c.unwrap_or(Vec3::Z)).collect();
    let tiles = tiles(grid, &dirs);
    for _ in 0..ITERATIONS {
        let next = assign(grid, &dirs, &tiles, &centres);
        if next == assignment {
            break;
        }
        assignment = next;
        let moved = centroids(&assignment, centres.len(), &dirs, &energy);
        for (centre, moved) in centres.iter_mut().zip(moved) {
            *centre = moved.unwrap_or(*centre);
        }
    }
    let mut out: Vec<Vec<u32>> = vec![Vec::new(); centres.len()];
    for (i, &k) in assignment.iter().enumerate() {
        out[k as usize].push(i as u32);
    }
    out.retain(|c| !c.is_empty());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiled_assignment_is_brute_forces() {
        // Over the poles and the seam, with centres as near as texels, a centre twice (a tie,
        // which the lower index wins) and centres at both poles.
        let grid = LatLong::new(512, 256);
        let dirs: Vec<Vec3> = (0..grid.len()).map(|i| grid.texel_dir(i % grid.width, i / grid.width).as_vec3()).collect();
        let tiles = tiles(grid, &dirs);
        assert_eq!(tiles[0][0].rows.len(), 4);
        for n in [1, 7, 300] {
            let mut centres: Vec<Vec3> = (0..n).map(|k| dirs[(k * 7919 * 13) % grid.len()]).collect();
            centres.extend([Vec3::Z, -Vec3::Z, centres[0]]);
            let brute: Vec<u32> = dirs
                .iter()
                .map(|d| {
                    let dots = centres.iter().map(|c| c.dot(*d));
                    dots.enumerate().fold((0, f32::MIN), |best, (k, dot)| if dot > best.1 { (k as u32, dot) } else { best }).0
                })
                .collect();
            assert_eq!(assign(grid, &dirs, &tiles, &centres), brute, "{n} centres");
        }
    }

    #[test]
    fn clusters_cover_every_texel_once() {
        let (w, h) = (64, 32);
        let map = EnvMap::new(w, h, (0..w * h).map(|i| [((i * 13) % 7) as f32; 3]).collect());
        let c = clusters(&map, 10);
        assert!(c.len() <= 10 && c.len() >= 8);
        let mut all: Vec<u32> = c.concat();
        all.sort_unstable();
        assert_eq!(all, (0..(w * h) as u32).collect::<Vec<_>>());
    }
}
