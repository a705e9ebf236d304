//! The report of the dynamic mode (menu options 1 and 2): per instant the link angles with
//! their angular velocity and acceleration, the joint positions and loads and the L5/S1
//! compression (§2.3's output items (1)–(6) over time); as JSON (`samples`), as a table, and
//! as CSV. Angles in degrees, ω in deg/s, α in deg/s²; JSON and CSV always SI.

use std::fmt::Write as _;

use sagittal_model::critical::PostureChecks;
use sagittal_model::motion::FitResidual;
use sagittal_model::motion_analysis::continuous::{ContinuousSummary, Extremum, SearchMethod};
use sagittal_model::{Joint, Link, MaxLoad, Posture};
use serde::Serialize;

use crate::render::case::{compression_verdict, header_lines, limited_by_text, shear_verdict};
use crate::render::niosh;
use crate::units::Units;
use sagittal_validation::number::{csv_number, kind_scales};
use sagittal_validation::views::case::{BodyJson, CaseHeader, ChoicesJson, LimitNote, MotionRow};
use sagittal_validation::views::niosh::{NioshFigures, NioshJson};
use sagittal_validation::views::static_case::{
    joints_json, links_json, load_json, JointJson, L5S1Json, LinkJson, LoadJson, MaxLoadJson,
};

/// The kind of quantity of each CSV column, in `write_csv`'s order, for rounding each against
/// its kind's scale: time, link angles, ω, α, joint positions, forces, moments; L5/S1's four
/// figures are forces.
const CSV_KINDS: [usize; 1 + 8 * 3 + 7 * 5 + 4] = {
    let (time, angle, omega, alpha, position, force, moment) = (0, 1, 2, 3, 4, 5, 6);
    let mut kinds = [force; 1 + 8 * 3 + 7 * 5 + 4];
    kinds[0] = time;
    let mut k = 0;
    while k < 8 {
        kinds[1 + 3 * k] = angle;
        kinds[2 + 3 * k] = omega;
        kinds[3 + 3 * k] = alpha;
        k += 1;
    }
    let mut j = 0;
    while j < 7 {
        let at = 1 + 8 * 3 + 5 * j;
        kinds[at] = position;
        kinds[at + 1] = position;
        kinds[at + 4] = moment;
        j += 1;
    }
    kinds
};

/// The JSON schema identifier of the dynamic report.
pub const SCHEMA: &str = "sagittal/dynamic/2";

/// Everything a dynamic run produced.
pub struct DynamicCase<'a> {
    pub header: CaseHeader<'a>,
    pub form: &'static str,
    pub fit: Option<&'static str>,
    pub residual: Option<FitResidual>,
    pub start_time: f64,
    pub duration: f64,
    /// The printed instants: the model's, or a probe's loads at them.
    pub rows: &'a [MotionRow],
    /// The row of the largest compression among them.
    pub printed_peak: usize,
    /// The peak over the whole motion, at the load shown; `None` where the loads are a
    /// probe's (`simulate`), whose peak is that of the printed instants.
    pub search: Option<ContinuousSummary>,
    /// For `max-load`: the search that found the safe loads (at the load given).
    pub safe_load_search: Option<ContinuousSummary>,
    pub max_load: Option<MaxLoad>,
    pub min_safe_load: Option<f64>,
    /// The revised NIOSH lifting equation from the motion's start (origin) to its end
    /// (destination).
    pub niosh: NioshFigures,
    /// For an OpenSim motion: how it was read.
    pub opensim: Option<OpenSimSource>,
}

/// What reading an OpenSim motion found, as a report shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenSimSource {
    /// The file, as the user named it.
    pub file: String,
    /// `rajagopal2016` or `gait2392`.
    pub model: &'static str,
    /// `opensim-storage`, `opensim-table` or `simm`.
    pub header: &'static str,
    /// The header's `inDegrees`: yes, no, or absent (radians).
    pub in_degrees: Option<bool>,
    /// The columns the lumbar angle came from (none: the torso moves with the pelvis).
    pub lumbar_columns: Vec<String>,
    /// Whether θ3 and θ4 are the measured ones (`--trunk-split measured`).
    pub trunk_measured: bool,
    /// The columns the model does not use, each once.
    pub ignored_columns: Vec<String>,
    /// Coordinates the file lacks, held at these values (degrees).
    pub fixed: Vec<(&'static str, f64)>,
    /// The foot's tilt at each printed instant, degrees (the file's rows interpolated
    /// linearly between them).
    pub foot_tilt: Vec<f64>,
    /// The tilt past which a note is made, degrees.
    pub foot_tilt_limit: f64,
    /// The file's rows, and how many of them tilt the foot beyond the limit.
    pub rows: usize,
    pub rows_tilted: usize,
    /// The largest tilt in the file (signed, degrees) and its time, s.
    pub largest_tilt: (f64, f64),
}

#[derive(Debug, Serialize)]
pub struct OpenSimJson {
    pub file: String,
    pub model: &'static str,
    pub header: &'static str,
    /// `yes`, `no`, or `absent` (the file is then in radians).
    pub in_degrees: &'static str,
    pub lumbar_columns: Vec<String>,
    /// `measured` when θ3 and θ4 are the file's, else the split that derived them.
    pub trunk: &'static str,
    pub ignored_columns: Vec<String>,
    pub fixed: Vec<FixedJson>,
    /// degrees
    pub foot_tilt_limit: f64,
    pub rows: usize,
    pub rows_foot_tilted: usize,
    pub largest_foot_tilt: FootTiltJson,
}

#[derive(Debug, Serialize)]
pub struct FixedJson {
    pub coordinate: &'static str,
    /// degrees
    pub value: f64,
}

#[derive(Debug, Serialize)]
pub struct FootTiltJson {
    /// s
    pub t: f64,
    /// degrees, toe up positive
    pub tilt: f64,
}

impl OpenSimSource {
    fn in_degrees(&self) -> &'static str {
        match self.in_degrees {
            Some(true) => "yes",
            Some(false) => "no",
            None => "absent",
        }
    }

    fn to_json(&self, split: &'static str) -> OpenSimJson {
        OpenSimJson {
            file: self.file.clone(),
            model: self.model,
            header: self.header,
            in_degrees: self.in_degrees(),
            lumbar_columns: self.lumbar_columns.clone(),
            trunk: if self.trunk_measured {
                "measured"
            } else {
                split
            },
            ignored_columns: self.ignored_columns.clone(),
            fixed: self
                .fixed
                .iter()
                .map(|&(coordinate, value)| FixedJson { coordinate, value })
                .collect(),
            foot_tilt_limit: self.foot_tilt_limit,
            rows: self.rows,
            rows_foot_tilted: self.rows_tilted,
            largest_foot_tilt: FootTiltJson {
                t: self.largest_tilt.0,
                tilt: self.largest_tilt.1,
            },
        }
    }

    /// The notes an OpenSim motion's reading adds: the columns set aside, the constants used,
    /// the trunk, and a foot that tilts.
    fn messages(&self, split: &str) -> Vec<String> {
        let mut out = vec![];
        // (Slice patterns rather than `is_empty`, which the model's intervals also define.)
        if let [_, ..] = self.ignored_columns.as_slice() {
            out.push(format!(
                "{} read under {}'s conventions; {} column(s) the model does not use were \
                 ignored: {}",
                self.file,
                self.model,
                self.ignored_columns.len(),
                self.ignored_columns.join(", ")
            ));
        }
        if let [_, ..] = self.fixed.as_slice() {
            let fixed: Vec<String> = self
                .fixed
                .iter()
                .map(|(c, v)| format!("{c} = {v}°"))
                .collect();
            out.push(format!(
                "coordinates {} lacks, held constant as given: {}",
                self.file,
                fixed.join(", ")
            ));
        }
        match (self.lumbar_columns.as_slice(), self.trunk_measured) {
            ([], _) => out.push(format!(
                "{} has no lumbar coordinate: the torso moves with the pelvis (θ3 = θ4)",
                self.file
            )),
            (_, false) => out.push(format!(
                "{} measures the lumbar spine ({}): θ8 is the hip–shoulder line of its pelvis \
                 and torso, and the {split} split derives θ3 and θ4 from it (--trunk-split \
                 measured takes them as measured)",
                self.file,
                self.lumbar_columns.join(" + ")
            )),
            (_, true) => {}
        }
        if self.rows_tilted > 0 {
            out.push(format!(
                "the foot tilts more than {}° from the floor at {} of the {} rows of {} \
                 (largest {:.1}° at t = {:.3} s): the model's foot is flat, so its ankle is not \
                 the file's",
                self.foot_tilt_limit,
                self.rows_tilted,
                self.rows,
                self.file,
                self.largest_tilt.1,
                self.largest_tilt.0
            ));
        }
        out
    }
}

#[derive(Debug, Serialize)]
pub struct DynamicReport {
    pub schema: &'static str,
    pub command: &'static str,
    pub body: BodyJson,
    pub choices: ChoicesJson,
    pub motion: MotionJson,
    /// Segment parameters, positions at the first instant.
    pub links: Vec<LinkJson>,
    /// The load, its point at the first instant.
    pub load: LoadJson,
    /// How an OpenSim motion was read; absent for other motions.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub opensim: Option<OpenSimJson>,
    /// The printed instants.
    pub samples: Vec<SampleJson>,
    /// The peak over the whole motion (not only the printed instants).
    pub peak: PeakJson,
    #[serde(flatten)]
    pub max_load: Option<MaxLoadJson>,
    /// For `max-load`: where the largest safe load is limited and how it was found.
    pub max_load_search: Option<SafeLoadSearchJson>,
    /// The revised NIOSH lifting equation, the motion's start its origin and its end its
    /// destination.
    pub niosh: NioshJson,
    pub messages: Vec<String>,
}

#[derive(Debug, Serialize)]
pub struct MotionJson {
    /// `from-to` or `samples`.
    pub form: &'static str,
    /// `slote-stone` or `spline` for a fitted motion; null for from–to.
    pub fit: Option<&'static str>,
    /// s
    pub start_time: f64,
    /// s
    pub duration: f64,
    /// Degrees, per input angle: how far the fitted motion is from the given samples.
    pub residual: Option<Vec<ResidualJson>>,
}

#[derive(Debug, Serialize)]
pub struct ResidualJson {
    pub angle: &'static str,
    pub rms: f64,
    pub max: f64,
}

#[derive(Debug, Serialize)]
pub struct SampleJson {
    /// s
    pub t: f64,
    pub links: Vec<LinkStateJson>,
    pub joints: Vec<JointJson>,
    pub l5s1: L5S1Json,
    /// degrees: an OpenSim motion's foot tilt (θ1 − 90 + its ankle); absent for others.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub foot_tilt: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct LinkStateJson {
    pub name: &'static str,
    /// degrees
    pub angle: f64,
    /// deg/s
    pub omega: f64,
    /// deg/s²
    pub alpha: f64,
}

#[derive(Debug, Serialize)]
pub struct PeakJson {
    /// s
    pub t: f64,
    /// N
    pub compression: f64,
    pub within_limit: bool,
    /// How the peak was found over the whole motion; null where it is the printed instants'
    /// (a probe's loads, `simulate`).
    pub found_by: Option<SearchJson>,
}

#[derive(Debug, Serialize)]
pub struct SafeLoadSearchJson {
    /// s: the instant whose safe interval has the smallest upper end.
    pub limited_at_t: f64,
    pub found_by: SearchJson,
}

/// The search over the whole motion ([`sagittal_model::motion_analysis::continuous`]).
#[derive(Debug, Serialize)]
pub struct SearchJson {
    /// `dense sampling + golden-section refinement`.
    pub method: &'static str,
    /// Instants of the dense sampling, the ends included.
    pub dense_instants: usize,
    /// s: the bracket width the refinement stops at.
    pub tolerance: f64,
    pub brackets: usize,
    pub evaluations: usize,
    pub description: String,
}

impl From<&SearchMethod> for SearchJson {
    fn from(m: &SearchMethod) -> Self {
        SearchJson {
            method: "dense sampling + golden-section refinement",
            dense_instants: m.dense_instants,
            tolerance: m.tolerance,
            brackets: m.brackets,
            evaluations: m.evaluations,
            description: m.describe(),
        }
    }
}

impl DynamicCase<'_> {
    fn instants(&self) -> &[MotionRow] {
        self.rows
    }

    /// The peak: over the whole motion where it was searched, else of the printed instants.
    fn peak(&self) -> Extremum {
        match &self.search {
            Some(search) => search.peak,
            None => {
                let i = &self.rows[self.printed_peak];
                Extremum {
                    t: i.t,
                    value: i.figures.l5s1.compression,
                }
            }
        }
    }

    /// "over the whole motion" or "of the printed instants", as the peak is.
    fn peak_scope(&self) -> &'static str {
        if self.search.is_some() {
            "over the whole motion"
        } else {
            "of the printed instants"
        }
    }

    pub fn messages(&self, units: Units) -> Vec<String> {
        let f = units.force();
        let mut out = Vec::new();
        let over: Vec<&MotionRow> = self
            .instants()
            .iter()
            .filter(|i| !i.figures.l5s1.within_limit)
            .collect();
        let peak = self.peak();
        let limit = self.instants()[0].figures.l5s1.limit;
        if peak.value > limit {
            let printed = match (over.first(), over.last()) {
                // One instant over: its time, not a range from it to itself.
                (Some(first), Some(last)) if over.len() == 1 => format!(
                    "over at 1 of {} printed instants (t = {:.3} s)",
                    self.instants().len(),
                    first.t.max(last.t)
                ),
                (Some(first), Some(last)) => format!(
                    "over at {} of {} printed instants (t = {:.3} s to {:.3} s)",
                    over.len(),
                    self.instants().len(),
                    first.t,
                    last.t
                ),
                _ => format!(
                    "between the printed instants (none of the {} is over)",
                    self.instants().len()
                ),
            };
            out.push(format!(
                "OVER THE LIMIT: peak compression {:.0} {} at t = {:.3} s {} against the limit \
                 {:.0} {}; {printed}",
                f.to_user(peak.value),
                f.symbol,
                peak.t,
                self.peak_scope(),
                f.to_user(limit),
                f.symbol
            ));
        }
        let flexor = self
            .instants()
            .iter()
            .filter(|i| i.figures.l5s1.flexor_moment)
            .count();
        if flexor > 0 {
            out.push(format!(
                "the L5/S1 moment is flexor at {flexor} instant(s): the erector spinae are taken as slack there"
            ));
        }
        match self.max_load {
            Some(MaxLoad::NoneSafe) => {
                out.push("no load is safe at every instant of this motion".into())
            }
            Some(MaxLoad::Unlimited) => out.push(
                "every load is safe: the load does not raise the compression at any instant".into(),
            ),
            _ => {}
        }
        if let Some(lo) = self.min_safe_load {
            out.push(format!(
                "loads below {:.1} {} are over the limit at some instant",
                f.to_user(lo),
                f.symbol
            ));
        }
        if let Some(o) = &self.opensim {
            out.extend(o.messages(self.header.options.trunk_split.name()));
        }
        out.extend(self.limit_notes(units));
        out.extend(self.check_notes());
        out
    }

    /// Where the model stops describing the body (a disc in tension, a negative vertical force
    /// at the ankle) or the shear is over its limit: each note with the printed instants it
    /// occurs at, and, where the whole motion was searched, its extreme over the motion even
    /// when no printed instant shows it.
    fn limit_notes(&self, units: Units) -> Vec<String> {
        let f = units.force();
        let mut out = Vec::new();
        for note in LimitNote::ALL {
            let at: Vec<&MotionRow> = self
                .instants()
                .iter()
                .filter(|i| note.applies(&i.figures))
                .collect();
            // The extreme of the figure among them: the lowest force, the largest shear.
            let Some(worst) = at.iter().copied().min_by(|a, b| {
                let (x, y) = (note.figure(&a.figures), note.figure(&b.figures));
                match note {
                    LimitNote::ShearOverLimit => y.abs().total_cmp(&x.abs()),
                    _ => x.total_cmp(&y),
                }
            }) else {
                continue;
            };
            let times: Vec<f64> = at.iter().map(|i| i.t).collect();
            out.push(format!(
                "the {} is {} at {} of {} printed instants ({}; {:.1} {} at t = {:.3} s)",
                note.quantity(),
                note.meaning(),
                times.len(),
                self.instants().len(),
                instants_text(&times),
                f.to_user(note.figure(&worst.figures)),
                f.symbol,
                worst.t
            ));
        }
        if let Some(search) = &self.search {
            let c = search.least_compression;
            if c.value < 0.0 {
                out.push(format!(
                    "over the whole motion the L5/S1 compression falls to {:.1} {} at t = {:.4} s: \
                     the disc would be in tension there, which the compression rule does not \
                     describe",
                    f.to_user(c.value),
                    f.symbol,
                    c.t
                ));
            }
            let a = search.least_ankle_force;
            if a.value < 0.0 {
                out.push(format!(
                    "over the whole motion the vertical force at the ankle falls to {:.1} {} at \
                     t = {:.4} s: as given, the motion would lift the body off the floor",
                    f.to_user(a.value),
                    f.symbol,
                    a.t
                ));
            }
        }
        out
    }

    /// Each posture check that fails at a printed instant, with the instants it fails at.
    fn check_notes(&self) -> Vec<String> {
        // Grouped by the check (a range of motion's joint and angle vary between instants,
        // so the generic words are used), in the checks' order.
        let said = PostureChecks {
            within_rom: false,
            balanced: false,
            links_clear: false,
            above_floor: false,
            load_in_front: false,
            load_adds_compression: false,
            extensor_moment: false,
            held_in_front: false,
        }
        .failures();
        let mut out = Vec::new();
        for (k, check) in said.iter().enumerate() {
            let times: Vec<f64> = self
                .instants()
                .iter()
                .filter(|i| !i.figures.verdict.checks.each()[k])
                .map(|i| i.t)
                .collect();
            if !times.is_empty() {
                out.push(format!(
                    "posture check failed: {check} at {} of {} printed instants ({})",
                    times.len(),
                    self.instants().len(),
                    instants_text(&times)
                ));
            }
        }
        out
    }

    pub fn to_json(&self) -> DynamicReport {
        let first = &self.instants()[0];
        let peak = self.peak();
        let limit = self.instants()[0].figures.l5s1.limit;
        DynamicReport {
            schema: SCHEMA,
            command: self.header.command,
            body: self.header.body_json(),
            choices: self.header.choices_json(),
            motion: MotionJson {
                form: self.form,
                fit: self.fit,
                start_time: self.start_time,
                duration: self.duration,
                residual: self.residual.map(|r| {
                    let mut angles: Vec<ResidualJson> = Posture::NAMES
                        .iter()
                        .enumerate()
                        .map(|(i, name)| ResidualJson {
                            angle: name,
                            rms: r.rms[i],
                            max: r.max[i],
                        })
                        .collect();
                    // The measured lumbar angle θ3 − θ4, where the motion has one.
                    angles.extend(r.lumbar.map(|(rms, max)| ResidualJson {
                        angle: "lumbar",
                        rms,
                        max,
                    }));
                    angles
                }),
            },
            links: links_json(
                self.header.body,
                &first.motion.angle.map(f64::to_degrees),
                &first.figures.kinematics,
            ),
            load: load_json(&first.figures),
            opensim: self
                .opensim
                .as_ref()
                .map(|o| o.to_json(self.header.options.trunk_split.name())),
            samples: self
                .instants()
                .iter()
                .enumerate()
                .map(|(k, i)| SampleJson {
                    t: i.t,
                    links: Link::ALL
                        .iter()
                        .map(|&l| {
                            let k = l.index();
                            LinkStateJson {
                                name: l.name(),
                                angle: i.motion.angle[k].to_degrees(),
                                omega: i.motion.omega[k].to_degrees(),
                                alpha: i.motion.alpha[k].to_degrees(),
                            }
                        })
                        .collect(),
                    joints: joints_json(&i.figures),
                    l5s1: L5S1Json::of(&i.figures),
                    foot_tilt: self.opensim.as_ref().map(|o| o.foot_tilt[k]),
                })
                .collect(),
            peak: PeakJson {
                t: peak.t,
                compression: peak.value,
                within_limit: peak.value <= limit,
                found_by: self.search.as_ref().map(|s| SearchJson::from(&s.method)),
            },
            max_load: self.max_load.map(|m| {
                MaxLoadJson::new(
                    m,
                    self.min_safe_load,
                    self.safe_load_search.and_then(|s| s.safe_load_limited_by),
                )
            }),
            max_load_search: self.safe_load_search.map(|s| SafeLoadSearchJson {
                limited_at_t: s.safe_load_limited_at.t,
                found_by: SearchJson::from(&s.method),
            }),
            niosh: self.niosh.to_json(),
            messages: self.messages(Units::Si),
        }
    }

    /// The human printout: a block per instant, then a summary.
    pub fn to_text(&self, units: Units) -> String {
        let (len, force, moment) = (units.length(), units.force(), units.moment());
        let mut s = String::new();
        let title = match self.header.command {
            "max-load" => "largest safe load for a motion (menu option 2)",
            _ => "stress on L5/S1 during a motion (menu option 1)",
        };
        let _ = writeln!(s, "sagittal — Khalil & Ramadan (1988), {title}");
        let first = &self.instants()[0];
        s.push_str(&header_lines(&self.header, units, first.figures.l5s1.limit));
        let _ = writeln!(
            s,
            "Motion: {} over {:.3} s from t = {:.3} s{}; {} instants",
            self.form,
            self.duration,
            self.start_time,
            self.fit
                .map(|f| format!(", fitted by {f}"))
                .unwrap_or_default(),
            self.instants().len()
        );
        if let Some(o) = &self.opensim {
            let _ = writeln!(
                s,
                "OpenSim motion {}: {} conventions, {} header, inDegrees {}; lumbar from {}; \
                 θ3 and θ4 {}",
                o.file,
                o.model,
                o.header,
                o.in_degrees(),
                match o.lumbar_columns.as_slice() {
                    [] => "none (θ3 = θ4)".to_string(),
                    columns => columns.join(" + "),
                },
                if o.trunk_measured {
                    "as measured".to_string()
                } else {
                    format!("by the {} split", self.header.options.trunk_split.name())
                }
            );
        }
        if let Some(r) = self.residual {
            let mut parts: Vec<String> = Posture::NAMES
                .iter()
                .enumerate()
                .map(|(i, n)| format!("{n} {:.3}/{:.3}", r.rms[i], r.max[i]))
                .collect();
            if let Some((rms, max)) = r.lumbar {
                parts.push(format!("lumbar {rms:.3}/{max:.3}"));
            }
            let _ = writeln!(s, "Fit residual (deg, rms/max): {}", parts.join(", "));
        }
        let _ = writeln!(
            s,
            "Load: {:.1} {} (its mass moves with the grip)",
            force.to_user(first.figures.load),
            force.symbol
        );
        for (k, i) in self.instants().iter().enumerate() {
            let e = &i.figures;
            let tilt = self
                .opensim
                .as_ref()
                .map(|o| format!(", foot tilt {:.1}°", o.foot_tilt[k]))
                .unwrap_or_default();
            let _ = writeln!(
                s,
                "\nt = {:.4} s, grip {:.3} {} above the floor{tilt}",
                i.t,
                len.to_user(e.grip_height),
                len.symbol
            );
            let _ = writeln!(
                s,
                "  {:<10} {:>9} {:>11} {:>12}   {:<9} {:>8} {:>8} {:>9} {:>9} {:>10}",
                "link",
                "θ (deg)",
                "ω (deg/s)",
                "α (deg/s²)",
                "joint",
                format!("x ({})", len.symbol),
                format!("y ({})", len.symbol),
                format!("Fx ({})", force.symbol),
                format!("Fy ({})", force.symbol),
                format!("M ({})", moment.symbol)
            );
            for link in Link::ALL {
                let k = link.index();
                let _ = write!(
                    s,
                    "  {:<10} {:>9.2} {:>11.3} {:>12.3}",
                    link.label(),
                    i.motion.angle[k].to_degrees(),
                    i.motion.omega[k].to_degrees(),
                    i.motion.alpha[k].to_degrees()
                );
                if k < 7 {
                    let joint = Joint::ALL[k];
                    let p = e.kinematics.joint(k);
                    let _ = write!(
                        s,
                        "   {:<9} {:>8.4} {:>8.4} {:>9.1} {:>9.1} {:>10.2}",
                        joint.label(),
                        len.to_user(p.x),
                        len.to_user(p.y),
                        force.to_user(e.loads.force[k].x),
                        force.to_user(e.loads.force[k].y),
                        moment.to_user(e.loads.moment[k])
                    );
                }
                let _ = writeln!(s);
            }
            let l = &e.l5s1;
            let _ = writeln!(
                s,
                "  L5/S1: compression {:.1} {}, erector spinae {:.1} {}, shear {:.1} {}: {}; shear {}",
                force.to_user(l.compression),
                force.symbol,
                force.to_user(l.muscle_force),
                force.symbol,
                force.to_user(l.shear),
                force.symbol,
                compression_verdict(e),
                shear_verdict(l)
            );
        }
        let peak = self.peak();
        let _ = writeln!(
            s,
            "\nPeak compression {:.1} {} at t = {:.4} s {} (limit {:.1} {})",
            force.to_user(peak.value),
            force.symbol,
            peak.t,
            self.peak_scope(),
            force.to_user(first.figures.l5s1.limit),
            force.symbol
        );
        if let Some(m) = self.max_load {
            let text = match m {
                MaxLoad::Largest(w) => format!("{:.1} {}", force.to_user(w), force.symbol),
                MaxLoad::Unlimited => "unlimited".into(),
                MaxLoad::NoneSafe => "none (no load is safe at every instant)".into(),
            };
            let at = match (m, self.safe_load_search) {
                (MaxLoad::Largest(_), Some(search)) => {
                    format!(
                        "{} at t = {:.4} s",
                        limited_by_text(search.safe_load_limited_by),
                        search.safe_load_limited_at.t
                    )
                }
                _ => String::new(),
            };
            let _ = writeln!(
                s,
                "Largest safe load over the motion: {text}{at} (safe load by {})",
                self.header.options.safe_load_by.name()
            );
        }
        s.push_str(&niosh::lines(&self.niosh, units));
        if let Some(search) = &self.search {
            let _ = writeln!(
                s,
                "Searched over the whole motion: {}",
                search.method.describe()
            );
        }
        for msg in self.messages(units) {
            let _ = writeln!(s, "note: {msg}");
        }
        sagittal_validation::number::without_negative_zeros(&s)
    }

    /// Every instant as a CSV row: t, each link's angle/omega/alpha (deg, deg/s, deg/s²), each
    /// joint's x, y, fx, fy, moment, and the L5/S1 figures, each to twelve significant digits of
    /// the largest value of its kind, every force or every position in the file
    /// ([`CSV_DIGITS`](sagittal_validation::number::CSV_DIGITS)).
    pub fn write_csv<W: std::io::Write>(&self, writer: W) -> csv::Result<()> {
        let mut w = csv::Writer::from_writer(writer);
        let mut header = vec!["t".to_string()];
        for l in Link::ALL {
            for q in ["angle", "omega", "alpha"] {
                header.push(format!("{}_{q}", l.name()));
            }
        }
        for j in Joint::ALL {
            for q in ["x", "y", "fx", "fy", "moment"] {
                header.push(format!("{}_{q}", j.name()));
            }
        }
        header.extend(
            [
                "l5s1_compression",
                "l5s1_muscle_force",
                "l5s1_shear",
                "l5s1_limit",
                "l5s1_within_limit",
            ]
            .map(String::from),
        );
        debug_assert_eq!(
            header.len(),
            CSV_KINDS.len() + 1,
            "a kind per number column"
        );
        w.write_record(&header)?;
        // The numbers first, so that each column is rounded against its own scale.
        let rows: Vec<(Vec<f64>, bool)> = self
            .instants()
            .iter()
            .map(|i| {
                let e = &i.figures;
                let mut row = vec![i.t];
                for k in 0..8 {
                    row.push(i.motion.angle[k].to_degrees());
                    row.push(i.motion.omega[k].to_degrees());
                    row.push(i.motion.alpha[k].to_degrees());
                }
                for k in 0..7 {
                    let p = e.kinematics.joint(k);
                    row.extend([
                        p.x,
                        p.y,
                        e.loads.force[k].x,
                        e.loads.force[k].y,
                        e.loads.moment[k],
                    ]);
                }
                let l = &e.l5s1;
                row.extend([l.compression, l.muscle_force, l.shear, l.limit]);
                (row, l.within_limit)
            })
            .collect();
        let numbers: Vec<Vec<f64>> = rows.iter().map(|(r, _)| r.clone()).collect();
        let scales = kind_scales(&numbers, &CSV_KINDS);
        for (row, within_limit) in &rows {
            let mut record: Vec<String> = row
                .iter()
                .zip(&scales)
                .map(|(&v, &scale)| csv_number(v, scale))
                .collect();
            record.push(within_limit.to_string());
            w.write_record(&record)?;
        }
        w.flush()?;
        Ok(())
    }
}

/// Instants for a note: a few listed, many by their first and last.
fn instants_text(times: &[f64]) -> String {
    if times.len() <= 6 {
        let at: Vec<String> = times.iter().map(|t| format!("{t:.3}")).collect();
        format!("t = {} s", at.join(", "))
    } else {
        format!(
            "the first at t = {:.3} s, the last at t = {:.3} s",
            times[0],
            times[times.len() - 1]
        )
    }
}
