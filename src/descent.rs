//! Stage 4c, descent: moves points across cell boundaries while the error the metrics expect
//! falls, then whole lights, by split and merge.
//!
//! Lloyd refinement (crate::refine) minimises a distortion, which is not what the fidelity
//! metrics measure. Both metrics' expectations are maximum mean discrepancies between the
//! lights and the map (crate::metrics::OcclusionKernel): with Eᵢ, dᵢ a cell's energy and
//! direction and h(d) = Σₜ eₜ K(d, pₜ) the map seen through the kernel,
//!
//!   J = Σᵢⱼ EᵢEⱼ K(dᵢ, dⱼ) − 2 Σᵢ Eᵢ h(dᵢ)   (+ the map's own term, the same for every rig).
//!
//! Moving a point of energy ε at p from cell a to cell b changes J, to first order in ε, by
//! ε (c_b(p) − c_a(p)) with c_i(p) = ∂J/∂Eᵢ + gᵢ·p, where gᵢ = (∂J/∂dᵢ) / |Sᵢ| and Sᵢ the cell's
//! energy-weighted direction sum (dᵢ = Sᵢ/|Sᵢ|, so dᵢ moves by ε (p − (p·dᵢ)dᵢ) / |Sᵢ|). Each
//! round every boundary point proposes its best move to a neighbouring cell; one direction is
//! kept per pair of cells (a swap across a boundary undoes itself), and the largest gains,
//! then the largest half, quarter, … are applied until J, evaluated afresh, falls. Points
//! brighter than [`SMALL_MOVE`] of either cell stay: first order fails for them.
//!
//! h must see the map at working resolution: pooled coarser, it misleads the descent (the
//! kernel has a cusp at zero, so a light's own nearby texels pull with full strength however
//! close). Summing every texel for every light each round is what made this too slow to use;
//! crate::zonal makes h once per map instead, by spherical harmonics far from d and exactly
//! near it, so that a round costs a few hundred kernel lookups per light.
//!
//! J also has a ground term, which the metrics do not: a rig lights scenes that stand on a
//! floor, and a floor blocks every direction below the horizon, so a light across it must not
//! carry energy from one side to the other. The term is [`GROUND_WEIGHT`] × the unshadowed
//! metric's expectation with the lower hemisphere blocked: K gains the unshadowed kernel
//! between two directions both above the horizon, and h the field of the map's points above
//! it through that kernel: a second transform, of degree [`GROUND_DEGREE`], read without near
//! sums, since that kernel is smooth (both sides of J take it band-limited, so J stays an MMD),
//! and so kept without the points' energies and directions (crate::zonal::Smooth).
//! Without the term split and merge (below) put 76.5% of blender-data_studio's energy above
//! the horizon at 64 lights, where the map has 78.8%, and Mitsuba's round trip on it went 1.1%
//! dark.
//!
//! The descent runs twice, first with the kernel's cusp at zero rounded off within one table step
//! (0.45°), then with the cusp kept. Rounded, J is wrong where it matters: on blender-data_interior
//! at 64 lights the descent ended at a J 6% below the squared error measured over 2^18 cases, with
//! the cusp kept within 1% (both with the pseudo-random kernel table crate::metrics had then). But
//! the rounded J is smoother to descend: started on the kept cusp, the descent stalls at 16 lights
//! 4% higher. So the rounded J leads and the kept one finishes. On the kept cusp first order
//! misjudges the largest moves (a light's direction moving over a bright point turns h's slope
//! round), so there each round takes, of its [`SCREENED`] largest first-order moves, those that
//! lower J by their exact change. (Screening the rounded descent's failed rounds too only adds
//! rounds of little gain: blender-data_sunrise at 256 lights, 0.22 → 0.82 s, for nothing
//! measurable.)
//!
//! Moving points cannot move a light: where two neighbouring lights share what one would do
//! almost as well and a third stands for more than one should, the descent stays. So after it
//! comes split and merge, as SMEM does for mixture models (Ueda, Nakano, Ghahramani and Hinton
//! 2000): one cell is cut in two across its principal axis and two neighbouring cells are
//! merged, the light count unchanged. Of the [`SPLIT_MERGE_PAIRS`] cuts that lower J most and
//! as many merges that raise it least, the combinations are ranked by their exact J; the best
//! [`SPLIT_MERGE_TRIALS`] are tried in turn, the cells they touch and their neighbours
//! descending on the rounded kernel, and the first that ends with a lower J on the kept cusp is
//! kept. Most such exchanges raise J before the descent settles them, so ranking alone would
//! keep none. After the last, both descents run again over every cell.

use crate::metrics;
use crate::partition::{Cell, Point};
use crate::zonal;
use glam::{DVec3, Vec3};
use rayon::prelude::*;

/// Weight of the expected squared relative unshadowed error beside the occlusion one. Not the
/// choice's 16 (crate::metrics::Validation): on blender-data_interior at 16 lights, weights 0, 1,
/// 4 and 16 end at 5.04, 4.87, 4.91 and 4.94% occlusion error over 32768 unpublished cases; the
/// unshadowed term steadies the descent even where only occlusion counts.
pub const UNSHADOWED_WEIGHT: f64 = 1.0;
/// At most this many rounds (the shared maps stop after 20–160).
pub const ROUNDS: usize = 200;
/// A point moves only if its energy is at most this share of both cells' energies.
pub const SMALL_MOVE: f64 = 0.01;
/// How many of a round's largest first-order moves the descent on the kept cusp tries by their
/// exact change of J.
pub const SCREENED: usize = 64;
/// Weight of the ground's term beside the occlusion one. The least of those tried (0.03, 0.1,
/// 0.25, 1) that keeps the horizon on the test map at 16 lights and up; on
/// blender-data_interior at 16 lights 0.1, 0.25 and 1 end at 4.74, 4.83 and 4.96% occlusion
/// error over 2^18 unpublished cases (4.72% without the term), on pmndrs-assets_sky 4.35, 5.00%
/// for 0.1 and 0.25.
pub const GROUND_WEIGHT: f64 = 0.1;
/// The degree of the ground's field: the unshadowed kernel's harmonics fall as l⁻⁵, and at
/// this degree K_L is within 8.5e-6 of K(0) of it (6e-5 at 16).
pub const GROUND_DEGREE: usize = 32;
/// At most this many split-and-merge exchanges. The shared maps take 0–4 at 16 lights, 0–10 at
/// 64 and 0–32 at 256 (pmndrs-assets_esplanade, which finds none more with a cap of 64).
pub const SPLIT_MERGES: usize = 32;
/// How many of the best cuts, and of the best merges, split and merge pairs up.
pub const SPLIT_MERGE_PAIRS: usize = 6;
/// How many of the exchanges ranked best are descended before split and merge stops.
pub const SPLIT_MERGE_TRIALS: usize = 3;

/// The most lights the descent is run for (crate::pipeline skips it above). J's pairwise sums make
/// a round cost O(N²): at 2048 lights it took 48 of a 55 s run on blender-data_studio and 52 of
/// 57 s on blender-data_interior, at 10000 11 minutes. It gains nothing measurable there: over the
/// published cases, occlusion error 0.080 / 0.079% (studio, with / without), 0.117 / 0.116%
/// (interior), at 4096 0.032 / 0.030% (studio), preview render error within 0.005%. At 1024 it
/// still mends what a render sees: the interior's render error 0.110% against 0.166%.
pub const MAX_LIGHTS: usize = 1024;

/// Whether the descent's kernel keeps the occlusion kernel's cusp at zero or rounds it off.
#[derive(Clone, Copy)]
enum Cusp {
    Rounded,
    Kept,
}

/// The occlusion kernel plus [`UNSHADOWED_WEIGHT`] × the unshadowed one, per unit of squared
/// map energy, at angle `angle`: the occlusion part by Catmull–Rom between the entries of its
/// table, whose slope is continuous, so that its harmonics (crate::zonal) do not ring at every
/// entry as a polyline's would. Before the first entry the table is mirrored (K even in the
/// angle: the cusp rounded) or continued linearly (K − K(0) ∝ −angle: the cusp kept).
fn kernel(angle: f64, cusp: Cusp) -> f64 {
    let occlusion = metrics::occlusion_kernel_table();
    let last = occlusion.len() - 1;
    let chord = 2.0 * (angle / 2.0).sin();
    let x = (chord / 2.0 * last as f64).clamp(0.0, last as f64);
    let i = (x as usize).min(last - 1);
    let t = x - i as f64;
    // Mirrored or continued at chord 0, held at 2.
    let at = |j: isize| match (j, cusp) {
        (-1, Cusp::Kept) => 2.0 * occlusion[0] - occlusion[1],
        _ => occlusion[j.unsigned_abs().min(last)],
    };
    let (p0, p1, p2, p3) = (at(i as isize - 1), at(i as isize), at(i as isize + 1), at(i as isize + 2));
    let occlusion = p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
    occlusion + UNSHADOWED_WEIGHT * unshadowed_kernel(angle)
}

/// The unshadowed metric's kernel between two directions `angle` apart, divided by the square
/// of its mean irradiance per unit energy (¼): E_n[max(0, n·u) max(0, n·v)] / (1/4)², with
/// ∫ max(0, n·u) max(0, n·v) dn = ⅔ ((π − γ) cos γ + sin γ) for the angle γ between u and v.
fn unshadowed_kernel(angle: f64) -> f64 {
    use std::f64::consts::PI;
    16.0 / (4.0 * PI) * (2.0 / 3.0) * ((PI - angle) * angle.cos() + angle.sin())
}

/// The map as the descent's h sees it: the points being cut into lights (a residual's texels are
/// no light's business), summed into their working-grid blocks at their energy-weighted mean
/// directions, through the kernel with its cusp rounded (crate::zonal), and the kernel that
/// keeps it, which differs only within the field's exact near sums.
pub struct MapSide {
    field: zonal::Field,
    kept: zonal::Kernel,
    ground: zonal::Smooth,
    ground_weight: f64,
}

impl MapSide {
    /// The points of every component (`blocks[c][p]` the block of point p of component c, on a
    /// grid `blocks_wide` × `blocks_high`).
    pub fn new(points: &[Vec<Point>], blocks: &[Vec<u32>], (blocks_wide, blocks_high): (usize, usize)) -> Self {
        let mut energy = vec![0.0; blocks_wide * blocks_high];
        let mut weighted = vec![DVec3::ZERO; blocks_wide * blocks_high];
        for (points, blocks) in points.iter().zip(blocks) {
            for (point, &b) in points.iter().zip(blocks) {
                let e = point.energy.max(0.0);
                energy[b as usize] += e;
                weighted[b as usize] += point.dir.as_dvec3() * e;
            }
        }
        let dir: Vec<DVec3> = weighted
            .iter()
            .enumerate()
            .map(|(b, w)| {
                let (x, y) = (b % blocks_wide, b / blocks_wide);
                let centre = crate::sphere::dir_from_uv((x as f64 + 0.5) / blocks_wide as f64, (y as f64 + 0.5) / blocks_high as f64);
                w.try_normalize().unwrap_or(centre)
            })
            .collect();
        let rounded = zonal::Kernel::of(|a| kernel(a, Cusp::Rounded), blocks_high);
        let kept = rounded.with_near(|a| kernel(a, Cusp::Kept));
        let above: Vec<f64> = energy.iter().zip(&dir).map(|(&e, d)| if above_ground(*d) { e } else { 0.0 }).collect();
        let ground = zonal::Smooth::new(&above, blocks_wide, blocks_high, zonal::Kernel::of(unshadowed_kernel, GROUND_DEGREE));
        let field = zonal::Field::new(energy, dir, blocks_wide, blocks_high, rounded);
        // The two differ within one table step of zero.
        debug_assert!(2.0 / (metrics::occlusion_kernel_table().len() - 1) as f64 <= field.near_angle());
        MapSide { field, kept, ground, ground_weight: GROUND_WEIGHT }
    }

    /// The map side through the kernel with its cusp rounded off or kept, with the ground's term.
    fn through(&self, cusp: Cusp) -> Through<'_> {
        let kernel = match cusp {
            Cusp::Rounded => self.field.kernel(),
            Cusp::Kept => &self.kept,
        };
        Through { map: self.field.through(kernel), ground: &self.ground, ground_weight: self.ground_weight }
    }
}

/// Whether the ground plane leaves direction `d` in view (the rig frame is +Z up).
fn above_ground(d: DVec3) -> bool {
    d.z > 0.0
}

/// J's kernel and h (module notes): the metrics' kernel through the map's field, plus
/// [`GROUND_WEIGHT`] × the unshadowed kernel between directions both above the ground, with the
/// field of the map above it.
#[derive(Clone, Copy)]
struct Through<'a> {
    map: zonal::Through<'a>,
    ground: &'a zonal::Smooth,
    ground_weight: f64,
}

impl Through<'_> {
    /// h and its gradient (in the tangent plane) at unit direction `d`.
    fn at(&self, d: DVec3) -> (f64, DVec3) {
        let (h, grad) = self.map.at(d);
        if !above_ground(d) {
            return (h, grad);
        }
        let (g, grad_g) = self.ground.at(d);
        (h + self.ground_weight * g, grad + grad_g * self.ground_weight)
    }

    /// K between unit directions `a` and `b`, `chord` = |a − b| apart, and its slope in the chord.
    fn kernel(&self, a: DVec3, b: DVec3, chord: f64) -> (f64, f64) {
        let (k, slope) = self.map.kernel().at(chord);
        if !(above_ground(a) && above_ground(b)) {
            return (k, slope);
        }
        let (g, g_slope) = self.ground.kernel().band_limited_at(chord);
        (k + self.ground_weight * g, slope + self.ground_weight * g_slope)
    }
}

/// The lights of a labelling: each cell's energy and energy-weighted direction sum, and its
/// point count.
struct Sums {
    energy: Vec<f64>,
    weighted: Vec<DVec3>,
    count: Vec<usize>,
}

impl Sums {
    fn of(points: &Points, label: &[u32], lights: usize) -> Self {
        let mut sums = Sums { energy: vec![0.0; lights], weighted: vec![DVec3::ZERO; lights], count: vec![0; lights] };
        for (p, &l) in label.iter().enumerate().filter(|&(_, &l)| l != NONE) {
            let (l, (e, d)) = (l as usize, points.source(p));
            sums.energy[l] += e;
            sums.weighted[l] += d;
            sums.count[l] += 1;
        }
        sums
    }

    /// The sums after `moves` (distinct points) from labelling `label`.
    fn moved(&self, points: &Points, label: &[u32], moves: &[Move]) -> Self {
        let mut next = Sums { energy: self.energy.clone(), weighted: self.weighted.clone(), count: self.count.clone() };
        for &(p, to, _) in moves {
            let (p, from, to) = (p as usize, label[p as usize] as usize, to as usize);
            let (e, d) = points.source(p);
            next.energy[from] -= e;
            next.energy[to] += e;
            next.weighted[from] -= d;
            next.weighted[to] += d;
            next.count[from] -= 1;
            next.count[to] += 1;
        }
        next
    }

    fn dir(&self, l: usize) -> DVec3 {
        self.weighted[l].try_normalize().unwrap_or(DVec3::Z)
    }

    /// Every light's direction.
    fn dirs(&self) -> Vec<DVec3> {
        (0..self.energy.len()).map(|l| self.dir(l)).collect()
    }
}

/// J of a labelling and, per light, ∂J/∂Eᵢ and gᵢ (module notes).
struct Objective {
    value: f64,
    by_energy: Vec<f64>,
    by_point: Vec<DVec3>,
    /// h and its gradient at each light.
    h: Vec<(f64, DVec3)>,
}

/// J and its derivatives; h is taken from `before` for every light whose sums are the same
/// there (a trial moves points of a few cells only).
fn objective(field: Through, sums: &Sums, before: Option<(&Sums, &Objective)>) -> Objective {
    let lights = sums.energy.len();
    let dirs = sums.dirs();
    let terms: Vec<(f64, f64, DVec3, (f64, DVec3))> = (0..lights)
        .into_par_iter()
        .map(|i| {
            let (h, grad_h) = match before {
                Some((old, objective)) if old.weighted[i] == sums.weighted[i] => objective.h[i],
                _ => field.at(dirs[i]),
            };
            let (mut a, mut grad_a) = (0.0, DVec3::ZERO);
            for j in 0..lights {
                let diff = dirs[i] - dirs[j];
                let chord = diff.length();
                let (k, slope) = field.kernel(dirs[i], dirs[j], chord);
                a += sums.energy[j] * k;
                if chord > 0.0 {
                    grad_a += diff * (sums.energy[j] * slope / chord);
                }
            }
            // ∂J/∂dᵢ, in the tangent plane at dᵢ, over |Sᵢ|.
            let d = dirs[i];
            let grad = (grad_a - grad_h) * (2.0 * sums.energy[i]);
            let grad = grad - d * grad.dot(d);
            let by_point = grad / sums.weighted[i].length().max(f64::MIN_POSITIVE);
            (sums.energy[i] * (a - 2.0 * h), 2.0 * (a - h), by_point, (h, grad_h))
        })
        .collect();
    Objective {
        value: terms.iter().map(|t| t.0).sum(),
        by_energy: terms.iter().map(|t| t.1).collect(),
        by_point: terms.iter().map(|t| t.2).collect(),
        h: terms.iter().map(|t| t.3).collect(),
    }
}

/// Every component's points in one list.
struct Points {
    dir: Vec<Vec3>,
    energy: Vec<f64>,
    /// Each point's four grid neighbours in its own component (u32::MAX where none).
    neighbours: Vec<[u32; 4]>,
}

impl Points {
    /// The points of every component, component `c`'s from `offsets[c]` on, with their
    /// neighbours on the working grid (as [`descend`] takes them).
    fn new(points: &[Vec<Point>], blocks: &[Vec<u32>], (blocks_wide, blocks_high): (usize, usize), offsets: &[usize]) -> Self {
        let mut owner = vec![u32::MAX; blocks_wide * blocks_high];
        for (c, blocks) in blocks.iter().enumerate() {
            for (p, &b) in blocks.iter().enumerate() {
                owner[b as usize] = (offsets[c] + p) as u32;
            }
        }
        Points {
            dir: points.iter().flatten().map(|p| p.dir).collect(),
            energy: points.iter().flatten().map(|p| p.energy).collect(),
            neighbours: blocks
                .iter()
                .enumerate()
                .flat_map(|(c, blocks)| blocks.iter().map(move |&b| (c, b)))
                .map(|(c, b)| {
                    let (x, y) = (b as usize % blocks_wide, b as usize / blocks_wide);
                    let in_component = |q: u32| (q != u32::MAX && (offsets[c]..offsets[c + 1]).contains(&(q as usize))).then_some(q);
                    let at = |x: usize, y: usize| in_component(owner[y * blocks_wide + x]).unwrap_or(u32::MAX);
                    let up = if y > 0 { at(x, y - 1) } else { u32::MAX };
                    let down = if y + 1 < blocks_high { at(x, y + 1) } else { u32::MAX };
                    [at((x + 1) % blocks_wide, y), at((x + blocks_wide - 1) % blocks_wide, y), up, down]
                })
                .collect(),
        }
    }

    /// Point `p`'s energy and what it adds to its light's energy-weighted direction sum.
    fn source(&self, p: usize) -> (f64, DVec3) {
        (self.energy[p], self.dir[p].as_dvec3() * self.energy[p].max(0.0))
    }
}

/// The label of a point in no cell.
const NONE: u32 = u32::MAX;

/// One proposed move: a point, the light it would join, and the first-order fall of J.
type Move = (u32, u32, f64);

/// Descends from `cells` (per component, over `points`; `blocks[c][p]` is the working-grid
/// block of point p of component c, on a grid `blocks_wide` × `blocks_high` that wraps in
/// longitude). Returns cells over the same points, in the same order, members ascending.
pub fn descend(
    map: &MapSide,
    points: &[Vec<Point>],
    blocks: &[Vec<u32>],
    (blocks_wide, blocks_high): (usize, usize),
    cells: Vec<Vec<Cell>>,
) -> Vec<Vec<Cell>> {
    let offsets: Vec<usize> = std::iter::once(0)
        .chain(points.iter().scan(0, |n, p| {
            *n += p.len();
            Some(*n)
        }))
        .collect();
    let light_offsets: Vec<usize> = std::iter::once(0)
        .chain(cells.iter().scan(0, |n, c| {
            *n += c.len();
            Some(*n)
        }))
        .collect();
    let lights = *light_offsets.last().unwrap_or(&0);
    let total = *offsets.last().unwrap_or(&0);
    if lights < 2 {
        return cells;
    }
    let flat = Points::new(points, blocks, (blocks_wide, blocks_high), &offsets);
    // Points of a component without lights (their energy is the residual's) belong to none.
    let mut label = vec![NONE; total];
    for (c, cells) in cells.iter().enumerate() {
        for (i, cell) in cells.iter().enumerate() {
            for &p in &cell.members {
                label[offsets[c] + p as usize] = (light_offsets[c] + i) as u32;
            }
        }
    }

    let mut sums = Sums::of(&flat, &label, lights);
    let fields = Fields { rounded: map.through(Cusp::Rounded), kept: map.through(Cusp::Kept) };
    fields.descend(&flat, &mut label, &mut sums);
    if split_and_merge(fields, &flat, &light_offsets, &mut label, &mut sums) {
        fields.descend(&flat, &mut label, &mut sums);
    }

    // Back to cells, members ascending; a centre that left its cell is replaced by the member
    // nearest the cell's direction.
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); lights];
    for (c, range) in offsets.windows(2).enumerate() {
        for p in (range[0]..range[1]).filter(|&p| label[p] != NONE) {
            members[label[p] as usize].push((p - range[0]) as u32);
        }
        debug_assert!(members[light_offsets[c]..light_offsets[c + 1]].iter().all(|m| !m.is_empty()));
    }
    let mut members = members.into_iter();
    cells
        .into_iter()
        .enumerate()
        .map(|(c, cells)| {
            cells
                .into_iter()
                .enumerate()
                .map(|(i, old)| {
                    let members = members.next().unwrap_or_default();
                    let dir = sums.dir(light_offsets[c] + i);
                    let centre = if members.binary_search(&old.centre).is_ok() {
                        old.centre
                    } else {
                        let nearness = |&p: &u32| points[c][p as usize].dir.as_dvec3().dot(dir);
                        members.iter().copied().max_by(|a, b| nearness(a).total_cmp(&nearness(b)).then(b.cmp(a))).unwrap_or(0)
                    };
                    Cell { centre, members }
                })
                .collect()
        })
        .collect()
}

/// The map side through the kernel with its cusp rounded off and kept (module notes).
#[derive(Clone, Copy)]
struct Fields<'a> {
    rounded: Through<'a>,
    kept: Through<'a>,
}

impl Fields<'_> {
    /// Both descents, every light's points free to move.
    fn descend(self, points: &Points, label: &mut [u32], sums: &mut Sums) {
        settle(self.rounded, false, points, label, sums, None);
        settle(self.kept, true, points, label, sums, None);
    }
}

/// Rounds of the descent on `field` until one fails to lower J or [`ROUNDS`] have run; only
/// points of the `active` lights move (all when None), and with `screen` each round takes only
/// the moves that lower J by their exact change.
fn settle(field: Through, screen: bool, points: &Points, label: &mut [u32], sums: &mut Sums, active: Option<&[bool]>) {
    // Only points of active lights with a neighbour in another cell can move; a round changes
    // that only for the points it moves and their neighbours.
    let on_boundary = |label: &[u32], p: u32| {
        let own = label[p as usize];
        own != NONE
            && active.is_none_or(|active| active[own as usize])
            && points.neighbours[p as usize].iter().any(|&q| q != u32::MAX && label[q as usize] != own)
    };
    let mut boundary: Vec<u32> = (0..label.len() as u32).into_par_iter().filter(|&p| on_boundary(label, p)).collect();
    let mut now = objective(field, sums, None);
    for _ in 0..ROUNDS {
        let moves = proposals(points, label, sums, &now, &boundary);
        let moves = if screen { screened(field, points, sums, &now, label, &moves[..moves.len().min(SCREENED)]) } else { moves };
        let Some((next, after, moves)) = take_moves(field, points, sums, &now, label, moves) else { break };
        for &(p, to, _) in &moves {
            label[p as usize] = to;
        }
        (*sums, now) = (next, after);
        let moved = moves.iter().flat_map(|&(p, _, _)| std::iter::once(p).chain(points.neighbours[p as usize]));
        boundary.extend(moved.filter(|&q| q != u32::MAX));
        boundary.par_sort_unstable();
        boundary.dedup();
        boundary.retain(|&p| on_boundary(label, p));
    }
}

/// Split-and-merge exchanges (module notes) while one lowers J on the kept cusp; whether any
/// was kept.
fn split_and_merge(fields: Fields, points: &Points, light_offsets: &[usize], label: &mut [u32], sums: &mut Sums) -> bool {
    let mut exchanged = false;
    for _ in 0..SPLIT_MERGES {
        let now = objective(fields.kept, sums, None);
        let settled = exchanges(fields.kept, points, light_offsets, label, sums, &now).into_iter().find_map(|moves| {
            let mut next_sums = sums.moved(points, label, &moves);
            let mut next = label.to_vec();
            for &(p, to, _) in &moves {
                next[p as usize] = to;
            }
            // The lights the exchange changed, and their neighbours.
            let mut changed = vec![false; sums.energy.len()];
            for &(p, to, _) in &moves {
                changed[label[p as usize] as usize] = true;
                changed[to as usize] = true;
            }
            let mut active = changed.clone();
            for (p, &l) in next.iter().enumerate().filter(|&(_, &l)| l != NONE && changed[l as usize]) {
                for &q in points.neighbours[p].iter().filter(|&&q| q != u32::MAX && next[q as usize] != NONE && next[q as usize] != l) {
                    active[next[q as usize] as usize] = true;
                }
            }
            settle(fields.rounded, false, points, &mut next, &mut next_sums, Some(&active));
            (objective(fields.kept, &next_sums, Some((sums, &now))).value < now.value).then_some((next, next_sums))
        });
        let Some((next, next_sums)) = settled else { break };
        label.copy_from_slice(&next);
        *sums = next_sums;
        exchanged = true;
    }
    exchanged
}

/// The split-and-merge exchanges worth a trial, best first by their exact change of J: each as
/// the moves that merge one cell into its neighbour and give the freed light one side of a cut
/// cell.
fn exchanges(field: Through, points: &Points, light_offsets: &[usize], label: &[u32], sums: &Sums, now: &Objective) -> Vec<Vec<Move>> {
    let lights = sums.energy.len();
    let dirs = sums.dirs();
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); lights];
    for (p, &l) in label.iter().enumerate().filter(|&(_, &l)| l != NONE) {
        members[l as usize].push(p as u32);
    }
    let energy_and_sum = |of: &[u32]| {
        of.iter().fold((0.0, DVec3::ZERO), |(e, w), &p| {
            let (pe, pw) = points.source(p as usize);
            (e + pe, w + pw)
        })
    };

    // Each cell cut through its direction, across the principal axis of its points' energy
    // about it in the tangent plane, by the change of J.
    let mut cuts: Vec<(f64, usize, Vec<u32>)> = (0..lights)
        .into_par_iter()
        .filter_map(|c| {
            let d = dirs[c];
            let (t1, t2) = d.any_orthonormal_pair();
            let (mut xx, mut xy, mut yy) = (0.0, 0.0, 0.0);
            for &p in &members[c] {
                let (q, e) = (points.dir[p as usize].as_dvec3() - d, points.energy[p as usize].max(0.0));
                let (x, y) = (q.dot(t1), q.dot(t2));
                (xx, xy, yy) = (xx + e * x * x, xy + e * x * y, yy + e * y * y);
            }
            let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
            let axis = t1 * angle.cos() + t2 * angle.sin();
            let side: Vec<u32> = members[c].iter().copied().filter(|&p| (points.dir[p as usize].as_dvec3() - d).dot(axis) > 0.0).collect();
            let (e2, w2) = energy_and_sum(&side);
            let (e1, w1) = (sums.energy[c] - e2, sums.weighted[c] - w2);
            if !(e1 > 0.0 && e2 > 0.0) {
                return None;
            }
            let change = replaced(field, sums, &dirs, now, &[c], &[(e1, w1.try_normalize()?), (e2, w2.try_normalize()?)]);
            Some((change, c, side))
        })
        .collect();
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for (p, &l) in label.iter().enumerate().filter(|&(_, &l)| l != NONE) {
        for &q in points.neighbours[p].iter().filter(|&&q| q != u32::MAX && label[q as usize] != NONE && label[q as usize] > l) {
            pairs.push((l as usize, label[q as usize] as usize));
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let mut merges: Vec<(f64, usize, usize)> = pairs
        .into_par_iter()
        .filter_map(|(a, b)| {
            let merged = (sums.energy[a] + sums.energy[b], (sums.weighted[a] + sums.weighted[b]).try_normalize()?);
            Some((replaced(field, sums, &dirs, now, &[a, b], &[merged]), a, b))
        })
        .collect();
    cuts.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    merges.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));

    // A cut and a merge of cells in one component (its lights are its own), b merged into a
    // and its light given the cut's side.
    let component = |l: usize| light_offsets.partition_point(|&o| o <= l);
    let mut ranked: Vec<(f64, Vec<Move>)> = cuts
        .iter()
        .take(SPLIT_MERGE_PAIRS)
        .flat_map(|(_, c, side)| merges.iter().take(SPLIT_MERGE_PAIRS).map(move |&(_, a, b)| (*c, side, a, b)))
        .filter(|&(c, _, a, b)| c != a && c != b && component(c) == component(a))
        .collect::<Vec<_>>()
        .into_par_iter()
        .filter_map(|(c, side, a, b)| {
            let moves: Vec<Move> = members[b].iter().map(|&p| (p, a as u32, 0.0)).chain(side.iter().map(|&p| (p, b as u32, 0.0))).collect();
            let next = sums.moved(points, label, &moves);
            let after = [a, b, c].map(|l| Some((next.energy[l], next.weighted[l].try_normalize()?)));
            let after = [after[0]?, after[1]?, after[2]?];
            Some((replaced(field, sums, &dirs, now, &[a, b, c], &after), moves))
        })
        .collect();
    ranked.sort_by(|x, y| x.0.total_cmp(&y.0).then_with(|| x.1[0].0.cmp(&y.1[0].0)));
    ranked.into_iter().take(SPLIT_MERGE_TRIALS).map(|(_, moves)| moves).collect()
}

/// The change of J when the lights `gone` give way to lights of the given energies and
/// directions: their terms of J, Σᵢ Eᵢ (2 Σ_{j∉gone} EⱼKᵢⱼ − 2hᵢ) + Σᵢⱼ EᵢEⱼKᵢⱼ over i, j
/// among them, after less before.
fn replaced(field: Through, sums: &Sums, dirs: &[DVec3], now: &Objective, gone: &[usize], new: &[(f64, DVec3)]) -> f64 {
    let kernel = |a: DVec3, b: DVec3| field.kernel(a, b, (a - b).length()).0;
    let terms = |lights: &[(f64, DVec3, f64)]| -> f64 {
        lights
            .iter()
            .map(|&(e, d, h)| {
                let others: f64 = (0..dirs.len()).filter(|o| !gone.contains(o)).map(|o| sums.energy[o] * kernel(d, dirs[o])).sum();
                e * (2.0 * others - 2.0 * h) + lights.iter().map(|&(f, g, _)| e * f * kernel(d, g)).sum::<f64>()
            })
            .sum()
    };
    let before: Vec<(f64, DVec3, f64)> = gone.iter().map(|&i| (sums.energy[i], dirs[i], now.h[i].0)).collect();
    let after: Vec<(f64, DVec3, f64)> = new.iter().map(|&(e, d)| (e, d, field.at(d).0)).collect();
    terms(&after) - terms(&before)
}

/// The largest `moves`, then the largest half, quarter, … until J, evaluated afresh, falls:
/// the sums and J after them, and the moves taken.
fn take_moves(
    field: Through,
    points: &Points,
    sums: &Sums,
    now: &Objective,
    label: &[u32],
    mut moves: Vec<Move>,
) -> Option<(Sums, Objective, Vec<Move>)> {
    while !moves.is_empty() {
        let next = sums.moved(points, label, &moves);
        if next.count.iter().zip(&next.energy).all(|(&n, &e)| n > 0 && e > 0.0) {
            let after = objective(field, &next, Some((sums, now)));
            if after.value < now.value {
                return Some((next, after, moves));
            }
        }
        moves.truncate(moves.len() / 2);
    }
    None
}

/// Of `moves`, those that lower J on their own, by their exact change of J, largest first.
fn screened(field: Through, points: &Points, sums: &Sums, now: &Objective, label: &[u32], moves: &[Move]) -> Vec<Move> {
    let dirs = sums.dirs();
    let mut kept: Vec<Move> = moves
        .par_iter()
        .filter_map(|&(p, to, _)| {
            let (from, to_light) = (label[p as usize] as usize, to as usize);
            let (e, w) = points.source(p as usize);
            let light = |energy: f64, weighted: DVec3| (energy, weighted.try_normalize().unwrap_or(DVec3::Z));
            let after =
                [light(sums.energy[from] - e, sums.weighted[from] - w), light(sums.energy[to_light] + e, sums.weighted[to_light] + w)];
            let change = replaced(field, sums, &dirs, now, &[from, to_light], &after);
            (change < 0.0).then_some((p, to, -change))
        })
        .collect();
    kept.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
    kept
}

/// The best move of every point of `boundary` (points with a neighbour in another cell), one
/// direction per pair of cells, largest gain first.
fn proposals(points: &Points, label: &[u32], sums: &Sums, now: &Objective, boundary: &[u32]) -> Vec<Move> {
    let cost = |l: usize, p: usize| now.by_energy[l] + now.by_point[l].dot(points.dir[p].as_dvec3());
    let best_move = |p: usize| -> Option<Move> {
        let e = points.energy[p];
        if e <= 0.0 {
            return None;
        }
        let own = label[p] as usize;
        let here = cost(own, p);
        let mut best: Option<Move> = None;
        for &q in &points.neighbours[p] {
            if q == u32::MAX {
                continue;
            }
            let to = label[q as usize] as usize;
            if to == own || e > SMALL_MOVE * sums.energy[own].min(sums.energy[to]) {
                continue;
            }
            let gain = e * (here - cost(to, p));
            if gain > 0.0 && best.is_none_or(|b| gain > b.2) {
                best = Some((p as u32, to as u32, gain));
            }
        }
        best
    };
    let mut moves: Vec<Move> = boundary.par_iter().filter_map(|&p| best_move(p as usize)).collect();
    // The gain proposed from each cell to each neighbouring cell: a cell has few neighbours, so
    // a short list per cell.
    let mut by_pair: Vec<Vec<(u32, f64)>> = vec![Vec::new(); sums.energy.len()];
    for &(p, to, gain) in &moves {
        let pairs = &mut by_pair[label[p as usize] as usize];
        match pairs.iter_mut().find(|(t, _)| *t == to) {
            Some(pair) => pair.1 += gain,
            None => pairs.push((to, gain)),
        }
    }
    let gain = |from: u32, to: u32| by_pair[from as usize].iter().find(|(t, _)| *t == to).map_or(0.0, |pair| pair.1);
    moves.retain(|&(p, to, _)| {
        let from = label[p as usize];
        gain(from, to) >= gain(to, from)
    });
    moves.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
    moves
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::EnvMap;
    use crate::partition::{farthest_point_clusters, Stop};

    /// A 128 × 64 sky brightening towards the zenith, a window and a small, bright sun.
    fn map() -> EnvMap {
        let (w, h) = (128, 64);
        let pixels = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                let sky = 0.2 + 1.5 * (1.0 - y as f32 / h as f32);
                let window = if (80..96).contains(&x) && (24..40).contains(&y) { 6.0 } else { 0.0 };
                let sun = if (20..22).contains(&x) && (12..14).contains(&y) { 400.0 } else { 0.0 };
                [sky + window + sun; 3]
            })
            .collect();
        EnvMap::new(w, h, pixels)
    }

    /// The occlusion metric's relative RMSE over `cases` (not the published ones), lights against
    /// every texel, with the metric's own sums (crate::metrics).
    fn occlusion_error(map: &EnvMap, lights: &[(DVec3, f64)], cases: &[metrics::OcclusionCase]) -> f64 {
        let sources = |of: &mut dyn Iterator<Item = (DVec3, f64)>| {
            let (dirs, energy) = of.map(|(d, e)| (d.as_vec3(), e as f32)).unzip();
            metrics::Sources { dirs, energy }
        };
        let texels = sources(&mut (0..map.grid.len()).map(|t| (map.table().dir_of(t), map.texel_energy(t))));
        let lights = sources(&mut lights.iter().copied());
        let seen = |s: &metrics::Sources| cases.iter().map(|c| s.occluded(c)).collect::<Vec<f64>>();
        metrics::relative_rmse(&seen(&lights), &seen(&texels))
    }

    /// The test map, a point per texel (each its own block) and the map side of J.
    struct Fixture {
        map: EnvMap,
        points: Vec<Point>,
        blocks: Vec<u32>,
        side: MapSide,
    }

    impl Fixture {
        fn new() -> Self {
            let map = map();
            let (grid, table) = (map.grid, map.table());
            let points: Vec<Point> = (0..grid.len())
                .map(|t| Point {
                    dir: table.dir_of(t).as_vec3(),
                    solid_angle: table.solid_angle(t / grid.width),
                    energy: map.texel_energy(t),
                })
                .collect();
            let blocks: Vec<u32> = (0..grid.len() as u32).collect();
            let side = MapSide::new(std::slice::from_ref(&points), std::slice::from_ref(&blocks), (grid.width, grid.height));
            Fixture { map, points, blocks, side }
        }

        /// The map side without the ground's term.
        fn side_without_ground(&self) -> MapSide {
            MapSide {
                ground_weight: 0.0,
                ..MapSide::new(std::slice::from_ref(&self.points), std::slice::from_ref(&self.blocks), self.grid())
            }
        }

        fn grid(&self) -> (usize, usize) {
            (self.map.grid.width, self.map.grid.height)
        }

        /// The points as the descent holds them; with `linked` false, without neighbours (what
        /// J alone needs).
        fn flat(&self, linked: bool) -> Points {
            if linked {
                return Points::new(
                    std::slice::from_ref(&self.points),
                    std::slice::from_ref(&self.blocks),
                    self.grid(),
                    &[0, self.points.len()],
                );
            }
            Points {
                dir: self.points.iter().map(|p| p.dir).collect(),
                energy: self.points.iter().map(|p| p.energy).collect(),
                neighbours: vec![[u32::MAX; 4]; self.points.len()],
            }
        }

        /// Each point's cell.
        fn label(&self, cells: &[Cell]) -> Vec<u32> {
            let mut label = vec![NONE; self.points.len()];
            for (i, cell) in cells.iter().enumerate() {
                for &p in &cell.members {
                    label[p as usize] = i as u32;
                }
            }
            label
        }

        /// [`descend`] from `cells` on `side`.
        fn descend(&self, side: &MapSide, cells: &[Cell]) -> Vec<Cell> {
            let blocks = std::slice::from_ref(&self.blocks);
            descend(side, std::slice::from_ref(&self.points), blocks, self.grid(), vec![cells.to_vec()]).remove(0)
        }

        /// Farthest-point clusters from the brightest texel, refined to the end.
        fn refined(&self, lights: usize) -> Vec<Cell> {
            let points = &self.points;
            let brightest = (0..points.len()).max_by(|&a, &b| points[a].energy.total_cmp(&points[b].energy)).unwrap();
            crate::refine::refine(points, farthest_point_clusters(points, brightest, Stop::Count(lights)), crate::refine::ITERATIONS)
        }
    }

    #[test]
    fn screened_moves_carry_their_exact_change_of_j() {
        let fixture = Fixture::new();
        let (width, _) = fixture.grid();
        let cells = farthest_point_clusters(&fixture.points, 0, Stop::Count(12));
        let (flat, label) = (fixture.flat(false), fixture.label(&cells));
        // Every texel whose right-hand neighbour is in another cell, moved there.
        let moves: Vec<Move> = (0..label.len())
            .filter_map(|p| {
                let right = p - p % width + (p + 1) % width;
                (label[right] != label[p]).then_some((p as u32, label[right], 0.0))
            })
            .collect();
        assert!(moves.len() > 50);
        for field in [fixture.side.through(Cusp::Rounded), fixture.side.through(Cusp::Kept)] {
            let sums = Sums::of(&flat, &label, cells.len());
            let now = objective(field, &sums, None);
            let kept = screened(field, &flat, &sums, &now, &label, &moves);
            assert!(!kept.is_empty() && kept.len() < moves.len());
            assert!(kept.windows(2).all(|w| w[0].2 >= w[1].2));
            for &(p, to, _) in &moves {
                let fall = now.value - objective(field, &sums.moved(&flat, &label, &[(p, to, 0.0)]), None).value;
                match kept.iter().find(|m| m.0 == p && m.1 == to) {
                    Some(&(_, _, gain)) => assert!((gain - fall).abs() <= 1e-6 * fall, "move of {p}: {gain} screened, {fall} exact"),
                    None => assert!(fall <= 0.0, "move of {p} lowers J by {fall} but was screened out"),
                }
            }
        }
    }

    #[test]
    fn split_and_merge_moves_lights_the_descent_cannot_and_keeps_a_partition() {
        let fixture = Fixture::new();
        let grid = fixture.map.grid;
        // A start that gives the sun and the window no more lights than the dim ground: 24
        // strips of longitude, which the descent only reshapes.
        let strips = 24;
        let cells: Vec<Cell> = (0..strips)
            .map(|i| {
                let members: Vec<u32> = (0..grid.len() as u32).filter(|&t| (t as usize % grid.width) * strips / grid.width == i).collect();
                Cell { centre: members[0], members }
            })
            .collect();
        let (flat, mut label) = (fixture.flat(true), fixture.label(&cells));
        let mut sums = Sums::of(&flat, &label, cells.len());
        let fields = Fields { rounded: fixture.side.through(Cusp::Rounded), kept: fixture.side.through(Cusp::Kept) };
        fields.descend(&flat, &mut label, &mut sums);
        let descended = label.clone();
        let j = objective(fields.kept, &sums, None).value;

        assert!(split_and_merge(fields, &flat, &[0, cells.len()], &mut label, &mut sums), "no exchange kept");
        assert!(objective(fields.kept, &sums, None).value < j);
        // Still a labelling of every point into as many non-empty cells, with its sums.
        assert!(label.iter().all(|&l| (l as usize) < cells.len()));
        let fresh = Sums::of(&flat, &label, cells.len());
        assert!((0..cells.len()).all(|l| fresh.count[l] == sums.count[l] && sums.count[l] > 0));
        assert!((0..cells.len()).all(|l| (fresh.energy[l] - sums.energy[l]).abs() <= 1e-9 * sums.energy[l]));

        // Lower on the metric's cases it never saw, too (6.83% → 6.01%).
        let lights = |label: &[u32]| -> Vec<(DVec3, f64)> {
            let sums = Sums::of(&flat, label, cells.len());
            (0..cells.len()).map(|l| (sums.dir(l), sums.energy[l])).collect()
        };
        let cases = metrics::Cases { seed: 0x5eed, count: 20000 }.draw();
        let error = |label: &[u32]| occlusion_error(&fixture.map, &lights(label), &cases);
        let (before, after) = (error(&descended), error(&label));
        assert!(after < 0.95 * before, "occlusion error {before} after the descent, {after} after split and merge");
    }

    #[test]
    fn descent_lowers_the_expected_error_and_keeps_a_partition() {
        let fixture = Fixture::new();
        let cells = fixture.refined(12);
        // Without the ground's term, which the metric does not know (with it, 10.16% → 10.07%).
        let descended = fixture.descend(&fixture.side_without_ground(), &cells);

        // Still a partition of the same points into as many non-empty cells, members ascending,
        // each centre among its members.
        assert_eq!(descended.len(), cells.len());
        let mut all: Vec<u32> = descended.iter().flat_map(|c| c.members.iter().copied()).collect();
        all.sort_unstable();
        assert_eq!(all, (0..fixture.points.len() as u32).collect::<Vec<_>>());
        for cell in &descended {
            assert!(cell.members.windows(2).all(|w| w[0] < w[1]) && cell.members.binary_search(&cell.centre).is_ok());
        }
        assert_ne!(descended, cells, "the descent moved nothing");

        // The error it lowers is the metric's, measured on cases it never saw (10.16% → 9.99%
        // here; 2–10% lower on the shared maps at 16 lights).
        let lights = |cells: &[Cell]| -> Vec<(DVec3, f64)> {
            cells.iter().map(|c| crate::partition::source_of(&fixture.points, c)).map(|(d, e)| (d.as_dvec3(), e)).collect()
        };
        let cases = metrics::Cases { seed: 0x5eed, count: 20000 }.draw();
        let error = |cells: &[Cell]| occlusion_error(&fixture.map, &lights(cells), &cases);
        let (before, after) = (error(&cells), error(&descended));
        assert!(after < 0.99 * before, "occlusion error {before} before the descent, {after} after");
    }

    #[test]
    fn the_ground_term_keeps_the_energy_on_its_side_of_the_horizon() {
        // The test map's window straddles the horizon (rows 24–40 of 64) and its sky brightens
        // upwards, so cells across the horizon lean either way.
        let fixture = Fixture::new();
        let share_above = |of: &mut dyn Iterator<Item = (DVec3, f64)>| {
            let (up, all) = of.fold((0.0, 0.0), |(up, all), (d, e)| (up + if above_ground(d) { e } else { 0.0 }, all + e));
            up / all
        };
        let points = &fixture.points;
        let map_share = share_above(&mut points.iter().map(|p| (p.dir.as_dvec3(), p.energy)));
        let without = fixture.side_without_ground();
        for lights in [16, 24, 32] {
            let cells = fixture.refined(lights);
            let off = |side: &MapSide| {
                let descended = fixture.descend(side, &cells);
                let lights = descended.iter().map(|c| crate::partition::source_of(points, c)).map(|(d, e)| (d.as_dvec3(), e));
                (share_above(&mut lights.into_iter()) - map_share).abs()
            };
            // 0.9, 0.3 and 0.4% off with it; 5.2, 2.2 and 2.8% without. (At 8 and 12 lights the
            // weight is too small to hold it: 6.0 and 4.2% off, against 7.1 and 7.5%.)
            let (with, without) = (off(&fixture.side), off(&without));
            assert!(
                with < 0.012 && without > 0.02,
                "{lights} lights: the share of energy above the horizon {with} off with the ground term, {without} without"
            );
        }
    }

    #[test]
    fn the_ground_term_is_the_unshadowed_expectation_with_the_floor_blocking() {
        // J with the term less J without it is, per the module notes, the weight × (1/4)⁻² ×
        // the mean over normals n of E↑_rig(n)² − 2 E↑_rig(n) E↑_map(n), E↑ summing only
        // directions above the horizon, each as E·max(0, n·d).
        let fixture = Fixture::new();
        let points = &fixture.points;
        let cells = farthest_point_clusters(points, 0, Stop::Count(12));
        let (flat, label) = (fixture.flat(false), fixture.label(&cells));
        let sums = Sums::of(&flat, &label, cells.len());
        assert!(sums.dirs().iter().any(|d| d.z > 0.0) && sums.dirs().iter().any(|d| d.z < 0.0));
        let normals = crate::exporters::residual::fibonacci_sphere(40962);
        let above = |n: DVec3, sources: &mut dyn Iterator<Item = (DVec3, f64)>| -> f64 {
            sources.filter(|(d, _)| above_ground(*d)).map(|(d, e)| e * n.dot(d).max(0.0)).sum()
        };
        let expected: f64 = normals
            .iter()
            .map(|n| {
                let n = *n;
                let rig = above(n, &mut (0..cells.len()).map(|l| (sums.dir(l), sums.energy[l])));
                let map = above(n, &mut points.iter().map(|p| (p.dir.as_dvec3(), p.energy)));
                rig * rig - 2.0 * rig * map
            })
            .sum::<f64>()
            / normals.len() as f64
            * 16.0
            * GROUND_WEIGHT;
        for cusp in [Cusp::Rounded, Cusp::Kept] {
            let with = fixture.side.through(cusp);
            let term = objective(with, &sums, None).value - objective(Through { ground_weight: 0.0, ..with }, &sums, None).value;
            assert!((term - expected).abs() <= 2e-3 * expected.abs(), "the ground term {term}, its expectation {expected}");
        }
    }
}
