//! Drawing a laid-out chart with plotters' SVG backend.

use plotters::element::{Circle, DashedPathElement, EmptyElement, PathElement, Text};
use plotters::prelude::{ChartBuilder, DashedLineSeries, DrawingArea, LineSeries, SVGBackend};
use plotters::style::{BLACK, Color, ShapeStyle, WHITE};

use super::layout::*;
use super::style::*;
use super::*;

pub(super) type Root<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// Draws the whole chart on `root`; returns the plotting area's size.
pub(super) fn draw(
    chart: &Chart,
    layout: &Layout,
    root: &Root<'_>,
) -> Result<(u32, u32), FigureError> {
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
