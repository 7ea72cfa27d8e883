//! The envelope: validation of the axes, a point equal to the passage matrix row of the same
//! case, bisection against the dense grid, determinism for 1 and 2 threads, outputs.

use std::path::Path;

use envelope::Envelope;
use front::Source;

const SMALL: &str = include_str!("data/envelope_small.toml");

fn data() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data"))
}

fn small_with(edit: &[(&str, &str)]) -> Result<Envelope, front::Error> {
    let mut text = SMALL.to_string();
    for (from, to) in edit {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    envelope::load::from_source(&Source::new("envelope_small.toml", text), data())
}

/// The field a located input error names: `envelope_small.toml:LINE:COL: invalid FIELD = ...`.
fn invalid_field(r: Result<Envelope, front::Error>) -> String {
    let e = match r {
        Err(e) => e,
        Ok(_) => panic!("expected an invalid field, got an envelope"),
    };
    assert_eq!(e.kind, front::Kind::Input, "{e}");
    assert_eq!(e.exit_code(), 2);
    let rest = e
        .message
        .strip_prefix("envelope_small.toml:")
        .unwrap_or_else(|| panic!("not located in the file: {e}"));
    let (line, rest) = rest.split_once(':').unwrap();
    let (col, rest) = rest.split_once(':').unwrap();
    assert!(
        line.parse::<usize>().is_ok() && col.parse::<usize>().is_ok(),
        "{e}"
    );
    let field = rest
        .strip_prefix(" invalid ")
        .and_then(|r| r.split_once(" = "))
        .unwrap_or_else(|| panic!("names no field: {e}"))
        .0;
    field.to_string()
}

#[test]
fn bundled_envelope_loads() {
    let env = envelope::load::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/bosporus_envelope.toml"
    )))
    .unwrap();
    assert_eq!(env.passages, ["N", "N-long", "S"]);
    assert_eq!(env.currents_kn, [0.0, 3.0, 5.0]);
    assert_eq!(env.wind_from_deg.len(), 8);
    assert!(env.bisection);
    assert_eq!(env.wind_grid_kn.first(), Some(&0.0));
    assert_eq!(env.wind_grid_kn.last(), Some(&60.0));
    // 1-kn tolerance: 61 grid winds per line; bisection needs at most 2 + 6 of them.
    assert_eq!(env.wind_grid_kn.len(), 61);
    // Fetch-limited sea over the strait: 20 kn gives about 0.9 m.
    let hs = env.waves.hs_m(20.0);
    assert!((hs - 0.91).abs() < 0.01, "{hs}");
    // No sea in calm air: the 72 lines' calm-air points are 9 optimisations, one per
    // (passage, current), and the sweep has a task per (passage, current).
    assert_eq!(env.waves.hs_m(0.0), 0.0);
    assert!(env.calm_shared());
    assert_eq!(env.lines().len(), 72);
    assert_eq!(env.shared_points(), 63);
    assert_eq!(env.tasks().len(), 9);
    // The points search with the portfolio's default beam shares, whatever the base
    // scenario sets for its own 40 000-evaluation matrix (bosporus.toml: beams 0.1, state
    // beam 0.15): the envelope's figures were measured with these.
    let defaults = passage::file::OptimizerSection::default();
    for ship in &env.ships {
        let o = &ship.scenario.raw.optimizer;
        assert_eq!(o.beam_fraction, defaults.beam_fraction, "{}", ship.name);
        assert_eq!(o.state_beam_fraction, 0.0, "{}", ship.name);
        assert_eq!(o.state_beam_cell_scale, defaults.state_beam_cell_scale);
        assert!(o.state_beam_cell_scales.is_empty(), "{}", ship.name);
        assert_eq!(o.basin_stall_fraction, 0.0, "{}", ship.name);
        assert_eq!(o.state_beam_turn_s, 0.0, "{}", ship.name);
        assert!(o.state_beam_turns_s.is_empty(), "{}", ship.name);
        assert!(o.state_beam_cell_jitters.is_empty(), "{}", ship.name);
        assert_eq!(o.race_fraction, 0.0, "{}", ship.name);
        assert_eq!(o.ils_chains, defaults.ils_chains, "{}", ship.name);
    }
}

#[test]
fn bad_axes_name_the_field() {
    // (replace, with, the field the message names)
    let cases: &[(&str, &str, &str)] = &[
        (
            "wind_from_deg = [225.0]",
            "wind_from_deg = []",
            "axes.wind_from_deg",
        ),
        (
            "wind_from_deg = [225.0]",
            "wind_from_deg = [225.0, nan]",
            "axes.wind_from_deg[1]",
        ),
        (
            "wind_from_deg = [225.0]",
            "wind_from_deg = [400.0]",
            "axes.wind_from_deg[0]",
        ),
        (
            "current_kn = [3.0]",
            "current_kn = [-1.0]",
            "axes.current_kn[0]",
        ),
        ("current_kn = [3.0]", "current_kn = []", "axes.current_kn"),
        (
            "current_kn = [3.0]",
            "current_kn = [inf]",
            "axes.current_kn[0]",
        ),
        ("max = 40.0", "max = 400.0", "axes.wind_kn.max"),
        ("min = 0.0", "min = 50.0", "axes.wind_kn.max"),
        ("min = 0.0", "min = -5.0", "axes.wind_kn.min"),
        ("tolerance_kn = 5.0", "tolerance_kn = 0.0", "tolerance_kn"),
        ("tolerance_kn = 5.0", "tolerance_kn = 1e-6", "tolerance_kn"),
        ("passages = [\"N\"]", "passages = []", "axes.passages"),
        (
            "passages = [\"N\"]",
            "passages = [\"X\"]",
            "axes.passages[0]",
        ),
        ("hs_m = 1.0", "hs_m = 50.0", "waves.hs_m"),
        ("hs_m = 1.0", "fetch_km = 10.0", "waves.rule"),
        ("rule = \"fixed\"", "rule = \"fetch-limited\"", "waves.rule"),
        ("rule = \"fixed\"", "rule = \"swell\"", "waves.rule"),
        ("mode = \"bisection\"", "mode = \"dense\"", "mode"),
        (
            "tolerance_kn = 5.0",
            "tolerance_kn = 5.0\nscan_kn = 7.0",
            "scan_kn",
        ),
        (
            "tolerance_kn = 5.0",
            "tolerance_kn = 5.0\nscan_kn = 0.0",
            "scan_kn",
        ),
        (
            "method = \"hooke-jeeves\"",
            "method = \"simplex\"",
            "method",
        ),
        (
            "rudder_max_deg = 35.0",
            "rudder_max_deg = 50.0",
            "rudder_max_deg",
        ),
        ("max_evals = 150", "max_evals = 0", "max_evals"),
        (
            "current_to_deg = 180.0",
            "current_to_deg = -90.0",
            "axes.current_to_deg",
        ),
    ];
    for (from, to, field) in cases {
        assert_eq!(
            invalid_field(small_with(&[(from, to)])),
            *field,
            "{from} -> {to}"
        );
    }
    // Two edits together: a fully developed sea at 100 kn is out of the height range.
    let two = [
        ("rule = \"fixed\"", "rule = \"fully-developed\""),
        ("max = 40.0", "max = 100.0"),
    ];
    assert_eq!(invalid_field(small_with(&two)), "waves.rule");
    // A misspelt value gets a suggestion from the allowed names.
    let e = small_with(&[("mode = \"bisection\"", "mode = \"bisectoin\"")])
        .err()
        .unwrap();
    assert!(e.message.ends_with("did you mean `bisection`?"), "{e}");
    let e = small_with(&[("passages = [\"N\"]", "passages = [\"n\"]")])
        .err()
        .unwrap();
    assert!(e.message.contains("did you mean `N`?"), "{e}");
    // An unknown key is a located parse error naming it, with serde's own suggestion.
    let e = small_with(&[("tolerance_kn = 5.0", "tolerance = 5.0")])
        .err()
        .unwrap();
    assert!(
        e.message.starts_with("envelope_small.toml:10:1: ")
            && e.message.contains("unknown field `tolerance`")
            && e.message.contains("did you mean `tolerance_kn`?"),
        "{e}"
    );
    // A missing base names the field and the file.
    let e = small_with(&[("base = \"../../../passage", "base = \"../nowhere")])
        .err()
        .unwrap();
    assert!(
        e.message.contains("invalid base = \"../nowhere") && e.message.contains("no such file"),
        "{e}"
    );
    // An error inside the base scenario is placed in the base file.
    let dir = tempfile::tempdir().unwrap();
    let base =
        std::fs::read_to_string(data().join("../../../passage/tests/data/bosporus_small.toml"))
            .unwrap()
            .replacen("speed_kn = 10.0", "speed_kn = -1.0", 1);
    std::fs::write(dir.path().join("base.toml"), base).unwrap();
    let text = SMALL.replace(
        "../../../passage/tests/data/bosporus_small.toml",
        "base.toml",
    );
    let e = envelope::load::from_source(&Source::new("env.toml", text), dir.path())
        .err()
        .unwrap();
    assert!(
        e.message
            .contains("base.toml:23:12: invalid ship.speed_kn = -1"),
        "{e}"
    );
    // An unknown ship on the axis names the axis element, with the built-in names.
    assert_eq!(
        invalid_field(small_with(&[(
            "[axes]",
            "[axes]\nships = [\"kvlcc2\", \"kvlc2\"]"
        )])),
        "axes.ships[1]"
    );
}

/// Same point, same result: the envelope point at Table 2's moderate condition (20 kn from SW,
/// 3 kn toward S, 1 m waves from SW, ±35°) is the `passage` matrix row of that case.
#[test]
fn point_at_a_table_2_condition_is_the_matrix_row() {
    let env = small_with(&[]).unwrap();
    let line = env.lines()[0];
    let p = env.point(&line, 20.0).unwrap();

    let sc =
        passage::Scenario::load(&data().join("../../../passage/tests/data/bosporus_small.toml"))
            .unwrap();
    let rows = sc.run().unwrap();
    let row = rows
        .iter()
        .find(|r| r.result.name == "N-moderate-35" && r.result.optimizer == "hooke-jeeves")
        .unwrap();
    assert_eq!(p.cost.to_bits(), row.result.cost.to_bits());
    assert_eq!(p.rudder_schedule_deg, row.result.rudder_schedule_deg);
    assert_eq!(p.within_lane, row.result.within_lane);
    assert_eq!(p.evaluations, row.result.evaluations);
    assert_eq!(p.max_abs_xte_m, row.result.max_abs_xte_m);
    assert_eq!(p.wave_hs_m, 1.0);
    // The margin agrees with the report's "hull outside" where the hull leaves the lane.
    if !p.within_lane && row.result.max_hull_outside_lane_m > 0.0 {
        assert!(
            (p.min_lane_margin_m + row.result.max_hull_outside_lane_m).abs() < 1e-9,
            "{} {}",
            p.min_lane_margin_m,
            row.result.max_hull_outside_lane_m
        );
    }
}

fn bisect_case() -> Envelope {
    envelope::load::load(&data().join("envelope_bisect.toml")).unwrap()
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
}

/// Bisection on the grid index against every grid wind: on the NW line the dense grid's
/// boundary (the last in-lane wind before the first out-of-lane one) is what bisection finds,
/// from fewer points, and every bisection point is the grid point of the same wind, bit for
/// bit. Runs 1 and 2 threads give identical sweeps.
#[test]
fn bisection_finds_the_dense_grid_boundary_with_fewer_points() {
    let mut env = bisect_case();
    env.bisection = false;
    let grid = pool(2).install(|| env.run()).unwrap();
    env.bisection = true;
    let b1 = pool(1).install(|| env.run()).unwrap();
    let b2 = pool(2).install(|| env.run()).unwrap();
    assert_eq!(b1, b2, "1 and 2 threads differ");

    // The calm-air point (0 kn, no waves) is optimised once for both wind directions; the
    // sweep that optimises it on every line (as before) reports the same lines and points,
    // field by field, and counts the one search twice.
    assert!(env.calm_shared());
    env.share_calm = false;
    let old = pool(2).install(|| env.run()).unwrap();
    env.share_calm = true;
    assert_eq!(old.lines, b1.lines);
    assert_eq!(old.points, b1.points);
    let calm: Vec<_> = b1.points.iter().filter(|p| p.wind_kn == 0.0).collect();
    assert_eq!(calm.len(), 2);
    assert_ne!(calm[0].wind_from_deg, calm[1].wind_from_deg);
    assert_eq!((old.shared_points, b1.shared_points), (0, 1));
    assert_eq!(old.optimised_points, old.evaluated_points);
    assert_eq!(b1.optimised_points, b1.evaluated_points - 1);
    assert_eq!(
        old.objective_evaluations - b1.objective_evaluations,
        calm[0].evaluations
    );
    assert_eq!((grid.shared_points, grid.optimised_points), (1, 21));

    assert_eq!(grid.grid_points, 22);
    assert_eq!(grid.evaluated_points, 22);
    assert_eq!(b1.grid_points, 22);
    assert!(b1.evaluated_points < grid.evaluated_points);
    // At most 2 + ⌈log2 10⌉ points per line.
    for l in &b1.lines {
        assert!(l.points <= 6, "{l:?}");
    }
    // Every bisection point is the grid point of the same wind.
    for p in &b1.points {
        let q = grid
            .points
            .iter()
            .find(|q| q.wind_from_deg == p.wind_from_deg && q.wind_kn == p.wind_kn)
            .unwrap();
        assert_eq!(p, q);
    }
    let inside = |dir: f64, w: f64| {
        grid.points
            .iter()
            .find(|q| q.wind_from_deg == dir && q.wind_kn == w)
            .map(|q| q.within_lane)
    };
    for (gl, bl) in grid.lines.iter().zip(&b1.lines) {
        // Bisection stops at a real transition of the grid, one tolerance wide.
        if let (Some(lim), Some(out)) = (bl.limit_wind_kn, bl.first_out_wind_kn) {
            assert_eq!(inside(bl.wind_from_deg, lim), Some(true));
            assert_eq!(inside(bl.wind_from_deg, out), Some(false));
            assert!((out - lim - env.tolerance_kn).abs() < 1e-9);
        }
        // Where the grid is monotone the two boundaries are the same.
        if gl.monotone == Some(true) {
            assert_eq!(gl.limit_wind_kn, bl.limit_wind_kn, "{gl:?} {bl:?}");
        }
    }
    // The boundary recordings: the worst in-lane and the first out-of-lane point, re-simulated
    // from their schedules at the same cost.
    let dir = tempfile::tempdir().unwrap();
    let files = envelope::write_boundary_mcaps(&env, &b1, dir.path()).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "boundary_kvlcc2_N_c0_in.mcap",
            "boundary_kvlcc2_N_c0_out.mcap"
        ]
    );
    for f in &files {
        let bytes = std::fs::read(f).unwrap();
        assert!(bytes.starts_with(b"\x89MCAP0\r\n"), "{}", f.display());
    }
    let sc = &env.ships[0].scenario;
    for p in b1.points.iter().filter(|p| p.wind_from_deg == 315.0) {
        let case = env.case(&env.lines()[0], p.wind_kn).unwrap();
        let run = sc.evaluate(&case, &p.rudder_schedule_deg).unwrap();
        assert_eq!(run.result.cost.to_bits(), p.cost.to_bits());
        assert_eq!(run.result.within_lane, p.within_lane);
    }

    // Scanning upward by 20 kn before bisecting finds the first out-of-lane bracket, so the
    // boundary is the dense grid's on both lines (the SE line is not monotone: bisection of the
    // whole range stops at a higher transition there), still with fewer points.
    let mut env_scan = bisect_case();
    env_scan.scan_steps = 2;
    let s = pool(2).install(|| env_scan.run()).unwrap();
    assert!(
        s.evaluated_points < grid.evaluated_points,
        "{}",
        s.evaluated_points
    );
    for (gl, sl) in grid.lines.iter().zip(&s.lines) {
        assert_eq!(gl.limit_wind_kn, sl.limit_wind_kn, "{gl:?} {sl:?}");
        assert_eq!(gl.first_out_wind_kn, sl.first_out_wind_kn, "{gl:?} {sl:?}");
    }

    // The NW line: the boundary is inside the range and both methods agree to the tolerance.
    let (g, b) = (&grid.lines[0], &b1.lines[0]);
    assert_eq!(g.wind_from_deg, 315.0);
    let (gw, bw) = (g.limit_wind_kn.unwrap(), b.limit_wind_kn.unwrap());
    assert!(gw < 100.0, "{g:?}");
    assert!(
        (gw - bw).abs() <= env.tolerance_kn,
        "grid {gw} bisection {bw}"
    );
}

#[test]
fn outputs_are_written_whole() {
    let env = small_with(&[
        ("max = 40.0", "max = 5.0"),
        ("mode = \"bisection\"", "mode = \"grid\""),
    ])
    .unwrap();
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let res = env
        .run_with_progress(&|_| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        })
        .unwrap();
    assert_eq!(res.evaluated_points, 2);
    assert_eq!(calls.into_inner(), 2);
    let dir = tempfile::tempdir().unwrap();
    let files = envelope::write_outputs(&res, dir.path(), 5.0).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "envelope.json",
            "envelope.csv",
            "polar_kvlcc2_N_c3.svg",
            "polar_kvlcc2_N_c3.png"
        ]
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    assert_eq!(json["points"].as_array().unwrap().len(), 2);
    assert_eq!(json["grid_points"], 2);
    let csv = std::fs::read_to_string(&files[1]).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 3);
    let header: Vec<&str> = rows[0].split(',').collect();
    for r in &rows[1..] {
        assert_eq!(r.split(',').count(), header.len());
    }
    let svg = std::fs::read_to_string(&files[2]).unwrap();
    assert!(svg.contains("<svg") && svg.trim_end().ends_with("</svg>"));
    let png = std::fs::read(&files[3]).unwrap();
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    // No temporary file is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 4);
}

/// A TOML value (what the Python front end passes for a dict) gives the same envelope, its
/// errors naming the field without a line.
#[test]
fn value_schema_matches_toml() {
    let t = small_with(&[]).unwrap();
    let v: toml::Value = toml::from_str(SMALL).unwrap();
    let j = envelope::load::from_value(v.clone(), "<dict>", data()).unwrap();
    assert_eq!(j.wind_grid_kn, t.wind_grid_kn);
    assert_eq!(j.wind_from_deg, t.wind_from_deg);
    assert_eq!(j.currents_kn, t.currents_kn);
    assert_eq!(j.waves, t.waves);
    assert_eq!(j.method, t.method);
    assert_eq!(j.lines(), t.lines());
    let mut bad = v;
    bad["axes"]["current_kn"] = toml::Value::Array(vec![toml::Value::Float(-3.0)]);
    let e = envelope::load::from_value(bad, "<dict>", data())
        .err()
        .unwrap();
    assert!(
        e.message
            .starts_with("<dict>: invalid axes.current_kn[0] = -3: "),
        "{e}"
    );
}

/// The tasks of a sweep, run one by one in any order and gathered, are the local run bit for
/// bit (what `shiproute.distributed` does on Dask workers), in both modes; a wrong set of
/// outputs is refused.
#[test]
fn tasks_gathered_in_any_order_are_the_run() {
    // Two directions over a calm sea share their calm-air point: one bisection task for both
    // lines, and in grid mode the calm point once (1 + 2 x 2 tasks). With waves (fixed 1 m)
    // the lowest wind is not calm and every line is its own task.
    let two = [("wind_from_deg = [225.0]", "wind_from_deg = [225.0, 45.0]")];
    let waves = small_with(&two).unwrap();
    assert!(!waves.calm_shared());
    assert_eq!(waves.tasks().len(), 2);
    assert_eq!(waves.shared_points(), 0);
    for (mode, calm, tasks) in [
        ("bisection", false, 1),
        ("grid", false, 3),
        ("bisection", true, 1),
        ("grid", true, 5),
    ] {
        let m = format!("mode = \"{mode}\"");
        let mut edits = vec![("max = 40.0", "max = 10.0"), ("mode = \"bisection\"", &*m)];
        if calm {
            edits.extend(two);
            edits.push(("rule = \"fixed\"\nhs_m = 1.0", "rule = \"none\""));
        }
        let env = small_with(&edits).unwrap();
        assert_eq!(env.calm_shared(), calm);
        let whole = pool(2).install(|| env.run()).unwrap();
        assert_eq!(whole.shared_points, usize::from(calm));
        let n = env.tasks().len();
        assert_eq!(n, tasks, "{mode} {calm}");
        let mut outs: Vec<envelope::TaskOutput> = (0..n)
            .rev()
            .map(|k| env.run_task(k, &|_| {}).unwrap())
            .collect();
        // Through JSON and back (as a task result travels), still the same bits.
        outs = outs
            .iter()
            .map(|o| serde_json::from_value(serde_json::to_value(o).unwrap()).unwrap())
            .collect();
        let gathered = env.gather(outs.clone()).unwrap();
        assert_eq!(gathered, whole, "{mode} {calm}");
        assert!(env.max_points() >= whole.optimised_points);
        outs.pop();
        assert!(env.gather(outs).is_err());
        assert!(env.run_task(n, &|_| {}).is_err());
    }
}
