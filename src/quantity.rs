//! The reported quantities of a candidate: one list that names each quantity,
//! says what kind of unit it has and how to read it off a candidate.
//!
//! CSV columns, JSON keys, terminal tables, scenario ranges and the report's
//! tables all iterate this list, so a quantity is defined once.

use crate::solver::Candidate;
use crate::units::{DEG, DEG_PER_S, DisplayUnit, SECOND, UnitSystem};

/// The kind of unit a quantity is shown in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitKind {
    /// Distances and positions (ft or m).
    Length,
    /// Launch radii (in or cm).
    Radius,
    /// Speeds (mph or km/h).
    Speed,
    /// Angles (deg).
    Angle,
    /// Roll rates (deg/s).
    RollRate,
    /// Times (s).
    Time,
    /// Accelerations (ft/s² or m/s²).
    Acceleration,
    /// Dimensionless numbers (roll number, friction, drag factor).
    Plain,
}

impl UnitKind {
    /// The display unit in `units`, or `None` for plain numbers.
    pub fn unit(self, units: UnitSystem) -> Option<DisplayUnit> {
        match self {
            UnitKind::Length => Some(units.length()),
            UnitKind::Radius => Some(units.radius()),
            UnitKind::Speed => Some(units.speed()),
            UnitKind::Angle => Some(DEG),
            UnitKind::RollRate => Some(DEG_PER_S),
            UnitKind::Time => Some(SECOND),
            UnitKind::Acceleration => Some(units.acceleration()),
            UnitKind::Plain => None,
        }
    }

    /// Converts an SI value into the display unit.
    pub fn display(self, units: UnitSystem, si: f64) -> f64 {
        self.unit(units).map_or(si, |u| u.from_si(si))
    }

    /// The column name for a quantity called `key`, e.g. `throw_ft`, `roll`.
    pub fn column(self, key: &str, units: UnitSystem) -> String {
        match self.unit(units) {
            Some(unit) => format!("{key}_{}", unit.column),
            None => key.to_string(),
        }
    }

    /// Decimals shown in tables and reports (CSV and JSON keep full precision).
    pub fn decimals(self) -> usize {
        match self {
            UnitKind::Length
            | UnitKind::Radius
            | UnitKind::Speed
            | UnitKind::Angle
            | UnitKind::RollRate => 0,
            UnitKind::Time | UnitKind::Acceleration | UnitKind::Plain => 2,
        }
    }
}

/// One reported quantity of a candidate.
#[derive(Clone, Copy)]
pub struct Field {
    /// Column base name, e.g. `throw` (`throw_ft` in CSV).
    pub key: &'static str,
    /// Human label, e.g. `Throw distance`.
    pub label: &'static str,
    /// Typst math symbol for the report, e.g. `d_"throw"`.
    pub symbol: &'static str,
    pub unit: UnitKind,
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
    ($key:literal, $label:literal, $symbol:literal, $unit:ident, $decimals:expr, |$c:ident| $get:expr) => {
        Field {
            key: $key,
            label: $label,
            symbol: $symbol,
            unit: UnitKind::$unit,
            decimals: $decimals,
            get: |$c: &Candidate| $get,
        }
    };
}

/// Every quantity of a candidate, in CSV column order.
pub const CANDIDATE_FIELDS: &[Field] = &[
    field!("time", "Time of ejection", "t", Time, Some(3), |c| c
        .ejection
        .time),
    field!(
        "roll",
        "Roll number at ejection",
        "theta / 360 degree",
        Plain,
        Some(2),
        |c| c.ejection.roll_number()
    ),
    field!(
        "release_angle",
        "Release angle",
        "theta + phi",
        Angle,
        None,
        |c| c.ejection.release_angle
    ),
    field!(
        "vehicle_x",
        "Vehicle position",
        "x_\"cg\"",
        Length,
        None,
        |c| c.ejection.vehicle_x
    ),
    field!(
        "vehicle_speed",
        "Vehicle speed",
        "v_\"cg\"",
        Speed,
        None,
        |c| c.ejection.vehicle_speed
    ),
    field!("roll_rate", "Roll rate", "omega", RollRate, None, |c| c
        .ejection
        .roll_rate),
    field!(
        "launch_x",
        "Launch position x",
        "x_\"launch\"",
        Length,
        Some(1),
        |c| c.ejection.launch_x
    ),
    field!(
        "launch_z",
        "Launch height",
        "z_\"launch\"",
        Length,
        Some(1),
        |c| c.ejection.launch_z
    ),
    field!(
        "launch_speed",
        "Launch speed",
        "v_\"launch\"",
        Speed,
        None,
        |c| c.ejection.launch_speed()
    ),
    field!(
        "launch_angle",
        "Launch angle",
        "alpha_\"launch\"",
        Angle,
        None,
        |c| c.ejection.launch_angle()
    ),
    field!(
        "max_height",
        "Equivalent max height",
        "h_\"max\"",
        Length,
        None,
        |c| c.ejection.max_height
    ),
    field!("time_in_air", "Time in air", "t_\"air\"", Time, None, |c| c
        .ejection
        .time_in_air),
    field!(
        "throw",
        "Throw distance",
        "d_\"throw\"",
        Length,
        None,
        |c| c.ejection.throw
    ),
    field!(
        "landing_x",
        "Landing position",
        "x_\"land\"",
        Length,
        None,
        |c| c.ejection.landing_x
    ),
    field!(
        "landing_speed",
        "Landing speed",
        "v_\"land\"",
        Speed,
        None,
        |c| c.ejection.landing_speed()
    ),
    field!(
        "landing_angle",
        "Landing angle",
        "alpha_\"land\"",
        Angle,
        None,
        |c| c.ejection.landing_angle()
    ),
    field!(
        "slide",
        "Slide distance",
        "d_\"slide\"",
        Length,
        None,
        |c| c.ejection.slide
    ),
    field!("rest_x", "Rest position", "x_\"rest\"", Length, None, |c| c
        .ejection
        .rest_x),
    // Plan view (curving path). On a straight path the heading and direction
    // error are 0 and the plan rest position is (rest_x, 0).
    field!(
        "heading",
        "Heading at ejection",
        "psi",
        Angle,
        Some(1),
        |c| c.heading
    ),
    field!(
        "rest_plan_x",
        "Predicted rest, plan x",
        "x_\"rest\"",
        Length,
        Some(1),
        |c| c.rest_plan.0
    ),
    field!(
        "rest_plan_y",
        "Predicted rest, plan y",
        "y_\"rest\"",
        Length,
        Some(1),
        |c| c.rest_plan.1
    ),
    field!(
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

/// The unit kind of a constrained quantity's bounds.
pub fn constraint_kind(quantity: crate::case::ConstrainedQuantity) -> UnitKind {
    match quantity.dimension() {
        Some(crate::units::Dimension::Length) => UnitKind::Length,
        Some(crate::units::Dimension::Speed) => UnitKind::Speed,
        Some(crate::units::Dimension::Time) => UnitKind::Time,
        _ => UnitKind::Plain,
    }
}

/// The quantities of the paper's summary of findings (bracketed ranges).
pub const SUMMARY_KEYS: &[&str] = &[
    "roll",
    "release_angle",
    "throw",
    "max_height",
    "slide",
    "launch_speed",
    "landing_speed",
];
