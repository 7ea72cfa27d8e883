//! The one error type of the boundary: a one-line message and whether it is about the input
//! (exit code 2, Python `InputError`) or a run that failed (exit code 1, `SimulationError`).

/// What kind of failure an [`Error`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Bad input: a file, field, argument or output location. CLI exit code 2, `InputError`.
    Input,
    /// The run failed (diverged, did not complete, a cost that is not finite, a write that
    /// failed half-way). CLI exit code 1, `SimulationError`.
    Run,
}

/// A one-line message and its [`Kind`]. `Display` is the message, exactly what the CLI prints
/// after `error: ` and what Python raises.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    /// Input or run failure.
    pub kind: Kind,
    /// The message (one line).
    pub message: String,
}

impl Error {
    /// A bad-input error.
    pub fn input(message: impl Into<String>) -> Error {
        Error {
            kind: Kind::Input,
            message: one_line(message.into()),
        }
    }

    /// A run failure.
    pub fn run(message: impl Into<String>) -> Error {
        Error {
            kind: Kind::Run,
            message: one_line(message.into()),
        }
    }

    /// The CLI's exit code: 2 for input, 1 for a run failure.
    pub fn exit_code(&self) -> u8 {
        match self.kind {
            Kind::Input => 2,
            Kind::Run => 1,
        }
    }

    /// True for a run failure.
    pub fn is_run_failure(&self) -> bool {
        self.kind == Kind::Run
    }
}

/// Folds a multi-line message (nested causes) into one line, over-long numbers in exponent
/// form ([`crate::source::shorten_numbers`]).
fn one_line(s: String) -> String {
    let s = match crate::source::shorten_numbers(&s) {
        std::borrow::Cow::Borrowed(_) => s,
        std::borrow::Cow::Owned(short) => short,
    };
    if !s.contains('\n') {
        return s;
    }
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" | ")
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl From<shipdyn::Error> for Error {
    fn from(e: shipdyn::Error) -> Self {
        if e.is_run_failure() {
            Error::run(e.to_string())
        } else {
            Error::input(e.to_string())
        }
    }
}

/// A field that failed validation, before it is placed in its file: the dotted path
/// (`passage.N.lane`, `case[2].rudder_max_deg`), the value as written, what was expected and the
/// names a misspelt value may have meant. Applications return it; [`crate::Source::invalid`]
/// turns it into a located [`Error`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    /// Dotted path of the field.
    pub field: String,
    /// The value as written.
    pub value: String,
    /// What was expected (the allowed range).
    pub reason: String,
    /// Valid names for a "did you mean" (keys of other tables, built-in ships).
    pub candidates: Vec<String>,
}

impl FieldError {
    /// A field error without candidates.
    pub fn new(
        field: impl Into<String>,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> FieldError {
        FieldError {
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
            candidates: Vec::new(),
        }
    }

    /// With names for "did you mean".
    pub fn with_candidates<S: AsRef<str>>(mut self, c: &[S]) -> FieldError {
        self.candidates = c.iter().map(|s| s.as_ref().to_string()).collect();
        self
    }
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "invalid {} = {}: {}",
            self.field, self.value, self.reason
        )
    }
}

impl std::error::Error for FieldError {}

/// A finite value within `[lo, hi]` (the physical range of an input), else a [`FieldError`]
/// naming the range and its unit.
pub fn in_range(field: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<f64, FieldError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        let last = field.rsplit('.').next().unwrap_or(field);
        Err(FieldError::new(
            field,
            crate::source::short_number(v),
            format!("expected {lo} <= {last} <= {hi} {unit}")
                .trim_end()
                .to_string(),
        ))
    }
}

/// Longest name accepted for a scenario or case \[characters\].
pub const MAX_NAME_CHARS: usize = 100;

/// A name that becomes part of an output file name: 1 to [`MAX_NAME_CHARS`] characters, not
/// starting with `.` (no hidden files, no `..`), without control characters (a newline or a
/// NUL in a name broke the one-line tables, CSV rows and messages that print it), and not only
/// characters that the file stem replaces (`/`, `:`...).
pub fn safe_name(field: &str, name: &str) -> Result<(), FieldError> {
    let n = name.chars().count();
    let reason = if n == 0 || name.trim().is_empty() {
        Some("expected a non-empty name")
    } else if n > MAX_NAME_CHARS {
        Some("expected at most 100 characters")
    } else if name.chars().any(char::is_control) {
        Some("a name may not hold control characters (newline, tab, NUL...)")
    } else if name.starts_with('.') {
        Some("a name may not start with '.' (it names output files)")
    } else if !name.chars().any(|c| c.is_ascii_alphanumeric()) {
        Some("expected at least one letter or digit (it names output files)")
    } else {
        None
    };
    match reason {
        Some(r) => Err(FieldError::new(field, format!("{name:?}"), r)),
        None => Ok(()),
    }
}
