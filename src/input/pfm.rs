//! Portable Float Map reader: `PF` (RGB) or `Pf` (grey), then width, height and a scale whose
//! sign gives the byte order (negative = little-endian) and whose magnitude the samples'
//! unit, then rows of 32-bit floats from the bottom row up (Paul Debevec's HDRShop definition
//! of the format, with Netpbm's reading of the scale).

use super::{Limits, RawImage, Reading};
use crate::error::{Error, Result};

/// The header: channels, width, height, and the fields left to read.
fn header(bytes: &[u8]) -> Result<(usize, usize, usize, Fields<'_>)> {
    let mut fields = Fields { bytes, pos: 0 };
    let channels = match fields.token()? {
        b"PF" => 3,
        b"Pf" => 1,
        _ => return Err(Error::invalid("not a PFM file (expected PF or Pf)")),
    };
    let width = fields.number("width")?;
    let height = fields.number("height")?;
    Ok((channels, width, height, fields))
}

/// Width and height, from the header alone.
pub(super) fn dimensions(head: &[u8]) -> Result<(usize, usize)> {
    header(head).map(|(_, w, h, _)| (w, h))
}

pub(super) fn decode(bytes: &[u8], limits: &Limits) -> Result<RawImage> {
    let (channels, width, height, mut fields) = header(bytes)?;
    let scale: f64 = std::str::from_utf8(fields.token()?)
        .ok()
        .and_then(|s| s.parse().ok())
        .filter(|s: &f64| s.is_finite() && *s != 0.0)
        .ok_or_else(|| Error::invalid("PFM scale is not a non-zero number"))?;
    limits.check(width, height)?;
    // Exactly one white-space byte separates the header from the samples.
    let data = bytes.get(fields.pos + 1..).unwrap_or_default();
    let expected = width * height * channels * 4;
    if data.len() < expected {
        return Err(Error::invalid(format!("truncated PFM file: {} of {expected} sample bytes", data.len())));
    }
    // Bytes past the samples mean the header was longer than read (a "\r\n", or text after the
    // scale): every sample would be read shifted, as noise.
    if data.len() > expected {
        return Err(Error::invalid(format!(
            "PFM file has {} past its {width}x{height} samples: its header must end in one white-space byte after \
             the scale (a \\r\\n, or more text there, shifts every sample)",
            crate::report::count(data.len() - expected, "byte")
        )));
    }
    let little_endian = scale < 0.0;
    // The scale's magnitude is the samples' unit (Netpbm's description; pbrt-v4 and Mitsuba 3
    // multiply by it), 1 in nearly every file.
    let unit = scale.abs();
    let sample = |i: usize| {
        let b = [data[4 * i], data[4 * i + 1], data[4 * i + 2], data[4 * i + 3]];
        let stored = if little_endian { f32::from_le_bytes(b) } else { f32::from_be_bytes(b) };
        if unit == 1.0 {
            stored
        } else {
            (f64::from(stored) * unit) as f32
        }
    };
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        let row = height - 1 - y; // stored bottom-up
        for x in 0..width {
            let i = (row * width + x) * channels;
            pixels.push(if channels == 3 { [sample(i), sample(i + 1), sample(i + 2)] } else { [sample(i); 3] });
        }
    }
    let readings = if unit == 1.0 { Vec::new() } else { vec![Reading::Scale(scale)] };
    Ok(RawImage { width, height, pixels, layer: None, layers: Vec::new(), primaries: None, projection: None, readings })
}

/// White-space separated header fields.
struct Fields<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Fields<'a> {
    fn token(&mut self) -> Result<&'a [u8]> {
        while self.bytes.get(self.pos).is_some_and(u8::is_ascii_whitespace) {
            self.pos += 1;
        }
        let start = self.pos;
        while self.bytes.get(self.pos).is_some_and(|b| !b.is_ascii_whitespace()) {
            self.pos += 1;
        }
        if start == self.pos || self.pos >= self.bytes.len() {
            return Err(Error::invalid("truncated PFM header"));
        }
        Ok(&self.bytes[start..self.pos])
    }

    fn number(&mut self, what: &str) -> Result<usize> {
        std::str::from_utf8(self.token()?)
            .ok()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| Error::invalid(format!("PFM {what} is not a whole number")))
    }
}

/// Writes a PFM file (RGB, little-endian), the simplest lossless float format for test maps.
pub fn encode(width: usize, height: usize, pixels: &[[f32; 3]]) -> Vec<u8> {
    let mut out = format!("PF\n{width} {height}\n-1.0\n").into_bytes();
    for y in (0..height).rev() {
        for p in &pixels[y * width..(y + 1) * width] {
            for c in p {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
    }
    out
}
