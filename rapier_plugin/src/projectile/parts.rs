//! The parts of a segmented projectile, and the handles of one built in a world.

use rapier3d_f64::dynamics::{MultibodyJointHandle, RigidBodyHandle};

#[cfg(doc)]
use crate::quantities::{BENDING_DAMPING, BENDING_STIFFNESS, SEGMENT_LENGTH};
#[cfg(doc)]
use gannet_core::parameters::{DAMPING, MASS, STIFFNESS};

/// One segment behind the nose: its mass and length (a cylinder of the nose's diameter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Mass (kg), the core's [`MASS`].
    pub mass: f64,
    /// Length (m), [`SEGMENT_LENGTH`].
    pub length: f64,
}

/// A link between two consecutive segments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Axial stiffness (N/m), the core's [`STIFFNESS`].
    pub stiffness: f64,
    /// Axial damping (N s/m), the core's [`DAMPING`].
    pub damping: f64,
    /// Bending stiffness (N m/rad) and damping (N m s/rad), [`BENDING_STIFFNESS`] and
    /// [`BENDING_DAMPING`]; `None`: the link does not bend.
    pub bending: Option<(f64, f64)>,
}

/// The bodies and joints of a built projectile.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentedProjectile {
    /// Every body, rear body first, nose last.
    pub segments: Vec<RigidBodyHandle>,
    /// The links, rear first.
    pub links: Vec<MultibodyJointHandle>,
    /// The nose (attached to the hook).
    pub nose: RigidBodyHandle,
    /// The rear body (the accelerometer's).
    pub rear: RigidBodyHandle,
}
