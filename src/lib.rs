//! lightrig finds the lights in an HDR environment map and writes them as a light rig: a few
//! distant lights plus a smooth spherical-harmonic residual, following "Structured Importance
//! Sampling of Environment Maps" (Agarwal, Ramamoorthi, Belongie and Jensen, SIGGRAPH 2003).
//!
//! One module per stage of the pipeline, in order:
//! [`input`] (load) → [`sphere`] (geometry) → [`threshold`] → [`components`] → [`partition`]
//! → [`refine`] → [`descent`] (its map side by [`zonal`] convolution) → [`lights`] and [`sh`]
//! (residual) → [`rig`]; [`pipeline`] runs them all. Every unit and axis conversion lives in
//! [`units`].
//!
//! # Example
//!
//! The bundled sample map as a rig of 16 lights, written as its rig file and as glTF, as
//! `lightrig extract samples/sunrise.exr --lights 16 -o rig.json -o rig.gltf` writes them:
//!
//! ```
//! use lightrig::exporters::{self, Options};
//! use lightrig::input::{self, LoadOptions};
//! use lightrig::pipeline::{self, Budget, Params};
//!
//! let loaded = input::load("samples/sunrise.exr".as_ref(), &LoadOptions::default())?;
//! let params = Params { budget: Budget::Lights(16), ..Params::default() };
//! let rig = pipeline::extract(&loaded, &params, &|stage| eprintln!("{stage}"))?;
//! assert_eq!(rig.lights.len(), 16);
//! // The lights and the residual hold the map's light, Σ L·Ω per channel, to rounding.
//! let energy = &rig.energy;
//! assert!((0..3).all(|c| (energy.lights[c] + energy.residual[c] - energy.map[c]).abs() < 1e-12 * energy.map[c]));
//!
//! let rig_file = rig.to_json();
//! let gltf = exporters::by_name("gltf").expect("a glTF writer").write(&rig, &Options::default())?;
//! assert!(rig_file.starts_with(b"{") && gltf.main.starts_with(b"{") && gltf.sidecars.is_empty());
//! # Ok::<(), lightrig::Error>(())
//! ```
// Safe Rust only: the fuzz targets (tests/fuzz) run without a sanitizer on that promise.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod batch;
pub mod cli;
pub mod compare;
pub mod components;
pub mod descent;
pub mod error;
pub mod input;
pub mod lights;
pub mod methods;
pub mod metrics;
pub mod output;
pub mod overlay;
pub mod partition;
pub mod pipeline;
pub mod preview;
pub mod refine;
pub mod report;
pub mod rig;
pub mod sh;
pub mod sphere;
pub mod stdio;
pub mod text;
pub mod threshold;
pub mod units;
pub mod zonal;

pub use error::{Error, Result};

#[path = "../exporters/mod.rs"]
pub mod exporters;
