//! `shiproute`: the command-line front end. Glue only: argument parsing, calling the library,
//! printing, progress on stderr, output files (CSV, JSON, MCAP) and exit codes (0 ok, 1 run
//! failed, 2 bad input).

// The doc comments are clap help texts, where `[deg]` is a unit, not a link.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

mod args;
mod commands;
mod output;
mod progress;

use std::process::ExitCode;

use clap::Parser;

/// How a command failed, deciding the exit code.
#[derive(Debug)]
pub enum Failure {
    /// Bad input: exit 2.
    Input(anyhow::Error),
    /// The run itself failed: exit 1.
    Run(anyhow::Error),
}

/// The boundary's classification decides the exit code.
impl From<front::Error> for Failure {
    fn from(e: front::Error) -> Self {
        if e.is_run_failure() {
            Failure::Run(e.into())
        } else {
            Failure::Input(e.into())
        }
    }
}

impl From<shipdyn::Error> for Failure {
    fn from(e: shipdyn::Error) -> Self {
        front::Error::from(e).into()
    }
}

/// One line: `error: ...` (newlines of nested causes folded).
fn report(e: &anyhow::Error) {
    let text = format!("{e:#}");
    let one: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    eprintln!("error: {}", one.join(" | "));
}

/// Ctrl-C and SIGTERM: remove the temporary files being written, keep the files already
/// complete, exit 130 (the workers stop with the process).
fn on_interrupt() {
    let _ = ctrlc::set_handler(|| {
        recording::atomic::remove_temporaries();
        eprintln!("\ninterrupted: files already complete were kept, temporary files removed");
        std::process::exit(130);
    });
}

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    on_interrupt();
    let result = match cli.command {
        args::Command::Maneuver(m) => commands::maneuver::run(m),
        args::Command::Optimize(o) => commands::optimize::run(o),
        args::Command::Wop(w) => commands::wop::run(w),
        args::Command::Evaluate(e) => commands::evaluate::run(e),
        args::Command::Envelope(e) => commands::envelope::run(e),
        args::Command::Identify(i) => commands::identify::run(i),
        args::Command::Trials(t) => commands::trials::run(t),
        args::Command::Route(r) => commands::route::run(r),
        args::Command::Weather(w) => commands::weather::run(w),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(e)) => {
            report(&e);
            ExitCode::from(2)
        }
        Err(Failure::Run(e)) => {
            report(&e);
            ExitCode::from(1)
        }
    }
}
