//! `ejreport calibrate FILE`: sliding friction and launch radius from measured
//! trajectories (eqs. 22 to 25), as a table, CSV or JSON.

use std::path::PathBuf;

use super::Failure;
use super::solve::Format;
use ejreport::{calibrate, export};

#[derive(clap::Args)]
pub struct Args {
    /// The calibration file (YAML, a top-level `calibration:` list).
    file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

/// Prints the results; fails with exit code 2 when the file is invalid or
/// some occupant's values could not be computed (the output still shows the
/// others, and the diagnostics say why).
pub fn run(args: Args) -> Result<(), Failure> {
    let name = args.file.display().to_string();
    let text = ejreport::folder::input::read_input(&args.file, "calibration file")?;
    let calibration = calibrate::parse(&text, &name)?;
    let results = calibrate::calibrate(&calibration);
    let out = match args.format {
        Format::Table => export::calibration::to_table(&results),
        Format::Csv => export::calibration::to_csv(&results)
            .map_err(|e| Failure::other(format!("writing CSV: {e}")))?,
        Format::Json => export::calibration::to_json(&results),
    };
    super::emit(&out)?;
    let errors = results.error_messages(&name);
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Failure::bad_input(errors.join("\nerror: ")))
    }
}
