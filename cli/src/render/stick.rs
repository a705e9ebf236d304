//! The one stick-figure drawer: every picture of the body — `static --figure` (the paper's
//! Fig. 4B), the strobe of `dynamic --plot` (Fig. 4A) and `critical --plot`'s worst posture —
//! is laid out and drawn here. The layout is plain pixel geometry, computed before anything is
//! drawn, so that tests can hold it to what a reader needs: the view cropped to the body and
//! the load, the floor (y = the heel's height, docs/model.md), a 0.5 m scale bar, each joint's
//! label off the links, and in a strobe one column per frame with its time under it.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use sagittal_model::{Joint, Kinematics, Link, Vec2};

use sagittal_model::units::M_PER_IN;
use sagittal_validation::svg::{drawing, TEXT_FONT, TEXT_PX};

use crate::units::Units;

/// The scale bar's length in metres.
pub const SCALE_BAR: f64 = 0.5;
/// The scale bar under `--units us`: 1.5 ft (0.4572 m), the round length nearest 0.5 m.
pub const SCALE_BAR_US_FT: f64 = 1.5;

/// The scale bar's length (m) and its text in `units`.
pub fn scale_bar(units: Units) -> (f64, String) {
    match units {
        Units::Si => (SCALE_BAR, format!("{SCALE_BAR} m")),
        Units::Us => (
            SCALE_BAR_US_FT * 12.0 * M_PER_IN,
            format!("{SCALE_BAR_US_FT} ft"),
        ),
    }
}
/// A pixel around every label kept free of lines, so that a glyph never touches a link.
const LABEL_PAD: f64 = 2.0;
/// Room on the left and right of a labelled figure for the joints' labels (px).
const LABEL_ROOM: f64 = 72.0;
/// Room under the floor: the frames' times and the scale bar with its text (px).
const UNDER_FLOOR: f64 = 2.0 * TEXT_PX + 22.0;
/// Room above the figure (px).
const ABOVE: f64 = 12.0;
/// The load drawn under the grip: a string and a box, in metres so that it scales with the
/// body and the crop holds it.
const LOAD_STRING: f64 = 0.05;
const LOAD_BOX: (f64, f64) = (0.14, 0.10);
const LINK_WIDTH: u32 = 5;
const STROBE_LINK_WIDTH: u32 = 3;
const JOINT_RADIUS: f64 = 5.0;

/// One body to draw: its geometry, the load at its grip (N), and in a strobe its time (s).
#[derive(Clone, Copy)]
pub struct Pose<'a> {
    pub kinematics: &'a Kinematics,
    pub load: f64,
    pub time: Option<f64>,
}

/// A pixel point.
pub type Px = (f64, f64);

/// An axis-aligned pixel box: left, top, right, bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Box2 {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Box2 {
    fn around(points: impl IntoIterator<Item = Px>) -> Box2 {
        points.into_iter().fold(
            Box2 {
                left: f64::INFINITY,
                top: f64::INFINITY,
                right: f64::NEG_INFINITY,
                bottom: f64::NEG_INFINITY,
            },
            |b, p| Box2 {
                left: b.left.min(p.0),
                top: b.top.min(p.1),
                right: b.right.max(p.0),
                bottom: b.bottom.max(p.1),
            },
        )
    }

    fn grown(self, by: f64) -> Box2 {
        Box2 {
            left: self.left - by,
            top: self.top - by,
            right: self.right + by,
            bottom: self.bottom + by,
        }
    }

    fn overlaps(&self, o: &Box2) -> bool {
        self.left < o.right && o.left < self.right && self.top < o.bottom && o.top < self.bottom
    }

    fn inside(&self, o: &Box2) -> bool {
        self.left >= o.left && self.right <= o.right && self.top >= o.top && self.bottom <= o.bottom
    }

    /// Whether the segment a–b passes through the box (Liang–Barsky clipping).
    pub fn crossed_by(&self, a: Px, b: Px) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.left),
            (dx, self.right - a.0),
            (-dy, a.1 - self.top),
            (dy, self.bottom - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
                if t0 > t1 {
                    return false;
                }
            }
        }
        true
    }
}

/// A text and the box it is drawn in (top-left anchored).
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    pub text: String,
    pub at: Box2,
}

/// The width of `text` at [`TEXT_PX`], from above: 0.62 em a character bounds the average
/// advance of the common sans-serif faces (DejaVu Sans, the widest, averages ~0.58 em on
/// these words), so that a box that misses the links leaves the glyphs missing them too.
pub fn text_width(text: &str) -> f64 {
    0.62 * TEXT_PX * text.chars().count() as f64
}

fn label_box(text: &str, top_left: Px) -> Box2 {
    Box2 {
        left: top_left.0,
        top: top_left.1,
        right: top_left.0 + text_width(text),
        bottom: top_left.1 + TEXT_PX,
    }
}

/// One frame of the picture in pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameLayout {
    /// Each link proximal → distal.
    pub links: Vec<(Px, Px)>,
    pub joints: Vec<Px>,
    pub centres_of_mass: Vec<Px>,
    pub grip: Px,
    /// The string from the grip to the load and the load's box, when there is a load.
    pub load: Option<((Px, Px), Box2)>,
    /// The load's text ("150 N") beside its box.
    pub load_label: Option<Label>,
    /// The joints' names, in joint order, off the links (labelled figures only).
    pub joint_labels: Vec<Label>,
    /// The frame's time under the floor (strobes only).
    pub time_label: Option<Label>,
}

/// The whole picture in pixels, inside `area` (the drawing area's own coordinates).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub area: Box2,
    /// Pixels per metre, one scale on both axes (no distortion) and for every frame.
    pub scale: f64,
    pub frames: Vec<FrameLayout>,
    pub floor: (Px, Px),
    pub scale_bar: (Px, Px),
    pub scale_label: Label,
}

impl Layout {
    /// Every line the picture draws (links, load strings, the floor, the scale bar): what
    /// no label may cross.
    pub fn lines(&self) -> Vec<(Px, Px)> {
        let mut lines: Vec<(Px, Px)> = self
            .frames
            .iter()
            .flat_map(|f| f.links.iter().copied().chain(f.load.map(|l| l.0)))
            .collect();
        lines.push(self.floor);
        lines.push(self.scale_bar);
        lines
    }

    /// Every label the picture writes.
    pub fn labels(&self) -> Vec<&Label> {
        self.frames
            .iter()
            .flat_map(|f| {
                f.joint_labels
                    .iter()
                    .chain(&f.load_label)
                    .chain(&f.time_label)
            })
            .chain(std::iter::once(&self.scale_label))
            .collect()
    }
}

/// The world points a frame's crop must hold: every link's ends and the load's box.
fn world_points(pose: &Pose) -> Vec<Vec2> {
    let k = pose.kinematics;
    let mut points: Vec<Vec2> = k
        .proximal
        .iter()
        .chain(k.distal().iter())
        .copied()
        .collect();
    if pose.load > 0.0 {
        // Never under the floor: a load that would hang below it stands on it (`frame_layout`).
        let floor = k.proximal[Link::Foot.index()].y;
        let bottom = (k.grip.y - LOAD_STRING - LOAD_BOX.1).max(floor);
        let top = bottom + LOAD_BOX.1;
        points.push(Vec2::new(k.grip.x - 0.5 * LOAD_BOX.0, top));
        points.push(Vec2::new(k.grip.x - 0.5 * LOAD_BOX.0, bottom));
        points.push(Vec2::new(k.grip.x + 0.5 * LOAD_BOX.0, bottom));
    }
    points
}

fn bounds(points: &[Vec2]) -> (Vec2, Vec2) {
    points.iter().fold(
        (
            Vec2::new(f64::INFINITY, f64::INFINITY),
            Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.inf(p), hi.sup(p)),
    )
}

/// The size (px) a single labelled figure needs at `height` px: as wide as the body and its
/// load at that scale, with room for the labels — so that the picture is cropped to the body
/// and no side is left empty. At least `min_width` (a title's width).
pub fn single_size(pose: &Pose, height: u32, min_width: u32) -> (u32, u32) {
    let (lo, hi) = bounds(&world_points(pose));
    let span = (hi - lo).map(|v| v.max(0.1));
    let scale = (height as f64 - ABOVE - UNDER_FLOOR) / span.y;
    let width = span.x * scale + 2.0 * LABEL_ROOM;
    (width.ceil().max(min_width as f64) as u32, height)
}

/// Lays out `poses` in `area`: one pose centred with its joints labelled, or a strobe of
/// several side by side in equal columns, each with its time, all at one scale over one
/// floor, filling the width.
pub fn layout(poses: &[Pose], area: Box2, labelled: bool, units: Units) -> Layout {
    let n = poses.len().max(1) as f64;
    let column = (area.right - area.left) / n;
    let side = if labelled { LABEL_ROOM } else { 6.0 };
    let per_pose: Vec<(Vec2, Vec2)> = poses.iter().map(|p| bounds(&world_points(p))).collect();
    let widest = per_pose
        .iter()
        .map(|(lo, hi)| hi.x - lo.x)
        .fold(0.1, f64::max);
    let top = per_pose
        .iter()
        .map(|b| b.1.y)
        .fold(f64::NEG_INFINITY, f64::max);
    let floor_y = poses
        .iter()
        .map(|p| p.kinematics.proximal[Link::Foot.index()].y)
        .fold(f64::INFINITY, f64::min);
    let low = per_pose.iter().map(|b| b.0.y).fold(floor_y, f64::min);
    let tall = (top - low).max(0.1);
    let scale =
        ((column - 2.0 * side) / widest).min((area.bottom - area.top - ABOVE - UNDER_FLOOR) / tall);
    // Vertically: the figures, the floor and what is under it centred in the area.
    let spare = (area.bottom - area.top - ABOVE - UNDER_FLOOR - tall * scale).max(0.0);
    let y_of = |y: f64| area.top + 0.5 * spare + ABOVE + (top - y) * scale;
    let floor_px = y_of(floor_y);

    let mut frames = Vec::with_capacity(poses.len());
    for (c, (pose, (lo, hi))) in poses.iter().zip(&per_pose).enumerate() {
        // Horizontally: each pose centred in its column.
        let centre = area.left + (c as f64 + 0.5) * column;
        let x0 = centre - 0.5 * (hi.x - lo.x) * scale;
        let px = |p: Vec2| (x0 + (p.x - lo.x) * scale, y_of(p.y));
        frames.push(frame_layout(
            pose,
            &px,
            labelled,
            (centre, floor_px),
            (floor_y, units),
        ));
    }
    let floor = ((area.left + 4.0, floor_px), (area.right - 4.0, floor_px));
    // The scale bar under the floor, at the right, its text beside it on the left.
    let bar_y = floor_px + TEXT_PX + 14.0;
    let bar_right = area.right - 8.0;
    let (bar, text) = scale_bar(units);
    let scale_bar = ((bar_right - bar * scale, bar_y), (bar_right, bar_y));
    let scale_label = Label {
        at: label_box(
            &text,
            (
                scale_bar.0 .0 - text_width(&text) - 6.0,
                bar_y - 0.5 * TEXT_PX,
            ),
        ),
        text,
    };
    let mut layout = Layout {
        area,
        scale,
        frames,
        floor,
        scale_bar,
        scale_label,
    };
    if labelled {
        place_labels(&mut layout);
    }
    layout
}

fn frame_layout(
    pose: &Pose,
    px: &dyn Fn(Vec2) -> Px,
    labelled: bool,
    (centre, floor_px): Px,
    (floor_y, units): (f64, Units),
) -> FrameLayout {
    let k = pose.kinematics;
    let distal = k.distal();
    let links = Link::ALL
        .iter()
        .map(|l| (px(k.proximal[l.index()]), px(distal[l.index()])))
        .collect();
    let load = (pose.load > 0.0).then(|| {
        // Hung from the grip on its string, or, where that would put it under the floor (a
        // grip near floor level), standing on the floor under the grip.
        let top = k.grip - Vec2::new(0.0, LOAD_STRING);
        let top = Vec2::new(top.x, top.y.max(floor_y + LOAD_BOX.1));
        let top_px = if top.y > k.grip.y {
            px(k.grip)
        } else {
            px(top)
        };
        let corner = top + Vec2::new(-0.5 * LOAD_BOX.0, 0.0);
        let far = top + Vec2::new(0.5 * LOAD_BOX.0, -LOAD_BOX.1);
        let (a, b) = (px(corner), px(far));
        (
            (px(k.grip), top_px),
            Box2 {
                left: a.0,
                top: a.1,
                right: b.0,
                bottom: b.1,
            },
        )
    });
    // Placed with the joints' labels, off the links (`place_labels`).
    let load_label = load.filter(|_| labelled).map(|(_, b)| Label {
        text: format!(
            "{:.0} {}",
            units.force().to_user(pose.load),
            units.force().symbol
        ),
        at: b,
    });
    let time_label = pose.time.map(|t| {
        let text = format!("{t:.2} s");
        Label {
            at: label_box(&text, (centre - 0.5 * text_width(&text), floor_px + 5.0)),
            text,
        }
    });
    FrameLayout {
        links,
        joints: (0..Joint::ALL.len()).map(|j| px(k.joint(j))).collect(),
        centres_of_mass: k.com.iter().map(|&c| px(c)).collect(),
        grip: px(k.grip),
        load,
        load_label,
        joint_labels: Vec::new(),
        time_label,
    }
}

/// Places the load's text beside its box, and each joint's name beside the joint, off the
/// links: first tried outside the angle the joint's two links make (for a straight joint, on
/// the perpendicular on the side away from the body's centre), then turned step by step
/// round the joint and moved out until the box crosses no line, no joint, the load and no
/// other label.
fn place_labels(layout: &mut Layout) {
    let lines = layout.lines();
    let area = layout.area;
    // The times and the scale's text are fixed; the others are placed here.
    let mut taken: Vec<Box2> = layout
        .frames
        .iter()
        .filter_map(|f| f.time_label.as_ref().map(|l| l.at))
        .chain(std::iter::once(layout.scale_label.at))
        .collect();
    let free = |b: &Box2, blocked: &[Box2], taken: &[Box2]| {
        let padded = b.grown(LABEL_PAD);
        padded.inside(&area)
            && !lines.iter().any(|&(s, e)| padded.crossed_by(s, e))
            && !blocked.iter().any(|o| o.overlaps(&padded))
            && !taken.iter().any(|o| o.overlaps(&padded))
    };
    for f in 0..layout.frames.len() {
        let frame = layout.frames[f].clone();
        let joints = frame.joints.clone();
        let mut blocked: Vec<Box2> = joints
            .iter()
            .map(|&(x, y)| Box2::around([(x, y)]).grown(JOINT_RADIUS + 1.0))
            .collect();
        blocked.extend(frame.load.map(|l| l.1));
        let centre = joints
            .iter()
            .fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
        let centre = (
            centre.0 / joints.len() as f64,
            centre.1 / joints.len() as f64,
        );
        // The load's text: right of its box, left, under or over it, the first free.
        if let (Some(label), Some((_, b))) = (&frame.load_label, frame.load) {
            let (w, h) = (text_width(&label.text), TEXT_PX);
            let mid = 0.5 * (b.top + b.bottom) - 0.5 * h;
            let middle = 0.5 * (b.left + b.right) - 0.5 * w;
            let candidates = [
                (b.right + 6.0, mid),
                (b.left - 6.0 - w, mid),
                (middle, b.bottom + 4.0),
                (middle, b.top - 4.0 - h),
            ]
            .map(|at| label_box(&label.text, at));
            let at = candidates
                .iter()
                .copied()
                .find(|c| free(c, &blocked, &taken))
                .unwrap_or(candidates[0]);
            taken.push(at);
            if let Some(l) = layout.frames[f].load_label.as_mut() {
                l.at = at;
            }
        }
        let mut labels = Vec::with_capacity(joints.len());
        for (j, joint) in Joint::ALL.iter().enumerate() {
            let p = joints[j];
            let (a, b) = (frame.links[j], frame.links[j + 1]);
            let unit = |v: Px| {
                let n = v.0.hypot(v.1).max(1e-9);
                (v.0 / n, v.1 / n)
            };
            let d_in = unit((a.1 .0 - a.0 .0, a.1 .1 - a.0 .1));
            let d_out = unit((b.1 .0 - b.0 .0, b.1 .1 - b.0 .1));
            // The links' mean direction; where they fold back onto each other (an arm
            // hanging along the torso) the mean vanishes and the first link's direction
            // stands for it.
            let sum = (d_in.0 + d_out.0, d_in.1 + d_out.1);
            let along = if sum.0.hypot(sum.1) < 0.2 {
                d_in
            } else {
                unit(sum)
            };
            // Outside the angle the two links make (a knee's label in front of a bent knee):
            // d_in − d_out points away from both neighbours. A joint nearly straight has no
            // outside; there the perpendicular on the side away from the joints' centre.
            let outside = (d_in.0 - d_out.0, d_in.1 - d_out.1);
            let normal = if outside.0.hypot(outside.1) > 0.3 {
                unit(outside)
            } else {
                let n = (-along.1, along.0);
                if n.0 * (p.0 - centre.0) + n.1 * (p.1 - centre.1) < 0.0 {
                    (-n.0, -n.1)
                } else {
                    n
                }
            };
            let text = joint.label();
            let (w, h) = (text_width(text), TEXT_PX);
            let place = |dir: Px, gap: f64| {
                // The box's centre sits where its edge is `gap` beyond the joint's circle.
                let reach = 0.5 * (dir.0.abs() * w + dir.1.abs() * h) + JOINT_RADIUS + gap;
                let c = (p.0 + dir.0 * reach, p.1 + dir.1 * reach);
                label_box(text, (c.0 - 0.5 * w, c.1 - 0.5 * h))
            };
            let mut chosen = None;
            'search: for gap in [3.0, 8.0, 16.0, 28.0] {
                for step in 0..12 {
                    // 0, +30°, −30°, +60°, … round to 180°.
                    let turn = ((step + 1) / 2) as f64
                        * if step % 2 == 1 { 1.0 } else { -1.0 }
                        * std::f64::consts::PI
                        / 6.0;
                    let (s, c) = turn.sin_cos();
                    let dir = (normal.0 * c - normal.1 * s, normal.0 * s + normal.1 * c);
                    let b = place(dir, gap);
                    if free(&b, &blocked, &taken) {
                        chosen = Some(b);
                        break 'search;
                    }
                }
            }
            // Nowhere free (a posture folded onto itself): the preferred place, which the
            // figure tests would report.
            let at = chosen.unwrap_or_else(|| place(normal, 3.0));
            taken.push(at);
            blocked.push(at);
            labels.push(Label {
                text: text.to_string(),
                at,
            });
        }
        layout.frames[f].joint_labels = labels;
    }
}

fn ipx(p: Px) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

/// Draws `layout` on `area`. Frames are shaded light to dark in time order; a single frame
/// is drawn in the figure's colours (legs grey, pelvis and torso red, arms blue).
pub fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, layout: &Layout) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let font = ("sans-serif", TEXT_FONT).into_font();
    let single = layout.frames.len() == 1;
    area.draw(&PathElement::new(
        vec![ipx(layout.floor.0), ipx(layout.floor.1)],
        RGBColor(120, 100, 80).stroke_width(2),
    ))
    .map_err(drawing)?;
    for (n, frame) in layout.frames.iter().enumerate() {
        let shade = if single {
            0
        } else {
            (170.0 * (1.0 - (n as f64 + 1.0) / layout.frames.len() as f64)) as u8
        };
        // The load first, so that a hand reaching into a load standing on the floor shows.
        if let Some((string, b)) = frame.load {
            let orange = RGBColor(200, 120, 0);
            area.draw(&PathElement::new(
                vec![ipx(string.0), ipx(string.1)],
                orange.stroke_width(2),
            ))
            .map_err(drawing)?;
            area.draw(&Rectangle::new(
                [ipx((b.left, b.top)), ipx((b.right, b.bottom))],
                orange.filled(),
            ))
            .map_err(drawing)?;
        }
        for (l, &(a, b)) in Link::ALL.iter().zip(&frame.links) {
            let colour = match (single, l) {
                (true, Link::Pelvis | Link::Torso) => RGBColor(180, 40, 40),
                (true, Link::UpperArm | Link::Forearm | Link::Hand) => RGBColor(40, 90, 180),
                (true, _) => RGBColor(60, 60, 60),
                (false, _) => RGBColor(shade, shade, shade),
            };
            let width = if single {
                LINK_WIDTH
            } else {
                STROBE_LINK_WIDTH
            };
            area.draw(&PathElement::new(
                vec![ipx(a), ipx(b)],
                colour.stroke_width(width),
            ))
            .map_err(drawing)?;
        }
        if single {
            for &c in &frame.centres_of_mass {
                area.draw(&Circle::new(ipx(c), 3, BLACK.filled()))
                    .map_err(drawing)?;
            }
            for &p in &frame.joints {
                area.draw(&Circle::new(ipx(p), JOINT_RADIUS as i32, WHITE.filled()))
                    .map_err(drawing)?;
                area.draw(&Circle::new(
                    ipx(p),
                    JOINT_RADIUS as i32,
                    BLACK.stroke_width(2),
                ))
                .map_err(drawing)?;
            }
        }
        for label in frame
            .joint_labels
            .iter()
            .chain(&frame.load_label)
            .chain(&frame.time_label)
        {
            area.draw(&Text::new(
                label.text.clone(),
                ipx((label.at.left, label.at.top)),
                font.clone(),
            ))
            .map_err(drawing)?;
        }
    }
    let (a, b) = layout.scale_bar;
    let tick = |p: Px| PathElement::new(vec![ipx((p.0, p.1 - 4.0)), ipx((p.0, p.1 + 4.0))], BLACK);
    area.draw(&PathElement::new(
        vec![ipx(a), ipx(b)],
        BLACK.stroke_width(2),
    ))
    .map_err(drawing)?;
    area.draw(&tick(a)).map_err(drawing)?;
    area.draw(&tick(b)).map_err(drawing)?;
    let l = &layout.scale_label;
    area.draw(&Text::new(l.text.clone(), ipx((l.at.left, l.at.top)), font))
        .map_err(drawing)?;
    Ok(())
}

/// Lays out and draws `poses` over the whole of `area`.
pub fn draw_in<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    poses: &[Pose],
    labelled: bool,
    units: Units,
) -> Result<Layout>
where
    DB::ErrorType: 'static,
{
    let (w, h) = area.dim_in_pixel();
    let l = layout(
        poses,
        Box2 {
            left: 0.0,
            top: 0.0,
            right: w as f64,
            bottom: h as f64,
        },
        labelled,
        units,
    );
    draw(area, &l)?;
    Ok(l)
}
