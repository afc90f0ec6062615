//! The analysis pipeline: validated case → candidates → scenarios → verdicts
//! → validation, for every occupant.
//!
//! This is the pure core behind `solve` and `build`: it takes a [`Case`] and
//! returns an [`Analysis`] holding everything the outputs show. No I/O.

use crate::case::{Case, Occupant};
use crate::format::Formatter;
use crate::solve::scenario::{self, Scenario, ScenarioId, Spans};
use crate::solve::{self, Candidate, Corner, CornerSolution};
use crate::verdict::validation::{self, Validation};
use crate::verdict::{self, Verdict};

/// A candidate with its scenario name and verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessed {
    pub candidate: Candidate,
    pub scenario: ScenarioId,
    pub verdict: Verdict,
}

/// A scenario with its ranges over the kept candidates.
#[derive(Debug, Clone, PartialEq)]
pub struct AssessedScenario {
    pub scenario: Scenario,
    /// True when at least one member is kept.
    pub survives: bool,
    /// Spans over the kept members (`None` if none is kept).
    pub kept_spans: Option<Spans>,
    /// Members that are kept, by index into the occupant's candidates.
    pub kept_members: Vec<usize>,
}

/// Everything computed for one occupant.
#[derive(Debug, Clone)]
pub struct OccupantAnalysis {
    pub occupant: Occupant,
    pub corners: Vec<Corner>,
    /// Each corner's model and the residual the search sampled, by corner.
    pub solutions: Vec<CornerSolution>,
    /// Sorted by corner, then time.
    pub candidates: Vec<Assessed>,
    pub scenarios: Vec<AssessedScenario>,
    /// Notes about how evidence was applied (e.g. a portal without glazing evidence).
    pub notes: Vec<String>,
    pub validation: Option<Validation>,
}

/// The analysis of a whole case.
#[derive(Debug, Clone)]
pub struct Analysis {
    pub case: Case,
    pub occupants: Vec<OccupantAnalysis>,
    /// The Bayesian Monte Carlo, when it was run ([`with_uncertainty`]).
    pub uncertainty: Option<crate::uncertainty::CaseUncertainty>,
}

/// [`analyse`], and the Monte Carlo of [`crate::uncertainty`] when the case
/// has `uncertainty:` (what `build` reports).
pub fn with_uncertainty(case: &Case) -> Analysis {
    let mut analysis = analyse(case);
    analysis.uncertainty = case
        .uncertainty
        .map(|settings| crate::uncertainty::run(case, &settings, &|_, _| {}));
    analysis
}

/// Runs the full pipeline on a validated case.
pub fn analyse(case: &Case) -> Analysis {
    let occupants = case
        .occupants
        .iter()
        .map(|o| analyse_occupant(case, o))
        .collect();
    Analysis {
        case: case.clone(),
        occupants,
        uncertainty: None,
    }
}

fn analyse_occupant(case: &Case, occupant: &Occupant) -> OccupantAnalysis {
    let (solutions, candidates) = solve::solve_occupant(case, occupant);
    let corners: Vec<Corner> = solutions.iter().map(|s| s.model.corner.clone()).collect();
    let ids = scenario::scenario_ids(&candidates, occupant.portal_angle);
    let scenarios = scenario::group(&candidates, &ids, corners.len());
    let format = Formatter::new(case.units);
    let context = verdict::Context::for_occupant(case, occupant);
    let glazing = context.glazing;
    let mut notes = Vec::new();
    if let (Some(portal), None) = (&occupant.portal, glazing) {
        notes.push(format!(
            "portal `{portal}` has no glazing evidence: treated as open from the start"
        ));
    }
    // A launch radius beyond the roll distance means the vehicle rolled less
    // than a fraction of a turn of its own perimeter: a unit slip, usually.
    if occupant.launch_radius.high > case.vehicle.roll_distance() {
        notes.push(format!(
            "warning: the launch radius ({}) exceeds the roll distance ({}); check both inputs",
            format.value(crate::units::Kind::Radius, occupant.launch_radius.high, 0),
            format.length(case.vehicle.roll_distance())
        ));
    }
    let validation = occupant
        .observed
        .as_ref()
        .map(|o| validation::compare(o, &candidates, corners.len()));
    let assessed: Vec<Assessed> = candidates
        .into_iter()
        .zip(ids)
        .map(|(candidate, scenario)| {
            let verdict = verdict::assess(&candidate, &context);
            Assessed {
                candidate,
                scenario,
                verdict,
            }
        })
        .collect();
    let scenarios = scenarios
        .into_iter()
        .map(|scenario| {
            let kept_members: Vec<usize> = scenario
                .members
                .iter()
                .copied()
                .filter(|&i| assessed[i].verdict.kept())
                .collect();
            let kept_spans = Spans::of(kept_members.iter().map(|&i| &assessed[i].candidate));
            AssessedScenario {
                survives: !kept_members.is_empty(),
                scenario,
                kept_spans,
                kept_members,
            }
        })
        .collect();
    OccupantAnalysis {
        occupant: occupant.clone(),
        corners,
        solutions,
        candidates: assessed,
        scenarios,
        notes,
        validation,
    }
}
