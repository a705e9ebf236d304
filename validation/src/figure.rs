//! The configuration picture (the paper's Fig. 4B): an SVG stick figure of a posture with the
//! load at the grip, drawn with plotters' SVG backend.

use std::path::Path;

use anyhow::{Context, Result};
use plotters::prelude::*;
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
        let mut min = Vec2::new(f64::INFINITY, f64::INFINITY);
        let mut max = Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in points {
            min = min.inf(p);
            max = max.sup(p);
        }
        let span = (max - min).map(|v| v.max(0.1));
        let scale =
            ((WIDTH as f64 - 2.0 * MARGIN) / span.x).min((HEIGHT as f64 - 3.0 * MARGIN) / span.y);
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
    let mut points: Vec<Vec2> = k.proximal.iter().chain(k.distal.iter()).copied().collect();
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
            vec![frame.px(k.proximal[i]), frame.px(k.distal[i])],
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
