//! Errors as the `gannet` CLI and the examples report them: one line on stderr, exit code 2.
//! clap's usage errors are folded into that line too (its message, its tip and where the help
//! is), so that every refusal of bad input reads the same.

use std::io::Write;
use std::process::ExitCode;

/// An error as one line on stderr, exit code 2: the lines of `message` joined (a closed stderr
/// is ignored: nothing else could report it).
pub fn error(message: &str) -> ExitCode {
    let _ = writeln!(std::io::stderr(), "error: {}", one_line(message));
    ExitCode::from(2)
}

/// The lines of `message` joined into one, as [`error`] prints it (and the Python package
/// raises it).
pub fn one_line(message: &str) -> String {
    let mut line = String::new();
    for l in message.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if !line.is_empty() {
            line += if line.ends_with(':') { " " } else { "; " };
        }
        line += l;
    }
    line
}

/// clap's usage error `e` for the command `cmd` in one line (exit code 2): its message, its tip,
/// and where the help is (the subcommand's, when the command line names one). Help and version
/// are printed as clap prints them, exit code 0.
pub fn usage_error(e: clap::Error, cmd: &clap::Command) -> ExitCode {
    match usage_line(&e, cmd, std::env::args().nth(1).as_deref()) {
        Some(line) => error(&line),
        None => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
    }
}

/// The one line [`usage_error`] prints for clap's error `e` on the command line whose first
/// argument is `first` (the subcommand's help is named when it names one); `None` for help and
/// version, which are not errors.
pub fn usage_line(e: &clap::Error, cmd: &clap::Command, first: Option<&str>) -> Option<String> {
    use clap::error::ErrorKind;
    let name = cmd.get_name();
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => return None,
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let subs: Vec<&str> = cmd
                .get_subcommands()
                .map(clap::Command::get_name)
                .filter(|s| *s != "help")
                .collect();
            let list = match subs.split_last() {
                Some((last, [])) => last.to_string(),
                Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
                None => "one".to_string(),
            };
            return Some(format!(
                "a subcommand is needed: {list} (see {name} --help)"
            ));
        }
        _ => {}
    }
    let text = e.render().to_string();
    let mut parts = vec![];
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if !line.starts_with("Usage: ") && !line.starts_with("For more information") {
            let line = line.strip_prefix("error: ").unwrap_or(line);
            parts.push(line.strip_prefix("tip: ").unwrap_or(line).to_string());
        }
    }
    let sub = first.filter(|a| cmd.get_subcommands().any(|c| c.get_name() == *a));
    let help = match sub {
        Some(s) => format!("{name} {s} --help"),
        None => format!("{name} --help"),
    };
    Some(one_line(&format!("{} (see {help})", parts.join("\n"))))
}

/// A command-line program's `main`: parse `A` (a usage error in one line), run it (an error in
/// one line), exit code 0, or 2 on either error. The examples share it with the same rules as the
/// `gannet` binary.
pub fn main<A: clap::Parser>(run: impl FnOnce(A) -> anyhow::Result<()>) -> ExitCode {
    let a = match A::try_parse() {
        Ok(a) => a,
        Err(e) => return usage_error(e, &A::command()),
    };
    match run(a) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => error(&format!("{e:#}")),
    }
}
