//! Convolution of a lat-long map of point energies with a zonal kernel, by spherical harmonics.
//!
//! For a kernel K(u·v) that depends only on the angle between two directions, the
//! Funk–Hecke theorem gives ∫ K(u·v) Y_lm(v) dv = k̂_l Y_lm(u) with
//! k̂_l = 2π ∫₋₁¹ K(t) P_l(t) dt, so h(u) = Σₜ eₜ K(u·pₜ) has coefficients h_lm = k̂_l f_lm,
//! f_lm = Σₜ eₜ conj(Y_lm(pₜ)). Truncated at degree L this is h for the band-limited kernel
//! K_L(t) = Σ_{l ≤ L} (2l + 1)/(4π) k̂_l P_l(t) ([`Kernel::band_limited_at`]), exactly, which
//! is what lets one transform replace a sum over every texel for every direction asked.
//!
//! K_L rounds off a kernel's cusp at zero, where a direction's own neighbours matter most, so
//! [`Field::at`] sums the points near d exactly with K and takes only the rest from the
//! transform, sampled at the lattice's cell centres and interpolated: without its near points
//! the field is smooth there. A kernel smooth enough that K_L is K needs no near sums, and its
//! field no points ([`Smooth`]).
//!
//! The transform is separable on the lattice: a Fourier sum along each row, then associated
//! Legendre sums down the columns. P̄_lm are the orthonormal associated Legendre functions
//! (Y_lm = P̄_lm(cos θ) e^{imφ}, without the Condon–Shortley phase, which analysis and synthesis
//! would cancel), by the standard three-term recurrence in l.

use crate::sphere;
use glam::DVec3;
use rayon::prelude::*;
use rustfft::{num_complex::Complex, FftPlanner};
use std::f64::consts::{PI, TAU};

/// A zonal kernel: its Funk–Hecke coefficients k̂_0 … k̂_L, and K and K_L tabulated over the
/// chord |u − v| finely enough that linear steps between entries do not show.
#[derive(Clone, Debug)]
pub struct Kernel {
    coefficients: Vec<f64>,
    full: Vec<f64>,
    band: Vec<f64>,
}

/// Steps of the chord tables over chords 0 … 2 (0.03° near zero).
const TABLE_STEPS: usize = 4096;

impl Kernel {
    /// K(γ), γ the angle between two directions, up to degree `degree`: the coefficients by
    /// Gauss–Legendre quadrature in γ on panels an eighth of the shortest wavelength wide.
    pub fn of(kernel: impl Fn(f64) -> f64 + Sync, degree: usize) -> Self {
        // 4-point Gauss–Legendre nodes and weights on [−1, 1].
        const NODES: [(f64, f64); 4] = [
            (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
            (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
            (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
            (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
        ];
        let panels = 8 * (degree + 1);
        let width = PI / panels as f64;
        // Summed in fixed chunks of panels, so that the sum is the same however rayon splits it.
        let chunk_sums: Vec<Vec<f64>> = (0..panels)
            .collect::<Vec<_>>()
            .par_chunks(64)
            .map(|chunk| {
                let mut sum = vec![0.0; degree + 1];
                let mut legendre = vec![0.0; degree + 1];
                for &panel in chunk {
                    for (node, weight) in NODES {
                        let angle = width * (panel as f64 + 0.5 + 0.5 * node);
                        let w = TAU * kernel(angle) * angle.sin() * 0.5 * width * weight;
                        legendre_series(angle.cos(), &mut legendre);
                        for (c, p) in sum.iter_mut().zip(&legendre) {
                            *c += w * p;
                        }
                    }
                }
                sum
            })
            .collect();
        let mut coefficients = vec![0.0; degree + 1];
        for sum in &chunk_sums {
            for (c, s) in coefficients.iter_mut().zip(sum) {
                *c += s;
            }
        }
        let full = chord_table(&kernel);
        let band = (0..=TABLE_STEPS)
            .into_par_iter()
            .map(|i| {
                let mut legendre = vec![0.0; degree + 1];
                legendre_series(table_angle(i).cos(), &mut legendre);
                coefficients.iter().zip(&legendre).enumerate().map(|(l, (k, p))| (2 * l + 1) as f64 / (4.0 * PI) * k * p).sum()
            })
            .collect();
        Kernel { coefficients, full, band }
    }

    /// This kernel with K replaced by `kernel` in the exact near sums, the coefficients and K_L
    /// kept: for a kernel that differs from this one only within a field's near points
    /// ([`Field::near_angle`]), so that one transform serves both exactly.
    pub fn with_near(&self, kernel: impl Fn(f64) -> f64) -> Self {
        Kernel { coefficients: self.coefficients.clone(), full: chord_table(&kernel), band: self.band.clone() }
    }

    /// The highest degree kept.
    pub fn degree(&self) -> usize {
        self.coefficients.len() - 1
    }

    /// K and dK/dchord at `chord`, linear between entries.
    pub fn at(&self, chord: f64) -> (f64, f64) {
        lerp_table(&self.full, chord)
    }

    /// K_L and dK_L/dchord at `chord`, linear between entries.
    pub fn band_limited_at(&self, chord: f64) -> (f64, f64) {
        lerp_table(&self.band, chord)
    }
}

/// The angle at entry `i` of a chord table.
fn table_angle(i: usize) -> f64 {
    2.0 * (i as f64 / TABLE_STEPS as f64).min(1.0).asin()
}

/// K(γ) at every entry of a chord table.
fn chord_table(kernel: &impl Fn(f64) -> f64) -> Vec<f64> {
    (0..=TABLE_STEPS).map(|i| kernel(table_angle(i))).collect()
}

/// A chord table's value and slope at `chord`, linear between entries.
fn lerp_table(table: &[f64], chord: f64) -> (f64, f64) {
    let scale = 0.5 * TABLE_STEPS as f64;
    let x = (chord * scale).clamp(0.0, TABLE_STEPS as f64);
    let i = (x as usize).min(TABLE_STEPS - 1);
    let (a, b) = (table[i], table[i + 1]);
    (a + (b - a) * (x - i as f64), (b - a) * scale)
}

/// P_0(t) … P_n(t) into `out`, by Bonnet's recurrence (l + 1) P_{l+1} = (2l + 1) t P_l − l P_{l−1}.
fn legendre_series(t: f64, out: &mut [f64]) {
    let (mut previous, mut current) = (0.0, 1.0);
    for (l, slot) in out.iter_mut().enumerate() {
        *slot = current;
        let next = ((2 * l + 1) as f64 * t * current - l as f64 * previous) / (l + 1) as f64;
        (previous, current) = (current, next);
    }
}

/// K_L ⋆ e, the transform of point energies at the cells of a lat-long lattice, sampled with its
/// gradient at the cell centres.
pub struct Smooth {
    width: usize,
    height: usize,
    kernel: Kernel,
    /// K_L ⋆ e at each cell centre.
    value: Vec<f64>,
    /// Its gradient there, in the tangent plane.
    gradient: Vec<DVec3>,
}

/// h(d) = Σₜ eₜ K(d·pₜ) over point energies at the cells of a lat-long lattice: the sum over the
/// points within [`NEAR_ROWS`] rows of d exactly, with K, and the rest from K_L ⋆ e sampled at the
/// lattice's cell centres, where without its near points it is smooth enough to interpolate.
pub struct Field {
    smooth: Smooth,
    energy: Vec<f64>,
    dir: Vec<DVec3>,
}

/// Points this many rows (of polar angle) around a direction are summed exactly: beyond them,
/// for crate::descent's kernel at degree 256 and 512 (lattices of 256 and 512 rows),
/// |K − K_L| stays below 7e-6 K(0).
pub const NEAR_ROWS: usize = 4;

/// Rows whose recurrences run side by side (they vectorise across rows; each alone is a chain
/// of dependent steps).
const ROW_BLOCK: usize = 8;

/// Up to [`ROW_BLOCK`] rows' cos θ, 1/sin θ, P̄_mm and a pair of values each; unused lanes are
/// zero and stay zero.
struct RowBlock {
    x: [f64; ROW_BLOCK],
    inverse_sin: [f64; ROW_BLOCK],
    p_mm: [f64; ROW_BLOCK],
    f: [(f64, f64); ROW_BLOCK],
}

impl RowBlock {
    fn new(rows: &[usize], of: impl Fn(usize) -> (f64, f64, (f64, f64))) -> Self {
        let mut block = RowBlock { x: [0.0; ROW_BLOCK], inverse_sin: [0.0; ROW_BLOCK], p_mm: [0.0; ROW_BLOCK], f: [(0.0, 0.0); ROW_BLOCK] };
        for (r, &y) in rows.iter().enumerate() {
            let (polar, p_mm, f) = of(y);
            let (s, x) = polar.sin_cos();
            (block.x[r], block.inverse_sin[r], block.p_mm[r], block.f[r]) = (x, 1.0 / s, p_mm, f);
        }
        block
    }
}

/// Below this P̄_mm is treated as zero: P̄_lm for l ≤ L stays negligible after it (the
/// recurrence grows it by less than e^188 up to degree 512, far short of 1e250).
const NEGLIGIBLE: f64 = 1e-250;

/// P̄_mm(cos θ) for every m ≤ L at polar angle θ: P̄_00 = 1/√(4π),
/// P̄_mm = √((2m + 1)/(2m)) sin θ P̄_{m−1,m−1}.
fn sectoral(polar: f64, degree: usize) -> Vec<f64> {
    let s = polar.sin();
    let mut out = vec![0.0; degree + 1];
    let mut p = (0.25 / PI).sqrt();
    for (m, slot) in out.iter_mut().enumerate() {
        if m > 0 {
            p *= ((2 * m + 1) as f64 / (2 * m) as f64).sqrt() * s;
        }
        if p.abs() < NEGLIGIBLE {
            break;
        }
        *slot = p;
    }
    out
}

/// The recurrence's factors for one order m, l = m … L: P̄_lm = a_l (cos θ P̄_{l−1,m} − b_l P̄_{l−2,m})
/// with a_l = √((4l² − 1)/(l² − m²)), b_l = √(((l − 1)² − m²)/(4(l − 1)² − 1)), and
/// dP̄_lm/dθ = (l cos θ P̄_lm − c_l P̄_{l−1,m}) / sin θ with c_l = √((2l + 1)/(2l − 1) (l² − m²)).
struct Recurrence {
    m: usize,
    a: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
}

impl Recurrence {
    fn new(m: usize, degree: usize) -> Self {
        let mf = m as f64;
        let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
        for l in m..=degree {
            let lf = l as f64;
            a.push(if l > m { ((4.0 * lf * lf - 1.0) / (lf * lf - mf * mf)).sqrt() } else { 0.0 });
            b.push(if l > m + 1 { (((lf - 1.0) * (lf - 1.0) - mf * mf) / (4.0 * (lf - 1.0) * (lf - 1.0) - 1.0)).sqrt() } else { 0.0 });
            c.push(if l > m { ((2.0 * lf + 1.0) / (2.0 * lf - 1.0) * (lf * lf - mf * mf)).sqrt() } else { 0.0 });
        }
        Recurrence { m, a, b, c }
    }

    /// Calls `visit(i, P̄_lm, dP̄_lm/dθ)` for l = m + i, i = 0 … L − m, over a block of rows.
    fn run(&self, rows: &RowBlock, mut visit: impl FnMut(usize, &[f64; ROW_BLOCK], &[f64; ROW_BLOCK])) {
        let (mut older, mut old) = ([0.0; ROW_BLOCK], [0.0; ROW_BLOCK]);
        let (mut p, mut dp) = ([0.0; ROW_BLOCK], [0.0; ROW_BLOCK]);
        for i in 0..self.a.len() {
            let l = (self.m + i) as f64;
            for r in 0..ROW_BLOCK {
                // a_{m+1} b_{m+1} = 0 and a_{m+1} = √(2m + 3) start the recurrence from P̄_mm alone.
                p[r] = if i == 0 { rows.p_mm[r] } else { self.a[i] * (rows.x[r] * old[r] - self.b[i] * older[r]) };
                dp[r] = (l * rows.x[r] * p[r] - self.c[i] * old[r]) * rows.inverse_sin[r];
            }
            visit(i, &p, &dp);
            older = old;
            old = p;
        }
    }
}

impl Smooth {
    /// K_L ⋆ e for point energies `energy` (row-major over a `width × height` lat-long lattice,
    /// sphere's conventions, each at its cell's centre) through `kernel`.
    pub fn new(energy: &[f64], width: usize, height: usize, kernel: Kernel) -> Self {
        assert!(energy.len() == width * height);
        let degree = kernel.degree();
        let polar = |y: usize| PI * (y as f64 + 0.5) / height as f64;
        // Column x has azimuth φ = π − 2π(x + ½)/W, so e^{−imφ} = (−1)^m e^{iπm/W} e^{2πimx/W}: an
        // inverse DFT of the row, turned by a phase per m.
        let turn = |m: usize| {
            let (sin, cos) = (PI * m as f64 / width as f64).sin_cos();
            let sign = if m.is_multiple_of(2) { 1.0 } else { -1.0 };
            Complex::new(sign * cos, sign * sin)
        };
        let mut planner = FftPlanner::<f64>::new();
        let (inverse, forward) = (planner.plan_fft_inverse(width), planner.plan_fft_forward(width));
        let sectorals: Vec<Vec<f64>> = (0..height).into_par_iter().map(|y| sectoral(polar(y), degree)).collect();

        // Fourier sums of each row: F_y(m) = Σₓ e e^{−imφ}.
        let rows: Vec<Vec<(f64, f64)>> = (0..height)
            .into_par_iter()
            .map(|y| {
                let mut row: Vec<Complex<f64>> = energy[y * width..(y + 1) * width].iter().map(|&e| Complex::new(e, 0.0)).collect();
                inverse.process(&mut row);
                (0..=degree)
                    .map(|m| {
                        let f = row[m % width] * turn(m);
                        (f.re, f.im)
                    })
                    .collect()
            })
            .collect();

        // h_lm = k̂_l Σ_y P̄_lm(cos θ_y) F_y(m), then back down the columns: G_y(m) = Σ_l h_lm P̄_lm
        // and its θ derivative.
        let by_m: Vec<Vec<[(f64, f64); 2]>> = (0..=degree)
            .into_par_iter()
            .map(|m| {
                let recurrence = Recurrence::new(m, degree);
                let live: Vec<usize> = (0..height).filter(|&y| sectorals[y][m] != 0.0).collect();
                let mut coefficients = vec![(0.0, 0.0); degree + 1 - m];
                for block in live.chunks(ROW_BLOCK) {
                    let rows = RowBlock::new(block, |y| (polar(y), sectorals[y][m], rows[y][m]));
                    recurrence.run(&rows, |i, p, _| {
                        let c = &mut coefficients[i];
                        for (p, f) in p.iter().zip(&rows.f) {
                            c.0 += p * f.0;
                            c.1 += p * f.1;
                        }
                    });
                }
                for (c, k) in coefficients.iter_mut().zip(&kernel.coefficients[m..]) {
                    c.0 *= k;
                    c.1 *= k;
                }
                let mut out = vec![[(0.0, 0.0); 2]; height];
                for block in live.chunks(ROW_BLOCK) {
                    let rows = RowBlock::new(block, |y| (polar(y), sectorals[y][m], (0.0, 0.0)));
                    let mut g = [[0.0; ROW_BLOCK]; 4];
                    recurrence.run(&rows, |i, p, dp| {
                        let c = coefficients[i];
                        for r in 0..ROW_BLOCK {
                            g[0][r] += c.0 * p[r];
                            g[1][r] += c.1 * p[r];
                            g[2][r] += c.0 * dp[r];
                            g[3][r] += c.1 * dp[r];
                        }
                    });
                    for (r, &y) in block.iter().enumerate() {
                        out[y] = [(g[0][r], g[1][r]), (g[2][r], g[3][r])];
                    }
                }
                out
            })
            .collect();

        // h(θ, φ) = Re[G(0) + 2 Σ_{m ≥ 1} G(m) e^{imφ}], a forward DFT after the conjugate turn;
        // the φ derivative brings down im.
        // The tangents from each row's and column's sines and cosines (φ = π − 2π(x + ½)/W).
        let azimuths: Vec<(f64, f64)> = (0..width).map(|x| (PI - TAU * (x as f64 + 0.5) / width as f64).sin_cos()).collect();
        let mut value = vec![0.0; width * height];
        let mut gradient = vec![DVec3::ZERO; width * height];
        value.par_chunks_mut(width).zip(gradient.par_chunks_mut(width)).enumerate().for_each(|(y, (value, gradient))| {
            let (sin_polar, cos_polar) = polar(y).sin_cos();
            let mut sums = [vec![Complex::new(0.0, 0.0); width], vec![Complex::new(0.0, 0.0); width], vec![Complex::new(0.0, 0.0); width]];
            for (m, g) in by_m.iter().enumerate() {
                let [(re, im), (dre, dim)] = g[y];
                let twice = if m == 0 { 1.0 } else { 2.0 };
                let back = turn(m).conj() * twice;
                let h = Complex::new(re, im) * back;
                sums[0][m % width] += h;
                sums[1][m % width] += Complex::new(dre, dim) * back;
                sums[2][m % width] += h * Complex::new(0.0, m as f64 / sin_polar);
            }
            for sum in &mut sums {
                forward.process(sum);
            }
            for x in 0..width {
                let (sa, ca) = azimuths[x];
                let (e_polar, e_azimuth) = (DVec3::new(cos_polar * ca, cos_polar * sa, -sin_polar), DVec3::new(-sa, ca, 0.0));
                value[x] = sums[0][x].re;
                gradient[x] = e_polar * sums[1][x].re + e_azimuth * sums[2][x].re;
            }
        });
        Smooth { width, height, kernel, value, gradient }
    }

    /// The kernel it was made with.
    pub fn kernel(&self) -> &Kernel {
        &self.kernel
    }

    /// K_L ⋆ e and its gradient (in the tangent plane) at unit direction `d`: for a kernel smooth
    /// enough that K_L is K (crate::descent's ground term).
    pub fn at(&self, d: DVec3) -> (f64, DVec3) {
        let (h, gradient) =
            self.interpolated(d, sphere::uv_from_dir(d), (0.0, DVec3::ZERO), |cell, _| (self.value[cell], self.gradient[cell]));
        (h, gradient - d * gradient.dot(d))
    }

    /// `start` plus the samples bilinear between the four cell centres around `d` (at image
    /// coordinates `u, v`), each sample's value and gradient (in the tangent plane at its centre)
    /// as `sample` gives them for its cell and centre; and plus the gradient, not yet projected
    /// onto the tangent plane at `d`. Beyond the first or last row's centres the row across the
    /// pole (half a turn round) stands in for the missing one.
    fn interpolated(
        &self,
        d: DVec3,
        (u, v): (f64, f64),
        start: (f64, DVec3),
        sample: impl Fn(usize, DVec3) -> (f64, DVec3),
    ) -> (f64, DVec3) {
        let (mut h, mut gradient) = start;
        let (width, height) = (self.width, self.height);
        let fx = u * width as f64 - 0.5;
        let fy = v * height as f64 - 0.5;
        let x0 = fx.floor();
        let tx = fx - x0;
        let x0 = (x0 as isize).rem_euclid(width as isize) as usize;
        let x1 = (x0 + 1) % width;
        let across = |x: usize| (x + width / 2) % width;
        let (rows, ty) = if fy < 0.0 {
            ([(0, across(x0), across(x1)), (0, x0, x1)], fy + 1.0)
        } else if fy > (height - 1) as f64 {
            ([(height - 1, x0, x1), (height - 1, across(x0), across(x1))], fy - (height - 1) as f64)
        } else {
            let y0 = (fy.floor() as usize).min(height.saturating_sub(2));
            ([(y0, x0, x1), ((y0 + 1).min(height - 1), x0, x1)], fy - y0 as f64)
        };
        let [(ya, xa0, xa1), (yb, xb0, xb1)] = rows;
        for (x, y, weight) in
            [(xa0, ya, (1.0 - tx) * (1.0 - ty)), (xa1, ya, tx * (1.0 - ty)), (xb0, yb, (1.0 - tx) * ty), (xb1, yb, tx * ty)]
        {
            let cell = y * width + x;
            let centre = sphere::dir_from_uv((x as f64 + 0.5) / width as f64, (y as f64 + 0.5) / height as f64);
            let (value, sample_gradient) = sample(cell, centre);
            // Half a first-order step from the centre: bilinear interpolation errs by −½ f''(d − c)²
            // (weighted), steps from each centre by +½ f''(d − c)², so their mean is exact to second order.
            h += weight * (value + 0.5 * sample_gradient.dot(d - centre));
            gradient += sample_gradient * weight;
        }
        (h, gradient)
    }
}

impl Field {
    /// The field of point energies `energy` at directions `dir` (row-major over a `width ×
    /// height` lat-long lattice, sphere's conventions, each point in its own cell), through
    /// `kernel`.
    pub fn new(energy: Vec<f64>, dir: Vec<DVec3>, width: usize, height: usize, kernel: Kernel) -> Self {
        assert!(dir.len() == energy.len());
        Field { smooth: Smooth::new(&energy, width, height, kernel), energy, dir }
    }

    /// The kernel the field was made with.
    pub fn kernel(&self) -> &Kernel {
        &self.smooth.kernel
    }

    /// The angle within which every direction's near points are summed exactly: [`NEAR_ROWS`]
    /// rows.
    pub fn near_angle(&self) -> f64 {
        NEAR_ROWS as f64 * PI / self.smooth.height as f64
    }

    /// h and its gradient (in the tangent plane) at unit direction `d`.
    pub fn at(&self, d: DVec3) -> (f64, DVec3) {
        Through { field: self, kernel: self.kernel() }.at(d)
    }

    /// The field seen through `kernel`, made from this field's by [`Kernel::with_near`].
    pub fn through<'a>(&'a self, kernel: &'a Kernel) -> Through<'a> {
        let own = self.kernel();
        assert!(kernel.coefficients == own.coefficients && kernel.band == own.band, "not this field's transform");
        Through { field: self, kernel }
    }

    /// `sums` plus K_L ⋆ e less the points `near` (at image coordinates `u, v` of `d`), and plus
    /// its gradient, not yet projected onto the tangent plane at `d`.
    fn far(&self, d: DVec3, uv: (f64, f64), near: &[usize], kernel: &Kernel, sums: (f64, DVec3)) -> (f64, DVec3) {
        self.smooth.interpolated(d, uv, sums, |cell, centre| {
            let (mut far, mut near_gradient) = (self.smooth.value[cell], DVec3::ZERO);
            for &t in near {
                let p = self.dir[t];
                let c = (p - centre).length();
                let (k, slope) = kernel.band_limited_at(c);
                far -= self.energy[t] * k;
                if c > 0.0 {
                    near_gradient += (centre - p) * (self.energy[t] * slope / c);
                }
            }
            // Both gradients in the tangent plane at the cell centre, as the lattice's is.
            (far, self.smooth.gradient[cell] - (near_gradient - centre * near_gradient.dot(centre)))
        })
    }

    /// The cells within [`NEAR_ROWS`] rows, and as many rows' widths of arc in longitude, of the
    /// cell at image coordinates `u, v`, wrapping in longitude.
    fn near(&self, u: f64, v: f64) -> Vec<usize> {
        let centre_row = ((v * self.smooth.height as f64) as usize).min(self.smooth.height - 1);
        let centre_column = ((u * self.smooth.width as f64) as usize).min(self.smooth.width - 1);
        let (width, height) = (self.smooth.width as f64, self.smooth.height as f64);
        let mut out = Vec::new();
        let first = centre_row.saturating_sub(NEAR_ROWS);
        let last = (centre_row + NEAR_ROWS).min(self.smooth.height - 1);
        for y in first..=last {
            // NEAR_ROWS rows of arc (π/H each) is this many columns (2π/W each) at this row.
            let sin_polar = (PI * (y as f64 + 0.5) / height).sin();
            let reach = (NEAR_ROWS as f64 * width / (2.0 * height * sin_polar)).ceil() as usize + 1;
            if 2 * reach + 1 >= self.smooth.width {
                out.extend(y * self.smooth.width..(y + 1) * self.smooth.width);
            } else {
                out.extend(
                    (0..=2 * reach).map(|i| y * self.smooth.width + (centre_column + i + self.smooth.width - reach) % self.smooth.width),
                );
            }
        }
        out
    }
}

/// A field whose near points are summed with another kernel of the same transform
/// ([`Kernel::with_near`]).
#[derive(Clone, Copy)]
pub struct Through<'a> {
    field: &'a Field,
    kernel: &'a Kernel,
}

impl Through<'_> {
    /// The kernel it is seen through.
    pub fn kernel(&self) -> &Kernel {
        self.kernel
    }

    /// h and its gradient (in the tangent plane) at unit direction `d`.
    pub fn at(&self, d: DVec3) -> (f64, DVec3) {
        let field = self.field;
        let (u, v) = sphere::uv_from_dir(d);
        let near = field.near(u, v);
        let chord = |p: DVec3| (p - d).length();
        // Exact near sum: ∇ₔK(|d − p|) = K'(c) (d − p)/c.
        let (mut h, mut gradient) = (0.0, DVec3::ZERO);
        for &t in &near {
            let p = field.dir[t];
            let c = chord(p);
            let (k, slope) = self.kernel.at(c);
            h += field.energy[t] * k;
            if c > 0.0 {
                gradient += (d - p) * (field.energy[t] * slope / c);
            }
        }
        let (h, gradient) = field.far(d, (u, v), &near, self.kernel, (h, gradient));
        (h, gradient - d * gradient.dot(d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sphere::LatLong;

    /// The unit vectors of increasing polar angle and azimuth at direction `d`.
    fn tangents(d: DVec3) -> (DVec3, DVec3) {
        let polar = d.z.clamp(-1.0, 1.0).acos();
        let azimuth = d.y.atan2(d.x);
        let (sp, cp) = polar.sin_cos();
        let (sa, ca) = azimuth.sin_cos();
        (DVec3::new(cp * ca, cp * sa, -sp), DVec3::new(-sa, ca, 0.0))
    }

    /// A kernel with a cusp at zero, as the occlusion kernel has.
    fn cusp(angle: f64) -> f64 {
        (1.0 - angle / PI).powi(3) + 0.2 * angle.cos()
    }

    /// K_L straight from the coefficients, without the table.
    fn band_limited(kernel: &Kernel, t: f64) -> f64 {
        let mut legendre = vec![0.0; kernel.coefficients.len()];
        legendre_series(t, &mut legendre);
        kernel.coefficients.iter().zip(&legendre).enumerate().map(|(l, (k, p))| (2 * l + 1) as f64 / (4.0 * PI) * k * p).sum()
    }

    /// Uneven energies with a few bright points, at the cell centres of `grid`.
    fn points(grid: LatLong) -> (Vec<f64>, Vec<DVec3>) {
        let energy = (0..grid.len()).map(|i| ((i * 7919) % 13) as f64 * if i % 37 == 0 { 30.0 } else { 0.1 }).collect();
        let dir = (0..grid.len()).map(|i| grid.texel_dir(i % grid.width, i / grid.width)).collect();
        (energy, dir)
    }

    #[test]
    fn transform_is_the_direct_sum_with_the_band_limited_kernel() {
        let grid = LatLong::new(32, 16);
        let (energy, dir) = points(grid);
        let kernel = Kernel::of(cusp, 16);
        let field = Field::new(energy.clone(), dir.clone(), grid.width, grid.height, kernel.clone());
        for cell in [0, 5 + 3 * 32, 17 + 8 * 32, 31 + 15 * 32, 9 + 11 * 32] {
            let want: f64 = energy.iter().zip(&dir).map(|(e, p)| e * band_limited(&kernel, dir[cell].dot(*p))).sum();
            let got = field.smooth.value[cell];
            assert!((got - want).abs() < 1e-9 * want.abs(), "cell {cell}: {got} against {want}");
        }
    }

    #[test]
    fn field_is_the_kernel_sum_between_cell_centres() {
        let grid = LatLong::new(128, 64);
        let (energy, dir) = points(grid);
        let field = Field::new(energy.clone(), dir.clone(), grid.width, grid.height, Kernel::of(cusp, 64));
        let direct = |d: DVec3| -> f64 { energy.iter().zip(&dir).map(|(e, p)| e * cusp(sphere::angle_between(d, *p))).sum() };
        let scale = direct(dir[0]);
        let mut worst = 0.0f64;
        for (u, v) in [(0.013, 0.02), (0.31, 0.27), (0.5, 0.5), (0.777, 0.61), (0.99, 0.97), (0.2, 0.003)] {
            let d = sphere::dir_from_uv(u, v);
            let (h, gradient) = field.at(d);
            worst = worst.max((h - direct(d)).abs() / scale);
            // The gradient against central differences of the direct sum, along both tangents.
            let (e_polar, e_azimuth) = tangents(d);
            for tangent in [e_polar, e_azimuth] {
                let step = 1e-4;
                let numeric = (direct((d + tangent * step).normalize()) - direct((d - tangent * step).normalize())) / (2.0 * step);
                assert!(
                    (gradient.dot(tangent) - numeric).abs() < 2e-3 * scale,
                    "at ({u}, {v}): {} against {numeric}",
                    gradient.dot(tangent)
                );
            }
        }
        assert!(worst < 3e-5, "worst relative error {worst}");
    }

    #[test]
    fn a_field_seen_through_a_kernel_changed_near_zero_is_that_kernels_sum() {
        let grid = LatLong::new(128, 64);
        let (energy, dir) = points(grid);
        let field = Field::new(energy.clone(), dir.clone(), grid.width, grid.height, Kernel::of(cusp, 64));
        // A sharper peak within 0.05 rad, well inside the near points (0.196 rad here).
        let sharper = |angle: f64| cusp(angle) + 0.3 * (1.0 - angle / 0.05).max(0.0);
        assert!(0.05 < field.near_angle());
        let kernel = field.kernel().with_near(sharper);
        let seen = field.through(&kernel);
        let direct = |d: DVec3| -> f64 { energy.iter().zip(&dir).map(|(e, p)| e * sharper(sphere::angle_between(d, *p))).sum() };
        let scale = direct(dir[0]);
        for (u, v) in [(0.013, 0.02), (0.31, 0.27), (0.5, 0.5), (0.777, 0.61), (0.2, 0.003)] {
            let d = sphere::dir_from_uv(u, v);
            let through = seen.at(d).0;
            assert!((through - direct(d)).abs() < 3e-5 * scale, "at ({u}, {v}): {through} against {}", direct(d));
        }
        // On a bright point of the equator the peak adds 0.3 of its energy (its neighbours are
        // 0.049 rad away).
        let bright = 32 * 128 + 11;
        assert!(energy[bright] > 100.0);
        let added = seen.at(dir[bright]).0 - field.at(dir[bright]).0;
        assert!((added / (0.3 * energy[bright]) - 1.0).abs() < 0.05, "{added} added on a point of {}", energy[bright]);
    }

    #[test]
    #[should_panic(expected = "not this field's transform")]
    fn a_field_refuses_a_kernel_of_another_transform() {
        let grid = LatLong::new(32, 16);
        let (energy, dir) = points(grid);
        let field = Field::new(energy, dir, grid.width, grid.height, Kernel::of(cusp, 16));
        let other = Kernel::of(|angle| cusp(angle) * 2.0, 16);
        field.through(&other);
    }
}
