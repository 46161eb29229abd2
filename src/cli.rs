//! Command-line interface, with clap's derive API: `lightrig extract`, `export`, `compare` and
//! `info`.

use crate::input::{primaries::Primaries, Projection};
use crate::metrics::Cases;
use crate::output::FileSet;
use crate::pipeline::{DEFAULT_LAMBDA, DEFAULT_LIGHTS};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Find the lights in an HDR environment map and write them as a light rig.
///
/// lightrig thresholds the map at τ = μ + λσ of luminance, finds the connected bright regions on
/// the sphere, cuts them into distant lights by farthest-point clustering (Agarwal et al.,
/// "Structured Importance Sampling of Environment Maps", 2003) and keeps everything else as a
/// spherical-harmonic residual. Energy is conserved exactly: lights + residual = map.
#[derive(Debug, Parser)]
#[command(name = "lightrig", version, max_term_width = 100, after_long_help = EXAMPLES)]
pub struct Cli {
    /// Print nothing but errors.
    #[arg(short, long, global = true, conflicts_with = "verbose", display_order = 900)]
    pub quiet: bool,
    /// Print more: every light, and each stage as it runs.
    #[arg(short, long, global = true, display_order = 900)]
    pub verbose: bool,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// What `lightrig --help` ends with: a session's commands, from a map to the tools' files.
const EXAMPLES: &str = "\
Examples:
  lightrig extract samples/sunrise.exr -o sunrise.rig.json -o sunrise.gltf --overlay sunrise.png
  lightrig info sunrise.rig.json
  lightrig export sunrise.rig.json -o sunrise.usda -o sunrise.inc -o sunrise.py
  lightrig extract day.exr night.exr --out-dir rigs --formats json,gltf,png
  lightrig compare samples/sunrise.exr --methods sis,kmeans -o compare";

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Turn a map into a rig file (JSON, schema lightrig/1).
    ///
    /// Example: lightrig extract samples/sunrise.exr -o sunrise.rig.json --lights 64
    Extract(ExtractArgs),
    /// Write a rig file in a tool's format: glTF, USDA, POV-Ray, Blender script or Mitsuba.
    ///
    /// Example: lightrig export sunrise.rig.json -o sunrise.gltf
    Export(ExportArgs),
    /// Measure every method at several light counts on one map (report.json, report.md,
    /// error.svg, contact.png and lights.png in DIR).
    ///
    /// Example: lightrig compare samples/sunrise.exr --lights 16,64,256 -o compare/
    Compare(CompareArgs),
    /// Describe a map (size, format, energy and its brightest spots) or a rig file (the map it
    /// came from, its lights and their share of the map's light).
    ///
    /// Example: lightrig info samples/sunrise.exr
    Info(InfoArgs),
    /// Print a shell's completion script for lightrig.
    ///
    /// Example: lightrig completions bash > ~/.local/share/bash-completion/completions/lightrig
    Completions(CompletionsArgs),
}

/// Options of `completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// Options of `compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The environment map; `-` reads it from standard input.
    #[arg(value_name = "MAP")]
    pub map: PathBuf,
    /// Light counts to compare.
    #[arg(long, allow_negative_numbers = true, value_name = "N,...", value_delimiter = ',', default_value = "16,64,256", value_parser = light_count)]
    pub lights: Vec<usize>,
    /// Methods to compare.
    #[arg(long, value_enum, value_name = "M,...", value_delimiter = ',', default_value = "sis,median-cut,variance-min,kmeans,importance")]
    pub methods: Vec<crate::methods::Method>,
    /// λ of the sis method's threshold τ = μ + λσ.
    #[arg(long, value_name = "L", default_value_t = DEFAULT_LAMBDA, allow_negative_numbers = true, value_parser = finite)]
    pub lambda: f64,
    /// Preview each rig with soft lights, each spread over its own texels, as a renderer that
    /// gives lights their extent would: what is left against the reference is the residual's
    /// missing shadows.
    #[arg(long)]
    pub soft: bool,
    /// Measure occlusion over N cases of --occlusion-seed instead of the metric's own 4000.
    ///
    /// They are another draw from the same distribution. 4000 cases rarely meet a small sun,
    /// so at 16 lights a figure moves by several per cent from one draw to another; 262144
    /// cases measure the expected error to about 1% (four seeds on a sun map at 16 lights:
    /// 4.86–4.94%), at 20–30 s more on the shared maps. At most 1048576: time grows with N.
    #[arg(long, allow_negative_numbers = true, value_name = "N", default_value_t = Cases::PUBLISHED.count as u64,
          value_parser = clap::value_parser!(u64).range(1..=1 << 20))]
    pub occlusion_cases: u64,
    /// Seed of the occlusion cases' generator (SplitMix64). With the metric's own seed, the
    /// first 4000 cases are the metric's own.
    #[arg(long, allow_negative_numbers = true, value_name = "S", default_value_t = Cases::PUBLISHED.seed)]
    pub occlusion_seed: u64,
    /// The output folder (created if missing).
    #[arg(short, long, value_name = "DIR")]
    pub output: PathBuf,
    #[command(flatten)]
    #[allow(missing_docs)]
    pub map_options: MapArgs,
}

/// How to read maps.
#[derive(Debug, Args)]
#[command(next_help_heading = "Reading the map")]
pub struct MapArgs {
    /// How the image covers the sphere. By default an OpenEXR file's `envmap` attribute says
    /// (lat-long or cube), else a 2:1 image is lat-long; a square probe must be told (angular =
    /// Debevec's light-probe format, mirrorball = a chrome-ball photo), as must a cube map that
    /// does not say it is one (cube = OpenEXR's layout, six faces stacked, as exrenvmap writes).
    #[arg(long, value_enum, value_name = "P")]
    pub projection: Option<Projection>,
    /// Refuse images with more pixels than this (checked before decoding).
    #[arg(long, allow_negative_numbers = true, value_name = "N", default_value_t = crate::input::Limits::default().max_pixels)]
    pub max_pixels: u64,
    /// The layer of a multilayer or multi-part OpenEXR file to read, by name ("ViewLayer.DiffCol",
    /// or its last part when only one layer ends so: "DiffCol"). By default the file's own R, G,
    /// B, else its one Combined or only colour layer.
    #[arg(long, value_name = "NAME")]
    pub layer: Option<String>,
    /// The RGB primaries of the map's values, which are converted to linear Rec. 709 (what
    /// every target takes). By default those the file names, Rec. 709 if it names none.
    #[arg(long, value_enum, value_name = "P", default_value = "file")]
    pub primaries: Primaries,
}

/// Options of `extract`.
#[derive(Debug, Args)]
#[group(id = "destination", required = true, args = ["output", "out_dir"])]
pub struct ExtractArgs {
    /// The environment maps: OpenEXR, Radiance .hdr or PFM. Several maps need --out-dir. `-`
    /// reads one from standard input.
    #[arg(value_name = "MAP", required = true, num_args = 1..)]
    pub maps: Vec<PathBuf>,
    /// Where to write: a rig file (.json) or any export format, chosen by extension (.gltf,
    /// .glb, .usda, .inc, .py, .xml). May be given several times. `-` is standard output (the
    /// rig file unless --format says otherwise).
    #[arg(short, long, help_heading = "Output", value_name = "OUT", conflicts_with = "out_dir")]
    pub output: Vec<PathBuf>,
    /// Also draw the rig on its map as a PNG: the map tone-mapped, each light's texels outlined,
    /// a cross where each light points, the residual's texels darkened (batch mode: --formats
    /// png).
    #[arg(long, help_heading = "Output", value_name = "FILE.png", conflicts_with = "out_dir")]
    pub overlay: Option<PathBuf>,
    /// Also measure the rig against its map as `compare` does (unshadowed, occlusion and preview
    /// render errors, the energy kept) and say the errors; in batch mode, as columns of the
    /// table. It adds 0.3–0.7 s to a 1K map, and about doubles an 8K one (4.2–4.7 s more).
    #[arg(long, help_heading = "Output")]
    pub measure: bool,
    /// How to find the lights: sis (the default: the seed method, refined so the rig casts the
    /// map's shadows), median-cut, variance-min, kmeans or importance (the published
    /// alternatives, lights only).
    #[arg(long, help_heading = "Lights", value_enum, value_name = "M", default_value = "sis")]
    pub method: crate::methods::Method,
    /// Make exactly N lights, at most 30000 (fewer when fewer texels are above the threshold):
    /// each next light goes where it removes the most energy² × radius, and the clusters are
    /// then refined (up to 1024 lights also by a descent on the fidelity metrics, the longest
    /// stage: 1–2 s at 64 lights, 5–16 s at 1024 on the shared 1K maps).
    #[arg(long, allow_negative_numbers = true, help_heading = "Lights", value_name = "N", default_value_t = DEFAULT_LIGHTS, conflicts_with = "epsilon", value_parser = light_count)]
    pub lights: usize,
    /// Instead of --lights: the smallest number of lights whose occlusion error (see
    /// `lightrig compare`) is below X, a fraction or a percentage (0.02 or 2%), found by doubling
    /// the count (up to 4096, or as many as the map makes) and then narrowing the bracket: one
    /// light fewer misses X, though the error is not quite monotone in the count. Each count
    /// tried is logged with -v.
    #[arg(long, help_heading = "Lights", value_name = "X", conflicts_with = "epsilon", allow_negative_numbers = true, value_parser = error_fraction)]
    pub target_error: Option<f64>,
    /// Instead of --lights, for the sis method: split every bright region until each light
    /// covers less than E steradians (the seed method's ε); an E that must make over 100000
    /// lights is refused.
    #[arg(long, help_heading = "Lights", value_name = "E", allow_negative_numbers = true, value_parser = positive)]
    pub epsilon: Option<f64>,
    /// The sis method's threshold τ = μ + λσ: how many standard deviations above the mean
    /// luminance a texel must be to belong to a light. The default −1 puts every texel of a real
    /// map in a light; 0 is the original method's τ = μ, the rest left to the SH residual.
    #[arg(long, help_heading = "Lights", value_name = "L", default_value_t = DEFAULT_LAMBDA, allow_negative_numbers = true, value_parser = finite)]
    pub lambda: f64,
    /// Order of the spherical-harmonic residual, 0 to 8 ((K+1)² coefficients per channel).
    #[arg(long, allow_negative_numbers = true, help_heading = "Lights", value_name = "K", default_value_t = 2,
          value_parser = clap::value_parser!(u64).range(0..=crate::pipeline::MAX_SH_ORDER as u64))]
    pub sh_order: u64,
    #[command(flatten)]
    #[allow(missing_docs)]
    pub map: MapArgs,
    /// Batch mode: write each map's outputs into DIR (made if missing), named after the map
    /// (DIR/NAME.json ...). Maps are processed in parallel; a bad map is reported and skipped,
    /// and the exit code is 1 if any failed.
    #[arg(long, help_heading = "Batch mode", value_name = "DIR", conflicts_with = "format")]
    pub out_dir: Option<PathBuf>,
    /// The formats to write for each map, by extension (json, gltf, glb, usda, inc, py, xml),
    /// and png for the rig drawn on its map, as --overlay draws it.
    #[arg(
        long,
        help_heading = "Batch mode",
        value_name = "EXT,...",
        value_delimiter = ',',
        default_value = "json",
        conflicts_with = "output",
        value_parser = batch_format
    )]
    pub formats: Vec<String>,
    /// How many maps at once (default: the number of cores).
    #[arg(long, allow_negative_numbers = true, help_heading = "Batch mode", value_name = "N", conflicts_with = "output")]
    pub jobs: Option<std::num::NonZeroUsize>,
    /// Memory the maps in flight may use together, in MiB (estimated from each header before
    /// decoding; a map larger than this runs alone).
    #[arg(
        long,
        allow_negative_numbers = true,
        help_heading = "Batch mode",
        value_name = "MIB",
        default_value_t = 4096,
        conflicts_with = "output"
    )]
    pub max_memory: u64,
    #[command(flatten)]
    #[allow(missing_docs)]
    pub export: WriterArgs,
}

/// Options of `export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The rig file (schema lightrig/1) made by `lightrig extract`, or edited since: a light may
    /// be renamed (id), tinted or dimmed (irradiance), turned (direction), resized
    /// (angular_diameter), deleted or added (by those four fields alone). One written by hand
    /// needs only "schema", "frame" and "lights". `-` reads it from standard input.
    #[arg(value_name = "RIG.json")]
    pub rig: PathBuf,
    /// Where to write; the format follows the extension (--format names it where the name does
    /// not). May be given several times. `-` is standard output (the rig file unless --format
    /// says otherwise).
    #[arg(short, long, value_name = "OUT", required = true)]
    pub output: Vec<PathBuf>,
    #[command(flatten)]
    #[allow(missing_docs)]
    pub export: WriterArgs,
}

/// Options of the writers.
#[derive(Debug, Args)]
#[command(next_help_heading = "Writers")]
pub struct WriterArgs {
    /// The output format, when the extension does not tell: gltf, glb, usda, povray, blender,
    /// mitsuba (or rig for the JSON rig file).
    #[arg(long, value_name = "F", value_parser = format_name)]
    pub format: Option<String>,
    /// glTF light units: standard (lux = 683 × E, what Blender's importer expects) or unitless
    /// (E as-is, the three.js convention).
    #[arg(long, value_enum, value_name = "U", default_value = "standard")]
    pub gltf_units: crate::exporters::GltfUnits,
    /// USDA light type: sphere (SphereLights at --distance) or distant (UsdLux DistantLights).
    #[arg(long, value_enum, value_name = "T", default_value = "sphere")]
    pub usd_lights: crate::exporters::UsdLights,
    /// USDA up axis: y, or z for a Z-up stage to reference the rig in (Omniverse, Unreal), as USD
    /// does not turn a referenced layer's axes into the stage's.
    #[arg(long, value_enum, value_name = "A", default_value = "y")]
    pub usd_up_axis: crate::units::UpAxis,
    /// Distance of positioned lights (USD sphere lights, POV-Ray light positions), scene units,
    /// from 1e-30 to 1e30.
    #[arg(long, value_name = "D", default_value_t = 1000.0, allow_negative_numbers = true, value_parser = distance)]
    pub distance: f64,
    /// How many fill lights carry the residual in glTF and POV-Ray (0: none, at most 4096).
    #[arg(long, value_name = "N", default_value_t = 16, allow_negative_numbers = true,
          value_parser = clap::value_parser!(u64).range(0..=crate::exporters::residual::MAX_FILL_LIGHTS as u64))]
    pub fill_lights: u64,
    /// POV-Ray: circular area lights as wide as each light, for soft shadows.
    #[arg(long)]
    pub pov_area_lights: bool,
    /// POV-Ray residual: fill (parallel fill lights), sky (an HDR sky_sphere, for radiosity) or
    /// none.
    #[arg(long, value_enum, value_name = "R", default_value = "fill")]
    pub pov_residual: crate::exporters::PovResidual,
    /// Blender script: leave the scene's world alone instead of making the residual the world.
    #[arg(long)]
    pub keep_world: bool,
    /// Width in pixels of the residual's lat-long image, even, from 4 to 4096 (height is half).
    #[arg(long, value_name = "W", default_value_t = 64, allow_negative_numbers = true, value_parser = residual_width)]
    pub residual_width: u64,
}

/// Options of `info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// The environment map (OpenEXR, Radiance .hdr or PFM) or a rig file; `-` reads it from
    /// standard input.
    #[arg(value_name = "MAP|RIG.json")]
    pub map: PathBuf,
    /// How many bright spots (of a map) or lights (of a rig, brightest first) to list.
    #[arg(long, allow_negative_numbers = true, value_name = "N", default_value_t = 5)]
    pub spots: usize,
    /// With a rig file: the map to measure it against, with the errors `compare` reports
    /// (unshadowed irradiance, occlusion, preview render, energy kept). The map is read with the
    /// projection and layer the rig records unless --projection or --layer say otherwise.
    #[arg(long = "map", value_name = "MAP")]
    pub against: Option<PathBuf>,
    /// With --map: also draw the rig against the map as a PNG, a row of compare's contact sheet:
    /// the map's preview render, the rig's, and their error heatmap.
    #[arg(long, value_name = "FILE.png", requires = "against")]
    pub preview: Option<PathBuf>,
    /// Threshold of the bright spots, τ = μ + λσ. The default 0 is the original method's τ = μ,
    /// which sets suns, lamps and windows apart; extract's default −1 makes the whole map one
    /// region.
    #[arg(long, value_name = "L", default_value_t = 0.0, allow_negative_numbers = true, value_parser = finite)]
    pub lambda: f64,
    #[command(flatten)]
    #[allow(missing_docs)]
    pub map_options: MapArgs,
}

/// Whether `path` is named as a rig file is, `.json`.
fn is_rig_name(path: &std::path::Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// A destination: the rig file itself (`None`) or a writer.
pub type Target = (PathBuf, Option<&'static dyn crate::exporters::Exporter>);

impl WriterArgs {
    /// Resolves every output's writer before anything is written, so a bad name writes nothing.
    /// A path given twice is one target, where it was first given.
    pub fn targets(&self, outputs: &[PathBuf]) -> crate::Result<Vec<Target>> {
        let mut seen = std::collections::HashSet::new();
        outputs
            .iter()
            .filter(|path| seen.insert(*path))
            .map(|path| {
                crate::output::not_a_folder(path)?;
                self.format_fits_extension(path)?;
                let is_rig = match self.format.as_deref() {
                    Some(f) => f == "rig",
                    None => crate::stdio::is_dash(path) || is_rig_name(path),
                };
                let writer = if is_rig { None } else { Some(crate::exporters::choose(path, self.format.as_deref())?) };
                if let Some(binary) = writer.filter(|w| w.is_binary() && crate::stdio::is_terminal(path)) {
                    return Err(crate::Error::invalid(format!(
                        "-o {}: {} is binary and {} is a terminal; redirect it (> rig.{}) or give -o a file name",
                        path.display(),
                        binary.name(),
                        crate::stdio::output_name(path).display(),
                        binary.info().extensions[0]
                    )));
                }
                Ok((path.clone(), writer))
            })
            .collect()
    }

    /// Refuses `--format` for an output whose extension names another format, which would give
    /// a file a name its contents belie (USDA in a .gltf); it is for outputs whose name does not
    /// say (`-`, no extension or another).
    fn format_fits_extension(&self, path: &std::path::Path) -> crate::Result<()> {
        let Some(format) = self.format.as_deref() else {
            return Ok(());
        };
        let named = if is_rig_name(path) { Some("rig") } else { crate::exporters::by_extension(path).map(|w| w.name()) };
        match named {
            Some(named) if named != format => Err(crate::Error::usage(format!(
                "-o {}: its extension says {named} and --format says {format}; --format is for outputs whose name does not \
                 say (-o -): name the file for its format",
                path.display()
            ))),
            _ => Ok(()),
        }
    }

    /// The writers' options for an output at `path`.
    pub fn options_for(&self, path: &std::path::Path) -> crate::exporters::Options {
        crate::exporters::Options {
            stem: path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "rig".into()),
            gltf_units: self.gltf_units,
            usd_lights: self.usd_lights,
            usd_up_axis: self.usd_up_axis,
            distance: self.distance,
            fill_lights: self.fill_lights as usize,
            pov_area_lights: self.pov_area_lights,
            pov_residual: self.pov_residual,
            blender_world: !self.keep_world,
            residual_width: self.residual_width as usize,
        }
    }

    /// A note for each writer option given that changes none of `targets` (`--pov-area-lights`
    /// with no .inc among them), said before the work, so that a mistaken run can be stopped.
    pub fn unread(&self, targets: &[Target]) -> Vec<String> {
        use crate::exporters::{Options, REGISTRY};
        let given = self.options_for(std::path::Path::new("rig")).changed_from(&Options::default());
        let read_by = |option: &str, writer: &dyn crate::exporters::Exporter| writer.reads().contains(&option);
        given
            .into_iter()
            .filter(|option| !targets.iter().any(|(_, writer)| writer.is_some_and(|w| read_by(option, w))))
            .map(|option| {
                let files: Vec<String> =
                    REGISTRY.iter().filter(|w| read_by(option, **w)).map(|w| format!(".{}", w.info().extensions[0])).collect();
                format!("note: {option} changes none of the outputs: it is for {} files", files.join(", "))
            })
            .collect()
    }

    /// A line for each target that leaves `rig`'s residual out (`report::left_out`).
    pub fn notes(&self, rig: &crate::rig::Rig, targets: &[Target]) -> Vec<String> {
        targets
            .iter()
            .filter_map(|(path, writer)| {
                let option = (*writer)?.leaves_out_residual(&self.options_for(path))?;
                crate::report::left_out(rig, crate::stdio::output_name(path), option)
            })
            .collect()
    }

    /// `rig` in every target's format, as files to write together and over none of `inputs`.
    pub fn files(&self, rig: &crate::rig::Rig, targets: &[Target], inputs: &[&std::path::Path]) -> crate::Result<FileSet> {
        let mut files = FileSet::reading(inputs);
        for (path, writer) in targets {
            match writer {
                None => files.add(path, rig.to_json()),
                Some(writer) => crate::exporters::add_to(&mut files, path, rig, *writer, &self.options_for(path))?,
            }
        }
        Ok(files)
    }
}

/// The most lights `--lights` asks for. The seed method's cost grows as the count squared
/// (choosing between its candidates sums over every pair of lights; each insertion visits every
/// cluster): 50 s at 30000 lights on a 1K map on 2 cores, 6.6 minutes at 100000 (BENCHMARKS).
/// `--epsilon` makes more, faster, up to [`crate::pipeline::MAX_EPSILON_LIGHTS`].
const MAX_LIGHTS: usize = 30_000;

/// A light count, 1 to [`MAX_LIGHTS`] (`--lights`).
fn light_count(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_LIGHTS).contains(&n) => Ok(n),
        _ => Err(format!("not a light count from 1 to {MAX_LIGHTS}")),
    }
}

/// `--residual-width`: even, so that the image is 2:1 as a lat-long map is (a width of 5 made a
/// 5 × 2 image, which lightrig itself would refuse to read back).
fn residual_width(s: &str) -> Result<u64, String> {
    s.trim().parse::<u64>().ok().filter(|w| (4..=4096).contains(w) && w % 2 == 0).ok_or_else(|| "not an even width from 4 to 4096".into())
}

/// An extension batch mode writes (`--formats`): the rig's json, a writer's, or png for the
/// overlay. A writer's name is answered with its extension.
fn batch_format(s: &str) -> Result<String, String> {
    use crate::exporters::{by_name, REGISTRY};
    let ext = s.trim().to_ascii_lowercase();
    let writers = REGISTRY.iter().flat_map(|w| w.info().extensions.iter().copied());
    let known: Vec<&str> = std::iter::once("json").chain(writers).chain(["png"]).collect();
    if known.contains(&ext.as_str()) {
        return Ok(ext);
    }
    let named = if ext == "rig" { Some("json") } else { by_name(&ext).map(|w| w.info().extensions[0]) };
    let hint = named.map(|e| format!("; {ext} files end in .{e}: --formats {e}")).unwrap_or_default();
    Err(format!("not an extension batch mode writes ({}){hint}", known.join(", ")))
}

/// `--format`: a format's name in any case; an extension given for one is pointed to its name.
fn format_name(s: &str) -> Result<String, String> {
    use crate::exporters::{by_extension_name, by_name, format_names};
    let name = s.trim().to_ascii_lowercase();
    if name == "rig" || by_name(&name).is_some() {
        return Ok(name);
    }
    let named = if name == "json" { Some("rig") } else { by_extension_name(&name).map(|w| w.name()) };
    let hint = named.map(|n| format!("; .{name} is {n}'s extension: --format {n}")).unwrap_or_default();
    Err(format!("not a format lightrig writes ({}){hint}", format_names()))
}

/// A finite number (`--lambda`).
fn finite(s: &str) -> Result<f64, String> {
    s.trim().parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| "not a finite number".to_string())
}

/// A finite number above zero (`--epsilon`).
fn positive(s: &str) -> Result<f64, String> {
    finite(s).ok().filter(|&x| x > 0.0).ok_or_else(|| "not a number above zero".to_string())
}

/// `--distance`, within [`crate::exporters::LIGHT_DISTANCES`].
fn distance(s: &str) -> Result<f64, String> {
    let range = crate::exporters::LIGHT_DISTANCES;
    finite(s).ok().filter(|x| range.contains(x)).ok_or_else(|| format!("not a distance from {:e} to {:e}", range.start(), range.end()))
}

/// An error between 0 and 1, as a fraction or a percentage (`--target-error` 0.02 or 2%). A bare
/// 1 or more is refused: one light meets an error of 100%, so "3" can only have meant 3%.
fn error_fraction(s: &str) -> Result<f64, String> {
    let error = match s.trim().strip_suffix('%') {
        Some(percent) => positive(percent)? / 100.0,
        None => positive(s)?,
    };
    if error >= 1.0 {
        let hint = if s.trim().ends_with('%') { String::new() } else { format!(": {s}% is {}", error / 100.0) };
        return Err(format!("not an error below 100% (a fraction, 0.03, or a percentage, 3%){hint}"));
    }
    Ok(error)
}
