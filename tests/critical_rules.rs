//! The critical search's load rules (docs/model.md, "Critical postures", rules 6–8) and the
//! margin its boundary checks are decided with: that they bite (without them the search
//! returns the postures it reported before, every one "unlimited"), that with them no band of
//! any range names an unbounded posture, one that lifts nothing, or one the rules refuse —
//! each reported posture is re-evaluated through the static model and its own posture checks —
//! under either way of holding the load, at 5° and at 2°, and that each rule sets postures aside.

use sagittal_model::critical::checks::{
    evaluation_compression_slope, is_extensor_at_load, BOUNDARY_MARGIN, FRONT_HOLD_DISTANCE,
};
use sagittal_model::critical::{
    posture_checks, pruned_search, sweep, ClearancePairs, Extreme, Hold, Increments, LiftRange,
    LiftRules, LoadChoices, LoadRule, PrunedResult, SweepSpec,
};
use sagittal_model::evaluation::resolve_posture;
use sagittal_model::{
    evaluate_static, Body, Joint, Options, Percentile, Posture, PresetSet, SegmentChoices, Sex,
};

fn body() -> Body {
    Body::preset(
        Sex::Male,
        Percentile::P50,
        PresetSet::NhanesII,
        SegmentChoices::default(),
    )
    .unwrap()
}

fn spec(range: LiftRange, step: f64, hold: Hold, load_rule: LoadRule) -> SweepSpec {
    let spec = SweepSpec::new(
        range,
        Increments::uniform(step).unwrap(),
        0.05,
        Some(200.0),
        ClearancePairs::LateralArms,
        10,
    )
    .unwrap();
    SweepSpec {
        hold,
        load_rule,
        ..spec
    }
}

/// The most favourable posture of each floor–knuckle band at 5° with 200 N, as
/// `sagittal critical --range floor-knuckle --load 200` printed them before the load rules
/// (commit c424e6e), every one with an unlimited safe load: the trunk 20° below the horizontal,
/// the arms swung back, the grip just in front of L5/S1.
const BEFORE: [[f64; 6]; 16] = [
    [50.0, 125.0, -20.0, -130.0, -110.0, -155.0],
    [50.0, 125.0, -20.0, -155.0, -105.0, -100.0],
    [50.0, 125.0, -20.0, -165.0, -100.0, -105.0],
    [50.0, 125.0, -20.0, -170.0, -110.0, -80.0],
    [50.0, 125.0, -20.0, -180.0, -110.0, -75.0],
    [50.0, 125.0, -20.0, -190.0, -105.0, -90.0],
    [50.0, 125.0, -20.0, -200.0, -105.0, -100.0],
    [50.0, 125.0, -20.0, -205.0, -115.0, -80.0],
    [50.0, 125.0, -20.0, -215.0, -120.0, -85.0],
    [50.0, 125.0, -20.0, -225.0, -120.0, -110.0],
    [50.0, 125.0, -20.0, -230.0, -130.0, -100.0],
    [50.0, 125.0, -20.0, -240.0, -135.0, -120.0],
    [50.0, 125.0, -20.0, -245.0, -145.0, -115.0],
    [50.0, 125.0, -20.0, -250.0, -155.0, -120.0],
    [50.0, 125.0, -20.0, -250.0, -170.0, -105.0],
    [50.0, 125.0, -15.0, -245.0, -165.0, -100.0],
];

/// The rules bite: the geometric rules alone (the search as it was) return the postures it
/// reported before, each unlimited; with the load rules none of them is reported and no
/// band's most favourable load is unbounded.
#[test]
fn without_the_load_rules_the_search_returns_the_postures_it_reported_before() {
    let b = body();
    let options = Options::default();
    let full = spec(LiftRange::FloorKnuckle, 5.0, Hold::Front, LoadRule::Adds);
    let geometric = SweepSpec {
        rules: LiftRules::GeometryOnly,
        ..full
    };
    let before = pruned_search(&b, &options, &geometric, &|_, _| {}).unwrap();
    assert_eq!(before.bands.len(), BEFORE.len());
    let mut same = 0;
    for (band, posture) in before.bands.iter().zip(BEFORE) {
        let best = band.best.unwrap();
        assert_eq!(best.max_load, f64::INFINITY, "{:?}", band.band);
        if best.posture.to_array() == posture {
            same += 1;
            continue;
        }
        // Where another posture is named, the earlier one (the smaller grid key of equal,
        // unlimited loads) is no longer a lift by the 1 mm margin: its grip is less than a
        // millimetre in front of L5/S1.
        let p = Posture::from_array(posture).unwrap();
        let e = evaluate_static(&b, &p, 200.0, &options).unwrap();
        let lever = e.kinematics.grip.x - e.kinematics.joint(Joint::L5S1.index()).x;
        assert!(
            lever > 0.0 && lever < BOUNDARY_MARGIN,
            "{:?}: {lever}",
            band.band
        );
    }
    assert!(same >= 12, "only {same} bands as before");
    let after = pruned_search(&b, &options, &full, &|_, _| {}).unwrap();
    for band in &after.bands {
        let best = band.best.unwrap();
        assert!(best.max_load.is_finite(), "{:?}: {best:?}", band.band);
        assert!(!BEFORE.contains(&best.posture.to_array()), "{best:?}");
    }
}

/// Every posture a band reports, re-evaluated through the static model with `spec`'s load:
/// every posture check passes under the spec's hold and load rule — the grip in front of
/// L5/S1, the moment extensor, dC/dW at least the rule's least, the grip 25 cm ahead of the
/// ankle when held in front — and the safe loads are bounded. Returns the largest of the
/// most favourable safe loads.
fn check_reported(b: &Body, r: &PrunedResult, spec: &SweepSpec, what: &str) -> f64 {
    let options = Options::default();
    let load = spec.load.unwrap();
    let choices = LoadChoices {
        hold: spec.hold,
        load_rule: spec.load_rule,
    };
    let mut largest: f64 = 0.0;
    let mut named = 0;
    for band in &r.bands {
        let roles: [(&str, Option<Extreme>); 3] = [
            ("worst", band.worst),
            ("most favourable", band.best),
            ("safe in every", band.safe_in_every),
        ];
        for (role, x) in roles {
            let Some(x) = x else { continue };
            let at = format!("{what} band {:.3} {role} {:?}", band.band.low, x.posture);
            let p: Posture = x.posture;
            let e = evaluate_static(b, &p, load, &options).unwrap();
            let angles = resolve_posture(b, &p, &options).unwrap();
            let c = posture_checks(b, &e, &angles, p.theta8, spec.clearance, choices);
            assert!(c.all(), "{at}: {c:?}");
            assert!(is_extensor_at_load(&e), "{at}: moment {}", e.l5s1.moment);
            assert!(
                evaluation_compression_slope(&e) >= spec.load_rule.least_slope(),
                "{at}: dC/dW {}",
                evaluation_compression_slope(&e)
            );
            if spec.hold == Hold::Front {
                assert!(
                    e.kinematics.grip.x >= FRONT_HOLD_DISTANCE - BOUNDARY_MARGIN,
                    "{at}"
                );
            }
            let l5s1 = e.kinematics.joint(Joint::L5S1.index()).x;
            assert!(e.kinematics.grip.x - l5s1 >= BOUNDARY_MARGIN, "{at}");
            assert!(x.max_load < f64::INFINITY, "{at}: unbounded");
            if role == "most favourable" && x.max_load.is_finite() {
                largest = largest.max(x.max_load);
                named += 1;
            }
        }
    }
    assert!(named > 0, "{what}: no band names a most favourable posture");
    largest
}

fn all_ranges(step: f64, choices: &[(Hold, LoadRule)]) {
    let b = body();
    let options = Options::default();
    let limit = options.limit.newtons(Sex::Male);
    for &(hold, rule) in choices {
        {
            for range in LiftRange::ALL {
                let s = spec(range, step, hold, rule);
                let r = pruned_search(&b, &options, &s, &|_, _| {}).unwrap();
                let what = format!(
                    "{} at {step}° {} {}",
                    range.name(),
                    hold.name(),
                    rule.name()
                );
                let largest = check_reported(&b, &r, &s, &what);
                // Held in front, or carried by the disc: no safe load above the compression
                // limit itself (a larger one needs a rate dC/dW below 1, a load whose weight
                // partly escapes the compression; see the next test).
                if hold == Hold::Front || rule == LoadRule::Carries {
                    assert!(largest <= limit, "{what}: most favourable {largest} N");
                }
            }
        }
    }
}

/// Done when: every range, both ways of holding the load, under docs/model.md's rule and the
/// stricter one, at 5°.
#[test]
fn no_band_of_any_range_names_an_unbounded_or_refused_posture_at_5_degrees() {
    let every: Vec<(Hold, LoadRule)> = Hold::ALL
        .iter()
        .flat_map(|&h| LoadRule::ALL.map(|r| (h, r)))
        .collect();
    all_ranges(5.0, &every);
}

/// The same at 2°, each way of holding the load under its default rule (`adds` in front,
/// `carries` beside the legs, `LoadRule::default_for`): what `critical` names by default.
#[test]
fn no_band_of_any_range_names_an_unbounded_or_refused_posture_at_2_degrees() {
    let defaults: Vec<(Hold, LoadRule)> = Hold::ALL
        .iter()
        .map(|&h| (h, LoadRule::default_for(h)))
        .collect();
    all_ranges(2.0, &defaults);
}

/// What `--load-rule carries` is for. Held beside the legs under docs/model.md's rule
/// (dC/dW > 0), the most favourable floor–knuckle postures sit just past the blind spot's
/// edge: dC/dW a little above the margin's 0.02 and safe loads above ten times the
/// compression limit, the load carried as shear and as tension along the torso. Under
/// `carries` every most favourable load is below the limit.
#[test]
fn held_beside_the_legs_docs_rule_leaves_the_blind_spots_edge_and_carries_removes_it() {
    let b = body();
    let options = Options::default();
    let limit = options.limit.newtons(Sex::Male);
    let adds = spec(LiftRange::FloorKnuckle, 5.0, Hold::Sides, LoadRule::Adds);
    let r = pruned_search(&b, &options, &adds, &|_, _| {}).unwrap();
    let edge = r
        .bands
        .iter()
        .filter_map(|band| band.best)
        .filter(|best| best.max_load > 10.0 * limit)
        .map(|best| {
            let e = evaluate_static(&b, &best.posture, 200.0, &options).unwrap();
            evaluation_compression_slope(&e)
        })
        .collect::<Vec<_>>();
    assert!(!edge.is_empty(), "no band at the edge");
    assert!(edge.iter().all(|&s| s < 0.05), "{edge:?}");
    let carries = SweepSpec {
        load_rule: LoadRule::Carries,
        ..adds
    };
    let r = pruned_search(&b, &options, &carries, &|_, _| {}).unwrap();
    assert!(check_reported(&b, &r, &carries, "floor-knuckle sides carries") <= limit);
}

/// Each load rule sets postures aside, as the exhaustive sweep counts them: the postures kept
/// without the load rules are those kept with them and those set aside, one count each. Held
/// beside the legs, the 25 cm rule sets none aside.
#[test]
fn each_load_rule_sets_postures_aside_and_the_counts_add_up() {
    let b = body();
    let options = Options::default();
    for (range, hold) in [
        (LiftRange::FloorReach, Hold::Front),
        (LiftRange::FloorReach, Hold::Sides),
        (LiftRange::KnuckleReach, Hold::Front),
    ] {
        let full = spec(range, 10.0, hold, LoadRule::Adds);
        let with = sweep(&b, &options, &full, &|_, _| {}).unwrap();
        let without = sweep(
            &b,
            &options,
            &SweepSpec {
                rules: LiftRules::GeometryOnly,
                ..full
            },
            &|_, _| {},
        )
        .unwrap();
        let x = with.set_aside;
        let what = format!("{} {}", range.name(), hold.name());
        assert!(x.load_lowers_compression > 0, "{what}: {x:?}");
        assert!(x.flexor_moment > 0, "{what}: {x:?}");
        match hold {
            Hold::Front => assert!(x.grip_near_ankle > 0, "{what}: {x:?}"),
            Hold::Sides => assert_eq!(x.grip_near_ankle, 0, "{what}"),
        }
        assert_eq!(without.set_aside.total(), 0);
        assert_eq!(without.kept, with.kept + x.total(), "{what}");
        for (a, b) in with.bands.iter().zip(&without.bands) {
            assert!(a.kept <= b.kept);
        }
    }
}

/// The boundary decided by the margin, not round-off: standing upright with the arms hanging,
/// grip x − L5/S1 x is a few 1e-16 m and the moment a rounding of zero, and the posture is
/// neither in front nor extensor whatever their sign; a degree forward (the grip 1.3 cm in
/// front) it is both, a twentieth of a degree back it is neither.
#[test]
fn the_upright_arms_hanging_posture_is_decided_by_the_margin() {
    let b = body();
    let options = Options::default();
    let arms = |a: f64| Posture {
        theta5: a,
        theta6: a,
        theta7: a,
        ..Posture::UPRIGHT
    };
    let decide = |a: f64| {
        let p = arms(a);
        let e = evaluate_static(&b, &p, 100.0, &options).unwrap();
        let angles = resolve_posture(&b, &p, &options).unwrap();
        let c = posture_checks(
            &b,
            &e,
            &angles,
            p.theta8,
            ClearancePairs::LateralArms,
            LoadChoices {
                hold: Hold::Sides,
                load_rule: LoadRule::Adds,
            },
        );
        let lever = e.kinematics.grip.x - e.kinematics.joint(Joint::L5S1.index()).x;
        (c.load_in_front, c.extensor_moment, lever, e.l5s1.moment)
    };
    let (in_front, extensor, lever, moment) = decide(-90.0);
    assert!(
        lever.abs() < 1e-12 && moment.abs() < 1e-9,
        "{lever} {moment}"
    );
    assert!(!in_front && !extensor);
    let (in_front, extensor, lever, _) = decide(-89.0);
    assert!(lever > 0.01 && in_front && extensor, "{lever}");
    let (in_front, extensor, lever, _) = decide(-90.05);
    assert!(lever < 0.0 && !in_front && !extensor, "{lever}");
}
