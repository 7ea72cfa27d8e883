//! `shiproute evaluate SCENARIO --case NAME --schedule ...` and `optimize --quick`: a schedule
//! from results.json re-evaluates to its reported cost; bad input exits 2 naming the field.

use crate::optimize::small_scenario;
use crate::util::{json, optimize_small, shiproute};

#[test]
fn results_json_schedules_re_evaluate_to_their_cost() {
    let (_dir, v) = optimize_small(&["--no-mcap"]);
    for c in v["cases"].as_array().unwrap() {
        let sched: Vec<String> = c["rudder_schedule_deg"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d.as_f64().unwrap().to_string())
            .collect();
        let e = json(&[
            "evaluate",
            &small_scenario(),
            "--case",
            c["name"].as_str().unwrap(),
            "--schedule",
            &sched.join(","),
            "--json",
        ]);
        assert_eq!(e["cost"], c["cost"], "{}", c["name"]);
        assert_eq!(e["within_lane"], c["within_lane"]);
        assert_eq!(e["optimizer"], "given");
    }
}

#[test]
fn bad_case_or_schedule_exits_2_naming_it() {
    // (case, schedule, what the one-line message names)
    for (case, schedule, names) in [
        ("N-idea", "0", &["--case", "N-ideal"][..]),
        ("N-ideal", "0,5,x", &["--schedule[2]"]),
        (
            "N-ideal",
            "0,5",
            &["invalid --schedule = 2 orders: case N-ideal needs 18 orders"],
        ),
        // An empty item is an error at its position, not skipped (it used to be dropped,
        // shifting every later order by one hold).
        (
            "N-ideal",
            "0,,0",
            &["invalid --schedule[1] = \"\": an empty item"],
        ),
        (
            "N-ideal",
            ",0",
            &["invalid --schedule[0] = \"\": an empty item"],
        ),
        (
            "N-ideal",
            "0 5, ,0",
            &["invalid --schedule[2] = \"\": an empty item"],
        ),
        (
            "N-ideal",
            "0,5,",
            &["invalid --schedule[2] = \"\": an empty item"],
        ),
        (
            "N-ideal",
            "  ",
            &["invalid --schedule = \"  \": expected rudder orders"],
        ),
        // An order beyond the case's rudder bound (±35 deg here) is refused with its index.
        (
            "N-ideal",
            "0,0,0,0,0,0,0,0,0,0,0,35.5,0,0,0,0,0,0",
            &["error: invalid --schedule[11] = 35.5: expected a finite order within ±35 deg, the rudder bound of case N-ideal\n"],
        ),
        // NaN and infinite orders get the same message as one beyond the bound (the words of
        // Python's Passage.cost, cost_batch and simulate).
        (
            "N-ideal",
            "0,0,0,NaN,0,0,0,0,0,0,0,0,0,0,0,0,0,0",
            &["error: invalid --schedule[3] = NaN: expected a finite order within ±35 deg, the rudder bound of case N-ideal\n"],
        ),
        (
            "N-ideal",
            "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,-inf",
            &["error: invalid --schedule[17] = -inf: expected a finite order within ±35 deg, the rudder bound of case N-ideal\n"],
        ),
        (
            "N-ideal",
            "1e999,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0",
            &["error: invalid --schedule[0] = inf: expected a finite order within ±35 deg, the rudder bound of case N-ideal\n"],
        ),
    ] {
        let o = shiproute(&[
            "evaluate",
            &small_scenario(),
            "--case",
            case,
            "--schedule",
            schedule,
        ]);
        assert_eq!(o.status.code(), Some(2), "{case} {schedule}");
        let err = String::from_utf8_lossy(&o.stderr);
        for n in names {
            assert!(err.contains(n), "{case} {schedule}: {err}");
        }
    }
}
