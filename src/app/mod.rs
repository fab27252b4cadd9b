//! The interactive playground: a winit window drawing through the same [`Engine`] as the
//! headless commands (into an offscreen [`Target`], blitted to the window), an egui
//! overlay, a compile worker on a shared context, file watching and a stdin console.

mod answers;
mod builds;
pub mod client;
pub mod console;
mod console_args;
mod controls;
pub mod errors;
mod frame;
mod gl_window;
mod input_events;
mod inspector;
mod keyboard;
mod log;
mod motion;
mod motion_state;
mod output_window;
mod overlay;
mod session;
mod sound;
mod stage;
mod stage_audio;
mod stage_midi;
mod state;
mod ui;
mod ui_inspect;
mod ui_path;
mod ui_rects;
mod ui_stage;
mod ui_timing;
mod worker;

use std::path::PathBuf;
use std::time::Instant;

use winit::application::ApplicationHandler;
use winit::event::StartCause;
use winit::event::{ElementState, MouseButton, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopProxy};
use winit::keyboard::PhysicalKey;
use winit::window::WindowId;

use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};
use session::Session;
pub use stage::StageOptions;

/// What the window is opened with.
pub struct RunOptions {
    /// Shader roots and presets.
    pub project: Project,
    /// The scene to open.
    pub config: SceneConfig,
    /// Logical window size.
    pub size: (u32, u32),
    /// Frame budget while the image changes (0: always full resolution).
    pub budget_ms: f64,
    /// Samples a still image refines to.
    pub samples: u32,
    /// Tempo, OSC and sound in.
    pub stage: StageOptions,
}

/// Events other threads send to the event loop.
pub enum UserEvent {
    /// A console line from stdin (`Err`: not UTF-8).
    Console(Result<String, console::ConsoleError>),
    /// stdin reached its end: no more lines will come.
    ConsoleClosed,
    /// Files changed (paths, when the first event happened).
    Files(Vec<PathBuf>, Instant),
    /// The compile worker finished.
    Built(Box<worker::BuildReply>),
    /// An OSC packet arrived.
    Osc(marchlab_stage::osc::codec::Packet),
    /// MIDI bytes arrived, and when.
    Midi(Vec<u8>, Instant),
}

/// Printed when there is no display to open.
pub const NO_DISPLAY: &str = "marchlab run needs a display (X11 or Wayland) and none was found (DISPLAY and WAYLAND_DISPLAY are unset or unusable). The headless commands work without one: marchlab render, check, bench, sweep, cost, selftest (see marchlab --help); or run the window under Xvfb: xvfb-run marchlab run";

/// Open the playground; returns when the window closes or `quit` is typed.
pub fn run(opts: RunOptions) -> anyhow::Result<()> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        anyhow::bail!("{NO_DISPLAY}");
    }
    let event_loop = EventLoop::<UserEvent>::with_user_event()
        .build()
        .map_err(|e| anyhow::anyhow!("{NO_DISPLAY} ({e})"))?;
    let proxy = event_loop.create_proxy();
    let mut app = App {
        opts: Some(opts),
        proxy,
        gfx: None,
        error: None,
    };
    event_loop.run_app(&mut app)?;
    match app.error {
        Some(e) => Err(anyhow::anyhow!(
            "cannot open the playground window: {e}\n{NO_DISPLAY}"
        )),
        None => Ok(()),
    }
}

/// Fields drop in this order: the session (its worker threads joined) before egui and the
/// window's context they draw with.
struct Gfx {
    session: Session,
    overlay: overlay::Overlay,
    /// The audience's window, whose surface goes before the context.
    output: Option<output_window::OutputWindow>,
    window: gl_window::GlWindow,
}

impl Gfx {
    /// Ask for the next frame from the window that drives frames: the output window when
    /// there is one (it keeps its rate while the control window is covered or minimised).
    fn request_redraw(&self) {
        match &self.output {
            Some(o) => o.window.request_redraw(),
            None => self.window.window.request_redraw(),
        }
    }

    /// F11: fullscreen or back, for the window that shows the image to the audience.
    fn toggle_fullscreen(&mut self) {
        if !std::mem::take(&mut self.session.ui.toggle_fullscreen) {
            return;
        }
        match &self.output {
            Some(o) => o.toggle_fullscreen(),
            None => {
                let w = &self.window.window;
                let full = w.fullscreen().is_some();
                w.set_fullscreen(
                    (!full).then(|| winit::window::Fullscreen::Borderless(w.current_monitor())),
                );
            }
        }
    }
}

struct App {
    opts: Option<RunOptions>,
    proxy: EventLoopProxy<UserEvent>,
    gfx: Option<Gfx>,
    error: Option<errors::StartError>,
}

impl App {
    fn start(&mut self, event_loop: &ActiveEventLoop) -> Result<(), errors::StartError> {
        let Some(opts) = self.opts.take() else {
            return Ok(());
        };
        let (window, shared, prefetch) =
            gl_window::GlWindow::new(event_loop, "marchlab", opts.size)?;
        let engine = Engine::new(window.gl.clone())?;
        let overlay = overlay::Overlay::new(egui_glow::EguiGlow::new(
            event_loop,
            window.gl.clone(),
            None,
            None,
            true,
        ));
        let proxy = self.proxy.clone();
        let worker = worker::Worker::start(shared, prefetch, move |reply| {
            let _ = proxy.send_event(UserEvent::Built(Box::new(reply)));
        });
        let mut session = Session::new(opts.project, opts.config, engine, worker);
        session.stage = stage::Stage::new(&opts.stage);
        session.audio.device = opts.stage.audio_in.clone();
        if let Some(addr) = opts.stage.osc {
            let proxy = self.proxy.clone();
            session.stage.listen(addr, move |packet, _| {
                let _ = proxy.send_event(UserEvent::Osc(packet));
            });
        }
        session.midi.wanted = opts.stage.midi.clone();
        let proxy = self.proxy.clone();
        session.midi.notify = Some(std::sync::Arc::new(move |bytes, at| {
            let _ = proxy.send_event(UserEvent::Midi(bytes, at));
        }));
        session.stage_from_preset();
        session.frames =
            marchlab_render::progressive::Progressive::new(opts.budget_ms, opts.samples);
        let proxy = self.proxy.clone();
        session.start_watching(move |paths, when| {
            let _ = proxy.send_event(UserEvent::Files(paths, when));
        });
        let proxy = self.proxy.clone();
        let closed = proxy.clone();
        console::spawn_reader(
            move |line| {
                let _ = proxy.send_event(UserEvent::Console(line));
            },
            move || {
                let _ = closed.send_event(UserEvent::ConsoleClosed);
            },
        );
        log::line(format_args!(
            "marchlab: {} — Esc: scenes, F12: screenshot, WASD/QE + right mouse: fly",
            session.engine.info
        ));
        let output = match &opts.stage.output_window {
            Some(asked) => {
                let o = output_window::OutputWindow::open(event_loop, &window, asked.as_deref())?;
                session.ui.output_window = true;
                Some(o)
            }
            None => None,
        };
        let gfx = Gfx {
            window,
            overlay,
            output,
            session,
        };
        gfx.request_redraw();
        self.gfx = Some(gfx);
        Ok(())
    }
}

/// What the output window's events do: draw frames, follow its size, take the same keys
/// (F11, Tab, B…); closing it leaves the control window running.
fn output_event(event_loop: &ActiveEventLoop, gfx: &mut Gfx, event: &WindowEvent) {
    let s = &mut gfx.session;
    match event {
        WindowEvent::CloseRequested => {
            gfx.output = None;
            s.ui.output_window = false;
            log::line(format_args!(
                "output window closed; the control window shows the image"
            ));
        }
        WindowEvent::Resized(size) => {
            if let Some(o) = &gfx.output {
                o.resize(&gfx.window, size.width, size.height);
            }
        }
        WindowEvent::RedrawRequested => {
            frame::redraw(&mut gfx.window, &mut gfx.overlay, gfx.output.as_ref(), s);
            after_redraw(event_loop, gfx);
            return;
        }
        WindowEvent::KeyboardInput {
            event: key,
            is_synthetic,
            ..
        } => {
            if let PhysicalKey::Code(code) = key.physical_key {
                s.key_event(
                    code,
                    key.state == ElementState::Pressed,
                    key.repeat || *is_synthetic,
                );
            }
        }
        _ => {}
    }
    if s.console.quit {
        event_loop.exit();
    }
    gfx.toggle_fullscreen();
    gfx.request_redraw();
}

/// Keep drawing while the image changes; when idle, sleep until an event or the next console
/// deadline (to answer its timeout).
fn after_redraw(event_loop: &ActiveEventLoop, gfx: &mut Gfx) {
    let s = &gfx.session;
    if s.console.quit {
        event_loop.exit();
    } else if !s.frames.idle() || s.wants_frame() || gfx.overlay.wants_repaint() {
        event_loop.set_control_flow(ControlFlow::Poll);
        gfx.request_redraw();
    } else {
        event_loop.set_control_flow(match s.next_deadline() {
            Some(t) => ControlFlow::WaitUntil(t),
            None => ControlFlow::Wait,
        });
    }
}

impl ApplicationHandler<UserEvent> for App {
    fn new_events(&mut self, _event_loop: &ActiveEventLoop, cause: StartCause) {
        if let (StartCause::ResumeTimeReached { .. }, Some(gfx)) = (cause, self.gfx.as_ref()) {
            gfx.request_redraw();
        }
    }

    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if let Err(e) = self.start(event_loop) {
            self.error = Some(e);
            event_loop.exit();
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, id: WindowId, event: WindowEvent) {
        let Some(gfx) = self.gfx.as_mut() else { return };
        if gfx.output.as_ref().is_some_and(|o| o.window.id() == id) {
            output_event(event_loop, gfx, &event);
            return;
        }
        let response = gfx.overlay.egui.on_window_event(&gfx.window.window, &event);
        let s = &mut gfx.session;
        match &event {
            WindowEvent::CloseRequested => {
                event_loop.exit();
                return;
            }
            WindowEvent::Resized(size) => {
                gfx.window.resize(size.width, size.height);
                s.check_resize((size.width, size.height), Instant::now());
            }
            WindowEvent::RedrawRequested if gfx.output.is_some() => {
                // The output window's redraws draw both.
                gfx.request_redraw();
                return;
            }
            WindowEvent::RedrawRequested => {
                frame::redraw(&mut gfx.window, &mut gfx.overlay, None, s);
                after_redraw(event_loop, gfx);
                return;
            }
            WindowEvent::Focused(false) => s.motion.input.controls.release_all(),
            WindowEvent::KeyboardInput {
                event: key,
                is_synthetic,
                ..
            } if !response.consumed => {
                if let PhysicalKey::Code(code) = key.physical_key {
                    s.key_event(
                        code,
                        key.state == ElementState::Pressed,
                        key.repeat || *is_synthetic,
                    );
                }
            }
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Right,
                ..
            } => {
                let pressed = *state == ElementState::Pressed;
                if !pressed || !gfx.overlay.egui.egui_ctx.egui_wants_pointer_input() {
                    s.motion.input.controls.look_button(pressed);
                }
            }
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } if !gfx.overlay.egui.egui_ctx.egui_wants_pointer_input() => {
                s.left_button(*state == ElementState::Pressed);
            }
            WindowEvent::CursorMoved { position, .. } => {
                let h = gfx.window.window.inner_size().height as f32;
                s.cursor_moved(position.x, position.y, h);
            }
            _ => {}
        }
        if s.console.quit {
            event_loop.exit();
        }
        gfx.toggle_fullscreen();
        gfx.request_redraw();
    }

    fn user_event(&mut self, event_loop: &ActiveEventLoop, event: UserEvent) {
        let Some(gfx) = self.gfx.as_mut() else { return };
        let s = &mut gfx.session;
        match event {
            UserEvent::Console(line) => s.console(line),
            // The acknowledgement a script (or test) can wait for: handled, still running.
            UserEvent::ConsoleClosed => log::line(format_args!(
                "console closed (stdin ended); the window keeps running: close it to quit"
            )),
            UserEvent::Files(paths, when) => s.files_changed(&paths, when),
            UserEvent::Built(reply) => s.built(*reply),
            UserEvent::Osc(packet) => s.osc_received(packet),
            UserEvent::Midi(bytes, at) => s.midi_received(bytes, at),
        }
        if let Some((w, h)) = s.console.resize.take() {
            let applied = gfx
                .window
                .window
                .request_inner_size(winit::dpi::PhysicalSize::new(w, h));
            if let Some(size) = applied {
                s.check_resize((size.width, size.height), Instant::now());
            }
            gfx.window.window.request_redraw();
        }
        if s.console.quit {
            event_loop.exit();
        }
        gfx.request_redraw();
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(gfx) = self.gfx.as_mut() {
            gfx.overlay.destroy(&gfx.window.gl);
        }
    }
}
