//! The paper's prototypes as chains (Tables 1 and 2; docs/model.md section 6): the springs, the
//! cone masses between the paper's angles, the prototypes and the necks made up from them. The
//! measured numbers themselves are in [`super::prototypes`], re-exported here.

use serde::{Deserialize, Serialize};

use crate::declare::error::{Result, invalid};
use crate::declare::parameters::{BETA, DAMPING, STIFFNESS};
use crate::model::chain::Chain;
pub use crate::paper::prototypes::{
    BEARING_MASS, BODY_MASS, CONE_ANGLES, CONE_MASSES, IMPACT_SPEEDS, NECK_SEGMENT_MASS,
    PAPER_DAMPING, RIGID_PIECE_MASS,
};

/// The coupling between nose and body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Spring {
    /// No spring: one rigid body.
    Rigid,
    /// 8.16 N/mm, 4.0 g (Errata E5).
    Firm,
    /// 1.74 N/mm, 1.5 g (Errata E5).
    Soft,
    /// A custom stiffness (N/m); the spring weighs as the firm one (4.0 g).
    Custom(f64),
}

impl Spring {
    /// Stiffness (N/m) and the spring's own mass (kg), carried by the rear body.
    pub fn stiffness_and_mass(&self) -> Option<(f64, f64)> {
        match *self {
            Spring::Rigid => None,
            Spring::Firm => Some((8160.0, 0.0040)),
            Spring::Soft => Some((1740.0, 0.0015)),
            Spring::Custom(k) => Some((k, 0.0040)),
        }
    }

    /// Parse `rigid`, `firm`, `soft` or a stiffness in N/m.
    pub fn parse(field: &str, s: &str) -> Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "rigid" => Ok(Spring::Rigid),
            "firm" => Ok(Spring::Firm),
            "soft" => Ok(Spring::Soft),
            other => match other.parse::<f64>() {
                Ok(k) if STIFFNESS.range.contains(k) => Ok(Spring::Custom(k)),
                _ => Err(invalid(
                    field,
                    format!("{s:?}"),
                    format!(
                        "rigid, firm, soft or a stiffness in N/m in {}",
                        STIFFNESS.range.interval()
                    ),
                )),
            },
        }
    }

    /// In words, with its stiffness: `rigid`, `firm spring (8160 N/m)`, `5000 N/m spring`.
    pub fn describe(&self) -> String {
        let unit = STIFFNESS.unit;
        match (self, self.stiffness_and_mass()) {
            (Spring::Custom(k), _) => {
                format!("{} {unit} spring", crate::declare::quantity::number(*k))
            }
            (_, Some((k, _))) => format!("{} spring ({k} {unit})", self.label()),
            (_, None) => self.label(),
        }
    }

    /// The paper's spring of stiffness `k` (N/m), else a custom one: how an FMU, given only
    /// the stiffness, finds the spring's mass.
    pub fn from_stiffness(k: f64) -> Spring {
        [Spring::Firm, Spring::Soft]
            .into_iter()
            .find(|s| {
                s.stiffness_and_mass()
                    .is_some_and(|(ks, _)| (k - ks).abs() <= 1e-12 * ks)
            })
            .unwrap_or(Spring::Custom(k))
    }

    pub fn label(&self) -> String {
        match self {
            Spring::Rigid => "rigid".into(),
            Spring::Firm => "firm".into(),
            Spring::Soft => "soft".into(),
            Spring::Custom(k) => format!("{k}"),
        }
    }
}

/// The cone mass (kg) of the prototype with half-angle `beta_deg` (Table 1).
///
/// Between the paper's angles it is interpolated linearly (for design sweeps); outside
/// 10..80 degrees there is no prototype and this is an error.
pub fn cone_mass(beta_deg: f64) -> Result<f64> {
    let (lo, hi) = (CONE_ANGLES[0], CONE_ANGLES[CONE_ANGLES.len() - 1]);
    if !(beta_deg.is_finite() && (lo..=hi).contains(&beta_deg)) {
        return Err(BETA.invalid(
            None,
            beta_deg,
            format!("[{lo}, {hi}] degrees for a paper prototype (give the masses for other cones)"),
        ));
    }
    let i = CONE_ANGLES
        .iter()
        .rposition(|&b| b <= beta_deg)
        .unwrap_or(0);
    if i + 1 == CONE_ANGLES.len() || CONE_ANGLES[i] == beta_deg {
        return Ok(CONE_MASSES[i]);
    }
    let w = (beta_deg - CONE_ANGLES[i]) / (CONE_ANGLES[i + 1] - CONE_ANGLES[i]);
    Ok(CONE_MASSES[i] + w * (CONE_MASSES[i + 1] - CONE_MASSES[i]))
}

/// The paper's prototype chain for a cone and a spring (docs/model.md section 6):
/// rigid `M = body + rigid piece + cone + bearing`; sprung `m1 = body + spring`,
/// `m2 = cone + bearing`, damper `damping` (N s/m).
pub fn prototype(beta_deg: f64, spring: Spring, damping: f64) -> Result<Chain> {
    let cone = cone_mass(beta_deg)?;
    DAMPING.check(damping)?;
    Ok(match spring.stiffness_and_mass() {
        None => Chain::rigid(BODY_MASS + RIGID_PIECE_MASS + cone + BEARING_MASS),
        Some((k, ms)) => Chain {
            masses: vec![BODY_MASS + ms, cone + BEARING_MASS],
            stiffness: vec![k],
            damping: vec![damping],
        },
    })
}

/// A neck of `segments` (>= 2) between the paper's rear body and nose for `beta_deg` and `spring`
/// (docs/model.md section 4): `neck_mass` shared evenly over the N - 2 segments between them, the spring and the
/// damper `damping` shared in series over the N - 1 links (each link N - 1 times stiffer and
/// more damped, so that the chain's static stiffness and damping stay the prototype's). For
/// N = 2 it is the prototype itself.
pub fn neck(
    beta_deg: f64,
    spring: Spring,
    damping: f64,
    segments: usize,
    neck_mass: f64,
) -> Result<Chain> {
    if segments < 2 || spring == Spring::Rigid {
        return Err(invalid(
            "projectile.segments",
            format!("{segments} with a {} spring", spring.label()),
            "at least 2 segments joined by a spring",
        ));
    }
    let proto = prototype(beta_deg, spring, damping)?;
    let inner = segments - 2;
    let mut masses = vec![proto.masses[0]];
    if inner > 0 {
        crate::declare::parameters::MASS.check(neck_mass / inner as f64)?;
        masses.extend(std::iter::repeat_n(neck_mass / inner as f64, inner));
    }
    masses.push(proto.masses[1]);
    let links = (segments - 1) as f64;
    Ok(Chain {
        masses,
        stiffness: vec![proto.stiffness[0] * links; segments - 1],
        damping: vec![proto.damping[0] * links; segments - 1],
    })
}

/// The masses of the paper's prototype for cone `beta_deg` as a chain of `stiffness.len() + 1`
/// segments joined by links of `stiffness` (N/m): one segment is the rigid prototype; two are
/// the prototype with the spring of that stiffness ([`Spring::from_stiffness`]: the firm or soft
/// spring, else a custom spring weighing as the firm one); more are a [`neck`] of
/// [`NECK_SEGMENT_MASS`] segments whose links in series have that stiffness.
pub fn prototype_masses(beta_deg: f64, stiffness: &[f64]) -> Result<Vec<f64>> {
    let n = stiffness.len() + 1;
    if n == 1 {
        return Ok(prototype(beta_deg, Spring::Rigid, PAPER_DAMPING)?.masses);
    }
    let series = 1.0 / stiffness.iter().map(|k| 1.0 / k).sum::<f64>();
    let spring = Spring::from_stiffness(series);
    let neck_mass = NECK_SEGMENT_MASS * (n - 2) as f64;
    Ok(neck(beta_deg, spring, PAPER_DAMPING, n, neck_mass)?.masses)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prototypes_add_up_as_spec_5_says() {
        let r = prototype(60.0, Spring::Rigid, 10.0).unwrap();
        assert!((r.masses[0] - (0.5228 + 0.0025 + 0.0300 + 0.03428)).abs() < 1e-15);
        let f = prototype(60.0, Spring::Firm, 10.0).unwrap();
        assert_eq!(f.masses, vec![0.5228 + 0.004, 0.03 + 0.03428]);
        assert_eq!(f.stiffness, vec![8160.0]);
        let s = prototype(80.0, Spring::Soft, 10.0).unwrap();
        assert_eq!(s.stiffness, vec![1740.0]);
        assert_eq!(s.masses[1], 0.0257 + 0.03428);
    }

    #[test]
    fn cone_mass_interpolates_between_prototypes_only() {
        assert_eq!(cone_mass(45.0).unwrap(), 0.0301);
        assert!((cone_mass(55.0).unwrap() - 0.03035).abs() < 1e-12);
        let e = cone_mass(85.0).unwrap_err().to_string();
        assert!(e.contains("nose.beta_deg") && e.contains("85"), "{e}");
    }

    #[test]
    fn a_neck_keeps_the_prototype_at_its_ends_and_its_static_stiffness() {
        let c = neck(60.0, Spring::Firm, 10.0, 5, 0.03).unwrap();
        let p = prototype(60.0, Spring::Firm, 10.0).unwrap();
        assert_eq!(c.masses, vec![p.masses[0], 0.01, 0.01, 0.01, p.masses[1]]);
        // Four links in series, each 4 k: the static stiffness is k again.
        let series = 1.0 / c.stiffness.iter().map(|k| 1.0 / k).sum::<f64>();
        assert!((series - 8160.0).abs() < 1e-9);
        assert_eq!(neck(60.0, Spring::Firm, 10.0, 2, 0.0).unwrap(), p);
        assert!(neck(60.0, Spring::Rigid, 10.0, 3, 0.01).is_err());
    }

    #[test]
    fn prototype_masses_follow_the_cone_and_the_spring() {
        let m = |beta: f64, k: &[f64]| prototype_masses(beta, k).unwrap();
        assert_eq!(
            m(80.0, &[]),
            prototype(80.0, Spring::Rigid, 10.0).unwrap().masses
        );
        assert_eq!(
            m(80.0, &[8160.0]),
            prototype(80.0, Spring::Firm, 10.0).unwrap().masses
        );
        assert_eq!(
            m(25.0, &[1740.0]),
            prototype(25.0, Spring::Soft, 10.0).unwrap().masses
        );
        // A custom stiffness weighs as the firm spring; a neck keeps its ends.
        assert_eq!(
            m(60.0, &[5000.0]),
            prototype(60.0, Spring::Firm, 10.0).unwrap().masses
        );
        let soft = prototype(45.0, Spring::Soft, 10.0).unwrap().masses;
        let neck = m(45.0, &[3.0 * 1740.0; 3]);
        assert_eq!(neck, vec![soft[0], 0.01, 0.01, soft[1]]);
        assert!(prototype_masses(85.0, &[8160.0]).is_err());
    }

    #[test]
    fn springs_say_their_stiffness() {
        assert_eq!(Spring::Firm.describe(), "firm spring (8160 N/m)");
        assert_eq!(Spring::Custom(5000.0).describe(), "5000 N/m spring");
        assert_eq!(Spring::Rigid.describe(), "rigid");
        assert_eq!(Spring::from_stiffness(1740.0), Spring::Soft);
        assert_eq!(Spring::from_stiffness(8160.0 * 3.0 / 3.0), Spring::Firm);
        assert_eq!(Spring::from_stiffness(5000.0), Spring::Custom(5000.0));
    }

    #[test]
    fn springs_parse() {
        assert_eq!(Spring::parse("s", "Firm").unwrap(), Spring::Firm);
        assert_eq!(Spring::parse("s", "5000").unwrap(), Spring::Custom(5000.0));
        assert!(
            Spring::parse("--spring", "bouncy")
                .unwrap_err()
                .to_string()
                .contains("--spring")
        );
        assert!(Spring::parse("--spring", "-3").is_err());
    }
}
