//! Calibration: the sliding friction and launch radius that reproduce
//! measured trajectories (the paper's "Model parameter optimization",
//! eqs. 22 to 25 and Table 2).
//!
//! A calibration file lists, for each ejected occupant of a test (or of a
//! crash on video), where and how fast the vehicle was at ejection, the
//! occupant's launch height, time in the air, throw and slide. From these,
//! [`calibrate`] computes per occupant the equivalent maximum height
//! (eq. 22), the launch velocity (eqs. 23, 24), the landing velocity
//! (eqs. 14, 15), the sliding friction (eq. 25) and the launch radius whose
//! tangential speed ω r reproduces the launch velocity relative to the
//! vehicle (eqs. 11, 12), then summarises friction and radius over the
//! occupants not excluded, as the paper did for Table 1.
//!
//! The file follows the case-file rules ([`crate::case`]): every value with
//! its unit, unknown keys rejected, every mistake reported with its field
//! path, line and column. It is told apart from a case by its top-level
//! `calibration:` list in place of `occupants:` ([`is_calibration`]).
//!
//! Values wrong on their own (a non-positive time in air, a launch height
//! below zero, a zero throw) are field errors of [`parse`]. Combinations the
//! equations cannot satisfy (a declared launch direction the launch height
//! and time in air contradict, a slide eq. 25 has no positive root for, a
//! velocity no positive radius fits) are per-occupant [`Diagnostic`]s: that
//! occupant's affected values are left empty, never NaN, and the others are
//! still computed.
//!
//! Everything here is pure: text in, values and strings out; no I/O.

use std::collections::BTreeSet;
use std::f64::consts::TAU;
use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde_json::{Map, Value, json};

use crate::case::raw::Scalar;
use crate::case::{
    CaseErrors, Checker, Kind, LEADING_PORTAL_ANGLE_DEG, Launch, Side, Sign, SourceMap,
    TRAILING_PORTAL_ANGLE_DEG, deserialize_document,
};
use crate::format::{Formatter, fixed};
use crate::model::ejection::{landing_vertical_speed, launch_position};
use crate::output::TOOL;
use crate::quantity::UnitKind;
use crate::units::{DEGREE, Dimension, FOOT, INCH, MPH, PAPER_GRAVITY, UnitSystem};

// ---------------------------------------------------------------------------
// The equations
// ---------------------------------------------------------------------------

/// Eq. 22: the equivalent maximum height of a trajectory that starts at
/// `launch_height` z and reaches the ground after `time_in_air` t,
/// h_max = z + (g/2) (t/2 − z/(g t))². Needs t > 0.
///
/// The bracket is v_z/g for the launch vertical velocity v_z = g t/2 − z/t
/// that makes z + v_z t − g t²/2 = 0 (see [`launch_vertical_velocity_from_flight`]),
/// so h_max = z + v_z²/(2g), eq. 13. It is never below z.
pub fn equivalent_max_height(launch_height: f64, time_in_air: f64, gravity: f64) -> f64 {
    let bracket = time_in_air / 2.0 - launch_height / (gravity * time_in_air);
    launch_height + gravity / 2.0 * bracket * bracket
}

/// Eq. 22 solved for the launch height: the z for which eq. 22 returns
/// `max_height` with `time_in_air`, z = t √(2 g h_max) − g t²/2.
///
/// Eq. 22 is a quadratic in z, (z + g t²/2)² = 2 g t² h_max; its other
/// root, −t √(2 g h_max) − g t²/2, is below ground. The result is negative
/// (no trajectory) when h_max < g t²/8, the height of a trajectory launched
/// from the ground. Used to derive Table 2's launch heights, which the paper
/// does not list.
pub fn launch_height_for(max_height: f64, time_in_air: f64, gravity: f64) -> f64 {
    time_in_air * (2.0 * gravity * max_height).sqrt() - gravity * time_in_air * time_in_air / 2.0
}

/// The launch vertical velocity the flight itself implies: the v_z for which
/// z + v_z t − g t²/2 = 0, that is v_z = g t/2 − z/t. Positive (upward) only
/// when z < g t²/2. Its magnitude equals eq. 24's; its sign is what the
/// declared `launch: up|down` must agree with.
pub fn launch_vertical_velocity_from_flight(
    launch_height: f64,
    time_in_air: f64,
    gravity: f64,
) -> f64 {
    gravity * time_in_air / 2.0 - launch_height / time_in_air
}

/// Eq. 23: the horizontal launch velocity v_x = d_throw / t_air (signed like
/// the throw).
pub fn launch_horizontal_velocity(throw: f64, time_in_air: f64) -> f64 {
    throw / time_in_air
}

/// Eq. 24: the vertical launch velocity v_z = ±√(2 g (h_max − z)), positive
/// for an upward launch and negative for a downward one. `None` when
/// h_max < z (eq. 22 never returns such a height).
pub fn launch_vertical_velocity(
    max_height: f64,
    launch_height: f64,
    launch: Launch,
    gravity: f64,
) -> Option<f64> {
    let rise = max_height - launch_height;
    if rise < 0.0 || rise.is_nan() {
        return None;
    }
    let speed = (2.0 * gravity * rise).sqrt();
    Some(match launch {
        Launch::Up => speed,
        Launch::Down => -speed,
    })
}

/// Why eq. 25 gives no friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionError {
    /// The occupant lands with no horizontal speed (zero throw), so no
    /// friction explains a slide, and a zero slide fits any friction.
    NoHorizontalSpeed,
    /// g d (2 v_x v_z + g d) < 0: the slide is against the landing motion and
    /// shorter than 2 v_x v_z / g.
    NoRealRoot { discriminant: f64 },
    /// Both roots are negative: the slide is against the landing motion.
    NotPositive,
}

impl fmt::Display for FrictionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FrictionError::NoHorizontalSpeed => {
                f.write_str("eq. 25 has no solution: the occupant lands with no horizontal speed")
            }
            FrictionError::NoRealRoot { .. } => f.write_str(
                "eq. 25 has no real root (its discriminant g d (2 v_x v_z + g d) is negative)",
            ),
            FrictionError::NotPositive => f.write_str("eq. 25 has no positive root"),
        }
    }
}

/// Eq. 25: the sliding friction μ for which eq. 20 slides the occupant
/// `slide` d after landing with `landing_vx` v_x (eq. 15) and downward
/// `landing_vz` v_z (eq. 14):
///
/// μ = [v_x v_z + g d − √(g d (2 v_x v_z + g d))] / v_z².
///
/// *Root choice.* Eq. 20, d = (v_x − μ v_z)²/(2 μ g), is the quadratic
/// v_z² μ² − 2 (v_x v_z + g d) μ + v_x² = 0. Its roots multiply to
/// (v_x/v_z)², so they straddle v_x/v_z. The larger ("+") root has
/// μ v_z > v_x: the landing loss of eq. 19 would exceed the horizontal
/// speed, leaving a negative residual speed v_x − μ v_z whose square eq. 20
/// mistakes for a slide; the model stops such an occupant at the landing
/// point (eq. 19's limit, [`crate::model::ejection::slide_distance`]). Only
/// the smaller ("−") root, eq. 25's, slides the occupant d. It is computed
/// in the algebraically equal form v_x² / [v_x v_z + g d + √(…)] (the
/// product of the roots over the "+" root), which does not cancel when g d
/// dominates. A zero slide gives the double root v_x/v_z: the least
/// friction that stops the occupant at the landing point.
///
/// `landing_vx` and `slide` are signed along x like the throw; the slide
/// must continue the landing motion. Against it, eq. 25 has no real root
/// (short slides) or only negative ones (long slides): an error, never NaN.
pub fn slide_friction(
    landing_vx: f64,
    landing_vz: f64,
    slide: f64,
    gravity: f64,
) -> Result<f64, FrictionError> {
    if landing_vx == 0.0 {
        return Err(FrictionError::NoHorizontalSpeed);
    }
    // Work along the landing motion: speed u ≥ 0, slide s along it.
    let u = landing_vx.abs();
    let s = slide * landing_vx.signum();
    let gd = gravity * s;
    let discriminant = gd * (2.0 * u * landing_vz + gd);
    if discriminant < 0.0 {
        return Err(FrictionError::NoRealRoot { discriminant });
    }
    let larger_root_numerator = u * landing_vz + gd + discriminant.sqrt();
    if larger_root_numerator <= 0.0 || larger_root_numerator.is_nan() {
        return Err(FrictionError::NotPositive);
    }
    let friction = u * u / larger_root_numerator;
    if friction > 0.0 && friction.is_finite() {
        Ok(friction)
    } else {
        Err(FrictionError::NotPositive)
    }
}

/// Eqs. 11 and 12 inverted: the launch radius r whose tangential velocity
/// ω r (sin α, cos α) at the release angle α = θ + φ best reproduces the
/// launch velocity relative to the vehicle, (v_x − v_cg, v_z).
///
/// Two components, one unknown: r is the least-squares solution,
/// r = [(v_x − v_cg) sin α + v_z cos α] / ω, the projection of the relative
/// velocity on the perimeter's direction of motion at α. When the measured
/// relative velocity points exactly along that direction (the release angle
/// [`implied_release_angle`] equals α), both components agree and r is
/// exact; otherwise the part across it, [`velocity_misfit`], is what no
/// radius explains. The result is not positive when the relative velocity
/// points against the perimeter's motion. Needs ω > 0.
pub fn fit_launch_radius(
    relative_vx: f64,
    launch_vz: f64,
    roll_rate: f64,
    release_angle: f64,
) -> f64 {
    (relative_vx * release_angle.sin() + launch_vz * release_angle.cos()) / roll_rate
}

/// The release angle the measured relative velocity implies: from eqs. 11
/// and 12, (v_x − v_cg, v_z) = ω r (sin α, cos α), so α = atan2(v_x − v_cg,
/// v_z), reduced to [0, 2π).
pub fn implied_release_angle(relative_vx: f64, launch_vz: f64) -> f64 {
    reduce_angle(relative_vx.atan2(launch_vz))
}

/// The residual speed of the least-squares fit of [`fit_launch_radius`]: the
/// magnitude of the relative launch velocity across the perimeter's direction
/// of motion at α, |(v_x − v_cg) cos α − v_z sin α|. Zero for an exact fit.
pub fn velocity_misfit(relative_vx: f64, launch_vz: f64, release_angle: f64) -> f64 {
    (relative_vx * release_angle.cos() - launch_vz * release_angle.sin()).abs()
}

/// The rest position the fitted radius implies: launch position x_cg − r
/// cos(θ+φ) (eq. 9), plus the throw (eq. 18), plus the slide (eq. 21).
pub fn rest_position(
    vehicle_x: f64,
    launch_radius: f64,
    release_angle: f64,
    throw: f64,
    slide: f64,
) -> f64 {
    let (launch_x, _) = launch_position(vehicle_x, launch_radius, release_angle);
    launch_x + throw + slide
}

/// An angle reduced to [0, 2π).
pub fn reduce_angle(angle: f64) -> f64 {
    let reduced = angle.rem_euclid(TAU);
    if reduced >= TAU { 0.0 } else { reduced }
}

// ---------------------------------------------------------------------------
// The calibration file
// ---------------------------------------------------------------------------

/// A validated calibration file, all values in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    pub title: String,
    /// Display units of outputs.
    pub units: UnitSystem,
    /// Acceleration of gravity, m/s².
    pub gravity: f64,
    pub occupants: Vec<Measured>,
}

/// The measured trajectory of one ejected occupant.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    pub id: String,
    /// The side, when given (it fixes the nominal portal angle).
    pub side: Option<Side>,
    /// Ejection portal angle φ, rad.
    pub portal_angle: f64,
    /// Vehicle CG position x_cg at ejection, m.
    pub vehicle_x: f64,
    /// Vehicle CG speed v_cg at ejection, m/s.
    pub vehicle_speed: f64,
    /// Roll number at ejection, revolutions (θ = roll · 360°).
    pub roll: f64,
    /// Roll rate ω at ejection, rad/s.
    pub roll_rate: f64,
    /// Occupant CG height z_launch at ejection, m.
    pub launch_height: f64,
    /// Time in the air t_air, s.
    pub time_in_air: f64,
    /// Throw distance d_throw along x, m (negative when thrown backwards).
    pub throw: f64,
    /// Slide distance d_slide along x from landing to rest, m (same sign as the throw).
    pub slide: f64,
    /// The launch direction, which fixes eq. 24's sign.
    pub launch: Launch,
    pub exclusion: Exclusion,
    pub published: Published,
}

impl Measured {
    /// The nominal release angle θ + φ, rad (not reduced).
    pub fn release_angle(&self) -> f64 {
        self.roll * TAU + self.portal_angle
    }
}

/// Why an occupant is left out of the summaries (`exclude_from_summary`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Exclusion {
    /// Reason to leave its friction out of the friction summary.
    pub slide_friction: Option<String>,
    /// Reason to leave its radius out of the launch-radius summary.
    pub launch_radius: Option<String>,
}

/// Values published for an occupant (e.g. the paper's Table 2), SI, shown
/// next to the recomputed ones.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Published {
    pub max_height: Option<f64>,
    pub launch_speed: Option<f64>,
    pub launch_angle: Option<f64>,
    pub landing_speed: Option<f64>,
    pub landing_angle: Option<f64>,
    pub slide_friction: Option<f64>,
    pub launch_radius: Option<f64>,
    pub rest_position: Option<f64>,
}

mod raw {
    //! The calibration file's YAML shape, before any value is checked.

    use super::*;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct File {
        pub title: String,
        #[serde(default)]
        pub units: UnitSystem,
        #[serde(default)]
        pub gravity: Option<Scalar>,
        pub calibration: Vec<Entry>,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Entry {
        pub id: Scalar,
        #[serde(default)]
        pub side: Option<Side>,
        #[serde(default)]
        pub portal_angle: Option<Scalar>,
        pub vehicle_x: Scalar,
        pub vehicle_speed: Scalar,
        pub roll: Scalar,
        pub roll_rate: Scalar,
        pub launch_height: Scalar,
        pub time_in_air: Scalar,
        pub throw: Scalar,
        pub slide: Scalar,
        pub launch: Launch,
        #[serde(default)]
        pub exclude_from_summary: Option<Exclusion>,
        #[serde(default)]
        pub published: Option<Published>,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Published {
        #[serde(default)]
        pub max_height: Option<Scalar>,
        #[serde(default)]
        pub launch_speed: Option<Scalar>,
        #[serde(default)]
        pub launch_angle: Option<Scalar>,
        #[serde(default)]
        pub landing_speed: Option<Scalar>,
        #[serde(default)]
        pub landing_angle: Option<Scalar>,
        #[serde(default)]
        pub slide_friction: Option<Scalar>,
        #[serde(default)]
        pub launch_radius: Option<Scalar>,
        #[serde(default)]
        pub rest_position: Option<Scalar>,
    }

    /// `exclude_from_summary`: a reason (every summary) or a map of reasons per quantity.
    #[derive(Debug)]
    pub enum Exclusion {
        All(String),
        Each(ExclusionMap),
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct ExclusionMap {
        #[serde(default)]
        pub slide_friction: Option<String>,
        #[serde(default)]
        pub launch_radius: Option<String>,
    }

    struct ExclusionVisitor;

    impl<'de> Visitor<'de> for ExclusionVisitor {
        type Value = Exclusion;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str(
                "a reason like `rolled over by the vehicle`, or reasons per quantity like \
                 `{slide_friction: rolled over by the vehicle}`",
            )
        }
        fn visit_str<E: de::Error>(self, v: &str) -> Result<Exclusion, E> {
            Ok(Exclusion::All(v.to_string()))
        }
        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Exclusion, A::Error> {
            ExclusionMap::deserialize(de::value::MapAccessDeserializer::new(map))
                .map(Exclusion::Each)
        }
    }

    impl<'de> Deserialize<'de> for Exclusion {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            deserializer.deserialize_any(ExclusionVisitor)
        }
    }
}

/// Which top-level keys a YAML document has: (`calibration`, `occupants`).
fn top_level_keys(text: &str) -> (bool, bool) {
    match serde_yaml_ng::from_str::<serde_yaml_ng::Value>(text) {
        Ok(serde_yaml_ng::Value::Mapping(map)) => (
            map.contains_key("calibration"),
            map.contains_key("occupants"),
        ),
        _ => (false, false),
    }
}

/// True when `text` is a calibration file: a YAML mapping with a top-level
/// `calibration` key and no `occupants` key. `solve` and `check` use it to
/// point such a file to `ejreport calibrate`.
pub fn is_calibration(text: &str) -> bool {
    top_level_keys(text) == (true, false)
}

/// The message `solve` and `check` give for a calibration file called
/// `file` (`build` makes a calibration report of it instead).
pub fn not_a_case(file: &str) -> String {
    format!(
        "{file}: this is a calibration file (it lists `calibration:`, not `occupants:`); use \
         `ejreport calibrate {file}`"
    )
}

/// Reads and validates a calibration file. `file` is the name used in error
/// messages. Errors name the field path, line and column, as for cases.
pub fn parse(text: &str, file: &str) -> Result<Calibration, CaseErrors> {
    let map = SourceMap::new(text);
    let mut checker = Checker::new(text, &map);
    if top_level_keys(text) == (false, true) {
        checker.error(
            "occupants",
            "this is a case file (it lists `occupants:`, not `calibration:`); use `ejreport \
             solve` or `ejreport check`",
        );
        return Err(checker.finish(file));
    }
    let raw: raw::File = deserialize_document(text, file)?;
    let calibration = read_file(&mut checker, raw);
    match calibration {
        Some(c) if checker.is_clean() => Ok(c),
        _ => Err(checker.finish(file)),
    }
}

fn read_file(checker: &mut Checker, raw: raw::File) -> Option<Calibration> {
    let title = raw.title.trim().to_string();
    if title.is_empty() {
        checker.error("title", "must not be empty");
    }
    let gravity = match &raw.gravity {
        Some(g) => checker.value(
            "gravity",
            g,
            Kind::Of(Dimension::Acceleration),
            Sign::Positive,
        ),
        None => Some(PAPER_GRAVITY),
    };
    if raw.calibration.is_empty() {
        checker.error(
            "calibration",
            "list at least one occupant with a measured trajectory",
        );
    }
    let mut seen = BTreeSet::new();
    let mut occupants = Vec::new();
    for (i, entry) in raw.calibration.iter().enumerate() {
        let path = format!("calibration[{i}]");
        if let Some(m) = read_entry(checker, &path, entry) {
            if !seen.insert(m.id.clone()) {
                checker.error(
                    &format!("{path}.id"),
                    format!("duplicate occupant id `{}`", m.id),
                );
            }
            occupants.push(m);
        }
    }
    Some(Calibration {
        title,
        units: raw.units,
        gravity: gravity?,
        occupants,
    })
}

fn read_entry(checker: &mut Checker, path: &str, raw: &raw::Entry) -> Option<Measured> {
    let at = |field: &str| format!("{path}.{field}");
    let length = Kind::Of(Dimension::Length);
    let id = raw.id.to_string().trim().to_string();
    if id.is_empty() {
        checker.error(&at("id"), "must not be empty");
    }
    let portal_angle = match (&raw.portal_angle, raw.side) {
        (Some(a), _) => checker.value(
            &at("portal_angle"),
            a,
            Kind::Of(Dimension::Angle),
            Sign::Any,
        ),
        (None, Some(Side::Leading)) => Some(LEADING_PORTAL_ANGLE_DEG * DEGREE),
        (None, Some(Side::Trailing)) => Some(TRAILING_PORTAL_ANGLE_DEG * DEGREE),
        (None, None) => {
            checker.error(
                path,
                "missing the portal: give `side: leading` (portal angle 130 deg), `side: \
                 trailing` (35 deg) or `portal_angle: 130 deg`",
            );
            None
        }
    };
    let vehicle_x = checker.value(&at("vehicle_x"), &raw.vehicle_x, length, Sign::Any);
    let vehicle_speed = checker.value(
        &at("vehicle_speed"),
        &raw.vehicle_speed,
        Kind::Of(Dimension::Speed),
        Sign::NonNegative,
    );
    let roll = checker.value(&at("roll"), &raw.roll, Kind::Rolls, Sign::NonNegative);
    let roll_rate = checker.value(
        &at("roll_rate"),
        &raw.roll_rate,
        Kind::Of(Dimension::AngularRate),
        Sign::Positive,
    );
    let launch_height = checker.value(
        &at("launch_height"),
        &raw.launch_height,
        length,
        Sign::NonNegative,
    );
    let time_in_air = checker.value(
        &at("time_in_air"),
        &raw.time_in_air,
        Kind::Of(Dimension::Time),
        Sign::Positive,
    );
    let throw = checker
        .value(&at("throw"), &raw.throw, length, Sign::Any)
        .filter(|&t| {
            if t == 0.0 {
                checker.error(
                    &at("throw"),
                    format!(
                        "must not be zero, found `{}`: an occupant landing with no horizontal \
                         speed fits no friction (eq. 25)",
                        raw.throw
                    ),
                );
            }
            t != 0.0
        });
    let slide = checker.value(&at("slide"), &raw.slide, length, Sign::Any);
    let exclusion = match &raw.exclude_from_summary {
        None => Some(Exclusion::default()),
        Some(e) => read_exclusion(checker, &at("exclude_from_summary"), e),
    };
    let published = match &raw.published {
        None => Some(Published::default()),
        Some(p) => read_published(checker, &at("published"), p),
    };
    Some(Measured {
        id,
        side: raw.side,
        portal_angle: portal_angle?,
        vehicle_x: vehicle_x?,
        vehicle_speed: vehicle_speed?,
        roll: roll?,
        roll_rate: roll_rate?,
        launch_height: launch_height?,
        time_in_air: time_in_air?,
        throw: throw?,
        slide: slide?,
        launch: raw.launch,
        exclusion: exclusion?,
        published: published?,
    })
}

fn read_exclusion(checker: &mut Checker, path: &str, raw: &raw::Exclusion) -> Option<Exclusion> {
    let mut reason = |path: String, text: &Option<String>| -> Option<Option<String>> {
        match text.as_deref().map(str::trim) {
            None => Some(None),
            Some("") => {
                checker.error(
                    &path,
                    "give the reason for leaving this occupant out of the summary",
                );
                None
            }
            Some(t) => Some(Some(t.to_string())),
        }
    };
    match raw {
        raw::Exclusion::All(text) => {
            let why = reason(path.to_string(), &Some(text.clone()))?;
            Some(Exclusion {
                slide_friction: why.clone(),
                launch_radius: why,
            })
        }
        raw::Exclusion::Each(map) => {
            if map.slide_friction.is_none() && map.launch_radius.is_none() {
                checker.error(
                    path,
                    "name `slide_friction`, `launch_radius` or both, each with its reason",
                );
                return None;
            }
            let slide_friction = reason(format!("{path}.slide_friction"), &map.slide_friction);
            let launch_radius = reason(format!("{path}.launch_radius"), &map.launch_radius);
            Some(Exclusion {
                slide_friction: slide_friction?,
                launch_radius: launch_radius?,
            })
        }
    }
}

fn read_published(checker: &mut Checker, path: &str, raw: &raw::Published) -> Option<Published> {
    let mut ok = true;
    let mut get = |field: &str, scalar: &Option<Scalar>, kind: Kind, sign: Sign| {
        let scalar = scalar.as_ref()?;
        let value = checker.value(&format!("{path}.{field}"), scalar, kind, sign);
        ok &= value.is_some();
        value
    };
    let length = Kind::Of(Dimension::Length);
    let speed = Kind::Of(Dimension::Speed);
    let angle = Kind::Of(Dimension::Angle);
    let published = Published {
        max_height: get("max_height", &raw.max_height, length, Sign::NonNegative),
        launch_speed: get("launch_speed", &raw.launch_speed, speed, Sign::NonNegative),
        launch_angle: get("launch_angle", &raw.launch_angle, angle, Sign::Any),
        landing_speed: get(
            "landing_speed",
            &raw.landing_speed,
            speed,
            Sign::NonNegative,
        ),
        landing_angle: get("landing_angle", &raw.landing_angle, angle, Sign::Any),
        slide_friction: get(
            "slide_friction",
            &raw.slide_friction,
            Kind::Plain,
            Sign::Positive,
        ),
        launch_radius: get("launch_radius", &raw.launch_radius, length, Sign::Positive),
        rest_position: get("rest_position", &raw.rest_position, length, Sign::Any),
    };
    ok.then_some(published)
}

// ---------------------------------------------------------------------------
// Calibrating
// ---------------------------------------------------------------------------

/// How serious a per-occupant diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// A caveat; the values are computed.
    Note,
    /// Some values could not be computed and are left empty.
    Error,
}

impl Severity {
    pub fn label(self) -> &'static str {
        match self {
            Severity::Note => "note",
            Severity::Error => "error",
        }
    }
}

/// A per-occupant finding of [`fit`].
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub message: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.severity.label(), self.message)
    }
}

/// What the measurements of one occupant give, in SI. A value the
/// equations cannot give is `None`, with an error [`Diagnostic`] saying why.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub id: String,
    /// Equivalent maximum height h_max, m (eq. 22).
    pub max_height: Option<f64>,
    /// Launch velocity components, m/s (eqs. 23, 24).
    pub launch_vx: Option<f64>,
    pub launch_vz: Option<f64>,
    /// Landing velocity components, m/s (eqs. 15, 14); `landing_vz` is the downward speed.
    pub landing_vx: Option<f64>,
    pub landing_vz: Option<f64>,
    /// Sliding coefficient of friction μ_slide (eq. 25).
    pub slide_friction: Option<f64>,
    /// Launch radius r, m (eqs. 11, 12, least squares).
    pub launch_radius: Option<f64>,
    /// Nominal release angle θ + φ, rad, reduced to [0, 2π).
    pub release_angle: f64,
    /// Release angle the measured relative launch velocity implies, rad, in [0, 2π).
    pub implied_release_angle: Option<f64>,
    /// Relative launch speed no radius explains, m/s ([`velocity_misfit`]).
    pub velocity_misfit: Option<f64>,
    /// Rest position the fitted radius implies, m (eqs. 9, 18, 21).
    pub rest_x: Option<f64>,
    pub diagnostics: Vec<Diagnostic>,
}

impl Fit {
    /// Launch speed, m/s.
    pub fn launch_speed(&self) -> Option<f64> {
        Some(self.launch_vx?.hypot(self.launch_vz?))
    }
    /// Launch angle above the horizontal, rad (negative downward).
    pub fn launch_angle(&self) -> Option<f64> {
        Some(self.launch_vz?.atan2(self.launch_vx?))
    }
    /// Landing speed, m/s.
    pub fn landing_speed(&self) -> Option<f64> {
        Some(self.landing_vx?.hypot(self.landing_vz?))
    }
    /// Landing angle below the horizontal, rad.
    pub fn landing_angle(&self) -> Option<f64> {
        Some(self.landing_vz?.atan2(self.landing_vx?.abs()))
    }
    /// True when some value could not be computed.
    pub fn has_errors(&self) -> bool {
        self.diagnostics
            .iter()
            .any(|d| d.severity == Severity::Error)
    }
    fn error(&mut self, message: String) {
        self.diagnostics.push(Diagnostic {
            severity: Severity::Error,
            message,
        });
    }
    fn note(&mut self, message: String) {
        self.diagnostics.push(Diagnostic {
            severity: Severity::Note,
            message,
        });
    }
}

/// Checks the values [`parse`] guarantees, for measurements built by hand.
fn precondition_errors(m: &Measured, gravity: f64) -> Vec<String> {
    let mut errors = Vec::new();
    let finite = [
        m.portal_angle,
        m.vehicle_x,
        m.vehicle_speed,
        m.roll,
        m.roll_rate,
        m.launch_height,
        m.time_in_air,
        m.throw,
        m.slide,
        gravity,
    ];
    if finite.iter().any(|v| !v.is_finite()) {
        errors.push("every measured value must be a finite number".to_string());
    }
    if m.time_in_air <= 0.0 || m.time_in_air.is_nan() {
        errors.push("time_in_air must be greater than zero".to_string());
    }
    if m.launch_height < 0.0 || m.launch_height.is_nan() {
        errors.push("launch_height must be zero or more".to_string());
    }
    if m.roll_rate <= 0.0 || m.roll_rate.is_nan() {
        errors.push("roll_rate must be greater than zero".to_string());
    }
    if m.throw == 0.0 {
        errors.push("throw must not be zero (eq. 25)".to_string());
    }
    if gravity <= 0.0 || gravity.is_nan() {
        errors.push("gravity must be greater than zero".to_string());
    }
    errors
}

/// Calibrates one occupant: eqs. 22 to 25 and the launch-radius fit.
/// `units` is only used to word diagnostics.
pub fn fit(m: &Measured, gravity: f64, units: UnitSystem) -> Fit {
    let f = Formatter::new(units);
    let g = gravity;
    let mut fit = Fit {
        id: m.id.clone(),
        max_height: None,
        launch_vx: None,
        launch_vz: None,
        landing_vx: None,
        landing_vz: None,
        slide_friction: None,
        launch_radius: None,
        release_angle: reduce_angle(m.release_angle()),
        implied_release_angle: None,
        velocity_misfit: None,
        rest_x: None,
        diagnostics: Vec::new(),
    };
    if !fit.release_angle.is_finite() {
        fit.release_angle = 0.0;
    }
    let problems = precondition_errors(m, g);
    if !problems.is_empty() {
        for p in problems {
            fit.error(format!("cannot calibrate: {p}"));
        }
        return fit;
    }
    let (z, t) = (m.launch_height, m.time_in_air);
    let length = |v: f64| {
        format!(
            "{} {}",
            as_written(UnitKind::Length, units, v),
            units.length()
        )
    };
    let speed = |v: f64| f.value(UnitKind::Speed, v, 1);
    let angle = |v: f64| f.value(UnitKind::Angle, v, 1);

    let h = equivalent_max_height(z, t, g);
    let vx = launch_horizontal_velocity(m.throw, t);
    let landing_vz = landing_vertical_speed(h, g);
    fit.max_height = Some(h);
    fit.launch_vx = Some(vx);
    fit.landing_vx = Some(vx); // eq. 15: no air resistance
    fit.landing_vz = Some(landing_vz);

    match slide_friction(vx, landing_vz, m.slide, g) {
        Ok(mu) => {
            fit.slide_friction = Some(mu);
            if m.slide == 0.0 {
                fit.note(format!(
                    "slide is zero: the landing impact (eq. 19) took all horizontal speed, so \
                     {} (eq. 25's double root v_x/v_z) is the least friction that fits; any \
                     larger one fits too",
                    fixed(mu, 3)
                ));
            }
        }
        Err(e) => fit.error(format!(
            "no slide friction: {e}: slide {} is against the landing motion (throw {}); \
             friction cannot reverse it: check the signs of throw and slide",
            length(m.slide),
            length(m.throw)
        )),
    }

    // Eq. 24's sign must be the one the flight implies (the same magnitude).
    let flight_vz = launch_vertical_velocity_from_flight(z, t, g);
    let sign = match m.launch {
        Launch::Up => 1.0,
        Launch::Down => -1.0,
    };
    let contradicts = flight_vz * sign < -1e-9 * g * t;
    let vz = if contradicts {
        let (implied, threshold) = (
            if flight_vz > 0.0 {
                "upward"
            } else {
                "downward"
            },
            g * t * t / 2.0,
        );
        fit.error(format!(
            "no launch velocity or radius: `launch: {}` contradicts launch_height {} and \
             time_in_air {} s: a trajectory from that height landing after that time starts \
             {implied} (v_z = g t/2 − z/t = {}); it starts upward only if launch_height is \
             below g t²/2 = {}: check launch, launch_height and time_in_air",
            m.launch.name(),
            length(z),
            as_written(UnitKind::Time, units, t),
            speed(flight_vz),
            length(threshold)
        ));
        None
    } else {
        launch_vertical_velocity(h, z, m.launch, g)
    };
    let Some(vz) = vz else {
        return fit;
    };
    fit.launch_vz = Some(vz);

    let alpha = m.release_angle();
    let relative_vx = vx - m.vehicle_speed;
    let implied = implied_release_angle(relative_vx, vz);
    fit.implied_release_angle = Some(implied);
    fit.velocity_misfit = Some(velocity_misfit(relative_vx, vz, alpha));
    let r = fit_launch_radius(relative_vx, vz, m.roll_rate, alpha);
    if r > 0.0 && r.is_finite() {
        fit.launch_radius = Some(r);
        fit.rest_x = Some(rest_position(m.vehicle_x, r, alpha, m.throw, m.slide));
    } else {
        fit.error(format!(
            "no positive launch radius: the launch velocity relative to the vehicle ({} at a \
             release angle of {}) points against the perimeter's motion at the nominal \
             release angle θ+φ = {}: check roll, side or portal_angle, vehicle_speed and launch",
            speed(relative_vx.hypot(vz)),
            angle(implied),
            angle(fit.release_angle)
        ));
    }
    fit
}

/// Mean and extremes of a set of values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    pub count: usize,
    pub mean: f64,
    pub min: f64,
    pub max: f64,
}

impl Stats {
    /// The statistics of `values`, `None` when empty.
    pub fn of(values: &[f64]) -> Option<Stats> {
        if values.is_empty() {
            return None;
        }
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Some(Stats {
            count: values.len(),
            mean: values.iter().sum::<f64>() / values.len() as f64,
            min,
            max,
        })
    }
}

/// The summary of one calibrated parameter over the occupants, for Table 1.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSummary {
    /// Occupants whose recomputed value is summarised.
    pub included: Vec<String>,
    /// Occupants left out, with the reason from the file.
    pub excluded: Vec<(String, String)>,
    /// Occupants with no recomputed value (see their diagnostics).
    pub unavailable: Vec<String>,
    /// Over the included occupants' recomputed values, SI.
    pub recomputed: Option<Stats>,
    /// Over the included occupants' published values, where given, SI.
    pub published: Option<Stats>,
}

/// Friction and launch radius summarised over the occupants not excluded.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub slide_friction: ParameterSummary,
    pub launch_radius: ParameterSummary,
}

/// A calibration file and its results.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibrated {
    pub calibration: Calibration,
    /// One per occupant, in file order.
    pub fits: Vec<Fit>,
    pub summary: Summary,
}

impl Calibrated {
    /// Every error diagnostic as `FILE: ID: message`, in file order: the
    /// values that could not be computed.
    pub fn error_messages(&self, file: &str) -> Vec<String> {
        self.fits
            .iter()
            .flat_map(|f| {
                f.diagnostics
                    .iter()
                    .filter(|d| d.severity == Severity::Error)
                    .map(move |d| format!("{file}: {}: {}", f.id, d.message))
            })
            .collect()
    }

    /// The occupants and fit pairs.
    pub fn pairs(&self) -> impl Iterator<Item = (&Measured, &Fit)> {
        self.calibration.occupants.iter().zip(&self.fits)
    }
    /// The fit of occupant `id`.
    pub fn fit(&self, id: &str) -> Option<&Fit> {
        self.fits.iter().find(|f| f.id == id)
    }
}

fn summarise(
    pairs: &[(&Measured, &Fit)],
    excluded: fn(&Exclusion) -> &Option<String>,
    recomputed: fn(&Fit) -> Option<f64>,
    published: fn(&Published) -> Option<f64>,
) -> ParameterSummary {
    let mut s = ParameterSummary {
        included: Vec::new(),
        excluded: Vec::new(),
        unavailable: Vec::new(),
        recomputed: None,
        published: None,
    };
    let (mut values, mut paper) = (Vec::new(), Vec::new());
    for (m, fit) in pairs {
        if let Some(reason) = excluded(&m.exclusion) {
            s.excluded.push((m.id.clone(), reason.clone()));
        } else if let Some(v) = recomputed(fit) {
            s.included.push(m.id.clone());
            values.push(v);
            paper.extend(published(&m.published));
        } else {
            s.unavailable.push(m.id.clone());
        }
    }
    s.recomputed = Stats::of(&values);
    s.published = Stats::of(&paper);
    s
}

/// Calibrates every occupant and summarises friction and radius.
pub fn calibrate(calibration: &Calibration) -> Calibrated {
    let fits: Vec<Fit> = calibration
        .occupants
        .iter()
        .map(|m| fit(m, calibration.gravity, calibration.units))
        .collect();
    let pairs: Vec<(&Measured, &Fit)> = calibration.occupants.iter().zip(&fits).collect();
    let summary = Summary {
        slide_friction: summarise(
            &pairs,
            |e| &e.slide_friction,
            |f| f.slide_friction,
            |p| p.slide_friction,
        ),
        launch_radius: summarise(
            &pairs,
            |e| &e.launch_radius,
            |f| f.launch_radius,
            |p| p.launch_radius,
        ),
    };
    Calibrated {
        calibration: calibration.clone(),
        fits,
        summary,
    }
}

// ---------------------------------------------------------------------------
// Results and their comparison with published values
// ---------------------------------------------------------------------------

/// One reported result of a calibration.
#[derive(Clone, Copy)]
pub struct ResultField {
    /// Column base name, e.g. `slide_friction` (`launch_radius_in` in CSV).
    pub key: &'static str,
    /// Human label.
    pub label: &'static str,
    /// Short header for the terminal table.
    pub short: &'static str,
    pub unit: UnitKind,
    /// Decimals in the terminal table (CSV and JSON keep full precision).
    pub decimals: usize,
    /// Largest difference from a published value still counted as agreement,
    /// SI (see [`ResultField::agrees`]); `None` when nothing is published.
    pub tolerance: Option<f64>,
    /// The recomputed SI value.
    pub get: fn(&Fit) -> Option<f64>,
    /// The published SI value, for quantities a calibration file may publish.
    pub published: Option<fn(&Published) -> Option<f64>>,
}

impl ResultField {
    /// True when `recomputed` is within the tolerance of `published`. The
    /// tolerances are the paper's own accuracy claim for its fits ("most
    /// errors < 1 ft, 1 mph, and 1 deg") for heights, positions, speeds and
    /// angles, and, for friction and launch radius, issue 6's acceptance
    /// tolerances of 0.03 and 2 in (the rounding of Table 2's inputs, and the
    /// paper's iterative fit of the whole model against our closed form).
    pub fn agrees(&self, published: f64, recomputed: f64) -> bool {
        self.tolerance
            .is_none_or(|t| (recomputed - published).abs() <= t + 1e-12)
    }
}

const FT_1: f64 = FOOT;
const MPH_1: f64 = MPH;
const DEG_1: f64 = DEGREE;

/// Every result of an occupant, in CSV column order.
pub const RESULT_FIELDS: &[ResultField] = &[
    ResultField {
        key: "max_height",
        label: "Equivalent max height",
        short: "h_max",
        unit: UnitKind::Length,
        decimals: 1,
        tolerance: Some(FT_1),
        get: |f| f.max_height,
        published: Some(|p| p.max_height),
    },
    ResultField {
        key: "launch_speed",
        label: "Launch speed",
        short: "v_launch",
        unit: UnitKind::Speed,
        decimals: 1,
        tolerance: Some(MPH_1),
        get: Fit::launch_speed,
        published: Some(|p| p.launch_speed),
    },
    ResultField {
        key: "launch_angle",
        label: "Launch angle",
        short: "α_launch",
        unit: UnitKind::Angle,
        decimals: 1,
        tolerance: Some(DEG_1),
        get: Fit::launch_angle,
        published: Some(|p| p.launch_angle),
    },
    ResultField {
        key: "landing_speed",
        label: "Landing speed",
        short: "v_land",
        unit: UnitKind::Speed,
        decimals: 1,
        tolerance: Some(MPH_1),
        get: Fit::landing_speed,
        published: Some(|p| p.landing_speed),
    },
    ResultField {
        key: "landing_angle",
        label: "Landing angle",
        short: "α_land",
        unit: UnitKind::Angle,
        decimals: 1,
        tolerance: Some(DEG_1),
        get: Fit::landing_angle,
        published: Some(|p| p.landing_angle),
    },
    ResultField {
        key: "slide_friction",
        label: "Sliding coefficient of friction",
        short: "μ_slide",
        unit: UnitKind::Plain,
        decimals: 3,
        tolerance: Some(0.03),
        get: |f| f.slide_friction,
        published: Some(|p| p.slide_friction),
    },
    ResultField {
        key: "launch_radius",
        label: "Launch radius",
        short: "r",
        unit: UnitKind::Radius,
        decimals: 1,
        tolerance: Some(2.0 * INCH),
        get: |f| f.launch_radius,
        published: Some(|p| p.launch_radius),
    },
    ResultField {
        key: "release_angle",
        label: "Nominal release angle θ+φ (mod 360°)",
        short: "θ+φ",
        unit: UnitKind::Angle,
        decimals: 1,
        tolerance: None,
        get: |f| Some(f.release_angle),
        published: None,
    },
    ResultField {
        key: "implied_release_angle",
        label: "Release angle implied by the launch velocity",
        short: "implied",
        unit: UnitKind::Angle,
        decimals: 1,
        tolerance: None,
        get: |f| f.implied_release_angle,
        published: None,
    },
    ResultField {
        key: "velocity_misfit",
        label: "Relative launch speed no radius explains",
        short: "misfit",
        unit: UnitKind::Speed,
        decimals: 1,
        tolerance: None,
        get: |f| f.velocity_misfit,
        published: None,
    },
    ResultField {
        key: "rest_x",
        label: "Rest position",
        short: "x_rest",
        unit: UnitKind::Length,
        decimals: 1,
        tolerance: Some(FT_1),
        get: |f| f.rest_x,
        published: Some(|p| p.rest_position),
    },
];

/// The result field called `key`.
pub fn result_field(key: &str) -> Option<&'static ResultField> {
    RESULT_FIELDS.iter().find(|f| f.key == key)
}

/// A published value next to the recomputed one.
#[derive(Clone, Copy)]
pub struct Comparison {
    pub field: &'static ResultField,
    /// SI.
    pub published: f64,
    /// SI; `None` when it could not be computed.
    pub recomputed: Option<f64>,
}

impl Comparison {
    /// Recomputed minus published, SI.
    pub fn difference(&self) -> Option<f64> {
        self.recomputed.map(|r| r - self.published)
    }
    /// True when within the field's tolerance; `None` without a recomputed value.
    pub fn agrees(&self) -> Option<bool> {
        self.recomputed
            .map(|r| self.field.agrees(self.published, r))
    }
}

/// Every published value of an occupant with its recomputed counterpart.
pub fn comparisons(m: &Measured, fit: &Fit) -> Vec<Comparison> {
    RESULT_FIELDS
        .iter()
        .filter_map(|field| {
            let published = (field.published?)(&m.published)?;
            Some(Comparison {
                field,
                published,
                recomputed: (field.get)(fit),
            })
        })
        .collect()
}

// ---------------------------------------------------------------------------
// Outputs: terminal table, CSV, JSON
// ---------------------------------------------------------------------------

/// One input column: key, unit and the SI value.
type InputColumn = (&'static str, UnitKind, fn(&Measured) -> f64);

const INPUT_COLUMNS: &[InputColumn] = &[
    ("portal_angle", UnitKind::Angle, |m| m.portal_angle),
    ("vehicle_x", UnitKind::Length, |m| m.vehicle_x),
    ("vehicle_speed", UnitKind::Speed, |m| m.vehicle_speed),
    ("roll", UnitKind::Plain, |m| m.roll),
    ("roll_rate", UnitKind::RollRate, |m| m.roll_rate),
    ("launch_z", UnitKind::Length, |m| m.launch_height),
    ("time_in_air", UnitKind::Time, |m| m.time_in_air),
    ("throw", UnitKind::Length, |m| m.throw),
    ("slide", UnitKind::Length, |m| m.slide),
];

/// A published value as written: its display value without trailing zeros.
fn as_written(kind: UnitKind, units: UnitSystem, si: f64) -> String {
    let text = fixed(kind.display(units, si), 3);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

fn exclusion_text(reason: &Option<String>) -> String {
    match reason {
        Some(r) => format!("excluded: {r}"),
        None => "included".to_string(),
    }
}

fn diagnostics_text(fit: &Fit) -> String {
    fit.diagnostics
        .iter()
        .map(Diagnostic::to_string)
        .collect::<Vec<_>>()
        .join("; ")
}

/// The CSV header in the file's display units.
pub fn csv_header(units: UnitSystem) -> Vec<String> {
    let mut header = vec![
        "occupant".to_string(),
        "side".to_string(),
        "launch".to_string(),
    ];
    header.extend(INPUT_COLUMNS.iter().map(|(k, u, _)| u.column(k, units)));
    header.extend(RESULT_FIELDS.iter().map(|f| f.unit.column(f.key, units)));
    header.extend(
        RESULT_FIELDS
            .iter()
            .filter(|f| f.published.is_some())
            .map(|f| format!("published_{}", f.unit.column(f.key, units))),
    );
    header.extend([
        "slide_friction_summary".to_string(),
        "launch_radius_summary".to_string(),
        "diagnostics".to_string(),
    ]);
    header
}

/// One CSV record per occupant, full precision; empty cells for values not
/// computed or not published.
pub fn csv_records(c: &Calibrated) -> Vec<Vec<String>> {
    let units = c.calibration.units;
    let cell = |kind: UnitKind, v: Option<f64>| {
        v.map_or(String::new(), |v| kind.display(units, v).to_string())
    };
    c.pairs()
        .map(|(m, fit)| {
            let mut row = vec![
                m.id.clone(),
                m.side.map_or(String::new(), |s| s.name().to_string()),
                m.launch.name().to_string(),
            ];
            row.extend(
                INPUT_COLUMNS
                    .iter()
                    .map(|(_, u, get)| cell(*u, Some(get(m)))),
            );
            row.extend(RESULT_FIELDS.iter().map(|f| cell(f.unit, (f.get)(fit))));
            row.extend(
                RESULT_FIELDS
                    .iter()
                    .filter_map(|f| f.published.map(|p| cell(f.unit, p(&m.published)))),
            );
            row.push(exclusion_text(&m.exclusion.slide_friction));
            row.push(exclusion_text(&m.exclusion.launch_radius));
            row.push(diagnostics_text(fit));
            row
        })
        .collect()
}

/// The whole CSV document.
pub fn to_csv(c: &Calibrated) -> Result<String, csv::Error> {
    let mut writer = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    writer.write_record(csv_header(c.calibration.units))?;
    for row in csv_records(c) {
        writer.write_record(row)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

fn stats_json(s: &Option<Stats>, kind: UnitKind, units: UnitSystem) -> Value {
    match s {
        None => Value::Null,
        Some(s) => json!({
            "count": s.count,
            "mean": kind.display(units, s.mean),
            "min": kind.display(units, s.min),
            "max": kind.display(units, s.max),
        }),
    }
}

fn summary_json(s: &ParameterSummary, kind: UnitKind, units: UnitSystem) -> Value {
    json!({
        "included": s.included,
        "excluded": s
            .excluded
            .iter()
            .map(|(id, reason)| json!({"id": id, "reason": reason}))
            .collect::<Vec<_>>(),
        "unavailable": s.unavailable,
        "recomputed": stats_json(&s.recomputed, kind, units),
        "published": stats_json(&s.published, kind, units),
    })
}

/// The JSON document: inputs, results, published values, comparisons,
/// diagnostics and the summary, in display units at full precision; `null`
/// for a value not computed.
pub fn to_json(c: &Calibrated) -> String {
    let units = c.calibration.units;
    let number =
        |kind: UnitKind, v: Option<f64>| v.map_or(Value::Null, |v| json!(kind.display(units, v)));
    let occupants: Vec<Value> = c
        .pairs()
        .map(|(m, fit)| {
            let mut inputs = Map::new();
            for (k, u, get) in INPUT_COLUMNS {
                inputs.insert(u.column(k, units), number(*u, Some(get(m))));
            }
            let mut results = Map::new();
            for f in RESULT_FIELDS {
                results.insert(f.unit.column(f.key, units), number(f.unit, (f.get)(fit)));
            }
            let compared: Vec<Value> = comparisons(m, fit)
                .iter()
                .map(|cmp| {
                    let kind = cmp.field.unit;
                    json!({
                        "quantity": kind.column(cmp.field.key, units),
                        "published": kind.display(units, cmp.published),
                        "recomputed": number(kind, cmp.recomputed),
                        "difference": number(kind, cmp.difference()),
                        "tolerance": cmp.field.tolerance.map(|t| kind.display(units, t)),
                        "agrees": cmp.agrees(),
                    })
                })
                .collect();
            json!({
                "id": m.id,
                "side": m.side.map(Side::name),
                "launch": m.launch.name(),
                "inputs": inputs,
                "results": results,
                "comparisons": compared,
                "excluded_from_summary": {
                    "slide_friction": m.exclusion.slide_friction,
                    "launch_radius": m.exclusion.launch_radius,
                },
                "diagnostics": fit
                    .diagnostics
                    .iter()
                    .map(|d| json!({"severity": d.severity.label(), "message": d.message}))
                    .collect::<Vec<_>>(),
            })
        })
        .collect();
    let doc = json!({
        "tool": TOOL,
        "title": c.calibration.title,
        "units": units.name(),
        UnitKind::Acceleration.column("gravity", units):
            UnitKind::Acceleration.display(units, c.calibration.gravity),
        "occupants": occupants,
        "summary": {
            "slide_friction": summary_json(&c.summary.slide_friction, UnitKind::Plain, units),
            UnitKind::Radius.column("launch_radius", units):
                summary_json(&c.summary.launch_radius, UnitKind::Radius, units),
        },
    });
    let mut text = serde_json::to_string_pretty(&doc).unwrap_or_default();
    text.push('\n');
    text
}

/// "mean 0.68, 0.64 – 0.73 (3 occupants)".
fn stats_text(f: &Formatter, s: &Option<Stats>, kind: UnitKind, decimals: usize) -> String {
    match s {
        None => "none".to_string(),
        Some(s) => format!(
            "mean {}, {} ({} occupant{})",
            f.value(kind, s.mean, decimals),
            f.range(kind, s.min, s.max, decimals),
            s.count,
            if s.count == 1 { "" } else { "s" }
        ),
    }
}

/// The readable terminal table: per occupant, each result as `recomputed
/// (published)`, then the differences beyond tolerance, the summary for
/// Table 1 and the diagnostics.
pub fn to_table(c: &Calibrated) -> String {
    let units = c.calibration.units;
    let f = Formatter::new(units);
    let mut out = format!("{}\n", c.calibration.title);
    out.push_str(&format!(
        "calibration of the sliding friction (eq. 25) and launch radius (eqs. 11, 12), g = {}\n",
        f.value(UnitKind::Acceleration, c.calibration.gravity, 1)
    ));
    out.push_str(
        "each cell: recomputed (published); * differs from the published value beyond \
         tolerance; angles θ+φ mod 360°\n\n",
    );
    let shown: Vec<&ResultField> = RESULT_FIELDS.iter().collect();
    let mut header = vec!["occupant".to_string(), "launch".to_string()];
    header.extend(shown.iter().map(|field| match field.unit.unit(units) {
        Some(u) => format!("{} ({u})", field.short),
        None => field.short.to_string(),
    }));
    let mut rows = vec![header];
    let mut differences = Vec::new();
    let mut agreeing = 0;
    for (m, fit) in c.pairs() {
        let compared = comparisons(m, fit);
        let mut row = vec![m.id.clone(), m.launch.name().to_string()];
        for field in &shown {
            let d = f.decimals(field.unit, field.decimals);
            let mut cell =
                (field.get)(fit).map_or("–".to_string(), |v| f.number(field.unit, v, d));
            if let Some(cmp) = compared.iter().find(|cmp| cmp.field.key == field.key) {
                cell.push_str(&format!(
                    " ({})",
                    as_written(field.unit, units, cmp.published)
                ));
                match cmp.agrees() {
                    Some(false) => {
                        cell.push('*');
                        differences.push((m.id.clone(), *cmp));
                    }
                    Some(true) => agreeing += 1,
                    None => {}
                }
            }
            row.push(cell);
        }
        rows.push(row);
    }
    out.push_str(&crate::format::aligned_columns(&rows));

    let total = agreeing + differences.len();
    if total > 0 {
        out.push_str(&format!(
            "\npublished values: {agreeing} of {total} reproduced within tolerance"
        ));
        if differences.is_empty() {
            out.push('\n');
        } else {
            out.push_str("; not reproduced:\n");
        }
        for (id, cmp) in &differences {
            let field = cmp.field;
            let d = f.decimals(field.unit, field.decimals);
            let recomputed = cmp.recomputed.unwrap_or(cmp.published);
            let sign = if recomputed >= cmp.published {
                "+"
            } else {
                "−"
            };
            let unit = field
                .unit
                .unit(units)
                .map_or(String::new(), |u| format!(" {u}"));
            out.push_str(&format!(
                "  {id} {}: published {}{unit}, recomputed {}{unit} (difference {sign}{}{unit}, \
                 tolerance {}{unit})\n",
                field.label.to_lowercase(),
                as_written(field.unit, units, cmp.published),
                f.number(field.unit, recomputed, d),
                f.number(field.unit, (recomputed - cmp.published).abs(), d),
                field
                    .tolerance
                    .map_or("–".to_string(), |t| as_written(field.unit, units, t)),
            ));
        }
    }

    out.push_str("\nsummary for the parameter ranges (Table 1):\n");
    let parameters = [
        (
            "slide friction",
            &c.summary.slide_friction,
            UnitKind::Plain,
            3,
        ),
        (
            "launch radius",
            &c.summary.launch_radius,
            UnitKind::Radius,
            1,
        ),
    ];
    for (name, s, kind, decimals) in parameters {
        let decimals = f.decimals(kind, decimals);
        out.push_str(&format!(
            "  {name}: recomputed {}; published {}\n",
            stats_text(&f, &s.recomputed, kind, decimals),
            stats_text(&f, &s.published, kind, decimals),
        ));
        if !s.included.is_empty() {
            out.push_str(&format!("    over {}\n", s.included.join(", ")));
        }
        for (id, reason) in &s.excluded {
            out.push_str(&format!("    excluded {id}: {reason}\n"));
        }
        if !s.unavailable.is_empty() {
            out.push_str(&format!(
                "    not computed for {} (see the diagnostics)\n",
                s.unavailable.join(", ")
            ));
        }
    }

    let with_diagnostics: Vec<&Fit> = c
        .fits
        .iter()
        .filter(|f| !f.diagnostics.is_empty())
        .collect();
    if !with_diagnostics.is_empty() {
        out.push_str("\ndiagnostics:\n");
        for fit in with_diagnostics {
            for d in &fit.diagnostics {
                out.push_str(&format!("  {}: {d}\n", fit.id));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = PAPER_GRAVITY;

    #[test]
    fn eq_22_and_its_inverse_agree() {
        let (h, t) = (14.0 * FOOT, 1.62);
        let z = launch_height_for(h, t, G);
        assert!((equivalent_max_height(z, t, G) - h).abs() < 1e-12);
        // The flight's v_z squared is eq. 24's.
        let vz = launch_vertical_velocity_from_flight(z, t, G);
        let eq24 = launch_vertical_velocity(h, z, Launch::Up, G).unwrap();
        assert!((vz - eq24).abs() < 1e-9);
        // The trajectory lands after t.
        assert!((z + vz * t - G * t * t / 2.0).abs() < 1e-9);
    }

    #[test]
    fn eq_25_roots() {
        let (vx, vz, d) = (60.0 * FOOT, 30.0 * FOOT, 40.0 * FOOT);
        let mu = slide_friction(vx, vz, d, G).unwrap();
        // The printed form of eq. 25 gives the same root.
        let printed = (vx * vz + G * d - (G * d * (2.0 * vx * vz + G * d)).sqrt()) / (vz * vz);
        assert!((mu - printed).abs() < 1e-12);
        assert!(vx - mu * vz > 0.0);
        // Zero slide: the double root v_x/v_z.
        assert!((slide_friction(vx, vz, 0.0, G).unwrap() - 2.0).abs() < 1e-12);
        // Against the motion: no real root, or no positive one.
        assert!(matches!(
            slide_friction(vx, vz, -FOOT, G),
            Err(FrictionError::NoRealRoot { .. })
        ));
        assert_eq!(
            slide_friction(vx, vz, -200.0 * FOOT, G),
            Err(FrictionError::NotPositive)
        );
        // Backwards throw with a backwards slide is the mirror image.
        assert_eq!(slide_friction(-vx, vz, -d, G), Ok(mu));
        assert_eq!(
            slide_friction(0.0, vz, d, G),
            Err(FrictionError::NoHorizontalSpeed)
        );
    }

    #[test]
    fn radius_fit_is_exact_along_the_tangent() {
        let (omega, r, alpha): (f64, f64, f64) = (8.0, 1.2, 0.7);
        let (rvx, vz) = (omega * r * alpha.sin(), omega * r * alpha.cos());
        assert!((fit_launch_radius(rvx, vz, omega, alpha) - r).abs() < 1e-12);
        assert!((implied_release_angle(rvx, vz) - alpha).abs() < 1e-12);
        assert!(velocity_misfit(rvx, vz, alpha) < 1e-12);
        assert_eq!(reduce_angle(-1e-20), 0.0);
    }
}
