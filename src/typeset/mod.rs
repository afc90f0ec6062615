//! Typst source folder → PDF bytes.
//!
//! This module owns exactly one step of report generation: given a folder
//! that already contains a complete Typst project (the main `.typ` file plus
//! every figure, table and data file it references), produce the PDF bytes.
//! Two engines can do that:
//!
//! - [`Engine::Embedded`]: the Typst compiler linked into this binary (crate
//!   feature `embedded-typst`). It runs in a small sandboxed [`typst::World`]:
//!   files are read only from inside the project root, packages
//!   (`@preview/...`) are refused because there is no network, and the only
//!   fonts are the ones `typst-kit` embeds (no system font scanning, so output
//!   does not depend on the machine).
//! - [`Engine::External`]: a `typst` command-line program, run as a child
//!   process.
//!
//! Both take a creation timestamp so identical inputs give byte-identical
//! PDFs (reproducible builds).
//!
//! What this module does *not* do: write Typst source, render figures, decide
//! where the PDF goes, or print anything. Errors are returned as
//! [`TypesetError`] values whose `Display` is a readable, multi-line message
//! with Typst's diagnostics resolved to `file:line:column` and the offending
//! source line.

use std::fmt;
use std::io;
use std::path::{Component, Path, PathBuf};
use std::process::{Command, Stdio};

/// Which Typst compiler turns the source folder into a PDF.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Engine {
    /// The typst compiler linked into this binary (feature `embedded-typst`), with the fonts typst-kit embeds.
    Embedded,
    /// An external `typst` CLI, run as `PROGRAM compile ...`.
    External {
        /// The program to run (a path, or a bare name looked up on `PATH`).
        program: PathBuf,
    },
}

impl Engine {
    /// Human-readable engine name and version for manifests, e.g.
    /// `"embedded typst 0.15.1"` or `"typst 0.13.1 (8ace67d9) (/usr/bin/typst)"`.
    ///
    /// For an external engine this runs `PROGRAM --version`; if that fails the
    /// failure is described in the returned string instead of being an error,
    /// because a manifest line should never abort a build.
    pub fn describe(&self) -> String {
        match self {
            Engine::Embedded => describe_embedded(),
            Engine::External { program } => describe_external(program),
        }
    }
}

#[cfg(feature = "embedded-typst")]
fn describe_embedded() -> String {
    format!("embedded typst {}", typst::utils::version().raw())
}

#[cfg(not(feature = "embedded-typst"))]
fn describe_embedded() -> String {
    "embedded typst (not available in this build)".to_string()
}

/// Runs `program --version` and formats its first output line with the
/// program path, or describes why that did not work.
fn describe_external(program: &Path) -> String {
    let shown = program.display();
    match Command::new(program)
        .arg("--version")
        .stdin(Stdio::null())
        .output()
    {
        Ok(output) if output.status.success() => {
            let stdout = String::from_utf8_lossy(&output.stdout);
            match stdout.lines().map(str::trim).find(|l| !l.is_empty()) {
                Some(version) => format!("{version} ({shown})"),
                None => format!("typst ({shown}; `--version` printed nothing)"),
            }
        }
        Ok(output) => format!(
            "typst ({shown}; version unknown: `--version` exited with {})",
            output.status
        ),
        Err(err) => format!("typst ({shown}; version unknown: could not run it: {err})"),
    }
}

/// Compile `root/main` (a path relative to `root`, e.g. "report.typ") to PDF bytes.
/// `creation_timestamp` is seconds since the Unix epoch used as the PDF creation date (and as Typst's `datetime.today()`), so identical inputs give byte-identical PDFs.
///
/// Warnings are dropped on success; use [`compile_pdf_with_warnings`] to get
/// them.
pub fn compile_pdf(
    engine: &Engine,
    root: &Path,
    main: &str,
    creation_timestamp: i64,
) -> Result<Vec<u8>, TypesetError> {
    compile_pdf_with_warnings(engine, root, main, creation_timestamp).map(|c| c.pdf)
}

/// The result of a successful compilation.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The PDF file's bytes.
    pub pdf: Vec<u8>,
    /// Warnings, each rendered as a (possibly multi-line) message. For the
    /// external engine this is its non-empty stderr, verbatim.
    pub warnings: Vec<String>,
}

/// Like [`compile_pdf`], but also returns the warnings of a successful
/// compilation.
pub fn compile_pdf_with_warnings(
    engine: &Engine,
    root: &Path,
    main: &str,
    creation_timestamp: i64,
) -> Result<Compiled, TypesetError> {
    check_main(main)?;
    match engine {
        Engine::Embedded => compile_embedded(root, main, creation_timestamp),
        Engine::External { program } => external::compile(program, root, main, creation_timestamp),
    }
}

#[cfg(feature = "embedded-typst")]
fn compile_embedded(root: &Path, main: &str, timestamp: i64) -> Result<Compiled, TypesetError> {
    embedded::compile(root, main, timestamp)
}

#[cfg(not(feature = "embedded-typst"))]
fn compile_embedded(_: &Path, _: &str, _: i64) -> Result<Compiled, TypesetError> {
    Err(TypesetError::NoEmbeddedCompiler)
}

/// Rejects a main-file path that is empty, absolute or climbs out of the root,
/// so both engines agree on what `root/main` means.
fn check_main(main: &str) -> Result<(), TypesetError> {
    let invalid = |reason: &str| TypesetError::InvalidMain {
        main: main.to_string(),
        reason: reason.to_string(),
    };
    let path = Path::new(main);
    if path.file_name().is_none() {
        return Err(invalid("it does not name a file"));
    }
    for component in path.components() {
        match component {
            Component::Normal(_) | Component::CurDir => {}
            Component::ParentDir => return Err(invalid("it must not contain `..`")),
            Component::RootDir | Component::Prefix(_) => {
                return Err(invalid("it must be relative to the root folder"));
            }
        }
    }
    if main.contains('\\') {
        // Typst paths are '/'-separated everywhere; a backslash would mean
        // different files on different platforms.
        return Err(invalid("it must use `/` as separator"));
    }
    Ok(())
}

/// Everything that can go wrong turning a Typst folder into a PDF.
#[derive(Debug, thiserror::Error)]
pub enum TypesetError {
    /// `Engine::Embedded` was asked for, but the crate was built without the
    /// `embedded-typst` feature.
    #[error("this build has no embedded Typst compiler; use --typst PATH")]
    NoEmbeddedCompiler,

    /// The main file argument is not a plain relative path.
    #[error("invalid Typst main file {main:?}: {reason}")]
    InvalidMain {
        /// The path as given.
        main: String,
        /// Why it was rejected.
        reason: String,
    },

    /// The root folder does not exist or cannot be read.
    #[error("cannot use Typst root folder {}: {source}", .root.display())]
    Root {
        /// The folder as given.
        root: PathBuf,
        /// The underlying I/O error.
        source: io::Error,
    },

    /// The creation timestamp cannot be expressed as a Typst date.
    #[error(
        "creation timestamp {0} is out of range (it must be a Unix time in seconds between years 0 and 9999)"
    )]
    TimestampOutOfRange(i64),

    /// Typst reported errors while compiling (embedded engine).
    #[error("{}", render_compile_failure(.main, .errors, .warnings))]
    Compile {
        /// The main file that was compiled.
        main: String,
        /// Every error, resolved to file, line and column.
        errors: Vec<Diagnostic>,
        /// Warnings emitted alongside the errors; they often explain them.
        warnings: Vec<Diagnostic>,
    },

    /// The external program could not be started at all.
    #[error("cannot run the Typst program `{}`: {source}", .program.display())]
    Spawn {
        /// The program that was to be run.
        program: PathBuf,
        /// The underlying I/O error.
        source: io::Error,
    },

    /// The external program ran and failed. `stderr` holds its own
    /// diagnostics, verbatim.
    #[error(
        "`{} compile` failed ({status}) for {main}:\n{}",
        .program.display(),
        stderr_or_note(.stderr)
    )]
    ExternalFailed {
        /// The program that was run.
        program: PathBuf,
        /// The main file that was compiled.
        main: String,
        /// The exit status, as text (e.g. "exit status: 1").
        status: String,
        /// Everything the program wrote to stderr.
        stderr: String,
    },

    /// An I/O problem around the external program: creating the temporary
    /// output folder or reading the PDF back.
    #[error("`{} compile`: {what} {}: {source}", .program.display(), .path.display())]
    ExternalIo {
        /// The program that was run.
        program: PathBuf,
        /// What was being done, e.g. "cannot read the PDF it should have written to".
        what: &'static str,
        /// The path involved.
        path: PathBuf,
        /// The underlying I/O error.
        source: io::Error,
    },
}

impl TypesetError {
    /// The compile errors Typst reported, if this is a compile failure of the
    /// embedded engine (empty otherwise).
    pub fn diagnostics(&self) -> &[Diagnostic] {
        match self {
            TypesetError::Compile { errors, .. } => errors,
            _ => &[],
        }
    }
}

/// An external program's stderr for display, or a note that it was silent.
fn stderr_or_note(stderr: &str) -> &str {
    if stderr.trim().is_empty() {
        "(it printed nothing on stderr)"
    } else {
        stderr.trim_end()
    }
}

/// Formats a compile failure: a summary line, then every error, then every
/// warning, each separated by a blank line.
fn render_compile_failure(main: &str, errors: &[Diagnostic], warnings: &[Diagnostic]) -> String {
    let plural = |n: usize, word: &str| {
        if n == 1 {
            format!("1 {word}")
        } else {
            format!("{n} {word}s")
        }
    };
    let mut out = format!(
        "Typst could not compile {main}: {}",
        plural(errors.len(), "error")
    );
    if !warnings.is_empty() {
        out.push_str(&format!(", {}", plural(warnings.len(), "warning")));
    }
    for diagnostic in errors.iter().chain(warnings) {
        out.push_str("\n\n");
        out.push_str(&diagnostic.to_string());
    }
    out
}

/// Whether a [`Diagnostic`] is fatal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// The document could not be produced.
    Error,
    /// The document was produced, but something looks wrong.
    Warning,
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        })
    }
}

/// Where in which file a diagnostic points.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SourceLocation {
    /// Path inside the project root, without leading slash (e.g. `report.typ`).
    pub path: String,
    /// 1-based line number.
    pub line: usize,
    /// 1-based column, counted in characters.
    pub column: usize,
    /// The full text of that line, without the line break.
    pub source_line: String,
    /// How many characters of that line the diagnostic covers (at least 1).
    pub width: usize,
}

impl fmt::Display for SourceLocation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.path, self.line, self.column)
    }
}

/// One Typst diagnostic, resolved so it can be shown without the compiler.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// Typst's message, e.g. "unknown variable: foo".
    pub message: String,
    /// Where it points, if it points into a file.
    pub location: Option<SourceLocation>,
    /// Hints; those tied to another place end with " (at FILE:LINE:COL)".
    pub hints: Vec<String>,
    /// The call / show-rule / import chain that led here, innermost first,
    /// e.g. "while calling `figure` at report.typ:3:2".
    pub trace: Vec<String>,
}

impl fmt::Display for Diagnostic {
    /// Renders like
    /// ```text
    /// report.typ:12:5: error: unknown variable: foo
    ///    12 | #foo
    ///       |  ^^^
    ///   hint: ...
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.location {
            Some(loc) => {
                writeln!(f, "{loc}: {}: {}", self.severity, self.message)?;
                let number = loc.line.to_string();
                let gutter = " ".repeat(number.len());
                write!(f, "  {number} | {}", loc.source_line)?;
                let pad = " ".repeat(loc.column.saturating_sub(1));
                write!(f, "\n  {gutter} | {pad}{}", "^".repeat(loc.width.max(1)))?;
            }
            None => write!(f, "{}: {}", self.severity, self.message)?,
        }
        for hint in &self.hints {
            write!(f, "\n  hint: {hint}")?;
        }
        for point in &self.trace {
            write!(f, "\n  = {point}")?;
        }
        Ok(())
    }
}

/// The embedded compiler: a sandboxed [`typst::World`] over the root folder.
#[cfg(feature = "embedded-typst")]
mod embedded {
    use std::fs;
    use std::ops::Range;
    use std::path::{Path, PathBuf};
    use std::sync::OnceLock;

    use typst::diag::{
        FileError, FileResult, PackageError, Severity as TypstSeverity, SourceDiagnostic, Warned,
    };
    use typst::foundations::{Bytes, Datetime, Duration};
    use typst::syntax::{
        DiagSpan, DiagSpanKind, FileId, Lines, RootedPath, Source, VirtualPath, VirtualRoot,
    };
    use typst::text::{Font, FontBook};
    use typst::utils::LazyHash;
    use typst::{Library, LibraryExt, World, WorldExt};
    use typst_kit::files::{FileLoader, FileStore};
    use typst_kit::fonts::FontStore;

    use super::{Compiled, Diagnostic, Severity, SourceLocation, TypesetError};

    /// How many compilations a memoized result may go unused before it is
    /// evicted. Typst memoizes globally; without eviction a long-running
    /// process that builds many reports would grow without bound. Ten keeps
    /// repeated builds of the same report fast (the CLI's watch mode uses the
    /// same value).
    const CACHE_MAX_AGE: usize = 10;

    /// Compiles `root/main` with the embedded compiler.
    pub(super) fn compile(
        root: &Path,
        main: &str,
        timestamp: i64,
    ) -> Result<Compiled, TypesetError> {
        let pdf_timestamp = pdf_timestamp(timestamp)?;
        let world = SandboxWorld::new(root, main, timestamp)?;

        let Warned { output, warnings } = typst::compile(&world);
        // The document type is inferred from `typst_pdf::pdf` below
        // (`PagedDocument`), so we need no direct `typst-layout` dependency.
        let result = output.and_then(|document| {
            let options = typst_pdf::PdfOptions {
                timestamp: Some(pdf_timestamp),
                ..Default::default()
            };
            typst_pdf::pdf(&document, &options)
        });
        typst::comemo::evict(CACHE_MAX_AGE);

        let warnings: Vec<Diagnostic> = warnings.iter().map(|d| world.resolve(d)).collect();
        match result {
            Ok(pdf) => Ok(Compiled {
                pdf,
                warnings: warnings.iter().map(ToString::to_string).collect(),
            }),
            Err(errors) => Err(TypesetError::Compile {
                main: main.to_string(),
                errors: errors.iter().map(|d| world.resolve(d)).collect(),
                warnings,
            }),
        }
    }

    /// The embedded fonts (typst-assets: Libertinus Serif, New Computer
    /// Modern, New Computer Modern Math, DejaVu Sans Mono), parsed once per
    /// process: a benchmark builds reports repeatedly and should not pay for
    /// font parsing every time. System fonts are never scanned, so output is
    /// the same on every machine.
    fn fonts() -> &'static FontStore {
        static FONTS: OnceLock<FontStore> = OnceLock::new();
        FONTS.get_or_init(|| {
            let mut store = FontStore::new();
            store.extend(typst_kit::fonts::embedded());
            store
        })
    }

    /// The standard library, built once per process (and its hash computed
    /// once, thanks to `LazyHash`).
    fn library() -> &'static LazyHash<Library> {
        static LIBRARY: OnceLock<LazyHash<Library>> = OnceLock::new();
        LIBRARY.get_or_init(|| LazyHash::new(Library::default()))
    }

    /// A `World` that sees only the project root, the embedded fonts and a
    /// fixed clock.
    struct SandboxWorld {
        main: FileId,
        files: FileStore<SandboxLoader>,
        timestamp: i64,
    }

    impl SandboxWorld {
        fn new(root: &Path, main: &str, timestamp: i64) -> Result<Self, TypesetError> {
            // Canonical root: the sandbox check compares canonical paths, so
            // symlinks inside the root cannot point outside of it.
            let canonical = fs::canonicalize(root).map_err(|source| TypesetError::Root {
                root: root.to_path_buf(),
                source,
            })?;
            if !canonical.is_dir() {
                return Err(TypesetError::Root {
                    root: root.to_path_buf(),
                    source: std::io::Error::other("not a directory"),
                });
            }
            let vpath = VirtualPath::new(main).map_err(|err| TypesetError::InvalidMain {
                main: main.to_string(),
                reason: err.to_string(),
            })?;
            Ok(Self {
                main: RootedPath::new(VirtualRoot::Project, vpath).intern(),
                files: FileStore::new(SandboxLoader { root: canonical }),
                timestamp,
            })
        }

        /// Turns a Typst diagnostic into our self-contained form, looking up
        /// line, column and source text while the files are still at hand.
        fn resolve(&self, diag: &SourceDiagnostic) -> Diagnostic {
            let hints = diag
                .hints
                .iter()
                .map(|hint| match self.locate(hint.span) {
                    Some(loc) if !hint.span.is_detached() => format!("{} (at {loc})", hint.v),
                    _ => hint.v.to_string(),
                })
                .collect();
            let trace = diag
                .trace
                .iter()
                .map(|point| match self.locate(point.span.into()) {
                    Some(loc) => format!("{} at {loc}", point.v),
                    None => point.v.to_string(),
                })
                .collect();
            Diagnostic {
                severity: match diag.severity {
                    TypstSeverity::Error => Severity::Error,
                    TypstSeverity::Warning => Severity::Warning,
                },
                message: diag.message.to_string(),
                location: self.locate(diag.span),
                hints,
                trace,
            }
        }

        /// File, 1-based line/column and line text of a span, if it points
        /// into a file we can read.
        fn locate(&self, span: DiagSpan) -> Option<SourceLocation> {
            let id = span.id()?;
            let range: Range<usize> = self.range(span)?;
            let lines: Lines<String> = match span.get() {
                DiagSpanKind::Detached => return None,
                // Numbered spans point into Typst sources.
                DiagSpanKind::Number { .. } => self.source(id).ok()?.lines().clone(),
                // Byte ranges point into data files (CSV, JSON, SVG, ...).
                DiagSpanKind::Range { .. } => self.file(id).ok()?.lines().ok()?,
            };
            let (line, column) = lines.byte_to_line_column(range.start)?;
            let line_range = lines.line_to_range(line)?;
            let text = lines.text().get(line_range.clone())?;
            let source_line = text.trim_end_matches(['\n', '\r']).to_string();
            // Underline the span, but only up to the end of its first line.
            let end = range
                .end
                .clamp(range.start, line_range.start + source_line.len());
            let width = lines
                .text()
                .get(range.start..end)
                .map_or(1, |s| s.chars().count());
            Some(SourceLocation {
                path: display_path(id),
                line: line + 1,
                column: column + 1,
                source_line,
                width: width.max(1),
            })
        }
    }

    /// How a file id is shown to users: the path inside the root, without
    /// leading slash (`figures/a.svg`), or prefixed by its package.
    fn display_path(id: FileId) -> String {
        let path = id.vpath().get_without_slash();
        match id.root() {
            VirtualRoot::Project => path.to_string(),
            VirtualRoot::Package(spec) => format!("{spec}/{path}"),
        }
    }

    impl World for SandboxWorld {
        fn library(&self) -> &LazyHash<Library> {
            library()
        }

        fn book(&self) -> &LazyHash<FontBook> {
            fonts().book()
        }

        fn main(&self) -> FileId {
            self.main
        }

        fn source(&self, id: FileId) -> FileResult<Source> {
            self.files.source(id)
        }

        fn file(&self, id: FileId) -> FileResult<Bytes> {
            self.files.file(id)
        }

        fn font(&self, index: usize) -> Option<Font> {
            fonts().font(index)
        }

        /// The date of the creation timestamp, in UTC unless Typst asks for
        /// an offset. The machine's local time zone is deliberately ignored
        /// so builds are reproducible everywhere (as the typst CLI does for a
        /// fixed `SOURCE_DATE_EPOCH`).
        fn today(&self, offset: Option<Duration>) -> Option<Datetime> {
            let offset_seconds = match offset {
                None => 0,
                Some(offset) => {
                    let seconds = offset.seconds().trunc();
                    // Real UTC offsets are within a day; anything else is a
                    // mistake we answer with "no date" rather than overflow.
                    if !seconds.is_finite() || seconds.abs() > 86_400.0 * 7.0 {
                        return None;
                    }
                    seconds as i64
                }
            };
            let civil = CivilTime::from_unix(self.timestamp.checked_add(offset_seconds)?)?;
            Datetime::from_ymd(civil.year, civil.month, civil.day)
        }
    }

    /// Serves project files from the root folder and nothing else.
    struct SandboxLoader {
        /// Canonicalized project root.
        root: PathBuf,
    }

    impl FileLoader for SandboxLoader {
        fn load(&self, id: FileId) -> FileResult<Bytes> {
            if let VirtualRoot::Package(spec) = id.root() {
                return Err(FileError::Package(PackageError::Other(Some(
                    typst::ecow::eco_format!(
                        "{spec} is not available: ejreport compiles offline and does not \
                         download Typst packages; copy the files you need into the report \
                         folder and import them by path"
                    ),
                ))));
            }
            // `VirtualPath` is already normalized: `..` cannot climb above
            // `/`, and `/etc/passwd` means `ROOT/etc/passwd`.
            let path = id.vpath().realize(&self.root)?;
            let canonical =
                fs::canonicalize(&path).map_err(|err| FileError::from_io(err, &path))?;
            // Symlinks could still lead outside; refuse those.
            if !canonical.starts_with(&self.root) {
                return Err(FileError::AccessDenied);
            }
            if canonical.is_dir() {
                return Err(FileError::IsDirectory);
            }
            fs::read(&canonical)
                .map(Bytes::new)
                .map_err(|err| FileError::from_io(err, &path))
        }
    }

    /// The PDF creation date for a Unix timestamp.
    fn pdf_timestamp(timestamp: i64) -> Result<typst_pdf::Timestamp, TypesetError> {
        let out_of_range = || TypesetError::TimestampOutOfRange(timestamp);
        let t = CivilTime::from_unix(timestamp).ok_or_else(out_of_range)?;
        // PDF dates have no negative years; typst-pdf would silently drop one.
        if t.year < 0 {
            return Err(out_of_range());
        }
        let datetime = Datetime::from_ymd_hms(t.year, t.month, t.day, t.hour, t.minute, t.second)
            .ok_or_else(out_of_range)?;
        Ok(typst_pdf::Timestamp::new_utc(datetime))
    }

    /// A UTC calendar date and time of day.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub(super) struct CivilTime {
        pub year: i32,
        pub month: u8,
        pub day: u8,
        pub hour: u8,
        pub minute: u8,
        pub second: u8,
    }

    impl CivilTime {
        /// Converts Unix seconds to the proleptic Gregorian calendar (UTC),
        /// the date by [`crate::case::CaseDate::from_unix`]. Returns `None` if
        /// the year does not fit an `i32`.
        pub(super) fn from_unix(timestamp: i64) -> Option<Self> {
            let date = crate::case::CaseDate::from_unix(timestamp)?;
            let secs = timestamp.rem_euclid(86_400);
            Some(Self {
                year: date.year,
                month: u8::try_from(date.month).ok()?,
                day: u8::try_from(date.day).ok()?,
                hour: u8::try_from(secs / 3_600).ok()?,
                minute: u8::try_from(secs % 3_600 / 60).ok()?,
                second: u8::try_from(secs % 60).ok()?,
            })
        }
    }

    #[cfg(test)]
    mod tests {
        use super::CivilTime;

        fn civil(ts: i64) -> (i32, u8, u8, u8, u8, u8) {
            let t = CivilTime::from_unix(ts).expect("in range");
            (t.year, t.month, t.day, t.hour, t.minute, t.second)
        }

        #[test]
        fn civil_time_known_values() {
            assert_eq!(civil(0), (1970, 1, 1, 0, 0, 0));
            assert_eq!(civil(-1), (1969, 12, 31, 23, 59, 59));
            assert_eq!(civil(951_782_400), (2000, 2, 29, 0, 0, 0));
            assert_eq!(civil(1_709_251_199), (2024, 2, 29, 23, 59, 59));
            assert_eq!(civil(1_709_251_200), (2024, 3, 1, 0, 0, 0));
            assert_eq!(civil(253_402_300_799), (9999, 12, 31, 23, 59, 59));
        }

        #[test]
        fn civil_time_extremes_do_not_panic() {
            assert!(CivilTime::from_unix(i64::MAX).is_none());
            assert!(CivilTime::from_unix(i64::MIN).is_none());
        }
    }
}

/// The external engine: a `typst` program run as a child process.
mod external {
    use std::fs;
    use std::io;
    use std::path::{Path, PathBuf};
    use std::process::{Command, Stdio};
    use std::sync::atomic::{AtomicU64, Ordering};
    use std::time::{SystemTime, UNIX_EPOCH};

    use super::{Compiled, TypesetError};

    /// Runs `PROGRAM compile --root ROOT --creation-timestamp TS ROOT/MAIN
    /// OUT.pdf` with `SOURCE_DATE_EPOCH=TS`, and reads `OUT.pdf` back.
    pub(super) fn compile(
        program: &Path,
        root: &Path,
        main: &str,
        timestamp: i64,
    ) -> Result<Compiled, TypesetError> {
        let io_error = |what, path: &Path| {
            let program = program.to_path_buf();
            let path = path.to_path_buf();
            move |source| TypesetError::ExternalIo {
                program,
                what,
                path,
                source,
            }
        };
        let scratch = ScratchDir::create().map_err(io_error(
            "cannot create a temporary folder in",
            &std::env::temp_dir(),
        ))?;
        let output_path = scratch.path().join("output.pdf");
        let stamp = timestamp.to_string();

        let output = Command::new(program)
            .arg("compile")
            .arg("--root")
            .arg(root)
            // The flag sets the PDF creation date and `datetime.today()`;
            // the environment variable is the reproducible-builds convention
            // the CLI also honours (and the flag's default source).
            .arg("--creation-timestamp")
            .arg(&stamp)
            .arg(root.join(main))
            .arg(&output_path)
            .env("SOURCE_DATE_EPOCH", &stamp)
            .stdin(Stdio::null())
            .output()
            .map_err(|source| TypesetError::Spawn {
                program: program.to_path_buf(),
                source,
            })?;

        let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
        if !output.status.success() {
            return Err(TypesetError::ExternalFailed {
                program: program.to_path_buf(),
                main: main.to_string(),
                status: output.status.to_string(),
                stderr,
            });
        }
        let pdf = fs::read(&output_path).map_err(io_error(
            "exited successfully but its PDF cannot be read at",
            &output_path,
        ))?;
        let warnings = if stderr.trim().is_empty() {
            Vec::new()
        } else {
            vec![stderr]
        };
        Ok(Compiled { pdf, warnings })
    }

    /// A fresh, private folder under the system temp dir, removed on drop.
    ///
    /// The output goes here rather than into the root so a failed or
    /// concurrent build never leaves stray files in the report folder.
    struct ScratchDir(PathBuf);

    impl ScratchDir {
        fn create() -> io::Result<Self> {
            static COUNTER: AtomicU64 = AtomicU64::new(0);
            let nanos = SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos());
            let mut last_error = None;
            for _ in 0..16 {
                let n = COUNTER.fetch_add(1, Ordering::Relaxed);
                let name = format!("ejreport-typst-{}-{nanos}-{n}", std::process::id());
                let path = std::env::temp_dir().join(name);
                // `create_dir` fails if the path exists, so we never reuse
                // (or follow a symlink planted at) someone else's folder.
                match fs::create_dir(&path) {
                    Ok(()) => return Ok(Self(path)),
                    Err(err) if err.kind() == io::ErrorKind::AlreadyExists => {
                        last_error = Some(err);
                    }
                    Err(err) => return Err(err),
                }
            }
            Err(last_error.unwrap_or_else(|| io::Error::other("no unique name found")))
        }

        fn path(&self) -> &Path {
            &self.0
        }
    }

    impl Drop for ScratchDir {
        fn drop(&mut self) {
            // Best effort: a leftover temp folder is not worth failing for.
            let _ = fs::remove_dir_all(&self.0);
        }
    }
}
