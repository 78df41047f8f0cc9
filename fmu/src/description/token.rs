//! The GUID (FMI 2.0) or instantiation token (FMI 3.0) that ties a description to this binary.

use sha2::{Digest, Sha256};

use super::fmi2::Fmi2;
use super::writer::render;
use crate::model::ModelInfo;

/// The GUID: the model's identifier, its segment count when it has one, and a hash of the
/// whole FMI 2.0 description (same FMU, same GUID; any change, a new one). The binary
/// recomputes it at instantiation to check that description and binary belong together.
pub fn guid(info: &ModelInfo, segments: Option<usize>) -> String {
    let digest = Sha256::digest(render::<Fmi2>(info, "").as_bytes());
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let n = segments.map_or(String::new(), |n| format!("-N{n}"));
    format!("{{gannet-{}{n}-{hex}}}", info.identifier)
}
