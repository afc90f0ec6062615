//! The run's inputs are never written over or read through a link: a
//! history reached through a linked folder is refused, and an output path
//! that is the case file or its history is refused before anything runs.

use std::fs;
use std::path::Path;

use crate::common::{ejreport_in, repo, text};

/// A work folder with the history case and its CSV, as shipped.
fn history_work() -> tempfile::TempDir {
    let work = tempfile::tempdir().unwrap();
    fs::create_dir_all(work.path().join("histories")).unwrap();
    fs::copy(repo("cases/history.yaml"), work.path().join("history.yaml")).unwrap();
    fs::copy(
        repo("cases/histories/expedition-video.csv"),
        work.path().join("histories/expedition-video.csv"),
    )
    .unwrap();
    work
}

fn run(dir: &Path, args: &[&str]) -> (Option<i32>, String) {
    let out = ejreport_in(dir, args);
    (out.status.code(), text(&out.stderr))
}

/// Writes `name`, the history case with its history at `history`, and
/// checks that `check` refuses it (exit 2) saying `says`.
#[cfg(unix)]
fn refused_with_history(dir: &Path, name: &str, history: &str, says: &str) {
    let case = fs::read_to_string(dir.join("history.yaml")).unwrap();
    assert!(case.contains("histories/expedition-video.csv"));
    fs::write(
        dir.join(name),
        case.replace("histories/expedition-video.csv", history),
    )
    .unwrap();
    let (code, stderr) = run(dir, &["check", name]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains(says), "{stderr}");
}

#[cfg(unix)]
#[test]
fn a_history_through_a_linked_folder_is_refused() {
    let work = history_work();
    let outside = tempfile::tempdir().unwrap();
    fs::copy(
        repo("cases/histories/expedition-video.csv"),
        outside.path().join("secret.csv"),
    )
    .unwrap();
    std::os::unix::fs::symlink(outside.path(), work.path().join("linkdir")).unwrap();
    refused_with_history(
        work.path(),
        "linked.yaml",
        "linkdir/secret.csv",
        "goes through the symbolic link `linkdir`",
    );
    let (code, _) = run(work.path(), &["build", "--no-pdf", "linked.yaml"]);
    assert_eq!(code, Some(2));
    assert!(
        !work.path().join("out/linked").exists(),
        "nothing was built"
    );
    // The file itself a link: refused as before.
    std::os::unix::fs::symlink(
        outside.path().join("secret.csv"),
        work.path().join("histories/linked.csv"),
    )
    .unwrap();
    refused_with_history(
        work.path(),
        "file-link.yaml",
        "histories/linked.csv",
        "symbolic link `histories/linked.csv`",
    );
}

#[test]
fn samples_are_not_written_over_the_case_or_its_history() {
    let work = history_work();
    let before = fs::read(work.path().join("history.yaml")).unwrap();
    let history = fs::read(work.path().join("histories/expedition-video.csv")).unwrap();
    for target in [
        "history.yaml",
        "./histories/../history.yaml",
        "histories/expedition-video.csv",
    ] {
        let (code, stderr) = run(
            work.path(),
            &["uncertainty", "history.yaml", "--samples", target],
        );
        assert_eq!(code, Some(2), "{target}: {stderr}");
        assert!(stderr.contains("is an input of this run"), "{stderr}");
    }
    assert_eq!(fs::read(work.path().join("history.yaml")).unwrap(), before);
    assert_eq!(
        fs::read(work.path().join("histories/expedition-video.csv")).unwrap(),
        history
    );
}

#[test]
fn a_package_is_not_written_over_the_case_it_names() {
    let work = tempfile::tempdir().unwrap();
    fs::copy(repo("cases/smith.yaml"), work.path().join("smith.yaml")).unwrap();
    let before = fs::read(work.path().join("smith.yaml")).unwrap();
    let (code, stderr) = run(work.path(), &["build", "--no-pdf", "smith.yaml"]);
    assert_eq!(code, Some(0), "{stderr}");
    let (code, stderr) = run(work.path(), &["package", "smith.yaml", "-o", "smith.yaml"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("is an input of this run"), "{stderr}");
    assert_eq!(fs::read(work.path().join("smith.yaml")).unwrap(), before);
    let (code, stderr) = run(
        work.path(),
        &["package", "smith.yaml", "-o", "out/smith/manifest.json"],
    );
    assert_eq!(code, Some(2), "{stderr}");
    // A fresh path is fine.
    let (code, stderr) = run(work.path(), &["package", "smith.yaml", "-o", "smith.zip"]);
    assert_eq!(code, Some(0), "{stderr}");
}

#[cfg(unix)]
#[test]
fn an_error_to_a_closed_stderr_exits_with_its_code_not_a_panic() {
    // `2>&-` closes standard error: the message cannot be written, and the
    // exit code is still the error's (2, a bad input), not a panic's 101.
    let work = tempfile::tempdir().unwrap();
    fs::write(work.path().join("bad.yaml"), "title: [\n").unwrap();
    let status = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "'{}' check bad.yaml 2>&-",
            env!("CARGO_BIN_EXE_ejreport")
        ))
        .current_dir(work.path())
        .status()
        .unwrap();
    assert_eq!(status.code(), Some(2));
}
