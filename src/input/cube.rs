//! Cube maps in OpenEXR's cube-face layout (`ImfEnvmap.h`, the layout `exrenvmap -c` writes
//! and an `envmap` attribute of "cube-face map" declares): six square faces of N × N pixels
//! stacked top to bottom, +X, −X, +Y, −Y, +Z, −Z, an image N wide and 6N high.
//!
//! Frame. OpenEXR's is Y-up, and its lat-long map has +Z at the centre and +X a quarter from
//! the left, where the rig frame has +X and +Y: (x, y, z)_rig = (z, x, y)_exr, so an OpenEXR
//! lat-long and its cube map are the same lights.
//!
//! Faces. Pixel centres are OpenEXR's: a face's column c and row r (from its top) sit at
//! a = 2c/(N − 1) − 1 and b = 2r/(N − 1) − 1 of the face square [−1, 1]², so its outermost
//! pixels are centred on the cube's edges and cover half a pixel of the face (a corner pixel a
//! quarter). The direction seen at (a, b), from `CubeMap::direction` and `pixelPosition`:
//! +X (1, −b, a), −X (−1, −b, −a), +Y (a, 1, −b), −Y (a, −1, b), +Z (−a, −b, 1), −Z (a, −b, −1).
//!
//! Solid angle. The square [a0, a1] × [b0, b1] of a face, one unit from the centre, subtends
//! F(a1, b1) − F(a0, b1) − F(a1, b0) + F(a0, b0), F(a, b) = atan(a·b / √(1 + a² + b²)), exactly;
//! the six faces' pixels cover the sphere once.
//!
//! Resampled onto a lat-long grid 4N wide, the faces' resolution at the horizon, with energy
//! conserved exactly by [`super::resample`].

use super::resample::{grid_taps, Projected, Taps};
use glam::DVec3;

/// The geometry of a cube map of faces `face × face` pixels.
#[derive(Clone, Copy, Debug)]
pub struct CubeMap {
    face: usize,
}

impl CubeMap {
    /// A cube map of `face`-pixel faces, an image `face` wide and `6 × face` high.
    pub fn new(face: usize) -> Self {
        assert!(face > 0, "a cube map has pixels");
        CubeMap { face }
    }

    /// Width of the lat-long map it is resampled onto.
    pub fn latlong_width(&self) -> usize {
        4 * self.face
    }

    /// Face-square coordinate of pixel centre `i` (module notes).
    fn centre(&self, i: usize) -> f64 {
        if self.face == 1 {
            0.0
        } else {
            2.0 * i as f64 / (self.face - 1) as f64 - 1.0
        }
    }

    /// Face-square interval pixel `i` covers: halfway to its neighbours' centres, cut at the edge.
    fn extent(&self, i: usize) -> (f64, f64) {
        if self.face == 1 {
            return (-1.0, 1.0);
        }
        let half = 1.0 / (self.face - 1) as f64;
        let c = self.centre(i);
        ((c - half).max(-1.0), (c + half).min(1.0))
    }

    /// The direction, rig frame and not normalised, seen at `(a, b)` of `face` (0 … 5 for
    /// +X, −X, +Y, −Y, +Z, −Z).
    pub fn direction(face: usize, a: f64, b: f64) -> DVec3 {
        let exr = match face {
            0 => DVec3::new(1.0, -b, a),
            1 => DVec3::new(-1.0, -b, -a),
            2 => DVec3::new(a, 1.0, -b),
            3 => DVec3::new(a, -1.0, b),
            4 => DVec3::new(-a, -b, 1.0),
            _ => DVec3::new(a, -b, -1.0),
        };
        DVec3::new(exr.z, exr.x, exr.y)
    }

    /// The face and face-square point a rig-frame direction falls on, the inverse of
    /// [`CubeMap::direction`]; ties between faces go as OpenEXR's `faceAndPixelPosition` sends
    /// them (x, then y, then z).
    pub fn face_point(d: DVec3) -> (usize, f64, f64) {
        let e = DVec3::new(d.y, d.z, d.x);
        let (ax, ay, az) = (e.x.abs(), e.y.abs(), e.z.abs());
        if ax >= ay && ax >= az {
            if e.x > 0.0 {
                (0, e.z / ax, -e.y / ax)
            } else {
                (1, -e.z / ax, -e.y / ax)
            }
        } else if ay >= az {
            if e.y > 0.0 {
                (2, e.x / ay, -e.z / ay)
            } else {
                (3, e.x / ay, e.z / ay)
            }
        } else if e.z > 0.0 {
            (4, -e.x / az, -e.y / az)
        } else {
            (5, e.x / az, -e.y / az)
        }
    }

    /// Pixel index of column `x`, row `y` of `face`.
    fn index(&self, face: usize, x: usize, y: usize) -> usize {
        (face * self.face + y) * self.face + x
    }
}

/// Solid angle of the face square `[0, a] × [0, b]` one unit from the cube's centre, signed.
fn corner_solid_angle(a: f64, b: f64) -> f64 {
    (a * b / (1.0 + a * a + b * b).sqrt()).atan()
}

impl Projected for CubeMap {
    fn pixel_solid_angles(&self) -> Vec<f64> {
        let n = self.face;
        let mut face = vec![0.0; n * n];
        for y in 0..n {
            let (b0, b1) = self.extent(y);
            for x in 0..n {
                let (a0, a1) = self.extent(x);
                face[y * n + x] =
                    corner_solid_angle(a1, b1) - corner_solid_angle(a0, b1) - corner_solid_angle(a1, b0) + corner_solid_angle(a0, b0);
            }
        }
        face.repeat(6)
    }

    // Twice per sub-texel (both passes of resample::to_latlong): left to the inliner, whether it
    // was inlined there changed with unrelated code, and a map's read time by a fifth.
    #[inline(always)]
    fn taps(&self, d: DVec3, solid_angles: &[f64]) -> Taps {
        let (face, a, b) = CubeMap::face_point(d);
        // Within the face: across an edge, the neighbouring face's pixel sees the same edge.
        let scale = 0.5 * (self.face - 1) as f64;
        grid_taps(((a + 1.0) * scale, (b + 1.0) * scale), (self.face, self.face), |x, y| self.index(face, x, y), solid_angles)
    }

    fn pixel_solid_angle_at(&self, d: DVec3) -> f64 {
        let (_, a, b) = CubeMap::face_point(d);
        let pitch = 2.0 / (self.face.max(2) - 1) as f64;
        // dΩ/dA = 1/(1 + a² + b²)^(3/2) on a face one unit from the centre.
        let q = 1.0 + a * a + b * b;
        pitch * pitch / (q * q.sqrt())
    }

    fn pixel_dir(&self, p: usize) -> DVec3 {
        let n = self.face;
        let (face, y, x) = (p / (n * n), p / n % n, p % n);
        CubeMap::direction(face, self.centre(x), self.centre(y)).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn faces_and_directions_are_inverse_and_match_openexr_axes() {
        for face in 0..6 {
            for (a, b) in [(0.1, 0.2), (-0.7, 0.3), (0.0, -0.95), (0.5, 0.5), (0.0, 0.0)] {
                let (f, a2, b2) = CubeMap::face_point(CubeMap::direction(face, a, b));
                assert_eq!(f, face);
                assert!((a - a2).abs() < 1e-12 && (b - b2).abs() < 1e-12);
            }
        }
        // Face centres: +X, −X, +Y, −Y, +Z, −Z of OpenEXR's frame, (z, x, y) in the rig's.
        let centres = [DVec3::Y, -DVec3::Y, DVec3::Z, -DVec3::Z, DVec3::X, -DVec3::X];
        for (face, centre) in centres.iter().enumerate() {
            assert_eq!(CubeMap::direction(face, 0.0, 0.0), *centre);
        }
        // The side faces have OpenEXR's +Y, the rig's zenith, at their top (b = −1).
        for face in [0, 1, 4, 5] {
            assert!(CubeMap::direction(face, 0.0, -1.0).z > 0.0);
        }
    }

    #[test]
    fn pixels_cover_the_sphere_once() {
        for n in [1, 2, 3, 16, 33] {
            let total: f64 = CubeMap::new(n).pixel_solid_angles().iter().sum();
            assert!((total / (4.0 * PI) - 1.0).abs() < 1e-12, "{n}: {total}");
        }
    }

    #[test]
    fn resampling_conserves_energy_and_keeps_a_uniform_map_uniform() {
        let cube = CubeMap::new(32);
        let omega = cube.pixel_solid_angles();
        let map = super::super::resample::to_latlong(&cube, cube.latlong_width(), &vec![[1.0f32, 2.0, 0.5]; omega.len()], &omega);
        assert_eq!((map.grid.width, map.grid.height), (128, 64));
        let out = map.energy();
        for (c, scale) in [(0, 1.0), (1, 2.0), (2, 0.5)] {
            assert!((out[c] / (4.0 * PI * scale) - 1.0).abs() < 1e-9, "{out:?}");
        }
        // Each pixel's energy goes to the sub-texels that sampled it, so texels ripple about the
        // uniform radiance by how well two sub-texels a side sample the pixels: a few percent.
        let off: Vec<f32> = map.pixels.iter().map(|p| (p[0] - 1.0).abs()).collect();
        let close = off.iter().filter(|&&e| e < 0.02).count() as f64 / off.len() as f64;
        let worst = off.iter().fold(0.0f32, |a, &b| a.max(b));
        assert!(close > 0.9 && worst < 0.07, "{close} of texels within 2%, the worst {worst} off");
    }
}
