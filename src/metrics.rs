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
use std::ops::Range;

/// Number of normals of the unshadowed metric.
pub const NORMALS: usize = 2562;
/// Number of (normal, cap) pairs of the occlusion metric.
pub const OCCLUSION_CASES: usize = 4000;
/// Seed of the occlusion cases' generator (SplitMix64).
pub const SEED: u64 = 0x6c69_6768_7472_6967; // "lightrig"

/// The validation measure ([`Validation`]): the map width it pools to, its normals, and the
/// weight of unshadowed error against occlusion error.
const VALIDATION_WIDTH: usize = 256;
const VALIDATION_NORMALS: usize = 642;
const UNSHADOWED_WEIGHT: f64 = 4.0;
/// The occlusion kernel ([`OcclusionKernel`]): table entries over the chord 0..2, and the
/// (normal, axis) pairs it averages.
const KERNEL_ENTRIES: usize = 257;
const KERNEL_SAMPLES: usize = 1 << 15;
/// The occlusion cases' cap radii: uniform in 5°..60°.
const CAP_RADII_DEGREES: (f64, f64) = (5.0, 60.0);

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

    /// Uniform on the unit sphere.
    fn next_dir(&mut self) -> DVec3 {
        sphere_from_square(self.next_f64(), self.next_f64())
    }
}

/// The point of the unit sphere at (s, t) of the unit square, area-preserving (Archimedes:
/// z = 1 − 2s uniform, φ = 2πt uniform).
fn sphere_from_square(s: f64, t: f64) -> DVec3 {
    let z = 1.0 - 2.0 * s;
    let phi = std::f64::consts::TAU * t;
    let r = (1.0 - z * z).max(0.0).sqrt();
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// The radical inverse of `i` in `base` (van der Corput): the Halton sequence's coordinate.
fn radical_inverse(mut i: u64, base: u64) -> f64 {
    let (mut scale, mut value) = (1.0, 0.0);
    while i > 0 {
        scale /= base as f64;
        value += scale * (i % base) as f64;
        i /= base;
    }
    value
}

/// Which occlusion cases a [`Reference`] measures with: the metric's own
/// ([`Cases::PUBLISHED`]), or another draw from the same distribution. 4000 cases rarely meet a
/// sun of a few texels, so at 16 lights a rig's figure moves by several per cent from one draw
/// to the next; 2^18 cases measure the expected error to about 1% (pmndrs-assets_sky at 16
/// lights, seeds 97–100: 4.86–4.94%).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Cases {
    /// Seed of the generator (SplitMix64).
    pub seed: u64,
    /// How many (normal, cap) pairs.
    pub count: usize,
}

impl Cases {
    /// The metric's own cases, the ones every published figure is measured on.
    pub const PUBLISHED: Cases = Cases { seed: SEED, count: OCCLUSION_CASES };

    /// The cases themselves: each a uniform normal, an axis uniform on the normal's hemisphere
    /// and a radius uniform in 5°..60°, drawn in that order from the seed's stream.
    pub fn draw(self) -> Vec<OcclusionCase> {
        let mut rng = SplitMix64(self.seed);
        (0..self.count)
            .map(|_| {
                let normal = rng.next_dir();
                let mut axis = rng.next_dir();
                if axis.dot(normal) < 0.0 {
                    axis = -axis;
                }
                let (lo, hi) = CAP_RADII_DEGREES;
                let radius = (lo + (hi - lo) * rng.next_f64()).to_radians();
                OcclusionCase { normal, axis, cos_radius: radius.cos() }
            })
            .collect()
    }
}

/// Distant luminous sources: directions and luminance energies.
pub(crate) struct Sources {
    pub(crate) dirs: Vec<Vec3>,
    pub(crate) energy: Vec<f32>,
}

impl Sources {
    fn unshadowed(&self, n: DVec3) -> f64 {
        self.unshadowed_of(n, 0..self.dirs.len())
    }

    pub(crate) fn occluded(&self, case: &OcclusionCase) -> f64 {
        self.occluded_of(case, 0..self.dirs.len())
    }

    /// E(n) of the sources in `range`: Σ e·max(0, n·d).
    fn unshadowed_of(&self, n: DVec3, range: Range<usize>) -> f64 {
        let n = n.as_vec3();
        self.dirs[range.clone()].iter().zip(&self.energy[range]).map(|(d, e)| (e * n.dot(*d).max(0.0)) as f64).sum()
    }

    /// E(n) of the sources in `range` outside the case's cap.
    fn occluded_of(&self, case: &OcclusionCase, range: Range<usize>) -> f64 {
        let (n, axis, c) = (case.normal.as_vec3(), case.axis.as_vec3(), case.cos_radius as f32);
        self.dirs[range.clone()]
            .iter()
            .zip(&self.energy[range])
            .map(|(d, e)| if axis.dot(*d) > c { 0.0 } else { (e * n.dot(*d).max(0.0)) as f64 })
            .sum()
    }
}

/// A map's texels as [`Sources`], grouped in tiles of the lat-long grid that each carry Σ eₜdₜ
/// and a cone bounding their directions, and the tiles in blocks that carry the same. A tile
/// wholly in front of a normal and wholly outside a cap adds n·Σ eₜdₜ, one wholly behind it or
/// inside the cap nothing, and only the others (the tiles across the horizon or the cap's rim)
/// are summed texel by texel, as [`Sources`] does; a block the bounds decide stands for its
/// tiles, so only the blocks across the horizon or the rim are looked at tile by tile. Every
/// texel is still counted (the sum is exact, in another order): summing every texel for each of
/// the 6562 normals and cases took 3.4 s on a 1K map and 136 s on a 4K one, where the texels
/// (134 MB) no longer stayed in cache; looking at all 32768 tiles for each, 0.63–0.90 s on the
/// 1K sample, and with the blocks 0.22–0.26 s (BENCHMARKS.md).
struct TiledSources {
    texels: Sources,
    tiles: Vec<Tile>,
    blocks: Vec<Tile>,
}

/// A tile of [`TiledSources`], or a block of its tiles.
struct Tile {
    /// A tile's texels are `texels[start..end]`, a block's tiles `tiles[start..end]`.
    start: usize,
    end: usize,
    /// Σ eₜdₜ.
    sum: DVec3,
    /// The unit axis of the cone.
    axis: DVec3,
    /// The cone's angular radius, widened by [`CONE_MARGIN`], with its cos and sin.
    radius: f64,
    cos_radius: f64,
    sin_radius: f64,
}

/// Tiles across a map's width (a 1K map's tiles are 4 × 4 texels, a 2K map's 8 × 8).
const TILES_ACROSS: usize = 256;
/// A tile's side at most, in texels (a 4K or 8K map's tiles are 8 × 8): the texels of larger
/// tiles across the horizon and the rim, summed one by one, cost more than their fewer tiles
/// save (8K: 4.4–5.8 s to measure a rig, 6.4–6.7 s with 32 × 32 tiles).
const MAX_TILE_SIDE: usize = 8;
/// A block's side, in tiles (a 1K map's blocks are 32 × 32 texels, 11° across).
const BLOCK_TILES: usize = 8;
/// Widening of each tile's cone, in radians: far beyond the f32 rounding of the texel test, so a
/// tile the bounds decide agrees with every one of its texels.
const CONE_MARGIN: f64 = 1e-4;

/// An occlusion case's cap as the tiles' bounds read it: its axis and angular radius r, with
/// cos r and sin r.
#[derive(Clone, Copy)]
struct Cap {
    axis: DVec3,
    radius: f64,
    cos_radius: f64,
    sin_radius: f64,
}

impl Cap {
    fn of(case: &OcclusionCase) -> Self {
        let radius = case.cos_radius.clamp(-1.0, 1.0).acos();
        Cap { axis: case.axis, radius, cos_radius: case.cos_radius, sin_radius: radius.sin() }
    }
}

impl Tile {
    /// The bounds of the texels `dirs` and `energy`, which are the source's from `start` on, or
    /// `None` if there are none.
    fn around(dirs: &[Vec3], energy: &[f32], start: usize) -> Option<Self> {
        if dirs.is_empty() {
            return None;
        }
        let sum = dirs.iter().zip(energy).map(|(d, &e)| d.as_dvec3() * e as f64).sum();
        let (axis, radius) = crate::sphere::bounding_cone(dirs.iter().map(|d| d.as_dvec3()));
        let radius = (radius + CONE_MARGIN).min(std::f64::consts::PI);
        let (sin_radius, cos_radius) = radius.sin_cos();
        Some(Tile { start, end: start + dirs.len(), sum, axis, radius, cos_radius, sin_radius })
    }

    /// Whether every texel faces `n` (n·d > 0), faces away (n·d ≤ 0), or either.
    fn facing(&self, n: DVec3) -> Option<bool> {
        // ∠(n, d) ≤ ∠(n, axis) + ρ: all in front when ∠(n, axis) < π/2 − ρ, i.e. n·axis > sin ρ.
        let c = n.dot(self.axis);
        let bound = if self.cos_radius > 0.0 { self.sin_radius } else { f64::INFINITY };
        if c > bound {
            Some(true)
        } else if c < -bound {
            Some(false)
        } else {
            None
        }
    }

    /// Whether every texel is inside `cap`, outside it, or either.
    fn inside(&self, cap: Cap) -> Option<bool> {
        // ∠(cap axis, d) lies within ∠(cap axis, tile axis) ± ρ: all outside when ∠ ≥ r + ρ, all
        // inside when ∠ < r − ρ, compared as cosines while the angles stay within [0, π].
        let c = cap.axis.dot(self.axis);
        let (cos_sum, cos_difference) = (
            cap.cos_radius * self.cos_radius - cap.sin_radius * self.sin_radius,
            cap.cos_radius * self.cos_radius + cap.sin_radius * self.sin_radius,
        );
        if cap.radius + self.radius <= std::f64::consts::PI && c <= cos_sum {
            Some(false)
        } else if self.radius <= cap.radius && c > cos_difference {
            Some(true)
        } else {
            None
        }
    }

    /// The tile's Σ eₜ·max(0, n·dₜ) when its bounds decide it.
    fn unshadowed(&self, n: DVec3) -> Option<f64> {
        self.facing(n).map(|front| if front { n.dot(self.sum) } else { 0.0 })
    }

    /// The same over the texels outside `cap`, when the bounds decide it.
    fn occluded(&self, n: DVec3, cap: Cap) -> Option<f64> {
        match (self.facing(n), self.inside(cap)) {
            (Some(false), _) | (_, Some(true)) => Some(0.0),
            (Some(true), Some(false)) => Some(n.dot(self.sum)),
            _ => None,
        }
    }
}

impl TiledSources {
    /// Every texel of `map` with light in it, in tiles of about `grid.width / tiles_across`
    /// texels square (at most [`MAX_TILE_SIDE`]), in blocks of [`BLOCK_TILES`] × [`BLOCK_TILES`]
    /// tiles.
    fn new(map: &EnvMap, tiles_across: usize) -> Self {
        let grid = map.grid;
        let side = grid.width.div_ceil(tiles_across).clamp(1, MAX_TILE_SIDE);
        let block = side * BLOCK_TILES;
        let rows: Vec<Range<usize>> = (0..grid.height).step_by(block).map(|y| y..(y + block).min(grid.height)).collect();
        // Each row of blocks fills its own part of one allocation, counted first: rows grown
        // apart and then joined held the texels about twice over for a moment (an 8K map's
        // are 0.5 GiB; measuring its rig peaked at 1.5 GiB, and 1.1 GiB so: BENCHMARKS.md).
        let light = |i: usize| Some(map.texel_energy(i)).filter(|&e| e > 0.0);
        let counts: Vec<usize> =
            rows.par_iter().map(|ys| (grid.index(0, ys.start)..grid.index(0, ys.end)).filter_map(light).count()).collect();
        let total = counts.iter().sum();
        let mut texels = Sources { dirs: vec![Vec3::ZERO; total], energy: vec![0.0; total] };
        let mut parts = Vec::with_capacity(rows.len());
        let (mut dirs, mut energy, mut start) = (&mut texels.dirs[..], &mut texels.energy[..], 0);
        for &count in &counts {
            let ((row_dirs, rest_dirs), (row_energy, rest_energy)) = (dirs.split_at_mut(count), energy.split_at_mut(count));
            parts.push((start, row_dirs, row_energy));
            (dirs, energy, start) = (rest_dirs, rest_energy, start + count);
        }
        let bounds: Vec<(Vec<Tile>, Vec<Tile>)> = rows
            .par_iter()
            .zip(parts)
            .map(|(ys, (start, dirs, energy))| {
                let (mut filled, mut tiles, mut blocks) = (0, Vec::new(), Vec::new());
                for bx in (0..grid.width).step_by(block) {
                    let (block_texels, block_tiles) = (filled, tiles.len());
                    for ty in ys.clone().step_by(side) {
                        for tx in (bx..(bx + block).min(grid.width)).step_by(side) {
                            let tile_texels = filled;
                            for y in ty..(ty + side).min(ys.end) {
                                for i in (tx..(tx + side).min(grid.width)).map(|x| grid.index(x, y)) {
                                    let Some(e) = light(i) else { continue };
                                    (dirs[filled], energy[filled]) = (map.table().dir_of(i).as_vec3(), e as f32);
                                    filled += 1;
                                }
                            }
                            tiles.extend(Tile::around(&dirs[tile_texels..filled], &energy[tile_texels..filled], start + tile_texels));
                        }
                    }
                    if let Some(bounds) = Tile::around(&dirs[block_texels..filled], &energy[block_texels..filled], start + block_texels) {
                        blocks.push(Tile { start: block_tiles, end: tiles.len(), ..bounds });
                    }
                }
                (tiles, blocks)
            })
            .collect();
        let (mut tiles, mut blocks) = (Vec::new(), Vec::new());
        for (row_tiles, row_blocks) in bounds {
            let offset = tiles.len();
            blocks.extend(row_blocks.into_iter().map(|b| Tile { start: b.start + offset, end: b.end + offset, ..b }));
            tiles.extend(row_tiles);
        }
        TiledSources { texels, tiles, blocks }
    }

    /// Σ over every texel: what `bounds` gives for a whole block or tile where it decides it,
    /// else what `texels` sums over a tile's texels.
    fn sum(&self, bounds: impl Fn(&Tile) -> Option<f64>, texels: impl Fn(Range<usize>) -> f64) -> f64 {
        let tile = |t: &Tile| bounds(t).unwrap_or_else(|| texels(t.start..t.end));
        self.blocks.iter().map(|b| bounds(b).unwrap_or_else(|| self.tiles[b.start..b.end].iter().map(tile).sum())).sum()
    }

    /// Σ eₜ·max(0, n·dₜ) over every texel.
    fn unshadowed(&self, n: DVec3) -> f64 {
        self.sum(|t| t.unshadowed(n), |texels| self.texels.unshadowed_of(n, texels))
    }

    /// The same over the texels outside the case's cap.
    fn occluded(&self, case: &OcclusionCase) -> f64 {
        let cap = Cap::of(case);
        self.sum(|t| t.occluded(case.normal, cap), |texels| self.texels.occluded_of(case, texels))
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
        Self::with_cases(map, Cases::PUBLISHED)
    }

    /// [`Reference::new`] with other occlusion cases.
    pub fn with_cases(map: &EnvMap, cases: Cases) -> Self {
        let sources = TiledSources::new(map, TILES_ACROSS);
        let (normals, cases) = (crate::exporters::residual::fibonacci_sphere(NORMALS), cases.draw());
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
        // From the lights as they are, not `energy.lights` as extract wrote it: an edited rig
        // may have dimmed or deleted some.
        let lights = rig.light_energy();
        Metrics {
            unshadowed,
            occlusion,
            // A channel the map has none of is kept whole by a rig with none either; a rig
            // measured against another map may have some there: infinitely more.
            energy_ratio: std::array::from_fn(|c| match (lights[c] + r.energy[c], self.energy[c]) {
                (kept, map) if map > 0.0 => kept / map,
                (kept, _) if kept > 0.0 => f64::INFINITY,
                _ => 1.0,
            }),
        }
    }

    /// (unshadowed, occlusion) relative RMSE of `sources` plus an unoccludable `ambient`.
    fn errors(&self, sources: &Sources, ambient: &(dyn Fn(DVec3) -> f64 + Sync)) -> (f64, f64) {
        let unshadowed: Vec<f64> = self.normals.par_iter().map(|&n| sources.unshadowed(n) + ambient(n)).collect();
        let occluded: Vec<f64> = self.cases.par_iter().map(|c| sources.occluded(c) + ambient(c.normal)).collect();
        (relative_rmse(&unshadowed, &self.unshadowed), relative_rmse(&occluded, &self.occluded))
    }
}

/// The occlusion metric's expectation over its case distribution, as a function of the chord
/// between two directions: K(|u − v|) = E_cases[g(u)·g(v)] with g(d) = max(0, n·d) for d outside
/// the cap and 0 inside (the distribution is invariant under rotations, so K depends on the
/// chord alone). The expected squared error of a rig of lights Eᵢ at dᵢ against sources eₜ at pₜ
/// is then an MMD (Gretton et al. 2012) with this kernel,
/// E[(R − M)²] = Σᵢⱼ EᵢEⱼK(dᵢ, dⱼ) − 2 Σᵢₜ Eᵢeₜ K(dᵢ, pₜ) + Σₜₛ eₜeₛ K(pₜ, pₛ),
/// which a choice can use without the noise of a finite set of cases: 4000 of them rarely meet
/// a small sun.
///
/// The cap radius ρ is integrated in closed form (d is outside a cap of axis a iff ρ < ∠(a, d),
/// so P = clamp((∠ − 5°) / 55°, 0, 1)); the normal and the axis by quasi-Monte Carlo, the
/// first points of the 4-D Halton sequence (bases 2, 3 for the normal, 5, 7 for the axis), with
/// the same points for every entry so that the table is smooth in the chord. Its 2^15 points
/// give the table's shape K(c) − K(0) (a constant offset changes no MMD between equal
/// energies) to 5·10⁻³, what 2^18 pseudo-random pairs give; the 2^15 pseudo-random pairs used
/// before were 3·10⁻² off, enough to mislead crate::descent.
struct OcclusionKernel {
    /// K at chords 0, s, 2s, … 2 (s = 2 / (entries − 1)), divided by m², where
    /// m = E_cases[g(d)], the same for every d, makes the mean of the metric's map side m·E: so
    /// that MMD² / E² is the expected squared *relative* error.
    values: Vec<f64>,
}

impl OcclusionKernel {
    /// The table, made on first use. Made on one thread: a rayon task that blocked here while
    /// the maker's own parallel loop stole it would wait on itself.
    fn get() -> &'static Self {
        static KERNEL: std::sync::OnceLock<OcclusionKernel> = std::sync::OnceLock::new();
        KERNEL.get_or_init(Self::compute)
    }

    fn compute() -> Self {
        // The sequence from its first point (index 0 is the corner of the square).
        let halton = (1..KERNEL_SAMPLES + 1).map(|i| {
            let i = i as u64;
            let normal = sphere_from_square(radical_inverse(i, 2), radical_inverse(i, 3));
            (normal, sphere_from_square(radical_inverse(i, 5), radical_inverse(i, 7)))
        });
        Self::from_pairs(halton, KERNEL_ENTRIES)
    }

    /// The table at `entries` chords, averaging over `pairs` of a normal and an axis (each
    /// uniform on the sphere; the axis is mirrored into the normal's hemisphere).
    fn from_pairs(pairs: impl ExactSizeIterator<Item = (DVec3, DVec3)>, entries: usize) -> Self {
        let count = pairs.len();
        let (lo, hi) = (CAP_RADII_DEGREES.0.to_radians(), CAP_RADII_DEGREES.1.to_radians());
        // P(d outside the cap | axis): 1 beyond the largest radius, 0 within the smallest.
        let outside = |cos_to_axis: f64| {
            if cos_to_axis <= hi.cos() {
                1.0
            } else if cos_to_axis >= lo.cos() {
                0.0
            } else {
                (cos_to_axis.acos() - lo) / (hi - lo)
            }
        };
        // u = +z. A sample adds to no entry unless its normal faces u and its cap can miss u:
        // the others are dropped, and the kept ones carry max(0, n·u) and P(u outside).
        let samples: Vec<(DVec3, DVec3, f64, f64)> = pairs
            .filter_map(|(normal, axis)| {
                let axis = if axis.dot(normal) < 0.0 { -axis } else { axis };
                let at_u = outside(axis.z);
                (normal.z > 0.0 && at_u > 0.0).then_some((normal, axis, normal.z, at_u))
            })
            .collect();
        let mean = samples.iter().map(|&(_, _, facing, at_u)| facing * at_u).sum::<f64>() / count as f64;
        let values = (0..entries)
            .map(|i| {
                let chord = 2.0 * i as f64 / (entries - 1) as f64;
                let angle = 2.0 * (chord / 2.0).min(1.0).asin();
                let v = DVec3::new(angle.sin(), 0.0, angle.cos());
                // Outside both caps is outside the nearer one: P(max(a·u, a·v)) = min of the two.
                let sum: f64 = samples
                    .iter()
                    .map(|&(n, a, facing, at_u)| {
                        let facing_v = n.dot(v);
                        if facing_v > 0.0 {
                            facing * facing_v * at_u.min(outside(a.dot(v)))
                        } else {
                            0.0
                        }
                    })
                    .sum();
                sum / count as f64 / (mean * mean)
            })
            .collect();
        OcclusionKernel { values }
    }

    /// K(|u − v|) / m², linear between entries.
    fn at(&self, u: Vec3, v: Vec3) -> f64 {
        let last = self.values.len() - 1;
        let x = ((u - v).length() * 0.5 * last as f32).clamp(0.0, last as f32);
        let i = (x as usize).min(last - 1);
        let f = (x - i as f32) as f64;
        self.values[i] * (1.0 - f) + self.values[i + 1] * f
    }
}

/// The occlusion kernel's table (crate::descent's MMD uses it too): K at chords 0 … 2 in equal
/// steps, divided by m² as in [`OcclusionKernel`].
pub(crate) fn occlusion_kernel_table() -> &'static [f64] {
    &OcclusionKernel::get().values
}

/// A cheaper, independent measure for choosing between rigs while making one (crate::pipeline),
/// against the map pooled into blocks of about 1.4° (a source per block at the energy-weighted
/// mean direction of its texels): unshadowed error over its own normals, and the *expected*
/// occlusion error over the metric's case distribution (by the module's occlusion kernel) rather
/// than over a sample of cases, so the published cases stay a test the choice never saw.
pub struct Validation {
    sources: Sources,
    normals: Vec<DVec3>,
    unshadowed: Vec<f64>,
    /// Luminance energy of the sources.
    energy: f64,
    kernel: &'static OcclusionKernel,
}

impl Validation {
    /// The map's side of the measure.
    pub fn new(map: &EnvMap) -> Self {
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
        let sources = Sources { dirs, energy };
        let normals = crate::exporters::residual::fibonacci_sphere(VALIDATION_NORMALS);
        let unshadowed = normals.par_iter().map(|&n| sources.unshadowed(n)).collect();
        let energy = sources.energy.iter().map(|&e| e as f64).sum();
        Validation { sources, normals, unshadowed, energy, kernel: OcclusionKernel::get() }
    }

    /// The score of distant `lights` (unit direction, luminance energy) alone, lower is better:
    /// (4 × relative unshadowed RMSE)² plus the expected squared relative occlusion error, less
    /// the map's own term Σₜₛ eₜeₛK (the same for every rig of this map, so left out).
    pub fn score(&self, lights: &[(Vec3, f64)]) -> f64 {
        let rig = Sources { dirs: lights.iter().map(|l| l.0).collect(), energy: lights.iter().map(|l| l.1 as f32).collect() };
        let unshadowed: Vec<f64> = self.normals.par_iter().map(|&n| rig.unshadowed(n)).collect();
        let unshadowed = relative_rmse(&unshadowed, &self.unshadowed);
        let kernel = self.kernel;
        let occlusion: f64 = (0..lights.len())
            .into_par_iter()
            .map(|i| {
                let (d, e) = lights[i];
                // K is symmetric: the pairs after this light, counted for both, and itself.
                let after: f64 = lights[i + 1..].iter().map(|&(o, f)| f * kernel.at(d, o)).sum();
                let with_rig = e * kernel.at(d, d) + 2.0 * after;
                let with_map: f64 = self.sources.dirs.iter().zip(&self.sources.energy).map(|(&p, &f)| f as f64 * kernel.at(d, p)).sum();
                e * (with_rig - 2.0 * with_map)
            })
            .sum();
        (UNSHADOWED_WEIGHT * unshadowed).powi(2) + occlusion / (self.energy * self.energy)
    }
}

/// RMS(a − b) / mean(b).
pub(crate) fn relative_rmse(a: &[f64], b: &[f64]) -> f64 {
    let n = b.len() as f64;
    let mean = b.iter().sum::<f64>() / n;
    let rms = (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / n).sqrt();
    if mean > 0.0 {
        rms / mean
    } else {
        0.0
    }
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
        let cases = Cases::PUBLISHED.draw();
        assert_eq!(cases.len(), OCCLUSION_CASES);
        assert!(cases.iter().all(|c| c.axis.dot(c.normal) >= 0.0));
        let radii: Vec<f64> = cases.iter().map(|c| c.cos_radius.acos().to_degrees()).collect();
        assert!(radii.iter().all(|r| (5.0..=60.0).contains(r)));
        // Uniform normals: the mean is near the origin.
        let mean = cases.iter().fold(DVec3::ZERO, |a, c| a + c.normal) / cases.len() as f64;
        assert!(mean.length() < 0.05);
        // Fixed forever: the first case is what an independent SplitMix64 of the seed gives
        // (checked in Python), to the last bits trigonometry may round differently.
        let first = &cases[0];
        let near = |a: DVec3, b: [f64; 3]| (a - DVec3::from_array(b)).length() < 1e-12;
        assert!(near(first.normal, [0.34057669892161013, -0.3877121645676339, 0.8565551877129336]), "{first:?}");
        assert!(near(first.axis, [-0.7778207746033411, -0.2198346379769132, 0.5887848287286435]), "{first:?}");
        assert!((first.cos_radius - 0.6747248298562492).abs() < 1e-12, "{first:?}");
        // More cases of the same seed continue the same stream; another seed is another draw.
        let more = Cases { count: 2 * OCCLUSION_CASES, ..Cases::PUBLISHED }.draw();
        assert!(cases.iter().zip(&more).all(|(a, b)| a.normal == b.normal && a.axis == b.axis && a.cos_radius == b.cos_radius));
        let other = Cases { seed: 99, ..Cases::PUBLISHED }.draw();
        assert!(cases.iter().zip(&other).all(|(a, b)| a.normal != b.normal));
    }

    #[test]
    fn the_occlusion_kernel_gives_the_metrics_expected_error() {
        // A rig that misses its sources: the kernel's squared relative error against the mean
        // over 100000 sampled cases.
        let mut rng = SplitMix64(7);
        let mut points = |n: usize, scale: f64| -> Sources {
            let (dirs, energy) = (0..n).map(|_| (rng.next_dir().as_vec3(), (scale * (0.5 + rng.next_f64())) as f32)).unzip();
            Sources { dirs, energy }
        };
        let (map, rig) = (points(300, 1.0), points(12, 25.0));
        let kernel = OcclusionKernel::get();
        // Σ over pairs of a's and b's sources of their energies' product times K.
        let cross = |a: &Sources, b: &Sources| -> f64 {
            let with_b = |u: Vec3| -> f64 { b.dirs.iter().zip(&b.energy).map(|(&v, &f)| f as f64 * kernel.at(u, v)).sum() };
            a.dirs.iter().zip(&a.energy).map(|(&u, &e)| e as f64 * with_b(u)).sum()
        };
        let energy: f64 = map.energy.iter().map(|&e| e as f64).sum();
        let expected = (cross(&rig, &rig) - 2.0 * cross(&rig, &map) + cross(&map, &map)) / (energy * energy);

        let cases = Cases { seed: SEED ^ 1, count: 100_000 }.draw();
        let (rig_side, map_side): (Vec<f64>, Vec<f64>) = cases.par_iter().map(|c| (rig.occluded(c), map.occluded(c))).unzip();
        let sampled = relative_rmse(&rig_side, &map_side).powi(2);
        assert!((expected / sampled - 1.0).abs() < 0.02, "kernel {expected} vs cases {sampled}");
    }

    #[test]
    fn the_kernels_quasi_random_table_has_the_shape_of_a_much_larger_random_one() {
        // K(c) − K(0) is what an MMD between equal energies sees. 2^21 pseudo-random pairs are
        // about 2·10⁻³ off; the table's 2^15 Halton points must be within 10⁻²; as many
        // pseudo-random pairs are 3·10⁻² off.
        let entries = 33;
        let halton = OcclusionKernel::get();
        let mut rng = SplitMix64(0x6b65_726e_656c);
        let random = |n: usize, rng: &mut SplitMix64| {
            let pairs: Vec<(DVec3, DVec3)> = (0..n).map(|_| (rng.next_dir(), rng.next_dir())).collect();
            OcclusionKernel::from_pairs(pairs.into_iter(), entries).values
        };
        let reference = random(1 << 21, &mut rng);
        let few = random(KERNEL_SAMPLES, &mut rng);
        let step = (KERNEL_ENTRIES - 1) / (entries - 1);
        let shape_error = |values: &dyn Fn(usize) -> f64| -> f64 {
            (0..entries).map(|i| ((values(i) - values(0)) - (reference[i] - reference[0])).abs()).fold(0.0, f64::max)
        };
        let (ours, theirs) = (shape_error(&|i| halton.values[i * step]), shape_error(&|i| few[i]));
        assert!(ours < 1e-2 && ours < theirs / 2.0, "Halton {ours}, pseudo-random {theirs}");
    }

    #[test]
    fn tiles_sum_every_texel_of_the_map() {
        // A dim sky, a bright sun across the seam and texels with no light (which tiles skip),
        // in tiles of 2 × 2 texels and blocks of 16 × 16: the tiled sums are the texel-by-texel
        // ones.
        let (w, h) = (128, 64);
        let pixels = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                let sun = if !(2..=125).contains(&x) && (20..23).contains(&y) { 5e4 } else { 0.0 };
                let dark = if (40..60).contains(&x) && y > 50 { 0.0 } else { 1.0 };
                [(0.2 + (i * 37 % 11) as f32 * 0.1) * dark + sun; 3]
            })
            .collect();
        let map = EnvMap::new(w, h, pixels);
        let tiled = TiledSources::new(&map, 64);
        let texels = TiledSources::new(&map, w).texels; // tiles of one texel: every texel in turn
        assert!(tiled.tiles.len() < 64 * 32 + 1 && tiled.blocks.len() == 8 * 4 && tiled.texels.dirs.len() == texels.dirs.len());
        // Each texel in one tile, each tile in one block, in order.
        let runs = |parts: &[Tile], whole: usize| parts.windows(2).all(|p| p[0].end == p[1].start) && parts.last().unwrap().end == whole;
        assert!(runs(&tiled.tiles, texels.dirs.len()) && runs(&tiled.blocks, tiled.tiles.len()) && tiled.blocks[0].start == 0);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * b.abs().max(1e-3);
        let normals = crate::exporters::residual::fibonacci_sphere(NORMALS);
        assert!(normals.iter().all(|&n| close(tiled.unshadowed(n), texels.unshadowed(n))));
        let cases = Cases::PUBLISHED.draw();
        let (mut by_block, mut by_tile, mut by_texel) = (0, 0, 0);
        for case in &cases {
            let (a, b) = (tiled.occluded(case), texels.occluded(case));
            assert!(close(a, b), "{case:?}: {a} tiled, {b} texel by texel");
            let decided = |t: &Tile| t.occluded(case.normal, Cap::of(case)).is_some();
            for block in &tiled.blocks {
                let tiles = &tiled.tiles[block.start..block.end];
                if decided(block) {
                    by_block += tiles.len();
                } else {
                    let (d, v) = tiles.iter().fold((0, 0), |(d, v), t| if decided(t) { (d + 1, v) } else { (d, v + 1) });
                    (by_tile, by_texel) = (by_tile + d, by_texel + v);
                }
            }
        }
        // Most tiles are decided by bounds, their block's or their own, and nearly half by their
        // block's, even with blocks 45° across: that is the speed.
        assert!(
            2 * by_block > by_tile && by_tile > 2 * by_texel,
            "tiles decided by their block {by_block}, by themselves {by_tile}, neither {by_texel}"
        );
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
            let params = crate::pipeline::Params { lambda: -1e9, budget: crate::pipeline::Budget::Lights(w * h), ..Default::default() };
            crate::pipeline::extract(&loaded, &params, &|_| {}).unwrap()
        };
        let reference = Reference::new(&map);
        let m = reference.measure(&loaded_rig);
        assert!(m.unshadowed < 1e-3 && m.occlusion < 1e-3, "{m:?}");
    }
}
