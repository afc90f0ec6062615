//! The report's figures as chart data, each with its alt text: vehicle
//! dynamics (the paper's Figures 3 and 4), the scene in plan view,
//! predicted rest position vs roll number (Figure 6) and side-view
//! trajectories (Figure 2). Drawing is [`crate::chart`]'s job.
//!
//! Alt text is written from the same numbers the chart draws, so the tagged
//! PDF describes each figure to a reader who cannot see it.
//!
//! Figures draw what the analysis computed: the vehicle curves sample the
//! analysis' own motions, the rest-position curves are the residual the
//! solver searched (at its own grid), and the trajectories are the
//! candidates' flights. Nothing here builds a model.

use std::f64::consts::TAU;

use crate::analysis::{Analysis, OccupantAnalysis};
use crate::case::RestPosition;
use crate::case::VehicleCorner;
use crate::chart::{Chart, HLine, Marker, MarkerName, Series, Shape};
use crate::format::fixed;
use crate::motion::{Motion, SharedMotion};
use crate::units::{DEGREE, UnitSystem};

/// Points per curve: smooth at report size, cheap to draw.
const CURVE_POINTS: usize = 240;

fn chart(x_label: &str, y_label: String) -> Chart {
    Chart {
        x_label: x_label.to_string(),
        y_label,
        series: Vec::new(),
        markers: Vec::new(),
        marker_names: vec![
            MarkerName::new(Shape::Circle, true, "kept candidate"),
            MarkerName::new(Shape::Circle, false, "excluded candidate"),
        ],
        hlines: Vec::new(),
        x_range: None,
        y_range: None,
        width: 640,
        height: 360,
        equal_aspect: false,
        legend_below: false,
    }
}

/// The most points of a motion's knots (roll marks, history rows) drawn on
/// its curve: enough to show where the data are, few enough to read.
const KNOT_MARKERS: usize = 40;

/// The knot times of a motion to draw (every one up to [`KNOT_MARKERS`],
/// evenly spaced beyond), with both ends.
fn knot_times(motion: &dyn Motion) -> Vec<f64> {
    let knots = motion.knots();
    if knots.is_empty() {
        return Vec::new();
    }
    let step = knots.len().div_ceil(KNOT_MARKERS).max(1);
    let mut times: Vec<f64> = knots.iter().step_by(step).copied().collect();
    if times.last() != knots.last() {
        times.extend(knots.last());
    }
    times
}

/// One curve per vehicle corner of a vehicle quantity against `x`, with
/// the motion's knots (roll marks, history rows) marked on the curves.
fn vehicle_chart(
    motions: &[(VehicleCorner, SharedMotion)],
    x_label: &str,
    x: impl Fn(&dyn Motion, f64) -> f64 + Copy,
    y_label: String,
    y: impl Fn(&dyn Motion, f64) -> f64 + Copy,
) -> Chart {
    let mut c = chart(x_label, y_label);
    c.marker_names = vec![MarkerName::new(
        Shape::Circle,
        true,
        "knot (mark, row or segment end)",
    )];
    for (i, (corner, motion)) in motions.iter().enumerate() {
        let motion = motion.as_ref();
        let points = (0..=CURVE_POINTS)
            .map(|k| {
                // Uniform in s = √(t/t_roll), which spreads points evenly in roll angle.
                let s = k as f64 / CURVE_POINTS as f64;
                let t = motion.duration() * s * s;
                (x(motion, t), y(motion, t))
            })
            .collect();
        c.series.push(Series {
            label: corner.label(),
            points,
            color: i,
            dashed: i > 0,
        });
        for t in knot_times(motion) {
            c.markers.push(Marker {
                label: None,
                x: x(motion, t),
                y: y(motion, t),
                color: i,
                filled: true,
                shape: Shape::Circle,
            });
        }
    }
    c
}

/// Roll number against the motion's time.
fn roll_number(m: &dyn Motion, t: f64) -> f64 {
    m.roll_angle(t) / TAU
}

/// Vehicle speed vs roll number for each drag factor (Figure 3).
pub fn vehicle_speed(analysis: &Analysis) -> Chart {
    let unit = analysis.case.units.speed();
    vehicle_chart(
        &analysis.case.vehicle.corners.0,
        "Roll number",
        roll_number,
        format!("Vehicle speed ({unit})"),
        move |m, t| unit.from_si(m.speed(t)),
    )
}

/// Roll rate vs roll number for each drag factor (Figure 4).
pub fn vehicle_roll_rate(analysis: &Analysis) -> Chart {
    vehicle_chart(
        &analysis.case.vehicle.corners.0,
        "Roll number",
        roll_number,
        "Roll rate (deg/s)".to_string(),
        |m, t| m.roll_rate(t) / DEGREE,
    )
}

/// Roll number against time, for a motion from the evidence (roll marks,
/// drag segments, an initial roll or a history), with its marks or rows.
pub fn vehicle_roll(analysis: &Analysis) -> Chart {
    vehicle_chart(
        &analysis.case.vehicle.corners.0,
        "Time t (s)",
        |_, t| t,
        "Roll number".to_string(),
        roll_number,
    )
}

/// Predicted rest position vs roll number for every corner, with the
/// documented rest position and every candidate marked (Figure 6). For a
/// plan rest position the curve is the residual along the heading, with the
/// documented position at zero.
pub fn rest_position(units: UnitSystem, o: &OccupantAnalysis) -> Chart {
    let unit = units.length();
    let plan = matches!(o.occupant.rest_position, RestPosition::Plan { .. });
    let y_label = if plan {
        format!("Predicted minus documented rest, along heading ({unit})")
    } else {
        format!("Predicted rest position ({unit})")
    };
    let mut c = chart("Roll number at ejection", y_label);
    c.height = 420;
    // The curve's height above the residual: the documented position for a
    // rest position along the path (so it reads as the rest position), zero
    // for a plan one (the residual itself).
    let offset = match o.occupant.rest_position {
        RestPosition::Along(x) => x,
        RestPosition::Plan { .. } => 0.0,
    };
    let mut total_roll: f64 = 0.0;
    for solution in &o.solutions {
        let corner = &solution.model.corner;
        let motion = solution.model.motion.as_ref();
        total_roll = total_roll.max(motion.total_roll());
        let points = solution
            .samples
            .grid
            .iter()
            .zip(&solution.samples.values)
            .map(|(s, f)| {
                // The solver's grid in s = √(t / t_end).
                let t = motion.duration() * s * s;
                (motion.roll_angle(t) / TAU, unit.from_si(f + offset))
            })
            .collect();
        c.series.push(Series {
            // The corner code alone keeps the legend small; the report's
            // corner table gives the values. Beyond a legend's worth of
            // corners the colours repeat and the legend would only list
            // them: the alt text and the tables say which is which.
            label: if o.solutions.len() <= MAX_LEGEND_CORNERS {
                corner.code()
            } else {
                String::new()
            },
            points,
            color: corner.index,
            dashed: corner.index >= 4,
        });
    }
    let target = match o.occupant.rest_position {
        RestPosition::Along(x) => unit.from_si(x),
        RestPosition::Plan { .. } => 0.0,
    };
    // The axis ends at the total roll; the legend goes where the data are not.
    let rolls = total_roll / TAU;
    c.x_range = Some((0.0, rolls));
    c.hlines.push(HLine {
        label: "Documented rest".to_string(),
        y: target,
    });
    // Markers stay unlabelled: a scenario's crossings lie close together and
    // labels would overlap; the scenario table gives their roll numbers.
    for a in &o.candidates {
        c.markers.push(Marker {
            label: None,
            x: a.candidate.ejection.roll_number(),
            y: target,
            color: a.candidate.corner.index,
            filled: a.verdict.kept(),
            shape: Shape::Circle,
        });
    }
    c
}

/// Side view of the surviving scenarios (Figure 2): for each, the kept
/// member with the median roll number, from launch through landing to rest.
pub fn trajectories(units: UnitSystem, o: &OccupantAnalysis) -> Chart {
    let unit = units.length();
    let mut c = chart(
        &format!("Distance along path x ({unit})"),
        format!("Height z ({unit})"),
    );
    for (i, a) in representatives(o).into_iter().enumerate() {
        let e = &a.candidate.ejection;
        let mut points: Vec<(f64, f64)> = (0..=CURVE_POINTS / 2)
            .map(|k| {
                let tau = e.time_in_air * k as f64 / (CURVE_POINTS / 2) as f64;
                let (x, z) = e.flight_at(tau);
                (unit.from_si(x), unit.from_si(z.max(0.0)))
            })
            .collect();
        points.push((unit.from_si(e.rest_x), 0.0));
        c.series.push(Series {
            label: format!(
                "{} ({}, roll {})",
                a.scenario,
                a.candidate.corner.code(),
                fixed(e.roll_number(), 2)
            ),
            points,
            color: i,
            dashed: false,
        });
        c.markers.push(Marker {
            label: None,
            x: unit.from_si(e.rest_x),
            y: 0.0,
            color: i,
            filled: true,
            shape: Shape::Circle,
        });
    }
    c
}

/// The most corners whose curves the rest-position legend names.
pub const MAX_LEGEND_CORNERS: usize = 16;

/// For each surviving scenario, in order, its kept member with the median
/// roll number: the one the side view and the scene draw.
pub fn representatives(o: &OccupantAnalysis) -> Vec<&crate::analysis::Assessed> {
    o.scenarios
        .iter()
        .filter(|s| s.survives)
        .filter_map(|s| {
            let mut members = s.kept_members.clone();
            members.sort_by(|&a, &b| {
                let roll = |m: usize| o.candidates[m].candidate.ejection.roll_number();
                roll(a).total_cmp(&roll(b))
            });
            members.get(members.len() / 2).map(|&m| &o.candidates[m])
        })
        .collect()
}

/// One figure of the report: where it goes, what it draws, and its alt text.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Path relative to the report, e.g. `figures/scene.svg`.
    pub file: String,
    pub chart: Chart,
    /// A description of what the figure shows, from its data.
    pub alt: String,
}

/// Every figure of the report, in a fixed order.
pub fn all(analysis: &Analysis) -> Vec<Figure> {
    let units = analysis.case.units;
    let names = super::vehicle::figure_names(&analysis.case);
    let motions = &analysis.case.vehicle.corners.0;
    let mut out = vec![
        Figure {
            file: names.speed,
            chart: vehicle_speed(analysis),
            alt: alt::vehicle_speed(units, motions),
        },
        Figure {
            file: names.roll_rate,
            chart: vehicle_roll_rate(analysis),
            alt: alt::vehicle_roll_rate(motions),
        },
    ];
    if let Some(roll) = names.roll {
        out.push(Figure {
            file: roll,
            chart: vehicle_roll(analysis),
            alt: alt::vehicle_roll(motions),
        });
    }
    out.push(Figure {
        file: names.scene,
        chart: scene(analysis),
        alt: alt::scene(analysis),
    });
    for (i, o) in analysis.occupants.iter().enumerate() {
        let names = super::context::occupant_figure_names(i, &o.occupant.id);
        out.push(Figure {
            file: names.rest,
            chart: rest_position(units, o),
            alt: alt::rest_position(units, o),
        });
        out.push(Figure {
            file: names.trajectory,
            chart: trajectories(units, o),
            alt: alt::trajectories(units, o),
        });
    }
    out
}

/// Palette index of the CG path and the roll marks (black).
const PATH_COLOR: usize = 6;
/// Palette index of obstacles (orange).
const OBSTACLE_COLOR: usize = 4;
/// Palette indices of occupants in the scene, in order (the path's and
/// the obstacles' colours left out).
const OCCUPANT_COLORS: [usize; 6] = [0, 1, 2, 3, 5, 7];

/// The roll-mark times of a motion: when its roll angle reaches each whole
/// revolution after its start (bisection on the non-decreasing θ(t)).
pub fn whole_roll_times(motion: &dyn Motion) -> Vec<(u32, f64)> {
    let end = motion.duration();
    let first = (motion.roll_angle(0.0) / TAU).floor() as i64 + 1;
    let last = (motion.roll_angle(end) / TAU).floor() as i64;
    (first.max(1)..=last)
        .filter_map(|n| {
            let target = n as f64 * TAU;
            let (mut lo, mut hi) = (0.0_f64, end);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if motion.roll_angle(mid) < target {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            u32::try_from(n).ok().map(|n| (n, hi))
        })
        .collect()
}

/// Where a candidate's ejection, landing and rest lie in plan view: the CG
/// at ejection P(x_cg) plus each distance from it along the heading u there
/// (the model is planar along the heading; with no heading change u = +x).
pub fn plan_points(
    path: &crate::motion::PlanPath,
    e: &crate::occupant::ejection::Ejection,
) -> [(f64, f64); 3] {
    let (px, py) = path.position(e.vehicle_x);
    let (ux, uy) = path.direction(e.vehicle_x);
    let at = |x: f64| {
        let d = x - e.vehicle_x;
        (px + d * ux, py + d * uy)
    };
    [at(e.launch_x), at(e.landing_x), at(e.rest_x)]
}

/// An occupant's documented rest position in plan view.
pub fn documented_plan(path: &crate::motion::PlanPath, rest: RestPosition) -> (f64, f64) {
    match rest {
        RestPosition::Along(x) => path.position(x),
        RestPosition::Plan { x, y } => (x, y),
    }
}

/// The scene in plan view: the CG path with each whole roll marked (at the
/// first and the last vehicle corner), the vehicle at rest, obstacles over
/// their extent along the path, every occupant's documented rest and, for
/// each surviving scenario, its ejection, landing and rest joined by the
/// flight and slide; equal scales and a scale bar.
pub fn scene(analysis: &Analysis) -> Chart {
    let case = &analysis.case;
    let unit = case.units.length();
    let mut c = chart(
        &format!("x, along the initial heading ({unit})"),
        format!("y, to its left ({unit})"),
    );
    // A strip for a straight path (its y carries nothing), taller for a curve.
    c.height = if case.vehicle.heading_change == 0.0 {
        260
    } else {
        400
    };
    c.equal_aspect = true;
    c.legend_below = true;
    c.marker_names = vec![
        MarkerName::new(Shape::Square, true, "vehicle at rest"),
        MarkerName::new(Shape::Square, false, "whole roll (first corner)"),
        MarkerName::new(Shape::Diamond, false, "whole roll (last corner)"),
        MarkerName::new(Shape::Diamond, true, "documented rest"),
        MarkerName::new(Shape::Triangle, true, "ejection"),
        MarkerName::new(Shape::Triangle, false, "landing"),
        MarkerName::new(Shape::Circle, true, "predicted rest"),
    ];
    let motions = &case.vehicle.corners.0;
    let Some((_, first)) = motions.first() else {
        return c;
    };
    let path = crate::motion::PlanPath::new(case.vehicle.heading_change, first.roll_distance());
    let to_display = |(x, y): (f64, f64)| (unit.from_si(x), unit.from_si(y));
    let along = |from: f64, to: f64| -> Vec<(f64, f64)> {
        (0..=CURVE_POINTS / 2)
            .map(|k| {
                to_display(path.position(from + (to - from) * k as f64 / (CURVE_POINTS / 2) as f64))
            })
            .collect()
    };
    c.series.push(Series {
        label: "vehicle CG path".to_string(),
        points: along(0.0, first.roll_distance()),
        color: PATH_COLOR,
        dashed: false,
    });
    let last = motions.len() - 1;
    for (k, (_, motion)) in motions.iter().enumerate() {
        if k != 0 && k != last {
            continue;
        }
        for (n, t) in whole_roll_times(motion.as_ref()) {
            let (x, y) = to_display(path.position(motion.position(t)));
            c.markers.push(Marker {
                label: (k == 0).then(|| n.to_string()),
                x,
                y,
                color: PATH_COLOR,
                filled: false,
                shape: if k == 0 {
                    Shape::Square
                } else {
                    Shape::Diamond
                },
            });
        }
    }
    let (vx, vy) = to_display(path.position(first.roll_distance()));
    c.markers.push(Marker {
        label: None,
        x: vx,
        y: vy,
        color: PATH_COLOR,
        filled: true,
        shape: Shape::Square,
    });
    // Obstacles: exact along the path; their width across it is not in
    // the case, so each is drawn as a box of a fixed fraction of the path.
    let half_width = 0.04 * first.roll_distance().max(1e-9);
    for (k, obstacle) in case.evidence.obstacles.iter().enumerate() {
        let mut outline = Vec::new();
        for (s, side) in [
            (obstacle.from, 1.0),
            (obstacle.to, 1.0),
            (obstacle.to, -1.0),
            (obstacle.from, -1.0),
            (obstacle.from, 1.0),
        ] {
            let (px, py) = path.position(s);
            let (ux, uy) = path.direction(s);
            outline.push(to_display((
                px - side * half_width * uy,
                py + side * half_width * ux,
            )));
        }
        c.series.push(Series {
            label: format!("obstacle {}", obstacle.name),
            points: outline,
            color: OBSTACLE_COLOR,
            dashed: k % 2 == 1,
        });
    }
    for (i, o) in analysis.occupants.iter().enumerate() {
        let color = OCCUPANT_COLORS[i % OCCUPANT_COLORS.len()];
        let (rx, ry) = to_display(documented_plan(&path, o.occupant.rest_position));
        c.markers.push(Marker {
            label: Some(o.occupant.id.clone()),
            x: rx,
            y: ry,
            color,
            filled: true,
            shape: Shape::Diamond,
        });
        let representatives = representatives(o);
        for (k, a) in representatives.iter().enumerate() {
            let e = &a.candidate.ejection;
            let model_path = o
                .solutions
                .get(a.candidate.corner.index)
                .map_or(path, |s| s.model.path);
            let [launch, landing, rest] = plan_points(&model_path, e).map(to_display);
            c.series.push(Series {
                label: if k == 0 {
                    format!("{}: flight and slide", o.occupant.id)
                } else {
                    String::new()
                },
                points: vec![launch, landing, rest],
                color,
                dashed: false,
            });
            // Unlabelled: on a straight path a scenario's points lie on one
            // line and labels would pile up; the alt text lists them.
            for (point, shape, filled) in [
                (launch, Shape::Triangle, true),
                (landing, Shape::Triangle, false),
                (rest, Shape::Circle, true),
            ] {
                c.markers.push(Marker {
                    label: None,
                    x: point.0,
                    y: point.1,
                    color,
                    filled,
                    shape,
                });
            }
        }
    }
    // The scale bar: a round length about a fifth of the scene's width,
    // under its lower left corner.
    let xs = c
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .chain(c.markers.iter().map(|m| m.x));
    let ys = c
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain(c.markers.iter().map(|m| m.y));
    let (x_lo, x_hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (y_lo, y_hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if x_hi > x_lo {
        let length = round_length((x_hi - x_lo) / 5.0);
        let span = (x_hi - x_lo).max(y_hi - y_lo);
        let y = y_lo - 0.08 * span;
        let tick = 0.015 * span;
        c.series.push(Series {
            label: format!("scale bar: {} {unit}", fixed(length, 0)),
            points: vec![
                (x_lo, y + tick),
                (x_lo, y),
                (x_lo + length, y),
                (x_lo + length, y + tick),
            ],
            color: PATH_COLOR,
            dashed: false,
        });
    }
    c
}

/// The largest 1, 2 or 5 × 10^k not above `span` (at least 1).
fn round_length(span: f64) -> f64 {
    // Also catches a NaN span.
    if span.is_nan() || span < 1.0 {
        return 1.0;
    }
    let power = 10f64.powf(span.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&l| l <= span)
        .unwrap_or(power)
}

/// Alt text of each figure, from the numbers it draws.
mod alt {
    use std::f64::consts::TAU;

    use super::{UnitSystem, representatives};
    use crate::analysis::{Analysis, OccupantAnalysis};
    use crate::case::{RestPosition, VehicleCorner};
    use crate::format::fixed;
    use crate::motion::SharedMotion;
    use crate::solve::quantity::Quantity;
    use crate::units::DEGREE;

    fn rolls(radians: f64) -> String {
        fixed(radians / TAU, 2)
    }

    fn corners(motions: &[(VehicleCorner, SharedMotion)]) -> String {
        let n = motions.len();
        if n == 1 {
            "one vehicle corner".to_string()
        } else {
            format!("{n} vehicle corners")
        }
    }

    /// "TITLE at N vehicle corners; LABEL: DESCRIPTION; ...".
    fn per_corner(
        title: &str,
        motions: &[(VehicleCorner, SharedMotion)],
        describe: impl Fn(&dyn crate::motion::Motion) -> String,
    ) -> String {
        let each: Vec<String> = motions
            .iter()
            .map(|(corner, m)| format!("{}: {}", corner.label(), describe(m.as_ref())))
            .collect();
        format!("{title} at {}; {}.", corners(motions), each.join("; "))
    }

    pub(super) fn vehicle_speed(
        units: UnitSystem,
        motions: &[(VehicleCorner, SharedMotion)],
    ) -> String {
        let unit = units.speed();
        per_corner("Vehicle speed against roll number", motions, |m| {
            format!(
                "{} {} at roll {}, 0 at rest after {} rolls",
                fixed(unit.from_si(m.speed(0.0)), 1),
                unit.symbol,
                rolls(m.roll_angle(0.0)),
                rolls(m.total_roll())
            )
        })
    }

    pub(super) fn vehicle_roll_rate(motions: &[(VehicleCorner, SharedMotion)]) -> String {
        per_corner("Roll rate against roll number", motions, |m| {
            format!(
                "peak {} deg/s, 0 at rest after {} rolls",
                fixed(m.peak_roll_rate() / DEGREE, 0),
                rolls(m.total_roll())
            )
        })
    }

    pub(super) fn vehicle_roll(motions: &[(VehicleCorner, SharedMotion)]) -> String {
        per_corner("Roll number against time", motions, |m| {
            format!(
                "from roll {} at t = 0 to roll {} at t = {} s, {} knots marked",
                rolls(m.roll_angle(0.0)),
                rolls(m.total_roll()),
                fixed(m.duration(), 2),
                m.knots().len()
            )
        })
    }

    pub(super) fn rest_position(units: UnitSystem, o: &OccupantAnalysis) -> String {
        let unit = units.length();
        let target = match o.occupant.rest_position {
            RestPosition::Along(x) => format!(
                "the documented {} {}",
                fixed(unit.from_si(x), 0),
                unit.symbol
            ),
            RestPosition::Plan { .. } => "the documented rest position (zero)".to_string(),
        };
        let kept = o.candidates.iter().filter(|a| a.verdict.kept()).count();
        let crossings: Vec<String> = o
            .scenarios
            .iter()
            .map(|s| {
                let span = s.scenario.spans.get(Quantity::Roll);
                let excluded = if s.survives { "" } else { " (excluded)" };
                if fixed(span.min, 2) == fixed(span.max, 2) {
                    format!("{} at roll {}{excluded}", s.scenario.id, fixed(span.min, 2))
                } else {
                    format!(
                        "{} at rolls {} to {}{excluded}",
                        s.scenario.id,
                        fixed(span.min, 2),
                        fixed(span.max, 2)
                    )
                }
            })
            .collect();
        let n = o.solutions.len();
        let crossed = if crossings.is_empty() {
            " is never crossed".to_string()
        } else {
            format!(" is crossed by scenario {}", crossings.join(", "))
        };
        format!(
            "Predicted rest position against roll number at ejection for {n} corner{}; {target}{crossed}. {} candidates, {kept} kept.",
            if n == 1 { "" } else { "s" },
            o.candidates.len()
        )
    }

    pub(super) fn trajectories(units: UnitSystem, o: &OccupantAnalysis) -> String {
        let unit = units.length();
        let len = |v: f64| format!("{} {}", fixed(unit.from_si(v), 1), unit.symbol);
        let each: Vec<String> = representatives(o)
            .iter()
            .map(|a| {
                let e = &a.candidate.ejection;
                format!(
                    "{} ({}, roll {}): launched at x = {} from a height of {}, peak {} above the ground, lands at x = {} and slides to rest at x = {}",
                    a.scenario,
                    a.candidate.corner.code(),
                    fixed(e.roll_number(), 2),
                    len(e.launch_x),
                    len(e.launch_z),
                    len(e.max_height),
                    len(e.landing_x),
                    len(e.rest_x)
                )
            })
            .collect();
        if each.is_empty() {
            return format!(
                "Side view of occupant {}: no scenario survives, so no trajectory is drawn.",
                o.occupant.id
            );
        }
        format!(
            "Side view of occupant {}'s surviving scenarios, one trajectory each: {}.",
            o.occupant.id,
            each.join("; ")
        )
    }

    pub(super) fn scene(analysis: &Analysis) -> String {
        let case = &analysis.case;
        let unit = case.units.length();
        let len = |v: f64| format!("{} {}", fixed(unit.from_si(v), 1), unit.symbol);
        let point = |(x, y): (f64, f64)| format!("({}, {})", len(x), len(y));
        let Some((_, first)) = case.vehicle.corners.0.first() else {
            return "Plan view of the scene.".to_string();
        };
        let path = crate::motion::PlanPath::new(case.vehicle.heading_change, first.roll_distance());
        let heading = if case.vehicle.heading_change == 0.0 {
            "straight along x".to_string()
        } else {
            format!(
                "curving {} deg",
                fixed(case.vehicle.heading_change / DEGREE, 1)
            )
        };
        let mut text = format!(
            "Plan view of the scene with equal scales: the vehicle's CG path runs {heading} from the origin to the vehicle's rest at {}, {} rolls later, with each whole roll marked",
            point(path.position(first.roll_distance())),
            rolls(first.total_roll())
        );
        for obstacle in &case.evidence.obstacles {
            text.push_str(&format!(
                "; obstacle {} from {} to {} along the path",
                obstacle.name,
                len(obstacle.from),
                len(obstacle.to)
            ));
        }
        for o in &analysis.occupants {
            let representatives = representatives(o);
            text.push_str(&format!(
                "; occupant {} documented at rest at {}, {} surviving scenario{}",
                o.occupant.id,
                point(super::documented_plan(&path, o.occupant.rest_position)),
                representatives.len(),
                if representatives.len() == 1 { "" } else { "s" }
            ));
            for a in representatives {
                let model_path = o
                    .solutions
                    .get(a.candidate.corner.index)
                    .map_or(path, |s| s.model.path);
                let [launch, landing, rest] =
                    super::plan_points(&model_path, &a.candidate.ejection);
                text.push_str(&format!(
                    " ({} ejected at {}, lands at {}, rests at {})",
                    a.scenario,
                    point(launch),
                    point(landing),
                    point(rest)
                ));
            }
        }
        text.push('.');
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bar_lengths_are_round() {
        for (span, length) in [
            (0.3, 1.0),
            (1.0, 1.0),
            (3.9, 2.0),
            (7.0, 5.0),
            (40.0, 20.0),
            (99.0, 50.0),
            (100.0, 100.0),
        ] {
            assert_eq!(round_length(span), length, "{span}");
        }
        assert_eq!(round_length(f64::NAN), 1.0);
    }

    #[test]
    fn whole_rolls_are_found_where_the_roll_angle_reaches_them() {
        // The paper's model: 4 rolls over 106 ft at f_d = 0.3.
        let motion = crate::motion::generalized(32.31, 4.0 * TAU, 0.3, 9.81).unwrap();
        let times = whole_roll_times(&motion);
        let rolls: Vec<u32> = times.iter().map(|(n, _)| *n).collect();
        assert!(rolls == [1, 2, 3, 4] || rolls == [1, 2, 3], "{rolls:?}");
        for (n, t) in times {
            let reached = motion.roll_angle(t) / TAU;
            assert!((reached - f64::from(n)).abs() < 1e-9, "roll {n}: {reached}");
        }
    }

    #[test]
    fn plan_points_lie_along_the_heading_at_ejection() {
        let path = crate::motion::PlanPath::new(0.5, 32.31);
        let motion = crate::motion::generalized(32.31, 4.0 * TAU, 0.3, 9.81).unwrap();
        let occupant = crate::occupant::ejection::OccupantParams {
            portal_angle: 130f64.to_radians(),
            launch_radius: 1.3,
            slide_friction: 0.6,
        };
        let e = crate::occupant::ejection::eject(&motion, &occupant, 9.81, 1.0);
        let (px, py) = path.position(e.vehicle_x);
        let (ux, uy) = path.direction(e.vehicle_x);
        let [launch, landing, rest] = plan_points(&path, &e);
        let along = |x: f64| x - e.vehicle_x;
        for (point, d) in [
            (launch, along(e.launch_x)),
            (landing, along(e.landing_x)),
            (rest, along(e.rest_x)),
        ] {
            assert!((point.0 - (px + d * ux)).abs() < 1e-12);
            assert!((point.1 - (py + d * uy)).abs() < 1e-12);
        }
    }
}
