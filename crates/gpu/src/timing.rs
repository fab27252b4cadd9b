//! GL timer queries (`GL_TIME_ELAPSED`) around one draw. Only reported where the driver's
//! figures are real: on llvmpipe they are not the frame's cost (see [`super::GlInfo`]).

use glow::HasContext;

/// Start a `TIME_ELAPSED` query; None when the driver has no queries.
pub fn begin(gl: &glow::Context) -> Option<glow::Query> {
    // SAFETY: a query object on the current context.
    unsafe {
        let q = gl.create_query().ok()?;
        gl.begin_query(glow::TIME_ELAPSED, q);
        Some(q)
    }
}

/// End the query and wait for its result in milliseconds.
pub fn end(gl: &glow::Context, q: glow::Query) -> f64 {
    // SAFETY: q was begun by `begin` on this context.
    unsafe {
        gl.end_query(glow::TIME_ELAPSED);
        let ns = gl.get_query_parameter_u64(q, glow::QUERY_RESULT);
        gl.delete_query(q);
        ns as f64 / 1e6
    }
}
