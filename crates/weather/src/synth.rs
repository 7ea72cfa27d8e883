//! Synthetic North Pacific weather for the routing demo and tests (no downloads).
//!
//! Three ingredients, each an analytic function sampled on a grid:
//!
//! 1. **Westerlies**: a zonal jet of 9 m/s at 42 N, u = 9 exp(−((φ−42)/10)²) − 4
//!    exp(−((φ−20)/6)²) (trade easterlies to the south), with a weak stationary wave
//!    v = 1.5 sin(2π(λ−130°)/60°) exp(−((φ−42)/10)²) \[m/s\].
//! 2. **Travelling lows**: one low every `low_every_h` hours forms at `genesis` (off Japan) and
//!    moves east-north-east at (`speed_east`, `speed_north`) for `life_h` hours. Its winds are
//!    cyclonic (anticlockwise in the northern hemisphere) with tangential speed
//!    V(r) = V_max a(t) (r/R) exp((1 − (r/R)²)/2) (maximum V_max at the radius R), turned 20°
//!    toward the centre (surface inflow) and with half the translation velocity added near the
//!    centre (exp(−(r/2R)²)); the intensity a(t) rises over the first 24 h and decays over the
//!    last 48 h (smoothstep).
//! 3. **A Kuroshio-like jet**: a steady current along a fixed axis from south of Kyushu past
//!    Nojima-zaki and out along ~36 N (the Kuroshio Extension), u = U(λ) exp(−(d/σ)²) along the
//!    axis, d the distance from it, σ = 50 km, U = 0.3 + 1.5 exp(−max(0, λ−141°)/12°) m/s.
//!
//! **Sea state rule** (documented assumption, not a wave model): the wind sea is the lesser of
//! the fully developed (Pierson–Moskowitz; g H_s/U₁₀² = 0.2433, SPM/CEM) and the fetch-limited
//! (JONSWAP, g H_s/U₁₀² = 1.6·10⁻³ (g F/U₁₀²)^½ with a fetch F = 500 km) heights:
//! H_w = min(0.0248 U², 0.361 U) (U = local 10 m wind speed, m/s); a background swell of
//! `swell_hs` from `swell_from_deg` adds in energy, H_s = (H_w² + H_swell²)^½; the mean
//! from-direction is the energy-weighted mean of the wind-sea (= wind from-direction) and swell
//! directions.

use crate::error::Result;
use crate::field::{Grid, Layer, WeatherField};
use crate::time::parse_iso;
use shipdyn::units::h_to_s;

/// Earth radius for the synthetic geometry (a definition of the pattern, not geodesy) \[m\].
const R_EARTH: f64 = 6_371_000.0;
const G: f64 = 9.80665;

/// Parameters of the synthetic field.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthSpec {
    /// First instant \[s since 1970\].
    pub start: f64,
    /// Last instant \[s since 1970\].
    pub end: f64,
    /// Time step \[s\].
    pub step: f64,
    /// South, north \[deg\].
    pub lat: (f64, f64),
    /// West, east (eastward, may exceed 180) \[deg\].
    pub lon: (f64, f64),
    /// Wind/wave grid spacing \[deg\].
    pub spacing: f64,
    /// Current grid spacing \[deg\].
    pub current_spacing: f64,
    /// First low forms at this instant \[s since 1970\].
    pub first_low: f64,
    /// Interval between lows \[h\].
    pub low_every_h: f64,
    /// Genesis position (lat, lon) \[deg\].
    pub genesis: (f64, f64),
    /// Translation east, north \[m/s\].
    pub speed_east: f64,
    /// Translation north \[m/s\].
    pub speed_north: f64,
    /// Peak tangential wind \[m/s\].
    pub vmax: f64,
    /// Radius of maximum wind \[m\].
    pub radius: f64,
    /// Life of a low \[h\].
    pub life_h: f64,
    /// Background swell height \[m\].
    pub swell_hs: f64,
    /// Background swell from-direction \[deg\].
    pub swell_from_deg: f64,
    /// Whether to include the current.
    pub current: bool,
}

impl SynthSpec {
    /// 3-hourly from 2008-12-01 00Z to 2009-01-04 00Z (so voyages leaving on 25 December
    /// arrive with the margin of the coverage check, the fixed Uraga Suido leg included), 20–60 N, 130 E – 115 W, winds and waves on 1°, the current on 0.25°; a low
    /// every 84 h from 1 December 00Z, forming at 34 N 142 E, moving at 11 m/s east and
    /// 1.5 m/s north, 24 m/s peak wind at 500 km, lasting 8 days; 1.5 m swell from the west.
    pub fn december_2008() -> SynthSpec {
        let start = parse_iso("2008-12-01T00:00Z", "start").unwrap_or(0.0);
        SynthSpec {
            start,
            end: parse_iso("2009-01-04T00:00Z", "end").unwrap_or(0.0),
            step: h_to_s(3.0),
            lat: (20.0, 60.0),
            lon: (130.0, 245.0),
            spacing: 1.0,
            current_spacing: 0.25,
            first_low: start,
            low_every_h: 84.0,
            genesis: (34.0, 142.0),
            speed_east: 11.0,
            speed_north: 1.5,
            vmax: 24.0,
            radius: 500_000.0,
            life_h: 192.0,
            swell_hs: 1.5,
            swell_from_deg: 270.0,
            current: true,
        }
    }

    /// Centre (lat, lon) and intensity in (0, 1] of each low alive at `t`.
    pub fn lows_at(&self, t: f64) -> Vec<(f64, f64, f64)> {
        let mut out = Vec::new();
        let every = h_to_s(self.low_every_h);
        let life = h_to_s(self.life_h);
        if every <= 0.0 {
            return out;
        }
        let mut tg = self.first_low;
        // Lows that formed up to one life before t.
        while tg + life < t {
            tg += every;
        }
        while tg <= t {
            let age = t - tg;
            let a = smoothstep(age / h_to_s(24.0)) * smoothstep((life - age) / h_to_s(48.0));
            if a > 0.0 {
                let lat = self.genesis.0 + (self.speed_north * age / R_EARTH).to_degrees();
                let mid = 0.5 * (self.genesis.0 + lat);
                let lon = self.genesis.1
                    + (self.speed_east * age / (R_EARTH * mid.to_radians().cos())).to_degrees();
                out.push((lat, lon, a));
            }
            tg += every;
        }
        out
    }

    /// 10 m wind (east, north) \[m/s\] at `t`, `lat`, `lon`.
    pub fn wind(&self, t: f64, lat: f64, lon: f64) -> (f64, f64) {
        let jet = (-((lat - 42.0) / 10.0).powi(2)).exp();
        let mut u = 9.0 * jet - 4.0 * (-((lat - 20.0) / 6.0).powi(2)).exp();
        let mut v = 1.5 * (std::f64::consts::TAU * (lon - 130.0) / 60.0).sin() * jet;
        let (sb, cb) = 20f64.to_radians().sin_cos();
        for (clat, clon, a) in self.lows_at(t) {
            let dx = waterway::ocean::lon_delta(clon, lon).to_radians()
                * R_EARTH
                * clat.to_radians().cos();
            let dy = (lat - clat).to_radians() * R_EARTH;
            let r = dx.hypot(dy);
            if r < 1.0 {
                continue;
            }
            let q = r / self.radius;
            let vt = self.vmax * a * q * (0.5 * (1.0 - q * q)).exp();
            // Anticlockwise tangent (east, north) = (−dy, dx)/r; inward radial = −(dx, dy)/r.
            let (tx, ty) = (-dy / r, dx / r);
            let (rx, ry) = (-dx / r, -dy / r);
            let trans = 0.5 * a * (-(0.5 * q).powi(2)).exp();
            u += vt * (cb * tx + sb * rx) + trans * self.speed_east;
            v += vt * (cb * ty + sb * ry) + trans * self.speed_north;
        }
        (u, v)
    }

    /// Sea state (Hs \[m\], from-direction \[deg\]) for a 10 m wind (east, north) by the rule in
    /// the module documentation.
    pub fn sea_state(&self, u: f64, v: f64) -> (f64, f64) {
        let speed = u.hypot(v);
        let hw = (0.2433 / G * speed * speed).min(1.6e-3 * (500_000.0 / G).sqrt() * speed);
        let hs = hw.hypot(self.swell_hs);
        // Energy-weighted from-direction vectors (sin, cos): the wind blows from −(u, v).
        let (mut s, mut c) = (0.0, 0.0);
        if speed > 0.0 {
            s += hw * hw * (-u / speed);
            c += hw * hw * (-v / speed);
        }
        let (ss, cs) = self.swell_from_deg.to_radians().sin_cos();
        s += self.swell_hs * self.swell_hs * ss;
        c += self.swell_hs * self.swell_hs * cs;
        (hs, s.atan2(c).to_degrees().rem_euclid(360.0))
    }

    /// Steady current (east, north) \[m/s\] of the Kuroshio-like jet.
    pub fn current(&self, lat: f64, lon: f64) -> (f64, f64) {
        // Axis (lat, lon) from south of Kyushu along Honshu, past Nojima-zaki, then east.
        const AXIS: [(f64, f64); 10] = [
            (29.5, 130.5),
            (32.3, 134.5),
            (33.6, 138.5),
            (34.7, 141.0),
            (35.5, 144.0),
            (36.0, 150.0),
            (36.4, 156.0),
            (36.8, 162.0),
            (37.2, 170.0),
            (37.5, 180.0),
        ];
        let sigma = 50_000.0;
        let coslat = lat.to_radians().cos();
        let to_xy = |p: (f64, f64)| {
            (
                waterway::ocean::lon_delta(lon, p.1).to_radians() * R_EARTH * coslat,
                (p.0 - lat).to_radians() * R_EARTH,
            )
        };
        let mut best = (f64::INFINITY, 0.0, 0.0, 0.0);
        for w in AXIS.windows(2) {
            let (ax, ay) = to_xy(w[0]);
            let (bx, by) = to_xy(w[1]);
            let (ex, ey) = (bx - ax, by - ay);
            let len2 = ex * ex + ey * ey;
            let f = ((-ax * ex - ay * ey) / len2).clamp(0.0, 1.0);
            let (px, py) = (ax + f * ex, ay + f * ey);
            let d = px.hypot(py);
            if d < best.0 {
                let len = len2.sqrt();
                let plon = w[0].1 + f * (w[1].1 - w[0].1);
                best = (d, ex / len, ey / len, plon);
            }
        }
        let (d, tx, ty, plon) = best;
        let speed =
            (0.3 + 1.5 * (-(plon - 141.0).max(0.0) / 12.0).exp()) * (-(d / sigma).powi(2)).exp();
        (speed * tx, speed * ty)
    }

    /// Samples the field.
    pub fn build(&self) -> Result<WeatherField> {
        let nlat = ((self.lat.1 - self.lat.0) / self.spacing).round() as usize + 1;
        let nlon = ((self.lon.1 - self.lon.0) / self.spacing).round() as usize + 1;
        let grid = Grid::new(
            self.lat.0,
            self.spacing,
            nlat,
            self.lon.0,
            self.spacing,
            nlon,
        )?;
        let nt = ((self.end - self.start) / self.step).round() as usize + 1;
        let times: Vec<f64> = (0..nt).map(|k| self.start + k as f64 * self.step).collect();
        let n = grid.len() * nt;
        let (mut u, mut v, mut hs, mut dir) = (
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
        );
        for &t in &times {
            for j in 0..nlat {
                for i in 0..nlon {
                    let (a, b) = self.wind(t, grid.lat(j), grid.lon(i));
                    let (h, d) = self.sea_state(a, b);
                    u.push(a as f32);
                    v.push(b as f32);
                    hs.push(h as f32);
                    dir.push(d as f32);
                }
            }
        }
        let mut field = WeatherField {
            wind: Some(Layer::wind(grid, times.clone(), &u, &v)?),
            waves: Some(Layer::waves(grid, times, &hs, &dir, None)?),
            current: None,
        };
        if self.current {
            let s = self.current_spacing;
            let nlat = ((self.lat.1 - self.lat.0) / s).round() as usize + 1;
            let nlon = ((self.lon.1 - self.lon.0) / s).round() as usize + 1;
            let cg = Grid::new(self.lat.0, s, nlat, self.lon.0, s, nlon)?;
            let (mut cu, mut cv) = (Vec::with_capacity(cg.len()), Vec::with_capacity(cg.len()));
            for j in 0..nlat {
                for i in 0..nlon {
                    let (a, b) = self.current(cg.lat(j), cg.lon(i));
                    cu.push(a as f32);
                    cv.push(b as f32);
                }
            }
            field.current = Some(Layer::current(cg, vec![self.start], &cu, &cv)?);
        }
        Ok(field)
    }
}

fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short() -> SynthSpec {
        let mut s = SynthSpec::december_2008();
        s.end = s.start + 2.0 * 86_400.0;
        s
    }

    #[test]
    fn westerlies_and_trades() {
        let s = SynthSpec {
            low_every_h: 0.0,
            ..short()
        };
        let (u, v) = s.wind(s.start, 42.0, 130.0);
        assert!((u - 9.0 + 4.0 * (-(22.0f64 / 6.0).powi(2)).exp()).abs() < 1e-9 && v.abs() < 1e-9);
        assert!(s.wind(s.start, 20.0, 200.0).0 < -3.0);
    }

    #[test]
    fn low_is_cyclonic_with_its_maximum_at_the_radius() {
        let mut s = short();
        s.first_low = s.start - h_to_s(48.0);
        let t = s.start;
        let lows = s.lows_at(t);
        assert_eq!(lows.len(), 1);
        let (clat, clon, a) = lows[0];
        assert!((a - 1.0).abs() < 1e-12);
        // 48 h at 1.5 m/s north = 259 km = 2.33°.
        assert!((clat - 34.0 - 2.3311).abs() < 1e-3, "{clat}");
        // Winds of the low alone (background subtracted).
        let bg = SynthSpec {
            low_every_h: 0.0,
            ..s.clone()
        };
        let own = |lat: f64, lon: f64| {
            let (u, v) = s.wind(t, lat, lon);
            let (ub, vb) = bg.wind(t, lat, lon);
            (u - ub, v - vb)
        };
        // East of the centre at r = R: toward north (anticlockwise), turned 20° inward (west).
        let dlon = (s.radius / (R_EARTH * clat.to_radians().cos())).to_degrees();
        let (u, v) = own(clat, clon + dlon);
        let trans = 0.5 * (-(0.25f64)).exp();
        let speed = (u - trans * s.speed_east).hypot(v - trans * s.speed_north);
        assert!((speed - s.vmax).abs() < 1e-6, "{speed}");
        let dir = (u - trans * s.speed_east)
            .atan2(v - trans * s.speed_north)
            .to_degrees();
        assert!((dir + 20.0).abs() < 1e-6, "{dir}");
        // Weaker inside and outside the radius.
        let inner = own(clat, clon + 0.5 * dlon);
        let outer = own(clat, clon + 2.0 * dlon);
        assert!(inner.0.hypot(inner.1) < speed && outer.0.hypot(outer.1) < speed);
    }

    #[test]
    fn sea_state_rule() {
        let s = short();
        // 10 m/s: fully developed 0.0248·100 = 2.48 m (< fetch-limited 3.61 m).
        let (hs, _) = s.sea_state(10.0, 0.0);
        let hw: f64 = 0.2433 / G * 100.0;
        assert!((hs - hw.hypot(1.5)).abs() < 1e-12);
        // 25 m/s: fetch-limited 0.361·25 = 9.0 m.
        let (hs, dir) = s.sea_state(0.0, -25.0);
        let hw = 1.6e-3 * (500_000.0 / G).sqrt() * 25.0;
        assert!((hs - hw.hypot(1.5)).abs() < 1e-12 && (hw - 9.03).abs() < 0.01);
        // Wind toward south = from north; swell from west: mean leans north.
        assert!(dir > 270.0 && dir < 360.0 && (360.0 - dir) < 5.0, "{dir}");
        // Calm: the swell alone.
        let (hs, dir) = s.sea_state(0.0, 0.0);
        assert!(hs == 1.5 && (dir - 270.0).abs() < 1e-9, "{dir}");
    }

    #[test]
    fn kuroshio_core_off_nojima_and_weak_far_east() {
        let s = short();
        let (u, v) = s.current(34.7, 141.0);
        assert!((u.hypot(v) - 1.8).abs() < 1e-6, "{}", u.hypot(v));
        assert!(u > 0.0 && v > 0.0);
        let (u, v) = s.current(33.0, 150.0);
        assert!(u.hypot(v) < 0.01, "{}", u.hypot(v));
        let (u, _) = s.current(37.5, 180.0);
        assert!(u > 0.3 && u < 0.4, "{u}");
    }

    #[test]
    fn built_field_matches_the_formulas_and_round_trips_netcdf() {
        let s = short();
        let f = s.build().unwrap();
        let w = f.wind.as_ref().unwrap();
        assert_eq!(w.times().len(), 17);
        assert_eq!((w.grid().nlat(), w.grid().nlon()), (41, 116));
        let t = s.start + h_to_s(3.0);
        let sm = f.sample(t, 40.0, -170.0, true).unwrap();
        let (u, v) = s.wind(t, 40.0, 190.0);
        assert!((sm.wind_east - u).abs() < 1e-5 && (sm.wind_north - v).abs() < 1e-5);
        let (hs, _) = s.sea_state(u, v);
        assert!((sm.hs - hs).abs() < 1e-5);
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("synth.nc");
        crate::netcdf::write_netcdf(&p, &f, crate::netcdf::Format::Classic, "synthetic").unwrap();
        let g = crate::netcdf::read_netcdf(&p).unwrap();
        assert_eq!(g.wind.as_ref().unwrap().data(), w.data());
        assert_eq!(
            g.current.as_ref().unwrap().data(),
            f.current.as_ref().unwrap().data()
        );
        let sg = g.sample(t, 40.0, -170.0, true).unwrap();
        assert!((sg.hs - sm.hs).abs() < 1e-5 && (sg.wave_from() - sm.wave_from()).abs() < 1e-5);
        // Bit-identical when built twice.
        assert_eq!(s.build().unwrap(), f);
    }
}
