//! POV-Ray 3.7 include file (.inc), guarded by `#ifndef` on a hash of the rig, in POV-Ray's
//! left-handed y-up axes (<x, y, z>_pov = <x, z, y>_rig).
//!
//! Each light is a `parallel` light_source placed at `LightRig_Distance` (`distance` unless the
//! scene declares it first) towards its direction with `point_at <0,0,0>`, colour = E/π:
//! POV-Ray's diffuse has no 1/π, so with `finish { diffuse 1 ambient 0 }` a surface of pigment
//! ρ renders ρE/π, as in every other target. Optional circular area lights span the light's
//! angular diameter, up to 105° (`units::MAX_POV_AREA_LIGHT_DIAMETER` says why). The residual
//! becomes dim fill lights by default — circular area lights as wide as the 4π/N cell each
//! stands for, so their shadows are soft — or an HDR sky_sphere for radiosity scenes, mirrored
//! with `scale <-1, 1, 1>` to match the rig's lat-long (REFERENCE.md).
//! `LightRig_Transform`, if the scene declares it, turns lights and sky together.

use super::{c_quoted, num, residual, Exporter, FormatInfo, Options, PovResidual, Written};
use crate::error::Result;
use crate::rig::{Rig, GENERATOR};
use crate::units::{pov_area_light_diameter, pov_colour_from_irradiance, pov_from_rig};
use glam::DVec3;
use sha2::{Digest, Sha256};
use std::fmt::Write;

/// The POV-Ray include writer.
pub struct PovRay;

impl Exporter for PovRay {
    fn reads(&self) -> &'static [&'static str] {
        &["--distance", "--fill-lights", "--pov-area-lights", "--pov-residual", "--residual-width"]
    }

    fn info(&self) -> FormatInfo {
        FormatInfo {
            name: "povray",
            extensions: &["inc"],
            description: "POV-Ray 3.7 include: parallel light_sources (+ area lights) and residual fill lights or sky_sphere",
            family: "POV-Ray",
            begins_with: b"// Light rig for POV-Ray",
        }
    }

    fn leaves_out_residual(&self, options: &Options) -> Option<&'static str> {
        match options.pov_residual {
            PovResidual::None => Some("--pov-residual none"),
            PovResidual::Fill if options.fill_lights == 0 => Some("--fill-lights 0"),
            _ => None,
        }
    }

    fn write(&self, rig: &Rig, options: &Options) -> Result<Written> {
        let sky = if options.pov_residual == PovResidual::Sky { residual::image_file(rig, options)? } else { None };
        let distance = options.light_distance()?;
        // Everything inside the include guard; its defaults are #local, so each rig keeps the
        // ones it was written with and leaves none to the scene or to the next rig.
        let mut s = String::new();
        let _ = writeln!(s, "#local LightRig_Version = version;");
        let _ = writeln!(s, "#version 3.7;");
        let _ = writeln!(s);
        if let Some(source) = &rig.source {
            let _ = writeln!(s, "#declare LightRig_Source = {};", pov_string(&source.path));
        }
        // POV-Ray shadows a parallel light only with what lies nearer the origin than the
        // light does (measured: a blocker 3000 units out casts nothing at 1000), so a larger
        // scene must be able to move the lights out; area lights are sized per unit of it.
        let _ = writeln!(s, "// Lights stand LightRig_Distance units out and are shadowed only by what is nearer:");
        let _ = writeln!(s, "// for a larger scene, #declare LightRig_Distance = (more than its size); before the #include.");
        let _ = writeln!(s, "#ifndef (LightRig_Distance) #local LightRig_Distance = {}; #end", num(distance));
        // Turning an HDRI is everyday work; a union cannot hold the sky_sphere, a transform can.
        let _ = writeln!(s, "// To turn the rig, lights and sky together: #declare LightRig_Transform = transform {{ rotate y * 30 }}");
        let _ = writeln!(s, "// before the #include.");
        let _ = writeln!(s, "#ifndef (LightRig_Transform) #local LightRig_Transform = transform {{ }} #end");
        let _ = writeln!(s, "#declare LightRig_Lights = {};", rig.lights.len());
        let _ = writeln!(s);
        for light in &rig.lights {
            let _ = writeln!(s, "// {}", ascii_only(&light.id));
            let area = options.pov_area_lights.then(|| pov_area_light_diameter(1.0, light.angular_diameter));
            light_source(&mut s, DVec3::from_array(light.direction), light.irradiance, area);
        }
        match options.pov_residual {
            PovResidual::Fill => {
                let fills = residual::fill_lights(rig, options.fill_lights);
                // Each fill stands for a cell of 4π/N sr of soft light: a circular area light as
                // wide as its cell, so that it casts the soft shadow of that light, not a hard one.
                let cell = crate::sphere::angular_diameter(4.0 * std::f64::consts::PI / options.fill_lights.max(1) as f64);
                let size = pov_area_light_diameter(1.0, cell);
                let _ = writeln!(s, "// The residual: {} fill lights.", fills.len());
                for fill in &fills {
                    light_source(&mut s, fill.direction, fill.irradiance, Some(size));
                }
            }
            PovResidual::Sky => match &sky {
                Some((image_name, _)) => {
                    // POV-Ray looks for an image where it renders and on its Library_Path, not
                    // beside the include that names it.
                    let _ = writeln!(s, "// The residual as an HDR sky for radiosity, from the image {image_name} beside this file.");
                    let _ = writeln!(s, "// Rendering in another folder, #declare LightRig_Folder = \"path/to/this/folder/\";");
                    let _ = writeln!(s, "// before the #include (or add the folder to POV-Ray's Library_Path, +L).");
                    let _ = writeln!(s, "#ifndef (LightRig_Folder) #local LightRig_Folder = \"\"; #end");
                    let _ = writeln!(s, "sky_sphere {{");
                    let _ = writeln!(s, "  pigment {{");
                    let _ =
                        writeln!(s, "    image_map {{ exr concat(LightRig_Folder, {}) map_type 1 interpolate 2 }}", pov_string(image_name));
                    let _ = writeln!(s, "    scale <-1, 1, 1>");
                    let _ = writeln!(s, "  }}");
                    let _ = writeln!(s, "  transform {{ LightRig_Transform }}");
                    let _ = writeln!(s, "}}");
                }
                None => {
                    let _ = writeln!(s, "// The residual is empty: every texel is in a light, so there is no sky.");
                }
            },
            PovResidual::None => {}
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "#version LightRig_Version;");
        // The guard is named after the rig, so a rig included twice lights the scene once and
        // another rig still lights it too.
        let digest = Sha256::digest(s.as_bytes());
        let guard = format!("LightRig_{:016x}", u64::from_be_bytes(digest[..8].try_into().expect("8 of 32 bytes")));
        let mut file = String::new();
        let _ = writeln!(file, "// Light rig for POV-Ray 3.7, written by {}.", ascii_only(GENERATOR));
        let _ = writeln!(file, "// Use with finish {{ diffuse 1 ambient 0 }}: light colours are E/pi.");
        let _ = writeln!(file, "#ifndef ({guard})");
        let _ = writeln!(file, "#declare {guard} = 1;");
        file.push_str(&s);
        let _ = writeln!(file, "#end");
        Ok(Written { main: file.into_bytes(), sidecars: sky.into_iter().collect() })
    }
}

/// One light; `area_diameter` is per unit of LightRig_Distance.
fn light_source(s: &mut String, direction: DVec3, irradiance: [f64; 3], area_diameter: Option<f64>) {
    let p = pov_from_rig(direction);
    let c = pov_colour_from_irradiance(irradiance);
    let _ = writeln!(s, "light_source {{");
    let _ = writeln!(s, "  <{}, {}, {}> * LightRig_Distance", num(p.x), num(p.y), num(p.z));
    let _ = writeln!(s, "  color rgb <{}, {}, {}>", num(c[0]), num(c[1]), num(c[2]));
    let _ = writeln!(s, "  parallel");
    let _ = writeln!(s, "  point_at <0, 0, 0>");
    if let Some(size) = area_diameter {
        let _ = writeln!(
            s,
            "  area_light <{0}, 0, 0> * LightRig_Distance, <0, 0, {0}> * LightRig_Distance, 5, 5 circular orient adaptive 1",
            num(size)
        );
    }
    let _ = writeln!(s, "  transform {{ LightRig_Transform }}");
    let _ = writeln!(s, "}}");
}

/// A POV-Ray string literal: quote and backslash escaped, control characters as `\n`-style
/// escapes or dropped, anything outside ASCII as `?` (POV-Ray 3.7 reads strings as ASCII).
fn pov_string(s: &str) -> String {
    c_quoted(s, |c, out| out.push(printable_ascii(c)))
}

/// Text safe for a `//` comment: printable ASCII only.
fn ascii_only(s: &str) -> String {
    s.chars().map(printable_ascii).collect()
}

/// `c` if POV-Ray 3.7 reads it as itself in a string or a comment (printable ASCII), else `?`.
fn printable_ascii(c: char) -> char {
    if c.is_ascii_graphic() || c == ' ' {
        c
    } else {
        '?'
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_cannot_break_out() {
        assert_eq!(pov_string("a\"b\\c\nd"), "\"a\\\"b\\\\c\\nd\"");
        assert_eq!(pov_string("é\u{7}"), "\"??\"");
        assert_eq!(ascii_only("x\n#declare"), "x?#declare");
    }
}
