//! `gannet`: the water-entry force law of the paper, reproduced and swept. The command line
//! lives in the library's [`gannet::cli`] wing; this is only its door.

use std::process::ExitCode;

fn main() -> ExitCode {
    gannet::cli::main()
}
