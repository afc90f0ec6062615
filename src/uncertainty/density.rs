//! The posterior density over the ejection time for one draw of the
//! parameters, and its mass in each scenario.
//!
//! For parameters p, the (unnormalised) posterior density of an ejection at
//! time t is
//!
//! ```text
//! g(t; p) = π(t | p) · N(F(t; p); 0, σ_R) · 1[the evidence keeps t]
//! ```
//!
//! with F the solver's residual (predicted minus documented rest position
//! along the heading at ejection, [`Residual`]), N the normal density, and
//! π the prior: 1/t_roll for `prior: time`, ω(t)/(θ_roll − θ_0) for
//! `prior: roll` (the roll prior of a motion that starts upright is the
//! issue's ω/θ_roll). It has units 1/(m·s), and its integral over t, the
//! *mass*, 1/m. Each t belongs to one scenario: the flank (monotone run of
//! F between its local extrema) it lies on and the revolution of that
//! flank's peak, the rule [`crate::solve::scenario`] applies to roots.
//!
//! # How it is integrated
//! In the solver's variable s = √(t / t_end) (dt = 2 t_end s ds), on the
//! solver's kind of search grid (its knots and ground events, with
//! [`SAMPLES_PER_ROLL`] uniform samples per roll):
//!
//! 1. F is sampled on the grid, and cut into runs at the sampled extrema.
//!    An extremum that may come within [`WINDOW_SD`]·σ_R of zero (its
//!    sampled value, less its largest step to a neighbour, is that close:
//!    a smooth extremum exceeds its sample by at most an eighth of that
//!    step, a kink by the step) is located by Brent's method, so that no t
//!    is put on the wrong flank.
//! 2. A run that crosses zero over flat ground is first tried by Laplace's
//!    method ([`laplace`]): the Illinois method comes within σ_R of the
//!    root, a quartic through five values of F about it (steps of about
//!    δ = σ_R/|F′|) gives the root (kept where |F| ≤ 1 µm, as the solver
//!    keeps its roots, after one Newton step on F itself if needed) and the
//!    expansion's coefficients, and the mass is
//!    the fourth-order series. It is used only when the stencil and the
//!    window r ± 7δ lie inside the run with no knot in them, the series'
//!    terms are small, F at r ± 7δ is the quartic's to within 0.02 σ_R,
//!    and the evidence gives one answer at all eight points; its mass is
//!    then spread over ten nodes at the normal's decile midpoints for the
//!    posterior intervals. On the validation case 90 % of crossing runs
//!    take this path, at 9 evaluations of F each.
//! 3. Every other run (near-tangent, clipped by the run's or the motion's
//!    end, bent, across an evidence edge or a terrain) is integrated: on
//!    a monotone run the window where |F| ≤ 7 σ_R is found by the Illinois
//!    method, its edges to within 0.25 σ_R (beyond 6.75 σ_R lies less than
//!    1.5e-11 of the normal's mass, which is left out); it is cut at its
//!    root (Brent's method to 1e-13 in s, kept as a root only where
//!    |F| ≤ 1 µm, as the solver's) and at the motion's knots (where F's
//!    slope jumps), and each piece integrated by adaptive Gauss–Kronrod
//!    7–15 ([`super::quadrature`]) until |K₁₅ − G₇| ≤ 1e-3 of the piece's
//!    first estimate. |K₁₅ − G₇| is the error of the 7-point rule, far
//!    above the 15-point rule's own (on a half-Gaussian piece 3.7e-5
//!    against 3.4e-10). Every panel also asks the evidence at its 15 nodes
//!    and both ends; where the answer changes between two of them the
//!    switch is bisected and the panel split there, so an exclusion's edge
//!    is integrated exactly.
//!
//! Against the oracle the total masses agree to 5.3e-5 (120 randomized
//! points, both paths).
//!
//! The oracle `tests/oracle/posterior_cases.py` checks the masses against
//! an independent quadrature (`tests/it/uncertainty/oracle.rs`).

use std::collections::BTreeMap;

use super::{laplace, quadrature};
use crate::case::{Prior, RestPosition};
use crate::solve::candidate::Flank;
use crate::solve::scenario::{ScenarioId, revolution};
use crate::solve::search::{Grid, REST_TOLERANCE};
use crate::solve::{CornerModel, Residual, roots};
use crate::verdict::{self, Context, Judged};

/// Grid samples per revolution of total roll over flat ground (a terrain
/// gets the solver's grid, [`super::masses_of`]): a sixth of the solver's,
/// at least ~9 per revolution of the release angle where the roll is
/// fastest. A near-tangent pair of roots that this grid cannot separate is
/// one run's extremum near zero, which step 1 locates. `tests/it/uncertainty`
/// checks, at 780 drawn points of five cases, the same scenarios, kept
/// roots and masses (within 8e-5 of the total) as on the solver's grid.
pub const SAMPLES_PER_ROLL: usize = 16;
/// How many σ_R either side of the documented rest position the density is
/// integrated over.
pub const WINDOW_SD: f64 = 7.0;
/// The largest relative |K₁₅ − G₇| a piece of a window is accepted with.
const RELATIVE_TOLERANCE: f64 = 1e-3;
/// The deepest subdivision of a piece (2⁻³⁰ of it).
const MAX_DEPTH: u32 = 30;
/// Bisection of an evidence switch, and the root's tolerance, in s.
const S_TOLERANCE: f64 = 1e-13;
/// How close to ±7 σ_R a window's edge is placed, in σ_R: the density
/// there is e^−24.5 of its peak, so an edge between 6.75 and 7.25 σ_R
/// changes a mass by less than 1.6e-11 of it.
const EDGE_TOLERANCE_SD: f64 = 0.25;

/// Where Laplace's method checks F against its quartic, in σ_R either side
/// of the root: beyond it F is above 6.9 σ_R, where the density is below
/// 5e-11 of its peak.
const LAPLACE_CHECK_SD: f64 = 7.0;
/// How far F may be from the quartic at ±[`LAPLACE_CHECK_SD`], in σ_R: a
/// fifth-order term that large changes the mass by less than 2e-5 of it.
const LAPLACE_END_TOLERANCE_SD: f64 = 0.02;

/// The posterior density of one occupant at one parameter point.
pub struct Density<'a> {
    model: &'a CornerModel,
    residual: Residual<'a>,
    /// σ_R, m.
    rest_sd: f64,
    evidence: &'a Context<'a>,
    /// t_end, s.
    duration: f64,
    /// The prior's density per unit roll rate for `roll` (1/(θ_roll − θ_0)),
    /// or its constant density 1/t_end for `time`.
    prior_scale: f64,
    prior: Prior,
    /// 1/(σ_R √(2π)), 1/m.
    normal_scale: f64,
}

/// One quadrature node's share of a scenario's mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// s = √(t / t_end).
    pub s: f64,
    /// Roll number at ejection, revolutions.
    pub roll: f64,
    /// Its weight times the density: its share of the mass, 1/m.
    pub mass: f64,
}

/// A scenario's mass in one draw.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioMass {
    pub id: ScenarioId,
    /// ∫ g dt over the scenario's times, 1/m.
    pub mass: f64,
    /// True when the scenario's flank crosses the documented rest position
    /// at a time the evidence keeps (a kept root).
    pub kept_root: bool,
    /// The quadrature nodes, in increasing s (their masses sum to `mass`).
    pub nodes: Vec<Node>,
}

/// A crossing's window integrated by Laplace's method.
struct Smooth {
    root: f64,
    kept_root: bool,
    mass: f64,
    nodes: Vec<Node>,
}

/// The density and what the evidence says, at one s.
#[derive(Debug, Clone, Copy)]
struct Point {
    s: f64,
    /// g(t) dt/ds, 1/m.
    density: f64,
    kept: bool,
    roll: f64,
    /// F, m.
    residual: f64,
    /// The prior density in s, π(t) dt/ds.
    prior: f64,
}

/// Room for a run's points: half a revolution at [`SAMPLES_PER_ROLL`].
const RUN_CAPACITY: usize = SAMPLES_PER_ROLL / 2 + 4;

/// A monotone run of F between sampled (or located) extrema.
struct Run {
    flank: Flank,
    /// (s, F) from its start to its end, increasing s.
    points: Vec<(f64, f64)>,
    /// Grid index of the sampled maximum it belongs to (its end when
    /// rising, its start when falling).
    peak_index: usize,
}

impl Run {
    /// The run of `points` (taken, leaving it empty) from grid index
    /// `start` to `end`: a rising run belongs to the peak at its end, a
    /// falling one to the peak at its start.
    fn closing(points: &mut Vec<(f64, f64)>, rising: bool, start: usize, end: usize) -> Run {
        Run {
            flank: if rising {
                Flank::Rising
            } else {
                Flank::Falling
            },
            // The next run starts with room for a typical run's points.
            points: std::mem::replace(points, Vec::with_capacity(RUN_CAPACITY)),
            peak_index: if rising { end } else { start },
        }
    }
}

impl<'a> Density<'a> {
    /// The density of the model `residual` belongs to, with σ_R = `rest_sd`.
    pub fn new(
        residual: Residual<'a>,
        rest_sd: f64,
        prior: Prior,
        evidence: &'a Context<'a>,
    ) -> Density<'a> {
        let model = residual.model;
        let duration = model.motion.duration();
        let prior_scale = match prior {
            Prior::Time => 1.0 / duration,
            Prior::Roll => 1.0 / (model.motion.total_roll() - model.motion.initial_roll()),
        };
        Density {
            model,
            residual,
            rest_sd,
            evidence,
            duration,
            prior_scale,
            prior,
            normal_scale: 1.0 / (rest_sd * std::f64::consts::TAU.sqrt()),
        }
    }

    fn time(&self, s: f64) -> f64 {
        self.duration * s * s
    }

    fn f(&self, s: f64) -> f64 {
        self.residual.at(s)
    }

    /// The density in s, and the evidence's answer, at `s`.
    fn point(&self, s: f64) -> Point {
        let model = self.model;
        let duration = self.duration;
        let state = model.motion.state(duration * s * s);
        let ejection = model.eject_from(&state);
        let residual = self.residual.of(&ejection);
        let z = residual / self.rest_sd;
        let prior = match self.prior {
            Prior::Time => self.prior_scale,
            Prior::Roll => state.roll_rate * self.prior_scale,
        };
        let normal = (-0.5 * z * z).exp() * self.normal_scale;
        // The direction rule reads the direction error only for a plan rest position.
        let direction_error = match self.evidence.occupant.rest_position {
            RestPosition::Plan { .. } => self.residual.direction_error(&ejection),
            RestPosition::Along(_) => 0.0,
        };
        let judged = Judged {
            ejection: &ejection,
            launch_radius: model.occupant.launch_radius,
            direction_error,
        };
        let prior = prior * 2.0 * duration * s;
        Point {
            s,
            density: prior * normal,
            kept: !verdict::excludes(&judged, self.evidence),
            roll: ejection.roll_number(),
            residual,
            prior,
        }
    }

    /// The mass of every scenario that has any, in the order of their runs
    /// (time), on the search `grid` of this draw's motion.
    pub fn masses(&self, grid: &Grid) -> Vec<ScenarioMass> {
        let band = WINDOW_SD * self.rest_sd;
        let runs = self.runs(grid, band);
        // Crossings counted so far by name: a run's repeat number counts the
        // earlier runs of its name that cross zero, as the solver numbers
        // its roots; a run that does not cross shares the name of the
        // crossings before it.
        let mut crossings: BTreeMap<(i64, Flank), u32> = BTreeMap::new();
        let portal = self.model.occupant.portal_angle;
        let mut out: Vec<ScenarioMass> = Vec::new();
        for run in runs {
            let (first, last) = (run.points[0].1, run.points[run.points.len() - 1].1);
            // A sign change is a root only where F is zero, as the solver
            // requires ([`REST_TOLERANCE`]): not across a step of a terrain.
            let straddles = (first < 0.0) != (last < 0.0) && first != 0.0 && last != 0.0;
            let smooth = if straddles {
                self.smooth_window(&run, grid)
            } else {
                None
            };
            let root = match &smooth {
                Some(w) => Some(w.root),
                None => straddles
                    .then(|| self.root_in(&run))
                    .flatten()
                    .filter(|&r| self.f(r).abs() <= REST_TOLERANCE),
            };
            let crosses = root.is_some();
            let peak_t = self.time(grid.s[run.peak_index]);
            let revolution = revolution(self.model.motion.roll_angle(peak_t) + portal, portal);
            let before = crossings.entry((revolution, run.flank)).or_insert(0);
            let repeat = *before + 1;
            if crosses {
                *before += 1;
            }
            let integrated = match smooth {
                Some(w) => Some((w.mass, w.kept_root, w.nodes)),
                None => self.integrate_run(&run, root, grid, band),
            };
            let Some((mass, kept_root, nodes)) = integrated else {
                continue;
            };
            if mass <= 0.0 && !kept_root {
                continue;
            }
            let id = ScenarioId {
                revolution,
                flank: run.flank,
                repeat,
            };
            match out.iter_mut().find(|m| m.id == id) {
                Some(same) => {
                    same.mass += mass;
                    same.kept_root |= kept_root;
                    same.nodes.extend(nodes);
                    same.nodes.sort_by(|a, b| a.s.total_cmp(&b.s));
                }
                None => out.push(ScenarioMass {
                    id,
                    mass,
                    kept_root,
                    nodes,
                }),
            }
        }
        out
    }

    /// The mass of `run` (with its `root`, if any) by adaptive quadrature
    /// over the window where |F| ≤ `band`: the mass, whether the root is
    /// kept, and the nodes; `None` when F stays outside the band.
    fn integrate_run(
        &self,
        run: &Run,
        root: Option<f64>,
        grid: &Grid,
        band: f64,
    ) -> Option<(f64, bool, Vec<Node>)> {
        let edge_tolerance = EDGE_TOLERANCE_SD * self.rest_sd;
        let (lo, hi) = window(run, band, edge_tolerance, &|s| self.f(s))?;
        let mut cuts = vec![lo];
        if let Some(r) = root
            && r > lo
            && r < hi
        {
            cuts.push(r);
        }
        cuts.extend(knots_within(grid, lo, hi));
        cuts.push(hi);
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let ends: Vec<Point> = cuts.iter().map(|&c| self.point(c)).collect();
        let mut nodes = Vec::with_capacity(16 * ends.len());
        let mut mass = 0.0;
        for pair in ends.windows(2) {
            mass += self.integrate_piece(pair[0], pair[1], &mut nodes);
        }
        let kept_root = root.is_some_and(|r| {
            ends.iter()
                .find(|p| p.s == r)
                .map_or_else(|| self.point(r).kept, |p| p.kept)
        });
        Some((mass, kept_root, nodes))
    }

    /// The window of a crossing `run` by Laplace's method ([`laplace`]),
    /// or `None` wherever one of its conditions fails: the terrain is flat;
    /// the five-point stencil about a point within σ_R of the root, the root
    /// and the window's ends at ±[`LAPLACE_CHECK_SD`] lie inside the run,
    /// with no knot of the motion within them; the quartic's root (after
    /// one Newton step on F itself if needed) has |F| ≤ [`REST_TOLERANCE`],
    /// the solver's test of a root; the expansion's terms are small; F at
    /// the ends is the quartic's to within [`LAPLACE_END_TOLERANCE_SD`]; and
    /// the evidence gives the same answer at all eight or nine points.
    fn smooth_window(&self, run: &Run, grid: &Grid) -> Option<Smooth> {
        if !self.model.terrain.is_flat() {
            return None;
        }
        let sd = self.rest_sd;
        let pair = run
            .points
            .windows(2)
            .find(|p| (p[0].1 < 0.0) != (p[1].1 < 0.0))?;
        let (centre_point, slope) = self.near_root(pair[0], pair[1])?;
        let centre = centre_point.s;
        let step = sd / slope.abs();
        let (run_start, run_end) = (run.points[0].0, run.points[run.points.len() - 1].0);
        let inside = |s: f64| s > run_start && s < run_end && s > 0.0 && s < 1.0;
        if !(step.is_finite() && inside(centre - 2.0 * step) && inside(centre + 2.0 * step)) {
            return None;
        }
        let stencil = [-2.0, -1.0, 0.0, 1.0, 2.0].map(|k| {
            if k == 0.0 {
                centre_point
            } else {
                self.point(centre + k * step)
            }
        });
        let g = laplace::quartic(stencil.map(|p| p.residual / sd));
        let u1 = laplace::root(&g, 2.0)?;
        // The quartic's root, or one Newton step on F itself from it.
        let first = self.point(centre + u1 * step);
        let (u2, root) = if first.residual.abs() <= REST_TOLERANCE {
            (u1, first)
        } else {
            let u2 = u1 - first.residual / sd / laplace::slope(&g, u1);
            (u2, self.point(centre + u2 * step))
        };
        if root.residual.abs() > REST_TOLERANCE {
            return None;
        }
        let about_root = laplace::shifted(&g, u2);
        let expansion = laplace::Expansion::new(
            &about_root,
            &laplace::shifted(&laplace::quartic(stencil.map(|p| p.prior)), u2),
        );
        let (t2, t4, size) = expansion.terms();
        if t2.abs() > laplace::MAX_SECOND_ORDER || size > laplace::MAX_FOURTH_ORDER {
            return None;
        }
        // δ in s, and the window's ends.
        let delta = step / about_root[1].abs();
        let (lo, hi) = (
            root.s - LAPLACE_CHECK_SD * delta,
            root.s + LAPLACE_CHECK_SD * delta,
        );
        if !(inside(lo) && inside(hi)) {
            return None;
        }
        if knots_within(grid, lo, hi).next().is_some() {
            return None;
        }
        let ends = [lo, hi].map(|s| self.point(s));
        let matches = ends.iter().all(|p| {
            let modelled = laplace::value(&g, (p.s - centre) / step);
            (p.residual / sd - modelled).abs() <= LAPLACE_END_TOLERANCE_SD
        });
        let kept = root.kept;
        if !matches || stencil.iter().chain(&ends).any(|p| p.kept != kept) {
            return None;
        }
        let mass = if kept {
            root.prior * delta / sd * (1.0 + t2 + t4)
        } else {
            0.0
        };
        // The roll number moves linearly across a window this narrow.
        let roll_rate = (stencil[3].roll - stencil[1].roll) / (2.0 * step);
        let share = mass / laplace::SPREAD_NODES.len() as f64;
        let nodes = laplace::SPREAD_NODES
            .iter()
            .map(|&z| {
                let s = root.s + delta * expansion.inverse(z);
                Node {
                    s,
                    roll: root.roll + roll_rate * (s - root.s),
                    mass: share,
                }
            })
            .collect();
        Some(Smooth {
            root: root.s,
            kept_root: kept,
            mass,
            nodes,
        })
    }

    /// A point within σ_R of the root between `a` and `b` ((s, F) of
    /// opposite signs), by the Illinois method, and F's slope there from
    /// the last two points evaluated; `None` if eight steps do not get there.
    fn near_root(&self, a: (f64, f64), b: (f64, f64)) -> Option<(Point, f64)> {
        let mut g = |s: f64| {
            let p = self.point(s);
            (p.residual, p)
        };
        let found = roots::illinois(&mut g, a, b, self.rest_sd, 8).ok()?;
        let (s0, f0) = found.previous;
        let slope = (found.value - f0) / (found.s - s0);
        Some((found.payload, slope))
    }

    /// F's runs on the grid, cut at its extrema; the extrema that may come
    /// within `band` of zero located.
    fn runs(&self, grid: &Grid, band: f64) -> Vec<Run> {
        let s = &grid.s;
        let values = self.residual.at_grid(s);
        let n = s.len() - 1;
        // The direction of each interval; a flat one continues the last.
        let mut rising: Vec<bool> = Vec::with_capacity(n);
        for i in 0..n {
            let d = values[i + 1] - values[i];
            let previous = rising.last().copied();
            rising.push(if d > 0.0 {
                true
            } else if d < 0.0 {
                false
            } else {
                previous.unwrap_or(true)
            });
        }
        let mut runs = Vec::with_capacity(n / (SAMPLES_PER_ROLL / 4) + 2);
        let mut points = Vec::with_capacity(RUN_CAPACITY);
        points.push((s[0], values[0]));
        let mut start_index = 0;
        for i in 1..=n {
            let turns = i < n && rising[i] != rising[i - 1];
            if !turns && i < n {
                points.push((s[i], values[i]));
                continue;
            }
            if i == n {
                points.push((s[n], values[n]));
            } else {
                // An extremum near s[i]: locate it when it may matter.
                let step = (values[i] - values[i - 1])
                    .abs()
                    .max((values[i + 1] - values[i]).abs());
                let (at, value) = if values[i].abs() - step <= band {
                    let sign = if rising[i - 1] { -1.0 } else { 1.0 };
                    let mut g = |x: f64| sign * self.f(x);
                    let (x, gx) = roots::brent_minimum(&mut g, s[i - 1], s[i + 1], 1e-10);
                    // Never worse than the sample itself (g = sign·F is minimised).
                    if gx <= sign * values[i] {
                        (x, sign * gx)
                    } else {
                        (s[i], values[i])
                    }
                } else {
                    (s[i], values[i])
                };
                // Grid points between the sample and the located extremum
                // belong to the run on their side.
                if at > s[i] {
                    points.push((s[i], values[i]));
                }
                points.push((at, value));
                runs.push(Run::closing(&mut points, rising[i - 1], start_index, i));
                points.push((at, value));
                if at < s[i] {
                    points.push((s[i], values[i]));
                }
                start_index = i;
                continue;
            }
            runs.push(Run::closing(&mut points, rising[n - 1], start_index, n));
        }
        runs
    }

    /// The root of F on a run whose ends straddle zero.
    fn root_in(&self, run: &Run) -> Option<f64> {
        let pair = run
            .points
            .windows(2)
            .find(|p| (p[0].1 < 0.0) != (p[1].1 < 0.0) || p[1].1 == 0.0)?;
        let (a, b) = (pair[0], pair[1]);
        if b.1 == 0.0 {
            return Some(b.0);
        }
        let mut f = |s: f64| self.f(s);
        Some(roots::brent(&mut f, a.0, b.0, a.1, b.1, S_TOLERANCE))
    }

    /// ∫ g dt over s from `pa` to `pb`, its nodes appended to `nodes`.
    fn integrate_piece(&self, pa: Point, pb: Point, nodes: &mut Vec<Node>) -> f64 {
        if pb.s <= pa.s {
            return 0.0;
        }
        let first = self.panel(pa, pb);
        let tolerance = RELATIVE_TOLERANCE * first.estimate().abs();
        self.adapt(first, tolerance, 0, nodes)
    }

    /// The 15 Kronrod points of [a.s, b.s].
    fn panel(&self, a: Point, b: Point) -> Panel {
        let abscissae = quadrature::abscissae(a.s, b.s);
        Panel {
            a,
            b,
            points: abscissae.map(|(s, _)| self.point(s)),
            weights: abscissae.map(|(_, w)| w),
        }
    }

    fn adapt(&self, panel: Panel, tolerance: f64, depth: u32, nodes: &mut Vec<Node>) -> f64 {
        // Where the evidence's answer changes inside the panel, split there.
        let answer = |k: usize| match k {
            0 => panel.a,
            16 => panel.b,
            k => panel.points[k - 1],
        };
        let switch = (depth < MAX_DEPTH)
            .then(|| (0..16).find(|&k| answer(k).kept != answer(k + 1).kept))
            .flatten();
        if let Some(k) = switch {
            let (left, right) = self.switch(answer(k), answer(k + 1));
            let mut mass = 0.0;
            if left.s > panel.a.s {
                mass += self.adapt(self.panel(panel.a, left), tolerance / 2.0, depth + 1, nodes);
            }
            if panel.b.s > right.s {
                mass += self.adapt(
                    self.panel(right, panel.b),
                    tolerance / 2.0,
                    depth + 1,
                    nodes,
                );
            }
            return mass;
        }
        if !panel.a.kept {
            return 0.0;
        }
        let estimate = panel.estimate();
        let half = 0.5 * (panel.b.s - panel.a.s);
        let gauss = quadrature::gauss_estimate(&panel.points.map(|p| p.density), half);
        if (estimate - gauss).abs() <= tolerance || depth >= MAX_DEPTH {
            nodes.extend(panel.points.iter().zip(&panel.weights).map(|(p, w)| Node {
                s: p.s,
                roll: p.roll,
                mass: w * p.density,
            }));
            return estimate;
        }
        let centre = panel.points[7];
        let left = self.panel(panel.a, centre);
        let right = self.panel(centre, panel.b);
        self.adapt(left, tolerance / 2.0, depth + 1, nodes)
            + self.adapt(right, tolerance / 2.0, depth + 1, nodes)
    }

    /// The two points either side of where the evidence's answer changes
    /// between `a` and `b`, bisected to [`S_TOLERANCE`].
    fn switch(&self, mut a: Point, mut b: Point) -> (Point, Point) {
        while b.s - a.s > S_TOLERANCE {
            let mid = 0.5 * (a.s + b.s);
            if mid <= a.s || mid >= b.s {
                break;
            }
            let p = self.point(mid);
            if p.kept == a.kept {
                a = p;
            } else {
                b = p;
            }
        }
        (a, b)
    }
}

/// A Gauss–Kronrod panel: its ends and 15 points.
struct Panel {
    a: Point,
    b: Point,
    points: [Point; 15],
    weights: [f64; 15],
}

impl Panel {
    fn estimate(&self) -> f64 {
        self.points
            .iter()
            .zip(&self.weights)
            .map(|(p, w)| w * p.density)
            .sum()
    }
}

/// The sub-interval of a monotone run where |F| ≤ `band`, if any: where
/// it enters the band and where it leaves it, by the Illinois method between
/// the run's points that bracket each level.
fn window(run: &Run, band: f64, tolerance: f64, f: &dyn Fn(f64) -> f64) -> Option<(f64, f64)> {
    let points = &run.points;
    let (first, last) = (points[0], points[points.len() - 1]);
    // In d·F the run increases.
    let d = if run.flank == Flank::Falling {
        -1.0
    } else {
        1.0
    };
    if d * last.1 < -band || d * first.1 > band {
        return None;
    }
    let crossing = |level: f64| -> f64 {
        // The first pair of points with d·F below `level`, then at or above it.
        let pair = points
            .windows(2)
            .find(|p| d * p[0].1 < level && d * p[1].1 >= level);
        match pair {
            Some(p) => edge(
                &|s: f64| d * f(s) - level,
                (p[0].0, d * p[0].1 - level),
                (p[1].0, d * p[1].1 - level),
                tolerance,
            ),
            // Monotone and outside the band at one end only: cannot happen,
            // but an end is then the safe answer.
            None => first.0,
        }
    };
    let lo = if d * first.1 >= -band {
        first.0
    } else {
        crossing(-band)
    };
    let hi = if d * last.1 <= band {
        last.0
    } else {
        crossing(band)
    };
    (hi > lo).then_some((lo, hi))
}

/// The motion's knots on `grid` strictly between `lo` and `hi`.
fn knots_within(grid: &Grid, lo: f64, hi: f64) -> impl Iterator<Item = f64> + '_ {
    grid.s
        .iter()
        .zip(&grid.at_knot)
        .filter(move |&(&s, &knot)| knot && s > lo && s < hi)
        .map(|(&s, _)| s)
}

/// A point where `g` is within `tolerance` of zero, between `a` and `b`
/// (s, g) of opposite signs ([`roots::illinois`]), or the middle of the
/// last bracket if it does not get there.
fn edge(g: &dyn Fn(f64) -> f64, a: (f64, f64), b: (f64, f64), tolerance: f64) -> f64 {
    if a.1.abs() <= tolerance {
        return a.0;
    }
    if b.1.abs() <= tolerance {
        return b.0;
    }
    match roots::illinois(&mut |s| (g(s), ()), a, b, tolerance, 100) {
        Ok(found) => found.s,
        Err((a, b)) => 0.5 * (a.0 + b.0),
    }
}
