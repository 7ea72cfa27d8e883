//! Printing and writing files: JSON and tables on stdout, atomic file writes (from the
//! `recording` crate, which also writes the MCAP files).

pub use recording::time;

use std::io::Write;

use anyhow::Context;
use comfy_table::{presets, CellAlignment, ContentArrangement, Table};

/// Writes one line to stdout. A closed pipe (`shiproute ... --json | head`) ends the program
/// quietly with exit code 0 instead of panicking as `println!` would.
pub fn out(args: std::fmt::Arguments) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout.write_fmt(args).and_then(|_| stdout.write_all(b"\n")) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

/// `println!` through [`out`].
#[macro_export]
macro_rules! outln {
    () => { $crate::output::out(format_args!("")) };
    ($($arg:tt)*) => { $crate::output::out(format_args!($($arg)*)) };
}

/// Prints a value as one JSON object on stdout.
pub fn print_json<T: serde::Serialize>(value: &T) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value).context("serialising the result")?;
    crate::outln!("{text}");
    Ok(())
}

fn table() -> Table {
    let mut t = Table::new();
    t.load_preset(presets::UTF8_FULL_CONDENSED)
        .set_content_arrangement(ContentArrangement::Disabled);
    t
}

/// Prints a two-column (quantity, value) table with a title.
pub fn print_table(title: &str, rows: &[(String, String)]) {
    let mut t = table();
    t.set_header(vec![title, ""]);
    for (k, v) in rows {
        t.add_row(vec![k.as_str(), v.as_str()]);
    }
    crate::outln!("{t}");
}

/// Prints a table with a header row; columns whose index is in `right` are right-aligned.
pub fn print_grid(header: &[&str], rows: &[Vec<String>], right: &[usize]) {
    print_grid_within(header, rows, right, None);
}

/// Widest line a [`print_grid_80`] table prints.
pub const TABLE_WIDTH: u16 = 80;

/// Like [`print_grid`], but never wider than [`TABLE_WIDTH`] characters: cells wrap (at
/// spaces where they can) when the columns do not fit.
pub fn print_grid_80(header: &[&str], rows: &[Vec<String>], right: &[usize]) {
    print_grid_within(header, rows, right, Some(TABLE_WIDTH));
}

/// [`print_grid`], wrapping cells to `width` characters when it is given.
fn print_grid_within(header: &[&str], rows: &[Vec<String>], right: &[usize], width: Option<u16>) {
    let mut t = table();
    if let Some(w) = width {
        t.set_content_arrangement(ContentArrangement::Dynamic)
            .set_width(w);
    }
    t.set_header(header.to_vec());
    for r in rows {
        t.add_row(r.clone());
    }
    for &i in right {
        if let Some(c) = t.column_mut(i) {
            c.set_cell_alignment(CellAlignment::Right);
        }
    }
    crate::outln!("{t}");
}

pub use recording::atomic::write_atomic;

/// Checks (and creates the folder of) an output file named by `flag` before the run.
pub fn check_output(flag: &str, path: &std::path::Path) -> Result<(), crate::Failure> {
    front::output::prepare_file(flag, path).map_err(crate::Failure::from)
}
