//! Vehicle motion: where the vehicle's CG is and how fast it rolls at every
//! instant of the rollover, for one parameter corner.
//!
//! [`Motion`] is the one interface between the vehicle and everything
//! downstream: the occupant model ([`crate::occupant`]), the solver, the
//! verdicts, the figures and the report context ask a motion for
//! x_cg(t), v_cg(t), θ(t), ω(t) and its end time, and never build a vehicle
//! model of their own. [`for_corner`] is the one constructor: it turns the
//! validated vehicle inputs and one corner's vehicle parameters into a motion.
//! The paper's generalized model (eqs. 1 to 8, [`generalized`]) is its first
//! implementation; motions built from other evidence are added beside it
//! without changing a caller.
//!
//! [`path`] is the plan-view path of the CG (the curving-path rule).
//!
//! Pure: SI values in, SI values out; no I/O, no units, no evidence.

pub mod generalized;
pub mod path;

use std::fmt;
use std::sync::Arc;

use crate::case::Vehicle;

pub use generalized::Generalized;
pub use path::PlanPath;

/// The vehicle's state at one instant, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Time since roll initiation t, s.
    pub time: f64,
    /// CG position along the path x_cg, m.
    pub position: f64,
    /// CG speed v_cg, m/s.
    pub speed: f64,
    /// Roll angle θ, rad.
    pub roll_angle: f64,
    /// Roll rate ω = dθ/dt, rad/s.
    pub roll_rate: f64,
}

/// The vehicle's motion over the ejection window `0 ≤ t ≤ duration()`.
///
/// Implementations must be continuous in t, with `position` and `roll_angle`
/// non-decreasing, and end at rest (`speed(duration()) = 0`).
pub trait Motion: fmt::Debug + Send + Sync {
    /// The end of the motion (the vehicle at rest), s.
    fn duration(&self) -> f64;
    /// CG position x_cg(t) along the path, m.
    fn position(&self, t: f64) -> f64;
    /// CG speed v_cg(t), m/s.
    fn speed(&self, t: f64) -> f64;
    /// Roll angle θ(t), rad, counted from upright.
    fn roll_angle(&self, t: f64) -> f64;
    /// Roll rate ω(t) = dθ/dt, rad/s.
    fn roll_rate(&self, t: f64) -> f64;
    /// The largest roll rate over the motion, rad/s.
    fn peak_roll_rate(&self) -> f64;

    /// Every quantity at `t`.
    fn state(&self, t: f64) -> State {
        State {
            time: t,
            position: self.position(t),
            speed: self.speed(t),
            roll_angle: self.roll_angle(t),
            roll_rate: self.roll_rate(t),
        }
    }
    /// The CG's final position (the roll distance), m.
    fn roll_distance(&self) -> f64 {
        self.position(self.duration())
    }
    /// The total roll angle at rest, rad.
    fn total_roll(&self) -> f64 {
        self.roll_angle(self.duration())
    }
    /// CG speed at the start of the window, m/s.
    fn initial_speed(&self) -> f64 {
        self.speed(0.0)
    }
}

/// A motion shared by every corner that has the same vehicle parameters.
pub type SharedMotion = Arc<dyn Motion>;

/// The vehicle parameters of one corner: one end of each ranged vehicle input.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct VehicleCorner {
    /// Drag factor f_d.
    pub drag_factor: f64,
}

/// The motion of the vehicle at one corner: the one place a vehicle model is
/// built from the case's inputs.
pub fn for_corner(vehicle: &Vehicle, corner: &VehicleCorner, gravity: f64) -> SharedMotion {
    Arc::new(Generalized::new(
        vehicle.roll_distance,
        vehicle.total_roll,
        corner.drag_factor,
        gravity,
    ))
}
