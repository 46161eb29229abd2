//! Median cut (Debevec 2005): split the image into regions of equal energy, always cutting a
//! region across its longer side (width scaled by cos latitude) where its energy halves, with a
//! summed-area table of Y·Ω. For N not a power of two the region of most energy is split next,
//! which for powers of two gives Debevec's levels exactly.

use super::{split_regions, Rect, SummedArea};
use crate::input::EnvMap;

/// N regions of the map, as texel lists.
pub fn clusters(map: &EnvMap, n: usize) -> Vec<Vec<u32>> {
    let sat = SummedArea::new(map.grid.width, map.grid.height, |x, y| map.texel_energy(map.grid.index(x, y)));
    let cut = |r: &Rect, along_x: bool, lo: usize, hi: usize| {
        // The first index at which the running energy reaches half (binary search on the SAT).
        let half = sat.sum(r) * 0.5;
        let (mut a, mut b) = (lo + 1, hi);
        while a < b {
            let m = (a + b) / 2;
            let part = if along_x { Rect { x1: m, ..*r } } else { Rect { y1: m, ..*r } };
            if sat.sum(&part) < half {
                a = m + 1
            } else {
                b = m
            }
        }
        a
    };
    split_regions(map, n, |r| sat.sum(r), cut)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_cover_the_map_and_share_energy_evenly() {
        let (w, h) = (64, 32);
        let pixels = (0..w * h).map(|i| [((i * 37) % 11) as f32 + 0.5; 3]).collect();
        let map = EnvMap::new(w, h, pixels);
        let regions = clusters(&map, 16);
        assert_eq!(regions.len(), 16);
        assert_eq!(regions.iter().map(Vec::len).sum::<usize>(), w * h);
        let energy: Vec<f64> = regions.iter().map(|r| r.iter().map(|&t| map.texel_energy(t as usize)).sum()).collect();
        let mean = energy.iter().sum::<f64>() / 16.0;
        assert!(energy.iter().all(|e| (e / mean - 1.0).abs() < 0.35), "{energy:?}");
    }
}
