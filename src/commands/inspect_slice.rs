//! `slice.svg`, drawn over `slice.png` (the field on the plane through the ray, rendered by
//! [`marchlab_render::inspect::slice`]): the primary ray (dashed; green up to its start when
//! depth_reuse started it there), each step's unbounding circle of
//! radius |d| (a `<g>` per step whose title is its row; hovering shows it), where it ended
//! (red), and the other rays (shadow rays, reflection and refraction segments) projected
//! onto the plane.

use marchlab_render::inspect::slice::SlicePlane;
use marchlab_render::inspect::Inspection;
use marchlab_scene::codes::RayKind;

/// `slice.svg` for a `size` slice of `plane`.
pub fn svg(found: &Inspection, plane: &SlicePlane, size: (u32, u32)) -> String {
    let (sw, sh) = (f64::from(size.0), f64::from(size.1));
    let scale = 1.0 / plane.scale(sw);
    let at = |p: glam::DVec3| plane.pixel(plane.uv(p), (sw, sh));
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{sw}\" height=\"{sh}\" viewBox=\"0 0 {sw} {sh}\">\n<image href=\"slice.png\" width=\"{sw}\" height=\"{sh}\"/>\n"
    );
    // Circles at most a few slices wide; NaN or unbounded values drawn not at all.
    let max_r = 4.0 * sw;
    let drawable = |v: &[f64]| v.iter().all(|x| x.is_finite() && x.abs() < 1e7);
    for ray in found
        .rays
        .iter()
        .filter(|r| r.kind.is_marched() || r.kind == RayKind::Shadow)
    {
        let o = glam::DVec3::from_array(ray.origin);
        let d = glam::DVec3::from_array(ray.direction);
        let end = ray.drawn_end();
        let (a, b) = (at(o + d * ray.start_t), at(o + d * end));
        if !drawable(&[a.0, a.1, b.0, b.1]) {
            continue;
        }
        let (colour, dash) = match ray.kind {
            RayKind::Primary => ("black", "6 4"),
            RayKind::Shadow => ("#c80", "2 3"),
            _ => ("#06c", "4 3"),
        };
        svg.push_str(&format!(
            "<line x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"{colour}\" stroke-dasharray=\"{dash}\"><title>{} ray {}: {} at t = {:.5}</title></line>\n",
            a.0, a.1, b.0, b.1, ray.kind.name(), ray.index, ray.stop.words(), ray.end_t
        ));
    }
    if let Some(ray) = found.primary() {
        let o = glam::DVec3::from_array(ray.origin);
        let d = glam::DVec3::from_array(ray.direction);
        if let Some(n) = ray.resumed_steps {
            // A depth_reuse start: the stretch the first sample proved empty, skipped.
            let (a, b) = (at(o), at(o + d * ray.start_t));
            if drawable(&[a.0, a.1, b.0, b.1]) {
                svg.push_str(&format!(
                    "<g id=\"reuse-start\"><title>depth_reuse: starts at t = {t:.5}, where the first sample proved its pixel's cone empty ({n} steps resumed)</title><line x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"#0a0\" stroke-width=\"3\" stroke-opacity=\"0.6\"/><circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"4\" fill=\"#0a0\"/></g>\n",
                    a.0, a.1, b.0, b.1, b.0, b.1, t = ray.start_t,
                ));
            }
        }
        for s in &ray.steps {
            let (cx, cy) = at(o + d * s.t);
            let r = (s.d.abs() * scale).min(max_r);
            if !drawable(&[cx, cy, r]) {
                continue;
            }
            svg.push_str(&format!(
                "<g id=\"step-{k}\"><title>step {k}: t {t:.5}, d {dd:.5}, step {st:.5}, omega {om:.3}</title><circle cx=\"{cx:.2}\" cy=\"{cy:.2}\" r=\"{r:.2}\" fill=\"none\" stroke=\"#222\"/><circle cx=\"{cx:.2}\" cy=\"{cy:.2}\" r=\"2\" fill=\"#222\"/></g>\n",
                k = s.k,
                t = s.t,
                dd = s.d,
                st = s.step,
                om = s.omega,
            ));
        }
        if let Some((cx, cy)) = ray
            .end()
            .map(|t| at(o + d * t))
            .filter(|p| drawable(&[p.0, p.1]))
        {
            svg.push_str(&format!(
                "<circle cx=\"{cx:.2}\" cy=\"{cy:.2}\" r=\"4\" fill=\"red\"><title>{} at t = {:.5}</title></circle>\n",
                ray.stop.words(),
                ray.end_t
            ));
        }
    }
    svg.push_str("</svg>\n");
    svg
}
