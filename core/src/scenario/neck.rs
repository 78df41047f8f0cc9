//! A neck described as a designer varies it (`[projectile.neck]` in a scenario): the number of
//! segments, the rear body's and the head's masses, the neck's total mass and how it is spread,
//! and its stiffness and damping as the whole neck's (its links in series, docs/model.md section 4) with a
//! profile along it, or per link.
//!
//! ```toml
//! [projectile.neck]
//! segments = 8                   # N: rear body, N - 2 neck segments, the head (nose)
//! mass = 0.040                   # kg, the N - 2 neck segments together
//! mass_profile = "uniform"       # or { linear = 0.5 } or { geometric = 0.8 } or [weights]
//! stiffness = 8160               # N/m, the whole neck's (links in series); or one per link
//! stiffness_profile = { linear = 2.0 }  # the last link twice the first
//! damping = 10                   # N s/m, likewise
//! # body_mass and head_mass default to the paper's prototype for nose.beta_deg
//! ```

use serde::{Deserialize, Serialize};

use crate::declare::error::Result;
use crate::declare::parameters::MASS;
use crate::declare::parameters::{
    HEAD_MASS, NECK_DAMPING, NECK_MASS, NECK_SEGMENTS, NECK_STIFFNESS, PROFILE_RATIO, REAR_MASS,
};
use crate::declare::quantity::{Quantity, number};
use crate::model::chain::Chain;
use crate::paper::presets::{self, Spring};
use crate::scenario::per_link::PerLink;

/// How a total is spread along the neck: relative weights from the rear to the head.
///
/// Read from `"uniform"`, `{ linear = r }`, `{ geometric = r }` or a list of numbers; anything
/// else is refused with the word or key that was given and the four forms allowed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Profile {
    /// `"uniform"` (every element alike; the only word allowed).
    Named(String),
    /// `{ linear = r }`: weights rising linearly from 1 at the rear to `r` at the head.
    /// `{ geometric = r }`: each weight `r` times the one behind it.
    Shaped(Shape),
    /// `[w_1, w_2, ..]`: one weight per element.
    Weights(Vec<f64>),
}

/// The shaped profiles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    Linear(f64),
    Geometric(f64),
}

/// The forms a profile takes, for errors.
const PROFILE_FORMS: &str =
    "\"uniform\", { linear = r }, { geometric = r } or a list of weights [w_1, w_2, ..]";

impl<'de> Deserialize<'de> for Profile {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use serde::de::Error as _;
        let bad = |what: String| D::Error::custom(format!("{what}: expected {PROFILE_FORMS}"));
        let number = |v: &toml::Value| match v {
            toml::Value::Float(x) => Some(*x),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        match toml::Value::deserialize(d)? {
            // The word is checked where the profile is used, with the field's name.
            toml::Value::String(s) => Ok(Profile::Named(s)),
            toml::Value::Array(a) => a
                .iter()
                .map(number)
                .collect::<Option<Vec<f64>>>()
                .map(Profile::Weights)
                .ok_or_else(|| bad("a list with an element that is not a number".into())),
            toml::Value::Table(t) => {
                let mut it = t.iter();
                match (it.next(), it.next()) {
                    (Some((k, v)), None) => {
                        let r = number(v).ok_or_else(|| bad(format!("{k} = {v}, not a number")))?;
                        match k.as_str() {
                            "linear" => Ok(Profile::Shaped(Shape::Linear(r))),
                            "geometric" => Ok(Profile::Shaped(Shape::Geometric(r))),
                            _ => Err(bad(format!("unknown profile `{k}`"))),
                        }
                    }
                    _ => Err(bad(format!(
                        "a table of {} keys ({})",
                        t.len(),
                        t.keys().cloned().collect::<Vec<_>>().join(", ")
                    ))),
                }
            }
            other => Err(bad(format!("{other}"))),
        }
    }
}

impl Default for Profile {
    fn default() -> Self {
        Profile::Named("uniform".into())
    }
}

impl Profile {
    /// `n` positive weights, rear first; the error names `field`.
    pub fn weights(&self, field: &'static Quantity, n: usize) -> Result<Vec<f64>> {
        let ramp = |f: &dyn Fn(f64) -> f64| -> Vec<f64> {
            (0..n)
                .map(|j| {
                    f(if n > 1 {
                        j as f64 / (n - 1) as f64
                    } else {
                        0.0
                    })
                })
                .collect()
        };
        let w = match self {
            Profile::Named(s) if s == "uniform" => vec![1.0; n],
            Profile::Named(s) => {
                return Err(field.invalid(
                    None,
                    format!("{s:?}"),
                    "\"uniform\", { linear = r }, { geometric = r } or a list of weights",
                ));
            }
            Profile::Shaped(Shape::Linear(r)) => {
                let r = PROFILE_RATIO.check(*r)?;
                ramp(&|x| 1.0 + (r - 1.0) * x)
            }
            Profile::Shaped(Shape::Geometric(r)) => {
                let r = PROFILE_RATIO.check(*r)?;
                (0..n).map(|j| r.powi(j as i32)).collect()
            }
            Profile::Weights(w) => {
                if w.len() != n {
                    return Err(field.invalid(
                        None,
                        format!("{} weights", w.len()),
                        format!("{n} weights, one per element"),
                    ));
                }
                for (i, &x) in w.iter().enumerate() {
                    PROFILE_RATIO.check_at(Some(i), x)?;
                }
                w.clone()
            }
        };
        Ok(w)
    }
}

/// `[projectile.neck]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NeckSpec {
    /// N, with the rear body and the head.
    pub segments: usize,
    /// The rear body (kg); the paper's body and firm spring by default.
    pub body_mass: Option<f64>,
    /// The head, the nose (kg); the paper's cone and bearing for `nose.beta_deg` by default.
    pub head_mass: Option<f64>,
    /// The N - 2 segments between them together (kg).
    #[serde(default)]
    pub mass: f64,
    #[serde(default)]
    pub mass_profile: Profile,
    /// The whole neck's stiffness (N/m, its links in series), or one per link.
    pub stiffness: PerLink,
    #[serde(default)]
    pub stiffness_profile: Profile,
    /// The whole neck's damping (N s/m, its links in series), or one per link; none by default.
    pub damping: Option<PerLink>,
    #[serde(default)]
    pub damping_profile: Profile,
}

impl NeckSpec {
    /// The paper's firm prototype for `beta_deg` with a neck of `segments` segments and `mass`
    /// kg, the firm spring and the paper's damper shared uniformly: [`presets::neck`].
    pub fn uniform(segments: usize, mass: f64) -> Self {
        NeckSpec {
            segments,
            body_mass: None,
            head_mass: None,
            mass,
            mass_profile: Profile::default(),
            stiffness: PerLink::All(8160.0),
            stiffness_profile: Profile::default(),
            damping: Some(PerLink::All(presets::PAPER_DAMPING)),
            damping_profile: Profile::default(),
        }
    }

    /// The masses of the N - 2 = `inner` segments between body and head: `mass` spread by
    /// its profile, each within a segment's range (else the neck mass is named).
    fn neck_masses(&self, inner: usize) -> Result<Vec<f64>> {
        NECK_MASS.check(self.mass)?;
        if inner == 0 && self.mass != 0.0 {
            return Err(NECK_MASS.invalid(
                None,
                number(self.mass),
                "none for a neck of N = 2 (no segment between body and head to carry it): leave it out, or give N >= 3",
            ));
        }
        if inner == 0 {
            return Ok(vec![]);
        }
        let w = self.mass_profile.weights(&NECK_MASS, inner)?;
        let sum: f64 = w.iter().sum();
        let each: Vec<f64> = w.iter().map(|x| self.mass * x / sum).collect();
        // A segment's mass is the neck's share: a neck too light is the neck mass's fault.
        if let Some(m) = each.iter().find(|m| !MASS.range.contains(**m)) {
            return Err(NECK_MASS.invalid(
                None,
                number(self.mass),
                format!(
                    "a mass whose share on each of the N - 2 = {inner} neck segments lies in projectile.masses's {} kg (here {} kg)",
                    MASS.range.interval(),
                    number(*m)
                ),
            ));
        }
        Ok(each)
    }

    /// The chain of this design for a nose of `beta_deg`.
    pub fn chain(&self, beta_deg: f64) -> Result<Chain> {
        let n = NECK_SEGMENTS.check(self.segments as f64)? as usize;
        let links = n - 1;
        let proto = presets::prototype(beta_deg, Spring::Firm, presets::PAPER_DAMPING);
        let (body, head) = match (self.body_mass, self.head_mass) {
            (Some(b), Some(h)) => (b, h),
            (b, h) => {
                let p = proto?;
                (b.unwrap_or(p.masses[0]), h.unwrap_or(p.masses[1]))
            }
        };
        let in_series = |q: &'static Quantity, total: &PerLink, profile: &Profile| match total {
            PerLink::All(k) => {
                let k = q.check(*k)?;
                let w = profile.weights(q, links)?;
                // k_j = k w_j sum(1/w): the links in series are k again.
                let inv: f64 = w.iter().map(|x| 1.0 / x).sum();
                Ok(w.iter().map(|x| k * x * inv).collect())
            }
            PerLink::Each(v) => {
                if v.len() != links {
                    return Err(q.invalid(
                        None,
                        format!("{} values", v.len()),
                        format!("one value (the whole neck's) or N - 1 = {links}, one per link"),
                    ));
                }
                Ok(v.clone())
            }
        };
        let stiffness = in_series(&NECK_STIFFNESS, &self.stiffness, &self.stiffness_profile)?;
        let damping = match &self.damping {
            Some(c) => in_series(&NECK_DAMPING, c, &self.damping_profile)?,
            None => vec![0.0; links],
        };
        // The links first: a neck whose links are wrong says so before its masses.
        let mut masses = vec![REAR_MASS.check(body)?];
        masses.extend(self.neck_masses(n - 2)?);
        masses.push(HEAD_MASS.check(head)?);
        let chain = Chain {
            masses,
            stiffness,
            damping,
        };
        chain.validate()?;
        Ok(chain)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn neck(text: &str) -> Result<Chain> {
        let spec: NeckSpec =
            toml::from_str(text).map_err(|e| crate::Error::Parse(e.to_string()))?;
        spec.chain(60.0)
    }

    #[test]
    fn a_uniform_neck_is_the_presets_neck() {
        let c = NeckSpec::uniform(6, 0.04).chain(60.0).unwrap();
        assert_eq!(c, presets::neck(60.0, Spring::Firm, 10.0, 6, 0.04).unwrap());
    }

    #[test]
    fn profiles_spread_the_totals_and_keep_the_series_stiffness() {
        let c = neck(
            "segments = 5\nmass = 0.03\nmass_profile = { linear = 2.0 }\nstiffness = 1000\nstiffness_profile = { geometric = 2.0 }\ndamping = [1, 2, 3, 4]\n",
        )
        .unwrap();
        // Neck masses 1 : 1.5 : 2 of 30 g.
        assert!(
            (c.masses[1] - 0.03 / 4.5).abs() < 1e-15
                && (c.masses[3] - 0.03 * 2.0 / 4.5).abs() < 1e-15
        );
        // Links 1 : 2 : 4 : 8, in series 1000 N/m.
        let series = 1.0 / c.stiffness.iter().map(|k| 1.0 / k).sum::<f64>();
        assert!((series - 1000.0).abs() < 1e-9, "{series}");
        assert!((c.stiffness[3] / c.stiffness[0] - 8.0).abs() < 1e-12);
        assert_eq!(c.damping, vec![1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn every_bad_field_is_named() {
        for (text, needle) in [
            (
                "segments = 1\nstiffness = 1000\n",
                "projectile.neck.segments",
            ),
            (
                "segments = 4\nmass = -1\nstiffness = 1000\n",
                "projectile.neck.mass",
            ),
            (
                "segments = 4\nstiffness = -5\n",
                "projectile.neck.stiffness",
            ),
            (
                "segments = 4\nstiffness = [1, 2]\n",
                "projectile.neck.stiffness",
            ),
            (
                "segments = 4\nstiffness = 1\nstiffness_profile = \"wavy\"\n",
                "wavy",
            ),
            (
                "segments = 4\nstiffness = 1\nstiffness_profile = { linear = -2 }\n",
                "projectile.neck.profile",
            ),
            (
                "segments = 4\nstiffness = 1\nbody_mass = 0\n",
                "projectile.neck.body_mass",
            ),
            // Issue 18: the neck's mass is named, not the chain's masses it becomes.
            ("segments = 2\nstiffness = 1\nmass = 0.05\n", "N = 2"),
            ("segments = 4\nstiffness = 1\n", "projectile.neck.mass: 0"),
        ] {
            let e = neck(text).unwrap_err().to_string();
            assert!(e.contains(needle), "{text}: {e}");
        }
    }
}
