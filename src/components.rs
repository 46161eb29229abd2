//! Stage 3, components: the connected regions of texels above the threshold, 8-connected on the
//! sphere — across the left/right seam and over the poles ([`LatLong::neighbours`]).

use crate::input::EnvMap;
use crate::sphere::LatLong;
use crate::threshold::Threshold;

/// One connected region of bright texels.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// Texel indices, ascending.
    pub texels: Vec<u32>,
}

/// Labels the texels above `threshold` and returns the components in order of their first
/// texel (row-major), each component's texels ascending: a deterministic order.
pub fn find(map: &EnvMap, threshold: &Threshold) -> Vec<Component> {
    use rayon::prelude::*;
    // The default τ lies below every texel of a real map: the sphere itself is the one
    // component, with no labelling to do.
    if !map.pixels.is_empty() && map.pixels.par_iter().all(|&p| threshold.is_above(p)) {
        return vec![Component { texels: (0..map.pixels.len() as u32).collect() }];
    }
    const UNSEEN: u32 = u32::MAX;
    const BELOW: u32 = u32::MAX - 1;
    let grid: LatLong = map.grid;
    let mut label: Vec<u32> = map.pixels.iter().map(|&p| if threshold.is_above(p) { UNSEEN } else { BELOW }).collect();
    let mut components = Vec::new();
    let mut stack = Vec::new();
    let mut around = [0usize; 9];
    for start in 0..label.len() {
        if label[start] != UNSEEN {
            continue;
        }
        let id = components.len() as u32;
        label[start] = id;
        stack.push(start);
        let mut texels = Vec::new();
        while let Some(i) = stack.pop() {
            texels.push(i as u32);
            let n = grid.neighbours(i % grid.width, i / grid.width, &mut around);
            for &j in &around[..n] {
                if label[j] == UNSEEN {
                    label[j] = id;
                    stack.push(j);
                }
            }
        }
        texels.sort_unstable();
        components.push(Component { texels });
    }
    components
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map_with(width: usize, bright: &[(usize, usize)]) -> EnvMap {
        let height = width / 2;
        let mut pixels = vec![[0.1f32; 3]; width * height];
        for &(x, y) in bright {
            pixels[y * width + x] = [100.0; 3];
        }
        EnvMap::new(width, height, pixels)
    }

    fn components_of(map: &EnvMap) -> Vec<Component> {
        find(map, &Threshold::measure(map, 1.0).unwrap())
    }

    #[test]
    fn when_every_texel_is_above_tau_the_sphere_is_one_component() {
        let map = map_with(64, &[(3, 4), (40, 20)]);
        let all = find(&map, &Threshold::measure(&map, -1.0).unwrap());
        assert_eq!(all, vec![Component { texels: (0..64 * 32).collect() }]);
        // One dark texel less above τ: labelling runs, and still finds one component.
        let mut holed = map.clone();
        holed.pixels[100] = [0.0; 3];
        let threshold = Threshold { tau: 0.05, ..Threshold::measure(&holed, 0.0).unwrap() };
        let found = find(&holed, &threshold);
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].texels.len(), 64 * 32 - 1);
    }

    #[test]
    fn a_spot_that_straddles_the_seam_is_one_component() {
        let map = map_with(32, &[(0, 8), (31, 8), (0, 9), (31, 9)]);
        assert_eq!(components_of(&map).len(), 1);
    }

    #[test]
    fn texels_across_the_pole_are_one_component() {
        let map = map_with(32, &[(3, 0), (19, 0), (3, 15), (19, 15)]);
        let found = components_of(&map);
        assert_eq!(found.len(), 2, "one over the north pole, one under the south pole");
        assert_eq!(found[0].texels.len(), 2);
    }

    #[test]
    fn separate_spots_stay_separate() {
        let map = map_with(32, &[(3, 5), (10, 5), (10, 12)]);
        assert_eq!(components_of(&map).len(), 3);
    }
}
