//! The paper's Table 3: predicted ranges of the validation case, reproduced.
//!
//! Table 3 lists, for each ejected ATD, the predicted min to max of throw
//! distance, equivalent maximum height and roll number at ejection over the
//! eight corners of Table 1. The paper computed them in a spreadsheet at
//! discrete time points; ejreport finds exact roots. Of the 30 numbers, 28
//! agree exactly at the paper's rounding. The other two are the maximum
//! throws of 1R (paper 108 ft, exact roots 107.2 ft) and 2R (paper 84 ft,
//! exact roots 83.3 ft): the test pins both the agreement and these two
//! known differences, so any change in either direction is caught.

use ejreport::analysis::analyse;
use ejreport::units::FOOT;

const CASE: &str = include_str!("../../cases/expedition-dolly.yaml");

/// One row of Table 3: id, throw min/max (ft), max height min/max (ft), roll min/max.
type Row = (&'static str, [f64; 2], [f64; 2], [f64; 2]);

/// Table 3's predicted ranges as printed.
const TABLE_3: [Row; 5] = [
    ("1L", [77.0, 136.0], [12.0, 38.0], [1.65, 1.80]),
    ("3L", [5.0, 10.0], [16.0, 34.0], [2.04, 2.11]),
    ("1R", [80.0, 108.0], [13.0, 28.0], [0.87, 1.01]),
    ("2R", [64.0, 84.0], [12.0, 27.0], [1.88, 2.01]),
    ("3R", [3.0, 6.0], [15.0, 30.0], [1.36, 1.43]),
];

/// A known difference: id, quantity, end (0 min, 1 max), paper, ejreport rounded.
type Difference = (&'static str, &'static str, usize, f64, f64);

/// Known differences from the spreadsheet's time sampling.
const KNOWN_DIFFERENCES: [Difference; 2] = [
    ("1R", "throw", 1, 108.0, 107.0),
    ("2R", "throw", 1, 84.0, 83.0),
];

fn round_to(value: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    (value * scale).round() / scale
}

#[test]
fn table_3_predicted_ranges_are_reproduced() {
    let case =
        ejreport::case::parse(CASE, "expedition-dolly.yaml").expect("validation case parses");
    let analysis = analyse(&case);
    let mut exact = 0;
    let mut report = Vec::new();
    for (id, throw, height, roll) in TABLE_3 {
        let o = analysis
            .occupants
            .iter()
            .find(|o| o.occupant.id == id)
            .expect("occupant present");
        let v = o
            .validation
            .as_ref()
            .expect("observed values give a validation");
        // A corner with no candidate of the observed direction contributes nothing
        // (for 1L, two low-drag, high-friction corners have no upward candidate).
        assert_eq!(v.picks.len() + v.corners_without_pick.len(), 8, "{id}");
        assert!(v.picks.len() >= 6, "{id}: {} corners picked", v.picks.len());
        // The case file carries Table 3 as its published prediction, which the report prints.
        let published = v
            .observed
            .published
            .as_ref()
            .expect("published Table 3 values in the case");
        let feet =
            |b: ejreport::case::Bracket| [round_to(b.low / FOOT, 6), round_to(b.high / FOOT, 6)];
        assert_eq!(
            feet(published.throw.unwrap()),
            throw,
            "{id} published throw"
        );
        assert_eq!(
            feet(published.max_height.unwrap()),
            height,
            "{id} published height"
        );
        let r = published.roll.unwrap();
        assert_eq!([r.low, r.high], roll, "{id} published roll");
        let throw_ft = v.throw.expect("throw span");
        let height_ft = v.max_height.expect("height span");
        let roll_span = v.roll.expect("roll span");
        let ours = [
            (
                "throw",
                [throw_ft.min / FOOT, throw_ft.max / FOOT],
                throw,
                0,
            ),
            (
                "max_height",
                [height_ft.min / FOOT, height_ft.max / FOOT],
                height,
                0,
            ),
            ("roll", [roll_span.min, roll_span.max], roll, 2),
        ];
        for (name, values, paper, decimals) in ours {
            for end in 0..2 {
                let rounded = round_to(values[end], decimals);
                let unit = 10f64.powi(-decimals);
                report.push(format!(
                    "{id} {name}[{end}]: paper {} ours {} ({})",
                    paper[end], rounded, values[end]
                ));
                assert!(
                    (rounded - paper[end]).abs() <= unit * 1.000001,
                    "{id} {name}[{end}]: paper {}, ejreport {} (unrounded {}) differ by more than one unit of the last digit",
                    paper[end],
                    rounded,
                    values[end]
                );
                if (rounded - paper[end]).abs() < unit * 1e-6 {
                    exact += 1;
                } else {
                    let known = KNOWN_DIFFERENCES.iter().find(|(kid, kname, kend, _, _)| {
                        *kid == id && *kname == name && *kend == end
                    });
                    let (_, _, _, paper_value, expected) = known.unwrap_or_else(|| {
                        panic!("{id} {name}[{end}]: unexpected difference: paper {}, ejreport {rounded}", paper[end])
                    });
                    assert_eq!((*paper_value, *expected), (paper[end], rounded));
                }
            }
        }
    }
    assert_eq!(
        exact,
        28,
        "28 of 30 numbers match exactly:\n{}",
        report.join("\n")
    );
}

#[test]
fn known_differences_are_the_spreadsheet_sampling_ones() {
    // The exact maxima behind the two differences, to a tenth of a foot, as
    // stated in the report.
    let case = ejreport::case::parse(CASE, "expedition-dolly.yaml").unwrap();
    let analysis = analyse(&case);
    let max_throw = |id: &str| {
        let o = analysis
            .occupants
            .iter()
            .find(|o| o.occupant.id == id)
            .unwrap();
        round_to(o.validation.as_ref().unwrap().throw.unwrap().max / FOOT, 1)
    };
    assert_eq!(max_throw("1R"), 107.2);
    assert_eq!(max_throw("2R"), 83.3);
}

#[test]
fn figure_6_dummy_2r_has_eight_candidates() {
    // "The model predicts eight possible ejection scenarios" for 2R (Figure 6),
    // and "4 – 8 possible ejection scenarios for each occupant". Exact roots
    // also find, in one corner of 3L, a ninth: a close pair near roll 3.4
    // where the predicted rest position barely reaches 91 ft, which sampling
    // can miss. Two low-drag corners of 1L never reach its rest position.
    let case = ejreport::case::parse(CASE, "expedition-dolly.yaml").unwrap();
    let analysis = analyse(&case);
    let per_corner = |id: &str| -> Vec<usize> {
        let o = analysis
            .occupants
            .iter()
            .find(|o| o.occupant.id == id)
            .unwrap();
        let mut counts: Vec<usize> = (0..o.corners.len())
            .map(|c| {
                o.candidates
                    .iter()
                    .filter(|a| a.candidate.corner.index == c)
                    .count()
            })
            .collect();
        counts.sort();
        counts
    };
    assert_eq!(per_corner("2R"), [4, 4, 4, 8, 8, 8, 8, 8]);
    assert_eq!(per_corner("1R"), [4, 4, 4, 8, 8, 8, 8, 8]);
    assert_eq!(per_corner("1L"), [0, 0, 4, 4, 4, 6, 6, 6]);
    assert_eq!(per_corner("3L"), [5, 5, 5, 5, 6, 7, 8, 9]);
    assert_eq!(per_corner("3R"), [4, 4, 4, 4, 5, 5, 5, 5]);
}
