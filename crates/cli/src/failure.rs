//! How a subcommand fails: a message for a person and the exit code it maps to.
//!
//! Invalid input (a malformed file, a mesh that is not closed genus 0, a
//! corrupted `.emq`, bad option values) exits with 2; anything else (a missing
//! file, a full disk) with 1. Messages are `Display` text, never debug dumps.

use std::fmt::Display;

/// A subcommand's failure.
#[derive(Debug)]
pub struct Failure {
    /// 2 for invalid input, 1 otherwise.
    pub code: i32,
    /// The message, which names the file and the problem.
    pub message: String,
}

impl Failure {
    /// Invalid input: exit code 2.
    pub fn invalid(message: impl Display) -> Self {
        Self {
            code: 2,
            message: message.to_string(),
        }
    }

    /// Any other failure: exit code 1.
    pub fn other(message: impl Display) -> Self {
        Self {
            code: 1,
            message: message.to_string(),
        }
    }

    /// Prints the message on stderr and returns the exit code.
    pub fn report(self) -> i32 {
        eprintln!("empiq: {}", self.message);
        self.code
    }
}

impl From<empiq_io::IoError> for Failure {
    fn from(e: empiq_io::IoError) -> Self {
        match e {
            empiq_io::IoError::Io { .. } => Failure::other(e),
            _ => Failure::invalid(e),
        }
    }
}

impl From<empiquency::Error> for Failure {
    fn from(e: empiquency::Error) -> Self {
        if e.is_invalid_input() {
            Failure::invalid(e)
        } else {
            Failure::other(e)
        }
    }
}

/// What every subcommand returns: an exit code, or a failure to report.
pub type Outcome = Result<i32, Failure>;

impl From<empiquency::selection::SelectionError> for Failure {
    fn from(e: empiquency::selection::SelectionError) -> Self {
        Failure::invalid(e)
    }
}

/// The failure as the one JSON object a `--json` run prints on stdout:
/// `{"exit_code", "error", "message"}`, `error` being `usage` (an argument
/// error), `invalid-input` (exit 2) or `other` (exit 1).
pub fn print_json_failure(code: i32, kind: &str, message: &str) {
    crate::output::print_json(&serde_json::json!({
        "exit_code": code,
        "error": kind,
        "message": message,
    }));
}
