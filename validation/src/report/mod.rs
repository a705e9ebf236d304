//! The human sides of `sagittal validate`'s report: the terminal summary, and the one list of
//! blocks (`document`) that `report.md` (what a reviewer reads first: pass or fail per section
//! and channel, the worst cases as the command lines that reproduce them, the paper's Table 3
//! beside the project's values) and the self-contained `index.html` (the same, with inline SVG
//! plots, plotters' SVG backend into a string) are both rendered from. The plots are drawn
//! here, from the data each figure of the document carries.

use std::fmt::Write as _;

use anyhow::Result;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::crosscheck::metrics::{CaseSeries, Channel};
use crate::crosscheck::suite::{ConvergenceJson, SectionJson, ValidationReport};
use crate::svg;

mod document;
mod html;
mod markdown;
mod results;

pub use document::{document, Block, Figure, Plot, Span};
use document::{replay_verdict, section_result, unit_of, worst_channel};
pub use html::html;
pub use markdown::markdown;
pub use results::{results_document, results_markdown, RESULTS_COMMAND};

/// The lines printed on the terminal.
pub fn summary(r: &ValidationReport) -> String {
    let mut s = String::new();
    for sec in &r.sections {
        let _ = writeln!(
            s,
            "{:<18} {:<10} {:>10}  max relative error {}  {}",
            sec.name,
            sec.probe,
            document::plural(sec.cases, "case"),
            sec.max_relative_error
                .map_or("—".into(), |e| format!("{e:.2e}")),
            section_result(sec)
        );
    }
    if let Some(faults) = &r.faults {
        for f in faults {
            let _ = writeln!(
                s,
                "fault {:<32} {} (error {:.2e}, tolerance {:.0e}); replay: {}",
                f.name,
                if f.detected { "caught" } else { "MISSED" },
                f.error,
                f.tolerance,
                replay_verdict(&f.replay)
            );
        }
    }
    let _ = writeln!(s, "overall: {}", if r.pass { "PASS" } else { "FAIL" });
    s
}

/// One SVG chart as a string.
fn svg(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        draw(&root)?;
        root.present().map_err(err)?;
    }
    Ok(out)
}

/// The sections' colours, in order; the legend is the caption under each plot.
pub(crate) const COLOURS: [RGBColor; 6] = [
    RGBColor(40, 90, 180),
    RGBColor(200, 60, 40),
    RGBColor(40, 150, 70),
    RGBColor(150, 80, 170),
    RGBColor(210, 140, 20),
    RGBColor(90, 90, 90),
];

fn err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("drawing: {e}")
}

/// How a channel's point is marked in the error plot: by its quantity.
#[derive(Clone, Copy, PartialEq)]
enum Marker {
    Fx,
    Fy,
    Moment,
    Other,
}

fn marker_of(channel: &str) -> Marker {
    match channel.rsplit('.').next() {
        Some("fx") => Marker::Fx,
        Some("fy") => Marker::Fy,
        Some("moment") => Marker::Moment,
        _ => Marker::Other,
    }
}

type Chart<'a> = ChartContext<
    'a,
    SVGBackend<'a>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn draw_marker(
    chart: &mut Chart<'_>,
    at: (f64, f64),
    marker: Marker,
    colour: RGBColor,
) -> Result<()> {
    let style = colour.filled();
    match marker {
        Marker::Fx => chart.draw_series(std::iter::once(Circle::new(at, 4, style))),
        Marker::Fy => chart.draw_series(std::iter::once(TriangleMarker::new(at, 5, style))),
        Marker::Moment => {
            chart.draw_series(std::iter::once(Cross::new(at, 4, colour.stroke_width(2))))
        }
        Marker::Other => chart.draw_series(std::iter::once(
            EmptyElement::at(at) + Polygon::new(vec![(0, -5), (5, 0), (0, 5), (-5, 0)], style),
        )),
    }
    .map_err(err)?;
    Ok(())
}

/// The marks that tell series apart: each of [`COLOURS`] with each of these shapes, so that
/// up to 30 series (6 × 5) have a mark of their own; the captions name each series with its
/// glyph and a swatch of its colour.
pub(crate) const SHAPES: [&str; 5] = ["●", "▲", "✕", "◆", "■"];

/// Series `k`'s colour and shape: the colours first, then the next shape.
pub(crate) fn series_style(k: usize) -> (RGBColor, usize) {
    (
        COLOURS[k % COLOURS.len()],
        (k / COLOURS.len()) % SHAPES.len(),
    )
}

/// Draws shape `shape` of [`SHAPES`] at `at`.
fn draw_shape(chart: &mut Chart<'_>, at: (f64, f64), shape: usize, colour: RGBColor) -> Result<()> {
    match shape {
        0 => draw_marker(chart, at, Marker::Fx, colour),
        1 => draw_marker(chart, at, Marker::Fy, colour),
        2 => draw_marker(chart, at, Marker::Moment, colour),
        3 => draw_marker(chart, at, Marker::Other, colour),
        _ => {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(at) + Rectangle::new([(-4, -4), (4, 4)], colour.filled()),
                ))
                .map_err(err)?;
            Ok(())
        }
    }
}

/// The floor of the error plots' log axis: one decade under the smallest non-zero error shown
/// (and at most 1e-17, under f64's round-off at the channels' scale), so that no error sits on
/// it; exact zeros are drawn on it, hollow, marked "= 0" beside them.
fn log_floor(values: impl Iterator<Item = f64>) -> f64 {
    let smallest = values
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold(1e-17, f64::min);
    smallest.log10().floor() - 1.0
}

/// Per section a panel of the largest relative error of each channel on a log axis, a marker
/// per quantity, the section's tolerance drawn across it.
fn channel_plot(sections: &[SectionJson]) -> Result<String> {
    let panel_h = 240u32;
    let n = sections.len().max(1) as u32;
    let floor = log_floor(
        sections
            .iter()
            .flat_map(|s| s.channels.iter().map(|c| c.max_relative_error)),
    );
    svg((960, panel_h * n), |root| {
        let panels = root.split_evenly((n as usize, 1));
        for (k, (sec, area)) in sections.iter().zip(panels.iter()).enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let count = sec.channels.len();
            let names: Vec<String> = sec.channels.iter().map(|c| c.channel.clone()).collect();
            let title = format!("{} ({} probe)", sec.name, sec.probe);
            let mut chart = svg::builder(area, Some(&title), svg::Y_LABEL_AREA)
                .margin_right(30)
                .build_cartesian_2d(-0.5..(count as f64 - 0.5), floor..0.0)
                .map_err(err)?;
            // One label per joint under its first channel, joints told apart by the markers.
            svg::axes(&mut chart.configure_mesh())
                .disable_x_mesh()
                .x_labels(count)
                .x_label_formatter(&|x| {
                    let i = x.round() as usize;
                    let name = names.get(i).map(String::as_str).unwrap_or("");
                    let joint = name.split('.').next().unwrap_or("");
                    let first = i == 0 || names[i - 1].split('.').next() != Some(joint);
                    if marker_of(name) == Marker::Other {
                        // Beside the joint's own label: the quantity alone, short.
                        let q = name.split_once('.').map_or(name, |x| x.1);
                        q.chars().take(6).collect()
                    } else if first {
                        joint.to_string()
                    } else {
                        String::new()
                    }
                })
                .y_labels(((-floor) as usize / 2).max(2))
                .y_label_formatter(&|y| format!("1e{}", y.round() as i64))
                .y_desc("relative error")
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(err)?;
            // The tolerance: the strictest a case of the section is judged by, dashed; where
            // cases have their own (constraint-motion), the loosest too.
            let tolerances = sec.case_errors.iter().filter_map(|c| c.tolerance);
            let (tmin, tmax) =
                tolerances.fold((f64::INFINITY, 0.0f64), |a, t| (a.0.min(t), a.1.max(t)));
            for t in [tmin, tmax] {
                if t.is_finite() && t > 0.0 {
                    let y = t.log10();
                    chart
                        .draw_series(DashedLineSeries::new(
                            vec![(-0.5, y), (count as f64 - 0.5, y)],
                            6,
                            4,
                            RGBColor(200, 0, 0).stroke_width(1),
                        ))
                        .map_err(err)?;
                }
                if tmin == tmax {
                    break;
                }
            }
            for (i, c) in sec.channels.iter().enumerate() {
                let e = c.max_relative_error;
                let marker = marker_of(&c.channel);
                if e > 0.0 {
                    draw_marker(&mut chart, (i as f64, e.log10().min(0.0)), marker, colour)?;
                } else {
                    // An exact zero: hollow, on the axis' floor, and said so beside it.
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at((i as f64, floor))
                                + Circle::new((0, 0), 4, colour.stroke_width(1))
                                + Text::new("= 0", (6, -6), ("sans-serif", 11)),
                        ))
                        .map_err(err)?;
                }
            }
        }
        Ok(())
    })
}

/// A tick label of an axis spanning `span`: a tick at zero reached by summing steps is a
/// round-off away from it (`-4.0e-28`) and is written `0`.
fn tick(v: f64, span: f64) -> String {
    if v.abs() < span * 1e-9 {
        "0".into()
    } else {
        format!("{v:.1e}")
    }
}

fn range_of(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| {
        (a.0.min(v), a.1.max(v))
    });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08)
        .max(hi.abs().max(lo.abs()) * 1e-9)
        .max(1e-12);
    (lo - pad, hi + pad)
}

/// A motion's worst channel over time: model and engine above, engine − model below.
fn series_plot(s: &CaseSeries) -> Result<String> {
    let ch = worst_channel(s);
    let name = Channel::all()[ch].name();
    let unit = unit_of(&name);
    let t0 = s.t.first().copied().unwrap_or(0.0);
    let t1 = s.t.last().copied().unwrap_or(1.0).max(t0 + 1e-9);
    let (lo, hi) = range_of(s.model.iter().chain(&s.engine).map(|v| v[ch]));
    let diff: Vec<(f64, f64)> =
        s.t.iter()
            .zip(s.model.iter().zip(&s.engine))
            .map(|(t, (m, e))| (*t, e[ch] - m[ch]))
            .collect();
    let (dlo, dhi) = range_of(diff.iter().map(|p| p.1));
    svg((960, 520), |root| {
        let (top, bottom) = root.split_vertically(300);
        let mut chart = svg::builder(&top, None, 90)
            .build_cartesian_2d(t0..t1, lo..hi)
            .map_err(err)?;
        svg::axes(&mut chart.configure_mesh())
            .x_desc("t (s)")
            .y_desc(format!("{name} ({unit})"))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                s.t.iter().zip(&s.model).map(|(t, v)| (*t, v[ch])),
                COLOURS[0].stroke_width(4),
            ))
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                s.t.iter().zip(&s.engine).map(|(t, v)| (*t, v[ch])),
                COLOURS[1].stroke_width(1),
            ))
            .map_err(err)?;
        let mut chart = svg::builder(&bottom, None, 90)
            .build_cartesian_2d(t0..t1, dlo..dhi)
            .map_err(err)?;
        svg::axes(&mut chart.configure_mesh())
            .x_desc("t (s)")
            .y_desc(format!("engine − model ({unit})"))
            .y_label_formatter(&|v| tick(*v, dhi - dlo))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(diff.clone(), COLOURS[2].stroke_width(2)))
            .map_err(err)?;
        Ok(())
    })
}

/// A static case: every channel's value by the model and the engine above, their difference
/// below (one instant, so the channels are the x axis).
fn posture_plot(s: &CaseSeries) -> Result<String> {
    let names: Vec<String> = Channel::all().iter().map(|c| c.name()).collect();
    let count = names.len();
    let (m, e) = (&s.model[0], &s.engine[0]);
    let (lo, hi) = range_of(m.iter().chain(e.iter()).copied());
    let diff: Vec<f64> = m.iter().zip(e.iter()).map(|(m, e)| e - m).collect();
    let (dlo, dhi) = range_of(diff.iter().copied());
    let label = |x: &f64| -> String {
        let i = x.round() as usize;
        names
            .get(i)
            .filter(|n| marker_of(n) != Marker::Fy && marker_of(n) != Marker::Moment)
            .map(|n| match marker_of(n) {
                // The joint under its Fx; the other quantities (compression, shear) are
                // named by `other_labels`, each in full on a row of its own.
                Marker::Other => String::new(),
                _ => n.split('.').next().unwrap_or("").to_string(),
            })
            .unwrap_or_default()
    };
    // The other quantities' names in full under their ticks, one row each, so that two
    // neighbours' names (compression, shear: wider than a channel's column) never meet.
    let others: Vec<(usize, &str)> = names
        .iter()
        .enumerate()
        .filter(|(_, n)| marker_of(n) == Marker::Other)
        .map(|(i, n)| (i, n.split_once('.').map_or(n.as_str(), |x| x.1)))
        .collect();
    let other_labels = |at: &dyn Fn(f64) -> (i32, i32),
                        root: &DrawingArea<SVGBackend, plotters::coord::Shift>|
     -> Result<()> {
        for (row, &(i, name)) in others.iter().enumerate() {
            let (x, y) = at(i as f64);
            root.draw(&Text::new(
                name.to_string(),
                (x, y + 8 + row as i32 * (svg::TICK_FONT as i32 + 2)),
                TextStyle::from(("sans-serif", svg::TICK_FONT).into_font())
                    .pos(Pos::new(HPos::Center, VPos::Top)),
            ))
            .map_err(err)?;
        }
        Ok(())
    };
    svg((960, 520), |root| {
        let (top, bottom) = root.split_vertically(280);
        let mut chart = svg::builder(&top, None, 90)
            .build_cartesian_2d(-0.5..(count as f64 - 0.5), lo..hi)
            .map_err(err)?;
        svg::axes(&mut chart.configure_mesh())
            .disable_x_mesh()
            .x_labels(count)
            .x_label_formatter(&label)
            .y_desc("value (N; N·m for M)")
            .draw()
            .map_err(err)?;
        other_labels(&|x| chart.backend_coord(&(x, lo)), root)?;
        for (i, n) in names.iter().enumerate() {
            draw_marker(&mut chart, (i as f64, m[i]), marker_of(n), COLOURS[0])?;
            chart
                .draw_series(std::iter::once(Circle::new(
                    (i as f64, e[i]),
                    7,
                    COLOURS[1].stroke_width(1),
                )))
                .map_err(err)?;
        }
        let mut chart = svg::builder(&bottom, None, 90)
            .build_cartesian_2d(-0.5..(count as f64 - 0.5), dlo..dhi)
            .map_err(err)?;
        svg::axes(&mut chart.configure_mesh())
            .disable_x_mesh()
            .x_labels(count)
            .x_label_formatter(&label)
            .y_desc("engine − model (N; N·m)")
            .y_label_formatter(&|v| tick(*v, dhi - dlo))
            .draw()
            .map_err(err)?;
        other_labels(&|x| chart.backend_coord(&(x, dlo)), root)?;
        for (i, n) in names.iter().enumerate() {
            draw_marker(&mut chart, (i as f64, diff[i]), marker_of(n), COLOURS[2])?;
        }
        Ok(())
    })
}

/// The constraint probe's relative error against dt on log-log axes: the points, the fitted
/// order as a line through them, and a slope-1 reference.
fn convergence_plot(convergence: &[ConvergenceJson]) -> Result<String> {
    let points: Vec<Vec<(f64, f64)>> = convergence
        .iter()
        .map(|c| {
            let e = &c.relative_error;
            e.dt.iter()
                .zip(&e.engine)
                .filter(|(d, v)| **d > 0.0 && **v > 0.0)
                .map(|(d, v)| (d.log10(), v.log10()))
                .collect()
        })
        .collect();
    let all = || points.iter().flatten();
    let (xlo, xhi) = range_of(all().map(|p| p.0));
    let (ylo, yhi) = range_of(all().map(|p| p.1));
    // Half a decade more below, for the slope-1 reference under the data.
    let (ylo, yhi) = (ylo.min(yhi - 1.0) - 0.5, yhi);
    svg((760, 420), |root| {
        let mut chart = svg::builder(root, None, 70)
            .build_cartesian_2d(xlo..xhi, ylo..yhi)
            .map_err(err)?;
        svg::axes(&mut chart.configure_mesh())
            .x_desc("dt")
            .y_desc("relative error")
            // The ticks are the dts the cases ran at (below), not plotters' even steps of
            // log dt, which fell between them (no 4 ms tick).
            .x_labels(0)
            .disable_x_mesh()
            .y_label_formatter(&|y| format!("{:.1e}", 10f64.powf(*y)))
            .draw()
            .map_err(err)?;
        let mut dts: Vec<f64> = all().map(|p| p.0).collect();
        dts.sort_by(f64::total_cmp);
        dts.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        for &x in &dts {
            let (px, py) = chart.backend_coord(&(x, ylo));
            root.draw(&PathElement::new(vec![(px, py), (px, py + 5)], BLACK))
                .map_err(err)?;
            root.draw(&Text::new(
                format!("{} ms", crate::number::trimmed(1e3 * 10f64.powf(x), 3)),
                (px, py + 8),
                TextStyle::from(("sans-serif", svg::TICK_FONT).into_font())
                    .pos(Pos::new(HPos::Center, VPos::Top)),
            ))
            .map_err(err)?;
        }
        // Slope 1 under the data: through the middle of the dt range, a quarter decade above
        // the plot's floor.
        {
            let (x0, y0) = ((xlo + xhi) / 2.0, ylo + 0.25);
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(xlo, y0 + (xlo - x0)), (xhi, y0 + (xhi - x0))],
                    8,
                    5,
                    RGBColor(120, 120, 120).stroke_width(1),
                ))
                .map_err(err)?;
        }
        for (k, (c, pts)) in convergence.iter().zip(&points).enumerate() {
            let (colour, shape) = series_style(k);
            for &p in pts {
                draw_shape(&mut chart, p, shape, colour)?;
            }
            // The fitted order as a line of that slope through the points' centroid (a
            // least-squares line passes through it).
            if let (Some(p), false) = (c.relative_error.fitted_order, pts.is_empty()) {
                let n = pts.len() as f64;
                let (cx, cy) = (
                    pts.iter().map(|q| q.0).sum::<f64>() / n,
                    pts.iter().map(|q| q.1).sum::<f64>() / n,
                );
                let (a, b) = (
                    pts.iter().map(|q| q.0).fold(f64::INFINITY, f64::min),
                    pts.iter().map(|q| q.0).fold(f64::NEG_INFINITY, f64::max),
                );
                chart
                    .draw_series(LineSeries::new(
                        vec![(a, cy + p * (a - cx)), (b, cy + p * (b - cx))],
                        colour.stroke_width(2),
                    ))
                    .map_err(err)?;
            }
        }
        Ok(())
    })
}

/// The SVG of a figure's plot.
fn draw(plot: &Plot) -> Result<String> {
    match plot {
        Plot::Series(s) => series_plot(s),
        Plot::Posture(s) => posture_plot(s),
        Plot::Channels(sections) => channel_plot(sections),
        Plot::Convergence(c) => convergence_plot(c),
        Plot::Fig5(r) => crate::paper::fig5_plot::svg(r),
    }
}

#[cfg(test)]
mod style_tests {
    use super::*;

    /// Up to 30 series, each a colour and shape no other has (issue 25: motions 1 and 7 were
    /// both blue circles).
    #[test]
    fn thirty_series_have_thirty_distinct_marks() {
        let marks: Vec<((u8, u8, u8), usize)> = (0..30)
            .map(|k| {
                let (c, s) = series_style(k);
                ((c.0, c.1, c.2), s)
            })
            .collect();
        for (i, a) in marks.iter().enumerate() {
            assert!(!marks[i + 1..].contains(a), "series {i} shares {a:?}");
        }
    }
}
