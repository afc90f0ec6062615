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
        .map(|(_, motion)| {
            let revolutions = motion.total_roll() / std::f64::consts::TAU;
            let mut knots = motion.knots().into_owned();
            if !case.terrain.is_flat() {
                // Where the CG passes a terrain vertex its vertical velocity
                // steps: sample there, as at any other knot.
                knots.extend(vertex_times(motion.as_ref(), case.terrain.vertices()));
                knots.sort_by(f64::total_cmp);
                knots.dedup();
            }
            search::grid(motion.duration(), revolutions, &knots)
        })
        .collect();
    // Corners are independent: solve them in parallel, collected in order.
    let solved: Vec<(CornerSolution, Vec<Candidate>)> = corners
        .par_iter()
        .map(|corner| {
            let model = CornerModel::new(case, occupant, corner);
            let grid = grids[corner.vehicle.index].clone();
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

/// The times at which the CG reaches each of `vertices` inside the roll
/// (bisection on the non-decreasing x_cg(t)).
fn vertex_times(motion: &dyn crate::motion::Motion, vertices: &[f64]) -> Vec<f64> {
    let end = motion.duration();
    let (start, stop) = (motion.position(0.0), motion.position(end));
    vertices
        .iter()
        .filter(|&&x| x > start && x < stop)
        .map(|&x| {
            let (mut lo, mut hi) = (0.0_f64, end);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if motion.position(mid) < x {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            hi
        })
        .collect()
}
