//! Every unit and axis conversion in lightrig, in one place.
//!
//! The rig frame is Blender's world frame: right-handed, +Z up, the lat-long image centre looking
//! along +X and u = 0.25 along +Y (../shared/REFERENCE.md, "Direction conventions"). Radiometric
//! quantities stay in the map's own units: radiance L per pixel, irradiance E = Σ L·Ω. Writers
//! convert to their target only through the functions here; exporters/README.md tabulates them.

use glam::DVec3;

/// Rec. 709 / sRGB luminance weights (ITU-R BT.709-6, item 3.3), as the fidelity metrics use.
pub const REC709_LUMINANCE: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// Luminous efficacy used by glTF importers to turn watts into lumens: Blender's
/// `PBR_WATTS_TO_LUMENS = 683` (io_scene_gltf2/blender/com/conversion.py).
pub const WATTS_TO_LUMENS: f64 = 683.0;

/// Luminance Y of a linear Rec. 709 RGB triple.
#[must_use]
pub fn luminance(rgb: [f64; 3]) -> f64 {
    REC709_LUMINANCE[0] * rgb[0] + REC709_LUMINANCE[1] * rgb[1] + REC709_LUMINANCE[2] * rgb[2]
}

/// Luminance of an `f32` pixel, computed in `f32` for the per-pixel hot loops.
#[must_use]
#[inline]
pub fn luminance_f32(rgb: [f32; 3]) -> f32 {
    0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
}

/// 8-bit sRGB of a linear value (IEC 61966-2-1 transfer curve), clipped to [0, 1]: the
/// pictures' encoding (contact sheets, overlays).
#[must_use]
pub fn srgb8(linear: f64) -> u8 {
    let l = linear.clamp(0.0, 1.0);
    let s = if l <= 0.003_130_8 { 12.92 * l } else { 1.055 * l.powf(1.0 / 2.4) - 0.055 };
    (s * 255.0).round() as u8
}

/// glTF (and USD with upAxis "Y") from the rig frame: (x, y, z)_gltf = (x, z, −y)_blender,
/// exactly what Blender's glTF importer undoes (REFERENCE.md, "Direction conventions").
#[must_use]
pub fn gltf_from_rig(d: DVec3) -> DVec3 {
    DVec3::new(d.x, d.z, -d.y)
}

/// POV-Ray's left-handed, y-up axes from the rig frame: <x, y, z>_pov = <x, z, y>_blender.
#[must_use]
pub fn pov_from_rig(d: DVec3) -> DVec3 {
    DVec3::new(d.x, d.z, d.y)
}

/// Splits linear RGB into (luminance, colour) with colour = rgb / Y, the form every target
/// wants (glTF `intensity` × `color`, UsdLux `intensity` × `color`, Blender strength × colour).
/// Black gives (0, white).
#[must_use]
pub fn luminance_and_colour(rgb: [f64; 3]) -> (f64, [f64; 3]) {
    let y = luminance(rgb);
    if y > 0.0 {
        (y, rgb.map(|c| c / y))
    } else {
        (0.0, [1.0; 3])
    }
}

/// glTF KHR_lights_punctual directional light (colour, intensity) for irradiance E: colour is
/// E over its largest channel, because the glTF schema bounds `color` to [0, 1] (E over its
/// luminance exceeds 1 in some channel for every non-grey light), and intensity is that channel
/// in lux: 683 × E in Blender's importer's default ("Standard") mode, which reads sun strength
/// = lux / 683 back, or E as-is for `unitless`, the three.js convention (REFERENCE.md, "Units
/// per target"). Either way intensity × colour = E (× 683).
#[must_use]
pub fn gltf_directional(e: [f64; 3], unitless: bool) -> ([f64; 3], f64) {
    let peak = e.iter().copied().fold(0.0, f64::max);
    if peak <= 0.0 {
        return ([1.0; 3], 0.0);
    }
    let colour = e.map(|c| c / peak);
    (colour, if unitless { peak } else { WATTS_TO_LUMENS * peak })
}

/// POV-Ray light colour for irradiance E: POV-Ray's diffuse has no 1/π (a plane of pigment 0.8
/// under a light of colour 3 renders 2.4; REFERENCE.md), so colour = E/π gives radiance ρE/π.
#[must_use]
pub fn pov_colour_from_irradiance(e: [f64; 3]) -> [f64; 3] {
    e.map(|c| c / std::f64::consts::PI)
}

/// Radius of a sphere at `distance` that subtends a cap of angular diameter `diameter_rad`
/// from the origin: sin(θ/2) = r/D (with [`sphere_light_radiance`], a UsdLux SphereLight of that
/// radius gives irradiance E at the origin).
#[must_use]
pub fn sphere_radius_subtending(distance: f64, diameter_rad: f64) -> f64 {
    distance * (0.5 * diameter_rad).sin()
}

/// Widest USD sphere light written, radians (8°). Blender's USD importer turns a SphereLight
/// into a point light of that radius, which Cycles shades as a disk facing the shading point:
/// L·π·r²/(D²+r²) where UsdLux's sphere gives L·π·sin²α, so a light of half-angle α comes out
/// sin²α too dark (−1.1% in the interior round trip with 30° lights). Capped at 8° the two
/// renderers agree within sin²4° = 0.5%; wider lights become sharper, not weaker.
pub const MAX_SPHERE_LIGHT_DIAMETER: f64 = 8.0 * std::f64::consts::PI / 180.0;

/// The angular diameter a USD sphere light is written with ([`MAX_SPHERE_LIGHT_DIAMETER`]).
#[must_use]
pub fn usd_sphere_diameter(diameter_rad: f64) -> f64 {
    diameter_rad.min(MAX_SPHERE_LIGHT_DIAMETER)
}

/// Radiance of a sphere light of angular diameter θ that gives irradiance E at normal
/// incidence: a uniform cap of half-angle α = θ/2 delivers L·π·sin²α (its projected solid
/// angle), which is Ω·(1 + cos α)/2, less than L·Ω by up to 2% for a 30° light. So L = E/(π sin²α).
#[must_use]
pub fn sphere_light_radiance(irradiance: [f64; 3], diameter_rad: f64) -> [f64; 3] {
    let projected = std::f64::consts::PI * (0.5 * diameter_rad).sin().powi(2);
    irradiance.map(|e| e / projected)
}

/// Widest angle a POV-Ray area light is made to subtend, radians (105°). No disk subtends 180°
/// (2·D·tan(θ/2) is infinite there and negative beyond, which a rig of one or two lights on a
/// flat map asks for, as does the cell of one of one or two fill lights), and a wide disk
/// misrepresents its light: its samples, spread evenly over its area, crowd at the rim's
/// grazing angles, where a cap of uniform light has little of its light. Measured on the ball's
/// shadow on the ground beside it under one light straight above, against the shadow of a cap
/// of the light's angle (RMS of the profile, 5 × 5 samples, adaptive 1): 60° lights 0.015 as a
/// 60° disk, the best; 90° lights 0.022 (0.014 as a 75° disk); 120° lights 0.040 (0.024 as a
/// 105° one), 150° 0.055 (0.027), 170° 0.079 (0.029). `tests/python/tools/test_povray.py`
/// checks 60° and 170°.
pub const MAX_POV_AREA_LIGHT_DIAMETER: f64 = 105.0 * std::f64::consts::PI / 180.0;

/// Diameter at `distance` of the POV-Ray circular area light of a light of angular diameter
/// `diameter_rad`: the disk subtending it, 2·D·tan(θ/2), up to [`MAX_POV_AREA_LIGHT_DIAMETER`].
#[must_use]
pub fn pov_area_light_diameter(distance: f64, diameter_rad: f64) -> f64 {
    2.0 * distance * (0.5 * diameter_rad.min(MAX_POV_AREA_LIGHT_DIAMETER)).tan()
}

/// Mitsuba 3 scenes are written Y-up like glTF; a `directional` emitter's `direction` is where
/// the light travels, the opposite of the rig's direction towards the light.
#[must_use]
pub fn mitsuba_travel_from_rig(d: DVec3) -> DVec3 {
    -gltf_from_rig(d)
}

/// A USD stage's up axis (its `upAxis` metadata), which lightrig writes in, as the stage that
/// references the rig has it: USD composes layers without turning one's axes into another's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum UpAxis {
    /// Y up, as glTF: Houdini, Maya, usdview's default.
    #[default]
    Y,
    /// Z up: the rig frame itself (Blender's), as Omniverse and Unreal stages are.
    Z,
}

/// A USD stage's axes from the rig frame: upAxis "Y" is glTF's ([`gltf_from_rig`]); upAxis "Z"
/// is the rig frame itself, right-handed and z up.
#[must_use]
pub fn usd_from_rig(d: DVec3, up: UpAxis) -> DVec3 {
    match up {
        UpAxis::Y => gltf_from_rig(d),
        UpAxis::Z => d,
    }
}

/// The rotation that turns local +Z into `towards` (in the target's axes): lights that shine
/// along their local −Z (glTF, UsdLux, Mitsuba) then shine from there.
#[must_use]
pub fn orientation_towards(towards: DVec3) -> glam::DQuat {
    glam::DQuat::from_rotation_arc(DVec3::Z, towards.normalize())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_conversions_are_rotations_or_the_documented_mirror() {
        // glTF: Blender +Z (up) is glTF +Y, Blender +Y is glTF −Z; a proper rotation.
        assert_eq!(gltf_from_rig(DVec3::Z), DVec3::Y);
        assert_eq!(gltf_from_rig(DVec3::Y), -DVec3::Z);
        let (x, y, z) = (gltf_from_rig(DVec3::X), gltf_from_rig(DVec3::Y), gltf_from_rig(DVec3::Z));
        assert!((x.cross(y) - z).length() < 1e-12, "right-handed to right-handed");
        // POV-Ray swaps y and z: a mirror, from right- to left-handed axes.
        assert_eq!(pov_from_rig(DVec3::new(1.0, 2.0, 3.0)), DVec3::new(1.0, 3.0, 2.0));
    }

    #[test]
    fn orientation_turns_local_minus_z_into_the_light_travel_direction() {
        let d = DVec3::new(0.3, -0.4, 0.8).normalize();
        let q = orientation_towards(gltf_from_rig(d));
        let shines = q * -DVec3::Z;
        assert!((shines + gltf_from_rig(d)).length() < 1e-12);
        // USD Z-up is the rig frame, USD Y-up glTF's.
        assert_eq!(usd_from_rig(d, UpAxis::Z), d);
        assert_eq!(usd_from_rig(d, UpAxis::Y), gltf_from_rig(d));
    }

    #[test]
    fn a_pov_area_light_grows_with_its_light_and_stays_finite() {
        let diameters: Vec<f64> = (1..=360).map(|deg| pov_area_light_diameter(1.0, f64::from(deg).to_radians())).collect();
        assert!(diameters.windows(2).all(|w| w[0] <= w[1]), "wider lights, wider disks");
        assert!(diameters.iter().all(|d| d.is_finite() && *d > 0.0));
        assert!((pov_area_light_diameter(1000.0, 1.0f64.to_radians()) - 2000.0 * 0.5f64.to_radians().tan()).abs() < 1e-12);
        assert_eq!(pov_area_light_diameter(1.0, std::f64::consts::TAU), pov_area_light_diameter(1.0, MAX_POV_AREA_LIGHT_DIAMETER));
    }

    #[test]
    fn units_match_reference_md() {
        assert_eq!(gltf_directional([1.0, 2.0, 0.5], false), ([0.5, 1.0, 0.25], 1366.0));
        assert_eq!(gltf_directional([1.0, 2.0, 0.5], true).1, 2.0);
        let c = pov_colour_from_irradiance([3.0 * std::f64::consts::PI; 3]);
        assert!((c[0] - 3.0).abs() < 1e-12);
        let (y, colour) = luminance_and_colour([1.0, 1.0, 1.0]);
        assert!((y - 1.0).abs() < 1e-12 && colour.iter().all(|c| (c - 1.0).abs() < 1e-12));
        // A sphere subtending 90° at distance 1 has radius sin 45°.
        assert!((sphere_radius_subtending(1.0, std::f64::consts::FRAC_PI_2) - 0.5f64.sqrt()).abs() < 1e-12);
    }
}
