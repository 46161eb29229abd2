//! Fidelity metrics of a rig against its map, defined exactly as the fidelity issue does so that
//! numbers compare across tools. Y is Rec. 709 luminance; lights count as distant lights with
//! their E; a residual a target cannot shadow (the SH ambient) counts as unoccludable.
//!
//! - Unshadowed irradiance: over 2562 Fibonacci-sphere normals n,
//!   E_map(n) = Σ_pixels Y·Ω·max(0, n·d), E_rig(n) = Σ_lights Y(E)·max(0, n·d) + E_residual(n);
//!   error = RMS(E_rig − E_map) / mean(E_map).
//! - Occlusion: 4000 fixed pseudo-random pairs of a normal n (uniform on the sphere) and a
//!   blocker cap (axis uniform on the hemisphere around n, angular radius uniform in 5°..60°);
//!   both sides sum only directions outside the cap; relative RMSE as above. It measures what a
//!   shadow edge sees, and punishes a bright source represented by too few lights.
//! - Energy ratio per channel: (lights + residual) / map.

use crate::input::EnvMap;
use crate::rig::Rig;
use crate::units::luminance;
use glam::{DVec3, Vec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Number of normals of the unshadowed metric.
pub const NORMALS: usize = 2562;
/// Number of (normal, cap) pairs of the occlusion metric.
pub const OCCLUSION_CASES: usize = 4000;
/// Seed of the occlusion cases' generator (SplitMix64).
pub const SEED: u64 = 0x6c69_6768_7472_6967; // "lightrig"

/// The validation measure ([`Reference::validation`]): map width it pools to, normals, cases
/// and seed.
const VALIDATION_WIDTH: usize = 256;
const VALIDATION_NORMALS: usize = 642;
const VALIDATION_CASES: usize = 1000;
const UNSHADOWED_WEIGHT: f64 = 4.0;
const VALIDATION_SEED: u64 = 0x7661_6c69_6461_7465; // "validate"

/// A shading normal with a blocking cap.
#[derive(Clone, Copy, Debug)]
pub struct OcclusionCase {
    /// Unit normal.
    pub normal: DVec3,
    /// Unit axis of the blocking cap, in the normal's hemisphere.
    pub axis: DVec3,
    /// cos of the cap's angular radius: directions with d·axis above it are blocked.
    pub cos_radius: f64,
}

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny generator whose stream is fixed forever.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) with 53 bits.
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform on the unit sphere (Archimedes: z uniform, φ uniform).
    fn next_dir(&mut self) -> DVec3 {
        let z = 1.0 - 2.0 * self.next_f64();
        let phi = std::f64::consts::TAU * self.next_f64();
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// The fixed occlusion cases.
pub fn occlusion_cases() -> Vec<OcclusionCase> {
    cases_from(SEED, OCCLUSION_CASES)
}

/// `count` occlusion cases drawn from the stream of `seed`.
fn cases_from(seed: u64, count: usize) -> Vec<OcclusionCase> {
    let mut rng = SplitMix64(seed);
    (0..count)
        .map(|_| {
            let normal = rng.next_dir();
            let mut axis = rng.next_dir();
            if axis.dot(normal) < 0.0 {
                axis = -axis;
            }
            let radius = (5.0 + 55.0 * rng.next_f64()).to_radians();
            OcclusionCase { normal, axis, cos_radius: radius.cos() }
        })
        .collect()
}

/// Distant luminous sources: directions and luminance energies.
struct Sources {
    dirs: Vec<Vec3>,
    energy: Vec<f32>,
}

impl Sources {
    fn unshadowed(&self, n: DVec3) -> f64 {
        let n = n.as_vec3();
        self.dirs.iter().zip(&self.energy).map(|(d, e)| (e * n.dot(*d).max(0.0)) as f64).sum()
    }

    fn occluded(&self, case: &OcclusionCase) -> f64 {
        let (n, axis, c) = (case.normal.as_vec3(), case.axis.as_vec3(), case.cos_radius as f32);
        self.dirs
            .iter()
            .zip(&self.energy)
            .map(|(d, e)| if axis.dot(*d) > c { 0.0 } else { (e * n.dot(*d).max(0.0)) as f64 })
            .sum()
    }
}

/// The map's side of every metric, computed once and reused for every rig of that map.
pub struct Reference {
    normals: Vec<DVec3>,
    cases: Vec<OcclusionCase>,
    unshadowed: Vec<f64>,
    occluded: Vec<f64>,
    energy: [f64; 3],
}

impl Reference {
    /// Measures `map` with the metrics' own normals and cases (every texel with light in it is
    /// a source).
    pub fn new(map: &EnvMap) -> Self {
        let grid = map.grid;
        let (mut dirs, mut energy) = (Vec::new(), Vec::new());
        for i in 0..grid.len() {
            let y = map.texel_energy(i);
            if y > 0.0 {
                dirs.push(map.table().dir_of(i).as_vec3());
                energy.push(y as f32);
            }
        }
        let normals = crate::exporters::residual::fibonacci_sphere(NORMALS);
        Self::of(map, Sources { dirs, energy }, normals, occlusion_cases())
    }

    /// A cheaper, independent measure for choosing between rigs while making one (crate::pipeline):
    /// other normals and cases (their own seed, so the published metric stays a test the choice
    /// never saw), against the map pooled into blocks of about 1.4° (a source per block at the
    /// energy-weighted mean direction of its texels).
    pub fn validation(map: &EnvMap) -> Self {
        let grid = map.grid;
        let block = grid.width.div_ceil(VALIDATION_WIDTH).max(1);
        let (bw, bh) = (grid.width.div_ceil(block), grid.height.div_ceil(block));
        let mut sums = vec![(DVec3::ZERO, 0.0f64); bw * bh];
        for i in 0..grid.len() {
            let (x, y) = (i % grid.width, i / grid.width);
            let e = map.texel_energy(i);
            if e > 0.0 {
                let s = &mut sums[(y / block) * bw + x / block];
                s.0 += map.table().dir(x, y) * e;
                s.1 += e;
            }
        }
        let (dirs, energy) = sums.iter().filter(|s| s.1 > 0.0).map(|s| (s.0.normalize().as_vec3(), s.1 as f32)).unzip();
        let normals = crate::exporters::residual::fibonacci_sphere(VALIDATION_NORMALS);
        Self::of(map, Sources { dirs, energy }, normals, cases_from(VALIDATION_SEED, VALIDATION_CASES))
    }

    fn of(map: &EnvMap, sources: Sources, normals: Vec<DVec3>, cases: Vec<OcclusionCase>) -> Self {
        let unshadowed = normals.par_iter().map(|&n| sources.unshadowed(n)).collect();
        let occluded = cases.par_iter().map(|c| sources.occluded(c)).collect();
        Reference { normals, cases, unshadowed, occluded, energy: map.energy() }
    }

    /// Every metric of `rig` against this map.
    pub fn measure(&self, rig: &Rig) -> Metrics {
        let sources = Sources {
            dirs: rig.lights.iter().map(|l| DVec3::from_array(l.direction).as_vec3()).collect(),
            energy: rig.lights.iter().map(|l| luminance(l.irradiance) as f32).collect(),
        };
        let r = &rig.residual;
        let ambient = |n: DVec3| luminance(crate::sh::irradiance(r.sh_order, &r.coefficients, n));
        let (unshadowed, occlusion) = self.errors(&sources, &ambient);
        let total = |c: usize| rig.energy.lights[c] + rig.energy.residual[c];
        Metrics {
            unshadowed,
            occlusion,
            energy_ratio: std::array::from_fn(|c| if self.energy[c] > 0.0 { total(c) / self.energy[c] } else { 1.0 }),
        }
    }

    /// 4 × unshadowed plus occlusion error of distant `lights` (unit direction, luminance
    /// energy) alone: what they leave out counts as error.
    pub fn sources_error(&self, lights: &[(Vec3, f64)]) -> f64 {
        let sources = Sources { dirs: lights.iter().map(|l| l.0).collect(), energy: lights.iter().map(|l| l.1 as f32).collect() };
        let (unshadowed, occlusion) = self.errors(&sources, &|_| 0.0);
        UNSHADOWED_WEIGHT * unshadowed + occlusion
    }

    /// (unshadowed, occlusion) relative RMSE of `sources` plus an unoccludable `ambient`.
    fn errors(&self, sources: &Sources, ambient: &(dyn Fn(DVec3) -> f64 + Sync)) -> (f64, f64) {
        let unshadowed: Vec<f64> = self.normals.par_iter().map(|&n| sources.unshadowed(n) + ambient(n)).collect();
        let occluded: Vec<f64> = self.cases.par_iter().map(|c| sources.occluded(c) + ambient(c.normal)).collect();
        (relative_rmse(&unshadowed, &self.unshadowed), relative_rmse(&occluded, &self.occluded))
    }
}

/// RMS(a − b) / mean(b).
fn relative_rmse(a: &[f64], b: &[f64]) -> f64 {
    let n = b.len() as f64;
    let mean = b.iter().sum::<f64>() / n;
    let rms = (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / n).sqrt();
    if mean > 0.0 { rms / mean } else { 0.0 }
}

/// How close a rig is to its map.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Relative RMSE of unshadowed irradiance.
    pub unshadowed: f64,
    /// Relative RMSE of irradiance outside a blocking cap.
    pub occlusion: f64,
    /// (lights + residual) / map energy, per channel.
    pub energy_ratio: [f64; 3],
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn occlusion_cases_follow_their_definition() {
        let cases = occlusion_cases();
        assert_eq!(cases.len(), OCCLUSION_CASES);
        assert!(cases.iter().all(|c| c.axis.dot(c.normal) >= 0.0));
        let radii: Vec<f64> = cases.iter().map(|c| c.cos_radius.acos().to_degrees()).collect();
        assert!(radii.iter().all(|r| (5.0..=60.0).contains(r)));
        // Uniform normals: the mean is near the origin.
        let mean = cases.iter().fold(DVec3::ZERO, |a, c| a + c.normal) / cases.len() as f64;
        assert!(mean.length() < 0.05);
        // Fixed forever: the first case does not move.
        assert_eq!(occlusion_cases()[0].normal, cases[0].normal);
    }

    #[test]
    fn a_map_made_of_point_lights_is_its_own_perfect_rig() {
        // Every texel of a small map as its own light: both metrics vanish, but for the texel
        // centre (the metric's d) differing slightly from the texel centroid (a light's).
        let (w, h) = (64, 32);
        let map = EnvMap::new(w, h, (0..w * h).map(|i| [(i % 7) as f32 * 0.1, 0.5, 1.0]).collect());
        let loaded_rig = {
            let bytes = crate::input::pfm::encode(w, h, &map.pixels);
            let loaded = crate::input::load_bytes(&bytes, "t.pfm", &Default::default()).unwrap();
            let params = crate::pipeline::Params {
                lambda: -1e9,
                budget: crate::pipeline::Budget::Lights(w * h),
                ..Default::default()
            };
            crate::pipeline::extract(&loaded, &params, &|_| {}).unwrap()
        };
        let reference = Reference::new(&map);
        let m = reference.measure(&loaded_rig);
        assert!(m.unshadowed < 1e-3 && m.occlusion < 1e-3, "{m:?}");
    }
}
