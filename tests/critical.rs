//! Critical postures (menu option 5): the fast sweep against an obviously correct brute-force
//! sweep through the static model, every reported posture re-evaluated through `static`, the
//! balance, floor and clearance rules on hand-made postures just inside and just outside each
//! rule, parry's verdicts against the sweep's cheap clearance test, and bad input at the CLI.
//!
//! Tolerances: the sweep and the static model add the same terms in a different order, so
//! their compressions differ by rounding only — a few ulps of the largest term, the moment over
//! the 5 cm lever (≈ 1e4 N), i.e. ~1e-11 N. 1e-9 relative is far above that and far below any
//! physical difference. Largest safe loads are a quotient, (limit − C0) / slope, whose rounding
//! grows as the slope shrinks, and the static model steps its answer down by a few ulps to stay
//! within the limit; 1e-7 relative covers both.

use std::process::Command;

use sagittal_model::critical::checks::{
    is_above_floor, is_balanced, links_clear, posture_checks, PostureChecks, BOUNDARY_MARGIN,
};
use sagittal_model::critical::clearance::{
    capsules_intersect, capsules_intersect_fast, AMBIGUITY, CAPSULE_RADIUS_FRACTION,
};
use sagittal_model::critical::grid::{posture_of, GridKey};
use sagittal_model::critical::range::height_above_floor;
use sagittal_model::critical::spec::band_index;
use sagittal_model::critical::{
    sweep, ClearancePairs, Extreme, Hold, Increments, LiftRange, LoadChoices, LoadRule,
    ReferenceHeights, SweepResult, SweepSpec,
};
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::{
    evaluate_static, Body, Kinematics, Link, Options, Percentile, Posture, PresetSet,
    SegmentChoices, Sex, TrunkSplit, Vec2,
};

fn body(sex: Sex) -> Body {
    Body::preset(
        sex,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .unwrap()
}

fn kinematics(body: &Body, posture: &Posture, options: &Options) -> Kinematics {
    let any = Options {
        allow_any_posture: true,
        ..*options
    };
    evaluate_static(body, posture, 0.0, &any)
        .unwrap()
        .kinematics
}

/// Equal to `rel` of the larger magnitude, or to `rel` absolutely near zero (approx's
/// relative comparison; two equal infinities, the sweep's "every load" and "none", are equal).
fn close(a: f64, b: f64, rel: f64) -> bool {
    approx::relative_eq!(a, b, epsilon = rel, max_relative = rel)
}

/// The load choices a sweep runs under.
fn choices(spec: &SweepSpec) -> LoadChoices {
    LoadChoices {
        hold: spec.hold,
        load_rule: spec.load_rule,
    }
}

/// The largest safe load as the sweep encodes it (+∞ every load, −∞ none), under the
/// evaluation's own options: what `safe_load_by` decides by, with the evaluation's shear limit.
fn encoded_max_load_by(e: &sagittal_model::Evaluation, options: &Options) -> f64 {
    let safe = e.safe_loads_by(options.safe_load_by).interval;
    if safe.is_empty() {
        f64::NEG_INFINITY
    } else {
        safe.hi
    }
}

/// [`encoded_max_load_by`] by the compression alone (the default options).
fn encoded_max_load(e: &sagittal_model::Evaluation) -> f64 {
    encoded_max_load_by(e, &Options::default())
}

#[derive(Debug, Default, Clone)]
struct RefBand {
    kept: u64,
    worst: Option<(f64, GridKey)>,
    best: Option<(f64, GridKey)>,
    least: Option<(f64, GridKey)>,
}

struct Reference {
    considered: u64,
    kept: u64,
    critical: u64,
    bands: Vec<RefBand>,
}

/// Plain nested loops over every multiple of each increment in a box a step wider than each
/// angle's range of motion, every posture through `evaluate_static` (which rejects those
/// outside the ranges of motion) and the one-posture checks (parry on every pair).
fn reference(body: &Body, options: &Options, spec: &SweepSpec) -> Reference {
    let heights = ReferenceHeights::of(body);
    let (lo, hi) = heights.bounds(spec.range);
    let n = ((hi - lo) / spec.band).ceil().max(1.0) as usize;
    let inc = spec.increments.0;
    let load = spec.load.unwrap_or(0.0);
    let ks = |i: usize, a: f64, b: f64| {
        ((a / inc[i]).floor() as i32 - 1)..=((b / inc[i]).ceil() as i32 + 1)
    };
    let mut r = Reference {
        considered: 0,
        kept: 0,
        critical: 0,
        bands: vec![RefBand::default(); n],
    };
    for k1 in ks(0, 45.0, 130.0) {
        let t1 = k1 as f64 * inc[0];
        for k2 in ks(1, t1, t1 + 160.0) {
            let t2 = k2 as f64 * inc[1];
            for k8 in ks(2, t2 - 160.0, t2 + 30.0) {
                let t8 = k8 as f64 * inc[2];
                // θ4 is within 15° of θ8 under either trunk split.
                for k5 in ks(3, t8 - 255.0, t8 + 15.0) {
                    let t5 = k5 as f64 * inc[3];
                    for k6 in ks(4, t5, t5 + 150.0) {
                        let t6 = k6 as f64 * inc[4];
                        for k7 in ks(5, t6 - 80.0, t6 + 80.0) {
                            let key = [k1, k2, k8, k5, k6, k7];
                            let posture = posture_of(&key, &spec.increments);
                            let Ok(e) = evaluate_static(body, &posture, load, options) else {
                                continue;
                            };
                            r.considered += 1;
                            let angles = resolve_posture(body, &posture, options).unwrap();
                            let k = &e.kinematics;
                            let c = posture_checks(
                                body,
                                &e,
                                &angles,
                                t8,
                                spec.clearance,
                                choices(spec),
                            );
                            let h = height_above_floor(k.grip.y, body.anthropometry.ankle_height);
                            if !(c.all() && h >= lo && h <= hi) {
                                continue;
                            }
                            r.kept += 1;
                            let b = &mut r.bands[band_index(h, lo, spec.band, n)];
                            b.kept += 1;
                            let comp = e.l5s1.compression;
                            let ml = encoded_max_load_by(&e, options);
                            if b.worst.is_none_or(|(w, _)| comp > w) {
                                b.worst = Some((comp, key));
                            }
                            if b.best.is_none_or(|(w, _)| ml > w) {
                                b.best = Some((ml, key));
                            }
                            if b.least.is_none_or(|(w, _)| ml < w) {
                                b.least = Some((ml, key));
                            }
                            if comp >= e.l5s1.limit {
                                r.critical += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    r
}

/// A posture the sweep singled out may differ from the reference's only in a tie: then it
/// must re-evaluate to the reference's figure.
fn same_extreme(
    what: &str,
    band: usize,
    fast: (f64, GridKey),
    slow: (f64, GridKey),
    rel: f64,
    refigure: impl Fn(&GridKey) -> f64,
) {
    assert!(
        close(fast.0, slow.0, rel),
        "band {band} {what}: sweep {} at {:?}, reference {} at {:?}",
        fast.0,
        fast.1,
        slow.0,
        slow.1
    );
    if fast.1 != slow.1 {
        let again = refigure(&fast.1);
        assert!(
            close(again, slow.0, rel),
            "band {band} {what}: the sweep's posture {:?} re-evaluates to {again}, the \
             reference's {:?} to {}",
            fast.1,
            slow.1,
            slow.0
        );
    }
}

fn compare(body: &Body, options: &Options, spec: &SweepSpec) -> SweepResult {
    let fast = sweep(body, options, spec, &|_, _| {}).unwrap();
    let slow = reference(body, options, spec);
    assert_eq!(fast.considered, slow.considered, "considered");
    assert_eq!(fast.kept, slow.kept, "kept");
    assert_eq!(fast.critical_total, slow.critical, "critical");
    assert!(fast.kept > 0, "the comparison must cover kept postures");
    let load = spec.load.unwrap_or(0.0);
    let eval = |key: &GridKey| {
        evaluate_static(body, &posture_of(key, &spec.increments), load, options).unwrap()
    };
    for (i, (f, s)) in fast.bands.iter().zip(&slow.bands).enumerate() {
        assert_eq!(f.kept, s.kept, "band {i} kept");
        let compression = |e: Option<Extreme>| e.map(|e| (e.compression, e.key));
        let max_load = |e: Option<Extreme>| e.map(|e| (e.max_load, e.key));
        match (compression(f.worst), s.worst) {
            (Some(a), Some(b)) => {
                same_extreme("worst", i, a, b, 1e-9, |k| eval(k).l5s1.compression)
            }
            (a, b) => assert_eq!(a.is_some(), b.is_some(), "band {i} worst"),
        }
        for (what, a, b) in [
            ("best", max_load(f.best), s.best),
            ("safe in every", max_load(f.safe_in_every), s.least),
        ] {
            match (a, b) {
                (Some(a), Some(b)) => same_extreme(what, i, a, b, 1e-7, |k| {
                    encoded_max_load_by(&eval(k), options)
                }),
                (a, b) => assert_eq!(a.is_some(), b.is_some(), "band {i} {what}"),
            }
        }
    }
    fast
}

#[test]
fn fast_sweep_matches_brute_force_floor_reach_with_load() {
    let b = body(Sex::Male);
    let spec = SweepSpec::new(
        LiftRange::FloorReach,
        Increments::new([15.0, 20.0, 20.0, 25.0, 30.0, 20.0]).unwrap(),
        0.05,
        Some(120.0),
        ClearancePairs::LateralArms,
        50,
    )
    .unwrap();
    compare(&b, &Options::default(), &spec);
}

#[test]
fn fast_sweep_matches_brute_force_without_load_pelvic_rhythm_all_pairs() {
    let b = body(Sex::Female);
    let options = Options {
        trunk_split: TrunkSplit::PelvicRhythm,
        ..Options::default()
    };
    let spec = SweepSpec::new(
        LiftRange::KnuckleShoulder,
        Increments::new([20.0, 20.0, 15.0, 30.0, 25.0, 30.0]).unwrap(),
        0.08,
        None,
        ClearancePairs::All,
        50,
    )
    .unwrap();
    compare(&b, &options, &spec);
}

/// Held beside the legs, the stricter load rule, and the safe load by compression and by
/// the shear against the frequent-loading limit (700 N): the sweep's per-trunk shear cap on
/// the safe load and its load rules against the brute force's static evaluations.
#[test]
fn fast_sweep_matches_brute_force_by_compression_and_shear_held_beside_the_legs() {
    let b = body(Sex::Male);
    let options = Options {
        safe_load_by: sagittal_model::SafeLoadBy::CompressionAndShear,
        shear_limit: sagittal_model::ShearLimit::Frequent,
        ..Options::default()
    };
    for load_rule in [LoadRule::Adds, LoadRule::Carries] {
        let spec = SweepSpec {
            hold: Hold::Sides,
            load_rule,
            ..SweepSpec::new(
                LiftRange::FloorShoulder,
                Increments::new([15.0, 20.0, 20.0, 25.0, 30.0, 20.0]).unwrap(),
                0.1,
                Some(150.0),
                ClearancePairs::LateralArms,
                50,
            )
            .unwrap()
        };
        let r = compare(&b, &options, &spec);
        // The shear must limit some band's most favourable load, or the cap went untested.
        let limited_by_shear = r.bands.iter().filter_map(|band| band.best).any(|x| {
            let e = evaluate_static(&b, &x.posture, 150.0, &options).unwrap();
            e.safe_loads_by(options.safe_load_by).limited_by == Some(sagittal_model::Limiter::Shear)
        });
        assert!(
            limited_by_shear,
            "{load_rule:?}: no band limited by the shear"
        );
    }
}

#[test]
fn fast_sweep_matches_brute_force_floor_knuckle_critical() {
    let b = body(Sex::Female);
    let spec = SweepSpec::new(
        LiftRange::FloorKnuckle,
        Increments::uniform(20.0).unwrap(),
        0.1,
        Some(250.0),
        ClearancePairs::All,
        50,
    )
    .unwrap();
    let r = compare(&b, &Options::default(), &spec);
    assert!(
        r.critical_total > 0,
        "a 250 N load must make some postures critical"
    );
}

/// Every posture the sweep reports, re-evaluated through the static model, gives the reported
/// compression, largest safe load and grip height, passes every posture check, and lies in
/// its band (critical ones: at or over the limit).
#[test]
fn reported_postures_reevaluate_to_the_reported_figures() {
    let b = body(Sex::Male);
    let options = Options::default();
    let load = 150.0;
    let spec = SweepSpec::new(
        LiftRange::FloorShoulder,
        Increments::uniform(10.0).unwrap(),
        0.05,
        Some(load),
        ClearancePairs::LateralArms,
        40,
    )
    .unwrap();
    let r = sweep(&b, &options, &spec, &|_, _| {}).unwrap();
    let check = |p: &Posture, h: f64| {
        let e = evaluate_static(&b, p, load, &options).unwrap();
        let angles = resolve_posture(&b, p, &options).unwrap();
        let c = posture_checks(&b, &e, &angles, p.theta8, spec.clearance, choices(&spec));
        assert!(c.all(), "{p:?}: {c:?}");
        let grip = height_above_floor(e.kinematics.grip.y, b.anthropometry.ankle_height);
        // The sweep's direction tables use libm's sine and cosine, the static model the
        // vectorised ones (within 4 ulps of libm, tested in `kinematics`): the heights agree
        // to ~1e-15 m, so 1e-12 m is rounding, not modelling.
        assert!((grip - h).abs() < 1e-12, "{p:?}: grip height {grip} vs {h}");
        e
    };
    for band in &r.bands {
        let in_band = |h: f64| h >= band.band.low && h <= band.band.high;
        for x in [band.worst, band.best, band.safe_in_every]
            .into_iter()
            .flatten()
        {
            let e = check(&x.posture, x.grip_height);
            assert!(close(e.l5s1.compression, x.compression, 1e-9), "{x:?}");
            assert!(close(encoded_max_load(&e), x.max_load, 1e-7), "{x:?}");
            assert!(in_band(x.grip_height), "{x:?}");
        }
    }
    assert!(!r.critical.is_empty());
    for c in &r.critical {
        let e = check(&c.posture, c.grip_height);
        assert!(close(e.l5s1.compression, c.compression, 1e-9));
        assert!(c.compression >= r.limit);
    }
}

/// The smallest `x` in [a, b] with `pred(x)` true, for `pred` false at `a` and true at `b`.
/// The reported postures of every band of each of the six ranges at 10° (the rules are the
/// same at any increment; 10° keeps the six sweeps to about a second), as `(range, band's
/// low end, role, posture)` with the role "worst", "most favourable" or "safe in every".
fn reported_postures(load: f64) -> Vec<(LiftRange, f64, &'static str, Posture)> {
    let b = body(Sex::Male);
    let options = Options::default();
    let mut out = Vec::new();
    for range in LiftRange::ALL {
        let spec = SweepSpec::new(
            range,
            Increments::uniform(10.0).unwrap(),
            0.05,
            Some(load),
            ClearancePairs::LateralArms,
            0,
        )
        .unwrap();
        let r = sweep(&b, &options, &spec, &|_, _| {}).unwrap();
        for band in &r.bands {
            for (role, x) in [
                ("worst", band.worst),
                ("most favourable", band.best),
                ("safe in every", band.safe_in_every),
            ] {
                if let Some(x) = x {
                    out.push((range, band.band.low, role, x.posture));
                }
            }
        }
    }
    out
}

/// Lifts only: in every band of each of the six ranges, the worst, the most favourable and
/// the safe-in-every postures re-evaluate through the static model with every posture check
/// true — the load in front of L5/S1, the whole hand above the floor, the load rules
/// included. (Under the earliest rules the most favourable posture of every floor–knuckle
/// band at 200 N had the grip behind L5/S1 and the hand through the floor.)
#[test]
fn every_band_of_every_range_reports_lifts_that_pass_every_check() {
    let b = body(Sex::Male);
    let options = Options::default();
    let load = 200.0;
    let reported = reported_postures(load);
    for range in LiftRange::ALL {
        assert!(
            reported.iter().any(|r| r.0 == range),
            "{range:?}: no posture reported"
        );
    }
    for (range, low, role, p) in reported {
        let e = evaluate_static(&b, &p, load, &options).unwrap();
        let angles = resolve_posture(&b, &p, &options).unwrap();
        let c = posture_checks(
            &b,
            &e,
            &angles,
            p.theta8,
            ClearancePairs::LateralArms,
            LoadChoices::default(),
        );
        assert!(c.all(), "{range:?} band {low:.2} {role} {p:?}: {c:?}");
    }
}

/// No reported posture has a flexor moment: docs/model.md's erector rule (the moment at the
/// load extensor) keeps them out. Before it, the most favourable postures of the bands near
/// reach height of floor–reach, knuckle–reach and shoulder–reach leaned back 20° (θ8 = 110°)
/// with the arm raised and the grip just forward of L5/S1, with a flexor moment of about
/// −16 N·m at 200 N and a safe load near 5.6 kN (the compression then the axial force alone).
#[test]
fn no_reported_posture_has_a_flexor_moment() {
    let b = body(Sex::Male);
    let options = Options::default();
    let load = 200.0;
    for (range, low, role, p) in reported_postures(load) {
        let e = evaluate_static(&b, &p, load, &options).unwrap();
        assert!(
            !e.l5s1.flexor_moment,
            "{range:?} band {low:.2} {role} {p:?}: flexor moment {}",
            e.l5s1.moment
        );
    }
}

fn bisect(mut a: f64, mut b: f64, pred: impl Fn(f64) -> bool) -> f64 {
    assert!(!pred(a) && pred(b));
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if pred(m) {
            b = m
        } else {
            a = m
        }
    }
    b
}

#[test]
fn balance_rule_just_inside_and_just_outside_toe_and_heel() {
    let b = body(Sex::Male);
    let o = Options::default();
    // Arms straight forward: a heavy enough load carries the centre of mass past the toe.
    let forward = Posture {
        theta5: 0.0,
        theta6: 0.0,
        theta7: 0.0,
        ..Posture::UPRIGHT
    };
    let k = kinematics(&b, &forward, &o);
    assert!(is_balanced(&b, &k, 0.0));
    let edge = bisect(0.0, 2000.0, |w| !is_balanced(&b, &k, w));
    assert!(
        is_balanced(&b, &k, edge * (1.0 - 1e-6)),
        "just inside the toe"
    );
    assert!(
        !is_balanced(&b, &k, edge * (1.0 + 1e-6)),
        "just outside the toe"
    );
    // Arms back as far as the shoulder allows: the load carries it behind the heel.
    let back = Posture {
        theta5: -150.0,
        theta6: -150.0,
        theta7: -150.0,
        ..Posture::UPRIGHT
    };
    let k = kinematics(&b, &back, &o);
    let edge = bisect(0.0, 2000.0, |w| !is_balanced(&b, &k, w));
    assert!(
        is_balanced(&b, &k, edge * (1.0 - 1e-6)),
        "just inside the heel"
    );
    assert!(
        !is_balanced(&b, &k, edge * (1.0 + 1e-6)),
        "just outside the heel"
    );
    // Leaning the trunk forward with the arms hanging, no load: the same rule in angle.
    let lean = |t8: f64| Posture {
        theta8: t8,
        ..forward
    };
    let edge = bisect(0.0, 90.0, |t8| {
        is_balanced(&b, &kinematics(&b, &lean(t8), &o), 0.0)
    });
    assert!(is_balanced(
        &b,
        &kinematics(&b, &lean(edge + 1e-6), &o),
        0.0
    ));
    assert!(!is_balanced(
        &b,
        &kinematics(&b, &lean(edge - 1e-6), &o),
        0.0
    ));
}

#[test]
fn floor_rule_for_the_whole_hand_and_for_a_joint() {
    let b = body(Sex::Male);
    let o = Options::default();
    // The rule's boundary: the floor, a point within the margin of it counted as on it.
    let floor = -b.anthropometry.ankle_height - BOUNDARY_MARGIN;
    // Squatting with the trunk horizontal, the arm lowered towards the floor by θ5.
    let squat = |t5: f64, t7: f64| Posture {
        theta1: 45.0,
        theta2: 170.0,
        theta8: 0.0,
        theta5: t5,
        theta6: t5,
        theta7: t7,
    };
    // The hand pointing down: its distal end is the lowest point; find where it meets the
    // floor. Just past that edge the grip is still above the floor, so a rule that tested the
    // grip only would pass the posture: the whole hand must be above it.
    let tip_above = |t5: f64| kinematics(&b, &squat(t5, t5), &o).fingertip.y >= floor;
    let edge = bisect(-90.0, -10.0, tip_above);
    let inside = kinematics(&b, &squat(edge + 1e-7, edge + 1e-7), &o);
    let outside = kinematics(&b, &squat(edge - 1e-7, edge - 1e-7), &o);
    assert!(is_above_floor(&inside) && !is_above_floor(&outside));
    assert!(outside.fingertip.y < floor && outside.fingertip.y > floor - 1e-6);
    assert!(outside.grip.y > floor + 0.01, "grip at {}", outside.grip.y);
    // The hand pointing up: the wrist, a joint, goes below the floor while the grip stays
    // above it, and that fails the rule too.
    let wrist_above = |t5: f64| {
        kinematics(&b, &squat(t5, 90.0), &o)
            .joint(Link::Hand.index() - 1)
            .y
            >= floor
    };
    let edge = bisect(-90.0, -10.0, wrist_above);
    let inside = kinematics(&b, &squat(edge + 1e-7, 90.0), &o);
    let outside = kinematics(&b, &squat(edge - 1e-7, 90.0), &o);
    assert!(is_above_floor(&inside));
    assert!(!is_above_floor(&outside) && outside.grip.y > floor);
}

#[test]
fn clearance_rule_pelvis_on_the_calf_just_inside_and_outside() {
    let b = body(Sex::Male);
    let o = Options::default();
    // A deep squat: as the knee bends, the pelvis comes down onto the lower leg.
    let squat = |t2: f64| Posture {
        theta1: 45.0,
        theta2: t2,
        theta8: 60.0,
        ..Posture::UPRIGHT
    };
    let clear = |t2: f64| {
        links_clear(
            &b,
            &kinematics(&b, &squat(t2), &o),
            ClearancePairs::LateralArms,
        )
    };
    assert!(clear(150.0) && !clear(205.0));
    let edge = bisect(150.0, 205.0, |t2| !clear(t2));
    assert!(clear(edge - 1e-6), "just clear");
    assert!(!clear(edge + 1e-6), "just touching");
    // Under every-pair clearance too: the legs and trunk are tested there as well.
    let k = kinematics(&b, &squat(edge + 1e-6), &o);
    assert!(!links_clear(&b, &k, ClearancePairs::All));
    // Standing upright with the arms hanging is clear under the default pairs; under `all`
    // the forearm, hanging beside the hip in the projection, touches the pelvis.
    let k = kinematics(&b, &Posture::UPRIGHT, &o);
    assert!(links_clear(&b, &k, ClearancePairs::LateralArms));
    assert!(!links_clear(&b, &k, ClearancePairs::All));
}

#[test]
fn hand_against_upper_arm_under_default_pairs() {
    let b = body(Sex::Male);
    let o = Options::default();
    // Elbow fully bent, the wrist flexed back across the upper arm.
    let fold = |t7: f64| Posture {
        theta5: -90.0,
        theta6: 60.0,
        theta7: t7,
        ..Posture::UPRIGHT
    };
    let clear = |t7: f64| {
        links_clear(
            &b,
            &kinematics(&b, &fold(t7), &o),
            ClearancePairs::default(),
        )
    };
    assert!(clear(60.0));
    assert!(!clear(140.0));
    let edge = bisect(60.0, 140.0, |t| !clear(t));
    assert!(clear(edge - 1e-6) && !clear(edge + 1e-6));
}

/// The sweep's clearance test is parry's verdict: on random capsules of the body's radii,
/// far apart, near touching (within a few ambiguity bands either side) and crossing.
#[test]
fn cheap_clearance_test_agrees_with_parry_everywhere() {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let radii = CAPSULE_RADIUS_FRACTION.map(|f| f * 1.759);
    let mut near = 0;
    for n in 0..200_000 {
        let p0 = Vec2::new(rnd() - 0.5, rnd() - 0.5);
        let p1 = p0 + 0.4 * Vec2::new(rnd() - 0.5, rnd() - 0.5);
        let rp = radii[n % 8];
        let rq = radii[(n / 8) % 8];
        let dir = Vec2::new(rnd() - 0.5, rnd() - 0.5).normalize();
        let q0 = Vec2::new(rnd() - 0.5, rnd() - 0.5);
        let mut q1 = q0 + 0.4 * dir;
        if n % 2 == 0 {
            // Move q so that its distance from p is rp + rq plus a few ambiguity bands.
            let d = sagittal_model::critical::clearance::segment_distance(p0, p1, q0, q1);
            if d > 0.0 {
                let gap = (rnd() - 0.5) * 10.0 * AMBIGUITY;
                let target = rp + rq + gap;
                // Slide q along the normal of its closest approach: scale about p's midpoint.
                let mid = 0.5 * (p0 + p1);
                let s = target / d;
                let (a, c) = (mid + s * (q0 - mid), mid + s * (q1 - mid));
                let d2 = sagittal_model::critical::clearance::segment_distance(p0, p1, a, c);
                if (d2 - (rp + rq)).abs() < 20.0 * AMBIGUITY {
                    near += 1;
                }
                q1 = c;
                let q0b = a;
                assert_eq!(
                    capsules_intersect_fast(p0, p1, rp, q0b, q1, rq),
                    capsules_intersect(p0, p1, rp, q0b, q1, rq),
                    "{p0:?} {p1:?} {rp} {q0b:?} {q1:?} {rq}"
                );
                continue;
            }
        }
        assert_eq!(
            capsules_intersect_fast(p0, p1, rp, q0, q1, rq),
            capsules_intersect(p0, p1, rp, q0, q1, rq),
            "{p0:?} {p1:?} {rp} {q0:?} {q1:?} {rq}"
        );
    }
    assert!(near > 1000, "only {near} near-touching cases were tried");
}

#[test]
fn sweep_is_the_same_whatever_the_thread_split() {
    let b = body(Sex::Male);
    let spec = SweepSpec::new(
        LiftRange::KnuckleReach,
        Increments::uniform(15.0).unwrap(),
        0.05,
        Some(80.0),
        ClearancePairs::LateralArms,
        20,
    )
    .unwrap();
    let o = Options::default();
    let a = sweep(&b, &o, &spec, &|_, _| {}).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let c = pool.install(|| sweep(&b, &o, &spec, &|_, _| {}).unwrap());
    assert_eq!(a.bands, c.bands);
    assert_eq!(a.critical, c.critical);
    assert_eq!((a.considered, a.kept), (c.considered, c.kept));
}

fn sagittal(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sagittal-under-test"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn bad_input_is_one_line_naming_the_option_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["--range", "floor-ceiling"], "--range"),
        (&["--range", "floor-reach", "--step", "0"], "--step"),
        (&["--range", "floor-reach", "--step", "-5"], "--step"),
        (&["--range", "floor-reach", "--step", "90"], "--step"),
        (
            &["--range", "floor-reach", "--step", "5,5,5,5,200,5"],
            "--step theta6",
        ),
        (&["--range", "floor-reach", "--step", "nan"], "--step"),
        (&["--range", "floor-reach", "--band", "0"], "--band"),
        (&["--range", "floor-reach", "--band", "-0.1"], "--band"),
        (&["--range", "floor-reach", "--band", "1e-9"], "--band"),
        (&["--range", "floor-reach", "--load", "-1"], "--load"),
        (&["--range", "floor-reach", "--load", "inf"], "--load"),
    ];
    for (args, option) in cases {
        let mut all = vec!["critical"];
        all.extend_from_slice(args);
        let out = sagittal(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(option), "{args:?}: {err}");
        assert!(err.contains("expected"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = sagittal(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // No progress bar when stderr is not a terminal.
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Through the CLI: the reported worst and best postures, run through `static` and
/// `max-load`, give the reported compression, largest safe load and grip height, with every
/// posture check passed.
#[test]
fn cli_critical_postures_reevaluate_through_static() {
    let plot = tempfile::NamedTempFile::new().unwrap();
    let plot_path = plot.path().to_str().unwrap().to_string();
    let r = json(&[
        "critical",
        "--range",
        "knuckle-shoulder",
        "--load",
        "100",
        "--step",
        "15",
        "--band",
        "0.1",
        "--json",
        "--exhaustive",
        "--plot",
        &plot_path,
    ]);
    let svg = std::fs::read_to_string(&plot_path).unwrap();
    assert!(svg.contains("<svg") && svg.contains("compression"));
    assert!(r["considered"].as_u64().unwrap() >= r["kept"].as_u64().unwrap());
    let bands = r["bands"].as_array().unwrap();
    assert!(!bands.is_empty());
    let posture_arg = |p: &serde_json::Value| {
        ["theta1", "theta2", "theta8", "theta5", "theta6", "theta7"]
            .map(|n| p[n].as_f64().unwrap().to_string())
            .join(",")
    };
    let mut checked = 0;
    for band in bands.iter().step_by(3) {
        if let Some(w) = band.get("worst").filter(|w| !w.is_null()) {
            let p = posture_arg(&w["posture"]);
            let s = json(&["static", "--posture", &p, "--load", "100", "--json"]);
            let c = s["l5s1"]["compression"].as_f64().unwrap();
            assert!(close(c, w["compression"].as_f64().unwrap(), 1e-9), "{p}");
            assert_eq!(s["grip_height"], w["grip_height"], "{p}");
            for check in PostureChecks::NAMES {
                assert_eq!(s["posture_checks"][check], true, "{p} {check}");
            }
            if let Some(w) = w["max_load"].as_f64() {
                let m = json(&["max-load", "--posture", &p, "--json"]);
                assert!(close(m["max_load"].as_f64().unwrap(), w, 1e-7), "{p}");
            }
            checked += 1;
        }
        if let Some(best) = band.get("best").filter(|b| !b.is_null()) {
            if let Some(w) = best["max_load"].as_f64() {
                let p = posture_arg(&best["posture"]);
                let s = json(&["max-load", "--posture", &p, "--json"]);
                assert!(close(s["max_load"].as_f64().unwrap(), w, 1e-7), "{p}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 3, "only {checked} postures checked");
    let crit = &r["critical"];
    assert!(crit["postures"].as_array().unwrap().len() as u64 <= crit["total"].as_u64().unwrap());
}

#[test]
fn static_json_reports_grip_height_and_posture_checks() {
    let s = json(&["static", "--posture", "90,90,90,-90,-90,-90", "--json"]);
    let b = body(Sex::Male);
    let heights = ReferenceHeights::of(&b);
    assert_eq!(s["grip_height"].as_f64().unwrap(), heights.knuckle);
    // Upright with the arms hanging: a posture, but not a lift. The grip is over L5/S1 and
    // the moment zero, both decided by the 1 mm margin, and the grip is over the ankle.
    for (check, passes) in [
        ("within_rom", true),
        ("balanced", true),
        ("links_clear", true),
        ("above_floor", true),
        ("load_in_front", false),
        ("load_adds_compression", true),
        ("extensor_moment", false),
        ("held_in_front", false),
    ] {
        assert_eq!(s["posture_checks"][check], passes, "{check}");
    }
    let s = json(&[
        "static",
        "--posture",
        "90,90,90,-90,-90,-90",
        "--hold",
        "sides",
        "--json",
    ]);
    assert_eq!(s["posture_checks"]["held_in_front"], true);
    assert_eq!(s["choices"]["hold"], "sides");
    // Upright, the arms reaching forward (Table 3's row 4), held in front: every check passes.
    let s = json(&[
        "static",
        "--posture",
        "90,90,90,-45,60,60",
        "--load",
        "100",
        "--json",
    ]);
    for check in PostureChecks::NAMES {
        assert_eq!(s["posture_checks"][check], true, "{check}");
    }
    // Outside the ranges of motion (accepted on request) and leaning far forward.
    let s = json(&[
        "static",
        "--posture",
        "140,90,90,0,0,0",
        "--allow-any-posture",
        "--load",
        "400",
        "--json",
    ]);
    assert_eq!(s["posture_checks"]["within_rom"], false);
    // Trunk horizontal, arms forward, a heavy load: the centre of mass is past the toe.
    let s = json(&[
        "static",
        "--posture",
        "90,90,0,0,0,0",
        "--load",
        "400",
        "--json",
    ]);
    assert_eq!(s["posture_checks"]["within_rom"], true);
    assert_eq!(s["posture_checks"]["balanced"], false);
    assert_eq!(s["posture_checks"]["load_in_front"], true);
    // The arms swung back between the legs: the grip behind L5/S1, not a lift.
    let s = json(&[
        "static",
        "--posture",
        "90,90,45,-150,-145,-140",
        "--load",
        "200",
        "--json",
    ]);
    assert_eq!(s["posture_checks"]["load_in_front"], false);
    assert_eq!(s["posture_checks"]["balanced"], true);
    let notes = s["messages"].as_array().unwrap();
    assert!(
        notes
            .iter()
            .any(|m| m.as_str().unwrap().contains("load not in front of L5/S1")),
        "{notes:?}"
    );
}

#[test]
fn reference_heights_are_ordered_and_from_the_standing_body() {
    let b = body(Sex::Male);
    let h = ReferenceHeights::of(&b);
    let a = &b.anthropometry;
    let l = &a.lengths;
    let shoulder = a.ankle_height + l.lower_leg + l.upper_leg + l.pelvis + l.torso;
    let arm = l.upper_arm + l.forearm + b.segments[Link::Hand.index()].com_fraction * l.hand;
    assert!((h.shoulder - shoulder).abs() < 1e-12);
    assert!((h.knuckle - (shoulder - arm)).abs() < 1e-12);
    assert!((h.reach - (shoulder + arm)).abs() < 1e-12);
    assert!(h.floor < h.knuckle && h.knuckle < h.shoulder && h.shoulder < h.reach);
    for r in LiftRange::ALL {
        let (lo, hi) = h.bounds(r);
        assert!(lo < hi, "{}", r.name());
        assert_eq!(LiftRange::from_name(r.name()).unwrap(), r);
    }
}

/// Every posture of the paper's Table 3 and of case study 1 (the stoop lift, trunk 0° to
/// 80°, every degree) lies inside the ranges of motion, under either trunk split: the ranges
/// admit the paper's own postures (row 3's knee, 140°, on its limit). A range narrower than
/// docs/model.md's, or a wrongly signed L5/S1 angle under the pelvic rhythm, refuses one.
#[test]
fn table3_and_case_study_1_postures_are_inside_the_ranges_of_motion() {
    use sagittal_model::posture::{range_of_motion_violation, within_ranges_of_motion};
    use sagittal_validation::paper::{fig5, TABLE3};
    let body = body(Sex::Male);
    let l = body.anthropometry.lengths;
    let mut postures: Vec<Posture> = TABLE3
        .iter()
        .map(|r| Posture::from_array(r.posture).unwrap())
        .collect();
    postures.extend((0..=80).map(|a| fig5::stoop(a as f64)));
    for split in [TrunkSplit::Rigid, TrunkSplit::PelvicRhythm] {
        for p in &postures {
            let angles = p.link_angles(split, l.pelvis, l.torso);
            assert!(
                within_ranges_of_motion(&angles, p.theta8),
                "{p:?} under {split:?}: {:?}",
                range_of_motion_violation(&angles, p.theta8)
            );
        }
    }
    // Row 3's knee is on the limit: 200° − 60° = 140°.
    let knee =
        &sagittal_model::posture::RANGES_OF_MOTION[sagittal_model::posture::range_index::KNEE];
    assert_eq!(TABLE3[2].posture[1] - TABLE3[2].posture[0], knee.max);
}

/// Held beside the legs with no `--load-rule` given, the search takes `carries`
/// (`LoadRule::default_for`): under `adds` every floor-level band's most favourable posture was
/// the blind spot's edge, 205–217 kN in the hands (issue 24). Now no band's largest safe load
/// passes the compression limit, and the document says which rule it ran under.
#[test]
fn held_beside_the_legs_by_default_no_band_names_the_blind_spots_edge() {
    let doc = json(&[
        "critical",
        "--range",
        "floor-knuckle",
        "--load",
        "200",
        "--hold",
        "sides",
        "--json",
    ]);
    assert_eq!(doc["choices"]["load_rule"], "carries");
    let limit = doc["limit"].as_f64().unwrap();
    let bands = doc["bands"].as_array().unwrap();
    let named: Vec<f64> = bands
        .iter()
        .filter_map(|b| b["best"]["max_load"].as_f64())
        .collect();
    assert!(!named.is_empty(), "no band names a most favourable posture");
    for b in bands {
        assert_ne!(b["best"]["max_load_status"], "unlimited", "{b}");
        if let Some(w) = b["best"]["max_load"].as_f64() {
            assert!(
                w <= limit,
                "most favourable {w} N above the limit {limit} N: {b}"
            );
        }
    }
    // Asked for, docs/model.md's rule is still there, edge and all.
    let adds = json(&[
        "critical",
        "--range",
        "floor-knuckle",
        "--load",
        "200",
        "--hold",
        "sides",
        "--load-rule",
        "adds",
        "--json",
    ]);
    assert_eq!(adds["choices"]["load_rule"], "adds");
    assert!(adds["bands"]
        .as_array()
        .unwrap()
        .iter()
        .any(|b| b["best"]["max_load"]
            .as_f64()
            .is_some_and(|w| w > 10.0 * limit)));
}
