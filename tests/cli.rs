//! The `lightrig` binary as users run it: exit codes, messages, files written or not.

mod common;

use common::shared_hdri;
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn lightrig(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightrig")).args(args).output().expect("the binary runs")
}

/// A path as a command-line argument.
fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The files a successful run says it wrote, in its order.
fn wrote(out: &Output) -> Vec<String> {
    assert!(out.status.success(), "{}", stderr(out));
    stderr(out).lines().filter_map(|l| l.strip_prefix("wrote ")).map(str::to_owned).collect()
}

#[test]
fn extract_writes_a_valid_rig_and_a_summary() {
    let dir = tempfile::tempdir().unwrap();
    let rig_path = dir.path().join("sunrise.rig.json");
    let map = shared_hdri("blender-data_sunrise.exr");
    let out = lightrig(&["extract", map.to_str().unwrap(), "-o", rig_path.to_str().unwrap(), "--lights", "32"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let rig = lightrig::rig::Rig::from_json(&std::fs::read(&rig_path).unwrap()).unwrap();
    assert_eq!(rig.lights.len(), 32);
    let summary = stderr(&out);
    assert!(summary.contains("1024x512 OpenEXR, lat-long;") && summary.contains("32 lights") && summary.contains("energy R"), "{summary}");
    assert!(summary.contains("sums agree"), "{summary}");
    // Nothing but the rig is left in the folder (no temporary files).
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn an_output_given_twice_is_written_and_reported_once() {
    let dir = tempfile::tempdir().unwrap();
    let (json, gltf) = (dir.path().join("a.json"), dir.path().join("a.gltf"));
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let out = lightrig(&["extract", path(&map), "-o", path(&json), "-o", path(&gltf), "-o", path(&json), "--lights", "4"]);
    assert_eq!(wrote(&out), [json.display().to_string(), gltf.display().to_string()]);
    let out = lightrig(&["export", path(&json), "-o", path(&gltf), "-o", path(&gltf)]);
    assert_eq!(wrote(&out).len(), 1, "{}", stderr(&out));
    // One file by two spellings, and a side file two outputs share by two spellings.
    let args = ["extract", path(&map), "--lights", "4", "--lambda", "0", "-o", "b.usda", "-o", "./b.usda", "-o", "./b.py", "-o", "b.inc"];
    let out = lightrig_in(dir.path(), &[&args[..], &["--pov-residual", "sky"]].concat(), b"");
    assert_eq!(wrote(&out), ["b.residual.exr", "b.usda", "./b.py", "b.inc"], "{}", stderr(&out));
    // Standard output by two names.
    let once = lightrig(&["-q", "export", path(&json), "-o", "-", "--format", "usda"]);
    let twice = lightrig(&["export", path(&json), "-o", "-", "-o", "/dev/stdout", "--format", "usda"]);
    assert!(once.stdout.starts_with(b"#usda 1.0\n") && twice.stdout == once.stdout, "{}", stderr(&twice));
    assert_eq!(wrote(&twice), ["standard output"]);
}

#[test]
fn every_file_written_is_reported_side_files_included() {
    // The residual's image goes with the USD and Blender files that name it: whoever copies
    // what the run says it wrote must get it too (once, though both name it).
    let dir = tempfile::tempdir().unwrap();
    let (usda, py, image) = (dir.path().join("a.usda"), dir.path().join("a.py"), dir.path().join("a.residual.exr"));
    let (map, rig) = (shared_hdri("pmndrs-assets_sky.exr"), dir.path().join("a.json"));
    let shown = |paths: &[&Path]| -> Vec<String> { paths.iter().map(|p| p.display().to_string()).collect() };
    let extracted =
        lightrig(&["extract", path(&map), "--lights", "4", "--lambda", "0", "-o", path(&usda), "-o", path(&py), "-o", path(&rig)]);
    assert_eq!(wrote(&extracted), shown(&[&image, &usda, &py, &rig]));
    std::fs::remove_file(&image).unwrap();
    assert_eq!(wrote(&lightrig(&["export", path(&rig), "-o", path(&py)])), shown(&[&image, &py]));
    assert!(image.is_file());
}

#[test]
fn an_edit_the_writers_do_not_read_is_pointed_out() {
    // An artist who dims a light by its radiance changes nothing the writers read: export says
    // which lights look edited so, and what to edit instead; a rig as written gets no such note.
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let rig_path = dir.path().join("rig.json");
    assert!(lightrig(&["-q", "extract", path(&map), "--lights", "8", "-o", path(&rig_path)]).status.success());
    let gltf = dir.path().join("rig.gltf");
    let exported = lightrig(&["export", path(&rig_path), "-o", path(&gltf)]);
    assert!(exported.status.success() && !stderr(&exported).contains("note:"), "{}", stderr(&exported));
    let written = std::fs::read(&gltf).unwrap();
    let mut rig: serde_json::Value = serde_json::from_slice(&std::fs::read(&rig_path).unwrap()).unwrap();
    for light in [2, 5] {
        rig["lights"][light]["radiance"][0] = serde_json::json!(0.5 * rig["lights"][light]["radiance"][0].as_f64().unwrap());
    }
    let edited = dir.path().join("edited.json");
    std::fs::write(&edited, serde_json::to_vec(&rig).unwrap()).unwrap();
    let out = lightrig(&["export", path(&edited), "-o", path(&gltf)]);
    let said = stderr(&out);
    let note = format!("lightrig: note: {}: light-002, light-005: radiance is not irradiance / solid_angle", edited.display());
    assert!(out.status.success() && said.contains(&note) && said.contains("edit irradiance to tint or dim it"), "{said}");
    assert_eq!(std::fs::read(&gltf).unwrap(), written, "the writers do not read radiance");
}

#[test]
fn a_light_added_by_hand_is_written_by_every_writer() {
    // An artist adds a rim light by its id, direction, irradiance and size alone.
    let dir = tempfile::tempdir().unwrap();
    let mut rig: serde_json::Value = serde_json::from_slice(&std::fs::read("samples/sunrise.rig.json").unwrap()).unwrap();
    let rim = serde_json::json!({"id": "rim", "direction": [0.0, 0.6, 0.8], "irradiance": [0.5, 0.5, 0.6], "angular_diameter": 0.1});
    rig["lights"].as_array_mut().unwrap().push(rim);
    let added = dir.path().join("edited.json");
    std::fs::write(&added, serde_json::to_vec(&rig).unwrap()).unwrap();
    let outputs = ["gltf", "usda", "inc", "py", "xml", "json"].map(|ext| dir.path().join(format!("added.{ext}")).display().to_string());
    let args: Vec<&str> = ["export", path(&added)].into_iter().chain(outputs.iter().flat_map(|o| ["-o", o.as_str()])).collect();
    let out = lightrig(&args);
    assert!(out.status.success() && !stderr(&out).contains("note:"), "{}", stderr(&out));
    let gltf: serde_json::Value = serde_json::from_slice(&std::fs::read(&outputs[0]).unwrap()).unwrap();
    let lights = gltf["extensions"]["KHR_lights_punctual"]["lights"].as_array().unwrap();
    let rim = lights.iter().find(|l| l["name"] == "rim").expect("the rim light in the glTF");
    // lux = 683 × E per channel: the colour times the intensity.
    for (c, e) in [0.5, 0.5, 0.6].into_iter().enumerate() {
        let lux = rim["color"][c].as_f64().unwrap() * rim["intensity"].as_f64().unwrap();
        assert!((lux - 683.0 * e).abs() < 1e-3 * 683.0 * e, "{rim}");
    }
    for other in &outputs[1..5] {
        assert!(std::fs::read_to_string(other).unwrap().contains("rim"), "{other} has no rim light");
    }
    // Written back, the rig has every field, as lightrig writes them.
    let written: serde_json::Value = serde_json::from_slice(&std::fs::read(&outputs[5]).unwrap()).unwrap();
    let rim = written["lights"].as_array().unwrap().last().unwrap();
    assert_eq!((rim["texels"].as_u64(), rim["component"].as_u64()), (Some(0), Some(0)));
    assert!((rim["solid_angle"].as_f64().unwrap() - 2.0 * std::f64::consts::PI * (1.0 - 0.05f64.cos())).abs() < 1e-15);
}

#[test]
fn a_rig_written_by_hand_needs_only_its_schema_frame_and_lights() {
    // A pipeline engineer types two lights, with no map behind them, for every tool at once.
    let dir = tempfile::tempdir().unwrap();
    let hand = dir.path().join("typed.json");
    let lights = serde_json::json!([
        {"id": "key", "direction": [0.0, 0.6, 0.8], "irradiance": [3.0, 2.5, 2.0], "angular_diameter": 0.02},
        {"id": "fill", "direction": [0.6, -0.8, 0.0], "irradiance": [0.5, 0.5, 0.625], "angular_diameter": 0.3}
    ]);
    let rig = serde_json::json!({"schema": "lightrig/1", "frame": "blender-z-up", "lights": lights});
    std::fs::write(&hand, serde_json::to_vec_pretty(&rig).unwrap()).unwrap();
    let outputs = ["gltf", "usda", "inc", "py", "xml", "json"].map(|ext| dir.path().join(format!("hand.{ext}")).display().to_string());
    let args: Vec<&str> = ["export", path(&hand)].into_iter().chain(outputs.iter().flat_map(|o| ["-o", o.as_str()])).collect();
    let out = lightrig(&args);
    assert_eq!(wrote(&out).len(), outputs.len(), "{}", stderr(&out));
    assert!(!stderr(&out).contains("note:"), "no residual, so none left out: {}", stderr(&out));
    let [gltf, usda, inc, _, xml, json] = outputs.each_ref().map(|o| std::fs::read_to_string(o).unwrap());

    // Written back: no residual, and the energy its lights hold; nothing said of a map.
    let written: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(written["energy"], serde_json::json!({"map": [3.5, 3.0, 2.625], "lights": [3.5, 3.0, 2.625], "residual": [0.0, 0.0, 0.0]}));
    assert_eq!(
        (written["residual"]["sh_order"].as_u64(), &written["residual"]["coefficients"]),
        (Some(0), &serde_json::json!([[0.0, 0.0, 0.0]]))
    );
    for absent in ["generator", "source", "parameters", "clamped"] {
        assert!(written.get(absent).is_none(), "{absent} in {json}");
    }
    let again = dir.path().join("again.json");
    assert!(lightrig(&["export", &outputs[5], "-o", path(&again)]).status.success());
    assert_eq!(std::fs::read_to_string(&again).unwrap(), json, "read and written again, the same file");

    // Each file names lightrig as its writer and no map.
    let gltf: serde_json::Value = serde_json::from_str(&gltf).unwrap();
    assert_eq!(gltf["asset"]["generator"], concat!("lightrig ", env!("CARGO_PKG_VERSION")));
    let lights = gltf["extensions"]["KHR_lights_punctual"]["lights"].as_array().unwrap();
    assert_eq!(lights.iter().map(|l| l["name"].as_str().unwrap()).collect::<Vec<_>>(), ["key", "fill"], "no fill lights: {gltf}");
    let provenance = &gltf["nodes"].as_array().unwrap().last().unwrap()["extras"]["lightrig"];
    assert!(provenance.get("source").is_none() && provenance["lights"] == 2, "{provenance}");
    assert!(!usda.contains("lightrig_source") && !usda.contains("lightrig_sha256") && usda.contains("string lightrig_schema"), "{usda}");
    assert!(!inc.contains("LightRig_Source") && inc.contains("key"), "{inc}");
    assert!(xml.contains(concat!("<!-- Light rig written by lightrig ", env!("CARGO_PKG_VERSION"), " -->")), "{xml}");

    let out = lightrig(&["info", path(&hand)]);
    let text = String::from_utf8(out.stdout).unwrap();
    for line in [
        "\nrig         lightrig/1, no generator named\n",
        "\nmap         none named (a rig written by hand): \"the map\" below is its lights and residual\n",
        "\nmethod      none named; residual SH order 0\n",
        "\nresidual    0.00% of the map's light\n",
        "\nlights      2 holding 100.00% of the map's light; the brightest:\n",
    ] {
        assert!(text.contains(line), "no {line:?} in\n{text}");
    }
    assert!(!text.contains("sha256") && !text.contains("clamped"), "{text}");
    let out = lightrig(&["info", path(&hand), "--map", "samples/sunrise.exr"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("against     samples/sunrise.exr (the rig names no map to check it against)\nerrors "), "{text}");

    // The frame says which way the directions point: it is never guessed.
    let mut frameless = rig.clone();
    frameless.as_object_mut().unwrap().remove("frame");
    std::fs::write(&hand, serde_json::to_vec(&frameless).unwrap()).unwrap();
    let gone = dir.path().join("frameless.gltf");
    let out = lightrig(&["export", path(&hand), "-o", path(&gone)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("invalid rig file: missing field `frame`") && !gone.exists(), "{}", stderr(&out));
}

#[test]
fn an_output_that_leaves_the_residual_out_says_so() {
    // Asked to (no fill lights, no POV-Ray residual, the Blender world kept), a file carries
    // the lights alone: the run says which, and how much of the map's light that leaves out.
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let outputs = ["-o", "n.gltf", "-o", "n.inc", "-o", "n.py", "-o", "n.usda", "-o", "n.json"];
    let options = ["--fill-lights", "0", "--pov-residual", "none", "--keep-world"];
    let notes = |args: &[&str]| -> Vec<String> {
        let out = lightrig_in(dir.path(), args, b"");
        assert!(out.status.success(), "{}", stderr(&out));
        stderr(&out).lines().filter(|l| l.contains("note:")).map(str::to_owned).collect()
    };
    let seed = notes(&[&["extract", path(&map), "--lights", "4", "--lambda", "0"][..], &outputs, &options].concat());
    let rig: serde_json::Value = serde_json::from_slice(&std::fs::read(dir.path().join("n.json")).unwrap()).unwrap();
    let share = |key: &str| (0..3).map(|c| [0.2126, 0.7152, 0.0722][c] * rig["energy"][key][c].as_f64().unwrap()).sum::<f64>();
    let percent = format!("{:.2}%", 100.0 * share("residual") / share("map"));
    let expected = [("n.gltf", "--fill-lights 0"), ("n.inc", "--pov-residual none"), ("n.py", "--keep-world")]
        .map(|(file, option)| format!("lightrig: note: {file} leaves out the residual, {percent} of the map's light ({option})"));
    assert_eq!(seed, expected);
    assert!(share("residual") > 0.1 * share("map"), "λ = 0 leaves a real residual: {percent}");
    assert_eq!(notes(&["export", "n.json", "-o", "n.gltf", "--fill-lights", "0"]), expected[..1]);
    assert!(notes(&["export", "n.json", "-o", "n.gltf", "-o", "n.inc", "-o", "n.py"]).is_empty(), "the residual is in each");
    let quiet = lightrig_in(dir.path(), &["-q", "export", "n.json", "-o", "n.gltf", "--fill-lights", "0"], b"");
    assert!(quiet.status.success() && quiet.stderr.is_empty());
    // The default rig has no residual to leave out.
    assert!(notes(&[&["extract", path(&map), "--lights", "4"][..], &outputs, &options].concat()).is_empty());
    // Batch mode says so for each map, after its table.
    let sunrise = shared_hdri("blender-data_sunrise.exr");
    std::fs::create_dir(dir.path().join("out")).unwrap();
    let batch = ["extract", path(&map), path(&sunrise), "--lights", "4", "--lambda", "0", "--out-dir", "out", "--formats", "gltf,inc,json"];
    let batch_notes = notes(&[&batch[..], &options].concat());
    // No .py among them, so --keep-world changes none: said once, before the work.
    assert_eq!(batch_notes[0], "lightrig: note: --keep-world changes none of the outputs: it is for .py files");
    let said: Vec<(&str, &str)> = batch_notes[1..]
        .iter()
        .map(|note| {
            let (file, rest) = note.strip_prefix("lightrig: note: ").unwrap().split_once(" leaves out the residual, ").unwrap();
            (file, rest.rsplit_once('(').unwrap().1)
        })
        .collect();
    let file = |name: &str| Path::new("out").join(name).display().to_string();
    let (gltf, inc) = (
        ["pmndrs-assets_sky.gltf", "blender-data_sunrise.gltf"].map(file),
        ["pmndrs-assets_sky.inc", "blender-data_sunrise.inc"].map(file),
    );
    assert_eq!(
        said,
        [
            (gltf[0].as_str(), "--fill-lights 0)"),
            (inc[0].as_str(), "--pov-residual none)"),
            (gltf[1].as_str(), "--fill-lights 0)"),
            (inc[1].as_str(), "--pov-residual none)")
        ]
    );
    assert!(batch_notes[1].contains(&percent), "the sky's share as extract alone gives it: {}", batch_notes[1]);
}

/// `lightrig args` run in a pseudo-terminal by util-linux's `script`: its exit status and what
/// the terminal shows (standard output and error both).
fn run_on_a_terminal(args: &[&str]) -> (std::process::ExitStatus, String) {
    let command = std::iter::once(env!("CARGO_BIN_EXE_lightrig")).chain(args.iter().copied()).collect::<Vec<_>>().join(" ");
    let out = Command::new("script").args(["-qec", &command, "/dev/null"]).output().expect("util-linux's script runs");
    (out.status, String::from_utf8_lossy(&out.stdout).into_owned())
}

/// What a successful `lightrig args` shows on a terminal.
fn on_a_terminal(args: &[&str]) -> String {
    let (status, shown) = run_on_a_terminal(args);
    assert!(status.success(), "{args:?}: {shown}");
    shown
}

#[test]
fn binary_output_is_not_written_to_a_terminal() {
    let sky = shared_hdri("pmndrs-assets_sky.exr");
    let (status, shown) = run_on_a_terminal(&["extract", path(&sky), "--lights", "4", "-o", "-", "--format", "glb"]);
    assert_eq!(status.code(), Some(1), "{shown}");
    assert!(shown.contains("-o -: glb is binary and standard output is a terminal") && !shown.contains("glTF"), "{shown:?}");
    // Named by its path, the terminal is a terminal still.
    for named in ["/dev/stdout", "/dev/tty"] {
        let (status, shown) = run_on_a_terminal(&["extract", path(&sky), "--lights", "4", "-o", named, "--format", "glb"]);
        let said = format!("-o {named}: glb is binary and {named} is a terminal");
        assert!(status.code() == Some(1) && shown.contains(&said) && !shown.contains("glTF"), "{shown:?}");
    }
    // Text formats are shown; piped, a .glb goes through.
    assert!(on_a_terminal(&["-q", "extract", path(&sky), "--lights", "4", "-o", "-", "--format", "gltf"]).contains("KHR_lights_punctual"));
    let piped = lightrig(&["-q", "extract", path(&sky), "--lights", "4", "-o", "-", "--format", "glb"]);
    assert!(piped.status.success() && piped.stdout.starts_with(b"glTF"), "{}", stderr(&piped));
}

#[test]
fn progress_is_drawn_on_a_terminal_and_nowhere_else() {
    let dir = tempfile::tempdir().unwrap();
    let (sky, sunrise) = (shared_hdri("pmndrs-assets_sky.exr"), shared_hdri("blender-data_sunrise.exr"));
    let single = on_a_terminal(&["extract", path(&sky), "--lights", "8", "-o", path(&dir.path().join("a.json"))]);
    assert!(single.contains("reading ") && single.contains("wrote "), "the stage, then the summary: {single:?}");
    let batch = on_a_terminal(&["extract", path(&sky), path(&sunrise), "--lights", "8", "--out-dir", path(dir.path())]);
    assert!(batch.contains("/2 maps") && batch.contains("2 maps, 2 converted, 0 failed"), "a bar of maps done: {batch:?}");
    let quiet = on_a_terminal(&["-q", "extract", path(&sky), path(&sunrise), "--lights", "8", "--out-dir", path(dir.path())]);
    assert!(quiet.is_empty(), "{quiet:?}");
    let piped = lightrig(&["extract", path(&sky), path(&sunrise), "--lights", "8", "--out-dir", path(dir.path())]);
    assert!(piped.status.success() && !stderr(&piped).contains("maps 0s") && !stderr(&piped).contains('\r'), "{}", stderr(&piped));
}

#[test]
fn quiet_prints_nothing_and_verbose_lists_lights() {
    let dir = tempfile::tempdir().unwrap();
    let rig_path = dir.path().join("r.json");
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let quiet = lightrig(&["-q", "extract", map.to_str().unwrap(), "-o", rig_path.to_str().unwrap()]);
    assert!(quiet.status.success() && quiet.stderr.is_empty() && quiet.stdout.is_empty());
    let verbose = lightrig(&["extract", "-v", map.to_str().unwrap(), "-o", rig_path.to_str().unwrap(), "--lights", "4"]);
    assert!(stderr(&verbose).contains("light-003"), "{}", stderr(&verbose));
    // Each stage with the time it started at.
    let threshold = stderr(&verbose).lines().find(|l| l.ends_with(" s  threshold")).map(str::to_owned);
    assert!(threshold.is_some_and(|l| l.starts_with("lightrig: ")), "{}", stderr(&verbose));
}

#[test]
fn the_same_input_gives_byte_identical_output() {
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("blender-data_interior.exr");
    let a = dir.path().join("a.json");
    let b = dir.path().join("b.json");
    for p in [&a, &b] {
        assert!(lightrig(&["-q", "extract", map.to_str().unwrap(), "-o", p.to_str().unwrap()]).status.success());
    }
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn a_map_in_other_primaries_says_it_was_converted_and_the_rig_records_it() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("aces.hdr");
    std::fs::write(&map, common::sunrise_hdr_with(common::ACESCG_PRIMARIES)).unwrap();
    let rig_path = dir.path().join("aces.json");
    let out = lightrig(&["extract", path(&map), "-o", path(&rig_path)]);
    assert!(stderr(&out).contains("converted from ACEScg (AP1) primaries to linear Rec. 709"), "{}", stderr(&out));
    let rig = lightrig::rig::Rig::from_json(&std::fs::read(&rig_path).unwrap()).unwrap();
    assert_eq!(rig.source.unwrap().primaries.as_deref(), Some("ACEScg (AP1)"));
    let info = lightrig(&["info", path(&map)]);
    assert!(
        String::from_utf8_lossy(&info.stdout).contains("primaries   ACEScg (AP1), converted to linear Rec. 709\n"),
        "{}",
        stderr(&info)
    );
    // A Rec. 709 map says nothing of primaries; --primaries overrides what the file says.
    let sunrise = shared_hdri("blender-data_sunrise.hdr");
    let info = |args: &[&str]| String::from_utf8_lossy(&lightrig(&[&["info"][..], args].concat()).stdout).into_owned();
    assert!(info(&[path(&sunrise)]).starts_with("file") && !info(&[path(&sunrise)]).contains("primaries"));
    assert!(!info(&[path(&map), "--primaries", "rec709"]).contains("primaries"));
    assert!(info(&[path(&sunrise), "--primaries", "rec2020"]).contains("primaries   Rec. 2020, converted"));
}

#[test]
fn info_describes_the_map() {
    let out = lightrig(&["info", shared_hdri("blender-data_studio.exr").to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in ["OpenEXR (1024x512, lat-long)", "energy", "R 3.85", "bright spots 39 above τ(λ = 0)", "azimuth"] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
    // The brightest spot is one of the studio's lamps, a few degrees above the horizon, not the
    // whole sphere that extract's λ = −1 makes one region.
    let brightest: Vec<f64> = text
        .lines()
        .find(|l| l.trim_start().starts_with("azimuth"))
        .unwrap()
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter_map(|w| w.parse().ok())
        .collect();
    let (elevation, solid_angle, share) = (brightest[1], brightest[4], brightest[5]);
    assert!((0.0..10.0).contains(&elevation) && solid_angle < 0.1 && share > 20.0, "{brightest:?} in\n{text}");
    let whole = lightrig(&["info", shared_hdri("blender-data_studio.exr").to_str().unwrap(), "--lambda", "-1", "--spots", "0"]);
    let whole = String::from_utf8(whole.stdout).unwrap();
    assert!(whole.contains("bright spots 1 above τ(λ = -1)") && !whole.contains("azimuth"), "{whole}");
    assert!(!text.contains("window"), "the studio's data window is its display window");
}

/// The rows of a light table (`extract -v`, `export -v`, `info` of a rig): (id, share in %).
fn light_rows(text: &str) -> Vec<(String, f64)> {
    let rows = text.lines().skip_while(|l| !l.starts_with("  id          azimuth")).skip(1);
    rows.map_while(|l| {
        let words: Vec<&str> = l.split_whitespace().collect();
        let share = words.last()?.strip_suffix('%')?.parse().ok()?;
        Some((words[0].to_owned(), share))
    })
    .collect()
}

#[test]
fn info_describes_a_rig_by_what_its_lights_hold_now() {
    // Handed a rig file, a pipeline engineer asks what is in it: the map it came from, how it
    // was made, and the share of the map's light its lights hold, counted from the lights, so
    // that a light deleted or dimmed since shows against what extract wrote.
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let rig_path = dir.path().join("rig.json");
    assert!(lightrig(&["-q", "extract", path(&map), "--lights", "8", "--lambda", "0", "-o", path(&rig_path)]).status.success());
    let info = |rig: &Path, extra: &[&str]| {
        let out = lightrig(&[&["info", path(rig)][..], extra].concat());
        assert!(out.status.success(), "{}", stderr(&out));
        String::from_utf8(out.stdout).unwrap()
    };
    let mut rig: serde_json::Value = serde_json::from_slice(&std::fs::read(&rig_path).unwrap()).unwrap();
    let y = |rgb: &serde_json::Value| -> f64 {
        [0.2126, 0.7152, 0.0722].iter().zip(rgb.as_array().unwrap()).map(|(w, c)| w * c.as_f64().unwrap()).sum()
    };
    let map_y = y(&rig["energy"]["map"]);
    let held = |rig: &serde_json::Value| 100.0 * rig["lights"].as_array().unwrap().iter().map(|l| y(&l["irradiance"])).sum::<f64>() / map_y;
    let (made, residual) = (held(&rig), 100.0 * y(&rig["residual"]["energy"]) / map_y);
    assert!(residual > 1.0 && made < 99.0, "λ = 0 leaves a residual: {residual}%");
    let text = info(&rig_path, &[]);
    for line in [
        "rig         lightrig/1, by lightrig ".to_owned(),
        format!("\nmap         {} (OpenEXR 512x256, lat-long)\n", map.display()),
        "\nmethod      sis, λ 0; residual SH order 2\n".to_owned(),
        format!("\nresidual    {residual:.2}% of the map's light\n"),
        format!("\nlights      8 (8 requested) holding {made:.2}% of the map's light; the brightest:\n"),
    ] {
        assert!(text.contains(&line), "no {line:?} in\n{text}");
    }
    let ids: Vec<String> = light_rows(&text).into_iter().map(|(id, _)| id).collect();
    assert_eq!(ids, ["light-000", "light-001", "light-002", "light-003", "light-004"], "{text}");
    assert!(!text.contains("edited"), "{text}");

    let lights = rig["lights"].as_array_mut().unwrap();
    lights.remove(0);
    lights[0]["irradiance"] =
        serde_json::json!(lights[0]["irradiance"].as_array().unwrap().iter().map(|c| 0.01 * c.as_f64().unwrap()).collect::<Vec<_>>());
    let edited = dir.path().join("edited.json");
    std::fs::write(&edited, serde_json::to_vec(&rig).unwrap()).unwrap();
    let text = info(&edited, &["--spots", "100"]);
    let now = format!(
        "\nlights      7 (8 requested) holding {:.2}% of the map's light ({made:.2}% when it was made); the brightest:\n",
        held(&rig)
    );
    assert!(text.contains(&now) && text.contains("\nedited      light-001: radiance is not irradiance / solid_angle"), "{text}");
    let rows = light_rows(&text);
    assert_eq!(rows.len(), 7, "{text}");
    assert!(rows.windows(2).all(|w| w[0].1 >= w[1].1) && rows.last().unwrap().0 == "light-001", "the dimmed light last: {rows:?}");
    assert!(!info(&edited, &["--spots", "0"]).contains("brightest"));

    // How to read a map does not apply to a rig: said, not ignored.
    let out = lightrig(&["info", path(&rig_path), "--layer", "DiffCol"]);
    assert!(!out.status.success() && stderr(&out).contains("rig.json: a rig file: --layer is for reading a map"), "{}", stderr(&out));
    let out = lightrig(&["info", path(&rig_path), "--max-pixels", "10"]);
    assert!(!out.status.success() && stderr(&out).contains("rig.json: a rig file: --max-pixels is for reading a map"), "{}", stderr(&out));
    // export -v lists every light as extract -v does.
    let out = lightrig(&["-v", "export", path(&edited), "-o", path(&dir.path().join("e.gltf"))]);
    assert_eq!(light_rows(&stderr(&out)).len(), 7, "{}", stderr(&out));
}

#[test]
fn info_measures_a_rig_against_its_map_as_compare_does() {
    // How good is the rig I have, edited or not? The errors compare reports for the same rig.
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let (rig_path, report) = (dir.path().join("rig.json"), dir.path().join("compare"));
    assert!(lightrig(&["-q", "extract", path(&map), "--lights", "8", "-o", path(&rig_path)]).status.success());
    assert!(lightrig(&["-q", "compare", path(&map), "--lights", "8", "--methods", "sis", "-o", path(&report)]).status.success());
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(report.join("report.json")).unwrap()).unwrap();
    let compared = &report["rows"][0]["metrics"];
    let measure = |rig: &Path, against: &Path| {
        let out = lightrig(&["info", path(rig), "--spots", "0", "--map", path(against)]);
        assert!(out.status.success(), "{}", stderr(&out));
        String::from_utf8(out.stdout).unwrap()
    };
    let errors = |text: &str| -> Vec<f64> {
        let line = text.lines().find(|l| l.starts_with("errors")).unwrap();
        line.split_whitespace().filter_map(|w| w.strip_suffix('%')?.parse().ok()).collect()
    };
    let text = measure(&rig_path, &map);
    let said = [
        format!("\nagainst     {} (the file the rig was made from)\n", map.display()),
        format!(
            "\nerrors      unshadowed {:.3}%  occlusion {:.3}%  preview render {:.2}%  (as compare measures them)\n",
            100.0 * compared["unshadowed"].as_f64().unwrap(),
            100.0 * compared["occlusion"].as_f64().unwrap(),
            100.0 * report["rows"][0]["render_error"].as_f64().unwrap()
        ),
        "\nkept        R 100.00%  G 100.00%  B 100.00% of the map's energy (lights + residual)\n".to_owned(),
    ];
    for line in said {
        assert!(text.contains(&line), "no {line:?} in\n{text}");
    }
    // The brightest light deleted: what is kept is counted from the lights left, and the
    // errors grow.
    let mut rig: serde_json::Value = serde_json::from_slice(&std::fs::read(&rig_path).unwrap()).unwrap();
    rig["lights"].as_array_mut().unwrap().remove(0);
    let kept = |c: usize| {
        let lights: f64 = rig["lights"].as_array().unwrap().iter().map(|l| l["irradiance"][c].as_f64().unwrap()).sum();
        100.0 * (lights + rig["residual"]["energy"][c].as_f64().unwrap()) / rig["energy"]["map"][c].as_f64().unwrap()
    };
    let edited = dir.path().join("edited.json");
    std::fs::write(&edited, serde_json::to_vec(&rig).unwrap()).unwrap();
    let text_edited = measure(&edited, &map);
    let kept_line = format!("\nkept        R {:.2}%  G {:.2}%  B {:.2}% of the map's energy", kept(0), kept(1), kept(2));
    assert!(kept(0) < 90.0 && text_edited.contains(&kept_line), "no {kept_line:?} in\n{text_edited}");
    let (before, after) = (errors(&text), errors(&text_edited));
    assert!(after.len() == 3 && (0..3).all(|k| after[k] > 2.0 * before[k]), "{before:?} → {after:?}");
    // And as a picture: the map's preview, the rig's and their error heatmap, which turns
    // yellow (10% of the reference's mean) where the deleted light's shadow is missing.
    let yellow = |rig: &Path| {
        let picture = dir.path().join("preview.png");
        let out = lightrig(&["info", path(rig), "--map", path(&map), "--preview", path(&picture)]);
        assert!(out.status.success() && stderr(&out).contains(&format!("wrote {}", picture.display())), "{}", stderr(&out));
        let picture = image::open(&picture).unwrap().to_rgb8();
        assert!(picture.width() > 3 * 3 * 96 && picture.height() > 3 * 72, "{:?}", picture.dimensions());
        picture.pixels().filter(|p| p.0 == [255, 255, 0]).count()
    };
    let (made, edited_yellow) = (yellow(&rig_path), yellow(&edited));
    assert!(edited_yellow > 20 * made.max(100), "{made} → {edited_yellow} yellow pixels");
    let refused = lightrig(&["info", path(&rig_path), "--map", path(&map), "--preview", path(&dir.path().join("p.jpg"))]);
    assert!(stderr(&refused).contains("--preview") && !dir.path().join("p.jpg").exists(), "{}", stderr(&refused));
    assert_eq!(lightrig(&["info", path(&rig_path), "--preview", "p.png"]).status.code(), Some(2), "--preview needs --map");
    // A probe is read as its rig says it was, without --projection again.
    let (probe, probe_rig) = (dir.path().join("probe.pfm"), dir.path().join("probe.json"));
    let pixels: Vec<[f32; 3]> = (0..64 * 64).map(|i| if (i % 64, i / 64) == (40, 20) { [500.0; 3] } else { [1.0; 3] }).collect();
    std::fs::write(&probe, lightrig::input::pfm::encode(64, 64, &pixels)).unwrap();
    assert!(lightrig(&["-q", "extract", path(&probe), "--projection", "angular", "--lights", "4", "-o", path(&probe_rig)])
        .status
        .success());
    assert!(measure(&probe_rig, &probe).contains("(the file the rig was made from)"));
    // Another map is measured, and said to be another.
    let other = shared_hdri("blender-data_studio.exr");
    assert!(measure(&rig_path, &other).contains("(not the file the rig was made from: its SHA-256 differs)"));
    // A map with no green and no blue keeps none of the rig's there: infinitely more, not 100%.
    let red = dir.path().join("red.pfm");
    std::fs::write(&red, lightrig::input::pfm::encode(64, 32, &vec![[1.0, 0.0, 0.0]; 64 * 32])).unwrap();
    let against_red = measure(&rig_path, &red);
    assert!(against_red.contains("%  G ∞ (the map has none)  B ∞ (the map has none) of the map's energy"), "{against_red}");
    let out = lightrig(&["info", path(&map), "--map", path(&map)]);
    assert!(!out.status.success() && stderr(&out).contains("a map: --map measures a rig file against its map"), "{}", stderr(&out));
    // The map is read as a map is, within --max-pixels; standard input holds one file.
    let out = lightrig(&["info", path(&rig_path), "--map", path(&map), "--max-pixels", "1000"]);
    assert!(!out.status.success() && stderr(&out).contains("pixels"), "{}", stderr(&out));
    let out = lightrig_in(dir.path(), &["info", "-", "--map", "-"], &std::fs::read(&rig_path).unwrap());
    assert!(!out.status.success() && stderr(&out).contains("standard input: the rig came on standard input"), "{}", stderr(&out));
    let out = lightrig_in(dir.path(), &["info", "-", "--map", path(&map), "--spots", "0"], &std::fs::read(&rig_path).unwrap());
    assert!(out.status.success() && String::from_utf8_lossy(&out.stdout).contains("(the file the rig was made from)"), "{}", stderr(&out));
}

#[test]
fn extract_measure_says_what_info_map_says_in_both_modes() {
    let dir = tempfile::tempdir().unwrap();
    let (sky, studio, rig) = (shared_hdri("pmndrs-assets_sky.exr"), shared_hdri("blender-data_studio.exr"), dir.path().join("sky.json"));
    let said = |text: &str| -> Vec<String> {
        text.lines().filter(|l| l.starts_with("errors") || l.starts_with("kept")).map(str::to_owned).collect()
    };
    let extracted = lightrig(&["extract", path(&sky), "--lights", "16", "--measure", "-o", path(&rig)]);
    assert!(extracted.status.success(), "{}", stderr(&extracted));
    let info = lightrig(&["info", path(&rig), "--map", path(&sky), "--spots", "0"]);
    let measured = said(&String::from_utf8(info.stdout).unwrap());
    assert_eq!(measured.len(), 2);
    assert_eq!(said(&stderr(&extracted)), measured);
    // Batch mode: the same three errors as columns of each map's row; none without --measure.
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let batch = lightrig(&["extract", path(&sky), path(&studio), "--lights", "16", "--measure", "--out-dir", path(&out)]);
    assert!(batch.status.success(), "{}", stderr(&batch));
    let table = stderr(&batch);
    let header = table.lines().find(|l| l.starts_with("map")).unwrap();
    assert!(header.contains("unshad.%   occl.%  render%"), "{table}");
    let errors: Vec<&str> = measured[0].split_whitespace().filter(|w| w.ends_with('%')).collect();
    let row = table.lines().find(|l| l.starts_with(&sky.display().to_string())).unwrap();
    assert!(row.split_whitespace().collect::<Vec<_>>().windows(3).any(|w| w == errors), "{errors:?} not in {row}");
    let plain = lightrig(&["extract", path(&sky), "--lights", "16", "--out-dir", path(&out)]);
    assert!(plain.status.success() && !stderr(&plain).contains("occl.%"), "{}", stderr(&plain));
}

#[test]
fn a_rig_given_for_a_map_or_a_map_for_a_rig_says_which_command_reads_it() {
    let dir = tempfile::tempdir().unwrap();
    let (rig, out) = (Path::new("samples/sunrise.rig.json"), dir.path().join("out.json"));
    let extracted = lightrig(&["extract", path(rig), "-o", path(&out)]);
    let said = "samples/sunrise.rig.json: JSON text, not a map: a rig file is written in a tool's format by `lightrig export`";
    assert!(!extracted.status.success() && stderr(&extracted).contains(said), "{}", stderr(&extracted));
    for (map, kind) in
        [(shared_hdri("blender-data_sunrise.exr"), "an OpenEXR"), (shared_hdri("blender-data_sunrise.hdr"), "a Radiance HDR")]
    {
        let exported = lightrig(&["export", path(&map), "-o", path(&dir.path().join("out.gltf"))]);
        let said = format!("{}: {kind} map, not a rig file: `lightrig extract` makes a rig of it", map.display());
        assert!(!exported.status.success() && stderr(&exported).contains(&said), "{}", stderr(&exported));
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "nothing written");
}

#[test]
fn a_file_a_writer_wrote_given_for_a_rig_or_a_map_says_which_file_to_give() {
    // Every format, as written by default and with the options that change a file's opening
    // (from a rig with a residual, so that each writes it).
    const OPTIONS: [&str; 11] = [
        "--lambda",
        "0",
        "--gltf-units",
        "unitless",
        "--usd-lights",
        "distant",
        "--usd-up-axis",
        "z",
        "--pov-residual",
        "sky",
        "--keep-world",
    ];
    let formats = [("gltf", "gltf"), ("glb", "glb"), ("usda", "usda"), ("inc", "povray"), ("py", "blender"), ("xml", "mitsuba")];
    let dir = tempfile::tempdir().unwrap();
    let mut written = Vec::new();
    for (variant, options) in [("default", &[][..]), ("options", &OPTIONS[..])] {
        let mut args = vec!["-q", "extract", "samples/sunrise.exr"];
        args.extend(options);
        let files: Vec<_> = formats.iter().map(|(ext, format)| (*format, dir.path().join(format!("{variant}.{ext}")))).collect();
        for (_, file) in &files {
            args.extend(["-o", path(file)]);
        }
        assert!(lightrig(&args).status.success());
        written.extend(files);
    }
    let files_before = std::fs::read_dir(dir.path()).unwrap().count();
    for (format, file) in &written {
        let again = dir.path().join("again.json");
        let as_rig = format!(
            "{}: a file in lightrig's {format} format (--format {format}), which it writes but does not read back: give the rig file it was written from",
            file.display()
        );
        let as_map = format!(
            "{}: a file in lightrig's {format} format (--format {format}), not a map: give the map it was written from",
            file.display()
        );
        for (command, said) in [
            (&["export", path(file), "-o", path(&again)][..], &as_rig),
            (&["info", path(file)], &as_rig),
            (&["extract", path(file), "-o", path(&again)], &as_map),
        ] {
            let out = lightrig(command);
            assert!(out.status.code() == Some(1) && stderr(&out).contains(said.as_str()), "{command:?}: {}", stderr(&out));
        }
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), files_before, "nothing written");
}

#[test]
fn a_gltf_or_usd_from_another_tool_or_json_without_a_schema_says_what_it_is() {
    // Scenes other tools wrote in formats lightrig writes: they begin as lightrig's files do (or,
    // minified, do not), name no lightrig, and have no rig file or map behind them. And an
    // attempt at a rig without its schema.
    let dir = tempfile::tempdir().unwrap();
    let minified = r#"{"asset":{"version":"2.0","generator":"Khronos glTF Blender I/O"},"scenes":[{"nodes":[]}]}"#;
    let pretty = "{\n  \"asset\": {\n    \"generator\": \"THREE.GLTFExporter\",\n    \"version\": \"2.0\"\n  }\n}\n";
    let mut glb = minified.as_bytes().to_vec();
    glb.resize(minified.len().next_multiple_of(4), b' ');
    let header = [b"glTF".to_vec(), 2u32.to_le_bytes().to_vec(), (20 + glb.len() as u32).to_le_bytes().to_vec()];
    let glb = [header.concat(), (glb.len() as u32).to_le_bytes().to_vec(), b"JSON".to_vec(), glb].concat();
    let usda = "#usda 1.0\n(\n    defaultPrim = \"World\"\n    upAxis = \"Z\"\n)\n\ndef Xform \"World\"\n{\n}\n";
    let again = dir.path().join("again.json");
    for (name, bytes, family) in [
        ("blender.gltf", minified.as_bytes(), "glTF"),
        ("three.gltf", pretty.as_bytes(), "glTF"),
        ("scene.glb", &glb, "glTF"),
        ("scene.usda", usda.as_bytes(), "USD"),
    ] {
        let file = dir.path().join(name);
        std::fs::write(&file, bytes).unwrap();
        let as_rig = format!(
            "{name}: a {family} file, not a rig file: lightrig writes {family} but reads rig files (extract -o NAME.json writes one"
        );
        let as_map = format!("{name}: a {family} file, not a map: lightrig reads OpenEXR, Radiance HDR and PFM maps");
        for (command, said) in [
            (&["export", path(&file), "-o", path(&again)][..], &as_rig),
            (&["info", path(&file)], &as_rig),
            (&["extract", path(&file), "-o", path(&again)], &as_map),
        ] {
            let out = lightrig(command);
            assert!(out.status.code() == Some(1) && stderr(&out).contains(said.as_str()), "{command:?}: {}", stderr(&out));
        }
    }
    let untagged = dir.path().join("untagged.json");
    std::fs::write(&untagged, r#"{"frame": "blender-z-up", "lights": []}"#).unwrap();
    let said = r#"untagged.json: not a rig file: no "schema" field (a rig file, even one written by hand, says "schema": "lightrig/1")"#;
    for command in [&["export", path(&untagged), "-o", path(&again)][..], &["info", path(&untagged)]] {
        let out = lightrig(command);
        assert!(out.status.code() == Some(1) && stderr(&out).contains(said), "{command:?}: {}", stderr(&out));
    }
    assert!(!again.exists(), "nothing written");
}

#[test]
fn a_cropped_exr_says_which_window_it_was_read_as() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("cropped.exr");
    std::fs::write(&map, common::cropped_exr(32, 16, (8, 4), &[[1.0, 0.5, 0.25]; 32 * 16])).unwrap();
    let said = "OpenEXR data window 32x16 at (8, 4) in a 64x32 display window, read as the data window alone, as Blender reads it";
    let info = lightrig(&["info", path(&map)]);
    assert!(String::from_utf8(info.stdout).unwrap().contains(&format!("\nwindow      {said}\n")));
    let note = format!("lightrig: note: {}: {said}\n", map.display());
    let extract = lightrig(&["extract", path(&map), "-o", path(&dir.path().join("r.json"))]);
    assert!(extract.status.success() && stderr(&extract).contains(&note), "{}", stderr(&extract));
    // A batch says it too, after its table, of the cropped map alone.
    let whole = dir.path().join("whole.exr");
    std::fs::write(&whole, common::cropped_exr(64, 32, (0, 0), &[[1.0, 0.5, 0.25]; 64 * 32])).unwrap();
    let batch = lightrig(&["extract", path(&map), path(&whole), "--out-dir", path(dir.path()), "--formats", "json"]);
    let said = stderr(&batch);
    assert!(batch.status.success() && said.ends_with(&note) && said.matches("note:").count() == 1, "{said}");
}

#[test]
fn a_radiance_exposure_and_colour_correction_are_said_and_not_applied() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("exposed.hdr");
    std::fs::write(&map, common::sunrise_hdr_with("EXPOSURE=4\nCOLORCORR= 2 1 0.5")).unwrap();
    let said = "Radiance EXPOSURE=4 (its pixels were multiplied by 4 when written), read as stored, as Blender reads it";
    let corrected = "Radiance COLORCORR=2 1 0.5 (its channels were multiplied by 2, 1 and 0.5 when written), read as stored, \
                     as Blender reads it";
    let info = String::from_utf8(lightrig(&["info", path(&map)]).stdout).unwrap();
    assert!(info.contains(&format!("\nexposure    {said}\ncolorcorr   {corrected}\n")), "{info}");
    let plain = String::from_utf8(lightrig(&["info", path(&shared_hdri("blender-data_sunrise.hdr"))]).stdout).unwrap();
    let energy = |info: &str| info.lines().find(|l| l.starts_with("energy")).map(str::to_owned);
    assert!(energy(&info).is_some() && energy(&info) == energy(&plain), "{info}\n{plain}");
    let extract = lightrig(&["extract", path(&map), "-o", path(&dir.path().join("r.json")), "--lights", "4"]);
    let note = format!("lightrig: note: {0}: {said}\nlightrig: note: {0}: {corrected}\n", map.display());
    assert!(extract.status.success() && stderr(&extract).contains(&note), "{}", stderr(&extract));
}

#[test]
fn a_pfm_scale_is_said_and_applied() {
    let dir = tempfile::tempdir().unwrap();
    let (one, doubled) = (dir.path().join("one.pfm"), dir.path().join("doubled.pfm"));
    let bytes = lightrig::input::pfm::encode(64, 32, &vec![[0.5, 1.0, 2.0]; 64 * 32]);
    std::fs::write(&one, &bytes).unwrap();
    std::fs::write(&doubled, [b"PF\n64 32\n2.0\n".as_slice(), &big_endian(&bytes["PF\n64 32\n-1.0\n".len()..])].concat()).unwrap();
    let said = "PFM scale 2: its samples multiplied by 2, as pbrt and Mitsuba read them";
    let info = String::from_utf8(lightrig(&["info", path(&doubled)]).stdout).unwrap();
    assert!(info.contains(&format!("\nscale       {said}\n")), "{info}");
    let energy = |info: &str| info.lines().find(|l| l.starts_with("energy")).unwrap().to_owned();
    let plain = String::from_utf8(lightrig(&["info", path(&one)]).stdout).unwrap();
    assert!(!plain.contains("scale"), "{plain}");
    // Σ L·Ω of a uniform map is 4π L: 2π, 4π, 8π, and twice that scaled.
    assert!(energy(&plain).contains("R 6.2832  G 12.5664  B 25.1327"), "{plain}");
    assert!(energy(&info).contains("R 12.5664  G 25.1327  B 50.2655"), "{info}");
    let extract = lightrig(&["extract", path(&doubled), "-o", path(&dir.path().join("r.json")), "--lights", "4"]);
    let note = format!("lightrig: note: {}: {said}\n", doubled.display());
    assert!(extract.status.success() && stderr(&extract).contains(&note), "{}", stderr(&extract));
}

/// Little-endian 32-bit floats byte-swapped.
fn big_endian(samples: &[u8]) -> Vec<u8> {
    samples.chunks_exact(4).flat_map(|f| f.iter().rev().copied()).collect()
}

/// A writer option given for no output that reads it is said to change nothing, once and
/// before the work, naming the files it is for; one an output reads is not mentioned.
#[test]
fn a_writer_option_no_output_reads_is_said_to_change_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let gltf = dir.path().join("rig.gltf");
    let rig = "samples/sunrise.rig.json";
    let note = "lightrig: note: --pov-area-lights changes none of the outputs: it is for .inc files\n";
    let out = lightrig(&["export", rig, "-o", path(&gltf), "--pov-area-lights", "--fill-lights", "4"]);
    assert!(out.status.success() && stderr(&out).starts_with(note) && stderr(&out).matches("note:").count() == 1, "{}", stderr(&out));
    let out = lightrig(&["export", rig, "-o", path(&gltf), "-o", path(&dir.path().join("rig.inc")), "--pov-area-lights"]);
    assert!(out.status.success() && !stderr(&out).contains("note:"), "{}", stderr(&out));
    let out = lightrig(&["-q", "export", rig, "-o", path(&gltf), "--pov-area-lights"]);
    assert!(out.status.success() && out.stderr.is_empty(), "{}", stderr(&out));
    // Batch mode says it once, not once a map; extract alone, before its summary.
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let batch = ["extract", path(&map), "samples/sunrise.exr", "--lights", "4", "--out-dir", path(dir.path()), "--keep-world"];
    let out = lightrig(&batch);
    let note = "lightrig: note: --keep-world changes none of the outputs: it is for .py files\n";
    assert!(out.status.success() && stderr(&out).matches(note).count() == 1, "{}", stderr(&out));
    let out = lightrig(&["extract", path(&map), "--lights", "4", "-o", path(&gltf), "--keep-world"]);
    assert!(out.status.success() && stderr(&out).starts_with(note), "{}", stderr(&out));
}

/// Every example the help gives runs as written, in a folder holding the sample map where it
/// says samples/sunrise.exr (and copies of it for day.exr and night.exr), and writes what it
/// names: the top level's in their order (each needs what the one before wrote), then each
/// subcommand's.
#[test]
fn every_example_in_the_help_runs_and_writes_what_it_names() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("samples")).unwrap();
    for copy in ["samples/sunrise.exr", "day.exr", "night.exr"] {
        std::fs::copy("samples/sunrise.exr", dir.path().join(copy)).unwrap();
    }
    let help = |args: &[&str]| String::from_utf8(lightrig(args).stdout).unwrap();
    let top = help(&["--help"]);
    let (_, listed) = top.split_once("\nExamples:\n").expect("lightrig --help ends with examples");
    let mut examples: Vec<String> = listed.lines().map(|l| l.trim().to_owned()).collect();
    for command in ["extract", "export", "compare", "info", "completions"] {
        let line = help(&[command, "--help"]).lines().find_map(|l| l.strip_prefix("Example: ").map(str::to_owned));
        examples.push(line.unwrap_or_else(|| panic!("{command} --help gives an example")));
    }
    assert_eq!(examples.len(), 10, "{examples:?}");
    for example in &examples {
        let words: Vec<&str> = example.split_whitespace().collect();
        assert_eq!(words[0], "lightrig", "{example}");
        // A shell's redirection (completions > FILE) is the shell's: the script must be printed.
        let args = &words[1..words.iter().position(|&w| w == ">").unwrap_or(words.len())];
        let out = lightrig_in(dir.path(), args, b"");
        assert!(out.status.success(), "{example}: {}", stderr(&out));
        assert!(args.len() == words.len() - 1 || !out.stdout.is_empty(), "{example} prints what it redirects");
        let named = args.windows(2).filter(|w| ["-o", "--overlay", "--out-dir"].contains(&w[0])).map(|w| w[1]);
        for path in named {
            assert!(dir.path().join(path).exists(), "{example} writes {path}");
        }
    }
    assert!(dir.path().join("rigs/night.gltf").is_file() && dir.path().join("compare/report.md").is_file());
}

/// ε and λ are the sis method's: given for a run without it, either is a usage error before any
/// map is read (x.exr does not exist), said once for a batch, not once a map.
#[test]
fn the_sis_methods_own_options_are_refused_for_the_other_methods() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    for (args, said) in [
        (
            vec!["extract", "x.exr", "-o", "y.json", "--method", "kmeans", "--epsilon", "0.1"],
            "--epsilon is for the sis method, not kmeans: ",
        ),
        (
            vec!["extract", "x.exr", "z.exr", "--out-dir", path(&out_dir), "--method", "median-cut", "--lambda", "0"],
            "--lambda is for the sis method, not median-cut: ",
        ),
        (
            vec!["compare", "x.exr", "--methods", "kmeans,importance", "--lambda", "0", "-o", path(&out_dir)],
            "--lambda is for the sis method, not kmeans, importance: ",
        ),
    ] {
        let out = lightrig(&args);
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {message}");
        assert!(message.starts_with(&format!("error: {said}")) && message.matches("error").count() == 1, "{args:?}: {message}");
        assert!(message.contains(&format!("Usage: lightrig {} [OPTIONS]", args[0])) && !message.contains("x.exr"), "{args:?}: {message}");
    }
    assert!(!out_dir.exists());
    // The default λ given, or sis among compare's methods, is no conflict; the summary and info
    // of a published method's rig name no τ, which it did not use.
    let rig = dir.path().join("k.json");
    let out = lightrig(&["extract", "samples/sunrise.exr", "--method", "kmeans", "--lambda", "-1", "--lights", "4", "-o", path(&rig)]);
    assert!(
        out.status.success() && stderr(&out).starts_with("samples/sunrise.exr: 1024x512 OpenEXR, lat-long; kmeans over the whole map\n"),
        "{}",
        stderr(&out)
    );
    let info = lightrig(&["info", path(&rig)]);
    assert!(
        String::from_utf8_lossy(&info.stdout).contains("\nmethod      kmeans; residual SH order 2\n"),
        "{}",
        String::from_utf8_lossy(&info.stdout)
    );
    // Importance sampling's colours are estimates: the summary says so rather than that the
    // channels' sums agree to a few percent.
    let out = lightrig(&["extract", "samples/sunrise.exr", "--method", "importance", "--lights", "4", "-o", path(&rig)]);
    assert!(
        out.status.success() && stderr(&out).contains("(luminance exact; colours are Monte Carlo estimates, within "),
        "{}",
        stderr(&out)
    );
    let out = lightrig(&[
        "-q",
        "compare",
        "samples/sunrise.exr",
        "--methods",
        "kmeans,sis",
        "--lambda",
        "0",
        "--lights",
        "2",
        "-o",
        path(&out_dir),
    ]);
    assert!(out.status.success() && out_dir.join("report.json").exists(), "{}", stderr(&out));
}

/// An output named for no format lightrig writes is the command's mistake, not a map's: a usage
/// error (exit 2, clap's usage line) before any file is read (x.exr and x.json do not exist;
/// info reads its rig but not the map), and nothing is written.
#[test]
fn outputs_named_for_no_format_are_usage_errors_before_any_file_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let rig = std::fs::canonicalize("samples/sunrise.rig.json").unwrap();
    for (args, said) in [
        (vec!["extract", "x.exr", "-o", "y.xyz"], "y.xyz: cannot tell the format from the extension; use --format (rig, gltf,"),
        (vec!["extract", "x.exr", "-o", "y.pov"], "y.pov: lightrig writes POV-Ray include files: name it .inc"),
        (vec!["extract", "x.exr", "-o", "y.png"], "y.png: a PNG of a rig is the rig drawn on its map"),
        (vec!["extract", "x.exr", "-o", "y", "--format", "maya"], "invalid value 'maya' for '--format <F>': not a format lightrig writes (rig, gltf,"),
        (vec!["export", "x.json", "-o", "y", "--format", "inc"], "invalid value 'inc' for '--format <F>': not a format lightrig writes (rig, gltf, glb, usda, povray, blender, mitsuba); .inc is povray's extension: --format povray"),
        (vec!["extract", "x.exr", "-o", "y", "--format", "JSON"], "invalid value 'JSON' for '--format <F>': not a format lightrig writes (rig, gltf, glb, usda, povray, blender, mitsuba); .json is rig's extension: --format rig"),
        (vec!["extract", "x.exr", "-o", "y.json", "--format", "usda"], "-o y.json: its extension says rig and --format says usda"),
        (vec!["extract", "x.exr", "-o", "y.json", "--overlay", "y.jpg"], "--overlay y.jpg: the picture is a PNG (FILE.png)"),
        (vec!["extract", "x.exr", "-o", "y.json", "--overlay", "-"], "--overlay -: the picture is written to a file (FILE.png)"),
        (vec!["export", "x.json", "-o", "y.blend"], "y.blend: lightrig writes a Blender script: name it .py"),
        (vec!["info", path(&rig), "--map", "x.exr", "--preview", "p.jpg"], "--preview p.jpg: the picture is a PNG (FILE.png)"),
    ] {
        let out = lightrig_in(dir.path(), &args, b"");
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {message}");
        assert!(message.starts_with(&format!("error: {said}")) && message.matches("error").count() == 1, "{args:?}: {message}");
        // clap's own for a value (--format's) names the option where lightrig's give the usage.
        let usage = format!("Usage: lightrig {} [OPTIONS]", args[0]);
        assert!(said.starts_with("invalid value '") || message.contains(&usage), "{args:?}: {message}");
        assert!(message.ends_with("For more information, try '--help'.\n"), "{args:?}: {message}");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "{args:?}: nothing written");
    }
    // A format's name is taken in any case, as --formats takes extensions.
    let out = lightrig_in(dir.path(), &["-q", "export", path(&rig), "-o", "y", "--format", "GLTF"], b"");
    assert!(
        out.status.success() && std::fs::read_to_string(dir.path().join("y")).unwrap().contains("KHR_lights_punctual"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_usage_exits_2() {
    assert_eq!(lightrig(&["extract"]).status.code(), Some(2));
    assert_eq!(lightrig(&["extract", "x.exr", "-o", "y.json", "--lights", "0"]).status.code(), Some(2));
    assert_eq!(lightrig(&["extract", "x.exr", "-o", "y.json", "--lights", "3", "--epsilon", "0.1"]).status.code(), Some(2));
    assert_eq!(lightrig(&["frobnicate"]).status.code(), Some(2));
    // Numbers out of range are usage errors that name their option, found before the map is
    // read (x.exr does not exist), not a bad map, and not a NaN written into a scene.
    let extract = |option: &str, value: &str| lightrig(&["extract", "x.exr", "-o", "y.usda", option, value]);
    for (option, value) in [
        ("--target-error", "0"),
        ("--target-error", "-0.02"),
        ("--target-error", "3"),
        ("--target-error", "100%"),
        ("--target-error", "%"),
        ("--epsilon", "-1"),
        ("--epsilon", "0"),
        ("--lambda", "nan"),
        ("--lambda", "inf"),
        ("--distance", "0"),
        ("--distance", "-5"),
        ("--distance", "NaN"),
        ("--distance", "1e300"),
        ("--distance", "1e-40"),
        ("--fill-lights", "4097"),
        ("--fill-lights", "-1"),
        ("--residual-width", "2"),
        ("--residual-width", "65"),
        ("--residual-width", "4098"),
        ("--residual-width", "-64"),
        ("--lights", "30001"),
    ] {
        let out = extract(option, value);
        assert_eq!(out.status.code(), Some(2), "{option} {value}: {}", stderr(&out));
        assert!(stderr(&out).contains(&format!("'{value}' for '{option}")), "{option} {value}: {}", stderr(&out));
    }
    let out = lightrig(&["extract", "x.exr", "y.exr", "--out-dir", "d", "--jobs", "0"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    // Where the outputs go is asked for as one of the two ways to say it, and several maps with
    // -o are told of the other, before a map is read.
    let out = lightrig(&["extract", "x.exr", "y.exr"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("<--output <OUT>|--out-dir <DIR>>"), "{}", stderr(&out));
    let out = lightrig(&["extract", "x.exr", "y.exr", "-o", "y.json"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).starts_with("error: several maps need --out-dir DIR"), "{}", stderr(&out));
    assert!(stderr(&out).contains("Usage: lightrig extract"), "{}", stderr(&out));
    // Two maps of one name, whose outputs in DIR would be the same files, likewise.
    for maps in [["x.exr", "x.exr"], ["x.exr", "y/x.hdr"]] {
        let out = lightrig(&["extract", maps[0], maps[1], "--out-dir", "d"]);
        assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        let said = format!("error: {} and {} would write the same files in d: batch mode names each map's", maps[0], maps[1]);
        assert!(stderr(&out).starts_with(&said), "{}", stderr(&out));
    }
    // A negative number is read as the option's value, refused as a bad one if it is, never as
    // an unexpected argument (with clap's tip to write "-- -1", which would make it a map).
    use clap::CommandFactory;
    let cli = lightrig::cli::Cli::command();
    for command in ["extract", "export", "compare", "info"] {
        // The options that take numbers, by their value names.
        let number = |name: &clap::builder::Str| ["N", "N,...", "K", "L", "E", "X", "D", "W", "S", "MIB"].contains(&name.as_str());
        let numbers = cli
            .find_subcommand(command)
            .unwrap()
            .get_arguments()
            .filter(|a| a.get_long().is_some() && a.get_value_names().is_some_and(|names| names.iter().all(number)));
        for option in numbers.map(|a| format!("--{}", a.get_long().unwrap())) {
            let out = lightrig(&[command, "x.exr", "y.exr", "-o", "y.json", &option, "-1"]);
            assert!(!stderr(&out).contains("unexpected argument '-1'"), "{command} {option} -1: {}", stderr(&out));
        }
    }
    // --formats takes extensions, and answers a writer's name with its extension.
    for (formats, hint) in
        [("json,rig", "; rig files end in .json: --formats json"), ("POVRAY", "; povray files end in .inc"), ("gltf,foo", ")\n")]
    {
        let out = lightrig(&["extract", "x.exr", "y.exr", "--out-dir", "d", "--formats", formats]);
        assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        let message = stderr(&out);
        assert!(
            message.contains("not an extension batch mode writes (json, gltf, glb, usda, inc, py, xml, png)") && message.contains(hint),
            "{message}"
        );
    }
    // --format names one output's format, which in batch mode would write glTF into NAME.json.
    let out = lightrig(&["extract", "x.exr", "y.exr", "--out-dir", "d", "--format", "gltf"]);
    assert!(
        out.status.code() == Some(2) && stderr(&out).contains("'--out-dir <DIR>' cannot be used with '--format <F>'"),
        "{}",
        stderr(&out)
    );
    // Batch mode's options without batch mode would be ignored: refused instead.
    for (option, value) in [("--formats", "gltf"), ("--jobs", "2"), ("--max-memory", "100")] {
        let out = extract(option, value);
        assert_eq!(out.status.code(), Some(2), "{option}: {}", stderr(&out));
        let message = stderr(&out);
        assert!(
            message.contains(&format!("'{option} ")) && message.contains("cannot be used with") && message.contains("'--output"),
            "{message}"
        );
    }
    for lights in ["0,4", "16,1000000", "16,,64"] {
        let out = lightrig(&["compare", "x.exr", "--lights", lights, "-o", "d"]);
        assert_eq!(out.status.code(), Some(2), "--lights {lights}: {}", stderr(&out));
        assert!(stderr(&out).contains("for '--lights"), "{}", stderr(&out));
    }
}

#[test]
fn bad_input_exits_1_names_the_file_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let rig_path = dir.path().join("out.json");
    let broken = dir.path().join("broken.exr");
    let bytes = std::fs::read(shared_hdri("blender-data_studio.exr")).unwrap();
    std::fs::write(&broken, &bytes[..bytes.len() / 2]).unwrap();
    let missing = dir.path().join("missing.exr");
    for input in [&broken, &missing] {
        let out = lightrig(&["extract", input.to_str().unwrap(), "-o", rig_path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
        let message = stderr(&out);
        assert!(message.contains(input.file_name().unwrap().to_str().unwrap()), "{message}");
        assert_eq!(message.lines().count(), 1, "one line: {message}");
        assert!(!message.contains("panicked"));
        assert!(!rig_path.exists());
    }
    // A folder given for a map or a rig is said to be one, not "Is a directory (os error 21)".
    for args in [
        vec!["extract", path(dir.path()), "-o", path(&rig_path)],
        vec!["export", path(dir.path()), "-o", "x.usda"],
        vec!["info", path(dir.path())],
    ] {
        let (out, command) = (lightrig(&args), args[0]);
        let message = stderr(&out);
        assert!(out.status.code() == Some(1) && message.ends_with(": is a folder, not a file\n"), "{command}: {message}");
    }
}

/// Batch mode makes its folder, parents too, as compare does, but only once a map's files are
/// written: a batch whose every map fails leaves nothing, and a folder under a file is refused
/// before any map is read.
#[test]
fn batch_mode_makes_its_folder_once_a_map_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let (map, broken) = (dir.path().join("grey.pfm"), dir.path().join("broken.pfm"));
    std::fs::write(&map, lightrig::input::pfm::encode(64, 32, &vec![[0.5, 0.5, 0.5]; 64 * 32])).unwrap();
    std::fs::write(&broken, b"PF\n64 32\n-1.0\n").unwrap();
    let out_dir = dir.path().join("made/for/it");
    let batch = lightrig(&["extract", path(&map), path(&broken), "--out-dir", path(&out_dir), "--formats", "json,png"]);
    assert_eq!(batch.status.code(), Some(1), "{}", stderr(&batch));
    let mut made: Vec<_> = std::fs::read_dir(&out_dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    made.sort();
    assert_eq!(made, ["grey.json", "grey.png"]);
    let nowhere = dir.path().join("nowhere");
    let failed = lightrig(&["extract", path(&broken), path(&broken.with_file_name("missing.pfm")), "--out-dir", path(&nowhere)]);
    assert!(failed.status.code() == Some(1) && stderr(&failed).contains("2 of 2 maps failed"), "{}", stderr(&failed));
    assert!(!nowhere.exists());
    let under_a_file = map.join("out");
    let refused = lightrig(&["-v", "extract", path(&map), path(&broken), "--out-dir", path(&under_a_file)]);
    let said = stderr(&refused);
    assert!(refused.status.code() == Some(1) && said.contains("grey.pfm: is a file, not a folder for the maps' outputs"), "{said}");
    assert!(!said.contains("reading") && !said.contains("FAILED"), "refused before the work: {said}");
}

/// A map's name is bytes on Unix: batch mode names its outputs with those bytes, so that maps
/// whose names differ only in bytes that are not UTF-8 neither clash nor lose their names.
#[test]
fn batch_mode_names_outputs_with_the_maps_own_bytes() {
    use std::os::unix::ffi::OsStrExt;
    let dir = tempfile::tempdir().unwrap();
    let named = |bytes: &[u8]| dir.path().join(std::ffi::OsStr::from_bytes(bytes));
    let maps = [named(b"\xff.pfm"), named(b"\xfe.pfm")];
    for map in &maps {
        std::fs::write(map, lightrig::input::pfm::encode(64, 32, &vec![[0.5, 0.5, 0.5]; 64 * 32])).unwrap();
    }
    let out_dir = dir.path().join("out");
    let batch = Command::new(env!("CARGO_BIN_EXE_lightrig")).arg("extract").args(&maps).arg("--out-dir").arg(&out_dir).output().unwrap();
    assert!(batch.status.success(), "{}", stderr(&batch));
    let mut made: Vec<_> = std::fs::read_dir(&out_dir).unwrap().map(|e| e.unwrap().file_name().as_bytes().to_vec()).collect();
    made.sort();
    assert_eq!(made, [b"\xfe.json".to_vec(), b"\xff.json".to_vec()]);
}

#[test]
fn an_unwritable_output_is_an_error_and_an_old_file_survives() {
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let nowhere = dir.path().join("no/such/folder/rig.json");
    let out = lightrig(&["-v", "extract", map.to_str().unwrap(), "-o", nowhere.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("does not exist"), "{}", stderr(&out));
    assert!(!stderr(&out).contains("reading"), "refused before the work: {}", stderr(&out));
    let file = dir.path().join("a-file");
    std::fs::write(&file, b"mine").unwrap();
    // A report folder that is a file, or would be made under one, is refused before the work
    // (under one, it was "Not a directory" once the comparison had run).
    for report in [file.clone(), file.join("report")] {
        let out = lightrig(&["-v", "compare", path(&map), "--lights", "4", "-o", path(&report)]);
        assert_eq!(out.status.code(), Some(1));
        assert!(stderr(&out).contains("a-file: is a file, not a folder for the report"), "{}", stderr(&out));
        assert!(!stderr(&out).contains("reading"), "refused before the work: {}", stderr(&out));
    }
    assert_eq!(std::fs::read(&file).unwrap(), b"mine");

    // A failed run leaves the previous rig in place, untouched.
    let rig_path = dir.path().join("rig.json");
    std::fs::write(&rig_path, b"old").unwrap();
    let broken = dir.path().join("broken.hdr");
    std::fs::write(&broken, b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 8\n\x02\x02").unwrap();
    let out = lightrig(&["extract", broken.to_str().unwrap(), "-o", rig_path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(std::fs::read(&rig_path).unwrap(), b"old");
}

#[test]
fn no_output_writes_over_an_input() {
    // A slip of -o (the map's name for the rig's), a link to the map, a residual image named
    // like the map it came from, a rig exported over itself, a batch writing over another of
    // its maps: each is refused before anything is written, and the input is left as it was.
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("grey.residual.exr");
    let bytes = common::exr_of_channels(&common::layer("", "BGR", &[0.5; 3]));
    std::fs::write(&map, &bytes).unwrap();
    let link = dir.path().join("link.exr");
    std::os::unix::fs::symlink(&map, &link).unwrap();
    let dotted = dir.path().join(".").join("grey.residual.exr");
    let rig = dir.path().join("grey.json");
    let refused = |args: &[&str], named: &str| {
        let out = lightrig(args);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {}", stderr(&out));
        let message = stderr(&out);
        assert!(message.contains(named) && message.contains("the input"), "{args:?}: {message}");
        assert_eq!(std::fs::read(&map).unwrap(), bytes, "{args:?} left the map as it was");
        assert!(!rig.exists(), "{args:?} wrote nothing");
    };
    refused(&["extract", path(&map), "-o", path(&rig), "-o", path(&dotted), "--format", "rig"], "would write over");
    refused(&["extract", path(&link), "-o", path(&map), "--format", "gltf"], "would write over");
    refused(&["extract", path(&map), "-o", path(&link), "--format", "rig"], "would write over");
    let usda = dir.path().join("grey.usda");
    refused(&["extract", path(&map), "--lambda", "0", "-o", path(&usda)], "puts the residual in grey.residual.exr");
    assert!(!usda.exists());
    let other = dir.path().join("grey.exr");
    std::fs::write(&other, &bytes).unwrap();
    let batch = ["extract", path(&other), path(&map), "--lambda", "0", "--out-dir", path(dir.path()), "--formats", "usda"];
    let out = lightrig(&batch);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("grey.usda: usda output puts the residual in grey.residual.exr"), "{}", stderr(&out));
    assert_eq!(std::fs::read(&map).unwrap(), bytes, "the other map of the batch");
    assert!(!usda.exists() && dir.path().join("grey.residual.usda").is_file(), "the other map's rig is written");

    // The rig file itself: written beside the map, refused over itself.
    assert!(lightrig(&["extract", path(&map), "-q", "-o", path(&rig)]).status.success());
    let written = std::fs::read(&rig).unwrap();
    let out = lightrig(&["export", path(&rig), "-o", path(&rig)]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("would write over the input"), "{}", stderr(&out));
    assert_eq!(std::fs::read(&rig).unwrap(), written);

    // Nor is the map a rig was made from written over by a residual image beside an export,
    // whether the map's path, as extract was given it, leads there from here or from the rig's
    // folder.
    let made_here = lightrig_in(dir.path(), &["extract", "grey.residual.exr", "--lambda", "0", "-q", "-o", "grey.json"], b"");
    assert!(made_here.status.success(), "{}", stderr(&made_here));
    for here in [dir.path(), Path::new(env!("CARGO_MANIFEST_DIR"))] {
        let out = lightrig_in(here, &["export", path(&rig), "-o", path(&usda)], b"");
        assert_eq!(out.status.code(), Some(1), "from {}: {}", here.display(), stderr(&out));
        assert!(stderr(&out).contains("puts the residual in grey.residual.exr beside it, and that is the input"), "{}", stderr(&out));
        assert_eq!(std::fs::read(&map).unwrap(), bytes, "from {}", here.display());
        assert!(!usda.exists());
    }
}

#[test]
fn outputs_are_written_all_or_none() {
    // Three outputs of one run, the last of which cannot be written (a folder is in its way):
    // neither of the others appears, nor any temporary file, and an old rig survives.
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let (rig_path, gltf, blocked) = (dir.path().join("rig.json"), dir.path().join("rig.gltf"), dir.path().join("lights.png"));
    std::fs::write(&rig_path, b"old").unwrap();
    std::fs::create_dir(&blocked).unwrap();
    let args = ["extract", path(&map), "-o", path(&rig_path), "-o", path(&gltf), "--overlay", path(&blocked), "--lights", "8"];
    let out = lightrig(&args);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("lights.png") && stderr(&out).contains("folder"), "{}", stderr(&out));
    let mut left: Vec<String> =
        std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    left.sort();
    assert_eq!(left, ["lights.png", "rig.json"], "only what was there before");
    assert_eq!(std::fs::read(&rig_path).unwrap(), b"old");

    // With the way clear, the same command writes all three.
    std::fs::remove_dir(&blocked).unwrap();
    let out = lightrig(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(gltf.is_file() && blocked.is_file() && std::fs::read(&rig_path).unwrap() != b"old");

    // A folder named as -o is said to be one, not a file of no known extension; so is a name
    // ending in a slash, a folder to be.
    for folder in [path(dir.path()).to_string(), format!("{}/", path(&dir.path().join("new")))] {
        let out = lightrig(&["export", path(&rig_path), "-o", &folder]);
        let said = stderr(&out);
        assert!(out.status.code() == Some(1) && said.contains("is a folder, not a file: -o takes a file name"), "{said}");
    }
}

/// `lightrig COMMAND --help` as its headed sections: each heading ("Options", "Lights") with the
/// long flags listed under it, in order.
fn help_sections(command: &str) -> Vec<(String, Vec<String>)> {
    let out = lightrig(&[command, "--help"]);
    let mut sections: Vec<(String, Vec<String>)> = Vec::new();
    for line in String::from_utf8(out.stdout).unwrap().lines() {
        if !line.starts_with(' ') && line.ends_with(':') {
            sections.push((line.trim_end_matches(':').to_owned(), Vec::new()));
        } else if line.starts_with("  -") || line.starts_with("      --") {
            let flag = line.split_whitespace().find(|w| w.starts_with("--")).unwrap();
            sections.last_mut().unwrap().1.push(flag.trim_end_matches(',').to_owned());
        }
    }
    sections
}

#[test]
fn help_documents_every_option_under_its_heading() {
    use clap::CommandFactory;
    // Every option clap knows is listed, so none is undocumented ...
    let cli = lightrig::cli::Cli::command();
    for command in ["extract", "export", "compare", "info"] {
        let listed: Vec<String> = help_sections(command).into_iter().flat_map(|(_, flags)| flags).collect();
        let known = cli.find_subcommand(command).unwrap().get_arguments().filter_map(|a| a.get_long().map(|l| format!("--{l}")));
        for flag in known.chain(["--quiet".into(), "--verbose".into(), "--help".into()]) {
            assert!(listed.contains(&flag), "`{command} --help` does not list {flag}: {listed:?}");
        }
    }
    // ... and extract's thirty are grouped by what they are for, the map's reading options in
    // every command that reads a map.
    let flags = |list: &[&str]| list.iter().map(|f| f.to_string()).collect::<Vec<_>>();
    let map = flags(&["--projection", "--max-pixels", "--layer", "--primaries"]);
    let extract = help_sections("extract");
    let headings: Vec<&str> = extract.iter().map(|(h, _)| h.as_str()).collect();
    assert_eq!(headings, ["Arguments", "Options", "Output", "Lights", "Reading the map", "Batch mode", "Writers"]);
    assert_eq!(extract[1].1, flags(&["--quiet", "--verbose", "--help"]));
    assert_eq!(extract[2].1, flags(&["--output", "--overlay", "--measure"]));
    assert_eq!(extract[3].1, flags(&["--method", "--lights", "--target-error", "--epsilon", "--lambda", "--sh-order"]));
    assert_eq!(extract[4].1, map);
    assert_eq!(extract[5].1, flags(&["--out-dir", "--formats", "--jobs", "--max-memory"]));
    assert_eq!(help_sections("export")[2], ("Writers".to_owned(), extract[6].1.clone()));
    for command in ["compare", "info"] {
        let sections = help_sections(command);
        assert_eq!(sections.last().unwrap(), &("Reading the map".to_owned(), map.clone()), "{command}");
        assert!(!sections[1].1.iter().any(|f| map.contains(f)), "{command}: {:?}", sections[1]);
    }
}

#[test]
fn help_text_carries_no_rustdoc_markup() {
    // Clap takes help from doc comments, where intra-doc links ([`crate::sphere`]) mean nothing to a user.
    for command in [&["--help"][..], &["extract", "--help"], &["export", "--help"], &["compare", "--help"], &["info", "--help"]] {
        let out = lightrig(command);
        assert!(out.status.success(), "{}", stderr(&out));
        let help = String::from_utf8(out.stdout).unwrap();
        for markup in ["[`", "crate::", "`]"] {
            assert!(!help.contains(markup), "{markup:?} in `lightrig {}`:\n{help}", command.join(" "));
        }
    }
}

#[test]
fn overlay_draws_the_rig_on_its_map_and_refuses_other_formats_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    let (rig_path, png, jpg) = (dir.path().join("r.json"), dir.path().join("lights.png"), dir.path().join("lights.jpg"));
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let args = |overlay| ["extract", path(&map), "-o", path(&rig_path), "--lights", "8", "--overlay", overlay];
    let refused = lightrig(&args(path(&jpg)));
    assert_eq!(refused.status.code(), Some(2), "{}", stderr(&refused));
    assert!(stderr(&refused).contains("PNG"), "{}", stderr(&refused));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "nothing written");
    // Standard output is no place for it, and says so (it said "the picture is a PNG").
    let refused = lightrig(&args("-"));
    assert!(stderr(&refused).contains("--overlay -: the picture is written to a file (FILE.png), not to a stream"), "{}", stderr(&refused));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "nothing written");

    let out = lightrig(&args(path(&png)));
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stderr(&out).contains(&format!("wrote {}", png.display())), "{}", stderr(&out));
    let picture = image::open(&png).unwrap().to_rgb8();
    assert_eq!(picture.dimensions(), (512, 256), "the map's own size");
    // Eight crosses (white) and outlines (amber) over the map.
    let count = |rgb: [u8; 3]| picture.pixels().filter(|p| p.0 == rgb).count();
    assert!(count([255, 255, 255]) >= 8 * 9, "crosses: {}", count([255, 255, 255]));
    assert!(count([255, 200, 0]) > 100, "outlines: {}", count([255, 200, 0]));

    let batch = lightrig(&["extract", map.to_str().unwrap(), "--out-dir", dir.path().to_str().unwrap(), "--overlay", "x.png"]);
    assert_eq!(batch.status.code(), Some(2), "one picture is for one map: {}", stderr(&batch));
    // Batch mode draws each map's picture as a format of its own, the same picture.
    let (out_dir, other) = (dir.path().join("batch"), shared_hdri("blender-data_studio.exr"));
    std::fs::create_dir(&out_dir).unwrap();
    let batch = lightrig(&["extract", path(&map), path(&other), "--lights", "8", "--out-dir", path(&out_dir), "--formats", "json,png"]);
    assert!(batch.status.success(), "{}", stderr(&batch));
    assert_eq!(std::fs::read(out_dir.join("pmndrs-assets_sky.png")).unwrap(), std::fs::read(&png).unwrap());
    assert_eq!(std::fs::read(out_dir.join("pmndrs-assets_sky.json")).unwrap(), std::fs::read(&rig_path).unwrap());
    assert_eq!(image::open(out_dir.join("blender-data_studio.png")).unwrap().width(), 1024);
    // A PNG asked of -o, which only writers serve, says where pictures come from.
    let asked = lightrig(&["extract", path(&map), "-o", path(&dir.path().join("x.png"))]);
    assert!(stderr(&asked).contains("x.png: a PNG of a rig is the rig drawn on its map, which `extract MAP --overlay FILE.png` writes"));
    assert!(!dir.path().join("x.png").exists());
}

#[test]
fn target_error_logs_each_count_it_tries_and_says_what_it_found() {
    let dir = tempfile::tempdir().unwrap();
    let rig_path = dir.path().join("r.json");
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let out = lightrig(&["-v", "extract", path(&map), "-o", path(&rig_path), "--method", "median-cut", "--target-error", "0.05"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let log = stderr(&out);
    let n = lightrig::rig::Rig::from_json(&std::fs::read(&rig_path).unwrap()).unwrap().lights.len();
    // The doubling's first tries, logged as they start and as they end ...
    assert!(log.contains("s  trying 1 light\n") && log.contains("s  trying 2 lights\n"), "{log}");
    assert!(log.contains("s  1 light: occlusion error ") && log.contains(", not below the target 5.000%"), "{log}");
    // ... and the count it kept, whose one fewer was tried and missed.
    assert!(log.contains(&format!("s  {} lights: occlusion error ", n - 1)), "{log}");
    let found = log.lines().find(|l| l.starts_with(&format!("{n} lights: occlusion error "))).unwrap_or_else(|| panic!("{log}"));
    assert!(found.ends_with(&format!("below the target 5.000% ({} lights miss it)", n - 1)), "{found}");
}

#[test]
fn a_target_error_no_count_can_meet_says_why_and_writes_nothing() {
    // At λ = 4 only the sun's texels are above τ: they make 14 lights at most, and the residual
    // (41% of the light) casts no shadow, so no count meets 1%.
    let dir = tempfile::tempdir().unwrap();
    let rig_path = dir.path().join("r.json");
    let out = lightrig(&["-v", "extract", "samples/sunrise.exr", "-o", path(&rig_path), "--lambda", "4", "--target-error", "1%"]);
    assert_eq!(out.status.code(), Some(1));
    let log = stderr(&out);
    // The doubling ends at the first count that makes fewer lights than asked.
    assert!(log.contains("s  trying 16 lights\n") && !log.contains("trying 32 lights"), "{log}");
    let error = log.lines().last().unwrap();
    assert!(
        error.starts_with(
            "lightrig: error: samples/sunrise.exr: no rig has an occlusion error below the target 1.000%: with 14 lights it is 18."
        ),
        "{error}"
    );
    assert!(error.contains(", and too few texels above τ give light to cut into more; the residual, 41."), "{error}");
    assert!(error.ends_with("% of the map's light, casts no shadow (a lower λ, --lambda, puts more of the map in lights)"), "{error}");
    assert!(!rig_path.exists());
    // A target too small for three places is named with an exponent (it read "0.000%").
    let out = lightrig(&["extract", "samples/sunrise.exr", "-o", path(&rig_path), "--lambda", "4", "--target-error", "1e-9"]);
    assert!(stderr(&out).contains(": no rig has an occlusion error below the target 1.0e-7%: with 14 lights"), "{}", stderr(&out));
}

#[test]
fn batch_mode_finds_each_maps_light_count_for_a_target_error() {
    // Every map of a batch gets the count extract alone finds for it, and the run says each.
    let dir = tempfile::tempdir().unwrap();
    let maps = [shared_hdri("pmndrs-assets_sky.exr"), shared_hdri("blender-data_studio.exr")];
    let search = ["--method", "median-cut", "--target-error", "5%"];
    let batch = lightrig(&[&["extract", path(&maps[0]), path(&maps[1]), "--out-dir", path(dir.path())][..], &search].concat());
    let said = stderr(&batch);
    assert!(batch.status.success(), "{said}");
    for (map, stem) in maps.iter().zip(["pmndrs-assets_sky", "blender-data_studio"]) {
        let alone = dir.path().join(format!("{stem}.alone.json"));
        assert!(lightrig(&[&["-q", "extract", path(map), "-o", path(&alone)][..], &search].concat()).status.success());
        let lights = |p: &Path| lightrig::rig::Rig::from_json(&std::fs::read(p).unwrap()).unwrap().lights.len();
        let n = lights(&alone);
        assert_eq!(lights(&dir.path().join(format!("{stem}.json"))), n, "{stem}");
        let found = format!("lightrig: {}: {n} lights: occlusion error ", map.display());
        assert!(said.lines().any(|l| l.starts_with(&found) && l.contains("below the target 5.000%")), "{found} in\n{said}");
    }
}

/// Runs the binary in `dir` with `input` on its standard input.
fn lightrig_in(dir: &Path, args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_lightrig"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // A writer thread, so that a child that fails before reading cannot block the test.
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

#[test]
fn a_dash_reads_standard_input_and_writes_standard_output() {
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let out = lightrig_in(dir.path(), &["extract", path(&map), "-o", "-", "-o", "a.json", "--lights", "6"], b"");
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(out.stdout, std::fs::read(dir.path().join("a.json")).unwrap(), "the rig file, on standard output");
    assert!(stderr(&out).contains("6 lights") && stderr(&out).contains("wrote standard output\n"), "{}", stderr(&out));

    // The map on standard input makes the same lights; the rig says where it came from.
    let piped = lightrig_in(dir.path(), &["-q", "extract", "-", "-o", "-", "--lights", "6"], &std::fs::read(&map).unwrap());
    assert!(piped.status.success() && piped.stderr.is_empty(), "{}", stderr(&piped));
    let (a, b) = (lightrig::rig::Rig::from_json(&out.stdout).unwrap(), lightrig::rig::Rig::from_json(&piped.stdout).unwrap());
    assert_eq!(serde_json::to_value(&a.lights).unwrap(), serde_json::to_value(&b.lights).unwrap());
    let (a, b) = (a.source.unwrap(), b.source.unwrap());
    assert_eq!((a.sha256, b.path.as_str()), (b.sha256.clone(), "-"));
    let info = lightrig_in(dir.path(), &["info", "-"], &std::fs::read(&map).unwrap());
    assert!(String::from_utf8_lossy(&info.stdout).starts_with("file        standard input\n"), "{}", stderr(&info));

    // A rig on standard input, exported to standard output, is what export writes to a file.
    let gltf = lightrig_in(dir.path(), &["export", "-", "-o", "-", "--format", "gltf"], &out.stdout);
    assert!(gltf.status.success(), "{}", stderr(&gltf));
    assert!(lightrig(&["-q", "export", path(&dir.path().join("a.json")), "-o", path(&dir.path().join("a.gltf"))]).status.success());
    assert_eq!(gltf.stdout, std::fs::read(dir.path().join("a.gltf")).unwrap());

    let mut names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    names.sort();
    assert_eq!(names, ["a.gltf", "a.json"], "no file named -");
}

/// A reader that closes standard output at once (`| head`, `| true`) wanted no more: each command
/// that writes there ends as it would have, where `info` and `completions` panicked ("failed
/// printing to stdout", exit 101).
#[test]
fn a_reader_that_stops_early_is_no_error() {
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let rig = "samples/sunrise.rig.json";
    for args in [
        &["info", path(&map)][..],
        &["info", rig, "--spots", "64"],
        &["completions", "zsh"],
        &["extract", path(&map), "--lights", "6", "-o", "-"],
        &["export", rig, "-o", "-", "--format", "usda"],
    ] {
        let mut child =
            Command::new(env!("CARGO_BIN_EXE_lightrig")).args(args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        assert!(out.status.success() && !stderr(&out).contains("panicked"), "{args:?}: {}", stderr(&out));
    }
}

#[test]
fn what_standard_streams_cannot_carry_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("blender-data_sunrise.exr");
    // λ = 0 leaves a residual, which USD carries as an image beside its file.
    let args = ["extract", path(&map), "--lambda", "0", "--lights", "4", "-o", "r.usda", "-o", "-", "--format", "usda"];
    let out = lightrig_in(dir.path(), &args, b"");
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("standard output: usda output puts the residual in an image beside its file"), "{}", stderr(&out));
    assert!(out.stdout.is_empty());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "not even the file");
    // --format names what a name does not say; a file named for another format is refused
    // (r.json was written as USDA), one named for none is written in it.
    let args = ["extract", path(&map), "--lights", "4", "-o", "r.json", "-o", "-", "--format", "usda"];
    let out = lightrig_in(dir.path(), &args, b"");
    let said = "-o r.json: its extension says rig and --format says usda; --format is for outputs whose name does not say (-o -)";
    assert!(out.status.code() == Some(2) && stderr(&out).contains(said), "{}", stderr(&out));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "nothing written");
    let out = lightrig_in(dir.path(), &["-q", "extract", path(&map), "--lights", "4", "-o", "r", "--format", "usda"], b"");
    assert!(out.status.success() && std::fs::read(dir.path().join("r")).unwrap().starts_with(b"#usda 1.0"), "{}", stderr(&out));
    std::fs::remove_file(dir.path().join("r")).unwrap();

    let empty = lightrig_in(dir.path(), &["extract", "-", "-o", "r.json"], b"");
    assert_eq!(empty.status.code(), Some(1));
    assert_eq!(stderr(&empty), "lightrig: error: standard input: empty: no image to read\n");
    let batch = lightrig_in(dir.path(), &["extract", "-", path(&map), "--out-dir", "."], b"");
    assert_eq!(batch.status.code(), Some(2), "a usage error: {}", stderr(&batch));
    assert!(stderr(&batch).starts_with("error: batch mode reads maps from files, not - (standard input)"), "{}", stderr(&batch));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);

    // Standard output that cannot be written (a full disk behind `>`) writes no file either.
    let full = Command::new(env!("CARGO_BIN_EXE_lightrig"))
        .args(["extract", path(&map), "--lights", "4", "-o", "r.json", "-o", "-"])
        .current_dir(dir.path())
        .stdout(std::fs::File::create("/dev/full").unwrap())
        .output()
        .unwrap();
    assert_eq!(full.status.code(), Some(1), "{}", stderr(&full));
    assert!(stderr(&full).contains("standard output: No space left on device"), "{}", stderr(&full));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "not the rig file, nor a temporary one");
}

#[test]
fn a_device_or_a_pipe_is_written_to_not_replaced() {
    // `-o /dev/null` (through a link here, so that a regression replaces the link, not the
    // device) and a named pipe are written as they are; renaming a new file over them, as
    // over a rig file, would replace the device or pipe with a regular file.
    let dir = tempfile::tempdir().unwrap();
    let map = shared_hdri("pmndrs-assets_sky.exr");
    let fifo = dir.path().join("rig.json");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    // A reader that gives up after a while: were the pipe replaced, it would wait for ever.
    let reader = Command::new("timeout").args(["30", "cat", path(&fifo)]).stdout(std::process::Stdio::piped()).spawn().unwrap();
    let kept = dir.path().join("kept.gltf");
    let out = lightrig(&["extract", path(&map), "--lights", "4", "-o", path(&fifo), "-o", path(&kept)]);
    assert!(out.status.success(), "{}", stderr(&out));
    let json: serde_json::Value =
        serde_json::from_slice(&reader.wait_with_output().unwrap().stdout).expect("the rig came through the pipe");
    assert_eq!(json["lights"].as_array().unwrap().len(), 4);
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "still a pipe");
    assert!(kept.is_file());

    let null = dir.path().join("null.json");
    std::os::unix::fs::symlink("/dev/null", &null).unwrap();
    let out = lightrig(&["extract", path(&map), "--lights", "4", "-o", path(&null)]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(std::fs::symlink_metadata(&null).unwrap().file_type().is_symlink(), "the link to the device is left alone");
    // A device has no folder for a side file, and a full one writes no file either.
    std::os::unix::fs::symlink("/dev/null", dir.path().join("dev.usda")).unwrap();
    let out = lightrig(&["extract", path(&map), "--lights", "4", "--lambda", "0", "-o", path(&dir.path().join("dev.usda"))]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("dev.usda is not a file in a folder; give -o a file name"), "{}", stderr(&out));
    let full = dir.path().join("full.json");
    std::os::unix::fs::symlink("/dev/full", &full).unwrap();
    let other = dir.path().join("other.json");
    let out = lightrig(&["extract", path(&map), "--lights", "4", "-o", path(&other), "-o", path(&full)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("full.json: No space left on device"), "{}", stderr(&out));
    assert!(!other.exists());
}

#[test]
fn layer_chooses_a_layer_of_a_multilayer_exr_and_says_which_was_read() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("passes.exr");
    let channels = [common::layer("ViewLayer.Combined.", "RGB", &[1.0; 3]), common::layer("ViewLayer.DiffCol.", "RGB", &[4.0; 3])];
    std::fs::write(&map, common::exr_of_channels(&channels.concat())).unwrap();
    let info = lightrig(&["info", path(&map), "--layer", "DiffCol"]);
    assert!(info.status.success(), "{}", stderr(&info));
    let text = String::from_utf8_lossy(&info.stdout);
    let listed = "\nlayers      ViewLayer.Combined, ViewLayer.DiffCol (read)\n";
    assert!(text.contains(listed) && text.contains("energy      R 50.2655"), "4 × 4π: {text}");
    let rig = dir.path().join("r.json");
    let out = lightrig(&["extract", path(&map), "--layer", "DiffCol", "-o", path(&rig), "--lights", "2"]);
    assert!(stderr(&out).contains("passes.exr: 8x4 OpenEXR layer ViewLayer.DiffCol, lat-long;"), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&rig).unwrap()).unwrap();
    assert_eq!(json["source"]["layer"], "ViewLayer.DiffCol");
    let missing = lightrig(&["extract", path(&map), "--layer", "Depth", "-o", path(&rig)]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(
        stderr(&missing).contains(r#"no colour layer "Depth"; its layers: ViewLayer.Combined, ViewLayer.DiffCol"#),
        "{}",
        stderr(&missing)
    );
}

#[test]
fn the_bash_completion_script_completes_subcommands_options_and_their_values() {
    let script = lightrig(&["completions", "bash"]);
    assert!(script.status.success(), "{}", stderr(&script));
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("lightrig.bash");
    std::fs::write(&file, &script.stdout).unwrap();
    // What bash offers after TAB: the completion function called as bash calls it.
    let offered = |words: &[&str]| -> String {
        let cword = words.len() - 1;
        let quoted: Vec<String> = words.iter().map(|w| format!("'{w}'")).collect();
        let line = format!(
            "source {}; COMP_WORDS=({}); COMP_CWORD={cword}; _lightrig lightrig '{}' '{}'; echo \"${{COMPREPLY[*]}}\"",
            file.display(),
            quoted.join(" "),
            words[cword],
            words[cword - 1]
        );
        let out = Command::new("bash").args(["-c", &line]).output().expect("bash runs");
        assert!(out.status.success(), "{}", stderr(&out));
        String::from_utf8(out.stdout).unwrap().trim().to_owned()
    };
    assert_eq!(offered(&["lightrig", "ex"]), "extract export");
    assert_eq!(offered(&["lightrig", "extract", "--la"]), "--lambda --layer");
    assert_eq!(offered(&["lightrig", "extract", "--method", ""]), "sis median-cut variance-min kmeans importance");
    assert_eq!(offered(&["lightrig", "export", "--usd-lights", ""]), "sphere distant");
    for shell in ["zsh", "fish", "powershell", "elvish"] {
        let out = lightrig(&["completions", shell]);
        assert!(out.status.success() && String::from_utf8_lossy(&out.stdout).contains("--occlusion-seed"), "{shell}");
    }
}
