//! The force law a builder gives its projectiles' noses: one law, shared by the builder's clones
//! and every projectile built from them, as rapier's builders share their shapes.

use std::cell::RefCell;
use std::fmt;
use std::rc::Rc;

use gannet_core::law::HydroForces;

use crate::wetted::ForceLaw;

/// A [`ForceLaw`] behind a shared handle: every clone evaluates the same law.
#[derive(Clone)]
pub(super) struct SharedLaw(Rc<RefCell<dyn ForceLaw>>);

impl SharedLaw {
    /// Share `law`.
    pub(super) fn new(law: impl ForceLaw + 'static) -> Self {
        SharedLaw(Rc::new(RefCell::new(law)))
    }
}

impl ForceLaw for SharedLaw {
    fn forces(&mut self, depth: f64, velocity: f64) -> HydroForces {
        self.0.borrow_mut().forces(depth, velocity)
    }
}

/// Two handles are equal when they share one law.
impl PartialEq for SharedLaw {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }
}

impl fmt::Debug for SharedLaw {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("SharedLaw(dyn ForceLaw)")
    }
}
