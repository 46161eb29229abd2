//! Stage 4, partition: cut each bright component into clusters with the ε-variant of
//! Hochbaum–Shmoys farthest-point clustering (Agarwal et al. 2003, §4.2; Hochbaum and Shmoys
//! 1985), and share a light budget between components.
//!
//! Clustering. Centres are inserted one at a time at the texel farthest from every centre so far
//! (great-circle distance; we compare chord lengths |a − b|, which order texels the same way and
//! are a true metric in R³); each texel belongs to its nearest centre. In ε mode (the seed's
//! form) the farthest texel of any cluster whose solid angle is at least ε is inserted, until
//! every cluster is below ε. In count mode the cluster cut next is the one with the largest
//! E²·r (energy squared × radius: what a shadow edge crossing it costs, crate::metrics), so
//! that bright clusters are cut finer than dim ones of the same size: a sun of a few texels ends
//! up as a light per texel, where pure area-based insertion would leave it in one light with
//! the sky around it (../shared/REFERENCE.md). Its new centre is the member of largest d²·e^w
//! (d the distance to the centre, e the energy, w the insertion weight): w = 0 is
//! Hochbaum–Shmoys' farthest point; w > 0 puts centres where the light is rather than on the
//! darkest edge. Nearest distances are kept incrementally: a cluster `j`
//! whose centre is at least 2·r_j (r_j its radius) from the new centre cannot lose a texel to it
//! (triangle inequality), so an insertion only visits the clusters next to the new centre.
//!
//! Budget. `--lights N` is shared by one greedy rule across all components: the next light goes
//! to where it removes the most E²·r — splitting the cluster with the largest E²·r, or giving a
//! first light to an unlit component of energy E, counted as E² × 1 rad since the residual
//! blurs it over about a radian. The SIS paper shares samples between strata by
//! Γ = L^a·Δω^b with a = 1, b = ¼ (Agarwal et al. 2003, §4.3); measured on the shared maps, that
//! rule starves large dim regions (a sky of 73% of the energy got 7 of 64 lights in
//! blender-data_forest), which E²·r does not. Components that get no light stay in the
//! residual.

use glam::Vec3;

/// When a component's clustering stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// Exactly this many clusters (fewer if the component has fewer distinct texels).
    Count(usize),
    /// Every cluster's solid angle below ε steradians.
    SolidAngle(f64),
}

/// A point to cluster: a unit direction, the solid angle and the energy it stands for.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    /// Unit direction of the texel centre.
    pub dir: Vec3,
    /// Solid angle of the texel, in steradians.
    pub solid_angle: f64,
    /// Luminance energy Y·Ω of the texel.
    pub energy: f64,
}

/// A point of a cluster, with its squared chord distance to the cluster's centre beside it: the
/// insertion reads the two together, in order.
#[derive(Clone, Copy)]
struct Member {
    index: u32,
    dist2: f32,
}

struct Cluster {
    centre: u32,
    members: Vec<Member>,
    solid_angle: f64,
    energy: f64,
    /// Squared chord distance of the member farthest from the centre.
    radius2: f32,
    /// The member that becomes the next centre if this cluster is cut.
    next: u32,
}

impl Cluster {
    fn new(centre: u32, members: Vec<Member>, points: &[Point], pull: &[f64]) -> Self {
        let solid_angle = members.iter().map(|m| points[m.index as usize].solid_angle).sum();
        let energy = members.iter().map(|m| points[m.index as usize].energy).sum();
        let mut cluster = Cluster { centre, members, solid_angle, energy, radius2: 0.0, next: centre };
        cluster.find_next(pull);
        cluster
    }

    /// How much splitting this cluster is worth in count mode: E·√r, which orders clusters as
    /// E²·r does.
    fn split_priority(&self) -> f64 {
        self.energy * (self.radius2 as f64).sqrt().sqrt()
    }

    /// Recomputes the radius and the next centre: the member of largest d²·pull.
    fn find_next(&mut self, pull: &[f64]) {
        self.radius2 = self.members.iter().fold(0.0, |r, m| m.dist2.max(r));
        let (mut next, mut best) = (self.centre, 0.0);
        for m in &self.members {
            let s = m.dist2 as f64 * pull[m.index as usize];
            if s > best {
                (next, best) = (m.index, s);
            }
        }
        self.next = next;
    }
}

/// What chooses the cluster cut next (module notes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Order {
    /// Count mode: the largest E·√r.
    Priority,
    /// ε mode: the largest radius among clusters of solid angle at least ε.
    WidestOver(f64),
}

impl Order {
    /// The key `cluster` is chosen by, or `None` if it cannot be cut.
    fn key(self, cluster: &Cluster) -> Option<f64> {
        match self {
            Order::Priority => (cluster.radius2 > 0.0 && cluster.next != cluster.centre).then(|| cluster.split_priority()),
            Order::WidestOver(eps) => (cluster.radius2 > 0.0 && cluster.solid_angle >= eps).then_some(cluster.radius2 as f64),
        }
    }
}

/// A key and the index it belongs to, ordered by key; ties go to the lower index.
#[derive(PartialEq)]
struct Queued(f64, usize);

impl Eq for Queued {}

impl Ord for Queued {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0).then(other.1.cmp(&self.1))
    }
}

impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// One cluster of a partition.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// Index of the centre point.
    pub centre: u32,
    /// Indices of the member points (the centre among them), ascending.
    pub members: Vec<u32>,
}

/// The farthest-point clustering of one component, grown one centre at a time.
pub struct Clustering<'a> {
    points: &'a [Point],
    clusters: Vec<Cluster>,
    /// e^w of every point, w the insertion weight: new centres go to the member of largest
    /// d²·e^w (module notes).
    pull: Vec<f64>,
    order: Order,
    /// Each cluster's key, queued again whenever a split changes it, so the cluster to cut is
    /// found in O(log k) rather than by a scan of all k: entries whose key is no longer their
    /// cluster's are dropped when they come to the top.
    queue: std::collections::BinaryHeap<Queued>,
}

impl<'a> Clustering<'a> {
    /// One cluster holding every point, centred on `first`; new centres go to the member of
    /// largest d²·e^`weight` (0: the farthest, as Hochbaum–Shmoys), in the cluster `order`
    /// picks.
    pub fn new(points: &'a [Point], first: usize, weight: f64, order: Order) -> Self {
        let seed = points[first].dir;
        let members =
            (0..points.len() as u32).map(|i| Member { index: i, dist2: (points[i as usize].dir - seed).length_squared() }).collect();
        let pull: Vec<f64> = points.iter().map(|p| if weight == 0.0 { 1.0 } else { p.energy.max(0.0).powf(weight) }).collect();
        let mut clustering = Clustering { points, clusters: Vec::new(), pull, order, queue: Default::default() };
        clustering.push(Cluster::new(first as u32, members, points, &clustering.pull));
        clustering
    }

    fn push(&mut self, cluster: Cluster) {
        self.clusters.push(cluster);
        self.requeue(self.clusters.len() - 1);
    }

    fn requeue(&mut self, index: usize) {
        if let Some(key) = self.order.key(&self.clusters[index]) {
            self.queue.push(Queued(key, index));
        }
    }

    /// Number of clusters so far.
    pub fn len(&self) -> usize {
        self.clusters.len()
    }

    /// Always false: a clustering has at least one cluster.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The cluster to split next, with its key (E·√r in count mode); `None` when none can be
    /// cut. Ties go to the older cluster.
    pub fn best_split(&mut self) -> Option<(usize, f64)> {
        while let Some(&Queued(key, index)) = self.queue.peek() {
            if self.order.key(&self.clusters[index]) == Some(key) {
                return Some((index, key));
            }
            self.queue.pop();
        }
        None
    }

    /// Inserts a centre at the insertion point of cluster `target` and moves to it every point
    /// now nearer to it than to its old centre.
    pub fn split(&mut self, target: usize) {
        let (points, pull) = (self.points, &self.pull);
        let centre = self.clusters[target].next;
        let c_dir = points[centre as usize].dir;
        let (mut moved, mut changed) = (Vec::new(), Vec::new());
        for (index, cluster) in self.clusters.iter_mut().enumerate() {
            let gap = (points[cluster.centre as usize].dir - c_dir).length();
            if gap >= 2.0 * cluster.radius2.sqrt() * (1.0 + 1e-5) {
                continue; // triangle inequality: none of its points is nearer the new centre
            }
            // The same for each member within gap/2 of its centre: two thirds of those looked at
            // on the shared maps, which then need no distance.
            let stays = (0.5 * gap * (1.0 - 1e-5)).powi(2);
            let (radius2, next) = (cluster.radius2, cluster.next);
            let (before, mut energy, mut solid_angle, mut farthest_left) = (moved.len(), 0.0, 0.0, false);
            cluster.members.retain(|&Member { index: i, dist2: old }| {
                if old <= stays && i != centre {
                    return true;
                }
                let point = &points[i as usize];
                let d = (point.dir - c_dir).length_squared();
                if d < old || i == centre {
                    moved.push(Member { index: i, dist2: d });
                    (energy, solid_angle) = (energy + point.energy, solid_angle + point.solid_angle);
                    farthest_left |= i == next || old >= radius2;
                    false
                } else {
                    true
                }
            });
            if moved.len() > before {
                (cluster.energy, cluster.solid_angle) = (cluster.energy - energy, cluster.solid_angle - solid_angle);
                if farthest_left {
                    cluster.find_next(pull);
                }
                // The first clusters shrink from the whole component to a fraction of it: give
                // back what they no longer hold, or the candidates' peak memory keeps it.
                if cluster.members.len() < cluster.members.capacity() / 4 {
                    cluster.members.shrink_to_fit();
                }
                changed.push(index);
            }
        }
        let cluster = Cluster::new(centre, moved, points, pull);
        for index in changed {
            self.requeue(index);
        }
        self.push(cluster);
    }

    /// The clusters, in insertion order.
    pub fn into_cells(self) -> Vec<Cell> {
        self.clusters
            .into_iter()
            .map(|c| {
                let mut members: Vec<u32> = c.members.iter().map(|m| m.index).collect();
                members.sort_unstable();
                Cell { centre: c.centre, members }
            })
            .collect()
    }
}

/// The `weight`-weighted mean direction of `points[members]`, normalised (their plain mean
/// where the weights are all zero).
pub fn mean_direction(points: &[Point], members: &[u32], weight: impl Fn(usize) -> f64) -> Vec3 {
    let (mut weighted, mut plain) = (glam::DVec3::ZERO, glam::DVec3::ZERO);
    for &i in members {
        let d = points[i as usize].dir.as_dvec3();
        weighted += d * weight(i as usize);
        plain += d;
    }
    direction_of(weighted, plain)
}

/// The direction of a weighted sum of unit vectors, or of their plain sum where the weights
/// are all zero (+Z for nothing at all).
pub fn direction_of(weighted: glam::DVec3, plain: glam::DVec3) -> Vec3 {
    weighted.try_normalize().or(plain.try_normalize()).unwrap_or(glam::DVec3::Z).as_vec3()
}

/// The distant light `cell` of `points` stands for: its energy-weighted mean direction and its
/// luminance energy.
pub fn source_of(points: &[Point], cell: &Cell) -> (Vec3, f64) {
    let energy = cell.members.iter().map(|&i| points[i as usize].energy).sum();
    (mean_direction(points, &cell.members, |i| points[i].energy.max(0.0)), energy)
}

/// Clusters `points` by farthest-point insertion (Hochbaum–Shmoys), seeding at `first`, and
/// returns the clusters in insertion order.
pub fn farthest_point_clusters(points: &[Point], first: usize, stop: Stop) -> Vec<Cell> {
    if points.is_empty() {
        return Vec::new();
    }
    let order = match stop {
        Stop::Count(_) => Order::Priority,
        Stop::SolidAngle(eps) => Order::WidestOver(eps),
    };
    let mut clustering = Clustering::new(points, first, 0.0, order);
    while !matches!(stop, Stop::Count(n) if clustering.len() >= n) {
        match clustering.best_split() {
            Some((target, _)) => clustering.split(target),
            None => break, // all small enough, or only single directions left
        }
    }
    clustering.into_cells()
}

/// Shares `budget` lights between components and clusters them (module notes): the next light
/// always goes where it removes the most E²·r, a component without a light counting as radius
/// 1 rad (the blur of an order-2 residual). `seeds[i]` is the brightest point of component `i`;
/// `weight` is the insertion weight. Returns each component's cells; a component may get none.
pub fn share_lights(budget: usize, components: &[Vec<Point>], seeds: &[usize], weight: f64) -> Vec<Vec<Cell>> {
    let mut clusterings: Vec<Option<Clustering>> = components.iter().map(|_| None).collect();
    // Each component's claim on the next light; ties go to the lower component index.
    let mut queue: std::collections::BinaryHeap<Queued> = components
        .iter()
        .enumerate()
        .filter(|(_, points)| !points.is_empty())
        .map(|(i, points)| Queued(points.iter().map(|p| p.energy).sum::<f64>(), i))
        .collect();
    for _ in 0..budget {
        let Some(Queued(_, i)) = queue.pop() else { break };
        let clustering = match &mut clusterings[i] {
            Some(c) => {
                let (target, _) = c.best_split().expect("only splittable components are queued");
                c.split(target);
                c
            }
            slot => slot.insert(Clustering::new(&components[i], seeds[i], weight, Order::Priority)),
        };
        if let Some((_, priority)) = clustering.best_split() {
            queue.push(Queued(priority, i));
        }
    }
    clusterings.into_iter().map(|c| c.map(Clustering::into_cells).unwrap_or_default()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sphere::LatLong;

    fn patch(grid: LatLong, x0: usize, y0: usize, w: usize, h: usize) -> Vec<Point> {
        let mut points = Vec::new();
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                let solid_angle = grid.texel_solid_angle(y);
                let energy = solid_angle * (1.0 + ((x * 7 + y * 3) % 5) as f64);
                points.push(Point { dir: grid.texel_dir(x, y).as_vec3(), solid_angle, energy });
            }
        }
        points
    }

    #[test]
    fn count_mode_gives_exactly_n_clusters_covering_every_point() {
        let points = patch(LatLong::new(256, 128), 20, 40, 30, 20);
        for n in [1, 2, 7, 64] {
            let clusters = farthest_point_clusters(&points, 0, Stop::Count(n));
            assert_eq!(clusters.len(), n);
            let mut all: Vec<u32> = clusters.iter().flat_map(|c| c.members.clone()).collect();
            all.sort_unstable();
            assert_eq!(all, (0..points.len() as u32).collect::<Vec<_>>());
        }
    }

    #[test]
    fn clusters_are_nearest_centre_cells() {
        let points = patch(LatLong::new(256, 128), 0, 0, 40, 10);
        let cells = farthest_point_clusters(&points, 5, Stop::Count(9));
        for cell in &cells {
            assert!(cell.members.contains(&cell.centre));
            for &i in &cell.members {
                let p = points[i as usize].dir;
                let own = (p - points[cell.centre as usize].dir).length_squared();
                for other in &cells {
                    let d = (p - points[other.centre as usize].dir).length_squared();
                    assert!(own <= d, "point {i} is nearer another centre");
                }
            }
        }
    }

    #[test]
    fn the_queue_picks_what_a_scan_of_every_cluster_picks() {
        let points = patch(LatLong::new(256, 128), 20, 40, 30, 20);
        for order in [Order::Priority, Order::WidestOver(0.0005)] {
            let mut clustering = Clustering::new(&points, 0, 0.5, order);
            loop {
                let scan = (clustering.clusters.iter().enumerate())
                    .filter_map(|(i, c)| order.key(c).map(|key| (i, key)))
                    .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)));
                assert_eq!(clustering.best_split(), scan, "{order:?} at {} clusters", clustering.len());
                match scan {
                    Some((target, _)) => clustering.split(target),
                    None => break,
                }
            }
            assert!(clustering.len() > 100, "{order:?}: {}", clustering.len());
        }
    }

    #[test]
    fn epsilon_mode_bounds_every_cluster() {
        let grid = LatLong::new(512, 256);
        let points = patch(grid, 100, 60, 40, 40);
        let eps = 0.002;
        let clusters = farthest_point_clusters(&points, 0, Stop::SolidAngle(eps));
        assert!(clusters.len() > 1);
        for c in &clusters {
            let omega: f64 = c.members.iter().map(|&i| points[i as usize].solid_angle).sum();
            assert!(omega < eps, "{omega}");
        }
    }

    #[test]
    fn the_budget_goes_to_energy_and_extent() {
        let grid = LatLong::new(256, 128);
        let bright = patch(grid, 10, 60, 2, 2).into_iter().map(|p| Point { energy: p.energy * 1e4, ..p }).collect();
        let wide = patch(grid, 100, 30, 40, 40);
        let speck = patch(grid, 200, 64, 1, 1);
        let components = vec![bright, wide, speck];
        let cells = share_lights(12, &components, &[0, 0, 0], 1.0);
        let counts: Vec<usize> = cells.iter().map(Vec::len).collect();
        assert_eq!(counts.iter().sum::<usize>(), 12);
        assert_eq!(counts[0], 4, "a very bright spot gets a light per texel");
        assert_eq!(counts[2], 0, "a dim speck stays in the residual");
        // Budgets larger than the texels give one light per texel and no more.
        let all: usize = share_lights(10_000, &components, &[0, 0, 0], 1.0).iter().map(Vec::len).sum();
        assert_eq!(all, 4 + 1600 + 1);
    }
}
