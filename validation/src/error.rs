//! A run that worked but found something wrong — a probe that diverged, a discrepancy beyond
//! its tolerance — as opposed to bad input. The binary exits with code 1 for a [`Finding`]
//! and 2 for every other error, so a script can tell "the numbers disagree" from "the command
//! line was wrong".

use std::fmt;

/// The error value of a command whose output has been written but reports a failure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Finding(pub String);

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Finding {}

/// The process exit code for the error a command returned: 1 for a finding, 2 otherwise.
pub fn exit_code(error: &anyhow::Error) -> u8 {
    if error.downcast_ref::<Finding>().is_some() {
        1
    } else {
        2
    }
}

/// The longest word a message shows whole; a longer one (a 100,000-character value, 1e308
/// written out) keeps its two ends.
const LONGEST_WORD: usize = 80;

/// A message made fit for one line of stderr: control characters (a newline in a value)
/// escaped as Rust writes them, and words longer than [`LONGEST_WORD`] characters shortened
/// to their ends with the length between.
pub fn one_line(message: &str) -> String {
    let escaped: String = message
        .chars()
        .flat_map(|c| {
            let e: Vec<char> = if c.is_control() {
                c.escape_default().collect()
            } else {
                vec![c]
            };
            e
        })
        .collect();
    escaped
        .split(' ')
        .map(|word| {
            let chars: Vec<char> = word.chars().collect();
            if chars.len() <= LONGEST_WORD {
                word.to_string()
            } else {
                let head: String = chars[..32].iter().collect();
                let tail: String = chars[chars.len() - 32..].iter().collect();
                format!("{head}…({} characters)…{tail}", chars.len())
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_is_one_line_of_bounded_words() {
        assert_eq!(
            one_line("invalid --seed: got 'a\nb\tc\u{7}', expected a number"),
            "invalid --seed: got 'a\\nb\\tc\\u{7}', expected a number"
        );
        let long = "9".repeat(100_000);
        let line = one_line(&format!("invalid --cases: got '{long}', expected"));
        // The word is the value with its quotes and the comma after it.
        assert!(
            line.len() < 200 && line.contains("(100003 characters)"),
            "{line}"
        );
        assert!(!line.contains('\n'));
    }
}
