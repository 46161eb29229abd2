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
//! Resampling conserves energy exactly: each lat-long texel is cut into k×k sub-texels, k chosen
//! so that sub-texels are no larger than the probe pixels they see, and each sub-texel s looks up the probe
//! bilinearly, with weights w_sp on up to four pixels p, and every probe pixel's energy L·Ω is
//! shared out among the sub-texels that looked at it, in proportion to w_sp·ω_s. Pixels that no sub-texel
//! reached (they are tiny, near the rim of an angular map) give their energy to the texel of
//! their centre. So Σ energy out = Σ energy in, to rounding.

use super::{EnvMap, Projection};
use crate::sphere::{dir_from_uv, patch_solid_angle, LatLong};
use glam::DVec3;
use std::f64::consts::{PI, TAU};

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

    /// Bilinear lookup weights of disk point `(a, b)` over the pixels that cover part of the
    /// disk (`solid_angles[p] > 0`), renormalised; up to four `(pixel, weight)` pairs.
    fn bilinear(&self, (a, b): (f64, f64), solid_angles: &[f64]) -> ([(usize, f64); 4], usize) {
        let s = self.size as isize;
        let fx = (a + 1.0) * 0.5 * self.size as f64 - 0.5;
        let fy = (1.0 - b) * 0.5 * self.size as f64 - 0.5;
        let (x0, y0) = (fx.floor(), fy.floor());
        let (tx, ty) = (fx - x0, fy - y0);
        let mut taps = [(0usize, 0.0f64); 4];
        let mut n = 0;
        let mut total = 0.0;
        for (dx, dy, w) in [(0, 0, (1.0 - tx) * (1.0 - ty)), (1, 0, tx * (1.0 - ty)), (0, 1, (1.0 - tx) * ty), (1, 1, tx * ty)] {
            let x = (x0 as isize + dx).clamp(0, s - 1) as usize;
            let y = (y0 as isize + dy).clamp(0, s - 1) as usize;
            let p = y * self.size + x;
            if w > 0.0 && solid_angles[p] > 0.0 {
                taps[n] = (p, w);
                n += 1;
                total += w;
            }
        }
        if n == 0 {
            // On the very rim: the pixel under the point.
            let x = ((fx + 0.5) as isize).clamp(0, s - 1) as usize;
            let y = ((fy + 0.5) as isize).clamp(0, s - 1) as usize;
            taps[0] = (y * self.size + x, 1.0);
            return (taps, 1);
        }
        for t in &mut taps[..n] {
            t.1 /= total;
        }
        (taps, n)
    }

    /// Solid angle of every pixel (zero outside the disk), by midpoint quadrature of the
    /// density over the part of the pixel inside the disk: 4×4 sub-samples, 32×32 on the rim.
    pub fn pixel_solid_angles(&self) -> Vec<f64> {
        let s = self.size as f64;
        let pixel = 2.0 / s;
        let mut out = vec![0.0; self.size * self.size];
        for y in 0..self.size {
            for x in 0..self.size {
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
                out[y * self.size + x] = sum * step * step;
            }
        }
        out
    }

    /// Resamples probe radiance onto a lat-long map of width `size` (rounded up to even),
    /// conserving Σ L·Ω exactly (module notes). `solid_angles` is [`Probe::pixel_solid_angles`].
    pub fn to_latlong(&self, pixels: &[[f32; 3]], solid_angles: &[f64]) -> EnvMap {
        let width = (self.size.max(2) + 1) & !1;
        let target = LatLong::new(width, width / 2);
        let pixel_area = (2.0 / self.size as f64).powi(2);
        // Sub-texels of texel t: k×k, with k so that a sub-texel is at most about a quarter of
        // the probe pixel under the texel's centre (at least 2, at most 16).
        let for_each_subtexel = |t: usize, f: &mut dyn FnMut(DVec3, f64)| {
            let (x, y) = (t % target.width, t / target.width);
            let (a, b) = self.disk_from_dir(target.texel_dir(x, y));
            let pixel_omega = self.density(a.hypot(b)) * pixel_area;
            let ratio = target.texel_solid_angle(y) / pixel_omega.max(1e-30);
            let k = (2.0 * ratio.sqrt()).ceil().clamp(2.0, 16.0) as usize;
            let (w, h) = (target.width as f64, target.height as f64);
            let dphi = TAU / (w * k as f64);
            for j in 0..k {
                let v0 = (y as f64 + j as f64 / k as f64) / h;
                let v1 = (y as f64 + (j + 1) as f64 / k as f64) / h;
                let omega = patch_solid_angle(PI * v0, PI * v1, dphi);
                for i in 0..k {
                    let u = (x as f64 + (i as f64 + 0.5) / k as f64) / w;
                    f(dir_from_uv(u, 0.5 * (v0 + v1)), omega);
                }
            }
        };

        // Pass 1: how much weighted solid angle, Σ_s w_sp·ω_s, each probe pixel feeds.
        let mut fed = vec![0.0f64; pixels.len()];
        for t in 0..target.len() {
            for_each_subtexel(t, &mut |d, omega| {
                let (taps, n) = self.bilinear(self.disk_from_dir(d), solid_angles);
                for &(p, w) in &taps[..n] {
                    fed[p] += w * omega;
                }
            });
        }
        // Pass 2: share each pixel's energy L·Ω among the sub-texels it fed.
        let mut energy = vec![[0.0f64; 3]; target.len()];
        for (t, e) in energy.iter_mut().enumerate() {
            for_each_subtexel(t, &mut |d, omega| {
                let (taps, n) = self.bilinear(self.disk_from_dir(d), solid_angles);
                for &(p, w) in &taps[..n] {
                    let share = solid_angles[p] * w * omega / fed[p];
                    for c in 0..3 {
                        e[c] += pixels[p][c] as f64 * share;
                    }
                }
            });
        }
        // Pixels no sub-texel reached keep their energy in the texel of their centre.
        let pixel = 2.0 / self.size as f64;
        for (p, &omega_p) in solid_angles.iter().enumerate() {
            if fed[p] > 0.0 || omega_p == 0.0 {
                continue;
            }
            let (x, y) = (p % self.size, p / self.size);
            let (a, b) = ((x as f64 + 0.5) * pixel - 1.0, 1.0 - (y as f64 + 0.5) * pixel);
            // A rim pixel's centre may lie just outside the disk: use the nearest rim point.
            let inside = 1.0f64.min(1.0 / a.hypot(b));
            let d = self.dir_from_disk(a * inside, b * inside).expect("clamped into the disk");
            let (u, v) = crate::sphere::uv_from_dir(d);
            let tx = ((u * target.width as f64) as usize).min(target.width - 1);
            let ty = ((v * target.height as f64) as usize).min(target.height - 1);
            for c in 0..3 {
                energy[target.index(tx, ty)][c] += pixels[p][c] as f64 * omega_p;
            }
        }
        let radiance = energy
            .iter()
            .enumerate()
            .map(|(t, e)| {
                let omega = target.texel_solid_angle(t / target.width);
                e.map(|c| (c / omega) as f32)
            })
            .collect();
        EnvMap::new(target.width, target.height, radiance)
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
            let map = probe.to_latlong(&pixels, &omega);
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
