//! Comparison metrics between the model (the reference) and an engine probe, per channel —
//! Fx, Fy and M at each of the seven joints, and the L5/S1 compression — and the convergence
//! figures of a sweep of rapier's dt: observed order, Richardson extrapolation to dt → 0 and
//! the grid convergence index.
//!
//! Only arithmetic on numbers that `model` and `sim` produced: no mechanics here. Every
//! reduction runs in case order, so the same cases give bit-identical figures however they were
//! computed (in parallel or not).

use sagittal_model::{Joint, JointLoads};
use serde::Serialize;

/// Number of channels: three per joint and the compression.
pub const CHANNELS: usize = 3 * 7 + 2;

/// The L5/S1 compression's index in [`ChannelValues`].
pub const COMPRESSION: usize = 3 * 7;
/// The L5/S1 shear's index in [`ChannelValues`].
pub const SHEAR: usize = 3 * 7 + 1;

/// The quantity a channel carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Quantity {
    Fx,
    Fy,
    Moment,
    Compression,
    Shear,
}

impl Quantity {
    pub const fn name(self) -> &'static str {
        match self {
            Quantity::Fx => "fx",
            Quantity::Fy => "fy",
            Quantity::Moment => "moment",
            Quantity::Compression => "compression",
            Quantity::Shear => "shear",
        }
    }

    /// Channels of the same class share one scale in relative errors: a single force
    /// component may be zero, the largest force in the case is not. The compression and the
    /// shear are the two components of the disc's load, so they share one scale as Fx and Fy
    /// do: where the disc is loaded mostly in shear its compression can pass near zero.
    pub const fn class(self) -> Class {
        match self {
            Quantity::Fx | Quantity::Fy => Class::Force,
            Quantity::Moment => Class::Moment,
            Quantity::Compression | Quantity::Shear => Class::Disc,
        }
    }
}

/// The scale classes of relative errors: each channel's error is relative to the case's
/// largest |model value| over its class — the joint forces' components (N), the joint
/// moments (N·m), the L5/S1 disc's compression and shear (N).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Class {
    Force,
    Moment,
    Disc,
}

impl Class {
    /// What a relative error of the class is relative to, for reports.
    pub const fn scale_name(self) -> &'static str {
        match self {
            Class::Force => "the case's largest |joint force component| (N)",
            Class::Moment => "the case's largest |joint moment| (N·m)",
            Class::Disc => "the case's largest |L5/S1 compression or shear| (N)",
        }
    }
}

impl Class {
    fn index(self) -> usize {
        self as usize
    }
}

/// One channel: a joint's Fx, Fy or M, or the L5/S1 compression or shear (`joint` is then
/// L5/S1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Channel {
    pub joint: Joint,
    pub quantity: Quantity,
}

impl Channel {
    /// Every channel, in the order of [`channel_values`]: joint by joint Fx, Fy, M, then the
    /// compression.
    pub fn all() -> [Channel; CHANNELS] {
        std::array::from_fn(|i| {
            if i == COMPRESSION || i == SHEAR {
                Channel {
                    joint: Joint::L5S1,
                    quantity: if i == COMPRESSION {
                        Quantity::Compression
                    } else {
                        Quantity::Shear
                    },
                }
            } else {
                Channel {
                    joint: Joint::ALL[i / 3],
                    quantity: [Quantity::Fx, Quantity::Fy, Quantity::Moment][i % 3],
                }
            }
        })
    }

    /// `knee.fx`, `l5s1.compression`, …
    pub fn name(self) -> String {
        format!("{}.{}", self.joint.name(), self.quantity.name())
    }
}

/// One instant's numbers on every channel, in [`Channel::all`]'s order.
pub type ChannelValues = [f64; CHANNELS];

/// The channel values of joint loads and the L5/S1 compression and shear.
pub fn channel_values(loads: &JointLoads, compression: f64, shear: f64) -> ChannelValues {
    let mut v = [0.0; CHANNELS];
    for j in 0..7 {
        v[3 * j] = loads.force[j].x;
        v[3 * j + 1] = loads.force[j].y;
        v[3 * j + 2] = loads.moment[j];
    }
    v[COMPRESSION] = compression;
    v[SHEAR] = shear;
    v
}

/// One case (a posture, or a motion's instants) seen by the model and by an engine probe.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CaseSeries {
    /// s, per instant.
    pub t: Vec<f64>,
    pub model: Vec<ChannelValues>,
    pub engine: Vec<ChannelValues>,
    /// The one quantity the engine measured, when it measured one only (the replay measures
    /// the joint moments it needed, no forces); `None`: every channel. The other channels
    /// carry no error and appear in no figure.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub only: Option<Quantity>,
}

impl CaseSeries {
    /// Whether the engine measured channel `i`.
    pub fn measures(&self, i: usize) -> bool {
        self.only.is_none_or(|q| Channel::all()[i].quantity == q)
    }

    /// Per class, the case's largest |model value|: the scale of its relative errors.
    fn class_scales(&self) -> [f64; 3] {
        let channels = Channel::all();
        let mut s = [0.0f64; 3];
        for row in &self.model {
            for (c, v) in channels.iter().zip(row) {
                let k = c.quantity.class().index();
                s[k] = s[k].max(v.abs());
            }
        }
        s
    }

    /// The case's largest relative error on each channel: max over instants of |engine −
    /// model| over the case's largest |model| of the channel's class.
    pub fn relative_errors(&self) -> ChannelValues {
        let scales = self.class_scales();
        let channels = Channel::all();
        let mut out = [0.0f64; CHANNELS];
        for (m, e) in self.model.iter().zip(&self.engine) {
            for i in (0..CHANNELS).filter(|&i| self.measures(i)) {
                let scale = scales[channels[i].quantity.class().index()];
                let err = (e[i] - m[i]).abs();
                // A class that is zero throughout (no load anywhere) has no relative scale:
                // any error there is infinite, no error is none.
                let rel = if scale > 0.0 {
                    err / scale
                } else if err > 0.0 {
                    f64::INFINITY
                } else {
                    0.0
                };
                out[i] = out[i].max(rel);
            }
        }
        out
    }

    /// Where the case's largest relative error is: (channel index, instant index, relative
    /// error), the first such point on a tie; `None` for a case with no instants.
    pub fn worst_point(&self) -> Option<(usize, usize, f64)> {
        let scales = self.class_scales();
        let channels = Channel::all();
        let mut worst: Option<(usize, usize, f64)> = None;
        for (k, (m, e)) in self.model.iter().zip(&self.engine).enumerate() {
            for i in (0..CHANNELS).filter(|&i| self.measures(i)) {
                let scale = scales[channels[i].quantity.class().index()];
                let err = (e[i] - m[i]).abs();
                let rel = if scale > 0.0 {
                    err / scale
                } else if err > 0.0 {
                    f64::INFINITY
                } else {
                    0.0
                };
                if worst.is_none_or(|w| rel > w.2) {
                    worst = Some((i, k, rel));
                }
            }
        }
        worst
    }

    /// The largest relative error over all channels of a class, or all channels with `None`.
    pub fn worst_relative_error(&self, class: Option<Class>) -> f64 {
        let channels = Channel::all();
        self.relative_errors()
            .iter()
            .zip(channels)
            .filter(|(_, c)| class.is_none_or(|k| c.quantity.class() == k))
            .map(|(e, _)| *e)
            .fold(0.0, f64::max)
    }
}

/// Where a channel's largest error occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Worst {
    /// The case's index in its section (`case_errors[].index`): the section's one numbering,
    /// whether or not every case before it gave loads.
    pub case: usize,
    /// s
    pub t: f64,
    pub model: f64,
    pub engine: f64,
}

/// One channel's figures over a set of cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelStats {
    pub channel: String,
    pub instants: usize,
    /// max |engine − model|, SI units of the channel.
    pub max_abs_error: f64,
    pub worst: Option<Worst>,
    /// Root mean square of engine − model over every instant of every case.
    pub rms: f64,
    /// RMS over the model's peak-to-peak on the channel; `None` where the model is constant.
    pub nrms: Option<f64>,
    /// ‖engine − model‖₂ / ‖model‖₂; `None` where the model is zero throughout.
    pub relative_l2: Option<f64>,
    /// max over cases of the case's relative error ([`CaseSeries::relative_errors`]).
    pub max_relative_error: f64,
    /// The case where it occurs, by its index in the section.
    pub max_relative_case: Option<usize>,
}

/// Every channel's figures over `cases` — each with its index in the section, the cases whose
/// probe failed absent — reduced in case order.
pub fn channel_stats(cases: &[(usize, &CaseSeries)]) -> Vec<ChannelStats> {
    let channels = Channel::all();
    let relative: Vec<(usize, ChannelValues)> = cases
        .iter()
        .map(|(k, c)| (*k, c.relative_errors()))
        .collect();
    // The channels every case measured (all of them but for the replay's moments-only series).
    (0..CHANNELS)
        .filter(|&i| cases.iter().all(|(_, c)| c.measures(i)))
        .map(|i| {
            let mut n = 0usize;
            let (mut sum_sq, mut sum_sq_model) = (0.0f64, 0.0f64);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            let mut max_abs = 0.0f64;
            let mut worst = None;
            for &(k, case) in cases {
                for ((t, m), e) in case.t.iter().zip(&case.model).zip(&case.engine) {
                    let err = e[i] - m[i];
                    n += 1;
                    sum_sq += err * err;
                    sum_sq_model += m[i] * m[i];
                    lo = lo.min(m[i]);
                    hi = hi.max(m[i]);
                    // Strictly greater: the first occurrence wins, whatever the order of
                    // evaluation was.
                    if err.abs() > max_abs || worst.is_none() {
                        max_abs = max_abs.max(err.abs());
                        worst = Some(Worst {
                            case: k,
                            t: *t,
                            model: m[i],
                            engine: e[i],
                        });
                    }
                }
            }
            let rms = if n > 0 {
                (sum_sq / n as f64).sqrt()
            } else {
                0.0
            };
            let range = hi - lo;
            let (mut max_rel, mut max_rel_case) = (0.0f64, None);
            for (k, r) in &relative {
                if r[i] > max_rel || max_rel_case.is_none() {
                    max_rel = max_rel.max(r[i]);
                    max_rel_case = Some(*k);
                }
            }
            ChannelStats {
                channel: channels[i].name(),
                instants: n,
                max_abs_error: max_abs,
                worst,
                rms,
                nrms: (range > 0.0).then(|| rms / range),
                relative_l2: (sum_sq_model > 0.0).then(|| (sum_sq / sum_sq_model).sqrt()),
                max_relative_error: max_rel,
                max_relative_case: max_rel_case,
            }
        })
        .collect()
}

/// The least-squares slope of ln(error) against ln(dt): the order at which `errors` shrink
/// with `dts`. `None` with fewer than two points, or a zero or non-finite error.
pub fn fitted_order(dts: &[f64], errors: &[f64]) -> Option<f64> {
    if dts.len() != errors.len()
        || dts.len() < 2
        || dts
            .iter()
            .chain(errors)
            .any(|v| !(v.is_finite() && *v > 0.0))
    {
        return None;
    }
    let x: Vec<f64> = dts.iter().map(|d| d.ln()).collect();
    let y: Vec<f64> = errors.iter().map(|e| e.ln()).collect();
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// Roache's safety factor for a GCI computed from three or more grids.
pub const GCI_SAFETY_FACTOR: f64 = 1.25;

/// The convergence figures of one scalar (say the peak compression) computed by the engine at
/// a sweep of dt, against the model's value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Convergence {
    /// s, finest first.
    pub dt: Vec<f64>,
    pub engine: Vec<f64>,
    pub model: f64,
    /// |engine − model| per dt.
    pub discrepancy: Vec<f64>,
    /// From the engine's three finest values alone (no reference needed):
    /// p = ln(|f₃ − f₂| / |f₂ − f₁|) / ln r, for a constant refinement ratio r.
    pub observed_order: Option<f64>,
    /// The least-squares slope of ln |engine − model| against ln dt.
    pub fitted_order: Option<f64>,
    /// Richardson: f₀ = f₁ + (f₁ − f₂) / (r^p − 1) from the two finest at the observed order.
    pub extrapolated: Option<f64>,
    /// f₀ − model: the discrepancy left at dt → 0.
    pub extrapolated_discrepancy: Option<f64>,
    /// Grid convergence index of the finest value, relative: Fs·|(f₂ − f₁)/f₁| / (r^p − 1).
    pub gci: Option<f64>,
}

/// The convergence figures of `engine[i]` computed at `dt[i]` (any order; at least three
/// values at a constant ratio for the observed order, the extrapolation and the GCI).
pub fn convergence(dt: &[f64], engine: &[f64], model: f64) -> Convergence {
    let mut pairs: Vec<(f64, f64)> = dt.iter().copied().zip(engine.iter().copied()).collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let dt: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    let engine: Vec<f64> = pairs.iter().map(|p| p.1).collect();
    let discrepancy: Vec<f64> = engine.iter().map(|f| (f - model).abs()).collect();
    let fitted = fitted_order(&dt, &discrepancy);

    let mut observed = None;
    let mut extrapolated = None;
    let mut gci = None;
    if dt.len() >= 3 {
        let (h1, h2, h3) = (dt[0], dt[1], dt[2]);
        let (f1, f2, f3) = (engine[0], engine[1], engine[2]);
        let r = h2 / h1;
        let constant_ratio = h1 > 0.0 && ((h3 / h2) / r - 1.0).abs() < 1e-9 && r > 1.0;
        let (d21, d32) = (f2 - f1, f3 - f2);
        if constant_ratio && d21 != 0.0 && d32 != 0.0 && (d32 / d21) > 0.0 {
            // Monotone convergence; oscillating or stalled sequences have no order.
            let p = (d32 / d21).ln() / r.ln();
            if p.is_finite() && p > 0.0 {
                observed = Some(p);
                let denom = r.powf(p) - 1.0;
                extrapolated = Some(f1 - d21 / denom);
                if f1 != 0.0 {
                    gci = Some(GCI_SAFETY_FACTOR * (d21 / f1).abs() / denom);
                }
            }
        }
    }
    Convergence {
        dt,
        engine,
        model,
        discrepancy,
        observed_order: observed,
        fitted_order: fitted,
        extrapolated,
        extrapolated_discrepancy: extrapolated.map(|f0| f0 - model),
        gci,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use sagittal_model::Vec2;

    fn row(f: impl Fn(usize) -> f64) -> ChannelValues {
        std::array::from_fn(f)
    }

    #[test]
    fn channels_are_named_in_joint_order_with_the_compression_last() {
        let all = Channel::all();
        assert_eq!(all[0].name(), "ankle.fx");
        assert_eq!(all[4].name(), "knee.fy");
        assert_eq!(all[11].name(), "l5s1.moment");
        assert_eq!(all[COMPRESSION].name(), "l5s1.compression");
        assert_eq!(all[SHEAR].name(), "l5s1.shear");
        let loads = JointLoads {
            force: std::array::from_fn(|j| Vec2::new(j as f64, 10.0 + j as f64)),
            moment: std::array::from_fn(|j| 100.0 + j as f64),
        };
        let v = channel_values(&loads, 7.5, -2.5);
        assert_eq!(
            (v[9], v[10], v[11], v[21], v[22]),
            (3.0, 13.0, 103.0, 7.5, -2.5)
        );
    }

    #[test]
    fn stats_on_known_errors() {
        // Case 0: model 1, 2, 3 on every channel; engine off by +0.1, −0.2, −0.1 (instant 1
        // holds the largest |error|). Case 1: model 10, engine exact.
        let a = CaseSeries {
            t: vec![0.0, 0.5, 1.0],
            model: vec![row(|_| 1.0), row(|_| 2.0), row(|_| 3.0)],
            engine: vec![row(|_| 1.1), row(|_| 1.8), row(|_| 2.9)],
            only: None,
        };
        let b = CaseSeries {
            t: vec![0.0],
            model: vec![row(|_| 10.0)],
            engine: vec![row(|_| 10.0)],
            only: None,
        };
        // The cases keep their section's numbers (2 and 5: the others gave no series).
        let stats = channel_stats(&[(2, &a), (5, &b)]);
        let s = &stats[5];
        assert_eq!(s.channel, "knee.moment");
        assert_eq!(s.instants, 4);
        assert!((s.max_abs_error - 0.2).abs() < 1e-12);
        let w = s.worst.unwrap();
        assert_eq!((w.case, w.t), (2, 0.5));
        assert!((w.model - 2.0).abs() < 1e-12 && (w.engine - 1.8).abs() < 1e-12);
        let rms = ((0.01 + 0.04 + 0.01) / 4.0f64).sqrt();
        assert!((s.rms - rms).abs() < 1e-12);
        // Peak to peak of the model: 10 − 1.
        assert!((s.nrms.unwrap() - rms / 9.0).abs() < 1e-12);
        let l2 = (0.06f64 / (1.0 + 4.0 + 9.0 + 100.0)).sqrt();
        assert!((s.relative_l2.unwrap() - l2).abs() < 1e-12);
        // Relative to case 0's largest |model| of the class (3): 0.2 / 3.
        assert!((s.max_relative_error - 0.2 / 3.0).abs() < 1e-12);
        assert_eq!(s.max_relative_case, Some(2));
    }

    #[test]
    fn relative_errors_share_a_scale_per_class() {
        // Forces: a zero component beside a 100 N one; an error of 1 N on the zero one is
        // 1 % of the class scale, not infinite.
        let model = row(|i| if i == 0 { 0.0 } else { 100.0 });
        let mut engine = model;
        engine[0] = 1.0;
        let c = CaseSeries {
            t: vec![0.0],
            model: vec![model],
            engine: vec![engine],
            only: None,
        };
        let r = c.relative_errors();
        assert!((r[0] - 0.01).abs() < 1e-15);
        assert_eq!(r[2], 0.0);
        assert!((c.worst_relative_error(Some(Class::Force)) - 0.01).abs() < 1e-15);
        assert_eq!(c.worst_relative_error(Some(Class::Moment)), 0.0);
    }

    #[test]
    fn a_constant_model_has_no_nrms_and_a_zero_one_no_relative_l2() {
        let c = CaseSeries {
            t: vec![0.0, 1.0],
            model: vec![row(|_| 0.0), row(|_| 0.0)],
            engine: vec![row(|_| 0.0), row(|_| 1e-3)],
            only: None,
        };
        let s = &channel_stats(&[(0, &c)])[0];
        assert_eq!(s.nrms, None);
        assert_eq!(s.relative_l2, None);
        assert_eq!(c.relative_errors()[0], f64::INFINITY);
    }

    #[test]
    fn fitted_order_recovers_a_power_law() {
        let dts = [0.004, 0.002, 0.001, 0.0005];
        let first: Vec<f64> = dts.iter().map(|h| 3.0 * h).collect();
        let second: Vec<f64> = dts.iter().map(|h| 0.5 * h * h).collect();
        assert!((fitted_order(&dts, &first).unwrap() - 1.0).abs() < 1e-12);
        assert!((fitted_order(&dts, &second).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(fitted_order(&dts[..1], &first[..1]), None);
        assert_eq!(fitted_order(&dts, &[0.0, 1.0, 1.0, 1.0]), None);
    }

    #[test]
    fn richardson_and_gci_on_a_known_first_order_sequence() {
        // f(h) = 2 + 3h: order 1, f₀ = 2. Against a model of 1.5 the discrepancy left at
        // dt → 0 is 0.5. GCI = 1.25·|(f₂ − f₁)/f₁|/(2 − 1) with f₁ = 2.003, f₂ = 2.006.
        let dts = [0.004, 0.001, 0.002];
        let f: Vec<f64> = dts.iter().map(|h| 2.0 + 3.0 * h).collect();
        let c = convergence(&dts, &f, 1.5);
        assert_eq!(c.dt, vec![0.001, 0.002, 0.004]);
        assert!((c.observed_order.unwrap() - 1.0).abs() < 1e-9);
        assert!((c.extrapolated.unwrap() - 2.0).abs() < 1e-12);
        assert!((c.extrapolated_discrepancy.unwrap() - 0.5).abs() < 1e-12);
        let gci = 1.25 * (0.003f64 / 2.003) / 1.0;
        assert!((c.gci.unwrap() - gci).abs() < 1e-9);
        // The discrepancy against the model does not vanish, so it has no clean order.
        assert!(c.fitted_order.unwrap() < 0.1);
        // Against the exact limit it is first order.
        let exact = convergence(&dts, &f, 2.0);
        assert!((exact.fitted_order.unwrap() - 1.0).abs() < 1e-9);
        assert!(exact.extrapolated_discrepancy.unwrap().abs() < 1e-12);
    }

    #[test]
    fn richardson_on_a_second_order_sequence_and_no_order_when_oscillating() {
        let dts = [0.1, 0.05, 0.025];
        let f: Vec<f64> = dts.iter().map(|h| 5.0 - 0.7 * h * h).collect();
        let c = convergence(&dts, &f, 5.0);
        assert!((c.observed_order.unwrap() - 2.0).abs() < 1e-9);
        assert!((c.extrapolated.unwrap() - 5.0).abs() < 1e-12);
        let oscillating = convergence(&dts, &[1.0, 1.1, 0.95], 1.0);
        assert_eq!(oscillating.observed_order, None);
        assert_eq!(oscillating.extrapolated, None);
        assert_eq!(oscillating.gci, None);
        let uneven = convergence(&[0.1, 0.05, 0.01], &[1.0, 1.1, 1.2], 1.0);
        assert_eq!(uneven.observed_order, None);
    }
}
