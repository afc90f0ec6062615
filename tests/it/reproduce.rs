//! Reproduction packages: the manifest and RO-Crate of a build folder,
//! `package` (deterministic zips) and `verify` (rebuild and compare), each
//! kind of tampering it must catch, and batch builds of a folder.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common::{ejreport_in as ejreport, options, repo, text};
use ejreport::folder::build::build;
use ejreport::folder::manifest::{self, Departure};
use ejreport::folder::package::{self, PackageError};
use ejreport::folder::verify::{self, Difference, Verdict, VerifyError};
use ejreport::report::Templates;
use ejreport::typeset::Engine;
use serde_json::Value;
use sha2::Digest;

/// Builds `cases/NAME.yaml` (with its PDF) into `out/` and returns the folder.
fn built(out: &Path, name: &str) -> PathBuf {
    build(
        &repo(&format!("cases/{name}.yaml")),
        &options(out, Some(Engine::Embedded)),
    )
    .expect("builds")
    .dir
}

/// A copy of a build folder, to tamper with.
fn copy_dir(from: &Path, to: &Path) -> PathBuf {
    for entry in walkdir::WalkDir::new(from) {
        let entry = entry.unwrap();
        let target = to.join(entry.path().strip_prefix(from).unwrap());
        if entry.file_type().is_dir() {
            fs::create_dir_all(&target).unwrap();
        } else {
            fs::copy(entry.path(), &target).unwrap();
        }
    }
    to.to_path_buf()
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&fs::read_to_string(path).unwrap()).unwrap()
}

fn write_json(path: &Path, value: &Value) {
    fs::write(path, serde_json::to_string_pretty(value).unwrap()).unwrap();
}

/// Every file of a folder as a `/` path, sorted.
fn files_of(dir: &Path) -> Vec<String> {
    crate::common::snapshot_dir(dir)
        .into_iter()
        .map(|(p, _)| p.to_string_lossy().replace('\\', "/"))
        .collect()
}

fn sha256_hex(bytes: &[u8]) -> String {
    format!("{:x}", sha2::Sha256::digest(bytes))
}

/// Sets the manifest's record of `file` to the file's current size and hash,
/// as someone covering an edit would.
fn rewrite_record(dir: &Path, file: &str) {
    let path = dir.join("manifest.json");
    let mut m = read_json(&path);
    let bytes = fs::read(dir.join(file)).unwrap();
    for record in m["outputs"].as_array_mut().unwrap() {
        if record["path"] == file {
            record["size"] = Value::from(bytes.len());
            record["sha256"] = Value::from(sha256_hex(&bytes));
        }
    }
    write_json(&path, &m);
}

fn verified(dir: &Path) -> verify::Verification {
    verify::verify(dir, &Engine::Embedded).expect("verification runs")
}

#[test]
fn the_manifest_lists_every_file_with_its_size_and_sha256() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let m = read_json(&dir.join("manifest.json"));
    assert_eq!(m["tool"]["name"], "ejreport");
    assert_eq!(m["tool"]["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(m["engine"]["kind"], "embedded");
    assert!(
        m["engine"]["version"]
            .as_str()
            .unwrap()
            .contains("typst 0."),
        "{}",
        m["engine"]
    );
    assert_eq!(m["command"], serde_json::json!(["ejreport-test"]));
    assert_eq!(m["kind"], "case");
    assert_eq!(m["input"]["path"], "smith.yaml");
    assert_eq!(m["templates"], serde_json::json!([]));
    let mut listed: Vec<String> = std::iter::once(&m["input"])
        .chain(m["outputs"].as_array().unwrap())
        .map(|r| {
            let path = r["path"].as_str().unwrap();
            let bytes = fs::read(dir.join(path)).unwrap();
            assert_eq!(r["size"], bytes.len(), "{path}");
            assert_eq!(r["sha256"], sha256_hex(&bytes), "{path}");
            path.to_string()
        })
        .collect();
    listed.push("manifest.json".to_string());
    listed.sort();
    assert_eq!(listed, files_of(&dir));
    assert!(listed.contains(&"report.pdf".to_string()));
    assert!(listed.contains(&"ro-crate-metadata.json".to_string()));
}

#[test]
fn the_report_names_the_sha256_of_its_case_file() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let expected = sha256_hex(&fs::read(repo("cases/smith.yaml")).unwrap());
    let m = read_json(&dir.join("manifest.json"));
    assert_eq!(m["input"]["sha256"], expected);
    let text = crate::common::pdf_text_raw(&fs::read(dir.join("report.pdf")).unwrap());
    let squeezed: String = text.split_whitespace().collect();
    assert!(
        squeezed.contains(&format!("SHA-256{expected}")),
        "the first page states the case file's hash"
    );
}

#[test]
fn the_ro_crate_names_the_case_as_input_the_report_as_result_and_the_tool() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let crate_json = read_json(&dir.join("ro-crate-metadata.json"));
    assert_eq!(
        crate_json["@context"],
        "https://w3id.org/ro/crate/1.1/context"
    );
    let graph = crate_json["@graph"].as_array().unwrap();
    let entity = |id: &str| {
        graph
            .iter()
            .find(|e| e["@id"] == id)
            .unwrap_or_else(|| panic!("no entity {id}"))
    };
    let descriptor = entity("ro-crate-metadata.json");
    assert_eq!(
        descriptor["conformsTo"]["@id"],
        "https://w3id.org/ro/crate/1.1"
    );
    assert_eq!(descriptor["about"]["@id"], "./");
    let root = entity("./");
    assert_eq!(root["@type"], "Dataset");
    assert_eq!(
        root["name"],
        "Smith v. Doe – 2019 SUV rollover, County Road 12"
    );
    assert_eq!(root["datePublished"], "2026-03-02");
    let ids = |v: &Value| -> Vec<String> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|e| e["@id"].as_str().unwrap().to_string())
            .collect()
    };
    let mut parts = ids(&root["hasPart"]);
    parts.push("ro-crate-metadata.json".to_string());
    parts.sort();
    assert_eq!(parts, files_of(&dir), "hasPart covers the folder");
    for part in &parts {
        let expected = if part == "ro-crate-metadata.json" {
            "CreativeWork"
        } else {
            "File"
        };
        assert_eq!(entity(part)["@type"], expected, "{part}");
    }
    let action = entity(root["mentions"]["@id"].as_str().unwrap());
    assert_eq!(action["@type"], "CreateAction");
    assert_eq!(ids(&action["object"]), vec!["smith.yaml"]);
    let results = ids(&action["result"]);
    for output in ["report.pdf", "report.typ", "candidates.csv", "results.json"] {
        assert!(results.contains(&output.to_string()), "{output} in result");
    }
    let tool = entity(action["instrument"]["@id"].as_str().unwrap());
    assert_eq!(tool["@type"], "SoftwareApplication");
    assert_eq!(tool["version"], env!("CARGO_PKG_VERSION"));
}

#[test]
fn verify_reproduces_a_fresh_build_and_its_zip() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "expedition-dolly");
    let v = verified(&dir);
    assert_eq!(v.verdict(), Verdict::Reproduced, "{}", v.summary());
    let listed = files_of(&dir).len() - 1; // all but the manifest
    assert_eq!(v.identical(), listed);
    assert_eq!(
        v.summary(),
        format!("reproduced: {listed} files identical\n")
    );
    let zip = out.path().join("dolly.zip");
    package::package(&dir, &zip).unwrap();
    let v = verify::verify(&zip, &Engine::Embedded).unwrap();
    assert_eq!(v.verdict(), Verdict::Reproduced, "{}", v.summary());
    assert_eq!(v.identical(), listed);
}

#[test]
fn verify_catches_a_changed_number_in_the_csv() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let csv = dir.join("candidates.csv");
    let text = fs::read_to_string(&csv).unwrap();
    // One digit of the first candidate's ejection time.
    let row = text.lines().nth(1).unwrap();
    let edited_row = row.replacen("0.9", "0.8", 1);
    assert_ne!(row, edited_row, "the row has a digit to change: {row}");
    fs::write(&csv, text.replacen(row, &edited_row, 1)).unwrap();
    let v = verified(&dir);
    assert_eq!(v.verdict(), Verdict::Failed);
    assert_eq!(
        v.departures,
        vec![Departure::Edited("candidates.csv".to_string())]
    );
    assert!(v.differences.is_empty(), "the rebuild matches the manifest");
    let summary = v.summary();
    assert!(summary.contains("edited: candidates.csv"), "{summary}");
    assert!(summary.contains("NOT reproduced"), "{summary}");
}

#[test]
fn verify_catches_a_changed_byte_in_the_pdf_a_missing_and_an_added_file() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let mut pdf = fs::read(dir.join("report.pdf")).unwrap();
    let middle = pdf.len() / 2;
    pdf[middle] ^= 0x01;
    fs::write(dir.join("report.pdf"), pdf).unwrap();
    fs::remove_file(dir.join("figures/vehicle-speed.svg")).unwrap();
    fs::write(dir.join("notes.txt"), "added later").unwrap();
    let v = verified(&dir);
    assert_eq!(v.verdict(), Verdict::Failed);
    assert_eq!(
        v.departures,
        vec![
            // In the manifest's (sorted) order, then the unlisted files.
            Departure::Missing("figures/vehicle-speed.svg".to_string()),
            Departure::Edited("report.pdf".to_string()),
            Departure::Unlisted("notes.txt".to_string()),
        ]
    );
    let summary = v.summary();
    for needle in [
        "edited: report.pdf",
        "missing: figures/vehicle-speed.svg",
        "unlisted: notes.txt",
        "NOT reproduced: 3 problems",
    ] {
        assert!(summary.contains(needle), "{needle} in {summary}");
    }
}

#[test]
fn verify_catches_an_edit_covered_by_a_rewritten_manifest() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let json = dir.join("results.json");
    let text = fs::read_to_string(&json).unwrap();
    fs::write(&json, text.replacen("\"driver\"", "\"Driver\"", 1)).unwrap();
    rewrite_record(&dir, "results.json");
    let v = verified(&dir);
    assert!(v.departures.is_empty(), "the folder matches its manifest");
    assert_eq!(
        v.differences,
        vec![Difference::Differs("results.json".to_string())]
    );
    assert_eq!(v.verdict(), Verdict::Failed);
    assert!(v.summary().contains("differs: results.json"));
}

#[test]
fn verify_does_not_rebuild_from_an_edited_case() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let case = dir.join("smith.yaml");
    let text = fs::read_to_string(&case).unwrap();
    fs::write(&case, text.replace("rolls: 3", "rolls: 4")).unwrap();
    let v = verified(&dir);
    assert_eq!(v.verdict(), Verdict::Failed);
    assert_eq!(
        v.departures,
        vec![Departure::Edited("smith.yaml".to_string())]
    );
    assert!(
        v.rebuild_error
            .as_deref()
            .is_some_and(|e| e.contains("smith.yaml is not the one the manifest records")),
        "{:?}",
        v.rebuild_error
    );
    assert!(v.differences.is_empty());
}

#[test]
fn a_pdf_only_difference_is_its_own_verdict_on_another_platform() {
    let out = tempfile::tempdir().unwrap();
    let good = built(out.path(), "smith");
    // A PDF that another platform's Typst could have made: other bytes, recorded in the manifest.
    let tamper = |dir: &Path, platform: &str| {
        let mut pdf = fs::read(dir.join("report.pdf")).unwrap();
        let middle = pdf.len() / 2;
        pdf[middle] ^= 0x01;
        fs::write(dir.join("report.pdf"), pdf).unwrap();
        rewrite_record(dir, "report.pdf");
        let path = dir.join("manifest.json");
        let mut m = read_json(&path);
        m["platform"] = Value::from(platform);
        write_json(&path, &m);
    };
    let elsewhere = copy_dir(&good, &out.path().join("elsewhere"));
    tamper(&elsewhere, "macos-aarch64");
    let v = verified(&elsewhere);
    assert_eq!(v.verdict(), Verdict::PdfOnly, "{}", v.summary());
    assert_eq!(v.verdict().exit_code(), 3);
    let summary = v.summary();
    assert!(
        summary.contains("built on macos-aarch64, rebuilt on "),
        "{summary}"
    );
    assert!(
        summary.contains("data reproduced, PDF not: 12 files identical; only report.pdf differs"),
        "{summary}"
    );
    // On the same platform and engine the PDF must match: a plain failure, said so.
    let here = copy_dir(&good, &out.path().join("here"));
    tamper(&here, &manifest::platform());
    let v = verified(&here);
    assert_eq!(v.verdict(), Verdict::Failed);
    assert!(
        v.summary()
            .contains("the data files are identical but report.pdf differs on the same platform"),
        "{}",
        v.summary()
    );
}

#[test]
fn a_package_from_another_version_says_so() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "evidence-glazing");
    let path = dir.join("manifest.json");
    let mut m = read_json(&path);
    m["tool"]["version"] = Value::from("0.0.1");
    write_json(&path, &m);
    let v = verified(&dir);
    let summary = v.summary();
    assert!(
        summary.contains(&format!(
            "this package was made by ejreport 0.0.1 and is verified by ejreport {}",
            env!("CARGO_PKG_VERSION")
        )),
        "{summary}"
    );
    assert!(
        summary.contains("Verify it with ejreport 0.0.1."),
        "{summary}"
    );
    assert_eq!(
        v.verdict(),
        Verdict::Reproduced,
        "the files themselves match"
    );
}

#[test]
fn unreadable_manifests_and_unsafe_zips_are_refused() {
    let out = tempfile::tempdir().unwrap();
    // Not a build folder.
    let err = verify::verify(&repo("cases"), &Engine::Embedded).unwrap_err();
    assert!(err.to_string().contains("has no manifest.json"), "{err}");
    // A newer manifest format.
    let dir = built(out.path(), "evidence-curve");
    let path = dir.join("manifest.json");
    let mut m = read_json(&path);
    m["format_version"] = Value::from(99);
    write_json(&path, &m);
    let err = verify::verify(&dir, &Engine::Embedded).unwrap_err();
    assert!(
        err.to_string().contains("manifest format 99 is newer"),
        "{err}"
    );
    // A path leaving the folder.
    m["format_version"] = Value::from(1);
    m["outputs"][0]["path"] = Value::from("../../etc/passwd");
    write_json(&path, &m);
    let err = verify::verify(&dir, &Engine::Embedded).unwrap_err();
    assert!(err.to_string().contains("leaves the folder"), "{err}");
    // A zip entry leaving the folder.
    let zip_path = out.path().join("evil.zip");
    let mut writer = zip::ZipWriter::new(fs::File::create(&zip_path).unwrap());
    writer
        .start_file("../evil.txt", zip::write::SimpleFileOptions::default())
        .unwrap();
    std::io::Write::write_all(&mut writer, b"x").unwrap();
    writer.finish().unwrap();
    match verify::verify(&zip_path, &Engine::Embedded) {
        Err(VerifyError::Package(PackageError::UnsafeEntry { name, .. })) => {
            assert_eq!(name, "../evil.txt")
        }
        other => panic!("expected an unsafe entry, got {other:?}"),
    }
    assert!(!out.path().join("evil.txt").exists());
    // Not a zip at all.
    let err = verify::verify(&repo("cases/smith.yaml"), &Engine::Embedded).unwrap_err();
    assert!(err.to_string().contains("not a readable zip"), "{err}");
}

#[test]
fn packages_are_byte_identical_across_runs_and_builds() {
    let out = tempfile::tempdir().unwrap();
    let first = built(&out.path().join("a"), "smith");
    let second = built(&out.path().join("b"), "smith");
    let zips: Vec<Vec<u8>> = [(&first, "1.zip"), (&first, "2.zip"), (&second, "3.zip")]
        .iter()
        .map(|(dir, name)| {
            let zip = out.path().join(name);
            let packaged = package::package(dir, &zip).unwrap();
            assert_eq!(packaged.files, files_of(dir).len());
            fs::read(zip).unwrap()
        })
        .collect();
    assert!(zips[0] == zips[1], "same folder twice");
    assert!(zips[0] == zips[2], "two builds of the same case");
    // Sorted entries under one folder, all dated 1980-01-01 00:00.
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(&zips[0])).unwrap();
    let mut names = Vec::new();
    for i in 0..archive.len() {
        let entry = archive.by_index(i).unwrap();
        let t = entry.last_modified().unwrap();
        assert_eq!(
            (
                t.year(),
                t.month(),
                t.day(),
                t.hour(),
                t.minute(),
                t.second()
            ),
            (1980, 1, 1, 0, 0, 0)
        );
        names.push(entry.name().unwrap().into_owned());
    }
    let expected: Vec<String> = files_of(&first)
        .into_iter()
        .map(|f| format!("smith/{f}"))
        .collect();
    assert_eq!(names, expected);
}

#[test]
fn package_refuses_a_tampered_folder_and_a_stale_or_unbuilt_case() {
    let out = tempfile::tempdir().unwrap();
    let dir = built(out.path(), "smith");
    let zip = out.path().join("smith.zip");
    // A case file finds its build folder while it is unchanged.
    let case = out.path().join("smith.yaml");
    fs::copy(repo("cases/smith.yaml"), &case).unwrap();
    assert_eq!(package::locate(&case, out.path()).unwrap(), dir);
    fs::write(&case, fs::read_to_string(&case).unwrap() + "\n# edited\n").unwrap();
    let err = package::locate(&case, out.path()).unwrap_err();
    assert!(matches!(err, PackageError::Stale { .. }), "{err}");
    assert!(err.to_string().contains("changed after"), "{err}");
    let err = package::locate(&repo("cases/evidence-curve.yaml"), out.path()).unwrap_err();
    assert!(matches!(err, PackageError::NotBuilt { .. }), "{err}");
    // A zip inside the folder it packages would package itself.
    let err = package::package(&dir, &dir.join("smith.zip")).unwrap_err();
    assert!(matches!(err, PackageError::InsideFolder { .. }), "{err}");
    assert_eq!(
        manifest::check_folder(&dir, &manifest::read(&dir).unwrap()).unwrap(),
        []
    );
    // An edited folder is not packaged, and no zip is left behind.
    fs::write(dir.join("candidates.csv"), "edited").unwrap();
    let err = package::package(&dir, &zip).unwrap_err();
    assert!(err.to_string().contains("edited: candidates.csv"), "{err}");
    assert!(!zip.exists());
}

#[test]
fn user_templates_travel_with_the_build_folder() {
    let out = tempfile::tempdir().unwrap();
    let templates = out.path().join("firm");
    fs::create_dir(&templates).unwrap();
    let main = ejreport::report::BUILTIN_TEMPLATES
        .iter()
        .find(|(n, _)| *n == "report.typ.j2")
        .unwrap()
        .1;
    fs::write(
        templates.join("report.typ.j2"),
        format!("{main}\nPrepared by Firm & Partners.\n"),
    )
    .unwrap();
    let mut opts = options(&out.path().join("out"), None);
    opts.templates = Templates::Dir(templates.clone());
    let dir = build(&repo("cases/evidence-glazing.yaml"), &opts)
        .unwrap()
        .dir;
    let m = read_json(&dir.join("manifest.json"));
    assert_eq!(m["templates"][0]["path"], "templates/report.typ.j2");
    assert_eq!(m["engine"], Value::Null, "a build without PDF");
    assert!(!dir.join("report.pdf").exists());
    // The reviewer has only the folder.
    fs::remove_dir_all(&templates).unwrap();
    let v = verified(&dir);
    assert_eq!(v.verdict(), Verdict::Reproduced, "{}", v.summary());
    assert!(crate::common::read(&dir, "report.typ").contains("Firm & Partners"));
}

// ---- the command line ----

#[test]
fn build_cases_then_verify_as_a_reviewer_would() {
    let work = tempfile::tempdir().unwrap();
    copy_dir(&repo("cases"), &work.path().join("cases"));
    // Every case file (the schema beside them is not one).
    let case_files: Vec<String> = files_of(&work.path().join("cases"))
        .into_iter()
        .filter(|f| f.ends_with(".yaml"))
        .collect();
    let shipped = case_files.len();
    let run = ejreport(work.path(), &["build", "cases", "--jobs", "2"]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let stdout = text(&run.stdout);
    assert!(
        stdout.ends_with(&format!(
            "built {shipped} of {shipped} case files; 0 failed\n"
        )),
        "{stdout}"
    );
    for case in &case_files {
        let stem = case.trim_end_matches(".yaml");
        assert!(
            work.path()
                .join("out")
                .join(stem)
                .join("report.pdf")
                .is_file(),
            "{stem}"
        );
    }
    // The reviewer's two steps: package, then verify the zip.
    let run = ejreport(
        work.path(),
        &["package", "cases/expedition-dolly.yaml", "-o", "dolly.zip"],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let run = ejreport(work.path(), &["verify", "dolly.zip"]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    assert!(
        text(&run.stdout).starts_with("reproduced: "),
        "{}",
        text(&run.stdout)
    );
    // An edited CSV fails, naming the file.
    let csv = work.path().join("out/expedition-dolly/candidates.csv");
    let edited = fs::read_to_string(&csv).unwrap().replacen(',', ";", 1);
    fs::write(&csv, edited).unwrap();
    let run = ejreport(work.path(), &["verify", "out/expedition-dolly"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(
        text(&run.stderr).contains("edited: candidates.csv"),
        "{}",
        text(&run.stderr)
    );
    let run = ejreport(work.path(), &["verify", "cases"]);
    assert_eq!(run.status.code(), Some(2), "not a build folder");
}

#[test]
fn a_batch_reports_each_failure_and_builds_the_rest() {
    let work = tempfile::tempdir().unwrap();
    let cases = work.path().join("cases");
    for dir in ["sub", ".hidden", "out", "empty"] {
        fs::create_dir_all(cases.join(dir)).unwrap();
    }
    fs::copy(repo("cases/smith.yaml"), cases.join("smith.yaml")).unwrap();
    fs::copy(
        repo("cases/evidence-glazing.yaml"),
        cases.join("sub/glazing.yml"),
    )
    .unwrap();
    // A calibration file whose name says nothing: told apart by its content.
    fs::copy(
        repo("cases/expedition-calibration.yaml"),
        cases.join("measurements.yaml"),
    )
    .unwrap();
    let bad = fs::read_to_string(repo("cases/expedition-dolly.yaml"))
        .unwrap()
        .replace("drag_factor: [0.3, 0.5]", "drag_factor: [0.5, 0.3]");
    fs::write(cases.join("bad.yaml"), &bad).unwrap();
    // Skipped: hidden folders, out/, and files that are not YAML.
    fs::copy(repo("cases/smith.yaml"), cases.join(".hidden/smith.yaml")).unwrap();
    fs::copy(repo("cases/smith.yaml"), cases.join("out/old.yaml")).unwrap();
    fs::write(cases.join("notes.txt"), "not a case").unwrap();
    let run = ejreport(work.path(), &["build", "cases", "-o", "reports", "-j", "2"]);
    assert_eq!(
        run.status.code(),
        Some(2),
        "bad input: {}",
        text(&run.stderr)
    );
    let stdout = text(&run.stdout);
    let stderr = text(&run.stderr);
    assert!(stdout.contains("cases/bad.yaml: FAILED"), "{stdout}");
    assert!(
        stderr.contains("error: cases/bad.yaml: ") && stderr.contains("vehicle.drag_factor"),
        "{stderr}"
    );
    assert!(
        stderr.contains("built 3 of 4 case files; 1 failed: cases/bad.yaml"),
        "{stderr}"
    );
    let reports = work.path().join("reports");
    assert!(reports.join("smith/report.pdf").is_file());
    assert!(
        reports.join("sub/glazing/report.pdf").is_file(),
        "nested cases keep their folder"
    );
    assert!(
        reports.join("measurements/calibration.csv").is_file(),
        "calibration report"
    );
    assert!(!reports.join("bad").exists());
    assert!(!reports.join("old").exists() && !reports.join("out").exists());
    let mut built: Vec<String> = fs::read_dir(&reports)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    built.sort();
    assert_eq!(built, ["measurements", "smith", "sub"]);
}

#[test]
fn two_cases_for_one_output_folder_are_refused_before_building() {
    let work = tempfile::tempdir().unwrap();
    let cases = work.path().join("cases");
    fs::create_dir(&cases).unwrap();
    fs::copy(repo("cases/smith.yaml"), cases.join("smith.yaml")).unwrap();
    fs::copy(repo("cases/smith.yaml"), cases.join("smith.yml")).unwrap();
    let run = ejreport(work.path(), &["build", "cases"]);
    assert_eq!(run.status.code(), Some(2));
    let stderr = text(&run.stderr);
    assert!(
        stderr.contains("cases/smith.yaml and cases/smith.yml would both build into out/smith"),
        "{stderr}"
    );
    assert!(!work.path().join("out").exists());
    let run = ejreport(work.path(), &["build", "cases", "--jobs", "0"]);
    assert_eq!(run.status.code(), Some(2));
    assert!(text(&run.stderr).contains("--jobs must be at least 1"));
}

#[test]
fn bad_build_arguments_are_refused_with_their_name() {
    let work = tempfile::tempdir().unwrap();
    let run = ejreport(
        &repo(""),
        &["build", "cases/smith.yaml", "--jobs", "2", "--no-pdf"],
    );
    assert_eq!(run.status.code(), Some(2));
    assert!(
        text(&run.stderr).contains("--jobs applies to building a folder"),
        "{}",
        text(&run.stderr)
    );
    // A PDF date no calendar year 0 to 9999 holds is refused, not wrapped.
    let mut opts = options(work.path(), None);
    opts.source_date_epoch = Some(300_000_000_000);
    let err = build(&repo("cases/expedition-calibration.yaml"), &opts).unwrap_err();
    assert!(ejreport::error::Classify::class(&err) == ejreport::error::ErrorClass::BadInput);
    assert_eq!(
        err.to_string(),
        "the PDF date 300000000000 (Unix seconds) is outside the years 0 to 9999"
    );
    assert!(!work.path().join("expedition-calibration").exists());
    let run = Command::new(env!("CARGO_BIN_EXE_ejreport"))
        .args(["build", "cases/smith.yaml", "--no-pdf", "-o"])
        .arg(work.path())
        .current_dir(repo(""))
        .env("SOURCE_DATE_EPOCH", "yesterday")
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    assert!(text(&run.stderr).contains("SOURCE_DATE_EPOCH must be whole seconds since 1970"));
}
