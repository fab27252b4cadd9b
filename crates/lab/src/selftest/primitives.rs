//! The probe shader's primitives (`uPrim` in probes/primitives.glsl) with their exact f64
//! distances: one table for the cases that compare every primitive (`cases_geometry`,
//! `cases_shapes`).

use glam::DVec3;

use crate::exact;

/// (uPrim, name, exact distance).
pub type Exact = (u32, &'static str, fn(DVec3) -> f64);

/// Every primitive the probe draws; the hex prism (10) last.
pub const PRIMITIVES: &[Exact] = &[
    (0, "sphere", |p| p.length() - 1.0),
    (1, "box", |p| exact::boxd(p, DVec3::new(1.0, 0.5, 0.25))),
    (2, "round box", |p| {
        exact::boxd(p, DVec3::new(0.8, 0.3, 0.3)) - 0.2
    }),
    (3, "torus", |p| {
        glam::DVec2::new(glam::DVec2::new(p.x, p.z).length() - 1.0, p.y).length() - 0.25
    }),
    (4, "capsule", |p| {
        exact::segment(p, DVec3::new(-0.5, 0.0, 0.0), DVec3::new(0.5, 0.2, 0.0)) - 0.3
    }),
    (5, "cylinder", |p| {
        let d = glam::DVec2::new(glam::DVec2::new(p.x, p.z).length() - 0.5, p.y.abs() - 1.0);
        d.max_element().min(0.0) + d.max(glam::DVec2::ZERO).length()
    }),
    (6, "octahedron", |p| exact::octahedron(p, 1.0)),
    (7, "plane", |p| p.dot(DVec3::new(1.0, 2.0, 2.0) / 3.0) - 0.5),
    (8, "cone", |p| exact::cone(p, 0.5, 1.0)),
    (10, "hex prism", |p| exact::hexprism(p, 0.6, 0.4)),
];
