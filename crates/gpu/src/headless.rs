//! A GL 3.3 core context with no window system, through EGL devices: a hardware device
//! when there is one, else Mesa's software device (llvmpipe).

use std::sync::Arc;

use glutin::api::egl::{context::PossiblyCurrentContext, device::Device, display::Display};
use glutin::config::{ConfigSurfaceTypes, ConfigTemplateBuilder};
use glutin::context::{ContextApi, ContextAttributesBuilder, GlProfile, Version};
use glutin::prelude::*;

/// Why no headless context could be made.
#[derive(Debug, thiserror::Error)]
#[error("cannot create a headless OpenGL 3.3 context: {0}; install Mesa's EGL (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)")]
pub struct HeadlessError(String);

/// A current, surfaceless GL context and its glow function table.
pub struct HeadlessContext {
    /// The loaded GL functions.
    pub gl: Arc<glow::Context>,
    _context: PossiblyCurrentContext,
    _display: Display,
}

impl HeadlessContext {
    /// Create and make current on this thread.
    pub fn new() -> Result<Self, HeadlessError> {
        let err = |what: &str, e: glutin::error::Error| HeadlessError(format!("{what}: {e}"));
        let devices: Vec<Device> = Device::query_devices()
            .map_err(|e| err("no EGL devices", e))?
            .collect();
        let software = |d: &Device| d.extensions().contains("EGL_MESA_device_software");
        let mut ordered: Vec<&Device> = devices.iter().filter(|d| !software(d)).collect();
        ordered.extend(devices.iter().filter(|d| software(d)));
        let mut last = String::from("no EGL device found");
        for device in ordered {
            match Self::on_device(device) {
                Ok(ctx) => return Ok(ctx),
                Err(e) => last = e.0,
            }
        }
        Err(HeadlessError(last))
    }

    fn on_device(device: &Device) -> Result<Self, HeadlessError> {
        let err = |what: &str, e: glutin::error::Error| HeadlessError(format!("{what}: {e}"));
        // SAFETY: no native display handle is passed; EGL owns the display.
        let display =
            unsafe { Display::with_device(device, None) }.map_err(|e| err("EGL display", e))?;
        let template = ConfigTemplateBuilder::new()
            .with_surface_type(ConfigSurfaceTypes::empty())
            .build();
        // SAFETY: the template is valid; configs outlive nothing here.
        let config = unsafe { display.find_configs(template) }
            .map_err(|e| err("EGL configs", e))?
            .next()
            .ok_or_else(|| HeadlessError("no EGL config without surfaces".into()))?;
        let attrs = ContextAttributesBuilder::new()
            .with_context_api(ContextApi::OpenGl(Some(Version::new(3, 3))))
            .with_profile(GlProfile::Core)
            .build(None);
        // SAFETY: config belongs to display; no raw window handle.
        let context = unsafe { display.create_context(&config, &attrs) }
            .map_err(|e| err("GL 3.3 core context", e))?;
        let context = context
            .make_current_surfaceless()
            .map_err(|e| err("make current", e))?;
        // SAFETY: the context is current; proc addresses come from its display.
        let gl =
            unsafe { glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s)) };
        Ok(Self {
            gl: Arc::new(gl),
            _context: context,
            _display: display,
        })
    }
}
