//! Compile and link an assembled fragment program with the full-screen-triangle vertex
//! shader; driver logs come back as mapped [`Diagnostic`]s.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glow::HasContext;

use marchlab_shader::Assembled;
use marchlab_shader::{parse_log, Diagnostic, Severity};

/// Rectangles one draw may cover instead of the viewport ([`crate::FrameInputs::quads`]).
pub const MAX_QUADS: usize = 256;

/// `rects` (pixels of a `size` viewport: x0, y0, x1, y1) in clip space, for `uQuadRects`.
pub fn clip_rects(rects: &[[u32; 4]], size: [u32; 2]) -> Vec<[f32; 4]> {
    let (w, h) = (size[0].max(1) as f32, size[1].max(1) as f32);
    rects
        .iter()
        .map(|r| {
            let [x0, y0, x1, y1] = r.map(|v| v as f32);
            [
                x0 / w * 2.0 - 1.0,
                y0 / h * 2.0 - 1.0,
                x1 / w * 2.0 - 1.0,
                y1 / h * 2.0 - 1.0,
            ]
        })
        .collect()
}

/// Draw with [`VERTEX`] (the program in use, a vertex array bound): the full-screen
/// triangle, or each of `quads` (clip space; instanced, [`MAX_QUADS`] a draw). `locations`
/// are the program's `uQuads` and `uQuadRects`; `uQuads` is left at 0.
pub fn draw_covering(
    gl: &glow::Context,
    locations: [Option<glow::UniformLocation>; 2],
    quads: &[[f32; 4]],
) {
    let [count, rects] = locations;
    // SAFETY: the caller's program is in use on the current context, a vertex array bound.
    unsafe {
        if quads.is_empty() {
            gl.draw_arrays(glow::TRIANGLES, 0, 3);
            return;
        }
        gl.uniform_1_i32(count.as_ref(), 1);
        for chunk in quads.chunks(MAX_QUADS) {
            let flat: Vec<f32> = chunk.iter().flatten().copied().collect();
            gl.uniform_4_f32_slice(rects.as_ref(), &flat);
            gl.draw_arrays_instanced(glow::TRIANGLES, 0, 6, chunk.len() as i32);
        }
        gl.uniform_1_i32(count.as_ref(), 0);
    }
}

/// The vertex stage, no buffers: one triangle covering the viewport, or with `uQuads` set,
/// instance i covers rectangle `uQuadRects[i]` (x0, y0, x1, y1 in clip space) with two.
const VERTEX: &str = "#version 330 core
uniform int uQuads;
uniform vec4 uQuadRects[256];
void main() {
    if (uQuads == 0) {
        vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
        gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
    } else {
        int v = gl_VertexID < 3 ? gl_VertexID : 6 - gl_VertexID;
        vec2 c = vec2(float(v & 1), float(v >> 1));
        vec4 r = uQuadRects[gl_InstanceID];
        gl_Position = vec4(mix(r.xy, r.zw, c), 0.0, 1.0);
    }
}
";

/// The vertex stage of a GLSL ES 1.00 program (a glslCanvas or GLSL Sandbox shader: both
/// stages must be in one language, and ES 1.00 has no `gl_VertexID`): the full-screen
/// triangle from attribute [`POSITION_ATTRIBUTE`] ([`crate::Renderer`]'s buffer),
/// glslCanvas's `v_texcoord` and ISF's `isf_FragNormCoord` (0..1 across the image, the
/// latter written as ISF's reference renderer writes it) and GLSL Sandbox's `surfacePosition`
/// (its surface: -aspect/2..aspect/2 by -1/2..1/2; `marchlab_Aspect`, a uniform of this
/// stage only, is width / height).
const ES1_VERTEX: &str = "#version 100
attribute vec2 a_position;
uniform float marchlab_Aspect;
varying vec2 v_texcoord;
varying vec2 surfacePosition;
varying vec2 isf_FragNormCoord;
void main() {
    gl_Position = vec4(a_position, 0.0, 1.0);
    v_texcoord = a_position * 0.5 + 0.5;
    isf_FragNormCoord = vec2((gl_Position.x + 1.0) / 2.0, (gl_Position.y + 1.0) / 2.0);
    surfacePosition = a_position * 0.5 * vec2(marchlab_Aspect, 1.0);
}
";

/// GLSL ES 1.00 has no uniform initializers; marchlab reads them as the controls' defaults
/// (ISF inputs are declared so) and sets the values itself, so the driver is given the
/// declarations without them (each line kept, so errors keep their lines).
pub fn without_uniform_initializers(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    for line in source.split_inclusive('\n') {
        let t = line.trim_start();
        let decl = t.starts_with("uniform ") && t.contains('=') && t.contains(';');
        match (decl, line.find('='), line.find(';')) {
            (true, Some(eq), Some(semi)) if eq < semi => {
                out.push_str(line[..eq].trim_end());
                out.push_str(&line[semi..]);
            }
            _ => out.push_str(line),
        }
    }
    out
}

/// The attribute location of [`ES1_VERTEX`]'s `a_position`.
pub const POSITION_ATTRIBUTE: u32 = 0;

/// A build that failed, with every diagnostic mapped to its original file:line.
#[derive(Debug, thiserror::Error)]
#[error("{}", .diagnostics.iter().filter(|d| d.severity == Severity::Error).map(|d| d.to_string()).collect::<Vec<_>>().join("\n"))]
pub struct CompileError {
    /// All messages (errors first as the driver gave them).
    pub diagnostics: Vec<Diagnostic>,
    /// The driver's own log, unmapped (`MARCHLAB_DRIVER_LOG=1` prints it at the edge).
    pub driver_log: String,
}

/// A shader the driver did not compile: its info log.
struct DriverLog(String);

/// A linked program and its uniform locations.
pub struct Program {
    /// The GL program.
    pub raw: glow::Program,
    /// Warnings the driver gave.
    pub warnings: Vec<Diagnostic>,
    /// Further programs of the same scene: the cone pre-pass (when on), then a Shadertoy
    /// project's buffer passes in run order.
    pub passes: Vec<Program>,
    /// GLSL ES 1.00 (a glslCanvas shader): one output, `gl_FragColor`, so it is drawn into
    /// the colour attachment only (the stats stay 0: no evaluations are counted).
    pub es1: bool,
    /// A buffer of the two triangles its home draws the image with, in its vertex order (set
    /// by [`Program::set_corners`]; a buffer, not a vertex array, since a buffer is shared
    /// with the context that draws and a vertex array is not); `None`: the full-screen
    /// triangle.
    pub corners: Option<glow::Buffer>,
    locations: HashMap<String, Option<glow::UniformLocation>>,
}

impl Program {
    /// Compile `assembled`; `entry` names the file for messages without a location.
    pub fn build(
        gl: &glow::Context,
        assembled: &Assembled,
        entry: &Path,
    ) -> Result<Self, CompileError> {
        let fail = |message: String| CompileError {
            driver_log: message.clone(),
            diagnostics: vec![Diagnostic {
                file: PathBuf::from(entry),
                line: 0,
                column: None,
                severity: Severity::Error,
                message,
                notes: Vec::new(),
            }],
        };
        // SAFETY: all objects are created and used on the current context.
        unsafe {
            let (source, fallback) = crate::semantics::for_driver(gl, &assembled.source);
            // Both stages in one language: an ES 3.00 pass gets the same vertex stage in ES.
            let es1 = source.starts_with("#version 100");
            let source = if es1 {
                without_uniform_initializers(&source)
            } else {
                source
            };
            let vertex = if let Some((own, _)) = &assembled.vertex {
                without_uniform_initializers(own)
            } else if source.starts_with("#version 300 es") {
                VERTEX.replacen("#version 330 core", "#version 300 es", 1)
            } else if es1 {
                ES1_VERTEX.to_string()
            } else {
                VERTEX.to_string()
            };
            let vs = match (compile(gl, glow::VERTEX_SHADER, &vertex), &assembled.vertex) {
                (Ok(vs), _) => vs,
                // The file's own vertex stage: its errors at its own lines.
                (Err(DriverLog(log)), Some((_, map))) => {
                    let mut diagnostics = parse_log(&log, map, entry);
                    if diagnostics.is_empty() {
                        diagnostics = fail(log.clone()).diagnostics;
                    }
                    return Err(CompileError {
                        diagnostics,
                        driver_log: log,
                    });
                }
                (Err(DriverLog(log)), None) => {
                    return Err(fail(format!("internal vertex shader: {log}")))
                }
            };
            let fs = match compile(gl, glow::FRAGMENT_SHADER, &source) {
                Ok(fs) => fs,
                Err(DriverLog(log)) => {
                    gl.delete_shader(vs);
                    let mut diagnostics = parse_log(&log, &assembled.source_map, entry);
                    if diagnostics.is_empty() {
                        diagnostics = fail(log.clone()).diagnostics;
                    }
                    return Err(CompileError {
                        diagnostics,
                        driver_log: log,
                    });
                }
            };
            let fs_log = gl.get_shader_info_log(fs);
            let program = gl.create_program().map_err(fail)?;
            gl.attach_shader(program, vs);
            gl.attach_shader(program, fs);
            gl.bind_attrib_location(program, POSITION_ATTRIBUTE, "a_position");
            gl.link_program(program);
            gl.detach_shader(program, vs);
            gl.detach_shader(program, fs);
            gl.delete_shader(vs);
            gl.delete_shader(fs);
            if !gl.get_program_link_status(program) {
                let log = gl.get_program_info_log(program);
                gl.delete_program(program);
                let mut diagnostics = parse_log(&log, &assembled.source_map, entry);
                if diagnostics.is_empty() {
                    diagnostics = fail(format!("link failed: {log}")).diagnostics;
                }
                if let Some(own) = own_vertex_at_fault(&log, assembled) {
                    // The linker names no line: the vertex stage's fault is the `.vs` file's.
                    for d in diagnostics.iter_mut().filter(|d| d.line == 0) {
                        d.file = own.to_path_buf();
                        d.line = 1;
                        d.notes.push(
                            "the .vs must define `void main()` that calls `isf_vertShaderInit()`"
                                .into(),
                        );
                    }
                }
                return Err(CompileError {
                    diagnostics,
                    driver_log: log,
                });
            }
            let mut warnings: Vec<Diagnostic> = parse_log(&fs_log, &assembled.source_map, entry)
                .into_iter()
                .filter(|d| d.severity == Severity::Warning)
                .collect();
            warnings.extend(fallback.map(|message| Diagnostic {
                file: PathBuf::from(entry),
                line: 0,
                column: None,
                severity: Severity::Warning,
                message,
                notes: Vec::new(),
            }));
            Ok(Self {
                corners: None,
                raw: program,
                warnings,
                passes: Vec::new(),
                es1,
                locations: HashMap::new(),
            })
        }
    }

    /// Cached uniform location (None when the driver optimised it out).
    pub fn location(&mut self, gl: &glow::Context, name: &str) -> Option<glow::UniformLocation> {
        if let Some(l) = self.locations.get(name) {
            return *l;
        }
        // SAFETY: program belongs to the current context.
        let l = unsafe { gl.get_uniform_location(self.raw, name) };
        self.locations.insert(name.to_string(), l);
        l
    }

    /// Free the GL program.
    pub fn delete(self, gl: &glow::Context) {
        for p in self.passes {
            p.delete(gl);
        }
        if let Some(buffer) = self.corners {
            // SAFETY: ours and unbound.
            unsafe { gl.delete_buffer(buffer) };
        }
        // SAFETY: the program is ours and no longer used.
        unsafe { gl.delete_program(self.raw) };
    }
}

impl Program {
    /// Draw this program (and its passes) over `corners`, two triangles of clip-space
    /// (x, y) pairs, where its home's picture depends on them: a value a vertex stage computes
    /// per vertex, or one a hash amplifies from the last bit of an interpolated coordinate.
    pub fn set_corners(
        &mut self,
        gl: &glow::Context,
        corners: &[f32; 12],
    ) -> Result<(), super::GlError> {
        for p in &mut self.passes {
            p.set_corners(gl, corners)?;
        }
        let err = |e| super::GlError::new("the corners' buffer", e);
        // SAFETY: a buffer on the current context, unbound after.
        unsafe {
            let buffer = gl.create_buffer().map_err(err)?;
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
            let bytes: Vec<u8> = corners.iter().flat_map(|v| v.to_ne_bytes()).collect();
            gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
            gl.bind_buffer(glow::ARRAY_BUFFER, None);
            self.corners = Some(buffer);
        }
        Ok(())
    }
}

/// The file's own vertex stage (ISF's `.vs`), when a link log without a location blames the
/// vertex stage (Mesa: "vertex shader lacks `main'").
fn own_vertex_at_fault<'a>(log: &str, assembled: &'a Assembled) -> Option<&'a Path> {
    let (_, map) = assembled.vertex.as_ref()?;
    if !log.to_ascii_lowercase().contains("vertex shader") {
        return None;
    }
    map.files
        .iter()
        .map(PathBuf::as_path)
        .find(|f| f.extension().is_some_and(|x| x == "vs"))
}

unsafe fn compile(gl: &glow::Context, kind: u32, source: &str) -> Result<glow::Shader, DriverLog> {
    // SAFETY: caller holds a current context.
    unsafe {
        let shader = gl.create_shader(kind).map_err(DriverLog)?;
        gl.shader_source(shader, source);
        gl.compile_shader(shader);
        if gl.get_shader_compile_status(shader) {
            Ok(shader)
        } else {
            let log = gl.get_shader_info_log(shader);
            gl.delete_shader(shader);
            Err(DriverLog(log))
        }
    }
}

/// Compile and link `fragment` (a whole GLSL ES 3.00 fragment shader, as a browser's WebGL2
/// gets it) with a full-screen ES vertex stage; nothing is kept. The driver's log on failure.
pub fn check_es_fragment(gl: &glow::Context, fragment: &str) -> Result<(), String> {
    const ES_VERTEX: &str = "#version 300 es\nvoid main() {\n    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n}\n";
    // SAFETY: objects created, used and deleted on the current context.
    unsafe {
        let vs = compile(gl, glow::VERTEX_SHADER, ES_VERTEX)
            .map_err(|DriverLog(log)| format!("internal vertex shader: {log}"))?;
        let fs = match compile(gl, glow::FRAGMENT_SHADER, fragment) {
            Ok(fs) => fs,
            Err(DriverLog(log)) => {
                gl.delete_shader(vs);
                return Err(log);
            }
        };
        let program = gl.create_program();
        let linked = match program {
            Ok(p) => {
                gl.attach_shader(p, vs);
                gl.attach_shader(p, fs);
                gl.link_program(p);
                let r = if gl.get_program_link_status(p) {
                    Ok(())
                } else {
                    Err(gl.get_program_info_log(p))
                };
                gl.delete_program(p);
                r
            }
            Err(e) => Err(e),
        };
        gl.delete_shader(vs);
        gl.delete_shader(fs);
        linked
    }
}

/// A program of the host's own (a copy, blend or resolve pass, not a user's scene): the
/// full-screen triangle and `fragment`, linked; the driver's log names `what` on failure.
pub fn fullscreen_program(
    gl: &glow::Context,
    fragment: &str,
    what: &str,
) -> Result<glow::Program, crate::GlError> {
    // SAFETY: objects created and used on the current context.
    unsafe {
        let vs = compile(gl, glow::VERTEX_SHADER, VERTEX).map_err(|DriverLog(log)| {
            crate::GlError::new(format!("{what}'s vertex shader"), log)
        })?;
        let fs = match compile(gl, glow::FRAGMENT_SHADER, fragment) {
            Ok(fs) => fs,
            Err(DriverLog(log)) => {
                gl.delete_shader(vs);
                return Err(crate::GlError::new(format!("{what}'s shader"), log));
            }
        };
        let program = gl
            .create_program()
            .map_err(|e| crate::GlError::new(what, e));
        if let Ok(p) = program {
            gl.attach_shader(p, vs);
            gl.attach_shader(p, fs);
            gl.link_program(p);
        }
        gl.delete_shader(vs);
        gl.delete_shader(fs);
        let program = program?;
        if !gl.get_program_link_status(program) {
            let log = gl.get_program_info_log(program);
            gl.delete_program(program);
            return Err(crate::GlError::new(what, log));
        }
        Ok(program)
    }
}
