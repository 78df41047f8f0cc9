//! A nose to attach to the hook, built the way rapier builds a body: the description of the
//! wetted nose, and where its forces come from.

use std::fmt;

use crate::wetted::{ForceLaw, WettedBody};

/// What [`WaterEntryHook::attach`](crate::hook::WaterEntryHook::attach) takes: a wetted nose
/// and, optionally, the [`ForceLaw`] that gives its forces instead of the core's law (an FMU of
/// the law, a user's own model).
///
/// A [`WettedBody`] converts into one with the core's law, so `attach` takes either, as rapier's
/// `RigidBodySet::insert` takes a body or its builder:
///
/// ```no_run
/// # use gannet_rapier::prelude::*;
/// # use rapier3d_f64::prelude::*;
/// # let mut world = PhysicsWorld::default();
/// # let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
/// # let (a, b) = (RigidBodyHandle::invalid(), RigidBodyHandle::invalid());
/// // The core's law for the paper's 60 deg cone.
/// hook.attach_in(&mut world, a, WettedBody::cone(60.0)).unwrap();
/// // The same nose, its forces from another law (here the core's at another gravity).
/// let law = WettedBody::cone(60.0).law(1000.0, 9.81).unwrap();
/// hook.attach_in(&mut world, b, NoseAttachment::new(WettedBody::cone(60.0)).law(law))
///     .unwrap();
/// ```
pub struct NoseAttachment {
    body: WettedBody,
    law: Option<Box<dyn ForceLaw>>,
}

impl NoseAttachment {
    /// The nose `body`, its forces from the core's law for it in the hook's water.
    pub fn new(body: WettedBody) -> Self {
        NoseAttachment { body, law: None }
    }

    /// Take the nose's forces from `law` instead of the core's. The description still gives
    /// the geometry, through the core's law for it in the scene, which also checks it.
    pub fn law(mut self, law: impl ForceLaw + 'static) -> Self {
        self.law = Some(Box::new(law));
        self
    }

    /// The description of the nose.
    pub fn body(&self) -> &WettedBody {
        &self.body
    }

    /// The description and the law given with [`Self::law`], if any.
    pub(super) fn into_parts(self) -> (WettedBody, Option<Box<dyn ForceLaw>>) {
        (self.body, self.law)
    }
}

impl From<WettedBody> for NoseAttachment {
    fn from(body: WettedBody) -> Self {
        NoseAttachment::new(body)
    }
}

impl fmt::Debug for NoseAttachment {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("NoseAttachment")
            .field("body", &self.body)
            .field(
                "law",
                &self.law.as_ref().map_or("the core's", |_| "its own"),
            )
            .finish()
    }
}
