//! What the plugin refuses.

use rapier3d_f64::prelude::RigidBodyHandle;

#[derive(Debug, thiserror::Error)]
pub enum PluginError {
    /// A parameter out of range: the field, the value and what is allowed.
    #[error(transparent)]
    Invalid(#[from] gannet_core::Error),
    #[error("rigid body {0:?} is not in the RigidBodySet")]
    UnknownBody(RigidBodyHandle),
    #[error("rigid body {0:?} is not dynamic: the water cannot move it")]
    NotDynamic(RigidBodyHandle),
    #[error("rigid body {0:?} has no collider to float")]
    NoCollider(RigidBodyHandle),
}

pub type Result<T> = std::result::Result<T, PluginError>;
