//! Each rule on its boundary: the quarter-turn cutoff, glazing, forward
//! release, constraints, launch direction, the curving-path direction and
//! the run-over flag; and all rules together.

use super::*;

// ---------------------------------------------------------------------------
// 1. Quarter-turn cutoff
// ---------------------------------------------------------------------------

#[test]
fn quarter_turn_excludes_below_the_cutoff_and_keeps_it_exactly() {
    let f = Fixture::new();
    assert_eq!(f.evidence.min_roll, 0.25, "default cutoff");
    // Just inside: exactly a quarter turn (0.25 · 2π / 2π is exact).
    assert_eq!(at_roll(0.25).roll_number(), 0.25);
    assert_eq!(quarter_turn(&at_roll(0.25), &f.ctx()), None);
    assert_eq!(quarter_turn(&at_roll(0.251), &f.ctx()), None);
    // Just outside.
    let text = f.excluded(quarter_turn(&at_roll(0.2499), &f.ctx()), Rule::QuarterTurn);
    assert!(
        text.starts_with("before the quarter-turn cutoff ("),
        "{text}"
    );
    let text = f.excluded(quarter_turn(&at_roll(0.24), &f.ctx()), Rule::QuarterTurn);
    assert_eq!(text, "before the quarter-turn cutoff (0.24 < 0.25 rolls)");
}

#[test]
fn quarter_turn_cutoff_is_configurable_and_zero_disables_it() {
    let mut f = Fixture::new();
    f.evidence.min_roll = 0.5;
    assert_eq!(quarter_turn(&at_roll(0.5), &f.ctx()), None);
    let text = f.excluded(quarter_turn(&at_roll(0.42), &f.ctx()), Rule::QuarterTurn);
    assert_eq!(text, "before the quarter-turn cutoff (0.42 < 0.50 rolls)");
    f.evidence.min_roll = 0.0;
    assert_eq!(quarter_turn(&at_roll(0.0), &f.ctx()), None);
    assert_eq!(quarter_turn(&at_roll(0.01), &f.ctx()), None);
}

// ---------------------------------------------------------------------------
// 2. Glazing
// ---------------------------------------------------------------------------

fn glass(opened_at: OpenedAt) -> Option<Glazing> {
    Some(Glazing {
        portal: "right front window".to_string(),
        opened_at,
    })
}

#[test]
fn glazing_by_roll_number() {
    let mut f = Fixture::new();
    f.glazing = glass(OpenedAt::Roll(0.6));
    let text = f.excluded(glazing(&at_roll(0.42), &f.ctx()), Rule::Glazing);
    assert_eq!(
        text,
        "before glass break of right front window (0.42 < 0.60 rolls)"
    );
    // Just outside and just inside the boundary.
    assert!(glazing(&at_roll(0.6 - 1e-9), &f.ctx()).is_some());
    let at = Ejection {
        roll_angle: 0.6 * TAU,
        ..standard()
    };
    assert_eq!(at.roll_number(), 0.6);
    assert_eq!(glazing(&at, &f.ctx()), None);
    assert_eq!(glazing(&at_roll(0.61), &f.ctx()), None);
}

#[test]
fn glazing_by_time() {
    let mut f = Fixture::new();
    f.glazing = glass(OpenedAt::Time(0.45));
    let early = Ejection {
        time: 0.449,
        ..at_roll(2.0)
    };
    let text = f.excluded(glazing(&early, &f.ctx()), Rule::Glazing);
    assert_eq!(
        text,
        "before glass break of right front window (0.449 < 0.450 s)"
    );
    // The time rule ignores the roll number.
    let on_time = Ejection {
        time: 0.45,
        ..at_roll(0.0)
    };
    assert_eq!(glazing(&on_time, &f.ctx()), None);
    let just_before = Ejection {
        time: 0.45 - 1e-12,
        ..at_roll(3.0)
    };
    assert!(glazing(&just_before, &f.ctx()).is_some());
}

#[test]
fn open_glazing_and_missing_glazing_exclude_nothing() {
    let mut f = Fixture::new();
    f.glazing = glass(OpenedAt::Open);
    assert_eq!(glazing(&at_roll(0.0), &f.ctx()), None);
    f.glazing = None;
    assert_eq!(glazing(&at_roll(0.0), &f.ctx()), None);
}

// ---------------------------------------------------------------------------
// 3. Obstacles
// ---------------------------------------------------------------------------

// ---------------------------------------------------------------------------

fn released(angle: f64) -> Ejection {
    Ejection {
        release_angle: angle,
        ..standard()
    }
}

#[test]
fn forward_release_keeps_0_to_180_exclusive_modulo_360() {
    let mut f = Fixture::new();
    // Off by default.
    assert_eq!(forward_release(&released(270.0 * DEGREE), &f.ctx()), None);
    f.evidence.forward_release_only = true;
    for kept in [
        1e-9,
        1.0 * DEGREE,
        90.0 * DEGREE,
        PI - 1e-9,
        TAU + 1e-6,
        2.0 * TAU + 179.9 * DEGREE,
    ] {
        assert_eq!(
            forward_release(&released(kept), &f.ctx()),
            None,
            "{}",
            kept / DEGREE
        );
    }
    for out in [
        0.0,
        PI,
        PI + 1e-9,
        359.9 * DEGREE,
        TAU,
        -DEGREE,
        3.0 * TAU + 200.0 * DEGREE,
    ] {
        assert!(
            forward_release(&released(out), &f.ctx()).is_some(),
            "{}",
            out / DEGREE
        );
    }
    let text = f.excluded(
        forward_release(&released(550.0 * DEGREE), &f.ctx()),
        Rule::ForwardRelease,
    );
    assert_eq!(
        text,
        "backward release (release angle 190 deg modulo 360, outside 0–180 deg)"
    );
}

// ---------------------------------------------------------------------------
// 5. Constraints and launch direction
// ---------------------------------------------------------------------------

fn bound(
    quantity: ConstrainedQuantity,
    min: Option<f64>,
    max: Option<f64>,
    because: Option<&str>,
) -> Constraint {
    Constraint {
        quantity,
        min,
        max,
        because: because.map(str::to_string),
    }
}

#[test]
fn constraint_max_is_inclusive() {
    let f = Fixture::new();
    let c = bound(
        ConstrainedQuantity::MaxHeight,
        None,
        Some(20.0 * FOOT),
        Some("no injuries consistent with a 30 ft fall"),
    );
    let high = |h: f64| {
        candidate(Ejection {
            max_height: h,
            ..standard()
        })
    };
    assert_eq!(constraint_check(&high(20.0 * FOOT), &c, &f.ctx()), None);
    assert!(constraint_check(&high(20.0 * FOOT * (1.0 + 1e-12)), &c, &f.ctx()).is_some());
    let text = f.excluded(
        constraint_check(&high(25.0 * FOOT), &c, &f.ctx()),
        Rule::Constraint,
    );
    assert_eq!(
        text,
        "max_height 25.0 ft > 20.0 ft max: no injuries consistent with a 30 ft fall"
    );
}

#[test]
fn constraint_min_is_inclusive_and_because_is_optional() {
    let f = Fixture::new();
    let c = bound(
        ConstrainedQuantity::LandingSpeed,
        Some(20.0 * MPH),
        None,
        None,
    );
    // Landing speed is √(vx² + vz²) at landing (eqs. 14, 15).
    let landing = |vx: f64, vz: f64| {
        candidate(Ejection {
            landing_vx: vx,
            landing_vz: vz,
            ..standard()
        })
    };
    // 3-4-5: exactly 20 mph.
    let v = 20.0 * MPH;
    assert_eq!(landing(0.6 * v, 0.8 * v).ejection.landing_speed(), v);
    assert_eq!(
        constraint_check(&landing(0.6 * v, 0.8 * v), &c, &f.ctx()),
        None
    );
    assert!(constraint_check(&landing(0.6 * v, 0.8 * v * (1.0 - 1e-12)), &c, &f.ctx()).is_some());
    let text = f.excluded(
        constraint_check(&landing(19.0 * MPH, 0.0), &c, &f.ctx()),
        Rule::Constraint,
    );
    assert_eq!(text, "landing_speed 19.0 mph < 20.0 mph min");
}

#[test]
fn every_quantity_bounds_the_right_value() {
    let f = Fixture::new();
    let mut e = standard();
    e.slide = -30.0 * FOOT; // a backwards slide: its length is 30 ft
    e.throw = 90.0 * FOOT;
    e.roll_angle = 1.5 * TAU;
    e.time_in_air = 1.5;
    let c = candidate(e);
    let check = |q, min: Option<f64>, max: Option<f64>| {
        constraint_check(&c, &bound(q, min, max, None), &f.ctx())
    };
    use ConstrainedQuantity::*;
    // Inside: each is its own value, bounds inclusive.
    assert_eq!(check(Slide, Some(30.0 * FOOT), Some(30.0 * FOOT)), None);
    assert_eq!(check(Throw, Some(90.0 * FOOT), Some(90.0 * FOOT)), None);
    assert_eq!(check(Roll, Some(1.5), Some(1.5)), None);
    assert_eq!(check(TimeInAir, Some(1.5), Some(1.5)), None);
    assert_eq!(
        check(MaxHeight, Some(e.max_height), Some(e.max_height)),
        None
    );
    // Outside, with the value in display units.
    assert_eq!(
        f.excluded(check(Slide, None, Some(25.0 * FOOT)), Rule::Constraint),
        "slide 30.0 ft > 25.0 ft max"
    );
    assert_eq!(
        f.excluded(check(Throw, Some(100.0 * FOOT), None), Rule::Constraint),
        "throw 90.0 ft < 100.0 ft min"
    );
    assert_eq!(
        f.excluded(check(Roll, Some(1.6), None), Rule::Constraint),
        "roll 1.50 < 1.60 min"
    );
    assert_eq!(
        f.excluded(check(TimeInAir, None, Some(1.2)), Rule::Constraint),
        "time_in_air 1.50 s > 1.20 s max"
    );
}

#[test]
fn launch_direction_splits_at_90_degrees() {
    let mut f = Fixture::new();
    let at = |deg: f64| candidate(released(deg * DEGREE));
    assert_eq!(
        launch_direction(&at(120.0), &f.ctx()),
        None,
        "no evidence, no rule"
    );
    f.occupant.launch = Some(Launch::Up);
    assert_eq!(launch_direction(&at(89.999), &f.ctx()), None);
    assert_eq!(launch_direction(&at(-89.999), &f.ctx()), None);
    let text = f.excluded(
        launch_direction(&at(90.001), &f.ctx()),
        Rule::LaunchDirection,
    );
    assert_eq!(text, "launched down, evidence requires up");
    f.occupant.launch = Some(Launch::Down);
    assert_eq!(launch_direction(&at(90.001), &f.ctx()), None);
    assert_eq!(launch_direction(&at(269.999 + 720.0), &f.ctx()), None);
    let text = f.excluded(
        launch_direction(&at(270.001 + 720.0), &f.ctx()),
        Rule::LaunchDirection,
    );
    assert_eq!(text, "launched up, evidence requires down");
}

// ---------------------------------------------------------------------------
// 6. Curving path: direction rule on hand-built candidates
// ---------------------------------------------------------------------------

#[test]
fn direction_tolerance_boundary() {
    let mut f = Fixture::new();
    let tol = f.evidence.direction_tolerance;
    assert_eq!(tol, 10.0 * DEGREE, "default tolerance");
    let off = |err: f64| Candidate {
        direction_error: err,
        ..candidate(standard())
    };
    // A scalar rest position keeps the straight-line model: no direction rule.
    assert_eq!(direction(&off(90.0 * DEGREE), &f.ctx()), None);
    f.occupant.rest_position = RestPosition::Plan {
        x: 140.0 * FOOT,
        y: 12.0 * FOOT,
    };
    assert_eq!(direction(&off(tol), &f.ctx()), None);
    assert_eq!(direction(&off(9.99 * DEGREE), &f.ctx()), None);
    assert!(direction(&off(tol + 1e-12), &f.ctx()).is_some());
    let text = f.excluded(direction(&off(12.34 * DEGREE), &f.ctx()), Rule::Direction);
    assert_eq!(
        text,
        "rest position lies 12.3 deg off the heading at ejection (tolerance 10.0 deg)"
    );
    f.evidence.direction_tolerance = 0.0;
    assert_eq!(direction(&off(0.0), &f.ctx()), None);
    assert!(direction(&off(1e-12), &f.ctx()).is_some());
}

#[test]
fn direction_of_a_backwards_travel_is_measured_against_the_reverse_heading() {
    // The occupant comes to rest 2 m behind the CG at ejection (D < 0): the
    // predicted rest is P + D u, on the −u side. A documented rest exactly
    // there lies 180° from u but 0° from the predicted line of travel, and
    // the solver measures `direction_error` from that line of travel (−u).
    let mut f = Fixture::new();
    f.occupant.rest_position = RestPosition::Plan { x: 28.0, y: 0.0 };
    let mut e = standard();
    e.vehicle_x = 30.0;
    e.rest_x = 28.0;
    let c = Candidate {
        direction_error: 0.0,
        rest_plan: (28.0, 0.0),
        ..candidate(e)
    };
    assert_eq!(direction(&c, &f.ctx()), None);
    // 5° off the reverse heading: inside the tolerance; 11°: outside.
    let off = |deg: f64| Candidate {
        direction_error: deg * DEGREE,
        ..c.clone()
    };
    assert_eq!(direction(&off(5.0), &f.ctx()), None);
    let text = f.excluded(direction(&off(11.0), &f.ctx()), Rule::Direction);
    assert!(
        text.starts_with("rest position lies 11.0 deg off"),
        "{text}"
    );
}

// ---------------------------------------------------------------------------
// 7. Run over (flag)
// ---------------------------------------------------------------------------

#[test]
fn run_over_flags_a_documented_rest_where_the_vehicle_passed_after_the_ejection() {
    let mut f = Fixture::new();
    let r = 48.0 * INCH;
    let reach = 106.0 * FOOT + r; // the vehicle's front at rest: 110 ft
    let at = |vehicle_x: f64| Ejection {
        vehicle_x,
        // The predicted rest is not what is compared: the documented one is.
        rest_x: 1000.0 * FOOT,
        ..standard()
    };
    let mut flagged = |rest: f64, vehicle_x: f64| {
        f.occupant.rest_position = RestPosition::Along(rest);
        run_over(&at(vehicle_x), r, &f.ctx())
    };
    // Up to the vehicle's front at rest, not beyond.
    assert!(flagged(reach - 1e-9, 0.0).is_some());
    assert_eq!(flagged(reach, 0.0), None);
    // From the vehicle's rear at the ejection, not behind it: the vehicle
    // never goes back there.
    let x = 60.0 * FOOT;
    assert!(flagged(x - r, x).is_some());
    assert_eq!(flagged(x - r - 1e-9, x), None);
    let reason = flagged(91.0 * FOOT, 50.0 * FOOT).expect("flagged");
    assert_eq!((reason.rule, reason.effect), (Rule::RunOver, Effect::Flag));
    assert_eq!(
        f.text(&reason),
        "may have been run over: rest 91 ft lies where the vehicle passed after the ejection (46 ft to 110 ft, CG ± launch radius), slide unreliable"
    );
    // A flag keeps the candidate.
    f.occupant.rest_position = RestPosition::Along(91.0 * FOOT);
    let c = with_radius(at(50.0 * FOOT), r);
    let v = assess(&c, &f.ctx());
    assert!(v.kept());
    assert_eq!(v.label(), "kept");
    assert!(
        v.joined(&f.format)
            .starts_with("flag: may have been run over"),
        "{}",
        v.joined(&f.format)
    );
}

#[test]
fn assess_lists_every_reason_in_rule_order() {
    let mut f = Fixture::new();
    f.evidence.forward_release_only = true;
    f.evidence.obstacles = vec![obstacle("pole", 4.0, 4.0, 2.0)];
    f.glazing = glass(OpenedAt::Roll(0.6));
    f.occupant.launch = Some(Launch::Down);
    f.occupant.constraints = vec![bound(
        ConstrainedQuantity::TimeInAir,
        None,
        Some(0.5),
        Some("short flight"),
    )];
    let mut e = at_roll(0.1);
    e.release_angle = 300.0 * DEGREE; // backwards and upward
    e.rest_x = 50.0 * FOOT;
    e.vehicle_x = 10.0 * FOOT;
    f.occupant.rest_position = RestPosition::Along(50.0 * FOOT);
    let v = assess(&candidate(e), &f.ctx());
    let rules: Vec<Rule> = v.reasons.iter().map(|r| r.rule).collect();
    assert_eq!(
        rules,
        [
            Rule::QuarterTurn,
            Rule::Glazing,
            Rule::Obstacle,
            Rule::ForwardRelease,
            Rule::LaunchDirection,
            Rule::Constraint,
            Rule::RunOver
        ]
    );
    assert!(!v.kept());
    assert_eq!(v.label(), "excluded");
    let joined = v.joined(&f.format);
    assert!(
        joined.contains("(0.10 < 0.60 rolls); airborne path meets pole"),
        "{joined}"
    );
    assert!(joined.ends_with("; flag: may have been run over: rest 50 ft lies where the vehicle passed after the ejection (6 ft to 110 ft, CG ± launch radius), slide unreliable"), "{joined}");
    assert!(
        joined.contains("time_in_air 1.02 s > 0.50 s max: short flight"),
        "{joined}"
    );
    // With no evidence a plain candidate has no reasons.
    let g = Fixture::new();
    let plain = candidate(Ejection {
        rest_x: 143.0 * FOOT,
        ..at_roll(1.5)
    });
    assert_eq!(assess(&plain, &g.ctx()).reasons, []);
}

// ---------------------------------------------------------------------------
// The Monte Carlo's question and the report's verdict
// ---------------------------------------------------------------------------

/// `excludes`, which the Monte Carlo asks at every quadrature node, is
/// `!assess(..).kept()`, the report's verdict, for every candidate of every
/// shipped case: both walk one list of rules, and an early exit that
/// skipped or misread a rule would show here. The cases between them make
/// every excluding rule exclude somewhere.
#[test]
fn excludes_is_the_negated_verdict_for_every_shipped_candidate() {
    let mut fired = std::collections::BTreeSet::new();
    let mut kept = 0;
    for path in crate::common::shipped_cases() {
        let case = crate::common::case(&path);
        for occupant in &case.occupants {
            let ctx = Context::for_occupant(&case, occupant);
            let (_, candidates) = solve_occupant(&case, occupant);
            for candidate in &candidates {
                let verdict = assess(candidate, &ctx);
                assert_eq!(
                    ejreport::verdict::excludes(candidate, &ctx),
                    !verdict.kept(),
                    "{}: occupant {} at t = {} s",
                    path.display(),
                    occupant.id,
                    candidate.ejection.time
                );
                for reason in &verdict.reasons {
                    if reason.effect == Effect::Exclude {
                        fired.insert(format!("{:?}", reason.rule));
                    }
                }
                kept += usize::from(verdict.kept());
            }
        }
    }
    assert!(kept > 0);
    let every = [
        "QuarterTurn",
        "Glazing",
        "Obstacle",
        "ForwardRelease",
        "Constraint",
        "LaunchDirection",
        "Direction",
    ];
    for rule in every {
        assert!(fired.contains(rule), "{rule} never excluded: {fired:?}");
    }
}
