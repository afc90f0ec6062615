//! `ejreport build CASE|DIR`: the report folder of one case, or of every case
//! file under a folder. Also the build flags `watch` and `verify` share.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use super::Failure;
use ejreport::error::{Classify, ErrorClass};
use ejreport::folder::batch::{self, Outcome};
use ejreport::folder::build::{BuildError, BuildOptions, Built, build};
use ejreport::report::Templates;
use ejreport::typeset::{Engine, PdfStandards};

#[derive(clap::Args)]
pub struct Args {
    /// The case file (YAML), a calibration file, or a folder: every `.yaml`
    /// and `.yml` file under it is built (hidden folders and `out/` skipped).
    input: PathBuf,
    #[command(flatten)]
    flags: BuildFlags,
    /// Cases built at once when building a folder [default: the number of cores].
    #[arg(short = 'j', long, value_name = "N")]
    jobs: Option<usize>,
}

/// How a report is built: where to, with which templates and which Typst.
#[derive(clap::Args)]
pub struct BuildFlags {
    /// Parent folder of the output; the report goes to OUTDIR/<case-stem>/.
    #[arg(
        short = 'o',
        long = "out",
        value_name = "OUTDIR",
        default_value = "out"
    )]
    pub out_dir: PathBuf,
    /// A folder of templates (report.typ.j2 and any parts to override).
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    /// Typeset with this external `typst` program instead of the embedded compiler.
    #[arg(long, value_name = "PATH", env = "TYPST")]
    pub typst: Option<PathBuf>,
    /// Stop after writing report.typ (no PDF).
    #[arg(long)]
    pub no_pdf: bool,
    /// The PDF standards the report meets: a-3b (archival, the default),
    /// a-3u, a-3a, a-4f, ua-1 (accessible), a PDF/A with ua-1 such as
    /// a-3b,ua-1, or none. Each allows the attached case and results.
    #[arg(long, value_name = "LIST", default_value = "a-3b", value_parser = parse_standards)]
    pub pdf_standard: PdfStandards,
}

fn parse_standards(text: &str) -> Result<PdfStandards, String> {
    PdfStandards::parse(text)
}

impl BuildFlags {
    /// The library's build options, with `SOURCE_DATE_EPOCH` from the
    /// environment and this process's command line for the manifest.
    pub fn options(&self) -> Result<BuildOptions, Failure> {
        let engine = match (self.no_pdf, &self.typst) {
            (true, _) => None,
            (false, Some(program)) => Some(Engine::External {
                program: program.clone(),
            }),
            (false, None) => Some(Engine::Embedded),
        };
        Ok(BuildOptions {
            out_dir: self.out_dir.clone(),
            templates: self
                .templates
                .clone()
                .map_or(Templates::Builtin, Templates::Dir),
            engine,
            pdf_standards: self.pdf_standard.clone(),
            source_date_epoch: source_date_epoch()?,
            command: std::env::args().collect(),
        })
    }
}

/// `SOURCE_DATE_EPOCH`, if set.
fn source_date_epoch() -> Result<Option<i64>, Failure> {
    match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(text) => Ok(Some(text.trim().parse::<i64>().map_err(|_| {
            Failure::bad_input(format!(
                "SOURCE_DATE_EPOCH must be whole seconds since 1970, found {text:?}"
            ))
        })?)),
        Err(_) => Ok(None),
    }
}

/// A build error as a command failure.
pub fn failure(e: BuildError) -> Failure {
    Failure::from(e)
}

/// The line printed for a finished build.
pub fn wrote(built: &Built) -> String {
    if built.pdf {
        format!(
            "wrote {} ({} files)",
            built.dir.join(ejreport::tool::files::REPORT_PDF).display(),
            built.files.len()
        )
    } else {
        format!(
            "wrote {} ({} files, no PDF)",
            built.dir.join(ejreport::tool::files::REPORT_TYP).display(),
            built.files.len()
        )
    }
}

pub fn run(args: Args) -> Result<(), Failure> {
    let options = args.flags.options()?;
    if args.input.is_dir() {
        return run_batch(&args.input, &options, args.jobs);
    }
    if args.jobs.is_some() {
        return Err(Failure::bad_input(
            "--jobs applies to building a folder; the input is a single file".to_string(),
        ));
    }
    let built = build(&args.input, &options).map_err(failure)?;
    for warning in &built.warnings {
        super::say!("warning: {warning}");
    }
    super::emit(&format!("{}\n", wrote(&built)))
}

/// Builds every case file under `dir`, reporting each as it finishes.
fn run_batch(dir: &Path, options: &BuildOptions, jobs: Option<usize>) -> Result<(), Failure> {
    let jobs = match jobs {
        Some(0) => return Err(Failure::bad_input("--jobs must be at least 1".to_string())),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, usize::from),
    };
    let plan = batch::discover(dir, &options.out_dir)?;
    if plan.is_empty() {
        return Err(Failure::bad_input(format!(
            "{} holds no case files (.yaml or .yml)",
            dir.display()
        )));
    }
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(plan.len() as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {elapsed} {msg}")
                .expect("the progress template is valid"),
        );
        // Redraw while the first (slowest) cases typeset, so the clock moves.
        bar.enable_steady_tick(std::time::Duration::from_millis(250));
        bar
    });
    let report = |line: String| match &bar {
        Some(bar) => {
            bar.suspend(|| println!("{line}"));
            bar.inc(1);
        }
        None => println!("{line}"),
    };
    // No more threads than cases: `--jobs 100000` on three files starts three.
    let jobs = jobs.min(plan.len());
    let outcomes = batch::build_all(&plan, options, jobs, |outcome| {
        report(match &outcome.result {
            Ok(built) => format!("{}: {}", outcome.case.display(), wrote(built)),
            Err(_) => format!("{}: FAILED", outcome.case.display()),
        })
    })
    .map_err(|e| Failure::other(e.to_string()))?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    summarise(&outcomes)
}

/// Prints every warning and failure in file order, then the counts.
fn summarise(outcomes: &[Outcome]) -> Result<(), Failure> {
    let mut failed = Vec::new();
    for outcome in outcomes {
        match &outcome.result {
            Ok(built) => {
                for warning in &built.warnings {
                    super::say!("warning: {warning}");
                }
            }
            Err(e) => {
                super::say!("error: {}: {e}\n", outcome.case.display());
                failed.push(outcome);
            }
        }
    }
    let built = outcomes.len() - failed.len();
    let summary = format!(
        "built {built} of {} case file{}; {} failed",
        outcomes.len(),
        if outcomes.len() == 1 { "" } else { "s" },
        failed.len()
    );
    if failed.is_empty() {
        return super::emit(&format!("{summary}\n"));
    }
    let names: Vec<String> = failed
        .iter()
        .map(|o| o.case.display().to_string())
        .collect();
    let message = format!("{summary}: {}", names.join(", "));
    // Bad input only (every failure a case or template error) exits 2, as one bad case does.
    if failed.iter().all(|o| {
        o.result
            .as_ref()
            .is_err_and(|e| e.class() == ErrorClass::BadInput)
    }) {
        Err(Failure::bad_input(message))
    } else {
        Err(Failure::other(message))
    }
}
