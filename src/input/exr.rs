//! OpenEXR reader, on the `exr` crate: every compression it decodes (DWAA/DWAB included), half
//! or float samples, and either R, G, B channels or a single luminance channel Y.
//!
//! The header is read first so that the size limit is checked before any pixel is allocated, and
//! the samples are collected straight into the interleaved buffer (no per-channel copies).

use super::{Limits, RawImage};
use crate::error::{Error, Result};
use exr::prelude::{read, ReadChannels, ReadLayers, ReadSpecificChannel};
use std::io::Cursor;

/// Which colour channels a part holds.
enum Layout {
    Rgb,
    Luminance,
}

/// Width and height of the first flat part, from the headers alone.
pub(super) fn dimensions(head: &[u8]) -> Result<(usize, usize)> {
    let meta = exr::meta::MetaData::read_from_buffered(Cursor::new(head), false).map_err(from_exr)?;
    let header = meta.headers.iter().find(|h| !h.deep).ok_or_else(|| Error::unsupported("OpenEXR file has only deep parts"))?;
    Ok((header.layer_size.width(), header.layer_size.height()))
}

pub(super) fn decode(bytes: &[u8], limits: &Limits) -> Result<RawImage> {
    let meta = exr::meta::MetaData::read_from_buffered(Cursor::new(bytes), false).map_err(from_exr)?;
    let has = |header: &exr::meta::header::Header, name: &str| header.channels.list.iter().any(|c| c.name.eq(name));
    let (header, layout) = meta
        .headers
        .iter()
        .filter(|h| !h.deep)
        .find_map(|h| {
            if has(h, "R") && has(h, "G") && has(h, "B") {
                Some((h, Layout::Rgb))
            } else if has(h, "Y") {
                Some((h, Layout::Luminance))
            } else {
                None
            }
        })
        .ok_or_else(|| {
            let found: Vec<String> = meta.headers.iter().flat_map(|h| h.channels.list.iter().map(|c| c.name.to_string())).collect();
            Error::unsupported(format!(
                "OpenEXR file has no colour channels (R, G, B or Y); it has: {}",
                if found.is_empty() { "none".to_string() } else { found.join(", ") }
            ))
        })?;
    let (width, height) = (header.layer_size.width(), header.layer_size.height());
    limits.check(width, height)?;
    check_dwa_chunks(bytes)?;

    let reader = read().no_deep_data().largest_resolution_level();
    let create = |size: exr::math::Vec2<usize>| vec![[0.0f32; 3]; size.area()];
    let pixels = match layout {
        Layout::Rgb => {
            let image = reader
                .specific_channels()
                .required("R")
                .required("G")
                .required("B")
                .collect_pixels(
                    |size, _| (size.width(), create(size)),
                    |(w, buf): &mut (usize, Vec<[f32; 3]>), pos, (r, g, b): (f32, f32, f32)| {
                        buf[pos.y() * *w + pos.x()] = [r, g, b];
                    },
                )
                .first_valid_layer()
                .all_attributes()
                .from_buffered(Cursor::new(bytes))
                .map_err(from_exr)?;
            image.layer_data.channel_data.pixels.1
        }
        Layout::Luminance => {
            let image = reader
                .specific_channels()
                .required("Y")
                .collect_pixels(
                    |size, _| (size.width(), create(size)),
                    |(w, buf): &mut (usize, Vec<[f32; 3]>), pos, (y,): (f32,)| {
                        buf[pos.y() * *w + pos.x()] = [y, y, y];
                    },
                )
                .first_valid_layer()
                .all_attributes()
                .from_buffered(Cursor::new(bytes))
                .map_err(from_exr)?;
            image.layer_data.channel_data.pixels.1
        }
    };
    Ok(RawImage { width, height, pixels })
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

fn from_exr(e: exr::error::Error) -> Error {
    match e {
        exr::error::Error::NotSupported(m) => Error::unsupported(format!("OpenEXR: {m}")),
        exr::error::Error::Invalid(m) => Error::invalid(format!("broken OpenEXR file: {m}")),
        exr::error::Error::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => Error::invalid("truncated OpenEXR file"),
        exr::error::Error::Io(io) => Error::invalid(format!("broken OpenEXR file: {io}")),
        exr::error::Error::Aborted => Error::invalid("OpenEXR reading was aborted"),
    }
}
