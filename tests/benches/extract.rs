//! Benchmark: decode, extraction and `--measure` times and peak memories on 1K, 4K and 8K maps,
//! the published methods' times on the same maps, the 8K map read from each file format, then
//! the time to read cube maps and angular probes, which are resampled onto a lat-long grid.
//!
//! Run with `cargo bench --bench extract` (BENCHMARKS.md records the figures). The maps are made
//! at run time by upsampling ../shared/hdri/blender-data_sunrise.exr (nearest texel, so the
//! radiance distribution and the sun are kept) and written as ZIP-compressed OpenEXR files in a
//! temporary folder. Each size is measured in a fresh child process, so that its peak resident
//! memory (VmHWM) is its own, and so is each format's read. The cube maps and probes sample the
//! same map at their pixels' directions, nearest texel, and are written as PFM; `-- resampling`
//! times them alone, `-- methods` the methods alone and `-- formats` the formats alone.

use lightrig::input::resample::Projected;
use lightrig::input::{cube::CubeMap, load, probe::Probe, EnvMap, LoadOptions, Projection};
use lightrig::methods::Method;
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
    if let Some(i) = args.iter().position(|a| a == "--read") {
        read(Path::new(&args[i + 1]));
        return;
    }
    let source = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/hdri/blender-data_sunrise.exr");
    let original = load(&source, &LoadOptions::default()).expect("shared map loads").map;
    let dir = tempfile::tempdir().expect("temporary folder");
    // `cargo bench --bench extract -- resampling` times the resampled maps alone.
    if args.iter().any(|a| a == "resampling") {
        resampling(&original, dir.path());
        return;
    }
    if args.iter().any(|a| a == "methods") {
        methods(&original, dir.path());
        return;
    }
    if args.iter().any(|a| a == "formats") {
        formats(&original, dir.path());
        return;
    }
    println!(
        "| map | decode (s) | extract 256 lights + SH2 (s) | --measure (s) | peak RSS (MiB) | with --measure (MiB) | decoded image (MiB) | peak / image |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for width in SIZES {
        let height = width / 2;
        let path = upsampled(&original, width, dir.path());
        let fields = in_child("--child", &path);
        let image_mib = (width * height * 12) as f64 / (1024.0 * 1024.0);
        println!(
            "| {width}x{height} | {:.3} | {:.3} | {:.3} | {:.0} | {:.0} | {:.0} | {:.2} |",
            fields[0],
            fields[1],
            fields[2],
            fields[3],
            fields[4],
            image_mib,
            fields[3] / image_mib
        );
    }
    methods(&original, dir.path());
    formats(&original, dir.path());
    resampling(&original, dir.path());
}

/// `original` upsampled to `width` × `width`/2, nearest texel, written as OpenEXR in `dir` once
/// (the extraction table and the methods' table read the same file).
fn upsampled(original: &EnvMap, width: usize, dir: &Path) -> PathBuf {
    let path = dir.join(format!("sunrise_{width}.exr"));
    if !path.exists() {
        let height = width / 2;
        let (ow, oh) = (original.grid.width, original.grid.height);
        let pixels: Vec<[f32; 3]> =
            (0..width * height).map(|i| original.pixels[(i / width * oh / height) * ow + i % width * ow / width]).collect();
        std::fs::write(&path, lightrig::output::encode_exr(width, height, &pixels).unwrap()).unwrap();
    }
    path
}

/// Times each published method at 256 lights on each size, best of RUNS: what `compare` spends
/// on them.
fn methods(original: &EnvMap, dir: &Path) {
    let published: Vec<Method> = Method::ALL.into_iter().filter(|&m| m != Method::Sis).collect();
    println!();
    println!("| map | {} |", published.iter().map(|m| format!("{} 256 lights (s)", m.name())).collect::<Vec<_>>().join(" | "));
    println!("|---|{}", "---|".repeat(published.len()));
    for width in SIZES {
        let loaded = load(&upsampled(original, width, dir), &LoadOptions::default()).unwrap();
        let times: Vec<String> = published
            .iter()
            .map(|&method| {
                let params = Params { budget: Budget::Lights(256), method, ..Params::default() };
                let best = (0..RUNS)
                    .map(|_| {
                        let t = Instant::now();
                        extract(&loaded, &params, &|_| {}).unwrap();
                        t.elapsed().as_secs_f64()
                    })
                    .fold(f64::MAX, f64::min);
                format!("{best:.3}")
            })
            .collect();
        println!("| {width}x{} | {} |", width / 2, times.join(" | "));
    }
}

/// Reads the 8K map as each format lightrig reads, each in a child of its own: the file's size,
/// the best of RUNS reads and the peak memory of one.
fn formats(original: &EnvMap, dir: &Path) {
    let width = SIZES[SIZES.len() - 1];
    let exr = upsampled(original, width, dir);
    let map = load(&exr, &LoadOptions::default()).unwrap().map;
    let (hdr, pfm) = (dir.join(format!("sunrise_{width}.hdr")), dir.join(format!("sunrise_{width}.pfm")));
    let rgb: Vec<image::Rgb<f32>> = map.pixels.iter().map(|&p| image::Rgb(p)).collect();
    let file = std::io::BufWriter::new(std::fs::File::create(&hdr).unwrap());
    image::codecs::hdr::HdrEncoder::new(file).encode(&rgb, map.grid.width, map.grid.height).unwrap();
    std::fs::write(&pfm, lightrig::input::pfm::encode(map.grid.width, map.grid.height, &map.pixels)).unwrap();
    drop((map, rgb));
    println!();
    println!("| {width}x{} map as | file (MiB) | read (s) | peak RSS (MiB) |", width / 2);
    println!("|---|---|---|---|");
    for (format, path) in [("OpenEXR, ZIP", exr), ("Radiance HDR, run-length", hdr), ("PFM", pfm)] {
        let fields = in_child("--read", &path);
        let file_mib = std::fs::metadata(&path).unwrap().len() as f64 / (1024.0 * 1024.0);
        println!("| {format} | {file_mib:.0} | {:.3} | {:.0} |", fields[0], fields[1]);
    }
}

/// Reads `path` RUNS times, one map in memory at a time; prints the best time and the VmHWM.
fn read(path: &Path) {
    let best = (0..RUNS)
        .map(|_| {
            let t = Instant::now();
            let loaded = load(path, &LoadOptions::default()).unwrap();
            let seconds = t.elapsed().as_secs_f64();
            drop(loaded);
            seconds
        })
        .fold(f64::MAX, f64::min);
    println!("{best} {}", peak_mib());
}

/// Times reading cube maps and angular probes of `original`, best of RUNS.
fn resampling(original: &EnvMap, dir: &Path) {
    println!();
    println!("| map | its pixels | resampled to | read and resample (s) |");
    println!("|---|---|---|---|");
    let cases: [(Projection, usize, Box<dyn Projected>); 4] = [
        (Projection::Cube, 256, Box::new(CubeMap::new(256))),
        (Projection::Cube, 1024, Box::new(CubeMap::new(1024))),
        (Projection::Angular, 1024, Box::new(Probe::new(Projection::Angular, 1024))),
        (Projection::Angular, 2048, Box::new(Probe::new(Projection::Angular, 2048))),
    ];
    for (projection, size, geometry) in cases {
        let (width, height) = if projection == Projection::Cube { (size, 6 * size) } else { (size, size) };
        let seen = geometry.pixel_solid_angles();
        let pixels: Vec<[f32; 3]> = (0..width * height)
            .map(|p| {
                if seen[p] == 0.0 {
                    return [0.0; 3];
                }
                let (u, v) = lightrig::sphere::uv_from_dir(geometry.pixel_dir(p));
                let (x, y) = ((u * original.grid.width as f64) as usize, (v * original.grid.height as f64) as usize);
                original.pixels[original.grid.index(x.min(original.grid.width - 1), y.min(original.grid.height - 1))]
            })
            .collect();
        let path = dir.join(format!("{}_{size}.pfm", projection.name().replace(' ', "_")));
        std::fs::write(&path, lightrig::input::pfm::encode(width, height, &pixels)).unwrap();
        let options = LoadOptions { projection: Some(projection), ..LoadOptions::default() };
        let mut best = f64::MAX;
        let mut grid = (0, 0);
        for _ in 0..RUNS {
            let t = Instant::now();
            let loaded = load(&path, &options).unwrap();
            best = best.min(t.elapsed().as_secs_f64());
            grid = (loaded.map.grid.width, loaded.map.grid.height);
        }
        println!("| {} | {width}x{height} | {}x{} | {best:.3} |", projection.name(), grid.0, grid.1);
    }
}

/// Loads and extracts `path` RUNS times, then measures the last rig RUNS times (the measuring is
/// what `extract --measure` adds: the metrics' and the preview's map sides, and the rig's);
/// prints the best decode, extract and measure times, the extraction's VmHWM, read before
/// measuring (whose memory, a direction and an energy per texel, would otherwise be the peak),
/// and the VmHWM after measuring, what `extract --measure` peaks at.
fn child(path: &Path) {
    let params = Params { budget: Budget::Lights(256), ..Params::default() };
    let (mut decode, mut work, mut measure) = (f64::MAX, f64::MAX, f64::MAX);
    let mut last = None;
    for _ in 0..RUNS {
        drop(last.take()); // one map in memory at a time
        let t = Instant::now();
        let loaded = load(path, &LoadOptions::default()).unwrap();
        decode = decode.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let rig = extract(&loaded, &params, &|_| {}).unwrap();
        work = work.min(t.elapsed().as_secs_f64());
        assert_eq!(rig.lights.len(), 256);
        last = Some((loaded, rig));
    }
    let extraction_peak = peak_mib();
    let (loaded, rig) = last.expect("RUNS > 0");
    for _ in 0..RUNS {
        let t = Instant::now();
        let measured = lightrig::compare::measure(&loaded.map, &rig);
        measure = measure.min(t.elapsed().as_secs_f64());
        assert!(measured.metrics.occlusion < 0.02, "{:?}", measured.metrics);
    }
    println!("{decode} {work} {measure} {extraction_peak} {}", peak_mib());
}

/// Runs this bench as a child process in `mode` (`--child`, `--read`) on `path`, so that its
/// peak memory is its own; the numbers it prints.
fn in_child(mode: &str, path: &Path) -> Vec<f64> {
    let out = Command::new(std::env::current_exe().unwrap()).args([mode, path.to_str().unwrap()]).output().expect("child runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap().split_whitespace().map(|f| f.parse().unwrap()).collect()
}

/// This process's peak resident memory so far (VmHWM), MiB.
fn peak_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let kib: f64 =
        status.lines().find_map(|l| l.strip_prefix("VmHWM:")).and_then(|v| v.split_whitespace().next()?.parse().ok()).unwrap_or(0.0);
    kib / 1024.0
}
