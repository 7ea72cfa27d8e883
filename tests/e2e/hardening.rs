//! Issue 13 rows checked from the command line: values that look like flags, numbers in
//! messages, the IMO check only in calm water, write failures naming the user's path, the
//! `wop` output checks before the planner runs, `--ship` help and the ranges in `--help`
//! agreeing with the checks, examples writing under `out/`.

use std::path::Path;

use crate::util::{shiproute, WOP_CALCULATOR};

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn one_line_exit_2(args: &[&str], want: &str) {
    let r = shiproute(args);
    let err = stderr(&r);
    assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(want), "{args:?}: {err:?} lacks {want:?}");
    assert!(r.stdout.is_empty(), "{args:?}");
}

#[test]
fn negative_infinity_is_a_value_and_numbers_are_short() {
    one_line_exit_2(
        &["maneuver", "turning", "--rudder-deg", "-inf"],
        "invalid rudder_deg = -inf",
    );
    one_line_exit_2(
        &["maneuver", "zigzag", "--heading-deg", "-inf"],
        "invalid heading_deg = -inf",
    );
    one_line_exit_2(
        &["maneuver", "turning", "--wind-kn", "-inf"],
        "invalid --wind-kn = -inf",
    );
    // `trials` reads a value that starts with '-' as the value too (it used to take `-inf`
    // for a flag), like every other command: each number flag names itself.
    let out = tempfile::tempdir().unwrap();
    let o = out.path().to_str().unwrap();
    for flag in [
        "--approach-s",
        "--duration-s",
        "--sample-dt-s",
        "--position-sigma-m",
        "--heading-sigma-deg",
        "--speed-sigma-mps",
        "--yaw-rate-sigma-deg-s",
        "--antenna-forward-m",
        "--antenna-starboard-m",
    ] {
        one_line_exit_2(
            &["trials", flag, "-inf", "--output", o],
            &format!("invalid {flag} = -inf"),
        );
    }
    let r = shiproute(&["maneuver", "turning", "--rudder-deg", "1e308"]);
    let err = stderr(&r);
    assert_eq!(r.status.code(), Some(2));
    assert!(err.contains("rudder_deg = 1e308:"), "{err}");
    assert!(err.len() < 200, "{err}");
}

#[test]
fn imo_rows_only_when_asked_and_only_in_calm_water() {
    let plain = shiproute(&["maneuver", "turning", "--scale", "model"]);
    assert!(plain.status.success());
    assert!(!String::from_utf8_lossy(&plain.stdout).contains("IMO"));
    let imo = shiproute(&["maneuver", "turning", "--scale", "model", "--imo"]);
    assert!(imo.status.success(), "{}", stderr(&imo));
    assert!(String::from_utf8_lossy(&imo.stdout).contains("IMO turning_advance"));
    for (flag, v) in [
        ("--wind-kn", "20"),
        ("--current-kn", "1"),
        ("--wave-hs-m", "2"),
    ] {
        for m in ["turning", "zigzag"] {
            one_line_exit_2(
                &["maneuver", m, "--imo", flag, v],
                "invalid --imo: the IMO MSC.137(76) check is for calm water",
            );
        }
    }
}

/// A failed write names the file the user asked for; a device is written in place, never
/// replaced by a renamed temporary file.
#[test]
fn a_full_disk_names_the_users_file() {
    let full = Path::new("/dev/full");
    if !full.exists() {
        return; // not Linux: no device that is always full
    }
    for flag in ["--csv", "--mcap"] {
        let r = shiproute(&["maneuver", "turning", "--scale", "model", flag, "/dev/full"]);
        let err = stderr(&r);
        assert_eq!(r.status.code(), Some(1), "{flag}: {err}");
        assert!(
            err.starts_with("error: cannot write /dev/full") && err.contains("No space left"),
            "{flag}: {err}"
        );
        assert!(!err.contains(".tmp"), "{err}");
        let t = std::fs::metadata(full).unwrap().file_type();
        use std::os::unix::fs::FileTypeExt;
        assert!(t.is_char_device(), "/dev/full was replaced");
    }
}

#[test]
fn wop_outputs_are_checked_before_the_planner_runs() {
    let sc = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/kemaman_wop.toml");
    let sc = sc.to_str().unwrap();
    // Exit 2 naming the user's path (the planner would have run first and failed with exit 1
    // on a temporary file's name before).
    for flag in ["--output", "--mcap"] {
        one_line_exit_2(
            &["wop", sc, flag, "/proc/no/such/x.json"],
            &format!("invalid {flag} = /proc/no/such/x.json"),
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("d");
    std::fs::create_dir(&folder).unwrap();
    one_line_exit_2(
        &["wop", sc, "--output", folder.to_str().unwrap()],
        "a folder, expected a file name",
    );
}

#[test]
fn ship_help_lists_every_built_in_ship() {
    for args in [
        vec!["maneuver", "turning", "--help"],
        vec!["maneuver", "zigzag", "--help"],
        vec!["maneuver", "imo", "--help"],
    ] {
        let r = shiproute(&args);
        let help = String::from_utf8_lossy(&r.stdout);
        for name in front::ship::built_in_names() {
            assert!(help.contains(name), "{args:?} lacks {name}");
        }
    }
}

/// Each range the help states is the one the check applies: the bound is accepted (the run
/// may still fail physically, exit 1, but it is not refused as input) and just beyond it is
/// an input error naming the flag.
#[test]
fn help_ranges_agree_with_the_checks() {
    let help =
        String::from_utf8_lossy(&shiproute(&["maneuver", "turning", "--help"]).stdout).into_owned();
    let m = front::conditions::MAX_WIND_KN;
    let c = front::conditions::MAX_CURRENT_KN;
    let h = front::conditions::MAX_WAVE_HS_M;
    let d = front::conditions::MAX_DIRECTION_DEG;
    let s = front::report::MAX_SPEED_KN;
    for text in [
        format!("[kn], 0 to {m} (uniform)"),
        format!("[kn], 0 to {c} (uniform)"),
        format!("[m], 0 to {h}"),
        format!("within ±{d}"),
        format!("0 < speed <= {s}"),
        "0 < rudder <= the ship's rudder limit".to_string(),
        "[s], > 0".to_string(),
    ] {
        assert!(help.contains(&text), "turning --help lacks {text:?}");
    }
    let zz =
        String::from_utf8_lossy(&shiproute(&["maneuver", "zigzag", "--help"]).stdout).into_owned();
    assert!(zz.contains("0 < heading < 180"));
    let base = [
        "maneuver",
        "turning",
        "--scale",
        "model",
        "--rudder-deg",
        "35",
    ];
    let beyond = |v: f64| format!("{}", v * 1.001 + 0.001);
    for (flag, max) in [
        ("--wind-kn", m),
        ("--current-kn", c),
        ("--wave-hs-m", h),
        ("--wind-from-deg", d),
        ("--current-to-deg", d),
        ("--wave-from-deg", d),
    ] {
        let mut args = base.to_vec();
        let at = format!("{max}");
        args.extend([flag, &at]);
        let r = shiproute(&args);
        assert_ne!(r.status.code(), Some(2), "{flag} {at}: {}", stderr(&r));
        let mut args = base.to_vec();
        let out = beyond(max);
        args.extend([flag, &out]);
        one_line_exit_2(&args, &format!("invalid {flag} = "));
        let mut args = base.to_vec();
        args.extend([flag, "-0.5"]);
        if !flag.ends_with("-deg") {
            one_line_exit_2(&args, &format!("invalid {flag} = -0.5"));
        }
    }
    for v in ["0", &beyond(s)] {
        one_line_exit_2(
            &["maneuver", "turning", "--speed-kn", v],
            "invalid speed_kn = ",
        );
    }
    one_line_exit_2(
        &["maneuver", "turning", "--rudder-deg", "35.1"],
        "expected 0 < rudder_deg <= 35",
    );
    one_line_exit_2(
        &["maneuver", "turning", "--rudder-deg", "0"],
        "expected 0 < rudder_deg",
    );
    one_line_exit_2(
        &["maneuver", "zigzag", "--heading-deg", "180"],
        "expected 0 < heading_deg < 180",
    );
    one_line_exit_2(&["maneuver", "turning", "--dt-s", "0"], "invalid dt_s = 0");
    // wop: 0 < course change < 180.
    let wop = String::from_utf8_lossy(&shiproute(&["wop", "--help"]).stdout).into_owned();
    assert!(wop.contains("0 < course change < 180"), "{wop}");
    let calc = WOP_CALCULATOR;
    for bad in ["180", "0"] {
        let mut a = calc.to_vec();
        a.push(bad);
        let r = shiproute(&a);
        assert_eq!(r.status.code(), Some(2), "{bad}: {}", stderr(&r));
    }
    let mut a = calc.to_vec();
    a.push("179.9");
    assert!(shiproute(&a).status.success());
}

/// Every output path in the README's and the help's examples is under `out/` (git-ignored),
/// or a placeholder.
#[test]
fn examples_write_under_out() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut texts = vec![(
        "README.md".to_string(),
        std::fs::read_to_string(root.join("README.md")).unwrap(),
    )];
    for args in [
        vec!["--help"],
        vec!["optimize", "--help"],
        vec!["maneuver", "turning", "--help"],
        vec!["maneuver", "zigzag", "--help"],
        vec!["wop", "--help"],
        vec!["evaluate", "--help"],
    ] {
        let out = shiproute(&args);
        texts.push((
            format!("{args:?}"),
            String::from_utf8_lossy(&out.stdout).into_owned(),
        ));
    }
    let mut checked = 0;
    for (what, text) in &texts {
        for line in text.lines().filter(|l| l.contains("shiproute ")) {
            let words: Vec<&str> = line.split_whitespace().collect();
            for w in words.windows(2) {
                if ["--mcap", "--csv", "--output"].contains(&w[0]) {
                    let p = w[1].trim_end_matches([']', ')', '`']);
                    let placeholder = p.chars().all(|c| c.is_ascii_uppercase() || c == '_');
                    assert!(
                        placeholder || p.starts_with("out/"),
                        "{what}: {} {p} does not write under out/",
                        w[0]
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 5, "only {checked} output paths found");
}

/// Bad-input sweep: `--threads` of every command that has one is read as text, so `-1`,
/// `-inf`, `abc` and `0` are all one line naming the flag and the range (optimize, envelope and
/// identify used to leave `-1` and `abc` to the argument parser: several lines, no range).
#[test]
fn threads_of_every_command_name_the_flag_and_the_range() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let scenario = |p: &str| root.join(p).to_str().unwrap().to_string();
    let out = tempfile::tempdir().unwrap();
    let o = out.path().join("o");
    let o = o.to_str().unwrap();
    for (cmd, file) in [
        ("optimize", scenario("tests/data/bosporus_small.toml")),
        ("envelope", scenario("tests/data/envelope_tiny.toml")),
        ("identify", scenario("scenarios/kvlcc2_identify.toml")),
        ("route", scenario("tests/data/route_small.toml")),
    ] {
        for bad in ["-1", "-inf", "abc", "0", "2.5"] {
            one_line_exit_2(
                &[cmd, &file, "--threads", bad, "--output", o],
                &format!("invalid --threads = {bad}: expected "),
            );
        }
    }
    assert!(
        !out.path().join("o").exists(),
        "a refused run created its folder"
    );
}

/// Argument errors of the parser itself (unknown flag, a value that is not a number, a missing
/// argument) are one line too, exit 2, as the top-level help promises.
#[test]
fn parser_errors_are_one_line() {
    one_line_exit_2(
        &["maneuver", "turning", "--rudder-deg", "abc"],
        "error: invalid value 'abc' for '--rudder-deg <RUDDER_DEG>'",
    );
    one_line_exit_2(
        &["maneuver", "turning", "--no-such-flag"],
        "error: unexpected argument '--no-such-flag' found",
    );
    one_line_exit_2(&["optimize"], "<SCENARIO>");
    // `--seed -1` is the flag's value (it used to be taken for an unknown flag, "unexpected
    // argument '-1' found", naming neither the flag nor the range).
    for bad in ["-1", "1.5", "abc", "18446744073709551616"] {
        one_line_exit_2(
            &["trials", "--seed", bad, "--output", "x"],
            &format!(
                "error: invalid value '{bad}' for '--seed <SEED>': expected a whole number, 0 <= seed <= 18446744073709551615"
            ),
        );
    }
    // Help still prints in full, on stdout, exit 0.
    let h = shiproute(&["optimize", "--help"]);
    assert_eq!(h.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&h.stdout).contains("Usage:"));
}

/// A manoeuvre step above L/V is refused as input (it used to run into a divergence, exit 1,
/// with a 100-digit speed or time in the message); a tiny one names the smallest step allowed.
#[test]
fn manoeuvre_step_range() {
    for (v, shown) in [("60", "60"), ("1e9", "1000000000"), ("1e308", "1e308")] {
        one_line_exit_2(
            &["maneuver", "turning", "--dt-s", v],
            &format!("invalid dt_s = {shown}: expected 0 < dt_s <= 40.13 s (L/V"),
        );
    }
    one_line_exit_2(
        &["maneuver", "zigzag", "--scale", "model", "--dt-s", "6"],
        "invalid dt_s = 6: expected 0 < dt_s <= 5.93 s",
    );
    one_line_exit_2(
        &["maneuver", "turning", "--dt-s", "1e-9"],
        "invalid dt_s = 1e-9: expected dt_s >= 2.007e-4 s (a 4013 s run in at most 2e7 steps)",
    );
    let r = shiproute(&["maneuver", "turning", "--dt-s", "40.13", "--json"]);
    assert!(r.status.success(), "{}", stderr(&r));
}

/// The wheel-over calculator bounds every input (1e308 used to print a 300-digit negative
/// wheel-over point, and a huge speed a `null` CRT), each message with its range.
#[test]
fn wop_calculator_ranges() {
    let base = |a: &str, t: &str, d: &str| {
        vec![
            "wop".to_string(),
            "--advance-nm".into(),
            a.into(),
            "--transfer-nm".into(),
            t.into(),
            "--dcg-nm".into(),
            d.into(),
            "--course-change-deg".into(),
            "40".into(),
        ]
    };
    let run = |args: Vec<String>, want: &str| {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        one_line_exit_2(&a, want);
    };
    run(
        base("1e308", "0.169", "0.04"),
        "invalid advance_nm = 1e308: expected 0 < advance_nm <= 10 nm",
    );
    run(
        base("0.362", "10.5", "0.04"),
        "invalid transfer_nm = 10.5: expected 0 < transfer_nm <= 10 nm",
    );
    run(
        base("0.362", "0.169", "-1e308"),
        "invalid dcg_nm = -1e308: expected -0.25 <= dcg_nm <= 0.25 nm",
    );
    for (flag, v, want) in [
        (
            "--speed-kn",
            "1e308",
            "speed_kn = 1e308: expected 0 < speed_kn <= 40 kn",
        ),
        (
            "--rot-deg-min",
            "1e-300",
            "rot_deg_min = 1e-300: expected 1 <= rot_deg_min <= 600 deg/min",
        ),
        (
            "--length-nm",
            "1e308",
            "length_nm = 1e308: expected 0 <= length_nm <= 0.25 nm",
        ),
    ] {
        let mut a = base("0.362", "0.169", "0.04");
        for (f, x) in [
            ("--speed-kn", "10"),
            ("--rot-deg-min", "30"),
            ("--length-nm", "0.1"),
        ] {
            a.push(f.into());
            a.push(if f == flag { v.into() } else { x.into() });
        }
        run(a, want);
    }
}

/// `weather synth --output` and the planner's `--output` / `--mcap` on a full device: exit 1
/// naming the file, and the device is still a device (`weather synth` used to rename its
/// temporary file over `/dev/full`, turning it into a regular file, and exit 0).
#[test]
fn every_writer_reports_a_full_disk_and_keeps_the_device() {
    let full = Path::new("/dev/full");
    if !full.exists() {
        return; // not Linux
    }
    let sc = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/kemaman_wop.toml");
    let sc = sc.to_str().unwrap();
    for args in [
        vec!["weather", "synth", "--output", "/dev/full"],
        vec!["wop", sc, "--output", "/dev/full"],
        vec!["wop", sc, "--mcap", "/dev/full"],
    ] {
        let r = shiproute(&args);
        let err = stderr(&r);
        use std::os::unix::fs::FileTypeExt;
        let t = std::fs::metadata(full).unwrap().file_type();
        assert!(t.is_char_device(), "{args:?} replaced /dev/full");
        assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.starts_with("error: cannot write /dev/full") && err.contains("No space left"),
            "{args:?}: {err}"
        );
    }
}

/// `trials` bounds what it writes: a 10 h record every 0.01 s (each flag within its range)
/// would be 3.6 million rows per trial; the programme's total is at most 2 million samples,
/// refused before anything is simulated or written, with the interval that would fit.
#[test]
fn trials_bound_the_rows_they_write() {
    let out = tempfile::tempdir().unwrap();
    let o = out.path().join("t");
    let o = o.to_str().unwrap();
    one_line_exit_2(
        &[
            "trials",
            "--duration-s",
            "36000",
            "--sample-dt-s",
            "0.01",
            "--output",
            o,
        ],
        "invalid --sample-dt-s = 0.01: the programme would record 14412004 samples (4 trials, \
         144120 s in all, every 0.01 s); expected at most 2000000 (a sample interval >= 0.0721 \
         s, or a shorter record)",
    );
    assert!(!Path::new(o).exists(), "nothing written");
    // Two records of 10 h every 0.036 s: 1 000 001 samples each (the count is an upper bound:
    // 36000/0.036 rounds above 10^6), just over the bound.
    one_line_exit_2(
        &[
            "trials",
            "--programme",
            "turn:35,turn:-35",
            "--approach-s",
            "0",
            "--duration-s",
            "36000",
            "--sample-dt-s",
            "0.036",
            "--output",
            o,
        ],
        "the programme would record 2000004 samples (2 trials, 72000 s in all, every 0.036 s)",
    );
}
