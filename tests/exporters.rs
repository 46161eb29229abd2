//! The writers from Rust: registry, determinism, energy carried by each default output, and
//! rig-file validation. Real consumers open the files in tests/python.

mod common;

use common::shared_hdri;
use glam::DVec3;
use lightrig::exporters::{self, residual, Options, PovResidual, REGISTRY};
use lightrig::input::{load, LoadOptions};
use lightrig::pipeline::{extract, Params};
use lightrig::rig::Rig;
use lightrig::units::luminance;
use std::path::Path;

fn sample_rig() -> Rig {
    rig_with_lambda(Params::default().lambda)
}

/// The seed's threshold τ = μ (λ = 0) leaves a fifth of the sample's energy in the residual.
fn rig_with_residual() -> Rig {
    rig_with_lambda(0.0)
}

fn rig_with_lambda(lambda: f64) -> Rig {
    let loaded = load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    extract(&loaded, &Params { lambda, ..Params::default() }, &|_| {}).unwrap()
}

#[test]
fn every_extension_finds_its_writer() {
    for (ext, name) in [("gltf", "gltf"), ("glb", "glb"), ("usda", "usda"), ("inc", "povray"), ("py", "blender"), ("xml", "mitsuba")] {
        assert_eq!(exporters::by_extension(Path::new(&format!("a/b.{ext}"))).unwrap().name(), name);
        assert_eq!(exporters::by_name(name).unwrap().name(), name);
    }
    let err = exporters::choose(Path::new("x.fbx"), None).err().expect("no writer for .fbx");
    assert!(err.to_string().contains("use --format (rig, gltf, glb, usda, povray, blender, mitsuba)"), "{err}");
    let err = exporters::choose(Path::new("x.fbx"), Some("maya")).err().expect("no writer named maya");
    assert!(err.to_string().contains("known: rig, gltf"), "{err}");
    // A target's other forms say what lightrig writes for it.
    let usd = "name it .usda, or give --format usda for the text in a .usd";
    for (name, hint) in [("x.usd", usd), ("x.USDZ", "name it .usda ("), ("x.pov", "name it .inc"), ("x.blend", "name it .py")] {
        let err = exporters::choose(Path::new(name), None).err().unwrap_or_else(|| panic!("no writer for {name}")).to_string();
        assert!(err.starts_with(&format!("{name}: lightrig writes ")) && err.contains(hint), "{err}");
    }
}

#[test]
fn the_same_rig_gives_byte_identical_files() {
    let rig = sample_rig();
    let options = Options { stem: "s".into(), ..Options::default() };
    for writer in REGISTRY {
        let a = writer.write(&rig, &options).unwrap();
        let b = writer.write(&rig, &options).unwrap();
        assert_eq!(a, b, "{}", writer.name());
        assert!(!a.main.is_empty());
    }
}

/// Writers that place lights at a distance refuse one that would put them at the origin, behind
/// it, at NaN or past what a USD radius holds; the others do not read it.
#[test]
fn a_light_distance_must_be_within_its_range() {
    let rig = sample_rig();
    for distance in [0.0, -5.0, f64::NAN, f64::INFINITY, 1e-31, 2e30] {
        let options = Options { distance, ..Options::default() };
        for writer in REGISTRY {
            let written = writer.write(&rig, &options);
            if ["usda", "povray"].contains(&writer.name()) {
                let err = written.err().unwrap_or_else(|| panic!("{} wrote a rig at distance {distance}", writer.name()));
                assert!(err.to_string().contains("light distance"), "{err}");
            } else {
                assert!(written.is_ok(), "{}", writer.name());
            }
        }
    }
}

/// At the farthest distance allowed, numbers are written with an exponent (USD warns of a run
/// of digits past 64 bits, as Display writes 1e27), and read back as the same floats.
#[test]
fn large_numbers_are_written_with_an_exponent() {
    let rig = sample_rig();
    let options = Options { distance: *exporters::LIGHT_DISTANCES.end(), ..Options::default() };
    // USD's positions are D × a direction, POV-Ray's a direction × LightRig_Distance.
    for (name, far) in [("usda", 1e28), ("povray", 1e30)] {
        let written = exporters::by_name(name).unwrap().write(&rig, &options).unwrap();
        let text = String::from_utf8(written.main).unwrap();
        let numbers: Vec<&str> = text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '-')).collect();
        let longest = numbers.iter().map(|n| n.trim_start_matches('-').bytes().take_while(u8::is_ascii_digit).count()).max().unwrap();
        assert!(longest <= 17, "{name}: a number of {longest} digits");
        assert!(numbers.iter().any(|n| n.contains('e') && n.parse::<f64>().is_ok_and(|x| x.abs() >= far)), "{name}: no distance in e form");
    }
}

#[test]
fn the_residual_image_and_fill_lights_carry_the_residual_energy_exactly() {
    let rig = rig_with_residual();
    let (grid, pixels) = residual::image(&rig, 64);
    let mut sum = [0.0f64; 3];
    for (i, p) in pixels.iter().enumerate() {
        for c in 0..3 {
            sum[c] += p[c] as f64 * grid.texel_solid_angle(i / grid.width);
        }
    }
    let fills = residual::fill_lights(&rig, 16);
    assert!(fills.len() > 8 && fills.len() <= 16);
    for (c, (image, residual)) in sum.iter().zip(rig.residual.energy).enumerate() {
        assert!((image / residual - 1.0).abs() < 1e-5, "image channel {c}");
        let fill: f64 = fills.iter().map(|f| f.irradiance[c]).sum();
        assert!((fill / residual - 1.0).abs() < 1e-9, "fill channel {c}");
    }
}

#[test]
fn an_empty_residual_gets_no_environment_light_and_no_image() {
    let options = Options { stem: "s".into(), pov_residual: PovResidual::Sky, ..Options::default() };
    // What each writer says when it lights with the residual image.
    let environment =
        [("usda", "DomeLight"), ("mitsuba", "envmap"), ("povray", "sky_sphere"), ("blender", "RESIDUAL_IMAGE = \"s.residual.exr\"")];
    let (empty, full) = (sample_rig(), rig_with_residual());
    assert!(empty.residual.is_empty() && !full.residual.is_empty());
    for (name, marker) in environment {
        let writer = exporters::by_name(name).unwrap();
        let with = writer.write(&full, &options).unwrap();
        let text = String::from_utf8(with.main).unwrap();
        assert!(text.contains(marker), "{name} with a residual");
        assert_eq!(with.sidecars.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), ["s.residual.exr"], "{name}");
        let without = writer.write(&empty, &options).unwrap();
        let text = String::from_utf8(without.main).unwrap();
        assert!(!text.contains(marker), "{name} without a residual");
        assert!(without.sidecars.is_empty(), "{name} wrote a black residual image");
    }
}

#[test]
fn the_residual_image_says_its_primaries_are_rec709() {
    // Its radiance is lightrig's linear Rec. 709 whatever the map's primaries were: a reader that
    // honours `chromaticities` (OpenImageIO, Nuke, Mitsuba) must not take it for its own space.
    let (_, bytes) = residual::image_file(&rig_with_residual(), &Options::default()).unwrap().unwrap();
    let meta = exr::meta::MetaData::read_from_buffered(std::io::Cursor::new(&bytes), false).unwrap();
    let stated = meta.headers[0].shared_attributes.chromaticities.expect("a chromaticities attribute");
    let xy = |v: exr::math::Vec2<f32>| (v.x(), v.y());
    let stated = [stated.red, stated.green, stated.blue, stated.white].map(xy);
    assert_eq!(stated, [(0.64, 0.33), (0.30, 0.60), (0.15, 0.06), (0.3127, 0.3290)], "BT.709 primaries, D65 white");
}

/// Unshadowed irradiance E(n) = Σ Y·Ω·max(0, n·d) of the map (box-downsampled 8×, which keeps
/// its energy) and of a set of distant lights, over 2562 Fibonacci normals: the relative RMSE
/// of the fidelity issue.
fn unshadowed_error(lights: &[(DVec3, f64)]) -> f64 {
    let loaded = load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    let map = &loaded.map;
    let (w, h) = (map.grid.width / 8, map.grid.height / 8);
    let small = lightrig::sphere::LatLong::new(w, h);
    let mut energy = vec![0.0f64; w * h];
    for y in 0..map.grid.height {
        let omega = map.grid.texel_solid_angle(y);
        for x in 0..map.grid.width {
            energy[(y / 8) * w + x / 8] += luminance(map.pixels[y * map.grid.width + x].map(f64::from)) * omega;
        }
    }
    // The map's own bright texels stand as themselves, so the sun is not blurred by the box.
    let texels: Vec<(DVec3, f64)> = (0..w * h).map(|i| (small.texel_dir(i % w, i / w), energy[i])).collect();
    let normals = residual::fibonacci_sphere(2562);
    let irradiance = |set: &[(DVec3, f64)], n: DVec3| set.iter().map(|(d, e)| e * n.dot(*d).max(0.0)).sum::<f64>();
    let (mut err2, mut mean) = (0.0, 0.0);
    for &n in &normals {
        let reference = irradiance(&texels, n);
        err2 += (irradiance(lights, n) - reference).powi(2);
        mean += reference;
    }
    let count = normals.len() as f64;
    (err2 / count).sqrt() / (mean / count)
}

#[test]
fn the_gltf_alone_reproduces_the_diffuse_lighting() {
    let rig = rig_with_residual();
    let mut lights: Vec<(DVec3, f64)> = rig.lights.iter().map(|l| (DVec3::from_array(l.direction), luminance(l.irradiance))).collect();
    let lights_only = unshadowed_error(&lights);
    lights.extend(residual::fill_lights(&rig, 16).iter().map(|f| (f.direction, luminance(f.irradiance))));
    let with_fills = unshadowed_error(&lights);
    eprintln!("unshadowed irradiance error: lights only {lights_only:.4}, with 16 fill lights {with_fills:.4}");
    assert!(lights_only > 0.05, "without the residual the error is large");
    assert!(with_fills < 0.03, "fill lights bring it to {with_fills}");
}

/// Each writer names the options its files depend on (`Exporter::reads`), as a run given one
/// that no output reads says it changes nothing: every option that changes a writer's files,
/// on a rig with a residual, is among those it names, and each option is some writer's.
#[test]
fn each_writer_names_the_options_that_change_its_files() {
    use lightrig::exporters::{GltfUnits, UsdLights};
    let rig = rig_with_residual();
    let base = Options::default();
    let changed = [
        Options { gltf_units: GltfUnits::Unitless, ..base.clone() },
        Options { usd_lights: UsdLights::Distant, ..base.clone() },
        Options { usd_up_axis: lightrig::units::UpAxis::Z, ..base.clone() },
        Options { distance: 10.0, ..base.clone() },
        Options { fill_lights: 4, ..base.clone() },
        Options { pov_area_lights: true, ..base.clone() },
        Options { pov_residual: PovResidual::Sky, ..base.clone() },
        Options { blender_world: false, ..base.clone() },
        Options { residual_width: 32, ..base.clone() },
    ];
    let mut read = std::collections::BTreeSet::new();
    for options in &changed {
        let [option] = options.changed_from(&base)[..] else { panic!("one option changed: {options:?}") };
        for writer in REGISTRY {
            let files = |options: &Options| {
                let written = writer.write(&rig, options).unwrap();
                (written.main, written.sidecars)
            };
            if files(options) != files(&base) {
                assert!(writer.reads().contains(&option), "{option} changes {}'s files, which it does not name", writer.name());
            }
        }
        read.extend(REGISTRY.iter().filter(|w| w.reads().contains(&option)).map(|_| option));
    }
    assert_eq!(read.len(), changed.len(), "an option no writer reads: {read:?}");
}

#[test]
fn rig_files_are_validated_on_read() {
    let good = String::from_utf8(sample_rig().to_json()).unwrap();
    Rig::from_json(good.as_bytes()).unwrap();
    let broken = [
        (good.replacen("\"lightrig/1\"", "\"lightrig/9\"", 1), "not supported"),
        (good.replacen("\"schema\": \"lightrig/1\",", "", 1), "no \"schema\""),
        (good.replacen("\"angular_diameter\":", "\"angular_diametre\":", 1), "missing field `angular_diameter`"),
        (good.replacen("\"irradiance\": [\n        1.", "\"irradiance\": [\n        -1.", 1), "irradiance"),
        (good.replacen("\"direction\": [\n        0.8", "\"direction\": [\n        1.8", 1), "unit vector"),
        (good.replacen("\"energy\": {", "\"energy\": NaN, \"x\": {", 1), "JSON"),
        (good.replacen("\"angular_diameter\": ", "\"angular_diameter\": 7", 1), "angular_diameter must be in (0, 2π]"),
        (good.replacen("\"light-001\"", "\"light-000\"", 1), "two lights have this id"),
        (good.replacen("\"light-001\"", "\"\"", 1), "not empty"),
        (good.replacen("\"light-001\"", "\"sun\\nlight_source { 0 }\"", 1), "one line"),
        // An RGBA colour is named as an array of three given more (serde said "trailing characters").
        (good.replacen("\"irradiance\": [\n        1.", "\"irradiance\": [\n        1, 1.", 1), "more than three values at line"),
        ("{]".to_string(), "JSON"),
    ];
    // A file an editor saved with a byte-order mark and Windows line ends reads as the rig.
    let saved = [&b"\xEF\xBB\xBF"[..], good.replace('\n', "\r\n").as_bytes()].concat();
    assert_eq!(Rig::from_json(&saved).unwrap().to_json(), good.as_bytes());
    // A length far from 1 is said as it is, neither as 0 or inf (a square's underflow or
    // overflow) nor with hundreds of digits.
    for (direction, length) in [([1e-160, 0.0, 0.0], "1e-160"), ([0.0, -3e200, 4e200], "5e200"), ([3.0, 4.0, 0.0], "5")] {
        let mut far: serde_json::Value = serde_json::from_str(&good).unwrap();
        far["lights"][0]["direction"] = serde_json::json!(direction);
        let err = Rig::from_json(&serde_json::to_vec(&far).unwrap()).unwrap_err().to_string();
        assert!(err.ends_with(&format!("direction is not a unit vector (length {length}; within 1% is read as one)")), "{err}");
    }
    // A direction typed by hand to three decimals is read as the unit vector it means.
    let mut typed: serde_json::Value = serde_json::from_str(&good).unwrap();
    typed["lights"][0]["direction"] = serde_json::json!([0.707, 0.707, 0.0]);
    let read = Rig::from_json(&serde_json::to_vec(&typed).unwrap()).unwrap();
    assert_eq!(read.lights[0].direction, DVec3::new(1.0, 1.0, 0.0).normalize().to_array());
    // A light added by hand needs its id, direction, irradiance and size alone: the rest is
    // what lightrig writes for a disk of that size, standing for no texel of the map.
    let mut added: serde_json::Value = serde_json::from_str(&good).unwrap();
    let rim = serde_json::json!({"id": "rim", "direction": [0.0, 0.6, 0.8], "irradiance": [0.5, 0.5, 0.6], "angular_diameter": 0.1});
    added["lights"].as_array_mut().unwrap().push(rim);
    let read = Rig::from_json(&serde_json::to_vec(&added).unwrap()).unwrap();
    let rim = read.lights.last().unwrap();
    let omega = 2.0 * std::f64::consts::PI * (1.0 - 0.05f64.cos());
    assert!((rim.solid_angle - omega).abs() < 1e-15 && (lightrig::sphere::angular_diameter(rim.solid_angle) - 0.1).abs() < 1e-12);
    assert_eq!((rim.radiance, rim.component, rim.texels), ([0.5 / omega, 0.5 / omega, 0.6 / omega], 0, 0));
    assert!(read.edited_lights().is_empty(), "its radiance is its irradiance over its solid angle");
    added["lights"].as_array_mut().unwrap().last_mut().unwrap()["angular_diameter"] = serde_json::json!(0.0);
    let err = Rig::from_json(&serde_json::to_vec(&added).unwrap()).unwrap_err().to_string();
    assert!(err.contains("light rim: angular_diameter must be in (0, 2π]"), "{err}");
    for (text, needle) in broken {
        assert_ne!(text, good, "the edit for {needle:?} applied");
        let err = Rig::from_json(text.as_bytes()).unwrap_err().to_string();
        assert!(err.contains(needle), "{needle:?} not in {err:?}");
    }
}

/// A light too bright for a 32-bit float in a writer's units is refused by the writers that keep
/// one (glTF's lux are 683 × E, USD's sphere lights hold radiance E / (π sin²α)), naming the
/// light, rather than written as null or an infinity; POV-Ray keeps doubles and writes it.
#[test]
fn a_light_past_f32_is_refused_by_the_writers_that_keep_f32() {
    let good = String::from_utf8(sample_rig().to_json()).unwrap();
    for (e, refused) in [(1e38, &["gltf", "glb", "usda"][..]), (1e39, &["gltf", "glb", "usda", "blender", "mitsuba"][..])] {
        let mut edited: serde_json::Value = serde_json::from_str(&good).unwrap();
        let hot = serde_json::json!({"id": "hot", "direction": [0.0, 0.0, 1.0], "irradiance": [e, e, e], "angular_diameter": 0.01});
        edited["lights"].as_array_mut().unwrap().push(hot);
        let rig = Rig::from_json(&serde_json::to_vec(&edited).unwrap()).unwrap();
        for writer in REGISTRY {
            let written = writer.write(&rig, &Options::default());
            if refused.contains(&writer.name()) {
                let err = written.err().unwrap_or_else(|| panic!("{} wrote E = {e:e}", writer.name())).to_string();
                assert!(err.contains("light \"hot\"") && err.contains("32-bit float"), "{err}");
            } else {
                assert!(written.is_ok(), "{} at E = {e:e}", writer.name());
            }
        }
    }
}
