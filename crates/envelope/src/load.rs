//! Loading an envelope at the boundary, through `front` as every scenario is: read the file
//! ([`front::Source`]), parse it with located serde errors, validate it
//! ([`Envelope::from_file`]) and place every validation error at its field, `FILE:LINE:COL:
//! invalid FIELD = VALUE: REASON; did you mean `x`?`. The base scenario is loaded by
//! `passage::load`, so its errors are placed in the base file. The CLI and the Python module
//! both call these: a file gets the same message through either.

use std::path::Path;

use front::{Error, FieldError, Source};

use crate::file::EnvelopeFile;
use crate::{Envelope, EnvelopeError};

/// Reads, parses and validates an envelope file (relative paths inside resolve against its
/// folder).
pub fn load(path: &Path) -> Result<Envelope, Error> {
    let src = Source::read(path)?;
    from_source(&src, &front::source::base_of(path))
}

/// Parses and validates envelope text (`src.file` names it, `base` resolves its paths).
pub fn from_source(src: &Source, base: &Path) -> Result<Envelope, Error> {
    let raw: EnvelopeFile = src.parse()?;
    Envelope::from_file(raw, &src.file, base).map_err(|e| located(src, e))
}

/// A TOML value (a Python dict converted) as an envelope named `file`: the same parse and
/// validation as a file, messages naming the field without line and column.
pub fn from_value(value: toml::Value, file: &str, base: &Path) -> Result<Envelope, Error> {
    let text = toml::to_string(&value)
        .map_err(|e| Error::input(format!("{file}: cannot be written as TOML: {e}")))?;
    let src = Source {
        file: file.to_string(),
        text,
        positions: false,
    };
    from_source(&src, base)
}

/// An envelope error placed in `src` (validation errors at their field; the rest as
/// [`front::Error`] classifies them).
pub fn located(src: &Source, e: EnvelopeError) -> Error {
    match e {
        EnvelopeError::Invalid {
            field,
            value,
            reason,
            candidates,
            ..
        } => src.invalid(&FieldError {
            field,
            value,
            reason,
            candidates,
        }),
        other => other.into(),
    }
}
