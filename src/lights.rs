//! Stage 5, lights: each cluster of texels becomes a distant light l_i = {direction, solid
//! angle, irradiance} (Agarwal et al. 2003, §4.3), with the radiometry of REFERENCE.md:
//! E = Σ L_p·Ω_p per channel, Ω = Σ Ω_p, and the direction the energy-weighted mean of the
//! texels' mean directions, normalised.
//!
//! A light's size, for the writers that give lights one (sphere lights, sun angles, area
//! lights), is that of its core rather than of its cluster: a cluster that holds the sun and
//! some sky around it should cast the sun's sharp shadow. The core solid angle is Ω_core = 2 ×
//! the solid angle of the brightest texels that hold half the light's energy (the last texel
//! counted in part): for a light of uniform radiance it is Ω itself, for a sun of a few texels
//! in a wide cluster it is the sun's.

use crate::input::EnvMap;
use crate::sphere::angular_diameter;
use crate::units::luminance;
use glam::DVec3;

/// A distant light made from a set of texels, in the rig frame and the map's units.
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// Unit direction towards the light.
    pub direction: DVec3,
    /// Irradiance at normal incidence E = Σ L·Ω, RGB.
    pub irradiance: [f64; 3],
    /// Ω = Σ Ω_p, steradians.
    pub solid_angle: f64,
    /// Ω_core ≤ Ω, the solid angle of its core (module notes).
    pub core_solid_angle: f64,
    /// Index of the bright component the light was cut from.
    pub component: usize,
    /// The texels it stands for, ascending.
    pub texels: Vec<u32>,
}

impl Light {
    /// The light of `texels` (indices into `map`) of component `component`.
    pub fn from_texels(map: &EnvMap, texels: Vec<u32>, component: usize) -> Self {
        let (grid, table) = (map.grid, map.table());
        let mut irradiance = [0.0f64; 3];
        let mut solid_angle = 0.0;
        let mut weighted_dir = DVec3::ZERO;
        let mut area_dir = DVec3::ZERO;
        for &t in &texels {
            let (x, y) = (t as usize % grid.width, t as usize / grid.width);
            let omega = table.solid_angle(y);
            let l = map.pixels[t as usize].map(f64::from);
            let mean_dir = table.mean_dir(x, y);
            for c in 0..3 {
                irradiance[c] += l[c] * omega;
            }
            solid_angle += omega;
            weighted_dir += mean_dir * (luminance(l) * omega);
            area_dir += mean_dir * omega;
        }
        // A cluster of black texels (possible in ε mode on a near-black map) points at its
        // geometric centre instead.
        let direction = weighted_dir.try_normalize().or(area_dir.try_normalize()).unwrap_or(DVec3::Z);
        // The texels' patches tile the sphere, so Ω ≤ 4π; a light of every texel sums them to
        // 4π and can round past it by 1e-12 of it, which no rig file may claim.
        let solid_angle = solid_angle.min(4.0 * std::f64::consts::PI);
        let core_solid_angle = core_solid_angle(map, &texels).unwrap_or(solid_angle);
        Light { direction, irradiance, solid_angle, core_solid_angle, component, texels }
    }

    /// The rig's order: most power first, ties by first texel (deterministic).
    pub fn brightest_first(a: &Light, b: &Light) -> std::cmp::Ordering {
        b.power().total_cmp(&a.power()).then(a.texels[0].cmp(&b.texels[0]))
    }

    /// Luminance of the irradiance, the quantity lights are ranked by.
    #[must_use]
    pub fn power(&self) -> f64 {
        luminance(self.irradiance)
    }

    /// Angular diameter of a disk of the light's core solid angle, radians.
    #[must_use]
    pub fn angular_diameter(&self) -> f64 {
        angular_diameter(self.core_solid_angle)
    }

    /// Mean radiance E/Ω, RGB.
    #[must_use]
    pub fn radiance(&self) -> [f64; 3] {
        self.irradiance.map(|e| e / self.solid_angle)
    }
}

/// Ω_core of `texels` (module notes); `None` if they hold no light.
fn core_solid_angle(map: &EnvMap, texels: &[u32]) -> Option<f64> {
    let grid = map.grid;
    let mut by_radiance: Vec<(f64, f64)> = texels
        .iter()
        .map(|&t| (luminance(map.pixels[t as usize].map(f64::from)), map.table().solid_angle(t as usize / grid.width)))
        .collect();
    by_radiance.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
    let half = 0.5 * by_radiance.iter().map(|(y, omega)| y * omega).sum::<f64>();
    if half.is_nan() || half <= 0.0 {
        return None;
    }
    let (mut energy, mut omega) = (0.0, 0.0);
    for (y, o) in by_radiance {
        if energy + y * o >= half {
            return Some(2.0 * (omega + (half - energy) / y));
        }
        energy += y * o;
        omega += o;
    }
    Some(2.0 * omega)
}
