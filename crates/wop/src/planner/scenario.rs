//! Planner scenario files (TOML): the raw schema, exactly as written, and its validation.
//!
//! Every key carries its unit. Unknown keys are rejected. Every invalid value is reported
//! with the file, the dotted field path (`ship[1].speed_kn`) and the value. See
//! `scenarios/kemaman_wop.toml` for a commented example and the crate README for the defaults.

use std::path::Path;

use front::scenario::{Method, Problem};
use front::FieldError;
use serde::Deserialize;
use shipdyn::manoeuvre::Side;

use super::sim::Helmsman;
use super::PlannerError;
use crate::XtlParams;
use shipdyn::units::{M_PER_NM, S_PER_H};

front::scenario_file! {
    /// Raw scenario file (after the kit's header, `name` and `description`).
    pub struct ScenarioFile {
        /// Test course and integration settings.
        #[serde(default)]
        pub simulation: SimulationFile,
        /// Helmsman model.
        #[serde(default)]
        pub helmsman: HelmsmanFile,
        /// Cross-track limit terms (beam and LOA come from each ship).
        #[serde(default)]
        pub xtl: XtlFile,
        /// Search of the simulation-optimal WOP.
        #[serde(default)]
        pub optimal: OptimalFile,
        /// A route whose alterations are also planned (optional).
        pub route: Option<RouteFile>,
        /// Ships (at least one).
        #[serde(default)]
        pub ship: Vec<ShipEntryFile>,
    }
}

/// `[simulation]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationFile {
    /// Integration step \[s\] (default 1.0).
    pub dt_s: Option<f64>,
    /// Course alterations of the test course \[deg\] (default 10, 20, …, 90).
    pub course_changes_deg: Option<Vec<f64>>,
    /// Sides of the test course, `"stbd"` and/or `"port"` (default both).
    pub sides: Option<Vec<Side>>,
}

/// `[helmsman]` (defaults in [`HelmsmanFile::DEFAULT`]).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HelmsmanFile {
    /// PD takes over when the heading is within this of the new course \[deg\] (default 10).
    pub engage_within_deg: Option<f64>,
    /// ... or earlier, when the swing in this many seconds at the present rate would reach
    /// the new course \[s\] (default 30).
    pub engage_lead_s: Option<f64>,
    /// Proportional gain \[deg rudder / deg heading error\] (default 4).
    pub kp: Option<f64>,
    /// Derivative gain \[deg rudder / (deg/s) yaw rate\] = \[s\] (default 150).
    pub kd_s: Option<f64>,
    /// Steady band of the heading error \[deg\] (default 0.5).
    pub steady_heading_deg: Option<f64>,
    /// Steady band of the yaw rate \[deg/s\] (default 0.02).
    pub steady_rate_deg_s: Option<f64>,
    /// Time the ship must stay steady before the run ends \[s\] (default 120).
    pub steady_hold_s: Option<f64>,
}

impl HelmsmanFile {
    /// The default helmsman (tuned once on KVLCC2 at 15.5 kn for a heading overshoot of about
    /// 1.5° or less, and used unchanged for every ship).
    pub const DEFAULT: Helmsman = Helmsman {
        engage_within_deg: 10.0,
        engage_lead_s: 30.0,
        kp: 4.0,
        kd_s: 150.0,
        steady_heading_deg: 0.5,
        steady_rate_deg_s: 0.02,
        steady_hold_s: 120.0,
    };
}

/// `[xtl]`: the terms of the paper's Table 2 that do not come from the ship.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XtlFile {
    /// Zone-of-confidence accuracy \[m\] (default 6.5).
    pub zoc_accuracy_m: Option<f64>,
    /// Own-position accuracy \[m\] (default 15).
    pub position_accuracy_m: Option<f64>,
    /// Navigational-area allowance \[m\] (default 50, confined water).
    pub area_allowance_m: Option<f64>,
    /// Angle of the swept-width term `LOA sin(alpha)/2` \[deg\] (default 20).
    pub alpha_deg: Option<f64>,
}

/// `[optimal]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimalFile {
    /// `"powell"` (default) or `"hooke-jeeves"` (the kit's method enum; the planner runs one
    /// local search, so not `"portfolio"`).
    pub method: Option<Method>,
    /// Lower bound of the wheel-over distance of the bridge \[nm\] (default 0; the bounds are
    /// widened to contain the methods' own wheel-over points).
    pub min_wop_nm: Option<f64>,
    /// Upper bound as a multiple of the advance (default 2).
    pub max_wop_advance_factor: Option<f64>,
    /// Also optimise the rudder angle (default false: hard over).
    pub optimise_rudder: Option<bool>,
    /// Lower bound of the rudder angle when it is optimised \[deg\] (default 10).
    pub min_rudder_deg: Option<f64>,
}

/// `[route]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteFile {
    /// Name.
    pub name: String,
    /// Description (say whether it is a charted track).
    #[serde(default)]
    pub description: String,
    /// Land polygons (GeoJSON, relative to the scenario file) for the clearance check.
    pub land_geojson: Option<String>,
    /// Waypoints, in order (at least 3 for one alteration).
    pub waypoints: Vec<WaypointFile>,
}

/// One waypoint.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointFile {
    /// Name (default `WPn`).
    pub name: Option<String>,
    /// Latitude \[deg, north positive\].
    pub lat_deg: f64,
    /// Longitude \[deg, east positive\].
    pub lon_deg: f64,
}

/// `[[ship]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipEntryFile {
    /// Built-in ship name (`kvlcc2`, `container300`, ...) or a ship TOML path (relative to the
    /// scenario file).
    pub name: String,
    /// Particular set (default `full`).
    pub scale: Option<String>,
    /// Approach speed \[kn\] (default: the ship file's approach speed).
    pub speed_kn: Option<f64>,
    /// Rudder angle of the wheel-over \[deg\] (default: the ship's limit, hard over).
    pub rudder_deg: Option<f64>,
    /// Length overall \[m\] (default: Lpp).
    pub loa_m: Option<f64>,
    /// Longitudinal centre of gravity forward of midship \[m\] (default: the ship file's xg).
    pub lcg_m: Option<f64>,
    /// Stern to bridge (conning position) \[m\] (default: LOA/4).
    pub lsb_m: Option<f64>,
    /// Remark copied into the report (assumptions, model caveats).
    pub note: Option<String>,
}

/// Method of the optimal-WOP search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OptimalMethod {
    /// Powell with Brent line search.
    Powell,
    /// Hooke–Jeeves pattern search.
    HookeJeeves,
}

/// Validated optimal-WOP settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptimalSettings {
    /// Search method.
    pub method: OptimalMethod,
    /// Lower bound of the bridge wheel-over distance \[nm\].
    pub min_wop_nm: f64,
    /// Upper bound as a multiple of the advance.
    pub max_wop_advance_factor: f64,
    /// Optimise the rudder angle too.
    pub optimise_rudder: bool,
    /// Lower rudder bound \[deg\].
    pub min_rudder_deg: f64,
}

/// A waypoint, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoint {
    /// Name.
    pub name: String,
    /// Latitude \[deg\].
    pub lat_deg: f64,
    /// Longitude \[deg\].
    pub lon_deg: f64,
}

/// A validated route.
#[derive(Debug, Clone)]
pub struct Route {
    /// Name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Waypoints.
    pub waypoints: Vec<Waypoint>,
    /// Land polygons in the route's local frame, if a land file was given.
    pub land: Option<waterway::Land>,
    /// The land file as named in the scenario.
    pub land_file: Option<String>,
    /// Local projection (origin at the first waypoint).
    pub projection: waterway::LocalProjection,
}

/// A validated ship entry.
#[derive(Debug, Clone)]
pub struct ShipEntry {
    /// The simulation model.
    pub ship: shipdyn::Ship,
    /// Approach speed \[m/s\].
    pub speed_mps: f64,
    /// Wheel-over rudder angle \[deg\].
    pub rudder_deg: f64,
    /// Geometry for d_c, the reference points and the XTL.
    pub geometry: super::sim::ShipGeometry,
    /// Note.
    pub note: Option<String>,
}

/// A validated planner scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file it came from (for messages).
    pub file: String,
    /// Name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Integration step \[s\].
    pub dt_s: f64,
    /// Test course alterations \[deg\].
    pub course_changes_deg: Vec<f64>,
    /// Test course sides.
    pub sides: Vec<Side>,
    /// Helmsman.
    pub helmsman: Helmsman,
    /// XTL terms; `beam_m` and `loa_m` are replaced per ship.
    pub xtl: XtlParams,
    /// Optimal-WOP search.
    pub optimal: OptimalSettings,
    /// Route, if any.
    pub route: Option<Route>,
    /// Ships.
    pub ships: Vec<ShipEntry>,
}

/// The range checks of the planner's optional fields.
struct Check;

impl Check {
    fn err(&self, field: &str, value: impl std::fmt::Display, reason: &str) -> Problem {
        Problem::Field(FieldError::new(field, value, reason))
    }
    fn positive(&self, field: &str, v: Option<f64>, default: f64) -> Result<f64, Problem> {
        match v {
            None => Ok(default),
            Some(x) if x.is_finite() && x > 0.0 => Ok(x),
            Some(x) => Err(self.err(field, x, "expected a finite value > 0")),
        }
    }
    fn non_negative(&self, field: &str, v: Option<f64>, default: f64) -> Result<f64, Problem> {
        match v {
            None => Ok(default),
            Some(x) if x.is_finite() && x >= 0.0 => Ok(x),
            Some(x) => Err(self.err(field, x, "expected a finite value >= 0")),
        }
    }
}

impl ScenarioFile {
    /// Validates the file; relative paths (ship files, land GeoJSON) are resolved against
    /// `base_dir`.
    ///
    /// The [`Problem`] it returns is placed in the file's text by [`from_source`].
    pub fn validate(&self, origin: &str, base_dir: &Path) -> Result<Scenario, Problem> {
        let c = Check;
        front::scenario::header(&self.name)?;
        let sim = &self.simulation;
        let dt_s = c.positive("simulation.dt_s", sim.dt_s, 1.0)?;
        // From 1 ms (1e-300 s used to pass and make every ship "not assessable" with exit 0:
        // an input error reported as a result).
        if !(0.001..=10.0).contains(&dt_s) {
            return Err(c.err(
                "simulation.dt_s",
                front::source::short_number(dt_s),
                "expected 0.001 <= dt_s <= 10 s",
            ));
        }
        let course_changes_deg = match &sim.course_changes_deg {
            None => (1..=9).map(|k| 10.0 * k as f64).collect(),
            Some(v) => {
                if v.is_empty() {
                    return Err(c.err(
                        "simulation.course_changes_deg",
                        "[]",
                        "expected at least one course change",
                    ));
                }
                for (i, &a) in v.iter().enumerate() {
                    if !(a.is_finite() && a > 0.0 && a < 180.0) {
                        return Err(c.err(
                            &format!("simulation.course_changes_deg[{i}]"),
                            a,
                            "expected 0 < course change < 180 deg",
                        ));
                    }
                }
                v.clone()
            }
        };
        let sides = match &sim.sides {
            None => vec![Side::Starboard, Side::Port],
            Some(v) if v.is_empty() => {
                return Err(c.err(
                    "simulation.sides",
                    "[]",
                    "expected \"stbd\" and/or \"port\"",
                ))
            }
            Some(v) => v.clone(),
        };

        let h = &self.helmsman;
        let d = HelmsmanFile::DEFAULT;
        let helmsman = Helmsman {
            engage_within_deg: c.non_negative(
                "helmsman.engage_within_deg",
                h.engage_within_deg,
                d.engage_within_deg,
            )?,
            engage_lead_s: c.non_negative(
                "helmsman.engage_lead_s",
                h.engage_lead_s,
                d.engage_lead_s,
            )?,
            kp: c.positive("helmsman.kp", h.kp, d.kp)?,
            kd_s: c.non_negative("helmsman.kd_s", h.kd_s, d.kd_s)?,
            steady_heading_deg: c.positive(
                "helmsman.steady_heading_deg",
                h.steady_heading_deg,
                d.steady_heading_deg,
            )?,
            steady_rate_deg_s: c.positive(
                "helmsman.steady_rate_deg_s",
                h.steady_rate_deg_s,
                d.steady_rate_deg_s,
            )?,
            steady_hold_s: c.non_negative(
                "helmsman.steady_hold_s",
                h.steady_hold_s,
                d.steady_hold_s,
            )?,
        };
        // Physical ranges (the run's length and memory grow with the hold and lead times).
        for (field, v, max, unit) in [
            ("helmsman.engage_lead_s", helmsman.engage_lead_s, 600.0, "s"),
            ("helmsman.kp", helmsman.kp, 100.0, ""),
            ("helmsman.kd_s", helmsman.kd_s, 10_000.0, "s"),
            (
                "helmsman.steady_heading_deg",
                helmsman.steady_heading_deg,
                10.0,
                "deg",
            ),
            (
                "helmsman.steady_rate_deg_s",
                helmsman.steady_rate_deg_s,
                1.0,
                "deg/s",
            ),
            ("helmsman.steady_hold_s", helmsman.steady_hold_s, 600.0, "s"),
        ] {
            if v > max {
                return Err(c.err(
                    field,
                    front::source::short_number(v),
                    format!("expected at most {max} {unit}").trim_end(),
                ));
            }
        }
        if helmsman.engage_within_deg > 90.0 {
            return Err(c.err(
                "helmsman.engage_within_deg",
                helmsman.engage_within_deg,
                "expected <= 90 deg",
            ));
        }

        let x = &self.xtl;
        let xd = XtlParams::default();
        for (field, v) in [
            ("xtl.zoc_accuracy_m", x.zoc_accuracy_m),
            ("xtl.position_accuracy_m", x.position_accuracy_m),
            ("xtl.area_allowance_m", x.area_allowance_m),
        ] {
            if let Some(v) = v.filter(|v| *v > 10_000.0) {
                return Err(c.err(
                    field,
                    front::source::short_number(v),
                    "expected at most 10000 m",
                ));
            }
        }
        let xtl = XtlParams {
            zoc_accuracy_m: c.non_negative(
                "xtl.zoc_accuracy_m",
                x.zoc_accuracy_m,
                xd.zoc_accuracy_m,
            )?,
            position_accuracy_m: c.non_negative(
                "xtl.position_accuracy_m",
                x.position_accuracy_m,
                xd.position_accuracy_m,
            )?,
            area_allowance_m: c.non_negative(
                "xtl.area_allowance_m",
                x.area_allowance_m,
                xd.area_allowance_m,
            )?,
            alpha_deg: match x.alpha_deg {
                None => xd.alpha_deg,
                Some(a) if a.is_finite() && (0.0..=90.0).contains(&a) => a,
                Some(a) => return Err(c.err("xtl.alpha_deg", a, "expected 0 <= alpha <= 90 deg")),
            },
            ..xd
        };

        let o = &self.optimal;
        let method =
            match o.method {
                None | Some(Method::Powell) => OptimalMethod::Powell,
                Some(Method::HookeJeeves) => OptimalMethod::HookeJeeves,
                Some(m) => return Err(c.err(
                    "optimal.method",
                    front::source::quoted(m.name()),
                    "expected \"powell\" or \"hooke-jeeves\" (the planner runs one local search)",
                )),
            };
        let min_wop_nm = match o.min_wop_nm {
            None => 0.0,
            Some(v) if v.is_finite() && v.abs() <= 5.0 => v,
            Some(v) => {
                return Err(c.err(
                    "optimal.min_wop_nm",
                    v,
                    "expected a finite value within ±5 nm",
                ))
            }
        };
        let max_wop_advance_factor = c.positive(
            "optimal.max_wop_advance_factor",
            o.max_wop_advance_factor,
            2.0,
        )?;
        if max_wop_advance_factor > 10.0 {
            return Err(c.err(
                "optimal.max_wop_advance_factor",
                front::source::short_number(max_wop_advance_factor),
                "expected at most 10",
            ));
        }
        let min_rudder_deg = c.positive("optimal.min_rudder_deg", o.min_rudder_deg, 10.0)?;
        // Checked whether or not the rudder is searched (1e308 used to pass with
        // optimise_rudder = false; with true it is also below each ship's wheel-over rudder).
        if min_rudder_deg > 90.0 {
            return Err(c.err(
                "optimal.min_rudder_deg",
                front::source::short_number(min_rudder_deg),
                "expected 0 < min_rudder_deg <= 90 deg",
            ));
        }
        let optimal = OptimalSettings {
            method,
            min_wop_nm,
            max_wop_advance_factor,
            optimise_rudder: o.optimise_rudder.unwrap_or(false),
            min_rudder_deg,
        };

        if self.ship.is_empty() {
            return Err(c.err("ship", "[]", "expected at least one [[ship]] entry"));
        }
        let mut ships = Vec::with_capacity(self.ship.len());
        for (i, s) in self.ship.iter().enumerate() {
            ships.push(validate_ship(&c, i, s, base_dir)?);
        }
        if optimal.optimise_rudder {
            for (i, s) in ships.iter().enumerate() {
                if optimal.min_rudder_deg >= s.rudder_deg {
                    return Err(c.err(
                        "optimal.min_rudder_deg",
                        optimal.min_rudder_deg,
                        &format!(
                            "expected less than the wheel-over rudder of ship[{i}] ({} deg)",
                            s.rudder_deg
                        ),
                    ));
                }
            }
        }

        let route = match &self.route {
            None => None,
            Some(r) => Some(validate_route(&c, r, base_dir)?),
        };

        Ok(Scenario {
            file: origin.to_string(),
            name: self.name.clone(),
            description: self.description.clone(),
            dt_s,
            course_changes_deg,
            sides,
            helmsman,
            xtl,
            optimal,
            route,
            ships,
        })
    }
}

fn validate_ship(
    c: &Check,
    i: usize,
    s: &ShipEntryFile,
    base_dir: &Path,
) -> Result<ShipEntry, Problem> {
    let f = |k: &str| format!("ship[{i}].{k}");
    let scale = s.scale.as_deref().unwrap_or("full");
    let ship = front::scenario::ship(&s.name, scale, base_dir, &format!("ship[{i}]"))?;
    let p = ship.particulars;
    let speed_mps = match s.speed_kn {
        None => p.approach_speed,
        Some(v) => front::scenario::speed_kn(&f("speed_kn"), v)? * M_PER_NM / S_PER_H,
    };
    let max_deg = p.rudder_max.to_degrees();
    let rudder_deg = match s.rudder_deg {
        None => max_deg,
        Some(v) if v.is_finite() && v > 0.0 && v <= max_deg + 1e-9 => v,
        Some(v) => {
            return Err(c.err(
                &f("rudder_deg"),
                v,
                &format!("expected 0 < rudder <= {max_deg:.1} deg (the ship's limit)"),
            ))
        }
    };
    let loa_m = c.positive(&f("loa_m"), s.loa_m, p.lpp)?;
    if loa_m < p.lpp * 0.9 || loa_m > p.lpp * 1.3 {
        return Err(c.err(
            &f("loa_m"),
            loa_m,
            &format!("expected 0.9–1.3 × Lpp ({:.1} m)", p.lpp),
        ));
    }
    let lcg_m = match s.lcg_m {
        None => p.xg,
        Some(v) if v.is_finite() && v.abs() < 0.5 * loa_m => v,
        Some(v) => return Err(c.err(&f("lcg_m"), v, "expected |LCG| < LOA/2")),
    };
    let lsb_m = match s.lsb_m {
        None => 0.25 * loa_m,
        Some(v) if v.is_finite() && v >= 0.0 && v <= loa_m => v,
        Some(v) => return Err(c.err(&f("lsb_m"), v, "expected 0 <= stern-to-bridge <= LOA")),
    };
    Ok(ShipEntry {
        ship,
        speed_mps,
        rudder_deg,
        geometry: super::sim::ShipGeometry {
            loa_m,
            beam_m: p.beam,
            lcg_m,
            lsb_m,
        },
        note: s.note.clone(),
    })
}

fn validate_route(c: &Check, r: &RouteFile, base_dir: &Path) -> Result<Route, Problem> {
    if r.waypoints.len() < 3 {
        return Err(c.err(
            "route.waypoints",
            format!("{} waypoints", r.waypoints.len()),
            "expected at least 3 waypoints (one course alteration)",
        ));
    }
    let mut waypoints = Vec::with_capacity(r.waypoints.len());
    for (i, w) in r.waypoints.iter().enumerate() {
        if !(w.lat_deg.is_finite() && w.lat_deg.abs() < 85.0) {
            return Err(c.err(
                &format!("route.waypoints[{i}].lat_deg"),
                w.lat_deg,
                "expected a latitude within ±85 deg",
            ));
        }
        if !(w.lon_deg.is_finite() && w.lon_deg.abs() <= 180.0) {
            return Err(c.err(
                &format!("route.waypoints[{i}].lon_deg"),
                w.lon_deg,
                "expected a longitude within ±180 deg",
            ));
        }
        waypoints.push(Waypoint {
            name: w.name.clone().unwrap_or_else(|| format!("WP{}", i + 1)),
            lat_deg: w.lat_deg,
            lon_deg: w.lon_deg,
        });
    }
    let origin = waterway::LatLon::new(waypoints[0].lat_deg, waypoints[0].lon_deg);
    let projection = waterway::LocalProjection::new(origin).ok_or_else(|| {
        c.err(
            "route.waypoints[0]",
            format!("{} N {} E", origin.lat, origin.lon),
            "not a valid projection origin",
        )
    })?;
    for i in 1..waypoints.len() {
        let a = projection.forward(waterway::LatLon::new(
            waypoints[i - 1].lat_deg,
            waypoints[i - 1].lon_deg,
        ));
        let b = projection.forward(waterway::LatLon::new(
            waypoints[i].lat_deg,
            waypoints[i].lon_deg,
        ));
        if a.distance(b) < 1.0 {
            return Err(c.err(
                &format!("route.waypoints[{i}]"),
                format!("{} N {} E", waypoints[i].lat_deg, waypoints[i].lon_deg),
                "coincides with the previous waypoint (leg shorter than 1 m)",
            ));
        }
    }
    let (land, land_file) = match &r.land_geojson {
        None => (None, None),
        Some(name) => {
            let path = front::ship::joined(base_dir, name);
            let text = front::source::read_text(&path)
                .map_err(|e| c.err("route.land_geojson", format!("{name:?}"), &e.to_string()))?;
            let file = path.display().to_string();
            let polys = waterway::geojson::parse_land(&text, &file)
                .map_err(|e| c.err("route.land_geojson", format!("{name:?}"), &e.to_string()))?;
            let mut out = Vec::with_capacity(polys.len());
            for (k, p) in polys.iter().enumerate() {
                let proj = |ring: &[waterway::LatLon]| -> Vec<waterway::vec2::Vec2> {
                    ring.iter().map(|&q| projection.forward(q)).collect()
                };
                let poly = waterway::Polygon::new(
                    proj(&p.outer),
                    p.holes.iter().map(|h| proj(h)).collect(),
                )
                .map_err(|e| {
                    c.err(
                        "route.land_geojson",
                        format!("{name:?} polygon {k}"),
                        &e.to_string(),
                    )
                })?;
                out.push(poly);
            }
            (Some(waterway::Land::new(out)), Some(name.clone()))
        }
    };
    Ok(Route {
        name: r.name.clone(),
        description: r.description.clone(),
        waypoints,
        land,
        land_file,
        projection,
    })
}

/// Reads and validates a scenario file, every error located in it
/// (`FILE:LINE:COL: invalid FIELD = VALUE: REASON`, see `front::scenario`).
pub fn load(path: &Path) -> Result<Scenario, PlannerError> {
    let file = path.display().to_string();
    front::scenario::load(path, |raw: ScenarioFile, base| raw.validate(&file, base))
        .map_err(PlannerError::Located)
}

/// Parses and validates scenario text (`src.file` names it, `base` resolves its paths).
pub fn from_source(src: &front::Source, base: &Path) -> Result<Scenario, PlannerError> {
    front::scenario::check(src, |raw: ScenarioFile| raw.validate(&src.file, base))
        .map_err(PlannerError::Located)
}
