//! Stage 7, the rig: lights and residual as the versioned JSON file every writer reads
//! (`"schema": "lightrig/1"`, documented in README.md, JSON Schema in
//! `src/rig.schema.json`).
//!
//! Reading a rig validates it: wrong schema, missing fields, non-finite or negative values and
//! non-unit directions are refused with a message that says which field is wrong. A rig written
//! by hand or by another tool needs only `schema`, `frame` and `lights`: what says where it came
//! from is then absent, its residual empty and its energy the sum of its lights.

use crate::error::{Error, Result};
use crate::input::{Clamped, Format, Source};
use crate::threshold::Threshold;
use serde::{Deserialize, Serialize};

/// The schema tag of this version of the rig file.
pub const SCHEMA: &str = "lightrig/1";

/// The rig frame's tag: Blender's world frame (crate::sphere).
pub const FRAME: &str = "blender-z-up";

/// The program, as rigs and every writer's files name it.
pub const GENERATOR: &str = concat!("lightrig ", env!("CARGO_PKG_VERSION"));

/// Name of the residual's SH basis (crate::sh).
pub const SH_BASIS: &str = "real-orthonormal-no-condon-shortley, z-up, index l*(l+1)+m";

/// A light rig: what lightrig found in one map.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rig {
    /// Always [`SCHEMA`].
    pub schema: String,
    /// The program that wrote the file ([`GENERATOR`]); none in a rig written by hand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub generator: Option<String>,
    /// Always [`FRAME`]: right-handed, +Z up, lat-long centre along +X, u = ¼ along +Y.
    pub frame: String,
    /// The map the rig was made from; none in a rig written by hand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<Source>,
    /// How it was made; none in a rig written by hand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameters: Option<Parameters>,
    /// Distant lights, brightest first.
    pub lights: Vec<RigLight>,
    /// What the lights leave, as spherical harmonics of radiance; [`Residual::none`] when a rig
    /// file gives none.
    #[serde(default = "Residual::none")]
    pub residual: Residual,
    /// Energy bookkeeping: map = lights + residual per channel; computed so when a rig file
    /// gives none.
    #[serde(default)]
    pub energy: Energy,
    /// What sanitising the map changed; none in a rig written by hand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clamped: Option<Clamped>,
}

/// The options a rig was made with and the statistics they led to.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Light-finding method.
    pub method: String,
    /// λ of τ = μ + λσ.
    pub lambda: f64,
    /// The light budget asked for, if any.
    pub lights_requested: Option<usize>,
    /// ε in steradians, if the budget was given that way.
    pub epsilon: Option<f64>,
    /// Order of the residual's SH expansion.
    pub sh_order: usize,
    /// μ, σ and τ of the map's luminance.
    pub threshold: Threshold,
    /// Connected components above τ.
    pub components: usize,
    /// Components that got no light (their energy is in the residual).
    pub components_in_residual: usize,
}

impl Parameters {
    /// Whether the rig was made by `method` (a hand-edited rig may name one lightrig lacks).
    pub fn made_by(&self, method: crate::methods::Method) -> bool {
        self.method == method.name()
    }
}

/// One distant light.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "LightFields")]
pub struct RigLight {
    /// Stable id, `light-NNN` by rank of power.
    pub id: String,
    /// Unit direction towards the light, rig frame.
    pub direction: [f64; 3],
    /// Irradiance at normal incidence E = Σ L·Ω, RGB, map units.
    pub irradiance: [f64; 3],
    /// Solid angle Ω, steradians.
    pub solid_angle: f64,
    /// Angular diameter of a disk of the light's core solid angle (crate::lights), radians.
    pub angular_diameter: f64,
    /// Mean radiance E/Ω, RGB, map units.
    pub radiance: [f64; 3],
    /// Index of the bright component it came from.
    pub component: usize,
    /// Number of map texels it stands for.
    pub texels: usize,
}

/// A light as a rig file may give it: one added by hand (or by another tool) needs only its id,
/// direction, irradiance and angular diameter; the rest is what lightrig would write for a disk
/// of that size, and `texels` 0 says it stands for no texel of the map.
#[derive(Deserialize)]
struct LightFields {
    id: String,
    direction: [f64; 3],
    irradiance: [f64; 3],
    solid_angle: Option<f64>,
    angular_diameter: f64,
    radiance: Option<[f64; 3]>,
    #[serde(default)]
    component: usize,
    #[serde(default)]
    texels: usize,
}

impl From<LightFields> for RigLight {
    fn from(f: LightFields) -> Self {
        let solid_angle = f.solid_angle.unwrap_or_else(|| crate::sphere::cap_solid_angle(f.angular_diameter));
        RigLight {
            id: f.id,
            direction: f.direction,
            irradiance: f.irradiance,
            solid_angle,
            angular_diameter: f.angular_diameter,
            radiance: f.radiance.unwrap_or(f.irradiance.map(|e| e / solid_angle)),
            component: f.component,
            texels: f.texels,
        }
    }
}

/// The residual illumination.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Residual {
    /// Order K of the expansion ((K + 1)² coefficients).
    pub sh_order: usize,
    /// The basis, [`SH_BASIS`].
    pub basis: String,
    /// Radiance coefficients L_lm, RGB, index l·(l + 1) + m.
    pub coefficients: Vec<[f64; 3]>,
    /// Σ L·Ω over the residual's texels, RGB (equals √(4π)·L_00 up to rounding).
    pub energy: [f64; 3],
}

impl Residual {
    /// No residual: order 0, its one coefficient zero.
    pub fn none() -> Self {
        Residual { sh_order: 0, basis: SH_BASIS.into(), coefficients: vec![[0.0; 3]], energy: [0.0; 3] }
    }

    /// True when the residual holds no light (the default puts every texel in a light): writers
    /// then leave out its environment light and image rather than ship a black one.
    pub fn is_empty(&self) -> bool {
        self.energy.iter().all(|&e| e <= 0.0)
    }
}

/// Energy per channel, Σ L·Ω.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Energy {
    /// The whole map.
    pub map: [f64; 3],
    /// All lights.
    pub lights: [f64; 3],
    /// The residual.
    pub residual: [f64; 3],
}

/// How far from 1 the length of a direction in a rig file may be: one typed by hand to three
/// decimals (`[0.707, 0.707, 0]`) is meant as a unit vector, and is read normalised.
const DIRECTION_LENGTH_TOLERANCE: f64 = 1e-2;

impl Rig {
    /// Σ E of the lights as they are now, per channel (an edit may have changed them since
    /// `energy.lights` was written).
    pub fn light_energy(&self) -> [f64; 3] {
        std::array::from_fn(|c| self.lights.iter().map(|l| l.irradiance[c]).sum())
    }

    /// Ids of the lights whose `radiance` is not `irradiance / solid_angle` (to 1e-9): an edit
    /// changed one and not the other, and may have meant a change the writers do not see, as
    /// they read a light's direction, irradiance and angular_diameter alone.
    pub fn edited_lights(&self) -> Vec<&str> {
        let agrees = |l: &RigLight| {
            (0..3).all(|c| (l.radiance[c] * l.solid_angle - l.irradiance[c]).abs() <= 1e-9 * l.irradiance[c].max(f64::MIN_POSITIVE))
        };
        self.lights.iter().filter(|l| !agrees(l)).map(|l| l.id.as_str()).collect()
    }

    /// The rig as pretty JSON with a final newline; floats are shortest round-trip decimals.
    pub fn to_json(&self) -> Vec<u8> {
        let mut out = serde_json::to_vec_pretty(self).expect("a rig always serialises");
        out.push(b'\n');
        out
    }

    /// Parses and validates a rig file.
    pub fn from_json(bytes: &[u8]) -> Result<Self> {
        // Some editors begin a UTF-8 file with a byte-order mark, which JSON does not allow.
        let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
        #[derive(Deserialize)]
        struct Tag {
            schema: Option<serde_json::Value>,
            energy: Option<serde::de::IgnoredAny>,
        }
        let tag: Tag = serde_json::from_slice(bytes).map_err(|e| match Format::sniff(bytes) {
            Ok(format) => Error::invalid(format!(
                "{} {} map, not a rig file: `lightrig extract` makes a rig of it, or writes a tool's format from it \
                 straight away (`-o OUT.gltf`)",
                if format == Format::Exr { "an" } else { "a" },
                format.name()
            )),
            Err(_) => Error::invalid(not_json(bytes, &e)),
        })?;
        match tag.schema {
            Some(serde_json::Value::String(s)) if s == SCHEMA => {}
            Some(other) => {
                return Err(Error::unsupported(format!("rig schema {other} is not supported (this lightrig reads \"{SCHEMA}\")")))
            }
            // No schema: a glTF file, the one JSON format lightrig writes, is named as one;
            // anything else is a rig that lacks its tag.
            None => {
                return Err(Error::invalid(crate::exporters::recognise(bytes).map_or_else(
                    || "not a rig file: no \"schema\" field (a rig file, even one written by hand, says \"schema\": \"lightrig/1\")".into(),
                    |recognised| recognised.not_a_rig(),
                )))
            }
        }
        let mut rig: Rig = serde_json::from_slice(bytes).map_err(|e| {
            // The tag has read the whole document, so serde's "trailing characters" here is an
            // array of three given more (an RGBA irradiance), named as such.
            let what = if e.to_string().starts_with("trailing characters") {
                format!("more than three values at line {} column {} (a direction is x, y, z and a colour R, G, B)", e.line(), e.column())
            } else {
                e.to_string()
            };
            Error::invalid(format!("invalid rig file: {what}"))
        })?;
        if tag.energy.is_none() {
            // A rig written by hand holds what its lights and residual hold, and no more.
            let (lights, residual) = (rig.light_energy(), rig.residual.energy);
            rig.energy = Energy { map: std::array::from_fn(|c| lights[c] + residual[c]), lights, residual };
        }
        // A direction as lightrig writes it is kept to the bit, so that export gives what
        // extract gave.
        for light in &mut rig.lights {
            let d = glam::DVec3::from_array(light.direction);
            let off = (d.length() - 1.0).abs();
            if off > 1e-12 && off <= DIRECTION_LENGTH_TOLERANCE {
                light.direction = d.normalize().to_array();
            }
        }
        rig.validate()?;
        Ok(rig)
    }

    /// Checks the invariants writers rely on.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: String| Err(Error::invalid(format!("invalid rig file: {what}")));
        if self.frame != FRAME {
            return bad(format!("frame {:?} is not {FRAME:?}", self.frame));
        }
        let finite_non_negative = |v: &[f64]| v.iter().all(|x| x.is_finite() && *x >= 0.0);
        let mut ids = std::collections::HashSet::new();
        for light in &self.lights {
            let id = &light.id;
            // Every target names a light by its id: in a comment of a POV-Ray include, as a USD
            // prim, a Mitsuba id, a Blender object. An edited rig may rename lights freely, but
            // each its own way and on one line.
            if id.is_empty() || id.chars().any(char::is_control) {
                return bad(format!("light {id:?}: an id must be one line of text, not empty"));
            }
            if !ids.insert(id) {
                return bad(format!("light {id}: two lights have this id; each needs its own"));
            }
            let d = light.direction;
            if !d.iter().all(|x| x.is_finite()) {
                return bad(format!("light {id}: direction is not finite"));
            }
            // Scaled by the largest component, so that no square underflows or overflows: a
            // length of 1e-160 or 1e200 is said as it is, not as 0 or inf.
            let d = glam::DVec3::from_array(d);
            let scale = d.abs().max_element();
            let len = if scale > 0.0 { (d / scale).length() * scale } else { 0.0 };
            if (len - 1.0).abs() > 1e-6 {
                let len = crate::report::given(format!("{len:.5e}").parse().expect("a number")); // six digits
                return bad(format!("light {id}: direction is not a unit vector (length {len}; within 1% is read as one)"));
            }
            // A disk on the sphere is at most the whole sphere, 2π across. Checked first: a light
            // added without a solid angle has one, and a radiance, from this.
            if !(light.angular_diameter > 0.0 && light.angular_diameter <= 2.0 * std::f64::consts::PI) {
                return bad(format!("light {id}: angular_diameter must be in (0, 2π] radians"));
            }
            if !finite_non_negative(&light.irradiance) || !finite_non_negative(&light.radiance) {
                return bad(format!("light {id}: irradiance and radiance must be finite and >= 0"));
            }
            if !(light.solid_angle.is_finite() && light.solid_angle > 0.0 && light.solid_angle <= 4.0 * std::f64::consts::PI) {
                return bad(format!("light {id}: solid_angle must be in (0, 4π]"));
            }
        }
        let r = &self.residual;
        if r.coefficients.len() != crate::sh::coefficient_count(r.sh_order) {
            return bad(format!(
                "residual: order {} needs {} coefficients, found {}",
                r.sh_order,
                crate::sh::coefficient_count(r.sh_order),
                r.coefficients.len()
            ));
        }
        if !r.coefficients.iter().flatten().all(|x| x.is_finite()) {
            return bad("residual: coefficients must be finite".into());
        }
        for (name, e) in [("map", self.energy.map), ("lights", self.energy.lights), ("residual", self.energy.residual)] {
            if !finite_non_negative(&e) {
                return bad(format!("energy.{name} must be finite and >= 0"));
            }
        }
        if !finite_non_negative(&r.energy) {
            return bad("residual.energy must be finite and >= 0".into());
        }
        Ok(())
    }
}

/// Why `bytes` is no rig, from serde's error; a NaN or an infinity, which Python's `json.dump`
/// writes as `NaN` and `Infinity` unless told `allow_nan=False`, is named, where serde says
/// "expected value". serde's column is 1-based, in bytes.
fn not_json(bytes: &[u8], e: &serde_json::Error) -> String {
    let line = bytes.split(|&b| b == b'\n').nth(e.line().saturating_sub(1)).unwrap_or_default();
    let at = line.get(e.column().saturating_sub(1)..).unwrap_or_default();
    match ["NaN", "Infinity"].into_iter().find(|word| at.starts_with(word.as_bytes())) {
        Some(word) => format!(
            "invalid rig file: {word} at line {} column {} is not JSON, and a rig's numbers are finite (Python's json.dump \
             writes NaN and Infinity unless allow_nan=False)",
            e.line(),
            e.column()
        ),
        None => format!("not a rig file (JSON error: {e})"),
    }
}
