//! `ejreport solve CASE`: every candidate, scenario and range, as a table, CSV or JSON.

use std::path::PathBuf;

use super::{Failure, read_case};
use ejreport::{analysis, export};

/// How scenarios are grouped, shown in `solve --help`.
pub const GROUPING_HELP: &str = "\
Scenarios: the predicted rest position rises and falls about once per
revolution of the release angle θ+φ, peaking for a forward, upward release. Each
revolution thus offers up to two ejections ending at the documented rest
position: on the rising flank before the peak (`+`, a later ejection lands
farther) and on the falling flank after it (`-`). `R2-` is the falling crossing
after the peak of the second revolution (revolutions counted from the one the
portal starts in, boundaries at θ+φ = 225° modulo 360°). Candidates with the
same name in different corners are the same ejection; a corner has at most one
candidate per scenario. Corners are the combinations of low (L) and high (H)
ends of drag factor, launch radius and slide friction (`-` for a single value).";

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum Format {
    Table,
    Csv,
    Json,
}

#[derive(clap::Args)]
pub struct Args {
    /// The case file (YAML).
    case: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let case = read_case(&args.case)?;
    let analysis = analysis::analyse(&case);
    let text = match args.format {
        Format::Table => export::solve::to_table(&analysis),
        Format::Csv => export::solve::to_csv(&analysis)
            .map_err(|e| Failure::other(format!("writing CSV: {e}")))?,
        Format::Json => export::solve::to_json(&analysis),
    };
    super::emit(&text)?;
    Ok(())
}
