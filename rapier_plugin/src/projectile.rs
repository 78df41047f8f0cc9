//! A segmented projectile in rapier: N bodies from the rear body to the conical nose, joined by
//! axial spring-dampers (and optional bending springs), with the nose attached to the hook.
//!
//! Links are multibody joints whose motors use `MotorModel::ForceBased` with target position 0:
//! the force is then `k e + c de/dt` in N, the physical spring of the chain's equations (docs/model.md section 4; the default
//! acceleration-based motor model of rapier would scale it by mass). Multibody joints integrate the
//! springs implicitly, which keeps stiff springs on light segments stable.

use rapier3d_f64::dynamics::{
    GenericJointBuilder, JointAxesMask, JointAxis, MotorModel, MultibodyJointHandle,
    RigidBodyBuilder, RigidBodyHandle,
};
use rapier3d_f64::geometry::ColliderBuilder;
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::pipeline::PhysicsWorld;

use crate::error::Result;
use crate::hook::WaterEntryHook;
use crate::quantities::{
    BENDING_DAMPING, BENDING_STIFFNESS, CROSS_FLOW_DRAG, NECK_SEGMENT_LENGTH, SEGMENT_LENGTH,
};
use crate::wetted::{Buoyancy, ForceLaw, WettedBody};
use gannet_core::chain::Chain;
use gannet_core::error::invalid;
use gannet_core::nose::Nose;
use gannet_core::parameters::{BODY_LENGTH, DAMPING, DIAMETER, MASS, STIFFNESS};
use gannet_core::presets::{self, PAPER_DAMPING, Spring};
use gannet_core::scenario::Scenario;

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
    /// Axial stiffness (N/m) and damping (N s/m), the core's [`STIFFNESS`] and [`DAMPING`].
    pub stiffness: f64,
    pub damping: f64,
    /// Bending stiffness (N m/rad) and damping (N m s/rad), [`BENDING_STIFFNESS`] and
    /// [`BENDING_DAMPING`]; `None`: the link does not bend.
    pub bending: Option<(f64, f64)>,
}

/// Builds a [`SegmentedProjectile`], like rapier's own builders.
///
/// Its values are checked at [`Self::build`] with their declarations, the errors named as the
/// core names them: element `i` of `segments ++ [nose]` (rear first, from 0) is
/// `projectile.masses[i]` and `projectile.segment_lengths[i]`, link `j` is
/// `projectile.stiffness[j]`, `projectile.damping[j]`, `projectile.bending_stiffness[j]` and
/// `projectile.bending_damping[j]`.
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

    /// Insert the bodies, colliders and joints into `world`, and attach the nose to `hook` (every
    /// segment floats).
    pub fn build(
        &self,
        world: &mut PhysicsWorld,
        hook: &mut WaterEntryHook,
    ) -> Result<SegmentedProjectile> {
        self.build_with_law(world, hook, None)
    }

    /// [`Self::build`], with the nose's forces from `law` instead of the core's (an FMU, say).
    pub fn build_with_law(
        &self,
        world: &mut PhysicsWorld,
        hook: &mut WaterEntryHook,
        law: Option<Box<dyn ForceLaw>>,
    ) -> Result<SegmentedProjectile> {
        self.validate()?;
        let dir = self.direction.normalize();
        // Bodies are built along their local +Y, rotated so that +Y is where the nose points.
        let rot = Rotation::from_rotation_arc(Vector::Y, dir);
        let nose = self.nose();
        let (h, r) = (nose.cone_height(), nose.radius());
        let rigid = self.links.is_empty();
        let mut handles = vec![];
        let body_at = |center_back: f64| Pose::from_parts(self.tip - dir * center_back, rot);
        // Segments behind the nose, from the nose backwards, then reversed to rear-first order.
        let mut back = h; // distance from the tip to the back of the part placed last
        let mut placed = vec![];
        if rigid {
            // One body: the cone at its origin and the segments as further colliders behind it.
            let body = world.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .pose(body_at(0.5 * h))
                    .linvel(self.velocity)
                    .ccd_enabled(false),
            );
            world.colliders.insert_with_parent(
                ColliderBuilder::cone(0.5 * h, r).mass(self.nose_mass),
                body,
                &mut world.bodies,
            );
            let mut off = 0.5 * h;
            for s in &self.segments {
                let c = ColliderBuilder::cylinder(0.5 * s.length, r)
                    .mass(s.mass)
                    .translation(Vector::new(0.0, -(off + 0.5 * s.length), 0.0));
                world
                    .colliders
                    .insert_with_parent(c, body, &mut world.bodies);
                off += s.length;
            }
            attach(world, hook, body, self.wetted(), law)?;
            return Ok(SegmentedProjectile {
                segments: vec![body],
                links: vec![],
                nose: body,
                rear: body,
            });
        }
        let nose_body = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(body_at(0.5 * h))
                .linvel(self.velocity),
        );
        world.colliders.insert_with_parent(
            ColliderBuilder::cone(0.5 * h, r).mass(self.nose_mass),
            nose_body,
            &mut world.bodies,
        );
        for s in self.segments.iter().rev() {
            let b = world.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .pose(body_at(back + 0.5 * s.length))
                    .linvel(self.velocity),
            );
            world.colliders.insert_with_parent(
                ColliderBuilder::cylinder(0.5 * s.length, r).mass(s.mass),
                b,
                &mut world.bodies,
            );
            placed.push((b, s.length));
            back += s.length;
        }
        placed.reverse();
        handles.extend(placed.iter().map(|p| p.0));
        handles.push(nose_body);
        // Half-lengths along +Y of every body, rear first, to place the joint anchors.
        let mut half: Vec<f64> = placed.iter().map(|p| 0.5 * p.1).collect();
        half.push(0.5 * h);
        let mut links = vec![];
        for (j, l) in self.links.iter().enumerate() {
            let (parent, child) = (handles[j], handles[j + 1]);
            // A bending link frees all three rotations: rapier 0.36's multibody joints do not
            // implement exactly two free angular axes (`todo!()` in MultibodyJoint::jacobian), so
            // the twist gets a torsion spring as stiff as the bending one.
            let locked = if l.bending.is_some() {
                JointAxesMask::LIN_Y | JointAxesMask::LIN_Z
            } else {
                JointAxesMask::LOCKED_PRISMATIC_AXES
            };
            let mut jb = GenericJointBuilder::new(locked)
                .local_axis1(Vector::Y)
                .local_axis2(Vector::Y)
                .local_anchor1(Vector::new(0.0, half[j], 0.0))
                .local_anchor2(Vector::new(0.0, -half[j + 1], 0.0))
                .contacts_enabled(false)
                .motor_position(JointAxis::LinX, 0.0, l.stiffness, l.damping)
                .motor_model(JointAxis::LinX, MotorModel::ForceBased);
            if let Some((kb, cb)) = l.bending {
                for ax in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ] {
                    jb = jb
                        .motor_position(ax, 0.0, kb, cb)
                        .motor_model(ax, MotorModel::ForceBased);
                }
            }
            let handle = world
                .multibody_joints
                .insert(parent, child, jb.build(), true)
                .ok_or_else(|| {
                    invalid(
                        "projectile.links",
                        format!("link {j}"),
                        "a tree of bodies (rapier refused the multibody joint)",
                    )
                })?;
            links.push(handle);
        }
        // A multibody keeps its velocity in generalized coordinates: the free root's first three
        // are its linear velocity; every link starts at rest relative to it.
        if let Some((mb, _)) = links
            .first()
            .and_then(|&l| world.multibody_joints.get_mut(l))
        {
            let mut gv = mb.generalized_velocity_mut();
            gv.fill(0.0);
            if gv.len() >= 3 {
                gv[0] = self.velocity.x;
                gv[1] = self.velocity.y;
                gv[2] = self.velocity.z;
            }
        }
        if self.buoyancy == Buoyancy::Geometry {
            for &b in &handles[..handles.len() - 1] {
                hook.float(&mut world.bodies, &world.colliders, b)?;
            }
        }
        attach(world, hook, nose_body, self.wetted(), law)?;
        Ok(SegmentedProjectile {
            rear: handles[0],
            nose: nose_body,
            segments: handles,
            links,
        })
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
    }
}

fn attach(
    world: &mut PhysicsWorld,
    hook: &mut WaterEntryHook,
    body: RigidBodyHandle,
    nose: WettedBody,
    law: Option<Box<dyn ForceLaw>>,
) -> Result<()> {
    match law {
        None => hook.attach_in(world, body, nose),
        Some(l) => hook.attach_with_law_in(world, body, nose, l),
    }
}
