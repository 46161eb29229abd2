//! OpenEXR reader, on the `exr` crate: every compression it decodes (DWAA/DWAB included), half
//! or float samples, and either R, G, B channels or a single luminance channel Y (with RY and
//! BY beside it, refused by name) — the file's own, or one layer's of a multilayer or
//! multi-part file (`colour_layer`), by name with `--layer`. The `chromaticities` attribute
//! (else a linear `colorInteropID`) says which RGB primaries the samples are in, the `envmap`
//! attribute which projection (lat-long or cube) the image is in.
//!
//! The header is read first so that the size limit is checked before any pixel is allocated, and
//! the samples are collected straight into the interleaved buffer (no per-channel copies).

use super::{primaries, primaries::Chromaticities, Limits, RawImage, Reading};
use crate::error::{Error, Result};
use exr::block::{chunk::TileCoordinates, BlockIndex, UncompressedBlock};
use exr::image::read::image::{LayersReader, ReadLayers};
use exr::image::read::layers::{ChannelsReader, ReadChannels};
use exr::meta::attribute::{AttributeValue, EnvironmentMap};
use exr::meta::header::Header;
use exr::prelude::{read, ReadSpecificChannel};
use std::io::Cursor;

/// Which colour channels a layer holds.
#[derive(Clone, Copy, PartialEq)]
enum Layout {
    Rgb,
    Luminance,
    /// Y with RY and BY, as OpenEXR's RgbaOutputFile writes its YC modes (chroma subsampled
    /// 2 × 2, which the exr crate does not read): refused, as Y alone would lose the colour.
    LuminanceChroma,
}

/// A layer whose colour can be read: its part, the prefix of its channels' names ("" for the
/// file's own R, G, B; "ViewLayer.Combined." in Blender's multilayer renders), its layout and
/// the channels its colour is read from, as the file spells them (R, G, B, or Y).
struct Layer<'m> {
    header: &'m Header,
    prefix: String,
    layout: Layout,
    channels: Vec<String>,
}

impl Layer<'_> {
    /// Its name as `--layer` takes it: the part's name (in a multi-part file) and the prefix
    /// without its final dot, joined by a dot, as OpenEXR names a part's layers; "" for a
    /// single-part file's own R, G, B.
    fn name(&self) -> String {
        let part = self.header.own_attributes.layer_name.as_ref().map(ToString::to_string).unwrap_or_default();
        let prefix = self.prefix.strip_suffix('.').unwrap_or(&self.prefix);
        [part.as_str(), prefix].into_iter().filter(|s| !s.is_empty()).collect::<Vec<_>>().join(".")
    }

    /// Its name in a message.
    fn shown(&self) -> String {
        match self.name() {
            name if name.is_empty() => super::OWN_LAYER.to_string(),
            name => name,
        }
    }
}

/// The primaries a `colorInteropID` attribute names, for a file without `chromaticities`.
fn interop_primaries(header: &Header) -> Option<Chromaticities> {
    let id = [&header.own_attributes.other, &header.shared_attributes.other]
        .into_iter()
        .find_map(|other| other.get(b"colorInteropID".as_slice()))?;
    match id {
        AttributeValue::Text(id) => primaries::of_interop_id(&id.to_string()),
        _ => None,
    }
}

/// The data window described, when it is not the display window (a render region, an
/// auto-cropped write): Blender 5.0 shows the data window alone, stretched over the sphere
/// (measured), and so lightrig reads it, that rig and world agree.
fn cropped(header: &Header) -> Option<String> {
    let (position, size) = (header.own_attributes.layer_position, header.layer_size);
    let display = header.shared_attributes.display_window;
    (position != display.position || size != display.size).then(|| {
        format!(
            "OpenEXR data window {}x{} at ({}, {}) in a {}x{} display window",
            size.width(),
            size.height(),
            position.x(),
            position.y(),
            display.size.width(),
            display.size.height()
        )
    })
}

/// The file's headers, once its compression is known to be one the exr crate decodes.
fn headers(bytes: &[u8]) -> Result<exr::meta::MetaData> {
    compression_is_decoded(bytes)?;
    exr::meta::MetaData::read_from_buffered(Cursor::new(bytes), false).map_err(from_exr)
}

/// OpenEXR's compression codes past DWAB (9), the last the exr crate decodes, as OpenEXR 3.5
/// names them: the crate calls a file that uses one "unimplemented" or, past 11, "invalid".
const NEWER_COMPRESSIONS: [&str; 4] = ["HTJ2K256", "HTJ2K32", "LJ2K", "ZSTD"];

/// Refuses, by name, a file whose first header gives a compression the exr crate cannot decode.
/// The attribute is required and comes before any pixel, so its first match is the header's.
fn compression_is_decoded(bytes: &[u8]) -> Result<()> {
    const ATTRIBUTE: &[u8] = b"compression\0compression\0\x01\0\0\0";
    let at = bytes.windows(ATTRIBUTE.len()).position(|w| w == ATTRIBUTE);
    match at.and_then(|at| bytes.get(at + ATTRIBUTE.len())).map(|&code| code as usize) {
        Some(code) if code > 9 => {
            let name = NEWER_COMPRESSIONS
                .get(code - 10)
                .map_or_else(|| format!("compression method {code}"), |name| format!("{name} compression"));
            Err(Error::unsupported(format!(
                "OpenEXR file uses {name}, which lightrig's OpenEXR reader does not decode: save the map with ZIP, PIZ or DWAA compression"
            )))
        }
        _ => Ok(()),
    }
}

/// Width and height of the layer [`decode`] would read, from the headers alone.
pub(super) fn dimensions(head: &[u8], wanted: Option<&str>) -> Result<(usize, usize)> {
    let meta = headers(head)?;
    let header = colour_layer(&meta.headers, wanted)?.header;
    Ok((header.layer_size.width(), header.layer_size.height()))
}

/// The channel `prefix` + `name` among `names`, spelled as there: exactly, else for R, G and B
/// in lower case too ("r" for R), as Blender 5.0 reads a file's own channels (measured). Y stays
/// upper case: a lower-case y is a vector's component (a motion or normal pass), not luminance.
fn spelled(names: &[String], prefix: &str, name: &str) -> Option<String> {
    let wanted = format!("{prefix}{name}");
    let loosely =
        |n: &&String| ["R", "G", "B"].contains(&name) && n.strip_prefix(prefix).is_some_and(|rest| rest.eq_ignore_ascii_case(name));
    names.iter().find(|n| **n == wanted).or_else(|| names.iter().find(loosely)).cloned()
}

/// Every layer with colour: R, G, B (or r, g, b) or Y, unprefixed or after a prefix ending in a
/// dot.
fn colour_layers(headers: &[Header]) -> Vec<Layer<'_>> {
    let mut layers = Vec::new();
    for header in headers.iter().filter(|h| !h.deep) {
        let names: Vec<String> = header.channels.list.iter().map(|c| c.name.to_string()).collect();
        let has = |prefix: &str, name: &str| spelled(&names, prefix, name).is_some();
        let mut prefixes: Vec<&str> = Vec::new();
        for prefix in names.iter().filter_map(|n| n.strip_suffix(['R', 'G', 'B', 'Y', 'r', 'g', 'b'])) {
            if (prefix.is_empty() || prefix.ends_with('.')) && !prefixes.contains(&prefix) {
                prefixes.push(prefix);
            }
        }
        for prefix in prefixes {
            let rgb: Option<Vec<String>> = ["R", "G", "B"].iter().map(|c| spelled(&names, prefix, c)).collect();
            let (layout, channels) = match (rgb, spelled(&names, prefix, "Y")) {
                (Some(rgb), _) => (Layout::Rgb, rgb),
                (None, Some(_)) if has(prefix, "RY") && has(prefix, "BY") => (Layout::LuminanceChroma, Vec::new()),
                (None, Some(y)) => (Layout::Luminance, vec![y]),
                (None, None) => continue,
            };
            layers.push(Layer { header, prefix: prefix.to_string(), layout, channels });
        }
    }
    layers
}

/// The layer a map's colour is read from: the one `--layer` names (in full, or by its last
/// part when only one layer ends so: `Combined` for "ViewLayer.Combined"); else the file's own
/// R, G, B (or Y) in the first part that has them; else, in a multilayer file (channels named
/// "layer.R" and so on), the one layer named Combined (Blender's render) or the only layer with
/// colour. Several other layers are refused by name rather than one of them guessed at.
fn colour_layer<'m>(headers: &'m [Header], wanted: Option<&str>) -> Result<Layer<'m>> {
    let mut layers = colour_layers(headers);
    let names = |layers: &[Layer]| layers.iter().map(Layer::shown).collect::<Vec<_>>().join(", ");
    if layers.is_empty() {
        let found: Vec<String> = headers.iter().flat_map(|h| h.channels.list.iter().map(|c| c.name.to_string())).collect();
        return Err(Error::unsupported(format!(
            "OpenEXR file has no colour that lightrig reads (R, G and B together, or Y for luminance); its channels: {}",
            if found.is_empty() { "none".to_string() } else { found.join(", ") }
        )));
    }
    if let Some(wanted) = wanted {
        let exact: Vec<usize> = (0..layers.len()).filter(|&i| layers[i].name() == wanted).collect();
        let ending: Vec<usize> = (0..layers.len()).filter(|&i| layers[i].name().ends_with(&format!(".{wanted}"))).collect();
        return match (exact.as_slice(), ending.as_slice()) {
            ([one, ..], _) | ([], [one]) => Ok(layers.swap_remove(*one)),
            ([], []) => Err(Error::invalid(format!("OpenEXR file has no colour layer {wanted:?}; its layers: {}", names(&layers)))),
            ([], several) => {
                let named: Vec<String> = several.iter().map(|&i| layers[i].name()).collect();
                Err(Error::invalid(format!("--layer {wanted:?} ends several layers' names: {}; give one in full", named.join(", "))))
            }
        };
    }
    // The file's own channels first, R, G, B over Y.
    if let Some(own) = layers.iter().position(|l| l.prefix.is_empty() && l.layout == Layout::Rgb) {
        return Ok(layers.swap_remove(own));
    }
    if let Some(own) = layers.iter().position(|l| l.prefix.is_empty()) {
        return Ok(layers.swap_remove(own));
    }
    let combined: Vec<usize> = (0..layers.len()).filter(|&i| layers[i].name().rsplit('.').next() == Some("Combined")).collect();
    match (combined.as_slice(), layers.len()) {
        ([one], _) => Ok(layers.swap_remove(*one)),
        (_, 1) => Ok(layers.swap_remove(0)),
        _ => Err(Error::unsupported(format!(
            "OpenEXR file has several colour layers and none is the file's own or the one Combined: {}; \
             choose one with --layer NAME",
            names(&layers)
        ))),
    }
}

pub(super) fn decode(bytes: &[u8], limits: &Limits, wanted: Option<&str>) -> Result<RawImage> {
    let meta = headers(bytes)?;
    let layer = colour_layer(&meta.headers, wanted)?;
    let (width, height) = (layer.header.layer_size.width(), layer.header.layer_size.height());
    limits.check(width, height)?;
    check_dwa_chunks(bytes)?;

    let part = meta.headers.iter().position(|h| std::ptr::eq(h, layer.header)).expect("the layer's header is the file's");
    let reader = read().no_deep_data().largest_resolution_level();
    let create = |size: exr::math::Vec2<usize>| vec![[0.0f32; 3]; size.area()];
    let pixels = match layer.layout {
        Layout::Rgb => {
            let channels = reader
                .specific_channels()
                .required(layer.channels[0].as_str())
                .required(layer.channels[1].as_str())
                .required(layer.channels[2].as_str())
                .collect_pixels(
                    |size, _| (size.width(), create(size)),
                    |(w, buf): &mut (usize, Vec<[f32; 3]>), pos, (r, g, b): (f32, f32, f32)| {
                        buf[pos.y() * *w + pos.x()] = [r, g, b];
                    },
                );
            let image = PartOf { part, channels }.all_attributes().from_buffered(Cursor::new(bytes)).map_err(from_exr)?;
            image.layer_data.pixels.1
        }
        Layout::Luminance => {
            let channels = reader.specific_channels().required(layer.channels[0].as_str()).collect_pixels(
                |size, _| (size.width(), create(size)),
                |(w, buf): &mut (usize, Vec<[f32; 3]>), pos, (y,): (f32,)| {
                    buf[pos.y() * *w + pos.x()] = [y, y, y];
                },
            );
            let image = PartOf { part, channels }.all_attributes().from_buffered(Cursor::new(bytes)).map_err(from_exr)?;
            image.layer_data.pixels.1
        }
        Layout::LuminanceChroma => {
            let which = if layer.name().is_empty() { "file".to_string() } else { format!("layer {}", layer.name()) };
            return Err(Error::unsupported(format!(
                "OpenEXR {which} holds luminance and chroma (Y, RY, BY), which lightrig does not read: Y alone would lose its \
                 colour; save the map as R, G, B"
            )));
        }
    };
    let name = layer.name();
    let layers = colour_layers(&meta.headers).iter().map(Layer::shown).collect();
    // Luminance is luminance in any primaries; only R, G, B are converted.
    let primaries = match layer.layout {
        Layout::Rgb => layer.header.shared_attributes.chromaticities.map(Chromaticities::from).or_else(|| interop_primaries(layer.header)),
        Layout::Luminance | Layout::LuminanceChroma => None,
    };
    let projection = layer.header.own_attributes.environment_map.map(|map| match map {
        EnvironmentMap::LatitudeLongitude => super::Projection::Latlong,
        EnvironmentMap::Cube => super::Projection::Cube,
    });
    let readings = cropped(layer.header).map(Reading::Window).into_iter().collect();
    Ok(RawImage { width, height, pixels, layer: (!name.is_empty()).then_some(name), layers, primaries, projection, readings })
}

/// Reads `channels` of one part of a multi-part file: the exr crate reads the first part that
/// has them, or all parts, but a layer chosen by name may be in a later part with the same
/// channel names.
struct PartOf<C> {
    part: usize,
    channels: C,
}

/// [`PartOf`]'s reader: every block of other parts is skipped before it is decompressed.
struct PartReader<R> {
    part: usize,
    channels: R,
}

impl<'s, C: ReadChannels<'s>> ReadLayers<'s> for PartOf<C> {
    type Layers = <C::Reader as ChannelsReader>::Channels;
    type Reader = PartReader<C::Reader>;

    fn create_layers_reader(&'s self, headers: &[Header]) -> exr::error::Result<Self::Reader> {
        Ok(PartReader { part: self.part, channels: self.channels.create_channels_reader(&headers[self.part])? })
    }
}

impl<R: ChannelsReader> LayersReader for PartReader<R> {
    type Layers = R::Channels;

    fn filter_block(&self, _: &exr::meta::MetaData, tile: TileCoordinates, block: BlockIndex) -> bool {
        block.layer == self.part && self.channels.filter_block(tile)
    }

    fn read_block(&mut self, headers: &[Header], block: UncompressedBlock) -> exr::error::UnitResult {
        self.channels.read_block(&headers[self.part], block)
    }

    fn into_layers(self) -> Self::Layers {
        self.channels.into_channels()
    }
}

/// exr 1.74's DWAA/DWAB decoder sizes its zlib buffers from counters in each chunk without
/// checking them, so a crafted chunk claiming 2⁴⁶ bytes aborts the process on allocation (found
/// by fuzzing, tests/fuzz). Before decoding, the uncompressed sizes and counts among each
/// compressed DWA chunk's 11 counters must fit in its part's largest uncompressed block.
fn check_dwa_chunks(bytes: &[u8]) -> Result<()> {
    use exr::block::chunk::CompressedBlock;
    use exr::compression::Compression;
    let reader = exr::block::reader::Reader::read_from_buffered(Cursor::new(bytes), false).map_err(from_exr)?;
    let headers = reader.meta_data().headers.clone();
    let is_dwa = |h: &exr::meta::header::Header| matches!(h.compression, Compression::DWAA(_) | Compression::DWAB(_));
    if !headers.iter().any(is_dwa) {
        return Ok(());
    }
    for chunk in reader.all_chunks(false).map_err(from_exr)? {
        let chunk = chunk.map_err(from_exr)?;
        let Some(header) = headers.get(chunk.layer_index).filter(|h| is_dwa(h)) else { continue };
        let data = match &chunk.compressed_block {
            CompressedBlock::ScanLine(b) => &b.compressed_pixels_le,
            CompressedBlock::Tile(b) => &b.compressed_pixels_le,
            _ => continue,
        };
        // A chunk stored raw (compression did not help) holds pixels, not counters.
        let block = header
            .get_block_data_indices(&chunk.compressed_block)
            .and_then(|tile| header.get_absolute_block_pixel_coordinates(tile))
            .map_err(from_exr)?;
        if data.len() == block.size.area() * header.channels.bytes_per_pixel {
            continue;
        }
        let limit = header.max_block_byte_size() as u64;
        let counter = |k: usize| data.get(8 * k..8 * k + 8).map(|c| u64::from_le_bytes(c.try_into().expect("8 bytes")));
        // unknown_uncompressed_size, rle_uncompressed_size, rle_raw_size, ac_count, dc_count
        if [1, 6, 7, 8, 9].into_iter().filter_map(counter).any(|c| c > limit) {
            return Err(Error::invalid("broken OpenEXR file: a DWA chunk declares more data than its block can hold"));
        }
    }
    Ok(())
}

/// What the exr crate says of any read past the end (its `From<io::Error>` for UnexpectedEof):
/// a file cut short, a download stopped, or an offset past its end.
const READ_PAST_THE_END: &str = "reference to missing bytes";

fn from_exr(e: exr::error::Error) -> Error {
    match e {
        exr::error::Error::NotSupported(m) => Error::unsupported(format!("OpenEXR: {m}")),
        exr::error::Error::Invalid(m) if m == READ_PAST_THE_END => {
            Error::invalid("truncated OpenEXR file: it ends before the data its header refers to")
        }
        exr::error::Error::Invalid(m) => Error::invalid(format!("broken OpenEXR file: {m}")),
        exr::error::Error::Io(io) => Error::invalid(format!("broken OpenEXR file: {io}")),
        exr::error::Error::Aborted => Error::invalid("OpenEXR reading was aborted"),
    }
}
