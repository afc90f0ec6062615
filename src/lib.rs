//! ejreport: occupant-ejection trajectory analysis for rollover crashes, after
//! J. R. Funk, "Trajectory Model of Occupants Ejected in Rollover Crashes".
//!
//! The flow, one module per stage:
//!
//! | stage | module |
//! |---|---|
//! | case file → validated model inputs | [`case`] (units in [`units`]) |
//! | a commented case template | [`init`] |
//! | the paper's equations | [`model`] |
//! | every ejection time matching the rest position | [`solver`] (numerics in [`roots`]) |
//! | scenarios and bracketed ranges | [`scenario`] |
//! | evidence → verdicts | [`verdict`] |
//! | validation against observed values (Table 3) | [`validation`] |
//! | the whole pipeline | [`analysis`] |
//! | outputs of `solve` | [`output`] |
//! | report context, templates and figures | [`report`] (charts in [`figure`]) |
//! | Typst → PDF | [`typeset`] |
//! | one case → one atomic output folder | [`build`] |
//! | the folder's manifest and RO-Crate | [`manifest`] |
//! | every case under a folder, in parallel | [`batch`] |
//! | a build folder ↔ a deterministic zip | [`package`] |
//! | rebuild and compare with the manifest | [`verify`] |
//! | rebuild on every save | [`watch`] |
//!
//! Everything up to [`analysis`] is pure: values in, values out.

pub mod analysis;
pub mod batch;
pub mod build;
pub mod calibrate;
pub mod case;
pub mod figure;
pub mod format;
pub mod init;
pub mod manifest;
pub mod model;
pub mod output;
pub mod package;
pub mod quantity;
pub mod report;
pub mod roots;
pub mod scenario;
pub mod solver;
pub mod typeset;
pub mod units;
pub mod validation;
pub mod verdict;
pub mod verify;
pub mod watch;
