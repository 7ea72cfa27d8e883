//! `shiproute trials`: synthetic sea trials (the `identify` crate's generator): a known ship
//! driven through a programme of turns and zigzags, recorded as trial CSVs with sensor noise
//! of stated σ from a stated seed, so an identification can be checked against the truth.

use std::path::PathBuf;

use anyhow::anyhow;
use identify::synth::{generate, parse_programme, write_trials};
use identify::trial::Sensors;
use serde::Serialize;
use shipdyn::units::{deg_to_rad, rad_to_deg};

use crate::output::{print_grid, print_json};
use crate::Failure;

/// `shiproute trials`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Synthetic sea trials: a ship through turns and zigzags, recorded as trial CSVs with sensor noise",
    after_help = "Examples:\n  shiproute trials --ship kvlcc2 --output out/trials\n  shiproute trials --ship ships/container300.toml --programme turn:35,zigzag:10/10:port --position-sigma-m 1 --seed 7 --output out/c300 --json\n\nWrites OUTPUT/<name>.csv per manoeuvre (turn35_stbd, zigzag20, ...), the format\n`shiproute identify` reads (time_s, x_m, y_m, heading_deg, rudder_deg, rpm, speed_mps, yaw_rate_deg_s)."
)]
pub struct TrialsArgs {
    /// Built-in ship name or path to a ship TOML file (the truth).
    #[arg(long, default_value = "kvlcc2")]
    pub ship: String,
    /// Particular set of the ship file.
    #[arg(long, value_enum, default_value_t = crate::args::ScaleArg::Full)]
    pub scale: crate::args::ScaleArg,
    /// Manoeuvres, comma separated: turn:R (negative R = port), zigzag:R/C (first to
    /// starboard), zigzag:R/C:port.
    #[arg(
        long,
        default_value = "turn:35,turn:-35,zigzag:20/20,zigzag:10/10",
        allow_hyphen_values = true
    )]
    pub programme: String,
    /// Straight approach recorded before each execute [s], 0 to 3600.
    #[arg(long, default_value_t = 30.0, allow_hyphen_values = true)]
    pub approach_s: f64,
    /// Record length after each execute [s], 10 to 36000.
    #[arg(long, default_value_t = 400.0, allow_hyphen_values = true)]
    pub duration_s: f64,
    /// Sample interval [s], 0.01 to 60.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub sample_dt_s: f64,
    /// GNSS position noise sigma per axis [m], 0.001 to 1000.
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    pub position_sigma_m: f64,
    /// Heading noise sigma [deg], 0.0001 to 30.
    #[arg(long, default_value_t = 0.2, allow_hyphen_values = true)]
    pub heading_sigma_deg: f64,
    /// Speed-log noise sigma [m/s], 0.0001 to 10.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    pub speed_sigma_mps: f64,
    /// Yaw-rate noise sigma [deg/s], 0.00001 to 10.
    #[arg(long, default_value_t = 0.02, allow_hyphen_values = true)]
    pub yaw_rate_sigma_deg_s: f64,
    /// GNSS antenna forward of the CG [m], -500 to 500.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub antenna_forward_m: f64,
    /// GNSS antenna to starboard of the centre line [m], -100 to 100.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub antenna_starboard_m: f64,
    /// Noise seed (the same seed gives the same files), a whole number 0 to 2^64 - 1.
    #[arg(long, default_value_t = 2026, allow_hyphen_values = true, value_parser = parse_seed)]
    pub seed: u64,
    /// Output folder for the CSV files.
    #[arg(long)]
    pub output: PathBuf,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `--seed`: read here rather than by clap's integer parser, so that `-1` reaches this check as
/// the flag's value (it was taken for an unknown flag, "unexpected argument '-1' found") and
/// every refusal names the range.
fn parse_seed(text: &str) -> Result<u64, String> {
    text.trim()
        .parse::<u64>()
        .map_err(|_| format!("expected a whole number, 0 <= seed <= {}", u64::MAX))
}

/// One written trial.
#[derive(Debug, Serialize)]
struct Written {
    name: String,
    file: String,
    samples: usize,
    duration_s: f64,
}

/// What `trials --json` prints.
#[derive(Debug, Serialize)]
struct TrialsReport {
    ship: String,
    scale: String,
    seed: u64,
    sample_dt_s: f64,
    position_sigma_m: f64,
    heading_sigma_deg: f64,
    trials: Vec<Written>,
}

fn check(flag: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Failure> {
    front::in_range(flag, v, lo, hi, unit)
        .map(|_| ())
        .map_err(|e| Failure::Input(anyhow!("invalid {flag} = {}: {}", e.value, e.reason)))
}

/// Runs `shiproute trials`.
pub fn run(a: TrialsArgs) -> Result<(), Failure> {
    // Each flag's range, in the order of the help (the first bad one is reported).
    for (flag, v, lo, hi, unit) in [
        ("--approach-s", a.approach_s, 0.0, 3600.0, "s"),
        ("--duration-s", a.duration_s, 10.0, 36000.0, "s"),
        ("--sample-dt-s", a.sample_dt_s, 0.01, 60.0, "s"),
        ("--position-sigma-m", a.position_sigma_m, 1e-3, 1e3, "m"),
        (
            "--heading-sigma-deg",
            a.heading_sigma_deg,
            1e-4,
            30.0,
            "deg",
        ),
        ("--speed-sigma-mps", a.speed_sigma_mps, 1e-4, 10.0, "m/s"),
        (
            "--yaw-rate-sigma-deg-s",
            a.yaw_rate_sigma_deg_s,
            1e-5,
            10.0,
            "deg/s",
        ),
        (
            "--antenna-forward-m",
            a.antenna_forward_m,
            -500.0,
            500.0,
            "m",
        ),
        (
            "--antenna-starboard-m",
            a.antenna_starboard_m,
            -100.0,
            100.0,
            "m",
        ),
    ] {
        check(flag, v, lo, hi, unit)?;
    }
    let sensors = Sensors {
        position_sigma: a.position_sigma_m,
        heading_sigma: deg_to_rad(a.heading_sigma_deg),
        speed_sigma: a.speed_sigma_mps,
        yaw_rate_sigma: deg_to_rad(a.yaw_rate_sigma_deg_s),
        antenna_forward: a.antenna_forward_m,
        antenna_starboard: a.antenna_starboard_m,
    };
    let programme = parse_programme(&a.programme, a.approach_s, a.duration_s)
        .map_err(|e| Failure::Input(anyhow!("invalid --programme: {e}")))?;
    identify::synth::check_samples(&programme, a.sample_dt_s).map_err(|e| {
        Failure::Input(anyhow!(
            "invalid --sample-dt-s = {}: {e}",
            shipdyn::error::short_number(a.sample_dt_s)
        ))
    })?;
    let ship = front::ship::load(&a.ship, a.scale.name())?;
    let rmax = rad_to_deg(ship.particulars.rudder_max);
    for m in &programme {
        let r = match m.kind {
            identify::trial::Kind::Turn { rudder } => rudder,
            identify::trial::Kind::Zigzag { rudder, .. } => rudder,
            identify::trial::Kind::Other => 0.0,
        };
        if rad_to_deg(r.abs()) > rmax + 1e-9 {
            return Err(Failure::Input(anyhow!(
                "invalid --programme: {}: rudder {:.1} deg beyond the ship's limit of {rmax:.1} deg",
                m.name,
                rad_to_deg(r.abs())
            )));
        }
    }
    front::output::prepare_dir("--output", &a.output)?;
    recording::atomic::remove_stale(&a.output);
    let fail = |e: identify::Error| Failure::from(e.to_front());
    let trials = generate(&ship, &programme, &sensors, a.sample_dt_s, a.seed).map_err(fail)?;
    let files = write_trials(&trials, &a.output).map_err(fail)?;
    let report = TrialsReport {
        ship: ship.name.clone(),
        scale: a.scale.name().into(),
        seed: a.seed,
        sample_dt_s: a.sample_dt_s,
        position_sigma_m: a.position_sigma_m,
        heading_sigma_deg: a.heading_sigma_deg,
        trials: trials
            .iter()
            .zip(&files)
            .map(|(t, f)| Written {
                name: t.name.clone(),
                file: f.display().to_string(),
                samples: t.len(),
                duration_s: t.t.last().copied().unwrap_or(0.0)
                    - t.t.first().copied().unwrap_or(0.0),
            })
            .collect(),
    };
    if a.json {
        print_json(&report).map_err(Failure::Run)?;
    } else {
        let rows: Vec<Vec<String>> = report
            .trials
            .iter()
            .map(|w| {
                vec![
                    w.name.clone(),
                    w.samples.to_string(),
                    format!("{:.0}", w.duration_s),
                    w.file.clone(),
                ]
            })
            .collect();
        print_grid(&["trial", "samples", "length [s]", "file"], &rows, &[1, 2]);
        crate::outln!(
            "ship {} ({}), seed {}, GNSS sigma {} m, heading sigma {} deg",
            report.ship,
            report.scale,
            report.seed,
            a.position_sigma_m,
            a.heading_sigma_deg
        );
    }
    Ok(())
}
