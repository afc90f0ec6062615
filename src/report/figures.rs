//! The report's figures as chart data: vehicle dynamics (the paper's
//! Figures 3 and 4), predicted rest position vs roll number (Figure 6) and
//! side-view trajectories (Figure 2). Drawing is [`crate::chart`]'s job.
//!
//! Figures draw what the analysis computed: the vehicle curves sample the
//! analysis' own motions, the rest-position curves are the residual the
//! solver searched (at its own grid), and the trajectories are the
//! candidates' flights. Nothing here builds a model.

use std::f64::consts::TAU;

use crate::analysis::{Analysis, OccupantAnalysis};
use crate::case::RestPosition;
use crate::case::VehicleCorner;
use crate::chart::{Chart, HLine, Marker, Series};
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
        marker_names: (
            "kept candidate".to_string(),
            "excluded candidate".to_string(),
        ),
        hlines: Vec::new(),
        x_range: None,
        y_range: None,
        width: 640,
        height: 360,
        equal_aspect: false,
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
    c.marker_names.0 = "knot (mark, row or segment end)".to_string();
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
            // corner table gives the values.
            label: corner.code(),
            points,
            color: corner.index,
            dashed: corner.index >= 4,
        });
    }
    let target = match o.occupant.rest_position {
        RestPosition::Along(x) => unit.from_si(x),
        RestPosition::Plan { .. } => 0.0,
    };
    // Room on the right for the legend, which has an entry per corner.
    let rolls = total_roll / TAU;
    c.x_range = Some((0.0, rolls * 1.5));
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
    for (i, s) in o.scenarios.iter().filter(|s| s.survives).enumerate() {
        let mut members = s.kept_members.clone();
        members.sort_by(|&a, &b| {
            let roll = |m: usize| o.candidates[m].candidate.ejection.roll_number();
            roll(a).total_cmp(&roll(b))
        });
        let Some(&m) = members.get(members.len() / 2) else {
            continue;
        };
        let a = &o.candidates[m];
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
        });
    }
    c
}

/// Every figure of the report as (file name, chart), in a fixed order.
pub fn all(analysis: &Analysis) -> Vec<(String, Chart)> {
    let units = analysis.case.units;
    let names = super::vehicle::figure_names(&analysis.case);
    let mut out = vec![
        (names.speed, vehicle_speed(analysis)),
        (names.roll_rate, vehicle_roll_rate(analysis)),
    ];
    if let Some(roll) = names.roll {
        out.push((roll, vehicle_roll(analysis)));
    }
    for (i, o) in analysis.occupants.iter().enumerate() {
        let names = super::context::occupant_figure_names(i, &o.occupant.id);
        out.push((names.rest, rest_position(units, o)));
        out.push((names.trajectory, trajectories(units, o)));
    }
    out
}
