//! Why an output could not be written: the asked file, the step, the OS's reason and what
//! to do.

use std::path::PathBuf;

/// Why an output file was not written (the old file, if any, is untouched).
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The asked name is a folder.
    #[error("{}: is a folder; give a file in it, e.g. {}/out.png", path.display(), path.display())]
    IsFolder {
        /// The asked file.
        path: PathBuf,
    },
    /// The asked name is a device, a pipe or a socket: a staged write would replace it.
    #[error("{}: is not a regular file (a device, pipe or socket); marchlab writes whole files by renaming them into place: give a file name", path.display())]
    NotAFile {
        /// The asked file.
        path: PathBuf,
    },
    /// Its folder does not exist and cannot be made.
    #[error("{}: cannot create its folder {}: {cause}; choose a writable --out", path.display(), folder.display())]
    Folder {
        /// The asked file.
        path: PathBuf,
        /// The folder.
        folder: PathBuf,
        /// The OS's reason.
        cause: std::io::Error,
    },
    /// Writing the staged bytes failed (a full disk, a quota, a file size limit).
    #[error("{}: cannot write: {cause}; nothing was replaced (free space or choose another folder)", path.display())]
    Write {
        /// The asked file.
        path: PathBuf,
        /// The OS's reason.
        cause: std::io::Error,
    },
    /// Moving the finished file into place failed.
    #[error("{}: cannot replace: {cause}; nothing was replaced", path.display())]
    Rename {
        /// The asked file.
        path: PathBuf,
        /// The OS's reason.
        cause: std::io::Error,
    },
}

impl OutputError {
    /// The asked file.
    pub fn path(&self) -> &std::path::Path {
        match self {
            Self::IsFolder { path }
            | Self::NotAFile { path }
            | Self::Folder { path, .. }
            | Self::Write { path, .. }
            | Self::Rename { path, .. } => path,
        }
    }
}
