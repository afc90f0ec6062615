//! The tornado chart's data: how the most probable scenario's ejection roll
//! number moves when one parameter goes from its low to its high corner,
//! the others held at the middle of theirs.
//!
//! Each end is solved like a corner (every root, [`crate::solve`]) and the
//! scenario's root picked by name; evidence is not applied (the chart shows
//! the model's sensitivity, not a verdict). A scenario that has no root at
//! an end shows that end as missing.

use crate::case::{Bracket, Case, Occupant};
use crate::solve::scenario::{ScenarioId, scenario_ids};
use crate::solve::{Residual, find_roots};

use super::{Parameters, model_at};

/// One parameter's bar.
#[derive(Debug, Clone, PartialEq)]
pub struct Bar {
    pub parameter: String,
    /// Its low and high corners, SI.
    pub low: f64,
    pub high: f64,
    /// The scenario's roll number at each end (`None`: no root there).
    pub roll_at_low: Option<f64>,
    pub roll_at_high: Option<f64>,
}

impl Bar {
    /// How far the roll number moves between the ends (0 when one is missing).
    pub fn swing(&self) -> f64 {
        match (self.roll_at_low, self.roll_at_high) {
            (Some(a), Some(b)) => (b - a).abs(),
            _ => 0.0,
        }
    }
}

/// The tornado of one scenario: its roll number at the middle of every
/// range, and one bar per ranged parameter, largest swing first.
#[derive(Debug, Clone, PartialEq)]
pub struct Tornado {
    pub scenario: ScenarioId,
    pub baseline: Option<f64>,
    pub bars: Vec<Bar>,
}

/// The roll number of scenario `id`'s root at parameter point `p`.
pub fn scenario_roll(
    case: &Case,
    occupant: &Occupant,
    p: &Parameters,
    id: ScenarioId,
) -> Option<f64> {
    let model = model_at(case, occupant, p)?;
    let grid = crate::solve::with_ground_events(
        crate::solve::search_grid(model.motion.as_ref(), &case.terrain),
        &model,
    );
    let residual = Residual {
        model: &model,
        target: &occupant.rest_position,
    };
    let (roots, _) = find_roots(&residual, grid);
    let candidates: Vec<_> = roots.into_iter().map(|r| residual.candidate(r)).collect();
    let ids = scenario_ids(&candidates, occupant.portal_angle);
    candidates
        .iter()
        .zip(ids)
        .find(|(_, i)| *i == id)
        .map(|(c, _)| c.ejection.roll_number())
}

/// The tornado of scenario `id` over `parameters` (in draw order).
pub fn tornado(
    case: &Case,
    occupant: &Occupant,
    parameters: &[(String, Bracket)],
    id: ScenarioId,
) -> Tornado {
    let middle: Vec<f64> = parameters.iter().map(|(_, b)| b.middle()).collect();
    let at = |values: &[f64]| scenario_roll(case, occupant, &Parameters::from_values(values), id);
    let mut bars: Vec<Bar> = parameters
        .iter()
        .enumerate()
        .filter(|(_, (_, b))| b.is_range())
        .map(|(i, (name, b))| {
            let mut low = middle.clone();
            low[i] = b.low;
            let mut high = middle.clone();
            high[i] = b.high;
            Bar {
                parameter: name.clone(),
                low: b.low,
                high: b.high,
                roll_at_low: at(&low),
                roll_at_high: at(&high),
            }
        })
        .collect();
    bars.sort_by(|a, b| b.swing().total_cmp(&a.swing()));
    Tornado {
        scenario: id,
        baseline: at(&middle),
        bars,
    }
}
