//! Bad roll marks, drag segments and history files get errors that name
//! the field (with its line and column) or the file, row and column.

use ejreport::case::{parse, parse_with};

use crate::common::{Files, assert_error, ejreport_in, repo, text};

/// A case with the vehicle lines `vehicle`.
fn case_with(vehicle: &str) -> String {
    format!(
        "title: t\nvehicle:\n{vehicle}occupants:\n  - id: A\n    side: leading\n    \
         launch_radius: 48 in\n    slide_friction: 0.6\n    rest_position: 150 ft\n"
    )
}

const BASE: &str = "  roll_distance: 106 ft\n  rolls: 4\n";

#[test]
fn marks_out_of_order_outside_the_roll_or_without_a_place_are_named() {
    // Line 3 is `roll_distance`, 4 `rolls`, 5 `drag_factor`, 6 `roll_marks:`, 7 onwards the marks.
    let marks = |m: &str| case_with(&format!("{BASE}  drag_factor: 0.4\n  roll_marks:\n{m}"));
    let e = parse(
        &marks("    - {x: 60 ft, roll: 2}\n    - {x: 30 ft, roll: 3}\n"),
        "c.yaml",
    )
    .unwrap_err();
    assert_error(
        &e,
        "vehicle.roll_marks[1]",
        8,
        8,
        "not after the mark before it",
    );
    let e = parse(
        &marks("    - {x: 30 ft, roll: 2}\n    - {x: 60 ft, roll: 1.5}\n"),
        "c.yaml",
    )
    .unwrap_err();
    assert_error(
        &e,
        "vehicle.roll_marks[1]",
        8,
        8,
        "not more than the mark before it",
    );
    let e = parse(&marks("    - {t: 9 s, roll: 2}\n"), "c.yaml").unwrap_err();
    assert_error(&e, "vehicle.roll_marks[0]", 7, 8, "not inside the roll");
    let e = parse(&marks("    - {x: 120 ft, roll: 2}\n"), "c.yaml").unwrap_err();
    assert_error(
        &e,
        "vehicle.roll_marks[0].x",
        7,
        11,
        "beyond the roll distance",
    );
    let e = parse(&marks("    - {x: 30 ft, roll: 5}\n"), "c.yaml").unwrap_err();
    assert_error(&e, "vehicle.roll_marks[0]", 7, 8, "strictly between");
    let e = parse(&marks("    - {roll: 2}\n"), "c.yaml").unwrap_err();
    assert_error(
        &e,
        "vehicle.roll_marks[0]",
        7,
        8,
        "needs where it was taken",
    );
    let e = parse(&marks("    - {x: 30 ft, t: 1 s, roll: 2}\n"), "c.yaml").unwrap_err();
    assert_error(&e, "vehicle.roll_marks[0]", 7, 8, "not both");
}

#[test]
fn a_mark_in_order_at_one_drag_corner_but_not_another_names_the_corner() {
    // x = 30 ft is reached at 0.718 s with f_d = 0.3 and at 0.470 s with
    // 0.7 (eq. 4 solved for t, by hand); a video mark at 0.6 s comes after
    // it at the high drag factor only.
    let text = case_with(&format!(
        "{BASE}  drag_factor: [0.3, 0.7]\n  roll_marks:\n    - {{x: 30 ft, roll: 1}}\n    - {{t: 0.6 s, roll: 2}}\n"
    ));
    let e = parse(&text, "c.yaml").unwrap_err();
    assert_error(
        &e,
        "vehicle.roll_marks[1]",
        8,
        8,
        "(0.718 s) (at the drag corner L)",
    );
}

#[test]
fn bad_segments_are_named() {
    let segments = |s: &str| case_with(&format!("{BASE}  drag_factor:\n{s}"));
    let e = parse(
        &segments("    - {to: 50 ft, drag_factor: 0.5}\n    - {to: 40 ft, drag_factor: 0.4}\n"),
        "c.yaml",
    )
    .unwrap_err();
    assert_error(&e, "vehicle.drag_factor[1].to", 7, 12, "increasing order");
    let e = parse(
        &segments("    - {to: 50 ft, drag_factor: 0.5}\n    - {to: 100 ft, drag_factor: 0.4}\n"),
        "c.yaml",
    )
    .unwrap_err();
    assert_error(
        &e,
        "vehicle.drag_factor[1].to",
        7,
        12,
        "must end at the roll distance (`106 ft`)",
    );
    let e = parse(&segments("    - {to: 106 ft, drag_factor: -1}\n"), "c.yaml").unwrap_err();
    assert!(e.mentions("vehicle.drag_factor[0].drag_factor"), "{e}");
    let e = parse(
        &segments("    - 0.3\n    - {to: 106 ft, drag_factor: 0.4}\n"),
        "c.yaml",
    )
    .unwrap_err();
    assert!(e.to_string().contains("not both"), "{e}");
    // Eleven ranged segments make 2048 corners: refused, with why.
    let many: String = (1..=11)
        .map(|i| format!("    - {{to: {} ft, drag_factor: [0.3, 0.5]}}\n", 10 * i - 4))
        .collect();
    let e = parse(&segments(&many), "c.yaml").unwrap_err();
    assert!(e.to_string().contains("at most 1024 corners"), "{e}");
    // Nine ranged segments (512 vehicle corners) times a ranged launch
    // radius (2 ends) is 1024: allowed; with a ranged friction too, 2048:
    // refused at the occupant, saying why.
    let nine: String = (1..=9)
        .map(|i| {
            let to = if i == 9 {
                "106".to_string()
            } else {
                (11 * i).to_string()
            };
            format!("    - {{to: {to} ft, drag_factor: [0.3, 0.5]}}\n")
        })
        .collect();
    let text = segments(&nine).replace("launch_radius: 48 in", "launch_radius: [44 in, 48 in]");
    assert!(parse(&text, "c.yaml").is_ok());
    let text = text.replace("slide_friction: 0.6", "slide_friction: [0.5, 0.7]");
    let e = parse(&text, "c.yaml").unwrap_err();
    assert!(e.mentions("occupants[0]"), "{e}");
    assert!(
        e.to_string().contains("2048 corners (512 of the vehicle's"),
        "{e}"
    );
}

#[test]
fn a_history_excludes_the_fields_it_replaces_and_names_bad_cells() {
    let csv = "t [s], x [ft], roll [deg]\n0, 0, 0\n1, 70, 900\n2, 100, 1400\n3, 106, 1440\n";
    let text = case_with("  history: h.csv\n  rolls: 4\n");
    let e = parse_with(&text, "c.yaml", &Files(csv.to_string())).unwrap_err();
    assert_error(
        &e,
        "vehicle.rolls",
        4,
        10,
        "a measured `history` defines the motion",
    );
    let text = case_with("  history: h.csv\n");
    let bad = csv.replace("2, 100, 1400", "2, 1OO, 1400");
    let e = parse_with(&text, "c.yaml", &Files(bad)).unwrap_err();
    assert_error(
        &e,
        "vehicle.history",
        3,
        12,
        "h.csv, row 4, column `x [ft]`: expected a finite number, found `1OO`",
    );
    let back = csv.replace("2, 100, 1400", "2, 60, 1400");
    let e = parse_with(&text, "c.yaml", &Files(back)).unwrap_err();
    assert_error(
        &e,
        "vehicle.history",
        3,
        12,
        "row 4, column `x [ft]`: the CG's position must not decrease",
    );
    for path in ["../h.csv", "/tmp/h.csv", "figures/h.csv", "h.txt"] {
        let text = case_with(&format!("  history: {path}\n"));
        let e = parse_with(&text, "c.yaml", &Files(csv.to_string())).unwrap_err();
        assert!(e.mentions("vehicle.history"), "{path}: {e}");
    }
    // Given as text alone, a case cannot reach its history.
    let e = parse(&text, "c.yaml").unwrap_err();
    assert!(e.to_string().contains("without its folder"), "{e}");
}

#[test]
fn a_missing_history_file_is_exit_2_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("c.yaml"),
        case_with("  history: histories/none.csv\n"),
    )
    .unwrap();
    let run = ejreport_in(dir.path(), &["solve", "c.yaml"]);
    assert_eq!(run.status.code(), Some(2));
    let stderr = text(&run.stderr);
    assert!(
        stderr.contains("c.yaml:3:12: vehicle.history: cannot read history file"),
        "{stderr}"
    );
    assert!(stderr.contains("histories/none.csv"), "{stderr}");
}

#[test]
fn a_history_travels_with_the_build_and_its_package_and_verifies() {
    use ejreport::folder::{build::build, package, verify};
    let out = tempfile::tempdir().unwrap();
    let built = build(
        &repo("cases/history.yaml"),
        &crate::common::options(out.path(), Some(ejreport::typeset::Engine::Embedded)),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let copy = built.dir.join("histories/expedition-video.csv");
    let original = std::fs::read(repo("cases/histories/expedition-video.csv")).unwrap();
    assert_eq!(std::fs::read(&copy).unwrap(), original);
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(built.dir.join("manifest.json")).unwrap())
            .unwrap();
    let listed = &manifest["attachments"][0];
    assert_eq!(listed["path"], "histories/expedition-video.csv");
    assert_eq!(listed["sha256"], ejreport::tool::sha256_hex(&original));
    // The report names the file and its SHA-256.
    let typ = std::fs::read_to_string(built.dir.join("report.typ")).unwrap();
    assert!(typ.contains(&ejreport::tool::sha256_hex(&original)));
    let v = verify::verify(&built.dir, &ejreport::typeset::Engine::Embedded).unwrap();
    assert_eq!(v.verdict(), verify::Verdict::Reproduced, "{}", v.summary());
    let zip = out.path().join("h.zip");
    package::package(&built.dir, &zip).unwrap();
    let v = verify::verify(&zip, &ejreport::typeset::Engine::Embedded).unwrap();
    assert_eq!(v.verdict(), verify::Verdict::Reproduced, "{}", v.summary());
    // An edited copy of the history is a departure.
    std::fs::write(&copy, b"t [s], x [ft], roll [deg]\n").unwrap();
    let v = verify::verify(&built.dir, &ejreport::typeset::Engine::Embedded).unwrap();
    assert_ne!(v.verdict(), verify::Verdict::Reproduced, "{}", v.summary());
}
