//! The tool's identity, the names of the files in an output folder and the
//! digest that ties files to records: the one place that says what
//! ejreport calls itself, what it writes where, and how it fingerprints.

/// The program's name.
pub const NAME: &str = env!("CARGO_PKG_NAME");
/// The program's version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// Name and version as written into outputs, e.g. `ejreport 0.1.0`.
pub const TOOL: &str = concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION"));

/// Lowercase hex SHA-256 of `bytes`, as `sha256sum` prints it (the case
/// file's hash in the report, every file's hash in the manifest).
pub fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    format!("{:x}", Sha256::digest(bytes))
}

/// The names of the files of an output folder, relative to it.
pub mod files {
    /// The Typst source of the report.
    pub const REPORT_TYP: &str = "report.typ";
    /// The typeset report.
    pub const REPORT_PDF: &str = "report.pdf";
    /// Every candidate of a case, one row each.
    pub const CANDIDATES_CSV: &str = "candidates.csv";
    /// Scenarios, ranges and verdicts of a case.
    pub const RESULTS_JSON: &str = "results.json";
    /// The Monte Carlo's probabilities of a case with `uncertainty:`.
    pub const UNCERTAINTY_CSV: &str = "uncertainty.csv";
    /// The Monte Carlo's results of a case with `uncertainty:`, nested.
    pub const UNCERTAINTY_JSON: &str = "uncertainty.json";
    /// The results of a calibration file.
    pub const CALIBRATION_CSV: &str = "calibration.csv";
    /// The results of a calibration file, nested.
    pub const CALIBRATION_JSON: &str = "calibration.json";
    /// The reproduction record: every file with its size and SHA-256.
    pub const MANIFEST: &str = "manifest.json";
    /// The RO-Crate metadata of the folder.
    pub const RO_CRATE: &str = "ro-crate-metadata.json";
    /// The folder of the report's figures.
    pub const FIGURES: &str = "figures";
    /// The folder of the user templates a build used.
    pub const TEMPLATES: &str = "templates";

    /// The figure of the vehicle's speed against roll number.
    pub fn vehicle_speed_figure() -> String {
        format!("{FIGURES}/vehicle-speed.svg")
    }
    /// The figure of the vehicle's roll rate against roll number.
    pub fn vehicle_roll_rate_figure() -> String {
        format!("{FIGURES}/vehicle-roll-rate.svg")
    }
    /// The figure of the vehicle's roll against time (motions from the evidence).
    pub fn vehicle_roll_figure() -> String {
        format!("{FIGURES}/vehicle-roll.svg")
    }
    /// The scene in plan view.
    pub fn scene_figure() -> String {
        format!("{FIGURES}/scene.svg")
    }
    /// The posterior density over the roll number of the occupant whose
    /// file stem is `stem`.
    pub fn posterior_figure(stem: &str) -> String {
        format!("{FIGURES}/{stem}-posterior.svg")
    }
    /// The tornado chart of the occupant whose file stem is `stem`.
    pub fn tornado_figure(stem: &str) -> String {
        format!("{FIGURES}/{stem}-tornado.svg")
    }
    /// The rest-position figure of the occupant whose file stem is `stem`.
    pub fn rest_figure(stem: &str) -> String {
        format!("{FIGURES}/{stem}-rest.svg")
    }
    /// The side-view trajectory figure of the occupant whose file stem is `stem`.
    pub fn trajectory_figure(stem: &str) -> String {
        format!("{FIGURES}/{stem}-trajectory.svg")
    }
}
