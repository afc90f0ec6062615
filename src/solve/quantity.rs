//! The reported quantities of a candidate: one list that names each quantity,
//! says what kind of unit it has and how to read it off a candidate.
//!
//! CSV columns, JSON keys, terminal tables, scenario ranges and the report's
//! tables all iterate this list, so a quantity is defined once; [`Quantity`]
//! names each one in code.

use crate::solve::Candidate;
use crate::units::{Kind, UnitSystem};

/// A reported quantity of a candidate, in [`CANDIDATE_FIELDS`] order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Quantity {
    Time,
    Roll,
    ReleaseAngle,
    VehicleX,
    VehicleSpeed,
    RollRate,
    LaunchX,
    LaunchZ,
    LaunchSpeed,
    LaunchAngle,
    MaxHeight,
    TimeInAir,
    Throw,
    LandingX,
    LandingSpeed,
    LandingAngle,
    Slide,
    RestX,
    Heading,
    RestPlanX,
    RestPlanY,
    DirectionError,
}

impl Quantity {
    /// Every quantity, in [`CANDIDATE_FIELDS`] order.
    pub const ALL: [Quantity; 22] = [
        Quantity::Time,
        Quantity::Roll,
        Quantity::ReleaseAngle,
        Quantity::VehicleX,
        Quantity::VehicleSpeed,
        Quantity::RollRate,
        Quantity::LaunchX,
        Quantity::LaunchZ,
        Quantity::LaunchSpeed,
        Quantity::LaunchAngle,
        Quantity::MaxHeight,
        Quantity::TimeInAir,
        Quantity::Throw,
        Quantity::LandingX,
        Quantity::LandingSpeed,
        Quantity::LandingAngle,
        Quantity::Slide,
        Quantity::RestX,
        Quantity::Heading,
        Quantity::RestPlanX,
        Quantity::RestPlanY,
        Quantity::DirectionError,
    ];

    /// Its definition: name, label, unit and how to read it off a candidate.
    pub fn field(self) -> &'static Field {
        &CANDIDATE_FIELDS[self as usize]
    }
}

/// One reported quantity of a candidate.
#[derive(Clone, Copy)]
pub struct Field {
    pub quantity: Quantity,
    /// Column base name, e.g. `throw` (`throw_ft` in CSV).
    pub key: &'static str,
    /// Human label, e.g. `Throw distance`.
    pub label: &'static str,
    /// Typst math symbol for the report, e.g. `d_"throw"`.
    pub symbol: &'static str,
    pub unit: Kind,
    /// Decimals in tables and reports, overriding the unit kind's default.
    pub decimals: Option<usize>,
    /// The SI value of this quantity for a candidate.
    pub get: fn(&Candidate) -> f64,
}

impl Field {
    /// Decimals shown in tables and reports.
    pub fn decimals(&self) -> usize {
        self.decimals.unwrap_or_else(|| self.unit.decimals())
    }
    /// The SI value converted to display units.
    pub fn display(&self, candidate: &Candidate, units: UnitSystem) -> f64 {
        self.unit.display(units, (self.get)(candidate))
    }
}

macro_rules! field {
    ($quantity:ident, $key:literal, $label:literal, $symbol:literal, $unit:ident, $decimals:expr, |$c:ident| $get:expr) => {
        Field {
            quantity: Quantity::$quantity,
            key: $key,
            label: $label,
            symbol: $symbol,
            unit: Kind::$unit,
            decimals: $decimals,
            get: |$c: &Candidate| $get,
        }
    };
}

/// Every quantity of a candidate, in CSV column order.
pub const CANDIDATE_FIELDS: &[Field] = &[
    field!(Time, "time", "Time of ejection", "t", Time, Some(3), |c| c
        .ejection
        .time),
    field!(
        Roll,
        "roll",
        "Roll number at ejection",
        "theta / 360 degree",
        Plain,
        Some(2),
        |c| c.ejection.roll_number()
    ),
    field!(
        ReleaseAngle,
        "release_angle",
        "Release angle",
        "theta + phi",
        Angle,
        None,
        |c| c.ejection.release_angle
    ),
    field!(
        VehicleX,
        "vehicle_x",
        "Vehicle position",
        "x_\"cg\"",
        Length,
        None,
        |c| c.ejection.vehicle_x
    ),
    field!(
        VehicleSpeed,
        "vehicle_speed",
        "Vehicle speed",
        "v_\"cg\"",
        Speed,
        None,
        |c| c.ejection.vehicle_speed
    ),
    field!(
        RollRate,
        "roll_rate",
        "Roll rate",
        "omega",
        RollRate,
        None,
        |c| c.ejection.roll_rate
    ),
    field!(
        LaunchX,
        "launch_x",
        "Launch position x",
        "x_\"launch\"",
        Length,
        Some(1),
        |c| c.ejection.launch_x
    ),
    field!(
        LaunchZ,
        "launch_z",
        "Launch height",
        "z_\"launch\"",
        Length,
        Some(1),
        |c| c.ejection.launch_z
    ),
    field!(
        LaunchSpeed,
        "launch_speed",
        "Launch speed",
        "v_\"launch\"",
        Speed,
        None,
        |c| c.ejection.launch_speed()
    ),
    field!(
        LaunchAngle,
        "launch_angle",
        "Launch angle",
        "alpha_\"launch\"",
        Angle,
        None,
        |c| c.ejection.launch_angle()
    ),
    field!(
        MaxHeight,
        "max_height",
        "Equivalent max height",
        "h_\"max\"",
        Length,
        None,
        |c| c.ejection.max_height
    ),
    field!(
        TimeInAir,
        "time_in_air",
        "Time in air",
        "t_\"air\"",
        Time,
        None,
        |c| c.ejection.time_in_air
    ),
    field!(
        Throw,
        "throw",
        "Throw distance",
        "d_\"throw\"",
        Length,
        None,
        |c| c.ejection.throw
    ),
    field!(
        LandingX,
        "landing_x",
        "Landing position",
        "x_\"land\"",
        Length,
        None,
        |c| c.ejection.landing_x
    ),
    field!(
        LandingSpeed,
        "landing_speed",
        "Landing speed",
        "v_\"land\"",
        Speed,
        None,
        |c| c.ejection.landing_speed()
    ),
    field!(
        LandingAngle,
        "landing_angle",
        "Landing angle",
        "alpha_\"land\"",
        Angle,
        None,
        |c| c.ejection.landing_angle()
    ),
    field!(
        Slide,
        "slide",
        "Slide distance",
        "d_\"slide\"",
        Length,
        None,
        |c| c.ejection.slide
    ),
    field!(
        RestX,
        "rest_x",
        "Rest position",
        "x_\"rest\"",
        Length,
        None,
        |c| c.ejection.rest_x
    ),
    // Plan view (curving path). On a straight path the heading and direction
    // error are 0 and the plan rest position is (rest_x, 0).
    field!(
        Heading,
        "heading",
        "Heading at ejection",
        "psi",
        Angle,
        Some(1),
        |c| c.heading
    ),
    field!(
        RestPlanX,
        "rest_plan_x",
        "Predicted rest, plan x",
        "x_\"rest\"",
        Length,
        Some(1),
        |c| c.rest_plan.0
    ),
    field!(
        RestPlanY,
        "rest_plan_y",
        "Predicted rest, plan y",
        "y_\"rest\"",
        Length,
        Some(1),
        |c| c.rest_plan.1
    ),
    field!(
        DirectionError,
        "direction_error",
        "Direction to rest off heading",
        "Delta psi",
        Angle,
        Some(1),
        |c| c.direction_error
    ),
];

/// The field called `key`.
pub fn field(key: &str) -> Option<&'static Field> {
    CANDIDATE_FIELDS.iter().find(|f| f.key == key)
}

/// The quantities of the paper's summary of findings (bracketed ranges).
pub const SUMMARY: &[Quantity] = &[
    Quantity::Roll,
    Quantity::ReleaseAngle,
    Quantity::Throw,
    Quantity::MaxHeight,
    Quantity::Slide,
    Quantity::LaunchSpeed,
    Quantity::LandingSpeed,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_quantity_is_its_own_field() {
        for q in Quantity::ALL {
            assert_eq!(q.field().quantity, q);
        }
        assert_eq!(Quantity::ALL.len(), CANDIDATE_FIELDS.len());
        let mut keys: Vec<&str> = CANDIDATE_FIELDS.iter().map(|f| f.key).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), CANDIDATE_FIELDS.len(), "keys are unique");
    }
}
