//! The example cases (`cases/evidence-*.yaml`) against the verdicts of the
//! independent script (`tests/oracle/evidence_cases.py`), tabled in
//! [`expected`].

mod expected;

use super::curve::{CURVE, dolly};
use super::*;
use expected::*;

/// (occupant, corner code, time in s, reasons) from the independent script.
/// Reasons are the rule names in the order `assess` applies them; obstacle
/// reasons carry the obstacle's name and constraints their quantity.
pub(super) type Expected = (&'static str, &'static str, f64, &'static [&'static str]);

/// The reasons of a candidate as tokens comparable with [`Expected`]:
/// read off the reasons' data (the obstacle's name, the constrained
/// quantity), not their sentences.
fn tokens(reasons: &[Reason]) -> Vec<String> {
    reasons
        .iter()
        .map(|r| match &r.finding {
            Finding::ObstacleInFlight { obstacle, .. }
            | Finding::ObstacleInSlide { obstacle, .. } => {
                format!("Obstacle:{obstacle}")
            }
            Finding::AboveMax { quantity, .. } | Finding::BelowMin { quantity, .. } => {
                format!("Constraint:{}", quantity.name())
            }
            _ => format!("{:?}", r.rule),
        })
        .collect()
}

fn check_expected(case: &Case, analysis: &Analysis, expected: &[Expected]) {
    for o in &analysis.occupants {
        let want: Vec<&Expected> = expected.iter().filter(|e| e.0 == o.occupant.id).collect();
        assert_eq!(
            o.candidates.len(),
            want.len(),
            "{}: candidate count",
            o.occupant.id
        );
        for (a, w) in o.candidates.iter().zip(want) {
            let c = &a.candidate;
            let code = c.corner.code();
            assert_eq!(code, w.1, "{}", o.occupant.id);
            assert!(
                (c.ejection.time - w.2).abs() < 1e-9,
                "{} {code}: t = {} vs {}",
                o.occupant.id,
                c.ejection.time,
                w.2
            );
            let got = tokens(&a.verdict.reasons);
            assert_eq!(
                got,
                w.3,
                "{} {code} {} t = {}: {}",
                o.occupant.id,
                a.scenario,
                w.2,
                a.verdict.joined(&Formatter::new(case.units))
            );
            let kept = !w.3.iter().any(|t| *t != "RunOver");
            assert_eq!(a.verdict.kept(), kept);
        }
    }
}

fn occupant_of<'a>(analysis: &'a Analysis, id: &str) -> &'a OccupantAnalysis {
    analysis
        .occupants
        .iter()
        .find(|o| o.occupant.id == id)
        .unwrap()
}

/// Names of the scenarios that survive, in order.
fn surviving(o: &OccupantAnalysis) -> Vec<String> {
    o.scenarios
        .iter()
        .filter(|s| s.survives)
        .map(|s| s.scenario.id.to_string())
        .collect()
}

/// The sentence of `rule`'s reason for the candidate of corner `code` in
/// `scenario`, in US units (the example cases' units).
fn reason_of(o: &OccupantAnalysis, code: &str, scenario: &str, rule: Rule) -> String {
    let a = o
        .candidates
        .iter()
        .find(|a| a.candidate.corner.code() == code && a.scenario.to_string() == scenario)
        .unwrap_or_else(|| panic!("{} has no {code} {scenario}", o.occupant.id));
    let us = Formatter::new(UnitSystem::Us);
    a.verdict
        .reasons
        .iter()
        .find(|r| r.rule == rule)
        .unwrap_or_else(|| panic!("{}", a.verdict.joined(&us)))
        .text(&us)
}

const GLAZING_CASE: &str = include_str!("../../../cases/evidence-glazing.yaml");
const OBSTACLE_CASE: &str = include_str!("../../../cases/evidence-obstacle.yaml");

#[test]
fn example_glazing_case_verdicts() {
    let case = parse(GLAZING_CASE, "evidence-glazing.yaml").unwrap_or_else(|e| panic!("{e}"));
    let analysis = analyse(&case);
    check_expected(&case, &analysis, GLAZING_EXPECTED);
    let r1 = occupant_of(&analysis, "1R");
    assert!(r1.notes.is_empty(), "{:?}", r1.notes);
    // Hand values: HLL's falling crossing of the first revolution at roll
    // 0.2855 passes the quarter-turn cutoff but not the glass.
    assert_eq!(
        reason_of(r1, "HLL", "R1-", Rule::Glazing),
        "before glass break of right front window (0.29 < 0.60 rolls)"
    );
    // HHL's rising crossing of revolution 2: h_max = 27.0 ft, θ + φ ≡ 348.8°.
    assert_eq!(
        reason_of(r1, "HHL", "R2+", Rule::Constraint),
        "max_height 27.0 ft > 20.0 ft max: injuries are not consistent with a fall from more than 20 ft"
    );
    assert_eq!(
        reason_of(r1, "HHL", "R2+", Rule::ForwardRelease),
        "backward release (release angle 349 deg modulo 360, outside 0–180 deg)"
    );
    assert_eq!(
        reason_of(r1, "LLL", "R2-", Rule::LaunchDirection),
        "launched down, evidence requires up"
    );
    assert_eq!(surviving(r1), ["R2+", "R2-", "R3+", "R3-", "R4+", "R4-"]);
    let r3 = occupant_of(&analysis, "3R");
    // LLL's first candidate: t = 0.441 s, before the rear window broke at 0.5 s.
    assert_eq!(
        reason_of(r3, "LLL", "R1-", Rule::Glazing),
        "before glass break of right rear window (0.441 < 0.500 s)"
    );
    // R3+ lands slowly (13.2 mph for LLL) after a backward release (306.8°).
    assert_eq!(
        reason_of(r3, "LLL", "R3+", Rule::Constraint),
        "landing_speed 13.2 mph < 20.0 mph min: pelvic fracture and a detached arm indicate a severe landing"
    );
    assert!(
        r3.candidates
            .iter()
            .all(|a| a.verdict.reasons.iter().any(|r| r.rule == Rule::RunOver))
    );
    assert_eq!(surviving(r3), ["R2-"]);
    let kept: Vec<String> = r3
        .candidates
        .iter()
        .filter(|a| a.verdict.kept())
        .map(|a| a.candidate.corner.code())
        .collect();
    assert_eq!(kept, ["LLH", "LHL", "LHH", "HLH", "HHH"]);
}

#[test]
fn scenario_ranges_over_kept_candidates_and_over_all() {
    let case = parse(GLAZING_CASE, "evidence-glazing.yaml").unwrap();
    let analysis = analyse(&case);
    let r1 = occupant_of(&analysis, "1R");
    let roll = ejreport::solve::quantity::Quantity::Roll;
    for s in &r1.scenarios {
        let kept: Vec<usize> = s
            .scenario
            .members
            .iter()
            .copied()
            .filter(|&i| r1.candidates[i].verdict.kept())
            .collect();
        assert_eq!(s.kept_members, kept, "{}", s.scenario.id);
        assert_eq!(s.survives, !kept.is_empty());
        let rolls = |members: &[usize]| {
            let r: Vec<f64> = members
                .iter()
                .map(|&i| r1.candidates[i].candidate.ejection.roll_number())
                .collect();
            (
                r.iter().copied().fold(f64::INFINITY, f64::min),
                r.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let all = s.scenario.spans.get(roll);
        assert_eq!(
            (all.min, all.max),
            rolls(&s.scenario.members),
            "{}",
            s.scenario.id
        );
        match &s.kept_spans {
            None => assert!(kept.is_empty()),
            Some(spans) => assert_eq!(
                (spans.get(roll).min, spans.get(roll).max),
                rolls(&kept),
                "{}",
                s.scenario.id
            ),
        }
    }
    // R2+ loses its high-drag members (too high, and released backwards):
    // its kept range is narrower than its full range.
    let r2 = r1
        .scenarios
        .iter()
        .find(|s| s.scenario.id.to_string() == "R2+")
        .unwrap();
    let kept = r2.kept_spans.as_ref().unwrap().get(roll);
    let all = r2.scenario.spans.get(roll);
    assert!(
        kept.min > all.min && kept.max == all.max,
        "{kept:?} {all:?}"
    );
    // R1+ is excluded entirely: no kept range.
    let r1p = r1
        .scenarios
        .iter()
        .find(|s| s.scenario.id.to_string() == "R1+")
        .unwrap();
    assert!(!r1p.survives && r1p.kept_spans.is_none());
}

#[test]
fn example_obstacle_case_verdicts() {
    let case = parse(OBSTACLE_CASE, "evidence-obstacle.yaml").unwrap_or_else(|e| panic!("{e}"));
    let analysis = analyse(&case);
    check_expected(&case, &analysis, OBSTACLE_EXPECTED);
    let l1 = occupant_of(&analysis, "1L");
    assert!(
        l1.notes.is_empty(),
        "open glazing is evidence: {:?}",
        l1.notes
    );
    // Only the high-drag rising crossings fly over the fence.
    assert_eq!(surviving(l1), ["R2+", "R3+", "R4+"]);
    // LHL R3+ clears the headwall but is 4.0 ft up over the 5 ft fence.
    assert_eq!(
        reason_of(l1, "LHL", "R3+", Rule::Obstacle),
        "airborne path meets wire fence (4 ft above ground over 150 – 151 ft, obstacle 5 ft high)"
    );
    assert_eq!(
        reason_of(l1, "LLL", "R2-", Rule::Obstacle),
        "slide from 91 ft to 191 ft crosses wire fence (150 – 151 ft)"
    );
    let r2 = occupant_of(&analysis, "2R");
    assert_eq!(
        r2.notes,
        ["portal `right rear window` has no glazing evidence: treated as open from the start"]
    );
    // LLL R3+ passes 3.76 ft above the 4 ft headwall.
    assert_eq!(
        reason_of(r2, "LLL", "R3+", Rule::Obstacle),
        "airborne path meets concrete headwall (4 ft above ground over 118 – 120 ft, obstacle 4 ft high)"
    );
    assert_eq!(surviving(r2), ["R2+", "R3+", "R4+"]);
}

#[test]
fn example_curve_case_verdicts() {
    let case = parse(CURVE, "evidence-curve.yaml").unwrap_or_else(|e| panic!("{e}"));
    let analysis = analyse(&case);
    check_expected(&case, &analysis, CURVE_EXPECTED);
    let l1 = occupant_of(&analysis, "1L");
    assert_eq!(surviving(l1), ["R3+", "R3-", "R4+", "R4-"]);
    assert_eq!(
        reason_of(l1, "LLL", "R2+", Rule::Direction),
        "rest position lies 12.0 deg off the heading at ejection (tolerance 10.0 deg)"
    );
    let l3 = occupant_of(&analysis, "3L");
    // 3L rests short of the vehicle: flagged unless it rests behind where
    // the vehicle's rear was at the ejection.
    for a in &l3.candidates {
        let e = &a.candidate.ejection;
        let behind_the_rear = e.rest_x < e.vehicle_x - a.candidate.corner.launch_radius;
        let flagged = a.verdict.reasons.iter().any(|r| r.rule == Rule::RunOver);
        assert_eq!(flagged, !behind_the_rear, "{} at {}", a.scenario, e.time);
    }
    // The ejections that end behind the CG at ejection are kept.
    let behind: Vec<_> = l3
        .candidates
        .iter()
        .filter(|a| a.candidate.ejection.rest_x < a.candidate.ejection.vehicle_x)
        .collect();
    assert_eq!(behind.len(), 4);
    assert!(
        behind.iter().all(|a| a.verdict.kept()),
        "{:?}",
        behind
            .iter()
            .map(|a| a.verdict.joined(&Formatter::new(UnitSystem::Us)))
            .collect::<Vec<_>>()
    );
}

#[test]
fn validation_case_evidence_leaves_table_3_alone() {
    // The validation case has no evidence section: only the default
    // quarter-turn cutoff and the run-over flag apply, and the validation
    // picks (which ignore verdicts) are all kept candidates.
    let case = dolly();
    assert_eq!(case.evidence, Evidence::default());
    let analysis = analyse(&case);
    for o in &analysis.occupants {
        let v = o.validation.as_ref().unwrap();
        for &i in &v.picks {
            assert!(
                o.candidates[i].verdict.kept(),
                "{}: {}",
                o.occupant.id,
                o.candidates[i]
                    .verdict
                    .joined(&Formatter::new(UnitSystem::Us))
            );
        }
        let flagged = o
            .candidates
            .iter()
            .any(|a| a.verdict.reasons.iter().any(|r| r.rule == Rule::RunOver));
        // 3L and 3R came to rest short of the vehicle and were run over in the test.
        assert_eq!(
            flagged,
            ["3L", "3R"].contains(&o.occupant.id.as_str()),
            "{}",
            o.occupant.id
        );
    }
}
