//! The ways editors and tools write a file, reproduced with real file operations: what the
//! hot-reload tests and `marchlab soak-reload` save with. Each pattern leaves `path` holding
//! exactly `text`.

use std::io::{Seek, Write};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// A save: write `text` to `path` the way some editor does.
pub type Save = fn(&Path, &str) -> std::io::Result<()>;

/// Every pattern, by name.
pub fn all() -> Vec<(&'static str, Save)> {
    vec![
        ("write in place", |p, t| std::fs::write(p, t)),
        ("truncate + write with a gap", truncate_gap),
        ("temp + rename", temp_rename),
        ("vim", vim),
        ("vim backupcopy=yes", vim_backupcopy),
        ("sed -i", sed_i),
        ("cp over", cp_over),
        ("rm + recreate", rm_recreate),
        ("git checkout", git_checkout),
        ("JetBrains safe write", jetbrains),
    ]
}

/// VS Code and others: truncate, then (after a gap a watcher can see) write.
fn truncate_gap(p: &Path, t: &str) -> std::io::Result<()> {
    let mut f = std::fs::OpenOptions::new().write(true).open(p)?;
    f.set_len(0)?;
    f.sync_all()?;
    std::thread::sleep(Duration::from_millis(30));
    f.seek(std::io::SeekFrom::Start(0))?;
    f.write_all(t.as_bytes())?;
    f.sync_all()
}

fn with_suffix(p: &Path, suffix: &str) -> PathBuf {
    PathBuf::from(format!("{}{suffix}", p.display()))
}

fn temp_rename(p: &Path, t: &str) -> std::io::Result<()> {
    let tmp = with_suffix(p, ".tmp");
    std::fs::write(&tmp, t)?;
    std::fs::rename(&tmp, p)
}

/// vim's default: probe the folder with `4913`, write a swap-named file, rename it over.
fn vim(p: &Path, t: &str) -> std::io::Result<()> {
    let probe = p.with_file_name("4913");
    std::fs::write(&probe, "")?;
    std::fs::remove_file(&probe)?;
    let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
    let tmp = p.with_file_name(format!(".{}.swp", name.unwrap_or_default()));
    std::fs::write(&tmp, t)?;
    std::fs::rename(&tmp, p)
}

/// `:set backupcopy=yes`: copy to a `~` backup, write in place, drop the backup.
fn vim_backupcopy(p: &Path, t: &str) -> std::io::Result<()> {
    let backup = with_suffix(p, "~");
    std::fs::copy(p, &backup)?;
    std::fs::write(p, t)?;
    std::fs::remove_file(&backup)
}

fn run(cmd: &mut Command) -> std::io::Result<()> {
    let out = cmd.output()?;
    if out.status.success() {
        Ok(())
    } else {
        Err(std::io::Error::other(format!(
            "{cmd:?}: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        )))
    }
}

/// `sed -i` writes a temp file next to the target and renames it over.
fn sed_i(p: &Path, t: &str) -> std::io::Result<()> {
    // sed rewrites the file into `t`: read `t` in after line 1, delete every original line.
    let src = with_suffix(p, ".sedsrc");
    std::fs::write(&src, t)?;
    let read = format!("1r {}", src.display());
    let result = run(Command::new("sed")
        .args(["-i", "-e", &read, "-e", "d"])
        .arg(p));
    let _ = std::fs::remove_file(&src);
    result
}

fn cp_over(p: &Path, t: &str) -> std::io::Result<()> {
    let src = with_suffix(p, ".src");
    std::fs::write(&src, t)?;
    let result = run(Command::new("cp").arg(&src).arg(p));
    let _ = std::fs::remove_file(&src);
    result
}

fn rm_recreate(p: &Path, t: &str) -> std::io::Result<()> {
    std::fs::remove_file(p)?;
    std::thread::sleep(Duration::from_millis(5));
    std::fs::write(p, t)
}

/// Commit the wanted content, put the file back as it was, then check the commit out.
fn git_checkout(p: &Path, t: &str) -> std::io::Result<()> {
    let dir = p.parent().unwrap_or(Path::new("."));
    let git = |args: &[&str]| {
        run(Command::new("git")
            .args(args)
            .current_dir(dir)
            .env("GIT_AUTHOR_NAME", "marchlab")
            .env("GIT_AUTHOR_EMAIL", "marchlab@localhost")
            .env("GIT_COMMITTER_NAME", "marchlab")
            .env("GIT_COMMITTER_EMAIL", "marchlab@localhost"))
    };
    let name = p
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| std::io::Error::other("file name is not UTF-8"))?;
    if !dir.join(".git").exists() {
        git(&["init", "-q"])?;
    }
    let now = std::fs::read(p)?;
    std::fs::write(p, t)?;
    git(&["add", name])?;
    git(&["commit", "-q", "--no-verify", "-m", "wanted"])?;
    std::fs::write(p, now)?;
    git(&["checkout", "HEAD", "--", name])
}

/// JetBrains "safe write": write `___jb_tmp___`, rename the old file away, rename the new
/// one in, delete the old.
fn jetbrains(p: &Path, t: &str) -> std::io::Result<()> {
    let tmp = with_suffix(p, "___jb_tmp___");
    let old = with_suffix(p, "___jb_old___");
    std::fs::write(&tmp, t)?;
    std::fs::rename(p, &old)?;
    std::fs::rename(&tmp, p)?;
    std::fs::remove_file(&old)
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_pattern_leaves_exactly_the_text() {
        let dir = tempfile::tempdir().expect("tmp");
        let file = dir.path().join("scene.glsl");
        std::fs::write(&file, "old\ncontent\n").expect("w");
        for (i, (name, save)) in super::all().into_iter().enumerate() {
            let text = format!("// save {i}\nvoid main() {{}}\n");
            save(&file, &text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(std::fs::read_to_string(&file).expect("r"), text, "{name}");
        }
        let left: Vec<String> = std::fs::read_dir(dir.path())
            .expect("ls")
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n != ".git")
            .collect();
        assert_eq!(left, vec!["scene.glsl".to_string()], "no helper files left");
    }
}
