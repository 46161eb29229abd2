//! Shared helpers for the integration tests: synthetic maps with analytic answers, and the
//! real maps of ../shared/hdri.
#![allow(dead_code)]

use glam::DVec3;
use lightrig::input::{EnvMap, LoadOptions, Loaded};
use lightrig::sphere::{dir_from_uv, LatLong};
use std::path::PathBuf;

/// The shared CC0 maps, beside the checkout.
pub fn shared_hdri(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/hdri").join(name)
}

/// ACEScg's primaries as a Radiance header states them.
pub const ACESCG_PRIMARIES: &str = "PRIMARIES= 0.713 0.293 0.165 0.830 0.128 0.044 0.32168 0.33767";

/// The shared sunrise map as Radiance RGBE, with `line` added to its header (after the magic).
pub fn sunrise_hdr_with(line: &str) -> Vec<u8> {
    let hdr = std::fs::read(shared_hdri("blender-data_sunrise.hdr")).unwrap();
    let first = hdr.iter().position(|&b| b == b'\n').unwrap() + 1;
    [&hdr[..first], line.as_bytes(), b"\n", &hdr[first..]].concat()
}

/// Every shared EXR map.
pub fn shared_maps() -> Vec<PathBuf> {
    let mut maps: Vec<PathBuf> = std::fs::read_dir(shared_hdri(""))
        .expect("../shared/hdri is beside the checkout")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "exr" || e == "hdr"))
        .collect();
    maps.sort();
    maps
}

/// A unit direction from azimuth and elevation in degrees (azimuth 0 = +X, 90 = +Y).
pub fn dir_az_el(az_deg: f64, el_deg: f64) -> DVec3 {
    let (az, el) = (az_deg.to_radians(), el_deg.to_radians());
    DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin())
}

/// A lat-long map of uniform `sky` radiance plus a disk sun of angular radius `radius_deg` and
/// radiance `sun` around `centre`, anti-aliased with 8×8 sub-samples per texel so that the
/// sun's energy is its radiance × its exact solid angle to within a fraction of a percent.
pub fn sun_on_sky(width: usize, centre: DVec3, radius_deg: f64, sun: f32, sky: f32) -> EnvMap {
    let height = width / 2;
    let cos_r = radius_deg.to_radians().cos();
    let n = 8;
    let mut pixels = vec![[sky; 3]; width * height];
    for y in 0..height {
        for x in 0..width {
            let grid = LatLong::new(width, height);
            if grid.texel_dir(x, y).dot(centre) < (radius_deg.to_radians() + 0.02).cos() {
                continue;
            }
            // Coverage weighted by solid angle (sin of the polar angle) within the texel.
            let (mut inside, mut total) = (0.0, 0.0);
            for j in 0..n {
                let v = (y as f64 + (j as f64 + 0.5) / n as f64) / height as f64;
                let w = (v * std::f64::consts::PI).sin();
                for i in 0..n {
                    let u = (x as f64 + (i as f64 + 0.5) / n as f64) / width as f64;
                    total += w;
                    if dir_from_uv(u, v).dot(centre) >= cos_r {
                        inside += w;
                    }
                }
            }
            let c = (inside / total) as f32;
            pixels[y * width + x] = [sky + sun * c, sky + 0.9 * sun * c, sky + 0.8 * sun * c];
        }
    }
    EnvMap::new(width, height, pixels)
}

/// Wraps a synthetic map as if it had been loaded from a file.
pub fn loaded(map: EnvMap) -> Loaded {
    let bytes = lightrig::input::pfm::encode(map.grid.width, map.grid.height, &map.pixels);
    lightrig::input::load_bytes(&bytes, "synthetic.pfm", &LoadOptions::default()).expect("valid PFM")
}

/// Angle between two directions, degrees.
pub fn degrees_between(a: DVec3, b: DVec3) -> f64 {
    lightrig::sphere::angle_between(a.normalize(), b.normalize()).to_degrees()
}

/// An 8×4 OpenEXR file of one part whose channels are `channels`: (name, every pixel's value).
pub fn exr_of_channels(channels: &[(String, f32)]) -> Vec<u8> {
    use exr::prelude::*;
    let list = channels.iter().map(|(name, value)| AnyChannel::new(name.as_str(), FlatSamples::F32(vec![*value; 32]))).collect();
    let layer = Layer::new((8, 4), LayerAttributes::default(), Encoding::FAST_LOSSLESS, AnyChannels::sort(list));
    let mut bytes = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    bytes.into_inner()
}

/// The channels of a multilayer file's layer `prefix`, one for each of `names`, with `values`.
pub fn layer(prefix: &str, names: &str, values: &[f32]) -> Vec<(String, f32)> {
    names.chars().zip(values).map(|(c, v)| (format!("{prefix}{c}"), *v)).collect()
}

/// An OpenEXR file whose `width × height` data window of `pixels` sits at `position` in a 64×32
/// display window, as a render region or an auto-cropped write leaves it.
pub fn cropped_exr(width: usize, height: usize, position: (i32, i32), pixels: &[[f32; 3]]) -> Vec<u8> {
    use exr::prelude::*;
    let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
        let [r, g, b] = pixels[p.y() * width + p.x()];
        (r, g, b)
    });
    let attributes = LayerAttributes { layer_position: Vec2(position.0, position.1), ..LayerAttributes::default() };
    let layer = Layer::new((width, height), attributes, Encoding::FAST_LOSSLESS, channels);
    let mut image = Image::from_layer(layer);
    image.attributes.display_window = IntegerBounds::new((0, 0), (64, 32));
    let mut bytes = std::io::Cursor::new(Vec::new());
    image.write().to_buffered(&mut bytes).unwrap();
    bytes.into_inner()
}
