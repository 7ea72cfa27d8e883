//! The scenario layer: loading, validation errors, the passage objective and determinism of
//! the matrix for 1 and N threads.

use std::path::Path;

use passage::Scenario;

fn small() -> Scenario {
    Scenario::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/bosporus_small.toml"
    )))
    .unwrap()
}

#[test]
fn bundled_scenario_loads_with_the_table_2_matrix() {
    let sc = Scenario::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/bosporus.toml"
    )))
    .unwrap();
    assert_eq!(sc.cases.len(), 7);
    let names: Vec<_> = sc.cases.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "N-ideal-35",
            "N-ideal-20",
            "N-moderate-35",
            "N-extreme-35",
            "S-ideal-35",
            "S-moderate-35",
            "N-extreme-35-fixed-distance"
        ]
    );
    // 10 kn calm-water rpm of KVLCC2 (MMG): 105.0 rpm at 15.5 kn scales about linearly.
    let rpm = sc.n * 60.0;
    assert!((rpm - 105.0 * 10.0 / 15.5).abs() < 3.0, "{rpm}");
    // Moderate: current 3 kn toward south.
    let m = &sc.cases[2].conditions;
    assert!((m.current_north + 3.0 * shipdyn::units::MPS_PER_KNOT).abs() < 1e-12);
    assert!((sc.ship.particulars.rudder_rate.to_degrees() - 2.34).abs() < 1e-12);
    // Three cases have their own budget (the harder ±35° and fixed-distance cases more, the
    // ±20° case less); quick runs drop them.
    for case in &sc.cases {
        let own = match case.name.as_str() {
            "N-ideal-35" => Some(60_000),
            "N-ideal-20" => Some(25_000),
            "N-extreme-35-fixed-distance" => Some(200_000),
            _ => None,
        };
        assert_eq!(case.max_evals, own, "{}", case.name);
        assert_eq!(
            sc.max_evals(case),
            own.unwrap_or(sc.raw.optimizer.max_evals)
        );
    }
    let q = sc.clone().quick();
    assert!(q
        .cases
        .iter()
        .all(|c| q.max_evals(c) == sc.raw.optimizer.quick_max_evals));
    // Each passage starts on its centre line, on its course, 18 orders of 30 s.
    for case in &sc.cases {
        let p = sc.passage(case);
        let orders = if case.passage == "N-long" { 36 } else { 18 };
        assert_eq!(p.orders(), orders);
        let g = waterway::Vec2::new(
            p.init.x + sc.ship.particulars.xg * p.init.psi.cos(),
            p.init.y + sc.ship.particulars.xg * p.init.psi.sin(),
        );
        assert!(p.lane.centre_line().cross_track(g).abs() < 1e-6);
    }
}

#[test]
fn zero_rudder_drifts_off_and_costs_more_than_the_pilot() {
    let sc = small();
    let p = sc.passage(&sc.cases[0]);
    let zero = p.cost(&[0.0; 18]);
    let pilot = p.pilot_start(5.0, 35.0);
    assert!(pilot
        .iter()
        .all(|d| (d / 5.0).fract() == 0.0 && d.abs() <= 35.0));
    let c = p.cost(&pilot);
    assert!(
        c.is_finite() && zero.is_finite() && c < zero,
        "pilot {c} vs zero {zero}"
    );
    // The cost integrates |xte| over 540 s, so it is at least 540 s x the mean |xte|.
    let (cost, rec) = p.record(&pilot);
    assert_eq!(cost.to_bits(), c.to_bits());
    assert_eq!(rec.xte.len(), 271);
    let mean: f64 = rec.xte.iter().map(|x| x.abs()).sum::<f64>() / rec.xte.len() as f64;
    assert!(
        (cost - 540.0 * mean).abs()
            < 0.05 * cost + 10.0 * 540.0 * rec.cg_outside.iter().cloned().fold(0.0, f64::max)
    );
}

#[test]
fn matrix_is_bit_identical_for_1_and_2_threads() {
    let sc = small();
    let run = |k: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(k)
            .build()
            .unwrap()
            .install(|| sc.run().unwrap())
    };
    let a = run(1);
    let b = run(2);
    assert_eq!(a.len(), 6);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.result.name, y.result.name);
        assert_eq!(x.result.optimizer, y.result.optimizer);
        assert_eq!(x.result.cost.to_bits(), y.result.cost.to_bits());
        assert_eq!(x.result.evaluations, y.result.evaluations);
        assert_eq!(x.result.rudder_schedule_deg, y.result.rudder_schedule_deg);
        assert!(x
            .record
            .trajectory
            .x
            .iter()
            .zip(&y.record.trajectory.x)
            .all(|(p, q)| p.to_bits() == q.to_bits()));
    }
    // Hooke-Jeeves orders lie on the 5 deg lattice within the case bound.
    for r in a.iter().filter(|r| r.result.optimizer == "hooke-jeeves") {
        let m = r.result.rudder_max_deg;
        assert!(r
            .result
            .rudder_schedule_deg
            .iter()
            .all(|d| (d / 5.0).fract() == 0.0 && d.abs() <= m));
        assert!(r.result.evaluations <= 2 * 150);
    }
}

fn err(text: &str) -> String {
    let base = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data"));
    match Scenario::from_toml_str(text, "bad.toml", base) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_scenarios_name_file_field_and_value() {
    let good = include_str!("data/bosporus_small.toml");
    let cases: Vec<(String, &str)> = vec![
        (
            good.replace("speed_kn = 10.0", "speed_kn = 0.0"),
            "ship.speed_kn = 0",
        ),
        (
            good.replace("speed_kn = 10.0", "speed_kts = 10.0"),
            "unknown field `speed_kts`",
        ),
        (good.replace("dt_s = 2.0", "dt_s = 7.0"), "control.dt_s = 7"),
        (
            good.replacen("rudder_max_deg = 35.0", "rudder_max_deg = 95.0", 1),
            "case[0].rudder_max_deg = 95",
        ),
        (
            good.replacen(
                "rudder_max_deg = 35.0",
                "rudder_max_deg = 35.0\nmax_evals = 0",
                1,
            ),
            "case[0].max_evals = 0",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nbeam_fraction = 1.5"),
            "optimizer.beam_fraction = 1.5",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nstate_beam_fraction = 0.8"),
            "optimizer.state_beam_fraction = 0.8: expected a share in [0, 1 - optimizer.beam_fraction] = [0, 0.75]",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nstate_beam_cell_scale = 0.0"),
            "optimizer.state_beam_cell_scale = 0",
        ),
        (
            good.replace(
                "[optimizer]",
                "[optimizer]\nstate_beam_cell_scales = [3.0, -1.0]",
            ),
            "optimizer.state_beam_cell_scales[1] = -1: expected a factor in [0.001, 1000]",
        ),
        (
            good.replace(
                "[optimizer]",
                "[optimizer]\nstate_beam_cell_scales = [3.0, 1e-300]",
            ),
            "optimizer.state_beam_cell_scales[1] = 1e-300: expected a factor in [0.001, 1000]",
        ),
        (
            good.replace(
                "[optimizer]",
                "[optimizer]\nstate_beam_cell_scales = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]",
            ),
            "optimizer.state_beam_cell_scales = 17 scales: expected at most 16 cell scales",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nbasin_stall_fraction = 1.5"),
            "optimizer.basin_stall_fraction = 1.5: expected a share in [0, 1] (0: off)",
        ),
        (
            good.replace(
                "[optimizer]",
                "[optimizer]\nstate_beam_cell_scales = [5.0, 1.0]\nstate_beam_turns_s = [60.0]",
            ),
            "optimizer.state_beam_turns_s = 1 horizons: expected one horizon per entry of optimizer.state_beam_cell_scales (2)",
        ),
        (
            good.replace(
                "[optimizer]",
                "[optimizer]\nstate_beam_cell_scales = [5.0, 1.0]\nstate_beam_turns_s = [60.0, nan]",
            ),
            "optimizer.state_beam_turns_s[1] = NaN: expected a horizon in [0, 1800] s (0: rank by the partial cost)",
        ),
        (
            good.replace(
                "[optimizer]",
                "[optimizer]\nstate_beam_cell_scales = [5.0, 1.0]\nstate_beam_cell_jitters = [0, 1, 2]",
            ),
            "optimizer.state_beam_cell_jitters = 3 jitter seeds: expected one jitter seed per entry of optimizer.state_beam_cell_scales (2)",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nils_chains = 3\nrace_fraction = 0.5"),
            "optimizer.race_fraction = 0.5: expected a share in [0, 1/ils_chains] = [0, 1/3] (0: off)",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nrace_fraction = -0.1"),
            "optimizer.race_fraction = -0.1: expected a share in [0, 1/ils_chains] = [0, 1/1] (0: off)",
        ),
        (
            good.replace("[optimizer]", "[optimizer]\nstate_beam_turn_s = -60"),
            "optimizer.state_beam_turn_s = -60: expected a horizon in [0, 1800] s (0: rank by the partial cost)",
        ),
        (
            good.replace("condition = \"moderate\"", "condition = \"storm\""),
            "no such condition",
        ),
        (
            good.replace("lane = \"northbound\"", "lane = \"up\""),
            "passage.N.lane = \"up\": unknown variant `up`, expected `northbound` or `southbound`",
        ),
        (
            good.replace(
                "start_lat_deg = 41.066779",
                "start_lat_deg = 41.07\nstart_lon_deg_x = 1.0",
            ),
            "unknown field",
        ),
        (
            good.replace(
                "start_lat_deg = 41.066779\nstart_lon_deg = 29.050775",
                "start_lat_deg = 41.08\nstart_lon_deg = 29.07",
            ),
            "on land",
        ),
        (
            good.replace(
                "methods = [\"hooke-jeeves\", \"powell\"]",
                "methods = [\"simplex\"]",
            ),
            "optimizer.methods[0] = \"simplex\": unknown variant `simplex`",
        ),
        (
            good.replace("wind_kn = 20.0", "wind_kn = -20.0"),
            "condition.moderate.wind_kn = -20",
        ),
        (
            good.split("[[case]]").next().unwrap().to_string(),
            "matrix is empty",
        ),
        (
            good.replace("name = \"kvlcc2\"", "name = \"nosuchship\""),
            "invalid ship.name = \"nosuchship\": not a built-in ship",
        ),
        (
            good.replace("hj_initial_step_deg = 10.0", "hj_initial_step_deg = 7.0"),
            "optimizer.hj_initial_step_deg = 7",
        ),
    ];
    for (text, expected) in cases {
        let e = err(&text);
        assert!(e.contains(expected), "expected '{expected}' in: {e}");
        assert!(e.contains("bad.toml"), "file not named: {e}");
    }
    let e = Scenario::load(Path::new("/nonexistent/x.toml")).unwrap_err();
    assert!(
        e.to_string().starts_with("cannot read /nonexistent/x.toml"),
        "{e}"
    );
    assert_eq!(e.kind, front::Kind::Input);
}

/// A dict (Python's way in: a TOML value) gives the file's scenario.
#[test]
fn dict_scenario_equals_toml_scenario() {
    let base = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data"));
    let text = include_str!("data/bosporus_small.toml");
    let value: toml::Value = toml::from_str(text).unwrap();
    let a = Scenario::from_toml_str(text, "a.toml", base).unwrap();
    let b = passage::load::from_value(value, "<dict>", base)
        .unwrap()
        .scenario;
    let pa = a.passage(&a.cases[1]);
    let pb = b.passage(&b.cases[1]);
    let x = pa.pilot_start(5.0, 35.0);
    assert_eq!(pa.cost(&x).to_bits(), pb.cost(&x).to_bits());
}

/// The matrix hands out its longest chain first; the work estimate that orders them is the
/// budget times the orders: the 36-order fixed-distance case (200 000 evaluations) outweighs
/// every 18-order case (25 000 to 60 000).
#[test]
fn case_work_is_budget_times_orders() {
    let sc = Scenario::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/bosporus.toml"
    )))
    .unwrap();
    for case in &sc.cases {
        let orders = sc.passage(case).orders();
        assert_eq!(
            sc.case_work(case),
            sc.max_evals(case) * orders,
            "{}",
            case.name
        );
    }
    let long = sc
        .cases
        .iter()
        .find(|c| c.name == "N-extreme-35-fixed-distance")
        .unwrap();
    assert_eq!(sc.case_work(long), 200_000 * 36);
    let ideal = sc.cases.iter().find(|c| c.name == "N-ideal-35").unwrap();
    assert_eq!(sc.case_work(ideal), 60_000 * 18);
    let moderate = sc.cases.iter().find(|c| c.name == "N-moderate-35").unwrap();
    assert_eq!(sc.case_work(moderate), 40_000 * 18);
}
