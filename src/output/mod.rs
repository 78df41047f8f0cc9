//! Where output goes, at the bottom of the house: the checks of the paths a user names for
//! output (a missing folder, a file where a folder should be, named with the flag), and printing
//! to stdout that stops quietly on a closed pipe. Every other wing may use it; it uses none.

pub mod paths;
pub mod stdout;
