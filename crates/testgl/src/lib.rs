//! What the GL crates' tests share: a real headless context (never a mock: every figure is
//! the driver's) and the checkout's library and presets. A dev-dependency only.

use std::path::PathBuf;

use marchlab_gpu::HeadlessContext;
use marchlab_scene::scene::Project;

/// Test image width: small, llvmpipe is slow.
pub const W: u32 = 160;
/// Test image height.
pub const H: u32 = 120;

/// The checkout's root (this crate lives in `crates/testgl`).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A headless GL context on Mesa's EGL; panics with what to install when there is none.
pub fn context() -> HeadlessContext {
    HeadlessContext::new().unwrap_or_else(|e| {
        panic!("no headless GL context ({e}); install Mesa's EGL (libegl1, libgl1-mesa-dri)")
    })
}

/// The checkout's shader library and presets.
pub fn project() -> Project {
    let root = repo_root();
    Project {
        shader_roots: vec![root.join("shaders").canonicalize().expect("shaders dir")],
        presets_dir: root.join("presets").canonicalize().expect("presets dir"),
        fallback_presets: None,
    }
}
