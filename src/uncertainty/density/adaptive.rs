//! The adaptive quadrature of a run's window (step 3 of [`super`]'s
//! method): where Laplace's method is not used, the density is integrated
//! over the window where |F| ≤ 7 σ_R by adaptive Gauss–Kronrod 7–15, cut at
//! the root, the motion's knots, the ground contacts and wherever the
//! evidence's answer changes.

use super::{Density, Node, Point, Run, S_TOLERANCE, ground_contacts, knots_within, quadrature};
use crate::motion::time_reaching;
use crate::solve::candidate::Flank;
use crate::solve::roots;
use crate::solve::search::Grid;

/// The largest relative |K₁₅ − G₇| a piece of a window is accepted with.
const RELATIVE_TOLERANCE: f64 = 1e-3;
/// The deepest subdivision of a piece (2⁻³⁰ of it).
const MAX_DEPTH: u32 = 30;
/// How close to ±7 σ_R a window's edge is placed, in σ_R: the density
/// there is e^−24.5 of its peak, so an edge between 6.75 and 7.25 σ_R
/// changes a mass by less than 1.6e-11 of it.
const EDGE_TOLERANCE_SD: f64 = 0.25;

impl Density<'_> {
    /// The mass of `run` (with its `root`, if any) by adaptive quadrature
    /// over the window where |F| ≤ `band`: the mass, whether the root is
    /// kept, and the nodes; `None` when F stays outside the band.
    pub(super) fn integrate_run(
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
        cuts.extend(self.ground_contacts_within(lo, hi));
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

    /// The s strictly between `lo` and `hi` at which the release angle θ + φ
    /// passes 270° over flat ground ([`ground_contacts`]), each the first
    /// time the roll reaches it ([`time_reaching`]).
    fn ground_contacts_within(&self, lo: f64, hi: f64) -> Vec<f64> {
        if !self.model.terrain.is_flat() {
            return Vec::new();
        }
        let motion = self.model.motion.as_ref();
        let portal = self.model.occupant.portal_angle;
        ground_contacts(self.release_angle(lo), self.release_angle(hi))
            .map(|angle| {
                let t = time_reaching(motion, |t| motion.roll_angle(t) + portal, angle);
                (t / self.duration).sqrt()
            })
            .filter(|&s| s > lo && s < hi)
            .collect()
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
        let points = self.points(abscissae.map(|(s, _)| s));
        Panel {
            a,
            b,
            densities: points.map(|p| self.density(&p)),
            points,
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
        let gauss = quadrature::gauss_estimate(&panel.densities, half);
        if (estimate - gauss).abs() <= tolerance || depth >= MAX_DEPTH {
            nodes.extend(
                panel
                    .points
                    .iter()
                    .zip(&panel.densities)
                    .zip(&panel.weights)
                    .map(|((p, density), w)| Node {
                        s: p.s,
                        roll: p.roll,
                        mass: w * density,
                    }),
            );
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

/// A Gauss–Kronrod panel: its ends and 15 points, with g dt/ds at each.
struct Panel {
    a: Point,
    b: Point,
    points: [Point; 15],
    densities: [f64; 15],
    weights: [f64; 15],
}

impl Panel {
    fn estimate(&self) -> f64 {
        self.densities
            .iter()
            .zip(&self.weights)
            .map(|(d, w)| w * d)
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
