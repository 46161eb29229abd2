//! Mitsuba 3 scene XML (written with quick-xml): a `directional` emitter per light with
//! `irradiance` = E (Mitsuba's directional irradiance is E in map units: a plane of reflectance
//! 0.8 under irradiance 3 renders 0.8·3/π, REFERENCE.md) and the residual as an `envmap`.
//!
//! Axes: Y-up like glTF. A `directional` emitter's `direction` is where the light travels.
//! Mitsuba's envmap looks up u = atan2(x, −z)/2π, v = acos(y)/π in its local frame, so its image
//! centre faces +Z; `rotate y 90` turns it to +X, where the rig's lat-long centre is
//! (checked by evaluating the emitter in tests/python).

use super::{irradiance_fits_f32, light_names, num, residual, Exporter, FormatInfo, Options, Written};
use crate::error::{Error, Result};
use crate::rig::{Rig, GENERATOR};
use crate::units::mitsuba_travel_from_rig;
use glam::DVec3;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

/// The Mitsuba 3 writer.
pub struct Mitsuba;

impl Exporter for Mitsuba {
    fn reads(&self) -> &'static [&'static str] {
        &["--residual-width"]
    }

    fn info(&self) -> FormatInfo {
        FormatInfo {
            name: "mitsuba",
            extensions: &["xml"],
            description: "Mitsuba 3 scene XML: directional emitters + an envmap for the residual",
            family: "Mitsuba XML",
            begins_with: b"<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!-- Light rig written by ",
        }
    }

    fn write(&self, rig: &Rig, options: &Options) -> Result<Written> {
        irradiance_fits_f32(rig, "Mitsuba")?;
        let image = residual::image_file(rig, options)?;
        let image_name = image.as_ref().map(|(name, _)| name.as_str());
        let xml = scene(rig, image_name, &options.safe_stem()).map_err(|e| Error::invalid(format!("could not write XML: {e}")))?;
        Ok(Written { main: xml, sidecars: image.into_iter().collect() })
    }
}

/// The scene parameter that holds the folder of the residual's image.
const FOLDER: &str = "lightrig_folder";

/// The residual envmap's id after the file's stem.
const RESIDUAL_ID: &str = "residual";

/// The scene: a directional emitter per light, and the residual's envmap if it has one. Their
/// ids begin with `stem`, so that a scene can include two rigs (Mitsuba refuses an id twice).
fn scene(rig: &Rig, residual_image: Option<&str>, stem: &str) -> std::io::Result<Vec<u8>> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 4);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("utf-8"), None)))?;
    let from = rig.source.as_ref().map(|s| format!(" from {} (sha256 {})", s.path, s.sha256)).unwrap_or_default();
    w.write_event(Event::Comment(BytesText::from_escaped(comment_safe(&format!(" Light rig written by {GENERATOR}{from} ")))))?;
    w.write_event(Event::Start(BytesStart::new("scene").with_attributes([("version", "3.0.0")])))?;
    // Mitsuba substitutes a scene parameter for `$name` in every attribute, and `$` has no
    // escape: an id "Price $5" failed to load ("undefined parameter: $5").
    for (light, name) in rig.lights.iter().zip(light_names(rig, RESIDUAL_ID, |id| id.replace('$', "_"))) {
        let travel = mitsuba_travel_from_rig(DVec3::from_array(light.direction));
        let id = format!("{stem}_{name}");
        w.write_event(Event::Start(BytesStart::new("emitter").with_attributes([("type", "directional"), ("id", id.as_str())])))?;
        let (x, y, z) = (num(travel.x), num(travel.y), num(travel.z));
        w.write_event(Event::Empty(BytesStart::new("vector").with_attributes([
            ("name", "direction"),
            ("x", x.as_str()),
            ("y", y.as_str()),
            ("z", z.as_str()),
        ])))?;
        let e = light.irradiance;
        let value = format!("{}, {}, {}", num(e[0]), num(e[1]), num(e[2]));
        w.write_event(Event::Empty(BytesStart::new("rgb").with_attributes([("name", "irradiance"), ("value", value.as_str())])))?;
        w.write_event(Event::End(BytesEnd::new("emitter")))?;
    }
    if let Some(image_name) = residual_image {
        // Mitsuba finds a file beside the scene it loads, not beside an included one.
        w.write_event(Event::Comment(BytesText::from_escaped(format!(
            " The residual, from the image {image_name} beside this file. A scene in another folder that includes this \
             file says where it is first: <default name=\"{FOLDER}\" value=\"path/to/this/folder\"/> (or \
             mi.load_file(..., {FOLDER}=\"path/to/this/folder\")). "
        ))))?;
        w.write_event(Event::Empty(BytesStart::new("default").with_attributes([("name", FOLDER), ("value", ".")])))?;
        let path = format!("${FOLDER}/{image_name}");
        let id = format!("{stem}_{RESIDUAL_ID}");
        w.write_event(Event::Start(BytesStart::new("emitter").with_attributes([("type", "envmap"), ("id", id.as_str())])))?;
        w.write_event(Event::Empty(BytesStart::new("string").with_attributes([("name", "filename"), ("value", path.as_str())])))?;
        w.write_event(Event::Start(BytesStart::new("transform").with_attributes([("name", "to_world")])))?;
        w.write_event(Event::Empty(BytesStart::new("rotate").with_attributes([("y", "1"), ("angle", "90")])))?;
        w.write_event(Event::End(BytesEnd::new("transform")))?;
        w.write_event(Event::End(BytesEnd::new("emitter")))?;
    }
    w.write_event(Event::End(BytesEnd::new("scene")))?;
    let mut out = w.into_inner();
    out.push(b'\n');
    Ok(out)
}

/// Text that cannot end or break an XML comment: no `--`, no trailing `-`, no control
/// characters, and `<`, `>` and `&` spelled out so the comment reads the same escaped or not.
fn comment_safe(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '-' if out.ends_with('-') => out.push_str(" -"),
            '<' => out.push_str("(lt)"),
            '>' => out.push_str("(gt)"),
            '&' => out.push_str("(amp)"),
            c if c.is_control() => out.push('?'),
            c => out.push(c),
        }
    }
    if out.ends_with('-') {
        out.push(' ');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::comment_safe;

    #[test]
    fn comments_cannot_be_closed_from_inside() {
        let s = comment_safe("a-->b--c-\n<&>");
        assert!(!s.contains("--") && !s.contains('\n') && !s.contains('<'), "{s}");
    }
}
