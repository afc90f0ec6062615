//! Verdicts: which candidates the evidence excludes, and why.
//!
//! The model alone predicts several ejections per occupant; the paper's
//! Discussion lists how an investigator narrows them down. Each rule here
//! takes a candidate and the case's evidence and either *excludes* it (with a
//! reason naming the rule and the numbers) or *flags* it (kept, with a
//! warning). A candidate may collect several reasons; all are kept. Rules are
//! pure functions; numbers in reasons are formatted in the case's display
//! units by [`crate::format`].

use std::f64::consts::{PI, TAU};

use crate::case::{
    ConstrainedQuantity, Evidence, Glazing, Launch, Obstacle, Occupant, OpenedAt, RestPosition,
};
use crate::format::Formatter;
use crate::model::ejection::Ejection;
use crate::quantity::UnitKind;
use crate::solver::Candidate;
use crate::units::DEGREE;

/// Which rule produced a reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    QuarterTurn,
    Glazing,
    Obstacle,
    ForwardRelease,
    Constraint,
    LaunchDirection,
    Direction,
    RunOver,
}

/// What a reason does to its candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Effect {
    Exclude,
    Flag,
}

/// One reason, as shown to the reader.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Reason {
    pub rule: Rule,
    pub effect: Effect,
    pub text: String,
}

/// A candidate's verdict: kept unless some reason excludes it.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct Verdict {
    pub reasons: Vec<Reason>,
}

impl Verdict {
    /// True unless a reason excludes the candidate.
    pub fn kept(&self) -> bool {
        !self.reasons.iter().any(|r| r.effect == Effect::Exclude)
    }
    /// `kept` or `excluded`.
    pub fn label(&self) -> &'static str {
        if self.kept() { "kept" } else { "excluded" }
    }
    /// All reasons joined with `; `.
    pub fn joined(&self) -> String {
        self.reasons
            .iter()
            .map(|r| match r.effect {
                Effect::Exclude => r.text.clone(),
                Effect::Flag => format!("flag: {}", r.text),
            })
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// Everything the rules need besides the candidate.
pub struct Context<'a> {
    pub evidence: &'a Evidence,
    pub occupant: &'a Occupant,
    /// Glazing of the occupant's portal, if the evidence has it.
    pub glazing: Option<&'a Glazing>,
    /// Roll distance d_roll (the vehicle's final CG position), m.
    pub roll_distance: f64,
    pub gravity: f64,
    pub format: &'a Formatter,
}

/// Applies every rule to a candidate whose launch radius is `launch_radius` (m).
pub fn assess(candidate: &Candidate, launch_radius: f64, ctx: &Context) -> Verdict {
    let e = &candidate.ejection;
    let mut reasons = Vec::new();
    reasons.extend(quarter_turn(e, ctx));
    reasons.extend(glazing(e, ctx));
    for obstacle in &ctx.evidence.obstacles {
        reasons.extend(obstacle_hit(e, obstacle, ctx));
    }
    reasons.extend(forward_release(e, ctx));
    reasons.extend(launch_direction(candidate, ctx));
    for constraint in &ctx.occupant.constraints {
        reasons.extend(constraint_check(candidate, constraint, ctx));
    }
    reasons.extend(direction(candidate, ctx));
    reasons.extend(run_over(e, launch_radius, ctx));
    Verdict { reasons }
}

fn exclude(rule: Rule, text: String) -> Option<Reason> {
    Some(Reason {
        rule,
        effect: Effect::Exclude,
        text,
    })
}

/// Quarter-turn cutoff: an ejection before the vehicle has rolled
/// `min_roll` turns is unrealistic (the paper's Discussion).
pub fn quarter_turn(e: &Ejection, ctx: &Context) -> Option<Reason> {
    let min = ctx.evidence.min_roll;
    let roll = e.roll_number();
    if min > 0.0 && roll < min {
        let (roll, min) = ctx.format.distinct(UnitKind::Plain, roll, min, 2);
        return exclude(
            Rule::QuarterTurn,
            format!("before the quarter-turn cutoff ({roll} < {min} rolls)"),
        );
    }
    None
}

/// Glazing: no ejection through a portal before its glazing opened.
pub fn glazing(e: &Ejection, ctx: &Context) -> Option<Reason> {
    let g = ctx.glazing?;
    let f = ctx.format;
    match g.opened_at {
        OpenedAt::Open => None,
        OpenedAt::Roll(opened) if e.roll_number() < opened => {
            let (roll, opened) = f.distinct(UnitKind::Plain, e.roll_number(), opened, 2);
            exclude(
                Rule::Glazing,
                format!(
                    "before glass break of {} ({roll} < {opened} rolls)",
                    g.portal
                ),
            )
        }
        OpenedAt::Time(opened) if e.time < opened => {
            let (time, opened) = f.distinct(UnitKind::Plain, e.time, opened, 3);
            exclude(
                Rule::Glazing,
                format!("before glass break of {} ({time} < {opened} s)", g.portal),
            )
        }
        _ => None,
    }
}

/// The lowest height of the airborne path over `[from, to]`, if the flight
/// passes over that span. The path z(τ) = z₀ + v_z τ − g τ²/2 is concave, so
/// its minimum over any τ interval is at an end of the interval.
pub fn lowest_height_over(e: &Ejection, from: f64, to: f64, gravity: f64) -> Option<f64> {
    let height = |tau: f64| e.launch_z + e.launch_vz * tau - 0.5 * gravity * tau * tau;
    if e.launch_vx == 0.0 {
        // Straight up and down: over the span for the whole flight, down to the ground.
        return (from <= e.launch_x && e.launch_x <= to).then_some(height(e.time_in_air).max(0.0));
    }
    let tau_at = |x: f64| (x - e.launch_x) / e.launch_vx;
    let (t1, t2) = {
        let (a, b) = (tau_at(from), tau_at(to));
        (a.min(b).max(0.0), a.max(b).min(e.time_in_air))
    };
    (t1 <= t2).then(|| height(t1).min(height(t2)).max(0.0))
}

/// Obstacles: the airborne path may not pass through an obstacle, nor the
/// slide cross one.
pub fn obstacle_hit(e: &Ejection, o: &Obstacle, ctx: &Context) -> Option<Reason> {
    let f = ctx.format;
    if let Some(lowest) = lowest_height_over(e, o.from, o.to, ctx.gravity)
        && lowest <= o.height
    {
        return exclude(
            Rule::Obstacle,
            format!(
                "airborne path meets {} ({} above ground over {}, obstacle {} high)",
                o.name,
                f.length(lowest),
                f.length_range(o.from, o.to),
                f.length(o.height)
            ),
        );
    }
    let (a, b) = (e.landing_x.min(e.rest_x), e.landing_x.max(e.rest_x));
    if a <= o.to && o.from <= b && e.slide != 0.0 {
        return exclude(
            Rule::Obstacle,
            format!(
                "slide from {} to {} crosses {} ({})",
                f.length(e.landing_x),
                f.length(e.rest_x),
                o.name,
                f.length_range(o.from, o.to)
            ),
        );
    }
    None
}

/// Release angle θ + φ reduced to [0°, 360°).
pub fn release_angle_mod_360(e: &Ejection) -> f64 {
    e.release_angle.rem_euclid(TAU)
}

/// Forward release: with `forward_release_only`, the tangential velocity
/// must point forwards, i.e. θ + φ modulo 360° strictly inside (0°, 180°).
pub fn forward_release(e: &Ejection, ctx: &Context) -> Option<Reason> {
    if !ctx.evidence.forward_release_only {
        return None;
    }
    let angle = release_angle_mod_360(e);
    if !(angle > 0.0 && angle < PI) {
        return exclude(
            Rule::ForwardRelease,
            format!(
                "backward release (release angle {} modulo 360, outside 0–180 deg)",
                ctx.format.value(UnitKind::Angle, angle, 0)
            ),
        );
    }
    None
}

/// Launch direction required by the evidence (`launch: up|down`).
pub fn launch_direction(candidate: &Candidate, ctx: &Context) -> Option<Reason> {
    let required = ctx.occupant.launch?;
    let actual = crate::scenario::launch_direction(candidate);
    if actual != required {
        let name = |l: Launch| if l == Launch::Up { "up" } else { "down" };
        return exclude(
            Rule::LaunchDirection,
            format!(
                "launched {}, evidence requires {}",
                name(actual),
                name(required)
            ),
        );
    }
    None
}

/// The value a constraint bounds, SI.
fn constrained_value(candidate: &Candidate, quantity: ConstrainedQuantity) -> f64 {
    let e = &candidate.ejection;
    match quantity {
        ConstrainedQuantity::MaxHeight => e.max_height,
        ConstrainedQuantity::LandingSpeed => e.landing_speed(),
        ConstrainedQuantity::Slide => e.slide.abs(),
        ConstrainedQuantity::Throw => e.throw,
        ConstrainedQuantity::Roll => e.roll_number(),
        ConstrainedQuantity::TimeInAir => e.time_in_air,
    }
}

/// Injury and scene constraints: the quantity must lie within its bounds.
pub fn constraint_check(
    candidate: &Candidate,
    c: &crate::case::Constraint,
    ctx: &Context,
) -> Option<Reason> {
    let value = constrained_value(candidate, c.quantity);
    let kind = crate::quantity::constraint_kind(c.quantity);
    let decimals = if kind == UnitKind::Plain {
        2
    } else {
        kind.decimals().max(1)
    };
    let because = c
        .because
        .as_ref()
        .map(|b| format!(": {b}"))
        .unwrap_or_default();
    if let Some(max) = c.max
        && value > max
    {
        let (value, max) = ctx.format.distinct(kind, value, max, decimals);
        return exclude(
            Rule::Constraint,
            format!("{} {value} > {max} max{because}", c.quantity.name()),
        );
    }
    if let Some(min) = c.min
        && value < min
    {
        let (value, min) = ctx.format.distinct(kind, value, min, decimals);
        return exclude(
            Rule::Constraint,
            format!("{} {value} < {min} min{because}", c.quantity.name()),
        );
    }
    None
}

/// Curving path: the occupant leaves along the heading at ejection, so the
/// documented rest position must lie within the tolerance of that line of
/// travel. An occupant predicted to come to rest behind the CG at ejection
/// (D = x_rest − x_cg < 0, predicted rest P + D u) travels along −u; the
/// solver's `direction_error` is measured from that direction of travel.
pub fn direction(candidate: &Candidate, ctx: &Context) -> Option<Reason> {
    if !matches!(ctx.occupant.rest_position, RestPosition::Plan { .. }) {
        return None;
    }
    let tolerance = ctx.evidence.direction_tolerance;
    let e = &candidate.ejection;
    // The solver measures the error from the direction of travel, which is
    // the reverse heading for an occupant coming to rest behind the CG.
    let backwards = e.rest_x < e.vehicle_x;
    let error = candidate.direction_error;
    if error > tolerance {
        return exclude(
            Rule::Direction,
            format!(
                "rest position lies {} deg off the {}heading at ejection (tolerance {} deg)",
                ctx.format.plain(error / DEGREE, 1),
                if backwards { "reverse " } else { "" },
                ctx.format.plain(tolerance / DEGREE, 1)
            ),
        );
    }
    None
}

/// Run over (flag): a rest position short of the vehicle's final CG position
/// plus the launch radius means the vehicle may have struck the occupant after
/// landing, as happened to 3L and 3R in the test; the slide is then unreliable.
pub fn run_over(e: &Ejection, launch_radius: f64, ctx: &Context) -> Option<Reason> {
    let reach = ctx.roll_distance + launch_radius;
    if e.rest_x < reach {
        return Some(Reason {
            rule: Rule::RunOver,
            effect: Effect::Flag,
            text: format!(
                "may have been run over: rest {} is short of vehicle rest + launch radius ({}), slide unreliable",
                ctx.format.length(e.rest_x),
                ctx.format.length(reach)
            ),
        });
    }
    None
}
