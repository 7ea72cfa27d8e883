//! Loading a scenario through the boundary's scenario kit (`front::scenario`): read the file,
//! parse it with located serde errors, validate it ([`Scenario::from_file`]) and place every
//! validation error at its field, `FILE:LINE:COL: invalid FIELD = VALUE: REASON; did you mean
//! `x`?`. The CLI and the Python module both call these, so that a file gets the same message
//! through either.

use std::path::Path;

use front::scenario::{self, Problem};
use front::{Error, Source};

use crate::file::ScenarioFile;
use crate::Scenario;

/// A loaded scenario and its start time.
pub struct Loaded {
    /// The validated scenario.
    pub scenario: Scenario,
    /// `start_time_utc` in nanoseconds since the Unix epoch, if the file gives one.
    pub start_ns: Option<u64>,
}

/// Validates a parsed scenario named `file` (the kit's [`Problem`] for the caller to place).
pub fn validate(raw: ScenarioFile, file: &str, base: &Path) -> Result<Loaded, Problem> {
    // `from_file` checks the start time in its place among the fields.
    let start_ns = scenario::start_time("start_time_utc", raw.start_time_utc.as_deref())
        .ok()
        .flatten();
    let scenario = Scenario::from_file(raw, file, base)?;
    Ok(Loaded { scenario, start_ns })
}

/// Reads, parses and validates a scenario file.
pub fn load(path: &Path) -> Result<Loaded, Error> {
    let file = path.display().to_string();
    scenario::load(path, |raw, base| validate(raw, &file, base))
}

/// Parses and validates scenario text (`src.file` names it, `base` resolves its paths).
pub fn from_source(src: &Source, base: &Path) -> Result<Loaded, Error> {
    scenario::check(src, |raw| validate(raw, &src.file, base))
}

/// A TOML value (a Python dict converted) as a scenario named `file`: the same parse and
/// validation as a file, messages naming the field without line and column.
pub fn from_value(value: toml::Value, file: &str, base: &Path) -> Result<Loaded, Error> {
    from_source(&scenario::dict_source(&value, file)?, base)
}

/// A run whose cost is not finite failed (the ship left the model's range, or the trajectory
/// diverged): a run failure naming the row, never a result.
pub fn check_costs(runs: &[crate::CaseRun]) -> Result<(), Error> {
    match runs.iter().find(|r| !r.result.cost.is_finite()) {
        Some(r) => Err(Error::run(format!(
            "case {:?} ({}): the best cost is {}, not a finite number: the run failed",
            r.result.name, r.result.optimizer, r.result.cost
        ))),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// xorshift64*: a fixed-seed generator, so the loop is the same on every run.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n.max(1) as u64) as usize
        }
    }

    /// One random edit of `text`: a byte or token inserted, replaced or deleted, a line
    /// duplicated or dropped, or (rarely) pure noise.
    fn mutate(rng: &mut Rng, text: &str) -> String {
        const TOKENS: &[&str] = &[
            "[",
            "]",
            "[[",
            "]]",
            "=",
            "\"",
            "'",
            ".",
            ",",
            "\n",
            "#",
            "-",
            "0",
            "1e308",
            "-1",
            "nan",
            "inf",
            "true",
            "{",
            "}",
            "é",
            "\u{0}",
            " ",
            "case",
            "passage",
            "ship",
            "name",
            "x_m",
            "\"\"\"",
            "9999999999999999999999",
        ];
        let mut b: Vec<u8> = text.as_bytes().to_vec();
        for _ in 0..1 + rng.below(3) {
            let at = rng.below(b.len() + 1);
            match rng.below(7) {
                0 => b.insert(at.min(b.len()), (rng.next() & 0x7f) as u8),
                1 if !b.is_empty() => {
                    let end = (at + 1 + rng.below(8)).min(b.len());
                    b.drain(at.min(end)..end);
                }
                2 if at < b.len() => b[at] = (rng.next() & 0x7f) as u8,
                3 => {
                    let tok = TOKENS[rng.below(TOKENS.len())].as_bytes();
                    let at = at.min(b.len());
                    b.splice(at..at, tok.iter().copied());
                }
                4 => {
                    let t = String::from_utf8_lossy(&b).into_owned();
                    let mut lines: Vec<&str> = t.lines().collect();
                    if !lines.is_empty() {
                        let i = rng.below(lines.len());
                        if rng.below(2) == 0 {
                            lines.remove(i);
                        } else {
                            let l = lines[i];
                            lines.insert(rng.below(lines.len()), l);
                        }
                    }
                    b = lines.join("\n").into_bytes();
                }
                5 if rng.below(20) == 0 => {
                    b = (0..rng.below(200)).map(|_| rng.next() as u8).collect();
                }
                _ => {}
            }
        }
        String::from_utf8_lossy(&b).into_owned()
    }

    fn check_one_line(e: &front::Error, file: &str) {
        assert!(!e.message.contains('\n'), "multi-line error: {e}");
        assert!(
            e.message.contains(file),
            "error does not name the file: {e}"
        );
    }

    /// The same loop as the cargo-fuzz targets `scenario_loader` and `ship_loader`, deterministic and short:
    /// random edits of the shipped scenario and ship files never panic, and every error is
    /// one line naming the file.
    #[test]
    fn random_edits_never_panic_and_errors_stay_one_line() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let scenario = std::fs::read_to_string(root.join("scenarios/bosporus.toml")).unwrap();
        let ship = std::fs::read_to_string(root.join("ships/kvlcc2.toml")).unwrap();
        let base = root.join("scenarios");
        let n: usize = std::env::var("SHIPROUTE_FUZZ_ITERS")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(400);
        let mut rng = Rng(0x5eed_0f5c_3aa1_1000);
        let (mut ok, mut bad) = (0, 0);
        for _ in 0..n {
            let text = mutate(&mut rng, &scenario);
            let src = Source::new("fuzz.toml", text);
            match from_source(&src, &base) {
                Ok(_) => ok += 1,
                Err(e) => {
                    check_one_line(&e, "fuzz.toml");
                    bad += 1;
                }
            }
            let src = Source::new("fuzz-ship.toml", mutate(&mut rng, &ship));
            for scale in ["full", "model"] {
                if let Err(front::ship::ShipProblem::File(e)) =
                    front::ship::from_source(&src, scale)
                {
                    check_one_line(&e, "fuzz-ship.toml");
                }
            }
        }
        assert!(ok > 0 && bad > 0, "ok {ok}, bad {bad}");
    }
}
