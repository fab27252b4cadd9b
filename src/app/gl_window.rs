//! The window and its GL contexts (winit + glutin + glutin-winit): the render context on
//! the main thread and a second context sharing its objects for the compile worker.

use std::num::NonZeroU32;
use std::sync::Arc;

use glutin::config::ConfigTemplateBuilder;
use glutin::context::{
    ContextApi, ContextAttributesBuilder, GlProfile, NotCurrentContext, PossiblyCurrentContext,
    Version,
};
use glutin::display::{Display, GetGlDisplay};
use glutin::prelude::*;
use glutin::surface::{Surface, SurfaceAttributesBuilder, SwapInterval, WindowSurface};
use raw_window_handle::HasWindowHandle;
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

use super::errors::WindowError;

/// Window, surface, current context.
pub struct GlWindow {
    /// The winit window.
    pub window: Window,
    /// Its GL surface.
    pub surface: Surface<WindowSurface>,
    /// The render context (current on the main thread).
    pub context: PossiblyCurrentContext,
    /// GL functions of the render context.
    pub gl: Arc<glow::Context>,
    /// The configuration the surface was made with (a second window's surface needs it).
    pub config: glutin::config::Config,
}

/// A context sharing objects with the render context, not current: the worker makes it
/// current surfaceless on its own thread.
pub struct SharedContext {
    /// The context.
    pub context: NotCurrentContext,
    /// Its display.
    pub display: Display,
}

fn attrs(
    raw: Option<raw_window_handle::RawWindowHandle>,
    share: Option<&PossiblyCurrentContext>,
) -> glutin::context::ContextAttributes {
    let b = ContextAttributesBuilder::new()
        .with_context_api(ContextApi::OpenGl(Some(Version::new(3, 3))))
        .with_profile(GlProfile::Core);
    match share {
        Some(c) => b.with_sharing(c).build(raw),
        None => b.build(raw),
    }
}

impl GlWindow {
    /// Open a window of logical `size` and make its context current.
    pub fn new(
        event_loop: &ActiveEventLoop,
        title: &str,
        size: (u32, u32),
    ) -> Result<(Self, SharedContext, Option<SharedContext>), WindowError> {
        let attributes = Window::default_attributes()
            .with_title(title)
            .with_inner_size(winit::dpi::LogicalSize::new(size.0, size.1))
            .with_resizable(true);
        let template = ConfigTemplateBuilder::new()
            .with_depth_size(0)
            .with_stencil_size(0)
            .with_transparency(false);
        let (window, config) = glutin_winit::DisplayBuilder::new()
            .with_preference(glutin_winit::ApiPreference::PreferEgl)
            .with_window_attributes(Some(attributes.clone()))
            .build(event_loop, template, |mut configs| {
                configs.next().expect("at least one GL config")
            })
            .map_err(|e| WindowError::new("no GL configuration for a window", e))?;
        let display = config.display();
        let window = match window {
            Some(w) => w,
            None => glutin_winit::finalize_window(event_loop, attributes, &config)
                .map_err(|e| WindowError::new("cannot create the window", e))?,
        };
        let raw = window
            .window_handle()
            .map_err(|e| WindowError::new("window handle", e))?
            .as_raw();
        // SAFETY: the raw handle belongs to `window`, which outlives the context.
        let not_current = unsafe { display.create_context(&config, &attrs(Some(raw), None)) }
            .map_err(|e| WindowError::new("cannot create an OpenGL 3.3 core context", e))?;
        let (w, h): (u32, u32) = window.inner_size().into();
        let surface_attrs = SurfaceAttributesBuilder::<WindowSurface>::new().build(
            raw,
            NonZeroU32::new(w).unwrap_or(NonZeroU32::MIN),
            NonZeroU32::new(h).unwrap_or(NonZeroU32::MIN),
        );
        // SAFETY: as above.
        let surface = unsafe { display.create_window_surface(&config, &surface_attrs) }
            .map_err(|e| WindowError::new("cannot create the window surface", e))?;
        let context = not_current
            .make_current(&surface)
            .map_err(|e| WindowError::new("cannot make the context current", e))?;
        // No vsync: frames are timed and must show compile stalls, not the monitor's rate.
        let _ = surface.set_swap_interval(&context, SwapInterval::DontWait);
        // SAFETY: the context is current; addresses come from its display.
        let gl = Arc::new(unsafe {
            glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s))
        });
        // SAFETY: the share context is created from the same config and display.
        let shared = unsafe { display.create_context(&config, &attrs(Some(raw), Some(&context))) }
            .map_err(|e| {
                WindowError::new("cannot create the compile worker's shared context", e)
            })?;
        // The prefetch worker's; without it there is no prefetching, nothing else changes.
        // SAFETY: as above.
        let prefetch =
            unsafe { display.create_context(&config, &attrs(Some(raw), Some(&context))) }
                .ok()
                .map(|context| SharedContext {
                    context,
                    display: display.clone(),
                });
        Ok((
            Self {
                window,
                surface,
                context,
                gl,
                config,
            },
            SharedContext {
                context: shared,
                display,
            },
            prefetch,
        ))
    }

    /// Follow a window resize (ignored at size 0: minimised).
    pub fn resize(&self, width: u32, height: u32) {
        if let (Some(w), Some(h)) = (NonZeroU32::new(width), NonZeroU32::new(height)) {
            self.surface.resize(&self.context, w, h);
        }
    }

    /// Draw on this window again (after another window's surface was current).
    pub fn make_current(&self) -> Result<(), WindowError> {
        self.context
            .make_current(&self.surface)
            .map_err(|e| WindowError::new("cannot make the context current", e))
    }

    /// Present.
    pub fn swap(&self) -> Result<(), glutin::error::Error> {
        self.surface.swap_buffers(&self.context)
    }
}
