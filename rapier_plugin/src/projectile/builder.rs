//! The builder of a segmented projectile, like rapier's own builders: a paper prototype, a
//! scenario's projectile or a custom one, checked and put into a world with its nose on the hook.

use rapier3d_f64::math::{Rotation, Vector};
use rapier3d_f64::pipeline::PhysicsWorld;

use super::insert::{
    NoseCone, Placement, insert_bodies, insert_links, insert_rigid, start_multibody,
};
use super::parts::{Link, Segment, SegmentedProjectile};
use super::shared_law::SharedLaw;
use crate::error::Result;
use crate::hook::{NoseAttachment, WaterEntryHook};
use crate::quantities::{
    BENDING_DAMPING, BENDING_STIFFNESS, CROSS_FLOW_DRAG, NECK_SEGMENT_LENGTH, SEGMENT_LENGTH,
};
use crate::wetted::{Buoyancy, ForceLaw, WettedBody};
use gannet_core::chain::Chain;
use gannet_core::error::invalid;
use gannet_core::fits::{FitOverrides, Fits};
use gannet_core::law::WaterEntryLaw;
use gannet_core::nose::Nose;
use gannet_core::parameters::{BODY_LENGTH, DAMPING, DIAMETER, MASS, STIFFNESS};
use gannet_core::presets::{self, PAPER_DAMPING, Spring};
use gannet_core::scenario::Scenario;

/// Builds a [`SegmentedProjectile`], like rapier's own builders.
///
/// Its values are checked at [`Self::build`] with their declarations, the errors named as the
/// core names them: element `i` of `segments ++ [nose]` (rear first, from 0) is
/// `projectile.masses[i]` and `projectile.segment_lengths[i]`, link `j` is
/// `projectile.stiffness[j]`, `projectile.damping[j]`, `projectile.bending_stiffness[j]` and
/// `projectile.bending_damping[j]`.
///
/// ```no_run
/// # use gannet_rapier::prelude::*;
/// # use rapier3d_f64::prelude::*;
/// # let mut world = PhysicsWorld::default();
/// # let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
/// // The nose's forces from another law (here the core's at another gravity; an FMU, say).
/// let my_law = WettedBody::cone(60.0).law(1000.0, 9.81).unwrap();
/// let projectile = SegmentedProjectileBuilder::paper(60.0, Spring::Firm)
///     .unwrap()
///     .law(my_law)
///     .velocity(Vector::new(0.0, -3.1, 0.0))
///     .build(&mut world, &mut hook)
///     .unwrap();
/// ```
///
/// The builder holds its [`law`](Self::law) behind an `Rc`, shared by its clones, so it stays
/// on the thread that made it, as the hook that takes the law does.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentedProjectileBuilder {
    beta_deg: f64,
    diameter: f64,
    nose_mass: f64,
    /// Rear body first.
    segments: Vec<Segment>,
    /// `links[j]` joins element j and j + 1 of `segments ++ [nose]`; empty for a rigid projectile.
    links: Vec<Link>,
    tip: Vector,
    direction: Vector,
    velocity: Vector,
    cross_flow_drag: f64,
    buoyancy: Buoyancy,
    /// The core's law's fitted values in place of the paper's polynomials (a scenario's).
    fits: FitOverrides,
    /// The nose's forces, `None`: the core's law.
    law: Option<SharedLaw>,
}

impl SegmentedProjectileBuilder {
    /// The paper's prototype for a cone and a spring (docs/model.md section 6): rigid is one body (cone and 0.25 m
    /// body), sprung is the rear body and the nose on a spring of the preset's stiffness with the
    /// paper's 10 N s/m damper.
    pub fn paper(beta_deg: f64, spring: Spring) -> Result<Self> {
        let chain = presets::prototype(beta_deg, spring, PAPER_DAMPING)?;
        let mut b = Self::new(beta_deg, DIAMETER.default_value());
        if chain.len() == 1 {
            // Rigid: the nose body carries everything; the cone part weighs as cone + bearing.
            let cone = presets::cone_mass(beta_deg)? + presets::BEARING_MASS;
            b.nose_mass = cone;
            b.segments = vec![Segment {
                mass: chain.masses[0] - cone,
                length: BODY_LENGTH.default_value(),
            }];
            return Ok(b);
        }
        b.nose_mass = chain.masses[1];
        b.segments = vec![Segment {
            mass: chain.masses[0],
            length: BODY_LENGTH.default_value(),
        }];
        b.links = vec![Link {
            stiffness: chain.stiffness[0],
            damping: chain.damping[0],
            bending: None,
        }];
        Ok(b)
    }

    /// The projectile of a scenario (a paper prototype, a custom chain or a neck design, see
    /// [`gannet_core::scenario`]): its nose, masses, springs and dampers. The rear body is a
    /// cylinder of the nose's body length `h_body`, each neck segment one of
    /// [`NECK_SEGMENT_LENGTH`] (0.02 m). A rigid projectile is one body, its cone weighing as the
    /// paper's cone and bearing where the cone has a prototype, else by its share of the volume.
    pub fn from_scenario(scenario: &Scenario) -> Result<Self> {
        let p = &scenario.projectile;
        let nose = p.law().nose();
        let chain = p.chain();
        let mut b = Self::new(nose.beta_deg, nose.diameter);
        b.fits = own_fits(p.law());
        let body_length = if nose.body_length > 0.0 {
            nose.body_length
        } else {
            BODY_LENGTH.default_value()
        };
        let n = chain.len();
        if n == 1 {
            let total = chain.masses[0];
            let cone = match presets::cone_mass(nose.beta_deg) {
                Ok(c) => c + presets::BEARING_MASS,
                Err(_) => {
                    let cone_volume = nose.base_area() * nose.cone_height() / 3.0;
                    total * cone_volume / (cone_volume + nose.base_area() * body_length)
                }
            };
            b.nose_mass = cone.min(0.5 * total);
            b.segments = vec![Segment {
                mass: total - b.nose_mass,
                length: body_length,
            }];
            return Ok(b);
        }
        b.nose_mass = chain.masses[n - 1];
        b.segments = chain.masses[..n - 1]
            .iter()
            .enumerate()
            .map(|(i, &mass)| Segment {
                mass,
                length: if i == 0 {
                    body_length
                } else {
                    NECK_SEGMENT_LENGTH.default_value()
                },
            })
            .collect();
        b.links = chain
            .stiffness
            .iter()
            .zip(&chain.damping)
            .map(|(&stiffness, &damping)| Link {
                stiffness,
                damping,
                bending: None,
            })
            .collect();
        Ok(b)
    }

    /// A custom projectile: a cone of half-angle `beta_deg` and base `diameter`; add segments
    /// (rear first) and links.
    pub fn new(beta_deg: f64, diameter: f64) -> Self {
        SegmentedProjectileBuilder {
            beta_deg,
            diameter,
            nose_mass: 0.06,
            segments: vec![],
            links: vec![],
            tip: Vector::ZERO,
            direction: -Vector::Y,
            velocity: Vector::ZERO,
            cross_flow_drag: CROSS_FLOW_DRAG.default_value(),
            buoyancy: Buoyancy::Geometry,
            fits: FitOverrides::default(),
            law: None,
        }
    }

    /// Where the projectile's buoyancy comes from: every segment by its own geometry
    /// ([`Buoyancy::Geometry`], the default), or the paper's convention ([`Buoyancy::Law`]): the
    /// law's buoyancy of the cone and the body behind it, all on the nose, the other segments
    /// none.
    pub fn buoyancy(mut self, b: Buoyancy) -> Self {
        self.buoyancy = b;
        self
    }

    /// The nose's fitted law values in place of the paper's polynomials (calibrated ones, say:
    /// `gannet fit`'s), as [`WettedBody::fits`] takes them.
    pub fn fits(mut self, f: FitOverrides) -> Self {
        self.fits = f;
        self
    }

    /// The nose's mass (kg).
    pub fn nose_mass(mut self, m: f64) -> Self {
        self.nose_mass = m;
        self
    }
    /// Add a segment behind the ones already given (the first is the rear body).
    pub fn segment(mut self, mass: f64, length: f64) -> Self {
        self.segments.push(Segment { mass, length });
        self
    }
    /// Add an axial link (rear first).
    pub fn link(mut self, stiffness: f64, damping: f64) -> Self {
        self.links.push(Link {
            stiffness,
            damping,
            bending: None,
        });
        self
    }
    /// Give every link a bending spring and damper (a 3-D neck).
    pub fn bending(mut self, stiffness: f64, damping: f64) -> Self {
        for l in &mut self.links {
            l.bending = Some((stiffness, damping));
        }
        self
    }
    /// Where the nose tip starts (world).
    pub fn tip_at(mut self, p: Vector) -> Self {
        self.tip = p;
        self
    }
    /// Where the nose points (world), [default: -Y, straight down].
    pub fn direction(mut self, d: Vector) -> Self {
        self.direction = d;
        self
    }
    /// Initial velocity of every segment (world).
    pub fn velocity(mut self, v: Vector) -> Self {
        self.velocity = v;
        self
    }
    /// Cross-flow drag coefficient on the nose, [`CROSS_FLOW_DRAG`] (0: off).
    pub fn cross_flow_drag(mut self, c: f64) -> Self {
        self.cross_flow_drag = c;
        self
    }
    /// Take the nose's forces from `law` instead of the core's (an FMU of the law, say); the
    /// builder's description still gives the nose's geometry. The builder's clones and every
    /// projectile built from them share this one law.
    pub fn law(mut self, law: impl ForceLaw + 'static) -> Self {
        self.law = Some(SharedLaw::new(law));
        self
    }

    /// The core's chain of the bodies this builds: masses rear first, nose last (a rigid
    /// projectile is one body of their sum), the links' axial stiffness and damping. Not
    /// checked: [`Self::build`] checks.
    pub fn chain(&self) -> Chain {
        let mut masses: Vec<f64> = self.segments.iter().map(|s| s.mass).collect();
        masses.push(self.nose_mass);
        if self.links.is_empty() {
            return Chain::rigid(masses.iter().sum());
        }
        Chain {
            masses,
            stiffness: self.links.iter().map(|l| l.stiffness).collect(),
            damping: self.links.iter().map(|l| l.damping).collect(),
        }
    }

    /// The core's nose: the cone, and the segments behind it as its body.
    fn nose(&self) -> Nose {
        Nose::new(
            self.beta_deg,
            self.diameter,
            self.segments.iter().map(|s| s.length).sum(),
        )
    }

    fn validate(&self) -> Result<()> {
        let n = self.segments.len() + 1;
        for (i, s) in self.segments.iter().enumerate() {
            MASS.check_at(Some(i), s.mass)?;
            SEGMENT_LENGTH.check_at(Some(i), s.length)?;
        }
        MASS.check_at(Some(n - 1), self.nose_mass)?;
        // The cone, the body behind it and the cross-flow drag.
        self.wetted().validate()?;
        if !self.links.is_empty() && self.links.len() != n - 1 {
            return Err(invalid(
                "projectile.links",
                format!("{} links", self.links.len()),
                format!("0 (rigid) or N - 1 = {} for N = {n} bodies", n - 1),
            )
            .into());
        }
        for (j, l) in self.links.iter().enumerate() {
            STIFFNESS.check_at(Some(j), l.stiffness)?;
            DAMPING.check_at(Some(j), l.damping)?;
            if let Some((k, c)) = l.bending {
                BENDING_STIFFNESS.check_at(Some(j), k)?;
                BENDING_DAMPING.check_at(Some(j), c)?;
            }
        }
        if !(self.direction.is_finite() && self.direction.length() > 1e-12) {
            return Err(invalid(
                "projectile.direction",
                format!("{:?}", self.direction),
                "a finite non-zero direction",
            )
            .into());
        }
        if !(self.tip.is_finite() && self.velocity.is_finite()) {
            return Err(invalid(
                "projectile.tip/velocity",
                format!("{:?} {:?}", self.tip, self.velocity),
                "finite",
            )
            .into());
        }
        Ok(())
    }

    /// Insert the bodies, colliders and joints into `world`, and attach the nose to `hook`
    /// with the builder's [`law`](Self::law) (every segment floats, unless the buoyancy is the
    /// paper's).
    pub fn build(
        &self,
        world: &mut PhysicsWorld,
        hook: &mut WaterEntryHook,
    ) -> Result<SegmentedProjectile> {
        self.validate()?;
        let direction = self.direction.normalize();
        // Bodies are built along their local +Y, rotated so that +Y is where the nose points.
        let at = Placement {
            tip: self.tip,
            direction,
            rotation: Rotation::from_rotation_arc(Vector::Y, direction),
            velocity: self.velocity,
        };
        let nose = self.nose();
        let cone = NoseCone {
            height: nose.cone_height(),
            radius: nose.radius(),
            mass: self.nose_mass,
        };
        if self.links.is_empty() {
            let body = insert_rigid(world, &at, &cone, &self.segments);
            hook.attach_in(world, body, self.attachment())?;
            return Ok(SegmentedProjectile {
                segments: vec![body],
                links: vec![],
                nose: body,
                rear: body,
            });
        }
        let (handles, half) = insert_bodies(world, &at, &cone, &self.segments);
        let links = insert_links(world, &handles, &half, &self.links)?;
        start_multibody(world, &links, self.velocity);
        let nose_body = handles[handles.len() - 1];
        if self.buoyancy == Buoyancy::Geometry {
            for &b in &handles[..handles.len() - 1] {
                hook.float(&mut world.bodies, &world.colliders, b)?;
            }
        }
        hook.attach_in(world, nose_body, self.attachment())?;
        Ok(SegmentedProjectile {
            rear: handles[0],
            nose: nose_body,
            segments: handles,
            links,
        })
    }

    /// The nose and its law, as the hook attaches it.
    fn attachment(&self) -> NoseAttachment {
        let nose = NoseAttachment::new(self.wetted());
        match &self.law {
            Some(law) => nose.law(law.clone()),
            None => nose,
        }
    }

    /// The nose body's wetted description: its tip half a cone height up its local +Y.
    fn wetted(&self) -> WettedBody {
        let nose = self.nose();
        WettedBody::cone(nose.beta_deg)
            .diameter(nose.diameter)
            .tip(Vector::new(0.0, 0.5 * nose.cone_height(), 0.0))
            .axis(Vector::Y)
            .body_length(nose.body_length)
            .cross_flow_drag(self.cross_flow_drag)
            .buoyancy(self.buoyancy)
            .fits(self.fits)
    }
}

/// The fitted values of a scenario's law (its `[nose.fit]` overrides or fit table applied) as
/// overrides of the paper's polynomials; none where they are the paper's.
fn own_fits(law: &WaterEntryLaw) -> FitOverrides {
    let f = *law.fits();
    if f == Fits::paper(law.nose().beta_deg) {
        return FitOverrides::default();
    }
    FitOverrides {
        drag_coefficient: Some(f.drag_coefficient),
        peak_depth_ratio: Some(f.peak_depth_ratio),
        added_mass_coefficient: Some(f.added_mass_coefficient),
        decay: Some(f.decay),
    }
}
