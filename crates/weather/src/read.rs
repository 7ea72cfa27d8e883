//! From files to a [`WeatherField`]: variable names, and stacking 2-D snapshots into layers.
//!
//! [`read_weather`] reads any mix of GRIB2 (`.grib2`, `.grb2`, `.grib`, `.grb`) and CF NetCDF
//! (`.nc`, `.nc4`, `.cdf`) files. Each layer is built from the snapshots of its variables,
//! sorted by valid time; where two snapshots share a valid time, the one with the latest
//! reference time (the newest forecast) is kept. All snapshots of a layer must share one grid.
//! A layer whose variables are all absent is left out (calm); one with only some of them is an
//! error naming the missing variable.

use crate::error::{Error, Result};
use crate::field::{Grid, Layer, WeatherField};
use std::path::Path;

/// Variable names of each layer in the files (scenario-mappable).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Variables {
    /// 10 m wind toward east.
    pub wind_u: String,
    /// 10 m wind toward north.
    pub wind_v: String,
    /// Significant wave height.
    pub hs: String,
    /// Wave from-direction \[deg\].
    pub wave_dir: String,
    /// Wave period (optional).
    pub wave_period: Option<String>,
    /// Current toward east.
    pub current_u: String,
    /// Current toward north.
    pub current_v: String,
}

impl Variables {
    /// NCEP GRIB2 short names: UGRD/VGRD (10 m above ground preferred), HTSGW, WVDIR, UOGRD,
    /// VOGRD.
    pub fn grib() -> Variables {
        Variables {
            wind_u: "UGRD".into(),
            wind_v: "VGRD".into(),
            hs: "HTSGW".into(),
            wave_dir: "WVDIR".into(),
            wave_period: None,
            current_u: "UOGRD".into(),
            current_v: "VOGRD".into(),
        }
    }

    /// CF NetCDF names as written by [`crate::synth`] and ERA5/CMEMS-style files: u10, v10,
    /// swh, mwd, uo, vo.
    pub fn cf() -> Variables {
        Variables {
            wind_u: "u10".into(),
            wind_v: "v10".into(),
            hs: "swh".into(),
            wave_dir: "mwd".into(),
            wave_period: None,
            current_u: "uo".into(),
            current_v: "vo".into(),
        }
    }
}

/// One 2-D snapshot of one variable from a file.
#[derive(Debug, Clone)]
pub struct Snapshot {
    /// Variable name.
    pub name: String,
    /// Valid time \[s since 1970\].
    pub time: f64,
    /// Reference (analysis) time, for choosing between forecasts \[s since 1970\].
    pub reference_time: f64,
    /// Preference among snapshots of the same name and time (higher wins; GRIB: the 10 m
    /// level for winds).
    pub rank: i32,
    /// The grid.
    pub grid: Grid,
    /// Values, row-major from the south-west node.
    pub values: Vec<f32>,
    /// Where it came from (file, message or variable), for errors.
    pub source: String,
}

/// A variable stacked in time: grid, times, values, source of the first snapshot.
type Stacked = (Grid, Vec<f64>, Vec<f32>, String);
/// Two variables of a layer: grid, times, values of each.
type Paired = (Grid, Vec<f64>, Vec<f32>, Vec<f32>);

/// Stacks the snapshots of `name` by time. `None` if there are none.
fn stack(snaps: &[Snapshot], name: &str) -> Result<Option<Stacked>> {
    let mut sel: Vec<&Snapshot> = snaps.iter().filter(|s| s.name == name).collect();
    if sel.is_empty() {
        return Ok(None);
    }
    let best_rank = sel.iter().map(|s| s.rank).max().unwrap_or(0);
    sel.retain(|s| s.rank == best_rank);
    sel.sort_by(|a, b| {
        a.time
            .total_cmp(&b.time)
            .then(b.reference_time.total_cmp(&a.reference_time))
    });
    sel.dedup_by(|later, first| later.time == first.time);
    let grid = sel[0].grid;
    let mut values = Vec::with_capacity(sel.len() * grid.len());
    let mut times = Vec::with_capacity(sel.len());
    for s in &sel {
        if s.grid != grid {
            return Err(Error::invalid(
                format!("{} ({})", name, s.source),
                format!("{:?}", s.grid),
                &format!(
                    "every snapshot of {name} must share the grid of {}",
                    sel[0].source
                ),
            ));
        }
        times.push(s.time);
        values.extend_from_slice(&s.values);
    }
    Ok(Some((grid, times, values, sel[0].source.clone())))
}

fn pair(snaps: &[Snapshot], a: &str, b: &str, layer: &str) -> Result<Option<Paired>> {
    match (stack(snaps, a)?, stack(snaps, b)?) {
        (None, None) => Ok(None),
        (Some((g, t, x, _)), Some((g2, t2, y, src))) => {
            if g != g2 || t != t2 {
                return Err(Error::invalid(
                    format!("{layer} variables {a}, {b} ({src})"),
                    format!("{} and {} snapshots", t.len(), t2.len()),
                    "both must share one grid and the same valid times",
                ));
            }
            Ok(Some((g, t, x, y)))
        }
        (Some((_, _, _, src)), None) => Err(Error::invalid(
            format!("{layer} variable {b}"),
            "missing",
            &format!("found {a} in {src} but not {b}"),
        )),
        (None, Some((_, _, _, src))) => Err(Error::invalid(
            format!("{layer} variable {a}"),
            "missing",
            &format!("found {b} in {src} but not {a}"),
        )),
    }
}

/// Builds the field from snapshots.
pub fn assemble(snaps: &[Snapshot], vars: &Variables) -> Result<WeatherField> {
    let mut field = WeatherField::default();
    if let Some((g, t, u, v)) = pair(snaps, &vars.wind_u, &vars.wind_v, "wind")? {
        field.wind = Some(Layer::wind(g, t, &u, &v)?);
    }
    if let Some((g, t, hs, dir)) = pair(snaps, &vars.hs, &vars.wave_dir, "waves")? {
        let period = match &vars.wave_period {
            Some(name) => match stack(snaps, name)? {
                Some((g2, t2, p, src)) => {
                    if g2 != g || t2 != t {
                        return Err(Error::invalid(
                            format!("waves variable {name} ({src})"),
                            format!("{} snapshots", t2.len()),
                            "must share the grid and valid times of the wave height",
                        ));
                    }
                    Some(p)
                }
                None => {
                    return Err(Error::invalid(
                        format!("waves variable {name}"),
                        "missing",
                        "named as the wave period but not found",
                    ))
                }
            },
            None => None,
        };
        field.waves = Some(Layer::waves(g, t, &hs, &dir, period.as_deref())?);
    }
    if let Some((g, t, u, v)) = pair(snaps, &vars.current_u, &vars.current_v, "current")? {
        field.current = Some(Layer::current(g, t, &u, &v)?);
    }
    Ok(field)
}

/// Snapshots of a GRIB2 file.
pub fn grib_snapshots(path: &Path) -> Result<Vec<Snapshot>> {
    Ok(crate::grib::read_grib2(path)?
        .into_iter()
        .map(|f| Snapshot {
            rank: i32::from(f.surface == Some((103, 10.0))),
            source: format!("{} message {}.{}", path.display(), f.index.0, f.index.1),
            name: f.name,
            time: f.valid_time,
            reference_time: f.reference_time,
            grid: f.grid,
            values: f.values,
        })
        .collect())
}

fn is_grib(path: &Path) -> bool {
    matches!(
        path.extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref(),
        Some("grib2" | "grb2" | "grib" | "grb")
    )
}

/// Reads GRIB2 and CF NetCDF files into one field. `vars` defaults to [`Variables::grib`]
/// for GRIB files and [`Variables::cf`] for NetCDF files when `None`.
pub fn read_weather(paths: &[&Path], vars: Option<&Variables>) -> Result<WeatherField> {
    if paths.is_empty() {
        return Err(Error::invalid(
            "weather files",
            "none",
            "expected at least one file",
        ));
    }
    let mut snaps = Vec::new();
    let mut any_grib = false;
    for p in paths {
        if is_grib(p) {
            any_grib = true;
            snaps.extend(grib_snapshots(p)?);
        } else {
            snaps.extend(crate::netcdf::netcdf_snapshots(p)?);
        }
    }
    let default = if any_grib {
        Variables::grib()
    } else {
        Variables::cf()
    };
    let vars = vars.unwrap_or(&default);
    let field = assemble(&snaps, vars)?;
    if field.layers().next().is_none() {
        let names: std::collections::BTreeSet<_> = snaps.iter().map(|s| s.name.as_str()).collect();
        return Err(Error::invalid(
            "weather files",
            paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", "),
            &format!(
                "no wind ({}, {}), waves ({}, {}) or current ({}, {}) variables; found {}",
                vars.wind_u,
                vars.wind_v,
                vars.hs,
                vars.wave_dir,
                vars.current_u,
                vars.current_v,
                names.into_iter().collect::<Vec<_>>().join(", ")
            ),
        ));
    }
    Ok(field)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data(name: &str) -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/data/weather")
            .join(name)
    }

    #[test]
    fn gfs_wind_field_interpolates_the_grib_nodes() {
        let p = data("gfs_2p5deg_20110110T12Z_f120_10m_wind_prmsl.grib2");
        let f = read_weather(&[&p], None).unwrap();
        assert!(f.waves.is_none() && f.current.is_none());
        let w = f.wind.as_ref().unwrap();
        assert!(w.is_steady());
        let t = crate::time::parse_iso("2011-01-15T12Z", "t").unwrap();
        let s = f.sample(t, 45.0, -160.0, false).unwrap();
        assert!(((s.wind_east + 9.15) / 9.15).abs() < 1e-4);
        assert!(((s.wind_north + 12.26) / 12.26).abs() < 1e-4);
        // Between nodes: the bilinear mean of the four around (46.25 N, 158.75 W).
        let raw = crate::grib::read_grib2(&p).unwrap();
        let u = &raw[0];
        let mean = [(54, 80), (54, 81), (55, 80), (55, 81)]
            .iter()
            .map(|&(j, i)| f64::from(u.at(j, i)))
            .sum::<f64>()
            / 4.0;
        let s = f.sample(t, 46.25, -158.75, false).unwrap();
        assert!(
            (s.wind_east - mean).abs() < 1e-5,
            "{} vs {mean}",
            s.wind_east
        );
        // Wind from: u, v both negative = blowing toward south-west, from the north-east.
        let from = f
            .sample(t, 45.0, -160.0, false)
            .unwrap()
            .wind_from()
            .to_degrees();
        assert!(
            (from - (9.15f64).atan2(12.26).to_degrees()).abs() < 1e-3,
            "{from}"
        );
    }

    #[test]
    fn missing_partner_variable_is_named() {
        let p = data("gfs_2p5deg_20110110T12Z_f120_10m_wind_prmsl.grib2");
        let mut vars = Variables::grib();
        vars.wind_v = "VWIND".into();
        let e = read_weather(&[&p], Some(&vars)).unwrap_err().to_string();
        assert!(
            e.contains("wind variable VWIND") && e.contains("found UGRD"),
            "{e}"
        );
        let mut vars = Variables::grib();
        vars.wind_u = "X".into();
        vars.wind_v = "Y".into();
        let e = read_weather(&[&p], Some(&vars)).unwrap_err().to_string();
        assert!(e.contains("found PRMSL, UGRD, VGRD"), "{e}");
    }

    #[test]
    fn gfs_wave_heights_with_land_renormalised() {
        // The wave file has no direction: map the direction to the height variable itself to
        // build a layer (directions are then meaningless; only Hs is checked).
        let p = data("gfswave_global_0p16_20260819T00Z_f000_htsgw.grib2");
        let mut vars = Variables::grib();
        vars.wave_dir = "HTSGW".into();
        let f = read_weather(&[&p], Some(&vars)).unwrap();
        let s = f.sample(0.0, 45.0, -160.0, false).unwrap();
        assert!(((s.hs - 2.04) / 2.04).abs() < 1e-4, "{}", s.hs);
        // Deep inside a continent (central Asia) all four nodes are land.
        let e = f.sample(0.0, 45.0, 90.0, false).unwrap_err();
        assert!(matches!(e, Error::AllMissing { channel: "hs", .. }), "{e}");
        // North of 52.5 N the field ends.
        let e = f.sample(0.0, 55.0, -160.0, false).unwrap_err().to_string();
        assert!(e.contains("covers lat -15.000..52.500"), "{e}");
        // Without a direction variable the layer is refused, naming it.
        let e = read_weather(&[&p], None).unwrap_err().to_string();
        assert!(e.contains("waves variable WVDIR"), "{e}");
    }
}

/// One variable of a file, stacked in time as the readers see it (before any layer is made):
/// for cross-checks with other readers (xarray, eccodes).
#[derive(Debug, Clone, PartialEq)]
pub struct FileVariable {
    /// Name in the file (GRIB2 short name, NetCDF variable name).
    pub name: String,
    /// Its grid.
    pub grid: Grid,
    /// Valid times \[s since 1970\], increasing.
    pub times: Vec<f64>,
    /// Values, index `(k * nlat + j) * nlon + i` (south to north, west to east); NaN missing.
    pub values: Vec<f32>,
}

/// Every variable of one GRIB2 or CF NetCDF file, in file order, each stacked by valid time
/// (the same snapshots [`read_weather`] builds its layers from: for GRIB2 the 10 m level of
/// the winds, the newest forecast where two share a valid time).
pub fn read_variables(path: &Path) -> Result<Vec<FileVariable>> {
    let snaps = if is_grib(path) {
        grib_snapshots(path)?
    } else {
        crate::netcdf::netcdf_snapshots(path)?
    };
    let mut names: Vec<&str> = Vec::new();
    for s in &snaps {
        if !names.contains(&s.name.as_str()) {
            names.push(&s.name);
        }
    }
    let mut out = Vec::with_capacity(names.len());
    for name in names {
        if let Some((grid, times, values, _)) = stack(&snaps, name)? {
            out.push(FileVariable {
                name: name.to_string(),
                grid,
                times,
                values,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod variable_tests {
    use super::*;

    #[test]
    fn file_variables_of_the_gfs_sample_match_eccodes() {
        let p = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/data/weather/gfs_2p5deg_20110110T12Z_f120_10m_wind_prmsl.grib2");
        let vars = read_variables(&p).unwrap();
        let names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["UGRD", "VGRD", "PRMSL"]);
        // 45 N 160 W: row 54 from the south, column 80 of 144 (issue 14 reference values).
        let at = |v: &FileVariable| f64::from(v.values[54 * v.grid.nlon() + 80]);
        for (v, want) in vars.iter().zip([-9.15, -12.26, 98168.59]) {
            assert_eq!(v.times.len(), 1);
            assert_eq!((v.grid.lat(54), v.grid.lon(80)), (45.0, -160.0));
            assert!(((at(v) - want) / want).abs() < 1e-4, "{} {}", v.name, at(v));
        }
        assert!(read_variables(Path::new("no/such.nc")).is_err());
    }
}
