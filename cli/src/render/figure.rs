//! The configuration pictures, drawn with plotters' SVG backend into strings: the stick figure
//! of a posture with the load at the grip (the paper's Fig. 4B), and for a motion the L5/S1
//! compression over time above a strobe of the figure (Fig. 4A). The bodies are drawn by
//! `stick`, the charts set up by `sagittal_validation::svg`; case study 1's Fig. 5 is the
//! harness's (`sagittal_validation::paper::fig5_plot`).

use anyhow::{Context, Result};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use sagittal_model::motion_analysis::continuous::Extremum;
use sagittal_model::motion_analysis::DynamicAnalysis;
use sagittal_model::Kinematics;

use super::stick::{self, Pose};
use crate::units::Units;
use sagittal_validation::svg::{self, TEXT_FONT, TITLE_FONT, Y_LABEL_AREA};

/// The stick figure's height (px); its width follows the body (cropped to it).
const FIGURE_HEIGHT: u32 = 720;
/// Room for the title and the caption over the figure (px).
const FIGURE_HEADER: u32 = 56;
/// At least as wide as the title.
const FIGURE_MIN_WIDTH: u32 = 500;
/// The most frames a strobe shows: enough to read the motion, few enough that each frame
/// stays large.
pub const STROBE_FRAMES: usize = 8;

/// The stick figure of `kinematics` with `load` newtons at the grip, as an SVG document.
/// `caption` goes under the title (compression and limit, say).
pub fn stick_figure_svg(
    kinematics: &Kinematics,
    load: f64,
    caption: &str,
    units: Units,
) -> Result<String> {
    let pose = Pose {
        kinematics,
        load,
        time: None,
    };
    let (width, height) =
        stick::single_size(&pose, FIGURE_HEIGHT - FIGURE_HEADER, FIGURE_MIN_WIDTH);
    // A body wider than the page is drawn smaller rather than cut (the layout takes the
    // smaller of the two scales).
    let width = width.min(MOTION_PLOT_WIDTH);
    svg::render((width, height + FIGURE_HEADER), |root| {
        root.fill(&WHITE).context("drawing the figure")?;
        root.draw(&Text::new(
            "sagittal: configuration (Khalil & Ramadan 1988, Fig. 4B)",
            (10, 8),
            ("sans-serif", TITLE_FONT).into_font(),
        ))?;
        root.draw(&Text::new(
            caption.to_string(),
            (10, 32),
            ("sans-serif", TEXT_FONT).into_font(),
        ))?;
        let (_, body) = root.split_vertically(FIGURE_HEADER);
        stick::draw_in(&body, &[pose], true, units)?;
        Ok(())
    })
}

/// The instants a strobe draws: at most [`STROBE_FRAMES`], evenly spread, the first and the
/// last included.
pub fn strobe_instants(count: usize) -> Vec<usize> {
    match count {
        0 => Vec::new(),
        n if n <= STROBE_FRAMES => (0..n).collect(),
        n => (0..STROBE_FRAMES)
            .map(|k| (k * (n - 1) + (STROBE_FRAMES - 1) / 2) / (STROBE_FRAMES - 1))
            .collect(),
    }
}

/// Draws a legend entry's mark at its x (px).
type LegendMark<'a> = dyn Fn(i32) -> Result<()> + 'a;

/// The width of every time plot (px): inside a 1024 px page with its margins.
pub const MOTION_PLOT_WIDTH: u32 = 1000;

/// What the dynamic mode's plot draws, every figure computed by the command: the compression
/// over the whole motion (not only at the printed instants), the printed instants on it, and
/// the located peak and limit crossings.
pub struct MotionPlot<'a> {
    /// (t s, compression N) through the whole motion, in time order: a fine grid with the
    /// printed instants, the peak's instant and the crossings' among its points.
    pub curve: &'a [(f64, f64)],
    /// The peak over the whole motion (the printout's), N at t s.
    pub peak: Extremum,
    /// The compression limit, N.
    pub limit: f64,
    /// When the compression crosses the limit, s.
    pub crossings: &'a [f64],
    /// The printed instants, for their markers and the strobe.
    pub analysis: &'a DynamicAnalysis,
    pub units: Units,
}

/// The dynamic mode's picture, as an SVG document: the L5/S1 compression over the whole
/// motion with the limit, the printed instants marked on it, the peak and the limit crossings
/// labelled with their times (top), a legend under the chart, and under it a strobe of stick
/// figures at the printed instants, each under its time (the paper's Fig. 4A).
pub fn motion_plot_svg(plot: &MotionPlot) -> Result<String> {
    let instants = &plot.analysis.instants;
    let force = plot.units.force();
    let user = |n: f64| force.to_user(n);
    svg::render((MOTION_PLOT_WIDTH, 820), |root| {
        root.fill(&WHITE).context("drawing the plot")?;
        let (top, bottom) = root.split_vertically(420);
        let (chart_area, legend_area) = top.split_vertically(392);

        let t0 = plot.curve.first().map_or(0.0, |p| p.0);
        let t1 = plot.curve.last().map_or(1.0, |p| p.0).max(t0 + 1e-9);
        let limit = user(plot.limit);
        let c_max = plot
            .curve
            .iter()
            .map(|p| user(p.1))
            .fold(limit.max(user(plot.peak.value)), f64::max)
            * 1.18;
        let c_min = plot.curve.iter().map(|p| user(p.1)).fold(0.0, f64::min);
        let mut chart = svg::builder(
            &chart_area,
            Some("L5/S1 compression over the motion"),
            Y_LABEL_AREA,
        )
        .build_cartesian_2d(t0..t1, c_min..c_max)?;
        svg::axes(&mut chart.configure_mesh())
            .x_desc("t (s)")
            .y_desc(format!("compression ({})", force.symbol))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()?;
        let blue = RGBColor(40, 90, 180);
        let red = RGBColor(200, 40, 40);
        chart.draw_series(LineSeries::new(
            [(t0, limit), (t1, limit)],
            red.stroke_width(2),
        ))?;
        chart.draw_series(LineSeries::new(
            plot.curve.iter().map(|&(t, c)| (t, user(c))),
            blue.stroke_width(2),
        ))?;
        chart.draw_series(
            instants
                .iter()
                .map(|i| Circle::new((i.t, user(i.evaluation.l5s1.compression)), 4, blue.filled())),
        )?;
        let font = ("sans-serif", TEXT_FONT).into_font();
        // The labels stay inside the plot area: anchored on the side of their point that
        // faces the middle of the time axis.
        let middle = 0.5 * (t0 + t1);
        let anchored = |t: f64| {
            if t <= middle {
                Pos::new(HPos::Left, VPos::Bottom)
            } else {
                Pos::new(HPos::Right, VPos::Bottom)
            }
        };
        let nudge = |t: f64| if t <= middle { 8 } else { -8 };
        // The plot area's width in px, to tell whether a label fits on a side.
        let plot_px = f64::from(MOTION_PLOT_WIDTH - Y_LABEL_AREA - 2 * svg::MARGIN);
        for &t in plot.crossings {
            chart.draw_series(std::iter::once(TriangleMarker::new(
                (t, limit),
                6,
                red.filled(),
            )))?;
            // Under the limit line, on the side the curve is not: a curve that falls through
            // the limit runs down to the right, so the text goes left of the crossing (and
            // right for a rising one), unless it would leave the plot that way.
            let text = format!("crosses the limit at t = {t:.4} s");
            let rising = plot
                .curve
                .iter()
                .find(|p| p.0 > t)
                .is_some_and(|p| p.1 > plot.limit);
            let room_px = |to: f64| (to - t).abs() / (t1 - t0) * plot_px;
            let width = stick::text_width(&text) + 12.0;
            let left = matches!(
                (rising, room_px(t0) >= width, room_px(t1) >= width),
                (false, true, _) | (true, _, false)
            );
            let (h_pos, dx) = if left {
                (HPos::Right, -8)
            } else {
                (HPos::Left, 8)
            };
            chart.draw_series(std::iter::once(
                EmptyElement::at((t, limit))
                    + Text::new(
                        text,
                        (dx, 12),
                        TextStyle::from(font.clone()).pos(Pos::new(h_pos, VPos::Top)),
                    ),
            ))?;
        }
        let peak = (plot.peak.t, user(plot.peak.value));
        chart.draw_series(std::iter::once(
            EmptyElement::at(peak)
                + Circle::new((0, 0), 6, BLACK.filled())
                + Text::new(
                    format!(
                        "peak {:.1} {} at t = {:.4} s",
                        peak.1, force.symbol, plot.peak.t
                    ),
                    (nudge(plot.peak.t), -8),
                    TextStyle::from(font.clone()).pos(anchored(plot.peak.t)),
                ),
        ))?;

        // The legend under the chart, one entry after another, so that it covers nothing.
        let mut x = Y_LABEL_AREA as i32;
        let y = 10;
        let entries: [(&LegendMark, String); 4] = [
            (
                &|x| {
                    legend_area.draw(&PathElement::new(
                        vec![(x, y), (x + 22, y)],
                        blue.stroke_width(2),
                    ))?;
                    Ok(())
                },
                format!("compression over the motion ({} points)", plot.curve.len()),
            ),
            (
                &|x| {
                    legend_area.draw(&Circle::new((x + 11, y), 4, blue.filled()))?;
                    Ok(())
                },
                format!("printed instants ({})", instants.len()),
            ),
            (
                &|x| {
                    legend_area.draw(&Circle::new((x + 11, y), 6, BLACK.filled()))?;
                    Ok(())
                },
                "peak".to_string(),
            ),
            (
                &|x| {
                    legend_area.draw(&PathElement::new(
                        vec![(x, y), (x + 22, y)],
                        red.stroke_width(2),
                    ))?;
                    Ok(())
                },
                format!("limit {limit:.1} {}", force.symbol),
            ),
        ];
        for (mark, text) in entries {
            mark(x)?;
            let w = stick::text_width(&text).ceil() as i32;
            legend_area.draw(&Text::new(
                text,
                (x + 28, y),
                TextStyle::from(font.clone()).pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
            x += 28 + w + 24;
        }

        bottom.draw(&Text::new(
            "stick figure at the printed instants, light to dark (Fig. 4A)",
            (14, 4),
            ("sans-serif", TEXT_FONT).into_font(),
        ))?;
        let (_, strobe) = bottom.split_vertically(24);
        let poses: Vec<Pose> = strobe_instants(instants.len())
            .into_iter()
            .map(|n| Pose {
                kinematics: &instants[n].evaluation.kinematics,
                load: instants[n].evaluation.load,
                time: Some(instants[n].t),
            })
            .collect();
        stick::draw_in(&strobe, &poses, false, plot.units)?;
        Ok(())
    })
}
