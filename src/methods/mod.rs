//! The published alternatives to the seed method's partition stage, each turning a map into N
//! lights that make the same rig file, so every writer and metric works with all of them:
//!
//! - `median-cut`: Debevec 2005, "A Median Cut Algorithm for Light Probe Sampling";
//! - `variance-min`: Viriyothai and Debevec 2009, "Variance Minimization Light Probe Sampling";
//! - `kmeans`: weighted k-means on directions, as HDR Shop's LightGen plug-in does;
//! - `importance`: N samples ∝ luminance × solid angle, each weighted 1/(N·p).
//!
//! The first three cut the whole map into clusters of texels, so a light's E is the exact sum
//! of L·Ω over its texels and its direction the energy-weighted mean; `importance` makes Monte
//! Carlo lights whose total luminance is exact and whose colours are estimates.

pub mod importance;
pub mod kmeans;
pub mod median_cut;
pub mod variance_min;

use crate::input::EnvMap;
use serde::{Deserialize, Serialize};

/// Light-finding methods.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The seed method, refined: threshold, components, farthest points, Lloyd iterations and a
    /// descent on the metrics' expected error.
    #[default]
    Sis,
    /// Debevec 2005: recursive equal-energy splits of image rectangles.
    MedianCut,
    /// Viriyothai and Debevec 2009: the split that minimises Σ L·d² to the centroids.
    VarianceMin,
    /// Weighted k-means on directions (HDR Shop's LightGen).
    Kmeans,
    /// N samples drawn ∝ luminance × solid angle: luminance exact, colours estimated.
    Importance,
}

impl Method {
    /// Every method, in report order.
    pub const ALL: [Method; 5] = [Method::Sis, Method::MedianCut, Method::VarianceMin, Method::Kmeans, Method::Importance];

    /// The name used on the command line and in rig files.
    pub fn name(self) -> &'static str {
        match self {
            Method::Sis => "sis",
            Method::MedianCut => "median-cut",
            Method::VarianceMin => "variance-min",
            Method::Kmeans => "kmeans",
            Method::Importance => "importance",
        }
    }
}

/// A rectangle of texels `[x0, x1) × [y0, y1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    /// First column.
    pub x0: usize,
    /// One past the last column.
    pub x1: usize,
    /// First row.
    pub y0: usize,
    /// One past the last row.
    pub y1: usize,
}

impl Rect {
    /// The texel indices inside, row-major.
    pub fn texels(&self, width: usize) -> Vec<u32> {
        (self.y0..self.y1).flat_map(|y| (self.x0..self.x1).map(move |x| (y * width + x) as u32)).collect()
    }
}

/// A summed-area table (Crow 1984) of per-texel values, for O(1) sums over rectangles.
pub struct SummedArea {
    width: usize,
    sums: Vec<f64>,
}

impl SummedArea {
    /// The table of `value(x, y)` over a `width × height` grid.
    pub fn new(width: usize, height: usize, value: impl Fn(usize, usize) -> f64) -> Self {
        let stride = width + 1;
        let mut sums = vec![0.0; stride * (height + 1)];
        for y in 0..height {
            let mut row = 0.0;
            for x in 0..width {
                row += value(x, y);
                sums[(y + 1) * stride + x + 1] = sums[y * stride + x + 1] + row;
            }
        }
        SummedArea { width, sums }
    }

    /// Σ over `r`.
    pub fn sum(&self, r: &Rect) -> f64 {
        let s = self.width + 1;
        self.sums[r.y1 * s + r.x1] - self.sums[r.y0 * s + r.x1] - self.sums[r.y1 * s + r.x0] + self.sums[r.y0 * s + r.x0]
    }
}

/// Splits `r` in two along its longer side at the column or row chosen by `cut`, where the
/// width is measured in radians × cos(latitude) at the rectangle's middle (the sphere's own
/// length) and the height in radians (Debevec 2005, §2). `cut(axis_is_x, lo, hi)` returns the
/// first index of the second half, in `lo + 1 .. hi`. `None` for a single texel.
pub fn split_longer_side(map: &EnvMap, r: Rect, cut: impl Fn(bool, usize, usize) -> usize) -> Option<(Rect, Rect)> {
    let (w, h) = (map.grid.width as f64, map.grid.height as f64);
    let mid_lat = std::f64::consts::PI * (0.5 - (r.y0 + r.y1) as f64 * 0.5 / h);
    let width = (r.x1 - r.x0) as f64 * std::f64::consts::TAU / w * mid_lat.cos();
    let height = (r.y1 - r.y0) as f64 * std::f64::consts::PI / h;
    let along_x = (width >= height && r.x1 - r.x0 > 1) || r.y1 - r.y0 == 1;
    if along_x {
        if r.x1 - r.x0 < 2 {
            return None;
        }
        let at = cut(true, r.x0, r.x1).clamp(r.x0 + 1, r.x1 - 1);
        Some((Rect { x1: at, ..r }, Rect { x0: at, ..r }))
    } else {
        let at = cut(false, r.y0, r.y1).clamp(r.y0 + 1, r.y1 - 1);
        Some((Rect { y1: at, ..r }, Rect { y0: at, ..r }))
    }
}

/// Recursive rectangle splitting shared by median cut and variance minimisation: start from the
/// whole map, and until there are `n` regions split the one of largest `priority` (ties to the
/// older) across its longer side at the index `cut(region, along_x, lo, hi)` chooses.
pub fn split_regions(
    map: &EnvMap,
    n: usize,
    priority: impl Fn(&Rect) -> f64,
    cut: impl Fn(&Rect, bool, usize, usize) -> usize,
) -> Vec<Vec<u32>> {
    let (w, h) = (map.grid.width, map.grid.height);
    let mut regions = vec![Rect { x0: 0, x1: w, y0: 0, y1: h }];
    while regions.len() < n {
        let Some(i) = (0..regions.len())
            .filter(|&i| (regions[i].x1 - regions[i].x0) * (regions[i].y1 - regions[i].y0) > 1)
            .max_by(|&a, &b| priority(&regions[a]).total_cmp(&priority(&regions[b])).then(b.cmp(&a)))
        else {
            break; // every region is a single texel
        };
        let r = regions[i];
        let (first, second) = split_longer_side(map, r, |along_x, lo, hi| cut(&r, along_x, lo, hi)).expect("splittable");
        regions[i] = first;
        regions.push(second);
    }
    regions.iter().map(|r| r.texels(w)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summed_area_sums_rectangles() {
        let sat = SummedArea::new(5, 4, |x, y| (x + 10 * y) as f64);
        let r = Rect { x0: 1, x1: 4, y0: 2, y1: 4 };
        let direct: f64 = (2..4).flat_map(|y| (1..4).map(move |x| (x + 10 * y) as f64)).sum();
        assert_eq!(sat.sum(&r), direct);
    }
}
