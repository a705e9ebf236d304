//! The configuration pictures, drawn with plotters' SVG backend: the stick figure of a posture
//! with the load at the grip (the paper's Fig. 4B), and for a motion the L5/S1 compression over
//! time beside a strobe of the figure (Fig. 4A).

use std::path::Path;

use anyhow::{Context, Result};
use plotters::prelude::*;
use sagittal_model::motion_analysis::{DynamicAnalysis, Instant};
use sagittal_model::{Joint, Kinematics, Link, Vec2};

const WIDTH: u32 = 640;
const HEIGHT: u32 = 720;
const MARGIN: f64 = 40.0;

/// Maps world metres to SVG pixels with one scale on both axes (no distortion).
struct Frame {
    min: Vec2,
    scale: f64,
}

impl Frame {
    fn around(points: &[Vec2]) -> Frame {
        Self::around_in(points, WIDTH as f64, HEIGHT as f64)
    }

    /// The frame fitting `points` into a `width` × `height` pixel area.
    fn around_in(points: &[Vec2], width: f64, height: f64) -> Frame {
        let mut min = Vec2::new(f64::INFINITY, f64::INFINITY);
        let mut max = Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in points {
            min = min.inf(p);
            max = max.sup(p);
        }
        let span = (max - min).map(|v| v.max(0.1));
        let scale = ((width - 2.0 * MARGIN) / span.x).min((height - 3.0 * MARGIN) / span.y);
        Frame {
            min: Vec2::new(min.x, max.y),
            scale,
        }
    }

    fn px(&self, p: Vec2) -> (i32, i32) {
        (
            (MARGIN + (p.x - self.min.x) * self.scale).round() as i32,
            (2.0 * MARGIN + (self.min.y - p.y) * self.scale).round() as i32,
        )
    }
}

/// Writes the stick figure of `kinematics` with `load` newtons at the grip to `path`.
/// `caption` goes under the title (compression and limit, say).
pub fn write_stick_figure(
    path: &Path,
    kinematics: &Kinematics,
    load: f64,
    caption: &str,
) -> Result<()> {
    let k = kinematics;
    let mut points: Vec<Vec2> = k
        .proximal
        .iter()
        .chain(k.distal().iter())
        .copied()
        .collect();
    points.push(k.grip + Vec2::new(0.0, -0.12));
    let frame = Frame::around(&points);

    let root = SVGBackend::new(path, (WIDTH, HEIGHT)).into_drawing_area();
    root.fill(&WHITE).context("drawing the figure")?;
    root.draw(&Text::new(
        "sagittal: configuration (Khalil & Ramadan 1988, Fig. 4B)",
        (10, 10),
        ("sans-serif", 16).into_font(),
    ))?;
    root.draw(&Text::new(
        caption.to_string(),
        (10, 32),
        ("sans-serif", 13).into_font(),
    ))?;

    // The floor, under the foot, wider than the figure.
    let foot = Link::Foot.index();
    let floor_y = k.proximal[foot].y;
    let floor = [
        frame.px(Vec2::new(frame.min.x - 1.0, floor_y)),
        frame.px(Vec2::new(frame.min.x + 10.0, floor_y)),
    ];
    root.draw(&PathElement::new(floor.to_vec(), BLACK.stroke_width(1)))?;

    for link in Link::ALL {
        let i = link.index();
        let colour = match link {
            Link::Pelvis | Link::Torso => RGBColor(180, 40, 40),
            Link::UpperArm | Link::Forearm | Link::Hand => RGBColor(40, 90, 180),
            _ => RGBColor(60, 60, 60),
        };
        root.draw(&PathElement::new(
            vec![frame.px(k.proximal[i]), frame.px(k.distal()[i])],
            colour.stroke_width(5),
        ))?;
        root.draw(&Circle::new(frame.px(k.com[i]), 3, BLACK.filled()))?;
    }
    for joint in Joint::ALL {
        let p = frame.px(k.joint(joint.index()));
        root.draw(&Circle::new(p, 5, WHITE.filled()))?;
        root.draw(&Circle::new(p, 5, BLACK.stroke_width(2)))?;
        root.draw(&Text::new(
            joint.label(),
            (p.0 + 8, p.1 - 4),
            ("sans-serif", 12).into_font(),
        ))?;
    }
    if load > 0.0 {
        let g = frame.px(k.grip);
        let tip = frame.px(k.grip + Vec2::new(0.0, -0.10));
        root.draw(&PathElement::new(
            vec![g, tip],
            RGBColor(200, 120, 0).stroke_width(3),
        ))?;
        root.draw(&Rectangle::new(
            [(tip.0 - 12, tip.1), (tip.0 + 12, tip.1 + 18)],
            RGBColor(200, 120, 0).filled(),
        ))?;
        root.draw(&Text::new(
            format!("{load:.0} N"),
            (tip.0 + 16, tip.1 + 2),
            ("sans-serif", 12).into_font(),
        ))?;
    }
    root.present()
        .with_context(|| format!("writing the figure to {}", path.display()))?;
    Ok(())
}

/// Writes the dynamic mode's picture: the L5/S1 compression over time with the limit (left)
/// and a strobe of stick figures at the sampled instants (right; the paper's Fig. 4A).
pub fn write_motion_plot(path: &Path, analysis: &DynamicAnalysis) -> Result<()> {
    let instants = &analysis.instants;
    let root = SVGBackend::new(path, (1100, 560)).into_drawing_area();
    root.fill(&WHITE).context("drawing the plot")?;
    let (left, right) = root.split_horizontally(620);

    let t0 = instants.first().map(|i| i.t).unwrap_or(0.0);
    let t1 = instants.last().map(|i| i.t).unwrap_or(1.0).max(t0 + 1e-9);
    let limit = instants[0].evaluation.l5s1.limit;
    let c_max = instants
        .iter()
        .map(|i| i.evaluation.l5s1.compression)
        .fold(limit, f64::max)
        * 1.1;
    let c_min = instants
        .iter()
        .map(|i| i.evaluation.l5s1.compression)
        .fold(0.0, f64::min);
    let mut chart = ChartBuilder::on(&left)
        .caption("L5/S1 compression over the motion", ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(56)
        .build_cartesian_2d(t0..t1, c_min..c_max)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("compression (N)")
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            instants
                .iter()
                .map(|i| (i.t, i.evaluation.l5s1.compression)),
            RGBColor(40, 90, 180).stroke_width(2),
        ))?
        .label("compression")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RGBColor(40, 90, 180)));
    chart
        .draw_series(LineSeries::new(
            [(t0, limit), (t1, limit)],
            RGBColor(200, 40, 40).stroke_width(2),
        ))?
        .label(format!("limit {limit:.0} N"))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RGBColor(200, 40, 40)));
    let peak = analysis.peak_instant();
    chart.draw_series(std::iter::once(Circle::new(
        (peak.t, peak.evaluation.l5s1.compression),
        4,
        BLACK.filled(),
    )))?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;

    // Strobe: at most a dozen instants, evenly chosen, drawn light to dark.
    let every = instants.len().div_ceil(12).max(1);
    let chosen: Vec<&Instant> = instants.iter().step_by(every).collect();
    let mut points: Vec<Vec2> = Vec::new();
    for i in &chosen {
        let k = &i.evaluation.kinematics;
        points.extend(k.proximal.iter().chain(k.distal().iter()).copied());
    }
    let frame = Frame::around_in(&points, 480.0, 560.0);
    right.draw(&Text::new(
        "stick figure at the sampled instants (Fig. 4A)",
        (10, 10),
        ("sans-serif", 14).into_font(),
    ))?;
    for (n, i) in chosen.iter().enumerate() {
        let shade = (200.0 * (1.0 - (n as f64 + 1.0) / chosen.len() as f64)) as u8;
        let colour = RGBColor(shade, shade, shade);
        let k = &i.evaluation.kinematics;
        for link in Link::ALL {
            let l = link.index();
            right.draw(&PathElement::new(
                vec![frame.px(k.proximal[l]), frame.px(k.distal()[l])],
                colour.stroke_width(2),
            ))?;
        }
        right.draw(&Circle::new(frame.px(k.grip), 3, colour.filled()))?;
    }
    root.present()
        .with_context(|| format!("writing the plot to {}", path.display()))?;
    Ok(())
}

/// Writes the case-study-1 plot (the paper's Fig. 5): L5/S1 compression against trunk angle,
/// static and dynamic at each speed, with the limit and the paper's five angles marked.
pub fn write_fig5_plot(path: &Path, report: &crate::paper::fig5::Fig5Report) -> Result<()> {
    let root = SVGBackend::new(path, FIG5_SIZE).into_drawing_area();
    draw_fig5(&root, report)?;
    root.present()
        .with_context(|| format!("writing the plot to {}", path.display()))?;
    Ok(())
}

/// The Fig. 5 plot as an SVG string, for pages that inline it.
pub fn fig5_svg(report: &crate::paper::fig5::Fig5Report) -> Result<String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, FIG5_SIZE).into_drawing_area();
        draw_fig5(&root, report)?;
        root.present().context("drawing the plot")?;
    }
    Ok(out)
}

const FIG5_SIZE: (u32, u32) = (760, 520);

fn draw_fig5(
    root: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    report: &crate::paper::fig5::Fig5Report,
) -> Result<()> {
    root.fill(&WHITE).context("drawing the plot")?;
    let top = report
        .curve
        .iter()
        .flat_map(|p| {
            std::iter::once(p.static_compression).chain(p.dynamic.iter().map(|d| d.compression))
        })
        .fold(report.limit, f64::max)
        * 1.05;
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!(
                "Case study 1: stoop lift, {} N (Khalil & Ramadan 1988, Fig. 5)",
                report.load
            ),
            ("sans-serif", 16),
        )
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..80.0, 0.0..top)?;
    chart
        .configure_mesh()
        .x_desc("trunk angle θ8 from the horizontal (deg)")
        .y_desc("L5/S1 compression (N)")
        .draw()?;
    let colours = [RGBColor(40, 90, 180), RGBColor(200, 120, 0)];
    chart
        .draw_series(LineSeries::new(
            report
                .curve
                .iter()
                .map(|p| (p.trunk_angle, p.static_compression)),
            BLACK.stroke_width(2),
        ))?
        .label("static")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
    for (k, colour) in colours.iter().enumerate() {
        let v = report.curve[0].dynamic[k].mean_velocity;
        let c = *colour;
        chart
            .draw_series(LineSeries::new(
                report
                    .curve
                    .iter()
                    .map(|p| (p.trunk_angle, p.dynamic[k].compression)),
                c.stroke_width(2),
            ))?
            .label(format!("dynamic {v} deg/s"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], c));
        chart.draw_series(
            report
                .paper_angles
                .iter()
                .map(|p| Circle::new((p.trunk_angle, p.dynamic[k].compression), 4, c.filled())),
        )?;
    }
    chart.draw_series(
        report
            .paper_angles
            .iter()
            .map(|p| Circle::new((p.trunk_angle, p.static_compression), 4, BLACK.filled())),
    )?;
    chart
        .draw_series(LineSeries::new(
            [(0.0, report.limit), (80.0, report.limit)],
            RGBColor(200, 40, 40).stroke_width(1),
        ))?
        .label(format!("limit {:.0} N", report.limit))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RGBColor(200, 40, 40)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}
