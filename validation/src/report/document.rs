//! The report as one list of blocks — headings, paragraphs, lists, tables, preformatted text
//! and figures — built once from the suite's results; `report.md` and `index.html` are two
//! renderings of it (`markdown`, `html`), so that a heading, a table or a reproduce line cannot
//! differ between them. A figure carries the data its plot draws and its caption; only the
//! HTML draws figures.

use crate::crosscheck::metrics::{CaseSeries, Channel, Class};
use crate::crosscheck::suite::{
    CaseErrorJson, ConvergenceJson, PlotData, ReplayFaultJson, SectionJson, ValidationReport,
    WorstCaseJson,
};
use crate::number::without_negative_zeros;
use crate::paper::fig5::Fig5Report;

/// A run of text and how it is set.
#[derive(Debug, Clone, PartialEq)]
pub enum Span {
    Text(String),
    Code(String),
    Strong(String),
    /// A verdict: marked as a pass or a failure (and strong where `strong`).
    Verdict {
        text: String,
        pass: bool,
        strong: bool,
    },
    /// A colour key of a figure's caption: the colour's index in the report's palette.
    Key {
        colour: usize,
        text: String,
    },
}

/// What a figure draws: the data each plot needs.
#[derive(Debug, Clone, Copy)]
pub enum Plot<'a> {
    /// A worst case over its motion: model and engine on its worst channel, their difference.
    Series(&'a CaseSeries),
    /// A worst case at one posture: every channel, model and engine, their difference.
    Posture(&'a CaseSeries),
    /// Per section, each channel's largest relative error against the section's tolerances.
    Channels(&'a [SectionJson]),
    /// The constraint probe's relative error against dt, per case, with its fitted order.
    Convergence(&'a [ConvergenceJson]),
    /// Case study 1's compression against the trunk angle.
    Fig5(&'a Fig5Report),
}

/// A plot under its caption.
#[derive(Debug, Clone)]
pub struct Figure<'a> {
    pub plot: Plot<'a>,
    pub caption: Vec<Span>,
}

/// One block of the report.
#[derive(Debug, Clone)]
pub enum Block<'a> {
    /// A heading of level 1 to 3.
    Heading(u8, String),
    Paragraph(Vec<Span>),
    /// Items, each with the figure that belongs to it (drawn in the HTML only).
    List(Vec<(Vec<Span>, Option<Figure<'a>>)>),
    Table {
        header: Vec<String>,
        rows: Vec<Vec<Vec<Span>>>,
    },
    /// Text shown as it is, in a fixed-width font.
    Preformatted(String),
    /// A figure on its own (drawn in the HTML only).
    Figure(Figure<'a>),
}

fn text(s: impl Into<String>) -> Span {
    Span::Text(s.into())
}

fn plain(s: impl Into<String>) -> Vec<Span> {
    vec![text(s)]
}

fn verdict(pass: bool) -> &'static str {
    if pass {
        "PASS"
    } else {
        "FAIL"
    }
}

fn e2(v: f64) -> String {
    format!("{v:.2e}")
}

fn opt_e2(v: Option<f64>) -> String {
    v.map_or("—".into(), e2)
}

/// A table whose cells are all plain text.
fn plain_table(header: &[&str], rows: Vec<Vec<String>>) -> Block<'static> {
    Block::Table {
        header: header.iter().map(|h| h.to_string()).collect(),
        rows: rows
            .into_iter()
            .map(|r| r.into_iter().map(plain).collect())
            .collect(),
    }
}

/// The result of a section: its verdict and what did not pass.
pub fn section_result(sec: &SectionJson) -> String {
    let over = sec.failures - sec.probe_failures;
    if sec.probe_failures == 0 {
        format!("{} ({over} over)", verdict(sec.pass))
    } else {
        format!(
            "{} ({over} over, {} probe failed)",
            verdict(sec.pass),
            sec.probe_failures
        )
    }
}

/// How the stabilised replay saw a fault, in a few words.
pub fn replay_verdict(r: &ReplayFaultJson) -> String {
    if !r.visible {
        "not visible (no joint moment changes)".into()
    } else if r.diverged_cases > 0 {
        format!(
            "caught ({} case(s) diverged; elsewhere up to {:.1e} × tolerance)",
            r.diverged_cases, r.error_over_tolerance
        )
    } else if r.detected {
        format!("caught ({:.1e} × tolerance)", r.error_over_tolerance)
    } else {
        format!("MISSED ({:.1e} × tolerance)", r.error_over_tolerance)
    }
}

pub const REPLAY_CONVERGENCE_NOTE: &str = "The stabilised replay is driven by the model's joint \
    moments plus PD feedback on the prescribed motion (ωn = 120 rad/s, ζ = 1, through rapier's \
    mass matrix). The feedback share is the feedback's largest torque over the case's largest \
    model joint moment; the tracking error the largest link-angle deviation. With the model \
    right, all the feedback corrects is rapier's first-order integration error, so both halve \
    with dt (observed order near 1; on a fast motion whose 1 ms replay strays tenths of a \
    radian the coarse pair is outside the asymptotic range and its order reads otherwise); an \
    error in the model's moments is a feedback that does not shrink.";

/// The caption's key to the error plots' markers.
pub const MARKER_KEY: &str = "● Fx, ▲ Fy, ✕ M, ◆ other channels (compression, …)";

/// The unit of a channel, from its name's quantity (`knee.moment`, `l5s1.compression`).
pub fn unit_of(channel: &str) -> &'static str {
    if channel.ends_with(".moment") {
        "N·m"
    } else {
        "N"
    }
}

/// The largest error's channel of a case, by its relative error.
pub fn worst_channel(s: &CaseSeries) -> usize {
    let rel = s.relative_errors();
    rel.iter()
        .enumerate()
        .fold((0, -1.0), |a, (i, &e)| if e > a.1 { (i, e) } else { a })
        .0
}

/// `n` and `noun`, the noun plural unless `n` is 1 ("1 case", "2 cases").
pub(crate) fn plural(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// The label of the section's case `index` (`case_errors[].index`).
fn case_label(sec: &SectionJson, index: usize) -> String {
    sec.case_errors
        .iter()
        .find(|c| c.index == index)
        .map_or_else(|| format!("case {}", index + 1), |c| c.label.clone())
}

/// Which rule picked a section's worst case, and, where the case of the largest error is
/// another (cases with tolerances of their own), that case too: both are shown.
fn worst_case_rule(sec: &SectionJson, w: &WorstCaseJson) -> String {
    if w.failure.is_some() {
        return " Picked as the first case whose probe failed.".into();
    }
    let largest = sec
        .case_errors
        .iter()
        .filter(|c| c.relative_error.is_some())
        .max_by(|a, b| {
            let key = |c: &&CaseErrorJson| c.relative_error.unwrap_or(0.0);
            key(a).total_cmp(&key(b))
        });
    let rule = " Picked by the largest error relative to its case's own tolerance (error ÷ \
                tolerance)";
    match largest {
        Some(c) if c.index != w.index => format!(
            "{rule}: {} of its tolerance; the largest error itself is {}'s, {} against {} \
             ({} of its tolerance).",
            ratio(w.relative_error, w.tolerance),
            c.label,
            c.relative_error.map_or("—".into(), e2),
            c.tolerance.map_or("—".into(), e2),
            ratio(c.relative_error, c.tolerance),
        ),
        _ => format!("{rule}; it is also the case of the largest error."),
    }
}

/// error ÷ tolerance, as a percentage.
fn ratio(e: Option<f64>, t: Option<f64>) -> String {
    match (e, t) {
        (Some(e), Some(t)) if t > 0.0 => format!("{:.0}%", 100.0 * e / t),
        _ => "—".into(),
    }
}

/// A section's worst case as a list item: what it is, where it is worst (or how its probe
/// failed), the two command lines that reproduce it, and the plot of its series.
fn worst_case_item<'a>(
    sec: &SectionJson,
    w: &WorstCaseJson,
    plots: &'a PlotData,
) -> (Vec<Span>, Option<Figure<'a>>) {
    let what = match (&w.failure, w.relative_error, w.tolerance) {
        (Some(f), _, _) => format!("the {} probe failed: {}", f.probe, f.reason),
        (None, Some(e), Some(t)) => {
            let at = w
                .worst
                .as_ref()
                .map(|p| {
                    format!(
                        " (worst at {} t = {} s: model {}, engine {})",
                        p.channel, p.t, p.model, p.engine
                    )
                })
                .unwrap_or_default();
            format!("relative error {} against {}{at}", e2(e), e2(t))
        }
        _ => "no comparison".into(),
    };
    let spans = vec![
        Span::Strong(sec.name.into()),
        text(format!(": {} — {what}. Reproduce with ", w.label)),
        Span::Code(w.model_command.clone()),
        text(" and "),
        Span::Code(w.engine_command.clone()),
        text("."),
        text(worst_case_rule(sec, w)),
    ];
    // The plot of this very case: the series recorded under the section's name and the
    // worst case's label, so that the caption and the plot cannot come from two cases.
    let series = plots
        .worst_series
        .iter()
        .find(|(section, label, _)| section == sec.name && *label == w.label);
    let figure = series.and_then(|(section, label, series)| {
        if series.t.len() > 1 {
            let ch = Channel::all()[worst_channel(series)].name();
            Some(Figure {
                plot: Plot::Series(series),
                caption: vec![
                    text(format!(
                        "{section}: {label}, its worst channel {ch} over the motion. Above: "
                    )),
                    Span::Key {
                        colour: 0,
                        text: "model (thick)".into(),
                    },
                    Span::Key {
                        colour: 1,
                        text: "engine (thin)".into(),
                    },
                    text(format!("; below: engine − model, {}.", unit_of(&ch))),
                ],
            })
        } else if !series.model.is_empty() {
            Some(Figure {
                plot: Plot::Posture(series),
                caption: vec![
                    text(format!(
                        "{section}: {label}, one posture: every channel. Above: "
                    )),
                    Span::Key {
                        colour: 0,
                        text: "model".into(),
                    },
                    text(format!(" markers by quantity ({MARKER_KEY}), ")),
                    Span::Key {
                        colour: 1,
                        text: "engine".into(),
                    },
                    text(" rings; below: engine − model, N or N·m."),
                ],
            })
        } else {
            None
        }
    });
    (spans, figure)
}

/// The report's blocks, in order.
pub fn document<'a>(r: &'a ValidationReport, plots: &'a PlotData) -> Vec<Block<'a>> {
    let m = &r.metadata;
    let mut d: Vec<Block> = Vec::new();
    // Cases per kind over the sections (a posture checked by two probes counts twice): the
    // sections are named `<probe>-static` and `<probe>-motion`.
    let counted = |kind: &str| -> usize {
        r.sections
            .iter()
            .filter(|sec| sec.name.ends_with(kind))
            .map(|sec| sec.cases)
            .sum()
    };
    d.push(Block::Heading(1, "sagittal validation report".into()));
    d.push(Block::Paragraph(vec![
        Span::Verdict {
            text: format!("Overall: {}.", verdict(r.pass)),
            pass: r.pass,
            strong: true,
        },
        text(format!(
            " Seed {}, {}{}; checked: {} and {} over all sections. sagittal {}, rapier2d {} \
             ({}). Wall time is in ",
            m.seed,
            plural(m.cases, "random static case"),
            if m.thorough { " (thorough: ×5)" } else { "" },
            plural(counted("static"), "static case"),
            plural(counted("motion"), "motion"),
            m.sagittal_version,
            m.rapier_version,
            m.precision
        )),
        Span::Code("timing.json".into()),
        text(" (kept out of "),
        Span::Code("report.json".into()),
        text(", which is byte-identical for the same arguments)."),
    ]));

    d.push(Block::Heading(2, "Sections".into()));
    d.push(Block::Table {
        header: [
            "section",
            "probe",
            "dt (s)",
            "iterations",
            "cases",
            "max relative error",
            "result",
            "tolerance",
        ]
        .map(String::from)
        .to_vec(),
        rows: r
            .sections
            .iter()
            .map(|sec| {
                vec![
                    plain(sec.name),
                    plain(sec.probe),
                    plain(format!("{:e}", sec.dt)),
                    plain(sec.iterations.to_string()),
                    plain(sec.cases.to_string()),
                    plain(opt_e2(sec.max_relative_error)),
                    vec![Span::Verdict {
                        text: section_result(sec),
                        pass: sec.pass,
                        strong: false,
                    }],
                    plain(sec.tolerance_rule),
                ]
            })
            .collect(),
    });

    d.push(Block::Heading(2, "Worst cases".into()));
    d.push(Block::List(
        r.sections
            .iter()
            .filter_map(|sec| sec.worst_case.as_ref().map(|w| (sec, w)))
            .map(|(sec, w)| worst_case_item(sec, w, plots))
            .collect(),
    ));

    d.push(Block::Heading(2, "Channels".into()));
    d.push(Block::Paragraph(plain(
        "Per section and channel: max |error| (N or N·m) with the case and instant where it \
         occurs, RMS, NRMS (by the model's peak-to-peak), relative L2, and the largest \
         per-case relative error.",
    )));
    d.push(Block::Paragraph(plain(format!(
        "A relative error is |engine − model| over the scale of the channel's class in its case: \
         Fx and Fy over {}; moments over {}; the L5/S1 compression and shear over {}. The \
         engine's compression and shear are its own: its L5/S1 load resolved along its own \
         torso body by the erector rule (5 cm behind the disc, parallel to the torso).",
        Class::Force.scale_name(),
        Class::Moment.scale_name(),
        Class::Disc.scale_name()
    ))));
    d.push(Block::Figure(Figure {
        plot: Plot::Channels(&r.sections),
        caption: plain(format!(
            "Largest per-case relative error of each channel, per section, log axis: \
             {MARKER_KEY}; a hollow ring marked \"= 0\" on the axis' floor is an exact zero. \
             Dashed red: the section's tolerance (two lines where cases have their own: the \
             strictest and the loosest)."
        )),
    }));
    for sec in &r.sections {
        d.push(Block::Heading(3, sec.name.into()));
        d.push(plain_table(
            &[
                "channel",
                "max abs error",
                "at (case, t s)",
                "RMS",
                "NRMS",
                "rel L2",
                "max rel",
            ],
            sec.channels
                .iter()
                .map(|c| {
                    vec![
                        c.channel.clone(),
                        e2(c.max_abs_error),
                        // The case by its label, as every other table, plot and worst
                        // case names it (one numbering: the labels count from 1).
                        c.worst
                            .map(|w| format!("{}, {:.3}", case_label(sec, w.case), w.t))
                            .unwrap_or_default(),
                        e2(c.rms),
                        opt_e2(c.nrms),
                        opt_e2(c.relative_l2),
                        e2(c.max_relative_error),
                    ]
                })
                .collect(),
        ));
    }

    d.push(Block::Heading(
        2,
        "Convergence of the constraint probe in dt".into(),
    ));
    d.push(plain_table(
        &[
            "case",
            "relative error at dt = 1, 2, 4 ms",
            "observed order",
            "fitted order",
            "Richardson at dt → 0",
            "peak compression: observed order",
            "extrapolated − model (N)",
            "GCI",
        ],
        convergence_rows(r),
    ));
    d.push(Block::Figure(Figure {
        plot: Plot::Convergence(&r.convergence),
        caption: {
            let mut c = plain(
                "Relative error of the constraint probe against dt, log-log: points per case \
                 with the fitted order as a line through them; ",
            );
            for (k, conv) in r.convergence.iter().enumerate() {
                if k > 0 {
                    c.push(text(" "));
                }
                c.push(Span::Key {
                    colour: k,
                    text: format!(
                        "{} {} (fitted order {})",
                        super::SHAPES[super::series_style(k).1],
                        conv.case,
                        conv.relative_error
                            .fitted_order
                            .map_or("—".into(), |p| format!("{p:.2}"))
                    ),
                });
            }
            c.push(text(". Dashed grey: slope 1 (first order)."));
            c
        },
    }));

    d.push(Block::Heading(
        2,
        "Convergence of the stabilised replay in dt".into(),
    ));
    d.push(Block::Paragraph(plain(REPLAY_CONVERGENCE_NOTE)));
    d.push(plain_table(
        &[
            "case",
            "feedback share at dt = 0.25, 0.5, 1 ms",
            "observed order",
            "tracking error (rad) at dt = 0.25, 0.5, 1 ms",
            "observed order",
        ],
        replay_convergence_rows(r),
    ));

    if let Some(faults) = &r.faults {
        d.push(Block::Heading(
            2,
            "Seeded faults against the inverse probe".into(),
        ));
        d.push(Block::Paragraph(plain(
            "The replay column: the same fault through the replay-motion section (the replay \
             driven by the faulty model's moments); a fault that changes no joint moment \
             cannot show in a replay, which measures moments only.",
        )));
        d.push(Block::Table {
            header: [
                "fault",
                "detected",
                "error",
                "tolerance",
                "shows most in",
                "replay",
            ]
            .map(String::from)
            .to_vec(),
            rows: faults
                .iter()
                .map(|f| {
                    vec![
                        plain(f.name.clone()),
                        vec![if f.detected {
                            text("yes")
                        } else {
                            Span::Verdict {
                                text: "no".into(),
                                pass: false,
                                strong: true,
                            }
                        }],
                        plain(e2(f.error)),
                        plain(format!("{:.0e}", f.tolerance)),
                        plain(f.worst_case.clone()),
                        plain(replay_verdict(&f.replay)),
                    ]
                })
                .collect(),
        });
    }

    d.push(Block::Heading(2, "The paper's results".into()));
    d.push(Block::Heading(
        3,
        "Case study 2, Table 3 (static maximum loads)".into(),
    ));
    d.push(Block::Preformatted(without_negative_zeros(
        &crate::paper::table3_text(&r.paper.table3),
    )));
    d.push(Block::Heading(3, "Case study 1, Fig. 5".into()));
    d.push(Block::Preformatted(without_negative_zeros(
        &crate::paper::fig5::text(&r.paper.case_study_1),
    )));
    d.push(Block::Figure(Figure {
        plot: Plot::Fig5(&r.paper.case_study_1),
        caption: plain(
            "L5/S1 compression of case study 1's stoop against the trunk angle: static and at \
             both mean velocities, with the limit.",
        ),
    }));
    d.push(Block::Paragraph(vec![
        text("The stoop of case study 1 is also checked against the engine in the "),
        Span::Code("inverse-motion".into()),
        text(" and "),
        Span::Code("constraint-motion".into()),
        text(" sections above."),
    ]));
    d
}

/// The constraint probe's sweep as table rows: the relative error at each dt, its orders and
/// Richardson extrapolation, and the peak compression's convergence figures.
fn convergence_rows(r: &ValidationReport) -> Vec<Vec<String>> {
    let opt = |v: Option<f64>, p: usize| v.map(|x| format!("{x:.p$e}")).unwrap_or("—".into());
    r.convergence
        .iter()
        .map(|c| {
            let e = &c.relative_error;
            vec![
                c.case.clone(),
                e.engine
                    .iter()
                    .map(|&v| e2(v))
                    .collect::<Vec<_>>()
                    .join(", "),
                opt(e.observed_order, 2),
                opt(e.fitted_order, 2),
                opt(e.extrapolated, 2),
                opt(c.peak_compression.observed_order, 2),
                opt(c.peak_compression.extrapolated_discrepancy, 2),
                opt(c.peak_compression.gci, 1),
            ]
        })
        .collect()
}

/// The stabilised replay's sweep as table rows: the feedback share and the tracking error at
/// each dt with their observed orders.
fn replay_convergence_rows(r: &ValidationReport) -> Vec<Vec<String>> {
    let opt = |v: Option<f64>| v.map(|x| format!("{x:.2}")).unwrap_or("—".into());
    let list = |v: &[f64]| v.iter().map(|&v| e2(v)).collect::<Vec<_>>().join(", ");
    r.replay_convergence
        .iter()
        .map(|c| {
            vec![
                c.case.clone(),
                list(&c.feedback_share.engine),
                opt(c.feedback_share.observed_order),
                list(&c.tracking_error.engine),
                opt(c.tracking_error.observed_order),
            ]
        })
        .collect()
}
