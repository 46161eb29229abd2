//! Geometry of the equirectangular (lat-long) sphere map in the rig frame.
//!
//! Conventions (Blender's, measured in Cycles; ../shared/REFERENCE.md): texel `(x, y)` has its
//! centre at `u = (x + ½)/W`, `v = (y + ½)/H` with `v = 0` the top row, and
//! `u = ½ − atan2(y, x)/2π`, `v = ½ − asin(z)/π`. So the image centre looks along +X, u = ¼
//! along +Y, the left/right seam along −X and the top row along +Z.
//!
//! The functions come in triples, as in pbrt-v4's `sampling.h`: [`dir_from_uv`],
//! [`uv_from_dir`] and [`LatLong::texel_solid_angle`], tested against each other.

use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// The unit direction of image coordinates `u, v` in [0, 1] (the module's convention).
#[must_use]
pub fn dir_from_uv(u: f64, v: f64) -> DVec3 {
    let phi = (0.5 - u) * TAU;
    let elevation = (0.5 - v) * PI;
    let (sin_e, cos_e) = elevation.sin_cos();
    let (sin_p, cos_p) = phi.sin_cos();
    DVec3::new(cos_e * cos_p, cos_e * sin_p, sin_e)
}

/// Image coordinates of a direction, the inverse of [`dir_from_uv`]; `u` in [0, 1).
#[must_use]
pub fn uv_from_dir(d: DVec3) -> (f64, f64) {
    let d = d.normalize();
    let u = (0.5 - d.y.atan2(d.x) / TAU).rem_euclid(1.0);
    let v = 0.5 - d.z.clamp(-1.0, 1.0).asin() / PI;
    (u, v)
}

/// The cone around unit directions: the axis of their plain sum (+Z if they sum to nothing) and
/// the widest angle from it, from the chord (accurate at small angles); (+Z, 0) for none.
#[must_use]
pub fn bounding_cone(dirs: impl Iterator<Item = DVec3> + Clone) -> (DVec3, f64) {
    let axis = dirs.clone().sum::<DVec3>().try_normalize().unwrap_or(DVec3::Z);
    let radius = dirs.map(|d| 2.0 * ((d - axis).length() / 2.0).min(1.0).asin()).fold(0.0, f64::max);
    (axis, radius)
}

/// Angular diameter θ of a disk (spherical cap) of solid angle Ω: Ω = 2π(1 − cos(θ/2)), so
/// θ = 2·acos(1 − Ω/2π) (REFERENCE.md, "Radiometry the rig must preserve").
#[must_use]
pub fn angular_diameter(solid_angle: f64) -> f64 {
    2.0 * (1.0 - solid_angle / TAU).clamp(-1.0, 1.0).acos()
}

/// Solid angle Ω = 2π(1 − cos(θ/2)) of a disk (spherical cap) of angular diameter θ: the inverse
/// of [`angular_diameter`].
#[must_use]
pub fn cap_solid_angle(angular_diameter: f64) -> f64 {
    TAU * (1.0 - (0.5 * angular_diameter).cos())
}

/// Solid angle of the patch between polar angles `polar0 < polar1` spanning `dphi` radians of
/// longitude: dφ·(cos θ0 − cos θ1).
#[must_use]
pub fn patch_solid_angle(polar0: f64, polar1: f64, dphi: f64) -> f64 {
    // cos a − cos b = 2 sin((a+b)/2) sin((b−a)/2), exact near the poles where the difference
    // of cosines would cancel.
    dphi * 2.0 * ((polar0 + polar1) * 0.5).sin() * ((polar1 - polar0) * 0.5).sin()
}

/// Great-circle angle between two unit directions, accurate for tiny and near-antipodal angles.
#[must_use]
pub fn angle_between(a: DVec3, b: DVec3) -> f64 {
    // atan2(|a×b|, a·b) keeps full precision where acos(a·b) does not.
    a.cross(b).length().atan2(a.dot(b))
}

/// The texel grid of a lat-long map of `width × height` texels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LatLong {
    /// Texels per row (longitude).
    pub width: usize,
    /// Rows (latitude), top row = zenith.
    pub height: usize,
}

/// A texel's direction and solid angle separate into a row part (elevation) and a column part
/// (azimuth): this table holds the W + H factors, so that [`TexelTable::dir`],
/// [`TexelTable::mean_dir`] and [`TexelTable::solid_angle`] need no trigonometry per texel.
/// [`LatLong::texel_mean_dir`] computes one row's and one column's factors and combines them
/// the same way, and the centre direction uses [`dir_from_uv`]'s products, so both give the
/// same bits as the grid's own functions (tested).
#[derive(Clone, Debug, PartialEq)]
pub struct TexelTable {
    width: usize,
    columns: Vec<Column>,
    rows: Vec<Row>,
}

#[derive(Clone, Debug, PartialEq)]
struct Column {
    cos: f64,
    sin: f64,
    /// cos φ_c · 2 sin(Δφ/2), and likewise sin: ∫ cos φ dφ over the texel's span.
    cos_span: f64,
    sin_span: f64,
}

#[derive(Clone, Debug, PartialEq)]
struct Row {
    cos_e: f64,
    sin_e: f64,
    /// ∫ sin²θ dθ over the row's polar band.
    sin2: f64,
    /// ∫ cos θ sin θ dθ · Δφ.
    z: f64,
    solid_angle: f64,
}

impl Row {
    /// The centre direction of this row's texel in column `c`.
    #[inline]
    fn dir(&self, c: &Column) -> DVec3 {
        DVec3::new(self.cos_e * c.cos, self.cos_e * c.sin, self.sin_e)
    }

    /// The mean direction ∫ d dΩ / Ω of this row's texel in column `c`.
    #[inline]
    fn mean_dir(&self, c: &Column) -> DVec3 {
        DVec3::new(c.cos_span * self.sin2, c.sin_span * self.sin2, self.z) / self.solid_angle
    }
}

impl TexelTable {
    /// [`LatLong::texel_dir`] of `(x, y)`.
    #[must_use]
    #[inline]
    pub fn dir(&self, x: usize, y: usize) -> DVec3 {
        self.rows[y].dir(&self.columns[x])
    }

    /// [`LatLong::texel_mean_dir`] of `(x, y)`.
    #[must_use]
    #[inline]
    pub fn mean_dir(&self, x: usize, y: usize) -> DVec3 {
        self.rows[y].mean_dir(&self.columns[x])
    }

    /// [`LatLong::texel_solid_angle`] of row `y`.
    #[must_use]
    #[inline]
    pub fn solid_angle(&self, y: usize) -> f64 {
        self.rows[y].solid_angle
    }

    /// Direction of texel index `t` (row-major).
    #[must_use]
    #[inline]
    pub fn dir_of(&self, t: usize) -> DVec3 {
        self.dir(t % self.width, t / self.width)
    }
}

impl LatLong {
    /// A grid of `width × height` texels.
    #[must_use]
    pub fn new(width: usize, height: usize) -> Self {
        Self { width, height }
    }

    /// Number of texels.
    #[must_use]
    pub fn len(&self) -> usize {
        self.width * self.height
    }

    /// True for an empty grid.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Exact solid angle of every texel of row `y`: (2π/W)(cos(πy/H) − cos(π(y+1)/H)).
    #[must_use]
    pub fn texel_solid_angle(&self, y: usize) -> f64 {
        let h = self.height as f64;
        patch_solid_angle(PI * y as f64 / h, PI * (y + 1) as f64 / h, TAU / self.width as f64)
    }

    /// Direction of the centre of texel `(x, y)`.
    #[must_use]
    pub fn texel_dir(&self, x: usize, y: usize) -> DVec3 {
        dir_from_uv((x as f64 + 0.5) / self.width as f64, (y as f64 + 0.5) / self.height as f64)
    }

    /// The mean direction over texel `(x, y)`, ∫ d dΩ / Ω, not normalised (its length is
    /// slightly below 1). Averaging these with energy weights gives the exact centroid of a
    /// piecewise-constant region, where texel centres would be biased towards the equator.
    #[must_use]
    pub fn texel_mean_dir(&self, x: usize, y: usize) -> DVec3 {
        self.row(y).mean_dir(&self.column(x))
    }

    /// The row and column factors of every texel's directions and solid angle ([`TexelTable`]).
    #[must_use]
    pub fn table(&self) -> TexelTable {
        TexelTable {
            width: self.width,
            columns: (0..self.width).map(|x| self.column(x)).collect(),
            rows: (0..self.height).map(|y| self.row(y)).collect(),
        }
    }

    /// The azimuth factors of column `x`.
    fn column(&self, x: usize) -> Column {
        let w = self.width as f64;
        let phi = (0.5 - (x as f64 + 0.5) / w) * TAU;
        let (sin, cos) = phi.sin_cos();
        // ∫ cos φ dφ over the texel's longitude span = 2 cos(φc) sin(Δφ/2), likewise sin.
        let span = 2.0 * (TAU / w * 0.5).sin();
        Column { cos, sin, cos_span: cos * span, sin_span: sin * span }
    }

    /// The elevation factors of row `y`.
    fn row(&self, y: usize) -> Row {
        let h = self.height as f64;
        let (sin_e, cos_e) = ((0.5 - (y as f64 + 0.5) / h) * PI).sin_cos();
        let (polar0, polar1) = (PI * y as f64 / h, PI * (y + 1) as f64 / h);
        // ∫ sin²θ dθ and ∫ cosθ sinθ dθ over the row's polar band.
        let sin2 = (polar1 - polar0) * 0.5 - ((2.0 * polar1).sin() - (2.0 * polar0).sin()) * 0.25;
        let sincos = ((polar1.sin()).powi(2) - (polar0.sin()).powi(2)) * 0.5;
        Row { cos_e, sin_e, sin2, z: sincos * (TAU / self.width as f64), solid_angle: self.texel_solid_angle(y) }
    }

    /// Texel index of `(x, y)`, row-major from the top row.
    #[must_use]
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.width + x
    }

    /// The 8-connected neighbours of texel `(x, y)` on the sphere: columns wrap across the
    /// left/right seam, and the top (bottom) row meets itself across the pole, column `c` with
    /// column `c + W/2`. Returns how many of `out` were filled.
    pub fn neighbours(&self, x: usize, y: usize, out: &mut [usize; 9]) -> usize {
        let (w, h) = (self.width, self.height);
        let mut n = 0;
        let mut push = |nx: usize, ny: usize, out: &mut [usize; 9]| {
            let i = ny * w + nx;
            if i != y * w + x && !out[..n].contains(&i) {
                out[n] = i;
                n += 1;
            }
        };
        for dy in [-1isize, 0, 1] {
            for dx in [-1isize, 0, 1] {
                let col = (x as isize + dx).rem_euclid(w as isize) as usize;
                let row = y as isize + dy;
                if row < 0 || row >= h as isize {
                    // Across the pole: same edge row, the opposite meridian.
                    let across = (col + w / 2) % w;
                    let edge = if row < 0 { 0 } else { h - 1 };
                    push(across, edge, out);
                } else {
                    push(col, row as usize, out);
                }
            }
        }
        n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bounding_cone_holds_its_directions() {
        let dirs = [DVec3::X, DVec3::new(1.0, 0.1, 0.0).normalize(), DVec3::new(1.0, 0.0, -0.2).normalize()];
        let (axis, radius) = bounding_cone(dirs.iter().copied());
        assert!((axis.length() - 1.0).abs() < 1e-12 && axis.x > 0.99);
        let widest = dirs.iter().map(|d| axis.dot(*d).clamp(-1.0, 1.0).acos()).fold(0.0, f64::max);
        assert!((radius - widest).abs() < 1e-9, "{radius} {widest}");
        assert_eq!(bounding_cone(std::iter::empty()), (DVec3::Z, 0.0));
    }

    #[test]
    fn solid_angles_sum_to_four_pi() {
        for (w, h) in [(2, 1), (64, 32), (1024, 512), (37, 19)] {
            let grid = LatLong::new(w, h);
            let total: f64 = (0..h).map(|y| grid.texel_solid_angle(y) * w as f64).sum();
            assert!((total - 4.0 * PI).abs() < 1e-12, "{w}x{h}: {total}");
        }
    }

    #[test]
    fn blender_convention_at_centre_quarter_and_top() {
        let close = |a: DVec3, b: DVec3| (a - b).length() < 1e-12;
        assert!(close(dir_from_uv(0.5, 0.5), DVec3::X));
        assert!(close(dir_from_uv(0.25, 0.5), DVec3::Y));
        assert!(close(dir_from_uv(0.75, 0.5), -DVec3::Y));
        assert!(close(dir_from_uv(0.0, 0.5), -DVec3::X));
        assert!(close(dir_from_uv(0.3, 0.0), DVec3::Z));
        assert!(close(dir_from_uv(0.3, 1.0), -DVec3::Z));
        // The top row of a real grid looks almost straight up.
        assert!(LatLong::new(1024, 512).texel_dir(17, 0).z > 0.99998);
    }

    #[test]
    fn uv_and_dir_are_inverse() {
        for i in 0..200 {
            let u = (i as f64 * 0.618_034).fract();
            let v = 0.01 + 0.98 * (i as f64 * 0.414_213).fract();
            let (u2, v2) = uv_from_dir(dir_from_uv(u, v));
            assert!((u - u2).abs() < 1e-12 && (v - v2).abs() < 1e-12, "{u},{v} -> {u2},{v2}");
        }
    }

    #[test]
    fn texel_mean_dir_integrates_the_texel() {
        // Midpoint-rule integration with many sub-samples agrees with the closed form.
        let grid = LatLong::new(16, 8);
        for (x, y) in [(0, 0), (5, 3), (15, 7)] {
            let n = 200;
            let mut sum = DVec3::ZERO;
            let mut omega = 0.0;
            for j in 0..n {
                let v = (y as f64 + (j as f64 + 0.5) / n as f64) / 8.0;
                let sin_polar = (v * PI).sin();
                for i in 0..n {
                    let u = (x as f64 + (i as f64 + 0.5) / n as f64) / 16.0;
                    sum += dir_from_uv(u, v) * sin_polar;
                    omega += sin_polar;
                }
            }
            let numeric = sum / omega;
            assert!((numeric - grid.texel_mean_dir(x, y)).length() < 1e-5);
        }
    }

    #[test]
    fn neighbours_wrap_the_seam_and_cross_the_pole() {
        let grid = LatLong::new(8, 4);
        let mut out = [0; 9];
        let n = grid.neighbours(0, 1, &mut out);
        assert_eq!(n, 8);
        assert!(out[..n].contains(&grid.index(7, 1)), "left of column 0 is column 7");
        let n = grid.neighbours(1, 0, &mut out);
        assert!(out[..n].contains(&grid.index(5, 0)), "column 1 meets column 5 over the pole");
        let n = grid.neighbours(2, 3, &mut out);
        assert!(out[..n].contains(&grid.index(6, 3)), "and under the south pole");
    }

    #[test]
    fn the_texel_table_gives_exactly_the_grid_s_values() {
        for grid in [LatLong::new(64, 32), LatLong::new(1000, 500)] {
            let table = grid.table();
            for (x, y) in [(0, 0), (7, 3), (grid.width - 1, grid.height - 1), (grid.width / 2, grid.height / 2)] {
                assert_eq!(table.dir(x, y), grid.texel_dir(x, y));
                assert_eq!(table.mean_dir(x, y), grid.texel_mean_dir(x, y));
                assert_eq!(table.solid_angle(y), grid.texel_solid_angle(y));
            }
        }
    }

    #[test]
    fn angular_diameter_of_a_hemisphere_is_pi() {
        assert!((angular_diameter(TAU) - PI).abs() < 1e-12);
        let theta = 0.01_f64;
        assert!((angular_diameter(cap_solid_angle(theta)) - theta).abs() < 1e-12);
        assert!((cap_solid_angle(PI) - TAU).abs() < 1e-12 && (cap_solid_angle(TAU) - 2.0 * TAU).abs() < 1e-12);
    }
}
