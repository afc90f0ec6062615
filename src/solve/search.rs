//! The root search: every ejection time of one corner whose predicted rest
//! position is the documented one.
//!
//! The residual is `F(t) = D(t) − (R − P(t))·u(t)`: predicted minus
//! documented rest position along the vehicle's heading at ejection (for a
//! straight path, `x_rest(t) − R`). It is searched in the variable
//! `s = √(t / t_end)` ∈ [0, 1] (t_end the motion's end, t_roll for the
//! generalized model), in which the roll angle of eq. 6 is the
//! polynomial `θ = 4 ω_max t_roll (2s³/3 − s⁴/2)`: the √t singularity of the
//! roll rate at t = 0 disappears and F is smooth. The solver
//!
//! 1. samples F at `SAMPLES_PER_ROLL` points per revolution of total roll
//!    (uniform in s; at least ~54 samples per revolution of the release angle
//!    where the roll is fastest), so the cost grows with the number of rolls;
//! 2. refines every sign change with Brent's method;
//! 3. at every sampled local extremum of F that does not cross zero (and at
//!    both ends of the interval), searches the extremum itself by golden
//!    section: when it crosses zero, the two close roots around it (a
//!    near-tangent pair that no sample separates) are refined separately,
//!    and an extremum that touches zero is a tangent (double) root.
//!
//! The test `tests/it/no_missed_roots.rs` checks this against brute-force scans
//! of 200,000 points on randomized cases, including near-tangent ones.

use super::candidate::{Candidate, Flank};
use super::corner::CornerModel;
use crate::case::RestPosition;
use crate::occupant::Ejection;

/// Samples of the residual per revolution of total roll angle.
pub const SAMPLES_PER_ROLL: usize = 96;
/// Convergence tolerance in s = √(t/t_roll) (below 1e-13 s in time for any real rollover).
const S_TOLERANCE: f64 = 1e-14;
/// The largest miss of the documented rest position a root may have, m.
/// Brent's method brackets a sign change to [`S_TOLERANCE`], which puts a
/// true root's residual below 1e-9 m for any plausible case; a sign change
/// across a jump, or arithmetic that has lost its precision, leaves a
/// larger one, and is not a candidate.
pub const REST_TOLERANCE: f64 = 1e-6;

/// The residual of one occupant at one corner, as a function of s.
pub struct Residual<'a> {
    pub model: &'a CornerModel,
    pub target: &'a RestPosition,
}

impl Residual<'_> {
    /// Time at s = √(t / t_end).
    pub fn time(&self, s: f64) -> f64 {
        self.model.motion.duration() * s * s
    }

    /// F at time t: predicted minus documented rest distance along the heading.
    pub fn at_time(&self, t: f64) -> f64 {
        self.of(&self.model.eject(t))
    }

    /// F of an ejection.
    pub fn of(&self, ejection: &Ejection) -> f64 {
        let travelled = ejection.rest_x - ejection.vehicle_x;
        match *self.target {
            RestPosition::Along(x) => ejection.rest_x - x,
            RestPosition::Plan { x, y } => {
                let path = &self.model.path;
                let (px, py) = path.position(ejection.vehicle_x);
                let (ux, uy) = path.direction(ejection.vehicle_x);
                travelled - ((x - px) * ux + (y - py) * uy)
            }
        }
    }

    /// F at s.
    pub fn at(&self, s: f64) -> f64 {
        self.at_time(self.time(s))
    }

    /// Builds the candidate for a root at s.
    pub fn candidate(&self, root: Root) -> Candidate {
        let model = self.model;
        let ejection = model.eject(self.time(root.s));
        let peak_release_angle =
            model.motion.roll_angle(self.time(root.peak_s)) + model.occupant.portal_angle;
        let travelled = ejection.rest_x - ejection.vehicle_x;
        let (px, py) = model.path.position(ejection.vehicle_x);
        let (ux, uy) = model.path.direction(ejection.vehicle_x);
        let heading = model.path.heading(ejection.vehicle_x);
        let (rx, ry) = match *self.target {
            RestPosition::Along(x) => (x, 0.0),
            RestPosition::Plan { x, y } => (x, y),
        };
        let (dx, dy) = (rx - px, ry - py);
        // The occupant travels along +u, or along −u when it comes to rest
        // behind the CG (D < 0): the direction of travel is sign(D)·u.
        let (tx, ty) = if travelled < 0.0 {
            (-ux, -uy)
        } else {
            (ux, uy)
        };
        let direction_error = if dx == 0.0 && dy == 0.0 {
            0.0
        } else {
            // Angle between the direction of travel and R − P, via atan2 of
            // the cross and dot products.
            (tx * dy - ty * dx).atan2(tx * dx + ty * dy).abs()
        };
        Candidate {
            corner: model.corner,
            ejection,
            flank: root.flank,
            peak_release_angle,
            heading,
            rest_plan: (px + travelled * ux, py + travelled * uy),
            direction_error,
        }
    }
}

/// A root of the residual.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// s = √(t / t_roll) at the root.
    pub s: f64,
    /// Which way F crosses zero there.
    pub flank: Flank,
    /// s of the local maximum of F this crossing belongs to: the next one for
    /// a rising crossing, the previous one for a falling crossing (an end of
    /// [0, 1] when there is none), located to the sampling resolution.
    pub peak_s: f64,
}

/// The sampled local maximum a crossing at `s` belongs to (see [`Root::peak_s`]).
fn adjacent_peak(values: &[f64], s: f64, flank: Flank) -> f64 {
    let n = values.len() - 1;
    let at = ((s * n as f64).floor() as usize).min(n);
    let index = match flank {
        Flank::Tangent => return s,
        Flank::Rising => (at + 1..=n)
            .find(|&j| j == n || values[j + 1] < values[j])
            .unwrap_or(n),
        Flank::Falling => (0..=at)
            .rev()
            .find(|&j| j == 0 || values[j - 1] < values[j])
            .unwrap_or(0),
    };
    index as f64 / n as f64
}

/// The residual sampled on the solver's grid, uniform in s ∈ [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// F at s = i / (len − 1), m.
    pub values: Vec<f64>,
}

/// Every root of `residual` in s ∈ [0, 1], sorted by s, and the samples
/// the search was made from.
pub fn find_roots(residual: &Residual, total_roll_revolutions: f64) -> (Vec<Root>, Samples) {
    let n =
        ((total_roll_revolutions * SAMPLES_PER_ROLL as f64).ceil() as usize).max(SAMPLES_PER_ROLL);
    let s_at = |i: usize| i as f64 / n as f64;
    let f = |s: f64| residual.at(s);
    let values: Vec<f64> = (0..=n).map(|i| f(s_at(i))).collect();
    let mut f_mut = f;
    let mut roots: Vec<(f64, Flank)> = Vec::new();

    // Sign changes and exact zeros at samples.
    for i in 0..=n {
        if values[i] == 0.0 {
            let before = if i > 0 { values[i - 1] } else { values[i] };
            let after = if i < n { values[i + 1] } else { values[i] };
            roots.push((s_at(i), slope_sign(before, after)));
        }
        if i < n
            && values[i] != 0.0
            && values[i + 1] != 0.0
            && (values[i] > 0.0) != (values[i + 1] > 0.0)
        {
            let s = super::roots::brent(
                &mut f_mut,
                s_at(i),
                s_at(i + 1),
                values[i],
                values[i + 1],
                S_TOLERANCE,
            );
            roots.push((s, slope_sign(values[i], values[i + 1])));
        }
    }

    // Extrema that may hide a pair of close roots between samples.
    let probe = |lo: usize, hi: usize, sign: f64, roots: &mut Vec<(f64, Flank)>| {
        // Minimise sign·F: towards zero from the side of the samples.
        let mut towards_zero = |s: f64| sign * f(s);
        let (s_ext, g_ext) =
            super::roots::golden_minimum(&mut towards_zero, s_at(lo), s_at(hi), 1e-12);
        let f_ext = sign * g_ext;
        if f_ext == 0.0 {
            roots.push((s_ext, Flank::Tangent));
        } else if (f_ext > 0.0) != (sign > 0.0) {
            let left = super::roots::brent(
                &mut f_mut_clone(residual),
                s_at(lo),
                s_ext,
                values[lo],
                f_ext,
                S_TOLERANCE,
            );
            let right = super::roots::brent(
                &mut f_mut_clone(residual),
                s_ext,
                s_at(hi),
                f_ext,
                values[hi],
                S_TOLERANCE,
            );
            roots.push((left, slope_sign(values[lo], f_ext)));
            roots.push((right, slope_sign(f_ext, values[hi])));
        }
    };
    for i in 1..n {
        let (a, b, c) = (values[i - 1], values[i], values[i + 1]);
        let same_sign = (a > 0.0 && b > 0.0 && c > 0.0) || (a < 0.0 && b < 0.0 && c < 0.0);
        if !same_sign {
            continue;
        }
        let sign = b.signum();
        // A local minimum of |F| among the samples: F turns back towards zero.
        let towards_zero_then_away = sign * (b - a) < 0.0 && sign * (c - b) >= 0.0;
        if towards_zero_then_away {
            probe(i - 1, i + 1, sign, &mut roots);
        }
    }
    // The end intervals: an extremum there has no sample on its outer side.
    for (lo, hi) in [(0, 1), (n - 1, n)] {
        let (a, b) = (values[lo], values[hi]);
        if a != 0.0 && b != 0.0 && (a > 0.0) == (b > 0.0) {
            probe(lo, hi, a.signum(), &mut roots);
        }
    }

    // Only what lands at the documented rest position is a root.
    roots.retain(|&(s, _)| residual.at(s).abs() <= REST_TOLERANCE);
    roots.sort_by(|x, y| x.0.total_cmp(&y.0));
    roots.dedup_by(|later, earlier| (later.0 - earlier.0).abs() <= 4.0 * S_TOLERANCE);
    let roots = roots
        .into_iter()
        .map(|(s, flank)| Root {
            s,
            flank,
            peak_s: adjacent_peak(&values, s, flank),
        })
        .collect();
    (roots, Samples { values })
}

/// A fresh closure over the residual (Brent needs its own `FnMut`).
fn f_mut_clone<'a>(residual: &'a Residual) -> impl FnMut(f64) -> f64 + 'a {
    move |s| residual.at(s)
}

/// The flank between two residual values.
fn slope_sign(before: f64, after: f64) -> Flank {
    if after > before {
        Flank::Rising
    } else if after < before {
        Flank::Falling
    } else {
        Flank::Tangent
    }
}
