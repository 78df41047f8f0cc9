//! The command-line front end: the subcommands (`commands/`, one file per subcommand), the flags
//! they share (the drop's flags and the one table of scenario fields to flags), and how the
//! binary reports an error (in one line; output itself goes through the `output` wing).
//!
//! A new command: a file in `commands/` with its `Args` and `run`, one variant in
//! [`command_line`]'s `Command`. It computes through the `study` wing, draws through the
//! `figures` wing and packages through the `package` wing; it adds no physics of its own.

pub mod command_line;
pub mod commands;
pub mod drop_args;
pub mod flags;
pub mod neck_study;
pub mod report;

pub use command_line::main;
