//! `shiproute identify SCENARIO` and `shiproute trials`: the shipped scenario end to end
//! (bit-identical for 1 and 2 threads, its identified ship accepted by `maneuver turning
//! --ship FILE`), recorded trials written by `trials` and identified, and bad scenarios and
//! trial files exiting 2 with their file, line/row and column.

use std::path::{Path, PathBuf};

use crate::util::{json, shiproute};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scenario() -> String {
    repo()
        .join("scenarios/kvlcc2_identify.toml")
        .display()
        .to_string()
}

#[test]
fn shipped_scenario_is_thread_independent_and_its_ship_turns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ident");
    let o = out.to_str().unwrap();
    let mut reports = Vec::new();
    for threads in ["1", "2"] {
        let v = json(&[
            "identify",
            &scenario(),
            "--json",
            "--output",
            o,
            "--threads",
            threads,
        ]);
        let file = std::fs::read_to_string(out.join("report.json")).unwrap();
        let from_file: serde_json::Value = serde_json::from_str(&file).unwrap();
        assert_eq!(v, from_file, "stdout is report.json");
        reports.push(file);
    }
    assert_eq!(
        reports[0], reports[1],
        "1 and 2 threads give the same report"
    );
    let v: serde_json::Value = serde_json::from_str(&reports[0]).unwrap();
    // Synthetic truth: every identifiable coefficient within 2 SE of the truth.
    for c in v["coefficients"].as_array().unwrap() {
        let (t, e, se) = (
            c["truth"].as_f64().unwrap(),
            c["estimate"].as_f64().unwrap(),
            c["std_error"].as_f64().unwrap(),
        );
        if c["identifiable"].as_bool().unwrap() {
            assert!((e - t).abs() <= 2.0 * se, "{c}");
        }
    }
    for f in [
        "report.json",
        "kvlcc2-identified.toml",
        "plots/zigzag10_track.png",
        "plots/zigzag10_heading.svg",
        "mcap/zigzag10.mcap",
        "trials/turn35_port.csv",
    ] {
        assert!(out.join(f).is_file(), "{f} written");
    }
    // No temporary file left behind.
    for e in std::fs::read_dir(&out).unwrap() {
        let n = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!n.contains(".tmp"), "{n}");
    }
    // The identified ship file is a ship file: the held-out port 35° turn of the identified
    // ship, from the CLI, against the truth (ships/kvlcc2.toml) within 1 %.
    let ship = out.join("kvlcc2-identified.toml");
    let turn = |s: &str| {
        json(&[
            "maneuver",
            "turning",
            "--ship",
            s,
            "--rudder-deg",
            "35",
            "--side",
            "port",
            "--json",
        ])
    };
    let (a, b) = (turn(ship.to_str().unwrap()), turn("kvlcc2"));
    assert_eq!(a["ship"], "kvlcc2-identified");
    for k in ["advance_L", "transfer_L", "tactical_diameter_L"] {
        let (x, y) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
        assert!((x / y - 1.0).abs() < 0.01, "{k}: identified {x}, truth {y}");
    }
}

/// A recorded-trials scenario (no `[synthetic]`) over the CSVs in `dir`.
fn recorded_scenario(dir: &Path, extra: &str) -> PathBuf {
    let text = format!(
        r#"[ship]
start = "kvlcc2"

[sensors]
position_sigma_m = 2.0
heading_sigma_deg = 0.2

[[free]]
name = "hull.n_r"
lower = -0.15
upper = -0.005

[[free]]
name = "hull.n_v"
lower = -0.4
upper = -0.02

[[trials]]
file = "turn35_stbd.csv"
kind = "turn"
rudder_deg = 35.0
role = "fit"

[[trials]]
file = "zigzag10.csv"
kind = "zigzag"
rudder_deg = 10.0
role = "predict"
{extra}
[settings]
global_evals = 40
global_starts = 0
lm_iterations = 10
"#
    );
    let p = dir.join("sc.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn trials(dir: &Path) {
    let v = json(&[
        "trials",
        "--programme",
        "turn:35,zigzag:10/10",
        "--duration-s",
        "200",
        "--seed",
        "7",
        "--output",
        dir.to_str().unwrap(),
        "--json",
    ]);
    let names: Vec<&str> = v["trials"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["turn35_stbd", "zigzag10"]);
    assert_eq!(v["trials"][0]["samples"], 231);
}

#[test]
fn trials_then_identify_recorded_files() {
    let dir = tempfile::tempdir().unwrap();
    trials(dir.path());
    // The same seed writes the same bytes.
    let again = dir.path().join("again");
    trials(&again);
    assert_eq!(
        std::fs::read(dir.path().join("zigzag10.csv")).unwrap(),
        std::fs::read(again.join("zigzag10.csv")).unwrap()
    );
    let sc = recorded_scenario(dir.path(), "");
    let out = dir.path().join("out");
    let v = json(&[
        "identify",
        sc.to_str().unwrap(),
        "--json",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 2);
    assert!(
        v["coefficients"][0]["truth"].is_null(),
        "recorded trials have no truth"
    );
    let held = &v["trials"][1];
    assert_eq!(held["role"], "predict");
    // The start is the truth here: the held-out prediction is at the noise level.
    assert!(
        held["identified"]["rms_position_m"].as_f64().unwrap() < 6.0,
        "{held}"
    );
    // The table form runs too.
    let o = shiproute(&[
        "identify",
        sc.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("hull.n_r") && text.contains("zigzag10"),
        "{text}"
    );
}

fn exit2(args: &[&str], says: &[&str]) {
    let o = shiproute(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for s in says {
        assert!(err.contains(s), "{args:?}: expected {s:?} in {err}");
    }
    assert_eq!(err.lines().count(), 1, "one line: {err}");
}

#[test]
fn bad_scenarios_exit_2_located() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    let write = |name: &str, text: String| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let base = std::fs::read_to_string(scenario()).unwrap();
    // Unknown field (serde), with a suggestion and line:column.
    let p = write("a.toml", base.replace("global_evals", "global_eval"));
    exit2(
        &["identify", &p, "--output", o],
        &["a.toml:", "global_eval", "did you mean `global_evals`?"],
    );
    // Unknown coefficient, placed at its line.
    let p = write("b.toml", base.replace("\"hull.n_rrr\"", "\"hull.nrrr\""));
    let line = base
        .lines()
        .position(|l| l.contains("\"hull.n_rrr\""))
        .unwrap()
        + 1;
    exit2(
        &["identify", &p, "--output", o],
        &[
            &format!("b.toml:{line}:"),
            "free[4].name",
            "did you mean `hull.n_rrr`?",
        ],
    );
    // Value out of range, bad role.
    let p = write(
        "c.toml",
        base.replace("position_sigma_m = 2.0", "position_sigma_m = -2.0"),
    );
    exit2(
        &["identify", &p, "--output", o],
        &["c.toml:", "sensors.position_sigma_m = -2", "expected"],
    );
    let p = write(
        "d.toml",
        base.replacen("role = \"fit\"", "role = \"fitt\"", 1),
    );
    exit2(
        &["identify", &p, "--output", o],
        &["d.toml:", "trials[0].role", "did you mean `fit`?"],
    );
    // Starting value outside the bounds.
    let p = write("e.toml", base.replace("upper = -0.005", "upper = -0.1"));
    exit2(
        &["identify", &p, "--output", o],
        &["e.toml:", "free[0].lower", "outside"],
    );
    // Not a file, bad threads.
    exit2(
        &["identify", "/nonexistent/x.toml"],
        &["cannot read /nonexistent/x.toml"],
    );
    exit2(
        &["identify", &scenario(), "--threads", "0", "--output", o],
        &["--threads = 0"],
    );
    // trials: flags.
    exit2(
        &["trials", "--programme", "turn:60", "--output", o],
        &["--programme", "1 <= |rudder| <= 45"],
    );
    exit2(
        &["trials", "--position-sigma-m", "0", "--output", o],
        &["--position-sigma-m = 0"],
    );
    exit2(
        &["trials", "--ship", "kvlcc3", "--output", o],
        &["kvlcc3", "did you mean `kvlcc2`?"],
    );
    assert!(!out.join("report.json").exists(), "nothing written");
}

#[test]
fn bad_trial_files_exit_2_naming_file_row_and_column() {
    let dir = tempfile::tempdir().unwrap();
    trials(dir.path());
    let sc = recorded_scenario(dir.path(), "");
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    let csv = dir.path().join("turn35_stbd.csv");
    let good = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = good.lines().collect();
    let edit = |f: &dyn Fn(&mut Vec<String>)| {
        let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        f(&mut l);
        std::fs::write(&csv, l.join("\n") + "\n").unwrap();
    };
    let cell = |l: &mut Vec<String>, row: usize, col: usize, v: &str| {
        let mut c: Vec<String> = l[row - 1].split(',').map(String::from).collect();
        c[col] = v.into();
        l[row - 1] = c.join(",");
    };
    let sc = sc.to_str().unwrap();
    let file = csv.display().to_string();
    // NaN heading on line 10.
    edit(&|l| cell(l, 10, 3, "NaN"));
    exit2(
        &["identify", sc, "--output", o],
        &[&file, "row 10", "heading_deg", "finite number"],
    );
    // Unsorted time on line 20.
    edit(&|l| cell(l, 20, 0, "1.0"));
    exit2(
        &["identify", sc, "--output", o],
        &[&file, "row 20", "time_s", "increase"],
    );
    // Missing column.
    edit(&|l| {
        for s in l.iter_mut() {
            let mut c: Vec<&str> = s.split(',').collect();
            c.remove(5);
            *s = c.join(",");
        }
    });
    exit2(
        &["identify", sc, "--output", o],
        &[&file, "rpm", "missing required column"],
    );
    // Rudder beyond the ship's 35° (+0.5°) on line 100.
    edit(&|l| cell(l, 100, 4, "40.0"));
    exit2(
        &["identify", sc, "--output", o],
        &[&file, "row 100", "rudder_deg", "rudder range"],
    );
    // The trial file itself missing: the scenario's field.
    std::fs::remove_file(&csv).unwrap();
    exit2(
        &["identify", sc, "--output", o],
        &["sc.toml:", "trials[0].file", "no such file"],
    );
    assert!(!out.join("report.json").exists());
}

#[test]
fn indices_scenario_runs_from_the_cli() {
    let dir = tempfile::tempdir().unwrap();
    let sc = repo().join("scenarios/kvlcc2_marin_indices.toml");
    let out = dir.path().join("m");
    let v = json(&[
        "identify",
        sc.to_str().unwrap(),
        "--json",
        "--output",
        out.to_str().unwrap(),
    ]);
    let held: Vec<&serde_json::Value> = v["targets"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["role"] == "predict")
        .collect();
    assert_eq!(held.len(), 2);
    assert_eq!(held[0]["measured"][1], 22.0);
    assert!(out.join("kvlcc2-identified.toml").is_file());
    let o = shiproute(&[
        "identify",
        sc.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && text.contains("zigzag10_port"),
        "{text}"
    );
    // Trials and targets together are refused, naming the field.
    let both = dir.path().join("both.toml");
    let mut t = std::fs::read_to_string(&sc).unwrap();
    t.push_str(
        "\n[[trials]]\nfile = \"x.csv\"\nkind = \"turn\"\nrudder_deg = 35.0\nrole = \"fit\"\n",
    );
    std::fs::write(&both, t).unwrap();
    exit2(
        &[
            "identify",
            both.to_str().unwrap(),
            "--output",
            out.to_str().unwrap(),
        ],
        &["both.toml:", "targets", "not both"],
    );
}
