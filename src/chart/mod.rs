//! Line charts as SVG text, drawn with plotters' SVG backend.
//!
//! This module owns turning chart data ([`Chart`]: lines, candidate markers,
//! horizontal reference lines, axis labels) into a self-contained SVG string
//! ([`render_svg`]). It knows nothing of the model: callers build the
//! [`Chart`] from their own values.
//!
//! # Output
//!
//! * **Deterministic**: the same [`Chart`] always gives byte-identical SVG.
//!   Every coordinate plotters writes is an integer pixel, tick labels are
//!   formatted here with a fixed number of decimals, and nothing iterates a
//!   hash map.
//! * **Robust**: non-finite values are never written. A NaN/infinite point
//!   breaks its line into separate pieces (nothing is interpolated across
//!   it); non-finite markers and reference lines are left out. Lines are
//!   clipped to the axis ranges, so explicit ranges never spill data into the
//!   margins; markers and reference lines outside them are left out (with
//!   their legend entries). A chart without data still draws its axes (unit
//!   ranges).
//! * **Legend**: labelled series, then reference lines, then "kept
//!   candidate" / "excluded candidate" for the marker kinds present, in a
//!   white 85 %-opaque box inside the plot. It goes in the first corner
//!   (upper right, upper left, lower right, lower left) that covers no data;
//!   if none is free and the y range is automatic (and not equal-aspect),
//!   the top of the y range is raised so the legend sits above the data,
//!   as long as that costs at most half the plot height; otherwise the
//!   least-covered corner is used.
//! * **Text**: plotters is built without a font backend (no `ttf` feature),
//!   so it uses its "naive" font module: text *sizes* are estimated from the
//!   UTF-8 length (≈0.56 × font size per byte), and the SVG backend
//!   writes every label as a `<text>` element without ever rasterising a
//!   glyph. Nothing reads system fonts, nothing can fail for lack of them.
//!   The glyphs are chosen by whoever renders the SVG: the family is the
//!   generic [`FONT_FAMILY`], which Typst (it ignores generic families)
//!   resolves to the document's own text font, and browsers to their
//!   sans-serif. Label boxes are sized from the estimate, which is on the
//!   generous side for proportional fonts.
//! * **Sizes** are set for a 640 px wide chart shown ~16 cm wide (tick and
//!   legend text 14 px, axis titles 16 px) and scale with `width / 640`
//!   (clamped to 0.5–4), so the printed size stays the same for other pixel
//!   widths.

use std::fmt;

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::element::{
    Circle, DashedPathElement, EmptyElement, MultiLineText, PathElement, Text,
};
use plotters::prelude::{
    ChartBuilder, DashedLineSeries, DrawingArea, IntoDrawingArea, LineSeries, SVGBackend,
    SeriesLabelPosition,
};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{
    BLACK, Color, FontDesc, FontFamily, FontStyle, RGBColor, ShapeStyle, TextStyle, WHITE,
};

/// The font family written on every `<text>` element.
///
/// Generic on purpose: Typst skips generic families and falls back to the
/// document's text font, so charts match the report body; other SVG viewers
/// use their default sans-serif.
pub const FONT_FAMILY: &str = "sans-serif";

/// Okabe–Ito colour-blind-safe palette as RGB, ordered so that the first
/// colours are the most distinct on white (yellow, the weakest, is last).
/// [`Series::color`] and [`Marker::color`] index it modulo its length.
pub const PALETTE: [(u8, u8, u8); 8] = [
    (0x00, 0x72, 0xB2), // blue
    (0xD5, 0x5E, 0x00), // vermillion
    (0x00, 0x9E, 0x73), // bluish green
    (0xCC, 0x79, 0xA7), // reddish purple
    (0xE6, 0x9F, 0x00), // orange
    (0x56, 0xB4, 0xE9), // sky blue
    (0x00, 0x00, 0x00), // black
    (0xF0, 0xE4, 0x42), // yellow
];

/// A data point.
type Point = (f64, f64);
/// An axis range `(lo, hi)`, in data units.
type Range = (f64, f64);

/// Largest accepted width or height, in pixels.
pub const MAX_SIDE: u32 = 16_384;

/// A line chart: lines, candidate markers and horizontal reference lines on
/// linear axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Horizontal axis title, with its unit, e.g. "Roll number".
    pub x_label: String,
    /// Vertical axis title, with its unit, e.g. "Vehicle speed (mph)".
    pub y_label: String,
    /// Lines, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Points (candidates), drawn on top of the lines.
    pub markers: Vec<Marker>,
    /// Horizontal reference lines (e.g. the documented rest position), drawn
    /// under the lines.
    pub hlines: Vec<HLine>,
    /// Horizontal range; `None` fits the data with a 5 % margin.
    pub x_range: Option<(f64, f64)>,
    /// Vertical range; `None` fits the data (and reference lines) with a 5 %
    /// margin.
    pub y_range: Option<(f64, f64)>,
    /// Width in pixels (e.g. 640).
    pub width: u32,
    /// Height in pixels (e.g. 360).
    pub height: u32,
    /// One unit in x is as long as one unit in y (side-view trajectories).
    /// The axis that would be squeezed gets a wider range instead, centred on
    /// the original one; this also applies to explicit ranges.
    pub equal_aspect: bool,
}

/// One line of a [`Chart`].
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; an empty label leaves the series out of the legend.
    pub label: String,
    /// Points in drawing order; non-finite points break the line.
    pub points: Vec<(f64, f64)>,
    /// Index into [`PALETTE`] (modulo its length).
    pub color: usize,
    /// Drawn as dashes instead of a solid line.
    pub dashed: bool,
}

/// One candidate point of a [`Chart`].
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Short text drawn next to the point, e.g. "R2+".
    pub label: Option<String>,
    /// Horizontal position, in data units.
    pub x: f64,
    /// Vertical position, in data units.
    pub y: f64,
    /// Index into [`PALETTE`] (modulo its length).
    pub color: usize,
    /// Filled = kept candidate, hollow = excluded candidate (the legend says
    /// so).
    pub filled: bool,
}

/// A horizontal reference line across the whole plot.
#[derive(Debug, Clone, PartialEq)]
pub struct HLine {
    /// Legend text; an empty label leaves the line out of the legend.
    pub label: String,
    /// Height, in data units.
    pub y: f64,
}

/// Which axis an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// The horizontal axis.
    X,
    /// The vertical axis.
    Y,
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Axis::X => "x",
            Axis::Y => "y",
        })
    }
}

/// Why a chart could not be rendered.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// Width or height is 0 or larger than [`MAX_SIDE`].
    #[error("chart size {width}x{height} px is invalid: both sides must be 1 to {MAX_SIDE} px")]
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The size is valid but leaves too little room for the plot once the
    /// axis labels and margins are placed.
    #[error(
        "chart size {width}x{height} px is too small: the axis labels leave no room for the plot"
    )]
    TooSmall {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// An axis range (explicit, or fitted to the data) is unusable: an end
    /// is not finite, `lo >= hi`, `hi - lo` overflows, or the span is too
    /// narrow for its magnitude to be labelled.
    #[error(
        "{axis} range ({lo}, {hi}) is unusable: the ends must be finite with lo < hi, \
         and the span must not be negligible next to the values"
    )]
    InvalidRange {
        /// The axis concerned.
        axis: Axis,
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// plotters reported a failure while drawing.
    #[error("drawing the chart failed: {0}")]
    Draw(String),
}

fn draw_err(e: impl fmt::Display) -> FigureError {
    FigureError::Draw(e.to_string())
}

/// Renders `chart` as a complete SVG document (starting with `<svg`).
///
/// # Errors
///
/// [`FigureError::InvalidSize`] for a zero (or huge) width/height,
/// [`FigureError::TooSmall`] when the labels leave no room for the plot,
/// [`FigureError::InvalidRange`] for unusable ranges, and
/// [`FigureError::Draw`] if plotters fails (not expected with the SVG
/// backend).
pub fn render_svg(chart: &Chart) -> Result<String, FigureError> {
    let layout = Layout::compute(chart)?;
    let mut svg = String::new();
    let plot_dims = {
        let root =
            SVGBackend::with_string(&mut svg, (chart.width, chart.height)).into_drawing_area();
        let dims = draw(chart, &layout, &root)?;
        root.present().map_err(draw_err)?;
        dims
    };
    if plot_dims != (layout.plot_w, layout.plot_h) {
        // The layout (and with it `equal_aspect`) assumed another plotting
        // area than plotters built: a bug here, reported rather than hidden.
        return Err(FigureError::Draw(format!(
            "internal layout mismatch: expected a {}x{} px plot, plotters made {}x{}",
            layout.plot_w, layout.plot_h, plot_dims.0, plot_dims.1
        )));
    }
    Ok(svg)
}

// ---------------------------------------------------------------------------
// Sizes and styles
// ---------------------------------------------------------------------------

/// The reference width at which the nominal sizes below apply.
const REFERENCE_WIDTH: f64 = 640.0;
const TICK_FONT_PX: f64 = 14.0;
const DESC_FONT_PX: f64 = 16.0;
const LEGEND_FONT_PX: f64 = 14.0;
const MARKER_FONT_PX: f64 = 13.0;
/// Smallest plotting area (each side) worth drawing.
const MIN_PLOT_PX: u32 = 32;
/// Fraction of the data span added on each side by automatic ranges.
const FIT_MARGIN: f64 = 0.05;
/// Spans narrower than this fraction of the values' magnitude cannot be
/// labelled (plotters' tick search needs a resolvable step).
const MIN_RELATIVE_SPAN: f64 = 1e-9;
/// plotters' SVG backend writes `font-size = size / 1.24`.
const PLOTTERS_SVG_FONT_FACTOR: f64 = 1.24;

const MESH_COLOR: RGBColor = RGBColor(0xDD, 0xDD, 0xDD);
const LEGEND_BORDER: RGBColor = RGBColor(0x99, 0x99, 0x99);
const HLINE_COLOR: RGBColor = RGBColor(0x33, 0x33, 0x33);
/// Dash and gap lengths (nominal px) of dashed series.
const SERIES_DASH: (f64, f64) = (10.0, 6.0);
/// Dash patterns of the reference lines, by index (modulo).
const HLINE_DASHES: [(f64, f64); 3] = [(6.0, 4.0), (2.0, 3.0), (14.0, 4.0)];

/// Every size derived from the chart width.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Metrics {
    scale: f64,
}

impl Metrics {
    fn new(width: u32) -> Self {
        Metrics {
            scale: (f64::from(width) / REFERENCE_WIDTH).clamp(0.5, 4.0),
        }
    }

    /// A nominal length in whole pixels (at least 1).
    fn px(&self, nominal: f64) -> u32 {
        // Bounded by the clamp above: the cast cannot overflow.
        ((nominal * self.scale).round() as u32).max(1)
    }

    /// A nominal font size, rounded to 0.1 px.
    fn font_px(&self, nominal: f64) -> f64 {
        (nominal * self.scale * 10.0).round() / 10.0
    }

    fn tick_font_px(&self) -> f64 {
        self.font_px(TICK_FONT_PX)
    }
    fn desc_font_px(&self) -> f64 {
        self.font_px(DESC_FONT_PX)
    }
    fn legend_font_px(&self) -> f64 {
        self.font_px(LEGEND_FONT_PX)
    }
    fn marker_font_px(&self) -> f64 {
        self.font_px(MARKER_FONT_PX)
    }
    fn tick_size(&self) -> u32 {
        self.px(5.0)
    }
    /// plotters puts tick labels twice the tick size away from the axis.
    fn label_dist(&self) -> u32 {
        2 * self.tick_size()
    }
    fn line_width(&self) -> u32 {
        self.px(2.0)
    }
    fn hline_width(&self) -> u32 {
        self.px(1.2)
    }
    fn marker_radius(&self) -> u32 {
        self.px(5.0)
    }
    fn dash(&self, (dash, gap): (f64, f64)) -> (u32, u32) {
        (self.px(dash), self.px(gap))
    }
    fn legend_margin(&self) -> u32 {
        self.px(8.0)
    }
    fn legend_icon(&self) -> u32 {
        self.px(26.0)
    }
    fn legend_area(&self) -> u32 {
        self.legend_icon() + self.px(8.0)
    }
}

/// A font whose SVG `font-size` prints as a short decimal.
///
/// plotters writes `font-size = size / 1.24`, which for `size = px * 1.24`
/// often prints as `14.000000000000002`. Nudging `size` by a few ulps makes
/// the quotient exactly `px` for most values; for the ~15 % of 0.1 px steps
/// no `f64` reaches, the nearest reachable 0.1 px neighbour is used.
fn font(px: f64) -> FontDesc<'static> {
    let size = [0.0, -1.0, 1.0, -2.0, 2.0]
        .into_iter()
        .map(|tenths| ((px * 10.0).round() + tenths) / 10.0)
        .find_map(exact_plotters_size)
        .unwrap_or(px * PLOTTERS_SVG_FONT_FACTOR);
    FontDesc::new(FontFamily::Name(FONT_FAMILY), size, FontStyle::Normal)
}

/// A plotters font size that the SVG backend prints as exactly `px`.
fn exact_plotters_size(px: f64) -> Option<f64> {
    let mut size = px * PLOTTERS_SVG_FONT_FACTOR;
    for _ in 0..16 {
        let shown = size / PLOTTERS_SVG_FONT_FACTOR;
        if shown == px {
            return Some(size);
        }
        size = if shown < px {
            size.next_up()
        } else {
            size.next_down()
        };
    }
    None
}

fn text_style(px: f64) -> TextStyle<'static> {
    TextStyle::from(font(px)).color(&BLACK)
}

/// Estimated `(width, height)` of `text` in pixels (plotters' naive
/// estimate, the same one its layout uses).
fn text_size(px: f64, text: &str) -> Result<(u32, u32), FigureError> {
    font(px).box_size(text).map_err(draw_err)
}

fn palette(index: usize) -> RGBColor {
    let (r, g, b) = PALETTE[index % PALETTE.len()];
    RGBColor(r, g, b)
}

/// Text safe to put in SVG: control characters (invalid in XML) become
/// spaces. plotters escapes `<`, `>`, `&` and quotes itself.
fn clean_text(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

// ---------------------------------------------------------------------------
// Ranges, ticks and layout
// ---------------------------------------------------------------------------

/// How the tick labels of one axis are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum TickFormat {
    /// Fixed point with this many decimals.
    Fixed(usize),
    /// Scientific notation with this many mantissa decimals.
    Scientific(usize),
}

impl TickFormat {
    /// One format for all `ticks` (as plotters generates them: evenly
    /// spaced steps of 1, 2 or 5 × 10ⁿ), with just enough decimals for the
    /// step.
    fn for_ticks(ticks: &[f64]) -> Self {
        let max_abs = ticks.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
        let step = match ticks {
            [a, b, ..] => (b - a).abs(),
            [a] if *a != 0.0 => a.abs(),
            _ => 1.0,
        };
        if max_abs >= 1e7 || (max_abs > 0.0 && max_abs < 1e-4) {
            let exponent = max_abs.log10().floor();
            Self::Scientific(decimals_for_step(step / 10f64.powf(exponent)))
        } else {
            Self::Fixed(decimals_for_step(step))
        }
    }

    fn format(self, value: f64) -> String {
        let text = match self {
            Self::Fixed(decimals) => format!("{value:.decimals$}"),
            Self::Scientific(_) if value == 0.0 => "0".to_owned(),
            Self::Scientific(decimals) => format!("{value:.decimals$e}"),
        };
        // A tiny negative value rounded to zero must not show as "-0.0".
        match text.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| matches!(c, '0' | '.')) => rest.to_owned(),
            _ => text,
        }
    }
}

/// Decimals needed to show multiples of `step` (1, 2 or 5 × 10ⁿ).
fn decimals_for_step(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 1;
    }
    let digits = -(step.log10() + 1e-6).floor();
    // In 0..=12 by the clamp, so the cast is exact.
    digits.clamp(0.0, 12.0) as usize
}

/// plotters' own tick positions for `range` with at most `max` labels.
fn ticks(range: (f64, f64), max: usize) -> Vec<f64> {
    RangedCoordf64::from(range.0..range.1).key_points(max)
}

/// Whether `(lo, hi)` is a range plotters can map and label.
fn usable(lo: f64, hi: f64) -> bool {
    let span = hi - lo;
    lo.is_finite()
        && hi.is_finite()
        && span.is_finite()
        && span > 0.0
        && span > MIN_RELATIVE_SPAN * lo.abs().max(hi.abs())
}

fn check_range(axis: Axis, (lo, hi): (f64, f64)) -> Result<(f64, f64), FigureError> {
    if usable(lo, hi) {
        Ok((lo, hi))
    } else {
        Err(FigureError::InvalidRange { axis, lo, hi })
    }
}

/// The automatic range for data spanning `extent` (`None`: no data).
fn fitted(extent: Option<(f64, f64)>) -> (f64, f64) {
    let Some((lo, hi)) = extent else {
        return (0.0, 1.0);
    };
    if !(hi - lo).is_finite() {
        // Too wide for f64: leave it to `check_range` to report.
        (lo, hi)
    } else if usable(lo, hi) {
        let pad = (hi - lo) * FIT_MARGIN;
        (lo - pad, hi + pad)
    } else {
        // All values (practically) equal: centre them in a small range.
        let mid = lo / 2.0 + hi / 2.0;
        let half = if mid == 0.0 { 1.0 } else { mid.abs() * 0.1 };
        (mid - half, mid + half)
    }
}

fn widen(extent: &mut Option<(f64, f64)>, value: f64) {
    *extent = Some(match *extent {
        None => (value, value),
        Some((lo, hi)) => (lo.min(value), hi.max(value)),
    });
}

/// The x and y extents of everything finite that is drawn.
fn data_extents(chart: &Chart) -> (Option<Range>, Option<Range>) {
    let (mut x, mut y) = (None, None);
    let points = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(chart.markers.iter().map(|m| (m.x, m.y)));
    for (px, py) in points {
        if px.is_finite() && py.is_finite() {
            widen(&mut x, px);
            widen(&mut y, py);
        }
    }
    for h in &chart.hlines {
        if h.y.is_finite() {
            widen(&mut y, h.y);
        }
    }
    (x, y)
}

/// Expands one of the ranges so that both have the same units per pixel
/// over plotting spans of `span_px` pixels (x, y).
fn equalize(x: (f64, f64), y: (f64, f64), span_px: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let ux = (x.1 - x.0) / span_px.0;
    let uy = (y.1 - y.0) / span_px.1;
    let unit = ux.max(uy);
    let grow = |(lo, hi): (f64, f64), px: f64| {
        let half = unit * px / 2.0;
        let mid = lo / 2.0 + hi / 2.0;
        // Never shrink: rounding must not cut the requested range.
        ((mid - half).min(lo), (mid + half).max(hi))
    };
    if ux < uy {
        (grow(x, span_px.0), y)
    } else if uy < ux {
        (x, grow(y, span_px.1))
    } else {
        (x, y)
    }
}

/// Margins, label areas, ranges, tick formats and the legend: everything
/// decided before drawing.
#[derive(Debug, Clone, PartialEq)]
struct Layout {
    metrics: Metrics,
    margin_top: u32,
    margin_right: u32,
    margin_bottom: u32,
    margin_left: u32,
    /// Height of the label area under the plot.
    x_area: u32,
    /// Width of the label area left of the plot.
    y_area: u32,
    /// Plotting area in pixels.
    plot_w: u32,
    plot_h: u32,
    x_range: (f64, f64),
    y_range: (f64, f64),
    x_labels: usize,
    y_labels: usize,
    x_format: TickFormat,
    y_format: TickFormat,
    /// `None` when nothing has a legend entry.
    legend: Option<Legend>,
}

/// The legend's entries, box size (pixels) and corner.
#[derive(Debug, Clone, PartialEq)]
struct Legend {
    entries: Vec<(String, LegendIcon)>,
    size: (i32, i32),
    corner: Corner,
}

impl Layout {
    fn compute(chart: &Chart) -> Result<Self, FigureError> {
        let (width, height) = (chart.width, chart.height);
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(FigureError::InvalidSize { width, height });
        }
        let too_small = || FigureError::TooSmall { width, height };
        let metrics = Metrics::new(width);
        let (x_extent, y_extent) = data_extents(chart);
        let base_x = match chart.x_range {
            Some(range) => check_range(Axis::X, range)?,
            None => check_range(Axis::X, fitted(x_extent))?,
        };
        let base_y = match chart.y_range {
            Some(range) => check_range(Axis::Y, range)?,
            None => check_range(Axis::Y, fitted(y_extent))?,
        };

        let tick_px = metrics.tick_font_px();
        let desc_px = metrics.desc_font_px();
        let has_x_desc = !chart.x_label.trim().is_empty();
        let has_y_desc = !chart.y_label.trim().is_empty();
        let gap = metrics.px(6.0);
        // Whole-pixel text heights (the estimate is one line box).
        let tick_h = tick_px.ceil() as u32;
        let desc_h = (desc_px * 1.25).ceil() as u32;

        let margin_top = metrics.px(4.0) + tick_h / 2;
        let margin_bottom = metrics.px(4.0);
        let margin_left = metrics.px(6.0);
        let x_area = metrics.label_dist() + tick_h + if has_x_desc { gap + desc_h } else { gap };
        let y_desc_block = if has_y_desc { desc_h + gap } else { 0 };

        // The label areas depend on the tick labels, which depend on the
        // ranges, which (with equal aspect, or headroom for the legend)
        // depend on the plot size: grow the areas until the labels fit, then
        // keep the ranges of that size.
        let mut y_label_w = text_size(tick_px, "0.0")?.0;
        let mut margin_right = metrics.px(12.0);
        let mut round = 0;
        loop {
            let y_area = y_desc_block + y_label_w + metrics.label_dist() + metrics.px(2.0);
            let plot_w = width
                .checked_sub(margin_left + margin_right + y_area)
                .filter(|w| *w >= MIN_PLOT_PX)
                .ok_or_else(too_small)?;
            let plot_h = height
                .checked_sub(margin_top + margin_bottom + x_area)
                .filter(|h| *h >= MIN_PLOT_PX)
                .ok_or_else(too_small)?;
            // plotters maps a range onto (pixels - 1) steps.
            let span_px = (f64::from(plot_w - 1), f64::from(plot_h - 1));
            let (x_range, y_range) = if chart.equal_aspect {
                let (x, y) = equalize(base_x, base_y, span_px);
                (check_range(Axis::X, x)?, check_range(Axis::Y, y)?)
            } else {
                (base_x, base_y)
            };
            let mut layout = Layout {
                metrics,
                margin_top,
                margin_right,
                margin_bottom,
                margin_left,
                x_area,
                y_area,
                plot_w,
                plot_h,
                x_range,
                y_range,
                x_labels: (plot_w / metrics.px(80.0)).clamp(2, 12) as usize,
                y_labels: (plot_h / metrics.px(45.0)).clamp(2, 12) as usize,
                x_format: TickFormat::Fixed(0),
                y_format: TickFormat::Fixed(0),
                legend: None,
            };
            layout.place_legend(chart)?;

            let x_ticks = ticks(layout.x_range, layout.x_labels);
            let y_ticks = ticks(layout.y_range, layout.y_labels);
            layout.x_format = TickFormat::for_ticks(&x_ticks);
            layout.y_format = TickFormat::for_ticks(&y_ticks);
            let mut need_y_label_w = 0;
            for &t in &y_ticks {
                let label = layout.y_format.format(t);
                need_y_label_w = need_y_label_w.max(text_size(tick_px, &label)?.0);
            }
            let need_margin_right = match x_ticks.last() {
                Some(&t) => {
                    let label = layout.x_format.format(t);
                    (text_size(tick_px, &label)?.0 / 2 + metrics.px(4.0)).max(metrics.px(12.0))
                }
                None => metrics.px(12.0),
            };
            let fits = need_y_label_w <= y_label_w && need_margin_right <= margin_right;
            round += 1;
            if fits || round >= 6 {
                return Ok(layout);
            }
            y_label_w = y_label_w.max(need_y_label_w);
            margin_right = margin_right.max(need_margin_right);
        }
    }

    /// Picks the legend corner covering the least data. When every corner
    /// covers some and the y range is automatic (and free to change, i.e.
    /// not equal-aspect), raises the top of the y range so that the data
    /// stays under an upper legend.
    fn place_legend(&mut self, chart: &Chart) -> Result<(), FigureError> {
        let entries = legend_entries(chart, self.y_range);
        if entries.is_empty() {
            self.legend = None;
            return Ok(());
        }
        let m = self.metrics;
        let font = text_style(m.legend_font_px());
        let mut text = MultiLineText::<(i32, i32), &str>::new((0, 0), &font);
        for (label, _) in &entries {
            text.push_line(label.as_str());
        }
        let (tw, th) = text.estimate_dimension().map_err(draw_err)?;
        let margin = m.legend_margin() as i32;
        let size = (tw + m.legend_area() as i32 + 2 * margin, th + 2 * margin);

        let (mut corner, covered) = best_corner(self, size, &coverage_samples(chart, self)?);
        let span = f64::from(self.plot_h - 1);
        let band = f64::from(size.1 + 5 + 2 * m.px(4.0) as i32);
        if covered > 0 && chart.y_range.is_none() && !chart.equal_aspect && band <= span / 2.0 {
            let (lo, hi) = self.y_range;
            let raised = (lo, lo + (hi - lo) * span / (span - band));
            if usable(raised.0, raised.1) {
                self.y_range = raised;
                corner = best_corner(self, size, &coverage_samples(chart, self)?).0;
            }
        }
        self.legend = Some(Legend {
            entries,
            size,
            corner,
        });
        Ok(())
    }

    /// Pixel position inside the plotting area (origin top left), computed
    /// exactly as plotters maps a coordinate.
    fn to_px(&self, (x, y): (f64, f64)) -> (i32, i32) {
        (
            map_like_plotters(x, self.x_range, (0, self.plot_w as i32 - 1)),
            map_like_plotters(y, self.y_range, (self.plot_h as i32 - 1, 0)),
        )
    }

    fn shows_hline(&self, h: &HLine) -> bool {
        h.y.is_finite() && (self.y_range.0..=self.y_range.1).contains(&h.y)
    }
}

/// `RangedCoordf64::map` of plotters 0.3.7, for ranges already checked
/// usable (non-degenerate).
fn map_like_plotters(v: f64, (lo, hi): (f64, f64), limit: (i32, i32)) -> i32 {
    let logic = (v - lo) / (hi - lo);
    let actual = limit.1 - limit.0;
    if actual == 0 {
        return limit.1;
    }
    if actual > 0 {
        limit.0 + (f64::from(actual) * logic + 1e-3).floor() as i32
    } else {
        limit.0 + (f64::from(actual) * logic - 1e-3).ceil() as i32
    }
}

// ---------------------------------------------------------------------------
// Geometry: splitting at non-finite points, clipping, thinning
// ---------------------------------------------------------------------------

/// Liang–Barsky: the part of segment `p`–`q` inside the box, if any. An end
/// inside the box is returned unchanged (bit for bit).
fn clip_segment(p: Point, q: Point, xr: (f64, f64), yr: (f64, f64)) -> Option<(Point, Point)> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (den, num) in [
        (-dx, p.0 - xr.0),
        (dx, xr.1 - p.0),
        (-dy, p.1 - yr.0),
        (dy, yr.1 - p.1),
    ] {
        if den == 0.0 {
            if num < 0.0 {
                return None;
            }
        } else {
            let r = num / den;
            if den < 0.0 {
                if r > t1 {
                    return None;
                }
                t0 = t0.max(r);
            } else {
                if r < t0 {
                    return None;
                }
                t1 = t1.min(r);
            }
        }
    }
    let at = |t: f64, end: Point| {
        if t == 0.0 {
            p
        } else if t == 1.0 {
            end
        } else {
            (
                (p.0 + t * dx).clamp(xr.0, xr.1),
                (p.1 + t * dy).clamp(yr.0, yr.1),
            )
        }
    };
    Some((at(t0, q), at(t1, q)))
}

/// The visible polylines of `points`: split at non-finite points, clipped
/// to the layout's ranges, and thinned to one vertex per pixel.
fn visible_polylines(points: &[Point], layout: &Layout) -> Vec<Vec<Point>> {
    let mut lines: Vec<Vec<Point>> = Vec::new();
    let mut current: Vec<Point> = Vec::new();
    let mut flush = |current: &mut Vec<Point>| {
        if current.len() >= 2 {
            lines.push(std::mem::take(current));
        } else {
            current.clear();
        }
    };
    let mut previous: Option<Point> = None;
    for &point in points {
        if !(point.0.is_finite() && point.1.is_finite()) {
            flush(&mut current);
            previous = None;
            continue;
        }
        if let Some(p) = previous {
            match clip_segment(p, point, layout.x_range, layout.y_range) {
                Some((a, b)) => {
                    if current.last() != Some(&a) {
                        flush(&mut current);
                        current.push(a);
                    }
                    current.push(b);
                }
                None => flush(&mut current),
            }
        }
        previous = Some(point);
    }
    flush(&mut current);
    for line in &mut lines {
        thin(line, layout);
    }
    lines.retain(|line| line.len() >= 2);
    lines
}

/// Drops vertices that land on the same pixel as the vertex kept before
/// them: plotters would draw exactly the same picture, with less SVG.
fn thin(line: &mut Vec<Point>, layout: &Layout) {
    let mut last_px = None;
    line.retain(|&p| {
        let px = layout.to_px(p);
        let keep = last_px != Some(px);
        last_px = Some(px);
        keep
    });
}

// ---------------------------------------------------------------------------
// Legend
// ---------------------------------------------------------------------------

#[derive(Debug, Clone, Copy, PartialEq)]
enum LegendIcon {
    Line { color: RGBColor, dashed: bool },
    HLine { dash: (f64, f64) },
    Marker { filled: bool },
}

/// Inside corners of the plot, in order of preference.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Corner {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
}

impl Corner {
    const ALL: [Corner; 4] = [
        Corner::UpperRight,
        Corner::UpperLeft,
        Corner::LowerRight,
        Corner::LowerLeft,
    ];

    fn position(self) -> SeriesLabelPosition {
        match self {
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
        }
    }

    /// Top-left pixel of a `size` box here, as plotters'
    /// `layout_label_area` places it (5 px inset).
    fn origin(self, size: (i32, i32), plot: (i32, i32)) -> (i32, i32) {
        let x = match self {
            Corner::UpperRight | Corner::LowerRight => plot.0 - size.0 - 5,
            Corner::UpperLeft | Corner::LowerLeft => 5,
        };
        let y = match self {
            Corner::UpperRight | Corner::UpperLeft => 5,
            Corner::LowerRight | Corner::LowerLeft => plot.1 - size.1 - 5,
        };
        (x, y)
    }
}

/// Legend entries: labelled series, shown reference lines, then the marker
/// kinds present.
fn legend_entries(chart: &Chart, y_range: (f64, f64)) -> Vec<(String, LegendIcon)> {
    let mut entries = Vec::new();
    for s in &chart.series {
        if !s.label.trim().is_empty() {
            let icon = LegendIcon::Line {
                color: palette(s.color),
                dashed: s.dashed,
            };
            entries.push((clean_text(s.label.trim()), icon));
        }
    }
    for (i, h) in chart.hlines.iter().enumerate() {
        let shown = h.y.is_finite() && (y_range.0..=y_range.1).contains(&h.y);
        if shown && !h.label.trim().is_empty() {
            let icon = LegendIcon::HLine {
                dash: HLINE_DASHES[i % HLINE_DASHES.len()],
            };
            entries.push((clean_text(h.label.trim()), icon));
        }
    }
    let finite = |m: &&Marker| m.x.is_finite() && m.y.is_finite();
    if chart.markers.iter().filter(finite).any(|m| m.filled) {
        entries.push((
            "kept candidate".to_owned(),
            LegendIcon::Marker { filled: true },
        ));
    }
    if chart.markers.iter().filter(finite).any(|m| !m.filled) {
        entries.push((
            "excluded candidate".to_owned(),
            LegendIcon::Marker { filled: false },
        ));
    }
    entries
}

/// The corner whose legend box covers the fewest `samples` (earlier corners
/// win ties), with that count.
fn best_corner(layout: &Layout, size: (i32, i32), samples: &[(i32, i32)]) -> (Corner, usize) {
    let plot = (layout.plot_w as i32, layout.plot_h as i32);
    let pad = layout.metrics.px(4.0) as i32;
    let mut best = (Corner::UpperRight, usize::MAX);
    for corner in Corner::ALL {
        let (x0, y0) = corner.origin(size, plot);
        let covered = samples
            .iter()
            .filter(|(x, y)| {
                (x0 - pad..=x0 + size.0 + pad).contains(x)
                    && (y0 - pad..=y0 + size.1 + pad).contains(y)
            })
            .count();
        if covered < best.1 {
            best = (corner, covered);
        }
    }
    best
}

/// Where a marker's label goes: above right of the point, flipped left or
/// below near the plot edges.
struct LabelPlace {
    /// Anchor offset from the marker centre, in pixels.
    offset: (i32, i32),
    anchor: Pos,
    /// The label's estimated box (top left, bottom right) in plot pixels.
    bounds: ((i32, i32), (i32, i32)),
}

fn label_place(layout: &Layout, (px, py): (i32, i32), (tw, th): (i32, i32)) -> LabelPlace {
    let m = layout.metrics;
    let off = (m.marker_radius() + m.px(2.0)) as i32;
    let right = px + off + tw <= layout.plot_w as i32;
    let above = py - off - th >= 0;
    let (dx, h_pos, x0) = if right {
        (off, HPos::Left, px + off)
    } else {
        (-off, HPos::Right, px - off - tw)
    };
    let (dy, v_pos, y0) = if above {
        (-off, VPos::Bottom, py - off - th)
    } else {
        (off, VPos::Top, py + off)
    };
    LabelPlace {
        offset: (dx, dy),
        anchor: Pos::new(h_pos, v_pos),
        bounds: ((x0, y0), (x0 + tw, y0 + th)),
    }
}

/// A marker's label text, if it has a non-blank one.
fn marker_label(marker: &Marker) -> Option<String> {
    let label = clean_text(marker.label.as_deref()?.trim());
    (!label.is_empty()).then_some(label)
}

/// Markers that are drawn: finite and inside the ranges.
fn shown_markers<'c>(chart: &'c Chart, layout: &Layout) -> impl Iterator<Item = &'c Marker> {
    let (xr, yr) = (layout.x_range, layout.y_range);
    chart.markers.iter().filter(move |m| {
        m.x.is_finite()
            && m.y.is_finite()
            && (xr.0..=xr.1).contains(&m.x)
            && (yr.0..=yr.1).contains(&m.y)
    })
}

/// Pixels (inside the plotting area) that carry ink: along the lines every
/// few pixels, around markers and over their labels.
fn coverage_samples(chart: &Chart, layout: &Layout) -> Result<Vec<(i32, i32)>, FigureError> {
    let mut samples = Vec::new();
    for h in chart.hlines.iter().filter(|h| layout.shows_hline(h)) {
        let line = [(layout.x_range.0, h.y), (layout.x_range.1, h.y)];
        sample_polyline(&line, layout, &mut samples);
    }
    for s in &chart.series {
        for line in visible_polylines(&s.points, layout) {
            sample_polyline(&line, layout, &mut samples);
        }
    }
    let r = layout.metrics.marker_radius() as i32;
    let font_px = layout.metrics.marker_font_px();
    for marker in shown_markers(chart, layout) {
        let (px, py) = layout.to_px((marker.x, marker.y));
        for dx in [-r, 0, r] {
            for dy in [-r, 0, r] {
                samples.push((px + dx, py + dy));
            }
        }
        if let Some(label) = marker_label(marker) {
            let (tw, th) = text_size(font_px, &label)?;
            let ((x0, y0), (x1, y1)) = label_place(layout, (px, py), (tw as i32, th as i32)).bounds;
            for x in [x0, (x0 + x1) / 2, x1] {
                for y in [y0, y1] {
                    samples.push((x, y));
                }
            }
        }
    }
    Ok(samples)
}

/// Pixels along a polyline, every few pixels.
fn sample_polyline(line: &[Point], layout: &Layout, out: &mut Vec<(i32, i32)>) {
    let step = f64::from(layout.metrics.px(3.0));
    let px: Vec<(i32, i32)> = line.iter().map(|&p| layout.to_px(p)).collect();
    if let Some(&first) = px.first() {
        out.push(first);
    }
    for pair in px.windows(2) {
        let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
        let (dx, dy) = (f64::from(x1 - x0), f64::from(y1 - y0));
        let n = (dx.hypot(dy) / step).ceil().clamp(1.0, 4096.0) as i32;
        for k in 1..=n {
            let t = f64::from(k) / f64::from(n);
            out.push((x0 + (dx * t).round() as i32, y0 + (dy * t).round() as i32));
        }
    }
}

// ---------------------------------------------------------------------------
// Drawing
// ---------------------------------------------------------------------------

type Root<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// Draws the whole chart on `root`; returns the plotting area's size.
fn draw(chart: &Chart, layout: &Layout, root: &Root<'_>) -> Result<(u32, u32), FigureError> {
    let m = layout.metrics;
    root.fill(&WHITE).map_err(draw_err)?;

    let mut cc = ChartBuilder::on(root)
        .margin_top(layout.margin_top)
        .margin_right(layout.margin_right)
        .margin_bottom(layout.margin_bottom)
        .margin_left(layout.margin_left)
        .x_label_area_size(layout.x_area)
        .y_label_area_size(layout.y_area)
        .build_cartesian_2d(
            layout.x_range.0..layout.x_range.1,
            layout.y_range.0..layout.y_range.1,
        )
        .map_err(draw_err)?;
    let plot_dims = cc.plotting_area().dim_in_pixel();

    // Axes, grid and tick labels.
    let x_fmt = |v: &f64| layout.x_format.format(*v);
    let y_fmt = |v: &f64| layout.y_format.format(*v);
    let x_desc = clean_text(chart.x_label.trim());
    let y_desc = clean_text(chart.y_label.trim());
    {
        let mut mesh = cc.configure_mesh();
        mesh.x_labels(layout.x_labels)
            .y_labels(layout.y_labels)
            .max_light_lines(0)
            .bold_line_style(MESH_COLOR.stroke_width(1))
            .axis_style(BLACK.stroke_width(1))
            .set_all_tick_mark_size(m.tick_size())
            .label_style(text_style(m.tick_font_px()))
            .axis_desc_style(text_style(m.desc_font_px()))
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt);
        if !x_desc.is_empty() {
            mesh.x_desc(x_desc);
        }
        if !y_desc.is_empty() {
            mesh.y_desc(y_desc);
        }
        mesh.draw().map_err(draw_err)?;
    }

    // Reference lines, under everything else.
    let hline_width = m.hline_width();
    for (i, h) in chart.hlines.iter().enumerate() {
        if !layout.shows_hline(h) {
            continue;
        }
        let line = vec![(layout.x_range.0, h.y), (layout.x_range.1, h.y)];
        let (dash, gap) = m.dash(HLINE_DASHES[i % HLINE_DASHES.len()]);
        let style = HLINE_COLOR.stroke_width(hline_width);
        cc.draw_series(DashedLineSeries::new(line, dash, gap, style))
            .map_err(draw_err)?;
    }

    // Lines.
    let line_width = m.line_width();
    let (dash, gap) = m.dash(SERIES_DASH);
    for s in &chart.series {
        let style = palette(s.color).stroke_width(line_width);
        for line in visible_polylines(&s.points, layout) {
            if s.dashed {
                cc.draw_series(DashedLineSeries::new(line, dash, gap, style))
                    .map_err(draw_err)?;
            } else {
                cc.draw_series(LineSeries::new(line, style))
                    .map_err(draw_err)?;
            }
        }
    }

    // Markers, then their labels on top.
    let radius = m.marker_radius();
    let marker_stroke = m.px(2.0);
    for marker in shown_markers(chart, layout) {
        let color = palette(marker.color);
        let style = if marker.filled {
            color.filled()
        } else {
            color.stroke_width(marker_stroke)
        };
        cc.draw_series(std::iter::once(
            EmptyElement::at((marker.x, marker.y)) + Circle::new((0, 0), radius, style),
        ))
        .map_err(draw_err)?;
    }
    let marker_font = m.marker_font_px();
    for marker in shown_markers(chart, layout) {
        let Some(label) = marker_label(marker) else {
            continue;
        };
        let (tw, th) = text_size(marker_font, &label)?;
        let at = layout.to_px((marker.x, marker.y));
        let place = label_place(layout, at, (tw as i32, th as i32));
        let style = text_style(marker_font).pos(place.anchor);
        cc.draw_series(std::iter::once(
            EmptyElement::at((marker.x, marker.y)) + Text::new(label, place.offset, style),
        ))
        .map_err(draw_err)?;
    }

    // Legend: labelled empty series, in legend order (series, reference
    // lines, markers), then the box.
    if let Some(legend) = &layout.legend {
        let icon = m.legend_icon() as i32;
        for (label, kind) in &legend.entries {
            let anno = cc
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
                .map_err(draw_err)?;
            anno.label(label.clone());
            match *kind {
                LegendIcon::Line { color, dashed } => {
                    let style = color.stroke_width(line_width);
                    if dashed {
                        anno.legend(move |(x, y)| {
                            DashedPathElement::new(vec![(x, y), (x + icon, y)], dash, gap, style)
                        });
                    } else {
                        anno.legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + icon, y)], style)
                        });
                    }
                }
                LegendIcon::HLine { dash: pattern } => {
                    let (d, g) = m.dash(pattern);
                    let style = HLINE_COLOR.stroke_width(hline_width);
                    anno.legend(move |(x, y)| {
                        DashedPathElement::new(vec![(x, y), (x + icon, y)], d, g, style)
                    });
                }
                LegendIcon::Marker { filled } => {
                    let style: ShapeStyle = if filled {
                        BLACK.filled()
                    } else {
                        BLACK.stroke_width(marker_stroke)
                    };
                    anno.legend(move |(x, y)| Circle::new((x + icon / 2, y), radius, style));
                }
            }
        }
        cc.configure_series_labels()
            .position(legend.corner.position())
            .margin(m.legend_margin())
            .legend_area_size(m.legend_area())
            .label_font(text_style(m.legend_font_px()))
            .background_style(WHITE.mix(0.85))
            .border_style(LEGEND_BORDER)
            .draw()
            .map_err(draw_err)?;
    }

    Ok(plot_dims)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Chart {
        Chart {
            x_label: "Roll number".to_owned(),
            y_label: "Vehicle speed (mph)".to_owned(),
            series: vec![
                Series {
                    label: "Lower bound".to_owned(),
                    points: vec![(0.0, 30.0), (1.0, 35.5), (2.0, 41.25), (3.0, 44.0)],
                    color: 0,
                    dashed: false,
                },
                Series {
                    label: "Upper bound".to_owned(),
                    points: vec![(0.0, 40.0), (1.5, 48.0), (3.0, 52.0)],
                    color: 1,
                    dashed: true,
                },
            ],
            markers: vec![
                Marker {
                    label: Some("U2+".to_owned()),
                    x: 1.0,
                    y: 35.5,
                    color: 2,
                    filled: true,
                },
                Marker {
                    label: Some("L3".to_owned()),
                    x: 2.0,
                    y: 41.25,
                    color: 3,
                    filled: false,
                },
            ],
            hlines: vec![HLine {
                label: "Documented rest position".to_owned(),
                y: 45.0,
            }],
            x_range: None,
            y_range: None,
            width: 640,
            height: 360,
            equal_aspect: false,
        }
    }

    fn empty(width: u32, height: u32) -> Chart {
        Chart {
            x_label: "Horizontal distance (m)".to_owned(),
            y_label: "Height (m)".to_owned(),
            series: vec![],
            markers: vec![],
            hlines: vec![],
            x_range: None,
            y_range: None,
            width,
            height,
            equal_aspect: false,
        }
    }

    fn trajectory() -> Chart {
        let points = (0..=200)
            .map(|i| {
                let t = f64::from(i) * 0.01;
                (12.0 * t, 1.2 + 3.0 * t - 4.905 * t * t)
            })
            .collect();
        Chart {
            series: vec![Series {
                label: "Occupant trajectory".to_owned(),
                points,
                color: 0,
                dashed: false,
            }],
            equal_aspect: true,
            ..empty(640, 360)
        }
    }

    /// Text of every `<text>` element, in order.
    fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .map(|chunk| {
                let body = &chunk[chunk.find('>').unwrap() + 1..];
                body[..body.find("</text>").unwrap()].trim().to_owned()
            })
            .collect()
    }

    #[test]
    fn svg_has_axis_titles_legend_and_closing_tag() {
        let svg = render_svg(&sample()).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..40]);
        assert!(svg.trim_end().ends_with("</svg>"));
        let texts = texts(&svg);
        for expected in [
            "Roll number",
            "Vehicle speed (mph)",
            "Lower bound",
            "Upper bound",
            "Documented rest position",
            "kept candidate",
            "excluded candidate",
            "U2+",
            "L3",
        ] {
            assert!(
                texts.iter().any(|t| t == expected),
                "{expected:?} not in {texts:?}"
            );
        }
        // Generic family, clean font sizes (14 px ticks, 16 px titles).
        assert!(svg.contains(r#"font-family="sans-serif""#));
        assert!(svg.contains(r#"font-size="14""#));
        assert!(svg.contains(r#"font-size="16""#));
        assert!(!svg.contains("font-size=\"14.0"));
        // Okabe–Ito colours, not plotters' defaults.
        assert!(svg.contains("#0072B2") && svg.contains("#D55E00"));
    }

    #[test]
    fn legend_has_no_marker_entries_without_markers() {
        let chart = Chart {
            markers: vec![],
            ..sample()
        };
        let svg = render_svg(&chart).unwrap();
        assert!(svg.contains(">\nLower bound\n</text>"));
        assert!(!svg.contains("candidate"));
    }

    #[test]
    fn only_present_marker_kinds_are_in_the_legend() {
        let mut chart = sample();
        chart.markers.retain(|m| m.filled);
        let svg = render_svg(&chart).unwrap();
        assert!(svg.contains("kept candidate"));
        assert!(!svg.contains("excluded candidate"));
    }

    #[test]
    fn renders_are_byte_identical() {
        for chart in [sample(), trajectory(), empty(640, 360)] {
            assert_eq!(render_svg(&chart).unwrap(), render_svg(&chart).unwrap());
        }
    }

    #[test]
    fn tick_labels_use_one_format_per_axis() {
        let svg = render_svg(&sample()).unwrap();
        let texts = texts(&svg);
        // x from -0.15 to 3.15 in whole rolls, y in steps of 5 mph.
        for expected in ["0", "1", "2", "3", "30", "35", "50"] {
            assert!(
                texts.iter().any(|t| t == expected),
                "{expected} not in {texts:?}"
            );
        }
        // Finer steps get decimals, the same number for every label.
        let chart = Chart {
            x_range: Some((0.0, 1.0)),
            ..sample()
        };
        let texts = super::tests::texts(&render_svg(&chart).unwrap());
        for expected in ["0.0", "0.2", "1.0"] {
            assert!(
                texts.iter().any(|t| t == expected),
                "{expected} not in {texts:?}"
            );
        }
        assert!(
            !texts
                .iter()
                .any(|t| t.starts_with("-0") && t.trim_start_matches(['-', '0', '.']).is_empty())
        );
    }

    #[test]
    fn non_finite_values_are_never_written() {
        let mut chart = sample();
        chart.series[0].points.insert(2, (f64::NAN, 3.0));
        chart.series[0].points.push((4.0, f64::INFINITY));
        chart.series[1]
            .points
            .insert(1, (f64::NEG_INFINITY, f64::NAN));
        chart.markers.push(Marker {
            label: Some("bad".to_owned()),
            x: f64::NAN,
            y: 1.0,
            color: 0,
            filled: false,
        });
        chart.hlines.push(HLine {
            label: "bad line".to_owned(),
            y: f64::INFINITY,
        });
        let svg = render_svg(&chart).unwrap();
        let lower = svg.to_lowercase();
        assert!(!lower.contains("nan") && !lower.contains("inf"), "{svg}");
        assert!(!svg.contains("bad"));
        // The finite data still fixes the ranges as before.
        let clean = render_svg(&sample()).unwrap();
        assert_eq!(
            Layout::compute(&chart).unwrap().x_range,
            Layout::compute(&sample()).unwrap().x_range
        );
        assert_ne!(svg, clean, "the NaN must break the line");
    }

    #[test]
    fn all_non_finite_data_renders_like_no_data() {
        let mut chart = empty(640, 360);
        chart.series.push(Series {
            label: "nothing".to_owned(),
            points: vec![(f64::NAN, f64::NAN), (f64::INFINITY, 1.0)],
            color: 9,
            dashed: true,
        });
        let svg = render_svg(&chart).unwrap();
        assert!(!svg.to_lowercase().contains("nan"));
        assert!(svg.contains("nothing"));
    }

    #[test]
    fn empty_chart_still_draws_axes() {
        let svg = render_svg(&empty(640, 360)).unwrap();
        assert!(svg.starts_with("<svg"));
        let texts = texts(&svg);
        assert!(texts.iter().any(|t| t == "Height (m)"));
        assert!(texts.iter().any(|t| t == "0.0") && texts.iter().any(|t| t == "1.0"));
        // No legend without entries.
        assert!(!svg.contains(r#"opacity="0.85""#));
        // Odd sizes and missing titles must not panic either.
        for (w, h) in [(1, 1), (80, 60), (200, 120), (16_384, 50), (3000, 2000)] {
            let mut chart = empty(w, h);
            chart.x_label.clear();
            let _ = render_svg(&chart);
            chart.equal_aspect = true;
            let _ = render_svg(&chart);
        }
    }

    #[test]
    fn zero_or_huge_size_is_rejected() {
        for (w, h) in [(0, 360), (640, 0), (0, 0), (MAX_SIDE + 1, 360)] {
            assert!(
                matches!(
                    render_svg(&empty(w, h)),
                    Err(FigureError::InvalidSize { .. })
                ),
                "{w}x{h}"
            );
        }
        assert!(matches!(
            render_svg(&empty(60, 40)),
            Err(FigureError::TooSmall { .. })
        ));
    }

    #[test]
    fn unusable_ranges_are_rejected() {
        let bad = [
            (1.0, 1.0),
            (2.0, 1.0),
            (f64::NAN, 1.0),
            (0.0, f64::INFINITY),
            (-f64::MAX, f64::MAX),
            (1e15, 1e15 + 0.125),
        ];
        for range in bad {
            let chart = Chart {
                x_range: Some(range),
                ..sample()
            };
            assert!(
                matches!(
                    render_svg(&chart),
                    Err(FigureError::InvalidRange { axis: Axis::X, .. })
                ),
                "{range:?}"
            );
        }
        // Data spanning more than f64 can subtract is an error, not a panic.
        let mut chart = empty(640, 360);
        chart.markers.push(Marker {
            label: None,
            x: -f64::MAX,
            y: 0.0,
            color: 0,
            filled: true,
        });
        chart.markers.push(Marker {
            label: None,
            x: f64::MAX,
            y: 0.0,
            color: 0,
            filled: true,
        });
        assert!(matches!(
            render_svg(&chart),
            Err(FigureError::InvalidRange { .. })
        ));
    }

    #[test]
    fn degenerate_data_gets_a_small_range() {
        let mut chart = empty(640, 360);
        chart.series.push(Series {
            label: "constant".to_owned(),
            points: vec![(2.0, 5.0), (2.0, 5.0)],
            color: 0,
            dashed: false,
        });
        let layout = Layout::compute(&chart).unwrap();
        assert!(layout.x_range.0 < 2.0 && 2.0 < layout.x_range.1);
        assert!(layout.y_range.0 < 5.0 && 5.0 < layout.y_range.1);
        render_svg(&chart).unwrap();
    }

    #[test]
    fn equal_aspect_gives_equal_units_per_pixel() {
        for chart in [
            trajectory(),
            Chart {
                width: 400,
                height: 600,
                ..trajectory()
            },
            Chart {
                x_range: Some((0.0, 1.0)),
                y_range: Some((0.0, 100.0)),
                ..trajectory()
            },
        ] {
            let layout = Layout::compute(&chart).unwrap();
            let ux = (layout.x_range.1 - layout.x_range.0) / f64::from(layout.plot_w - 1);
            let uy = (layout.y_range.1 - layout.y_range.0) / f64::from(layout.plot_h - 1);
            assert!((ux - uy).abs() <= 1e-9 * ux.max(uy), "{ux} vs {uy}");
            // The data (or explicit range) is still fully inside.
            let fit = Layout::compute(&Chart {
                equal_aspect: false,
                ..chart.clone()
            })
            .unwrap();
            assert!(layout.x_range.0 <= fit.x_range.0 && fit.x_range.1 <= layout.x_range.1);
            assert!(layout.y_range.0 <= fit.y_range.0 && fit.y_range.1 <= layout.y_range.1);
            // render_svg checks plotters built exactly the assumed plot area.
            render_svg(&chart).unwrap();
        }
    }

    #[test]
    fn lines_are_clipped_to_explicit_ranges() {
        let chart = Chart {
            x_range: Some((0.5, 2.5)),
            y_range: Some((32.0, 50.0)),
            ..sample()
        };
        let layout = Layout::compute(&chart).unwrap();
        let lines = visible_polylines(&chart.series[0].points, &layout);
        assert!(!lines.is_empty());
        for p in lines.iter().flatten() {
            let inside = (layout.x_range.0..=layout.x_range.1).contains(&p.0)
                && (layout.y_range.0..=layout.y_range.1).contains(&p.1);
            assert!(inside, "{p:?} outside");
        }
        render_svg(&chart).unwrap();
    }

    #[test]
    fn clip_keeps_inside_ends_exactly() {
        let (p, q) = ((0.1, 0.2), (0.7, 0.3));
        assert_eq!(clip_segment(p, q, (0.0, 1.0), (0.0, 1.0)), Some((p, q)));
        assert_eq!(
            clip_segment((2.0, 2.0), (3.0, 3.0), (0.0, 1.0), (0.0, 1.0)),
            None
        );
        let (a, b) = clip_segment((-1.0, 0.5), (2.0, 0.5), (0.0, 1.0), (0.0, 1.0)).unwrap();
        assert_eq!((a, b), ((0.0, 0.5), (1.0, 0.5)));
    }

    #[test]
    fn labels_are_escaped_and_control_characters_dropped() {
        let mut chart = sample();
        chart.series[0].label = "a < b & \"c\"\u{0}\nΔv (m/s²)".to_owned();
        let svg = render_svg(&chart).unwrap();
        assert!(
            svg.contains("a &lt; b &amp; &quot;c&quot;  Δv (m/s²)"),
            "{svg}"
        );
        assert!(!svg.contains('\u{0}'));
    }

    #[test]
    fn tick_formats() {
        assert_eq!(
            TickFormat::for_ticks(&[0.0, 0.5, 1.0]),
            TickFormat::Fixed(1)
        );
        assert_eq!(TickFormat::for_ticks(&[10.0, 20.0]), TickFormat::Fixed(0));
        assert_eq!(
            TickFormat::for_ticks(&[0.1, 0.30000000000000004 - 0.1]),
            TickFormat::Fixed(1)
        );
        assert_eq!(TickFormat::Fixed(1).format(-1e-17), "0.0");
        assert_eq!(TickFormat::Fixed(0).format(0.0), "0");
        assert_eq!(TickFormat::Fixed(1).format(-0.04), "0.0");
        assert_eq!(TickFormat::Fixed(2).format(0.30000000000000004), "0.30");
        assert_eq!(
            TickFormat::for_ticks(&[2e7, 4e7]),
            TickFormat::Scientific(0)
        );
        assert_eq!(TickFormat::Scientific(0).format(2e7), "2e7");
    }

    #[test]
    fn palette_wraps_around() {
        assert_eq!(palette(0), palette(PALETTE.len()));
        let chart = Chart {
            series: vec![Series {
                label: "wrapped".to_owned(),
                points: vec![(0.0, 0.0), (1.0, 1.0)],
                color: usize::MAX,
                dashed: false,
            }],
            ..empty(640, 360)
        };
        render_svg(&chart).unwrap();
    }

    fn zigzag() -> Chart {
        Chart {
            series: vec![
                Series {
                    label: "Zigzag with a long legend label".to_owned(),
                    points: vec![(0.0, 0.0), (1.0, 10.0), (2.0, 0.0), (3.0, 10.0)],
                    color: 0,
                    dashed: false,
                },
                Series {
                    label: "Flat reference series".to_owned(),
                    points: vec![(0.0, 5.0), (3.0, 5.0)],
                    color: 2,
                    dashed: true,
                },
            ],
            ..empty(640, 360)
        }
    }

    #[test]
    fn legend_gets_headroom_when_every_corner_has_data() {
        let chart = zigzag();
        let layout = Layout::compute(&chart).unwrap();
        let legend = layout.legend.as_ref().unwrap();
        let samples = coverage_samples(&chart, &layout).unwrap();
        assert_eq!(best_corner(&layout, legend.size, &samples).1, 0);
        assert!(matches!(
            legend.corner,
            Corner::UpperRight | Corner::UpperLeft
        ));
        // The data is all still in range; only the top moved.
        let (x_extent, y_extent) = data_extents(&chart);
        assert_eq!(layout.y_range.0, fitted(y_extent).0);
        assert!(layout.y_range.1 > fitted(y_extent).1, "{layout:?}");
        assert_eq!(layout.x_range, fitted(x_extent));
        // Explicit ranges are never changed for the legend.
        let fixed = Chart {
            y_range: Some((0.0, 10.0)),
            ..zigzag()
        };
        assert_eq!(Layout::compute(&fixed).unwrap().y_range, (0.0, 10.0));
    }

    #[test]
    fn legend_prefers_a_free_corner_without_changing_ranges() {
        // Data rising to the upper right leaves the upper left free.
        let chart = Chart {
            series: vec![Series {
                label: "rising".to_owned(),
                points: vec![(0.0, 0.0), (1.0, 1.0), (2.0, 4.0), (3.0, 9.0)],
                color: 0,
                dashed: false,
            }],
            ..empty(640, 360)
        };
        let layout = Layout::compute(&chart).unwrap();
        assert_eq!(layout.legend.as_ref().unwrap().corner, Corner::UpperLeft);
        assert_eq!(layout.y_range, fitted(data_extents(&chart).1));
    }

    #[test]
    fn reference_lines_outside_an_explicit_range_are_left_out() {
        let chart = Chart {
            y_range: Some((25.0, 40.0)),
            ..sample()
        };
        let svg = render_svg(&chart).unwrap();
        assert!(!svg.contains("Documented rest position"));
        assert!(svg.contains("Lower bound"));
    }

    #[test]
    fn font_sizes_print_short() {
        for width in [320, 500, 640, 777, 1000, 1280, 2560] {
            let svg = render_svg(&Chart {
                width,
                height: width / 2,
                ..sample()
            })
            .unwrap();
            for size in svg.split("font-size=\"").skip(1) {
                let size = &size[..size.find('"').unwrap()];
                let decimals = size.split('.').nth(1).map_or(0, str::len);
                assert!(decimals <= 1, "width {width}: font-size=\"{size}\"");
            }
        }
    }
}
