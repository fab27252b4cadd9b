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
use crate::shader::Reads;

/// What to build.
pub struct BuildRequest {
    /// Increases with each request; replies to older ones are stale.
    pub generation: u64,
    /// The scene.
    pub config: SceneConfig,
    /// Shader roots.
    pub project: Project,
}

/// A program linked and warmed on the worker.
pub struct Built {
    /// The program (valid in the window's context through sharing).
    pub program: Program,
    /// Its source and specs.
    pub assembly: Box<Assembly>,
    /// Assemble + compile + link + warm time.
    pub compile_ms: f64,
}

/// What came of a request.
pub struct BuildReply {
    /// Request generation.
    pub generation: u64,
    /// Every file the build read (hashes of the bytes) or looked for in vain.
    pub reads: Reads,
    /// The program, or why there is none (the window keeps its last good one).
    pub result: Result<Built, BuildError>,
}

/// Stack of every thread that calls the driver's compiler: GLSL front ends recurse on
/// long expressions. Reserved address space, not memory.
pub const COMPILER_STACK: usize = 256 << 20;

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
            .stack_size(COMPILER_STACK)
            .spawn(move || {
                let SharedContext { context, display } = shared;
                let current: Result<Box<dyn std::any::Any>, String> = match context {
                    glutin::context::NotCurrentContext::Egl(c) => c
                        .make_current_surfaceless()
                        .map(|c| Box::new(c) as Box<dyn std::any::Any>)
                        .map_err(|e| e.to_string()),
                    glutin::context::NotCurrentContext::Glx(c) => c
                        .make_current_surfaceless()
                        .map(|c| Box::new(c) as Box<dyn std::any::Any>)
                        .map_err(|e| e.to_string()),
                    #[allow(unreachable_patterns)]
                    _ => Err("unsupported GL platform".into()),
                };
                // Without a working context every request still gets an answer, so nothing
                // (the console, the first frame) waits forever.
                let refuse = |why: String| {
                    eprintln!("compile worker: {why}");
                    while let Ok(req) = rx.recv() {
                        let error = BuildError::Other(format!(
                            "the compile worker is unavailable: {why}; restart marchlab"
                        ));
                        reply(BuildReply {
                            generation: req.generation,
                            reads: Reads::default(),
                            result: Err(error),
                        });
                    }
                };
                let context = match current {
                    Ok(c) => c,
                    Err(e) => return refuse(format!("cannot make its GL context current ({e})")),
                };
                // SAFETY: the shared context is current on this thread.
                let gl = Arc::new(unsafe {
                    glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s))
                });
                let engine = match Engine::new(gl.clone()) {
                    Ok(e) => e,
                    Err(e) => return refuse(e.to_string()),
                };
                let warm_target = Target::new(&gl, 16, 16).ok();
                while let Ok(mut req) = rx.recv() {
                    while let Ok(newer) = rx.try_recv() {
                        req = newer;
                    }
                    let start = std::time::Instant::now();
                    let (result, reads) = engine.build_traced(&req.project, &req.config);
                    let result = result.map(|(mut program, assembly, _)| {
                        if let Some(t) = &warm_target {
                            engine.warm(&mut program, t, &req.config, &assembly.specs);
                        }
                        Built {
                            program,
                            assembly: Box::new(assembly),
                            compile_ms: start.elapsed().as_secs_f64() * 1e3,
                        }
                    });
                    reply(BuildReply {
                        generation: req.generation,
                        reads,
                        result,
                    });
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
