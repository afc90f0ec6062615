//! Measured evidence (`measured:`) and the model error (`model_sd`): how a
//! case file states them, a clear error for every mistake, and what they
//! do to the posterior.

use ejreport::case::{MeasuredQuantity, Observation, parse};
use ejreport::uncertainty::{self, measured};

use crate::common::assert_error;

const GOOD: &str = "\
title: Test case
vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]
uncertainty:
  draws: 400
  seed: 3
  model_sd: 2 ft
occupants:
  - id: 1L
    side: leading
    launch_radius: [48 in, 54 in]
    slide_friction: [0.5, 0.7]
    rest_position: 191 ft
    measured:
      - quantity: landing_position
        value: 147 ft
        sd: 3 ft
      - quantity: roll
        range: [1.5, 2.5]
";

fn fails(from: &str, to: &str) -> ejreport::case::CaseErrors {
    crate::common::edit_fails(GOOD, from, to)
}

#[test]
fn measurements_and_the_model_error_are_read_in_si() {
    let case = parse(GOOD, "case.yaml").unwrap();
    let settings = case.uncertainty.unwrap();
    let o = &case.occupants[0];
    assert_eq!(settings.model_sd, 2.0 * 0.3048);
    // σ_R = √(rest_sd² + model_sd²) = √(1 + 4) ft.
    assert!((o.rest_sigma(&settings) - 5f64.sqrt() * 0.3048).abs() < 1e-15);
    assert_eq!(o.measured.len(), 2);
    assert_eq!(o.measured[0].quantity, MeasuredQuantity::LandingPosition);
    assert_eq!(
        o.measured[0].observation,
        Observation::Normal {
            value: 147.0 * 0.3048,
            sd: 3.0 * 0.3048
        }
    );
    assert_eq!(
        o.measured[1].observation,
        Observation::Range {
            low: 1.5,
            high: 2.5
        }
    );
    // An occupant's own model error overrides the case's; 0 turns it off.
    let own = parse(
        &GOOD.replace(
            "rest_position: 191 ft",
            "rest_position: 191 ft\n    model_sd: 0",
        ),
        "c.yaml",
    )
    .unwrap();
    assert_eq!(own.occupants[0].rest_sigma(&settings), 0.3048);
}

#[test]
fn bad_measurements_are_named_with_their_line_and_column() {
    assert_error(
        &fails("quantity: landing_position", "quantity: landing"),
        "occupants[0].measured[0].quantity",
        17,
        19,
        "expected one of landing_position, throw",
    );
    assert_error(
        &fails("sd: 3 ft", "sd: 0 ft"),
        "occupants[0].measured[0].sd",
        19,
        13,
        "",
    );
    assert_error(
        &fails("sd: 3 ft", "sd: 3"),
        "occupants[0].measured[0].sd",
        19,
        13,
        "unit",
    );
    assert_error(
        &fails("range: [1.5, 2.5]", "range: [2.5, 1.5]"),
        "occupants[0].measured[1].range[1]",
        21,
        22,
        "below its low end",
    );
    assert_error(
        &fails("range: [1.5, 2.5]", "range: [1.5]"),
        "occupants[0].measured[1].range",
        21,
        16,
        "expected `[low, high]`",
    );
    assert_error(
        &fails("        sd: 3 ft\n", ""),
        "occupants[0].measured[0]",
        17,
        9,
        "`value` with `sd`, or `range",
    );
    assert_error(
        &fails("model_sd: 2 ft", "model_sd: -2 ft"),
        "uncertainty.model_sd",
        9,
        13,
        "",
    );
}

/// The validation case's 1L alone, with the measurements of `extra` (YAML
/// list items under `measured:`).
fn one_occupant(extra: &str) -> ejreport::case::Case {
    let text = std::fs::read_to_string(crate::common::repo("cases/expedition-dolly.yaml")).unwrap();
    let rest = "    rest_position: 191 ft\n";
    let text = match extra {
        "" => text,
        _ => text.replacen(rest, &format!("{rest}    measured:\n{extra}"), 1),
    };
    let mut case = parse(&text, "expedition-dolly.yaml").unwrap();
    case.occupants.truncate(1);
    case
}

#[test]
fn a_normal_measurement_multiplies_every_ejection_by_its_density() {
    // Where Laplace's method and the quadrature both apply, the masses with
    // a landing measurement equal those of a brute-force midpoint sum of
    // the density with the factor (a sum this test computes itself from
    // the model's ejections, 400,000 cells over the whole roll).
    let case = one_occupant(
        "      - quantity: landing_position\n        value: 147 ft\n        sd: 4 ft\n",
    );
    let occupant = &case.occupants[0];
    let settings = case.uncertainty.unwrap();
    let sigma = occupant.rest_sigma(&settings);
    let p = uncertainty::Parameters::from_values(&[0.4, 51.0 * 0.0254, 0.6]);
    let model = uncertainty::model_at(&case, occupant, &p).unwrap();
    let context = ejreport::verdict::Context::for_occupant(&case, occupant);
    let total: f64 = uncertainty::masses_of(&model, &context, sigma, settings.prior)
        .iter()
        .map(|m| m.mass)
        .sum();
    let duration = model.motion.duration();
    let cells = 400_000;
    let dt = duration / cells as f64;
    let target = 191.0 * 0.3048;
    let brute: f64 = (0..cells)
        .map(|i| {
            let e = model.eject((i as f64 + 0.5) * dt);
            let rest = measured::normal_density(e.rest_x - target, sigma);
            let (factor, inside) = measured::factors(&occupant.measured, &e);
            let kept = inside
                && !ejreport::verdict::excludes(
                    &ejreport::verdict::Judged {
                        ejection: &e,
                        launch_radius: model.occupant.launch_radius,
                        direction_error: 0.0,
                    },
                    &context,
                );
            if kept {
                rest * factor / duration * dt
            } else {
                0.0
            }
        })
        .sum();
    assert!(total > 0.0);
    let relative = (total - brute).abs() / brute;
    assert!(
        relative < 2e-4,
        "masses {total} against the sum {brute}: {relative}"
    );
    // Without the measurement the total differs: the factor is applied.
    let plain = one_occupant("");
    let context = ejreport::verdict::Context::for_occupant(&plain, &plain.occupants[0]);
    let without: f64 = uncertainty::masses_of(&model, &context, sigma, settings.prior)
        .iter()
        .map(|m| m.mass)
        .sum();
    assert!((without - total).abs() > 0.1 * without, "{without} {total}");
}

#[test]
fn a_range_measurement_excludes_what_lies_outside_it() {
    // A roll range keeps only the scenarios whose ejections lie in it.
    let case = one_occupant("      - quantity: roll\n        range: [1.5, 2.0]\n");
    let occupant = &case.occupants[0];
    let settings = case.uncertainty.unwrap();
    let p = uncertainty::Parameters::from_values(&[0.4, 51.0 * 0.0254, 0.6]);
    let model = uncertainty::model_at(&case, occupant, &p).unwrap();
    let context = ejreport::verdict::Context::for_occupant(&case, occupant);
    let masses = uncertainty::masses_of(
        &model,
        &context,
        occupant.rest_sigma(&settings),
        settings.prior,
    );
    assert!(masses.iter().any(|m| m.mass > 0.0));
    for m in &masses {
        for node in m.nodes.iter().filter(|n| n.mass > 0.0) {
            assert!(
                (1.5 - 1e-9..=2.0 + 1e-9).contains(&node.roll),
                "{}: mass at roll {}",
                m.id,
                node.roll
            );
        }
    }
}
