//! USDA (text USD) with UsdLux lights, written by hand: `#usda 1.0`, upAxis "Y" (or "Z" with
//! `--usd-up-axis z`, for the Z-up stage that references it), metersPerUnit 1, defaultPrim
//! `/LightRig`.
//!
//! Default: each light a SphereLight at `distance` towards its direction, of radius
//! D·sin(θ/2) so it subtends the light's solid angle, normalize off (UsdLux: SphereLight
//! radiance is its intensity), with the radiance that gives E at normal incidence,
//! E/(π sin²(θ/2)) (units::sphere_light_radiance), as luminance (nits) and colour.
//! `--usd-lights distant`: DistantLights per the UsdLux spec — normalize on, intensity = Y(E)
//! (illuminance at normal incidence), angle = angular diameter in degrees, shining along local
//! −Z. The residual is a DomeLight on a lat-long EXR beside the file; the DomeLight's image
//! centre faces +Z and its top +Y (UsdLux), and rotateXYZ = (0, 90, 0) turns the centre to +X,
//! which matches the rig frame's (and Blender's) lat-long (REFERENCE.md); Z-up, (90, 0, 90)
//! first turns the top to +Z, then the centre from −Y to +X.

use super::{c_quoted, fits_f32, light_names, num, residual, Exporter, FormatInfo, Options, UsdLights, Written};
use crate::error::Result;
use crate::rig::{Rig, GENERATOR};
use crate::units::{
    luminance_and_colour, orientation_towards, sphere_light_radiance, sphere_radius_subtending, usd_from_rig, usd_sphere_diameter, UpAxis,
};
use glam::DVec3;
use std::fmt::Write;

/// The USDA writer.
pub struct Usda;

impl Exporter for Usda {
    fn reads(&self) -> &'static [&'static str] {
        &["--usd-lights", "--usd-up-axis", "--distance", "--residual-width"]
    }

    fn info(&self) -> FormatInfo {
        FormatInfo {
            name: "usda",
            extensions: &["usda"],
            description: "USD text, UsdLux SphereLights (or DistantLights) + a DomeLight for the residual",
            family: "USD",
            begins_with: b"#usda 1.0\n",
        }
    }

    fn write(&self, rig: &Rig, options: &Options) -> Result<Written> {
        let image = residual::image_file(rig, options)?;
        // Only sphere lights are placed at the distance; distant lights never read it.
        let distance = if options.usd_lights == UsdLights::Sphere { options.light_distance()? } else { options.distance };
        let mut s = String::new();
        let _ = writeln!(s, "#usda 1.0");
        let _ = writeln!(s, "(");
        let _ = writeln!(s, "    customLayerData = {{");
        let _ = writeln!(s, "        string lightrig_schema = {}", usd_string(&rig.schema));
        if let Some(source) = &rig.source {
            let _ = writeln!(s, "        string lightrig_source = {}", usd_string(&source.path));
            let _ = writeln!(s, "        string lightrig_sha256 = {}", usd_string(&source.sha256));
        }
        let _ = writeln!(s, "    }}");
        let _ = writeln!(s, "    defaultPrim = \"LightRig\"");
        let _ = writeln!(s, "    doc = {}", usd_string(&format!("Light rig written by {GENERATOR}")));
        let _ = writeln!(s, "    metersPerUnit = 1");
        let up = options.usd_up_axis;
        // The stage's upAxis token and the DomeLight turn that faces its image centre to +X
        // with its top up (module notes), side by side for each axis.
        let (up_token, dome_turn) = match up {
            UpAxis::Y => ("Y", "(0, 90, 0)"),
            UpAxis::Z => ("Z", "(90, 0, 90)"),
        };
        let _ = writeln!(s, "    upAxis = \"{up_token}\"");
        let _ = writeln!(s, ")");
        let _ = writeln!(s);
        let _ = writeln!(s, "def Xform \"LightRig\"");
        let _ = writeln!(s, "{{");
        for (light, name) in rig.lights.iter().zip(light_names(rig, RESIDUAL_PRIM, prim_name)) {
            let direction = DVec3::from_array(light.direction);
            match options.usd_lights {
                UsdLights::Sphere => {
                    let diameter = usd_sphere_diameter(light.angular_diameter);
                    let (y, colour) = luminance_and_colour(sphere_light_radiance(light.irradiance, diameter));
                    fits_f32(y, "USD", &light.id, "radiance")?;
                    let p = usd_from_rig(direction, up) * distance;
                    let radius = sphere_radius_subtending(distance, diameter);
                    let _ = writeln!(s, "    def SphereLight \"{name}\"");
                    let _ = writeln!(s, "    {{");
                    let _ = writeln!(s, "        color3f inputs:color = ({}, {}, {})", num(colour[0]), num(colour[1]), num(colour[2]));
                    let _ = writeln!(s, "        float inputs:intensity = {}", num(y));
                    let _ = writeln!(s, "        bool inputs:normalize = 0");
                    let _ = writeln!(s, "        float inputs:radius = {}", num(radius));
                    let _ = writeln!(s, "        double3 xformOp:translate = ({}, {}, {})", num(p.x), num(p.y), num(p.z));
                    let _ = writeln!(s, "        uniform token[] xformOpOrder = [\"xformOp:translate\"]");
                    let _ = writeln!(s, "    }}");
                }
                UsdLights::Distant => {
                    let (y, colour) = luminance_and_colour(light.irradiance);
                    fits_f32(y, "USD", &light.id, "irradiance")?;
                    let q = orientation_towards(usd_from_rig(direction, up));
                    let _ = writeln!(s, "    def DistantLight \"{name}\"");
                    let _ = writeln!(s, "    {{");
                    let _ = writeln!(s, "        float inputs:angle = {}", num(light.angular_diameter.to_degrees()));
                    let _ = writeln!(s, "        color3f inputs:color = ({}, {}, {})", num(colour[0]), num(colour[1]), num(colour[2]));
                    let _ = writeln!(s, "        float inputs:intensity = {}", num(y));
                    let _ = writeln!(s, "        bool inputs:normalize = 1");
                    let _ = writeln!(s, "        quatf xformOp:orient = ({}, {}, {}, {})", num(q.w), num(q.x), num(q.y), num(q.z));
                    let _ = writeln!(s, "        uniform token[] xformOpOrder = [\"xformOp:orient\"]");
                    let _ = writeln!(s, "    }}");
                }
            }
            let _ = writeln!(s);
        }
        if let Some((image_name, _)) = &image {
            let _ = writeln!(s, "    def DomeLight \"{RESIDUAL_PRIM}\"");
            let _ = writeln!(s, "    {{");
            let _ = writeln!(s, "        float inputs:intensity = 1");
            let _ = writeln!(s, "        asset inputs:texture:file = @./{image_name}@");
            let _ = writeln!(s, "        token inputs:texture:format = \"latlong\"");
            let _ = writeln!(s, "        float3 xformOp:rotateXYZ = {dome_turn}");
            let _ = writeln!(s, "        uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"]");
            let _ = writeln!(s, "    }}");
        }
        let _ = writeln!(s, "}}");
        Ok(Written { main: s.into_bytes(), sidecars: image.into_iter().collect() })
    }
}

/// The DomeLight's prim name.
const RESIDUAL_PRIM: &str = "Residual";

/// A USD prim name from a light id: identifiers allow `[A-Za-z0-9_]`, not starting with a digit.
fn prim_name(id: &str) -> String {
    let mut name: String = id.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    if name.chars().next().is_none_or(|c| c.is_ascii_digit()) {
        name.insert(0, '_');
    }
    name
}

/// A double-quoted USDA string literal: backslash, quote and control characters escaped
/// (Sdf's text format reads C-style escapes, `\xHH` included).
fn usd_string(s: &str) -> String {
    c_quoted(s, |c, out| {
        if c.is_ascii_control() {
            let _ = write!(out, "\\x{:02x}", c as u32);
        } else {
            out.push(c)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_are_escaped() {
        assert_eq!(usd_string("a\"b\\c\nd\u{1}"), "\"a\\\"b\\\\c\\nd\\x01\"");
        assert_eq!(prim_name("light-000"), "light_000");
        assert_eq!(prim_name("0x"), "_0x");
    }
}
