//! `ejreport init NAME [--dir DIR] [--force]`: write a commented case-file
//! template, DIR/NAME.yaml (DIR defaults to `cases`), and beside it the
//! case-file JSON Schema its first line names for editors. The text is
//! [`ejreport::case::template::template`]; this file only checks the name and writes
//! the file atomically, never over an existing one without `--force`.

use std::io::ErrorKind;
use std::path::{Path, PathBuf};

use super::{Failure, emit};
use ejreport::case::case_file_schema;
use ejreport::case::template as init;

#[derive(clap::Args)]
pub struct Args {
    /// The case name: the file is DIR/NAME.yaml and its title starts with NAME.
    name: String,
    /// The folder to write NAME.yaml into (created if missing).
    #[arg(long, value_name = "DIR", default_value = "cases")]
    dir: PathBuf,
    /// Overwrite DIR/NAME.yaml if it exists.
    #[arg(long)]
    force: bool,
}

pub fn run(args: Args) -> Result<(), Failure> {
    init::validate_name(&args.name)?;
    let path = args.dir.join(init::file_name(&args.name));
    let exists = || {
        Failure::bad_input(format!(
            "{} already exists: not overwriting it (use --force to replace it)",
            path.display()
        ))
    };
    // `symlink_metadata`: a dangling link is there too and would be replaced.
    if !args.force && path.symlink_metadata().is_ok() {
        return Err(exists());
    }
    create_dir_and_write(&args.dir, &path, &init::template(&args.name), args.force).map_err(
        |e| match e.kind() {
            ErrorKind::AlreadyExists if !args.force => exists(),
            _ => Failure::other(format!("cannot write {}: {e}", path.display())),
        },
    )?;
    // The schema the case's first line names, for editors; always current.
    let schema_path = args.dir.join(init::SCHEMA_FILE);
    create_dir_and_write(&args.dir, &schema_path, &case_file_schema(), true)
        .map_err(|e| Failure::other(format!("cannot write {}: {e}", schema_path.display())))?;
    let shown = path.display().to_string();
    emit(&format!(
        "wrote {shown} (and its schema, {})\nedit it, then: ejreport check {}\n",
        schema_path.display(),
        shell_word(&shown)
    ))
}

/// [`super::write_atomically`] into `dir`, created first if missing.
fn create_dir_and_write(dir: &Path, path: &Path, text: &str, replace: bool) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    super::write_atomically(path, text, replace)
}

/// `word` as one shell word: as it is when it holds only safe characters,
/// else single-quoted, so that the printed hint can be pasted as it is.
fn shell_word(word: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./+=:,@%".contains(c);
    if !word.is_empty() && word.chars().all(safe) {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}
