//! `shiproute maneuver ...`.

use crate::assert_close;
use crate::util::{json, shiproute, WOP_CALCULATOR};

#[test]
fn turning_json_has_the_indices() {
    let v = json(&[
        "maneuver",
        "turning",
        "--ship",
        "kvlcc2",
        "--rudder-deg",
        "35",
        "--side",
        "stbd",
        "--json",
        "--imo",
    ]);
    for key in [
        "advance_L",
        "transfer_L",
        "tactical_diameter_L",
        "time_to_90_s",
        "steady_diameter_L",
    ] {
        assert!(v[key].is_number(), "missing {key}: {v}");
    }
    // MARIN: advance 3.10, tactical diameter 3.33 (starboard).
    assert_close!(v["advance_L"].as_f64().unwrap(), 3.10, 0.155);
    assert_close!(v["tactical_diameter_L"].as_f64().unwrap(), 3.33, 0.27);
    assert_eq!(v["imo"]["turning_advance"]["result"], "pass");
    assert_eq!(v["imo"]["turning_tactical_diameter"]["result"], "pass");
}

#[test]
fn zigzag_json_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("zz.csv");
    let v = json(&[
        "maneuver",
        "zigzag",
        "--ship",
        "kvlcc2",
        "--rudder-deg",
        "20",
        "--heading-deg",
        "20",
        "--first",
        "stbd",
        // A 1 s step (the default, L/V / 4, is 10 s): the CSV's sampled headings reach the
        // overshoots to 0.05 deg.
        "--dt-s",
        "1",
        "--json",
        "--imo",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_close!(v["first_overshoot_deg"].as_f64().unwrap(), 12.6, 3.0);
    assert_close!(v["second_overshoot_deg"].as_f64().unwrap(), 16.0, 3.0);
    assert!(v["imo"]["yaw_checking_20_20_first"]["result"] == "pass");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_deg_s,rudder_deg,rudder_order_deg,n_rpm"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 100);
    // Rudder never beyond 20 deg; the largest starboard heading is 20 + the larger of the
    // first and third overshoots, the largest port heading 20 + the second (to the sampling).
    assert!(rows.iter().all(|r| r[7].abs() <= 20.0 + 1e-9));
    let max_psi = rows.iter().map(|r| r[3]).fold(f64::MIN, f64::max);
    let min_psi = rows.iter().map(|r| r[3]).fold(f64::MAX, f64::min);
    let o = |k: &str| v[k].as_f64().unwrap();
    assert_close!(
        max_psi,
        20.0 + o("first_overshoot_deg").max(o("third_overshoot_deg")),
        0.05
    );
    assert_close!(-min_psi, 20.0 + o("second_overshoot_deg"), 0.05);
}

#[test]
fn model_scale_matches_full_scale() {
    let f = json(&[
        "maneuver",
        "turning",
        "--rudder-deg",
        "35",
        "--side",
        "port",
        "--json",
    ]);
    let m = json(&[
        "maneuver",
        "turning",
        "--rudder-deg",
        "35",
        "--side",
        "port",
        "--scale",
        "model",
        "--json",
    ]);
    for key in ["advance_L", "transfer_L", "tactical_diameter_L"] {
        let (a, b) = (f[key].as_f64().unwrap(), m[key].as_f64().unwrap());
        assert!((a - b).abs() / a < 0.01, "{key}: {a} vs {b}");
    }
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let bad_ship = dir.path().join("bad.toml");
    std::fs::write(&bad_ship, "name = \"x\"\n[scales.full]\nlpp_m = \"long\"\n").unwrap();
    let bad_ship = bad_ship.to_str().unwrap().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["maneuver", "turning", "--ship", "nosuchship"],
            "unknown ship 'nosuchship'",
        ),
        (
            vec!["maneuver", "turning", "--rudder-deg", "40"],
            "rudder_deg = 40",
        ),
        (vec!["maneuver", "turning", "--dt-s", "0"], "dt_s = 0"),
        (vec!["maneuver", "turning", "--dt-s", "-1"], "dt_s = -1"),
        (
            vec!["maneuver", "zigzag", "--heading-deg", "0"],
            "heading_deg = 0",
        ),
        (
            vec!["maneuver", "zigzag", "--rudder-deg", "-5"],
            "rudder_deg = -5",
        ),
        (vec!["maneuver", "turning", "--ship", &bad_ship], "bad.toml"),
    ];
    for (args, expected) in cases {
        let out = shiproute(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expected), "{args:?}: stderr {err}");
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{args:?}: not one line: {err}"
        );
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn environment_flags_change_the_turn_and_calm_flags_do_not() {
    let base = json(&["maneuver", "turning", "--dt-s", "4", "--json"]);
    let zero = json(&[
        "maneuver",
        "turning",
        "--dt-s",
        "4",
        "--json",
        "--wind-kn",
        "0",
        "--wind-from-deg",
        "90",
    ]);
    assert_eq!(base["advance_L"], zero["advance_L"]);
    let wind = json(&[
        "maneuver",
        "turning",
        "--dt-s",
        "4",
        "--json",
        "--wind-kn",
        "30",
        "--wind-from-deg",
        "90",
    ]);
    let a0 = base["advance_L"].as_f64().unwrap();
    let a1 = wind["advance_L"].as_f64().unwrap();
    assert!((a0 - a1).abs() > 1e-3, "{a0} vs {a1}");
    // A uniform current moves the over-ground track: advance changes with a following current.
    let cur = json(&[
        "maneuver",
        "turning",
        "--dt-s",
        "4",
        "--json",
        "--current-kn",
        "2",
        "--current-to-deg",
        "0",
    ]);
    assert!(cur["advance_L"].as_f64().unwrap() > a0 + 0.05);
    let out = shiproute(&["maneuver", "turning", "--wind-kn", "-3"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn diverged_run_exits_1_and_fuel_is_reported_where_the_ship_has_an_engine() {
    // A hull with X'_rr = -1 instead of +0.011 (inside the ship-file range; +5 is refused as
    // an input error since the MMG coefficients have ranges) speeds up without bound in the
    // turn: the run diverges.
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("runaway.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../ships/kvlcc2.toml"
    ))
    .unwrap()
    .replace("x_rr = 0.011", "x_rr = -1.0");
    std::fs::write(&bad, text).unwrap();
    let out = shiproute(&[
        "maneuver",
        "turning",
        "--ship",
        bad.to_str().unwrap(),
        "--rudder-deg",
        "35",
        "--dt-s",
        "2",
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("diverged"));
    // container300's 35 deg turn completes (it diverged before the empirical hull's N'_vrr,
    // N'_rrr and rudder were reconstructed, crates/shipdyn/EMPIRICAL.md) and meets IMO.
    let v = json(&[
        "maneuver",
        "turning",
        "--ship",
        "container300",
        "--rudder-deg",
        "35",
        "--dt-s",
        "2",
        "--json",
    ]);
    assert!(v["fuel_t"].as_f64().unwrap() > 0.0 && v["mean_bhp_kw"].as_f64().unwrap() > 1e4);
    assert!(
        v["advance_L"].as_f64().unwrap() < 4.5 && v["tactical_diameter_L"].as_f64().unwrap() < 5.0
    );
}

/// The acceptance command: `maneuver turning --ship kvlcc2-empirical --rudder-deg 35
/// --side stbd|port --json` (full scale): advance 3.87 L, tactical diameter 3.59 L, the same
/// both sides (MARIN 3.10/3.33 stbd, 3.02/3.07 port; crates/shipdyn/EMPIRICAL.md).
#[test]
fn empirical_ships_turning_json() {
    for (ship, adv, td) in [
        ("kvlcc2-empirical", 3.87, 3.59),
        ("kvlcc2-kijima", 4.30, 4.59),
    ] {
        for side in ["stbd", "port"] {
            let v = json(&[
                "maneuver",
                "turning",
                "--ship",
                ship,
                "--rudder-deg",
                "35",
                "--side",
                side,
                "--json",
            ]);
            assert_close!(v["advance_L"].as_f64().unwrap(), adv, 0.05);
            assert_close!(v["tactical_diameter_L"].as_f64().unwrap(), td, 0.05);
        }
    }
}

#[test]
fn wop_calculator_json() {
    let v = json(&[&WOP_CALCULATOR[..], &["40", "--json"]].concat());
    // ATT = advance - transfer / tan(40 deg).
    assert_close!(
        v["att_nm"].as_f64().unwrap(),
        0.362 - 0.169 / 40f64.to_radians().tan(),
        1e-12
    );
    assert!(v["atmm_nm"].is_number() && v.get("crt_nm").is_none());
    let v = json(
        &[
            &WOP_CALCULATOR[..],
            &[
                "40",
                "--speed-kn",
                "10",
                "--rot-deg-min",
                "30",
                "--length-nm",
                "0.1",
                "--json",
            ],
        ]
        .concat(),
    );
    assert!(v["crt_nm"].is_number() && v["crot_nm"].is_number());
}

/// The IMO check is asked for, not implied: without `--imo` no `imo` key (and no extra
/// manoeuvre); `maneuver imo` gives every criterion.
#[test]
fn imo_check_on_request() {
    let v = json(&["maneuver", "turning", "--scale", "model", "--json"]);
    assert!(v.get("imo").is_none(), "{v}");
    let v = json(&["maneuver", "imo", "--ship", "kvlcc2", "--json"]);
    let imo = v["imo"].as_object().unwrap();
    assert!(imo.len() >= 7, "{v}");
    assert_eq!(imo["turning_advance"]["result"], "pass");
    // A faster approach: the rpm is solved for it.
    let slow = json(&["maneuver", "turning", "--json"]);
    let fast = json(&["maneuver", "turning", "--speed-kn", "16", "--json"]);
    assert_close!(fast["approach_speed_kn"].as_f64().unwrap(), 16.0, 1e-9);
    assert!(fast["propeller_rpm"].as_f64() > slow["propeller_rpm"].as_f64());
    let r = shiproute(&["maneuver", "turning", "--speed-kn", "1e6"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr)
        .contains("speed_kn = 1000000: expected 0 < speed_kn <= 40 kn"));
}
