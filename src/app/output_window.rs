//! The audience's window (`--output-window [MONITOR]`): borderless, fullscreen on the
//! monitor named or numbered, showing only the image — rendered at this window's size —
//! while the control window keeps the code errors, sliders and meters and shows the same
//! frame scaled to fit. It shares the render context: each frame the context draws the
//! control window, then this one, and goes back. Frames are driven by this window's redraws,
//! so it keeps its rate when the control window is covered or minimised.

use std::num::NonZeroU32;

use glow::HasContext;
use glutin::display::GetGlDisplay;
use glutin::prelude::*;
use glutin::surface::{Surface, SurfaceAttributesBuilder, SwapInterval, WindowSurface};
use raw_window_handle::HasWindowHandle;
use winit::event_loop::ActiveEventLoop;
use winit::monitor::MonitorHandle;
use winit::window::{Fullscreen, Window};

use super::errors::WindowError;
use super::gl_window::GlWindow;
use marchlab_gpu::Target;

/// Size of the output window when there is no monitor to fill.
const WINDOWED: (u32, u32) = (1280, 720);

/// The second window and its surface on the render context's display.
pub struct OutputWindow {
    /// The winit window.
    pub window: Window,
    surface: Surface<WindowSurface>,
}

/// The monitor `--output-window` names: a number (1 is the first) or a part of its name.
/// Without one, the second monitor when there are several (the first keeps the controls).
pub fn choose_monitor(
    monitors: &[(String, MonitorHandle)],
    asked: Option<&str>,
) -> Result<Option<MonitorHandle>, String> {
    let names = || {
        monitors
            .iter()
            .enumerate()
            .map(|(i, (n, _))| format!("{} ({n})", i + 1))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let Some(asked) = asked else {
        return Ok(monitors.get(1).map(|(_, m)| m.clone()));
    };
    let found = match asked.parse::<usize>() {
        Ok(n) => n.checked_sub(1).and_then(|i| monitors.get(i)),
        Err(_) => monitors.iter().find(|(n, _)| n.contains(asked)),
    };
    found.map(|(_, m)| Some(m.clone())).ok_or_else(|| {
        format!(
            "--output-window {asked}: no such monitor; monitors: {}",
            if monitors.is_empty() {
                "none".into()
            } else {
                names()
            }
        )
    })
}

impl OutputWindow {
    /// Open it on the monitor `asked` names (see [`choose_monitor`]).
    pub fn open(
        event_loop: &ActiveEventLoop,
        main: &GlWindow,
        asked: Option<&str>,
    ) -> Result<Self, WindowError> {
        let monitors: Vec<(String, MonitorHandle)> = event_loop
            .available_monitors()
            .map(|m| (m.name().unwrap_or_else(|| "unnamed".into()), m))
            .collect();
        let monitor = choose_monitor(&monitors, asked)
            .map_err(|e| WindowError::new("the output window", e))?;
        let mut attributes = Window::default_attributes()
            .with_title("marchlab output")
            .with_decorations(false);
        attributes = match &monitor {
            // The size and place too: without a window manager nothing else makes it fill
            // the monitor.
            Some(m) => attributes
                .with_position(m.position())
                .with_inner_size(m.size())
                .with_fullscreen(Some(Fullscreen::Borderless(Some(m.clone())))),
            None => {
                attributes.with_inner_size(winit::dpi::PhysicalSize::new(WINDOWED.0, WINDOWED.1))
            }
        };
        let window = glutin_winit::finalize_window(event_loop, attributes, &main.config)
            .map_err(|e| WindowError::new("cannot create the output window", e))?;
        let raw = window
            .window_handle()
            .map_err(|e| WindowError::new("output window handle", e))?
            .as_raw();
        let (w, h): (u32, u32) = window.inner_size().into();
        let attrs = SurfaceAttributesBuilder::<WindowSurface>::new().build(
            raw,
            NonZeroU32::new(w).unwrap_or(NonZeroU32::MIN),
            NonZeroU32::new(h).unwrap_or(NonZeroU32::MIN),
        );
        // SAFETY: the raw handle belongs to `window`, which outlives the surface.
        let surface = unsafe {
            main.config
                .display()
                .create_window_surface(&main.config, &attrs)
        }
        .map_err(|e| WindowError::new("cannot create the output window's surface", e))?;
        let out = Self { window, surface };
        out.make_current(main)?;
        let _ = out
            .surface
            .set_swap_interval(&main.context, SwapInterval::DontWait);
        main.make_current()?;
        super::log::line(format_args!(
            "output window: {}x{}{}",
            w,
            h,
            monitor
                .and_then(|m| m.name())
                .map(|n| format!(" fullscreen on {n}"))
                .unwrap_or_else(|| " (one monitor: F11 makes it fullscreen)".into())
        ));
        Ok(out)
    }

    fn make_current(&self, main: &GlWindow) -> Result<(), WindowError> {
        main.context
            .make_current(&self.surface)
            .map_err(|e| WindowError::new("cannot draw in the output window", e))
    }

    /// Its size in pixels (0 when minimised).
    pub fn size(&self) -> [u32; 2] {
        let s = self.window.inner_size();
        [s.width, s.height]
    }

    /// Follow a resize.
    pub fn resize(&self, main: &GlWindow, width: u32, height: u32) {
        if let (Some(w), Some(h)) = (NonZeroU32::new(width), NonZeroU32::new(height)) {
            self.surface.resize(&main.context, w, h);
        }
    }

    /// Fullscreen on its monitor, or back to a window (F11).
    pub fn toggle_fullscreen(&self) {
        let full = self.window.fullscreen().is_some();
        super::log::line(format_args!(
            "output window: {}",
            if full {
                "leaves fullscreen"
            } else {
                "fullscreen"
            }
        ));
        self.window
            .set_fullscreen((!full).then(|| Fullscreen::Borderless(self.window.current_monitor())));
    }

    /// Show `image` (rendered at this window's size), read it back when `read` (rows top
    /// first), present, and make the control window's surface current again.
    pub fn present(
        &self,
        main: &GlWindow,
        image: &Target,
        read: bool,
    ) -> Result<Option<Vec<u8>>, WindowError> {
        let [w, h] = self.size();
        self.make_current(main)?;
        image.blit_to_framebuffer(&main.gl, None, w, h, false);
        let pixels = read.then(|| read_back(&main.gl, w, h));
        let swapped = self.surface.swap_buffers(&main.context);
        main.make_current()?;
        swapped.map_err(|e| WindowError::new("the output window's swap", e))?;
        Ok(pixels)
    }
}

/// The current surface's back buffer, rows top first.
pub fn read_back(gl: &glow::Context, w: u32, h: u32) -> Vec<u8> {
    let mut px = vec![0u8; (w * h * 4) as usize];
    // SAFETY: reading the current context's default back buffer into a sized buffer.
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        gl.read_buffer(glow::BACK);
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            glow::RGBA,
            glow::UNSIGNED_BYTE,
            glow::PixelPackData::Slice(Some(&mut px)),
        );
    }
    px.chunks_exact((w * 4) as usize)
        .rev()
        .flatten()
        .copied()
        .collect()
}
