//! Every root of the randomized motion cases of `tests/it/data/motion/`
//! against the independent oracle `tests/oracle/motion_cases.py` (SciPy's
//! PCHIP, its own segment kinematics and a brute-force scan). Rerun the
//! oracle with `python3 tests/oracle/motion_cases.py --check`.

use std::collections::BTreeMap;

use ejreport::analysis::analyse;
use serde_json::Value;

use crate::common::repo;

#[test]
fn every_root_matches_the_independent_implementation() {
    let expected: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("tests/it/data/motion/expected.json")).unwrap(),
    )
    .unwrap();
    let tolerance = expected["tolerance_s"].as_f64().unwrap();
    let cases = expected["cases"].as_object().unwrap();
    assert!(cases.len() >= 10, "the oracle's cases are missing");
    let mut roots_checked = 0;
    for (file, case_expected) in cases {
        let text = std::fs::read_to_string(repo(&format!("tests/it/data/motion/{file}"))).unwrap();
        let case = ejreport::case::parse(&text, file).unwrap_or_else(|e| panic!("{e}"));
        let analysis = analyse(&case);
        for o in &analysis.occupants {
            let want = case_expected["occupants"][&o.occupant.id]
                .as_object()
                .unwrap_or_else(|| panic!("{file}: occupant {} missing", o.occupant.id));
            // Our roots by corner code.
            let mut got: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
            for c in &o.corners {
                got.insert(c.code(), Vec::new());
            }
            for a in &o.candidates {
                let e = &a.candidate.ejection;
                got.get_mut(&a.candidate.corner.code())
                    .unwrap()
                    .push((e.time, e.roll_number()));
            }
            let mut codes: Vec<&String> = want.keys().collect();
            codes.sort();
            assert_eq!(
                got.keys().collect::<Vec<_>>(),
                codes,
                "{file} {}: corner codes",
                o.occupant.id
            );
            for (code, corner) in want {
                let roots = corner["roots"].as_array().unwrap();
                let mine = &got[code];
                let where_ = format!("{file} {} {code}", o.occupant.id);
                assert_eq!(mine.len(), roots.len(), "{where_}: root count {mine:?}");
                for ((t, roll), root) in mine.iter().zip(roots) {
                    let (t_want, roll_want) =
                        (root["t"].as_f64().unwrap(), root["roll"].as_f64().unwrap());
                    assert!(
                        (t - t_want).abs() <= tolerance,
                        "{where_}: t {t} vs {t_want}"
                    );
                    assert!(
                        (roll - roll_want).abs() <= 1e-6,
                        "{where_}: roll {roll} vs {roll_want}"
                    );
                    roots_checked += 1;
                }
                let t_roll = corner["t_roll_s"].as_f64().unwrap();
                let index = o.corners.iter().position(|c| &c.code() == code).unwrap();
                let duration = o.solutions[index].model.motion.duration();
                assert!((duration - t_roll).abs() <= 1e-9, "{where_}: t_roll");
            }
        }
    }
    assert!(roots_checked > 500, "{roots_checked}");
}
