//! Variance minimisation (Viriyothai and Debevec 2009): like median cut, but each region is cut
//! across its longer side where Σ L·d² to the two halves' centroids is least, and the region of
//! largest Σ L·d² is split next. Positions are measured on the sphere's own lengths, longitude
//! × cos latitude and latitude, in radians; summed-area tables of E, E·a, E·b and E·(a² + b²)
//! make each candidate cut O(1).

use super::{split_regions, Rect, SummedArea};
use crate::input::EnvMap;
use std::f64::consts::{PI, TAU};

struct Moments {
    e: SummedArea,
    ea: SummedArea,
    eb: SummedArea,
    e2: SummedArea,
}

impl Moments {
    /// Σ E·|p − centroid|² over `r`.
    fn variance(&self, r: &Rect) -> f64 {
        let e = self.e.sum(r);
        if e <= 0.0 {
            return 0.0;
        }
        let (a, b) = (self.ea.sum(r), self.eb.sum(r));
        (self.e2.sum(r) - (a * a + b * b) / e).max(0.0)
    }
}

/// N regions of the map, as texel lists.
pub fn clusters(map: &EnvMap, n: usize) -> Vec<Vec<u32>> {
    let (w, h) = (map.grid.width, map.grid.height);
    let position = |x: usize, y: usize| {
        let lat = PI * (0.5 - (y as f64 + 0.5) / h as f64);
        (TAU * (x as f64 + 0.5) / w as f64 * lat.cos(), lat)
    };
    let moments = Moments {
        e: SummedArea::new(w, h, |x, y| map.texel_energy(map.grid.index(x, y))),
        ea: SummedArea::new(w, h, |x, y| map.texel_energy(map.grid.index(x, y)) * position(x, y).0),
        eb: SummedArea::new(w, h, |x, y| map.texel_energy(map.grid.index(x, y)) * position(x, y).1),
        e2: SummedArea::new(w, h, |x, y| {
            let (a, b) = position(x, y);
            map.texel_energy(map.grid.index(x, y)) * (a * a + b * b)
        }),
    };
    let cut = |r: &Rect, along_x: bool, lo: usize, hi: usize| {
        let cost = |at: usize| {
            let (first, second) =
                if along_x { (Rect { x1: at, ..*r }, Rect { x0: at, ..*r }) } else { (Rect { y1: at, ..*r }, Rect { y0: at, ..*r }) };
            moments.variance(&first) + moments.variance(&second)
        };
        (lo + 1..hi).min_by(|&p, &q| cost(p).total_cmp(&cost(q)).then(p.cmp(&q))).unwrap_or(lo + 1)
    };
    split_regions(map, n, |r| moments.variance(r), cut)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cut_separates_two_spots() {
        // Two bright spots on a black map: two regions, one spot each.
        let (w, h) = (64, 32);
        let mut pixels = vec![[0.0f32; 3]; w * h];
        pixels[16 * w + 10] = [100.0; 3];
        pixels[16 * w + 50] = [100.0; 3];
        let regions = clusters(&EnvMap::new(w, h, pixels), 2);
        let has = |r: &Vec<u32>, t: usize| r.contains(&(t as u32));
        assert!(has(&regions[0], 16 * w + 10) != has(&regions[0], 16 * w + 50));
    }
}
