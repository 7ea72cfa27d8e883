//! The scenario kit: what every application's scenario loader (`passage`, the `wop` planner,
//! and the next ones) shares, so that a loader is its schema and its checks and nothing else.
//!
//! - [`scenario_file!`](crate::scenario_file): the file header (`name`, `description`) and the
//!   serde attributes every scenario struct carries (unknown keys rejected);
//! - [`Lane`], [`Method`], [`Start`]: the serde enums of the common choices, so that a misspelt
//!   value is rejected by serde itself with the variant list and a "did you mean";
//! - [`ship`] and [`speed_kn`]: the ship section (the one name-or-path rule of
//!   [`crate::ship`] and the approach speed with its range);
//! - [`Problem`]: the one error type of a loader's validation (a field, a table, or an error
//!   already located), placed in its file by [`Problem::place`];
//! - [`load`] / [`check`] / [`dict_source`]: read, parse and validate with every error located.
//!
//! A loader is then
//!
//! ```
//! use front::scenario::{self, Problem};
//! use front::FieldError;
//!
//! front::scenario_file! {
//!     /// A toy scenario.
//!     pub struct ToyFile {
//!         /// Approach speed [kn].
//!         pub speed_kn: f64,
//!     }
//! }
//!
//! fn validate(raw: ToyFile) -> Result<f64, Problem> {
//!     scenario::header(&raw.name)?;
//!     Ok(scenario::speed_kn("speed_kn", raw.speed_kn)?)
//! }
//!
//! let src = front::Source::new("toy.toml", "name = \"t\"\nspeed_kn = 50.0\n");
//! let e = scenario::check(&src, validate).unwrap_err();
//! assert_eq!(
//!     e.to_string(),
//!     "toy.toml:2:12: invalid speed_kn = 50: expected 0.1 <= speed_kn <= 40 kn"
//! );
//! ```

use std::path::Path;

use serde::de::{self, DeserializeOwned, Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};
use shipdyn::Ship;

use crate::error::{Error, FieldError, Kind};
use crate::source::{quoted, Source};

/// Declares a scenario file struct: `#[derive(Debug, Clone, Deserialize)]`, unknown keys
/// rejected, and the header every scenario file starts with (`name`, checked by [`header`];
/// `description`, optional) before the fields given. Doc comments and attributes of the struct
/// and its fields pass through. The crate using it depends on `serde`.
#[macro_export]
macro_rules! scenario_file {
    ($(#[$meta:meta])* $vis:vis struct $name:ident { $($body:tt)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        $vis struct $name {
            /// Scenario name (it names output files: checked by `front::scenario::header`).
            pub name: String,
            /// One-line description.
            #[serde(default)]
            pub description: String,
            $($body)*
        }
    };
}

/// The header's checks: the name is safe as part of a file name ([`crate::safe_name`]).
pub fn header(name: &str) -> Result<(), FieldError> {
    crate::safe_name("name", name)
}

/// `start_time_utc` (RFC 3339, UTC) in nanoseconds since the Unix epoch, if given.
pub fn start_time(field: &str, t: Option<&str>) -> Result<Option<u64>, FieldError> {
    match t {
        None => Ok(None),
        Some(t) => crate::time::parse_rfc3339(t)
            .map(Some)
            .map_err(|reason| FieldError::new(field, quoted(t), reason)),
    }
}

/// Highest approach speed a scenario accepts \[kn\].
pub const MAX_SPEED_KN: f64 = 40.0;

/// The approach speed `kn` \[kn\] of the field `field`, checked: finite, above 0 (the
/// manoeuvring models need way on) and at most [`MAX_SPEED_KN`]. (It stays in knots: each
/// application converts it as its results always have.)
pub fn speed_kn(field: &str, kn: f64) -> Result<f64, FieldError> {
    let value = crate::source::short_number(kn);
    if !(kn.is_finite() && kn > 0.0) {
        return Err(FieldError::new(
            field,
            value,
            "expected a speed > 0 (the model needs way on)",
        ));
    }
    // From the lowest approach speed a ship file may give (1e-300 kn used to reach the
    // propeller balance, which failed without naming the field).
    let min = shipdyn::ship::MIN_SPEED_KN;
    if !(min..=MAX_SPEED_KN).contains(&kn) {
        let last = field.rsplit('.').next().unwrap_or(field);
        return Err(FieldError::new(
            field,
            value,
            format!("expected {min} <= {last} <= {MAX_SPEED_KN} kn"),
        ));
    }
    Ok(kn)
}

/// The rudder orders \[deg\] of a schedule for a case whose rudder bound is `max_deg`: each
/// finite and within ±`max_deg` (the bound itself is a valid order), else a [`FieldError`]
/// for the first one that is not, its field written by `field(index)`.
///
/// This is the one check and the one wording of the bound at every door that takes a
/// schedule: `shiproute evaluate --schedule`, a scenario's `{ schedule = [...] }` start,
/// Python's `Passage.cost`, `cost_batch` and `simulate`. A NaN or infinite order gets the same
/// message as one beyond the bound (`invalid x[4] = NaN: expected a finite order within ±20
/// deg, the rudder bound of case N-ideal-20`).
pub fn rudder_orders(
    orders: &[f64],
    max_deg: f64,
    case: &str,
    field: impl Fn(usize) -> String,
) -> Result<(), FieldError> {
    match orders
        .iter()
        .position(|v| !(v.is_finite() && v.abs() <= max_deg))
    {
        None => Ok(()),
        Some(i) => Err(FieldError::new(
            field(i),
            crate::source::short_number(orders[i]),
            format!(
                "expected a finite order within ±{max_deg} deg, the rudder bound of case {case}"
            ),
        )),
    }
}

/// The ship of a ship section `table` (`ship`, `ship[1]`): `name` a built-in ship or a ship
/// TOML relative to `base`, at the particular set `scale`. Problems with the name or scale are
/// fields of the table; those inside the ship file stay located in that file.
pub fn ship(name: &str, scale: &str, base: &Path, table: &str) -> Result<Ship, Problem> {
    crate::ship::load_field(
        name,
        scale,
        base,
        &format!("{table}.name"),
        &format!("{table}.scale"),
    )
    .map_err(|e| match e {
        Ok(field) => Problem::Field(field),
        Err(located) => Problem::Located(located),
    })
}

/// The lane a passage keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Lane {
    /// The northbound lane.
    Northbound,
    /// The southbound lane.
    Southbound,
}

/// A search method of an application's optimisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The `optim` portfolio (multi-start Hooke–Jeeves, IPOP-CMA-ES, iterated local search and
    /// a certified lattice polish under one budget).
    Portfolio,
    /// Hooke–Jeeves pattern search (on a lattice where the application has one).
    HookeJeeves,
    /// Powell with Brent line searches.
    Powell,
}

impl Method {
    /// The name as written in files and reports.
    pub fn name(self) -> &'static str {
        match self {
            Method::Portfolio => "portfolio",
            Method::HookeJeeves => "hooke-jeeves",
            Method::Powell => "powell",
        }
    }
}

/// Most random starts one `random:N` asks for.
pub const MAX_RANDOM_STARTS: usize = 100_000;

/// A start point of a search: `"zero"`, `"pilot"` (the application's own helmsman),
/// `"random:N"` or `{ schedule = [...] }` (one value per control interval).
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// All controls zero (rudder amidships).
    Zero,
    /// The application's pilot (a look-ahead helmsman).
    Pilot,
    /// N seeded random points, 1 to [`MAX_RANDOM_STARTS`].
    Random(usize),
    /// An explicit schedule.
    Schedule(Vec<f64>),
}

impl Start {
    /// How the start is written in files and reports (`random:8`, `schedule`).
    pub fn label(&self) -> String {
        match self {
            Start::Zero => "zero".into(),
            Start::Pilot => "pilot".into(),
            Start::Random(n) => format!("random:{n}"),
            Start::Schedule(_) => "schedule".into(),
        }
    }
}

/// `{ schedule = [...] }`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScheduleStart {
    schedule: Vec<f64>,
}

impl<'de> Deserialize<'de> for Start {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Start, D::Error> {
        struct StartVisitor;
        impl<'de> Visitor<'de> for StartVisitor {
            type Value = Start;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("\"zero\", \"pilot\", \"random:N\" or { schedule = [...] }")
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Start, E> {
                match s {
                    "zero" => Ok(Start::Zero),
                    "pilot" => Ok(Start::Pilot),
                    _ => match s.strip_prefix("random:") {
                        Some(k) => match k.parse::<usize>() {
                            Ok(k) if (1..=MAX_RANDOM_STARTS).contains(&k) => Ok(Start::Random(k)),
                            _ => Err(E::custom(format!(
                                "expected \"random:N\" with N a whole number in \
                                 1..={MAX_RANDOM_STARTS}, found {s:?}"
                            ))),
                        },
                        None => Err(E::unknown_variant(
                            s,
                            &["zero", "pilot", "random:N", "schedule"],
                        )),
                    },
                }
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Start, A::Error> {
                let s = ScheduleStart::deserialize(de::value::MapAccessDeserializer::new(map))?;
                Ok(Start::Schedule(s.schedule))
            }
        }
        d.deserialize_any(StartVisitor)
    }
}

/// What a loader's validation returns: a field that failed, a message about a whole table, or
/// an error already located (in a file the scenario names). [`Problem::place`] makes it one
/// located line of the scenario file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Problem {
    /// A field failed its check: placed at the field, with a "did you mean" from the
    /// candidates and from the names the reason quotes (`expected "a" or "b"`).
    Field(FieldError),
    /// A message about a table (`ship`, `waterway`, `optimizer`): placed at the table, kind
    /// (input or run failure) kept.
    Table {
        /// The table, as written in the file.
        table: String,
        /// The message and its kind.
        error: Error,
    },
    /// Already located, or about no place in the file.
    Located(Error),
}

impl Problem {
    /// A message about the table `table`.
    pub fn table(table: &str, error: impl Into<Error>) -> Problem {
        Problem::Table {
            table: table.into(),
            error: error.into(),
        }
    }

    /// This problem as one line of `src`: `FILE:LINE:COL: invalid FIELD = VALUE: REASON; did
    /// you mean `x`?`, `FILE:LINE:COL: TABLE: MESSAGE`, or the located error itself.
    pub fn place(self, src: &Source) -> Error {
        match self {
            Problem::Field(mut e) => {
                if e.reason.starts_with("expected") {
                    let quoted_names = e.reason.split('"').skip(1).step_by(2);
                    e.candidates.extend(quoted_names.map(str::to_string));
                }
                src.invalid(&e)
            }
            Problem::Table { table, error } => {
                let placed = src.at_table(&table, &error.message);
                Error {
                    kind: error.kind,
                    message: placed.message,
                }
            }
            Problem::Located(e) => e,
        }
    }

    /// As one line naming `file` but no position (for checks made after loading).
    pub fn in_file(self, file: &str) -> Error {
        match self {
            Problem::Field(e) => Error::input(format!("{file}: {e}")),
            Problem::Table { table, error } => Error {
                kind: error.kind,
                message: format!("{file}: {table}: {}", error.message),
            },
            Problem::Located(e) => e,
        }
    }

    /// True when it is a run failure rather than bad input.
    pub fn is_run_failure(&self) -> bool {
        match self {
            Problem::Field(_) => false,
            Problem::Table { error, .. } | Problem::Located(error) => error.kind == Kind::Run,
        }
    }
}

impl From<FieldError> for Problem {
    fn from(e: FieldError) -> Self {
        Problem::Field(e)
    }
}

impl From<Error> for Problem {
    fn from(e: Error) -> Self {
        Problem::Located(e)
    }
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Problem::Field(e) => e.fmt(f),
            Problem::Table { table, error } => write!(f, "{table}: {error}"),
            Problem::Located(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for Problem {}

/// Parses `src` as `T` (serde errors located) and validates it with `validate`, its
/// [`Problem`] placed in `src`.
pub fn check<T: DeserializeOwned, S>(
    src: &Source,
    validate: impl FnOnce(T) -> Result<S, Problem>,
) -> Result<S, Error> {
    let raw: T = src.parse()?;
    validate(raw).map_err(|p| p.place(src))
}

/// Reads the scenario at `path` and [`check`]s it; `validate` gets the raw file and the folder
/// its relative paths resolve against.
pub fn load<T: DeserializeOwned, S>(
    path: &Path,
    validate: impl FnOnce(T, &Path) -> Result<S, Problem>,
) -> Result<S, Error> {
    let src = Source::read(path)?;
    let base = crate::source::base_of(path);
    check(&src, |raw| validate(raw, &base))
}

/// A TOML value (a Python dict converted) as the text of a scenario named `file`: the same
/// parse and checks as a file, messages naming the field without line and column.
pub fn dict_source(value: &toml::Value, file: &str) -> Result<Source, Error> {
    let text = toml::to_string(value)
        .map_err(|e| Error::input(format!("{file}: cannot be written as TOML: {e}")))?;
    Ok(Source {
        file: file.to_string(),
        text,
        positions: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::scenario_file! {
        /// Test schema.
        struct TestFile {
            #[serde(default)]
            lane: Option<Lane>,
            #[serde(default)]
            method: Option<Method>,
            #[serde(default)]
            starts: Vec<Start>,
        }
    }

    fn parse(text: &str) -> Result<TestFile, Error> {
        Source::new("t.toml", text).parse()
    }

    #[test]
    fn header_and_enums_parse() {
        let t = parse(
            "name = \"a\"\nlane = \"southbound\"\nmethod = \"hooke-jeeves\"\n\
             starts = [\"zero\", \"pilot\", \"random:3\", { schedule = [1.0, -2.5] }]\n",
        )
        .unwrap();
        assert_eq!(t.name, "a");
        assert_eq!(t.description, "");
        assert_eq!(t.lane, Some(Lane::Southbound));
        assert_eq!(t.method, Some(Method::HookeJeeves));
        assert_eq!(
            t.starts,
            vec![
                Start::Zero,
                Start::Pilot,
                Start::Random(3),
                Start::Schedule(vec![1.0, -2.5])
            ]
        );
        let labels: Vec<String> = t.starts.iter().map(Start::label).collect();
        assert_eq!(labels, ["zero", "pilot", "random:3", "schedule"]);
    }

    #[test]
    fn misspelt_values_are_located_with_a_suggestion() {
        let e = parse("name = \"a\"\nlane = \"northbond\"\n").unwrap_err();
        assert!(e.message.starts_with("t.toml:2:8: lane = \"northbond\": unknown variant `northbond`, expected `northbound` or `southbound`; did you mean `northbound`?"), "{e}");
        let e = parse("name = \"a\"\nmethod = \"powel\"\n").unwrap_err();
        assert!(e.message.ends_with("did you mean `powell`?"), "{e}");
        let e = parse("name = \"a\"\nstarts = [\"zero\", \"pilots\"]\n").unwrap_err();
        assert!(e.message.starts_with("t.toml:2:19:"), "{e}");
        assert!(e.message.ends_with("did you mean `pilot`?"), "{e}");
        for bad in ["random:0", "random:x", "random:100001"] {
            let e = parse(&format!("name = \"a\"\nstarts = [{bad:?}]\n")).unwrap_err();
            assert!(e.message.contains("1..=100000"), "{e}");
        }
        let e = parse("name = \"a\"\nstarts = [{ schedul = [1.0] }]\n").unwrap_err();
        assert!(e.message.contains("did you mean `schedule`?"), "{e}");
        let e = parse("name = \"a\"\nnmae = 1\n").unwrap_err();
        assert!(e.message.contains("did you mean `name`?"), "{e}");
    }

    #[test]
    fn problems_are_placed() {
        let src = Source::new("t.toml", "name = \"a\"\n[ship]\nspeed_kn = 0.0\n");
        let e = Problem::from(speed_kn("ship.speed_kn", 0.0).unwrap_err()).place(&src);
        assert_eq!(
            e.message,
            "t.toml:3:12: invalid ship.speed_kn = 0: expected a speed > 0 (the model needs way on)"
        );
        let e = Problem::from(FieldError::new(
            "ship.x",
            "\"bbx\"",
            "expected \"a\" or \"bbb\"",
        ))
        .place(&src);
        assert!(e.message.ends_with("; did you mean `bbb`?"), "{e}");
        let e = Problem::table("ship", Error::run("diverged")).place(&src);
        assert_eq!(e.message, "t.toml:2:1: ship: diverged");
        assert!(e.is_run_failure());
        assert!(Problem::table("ship", Error::run("x")).is_run_failure());
        assert_eq!(
            Problem::from(header("..").unwrap_err())
                .in_file("f.toml")
                .message,
            "f.toml: invalid name = \"..\": a name may not start with '.' (it names output files)"
        );
        assert_eq!(speed_kn("v_kn", 10.0).unwrap(), 10.0);
        assert!(speed_kn("v_kn", f64::NAN).is_err());
        assert!(speed_kn("v_kn", 40.0).is_ok());
        assert_eq!(
            speed_kn("s.v_kn", 41.0).unwrap_err().reason,
            "expected 0.1 <= v_kn <= 40 kn"
        );
        assert_eq!(start_time("t", None).unwrap(), None);
        assert!(start_time("t", Some("2026-06-31T00:00:00Z")).is_err());
    }

    #[test]
    fn rudder_orders_one_message_for_beyond_the_bound_and_not_finite() {
        let at = |i: usize| format!("x[{i}]");
        // The bound itself is a valid order, on either side.
        assert!(rudder_orders(&[20.0, -20.0, 0.0], 20.0, "N-ideal-20", at).is_ok());
        assert!(rudder_orders(&[], 20.0, "N-ideal-20", at).is_ok());
        let msg = |x: &[f64]| {
            rudder_orders(x, 20.0, "N-ideal-20", at)
                .unwrap_err()
                .to_string()
        };
        let tail = "expected a finite order within ±20 deg, the rudder bound of case N-ideal-20";
        assert_eq!(msg(&[0.0, 20.5]), format!("invalid x[1] = 20.5: {tail}"));
        assert_eq!(msg(&[-21.0]), format!("invalid x[0] = -21: {tail}"));
        assert_eq!(
            msg(&[0.0, 0.0, f64::NAN]),
            format!("invalid x[2] = NaN: {tail}")
        );
        assert_eq!(msg(&[f64::INFINITY]), format!("invalid x[0] = inf: {tail}"));
        assert_eq!(
            msg(&[f64::NEG_INFINITY]),
            format!("invalid x[0] = -inf: {tail}")
        );
        assert_eq!(msg(&[1e300]), format!("invalid x[0] = 1e300: {tail}"));
        // The first bad order is named, whatever comes after it.
        assert_eq!(
            msg(&[0.0, 25.0, f64::NAN]),
            format!("invalid x[1] = 25: {tail}")
        );
    }

    #[test]
    fn ship_section_problems() {
        let base = Path::new(".");
        assert!(ship("kvlcc2", "full", base, "ship").is_ok());
        match ship("kvlc2", "full", base, "ship[1]") {
            Err(Problem::Field(f)) => {
                assert_eq!(f.field, "ship[1].name");
                assert!(f.candidates.iter().any(|c| c == "kvlcc2"));
            }
            other => panic!("{other:?}"),
        }
        match ship("kvlcc2", "huge", base, "ship") {
            Err(Problem::Field(f)) => assert_eq!(f.field, "ship.scale"),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn dicts_have_no_positions() {
        let v: toml::Value = toml::from_str("name = \"a\"\nspeed_kn = -1.0\n").unwrap();
        let src = dict_source(&v, "<dict>").unwrap();
        let e = Problem::from(speed_kn("speed_kn", -1.0).unwrap_err()).place(&src);
        assert!(
            e.message.starts_with("<dict>: invalid speed_kn = -1:"),
            "{e}"
        );
    }
}
