//! Importance sampling, as a Monte Carlo renderer would: N texels drawn with probability
//! p = Y·Ω / Σ Y·Ω, each a light of irradiance L·Ω / (N·p). The draws are stratified,
//! u_i = (i + ½)/N through the energy CDF, so the rig is deterministic. Every light has the
//! same luminance Σ Y·Ω / N, so the total luminance is exact; colours are estimates.

use crate::input::EnvMap;
use crate::lights::Light;

/// N sampled lights (none for a black map).
pub fn lights(map: &EnvMap, n: usize) -> Vec<Light> {
    let grid = map.grid;
    let energy: Vec<f64> = (0..grid.len()).map(|i| map.texel_energy(i)).collect();
    let mut cdf = Vec::with_capacity(energy.len());
    let mut total = 0.0;
    for e in &energy {
        total += e;
        cdf.push(total);
    }
    if total <= 0.0 {
        return Vec::new();
    }
    (0..n)
        .map(|i| {
            let u = (i as f64 + 0.5) / n as f64 * total;
            let p = cdf.partition_point(|&c| c <= u).min(energy.len() - 1);
            let (x, y) = (p % grid.width, p / grid.width);
            let omega = grid.texel_solid_angle(y);
            let weight = total / (n as f64 * energy[p]);
            Light {
                direction: grid.texel_mean_dir(x, y).normalize(),
                irradiance: map.pixels[p].map(|c| c as f64 * omega * weight),
                solid_angle: omega,
                core_solid_angle: omega,
                component: 0,
                texels: vec![p as u32],
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::luminance;

    #[test]
    fn samples_carry_the_total_luminance_and_follow_energy() {
        let (w, h) = (32, 16);
        let mut pixels = vec![[1.0f32; 3]; w * h];
        pixels[8 * w + 3] = [1000.0; 3];
        let map = EnvMap::new(w, h, pixels);
        let lights = lights(&map, 64);
        assert_eq!(lights.len(), 64);
        let total: f64 = lights.iter().map(|l| l.power()).sum();
        assert!((total / luminance(map.energy()) - 1.0).abs() < 1e-9);
        let on_spot = lights.iter().filter(|l| l.texels == [(8 * w + 3) as u32]).count();
        assert!(on_spot > 10, "the bright texel draws many samples: {on_spot}");
    }
}
