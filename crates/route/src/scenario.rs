//! Routing scenarios: a TOML file naming the ship, the two ends, the departures, the weather
//! (synthetic unless files are named) and the search budgets; [`run_scenario`] sails every
//! case (each direction × each departure) and reports the great circle, the seed's Powell
//! and the optimised route.
//!
//! Cases are independent and each is deterministic, so the report is bit-identical for any
//! number of threads.

use crate::dp::Lattice;
use crate::error::{Error, Result};
use crate::optimize::{optimize_route, RouteSearch};
use crate::path::RoutePath;
use crate::voyage::{Autopilot, VoyageResult, VoyageSettings};
use front::FieldError;
use serde::{Deserialize, Serialize};
use shipdyn::environment::Conditions;
use shipdyn::units::{kg_to_t, rps_to_rpm, s_to_h, w_to_kw, M_PER_NM, S_PER_H};
use std::path::{Path, PathBuf};
use waterway::ocean::METRES_PER_NM;
use waterway::LatLon;
use weather::WeatherField;

/// A named position.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Place {
    /// Name.
    pub name: String,
    /// Latitude \[deg\].
    pub lat: f64,
    /// Longitude \[deg\].
    pub lon: f64,
}

/// The `[voyage]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VoyageSpec {
    /// One end (the start of the eastbound/outbound case).
    pub from: Place,
    /// The other end.
    pub to: Place,
    /// `"outbound"` (from → to) and/or `"return"` (to → from).
    pub directions: Vec<String>,
    /// Departures, ISO 8601 UTC.
    pub departures_utc: Vec<String>,
    /// Calm-water speed: it fixes the propeller speed (mode `fixed_rpm`), and the ETA (mode
    /// `fixed_eta`: the great circle's length at this speed) \[kn\].
    pub speed_kn: f64,
    /// `"fixed_rpm"` (the seed's mode: the calm-water propeller speed of `speed_kn` for every
    /// route) or `"fixed_eta"` (per route, the propeller speed that arrives at the great
    /// circle's ETA, see [`crate::eta`]).
    #[serde(default = "default_mode")]
    pub mode: String,
    /// Largest significant wave height a route may meet \[m\] (none: no limit).
    pub max_hs_m: Option<f64>,
    /// Time step \[s\], in `[MIN_DT_S, 20]`.
    #[serde(default = "default_dt")]
    pub dt_s: f64,
}

fn default_mode() -> String {
    "fixed_rpm".into()
}
fn default_dt() -> f64 {
    10.0
}

/// The `[autopilot]` table (seed eq. 17).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutopilotSpec {
    /// Cross-track gain \[deg of rudder per 100 m\].
    pub c0_deg_per_100m: f64,
    /// Heading gain \[deg per deg\].
    pub c1: f64,
    /// Yaw-rate gain \[deg per deg/s = s\].
    pub c2_s: f64,
    /// Rudder order limit \[deg\].
    pub rudder_limit_deg: f64,
}

/// The `[search]` table.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchSpec {
    /// Interior Bézier control points.
    pub control_points: usize,
    /// Bound on the control offsets \[nm\].
    pub max_offset_nm: f64,
    /// Voyage simulations per Powell run.
    pub max_evals: usize,
    /// Powell budget with `--quick`.
    pub quick_max_evals: usize,
    /// DP stage spacing \[nm\].
    pub stage_nm: f64,
    /// DP lateral extent \[nm\].
    pub lattice_offset_nm: f64,
    /// DP offset step \[nm\].
    pub lattice_step_nm: f64,
    /// DP largest offset change per stage \[nm\].
    pub lattice_jump_nm: f64,
}

/// The `[weather]` table: files, or synthetic when empty.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeatherSpec {
    /// GRIB2/NetCDF files, relative to the scenario file.
    #[serde(default)]
    pub files: Vec<PathBuf>,
}

/// The `[land]` table.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandSpec {
    /// GeoJSON land polygons, relative to the scenario file (none: no land check).
    pub file: Option<PathBuf>,
    /// GeoJSON polygons a route must not enter (traffic-free areas, ice, piracy zones),
    /// relative to the scenario file; checked as land.
    pub exclusion_zones: Option<PathBuf>,
}

/// A waypoint of the fixed leg.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LegPoint {
    /// Name.
    pub name: String,
    /// Latitude \[deg\].
    pub lat: f64,
    /// Longitude \[deg\].
    pub lon: f64,
    /// Calm-water speed on the segment to the next waypoint \[kn\] (none: the ocean leg's
    /// propeller speed); none on the last waypoint.
    pub speed_kn: Option<f64>,
}

/// The `[fixed_leg]` table: a leg of fixed waypoints between a port and one end of the ocean
/// leg (see [`crate::fixed_leg`]).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixedLegSpec {
    /// Name.
    pub name: String,
    /// The end of the ocean leg it joins: `"from"` or `"to"` (`voyage.from`/`voyage.to`).
    pub joins: String,
    /// Waypoints from the port to the joined end (the last is that end).
    pub waypoints: Vec<LegPoint>,
}

/// A routing scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Name.
    pub name: String,
    /// Ship (built-in name or path) and scale.
    pub ship: String,
    /// Scale of the ship file.
    #[serde(default = "default_scale")]
    pub scale: String,
    /// The voyage.
    pub voyage: VoyageSpec,
    /// Autopilot gains.
    pub autopilot: AutopilotSpec,
    /// Search budgets.
    pub search: SearchSpec,
    /// Weather.
    #[serde(default)]
    pub weather: WeatherSpec,
    /// Land mask.
    #[serde(default)]
    pub land: LandSpec,
    /// A fixed leg between a port and an end of the ocean leg (none: the voyage is the ocean
    /// leg).
    #[serde(default)]
    pub fixed_leg: Option<FixedLegSpec>,
    /// Directory of the file (for relative weather paths).
    #[serde(skip)]
    pub base_dir: PathBuf,
}

fn default_scale() -> String {
    "full".into()
}

/// `Ok` when `ok` holds for a finite `v`, else a [`FieldError`] naming the field, the value
/// and `expected`.
fn check(field: &str, v: f64, ok: bool, expected: &str) -> std::result::Result<(), FieldError> {
    if ok && v.is_finite() {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            front::source::short_number(v),
            expected,
        ))
    }
}

/// The modes of `voyage.mode`.
pub const MODES: [&str; 2] = ["fixed_rpm", "fixed_eta"];
/// Shortest `voyage.dt_s` \[s\].
pub const MIN_DT_S: f64 = 0.1;

/// The values of `voyage.directions`.
pub const DIRECTIONS: [&str; 2] = ["outbound", "return"];

impl Scenario {
    /// Checks every field against its allowed range, the first failure as a [`FieldError`]
    /// (dotted field, value as written, what is allowed, names a misspelt value may have
    /// meant); the ship and the files named are checked by [`from_source`].
    pub fn validate(&self) -> std::result::Result<(), FieldError> {
        front::safe_name("name", &self.name)?;
        let v = &self.voyage;
        for (name, p) in [("voyage.from", &v.from), ("voyage.to", &v.to)] {
            front::safe_name(&format!("{name}.name"), &p.name)?;
            front::in_range(&format!("{name}.lat"), p.lat, -90.0, 90.0, "deg")?;
            front::in_range(&format!("{name}.lon"), p.lon, -180.0, 180.0, "deg")?;
        }
        if waterway::ocean::Geodesic::new(
            LatLon::new(v.from.lat, v.from.lon),
            LatLon::new(v.to.lat, v.to.lon),
        )
        .is_none_or(|g| g.distance < 10.0 * METRES_PER_NM)
        {
            return Err(FieldError::new(
                "voyage.to",
                format!("{}, {}", v.to.lat, v.to.lon),
                "expected an end at least 10 nm from voyage.from and not antipodal to it",
            ));
        }
        check(
            "voyage.speed_kn",
            v.speed_kn,
            v.speed_kn > 0.0 && v.speed_kn <= 40.0,
            "expected 0 < speed_kn <= 40 kn",
        )?;
        // From 0.1 s: dt_s = 5e-324 passed `> 0` and the voyage loop never ended (400 h in
        // 5e-324 s steps); at 0.1 s a voyage is at most 1.44e7 steps.
        check(
            "voyage.dt_s",
            v.dt_s,
            (MIN_DT_S..=20.0).contains(&v.dt_s),
            "expected 0.1 <= dt_s <= 20 s (RK4 with the autopilot diverges from 24 s)",
        )?;
        if !MODES.contains(&v.mode.as_str()) {
            return Err(FieldError::new(
                "voyage.mode",
                front::source::quoted(&v.mode),
                "expected \"fixed_rpm\" (the seed's mode) or \"fixed_eta\" (arrive at the great circle's ETA)",
            )
            .with_candidates(&MODES));
        }
        if let Some(h) = v.max_hs_m {
            check(
                "voyage.max_hs_m",
                h,
                h > 0.0 && h <= 30.0,
                "expected 0 < max_hs_m <= 30 m",
            )?;
        }
        if v.directions.is_empty() {
            return Err(FieldError::new(
                "voyage.directions",
                "[]",
                "expected one or both of \"outbound\", \"return\"",
            ));
        }
        for (i, d) in v.directions.iter().enumerate() {
            if !DIRECTIONS.contains(&d.as_str()) {
                return Err(FieldError::new(
                    format!("voyage.directions[{i}]"),
                    front::source::quoted(d),
                    "expected \"outbound\" (from -> to) or \"return\" (to -> from)",
                )
                .with_candidates(&DIRECTIONS));
            }
            if v.directions[..i].contains(d) {
                return Err(FieldError::new(
                    format!("voyage.directions[{i}]"),
                    front::source::quoted(d),
                    "given twice",
                ));
            }
        }
        if v.departures_utc.is_empty() {
            return Err(FieldError::new(
                "voyage.departures_utc",
                "[]",
                "expected at least one departure (ISO 8601 UTC, e.g. \"2008-12-06T00:00Z\")",
            ));
        }
        for (i, d) in v.departures_utc.iter().enumerate() {
            let field = format!("voyage.departures_utc[{i}]");
            if let Err(e) = weather::time::parse_iso(d, &field) {
                let reason = match e {
                    weather::Error::Invalid { expected, .. } => expected,
                    e => e.to_string(),
                };
                return Err(FieldError::new(
                    field,
                    front::source::quoted(d),
                    format!("{reason} (expected ISO 8601 UTC, e.g. \"2008-12-06T00:00Z\")"),
                ));
            }
            if v.departures_utc[..i].contains(d) {
                return Err(FieldError::new(
                    field,
                    front::source::quoted(d),
                    "given twice",
                ));
            }
        }
        let a = &self.autopilot;
        front::in_range(
            "autopilot.c0_deg_per_100m",
            a.c0_deg_per_100m,
            0.0,
            100.0,
            "deg per 100 m",
        )?;
        front::in_range("autopilot.c1", a.c1, 0.0, 100.0, "deg per deg")?;
        front::in_range("autopilot.c2_s", a.c2_s, 0.0, 1000.0, "s")?;
        check(
            "autopilot.rudder_limit_deg",
            a.rudder_limit_deg,
            a.rudder_limit_deg > 0.0 && a.rudder_limit_deg <= 35.0,
            "expected 0 < rudder_limit_deg <= 35 deg",
        )?;
        let q = &self.search;
        if q.control_points == 0 || q.control_points > 20 {
            return Err(FieldError::new(
                "search.control_points",
                q.control_points,
                "expected 1 <= control_points <= 20",
            ));
        }
        for (name, n) in [
            ("search.max_evals", q.max_evals),
            ("search.quick_max_evals", q.quick_max_evals),
        ] {
            if n == 0 || n > 100_000 {
                return Err(FieldError::new(
                    name,
                    n,
                    "expected 1 <= evaluations <= 100000",
                ));
            }
        }
        check(
            "search.max_offset_nm",
            q.max_offset_nm,
            q.max_offset_nm > 0.0 && q.max_offset_nm <= 3000.0,
            "expected 0 < max_offset_nm <= 3000 nm",
        )?;
        check(
            "search.stage_nm",
            q.stage_nm,
            q.stage_nm >= 10.0 && q.stage_nm <= 2000.0,
            "expected 10 <= stage_nm <= 2000 nm",
        )?;
        check(
            "search.lattice_step_nm",
            q.lattice_step_nm,
            q.lattice_step_nm >= 1.0 && q.lattice_step_nm <= 1000.0,
            "expected 1 <= lattice_step_nm <= 1000 nm",
        )?;
        check(
            "search.lattice_jump_nm",
            q.lattice_jump_nm,
            q.lattice_jump_nm > 0.0 && q.lattice_jump_nm <= 3000.0,
            "expected 0 < lattice_jump_nm <= 3000 nm",
        )?;
        front::in_range(
            "search.lattice_offset_nm",
            q.lattice_offset_nm,
            0.0,
            3000.0,
            "nm",
        )?;
        if q.lattice_offset_nm / q.lattice_step_nm > 200.0 {
            return Err(FieldError::new(
                "search.lattice_step_nm",
                front::source::short_number(q.lattice_step_nm),
                format!(
                    "expected at most 200 lattice offsets each side (lattice_offset_nm / lattice_step_nm = {:.0})",
                    q.lattice_offset_nm / q.lattice_step_nm
                ),
            ));
        }
        if let Some(l) = &self.fixed_leg {
            self.validate_leg(l)?;
        }
        Ok(())
    }

    /// The `[fixed_leg]` table's fields.
    fn validate_leg(&self, l: &FixedLegSpec) -> std::result::Result<(), FieldError> {
        front::safe_name("fixed_leg.name", &l.name)?;
        let end = match l.joins.as_str() {
            "from" => &self.voyage.from,
            "to" => &self.voyage.to,
            _ => {
                return Err(FieldError::new(
                    "fixed_leg.joins",
                    front::source::quoted(&l.joins),
                    "expected \"from\" (joins voyage.from) or \"to\" (joins voyage.to)",
                )
                .with_candidates(&["from", "to"]))
            }
        };
        let n = l.waypoints.len();
        if !(2..=100).contains(&n) {
            return Err(FieldError::new(
                "fixed_leg.waypoints",
                n,
                "expected 2 to 100 waypoints, from the port to the joined end",
            ));
        }
        for (i, w) in l.waypoints.iter().enumerate() {
            let f = format!("fixed_leg.waypoints[{i}]");
            front::safe_name(&format!("{f}.name"), &w.name)?;
            front::in_range(&format!("{f}.lat"), w.lat, -90.0, 90.0, "deg")?;
            front::in_range(&format!("{f}.lon"), w.lon, -180.0, 180.0, "deg")?;
            match (w.speed_kn, i + 1 == n) {
                (Some(v), false) => check(
                    &format!("{f}.speed_kn"),
                    v,
                    (1.0..=40.0).contains(&v),
                    "expected 1 <= speed_kn <= 40 kn",
                )?,
                (Some(v), true) => {
                    return Err(FieldError::new(
                        format!("{f}.speed_kn"),
                        front::source::short_number(v),
                        "the last waypoint ends the leg: no speed after it",
                    ))
                }
                (None, _) => {}
            }
            if i > 0 {
                let p = &l.waypoints[i - 1];
                if waterway::ocean::Geodesic::new(
                    LatLon::new(p.lat, p.lon),
                    LatLon::new(w.lat, w.lon),
                )
                .is_none_or(|g| g.distance < 0.05 * METRES_PER_NM)
                {
                    return Err(FieldError::new(
                        f,
                        format!("{}, {}", w.lat, w.lon),
                        "expected at least 0.05 nm from the waypoint before",
                    ));
                }
            }
        }
        let last = &l.waypoints[n - 1];
        if (last.lat, last.lon) != (end.lat, end.lon) {
            return Err(FieldError::new(
                format!("fixed_leg.waypoints[{}]", n - 1),
                format!("{}, {}", last.lat, last.lon),
                format!(
                    "expected the joined end voyage.{} ({}, {}): the leg ends where the ocean leg starts",
                    l.joins, end.lat, end.lon
                ),
            ));
        }
        Ok(())
    }

    /// The checks that need the files the scenario names (relative to `base_dir`): the
    /// ship, the weather files and the land mask exist.
    fn check_files(
        &self,
    ) -> std::result::Result<(), std::result::Result<FieldError, front::Error>> {
        let ship =
            front::ship::load_field(&self.ship, &self.scale, &self.base_dir, "ship", "scale")?;
        // Every route burns fuel (seed eqs. 5-9): a ship without an engine or K_Q is refused
        // here, located at `ship`, before any case runs (it used to fail in the first voyage,
        // without the file or line).
        let fuel = ship.engine.is_some()
            && ship
                .propeller_model()
                .torque_coefficient(0.5)
                .is_some_and(f64::is_finite);
        if !fuel {
            return Err(Ok(FieldError::new(
                "ship",
                front::source::quoted(&self.ship),
                format!(
                    "needs an [engine] and a propeller with K_Q for fuel; this ship at scale {} has {}",
                    self.scale,
                    match (ship.engine.is_some(), ship.propeller_model().torque_coefficient(0.5).is_some()) {
                        (false, false) => "neither",
                        (false, true) => "no [engine]",
                        _ => "no K_Q",
                    }
                ),
            )));
        }
        for (i, f) in self.weather.files.iter().enumerate() {
            if let Some(why) = front::source::file_problem(&self.base_dir.join(f)) {
                return Err(Ok(FieldError::new(
                    format!("weather.files[{i}]"),
                    front::source::quoted(&f.display().to_string()),
                    why,
                )));
            }
        }
        for (name, f) in [
            ("land.file", &self.land.file),
            ("land.exclusion_zones", &self.land.exclusion_zones),
        ] {
            if let Some(f) = f {
                if let Some(why) = front::source::file_problem(&self.base_dir.join(f)) {
                    return Err(Ok(FieldError::new(
                        name,
                        front::source::quoted(&f.display().to_string()),
                        why,
                    )));
                }
            }
        }
        Ok(())
    }

    /// Parses and checks scenario text; `origin` names it in errors, `base_dir` resolves its
    /// paths (errors located as in [`from_source`]).
    pub fn from_toml(
        text: &str,
        origin: &str,
        base_dir: &Path,
    ) -> std::result::Result<Scenario, front::Error> {
        from_source(&front::Source::new(origin, text), base_dir)
    }

    /// Reads a scenario file (see [`load`]).
    pub fn load(path: &Path) -> std::result::Result<Scenario, front::Error> {
        load(path)
    }
}

/// Reads and checks a scenario file, every error one line located in it:
/// `FILE:LINE:COL: invalid FIELD = VALUE: what is allowed` (see `front::Source`).
pub fn load(path: &Path) -> std::result::Result<Scenario, front::Error> {
    let src = front::Source::read(path)?;
    from_source(&src, &front::source::base_of(path))
}

/// Parses and checks the scenario in `src` (a file's text, or TOML made from a Python dict,
/// where messages name the field without a position); `base` resolves the paths in it.
pub fn from_source(
    src: &front::Source,
    base: &Path,
) -> std::result::Result<Scenario, front::Error> {
    let mut s: Scenario = src.parse()?;
    s.base_dir = base.to_path_buf();
    s.validate().map_err(|e| src.invalid(&e))?;
    s.check_files().map_err(|e| match e {
        Ok(f) => src.invalid(&f),
        Err(e) => e,
    })?;
    Ok(s)
}

/// The boundary's classification: bad input (a field, a file, weather that does not cover the
/// voyage, a route start on land) exits 2, a voyage that did not arrive exits 1.
impl From<Error> for front::Error {
    fn from(e: Error) -> front::Error {
        match e {
            Error::Invalid {
                field,
                value,
                expected,
            } => front::Error::input(format!("invalid {field} = {value}: {expected}")),
            Error::NotArrived(_) | Error::Infeasible(_) => front::Error::run(e.to_string()),
            e => front::Error::input(e.to_string()),
        }
    }
}
/// Figures of one route in a case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RouteFigures {
    /// Fuel \[t\].
    pub fuel_t: f64,
    /// Distance sailed \[nm\].
    pub distance_nm: f64,
    /// Passage time \[h\].
    pub time_h: f64,
    /// Mean brake power \[kW\].
    pub mean_bhp_kw: f64,
    /// Largest Hs met \[m\].
    pub max_hs_m: f64,
    /// Largest cross-track distance \[m\].
    pub max_xte_m: f64,
    /// Propeller speed \[rpm\] (the calm-water one at fixed rpm, solved at fixed ETA).
    pub rpm: f64,
    /// Whether the route arrived and met every limit (land, exclusion zones, Hs).
    pub feasible: bool,
    /// Why not, naming the first place (and time, for the Hs limit); `null` when feasible.
    pub infeasible: Option<String>,
    /// Route offsets \[nm, + right of the great circle\].
    pub offsets_nm: Vec<f64>,
    /// Waypoints \[lat, lon\] in sailing order: the ocean route's about every 100 nm, and the
    /// fixed leg's own (before them eastbound, after them westbound).
    pub waypoints: Vec<[f64; 2]>,
    /// The fixed leg's part of the figures above (`null` without a leg): fuel, distance, time
    /// are the totals' leg part, the ocean part is the rest.
    pub fixed_leg: Option<LegFigures>,
    /// Propeller speed \[rev/s\] exactly as sailed (for [`replay`]; not in the JSON).
    #[serde(skip)]
    pub n: f64,
}

/// The fixed leg's part of a reported route.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegFigures {
    /// Name of the leg.
    pub name: String,
    /// Fuel \[t\].
    pub fuel_t: f64,
    /// Distance sailed \[nm\].
    pub distance_nm: f64,
    /// Time \[h\].
    pub time_h: f64,
    /// Its departure (ISO; the case's eastbound, the ocean arrival westbound).
    pub departure_utc: String,
}

/// A case's fixed leg as sailed with one route: the leg, whether it comes first, its
/// departure \[s since 1970\] and voyage.
pub struct SailedLeg<'a> {
    /// The leg in sailing order.
    pub leg: &'a crate::fixed_leg::FixedLeg,
    /// Whether it is sailed before the ocean leg.
    pub first: bool,
    /// Its departure \[s since 1970\].
    pub departure: f64,
    /// Its voyage.
    pub voyage: &'a VoyageResult,
}

/// The route's waypoints about every 100 nm (the end included) as \[lat, lon\].
fn sparse_waypoints(path: &RoutePath) -> Vec<[f64; 2]> {
    let pts = path.points();
    let every = (pts.len() / 45).max(1);
    let mut waypoints: Vec<[f64; 2]> = pts.iter().step_by(every).map(|p| [p.lat, p.lon]).collect();
    let last = path.end();
    if waypoints.last() != Some(&[last.lat, last.lon]) {
        waypoints.push([last.lat, last.lon]);
    }
    waypoints
}

/// The figures of a route: its ocean voyage `ocean` along `path` and, with a fixed leg, the
/// leg's voyage chained before or after it.
fn figures(
    ocean: &VoyageResult,
    path: &RoutePath,
    offsets_nm: &[f64],
    n: f64,
    infeasible: Option<String>,
    leg: Option<SailedLeg>,
) -> RouteFigures {
    let mut waypoints = sparse_waypoints(path);
    let (total, fixed_leg);
    let v = match &leg {
        None => {
            fixed_leg = None;
            ocean
        }
        Some(l) => {
            let pts: Vec<[f64; 2]> = l.leg.points().iter().map(|p| [p.lat, p.lon]).collect();
            if l.first {
                waypoints = pts[..pts.len() - 1]
                    .iter()
                    .copied()
                    .chain(waypoints)
                    .collect();
                total = crate::fixed_leg::chain(l.voyage, ocean);
            } else {
                waypoints.extend_from_slice(&pts[1..]);
                total = crate::fixed_leg::chain(ocean, l.voyage);
            }
            fixed_leg = Some(LegFigures {
                name: l.leg.name.clone(),
                fuel_t: kg_to_t(l.voyage.fuel),
                distance_nm: l.voyage.distance / METRES_PER_NM,
                time_h: s_to_h(l.voyage.duration),
                departure_utc: weather::time::format_iso(l.departure),
            });
            &total
        }
    };
    RouteFigures {
        fuel_t: kg_to_t(v.fuel),
        distance_nm: v.distance / METRES_PER_NM,
        time_h: s_to_h(v.duration),
        mean_bhp_kw: w_to_kw(v.mean_brake_power),
        max_hs_m: v.max_hs,
        max_xte_m: v.max_xte,
        rpm: rps_to_rpm(n),
        feasible: infeasible.is_none(),
        infeasible,
        offsets_nm: offsets_nm.to_vec(),
        waypoints,
        fixed_leg,
        n,
    }
}

/// One case of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseReport {
    /// `"<from>-<to> <departure>"`.
    pub name: String,
    /// `outbound` or `return`.
    pub direction: String,
    /// Departure (ISO).
    pub departure_utc: String,
    /// The great circle.
    pub great_circle: RouteFigures,
    /// Powell from the great circle (the seed's method).
    pub seed_powell: RouteFigures,
    /// The optimised route.
    pub optimized: RouteFigures,
    /// The DP lattice path (quasi-steady fuel \[t\] and offsets).
    pub dp_fuel_t: f64,
    /// DP offsets per stage \[nm\].
    pub dp_offsets_nm: Vec<f64>,
    /// DP lattice nodes \[lat, lon\].
    pub dp_waypoints: Vec<[f64; 2]>,
    /// Great circle minus optimised fuel \[t\].
    pub saving_t: f64,
    /// Saving in percent of the great circle.
    pub saving_pct: f64,
    /// Voyage simulations spent.
    pub evaluations: usize,
}

/// The scenario report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Scenario name.
    pub scenario: String,
    /// Cases in file order (departures × directions).
    pub cases: Vec<CaseReport>,
}

/// The per-case files, as (file name, contents): `routes.geojson` (great circle, DP path,
/// seed Powell, optimised), `optimized.rtz`, `optimized.gpx`, `results.json`.
pub fn case_files(case: &CaseReport) -> Vec<(String, String)> {
    let ll =
        |w: &[[f64; 2]]| -> Vec<LatLon> { w.iter().map(|p| LatLon::new(p[0], p[1])).collect() };
    let (gc, dp, seed, opt) = (
        ll(&case.great_circle.waypoints),
        ll(&case.dp_waypoints),
        ll(&case.seed_powell.waypoints),
        ll(&case.optimized.waypoints),
    );
    vec![
        (
            "routes.geojson".into(),
            crate::export::geojson(&[
                ("great circle", &gc),
                ("DP lattice path", &dp),
                ("seed Powell", &seed),
                ("optimized", &opt),
            ]),
        ),
        ("optimized.rtz".into(), crate::export::rtz(&case.name, &opt)),
        ("optimized.gpx".into(), crate::export::gpx(&case.name, &opt)),
        (
            "results.json".into(),
            serde_json::to_string_pretty(case).unwrap_or_default(),
        ),
    ]
}

/// Loads the scenario's weather: its files, or the synthetic December 2008 field.
pub fn scenario_weather(s: &Scenario) -> Result<WeatherField> {
    if s.weather.files.is_empty() {
        return Ok(weather::synth::SynthSpec::december_2008().build()?);
    }
    let paths: Vec<PathBuf> = s.weather.files.iter().map(|p| s.base_dir.join(p)).collect();
    let refs: Vec<&Path> = paths.iter().map(|p| p.as_path()).collect();
    Ok(weather::read_weather(&refs, None)?)
}

/// Runs every case on `threads` threads (`None`: all cores); `quick` uses the quick budget, a
/// coarser lattice and twice the time step (at most 20 s).
pub fn run_scenario(
    s: &Scenario,
    field: &WeatherField,
    threads: Option<usize>,
    quick: bool,
) -> Result<Report> {
    run_scenario_observed(s, field, threads, quick, &|_, _, _| {})
}

/// Where the scenario's weather comes from, for messages.
pub fn weather_origin(s: &Scenario) -> String {
    if s.weather.files.is_empty() {
        "synthetic weather (weather::synth, December 2008)".into()
    } else {
        let names: Vec<String> = s
            .weather
            .files
            .iter()
            .map(|f| s.base_dir.join(f).display().to_string())
            .collect();
        format!("weather.files {}", names.join(", "))
    }
}

/// What the cases of a scenario share: the ship, its propeller speed, the autopilot, the
/// search budgets and the DP lattice (quick or full).
pub struct Setup {
    /// The ship.
    pub ship: shipdyn::Ship,
    /// Calm-water speed \[m/s\].
    pub u: f64,
    /// Propeller speed for `u` in calm water \[rev/s\] (mode `fixed_rpm`).
    pub n: f64,
    /// Autopilot of seed eq. 17.
    pub autopilot: Autopilot,
    /// Powell's settings (land mask included).
    pub search: RouteSearch,
    /// The DP lattice.
    pub lattice: Lattice,
    /// Time step \[s\].
    pub dt: f64,
    /// Mode `fixed_eta`: each route's rpm solved for the great circle's ETA.
    pub fixed_eta: bool,
    /// The fixed leg as listed (port → joined end) and whether it joins `voyage.from`.
    pub fixed_leg: Option<(crate::fixed_leg::FixedLeg, bool)>,
}

impl Setup {
    /// The shared settings of `s` (`quick`: the quick budget, a lattice twice as coarse, twice
    /// the time step up to 20 s).
    pub fn new(s: &Scenario, quick: bool) -> Result<Setup> {
        let ship = front::ship::load_in(&s.ship, &s.scale, &s.base_dir).map_err(|e| {
            Error::invalid(
                "ship",
                &s.ship,
                &match e {
                    front::ship::ShipProblem::UnknownName => {
                        "not a built-in ship nor a file".into()
                    }
                    front::ship::ShipProblem::Scale { reason } => reason,
                    front::ship::ShipProblem::File(e) => e.message,
                },
            )
        })?;
        let u = s.voyage.speed_kn * M_PER_NM / S_PER_H;
        let n = shipdyn::propulsion::rps_for_speed(&ship, u, &Conditions::default(), 0.0)
            .map_err(|e| Error::invalid("voyage.speed_kn", s.voyage.speed_kn, &e.to_string()))?;
        let a = &s.autopilot;
        let autopilot = Autopilot {
            c0: a.c0_deg_per_100m.to_radians() / 100.0,
            c1: a.c1,
            c2: a.c2_s,
            rudder_limit: a.rudder_limit_deg.to_radians(),
        };
        let q = &s.search;
        let mask = |f: &Option<PathBuf>| -> Result<_> {
            Ok(match f {
                Some(f) => Some(std::sync::Arc::new(crate::land::LandMask::load(
                    &s.base_dir.join(f),
                )?)),
                None => None,
            })
        };
        let land = mask(&s.land.file)?;
        let exclusion = mask(&s.land.exclusion_zones)?;
        let search = RouteSearch {
            control_points: q.control_points,
            max_offset_nm: q.max_offset_nm,
            max_evals: if quick {
                q.quick_max_evals
            } else {
                q.max_evals
            },
            land,
            exclusion,
            max_hs: s.voyage.max_hs_m,
            ..RouteSearch::default()
        };
        let lattice = Lattice {
            stage_nm: if quick { 2.0 * q.stage_nm } else { q.stage_nm },
            max_offset_nm: q.lattice_offset_nm,
            offset_step_nm: if quick {
                2.0 * q.lattice_step_nm
            } else {
                q.lattice_step_nm
            },
            max_jump_nm: q.lattice_jump_nm,
        };
        // --quick: twice the step, up to 20 s (fuel within 1e-6 of dt 1 s in the tests).
        let dt = if quick {
            (2.0 * s.voyage.dt_s).min(20.0).max(s.voyage.dt_s)
        } else {
            s.voyage.dt_s
        };
        let fixed_leg = match &s.fixed_leg {
            Some(l) => Some((fixed_leg(l, &ship, u, n, &search)?, l.joins == "from")),
            None => None,
        };
        Ok(Setup {
            ship,
            u,
            n,
            autopilot,
            search,
            lattice,
            dt,
            fixed_eta: s.voyage.mode == "fixed_eta",
            fixed_leg,
        })
    }

    /// The fixed leg of a case sailing `direction`, in sailing order, and whether it comes
    /// before the ocean leg (it does when the case starts at the end the leg joins).
    pub fn leg_for(&self, direction: &str) -> Result<Option<(crate::fixed_leg::FixedLeg, bool)>> {
        match &self.fixed_leg {
            None => Ok(None),
            Some((leg, joins_from)) => {
                if (direction == "outbound") == *joins_from {
                    Ok(Some((leg.clone(), true)))
                } else {
                    Ok(Some((leg.reversed()?, false)))
                }
            }
        }
    }

    /// The search of a case whose great circle is `gc_len` \[m\] long: at fixed ETA, the ETA
    /// is the great circle's length at the scenario's calm-water speed.
    pub fn search_for(&self, gc_len: f64) -> RouteSearch {
        RouteSearch {
            mode: if self.fixed_eta {
                crate::optimize::Mode::FixedEta {
                    duration: gc_len / self.u,
                }
            } else {
                crate::optimize::Mode::FixedRpm
            },
            ..self.search.clone()
        }
    }

    /// The voyage settings of a departure on a great circle `gc_len` \[m\] long.
    pub fn settings(&self, departure: f64, gc_len: f64, record_every: usize) -> VoyageSettings {
        VoyageSettings {
            departure,
            dt: self.dt,
            n: self.n,
            autopilot: self.autopilot,
            max_duration: 2.0 * gc_len / self.u,
            record_every,
        }
    }
}

/// The scenario's fixed leg (port → joined end), each segment at its calm-water speed (or the
/// ocean leg's `u`, `n`), checked clear of land and the exclusion zones (an input error naming
/// the first point otherwise).
fn fixed_leg(
    l: &FixedLegSpec,
    ship: &shipdyn::Ship,
    u: f64,
    n: f64,
    search: &RouteSearch,
) -> Result<crate::fixed_leg::FixedLeg> {
    let points: Vec<LatLon> = l
        .waypoints
        .iter()
        .map(|w| LatLon::new(w.lat, w.lon))
        .collect();
    let mut speeds = Vec::new();
    let mut rpms = Vec::new();
    for (i, w) in l.waypoints[..l.waypoints.len() - 1].iter().enumerate() {
        match w.speed_kn {
            Some(kn) => {
                let v = kn * M_PER_NM / S_PER_H;
                let r = shipdyn::propulsion::rps_for_speed(ship, v, &Conditions::default(), 0.0)
                    .map_err(|e| {
                        Error::invalid(
                            format!("fixed_leg.waypoints[{i}].speed_kn"),
                            kn,
                            &e.to_string(),
                        )
                    })?;
                speeds.push(v);
                rpms.push(r);
            }
            None => {
                speeds.push(u);
                rpms.push(n);
            }
        }
    }
    let leg = crate::fixed_leg::FixedLeg::new(&l.name, &points, &speeds, &rpms)?;
    let path = RoutePath::from_points(leg.points())?;
    match crate::optimize::check_route(search, &path, None) {
        Ok(()) => Ok(leg),
        Err(e) => Err(Error::Input(format!("fixed_leg {}: {e}", l.name))),
    }
}

/// The ends of a case: (start, end) for `direction` (`outbound`: from → to).
pub fn case_ends(s: &Scenario, direction: &str) -> (LatLon, LatLon) {
    let from = LatLon::new(s.voyage.from.lat, s.voyage.from.lon);
    let to = LatLon::new(s.voyage.to.lat, s.voyage.to.lon);
    if direction == "return" {
        (to, from)
    } else {
        (from, to)
    }
}

/// The names of a case's ends for `direction` (`outbound`: from → to), as the case is named
/// (`"{start}-{end} {departure}"`, and its output folder after it): the voyage's, so with a
/// fixed leg the port end is the leg's first waypoint (the transpacific cases are
/// `Yokohama pilot station-San Francisco ...`, not the ocean leg's `Nojima-zaki-...`).
pub fn case_end_names<'a>(s: &'a Scenario, direction: &str) -> (&'a str, &'a str) {
    let mut from = s.voyage.from.name.as_str();
    let mut to = s.voyage.to.name.as_str();
    if let Some(l) = &s.fixed_leg {
        if let Some(first) = l.waypoints.first() {
            match l.joins.as_str() {
                "from" => from = first.name.as_str(),
                "to" => to = first.name.as_str(),
                _ => {}
            }
        }
    }
    if direction == "return" {
        (to, from)
    } else {
        (from, to)
    }
}

/// Sails one reported route of `case` again (its offsets, the case's departure and
/// direction) at its propeller speed, with the fixed leg before or after it, recording a track
/// point about every `record_every_s` seconds: the time history behind a recording, and the
/// path sailed (leg and ocean route joined). Bit-identical to the voyage the report was made
/// from.
pub fn replay(
    s: &Scenario,
    field: &WeatherField,
    setup: &Setup,
    case: &CaseReport,
    route: &RouteFigures,
    record_every_s: f64,
) -> Result<(RoutePath, VoyageResult)> {
    let departure = weather::time::parse_iso(&case.departure_utc, "departure_utc")?;
    let (a, b) = case_ends(s, &case.direction);
    let gc_len = waterway::ocean::Geodesic::new(a, b)
        .ok_or_else(|| {
            Error::invalid("voyage", "from/to", "expected distinct, not antipodal ends")
        })?
        .distance;
    let every = (record_every_s / setup.dt).round().max(1.0) as usize;
    let leg = setup.leg_for(&case.direction)?;
    let sail_leg = |l: &crate::fixed_leg::FixedLeg, t: f64| {
        l.sail(
            &setup.ship,
            Some(field),
            t,
            setup.dt,
            setup.autopilot,
            every,
        )
    };
    let before = match &leg {
        Some((l, true)) => Some(sail_leg(l, departure)?),
        _ => None,
    };
    let ocean_departure = departure + before.as_ref().map_or(0.0, |v| v.duration);
    let settings = VoyageSettings {
        n: route.n,
        ..setup.settings(ocean_departure, gc_len, every)
    };
    let path = if route.offsets_nm.iter().all(|o| *o == 0.0) {
        RoutePath::great_circle(a, b, setup.search.spacing)?
    } else {
        RoutePath::bezier(a, b, &route.offsets_nm, setup.search.spacing)?
    };
    let v = crate::voyage::simulate_voyage(&setup.ship, Some(field), &path, setup.u, &settings)?;
    let join = |first: &[LatLon], second: &[LatLon]| {
        RoutePath::from_points(first.iter().chain(&second[1..]).copied().collect())
    };
    Ok(match (&leg, before) {
        (None, _) => (path, v),
        (Some((l, _)), Some(lv)) => (
            join(&l.points(), path.points())?,
            crate::fixed_leg::chain(&lv, &v),
        ),
        (Some((l, _)), None) => {
            let lv = sail_leg(l, ocean_departure + v.duration)?;
            (
                join(path.points(), &l.points())?,
                crate::fixed_leg::chain(&v, &lv),
            )
        }
    })
}

/// Where a voyage first meets a significant wave height above `limit` \[m\]: the voyage of
/// `path` at `settings` sailed again recording every step; (time \[s since 1970\], position,
/// Hs \[m\]), or `None` when it never does.
pub fn hs_exceedance(
    setup: &Setup,
    field: &WeatherField,
    path: &RoutePath,
    settings: &VoyageSettings,
    limit: f64,
) -> Result<Option<(f64, LatLon, f64)>> {
    let st = VoyageSettings {
        record_every: 1,
        ..*settings
    };
    let v = crate::voyage::simulate_voyage(&setup.ship, Some(field), path, setup.u, &st)?;
    Ok(v.track
        .iter()
        .find(|p| p.conditions.wave_height > limit)
        .map(|p| (settings.departure + p.t, p.pos, p.conditions.wave_height)))
}

/// Why a reported route is infeasible (land or an exclusion zone naming the first point, the
/// Hs limit naming the time and place it is first exceeded), `None` when it is not.
fn infeasibility(
    setup: &Setup,
    search: &RouteSearch,
    field: &WeatherField,
    path: &RoutePath,
    voyage: &VoyageResult,
    settings: &VoyageSettings,
) -> Result<Option<String>> {
    match crate::optimize::check_route(search, path, Some(voyage)) {
        Ok(()) => Ok(None),
        Err(Error::Infeasible(why)) => {
            let limit = search.max_hs.unwrap_or(f64::INFINITY);
            Ok(Some(
                match hs_exceedance(setup, field, path, settings, limit)? {
                    Some((t, p, hs)) => format!(
                        "meets Hs {hs:.2} m above max_hs_m = {limit} first at {}, lat {:.4}, lon {:.4}",
                        weather::time::format_iso(t),
                        p.lat,
                        p.lon
                    ),
                    None => why,
                },
            ))
        }
        Err(e) => Ok(Some(e.to_string())),
    }
}

/// [`run_scenario`], calling `done(case index, report, wall seconds)` from the worker thread
/// as each case finishes (progress; the wall time is not part of the report, which stays
/// bit-identical for any number of threads).
pub fn run_scenario_observed(
    s: &Scenario,
    field: &WeatherField,
    threads: Option<usize>,
    quick: bool,
    done: &(dyn Fn(usize, &CaseReport, f64) + Sync),
) -> Result<Report> {
    let setup = Setup::new(s, quick)?;
    let Setup {
        ship, u, lattice, ..
    } = &setup;
    let u = *u;
    let from = LatLon::new(s.voyage.from.lat, s.voyage.from.lon);
    let to = LatLon::new(s.voyage.to.lat, s.voyage.to.lon);
    let mut cases = Vec::new();
    for d in &s.voyage.departures_utc {
        for dir in &s.voyage.directions {
            cases.push((d.clone(), dir.clone()));
        }
    }
    let run_case = |(i, (d, dir)): (usize, &(String, String))| -> Result<CaseReport> {
        let t0 = std::time::Instant::now();
        let departure = weather::time::parse_iso(d, "voyage.departures_utc")?;
        let (a, b) = if dir == "outbound" {
            (from, to)
        } else {
            (to, from)
        };
        let (an, bn) = case_end_names(s, dir);
        let gc_len = waterway::ocean::Geodesic::new(a, b)
            .ok_or_else(|| {
                Error::invalid("voyage", "from/to", "expected distinct, not antipodal ends")
            })?
            .distance;
        let search = &setup.search_for(gc_len);
        let leg = setup.leg_for(dir)?;
        // The weather must cover the great circle's box and the fixed leg's for the voyage's
        // time.
        let gc = RoutePath::great_circle(a, b, search.spacing)?;
        let leg_time = leg.as_ref().map_or(0.0, |(l, _)| 1.5 * l.calm_duration());
        let mut boxes = vec![gc.bounds()];
        if let Some((l, _)) = &leg {
            boxes.push(RoutePath::from_points(l.points())?.bounds());
        }
        for ((south, north), (west, east)) in boxes {
            field
                .check_covers(&weather::Extent {
                    lat: (south, north),
                    lon: Some((west, east)),
                    time: Some((departure, departure + 1.2 * gc_len / u + leg_time)),
                })
                .map_err(|e| {
                    Error::Input(format!(
                        "{}: does not cover the case {an}-{bn} {d}: {e}",
                        weather_origin(s)
                    ))
                })?;
        }
        // Eastbound the fixed leg comes first and shifts the ocean departure; westbound it
        // follows each route's ocean voyage.
        let sail_leg = |l: &crate::fixed_leg::FixedLeg, t: f64| {
            l.sail(ship, Some(field), t, setup.dt, setup.autopilot, 0)
        };
        let before = match &leg {
            Some((l, true)) => Some(sail_leg(l, departure)?),
            _ => None,
        };
        let ocean_departure = departure + before.as_ref().map_or(0.0, |v| v.duration);
        let settings = setup.settings(ocean_departure, gc_len, 0);
        let r = optimize_route(ship, Some(field), a, b, u, &settings, search, lattice)?;
        // The leg's voyage with a route whose ocean voyage is `v`: (departure, voyage).
        let leg_with = |v: &VoyageResult| -> Result<Option<(f64, VoyageResult)>> {
            Ok(match (&leg, &before) {
                (None, _) => None,
                (Some(_), Some(lv)) => Some((departure, lv.clone())),
                (Some((l, _)), None) => {
                    let t = ocean_departure + v.duration;
                    Some((t, sail_leg(l, t)?))
                }
            })
        };
        let limit_hs = |why: Option<String>, lv: &Option<(f64, VoyageResult)>| match (
            why,
            lv,
            search.max_hs,
        ) {
            (None, Some((_, v)), Some(limit)) if v.max_hs > limit => Some(format!(
                "fixed leg {} meets Hs {:.2} m above max_hs_m = {limit}",
                s.fixed_leg.as_ref().map_or("", |l| l.name.as_str()),
                v.max_hs
            )),
            (why, _, _) => why,
        };
        // Every reported route is rechecked against the limits outside the optimiser.
        let why = |path: &RoutePath, v: &VoyageResult, n: f64| {
            let st = VoyageSettings { n, ..settings };
            infeasibility(&setup, search, field, path, v, &st)
        };
        let fig = |path: &RoutePath, v: &VoyageResult, offsets: &[f64], n: f64| {
            let lv = leg_with(v)?;
            let sailed = match (&leg, &lv) {
                (Some((l, first)), Some((t, v))) => Some(SailedLeg {
                    leg: l,
                    first: *first,
                    departure: *t,
                    voyage: v,
                }),
                _ => None,
            };
            let why = limit_hs(why(path, v, n)?, &lv);
            Ok::<_, Error>(figures(v, path, offsets, n, why, sailed))
        };
        let gcf = fig(
            &gc,
            &r.great_circle,
            &vec![0.0; search.control_points],
            r.great_circle_n,
        )?;
        let o = &r.optimized;
        let optf = fig(&o.path, &o.voyage, &o.offsets_nm, o.n)?;
        let sp = &r.seed_powell;
        let seedf = fig(&sp.path, &sp.voyage, &sp.offsets_nm, sp.n)?;
        let saving_t = gcf.fuel_t - optf.fuel_t;
        let report = CaseReport {
            name: format!("{an}-{bn} {d}"),
            direction: dir.clone(),
            departure_utc: weather::time::format_iso(departure),
            saving_pct: 100.0 * saving_t / gcf.fuel_t,
            great_circle: gcf,
            seed_powell: seedf,
            optimized: optf,
            dp_fuel_t: kg_to_t(r.dp.fuel),
            dp_offsets_nm: r.dp.offsets_nm.clone(),
            dp_waypoints: r.dp.path.points().iter().map(|p| [p.lat, p.lon]).collect(),
            saving_t,
            evaluations: r.optimized.evaluations + 1,
        };
        done(i, &report, t0.elapsed().as_secs_f64());
        Ok(report)
    };
    let results: Vec<Result<CaseReport>> = match threads {
        Some(1) => cases.iter().enumerate().map(run_case).collect(),
        _ => {
            use rayon::prelude::*;
            let mut b = rayon::ThreadPoolBuilder::new();
            if let Some(t) = threads {
                b = b.num_threads(t);
            }
            let pool = b
                .build()
                .map_err(|e| Error::invalid("threads", format!("{threads:?}"), &e.to_string()))?;
            pool.install(|| cases.par_iter().enumerate().map(run_case).collect())
        }
    };
    Ok(Report {
        scenario: s.name.clone(),
        cases: results.into_iter().collect::<Result<Vec<_>>>()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use shipdyn::units::h_to_s;

    fn scenario_text() -> String {
        std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/transpacific.toml"),
        )
        .unwrap()
    }

    /// The scenario with its ocean leg cut to 600 nm off Japan (Nojima-zaki → 36 N 152 E) and
    /// the 9 December departure only.
    fn short_ocean_leg(text: &str) -> String {
        text.replace("lat = 37.75, lon = -122.6917", "lat = 36.0, lon = 152.0")
            .replace(
                "departures_utc = [\"2008-12-06T00:00Z\", \"2008-12-09T00:00Z\", \"2008-12-22T00:00Z\", \"2008-12-25T00:00Z\"]",
                "departures_utc = [\"2008-12-09T00:00Z\"]",
            )
    }

    /// The scenario of `text` with a quick budget of `evals` voyages, 2 control points and a
    /// lattice ±`offset_nm`.
    fn quick_scenario(text: &str, evals: usize, offset_nm: f64) -> Scenario {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let mut s = Scenario::from_toml(text, "t.toml", &dir).unwrap();
        s.search.quick_max_evals = evals;
        s.search.control_points = 2;
        s.search.lattice_offset_nm = offset_nm;
        s
    }

    /// The synthetic December field up to 12 December.
    fn early_december() -> WeatherField {
        weather::synth::SynthSpec {
            end: weather::time::parse_iso("2008-12-12T00:00Z", "t").unwrap(),
            ..weather::synth::SynthSpec::december_2008()
        }
        .build()
        .unwrap()
    }

    /// The scenario without its fixed leg (the ocean leg alone).
    fn without_leg(text: &str) -> String {
        text[..text.find("\n[fixed_leg]").unwrap()].to_string()
    }

    /// Cases (and their output folders) are named after the voyage's ends: with the fixed leg
    /// the port (they were named after the ocean leg's end, `Nojima-zaki-San Francisco`).
    #[test]
    fn cases_are_named_after_the_voyages_ends() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let s = Scenario::from_toml(&scenario_text(), "transpacific.toml", &dir).unwrap();
        assert_eq!(
            case_end_names(&s, "outbound"),
            ("Yokohama pilot station", "San Francisco")
        );
        assert_eq!(
            case_end_names(&s, "return"),
            ("San Francisco", "Yokohama pilot station")
        );
        // A leg joining the other end names that end's port.
        let mut s2 = s.clone();
        if let Some(l) = &mut s2.fixed_leg {
            l.joins = "to".into();
        }
        assert_eq!(
            case_end_names(&s2, "outbound"),
            ("Nojima-zaki", "Yokohama pilot station")
        );
        // Without a fixed leg: the ocean leg's ends.
        let s = Scenario::from_toml(&without_leg(&scenario_text()), "t.toml", &dir).unwrap();
        assert_eq!(
            case_end_names(&s, "outbound"),
            ("Nojima-zaki", "San Francisco")
        );
    }

    #[test]
    fn the_transpacific_scenario_parses_and_bad_fields_are_named() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let s = Scenario::from_toml(&scenario_text(), "transpacific.toml", &dir).unwrap();
        assert_eq!(s.voyage.departures_utc.len(), 4);
        assert_eq!(s.voyage.directions, ["outbound", "return"]);
        let bad = scenario_text().replace("speed_kn = 25.0", "speed_kn = -3.0");
        let e = Scenario::from_toml(&bad, "t.toml", &dir)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("voyage.speed_kn = -3") && e.contains("expected"),
            "{e}"
        );
        let bad = scenario_text().replace("dt_s = 20.0", "dt_s = 60.0");
        assert!(Scenario::from_toml(&bad, "t.toml", &dir)
            .unwrap_err()
            .to_string()
            .contains("voyage.dt_s"));
        // A ship that cannot burn fuel is refused when the scenario is read, located at `ship`.
        let bad = scenario_text().replace("ship = \"container300\"", "ship = \"kvlcc2\"");
        let e = Scenario::from_toml(&bad, "t.toml", &dir)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "t.toml:9:8: invalid ship = \"kvlcc2\": needs an [engine] and a propeller with K_Q \
             for fuel; this ship at scale full has neither"
        );
        let bad = scenario_text().replace("[voyage]", "[voyage]\nbogus = 1");
        let e = Scenario::from_toml(&bad, "t.toml", &dir)
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.toml") && e.contains("bogus"), "{e}");
    }

    /// Fixed ETA through the scenario, with an Hs limit the December sea exceeds: every
    /// route arrives at the great circle's ETA at its own rpm (shown in the JSON), and each is
    /// reported infeasible naming the time and place it first meets more than the limit.
    #[test]
    fn fixed_eta_and_the_hs_limit_through_the_scenario() {
        let text = short_ocean_leg(&without_leg(&scenario_text()))
            .replace(
                "directions = [\"outbound\", \"return\"]",
                "directions = [\"outbound\"]",
            )
            .replace(
                "mode = \"fixed_rpm\"",
                "mode = \"fixed_eta\"\nmax_hs_m = 1.0",
            );
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let s = quick_scenario(&text, 6, 100.0);
        let field = early_december();
        let r = run_scenario(&s, &field, Some(1), true).unwrap();
        let c = &r.cases[0];
        let gc_len =
            waterway::ocean::Geodesic::new(LatLon::new(34.80, 140.10), LatLon::new(36.0, 152.0))
                .unwrap()
                .distance;
        let eta_h = gc_len / (25.0 * METRES_PER_NM);
        for f in [&c.great_circle, &c.seed_powell, &c.optimized] {
            assert!(
                h_to_s((f.time_h - eta_h).abs()) <= crate::eta::ETA_TOLERANCE_S,
                "{} h vs ETA {eta_h} h",
                f.time_h
            );
            assert!(f.rpm > 60.0 && f.rpm < 160.0 && f.rpm == rps_to_rpm(f.n));
            assert!(!f.feasible);
            let why = f.infeasible.as_deref().unwrap();
            assert!(
                why.starts_with("meets Hs ")
                    && why.contains("above max_hs_m = 1 first at 2008-12-09T")
                    && why.contains(", lat 3"),
                "{why}"
            );
        }
        // December weather on the great circle: not the calm-water 102.5 rpm.
        assert!(
            (c.great_circle.rpm - 102.5).abs() > 0.05,
            "{}",
            c.great_circle.rpm
        );
        let j = serde_json::to_value(c).unwrap();
        assert!(j["optimized"]["rpm"].is_f64() && j["optimized"]["infeasible"].is_string());
        assert!(j["optimized"].get("n").is_none());
        // The recording's replay sails the reported route at its own rpm, bit for bit.
        let setup = Setup::new(&s, true).unwrap();
        let (_, v) = replay(&s, &field, &setup, c, &c.optimized, 600.0).unwrap();
        assert_eq!(kg_to_t(v.fuel), c.optimized.fuel_t);
        // Bad values of the new fields are named.
        for (from, to, want) in [
            ("max_hs_m = 1.0", "max_hs_m = -1.0", "voyage.max_hs_m = -1"),
            ("mode = \"fixed_eta\"", "mode = \"fixed_ets\"", "did you mean `fixed_eta`"),
            (
                "file = \"north_pacific_land_osm_ports.geojson\"",
                "file = \"north_pacific_land_osm_ports.geojson\"\nexclusion_zones = \"nowhere.geojson\"",
                "land.exclusion_zones = \"nowhere.geojson\"",
            ),
        ] {
            let e = Scenario::from_toml(&text.replace(from, to), "t.toml", &dir)
                .unwrap_err()
                .to_string();
            assert!(e.contains(want) && e.contains("t.toml:"), "{e}");
        }
    }

    /// The Uraga Suido leg of the transpacific scenario: clear of the land mask (Natural
    /// Earth and the OSM ports, tested exactly), its length the geodesic sum of its
    /// waypoints, sailed at 12 kn in the traffic route and the ocean rpm after it.
    #[test]
    fn the_uraga_suido_leg_is_clear_of_land_and_as_long_as_its_waypoints() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let s = Scenario::from_toml(&scenario_text(), "transpacific.toml", &dir).unwrap();
        let setup = Setup::new(&s, false).unwrap();
        let (leg, joins_from) = setup.fixed_leg.clone().unwrap();
        assert!(joins_from);
        let pts = leg.points();
        let spec = s.fixed_leg.as_ref().unwrap();
        assert_eq!(pts.len(), spec.waypoints.len());
        assert_eq!(pts[0], LatLon::new(35.42, 139.7133));
        assert_eq!(pts[pts.len() - 1], LatLon::new(34.80, 140.10));
        for file in [
            "north_pacific_land_osm_ports.geojson",
            "north_pacific_land_50m.geojson",
        ] {
            let m = crate::land::LandMask::load(&dir.join(file)).unwrap();
            assert_eq!(m.first_hit(&pts), None, "{file}");
            // Exactly: also densely sampled, every waypoint at least 1 nm off the coast.
            for p in &pts[..pts.len() - 1] {
                for k in 0..16 {
                    let q =
                        waterway::vincenty_direct(*p, k as f64 * 22.5f64.to_radians(), M_PER_NM);
                    assert!(!m.contains(q), "{file}: {p:?} within 1 nm of land at {q:?}");
                }
            }
        }
        let sum: f64 = pts
            .windows(2)
            .map(|w| waterway::vincenty_inverse(w[0], w[1]).distance)
            .sum();
        assert!(
            (leg.length() - sum).abs() < 1e-6,
            "{} vs {sum}",
            leg.length()
        );
        let nm = sum / METRES_PER_NM;
        assert!(nm > 40.0 && nm < 70.0, "{nm} nm");
        // Two pieces: 12 kn to the traffic route's south end, then the ocean rpm.
        assert_eq!(leg.pieces.len(), 2);
        assert!((leg.pieces[0].speed - 12.0 * M_PER_NM / S_PER_H).abs() < 1e-12);
        assert_eq!(leg.pieces[1].n, setup.n);
        assert!(leg.pieces[0].n < 0.6 * setup.n);
        // Sailed in the synthetic December weather: about its length, about its calm time.
        let field = weather::synth::SynthSpec {
            end: weather::time::parse_iso("2008-12-08T00:00Z", "t").unwrap(),
            ..weather::synth::SynthSpec::december_2008()
        }
        .build()
        .unwrap();
        let t0 = weather::time::parse_iso("2008-12-06T00:00Z", "t").unwrap();
        let v = leg
            .sail(&setup.ship, Some(&field), t0, setup.dt, setup.autopilot, 0)
            .unwrap();
        assert!(
            (v.distance / sum - 1.0).abs() < 0.02,
            "{} nm sailed, {} nm long",
            v.distance / METRES_PER_NM,
            sum / METRES_PER_NM
        );
        let calm = leg.calm_duration();
        assert!(
            (v.duration / calm - 1.0).abs() < 0.05,
            "{} vs {calm} s",
            v.duration
        );
        // The autopilot turns at the waypoints (no wheel-over point): up to 0.75 nm outside
        // the bends; the track as sailed, every step, is clear of land too.
        assert!(v.max_xte < 0.75 * METRES_PER_NM, "{} m", v.max_xte);
        let rec = leg
            .sail(&setup.ship, Some(&field), t0, setup.dt, setup.autopilot, 1)
            .unwrap();
        assert_eq!(rec.fuel, v.fuel);
        let track: Vec<LatLon> = rec.track.iter().map(|p| p.pos).collect();
        let merged = setup.search.land.as_ref().unwrap();
        assert_eq!(merged.first_hit(&track), None);
        // Reversed (westbound): the same waypoints the other way, the same length.
        let back = leg.reversed().unwrap();
        let mut rp = back.points();
        rp.reverse();
        assert_eq!(rp, pts);
        assert!((back.length() - leg.length()).abs() < 1e-6);
        eprintln!(
            "Uraga Suido leg: {nm:.2} nm, sailed {:.2} nm in {:.2} h, {:.2} t, max XTE {:.0} m",
            v.distance / METRES_PER_NM,
            s_to_h(v.duration),
            kg_to_t(v.fuel),
            v.max_xte
        );
        // A leg not ending at the joined end, a speed on the last point, a bad join: named.
        for (from, to, want) in [
            (
                "{ name = \"Nojima-zaki\", lat = 34.80, lon = 140.10 },\n]",
                "{ name = \"Nojima-zaki\", lat = 34.81, lon = 140.10 },\n]",
                "fixed_leg.waypoints[6] = 34.81, 140.1: expected the joined end voyage.from",
            ),
            (
                "{ name = \"Nojima-zaki\", lat = 34.80, lon = 140.10 },\n]",
                "{ name = \"Nojima-zaki\", lat = 34.80, lon = 140.10, speed_kn = 3.0 },\n]",
                "fixed_leg.waypoints[6].speed_kn = 3",
            ),
            (
                "joins = \"from\"",
                "joins = \"form\"",
                "did you mean `from`",
            ),
        ] {
            let e = Scenario::from_toml(&scenario_text().replace(from, to), "t.toml", &dir)
                .unwrap_err()
                .to_string();
            assert!(e.contains(want) && e.contains("t.toml:"), "{e}");
        }
        // A leg over land is refused when the scenario is set up.
        let over = scenario_text().replace(
            "lat = 35.0400, lon = 139.7200",
            "lat = 35.0400, lon = 139.9000",
        );
        let s = Scenario::from_toml(&over, "t.toml", &dir).unwrap();
        let e = Setup::new(&s, true).err().unwrap().to_string();
        assert!(
            e.starts_with("fixed_leg Uraga Suido: route touches land first at lat 35.1"),
            "{e}"
        );
    }

    /// With the fixed leg on a short ocean leg: every reported route's figures are the leg's
    /// plus the ocean voyage's; the ocean part is the optimiser's own result for the ocean
    /// departure (eastbound: shifted by the leg's time; westbound: the case's departure, the
    /// leg after each route); the waypoints start (eastbound) or end (westbound) at the pilot
    /// station; the recording's replay gives the reported fuel bit for bit.
    #[test]
    fn totals_are_the_fixed_leg_plus_the_optimisers_ocean_part() {
        let s = quick_scenario(&short_ocean_leg(&scenario_text()), 4, 100.0);
        let field = early_december();
        let r = run_scenario(&s, &field, Some(1), true).unwrap();
        let setup = Setup::new(&s, true).unwrap();
        let t0 = weather::time::parse_iso("2008-12-09T00:00Z", "t").unwrap();
        let pilot = [35.42, 139.7133];
        for c in &r.cases {
            let eastbound = c.direction == "outbound";
            let (a, b) = case_ends(&s, &c.direction);
            let gc_len = waterway::ocean::Geodesic::new(a, b).unwrap().distance;
            let (leg, first) = setup.leg_for(&c.direction).unwrap().unwrap();
            assert_eq!(first, eastbound);
            let lv = leg
                .sail(&setup.ship, Some(&field), t0, setup.dt, setup.autopilot, 0)
                .unwrap();
            let ocean_departure = if eastbound { t0 + lv.duration } else { t0 };
            let direct = optimize_route(
                &setup.ship,
                Some(&field),
                a,
                b,
                setup.u,
                &setup.settings(ocean_departure, gc_len, 0),
                &setup.search_for(gc_len),
                &setup.lattice,
            )
            .unwrap();
            for (f, ocean) in [
                (&c.great_circle, &direct.great_circle),
                (&c.seed_powell, &direct.seed_powell.voyage),
                (&c.optimized, &direct.optimized.voyage),
            ] {
                let l = f.fixed_leg.as_ref().unwrap();
                assert_eq!(l.name, "Uraga Suido");
                let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs();
                // The ocean part: the optimiser's voyage for the ocean departure.
                assert!(
                    close(f.fuel_t, kg_to_t(ocean.fuel) + l.fuel_t),
                    "{} vs {}",
                    f.fuel_t,
                    ocean.fuel
                );
                assert!(close(
                    f.distance_nm,
                    ocean.distance / METRES_PER_NM + l.distance_nm
                ));
                assert!(close(f.time_h, s_to_h(ocean.duration) + l.time_h));
                if eastbound {
                    assert_eq!(l.departure_utc, "2008-12-09T00:00Z");
                    assert_eq!(l.fuel_t, kg_to_t(lv.fuel));
                    assert_eq!(f.waypoints[0], pilot);
                } else {
                    let t = t0 + ocean.duration;
                    assert_eq!(l.departure_utc, weather::time::format_iso(t));
                    let back = leg
                        .sail(&setup.ship, Some(&field), t, setup.dt, setup.autopilot, 0)
                        .unwrap();
                    assert_eq!(l.fuel_t, kg_to_t(back.fuel));
                    assert_eq!(f.waypoints[f.waypoints.len() - 1], pilot);
                }
                assert!(
                    l.distance_nm > 40.0 && l.time_h > 2.0 && l.fuel_t > 1.0,
                    "{l:?}"
                );
            }
            assert_eq!(c.optimized.offsets_nm, direct.optimized.offsets_nm);
            assert_eq!(c.seed_powell.offsets_nm, direct.seed_powell.offsets_nm);
            assert!(c.optimized.fuel_t <= c.great_circle.fuel_t);
            // The files draw the leg: the optimised route's RTZ, GPX and GeoJSON line start
            // (eastbound) or end (westbound) at the pilot station.
            let files = case_files(c);
            let geo: serde_json::Value = serde_json::from_str(&files[0].1).unwrap();
            let line = &geo["features"][3]["geometry"]["coordinates"];
            let (first, last) = (&line[0][0], line[0].as_array().unwrap().last().unwrap());
            let at_pilot = |p: &serde_json::Value| p[0] == pilot[1] && p[1] == pilot[0];
            assert!(
                if eastbound {
                    at_pilot(first)
                } else {
                    at_pilot(last)
                },
                "{first} {last}"
            );
            for (name, text) in &files[1..3] {
                assert!(
                    text.contains("35.420000") && text.contains("139.713300"),
                    "{name}"
                );
            }
            let (path, v) = replay(&s, &field, &setup, c, &c.optimized, 600.0).unwrap();
            assert_eq!(kg_to_t(v.fuel), c.optimized.fuel_t);
            let ends = [path.start(), path.end()];
            assert!(ends.contains(&LatLon::new(pilot[0], pilot[1])));
            for w in v.track.windows(2) {
                assert!(
                    w[1].t >= w[0].t && w[1].fuel >= w[0].fuel,
                    "{} {} {} {}",
                    w[0].t,
                    w[1].t,
                    w[0].fuel,
                    w[1].fuel
                );
            }
        }
    }

    #[test]
    fn a_short_scenario_is_identical_on_one_and_two_threads() {
        // One 600 nm leg off Japan, both directions, quick budget.
        let text = short_ocean_leg(&scenario_text());
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
        let s = quick_scenario(&text, 8, 200.0);
        let field = early_december();
        let one = run_scenario(&s, &field, Some(1), true).unwrap();
        let two = run_scenario(&s, &field, Some(2), true).unwrap();
        let (j1, j2) = (
            serde_json::to_string(&one).unwrap(),
            serde_json::to_string(&two).unwrap(),
        );
        assert_eq!(j1, j2);
        assert_eq!(one.cases.len(), 2);
        for c in &one.cases {
            assert!(c.optimized.fuel_t <= c.great_circle.fuel_t);
            assert!(c.saving_t >= 0.0);
            assert!(c.great_circle.feasible && c.seed_powell.feasible && c.optimized.feasible);
            let files = case_files(c);
            assert_eq!(files.len(), 4);
            let g: serde_json::Value = serde_json::from_str(&files[0].1).unwrap();
            assert_eq!(g["features"].as_array().unwrap().len(), 4);
            let r: serde_json::Value = serde_json::from_str(&files[3].1).unwrap();
            assert_eq!(r["direction"], c.direction.as_str());
            for key in [
                "fuel_t",
                "distance_nm",
                "time_h",
                "mean_bhp_kw",
                "max_hs_m",
                "max_xte_m",
                "feasible",
                "waypoints",
            ] {
                assert!(!r["optimized"][key].is_null(), "{key}");
            }
        }
        // Weather not covering the voyage: the extent needed and held.
        let late = text.replace("2008-12-09T00:00Z", "2008-12-11T20:00Z");
        let s = Scenario::from_toml(&late, "t.toml", &dir).unwrap();
        let e = run_scenario(&s, &field, Some(1), true)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("wind weather needed at") && e.contains("2008-12-12T00:00Z"),
            "{e}"
        );
    }
}
