//! The shipped scenario end to end: synthetic trials written and read back, report.json, and
//! an identified ship file that loads.

use identify::model;
use identify::scenario::run_scenario;
use shipdyn::environment::Calm;
use shipdyn::manoeuvre::{turning_circle, zigzag, TurningSettings, ZigzagSettings};
use shipdyn::{Ship, ShipFile};

fn scenario() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/kvlcc2_identify.toml")
}

#[test]
fn kvlcc2_identify_scenario() {
    let out = tempfile::tempdir().unwrap();
    let report = run_scenario(&scenario(), out.path()).unwrap();
    for c in &report.coefficients {
        let t = c.truth.unwrap();
        eprintln!(
            "{:12} truth {:9.5} start {:9.5} identified {:9.5} ± {:.5} ({:+.2} SE)",
            c.name,
            t,
            c.start,
            c.estimate,
            c.std_error,
            (c.estimate - t) / c.std_error
        );
        if c.identifiable {
            assert!((c.estimate - t).abs() <= 2.0 * c.std_error, "{}", c.name);
        }
    }
    assert!(
        report.coefficients.iter().all(|c| c.identifiable),
        "{:?}",
        report.warnings
    );
    for t in &report.trials {
        eprintln!(
            "{} ({}): RMS position start {:.1} m, identified {:.1} m; measured {:?}; start {:?}; identified {:?}",
            t.name, t.role, t.start.rms_position_m, t.identified.rms_position_m, t.measured, t.start.indices, t.identified.indices
        );
        assert!(t.identified.rms_position_m < t.start.rms_position_m);
        if t.role == "predict" {
            assert!(t.identified.rms_position_m < 6.0, "{}", t.name);
        }
    }
    // The identified ship file loads and carries the estimates.
    let text = std::fs::read_to_string(out.path().join("kvlcc2-identified.toml")).unwrap();
    assert!(text.contains("# Identified by `identify`") && text.contains("turn35_stbd.csv"));
    let ship = ShipFile::from_toml(&text, "identified")
        .unwrap()
        .build("full")
        .unwrap();
    assert_eq!(ship.name, "kvlcc2-identified");
    for c in &report.coefficients {
        let v = model::get(&ship, model::coefficient_index(&c.name).unwrap()).unwrap();
        assert!(
            (v - c.estimate).abs() <= 1e-12 * c.estimate.abs(),
            "{}",
            c.name
        );
    }
    // Held-out standard manoeuvres of the identified ship (from the file) against the truth:
    // port 35° turn indices within 1 %, 10/10 zigzag overshoots within 0.5°.
    let truth = Ship::load("kvlcc2", "full").unwrap();
    let tc = |s: &Ship| {
        turning_circle(s, &Calm, &TurningSettings::new(-35f64.to_radians(), 1.0)).unwrap()
    };
    let (tt, tf) = (tc(&truth), tc(&ship));
    for (a, b) in [
        (tt.advance(), tf.advance()),
        (tt.transfer(), tf.transfer()),
        (tt.tactical_diameter(), tf.tactical_diameter()),
    ] {
        let (a, b) = (a.unwrap(), b.unwrap());
        eprintln!("port turn index: truth {a:.1} m, identified {b:.1} m");
        assert!((b / a - 1.0).abs() < 0.01);
    }
    let zz = |s: &Ship| {
        zigzag(
            s,
            &Calm,
            &ZigzagSettings::new(10f64.to_radians(), 10f64.to_radians(), true, 1.0),
        )
        .unwrap()
    };
    let (zt, zf) = (zz(&truth), zz(&ship));
    for k in 0..2 {
        let (a, b) = (zt.overshoots[k].to_degrees(), zf.overshoots[k].to_degrees());
        eprintln!("10/10 overshoot {}: truth {a:.2}, identified {b:.2}", k + 1);
        assert!((a - b).abs() < 0.5);
    }
    // The untouched coefficients are the starting ship's.
    let start = Ship::load("kvlcc2", "full").unwrap();
    let k = model::coefficient_index("hull.n_vvr").unwrap();
    assert_eq!(
        model::get(&ship, k).unwrap(),
        model::get(&start, k).unwrap()
    );
    // report.json parses and names every file it wrote.
    let json = std::fs::read_to_string(out.path().join("report.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 6);
    // The 4 synthetic trials, ship file, report, and per trial 2 PNG + 2 SVG plots and an MCAP.
    assert_eq!(v["files"].as_array().unwrap().len(), 4 + 2 + 4 * 5);
    let svg = std::fs::read_to_string(out.path().join("plots/zigzag10_track.svg")).unwrap();
    assert!(
        svg.contains("identified: RMS") && svg.contains("start: RMS"),
        "{svg}"
    );
    let png = std::fs::read(out.path().join("plots/zigzag10_heading.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(
        u32::from_be_bytes(png[16..20].try_into().unwrap()),
        640,
        "width"
    );
    assert_eq!(
        u32::from_be_bytes(png[20..24].try_into().unwrap()),
        400,
        "height"
    );
    assert!(out.path().join("trials/zigzag10.csv").exists());
    // The MCAP of the held-out zigzag read back: every sample on /tracks/state with the
    // measured track of the CSV and both models' predictions, position fixes per track.
    let csv = std::fs::read_to_string(out.path().join("trials/zigzag10.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    let bytes = std::fs::read(out.path().join("mcap/zigzag10.mcap")).unwrap();
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut states = Vec::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        *counts.entry(m.channel.topic.clone()).or_default() += 1;
        if m.channel.topic == "/tracks/state" {
            states.push(serde_json::from_slice::<serde_json::Value>(&m.data).unwrap());
        }
    }
    assert_eq!(states.len(), rows.len());
    for k in [
        "/measured/location",
        "/start/location",
        "/identified/location",
    ] {
        assert_eq!(counts[k], rows.len(), "{k}");
    }
    assert_eq!(counts["/scene"], 1);
    let report_trial = v["trials"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["name"] == "zigzag10")
        .unwrap();
    let mut se = 0.0;
    for (s, r) in states.iter().zip(&rows) {
        assert_eq!(s["t_s"].as_f64().unwrap(), r[0]);
        assert_eq!(s["measured_x_m"].as_f64().unwrap(), r[1]);
        assert_eq!(s["measured_y_m"].as_f64().unwrap(), r[2]);
        assert!((s["rudder_deg"].as_f64().unwrap() - r[4]).abs() < 1e-9);
        let (dx, dy) = (
            s["identified_x_m"].as_f64().unwrap() - r[1],
            s["identified_y_m"].as_f64().unwrap() - r[2],
        );
        se += dx * dx + dy * dy;
    }
    // The identified track in the file is the one the report scored.
    let rms = (se / rows.len() as f64).sqrt();
    let reported = report_trial["identified"]["rms_position_m"]
        .as_f64()
        .unwrap();
    assert!(
        (rms - reported).abs() < 1e-6 * reported,
        "{rms} vs {reported}"
    );
}

#[test]
fn bad_scenarios_are_located() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(scenario()).unwrap();
    let p = dir.path().join("s.toml");
    std::fs::write(&p, text.replace("role = \"predict\"", "role = \"guess\"")).unwrap();
    let e = run_scenario(&p, dir.path()).unwrap_err();
    assert!(
        e.is_input()
            && e.to_string()
                .contains("trials[2].role = \"guess\": expected fit or predict"),
        "{e}"
    );
    std::fs::write(&p, text.replace("lm_iterations", "lm_iters")).unwrap();
    let e = run_scenario(&p, dir.path()).unwrap_err();
    assert!(
        e.is_input()
            && e.to_string().contains(&format!(
                "s.toml:{}:1: settings.lm_iters: unknown field",
                text.lines()
                    .position(|l| l.starts_with("lm_iterations"))
                    .unwrap()
                    + 1
            )),
        "{e}"
    );
    // Real (non-synthetic) trials: a missing file is named.
    let real = text.replace(
        "[synthetic]\ntruth = \"kvlcc2\"\nseed = 2026\nsample_dt_s = 1.0\n",
        "",
    );
    std::fs::write(&p, real).unwrap();
    let e = run_scenario(&p, dir.path()).unwrap_err();
    assert!(
        e.is_input()
            && e.to_string()
                .contains("invalid trials[0].file = \"turn35_stbd.csv\": no such file"),
        "{e}"
    );
}

/// The indices-only scenario (MARIN's KVLCC2): the same identification as tests/marin.rs,
/// run from its TOML, its held-out 10/10 zigzags in the report.
#[test]
fn marin_indices_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/kvlcc2_marin_indices.toml");
    let r = run_scenario(&p, dir.path()).unwrap();
    assert!(r.trials.is_empty());
    assert_eq!(r.targets.len(), 6);
    assert!(r.cost < 0.5 * r.cost_start);
    let nv = r
        .coefficients
        .iter()
        .find(|c| c.name == "hull.n_v")
        .unwrap();
    assert!(nv.identifiable, "{:?}", r.warnings);
    assert!(r.coefficients.iter().any(|c| !c.identifiable));
    let held: Vec<_> = r.targets.iter().filter(|t| t.role == "predict").collect();
    let mut err_start = 0.0;
    let mut err_fit = 0.0;
    for t in &held {
        let (s, f) = (t.start.as_ref().unwrap(), t.identified.as_ref().unwrap());
        eprintln!(
            "{}: MARIN {:.1?}, start {:.1?}, identified {:.1?}",
            t.name, t.measured, s, f
        );
        for j in 0..2 {
            err_start += (s[j] - t.measured[j]).abs();
            err_fit += (f[j] - t.measured[j]).abs();
        }
    }
    // As in tests/marin.rs: stbd 5.6/21.0, port 8.9/11.4 (MARIN 8.1/22.0, 9.3/15.2).
    let f0 = held[0].identified.as_ref().unwrap();
    let f1 = held[1].identified.as_ref().unwrap();
    for (a, b) in [(f0[0], 5.6), (f0[1], 21.0), (f1[0], 8.9), (f1[1], 11.4)] {
        assert!((a - b).abs() < 0.06, "{a} vs {b}");
    }
    assert!(err_fit < err_start);
    let text = std::fs::read_to_string(dir.path().join("kvlcc2-identified.toml")).unwrap();
    assert!(text.contains("# fitted trials: turn35_stbd, turn35_port, zigzag20_stbd"));
    assert!(text.contains("NOT identifiable"));
    shipdyn::ShipFile::from_toml(&text, "identified")
        .unwrap()
        .build("full")
        .unwrap();
}
