//! Raw envelope file: exactly what the TOML (or JSON) says, units in every key. Checked and
//! converted in [`super::Envelope::from_file`].

use serde::Deserialize;

/// A whole envelope file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeFile {
    /// Envelope name.
    pub name: String,
    /// One-line description.
    #[serde(default)]
    pub description: String,
    /// The passage scenario (TOML, relative to this file) that gives the ship, waterway,
    /// passages, control, objective and optimiser; its conditions and cases are not used.
    pub base: String,
    /// Optimiser of every point (default: the first of the base's `optimizer.methods`).
    pub method: Option<String>,
    /// Objective evaluations per point (default: the base's `optimizer.max_evals`).
    pub max_evals: Option<usize>,
    /// Objective evaluations per point of the quick budget (`shiproute envelope --quick`,
    /// Python `quick=True`; default: the base's `optimizer.quick_max_evals`).
    pub quick_max_evals: Option<usize>,
    /// Rudder orders lie within ± this \[deg\].
    pub rudder_max_deg: f64,
    /// `bisection` (default: the limiting wind of every line by bisection) or `grid` (every
    /// wind of the grid).
    #[serde(default = "default_mode")]
    pub mode: String,
    /// Step of the wind grid and tolerance of the bisection \[kn\].
    pub tolerance_kn: f64,
    /// Bisection: first scan the winds upward by this step (a whole multiple of
    /// `tolerance_kn`) to the first out-of-lane one, then bisect below it (default: bisect the
    /// whole range at once).
    pub scan_kn: Option<f64>,
    /// Swept quantities.
    pub axes: AxesSection,
    /// How the sea follows the wind.
    #[serde(default)]
    pub waves: WavesSection,
}

fn default_mode() -> String {
    "bisection".into()
}

/// `[axes]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxesSection {
    /// Ships: built-in names or ship TOML paths (relative to this file); default: the
    /// base's ship.
    #[serde(default)]
    pub ships: Vec<String>,
    /// Passage keys of the base scenario (each is a lane and direction).
    pub passages: Vec<String>,
    /// Wind speed range at 10 m \[kn\].
    pub wind_kn: RangeSection,
    /// Wind directions, coming from \[deg\].
    pub wind_from_deg: Vec<f64>,
    /// Current speeds \[kn\].
    pub current_kn: Vec<f64>,
    /// The current flows toward \[deg\] (the strait's surface flow).
    pub current_to_deg: f64,
}

/// `{ min = .., max = .. }`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeSection {
    /// Lowest value.
    pub min: f64,
    /// Highest value.
    pub max: f64,
}

/// `[waves]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WavesSection {
    /// `fetch-limited` (JONSWAP), `fully-developed` (Pierson–Moskowitz), `fixed` or `none`.
    pub rule: String,
    /// Fetch for `fetch-limited` \[km\].
    pub fetch_km: Option<f64>,
    /// Height for `fixed` \[m\].
    pub hs_m: Option<f64>,
}

impl Default for WavesSection {
    fn default() -> Self {
        WavesSection {
            rule: "none".into(),
            fetch_km: None,
            hs_m: None,
        }
    }
}
