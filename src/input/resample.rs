//! Exact resampling onto a lat-long grid, for the maps stored in other projections: square
//! light probes ([`super::probe`]) and cube maps ([`super::cube`]).
//!
//! Each lat-long texel is cut into k×k sub-texels, k chosen so that sub-texels are no larger
//! than the source pixels they see, and each sub-texel s looks up the source bilinearly, with
//! weights w_sp on up to four pixels p, and every source pixel's energy L·Ω is shared out among
//! the sub-texels that looked at it, in proportion to w_sp·ω_s. Pixels that no sub-texel
//! reached (they are tiny, near the rim of an angular map) give their energy to the texel of
//! their centre. So Σ energy out = Σ energy in, to rounding.

use super::EnvMap;
use crate::sphere::{patch_solid_angle, LatLong};
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// Up to four `(pixel, weight)` pairs, weights summing to 1, and how many are used.
pub type Taps = ([(usize, f64); 4], usize);

/// The geometry of an image that covers the sphere in some projection.
pub trait Projected: Sync {
    /// Solid angle of every pixel, steradians (zero for pixels that see no direction).
    fn pixel_solid_angles(&self) -> Vec<f64>;

    /// Bilinear lookup of direction `d` (unit, rig frame) over the pixels that see part of the
    /// sphere (`solid_angles[p] > 0`).
    fn taps(&self, d: DVec3, solid_angles: &[f64]) -> Taps;

    /// Solid angle of the pixel that sees direction `d`, about: it sizes the sub-texels.
    fn pixel_solid_angle_at(&self, d: DVec3) -> f64;

    /// A direction pixel `p` sees, near its centre.
    fn pixel_dir(&self, p: usize) -> DVec3;
}

/// Bilinear taps of the point `(fx, fy)` of a `cols × rows` grid of pixels whose centres are at
/// integer coordinates, `pixel(x, y)` the index of a grid pixel, over the pixels with
/// `solid_angles[p] > 0`, renormalised. With none of its four neighbours seeing the sphere
/// (the very rim of a probe), the pixel under the point.
pub fn grid_taps((fx, fy): (f64, f64), (cols, rows): (usize, usize), pixel: impl Fn(usize, usize) -> usize, solid_angles: &[f64]) -> Taps {
    let (x0, y0) = (fx.floor(), fy.floor());
    let (tx, ty) = (fx - x0, fy - y0);
    let clamp = |v: f64, n: usize| (v as isize).clamp(0, n as isize - 1) as usize;
    let mut taps = [(0usize, 0.0f64); 4];
    let mut n = 0;
    let mut total = 0.0;
    for (dx, dy, w) in [(0.0, 0.0, (1.0 - tx) * (1.0 - ty)), (1.0, 0.0, tx * (1.0 - ty)), (0.0, 1.0, (1.0 - tx) * ty), (1.0, 1.0, tx * ty)]
    {
        let p = pixel(clamp(x0 + dx, cols), clamp(y0 + dy, rows));
        if w > 0.0 && solid_angles[p] > 0.0 {
            taps[n] = (p, w);
            n += 1;
            total += w;
        }
    }
    if n == 0 {
        taps[0] = (pixel(clamp(fx + 0.5, cols), clamp(fy + 0.5, rows)), 1.0);
        return (taps, 1);
    }
    for t in &mut taps[..n] {
        t.1 /= total;
    }
    (taps, n)
}

/// Most sub-texels a texel is cut into along each side.
const MAX_SPLIT: usize = 16;

/// The target grid's sub-texels, their directions and solid angles built from per-column and
/// per-row sines and cosines by the angle-addition formulas: trigonometry per sub-texel was
/// most of a resampling's time.
struct SubTexels {
    grid: LatLong,
    /// sin and cos of the azimuth φ = (0.5 − x/W)·2π of each column's left edge, and of its centre.
    columns: Vec<[(f64, f64); 2]>,
    /// For k = 0 … MAX_SPLIT, sin and cos of each sub-column's offset −(i + ½)/k · 2π/W.
    offsets: Vec<Vec<(f64, f64)>>,
}

/// One row of the target grid: for each k, its sub-rows' sin and cos of elevation and their
/// sub-texels' solid angle; its centre's sin and cos of elevation; its texels' solid angle.
struct SubRows {
    split: Vec<Vec<(f64, f64, f64)>>,
    centre: (f64, f64),
    solid_angle: f64,
}

impl SubTexels {
    fn new(grid: LatLong) -> Self {
        let w = grid.width as f64;
        let columns = (0..grid.width).map(|x| [(0.5 - x as f64 / w) * TAU, (0.5 - (x as f64 + 0.5) / w) * TAU].map(f64::sin_cos)).collect();
        let offsets = (0..=MAX_SPLIT).map(|k| (0..k).map(|i| (-(i as f64 + 0.5) / k as f64 * TAU / w).sin_cos()).collect()).collect();
        SubTexels { grid, columns, offsets }
    }

    fn row(&self, y: usize) -> SubRows {
        let (w, h) = (self.grid.width as f64, self.grid.height as f64);
        let split = (0..=MAX_SPLIT)
            .map(|k| {
                let dphi = TAU / (w * k as f64);
                (0..k)
                    .map(|j| {
                        let v0 = (y as f64 + j as f64 / k as f64) / h;
                        let v1 = (y as f64 + (j + 1) as f64 / k as f64) / h;
                        let (sin_e, cos_e) = ((0.5 - 0.5 * (v0 + v1)) * PI).sin_cos();
                        (sin_e, cos_e, patch_solid_angle(PI * v0, PI * v1, dphi))
                    })
                    .collect()
            })
            .collect();
        SubRows { split, centre: ((0.5 - (y as f64 + 0.5) / h) * PI).sin_cos(), solid_angle: self.grid.texel_solid_angle(y) }
    }

    /// Calls `f(direction, solid angle)` for each sub-texel of texel `x` of `row` (a
    /// [`SubTexels::row`]): k×k of them, k so that a sub-texel is at most about a quarter of the
    /// source pixel under the texel's centre (at least 2, at most [`MAX_SPLIT`]).
    fn each(&self, source: &impl Projected, row: &SubRows, x: usize, mut f: impl FnMut(DVec3, f64)) {
        let [(sin_l, cos_l), (sin_c, cos_c)] = self.columns[x];
        let (sin_e, cos_e) = row.centre;
        let pixel_omega = source.pixel_solid_angle_at(DVec3::new(cos_e * cos_c, cos_e * sin_c, sin_e));
        let ratio = row.solid_angle / pixel_omega.max(1e-30);
        let k = (2.0 * ratio.sqrt()).ceil().clamp(2.0, MAX_SPLIT as f64) as usize;
        for &(sin_e, cos_e, omega) in &row.split[k] {
            for &(sin_d, cos_d) in &self.offsets[k] {
                let (cos_phi, sin_phi) = (cos_l * cos_d - sin_l * sin_d, sin_l * cos_d + cos_l * sin_d);
                f(DVec3::new(cos_e * cos_phi, cos_e * sin_phi, sin_e), omega);
            }
        }
    }
}

/// Resamples `pixels` (radiance, in `source`'s layout) onto a lat-long map `width` texels wide
/// (rounded up to even), conserving Σ L·Ω exactly (module notes). `solid_angles` is
/// [`Projected::pixel_solid_angles`]. The gather runs on every core, row by row, and gives the
/// same bits on any number of them.
pub fn to_latlong(source: &impl Projected, width: usize, pixels: &[[f32; 3]], solid_angles: &[f64]) -> EnvMap {
    use rayon::prelude::*;
    let width = (width.max(2) + 1) & !1;
    let target = LatLong::new(width, width / 2);
    let sub = SubTexels::new(target);

    // Pass 1: how much weighted solid angle, Σ_s w_sp·ω_s, each source pixel feeds.
    let mut fed = vec![0.0f64; pixels.len()];
    for y in 0..target.height {
        let row = sub.row(y);
        for x in 0..target.width {
            sub.each(source, &row, x, |d, omega| {
                let (taps, n) = source.taps(d, solid_angles);
                for &(p, w) in &taps[..n] {
                    fed[p] += w * omega;
                }
            });
        }
    }
    // Pass 2: share each pixel's energy L·Ω among the sub-texels it fed.
    let mut energy = vec![[0.0f64; 3]; target.len()];
    energy.par_chunks_mut(target.width).enumerate().for_each(|(y, texels)| {
        let row = sub.row(y);
        for (x, e) in texels.iter_mut().enumerate() {
            sub.each(source, &row, x, |d, omega| {
                let (taps, n) = source.taps(d, solid_angles);
                for &(p, w) in &taps[..n] {
                    let share = solid_angles[p] * w * omega / fed[p];
                    for c in 0..3 {
                        e[c] += pixels[p][c] as f64 * share;
                    }
                }
            });
        }
    });
    // Pixels no sub-texel reached keep their energy in the texel of their centre.
    for (p, &omega_p) in solid_angles.iter().enumerate() {
        if fed[p] > 0.0 || omega_p == 0.0 {
            continue;
        }
        let (u, v) = crate::sphere::uv_from_dir(source.pixel_dir(p));
        let tx = ((u * target.width as f64) as usize).min(target.width - 1);
        let ty = ((v * target.height as f64) as usize).min(target.height - 1);
        for c in 0..3 {
            energy[target.index(tx, ty)][c] += pixels[p][c] as f64 * omega_p;
        }
    }
    let radiance = energy
        .chunks(target.width)
        .enumerate()
        .flat_map(|(y, texels)| {
            let omega = target.texel_solid_angle(y);
            texels.iter().map(move |e| e.map(|c| (c / omega) as f32))
        })
        .collect();
    EnvMap::new(target.width, target.height, radiance)
}
