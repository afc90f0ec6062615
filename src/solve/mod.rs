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

pub use candidate::{Candidate, Flank};
pub use corner::{Corner, CornerModel, End, corners};
pub use search::{Residual, Root, SAMPLES_PER_ROLL, Samples, find_roots};

use crate::case::{Case, Occupant};

/// What the search found at one corner.
#[derive(Debug, Clone)]
pub struct CornerSolution {
    pub model: CornerModel,
    /// The residual on the search grid (drawn by the rest-position figure).
    pub samples: Samples,
}

/// All candidates of one occupant over all corners, sorted by corner then
/// time, and each corner's model and samples.
pub fn solve_occupant(case: &Case, occupant: &Occupant) -> (Vec<CornerSolution>, Vec<Candidate>) {
    let corners = corners(
        &case.vehicle.drag_factor,
        &occupant.launch_radius,
        &occupant.slide_friction,
    );
    let mut solutions = Vec::new();
    let mut candidates = Vec::new();
    for corner in &corners {
        let model = CornerModel::new(case, occupant, corner);
        // The search grid follows the motion's own roll (see [`SAMPLES_PER_ROLL`]).
        let revolutions = model.motion.total_roll() / std::f64::consts::TAU;
        let residual = Residual {
            model: &model,
            target: &occupant.rest_position,
        };
        let (roots, samples) = find_roots(&residual, revolutions);
        candidates.extend(roots.into_iter().map(|root| residual.candidate(root)));
        solutions.push(CornerSolution { model, samples });
    }
    (solutions, candidates)
}
