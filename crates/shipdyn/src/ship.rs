//! Ship definitions: the TOML schema (raw, with units in every key) and the validated SI model.
//!
//! A ship file holds one or more named particular sets (`[scales.full]`, `[scales.model]`)
//! sharing one non-dimensional coefficient set (`[hull]`, `[propeller]`, `[rudder]`). Each force
//! block carries a `model` tag that selects the force model (`"mmg"` for the MMG standard
//! method). Built-in ships are compiled in from `ships/*.toml`; any other file with the same
//! schema works the same way.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::error::{short_number, Error, Result};
use crate::forces::empirical::{
    EmpiricalHull, EmpiricalHullFile, EmpiricalPropeller, EmpiricalPropellerFile, EmpiricalRudder,
    EmpiricalRudderFile, KijimaHull,
};
use crate::forces::mmg::{MmgHull, MmgHullCoefficients, MmgPropeller, MmgRudder};
use crate::forces::waves::{WaveParams, WavesFile};
use crate::forces::wind::{WindAreas, WindFile};
use crate::forces::{HullModel, PropellerModel, RudderModel};
use crate::state::{Actuators, BodyVelocity};
use crate::units;

/// Built-in ships: (name, TOML text).
const BUILT_IN: &[(&str, &str)] = &[
    ("kvlcc2", include_str!("../../../ships/kvlcc2.toml")),
    (
        "kvlcc2-empirical",
        include_str!("../../../ships/kvlcc2-empirical.toml"),
    ),
    (
        "kvlcc2-kijima",
        include_str!("../../../ships/kvlcc2-kijima.toml"),
    ),
    (
        "container300",
        include_str!("../../../ships/container300.toml"),
    ),
    (
        "container300-kijima",
        include_str!("../../../ships/container300-kijima.toml"),
    ),
];

/// Names of the built-in ships.
pub fn built_in_names() -> Vec<&'static str> {
    BUILT_IN.iter().map(|(n, _)| *n).collect()
}

/// The length ratio λ = L_pp / `for_lpp_m` that carries a block's dimensions, written for the
/// ship of length `for_lpp_m`, to the scale being built (lengths × λ, areas × λ², as Froude
/// scaling does). Without `for_lpp_m` the dimensions belong to the scale being built, which is
/// only unambiguous in a file with one scale: with several, `for_lpp_m` is required, because one
/// length cannot be right at both (a full-scale 325.5 m waterline used to be taken for the 7 m
/// model's). `block` names the block in messages (`"waves"`).
pub(crate) fn length_ratio(
    block: &str,
    for_lpp_m: Option<f64>,
    lpp: f64,
    scales: &[&str],
) -> Result<f64> {
    let field = format!("{block}.for_lpp_m");
    match for_lpp_m {
        Some(l) if l.is_finite() && (MIN_LPP_M..=MAX_LPP_M).contains(&l) => Ok(lpp / l),
        Some(l) => Err(Error::invalid(
            &field,
            short_number(l),
            &format!("expected {MIN_LPP_M} <= for_lpp_m <= {MAX_LPP_M} m (an Lpp)"),
        )),
        None if scales.len() > 1 => Err(Error::invalid(
            &field,
            "missing",
            &format!(
                "required: the [{block}] dimensions are lengths of one scale and this ship has {} \
                 (give the Lpp they belong to, e.g. for_lpp_m = the full-scale lpp_m)",
                scales.join(", ")
            ),
        )),
        None => Ok(1.0),
    }
}

/// Raw ship file, exactly as written in TOML.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// Short name.
    pub name: String,
    /// One-line description.
    #[serde(default)]
    pub description: String,
    /// Where the data come from.
    #[serde(default)]
    pub sources: Vec<String>,
    /// Named particular sets (`full`, `model`, ...).
    pub scales: BTreeMap<String, ParticularsFile>,
    /// Hull force model.
    pub hull: HullFile,
    /// Propeller model.
    pub propeller: PropellerFile,
    /// Rudder model.
    pub rudder: RudderFile,
    /// Engine and transmission for power and fuel (optional).
    pub engine: Option<EngineFile>,
    /// Above-water areas for wind loads (optional; no wind force without them).
    pub wind: Option<WindFile>,
    /// Wave-force settings (optional; defaults from the particulars).
    pub waves: Option<WavesFile>,
}

/// Engine block: brake power = delivered power / η_t, fuel = brake power × SFOC.
///
/// *Decision* (scales): an engine is fitted to one ship. Its MCR does not Froude-scale in any
/// meaningful way (a basin model has an electric motor, not a 1:λ diesel), and its SFOC is a
/// diesel's. So in a file with several scales `[engine]` must say which one it belongs to
/// (`scale = "full"`; a located error otherwise, as `[wind] for_lpp_m` is required), and at
/// the other scales the ship has no engine: power and fuel are refused there as for a file
/// without `[engine]`, while manoeuvres (which need no engine) still run.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineFile {
    /// Transmission (shaft) efficiency η_t \[-\].
    pub transmission_efficiency: f64,
    /// Specific fuel oil consumption \[g/kWh\].
    pub sfoc_g_kwh: f64,
    /// Maximum continuous rating \[kW\] (optional, for reporting the load).
    pub mcr_kw: Option<f64>,
    /// The scale whose ship has this engine (required when the file has several scales;
    /// default: the file's only scale).
    pub scale: Option<String>,
}

/// Validated engine data (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Engine {
    /// Transmission efficiency \[-\].
    pub transmission_efficiency: f64,
    /// Specific fuel consumption \[kg/J\].
    pub sfoc: f64,
    /// Maximum continuous rating \[W\] (infinite when not given).
    pub mcr: f64,
}

impl EngineFile {
    /// Whether the ship built at `scale` has this engine (see the type's doc), `scales` the
    /// file's scale names.
    fn fitted_at(&self, scale: &str, scales: &[&str]) -> Result<bool> {
        match &self.scale {
            Some(s) if scales.contains(&s.as_str()) => Ok(s == scale),
            Some(s) => Err(Error::invalid(
                "engine.scale",
                format!("{s:?}"),
                &format!("expected one of this ship's scales: {}", scales.join(", ")),
            )),
            None if scales.len() > 1 => Err(Error::invalid(
                "engine.scale",
                "missing",
                &format!(
                    "required: an engine (its MCR, SFOC and efficiency) is fitted to one ship and \
                     this ship has {} (give the scale it belongs to, e.g. scale = \"full\"; the \
                     other scales then have no engine)",
                    scales.join(", ")
                ),
            )),
            None => Ok(true),
        }
    }

    fn validate(&self) -> Result<Engine> {
        let e = self.transmission_efficiency;
        if !(e.is_finite() && e > 0.0 && e <= 1.0) {
            return Err(Error::invalid(
                "engine.transmission_efficiency",
                e,
                "expected 0 < eta_t <= 1",
            ));
        }
        let f = self.sfoc_g_kwh;
        if !(f.is_finite() && f > 0.0) {
            return Err(Error::invalid(
                "engine.sfoc_g_kwh",
                f,
                "expected a value > 0",
            ));
        }
        let mcr = match self.mcr_kw {
            None => f64::INFINITY,
            Some(m) if m.is_finite() && m > 0.0 => units::kw_to_w(m),
            Some(m) => return Err(Error::invalid("engine.mcr_kw", m, "expected a value > 0")),
        };
        // g/kWh -> kg/J: 1 g/kWh = 1e-3 kg / 3.6e6 J.
        Ok(Engine {
            transmission_efficiency: e,
            sfoc: f * 1e-3 / 3.6e6,
            mcr,
        })
    }
}

/// Shortest ship (towing-tank model) a ship file may describe \[m\].
pub const MIN_LPP_M: f64 = 0.5;
/// Longest ship a ship file may describe \[m\] (the longest ever built: 458 m).
pub const MAX_LPP_M: f64 = 500.0;
/// Lowest approach speed of a ship file \[kn\].
pub const MIN_SPEED_KN: f64 = 0.1;
/// Highest approach speed of a ship file \[kn\] (the manoeuvre requests' limit too).
pub const MAX_SPEED_KN: f64 = 40.0;

/// Main particulars at one scale (units in the key names).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticularsFile {
    /// Length between perpendiculars \[m\].
    pub lpp_m: f64,
    /// Moulded beam \[m\].
    pub beam_m: f64,
    /// Draught \[m\].
    pub draft_m: f64,
    /// Displacement volume \[m³\].
    pub displacement_m3: f64,
    /// Longitudinal centre of gravity, forward of midship \[m\].
    pub xg_m: f64,
    /// Block coefficient \[-\].
    pub cb: f64,
    /// Propeller diameter \[m\].
    pub prop_diameter_m: f64,
    /// Rudder span \[m\].
    pub rudder_span_m: f64,
    /// Rudder area \[m²\].
    pub rudder_area_m2: f64,
    /// Approach (service) speed \[kn\]; give this or `approach_speed_mps`.
    pub approach_speed_kn: Option<f64>,
    /// Approach speed \[m/s\]; give this or `approach_speed_kn`.
    pub approach_speed_mps: Option<f64>,
    /// Maximum rudder rate \[deg/s\].
    pub rudder_rate_deg_s: f64,
    /// Maximum rudder angle \[deg\] (default 35).
    #[serde(default = "default_rudder_max")]
    pub rudder_max_deg: f64,
    /// Yaw radius of gyration over Lpp \[-\] (default 0.25).
    #[serde(default = "default_kzz")]
    pub kzz_over_lpp: f64,
    /// Water density \[kg/m³\] (default 1025).
    #[serde(default = "default_rho")]
    pub rho_kg_m3: f64,
    /// Maximum rate of change of propeller speed \[rpm/s\]; absent = the order is obeyed at once.
    pub prop_rate_rpm_s: Option<f64>,
}

fn default_rudder_max() -> f64 {
    35.0
}
fn default_kzz() -> f64 {
    0.25
}
fn default_rho() -> f64 {
    1025.0
}

/// Hull force model block (`model = "mmg"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase", deny_unknown_fields)]
pub enum HullFile {
    /// MMG standard-method polynomial.
    Mmg(MmgHullCoefficients),
    /// Empirical derivatives from the particulars (`model = "empirical"`).
    Empirical(EmpiricalHullFile),
    /// Kijima et al. (1990) lateral force and yaw moment, seed 000 surge force
    /// (`model = "kijima"`; the same form-data fields as `"empirical"`).
    Kijima(EmpiricalHullFile),
}

/// Propeller model block (`model = "mmg"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase", deny_unknown_fields)]
pub enum PropellerFile {
    /// MMG propeller with the C1/C2 manoeuvring wake.
    Mmg(MmgPropeller),
    /// Empirical propeller (`model = "empirical"`).
    Empirical(EmpiricalPropellerFile),
}

/// Rudder model block (`model = "mmg"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase", deny_unknown_fields)]
pub enum RudderFile {
    /// MMG rudder with slipstream and flow straightening.
    Mmg(MmgRudder),
    /// Empirical rudder (`model = "empirical"`).
    Empirical(EmpiricalRudderFile),
}

/// Validated main particulars in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particulars {
    /// Length between perpendiculars \[m\].
    pub lpp: f64,
    /// Beam \[m\].
    pub beam: f64,
    /// Draught \[m\].
    pub draft: f64,
    /// Displacement volume \[m³\].
    pub displacement: f64,
    /// Centre of gravity forward of midship \[m\].
    pub xg: f64,
    /// Block coefficient \[-\].
    pub cb: f64,
    /// Propeller diameter \[m\].
    pub prop_diameter: f64,
    /// Rudder span \[m\].
    pub rudder_span: f64,
    /// Rudder area \[m²\].
    pub rudder_area: f64,
    /// Approach speed \[m/s\].
    pub approach_speed: f64,
    /// Maximum rudder rate \[rad/s\].
    pub rudder_rate: f64,
    /// Maximum rudder angle \[rad\].
    pub rudder_max: f64,
    /// Yaw radius of gyration / Lpp \[-\].
    pub kzz_over_lpp: f64,
    /// Water density \[kg/m³\].
    pub rho: f64,
    /// Maximum rate of change of propeller speed \[rev/s²\] (infinite = instantaneous).
    pub prop_rate: f64,
}

impl ParticularsFile {
    fn validate(&self, scale: &str) -> Result<Particulars> {
        let key = |k: &str| format!("scales.{scale}.{k}");
        let positive = |name: &str, v: f64| -> Result<f64> {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(Error::invalid(&key(name), v, "expected a finite value > 0"))
            }
        };
        // Ranges: far beyond every real ship and towing-tank model, so that a ship's own
        // proportions hold (a 1e308 m beam, a 1e-300 m3 displacement or 1e308 kg/m3 water used
        // to run, diverge or fail in the propeller balance without naming the field).
        let within = |name: &str, v: f64, lo: f64, hi: f64, range: String| -> Result<f64> {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(v)
            } else {
                Err(Error::invalid(
                    &key(name),
                    short_number(v),
                    &format!("expected {range}"),
                ))
            }
        };
        let lpp = positive("lpp_m", self.lpp_m)?;
        let lpp = within(
            "lpp_m",
            lpp,
            MIN_LPP_M,
            MAX_LPP_M,
            format!("{MIN_LPP_M} <= lpp_m <= {MAX_LPP_M} m"),
        )?;
        let beam = positive("beam_m", self.beam_m)?;
        let beam = within(
            "beam_m",
            beam,
            lpp / 20.0,
            lpp,
            format!("Lpp/20 <= beam_m <= Lpp = {} m", short_number(lpp)),
        )?;
        let draft = positive("draft_m", self.draft_m)?;
        let draft = within(
            "draft_m",
            draft,
            beam / 20.0,
            beam,
            format!("B/20 <= draft_m <= B = {} m", short_number(beam)),
        )?;
        let box_m3 = lpp * beam * draft;
        let displacement = positive("displacement_m3", self.displacement_m3)?;
        let displacement = within(
            "displacement_m3",
            displacement,
            0.1 * box_m3,
            box_m3,
            format!(
                "0.1 Lpp B T <= displacement_m3 <= Lpp B T = {} m3 (a block coefficient of 0.1 to 1)",
                short_number(box_m3.round())
            ),
        )?;
        let (v_lo, v_hi) = (
            units::kn_to_mps(MIN_SPEED_KN),
            units::kn_to_mps(MAX_SPEED_KN),
        );
        let approach_speed = match (self.approach_speed_kn, self.approach_speed_mps) {
            (Some(kn), None) => units::kn_to_mps(within(
                "approach_speed_kn",
                positive("approach_speed_kn", kn)?,
                MIN_SPEED_KN,
                MAX_SPEED_KN,
                format!("{MIN_SPEED_KN} <= approach_speed_kn <= {MAX_SPEED_KN} kn"),
            )?),
            (None, Some(mps)) => within(
                "approach_speed_mps",
                positive("approach_speed_mps", mps)?,
                v_lo,
                v_hi,
                format!(
                    "{:.3} <= approach_speed_mps <= {:.2} m/s ({MIN_SPEED_KN} to {MAX_SPEED_KN} kn)",
                    v_lo, v_hi
                ),
            )?,
            (Some(_), Some(_)) => {
                return Err(Error::invalid(
                    &key("approach_speed_kn"),
                    "both",
                    "give approach_speed_kn or approach_speed_mps, not both",
                ))
            }
            (None, None) => {
                return Err(Error::invalid(
                    &key("approach_speed_kn"),
                    "missing",
                    "give approach_speed_kn or approach_speed_mps",
                ))
            }
        };
        if !(self.xg_m.is_finite() && self.xg_m.abs() < 0.5 * lpp) {
            return Err(Error::invalid(
                &key("xg_m"),
                self.xg_m,
                "expected |xG| < Lpp/2",
            ));
        }
        let cb = positive("cb", self.cb)?;
        if !(0.1..=1.0).contains(&cb) {
            return Err(Error::invalid(
                &key("cb"),
                short_number(cb),
                "expected 0.1 <= Cb <= 1",
            ));
        }
        let rudder_max_deg = positive("rudder_max_deg", self.rudder_max_deg)?;
        if rudder_max_deg > 90.0 {
            return Err(Error::invalid(
                &key("rudder_max_deg"),
                rudder_max_deg,
                "expected 0 < rudder limit <= 90 deg",
            ));
        }
        let prop_rate = match self.prop_rate_rpm_s {
            None => f64::INFINITY,
            Some(r) => units::rpm_to_rps(positive("prop_rate_rpm_s", r)?),
        };
        let prop_diameter = positive("prop_diameter_m", self.prop_diameter_m)?;
        let prop_diameter = within(
            "prop_diameter_m",
            prop_diameter,
            draft / 20.0,
            draft,
            format!(
                "T/20 <= prop_diameter_m <= T = {} m (a submerged propeller)",
                short_number(draft)
            ),
        )?;
        let rudder_span = positive("rudder_span_m", self.rudder_span_m)?;
        let rudder_span = within(
            "rudder_span_m",
            rudder_span,
            draft / 20.0,
            1.5 * draft,
            format!(
                "T/20 <= rudder_span_m <= 1.5 T = {} m",
                short_number(1.5 * draft)
            ),
        )?;
        let rudder_area = positive("rudder_area_m2", self.rudder_area_m2)?;
        let rudder_area = within(
            "rudder_area_m2",
            rudder_area,
            0.001 * lpp * draft,
            0.2 * lpp * draft,
            format!(
                "0.001 Lpp T <= rudder_area_m2 <= 0.2 Lpp T = {} m2 (ships: 1/60 to 1/30 of Lpp T)",
                short_number(0.2 * lpp * draft)
            ),
        )?;
        let rudder_rate_deg_s = positive("rudder_rate_deg_s", self.rudder_rate_deg_s)?;
        let rudder_rate_deg_s = within(
            "rudder_rate_deg_s",
            rudder_rate_deg_s,
            0.1,
            100.0,
            "0.1 <= rudder_rate_deg_s <= 100 deg/s".to_string(),
        )?;
        let kzz_over_lpp = positive("kzz_over_lpp", self.kzz_over_lpp)?;
        let kzz_over_lpp = within(
            "kzz_over_lpp",
            kzz_over_lpp,
            0.1,
            0.5,
            "0.1 <= kzz_over_lpp <= 0.5 (a uniform hull: 0.29)".to_string(),
        )?;
        let rho = positive("rho_kg_m3", self.rho_kg_m3)?;
        let rho = within(
            "rho_kg_m3",
            rho,
            900.0,
            1300.0,
            "900 <= rho_kg_m3 <= 1300 kg/m3 (fresh water 1000, sea water 1025)".to_string(),
        )?;
        Ok(Particulars {
            lpp,
            beam,
            draft,
            displacement,
            xg: self.xg_m,
            cb,
            prop_diameter,
            rudder_span,
            rudder_area,
            approach_speed,
            rudder_rate: units::deg_to_rad(rudder_rate_deg_s),
            rudder_max: units::deg_to_rad(rudder_max_deg),
            kzz_over_lpp,
            rho,
            prop_rate,
        })
    }
}

/// Hull force model, selected by the ship file.
#[derive(Debug, Clone)]
pub enum Hull {
    /// MMG polynomial (dimensional factors precomputed).
    Mmg(MmgHull),
    /// Empirical hull (derivatives from the particulars).
    Empirical(EmpiricalHull),
    /// Kijima et al. (1990) hull.
    Kijima(KijimaHull),
}

/// Propeller model, selected by the ship file.
#[derive(Debug, Clone)]
pub enum Propeller {
    /// MMG propeller.
    Mmg(MmgPropeller),
    /// Empirical propeller.
    Empirical(EmpiricalPropeller),
}

/// Rudder model, selected by the ship file.
#[derive(Debug, Clone)]
pub enum Rudder {
    /// MMG rudder.
    Mmg(MmgRudder),
    /// Empirical rudder.
    Empirical(EmpiricalRudder),
}

/// Rigid-body and added inertia \[kg, kg m²\], and the inverse of the sway–yaw mass matrix.
#[derive(Debug, Clone, Copy)]
pub struct Inertia {
    /// Ship mass m = rho ∇ \[kg\].
    pub mass: f64,
    /// Yaw moment of inertia about the centre of gravity \[kg m²\].
    pub izg: f64,
    /// Surge added mass \[kg\].
    pub mx: f64,
    /// Sway added mass \[kg\].
    pub my: f64,
    /// Yaw added moment of inertia \[kg m²\].
    pub jz: f64,
    /// Inverse of \[\[m+my, xG m\], \[xG m, IzG + xG² m + Jz\]\] (row-major).
    pub sway_yaw_inverse: [f64; 4],
}

/// A ship at one scale, ready to simulate: validated SI particulars and force models.
#[derive(Debug, Clone)]
pub struct Ship {
    /// Ship name from the file.
    pub name: String,
    /// Scale name (`full`, `model`, ...).
    pub scale: String,
    /// Main particulars (SI).
    pub particulars: Particulars,
    /// Inertia including added masses.
    pub inertia: Inertia,
    /// Hull force model.
    pub hull: Hull,
    /// Propeller model.
    pub propeller: Propeller,
    /// Rudder model.
    pub rudder: Rudder,
    /// Engine and transmission (for power and fuel), if the file gives one.
    pub engine: Option<Engine>,
    /// Wind-load model, if the file gives the above-water areas.
    pub wind: Option<WindAreas>,
    /// Wave drift / added-resistance model.
    pub waves: WaveParams,
}

impl ShipFile {
    /// Parses a ship file from TOML text; `origin` names the file in error messages.
    pub fn from_toml(text: &str, origin: &str) -> Result<ShipFile> {
        toml::from_str(text).map_err(|e| Error::Parse {
            file: origin.to_string(),
            message: e.to_string().trim_end().replace('\n', " | "),
        })
    }

    /// The built-in ship `name` (the same as [`ShipFile::built_in`]; ship files are read by
    /// `front::ship::load`).
    pub fn load(name: &str) -> Result<ShipFile> {
        ShipFile::built_in(name)
    }

    /// A built-in ship (`kvlcc2`, see [`built_in_names`]). Ship files are read at the boundary
    /// (the `shiproute-front` crate): this crate opens no file.
    pub fn built_in(name: &str) -> Result<ShipFile> {
        match BUILT_IN.iter().find(|(n, _)| *n == name) {
            Some((_, text)) => ShipFile::from_toml(text, &format!("<built-in {name}>")),
            None => Err(Error::UnknownShip {
                name: name.to_string(),
                available: built_in_names().join(", "),
            }),
        }
    }

    /// Names of the particular sets in this file.
    pub fn scale_names(&self) -> Vec<&str> {
        self.scales.keys().map(|s| s.as_str()).collect()
    }

    /// *Decision* (viscosity): `[hull] kinematic_viscosity_m2_s` is a property of the water, so
    /// one value serves every scale that sails in the same water. A file whose scales are in
    /// different water (the KVLCC2 ship in sea water, its basin model in fresh: the densities
    /// on either side of the 1010 kg/m³ that picks the default) cannot take one value for
    /// both: that is an error naming the field and the densities. Without the field the ITTC
    /// 15 °C value is chosen per scale by its density
    /// ([`crate::forces::empirical::holtrop::default_viscosity`]).
    fn check_viscosity(&self) -> Result<()> {
        let nu = match &self.hull {
            HullFile::Empirical(h) | HullFile::Kijima(h) => h.kinematic_viscosity_m2_s,
            HullFile::Mmg(_) => None,
        };
        let Some(nu) = nu else { return Ok(()) };
        let rho: Vec<(&str, f64)> = self
            .scales
            .iter()
            .map(|(k, p)| (k.as_str(), p.rho_kg_m3))
            .collect();
        let water = crate::forces::empirical::holtrop::default_viscosity;
        if rho.iter().all(|(_, r)| water(*r) == water(rho[0].1)) {
            return Ok(());
        }
        let waters: Vec<String> = rho
            .iter()
            .map(|(k, r)| format!("{k} {} kg/m^3", short_number(*r)))
            .collect();
        Err(Error::invalid(
            "hull.kinematic_viscosity_m2_s",
            short_number(nu),
            &format!(
                "one viscosity for every scale, and the scales are in different water ({}): \
                 leave it out (the ITTC 15 C value is then chosen per scale by its density)",
                waters.join(", ")
            ),
        ))
    }

    /// Builds the simulation model at the named scale.
    pub fn build(&self, scale: &str) -> Result<Ship> {
        let pf = self.scales.get(scale).ok_or_else(|| {
            Error::invalid(
                "scale",
                scale,
                &format!("this ship has scales: {}", self.scale_names().join(", ")),
            )
        })?;
        let p = pf.validate(scale)?;
        // Each force block validates itself and binds to the particulars; the hull model also
        // supplies the added masses (dimensional).
        let (hull, added) = match &self.hull {
            HullFile::Mmg(hc) => {
                hc.validate()?;
                let h = MmgHull::new(hc.clone(), &p);
                let added = h.added_masses(&p);
                (Hull::Mmg(h), added)
            }
            HullFile::Empirical(hf) => {
                let h = EmpiricalHull::new(hf, &p)?;
                let added = h.added_masses();
                (Hull::Empirical(h), added)
            }
            HullFile::Kijima(hf) => {
                let h = KijimaHull::new(hf, &p)?;
                let added = h.added_masses();
                (Hull::Kijima(h), added)
            }
        };
        let propeller = match &self.propeller {
            PropellerFile::Mmg(prop) => {
                prop.validate()?;
                Propeller::Mmg(prop.clone())
            }
            PropellerFile::Empirical(pf) => {
                let form = match &hull {
                    Hull::Empirical(h) => Some(h.form),
                    Hull::Kijima(h) => Some(h.base.form),
                    Hull::Mmg(_) => None,
                };
                Propeller::Empirical(EmpiricalPropeller::new(pf, &p, form.as_ref())?)
            }
        };
        let rudder = match &self.rudder {
            RudderFile::Mmg(rud) => {
                rud.validate()?;
                Rudder::Mmg(rud.clone())
            }
            RudderFile::Empirical(rf) => {
                let geometry = match &propeller {
                    Propeller::Empirical(e) => Some((e.pitch_ratio, e.xp_prime)),
                    _ => None,
                };
                Rudder::Empirical(EmpiricalRudder::new(rf, &p, geometry)?)
            }
        };
        let scales = self.scale_names();
        // Validated at every scale (a bad value is an error whichever scale is built), fitted
        // only at its own.
        let engine = match &self.engine {
            Some(e) => {
                let engine = e.validate()?;
                e.fitted_at(scale, &scales)?.then_some(engine)
            }
            None => None,
        };
        self.check_viscosity()?;
        let wind = match &self.wind {
            Some(w) => Some(w.validate(&p, &scales)?),
            None => None,
        };
        // One waterline per ship: without `[waves] lwl_m` the wave forces take the hull's own
        // (an empirical or Kijima hull's `lwl_over_lpp`), so the two blocks cannot disagree.
        let hull_lwl = match &hull {
            Hull::Empirical(h) => Some(h.form.lwl),
            Hull::Kijima(h) => Some(h.base.form.lwl),
            Hull::Mmg(_) => None,
        };
        let waves = WaveParams::new(self.waves.as_ref(), &p, hull_lwl, &scales)?;
        Ok(Ship {
            name: self.name.clone(),
            scale: scale.to_string(),
            particulars: p,
            inertia: Inertia::new(&p, added),
            hull,
            propeller,
            rudder,
            engine,
            wind,
            waves,
        })
    }
}

/// Added masses of a hull model, dimensional: (m_x \[kg\], m_y \[kg\], J_z \[kg m²\]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AddedMasses {
    /// Surge added mass \[kg\].
    pub mx: f64,
    /// Sway added mass \[kg\].
    pub my: f64,
    /// Yaw added moment of inertia \[kg m²\].
    pub jz: f64,
}

impl Inertia {
    /// Rigid-body inertia from the particulars (m = ρ∇, I_zG = m (k_zz L)²) plus added masses.
    pub fn new(p: &Particulars, added: AddedMasses) -> Inertia {
        let mass = p.rho * p.displacement;
        let izg = mass * (p.kzz_over_lpp * p.lpp).powi(2);
        let a = mass + added.my;
        let b = p.xg * mass;
        let d = izg + p.xg * p.xg * mass + added.jz;
        let det = a * d - b * b;
        Inertia {
            mass,
            izg,
            mx: added.mx,
            my: added.my,
            jz: added.jz,
            sway_yaw_inverse: [d / det, -b / det, -b / det, a / det],
        }
    }
}

impl Ship {
    /// Builds the built-in ship `name` at `scale` (files: `front::ship::load`).
    pub fn load(name: &str, scale: &str) -> Result<Ship> {
        ShipFile::built_in(name)?.build(scale)
    }

    /// Length over speed at the approach speed \[s\] (the L/V of IMO MSC.137(76)).
    pub fn l_over_v(&self) -> f64 {
        self.particulars.lpp / self.particulars.approach_speed
    }

    /// Hull forces at water-relative surge `u`, midship sway `v` \[m/s\] and yaw rate `r` \[rad/s\].
    #[inline]
    pub fn hull_forces(&self, u: f64, v: f64, r: f64) -> crate::forces::Forces {
        match &self.hull {
            Hull::Mmg(h) => h.hull_forces(u, v, r),
            Hull::Empirical(h) => h.hull_forces(u, v, r),
            Hull::Kijima(h) => h.hull_forces(u, v, r),
        }
    }

    /// Propeller thrust state at propeller speed `n` \[rev/s\].
    #[inline]
    pub fn propeller_forces(
        &self,
        u: f64,
        v: f64,
        r: f64,
        n: f64,
    ) -> crate::forces::PropellerState {
        match &self.propeller {
            Propeller::Mmg(m) => m.propeller(&self.particulars, u, v, r, n),
            Propeller::Empirical(e) => e.propeller(&self.particulars, u, v, r, n),
        }
    }

    /// The propeller model behind its trait (for torque and other per-model queries).
    pub fn propeller_model(&self) -> &dyn PropellerModel {
        match &self.propeller {
            Propeller::Mmg(m) => m,
            Propeller::Empirical(e) => e,
        }
    }

    /// All force sources from a precomputed motion and the actual actuators: (hull, propeller
    /// state, rudder).
    #[inline]
    pub fn forces_motion(
        &self,
        m: &crate::forces::Motion,
        act: &Actuators,
    ) -> (
        crate::forces::Forces,
        crate::forces::PropellerState,
        crate::forces::Forces,
    ) {
        let hull = match &self.hull {
            Hull::Mmg(h) => h.hull_forces_motion(m),
            Hull::Empirical(h) => h.hull_forces_motion(m),
            Hull::Kijima(h) => h.hull_forces_motion(m),
        };
        let prop = match &self.propeller {
            Propeller::Mmg(pm) => pm.propeller_motion(&self.particulars, m, act.n()),
            Propeller::Empirical(pe) => pe.propeller_motion(&self.particulars, m, act.n()),
        };
        let rudder = match &self.rudder {
            Rudder::Mmg(rm) => rm.rudder_forces_motion(&self.particulars, m, act, &prop),
            Rudder::Empirical(re) => re.rudder_forces_motion(&self.particulars, m, act, &prop),
        };
        (hull, prop, rudder)
    }

    /// Rudder forces at actual rudder angle `delta` \[rad\].
    #[inline]
    pub fn rudder_forces(
        &self,
        u: f64,
        v: f64,
        r: f64,
        delta: f64,
        prop: &crate::forces::PropellerState,
    ) -> crate::forces::Forces {
        match &self.rudder {
            Rudder::Mmg(m) => {
                m.rudder_forces(&self.particulars, BodyVelocity::new(u, v, r), delta, prop)
            }
            Rudder::Empirical(e) => {
                e.rudder_forces(&self.particulars, BodyVelocity::new(u, v, r), delta, prop)
            }
        }
    }

    /// Propeller speed \[rev/s\] at which the surge force vanishes at speed `u` \[m/s\] straight
    /// ahead in calm water with the rudder amidships (the self-propulsion point of this model);
    /// solved, nothing is tabulated (see [`crate::propulsion::rps_for_speed`]).
    pub fn self_propulsion_rps(&self, u: f64) -> Result<f64> {
        crate::propulsion::rps_for_speed(self, u, &crate::environment::Conditions::default(), 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kvlcc2_builds_at_both_scales() {
        let f = ShipFile::built_in("kvlcc2").unwrap();
        let full = f.build("full").unwrap();
        let model = f.build("model").unwrap();
        assert!((full.particulars.lpp - 320.0).abs() < 1e-12);
        assert!((model.particulars.lpp - 7.0).abs() < 1e-12);
        assert!((full.particulars.approach_speed - 7.9739).abs() < 1e-3);
        assert!((full.inertia.mass - 1025.0 * 312600.0).abs() < 1.0);
    }

    #[test]
    fn self_propulsion_model_scale_matches_reference() {
        // Reference file: about 11.85 rps at model scale for this coefficient set.
        let s = Ship::load("kvlcc2", "model").unwrap();
        let n = s.self_propulsion_rps(s.particulars.approach_speed).unwrap();
        assert!((n - 11.85).abs() < 0.1, "n = {n}");
    }

    #[test]
    fn unknown_ship_and_scale() {
        assert!(matches!(
            Ship::load("nope", "full"),
            Err(Error::UnknownShip { .. })
        ));
        let e = Ship::load("kvlcc2", "huge").unwrap_err().to_string();
        assert!(e.contains("full, model"), "{e}");
    }

    #[test]
    fn unknown_field_rejected() {
        let text =
            include_str!("../../../ships/kvlcc2.toml").replace("lpp_m = 320.0", "lpp_mm = 320.0");
        let e = ShipFile::from_toml(&text, "x.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("lpp_mm") && e.contains("x.toml"), "{e}");
    }

    #[test]
    fn negative_length_rejected() {
        let text =
            include_str!("../../../ships/kvlcc2.toml").replace("lpp_m = 320.0", "lpp_m = -320.0");
        let e = ShipFile::from_toml(&text, "x.toml")
            .unwrap()
            .build("full")
            .unwrap_err();
        assert!(e.to_string().contains("scales.full.lpp_m"), "{e}");
    }
}
