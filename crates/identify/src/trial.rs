//! Recorded manoeuvres ("trials"): the in-memory form, the sensor description, and the CSV
//! format read and written by this crate.
//!
//! ## CSV format (one file per manoeuvre)
//! A header row names the columns (any order; unknown columns are an error so that a typo is not
//! silently ignored):
//!
//! | column | unit | required |
//! |---|---|---|
//! | `time_s` | s, strictly increasing, any spacing | yes |
//! | `x_m`, `y_m` | antenna position north / east of a local origin | either these ... |
//! | `lat_deg`, `lon_deg` | antenna position, WGS84 | ... or these |
//! | `heading_deg` | clockwise from north (wrapped or not; unwrapped on reading) | yes |
//! | `rudder_deg` | actual rudder angle, + = starboard turn | yes |
//! | `rpm` | actual propeller speed, rev/min | yes |
//! | `speed_mps` | speed through the water (log) | no |
//! | `yaw_rate_deg_s` | + = bow to starboard | no |
//!
//! An **empty cell** is a missing sample: a missing output is not compared, a missing input is
//! interpolated linearly from its neighbours (a missing first or last input is an error). Text
//! that is not a finite number (`NaN`, `inf`, `abc`) is an error, located by file, line and column.
//! Lat/lon are converted to a local north/east frame about the first fix with the WGS84
//! meridional and prime-vertical radii at that latitude (error < 1 m over 20 km, far below GNSS
//! noise; trials are a few kilometres across).

use std::path::Path;

use crate::error::{Error, Result};

/// The sensors of a trial set: noise standard deviations (the fit weights) and the GNSS antenna
/// position relative to the centre of gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensors {
    /// GNSS position noise σ per axis \[m\].
    pub position_sigma: f64,
    /// Heading noise σ \[rad\].
    pub heading_sigma: f64,
    /// Speed-log noise σ \[m/s\].
    pub speed_sigma: f64,
    /// Yaw-rate noise σ \[rad/s\].
    pub yaw_rate_sigma: f64,
    /// Antenna forward of the centre of gravity \[m\].
    pub antenna_forward: f64,
    /// Antenna to starboard of the centre line \[m\].
    pub antenna_starboard: f64,
}

impl Default for Sensors {
    /// σ 2 m, 0.2°, 0.05 m/s, 0.02°/s; antenna at the centre of gravity.
    fn default() -> Self {
        Sensors {
            position_sigma: 2.0,
            heading_sigma: 0.2f64.to_radians(),
            speed_sigma: 0.05,
            yaw_rate_sigma: 0.02f64.to_radians(),
            antenna_forward: 0.0,
            antenna_starboard: 0.0,
        }
    }
}

impl Sensors {
    /// Checks that every σ is finite and > 0 and the offsets are finite.
    pub fn validate(&self) -> Result<()> {
        for (n, v) in [
            ("position_sigma_m", self.position_sigma),
            ("heading_sigma_deg", self.heading_sigma.to_degrees()),
            ("speed_sigma_mps", self.speed_sigma),
            ("yaw_rate_sigma_deg_s", self.yaw_rate_sigma.to_degrees()),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::setting(n, v, "expected a finite sigma > 0"));
            }
        }
        for (n, v) in [
            ("antenna_forward_m", self.antenna_forward),
            ("antenna_starboard_m", self.antenna_starboard),
        ] {
            if !v.is_finite() {
                return Err(Error::setting(n, v, "expected a finite offset"));
            }
        }
        Ok(())
    }
}

/// What kind of standard manoeuvre a trial is (for its indices); `Other` has none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// Turning circle with this rudder angle \[rad\] (sign = side).
    Turn {
        /// Rudder angle \[rad\].
        rudder: f64,
    },
    /// Zigzag δ/ψ \[rad\], first rudder to `first_starboard`.
    Zigzag {
        /// Rudder angle \[rad\].
        rudder: f64,
        /// Check (heading-change) angle \[rad\].
        check: f64,
        /// First rudder to starboard.
        first_starboard: bool,
    },
    /// Any other record.
    Other,
}

/// One recorded manoeuvre, in SI units (NED, radians, rev/s). Missing outputs are NaN (never
/// compared); inputs are complete (interpolated on reading).
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// Name (file stem).
    pub name: String,
    /// Where it came from (file path or `<memory>`), for messages.
    pub origin: String,
    /// Manoeuvre kind.
    pub kind: Kind,
    /// Sample times \[s\], strictly increasing.
    pub t: Vec<f64>,
    /// Antenna north position \[m\] (NaN = missing).
    pub x: Vec<f64>,
    /// Antenna east position \[m\] (NaN = missing).
    pub y: Vec<f64>,
    /// Heading \[rad\], unwrapped (NaN = missing).
    pub psi: Vec<f64>,
    /// Actual rudder angle \[rad\].
    pub rudder: Vec<f64>,
    /// Actual propeller speed \[rev/s\].
    pub n: Vec<f64>,
    /// Speed through the water \[m/s\], if logged (NaN = missing sample).
    pub speed: Option<Vec<f64>>,
    /// Yaw rate \[rad/s\], if logged (NaN = missing sample).
    pub r: Option<Vec<f64>>,
}

impl Trial {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Checks the inputs against the ship's range: |rudder| within its limit (plus 0.5° for
    /// sensor noise) and 0 ≤ propeller speed ≤ 3 × `n_max` (the self-propulsion speed at the
    /// approach speed, passed by the caller). Names the row (file line) and column.
    pub fn check_inputs(&self, rudder_max: f64, n_max: f64) -> Result<()> {
        let lim = rudder_max + 0.5f64.to_radians();
        for i in 0..self.len() {
            let line = i + 2;
            if self.rudder[i].abs() > lim {
                return Err(Error::input(
                    &self.origin,
                    line,
                    "rudder_deg",
                    format!("{:.3}", self.rudder[i].to_degrees()),
                    format!(
                        "outside the ship's rudder range ±{:.1} deg",
                        rudder_max.to_degrees()
                    ),
                ));
            }
            if self.n[i] < 0.0 || self.n[i] > 3.0 * n_max {
                return Err(Error::input(
                    &self.origin,
                    line,
                    "rpm",
                    format!("{:.3}", self.n[i] * 60.0),
                    format!(
                        "outside the ship's propeller range 0..{:.1} rpm (3 x self-propulsion)",
                        3.0 * n_max * 60.0
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Writes the trial as CSV (x/y columns; optional columns when present). NaN = empty cell.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("time_s,x_m,y_m,heading_deg,rudder_deg,rpm");
        if self.speed.is_some() {
            s.push_str(",speed_mps");
        }
        if self.r.is_some() {
            s.push_str(",yaw_rate_deg_s");
        }
        s.push('\n');
        let cell = |v: f64, prec: usize| {
            if v.is_nan() {
                String::new()
            } else {
                format!("{v:.prec$}")
            }
        };
        for i in 0..self.len() {
            s.push_str(&format!(
                "{},{},{},{},{},{}",
                cell(self.t[i], 3),
                cell(self.x[i], 3),
                cell(self.y[i], 3),
                cell(self.psi[i].to_degrees(), 4),
                cell(self.rudder[i].to_degrees(), 4),
                cell(self.n[i] * 60.0, 4)
            ));
            if let Some(sp) = &self.speed {
                s.push(',');
                s.push_str(&cell(sp[i], 4));
            }
            if let Some(r) = &self.r {
                s.push(',');
                s.push_str(&cell(r[i].to_degrees(), 5));
            }
            s.push('\n');
        }
        s
    }

    /// Reads a trial CSV file; the name is the file stem.
    pub fn read(path: &Path, kind: Kind) -> Result<Trial> {
        let origin = path.display().to_string();
        let text = front::source::read_text(path)?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| origin.clone());
        Trial::from_csv(&text, &name, &origin, kind)
    }

    /// Parses trial CSV text (see the module documentation); `origin` names it in errors.
    pub fn from_csv(text: &str, name: &str, origin: &str, kind: Kind) -> Result<Trial> {
        const KNOWN: [&str; 10] = [
            "time_s",
            "x_m",
            "y_m",
            "lat_deg",
            "lon_deg",
            "heading_deg",
            "rudder_deg",
            "rpm",
            "speed_mps",
            "yaw_rate_deg_s",
        ];
        let mut lines = text.lines().enumerate().filter(|(_, l)| {
            let l = l.trim();
            !l.is_empty() && !l.starts_with('#')
        });
        let (hline, header) = lines
            .next()
            .ok_or_else(|| Error::input(origin, 0, "header", "", "empty file: no header row"))?;
        let cols: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
        for c in &cols {
            if !KNOWN.contains(&c.as_str()) {
                return Err(Error::input(
                    origin,
                    hline + 1,
                    c,
                    c,
                    format!("unknown column; known: {}", KNOWN.join(", ")),
                ));
            }
            if cols.iter().filter(|d| *d == c).count() > 1 {
                return Err(Error::input(origin, hline + 1, c, c, "column given twice"));
            }
        }
        let idx = |n: &str| cols.iter().position(|c| c == n);
        let need = |n: &str| {
            idx(n).ok_or_else(|| Error::input(origin, hline + 1, n, "", "missing required column"))
        };
        let it = need("time_s")?;
        let ipsi = need("heading_deg")?;
        let ird = need("rudder_deg")?;
        let irpm = need("rpm")?;
        let geo = match (idx("x_m"), idx("y_m"), idx("lat_deg"), idx("lon_deg")) {
            (Some(a), Some(b), None, None) => (a, b, false),
            (None, None, Some(a), Some(b)) => (a, b, true),
            _ => {
                return Err(Error::input(
                    origin,
                    hline + 1,
                    "x_m",
                    header.trim(),
                    "give the position as x_m and y_m, or as lat_deg and lon_deg (one pair)",
                ))
            }
        };
        let isp = idx("speed_mps");
        let ir = idx("yaw_rate_deg_s");

        let mut rows: Vec<(usize, Vec<f64>)> = Vec::new();
        for (ln, line) in lines {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != cols.len() {
                return Err(Error::input(
                    origin,
                    ln + 1,
                    "row",
                    line.trim(),
                    format!("{} cells, the header has {}", cells.len(), cols.len()),
                ));
            }
            let mut vals = Vec::with_capacity(cols.len());
            for (c, cell) in cells.iter().enumerate() {
                let cell = cell.trim();
                if cell.is_empty() {
                    vals.push(f64::NAN);
                    continue;
                }
                match cell.parse::<f64>() {
                    Ok(v) if v.is_finite() => vals.push(v),
                    _ => {
                        return Err(Error::input(
                            origin,
                            ln + 1,
                            &cols[c],
                            cell,
                            "expected a finite number (leave the cell empty for a missing sample)",
                        ))
                    }
                }
            }
            rows.push((ln + 1, vals));
        }
        if rows.len() < 2 {
            return Err(Error::input(
                origin,
                0,
                "time_s",
                rows.len(),
                "need at least 2 data rows",
            ));
        }
        // Time: present and strictly increasing.
        for k in 0..rows.len() {
            let (ln, v) = &rows[k];
            if v[it].is_nan() {
                return Err(Error::input(
                    origin,
                    *ln,
                    "time_s",
                    "",
                    "time may not be missing",
                ));
            }
            if k > 0 && v[it] <= rows[k - 1].1[it] {
                return Err(Error::input(
                    origin,
                    *ln,
                    "time_s",
                    v[it],
                    format!(
                        "time must increase strictly (previous row: {})",
                        rows[k - 1].1[it]
                    ),
                ));
            }
        }
        let t: Vec<f64> = rows.iter().map(|r| r.1[it]).collect();
        let col = |i: usize| -> Vec<f64> { rows.iter().map(|r| r.1[i]).collect() };
        // Inputs: interpolate gaps, ends must be present.
        let fill = |i: usize, name: &str| -> Result<Vec<f64>> {
            let mut v = col(i);
            for end in [0, v.len() - 1] {
                if v[end].is_nan() {
                    return Err(Error::input(
                        origin,
                        rows[end].0,
                        name,
                        "",
                        "an input may not be missing at the first or last row (it could not be interpolated)",
                    ));
                }
            }
            let mut last = 0;
            for k in 1..v.len() {
                if !v[k].is_nan() {
                    for j in last + 1..k {
                        let w = (t[j] - t[last]) / (t[k] - t[last]);
                        v[j] = v[last] + w * (v[k] - v[last]);
                    }
                    last = k;
                }
            }
            Ok(v)
        };
        let rudder: Vec<f64> = fill(ird, "rudder_deg")?
            .into_iter()
            .map(f64::to_radians)
            .collect();
        let n: Vec<f64> = fill(irpm, "rpm")?.into_iter().map(|v| v / 60.0).collect();
        // Heading: unwrap across missing samples.
        let mut psi = col(ipsi);
        let mut prev: Option<f64> = None;
        for p in psi.iter_mut() {
            if p.is_nan() {
                continue;
            }
            let mut a = p.to_radians();
            if let Some(q) = prev {
                a = q + shipdyn::units::wrap_pi(a - q);
            }
            *p = a;
            prev = Some(a);
        }
        let (mut x, mut y) = (col(geo.0), col(geo.1));
        if geo.2 {
            let (lat, lon) = (x.clone(), y.clone());
            let k0 = lat.iter().position(|v| !v.is_nan()).ok_or_else(|| {
                Error::input(origin, 0, "lat_deg", "", "no position fix in the file")
            })?;
            for (k, (la, lo)) in lat.iter().zip(&lon).enumerate() {
                if la.abs() > 90.0 {
                    return Err(Error::input(
                        origin,
                        rows[k].0,
                        "lat_deg",
                        la,
                        "expected |lat| <= 90",
                    ));
                }
                if lo.abs() > 360.0 {
                    return Err(Error::input(
                        origin,
                        rows[k].0,
                        "lon_deg",
                        lo,
                        "expected |lon| <= 360",
                    ));
                }
            }
            let (rn, re) = wgs84_radii(lat[k0].to_radians());
            let c = lat[k0].to_radians().cos();
            for k in 0..lat.len() {
                x[k] = (lat[k] - lat[k0]).to_radians() * rn;
                y[k] = shipdyn::units::wrap_pi((lon[k] - lon[k0]).to_radians()) * re * c;
            }
        }
        for k in 0..t.len() {
            if x[k].is_nan() != y[k].is_nan() {
                return Err(Error::input(
                    origin,
                    rows[k].0,
                    if x[k].is_nan() {
                        cols[geo.0].as_str()
                    } else {
                        cols[geo.1].as_str()
                    },
                    "",
                    "a position fix needs both coordinates",
                ));
            }
        }
        let speed = isp.map(col);
        if let Some(sp) = &speed {
            if let Some(k) = sp.iter().position(|v| *v < 0.0) {
                return Err(Error::input(
                    origin,
                    rows[k].0,
                    "speed_mps",
                    sp[k],
                    "expected a speed >= 0",
                ));
            }
        }
        let r = ir.map(|i| col(i).into_iter().map(f64::to_radians).collect());
        Ok(Trial {
            name: name.to_string(),
            origin: origin.to_string(),
            kind,
            t,
            x,
            y,
            psi,
            rudder,
            n,
            speed,
            r,
        })
    }
}

/// WGS84 meridional and prime-vertical radii of curvature \[m\] at latitude `lat` \[rad\].
fn wgs84_radii(lat: f64) -> (f64, f64) {
    let a = 6_378_137.0;
    let f = 1.0 / 298.257_223_563;
    let e2 = f * (2.0 - f);
    let s2 = lat.sin().powi(2);
    let w = (1.0 - e2 * s2).sqrt();
    (a * (1.0 - e2) / (w * w * w), a / w)
}
