//! The invariants every harness checks, whatever it drives: a broken one panics, which is the
//! finding libFuzzer reports and the replay test fails on.

/// A refusal as a user reads it: one line, not empty.
pub fn one_line(what: &str, message: &str) {
    assert!(!message.trim().is_empty(), "{what}: an empty error");
    assert!(
        !message.contains('\n'),
        "{what}: an error of several lines: {message:?}"
    );
}

/// Every value of an accepted result finite.
pub fn finite(what: &str, values: &[f64]) {
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        panic!("{what}: value {i} of {} is {v}", values.len());
    }
}

/// The fuzzer's bytes as text, if they are UTF-8 (the readers take text; a file that is not
/// UTF-8 is refused before them, by the CLI's own reader).
pub fn text(data: &[u8]) -> Option<&str> {
    std::str::from_utf8(data).ok()
}
