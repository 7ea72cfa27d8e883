//! `shiproute maneuver turning|zigzag|imo`: adapters over `front::report`.

use std::collections::BTreeMap;

use front::report::{imo_check, turning, zigzag_test, ImoEntry, TurningRequest, ZigzagRequest};
use recording::maneuver::About;
use shipdyn::environment::Uniform;
use shipdyn::Ship;

use crate::args::{Common, Maneuver};
use crate::output::time::parse_rfc3339;
use crate::output::{check_output, print_json, print_table, write_atomic};
use crate::Failure;

fn imo_rows(imo: &BTreeMap<String, ImoEntry>) -> Vec<(String, String)> {
    imo.iter()
        .map(|(k, e)| {
            (
                format!("IMO {k}"),
                format!(
                    "{} ({:.3} vs limit {:.3} {})",
                    e.result, e.value, e.limit, e.unit
                ),
            )
        })
        .collect()
}

fn start_ns(common: &Common) -> Result<u64, Failure> {
    parse_rfc3339(&common.start_time).map_err(|reason| {
        Failure::Input(anyhow::anyhow!(
            "invalid --start-time = {:?}: {reason}",
            common.start_time
        ))
    })
}

/// Checks what can be checked before the run: the start time and the output locations.
fn precheck(common: &Common) -> Result<(), Failure> {
    start_ns(common)?;
    for (flag, path) in [("--csv", &common.csv), ("--mcap", &common.mcap)] {
        if let Some(p) = path {
            check_output(flag, p)?;
        }
    }
    Ok(())
}

/// `--imo` only in calm water.
fn imo_calm(common: &Common, c: &shipdyn::environment::Conditions) -> Result<(), Failure> {
    front::report::check_imo_calm(common.imo, c).map_err(|_| {
        Failure::Input(anyhow::anyhow!(
            "invalid --imo: the IMO MSC.137(76) check is for calm water; drop --imo or the --wind-kn, --current-kn and --wave-hs-m conditions"
        ))
    })
}

fn finish(
    common: &Common,
    ship: &Ship,
    traj: &shipdyn::trajectory::Trajectory,
    about: About,
) -> Result<(), Failure> {
    if let Some(path) = &common.csv {
        write_atomic(path, front::columns::csv(traj).as_bytes()).map_err(Failure::Run)?;
    }
    if let Some(path) = &common.mcap {
        let start_ns = start_ns(common)?;
        let conditions = common.conditions()?;
        recording::maneuver::write(path, ship, traj, conditions, start_ns, about)
            .map_err(Failure::Run)?;
    }
    Ok(())
}

/// Runs a manoeuvre subcommand.
pub fn run(m: Maneuver) -> Result<(), Failure> {
    match m {
        Maneuver::Turning {
            rudder_deg,
            side,
            common,
        } => {
            let ship = front::ship::load(&common.ship, common.scale.name())?;
            precheck(&common)?;
            let env = Uniform(common.conditions()?);
            imo_calm(&common, &env.0)?;
            let req = TurningRequest {
                rudder_deg,
                side: side.side(),
                dt_s: common.dt_s,
                speed_kn: common.speed_kn,
                imo: common.imo,
            };
            let (r, traj) = turning(&ship, &env, &req)?;
            let about = About::turning(&r);
            finish(&common, &ship, &traj, about)?;
            if common.json {
                print_json(&r).map_err(Failure::Run)?;
            } else {
                let mut rows = vec![
                    ("ship".into(), format!("{} ({} scale)", r.ship, r.scale)),
                    ("rudder".into(), format!("{} deg {}", r.rudder_deg, r.side)),
                    (
                        "approach speed".into(),
                        format!(
                            "{:.2} kn at {:.2} rpm",
                            r.approach_speed_kn, r.propeller_rpm
                        ),
                    ),
                    ("advance".into(), format!("{:.3} L", r.advance_L)),
                    ("transfer".into(), format!("{:.3} L", r.transfer_L)),
                    (
                        "tactical diameter".into(),
                        format!("{:.3} L", r.tactical_diameter_L),
                    ),
                    (
                        "steady diameter".into(),
                        format!("{:.3} L", r.steady_diameter_L),
                    ),
                    ("time to 90 deg".into(), format!("{:.1} s", r.time_to_90_s)),
                    (
                        "time to 180 deg".into(),
                        format!("{:.1} s", r.time_to_180_s),
                    ),
                ];
                if let Some(imo) = &r.imo {
                    rows.extend(imo_rows(imo));
                }
                print_table("Turning circle", &rows);
            }
        }
        Maneuver::Zigzag {
            rudder_deg,
            heading_deg,
            first,
            common,
        } => {
            let ship = front::ship::load(&common.ship, common.scale.name())?;
            precheck(&common)?;
            imo_calm(&common, &common.conditions()?)?;
            let req = ZigzagRequest {
                rudder_deg,
                heading_deg,
                first: first.side(),
                dt_s: common.dt_s,
                speed_kn: common.speed_kn,
                imo: common.imo,
            };
            let (r, traj) = zigzag_test(&ship, &Uniform(common.conditions()?), &req)?;
            let about = About::zigzag(&r);
            finish(&common, &ship, &traj, about)?;
            if common.json {
                print_json(&r).map_err(Failure::Run)?;
            } else {
                let mut rows = vec![
                    ("ship".into(), format!("{} ({} scale)", r.ship, r.scale)),
                    (
                        "zigzag".into(),
                        format!("{}/{} first {}", r.rudder_deg, r.heading_deg, r.first),
                    ),
                    (
                        "approach speed".into(),
                        format!(
                            "{:.2} kn at {:.2} rpm",
                            r.approach_speed_kn, r.propeller_rpm
                        ),
                    ),
                    (
                        "first overshoot".into(),
                        format!("{:.2} deg", r.first_overshoot_deg),
                    ),
                    (
                        "second overshoot".into(),
                        format!("{:.2} deg", r.second_overshoot_deg),
                    ),
                    (
                        "third overshoot".into(),
                        format!("{:.2} deg", r.third_overshoot_deg),
                    ),
                ];
                for (k, t) in r.overshoot_times_s.iter().enumerate() {
                    rows.push((format!("overshoot {} at", k + 1), format!("{t:.1} s")));
                }
                if let Some(imo) = &r.imo {
                    rows.extend(imo_rows(imo));
                }
                print_table("Zigzag", &rows);
            }
        }
        Maneuver::Imo {
            ship,
            scale,
            dt_s,
            json,
        } => {
            let ship = front::ship::load(&ship, scale.name())?;
            let imo = imo_check(&ship, dt_s)?;
            if json {
                print_json(&serde_json::json!({
                    "ship": ship.name,
                    "scale": ship.scale,
                    "imo": imo,
                }))
                .map_err(Failure::Run)?;
            } else {
                let mut rows = vec![(
                    "ship".into(),
                    format!("{} ({} scale)", ship.name, ship.scale),
                )];
                rows.extend(imo_rows(&imo));
                print_table("IMO MSC.137(76)", &rows);
            }
        }
    }
    Ok(())
}
