//! One module per subcommand, and the error type they share.

pub mod build;
pub mod calibrate;
pub mod check;
pub mod init;
pub mod package;
pub mod solve;
pub mod verify;
pub mod watch;

use std::fmt;
use std::path::Path;

use ejreport::case::{Case, CaseErrors};

/// Why a command failed, which fixes its exit code.
pub enum Failure {
    /// The case file (or another input) is wrong: exit code 2.
    BadInput(String),
    /// Anything else (I/O, typesetting): exit code 1.
    Other(String),
}

impl Failure {
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::BadInput(_) => 2,
            Failure::Other(_) => 1,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::BadInput(m) | Failure::Other(m) => write!(f, "error: {m}"),
        }
    }
}

impl From<CaseErrors> for Failure {
    fn from(e: CaseErrors) -> Self {
        Failure::BadInput(e.to_string())
    }
}

/// Writes command output to stdout. A closed pipe (`ejreport solve … | head`)
/// ends the output quietly instead of panicking, as `print!` would.
pub fn emit(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::Other(format!("writing output: {e}"))),
    }
}

/// Reads and validates a case file.
pub fn read_case(path: &Path) -> Result<Case, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::BadInput(format!("cannot read case file {}: {e}", path.display())))?;
    if ejreport::calibrate::is_calibration(&text) {
        return Err(Failure::BadInput(ejreport::calibrate::not_a_case(
            &path.display().to_string(),
        )));
    }
    Ok(ejreport::case::parse(&text, &path.display().to_string())?)
}
