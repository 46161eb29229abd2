//! lightrig finds the lights in an HDR environment map and writes them as a light rig: a few
//! distant lights plus a smooth spherical-harmonic residual, following "Structured Importance
//! Sampling of Environment Maps" (Agarwal, Ramamoorthi, Belongie and Jensen, SIGGRAPH 2003).
//!
//! One module per stage of the pipeline, in order:
//! [`input`] (load) → [`sphere`] (geometry) → [`threshold`] → [`components`] → [`partition`]
//! → [`refine`] → [`descent`] (its map side by [`zonal`] convolution) → [`lights`] and [`sh`]
//! (residual) → [`rig`]; [`pipeline`] runs them all. Every unit and axis conversion lives in
//! [`units`].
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
