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
    let mut attachments = attachments_of(&args.case, &[]);
    let mut first = true;
    // A save that changes which files the case refers to restarts the
    // watch with them.
    loop {
        let targets = Targets::new(&args.case, args.flags.templates.as_deref())
            .map_err(watch_failure)?
            .ignoring(&options.out_dir)
            .with_attachments(&attachments);
        // Watching starts before the build, so a save during it is not missed.
        let watch =
            Watch::start(targets, Duration::from_millis(args.debounce)).map_err(watch_failure)?;
        if first {
            rebuild(&args, &options)?;
            let mut watched = args.case.display().to_string();
            if let Some(dir) = &args.flags.templates {
                watched.push_str(&format!(" (and {})", dir.display()));
            }
            super::say!("watching {watched} for changes; Ctrl-C to stop");
            first = false;
        }
        let mut result = Ok(());
        let mut restart = false;
        watch
            .run(|event| match event {
                Event::Changed(_) => {
                    result = super::emit("changed: rebuilding\n")
                        .and_then(|()| rebuild(&args, &options));
                    let now = attachments_of(&args.case, &attachments);
                    if now != attachments {
                        attachments = now;
                        restart = true;
                    }
                    if result.is_ok() && !restart {
                        Control::Continue
                    } else {
                        Control::Stop
                    }
                }
                Event::Trouble(message) => {
                    super::say!("warning: watching: {message}");
                    Control::Continue
                }
            })
            .map_err(watch_failure)?;
        if !restart || result.is_err() {
            return result;
        }
    }
}

/// The files the case at `case` refers to (its measured history), read off
/// its YAML without checking it (a history with a bad cell is still the one
/// to watch), or `previous` when it is not readable YAML now.
fn attachments_of(case: &std::path::Path, previous: &[PathBuf]) -> Vec<PathBuf> {
    let Ok(text) = ejreport::folder::input::read_input(case, "case file") else {
        return previous.to_vec();
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    // The same bounds as the case reader's, before any parser recurses.
    if ejreport::case::limits::check(text).is_err() {
        return previous.to_vec();
    }
    let Ok(raw) = ejreport::case::deserialize_document::<ejreport::case::raw::CaseFile>(
        text,
        &case.display().to_string(),
    ) else {
        return previous.to_vec();
    };
    let dir = case.parent().unwrap_or(std::path::Path::new(""));
    raw.vehicle
        .history
        .iter()
        .filter(|file| ejreport::case::check_relative(file.trim()).is_ok())
        .map(|file| dir.join(file.trim()))
        .collect()
}

/// Builds once and prints the outcome. A failed build is printed, not
/// returned: only failing to print ends the loop.
fn rebuild(args: &Args, options: &BuildOptions) -> Result<(), Failure> {
    match build(&args.case, options) {
        Ok(built) => {
            for warning in &built.warnings {
                super::say!("warning: {warning}");
            }
            super::emit(&format!("{}\n", wrote(&built)))
        }
        Err(e) => {
            super::say!("{}", failure(e));
            Ok(())
        }
    }
}

fn watch_failure(e: WatchError) -> Failure {
    Failure::from(e)
}
