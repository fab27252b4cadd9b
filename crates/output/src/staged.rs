//! One output file: staged under its part name, renamed into place when whole.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::OutputError;
use crate::parts;

/// A file being written: its bytes go to the part file; [`Staged::commit`] renames it over
/// the asked name; dropped uncommitted, the part file is removed and the old file stays.
pub struct Staged {
    path: PathBuf,
    /// Where the rename goes: `path`, or the file a link at `path` names.
    target: PathBuf,
    tmp: PathBuf,
    file: Option<BufWriter<File>>,
}

impl Staged {
    /// Stage `path`: its folder made if missing, stale part files of dead processes in it
    /// removed, the part file created.
    pub fn create(path: &Path) -> Result<Self, OutputError> {
        let mut staged = Self::reserve(path)?;
        let file = File::create(&staged.tmp).map_err(|cause| OutputError::Write {
            path: path.into(),
            cause,
        })?;
        staged.file = Some(BufWriter::new(file));
        Ok(staged)
    }

    /// Stage `path` for a writer that opens the part file itself (an `ffmpeg` process):
    /// the same folder rule and clean-up as [`Staged::create`], no file opened.
    pub fn reserve(path: &Path) -> Result<Self, OutputError> {
        if path.is_dir() || path.to_string_lossy().ends_with('/') {
            return Err(OutputError::IsFolder { path: path.into() });
        }
        // A link is written through (the file it names is replaced, the link kept).
        let target = match std::fs::canonicalize(path) {
            Ok(real) if real != path => real,
            _ => path.to_path_buf(),
        };
        if target.exists() && !target.is_file() {
            return Err(OutputError::NotAFile { path: path.into() });
        }
        let folder = target
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(folder).map_err(|cause| OutputError::Folder {
            path: path.into(),
            folder: folder.into(),
            cause,
        })?;
        parts::remove_stale_parts(folder);
        let tmp = parts::part_path(&target);
        parts::register(&tmp);
        Ok(Self {
            path: path.into(),
            target,
            tmp,
            file: None,
        })
    }

    /// The asked file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The part file the bytes go to.
    pub fn part(&self) -> &Path {
        &self.tmp
    }

    /// The part file's writer (a [`Staged::reserve`]d one has none: an error).
    pub fn writer(&mut self) -> std::io::Result<&mut BufWriter<File>> {
        self.file
            .as_mut()
            .ok_or_else(|| std::io::Error::other("the part file is written by another process"))
    }

    /// Write the part file with `encode` (an encoder's error is reported as a write error
    /// of the asked file).
    pub fn write_with<E>(
        &mut self,
        encode: impl FnOnce(&mut BufWriter<File>) -> Result<(), E>,
    ) -> Result<(), OutputError>
    where
        E: Into<Box<dyn std::error::Error + Send + Sync>>,
    {
        let result = match self.writer() {
            Ok(w) => encode(w).map_err(std::io::Error::other),
            Err(e) => Err(e),
        };
        result.map_err(|cause| self.write_error(cause))
    }

    /// An I/O error of this file as an [`OutputError`].
    pub fn write_error(&self, cause: std::io::Error) -> OutputError {
        OutputError::Write {
            path: self.path.clone(),
            cause,
        }
    }

    /// Flush and sync the part file, so a full disk shows here and not after the rename.
    pub(crate) fn finish(&mut self) -> Result<(), OutputError> {
        if let Some(mut w) = self.file.take() {
            let synced = w
                .flush()
                .and_then(|()| w.get_ref().sync_all())
                .map_err(|cause| self.write_error(cause));
            synced?;
        }
        Ok(())
    }

    /// Rename the finished part file over the asked name (the only step that touches it).
    pub(crate) fn rename(&mut self) -> Result<(), OutputError> {
        std::fs::rename(&self.tmp, &self.target).map_err(|cause| OutputError::Rename {
            path: self.path.clone(),
            cause,
        })?;
        parts::unregister(&self.tmp);
        Ok(())
    }

    /// Finish and move into place; the asked path.
    pub fn commit(mut self) -> Result<PathBuf, OutputError> {
        self.finish()?;
        self.rename()?;
        Ok(self.path.clone())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        drop(self.file.take());
        if parts::unregister(&self.tmp) {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Write `bytes` to `path` whole or not at all.
pub fn write(path: &Path, bytes: &[u8]) -> Result<PathBuf, OutputError> {
    let mut staged = Staged::create(path)?;
    staged.write_with(|w| w.write_all(bytes))?;
    staged.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dropped_file_leaves_the_old_one_and_no_part() {
        let tmp = tempfile::tempdir().expect("tmp");
        let file = tmp.path().join("still.png");
        std::fs::write(&file, b"old").expect("old");
        let mut staged = Staged::create(&file).expect("stage");
        staged
            .writer()
            .expect("w")
            .write_all(b"new, half")
            .expect("w");
        let part = staged.part().to_path_buf();
        assert!(part.exists());
        drop(staged);
        assert_eq!(std::fs::read(&file).expect("read"), b"old");
        assert!(!part.exists());
    }

    #[test]
    fn a_committed_file_replaces_the_old_one_and_makes_its_folder() {
        let tmp = tempfile::tempdir().expect("tmp");
        let file = tmp.path().join("new/dir/a.csv");
        write(&file, b"x,y\n").expect("write");
        assert_eq!(std::fs::read(&file).expect("read"), b"x,y\n");
        let names: Vec<_> = std::fs::read_dir(file.parent().expect("dir"))
            .expect("ls")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
    }

    #[test]
    fn a_link_is_written_through_and_a_device_refused() {
        let tmp = tempfile::tempdir().expect("tmp");
        let real = tmp.path().join("real.png");
        std::fs::write(&real, b"old").expect("old");
        let link = tmp.path().join("link.png");
        std::os::unix::fs::symlink(&real, &link).expect("link");
        write(&link, b"new").expect("write");
        assert!(link
            .symlink_metadata()
            .expect("meta")
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&real).expect("real"), b"new");
        let e = write(Path::new("/dev/null"), b"x").expect_err("device");
        assert!(matches!(e, OutputError::NotAFile { .. }), "{e}");
    }

    #[test]
    fn a_folder_is_refused() {
        let tmp = tempfile::tempdir().expect("tmp");
        let e = write(tmp.path(), b"x").expect_err("folder");
        assert!(matches!(e, OutputError::IsFolder { .. }), "{e}");
    }
}
