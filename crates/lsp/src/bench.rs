//! `marchlab bench-lsp`: what `marchlab lsp` costs. A real server (this binary) is driven
//! over stdio on a preset's scene file: each keystroke is a `didChange` the driver has never
//! seen (a nonce comment; Mesa's disk cache off in both processes), timed to its
//! `publishDiagnostics`; interleaved with it, this process compiles the same program the way
//! `bench-compile` does. A keystroke back to a text already checked measures the server's
//! cache against the assembly alone. Then the idle server's memory and CPU.

use std::io::{BufReader, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use lsp_server::{Message, Notification, Request, RequestId};
use marchlab_gpu::Program;
use marchlab_lab::report::{gl_header, num, Table};
use marchlab_lab::stats::Summary;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};
use serde_json::{json, Map, Value};

/// The server under test, with its messages on a channel.
struct Server {
    child: std::process::Child,
    stdin: std::process::ChildStdin,
    incoming: std::sync::mpsc::Receiver<Message>,
}

impl Server {
    fn start(cwd: &std::path::Path) -> Result<Self> {
        let mut child = Command::new(std::env::current_exe()?)
            .arg("lsp")
            .current_dir(cwd)
            .env("MESA_SHADER_CACHE_DISABLE", "true")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .context("cannot start marchlab lsp")?;
        let stdout = child.stdout.take().context("no stdout")?;
        let stdin = child.stdin.take().context("no stdin")?;
        let (tx, incoming) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            while let Ok(Some(m)) = Message::read(&mut reader) {
                if tx.send(m).is_err() {
                    break;
                }
            }
        });
        let mut server = Self {
            child,
            stdin,
            incoming,
        };
        server.send(Message::Request(Request::new(
            RequestId::from(1),
            "initialize".into(),
            json!({"capabilities": {}}),
        )))?;
        server.until(|m| matches!(m, Message::Response(_)))?;
        server.send(Message::Notification(Notification::new(
            "initialized".into(),
            json!({}),
        )))?;
        Ok(server)
    }

    fn send(&mut self, m: Message) -> Result<()> {
        m.write(&mut self.stdin)?;
        self.stdin.flush()?;
        Ok(())
    }

    fn notify(&mut self, method: &str, params: Value) -> Result<()> {
        self.send(Message::Notification(Notification::new(
            method.into(),
            params,
        )))
    }

    /// Wait for the first message `want` accepts (60 s at most).
    fn until(&self, want: impl Fn(&Message) -> bool) -> Result<Message> {
        let end = Instant::now() + Duration::from_secs(60);
        loop {
            let m = self
                .incoming
                .recv_timeout(end.saturating_duration_since(Instant::now()))
                .context("the server did not answer within 60 s")?;
            if want(&m) {
                return Ok(m);
            }
        }
    }

    /// Send `text` as the file's new content; milliseconds to its diagnostics.
    fn keystroke(&mut self, uri: &str, version: i32, text: &str) -> Result<f64> {
        let start = Instant::now();
        self.notify(
            "textDocument/didChange",
            json!({
                "textDocument": {"uri": uri, "version": version},
                "contentChanges": [{"text": text}],
            }),
        )?;
        self.until(|m| matches!(m, Message::Notification(n) if n.method == "textDocument/publishDiagnostics" && n.params["uri"] == uri))?;
        Ok(start.elapsed().as_secs_f64() * 1e3)
    }

    /// Resident memory (MiB) and CPU seconds used so far, from /proc.
    fn usage(&self) -> Result<(f64, f64)> {
        let pid = self.child.id();
        let status = std::fs::read_to_string(format!("/proc/{pid}/status"))?;
        let rss_kb: f64 = status
            .lines()
            .find_map(|l| l.strip_prefix("VmRSS:"))
            .and_then(|v| v.split_whitespace().next()?.parse().ok())
            .context("no VmRSS")?;
        let stat = std::fs::read_to_string(format!("/proc/{pid}/stat"))?;
        let fields: Vec<&str> = stat
            .rsplit_once(')')
            .map_or("", |(_, r)| r)
            .split_whitespace()
            .collect();
        let ticks: f64 = fields
            .get(11..13)
            .context("short stat")?
            .iter()
            .filter_map(|f| f.parse::<f64>().ok())
            .sum();
        // SAFETY: sysconf has no preconditions.
        let hz = unsafe { libc::sysconf(libc::_SC_CLK_TCK) } as f64;
        Ok((rss_kb / 1024.0, ticks / hz))
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub fn run(project: &Project, args: &BenchLspArgs) -> Result<std::process::ExitCode> {
    std::env::set_var("MESA_SHADER_CACHE_DISABLE", "true");
    let preset_file = project.preset_path(&args.preset);
    let config = SceneConfig::from_preset(&preset_file)?;
    let assembly = config.assemble(project)?;
    let scene = assembly.entry.clone();
    let text = std::fs::read_to_string(&scene).with_context(|| format!("{}", scene.display()))?;
    let uri = lsp_types::Url::from_file_path(&scene)
        .map_err(|()| anyhow::anyhow!("{}: not absolute", scene.display()))?;
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let engine = Engine::new(ctx.gl.clone())?;
    let cwd = preset_file
        .parent()
        .and_then(|p| p.parent())
        .unwrap_or(std::path::Path::new("."));
    let mut server = Server::start(cwd)?;
    server.notify("textDocument/didOpen", json!({"textDocument": {"uri": uri.as_str(), "languageId": "glsl", "version": 0, "text": text}}))?;
    server.until(|m| matches!(m, Message::Notification(n) if n.method == "textDocument/publishDiagnostics" && n.params["uri"] == uri.as_str()))?;
    let stamp = std::process::id();
    let (mut keystroke, mut compile, mut cached, mut assemble) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for r in 0..args.repeat as i32 {
        // A text never seen: the server compiles it; then the same edit in this process.
        let edited = format!("{text}\n// bench-lsp {stamp} {r}\n");
        keystroke.push(server.keystroke(uri.as_str(), 2 * r + 1, &edited)?);
        let mut own = config.clone();
        own.defines
            .push(("MARCHLAB_BENCH_NONCE".into(), format!("{stamp}_{r}")));
        let t = Instant::now();
        let asm = own.assemble(project)?;
        assemble.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        let program = Program::build(&engine.gl, &asm.assembled, &asm.entry)?;
        engine.finish();
        compile.push(t.elapsed().as_secs_f64() * 1e3);
        program.delete(&engine.gl);
        // Back to the opened text: the server has its outcome.
        cached.push(server.keystroke(uri.as_str(), 2 * r + 2, &text)?);
    }
    let (rss_before, cpu_before) = server.usage()?;
    std::thread::sleep(Duration::from_secs(args.idle_seconds as u64));
    let (rss, cpu_after) = server.usage()?;
    let idle_cpu_pct = 100.0 * (cpu_after - cpu_before) / args.idle_seconds as f64;
    let median = |v: &[f64]| Summary::of(v).median_ms;
    let mut row = Map::new();
    row.insert("preset".into(), Value::String(args.preset.clone()));
    row.insert(
        "keystroke_to_diagnostics_ms".into(),
        num(median(&keystroke), 1),
    );
    row.insert("uncached_compile_link_ms".into(), num(median(&compile), 1));
    row.insert(
        "ratio".into(),
        num(median(&keystroke) / median(&compile), 3),
    );
    row.insert("cached_keystroke_ms".into(), num(median(&cached), 1));
    row.insert("assemble_ms".into(), num(median(&assemble), 2));
    row.insert(
        "cached_ratio_to_assembly".into(),
        num(median(&cached) / median(&assemble), 2),
    );
    row.insert("idle_rss_mib".into(), num(rss.max(rss_before), 1));
    row.insert("idle_cpu_pct".into(), num(idle_cpu_pct, 2));
    let table = Table {
        header: vec![
            gl_header(&engine.info),
            format!("medians of {} keystrokes on {} (each a text the driver never saw, Mesa disk cache off in both processes), interleaved with this process compiling the same program as bench-compile does (compile + link); cached = back to a text already checked; idle over {} s after the last answer", args.repeat, scene.display(), args.idle_seconds),
        ],
        rows: vec![row],
    };
    if keystroke.is_empty() {
        bail!("--repeat 0");
    }
    print!("{}", table.render(args.format));
    Ok(std::process::ExitCode::SUCCESS)
}

/// `marchlab bench-lsp`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchLspArgs {
    /// The preset whose scene file is edited (in the editor's buffer only; nothing is written).
    #[arg(long, default_value = "demo1")]
    pub preset: String,
    /// Keystrokes (medians are reported).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub repeat: u32,
    /// Seconds the idle server is watched for memory and CPU.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=600))]
    pub idle_seconds: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "md")]
    pub format: marchlab_lab::report::Format,
}
