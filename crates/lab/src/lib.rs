//! The lab, apart from the window: what marchlab measures and proves.
//!
//! - [`exact`]: f64 reference geometry (distances, ray hits) that both the selftest and the
//!   library table check against; it depends on nothing else here, so neither uses the other
//!   through it.
//! - [`sdf_table`]: one row per function of `shaders/lib` with its promise, proved in f64.
//! - [`selftest`]: the catalogue of numerically hard cases run on the GL driver, and its
//!   mutants.
//! - The measure tools: [`image_diff`], [`metric`], [`measure`], [`stats`], [`accuracy`],
//!   [`ghosting`], [`golden`], [`report`], [`plot`], [`baseline`], and [`save_patterns`]
//!   (how editors write a file, for the reload soak and tests).

pub mod accuracy;
pub mod args;
pub mod baseline;
pub mod commands;
pub mod exact;
pub mod ghosting;
pub mod golden;
pub mod image_diff;
pub mod measure;
pub mod metric;
pub mod plot;
pub mod report;
pub mod save_patterns;
pub mod sdf_table;
pub mod selftest;
pub mod stats;
