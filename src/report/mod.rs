//! The report: analysis → context → templates → Typst source and figures.
//!
//! [`render`] is pure apart from reading a user's template folder: it
//! returns the Typst source and the SVG figures as strings. Writing them to
//! disk, typesetting the PDF and moving the result into place is
//! [`crate::folder::build`]'s job.

pub mod calibration;
pub mod context;
pub mod figures;
pub mod filters;

use std::path::{Path, PathBuf};

use crate::analysis::Analysis;
use crate::units::UnitSystem;

pub use calibration::render_calibration;

/// The built-in templates, compiled into the binary from `templates/`.
pub const BUILTIN_TEMPLATES: &[(&str, &str)] = &[
    (
        "report.typ.j2",
        include_str!("../../templates/report.typ.j2"),
    ),
    (
        "preamble.typ.j2",
        include_str!("../../templates/preamble.typ.j2"),
    ),
    (
        "calibration.typ.j2",
        include_str!("../../templates/calibration.typ.j2"),
    ),
    (
        "macros.typ.j2",
        include_str!("../../templates/macros.typ.j2"),
    ),
    (
        "method.typ.j2",
        include_str!("../../templates/method.typ.j2"),
    ),
    (
        "occupant.typ.j2",
        include_str!("../../templates/occupant.typ.j2"),
    ),
];

/// The main template's name.
pub const MAIN_TEMPLATE: &str = "report.typ.j2";

/// Where templates come from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Templates {
    /// The templates shipped in the binary.
    Builtin,
    /// A folder with at least `report.typ.j2`; other names it includes are
    /// looked up there first and then among the built-in ones, so a firm can
    /// override only its letterhead.
    Dir(PathBuf),
}

/// The rendered report before typesetting.
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    /// Typst source of `report.typ`.
    pub typst: String,
    /// SVG figures as (path relative to the report, text), in a fixed order.
    pub figures: Vec<(String, String)>,
}

/// Why rendering failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("template error: {0:#}")]
    Template(#[from] minijinja::Error),
    #[error("template folder {0}: {1}")]
    TemplateDir(PathBuf, String),
    #[error("figure {0}: {1}")]
    Figure(String, crate::chart::FigureError),
}

/// Renders the report of `analysis`; `file` and `source` are the case file's name and text.
pub fn render(
    analysis: &Analysis,
    file: &str,
    source: &str,
    templates: &Templates,
) -> Result<Rendered, RenderError> {
    let ctx = context::build(analysis, file, source);
    let env = environment(analysis.case.units, templates)?;
    let typst = env.get_template(MAIN_TEMPLATE)?.render(&ctx)?;
    let mut figures = Vec::new();
    for (name, chart) in figures::all(analysis) {
        let svg =
            crate::chart::render_svg(&chart).map_err(|e| RenderError::Figure(name.clone(), e))?;
        figures.push((name, svg));
    }
    Ok(Rendered { typst, figures })
}

/// The template environment for reports in `units`, loading from `templates`.
/// A template folder must hold [`MAIN_TEMPLATE`]; every other name, the
/// calibration report's included, falls back to the built-in one.
fn environment(
    units: UnitSystem,
    templates: &Templates,
) -> Result<minijinja::Environment<'static>, RenderError> {
    let mut env = filters::environment(units);
    if let Templates::Dir(dir) = templates {
        if !dir.join(MAIN_TEMPLATE).is_file() {
            return Err(RenderError::TemplateDir(
                dir.clone(),
                format!("has no {MAIN_TEMPLATE}"),
            ));
        }
        let dir = dir.clone();
        env.set_loader(move |name| load_template(&dir, name));
    } else {
        env.set_loader(|name| Ok(builtin(name).map(str::to_string)));
    }
    Ok(env)
}

fn builtin(name: &str) -> Option<&'static str> {
    BUILTIN_TEMPLATES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
}

/// A user template by name, falling back to the built-in one. Names with
/// path separators or `..` are refused: templates stay inside their folder.
fn load_template(dir: &Path, name: &str) -> Result<Option<String>, minijinja::Error> {
    if name.contains("..") || name.starts_with('/') || name.contains('\\') {
        return Err(minijinja::Error::new(
            minijinja::ErrorKind::TemplateNotFound,
            format!("template name {name:?} leaves the template folder"),
        ));
    }
    let path = dir.join(name);
    match std::fs::read_to_string(&path) {
        Ok(text) => Ok(Some(text)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(builtin(name).map(str::to_string)),
        Err(e) => Err(minijinja::Error::new(
            minijinja::ErrorKind::InvalidOperation,
            format!("cannot read template {}: {e}", path.display()),
        )),
    }
}
