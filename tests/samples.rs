//! samples/ holds the rigs made from samples/sunrise.exr in every format, their picture on the
//! map and `compare`'s contact sheet of the map; these tests fail when they are stale.
//! Regenerate them with the commands in README.md ("Two commands", "Measuring fidelity").

use std::path::PathBuf;
use std::process::Command;

const OUTPUTS: [&str; 7] = ["sunrise.rig.json", "sunrise.gltf", "sunrise.glb", "sunrise.usda", "sunrise.inc", "sunrise.py", "sunrise.xml"];
/// The picture of the rig on its map (`--overlay`).
const OVERLAY: &str = "sunrise.lights.png";
/// `lightrig compare`'s contact sheet of the sample (its contact.png).
const CONTACT_SHEET: &str = "sunrise.contact.png";

/// Runs `lightrig -q ARGS` from the repository's root with an `-o` into `dir` for each of
/// [`OUTPUTS`].
fn write_outputs(args: &[&str], dir: &std::path::Path) {
    let mut command = Command::new(env!("CARGO_BIN_EXE_lightrig"));
    command.current_dir(env!("CARGO_MANIFEST_DIR")).arg("-q").args(args);
    for name in OUTPUTS {
        command.arg("-o").arg(dir.join(name));
    }
    let out = command.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn samples_are_up_to_date() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    write_outputs(&["extract", "samples/sunrise.exr", "--overlay", &dir.path().join(OVERLAY).to_string_lossy()], dir.path());
    // Whatever the command writes (the outputs, and the residual image if the residual holds
    // light) is in samples/, byte for byte, and samples/ holds no output it no longer writes.
    let names = |dir: &std::path::Path| -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        names.sort();
        names
    };
    let fresh = names(dir.path());
    let inputs = ["scene.pov", "sunrise.LICENSE.txt", "sunrise.exr", CONTACT_SHEET];
    let committed: Vec<String> = names(&root.join("samples")).into_iter().filter(|n| !inputs.contains(&n.as_str())).collect();
    assert_eq!(fresh, committed, "samples/ is stale: regenerate the samples (README.md)");
    for name in &fresh {
        let same = std::fs::read(dir.path().join(name)).unwrap() == std::fs::read(root.join("samples").join(name)).unwrap();
        assert!(same, "samples/{name} is stale: regenerate the samples (README.md)");
    }
}

#[test]
fn contact_sheet_is_up_to_date() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_lightrig"))
        .current_dir(&root)
        .args(["-q", "compare", "samples/sunrise.exr", "-o"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let same = std::fs::read(dir.path().join("contact.png")).unwrap() == std::fs::read(root.join("samples").join(CONTACT_SHEET)).unwrap();
    assert!(same, "samples/{CONTACT_SHEET} is stale: regenerate it (README.md, \"Measuring fidelity\")");
}

#[test]
fn the_sample_rig_exports_what_extract_wrote() {
    // A rig read back from its file is the rig extract had, to the bit: export of
    // samples/sunrise.rig.json writes every sample byte for byte.
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    write_outputs(&["export", "samples/sunrise.rig.json"], dir.path());
    for name in OUTPUTS {
        let same = std::fs::read(dir.path().join(name)).unwrap() == std::fs::read(root.join("samples").join(name)).unwrap();
        assert!(same, "export wrote another {name} than extract");
    }
}
