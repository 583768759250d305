//! A tiny command-line parser for the tasks, so that xtask needs no clap.
//!
//! Tasks take a handful of `--flag` and `--option VALUE` arguments; unknown
//! arguments are errors that name the argument, never silently ignored.

use anyhow::{Result, bail};

/// The arguments of one task, consumed as they are recognised.
pub struct Args {
    rest: Vec<String>,
}

impl Args {
    /// Wraps the arguments that follow the task name.
    pub fn new(rest: Vec<String>) -> Self {
        Self { rest }
    }

    /// A copy of the arguments not consumed yet.
    pub fn remaining(&self) -> Vec<String> {
        self.rest.clone()
    }

    /// Removes and returns the first argument that is not an option.
    pub fn positional(&mut self) -> Option<String> {
        let i = self.rest.iter().position(|a| !a.starts_with("--"))?;
        Some(self.rest.remove(i))
    }

    /// Removes every occurrence of `--name`; true if there was one.
    pub fn flag(&mut self, name: &str) -> bool {
        let before = self.rest.len();
        self.rest.retain(|a| a != name);
        self.rest.len() != before
    }

    /// Removes every `--name VALUE` (or `--name=VALUE`) and returns the values in order.
    pub fn values(&mut self, name: &str) -> Result<Vec<String>> {
        let mut values = Vec::new();
        let mut kept = Vec::new();
        let mut it = std::mem::take(&mut self.rest).into_iter();
        let prefix = format!("{name}=");
        while let Some(arg) = it.next() {
            if arg == name {
                match it.next() {
                    Some(v) => values.push(v),
                    None => bail!("{name} needs a value"),
                }
            } else if let Some(v) = arg.strip_prefix(&prefix) {
                values.push(v.to_owned());
            } else {
                kept.push(arg);
            }
        }
        self.rest = kept;
        Ok(values)
    }

    /// The last value of `--name`, if given.
    pub fn value(&mut self, name: &str) -> Result<Option<String>> {
        Ok(self.values(name)?.pop())
    }

    /// Fails if anything was not recognised.
    pub fn finish(self, usage: &str) -> Result<()> {
        if let Some(first) = self.rest.first() {
            bail!("unexpected argument {first:?}\n\n{usage}");
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Args {
        Args::new(list.iter().map(|s| s.to_string()).collect())
    }

    #[test]
    fn repeated_options_keep_their_order_and_flags_are_removed() {
        let mut a = args(&["--data", "a", "--quick", "--data=b", "--json", "r.json"]);
        assert!(a.flag("--quick"));
        assert!(!a.flag("--quick"));
        assert_eq!(a.values("--data").unwrap(), ["a", "b"]);
        assert_eq!(a.value("--json").unwrap().as_deref(), Some("r.json"));
        assert!(a.finish("").is_ok());
    }

    #[test]
    fn a_missing_value_and_a_leftover_argument_are_errors() {
        assert!(args(&["--data"]).values("--data").is_err());
        let e = args(&["--bogus"]).finish("usage").unwrap_err().to_string();
        assert!(e.contains("--bogus"), "{e}");
    }
}
