//! Every root of the randomized terrain cases of `tests/it/data/terrain/`
//! against the independent oracle `tests/oracle/terrain_cases.py` (its own
//! ground, the CG on its offset, flight, heights, landing and a slide with
//! static friction and concave-turn losses, and a brute-force scan). Rerun the
//! oracle with `python3 tests/oracle/terrain_cases.py --check`.

use std::collections::BTreeMap;

use ejreport::analysis::analyse;
use serde_json::Value;

use crate::common::repo;

#[test]
fn every_root_matches_the_independent_implementation() {
    let expected: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("tests/it/data/terrain/expected.json")).unwrap(),
    )
    .unwrap();
    let tolerance = expected["tolerance_s"].as_f64().unwrap();
    let rest_tolerance = expected["rest_tolerance_m"].as_f64().unwrap();
    let cases = expected["cases"].as_object().unwrap();
    assert!(cases.len() >= 8, "the oracle's cases are missing");
    let (mut roots_checked, mut multi_piece, mut reversed, mut turned) = (0, 0, 0, 0);
    let (mut worst_t, mut worst_rest) = (0.0_f64, 0.0_f64);
    for (file, case_expected) in cases {
        let text = std::fs::read_to_string(repo(&format!("tests/it/data/terrain/{file}"))).unwrap();
        let case = ejreport::case::parse(&text, file).unwrap_or_else(|e| panic!("{e}"));
        assert!(!case.terrain.is_flat(), "{file}: a terrain case");
        let analysis = analyse(&case);
        for o in &analysis.occupants {
            let want = case_expected["occupants"][&o.occupant.id]
                .as_object()
                .unwrap_or_else(|| panic!("{file}: occupant {} missing", o.occupant.id));
            let mut got: BTreeMap<String, Vec<&ejreport::occupant::Ejection>> = BTreeMap::new();
            for c in &o.corners {
                got.insert(c.code(), Vec::new());
            }
            for a in &o.candidates {
                got.get_mut(&a.candidate.corner.code())
                    .unwrap()
                    .push(&a.candidate.ejection);
            }
            for (code, corner) in want {
                let roots = corner["roots"].as_array().unwrap();
                let mine = &got[code];
                let at = format!("{file} {} {code}", o.occupant.id);
                let times: Vec<f64> = mine.iter().map(|e| e.time).collect();
                assert_eq!(mine.len(), roots.len(), "{at}: root count, ours {times:?}");
                for (e, root) in mine.iter().zip(roots) {
                    let number = |key: &str| root[key].as_f64().unwrap();
                    assert!(
                        (e.time - number("t")).abs() <= tolerance,
                        "{at}: t {} vs {}",
                        e.time,
                        number("t")
                    );
                    assert!(
                        (e.roll_number() - number("roll")).abs() <= 1e-6,
                        "{at}: roll"
                    );
                    for (ours, key) in [
                        (e.rest_x, "rest_x_m"),
                        (e.landing_x, "landing_x_m"),
                        (e.throw, "throw_m"),
                        (e.max_height, "max_height_m"),
                        (e.apex_height, "apex_height_m"),
                        (e.fall_height, "fall_height_m"),
                    ] {
                        assert!(
                            (ours - number(key)).abs() <= rest_tolerance,
                            "{at} t {}: {key} {ours} vs {}",
                            e.time,
                            number(key)
                        );
                    }
                    assert_eq!(
                        e.ground.launched_below,
                        root["launched_below"].as_bool().unwrap(),
                        "{at}"
                    );
                    assert_eq!(
                        e.ground.rest_beyond,
                        root["rest_beyond_terrain"].as_bool().unwrap(),
                        "{at}"
                    );
                    let count = |key: &str| root[key].as_u64().unwrap();
                    assert_eq!(
                        (
                            e.ground.slide_pieces as u64,
                            e.ground.slide_reversals as u64,
                            e.ground.concave_turns as u64
                        ),
                        (
                            count("slide_segments"),
                            count("slide_reversals"),
                            count("concave_turns")
                        ),
                        "{at} t {}: pieces, reversals, concave turns",
                        e.time
                    );
                    reversed += usize::from(e.ground.slide_reversals > 0);
                    turned += usize::from(e.ground.concave_turns > 0);
                    worst_t = worst_t.max((e.time - number("t")).abs());
                    worst_rest = worst_rest.max((e.rest_x - number("rest_x_m")).abs());
                    multi_piece += usize::from(e.ground.slide_pieces > 1);
                    roots_checked += 1;
                }
            }
        }
    }
    println!(
        "{roots_checked} roots in {} cases; largest |dt| {worst_t:e} s, |d rest| {worst_rest:e} m; \
         {reversed} slid back, {turned} over a concave turn",
        cases.len()
    );
    assert!(cases.len() >= 10, "{}", cases.len());
    assert!(roots_checked >= 150, "{roots_checked}");
    assert!(
        multi_piece >= 10,
        "slides across several pieces: {multi_piece}"
    );
    assert!(reversed >= 5, "slides back down a steep piece: {reversed}");
    assert!(turned >= 10, "slides over a concave turn: {turned}");
}
