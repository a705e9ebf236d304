//! Impossible settings and motions are errors naming the field, never panics.

mod common;

use common::*;
use sagittal_model::LinkMotion;
use sagittal_sim::*;

fn field(e: SimError) -> String {
    match e {
        SimError::Invalid { field, .. } => field,
        SimError::Model(m) => m.field.to_string(),
    }
}

#[test]
fn bad_settings_are_named() {
    let body = male50();
    let motion = [(
        0.0,
        LinkMotion::at_rest([0.0, 90.0, 90.0, 90.0, 90.0, -90.0, -90.0, -90.0]),
    )];
    for (dt, iterations, expected) in [
        (0.0, 1, "dt"),
        (-1e-3, 1, "dt"),
        (f64::NAN, 1, "dt"),
        (1e-3, 0, "iterations"),
    ] {
        for kind in [ProbeKind::Inverse, ProbeKind::Constraint] {
            let e = probe_body(
                kind,
                &body,
                0.0,
                &motion,
                &ProbeSettings::fixed(dt, iterations),
            )
            .unwrap_err();
            assert_eq!(field(e), expected);
        }
        let e = replay_body(
            &body,
            0.0,
            &motion,
            &[[0.0; 7]],
            &ProbeSettings::fixed(dt, iterations),
        )
        .unwrap_err();
        assert_eq!(field(e), expected);
    }
    assert_eq!(field("quantum".parse::<ProbeKind>().unwrap_err()), "probe");
    let ok = ProbeSettings::default_for(ProbeKind::Inverse);
    assert_eq!(
        field(probe_body(ProbeKind::Inverse, &body, -5.0, &motion, &ok).unwrap_err()),
        "load"
    );
    assert_eq!(
        field(probe_body(ProbeKind::Inverse, &body, 0.0, &[], &ok).unwrap_err()),
        "motion"
    );
    let backwards = [motion[0], (-1.0, motion[0].1)];
    assert_eq!(
        field(probe_body(ProbeKind::Inverse, &body, 0.0, &backwards, &ok).unwrap_err()),
        "motion[1].t"
    );
    let mut nan = motion[0];
    nan.1.omega[3] = f64::NAN;
    assert_eq!(
        field(probe_body(ProbeKind::Inverse, &body, 0.0, &[nan], &ok).unwrap_err()),
        "motion[0].omega[2]"
    );
}

#[test]
fn a_trajectory_that_is_not_the_samples_own_is_refused_and_a_failing_torque_source_reported() {
    let body = male50();
    let motion = cycloidal_motion(STOOP_FROM, STOOP_TO, 1.0, 0.5);
    let settings = ProbeSettings::fixed(1e-2, 10);
    // The samples are the report's instants and the trajectory fills the gaps: a trajectory
    // 1° off at the first sample describes another motion.
    let other = |t| {
        let mut m = cycloidal_state(STOOP_FROM, STOOP_TO, 1.0, t);
        m.angle[4] += 1f64.to_radians();
        m
    };
    let e = probe_body_along(
        ProbeKind::Constraint,
        &body,
        0.0,
        &motion,
        Some(&other),
        &settings,
    )
    .unwrap_err();
    assert_eq!(field(e), "motion source at t = 0 s (sample 0)");

    // A torque source that fails between samples: the replay says where, with no output.
    let torques = |t: f64| if t < 0.25 { [0.0; 7] } else { [f64::NAN; 7] };
    let r = replay_body_along(&body, 0.0, &motion, &torques, &settings).unwrap();
    assert!(
        matches!(r.health, Health::NonFinite { t, .. } if (0.25..0.26).contains(&t)),
        "{:?}",
        r.health
    );
    assert!(r.output.is_none());
}

/// Feedback gains that are zero, negative, non-finite or absurd are named, not run.
#[test]
fn bad_feedback_gains_are_named() {
    use sagittal_sim::replay::Feedback;
    for (w, z, field) in [
        (0.0, 1.0, "natural frequency"),
        (-5.0, 1.0, "natural frequency"),
        (f64::NAN, 1.0, "natural frequency"),
        (1e6, 1.0, "natural frequency"),
        (20.0, -1.0, "damping ratio"),
        (20.0, f64::INFINITY, "damping ratio"),
    ] {
        let e = Feedback {
            natural_frequency: w,
            damping_ratio: z,
        }
        .validate()
        .unwrap_err();
        assert!(e.to_string().contains(field), "{e}");
    }
    assert!(Feedback::DEFAULT.validate().is_ok());
}
