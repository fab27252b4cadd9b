//! GLSL Sandbox and twigl's classic mode: `resolution`, `time`, `mouse` (0..1) and
//! `surfaceSize` set as the sandbox sets them (by the engine), GLSL ES 1.00; a declared
//! `backbuffer` is the last frame, drawn as one persistent target.

mod words;

use marchlab_shader::dialects::Dialect;
use marchlab_shader::Reads;

use super::{HomeFile, Inputs};
use crate::error::SceneError;

/// GLSL Sandbox's home.
pub(crate) struct Sandbox;

impl super::Home for Sandbox {
    fn dialect(&self) -> Dialect {
        Dialect::GlslSandbox
    }

    fn reading(&self) -> Option<&'static str> {
        Some("GLSL ES 1.00 as WebGL 1 compiles it, resolution (pixels), time, mouse (0..1) and surfaceSize set as the sandbox sets them, surfacePosition across the surface")
    }

    fn inputs(
        &self,
        file: &HomeFile,
        inputs: &mut Inputs,
        _reads: &mut Reads,
    ) -> Result<(), SceneError> {
        if declares_backbuffer(file.text) {
            inputs.targets = vec![marchlab_shader::dialects::isf_passes::sandbox_backbuffer()];
        }
        Ok(())
    }

    fn hover(&self, _text: &str, word: &str) -> Option<String> {
        super::table_hover(self.dialect(), words::WORDS, word)
    }
}

/// Whether a GLSL Sandbox `entry` declares `uniform sampler2D backbuffer;` (the last frame).
fn declares_backbuffer(text: &str) -> bool {
    marchlab_shader::strip_comments(text).lines().any(|l| {
        let words: Vec<&str> = l
            .split(|c: char| !c.is_alphanumeric() && c != '_')
            .collect();
        words.contains(&"uniform") && words.contains(&"sampler2D") && words.contains(&"backbuffer")
    })
}
