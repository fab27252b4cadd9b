//! Finding a [`Located`] error in an error chain: the one place that knows which library
//! types implement it (anyhow erases the type, so the chain is asked for each).

use crate::shader::Located;

/// Whether a cause in `e`'s chain names its file and line (the edge prints it as it is).
pub fn in_chain(e: &anyhow::Error) -> bool {
    e.chain()
        .any(|c| as_located(c).is_some_and(|l| l.is_located()))
}

fn as_located<'a>(c: &'a (dyn std::error::Error + 'static)) -> Option<&'a dyn Located> {
    macro_rules! first_of {
        ($($t:ty),* $(,)?) => {
            $(if let Some(x) = c.downcast_ref::<$t>() {
                return Some(x);
            })*
        };
    }
    first_of!(
        crate::engine::BuildError,
        crate::scene::SceneError,
        crate::shader::AssembleError,
        crate::preset::PresetError,
        crate::gpu::texture::TextureError,
        crate::shadertoy::ProjectError,
        crate::shadertoy::import::ImportError,
    );
    None
}
