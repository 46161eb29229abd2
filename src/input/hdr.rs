//! Radiance RGBE (.hdr) reader, on the `image` crate's decoder: flat and run-length-encoded
//! scanlines, `-Y H +X W` orientation, the primaries of a `PRIMARIES=` line, the pixels as stored
//! whatever an `EXPOSURE=` line says. RGBE decodes as (R, G, B)·2^(E − 136) (Greg Ward, "Real
//! Pixels", Graphics Gems II).

use super::{primaries::Chromaticities, Limits, RawImage, Reading};
use crate::error::{Error, Result};
use image::codecs::hdr::{HdrDecoder, HdrMetadata};
use image::ImageDecoder;
use std::io::Read;

/// Width and height, from the header alone.
pub(super) fn dimensions(head: &[u8]) -> Result<(usize, usize)> {
    let (w, h) = decoder(head)?.dimensions();
    Ok((w as usize, h as usize))
}

/// The image crate's decoder over `bytes`. It takes only the "#?RADIANCE" signature; a file
/// signed "#?RGBE", as some writers sign them (Blender and stb_image read both), is given to it
/// signed so.
fn decoder(bytes: &[u8]) -> Result<HdrDecoder<impl Read + '_>> {
    let (signature, rest): (&[u8], &[u8]) = match bytes.strip_prefix(RGBE) {
        Some(rest) => (RADIANCE, rest),
        None => (&[], bytes),
    };
    HdrDecoder::new(signature.chain(rest)).map_err(|e| {
        if header_is_whole(bytes) {
            from_image(e)
        } else {
            Error::invalid("truncated Radiance HDR header")
        }
    })
}

/// Whether `bytes` hold a whole header: its lines, a blank line, then the resolution line
/// ("-Y 512 +X 1024"). Cut before its end, the decoder reads the last line as whole and refuses
/// what it says ("FORMAT=32" of "FORMAT=32-bit_rle_rgbe", "-Y 5").
fn header_is_whole(bytes: &[u8]) -> bool {
    let blank = bytes.windows(2).position(|w| w == b"\n\n");
    blank.is_some_and(|at| bytes[at + 2..].contains(&b'\n'))
}

/// The signatures a Radiance file begins with: Radiance's own, and the one some writers use.
const RADIANCE: &[u8] = image::codecs::hdr::SIGNATURE;
const RGBE: &[u8] = b"#?RGBE";

/// Whether `bytes` begin a Radiance file.
pub(super) fn is_radiance(bytes: &[u8]) -> bool {
    bytes.starts_with(RADIANCE) || bytes.starts_with(RGBE)
}

pub(super) fn decode(bytes: &[u8], limits: &Limits) -> Result<RawImage> {
    let decoder = decoder(bytes)?;
    let metadata = decoder.metadata();
    let (width, height) = decoder.dimensions();
    let (width, height) = (width as usize, height as usize);
    limits.check(width, height)?;
    // The decoder writes Rgb32F texels, native-endian, straight into the pixels: no second copy
    // of the image (an 8K map's was 384 MiB).
    let mut pixels = vec![[0f32; 3]; width * height];
    debug_assert_eq!(decoder.total_bytes(), std::mem::size_of_val(pixels.as_slice()) as u64);
    decoder.read_image(bytemuck::cast_slice_mut(&mut pixels)).map_err(from_image)?;
    let primaries = decoder_primaries(&metadata)?;
    // The multipliers its writer applied; a product of 1 is none.
    let exposure = metadata.exposure.filter(|&e| e != 1.0).map(Reading::Exposure);
    let correction = metadata.color_correction.map(|(r, g, b)| [r, g, b]).filter(|&c| c != [1.0; 3]).map(Reading::ColorCorrection);
    let readings = exposure.into_iter().chain(correction).collect();
    Ok(RawImage { width, height, pixels, layer: None, layers: Vec::new(), primaries, projection: None, readings })
}

/// The header's `PRIMARIES= rx ry gx gy bx by wx wy` line, if it has one (Radiance's
/// ra_xyze and pcomb write it; without it the primaries are Radiance's own, which lightrig,
/// like Blender, reads as Rec. 709).
fn decoder_primaries(metadata: &HdrMetadata) -> Result<Option<Chromaticities>> {
    let Some((_, line)) = metadata.custom_attributes.iter().rev().find(|(key, _)| key == "PRIMARIES") else {
        return Ok(None);
    };
    let values: Vec<f64> = line.split_whitespace().map(str::parse).collect::<std::result::Result<_, _>>().unwrap_or_default();
    match values[..] {
        [rx, ry, gx, gy, bx, by, wx, wy] => Ok(Some(Chromaticities { red: [rx, ry], green: [gx, gy], blue: [bx, by], white: [wx, wy] })),
        _ => Err(Error::invalid(format!("Radiance HDR: PRIMARIES={line:?} is not eight numbers"))),
    }
}

fn from_image(e: image::ImageError) -> Error {
    match e {
        image::ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => Error::invalid("truncated Radiance HDR file"),
        image::ImageError::Unsupported(u) => Error::unsupported(format!("Radiance HDR: {u}")),
        other => Error::invalid(format!("broken Radiance HDR file: {other}")),
    }
}
