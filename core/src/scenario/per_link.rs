//! A value given for every link at once or one per link (`stiffness = 5000` or
//! `stiffness = [5000, 6000]`), as the scenario's projectile and neck take it.

use serde::{Deserialize, Serialize};

/// One number for every link, or one per link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PerLink {
    All(f64),
    Each(Vec<f64>),
}

impl PerLink {
    /// The value of each of `links` links.
    pub(super) fn expand(&self, links: usize) -> Vec<f64> {
        match self {
            PerLink::All(v) => vec![*v; links],
            PerLink::Each(v) => v.clone(),
        }
    }
}
