//! Hostile and broken input, as an artist's download folder or a studio batch would give it:
//! clear errors, nothing lost, nothing half-written, the same bytes every time.

mod common;

use common::{degrees_between, shared_hdri};
use lightrig::input::{load_bytes, pfm, LoadOptions};
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn lightrig(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightrig")).args(args).output().expect("the binary runs")
}

fn os(s: &str) -> &std::ffi::OsStr {
    s.as_ref()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn an_exr_header_claiming_a_huge_image_is_refused_before_allocation() {
    use exr::prelude::*;
    let channels = SpecificChannels::rgb(|_: Vec2<usize>| (1.0f32, 1.0f32, 1.0f32));
    let layer = Layer::new((8, 4), LayerAttributes::default(), Encoding::UNCOMPRESSED, channels);
    let mut bytes = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    let mut bytes = bytes.into_inner();
    // dataWindow is a box2i: xMin, yMin, xMax, yMax as little-endian i32 after its size.
    let key = b"dataWindow\0box2i\0";
    let at = bytes.windows(key.len()).position(|w| w == key).unwrap() + key.len() + 4;
    for (i, v) in [0i32, 0, 99_999, 99_999].iter().enumerate() {
        bytes[at + 4 * i..at + 4 * i + 4].copy_from_slice(&v.to_le_bytes());
    }
    let err = load_bytes(&bytes, "huge.exr", &LoadOptions::default()).unwrap_err();
    assert!(err.to_string().contains("100000x100000") && err.to_string().contains("over the limit"), "{err}");
}

#[test]
fn odd_but_valid_maps_work_and_say_what_they_did() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (64, 32);
    let base = vec![[0.5f32, 0.4, 0.3]; w * h];
    let mut cases: Vec<(&str, usize, usize, Vec<[f32; 3]>)> = vec![("one-pixel", 1, 1, vec![[2.0, 1.0, 0.5]])];
    let mut weird = base.clone();
    weird[5] = [f32::NAN, 1.0, 1.0];
    weird[6] = [f32::INFINITY, 0.0, 0.0];
    weird[7] = [f32::NEG_INFINITY, -5e4, 1.0];
    weird[100] = [65504.0, 65504.0, 65504.0];
    weird[200] = [1e30, 1e30, 1e30];
    cases.push(("weird", w, h, weird));
    let mut one_nan = base.clone();
    one_nan[5] = [f32::NAN, 1.0, 1.0];
    cases.push(("one-nan", w, h, one_nan));
    for (name, w, h, pixels) in cases {
        let map = dir.path().join(format!("{name}.pfm"));
        std::fs::write(&map, pfm::encode(w, h, &pixels)).unwrap();
        let rig_path = dir.path().join(format!("{name}.json"));
        let gltf = dir.path().join(format!("{name}.gltf"));
        let out = lightrig(&[os("extract"), map.as_os_str(), os("-o"), rig_path.as_os_str(), os("-o"), gltf.as_os_str()]);
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let rig = lightrig::rig::Rig::from_json(&std::fs::read(&rig_path).unwrap()).unwrap();
        if name == "weird" {
            let clamped = rig.clamped.expect("extract says what it clamped");
            assert_eq!((clamped.pixels, clamped.non_finite, clamped.infinite), (3, 3, 1));
            assert!(stderr(&out).contains("clamped 3 pixels"), "{}", stderr(&out));
            // σ, 1.6e28 here, in an exponent's form rather than 29 digits.
            let sigma = stderr(&out).split("σ ").nth(1).and_then(|rest| rest.split(')').next()).map(str::to_owned).unwrap_or_default();
            assert!(sigma.contains('e') && sigma.parse::<f64>().is_ok_and(|s| s > 1e6), "σ printed as {sigma:?}");
            // The 1e30 texel outweighs the rest of the map by 1e29 (in G: the +inf texel's R is
            // read as 1e30 too): the first light is it.
            assert!(rig.lights[0].irradiance[1] / rig.energy.map[1] > 1.0 - 1e-12);
            let texel = lightrig::sphere::LatLong::new(w, h).texel_mean_dir(200 % w, 200 / w);
            assert!(degrees_between(glam::DVec3::from_array(rig.lights[0].direction), texel) < 1e-6);
        } else if name == "one-nan" {
            assert!(stderr(&out).contains("clamped 1 pixel to zero (1 non-finite)"), "{}", stderr(&out));
            let info = lightrig(&[os("info"), map.as_os_str()]);
            let info = String::from_utf8_lossy(&info.stdout);
            assert!(info.contains("clamped     1 pixel to zero (1 non-finite)"), "info says it as extract does: {info}");
        } else {
            assert!(rig.lights.is_empty());
            assert!((rig.energy.map[0] / (2.0 * 4.0 * std::f64::consts::PI) - 1.0).abs() < 1e-6);
        }
    }
}

/// A sun past what a half-float file holds (65504) was written as +inf: it is read as the
/// brightest finite value of its channel on the map, the least it held, not as a black hole
/// where the sun is, and the run says so; NaN and -inf are still zero.
#[test]
fn a_sun_overflowed_to_infinity_is_read_as_the_brightest_finite_value() {
    use exr::prelude::*;
    let (w, h) = (128, 64);
    let core = |x: usize, y: usize| (40..43).contains(&x) && (20..23).contains(&y);
    let ring = |x: usize, y: usize| (39..44).contains(&x) && (19..24).contains(&y) && !core(x, y);
    let value = |x: usize, y: usize| match (core(x, y), ring(x, y), (x, y)) {
        (true, _, _) => [2e5, 1.5e5, 1e5],
        (_, true, _) => [6e4, 5e4, 4e4],
        (_, _, (100, 50)) => [f32::NAN, f32::NEG_INFINITY, 0.5],
        _ => [0.5, 0.5, 0.5],
    };
    let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
        let [r, g, b] = value(p.x(), p.y());
        (f16::from_f32(r), f16::from_f32(g), f16::from_f32(b))
    });
    let layer = Layer::new((w, h), LayerAttributes::default(), Encoding::FAST_LOSSLESS, channels);
    let mut bytes = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer).write().to_buffered(&mut bytes).unwrap();
    let bytes = bytes.into_inner();
    let loaded = load_bytes(&bytes, "sun.exr", &LoadOptions::default()).unwrap();
    let brightest = [f16::from_f32(6e4), f16::from_f32(5e4), f16::from_f32(4e4)].map(f16::to_f32);
    for (i, pixel) in loaded.map.pixels.iter().enumerate() {
        let (x, y) = (i % w, i / w);
        let expected = if core(x, y) {
            brightest
        } else if (x, y) == (100, 50) {
            [0.0, 0.0, 0.5]
        } else {
            value(x, y).map(|v| f16::from_f32(v).to_f32())
        };
        assert_eq!(*pixel, expected, "texel ({x}, {y})");
    }
    let c = loaded.clamped;
    assert_eq!((c.pixels, c.non_finite, c.infinite), (10, 10, 9));

    let dir = tempfile::tempdir().unwrap();
    let (map, rig) = (dir.path().join("sun.exr"), dir.path().join("sun.json"));
    std::fs::write(&map, &bytes).unwrap();
    let out = lightrig(&[os("extract"), map.as_os_str(), os("-o"), rig.as_os_str()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let said = "clamped 10 pixels (10 non-finite), 0.0000% of the energy; +inf channels (9 pixels: past what the file holds) \
                read as their channel's brightest finite value on the map, the least they held, the others set to zero";
    assert!(stderr(&out).contains(said), "{}", stderr(&out));
    // info says it in the same words, of the map and of the rig made from it.
    let said = said.replacen("clamped ", "clamped     ", 1);
    for file in [&map, &rig] {
        let out = lightrig(&[os("info"), file.as_os_str()]);
        assert!(String::from_utf8_lossy(&out.stdout).contains(&said), "{}", String::from_utf8_lossy(&out.stdout));
    }
    let rig = lightrig::rig::Rig::from_json(&std::fs::read(&rig).unwrap()).unwrap();
    assert_eq!(rig.clamped.map(|c| c.infinite), Some(9));
}

/// A map whose every pixel with a value is negative or NaN holds no light once clamped: it is
/// refused, naming how many pixels were clamped, and nothing is written (a black map, with
/// nothing clamped, is a map of no light: tests/pipeline.rs). Its fraction clamped was
/// infinite, written as null, and the rig file could not be read back.
#[test]
fn a_map_clamping_leaves_without_light_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (64, 32);
    let mut black_but_one = vec![[0.0f32; 3]; w * h];
    black_but_one[70] = [-1.0, -1.0, -1.0];
    for (name, pixels, clamped) in
        [("negative", vec![[-1.0f32; 3]; w * h], w * h), ("nan", vec![[f32::NAN; 3]; w * h], w * h), ("black-but-one", black_but_one, 1)]
    {
        let map = dir.path().join(format!("{name}.pfm"));
        std::fs::write(&map, pfm::encode(w, h, &pixels)).unwrap();
        let (rig, gltf) = (dir.path().join(format!("{name}.json")), dir.path().join(format!("{name}.gltf")));
        let out = lightrig(&[os("extract"), map.as_os_str(), os("-o"), rig.as_os_str(), os("-o"), gltf.as_os_str()]);
        let said = format!(
            "{name}.pfm: the map holds no light once its negative and non-finite values are clamped to zero ({clamped} of its 2048 pixels)"
        );
        assert!(out.status.code() == Some(1) && stderr(&out).contains(&said), "{}", stderr(&out));
        assert!(!rig.exists() && !gltf.exists());
    }
}

/// An ε below what a texel covers makes a light of every texel: on a 1K map half a million,
/// which the clustering took over ten minutes to make. Refused at once, saying what ε would do.
#[test]
fn an_epsilon_that_would_make_a_light_a_texel_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let rig = dir.path().join("rig.json");
    let out = lightrig(&[
        os("extract"),
        shared_hdri("blender-data_sunrise.exr").as_os_str(),
        os("-o"),
        rig.as_os_str(),
        os("--epsilon"),
        os("1e-9"),
    ]);
    let said =
        "--epsilon 1e-9 cuts the 12.566 sr above τ into at least 524288 lights, more than 100000: give ε above 1.26e-4 sr, or --lights N";
    assert!(out.status.code() == Some(1) && stderr(&out).contains(said), "{}", stderr(&out));
    assert!(!rig.exists());
}

/// A λ that puts τ = μ + λσ past the largest number is refused, by extract, compare and info
/// alike, and nothing is written: τ was written as null, and the rig file could not be read back.
/// A λ or ε far from 1 is printed with an exponent, as given, not as 300 digits.
#[test]
fn a_lambda_past_the_largest_tau_is_refused_and_far_numbers_print_short() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (64, 32);
    let pixels: Vec<[f32; 3]> = (0..w * h).map(|i| if i == 700 { [50.0; 3] } else { [0.5; 3] }).collect();
    let map = dir.path().join("spot.pfm");
    std::fs::write(&map, pfm::encode(w, h, &pixels)).unwrap();
    let (rig, report) = (dir.path().join("spot.json"), dir.path().join("report"));
    for command in [&["extract", "-o", rig.to_str().unwrap()][..], &["compare", "-o", report.to_str().unwrap()], &["info"]] {
        let args: Vec<&std::ffi::OsStr> =
            [&command[..1], &[map.to_str().unwrap(), "--lambda", "1.5e308"], &command[1..]].concat().into_iter().map(os).collect();
        let out = lightrig(&args);
        let said = "spot.pfm: --lambda 1.5e308 puts τ = μ + λσ past the largest number";
        assert!(
            out.status.code() == Some(1) && stderr(&out).contains(said) && stderr(&out).contains("|λ| must be below"),
            "{}",
            stderr(&out)
        );
    }
    assert!(!rig.exists() && !report.exists());

    let extract = |option: &str, value: &str| {
        let out = lightrig(&[os("extract"), map.as_os_str(), os(option), os(value), os("-o"), rig.as_os_str()]);
        assert!(out.status.success(), "{}", stderr(&out));
        let info = lightrig(&[os("info"), rig.as_os_str()]);
        assert!(info.status.success(), "{}", stderr(&info));
        (stderr(&out), String::from_utf8(info.stdout).unwrap())
    };
    let (said, info) = extract("--lambda", "1e-30");
    assert!(said.contains("(μ 0.5326 + λ 1e-30 × σ 1.2690)") && info.contains("method      sis, λ 1e-30;"), "{said}{info}");
    let (said, _) = extract("--lambda", "1e300");
    assert!(said.contains("; τ = 1.2690e300 (μ 0.5326 + λ 1e300 × σ 1.2690), 0 bright components"), "{said}");
    let (said, _) = extract("--epsilon", "1e300");
    assert!(said.contains("1 light (ε = 1e300 sr)"), "{said}");
}

/// An endless stream given as a map or a rig, as a device or on standard input, is refused by
/// its first bytes; `/dev/zero` was read until memory ran out.
#[cfg(unix)]
#[test]
fn an_endless_stream_is_refused_by_its_first_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let rig = dir.path().join("rig.json");
    let map_error = ": not an OpenEXR, Radiance HDR or PFM file (unknown magic bytes)";
    for (args, said) in [
        (&["extract", "/dev/zero", "-o", rig.to_str().unwrap()][..], format!("/dev/zero{map_error}")),
        (&["info", "/dev/urandom"], format!("/dev/urandom{map_error}")),
        (&["export", "/dev/zero", "-o", rig.to_str().unwrap()], "/dev/zero: not a rig file".into()),
        (&["extract", "-", "-o", rig.to_str().unwrap()], format!("standard input{map_error}")),
    ] {
        let zeros = std::fs::File::open("/dev/zero").unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_lightrig")).args(args).stdin(zeros).output().unwrap();
        assert!(out.status.code() == Some(1) && stderr(&out).contains(&said), "{args:?}: {}", stderr(&out));
    }
    assert!(!rig.exists());
}

/// Half the sphere black and half 3.7: μ and σ are both 1.85, and τ = μ − σ comes to −2.2e-16,
/// printed as 0 rather than −0; so are the elevations of lights on the horizon, a hair below it.
#[test]
fn what_rounds_to_nothing_prints_as_zero() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (64, 32);
    let pixels: Vec<[f32; 3]> = (0..w * h).map(|i| if i < w * h / 2 { [3.7; 3] } else { [0.0; 3] }).collect();
    let map = dir.path().join("half.pfm");
    std::fs::write(&map, pfm::encode(w, h, &pixels)).unwrap();
    let out = lightrig(&[os("extract"), map.as_os_str(), os("-o"), dir.path().join("half.json").as_os_str()]);
    assert!(out.status.success() && stderr(&out).contains("; τ = 0.0000 (μ 1.8500 + λ -1 × σ 1.8500)"), "{}", stderr(&out));
    // A uniform angular probe cut by variance-min: four lights around the horizon.
    let probe = dir.path().join("probe.pfm");
    std::fs::write(&probe, pfm::encode(64, 64, &vec![[1.0; 3]; 64 * 64])).unwrap();
    let args = ["-v", "extract", "--projection", "angular", "--method", "variance-min", "--lights", "4", "-o"];
    let out = lightrig(&[args.map(os).as_slice(), &[dir.path().join("probe.json").as_os_str(), probe.as_os_str()]].concat());
    let said = stderr(&out);
    assert!(out.status.success() && said.matches("°   0.00°  ").count() == 4 && !said.contains("-0.00"), "{said}");
}

#[test]
fn a_broken_rig_file_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let rig = dir.path().join("rig.json");
    let out = dir.path().join("out.usda");
    for (text, said) in [
        (
            "{\"schema\": \"lightrig/7\"}",
            "unsupported: RIG: rig schema \"lightrig/7\" is not supported (this lightrig reads \"lightrig/1\")",
        ),
        ("{]", "RIG: not a rig file (JSON error: key must be a string at line 1 column 2)"),
        // What Python's json.dump writes for a NaN or an infinity, unless allow_nan=False.
        (
            "{\"schema\": \"lightrig/1\",\n \"lights\": [NaN]}",
            "RIG: invalid rig file: NaN at line 2 column 13 is not JSON, and a rig's numbers are finite (Python's json.dump writes NaN \
             and Infinity unless allow_nan=False)",
        ),
        (
            "{\"energy\": [-Infinity]}",
            "RIG: invalid rig file: Infinity at line 1 column 14 is not JSON, and a rig's numbers are finite (Python's json.dump writes \
             NaN and Infinity unless allow_nan=False)",
        ),
        ("{\"energy\": Infinite}", "RIG: not a rig file (JSON error: expected value at line 1 column 12)"),
        ("{\"schema\": \"lightrig/1\"}", "RIG: invalid rig file: missing field `frame` at line 1 column 24"),
    ] {
        std::fs::write(&rig, text).unwrap();
        let done = lightrig(&[os("export"), rig.as_os_str(), os("-o"), out.as_os_str()]);
        assert_eq!(done.status.code(), Some(1), "{text}");
        let said = said.replace("RIG", &rig.display().to_string());
        assert_eq!(stderr(&done), format!("lightrig: error: {said}\n"));
        assert!(!out.exists());
    }
}

/// A corrupt texel near f32's largest value is a light whose glTF intensity (683 × E) no
/// 32-bit float holds: the run fails naming it, and writes neither the glTF nor the rig.
#[test]
fn a_map_too_bright_for_gltf_fails_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (64, 32);
    let mut pixels = vec![[0.5f32, 0.5, 0.5]; w * h];
    pixels[w * h / 2 + 20] = [3e38, 3e38, 3e38];
    let map = dir.path().join("corrupt.pfm");
    std::fs::write(&map, pfm::encode(w, h, &pixels)).unwrap();
    let (rig, gltf) = (dir.path().join("corrupt.json"), dir.path().join("corrupt.gltf"));
    let done = lightrig(&[os("extract"), map.as_os_str(), os("-o"), rig.as_os_str(), os("-o"), gltf.as_os_str()]);
    assert_eq!(done.status.code(), Some(1), "{}", stderr(&done));
    assert!(stderr(&done).contains("corrupt.gltf: light \"light-000\"") && stderr(&done).contains("32-bit float"), "{}", stderr(&done));
    assert!(!rig.exists() && !gltf.exists());
}

#[test]
fn an_output_under_a_file_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("file");
    std::fs::write(&file, b"x").unwrap();
    let out = file.join("rig.json");
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let done = lightrig(&[os("extract"), map.as_os_str(), os("-o"), out.as_os_str()]);
    assert_eq!(done.status.code(), Some(1));
    assert_eq!(stderr(&done).lines().count(), 1, "{}", stderr(&done));
    let said = format!("{}: {} is a file, not a folder\n", out.display(), file.display());
    assert!(stderr(&done).ends_with(&said), "{}", stderr(&done));
}

#[test]
fn batch_mode_skips_a_bad_map_writes_the_others_and_fails() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("rigs");
    std::fs::create_dir(&out_dir).unwrap();
    let bad = dir.path().join("bad.hdr");
    std::fs::write(&bad, b"#?RADIANCE\n\n-Y 2 +X 4\n").unwrap();
    let good = ["pmndrs-assets_sky.exr", "pmndrs-assets_warehouse.exr", "blender-data_studio.exr"].map(shared_hdri);
    let mut args: Vec<&std::ffi::OsStr> = vec![os("extract")];
    args.extend(good.iter().map(|p| p.as_os_str()));
    args.push(bad.as_os_str());
    args.extend([os("--out-dir"), out_dir.as_os_str(), os("--formats"), os("json,usda"), os("--max-memory"), os("64")]);
    let done = lightrig(&args);
    assert_eq!(done.status.code(), Some(1));
    let text = stderr(&done);
    assert!(
        text.contains("bad.hdr")
            && text.contains("FAILED")
            && text.contains("4 maps, 3 converted, 1 failed")
            && text.contains("1 of 4 maps failed"),
        "{text}"
    );
    for name in ["pmndrs-assets_sky", "pmndrs-assets_warehouse", "blender-data_studio"] {
        lightrig::rig::Rig::from_json(&std::fs::read(out_dir.join(format!("{name}.json"))).unwrap()).unwrap();
        assert!(out_dir.join(format!("{name}.usda")).exists());
    }
    assert!(!out_dir.join("bad.json").exists());
}

#[test]
fn batch_mode_refuses_maps_that_would_overwrite_each_other() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for d in [&a, &b] {
        std::fs::create_dir(d).unwrap();
        std::fs::copy(shared_hdri("pmndrs-assets_sky.exr"), d.join("sky.exr")).unwrap();
    }
    let done =
        lightrig(&[os("extract"), a.join("sky.exr").as_os_str(), b.join("sky.exr").as_os_str(), os("--out-dir"), dir.path().as_os_str()]);
    assert_eq!(done.status.code(), Some(2), "a usage error: {}", stderr(&done));
    assert!(stderr(&done).contains("same files"), "{}", stderr(&done));
    assert!(!dir.path().join("sky.json").exists());
}

#[test]
fn every_output_is_identical_across_runs_and_thread_counts() {
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("blender-data_interior.exr");
    let run = |threads: &str, folder: &Path| {
        std::fs::create_dir_all(folder).unwrap();
        let mut args = vec![os("-q"), os("extract"), map.as_os_str(), os("--lights"), os("128")];
        let outs: Vec<_> = ["r.json", "r.gltf", "r.glb", "r.usda", "r.inc", "r.py", "r.xml"].iter().map(|n| folder.join(n)).collect();
        for o in &outs {
            args.push(os("-o"));
            args.push(o.as_os_str());
        }
        let done = Command::new(env!("CARGO_BIN_EXE_lightrig")).args(&args).env("RAYON_NUM_THREADS", threads).output().unwrap();
        assert!(done.status.success());
        let mut files: Vec<_> = std::fs::read_dir(folder).unwrap().map(|e| e.unwrap().path()).collect();
        files.sort();
        files.iter().map(|p| (p.file_name().unwrap().to_owned(), std::fs::read(p).unwrap())).collect::<Vec<_>>()
    };
    let one = run("1", &dir.path().join("one"));
    assert_eq!(one.len(), 7, "seven outputs, and no residual image: the default's residual is empty");
    assert_eq!(one, run("2", &dir.path().join("two")));
    assert_eq!(one, run("3", &dir.path().join("three")));
}

#[test]
fn a_kill_mid_write_leaves_the_old_file_or_the_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("blender-data_forest.exr");
    let rig = dir.path().join("rig.json");
    std::fs::write(&rig, b"the old file").unwrap();
    let complete = |bytes: &[u8]| lightrig::rig::Rig::from_json(bytes).is_ok();
    let spawn = || {
        Command::new(env!("CARGO_BIN_EXE_lightrig"))
            .args([os("-q"), os("extract"), map.as_os_str(), os("--method"), os("median-cut"), os("-o"), rig.as_os_str()])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap()
    };
    // Spread the kills over 2.5× the time of an uninterrupted run, whatever the machine's speed,
    // so that some land after the rename even when later runs are slower than the first. Every
    // method writes through the same atomic file set; median cut's run is the shortest.
    let start = std::time::Instant::now();
    assert!(spawn().wait().unwrap().success());
    let full = start.elapsed();
    std::fs::write(&rig, b"the old file").unwrap();
    let (mut old, mut new) = (0, 0);
    for attempt in 0..30u32 {
        let mut child = spawn();
        std::thread::sleep(full * 5 * attempt / 60);
        let _ = child.kill(); // SIGKILL on Unix
        let _ = child.wait();
        let bytes = std::fs::read(&rig).unwrap();
        if bytes == b"the old file" {
            old += 1;
        } else {
            assert!(complete(&bytes), "attempt {attempt}: a half-written rig");
            new += 1;
            std::fs::write(&rig, b"the old file").unwrap();
        }
    }
    assert!(old > 0 && new > 0, "the kills should land both before and after the rename ({old} old, {new} new)");
}

#[test]
fn small_files_truncated_at_every_length_fail_cleanly() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/corpus");
    for name in ["exr/zip.exr", "exr/dwab_half.exr", "exr/piz.exr", "hdr/rle.hdr", "hdr/flat.hdr", "pfm/rgb_le.pfm"] {
        let bytes = std::fs::read(corpus.join(name)).unwrap();
        assert!(load_bytes(&bytes, name, &LoadOptions::default()).is_ok(), "{name} itself loads");
        for len in 0..bytes.len() {
            let err = match load_bytes(&bytes[..len], name, &LoadOptions::default()) {
                Ok(_) => panic!("{name} truncated to {len} bytes was accepted"),
                Err(e) => e.to_string(),
            };
            assert!(!err.contains("decoder failed"), "{name} at {len} bytes panicked inside the decoder");
        }
    }
}

#[test]
fn zero_sized_images_are_refused() {
    for header in ["PF\n0 5\n-1.0\n", "PF\n4 0\n-1.0\n", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 4\n"] {
        let err = load_bytes(header.as_bytes(), "zero", &LoadOptions::default()).unwrap_err().to_string();
        assert!(err.contains("no pixels") || err.contains("broken") || err.contains("truncated"), "{header:?}: {err}");
    }
}
