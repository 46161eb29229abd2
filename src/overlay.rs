//! A picture of a rig on its map (`extract --overlay FILE.png`, `compare`'s lights.png): the
//! map tone-mapped, each light's texels outlined, each light's direction marked with a cross,
//! and the texels left to the residual darkened — where the lights went, at a glance, as the
//! SIS paper's figures of strata show it.
//!
//! The map is box-filtered to the width asked for and tone-mapped with Reinhard et al. 2002
//! (eq. 1–3: key 0.18 over the log-average luminance, then L / (1 + L)), colours scaled with
//! their luminance, then encoded as sRGB.

use crate::input::EnvMap;
use crate::rig::Rig;
use crate::sphere::uv_from_dir;
use crate::units::{luminance, srgb8};
use glam::DVec3;

/// Widest picture `extract --overlay` draws; wider maps are box-filtered down by a whole factor.
pub const MAX_WIDTH: usize = 1024;
/// Reinhard's key: the log-average luminance maps to this.
const KEY: f64 = 0.18;
/// Outline of a light's texels, and its cross.
const OUTLINE: [u8; 3] = [255, 200, 0];
const CROSS: [u8; 3] = [255, 255, 255];
const CROSS_SHADOW: [u8; 3] = [0, 0, 0];
/// Half the length of a cross's arms, in pixels.
const CROSS_ARM: i64 = 4;
/// Brightness of the texels in no light, against those in one.
const RESIDUAL_DIM: f64 = 0.35;

/// The picture of `rig` on `map`, at most `max_width` wide, with `texels` each light's texels in
/// the rig's order (crate::pipeline::extract_with_texels).
pub fn draw(map: &EnvMap, rig: &Rig, texels: &[Vec<u32>], max_width: usize) -> image::RgbImage {
    let grid = map.grid;
    let factor = grid.width.div_ceil(max_width.max(1)).max(1);
    let (width, height) = (grid.width / factor, (grid.height / factor).max(1));
    // The light of each map texel; a pixel takes the light of its block's first texel.
    let mut owner = vec![u32::MAX; grid.len()];
    for (light, texels) in texels.iter().enumerate() {
        for &t in texels {
            owner[t as usize] = light as u32;
        }
    }
    let owner_at = |x: usize, y: usize| owner[grid.index(x * factor, y * factor)];
    let block_mean = |x: usize, y: usize| {
        let mut sum = [0.0f64; 3];
        for yy in y * factor..(y + 1) * factor {
            for xx in x * factor..(x + 1) * factor {
                let p = map.pixels[grid.index(xx, yy)];
                (0..3).for_each(|c| sum[c] += p[c] as f64);
            }
        }
        sum.map(|s| s / (factor * factor) as f64)
    };
    let pixels: Vec<[f64; 3]> = (0..width * height).map(|i| block_mean(i % width, i / width)).collect();
    // Reinhard eq. 1: the log-average luminance (δ keeps black pixels finite).
    let log_average = (pixels.iter().map(|&p| (1e-6 + luminance(p)).ln()).sum::<f64>() / pixels.len().max(1) as f64).exp();
    let scale = KEY / log_average;
    // Importance samples stand for the whole map: the texels between them are not residual.
    let has_residual = !rig.residual.is_empty();

    let mut picture = image::RgbImage::new(width as u32, height as u32);
    for y in 0..height {
        for x in 0..width {
            let p = pixels[y * width + x];
            let l = luminance(p) * scale;
            // Reinhard eq. 3 on luminance; the colour follows it.
            let ratio = if l > 0.0 { scale / (1.0 + l) } else { 0.0 };
            let own = owner_at(x, y);
            let dim = if own == u32::MAX && has_residual { RESIDUAL_DIM } else { 1.0 };
            let rgb = p.map(|c| srgb8((c * ratio * dim).max(0.0)));
            // An edge: a neighbour to the right (across the seam) or below in another light.
            let edge = own != u32::MAX && (owner_at((x + 1) % width, y) != own || (y + 1 < height && owner_at(x, y + 1) != own));
            picture.put_pixel(x as u32, y as u32, image::Rgb(if edge { OUTLINE } else { rgb }));
        }
    }
    for light in &rig.lights {
        let (u, v) = uv_from_dir(DVec3::from_array(light.direction));
        let (cx, cy) = ((u * width as f64) as i64, (v * height as f64) as i64);
        cross(&mut picture, cx, cy);
    }
    picture
}

/// A cross with a dark shadow, so it shows on bright and dark texels alike; wraps across the seam.
fn cross(picture: &mut image::RgbImage, cx: i64, cy: i64) {
    let (w, h) = (picture.width() as i64, picture.height() as i64);
    let mut put = |x: i64, y: i64, rgb: [u8; 3]| {
        if (0..h).contains(&y) {
            picture.put_pixel(x.rem_euclid(w) as u32, y as u32, image::Rgb(rgb));
        }
    };
    for (colour, offset) in [(CROSS_SHADOW, 1), (CROSS, 0)] {
        for a in -CROSS_ARM..=CROSS_ARM {
            put(cx + a + offset, cy + offset, colour);
            put(cx + offset, cy + a + offset, colour);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::{load_bytes, pfm, LoadOptions, Loaded};
    use crate::pipeline::{extract_with_texels, Budget, Params};

    fn loaded(w: usize, h: usize, pixels: &[[f32; 3]]) -> Loaded {
        load_bytes(&pfm::encode(w, h, pixels), "test.pfm", &LoadOptions::default()).unwrap()
    }

    fn picture(loaded: &Loaded, params: Params) -> (image::RgbImage, Rig) {
        let (rig, texels) = extract_with_texels(loaded, &params, &|_| {}).unwrap();
        (draw(&loaded.map, &rig, &texels, MAX_WIDTH), rig)
    }

    #[test]
    fn lights_are_outlined_and_crossed_where_they_are_and_the_residual_is_dimmed() {
        // A dim sky with two bright 5×5 spots, mirror images across the equator so that
        // neither is worth two lights; τ = μ puts the sky in the residual and a light on each.
        let (w, h) = (64, 32);
        let mut pixels = vec![[0.5f32; 3]; w * h];
        for &(x, y) in &[(10usize, 8usize), (40, 19)] {
            for dy in 0..5 {
                for dx in 0..5 {
                    pixels[(y + dy) * w + x + dx] = [500.0; 3];
                }
            }
        }
        let map = loaded(w, h, &pixels);
        let (spots, rig) = picture(&map, Params { lambda: 0.0, budget: Budget::Lights(2), ..Params::default() });
        assert_eq!(rig.lights.len(), 2);
        assert_eq!((spots.width(), spots.height()), (w as u32, h as u32));
        for &(x, y) in &[(12u32, 10u32), (42, 21)] {
            assert_eq!(spots.get_pixel(x, y).0, CROSS, "a cross at the spot's centre ({x}, {y})");
        }
        assert_eq!(spots.get_pixel(14, 8).0, OUTLINE, "the spot's corner borders the sky");
        assert_ne!(spots.get_pixel(11, 9).0, OUTLINE, "inside the spot");
        // With every texel in a light (λ = −1) the same sky texel is drawn undimmed.
        let (all_lit, _) = picture(&map, Params { budget: Budget::Lights(2), ..Params::default() });
        let (dimmed, lit) = (spots.get_pixel(30, 2).0, all_lit.get_pixel(30, 2).0);
        assert_ne!(lit, OUTLINE);
        assert!(0 < dimmed[0] && dimmed[0] < lit[0], "the residual is dimmed: {dimmed:?} against {lit:?}");
    }

    #[test]
    fn wide_maps_are_filtered_down_and_one_light_has_no_edge_even_across_the_seam() {
        let (w, h) = (MAX_WIDTH + 6, MAX_WIDTH / 2 + 3);
        let mut pixels = vec![[1.0f32; 3]; w * h];
        pixels[100 * w + 700] = [1e4; 3];
        let map = loaded(w, h, &pixels);
        let (drawn, rig) = picture(&map, Params { budget: Budget::Lights(1), ..Params::default() });
        assert_eq!((drawn.width(), drawn.height()), ((w / 2) as u32, (h / 2) as u32));
        assert_eq!(rig.lights.len(), 1);
        assert!(drawn.pixels().all(|p| p.0 != OUTLINE));
        assert_eq!(drawn.get_pixel(350, 50).0, CROSS, "the light points at the bright texel");
    }
}
