//! The converter end to end on maps with analytic answers and on every shared map.

mod common;

use common::*;
use glam::DVec3;
use lightrig::input::{load, EnvMap, LoadOptions};
use lightrig::pipeline::{extract, extract_with_texels, Budget, Params, Prepared};
use lightrig::rig::{Rig, RigLight};
use std::f64::consts::PI;

fn run(loaded: &lightrig::input::Loaded, budget: Budget) -> Rig {
    let params = Params { budget, ..Params::default() };
    extract(loaded, &params, &|_| {}).expect("extraction succeeds")
}

/// The seed's form: τ = μ (λ = 0), so that only what is brighter than the mean becomes lights.
fn seed(loaded: &lightrig::input::Loaded, budget: Budget) -> Rig {
    let params = Params { budget, lambda: 0.0, ..Params::default() };
    extract(loaded, &params, &|_| {}).expect("extraction succeeds")
}

fn light_dir(rig: &Rig, i: usize) -> DVec3 {
    DVec3::from_array(rig.lights[i].direction)
}

/// The lights pointing within `degrees` of `centre`.
fn lights_near(rig: &Rig, centre: DVec3, degrees: f64) -> Vec<&RigLight> {
    rig.lights.iter().filter(|l| degrees_between(DVec3::from_array(l.direction), centre) < degrees).collect()
}

/// Their direction weighted by irradiance in `channel`.
fn mean_direction(lights: &[&RigLight], channel: usize) -> DVec3 {
    lights.iter().fold(DVec3::ZERO, |a, l| a + DVec3::from_array(l.direction) * l.irradiance[channel])
}

#[test]
fn a_disk_sun_on_a_uniform_sky_becomes_one_accurate_light() {
    let centre = dir_az_el(30.0, 20.0);
    let radius_deg: f64 = 2.5;
    let (sun, sky) = (1000.0f32, 1.0f32);
    let loaded = loaded(sun_on_sky(1024, centre, radius_deg, sun, sky));
    let rig = seed(&loaded, Budget::Lights(1));
    assert_eq!(rig.lights.len(), 1);
    let light = &rig.lights[0];
    assert!(degrees_between(light_dir(&rig, 0), centre) < 0.1, "direction off by {}°", degrees_between(light_dir(&rig, 0), centre));

    let disk = 2.0 * PI * (1.0 - radius_deg.to_radians().cos());
    // The light also carries the sky inside the sun's texels: E = (L_sun + L_sky)·Ω on the disk.
    let expected_red = (sun + sky) as f64 * disk;
    assert!((light.irradiance[0] / expected_red - 1.0).abs() < 0.005, "E = {} vs {expected_red}", light.irradiance[0]);
    let diameter = 2.0 * radius_deg.to_radians();
    assert!((light.angular_diameter / diameter - 1.0).abs() < 0.10, "diameter {} vs {diameter}", light.angular_diameter);

    // The residual is the uniform sky: its DC term holds the sky outside the sun, and every
    // other band is small next to it.
    let c = &rig.residual.coefficients;
    let sky_dc = sky as f64 * (4.0 * PI).sqrt();
    assert!((c[0][0] / sky_dc - 1.0).abs() < 0.002, "L00 {} vs {sky_dc}", c[0][0]);
    for (i, ci) in c.iter().enumerate().skip(1) {
        assert!(ci[0].abs() < 0.002 * sky_dc, "coefficient {i} = {}", ci[0]);
    }
}

#[test]
fn more_lights_on_the_sun_keep_its_energy_and_direction() {
    let centre = dir_az_el(-70.0, 35.0);
    let loaded = loaded(sun_on_sky(512, centre, 4.0, 500.0, 0.5));
    let rig = seed(&loaded, Budget::Lights(16));
    assert_eq!(rig.lights.len(), 16);
    let total: f64 = rig.lights.iter().map(|l| l.irradiance[1]).sum();
    let mean = mean_direction(&rig.lights.iter().collect::<Vec<_>>(), 1);
    assert!(degrees_between(mean, centre) < 0.1);
    let disk = 2.0 * PI * (1.0 - 4f64.to_radians().cos());
    assert!((total / ((0.9 * 500.0 + 0.5) * disk) - 1.0).abs() < 0.01);
}

#[test]
fn a_sun_on_the_seam_is_one_component() {
    let centre = dir_az_el(180.0, 10.0); // the left/right edge of the image
    let loaded = loaded(sun_on_sky(512, centre, 3.0, 800.0, 1.0));
    let rig = seed(&loaded, Budget::Lights(1));
    assert_eq!(rig.parameters.as_ref().unwrap().components, 1);
    assert!(degrees_between(light_dir(&rig, 0), centre) < 0.1);
}

#[test]
fn a_light_over_the_pole_is_one_component() {
    for el in [88.5, -88.5] {
        let centre = dir_az_el(40.0, el);
        let loaded = loaded(sun_on_sky(512, centre, 3.0, 800.0, 1.0));
        let rig = seed(&loaded, Budget::Lights(1));
        assert_eq!(rig.parameters.as_ref().unwrap().components, 1, "elevation {el}");
        assert!(degrees_between(light_dir(&rig, 0), centre) < 0.1, "elevation {el}");
    }
}

#[test]
fn a_black_map_gives_no_lights_and_no_nan() {
    let loaded = loaded(EnvMap::new(64, 32, vec![[0.0; 3]; 64 * 32]));
    let rig = run(&loaded, Budget::Lights(64));
    assert!(rig.lights.is_empty());
    assert_eq!(rig.energy.map, [0.0; 3]);
    // serde_json writes a NaN as null: the only nulls allowed are the options not given.
    let json: serde_json::Value = serde_json::from_slice(&rig.to_json()).unwrap();
    fn nulls(v: &serde_json::Value, path: String, out: &mut Vec<String>) {
        match v {
            serde_json::Value::Null => out.push(path),
            serde_json::Value::Array(a) => a.iter().enumerate().for_each(|(i, x)| nulls(x, format!("{path}[{i}]"), out)),
            serde_json::Value::Object(o) => o.iter().for_each(|(k, x)| nulls(x, format!("{path}.{k}"), out)),
            _ => {}
        }
    }
    let mut found = Vec::new();
    nulls(&json, String::new(), &mut found);
    assert_eq!(found, vec![".parameters.epsilon".to_string()]);
    Rig::from_json(&rig.to_json()).expect("a black rig reads back");
}

#[test]
fn a_uniform_map_is_all_residual() {
    // σ = 0, so no texel is strictly above τ = μ: the whole map is the residual, whose SH is
    // exactly the constant (documented in README.md).
    let loaded = loaded(EnvMap::new(128, 64, vec![[2.0, 1.0, 0.5]; 128 * 64]));
    let rig = run(&loaded, Budget::Lights(64));
    assert!(rig.lights.is_empty());
    let summary = lightrig::report::summary(&rig, false);
    assert!(
        summary.contains("0 lights (64 requested)") && summary.contains("no texel is above τ: the whole map is the residual"),
        "{summary}"
    );
    let c = &rig.residual.coefficients;
    assert!((c[0][0] / (2.0 * (4.0 * PI).sqrt()) - 1.0).abs() < 1e-9);
    assert!((rig.residual.energy[0] / (2.0 * 4.0 * PI) - 1.0).abs() < 1e-9);
}

#[test]
fn the_budget_is_exact_or_capped_by_the_texels_above_tau() {
    let loaded = loaded(sun_on_sky(256, dir_az_el(10.0, 10.0), 6.0, 100.0, 1.0));
    let above = seed(&loaded, Budget::Lights(100_000)).lights.len();
    assert!(above > 40 && above < 400, "{above} texels above τ");
    for n in [1, 7, above] {
        assert_eq!(seed(&loaded, Budget::Lights(n)).lights.len(), n);
    }
}

#[test]
fn no_method_writes_a_light_that_gives_no_light() {
    // Three bright texels on black, two of them across the seam, at the default λ = −1 (τ < 0,
    // so black texels are above it): the rig has a light per bright texel at most, never one
    // of black texels, and every texel's energy.
    let (width, height) = (64, 32);
    let mut pixels = vec![[0.0f32; 3]; width * height];
    for (x, y) in [(0, 5), (width - 1, 5), (20, 20)] {
        pixels[y * width + x] = [900.0, 800.0, 700.0];
    }
    let loaded = loaded(EnvMap::new(width, height, pixels));
    for method in lightrig::methods::Method::ALL.into_iter().filter(|&m| m != lightrig::methods::Method::Importance) {
        let params = Params { budget: Budget::Lights(64), method, ..Params::default() };
        let rig = extract(&loaded, &params, &|_| {}).expect("extraction succeeds");
        let dark: Vec<&str> = rig.lights.iter().filter(|l| l.irradiance.iter().all(|&e| e <= 0.0)).map(|l| l.id.as_str()).collect();
        assert!(dark.is_empty() && (1..=3).contains(&rig.lights.len()), "{}: {} lights, dark {dark:?}", method.name(), rig.lights.len());
        assert_eq!(rig.energy.residual, [0.0; 3], "{}", method.name());
        for c in 0..3 {
            assert!((rig.energy.lights[c] / rig.energy.map[c] - 1.0).abs() < 1e-12, "{}", method.name());
        }
        let summary = lightrig::report::summary(&rig, false);
        assert!(summary.contains("(64 requested)") && summary.contains("fewer lights than requested"), "{summary}");
    }
}

#[test]
fn a_rig_of_one_light_reads_back_whatever_the_method() {
    // At the default λ = −1 the default's one light holds every texel: its solid angle is 4π, a
    // sum of texel patches that can round past the bound a rig file is read with.
    let loaded = load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    for method in lightrig::methods::Method::ALL {
        let params = Params { budget: Budget::Lights(1), method, ..Params::default() };
        let rig = extract(&loaded, &params, &|_| {}).expect("extraction succeeds");
        let read = Rig::from_json(&rig.to_json()).unwrap_or_else(|e| panic!("{}: {e}", method.name()));
        assert_eq!(read.lights.len(), 1, "{}", method.name());
        if method == lightrig::methods::Method::Sis {
            assert!((read.lights[0].solid_angle / (4.0 * PI) - 1.0).abs() < 1e-12, "{}", read.lights[0].solid_angle);
        }
    }
}

#[test]
fn epsilon_mode_bounds_each_light_solid_angle() {
    let loaded = loaded(sun_on_sky(512, dir_az_el(0.0, 30.0), 6.0, 100.0, 1.0));
    let eps = 2e-3;
    let rig = seed(&loaded, Budget::Epsilon(eps));
    assert!(rig.lights.len() > 4);
    assert!(rig.lights.iter().all(|l| l.solid_angle < eps));
}

#[test]
fn energy_is_conserved_on_every_shared_map() {
    for path in shared_maps() {
        let loaded = load(&path, &LoadOptions::default()).expect("shared maps load");
        for budget in [Budget::Lights(16), Budget::Lights(256), Budget::Epsilon(0.01)] {
            let rig = run(&loaded, budget);
            for c in 0..3 {
                let sum = rig.energy.lights[c] + rig.energy.residual[c];
                assert!((sum / rig.energy.map[c] - 1.0).abs() < 1e-6, "{}: channel {c}", path.display());
                // The residual's DC term carries its energy: E = √(4π)·L00.
                let from_sh = (4.0 * PI).sqrt() * rig.residual.coefficients[0][c];
                assert!((from_sh - rig.residual.energy[c]).abs() < 1e-9 * rig.energy.map[c]);
            }
            rig.validate().unwrap();
        }
    }
}

#[test]
fn by_default_every_texel_of_a_real_map_is_in_a_light() {
    // τ = μ − σ is below zero on real maps (σ ≫ μ): one component, the whole sphere, and no
    // residual an occluder could not block.
    let loaded = load(&shared_hdri("blender-data_sunrise.exr"), &LoadOptions::default()).unwrap();
    let rig = run(&loaded, Budget::Lights(64));
    assert_eq!(rig.lights.len(), 64);
    assert_eq!(rig.parameters.as_ref().unwrap().components, 1);
    assert_eq!(rig.lights.iter().map(|l| l.texels).sum::<usize>(), 1024 * 512);
    assert_eq!(rig.energy.residual, [0.0; 3]);
    for c in 0..3 {
        assert!((rig.energy.lights[c] / rig.energy.map[c] - 1.0).abs() < 1e-9);
    }
}

#[test]
fn by_default_a_disk_sun_gets_its_own_lights() {
    let centre = dir_az_el(30.0, 20.0);
    let (sun, sky) = (1000.0f32, 1.0f32);
    let loaded = loaded(sun_on_sky(1024, centre, 2.5, sun, sky));
    let rig = run(&loaded, Budget::Lights(16));
    assert_eq!(rig.lights.len(), 16);
    let disk = 2.0 * PI * (1.0 - 2.5f64.to_radians().cos());
    // The sun's lights point at it and carry it (with some sky around it); their size
    // is the sun's, not their cluster's, so the sun's shadow stays sharp.
    let on_sun = lights_near(&rig, centre, 4.0);
    assert!(!on_sun.is_empty());
    let e: f64 = on_sun.iter().map(|l| l.irradiance[0]).sum();
    let sun_e = sun as f64 * disk;
    assert!(e > sun_e && e < 1.25 * sun_e, "sun lights carry {e}, the sun {sun_e}");
    let mean = mean_direction(&on_sun, 0);
    assert!(degrees_between(mean, centre) < 0.2, "{}°", degrees_between(mean, centre));
    for l in &on_sun {
        // A light that holds the whole sun and some sky: the sky's share of its energy makes
        // the core a little wider than the disk (5.2° for this 5° sun).
        assert!(l.angular_diameter < 1.1 * 2.0 * 2.5f64.to_radians(), "{}° wide", l.angular_diameter.to_degrees());
        assert!(l.solid_angle > 10.0 * disk / on_sun.len() as f64, "the cluster is much wider than its core");
    }
}

#[test]
fn a_map_wider_than_the_working_width_is_clustered_in_blocks_and_summed_exactly() {
    // 2048 wide: clustered on 2×2 blocks, each light summed over its full-resolution texels.
    let centre = dir_az_el(-120.0, 40.0);
    let loaded = loaded(sun_on_sky(2048, centre, 1.0, 5000.0, 1.0));
    let rig = run(&loaded, Budget::Lights(32));
    assert_eq!(rig.lights.len(), 32);
    assert_eq!(rig.lights.iter().map(|l| l.texels).sum::<usize>(), 2048 * 1024);
    assert!(rig.lights.iter().all(|l| l.texels % 4 == 0), "whole blocks only");
    for c in 0..3 {
        assert!((rig.energy.lights[c] / rig.energy.map[c] - 1.0).abs() < 1e-9);
    }
    let mean = mean_direction(&lights_near(&rig, centre, 2.0), 0);
    assert!(degrees_between(mean, centre) < 0.1, "{}°", degrees_between(mean, centre));
}

#[test]
fn energies_match_the_shared_readme_and_negatives_are_reported() {
    // ../shared/hdri/README.md: Σ max(L, 0)·Ω per channel.
    let expected = [
        ("blender-data_sunrise.exr", [8.80, 8.90, 7.38]),
        ("blender-data_interior.exr", [14.3, 13.0, 11.9]),
        ("pmndrs-assets_sky.exr", [9.24, 9.89, 11.3]),
        ("pmndrs-assets_esplanade.exr", [12.6, 10.2, 8.78]),
    ];
    for (name, want) in expected {
        let loaded = load(&shared_hdri(name), &LoadOptions::default()).unwrap();
        let e = loaded.map.energy();
        for c in 0..3 {
            assert!((e[c] / want[c] - 1.0).abs() < 0.006, "{name}: {} vs {}", e[c], want[c]);
        }
        assert!(loaded.clamped.pixels > 0, "{name} has negative pixels");
        assert!(loaded.clamped.energy_fraction > 0.0);
    }
}

#[test]
fn output_is_identical_whatever_the_thread_count() {
    let loaded = load(&shared_hdri("blender-data_forest.exr"), &LoadOptions::default()).unwrap();
    let in_pool = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| run(&loaded, Budget::Lights(64)).to_json())
    };
    let one = in_pool(1);
    assert_eq!(one, in_pool(2));
    assert_eq!(one, in_pool(3));
}

#[test]
fn a_prepared_map_gives_every_rig_as_one_extraction_would() {
    // The seed method at 64 then 16 lights (the second reuses what the first made), then ε mode
    // and a baseline, which share only the threshold.
    let loaded = load(&shared_hdri("pmndrs-assets_sky.exr"), &LoadOptions::default()).unwrap();
    let stages = std::sync::Mutex::new(Vec::new());
    let log = |name: &str| stages.lock().unwrap().push(name.to_owned());
    let prepared = Prepared::new(&loaded, Params::default().lambda, &log).unwrap();
    for params in [
        Params { budget: Budget::Lights(64), ..Params::default() },
        Params { budget: Budget::Lights(16), ..Params::default() },
        Params { budget: Budget::Epsilon(0.05), ..Params::default() },
        Params { budget: Budget::Lights(16), method: lightrig::methods::Method::Kmeans, ..Params::default() },
    ] {
        let (shared, shared_texels) = prepared.extract_with_texels(&params, &log).unwrap();
        let (alone, alone_texels) = extract_with_texels(&loaded, &params, &|_| {}).unwrap();
        assert_eq!(shared.to_json(), alone.to_json(), "{params:?}");
        assert_eq!(shared_texels, alone_texels, "{params:?}");
    }
    // The components were found once, for all of the seed method's rigs.
    let stages = stages.into_inner().unwrap();
    assert_eq!(stages.iter().filter(|s| *s == "threshold").count(), 1, "{stages:?}");
    assert_eq!(stages.iter().filter(|s| *s == "components").count(), 1, "{stages:?}");
    assert_eq!(stages.iter().filter(|s| *s == "descent").count(), 2, "{stages:?}");
}

#[test]
fn above_the_descents_light_count_the_descent_is_skipped() {
    // Its O(N²) rounds gain nothing measurable there (crate::descent::MAX_LIGHTS).
    let loaded = load(&shared_hdri("pmndrs-assets_sky.exr"), &LoadOptions::default()).unwrap();
    let stages = std::sync::Mutex::new(Vec::new());
    let params = Params { budget: Budget::Lights(lightrig::descent::MAX_LIGHTS + 1), ..Params::default() };
    let (rig, _) = extract_with_texels(&loaded, &params, &|name: &str| stages.lock().unwrap().push(name.to_owned())).unwrap();
    let stages = stages.into_inner().unwrap();
    assert!(stages.contains(&"refine".to_owned()) && !stages.contains(&"descent".to_owned()), "{stages:?}");
    assert_eq!(rig.lights.len(), lightrig::descent::MAX_LIGHTS + 1);
    let lit: f64 = rig.lights.iter().map(|l| l.irradiance[1]).sum();
    assert!((lit / rig.energy.map[1] - 1.0).abs() < 1e-9, "every texel in a light, energy kept: {lit}");
}

#[test]
#[should_panic(expected = "prepared at λ")]
fn a_prepared_map_refuses_another_lambda() {
    let loaded = loaded(sun_on_sky(64, DVec3::Z, 5.0, 100.0, 1.0));
    let prepared = Prepared::new(&loaded, -1.0, &|_| {}).unwrap();
    let _ = prepared.extract_with_texels(&Params { lambda: 0.0, ..Params::default() }, &|_| {});
}
