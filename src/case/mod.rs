//! The case file: from YAML text to validated model inputs.
//!
//! [`parse`] is the only way in. It reads the structure with serde
//! ([`raw`]), then checks every value — units, signs, ranges, duplicates —
//! and converts it to SI ([`crate::units`]). Every mistake is reported with
//! its field path, line and column; nothing is clamped or guessed. The
//! result, [`Case`], holds only values the model can use as they are.
//!
//! This module does no file I/O: callers pass the text and a display name.

mod error;
mod locate;
pub mod raw;
pub mod template;

use std::collections::BTreeSet;
use std::f64::consts::TAU;

pub use error::{CaseError, CaseErrors};
pub use locate::{Position, SourceMap};
pub use raw::{Launch, Side};

use crate::units::{DEGREE, Kind, PAPER_GRAVITY, UnitSystem};
use raw::{Param, Scalar};

/// Nominal ejection portal angle φ for a leading-side occupant loaded by the
/// roof rail (the paper, after eq. 10): 130°.
pub const LEADING_PORTAL_ANGLE_DEG: f64 = 130.0;
/// Nominal ejection portal angle φ for a trailing-side occupant loaded by the
/// lower window opening: 35°.
pub const TRAILING_PORTAL_ANGLE_DEG: f64 = 35.0;
/// Default quarter-turn cutoff (rolls), from the paper's Discussion.
pub const DEFAULT_MIN_ROLL: f64 = 0.25;
/// Default direction tolerance on a curving path (degrees).
pub const DEFAULT_DIRECTION_TOLERANCE_DEG: f64 = 10.0;

/// A parameter's bracket in SI units; a single value has `low == high`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bracket {
    pub low: f64,
    pub high: f64,
}

impl Bracket {
    /// A bracket of one value.
    pub fn single(value: f64) -> Bracket {
        Bracket {
            low: value,
            high: value,
        }
    }

    /// The distinct ends: one for a single value, two for a range. These are
    /// the values the bracketing corners combine.
    pub fn ends(&self) -> Vec<f64> {
        if self.low == self.high {
            vec![self.low]
        } else {
            vec![self.low, self.high]
        }
    }

    /// True for a `[low, high]` range with distinct ends.
    pub fn is_range(&self) -> bool {
        self.low != self.high
    }
}

/// A validated case: reconstruction inputs, evidence and occupants, all in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub title: String,
    pub analyst: Option<String>,
    /// The case date as written (`YYYY-MM-DD`); also the PDF creation date.
    pub date: Option<CaseDate>,
    /// Display units of outputs.
    pub units: UnitSystem,
    /// Acceleration of gravity, m/s².
    pub gravity: f64,
    pub vehicle: Vehicle,
    pub evidence: Evidence,
    pub occupants: Vec<Occupant>,
}

/// A calendar date from the case file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CaseDate {
    pub year: i32,
    pub month: u32,
    pub day: u32,
}

impl CaseDate {
    /// Seconds since 1970-01-01T00:00:00Z at midnight UTC of this date
    /// (Howard Hinnant's days-from-civil algorithm).
    pub fn unix_timestamp(&self) -> i64 {
        let y = i64::from(self.year) - i64::from(self.month <= 2);
        let era = y.div_euclid(400);
        let yoe = y - era * 400;
        let m = i64::from(self.month);
        let doy = (153 * (if m > 2 { m - 3 } else { m + 9 }) + 2) / 5 + i64::from(self.day) - 1;
        let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
        (era * 146_097 + doe - 719_468) * 86_400
    }

    /// The UTC calendar date of the instant `timestamp` (Unix seconds), the
    /// inverse of [`CaseDate::unix_timestamp`] (Hinnant's civil-from-days).
    /// `None` if the year does not fit an `i32`.
    pub fn from_unix(timestamp: i64) -> Option<CaseDate> {
        let z = timestamp.div_euclid(86_400) + 719_468;
        let era = z.div_euclid(146_097);
        let doe = z.rem_euclid(146_097); // day of era, [0, 146096]
        let yoe = (doe - doe / 1_460 + doe / 36_524 - doe / 146_096) / 365; // [0, 399]
        let doy = doe - (365 * yoe + yoe / 4 - yoe / 100); // [0, 365]
        let mp = (5 * doy + 2) / 153; // March-based month, [0, 11]
        let day = doy - (153 * mp + 2) / 5 + 1; // [1, 31]
        let month = if mp < 10 { mp + 3 } else { mp - 9 }; // [1, 12]
        let year = yoe.checked_add(era.checked_mul(400)?)? + i64::from(month <= 2);
        Some(CaseDate {
            year: i32::try_from(year).ok()?,
            month: u32::try_from(month).ok()?,
            day: u32::try_from(day).ok()?,
        })
    }
}

impl std::fmt::Display for CaseDate {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:04}-{:02}-{:02}", self.year, self.month, self.day)
    }
}

/// The generalized vehicle dynamics inputs (eqs. 1 to 7).
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Roll distance d_roll, m.
    pub roll_distance: f64,
    /// Total roll angle θ_roll, rad.
    pub total_roll: f64,
    /// Vehicle drag factor f_d (dimensionless), as a bracket.
    pub drag_factor: Bracket,
    /// Heading change over the roll distance, rad (positive: turning left).
    pub heading_change: f64,
}

/// Evidence that narrows the candidates (the paper's Discussion).
#[derive(Debug, Clone, PartialEq)]
pub struct Evidence {
    /// Quarter-turn cutoff in rolls; 0 disables it.
    pub min_roll: f64,
    pub glazing: Vec<Glazing>,
    pub obstacles: Vec<Obstacle>,
    pub forward_release_only: bool,
    /// Largest allowed angle between heading and rest direction, rad.
    pub direction_tolerance: f64,
}

impl Default for Evidence {
    fn default() -> Self {
        Evidence {
            min_roll: DEFAULT_MIN_ROLL,
            glazing: Vec::new(),
            obstacles: Vec::new(),
            forward_release_only: false,
            direction_tolerance: DEFAULT_DIRECTION_TOLERANCE_DEG * DEGREE,
        }
    }
}

/// When a portal's glazing stopped holding an occupant in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OpenedAt {
    /// Open from the start (window down, or no glazing).
    Open,
    /// At this roll number (revolutions).
    Roll(f64),
    /// At this time after roll initiation, s.
    Time(f64),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Glazing {
    pub portal: String,
    pub opened_at: OpenedAt,
}

/// An obstacle spanning `[from, to]` along the x axis up to `height`, all m.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    pub name: String,
    pub from: f64,
    pub to: f64,
    pub height: f64,
}

/// Where an occupant came to rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RestPosition {
    /// Distance along the vehicle's path from the roll initiation point, m.
    Along(f64),
    /// Plan position (x along the initial heading, y to its left), m.
    Plan { x: f64, y: f64 },
}

/// Observed values of a validation case (the paper's Table 2).
#[derive(Debug, Clone, PartialEq)]
pub struct Observed {
    /// Roll number at ejection (revolutions).
    pub roll: f64,
    pub launch: Launch,
    /// Throw distance, m.
    pub throw: Option<f64>,
    /// Equivalent maximum height, m.
    pub max_height: Option<f64>,
    /// Predicted ranges published elsewhere, to compare with.
    pub published: Option<Published>,
}

/// Predicted ranges published elsewhere (the paper's Table 3 for the
/// validation case): throw and max height in m, roll in revolutions.
#[derive(Debug, Clone, PartialEq)]
pub struct Published {
    pub throw: Option<Bracket>,
    pub max_height: Option<Bracket>,
    pub roll: Option<Bracket>,
    /// Where the values come from, e.g. "Funk, Table 3".
    pub source: Option<String>,
}

/// A quantity an injury or scene constraint may bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ConstrainedQuantity {
    MaxHeight,
    LandingSpeed,
    Slide,
    Throw,
    Roll,
    TimeInAir,
}

impl ConstrainedQuantity {
    const ALL: [(&'static str, ConstrainedQuantity); 6] = [
        ("max_height", ConstrainedQuantity::MaxHeight),
        ("landing_speed", ConstrainedQuantity::LandingSpeed),
        ("slide", ConstrainedQuantity::Slide),
        ("throw", ConstrainedQuantity::Throw),
        ("roll", ConstrainedQuantity::Roll),
        ("time_in_air", ConstrainedQuantity::TimeInAir),
    ];

    /// The name used in the case file.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, q)| *q == self)
            .map_or("?", |(name, _)| name)
    }

    /// The kind of its bounds.
    pub fn kind(self) -> Kind {
        match self {
            ConstrainedQuantity::MaxHeight
            | ConstrainedQuantity::Slide
            | ConstrainedQuantity::Throw => Kind::Length,
            ConstrainedQuantity::LandingSpeed => Kind::Speed,
            ConstrainedQuantity::TimeInAir => Kind::Time,
            ConstrainedQuantity::Roll => Kind::Rolls,
        }
    }
}

/// A bound on one predicted quantity, in SI, with the investigator's reason.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraint {
    pub quantity: ConstrainedQuantity,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub because: Option<String>,
}

/// One ejected occupant and the model parameters that belong to them.
#[derive(Debug, Clone, PartialEq)]
pub struct Occupant {
    pub id: String,
    pub side: Side,
    /// Ejection portal angle φ, rad.
    pub portal_angle: f64,
    /// The named portal (for glazing evidence), if given.
    pub portal: Option<String>,
    /// Launch radius r, m.
    pub launch_radius: Bracket,
    /// Sliding coefficient of friction μ_slide.
    pub slide_friction: Bracket,
    pub rest_position: RestPosition,
    pub observed: Option<Observed>,
    /// Required launch direction, if the evidence fixes it.
    pub launch: Option<Launch>,
    pub constraints: Vec<Constraint>,
}

/// Reads and validates a case file. `file` is the name used in error messages.
pub fn parse(text: &str, file: &str) -> Result<Case, CaseErrors> {
    let map = SourceMap::new(text);
    let mut checker = Checker {
        map: &map,
        lines: text.lines().collect(),
        errors: Vec::new(),
    };
    let raw: raw::CaseFile = match deserialize(text) {
        Ok(raw) => raw,
        Err(error) => {
            checker.errors.push(error);
            return Err(checker.finish(file));
        }
    };
    let case = checker.case(raw);
    match case {
        Some(case) if checker.errors.is_empty() => Ok(case),
        _ => Err(checker.finish(file)),
    }
}

/// Runs serde over the text, turning its error into a [`CaseError`].
fn deserialize<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, CaseError> {
    let deserializer = serde_yaml_ng::Deserializer::from_str(text);
    serde_path_to_error::deserialize(deserializer).map_err(|error| {
        let path = error.path().to_string();
        let path = if path == "." { String::new() } else { path };
        let inner = error.into_inner();
        let position = inner.location().map(|l| Position {
            line: l.line(),
            column: l.column(),
        });
        let mut message = inner.to_string();
        // serde_yaml_ng appends " at line L column C" and prefixes its own
        // path; both are shown separately, so strip them here.
        if let Some(cut) = message.rfind(" at line ") {
            message.truncate(cut);
        }
        // Its path is the enclosing map's for an unknown field, so try the
        // path and each of its ancestors.
        let mut prefix = path.as_str();
        loop {
            if let Some(rest) = message.strip_prefix(&format!("{prefix}: ")) {
                message = rest.to_string();
                break;
            }
            match prefix.rfind(['.', '[']) {
                Some(cut) => prefix = &prefix[..cut],
                None => break,
            }
        }
        let source_line = position.and_then(|p| text.lines().nth(p.line - 1).map(str::to_string));
        CaseError {
            path,
            position,
            message,
            source_line,
        }
    })
}

/// Reads a value of a known top-level shape from YAML text with the same
/// error reporting as cases (used by calibration files).
pub fn deserialize_document<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, CaseErrors> {
    deserialize(text).map_err(|error| CaseErrors {
        file: file.to_string(),
        errors: vec![error],
    })
}

/// The number of a roll count written with its unit (`0.6 rolls`,
/// `1 roll`), trimmed; `None` without the unit.
fn strip_rolls(text: &str) -> Option<&str> {
    let text = text.trim();
    text.strip_suffix("rolls")
        .or_else(|| text.strip_suffix("roll"))
        .map(str::trim)
}

/// Which values a field accepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sign {
    Positive,
    NonNegative,
    Any,
}

/// Collects value errors with their positions while building a [`Case`].
pub struct Checker<'a> {
    map: &'a SourceMap,
    lines: Vec<&'a str>,
    errors: Vec<CaseError>,
}

impl<'a> Checker<'a> {
    /// A checker for a document's text and source map.
    pub fn new(text: &'a str, map: &'a SourceMap) -> Checker<'a> {
        Checker {
            map,
            lines: text.lines().collect(),
            errors: Vec::new(),
        }
    }

    /// Records an error at `path`.
    pub fn error(&mut self, path: &str, message: impl Into<String>) {
        let position = self.map.locate(path);
        let source_line = position.and_then(|p| self.lines.get(p.line - 1).map(|s| s.to_string()));
        self.errors.push(CaseError {
            path: path.to_string(),
            position,
            message: message.into(),
            source_line,
        });
    }

    /// True when no error has been recorded.
    pub fn is_clean(&self) -> bool {
        self.errors.is_empty()
    }

    /// The recorded errors, sorted by position in the file.
    pub fn finish(mut self, file: &str) -> CaseErrors {
        self.errors.sort_by_key(|e| e.position);
        CaseErrors {
            file: file.to_string(),
            errors: self.errors,
        }
    }

    /// A number of the given kind, converted to SI and checked for sign.
    pub fn value(&mut self, path: &str, scalar: &Scalar, kind: Kind, sign: Sign) -> Option<f64> {
        let value = match (kind, scalar) {
            (Kind::Plain, Scalar::Number(n)) => *n,
            (Kind::Plain, Scalar::Text(text)) => match text.trim().parse::<f64>() {
                Ok(n) => n,
                Err(_) => {
                    self.error(path, format!("expected a plain number, found `{text}`"));
                    return None;
                }
            },
            (Kind::Rolls, Scalar::Number(n)) => *n,
            (Kind::Rolls, Scalar::Text(text)) => {
                let number = strip_rolls(text).unwrap_or(text.trim());
                match number.parse::<f64>() {
                    Ok(n) => n,
                    Err(_) => {
                        self.error(
                            path,
                            format!(
                                "expected a roll number like `0.25` or `0.25 rolls`, found `{text}`"
                            ),
                        );
                        return None;
                    }
                }
            }
            (dim, Scalar::Number(n)) => {
                self.error(
                    path,
                    format!("`{n}` has no unit: expected {}", dim.expected()),
                );
                return None;
            }
            (dim, Scalar::Text(text)) => match dim.parse(text) {
                Ok(v) => v,
                Err(message) => {
                    self.error(path, message);
                    return None;
                }
            },
        };
        if !value.is_finite() {
            self.error(path, format!("expected a finite number, found `{scalar}`"));
            return None;
        }
        let ok = match sign {
            Sign::Positive => value > 0.0,
            Sign::NonNegative => value >= 0.0,
            Sign::Any => true,
        };
        if !ok {
            let want = if sign == Sign::Positive {
                "greater than zero"
            } else {
                "zero or more"
            };
            self.error(path, format!("must be {want}, found `{scalar}`"));
            return None;
        }
        Some(value)
    }

    /// A parameter: one value or a `[low, high]` range with `low <= high`.
    pub fn bracket(
        &mut self,
        path: &str,
        param: &Param,
        kind: Kind,
        sign: Sign,
    ) -> Option<Bracket> {
        match param {
            Param::One(scalar) => self.value(path, scalar, kind, sign).map(Bracket::single),
            Param::List(items) if items.len() == 2 => {
                let low = self.value(&format!("{path}[0]"), &items[0], kind, sign);
                let high = self.value(&format!("{path}[1]"), &items[1], kind, sign);
                let (low, high) = (low?, high?);
                if low > high {
                    self.error(
                        path,
                        format!(
                            "range low end `{}` is greater than its high end `{}`: write `[low, high]`",
                            items[0], items[1]
                        ),
                    );
                    return None;
                }
                Some(Bracket { low, high })
            }
            Param::List(items) => {
                self.error(
                    path,
                    format!(
                        "a range has exactly two values `[low, high]`, found {}",
                        items.len()
                    ),
                );
                None
            }
        }
    }

    fn case(&mut self, raw: raw::CaseFile) -> Option<Case> {
        let title = raw.title.trim().to_string();
        if title.is_empty() {
            self.error("title", "must not be empty");
        }
        let date = raw.date.as_deref().and_then(|d| self.date("date", d));
        let gravity = match &raw.gravity {
            Some(g) => self.value(
                "gravity",
                g,
                Kind::Acceleration,
                Sign::Positive,
            ),
            None => Some(PAPER_GRAVITY),
        };
        let vehicle = self.vehicle(&raw.vehicle);
        let evidence = match &raw.evidence {
            Some(e) => self.evidence(e),
            None => Some(Evidence::default()),
        };
        if raw.occupants.is_empty() {
            self.error("occupants", "list at least one ejected occupant");
        }
        let mut seen = BTreeSet::new();
        let mut occupants = Vec::new();
        for (i, occupant) in raw.occupants.iter().enumerate() {
            let path = format!("occupants[{i}]");
            if let Some(o) = self.occupant(&path, occupant) {
                if !seen.insert(o.id.clone()) {
                    self.error(
                        &format!("{path}.id"),
                        format!("duplicate occupant id `{}`", o.id),
                    );
                }
                occupants.push(o);
            }
        }
        if let Some(raw_evidence) = &raw.evidence {
            self.cross_check_portals(&raw_evidence.glazing, &raw.occupants);
        }
        if let (Some(vehicle), Some(evidence)) = (&vehicle, &evidence) {
            self.cross_check_rolls(vehicle, evidence);
        }
        Some(Case {
            title,
            analyst: raw.analyst.map(|a| a.trim().to_string()),
            date,
            units: raw.units,
            gravity: gravity?,
            vehicle: vehicle?,
            evidence: evidence?,
            occupants,
        })
    }

    fn date(&mut self, path: &str, text: &str) -> Option<CaseDate> {
        let parts: Vec<&str> = text.trim().split('-').collect();
        let parsed = match parts.as_slice() {
            [y, m, d] if y.len() == 4 && m.len() == 2 && d.len() == 2 => {
                match (y.parse::<i32>(), m.parse::<u32>(), d.parse::<u32>()) {
                    (Ok(year), Ok(month), Ok(day)) => Some(CaseDate { year, month, day }),
                    _ => None,
                }
            }
            _ => None,
        };
        let valid = parsed.filter(|d| {
            let leap = (d.year % 4 == 0 && d.year % 100 != 0) || d.year % 400 == 0;
            let days = [
                31,
                if leap { 29 } else { 28 },
                31,
                30,
                31,
                30,
                31,
                31,
                30,
                31,
                30,
                31,
            ];
            (1970..=9999).contains(&d.year)
                && (1..=12).contains(&d.month)
                && d.day >= 1
                && d.day <= days[(d.month - 1) as usize]
        });
        if valid.is_none() {
            self.error(
                path,
                format!(
                    "expected a date like `2007-04-16` (YYYY-MM-DD, 1970 or later), found `{text}`"
                ),
            );
        }
        valid
    }

    fn vehicle(&mut self, raw: &raw::Vehicle) -> Option<Vehicle> {
        let roll_distance = self.value(
            "vehicle.roll_distance",
            &raw.roll_distance,
            Kind::Length,
            Sign::Positive,
        );
        let total_roll = match (&raw.rolls, &raw.roll_angle) {
            (Some(rolls), None) => self
                .value("vehicle.rolls", rolls, Kind::Rolls, Sign::Positive)
                .map(|r| r * TAU),
            (None, Some(angle)) => self.value(
                "vehicle.roll_angle",
                angle,
                Kind::Angle,
                Sign::Positive,
            ),
            (Some(_), Some(_)) => {
                self.error(
                    "vehicle.roll_angle",
                    "give either `rolls` or `roll_angle`, not both",
                );
                None
            }
            (None, None) => {
                self.error(
                    "vehicle",
                    "missing the total roll: give `rolls: 4` (revolutions) or `roll_angle: 1440 deg`",
                );
                None
            }
        };
        let drag_factor = self.bracket(
            "vehicle.drag_factor",
            &raw.drag_factor,
            Kind::Plain,
            Sign::Positive,
        );
        let heading_change = match &raw.heading_change {
            Some(h) => self.value(
                "vehicle.heading_change",
                h,
                Kind::Angle,
                Sign::Any,
            ),
            None => Some(0.0),
        };
        Some(Vehicle {
            roll_distance: roll_distance?,
            total_roll: total_roll?,
            drag_factor: drag_factor?,
            heading_change: heading_change?,
        })
    }

    fn evidence(&mut self, raw: &raw::Evidence) -> Option<Evidence> {
        let min_roll = match &raw.min_roll {
            Some(m) => self.value("evidence.min_roll", m, Kind::Rolls, Sign::NonNegative),
            None => Some(DEFAULT_MIN_ROLL),
        };
        let direction_tolerance = match &raw.direction_tolerance {
            Some(t) => self
                .value(
                    "evidence.direction_tolerance",
                    t,
                    Kind::Angle,
                    Sign::NonNegative,
                )
                .filter(|&t| {
                    let ok = t <= std::f64::consts::PI;
                    if !ok {
                        self.error("evidence.direction_tolerance", "must be at most 180 deg");
                    }
                    ok
                }),
            None => Some(DEFAULT_DIRECTION_TOLERANCE_DEG * DEGREE),
        };
        let mut glazing = Vec::new();
        let mut portals = BTreeSet::new();
        for (i, g) in raw.glazing.iter().enumerate() {
            let path = format!("evidence.glazing[{i}]");
            let portal = g.portal.trim().to_string();
            if portal.is_empty() {
                self.error(
                    &format!("{path}.portal"),
                    "must name a portal, like `right front window`",
                );
                continue;
            }
            if !portals.insert(portal.clone()) {
                self.error(
                    &format!("{path}.portal"),
                    format!("portal `{portal}` is listed twice"),
                );
            }
            if let Some(opened_at) = self.opened_at(&format!("{path}.opened_at"), &g.opened_at) {
                glazing.push(Glazing { portal, opened_at });
            }
        }
        let mut obstacles = Vec::new();
        for (i, o) in raw.obstacles.iter().enumerate() {
            let path = format!("evidence.obstacles[{i}]");
            let length = Kind::Length;
            let from = self.value(&format!("{path}.from"), &o.from, length, Sign::Any);
            let to = self.value(&format!("{path}.to"), &o.to, length, Sign::Any);
            let height = self.value(&format!("{path}.height"), &o.height, length, Sign::Positive);
            if o.name.trim().is_empty() {
                self.error(
                    &format!("{path}.name"),
                    "must name the obstacle, like `utility pole`",
                );
            }
            if let (Some(from), Some(to)) = (from, to)
                && from > to
            {
                self.error(
                    &format!("{path}.to"),
                    format!("`to` ({}) is before `from` ({})", o.to, o.from),
                );
                continue;
            }
            if let (Some(from), Some(to), Some(height)) = (from, to, height) {
                obstacles.push(Obstacle {
                    name: o.name.trim().to_string(),
                    from,
                    to,
                    height,
                });
            }
        }
        Some(Evidence {
            min_roll: min_roll?,
            glazing,
            obstacles,
            forward_release_only: raw.forward_release_only,
            direction_tolerance: direction_tolerance?,
        })
    }

    fn opened_at(&mut self, path: &str, scalar: &Scalar) -> Option<OpenedAt> {
        const EXPECTED: &str =
            "expected `open`, a roll number like `0.6 rolls`, or a time like `0.45 s`";
        let text = match scalar {
            Scalar::Text(t) => t.trim(),
            Scalar::Number(n) => {
                self.error(path, format!("`{n}` has no unit: {EXPECTED}"));
                return None;
            }
        };
        if text == "open" {
            return Some(OpenedAt::Open);
        }
        if let Some(number) = strip_rolls(text) {
            return match number.parse::<f64>() {
                Ok(r) if r.is_finite() && r >= 0.0 => Some(OpenedAt::Roll(r)),
                _ => {
                    self.error(path, format!("`{text}`: {EXPECTED}"));
                    None
                }
            };
        }
        match Kind::Time.parse(text) {
            Ok(t) if t >= 0.0 => Some(OpenedAt::Time(t)),
            Ok(_) => {
                self.error(
                    path,
                    format!("`{text}` is before the rollover began: {EXPECTED}"),
                );
                None
            }
            Err(_) => {
                self.error(path, format!("`{text}`: {EXPECTED}"));
                None
            }
        }
    }

    /// Roll numbers in the evidence beyond the vehicle's total roll would
    /// exclude every candidate (or none): almost certainly a mistake.
    fn cross_check_rolls(&mut self, vehicle: &Vehicle, evidence: &Evidence) {
        let rolls = vehicle.total_roll / TAU;
        let total = crate::format::fixed(rolls, 2);
        if evidence.min_roll > rolls {
            self.error(
                "evidence.min_roll",
                format!(
                    "the quarter-turn cutoff {} is beyond the total roll of {total} rolls: it would exclude every candidate",
                    crate::format::fixed(evidence.min_roll, 2)
                ),
            );
        }
        for (i, g) in evidence.glazing.iter().enumerate() {
            if let OpenedAt::Roll(r) = g.opened_at
                && r > rolls
            {
                self.error(
                    &format!("evidence.glazing[{i}].opened_at"),
                    format!(
                        "opens at {} rolls, after the vehicle stopped rolling ({total} rolls)",
                        crate::format::fixed(r, 2)
                    ),
                );
            }
        }
    }

    /// A portal named in glazing but by no occupant is probably a typo.
    /// Checks the raw entries, so that each error names its own entry even
    /// when an earlier entry was rejected (and left out of the evidence).
    fn cross_check_portals(&mut self, glazing: &[raw::Glazing], occupants: &[raw::Occupant]) {
        let named: BTreeSet<&str> = occupants
            .iter()
            .filter_map(|o| o.portal.as_deref())
            .map(str::trim)
            .collect();
        for (i, g) in glazing.iter().enumerate() {
            let portal = g.portal.trim();
            // An empty portal has been reported already.
            if !portal.is_empty() && !named.contains(portal) {
                let known: Vec<&str> = named.iter().copied().collect();
                let known = if known.is_empty() {
                    "no occupant names a portal (add `portal:` to an occupant)".to_string()
                } else {
                    format!("occupants name: {}", known.join(", "))
                };
                self.error(
                    &format!("evidence.glazing[{i}].portal"),
                    format!("no occupant is ejected through `{portal}`; {known}"),
                );
            }
        }
    }

    fn occupant(&mut self, path: &str, raw: &raw::Occupant) -> Option<Occupant> {
        let id = raw.id.to_string().trim().to_string();
        if id.is_empty() {
            self.error(&format!("{path}.id"), "must not be empty");
        }
        let portal_angle = match &raw.portal_angle {
            Some(a) => self.value(
                &format!("{path}.portal_angle"),
                a,
                Kind::Angle,
                Sign::Any,
            ),
            None => Some(
                match raw.side {
                    Side::Leading => LEADING_PORTAL_ANGLE_DEG,
                    Side::Trailing => TRAILING_PORTAL_ANGLE_DEG,
                } * DEGREE,
            ),
        };
        let launch_radius = self.bracket(
            &format!("{path}.launch_radius"),
            &raw.launch_radius,
            Kind::Length,
            Sign::Positive,
        );
        let slide_friction = self.bracket(
            &format!("{path}.slide_friction"),
            &raw.slide_friction,
            Kind::Plain,
            Sign::Positive,
        );
        let rest_path = format!("{path}.rest_position");
        let length = Kind::Length;
        let rest_position = match &raw.rest_position {
            raw::RestPosition::Along(s) => self
                .value(&rest_path, s, length, Sign::Any)
                .map(RestPosition::Along),
            raw::RestPosition::Plan(p) => {
                let x = self.value(&format!("{rest_path}.x"), &p.x, length, Sign::Any);
                let y = self.value(&format!("{rest_path}.y"), &p.y, length, Sign::Any);
                match (x, y) {
                    (Some(x), Some(y)) => Some(RestPosition::Plan { x, y }),
                    _ => None,
                }
            }
        };
        let observed = match &raw.observed {
            Some(o) => self.observed(&format!("{path}.observed"), o),
            None => Some(None),
        };
        let mut constraints = Vec::new();
        for (i, c) in raw.constraints.iter().enumerate() {
            if let Some(c) = self.constraint(&format!("{path}.constraints[{i}]"), c) {
                constraints.push(c);
            }
        }
        let portal = raw.portal.as_ref().map(|p| p.trim().to_string());
        if portal.as_deref() == Some("") {
            self.error(
                &format!("{path}.portal"),
                "must name a portal, like `right front window`",
            );
        }
        Some(Occupant {
            id,
            side: raw.side,
            portal_angle: portal_angle?,
            portal,
            launch_radius: launch_radius?,
            slide_friction: slide_friction?,
            rest_position: rest_position?,
            observed: observed?,
            launch: raw.launch,
            constraints,
        })
    }

    fn observed(&mut self, path: &str, raw: &raw::Observed) -> Option<Option<Observed>> {
        let length = Kind::Length;
        let roll = self.value(
            &format!("{path}.roll"),
            &raw.roll,
            Kind::Rolls,
            Sign::NonNegative,
        );
        let throw = match &raw.throw {
            Some(t) => Some(self.value(&format!("{path}.throw"), t, length, Sign::Any)?),
            None => None,
        };
        let max_height = match &raw.max_height {
            Some(h) => {
                Some(self.value(&format!("{path}.max_height"), h, length, Sign::NonNegative)?)
            }
            None => None,
        };
        let published = match &raw.published {
            Some(p) => {
                let path = format!("{path}.published");
                let mut range = |key: &str, param: &Option<Param>, kind: Kind| match param {
                    Some(param) => self
                        .bracket(&format!("{path}.{key}"), param, kind, Sign::Any)
                        .map(Some),
                    None => Some(None),
                };
                let throw = range("throw", &p.throw, length);
                let max_height = range("max_height", &p.max_height, length);
                let roll = range("roll", &p.roll, Kind::Rolls);
                Some(Published {
                    throw: throw?,
                    max_height: max_height?,
                    roll: roll?,
                    source: p.source.clone(),
                })
            }
            None => None,
        };
        Some(Some(Observed {
            roll: roll?,
            launch: raw.launch,
            throw,
            max_height,
            published,
        }))
    }

    fn constraint(&mut self, path: &str, raw: &raw::Constraint) -> Option<Constraint> {
        let Some(quantity) = ConstrainedQuantity::ALL
            .iter()
            .find(|(name, _)| *name == raw.quantity.trim())
            .map(|(_, q)| *q)
        else {
            let names: Vec<&str> = ConstrainedQuantity::ALL.iter().map(|(n, _)| *n).collect();
            self.error(
                &format!("{path}.quantity"),
                format!(
                    "unknown quantity `{}`: expected one of {}",
                    raw.quantity,
                    names.join(", ")
                ),
            );
            return None;
        };
        // `roll` is the one dimensionless quantity.
        let kind = quantity.kind();
        let min = raw
            .min
            .as_ref()
            .map(|m| self.value(&format!("{path}.min"), m, kind, Sign::Any));
        let max = raw
            .max
            .as_ref()
            .map(|m| self.value(&format!("{path}.max"), m, kind, Sign::Any));
        if min.is_none() && max.is_none() {
            self.error(
                path,
                format!(
                    "a constraint on `{}` needs `min`, `max` or both",
                    quantity.name()
                ),
            );
            return None;
        }
        let (min, max) = (
            min.unwrap_or(Some(f64::NEG_INFINITY))?,
            max.unwrap_or(Some(f64::INFINITY))?,
        );
        if min > max {
            let shown = |s: &Option<Scalar>| s.as_ref().map(Scalar::to_string).unwrap_or_default();
            self.error(
                &format!("{path}.max"),
                format!(
                    "`max` ({}) is less than `min` ({})",
                    shown(&raw.max),
                    shown(&raw.min)
                ),
            );
            return None;
        }
        Some(Constraint {
            quantity,
            min: min.is_finite().then_some(min),
            max: max.is_finite().then_some(max),
            because: raw
                .because
                .as_ref()
                .map(|b| b.trim().to_string())
                .filter(|b| !b.is_empty()),
        })
    }
}
