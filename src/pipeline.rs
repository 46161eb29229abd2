//! The whole conversion, stage by stage: threshold → components → partition → lights and
//! residual → rig, with energy accounted for exactly (map = lights + residual, per channel).

use crate::components;
use crate::descent::{self, MapSide};
use crate::error::{Error, Result};
use crate::input::Loaded;
use crate::lights::Light;
use crate::methods::{self, Method};
use crate::metrics::Validation;
use crate::partition::{self, Point, Stop};
use crate::refine;
use crate::rig::{Energy, Parameters, Residual, Rig, RigLight, FRAME, GENERATOR, SCHEMA, SH_BASIS};
use crate::sh;
use crate::threshold::Threshold;
use glam::{DVec3, Vec3};
use rayon::prelude::*;
use std::sync::OnceLock;

/// How many lights to make.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Budget {
    /// Exactly this many (fewer if fewer texels are above τ), shared by energy × radius
    /// (crate::partition).
    Lights(usize),
    /// Split every component until each light's solid angle is below ε steradians (the seed's form).
    Epsilon(f64),
}

/// Extraction options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// λ of τ = μ + λσ.
    pub lambda: f64,
    /// The light budget.
    pub budget: Budget,
    /// Order of the residual's SH expansion.
    pub sh_order: usize,
    /// How lights are found.
    pub method: Method,
}

impl Default for Params {
    fn default() -> Self {
        Params { lambda: DEFAULT_LAMBDA, budget: Budget::Lights(DEFAULT_LIGHTS), sh_order: 2, method: Method::Sis }
    }
}

/// Default λ (README, "Choosing λ").
pub const DEFAULT_LAMBDA: f64 = -1.0;
/// Default light budget.
pub const DEFAULT_LIGHTS: usize = 64;
/// Highest SH order accepted.
pub const MAX_SH_ORDER: usize = 8;
/// The most lights `--epsilon` may be bound to make: the clustering's cost grows as the count
/// squared (55 thousand lights on a 1K map in 5.5 s, 189 thousand in 86 s; ε = 1e-9, a light a
/// texel, ran for over ten minutes), and no consumer takes a rig of more.
pub const MAX_EPSILON_LIGHTS: usize = 100_000;

/// Relative tolerance of the energy check (map = lights + residual, per channel).
pub const ENERGY_TOLERANCE: f64 = 1e-6;

/// Refuses the sis method's own options, `--epsilon` and a λ other than the default, for a run
/// of `methods` that leaves sis out: the published methods make N lights of the whole map,
/// whatever τ, so ε would have no region to split and λ would change only the rig's record.
pub fn sis_only(methods: &[Method], epsilon: bool, lambda: f64) -> Result<()> {
    let option = match (epsilon, lambda != DEFAULT_LAMBDA) {
        _ if methods.contains(&Method::Sis) => return Ok(()),
        (true, _) => "--epsilon",
        (_, true) => "--lambda",
        _ => return Ok(()),
    };
    let names: Vec<&str> = methods.iter().map(|m| m.name()).collect();
    Err(Error::usage(format!(
        "{option} is for the sis method, not {}: the published methods make --lights N lights of the whole map, whatever τ",
        names.join(", ")
    )))
}

/// Runs the pipeline on a loaded map. `stage` is told the name of each stage as it starts.
pub fn extract(loaded: &Loaded, params: &Params, stage: &(dyn Fn(&str) + Sync)) -> Result<Rig> {
    extract_with_texels(loaded, params, stage).map(|(rig, _)| rig)
}

/// [`extract`], also giving each of the rig's lights the texels it stands for (in the rig's
/// order), which the rig file only counts: what a soft preview (crate::preview) spreads it over.
pub fn extract_with_texels(loaded: &Loaded, params: &Params, stage: &(dyn Fn(&str) + Sync)) -> Result<(Rig, Vec<Vec<u32>>)> {
    Prepared::new(loaded, params.lambda, stage)?.extract_with_texels(params, stage)
}

/// A map at one λ, with what every rig of it shares made once however many rigs are asked of it
/// (compare's methods and light counts, `--target-error`'s search): the threshold, and for the
/// seed method the bright components as points and the map's sides of the validation measure
/// and of the descent, each made when a rig first needs it. The rigs are the same as
/// [`extract_with_texels`] makes one at a time.
pub struct Prepared<'a> {
    loaded: &'a Loaded,
    /// τ, with the λ it was measured at.
    threshold: Threshold,
    bright: OnceLock<Bright>,
}

impl<'a> Prepared<'a> {
    /// Measures the threshold of `loaded` at `lambda` (`stage` is told).
    pub fn new(loaded: &'a Loaded, lambda: f64, stage: &(dyn Fn(&str) + Sync)) -> Result<Self> {
        stage("threshold");
        Ok(Prepared { loaded, threshold: Threshold::measure(&loaded.map, lambda)?, bright: OnceLock::new() })
    }

    /// The map's rig for `params`, whose λ must be this map's, and each light's texels.
    pub fn extract_with_texels(&self, params: &Params, stage: &(dyn Fn(&str) + Sync)) -> Result<(Rig, Vec<Vec<u32>>)> {
        let lambda = self.threshold.lambda;
        assert!(params.lambda.to_bits() == lambda.to_bits(), "prepared at λ {lambda}, asked for λ {}", params.lambda);
        make_rig(self, params, stage)
    }

    /// Makes now what the seed method's rigs at a light count share, rather than beside the
    /// first one's candidates: so that a caller can time it apart.
    pub fn share_seed_method(&self, stage: &(dyn Fn(&str) + Sync)) {
        self.bright(stage).sides(&self.loaded.map, true);
    }

    /// The bright components, found and pooled the first time (`stage` is told).
    fn bright(&self, stage: &(dyn Fn(&str) + Sync)) -> &Bright {
        self.bright.get_or_init(|| Bright::new(&self.loaded.map, &self.threshold, stage))
    }
}

/// [`Prepared::extract_with_texels`]: the lights, the residual and the energy check.
fn make_rig(prepared: &Prepared, params: &Params, stage: &(dyn Fn(&str) + Sync)) -> Result<(Rig, Vec<Vec<u32>>)> {
    if params.sh_order > MAX_SH_ORDER {
        return Err(Error::invalid(format!("--sh-order must be at most {MAX_SH_ORDER}")));
    }
    // λ is the caller's to check: compare prepares one threshold for every method it runs.
    sis_only(&[params.method], matches!(params.budget, Budget::Epsilon(_)), DEFAULT_LAMBDA)?;
    let (loaded, threshold) = (prepared.loaded, prepared.threshold);
    let map = &loaded.map;
    let grid = map.grid;

    let exact = params.method != Method::Importance;
    let (mut lights, components, components_in_residual) = match (params.method, params.budget) {
        (Method::Sis, _) => sis_lights(map, prepared.bright(stage), params.budget, stage)?,
        (_, Budget::Epsilon(_)) => unreachable!("sis_only refuses --epsilon for the other methods"),
        (method, Budget::Lights(n)) => {
            stage(method.name());
            let clusters = match method {
                Method::MedianCut => methods::median_cut::clusters(map, n),
                Method::VarianceMin => methods::variance_min::clusters(map, n),
                Method::Kmeans => methods::kmeans::clusters(map, n),
                _ => Vec::new(),
            };
            let lights = if method == Method::Importance {
                methods::importance::lights(map, n)
            } else {
                clusters.into_par_iter().map(|texels| Light::from_texels(map, texels, 0)).collect()
            };
            (lights, 0, 0)
        }
    };
    // A cell of black texels alone (when fewer texels give light than lights are asked for,
    // as at τ < 0 on a mostly black map) is no light: its texels, of no energy, go to the
    // residual rather than to a light that a target would draw and shade for nothing.
    lights.retain(|l| l.irradiance.iter().any(|&e| e > 0.0));
    lights.sort_by(Light::brightest_first);

    stage("residual");
    // Importance samples stand for the whole map: no residual.
    let mut in_light = vec![!exact; grid.len()];
    for light in &lights {
        for &t in &light.texels {
            in_light[t as usize] = true;
        }
    }
    let residual_of = |x: usize, y: usize| {
        let i = grid.index(x, y);
        if in_light[i] {
            [0.0; 3]
        } else {
            map.pixels[i]
        }
    };
    let coefficients = sh::project_latlong(params.sh_order, grid, residual_of);
    let residual_energy = map.energy_of(residual_of);

    let map_energy = map.energy();
    let light_energy = lights.iter().fold([0.0; 3], |a, l| [a[0] + l.irradiance[0], a[1] + l.irradiance[1], a[2] + l.irradiance[2]]);
    for c in (0..3).filter(|_| exact) {
        let sum = light_energy[c] + residual_energy[c];
        let scale = map_energy[c].abs().max(f64::MIN_POSITIVE);
        if (sum - map_energy[c]).abs() > ENERGY_TOLERANCE * scale && map_energy[c] > 0.0 {
            return Err(Error::invalid(format!(
                "internal error: energy not conserved in channel {c}: lights {} + residual {} != map {}",
                light_energy[c], residual_energy[c], map_energy[c]
            )));
        }
    }

    let (lights_requested, epsilon) = match params.budget {
        Budget::Lights(n) => (Some(n), None),
        Budget::Epsilon(e) => (None, Some(e)),
    };
    let rig = Rig {
        schema: SCHEMA.into(),
        generator: Some(GENERATOR.into()),
        frame: FRAME.into(),
        source: Some(loaded.source.clone()),
        parameters: Some(Parameters {
            method: params.method.name().into(),
            lambda: params.lambda,
            lights_requested,
            epsilon,
            sh_order: params.sh_order,
            threshold,
            components,
            components_in_residual,
        }),
        lights: lights
            .iter()
            .enumerate()
            .map(|(rank, l)| RigLight {
                id: format!("light-{rank:03}"),
                direction: l.direction.to_array(),
                irradiance: l.irradiance,
                solid_angle: l.solid_angle,
                angular_diameter: l.angular_diameter(),
                radiance: l.radiance(),
                component: l.component,
                texels: l.texels.len(),
            })
            .collect(),
        residual: Residual { sh_order: params.sh_order, basis: SH_BASIS.into(), coefficients, energy: residual_energy },
        energy: Energy { map: map_energy, lights: light_energy, residual: residual_energy },
        clamped: Some(loaded.clamped),
    };
    Ok((rig, lights.into_iter().map(|l| l.texels).collect()))
}

/// Lights are found on points of a map at most this wide: the texels of a wider map are pooled
/// into square blocks first (a 4K map's 4×4 texels, 0.35° across), and each light then sums
/// its blocks' texels at full resolution, so E stays exact.
pub const WORKING_WIDTH: usize = 1024;

/// Insertion weights tried in count mode (crate::partition); the partition whose lights score
/// best on the validation measure (crate::metrics::Validation) after [`CANDIDATE_ITERATIONS`]
/// of refinement is refined to the end and kept. Measured on the shared maps, each wins
/// somewhere: 0 or 0.5 at 16 lights, 0.5 on the studio map, 1 on interiors at 64 and at 256.
pub const INSERTION_WEIGHTS: [f64; 3] = [0.0, 0.5, 1.0];
/// Refinement iterations a candidate gets before the choice: the choice at 16 of the 40 is the
/// choice at 40 in 18 of the 24 cells of the shared maps (README), and 16 take half the time of
/// 40 (late iterations look at few points).
pub const CANDIDATE_ITERATIONS: usize = 2 * refine::RESUME_EVERY;

/// Index of the block of side `block` texels that holds texel `t`, row-major over the blocks.
fn block_of(t: u32, grid: crate::sphere::LatLong, block: usize) -> usize {
    let (x, y) = (t as usize % grid.width, t as usize / grid.width);
    (y / block) * grid.width.div_ceil(block) + x / block
}

/// `texels` (ascending) reordered so that each block's texels are together, blocks in order,
/// ascending within a block. A band of block rows is a run of the ascending texels and takes
/// the same positions in the output, so the bands are sorted side by side, each by a counting
/// sort on the block column (a sort for bands with fewer texels than columns).
fn group_by_block(texels: &[u32], grid: crate::sphere::LatLong, block: usize) -> Vec<u32> {
    let columns = grid.width.div_ceil(block);
    let column = |t: u32| t as usize % grid.width / block;
    let band = |t: u32| t as usize / grid.width / block;
    let mut grouped = vec![0u32; texels.len()];
    let mut bands = Vec::new();
    let mut rest = grouped.as_mut_slice();
    for run in texels.chunk_by(|&a, &b| band(a) == band(b)) {
        let (out, tail) = rest.split_at_mut(run.len());
        bands.push((run, out));
        rest = tail;
    }
    bands.into_par_iter().for_each(|(run, out)| {
        if run.len() < columns {
            out.copy_from_slice(run);
            out.sort_by_key(|&t| (column(t), t));
            return;
        }
        let mut start = vec![0usize; columns + 1];
        for &t in run {
            start[column(t) + 1] += 1;
        }
        for c in 0..columns {
            start[c + 1] += start[c];
        }
        for &t in run {
            let c = column(t);
            out[start[c]] = t;
            start[c] += 1;
        }
    });
    grouped
}

/// Which texels of a component each of its pooled points (one per block of the working grid)
/// stands for.
struct Pooled {
    /// The component's texels, grouped by point.
    texels: Vec<u32>,
    /// Point `i` stands for `texels[starts[i]..starts[i + 1]]`.
    starts: Vec<usize>,
    /// The map's grid and the side of the blocks pooled into a point.
    grid: crate::sphere::LatLong,
    block: usize,
}

impl Pooled {
    /// Pools a component's texels: the points, and which texels each stands for.
    fn new(map: &crate::input::EnvMap, texels: Vec<u32>, block: usize) -> (Vec<Point>, Self) {
        let grid = map.grid;
        let key = |t: u32| block_of(t, grid, block);
        let texels = if block == 1 { texels } else { group_by_block(&texels, grid, block) };
        let (mut points, mut starts) = (Vec::new(), vec![0]);
        let mut i = 0;
        while i < texels.len() {
            let k = key(texels[i]);
            let (mut weighted, mut plain, mut solid_angle, mut energy) = (DVec3::ZERO, DVec3::ZERO, 0.0, 0.0);
            while i < texels.len() && key(texels[i]) == k {
                let t = texels[i] as usize;
                let (x, y) = (t % grid.width, t / grid.width);
                let (dir, e) = (map.table().dir(x, y), map.texel_energy(t));
                weighted += dir * e.max(0.0);
                plain += dir;
                solid_angle += map.table().solid_angle(y);
                energy += e;
                i += 1;
            }
            let dir = partition::direction_of(weighted, plain);
            points.push(Point { dir, solid_angle, energy });
            starts.push(i);
        }
        (points, Pooled { texels, starts, grid, block })
    }

    /// The texels of `cell`, ascending, without sorting them (sorting took a tenth of a 4K
    /// map's extraction): the points are in block order and each point's texels ascend, so
    /// reading a cell's points one band of block rows at a time, texel row by texel row, gives
    /// row-major order.
    fn texels_of(&self, cell: &partition::Cell) -> Vec<u32> {
        let (grid, block) = (self.grid, self.block);
        let row = |t: u32| t as usize / grid.width;
        let band_of = |p: u32| row(self.point_texels(p)[0]) / block;
        let mut texels = Vec::new();
        for band in cell.members.chunk_by(|&a, &b| band_of(a) == band_of(b)) {
            let mut rests: Vec<&[u32]> = band.iter().map(|&p| self.point_texels(p)).collect();
            let first_row = band_of(band[0]) * block;
            for y in first_row..(first_row + block).min(grid.height) {
                for rest in &mut rests {
                    let n = rest.iter().take_while(|&&t| row(t) == y).count();
                    texels.extend_from_slice(&rest[..n]);
                    *rest = &rest[n..];
                }
            }
        }
        texels
    }

    /// The working-grid block of every point.
    fn blocks(&self) -> Vec<u32> {
        (0..self.starts.len() - 1).map(|p| block_of(self.point_texels(p as u32)[0], self.grid, self.block) as u32).collect()
    }

    /// The texels point `p` stands for, ascending.
    fn point_texels(&self, p: u32) -> &[u32] {
        &self.texels[self.starts[p as usize]..self.starts[p as usize + 1]]
    }
}

/// The seed method's view of a map at one λ: the components above τ as points of the working
/// grid, with what each point stands for, and (made when a light count first asks) the map's
/// side of the validation measure and, if the descent runs, of the descent.
struct Bright {
    points: Vec<Vec<Point>>,
    pooled: Vec<Pooled>,
    /// The brightest point of each component, where its clustering starts.
    seeds: Vec<usize>,
    /// The working-grid block of every point, and the working grid's size.
    blocks: Vec<Vec<u32>>,
    grid: (usize, usize),
    validation: OnceLock<Validation>,
    map_side: OnceLock<MapSide>,
}

impl Bright {
    fn new(map: &crate::input::EnvMap, threshold: &Threshold, stage: &(dyn Fn(&str) + Sync)) -> Self {
        stage("components");
        let found = components::find(map, threshold);

        stage("partition");
        let block = map.grid.width.div_ceil(WORKING_WIDTH).max(1);
        // Consumed: the texel lists live on in the pooled points only.
        let (points, pooled): (Vec<Vec<Point>>, Vec<Pooled>) = found.into_par_iter().map(|c| Pooled::new(map, c.texels, block)).unzip();
        let seeds = points
            .iter()
            .map(|points| (0..points.len()).max_by(|&a, &b| points[a].energy.total_cmp(&points[b].energy).then(b.cmp(&a))).unwrap_or(0))
            .collect();
        let blocks = pooled.iter().map(Pooled::blocks).collect();
        let grid = (map.grid.width.div_ceil(block), map.grid.height.div_ceil(block));
        Bright { points, pooled, seeds, blocks, grid, validation: OnceLock::new(), map_side: OnceLock::new() }
    }

    /// The validation measure's map side.
    fn validation(&self, map: &crate::input::EnvMap) -> &Validation {
        self.validation.get_or_init(|| Validation::new(map))
    }

    /// The descent's map side.
    fn map_side(&self) -> &MapSide {
        self.map_side.get_or_init(|| MapSide::new(&self.points, &self.blocks, self.grid))
    }

    /// The validation measure's map side and, for a `descent`, the descent's, side by side.
    fn sides(&self, map: &crate::input::EnvMap, descent: bool) -> &Validation {
        rayon::join(|| self.validation(map), || descent.then(|| self.map_side())).0
    }
}

/// A lower bound of the lights ε-mode clustering makes of `point_sets`: a piece is under ε or a
/// single point, so a point of ε or more is a light alone and the rest of a component takes at
/// least its solid angle over ε.
fn fewest_epsilon_lights(point_sets: &[Vec<Point>], eps: f64) -> usize {
    point_sets
        .iter()
        .map(|points| {
            let (alone, rest) =
                points.iter().fold((0, 0.0), |(n, o), p| if p.solid_angle >= eps { (n + 1, o) } else { (n, o + p.solid_angle) });
            alone + (rest / eps).ceil() as usize
        })
        .sum()
}

/// The seed method's lights: components above τ, cut by farthest-point clustering; in count
/// mode refined by weighted Lloyd iterations (crate::refine), chosen between insertion weights
/// by the validation measure, then descended on the metrics' expected error, with split and
/// merge (crate::descent). Returns the lights, the number of components and how many got no
/// light.
fn sis_lights(
    map: &crate::input::EnvMap,
    bright: &Bright,
    budget: Budget,
    stage: &(dyn Fn(&str) + Sync),
) -> Result<(Vec<Light>, usize, usize)> {
    let Bright { points: point_sets, pooled, seeds, blocks, grid, .. } = bright;
    let cells = match budget {
        Budget::Epsilon(eps) => {
            if !(eps.is_finite() && eps > 0.0) {
                return Err(Error::invalid("--epsilon must be a positive solid angle"));
            }
            let fewest = fewest_epsilon_lights(point_sets, eps);
            if fewest > MAX_EPSILON_LIGHTS {
                let area: f64 = point_sets.iter().flatten().map(|p| p.solid_angle).sum();
                return Err(Error::invalid(format!(
                    "--epsilon {eps:e} cuts the {area:.3} sr above τ into at least {fewest} lights, more than \
                     {MAX_EPSILON_LIGHTS}: give ε above {:.2e} sr, or --lights N",
                    area / MAX_EPSILON_LIGHTS as f64
                )));
            }
            point_sets
                .par_iter()
                .zip(seeds)
                .map(|(points, &seed)| partition::farthest_point_clusters(points, seed, Stop::SolidAngle(eps)))
                .collect()
        }
        Budget::Lights(n) => {
            stage("refine");
            let refine_all = |cells: Vec<Vec<partition::Cell>>, iterations: usize| -> Vec<Vec<partition::Cell>> {
                cells.into_par_iter().zip(point_sets).map(|(cells, points)| refine::refine(points, cells, iterations)).collect()
            };
            // The candidates run side by side (clustering is sequential within a component), and
            // beside them the validation measure and the descent's map side are made (the
            // latter when the count asked for has a descent: fewer lights may still have one).
            let (validation, candidates) = rayon::join(
                || bright.sides(map, n <= descent::MAX_LIGHTS),
                || -> Vec<_> {
                    INSERTION_WEIGHTS
                        .par_iter()
                        .map(|&weight| refine_all(partition::share_lights(n, point_sets, seeds, weight), CANDIDATE_ITERATIONS))
                        .collect()
                },
            );
            // Scored on the points' sums: the full-resolution lights are made once, for the winner.
            let best = candidates
                .into_iter()
                .map(|cells| {
                    let sources: Vec<(Vec3, f64)> = cells
                        .iter()
                        .zip(point_sets)
                        .flat_map(|(cells, points)| cells.iter().map(|cell| partition::source_of(points, cell)))
                        .collect();
                    (validation.score(&sources), cells)
                })
                .reduce(|best, next| if next.0 < best.0 { next } else { best });
            let refined = refine_all(best.map(|(_, cells)| cells).unwrap_or_default(), refine::ITERATIONS - CANDIDATE_ITERATIONS);
            if refined.iter().map(Vec::len).sum::<usize>() > descent::MAX_LIGHTS {
                refined
            } else {
                stage("descent");
                descent::descend(bright.map_side(), point_sets, blocks, *grid, refined)
            }
        }
    };
    // One task per light, not per component: the default's one component has them all.
    let lights: Vec<Light> = cells
        .iter()
        .zip(pooled)
        .enumerate()
        .flat_map(|(component, (cells, pooled))| cells.iter().map(move |cell| (component, cell, pooled)))
        .collect::<Vec<_>>()
        .into_par_iter()
        .map(|(component, cell, pooled)| Light::from_texels(map, pooled.texels_of(cell), component))
        .collect();
    let in_residual = cells.iter().filter(|c| c.is_empty()).count();
    Ok((lights, point_sets.len(), in_residual))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::EnvMap;
    use crate::sphere::LatLong;

    /// A 30 × 15 map (not a multiple of the 4-texel block) and three texel sets: every texel and
    /// an irregular 40% (the counting sort), and an irregular 5% (bands with fewer texels than
    /// the 8 block columns: the sort).
    fn cases() -> (EnvMap, [Vec<u32>; 3]) {
        let grid = LatLong::new(30, 15);
        let pixels = (0..grid.len()).map(|i| [1.0 + (i % 7) as f32, 2.0, 0.5]).collect();
        let all: Vec<u32> = (0..grid.len() as u32).collect();
        let some = |percent| all.iter().copied().filter(|t| (t * 7919) % 100 < percent).collect::<Vec<u32>>();
        let (many, few) = (some(40), some(5));
        (EnvMap::new(grid.width, grid.height, pixels), [all, many, few])
    }

    #[test]
    fn grouping_by_block_orders_by_block_then_texel() {
        let (map, sets) = cases();
        for texels in sets {
            let mut expected = texels.clone();
            expected.sort_by_key(|&t| (block_of(t, map.grid, 4), t));
            assert_eq!(group_by_block(&texels, map.grid, 4), expected);
        }
    }

    #[test]
    fn a_cells_texels_come_out_ascending_and_complete() {
        let (map, sets) = cases();
        for texels in sets {
            let (points, pooled) = Pooled::new(&map, texels.clone(), 4);
            // Cells of scattered points: every third point, and the rest.
            let (a, b): (Vec<u32>, Vec<u32>) = (0..points.len() as u32).partition(|p| p % 3 == 0);
            let mut union = Vec::new();
            for members in [a, b] {
                let cell = partition::Cell { centre: members[0], members: members.clone() };
                let got = pooled.texels_of(&cell);
                let mut expected: Vec<u32> = members.iter().flat_map(|&p| pooled.point_texels(p).iter().copied()).collect();
                expected.sort_unstable();
                assert_eq!(got, expected);
                union.extend(got);
            }
            union.sort_unstable();
            assert_eq!(union, texels);
        }
    }

    /// The bound `--epsilon` is refused by is at most what the clustering makes, down to ε below
    /// a point's solid angle, where every point is a light; and it is near what it makes.
    #[test]
    fn the_fewest_epsilon_lights_bound_what_the_clustering_makes() {
        let grid = LatLong::new(64, 32);
        let pixels = (0..grid.len()).map(|i| [(1 + (i * 7919) % 13) as f32, 1.0, 0.5]).collect();
        let map = EnvMap::new(grid.width, grid.height, pixels);
        let bright = Bright::new(&map, &Threshold::measure(&map, 0.0).unwrap(), &|_| {});
        for eps in [1.0, 0.1, 0.01, 3e-3, 1e-3, 1e-6] {
            let made: usize = bright
                .points
                .iter()
                .zip(&bright.seeds)
                .map(|(points, &seed)| partition::farthest_point_clusters(points, seed, Stop::SolidAngle(eps)).len())
                .sum();
            let fewest = fewest_epsilon_lights(&bright.points, eps);
            assert!(fewest <= made && made <= 4 * fewest, "ε {eps}: at least {fewest}, made {made}");
        }
    }
}
