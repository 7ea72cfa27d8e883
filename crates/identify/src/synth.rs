//! Synthetic sea trials: a known ship driven through a programme of manoeuvres, recorded with
//! sensor noise of stated σ from a stated seed, so identification can be checked against truth.
//!
//! Each manoeuvre starts with a straight approach at the ship's approach speed with the
//! propeller at its self-propulsion speed (constant throughout), then the rudder is ordered
//! (turn: to δ and held; zigzag δ/ψ: reversed whenever the heading change passes ±ψ on the side
//! being turned to). The truth is shipdyn's RK4 with the rate-limited rudder at the sample step;
//! the record holds the true actual rudder angle and rpm (inputs, noise-free), the GNSS antenna
//! position (midship + the lever arm x_G + offset, rotated by the heading) with Gaussian noise
//! σ_pos per axis, the heading with noise σ_ψ, and the speed log and yaw rate with their σ.
//! Noise comes from [`optim::rng::Rng::for_task`]`(seed, manoeuvre index)`, so every manoeuvre's
//! noise is fixed by the seed alone.

use optim::rng::Rng;
use shipdyn::manoeuvre::approach_state;
use shipdyn::simulation::simulate;
use shipdyn::{Orders, Ship, ShipState};

use crate::error::{Error, Result};
use crate::trial::{Kind, Sensors, Trial};

/// One manoeuvre of a trials programme.
#[derive(Debug, Clone, PartialEq)]
pub struct Manoeuvre {
    /// Name (the CSV file stem).
    pub name: String,
    /// Turn or zigzag (not `Other`).
    pub kind: Kind,
    /// Straight approach recorded before execute \[s\].
    pub approach: f64,
    /// Record length after execute \[s\].
    pub duration: f64,
}

impl Manoeuvre {
    /// Turning circle at `rudder_deg` (negative = port).
    pub fn turn(name: &str, rudder_deg: f64, approach: f64, duration: f64) -> Self {
        Manoeuvre {
            name: name.into(),
            kind: Kind::Turn {
                rudder: rudder_deg.to_radians(),
            },
            approach,
            duration,
        }
    }

    /// Zigzag `rudder_deg`/`check_deg`, first to starboard or port.
    pub fn zigzag(
        name: &str,
        rudder_deg: f64,
        check_deg: f64,
        first_starboard: bool,
        approach: f64,
        duration: f64,
    ) -> Self {
        Manoeuvre {
            name: name.into(),
            kind: Kind::Zigzag {
                rudder: rudder_deg.to_radians(),
                check: check_deg.to_radians(),
                first_starboard,
            },
            approach,
            duration,
        }
    }
}

/// The standard programme of the issue: 35° turns both sides, 10/10 and 20/20 zigzags (first to
/// starboard), each recorded for `duration` \[s\] after a 30 s approach.
pub fn standard_programme(duration: f64) -> Vec<Manoeuvre> {
    vec![
        Manoeuvre::turn("turn35_stbd", 35.0, 30.0, duration),
        Manoeuvre::turn("turn35_port", -35.0, 30.0, duration),
        Manoeuvre::zigzag("zigzag10", 10.0, 10.0, true, 30.0, duration),
        Manoeuvre::zigzag("zigzag20", 20.0, 20.0, true, 30.0, duration),
    ]
}

/// Most samples (CSV rows) one [`generate`] records over all its trials: 2 million rows are
/// about 180 MB of CSV, and held in memory while they are generated. Within each flag's
/// range, a 10 h record at 0.01 s used to give 3.6 million rows per trial.
pub const MAX_SAMPLES: f64 = 2e6;

/// Samples [`generate`] records for `programme` at `sample_dt` \[s\]: each manoeuvre's approach
/// and record, one sample per step and one at the start (an upper bound: the run may end a
/// sample short where the last step does not fit).
pub fn sample_count(programme: &[Manoeuvre], sample_dt: f64) -> f64 {
    programme
        .iter()
        .map(|m| ((m.approach + m.duration) / sample_dt).ceil() + 1.0)
        .sum()
}

/// The check of [`MAX_SAMPLES`]: `Err` with the count and the smallest sample interval that
/// would fit, for the caller to name its own setting.
pub fn check_samples(programme: &[Manoeuvre], sample_dt: f64) -> std::result::Result<(), String> {
    let rows = sample_count(programme, sample_dt);
    if rows <= MAX_SAMPLES {
        return Ok(());
    }
    let span: f64 = programme.iter().map(|m| m.approach + m.duration).sum();
    // The smallest step whose count fits, with one extra sample per trial for the ends.
    let fits = span / (MAX_SAMPLES - 2.0 * programme.len() as f64);
    Err(format!(
        "the programme would record {} samples ({} trials, {} s in all, every {} s); expected \
         at most {} (a sample interval >= {} s, or a shorter record)",
        shipdyn::error::short_number(rows),
        programme.len(),
        shipdyn::error::short_number(span),
        shipdyn::error::short_number(sample_dt),
        shipdyn::error::short_number(MAX_SAMPLES),
        shipdyn::error::short_number((fits * 1e4).ceil() / 1e4)
    ))
}

/// Simulates `ship` through `programme` and records each manoeuvre every `sample_dt` \[s\]
/// with the noise of `sensors` (see the module documentation). Deterministic in `seed`.
pub fn generate(
    ship: &Ship,
    programme: &[Manoeuvre],
    sensors: &Sensors,
    sample_dt: f64,
    seed: u64,
) -> Result<Vec<Trial>> {
    sensors.validate()?;
    if !(sample_dt.is_finite() && sample_dt > 0.0) {
        return Err(Error::setting(
            "sample_dt_s",
            sample_dt,
            "expected a step > 0",
        ));
    }
    check_samples(programme, sample_dt)
        .map_err(|reason| Error::setting("sample_dt_s", sample_dt, reason))?;
    let mut out = Vec::with_capacity(programme.len());
    for (k, m) in programme.iter().enumerate() {
        if !(m.approach >= 0.0 && m.duration > 0.0 && (m.approach + m.duration).is_finite()) {
            return Err(Error::setting(
                &format!("{}.duration_s", m.name),
                m.duration,
                "expected approach >= 0 and duration > 0",
            ));
        }
        let init: ShipState = approach_state(ship, ship.particulars.approach_speed)?;
        let n = init.n;
        let execute = m.approach;
        let kind = m.kind;
        // Zigzag state: side being turned to (+1 starboard).
        let mut side = 0.0;
        let mut controller = |s: &ShipState| -> Orders {
            if s.t < execute - 1e-9 {
                return Orders { rudder: 0.0, n };
            }
            let rudder = match kind {
                Kind::Turn { rudder } => rudder,
                Kind::Zigzag {
                    rudder,
                    check,
                    first_starboard,
                } => {
                    if side == 0.0 {
                        side = if first_starboard { 1.0 } else { -1.0 };
                    }
                    if side * (s.psi - init.psi) >= check {
                        side = -side;
                    }
                    side * rudder
                }
                Kind::Other => 0.0,
            };
            Orders { rudder, n }
        };
        let traj = simulate(
            ship,
            &shipdyn::environment::Calm,
            init,
            &mut controller,
            sample_dt,
            m.approach + m.duration,
        )?;
        let mut rng = Rng::for_task(seed, k as u64);
        let lever = ship.particulars.xg + sensors.antenna_forward;
        let sidew = sensors.antenna_starboard;
        let len = traj.len();
        let mut tr = Trial {
            name: m.name.clone(),
            origin: format!("<synthetic {}>", m.name),
            kind: m.kind,
            t: traj.t.clone(),
            x: vec![0.0; len],
            y: vec![0.0; len],
            psi: vec![0.0; len],
            rudder: traj.rudder.clone(),
            n: traj.n.clone(),
            speed: Some(vec![0.0; len]),
            r: Some(vec![0.0; len]),
        };
        for i in 0..len {
            let (sn, cs) = traj.psi[i].sin_cos();
            tr.x[i] = traj.x[i] + cs * lever - sn * sidew + sensors.position_sigma * rng.normal();
            tr.y[i] = traj.y[i] + sn * lever + cs * sidew + sensors.position_sigma * rng.normal();
            tr.psi[i] = traj.psi[i] + sensors.heading_sigma * rng.normal();
            let sp = (traj.u[i] * traj.u[i] + traj.v[i] * traj.v[i]).sqrt();
            if let Some(v) = tr.speed.as_mut() {
                v[i] = sp + sensors.speed_sigma * rng.normal();
            }
            if let Some(v) = tr.r.as_mut() {
                v[i] = traj.r[i] + sensors.yaw_rate_sigma * rng.normal();
            }
        }
        out.push(tr);
    }
    Ok(out)
}

/// Writes each trial as `<dir>/<name>.csv` (atomically: a temporary file renamed into place).
pub fn write_trials(trials: &[Trial], dir: &std::path::Path) -> Result<Vec<std::path::PathBuf>> {
    let io = |p: &std::path::Path, e: std::io::Error| Error::Io {
        file: p.display().to_string(),
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let mut paths = Vec::new();
    for t in trials {
        let p = dir.join(format!("{}.csv", t.name));
        recording::atomic::write_atomic(&p, t.to_csv().as_bytes()).map_err(|e| Error::Io {
            file: p.display().to_string(),
            message: format!("{e:#}"),
        })?;
        paths.push(p);
    }
    Ok(paths)
}

/// A programme from its one-line form (the `shiproute trials --programme` flag): manoeuvres
/// separated by commas, `turn:R` (rudder R deg, negative = port) or `zigzag:R/C` (rudder R,
/// check angle C deg, first to starboard; `zigzag:R/C:port` first to port), each recorded for
/// `duration` s after an `approach` s straight approach. Names: `turn35_stbd`, `turn35_port`,
/// `zigzag20` (`zigzag20_10` where C ≠ R), `_port` appended for a zigzag first to port.
/// The error says which item is wrong and why.
pub fn parse_programme(
    spec: &str,
    approach: f64,
    duration: f64,
) -> std::result::Result<Vec<Manoeuvre>, String> {
    let num = |item: &str, s: &str, what: &str| -> std::result::Result<f64, String> {
        match s.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v.abs() >= 1.0 && v.abs() <= 45.0 => Ok(v),
            _ => Err(format!(
                "'{item}': {what} = '{s}': expected a number of degrees with 1 <= |{what}| <= 45"
            )),
        }
    };
    let fmt = |v: f64| {
        let s = format!("{}", v.abs());
        s.replace('.', "p")
    };
    let mut out: Vec<Manoeuvre> = Vec::new();
    for item in spec.split(',').map(str::trim) {
        if item.is_empty() {
            return Err("an empty item (expected turn:R or zigzag:R/C, comma separated)".into());
        }
        let mut parts = item.split(':');
        let kind = parts.next().unwrap_or("").trim();
        let args = parts.next().unwrap_or("");
        let side = parts.next().map(str::trim);
        if parts.next().is_some() {
            return Err(format!("'{item}': too many ':' parts"));
        }
        let m = match kind {
            "turn" => {
                if side.is_some() {
                    return Err(format!(
                        "'{item}': a turn takes no side (a negative rudder angle turns to port)"
                    ));
                }
                let r = num(item, args, "rudder")?;
                let name = format!("turn{}_{}", fmt(r), if r > 0.0 { "stbd" } else { "port" });
                Manoeuvre::turn(&name, r, approach, duration)
            }
            "zigzag" => {
                let (r, c) = match args.split_once('/') {
                    Some((r, c)) => (num(item, r, "rudder")?, num(item, c, "check")?),
                    None => {
                        let r = num(item, args, "rudder")?;
                        (r, r)
                    }
                };
                let first_starboard = match side {
                    None | Some("stbd") => true,
                    Some("port") => false,
                    Some(s) => {
                        return Err(format!("'{item}': side '{s}': expected stbd or port"));
                    }
                };
                let mut name = format!("zigzag{}", fmt(r));
                if c.abs() != r.abs() {
                    name.push_str(&format!("_{}", fmt(c)));
                }
                if !first_starboard {
                    name.push_str("_port");
                }
                Manoeuvre::zigzag(&name, r.abs(), c.abs(), first_starboard, approach, duration)
            }
            k => {
                return Err(format!(
                    "'{item}': unknown manoeuvre '{k}': expected turn:R or zigzag:R/C"
                ))
            }
        };
        if out.iter().any(|o| o.name == m.name) {
            return Err(format!("'{item}': {} given twice", m.name));
        }
        out.push(m);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn programme_names_and_errors() {
        let p = parse_programme(
            "turn:35, turn:-35, zigzag:20/20, zigzag:10/5:port",
            30.0,
            400.0,
        )
        .unwrap();
        let names: Vec<&str> = p.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(
            names,
            ["turn35_stbd", "turn35_port", "zigzag20", "zigzag10_5_port"]
        );
        assert_eq!(
            p[1].kind,
            Kind::Turn {
                rudder: -35f64.to_radians()
            }
        );
        for (bad, says) in [
            ("turn:50", "1 <= |rudder| <= 45"),
            ("spiral:5", "unknown manoeuvre"),
            ("turn:35,turn:35", "given twice"),
            ("zigzag:10/10:up", "expected stbd or port"),
            ("turn:35,", "empty item"),
        ] {
            let e = parse_programme(bad, 30.0, 400.0).unwrap_err();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }
}
