//! glTF 2.0 with KHR_lights_punctual (ratified), as .gltf (JSON) or .glb (binary container with
//! the JSON chunk only), built with the `gltf-json` crate.
//!
//! Each light is a node named by its id holding a directional light; a directional light shines
//! along its node's local −Z, so the node's rotation turns +Z towards the light, in glTF's
//! Y-up axes. Colour and intensity come from `units::gltf_directional`: colour = E over its
//! largest channel (glTF bounds colours to [0, 1]), intensity = that channel × 683 lux.
//! The residual rides along as fill lights ([`super::residual::fill_lights`]), so the file on its
//! own carries the whole map's energy.

use super::residual::fill_lights;
use super::{fits_f32, Exporter, FormatInfo, GltfUnits, Options, Written};
use crate::error::{Error, Result};
use crate::rig::{Rig, GENERATOR};
use crate::units::{gltf_directional, gltf_from_rig, orientation_towards};
use glam::DVec3;
use gltf_json::extensions::scene::khr_lights_punctual as khr;
use gltf_json::validation::Checked;
use gltf_json::Index;

/// The glTF writer; `binary` selects .glb.
pub struct Gltf {
    /// Write a .glb container instead of .gltf JSON.
    pub binary: bool,
}

impl Exporter for Gltf {
    fn reads(&self) -> &'static [&'static str] {
        &["--gltf-units", "--fill-lights"]
    }

    fn is_binary(&self) -> bool {
        self.binary
    }

    fn info(&self) -> FormatInfo {
        if self.binary {
            FormatInfo {
                name: "glb",
                extensions: &["glb"],
                description: "binary glTF 2.0, KHR_lights_punctual directional lights + residual fill lights",
                family: "glTF",
                begins_with: b"glTF\x02\0\0\0",
            }
        } else {
            FormatInfo {
                name: "gltf",
                extensions: &["gltf"],
                description: "glTF 2.0 JSON, KHR_lights_punctual directional lights + residual fill lights",
                family: "glTF",
                // gltf-json writes `asset` first, and a rig file begins with its "schema".
                begins_with: b"{\n  \"asset\": {",
            }
        }
    }

    fn leaves_out_residual(&self, options: &Options) -> Option<&'static str> {
        (options.fill_lights == 0).then_some("--fill-lights 0")
    }

    fn write(&self, rig: &Rig, options: &Options) -> Result<Written> {
        let root = document(rig, options)?;
        let json = gltf_json::serialize::to_vec_pretty(&root).map_err(|e| Error::invalid(format!("could not serialise glTF: {e}")))?;
        let main = if self.binary {
            let glb =
                gltf::binary::Glb { header: gltf::binary::Header { magic: *b"glTF", version: 2, length: 0 }, json: json.into(), bin: None };
            glb.to_vec().map_err(|e| Error::invalid(format!("could not write GLB: {e}")))?
        } else {
            let mut json = json;
            json.push(b'\n');
            json
        };
        Ok(Written { main, sidecars: Vec::new() })
    }
}

fn document(rig: &Rig, options: &Options) -> Result<gltf_json::Root> {
    let unitless = options.gltf_units == GltfUnits::Unitless;
    let fills = fill_lights(rig, options.fill_lights);
    let all = rig
        .lights
        .iter()
        .map(|l| (l.id.clone(), DVec3::from_array(l.direction), l.irradiance))
        .chain(fills.iter().enumerate().map(|(i, f)| (format!("fill-{i:02}"), f.direction, f.irradiance)));

    let mut lights = Vec::new();
    let mut nodes = Vec::new();
    for (i, (name, direction, irradiance)) in all.enumerate() {
        let (colour, intensity) = gltf_directional(irradiance, unitless);
        fits_f32(intensity, "glTF", &name, if unitless { "intensity" } else { "intensity in lux" })?;
        lights.push(khr::Light {
            color: colour.map(|c| c as f32),
            extensions: None,
            extras: None,
            intensity: intensity as f32,
            name: Some(name.clone()),
            range: None,
            spot: None,
            type_: Checked::Valid(khr::Type::Directional),
        });
        let q = orientation_towards(gltf_from_rig(direction));
        nodes.push(gltf_json::Node {
            name: Some(name),
            rotation: Some(gltf_json::scene::UnitQuaternion([q.x as f32, q.y as f32, q.z as f32, q.w as f32])),
            extensions: Some(gltf_json::extensions::scene::Node {
                khr_lights_punctual: Some(khr::KhrLightsPunctual { light: Index::new(i as u32) }),
            }),
            ..Default::default()
        });
    }
    let children: Vec<Index<gltf_json::Node>> = (0..nodes.len() as u32).map(Index::new).collect();
    let mut provenance = serde_json::json!({
        "schema": rig.schema,
        "lights": rig.lights.len(),
        "fill_lights": fills.len(),
        "units": if unitless { "unitless" } else { "lux = 683 x irradiance" },
    });
    if let Some(source) = &rig.source {
        provenance["source"] = source.path.clone().into();
        provenance["sha256"] = source.sha256.clone().into();
    }
    let provenance = serde_json::json!({ "lightrig": provenance });
    nodes.push(gltf_json::Node {
        name: Some("LightRig".into()),
        // glTF refuses an empty array: a rig with no light is the node alone.
        children: (!children.is_empty()).then_some(children),
        extras: serde_json::value::to_raw_value(&provenance).ok(),
        ..Default::default()
    });
    Ok(gltf_json::Root {
        asset: gltf_json::Asset { generator: Some(GENERATOR.into()), version: "2.0".into(), ..Default::default() },
        scene: Some(Index::new(0)),
        scenes: vec![gltf_json::Scene {
            name: Some("LightRig".into()),
            nodes: vec![Index::new(nodes.len() as u32 - 1)],
            extensions: None,
            extras: None,
        }],
        nodes,
        extensions_used: if lights.is_empty() { Vec::new() } else { vec!["KHR_lights_punctual".into()] },
        extensions: (!lights.is_empty()).then_some(gltf_json::extensions::root::Root {
            khr_lights_punctual: Some(gltf_json::extensions::root::KhrLightsPunctual { lights }),
        }),
        ..Default::default()
    })
}
