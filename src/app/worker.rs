//! The compile worker: a thread with its own GL context sharing objects with the window's.
//! It assembles, compiles, links and warms (one draw into a small target of the same
//! formats, since llvmpipe JIT-compiles at the first draw), then hands the program over.
//! The render thread never waits for a compile. Requests queued behind a newer one are
//! dropped.

use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;

use glutin::prelude::*;

use super::gl_window::SharedContext;
use crate::engine::Engine;
use crate::gpu::{Program, Target};
use crate::scene::{Assembly, BuildError, Project, SceneConfig};

/// What to build.
pub struct BuildRequest {
    /// Increases with each request; replies to older ones are stale.
    pub generation: u64,
    /// The scene.
    pub config: SceneConfig,
    /// Shader roots.
    pub project: Project,
}

/// What came of it.
pub enum BuildReply {
    /// Linked and warmed.
    Ok {
        /// Request generation.
        generation: u64,
        /// The program (valid in the window's context through sharing).
        program: Program,
        /// Its source and specs.
        assembly: Box<Assembly>,
        /// Assemble + compile + link + warm time.
        compile_ms: f64,
    },
    /// Failed; the window keeps its last good program.
    Err {
        /// Request generation.
        generation: u64,
        /// Why.
        error: BuildError,
    },
}

/// Handle to the worker thread.
pub struct Worker {
    tx: Sender<BuildRequest>,
}

impl Worker {
    /// Start the worker on `shared`; `reply` is called from the worker thread.
    pub fn start(shared: SharedContext, reply: impl Fn(BuildReply) + Send + 'static) -> Self {
        let (tx, rx): (Sender<BuildRequest>, Receiver<BuildRequest>) = channel();
        std::thread::Builder::new()
            .name("marchlab-compile".into())
            .spawn(move || {
                let SharedContext { context, display } = shared;
                let current: Result<Box<dyn std::any::Any>, String> = match context {
                    glutin::context::NotCurrentContext::Egl(c) => c.make_current_surfaceless().map(|c| Box::new(c) as Box<dyn std::any::Any>).map_err(|e| e.to_string()),
                    glutin::context::NotCurrentContext::Glx(c) => c.make_current_surfaceless().map(|c| Box::new(c) as Box<dyn std::any::Any>).map_err(|e| e.to_string()),
                    #[allow(unreachable_patterns)]
                    _ => Err("unsupported GL platform".into()),
                };
                let context = match current {
                    Ok(c) => c,
                    Err(e) => {
                        eprintln!("compile worker: cannot make its context current ({e}); reloads are disabled");
                        return;
                    }
                };
                // SAFETY: the shared context is current on this thread.
                let gl = Arc::new(unsafe { glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s)) });
                let engine = match Engine::new(gl.clone()) {
                    Ok(e) => e,
                    Err(e) => {
                        eprintln!("compile worker: {e}");
                        return;
                    }
                };
                let warm_target = Target::new(&gl, 16, 16).ok();
                while let Ok(mut req) = rx.recv() {
                    while let Ok(newer) = rx.try_recv() {
                        req = newer;
                    }
                    let start = std::time::Instant::now();
                    let out = match engine.build(&req.project, &req.config) {
                        Ok((mut program, assembly, _)) => {
                            if let Some(t) = &warm_target {
                                engine.warm(&mut program, t, &req.config, &assembly.specs);
                            }
                            BuildReply::Ok { generation: req.generation, program, assembly: Box::new(assembly), compile_ms: start.elapsed().as_secs_f64() * 1e3 }
                        }
                        Err(error) => BuildReply::Err { generation: req.generation, error },
                    };
                    reply(out);
                }
                drop(context);
            })
            .expect("spawn the compile worker thread");
        Self { tx }
    }

    /// Queue a build.
    pub fn request(&self, req: BuildRequest) {
        let _ = self.tx.send(req);
    }
}
