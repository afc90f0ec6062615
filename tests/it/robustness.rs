//! Robustness (issue 14): a build never deletes what ejreport did not make.
//! A build replaces its whole output folder, so it replaces `OUT/<stem>`
//! only when that is absent or an ejreport build folder, and refuses
//! (exit 2, naming the folder) before touching anything otherwise.

use std::fs;
use std::path::Path;

use crate::common::{ejreport_in, repo, text};

/// A work folder with the Smith case in `cases/`.
fn work() -> tempfile::TempDir {
    let work = tempfile::tempdir().unwrap();
    fs::create_dir_all(work.path().join("cases")).unwrap();
    fs::copy(
        repo("cases/smith.yaml"),
        work.path().join("cases/smith.yaml"),
    )
    .unwrap();
    work
}

fn build(dir: &Path, args: &[&str]) -> (Option<i32>, String) {
    let mut all = vec!["build", "--no-pdf"];
    all.extend_from_slice(args);
    let run = ejreport_in(dir, &all);
    (run.status.code(), text(&run.stderr))
}

#[test]
fn a_folder_of_photos_at_the_output_path_is_left_alone() {
    let work = work();
    let photos = work.path().join("out/smith");
    fs::create_dir_all(&photos).unwrap();
    fs::write(photos.join("scene-01.jpg"), b"JPEG").unwrap();
    let (code, stderr) = build(work.path(), &["cases/smith.yaml"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("out/smith") && stderr.contains("not an ejreport build folder"),
        "{stderr}"
    );
    assert_eq!(fs::read(photos.join("scene-01.jpg")).unwrap(), b"JPEG");
    assert_eq!(fs::read_dir(&photos).unwrap().count(), 1, "nothing added");
    // No staging folder is left beside it either.
    let left: Vec<String> = fs::read_dir(work.path().join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(left, ["smith"]);
}

#[test]
fn a_plain_file_or_a_link_at_the_output_path_is_left_alone() {
    let work = work();
    fs::create_dir_all(work.path().join("out")).unwrap();
    fs::write(work.path().join("out/smith"), b"notes").unwrap();
    let (code, stderr) = build(work.path(), &["cases/smith.yaml"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("is a file"), "{stderr}");
    assert_eq!(fs::read(work.path().join("out/smith")).unwrap(), b"notes");

    #[cfg(unix)]
    {
        let elsewhere = work.path().join("elsewhere");
        fs::create_dir_all(&elsewhere).unwrap();
        fs::write(elsewhere.join("keep.txt"), b"keep").unwrap();
        fs::remove_file(work.path().join("out/smith")).unwrap();
        std::os::unix::fs::symlink(&elsewhere, work.path().join("out/smith")).unwrap();
        let (code, stderr) = build(work.path(), &["cases/smith.yaml"]);
        assert_eq!(code, Some(2), "{stderr}");
        assert!(stderr.contains("symbolic link"), "{stderr}");
        assert_eq!(fs::read(elsewhere.join("keep.txt")).unwrap(), b"keep");
    }
}

#[test]
fn the_cases_own_folder_is_never_the_output() {
    // cases/smith.yaml built with -o .. of its folder: OUT/<stem> would be
    // a folder holding the case file itself.
    let work = tempfile::tempdir().unwrap();
    let own = work.path().join("smith");
    fs::create_dir_all(&own).unwrap();
    fs::copy(repo("cases/smith.yaml"), own.join("smith.yaml")).unwrap();
    let (code, stderr) = build(work.path(), &["smith/smith.yaml", "-o", "."]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(own.join("smith.yaml").is_file(), "the case file survives");
}

#[test]
fn an_earlier_build_folder_is_replaced() {
    let work = work();
    let (code, stderr) = build(work.path(), &["cases/smith.yaml"]);
    assert_eq!(code, Some(0), "{stderr}");
    fs::write(work.path().join("out/smith/stale.txt"), b"old").unwrap();
    let (code, stderr) = build(work.path(), &["cases/smith.yaml"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(!work.path().join("out/smith/stale.txt").exists());
    assert!(work.path().join("out/smith/manifest.json").is_file());
}

#[test]
fn a_batch_refuses_outputs_nested_in_each_other_before_building() {
    let work = work();
    fs::create_dir_all(work.path().join("cases/smith")).unwrap();
    fs::copy(
        repo("cases/evidence-curve.yaml"),
        work.path().join("cases/smith/curve.yaml"),
    )
    .unwrap();
    let (code, stderr) = build(work.path(), &["cases"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("smith.yaml") && stderr.contains("curve.yaml") && stderr.contains("inside"),
        "{stderr}"
    );
    assert!(!work.path().join("out").exists(), "nothing was built");
}
