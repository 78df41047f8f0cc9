//! FMU building: the archive of either FMI version ([`archive`], its layouts as data in
//! [`layout`]), which shared library it ships ([`library`]) and whether that library is portable
//! ([`portable`], [`check`]); the other platforms as data ([`platform`]), their libraries
//! cross-built ([`cross`]) and checked as files, macOS's joined into one universal file
//! ([`binary`]).
//!
//! A new FMI version: one more [`layout::Layout`] in [`layout`]; the archive, the library and
//! the checks are version-neutral.

pub mod archive;
pub mod binary;
pub mod check;
pub mod cross;
pub mod layout;
pub mod library;
pub mod platform;
pub mod portable;
