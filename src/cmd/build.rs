//! `ejreport build CASE`: the report folder of one case.

use std::path::PathBuf;

use super::Failure;
use ejreport::build::{BuildOptions, build};
use ejreport::report::Templates;
use ejreport::typeset::Engine;

#[derive(clap::Args)]
pub struct Args {
    /// The case file (YAML), or a calibration file for its calibration report.
    case: PathBuf,
    /// Parent folder of the output; the report goes to OUTDIR/<case-stem>/.
    #[arg(
        short = 'o',
        long = "out",
        value_name = "OUTDIR",
        default_value = "out"
    )]
    out_dir: PathBuf,
    /// A folder of templates (report.typ.j2 and any parts to override).
    #[arg(long, value_name = "DIR")]
    templates: Option<PathBuf>,
    /// Typeset with this external `typst` program instead of the embedded compiler.
    #[arg(long, value_name = "PATH", env = "TYPST")]
    typst: Option<PathBuf>,
    /// Stop after writing report.typ (no PDF).
    #[arg(long)]
    no_pdf: bool,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let engine = match (args.no_pdf, args.typst) {
        (true, _) => None,
        (false, Some(program)) => Some(Engine::External { program }),
        (false, None) => Some(Engine::Embedded),
    };
    let source_date_epoch = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(text) => Some(text.trim().parse::<i64>().map_err(|_| {
            Failure::BadInput(format!(
                "SOURCE_DATE_EPOCH must be whole seconds since 1970, found {text:?}"
            ))
        })?),
        Err(_) => None,
    };
    let options = BuildOptions {
        out_dir: args.out_dir,
        templates: args.templates.map_or(Templates::Builtin, Templates::Dir),
        engine,
        source_date_epoch,
    };
    match build(&args.case, &options) {
        Ok(built) => {
            for warning in &built.warnings {
                eprintln!("warning: {warning}");
            }
            let pdf = built.dir.join("report.pdf");
            if built.pdf {
                println!("wrote {} ({} files)", pdf.display(), built.files.len());
            } else {
                println!(
                    "wrote {} ({} files, no PDF)",
                    built.dir.join("report.typ").display(),
                    built.files.len()
                );
            }
            Ok(())
        }
        Err(e) if e.is_bad_input() => Err(Failure::BadInput(e.to_string())),
        Err(e) => Err(Failure::Other(e.to_string())),
    }
}
