//! Stage 1, load: a file on disk becomes an [`EnvMap`], a lat-long map of linear Rec. 709 RGB
//! radiance in the rig frame (converted from the primaries a file names, [`primaries`]), with
//! negative and non-finite samples set to zero and accounted for.
//!
//! The format is found from the file's magic bytes, never its name. Sizes are checked against
//! [`Limits`] from the header, before any pixel is allocated. Square light probes (angular or
//! mirror-ball, [`probe`]) and cube maps ([`cube`]) are resampled onto a lat-long grid with
//! their energy conserved exactly ([`resample`]).

pub mod cube;
mod exr;
mod hdr;
pub mod pfm;
pub mod primaries;
pub mod probe;
pub mod resample;

use crate::error::{Error, Result};
use crate::sphere::{LatLong, TexelTable};
use primaries::{Chromaticities, Primaries};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::Path;

/// File formats lightrig reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// OpenEXR.
    Exr,
    /// Radiance RGBE.
    Hdr,
    /// Portable Float Map.
    Pfm,
}

impl Format {
    /// The format whose magic bytes start `bytes`.
    pub fn sniff(bytes: &[u8]) -> Result<Self> {
        if bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
            Ok(Format::Exr)
        } else if hdr::is_radiance(bytes) {
            Ok(Format::Hdr)
        } else if bytes.starts_with(b"PF") || bytes.starts_with(b"Pf") {
            Ok(Format::Pfm)
        } else if bytes.is_empty() {
            Err(Error::invalid("empty: no image to read"))
        } else if let Some(kind) = other_image(bytes) {
            Err(Error::unsupported(format!("{kind}: lightrig reads OpenEXR, Radiance HDR and PFM maps")))
        } else if let Some(recognised) = crate::exporters::recognise(bytes) {
            Err(Error::invalid(recognised.not_a_map()))
        } else if is_json(bytes) {
            Err(Error::invalid(
                "JSON text, not a map: a rig file is written in a tool's format by `lightrig export` and described by \
                 `lightrig info`",
            ))
        } else {
            Err(Error::invalid("not an OpenEXR, Radiance HDR or PFM file (unknown magic bytes)"))
        }
    }

    /// Human name of the format.
    pub fn name(self) -> &'static str {
        match self {
            Format::Exr => "OpenEXR",
            Format::Hdr => "Radiance HDR",
            Format::Pfm => "PFM",
        }
    }
}

/// What an image lightrig does not read is, by its magic bytes: the formats a map is often
/// mistaken for (a panorama saved as 8-bit, a real-time engine's texture), named in the error.
fn other_image(bytes: &[u8]) -> Option<&'static str> {
    let kinds: [(&[u8], &str); 8] = [
        (b"\x89PNG\r\n\x1a\n", "a PNG image"),
        (b"\xff\xd8\xff", "a JPEG image"),
        (b"II*\0", "a TIFF image"),
        (b"MM\0*", "a TIFF image"),
        (b"GIF8", "a GIF image"),
        (b"\xabKTX 20\xbb", "a KTX 2 texture"),
        (b"\xabKTX 11\xbb", "a KTX texture"),
        (b"DDS ", "a DDS texture"),
    ];
    let webp = bytes.starts_with(b"RIFF") && bytes.get(8..12) == Some(b"WEBP");
    kinds.iter().find(|(magic, _)| bytes.starts_with(magic)).map(|&(_, kind)| kind).or(webp.then_some("a WebP image"))
}

/// Whether `first`, the first bytes of a file, may begin a map, a rig file or a file a writer
/// writes (named in the error on it): not an image of another kind, named by its first bytes
/// alone, nor bytes that begin nothing lightrig knows.
pub fn may_begin_a_known_file(first: &[u8]) -> bool {
    let text = first.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(first);
    Format::sniff(first).is_ok()
        || is_json(first)
        || text.iter().all(u8::is_ascii_whitespace)
        || crate::exporters::recognise(first).is_some()
}

/// True when `bytes` are a JSON object, as a rig file is: the one file lightrig reads that is
/// not a map. A UTF-8 byte-order mark and white space may come first.
pub fn is_json(bytes: &[u8]) -> bool {
    let text = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    text.iter().find(|b| !b.is_ascii_whitespace()) == Some(&b'{')
}

/// How the image covers the sphere.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Projection {
    /// Equirectangular, width = 2 × height, top row = zenith.
    Latlong,
    /// Debevec's angular map: a disk whose radius is proportional to the angle from the view
    /// direction, 180° at the rim.
    Angular,
    /// A photo of a chrome ball, seen from far away.
    Mirrorball,
    /// OpenEXR's cube-face map: six square faces stacked top to bottom, +X, −X, +Y, −Y, +Z, −Z
    /// (the image N wide, 6N high), as `exrenvmap` writes it.
    Cube,
}

impl Projection {
    /// Human name of the projection.
    pub fn name(self) -> &'static str {
        match self {
            Projection::Latlong => "lat-long",
            Projection::Angular => "angular",
            Projection::Mirrorball => "mirror ball",
            Projection::Cube => "cube map",
        }
    }
}

/// Bounds on what a file may ask us to allocate.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Largest accepted `width × height`.
    pub max_pixels: u64,
}

impl Default for Limits {
    /// 16384 × 8192 texels: a 16K map, 1.5 GiB of RGB floats.
    fn default() -> Self {
        Limits { max_pixels: 16384 * 8192 }
    }
}

impl Limits {
    /// Refuses empty images and images larger than the limit, before allocation.
    pub fn check(&self, width: usize, height: usize) -> Result<()> {
        if width == 0 || height == 0 {
            return Err(Error::invalid(format!("image has no pixels ({width}x{height})")));
        }
        // Headers can claim any size: a product that overflows is over every limit.
        let pixels = (width as u64).saturating_mul(height as u64);
        if pixels > self.max_pixels {
            return Err(Error::invalid(format!(
                "image of {width}x{height} pixels is over the limit of {} pixels (--max-pixels)",
                self.max_pixels
            )));
        }
        Ok(())
    }
}

/// Decoded pixels in the file's own layout, top row first.
#[derive(Clone, Debug)]
pub struct RawImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Linear RGB, row-major from the top.
    pub pixels: Vec<[f32; 3]>,
    /// The OpenEXR layer read, when not the file's own R, G, B.
    pub layer: Option<String>,
    /// Every colour layer of an OpenEXR file as messages name them ([`OWN_LAYER`] has no name
    /// for `--layer`); empty for other formats.
    pub layers: Vec<String>,
    /// The RGB primaries the file names, if it names any (`pixels` are in them).
    pub primaries: Option<Chromaticities>,
    /// The projection the file declares (OpenEXR's `envmap` attribute), if it declares one.
    pub projection: Option<Projection>,
    /// What the header says that could be read otherwise, and was read as [`Reading`] says.
    pub readings: Vec<Reading>,
}

/// Something a file's header says that tools read one way or another, and how lightrig read it;
/// `info`, `extract` and batch mode say each, in these words.
#[derive(Clone, Debug, PartialEq)]
pub enum Reading {
    /// An OpenEXR data window that is not its display window, described: the pixels are the
    /// data window's, stretched over the sphere, as Blender 5.0 shows them.
    Window(String),
    /// The product of a Radiance header's `EXPOSURE=` lines, when it is not 1: what its writer
    /// multiplied the pixels by. Blender 5.0 shows the pixels as stored (measured), and so
    /// lightrig reads them, that rig and world agree.
    Exposure(f32),
    /// The product of a Radiance header's `COLORCORR=` lines, when it is not 1 1 1: what its
    /// writer multiplied each channel by. Read as stored, as Blender 5.0 does (measured), for the
    /// same reason.
    ColorCorrection([f32; 3]),
    /// A PFM header's scale, when its magnitude is not 1. Its sign is the byte order; pbrt-v4
    /// and Mitsuba 3 multiply the samples by its magnitude (pbrt-v4's `ReadPFM`; measured in
    /// Mitsuba 3.9), as Netpbm's description of the format says, and so does lightrig.
    Scale(f64),
}

impl Reading {
    /// The name of its line in `info`.
    pub fn label(&self) -> &'static str {
        match self {
            Reading::Window(_) => "window",
            Reading::Exposure(_) => "exposure",
            Reading::ColorCorrection(_) => "colorcorr",
            Reading::Scale(_) => "scale",
        }
    }
}

impl std::fmt::Display for Reading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Reading::Window(window) => write!(f, "{window}, read as the data window alone, as Blender reads it"),
            Reading::Exposure(e) => {
                write!(f, "Radiance EXPOSURE={e} (its pixels were multiplied by {e} when written), read as stored, as Blender reads it")
            }
            Reading::ColorCorrection([r, g, b]) => write!(
                f,
                "Radiance COLORCORR={r} {g} {b} (its channels were multiplied by {r}, {g} and {b} when written), read as stored, \
                 as Blender reads it"
            ),
            Reading::Scale(scale) => {
                write!(f, "PFM scale {scale}: its samples multiplied by {}, as pbrt and Mitsuba read them", scale.abs())
            }
        }
    }
}

/// How messages name an OpenEXR file's own R, G, B among its layers (they have no layer name).
pub const OWN_LAYER: &str = "(the file's own R, G, B)";

/// A lat-long environment map of radiance in the rig frame.
#[derive(Clone, Debug)]
pub struct EnvMap {
    /// Texel grid; its geometry lives in [`crate::sphere`].
    pub grid: LatLong,
    /// Linear RGB radiance, row-major from the top row; finite and non-negative.
    pub pixels: Vec<[f32; 3]>,
    /// The grid's texel directions and solid angles, computed once.
    table: TexelTable,
}

impl EnvMap {
    /// A map of `width × height` texels from row-major pixels.
    pub fn new(width: usize, height: usize, pixels: Vec<[f32; 3]>) -> Self {
        assert_eq!(pixels.len(), width * height, "pixel count must match the grid");
        let grid = LatLong::new(width, height);
        EnvMap { grid, pixels, table: grid.table() }
    }

    /// Texel directions and solid angles without per-texel trigonometry.
    pub fn table(&self) -> &TexelTable {
        &self.table
    }

    /// Luminance energy Y·Ω of texel `i` (row-major), the weight every clustering and metric uses.
    #[inline]
    pub fn texel_energy(&self, i: usize) -> f64 {
        crate::units::luminance(self.pixels[i].map(f64::from)) * self.table.solid_angle(i / self.grid.width)
    }

    /// Σ L·Ω per channel: the map's energy (irradiance units, as in REFERENCE.md).
    pub fn energy(&self) -> [f64; 3] {
        self.energy_of(|x, y| self.pixels[self.grid.index(x, y)])
    }

    /// Σ L·Ω per channel of `radiance_of(x, y)` over this map's grid (the residual's energy is
    /// the map's with the lights' texels zeroed). Rows are summed in parallel, then in row
    /// order, so the total does not depend on the thread count.
    pub fn energy_of(&self, radiance_of: impl Fn(usize, usize) -> [f32; 3] + Sync) -> [f64; 3] {
        use rayon::prelude::*;
        let grid = self.grid;
        let rows: Vec<[f64; 3]> = (0..grid.height)
            .into_par_iter()
            .map(|y| {
                let mut sum = [0.0f64; 3];
                for x in 0..grid.width {
                    let l = radiance_of(x, y);
                    for c in 0..3 {
                        sum[c] += l[c] as f64;
                    }
                }
                sum.map(|s| s * grid.texel_solid_angle(y))
            })
            .collect();
        rows.iter().fold([0.0; 3], |a, r| [a[0] + r[0], a[1] + r[1], a[2] + r[2]])
    }
}

/// What sanitising the samples changed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Clamped {
    /// Pixels with at least one negative or non-finite channel, now zero in those channels but
    /// the +∞ ones (`infinite`).
    pub pixels: u64,
    /// Of those, pixels with a NaN or infinite channel.
    pub non_finite: u64,
    /// Of those, pixels with a +∞ channel, read as that channel's brightest finite value on the
    /// map (what they held is at least that) rather than as zero.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub infinite: u64,
    /// Luminance energy removed (|negative samples|·Ω, finite ones) over the map's energy after
    /// clamping; 0 when nothing was clamped.
    pub energy_fraction: f64,
}

/// Where a map came from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Source {
    /// The path as given.
    pub path: String,
    /// SHA-256 of the file's bytes, lowercase hex.
    pub sha256: String,
    /// File format.
    pub format: Format,
    /// Width of the file's image.
    pub width: usize,
    /// Height of the file's image.
    pub height: usize,
    /// Projection of the file's image.
    pub projection: Projection,
    /// The OpenEXR layer read, when not the file's own R, G, B ("ViewLayer.Combined").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layer: Option<String>,
    /// The RGB primaries the file's values were converted from to linear Rec. 709, when not
    /// Rec. 709 ("ACEScg (AP1)", or their xy values).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub primaries: Option<String>,
}

/// A loaded map with its provenance and what sanitising did.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The lat-long map.
    pub map: EnvMap,
    /// Where it came from.
    pub source: Source,
    /// What was set to zero.
    pub clamped: Clamped,
    /// Every colour layer the file holds (OpenEXR; empty for other formats), the one read among
    /// them.
    pub layers: Vec<String>,
    /// What the header says that could be read otherwise ([`RawImage::readings`]).
    pub readings: Vec<Reading>,
}

impl Loaded {
    /// How the file was read where it says it could be read otherwise, a sentence each.
    pub fn read_as(&self) -> impl Iterator<Item = String> + '_ {
        self.readings.iter().map(Reading::to_string)
    }
}

/// Loading options.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// The projection; `None` takes the one an OpenEXR file declares, else lat-long for 2:1
    /// images, and refuses anything else.
    pub projection: Option<Projection>,
    /// Size limits.
    pub limits: Limits,
    /// The OpenEXR layer to read (`--layer`); `None` takes the file's own R, G, B or its one
    /// obvious layer (`exr::colour_layer`).
    pub layer: Option<String>,
    /// The primaries of the map's values, converted from to linear Rec. 709.
    pub primaries: Primaries,
}

/// The width and height of the image at `path` that [`load`] would read, from its header alone.
pub fn dimensions(path: &Path, options: &LoadOptions) -> Result<(usize, usize)> {
    use std::io::Read;
    let mut head = Vec::new();
    std::fs::File::open(path)?.take(1 << 20).read_to_end(&mut head)?;
    match Format::sniff(&head)? {
        Format::Exr => exr::dimensions(&head, options.layer.as_deref()),
        Format::Hdr => hdr::dimensions(&head),
        Format::Pfm => pfm::dimensions(&head),
    }
}

/// Reads, decodes, sanitises and (for probes) resamples the map at `path`, or on standard input
/// for `-`. Errors name the file.
pub fn load(path: &Path, options: &LoadOptions) -> Result<Loaded> {
    load_read(path, &crate::stdio::read(path)?, options)
}

/// [`load`] of the `bytes` already read from `path` (by a command that looked at them first).
pub fn load_read(path: &Path, bytes: &[u8], options: &LoadOptions) -> Result<Loaded> {
    load_bytes(bytes, &path.to_string_lossy(), options).map_err(|e| e.in_file(crate::stdio::input_name(path)))
}

/// [`load`] from bytes in memory; `path` is only recorded.
pub fn load_bytes(bytes: &[u8], path: &str, options: &LoadOptions) -> Result<Loaded> {
    let format = Format::sniff(bytes)?;
    // The file's hash needs no decoded pixel: it runs on another core, beside the decoding.
    let (sha256, raw) = rayon::join(|| hex(&Sha256::digest(bytes)), || decode(format, bytes, options));
    let mut raw = raw?;
    let (layers, readings) = (raw.layers.clone(), raw.readings.clone());
    // A map of the wrong shape may be a cropped OpenEXR: say which window its size is.
    let shape_error = |message: String| match readings.iter().find(|r| matches!(r, Reading::Window(_))) {
        Some(window) => Error::invalid(format!("{message} ({window})")),
        None => Error::invalid(message),
    };
    let projection = match options.projection.or(raw.projection) {
        Some(p) => p,
        None if raw.width == 2 * raw.height || (raw.width, raw.height) == (1, 1) => Projection::Latlong,
        None if raw.width == raw.height => {
            return Err(shape_error(format!("square image ({0}x{0}): say what it is with --projection angular or mirrorball", raw.width)))
        }
        None if raw.height == 6 * raw.width => {
            return Err(shape_error(format!(
                "image of six squares stacked ({}x{}): if it is a cube map in OpenEXR's layout (+X, −X, +Y, −Y, +Z, −Z \
                 from the top), say --projection cube",
                raw.width, raw.height
            )))
        }
        None => {
            // The cube layouts game engines ship, which lightrig does not read.
            let layout = match (raw.width, raw.height) {
                (w, h) if 3 * w == 4 * h => " (the shape of a cube map's horizontal cross, which lightrig does not read)",
                (w, h) if 4 * w == 3 * h => " (the shape of a cube map's vertical cross, which lightrig does not read)",
                (w, h) if w == 6 * h => " (the shape of a cube map's faces side by side, which lightrig does not read)",
                _ => "",
            };
            return Err(shape_error(format!("a lat-long map must be 2:1, this one is {}x{}{layout}", raw.width, raw.height)));
        }
    };
    // After the shape is known good: a refused map is not converted first.
    let primaries = match options.primaries.of(raw.primaries) {
        Some(named) => named.to_rec709()?.map(|to_rec709| {
            primaries::convert(&mut raw.pixels, &to_rec709);
            named.describe()
        }),
        None => None,
    };
    let source = Source {
        path: path.to_string(),
        sha256,
        format,
        width: raw.width,
        height: raw.height,
        projection,
        layer: raw.layer.clone(),
        primaries,
    };
    let (map, clamped) = match projection {
        Projection::Latlong => {
            // A single pixel is a uniform environment: the 2×1 lat-long of that colour.
            let raw = if (raw.width, raw.height) == (1, 1) {
                RawImage { width: 2, height: 1, pixels: vec![raw.pixels[0]; 2], ..raw }
            } else {
                raw
            };
            if raw.width != 2 * raw.height {
                return Err(shape_error(format!("a lat-long map must be 2:1, this one is {}x{}", raw.width, raw.height)));
            }
            let mut map = EnvMap::new(raw.width, raw.height, raw.pixels);
            // Solid angles from the table: two sines per texel were a tenth of a 4K decode.
            let (table, width) = (&map.table, map.grid.width);
            let clamped = sanitize(&mut map.pixels, |i| table.solid_angle(i / width))?;
            (map, clamped)
        }
        Projection::Angular | Projection::Mirrorball => {
            if raw.width != raw.height {
                return Err(shape_error(format!(
                    "{} probe must be square, this one is {}x{}",
                    if projection == Projection::Angular { "an angular" } else { "a mirror-ball" },
                    raw.width,
                    raw.height
                )));
            }
            resampled(&probe::Probe::new(projection, raw.width), raw.width, raw.pixels)?
        }
        Projection::Cube => {
            if raw.height != 6 * raw.width {
                let declared = if options.projection.is_none() { " (the file's envmap attribute says so)" } else { "" };
                return Err(shape_error(format!(
                    "a cube map is six square faces stacked, N wide and 6N high{declared}; this one is {}x{}",
                    raw.width, raw.height
                )));
            }
            let cube = cube::CubeMap::new(raw.width);
            resampled(&cube, cube.latlong_width(), raw.pixels)?
        }
    };
    Ok(Loaded { map, source, clamped, layers, readings })
}

/// A map of another projection, sanitised with its pixels' solid angles and resampled onto a
/// lat-long grid `width` wide.
fn resampled(source: &impl resample::Projected, width: usize, mut pixels: Vec<[f32; 3]>) -> Result<(EnvMap, Clamped)> {
    let solid_angles = source.pixel_solid_angles();
    let clamped = sanitize(&mut pixels, |i| solid_angles[i])?;
    Ok((resample::to_latlong(source, width, &pixels, &solid_angles), clamped))
}

fn decode(format: Format, bytes: &[u8], options: &LoadOptions) -> Result<RawImage> {
    if let (Some(_), Format::Hdr | Format::Pfm) = (&options.layer, format) {
        return Err(Error::invalid(format!("--layer: a {} file has no layers, only OpenEXR files do", format.name())));
    }
    let limits = &options.limits;
    // The decoders are written not to panic, but a library bug must not take a batch down:
    // a panic becomes an error for this one file.
    let run = || match format {
        Format::Exr => exr::decode(bytes, limits, options.layer.as_deref()),
        Format::Hdr => hdr::decode(bytes, limits),
        Format::Pfm => pfm::decode(bytes, limits),
    };
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(run))
        .unwrap_or_else(|_| Err(Error::invalid(format!("the {} decoder failed on this file", format.name()))))
}

/// Sets negative and NaN channels to zero (real maps have DWAB ringing, ../shared/hdri/README.md)
/// and reports how much luminance energy that removed; reads a +∞ channel, a value past what the
/// file could hold (a half-float sun past 65504), as the brightest finite value of that channel
/// on the sphere, the least it held, rather than as a black hole where the sun is; refuses a map
/// that this leaves without light.
fn sanitize(pixels: &mut [[f32; 3]], solid_angle: impl Fn(usize) -> f64) -> Result<Clamped> {
    let mut clamped = Clamped::default();
    let mut removed = 0.0f64;
    let mut kept = 0.0f64;
    let mut brightest = [0.0f32; 3];
    let mut overflowed = Vec::new();
    for (i, p) in pixels.iter_mut().enumerate() {
        let omega = solid_angle(i);
        let bad = p.iter().any(|c| !(c.is_finite() && *c >= 0.0));
        if bad {
            clamped.pixels += 1;
            if p.iter().any(|c| !c.is_finite()) {
                clamped.non_finite += 1;
            }
            if p.contains(&f32::INFINITY) {
                clamped.infinite += 1;
            }
            let mut negative = [0.0f64; 3];
            for c in 0..3 {
                if p[c].is_finite() && p[c] < 0.0 {
                    negative[c] = -(p[c] as f64);
                }
                if p[c] == f32::INFINITY {
                    overflowed.push((i, c));
                }
                if !(p[c].is_finite() && p[c] >= 0.0) {
                    p[c] = 0.0;
                }
            }
            removed += crate::units::luminance(negative) * omega;
        }
        // Texels off the sphere (a probe's corners) hold no light, so set no brightest value.
        if omega > 0.0 {
            brightest = std::array::from_fn(|c| brightest[c].max(p[c]));
        }
        kept += crate::units::luminance(p.map(f64::from)) * omega;
    }
    for (i, c) in overflowed {
        pixels[i][c] = brightest[c];
        let mut channel = [0.0; 3];
        channel[c] = f64::from(brightest[c]);
        kept += crate::units::luminance(channel) * solid_angle(i);
    }
    // What clamping left must hold light, for the fraction to be one, and for the map to be one
    // rather than a corrupt file (every pixel negative or NaN).
    if clamped.pixels > 0 && kept == 0.0 {
        return Err(Error::invalid(format!(
            "the map holds no light once its negative and non-finite values are clamped to zero ({} of its {})",
            clamped.pixels,
            crate::report::count(pixels.len(), "pixel")
        )));
    }
    clamped.energy_fraction = if removed > 0.0 { removed / kept } else { 0.0 };
    Ok(clamped)
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
