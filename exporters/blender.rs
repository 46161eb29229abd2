//! Blender Python script (.py): run with `blender --python rig.py` or from the Text editor. It
//! embeds the rig file as data and the add-on's own builder module
//! (blender_addon/lightrig/rig_builder.py, included at build time: one source of truth), which
//! makes Sun lights of strength Y(E), colour E/Y(E) and angle = angular diameter under one empty,
//! and by default makes the residual image beside the script the world.
//!
//! The rig travels as a JSON string literal parsed with `json.loads`: JSON string escapes are
//! valid Python escapes, so nothing in a file name can become code.

use super::{irradiance_fits_f32, residual, Exporter, FormatInfo, Options, Written};
use crate::error::Result;
use crate::rig::Rig;

/// The builder shared with the add-on.
const BUILDER: &str = include_str!("../blender_addon/lightrig/rig_builder.py");

/// The Blender script writer.
pub struct BlenderScript;

impl Exporter for BlenderScript {
    fn reads(&self) -> &'static [&'static str] {
        &["--keep-world", "--residual-width"]
    }

    fn info(&self) -> FormatInfo {
        FormatInfo {
            name: "blender",
            extensions: &["py"],
            description: "Blender Python script: Sun lights under an empty, the residual as the world",
            family: "Blender Python",
            begins_with: b"# Light rig for Blender",
        }
    }

    fn leaves_out_residual(&self, options: &Options) -> Option<&'static str> {
        (!options.blender_world).then_some("--keep-world")
    }

    fn write(&self, rig: &Rig, options: &Options) -> Result<Written> {
        irradiance_fits_f32(rig, "Blender")?;
        let image = if options.blender_world { residual::image_file(rig, options)? } else { None };
        let rig_json = String::from_utf8(rig.to_json()).expect("rig JSON is UTF-8");
        let literal = |s: &str| serde_json::to_string(s).expect("strings serialise");
        let world_mode = if options.blender_world { "residual" } else { "keep" };
        let mut s = String::new();
        s.push_str("# Light rig for Blender, written by lightrig. Run: blender --python THIS_FILE\n");
        s.push_str("# (or open it in the Text editor and press Run Script).\n\n");
        s.push_str(BUILDER);
        s.push_str("\n\n# The rig, as data.\n");
        s.push_str(&format!("RIG_JSON = {}\n", literal(&rig_json)));
        // None for an empty residual: the world is then black (build_rig).
        let image_literal = image.as_ref().map_or("None".to_owned(), |(name, _)| literal(name));
        s.push_str(&format!("RESIDUAL_IMAGE = {image_literal}\n"));
        s.push_str(&format!("WORLD_MODE = {}\n", literal(world_mode)));
        // A rig is named for its map (build_rig); one that names none, for this file, so that
        // two such rigs in a scene stay two.
        let name = if rig.source.is_some() { "None".to_owned() } else { literal(&format!("LightRig {}", options.stem)) };
        s.push_str(&format!("RIG_NAME = {name}\n"));
        s.push_str(
            "\n\nif __name__ == \"__main__\":\n    import json\n\n    \
             residual = RESIDUAL_IMAGE and beside_script(globals().get(\"__file__\", \"\"), RESIDUAL_IMAGE)\n    \
             build_rig(json.loads(RIG_JSON), residual_image=residual, world_mode=WORLD_MODE, name=RIG_NAME)\n",
        );
        Ok(Written { main: s.into_bytes(), sidecars: image.into_iter().collect() })
    }
}
