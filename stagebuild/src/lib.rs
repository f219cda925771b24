//! `fla2swf`: builds the stage of a Flash 8 movie (library symbols and the
//! named instances on frame 1) from a declarative stage file, the "FLA
//! equivalent" of a book example. The format is described in
//! `fla_equivalents/README.md`.
//!
//! ```text
//! stage file (TOML) --reader--> Document --swfout--> SWF 8 bytes
//!                                        \--manifest--> JSON description
//! ```

pub mod diagnostic;
pub mod document;
pub mod drawings;
pub mod geometry;
pub mod manifest;
pub mod reader;
pub mod swfout;

use std::fmt;

pub use diagnostic::{Diagnostic, Diagnostics};
pub use document::Document;
pub use swfout::BuildOptions;

/// What one build produces, still in memory.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Built {
    pub swf: Vec<u8>,
    pub manifest: String,
}

#[derive(Debug)]
pub enum BuildError {
    /// The stage file has problems; each names its place.
    Invalid(Diagnostics),
    /// The SWF writer refused the tags (not expected for checked input).
    Swf(String),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Invalid(diagnostics) => write!(f, "{diagnostics}"),
            BuildError::Swf(message) => write!(f, "cannot write the SWF: {message}"),
        }
    }
}

impl std::error::Error for BuildError {}

/// Reads a stage file's text and builds its SWF and manifest. `file` is the
/// name used in messages and recorded in the manifest.
pub fn build(file: &str, text: &str, options: BuildOptions) -> Result<Built, BuildError> {
    let document = reader::read_document(file, text).map_err(BuildError::Invalid)?;
    let swf = swfout::swf_bytes(&document, options)
        .map_err(|error| BuildError::Swf(error.to_string()))?;
    let manifest = manifest::manifest_json(file, &document, options.compress);
    Ok(Built { swf, manifest })
}
