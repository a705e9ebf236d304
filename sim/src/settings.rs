//! Which probe, and the rapier settings it runs with: its own time step and its solver's
//! iteration count. Checked before any world is built, so an impossible setting is an error
//! naming the field, never a panic or a silent NaN.

use crate::error::SimError;
use std::fmt;
use std::str::FromStr;

/// The three independent ways of measuring the joint loads with rapier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ProbeKind {
    /// Reduced coordinates, free 3-DOF joints, Q = M·(q̈ − a) from rapier's matrices.
    Inverse,
    /// Forward dynamics of the multibody driven by given joint torques.
    Replay,
    /// Impulse joints in maximal coordinates driven by position motors.
    Constraint,
}

impl ProbeKind {
    pub const ALL: [ProbeKind; 3] = [ProbeKind::Inverse, ProbeKind::Replay, ProbeKind::Constraint];

    pub const fn name(self) -> &'static str {
        match self {
            ProbeKind::Inverse => "inverse",
            ProbeKind::Replay => "replay",
            ProbeKind::Constraint => "constraint",
        }
    }
}

impl fmt::Display for ProbeKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ProbeKind {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self, SimError> {
        ProbeKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| SimError::invalid("probe", s, "one of inverse, replay, constraint"))
    }
}

/// rapier's own time step and solver iterations for one probe run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbeSettings {
    /// rapier's time step, s. The probe shortens it so that a whole number of steps spans each
    /// sampling interval (see [`steps_per_interval`]).
    pub dt: f64,
    /// Internal PGS iterations of rapier's solver per step (one substep). Only the constraint
    /// probe has constraints to iterate on; the multibody probes have none and ignore it.
    pub iterations: usize,
}

impl ProbeSettings {
    /// The inverse probe's default dt. Its only error is rapier's dt-scaled Coriolis term in the
    /// augmented mass, O(dt·|ω|) relative: 1e-9 s leaves it at the level of f64 round-off in
    /// the 21×21 LU solve (about 1e-12 relative), so the probe is exact for our purposes.
    pub const INVERSE_DT: f64 = 1e-9;
    /// The replay and constraint probes integrate; their error is first order in dt.
    pub const INTEGRATING_DT: f64 = 1e-3;
    /// Internal PGS iterations for the constraint probe: with position motors of stiffness
    /// 1e13 and seven coupled joints, Gauss–Seidel needs on the order of a thousand sweeps to
    /// converge to 1e-6 of the loads (measured before this crate was written).
    pub const CONSTRAINT_ITERATIONS: usize = 1000;

    pub fn default_for(kind: ProbeKind) -> Self {
        match kind {
            ProbeKind::Inverse => ProbeSettings {
                dt: Self::INVERSE_DT,
                iterations: 1,
            },
            ProbeKind::Replay => ProbeSettings {
                dt: Self::INTEGRATING_DT,
                iterations: 1,
            },
            ProbeKind::Constraint => ProbeSettings {
                dt: Self::INTEGRATING_DT,
                iterations: Self::CONSTRAINT_ITERATIONS,
            },
        }
    }

    /// Rejects dt ≤ 0, a non-finite dt and zero iterations.
    pub fn validate(&self) -> Result<Self, SimError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(SimError::invalid(
                "dt",
                self.dt,
                "a finite time step in seconds greater than 0",
            ));
        }
        if self.iterations == 0 {
            return Err(SimError::invalid(
                "iterations",
                self.iterations,
                "a whole number of solver iterations, 1 or more",
            ));
        }
        Ok(*self)
    }
}

/// The number of rapier steps in a sampling interval of `interval` seconds so that no step is
/// longer than `dt`: the probe then lands exactly on every sample instant, with no
/// interpolation of its output, at a step `interval / n` ≤ `dt`.
pub fn steps_per_interval(interval: f64, dt: f64) -> usize {
    // The small tolerance keeps an interval that is a whole multiple of dt up to round-off
    // (4 ms / 1 ms = 4.000000000000001) from getting one step more.
    ((interval / dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}
