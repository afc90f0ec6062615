//! The analysis pipeline: validated case → candidates → scenarios → verdicts
//! → validation, for every occupant.
//!
//! This is the pure core behind `solve` and `build`: it takes a [`Case`] and
//! returns an [`Analysis`] holding everything the outputs show. No I/O.

use crate::case::{Case, Occupant};
use crate::format::Formatter;
use crate::quantity::CANDIDATE_FIELDS;
use crate::scenario::{self, Scenario, Span};
use crate::solver::{self, Candidate, Corner};
use crate::validation::{self, Validation};
use crate::verdict::{self, Verdict};

/// A candidate with its scenario name and verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessed {
    pub candidate: Candidate,
    pub scenario: String,
    pub verdict: Verdict,
}

/// A scenario with its ranges over the kept candidates.
#[derive(Debug, Clone, PartialEq)]
pub struct AssessedScenario {
    pub scenario: Scenario,
    /// True when at least one member is kept.
    pub survives: bool,
    /// Spans over the kept members, in [`CANDIDATE_FIELDS`] order (`None` if none is kept).
    pub kept_spans: Option<Vec<Span>>,
    /// Members that are kept, by index into the occupant's candidates.
    pub kept_members: Vec<usize>,
}

/// Everything computed for one occupant.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupantAnalysis {
    pub occupant: Occupant,
    pub corners: Vec<Corner>,
    /// Sorted by corner, then time.
    pub candidates: Vec<Assessed>,
    pub scenarios: Vec<AssessedScenario>,
    /// Notes about how evidence was applied (e.g. a portal without glazing evidence).
    pub notes: Vec<String>,
    pub validation: Option<Validation>,
}

/// The analysis of a whole case.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    pub case: Case,
    pub occupants: Vec<OccupantAnalysis>,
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
    }
}

fn analyse_occupant(case: &Case, occupant: &Occupant) -> OccupantAnalysis {
    let (corners, candidates) = solver::solve_occupant(case, occupant);
    let names = scenario::scenario_names(&candidates, occupant.portal_angle);
    let scenarios = scenario::group(&candidates, &names, corners.len());
    let format = Formatter::new(case.units);
    let glazing = occupant
        .portal
        .as_ref()
        .and_then(|p| case.evidence.glazing.iter().find(|g| &g.portal == p));
    let mut notes = Vec::new();
    if let (Some(portal), None) = (&occupant.portal, glazing) {
        notes.push(format!(
            "portal `{portal}` has no glazing evidence: treated as open from the start"
        ));
    }
    let context = verdict::Context {
        evidence: &case.evidence,
        occupant,
        glazing,
        roll_distance: case.vehicle.roll_distance,
        gravity: case.gravity,
        format: &format,
    };
    let validation = occupant
        .observed
        .as_ref()
        .map(|o| validation::compare(o, &candidates, corners.len()));
    let assessed: Vec<Assessed> = candidates
        .into_iter()
        .zip(names)
        .map(|(candidate, scenario)| {
            let radius = corners[candidate.corner].launch_radius;
            let verdict = verdict::assess(&candidate, radius, &context);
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
            let kept_spans = (!kept_members.is_empty()).then(|| {
                CANDIDATE_FIELDS
                    .iter()
                    .filter_map(|f| {
                        Span::of(f, kept_members.iter().map(|&i| &assessed[i].candidate))
                    })
                    .collect()
            });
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
        candidates: assessed,
        scenarios,
        notes,
        validation,
    }
}
