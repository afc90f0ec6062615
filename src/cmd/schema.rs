//! `ejreport schema`: print the JSON Schema of the case file, generated from
//! the types the case reader uses, for editors and validators.

use super::{Failure, emit};
use ejreport::case::case_file_schema;

#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> Result<(), Failure> {
    emit(&case_file_schema())
}
