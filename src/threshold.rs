//! Stage 2, threshold: the luminance level τ = μ + λσ above which a texel belongs to a light
//! (Agarwal et al. 2003, §4.1), with μ and σ the mean and standard deviation of luminance over
//! the sphere, weighted by solid angle: μ = Σ Y·Ω / 4π, σ² = Σ (Y − μ)²·Ω / 4π.

use crate::input::EnvMap;
use crate::units::luminance_f32;
use crate::{Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Solid-angle-weighted luminance statistics of a map and the threshold derived from them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Threshold {
    /// μ, the mean luminance over the sphere.
    pub mean: f64,
    /// σ, the standard deviation of luminance over the sphere.
    pub sigma: f64,
    /// λ, how many σ above the mean the threshold sits.
    pub lambda: f64,
    /// τ = μ + λσ.
    pub tau: f64,
}

impl Threshold {
    /// Measures μ and σ on `map` (two passes, for a σ that does not cancel) and sets τ; refuses
    /// a λ that is not finite or that puts τ past the largest number (it would be written as
    /// `null`, which no reader of a rig takes).
    pub fn measure(map: &EnvMap, lambda: f64) -> Result<Self> {
        if !lambda.is_finite() {
            return Err(Error::invalid("--lambda must be a finite number"));
        }
        let grid = map.grid;
        let weighted_sum = |f: &(dyn Fn(f64) -> f64 + Sync)| -> f64 {
            let rows: Vec<f64> = map
                .pixels
                .par_chunks_exact(grid.width)
                .enumerate()
                .map(|(y, row)| {
                    let s: f64 = row.iter().map(|p| f(luminance_f32(*p) as f64)).sum();
                    s * grid.texel_solid_angle(y)
                })
                .collect();
            rows.iter().sum::<f64>() / (4.0 * PI)
        };
        let mean = weighted_sum(&|y| y);
        let sigma = weighted_sum(&|y| (y - mean) * (y - mean)).sqrt();
        let tau = mean + lambda * sigma;
        if !tau.is_finite() {
            return Err(Error::invalid(format!(
                "--lambda {lambda:e} puts τ = μ + λσ past the largest number (σ = {sigma:.4e}): on this map |λ| must be below {:.3e}",
                f64::MAX / sigma
            )));
        }
        Ok(Threshold { mean, sigma, lambda, tau })
    }

    /// True for texels that belong to a light: luminance strictly above τ, so that a black or
    /// uniform map (σ = 0) has none.
    #[inline]
    pub fn is_above(&self, rgb: [f32; 3]) -> bool {
        luminance_f32(rgb) as f64 > self.tau
    }
}
