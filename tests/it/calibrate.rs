//! `ejreport calibrate`: the paper's Table 2 recomputed from its own rounded
//! inputs (eqs. 22 to 25 and the launch-radius fit of eqs. 11, 12), the
//! discrepancies stated side by side, and bad input diagnosed, never NaN.
//!
//! What Table 2's rounded inputs give (g = 32.2 ft/s², launch heights
//! derived from h_max and t_air by eq. 22):
//!
//! | ATD | friction paper / recomputed | radius (in) paper / recomputed |
//! |---|---|---|
//! | 1L | 0.56 / 0.639 (not reproduced) | 52 / 53.5 |
//! | 3L | 0.95 / 0.933 | 48 / 52.9 (not reproduced) |
//! | 1R, 525 deg/s | 0.67 / 0.672 | 55 / 55.8 |
//! | 1R, 615 deg/s | 0.67 / 0.672 | 48 / 47.7 |
//! | 2R | 0.73 / 0.725 | 46 / 44.8 |
//! | 3R | 1.24 / 1.238 | 41 / 40.8 |

use crate::common::{assert_error, ejreport};

use ejreport::calibrate::{
    self, Calibrated, Exclusion, FrictionError, Measured, Published, Severity,
    equivalent_max_height, launch_height_for, slide_friction,
};
use ejreport::case::{CaseErrors, Launch};
use ejreport::occupant::ejection::{
    ReleaseDirection, landing_vertical_speed, launch_position, launch_velocity, max_height,
    slide_distance, throw_distance, time_in_air,
};
use ejreport::units::{DEGREE, FOOT, INCH, MPH, PAPER_GRAVITY, UnitSystem};

const FILE: &str = "cases/expedition-calibration.yaml";
const TEXT: &str = include_str!("../../cases/expedition-calibration.yaml");
const G: f64 = PAPER_GRAVITY;

fn table2() -> Calibrated {
    let calibration = calibrate::parse(TEXT, FILE).unwrap_or_else(|e| panic!("{e}"));
    calibrate::calibrate(&calibration)
}

fn friction(c: &Calibrated, id: &str) -> f64 {
    c.fit(id).and_then(|f| f.slide_friction).expect(id)
}

fn radius_in(c: &Calibrated, id: &str) -> f64 {
    c.fit(id).and_then(|f| f.launch_radius).expect(id) / INCH
}

fn measured<'a>(c: &'a Calibrated, id: &str) -> &'a Measured {
    c.calibration
        .occupants
        .iter()
        .find(|m| m.id == id)
        .expect(id)
}

#[test]
fn table2_friction_reproduces_for_3l_1r_2r_3r() {
    let c = table2();
    for (id, paper) in [
        ("3L", 0.95),
        ("1R", 0.67),
        ("1R-revised", 0.67),
        ("2R", 0.73),
        ("3R", 1.24),
    ] {
        let mu = friction(&c, id);
        println!("{id} friction: published {paper}, recomputed {mu:.3}");
        assert!(
            (mu - paper).abs() <= 0.03,
            "{id}: friction {mu} vs Table 2's {paper}"
        );
        assert_eq!(measured(&c, id).published.slide_friction, Some(paper));
    }
}

#[test]
fn table2_launch_radius_reproduces_for_1r_both_roll_rates_2r_3r() {
    let c = table2();
    for (id, paper) in [
        ("1R", 55.0),
        ("1R-revised", 48.0),
        ("2R", 46.0),
        ("3R", 41.0),
    ] {
        let r = radius_in(&c, id);
        println!("{id} launch radius: published {paper} in, recomputed {r:.1} in");
        assert!(
            (r - paper).abs() <= 2.0,
            "{id}: radius {r} in vs Table 2's {paper} in"
        );
    }
    // The two 1R entries differ only in the roll rate: 525 and the revised 615 deg/s.
    assert!((measured(&c, "1R").roll_rate / DEGREE - 525.0).abs() < 1e-9);
    assert!((measured(&c, "1R-revised").roll_rate / DEGREE - 615.0).abs() < 1e-9);
}

#[test]
fn table2_discrepancies_are_stated_side_by_side() {
    let c = table2();
    let table = ejreport::export::calibration::to_table(&c);
    // 1L friction: Table 2 says 0.56; its rounded inputs give 0.639.
    let mu = friction(&c, "1L");
    println!("1L friction: published 0.56, recomputed {mu:.3}");
    assert!((mu - 0.639).abs() < 0.001, "{mu}");
    assert!((mu - 0.56).abs() > 0.03);
    // 3L launch radius: Table 2 says 48 in; the fit gives 52.9 in.
    let r = radius_in(&c, "3L");
    println!("3L launch radius: published 48 in, recomputed {r:.1} in");
    assert!((r - 52.9).abs() < 0.05, "{r}");
    assert!((r - 48.0).abs() > 2.0);
    // 1L launch radius: 53.5 in against 52 in, within 2 in, but the measured
    // launch velocity points 9.5 deg from the nominal release angle.
    let r = radius_in(&c, "1L");
    let fit = c.fit("1L").unwrap();
    let (nominal, implied) = (
        fit.release_angle / DEGREE,
        fit.implied_release_angle.unwrap() / DEGREE,
    );
    println!(
        "1L launch radius: published 52 in, recomputed {r:.1} in; release angle nominal \
         {nominal:.1} deg, implied {implied:.1} deg"
    );
    assert!((r - 53.5).abs() < 0.05 && (r - 52.0).abs() <= 2.0, "{r}");
    assert!((implied - nominal - 9.5).abs() < 0.1);

    // The table shows both values, marks the two differences, and lists them.
    let line = |id: &str| {
        table
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{id} ")))
            .unwrap_or_else(|| panic!("no row for {id}:\n{table}"))
            .to_string()
    };
    assert!(line("1L").contains("0.639 (0.56)*"), "{table}");
    assert!(line("1L").contains("53.5 (52) "), "{table}");
    assert!(line("3L").contains("52.9 (48)*"), "{table}");
    assert!(line("3L").contains("0.933 (0.95) "), "{table}");
    assert!(
        table.contains("46 of 48 reproduced within tolerance"),
        "{table}"
    );
    assert!(
        table.contains("1L sliding coefficient of friction: published 0.56, recomputed 0.639"),
        "{table}"
    );
    assert!(
        table.contains("3L launch radius: published 48 in, recomputed 52.9 in"),
        "{table}"
    );
    println!("{table}");
}

#[test]
fn every_other_table2_value_reproduces_within_the_papers_errors() {
    // h_max, launch and landing speed and angle, rest position: within
    // 1 ft, 1 mph, 1 deg ("most errors < 1 ft, 1 mph, and 1 deg").
    let c = table2();
    let mut disagreeing = Vec::new();
    for (m, fit) in c.pairs() {
        for cmp in calibrate::comparisons(m, fit) {
            let recomputed = cmp.recomputed.expect("every Table 2 value is computed");
            println!(
                "{} {}: published {:.2}, recomputed {:.2} (SI)",
                m.id, cmp.field.key, cmp.published, recomputed
            );
            if cmp.agrees() != Some(true) {
                disagreeing.push(format!("{} {}", m.id, cmp.field.key));
            }
        }
    }
    assert_eq!(
        disagreeing,
        ["1L slide_friction", "3L launch_radius"],
        "only the two known differences"
    );
    // Spot checks at the paper's rounding.
    let fit = c.fit("1R").unwrap();
    assert_eq!((fit.max_height.unwrap() / FOOT).round(), 31.0);
    assert_eq!((fit.launch_speed().unwrap() / MPH).round(), 41.0);
    assert_eq!((fit.landing_angle().unwrap() / DEGREE).round(), 46.0);
    let fit = c.fit("3R").unwrap();
    assert_eq!((fit.launch_angle().unwrap() / DEGREE).round(), -17.0);
    assert_eq!((fit.landing_speed().unwrap() / MPH).round(), 48.0);
    assert!(c.fits.iter().all(|f| f.diagnostics.is_empty()));
}

#[test]
fn launch_heights_are_derived_from_eq_22() {
    let c = table2();
    for m in &c.calibration.occupants {
        let h = m.published.max_height.unwrap();
        let derived = launch_height_for(h, m.time_in_air, G) / FOOT;
        assert!(
            (m.launch_height / FOOT - (derived * 100.0).round() / 100.0).abs() < 1e-9,
            "{}: file has {} ft, eq. 22 gives {derived} ft",
            m.id,
            m.launch_height / FOOT
        );
        let back = equivalent_max_height(m.launch_height, m.time_in_air, G);
        assert!((back - h).abs() < 0.02 * FOOT, "{}", m.id);
    }
}

#[test]
fn the_summary_follows_the_paper() {
    let c = table2();
    let s = &c.summary.slide_friction;
    // Friction over 1L, 1R (revised entry) and 2R: 3L and 3R were run over.
    assert_eq!(s.included, ["1L", "1R-revised", "2R"]);
    let excluded: Vec<&str> = s.excluded.iter().map(|(id, _)| id.as_str()).collect();
    assert_eq!(excluded, ["3L", "1R", "3R"]);
    let paper = s.published.unwrap();
    // The paper prints 0.66 for this mean of 0.56, 0.67 and 0.73.
    assert!((paper.mean - 0.6533).abs() < 1e-3);
    let ours = s.recomputed.unwrap();
    assert!((ours.mean - 0.679).abs() < 0.002, "{}", ours.mean);
    assert!((ours.min - 0.639).abs() < 0.001 && (ours.max - 0.725).abs() < 0.001);
    // Launch radius over all five ATDs, 1R revised: the paper's 41 – 52 in.
    let r = &c.summary.launch_radius;
    assert_eq!(r.included, ["1L", "3L", "1R-revised", "2R", "3R"]);
    let paper = r.published.unwrap();
    assert_eq!((paper.min / INCH, paper.max / INCH), (41.0, 52.0));
    let ours = r.recomputed.unwrap();
    assert!((ours.min / INCH - 40.8).abs() < 0.05 && (ours.max / INCH - 53.5).abs() < 0.05);
}

#[test]
fn eq_25_root_choice_reproduces_the_slide() {
    // The chosen root slides the occupant the measured distance through the
    // model's eq. 20; the other root would need μ v_z > v_x, which eq. 19
    // turns into no slide at all.
    let c = table2();
    for (m, fit) in c.pairs() {
        let (vx, vz) = (fit.landing_vx.unwrap(), fit.landing_vz.unwrap());
        let mu = fit.slide_friction.unwrap();
        let slid = slide_distance(vx, vz, mu, G);
        assert!(
            (slid - m.slide).abs() < 1e-9,
            "{}: {slid} vs {}",
            m.id,
            m.slide
        );
        assert!(vx - mu * vz > 0.0);
        let other = (vx * vx) / (vz * vz) / mu; // the roots multiply to (v_x/v_z)²
        assert!(vx - other * vz < 0.0, "{}", m.id);
        assert_eq!(slide_distance(vx, vz, other, G), 0.0);
    }
}

/// A measurement generated by the model itself (eqs. 9 to 21) from known
/// parameters.
fn synthetic(r: f64, mu: f64, roll: f64, phi: f64) -> Measured {
    let (x_cg, v_cg, omega) = (30.0 * FOOT, 25.0 * MPH, 500.0 * DEGREE);
    let alpha = roll * std::f64::consts::TAU + phi;
    let release = ReleaseDirection::of(alpha);
    let (x, z) = launch_position(x_cg, r, release);
    let (vx, vz) = launch_velocity(v_cg, omega, r, release);
    let h = max_height(z, vz, G);
    let t = time_in_air(vz, h, G);
    let throw = throw_distance(vx, t);
    let slide = slide_distance(vx, landing_vertical_speed(h, G), mu, G);
    Measured {
        id: "synthetic".into(),
        side: None,
        portal_angle: phi,
        vehicle_x: x_cg,
        vehicle_speed: v_cg,
        roll,
        roll_rate: omega,
        launch_height: z,
        time_in_air: t,
        throw,
        slide,
        launch: if vz > 0.0 { Launch::Up } else { Launch::Down },
        exclusion: Exclusion::default(),
        published: Published {
            rest_position: Some(x + throw + slide),
            max_height: Some(h),
            ..Published::default()
        },
    }
}

#[test]
fn a_model_generated_trajectory_calibrates_back_exactly() {
    for (r, mu, roll, phi) in [
        (1.3, 0.6, 1.76, 130.0 * DEGREE),
        (1.1, 0.9, 1.27, 35.0 * DEGREE),
    ] {
        let m = synthetic(r, mu, roll, phi);
        let fit = calibrate::fit(&m, G, UnitSystem::Us);
        assert!(fit.diagnostics.is_empty(), "{:?}", fit.diagnostics);
        assert!((fit.launch_radius.unwrap() - r).abs() < 1e-9);
        assert!((fit.slide_friction.unwrap() - mu).abs() < 1e-9);
        assert!((fit.max_height.unwrap() - m.published.max_height.unwrap()).abs() < 1e-9);
        assert!((fit.rest_x.unwrap() - m.published.rest_position.unwrap()).abs() < 1e-9);
        assert!(fit.velocity_misfit.unwrap() < 1e-9);
        assert!((fit.implied_release_angle.unwrap() - fit.release_angle).abs() < 1e-9);
    }
}

const GOOD: &str = "\
title: Test calibration
calibration:
  - id: A
    side: leading
    vehicle_x: 50 ft
    vehicle_speed: 22 mph
    roll: 1.76
    roll_rate: 467 deg/s
    launch_height: 6.39 ft
    time_in_air: 1.62 s
    throw: 100 ft
    slide: 44 ft
    launch: up
";

fn fails(from: &str, to: &str) -> CaseErrors {
    assert!(GOOD.contains(from), "fixture lacks {from:?}");
    match calibrate::parse(&GOOD.replacen(from, to, 1), "cal.yaml") {
        Ok(_) => panic!("expected an error for {to:?}"),
        Err(e) => e,
    }
}

fn good_with(from: &str, to: &str) -> Calibrated {
    assert!(GOOD.contains(from), "fixture lacks {from:?}");
    let c =
        calibrate::parse(&GOOD.replacen(from, to, 1), "cal.yaml").unwrap_or_else(|e| panic!("{e}"));
    calibrate::calibrate(&c)
}

#[test]
fn the_fixture_is_valid() {
    let c = good_with("title", "title");
    assert!(c.fits[0].diagnostics.is_empty());
    assert_eq!(c.calibration.gravity, PAPER_GRAVITY);
}

#[test]
fn values_wrong_on_their_own_are_field_errors() {
    let e = fails("time_in_air: 1.62 s", "time_in_air: 0 s");
    assert_error(
        &e,
        "calibration[0].time_in_air",
        10,
        18,
        "greater than zero",
    );
    let e = fails("time_in_air: 1.62 s", "time_in_air: -1.62 s");
    assert_error(
        &e,
        "calibration[0].time_in_air",
        10,
        18,
        "greater than zero",
    );
    let e = fails("launch_height: 6.39 ft", "launch_height: -1 ft");
    assert_error(&e, "calibration[0].launch_height", 9, 20, "zero or more");
    let e = fails("throw: 100 ft", "throw: 0 ft");
    assert_error(&e, "calibration[0].throw", 11, 12, "must not be zero");
    let e = fails("roll_rate: 467 deg/s", "roll_rate: 467");
    assert_error(&e, "calibration[0].roll_rate", 8, 16, "like `467 deg/s`");
    let e = fails("slide: 44 ft", "slide: 44 mph");
    assert_error(&e, "calibration[0].slide", 12, 12, "unknown unit `mph`");
    let e = fails("    side: leading\n", "");
    assert_error(&e, "calibration[0]", 3, 5, "missing the portal");
    let e = fails(
        "launch: up\n",
        "launch: up\n    exclude_from_summary: \"\"\n",
    );
    assert_error(
        &e,
        "calibration[0].exclude_from_summary",
        14,
        27,
        "give the reason",
    );
    let e = fails(
        "launch: up\n",
        "launch: up\n    published: {launch_radius: 52}\n",
    );
    assert_error(
        &e,
        "calibration[0].published.launch_radius",
        14,
        32,
        "has no unit",
    );
}

#[test]
fn structure_errors_name_the_field() {
    let e = fails("    roll: 1.76\n", "    roll: 1.76\n    rol: 2\n");
    assert!(e.errors[0].message.contains("unknown field `rol`"), "{e}");
    assert_eq!(e.errors[0].position.map(|p| p.line), Some(8));
    let e = fails("    launch: up\n", "");
    assert!(
        e.errors[0].message.contains("missing field `launch`"),
        "{e}"
    );
    let e = fails("launch: up", "launch: sideways");
    assert!(
        e.errors[0].message.contains("unknown variant `sideways`"),
        "{e}"
    );
    let doubled = format!("{GOOD}{}", &GOOD[GOOD.find("  - id").unwrap()..]);
    let e = calibrate::parse(&doubled, "cal.yaml").unwrap_err();
    assert!(e.mentions("calibration[1].id"), "{e}");
    assert!(e.to_string().contains("duplicate occupant id `A`"), "{e}");
}

#[test]
fn a_case_file_is_pointed_to_solve() {
    let case = include_str!("../../cases/expedition-dolly.yaml");
    let e = calibrate::parse(case, "case.yaml").unwrap_err();
    assert!(e.to_string().contains("this is a case file"), "{e}");
    assert!(e.to_string().contains("ejreport solve"), "{e}");
    assert!(!calibrate::is_calibration(case));
    assert!(calibrate::is_calibration(TEXT));
}

/// No output format shows a NaN or an infinity.
fn assert_no_nan(c: &Calibrated) {
    let csv = ejreport::export::calibration::to_csv(c).unwrap();
    let json = ejreport::export::calibration::to_json(c);
    let table = ejreport::export::calibration::to_table(c);
    for (name, text) in [("csv", &csv), ("json", &json), ("table", &table)] {
        let lower = text.to_lowercase();
        let bad = lower
            .split(|c: char| !c.is_alphanumeric())
            .any(|word| ["nan", "inf", "infinity"].contains(&word));
        assert!(!bad && !lower.contains("n/a"), "{name}:\n{text}");
    }
    serde_json::from_str::<serde_json::Value>(&json).expect("valid JSON");
}

fn error_of(c: &Calibrated) -> String {
    let fit = &c.fits[0];
    let errors: Vec<&str> = fit
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .map(|d| d.message.as_str())
        .collect();
    assert_eq!(errors.len(), 1, "{:?}", fit.diagnostics);
    errors[0].to_string()
}

#[test]
fn a_slide_eq_25_cannot_satisfy_is_a_diagnostic() {
    // A short slide against the landing motion: negative discriminant.
    let c = good_with("slide: 44 ft", "slide: -3 ft");
    let message = error_of(&c);
    assert!(message.contains("no real root"), "{message}");
    assert!(message.contains("slide -3 ft"), "{message}");
    assert_eq!(c.fits[0].slide_friction, None);
    assert!(
        c.fits[0].launch_radius.is_some(),
        "the radius does not depend on the slide"
    );
    assert!(c.summary.slide_friction.unavailable == ["A"]);
    assert_no_nan(&c);
    // A long one: both roots negative.
    let c = good_with("slide: 44 ft", "slide: -400 ft");
    assert!(error_of(&c).contains("no positive root"));
    assert_no_nan(&c);
    // The library function says which.
    assert!(matches!(
        slide_friction(60.0, 30.0, -1.0, G),
        Err(FrictionError::NoRealRoot { .. })
    ));
}

#[test]
fn a_launch_direction_the_flight_contradicts_is_a_diagnostic() {
    // From 6.39 ft, a 1.62 s flight starts upward; `down` contradicts it.
    let c = good_with("launch: up", "launch: down");
    let message = error_of(&c);
    assert!(message.contains("`launch: down` contradicts"), "{message}");
    assert!(message.contains("starts upward"), "{message}");
    let fit = &c.fits[0];
    assert_eq!((fit.launch_speed(), fit.launch_radius), (None, None));
    assert!(fit.slide_friction.is_some() && fit.max_height.is_some());
    assert_no_nan(&c);
}

#[test]
fn no_positive_radius_is_a_diagnostic() {
    // The vehicle outruns the occupant at a release angle near 90°, where
    // the perimeter moves forward: no positive radius fits.
    let c = good_with("vehicle_speed: 22 mph", "vehicle_speed: 90 mph");
    let c2 = {
        let text = GOOD
            .replace("vehicle_speed: 22 mph", "vehicle_speed: 90 mph")
            .replace("side: leading", "portal_angle: 90 deg")
            .replace("roll: 1.76", "roll: 0");
        calibrate::calibrate(&calibrate::parse(&text, "cal.yaml").unwrap())
    };
    for c in [&c, &c2] {
        let message = error_of(c);
        assert!(message.contains("no positive launch radius"), "{message}");
        assert_eq!(c.fits[0].launch_radius, None);
        assert_eq!(c.fits[0].rest_x, None);
        assert_no_nan(c);
    }
}

#[test]
fn a_zero_slide_gives_the_least_friction_with_a_note() {
    let c = good_with("slide: 44 ft", "slide: 0 ft");
    let fit = &c.fits[0];
    let (vx, vz) = (fit.landing_vx.unwrap(), fit.landing_vz.unwrap());
    assert!((fit.slide_friction.unwrap() - vx / vz).abs() < 1e-12);
    assert_eq!(fit.diagnostics.len(), 1);
    assert_eq!(fit.diagnostics[0].severity, Severity::Note);
    assert!(fit.diagnostics[0].message.contains("least friction"));
}

#[test]
fn hand_built_bad_measurements_never_give_nan() {
    let mut m = synthetic(1.3, 0.6, 1.76, 130.0 * DEGREE);
    m.time_in_air = 0.0;
    m.launch_height = -1.0;
    let fit = calibrate::fit(&m, G, UnitSystem::Us);
    assert!(fit.has_errors());
    assert_eq!(fit.max_height, None);
    assert_eq!(fit.slide_friction, None);
    let messages: Vec<String> = fit.diagnostics.iter().map(|d| d.to_string()).collect();
    assert!(
        messages
            .iter()
            .any(|d| d.contains("time_in_air must be greater than zero"))
    );
    assert!(
        messages
            .iter()
            .any(|d| d.contains("launch_height must be zero or more"))
    );
}

#[test]
fn si_units_name_their_columns() {
    let c = calibrate::calibrate(
        &calibrate::parse(&TEXT.replace("units: us", "units: si"), FILE).unwrap(),
    );
    let csv = ejreport::export::calibration::to_csv(&c).unwrap();
    let header = csv.lines().next().unwrap();
    for column in [
        "max_height_m",
        "launch_speed_kmh",
        "launch_radius_cm",
        "published_launch_radius_cm",
    ] {
        assert!(header.split(',').any(|h| h == column), "{header}");
    }
    let table = ejreport::export::calibration::to_table(&c);
    assert!(
        table.contains("r (cm)") && table.contains("h_max (m)"),
        "{table}"
    );
}

#[test]
fn cli_csv_has_one_row_per_occupant_with_the_issue_columns() {
    let out = ejreport(&["calibrate", FILE, "--format", "csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    for column in [
        "occupant",
        "max_height_ft",
        "launch_speed_mph",
        "launch_angle_deg",
        "landing_speed_mph",
        "landing_angle_deg",
        "slide_friction",
        "launch_radius_in",
        "release_angle_deg",
        "implied_release_angle_deg",
        "published_slide_friction",
        "published_launch_radius_in",
    ] {
        assert!(
            header.iter().any(|h| h == column),
            "no {column} in {header:?}"
        );
    }
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let ids: Vec<&str> = rows.iter().map(|r| &r[0]).collect();
    assert_eq!(ids, ["1L", "3L", "1R", "1R-revised", "2R", "3R"]);
    let at = |row: &csv::StringRecord, column: &str| -> f64 {
        row[header.iter().position(|h| h == column).unwrap()]
            .parse()
            .unwrap()
    };
    assert!((at(&rows[0], "slide_friction") - 0.639).abs() < 0.001);
    assert_eq!(at(&rows[0], "published_slide_friction"), 0.56);

    let out = ejreport(&["calibrate", FILE, "--format", "json"]);
    assert!(out.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["occupants"].as_array().unwrap().len(), 6);
    assert_eq!(doc["summary"]["slide_friction"]["included"][0], "1L");
}

#[test]
fn cli_solve_and_check_point_a_calibration_file_to_calibrate() {
    for command in ["solve", "check"] {
        let out = ejreport(&[command, FILE]);
        assert_eq!(out.status.code(), Some(2), "{command}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.contains("this is a calibration file")
                && stderr.contains(&format!("use `ejreport calibrate {FILE}`")),
            "{command}: {stderr}"
        );
    }
    let out = ejreport(&["calibrate", "cases/expedition-dolly.yaml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("use `ejreport solve`"));
}

#[test]
fn cli_reports_diagnostics_and_fails_but_still_prints() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.yaml");
    std::fs::write(&path, GOOD.replace("slide: 44 ft", "slide: -3 ft")).unwrap();
    let out = ejreport(&["calibrate", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stdout.contains("diagnostics:") && stdout.contains("A: error: no slide friction"),
        "{stdout}"
    );
    assert!(stderr.contains("A: no slide friction"), "{stderr}");
    // A field error: nothing printed, the position given.
    std::fs::write(
        &path,
        GOOD.replace("time_in_air: 1.62 s", "time_in_air: 0 s"),
    )
    .unwrap();
    let out = ejreport(&["calibrate", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(":10:18: calibration[0].time_in_air: must be greater than zero"),
        "{stderr}"
    );
}
