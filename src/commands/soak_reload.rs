//! `marchlab soak-reload`: the live loop's invariant checked through the real window and
//! watcher. A private Shadertoy file paints one flat colour that encodes a save number;
//! after each save (or burst of two) the screenshot must come to show the newest number,
//! and still show it just before the next save. Every save's source is unique, so the
//! driver's shader cache never answers for a compile.

use std::path::Path;
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use marchlab::app::client::ConsoleClient;
use marchlab_lab::save_patterns::{self, Save};
use marchlab_lab::stats::Summary;

use crate::cli::SoakReloadArgs;

/// The painted colour: save number in red and green, a marker in blue.
fn shader(id: u32) -> String {
    format!(
        "// marchlab soak-reload save {id}\nvoid mainImage(out vec4 c, in vec2 f) {{\n    c = vec4({}.0 / 255.0, {}.0 / 255.0, 77.0 / 255.0, 1.0);\n}}\n",
        id & 255,
        (id >> 8) & 255
    )
}

/// The soak's window: the console client and what the soak reads off the screen.
struct Window(ConsoleClient);

impl Window {
    fn ask(&mut self, line: &str) -> Result<String> {
        Ok(self.0.ask(line)?)
    }

    /// The save number on screen now (None: not a soak colour).
    fn shown(&mut self, shot: &Path) -> Result<Option<u32>> {
        let a = self.ask(&format!("screenshot {}", shot.display()))?;
        if !a.starts_with("ok") {
            bail!("screenshot: {a}");
        }
        let img = image::open(shot).context("read the screenshot")?.to_rgba8();
        let px = img.get_pixel(img.width() / 2, img.height() / 2).0;
        Ok((px[2] == 77).then(|| u32::from(px[0]) | (u32::from(px[1]) << 8)))
    }

    fn reloads(&mut self) -> Result<u64> {
        let a = self.ask("fps")?;
        marchlab::app::client::field(&a, "reloads")
            .and_then(|v| v.parse().ok())
            .with_context(|| format!("no reloads= in `{a}`"))
    }
}

/// One row of the table.
#[derive(Default)]
struct Row {
    saves: u64,
    reloads: u64,
    missed: u64,
    stale: u64,
    s2f: Vec<f64>,
}

pub fn run(args: &SoakReloadArgs) -> Result<ExitCode> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        bail!("soak-reload drives the real window and needs a display; run it as `xvfb-run marchlab soak-reload`");
    }
    let mut patterns = save_patterns::all();
    if let Some(only) = &args.patterns {
        let wanted: Vec<&str> = only.split(',').map(str::trim).collect();
        for w in &wanted {
            if !patterns.iter().any(|(n, _)| n == w) {
                let known: Vec<&str> = patterns.iter().map(|(n, _)| *n).collect();
                bail!(
                    "--patterns: unknown pattern `{w}`; known: {}",
                    known.join(", ")
                );
            }
        }
        patterns.retain(|(n, _)| wanted.contains(n));
    }
    let tmp = std::env::temp_dir().join(format!("marchlab-soak-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).with_context(|| format!("{}: cannot create", tmp.display()))?;
    let result = soak(args, patterns, &tmp);
    let _ = std::fs::remove_dir_all(&tmp);
    result
}

fn soak(
    args: &SoakReloadArgs,
    patterns: Vec<(&'static str, Save)>,
    tmp: &Path,
) -> Result<ExitCode> {
    let file = tmp.join("soak.glsl");
    let shot = tmp.join("shot.png");
    let mut id = 1u32;
    std::fs::write(&file, shader(id))?;
    let (w, h) = args.size;
    let mut command = Command::new(std::env::current_exe()?);
    command
        .args(["run", "--shader"])
        .arg(&file)
        .args(["--size", &format!("{w}x{h}")])
        .stderr(Stdio::null());
    let mut win = Window(ConsoleClient::spawn(command)?);
    if win.shown(&shot)? != Some(id) {
        bail!("the soak shader did not render its first colour");
    }
    let timeout = Duration::from_secs_f64(args.timeout.clamp(0.1, 3600.0));
    let total = patterns.len() as u64 * u64::from(args.saves) + u64::from(args.doubles);
    let bar = marchlab_lab::commands::progress(total, "saves");
    let mut rows: Vec<(String, Row)> = Vec::new();
    for (name, save) in &patterns {
        let mut row = Row::default();
        let before = win.reloads()?;
        for _ in 0..args.saves {
            stale_check(&mut win, &shot, id, &mut row)?;
            id = next(id);
            save(&file, &shader(id)).with_context(|| format!("{name}: save"))?;
            row.saves += 1;
            check(&mut win, &shot, id, timeout, &mut row)?;
            bar.inc(1);
        }
        settle(&mut win, &shot, id, &mut row)?;
        row.reloads = win.reloads()? - before;
        rows.push((name.to_string(), row));
    }
    if args.doubles > 0 {
        let mut row = Row::default();
        let before = win.reloads()?;
        let plain: Save = |p, t| std::fs::write(p, t);
        for i in 0..args.doubles {
            let gap = 5 + (i * 7919) % 46; // 5..50 ms, spread evenly
            stale_check(&mut win, &shot, id, &mut row)?;
            id = next(id);
            plain(&file, &shader(id))?;
            std::thread::sleep(Duration::from_millis(u64::from(gap)));
            id = next(id);
            plain(&file, &shader(id))?;
            row.saves += 2;
            check(&mut win, &shot, id, timeout, &mut row)?;
            bar.inc(1);
        }
        settle(&mut win, &shot, id, &mut row)?;
        row.reloads = win.reloads()? - before;
        rows.push(("two saves 5-50 ms apart".into(), row));
    }
    bar.finish_and_clear();
    let _ = win.ask("quit");
    let _ = win.0.child().wait();
    print_table(&rows, args);
    let bad = rows.iter().any(|(_, r)| r.missed > 0 || r.stale > 0);
    Ok(if bad {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// Save numbers fit in 16 bits; skip 0 so a black screen never passes.
fn next(id: u32) -> u32 {
    if id >= 65_535 {
        1
    } else {
        id + 1
    }
}

/// Before the next save: the screen must still show `id` (a late, older build installed
/// over it would be stale).
fn stale_check(win: &mut Window, shot: &Path, id: u32, row: &mut Row) -> Result<()> {
    if row.saves > 0 && win.shown(shot)? != Some(id) {
        row.stale += 1;
    }
    Ok(())
}

/// At the end of a pattern, after half a second for any late build.
fn settle(win: &mut Window, shot: &Path, id: u32, row: &mut Row) -> Result<()> {
    std::thread::sleep(Duration::from_millis(500));
    stale_check(win, shot, id, row)
}

/// Wait until the screen shows save `id`; record its save-to-frame, or a miss.
fn check(win: &mut Window, shot: &Path, id: u32, timeout: Duration, row: &mut Row) -> Result<()> {
    let start = Instant::now();
    loop {
        let left = timeout.saturating_sub(start.elapsed()).as_secs_f64();
        let answer = win.ask(&format!("wait-reload {left:.2}"))?;
        let shown = win.shown(shot)?;
        if shown == Some(id) {
            if let Some(ms) = answer
                .split("save-to-frame ")
                .nth(1)
                .and_then(|t| t.split_whitespace().next())
                .and_then(|v| v.parse::<f64>().ok())
            {
                row.s2f.push(ms);
            }
            return Ok(());
        }
        if start.elapsed() >= timeout {
            row.missed += 1;
            return Ok(());
        }
    }
}

fn print_table(rows: &[(String, Row)], args: &SoakReloadArgs) {
    println!(
        "soak-reload: window {}x{}, a unique source per save (the driver's shader cache cannot answer); missed = the save never appeared within {} s; stale = the screen showed an older save after it had shown the newest; double = reloads beyond saves\n",
        args.size.0, args.size.1, args.timeout
    );
    println!("| pattern | saves | reloads | missed | stale | double | save-to-frame median ms | max ms |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, r) in rows {
        let s = Summary::of(&r.s2f);
        println!(
            "| {name} | {} | {} | {} | {} | {} | {:.1} | {:.1} |",
            r.saves,
            r.reloads,
            r.missed,
            r.stale,
            r.reloads.saturating_sub(r.saves),
            s.median_ms,
            s.max_ms
        );
    }
}
