//! Evidence and elimination (issue 3): every rule on its boundary, bad
//! evidence in case files, the curving path, and the example cases.
//!
//! Unit tests build ejections and candidates by hand where that is clearest,
//! with numbers chosen to be exact in binary (g = 9.8125 m/s², launch speeds
//! in whole m/s) so that "exactly equal" really is equal. The expected
//! verdicts of the example cases (`cases/evidence-*.yaml`) come from an
//! independent implementation of the paper's equations 1 to 21 and of the
//! rules as written in issue 3 (a short Python script: brute-force scan of
//! 400,000 points in s = √(t/t_roll) per corner, bisection, and the rules
//! applied directly, with obstacle heights found by dense sampling rather
//! than by the concavity argument); its output is pasted below as tables.

mod common;

use std::f64::consts::{PI, TAU};

use ejreport::analysis::{Analysis, OccupantAnalysis, analyse};
use ejreport::case::{
    Bracket, Case, CaseErrors, ConstrainedQuantity, Constraint, Evidence, Glazing, Launch,
    Obstacle, Occupant, OpenedAt, RestPosition, Side, parse,
};
use ejreport::format::Formatter;
use ejreport::model::{Ejection, OccupantParams, VehicleDynamics, eject};
use ejreport::solve::quantity::CANDIDATE_FIELDS;
use ejreport::solve::{Candidate, solve_occupant};
use ejreport::units::{DEGREE, FOOT, INCH, MPH, UnitSystem};
use ejreport::verdict::{
    Context, Effect, Reason, Rule, assess, constraint_check, direction, forward_release, glazing,
    launch_direction, lowest_height_over, obstacle_hit, quarter_turn, run_over,
};

// ---------------------------------------------------------------------------
// Fixtures
// ---------------------------------------------------------------------------

/// Gravity exact in binary (157/16 m/s²), close to the real value.
const G: f64 = 9.8125;

/// An occupant with no evidence of its own and a scalar rest position.
fn occupant() -> Occupant {
    Occupant {
        id: "1R".to_string(),
        side: Side::Trailing,
        portal_angle: 35.0 * DEGREE,
        portal: Some("right front window".to_string()),
        launch_radius: Bracket::single(44.0 * INCH),
        slide_friction: Bracket::single(0.6),
        rest_position: RestPosition::Along(143.0 * FOOT),
        observed: None,
        launch: None,
        constraints: Vec::new(),
    }
}

/// Everything the rules need, with the paper's vehicle (d_roll = 106 ft).
struct Fixture {
    evidence: Evidence,
    occupant: Occupant,
    glazing: Option<Glazing>,
    format: Formatter,
}

impl Fixture {
    fn new() -> Fixture {
        Fixture {
            evidence: Evidence::default(),
            occupant: occupant(),
            glazing: None,
            format: Formatter::new(UnitSystem::Us),
        }
    }
    fn si(mut self) -> Fixture {
        self.format = Formatter::new(UnitSystem::Si);
        self
    }
    fn ctx(&self) -> Context<'_> {
        Context {
            evidence: &self.evidence,
            occupant: &self.occupant,
            glazing: self.glazing.as_ref(),
            roll_distance: 106.0 * FOOT,
            gravity: G,
            format: &self.format,
        }
    }
}

/// A ballistic ejection built by hand from its launch state, consistent with
/// eqs. 13 to 18 (gravity `G`), with the given slide.
fn flight(launch_x: f64, launch_z: f64, vx: f64, vz: f64, slide: f64) -> Ejection {
    let max_height = launch_z + vz * vz / (2.0 * G);
    let time_in_air = vz / G + (2.0 * max_height / G).sqrt();
    let throw = vx * time_in_air;
    let landing_x = launch_x + throw;
    Ejection {
        time: 1.0,
        roll_angle: 1.5 * TAU,
        release_angle: 1.5 * TAU + 35.0 * DEGREE,
        vehicle_x: launch_x,
        vehicle_speed: vx,
        roll_rate: 8.0,
        launch_x,
        launch_z,
        launch_vx: vx,
        launch_vz: vz,
        max_height,
        time_in_air,
        throw,
        landing_x,
        landing_vx: vx,
        landing_vz: (2.0 * G * max_height).sqrt(),
        slide,
        rest_x: landing_x + slide,
    }
}

/// The standard test flight: launched at x = 0, 1 m up, at (8, 4) m/s, with
/// a 5 m slide. Its apex is at τ = 4/G ≈ 0.408 s, x ≈ 3.26 m; h_max =
/// 1 + 16/(2G) = 1.8153 m; t_air = 0.4076 + 0.6083 = 1.0159 s; it lands at
/// x ≈ 8.127 m and rests at 13.127 m.
fn standard() -> Ejection {
    flight(0.0, 1.0, 8.0, 4.0, 5.0)
}

/// Height of a flight above x, by hand: z = z0 + vz τ − G τ²/2, τ = (x − x0)/vx.
fn height_at(e: &Ejection, x: f64) -> f64 {
    let tau = (x - e.launch_x) / e.launch_vx;
    e.launch_z + e.launch_vz * tau - 0.5 * G * tau * tau
}

fn at_roll(roll: f64) -> Ejection {
    let mut e = standard();
    e.roll_angle = roll * TAU;
    e.release_angle = roll * TAU + 35.0 * DEGREE;
    e
}

fn candidate(e: Ejection) -> Candidate {
    Candidate {
        corner: 0,
        ejection: e,
        slope: 1,
        peak_release_angle: e.release_angle,
        heading: 0.0,
        rest_plan: (e.rest_x, 0.0),
        direction_error: 0.0,
    }
}

fn obstacle(name: &str, from: f64, to: f64, height: f64) -> Obstacle {
    Obstacle {
        name: name.to_string(),
        from,
        to,
        height,
    }
}

fn excluded(reason: Option<Reason>, rule: Rule) -> String {
    let r = reason.unwrap_or_else(|| panic!("expected {rule:?} to exclude"));
    assert_eq!(r.rule, rule);
    assert_eq!(r.effect, Effect::Exclude, "{}", r.text);
    r.text
}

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
    let text = excluded(quarter_turn(&at_roll(0.2499), &f.ctx()), Rule::QuarterTurn);
    assert!(
        text.starts_with("before the quarter-turn cutoff ("),
        "{text}"
    );
    let text = excluded(quarter_turn(&at_roll(0.24), &f.ctx()), Rule::QuarterTurn);
    assert_eq!(text, "before the quarter-turn cutoff (0.24 < 0.25 rolls)");
}

#[test]
fn quarter_turn_cutoff_is_configurable_and_zero_disables_it() {
    let mut f = Fixture::new();
    f.evidence.min_roll = 0.5;
    assert_eq!(quarter_turn(&at_roll(0.5), &f.ctx()), None);
    let text = excluded(quarter_turn(&at_roll(0.42), &f.ctx()), Rule::QuarterTurn);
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
    let text = excluded(glazing(&at_roll(0.42), &f.ctx()), Rule::Glazing);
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
    let text = excluded(glazing(&early, &f.ctx()), Rule::Glazing);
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

#[test]
fn airborne_path_clearing_an_obstacle_by_a_hair_is_kept_and_touching_it_excluded() {
    let f = Fixture::new().si();
    let e = standard();
    // A pole at x = 4 m: τ = 0.5 s, z = 1 + 2 − 9.8125/8 = 1.7734375 m, exactly.
    let z = 1.7734375;
    assert_eq!(height_at(&e, 4.0), z);
    assert_eq!(lowest_height_over(&e, 4.0, 4.0, G), Some(z));
    // Clears by a hair.
    assert_eq!(
        obstacle_hit(&e, &obstacle("pole", 4.0, 4.0, z - 1e-9), &f.ctx()),
        None
    );
    // Exactly equal height counts as a hit.
    let text = excluded(
        obstacle_hit(&e, &obstacle("pole", 4.0, 4.0, z), &f.ctx()),
        Rule::Obstacle,
    );
    assert_eq!(
        text,
        "airborne path meets pole (1.8 m above ground over 4.0 m, obstacle 1.8 m high)"
    );
    assert!(obstacle_hit(&e, &obstacle("pole", 4.0, 4.0, z + 1e-9), &f.ctx()).is_some());
}

#[test]
fn lowest_height_over_a_span_is_at_one_of_its_ends() {
    let e = standard();
    // Over [3, 5] m the apex (x ≈ 3.26 m) lies inside; the lowest point is the
    // far end: τ = 0.625 s, z = 1 + 2.5 − 9.8125 · 0.390625 / 2.
    let z5 = 1.0 + 2.5 - 0.5 * G * 0.390625;
    assert_eq!(lowest_height_over(&e, 3.0, 5.0, G), Some(z5));
    let f = Fixture::new();
    assert_eq!(
        obstacle_hit(&e, &obstacle("sign", 3.0, 5.0, z5 - 1e-9), &f.ctx()),
        None
    );
    assert!(obstacle_hit(&e, &obstacle("sign", 3.0, 5.0, z5), &f.ctx()).is_some());
    // A span around the launch point starts at the launch height.
    assert_eq!(
        lowest_height_over(&e, -1.0, 0.5, G),
        Some(height_at(&e, 0.5).min(1.0))
    );
    assert_eq!(lowest_height_over(&e, -1.0, 0.0, G), Some(1.0));
    // A span holding the landing point reaches the ground.
    let land = e.landing_x;
    assert_eq!(lowest_height_over(&e, land - 0.1, land + 0.1, G), Some(0.0));
}

#[test]
fn obstacle_behind_the_launch_point_or_beyond_the_landing_is_not_over_the_flight() {
    let f = Fixture::new();
    let e = standard();
    // Behind the launch point (x < 0) of a forward throw.
    assert_eq!(lowest_height_over(&e, -3.0, -1e-9, G), None);
    assert_eq!(
        obstacle_hit(&e, &obstacle("trailer", -3.0, -1e-9, 30.0), &f.ctx()),
        None
    );
    // Beyond the rest position: neither flight nor slide reaches it.
    let beyond = e.rest_x + 1e-9;
    assert_eq!(lowest_height_over(&e, beyond, beyond + 1.0, G), None);
    assert_eq!(
        obstacle_hit(&e, &obstacle("wall", beyond, beyond + 1.0, 30.0), &f.ctx()),
        None
    );
}

#[test]
fn backwards_throw_meets_obstacles_behind_the_launch_point() {
    let f = Fixture::new().si();
    // The mirror image of the standard flight: thrown backwards from x = 0.
    let e = flight(0.0, 1.0, -8.0, 4.0, -5.0);
    assert!(e.throw < 0.0 && e.rest_x < e.landing_x);
    let z = 1.7734375;
    assert_eq!(lowest_height_over(&e, -4.0, -4.0, G), Some(z));
    assert_eq!(
        obstacle_hit(&e, &obstacle("pole", -4.0, -4.0, z - 1e-9), &f.ctx()),
        None
    );
    assert!(obstacle_hit(&e, &obstacle("pole", -4.0, -4.0, z), &f.ctx()).is_some());
    // An obstacle ahead of the launch point is behind a backwards throw.
    assert_eq!(lowest_height_over(&e, 4.0, 4.0, G), None);
    assert_eq!(
        obstacle_hit(&e, &obstacle("pole", 4.0, 4.0, 30.0), &f.ctx()),
        None
    );
    // Its backwards slide crosses an obstacle between landing and rest.
    let mid = 0.5 * (e.landing_x + e.rest_x);
    let text = excluded(
        obstacle_hit(&e, &obstacle("kerb", mid, mid + 0.1, 0.15), &f.ctx()),
        Rule::Obstacle,
    );
    assert_eq!(
        text,
        "slide from -8.1 m to -13.1 m crosses kerb (-10.6 – -10.5 m)"
    );
}

#[test]
fn slide_crossing_an_obstacle_is_excluded() {
    let f = Fixture::new();
    let e = standard();
    let (land, rest) = (e.landing_x, e.rest_x);
    // A kerb on the ground between landing and rest: the flight has landed
    // before it, so only the slide meets it.
    let kerb = obstacle("kerb", land + 1.0, land + 1.2, 0.15);
    assert_eq!(lowest_height_over(&e, kerb.from, kerb.to, G), None);
    let text = excluded(obstacle_hit(&e, &kerb, &f.ctx()), Rule::Obstacle);
    let fmt = Formatter::new(UnitSystem::Us);
    assert_eq!(
        text,
        format!(
            "slide from {} to {} crosses kerb ({})",
            fmt.length(land),
            fmt.length(rest),
            fmt.length_range(kerb.from, kerb.to)
        )
    );
    // Lands at 8.127 m = 26.7 ft, rests 5 m = 16.4 ft further on.
    assert_eq!(text, "slide from 27 ft to 43 ft crosses kerb (30 – 31 ft)");
    // Just beyond the rest position: kept. Reaching it exactly: the slide
    // interval [landing, rest] is closed, like the airborne rule.
    assert_eq!(
        obstacle_hit(
            &e,
            &obstacle("kerb", rest + 1e-9, rest + 1.0, 0.15),
            &f.ctx()
        ),
        None
    );
    assert!(obstacle_hit(&e, &obstacle("kerb", rest, rest + 1.0, 0.15), &f.ctx()).is_some());
    // No slide, nothing to cross.
    let still = flight(0.0, 1.0, 8.0, 4.0, 0.0);
    let after = still.landing_x + 1e-9;
    assert_eq!(
        obstacle_hit(
            &still,
            &obstacle("kerb", after, after + 1.0, 0.15),
            &f.ctx()
        ),
        None
    );
}

#[test]
fn lowest_height_over_matches_a_dense_scan_of_model_flights() {
    // Ejections from the model itself (the paper's vehicle, f_d = 0.4, a
    // trailing occupant) over the whole roll, forward and backward throws,
    // against spans before, across and after the flight.
    let vehicle = VehicleDynamics::new(106.0 * FOOT, 4.0 * TAU, 0.4, G);
    let params = OccupantParams {
        portal_angle: 35.0 * DEGREE,
        launch_radius: 44.0 * INCH,
        slide_friction: 0.6,
    };
    let (mut over, mut backwards) = (0, 0);
    // (At t_roll the vehicle and the perimeter stop: a vertical drop, tested below.)
    for i in 0..200 {
        let e = eject(&vehicle, &params, vehicle.roll_duration * i as f64 / 200.0);
        backwards += usize::from(e.launch_vx < 0.0);
        for (a, b) in [
            (-5.0, 0.0),
            (0.0, 10.0),
            (10.0, 12.0),
            (20.0, 40.0),
            (35.0, 36.0),
            (50.0, 80.0),
        ] {
            let (from, to) = (a * FOOT + e.launch_x, b * FOOT + e.launch_x);
            let (lo, hi) = (e.launch_x.min(e.landing_x), e.launch_x.max(e.landing_x));
            // The flight's part of the span, scanned densely, ends included.
            let (x1, x2) = (from.max(lo), to.min(hi));
            let scan = (x1 <= x2).then(|| {
                (0..=20_000)
                    .map(|k| x1 + (x2 - x1) * k as f64 / 20_000.0)
                    .map(|x| height_at(&e, x))
                    .fold(f64::INFINITY, f64::min)
            });
            let got = lowest_height_over(&e, from, to, G);
            match (scan, got) {
                (None, None) => {}
                (Some(z), Some(h)) => {
                    over += 1;
                    assert!(
                        (z.max(0.0) - h).abs() < 1e-9,
                        "t = {}: scan {z}, rule {h}",
                        e.time
                    );
                }
                (scan, got) => panic!(
                    "t = {}: scan {scan:?}, rule {got:?} over [{from}, {to}]",
                    e.time
                ),
            }
        }
    }
    assert!(over > 200, "{over}");
    assert!(backwards > 0, "some flights are thrown backwards");
}

#[test]
fn vertical_launch_is_over_its_launch_point_down_to_the_ground() {
    let e = flight(2.0, 1.0, 0.0, 4.0, 0.0);
    assert_eq!(lowest_height_over(&e, 1.0, 3.0, G), Some(0.0));
    assert_eq!(lowest_height_over(&e, 2.5, 3.0, G), None);
}

// ---------------------------------------------------------------------------
// 4. Forward release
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
    let text = excluded(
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
    let text = excluded(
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
    let text = excluded(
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
        excluded(check(Slide, None, Some(25.0 * FOOT)), Rule::Constraint),
        "slide 30.0 ft > 25.0 ft max"
    );
    assert_eq!(
        excluded(check(Throw, Some(100.0 * FOOT), None), Rule::Constraint),
        "throw 90.0 ft < 100.0 ft min"
    );
    assert_eq!(
        excluded(check(Roll, Some(1.6), None), Rule::Constraint),
        "roll 1.50 < 1.60 min"
    );
    assert_eq!(
        excluded(check(TimeInAir, None, Some(1.2)), Rule::Constraint),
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
    let text = excluded(
        launch_direction(&at(90.001), &f.ctx()),
        Rule::LaunchDirection,
    );
    assert_eq!(text, "launched down, evidence requires up");
    f.occupant.launch = Some(Launch::Down);
    assert_eq!(launch_direction(&at(90.001), &f.ctx()), None);
    assert_eq!(launch_direction(&at(269.999 + 720.0), &f.ctx()), None);
    let text = excluded(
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
    let text = excluded(direction(&off(12.34 * DEGREE), &f.ctx()), Rule::Direction);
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
    let text = excluded(direction(&off(11.0), &f.ctx()), Rule::Direction);
    assert!(
        text.starts_with("rest position lies 11.0 deg off"),
        "{text}"
    );
}

// ---------------------------------------------------------------------------
// 7. Run over (flag)
// ---------------------------------------------------------------------------

#[test]
fn run_over_flags_rest_short_of_vehicle_rest_plus_launch_radius() {
    let f = Fixture::new();
    let r = 48.0 * INCH;
    let reach = 106.0 * FOOT + r; // 110 ft
    let rest = |x: f64| Ejection {
        rest_x: x,
        ..standard()
    };
    assert_eq!(run_over(&rest(reach), r, &f.ctx()), None);
    let reason = run_over(&rest(91.0 * FOOT), r, &f.ctx()).expect("flagged");
    assert_eq!((reason.rule, reason.effect), (Rule::RunOver, Effect::Flag));
    assert_eq!(
        reason.text,
        "may have been run over: rest 91 ft is short of vehicle rest + launch radius (110 ft), slide unreliable"
    );
    assert!(run_over(&rest(reach - 1e-9), r, &f.ctx()).is_some());
    // A flag keeps the candidate.
    let c = candidate(rest(91.0 * FOOT));
    let v = assess(&c, r, &f.ctx());
    assert!(v.kept());
    assert_eq!(v.label(), "kept");
    assert!(
        v.joined().starts_with("flag: may have been run over"),
        "{}",
        v.joined()
    );
}

// ---------------------------------------------------------------------------
// All rules together
// ---------------------------------------------------------------------------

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
    let v = assess(&candidate(e), 44.0 * INCH, &f.ctx());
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
    let joined = v.joined();
    assert!(
        joined.contains("(0.10 < 0.60 rolls); airborne path meets pole"),
        "{joined}"
    );
    assert!(joined.ends_with("; flag: may have been run over: rest 50 ft is short of vehicle rest + launch radius (110 ft), slide unreliable"), "{joined}");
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
    assert_eq!(assess(&plain, 44.0 * INCH, &g.ctx()).reasons, []);
}

// ---------------------------------------------------------------------------
// Bad evidence: every error names the field path, line and column
// ---------------------------------------------------------------------------

const GOOD: &str = "\
title: Evidence errors
vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]
evidence:
  min_roll: 0.25
  glazing:
    - {portal: right front window, opened_at: 0.6 rolls}
  obstacles:
    - {name: utility pole, from: 120 ft, to: 121.5 ft, height: 30 ft}
  direction_tolerance: 10 deg
occupants:
  - id: 1R
    side: trailing
    portal: right front window
    launch_radius: [41 in, 47 in]
    slide_friction: [0.5, 0.7]
    rest_position: 143 ft
    constraints:
      - quantity: max_height
        max: 20 ft
        because: no injuries consistent with a 30 ft fall
";

/// Parses `GOOD` with `from` replaced by `to`, expecting failure.
fn fails(from: &str, to: &str) -> (String, CaseErrors) {
    assert!(GOOD.contains(from), "fixture lacks {from:?}");
    let text = GOOD.replacen(from, to, 1);
    match parse(&text, "x.yaml") {
        Ok(_) => panic!("expected an error for {to:?}"),
        Err(e) => (text, e),
    }
}

/// The 1-based line and column of the first `needle` in `text` at or after
/// the line holding `anchor` (found independently of the library).
fn where_is(text: &str, anchor: &str, needle: &str) -> (usize, usize) {
    let start = text.find(anchor).unwrap_or_else(|| panic!("no {anchor:?}"));
    let at = start
        + text[start..]
            .find(needle)
            .unwrap_or_else(|| panic!("no {needle:?}"));
    let line = text[..at].matches('\n').count() + 1;
    let column = at - text[..at].rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

/// [`common::assert_error`] with the position as a `(line, column)` pair,
/// as [`where_is`] gives it.
fn assert_error(errors: &CaseErrors, path: &str, at: (usize, usize), needle: &str) {
    common::assert_error(errors, path, at.0, at.1, needle);
}

#[test]
fn the_evidence_fixture_is_valid() {
    let case = parse(GOOD, "x.yaml").unwrap_or_else(|e| panic!("{e}"));
    let ev = &case.evidence;
    assert_eq!(ev.min_roll, 0.25);
    assert_eq!(ev.glazing[0].opened_at, OpenedAt::Roll(0.6));
    assert_eq!(
        ev.obstacles[0],
        obstacle("utility pole", 120.0 * FOOT, 121.5 * FOOT, 30.0 * FOOT)
    );
    assert!(!ev.forward_release_only);
    assert_eq!(ev.direction_tolerance, 10.0 * DEGREE);
    let c = &case.occupants[0].constraints[0];
    assert_eq!(c.quantity, ConstrainedQuantity::MaxHeight);
    assert_eq!((c.min, c.max), (None, Some(20.0 * FOOT)));
    assert_eq!(
        c.because.as_deref(),
        Some("no injuries consistent with a 30 ft fall")
    );
    // Other forms of opened_at.
    for (text, want) in [
        ("open", OpenedAt::Open),
        ("1 roll", OpenedAt::Roll(1.0)),
        ("0.45 s", OpenedAt::Time(0.45)),
        ("450 ms", OpenedAt::Time(0.45)),
    ] {
        let case =
            parse(&GOOD.replacen("0.6 rolls", text, 1), "x.yaml").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(case.evidence.glazing[0].opened_at, want, "{text}");
    }
    // Defaults without an evidence section.
    let start = GOOD.find("evidence:").unwrap();
    let end = GOOD.find("occupants:").unwrap();
    let bare = format!("{}{}", &GOOD[..start], &GOOD[end..]);
    let case = parse(&bare, "x.yaml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(case.evidence, Evidence::default());
}

#[test]
fn unknown_keys_in_glazing_obstacles_and_constraints() {
    // serde reports the unknown key itself, at its own line and column, and
    // the message does not repeat the path.
    for (from, to, path, key) in [
        (
            "opened_at: 0.6 rolls}",
            "opened_at: 0.6 rolls, broken: yes}",
            "evidence.glazing[0].broken",
            "broken",
        ),
        (
            "height: 30 ft}",
            "height: 30 ft, width: 1 ft}",
            "evidence.obstacles[0].width",
            "width",
        ),
        (
            "        max: 20 ft\n",
            "        max: 20 ft\n        maximum: 25 ft\n",
            "occupants[0].constraints[0].maximum",
            "maximum",
        ),
        (
            "  min_roll: 0.25\n",
            "  min_roll: 0.25\n  min_rolls: 0.5\n",
            "evidence.min_rolls",
            "min_rolls",
        ),
    ] {
        let (text, e) = fails(from, to);
        assert_error(
            &e,
            path,
            where_is(&text, &format!("{key}:"), key),
            &format!("unknown field `{key}`, expected "),
        );
        assert!(e.errors[0].message.starts_with("unknown field"), "{e}");
    }
}

#[test]
fn obstacle_from_after_to() {
    let (text, e) = fails("from: 120 ft, to: 121.5 ft", "from: 122 ft, to: 121.5 ft");
    assert_error(
        &e,
        "evidence.obstacles[0].to",
        where_is(&text, "to: 121.5", "121.5 ft"),
        "before `from`",
    );
    assert!(
        e.errors[0].message.contains("121.5 ft") && e.errors[0].message.contains("122 ft"),
        "{e}"
    );
    // A zero-width obstacle (a pole) is fine.
    assert!(parse(&GOOD.replacen("to: 121.5 ft", "to: 120 ft", 1), "x.yaml").is_ok());
    // Reported even when the height is wrong too: every mistake at once.
    let (text, e) = fails(
        "from: 120 ft, to: 121.5 ft, height: 30 ft",
        "from: 122 ft, to: 121.5 ft, height: -30 ft",
    );
    assert_error(
        &e,
        "evidence.obstacles[0].to",
        where_is(&text, "to: 121.5", "121.5 ft"),
        "before `from`",
    );
    assert_error(
        &e,
        "evidence.obstacles[0].height",
        where_is(&text, "height: -30", "-30 ft"),
        "greater than zero",
    );
}

#[test]
fn obstacle_needs_a_name() {
    let (text, e) = fails("{name: utility pole,", "{name: \" \",");
    assert_error(
        &e,
        "evidence.obstacles[0].name",
        where_is(&text, "{name", "\" \""),
        "must name the obstacle",
    );
}

#[test]
fn obstacle_height_must_be_positive() {
    for bad in ["-3 ft", "0 ft"] {
        let (text, e) = fails("height: 30 ft", &format!("height: {bad}"));
        assert_error(
            &e,
            "evidence.obstacles[0].height",
            where_is(&text, "height:", bad),
            "greater than zero",
        );
    }
}

#[test]
fn unknown_constraint_quantity() {
    let (text, e) = fails("quantity: max_height", "quantity: fall_height");
    assert_error(
        &e,
        "occupants[0].constraints[0].quantity",
        where_is(&text, "quantity:", "fall_height"),
        "unknown quantity `fall_height`: expected one of max_height, landing_speed, slide, throw, roll, time_in_air",
    );
}

#[test]
fn constraint_min_above_max_and_constraint_without_bounds() {
    let (text, e) = fails(
        "        max: 20 ft\n",
        "        min: 30 ft\n        max: 20 ft\n",
    );
    assert_error(
        &e,
        "occupants[0].constraints[0].max",
        where_is(&text, "max: 20", "20 ft"),
        "`max` (20 ft) is less than `min` (30 ft)",
    );
    let (text, e) = fails("        max: 20 ft\n", "");
    assert_error(
        &e,
        "occupants[0].constraints[0]",
        where_is(&text, "- quantity", "quantity"),
        "needs `min`, `max` or both",
    );
    // min == max is a single allowed value.
    let same = GOOD.replacen(
        "        max: 20 ft\n",
        "        min: 20 ft\n        max: 20 ft\n",
        1,
    );
    assert!(parse(&same, "x.yaml").is_ok());
}

#[test]
fn opened_at_needs_a_unit_or_open() {
    let path = "evidence.glazing[0].opened_at";
    for (bad, needle) in [
        ("0.6", "`0.6` has no unit"),
        (
            "0.6 rols",
            "expected `open`, a roll number like `0.6 rolls`, or a time like `0.45 s`",
        ),
        ("soon", "expected `open`"),
        ("-0.5 rolls", "expected `open`"),
        ("-1 s", "before the rollover began"),
        ("3 ft", "expected `open`"),
    ] {
        let (text, e) = fails("opened_at: 0.6 rolls", &format!("opened_at: {bad}"));
        assert_error(&e, path, where_is(&text, "opened_at", bad), needle);
    }
}

#[test]
fn glazing_portal_that_no_occupant_names() {
    let (text, e) = fails("{portal: right front window", "{portal: left front window");
    assert_error(
        &e,
        "evidence.glazing[0].portal",
        where_is(&text, "{portal", "left front window"),
        "no occupant is ejected through `left front window`; occupants name: right front window",
    );
    let (_, e) = fails("    portal: right front window\n", "");
    assert!(
        e.errors[0].message.contains("no occupant names a portal"),
        "{e}"
    );
}

#[test]
fn glazing_errors_name_the_entry_they_belong_to() {
    // The second glazing entry names a portal nobody uses; the first has a bad
    // opened_at. Each error must point at its own entry.
    let (text, e) = fails(
        "    - {portal: right front window, opened_at: 0.6 rolls}\n",
        "    - {portal: right front window, opened_at: later}\n    - {portal: sunroof, opened_at: open}\n",
    );
    assert_error(
        &e,
        "evidence.glazing[0].opened_at",
        where_is(&text, "opened_at: later", "later"),
        "expected `open`",
    );
    assert_error(
        &e,
        "evidence.glazing[1].portal",
        where_is(&text, "sunroof", "sunroof"),
        "`sunroof`",
    );
    assert_eq!(e.errors.len(), 2, "{e}");
    // A portal listed twice.
    let (text, e) = fails(
        "    - {portal: right front window, opened_at: 0.6 rolls}\n",
        "    - {portal: right front window, opened_at: 0.6 rolls}\n    - {portal: right front window, opened_at: open}\n",
    );
    let second = text.rfind("{portal").unwrap() + 1;
    let line = text[..second].matches('\n').count() + 1;
    assert_error(&e, "evidence.glazing[1].portal", (line, 16), "listed twice");
}

#[test]
fn bare_numbers_where_units_are_required() {
    let (text, e) = fails("from: 120 ft", "from: 120");
    assert_error(
        &e,
        "evidence.obstacles[0].from",
        where_is(&text, "from:", "120"),
        "`120` has no unit",
    );
    let (text, e) = fails("height: 30 ft", "height: 30");
    assert_error(
        &e,
        "evidence.obstacles[0].height",
        where_is(&text, "height:", "30"),
        "has no unit",
    );
    let (text, e) = fails("        max: 20 ft\n", "        max: 20\n");
    assert_error(
        &e,
        "occupants[0].constraints[0].max",
        where_is(&text, "max: 20", "20"),
        "`20` has no unit",
    );
    let (text, e) = fails("direction_tolerance: 10 deg", "direction_tolerance: 10");
    assert_error(
        &e,
        "evidence.direction_tolerance",
        where_is(&text, "direction_tolerance", "10"),
        "has no unit",
    );
    // A roll constraint takes a roll number (`2` or `2 rolls`), not a length.
    let (text, e) = fails(
        "quantity: max_height\n        max: 20 ft",
        "quantity: roll\n        max: 2 ft",
    );
    assert_error(
        &e,
        "occupants[0].constraints[0].max",
        where_is(&text, "max: 2", "2 ft"),
        "expected a roll number like `0.25` or `0.25 rolls`",
    );
    // And a landing speed a speed.
    let (text, e) = fails("quantity: max_height", "quantity: landing_speed");
    assert_error(
        &e,
        "occupants[0].constraints[0].max",
        where_is(&text, "max: 20", "20 ft"),
        "unit",
    );
}

#[test]
fn direction_tolerance_is_at_most_180_degrees() {
    let (text, e) = fails(
        "direction_tolerance: 10 deg",
        "direction_tolerance: 190 deg",
    );
    assert_error(
        &e,
        "evidence.direction_tolerance",
        where_is(&text, "direction_tolerance", "190 deg"),
        "at most 180 deg",
    );
    let ok = GOOD.replacen("10 deg", "180 deg", 1);
    assert_eq!(
        parse(&ok, "x.yaml").unwrap().evidence.direction_tolerance,
        PI
    );
    let (text, e) = fails("direction_tolerance: 10 deg", "direction_tolerance: -1 deg");
    assert_error(
        &e,
        "evidence.direction_tolerance",
        where_is(&text, "direction_tolerance", "-1 deg"),
        "zero or more",
    );
}

#[test]
fn other_evidence_values() {
    let (text, e) = fails("min_roll: 0.25", "min_roll: -0.25");
    assert_error(
        &e,
        "evidence.min_roll",
        where_is(&text, "min_roll", "-0.25"),
        "zero or more",
    );
    let (text, e) = fails("rest_position: 143 ft", "rest_position: {x: 140 ft, y: 12}");
    assert_error(
        &e,
        "occupants[0].rest_position.y",
        where_is(&text, "y: 12", "12"),
        "has no unit",
    );
    let (_, e) = fails(
        "rest_position: 143 ft",
        "rest_position: {x: 140 ft, y: 12 ft, z: 0 ft}",
    );
    assert!(e.errors[0].message.contains("unknown field `z`"), "{e}");
    let (text, e) = fails("  rolls: 4\n", "  rolls: 4\n  heading_change: 25\n");
    assert_error(
        &e,
        "vehicle.heading_change",
        where_is(&text, "heading_change", "25"),
        "has no unit",
    );
    let (_, e) = fails("side: trailing\n", "side: trailing\n    launch: sideways\n");
    assert!(
        e.errors[0].message.contains("unknown variant `sideways`"),
        "{e}"
    );
    let (text, e) = fails("    portal: right front window\n", "    portal: \"  \"\n");
    assert_error(
        &e,
        "occupants[0].portal",
        where_is(&text, "portal: \"", "\""),
        "must name a portal",
    );
}

// ---------------------------------------------------------------------------
// Curving path: the solver
// ---------------------------------------------------------------------------

const DOLLY: &str = include_str!("../cases/expedition-dolly.yaml");

fn dolly() -> Case {
    parse(DOLLY, "expedition-dolly.yaml").unwrap()
}

#[test]
fn straight_plan_rest_on_the_axis_gives_the_straight_line_candidates() {
    let case = dolly();
    assert_eq!(case.vehicle.heading_change, 0.0);
    for occupant in &case.occupants {
        let RestPosition::Along(x) = occupant.rest_position else {
            panic!()
        };
        let plan = Occupant {
            rest_position: RestPosition::Plan { x, y: 0.0 },
            ..occupant.clone()
        };
        let (_, along) = solve_occupant(&case, occupant);
        let (_, planned) = solve_occupant(&case, &plan);
        assert_eq!(along.len(), planned.len(), "{}", occupant.id);
        for (a, p) in along.iter().zip(&planned) {
            assert_eq!(a.corner, p.corner, "{}", occupant.id);
            assert_eq!(a.slope, p.slope, "{}", occupant.id);
            assert!(
                (a.ejection.time - p.ejection.time).abs() < 1e-12,
                "{} {} {}",
                occupant.id,
                a.ejection.time,
                p.ejection.time
            );
            assert_eq!(p.heading, 0.0);
            assert!((p.rest_plan.0 - x).abs() < 1e-9 && p.rest_plan.1 == 0.0);
        }
    }
}

#[test]
fn straight_plan_rest_on_the_axis_gives_the_straight_line_verdicts() {
    // The same case with every rest position written as {x, y: 0}: the
    // direction rule must not exclude anything the straight-line model keeps,
    // including ejections that come to rest behind the CG at ejection (3L's
    // close pair near roll 3.4 in one corner ends a few feet behind it).
    let along = analyse(&dolly());
    let mut case = dolly();
    for o in &mut case.occupants {
        let RestPosition::Along(x) = o.rest_position else {
            panic!()
        };
        o.rest_position = RestPosition::Plan { x, y: 0.0 };
    }
    let plan = analyse(&case);
    let mut behind = 0;
    for (a, p) in along.occupants.iter().zip(&plan.occupants) {
        assert_eq!(a.candidates.len(), p.candidates.len());
        for (ca, cp) in a.candidates.iter().zip(&p.candidates) {
            let e = &cp.candidate.ejection;
            if e.rest_x < e.vehicle_x {
                behind += 1;
            }
            assert_eq!(
                ca.verdict.label(),
                cp.verdict.label(),
                "{} {} t = {}: {}",
                a.occupant.id,
                ca.scenario,
                e.time,
                cp.verdict.joined()
            );
            assert!(
                !cp.verdict.reasons.iter().any(|r| r.rule == Rule::Direction),
                "{}",
                cp.verdict.joined()
            );
        }
    }
    assert!(behind > 0, "the case has candidates that end behind the CG");
}

/// The plan path by hand: P(s) = (sin κs / κ, (1 − cos κs) / κ), u = (cos κs, sin κs).
fn by_hand(kappa: f64, s: f64) -> ((f64, f64), (f64, f64)) {
    let a = kappa * s;
    (
        (a.sin() / kappa, (1.0 - a.cos()) / kappa),
        (a.cos(), a.sin()),
    )
}

const CURVE: &str = include_str!("../cases/evidence-curve.yaml");

#[test]
fn curving_path_candidates_satisfy_the_plan_equation_and_direction_error_by_hand() {
    let case = parse(CURVE, "evidence-curve.yaml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(case.vehicle.heading_change, 25.0 * DEGREE);
    let kappa = case.vehicle.heading_change / case.vehicle.roll_distance;
    for occupant in &case.occupants {
        let RestPosition::Plan { x: rx, y: ry } = occupant.rest_position else {
            panic!()
        };
        let (_, candidates) = solve_occupant(&case, occupant);
        assert!(!candidates.is_empty());
        for c in &candidates {
            let e = &c.ejection;
            let ((px, py), (ux, uy)) = by_hand(kappa, e.vehicle_x);
            let d = e.rest_x - e.vehicle_x;
            let (dx, dy) = (rx - px, ry - py);
            // The root: (R − P)·u = D.
            assert!(
                (dx * ux + dy * uy - d).abs() < 1e-9,
                "{} t = {}",
                occupant.id,
                e.time
            );
            // Heading 25° · s / 106 ft.
            assert!((c.heading - 25.0 * DEGREE * e.vehicle_x / (106.0 * FOOT)).abs() < 1e-12);
            // Angle between the line of travel, sign(D)·u, and R − P.
            let travel = if d < 0.0 { -1.0 } else { 1.0 };
            let angle = (travel * (dx * ux + dy * uy) / dx.hypot(dy))
                .clamp(-1.0, 1.0)
                .acos();
            assert!(
                (c.direction_error - angle).abs() < 1e-9,
                "{} {} vs {}",
                occupant.id,
                c.direction_error,
                angle
            );
            // The predicted rest is R's projection on the line of travel.
            assert!(
                (c.rest_plan.0 - (px + d * ux)).abs() < 1e-9
                    && (c.rest_plan.1 - (py + d * uy)).abs() < 1e-9
            );
        }
    }
}

#[test]
fn curving_path_direction_error_of_one_candidate_by_hand() {
    // 1L, corner LLL, its first candidate (the rising flank of the second
    // revolution). From the independent script: t = 0.771833 s, the CG has
    // travelled s = 32.051 ft along the arc, heading ψ = 25° · 32.051/106 =
    // 7.559°; P = (31.958, 2.111) ft; R − P = (143.042, 50.889) ft points
    // atan2(50.889, 143.042) = 19.584° left of +x; the error is
    // 19.584° − 7.559° = 12.024°; D = 148.49 ft.
    let case = parse(CURVE, "evidence-curve.yaml").unwrap();
    let (_, candidates) = solve_occupant(&case, &case.occupants[0]);
    let c = &candidates[0];
    assert_eq!(c.corner, 0);
    let e = &c.ejection;
    assert!((e.time - 0.771833).abs() < 1e-6, "{}", e.time);
    assert!(
        (e.vehicle_x / FOOT - 32.051).abs() < 1e-3,
        "{}",
        e.vehicle_x / FOOT
    );
    assert!(((e.rest_x - e.vehicle_x) / FOOT - 148.493).abs() < 1e-3);
    assert!(
        (c.heading / DEGREE - 7.559).abs() < 1e-3,
        "{}",
        c.heading / DEGREE
    );
    assert!(
        (c.direction_error / DEGREE - 12.024).abs() < 1e-3,
        "{}",
        c.direction_error / DEGREE
    );
}

#[test]
fn tiny_heading_change_is_continuous_with_the_straight_path() {
    let mut case = dolly();
    let id = 1; // 3L, with its near-tangent pair
    let o = Occupant {
        rest_position: RestPosition::Plan {
            x: 91.0 * FOOT,
            y: 0.0,
        },
        ..case.occupants[id].clone()
    };
    let (_, straight) = solve_occupant(&case, &o);
    case.vehicle.heading_change = 1e-9 * DEGREE;
    let (_, curved) = solve_occupant(&case, &o);
    assert_eq!(straight.len(), curved.len());
    for (a, b) in straight.iter().zip(&curved) {
        assert!((a.ejection.time - b.ejection.time).abs() < 1e-9);
    }
}

// ---------------------------------------------------------------------------
// Example cases
// ---------------------------------------------------------------------------

/// (occupant, corner code, time in s, reasons) from the independent script.
/// Reasons are the rule names in the order `assess` applies them; obstacle
/// reasons carry the obstacle's name and constraints their quantity.
type Expected = (&'static str, &'static str, f64, &'static [&'static str]);

/// The reasons of a candidate as tokens comparable with [`Expected`].
fn tokens(case: &Case, reasons: &[Reason]) -> Vec<String> {
    reasons
        .iter()
        .map(|r| match r.rule {
            Rule::Obstacle => {
                let o = case
                    .evidence
                    .obstacles
                    .iter()
                    .find(|o| r.text.contains(&format!(" {} (", o.name)))
                    .unwrap_or_else(|| panic!("no obstacle named in {}", r.text));
                format!("Obstacle:{}", o.name)
            }
            Rule::Constraint => {
                let q = r.text.split(' ').next().unwrap();
                format!("Constraint:{q}")
            }
            rule => format!("{rule:?}"),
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
            let got = tokens(case, &a.verdict.reasons);
            assert_eq!(
                got,
                w.3,
                "{} {code} {} t = {}: {}",
                o.occupant.id,
                a.scenario,
                w.2,
                a.verdict.joined()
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
fn surviving(o: &OccupantAnalysis) -> Vec<&str> {
    o.scenarios
        .iter()
        .filter(|s| s.survives)
        .map(|s| s.scenario.name.as_str())
        .collect()
}

fn reason_of<'a>(o: &'a OccupantAnalysis, code: &str, scenario: &str, rule: Rule) -> &'a str {
    let a = o
        .candidates
        .iter()
        .find(|a| a.candidate.corner.code() == code && a.scenario == scenario)
        .unwrap_or_else(|| panic!("{} has no {code} {scenario}", o.occupant.id));
    &a.verdict
        .reasons
        .iter()
        .find(|r| r.rule == rule)
        .unwrap_or_else(|| panic!("{}", a.verdict.joined()))
        .text
}

const GLAZING_CASE: &str = include_str!("../cases/evidence-glazing.yaml");
const OBSTACLE_CASE: &str = include_str!("../cases/evidence-obstacle.yaml");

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
    let roll = CANDIDATE_FIELDS
        .iter()
        .position(|f| f.key == "roll")
        .unwrap();
    for s in &r1.scenarios {
        let kept: Vec<usize> = s
            .scenario
            .members
            .iter()
            .copied()
            .filter(|&i| r1.candidates[i].verdict.kept())
            .collect();
        assert_eq!(s.kept_members, kept, "{}", s.scenario.name);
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
        let all = s.scenario.spans[roll];
        assert_eq!(
            (all.min, all.max),
            rolls(&s.scenario.members),
            "{}",
            s.scenario.name
        );
        match &s.kept_spans {
            None => assert!(kept.is_empty()),
            Some(spans) => assert_eq!(
                (spans[roll].min, spans[roll].max),
                rolls(&kept),
                "{}",
                s.scenario.name
            ),
        }
    }
    // R2+ loses its high-drag members (too high, and released backwards):
    // its kept range is narrower than its full range.
    let r2 = r1
        .scenarios
        .iter()
        .find(|s| s.scenario.name == "R2+")
        .unwrap();
    let kept = r2.kept_spans.as_ref().unwrap()[roll];
    let all = r2.scenario.spans[roll];
    assert!(
        kept.min > all.min && kept.max == all.max,
        "{kept:?} {all:?}"
    );
    // R1+ is excluded entirely: no kept range.
    let r1p = r1
        .scenarios
        .iter()
        .find(|s| s.scenario.name == "R1+")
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
    assert!(
        l3.candidates
            .iter()
            .all(|a| a.verdict.reasons.iter().any(|r| r.rule == Rule::RunOver))
    );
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
            .map(|a| a.verdict.joined())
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
                o.candidates[i].verdict.joined()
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

// ---------------------------------------------------------------------------
// Expected verdicts of the example cases (generated independently)
// ---------------------------------------------------------------------------

// cases/evidence-glazing.yaml
#[rustfmt::skip]
const GLAZING_EXPECTED: &[Expected] = &[
    ("1R", "LLL", 0.9430271798628924, &[]),
    ("1R", "LLL", 1.1419951695288504, &["LaunchDirection"]),
    ("1R", "LLL", 1.7397495183450906, &[]),
    ("1R", "LLL", 1.9336989325149858, &["LaunchDirection"]),
    ("1R", "LLH", 0.9841407905192617, &[]),
    ("1R", "LLH", 1.068449656110503, &[]),
    ("1R", "LLH", 1.7788269761636375, &[]),
    ("1R", "LLH", 1.8575484816816197, &[]),
    ("1R", "LHL", 0.17506621657622778, &["QuarterTurn", "Glazing"]),
    ("1R", "LHL", 0.2577731952547796, &["QuarterTurn", "Glazing", "LaunchDirection"]),
    ("1R", "LHL", 0.9278433835188125, &[]),
    ("1R", "LHL", 1.1568887693682057, &["LaunchDirection"]),
    ("1R", "LHL", 1.7222648440069819, &[]),
    ("1R", "LHL", 1.9525283637362407, &["LaunchDirection"]),
    ("1R", "LHL", 2.6919958102255124, &[]),
    ("1R", "LHL", 2.843426188435592, &[]),
    ("1R", "LHH", 0.9500764746226417, &[]),
    ("1R", "LHH", 1.1019945880915734, &["LaunchDirection"]),
    ("1R", "LHH", 1.7405773921954115, &[]),
    ("1R", "LHH", 1.8971412668797045, &["LaunchDirection"]),
    ("1R", "HLL", 0.018706785265642054, &["QuarterTurn", "Glazing"]),
    ("1R", "HLL", 0.29023149199528886, &["Glazing", "LaunchDirection"]),
    ("1R", "HLL", 0.680738368681149, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLL", 0.9292973961391969, &["LaunchDirection"]),
    ("1R", "HLL", 1.2989025642552914, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLL", 1.54593873605323, &["LaunchDirection"]),
    ("1R", "HLL", 2.022431348773573, &[]),
    ("1R", "HLL", 2.2662743882522234, &["LaunchDirection"]),
    ("1R", "HLH", 0.07500535906880068, &["QuarterTurn", "Glazing"]),
    ("1R", "HLH", 0.22298454895367936, &["QuarterTurn", "Glazing", "LaunchDirection"]),
    ("1R", "HLH", 0.6904189324251355, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLH", 0.8944586633808387, &["LaunchDirection"]),
    ("1R", "HLH", 1.3057212253950041, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLH", 1.5101022901834786, &["LaunchDirection"]),
    ("1R", "HLH", 2.03660132761707, &[]),
    ("1R", "HLH", 2.2128458486672136, &["LaunchDirection"]),
    ("1R", "HHL", 0.014121379203604751, &["QuarterTurn", "Glazing"]),
    ("1R", "HHL", 0.29530057244829866, &["Glazing", "LaunchDirection"]),
    ("1R", "HHL", 0.676998768742901, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHL", 0.9331523668936293, &["LaunchDirection", "Constraint:max_height"]),
    ("1R", "HHL", 1.2940684280680543, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHL", 1.5517304649461463, &["LaunchDirection"]),
    ("1R", "HHL", 2.010827369593911, &[]),
    ("1R", "HHL", 2.282270849178332, &["LaunchDirection"]),
    ("1R", "HHH", 0.056109283712978755, &["QuarterTurn", "Glazing"]),
    ("1R", "HHH", 0.23877457146031267, &["QuarterTurn", "Glazing", "LaunchDirection"]),
    ("1R", "HHH", 0.6831872068438886, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHH", 0.9015454862090668, &["LaunchDirection"]),
    ("1R", "HHH", 1.297537560712349, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHH", 1.5192196934786473, &["LaunchDirection"]),
    ("1R", "HHH", 2.0176838372332497, &[]),
    ("1R", "HHH", 2.236203678401348, &["LaunchDirection"]),
    ("3R", "LLL", 0.00031726470240318953, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LLL", 0.4413033152760197, &["Glazing", "RunOver"]),
    ("3R", "LLL", 0.8222021077960189, &["ForwardRelease", "RunOver"]),
    ("3R", "LLL", 1.2937298949321363, &["ForwardRelease", "RunOver"]),
    ("3R", "LLL", 1.568770600473199, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "LLH", 0.024715574858571274, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LLH", 0.3808134219389952, &["Glazing", "RunOver"]),
    ("3R", "LLH", 0.8277591426686556, &["ForwardRelease", "RunOver"]),
    ("3R", "LLH", 1.257899278794968, &["RunOver"]),
    ("3R", "LLH", 1.568770600473199, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "LHL", 0.00024429324386821786, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LHL", 0.43982233326480086, &["Glazing", "RunOver"]),
    ("3R", "LHL", 0.8249780246442309, &["ForwardRelease", "RunOver"]),
    ("3R", "LHL", 1.2878530265750403, &["RunOver"]),
    ("3R", "LHL", 1.5793049809427733, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "LHH", 0.01862865217809093, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LHH", 0.38524517325865837, &["Glazing", "RunOver"]),
    ("3R", "LHH", 0.827449203940091, &["ForwardRelease", "RunOver"]),
    ("3R", "LHH", 1.2554167872464972, &["RunOver"]),
    ("3R", "LHH", 1.5793049809427733, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HLL", 0.3779198383613564, &["Glazing", "ForwardRelease", "RunOver"]),
    ("3R", "HLL", 0.6110384434966786, &["ForwardRelease", "RunOver"]),
    ("3R", "HLL", 1.017777060027413, &["ForwardRelease", "RunOver"]),
    ("3R", "HLL", 1.201030543250697, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HLH", 0.3374210422324283, &["Glazing", "RunOver"]),
    ("3R", "HLH", 0.6149117736549657, &["ForwardRelease", "RunOver"]),
    ("3R", "HLH", 0.990251778430888, &["RunOver"]),
    ("3R", "HLH", 1.201030543250697, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HHL", 0.37171975444292565, &["Glazing", "RunOver"]),
    ("3R", "HHL", 0.6167058412613139, &["ForwardRelease", "RunOver"]),
    ("3R", "HHL", 1.0102786837386626, &["ForwardRelease", "RunOver"]),
    ("3R", "HHL", 1.2122070470644184, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HHH", 0.334690403223985, &["Glazing", "RunOver"]),
    ("3R", "HHH", 0.6179282177733586, &["ForwardRelease", "RunOver"]),
    ("3R", "HHH", 0.9854483333531506, &["RunOver"]),
    ("3R", "HHH", 1.2122070470644184, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
];
// cases/evidence-obstacle.yaml
#[rustfmt::skip]
const OBSTACLE_EXPECTED: &[Expected] = &[
    ("1L", "LLL", 0.7941227627915869, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LLL", 0.8747137419592526, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LLL", 1.6040965956359015, &["Obstacle:wire fence"]),
    ("1L", "LLL", 1.6319859015157478, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LHL", 0.7619549074366947, &["Obstacle:wire fence"]),
    ("1L", "LHL", 0.9060453831365874, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LHL", 1.555709237848605, &["Obstacle:wire fence"]),
    ("1L", "LHL", 1.681378976325836, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLL", 0.5394911423324701, &[]),
    ("1L", "HLL", 0.7466169101288416, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLL", 1.158395633491527, &[]),
    ("1L", "HLL", 1.3476949217437084, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLL", 1.8608884815764564, &[]),
    ("1L", "HLL", 1.9956877858990882, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLH", 0.5540060295271428, &[]),
    ("1L", "HLH", 0.7071488749080533, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLH", 1.169201382671647, &[]),
    ("1L", "HLH", 1.30879052303578, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHL", 0.5330019910626631, &[]),
    ("1L", "HHL", 0.752835776679925, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHL", 1.1509738232968303, &[]),
    ("1L", "HHL", 1.3558740221597891, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHL", 1.842631633486512, &[]),
    ("1L", "HHL", 2.016782384635405, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHH", 0.5428415742157, &[]),
    ("1L", "HHH", 0.7177511692719788, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHH", 1.1571880710732012, &[]),
    ("1L", "HHH", 1.3215140380911363, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHH", 1.860813460092182, &[]),
    ("1L", "HHH", 1.962935726703827, &["Obstacle:wire fence"]),
    ("2R", "LLL", 0.941451768475737, &["Obstacle:concrete headwall"]),
    ("2R", "LLL", 1.1436471873682368, &["Obstacle:concrete headwall"]),
    ("2R", "LLL", 1.7376308215887433, &["Obstacle:concrete headwall"]),
    ("2R", "LLL", 1.9361166320311103, &["Obstacle:concrete headwall"]),
    ("2R", "LLH", 0.98054549286332, &["Obstacle:concrete headwall"]),
    ("2R", "LLH", 1.0721337586990562, &["Obstacle:concrete headwall"]),
    ("2R", "LLH", 1.7737241911037245, &[]),
    ("2R", "LLH", 1.862966271439492, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 0.1692714230228179, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "LHL", 0.26310465813792233, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "LHL", 0.926604098750744, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 1.1582014577998803, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 1.7206589369653633, &[]),
    ("2R", "LHL", 1.9544166957854043, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 2.6862687691280254, &[]),
    ("2R", "LHL", 2.8502130196510156, &["Obstacle:concrete headwall"]),
    ("2R", "LHH", 0.9482138471766335, &[]),
    ("2R", "LHH", 1.103942409998343, &["Obstacle:concrete headwall"]),
    ("2R", "LHH", 1.7381797354816244, &[]),
    ("2R", "LHH", 1.8998385774857853, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 0.017751837604833117, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HLL", 0.2912527356970022, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 0.6800242385536217, &[]),
    ("2R", "HLL", 0.9300495699016155, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 1.2980136861185505, &[]),
    ("2R", "HLL", 1.5470259815077712, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 2.020409676160471, &[]),
    ("2R", "HLL", 2.26906023927552, &["Obstacle:concrete headwall"]),
    ("2R", "HLH", 0.07287458234217535, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HLH", 0.22485525063790535, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HLH", 0.6895698199835564, &[]),
    ("2R", "HLH", 0.8953555415343325, &["Obstacle:concrete headwall"]),
    ("2R", "HLH", 1.3046485877988732, &[]),
    ("2R", "HLH", 1.511383196906816, &["Obstacle:concrete headwall"]),
    ("2R", "HLH", 2.0337632817159546, &[]),
    ("2R", "HLH", 2.216462690901813, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 0.01339756324198533, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HHL", 0.2961711243503019, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 0.6763828767422687, &[]),
    ("2R", "HHL", 0.9338058364678635, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 1.2933109368548052, &[]),
    ("2R", "HHL", 1.5526736135293098, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 2.0092072113416375, &[]),
    ("2R", "HHL", 2.284617490160259, &["Obstacle:concrete headwall"]),
    ("2R", "HHH", 0.05458428134413392, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HHH", 0.2401298901849406, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HHH", 0.6824740845490042, &[]),
    ("2R", "HHH", 0.902304931517851, &["Obstacle:concrete headwall"]),
    ("2R", "HHH", 1.2966522820009045, &[]),
    ("2R", "HHH", 1.5203012971474026, &["Obstacle:concrete headwall"]),
    ("2R", "HHH", 2.015635982239494, &[]),
    ("2R", "HHH", 2.2389970826221717, &["Obstacle:concrete headwall"]),
];
// cases/evidence-curve.yaml
#[rustfmt::skip]
const CURVE_EXPECTED: &[Expected] = &[
    ("1L", "LLL", 0.7718332684153061, &["Direction"]), // direction 12.02 deg
    ("1L", "LLL", 0.8958899232737262, &["Direction"]), // direction 11.29 deg
    ("1L", "LLL", 1.5728674477508005, &[]), // direction 7.52 deg
    ("1L", "LLL", 1.6635928409809708, &[]), // direction 7.05 deg
    ("1L", "LHL", 0.7483313021448373, &["Direction"]), // direction 12.16 deg
    ("1L", "LHL", 0.9186480153868987, &["Direction"]), // direction 11.16 deg
    ("1L", "LHL", 1.5434072421190015, &[]), // direction 7.68 deg
    ("1L", "LHL", 1.694059511590735, &[]), // direction 6.89 deg
    ("1L", "HLL", 0.5331017040837148, &["Direction"]), // direction 12.52 deg
    ("1L", "HLL", 0.7520606744314414, &["Direction"]), // direction 10.86 deg
    ("1L", "HLL", 1.153277600697621, &[]), // direction 7.97 deg
    ("1L", "HLL", 1.3530335952601604, &[]), // direction 6.62 deg
    ("1L", "HLL", 1.8505028363809755, &[]), // direction 3.52 deg
    ("1L", "HLL", 2.007463792500882, &[]), // direction 2.64 deg
    ("1L", "HLH", 0.5457575629988916, &["Direction"]), // direction 12.43 deg
    ("1L", "HLH", 0.714508910775911, &["Direction"]), // direction 11.14 deg
    ("1L", "HLH", 1.1623610125981214, &[]), // direction 7.91 deg
    ("1L", "HLH", 1.3158837897520204, &[]), // direction 6.86 deg
    ("1L", "HLH", 1.8829040135381299, &[]), // direction 3.34 deg
    ("1L", "HLH", 1.939429435190798, &[]), // direction 3.02 deg
    ("1L", "HHL", 0.5274541890828722, &["Direction"]), // direction 12.57 deg
    ("1L", "HHL", 0.7575322459517849, &["Direction"]), // direction 10.82 deg
    ("1L", "HHL", 1.1466365282166635, &[]), // direction 8.02 deg
    ("1L", "HHL", 1.3604353467510746, &[]), // direction 6.57 deg
    ("1L", "HHL", 1.835084586197165, &[]), // direction 3.61 deg
    ("1L", "HHL", 2.025664865177172, &[]), // direction 2.54 deg
    ("1L", "HHH", 0.5360507381508858, &["Direction"]), // direction 12.50 deg
    ("1L", "HHH", 0.723733281364761, &["Direction"]), // direction 11.07 deg
    ("1L", "HHH", 1.1517764786999103, &[]), // direction 7.98 deg
    ("1L", "HHH", 1.3271807117050984, &[]), // direction 6.79 deg
    ("1L", "HHH", 1.8484872123966523, &[]), // direction 3.53 deg
    ("1L", "HHH", 1.9766388485233373, &[]), // direction 2.81 deg
    ("3L", "LLL", 0.6502233146230566, &["RunOver"]), // direction 6.94 deg
    ("3L", "LLL", 1.0218076892017258, &["RunOver"]), // direction 5.19 deg
    ("3L", "LLL", 1.4296218646802117, &["RunOver"]), // direction 3.37 deg
    ("3L", "LLL", 1.8389089554500273, &["RunOver"]), // direction 1.55 deg
    ("3L", "LLL", 2.250528954182275, &["RunOver"]), // direction 0.66 deg
    ("3L", "LLH", 0.6585665110718807, &["RunOver"]), // direction 6.90 deg
    ("3L", "LLH", 0.9828712756266276, &["RunOver"]), // direction 5.37 deg
    ("3L", "LLH", 1.4303651197589307, &["RunOver"]), // direction 3.37 deg
    ("3L", "LLH", 1.804799005100787, &["RunOver"]), // direction 1.71 deg
    ("3L", "LLH", 2.250528954182275, &["RunOver"]), // direction 0.66 deg
    ("3L", "LHL", 0.6477554452991376, &["RunOver"]), // direction 6.96 deg
    ("3L", "LHL", 1.0234762229372192, &["RunOver"]), // direction 5.19 deg
    ("3L", "LHL", 1.428793857732234, &["RunOver"]), // direction 3.38 deg
    ("3L", "LHL", 1.8389735891259136, &["RunOver"]), // direction 1.55 deg
    ("3L", "LHL", 2.2543237108999947, &["RunOver"]), // direction 0.68 deg
    ("3L", "LHH", 0.6529398996130356, &["RunOver"]), // direction 6.93 deg
    ("3L", "LHH", 0.9873249696814212, &["RunOver"]), // direction 5.35 deg
    ("3L", "LHH", 1.4287970478647023, &["RunOver"]), // direction 3.38 deg
    ("3L", "LHH", 1.807176506818048, &["RunOver"]), // direction 1.70 deg
    ("3L", "LHH", 2.2543237108999947, &["RunOver"]), // direction 0.68 deg
    ("3L", "HLL", 0.14157426314285038, &["QuarterTurn", "RunOver"]), // direction 9.32 deg
    ("3L", "HLL", 0.4718968851532555, &["RunOver"]), // direction 7.15 deg
    ("3L", "HLL", 0.8140103961039371, &["RunOver"]), // direction 5.06 deg
    ("3L", "HLL", 1.0860814395213634, &["RunOver"]), // direction 3.50 deg
    ("3L", "HLL", 1.4409253560650552, &["RunOver"]), // direction 1.45 deg
    ("3L", "HLL", 1.7266329005453431, &["RunOver"]), // direction 0.51 deg
    ("3L", "HLH", 0.004687106004084784, &["QuarterTurn", "Direction", "RunOver"]), // direction 10.27 deg
    ("3L", "HLH", 0.060834641415551276, &["QuarterTurn", "RunOver"]), // direction 9.88 deg
    ("3L", "HLH", 0.475977088918517, &["RunOver"]), // direction 7.12 deg
    ("3L", "HLH", 0.7863025379388576, &["RunOver"]), // direction 5.23 deg
    ("3L", "HLH", 1.0860816482864246, &["RunOver"]), // direction 3.50 deg
    ("3L", "HLH", 1.4154341049479509, &["RunOver"]), // direction 1.61 deg
    ("3L", "HLH", 1.7266329005453431, &["RunOver"]), // direction 0.51 deg
    ("3L", "HHL", 0.13877040809884916, &["QuarterTurn", "RunOver"]), // direction 9.34 deg
    ("3L", "HHL", 0.4734316652255385, &["RunOver"]), // direction 7.14 deg
    ("3L", "HHL", 0.8125713237133175, &["RunOver"]), // direction 5.07 deg
    ("3L", "HHL", 1.088233296943568, &["RunOver"]), // direction 3.48 deg
    ("3L", "HHL", 1.4387235992762992, &["RunOver"]), // direction 1.47 deg
    ("3L", "HHL", 1.732440959468588, &["RunOver"]), // direction 0.56 deg
    ("3L", "HHL", 2.497826640204742, &["RunOver"]), // direction 3.86 deg
    ("3L", "HHL", 2.5176753861797496, &["RunOver"]), // direction 3.56 deg
    ("3L", "HHH", 0.002320473735161013, &["QuarterTurn", "Direction", "RunOver"]), // direction 10.29 deg
    ("3L", "HHH", 0.06586402504867203, &["QuarterTurn", "RunOver"]), // direction 9.84 deg
    ("3L", "HHH", 0.4753293068012153, &["RunOver"]), // direction 7.12 deg
    ("3L", "HHH", 0.7865768359700419, &["RunOver"]), // direction 5.22 deg
    ("3L", "HHH", 1.088233296943568, &["RunOver"]), // direction 3.48 deg
    ("3L", "HHH", 1.4148176051654644, &["RunOver"]), // direction 1.61 deg
    ("3L", "HHH", 1.732440959468588, &["RunOver"]), // direction 0.56 deg
    ("3L", "HHH", 2.4983723672768634, &["RunOver"]), // direction 3.85 deg
    ("3L", "HHH", 2.5176753861797496, &["RunOver"]), // direction 3.56 deg
];
