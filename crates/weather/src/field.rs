//! The weather field: layers of gridded variables on regular latitude/longitude grids.
//!
//! A [`WeatherField`] has up to three [`Layer`]s — wind, waves, current — each on its own
//! regular grid and its own time axis (forecast winds, wave models and current analyses come on
//! different meshes and cadences; seed 001 §3 uses 1.25° × 1° 3-hourly winds and waves with
//! 1° five-day currents). Evaluating the field at `(t, lat, lon)` costs **one cell lookup per
//! layer**: the four surrounding nodes of the two bracketing snapshots are found once, and all
//! channels of the layer are interpolated from them.
//!
//! - **Space**: bilinear in (longitude, latitude) degrees. A grid whose longitudes span the full
//!   circle (`nlon · dlon = 360°`) is periodic: the cell between the last and the first
//!   meridian is interpolated like any other, so the antimeridian needs no special case. A
//!   regional grid may itself cross the antimeridian (its longitudes run eastward from
//!   `lon0`).
//! - **Time**: linear between snapshots. A layer with one snapshot is *steady* (valid at all
//!   times; e.g. a climatological current).
//! - **Vectors** are stored as components (wind u/v toward east/north; the wave
//!   from-direction as the unit vector (sin, cos); current u/v), so no trigonometry is done per
//!   node at evaluation; directions come from one `atan2` of the interpolated vector, or, for
//!   a right-hand side, as the normalised vector itself ([`Sample::directed_conditions`]). The wind
//!   *speed* is stored and interpolated as a magnitude as well (interpolating only the
//!   components would lower the speed where the direction turns between nodes).
//! - **Missing nodes** (NaN: land in a wave model, gaps): the bilinear weights are renormalised
//!   over the valid nodes of the cell, channel by channel, and the gradient is that of the
//!   renormalised interpolant. If all four are missing the evaluation fails with
//!   [`Error::AllMissing`].
//! - **Outside** the grid in latitude (or longitude for a regional grid) or in time: an
//!   [`Error::OutOfField`] naming the point needed and the extent available. Nothing is
//!   clamped.
//! - **Current gradient**: analytic, from the same cell (∂/∂north = ∂/∂φ / M,
//!   ∂/∂east = ∂/∂λ / (N cos φ), WGS84 radii of [`waterway::ocean::radii`]).

use crate::error::{Error, Extent, Result};
use crate::time::format_iso;
use shipdyn::dynamics::Directions;
use shipdyn::environment::Conditions;

/// At most this many channels per layer.
pub const MAX_CHANNELS: usize = 4;

/// A regular latitude/longitude grid. Latitudes ascend from `lat0`; longitudes run eastward
/// from `lon0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    lat0: f64,
    dlat: f64,
    nlat: usize,
    lon0: f64,
    dlon: f64,
    nlon: usize,
    periodic: bool,
}

/// The four nodes around a point and the fractions inside the cell.
#[derive(Debug, Clone, Copy)]
struct Cell {
    /// Node indices `j * nlon + i` of (south-west, south-east, north-west, north-east).
    nodes: [usize; 4],
    /// Fraction eastward in the cell.
    fx: f64,
    /// Fraction northward in the cell.
    fy: f64,
}

impl Cell {
    /// Bilinear weights of the four nodes (in [`Cell::nodes`] order).
    #[inline(always)]
    fn weights(&self) -> [f64; 4] {
        let (fx, fy) = (self.fx, self.fy);
        [
            (1.0 - fx) * (1.0 - fy),
            fx * (1.0 - fy),
            (1.0 - fx) * fy,
            fx * fy,
        ]
    }

    /// The weights' derivatives along the cell's east and north fractions.
    #[inline(always)]
    fn gradient_weights(&self) -> ([f64; 4], [f64; 4]) {
        let (fx, fy) = (self.fx, self.fy);
        (
            [-(1.0 - fy), 1.0 - fy, -fy, fy],
            [-(1.0 - fx), -fx, 1.0 - fx, fx],
        )
    }
}

const EDGE_TOL: f64 = 1e-9;

/// The integer part of a finite `x >= 0` (the truncating cast through `i64`: the same value
/// as `x as usize` in fewer instructions, this runs at every integration stage).
#[inline]
fn index(x: f64) -> usize {
    x as i64 as usize
}

impl Grid {
    /// A grid of `nlat` latitudes from `lat0` by `dlat` \[deg\] northward and `nlon`
    /// longitudes from `lon0` by `dlon` eastward. Periodic in longitude when
    /// `nlon · dlon = 360°` (to 1e-6°).
    pub fn new(
        lat0: f64,
        dlat: f64,
        nlat: usize,
        lon0: f64,
        dlon: f64,
        nlon: usize,
    ) -> Result<Grid> {
        let desc = || format!("lat {lat0} + {nlat} x {dlat}, lon {lon0} + {nlon} x {dlon}");
        if !(lat0.is_finite() && dlat.is_finite() && lon0.is_finite() && dlon.is_finite()) {
            return Err(Error::invalid("grid", desc(), "expected finite numbers"));
        }
        if !(dlat > 0.0 && dlon > 0.0) || nlat < 2 || nlon < 2 {
            return Err(Error::invalid(
                "grid",
                desc(),
                "need >= 2 x 2 nodes and increments > 0 (latitudes ascending)",
            ));
        }
        let lat1 = lat0 + (nlat - 1) as f64 * dlat;
        if lat0 < -90.0 - 1e-6 || lat1 > 90.0 + 1e-6 {
            return Err(Error::invalid(
                "grid",
                desc(),
                "latitudes must lie in [-90, 90]",
            ));
        }
        let span = nlon as f64 * dlon;
        if span > 360.0 + 1e-6 {
            return Err(Error::invalid(
                "grid",
                desc(),
                "longitudes must not overlap (nlon x dlon <= 360)",
            ));
        }
        Ok(Grid {
            lat0,
            dlat,
            nlat,
            lon0: waterway::ocean::wrap_lon(lon0),
            dlon,
            nlon,
            periodic: (span - 360.0).abs() <= 1e-6,
        })
    }

    /// Number of latitudes.
    pub fn nlat(&self) -> usize {
        self.nlat
    }
    /// Number of longitudes.
    pub fn nlon(&self) -> usize {
        self.nlon
    }
    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nlat * self.nlon
    }
    /// Always false (a grid has at least 2 × 2 nodes).
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Whether the grid wraps around in longitude.
    pub fn is_periodic(&self) -> bool {
        self.periodic
    }
    /// Latitude of row `j` \[deg\].
    pub fn lat(&self, j: usize) -> f64 {
        self.lat0 + j as f64 * self.dlat
    }
    /// Longitude of column `i` in `[-180, 180)` \[deg\].
    pub fn lon(&self, i: usize) -> f64 {
        waterway::ocean::wrap_lon(self.lon0 + i as f64 * self.dlon)
    }
    /// Latitude increment \[deg\].
    pub fn dlat(&self) -> f64 {
        self.dlat
    }
    /// Longitude increment \[deg\].
    pub fn dlon(&self) -> f64 {
        self.dlon
    }

    /// Spatial extent (longitudes `None` for a periodic grid).
    pub fn extent(&self) -> (Option<(f64, f64)>, (f64, f64)) {
        let lon = (!self.periodic).then(|| (self.lon(0), self.lon(self.nlon - 1)));
        (lon, (self.lat0, self.lat(self.nlat - 1)))
    }

    /// Index of the node nearest to (lat, lon), if inside the grid.
    pub fn nearest(&self, lat: f64, lon: f64) -> Option<usize> {
        let c = self.locate(lat, lon)?;
        let k = usize::from(c.fx >= 0.5) + 2 * usize::from(c.fy >= 0.5);
        Some(c.nodes[k])
    }

    #[inline]
    fn locate(&self, lat: f64, lon: f64) -> Option<Cell> {
        if !(lat.is_finite() && lon.is_finite()) {
            return None;
        }
        let last_j = (self.nlat - 1) as f64;
        let mut sy = (lat - self.lat0) / self.dlat;
        if sy < 0.0 {
            if sy < -EDGE_TOL {
                return None;
            }
            sy = 0.0;
        } else if sy > last_j {
            if sy > last_j + EDGE_TOL {
                return None;
            }
            sy = last_j;
        }
        // sy >= 0: truncation is the floor.
        let j = index(sy).min(self.nlat - 2);
        let fy = sy - j as f64;
        // Eastward degrees from lon0 in [0, 360) (floor, not the slower `rem_euclid`).
        let mut d = lon - self.lon0;
        if (-360.0..0.0).contains(&d) {
            // The floor below is −1 here (`d − 360 × (−1)`, the same bits without the division).
            d += 360.0;
        } else if !(0.0..360.0).contains(&d) {
            d -= 360.0 * waterway::ocean::fast_floor(d / 360.0);
        }
        if d >= 360.0 {
            d -= 360.0;
        } else if d < 0.0 {
            d += 360.0;
        }
        let mut sx = d / self.dlon;
        let (i0, i1, fx);
        if self.periodic {
            let fl = index(sx) as f64;
            let i = index(fl) % self.nlon;
            i0 = i;
            i1 = (i + 1) % self.nlon;
            fx = sx - fl;
        } else {
            let last_i = (self.nlon - 1) as f64;
            if sx > last_i {
                if sx <= last_i + EDGE_TOL {
                    sx = last_i;
                } else if (360.0 / self.dlon - sx) <= EDGE_TOL {
                    // A hair west of lon0, wrapped to almost 360°.
                    sx = 0.0;
                } else {
                    return None;
                }
            }
            let i = index(sx).min(self.nlon - 2);
            i0 = i;
            i1 = i + 1;
            fx = sx - i as f64;
        }
        let r0 = j * self.nlon;
        let r1 = r0 + self.nlon;
        Some(Cell {
            nodes: [r0 + i0, r0 + i1, r1 + i0, r1 + i1],
            fx,
            fy,
        })
    }
}

/// One layer: channels on a grid at one or more instants.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    name: &'static str,
    channels: &'static [&'static str],
    grid: Grid,
    /// Instants \[s since 1970\], strictly increasing; one = steady.
    times: Vec<f64>,
    /// Values, index `((k * nlat + j) * nlon + i) * nch + c`.
    data: Vec<f32>,
    /// The time step where the instants are evenly spaced (to 1e-9 of a step).
    uniform_step: Option<f64>,
}

/// Interpolated channel values and their gradients (per degree of fraction in the cell).
#[derive(Debug, Clone, Copy, Default)]
struct Interp {
    v: [f64; MAX_CHANNELS],
    /// ∂/∂(east fraction), ∂/∂(north fraction).
    gx: [f64; MAX_CHANNELS],
    gy: [f64; MAX_CHANNELS],
}

impl Layer {
    /// A layer from interleaved values (`times.len() * grid.len() * channels.len()`, ordered
    /// time, latitude row (south to north), longitude column, channel). NaN marks a missing
    /// value.
    pub fn new(
        name: &'static str,
        channels: &'static [&'static str],
        grid: Grid,
        times: Vec<f64>,
        data: Vec<f32>,
    ) -> Result<Layer> {
        if channels.is_empty() || channels.len() > MAX_CHANNELS {
            return Err(Error::invalid(
                format!("{name} layer channels"),
                channels.len(),
                "expected 1 to 4 channels",
            ));
        }
        if times.is_empty()
            || times.iter().any(|t| !t.is_finite())
            || times.windows(2).any(|w| w[1] <= w[0])
        {
            return Err(Error::invalid(
                format!("{name} layer times"),
                format!("{} instants", times.len()),
                "need >= 1 finite, strictly increasing instant",
            ));
        }
        let expected = times.len() * grid.len() * channels.len();
        if data.len() != expected {
            return Err(Error::invalid(
                format!("{name} layer values"),
                data.len(),
                &format!("expected {expected} = times x nlat x nlon x channels"),
            ));
        }
        if data.iter().any(|v| v.is_infinite()) {
            return Err(Error::invalid(
                format!("{name} layer values"),
                "inf",
                "expected finite values or NaN for missing",
            ));
        }
        let uniform_step = (times.len() >= 2)
            .then(|| (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64)
            .filter(|&h| {
                times
                    .iter()
                    .enumerate()
                    .all(|(k, &t)| (t - (times[0] + k as f64 * h)).abs() <= 1e-9 * h)
            });
        Ok(Layer {
            name,
            channels,
            grid,
            times,
            data,
            uniform_step,
        })
    }

    /// Wind layer from 10 m components toward east (`u`) and north (`v`) \[m/s\], each
    /// `times.len() * grid.len()` values ordered time, row, column.
    pub fn wind(grid: Grid, times: Vec<f64>, u: &[f32], v: &[f32]) -> Result<Layer> {
        check_len("wind", u.len(), v.len(), times.len() * grid.len())?;
        let mut data = Vec::with_capacity(u.len() * 3);
        for (&a, &b) in u.iter().zip(v) {
            let (a, b) = if a.is_nan() || b.is_nan() {
                (f32::NAN, f32::NAN)
            } else {
                (a, b)
            };
            data.extend_from_slice(&[a, b, (a * a + b * b).sqrt()]);
        }
        Layer::new("wind", &["u10", "v10", "speed"], grid, times, data)
    }

    /// Wave layer from significant wave height \[m\], the direction the waves come from \[deg,
    /// clockwise from north\] and optionally a period \[s\].
    pub fn waves(
        grid: Grid,
        times: Vec<f64>,
        hs: &[f32],
        from_deg: &[f32],
        period: Option<&[f32]>,
    ) -> Result<Layer> {
        let n = times.len() * grid.len();
        check_len("waves", hs.len(), from_deg.len(), n)?;
        if let Some(p) = period {
            check_len("waves", p.len(), n, n)?;
        }
        if let Some(h) = hs.iter().find(|h| **h < 0.0) {
            return Err(Error::invalid("waves Hs", h, "expected >= 0 m"));
        }
        let nch = if period.is_some() { 4 } else { 3 };
        let mut data = Vec::with_capacity(n * nch);
        for k in 0..n {
            let h = hs[k];
            let d = f64::from(from_deg[k]).to_radians();
            let (s, c) = if h.is_nan() || d.is_nan() {
                (f32::NAN, f32::NAN)
            } else {
                (d.sin() as f32, d.cos() as f32)
            };
            data.extend_from_slice(&[if s.is_nan() { f32::NAN } else { h }, s, c]);
            if let Some(p) = period {
                data.push(p[k]);
            }
        }
        let channels: &'static [&'static str] = if period.is_some() {
            &["hs", "from_sin", "from_cos", "period"]
        } else {
            &["hs", "from_sin", "from_cos"]
        };
        Layer::new("waves", channels, grid, times, data)
    }

    /// Current layer from components toward east (`u`) and north (`v`) \[m/s\].
    pub fn current(grid: Grid, times: Vec<f64>, u: &[f32], v: &[f32]) -> Result<Layer> {
        check_len("current", u.len(), v.len(), times.len() * grid.len())?;
        let mut data = Vec::with_capacity(u.len() * 2);
        for (&a, &b) in u.iter().zip(v) {
            if a.is_nan() || b.is_nan() {
                data.extend_from_slice(&[f32::NAN, f32::NAN]);
            } else {
                data.extend_from_slice(&[a, b]);
            }
        }
        Layer::new("current", &["u", "v"], grid, times, data)
    }

    /// The layer's name.
    pub fn name(&self) -> &'static str {
        self.name
    }
    /// Channel names.
    pub fn channels(&self) -> &'static [&'static str] {
        self.channels
    }
    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }
    /// The instants \[s since 1970\].
    pub fn times(&self) -> &[f64] {
        &self.times
    }
    /// All values (see [`Layer::new`] for the order).
    pub fn data(&self) -> &[f32] {
        &self.data
    }
    /// Whether the layer is steady (one snapshot).
    pub fn is_steady(&self) -> bool {
        self.times.len() == 1
    }

    /// Values of channel `c` at snapshot `k` (row-major, south to north).
    pub fn channel(&self, k: usize, c: usize) -> Vec<f32> {
        let nch = self.channels.len();
        let n = self.grid.len();
        self.data[k * n * nch..(k + 1) * n * nch]
            .iter()
            .skip(c)
            .step_by(nch)
            .copied()
            .collect()
    }

    /// The layer's extent.
    pub fn extent(&self) -> Extent {
        let (lon, lat) = self.grid.extent();
        Extent {
            lat,
            lon,
            time: (!self.is_steady()).then(|| (self.times[0], self.times[self.times.len() - 1])),
        }
    }

    fn out_of_field(&self, t: f64, lat: f64, lon: f64) -> Error {
        Error::OutOfField {
            layer: self.name,
            needed: Box::new(Extent {
                lat: (lat, lat),
                lon: Some((lon, lon)),
                time: Some((t, t)),
            }),
            available: Box::new(self.extent()),
        }
    }

    /// Snapshot index and fraction for time `t`.
    #[inline]
    fn bracket(&self, t: f64) -> Option<(usize, f64)> {
        let n = self.times.len();
        if n == 1 {
            return Some((0, 0.0));
        }
        let (t0, t1) = (self.times[0], self.times[n - 1]);
        if !(t >= t0 - 1e-6 && t <= t1 + 1e-6) {
            return None;
        }
        let k = match self.uniform_step {
            // (t − t0)/h > −1e-6/h: the truncating cast is the floor (or 0).
            Some(h) => index(((t - t0) / h).max(0.0)).min(n - 2),
            None => self.times.partition_point(|&tk| tk <= t).clamp(1, n - 1) - 1,
        };
        let f = ((t - self.times[k]) / (self.times[k + 1] - self.times[k])).clamp(0.0, 1.0);
        Some((k, f))
    }

    /// The cell around (lat, lon) and the snapshot bracket of `t`, or the error naming the
    /// extent.
    #[inline(always)]
    fn place(&self, t: f64, lat: f64, lon: f64) -> Result<(Cell, usize, f64)> {
        let cell = self
            .grid
            .locate(lat, lon)
            .ok_or_else(|| self.out_of_field(t, lat, lon))?;
        let (k, ft) = self
            .bracket(t)
            .ok_or_else(|| self.out_of_field(t, lat, lon))?;
        Ok((cell, k, ft))
    }

    /// Interpolates all channels at (t, lat, lon); gradients in cell fractions.
    #[inline]
    fn interp(&self, t: f64, lat: f64, lon: f64) -> Result<Interp> {
        let (cell, k, ft) = self.place(t, lat, lon)?;
        self.interp_at(&cell, k, ft, t, lat, lon)
    }

    /// [`Layer::interp`] in a placed cell.
    #[inline]
    fn interp_at(
        &self,
        cell: &Cell,
        k: usize,
        ft: f64,
        t: f64,
        lat: f64,
        lon: f64,
    ) -> Result<Interp> {
        let nch = self.channels.len();
        let w = cell.weights();
        let (wx, wy) = cell.gradient_weights();
        let mut out = Interp::default();
        let n = self.grid.len();
        for (kk, tw) in [(k, 1.0 - ft), (k + 1, ft)] {
            if tw == 0.0 {
                continue;
            }
            let base = kk * n;
            // Fast path: the four nodes complete (no NaN) — plain bilinear for every channel.
            let idx = [
                (base + cell.nodes[0]) * nch,
                (base + cell.nodes[1]) * nch,
                (base + cell.nodes[2]) * nch,
                (base + cell.nodes[3]) * nch,
            ];
            let complete = idx
                .iter()
                .all(|&i| self.data[i..i + nch].iter().all(|v| !v.is_nan()));
            if complete {
                for c in 0..nch {
                    let q = [
                        f64::from(self.data[idx[0] + c]),
                        f64::from(self.data[idx[1] + c]),
                        f64::from(self.data[idx[2] + c]),
                        f64::from(self.data[idx[3] + c]),
                    ];
                    let v = w[0] * q[0] + w[1] * q[1] + w[2] * q[2] + w[3] * q[3];
                    let gx = wx[0] * q[0] + wx[1] * q[1] + wx[2] * q[2] + wx[3] * q[3];
                    let gy = wy[0] * q[0] + wy[1] * q[1] + wy[2] * q[2] + wy[3] * q[3];
                    out.v[c] += tw * v;
                    out.gx[c] += tw * gx;
                    out.gy[c] += tw * gy;
                }
                continue;
            }
            for c in 0..nch {
                let (mut s, mut sw, mut sx, mut swx, mut sy, mut swy) =
                    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
                let mut valid = 0usize;
                let mut plain = 0.0;
                for q in 0..4 {
                    let val = self.data[(base + cell.nodes[q]) * nch + c];
                    if val.is_nan() {
                        continue;
                    }
                    let val = f64::from(val);
                    valid += 1;
                    plain += val;
                    s += w[q] * val;
                    sw += w[q];
                    sx += wx[q] * val;
                    swx += wx[q];
                    sy += wy[q] * val;
                    swy += wy[q];
                }
                let (v, gx, gy) = if valid == 4 {
                    (s, sx, sy)
                } else if valid == 0 {
                    return Err(Error::AllMissing {
                        layer: self.name,
                        channel: self.channels[c],
                        lat,
                        lon,
                        time: format_iso(t),
                    });
                } else if sw > 1e-12 {
                    let v = s / sw;
                    (v, (sx - v * swx) / sw, (sy - v * swy) / sw)
                } else {
                    // On a missing node whose valid neighbours all have zero weight: their mean.
                    (plain / valid as f64, 0.0, 0.0)
                };
                out.v[c] += tw * v;
                out.gx[c] += tw * gx;
                out.gy[c] += tw * gy;
            }
        }
        Ok(out)
    }

    /// Loads the nodes of `cell` at snapshots `k` and `k + 1` (where it exists) into `cache`.
    fn fill(&self, cache: &mut CellCache, cell: &Cell, k: usize) {
        let nch = self.channels.len();
        let n = self.grid.len();
        cache.key = (cell.nodes[0], k);
        cache.complete = true;
        for (slot, kk) in [k, k + 1].into_iter().enumerate() {
            if kk >= self.times.len() {
                continue;
            }
            for (q, &node) in cell.nodes.iter().enumerate() {
                let i = (kk * n + node) * nch;
                for c in 0..nch {
                    let v = self.data[i + c];
                    cache.complete &= !v.is_nan();
                    cache.q[slot][c][q] = f64::from(v);
                }
            }
        }
    }

    /// [`Layer::interp_at`] from the nodes kept in `cache` (loaded when the cell or the
    /// snapshot pair changes): the same arithmetic in the same order, so the same bits. Falls
    /// back to [`Layer::interp_at`] in a cell with a missing node. Gradients only when
    /// `gradient`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn interp_cached(
        &self,
        cache: &mut CellCache,
        cell: &Cell,
        k: usize,
        ft: f64,
        t: f64,
        lat: f64,
        lon: f64,
        gradient: bool,
    ) -> Result<Interp> {
        if cache.key != (cell.nodes[0], k) {
            self.fill(cache, cell, k);
        }
        if !cache.complete {
            return self.interp_at(cell, k, ft, t, lat, lon);
        }
        let nch = self.channels.len();
        let w = cell.weights();
        let mut out = Interp::default();
        for (slot, tw) in [(0, 1.0 - ft), (1, ft)] {
            if tw == 0.0 {
                continue;
            }
            for c in 0..nch {
                let q = &cache.q[slot][c];
                let v = w[0] * q[0] + w[1] * q[1] + w[2] * q[2] + w[3] * q[3];
                out.v[c] += tw * v;
            }
            if gradient {
                let (wx, wy) = cell.gradient_weights();
                for c in 0..nch {
                    let q = &cache.q[slot][c];
                    let gx = wx[0] * q[0] + wx[1] * q[1] + wx[2] * q[2] + wx[3] * q[3];
                    let gy = wy[0] * q[0] + wy[1] * q[1] + wy[2] * q[2] + wy[3] * q[3];
                    out.gx[c] += tw * gx;
                    out.gy[c] += tw * gy;
                }
            }
        }
        Ok(out)
    }

    /// Channel values at (t \[s since 1970\], lat, lon \[deg\]).
    pub fn values(&self, t: f64, lat: f64, lon: f64) -> Result<[f64; MAX_CHANNELS]> {
        Ok(self.interp(t, lat, lon)?.v)
    }

    /// Channel values and their gradients toward north and east \[per m\].
    pub fn values_and_gradient(
        &self,
        t: f64,
        lat: f64,
        lon: f64,
    ) -> Result<([f64; MAX_CHANNELS], [[f64; 2]; MAX_CHANNELS])> {
        let r = self.interp(t, lat, lon)?;
        Ok((r.v, self.gradient_per_metre(&r, lat.to_radians().sin_cos())))
    }

    /// The gradients of `r` (per cell fraction) toward north and east \[per m\] at the
    /// latitude whose sine and cosine are `(sin, cos)`.
    #[inline]
    fn gradient_per_metre(&self, r: &Interp, (sin, cos): (f64, f64)) -> [[f64; 2]; MAX_CHANNELS] {
        let (m, nr) = waterway::ocean::radii_from_sin(sin);
        let per_north = 1.0 / (self.grid.dlat.to_radians() * m);
        let per_east = 1.0 / (self.grid.dlon.to_radians() * nr * cos);
        let mut g = [[0.0; 2]; MAX_CHANNELS];
        for (c, gc) in g.iter_mut().enumerate() {
            *gc = [r.gy[c] * per_north, r.gx[c] * per_east];
        }
        g
    }
}

/// The nodes of one cell at two consecutive snapshots, as kept by a [`Cursor`].
#[derive(Debug, Clone, Copy)]
struct CellCache {
    /// (south-west node, first snapshot) of the cell held; `usize::MAX` when empty.
    key: (usize, usize),
    /// Values \[snapshot\]\[channel\]\[node\] (nodes as in [`Cell::nodes`]).
    q: [[[f64; 4]; MAX_CHANNELS]; 2],
    /// No node value of either snapshot is missing.
    complete: bool,
}

impl Default for CellCache {
    fn default() -> Self {
        CellCache {
            key: (usize::MAX, usize::MAX),
            q: [[[0.0; 4]; MAX_CHANNELS]; 2],
            complete: false,
        }
    }
}

/// Evaluates a [`WeatherField`] along a trajectory: each layer keeps the nodes of the cell
/// and snapshot pair it last used, so consecutive evaluations inside the same cell (a ship
/// crosses a 1° cell in hours, an integration stage is seconds) skip the node loads and the
/// missing-value checks, and layers sharing a grid and time axis (wind and waves of one
/// model) share one cell lookup. Results are bit for bit those of [`WeatherField::sample`]
/// (the same arithmetic in the same order); a cursor is cheap to make and belongs to one
/// thread.
#[derive(Debug, Clone)]
pub struct Cursor<'a> {
    field: &'a WeatherField,
    cache: [CellCache; 3],
    /// The waves are on the wind's grid and instants.
    waves_on_wind: bool,
}

impl<'a> Cursor<'a> {
    /// A cursor on `field` (nothing cached yet).
    pub fn new(field: &'a WeatherField) -> Cursor<'a> {
        let waves_on_wind = match (&field.wind, &field.waves) {
            (Some(w), Some(v)) => w.grid == v.grid && w.times == v.times,
            _ => false,
        };
        Cursor {
            field,
            cache: [CellCache::default(); 3],
            waves_on_wind,
        }
    }

    /// The field.
    pub fn field(&self) -> &'a WeatherField {
        self.field
    }

    /// [`WeatherField::sample`], through the cache.
    #[inline]
    pub fn sample(&mut self, t: f64, lat: f64, lon: f64, gradient: bool) -> Result<Sample> {
        self.sample_with(t, lat, lon, gradient, || lat.to_radians().sin_cos())
    }

    /// [`Cursor::sample`] with the sine and cosine of the latitude (for the current's
    /// gradient per metre) from `sin_cos_lat`, called only when a gradient is wanted: a
    /// caller that integrates in radians passes the values it computes anyway (they may
    /// differ from those of `lat.to_radians()` in the last bit).
    #[inline]
    pub fn sample_with(
        &mut self,
        t: f64,
        lat: f64,
        lon: f64,
        gradient: bool,
        sin_cos_lat: impl FnOnce() -> (f64, f64),
    ) -> Result<Sample> {
        let f = self.field;
        let [c_wind, c_waves, c_current] = &mut self.cache;
        let mut placed = None;
        let wind = match &f.wind {
            Some(l) => {
                let (cell, k, ft) = l.place(t, lat, lon)?;
                placed = Some((cell, k, ft));
                Some(l.interp_cached(c_wind, &cell, k, ft, t, lat, lon, false)?.v)
            }
            None => None,
        };
        let waves = match &f.waves {
            Some(l) => {
                let (cell, k, ft) = match placed {
                    Some(p) if self.waves_on_wind => p,
                    _ => l.place(t, lat, lon)?,
                };
                Some(
                    l.interp_cached(c_waves, &cell, k, ft, t, lat, lon, false)?
                        .v,
                )
            }
            None => None,
        };
        let current = match &f.current {
            Some(l) => {
                let (cell, k, ft) = l.place(t, lat, lon)?;
                let r = l.interp_cached(c_current, &cell, k, ft, t, lat, lon, gradient)?;
                let g = if gradient {
                    l.gradient_per_metre(&r, sin_cos_lat())
                } else {
                    [[0.0; 2]; MAX_CHANNELS]
                };
                Some((r.v, g))
            }
            None => None,
        };
        Ok(f.assemble(wind, waves, current, gradient))
    }

    /// [`WeatherField::conditions`], through the cache.
    #[inline]
    pub fn conditions(&mut self, t: f64, lat: f64, lon: f64) -> Result<Conditions> {
        Ok(self.sample(t, lat, lon, true)?.conditions())
    }
}

fn check_len(layer: &str, a: usize, b: usize, n: usize) -> Result<()> {
    if a != n || b != n {
        return Err(Error::invalid(
            format!("{layer} layer values"),
            format!("{a} and {b}"),
            &format!("expected {n} = times x nlat x nlon each"),
        ));
    }
    Ok(())
}

/// Weather at one point and instant, in the field's own terms.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sample {
    /// 10 m wind toward east \[m/s\].
    pub wind_east: f64,
    /// 10 m wind toward north \[m/s\].
    pub wind_north: f64,
    /// 10 m wind speed \[m/s\] (interpolated as a magnitude).
    pub wind_speed: f64,
    /// Significant wave height \[m\].
    pub hs: f64,
    /// The direction the waves come from as an interpolated vector (sin, cos) (not of unit
    /// length between nodes; (0, 0) without waves): [`Sample::wave_from`].
    pub wave_from_sin: f64,
    /// See [`Sample::wave_from_sin`].
    pub wave_from_cos: f64,
    /// Wave period \[s\] where the field has one.
    pub wave_period: Option<f64>,
    /// Current toward east \[m/s\].
    pub current_east: f64,
    /// Current toward north \[m/s\].
    pub current_north: f64,
    /// \[\[∂c_N/∂x, ∂c_N/∂y\], \[∂c_E/∂x, ∂c_E/∂y\]\] with x north, y east \[1/s\].
    pub current_gradient: [[f64; 2]; 2],
}

impl Sample {
    /// Direction the wind comes from \[rad, clockwise from north\] (0 in calm).
    pub fn wind_from(&self) -> f64 {
        if self.wind_east == 0.0 && self.wind_north == 0.0 {
            0.0
        } else {
            (-self.wind_east).atan2(-self.wind_north)
        }
    }

    /// Direction the waves come from \[rad, clockwise from north\] (0 without waves).
    pub fn wave_from(&self) -> f64 {
        if self.wave_from_sin == 0.0 && self.wave_from_cos == 0.0 {
            0.0
        } else {
            self.wave_from_sin.atan2(self.wave_from_cos)
        }
    }

    /// (sin, cos) of the directions the wind and the waves come from, from their interpolated
    /// vectors (no trigonometric call; the same as the sine and cosine of
    /// [`Sample::wind_from`] and [`Sample::wave_from`] to rounding, (0, 1) where calm).
    #[inline]
    pub fn directions(&self) -> Directions {
        let unit = |s: f64, c: f64| {
            if s == 0.0 && c == 0.0 {
                (0.0, 1.0)
            } else {
                let r = (s * s + c * c).sqrt();
                (s / r, c / r)
            }
        };
        Directions {
            wind_from: unit(-self.wind_east, -self.wind_north),
            wave_from: unit(self.wave_from_sin, self.wave_from_cos),
        }
    }

    /// The sample as shipdyn [`Conditions`] (current gradient included).
    pub fn conditions(&self) -> Conditions {
        Conditions {
            wind_from: self.wind_from(),
            wave_from: self.wave_from(),
            ..self.directed_conditions().0
        }
    }

    /// The sample as [`Conditions`] without the two angles (NaN there) and their (sin, cos)
    /// beside them, for `shipdyn::dynamics::derivatives_and_propeller_directed`: a right-hand
    /// side in a field needs no `atan2` and no `sin_cos` for the directions.
    #[inline]
    pub fn directed_conditions(&self) -> (Conditions, Directions) {
        (
            Conditions {
                current_north: self.current_north,
                current_east: self.current_east,
                wind_speed: self.wind_speed,
                wind_from: f64::NAN,
                wave_height: self.hs,
                wave_from: f64::NAN,
                current_gradient: self.current_gradient,
            },
            self.directions(),
        )
    }
}

/// Wind, waves and current; an absent layer is calm.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WeatherField {
    /// 10 m wind (channels u10, v10, speed).
    pub wind: Option<Layer>,
    /// Sea state (channels hs, from_sin, from_cos\[, period\]).
    pub waves: Option<Layer>,
    /// Surface current (channels u, v).
    pub current: Option<Layer>,
}

impl WeatherField {
    /// The layers present.
    pub fn layers(&self) -> impl Iterator<Item = &Layer> {
        [&self.wind, &self.waves, &self.current]
            .into_iter()
            .flatten()
    }

    /// Weather at `t` \[s since 1970\], `lat`, `lon` \[deg\]; the current gradient only when
    /// `gradient` is true.
    #[inline]
    pub fn sample(&self, t: f64, lat: f64, lon: f64, gradient: bool) -> Result<Sample> {
        let wind = match &self.wind {
            Some(l) => Some(l.values(t, lat, lon)?),
            None => None,
        };
        let waves = match &self.waves {
            Some(l) => Some(l.values(t, lat, lon)?),
            None => None,
        };
        let current = match &self.current {
            Some(l) if gradient => Some(l.values_and_gradient(t, lat, lon)?),
            Some(l) => Some((l.values(t, lat, lon)?, [[0.0; 2]; MAX_CHANNELS])),
            None => None,
        };
        Ok(self.assemble(wind, waves, current, gradient))
    }

    /// A sample from the layers' channel values (and the current's gradient).
    #[inline]
    fn assemble(
        &self,
        wind: Option<[f64; MAX_CHANNELS]>,
        waves: Option<[f64; MAX_CHANNELS]>,
        current: Option<([f64; MAX_CHANNELS], [[f64; 2]; MAX_CHANNELS])>,
        gradient: bool,
    ) -> Sample {
        let mut s = Sample::default();
        if let Some(v) = wind {
            s.wind_east = v[0];
            s.wind_north = v[1];
            s.wind_speed = v[2];
        }
        if let Some(v) = waves {
            s.hs = v[0].max(0.0);
            (s.wave_from_sin, s.wave_from_cos) = (v[1], v[2]);
            if self.waves.as_ref().is_some_and(|w| w.channels.len() == 4) {
                s.wave_period = Some(v[3]);
            }
        }
        if let Some((v, g)) = current {
            s.current_east = v[0];
            s.current_north = v[1];
            if gradient {
                s.current_gradient = [g[1], g[0]];
            }
        }
        s
    }

    /// shipdyn conditions at `t`, `lat`, `lon`, with the current gradient.
    #[inline]
    pub fn conditions(&self, t: f64, lat: f64, lon: f64) -> Result<Conditions> {
        Ok(self.sample(t, lat, lon, true)?.conditions())
    }

    /// Checks that every layer covers `needed` (a voyage's box and time span), naming the
    /// first layer that does not and what it covers.
    pub fn check_covers(&self, needed: &Extent) -> Result<()> {
        for layer in self.layers() {
            let have = layer.extent();
            let lat_ok =
                needed.lat.0 >= have.lat.0 - EDGE_TOL && needed.lat.1 <= have.lat.1 + EDGE_TOL;
            let lon_ok = match (have.lon, needed.lon) {
                (None, _) => true,
                (Some(_), None) => false,
                (Some((hw, he)), Some((nw, ne))) => {
                    let span = (he - hw).rem_euclid(360.0);
                    let a = (nw - hw).rem_euclid(360.0);
                    let b = a + (ne - nw).rem_euclid(360.0);
                    a <= span + EDGE_TOL && b <= span + EDGE_TOL
                }
            };
            let time_ok = match (have.time, needed.time) {
                (None, _) => true,
                (Some(_), None) => false,
                (Some((h0, h1)), Some((n0, n1))) => n0 >= h0 - 1e-6 && n1 <= h1 + 1e-6,
            };
            if !(lat_ok && lon_ok && time_ok) {
                return Err(Error::OutOfField {
                    layer: layer.name,
                    needed: Box::new(*needed),
                    available: Box::new(have),
                });
            }
        }
        Ok(())
    }
}

/// A [`WeatherField`] seen through shipdyn's [`shipdyn::environment::Environment`] trait in a
/// local frame: simulation time `t` \[s\] counts from `t0` \[s since 1970\] and the local
/// north/east metres map to latitude/longitude through the azimuthal equidistant projection
/// about `origin` (valid to ~30 km; ocean passages integrate latitude and longitude directly
/// and call [`WeatherField::conditions`]).
///
/// The trait cannot fail, so an evaluation outside the field returns calm conditions and
/// records the first error; check [`LocalWeather::take_error`] after a run.
#[derive(Debug)]
pub struct LocalWeather<'a> {
    field: &'a WeatherField,
    projection: waterway::LocalProjection,
    t0: f64,
    error: std::cell::RefCell<Option<Error>>,
}

impl<'a> LocalWeather<'a> {
    /// The field about `origin` from epoch `t0`.
    pub fn new(field: &'a WeatherField, origin: waterway::LatLon, t0: f64) -> Result<Self> {
        let projection = waterway::LocalProjection::new(origin).ok_or_else(|| {
            Error::invalid(
                "origin",
                format!("{origin:?}"),
                "expected a valid lat/lon off the poles",
            )
        })?;
        Ok(LocalWeather {
            field,
            projection,
            t0,
            error: std::cell::RefCell::new(None),
        })
    }

    /// The first evaluation error, if any, clearing it.
    pub fn take_error(&self) -> Option<Error> {
        self.error.borrow_mut().take()
    }
}

impl shipdyn::environment::Environment for LocalWeather<'_> {
    fn at(&self, t: f64, x: f64, y: f64) -> Conditions {
        let p = self.projection.inverse(waterway::Vec2::new(x, y));
        match self.field.conditions(self.t0 + t, p.lat, p.lon) {
            Ok(c) => c,
            Err(e) => {
                let mut slot = self.error.borrow_mut();
                if slot.is_none() {
                    *slot = Some(e);
                }
                Conditions::default()
            }
        }
    }
    // The current gradient is filled by `at` from the same cell lookup, so the default
    // `current_gradient` (None) keeps it.
}

#[cfg(test)]
mod tests {
    /// The directions' (sin, cos) from the interpolated vectors are those of the angles to
    /// rounding, in every quadrant, with vectors not of unit length, and (0, 1) where calm;
    /// the directed conditions are the conditions but for the two angles.
    #[test]
    fn directions_are_the_sines_and_cosines_of_the_angles() {
        use super::Sample;
        for k in 0..720 {
            let a = (k as f64 * 0.5 + 0.1).to_radians();
            let b = (k as f64 * 1.3 - 200.0).to_radians();
            let s = Sample {
                wind_east: -7.0 * a.sin(),
                wind_north: -7.0 * a.cos(),
                wind_speed: 7.0,
                hs: 2.0,
                wave_from_sin: 0.6 * b.sin(),
                wave_from_cos: 0.6 * b.cos(),
                current_east: 0.3,
                current_north: -0.2,
                ..Default::default()
            };
            let d = s.directions();
            for ((sn, cs), angle) in [(d.wind_from, s.wind_from()), (d.wave_from, s.wave_from())] {
                let (ws, wc) = angle.sin_cos();
                assert!((sn - ws).abs() < 1e-15 && (cs - wc).abs() < 1e-15, "{k}");
            }
            let (c, dirs) = s.directed_conditions();
            assert_eq!(dirs, d);
            assert!(c.wind_from.is_nan() && c.wave_from.is_nan());
            let full = s.conditions();
            assert_eq!(
                (full.wind_from, full.wave_from),
                (s.wind_from(), s.wave_from())
            );
            assert_eq!(
                shipdyn::environment::Conditions {
                    wind_from: full.wind_from,
                    wave_from: full.wave_from,
                    ..c
                },
                full
            );
        }
        let calm = Sample::default().directions();
        assert_eq!((calm.wind_from, calm.wave_from), ((0.0, 1.0), (0.0, 1.0)));
    }

    use super::*;

    fn grid_1deg() -> Grid {
        // 10..20 N, 170 E .. 170 W across the antimeridian (21 columns).
        Grid::new(10.0, 1.0, 11, 170.0, 1.0, 21).unwrap()
    }

    /// A current u = a·lon' + b·lat + c·t with lon' the eastward degrees from 170 E.
    fn linear_current(g: &Grid, times: &[f64]) -> (Vec<f32>, Vec<f32>) {
        let mut u = Vec::new();
        let mut v = Vec::new();
        for &t in times {
            for j in 0..g.nlat() {
                for i in 0..g.nlon() {
                    let x = i as f64;
                    let y = g.lat(j);
                    u.push((0.01 * x + 0.02 * y + 1e-5 * t) as f32);
                    v.push((-0.03 * x) as f32);
                }
            }
        }
        (u, v)
    }

    #[test]
    fn bilinear_and_linear_in_time_across_the_antimeridian() {
        let g = grid_1deg();
        let times = vec![0.0, 10_800.0];
        let (u, v) = linear_current(&g, &times);
        let layer = Layer::current(g, times, &u, &v).unwrap();
        let f = WeatherField {
            current: Some(layer),
            ..Default::default()
        };
        // 179.5 W is 10.5 columns east of 170 E.
        let s = f.sample(5400.0, 12.25, -179.5, true).unwrap();
        let want = 0.01 * 10.5 + 0.02 * 12.25 + 1e-5 * 5400.0;
        assert!((s.current_east - want).abs() < 1e-6, "{}", s.current_east);
        assert!((s.current_north + 0.03 * 10.5).abs() < 1e-6);
        // Analytic gradient: ∂u/∂north = 0.02 per degree of latitude / (M · π/180).
        let phi = 12.25f64.to_radians();
        let (m, n) = waterway::ocean::radii(phi);
        let dn = 0.02 / (m * 1f64.to_radians());
        let de = 0.01 / (n * phi.cos() * 1f64.to_radians());
        let g2 = s.current_gradient;
        assert!((g2[1][0] - dn).abs() < 1e-12 * 1e3, "{} vs {dn}", g2[1][0]);
        assert!((g2[1][1] - de).abs() < 1e-12 * 1e3, "{} vs {de}", g2[1][1]);
        let den = -0.03 / (n * phi.cos() * 1f64.to_radians());
        assert!((g2[0][1] - den).abs() < 1e-9 && g2[0][0].abs() < 1e-12);
        // The same point given as 180.5 E.
        let s2 = f.sample(5400.0, 12.25, 180.5, false).unwrap();
        assert!((s2.current_east - s.current_east).abs() < 1e-12);
    }

    #[test]
    fn gradient_matches_finite_differences_with_a_missing_node() {
        let g = grid_1deg();
        let times = vec![0.0];
        let (mut u, v) = linear_current(&g, &times);
        // Make u curved and knock out one node.
        for (k, x) in u.iter_mut().enumerate() {
            *x += ((k % 7) as f32) * 0.01;
        }
        u[3 * 21 + 4] = f32::NAN;
        let layer = Layer::current(g, times, &u, &v).unwrap();
        let f = WeatherField {
            current: Some(layer),
            ..Default::default()
        };
        for (lat, lon) in [(13.3, 174.6), (12.7, 173.2), (13.0, 174.0), (15.5, -175.25)] {
            let s = f.sample(0.0, lat, lon, true).unwrap();
            // Central differences of 1e-5 deg.
            let h = 1e-5;
            let phi = f64::to_radians(lat);
            let (m, n) = waterway::ocean::radii(phi);
            let a = f.sample(0.0, lat + h, lon, false).unwrap().current_east;
            let b = f.sample(0.0, lat - h, lon, false).unwrap().current_east;
            let dn = (a - b) / (2.0 * h.to_radians() * m);
            let a = f.sample(0.0, lat, lon + h, false).unwrap().current_east;
            let b = f.sample(0.0, lat, lon - h, false).unwrap().current_east;
            let de = (a - b) / (2.0 * h.to_radians() * n * phi.cos());
            let (gn, ge) = (s.current_gradient[1][0], s.current_gradient[1][1]);
            if (lat, lon) != (13.0, 174.0) {
                assert!(
                    (gn - dn).abs() < 1e-6 * dn.abs().max(1e-9),
                    "{lat} {lon}: {gn} vs {dn}"
                );
                assert!(
                    (ge - de).abs() < 1e-6 * de.abs().max(1e-9),
                    "{lat} {lon}: {ge} vs {de}"
                );
            }
            assert!(s.current_east.is_finite());
        }
        // Inside the cell with the missing node the value is the renormalised mean of the three
        // others; at the missing node itself, the mean of its valid neighbours of weight 0.
        let s = f.sample(0.0, 13.0, 174.0, false).unwrap();
        let nb = [u[3 * 21 + 5], u[4 * 21 + 4], u[4 * 21 + 5]];
        let mean = nb.iter().map(|&x| f64::from(x)).sum::<f64>() / 3.0;
        // Point (13, 174) lies on the node; its cell is the one to the north-east.
        assert!(
            (s.current_east - mean).abs() < 1e-6,
            "{} vs {mean}",
            s.current_east
        );
    }

    #[test]
    fn cursor_gives_the_bits_of_sample() {
        // Wind and waves on one grid (shared lookup), a steady current on another, a missing
        // wave node and a missing current node; a walk across cells, snapshots and the
        // antimeridian, back and forth.
        let g = grid_1deg();
        let times = vec![0.0, 10_800.0, 21_600.0];
        let n = g.len();
        let cg = Grid::new(11.0, 0.5, 15, 171.0, 0.5, 31).unwrap();
        let mut cu: Vec<f32> = (0..cg.len()).map(|k| (k as f32 * 0.21).sin()).collect();
        let cv: Vec<f32> = (0..cg.len()).map(|k| (k as f32 * 0.13).cos()).collect();
        cu[4 * 31 + 7] = f32::NAN;
        let mut u = Vec::new();
        let mut v = Vec::new();
        let mut hs = Vec::new();
        let mut dir = Vec::new();
        for k in 0..times.len() * n {
            let x = k as f32;
            u.push((x * 0.37).sin() * 12.0);
            v.push((x * 0.11).cos() * 9.0);
            hs.push(1.0 + (x * 0.05).sin().abs() * 4.0);
            dir.push((x * 7.0) % 360.0);
        }
        hs[n + 3 * 21 + 9] = f32::NAN;
        let f = WeatherField {
            wind: Some(Layer::wind(g, times.clone(), &u, &v).unwrap()),
            waves: Some(Layer::waves(g, times, &hs, &dir, None).unwrap()),
            current: Some(Layer::current(cg, vec![0.0], &cu, &cv).unwrap()),
        };
        let mut cur = Cursor::new(&f);
        assert!(cur.waves_on_wind);
        let mut checked = 0;
        for step in 0..4000 {
            let s = step as f64;
            let t = (s * 7.3) % 21_600.0;
            let lat = 14.5 + 3.4 * (s * 0.003).sin();
            let lon = waterway::ocean::wrap_lon(178.0 + 7.1 * (s * 0.002).sin());
            for grad in [true, false] {
                match (f.sample(t, lat, lon, grad), cur.sample(t, lat, lon, grad)) {
                    (Ok(a), Ok(b)) => {
                        assert_eq!(a, b, "{t} {lat} {lon}");
                        assert_eq!(a.wind_speed.to_bits(), b.wind_speed.to_bits());
                        assert_eq!(a.hs.to_bits(), b.hs.to_bits());
                        checked += 1;
                    }
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
                    (a, b) => panic!("{a:?} vs {b:?}"),
                }
            }
        }
        assert!(checked > 7000, "{checked}");
        // In the cells of the missing wave node (snapshot 1) and current node: the slow path.
        for (t, lat, lon) in [
            (5000.0, 13.2, 179.3),
            (12_000.0, 12.6, -179.4),
            (0.0, 13.2, 174.7),
        ] {
            let a = f.sample(t, lat, lon, true).unwrap();
            assert_eq!(a, cur.sample(t, lat, lon, true).unwrap());
            assert!(a.hs.is_finite() && a.current_east.is_finite());
        }
        // Outside: the same error.
        let e = cur.sample(30_000.0, 12.0, 175.0, true).unwrap_err();
        assert_eq!(
            e.to_string(),
            f.sample(30_000.0, 12.0, 175.0, true)
                .unwrap_err()
                .to_string()
        );
        assert_eq!(
            cur.conditions(100.0, 12.0, 175.0).unwrap(),
            f.conditions(100.0, 12.0, 175.0).unwrap()
        );
    }

    #[test]
    fn all_missing_and_outside_are_errors() {
        let g = grid_1deg();
        let n = g.len();
        let hs = vec![f32::NAN; n];
        let dir = vec![0.0f32; n];
        let w = Layer::waves(
            g,
            vec![100.0, 200.0],
            &[hs.clone(), hs].concat(),
            &[dir.clone(), dir].concat(),
            None,
        )
        .unwrap();
        let f = WeatherField {
            waves: Some(w),
            ..Default::default()
        };
        let e = f.sample(150.0, 12.0, 175.0, false).unwrap_err();
        assert!(matches!(e, Error::AllMissing { channel: "hs", .. }), "{e}");
        // Outside in time, latitude and longitude: the message names what was needed and had.
        let e = f.sample(250.0, 12.0, 175.0, false).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("waves weather needed at lat 12.000")
                && msg.contains("covers lat 10.000..20.000"),
            "{msg}"
        );
        assert!(msg.contains("lon 170.000..-170.000"), "{msg}");
        assert!(matches!(
            f.sample(150.0, 9.5, 175.0, false),
            Err(Error::OutOfField { .. })
        ));
        assert!(matches!(
            f.sample(150.0, 12.0, -169.0, false),
            Err(Error::OutOfField { .. })
        ));
        assert!(matches!(
            f.sample(150.0, 12.0, 169.9, false),
            Err(Error::OutOfField { .. })
        ));
        assert!(matches!(
            f.sample(150.0, f64::NAN, 175.0, false),
            Err(Error::OutOfField { .. })
        ));
        // Edges are inside.
        for (lat, lon) in [(10.0, 170.0), (20.0, -170.0)] {
            assert!(matches!(
                f.sample(100.0, lat, lon, false),
                Err(Error::AllMissing { .. })
            ));
        }
    }

    #[test]
    fn periodic_grid_wraps_and_vectors_give_directions() {
        // Global 90° grid: 4 columns at 0, 90, 180, 270 E; 3 rows -45, 0, 45.
        let g = Grid::new(-45.0, 45.0, 3, 0.0, 90.0, 4).unwrap();
        assert!(g.is_periodic());
        let n = g.len();
        // Wind from the west (toward east) at column 3 (270 E), from the south at column 0.
        let mut u = vec![0.0f32; n];
        let mut v = vec![0.0f32; n];
        for j in 0..3 {
            u[j * 4 + 3] = 10.0;
            v[j * 4] = 10.0;
            u[j * 4 + 1] = 4.0;
            u[j * 4 + 2] = 4.0;
        }
        let hs = vec![2.0f32; n];
        let mut from = vec![350.0f32; n];
        for j in 0..3 {
            from[j * 4] = 10.0;
        }
        let f = WeatherField {
            wind: Some(Layer::wind(g, vec![0.0], &u, &v).unwrap()),
            waves: Some(Layer::waves(g, vec![0.0], &hs, &from, None).unwrap()),
            current: None,
        };
        // Midway between 270 E and 360 E = -45: wind components (5, 5), speed 10.
        let s = f.sample(1e9, 0.0, -45.0, false).unwrap();
        assert!((s.wind_east - 5.0).abs() < 1e-6 && (s.wind_north - 5.0).abs() < 1e-6);
        assert!((s.wind_speed - 10.0).abs() < 1e-6);
        // Blowing toward north-east = from south-west (225°).
        assert!((s.wind_from().to_degrees().rem_euclid(360.0) - 225.0).abs() < 1e-6);
        // 350° and 10° average to 0°, not 180°.
        assert!(s.wave_from().abs() < 1e-6, "{}", s.wave_from());
        assert!((s.hs - 2.0).abs() < 1e-6);
        let c = s.conditions();
        assert!((c.wind_speed - 10.0).abs() < 1e-6);
        // Steady layers hold at any time.
        assert!(f
            .check_covers(&Extent {
                lat: (0.0, 40.0),
                lon: None,
                time: None
            })
            .is_ok());
        assert!(f
            .check_covers(&Extent {
                lat: (0.0, 50.0),
                lon: None,
                time: None
            })
            .is_err());
    }

    #[test]
    fn coverage_check_with_antimeridian_boxes() {
        let g = grid_1deg();
        let n = g.len();
        let z = vec![0.0f32; 2 * n];
        let f = WeatherField {
            current: Some(Layer::current(g, vec![0.0, 3600.0], &z, &z).unwrap()),
            ..Default::default()
        };
        let ok = Extent {
            lat: (11.0, 19.0),
            lon: Some((175.0, -175.0)),
            time: Some((0.0, 3600.0)),
        };
        assert!(f.check_covers(&ok).is_ok());
        let late = Extent {
            time: Some((0.0, 3601.0)),
            ..ok
        };
        let e = f.check_covers(&late).unwrap_err().to_string();
        assert!(
            e.contains("time 1970-01-01T00:00Z..1970-01-01T01:00:01Z") && e.contains("covers"),
            "{e}"
        );
        let wide = Extent {
            lon: Some((165.0, -175.0)),
            ..ok
        };
        assert!(f.check_covers(&wide).is_err());
        let all = Extent { lon: None, ..ok };
        assert!(f.check_covers(&all).is_err());
        assert!(Grid::new(0.0, 1.0, 2, 0.0, 1.0, 361).is_err());
        assert!(Grid::new(80.0, 1.0, 12, 0.0, 1.0, 3).is_err());
        assert!(Layer::current(g, vec![0.0], &z, &z).is_err());
        assert!(Layer::current(g, vec![1.0, 0.0], &z, &z).is_err());
    }

    #[test]
    fn local_environment_adapter() {
        use shipdyn::environment::Environment;
        let g = grid_1deg();
        let times = vec![0.0, 10_800.0];
        let (u, v) = linear_current(&g, &times);
        let f = WeatherField {
            current: Some(Layer::current(g, times, &u, &v).unwrap()),
            ..Default::default()
        };
        let env = LocalWeather::new(&f, waterway::LatLon::new(15.0, 179.0), 0.0).unwrap();
        let c = env.at(3600.0, 0.0, 0.0);
        let s = f.sample(3600.0, 15.0, 179.0, true).unwrap();
        assert_eq!(c.current_east, s.current_east);
        assert_eq!(c.current_gradient, s.current_gradient);
        assert!(env.take_error().is_none());
        let _ = env.at(20_000.0, 0.0, 0.0);
        assert!(matches!(env.take_error(), Some(Error::OutOfField { .. })));
    }
}
