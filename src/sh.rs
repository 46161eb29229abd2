//! Real spherical harmonics, for the residual illumination (Agarwal et al. 2003, §5; Ramamoorthi
//! and Hanrahan 2001, "An Efficient Representation for Irradiance Environment Maps").
//!
//! Basis: real, orthonormal over the sphere (∫ Y_i Y_j dω = δ_ij), without the Condon–Shortley
//! phase, in the rig frame (z up, φ = atan2(y, x)), indexed `l·(l + 1) + m`:
//! Y_l0 = K_l0 P_l^0(z), Y_lm = √2 K_lm P_l^m(z) cos(mφ), Y_l,−m = √2 K_lm P_l^m(z) sin(mφ),
//! with K_lm = √((2l + 1)/4π · (l − m)!/(l + m)!). For l ≤ 2 these are exactly the polynomials
//! of Ramamoorthi and Hanrahan (0.282095, 0.488603 y, 0.488603 z, 0.488603 x, 1.092548 xy, …).
//!
//! We evaluate P_l^m(z)·cos(mφ) as Q_l^m(z)·Re((x + iy)^m), where Q_l^m = P_l^m / sin^m θ is a
//! polynomial (pbrt-v3's `SHEvaluate` uses the same split), so no trigonometry per texel.

use glam::DVec3;
use std::f64::consts::PI;

/// Number of coefficients of an expansion up to order `order` (band `order` included).
#[must_use]
pub const fn coefficient_count(order: usize) -> usize {
    (order + 1) * (order + 1)
}

/// Index of coefficient (l, m).
#[must_use]
pub const fn index(l: usize, m: isize) -> usize {
    ((l * (l + 1)) as isize + m) as usize
}

/// Q_l^m(z) = P_l^m(z) / (1 − z²)^{m/2} for 0 ≤ m ≤ l ≤ order, no Condon–Shortley phase,
/// by the standard recurrences in l: Q_m^m = (2m − 1)!!, Q_{m+1}^m = (2m + 1) z Q_m^m,
/// (l − m) Q_l^m = (2l − 1) z Q_{l−1}^m − (l + m − 1) Q_{l−2}^m.
fn legendre_q(order: usize, z: f64, out: &mut [f64]) {
    let stride = order + 1;
    let mut double_factorial = 1.0;
    for m in 0..=order {
        if m > 0 {
            double_factorial *= (2 * m - 1) as f64;
        }
        out[m * stride + m] = double_factorial;
        if m < order {
            out[m * stride + m + 1] = (2 * m + 1) as f64 * z * double_factorial;
        }
        for l in m + 2..=order {
            out[m * stride + l] =
                ((2 * l - 1) as f64 * z * out[m * stride + l - 1] - (l + m - 1) as f64 * out[m * stride + l - 2]) / (l - m) as f64;
        }
    }
}

/// K_lm·(√2 for m > 0), the factor in front of Q_l^m, laid out like [`legendre_q`].
fn normalisation(order: usize) -> Vec<f64> {
    let stride = order + 1;
    let mut k = vec![0.0; stride * stride];
    for m in 0..=order {
        for l in m..=order {
            // (l − m)! / (l + m)! as a product, to stay finite for high orders.
            let ratio: f64 = (l - m + 1..=l + m).map(|i| 1.0 / i as f64).product();
            let klm = ((2 * l + 1) as f64 / (4.0 * PI) * ratio).sqrt();
            k[m * stride + l] = if m == 0 { klm } else { std::f64::consts::SQRT_2 * klm };
        }
    }
    k
}

/// Evaluates every basis function up to `order` at unit direction `d` into `out`.
pub fn evaluate(order: usize, d: DVec3, out: &mut [f64]) {
    let stride = order + 1;
    let mut q = vec![0.0; stride * stride];
    legendre_q(order, d.z, &mut q);
    let k = normalisation(order);
    // (x + iy)^m = sin^m θ · e^{imφ}.
    let (mut re, mut im) = (1.0, 0.0);
    for m in 0..=order {
        for l in m..=order {
            let f = k[m * stride + l] * q[m * stride + l];
            if m == 0 {
                out[index(l, 0)] = f * re;
            } else {
                out[index(l, m as isize)] = f * re;
                out[index(l, -(m as isize))] = f * im;
            }
        }
        (re, im) = (re * d.x - im * d.y, re * d.y + im * d.x);
    }
}

/// Â_l, the convolution of the clamped cosine with band l, so that irradiance
/// E(n) = Σ Â_l L_lm Y_lm(n) (Ramamoorthi and Hanrahan 2001, eq. 8–9): Â_0 = π, Â_1 = 2π/3,
/// Â_l = 0 for odd l > 1, and for even l, 2π (−1)^{l/2 − 1} / ((l + 2)(l − 1)) · l! / (2^l (l/2)!²).
#[must_use]
pub fn cosine_lobe_band(l: usize) -> f64 {
    match l {
        0 => PI,
        1 => 2.0 * PI / 3.0,
        l if l % 2 == 1 => 0.0,
        l => {
            let half = l / 2;
            // l! / (2^l (l/2)!²) as a product, stable for any l.
            let ratio: f64 = (1..=half).map(|i| (half + i) as f64 / (4.0 * i as f64)).product();
            let sign = if half % 2 == 1 { 1.0 } else { -1.0 };
            2.0 * PI * sign / ((l + 2) as f64 * (l - 1) as f64) * ratio
        }
    }
}

/// Irradiance at normal `n` from radiance coefficients of order `order` (RGB).
#[must_use]
pub fn irradiance(order: usize, coefficients: &[[f64; 3]], n: DVec3) -> [f64; 3] {
    let mut y = vec![0.0; coefficient_count(order)];
    evaluate(order, n, &mut y);
    let mut e = [0.0; 3];
    for l in 0..=order {
        let a = cosine_lobe_band(l);
        for m in -(l as isize)..=l as isize {
            let i = index(l, m);
            for c in 0..3 {
                e[c] += a * coefficients[i][c] * y[i];
            }
        }
    }
    e
}

/// Radiance of the expansion at the direction whose basis values ([`evaluate`]) are `y` (RGB).
#[must_use]
pub fn expand(y: &[f64], coefficients: &[[f64; 3]]) -> [f64; 3] {
    let mut l = [0.0; 3];
    for (yi, ci) in y.iter().zip(coefficients) {
        for c in 0..3 {
            l[c] += yi * ci[c];
        }
    }
    l
}

/// Projects a lat-long map onto the basis: L_lm = Σ L(d_p) Y_lm(d_p) Ω_p over texel centres.
///
/// `radiance_of(x, y)` gives the radiance to project (zero where a light took the texel).
/// Work is factored by row: Σ_x L·Re((x + iy)^m) = sin^m θ Σ_x L cos(mφ_x), so a texel costs
/// 2·(order + 1) multiply-adds per channel. Rows are summed in order: the result does not depend
/// on the thread count.
pub fn project_latlong(order: usize, grid: crate::sphere::LatLong, radiance_of: impl Fn(usize, usize) -> [f32; 3] + Sync) -> Vec<[f64; 3]> {
    use rayon::prelude::*;
    let stride = order + 1;
    let k = normalisation(order);
    // cos(mφ_x), sin(mφ_x) for every column.
    let trig: Vec<(f64, f64)> = (0..grid.width)
        .flat_map(|x| {
            let phi = (0.5 - (x as f64 + 0.5) / grid.width as f64) * std::f64::consts::TAU;
            (0..=order).map(move |m| ((m as f64 * phi).cos(), (m as f64 * phi).sin()))
        })
        .collect();
    let rows: Vec<Vec<[f64; 3]>> = (0..grid.height)
        .into_par_iter()
        .map(|y| {
            let mut a = vec![[0.0f64; 3]; stride];
            let mut b = vec![[0.0f64; 3]; stride];
            for x in 0..grid.width {
                let l = radiance_of(x, y);
                if l == [0.0; 3] {
                    continue;
                }
                let t = &trig[x * stride..(x + 1) * stride];
                for m in 0..=order {
                    for c in 0..3 {
                        a[m][c] += l[c] as f64 * t[m].0;
                        b[m][c] += l[c] as f64 * t[m].1;
                    }
                }
            }
            let polar = std::f64::consts::PI * (y as f64 + 0.5) / grid.height as f64;
            let (sin_t, z) = polar.sin_cos();
            let mut q = vec![0.0; stride * stride];
            legendre_q(order, z, &mut q);
            let omega = grid.texel_solid_angle(y);
            let mut coeffs = vec![[0.0f64; 3]; coefficient_count(order)];
            let mut sin_m = 1.0;
            for m in 0..=order {
                for l in m..=order {
                    let f = k[m * stride + l] * q[m * stride + l] * sin_m * omega;
                    for c in 0..3 {
                        coeffs[index(l, m as isize)][c] += f * a[m][c];
                        if m > 0 {
                            coeffs[index(l, -(m as isize))][c] += f * b[m][c];
                        }
                    }
                }
                sin_m *= sin_t;
            }
            coeffs
        })
        .collect();
    let mut total = vec![[0.0f64; 3]; coefficient_count(order)];
    for row in rows {
        for (t, r) in total.iter_mut().zip(row) {
            for c in 0..3 {
                t[c] += r[c];
            }
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sphere::LatLong;

    #[test]
    fn order_two_matches_ramamoorthi_hanrahan() {
        let d = DVec3::new(0.3, -0.5, 0.7).normalize();
        let mut y = [0.0; 9];
        evaluate(2, d, &mut y);
        let (x, yy, z) = (d.x, d.y, d.z);
        let expected = [
            0.282095,
            0.488603 * yy,
            0.488603 * z,
            0.488603 * x,
            1.092548 * x * yy,
            1.092548 * yy * z,
            0.315392 * (3.0 * z * z - 1.0),
            1.092548 * x * z,
            0.546274 * (x * x - yy * yy),
        ];
        for (a, b) in y.iter().zip(expected) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
    }

    #[test]
    fn basis_is_orthonormal_up_to_order_six() {
        let order = 6;
        let n = coefficient_count(order);
        let grid = LatLong::new(512, 256);
        let mut gram = vec![0.0; n * n];
        let mut y = vec![0.0; n];
        for row in 0..grid.height {
            let omega = grid.texel_solid_angle(row);
            for col in 0..grid.width {
                evaluate(order, grid.texel_dir(col, row), &mut y);
                for i in 0..n {
                    for j in 0..n {
                        gram[i * n + j] += y[i] * y[j] * omega;
                    }
                }
            }
        }
        for i in 0..n {
            for j in 0..n {
                let expected = if i == j { 1.0 } else { 0.0 };
                assert!((gram[i * n + j] - expected).abs() < 2e-3, "({i},{j}) {}", gram[i * n + j]);
            }
        }
    }

    #[test]
    fn row_factored_projection_equals_direct_projection() {
        let order = 4;
        let grid = LatLong::new(64, 32);
        let f = |x: usize, y: usize| [(x * 7 % 13) as f32, (y % 5) as f32, ((x + y) % 3) as f32];
        let fast = project_latlong(order, grid, f);
        let mut slow = vec![[0.0; 3]; coefficient_count(order)];
        let mut yb = vec![0.0; coefficient_count(order)];
        for y in 0..grid.height {
            for x in 0..grid.width {
                evaluate(order, grid.texel_dir(x, y), &mut yb);
                let l = f(x, y);
                for i in 0..yb.len() {
                    for c in 0..3 {
                        slow[i][c] += l[c] as f64 * yb[i] * grid.texel_solid_angle(y);
                    }
                }
            }
        }
        for (a, b) in fast.iter().zip(&slow) {
            for c in 0..3 {
                assert!((a[c] - b[c]).abs() < 1e-9 * (1.0 + b[c].abs()));
            }
        }
    }

    #[test]
    fn uniform_radiance_gives_irradiance_pi() {
        let grid = LatLong::new(128, 64);
        let coeffs = project_latlong(2, grid, |_, _| [1.0, 2.0, 3.0]);
        let e = irradiance(2, &coeffs, DVec3::new(0.2, 0.3, -0.9).normalize());
        for (c, want) in e.iter().zip([PI, 2.0 * PI, 3.0 * PI]) {
            // Midpoint quadrature leaves O(1/H²) in the l = 2 band.
            assert!((c / want - 1.0).abs() < 1e-3, "{c} vs {want}");
        }
        assert!((cosine_lobe_band(2) - PI / 4.0).abs() < 1e-12);
        assert!((cosine_lobe_band(4) + PI / 24.0).abs() < 1e-12);
    }
}
