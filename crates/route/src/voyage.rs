//! The voyage: shipdyn's 3-DOF equations integrated over an ocean passage in latitude and
//! longitude, steered along a [`RoutePath`] by the track-keeping autopilot of seed eq. 17.
//!
//! **State** `(t, φ, λ, ψ, u, v, r, δ, n)`: position on WGS84, heading from local north,
//! water-relative surge/sway/yaw, actual rudder and propeller speed. The right-hand side is
//! [`shipdyn::dynamics::derivatives`] (it does not depend on position) with the weather of the
//! field at the stage's position and time; the velocity over ground moves the position at
//! `φ̇ = v_N / M(φ)`, `λ̇ = v_E / (N(φ) cos φ)` ([`waterway::ocean::latlon_rates`]). Classic
//! RK4 with a fixed step; the rudder moves toward its order at its rate limit in closed form at
//! each stage (the order is held over a step; the step is not split at the instant the rudder
//! reaches its order — a kink of the rudder history that costs the scheme its fourth order only
//! in the steps where it happens).
//!
//! **Autopilot** (seed 001 eq. 17): `δ_cmd = −c₀ Δy − c₁ Δψ − c₂ r`, with `Δy` the cross-track
//! distance (positive to starboard of the track), `Δψ` the heading minus the course of the
//! current leg, `r` the yaw rate; limited to ±`rudder_limit` (an autopilot's limit, tighter
//! than the steering gear's). The seed gives no gains; the defaults ([`Autopilot::default`])
//! are chosen so that the cross-track loop is slow against the yaw response: `c₁ = 1`
//! (1° of rudder per degree of heading error), `c₂ = 40 s`, `c₀ = 2.5·10⁻⁴ rad/m` (1.4° per
//! 100 m), which makes the cross-track time constant `c₁/(c₀ U)` ≈ 5 min at 25 kn.
//!
//! **Fuel** (seed eqs. 5–9): the fuel rate of [`shipdyn::propulsion::power`] (K_Q torque,
//! DHP = 2π n Q, BHP = DHP/η_t, rate = BHP × SFOC) integrated by the trapezoidal rule over the
//! steps. Propeller speed fixed (the seed's mode).

use crate::error::{Error, Result};
use crate::path::RoutePath;
use shipdyn::environment::Conditions;
use shipdyn::integrate::move_toward;
use shipdyn::units::{m_to_nm, s_to_h, wrap_pi};
use shipdyn::Ship;
use waterway::ocean::{radii, radii_from_sin, wrap_lon};
use waterway::LatLon;
use weather::{Cursor, Sample, WeatherField};

/// Gains and limit of the track-keeping autopilot (seed eq. 17).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autopilot {
    /// Cross-track gain c₀ \[rad of rudder per m\].
    pub c0: f64,
    /// Heading gain c₁ \[rad per rad\].
    pub c1: f64,
    /// Yaw-rate gain c₂ \[rad per rad/s = s\].
    pub c2: f64,
    /// Rudder order limit \[rad\].
    pub rudder_limit: f64,
}

impl Default for Autopilot {
    fn default() -> Self {
        Autopilot {
            c0: 2.5e-4,
            c1: 1.0,
            c2: 40.0,
            rudder_limit: 15f64.to_radians(),
        }
    }
}

impl Autopilot {
    /// The rudder order for cross-track `dy` \[m, + starboard\], heading error `dpsi` \[rad\]
    /// and yaw rate `r` \[rad/s\].
    #[inline]
    pub fn order(&self, dy: f64, dpsi: f64, r: f64) -> f64 {
        (-self.c0 * dy - self.c1 * dpsi - self.c2 * r).clamp(-self.rudder_limit, self.rudder_limit)
    }
}

/// Settings of one voyage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VoyageSettings {
    /// Departure \[s since 1970\] (the weather field's clock).
    pub departure: f64,
    /// Time step \[s\].
    pub dt: f64,
    /// Propeller speed \[rev/s\], held.
    pub n: f64,
    /// Autopilot.
    pub autopilot: Autopilot,
    /// Give up after this long \[s\].
    pub max_duration: f64,
    /// Record a track point every this many steps (0 = none).
    pub record_every: usize,
}

/// Outcome of a voyage (the default: nothing sailed yet).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VoyageResult {
    /// Fuel burnt \[kg\].
    pub fuel: f64,
    /// Distance sailed over ground \[m\].
    pub distance: f64,
    /// Time from departure to arrival \[s\].
    pub duration: f64,
    /// Time-mean brake power \[W\].
    pub mean_brake_power: f64,
    /// Largest significant wave height met \[m\].
    pub max_hs: f64,
    /// Largest |cross-track distance| \[m\].
    pub max_xte: f64,
    /// |Cross-track distance| at arrival \[m\].
    pub arrival_xte: f64,
    /// Steps taken.
    pub steps: usize,
    /// Recorded points (every `record_every` steps and at arrival).
    pub track: Vec<TrackPoint>,
}

/// One recorded instant of a voyage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    /// Time from departure \[s\].
    pub t: f64,
    /// Position (midship).
    pub pos: LatLon,
    /// Heading \[rad, clockwise from north\].
    pub psi: f64,
    /// Surge, sway velocity through the water \[m/s\].
    pub u: f64,
    /// Sway velocity \[m/s\].
    pub v: f64,
    /// Yaw rate \[rad/s\].
    pub r: f64,
    /// Rudder angle \[rad\].
    pub delta: f64,
    /// Propeller speed \[rev/s\].
    pub n: f64,
    /// Cross-track distance from the route \[m, + starboard\].
    pub xte: f64,
    /// Brake power \[W\].
    pub brake_power: f64,
    /// Fuel rate \[kg/s\].
    pub fuel_rate: f64,
    /// Fuel burnt since departure \[kg\].
    pub fuel: f64,
    /// The weather met (wind, waves, current).
    pub conditions: Conditions,
}

/// Position and motion state of the ship on the ocean.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OceanState {
    t: f64,
    lat: f64,
    lon: f64,
    psi: f64,
    u: f64,
    v: f64,
    r: f64,
    delta: f64,
}

#[derive(Debug, Clone, Copy, Default)]
struct Rates {
    lat: f64,
    lon: f64,
    psi: f64,
    u: f64,
    v: f64,
    r: f64,
    /// Speed over ground \[m/s\].
    sog: f64,
}

/// The weather at `t` \[s since 1970\] and (`lat` \[rad\], `lon` \[deg\]), whose latitude
/// has the sine and cosine `sin_cos_lat` (shared with the position rates).
#[inline]
fn sample(
    field: &mut Option<Cursor>,
    t: f64,
    lat: f64,
    lon: f64,
    sin_cos_lat: (f64, f64),
) -> Result<Sample> {
    match field {
        Some(f) => Ok(f.sample_with(t, lat.to_degrees(), wrap_lon(lon), true, || sin_cos_lat)?),
        None => Ok(Sample::default()),
    }
}

/// What one right-hand-side evaluation gives: the rates, the weather met and the
/// propeller's advance ratio (for the power of the state).
struct Stage {
    k: Rates,
    weather: Sample,
    j: f64,
}

#[inline]
#[allow(clippy::too_many_arguments)]
fn rates(
    ship: &Ship,
    field: &mut Option<Cursor>,
    t0: f64,
    s: &OceanState,
    k: &Rates,
    h: f64,
    delta: f64,
    n: f64,
) -> Result<Stage> {
    let lat = s.lat + h * k.lat;
    let lon = s.lon + h * k.lon;
    if !(lat.abs() < 1.5 && lon.is_finite()) {
        return Err(Error::NotArrived(format!(
            "the integration diverged at {:.2} h (time step too long?)",
            s_to_h(s.t + h)
        )));
    }
    let sin_cos_lat = lat.sin_cos();
    let weather = sample(field, t0 + s.t + h, lat, lon.to_degrees(), sin_cos_lat)?;
    // The directions as the field's vectors: no atan2 and no sin_cos for them per stage.
    let (cond, dirs) = weather.directed_conditions();
    let (d, prop) = shipdyn::dynamics::derivatives_and_propeller_directed(
        ship,
        &cond,
        dirs,
        s.psi + h * k.psi,
        shipdyn::BodyVelocity::new(s.u + h * k.u, s.v + h * k.v, s.r + h * k.r),
        &shipdyn::Actuators::new(delta, n),
    );
    // `waterway::ocean::latlon_rates` with the sine and cosine computed above.
    let (m, nr) = radii_from_sin(sin_cos_lat.0);
    let (dlat, dlon) = (d.x / m, d.y / (nr * sin_cos_lat.1));
    Ok(Stage {
        k: Rates {
            lat: dlat,
            lon: dlon,
            psi: d.psi,
            u: d.u,
            v: d.v,
            r: d.r,
            sog: (d.x * d.x + d.y * d.y).sqrt(),
        },
        weather,
        j: prop.j,
    })
}

/// Where the ship is relative to the current leg of the path.
struct Tracker {
    leg: usize,
}

impl Tracker {
    /// Cross-track (+ starboard) \[m\], leg course \[rad\], along-leg overshoot past the last
    /// point \[m\] (≥ 0 once arrived), advancing the leg as the ship passes its end.
    fn locate(&mut self, path: &RoutePath, lat_deg: f64, lon_deg: f64) -> (f64, f64, f64) {
        let pts = path.points();
        let phi = lat_deg.to_radians();
        let (m, n) = radii(phi);
        let east_scale = n * phi.cos();
        let local = |p: LatLon| {
            (
                (p.lat - lat_deg).to_radians() * m,
                waterway::ocean::lon_delta(lon_deg, p.lon).to_radians() * east_scale,
            )
        };
        loop {
            let (an, ae) = local(pts[self.leg]);
            let (bn, be) = local(pts[self.leg + 1]);
            let (en, ee) = (bn - an, be - ae);
            let len = (en * en + ee * ee).sqrt();
            // Ship at the origin: vector from A to the ship is −a.
            let along = (-an * en - ae * ee) / len;
            let xte = (an * ee - ae * en) / len;
            if along > len && self.leg + 2 < pts.len() {
                self.leg += 1;
                continue;
            }
            return (xte, ee.atan2(en), along - len);
        }
    }
}

fn track_point(
    s: &OceanState,
    n: f64,
    xte: f64,
    p: &shipdyn::propulsion::PowerPoint,
    fuel: f64,
    cond: &Conditions,
) -> TrackPoint {
    TrackPoint {
        t: s.t,
        pos: LatLon::new(s.lat.to_degrees(), wrap_lon(s.lon.to_degrees())),
        psi: s.psi,
        u: s.u,
        v: s.v,
        r: s.r,
        delta: s.delta,
        n,
        xte,
        brake_power: p.brake_power,
        fuel_rate: p.fuel_rate,
        fuel,
        conditions: *cond,
    }
}

/// Sails `path` from its start at the settings' propeller speed, starting on the first leg's
/// course at `initial_speed` \[m/s\], until the ship passes the end of the path.
pub fn simulate_voyage(
    ship: &Ship,
    field: Option<&WeatherField>,
    path: &RoutePath,
    initial_speed: f64,
    settings: &VoyageSettings,
) -> Result<VoyageResult> {
    let VoyageSettings {
        departure: t0,
        dt,
        n,
        autopilot,
        max_duration,
        record_every,
    } = *settings;
    if !(dt.is_finite() && dt > 0.0 && dt <= 600.0) {
        return Err(Error::invalid("dt_s", dt, "expected 0 < dt <= 600 s"));
    }
    if !(n.is_finite() && n > 0.0) {
        return Err(Error::invalid("propeller speed", n, "expected > 0 rev/s"));
    }
    if !(initial_speed.is_finite() && initial_speed > 0.0) {
        return Err(Error::invalid(
            "initial speed",
            initial_speed,
            "expected > 0 m/s",
        ));
    }
    let p0 = path.start();
    let mut tracker = Tracker { leg: 0 };
    let (_, course0, _) = tracker.locate(path, p0.lat, p0.lon);
    let mut s = OceanState {
        t: 0.0,
        lat: p0.lat.to_radians(),
        lon: p0.lon.to_radians(),
        psi: course0,
        u: initial_speed,
        v: 0.0,
        r: 0.0,
        delta: 0.0,
    };
    let rate = ship.particulars.rudder_rate;
    let zero = Rates::default();
    // The power of a state from the advance ratio its right-hand side found (the same
    // conditions, so the same bits as `shipdyn::propulsion::power` of that state).
    let power_at = |j: f64| -> Result<shipdyn::propulsion::PowerPoint> {
        shipdyn::propulsion::power_at_advance(ship, n, j).ok_or_else(|| {
            Error::invalid(
                "ship",
                &ship.name,
                "needs [engine] and a K_Q polynomial for fuel",
            )
        })
    };
    let mut out = VoyageResult::default();
    let mut field = field.map(Cursor::new);
    let field = &mut field;
    let Stage { k: k1, weather, j } = rates(ship, field, t0, &s, &zero, 0.0, s.delta, n)?;
    let mut k1 = k1;
    let mut p_prev = power_at(j)?;
    // The weather of the last step start, turned into conditions (angles) only when a track
    // point is recorded.
    let mut weather_prev = weather;
    out.max_hs = weather.hs;
    let mut energy = 0.0;
    let max_steps = (max_duration / dt).ceil() as usize;
    let mut prev_overshoot;
    let (xte, course, over) = tracker.locate(path, p0.lat, p0.lon);
    let mut xte = xte;
    let mut course = course;
    prev_overshoot = over;
    loop {
        if out.steps >= max_steps {
            return Err(Error::NotArrived(format!(
                "after {:.1} h, {:.1} nm short of the end",
                s_to_h(s.t),
                m_to_nm(-prev_overshoot)
            )));
        }
        if record_every > 0 && out.steps.is_multiple_of(record_every) {
            out.track.push(track_point(
                &s,
                n,
                xte,
                &p_prev,
                out.fuel,
                &weather_prev.conditions(),
            ));
        }
        let cmd = autopilot.order(xte, wrap_pi(s.psi - course), s.r);
        let d_half = move_toward(s.delta, cmd, rate * 0.5 * dt);
        let d_end = move_toward(s.delta, cmd, rate * dt);
        let k2 = rates(ship, field, t0, &s, &k1, 0.5 * dt, d_half, n)?.k;
        let k3 = rates(ship, field, t0, &s, &k2, 0.5 * dt, d_half, n)?.k;
        let k4 = rates(ship, field, t0, &s, &k3, dt, d_end, n)?.k;
        let w = dt / 6.0;
        let sog = w * (k1.sog + 2.0 * (k2.sog + k3.sog) + k4.sog);
        s = OceanState {
            t: s.t + dt,
            lat: s.lat + w * (k1.lat + 2.0 * (k2.lat + k3.lat) + k4.lat),
            lon: s.lon + w * (k1.lon + 2.0 * (k2.lon + k3.lon) + k4.lon),
            psi: s.psi + w * (k1.psi + 2.0 * (k2.psi + k3.psi) + k4.psi),
            u: s.u + w * (k1.u + 2.0 * (k2.u + k3.u) + k4.u),
            v: s.v + w * (k1.v + 2.0 * (k2.v + k3.v) + k4.v),
            r: s.r + w * (k1.r + 2.0 * (k2.r + k3.r) + k4.r),
            delta: d_end,
        };
        if !(s.u.is_finite() && s.lat.is_finite() && s.lon.is_finite()) {
            return Err(Error::NotArrived(format!(
                "the simulation diverged at {:.1} h",
                s_to_h(s.t)
            )));
        }
        // Keep longitude in (−π, π] as the ship crosses the antimeridian.
        if s.lon > std::f64::consts::PI {
            s.lon -= std::f64::consts::TAU;
        } else if s.lon <= -std::f64::consts::PI {
            s.lon += std::f64::consts::TAU;
        }
        out.steps += 1;
        let Stage { k, weather, j } = rates(ship, field, t0, &s, &zero, 0.0, s.delta, n)?;
        k1 = k;
        let p = power_at(j)?;
        if record_every > 0 {
            weather_prev = weather;
        }
        out.max_hs = out.max_hs.max(weather.hs);
        let (x, c, over) = tracker.locate(path, s.lat.to_degrees(), s.lon.to_degrees());
        (xte, course) = (x, c);
        out.max_xte = out.max_xte.max(xte.abs());
        if over >= 0.0 && tracker.leg + 2 == path.points().len() {
            // Arrived inside this step: interpolate to the instant of passing the end.
            let frac = if over - prev_overshoot > 0.0 {
                ((0.0 - prev_overshoot) / (over - prev_overshoot)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            let h = frac * dt;
            out.fuel += 0.5
                * h
                * (p_prev.fuel_rate + (p_prev.fuel_rate + frac * (p.fuel_rate - p_prev.fuel_rate)));
            energy += 0.5
                * h
                * (p_prev.brake_power
                    + (p_prev.brake_power + frac * (p.brake_power - p_prev.brake_power)));
            out.distance += frac * sog;
            out.duration = s.t - dt + h;
            out.arrival_xte = xte.abs();
            out.mean_brake_power = energy / out.duration;
            if record_every > 0 {
                out.track
                    .push(track_point(&s, n, xte, &p, out.fuel, &weather.conditions()));
            }
            return Ok(out);
        }
        out.fuel += 0.5 * dt * (p_prev.fuel_rate + p.fuel_rate);
        energy += 0.5 * dt * (p_prev.brake_power + p.brake_power);
        out.distance += sog;
        p_prev = p;
        prev_overshoot = over;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shipdyn::units::{h_to_s, kg_to_t, rpm_to_rps, rps_to_rpm, w_to_kw, M_PER_NM, S_PER_H};
    use waterway::ocean::METRES_PER_NM;

    const NOJIMA: LatLon = LatLon::new(34.80, 140.10);
    const SF: LatLon = LatLon::new(37.75, -122.6917);

    fn ship() -> Ship {
        Ship::load("container300", "full").unwrap()
    }

    fn settings(n: f64, dt: f64) -> VoyageSettings {
        VoyageSettings {
            departure: 0.0,
            dt,
            n,
            autopilot: Autopilot::default(),
            max_duration: h_to_s(400.0),
            record_every: 0,
        }
    }

    #[test]
    fn calm_great_circle_voyage() {
        let ship = ship();
        let u = 25.0 * M_PER_NM / S_PER_H;
        let n = shipdyn::propulsion::rps_for_speed(&ship, u, &Conditions::default(), 0.0).unwrap();
        let path = RoutePath::great_circle(NOJIMA, SF, 10.0 * METRES_PER_NM).unwrap();
        let r = simulate_voyage(&ship, None, &path, u, &settings(n, 10.0)).unwrap();
        let vincenty = waterway::ocean::Geodesic::new(NOJIMA, SF).unwrap().distance;
        // Sailed distance within 0.1 % of Vincenty; arrival within 1 nm of the end.
        assert!(
            (r.distance / vincenty - 1.0).abs() < 1e-3,
            "{} nm",
            r.distance / METRES_PER_NM
        );
        assert!(r.arrival_xte < METRES_PER_NM, "{} m", r.arrival_xte);
        assert!(r.max_xte < 100.0, "{} m", r.max_xte);
        // 4,480.6 nm at 25 kn = 179.2 h.
        let h = s_to_h(r.duration);
        assert!((h - 4480.6 / 25.0).abs() < 0.5, "{h} h");
        // Fuel = mean BHP × SFOC × time.
        let sfoc = ship.engine.as_ref().unwrap().sfoc;
        assert!((r.fuel - r.mean_brake_power * sfoc * r.duration).abs() < 1e-6 * r.fuel);
        eprintln!(
            "calm GC: n = {:.2} rpm, {:.1} nm, {:.2} h, fuel {:.1} t, mean BHP {:.0} kW, steps {}",
            rps_to_rpm(n),
            r.distance / METRES_PER_NM,
            h,
            kg_to_t(r.fuel),
            w_to_kw(r.mean_brake_power),
            r.steps
        );
    }

    fn uniform_current(east: f32, north: f32) -> WeatherField {
        let g = weather::Grid::new(20.0, 1.0, 41, 130.0, 1.0, 116).unwrap();
        let u = vec![east; g.len()];
        let v = vec![north; g.len()];
        WeatherField {
            current: Some(weather::Layer::current(g, vec![0.0], &u, &v).unwrap()),
            ..Default::default()
        }
    }

    /// A 300 nm leg east of Nojima-zaki (about 12 h).
    fn short_leg() -> RoutePath {
        let end = waterway::vincenty_direct(NOJIMA, 80f64.to_radians(), 300.0 * METRES_PER_NM);
        RoutePath::great_circle(NOJIMA, end, 10.0 * METRES_PER_NM).unwrap()
    }

    #[test]
    fn head_current_burns_more_and_cross_current_is_held() {
        let ship = ship();
        let u = 25.0 * M_PER_NM / S_PER_H;
        let n = rpm_to_rps(102.5);
        let path = short_leg();
        let calm = simulate_voyage(&ship, None, &path, u, &settings(n, 10.0)).unwrap();
        // 0.5 m/s setting west-south-west against an east-north-east course.
        let toward = 260f64.to_radians();
        let head = uniform_current((0.5 * toward.sin()) as f32, (0.5 * toward.cos()) as f32);
        let r = simulate_voyage(&ship, Some(&head), &path, u, &settings(n, 10.0)).unwrap();
        assert!(r.fuel > calm.fuel * 1.03, "{} vs {}", r.fuel, calm.fuel);
        // Same rpm, same water speed: the time grows by U/(U − c).
        let ratio = r.duration / calm.duration;
        let want = u / (u - 0.5);
        assert!((ratio - want).abs() < 0.005, "{ratio} vs {want}");
        // A 1 m/s cross current from the south: the autopilot holds the track (steady offset
        // from the proportional law, well under a mile).
        let cross = uniform_current(0.0, 1.0);
        let c = simulate_voyage(&ship, Some(&cross), &path, u, &settings(n, 10.0)).unwrap();
        assert!(
            c.max_xte < 0.5 * METRES_PER_NM && c.arrival_xte < 0.5 * METRES_PER_NM,
            "{} {}",
            c.max_xte,
            c.arrival_xte
        );
        assert!(c.distance > calm.distance * 0.999);
    }

    #[test]
    fn time_step_converges() {
        // dt is chosen by this test: fuel at dt 20 s (the scenario default) within 0.5 % of
        // dt 1 s — in fact within 1e-4 here, and 1.4e-6 on the eight transpacific cases
        // (examples/dt_accuracy.rs) — in a current with a gradient, so that the track-keeping
        // works. From 24 s the autopilot loop, sampled once a step, diverges: an error, not
        // a result.
        let ship = ship();
        let u = 25.0 * M_PER_NM / S_PER_H;
        let n = rpm_to_rps(102.5);
        let path = short_leg();
        let spec = weather::synth::SynthSpec {
            end: weather::time::parse_iso("2008-12-02T00:00Z", "t").unwrap(),
            ..weather::synth::SynthSpec::december_2008()
        };
        let field = spec.build().unwrap();
        let mut st = settings(n, 1.0);
        st.departure = spec.start + h_to_s(1.0);
        let fine = simulate_voyage(&ship, Some(&field), &path, u, &st).unwrap();
        for dt in [10.0, 20.0] {
            st.dt = dt;
            let r = simulate_voyage(&ship, Some(&field), &path, u, &st).unwrap();
            let rel = (r.fuel / fine.fuel - 1.0).abs();
            assert!(rel < 1e-4, "dt {dt}: {rel}");
            eprintln!(
                "dt {dt} s: fuel {:.3} t vs {:.3} t at 1 s ({:.2e})",
                kg_to_t(r.fuel),
                kg_to_t(fine.fuel),
                rel
            );
        }
        st.dt = 25.0;
        assert!(matches!(
            simulate_voyage(&ship, Some(&field), &path, u, &st),
            Err(Error::NotArrived(_) | Error::Weather(_))
        ));
    }

    #[test]
    fn leaving_the_weather_is_an_error_naming_the_extent() {
        let ship = ship();
        let g = weather::Grid::new(30.0, 1.0, 11, 135.0, 1.0, 10).unwrap();
        let z = vec![0.0f32; g.len()];
        let f = WeatherField {
            current: Some(weather::Layer::current(g, vec![0.0], &z, &z).unwrap()),
            ..Default::default()
        };
        let e =
            simulate_voyage(&ship, Some(&f), &short_leg(), 12.0, &settings(1.7, 10.0)).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("current weather needed at") && msg.contains("lon 135.000..144.000"),
            "{msg}"
        );
        assert!(simulate_voyage(&ship, None, &short_leg(), 12.0, &settings(1.7, 0.0)).is_err());
    }
}
