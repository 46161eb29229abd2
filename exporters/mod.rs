//! Writers: one rig in, the files an artist drops into a tool out. One file per format behind
//! the [`Exporter`] trait, found by name or extension through [`REGISTRY`]. Adding a format is
//! one file and one registry line.
//!
//! Every writer converts units and axes only through `crate::units` (tabulated in
//! exporters/README.md), prints floats as shortest round-trip decimals (so the same rig gives
//! byte-identical files), and escapes every string that comes from outside for its language.

mod blender;
mod gltf;
mod mitsuba;
mod povray;
pub mod residual;
mod usda;

use crate::error::{Error, Result};
use crate::output::FileSet;
use crate::rig::Rig;
use std::path::Path;

/// What a writer produces: the main file and files it refers to by relative name (the
/// residual's lat-long image), to be written beside it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Written {
    /// The main file's bytes.
    pub main: Vec<u8>,
    /// `(file name, bytes)` of each side file.
    pub sidecars: Vec<(String, Vec<u8>)>,
}

/// glTF light units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum GltfUnits {
    /// Lux = 683 × E: Blender's importer reads sun strength = E in its default mode.
    #[default]
    Standard,
    /// E as-is (three.js and Blender's "Unitless" mode).
    Unitless,
}

/// How USDA writes lights.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum UsdLights {
    /// SphereLights at `--distance`, subtending each light's solid angle.
    #[default]
    Sphere,
    /// DistantLights exactly per the UsdLux spec (Blender's importer reads them 4× too bright).
    Distant,
}

/// How POV-Ray gets the residual.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum PovResidual {
    /// Dim parallel fill lights.
    #[default]
    Fill,
    /// An HDR sky_sphere of the residual, for scenes with radiosity.
    Sky,
    /// Leave it out.
    None,
}

/// Options every writer may read.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Base name for side files, e.g. `sunrise` gives `sunrise.residual.exr`.
    pub stem: String,
    /// glTF light units.
    pub gltf_units: GltfUnits,
    /// USDA light type.
    pub usd_lights: UsdLights,
    /// USDA stage's up axis.
    pub usd_up_axis: crate::units::UpAxis,
    /// Distance of positioned lights (USD sphere lights, POV-Ray light positions), scene units.
    pub distance: f64,
    /// Fill lights made from the residual where a target has no environment light.
    pub fill_lights: usize,
    /// POV-Ray: circular area lights sized to each light's angular diameter.
    pub pov_area_lights: bool,
    /// POV-Ray residual form.
    pub pov_residual: PovResidual,
    /// Blender script: replace the world with the residual (else leave the world alone).
    pub blender_world: bool,
    /// Width of the residual's lat-long image (height = width / 2).
    pub residual_width: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            stem: "rig".into(),
            gltf_units: GltfUnits::Standard,
            usd_lights: UsdLights::Sphere,
            usd_up_axis: crate::units::UpAxis::Y,
            distance: 1000.0,
            fill_lights: 16,
            pov_area_lights: false,
            pov_residual: PovResidual::Fill,
            blender_world: true,
            residual_width: 64,
        }
    }
}

/// The distances lights may be placed at: nearer than 0 they would sit at the origin or behind
/// it, and a USD sphere light's radius, a small fraction of the distance, is a 32-bit float,
/// which past these bounds underflows or overflows (1e300 wrote a radius USD reads as inf).
pub const LIGHT_DISTANCES: std::ops::RangeInclusive<f64> = 1e-30..=1e30;

impl Options {
    /// The options in which these differ from `base`, by their command-line names (the names
    /// [`Exporter::reads`] gives); the stem is no option.
    pub fn changed_from(&self, base: &Options) -> Vec<&'static str> {
        [
            ("--gltf-units", self.gltf_units != base.gltf_units),
            ("--usd-lights", self.usd_lights != base.usd_lights),
            ("--usd-up-axis", self.usd_up_axis != base.usd_up_axis),
            ("--distance", self.distance != base.distance),
            ("--fill-lights", self.fill_lights != base.fill_lights),
            ("--pov-area-lights", self.pov_area_lights != base.pov_area_lights),
            ("--pov-residual", self.pov_residual != base.pov_residual),
            ("--keep-world", self.blender_world != base.blender_world),
            ("--residual-width", self.residual_width != base.residual_width),
        ]
        .into_iter()
        .filter_map(|(option, changed)| changed.then_some(option))
        .collect()
    }

    /// `distance`, refused outside [`LIGHT_DISTANCES`] (NaN included).
    pub fn light_distance(&self) -> Result<f64> {
        if LIGHT_DISTANCES.contains(&self.distance) {
            Ok(self.distance)
        } else {
            let (nearest, farthest) = LIGHT_DISTANCES.into_inner();
            Err(Error::invalid(format!("the light distance must be from {nearest:e} to {farthest:e}, not {}", self.distance)))
        }
    }

    /// The stem made only of `[A-Za-z0-9._-]`, so that a name made from it needs no escaping in
    /// any target (USD asset paths cannot escape `@`).
    pub fn safe_stem(&self) -> String {
        self.stem.chars().map(|c| if c.is_ascii_alphanumeric() || "._-".contains(c) { c } else { '_' }).collect()
    }

    /// The name of the residual image beside the main file.
    pub fn residual_image_name(&self) -> String {
        format!("{}.residual.exr", self.safe_stem())
    }
}

/// A name for each of the rig's lights in a target that refuses a name twice (a USD prim, a
/// Mitsuba id): `name_of` its id, or, when an earlier light or `reserved` (the residual's own
/// name there) has that name already, the first free one of `_2`, `_3`, ... after it. An
/// edited rig's ids ("Key light" and "Key_light", or "residual") can meet so.
pub fn light_names(rig: &Rig, reserved: &str, name_of: impl Fn(&str) -> String) -> Vec<String> {
    let mut taken = std::collections::HashSet::from([reserved.to_string()]);
    let mut names = Vec::with_capacity(rig.lights.len());
    for light in &rig.lights {
        let base = name_of(&light.id);
        let name = std::iter::once(base.clone()).chain((2..).map(|n| format!("{base}_{n}"))).find(|n| !taken.contains(n));
        let name = name.expect("some suffix is free");
        taken.insert(name.clone());
        names.push(name);
    }
    names
}

/// `value`, light `id`'s `quantity` in `format`'s units, refused unless it fits the 32-bit float
/// that format keeps it in (glTF, USD, Mitsuba and Blender do; POV-Ray keeps doubles): past
/// f32's largest, 3.4e38, a glTF file would hold null and the others an infinity. A map with a
/// corrupt texel near that largest value makes such a light; real suns are 1e5–1e6.
pub(crate) fn fits_f32(value: f64, format: &str, id: &str, quantity: &str) -> Result<()> {
    if (value as f32).is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(format!(
            "light {id:?}: its {quantity}, {value:.3e}, is past the largest 32-bit float ({:.3e}), which {format} keeps it in; \
             the map's values are too large for {format}",
            f32::MAX
        )))
    }
}

/// [`fits_f32`] for every light's irradiance, in a format that keeps E as it is (Mitsuba's
/// directional emitters, Blender's sun strength and colour).
fn irradiance_fits_f32(rig: &Rig, format: &str) -> Result<()> {
    rig.lights.iter().try_for_each(|l| fits_f32(l.irradiance.into_iter().fold(0.0, f64::max), format, &l.id, "irradiance"))
}

/// What names a writer: for `--format`, for extensions, for `--help`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FormatInfo {
    /// Short name used by `--format`.
    pub name: &'static str,
    /// File extensions, without the dot, that select this writer.
    pub extensions: &'static [&'static str],
    /// One line for `--help`.
    pub description: &'static str,
    /// The format's own name, whichever tool wrote the file: "glTF", "USD".
    pub family: &'static str,
    /// What every file it writes begins with, whatever the rig and options: how [`recognise`]
    /// knows one handed to lightrig.
    pub begins_with: &'static [u8],
}

/// A writer of one target format.
pub trait Exporter: Sync {
    /// Its names.
    fn info(&self) -> FormatInfo;
    /// Writes `rig`.
    fn write(&self, rig: &Rig, options: &Options) -> Result<Written>;
    /// The options its files depend on, by their command-line names ([`Options::changed_from`]):
    /// one given for no output that reads it is said to change nothing.
    fn reads(&self) -> &'static [&'static str];
    /// Short name used by `--format`.
    fn name(&self) -> &'static str {
        self.info().name
    }
    /// The option in `options` that makes this writer leave the residual out of its files, if
    /// any: the run then says so, with the share of the map's light that is missing.
    fn leaves_out_residual(&self, _options: &Options) -> Option<&'static str> {
        None
    }
    /// Whether its files are binary, which a terminal would show as garbage.
    fn is_binary(&self) -> bool {
        false
    }
}

/// Every writer, in `--help` order.
pub static REGISTRY: &[&dyn Exporter] = &[
    &gltf::Gltf { binary: false },
    &gltf::Gltf { binary: true },
    &usda::Usda,
    &povray::PovRay,
    &blender::BlenderScript,
    &mitsuba::Mitsuba,
];

/// The writer named `name`.
pub fn by_name(name: &str) -> Option<&'static dyn Exporter> {
    REGISTRY.iter().copied().find(|e| e.name() == name)
}

/// The formats `--format` takes, as it lists them: `rig`, the JSON rig file (no writer's), then
/// each writer's name.
pub fn format_names() -> String {
    std::iter::once("rig").chain(REGISTRY.iter().map(|e| e.name())).collect::<Vec<_>>().join(", ")
}

/// A file in a format lightrig writes, handed to `export`, `info` or `extract` in place of a rig
/// file or a map: the error says what it is, and what to give instead.
pub struct Recognised {
    /// The writer of its format.
    pub format: &'static dyn Exporter,
    /// Whether the file names lightrig as what wrote it: a glTF or USD file from another tool
    /// begins as lightrig's do, and has no rig file or map behind it.
    pub by_lightrig: bool,
}

impl Recognised {
    /// What the file is, handed over as a rig file.
    pub fn not_a_rig(&self) -> String {
        if self.by_lightrig {
            format!(
                "{}, which it writes but does not read back: give the rig file it was written from (extract -o NAME.json writes \
                 one)",
                self.lightrigs()
            )
        } else {
            let family = self.format.info().family;
            format!(
                "a {family} file, not a rig file: lightrig writes {family} but reads rig files (extract -o NAME.json writes one; \
                 README.md's \"The rig file\" shows one written by hand)"
            )
        }
    }

    /// What the file is, handed over as a map.
    pub fn not_a_map(&self) -> String {
        if self.by_lightrig {
            format!("{}, not a map: give the map it was written from", self.lightrigs())
        } else {
            format!("a {} file, not a map: lightrig reads OpenEXR, Radiance HDR and PFM maps", self.format.info().family)
        }
    }

    fn lightrigs(&self) -> String {
        format!("a file in lightrig's {0} format (--format {0})", self.format.name())
    }
}

/// What `bytes` are, if they are in a format lightrig writes: by how the writer's files begin,
/// or for glTF, by the `asset` every glTF file has (another tool's may be minified).
pub fn recognise(bytes: &[u8]) -> Option<Recognised> {
    let format = REGISTRY.iter().copied().find(|e| bytes.starts_with(e.info().begins_with)).or_else(|| {
        // `asset` is in every glTF file and in no rig file.
        #[derive(serde::Deserialize)]
        struct Gltf {
            asset: Option<serde::de::IgnoredAny>,
        }
        let gltf = serde_json::from_slice::<Gltf>(bytes).is_ok_and(|gltf| gltf.asset.is_some());
        gltf.then(|| by_name("gltf").expect("a glTF writer"))
    })?;
    // Every writer names lightrig in its file (glTF's generator, USD's doc, a comment).
    let by_lightrig = bytes.windows(b"lightrig".len()).any(|w| w == b"lightrig");
    Some(Recognised { format, by_lightrig })
}

/// The writer for `path`'s extension.
pub fn by_extension(path: &Path) -> Option<&'static dyn Exporter> {
    by_extension_name(&path.extension()?.to_str()?.to_ascii_lowercase())
}

/// The writer whose files end in `.ext` (lower case, without the dot).
pub fn by_extension_name(ext: &str) -> Option<&'static dyn Exporter> {
    REGISTRY.iter().copied().find(|e| e.info().extensions.contains(&ext))
}

/// Picks the writer for `path` (by `format` if given, else by extension).
pub fn choose(path: &Path, format: Option<&str>) -> Result<&'static dyn Exporter> {
    match format {
        Some(f) => by_name(f).ok_or_else(|| Error::usage(format!("unknown format {f:?}; known: {}", format_names()))),
        None => by_extension(path).ok_or_else(|| {
            if crate::output::is_png(path) {
                Error::usage(format!(
                    "{}: a PNG of a rig is the rig drawn on its map, which `extract MAP --overlay FILE.png` writes \
                     (`--formats png` in batch mode)",
                    path.display()
                ))
            } else if let Some(hint) = near_miss(path) {
                Error::usage(format!("{}: {hint}", path.display()))
            } else {
                Error::usage(format!("{}: cannot tell the format from the extension; use --format ({})", path.display(), format_names()))
            }
        }),
    }
}

/// What to name a file given an extension of a target lightrig writes in another form (binary
/// USD, a POV-Ray scene, a Blender file).
fn near_miss(path: &Path) -> Option<&'static str> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    Some(match ext.as_str() {
        // USD reads a .usd as text or binary, whichever it holds; a .usdc must be binary.
        "usd" => "lightrig writes USD as text: name it .usda, or give --format usda for the text in a .usd, which USD reads as either",
        "usdc" | "usdz" => "lightrig writes USD as text: name it .usda (a stage references or sublayers a .usda as it does a .usd)",
        "pov" => "lightrig writes POV-Ray include files: name it .inc and #include it from the .pov scene",
        "blend" => "lightrig writes a Blender script: name it .py and run it in Blender (or use the add-on's button)",
        _ => return None,
    })
}

/// Adds `rig` as written by `exporter` for `path` to `files`: side files first, then the main
/// file, so a reader never sees a main file whose side files are missing.
pub fn add_to(files: &mut FileSet, path: &Path, rig: &Rig, exporter: &dyn Exporter, options: &Options) -> Result<()> {
    let written = exporter.write(rig, options).map_err(|e| e.in_file(crate::stdio::output_name(path)))?;
    if crate::stdio::is_stream(path) && !written.sidecars.is_empty() {
        let name = crate::stdio::output_name(path).display();
        return Err(Error::invalid(format!(
            "{name}: {} output puts the residual in an image beside its file, and {name} is not a file in a folder; \
             give -o a file name",
            exporter.name()
        )));
    }
    let dir = path.parent().unwrap_or(Path::new(""));
    for (name, bytes) in written.sidecars {
        let side = dir.join(&name);
        if files.is_input(&side) {
            return Err(Error::invalid(format!(
                "{} output puts the residual in {name} beside it, and that is the input: name the output otherwise",
                exporter.name()
            ))
            .in_file(path));
        }
        files.add(&side, bytes);
    }
    files.add(path, written.main);
    Ok(())
}

/// `s` as a double-quoted string literal of a C-like scene language (POV-Ray's, USDA's): quote,
/// backslash, newline, carriage return and tab escaped with a backslash as C escapes them, any
/// other character as `other` writes it, by what the language reads.
pub(crate) fn c_quoted(s: &str, other: impl Fn(char, &mut String)) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c => other(c, &mut out),
        }
    }
    out.push('"');
    out
}

/// Shortest round-trip decimal of a float (Rust's `Display` and `LowerExp` both are), with an
/// exponent from 1e15 on: USD reads digits without a point as an integer, and past 64 bits
/// warns ("consider exponential notation"); POV-Ray and Mitsuba read "3.4e27" as well.
pub(crate) fn num(x: f64) -> String {
    let s = if x.abs() < 1e15 { format!("{x}") } else { format!("{x:e}") };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}
