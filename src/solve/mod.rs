//! Candidates and scenarios: every ejection time that lands an occupant at
//! the documented rest position, for every bracketing corner, grouped into
//! scenarios with their bracketed ranges.
//!
//! [`corner`] enumerates the paper's corners and builds the model of one;
//! [`search`] finds every root of the rest-position residual (numerics in
//! [`roots`]); [`candidate`] is what a root becomes; [`scenario`] groups
//! candidates across corners and spans their quantities, which
//! [`quantity`] lists once for every output.
//!
//! Pure: validated inputs in, candidates out. Evidence is not applied here
//! (that is [`crate::verdict`]).

pub mod candidate;
pub mod corner;
pub mod quantity;
pub mod roots;
pub mod scenario;
pub mod search;

pub use crate::case::End;
pub use candidate::{Candidate, Flank};
pub use corner::{Corner, CornerModel, corners};
pub use search::{Residual, Root, SAMPLES_PER_ROLL, Samples, find_roots};

use rayon::prelude::*;

use crate::case::{Case, Occupant};

/// The most residual samples kept per corner for the rest-position figure
/// (a history of 10⁶ rows is searched at 2·10⁶): far more than a figure
/// resolves, and the extremes of every run are kept.
pub const FIGURE_SAMPLES: usize = 4096;

/// What the search found at one corner.
#[derive(Debug, Clone)]
pub struct CornerSolution {
    pub model: CornerModel,
    /// The residual on the search grid, at most [`FIGURE_SAMPLES`] of it
    /// (drawn by the rest-position figure).
    pub samples: Samples,
}

/// All candidates of one occupant over all corners, sorted by corner then
/// time, and each corner's model and samples.
pub fn solve_occupant(case: &Case, occupant: &Occupant) -> (Vec<CornerSolution>, Vec<Candidate>) {
    let corners = corners(case, occupant);
    // The search grid follows each vehicle motion's own roll and pieces; it
    // is the same for every corner of that motion.
    let grids: Vec<search::Grid> = case
        .vehicle
        .corners
        .0
        .par_iter()
        .map(|(_, motion)| search_grid(motion.as_ref(), &case.terrain))
        .collect();
    // Corners are independent: solve them in parallel, collected in order.
    let solved: Vec<(CornerSolution, Vec<Candidate>)> = corners
        .par_iter()
        .map(|corner| {
            let model = CornerModel::new(case, occupant, corner);
            let grid = with_ground_events(grids[corner.vehicle.index].clone(), &model);
            let residual = Residual {
                model: &model,
                target: &occupant.rest_position,
            };
            let (roots, samples) = find_roots(&residual, grid);
            let found = roots
                .into_iter()
                .map(|root| residual.candidate(root))
                .collect();
            let samples = samples.thinned(FIGURE_SAMPLES);
            (CornerSolution { model, samples }, found)
        })
        .collect();
    let mut solutions = Vec::with_capacity(solved.len());
    let mut candidates = Vec::new();
    for (solution, found) in solved {
        solutions.push(solution);
        candidates.extend(found);
    }
    (solutions, candidates)
}

/// The search grid of a vehicle motion over a terrain: the motion's own
/// ([`search::grid`]), with the times the CG passes a terrain vertex as
/// knots, since its vertical velocity steps there.
pub fn search_grid(
    motion: &dyn crate::motion::Motion,
    terrain: &crate::terrain::Terrain,
) -> search::Grid {
    search_grid_with(motion, terrain, SAMPLES_PER_ROLL)
}

/// [`search_grid`] with `samples_per_roll` uniform samples per revolution
/// of total roll.
pub fn search_grid_with(
    motion: &dyn crate::motion::Motion,
    terrain: &crate::terrain::Terrain,
    samples_per_roll: usize,
) -> search::Grid {
    let revolutions = motion.total_roll() / std::f64::consts::TAU;
    let mut knots = motion.knots().into_owned();
    if !terrain.is_flat() {
        knots.extend(vertex_times(motion, terrain.vertices()));
        knots.sort_by(f64::total_cmp);
        knots.dedup();
    }
    search::grid(motion.duration(), revolutions, &knots, samples_per_roll)
}

/// The times at which the CG reaches each of `vertices` inside the roll.
fn vertex_times(motion: &dyn crate::motion::Motion, vertices: &[f64]) -> Vec<f64> {
    let end = motion.duration();
    let (start, stop) = (motion.position(0.0), motion.position(end));
    vertices
        .iter()
        .filter(|&&x| x > start && x < stop)
        .map(|&x| crate::motion::time_reaching(motion, |t| motion.position(t), x))
        .collect()
}

/// `grid` with, on a terrain, the instants at which the residual may step
/// as knots: where the corner's launch point emerges from or sinks into the
/// ground ([`launch_clearance`] changes sign; the flight starts or stops
/// abruptly) and where the landing point crosses a vertex of the ground
/// (the landing loss, taken in the ground's frame, steps with the slope).
/// Each event gets the last sample before it and the first after it, and
/// the solver probes beside knots for the roots a step hides.
///
/// [`launch_clearance`]: crate::occupant::launch_clearance
pub fn with_ground_events(grid: search::Grid, model: &CornerModel) -> search::Grid {
    if model.terrain.is_flat() {
        return grid;
    }
    // What a ground event changes: the launch clearance and the landing x.
    let sample = |state: &crate::motion::State| {
        let clearance = crate::occupant::launch_clearance(state, &model.occupant, &model.terrain);
        (clearance, model.eject_from(state).landing_x)
    };
    let at = |s: f64| sample(&model.motion.state(model.time_at(s)));
    let samples: Vec<(f64, f64)> = model.states_on(&grid.s).iter().map(sample).collect();
    // Bisects a sign change of `g` between samples i and i + 1.
    let bisect = |i: usize, g: &dyn Fn((f64, f64)) -> f64| {
        let (mut lo, mut hi) = (grid.s[i], grid.s[i + 1]);
        let low_side = g(samples[i]) > 0.0;
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if (g(at(mid)) > 0.0) == low_side {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        [lo, hi]
    };
    let mut events = Vec::new();
    for i in 0..grid.s.len().saturating_sub(1) {
        let (a, b) = (samples[i], samples[i + 1]);
        if (a.0 > 0.0) != (b.0 > 0.0) {
            events.extend(bisect(i, &|p: (f64, f64)| p.0));
        }
        for &vertex in model.terrain.vertices() {
            if (a.1 > vertex) != (b.1 > vertex) {
                events.extend(bisect(i, &|p: (f64, f64)| p.1 - vertex));
            }
        }
    }
    if events.is_empty() {
        return grid;
    }
    let mut merged: Vec<(f64, bool)> = grid
        .s
        .iter()
        .copied()
        .zip(grid.at_knot.iter().copied().chain(std::iter::repeat(false)))
        .chain(events.into_iter().map(|s| (s, true)))
        .collect();
    merged.sort_by(|a, b| a.0.total_cmp(&b.0));
    merged.dedup_by(|later, earlier| {
        if later.0 == earlier.0 {
            earlier.1 |= later.1;
            true
        } else {
            false
        }
    });
    search::Grid {
        s: merged.iter().map(|p| p.0).collect(),
        at_knot: merged.iter().map(|p| p.1).collect(),
    }
}
