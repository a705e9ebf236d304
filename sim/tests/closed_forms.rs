//! The probes on chains whose mechanics is known in closed form: a single and a double
//! pendulum, and the body's chain hanging still.

mod common;

use common::*;
use sagittal_model::units::GRAVITY;
use sagittal_sim::*;
use std::f64::consts::FRAC_PI_2;

fn link(length: f64, mass: f64, com: f64, inertia: f64) -> LinkSpec {
    LinkSpec {
        length,
        mass,
        com,
        inertia,
        radius: 0.02,
    }
}

fn sample(t: f64, a: &[(f64, f64, f64)]) -> ChainSample {
    ChainSample {
        t,
        angle: a.iter().map(|x| x.0).collect(),
        omega: a.iter().map(|x| x.1).collect(),
        alpha: a.iter().map(|x| x.2).collect(),
    }
}

/// See `conventions.rs`: rapier's dt·C term at dt = 1e-9 s and LU round-off are both ~1e-10.
const EXACT: f64 = 1e-8;

#[test]
fn single_pendulum_inverse_matches_the_closed_form() {
    let (l, m, c, i) = (0.8, 3.0, 0.35, 0.12);
    let chain = Chain::new(vec![link(l, m, c, i)], None).unwrap();
    let motion: Vec<ChainSample> = (0..=20)
        .map(|k| {
            let t = k as f64 * 0.05;
            sample(t, &[cycloid(-1.2, 2.0, 1.0, t)])
        })
        .collect();
    let report = inverse::probe(
        &chain,
        &motion,
        &ProbeSettings::default_for(ProbeKind::Inverse),
    )
    .unwrap();
    for (s, loads) in motion.iter().zip(report.output.unwrap()) {
        let (th, w, al) = (s.angle[0], s.omega[0], s.alpha[0]);
        let u = nalgebra::Vector2::new(th.cos(), th.sin());
        let n = nalgebra::Vector2::new(-th.sin(), th.cos());
        // τ = I_pivot·α + m·g·c·cos θ; F = m·(a_c − g).
        let torque = (i + m * c * c) * al + m * GRAVITY * c * th.cos();
        let force = m * (c * (al * n - w * w * u)) + nalgebra::Vector2::new(0.0, m * GRAVITY);
        let j = loads.joints[0];
        assert!((j.moment - torque).abs() < EXACT * torque.abs().max(m * GRAVITY * c));
        assert!((j.force - force).norm() < EXACT * force.norm());
    }
}

/// Joint moments of a double pendulum from Lagrange's equations in absolute angles: the
/// generalized forces are Q₁ = τ₁ − τ₂ and Q₂ = τ₂.
fn double_pendulum_torques(p: [(f64, f64, f64, f64); 2], s: &ChainSample) -> [f64; 2] {
    let [(l1, m1, c1, i1), (_, m2, c2, i2)] = p;
    let (t1, t2) = (s.angle[0], s.angle[1]);
    let (w1, w2) = (s.omega[0], s.omega[1]);
    let (a1, a2) = (s.alpha[0], s.alpha[1]);
    let d = t2 - t1;
    let k = m2 * l1 * c2;
    let q2 = (i2 + m2 * c2 * c2) * a2
        + k * (d.cos() * a1 + d.sin() * w1 * w1)
        + m2 * GRAVITY * c2 * t2.cos();
    let q1 = (i1 + m1 * c1 * c1 + m2 * l1 * l1) * a1
        + k * (d.cos() * a2 - d.sin() * w2 * w2)
        + (m1 * c1 + m2 * l1) * GRAVITY * t1.cos();
    [q1 + q2, q2]
}

#[test]
fn double_pendulum_inverse_and_constraint_match_the_closed_form() {
    let p = [(0.9, 4.0, 0.4, 0.3), (0.7, 2.5, 0.3, 0.1)];
    let chain = Chain::new(
        p.iter().map(|&(l, m, c, i)| link(l, m, c, i)).collect(),
        None,
    )
    .unwrap();
    let step = 0.01;
    let motion: Vec<ChainSample> = (0..=100)
        .map(|k| {
            let t = k as f64 * step;
            sample(t, &[cycloid(-0.5, 1.5, 1.0, t), cycloid(-1.5, 2.5, 1.0, t)])
        })
        .collect();
    let inverse = inverse::probe(
        &chain,
        &motion,
        &ProbeSettings::default_for(ProbeKind::Inverse),
    )
    .unwrap()
    .output
    .unwrap();
    let dt = 1e-3;
    let constraint = constraint::probe(&chain, &motion, &ProbeSettings::fixed(dt, 1000)).unwrap();
    assert!(
        constraint.health.is_ok(),
        "{}",
        constraint.health.describe()
    );
    let constraint = constraint.output.unwrap().loads;
    let scale = motion
        .iter()
        .flat_map(|s| double_pendulum_torques(p, s))
        .fold(0.0, |a: f64, b| a.max(b.abs()));
    // The constraint probe's velocity terms lag by about dt/2, a relative error of order
    // |ω|·dt: peak |ω| here is 2·2.5 rad/s, so 5e-3 at dt = 1 ms.
    let first_order = 2.0 * 2.5 * dt;
    for (k, s) in motion.iter().enumerate() {
        let exact = double_pendulum_torques(p, s);
        for (j, &exact) in exact.iter().enumerate() {
            let e = (inverse[k].joints[j].moment - exact).abs() / scale;
            assert!(e < EXACT, "inverse joint {j} at {} s: {e:e}", s.t);
            let e = (constraint.loads_moment(k, j) - exact).abs() / scale;
            assert!(e < first_order, "constraint joint {j} at {} s: {e:e}", s.t);
        }
    }
}

trait Moment {
    fn loads_moment(&self, k: usize, j: usize) -> f64;
}
impl Moment for Vec<InstantLoads> {
    fn loads_moment(&self, k: usize, j: usize) -> f64 {
        self[k].joints[j].moment
    }
}

#[test]
fn single_pendulum_replay_swings_at_the_small_amplitude_frequency() {
    let (l, m, c, i) = (0.8, 3.0, 0.35, 0.12);
    let chain = Chain::new(vec![link(l, m, c, i)], None).unwrap();
    let amplitude = 0.01;
    let omega = (m * GRAVITY * c / (i + m * c * c)).sqrt();
    // Two seconds, about one and a half periods, sampled every 10 ms.
    let motion: Vec<ChainSample> = (0..=200)
        .map(|k| {
            let t = k as f64 * 0.01;
            let (s, co) = (omega * t).sin_cos();
            sample(
                t,
                &[(
                    -FRAC_PI_2 + amplitude * co,
                    -amplitude * omega * s,
                    -amplitude * omega * omega * co,
                )],
            )
        })
        .collect();
    let torques = vec![vec![0.0]; motion.len()];
    let dt = 1e-5;
    let report = replay::probe(&chain, &motion, &torques, &ProbeSettings::fixed(dt, 1)).unwrap();
    let deviation = report.output.unwrap().max_angle_deviation();
    // The closed form neglects the amplitude's frequency shift, A²/16 relative: a phase error
    // of A³·Ω·t/16 ≈ 3.4e-7 rad after 2 s; symplectic Euler lags by about A·Ω·dt/2 ≈ 2e-7.
    // A tolerance of 2e-6 rad covers both with room and is 1/5000 of the swing.
    assert!(deviation < 2e-6, "deviation {deviation:e} rad");
}

#[test]
fn hanging_chain_carries_the_weight_below_each_joint() {
    let body = male50();
    let load = 100.0;
    let posture =
        sagittal_model::LinkMotion::at_rest([0.0, -90.0, -90.0, -90.0, -90.0, -90.0, -90.0, -90.0]);
    let motion = [(0.0, posture), (0.01, posture)];
    // The weight below joint j: the segments distal of it and the load.
    let below = |j: usize| -> f64 {
        body.segments[j + 1..].iter().map(|s| s.mass).sum::<f64>() * GRAVITY + load
    };
    let scale = below(0);
    for (kind, settings, tolerance) in [
        (
            ProbeKind::Inverse,
            ProbeSettings::default_for(ProbeKind::Inverse),
            EXACT,
        ),
        // At rest no velocity term lags: the constraint probe is left with the motor's
        // softening cfm = 1/(dt²·k) = 1e-7 at dt = 1 ms and the PGS residual; 1e-6 of the
        // total weight bounds both.
        (
            ProbeKind::Constraint,
            ProbeSettings::default_for(ProbeKind::Constraint),
            1e-6,
        ),
    ] {
        let report = probe_body(kind, &body, load, &motion, &settings).unwrap();
        assert!(
            report.health.is_ok(),
            "{kind}: {}",
            report.health.describe()
        );
        for instant in report.output.unwrap() {
            for j in 0..7 {
                let f = instant.loads.force[j];
                let m = instant.loads.moment[j];
                assert!(f.x.abs() < tolerance * scale, "{kind} joint {j} Fx {}", f.x);
                assert!(
                    (f.y - below(j)).abs() < tolerance * scale,
                    "{kind} joint {j} Fy {} vs {}",
                    f.y,
                    below(j)
                );
                assert!(m.abs() < tolerance * scale * 1.0, "{kind} joint {j} M {m}");
            }
        }
    }
    // Unpowered, the hanging chain stays where it is.
    let report = replay_body(
        &body,
        load,
        &motion,
        &[[0.0; 7]; 2],
        &ProbeSettings::default_for(ProbeKind::Replay),
    )
    .unwrap();
    assert!(report.output.unwrap().max_angle_deviation() < 1e-12);
}
