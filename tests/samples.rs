//! samples/ holds the rigs made from samples/sunrise.exr in every format, their picture on the
//! map and `compare`'s contact sheet of the map, and README.md shows the command that makes
//! them, what it prints, the rig it writes and compare's figures on the map; these tests fail
//! when any of them is stale.
//! Regenerate them with the commands in README.md ("Two commands", "Measuring fidelity").

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const OUTPUTS: [&str; 7] = ["sunrise.rig.json", "sunrise.gltf", "sunrise.glb", "sunrise.usda", "sunrise.inc", "sunrise.py", "sunrise.xml"];
/// `lightrig compare`'s contact sheet of the sample (its contact.png).
const CONTACT_SHEET: &str = "sunrise.contact.png";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn readme() -> String {
    std::fs::read_to_string(root().join("README.md")).unwrap()
}

/// The lines of README.md's fenced block that follows the line `after`.
fn readme_block(readme: &str, after: &str) -> String {
    let rest = &readme[readme.find(after).unwrap_or_else(|| panic!("README.md has no {after:?}")) + after.len()..];
    let body = &rest[rest.find("```").unwrap()..];
    let body = &body[body.find('\n').unwrap() + 1..];
    body[..body.find("```").unwrap()].to_string()
}

/// Runs `lightrig ARGS` from the repository's root.
fn lightrig(args: &[&str]) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_lightrig")).current_dir(root()).args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    out
}

/// Whether `file` holds the bytes of samples/`name`.
fn same_as_sample(file: &Path, name: &str) -> bool {
    std::fs::read(file).unwrap() == std::fs::read(root().join("samples").join(name)).unwrap()
}

/// The cells of a Markdown table's row, trimmed.
fn table_cells(line: &str) -> Vec<&str> {
    line.trim_matches('|').split('|').map(str::trim).collect()
}

fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    names
}

#[test]
fn the_readmes_main_command_writes_the_samples_and_prints_what_the_readme_shows() {
    // The command of "Two commands", each file it writes into samples/ written into a folder of
    // its own instead.
    let readme = readme();
    let mut lines = readme.lines().skip_while(|line| !line.starts_with("# The main job:"));
    let command = lines.nth(1).expect("README.md's main command follows \"# The main job:\"");
    let command = command.strip_prefix("cargo run --release -- ").expect("the main command is a cargo run");
    let dir = tempfile::tempdir().unwrap();
    let fresh_dir = format!("{}/", dir.path().display());
    let mut args: Vec<String> = Vec::new();
    for arg in command.split_whitespace() {
        let written = matches!(args.last().map(String::as_str), Some("-o" | "--overlay"));
        args.push(if written { arg.replacen("samples/", &fresh_dir, 1) } else { arg.to_string() });
    }
    let out = lightrig(&args.iter().map(String::as_str).collect::<Vec<_>>());

    // Whatever it writes (the outputs, its picture, and the residual image if the residual
    // holds light) is in samples/, byte for byte, and samples/ holds no output it no longer writes.
    let fresh = names(dir.path());
    let inputs = ["scene.pov", "sunrise.LICENSE.txt", "sunrise.exr", CONTACT_SHEET];
    let committed: Vec<String> = names(&root().join("samples")).into_iter().filter(|n| !inputs.contains(&n.as_str())).collect();
    assert_eq!(fresh, committed, "samples/ is stale: regenerate the samples (README.md)");
    for name in &fresh {
        assert!(same_as_sample(&dir.path().join(name), name), "samples/{name} is stale: regenerate the samples (README.md)");
    }

    let printed = String::from_utf8(out.stderr).unwrap().replace(&fresh_dir, "samples/");
    assert_eq!(
        readme_block(&readme, "A run on the sample prints:"),
        printed,
        "README.md shows another run of the main command than it makes"
    );
}

/// Asserts that `shown`, README.md's excerpt of a rig, is `rig` as far as it goes: an object's keys
/// are some of the rig's, an array the first of its items (`…` ends an array the README
/// shortens), a string the same but for a `…` standing for its middle, and a number the rig's
/// rounded to the digits shown.
fn excerpt_of(shown: &Value, rig: &Value, at: &str) {
    match (shown, rig) {
        (Value::Object(shown), Value::Object(rig)) => {
            for (key, value) in shown {
                excerpt_of(value, rig.get(key).unwrap_or_else(|| panic!("the rig has no {at}.{key}")), &format!("{at}.{key}"));
            }
        }
        (Value::Array(shown), Value::Array(rig)) => {
            assert!(shown.len() <= rig.len(), "{at}: the README shows more items than the rig has");
            for (i, (shown, rig)) in shown.iter().zip(rig).enumerate() {
                excerpt_of(shown, rig, &format!("{at}[{i}]"));
            }
        }
        (Value::String(shown), Value::String(rig)) => match shown.split_once('…') {
            Some((start, end)) => assert!(rig.starts_with(start) && rig.ends_with(end), "{at}: {shown:?} is not {rig:?} shortened"),
            None => assert_eq!(shown, rig, "{at}"),
        },
        (Value::Number(shown), Value::Number(rig)) => {
            let (shown, rig) = (shown.as_f64().unwrap(), rig.as_f64().unwrap());
            // The digits shown: those of the shortest text that reads back as the same number.
            let shown = format!("{shown:e}");
            let digits = shown.split('e').next().unwrap().chars().filter(char::is_ascii_digit).count();
            assert_eq!(shown, format!("{rig:.*e}", digits - 1), "{at}: the rig's {rig} is not {shown} to the digits shown");
        }
        _ => assert_eq!(shown, rig, "{at}"),
    }
}

#[test]
fn the_readmes_rig_is_the_samples_rig() {
    let shown = readme_block(&readme(), "`\"frame\": \"blender-z-up\"`).");
    let shown: Value = serde_json::from_str(&shown.replace(", …", "")).expect("README.md's rig is JSON but for its `, …`");
    let rig: Value = serde_json::from_slice(&std::fs::read(root().join("samples/sunrise.rig.json")).unwrap()).unwrap();
    excerpt_of(&shown, &rig, "rig");
}

#[test]
fn the_readmes_rig_written_by_hand_is_written_by_every_writer() {
    let shown = readme_block(&readme(), "point) and `lights`:");
    let dir = tempfile::tempdir().unwrap();
    let typed = dir.path().join("typed.json");
    std::fs::write(&typed, &shown).unwrap();
    let mut args = vec!["-q".to_string(), "export".into(), typed.display().to_string()];
    for ext in ["json", "gltf", "glb", "usda", "inc", "py", "xml"] {
        args.extend(["-o".into(), dir.path().join(format!("hand.{ext}")).display().to_string()]);
    }
    lightrig(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let (shown, written): (Value, Value) =
        (serde_json::from_str(&shown).unwrap(), serde_json::from_slice(&std::fs::read(dir.path().join("hand.json")).unwrap()).unwrap());
    let rgb = |v: &Value| -> Vec<f64> { v.as_array().unwrap().iter().map(|c| c.as_f64().unwrap()).collect() };
    let irradiance = rgb(&shown["lights"][0]["irradiance"]);
    assert_eq!(rgb(&written["lights"][0]["irradiance"]), irradiance);
    assert_eq!(rgb(&written["energy"]["map"]), irradiance, "its energy is its one light's");
}

#[test]
fn compares_contact_sheet_and_the_readmes_table_of_it_are_up_to_date() {
    let dir = tempfile::tempdir().unwrap();
    lightrig(&["-q", "compare", "samples/sunrise.exr", "-o", &dir.path().to_string_lossy()]);
    let same = same_as_sample(&dir.path().join("contact.png"), CONTACT_SHEET);
    assert!(same, "samples/{CONTACT_SHEET} is stale: regenerate it (README.md, \"Measuring fidelity\")");

    // README's table of the same run: a row per method ("sis (default)" for sis), a cell per
    // light count, "occlusion / unshadowed" in % to the decimals shown.
    let report: Value = serde_json::from_slice(&std::fs::read(dir.path().join("report.json")).unwrap()).unwrap();
    let rows = report["rows"].as_array().unwrap();
    let readme = readme();
    let table = &readme[readme.find("Measured on blender-data_sunrise (occlusion / unshadowed, %, `lightrig compare`):").unwrap()..];
    let counts: Vec<&str> = table_cells(table.lines().nth(2).unwrap())[1..].iter().map(|cell| cell.trim_start_matches("N = ")).collect();
    let mut methods_shown = Vec::new();
    let mut sis_cells = Vec::new();
    for line in table.lines().skip(4).take_while(|line| line.starts_with('|')) {
        let cells: Vec<&str> = table_cells(line).into_iter().map(|cell| cell.trim_matches('*')).collect();
        let method = cells[0].strip_suffix(" (default)").unwrap_or(cells[0]);
        let of_method: Vec<&Value> = rows.iter().filter(|row| row["method"] == method).collect();
        if of_method.is_empty() {
            continue; // a form compare does not run, such as the seed's --lambda 0
        }
        let of_counts: Vec<String> = of_method.iter().map(|row| row["lights_requested"].to_string()).collect();
        assert_eq!(counts, of_counts, "README.md's table has a column per light count compare measures");
        for (cell, row) in cells[1..].iter().zip(&of_method) {
            for (shown, metric) in cell.split(" / ").zip(["occlusion", "unshadowed"]) {
                let decimals = shown.split_once('.').map_or(0, |(_, d)| d.len());
                let measured = format!("{:.*}", decimals, 100.0 * row["metrics"][metric].as_f64().unwrap());
                assert_eq!(shown, measured, "README.md's {method} at {} lights, {metric}", row["lights_requested"]);
            }
        }
        assert_eq!(cells.len() - 1, counts.len(), "README.md's {method} row has a cell per light count");
        methods_shown.push(method);
        if method == "sis" {
            sis_cells = cells[1..].to_vec();
        }
    }
    assert_eq!(methods_shown, ["sis", "median-cut", "variance-min", "kmeans", "importance"]);
    // And the sample's row of the table against the fidelity issue's bar.
    let against_the_bar = table.lines().find(|line| line.starts_with("| sunrise (bar")).unwrap();
    assert_eq!(table_cells(against_the_bar)[1..], sis_cells);
}

#[test]
fn the_sample_rig_exports_what_extract_wrote() {
    // A rig read back from its file is the rig extract had, to the bit: export of
    // samples/sunrise.rig.json writes every sample byte for byte.
    let dir = tempfile::tempdir().unwrap();
    let mut args = vec!["-q".to_string(), "export".into(), "samples/sunrise.rig.json".into()];
    for name in OUTPUTS {
        args.extend(["-o".to_string(), dir.path().join(name).to_string_lossy().into_owned()]);
    }
    lightrig(&args.iter().map(String::as_str).collect::<Vec<_>>());
    for name in OUTPUTS {
        assert!(same_as_sample(&dir.path().join(name), name), "export wrote another {name} than extract");
    }
}
