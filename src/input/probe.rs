//! Square light probes: angular maps and mirror-ball photos, and their exact resampling onto a
//! lat-long grid.
//!
//! Frame. Both follow Debevec's `angmap.cal` (Radiance): image right = +x, up = +y, the disk's
//! centre = +z, the direction back towards the camera, and the rim = −z, where the camera looks.
//! In the rig frame the camera's view is the lat-long centre: (x, y, z)_rig = (−z, −x, y)_probe,
//! so the rim lands on +X, the disk centre on −X (the seam) and the image's top on +Z.
//!
//! Radius. With `r` the distance from the disk centre (1 at the rim) and α the angle from +z:
//! angular maps have α = π·r; a mirror ball reflects the view ray about the sphere's normal, so
//! α = 2·asin(r). Solid angle per unit of disk area is dΩ/dA = sin α · α′(r) / r, which is
//! π·sin(πr)/r for angular maps and the constant 4 for a mirror ball.
//!
//! Resampled onto a lat-long grid with energy conserved exactly by [`super::resample`].

use super::resample::{grid_taps, Projected, Taps};
use super::Projection;
use glam::DVec3;
use std::f64::consts::PI;

/// The geometry of one square probe.
#[derive(Clone, Copy, Debug)]
pub struct Probe {
    projection: Projection,
    size: usize,
}

impl Probe {
    /// A `size × size` probe of an angular or mirror-ball projection.
    pub fn new(projection: Projection, size: usize) -> Self {
        assert!(projection != Projection::Latlong, "a probe is angular or a mirror ball");
        Probe { projection, size }
    }

    /// The direction seen at disk coordinates `(a, b)` in [−1, 1]² (b up); `None` outside the disk.
    pub fn dir_from_disk(&self, a: f64, b: f64) -> Option<DVec3> {
        let r = a.hypot(b);
        if r > 1.0 + 1e-9 {
            return None;
        }
        let r = r.min(1.0); // points put on the rim by rounding
        let alpha = match self.projection {
            Projection::Angular => PI * r,
            _ => 2.0 * r.asin(),
        };
        let (sin_a, cos_a) = alpha.sin_cos();
        let (ca, cb) = if r > 0.0 { (a / r, b / r) } else { (0.0, 0.0) };
        let probe = DVec3::new(sin_a * ca, sin_a * cb, cos_a);
        Some(DVec3::new(-probe.z, -probe.x, probe.y))
    }

    /// Disk coordinates of a direction, the inverse of [`Probe::dir_from_disk`].
    pub fn disk_from_dir(&self, d: DVec3) -> (f64, f64) {
        let d = d.normalize();
        let probe = DVec3::new(-d.y, d.z, -d.x);
        let alpha = probe.z.clamp(-1.0, 1.0).acos();
        let r = match self.projection {
            Projection::Angular => alpha / PI,
            _ => (alpha * 0.5).sin(),
        };
        let len = probe.x.hypot(probe.y);
        if len > 0.0 {
            (r * probe.x / len, r * probe.y / len)
        } else {
            (0.0, r)
        }
    }

    /// Solid angle per unit of disk area at radius `r` (see the module notes).
    fn density(&self, r: f64) -> f64 {
        match self.projection {
            Projection::Angular if r > 0.0 => PI * (PI * r).sin() / r,
            Projection::Angular => PI * PI,
            _ => 4.0,
        }
    }
}

impl Projected for Probe {
    /// Solid angle of every pixel (zero outside the disk), by midpoint quadrature of the
    /// density over the part of the pixel inside the disk: 4×4 sub-samples, 32×32 on the rim.
    /// Rows in parallel.
    fn pixel_solid_angles(&self) -> Vec<f64> {
        use rayon::prelude::*;
        let s = self.size as f64;
        let pixel = 2.0 / s;
        let mut out = vec![0.0; self.size * self.size];
        out.par_chunks_mut(self.size).enumerate().for_each(|(y, row)| {
            for (x, omega) in row.iter_mut().enumerate() {
                let (a0, b0) = (x as f64 * pixel - 1.0, 1.0 - (y + 1) as f64 * pixel);
                // Nearest and farthest points of the pixel square from the disk centre.
                let near_r = 0f64.clamp(a0, a0 + pixel).hypot(0f64.clamp(b0, b0 + pixel));
                let far_r = a0.abs().max((a0 + pixel).abs()).hypot(b0.abs().max((b0 + pixel).abs()));
                if near_r >= 1.0 {
                    continue;
                }
                let n = if far_r > 1.0 { 32 } else { 4 };
                let step = pixel / n as f64;
                let mut sum = 0.0;
                for j in 0..n {
                    let b = b0 + (j as f64 + 0.5) * step;
                    for i in 0..n {
                        let a = a0 + (i as f64 + 0.5) * step;
                        let r = a.hypot(b);
                        if r <= 1.0 {
                            sum += self.density(r);
                        }
                    }
                }
                *omega = sum * step * step;
            }
        });
        out
    }

    // Twice per sub-texel (both passes of resample::to_latlong): left to the inliner, whether it
    // was inlined there changed with unrelated code, and a map's read time by a fifth.
    #[inline(always)]
    fn taps(&self, d: DVec3, solid_angles: &[f64]) -> Taps {
        let (a, b) = self.disk_from_dir(d);
        let fx = (a + 1.0) * 0.5 * self.size as f64 - 0.5;
        let fy = (1.0 - b) * 0.5 * self.size as f64 - 0.5;
        grid_taps((fx, fy), (self.size, self.size), |x, y| y * self.size + x, solid_angles)
    }

    fn pixel_solid_angle_at(&self, d: DVec3) -> f64 {
        let (a, b) = self.disk_from_dir(d);
        self.density(a.hypot(b)) * (2.0 / self.size as f64).powi(2)
    }

    fn pixel_dir(&self, p: usize) -> DVec3 {
        let pixel = 2.0 / self.size as f64;
        let (x, y) = (p % self.size, p / self.size);
        let (a, b) = ((x as f64 + 0.5) * pixel - 1.0, 1.0 - (y as f64 + 0.5) * pixel);
        // A rim pixel's centre may lie just outside the disk: the nearest rim point.
        let inside = 1.0f64.min(1.0 / a.hypot(b));
        self.dir_from_disk(a * inside, b * inside).expect("clamped into the disk")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disk_and_dir_are_inverse() {
        for projection in [Projection::Angular, Projection::Mirrorball] {
            let probe = Probe::new(projection, 64);
            for (a, b) in [(0.1, 0.2), (-0.7, 0.3), (0.0, -0.95), (0.5, 0.5)] {
                let d = probe.dir_from_disk(a, b).unwrap();
                let (a2, b2) = probe.disk_from_dir(d);
                assert!((a - a2).abs() < 1e-9 && (b - b2).abs() < 1e-9, "{projection:?}");
            }
        }
    }

    #[test]
    fn frame_rim_is_plus_x_top_is_plus_z() {
        for projection in [Projection::Angular, Projection::Mirrorball] {
            let probe = Probe::new(projection, 64);
            assert!((probe.dir_from_disk(0.0, 0.0).unwrap() + DVec3::X).length() < 1e-12);
            assert!((probe.dir_from_disk(1.0, 0.0).unwrap() - DVec3::X).length() < 1e-9);
            let up = probe.dir_from_disk(0.0, probe.disk_from_dir(DVec3::Z).1).unwrap();
            assert!((up - DVec3::Z).length() < 1e-9, "{projection:?}: {up}");
        }
    }

    #[test]
    fn probe_pixels_cover_the_sphere() {
        for projection in [Projection::Angular, Projection::Mirrorball] {
            let total: f64 = Probe::new(projection, 128).pixel_solid_angles().iter().sum();
            assert!((total / (4.0 * PI) - 1.0).abs() < 1e-3, "{projection:?}: {total}");
        }
    }

    #[test]
    fn resampling_conserves_energy_and_keeps_a_uniform_map_uniform() {
        for projection in [Projection::Angular, Projection::Mirrorball] {
            let probe = Probe::new(projection, 96);
            let omega = probe.pixel_solid_angles();
            let pixels = vec![[1.0f32, 2.0, 0.5]; 96 * 96];
            let energy_in: f64 = omega.iter().sum::<f64>();
            let map = super::super::resample::to_latlong(&probe, 96, &pixels, &omega);
            let out = map.energy();
            assert!((out[0] / energy_in - 1.0).abs() < 1e-6, "{projection:?}");
            assert!((out[1] / (2.0 * energy_in) - 1.0).abs() < 1e-6);
            // Texels stay close to the uniform radiance, except within the outermost two pixel
            // rings, which meet around the rim direction (+X) and are stretched thin there.
            let grid = map.grid;
            let rim = probe.dir_from_disk(1.0 - 4.0 / 96.0, 0.0).unwrap().x;
            let far_from_rim = (0..grid.len()).filter(|&i| grid.texel_dir(i % grid.width, i / grid.width).x < rim).collect::<Vec<_>>();
            let close = far_from_rim.iter().filter(|&&i| (map.pixels[i][0] - 1.0).abs() < 0.05);
            let share = close.count() as f64 / far_from_rim.len() as f64;
            assert!(share > 0.98, "{projection:?}: only {share} of texels within 5%");
        }
    }
}
