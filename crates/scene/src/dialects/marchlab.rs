//! marchlab's own scenes: a complete `main` in GLSL 3.30 with the library's includes; its
//! home adds nothing to the file.

use marchlab_shader::dialects::Dialect;

/// marchlab's own home.
pub(crate) struct Marchlab;

impl super::Home for Marchlab {
    fn dialect(&self) -> Dialect {
        Dialect::Marchlab
    }
}
