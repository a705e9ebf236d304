//! Facts about rapier 0.36 that the constraint probe's settings rest on, measured on a bare
//! chain of impulse joints like the probe's (free bodies, revolute joints with a rigid
//! position motor, one substep, a fixed count of Gauss–Seidel iterations). Each test states
//! the fact as something that could be false, so that a rapier release that changes it fails
//! here and says which setting to revisit.

use rapier2d_f64::prelude::*;

const DT: f64 = 1e-3;
const STEPS: usize = 20;

/// The base joint's motor moment, N·m, after `STEPS` steps of a four-link chain held still
/// (motor targets zero, gravity on) at `iterations` per step, with or without rapier's joint
/// warm start. Masses alternate heavy and light, as a body's torso, arm and load do, which is
/// what makes the chain slow to converge.
fn base_moment(iterations: usize, warm_start: bool) -> f64 {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, -9.81);
    let p = &mut world.integration_parameters;
    p.dt = DT;
    p.num_solver_iterations = 1;
    p.num_internal_pgs_iterations = iterations;
    p.warmstart_joints = warm_start;
    let base = world.bodies.insert(RigidBodyBuilder::fixed().build());
    let mut parent = base;
    let mut first = None;
    for (i, mass) in [1.0, 30.0, 0.5, 20.0].into_iter().enumerate() {
        let body = RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(
                Vector::new(0.25, 0.0),
                mass,
                0.02 * mass,
            ))
            .translation(Vector::new(0.5 * i as f64, 0.0))
            .build();
        let child = world.bodies.insert(body);
        let anchor = if i == 0 {
            Vector::ZERO
        } else {
            Vector::new(0.5, 0.0)
        };
        let joint = RevoluteJointBuilder::new()
            .local_anchor1(anchor)
            .local_anchor2(Vector::ZERO)
            .motor_position(0.0, 1e13, 0.0)
            .build();
        let handle = world.impulse_joints.insert(parent, child, joint, true);
        first.get_or_insert(handle);
        parent = child;
    }
    for _ in 0..STEPS {
        world.step();
    }
    let joint = world.impulse_joints.get(first.unwrap()).unwrap();
    joint.data.motors[JointAxis::AngX as usize].impulse / DT
}

/// Joint warm start does not help the probe: with `warmstart_joints` on, 20 steps of a chain
/// held still at 100 iterations give the same loads as with it off (to 1e-12 relative; the
/// difference is round-off), although at 100 iterations they are still tens of percent off
/// the converged ones. Why the constraint probe does not use it to cut its iteration count
/// (BENCHMARKS.md, issue 12's measurements): the seeds reach the solver, but what carries
/// the solve from one step to the next is the bodies' state, not the impulses.
#[test]
fn rapier_joint_warm_start_leaves_the_loads_as_they_are() {
    let converged = base_moment(20_000, false);
    let cold = base_moment(100, false);
    let warm = base_moment(100, true);
    // Still far from converged at 100 iterations: there is something for a warm start to do.
    assert!(
        ((cold - converged) / converged).abs() > 0.1,
        "cold {cold}, converged {converged}"
    );
    // And it does not do it: warm and cold agree to round-off (1e-12: 20 steps of 100
    // sweeps each over 12 rows, in f64).
    assert!(
        ((warm - cold) / converged).abs() < 1e-12,
        "warm {warm}, cold {cold}"
    );
    // The static sum: the converged motor moment holds the chain's weight about the base,
    // Σ m·g·x_com (x_com = 0.5·i + 0.25 m), to the solver's floor.
    let weight_moment: f64 = [1.0, 30.0, 0.5, 20.0]
        .iter()
        .enumerate()
        .map(|(i, m)| m * 9.81 * (0.5 * i as f64 + 0.25))
        .sum();
    assert!(
        ((converged.abs() - weight_moment) / weight_moment).abs() < 1e-6,
        "converged {converged}, Σ m g x {weight_moment}"
    );
}
