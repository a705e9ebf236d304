//! Impossible settings and motions are errors naming the field, never panics.

mod common;

use common::*;
use sagittal_model::LinkMotion;
use sagittal_sim::*;

fn field(e: SimError) -> String {
    match e {
        SimError::Invalid { field, .. } => field,
        SimError::Model(m) => m.field,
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
            let e = probe_body(kind, &body, 0.0, &motion, &ProbeSettings { dt, iterations })
                .unwrap_err();
            assert_eq!(field(e), expected);
        }
        let e = replay_body(
            &body,
            0.0,
            &motion,
            &[[0.0; 7]],
            &ProbeSettings { dt, iterations },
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
