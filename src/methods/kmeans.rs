//! Weighted k-means on directions, as HDR Shop's LightGen plug-in does: every texel goes to the
//! nearest of N centres, and each centre moves to its texels' energy-weighted mean direction
//! (Lloyd's iteration). Seeded deterministically with the median-cut regions' centroids; stops
//! when no texel changes cluster, or after [`ITERATIONS`].

use crate::input::EnvMap;
use glam::{DVec3, Vec3};
use rayon::prelude::*;

/// At most this many Lloyd iterations.
pub const ITERATIONS: usize = 12;

/// N clusters of the map, as texel lists (empty clusters dropped).
pub fn clusters(map: &EnvMap, n: usize) -> Vec<Vec<u32>> {
    let grid = map.grid;
    let dirs: Vec<Vec3> = (0..grid.len()).map(|i| map.table().dir_of(i).as_vec3()).collect();
    let energy: Vec<f64> = (0..grid.len()).map(|i| map.texel_energy(i)).collect();
    let centroid = |members: &mut dyn Iterator<Item = usize>| {
        let (mut weighted, mut plain) = (DVec3::ZERO, DVec3::ZERO);
        for i in members {
            weighted += dirs[i].as_dvec3() * energy[i];
            plain += dirs[i].as_dvec3();
        }
        crate::partition::direction_of(weighted, plain)
    };
    let mut centres: Vec<Vec3> = super::median_cut::clusters(map, n).iter().map(|c| centroid(&mut c.iter().map(|&t| t as usize))).collect();
    let mut assignment = vec![u32::MAX; grid.len()];
    for _ in 0..ITERATIONS {
        let next: Vec<u32> = dirs
            .par_iter()
            .map(|d| {
                let mut best = (0u32, f32::MIN);
                for (k, c) in centres.iter().enumerate() {
                    let dot = c.dot(*d);
                    if dot > best.1 {
                        best = (k as u32, dot);
                    }
                }
                best.0
            })
            .collect();
        let changed = next != assignment;
        assignment = next;
        if !changed {
            break;
        }
        let mut members: Vec<Vec<usize>> = vec![Vec::new(); centres.len()];
        for (i, &k) in assignment.iter().enumerate() {
            members[k as usize].push(i);
        }
        for (c, m) in centres.iter_mut().zip(&members) {
            if !m.is_empty() {
                *c = centroid(&mut m.iter().copied());
            }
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
