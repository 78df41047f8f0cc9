//! What the plugin refuses.

use rapier3d_f64::prelude::RigidBodyHandle;

/// Why the plugin refused a scene or a value.
#[derive(Debug, thiserror::Error)]
pub enum PluginError {
    /// A parameter out of range: the field, the value and what is allowed.
    #[error(transparent)]
    Invalid(#[from] gannet_core::Error),
    /// A handle the world's bodies do not have.
    #[error("rigid body {0:?} is not in the RigidBodySet")]
    UnknownBody(RigidBodyHandle),
    /// A fixed or kinematic body, which no force moves.
    #[error("rigid body {0:?} is not dynamic: the water cannot move it")]
    NotDynamic(RigidBodyHandle),
    /// A body without a collider, which has no volume to float.
    #[error("rigid body {0:?} has no collider to float")]
    NoCollider(RigidBodyHandle),
}

/// The plugin's result.
pub type Result<T> = std::result::Result<T, PluginError>;
