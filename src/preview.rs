//! A small deterministic CPU renderer of the canonical test scene — a white diffuse sphere
//! (albedo 0.8, radius 1, centre (0, 0, 1)) resting on a diffuse ground plane (albedo 0.8,
//! z = 0), seen from above at an angle, as samples/scene.pov and the round-trip tests build
//! it — lit by distant lights only, with shadow rays against the analytic sphere and plane.
//! Outgoing radiance is ρ/π · Σ E·max(0, n·d) over the visible lights (plus an unshadowed
//! ambient for a rig's SH residual). No sampling, so differences are the rig's error, not noise.
//!
//! The reference lights the scene from every texel of the map, area-downsampled to at most
//! 256×128 with its energy conserved exactly, each pooled texel at its texels' energy-weighted
//! mean direction. A rig's lights are points, or, soft, each spread over its own texels the same
//! way.

use crate::input::EnvMap;
use crate::rig::Rig;
use crate::sh;
use crate::sphere::LatLong;
use crate::units::luminance;
use glam::{DVec3, Vec3};
use rayon::prelude::*;

/// Albedo of both surfaces.
pub const ALBEDO: f64 = 0.8;
const SPHERE_CENTRE: Vec3 = Vec3::new(0.0, 0.0, 1.0);
const EYE: DVec3 = DVec3::new(0.0, -4.2, 3.2);
const TARGET: DVec3 = DVec3::new(0.0, 0.0, 0.6);
const FOV_DEG: f64 = 40.0;

/// A luminance image, row-major from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Luminance of each pixel.
    pub pixels: Vec<f32>,
}

struct Surface {
    point: Vec3,
    normal: Vec3,
}

/// Where the camera ray through pixel `(x, y)` first meets the scene.
fn hit(width: usize, height: usize, x: usize, y: usize) -> Option<Surface> {
    let forward = (TARGET - EYE).normalize();
    let right = forward.cross(DVec3::Z).normalize();
    let up = right.cross(forward);
    let half = (FOV_DEG.to_radians() * 0.5).tan();
    let aspect = width as f64 / height as f64;
    let sx = ((x as f64 + 0.5) / width as f64 * 2.0 - 1.0) * half * aspect;
    let sy = (1.0 - (y as f64 + 0.5) / height as f64 * 2.0) * half;
    let dir = (forward + right * sx + up * sy).normalize().as_vec3();
    let eye = EYE.as_vec3();
    let sphere_t = ray_sphere(eye, dir);
    let plane_t = if dir.z < 0.0 { Some(-eye.z / dir.z) } else { None };
    match (sphere_t, plane_t) {
        (Some(ts), Some(tp)) if ts < tp => Some(on_sphere(eye + dir * ts)),
        (Some(ts), None) => Some(on_sphere(eye + dir * ts)),
        (_, Some(tp)) => Some(Surface { point: eye + dir * tp, normal: Vec3::Z }),
        _ => None,
    }
}

fn on_sphere(p: Vec3) -> Surface {
    Surface { point: p, normal: (p - SPHERE_CENTRE).normalize() }
}

/// Nearest positive hit of a ray with the unit sphere.
fn ray_sphere(origin: Vec3, dir: Vec3) -> Option<f32> {
    let oc = origin - SPHERE_CENTRE;
    let b = oc.dot(dir);
    let c = oc.length_squared() - 1.0;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 1e-4).then_some(t)
}

/// True if the light direction `d` is blocked at surface point `s`.
fn shadowed(s: &Surface, d: Vec3) -> bool {
    let origin = s.point + s.normal * 1e-3;
    if d.z < 0.0 && origin.z > 1e-3 {
        return true; // the ground blocks every ray going down from above it
    }
    ray_sphere(origin, d).is_some()
}

/// Distant lights as (direction, luminance energy).
type Lights = Vec<(Vec3, f32)>;

fn render(width: usize, height: usize, lights: &Lights, ambient: &(dyn Fn(DVec3) -> f64 + Sync)) -> Image {
    let pixels = (0..width * height)
        .into_par_iter()
        .map(|i| match hit(width, height, i % width, i / width) {
            None => 0.0,
            Some(s) => {
                let direct: f32 = lights
                    .iter()
                    .map(|&(d, e)| {
                        let cos = s.normal.dot(d);
                        if cos > 0.0 && !shadowed(&s, d) {
                            e * cos
                        } else {
                            0.0
                        }
                    })
                    .sum();
                ((ALBEDO / std::f64::consts::PI) * (direct as f64 + ambient(s.normal.as_dvec3()))) as f32
            }
        })
        .collect();
    Image { width, height, pixels }
}

/// The scene lit by every texel of the map, downsampled to at most 256×128 with energy conserved.
pub fn render_reference(map: &PooledMap, width: usize, height: usize) -> Image {
    render(width, height, &map.sources(0..map.map.grid.len(), 1.0), &|_| 0.0)
}

/// The scene lit by `rig`: its lights with shadows, its SH residual as unshadowed ambient.
pub fn render_rig(rig: &Rig, width: usize, height: usize) -> Image {
    let lights: Lights = rig.lights.iter().map(|l| (DVec3::from_array(l.direction).as_vec3(), luminance(l.irradiance) as f32)).collect();
    render(width, height, &lights, &residual_ambient(rig))
}

/// The scene lit by `rig` with soft lights: each light's E spread over its own texels of the map
/// (`texels`, in the rig's order, from crate::pipeline::extract_with_texels) in proportion to
/// their energy and downsampled as the reference is, so that what is left against the reference
/// is the residual's missing shadows and, for importance samples, their weights.
pub fn render_rig_soft(rig: &Rig, pooled: &PooledMap, texels: &[Vec<u32>], width: usize, height: usize) -> Image {
    let map = pooled.map;
    let lights: Lights = rig
        .lights
        .par_iter()
        .zip(texels)
        .flat_map_iter(|(light, texels)| {
            let own: f64 = texels.iter().map(|&t| map.texel_energy(t as usize)).sum();
            let scale = if own > 0.0 { luminance(light.irradiance) / own } else { 0.0 };
            pooled.sources(texels.iter().map(|&t| t as usize), scale)
        })
        .collect();
    render(width, height, &lights, &residual_ambient(rig))
}

/// A map as the previews light with it: downsampled to at most 256 wide, each pooled texel at
/// the energy-weighted mean of its texels' directions, as a light is. Made once per map: the
/// reference and every soft preview share it. (At the pooled texel's centre a lamp 5°
/// above the horizon moved by up to half a pooled texel, and the plane's irradiance from it by
/// 14%: on blender-data_studio and blender-data_sunrise the reference came out 1% darker than
/// Cycles' render of the map, and the point-light previews' render error at 256 lights on the
/// sunrise 1.25% instead of 0.35%.)
pub struct PooledMap<'a> {
    map: &'a EnvMap,
    factor: usize,
    small: LatLong,
    dirs: Vec<Vec3>,
}

impl<'a> PooledMap<'a> {
    /// Pools `map`.
    pub fn new(map: &'a EnvMap) -> Self {
        let grid = map.grid;
        let factor = (grid.width / 256).max(1);
        let small = LatLong::new(grid.width / factor, (grid.height / factor).max(1));
        let mut pooled = PooledMap { map, factor, small, dirs: Vec::new() };
        let mut weighted = vec![DVec3::ZERO; small.len()];
        for i in 0..grid.len() {
            weighted[pooled.pooled(i)] += map.table().dir_of(i) * map.texel_energy(i).max(0.0);
        }
        pooled.dirs = (0..small.len())
            .map(|t| crate::partition::direction_of(weighted[t], small.texel_dir(t % small.width, t / small.width)))
            .collect();
        pooled
    }

    /// The pooled texel that holds texel `i` of the map.
    fn pooled(&self, i: usize) -> usize {
        let (x, y) = (i % self.map.grid.width, i / self.map.grid.width);
        (y / self.factor).min(self.small.height - 1) * self.small.width + (x / self.factor).min(self.small.width - 1)
    }

    /// Sources of the map's `texels` (Y·Ω each, times `scale`): one per pooled texel, at its
    /// direction, so that the sources of a partition of the map sum to the reference's.
    fn sources(&self, texels: impl Iterator<Item = usize>, scale: f64) -> Lights {
        let mut energy = vec![0.0f64; self.small.len()];
        for i in texels {
            energy[self.pooled(i)] += self.map.texel_energy(i);
        }
        (0..self.small.len()).filter(|&t| energy[t] > 0.0).map(|t| (self.dirs[t], (energy[t] * scale) as f32)).collect()
    }
}

/// The irradiance of `rig`'s SH residual, the ambient no shadow blocks.
fn residual_ambient(rig: &Rig) -> impl Fn(DVec3) -> f64 + Sync + '_ {
    let r = &rig.residual;
    move |n| luminance(sh::irradiance(r.sh_order, &r.coefficients, n))
}

/// Mean |a − b| over mean(b), over all pixels: the rendered-image error of the fidelity report.
pub fn relative_error(a: &Image, b: &Image) -> f64 {
    let mean: f64 = b.pixels.iter().map(|&v| v as f64).sum::<f64>() / b.pixels.len() as f64;
    let diff: f64 = a.pixels.iter().zip(&b.pixels).map(|(&x, &y)| (x as f64 - y as f64).abs()).sum::<f64>() / b.pixels.len() as f64;
    if mean > 0.0 {
        diff / mean
    } else {
        0.0
    }
}

/// 8-bit sRGB grey of a luminance image, scaled so that `white` maps to 1.
pub fn to_srgb(image: &Image, white: f32) -> Vec<u8> {
    image.pixels.iter().map(|&v| crate::units::srgb8((v / white) as f64)).collect()
}

/// The error at which a heatmap turns yellow, relative to the reference's mean; red at half.
pub const HEATMAP_FULL_SCALE: f64 = 0.10;

/// What a heatmap's colours mean, for the pictures' legends and reports.
pub fn heatmap_scale() -> String {
    let percent = 100.0 * HEATMAP_FULL_SCALE;
    format!("black 0, red {}%, yellow {}% of the reference's mean", percent / 2.0, percent)
}

/// An error heatmap as RGB: |a − b| / mean(b), black at 0, red at half [`HEATMAP_FULL_SCALE`],
/// yellow at it and over.
pub fn heatmap(a: &Image, b: &Image) -> Vec<[u8; 3]> {
    let mean = b.pixels.iter().map(|&v| v as f64).sum::<f64>() / b.pixels.len() as f64;
    a.pixels
        .iter()
        .zip(&b.pixels)
        .map(|(&x, &y)| {
            let e = if mean > 0.0 { ((x - y).abs() as f64 / mean / HEATMAP_FULL_SCALE).clamp(0.0, 1.0) } else { 0.0 };
            let r = (2.0 * e).min(1.0);
            let g = (2.0 * e - 1.0).max(0.0);
            [(r * 255.0) as u8, (g * 255.0) as u8, 0]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sun_overhead_lights_the_plane_to_rho_e_over_pi_and_the_sphere_casts_a_shadow() {
        let lights = vec![(Vec3::Z, 3.0f32)];
        let image = render(64, 48, &lights, &|_| 0.0);
        let lit = image.pixels.iter().cloned().fold(0.0, f32::max);
        assert!((lit as f64 - ALBEDO * 3.0 / std::f64::consts::PI).abs() < 1e-4, "{lit}");
        // The shadow under the sphere is hidden by the sphere itself when looking down; from the
        // side, light from +X leaves a shadow on the plane at −X.
        let image = render(64, 48, &vec![(Vec3::new(1.0, 0.0, 0.3).normalize(), 3.0)], &|_| 0.0);
        assert!(image.pixels.iter().filter(|&&v| v == 0.0).count() > 100, "a shadow and an unlit side");
    }

    #[test]
    fn the_reference_puts_a_low_lamp_where_its_texels_are() {
        // A 1024 × 512 map (pooled 4 × 4) dark but for a lamp of one texel 5.4° above the
        // horizon, at a corner of its pooled texel: the reference is the lamp as a point light
        // at its texel's direction. At the pooled texel's centre the lamp sat 0.5° lower.
        let grid = LatLong::new(1024, 512);
        let lamp = 240 * grid.width + 100;
        let pixels = (0..grid.len()).map(|i| if i == lamp { [5000.0; 3] } else { [0.0; 3] }).collect();
        let map = EnvMap::new(grid.width, grid.height, pixels);
        let reference = render_reference(&PooledMap::new(&map), 48, 48);
        let point = render(48, 48, &vec![(map.table().dir_of(lamp).as_vec3(), map.texel_energy(lamp) as f32)], &|_| 0.0);
        assert!(relative_error(&reference, &point) < 1e-4, "{}", relative_error(&reference, &point));
    }

    #[test]
    fn ambient_of_a_uniform_sky_gives_rho() {
        // Irradiance π (a uniform world of radiance 1) on every normal: radiance ρ everywhere hit.
        let image = render(16, 12, &Vec::new(), &|_| std::f64::consts::PI);
        let hit_pixels: Vec<f32> = image.pixels.iter().cloned().filter(|&v| v > 0.0).collect();
        assert!(!hit_pixels.is_empty());
        assert!(hit_pixels.iter().all(|&v| (v as f64 - ALBEDO).abs() < 1e-5));
    }
}
