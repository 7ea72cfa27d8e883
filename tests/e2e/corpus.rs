//! The error corpus: every malformed file under `tests/corpus/` makes the binary exit with 2,
//! print nothing on stdout and exactly one line on stderr that contains every line of the
//! file's `.expected` sidecar (`FILE:LINE:COLUMN: field = value`, the reason, the suggestion).
//!
//! `tests/corpus/scenario/*.toml` run as `shiproute optimize FILE`, `tests/corpus/ship/*.toml`
//! as `shiproute maneuver turning --ship FILE`, `tests/corpus/wop/*.toml` as `shiproute wop
//! FILE`, `tests/corpus/envelope/*.toml` as `shiproute envelope FILE`, `tests/corpus/route/*.toml`
//! as `shiproute route FILE --quick`.

use std::path::{Path, PathBuf};

use crate::util::shiproute;

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/corpus")
}

fn files(sub: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(corpus_dir().join(sub))
        .expect("corpus folder")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

fn check(file: &Path, args: &[&str]) -> Result<(), String> {
    let expected_path = file.with_extension("expected");
    let expected = std::fs::read_to_string(&expected_path)
        .map_err(|e| format!("{}: no .expected sidecar ({e})", file.display()))?;
    let out = shiproute(args);
    let err = String::from_utf8_lossy(&out.stderr);
    let name = file.file_name().unwrap().to_string_lossy();
    if out.status.code() != Some(2) {
        return Err(format!(
            "{name}: exit {:?}, stderr {err}",
            out.status.code()
        ));
    }
    if !out.stdout.is_empty() {
        return Err(format!("{name}: stdout not empty"));
    }
    let lines: Vec<&str> = err.lines().collect();
    if lines.len() != 1 || !lines[0].starts_with("error: ") {
        return Err(format!("{name}: not one `error: ` line: {err:?}"));
    }
    for want in expected.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if !lines[0].contains(want) {
            return Err(format!("{name}: {:?}\n    lacks {want:?}", lines[0]));
        }
    }
    Ok(())
}

#[test]
fn every_malformed_file_fails_with_its_expected_message() {
    let out = tempfile::tempdir().unwrap();
    let out_s = out.path().to_str().unwrap();
    let scenarios = files("scenario");
    let ships = files("ship");
    assert!(scenarios.len() + ships.len() >= 25, "corpus too small");
    let mut failures = Vec::new();
    for f in &scenarios {
        let p = f.to_str().unwrap();
        let args = ["optimize", p, "--quiet", "--no-mcap", "--output", out_s];
        if let Err(e) = check(f, &args) {
            failures.push(e);
        }
    }
    for f in &ships {
        let p = f.to_str().unwrap();
        if let Err(e) = check(f, &["maneuver", "turning", "--ship", p]) {
            failures.push(e);
        }
    }
    let wops = files("wop");
    for f in &wops {
        let p = f.to_str().unwrap();
        if let Err(e) = check(f, &["wop", p]) {
            failures.push(e);
        }
    }
    let envelopes = files("envelope");
    assert!(envelopes.len() >= 7, "envelope corpus too small");
    for f in &envelopes {
        let p = f.to_str().unwrap();
        if let Err(e) = check(f, &["envelope", p, "--quiet", "--output", out_s]) {
            failures.push(e);
        }
    }
    let routes = files("route");
    assert!(routes.len() >= 3, "route corpus too small");
    for f in &routes {
        let p = f.to_str().unwrap();
        let args = [
            "route",
            p,
            "--quick",
            "--quiet",
            "--no-mcap",
            "--output",
            out_s,
        ];
        if let Err(e) = check(f, &args) {
            failures.push(e);
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} corpus files failed:\n  {}",
        failures.len(),
        scenarios.len() + ships.len() + wops.len() + envelopes.len() + routes.len(),
        failures.join("\n  ")
    );
    // Nothing was written for any of them.
    assert_eq!(std::fs::read_dir(out.path()).unwrap().count(), 0);
}

#[test]
fn every_corpus_file_has_a_sidecar_and_vice_versa() {
    for sub in ["scenario", "ship", "envelope", "wop", "route"] {
        for e in std::fs::read_dir(corpus_dir().join(sub)).unwrap() {
            let p = e.unwrap().path();
            let twin = match p.extension().and_then(|x| x.to_str()) {
                Some("toml") => p.with_extension("expected"),
                Some("expected") => p.with_extension("toml"),
                _ => panic!("stray file {}", p.display()),
            };
            assert!(twin.is_file(), "{} has no {}", p.display(), twin.display());
        }
    }
}
