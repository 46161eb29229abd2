//! The residual in the forms targets can take, made from its SH coefficients alone:
//! a small lat-long image, for environment lights (Blender world, UsdLux DomeLight, POV-Ray
//! sky_sphere, Mitsuba envmap), and a few fill directional lights, for targets without one
//! (glTF, POV-Ray by default).
//!
//! Both conserve the residual's energy exactly: the SH radiance is made non-negative while
//! keeping its low-order expansion (alternating projections, see `evaluate`), and the result is
//! scaled per channel so that Σ L·Ω equals `residual.energy`.

use crate::rig::Rig;
use crate::sh;
use crate::sphere::LatLong;
use crate::units::luminance;
use glam::DVec3;

/// Radiance of the residual on a `width × width/2` lat-long grid, energy-exact (module notes).
pub fn image(rig: &Rig, width: usize) -> (LatLong, Vec<[f32; 3]>) {
    let grid = LatLong::new(width.max(2), width.max(2) / 2);
    let radiance = evaluate(rig, grid);
    let pixels = radiance.iter().map(|l| l.map(|c| c as f32)).collect();
    (grid, pixels)
}

/// The residual image as the side file a writer ships: `(file name, OpenEXR bytes)`; `None`
/// for an empty residual, which writers leave out altogether.
pub fn image_file(rig: &Rig, options: &super::Options) -> crate::Result<Option<(String, Vec<u8>)>> {
    if rig.residual.is_empty() {
        return Ok(None);
    }
    let (grid, pixels) = image(rig, options.residual_width);
    Ok(Some((options.residual_image_name(), crate::output::encode_exr(grid.width, grid.height, &pixels)?)))
}

/// Rounds of [`evaluate`]'s alternating projections.
const PROJECTIONS: usize = 24;

/// Non-negative radiance at every texel whose SH expansion up to the residual's order matches
/// the residual's coefficients as closely as non-negativity allows, scaled so that Σ L·Ω equals
/// the residual energy exactly.
///
/// A truncated expansion rings negative; cutting the negative lobes alone would add energy there
/// and, once rescaled, move light away from where the expansion put it (+1% on the studio map
/// in Cycles). So the image alternates between the two convex sets (von Neumann's alternating
/// projections): add back what its own projection lacks of the coefficients, then cut the
/// negatives, [`PROJECTIONS`] times.
fn evaluate(rig: &Rig, grid: LatLong) -> Vec<[f64; 3]> {
    let r = &rig.residual;
    // Every projection evaluates the basis at the same texels: tabulate it once.
    let n = sh::coefficient_count(r.sh_order);
    let mut basis = vec![0.0; grid.len() * n];
    for (i, y) in basis.chunks_exact_mut(n).enumerate() {
        sh::evaluate(r.sh_order, grid.texel_dir(i % grid.width, i / grid.width), y);
    }
    let radiance_of = |coefficients: &[[f64; 3]], i: usize| sh::expand(&basis[i * n..(i + 1) * n], coefficients);
    let mut radiance: Vec<[f64; 3]> = (0..grid.len()).map(|i| radiance_of(&r.coefficients, i).map(|c| c.max(0.0))).collect();
    for _ in 0..PROJECTIONS {
        let current = sh::project_latlong(r.sh_order, grid, |x, y| radiance[grid.index(x, y)].map(|c| c as f32));
        let missing: Vec<[f64; 3]> =
            r.coefficients.iter().zip(&current).map(|(want, have)| std::array::from_fn(|c| want[c] - have[c])).collect();
        for (i, l) in radiance.iter_mut().enumerate() {
            let add = radiance_of(&missing, i);
            for c in 0..3 {
                l[c] = (l[c] + add[c]).max(0.0);
            }
        }
    }
    let mut sum = [0.0f64; 3];
    for (i, l) in radiance.iter().enumerate() {
        let omega = grid.texel_solid_angle(i / grid.width);
        for c in 0..3 {
            sum[c] += l[c] * omega;
        }
    }
    let scale: [f64; 3] = std::array::from_fn(|c| if sum[c] > 0.0 { r.energy[c] / sum[c] } else { 0.0 });
    for l in &mut radiance {
        for c in 0..3 {
            l[c] *= scale[c];
        }
    }
    radiance
}

/// A fill light: a direction towards it and its irradiance E, rig frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fill {
    /// Unit direction towards the light.
    pub direction: DVec3,
    /// Irradiance at normal incidence, RGB.
    pub irradiance: [f64; 3],
}

/// The most fill lights `--fill-lights` takes: the residual is evaluated on 128 × 64 texels for
/// them, so more cells would mostly be empty (and a billion would take three arrays of 24 GB).
pub const MAX_FILL_LIGHTS: usize = 4096;

/// `count` fill lights for the residual: the sphere is cut into the nearest-point cells of
/// `count` Fibonacci-sphere points, each cell's residual energy becomes one light at the cell's
/// energy-weighted mean direction. Cells without energy give no light.
pub fn fill_lights(rig: &Rig, count: usize) -> Vec<Fill> {
    if count == 0 || rig.residual.is_empty() {
        return Vec::new();
    }
    let grid = LatLong::new(128, 64);
    let radiance = evaluate(rig, grid);
    let centres = fibonacci_sphere(count);
    let mut energy = vec![[0.0f64; 3]; count];
    let mut weighted = vec![DVec3::ZERO; count];
    for (i, l) in radiance.iter().enumerate() {
        let (x, y) = (i % grid.width, i / grid.width);
        let d = grid.texel_dir(x, y);
        let omega = grid.texel_solid_angle(y);
        let nearest = (0..count).max_by(|&a, &b| centres[a].dot(d).total_cmp(&centres[b].dot(d)).then(b.cmp(&a))).expect("count > 0");
        for c in 0..3 {
            energy[nearest][c] += l[c] * omega;
        }
        weighted[nearest] += grid.texel_mean_dir(x, y) * (luminance(*l) * omega);
    }
    energy
        .into_iter()
        .zip(weighted)
        .filter(|(e, _)| luminance(*e) > 0.0)
        .map(|(irradiance, w)| Fill { direction: w.normalize(), irradiance })
        .collect()
}

/// `n` nearly uniform directions: the Fibonacci (golden-angle) spiral.
pub fn fibonacci_sphere(n: usize) -> Vec<DVec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let phi = golden * i as f64;
            DVec3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .collect()
}
