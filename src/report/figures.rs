//! The report's figures as chart data: vehicle dynamics (the paper's
//! Figures 3 and 4), predicted rest position vs roll number (Figure 6) and
//! side-view trajectories (Figure 2). Drawing is [`crate::figure`]'s job.

use crate::analysis::{Analysis, OccupantAnalysis};
use crate::case::{Case, RestPosition};
use crate::figure::{Chart, HLine, Marker, Series};
use crate::format::fixed;
use crate::model::{OccupantParams, PlanPath, VehicleDynamics, eject};
use crate::solver::Residual;
use crate::units::DEGREE;

/// Points per curve: smooth at report size, cheap to draw.
const CURVE_POINTS: usize = 240;

fn chart(x_label: &str, y_label: String) -> Chart {
    Chart {
        x_label: x_label.to_string(),
        y_label,
        series: Vec::new(),
        markers: Vec::new(),
        hlines: Vec::new(),
        x_range: None,
        y_range: None,
        width: 640,
        height: 360,
        equal_aspect: false,
    }
}

fn dynamics(case: &Case) -> Vec<VehicleDynamics> {
    case.vehicle
        .drag_factor
        .ends()
        .into_iter()
        .map(|f| {
            VehicleDynamics::new(
                case.vehicle.roll_distance,
                case.vehicle.total_roll,
                f,
                case.gravity,
            )
        })
        .collect()
}

/// Samples a vehicle quantity against roll number over the whole roll.
fn vehicle_curve(v: &VehicleDynamics, y: impl Fn(&VehicleDynamics, f64) -> f64) -> Vec<(f64, f64)> {
    (0..=CURVE_POINTS)
        .map(|i| {
            // Uniform in s = √(t/t_roll), which spreads points evenly in roll angle.
            let s = i as f64 / CURVE_POINTS as f64;
            let t = v.roll_duration * s * s;
            (v.roll_angle(t) / std::f64::consts::TAU, y(v, t))
        })
        .collect()
}

/// Vehicle speed vs roll number for each drag factor (Figure 3).
pub fn vehicle_speed(case: &Case) -> Chart {
    let unit = case.units.speed();
    let mut c = chart("Roll number", format!("Vehicle speed ({unit})"));
    for (i, v) in dynamics(case).iter().enumerate() {
        c.series.push(Series {
            label: format!("f_d = {}", fixed(v.drag_factor, 2)),
            points: vehicle_curve(v, |v, t| unit.from_si(v.speed(t))),
            color: i,
            dashed: i > 0,
        });
    }
    c
}

/// Roll rate vs roll number for each drag factor (Figure 4).
pub fn vehicle_roll_rate(case: &Case) -> Chart {
    let mut c = chart("Roll number", "Roll rate (deg/s)".to_string());
    for (i, v) in dynamics(case).iter().enumerate() {
        c.series.push(Series {
            label: format!("f_d = {}", fixed(v.drag_factor, 2)),
            points: vehicle_curve(v, |v, t| v.roll_rate(t) / DEGREE),
            color: i,
            dashed: i > 0,
        });
    }
    c
}

/// Predicted rest position vs roll number for every corner, with the
/// documented rest position and every candidate marked (Figure 6). For a
/// plan rest position the curve is the residual along the heading, with the
/// documented position at zero.
pub fn rest_position(case: &Case, o: &OccupantAnalysis) -> Chart {
    let unit = case.units.length();
    let plan = matches!(o.occupant.rest_position, RestPosition::Plan { .. });
    let y_label = if plan {
        format!("Predicted minus documented rest, along heading ({unit})")
    } else {
        format!("Predicted rest position ({unit})")
    };
    let mut c = chart("Roll number at ejection", y_label);
    c.height = 420;
    let path = PlanPath::new(case.vehicle.heading_change, case.vehicle.roll_distance);
    for corner in &o.corners {
        let vehicle = VehicleDynamics::new(
            case.vehicle.roll_distance,
            case.vehicle.total_roll,
            corner.drag_factor,
            case.gravity,
        );
        let params = OccupantParams {
            portal_angle: o.occupant.portal_angle,
            launch_radius: corner.launch_radius,
            slide_friction: corner.slide_friction,
        };
        let residual = Residual {
            vehicle,
            params,
            path,
            target: &o.occupant.rest_position,
        };
        let points = (0..=CURVE_POINTS * 2)
            .map(|i| {
                let t = residual.time(i as f64 / (CURVE_POINTS * 2) as f64);
                let e = eject(&vehicle, &params, t);
                let y = if plan { residual.at_time(t) } else { e.rest_x };
                (e.roll_number(), unit.from_si(y))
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
    let rolls = case.vehicle.total_roll / std::f64::consts::TAU;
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
            color: a.candidate.corner,
            filled: a.verdict.kept(),
        });
    }
    c
}

/// Side view of the surviving scenarios (Figure 2): for each, the kept
/// member with the median roll number, from launch through landing to rest.
pub fn trajectories(case: &Case, o: &OccupantAnalysis) -> Chart {
    let unit = case.units.length();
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
        let g = case.gravity;
        let mut points: Vec<(f64, f64)> = (0..=CURVE_POINTS / 2)
            .map(|k| {
                let tau = e.time_in_air * k as f64 / (CURVE_POINTS / 2) as f64;
                let x = e.launch_x + e.launch_vx * tau;
                let z = (e.launch_z + e.launch_vz * tau - 0.5 * g * tau * tau).max(0.0);
                (unit.from_si(x), unit.from_si(z))
            })
            .collect();
        points.push((unit.from_si(e.rest_x), 0.0));
        c.series.push(Series {
            label: format!(
                "{} ({}, roll {})",
                a.scenario,
                o.corners[a.candidate.corner].code(),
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
    let case = &analysis.case;
    let names = super::context::vehicle_figure_names();
    let mut out = vec![
        (names.speed, vehicle_speed(case)),
        (names.roll_rate, vehicle_roll_rate(case)),
    ];
    for (i, o) in analysis.occupants.iter().enumerate() {
        let names = super::context::occupant_figure_names(i, &o.occupant.id);
        out.push((names.rest, rest_position(case, o)));
        out.push((names.trajectory, trajectories(case, o)));
    }
    out
}
