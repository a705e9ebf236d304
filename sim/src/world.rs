//! Building the chain in rapier: a fixed base and one dynamic rigid body per link, with the
//! link's mass properties set explicitly and a capsule collider that collides with nothing
//! (zero density, empty interaction groups), joined either as a multibody (reduced
//! coordinates) or by impulse joints (maximal coordinates). A multibody has a world of its
//! own; impulse-joint chains may share one (the constraint probe's shared worlds).

use crate::chain::Chain;
use rapier2d_f64::prelude::*;

/// How the links are joined in a multibody.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum MultibodyJointKind {
    /// Free 3-DOF joints (x, y, angle in the parent's frame): Q carries the reaction forces as
    /// well as the torques.
    Free,
    /// Revolute joints: one angle per joint, for forward dynamics.
    Revolute,
}

/// A rapier world holding the chain: the base, then the links in chain order.
pub(crate) struct ChainWorld {
    pub world: PhysicsWorld,
    pub base: RigidBodyHandle,
    pub links: Vec<RigidBodyHandle>,
}

/// An empty rapier world with gravity and the probes' solver settings: time step `dt`, one
/// substep (every reading belongs to one state at the start of the step), `iterations`
/// internal PGS iterations.
pub(crate) fn physics_world(dt: f64, iterations: usize) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, -sagittal_model::units::GRAVITY);
    let params = &mut world.integration_parameters;
    params.dt = dt;
    params.num_solver_iterations = 1;
    params.num_internal_pgs_iterations = iterations;
    world
}

/// Inserts the chain's fixed base at the origin and one rigid body per link, with its
/// collider and mass properties, into `world`: (base, links). The links start along +x; the
/// caller places them. Several chains may share a world: nothing collides, so they only share
/// its solver.
pub(crate) fn insert_chain(
    world: &mut PhysicsWorld,
    chain: &Chain,
) -> (RigidBodyHandle, Vec<RigidBodyHandle>) {
    let base = world.bodies.insert(RigidBodyBuilder::fixed().build());
    if let Some(shape) = chain.base {
        let c = ColliderBuilder::capsule_from_endpoints(
            Vector::new(shape.from[0], shape.from[1]),
            Vector::new(shape.to[0], shape.to[1]),
            shape.radius,
        )
        .density(0.0)
        .collision_groups(InteractionGroups::none())
        .build();
        world
            .colliders
            .insert_with_parent(c, base, &mut world.bodies);
    }
    let mut links = Vec::with_capacity(chain.len());
    for spec in &chain.links {
        let rb = RigidBodyBuilder::dynamic()
            // A body held still in a posture must still be solved every step.
            .can_sleep(false)
            .additional_mass_properties(spec.mass_properties())
            .build();
        let h = world.bodies.insert(rb);
        let c = ColliderBuilder::capsule_from_endpoints(
            Vector::ZERO,
            Vector::new(spec.length, 0.0),
            spec.radius,
        )
        .density(0.0)
        .collision_groups(InteractionGroups::none())
        .build();
        world.colliders.insert_with_parent(c, h, &mut world.bodies);
        // rapier folds the additional mass properties in only at the next step; the
        // multibody's first forward kinematics needs the centres of mass now.
        world.bodies[h].recompute_mass_properties_from_colliders(&world.colliders);
        links.push(h);
    }
    (base, links)
}

/// The parent body of link `i` (the base for link 0) and the joint anchor on it.
pub(crate) fn parent_of(
    chain: &Chain,
    base: RigidBodyHandle,
    links: &[RigidBodyHandle],
    i: usize,
) -> (RigidBodyHandle, Vector) {
    if i == 0 {
        (base, Vector::ZERO)
    } else {
        (links[i - 1], Vector::new(chain.links[i - 1].length, 0.0))
    }
}

impl ChainWorld {
    /// A world of its own holding the chain.
    fn new(chain: &Chain, dt: f64, iterations: usize) -> Self {
        let mut world = physics_world(dt, iterations);
        let (base, links) = insert_chain(&mut world, chain);
        ChainWorld { world, base, links }
    }

    /// The parent body of link `i` (the base for link 0) and the joint anchor on it.
    pub fn parent(&self, chain: &Chain, i: usize) -> (RigidBodyHandle, Vector) {
        parent_of(chain, self.base, &self.links, i)
    }

    /// The chain as one multibody rooted at the fixed base, joint damping zeroed (rapier puts
    /// 0.1 on every angular DOF by default, a torque the model does not have).
    pub fn multibody(
        chain: &Chain,
        kind: MultibodyJointKind,
        dt: f64,
        iterations: usize,
    ) -> (Self, Vec<MultibodyJointHandle>) {
        let mut cw = Self::new(chain, dt, iterations);
        let mut joints = Vec::with_capacity(chain.len());
        for i in 0..chain.len() {
            let (parent, anchor) = cw.parent(chain, i);
            let joint: GenericJoint = match kind {
                MultibodyJointKind::Free => GenericJointBuilder::new(JointAxesMask::empty())
                    .local_anchor1(anchor)
                    .local_anchor2(Vector::ZERO)
                    .build(),
                MultibodyJointKind::Revolute => RevoluteJointBuilder::new()
                    .local_anchor1(anchor)
                    .local_anchor2(Vector::ZERO)
                    .build()
                    .into(),
            };
            let h = cw
                .world
                .multibody_joints
                .insert(parent, cw.links[i], joint, true)
                .expect("a serial chain has no loop");
            joints.push(h);
        }
        let (mb, _) = cw
            .world
            .multibody_joints
            .get_mut(joints[0])
            .expect("inserted");
        mb.damping_mut().fill(0.0);
        (cw, joints)
    }
}

/// The multibody of a chain and its joints' positions in its generalized vectors.
pub(crate) struct MultibodyChain {
    pub cw: ChainWorld,
    pub joints: Vec<MultibodyJointHandle>,
    /// Each joint's first index in the generalized coordinates, and its DOF count.
    pub dofs: Vec<(usize, usize)>,
    /// Each joint's child link id inside the multibody, and its parent's.
    pub link_ids: Vec<(usize, usize)>,
    pub ndofs: usize,
}

impl MultibodyChain {
    pub fn new(chain: &Chain, kind: MultibodyJointKind, dt: f64, iterations: usize) -> Self {
        let (mut cw, joints) = ChainWorld::multibody(chain, kind, dt, iterations);
        let (mb, _) = cw
            .world
            .multibody_joints
            .get_mut(joints[0])
            .expect("inserted");
        // Settle the root type (a fixed base has no DOF) so the indices below are final.
        mb.forward_kinematics(&cw.world.bodies, true);
        let mb_ref = cw
            .world
            .multibody_joints
            .get(joints[0])
            .expect("inserted")
            .0;
        let mut dofs = Vec::new();
        let mut link_ids = Vec::new();
        for &h in &joints {
            let (_, id) = cw.world.multibody_joints.get(h).expect("inserted");
            let link = mb_ref.link(id).expect("link of its joint");
            dofs.push((link.assembly_id(), link.joint().ndofs()));
            link_ids.push((id, link.parent_id().expect("not the root")));
        }
        let ndofs = mb_ref.ndofs();
        MultibodyChain {
            cw,
            joints,
            dofs,
            link_ids,
            ndofs,
        }
    }

    pub fn multibody(&self) -> &Multibody {
        self.cw
            .world
            .multibody_joints
            .get(self.joints[0])
            .expect("inserted")
            .0
    }

    /// Sets every joint's angle and angular velocity (relative to its parent, rad and rad/s),
    /// translations and their velocities to zero, and places the rigid bodies by rapier's own
    /// forward kinematics.
    pub fn set_state(&mut self, relative_angle: &[f64], relative_omega: &[f64]) {
        let world = &mut self.cw.world;
        let (mb, _) = world
            .multibody_joints
            .get_mut(self.joints[0])
            .expect("inserted");
        let mut displacement = vec![0.0; self.ndofs];
        let mut velocity = vec![0.0; self.ndofs];
        for (j, &(start, n)) in self.dofs.iter().enumerate() {
            let coords = mb.link(self.link_ids[j].0).expect("link").joint().coords();
            // The angle is the last free DOF; a free joint's two translations come first.
            for d in 0..n - 1 {
                displacement[start + d] = -coords[d];
            }
            displacement[start + n - 1] = relative_angle[j] - coords[2];
            velocity[start + n - 1] = relative_omega[j];
        }
        mb.apply_displacements(&displacement);
        mb.generalized_velocity_mut().copy_from_slice(&velocity);
        mb.forward_kinematics(&world.bodies, false);
        mb.update_rigid_bodies(&mut world.bodies, true);
    }
}
