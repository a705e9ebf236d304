//! The model against the rapier2d engine on generated bodies, postures, loads and motions
//! (`sagittal_validation::crosscheck::strategies`), through the comparison layer only.
//!
//! - inverse probe, static postures and motions: relative error ≤ 1e-6. The inverse probe at
//!   its default dt (1e-9 s) carries rapier's dt·C Coriolis term, O(dt·|ω|) relative, about
//!   1e-9 per rad/s (measured ≤ 1.5e-7 over 2002 random motions, `sagittal validate --cases
//!   20000`), and zero at rest, where only round-off is left (measured ≤ 1.9e-12 over 20010
//!   postures). 1e-6 leaves a factor 6 and is still 1e4 below the smallest seeded fault
//!   (1.3e-2, `sagittal validate --faults`).
//! - constraint probe at a fixed dt: its error is first order in dt plus the floor of its
//!   Gauss–Seidel solver. That floor is heavy-tailed over the generated postures: over 300
//!   static postures, at the sim's default 1000 iterations up to 1.2e-3 on Table 3's row 2
//!   alone, at 4000 iterations p99 2.6e-3 and max 1.2e-2, at 16000 iterations p99 6.5e-7 and
//!   max 1.3e-6 (4.3e-6 over the 305 of `validate --thorough`). So the cross-check runs 16000
//!   iterations, floor 1e-5. The
//!   tolerance at dt is derived from the measured first-order term itself: for E(dt) = C·dtᵖ,
//!   E(dt) / (E(2dt) − E(dt)) = 1 / (2ᵖ − 1), which is 1 at p = 1 and 1.5 at p ≈ 0.74; so
//!   E(dt) ≤ 1.5·(E(2dt) − E(dt)) + floor. A model error δ adds to E(dt) but cancels in the
//!   difference, so the check fails once δ exceeds about half the dt term plus the floor.
//! - the observed order of the constraint probe's discrepancy over dt = 4, 2, 1 ms: at least
//!   0.8 (measured 1.0 on most cases, up to 2.0 where second-order terms dominate the max over
//!   instants): a model that differed from the engine's dt → 0 limit would show an order
//!   near 0 as the discrepancy stalls at the model's error.
//!
//! Case counts keep the file well under a minute in `cargo test --release` on two cores (the
//! constraint probe at 16000 iterations costs about 4 ms per rapier step alone); `PROPTEST_CASES`
//! runs more of every property.

use proptest::prelude::*;
use sagittal_sim::{ProbeKind, ProbeSettings};
use sagittal_validation::crosscheck::compare::{compare_case, dt_sweep};
use sagittal_validation::crosscheck::metrics::{fitted_order, CaseSeries};
use sagittal_validation::crosscheck::strategies::{
    motion_cases_every, smooth_short_motions, static_cases, CaseSpec,
};

/// The inverse probe's tolerance, relative (see the file's doc).
const INVERSE_TOLERANCE: f64 = 1e-6;
/// Constraint-probe solver iterations for the cross-check.
const CONSTRAINT_ITERATIONS: usize = 16000;
/// The constraint probe's solver floor at 16000 iterations, relative: measured ≤ 4.3e-6
/// (`sagittal validate --thorough`, 305 postures).
const CONSTRAINT_FLOOR: f64 = 1e-5;
/// E(dt) ≤ this × (E(2dt) − E(dt)) + floor: an observed order of at least 0.74.
const FIRST_ORDER_FACTOR: f64 = 1.5;

fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn inverse() -> ProbeSettings {
    ProbeSettings::default_for(ProbeKind::Inverse)
}

fn series(case: &CaseSpec, kind: ProbeKind, settings: &ProbeSettings) -> CaseSeries {
    let c = compare_case(case, &case.options(), kind, settings).expect("valid inputs");
    assert!(
        c.probe.health.is_ok(),
        "{kind} probe failed: {}",
        c.probe.health.describe()
    );
    c.series.expect("loads")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(200)))]

    #[test]
    fn model_matches_the_inverse_probe_on_static_postures(case in static_cases()) {
        let s = series(&case, ProbeKind::Inverse, &inverse());
        let e = s.worst_relative_error(None);
        prop_assert!(e <= INVERSE_TOLERANCE, "relative error {e:e}: {}", case.to_json().args);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(16)))]

    #[test]
    fn model_matches_the_inverse_probe_along_motions(case in motion_cases_every(0.01)) {
        let s = series(&case, ProbeKind::Inverse, &inverse());
        let e = s.worst_relative_error(None);
        prop_assert!(e <= INVERSE_TOLERANCE, "relative error {e:e}: {}", case.to_json().args);
    }
}

/// The constraint probe's worst relative error at each dt of `4 ms / refinement`, every run
/// sampled at its own dt and compared at the 4 ms instants (see [`dt_sweep`]).
fn constraint_errors(case: &CaseSpec, refinements: &[usize]) -> Vec<f64> {
    dt_sweep(
        case,
        &case.options(),
        ProbeKind::Constraint,
        0.004,
        refinements,
        CONSTRAINT_ITERATIONS,
        None,
    )
    .expect("valid inputs")
    .into_iter()
    .map(|(dt, s)| match s {
        Ok(s) => s.worst_relative_error(None),
        Err(h) => panic!("constraint probe failed at dt {dt}: {}", h.describe()),
    })
    .collect()
}

fn check_constraint_at_fixed_dt(case: &CaseSpec) -> Result<(), TestCaseError> {
    // dt = 1 ms and 2 ms.
    let e = constraint_errors(case, &[4, 2]);
    let (fine, coarse) = (e[0], e[1]);
    let first_order_term = (coarse - fine).max(0.0);
    let tolerance = FIRST_ORDER_FACTOR * first_order_term + CONSTRAINT_FLOOR;
    prop_assert!(
        fine <= tolerance,
        "E(dt) {fine:e} over {tolerance:e} (E(2dt) {coarse:e}): {}",
        case.to_json().args
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(12)))]

    #[test]
    fn model_matches_the_constraint_probe_on_static_postures(case in static_cases()) {
        check_constraint_at_fixed_dt(&case)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(2)))]

    // Motions with continuous link rates (see `smooth_short_motions`): both tests bound the
    // discrepancy by its first-order term in dt, which a jump in a rate does not have.
    #[test]
    fn model_matches_the_constraint_probe_along_motions(case in smooth_short_motions()) {
        check_constraint_at_fixed_dt(&case)?;
    }

    #[test]
    fn the_constraint_discrepancy_is_first_order_in_dt(case in smooth_short_motions()) {
        let dts = [4e-3, 2e-3, 1e-3];
        let errors = constraint_errors(&case, &[1, 2, 4]);
        let p = fitted_order(&dts, &errors).expect("positive errors");
        prop_assert!(p >= 0.8, "order {p} from {errors:?}: {}", case.to_json().args);
    }
}

/// The suite's constraint runs in shared rapier worlds (`compare::constraint_outcomes`) give
/// each motion the engine values of its run alone, bit for bit: so batching, which halves
/// `validate --thorough`'s constraint-motion time, changes no figure. The suite's own random
/// motions, enough of them to share one world; at dt = 4 ms and 200 iterations to keep the
/// test short (few enough that the loads are far from converged, so another order of solving
/// would move their bits, `sim/tests/batch.rs`).
#[test]
fn shared_worlds_give_every_motion_its_engine_values_alone() {
    use sagittal_validation::crosscheck::compare::{constraint_outcomes, probe_values, sweep_runs};
    use sagittal_validation::crosscheck::strategies::{sample, short_motions};
    let motions = sample(short_motions(), sagittal_sim::constraint::SIMD_BATCH + 1, 7);
    let runs: Vec<_> = motions
        .iter()
        .flat_map(|m| sweep_runs(m, 0.004, &[1], 200))
        .collect();
    // Every duration a whole number of 4 ms steps, so every run asks for exactly 4 ms.
    assert!(runs.iter().all(|r| r.settings.dt == 0.004));
    // And so they share one world.
    let times: Vec<Vec<f64>> = runs
        .iter()
        .map(|r| {
            let body = r.spec.body().unwrap();
            r.spec.states(&body).unwrap().iter().map(|s| s.0).collect()
        })
        .collect();
    let plan: Vec<(&[f64], ProbeSettings)> = times
        .iter()
        .zip(&runs)
        .map(|(t, r)| (t.as_slice(), r.settings))
        .collect();
    let worlds = sagittal_sim::constraint::plan_batches(&plan, 2);
    assert_eq!(worlds, vec![(0..runs.len()).collect::<Vec<_>>()]);
    let shared = constraint_outcomes(&runs, &|_, _| ()).unwrap();
    for (run, together) in runs.iter().zip(&shared) {
        let body = run.spec.body().unwrap();
        let states = run.spec.states(&body).unwrap();
        let trajectory = run.spec.trajectory(&body).unwrap();
        let alone = probe_values(
            ProbeKind::Constraint,
            &body,
            &states,
            trajectory.as_deref(),
            run.spec.load,
            &run.settings,
        )
        .unwrap();
        assert_eq!(alone.health, together.health, "{}", run.spec.to_json().args);
        let bits = |v: &Option<Vec<_>>| -> Option<Vec<u64>> {
            v.as_ref().map(
                |rows: &Vec<[f64; sagittal_validation::crosscheck::metrics::CHANNELS]>| {
                    rows.iter().flatten().map(|x| x.to_bits()).collect()
                },
            )
        };
        let same_bits = bits(&alone.values) == bits(&together.values);
        assert!(same_bits, "{}", run.spec.to_json().args);
    }
}
