//! The inverse probe against the analytic model, static and moving: the one place the sim's
//! tests call the model's mechanics, to prove the two sides share frame, sign and load
//! conventions (the full comparison belongs to the validation issue). The L5/S1 compression
//! and shear come from the sim's own erector rule on the probe's own torso orientation; here
//! they meet the model's, and each seeded compression fault in the model parts them.

mod common;

use common::*;
use sagittal_model::evaluation::evaluate;
use sagittal_model::{Fault, JointLoads, LinkMotion, Options, Vec2};
use sagittal_sim::{probe_body, ProbeKind, ProbeSettings};

/// Largest joint-load difference relative to the largest load of its kind (forces, moments).
fn relative_difference(a: &JointLoads, b: &JointLoads) -> (f64, f64) {
    let f_scale = b.force.iter().map(|f| f.norm()).fold(0.0, f64::max);
    let m_scale = b.moment.iter().map(|m| m.abs()).fold(0.0, f64::max);
    let df = (0..7)
        .map(|j| (a.force[j] - b.force[j]).norm())
        .fold(0.0, f64::max);
    let dm = (0..7)
        .map(|j| (a.moment[j] - b.moment[j]).abs())
        .fold(0.0, f64::max);
    (df / f_scale, dm / m_scale)
}

fn compare(motion: LinkMotion, load: f64) -> (f64, f64) {
    let body = male50();
    let model = evaluate(&body, &motion, load, &Options::default(), Vec2::zeros());
    let report = probe_body(
        ProbeKind::Inverse,
        &body,
        load,
        &[(0.0, motion)],
        &ProbeSettings::default_for(ProbeKind::Inverse),
    )
    .unwrap();
    assert!(report.health.is_ok(), "{}", report.health.describe());
    let sim = report.output.unwrap()[0].loads;
    let d = relative_difference(&sim, &model.loads);
    eprintln!("relative difference forces {:.2e} moments {:.2e}", d.0, d.1);
    d
}

// The inverse probe at dt = 1e-9 s carries rapier's dt·C term, |ω|·dt ≈ 1e-9 relative, and the
// round-off of two LU-based solves of a 21×21 system whose entries span ~1e-3…1e2 (condition
// ~1e6 → ~1e-10). 1e-8 leaves a factor of ten over both, and is a thousand times below any
// convention slip (a sign, a frame, a lever from the wrong end is a 1e-2…1 difference).
const EXACT: f64 = 1e-8;

#[test]
fn static_posture_matches_the_model() {
    let motion = LinkMotion::at_rest([0.0, 80.0, 100.0, 40.0, 40.0, -80.0, -40.0, -30.0]);
    let (df, dm) = compare(motion, 200.0);
    assert!(df < EXACT && dm < EXACT, "forces {df:e}, moments {dm:e}");
}

#[test]
fn moving_sample_matches_the_model() {
    let motion = cycloidal_motion(STOOP_FROM, STOOP_TO, 1.5, 0.01);
    // A quarter of the way: speeds and accelerations both large.
    let (_, m) = motion[37];
    let (df, dm) = compare(m, 150.0);
    assert!(df < EXACT && dm < EXACT, "forces {df:e}, moments {dm:e}");
}

/// The engine's compression and shear (the sim's own rule, the probe's own torso) against the
/// model's, relative to the compression; the same under each seeded compression fault.
fn compression_gaps(motion: LinkMotion, load: f64) -> Vec<(Option<Fault>, f64, f64)> {
    let body = male50();
    let report = probe_body(
        ProbeKind::Inverse,
        &body,
        load,
        &[(0.0, motion)],
        &ProbeSettings::default_for(ProbeKind::Inverse),
    )
    .unwrap();
    let sim = report.output.unwrap()[0].l5s1;
    [
        None,
        Some(Fault::ErectorLeverArmLong),
        Some(Fault::CompressionAlongPelvis),
        Some(Fault::CompressionShearSwapped),
    ]
    .into_iter()
    .map(|fault| {
        let options = Options {
            fault,
            ..Options::default()
        };
        let model = evaluate(&body, &motion, load, &options, Vec2::zeros()).l5s1;
        let scale = model.compression.abs();
        (
            fault,
            (sim.compression - model.compression).abs() / scale,
            (sim.shear - model.shear).abs() / scale,
        )
    })
    .collect()
}

/// The compression and shear agree to the joint loads' own agreement (EXACT: the rule adds a
/// division by 0.05 m and two dot products, a few ulps), and each compression fault moves
/// one of them by far more than that: the check bites on every one.
#[test]
fn compression_and_shear_from_the_engine_match_the_model_and_catch_its_faults() {
    let stooped = LinkMotion::at_rest([0.0, 80.0, 100.0, 60.0, 40.0, -80.0, -40.0, -30.0]);
    let moving = cycloidal_motion(STOOP_FROM, STOOP_TO, 1.5, 0.01)[37].1;
    for (motion, load) in [(stooped, 200.0), (moving, 150.0)] {
        // Resolving along the pelvis is the right rule where the pelvis and the torso are
        // parallel (the moving sample's split keeps them so); it must bite where they are not.
        let parallel = (motion.angle[3] - motion.angle[4]).abs() < 1e-12;
        for (fault, dc, ds) in compression_gaps(motion, load) {
            eprintln!("{fault:?}: compression {dc:.2e}, shear {ds:.2e}");
            match fault {
                None => assert!(dc < EXACT && ds < EXACT, "compression {dc:e}, shear {ds:e}"),
                Some(Fault::CompressionAlongPelvis) if parallel => {}
                Some(f) => assert!(dc.max(ds) > 1e-3, "{f:?} not caught: {dc:e}, {ds:e}"),
            }
        }
    }
}
