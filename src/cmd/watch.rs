//! `ejreport watch CASE`: the drafting loop. Builds the report, then
//! rebuilds it on every save of the case file or of the template folder. A
//! broken edit prints its error and leaves the last good output in place
//! (builds are atomic).

use std::path::PathBuf;
use std::time::Duration;

use super::Failure;
use super::build::{BuildFlags, failure, wrote};
use ejreport::folder::build::{BuildOptions, build};
use ejreport::folder::watch::{Control, Event, Targets, Watch, WatchError};

#[derive(clap::Args)]
pub struct Args {
    /// The case file (YAML) or calibration file to rebuild on every save.
    case: PathBuf,
    #[command(flatten)]
    flags: BuildFlags,
    /// Wait this long after the last change before rebuilding.
    #[arg(long, value_name = "MS", default_value_t = 300)]
    debounce: u64,
}

pub fn run(args: Args) -> Result<(), Failure> {
    let options = args.flags.options()?;
    let targets = Targets::new(&args.case, args.flags.templates.as_deref())
        .map_err(watch_failure)?
        .ignoring(&options.out_dir);
    // Watching starts before the first build, so a save during it is not missed.
    let watch =
        Watch::start(targets, Duration::from_millis(args.debounce)).map_err(watch_failure)?;
    rebuild(&args, &options)?;
    let watched = match &args.flags.templates {
        Some(dir) => format!("{} (and {})", args.case.display(), dir.display()),
        None => args.case.display().to_string(),
    };
    eprintln!("watching {watched} for changes; Ctrl-C to stop");
    let mut result = Ok(());
    watch
        .run(|event| match event {
            Event::Changed(_) => {
                result =
                    super::emit("changed: rebuilding\n").and_then(|()| rebuild(&args, &options));
                if result.is_ok() {
                    Control::Continue
                } else {
                    Control::Stop
                }
            }
            Event::Trouble(message) => {
                eprintln!("warning: watching: {message}");
                Control::Continue
            }
        })
        .map_err(watch_failure)?;
    result
}

/// Builds once and prints the outcome. A failed build is printed, not
/// returned: only failing to print ends the loop.
fn rebuild(args: &Args, options: &BuildOptions) -> Result<(), Failure> {
    match build(&args.case, options) {
        Ok(built) => {
            for warning in &built.warnings {
                eprintln!("warning: {warning}");
            }
            super::emit(&format!("{}\n", wrote(&built)))
        }
        Err(e) => {
            eprintln!("{}", failure(e));
            Ok(())
        }
    }
}

fn watch_failure(e: WatchError) -> Failure {
    Failure::from(e)
}
