//! Corners: the paper's bracketing. Each occupant is solved at every
//! combination of the low and high ends of drag factor, launch radius and
//! slide friction (2³ = 8 corners; a parameter given as one value
//! contributes one end), and [`CornerModel`] is the model of one corner:
//! its vehicle motion, the occupant's parameters and the plan path, built in
//! one place for the solver, the figures and the report.

use crate::case::{Bracket, Case, Occupant};
use crate::motion::{self, PlanPath, SharedMotion, VehicleCorner};
use crate::occupant::{Ejection, OccupantParams, eject};

/// Which end of a parameter's bracket a corner uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum End {
    Low,
    High,
    /// The parameter was given as a single value.
    Only,
}

impl End {
    fn letter(self) -> char {
        match self {
            End::Low => 'L',
            End::High => 'H',
            End::Only => '-',
        }
    }
}

/// One combination of parameter ends.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Corner {
    /// Position in the corner list (0-based).
    pub index: usize,
    pub drag_factor: f64,
    /// Launch radius, m.
    pub launch_radius: f64,
    pub slide_friction: f64,
    /// Which ends these are: drag factor, launch radius, slide friction.
    pub ends: [End; 3],
}

impl Corner {
    /// A three-letter code such as `LHL` (low f_d, high r, low μ; `-` for a single value).
    pub fn code(&self) -> String {
        self.ends.iter().map(|e| e.letter()).collect()
    }

    /// The vehicle's parameters at this corner.
    pub fn vehicle(&self) -> VehicleCorner {
        VehicleCorner {
            drag_factor: self.drag_factor,
        }
    }
}

/// The ends of a bracket, low before high.
fn ends(bracket: &Bracket) -> Vec<(End, f64)> {
    if bracket.is_range() {
        vec![(End::Low, bracket.low), (End::High, bracket.high)]
    } else {
        vec![(End::Only, bracket.low)]
    }
}

/// Every corner of an occupant, in the order drag factor, launch radius,
/// slide friction (low before high).
pub fn corners(
    drag_factor: &Bracket,
    launch_radius: &Bracket,
    slide_friction: &Bracket,
) -> Vec<Corner> {
    let mut out = Vec::new();
    for (fe, f) in ends(drag_factor) {
        for (re, r) in ends(launch_radius) {
            for (me, m) in ends(slide_friction) {
                out.push(Corner {
                    index: out.len(),
                    drag_factor: f,
                    launch_radius: r,
                    slide_friction: m,
                    ends: [fe, re, me],
                });
            }
        }
    }
    out
}

/// The distinct vehicle parameter sets of a case (one per drag-factor end),
/// low before high: the corners of the vehicle alone.
pub fn vehicle_corners(case: &Case) -> Vec<VehicleCorner> {
    ends(&case.vehicle.drag_factor)
        .into_iter()
        .map(|(_, drag_factor)| VehicleCorner { drag_factor })
        .collect()
}

/// The model of one occupant at one corner: everything the equations need
/// to predict an ejection at any instant.
#[derive(Debug, Clone)]
pub struct CornerModel {
    pub corner: Corner,
    pub motion: SharedMotion,
    pub occupant: OccupantParams,
    pub path: PlanPath,
    /// Gravity g, m/s².
    pub gravity: f64,
}

impl CornerModel {
    /// The model of `occupant` at `corner`.
    pub fn new(case: &Case, occupant: &Occupant, corner: &Corner) -> CornerModel {
        CornerModel {
            corner: *corner,
            motion: motion::for_corner(&case.vehicle, &corner.vehicle(), case.gravity),
            occupant: OccupantParams {
                portal_angle: occupant.portal_angle,
                launch_radius: corner.launch_radius,
                slide_friction: corner.slide_friction,
            },
            path: PlanPath::new(case.vehicle.heading_change, case.vehicle.roll_distance),
            gravity: case.gravity,
        }
    }

    /// The ejection at time `t` (eqs. 1 to 21).
    pub fn eject(&self, t: f64) -> Ejection {
        eject(self.motion.as_ref(), &self.occupant, self.gravity, t)
    }
}
