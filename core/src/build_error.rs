//! `BuildError`: what went wrong while a model was built (a component expanding, an element
//! binding), located by a key relative to the scene table that caused it. Components, elements
//! and the builder all return it, so it sits below them.

use std::fmt;

/// An error while building a model, located by a key relative to the scene table that caused
/// it (the scene loader turns that into file, line and full key).
#[derive(Clone, Debug, PartialEq)]
pub struct BuildError {
    /// Scene path of the table that caused the error, e.g. `component[2]` (set by the
    /// builder), then a key inside it, e.g. `component[2].host`.
    pub path: String,
    /// What is wrong and how to fix it.
    pub message: String,
}

impl BuildError {
    /// An error about `key` of the table being built (empty key: the table itself).
    pub fn at(key: &str, message: impl Into<String>) -> Self {
        BuildError { path: key.to_string(), message: message.into() }
    }
    /// The error with its path put under the scene table `origin` (e.g. `component[2]`).
    pub(crate) fn within(mut self, origin: &str) -> Self {
        self.path = if self.path.is_empty() {
            origin.to_string()
        } else if origin.is_empty() {
            self.path
        } else {
            format!("{origin}.{}", self.path)
        };
        self
    }
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "`{}`: {}", self.path, self.message)
        }
    }
}
impl std::error::Error for BuildError {}
