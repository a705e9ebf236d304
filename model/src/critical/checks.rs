//! The filters of docs/model.md's "Critical postures", one posture at a time and written for
//! plainness, not speed: the static report prints them for any posture (`posture_checks` in
//! `sagittal static --json`), and the tests compare the fast sweep against them. The point
//! rules the sweeps apply in their inner loops ([`grip_in_front`], [`point_above_floor`],
//! [`within_foot`], [`held_in_front`], [`load_adds_compression`], [`extensor_at_load`]) are
//! here too, so that every sweep and these checks test the very same expression.
//!
//! Every boundary is decided with a stated margin, [`BOUNDARY_MARGIN`] (1 mm), never by
//! round-off: standing upright with the arms hanging, the grip is exactly over L5/S1 and
//! the L5/S1 moment exactly zero in real arithmetic, and computed they come out as a few
//! 1e-16 of either sign. A rule that asks for something *strictly* beyond a boundary (the grip
//! in front of L5/S1, an extensor moment, a compression that grows with the load) asks for it
//! by at least the margin; a rule whose boundary belongs to it (the floor, the heel and the
//! toe, the 25 cm line) counts a point within the margin of the boundary as on it.

use crate::body::Body;
use crate::compression::MUSCLE_FORCE_PER_MOMENT;
use crate::critical::clearance::{capsules_intersect, ClearancePairs, CAPSULE_RADIUS_FRACTION};
use crate::evaluation::Evaluation;
use crate::kinematics::Kinematics;
use crate::links::{Joint, Link, JOINT_COUNT, LINK_COUNT};
use crate::posture::range_of_motion_violation;
use crate::units::GRAVITY;

/// The margin every boundary check is decided with, m: a millimetre, far above the rounding
/// of a position (≈ 1e-16 m) and far below any difference between postures that matters.
pub const BOUNDARY_MARGIN: f64 = 0.001;

/// The smallest horizontal distance of the grip ahead of the ankle for a load held in front
/// with both hands, m: the revised NIOSH lifting equation's (Waters et al. 1993; NIOSH 94-110,
/// §1.3.1: nearer than 25 cm a load held in both hands meets the shins or the abdomen).
pub const FRONT_HOLD_DISTANCE: f64 = 0.25;

/// The margin of the load rule, N of compression per N of load: the rate one
/// [`BOUNDARY_MARGIN`] of lever adds through the erector spinae (1 mm / 5 cm = 0.02).
pub const COMPRESSION_SLOPE_MARGIN: f64 = BOUNDARY_MARGIN * MUSCLE_FORCE_PER_MOMENT;

/// How much compression a newton of load must add for the posture to be a lift
/// (docs/model.md, "Critical postures", "a load the disc must carry"; **choice** `load-rule`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum LoadRule {
    /// docs/model.md's rule: holding more load raises the compression, dC/dW > 0 (decided
    /// with the margin: at least [`COMPRESSION_SLOPE_MARGIN`]).
    #[default]
    Adds,
    /// The disc carries the load: each newton held adds at least a newton of compression,
    /// dC/dW ≥ 1 (plus the margin). Just past the edge of `adds`' blind spot the rate is
    /// small and positive and the compression rule's safe load huge (100–220 kN at a
    /// floor–knuckle band held beside the legs): the load is then carried as shear and as
    /// tension along the torso, which the compression rule does not see. Under this rule a
    /// posture is kept only if no part of the load's weight escapes the compression.
    Carries,
}

impl LoadRule {
    /// Every load rule, in the order `--load-rule` lists them.
    pub const ALL: [LoadRule; 2] = [LoadRule::Adds, LoadRule::Carries];

    /// The rule as `--load-rule` names it.
    pub const fn name(self) -> &'static str {
        match self {
            LoadRule::Adds => "adds",
            LoadRule::Carries => "carries",
        }
    }

    /// The rule a way of holding the load takes when none is asked for: `adds` held in front,
    /// where the 25 cm rule keeps the grip away from the blind spot; `carries` held beside
    /// the legs, where nothing else does and `adds` names the blind spot's edge (safe loads of
    /// 100–220 kN) as the most favourable posture of every floor-level band (docs/model.md,
    /// "Critical postures", rule 6).
    pub const fn default_for(hold: Hold) -> LoadRule {
        match hold {
            Hold::Front => LoadRule::Adds,
            Hold::Sides => LoadRule::Carries,
        }
    }

    /// The least dC/dW a kept posture has, N per N.
    pub const fn least_slope(self) -> f64 {
        match self {
            LoadRule::Adds => COMPRESSION_SLOPE_MARGIN,
            LoadRule::Carries => 1.0 + COMPRESSION_SLOPE_MARGIN,
        }
    }
}

/// How the load is held (docs/model.md, "Critical postures"; **choice** `--hold`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Hold {
    /// In front, with both hands: the grip at least [`FRONT_HOLD_DISTANCE`] ahead of the ankle.
    #[default]
    Front,
    /// Beside the legs (handles, a trap bar): no rule on the grip's distance from the ankle.
    Sides,
}

impl LoadChoices {
    /// The load held this way under its default load rule ([`LoadRule::default_for`]).
    pub const fn held(hold: Hold) -> LoadChoices {
        LoadChoices {
            hold,
            load_rule: LoadRule::default_for(hold),
        }
    }
}

impl Hold {
    /// Both ways of holding the load, in the order `--hold` lists them.
    pub const ALL: [Hold; 2] = [Hold::Front, Hold::Sides];

    /// The way as `--hold` names it.
    pub const fn name(self) -> &'static str {
        match self {
            Hold::Front => "front",
            Hold::Sides => "sides",
        }
    }
}

/// Which rules a posture must pass to be kept. The load rules are docs/model.md's of
/// 2026-12-22; without them the search is the earlier one, which reported postures whose
/// compression falls as the load grows (an "unlimited" safe load) and postures with a flexor
/// moment as the most favourable — kept so that a test can show what the rules change.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum LiftRules {
    /// Every rule: the geometric ones and the load rules (the load adds compression, the
    /// moment at the load is extensor, the grip held as [`Hold`] says).
    #[default]
    Full,
    /// The geometric rules only: ranges of motion, balance, clearance, floor, the grip in
    /// front of L5/S1.
    GeometryOnly,
}

/// Which of the posture rules a posture passes (grip height within a range belongs to the
/// range, not the posture).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PostureChecks {
    /// Every joint angle within its range of motion.
    pub within_rom: bool,
    /// The whole body's centre of mass with the load lies over the foot, heel to toe.
    pub balanced: bool,
    /// No two tested link capsules overlap.
    pub links_clear: bool,
    /// No point of any link below the floor: every link's two ends (the links are straight),
    /// the hand's distal end included.
    pub above_floor: bool,
    /// A lift: the grip forward of L5/S1, so that the load hangs in front of the trunk.
    pub load_in_front: bool,
    /// Holding more load raises the compression (dC/dW > 0 at the load).
    pub load_adds_compression: bool,
    /// The L5/S1 moment at the load is extensor: the erector spinae carry it, as the
    /// compression rule assumes.
    pub extensor_moment: bool,
    /// The grip at least 25 cm ahead of the ankle under `--hold front` (always true under
    /// `--hold sides`).
    pub held_in_front: bool,
}

impl PostureChecks {
    /// The checks' names, as the JSON and the notes give them, in the order of [`Self::each`].
    pub const NAMES: [&'static str; 8] = [
        "within_rom",
        "balanced",
        "links_clear",
        "above_floor",
        "load_in_front",
        "load_adds_compression",
        "extensor_moment",
        "held_in_front",
    ];

    /// True when the posture passes every check.
    pub fn all(&self) -> bool {
        self.each().iter().all(|&ok| ok)
    }

    /// Each check's result in the order of [`Self::NAMES`].
    pub fn each(&self) -> [bool; 8] {
        [
            self.within_rom,
            self.balanced,
            self.links_clear,
            self.above_floor,
            self.load_in_front,
            self.load_adds_compression,
            self.extensor_moment,
            self.held_in_front,
        ]
    }

    /// What each failing check means, in words for a printout, in the order of
    /// [`Self::NAMES`].
    pub fn failures(&self) -> Vec<&'static str> {
        const SAID: [&str; 8] = [
            "outside a range of motion",
            "not balanced (the centre of mass with the load is not over the foot)",
            "links overlapping",
            "below the floor (a point of a link under the floor)",
            "load not in front of L5/S1 (the grip is not at least 1 mm forward of L5/S1: not a lift)",
            "the load does not add compression as the load rule asks (dC/dW ≤ 0 under --load-rule \
             adds, below 1 under carries: the load pulls the torso along its axis or is carried \
             as shear, which the compression rule does not see: not a lift)",
            "the L5/S1 moment at the load is not extensor (the erector spinae do not carry it: \
             the compression rule does not describe it)",
            "the grip is nearer than 25 cm ahead of the ankle (--hold front: a load held in front \
             with both hands; --hold sides for one carried beside the legs)",
        ];
        self.each()
            .iter()
            .zip(SAID)
            .filter(|(ok, _)| !**ok)
            .map(|(_, said)| said)
            .collect()
    }
}

/// The lift rule: the grip at least [`BOUNDARY_MARGIN`] forward of L5/S1.
#[inline(always)]
pub fn grip_in_front(grip_x: f64, l5s1_x: f64) -> bool {
    grip_x - l5s1_x >= BOUNDARY_MARGIN
}

/// A point at or above the floor (the foot's line, y = `floor`), within the margin.
#[inline(always)]
pub fn point_above_floor(y: f64, floor: f64) -> bool {
    y >= floor - BOUNDARY_MARGIN
}

/// A centre of mass at `x` over the foot from `heel` to `toe` (x of each), within the margin.
#[inline(always)]
pub fn within_foot(x: f64, heel: f64, toe: f64) -> bool {
    x >= heel - BOUNDARY_MARGIN && x <= toe + BOUNDARY_MARGIN
}

/// The hold rule: under [`Hold::Front`] the grip (its x ahead of the ankle, m) at least
/// [`FRONT_HOLD_DISTANCE`] ahead, within the margin; under [`Hold::Sides`] always.
#[inline(always)]
pub fn held_in_front(grip_x: f64, hold: Hold) -> bool {
    match hold {
        Hold::Front => grip_x >= FRONT_HOLD_DISTANCE - BOUNDARY_MARGIN,
        Hold::Sides => true,
    }
}

/// The rate dC/dW at the load, N per N, from the L5/S1 moment at the load, the moment per
/// newton of load and the force per newton along the torso: C = max(M, 0)/d + F·u, so the
/// muscle's share counts where the moment is extensor.
#[inline(always)]
pub fn compression_slope(moment: f64, moment_per_n: f64, along_per_n: f64) -> f64 {
    if moment > 0.0 {
        moment_per_n * MUSCLE_FORCE_PER_MOMENT + along_per_n
    } else {
        along_per_n
    }
}

/// The load rule: holding more load raises the compression, at `slope` N per N, by at least
/// what `rule` asks ([`LoadRule::least_slope`]).
#[inline(always)]
pub fn load_adds_compression(slope: f64, rule: LoadRule) -> bool {
    slope >= rule.least_slope()
}

/// The erector rule: the L5/S1 moment at the load, N·m, extensor by at least the moment of
/// `force` (N, the magnitude of the L5/S1 joint force) at one margin of lever.
#[inline(always)]
pub fn extensor_at_load(moment: f64, force: f64) -> bool {
    moment >= BOUNDARY_MARGIN * force
}

/// The x of the whole body's centre of mass with `load` newtons held at the grip, m.
pub fn centre_of_mass_x(body: &Body, kinematics: &Kinematics, load: f64) -> f64 {
    let load_mass = load / GRAVITY;
    let mut moment = load_mass * kinematics.grip.x;
    let mut mass = load_mass;
    for i in 0..LINK_COUNT {
        moment += body.segments[i].mass * kinematics.com[i].x;
        mass += body.segments[i].mass;
    }
    moment / mass
}

/// Balanced: the centre of mass over the foot, heel ≤ x ≤ toe (both ends included, within
/// the margin).
pub fn is_balanced(body: &Body, kinematics: &Kinematics, load: f64) -> bool {
    let x = centre_of_mass_x(body, kinematics, load);
    let foot = Link::Foot.index();
    within_foot(x, kinematics.proximal[foot].x, kinematics.toe.x)
}

/// Above the floor: every point of every link at or above the floor (the foot's line). The
/// links are straight, so their ends suffice: every joint centre and the hand's distal end
/// (the grip lies between the wrist and it).
pub fn is_above_floor(kinematics: &Kinematics) -> bool {
    let floor = kinematics.proximal[Link::Foot.index()].y;
    (0..JOINT_COUNT).all(|j| point_above_floor(kinematics.joint(j).y, floor))
        && point_above_floor(kinematics.fingertip.y, floor)
}

/// The load in front: the grip at least the margin forward of L5/S1.
pub fn is_load_in_front(kinematics: &Kinematics) -> bool {
    grip_in_front(kinematics.grip.x, kinematics.joint(Joint::L5S1.index()).x)
}

/// Links clear: parry2d's capsule test on every pair `pairs` tests, radii from stature.
pub fn links_clear(body: &Body, kinematics: &Kinematics, pairs: ClearancePairs) -> bool {
    let stature = body.anthropometry.stature;
    let radius = |i: usize| CAPSULE_RADIUS_FRACTION[i] * stature;
    pairs.pairs().into_iter().all(|(i, j)| {
        !capsules_intersect(
            kinematics.proximal[i],
            kinematics.distal()[i],
            radius(i),
            kinematics.proximal[j],
            kinematics.distal()[j],
            radius(j),
        )
    })
}

/// dC/dW at the load of an evaluation (static or one instant of a motion), N per N.
pub fn evaluation_compression_slope(e: &Evaluation) -> f64 {
    let shares = &e.l5s1_shares;
    let torso = e.kinematics.direction[Link::Torso.index()];
    compression_slope(
        e.l5s1.moment,
        shares.per_newton_moment,
        shares.per_newton_force.dot(&torso),
    )
}

/// The erector rule on an evaluation: its L5/S1 moment extensor by at least the margin's
/// moment of its L5/S1 joint force.
pub fn is_extensor_at_load(e: &Evaluation) -> bool {
    let j = Joint::L5S1.index();
    extensor_at_load(e.l5s1.moment, e.loads.force[j].norm())
}

/// The choices the load rules are read under: how the load is held, how much compression it
/// must add.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct LoadChoices {
    /// How the load is held (`--hold`).
    pub hold: Hold,
    /// How much compression the load must add (`--load-rule`).
    pub load_rule: LoadRule,
}

/// Every rule for the posture of evaluation `e` (static, or one instant of a motion taken as
/// a posture), given by its link angles (degrees, chain order) and θ8; `choices` how the load
/// is held and what it must add, `pairs` the links that must be clear.
pub fn posture_checks(
    body: &Body,
    e: &Evaluation,
    link_angles: &[f64; LINK_COUNT],
    theta8: f64,
    pairs: ClearancePairs,
    choices: LoadChoices,
) -> PostureChecks {
    let kinematics = &e.kinematics;
    PostureChecks {
        within_rom: range_of_motion_violation(link_angles, theta8).is_none(),
        balanced: is_balanced(body, kinematics, e.load),
        links_clear: links_clear(body, kinematics, pairs),
        above_floor: is_above_floor(kinematics),
        load_in_front: is_load_in_front(kinematics),
        load_adds_compression: load_adds_compression(
            evaluation_compression_slope(e),
            choices.load_rule,
        ),
        extensor_moment: is_extensor_at_load(e),
        held_in_front: held_in_front(kinematics.grip.x, choices.hold),
    }
}
