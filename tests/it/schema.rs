//! The case file's JSON Schema (`ejreport schema`): it accepts every shipped
//! case and the `init` template with all its options, rejects unknown keys
//! and values without their unit, and the copy shipped beside the cases is
//! the one the program prints.

use ejreport::case::case_file_schema;
use ejreport::case::template::{SCHEMA_FILE, template};

use crate::common::{ejreport_in, repo, shipped_cases, text};

fn validator() -> jsonschema::Validator {
    let schema: serde_json::Value = serde_json::from_str(&case_file_schema()).unwrap();
    jsonschema::validator_for(&schema).unwrap()
}

/// A YAML case file as the JSON value a schema validator sees.
fn as_json(yaml: &str) -> serde_json::Value {
    serde_yaml_ng::from_str(yaml).unwrap()
}

fn errors(validator: &jsonschema::Validator, yaml: &str) -> Vec<String> {
    validator
        .iter_errors(&as_json(yaml))
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect()
}

#[test]
fn every_shipped_case_and_the_template_are_valid() {
    let validator = validator();
    let cases = shipped_cases();
    assert!(cases.len() >= 5);
    for path in cases {
        let yaml = std::fs::read_to_string(&path).unwrap();
        let errors = errors(&validator, &yaml);
        assert!(errors.is_empty(), "{}: {errors:#?}", path.display());
    }
    let written = template("schema");
    assert!(errors(&validator, &written).is_empty());
    // Every optional line uncommented (the first line is the modeline).
    let all: Vec<&str> = written
        .lines()
        .skip(1)
        .map(|line| match line.strip_prefix("# ") {
            Some(rest) if !rest.trim_start().starts_with('#') => rest,
            _ => line,
        })
        .collect();
    let errors = errors(&validator, &all.join("\n"));
    assert!(errors.is_empty(), "{errors:#?}");
}

#[test]
fn unknown_keys_and_values_without_units_are_rejected() {
    let validator = validator();
    let good = std::fs::read_to_string(repo("cases/smith.yaml")).unwrap();
    assert!(errors(&validator, &good).is_empty());
    let edits = [
        ("vehicle:\n", "vehicle:\n  colour: red\n", "colour"),
        ("title:", "titel: x\ntitle:", "titel"),
        (
            "roll_distance: ",
            "roll_distance: 33 mph #",
            "roll_distance",
        ),
        ("side: ", "side: left #", "side"),
    ];
    for (from, to, what) in edits {
        assert!(good.contains(from), "{from}");
        let bad = good.replacen(from, to, 1);
        let found = errors(&validator, &bad);
        assert!(!found.is_empty(), "{what}: accepted");
    }
    // A length written without its unit.
    let bare = good.replacen("roll_distance: ", "roll_distance: 32 #", 1);
    assert!(!errors(&validator, &bare).is_empty());
}

#[test]
fn the_schema_command_prints_the_shipped_schema() {
    let tmp = tempfile::tempdir().unwrap();
    let run = ejreport_in(tmp.path(), &["schema"]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let printed = text(&run.stdout);
    assert_eq!(printed, case_file_schema());
    let shipped = std::fs::read_to_string(repo(&format!("cases/{SCHEMA_FILE}"))).unwrap();
    assert_eq!(
        shipped, printed,
        "cases/{SCHEMA_FILE} is stale: run `ejreport schema > cases/{SCHEMA_FILE}`"
    );
}

#[test]
fn init_writes_the_schema_its_first_line_names() {
    let tmp = tempfile::tempdir().unwrap();
    let run = ejreport_in(tmp.path(), &["init", "smith-2027"]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let case = std::fs::read_to_string(tmp.path().join("cases/smith-2027.yaml")).unwrap();
    let first = case.lines().next().unwrap();
    assert_eq!(
        first,
        format!("# yaml-language-server: $schema={SCHEMA_FILE}")
    );
    let schema = std::fs::read_to_string(tmp.path().join("cases").join(SCHEMA_FILE)).unwrap();
    assert_eq!(schema, case_file_schema());
}
