//! The stick figures as a reader meets them: every joint's label off the links, the view
//! cropped to the body and the load, a 0.5 m scale bar and the floor, and in the dynamic
//! strobe one time under each frame, the frames filling the width. Checked twice: on the
//! drawer's layout (`report::stick`, the geometry it draws) over a grid of postures, and on
//! the SVGs the binary writes (`static --figure`, `dynamic --plot`, `critical --plot`), read
//! back as text, polylines and circles.

mod support;

use sagittal_cli::render::stick::{self, Box2, Layout, Pose, SCALE_BAR};
use sagittal_cli::units::Units;
use sagittal_model::{evaluate_static, Body, Options, Posture};
use sagittal_validation::svg::TEXT_PX;
use support::{male50, sagittal};

/// Postures over the ranges of motion, three to four values an angle; those the model
/// refuses (out of a joint's range) are left out.
fn postures(body: &Body) -> Vec<Posture> {
    let mut out = Vec::new();
    for t1 in [55.0, 75.0, 90.0] {
        for t2 in [90.0, 120.0, 150.0] {
            for t8 in [0.0, 30.0, 60.0, 90.0] {
                for t5 in [-90.0, -45.0, 0.0, 60.0] {
                    for elbow in [0.0, 60.0] {
                        let t6 = t5 + elbow;
                        let p = Posture::from_array([t1, t2, t8, t5, t6, t6]).ok();
                        out.extend(p.filter(|p| {
                            evaluate_static(body, p, 0.0, &Options::default()).is_ok()
                        }));
                    }
                }
            }
        }
    }
    out
}

fn assert_labels_clear(layout: &Layout, what: &str) {
    let lines = layout.lines();
    let labels = layout.labels();
    for (i, l) in labels.iter().enumerate() {
        assert!(
            l.at.left >= layout.area.left
                && l.at.right <= layout.area.right
                && l.at.top >= layout.area.top
                && l.at.bottom <= layout.area.bottom,
            "{what}: label {:?} outside the picture {:?}",
            l,
            layout.area
        );
        for &(a, b) in &lines {
            assert!(
                !l.at.crossed_by(a, b),
                "{what}: label {:?} crosses the line {a:?}–{b:?}",
                l.text
            );
        }
        for o in &labels[i + 1..] {
            let apart = l.at.right <= o.at.left
                || o.at.right <= l.at.left
                || l.at.bottom <= o.at.top
                || o.at.bottom <= l.at.top;
            assert!(
                apart,
                "{what}: labels {:?} and {:?} overlap",
                l.text, o.text
            );
        }
    }
}

fn inside(p: (f64, f64), b: &Box2) -> bool {
    p.0 >= b.left && p.0 <= b.right && p.1 >= b.top && p.1 <= b.bottom
}

#[test]
fn every_labelled_figure_is_cropped_scaled_floored_and_its_labels_miss_the_links() {
    let body = male50();
    let postures = postures(&body);
    assert!(postures.len() > 100, "only {} postures", postures.len());
    let mut narrow = 0;
    for p in &postures {
        let e = evaluate_static(&body, p, 150.0, &Options::default()).unwrap();
        let pose = Pose {
            kinematics: &e.kinematics,
            load: 150.0,
            time: None,
        };
        let what = format!("posture {:?}", p.to_array());
        // As `static --figure` sizes it (its width follows the body), and in critical's
        // fixed panel.
        let (w, h) = stick::single_size(&pose, 664, 500);
        for area in [
            Box2 {
                left: 0.0,
                top: 0.0,
                right: w as f64,
                bottom: h as f64,
            },
            Box2 {
                left: 0.0,
                top: 0.0,
                right: 480.0,
                bottom: 510.0,
            },
        ] {
            let l = stick::layout(&[pose], area, true, Units::Si);
            assert_labels_clear(&l, &what);
            assert_eq!(l.frames[0].joint_labels.len(), 7, "{what}");
            let f = &l.frames[0];
            let mut body_points: Vec<(f64, f64)> =
                f.links.iter().flat_map(|&(a, b)| [a, b]).collect();
            let load = f.load.expect("a load is drawn").1;
            body_points.extend([(load.left, load.bottom), (load.right, load.top)]);
            for &q in body_points.iter().chain(&f.joints) {
                assert!(inside(q, &l.area), "{what}: {q:?} outside {:?}", l.area);
            }
            // Cropped: the body and its load centred, the side margins equal.
            let left = body_points
                .iter()
                .map(|q| q.0)
                .fold(f64::INFINITY, f64::min);
            let right = body_points
                .iter()
                .map(|q| q.0)
                .fold(f64::NEG_INFINITY, f64::max);
            let (gap_l, gap_r) = (left - area.left, area.right - right);
            assert!(
                (gap_l - gap_r).abs() < 1.0,
                "{what}: margins {gap_l} and {gap_r}"
            );
            if area.right == w as f64 && w > 500 {
                // Sized to the body: no more margin than the labels' room.
                assert!(gap_l < 73.0, "{what}: {gap_l} px of empty margin");
                narrow += 1;
            }
            // The floor under the heel, across the picture; the bar 0.5 m at the scale.
            let heel = f.links[0].0;
            assert!((l.floor.0 .1 - heel.1).abs() < 1e-9 && (l.floor.1 .1 - heel.1).abs() < 1e-9);
            assert!(l.floor.1 .0 - l.floor.0 .0 > 0.95 * (area.right - area.left));
            let bar = l.scale_bar.1 .0 - l.scale_bar.0 .0;
            assert!(
                (bar - SCALE_BAR * l.scale).abs() < 1e-9,
                "{what}: bar {bar}"
            );
            assert_eq!(l.scale_label.text, "0.5 m");
            // One scale for the figure: the thigh's drawn length is its length times it.
            let thigh = f.links[2];
            let metres = e.kinematics.proximal[3] - e.kinematics.proximal[2];
            let drawn = (thigh.1 .0 - thigh.0 .0).hypot(thigh.1 .1 - thigh.0 .1);
            assert!((drawn - metres.norm() * l.scale).abs() < 1e-9, "{what}");
        }
    }
    assert!(narrow > 0, "no figure was sized to its body");
}

#[test]
fn a_strobe_puts_its_frames_side_by_side_each_over_its_time() {
    let body = male50();
    let postures = postures(&body);
    let chosen: Vec<_> = postures
        .iter()
        .step_by(postures.len() / 8)
        .take(8)
        .collect();
    let evaluations: Vec<_> = chosen
        .iter()
        .map(|p| evaluate_static(&body, p, 100.0, &Options::default()).unwrap())
        .collect();
    let poses: Vec<Pose> = evaluations
        .iter()
        .enumerate()
        .map(|(n, e)| Pose {
            kinematics: &e.kinematics,
            load: 100.0,
            time: Some(0.25 * n as f64),
        })
        .collect();
    let area = Box2 {
        left: 0.0,
        top: 0.0,
        right: 1100.0,
        bottom: 376.0,
    };
    let l = stick::layout(&poses, area, false, Units::Si);
    assert_labels_clear(&l, "strobe");
    let column = 1100.0 / 8.0;
    for (n, f) in l.frames.iter().enumerate() {
        let t = f.time_label.as_ref().expect("a time under every frame");
        assert_eq!(t.text, format!("{:.2} s", 0.25 * n as f64));
        let xs = f.links.iter().flat_map(|&(a, b)| [a.0, b.0]);
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| {
            (a.0.min(x), a.1.max(x))
        });
        // In its own column, centred: the frames fill the width, none left empty.
        let centre = (n as f64 + 0.5) * column;
        assert!(
            lo >= n as f64 * column && hi <= (n + 1) as f64 * column,
            "frame {n}"
        );
        let load = f.load.unwrap().1;
        let mid = 0.5 * (lo.min(load.left) + hi.max(load.right));
        assert!(
            (mid - centre).abs() < 1.0,
            "frame {n}: centred at {mid}, not {centre}"
        );
        // The time under the floor, under its frame.
        assert!(t.at.top > l.floor.0 .1 && (0.5 * (t.at.left + t.at.right) - centre).abs() < 1.0);
    }
}

// ---- the SVGs the binary writes ----

/// An attribute of an SVG element's opening tag.
fn attr(tag: &str, name: &str) -> Option<f64> {
    let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    let end = tag[start..].find('"')? + start;
    tag[start..end].parse().ok()
}

struct Svg {
    width: f64,
    height: f64,
    /// (text, box): top-left anchored as plotters writes it, the box from the font size.
    texts: Vec<(String, Box2)>,
    polylines: Vec<Vec<(f64, f64)>>,
    circles: Vec<(f64, f64)>,
}

fn read_svg(path: &std::path::Path) -> Svg {
    let s = std::fs::read_to_string(path).unwrap();
    let head = &s[..s.find('>').unwrap()];
    let (width, height) = (attr(head, "width").unwrap(), attr(head, "height").unwrap());
    assert!(
        head.contains(&format!("viewBox=\"0 0 {width} {height}\"")),
        "{head}"
    );
    let mut texts = Vec::new();
    let mut polylines = Vec::new();
    let mut circles = Vec::new();
    for part in s.split('<').skip(1) {
        if part.starts_with("text ") {
            let (tag, content) = part.split_once('>').unwrap();
            if tag.contains("transform=") {
                // A y axis's description, turned: no box of the page's axes.
                continue;
            }
            let text = content.trim().replace("&amp;", "&");
            let (x, y, size) = (
                attr(tag, "x").unwrap(),
                attr(tag, "y").unwrap(),
                attr(tag, "font-size").unwrap(),
            );
            // The drawer's estimate of a text's width (0.62 em a character, from above);
            // plotters anchors by `text-anchor` and shifts by `dy` (top, centre, bottom).
            let w = 0.62 * size * text.chars().count() as f64;
            let left = if tag.contains("text-anchor=\"middle\"") {
                x - 0.5 * w
            } else if tag.contains("text-anchor=\"end\"") {
                x - w
            } else {
                x
            };
            let top = if tag.contains("dy=\"0.76em\"") {
                y
            } else if tag.contains("dy=\"0.5ex\"") {
                y - 0.5 * size
            } else {
                y - size
            };
            let at = Box2 {
                left,
                top,
                right: left + w,
                bottom: top + size,
            };
            texts.push((text, at));
        } else if part.starts_with("polyline ") {
            let start = part.find("points=\"").unwrap() + 8;
            let end = part[start..].find('"').unwrap() + start;
            polylines.push(
                part[start..end]
                    .split_whitespace()
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect(),
            );
        } else if part.starts_with("circle ") {
            circles.push((attr(part, "cx").unwrap(), attr(part, "cy").unwrap()));
        }
    }
    Svg {
        width,
        height,
        texts,
        polylines,
        circles,
    }
}

const JOINTS: [&str; 7] = [
    "ankle", "knee", "hip", "L5/S1", "shoulder", "elbow", "wrist",
];

/// Whether `svg` has a horizontal line at least `min` px long, and the scale bar's text.
fn floor_and_bar(svg: &Svg, min: f64) -> bool {
    let horizontal = |p: &Vec<(f64, f64)>| p.len() == 2 && p[0].1 == p[1].1;
    svg.polylines
        .iter()
        .any(|p| horizontal(p) && (p[1].0 - p[0].0).abs() >= min)
        && svg.texts.iter().any(|t| t.0 == "0.5 m")
}

/// Every joint named once, its label crossing no line of the picture, every circle (the
/// joints and centres of mass; the charts' markers) inside the view.
fn assert_figure(svg: &Svg, what: &str) {
    for joint in JOINTS {
        let labels: Vec<_> = svg.texts.iter().filter(|t| t.0 == joint).collect();
        assert_eq!(
            labels.len(),
            1,
            "{what}: {joint} labelled {} times",
            labels.len()
        );
        let b = labels[0].1;
        for line in &svg.polylines {
            for seg in line.windows(2) {
                assert!(
                    !b.crossed_by(seg[0], seg[1]),
                    "{what}: the label {joint:?} at {b:?} crosses {:?}–{:?}",
                    seg[0],
                    seg[1]
                );
            }
        }
    }
    for &c in &svg.circles {
        assert!(
            c.0 >= 0.0 && c.0 <= svg.width && c.1 >= 0.0 && c.1 <= svg.height,
            "{what}: {c:?}"
        );
    }
    for (t, b) in &svg.texts {
        assert!(
            b.left >= 0.0 && b.bottom <= svg.height,
            "{what}: {t:?} outside the view"
        );
    }
}

#[test]
fn the_binary_writes_figures_and_a_strobe_that_read_at_a_glance() {
    let dir = tempfile::tempdir().unwrap();
    let figure = dir.path().join("static.svg");
    sagittal()
        .args([
            "static",
            "--posture",
            "60,120,30,-90,-60,-60",
            "--load",
            "150",
            "--figure",
        ])
        .arg(&figure)
        .assert()
        .success();
    let svg = read_svg(&figure);
    assert_figure(&svg, "static --figure");
    assert!(
        floor_and_bar(&svg, 0.95 * svg.width),
        "static --figure: no floor or scale bar"
    );
    assert!(
        svg.texts.iter().any(|t| t.0 == "150 N"),
        "static --figure: the load unnamed"
    );
    // Cropped: the links' horizontal extent takes all but the labels' room.
    let links: Vec<f64> = svg
        .polylines
        .iter()
        .filter(|p| p.len() == 2 && p[0].1 != p[1].1)
        .flat_map(|p| p.iter().map(|q| q.0))
        .collect();
    let (lo, hi) = links
        .iter()
        .fold((f64::INFINITY, 0.0f64), |a, &x| (a.0.min(x), a.1.max(x)));
    assert!(
        lo < 0.2 * svg.width && hi > 0.6 * svg.width,
        "static --figure: {lo}..{hi} of {}",
        svg.width
    );

    let plot = dir.path().join("critical.svg");
    sagittal()
        .args([
            "critical",
            "--range",
            "floor-knuckle",
            "--load",
            "100",
            "--plot",
        ])
        .arg(&plot)
        .assert()
        .success();
    let svg = read_svg(&plot);
    assert_figure(&svg, "critical --plot");
    assert!(
        floor_and_bar(&svg, 400.0),
        "critical --plot: no floor or scale bar"
    );

    let plot = dir.path().join("dynamic.svg");
    let out = sagittal()
        .args([
            "dynamic",
            "--from",
            "60,120,20,-90,-80,-80",
            "--to",
            "90,90,90,-90,-90,-90",
            "--mean-velocity",
            "25",
            "--load",
            "150",
            "--samples",
            "12",
            "--json",
            "--plot",
        ])
        .arg(&plot)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let report: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let instants = report["samples"].as_array().expect("samples").len();
    let svg = read_svg(&plot);
    assert!(
        floor_and_bar(&svg, 0.95 * svg.width),
        "dynamic --plot: no floor or scale bar"
    );
    let times: Vec<&(String, Box2)> = svg
        .texts
        .iter()
        .filter(|t| t.0.ends_with(" s") && t.0[..t.0.len() - 2].parse::<f64>().is_ok())
        .collect();
    assert_eq!(
        times.len(),
        instants.min(8),
        "dynamic --plot: one time per frame"
    );
    // The frames fill the width: the first time in the first eighth, the last in the last.
    let centre = |b: &Box2| 0.5 * (b.left + b.right);
    let (first, last) = (centre(&times[0].1), centre(&times[times.len() - 1].1));
    let column = svg.width / times.len() as f64;
    assert!((first - 0.5 * column).abs() < 2.0 && (last - (svg.width - 0.5 * column)).abs() < 2.0);
    for (_, b) in &times {
        assert!(
            b.bottom - b.top > 0.9 * TEXT_PX,
            "time labels at the text size"
        );
    }
}

// ---- the motion plots: drawn from the whole motion ----

/// A dynamic plot's marks read back from its SVG: the curve (the one polyline of at least 500
/// points), the circles with their radii (the printed instants r = 4, the peak r = 6), the
/// limit line (the long horizontal polyline of the chart, red) and the texts.
struct MotionSvg {
    curve: Vec<(f64, f64)>,
    circles: Vec<(f64, f64, f64)>,
    limit_y: Option<f64>,
    texts: Vec<String>,
}

fn read_motion_svg(path: &std::path::Path) -> MotionSvg {
    let s = std::fs::read_to_string(path).unwrap();
    let mut curve = Vec::new();
    let mut circles = Vec::new();
    let mut limit_y = None;
    let mut texts = Vec::new();
    for part in s.split('<').skip(1) {
        if part.starts_with("polyline ") {
            let start = part.find("points=\"").unwrap() + 8;
            let end = part[start..].find('"').unwrap() + start;
            let points: Vec<(f64, f64)> = part[start..end]
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            if points.len() >= 500 {
                assert!(curve.is_empty(), "two curves");
                curve = points;
            } else if part.contains("stroke=\"#C82828\"")
                && points.len() == 2
                && points[0].1 == points[1].1
            {
                // The chart's; the legend's sample of it comes after.
                limit_y = limit_y.or(Some(points[0].1));
            }
        } else if part.starts_with("circle ") {
            circles.push((
                attr(part, "cx").unwrap(),
                attr(part, "cy").unwrap(),
                attr(part, "r").unwrap(),
            ));
        } else if part.starts_with("text ") {
            let (_, content) = part.split_once('>').unwrap();
            texts.push(content.trim().to_string());
        }
    }
    MotionSvg {
        curve,
        circles,
        limit_y,
        texts,
    }
}

/// Runs `args` with `--json` and the plot written to `option`'s file; the JSON and the plot.
fn motion_plot(args: &[&str], option: &str) -> (serde_json::Value, MotionSvg) {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("plot.svg");
    let out = sagittal()
        .args(args)
        .args(["--json", option])
        .arg(&plot)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    (
        serde_json::from_slice(&out).unwrap(),
        read_motion_svg(&plot),
    )
}

/// The peak a motion plot draws is the peak the JSON states, read three ways from the SVG:
/// the peak's label (to its printed digits), the peak marker's pixel mapped back through the
/// printed instants' markers (whose values the JSON states; within a pixel and a half, the
/// rounding of plotters' integer coordinates on each of three points), and the curve's
/// highest vertex, which is the marker's (the curve holds the peak's instant). The curve has
/// at least 500 points, and the printed instants are marked on it. Before issue 25 the plot
/// joined the five printed instants and drew its dot at the highest of them.
fn assert_peak_drawn(json: &serde_json::Value, svg: &MotionSvg, what: &str) {
    assert!(svg.curve.len() >= 500, "{what}: {} points", svg.curve.len());
    let (peak_t, peak_c) = (
        json["peak"]["t"].as_f64().unwrap(),
        json["peak"]["compression"].as_f64().unwrap(),
    );
    let label = svg
        .texts
        .iter()
        .find_map(|t| t.strip_prefix("peak "))
        .unwrap_or_else(|| panic!("{what}: no peak label in {:?}", svg.texts));
    let words: Vec<&str> = label.split(' ').collect();
    // `peak 3835.0 N at t = 0.3579 s`
    let (c, t): (f64, f64) = (words[0].parse().unwrap(), words[5].parse().unwrap());
    assert!(
        (c - peak_c).abs() <= 0.05 + 1e-9,
        "{what}: label {label}, JSON {peak_c}"
    );
    assert!(
        (t - peak_t).abs() <= 5e-5 + 1e-12,
        "{what}: label {label}, JSON {peak_t}"
    );

    // The chart's marks (the legend under it draws one of each kind).
    let bottom = svg.curve.iter().map(|p| p.1).fold(0.0, f64::max);
    let marks: Vec<_> = svg.circles.iter().filter(|c| c.1 <= bottom + 0.5).collect();
    let peaks: Vec<_> = marks.iter().filter(|c| c.2 == 6.0).collect();
    assert_eq!(peaks.len(), 1, "{what}: one peak marker");
    let (px, py) = (peaks[0].0, peaks[0].1);
    let printed: Vec<_> = marks.iter().filter(|c| c.2 == 4.0).collect();
    let samples = json["samples"].as_array().unwrap();
    assert_eq!(
        printed.len(),
        samples.len(),
        "{what}: a marker per printed instant"
    );
    // The time and compression scales from the printed instants farthest apart.
    let value = |k: usize| {
        (
            samples[k]["t"].as_f64().unwrap(),
            samples[k]["l5s1"]["compression"].as_f64().unwrap(),
        )
    };
    let n = samples.len() - 1;
    let (lo, hi) = (0..=n).fold((0, 0), |(lo, hi), k| {
        (
            if value(k).1 < value(lo).1 { k } else { lo },
            if value(k).1 > value(hi).1 { k } else { hi },
        )
    });
    let per_s = (printed[n].0 - printed[0].0) / (value(n).0 - value(0).0);
    let per_n = (printed[hi].1 - printed[lo].1) / (value(hi).1 - value(lo).1);
    let t_drawn = value(0).0 + (px - printed[0].0) / per_s;
    let c_drawn = value(lo).1 + (py - printed[lo].1) / per_n;
    assert!(
        (t_drawn - peak_t).abs() * per_s.abs() <= 1.5,
        "{what}: the peak drawn at t = {t_drawn}, the JSON's at {peak_t}"
    );
    assert!(
        (c_drawn - peak_c).abs() * per_n.abs() <= 1.5,
        "{what}: the peak drawn at {c_drawn}, the JSON's {peak_c}"
    );
    let top = svg.curve.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    assert!(
        (top - py).abs() <= 0.5,
        "{what}: the curve's top at y = {top}, the peak marker at {py}"
    );
    for m in &printed {
        assert!(
            svg.curve
                .iter()
                .any(|p| (p.0 - m.0).abs() <= 0.5 && (p.1 - m.1).abs() <= 0.5),
            "{what}: the printed instant at {m:?} is off the curve"
        );
    }
}

const ISSUE_MOTION: [&str; 6] = [
    "--from",
    "90,90,10,-90,-90,-90",
    "--to",
    "90,90,80,-90,-90,-90",
    "--duration",
    "2",
];

#[test]
fn the_dynamic_plot_draws_the_whole_motion_and_its_peak_is_the_printouts() {
    let mut args = vec!["dynamic"];
    args.extend(ISSUE_MOTION);
    args.extend(["--load", "200"]);
    let (json, svg) = motion_plot(&args, "--plot");
    assert_peak_drawn(&json, &svg, "dynamic --plot");
    // Within the limit: no crossing to label.
    assert!(!svg.texts.iter().any(|t| t.starts_with("crosses the limit")));
}

/// Over the limit, each crossing labelled with its time: the curve is above the limit line
/// between them, below outside.
#[test]
fn a_motion_over_the_limit_labels_where_it_crosses_it() {
    let mut args = vec!["dynamic"];
    args.extend(ISSUE_MOTION);
    args.extend(["--load", "450"]);
    let (json, svg) = motion_plot(&args, "--plot");
    assert_peak_drawn(&json, &svg, "dynamic --plot over the limit");
    let crossings: Vec<f64> = svg
        .texts
        .iter()
        .filter_map(|t| t.strip_prefix("crosses the limit at t = "))
        .map(|t| t.trim_end_matches(" s").parse().unwrap())
        .collect();
    assert!(!crossings.is_empty(), "{:?}", svg.texts);
    let limit_y = svg.limit_y.expect("a limit line");
    let samples = json["samples"].as_array().unwrap();
    for s in samples {
        let t = s["t"].as_f64().unwrap();
        let over = !s["l5s1"]["within_limit"].as_bool().unwrap();
        // An odd number of crossings before t: over the limit at t.
        let before = crossings.iter().filter(|&&c| c < t).count();
        let starts_over = svg.curve[0].1 < limit_y;
        assert_eq!(
            over,
            starts_over ^ (before % 2 == 1),
            "t = {t}: {crossings:?}"
        );
    }
}

/// max-load --dynamic draws the motion at its largest safe load: its peak reaches the limit
/// line (before issue 25 the curve of the printed instants stayed under it).
#[test]
fn the_max_load_plot_reaches_the_limit_where_the_printout_says() {
    let mut args = vec!["max-load", "--dynamic"];
    args.extend(ISSUE_MOTION);
    let (json, svg) = motion_plot(&args, "--plot");
    assert_peak_drawn(&json, &svg, "max-load --dynamic --plot");
    let top = svg.curve.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let limit_y = svg.limit_y.expect("a limit line");
    assert!(
        (top - limit_y).abs() <= 1.0,
        "the curve's top {top}, the limit {limit_y}"
    );
}

/// The issue-25 posture, the grip at floor level: the load stands on the floor (its box not
/// under the floor line), and its label, the joints' and the scale bar's miss every line and
/// one another (before, the box hung under the floor and "200 N" sat on the scale bar).
#[test]
fn a_load_at_floor_level_stands_on_the_floor_and_its_label_is_clear() {
    let body = male50();
    let p = Posture::from_array([50.0, 125.0, -20.0, -130.0, -110.0, -155.0]).unwrap();
    let e = evaluate_static(&body, &p, 200.0, &Options::default()).unwrap();
    let pose = Pose {
        kinematics: &e.kinematics,
        load: 200.0,
        time: None,
    };
    for units in [Units::Si, Units::Us] {
        let (w, h) = stick::single_size(&pose, 664, 500);
        let area = Box2 {
            left: 0.0,
            top: 0.0,
            right: w as f64,
            bottom: h as f64,
        };
        let l = stick::layout(&[pose], area, true, units);
        let what = format!("floor-level grip, {units:?}");
        assert_labels_clear(&l, &what);
        let (_, b) = l.frames[0].load.expect("a load");
        assert!(
            b.bottom <= l.floor.0 .1 + 1e-9,
            "{what}: box {b:?} under the floor {:?}",
            l.floor
        );
        let expected = match units {
            Units::Si => "200 N",
            Units::Us => "45 lbf",
        };
        assert_eq!(l.frames[0].load_label.as_ref().unwrap().text, expected);
        assert_eq!(
            l.scale_label.text,
            if units == Units::Si {
                "0.5 m"
            } else {
                "1.5 ft"
            }
        );
    }
}

/// `--units us` reaches the figures: the stick figure's load, caption and scale bar, the
/// motion plot's axis, peak and limit, the critical plot's axes, band and worst posture — no
/// "N" or "m" left — and critical's default band is 2 in (before issue 25 it read 0.05 as
/// inches: 598 bands of floor-knuckle's 29.9 in).
#[test]
fn units_us_reach_every_figure_and_the_default_band() {
    let dir = tempfile::tempdir().unwrap();
    let si_words = |texts: &[String]| -> Vec<String> {
        texts
            .iter()
            .filter(|t| {
                t.split([' ', '(', ')', ','])
                    .any(|w| w == "N" || w == "m" || w == "cm")
            })
            .cloned()
            .collect()
    };
    let run = |name: &str, args: &[&str]| -> (Vec<String>, serde_json::Value) {
        let file = dir.path().join(name);
        let out = sagittal()
            .arg(args[0])
            .args(["--units", "us"])
            .args(&args[1..])
            .arg(&file)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let texts = read_motion_svg(&file).texts;
        let json = serde_json::from_slice(&out).unwrap_or(serde_json::Value::Null);
        (texts, json)
    };
    let (texts, _) = run(
        "static.svg",
        &[
            "static",
            "--posture",
            "50,125,-20,-130,-110,-155",
            "--load",
            "45",
            "--figure",
        ],
    );
    assert_eq!(si_words(&texts), Vec::<String>::new(), "static: {texts:?}");
    for t in ["45 lbf", "1.5 ft"] {
        assert!(
            texts.iter().any(|x| x == t),
            "static: no {t:?} in {texts:?}"
        );
    }
    assert!(
        texts.iter().any(|x| x.contains("lbf, limit 1275 lbf")),
        "{texts:?}"
    );

    let mut args = vec!["dynamic"];
    args.extend(ISSUE_MOTION);
    args.extend(["--load", "45", "--plot"]);
    let (texts, _) = run("dynamic.svg", &args);
    assert_eq!(si_words(&texts), Vec::<String>::new(), "dynamic: {texts:?}");
    for t in ["compression (lbf)", "limit 1274.7 lbf", "1.5 ft"] {
        assert!(
            texts.iter().any(|x| x == t),
            "dynamic: no {t:?} in {texts:?}"
        );
    }
    assert!(texts
        .iter()
        .any(|x| x.starts_with("peak ") && x.contains(" lbf at t = ")));

    let file = dir.path().join("critical.svg");
    let out = sagittal()
        .args([
            "critical",
            "--range",
            "floor-knuckle",
            "--units",
            "us",
            "--json",
            "--plot",
        ])
        .arg(&file)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let json: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let texts = read_motion_svg(&file).texts;
    assert_eq!(
        si_words(&texts),
        Vec::<String>::new(),
        "critical: {texts:?}"
    );
    for t in [
        "floor-knuckle: worst L5/S1 compression per 2 in band",
        "grip height above the floor (in)",
        "compression (lbf)",
        "1.5 ft",
    ] {
        assert!(
            texts.iter().any(|x| x == t),
            "critical: no {t:?} in {texts:?}"
        );
    }
    // 2 in = 0.0508 m, in the JSON's SI; floor-knuckle's 29.9 in in 15 bands.
    assert!(
        (json["band"].as_f64().unwrap() - 0.0508).abs() < 1e-12,
        "{}",
        json["band"]
    );
    assert_eq!(json["bands"].as_array().unwrap().len(), 15);
}
