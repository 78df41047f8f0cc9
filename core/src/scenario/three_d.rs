//! What only a drop in the rapier scene has: the engine a sweep drops its cases with
//! ([`Engine`], declared as [`ENGINE`]) and a scenario's 3-D fields, checked ([`ThreeD`]). The
//! 1-D engine refuses a 3-D field set to anything but its default, in one line that names the
//! field and says it needs `engine = "rapier"`: the 1-D model has no such thing, and a value it
//! ignored would be a result that is not what was asked.

use crate::declare::error::{Result, invalid};
use crate::declare::parameters::{
    BENDING_DAMPING, BENDING_STIFFNESS, CROSS_FLOW_DRAG, DURATION, ENGINE, MAX_SAMPLES,
    RAPIER_TIME_STEP, SIDEWAYS_SPEED, TILT,
};
use crate::declare::quantity::{Quantity, number};
use crate::scenario::spec::ScenarioSpec;

/// Where a case is dropped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Engine {
    /// The core's 1-D model (`1d`, the default).
    #[default]
    OneD,
    /// The rapier3d scene of the plugin (`rapier`).
    Rapier,
}

impl Engine {
    /// The engine a word names ([`ENGINE`]'s words), else the error naming `engine`.
    pub fn parse(s: &str) -> Result<Self> {
        Ok(match ENGINE.parse(s)? {
            0 => Engine::OneD,
            _ => Engine::Rapier,
        })
    }

    /// Its word: `1d` or `rapier`.
    pub fn name(self) -> &'static str {
        ENGINE.values[self as usize]
    }
}

/// The fields only the rapier scene takes, each by its quantity, in the order [`ThreeD`]
/// holds them: what a sweep of 3-D cases varies, and what its figures put on their x axis.
pub static THREE_D: [&Quantity; 6] = [
    &TILT,
    &SIDEWAYS_SPEED,
    &BENDING_STIFFNESS,
    &BENDING_DAMPING,
    &CROSS_FLOW_DRAG,
    &RAPIER_TIME_STEP,
];

/// A scenario's fields that only the rapier scene takes, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeD {
    /// Tilt of the axis from vertical (degrees), [`TILT`].
    pub tilt_deg: f64,
    /// Horizontal speed at impact (m/s), [`SIDEWAYS_SPEED`].
    pub sideways_speed: f64,
    /// Every link's bending stiffness and damping, `None`: locked in bending.
    pub bending: Option<(f64, f64)>,
    /// The nose's cross-flow drag coefficient, [`CROSS_FLOW_DRAG`].
    pub cross_flow_drag: f64,
    /// rapier's time step (s), [`RAPIER_TIME_STEP`].
    pub dt: f64,
}

impl Default for ThreeD {
    /// The declared defaults: a vertical entry along the axis, links straight, no cross-flow
    /// drag.
    fn default() -> Self {
        ThreeD {
            tilt_deg: TILT.default_value(),
            sideways_speed: SIDEWAYS_SPEED.default_value(),
            bending: None,
            cross_flow_drag: CROSS_FLOW_DRAG.default_value(),
            dt: RAPIER_TIME_STEP.default_value(),
        }
    }
}

impl ThreeD {
    /// The value of the 3-D field `q` (one of [`THREE_D`]) this entry takes; none for the
    /// bending of links locked in bending, or for a quantity that is not a 3-D field.
    pub fn value(&self, q: &Quantity) -> Option<f64> {
        let bending = self.bending;
        [
            Some(self.tilt_deg),
            Some(self.sideways_speed),
            bending.map(|(k, _)| k),
            bending.map(|(_, c)| c),
            Some(self.cross_flow_drag),
            Some(self.dt),
        ]
        .into_iter()
        .zip(THREE_D)
        .find(|(_, t)| t.key == q.key)
        .and_then(|(v, _)| v)
    }

    /// Bending links only on a projectile that has links (`segments` > 1): a rigid one has
    /// none to bend, and a bending stiffness it ignored would be a request dropped unsaid.
    pub fn check_links(&self, segments: usize) -> Result<()> {
        match self.bending {
            Some((k, _)) if segments == 1 => Err(BENDING_STIFFNESS.invalid(
                None,
                number(k),
                "absent for a rigid projectile (one segment, no links to bend)",
            )),
            _ => Ok(()),
        }
    }
}

impl ScenarioSpec {
    /// The 3-D fields given, each by its quantity ([`THREE_D`]'s order).
    fn three_d_fields(&self) -> [(&'static Quantity, Option<f64>); 6] {
        let given = [
            self.entry.tilt_deg,
            self.entry.sideways_speed,
            self.projectile.bending_stiffness,
            self.projectile.bending_damping,
            self.nose.cross_flow_drag,
            self.run.rapier_dt,
        ];
        std::array::from_fn(|i| (THREE_D[i], given[i]))
    }

    /// The 3-D fields checked for `engine` and a cone of `beta_deg`: each in its range; with
    /// the 1-D engine, each absent or its default.
    pub(crate) fn three_d(&self, engine: Engine, beta_deg: f64) -> Result<ThreeD> {
        for (q, given) in self.three_d_fields() {
            let Some(v) = given else { continue };
            q.check(v)?;
            if engine == Engine::OneD && Some(v) != q.default {
                let default = q.default.map_or("absent".to_string(), number);
                return Err(q.invalid(
                    None,
                    number(v),
                    format!(
                        "{default} with engine = \"1d\"; another value needs engine = \"rapier\" (the sweep file's, or gannet sweep --engine rapier)"
                    ),
                ));
            }
        }
        let p = &self.projectile;
        let bending = match (p.bending_stiffness, p.bending_damping) {
            (Some(k), c) => Some((k, c.unwrap_or(BENDING_DAMPING.default_value()))),
            (None, Some(c)) if c != BENDING_DAMPING.default_value() => {
                return Err(invalid(
                    BENDING_DAMPING.key,
                    number(c),
                    format!("only with {} given", BENDING_STIFFNESS.key),
                ));
            }
            (None, _) => None,
        };
        let d = ThreeD::default();
        let tilt_deg = self.entry.tilt_deg.unwrap_or(d.tilt_deg);
        // The tip enters first while the cone's far flank, at beta from the axis, still
        // points down: tilt < 90 - beta.
        if tilt_deg >= 90.0 - beta_deg {
            return Err(TILT.invalid(
                None,
                number(tilt_deg),
                format!(
                    "below 90 - beta = {} deg for this cone, so that its tip enters first",
                    number(90.0 - beta_deg)
                ),
            ));
        }
        let dt = self.run.rapier_dt.unwrap_or(d.dt);
        if engine == Engine::Rapier {
            self.check_rapier_steps(dt)?;
        }
        Ok(ThreeD {
            tilt_deg,
            sideways_speed: self.entry.sideways_speed.unwrap_or(d.sideways_speed),
            bending,
            cross_flow_drag: self.nose.cross_flow_drag.unwrap_or(d.cross_flow_drag),
            dt,
        })
    }

    /// A drop in the scene keeps one sample per step of `dt`: at most `run.max_samples` of
    /// them, checked with the scenario, so that a sweep or a cluster's client refuses such a
    /// case before any case runs.
    fn check_rapier_steps(&self, dt: f64) -> Result<()> {
        let r = &self.run;
        if r.duration / dt > r.max_samples {
            return Err(RAPIER_TIME_STEP.invalid(
                None,
                format!("{} s", number(dt)),
                format!(
                    "at least {} / {} = {} s: a drop in the rapier scene keeps one sample per \
                     step; raise {} or shorten {}",
                    DURATION.key,
                    MAX_SAMPLES.key,
                    number(r.duration / r.max_samples),
                    MAX_SAMPLES.key,
                    DURATION.key
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::presets::Spring;

    /// A change to a scenario.
    type Edit = fn(&mut ScenarioSpec);

    fn spec(edit: impl Fn(&mut ScenarioSpec)) -> ScenarioSpec {
        let mut s = ScenarioSpec::prototype(45.0, Spring::Firm, 3.1);
        edit(&mut s);
        s
    }

    #[test]
    fn the_1d_engine_refuses_a_3d_field_naming_it() {
        let cases: [(Edit, &str); 6] = [
            (|s| s.entry.tilt_deg = Some(20.0), "entry.tilt_deg: 20"),
            (
                |s| s.entry.sideways_speed = Some(1.0),
                "entry.sideways_speed: 1",
            ),
            (
                |s| s.projectile.bending_stiffness = Some(5.0),
                "projectile.bending_stiffness: 5",
            ),
            (
                |s| s.projectile.bending_damping = Some(0.1),
                "projectile.bending_damping: 0.1",
            ),
            (
                |s| s.nose.cross_flow_drag = Some(1.0),
                "nose.cross_flow_drag: 1",
            ),
            (|s| s.run.rapier_dt = Some(2e-5), "run.rapier_dt: 2e-5"),
        ];
        for (edit, says) in cases {
            let s = spec(edit);
            let e = s.build().unwrap_err().to_string();
            assert!(e.contains(says), "{e}");
            assert!(
                e.contains("needs engine = \"rapier\"") && !e.contains('\n'),
                "{e}"
            );
            // The rapier engine takes each (a damping alone it refuses for another reason).
            let r = s.build_for(Engine::Rapier).err().map(|e| e.to_string());
            assert!(!r.unwrap_or_default().contains("needs engine"), "{says}");
        }
        // Its default is no 3-D request: the 1-D engine takes it.
        let s = spec(|s| s.entry.tilt_deg = Some(0.0));
        assert!(s.build().is_ok());
    }

    #[test]
    fn the_rapier_engine_checks_the_3d_fields() {
        let r = |edit: fn(&mut ScenarioSpec)| spec(edit).build_for(Engine::Rapier);
        let e = r(|s| s.entry.tilt_deg = Some(61.0))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("entry.tilt_deg: 61") && e.contains("[0, 60]"),
            "{e}"
        );
        // A 45 deg cone tilted 45 deg lands on its flank.
        let e = r(|s| s.entry.tilt_deg = Some(45.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("below 90 - beta = 45 deg"), "{e}");
        let e = r(|s| s.projectile.bending_damping = Some(0.1))
            .unwrap_err()
            .to_string();
        assert!(e.contains("only with projectile.bending_stiffness"), "{e}");
        let e = r(|s| {
            s.projectile.spring = Some("rigid".into());
            s.projectile.bending_stiffness = Some(5.0);
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains("absent for a rigid projectile"), "{e}");
        let e = r(|s| s.run.rapier_dt = Some(0.0)).unwrap_err().to_string();
        assert!(e.contains("run.rapier_dt"), "{e}");
        let t = r(|s| {
            s.projectile.bending_stiffness = Some(5.0);
            s.entry.tilt_deg = Some(20.0);
        })
        .unwrap()
        .three_d;
        assert_eq!((t.bending, t.tilt_deg), (Some((5.0, 0.0)), 20.0));
        assert_eq!(Engine::parse(" Rapier").unwrap(), Engine::Rapier);
        assert_eq!(Engine::default().name(), "1d");
        assert!(
            Engine::parse("3d")
                .unwrap_err()
                .to_string()
                .contains("one of 1d, rapier")
        );
    }

    #[test]
    fn a_scenario_gives_the_value_of_each_3d_field_it_was_built_with() {
        let sc = spec(|s| {
            s.entry.tilt_deg = Some(12.0);
            s.entry.sideways_speed = Some(0.5);
            s.projectile.bending_stiffness = Some(20.0);
            s.nose.cross_flow_drag = Some(1.0);
            s.run.rapier_dt = Some(2e-5);
        })
        .build_for(Engine::Rapier)
        .unwrap();
        let got: Vec<Option<f64>> = THREE_D.iter().map(|q| sc.three_d.value(q)).collect();
        let damping = BENDING_DAMPING.default_value();
        let want = [12.0, 0.5, 20.0, damping, 1.0, 2e-5].map(Some);
        assert_eq!(got, want);
        // Links locked in bending have no bending values; a 1-D field is no 3-D field.
        let locked = spec(|_| {}).build_for(Engine::Rapier).unwrap().three_d;
        assert_eq!(locked.value(&BENDING_STIFFNESS), None);
        assert_eq!(locked.value(&TILT), Some(0.0));
        assert_eq!(locked.value(&DURATION), None);
    }
}

#[cfg(test)]
mod step_tests {
    use super::*;
    use crate::paper::presets::Spring;

    #[test]
    fn a_rapier_drop_of_more_steps_than_samples_is_refused_with_the_scenario() {
        let with = |max_samples: f64| {
            let mut s = ScenarioSpec::prototype(45.0, Spring::Firm, 3.1);
            s.run.duration = 0.03;
            s.run.max_samples = max_samples;
            s
        };
        // 3000 steps of the default 1e-5 s.
        let e = with(1000.0)
            .build_for(Engine::Rapier)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("invalid run.rapier_dt: 1e-5 s") && e.contains("raise run.max_samples"),
            "{e}"
        );
        assert!(with(4000.0).build_for(Engine::Rapier).is_ok());
        // The 1-D model samples nothing unless asked: no such bound.
        assert!(with(1000.0).build_for(Engine::OneD).is_ok());
    }
}
