//! Benchmark: decode and extraction times and peak memory on 1K, 4K and 8K maps.
//!
//! Run with `cargo bench --bench extract` (BENCHMARKS.md records the figures). The maps are made
//! at run time by upsampling ../shared/hdri/blender-data_sunrise.exr (nearest texel, so the
//! radiance distribution and the sun are kept) and written as ZIP-compressed OpenEXR files in a
//! temporary folder. Each size is measured in a fresh child process, so that its peak resident
//! memory (VmHWM) is its own.

use lightrig::input::{load, LoadOptions};
use lightrig::pipeline::{extract, Budget, Params};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const SIZES: [usize; 3] = [1024, 4096, 8192];
const RUNS: usize = 3;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--child") {
        child(Path::new(&args[i + 1]));
        return;
    }
    let source = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/hdri/blender-data_sunrise.exr");
    let original = load(&source, &LoadOptions::default()).expect("shared map loads").map;
    let dir = tempfile::tempdir().expect("temporary folder");
    println!("| map | decode (s) | extract 256 lights + SH2 (s) | peak RSS (MiB) | decoded image (MiB) | peak / image |");
    println!("|---|---|---|---|---|---|");
    for width in SIZES {
        let height = width / 2;
        let (ow, oh) = (original.grid.width, original.grid.height);
        let pixels: Vec<[f32; 3]> = (0..width * height)
            .map(|i| {
                let (x, y) = (i % width, i / width);
                original.pixels[(y * oh / height) * ow + x * ow / width]
            })
            .collect();
        let path = dir.path().join(format!("sunrise_{width}.exr"));
        std::fs::write(&path, lightrig::output::encode_exr(width, height, &pixels).unwrap()).unwrap();
        drop(pixels);
        let out = Command::new(std::env::current_exe().unwrap()).args(["--child", path.to_str().unwrap()]).output().expect("child runs");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let fields: Vec<f64> = String::from_utf8(out.stdout).unwrap().split_whitespace().map(|f| f.parse().unwrap()).collect();
        let image_mib = (width * height * 12) as f64 / (1024.0 * 1024.0);
        println!(
            "| {width}x{height} | {:.3} | {:.3} | {:.0} | {:.0} | {:.2} |",
            fields[0],
            fields[1],
            fields[2],
            image_mib,
            fields[2] / image_mib
        );
    }
}

/// Loads and extracts `path` RUNS times; prints the best decode and extract times and VmHWM.
fn child(path: &Path) {
    let params = Params { budget: Budget::Lights(256), ..Params::default() };
    let (mut decode, mut work) = (f64::MAX, f64::MAX);
    for _ in 0..RUNS {
        let t = Instant::now();
        let loaded = load(path, &LoadOptions::default()).unwrap();
        decode = decode.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let rig = extract(&loaded, &params, &|_| {}).unwrap();
        work = work.min(t.elapsed().as_secs_f64());
        assert_eq!(rig.lights.len(), 256);
    }
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let peak_kib: f64 =
        status.lines().find_map(|l| l.strip_prefix("VmHWM:")).and_then(|v| v.split_whitespace().next()?.parse().ok()).unwrap_or(0.0);
    println!("{decode} {work} {}", peak_kib / 1024.0);
}
