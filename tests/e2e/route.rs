//! `shiproute route ...` and `shiproute weather synth`: located input errors (exit 2), the
//! JSON keys of the interface, per-case files, bit-identity for 1 and 2 threads.

use std::path::Path;

use crate::util::shiproute;

fn small() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/route_small.toml")
        .to_str()
        .unwrap()
        .to_string()
}

/// Runs the small scenario quick with `threads` into `out`, returning the JSON text.
fn run_small(threads: &str, out: &Path, mcap: bool) -> String {
    let mut args = vec![
        "route",
        "--quick",
        "--json",
        "--threads",
        threads,
        "--output",
        out.to_str().unwrap(),
    ];
    if !mcap {
        args.push("--no-mcap");
    }
    let scenario = small();
    args.push(&scenario);
    let r = shiproute(&args);
    assert!(
        r.status.success(),
        "route failed: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(stderr.contains("[2/2]"), "no progress lines: {stderr}");
    String::from_utf8(r.stdout).unwrap()
}

#[test]
fn json_keys_files_and_one_vs_two_threads() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let one = run_small("1", d1.path(), false);
    let two = run_small("2", d2.path(), true);
    assert_eq!(one, two, "--threads 1 and 2 differ");
    let v: serde_json::Value = serde_json::from_str(&one).unwrap();
    assert_eq!(v["scenario"], "route_small");
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 2);
    for c in cases {
        for key in [
            "name",
            "direction",
            "departure_utc",
            "saving_t",
            "saving_pct",
            "evaluations",
        ] {
            assert!(!c[key].is_null(), "case key {key} missing");
        }
        for route in ["great_circle", "seed_powell", "optimized"] {
            for key in [
                "fuel_t",
                "distance_nm",
                "time_h",
                "mean_bhp_kw",
                "max_hs_m",
                "max_xte_m",
                "rpm",
                "feasible",
                "waypoints",
            ] {
                assert!(!c[route][key].is_null(), "{route}.{key} missing");
            }
            assert_eq!(c[route]["feasible"], true);
            assert!(c[route]["infeasible"].is_null());
            // Fixed rpm: the calm-water propeller speed of 25 kn for every route.
            assert!((c[route]["rpm"].as_f64().unwrap() - 102.5).abs() < 0.1);
        }
        let (gc, opt) = (
            c["great_circle"]["fuel_t"].as_f64().unwrap(),
            c["optimized"]["fuel_t"].as_f64().unwrap(),
        );
        assert!(
            opt <= gc,
            "optimised {opt} t worse than the great circle {gc} t"
        );
        // The great circle sailed over ground through the weather: within 0.5 % of Vincenty.
        let vincenty = waterway::ocean::Geodesic::new(
            waterway::LatLon::new(34.80, 140.10),
            waterway::LatLon::new(36.0, 152.0),
        )
        .unwrap()
        .distance
            / waterway::ocean::METRES_PER_NM;
        let nm = c["great_circle"]["distance_nm"].as_f64().unwrap();
        assert!(
            (nm / vincenty - 1.0).abs() < 5e-3,
            "{nm} nm vs {vincenty} nm"
        );
    }
    let saved: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d1.path().join("results.json")).unwrap()).unwrap();
    assert_eq!(saved, v);
    let stem = "Nojima-zaki-East_2008-12-09T00_00Z";
    for f in [
        "routes.geojson",
        "optimized.rtz",
        "optimized.gpx",
        "results.json",
    ] {
        assert!(d1.path().join(stem).join(f).is_file(), "{stem}/{f} missing");
    }
    let rtz = std::fs::read_to_string(d1.path().join(stem).join("optimized.rtz")).unwrap();
    assert!(rtz.contains("http://www.cirm.org/RTZ/1/0") && rtz.contains("Orthodrome"));
    let case: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d1.path().join(stem).join("results.json")).unwrap())
            .unwrap();
    assert_eq!(case["name"], cases[0]["name"]);
    assert!(!d1.path().join(stem).join("optimized.mcap").exists());
    check_mcap(&d2.path().join(stem).join("optimized.mcap"), &cases[0]);
}

/// Reads a case recording back: schemas, message counts, time stamps from the departure,
/// the track's ends at the route's ends, the weather met, the land and route overlays.
fn check_mcap(path: &Path, case: &serde_json::Value) {
    use foxglove::messages::{GeoJson, LocationFix, Log};
    use prost::Message as _;
    let bytes = std::fs::read(path).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let mut topics: Vec<(String, String, String)> = summary
        .channels
        .values()
        .map(|c| {
            let s = c.schema.as_ref().unwrap();
            (c.topic.clone(), s.name.clone(), c.message_encoding.clone())
        })
        .collect();
    topics.sort();
    assert_eq!(
        topics,
        [
            ("/log", "foxglove.Log", "protobuf"),
            ("/map/geojson", "foxglove.GeoJSON", "protobuf"),
            ("/map/land", "foxglove.GeoJSON", "protobuf"),
            ("/ship/location", "foxglove.LocationFix", "protobuf"),
            ("/ship/state", "shiproute.OceanState", "json"),
        ]
        .map(|(a, b, c)| (a.to_string(), b.to_string(), c.to_string()))
    );
    // 2008-12-09T00:00Z.
    let departure_ns = 1_228_780_800u64 * 1_000_000_000;
    let (mut fixes, mut states, mut logs, mut land, mut routes) = (vec![], vec![], vec![], 0, 0);
    let mut last_t = 0;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        assert!(m.log_time >= departure_ns && m.log_time >= last_t);
        last_t = m.log_time;
        match m.channel.topic.as_str() {
            "/ship/location" => fixes.push(LocationFix::decode(&m.data[..]).unwrap()),
            "/ship/state" => {
                states.push(serde_json::from_slice::<serde_json::Value>(&m.data).unwrap())
            }
            "/log" => logs.push(Log::decode(&m.data[..]).unwrap().message),
            "/map/land" => {
                let g: serde_json::Value =
                    serde_json::from_str(&GeoJson::decode(&m.data[..]).unwrap().geojson).unwrap();
                assert!(g["features"].as_array().unwrap().len() > 10);
                land += 1;
            }
            "/map/geojson" => {
                let g: serde_json::Value =
                    serde_json::from_str(&GeoJson::decode(&m.data[..]).unwrap().geojson).unwrap();
                assert_eq!(g["features"].as_array().unwrap().len(), 4);
                routes += 1;
            }
            t => panic!("unexpected topic {t}"),
        }
    }
    assert_eq!((land, routes, logs.len()), (1, 1, 2), "{logs:?}");
    assert!(logs[1].contains("saving"), "{logs:?}");
    // One point per 10 min of a ~23.5 h voyage, plus the arrival.
    let hours = case["optimized"]["time_h"].as_f64().unwrap();
    assert_eq!(fixes.len(), states.len());
    assert!(
        (fixes.len() as f64 - (hours * 6.0 + 2.0)).abs() <= 2.0,
        "{} fixes for {hours} h",
        fixes.len()
    );
    let (first, last) = (&fixes[0], &fixes[fixes.len() - 1]);
    let outbound = case["direction"] == "outbound";
    let (start, end) = if outbound {
        ((34.80, 140.10), (36.0, 152.0))
    } else {
        ((36.0, 152.0), (34.80, 140.10))
    };
    assert!((first.latitude - start.0).abs() < 1e-6 && (first.longitude - start.1).abs() < 1e-6);
    // Arrival: within 1 nm (1/60 deg) of the end.
    assert!(
        (last.latitude - end.0).abs() < 1.0 / 60.0 && (last.longitude - end.1).abs() < 1.5 / 60.0,
        "{} {}",
        last.latitude,
        last.longitude
    );
    let s_last = &states[states.len() - 1];
    assert!(
        (s_last["fuel_t"].as_f64().unwrap() / case["optimized"]["fuel_t"].as_f64().unwrap() - 1.0)
            .abs()
            < 0.02,
        "{s_last}"
    );
    // The weather met: westerlies and sea in December, wind and Hs present at every point.
    for s in &states {
        assert!(s["wave_hs_m"].as_f64().unwrap() >= 1.5 - 1e-3, "{s}");
        assert!(s["wind_kn"].as_f64().unwrap() >= 0.0);
        assert!((s["rpm"].as_f64().unwrap() - 102.5).abs() < 0.5, "{s}");
    }
}

fn bad_scenario(from: &str, to: &str) -> (String, tempfile::TempDir) {
    let text = std::fs::read_to_string(small()).unwrap();
    assert!(text.contains(from), "{from}");
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.toml");
    let text = text.replace(from, to).replace(
        "../../scenarios/north_pacific_land_osm_ports.geojson",
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/north_pacific_land_osm_ports.geojson")
            .to_str()
            .unwrap(),
    );
    std::fs::write(&p, text).unwrap();
    (p.to_str().unwrap().to_string(), dir)
}

#[test]
fn bad_input_exits_2_naming_file_line_field_and_range() {
    for (from, to, want) in [
        (
            "speed_kn = 25.0",
            "speed_kn = 55.0",
            "bad.toml:13:12: invalid voyage.speed_kn = 55: expected 0 < speed_kn <= 40 kn",
        ),
        (
            "dt_s = 10.0",
            "dt_s = 60.0",
            "invalid voyage.dt_s = 60: expected 0.1 <= dt_s <= 20 s",
        ),
        (
            "directions = [\"outbound\", \"return\"]",
            "directions = [\"outbound\", \"retrun\"]",
            "invalid voyage.directions[1] = \"retrun\": expected \"outbound\" (from -> to) or \"return\" (to -> from); did you mean `return`?",
        ),
        (
            "departures_utc = [\"2008-12-09T00:00Z\"]",
            "departures_utc = [\"2008-12-32T00:00Z\"]",
            "invalid voyage.departures_utc[0] = \"2008-12-32T00:00Z\": no such date",
        ),
        (
            "control_points = 2",
            "control_pionts = 2",
            "bad.toml:23:1: search.control_pionts: unknown field `control_pionts`",
        ),
        (
            "lat = 36.0",
            "lat = 96.0",
            "invalid voyage.to.lat = 96: expected -90 <= lat <= 90 deg",
        ),
        (
            "ship = \"container300\"",
            "ship = \"container30\"",
            "invalid ship = \"container30\": not a built-in ship",
        ),
        (
            "dt_s = 10.0",
            "dt_s = 10.0\nmode = \"fixed_eta\"\nmax_hs_m = 45.0",
            "bad.toml:16:12: invalid voyage.max_hs_m = 45: expected 0 < max_hs_m <= 30 m",
        ),
        (
            "dt_s = 10.0",
            "dt_s = 10.0\nmode = \"fixed_etd\"",
            "invalid voyage.mode = \"fixed_etd\": expected \"fixed_rpm\" (the seed's mode) or \"fixed_eta\"",
        ),
        (
            "[land]\n",
            "[land]\nexclusion_zones = \"nowhere.geojson\"\n",
            "invalid land.exclusion_zones = \"nowhere.geojson\"",
        ),
        (
            "departures_utc = [\"2008-12-09T00:00Z\"]",
            "departures_utc = [\"2009-03-01T00:00Z\"]",
            "does not cover the case Nojima-zaki-East 2009-03-01T00:00Z: wind weather needed at",
        ),
    ] {
        let (p, _dir) = bad_scenario(from, to);
        let r = shiproute(&["route", &p, "--quick", "--no-mcap"]);
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{to}: {stderr}");
        assert!(stderr.contains(want), "{to}: {stderr}");
        assert!(stderr.contains("bad.toml") || want.contains("cover"), "{stderr}");
        assert_eq!(
            stderr.lines().filter(|l| l.starts_with("error:")).count(),
            1,
            "{stderr}"
        );
    }
    let r = shiproute(&["route", "/no/such.toml"]);
    assert_eq!(r.status.code(), Some(2));
    let r = shiproute(&["route", &small(), "--threads", "0"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("invalid --threads = 0"));
    // Values that look like flags are values (issue 13): one line naming --threads.
    for (v, want) in [
        (
            "-inf",
            "invalid --threads = -inf: expected a whole number, 1 <= threads <=",
        ),
        ("-1", "invalid --threads = -1: expected 1 <= threads <="),
        ("1.5", "invalid --threads = 1.5: expected a whole number"),
    ] {
        let r = shiproute(&["route", &small(), "--threads", v, "--quick"]);
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{v}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{v}: {stderr}");
        assert!(stderr.contains(want), "{v}: {stderr}");
        assert!(r.stdout.is_empty(), "{v}");
    }
}

#[test]
fn weather_synth_writes_cf_netcdf() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("w/synth.nc");
    let r = shiproute(&["weather", "synth", "--output", p.to_str().unwrap()]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let field = weather::netcdf::read_netcdf(&p).unwrap();
    let want = weather::synth::SynthSpec::december_2008().build().unwrap();
    let (a, b) = (field.wind.as_ref().unwrap(), want.wind.as_ref().unwrap());
    assert_eq!(a.grid(), b.grid());
    assert_eq!(a.times(), b.times());
    assert_eq!(a.data(), b.data());
    assert!(field.current.is_some() && field.waves.is_some());
    let r = shiproute(&["weather", "synth", "--output", dir.path().to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
}

/// `voyage.mode = "fixed_eta"` from the command line: the table gives each route's rpm, every
/// route takes the great circle's time (its length at 25 kn), and in this weather the rpm is
/// not the calm-water 102.5.
#[test]
fn fixed_eta_table_and_json_show_each_routes_rpm() {
    let (p, _dir) = bad_scenario(
        "directions = [\"outbound\", \"return\"]",
        "directions = [\"return\"]\nmode = \"fixed_eta\"",
    );
    let out_dir = tempfile::tempdir().unwrap();
    let o = out_dir.path().to_str().unwrap();
    let r = shiproute(&[
        "route",
        &p,
        "--quick",
        "--no-mcap",
        "--quiet",
        "--output",
        o,
    ]);
    let out = String::from_utf8_lossy(&r.stdout);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(
        out.contains("GC_rpm") && out.contains("opt_rpm") && out.contains("fixed ETA"),
        "{out}"
    );
    let r = shiproute(&[
        "route",
        &p,
        "--quick",
        "--no-mcap",
        "--quiet",
        "--json",
        "--output",
        o,
    ]);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    let c = &v["cases"][0];
    let eta_h = c["great_circle"]["distance_nm"].as_f64().unwrap() / 25.0;
    for route in ["great_circle", "seed_powell", "optimized"] {
        let h = c[route]["time_h"].as_f64().unwrap();
        let rpm = c[route]["rpm"].as_f64().unwrap();
        assert!((h - eta_h).abs() < 0.05, "{route}: {h} h vs {eta_h} h");
        assert!(
            (rpm - 102.5).abs() > 1.0 && rpm < 160.0,
            "{route}: {rpm} rpm"
        );
    }
}
