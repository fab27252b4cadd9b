//! Finding an error that names its file and line ([`Located`], from `marchlab_shader`) in
//! an anyhow chain: the one place that knows which library types implement it (anyhow
//! erases the type, so the chain is asked for each).

use marchlab_shader::Located;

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
        marchlab_render::engine::BuildError,
        marchlab_scene::scene::SceneError,
        marchlab_shader::AssembleError,
        marchlab_scene::preset::PresetError,
        marchlab_render::engine::image_file::TextureError,
        marchlab_scene::scene::ProjectError,
        marchlab_scene::dialects::shadertoy::import::ImportError,
    );
    None
}
