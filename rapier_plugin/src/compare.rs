//! A paper prototype dropped in rapier beside the core's 1-D model of it: the rear body's
//! slamming peak of each, read the same way, and how far apart they are.
//!
//! How far apart depends on the scene's [`Buoyancy`]: with the paper's convention
//! ([`Buoyancy::Law`]) the scene is the core's model (within 0.4 % on every prototype at
//! `dt = 1e-5` s); with each segment floating by its own geometry ([`Buoyancy::Geometry`], the
//! default) a sprung prototype's body peak differs once its rear body is wet, mostly 0.7 to
//! 5.5 % higher. The repository's `docs/rapier.md` explains why and has the table.

use crate::drop::{DropResult, vertical_drop};
use crate::error::Result;
use crate::projectile::SegmentedProjectileBuilder;
use crate::wetted::Buoyancy;
use gannet_core::metrics::{Metrics, PeakKind};
use gannet_core::paper;
use gannet_core::presets::Spring;
use gannet_core::simulate::{Entry, RunOptions, simulate};

/// A drop of a paper prototype in rapier ([`vertical_drop`]) and the core's run of the same
/// prototype ([`simulate`]) over the same time.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The scene's buoyancy convention.
    pub buoyancy: Buoyancy,
    /// The drop in rapier.
    pub scene: DropResult,
    /// The core's run of the prototype.
    pub core: Metrics,
    /// The scene's body peak `C_max` and its `t*`, read as the core read its own
    /// (`core.peak_kind_body`, docs/model.md section 5): the first local maximum of `C_body`
    /// ([`DropResult::c_max_body`]), or where the core's run has none (the sharp cones), the
    /// value where the scene's nose first reached the core's peak depth `L_p`.
    pub c_max_body: Option<f64>,
    /// `t*` of [`Self::c_max_body`].
    pub t_star_max_body: Option<f64>,
}

impl Comparison {
    /// `(scene - core) / core` of the body's `C_max`.
    pub fn c_max_body_difference(&self) -> Option<f64> {
        relative(self.c_max_body, self.core.c_max_body)
    }

    /// `(scene - core) / core` of the body's `t*_max`.
    pub fn t_star_max_body_difference(&self) -> Option<f64> {
        relative(self.t_star_max_body, self.core.t_star_max_body)
    }
}

fn relative(scene: Option<f64>, core: Option<f64>) -> Option<f64> {
    Some((scene? - core?) / core?)
}

/// Drop the paper's prototype (cone `beta_deg`, `spring`) at `u0` in rapier with `buoyancy`,
/// in steps of `dt`, and run the core's model of it, both for `duration` after impact.
pub fn paper_prototype(
    beta_deg: f64,
    spring: Spring,
    u0: f64,
    dt: f64,
    duration: f64,
    buoyancy: Buoyancy,
) -> Result<Comparison> {
    let p = paper::prototype(beta_deg, spring)?;
    let opts = RunOptions {
        duration,
        ..Default::default()
    };
    let core = simulate(&p, Entry::Speed(u0), &opts)?;
    let builder = SegmentedProjectileBuilder::paper(beta_deg, spring)?.buoyancy(buoyancy);
    let scene = vertical_drop(builder, beta_deg, &p.chain().masses, u0, dt, duration)?;
    let (c_max_body, t_star_max_body) = match core.peak_kind_body {
        PeakKind::LocalMaximum => (scene.c_max_body, scene.t_star_max_body),
        PeakKind::AtPeakDepth => scene
            .samples
            .iter()
            .find(|s| s.depth >= core.peak_depth)
            .map_or((None, None), |s| {
                (Some(s.c_body), Some(s.t * u0 / core.cone_height))
            }),
        PeakKind::NotReached => (None, None),
    };
    Ok(Comparison {
        buoyancy,
        scene,
        core,
        c_max_body,
        t_star_max_body,
    })
}
