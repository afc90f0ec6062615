//! `ejreport check CASE`: validate only.

use std::path::PathBuf;

use super::{Failure, read_case};

#[derive(clap::Args)]
pub struct Args {
    /// The case file (YAML).
    case: PathBuf,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let case = read_case(&args.case)?;
    println!(
        "{}: ok ({} occupant{}, units {})",
        args.case.display(),
        case.occupants.len(),
        if case.occupants.len() == 1 { "" } else { "s" },
        case.units.name()
    );
    Ok(())
}
