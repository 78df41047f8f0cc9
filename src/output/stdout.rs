//! Everything `gannet` prints goes through here: a reader that closes the pipe early
//! (`gannet paper | head`) ends the command quietly instead of a panic.

use std::io::Write;

use anyhow::{Result, anyhow};

/// Write `text` to stdout; a closed pipe (`gannet paper | head`) is not an error.
pub fn print(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(anyhow!(ClosedPipe)),
        Err(e) => Err(anyhow!("writing to stdout: {e}")),
    }
}

/// The reader of stdout went away: stop quietly.
#[derive(Debug)]
pub struct ClosedPipe;

impl std::fmt::Display for ClosedPipe {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "stdout closed")
    }
}

impl std::error::Error for ClosedPipe {}

/// Print a line to stdout (see [`fn@crate::output::stdout::print`]).
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::output::stdout::print(&format!("{}\n", format_args!($($arg)*)))?
    };
}
