//! FMU building: the archive of either FMI version ([`archive`], its layouts as data in
//! [`layout`]), which shared library it ships ([`library`]) and whether that library is portable
//! ([`portable`], [`check`]).
//!
//! A new FMI version: one more [`layout::Layout`] in [`layout`]; the archive, the library and
//! the checks are version-neutral.

pub mod archive;
pub mod check;
pub mod layout;
pub mod library;
pub mod portable;
