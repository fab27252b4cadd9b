//! The compile workers: threads with their own GL contexts sharing objects with the
//! window's. Each assembles, compiles, links and warms (one draw into a small target of
//! the same formats, since llvmpipe JIT-compiles at the first draw), then hands the
//! program over. The render thread never waits for a compile. One worker builds the
//! user's programs (a queued request is replaced by a newer one); a second, at low CPU
//! priority, prefetches programs for the cache and starts nothing while a user build waits
//! or runs ([`BuildQueue`]).

use std::sync::Arc;

use glutin::prelude::*;

use super::gl_window::SharedContext;
use marchlab_gpu::{Program, Target};
use marchlab_live::build_queue::{BuildQueue, SharedQueue};
use marchlab_render::engine::BuildError;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Assembly, Project, SceneConfig};
use marchlab_shader::Reads;

/// What to build.
pub struct BuildRequest {
    /// Increases with each request; replies to older ones are stale.
    pub generation: u64,
    /// The scene.
    pub config: SceneConfig,
    /// Shader roots.
    pub project: Project,
    /// A prefetch for the cache (its label for the log), not a user build.
    pub background: Option<String>,
}

/// A program linked and warmed on the worker.
pub struct Built {
    /// The program (valid in the window's context through sharing).
    pub program: Program,
    /// Its source and specs.
    pub assembly: Box<Assembly>,
    /// Assemble + compile + link + warm time.
    pub compile_ms: f64,
    /// Taken from the program cache, not compiled.
    pub cached: bool,
}

/// What came of a request.
pub struct BuildReply {
    /// Request generation.
    pub generation: u64,
    /// Every file the build read (hashes of the bytes) or looked for in vain.
    pub reads: Reads,
    /// The program, or why there is none (the window keeps its last good one).
    pub result: Result<Built, BuildError>,
    /// The request's prefetch label, when it was one.
    pub background: Option<String>,
}

/// Handle to the worker threads; dropping it stops them and waits for them, so no thread is
/// inside the driver when the window's context and the process are torn down (a compile
/// still running at exit corrupted Mesa's heap: "double free or corruption" after `quit`).
pub struct Worker {
    queue: Arc<SharedQueue<BuildRequest>>,
    threads: Vec<std::thread::JoinHandle<()>>,
}

impl Worker {
    /// Start the user worker on `user` and, when given, the prefetch worker on
    /// `background`; `reply` is called from the worker threads.
    pub fn start(
        user: SharedContext,
        background: Option<SharedContext>,
        reply: impl Fn(BuildReply) + Send + Sync + 'static,
    ) -> Self {
        let queue: Arc<SharedQueue<BuildRequest>> = Arc::new(SharedQueue::default());
        let reply = Arc::new(reply);
        let mut threads = Vec::new();
        for (shared, bg) in std::iter::once((user, false)).chain(background.map(|b| (b, true))) {
            let (queue, reply) = (queue.clone(), reply.clone());
            let name = if bg {
                "marchlab-prefetch"
            } else {
                "marchlab-compile"
            };
            let spawned = std::thread::Builder::new()
                .name(name.into())
                .stack_size(marchlab_gpu::COMPILER_STACK)
                .spawn(move || run(shared, &queue, bg, &*reply));
            match spawned {
                Ok(t) => threads.push(t),
                Err(e) => super::log::line(format_args!("cannot start the {name} thread: {e}")),
            }
        }
        Self { queue, threads }
    }

    /// Queue a user build (replacing one not started yet).
    pub fn request(&self, req: BuildRequest) {
        self.queue.update(|q| q.push_user(req));
    }

    /// Queue prefetches, dropping those of an older scene.
    pub fn prefetch(&self, reqs: Vec<BuildRequest>) {
        self.queue.update(|q| {
            q.clear_background();
            for r in reqs {
                q.push_background(r);
            }
        });
    }

    /// Prefetches not started yet.
    pub fn prefetch_pending(&self) -> usize {
        let mut n = 0;
        self.queue.update(|q| n = q.background_len());
        n
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.queue.close();
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

/// Below normal CPU priority, so prefetching yields to the frame and to user builds.
fn lower_priority() {
    #[cfg(target_os = "linux")]
    // SAFETY: setpriority on this thread's id; no memory is touched.
    unsafe {
        let tid = libc::gettid();
        libc::setpriority(libc::PRIO_PROCESS, tid as libc::id_t, 10);
    }
}

/// One worker's side of the queue: which requests it takes and where it answers.
struct Service<'a> {
    queue: &'a SharedQueue<BuildRequest>,
    background: bool,
    reply: &'a dyn Fn(BuildReply),
}

impl Service<'_> {
    fn next(&self) -> Option<BuildRequest> {
        if self.background {
            self.queue.wait_background()
        } else {
            self.queue.wait_user()
        }
    }

    fn done(&self) {
        if !self.background {
            self.queue.update(BuildQueue::user_done);
        }
    }

    /// Without a working context every request still gets an answer, so nothing (the
    /// console, the first frame) waits forever.
    fn refuse(&self, why: String) {
        super::log::line(format_args!("compile worker: {why}"));
        while let Some(req) = self.next() {
            let error = BuildError::Gl(marchlab_gpu::GlError::new(
                "the compile worker",
                why.clone(),
            ));
            (self.reply)(BuildReply {
                generation: req.generation,
                reads: Reads::default(),
                result: Err(error),
                background: req.background,
            });
            self.done();
        }
    }

    /// Build each request (and draw it once, so the driver finishes the program) until the
    /// queue closes.
    fn serve(&self, engine: &Engine, gl: &Arc<glow::Context>) {
        let warm_target = Target::new(gl, 16, 16).ok();
        while let Some(req) = self.next() {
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
                    cached: false,
                }
            });
            (self.reply)(BuildReply {
                generation: req.generation,
                reads,
                result,
                background: req.background,
            });
            self.done();
        }
    }
}

/// Make the shared context current on this thread, without a surface.
fn make_current(
    context: glutin::context::NotCurrentContext,
) -> Result<Box<dyn std::any::Any>, super::errors::WindowError> {
    let step = "cannot make its GL context current";
    match context {
        glutin::context::NotCurrentContext::Egl(c) => c
            .make_current_surfaceless()
            .map(|c| Box::new(c) as Box<dyn std::any::Any>)
            .map_err(|e| super::errors::WindowError::new(step, e)),
        glutin::context::NotCurrentContext::Glx(c) => c
            .make_current_surfaceless()
            .map(|c| Box::new(c) as Box<dyn std::any::Any>)
            .map_err(|e| super::errors::WindowError::new(step, e)),
        #[allow(unreachable_patterns)]
        _ => Err(super::errors::WindowError::new(
            step,
            "unsupported GL platform",
        )),
    }
}

fn run(
    shared: SharedContext,
    queue: &SharedQueue<BuildRequest>,
    background: bool,
    reply: &dyn Fn(BuildReply),
) {
    if background {
        lower_priority();
    }
    let service = Service {
        queue,
        background,
        reply,
    };
    let SharedContext { context, display } = shared;
    let context = match make_current(context) {
        Ok(c) => c,
        Err(e) => return service.refuse(e.to_string()),
    };
    // SAFETY: the shared context is current on this thread.
    let gl = Arc::new(unsafe {
        glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s))
    });
    match Engine::new(gl.clone()) {
        Ok(engine) => service.serve(&engine, &gl),
        Err(e) => service.refuse(e.to_string()),
    }
    drop(context);
}
