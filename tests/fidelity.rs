//! The published methods, the fidelity metrics, the preview renderer and `lightrig compare`.

mod common;

use common::shared_hdri;
use lightrig::exporters::{Options, REGISTRY};
use lightrig::input::{load, LoadOptions};
use lightrig::methods::Method;
use lightrig::metrics::Reference;
use lightrig::pipeline::{extract, Budget, Params};
use lightrig::text;
use lightrig::units::luminance;

fn sky() -> lightrig::input::Loaded {
    load(&shared_hdri("pmndrs-assets_sky.exr"), &LoadOptions::default()).unwrap()
}

#[test]
fn every_method_makes_a_rig_every_writer_can_write() {
    let loaded = sky();
    for method in Method::ALL {
        let rig = extract(&loaded, &Params { method, budget: Budget::Lights(32), ..Params::default() }, &|_| {}).unwrap();
        assert_eq!(rig.parameters.as_ref().unwrap().method, method.name());
        assert_eq!(rig.lights.len(), 32, "{method:?}");
        rig.validate().unwrap();
        let total = luminance(rig.energy.lights) + luminance(rig.energy.residual);
        assert!((total / luminance(rig.energy.map) - 1.0).abs() < 1e-9, "{method:?}: luminance is exact");
        if method != Method::Importance {
            for c in 0..3 {
                let sum = rig.energy.lights[c] + rig.energy.residual[c];
                assert!((sum / rig.energy.map[c] - 1.0).abs() < 1e-9, "{method:?}: channel {c} is exact");
            }
        }
        for writer in REGISTRY {
            writer.write(&rig, &Options::default()).unwrap();
        }
    }
}

#[test]
fn baselines_improve_with_more_lights_and_match_the_independent_harness() {
    // ../shared/REFERENCE.md and the fidelity issue: on blender-data_sunrise the best of the four
    // baselines reaches 0.54% occlusion and 0.06% unshadowed error at 256 lights.
    let loaded = load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    let reference = Reference::new(&loaded.map);
    let measure = |method, n| {
        let rig = extract(&loaded, &Params { method, budget: Budget::Lights(n), ..Params::default() }, &|_| {}).unwrap();
        reference.measure(&rig)
    };
    let mut best = (f64::MAX, f64::MAX);
    for method in [Method::MedianCut, Method::VarianceMin, Method::Kmeans, Method::Importance] {
        let (few, many) = (measure(method, 16), measure(method, 256));
        assert!(many.occlusion < few.occlusion && many.unshadowed < few.unshadowed, "{method:?}");
        best = (best.0.min(many.occlusion), best.1.min(many.unshadowed));
    }
    assert!(best.0 < 0.0054 * 1.25, "best occlusion at 256: {}", best.0);
    assert!(best.1 < 0.0006 * 1.5, "best unshadowed at 256: {}", best.1);
}

#[test]
fn the_default_beats_every_baseline_on_a_sun_map_and_the_seed_by_far() {
    // Measured (README, "Measuring fidelity"): at 16 lights on blender-data_sunrise the default
    // is at 3.73% occlusion / 0.64% unshadowed against the best baseline's 4.24% / 0.94%, and
    // the seed's form (τ = μ, SH residual) at 7.10% / 0.34%.
    let loaded = load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    let reference = Reference::new(&loaded.map);
    let measure = |params: Params| reference.measure(&extract(&loaded, &params, &|_| {}).unwrap());
    let at_16 = Params { budget: Budget::Lights(16), ..Params::default() };
    let ours = measure(at_16);
    for method in [Method::MedianCut, Method::VarianceMin, Method::Kmeans, Method::Importance] {
        let theirs = measure(Params { method, ..at_16 });
        assert!(ours.occlusion < 0.95 * theirs.occlusion, "{method:?}: occlusion {} vs {}", ours.occlusion, theirs.occlusion);
        assert!(ours.unshadowed < theirs.unshadowed, "{method:?}: unshadowed {} vs {}", ours.unshadowed, theirs.unshadowed);
    }
    let seed = measure(Params { lambda: 0.0, ..at_16 });
    assert!(ours.occlusion < 0.6 * seed.occlusion, "occlusion {} vs the seed's {}", ours.occlusion, seed.occlusion);
}

#[test]
fn compare_writes_its_report_plot_and_contact_sheet() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_lightrig"))
        .args(["-q", "compare", shared_hdri("pmndrs-assets_warehouse.exr").to_str().unwrap(), "--lights", "4,16", "-o"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // `compare --help` names every file it writes.
    let help = std::process::Command::new(env!("CARGO_BIN_EXE_lightrig")).args(["compare", "--help"]).output().unwrap();
    let help = String::from_utf8(help.stdout).unwrap();
    for file in std::fs::read_dir(dir.path()).unwrap() {
        let name = file.unwrap().file_name().into_string().unwrap();
        assert!(help.contains(&name), "`compare --help` does not name {name}:\n{help}");
    }
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(dir.path().join("report.json")).unwrap()).unwrap();
    let rows = report["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5 * 2);
    assert_eq!(report["soft"], false);
    for row in rows {
        for key in ["occlusion", "unshadowed"] {
            let v = row["metrics"][key].as_f64().unwrap();
            assert!(v.is_finite() && v >= 0.0);
        }
        assert!(row["render_error"].as_f64().unwrap() >= 0.0);
    }
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(md.contains("| kmeans |") && md.contains("N=16"));
    let svg = std::fs::read(dir.path().join("error.svg")).unwrap();
    let mut reader = quick_xml::Reader::from_reader(svg.as_slice());
    let mut buf = Vec::new();
    let (mut polylines, mut texts) = (0, Vec::new());
    loop {
        match reader.read_event_into(&mut buf).expect("well-formed SVG") {
            quick_xml::events::Event::Eof => break,
            quick_xml::events::Event::Empty(e) if e.name().as_ref() == b"polyline" => polylines += 1,
            quick_xml::events::Event::Text(t) => texts.push(String::from_utf8(t.to_vec()).unwrap()),
            _ => {}
        }
        buf.clear();
    }
    assert_eq!(polylines, 3 * 5, "a line per method in each of the three panels");
    let count = |label: &str| texts.iter().filter(|t| t.as_str() == label).count();
    assert_eq!(count("lights (log)"), 3, "each panel's axis is titled: {texts:?}");
    assert_eq!(count("occlusion error, % (log)") + count("kmeans") + count("16"), 1 + 1 + 3);
    // 11 columns (the reference, then each method's render and heatmap) by 2 rows of renders,
    // after the row titles and between a line of column titles and a line of legend.
    let sheet = image::open(dir.path().join("contact.png")).unwrap().to_rgb8();
    let (w, h) = lightrig::compare::PREVIEW;
    let (left, line) = (text::width("16 lights") + 2 * 4, text::HEIGHT + 4);
    assert_eq!(sheet.dimensions(), ((left + 11 * (w + 4)) as u32, (line + 4 + 2 * (h + 4) + line) as u32));
    let kmeans_16 = rows.iter().find(|r| r["method"] == "kmeans" && r["lights_requested"] == 16).unwrap();
    let occlusion = format!("occ {:.2}%", 100.0 * kmeans_16["metrics"]["occlusion"].as_f64().unwrap());
    for label in ["reference", "sis", "median-cut", "importance", "4 lights", "16 lights", &occlusion] {
        assert!(shows(&sheet, label), "{label:?} is not written on the contact sheet");
    }
    assert!(!shows(&sheet, "occ 100.00%"), "the search tells labels apart");
    // Where each method put its lights: the 512-wide map drawn 256 wide, 5 methods × 2 counts.
    let lights = image::open(dir.path().join("lights.png")).unwrap().to_rgb8();
    assert_eq!(lights.dimensions(), ((left + 5 * (256 + 4)) as u32, (line + 4 + 2 * (128 + 4) + line) as u32));
    assert!(shows(&lights, "variance-min") && shows(&lights, "4 lights"));
    let outlined = lights.pixels().filter(|p| p.0 == [255, 200, 0]).count();
    assert!(outlined > 1000, "the rigs' cells are outlined: {outlined}");
}

#[test]
fn soft_previews_leave_only_what_no_partition_can_shadow() {
    // Spread over their own texels, a partition's lights are the map itself: the soft preview
    // is the reference (the sky map is 512 wide, so the pooling into 256 is exercised), however
    // the texels are shared out; what is left is the residual's missing shadows.
    use lightrig::pipeline::extract_with_texels;
    use lightrig::preview::{relative_error, render_reference, render_rig, render_rig_soft, PooledMap};
    let loaded = sky();
    let (w, h) = lightrig::compare::PREVIEW;
    let pooled = PooledMap::new(&loaded.map);
    let reference = render_reference(&pooled, w, h);
    let soft = |params: Params| {
        let (rig, texels) = extract_with_texels(&loaded, &params, &|_| {}).unwrap();
        (render_rig_soft(&rig, &pooled, &texels, w, h), render_rig(&rig, w, h))
    };
    let (soft_16, point_16) = soft(Params { budget: Budget::Lights(16), ..Params::default() });
    assert!(relative_error(&soft_16, &reference) < 1e-4, "{}", relative_error(&soft_16, &reference));
    assert!(relative_error(&point_16, &reference) > 1e-2, "point lights shadow hard");

    // The seed's form in ε mode lights every component (77 on this map) with 77 or 120 lights.
    let seed = |eps| soft(Params { lambda: 0.0, budget: Budget::Epsilon(eps), ..Params::default() }).0;
    let (coarse, fine) = (seed(0.5), seed(0.02));
    assert!(relative_error(&coarse, &reference) > 1e-2, "the seed's residual casts no shadow");
    assert!(relative_error(&coarse, &fine) < 1e-5, "only which texels are lit matters, not how they are shared");

    let (sampled, _) = soft(Params { method: Method::Importance, budget: Budget::Lights(64), ..Params::default() });
    assert!(relative_error(&sampled, &reference) > 1e-2, "importance samples weigh their texels unevenly");
}

#[test]
fn compare_soft_says_so_previews_partitions_exactly_and_logs_each_rig() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_lightrig"))
        .args(["-v", "compare", shared_hdri("pmndrs-assets_warehouse.exr").to_str().unwrap()])
        .args(["--soft", "--methods", "kmeans,importance,kmeans", "--lights", "8,8", "-o"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(dir.path().join("report.json")).unwrap()).unwrap();
    assert_eq!(report["soft"], true);
    assert_eq!(report["rows"].as_array().unwrap().len(), 2, "a method or count given twice is measured once");
    let error = |i: usize| report["rows"][i]["render_error"].as_f64().unwrap();
    assert!(error(0) < 1e-4 && error(1) > 1e-2, "kmeans {}, importance {}", error(0), error(1));
    assert!(std::fs::read_to_string(dir.path().join("report.md")).unwrap().contains("previews are soft"));
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(log.contains("s  rig 2 of 2: importance, 8 lights"), "verbose progress names each rig:\n{log}");
}

#[test]
fn compare_measures_occlusion_over_another_draw_when_asked() {
    let run = |extra: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_lightrig"))
            .args(["-q", "compare", shared_hdri("pmndrs-assets_warehouse.exr").to_str().unwrap()])
            .args(["--methods", "kmeans", "--lights", "16"])
            .args(extra)
            .arg("-o")
            .arg(dir.path())
            .output()
            .unwrap();
        (out, dir)
    };
    for count in ["0", "2000000"] {
        let refused = run(&["--occlusion-cases", count]);
        assert_eq!(refused.0.status.code(), Some(2), "{}", String::from_utf8_lossy(&refused.0.stderr));
        assert_eq!(std::fs::read_dir(refused.1.path()).unwrap().count(), 0, "nothing written");
    }

    let report = |extra: &[&str]| {
        let (out, dir) = run(extra);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(dir.path().join("report.json")).unwrap()).unwrap();
        (json, std::fs::read_to_string(dir.path().join("report.md")).unwrap())
    };
    let (published, published_md) = report(&[]);
    let (held_out, held_out_md) = report(&["--occlusion-cases", "65536", "--occlusion-seed", "99"]);
    assert_eq!(published["cases"]["count"], 4000);
    assert_eq!((held_out["cases"]["count"].as_u64(), held_out["cases"]["seed"].as_u64()), (Some(65536), Some(99)));
    assert!(!published_md.contains("Occlusion is measured over"), "{published_md}");
    assert!(held_out_md.contains("Occlusion is measured over 65536 cases of seed 99"), "{held_out_md}");
    // The same rig: unshadowed error alike, occlusion another estimate of the same expectation.
    let metric = |r: &serde_json::Value, key: &str| r["rows"][0]["metrics"][key].as_f64().unwrap();
    assert_eq!(metric(&published, "unshadowed"), metric(&held_out, "unshadowed"));
    let (p, q) = (metric(&published, "occlusion"), metric(&held_out, "occlusion"));
    assert!(p != q && (p - q).abs() < 0.1 * q, "published {p}, held out {q}");
}

#[test]
fn target_error_finds_the_smallest_light_count() {
    let loaded = sky();
    let base = Params { method: Method::MedianCut, ..Params::default() };
    let target = 0.03;
    let (n, (rig, _, metrics)) = lightrig::compare::smallest_rig_below(&loaded, &base, target, &|_| {}).unwrap();
    assert!(metrics.occlusion < target);
    assert_eq!(rig.lights.len(), n);
    let fewer = extract(&loaded, &Params { budget: Budget::Lights(n - 1), ..base }, &|_| {}).unwrap();
    assert!(Reference::new(&loaded.map).measure(&fewer).occlusion >= target, "{n} is the smallest");
}

#[test]
fn the_preview_of_a_lights_only_rig_approaches_the_reference() {
    let loaded = sky();
    let reference = lightrig::preview::render_reference(&lightrig::preview::PooledMap::new(&loaded.map), 48, 36);
    let error = |n| {
        let rig = extract(&loaded, &Params { method: Method::Kmeans, budget: Budget::Lights(n), ..Params::default() }, &|_| {}).unwrap();
        lightrig::preview::relative_error(&lightrig::preview::render_rig(&rig, 48, 36), &reference)
    };
    let (few, many) = (error(4), error(256));
    assert!(many < few && many < 0.03, "render error {few} at 4 lights, {many} at 256");
}

/// Whether `label` is written somewhere in `picture`, black on white, as crate::text draws it.
fn shows(picture: &image::RgbImage, label: &str) -> bool {
    let mut stamp = image::RgbImage::from_pixel(text::width(label) as u32, text::HEIGHT as u32, image::Rgb([255; 3]));
    text::draw(&mut stamp, 0, 0, label, [0; 3]);
    let (sw, sh) = stamp.dimensions();
    (0..=picture.height().saturating_sub(sh)).any(|y| {
        (0..=picture.width().saturating_sub(sw)).any(|x| stamp.enumerate_pixels().all(|(dx, dy, p)| picture.get_pixel(x + dx, y + dy) == p))
    })
}
