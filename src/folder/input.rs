//! Reading an input file the user named (a case or calibration file): only
//! a regular file, and at most [`MAX_INPUT_BYTES`], so that `/dev/zero`, a
//! FIFO or a runaway file cannot hang or exhaust a build. The one place a
//! case file's bytes are read from disk.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The largest case or calibration file read: 10 MiB, a thousand times the
/// size of a large real case.
pub const MAX_INPUT_BYTES: u64 = 10 * 1024 * 1024;

/// Why an input file was not read.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    #[error("cannot read {what} {}: {source}", path.display())]
    Io {
        what: &'static str,
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot read {what} {}: it is not a regular file (a folder, device or pipe cannot be one)", path.display())]
    NotRegular { what: &'static str, path: PathBuf },
    #[error(
        "cannot read {what} {}: it is larger than the {} MiB a {what} may be",
        path.display(),
        MAX_INPUT_BYTES / (1024 * 1024)
    )]
    TooLarge { what: &'static str, path: PathBuf },
}

/// The text of the input file at `path`; `what` names it in errors
/// (`case file`, `calibration file`).
pub fn read_input(path: &Path, what: &'static str) -> Result<String, InputError> {
    let io = |source| InputError::Io {
        what,
        path: path.to_path_buf(),
        source,
    };
    // `metadata` follows links: a link to a regular file is fine.
    let metadata = fs::metadata(path).map_err(io)?;
    if !metadata.is_file() {
        return Err(InputError::NotRegular {
            what,
            path: path.to_path_buf(),
        });
    }
    if metadata.len() > MAX_INPUT_BYTES {
        return Err(InputError::TooLarge {
            what,
            path: path.to_path_buf(),
        });
    }
    // The file may grow between the check and the read: read one byte past
    // the limit at most.
    let mut bytes = Vec::new();
    fs::File::open(path)
        .and_then(|f| f.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes))
        .map_err(io)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(InputError::TooLarge {
            what,
            path: path.to_path_buf(),
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text ({e})"),
        ))
    })
}
