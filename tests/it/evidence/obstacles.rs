//! Obstacles: the airborne path over an obstacle and a slide across one.

use super::*;
#[test]
fn airborne_path_clearing_an_obstacle_by_a_hair_is_kept_and_touching_it_excluded() {
    let f = Fixture::new().si();
    let e = standard();
    // A pole at x = 4 m: τ = 0.5 s, z = 1 + 2 − 9.8125/8 = 1.7734375 m, exactly.
    let z = 1.7734375;
    assert_eq!(height_at(&e, 4.0), z);
    assert_eq!(lowest_height_over(&e, 4.0, 4.0, &super::FLAT), Some(z));
    // Clears by a hair.
    assert_eq!(
        obstacle_hit(&e, &obstacle("pole", 4.0, 4.0, z - 1e-9), &f.ctx()),
        None
    );
    // Exactly equal height counts as a hit.
    let text = f.excluded(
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
    assert_eq!(lowest_height_over(&e, 3.0, 5.0, &super::FLAT), Some(z5));
    let f = Fixture::new();
    assert_eq!(
        obstacle_hit(&e, &obstacle("sign", 3.0, 5.0, z5 - 1e-9), &f.ctx()),
        None
    );
    assert!(obstacle_hit(&e, &obstacle("sign", 3.0, 5.0, z5), &f.ctx()).is_some());
    // A span around the launch point starts at the launch height.
    assert_eq!(
        lowest_height_over(&e, -1.0, 0.5, &super::FLAT),
        Some(height_at(&e, 0.5).min(1.0))
    );
    assert_eq!(lowest_height_over(&e, -1.0, 0.0, &super::FLAT), Some(1.0));
    // A span holding the landing point reaches the ground.
    let land = e.landing_x;
    assert_eq!(
        lowest_height_over(&e, land - 0.1, land + 0.1, &super::FLAT),
        Some(0.0)
    );
}

#[test]
fn obstacle_behind_the_launch_point_or_beyond_the_landing_is_not_over_the_flight() {
    let f = Fixture::new();
    let e = standard();
    // Behind the launch point (x < 0) of a forward throw.
    assert_eq!(lowest_height_over(&e, -3.0, -1e-9, &super::FLAT), None);
    assert_eq!(
        obstacle_hit(&e, &obstacle("trailer", -3.0, -1e-9, 30.0), &f.ctx()),
        None
    );
    // Beyond the rest position: neither flight nor slide reaches it.
    let beyond = e.rest_x + 1e-9;
    assert_eq!(
        lowest_height_over(&e, beyond, beyond + 1.0, &super::FLAT),
        None
    );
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
    assert_eq!(lowest_height_over(&e, -4.0, -4.0, &super::FLAT), Some(z));
    assert_eq!(
        obstacle_hit(&e, &obstacle("pole", -4.0, -4.0, z - 1e-9), &f.ctx()),
        None
    );
    assert!(obstacle_hit(&e, &obstacle("pole", -4.0, -4.0, z), &f.ctx()).is_some());
    // An obstacle ahead of the launch point is behind a backwards throw.
    assert_eq!(lowest_height_over(&e, 4.0, 4.0, &super::FLAT), None);
    assert_eq!(
        obstacle_hit(&e, &obstacle("pole", 4.0, 4.0, 30.0), &f.ctx()),
        None
    );
    // Its backwards slide crosses an obstacle between landing and rest.
    let mid = 0.5 * (e.landing_x + e.rest_x);
    let text = f.excluded(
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
    assert_eq!(
        lowest_height_over(&e, kerb.from, kerb.to, &super::FLAT),
        None
    );
    let text = f.excluded(obstacle_hit(&e, &kerb, &f.ctx()), Rule::Obstacle);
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
    let vehicle = ejreport::motion::generalized(106.0 * FOOT, 4.0 * TAU, 0.4, G).unwrap();
    let params = OccupantParams {
        portal_angle: 35.0 * DEGREE,
        launch_radius: 44.0 * INCH,
        slide_friction: 0.6,
    };
    let (mut over, mut backwards) = (0, 0);
    // (At t_roll the vehicle and the perimeter stop: a vertical drop, tested below.)
    for i in 0..200 {
        let e = eject(
            &vehicle,
            &params,
            G,
            ejreport::motion::Motion::duration(&vehicle) * i as f64 / 200.0,
        );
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
            let got = lowest_height_over(&e, from, to, &super::FLAT);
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
    assert_eq!(lowest_height_over(&e, 1.0, 3.0, &super::FLAT), Some(0.0));
    assert_eq!(lowest_height_over(&e, 2.5, 3.0, &super::FLAT), None);
}

// ---------------------------------------------------------------------------
// 4. Forward release
