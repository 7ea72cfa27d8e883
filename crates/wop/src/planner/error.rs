//! Errors of the planner: every one names the file, field and value it is about.

/// Everything that can go wrong when loading a planner scenario or running it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlannerError {
    /// The scenario was rejected: an error located in its file (`FILE:LINE:COL: ...`) by the
    /// scenario kit (`front::scenario`), or a check of the run that names the file.
    #[error("{0}")]
    Located(front::Error),
    /// A simulation failed (diverged, never reached its heading, or left the physical range).
    #[error("ship {ship}: {what}")]
    Simulation {
        /// Ship name.
        ship: String,
        /// What happened.
        what: String,
    },
    /// A WOP formula or a statistic rejected its input.
    #[error("{context}: {source}")]
    Wop {
        /// Where it happened.
        context: String,
        /// The underlying error.
        #[source]
        source: crate::Error,
    },
    /// The optimiser rejected its settings.
    #[error("{context}: {source}")]
    Optim {
        /// Where it happened.
        context: String,
        /// The underlying error.
        #[source]
        source: optim::Error,
    },
}

impl PlannerError {
    /// True when the run failed (a simulation, a WOP formula on a simulated value, the
    /// optimiser) rather than the input being bad: exit code 1 / `SimulationError`.
    pub fn is_run_failure(&self) -> bool {
        match self {
            PlannerError::Simulation { .. }
            | PlannerError::Wop { .. }
            | PlannerError::Optim { .. } => true,
            PlannerError::Located(e) => e.is_run_failure(),
        }
    }

    /// A field of the scenario `file` rejected after loading (no line and column).
    pub(crate) fn invalid(
        file: &str,
        field: impl Into<String>,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        let e = front::scenario::Problem::from(front::FieldError::new(field, value, reason));
        PlannerError::Located(e.in_file(file))
    }

    pub(crate) fn wop(context: impl Into<String>, source: crate::Error) -> Self {
        PlannerError::Wop {
            context: context.into(),
            source,
        }
    }
}

impl From<PlannerError> for front::Error {
    fn from(e: PlannerError) -> Self {
        match e {
            PlannerError::Located(e) => e,
            e if e.is_run_failure() => front::Error::run(e.to_string()),
            e => front::Error::input(e.to_string()),
        }
    }
}
