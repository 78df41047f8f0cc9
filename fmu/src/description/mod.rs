//! modelDescription.xml and documentation/index.html, generated from a model's declaration
//! ([`crate::model`]) for either FMI version.
//!
//! Written by hand: `fmi-schema` 0.8 writes FMI 2.0 XML out of the XSD's element order and
//! drops unit/min/max, and the format is small. One writer (`writer.rs`) lays out what both
//! versions share; [`fmi2`] and [`fmi3`] hold what each writes its own way, [`xml`] the pieces
//! both write alike, [`token`] the GUID that ties a description to this binary,
//! [`mod@documentation`] the HTML page. A new element of both descriptions goes into the writer or
//! [`xml`]; one that only a version has, into that version's file.

pub mod documentation;
pub mod fmi2;
pub mod fmi3;
pub mod token;
mod version;
mod writer;
pub mod xml;

pub use documentation::{MODEL_DOC, PAPER, documentation, documentation_of};
pub use token::guid;
pub use version::FmiVersion;

use crate::model::ModelInfo;

/// modelDescription.xml of FMI `version` for the model `info` (of `segments` segments, for the
/// projectile).
pub fn write(version: FmiVersion, info: &ModelInfo, segments: Option<usize>) -> String {
    let token = guid(info, segments);
    match version {
        FmiVersion::Fmi2 => writer::render::<fmi2::Fmi2>(info, &token),
        FmiVersion::Fmi3 => writer::render::<fmi3::Fmi3>(info, &token),
    }
}

/// modelDescription.xml for FMI 2.0 (the earlier path of [`write()`] for [`FmiVersion::Fmi2`]).
pub fn model_description(info: &ModelInfo, segments: Option<usize>) -> String {
    write(FmiVersion::Fmi2, info, segments)
}

/// modelDescription.xml for FMI 3.0 (the earlier path of [`write()`] for [`FmiVersion::Fmi3`]).
pub fn model_description3(info: &ModelInfo, segments: Option<usize>) -> String {
    write(FmiVersion::Fmi3, info, segments)
}
